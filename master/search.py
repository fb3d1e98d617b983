"""The master's side of a problem: its search engine, as the evolution loop drives it.

A :class:`Search` bundles a problem's pure ask/tell engine (the GP of ``master/engine.py``,
the GA of ``master/ga.py``, or one of your own) with what the loop needs around it: how its
state changes the evaluation settings (the hexapod's phase) and its own columns of the
generation log. A problem's module builds it (``Problem.search``); everything else
(evaluators, dispatcher, cache, islands, checkpoints, run directories, campaigns, reports)
is shared.
"""

from __future__ import annotations

import collections
import dataclasses
import statistics
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from snakebot.common.config import Config
from snakebot.common.result import EvalResult
from snakebot.master.engine import SearchState

if TYPE_CHECKING:
    from snakebot.problems.base import Problem


@dataclasses.dataclass(frozen=True)
class Search:
    """What the evolution loop needs of a problem's engine.

    Attributes:
        problem: The problem (its genotype codec and settings section).
        init: ``(params, seeds, seeding) -> state`` of a new run.
        ask: ``(state, params, rng) -> population``.
        tell: ``(state, params, population, fitness) -> state``.
        done: ``(state, params) -> bool``.
        reached_target: ``(state, params) -> bool``.
        score: ``(fitness, genotype, params) -> selection score`` (of immigrants).
        adjust: ``(settings, state) -> the settings a generation is evaluated under``.
        record: ``(population, results, best index) -> the problem's log columns``.
        seeded: Whether the engine takes seeds and stages.
        own_columns: The columns of ``record`` a campaign keeps beside the shared ones
            (``master.campaign.LOG_COLUMNS``).
        counts: ``(a run's per-generation columns, generation) -> bool``: whether that
            generation's best may count as a success (the hexapod's oscillator phase
            scores no walking, so it never does).
    """

    problem: Problem
    init: Callable[[Any, Sequence[Any], str], SearchState[Any]]
    ask: Callable[..., list[Any]]
    tell: Callable[..., SearchState[Any]]
    done: Callable[[SearchState[Any], Any], bool]
    reached_target: Callable[[SearchState[Any], Any], bool]
    score: Callable[[float | None, Any, Any], float]
    record: Callable[[Sequence[Any], Sequence[EvalResult], int], dict[str, Any]]
    seeded: bool
    adjust: Callable[[Any, SearchState[Any]], Any] = lambda settings, state: settings
    own_columns: tuple[str, ...] = ()
    counts: Callable[[Mapping[str, Sequence[Any]], int], bool] = lambda columns, generation: True

    def params(self, config: Config) -> Any:
        """The engine's parameters in a config (its problem's ``params_section``)."""
        return self.problem.params(config)

    @property
    def section(self) -> str:
        """The config section of the engine's parameters (``gp``, ``ga``)."""
        return self.problem.params_section

    @property
    def summary(self) -> str:
        """What the engine evolves, in a few words (help texts)."""
        return self.problem.summary


def program_columns(problem: Problem, population: Sequence[Any], results: Sequence[EvalResult],
                    best_index: int) -> dict[str, Any]:
    """The log columns of a population of programs of varying size: the best's size, the
    mean size, and how many results fall in each gait class their facts name."""
    return {
        "gaits": dict(collections.Counter(r.facts["gait"] for r in results
                                          if r.ok and "gait" in r.facts)),
        "best_nodes": problem.size(population[best_index]),
        "mean_nodes": statistics.fmean(problem.size(g) for g in population),
    }


def search_of(config: Config) -> Search:
    """The search engine of a config's problem."""
    from snakebot.problems import problem_of

    return problem_of(config).search()
