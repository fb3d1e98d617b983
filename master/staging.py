"""The stages of a run, and what passes from one stage to the next (incremental GP).

An unstaged run is a single stage with the run's own config. A staged run (``[[stages]]``)
has one resolved config per stage (:func:`snakebot.common.config.for_stage`). A stage ends
after its own number of generations, or earlier at its target when it stops at targets;
the next stage then starts from the previous stage's population: all of it re-evaluated in
the new settings (``carry = "population"``), or its k best seeding a new initial
population, canonically or by transposition (``carry = "best"``). The generation count runs
on across stages.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from snakebot.common.config import Config, for_stage
from snakebot.common.stages import StageConfig
from snakebot.master import engine


@dataclasses.dataclass(frozen=True)
class Stage:
    """One stage of a run.

    Attributes:
        index: Its position (0 = first).
        name: Its name (``""`` for an unstaged run).
        generations: How many generations it may run.
        config: The resolved config its generations run under.
        spec: Its ``[[stages]]`` table (``None`` for an unstaged run).
    """

    index: int
    name: str
    generations: int
    config: Config
    spec: StageConfig | None


def stages_of(config: Config, generations: int | None = None) -> list[Stage]:
    """The stages of a run: one per ``[[stages]]`` table, or the run itself.

    Args:
        config: The run's config.
        generations: The budget of an unstaged run (default: ``gp.generations``).

    Raises:
        ConfigError: When a stage's overrides are refused.
    """
    if not config.stages:
        return [Stage(0, "", config.gp.generations if generations is None else generations,
                      config, None)]
    return [Stage(index, spec.name, spec.generations, for_stage(config, index), spec)
            for index, spec in enumerate(config.stages)]


def stage_params(params: Any, stage: Stage, start: int) -> Any:
    """A stage's engine parameters with ``generations`` = the generation at which it ends."""
    return dataclasses.replace(params, generations=start + stage.generations)


def carried(state: engine.SearchState[Any], stage: Stage) -> list[engine.Individual[Any]]:
    """The individuals of the stage before ``stage`` that seed it (the whole population, or
    its ``seeds`` best), with the fitness they had there."""
    spec = stage.spec
    if spec is None:
        raise ValueError("only a later stage of a staged run is entered")
    if spec.carry == "population":
        return list(state.parents[:stage.config.gp.population])
    return engine.best_of(state, spec.seeds)


def enter(state: engine.SearchState[Any], stage: Stage) -> engine.SearchState[Any]:
    """The state at the start of ``stage``, from the last state of the stage before it."""
    if stage.spec is None:
        raise ValueError("only a stage of [[stages]] is entered")
    seeds = [individual.genotype for individual in carried(state, stage)]
    method = "canonical" if stage.spec.carry == "population" else stage.spec.method
    return engine.restart(state, seeds, method)
