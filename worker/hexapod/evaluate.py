"""The pure evaluation function of the hexapod problem: CPG genotype in, result out.

Stage 1 (``hexapod.stage = 1``) scores the leg oscillator alone (Table 1, no physics, a few
milliseconds); stage 2 walks the robot (Table 2). Every failure is a result with a status,
as for the Snakebot: a worker never dies of its input.
"""

from __future__ import annotations

import math
import time

from snakebot.common.cpg import CpgGenotype, decode, parse
from snakebot.common.genotype import GenotypeLimits
from snakebot.common.hexapod_config import INCH, HexapodConfig
from snakebot.common.result import EvalResult, Status
from snakebot.worker.evaluate import parse_then_evaluate
from snakebot.worker.hexapod.model import HexapodModels
from snakebot.worker.hexapod.network import LEG_NAMES
from snakebot.worker.hexapod.oscillator import oscillator_score
from snakebot.worker.hexapod.trial import walk, walking_fitness


def evaluate_cpg(genotype: CpgGenotype, config: HexapodConfig, models: HexapodModels,
                 wall_limit_s: float | None = None) -> EvalResult:
    """Score a validated CPG genotype in its stage.

    Returns:
        The result; stage 1 carries the fact ``oscillator_score``, stage 2 the facts
        ``distance_in`` (L), ``turn_deg`` (T), ``direction`` and ``gait`` (the legs' phase
        pattern: ``tripod``, ``wave``, ``ripple``, ``other``, ``still``) and
        ``phase_<leg>_deg``, each leg's swing phase relative to L1, ``feet_down``, the
        mean number of feet on the ground (a tripod keeps about three), ``static_share``
        (statically stable share of the walk), ``airborne_share`` (no foot down) and
        ``duty_<leg>``, each leg's duty factor (the share of the walk its foot touches the
        ground: Cully et al.'s behaviour descriptor).
    """
    started = time.monotonic()
    params = decode(genotype)
    if config.stage == 1:
        score = oscillator_score(params, config.rate, config.oscillator_steps,
                                 config.initial_seed)
        return EvalResult(status=Status.OK, fitness=score,
                          wall_seconds=time.monotonic() - started,
                          facts={"stage": 1, "oscillator_score": score})
    deadline = None if wall_limit_s is None else started + wall_limit_s
    try:
        result = walk(params, config, models.get(config), deadline)
    except (ValueError, RuntimeError, FloatingPointError, MemoryError) as exc:
        return EvalResult.failure(Status.ERROR, f"{type(exc).__name__}: {exc}",
                                  wall_seconds=time.monotonic() - started)
    if result.status is not Status.OK:
        return EvalResult(status=result.status, error=result.error,
                          sim_seconds=result.sim_seconds,
                          wall_seconds=time.monotonic() - started, com_path=result.body_path)
    dx, dy = (result.body_path[-1, :2] - result.body_path[0, :2]).tolist()
    return EvalResult(
        status=Status.OK, fitness=walking_fitness(result, config),
        displacement_m=math.hypot(dx, dy),
        heading_deg=math.degrees(math.atan2(abs(dy), dx)) if dx or dy else 0.0,
        sim_seconds=result.sim_seconds, wall_seconds=time.monotonic() - started,
        facts={"stage": 2, "distance_in": round(result.distance_in, 4),
               "turn_deg": round(result.turn_deg, 4),
               "direction": "forward" if result.distance_in >= 0 else "backward",
               "gait": result.gait, "oscillating": result.oscillating,
               "feet_down": round(float(result.contacts.sum(axis=1).mean()), 2),
               "static_share": round(result.static_share, 3),
               "airborne_share": round(result.airborne_share, 3),
               **{f"phase_{leg}_deg": round(phase, 1)
                  for leg, phase in zip(LEG_NAMES, result.phases_deg, strict=True)},
               **{f"duty_{leg}": round(float(duty), 4)
                  for leg, duty in zip(LEG_NAMES, result.contacts.mean(axis=0), strict=True)}},
        com_path=result.body_path)


def evaluate_cpg_xml(text: str | bytes, config: HexapodConfig, models: HexapodModels,
                     limits: GenotypeLimits = GenotypeLimits(),
                     wall_limit_s: float | None = None) -> EvalResult:
    """Parse, validate and score a CPG genotype document (untrusted).

    Returns:
        The result; an invalid document gives status ``invalid_genotype`` and the reason.
    """
    return parse_then_evaluate(
        text, lambda document: parse(document, limits),
        lambda genotype: evaluate_cpg(genotype, config, models, wall_limit_s))


__all__ = ["INCH", "evaluate_cpg", "evaluate_cpg_xml"]
