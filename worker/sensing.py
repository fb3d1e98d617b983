"""Range finders and the closed-loop controller of sensing genotypes.

Every joint-bearing segment ``i`` (0..13) carries one laser range finder, fixed to it and
oriented by the genotype's shared chromosome:

- the ray lies in the segment's horizontal plane, ``orientation`` radians from the
  segment's left axis (+y in its own frame) towards its forward axis (+x, the head);
- it fires only while the angle of joint ``i``'s horizontal actuator (the hinge that GenH
  drives: pitch, in the papers' reading) exceeds ``threshold``;
- it sees only obstacles (geom group 2): the ground and the robot itself never count;
- the reading is ``(range - distance) / range`` for a hit within ``range`` metres (1 at
  contact, falling to 0 at the range), and 0 for no hit, out of range, or not firing.

Rays are cast with ``mujoco.mj_ray`` each control step. :class:`SensingController`
implements the trial's ``Controller`` interface: it reads the finders and evaluates the
program on that step's readings, vectorised over the joints, specialised to the trial's
control instants (what does not read the finders is computed once for every step:
:meth:`snakebot.common.compiler.CompiledGenotype.stepped`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from snakebot.common.compiler import CompiledGenotype
from snakebot.common.genotype import Sensor
from snakebot.common.sim_config import SimConfig
from snakebot.common.worlds import OBSTACLE_GROUP
from snakebot.worker.model import SnakeModel

if TYPE_CHECKING:
    from snakebot.worker.control import Reading


class RangeFinders:
    """The robot's range finders under one chromosome.

    Args:
        snake: The compiled model.
        sensor: The chromosome (orientation, range, threshold).
        joints: Number of joints (one finder per joint-bearing segment).
        firing_hinge: The hinge whose angle gates each finder (the horizontal actuator's:
            ``pitch`` in the papers' reading).
    """

    def __init__(self, snake: SnakeModel, sensor: Sensor, joints: int,
                 firing_hinge: str = "pitch") -> None:
        model = snake.model
        self._model = model
        self._bodies = np.array(snake.segment_bodies[:joints])
        self._gate_qpos = np.array([
            model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT,
                                                f"{firing_hinge}{j}")]
            for j in range(joints)])
        self._local = np.array([math.sin(sensor.orientation), math.cos(sensor.orientation), 0.0])
        self._range = sensor.range
        self._threshold = sensor.threshold
        self._groups = np.zeros(6, dtype=np.uint8)
        self._groups[OBSTACLE_GROUP] = 1
        self._hit = np.zeros(1, dtype=np.int32)

    def _cast(self, data: mujoco.MjData, finders: np.ndarray) -> list[float]:
        """``mj_ray``'s distance along the rays of some finders (indices; -1: no hit)."""
        bodies = self._bodies[finders]
        directions = data.xmat[bodies].reshape(-1, 3, 3) @ self._local
        origins = data.xpos[bodies]
        model, groups, hit, ray = self._model, self._groups, self._hit, mujoco.mj_ray
        return [ray(model, data, origins[row], directions[row], groups, 1, -1, hit)
                for row in range(len(bodies))]

    def distances(self, data: mujoco.MjData) -> np.ndarray:
        """Distance to the first obstacle along each finder's ray (inf: none)."""
        found = np.array(self._cast(data, np.arange(len(self._bodies))))
        return np.where(found >= 0, found, np.inf)

    def readings(self, data: mujoco.MjData) -> np.ndarray:
        """Each finder's reading now (see the module docstring): rays are cast for the
        firing finders only, the others read 0 whatever they would see."""
        out = np.zeros(len(self._bodies))
        firing = np.flatnonzero(data.qpos[self._gate_qpos] > self._threshold)
        reach = self._range
        for index, distance in zip(firing.tolist(), self._cast(data, firing), strict=True):
            if 0 <= distance <= reach:
                out[index] = (reach - distance) / reach
        return out


class SensingController:
    """Closed-loop control: the program evaluated every step on that step's readings.

    Args:
        compiled: The compiled genotype.
        finders: The range finders.
        data: The ``MjData`` the trial steps (its current state is read).
        sim: Joint count.
        reading: How the program's values become servo targets (units, mapping, limits).
    """

    def __init__(self, compiled: CompiledGenotype, finders: RangeFinders, data: mujoco.MjData,
                 sim: SimConfig, reading: Reading) -> None:
        self._program = compiled.stepped(reading.times, reading.segments)
        self._finders, self._data = finders, data
        self._reading = reading
        self._targets = np.empty(2 * sim.joints)

    def targets(self, step: int, sim_time: float) -> np.ndarray:
        """Targets for this step from the current readings."""
        readings = self._finders.readings(self._data).reshape(1, -1)
        h, v = self._program.angles(step, lrf=readings)
        return self._reading.targets(h[0], v[0], self._targets)
