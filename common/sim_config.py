"""The Snakebot's evaluation settings, the ``[sim]`` section: its model, its trial and the
papers' open readings (docs/simulation.md).

The settings travel under four names, one per form: ``sim`` (a :class:`SimConfig`),
``sim_map`` (its plain mapping of ``[sim]`` keys, as a request carries it), ``sim_key`` (the
canonical text the fitness cache keys on) and ``sim_digest`` (a short hash of that text,
which migrant documents carry).
"""

from __future__ import annotations

import dataclasses
import math
import types
from collections.abc import Mapping

from snakebot.common.damage import DamageError, parse_damage
from snakebot.common.settings import (
    MAX_BODY_STEPS,
    MAX_CONTROL_STEPS,
    MAX_PHYSICS_STEPS,
    ConfigError,
    Settings,
    check_bounds,
    require,
)
from snakebot.common.worlds import WORLDS


def _require(condition: bool, message: str) -> None:
    require(condition, message, ConfigError)


# The open readings of the papers, as [sim] choices (docs/simulation.md): the first of
# each is the default.
READINGS: Mapping[str, tuple[str, ...]] = types.MappingProxyType({
    "genh_drives": ("pitch", "yaw"),
    "hinge_order": ("yaw-pitch", "pitch-yaw"),
    "servo": ("position", "velocity"),
    "time_unit": ("seconds", "control-steps"),
    "segment_index": ("joint", "turned-segment", "from-tail"),
    "angle_unit": ("radian", "degree", "limit"),
})


# Bounds of every numeric [sim] setting (docs/protocol.md): checked before anything is
# computed from the values, so that an untrusted request cannot overflow, hang or build a
# huge model.
SIM_BOUNDS: Mapping[str, tuple[float, float]] = types.MappingProxyType({
    "segments": (2, 64), "diameter": (0.01, 1.0), "segment_mass": (0.001, 100.0),
    "joint_limit_deg": (0.01, 180.0), "kp": (0.001, 1e5), "torque_limit": (0.001, 1e4),
    "armature": (0.0, 100.0), "damping": (0.0, 1e4),
    "no_load_speed": (0.0, 1e4), "friction": (0.0, 10.0),
    "timestep": (1e-5, 0.1), "control_dt": (1e-5, 1.0), "duration": (0.001, 3600.0),
    "kv": (0.001, 1e4), "env_seed": (0, 2**32 - 1), "pen_height_quarters": (0, 64),
    "field_scale": (0.1, 10.0), "corridor_length": (0.5, 100.0), "corridor_width": (1.0, 40.0),
    "max_com_speed": (0.001, 1e4), "max_com_height": (0.001, 1e3),
})


