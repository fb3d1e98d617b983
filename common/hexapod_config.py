"""Config sections of the hexapod problem: ``[hexapod]`` (the robot and its trial) and
``[ga]`` (the GA that breeds its oscillators). See docs/hexapod.md for the model and the GA.
"""

from __future__ import annotations

import dataclasses
import math
import types
from collections.abc import Mapping

from snakebot.common.settings import (
    MAX_CONTROL_STEPS,
    MAX_PHYSICS_STEPS,
    Settings,
    check_bounds,
    require,
)

INCH = 0.0254
HEXAPOD_GAITS = ("tripod", "wave", "ripple", "other", "still")  # docs/hexapod.md

# Bounds of every numeric [hexapod] setting (docs/hexapod.md), checked first.
HEXAPOD_BOUNDS: Mapping[str, tuple[float, float]] = types.MappingProxyType({
    "stage": (1, 2), "body_length": (0.05, 2.0), "body_width": (0.02, 1.0),
    "body_height": (0.005, 0.5), "body_mass": (0.01, 100.0), "leg_length": (0.01, 1.0),
    "leg_mass": (0.001, 10.0), "kp": (0.001, 1e4), "torque_limit": (0.001, 1e3),
    "damping": (0.0, 1e3), "armature": (0.0, 10.0), "friction": (0.0, 10.0),
    "swing_deg": (0.0, 90.0), "lift_deg": (0.0, 90.0), "servo_speed_dps": (0.0, 1e5),
    "tau": (0.001, 100.0),
    "neuron_dt": (1e-4, 10.0), "initial_seed": (0, 2**32 - 1),
    "oscillator_steps": (10, 100_000), "timestep": (1e-5, 0.1), "control_dt": (1e-5, 1.0),
    "duration": (0.001, 3600.0), "turn_penalty": (0.0, 1e3), "backward_credit": (0.0, 10.0),
    "max_speed": (0.001, 1e4),
})


LEGS_OF = ("L1", "R1", "L2", "R2", "L3", "R3")  # leg numbers 0..5, as the model numbers them


def dead_legs(spec: str) -> frozenset[int]:
    """The legs (0..5) of a hexapod damage spec: ``""`` none, ``legs:L1+R3`` those named.

    Raises:
        ValueError: On a spec that is not of that form or names no leg of the six.
    """
    if not spec:
        return frozenset()
    kind, _, legs = spec.partition(":")
    names = legs.split("+") if legs else []
    if kind != "legs" or not names or any(n not in LEGS_OF for n in names):
        raise ValueError(f"hexapod.damage {spec!r}: write legs:NAME[+NAME...], the legs among "
                         f"{', '.join(LEGS_OF)}")
    return frozenset(LEGS_OF.index(n) for n in names)


