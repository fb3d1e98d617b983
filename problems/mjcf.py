"""A user's own MuJoCo robot, driven by the Snakebot's kind of program (``<genotype>``
documents without range finders: GenH drives the even actuators, GenV the odd ones,
``segment`` reads the actuator's index); ``[mjcf]`` and ``[gp]`` (docs/mjcf.md)."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from snakebot.common.gp_config import GPConfig
from snakebot.common.mjcf_config import MjcfConfig, model_ready
from snakebot.common.result import EvalResult
from snakebot.common.settings import ConfigError, Settings
from snakebot.problems.base import GenotypeCodec

if TYPE_CHECKING:
    from snakebot.analysis.views import Views
    from snakebot.common.config import Config
    from snakebot.master.search import Search
    from snakebot.worker.side import WorkerSide

MODEL_BYTES = 16 * 1024 * 1024  # its share of a worker's 128 MB of compiled models


class MjcfProblem(GenotypeCodec):
    """A user's robot (see the module docstring)."""

    name = "mjcf"
    summary = "a MuJoCo robot of your own (--set problem.model=FILE.xml)"
    settings_section = "mjcf"
    settings_type: type[Settings] = MjcfConfig
    params_section = "gp"
    params_type: type[Any] = GPConfig
    gait_classes: tuple[str, ...] = ("still", "moving")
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
        """The config with ``problem.model``'s text read into ``mjcf.model_xml`` (where that
        is still empty), so that a run's ``config.toml`` holds the model it ran, not its
        path (:meth:`ready` then compiles it, before a run starts).

        Raises:
            ConfigError: When the file cannot be read, or the model is refused.
        """
        settings = self.settings(config)
        if not config.problem.model or settings.model_xml:
            return config
        path = Path(config.problem.model)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"cannot read the model {path}: {exc}") from None
        try:
            return config.with_section(self.settings_section,
                                       dataclasses.replace(settings, model_xml=text))
        except ValueError as exc:
            raise ConfigError(f"the model {path}: {exc}") from None

    def ready(self, settings: MjcfConfig) -> None:
        """Compile the model once.

        Raises:
            ModelError: (a ``ValueError``) when it cannot be driven.
        """
        model_ready(settings)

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

        return WorkerSide(evaluate_mjcf_xml, lambda size: MjcfModels(max_bytes=size),
                          MODEL_BYTES, lambda settings: settings.model_xml)

    def views(self) -> Views:
        """Replays and the report's root path."""
        from snakebot.analysis.best_sections import mjcf_best
        from snakebot.analysis.motion import mjcf_motion
        from snakebot.analysis.views import Views

        return Views(mjcf_motion, "distance travelled (m)", True, False, mjcf_best)


PROBLEM = MjcfProblem()
