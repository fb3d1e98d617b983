"""A user's own MuJoCo robot, driven by the Snakebot's kind of program (``<genotype>``
documents without range finders: GenH drives the even outputs, GenV the odd ones,
``segment`` reads the output pair's index); ``[mjcf]`` and ``[gp]`` (docs/mjcf.md)."""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from snakebot.common.gp_config import GPConfig
from snakebot.common.mjcf_config import MjcfConfig, encode_assets
from snakebot.common.mjcf_rules import ModelError
from snakebot.common.result import EvalResult
from snakebot.common.settings import ConfigError, Settings
from snakebot.problems.base import Descriptor, GenotypeCodec

if TYPE_CHECKING:
    from snakebot.analysis.views import Views
    from snakebot.common.config import Config
    from snakebot.master.search import Search
    from snakebot.worker.side import WorkerSide

MODEL_BYTES = 320 * 1024 * 1024  # compiled user models a worker keeps (a dog: 125 MB)


class MjcfProblem(GenotypeCodec):
    """A user's robot (see the module docstring)."""

    name = "mjcf"
    summary = "a MuJoCo robot of your own (--set problem.model=FILE.xml)"
    settings_section = "mjcf"
    settings_type: type[Settings] = MjcfConfig
    params_section = "gp"
    params_type: type[Any] = GPConfig
    gait_classes: tuple[str, ...] = ("still", "moving", "fell")
    uses_model_file = True

    def settings(self, config: Config) -> MjcfConfig:
        """``[mjcf]``."""
        settings: MjcfConfig = config.section(self.settings_section)
        return settings

    def params(self, config: Config) -> GPConfig:
        """``[gp]``."""
        params: GPConfig = config.section(self.params_section)
        return params

    def resolve(self, config: Config) -> Config:
        """The config with ``problem.model``'s file read into a bundle (``mjcf.model_xml``
        and ``mjcf.model_assets``; ``master/model_files.py``) where the model is still
        empty, so that a run's ``config.toml`` holds the model it ran, not its path
        (:meth:`ready` then compiles it, before a run starts).

        Raises:
            ConfigError: When a file cannot be read, or the model is refused.
        """
        from snakebot.master.model_files import load_bundle

        settings = self.settings(config)
        if not config.problem.model or settings.model_xml:
            return config
        path = Path(config.problem.model)
        try:
            text, assets = load_bundle(path)
            bundled = dataclasses.replace(settings, model_xml=text,
                                          model_assets=encode_assets(assets))
        except ValueError as exc:  # a ModelError, or a section's check
            raise ConfigError(f"problem.model: {exc}") from None
        return config.with_section(self.settings_section, bundled)

    def ready(self, settings: MjcfConfig) -> None:
        """Compile the model once, and warn of the actuators the program leaves at 0.

        Raises:
            ModelError: (a ``ValueError``) when it cannot be driven.
        """
        from snakebot.worker.mjcf import build_robot

        if not settings.model_xml:
            raise ModelError("no model: give one with --problem mjcf --set "
                             "problem.model=FILE.xml")
        robot = build_robot(settings)
        if robot.drive.idle:
            warnings.warn(f"mjcf: the program drives {len(robot.drive.actuators)} of the "
                          f"model's {robot.model.nu} actuators; left at 0: "
                          f"{', '.join(robot.drive.idle)}", stacklevel=2)

    def record(self, population: Sequence[Any], results: Sequence[EvalResult],
               best_index: int) -> dict[str, Any]:
        """Its log columns: the best's class (still, moving), the classes, program sizes."""
        from snakebot.master.search import program_columns

        best = results[best_index]
        return {"best_gait": best.facts.get("gait") if best.ok else None,
                **program_columns(self, population, results, best_index)}

    def search(self) -> Search:
        """The GP of ``master/engine.py``, as the Snakebot's."""
        from snakebot.master import engine
        from snakebot.master.search import Search
        from snakebot.master.selection import selection_score

        return Search(problem=self, init=engine.init, ask=engine.ask, tell=engine.tell,
                      done=engine.done, reached_target=engine.reached_target,
                      score=selection_score, record=self.record, seeded=True)

    def worker(self) -> WorkerSide:
        """``worker/mjcf.py``: the model compiled from the text the request carries."""
        from snakebot.worker.mjcf import MjcfModels, evaluate_mjcf_xml
        from snakebot.worker.side import WorkerSide

        return WorkerSide(evaluate_mjcf_xml,
                          lambda size, fetch: MjcfModels(max_bytes=size, fetch=fetch),
                          MODEL_BYTES, lambda settings: settings.model_xml)

    def views(self) -> Views:
        """Replays and the report's root path."""
        from snakebot.analysis.best_sections import mjcf_best
        from snakebot.analysis.motion import mjcf_motion
        from snakebot.analysis.views import Views

        return Views(mjcf_motion, "fitness (by default the distance travelled, m)", True,
                     False, mjcf_best)

    def descriptors(self) -> Mapping[str, Descriptor]:
        """What any robot's trial gives: where the tracked body went (its heading and how
        far), and how long it stayed healthy."""
        return DESCRIPTORS


def _heading(result: EvalResult) -> float | None:
    return result.heading_deg if result.ok else None


def _travel(result: EvalResult) -> float | None:
    return result.displacement_m if result.ok else None


def _healthy(result: EvalResult) -> float | None:
    value = result.facts.get("healthy_s") if result.ok else None
    return float(value) if isinstance(value, (int, float)) and result.sim_seconds else None


DESCRIPTORS: Mapping[str, Descriptor] = {
    "heading": Descriptor("heading", 0.0, 180.0, _heading,
                          "the tracked body's heading of travel from +x, degrees"),
    "travel_m": Descriptor("travel_m", 0.0, 5.0, _travel,
                           "the tracked body's travel over the ground, metres"),
    "healthy_s": Descriptor("healthy_s", 0.0, 8.0, _healthy, "healthy seconds of the trial",
                            default=False),
}

PROBLEM = MjcfProblem()
