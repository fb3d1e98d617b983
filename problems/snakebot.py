"""The Snakebot of the 2006 and 2012 papers: the GP of its XML programs on the 15-segment
MuJoCo model, ``[sim]`` and ``[gp]`` (docs/simulation.md, docs/gp.md, docs/gaits.md)."""

from __future__ import annotations

import collections
import statistics
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from snakebot.common.gait import GAIT_CLASSES
from snakebot.common.gp_config import GPConfig
from snakebot.common.result import EvalResult
from snakebot.common.settings import Settings
from snakebot.common.sim_config import SimConfig
from snakebot.problems.base import Descriptor, GenotypeCodec

if TYPE_CHECKING:
    from snakebot.analysis.views import Views
    from snakebot.common.config import Config
    from snakebot.master.search import Search
    from snakebot.worker.side import WorkerSide

MODEL_BYTES = 80 * 1024 * 1024  # its share of a worker's 128 MB of compiled models


class SnakebotProblem(GenotypeCodec):
    """The Snakebot (see the module docstring)."""

    name = "snakebot"
    summary = "the Snakebot's GP of XML programs"
    settings_section = "sim"
    settings_type: type[Settings] = SimConfig
    params_section = "gp"
    params_type: type[Any] = GPConfig
    gait_classes: tuple[str, ...] = GAIT_CLASSES
    uses_model_file = False

    def settings(self, config: Config) -> SimConfig:
        """``[sim]``."""
        settings: SimConfig = config.section(self.settings_section)
        return settings

    def params(self, config: Config) -> GPConfig:
        """``[gp]``."""
        params: GPConfig = config.section(self.params_section)
        return params

    def resolve(self, config: Config) -> Config:
        """Nothing to read."""
        return config

    def ready(self, settings: Any) -> None:
        """Every valid ``[sim]`` can start a run."""

    def record(self, population: Sequence[Any], results: Sequence[EvalResult],
               best_index: int) -> dict[str, Any]:
        """Its log columns: the generation best's gait, its sidewinding index and measures,
        the count of each gait class, program sizes."""
        best = results[best_index]
        return {
            "best_gait": best.gait.gait if best.gait else None,
            "best_sidewinding_index": (round(best.gait.sidewinding_index, 4) if best.gait
                                       else None),
            "best_gait_measures": best.gait.to_dict() if best.gait else None,
            "gaits": dict(collections.Counter(r.gait.gait for r in results if r.gait)),
            "best_nodes": self.size(population[best_index]),
            "mean_nodes": statistics.fmean(self.size(g) for g in population),
        }

    def search(self) -> Search:
        """The GP of ``master/engine.py``."""
        from snakebot.master import engine
        from snakebot.master.search import Search
        from snakebot.master.selection import selection_score

        return Search(problem=self, init=engine.init, ask=engine.ask, tell=engine.tell,
                      done=engine.done, reached_target=engine.reached_target,
                      score=selection_score, record=self.record, seeded=True,
                      own_columns=("best_sidewinding_index",))

    def worker(self) -> WorkerSide:
        """``worker/evaluate.py`` on the compiled Snakebot models."""
        from snakebot.worker.evaluate import evaluate_xml
        from snakebot.worker.model import ModelCache, mjcf_text
        from snakebot.worker.side import WorkerSide

        return WorkerSide(evaluate_xml, lambda size, fetch: ModelCache(max_bytes=size), MODEL_BYTES,
                          mjcf_text)

    def views(self) -> Views:
        """Replays, ground traces, the report's best gait from above."""
        from snakebot.analysis.best_sections import snakebot_best
        from snakebot.analysis.motion import snakebot_motion, snakebot_traces
        from snakebot.analysis.views import Views

        return Views(snakebot_motion, "fitness (100 = two body lengths)", True, True,
                     snakebot_best, snakebot_traces)

    def descriptors(self) -> Mapping[str, Descriptor]:
        """The gait measures that tell its gait classes apart (docs/repertoire.md shows
        they do on the 51 programs labelled by eye): how much the body rolls, how much of
        its contact rests, how straight it lies; then its heading and lift."""
        return DESCRIPTORS


def _measure(name: str) -> Any:
    def measure(result: EvalResult) -> float | None:
        if not result.ok or result.gait is None:
            return None
        value = getattr(result.gait, name)
        return None if value is None else float(value)
    return measure


def _heading(result: EvalResult) -> float | None:
    """The heading of travel against the body's initial axis, folded into 0..90 degrees."""
    if not result.ok or result.heading_deg is None:
        return None
    return min(result.heading_deg, 180.0 - result.heading_deg)


DESCRIPTORS: Mapping[str, Descriptor] = {
    "roll_turns": Descriptor("roll_turns", 0.0, 12.0, _measure("roll_turns"),
                             "net turns of the body about its long axis (rolling: several)"),
    "resting_share": Descriptor("resting_share", 0.0, 0.6, _measure("resting_share"),
                                "share of the ground contacts at rest (sidewinding's static "
                                "tracks)"),
    "elongation": Descriptor("elongation", 0.3, 1.0, _measure("elongation"),
                             "head-tail distance over the straight length (a coiled "
                             "tumbler: low)"),
    "heading": Descriptor("heading", 0.0, 90.0, _heading,
                          "travel against the body's initial axis, degrees (90: sideways)",
                          default=False),
    "max_lift_m": Descriptor("max_lift_m", 0.0, 0.3, _measure("max_lift_m"),
                             "highest rise of a segment above its rest, metres", default=False),
}

PROBLEM = SnakebotProblem()
