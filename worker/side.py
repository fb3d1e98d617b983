"""The worker's side of a problem: its pure evaluation function and its model cache.

A problem's module builds its :class:`WorkerSide` (``Problem.worker``). Each evaluator is
``(text, settings, models, limits, wall_limit_s) -> EvalResult`` and never raises for a
bad genotype or a bad simulation; :class:`WorkerModels` holds the compiled models of every
problem a worker has met.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.protocol import AssetFetch
from snakebot.common.result import EvalResult
from snakebot.problems import problem_named
from snakebot.problems.base import Problem


@dataclasses.dataclass(frozen=True)
class WorkerSide:
    """What a worker needs of one problem.

    Attributes:
        evaluate: ``(text, settings, its model cache, limits, wall limit) -> result``,
            never raising for a bad genotype or a bad simulation.
        model_cache: ``(max bytes, the means to fetch bundle assets or None) -> a bounded
            cache of its compiled models``.
        model_bytes: Its share of a worker's memory for compiled models.
        mjcf: ``settings -> the MJCF text of its model`` (``snakebot model``).
    """

    evaluate: Callable[[Any, Any, Any, GenotypeLimits, float | None], EvalResult]
    model_cache: Callable[[int, AssetFetch | None], Any]
    model_bytes: int
    mjcf: Callable[[Any], str]


class WorkerModels:
    """A worker's compiled models, per problem, each problem's cache made when the worker
    first meets it, each within its problem's ``model_bytes`` (a Snakebot model with its
    data is about 16 MB, most of it the data's arena; a user's model may take more).

    Args:
        fetch_assets: The means to get bundle assets from the master (a Zenoh worker's);
            ``None`` where the settings hold them (the master's own evaluators).
    """

    def __init__(self, fetch_assets: AssetFetch | None = None) -> None:
        self._caches: dict[str, tuple[WorkerSide, Any]] = {}
        self._fetch_assets = fetch_assets

    def side(self, problem: Problem) -> tuple[WorkerSide, Any]:
        """The worker side of ``problem`` and its model cache."""
        if problem.name not in self._caches:
            side = problem.worker()
            self._caches[problem.name] = (side, side.model_cache(side.model_bytes,
                                                                 self._fetch_assets))
        return self._caches[problem.name]

    def of(self, problem: str) -> Any:
        """The model cache of the problem named ``problem``."""
        return self.side(problem_named(problem))[1]


def evaluate_document(text: str | bytes, problem: Problem, settings: Any,
                      models: WorkerModels, limits: GenotypeLimits = GenotypeLimits(),
                      wall_limit_s: float | None = None) -> EvalResult:
    """Evaluate a genotype document of ``problem`` under its settings."""
    side, cache = models.side(problem)
    return side.evaluate(text, settings, cache, limits, wall_limit_s)
