"""The pure evaluation function of a worker: genotype in, :class:`EvalResult` out.

Nothing here raises for a bad genotype or a bad simulation: every failure becomes a result
with a status and a message, so a worker never dies of its input.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from snakebot.common.genotype import Genotype, GenotypeError, GenotypeLimits, parse
from snakebot.common.result import EvalResult, Status
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import controller_for
from snakebot.worker.fitness import measure
from snakebot.worker.gait import measure_gait
from snakebot.worker.model import ModelCache, SnakeModel
from snakebot.worker.trial import TrialOutcome, run_trial


def evaluate_genotype(genotype: Genotype, sim: SimConfig, models: ModelCache,
                      wall_limit_s: float | None = None) -> EvalResult:
    """Simulate a validated genotype and score it.

    The controller is :func:`snakebot.worker.control.controller_for`'s: open loop from a
    precomputed table, or closed loop for a program that reads its range finders.

    Args:
        genotype: A validated program.
        sim: Model and trial parameters.
        models: The worker's compiled models.
        wall_limit_s: Stop the trial (status ``timeout``) after this many wall seconds.

    Returns:
        The result; ``status`` says whether it is usable.
    """
    started = time.monotonic()
    deadline = None if wall_limit_s is None else started + wall_limit_s
    try:
        snake = models.get(sim)
        outcome = run_trial(snake, sim, controller_for(genotype, snake, sim), deadline=deadline)
    except (ValueError, RuntimeError, FloatingPointError, MemoryError, RecursionError) as exc:
        return EvalResult.failure(Status.ERROR, f"{type(exc).__name__}: {exc}",
                                  wall_seconds=time.monotonic() - started)
    return score_outcome(outcome, snake, sim, time.monotonic() - started)


def score_outcome(outcome: TrialOutcome, snake: SnakeModel, sim: SimConfig,
                  wall_seconds: float) -> EvalResult:
    """The result of a trial: its fitness, facts and gait measures when it ended ``ok``,
    else its status and why (any engine's trial, scored the same way).

    Args:
        outcome: The trial.
        snake: The model it ran on (its sensor layout).
        sim: The world's fitness rule, body size, control period.
        wall_seconds: What the trial cost in wall-clock time.

    Returns:
        The result.
    """
    if outcome.status is not Status.OK:
        return EvalResult(status=outcome.status, sim_seconds=outcome.sim_seconds,
                          wall_seconds=wall_seconds, error=outcome.error,
                          com_path=outcome.com_path)
    movement = measure(outcome.com_path, sim)
    gait = measure_gait(outcome.com_path, outcome.sensor_path, snake, sim)
    return EvalResult(status=Status.OK, fitness=movement.fitness,
                      displacement_m=movement.displacement_m, heading_deg=movement.heading_deg,
                      sim_seconds=outcome.sim_seconds, wall_seconds=wall_seconds,
                      facts=movement.facts, gait=gait, com_path=outcome.com_path)


def evaluate_xml(text: str | bytes, sim: SimConfig, models: ModelCache,
                 limits: GenotypeLimits = GenotypeLimits(),
                 wall_limit_s: float | None = None) -> EvalResult:
    """Parse, validate, simulate and score a genotype document.

    Args:
        text: The genotype XML (untrusted).
        sim: Model and trial parameters.
        models: The worker's compiled models.
        limits: Document bounds.
        wall_limit_s: Wall-clock bound of the trial.

    Returns:
        The result; an invalid document gives status ``invalid_genotype`` and the reason.
    """
    return parse_then_evaluate(
        text, lambda document: parse(document, limits),
        lambda genotype: evaluate_genotype(genotype, sim, models, wall_limit_s))


def parse_then_evaluate(text: str | bytes, parse_text: Callable[[str | bytes], Any],
                        evaluate: Callable[[Any], EvalResult]) -> EvalResult:
    """Any problem's untrusted document in, a result out: a document ``parse_text``
    refuses (``GenotypeError``) is an ``invalid_genotype`` result naming why, never an
    exception; a valid one is evaluated."""
    started = time.monotonic()
    try:
        genotype = parse_text(text)
    except GenotypeError as exc:
        return EvalResult.failure(Status.INVALID_GENOTYPE, str(exc),
                                  wall_seconds=time.monotonic() - started)
    return evaluate(genotype)
