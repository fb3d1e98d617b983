"""The code a local pool process runs: the pure evaluate function and its per-process state.

Each spawned process calls :func:`initialise` once; its model cache then lives for the life
of that process, so each model is compiled once per worker.
"""

from __future__ import annotations

import dataclasses
import signal
from typing import Any

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.result import EvalResult
from snakebot.problems import problem_named
from snakebot.problems.base import Problem
from snakebot.worker.side import WorkerModels, evaluate_document


@dataclasses.dataclass(frozen=True)
class _WorkerContext:
    problem: Problem
    settings: Any
    limits: GenotypeLimits
    wall_limit_s: float | None
    models: WorkerModels


_context: list[_WorkerContext] = []  # one entry, set once per pool process


def initialise(problem: str, settings: Any, limits: GenotypeLimits,
               wall_limit_s: float | None) -> None:
    """Set up a pool process: its problem, settings and model cache; Ctrl-C is the
    master's to handle."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _context.clear()
    _context.append(_WorkerContext(problem_named(problem), settings, limits, wall_limit_s,
                                   WorkerModels()))


def without_path(result: EvalResult) -> EvalResult:
    """The result without its centre-of-mass path (cheaper to send and keep)."""
    return dataclasses.replace(result, com_path=None)


def evaluate(document: str, settings: Any = None) -> EvalResult:
    """Evaluate one genotype document in this pool process (under ``settings`` if given,
    else the pool's own)."""
    context = _context[0]
    return without_path(evaluate_document(document, context.problem,
                                          settings or context.settings, context.models,
                                          context.limits, context.wall_limit_s))
