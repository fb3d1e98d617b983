"""The controller of a genotype: one choice for evaluation, replay and reports alike.

A sensorless program runs open loop from a :class:`TableController`, its whole trial's
targets computed in one vectorised call beforehand; a program that reads its range finders
(``<lrf/>`` with a ``<sensor>`` chromosome) runs closed loop, evaluated every control step
on that step's readings (:class:`snakebot.worker.sensing.SensingController`). Everything
that simulates a genotype takes its controller from :func:`controller_for`, so the gait that
is recorded or rendered is the gait that was scored.

How a program's two values become the targets of a joint's two servos is the papers'
reading, set by ``[sim]`` (docs/simulation.md): GenH drives the horizontal actuator, the
pitch hinge (``genh_drives = "pitch"``), GenV the vertical actuator, the yaw hinge; the
``time`` and ``segment`` terminals count seconds and joints from the head; values are
radians, clipped to the joint limits (or, for velocity servos, rad/s clipped to
``MAX_SERVO_VELOCITY``). :class:`Reading` holds these choices once per trial.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from snakebot.common.compiler import CompiledGenotype, compile_genotype
from snakebot.common.genotype import Genotype
from snakebot.common.sim_config import SimConfig
from snakebot.worker.model import MAX_SERVO_VELOCITY, SnakeModel
from snakebot.worker.sensing import RangeFinders, SensingController
from snakebot.worker.trial import Controller, TableController

_SCALE = {"radian": None, "degree": math.pi / 180.0}


@dataclasses.dataclass(frozen=True)
class Reading:
    """How program values become servo targets under one simulation setting.

    Attributes:
        times: What the ``time`` terminal reads at each control step, shape (T, 1).
        segments: What the ``segment`` terminal reads for each joint, shape (1, J).
        scale: Factor from the program's unit to radians (or rad/s).
        bound: Targets are clipped to [-bound, bound].
        genh_column: Column of GenH's target within a joint's pair (0 = yaw, 1 = pitch).
    """

    times: np.ndarray
    segments: np.ndarray
    scale: float
    bound: float
    genh_column: int

    @classmethod
    def of(cls, sim: SimConfig) -> Reading:
        """The reading of ``sim``."""
        steps = np.arange(sim.control_steps, dtype=np.float64)
        times = steps if sim.time_unit == "control-steps" else steps * sim.control_dt
        joints = np.arange(sim.joints, dtype=np.float64)
        segments = {"joint": joints, "turned-segment": joints + 1.0,
                    "from-tail": joints[::-1].copy()}[sim.segment_index]
        scale = sim.joint_limit if sim.angle_unit == "limit" else (_SCALE[sim.angle_unit]
                                                                   or 1.0)
        bound = sim.joint_limit if sim.servo == "position" else MAX_SERVO_VELOCITY
        return cls(times=times.reshape(-1, 1), segments=segments.reshape(1, -1),
                   scale=scale, bound=bound,
                   genh_column=1 if sim.genh_drives == "pitch" else 0)

    def targets(self, genh: np.ndarray, genv: np.ndarray, out: np.ndarray) -> np.ndarray:
        """Servo targets of the programs' values: (..., J) each into (..., 2 J) ``out``.

        Column 2 i is joint i's yaw servo, 2 i + 1 its pitch servo.
        """
        first, second = (genh, genv) if self.genh_column == 0 else (genv, genh)
        if self.scale != 1.0:
            first, second = first * self.scale, second * self.scale
        np.clip(first, -self.bound, self.bound, out=out[..., 0::2])
        np.clip(second, -self.bound, self.bound, out=out[..., 1::2])
        return out


def control_table(compiled: CompiledGenotype, sim: SimConfig) -> np.ndarray:
    """The whole trial's servo targets of a sensorless program, from one call.

    Args:
        compiled: The compiled genotype.
        sim: The trial and its reading (units, mapping, limits).

    Returns:
        A (T, 2 J) array: column 2 i is joint i's yaw target, 2 i + 1 its pitch target.
    """
    reading = Reading.of(sim)
    genh, genv = compiled.angles(reading.times, reading.segments)
    return reading.targets(genh, genv, np.empty((reading.times.shape[0], 2 * sim.joints)))


def controller_for(genotype: Genotype, snake: SnakeModel, sim: SimConfig) -> Controller:
    """The controller that drives ``genotype`` on ``snake`` (reading its workspace).

    Args:
        genotype: A validated program.
        snake: The compiled model the trial runs on.
        sim: Joint count, limits, control period and reading.

    Returns:
        A closed-loop sensing controller when the program reads its range finders, else
        the open-loop table of the whole trial.
    """
    compiled = compile_genotype(genotype)
    if genotype.uses_sensor and genotype.sensor is not None:
        finders = RangeFinders(snake, genotype.sensor, sim.joints,
                               firing_hinge="pitch" if sim.genh_drives == "pitch" else "yaw")
        return SensingController(compiled, finders, snake.workspace, sim, Reading.of(sim))
    return TableController(control_table(compiled, sim))
