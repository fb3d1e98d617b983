"""A fourth problem, kept in the tests: a planar two-link arm whose two joints the GP's
programs drive, scored by how far its tip travels. It is one module and one registry line
(``SNAKEBOT_PROBLEMS=tests.problems.twolink``): every role finds all it needs here.

No physics engine: the tip's path is the arm's forward kinematics over the program's joint
angles, so a trial costs microseconds and any test can evaluate thousands.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from snakebot.common.gp_config import GPConfig
from snakebot.common.result import EvalResult, Status
from snakebot.common.settings import Settings, check_bounds
from snakebot.problems.base import GenotypeCodec

BOUNDS = {"duration": (0.04, 60.0), "control_dt": (0.001, 1.0), "timestep": (0.001, 1.0),
          "link_m": (0.01, 10.0)}


@dataclasses.dataclass(frozen=True)
class TwoLinkConfig(Settings):
    """``[twolink]``: the arm and its trial.

    Attributes:
        duration: Trial length, seconds.
        control_dt: Seconds between two joint-angle samples.
        timestep: The same (there is no physics between samples).
        link_m: Length of each link, metres.
    """

    duration: float = 2.0
    control_dt: float = 0.04
    timestep: float = 0.04
    link_m: float = 0.5

    def __post_init__(self) -> None:
        check_bounds(self, "twolink", BOUNDS)


def tip_path(angles: np.ndarray, link_m: float) -> np.ndarray:
    """The tip's (x, y) at every sample of the two joint angles, shape (samples, 2)."""
    first = angles[:, 0]
    second = first + angles[:, 1]
    return link_m * np.stack([np.cos(first) + np.cos(second),
                              np.sin(first) + np.sin(second)], axis=1)


def evaluate(text: str | bytes, settings: TwoLinkConfig, models: Any, limits: Any,
             wall_limit_s: float | None) -> EvalResult:
    """The tip's path length over the trial; never raises for a bad document."""
    from snakebot.common.compiler import compile_genotype
    from snakebot.worker.evaluate import parse_then_evaluate

    def trial(genotype: Any) -> EvalResult:
        started = time.monotonic()
        steps = round(settings.duration / settings.control_dt)
        times = (np.arange(steps + 1) * settings.control_dt).reshape(-1, 1)
        joints = np.arange(2, dtype=float).reshape(1, -1)
        gen_h, _gen_v = compile_genotype(genotype).angles(times, joints)
        angles = np.nan_to_num(np.clip(np.broadcast_to(gen_h, (steps + 1, 2)), -3.0, 3.0))
        tip = tip_path(angles, settings.link_m)
        travel = float(np.linalg.norm(np.diff(tip, axis=0), axis=1).sum())
        return EvalResult(Status.OK, fitness=travel, displacement_m=travel,
                          sim_seconds=settings.duration,
                          wall_seconds=time.monotonic() - started,
                          facts={"gait": "moving" if travel > 0.01 else "still",
                                 "tip_x": float(tip[-1, 0]), "tip_y": float(tip[-1, 1])})

    return parse_then_evaluate(text, lambda document: PROBLEM.parse_document(document, limits)[0],
                               trial)


class TwoLinkProblem(GenotypeCodec):
    """The two-link arm (see the module docstring)."""

    name = "twolink"
    summary = "a two-link arm whose tip the GP moves (a test problem)"
    settings_section = "twolink"
    settings_type: type[Settings] = TwoLinkConfig
    params_section = "gp"
    params_type: type[Any] = GPConfig
    gait_classes: tuple[str, ...] = ("still", "moving")
    uses_model_file = False

    def settings(self, config: Any) -> TwoLinkConfig:
        """``[twolink]``."""
        return config.section(self.settings_section)

    def params(self, config: Any) -> GPConfig:
        """``[gp]``."""
        return config.section(self.params_section)

    def resolve(self, config: Any) -> Any:
        """Nothing to read."""
        return config

    def ready(self, settings: Any) -> None:
        """Every valid ``[twolink]`` can start a run."""

    def record(self, population: Sequence[Any], results: Sequence[EvalResult],
               best_index: int) -> dict[str, Any]:
        """The best's class and the program sizes."""
        from snakebot.master.search import program_columns

        best = results[best_index]
        return {"best_gait": best.facts.get("gait") if best.ok else None,
                **program_columns(self, population, results, best_index)}

    def search(self) -> Any:
        """The GP of ``master/engine.py``."""
        from snakebot.master import engine
        from snakebot.master.search import Search

        return Search(problem=self, init=engine.init, ask=engine.ask, tell=engine.tell,
                      done=engine.done, reached_target=engine.reached_target,
                      score=engine.selection_score, record=self.record, seeded=True)

    def worker(self) -> Any:
        """:func:`evaluate`, with no models to cache."""
        from snakebot.worker.side import WorkerSide

        return WorkerSide(evaluate, lambda size, fetch: None, 0,
                          lambda settings: "<!-- the two-link arm has no MuJoCo model -->")

    def views(self) -> Any:
        """A report section of words, no replay."""
        from snakebot.analysis.views import Views

        def best_section(run: Any, out: Any) -> tuple[list[tuple[str, str]], str]:
            best = (run.summary or {}).get("best") or {}
            return [], f"<h2>Best program</h2><p>tip travel {best.get('fitness', 0):.3f} m</p>"

        return Views(None, "tip travel (m)", True, False, best_section)

    def descriptors(self) -> Any:
        """Where the tip ends: x and y, metres."""
        from snakebot.problems.base import Descriptor

        def at(key: str) -> Any:
            return lambda result: result.facts.get(key) if result.ok else None

        reach = 2 * TwoLinkConfig.link_m
        return {"tip_x": Descriptor("tip_x", -reach, reach, at("tip_x"), "tip's end x, m"),
                "tip_y": Descriptor("tip_y", -reach, reach, at("tip_y"), "tip's end y, m")}


PROBLEM = TwoLinkProblem()