@dataclasses.dataclass(frozen=True)
class HexapodConfig(Settings):
    """The hexapod robot, its CPG network and its trial (``[hexapod]``).

    Defaults are Rodney's proportions (14 x 5 inches, two hobby servos per leg) and our
    reading of the paper where it is silent (docs/hexapod.md).

    Attributes:
        stage: What an evaluation scores: 1, the leg oscillator alone (the paper's Table 1
            score, from the neural states, no physics); 2, walking (Table 2). The GA sets it
            from its phase; ``snakebot evaluate`` walks (2) unless told otherwise.
        body_length: Body length in metres (14 inches).
        body_width: Body width in metres (5 inches).
        body_height: Body thickness in metres.
        body_mass: Body mass in kg.
        leg_length: Length of each leg from the hip to the foot, metres.
        leg_mass: Mass of each leg in kg.
        kp: Servo gain in N m/rad.
        torque_limit: Servo torque limit in N m.
        damping: Joint damping in N m s/rad.
        armature: Joint armature in kg m^2.
        friction: Sliding friction of the feet and body.
        swing_deg: Swing amplitude: the swing neuron's output 0..1 maps to -/+ this.
        lift_deg: Elevation: the elevation neuron's output 0..1 lifts the leg up to this.
        servo_speed_dps: Fastest a servo's target may move, degrees per second (0: no
            limit, the target jumps with each network update). Hobby servos of Rodney's
            kind turn about 60 degrees in 0.2 s unloaded, 300 deg/s (docs/hexapod.md).
        tau: Time constant of the leaky-integrator neurons, seconds.
        neuron_dt: Euler step of the neurons, seconds (the network is updated at this
            interval; dt / tau = 0.4 by default, see docs/hexapod.md on why the step matters).
        initial_seed: Seed of the neurons' random initial states (the same for every
            evaluation, so evaluation is deterministic).
        oscillator_steps: Neuron steps of a stage-1 evaluation.
        timestep: Physics step in seconds.
        control_dt: Servo update period in seconds.
        duration: Walking trial length in seconds.
        turn_penalty: Fitness loses this per degree turned (the paper's T / 10).
        backward_credit: Walking backwards earns this share of the distance (the paper's
            alpha; 1: backwards counts as much as forwards).
        max_speed: Body speed in m/s above which the state counts as diverged.
        damage: Legs whose two servos are dead (no torque: the leg swings free, damped),
            ``legs:L1`` or ``legs:L1+R3``; empty: intact (docs/hexapod.md).
    """

    stage: int = 2
    body_length: float = 14 * INCH
    body_width: float = 5 * INCH
    body_height: float = 0.04
    body_mass: float = 0.8
    leg_length: float = 0.09
    leg_mass: float = 0.04
    kp: float = 3.0
    torque_limit: float = 0.6
    damping: float = 0.05
    armature: float = 0.001
    friction: float = 1.0
    swing_deg: float = 25.0
    lift_deg: float = 25.0
    servo_speed_dps: float = 0.0
    tau: float = 0.25
    neuron_dt: float = 0.1
    initial_seed: int = 0
    oscillator_steps: int = 200
    timestep: float = 0.002
    control_dt: float = 0.02
    duration: float = 10.0
    turn_penalty: float = 0.1
    backward_credit: float = 1.0
    max_speed: float = 5.0
    damage: str = ""

    def describe_trial(self) -> str:
        """Which stage of the two-stage GA these settings score."""
        if self.stage == 1:
            return "stage 1: the leg oscillator alone (Table 1 score)"
        damage = f", dead legs {self.damage[5:]}" if self.damage else ""
        return f"stage 2: a {self.duration:g} s walk on flat ground{damage}"

    def __post_init__(self) -> None:
        check_bounds(self, "hexapod", HEXAPOD_BOUNDS)
        require(self.stage in (1, 2), "hexapod.stage must be 1 or 2")
        dead_legs(self.damage)  # a spec that cannot be read is refused here
        for name in ("body_length", "body_width", "body_height", "body_mass", "leg_length",
                     "leg_mass", "kp", "torque_limit", "tau", "neuron_dt", "timestep",
                     "control_dt", "duration", "max_speed"):
            value = getattr(self, name)
            require(math.isfinite(value) and value > 0,
                     f"hexapod.{name} must be a positive number")
        for name in ("damping", "armature", "friction", "turn_penalty", "backward_credit",
                     "swing_deg", "lift_deg"):
            value = getattr(self, name)
            require(math.isfinite(value) and value >= 0, f"hexapod.{name} must be >= 0")
        require(self.swing_deg <= 90 and self.lift_deg <= 90,
                 "hexapod.swing_deg and hexapod.lift_deg must be at most 90")
        require(10 <= self.oscillator_steps <= 100_000,
                 "hexapod.oscillator_steps must be in 10..100000")
        ratio = self.control_dt / self.timestep
        require(abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1,
                 "hexapod.control_dt must be a whole multiple of hexapod.timestep")
        neuron = self.neuron_dt / self.control_dt
        require(abs(neuron - round(neuron)) < 1e-9 and round(neuron) >= 1,
                 "hexapod.neuron_dt must be a whole multiple of hexapod.control_dt")
        require(self.control_steps * self.substeps <= MAX_PHYSICS_STEPS,
                 f"a hexapod trial may not exceed {MAX_PHYSICS_STEPS:,} physics steps")
        require(self.control_steps <= MAX_CONTROL_STEPS,
                 f"a hexapod trial may not exceed {MAX_CONTROL_STEPS:,} control steps")

    @property
    def rate(self) -> float:
        """dt / tau of the neurons' Euler step."""
        return self.neuron_dt / self.tau

    @property
    def steps_per_neuron(self) -> int:
        """Servo updates per neuron update."""
        return round(self.neuron_dt / self.control_dt)


@dataclasses.dataclass(frozen=True)
class GAConfig:
    """The hexapod's genetic algorithm (``[ga]``, the paper's Table 3 as defaults).

    Attributes:
        population: Strings per generation.
        generations: Generation budget (both phases).
        mutation_rate: Probability that each bit of a child flips.
        crossover_rate: Probability that a child is a one-point crossover of two parents
            (else a copy of one).
        elites: Best strings copied unchanged into the next generation.
        tournament_size: Contestants per selection tournament (the paper's GENESIS does
            not say; 2, as in the GP).
        oscillator_score: Phase 1's score that counts as "near 60".
        oscillator_share: Share of the population that must reach it for phase 2 to begin.
        target_fitness: Walking fitness that counts as success (reports).
        stop_at_target: Stop the run when a walker reaches the target.
    """

    population: int = 10
    generations: int = 60
    mutation_rate: float = 0.04
    crossover_rate: float = 0.1
    elites: int = 2
    tournament_size: int = 2
    oscillator_score: float = 55.0
    oscillator_share: float = 0.5
    target_fitness: float = 1e9
    stop_at_target: bool = False

    def __post_init__(self) -> None:
        require(self.population >= 2, "ga.population must be at least 2")
        require(self.generations >= 1, "ga.generations must be >= 1")
        require(0 <= self.elites < self.population, "ga.elites must be in 0..population-1")
        require(self.tournament_size >= 1, "ga.tournament_size must be >= 1")
        for name in ("mutation_rate", "crossover_rate", "oscillator_share"):
            require(0.0 <= getattr(self, name) <= 1.0, f"ga.{name} must be in [0, 1]")
        require(0 <= self.oscillator_score <= 60, "ga.oscillator_score must be in 0..60")
