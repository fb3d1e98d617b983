"""Fitness and the trial's facts from its centre-of-mass path, by the world's own rules."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from snakebot.common.sim_config import SimConfig
from snakebot.common.worlds import WORLDS, Facts


@dataclasses.dataclass(frozen=True)
class Movement:
    """How far and which way the robot went, and what that scores.

    Attributes:
        displacement_m: Ground-plane distance from the first to the last centre of mass.
        heading_deg: Angle of that displacement to the initial head direction (+x),
            0..180 degrees: 0 = head first, 180 = tail first, 90 = sideways.
        fitness: The world's fitness rule applied to the path (see
            :mod:`snakebot.common.worlds`): 50 x distance / body length on open ground.
        facts: The world's facts of the trial (``left_pen``...), empty for most worlds.
    """

    displacement_m: float
    heading_deg: float
    fitness: float
    facts: Facts = dataclasses.field(default_factory=dict)


def measure(com_path: np.ndarray, sim: SimConfig) -> Movement:
    """Displacement, heading, fitness and facts of a complete path.

    Args:
        com_path: Centre-of-mass positions, shape (n, 3), first and last rows finite.
        sim: Gives the world, the body length and the fitness direction.

    Returns:
        The movement.
    """
    dx, dy = (com_path[-1, :2] - com_path[0, :2]).tolist()
    distance = math.hypot(dx, dy)
    heading = math.degrees(math.atan2(abs(dy), dx)) if distance > 0 else 0.0
    world = WORLDS[sim.env]
    return Movement(displacement_m=distance, heading_deg=heading,
                    fitness=world.fitness(com_path, sim), facts=dict(world.facts(com_path, sim)))