@dataclasses.dataclass(frozen=True)
class SimConfig(Settings):
    """The Snakebot model and its trial.

    Defaults are the brief's measured ones (MuJoCo, 8 ms step, middle-rooted chain).

    Attributes:
        segments: Number of spherical segments (joints = segments - 1).
        diameter: Segment diameter in metres.
        segment_mass: Mass of one segment in kg.
        joint_limit_deg: Symmetric limit of every hinge, in degrees.
        kp: Position-servo gain in N m/rad.
        torque_limit: Servo torque limit in N m.
        armature: Joint armature (reflected rotor inertia) in kg m^2.
        damping: Joint damping in N m s/rad (gear friction and, unless ``no_load_speed``
            is set, the servo's back-EMF: a servo saturating at ``torque_limit`` turns at
            most at ``torque_limit / damping``, 6 rad/s at the defaults).
        no_load_speed: The servos' no-load speed in rad/s, as a servo's datasheet gives it
            (0 = not set). Set, every driven joint's damping becomes ``torque_limit /
            no_load_speed`` in place of ``damping``: at saturation a servo's torque falls
            linearly from ``torque_limit`` at rest to zero at this speed, the torque-speed
            line of a DC motor at full voltage (docs/simulation.md). The joints of dead
            actuators keep ``damping``.
        friction: Sliding friction coefficient of every contact.
        timestep: Physics step in seconds.
        control_dt: Controller period in seconds (a multiple of ``timestep``).
        duration: Trial length in simulated seconds.
        integrator: MuJoCo integrator name.
        solver: MuJoCo constraint solver name.
        self_collision: Segments that are not neighbours collide with each other (a solid
            robot); off, the body may pass through itself.
        genh_drives: The hinge that GenH (``<horizontal>``) drives: ``pitch``, the papers'
            horizontal actuator (a horizontal axis, turning the next segment in the
            vertical plane), or ``yaw`` (the reading of this project before 2026-12-13).
            GenV (``<vertical>``) drives the other hinge.
        hinge_order: Which hinge of a universal joint comes first from segment i:
            ``yaw-pitch`` (R = Rz(yaw) Ry(pitch)) or ``pitch-yaw``.
        servo: ``position`` (the program's value is a target angle) or ``velocity`` (a
            target angular velocity, rad/s, an alternative reading of the papers).
        kv: Velocity-servo gain in N m s/rad (``servo = "velocity"`` only).
        time_unit: What the ``time`` terminal counts: ``seconds`` or ``control-steps``.
        segment_index: What the ``segment`` terminal counts: ``joint`` (0..J-1 from the
            head), ``turned-segment`` (1..J: the segment the joint turns) or ``from-tail``
            (0..J-1 from the tail).
        angle_unit: The unit of the program's value: ``radian``, ``degree``, or ``limit``
            (1 = the joint limit).
        forward_only: Fitness counts displacement along the head direction only.
        env: The world, a name of :data:`snakebot.common.worlds.WORLDS` (see
            docs/environments.md).
        env_seed: Seed of the environment's layout (the same seed, the same world).
        pen_height_quarters: Height of the ``pen`` walls in quarter segment diameters.
        field_scale: Size of the ``terrain`` and ``obstacles`` fields of boxes against
            their papers' layouts here (6 x 6 m and 8 x 8 m at 1); the number of boxes
            grows with the area, so the density stays the same.
        corridor_length: Metres of the ``corridor`` ahead of the start to clear (fitness
            120); its walls, large obstacles and small boxes are laid out along it.
        corridor_width: Width of the ``corridor`` between its walls, in segment diameters
            (5 = the layout of the 2012 paper's runs here; a body length is 15). Its large
            obstacles reach from a wall to the midline whatever the width, and its small
            boxes keep their density (their number grows with the width).
        corridor_blocks: The corridor's large obstacles are there.
        corridor_boxes: The corridor's small boxes are there.
        damage: Damage of this trial (see common/damage.py), "" = intact.
        max_com_speed: Centre-of-mass speed in m/s above which the state counts as diverged.
        max_com_height: Centre-of-mass height in metres above which it counts as diverged.
    """

    segments: int = 15
    diameter: float = 0.1
    segment_mass: float = 0.5
    joint_limit_deg: float = 45.0
    kp: float = 50.0
    torque_limit: float = 3.0
    armature: float = 0.05
    damping: float = 0.5
    no_load_speed: float = 0.0
    friction: float = 1.0
    timestep: float = 0.008
    control_dt: float = 0.04
    duration: float = 16.0
    integrator: str = "implicitfast"
    solver: str = "Newton"
    self_collision: bool = True
    genh_drives: str = "pitch"
    hinge_order: str = "yaw-pitch"
    servo: str = "position"
    kv: float = 5.0
    time_unit: str = "seconds"
    segment_index: str = "joint"
    angle_unit: str = "radian"
    forward_only: bool = False
    env: str = "flat"
    env_seed: int = 0
    pen_height_quarters: int = 1
    field_scale: float = 1.0
    corridor_length: float = 3.0
    corridor_width: float = 5.0
    corridor_blocks: bool = True
    corridor_boxes: bool = True
    damage: str = ""
    max_com_speed: float = 10.0
    max_com_height: float = 1.0

    def describe_trial(self) -> str:
        """The world, the damage, the duration and what the fitness counts."""
        direction = "forward only" if self.forward_only else "any direction"
        return (f"{self.duration:g} s in world {self.env!r}, damage {self.damage or 'none'}, "
                f"fitness in {direction}")

    def __post_init__(self) -> None:
        try:
            check_bounds(self, "sim", SIM_BOUNDS)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        _require(self.segments >= 2, "sim.segments must be at least 2")
        for name in ("diameter", "segment_mass", "kp", "kv", "torque_limit", "timestep",
                     "control_dt", "duration", "max_com_speed", "max_com_height"):
            value = getattr(self, name)
            _require(math.isfinite(value) and value > 0, f"sim.{name} must be a positive number")
        for name in ("armature", "damping", "no_load_speed", "friction"):
            value = getattr(self, name)
            _require(math.isfinite(value) and value >= 0, f"sim.{name} must be >= 0")
        _require(0 < self.joint_limit_deg <= 180, "sim.joint_limit_deg must be in (0, 180]")
        ratio = self.control_dt / self.timestep
        _require(abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1,
                 "sim.control_dt must be a whole multiple of sim.timestep")
        steps = self.duration / self.control_dt
        _require(abs(steps - round(steps)) < 1e-9,
                 "sim.duration must be a whole multiple of sim.control_dt")
        _require(self.integrator in ("Euler", "implicit", "implicitfast", "RK4"),
                 "sim.integrator must be one of Euler, implicit, implicitfast, RK4")
        _require(self.solver in ("Newton", "CG", "PGS"), "sim.solver must be Newton, CG or PGS")
        for name, options in READINGS.items():
            _require(getattr(self, name) in options,
                     f"sim.{name} must be one of {', '.join(options)}")
        _require(self.env in WORLDS,
                 f"sim.env {self.env!r} is unknown (known: {', '.join(WORLDS)})")
        _require(self.pen_height_quarters >= 0, "sim.pen_height_quarters must be >= 0")
        try:
            parse_damage(self.damage, self.segments)
        except DamageError as exc:
            raise ConfigError(f"sim.damage: {exc}") from None
        physics_steps = self.control_steps * self.substeps
        _require(physics_steps <= MAX_PHYSICS_STEPS,
                 f"a trial of {physics_steps:,} physics steps is over the bound of "
                 f"{MAX_PHYSICS_STEPS:,}")
        _require(self.control_steps <= MAX_CONTROL_STEPS,
                 f"a trial of {self.control_steps:,} control steps is over the bound of "
                 f"{MAX_CONTROL_STEPS:,}")
        _require(physics_steps * self.segments <= MAX_BODY_STEPS,
                 f"a trial of {physics_steps:,} physics steps of {self.segments} segments "
                 f"is over the bound of {MAX_BODY_STEPS:,} segment-steps")

    @property
    def joints(self) -> int:
        """Number of universal joints (neighbour pairs)."""
        return self.segments - 1

    @property
    def body_length(self) -> float:
        """Length of the straight robot in metres."""
        return self.segments * self.diameter

    @property
    def joint_limit(self) -> float:
        """Joint limit in radians."""
        return math.radians(self.joint_limit_deg)

    @property
    def servo_damping(self) -> float:
        """Damping of a driven joint in N m s/rad: ``torque_limit / no_load_speed`` where
        the no-load speed is set, else ``damping``."""
        if self.no_load_speed > 0:
            return self.torque_limit / self.no_load_speed
        return self.damping

    @property
    def servo_top_speed(self) -> float:
        """The fastest a saturated servo turns its joint, in rad/s: ``torque_limit /
        servo_damping`` (``no_load_speed`` where that is set)."""
        return self.torque_limit / self.servo_damping
