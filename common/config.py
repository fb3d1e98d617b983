"""Frozen configuration sections, loaded once from TOML and overridden from the command line.

Each section of a config file (``[sim]``, ``[genotype]``, ...) maps onto one frozen
dataclass. Unknown sections or keys are refused with a message that names them, so a typo
in a config file never passes silently. Overrides are typed :class:`Override` triples;
``--set section.key=value`` text becomes one through :func:`parse_override`, the only place
where a value is read from text. The resolved config is written back as TOML by ``tomli-w``
(:func:`config_to_toml`), and reads back to an equal config.

The simulation settings travel under four names, one per form: ``sim`` (a
:class:`SimConfig`), ``sim_map`` (its plain mapping of ``[sim]`` keys, as a request carries
it), ``sim_key`` (the canonical text the fitness cache keys on) and ``sim_digest`` (a short
hash of that text, which migrant documents carry).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import tomllib
import types
import typing
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple, TypeVar

import tomli_w

from snakebot.common.damage import DamageError, parse_damage
from snakebot.common.genotype import GenotypeLimits
from snakebot.common.hexapod_config import GAConfig, HexapodConfig, ProblemConfig
from snakebot.common.mjcf_config import MjcfConfig
from snakebot.common.protocol import PREFIX, valid_key_chunk
from snakebot.common.settings import (
    MAX_BODY_STEPS,
    MAX_CONTROL_STEPS,
    MAX_PHYSICS_STEPS,
    Settings,
    check_bounds,
    require,
)
from snakebot.common.stages import (
    STAGE_SECTIONS,
    SeedingConfig,
    StageConfig,
    stage_from_mapping,
    stage_to_mapping,
)
from snakebot.common.worlds import WORLDS

T = TypeVar("T")


class ConfigError(ValueError):
    """A config file or override that cannot be applied."""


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



BLOAT_CONTROLS = ("none", "parsimony")
# The readings of the papers' Table 1 ratios (docs/gp.md, "Our reading of the papers'
# ratios"); each option's first value is today's reading.
REPRODUCTION_MEANS = ("crossover", "copy")
MUTATION_PER = ("child", "node")


@dataclasses.dataclass(frozen=True)
class GPConfig:
    """The genetic-programming engine (the papers' Table 1 as defaults).

    How the papers' ratios are read (see docs/gp.md): by default, after the elites, each
    child is a crossover of two binary-tournament winners with probability
    ``reproduction_ratio``, else (``selection_ratio``) a tournament winner copied unchanged;
    every child is then mutated with probability ``mutation_ratio``. ``reproduction_means``
    and ``mutation_per`` choose the other readings.

    Attributes:
        population: Individuals per generation.
        generations: Generation budget: generations evaluated, the initial one included.
        target_fitness: The fitness that counts as success: the run stops when an ``ok``
            individual's raw fitness reaches it (unless ``stop_at_target`` is off), and
            reports measure the probability of success against it. The default, 300, is
            a gait faster than the hand-written sidewinder (261 with the default model);
            random programs of a first generation stay far below it.
        stop_at_target: Stop the run at the target; off, the whole generation budget runs
            (an emergence experiment must not stop at the first program over a line).
        init_min_depth: Shallowest tree of ramped half-and-half initialisation.
        init_max_depth: Deepest tree of ramped half-and-half initialisation.
        const_min: Lower bound of random constants.
        const_max: Upper bound of random constants.
        tournament_size: Contestants per tournament (2 = binary).
        elites: Best individuals copied unchanged into the next generation.
        selection_ratio: Probability that a breeding draw copies a tournament winner
            (``1 - reproduction_ratio``; with ``reproduction_means = "copy"``: the share of
            the non-elite places bred by crossover).
        reproduction_ratio: Probability that a breeding draw is a crossover, whose two
            children both enter (so about 95% of the children at 0.9); with
            ``reproduction_means = "copy"``: the share of the non-elite places filled by
            copies of tournament winners, Koza's reproduction.
        reproduction_means: What the papers' "reproduction ratio" counts: ``crossover``
            (this project's reading since its start) or ``copy`` (Koza's term: the share of
            the next population copied unchanged; the rest is bred by crossover).
        mutation_ratio: Probability that a child is mutated (with ``mutation_per =
            "node"``: that each of its nodes is a mutation point).
        mutation_per: What ``mutation_ratio`` is a probability of: ``child`` (a child
            gets one subtree mutation) or ``node`` (a child gets one single-point mutation
            per node drawn at that rate: Binomial(its nodes, rate) of them, one after
            another).
        internal_node_prob: Probability that a crossover or mutation point is a function
            node rather than a terminal (Koza's 90/10), where the branch has one.
        mutation_max_depth: Deepest subtree that mutation grows.
        max_depth: Deepest tree a child may have; a larger child is replaced by its parent.
        max_nodes: Most nodes (both branches) a child may have.
        sensing: Breed sensing robots: programs may read ``lrf`` and carry a range-finder
            chromosome, which crossover and mutation also work on.
        duplicate_retries: A non-elite child equal to one already in the next population is
            mutated up to this many times until it is new (0 = keep duplicates, the papers'
            plain scheme); this keeps small populations from collapsing onto one program.
        bloat_control: ``none`` or ``parsimony``.
        parsimony_coefficient: Selection score = fitness - coefficient x nodes (parsimony).
    """

    population: int = 200
    generations: int = 80
    target_fitness: float = 300.0
    stop_at_target: bool = True
    init_min_depth: int = 2
    init_max_depth: int = 6
    const_min: float = 0.0
    const_max: float = 2.0
    tournament_size: int = 2
    elites: int = 4
    selection_ratio: float = 0.1
    reproduction_ratio: float = 0.9
    reproduction_means: str = "crossover"
    mutation_ratio: float = 0.01
    mutation_per: str = "child"
    internal_node_prob: float = 0.9
    mutation_max_depth: int = 4
    max_depth: int = 17
    max_nodes: int = 1000
    duplicate_retries: int = 3
    sensing: bool = False
    bloat_control: str = "none"
    parsimony_coefficient: float = 0.1

    def __post_init__(self) -> None:
        _require(self.population >= 2, "gp.population must be at least 2")
        _require(self.generations >= 1, "gp.generations must be >= 1")
        _require(1 <= self.init_min_depth <= self.init_max_depth,
                 "gp.init_min_depth must be in 1..gp.init_max_depth")
        _require(self.init_max_depth <= self.max_depth, "gp.init_max_depth must be <= gp.max_depth")
        _require(math.isfinite(self.const_min) and math.isfinite(self.const_max)
                 and self.const_min <= self.const_max, "gp.const_min must be <= gp.const_max")
        _require(self.tournament_size >= 1, "gp.tournament_size must be >= 1")
        _require(0 <= self.elites < self.population, "gp.elites must be in 0..population-1")
        for name in ("selection_ratio", "reproduction_ratio", "mutation_ratio",
                     "internal_node_prob"):
            value = getattr(self, name)
            _require(0.0 <= value <= 1.0, f"gp.{name} must be in [0, 1]")
        _require(abs(self.selection_ratio + self.reproduction_ratio - 1.0) < 1e-9,
                 "gp.selection_ratio + gp.reproduction_ratio must be 1")
        _require(self.reproduction_means in REPRODUCTION_MEANS,
                 f"gp.reproduction_means must be one of {', '.join(REPRODUCTION_MEANS)}")
        _require(self.mutation_per in MUTATION_PER,
                 f"gp.mutation_per must be one of {', '.join(MUTATION_PER)}")
        _require(self.mutation_max_depth >= 1, "gp.mutation_max_depth must be >= 1")
        _require(self.max_nodes >= 2, "gp.max_nodes must be >= 2")
        _require(self.duplicate_retries >= 0, "gp.duplicate_retries must be >= 0")
        _require(self.bloat_control in BLOAT_CONTROLS,
                 f"gp.bloat_control must be one of {', '.join(BLOAT_CONTROLS)}")
        _require(self.parsimony_coefficient >= 0, "gp.parsimony_coefficient must be >= 0")



@dataclasses.dataclass(frozen=True)
class RunConfig:
    """One evolution run: seed, evaluation resources, output.

    Attributes:
        seed: Seed of the run's one random generator.
        workers: Local evaluation processes (0 = evaluate in the master process); ignored
            when ``transport.connect`` names a router (the workers are elsewhere).
        evaluator: ``zenoh`` (an embedded router and worker processes, the default) or
            ``pool`` (a plain local process pool, no Zenoh).
        eval_wall_limit_s: Wall-clock bound of one evaluation in a worker.
        eval_retries: Times a failed or lost evaluation is retried before it scores worst.
        no_worker_timeout_s: End the run (its files written, resumable) after this long
            with no live worker (0 = wait for workers for ever).
        out: Run directory ("" = runs/<date>-<time>-seed<seed>).
    """

    seed: int = 1
    workers: int = 2
    evaluator: str = "zenoh"
    eval_wall_limit_s: float = 30.0
    eval_retries: int = 2
    no_worker_timeout_s: float = 0.0
    out: str = ""

    def __post_init__(self) -> None:
        _require(self.workers >= 0, "run.workers must be >= 0")
        _require(self.evaluator in ("zenoh", "pool"), "run.evaluator must be zenoh or pool")
        _require(self.eval_wall_limit_s > 0, "run.eval_wall_limit_s must be positive")
        _require(self.eval_retries >= 0, "run.eval_retries must be >= 0")
        _require(self.no_worker_timeout_s >= 0, "run.no_worker_timeout_s must be >= 0")


@dataclasses.dataclass(frozen=True)
class TransportConfig:
    """The Zenoh transport between masters and workers.

    Attributes:
        connect: Router endpoints to connect to; empty = start an embedded local router.
        listen: The router's listen endpoint (``snakebot router``).
        zenoh_config: A JSON5 Zenoh config file for sessions ("" = the built-in default,
            the same as deploy/zenoh/client.json5); ``connect`` overrides its endpoints.
        query_timeout_s: Bound of one evaluation query; keep it above the workers' wall
            limit per evaluation.
        key_prefix: First chunk of every key, so that deployments can share a router.
        connect_patience_s: How long a client keeps trying to reach the router at start.
        verify_fraction: Share of results checked on a second worker, for pools that are
            not trusted (0 = none; see master/verification.py).
        verify_best: Check every generation's best result on a second worker too.
        verify_tolerance: Relative fitness difference two workers may show and agree.
        referee: Accept a worker's result that would be a new best of the run only once
            the master's own in-process trial of the same document agrees with it (one
            simulation per new best; docs/protocol.md). A result that does not is
            discarded and its worker quarantined. Off only for pools that are trusted.
        live: Put the run's progress on the live key space for dashboards
            (docs/dashboard.md; Zenoh runs only).
    """

    connect: tuple[str, ...] = ()
    listen: str = "tcp/127.0.0.1:7447"
    zenoh_config: str = ""
    query_timeout_s: float = 60.0
    key_prefix: str = PREFIX
    connect_patience_s: float = 30.0
    verify_fraction: float = 0.0
    verify_best: bool = False
    verify_tolerance: float = 1e-6
    referee: bool = True
    live: bool = True

    def __post_init__(self) -> None:
        _require(0.0 <= self.verify_fraction <= 1.0, "transport.verify_fraction must be in "
                 "[0, 1]")
        _require(0.0 <= self.verify_tolerance < 1.0, "transport.verify_tolerance must be in "
                 "[0, 1)")
        _require(self.connect_patience_s >= 0, "transport.connect_patience_s must be >= 0")
        _require(self.query_timeout_s > 0, "transport.query_timeout_s must be positive")
        _require(valid_key_chunk(self.key_prefix),
                 "transport.key_prefix must be one key chunk without wildcards")


TOPOLOGIES = ("ring", "full", "random")
EMIGRANT_POLICIES = ("best", "tournament")


@dataclasses.dataclass(frozen=True)
class IslandsConfig:
    """The island model: several masters that migrate their best programs.

    Attributes:
        count: Islands that ``snakebot evolve --islands`` starts (1 = no islands).
        interval: Generations between emigrations (an island publishes after generations
            interval - 1, 2 interval - 1, ...); 0 turns migration off: the islands run
            side by side, each sending nothing and taking nothing in (the control that
            tells what migration itself adds).
        migrants: Programs per emigration (k).
        topology: Whom an island takes immigrants from: ``ring`` (its predecessor in name
            order among the live islands), ``full`` (every other island) or ``random``
            (``degree`` others, chosen from a seed).
        degree: Sources per island for the ``random`` topology.
        emigrants: ``best`` (the k best by score) or ``tournament`` (k tournament winners).
        topology_seed: Seed of the ``random`` topology.
    """

    count: int = 1
    interval: int = 5
    migrants: int = 4
    topology: str = "ring"
    degree: int = 2
    emigrants: str = "best"
    topology_seed: int = 0

    def __post_init__(self) -> None:
        _require(self.count >= 1, "islands.count must be >= 1")
        _require(self.interval >= 0, "islands.interval must be >= 0 (0: no migration)")
        _require(self.migrants >= 1, "islands.migrants must be >= 1")
        _require(self.topology in TOPOLOGIES,
                 f"islands.topology must be one of {', '.join(TOPOLOGIES)}")
        _require(self.degree >= 1, "islands.degree must be >= 1")
        _require(self.emigrants in EMIGRANT_POLICIES,
                 f"islands.emigrants must be one of {', '.join(EMIGRANT_POLICIES)}")


@dataclasses.dataclass(frozen=True)
class Config:
    """A whole resolved configuration: one attribute per section.

    ``problem`` says what the run evolves: the Snakebot (``sim``, ``gp``, ``seeding``,
    ``stages``), the hexapod (``hexapod``, ``ga``) or a user's MuJoCo robot (``mjcf``,
    ``gp``); the other problems' sections are ignored. ``island_overrides`` holds
    per-island overrides, ``{name: {section: {key: value}}}``, read from
    ``[island.NAME.SECTION]`` tables; :func:`for_island` applies them. ``stages``
    (``[[stages]]`` tables) split a run into stages; :func:`for_stage` resolves one, and a
    staged run's generation budget is the sum of its stages'.
    """

    problem: ProblemConfig = dataclasses.field(default_factory=ProblemConfig)
    sim: SimConfig = dataclasses.field(default_factory=SimConfig)
    hexapod: HexapodConfig = dataclasses.field(default_factory=HexapodConfig)
    mjcf: MjcfConfig = dataclasses.field(default_factory=MjcfConfig)
    ga: GAConfig = dataclasses.field(default_factory=GAConfig)
    genotype: GenotypeLimits = dataclasses.field(default_factory=GenotypeLimits)
    gp: GPConfig = dataclasses.field(default_factory=GPConfig)
    run: RunConfig = dataclasses.field(default_factory=RunConfig)
    transport: TransportConfig = dataclasses.field(default_factory=TransportConfig)
    islands: IslandsConfig = dataclasses.field(default_factory=IslandsConfig)
    seeding: SeedingConfig = dataclasses.field(default_factory=SeedingConfig)
    stages: tuple[StageConfig, ...] = ()
    island_overrides: Mapping[str, Mapping[str, Mapping[str, Any]]] = dataclasses.field(
        default_factory=dict)


# The TOML table of each Config attribute (the same name, but for the island overrides).
_TABLE_OF = {"island_overrides": "island"}
_ATTRIBUTE_OF = {table: attribute for attribute, table in _TABLE_OF.items()}
_SECTIONS = tuple(f.name for f in dataclasses.fields(Config))


class Override(NamedTuple):
    """One typed override: ``section.key = value``.

    ``section`` is a config section (``sim``, ``gp``...), or ``island`` with ``key`` of the
    form ``NAME.SECTION.KEY`` for a per-island override.
    """

    section: str
    key: str
    value: Any


def _require(condition: bool, message: str) -> None:
    require(condition, message, ConfigError)


def _coerce(value: Any, annotation: Any, where: str) -> Any:
    """Check (and where lossless, convert) ``value`` to the field's annotated type."""
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        for option in typing.get_args(annotation):
            if option is type(None) and value is None:
                return None
            try:
                return _coerce(value, option, where)
            except ConfigError:
                continue
        raise ConfigError(f"{where}: {value!r} does not fit {annotation}")
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where}: expected a list, got {value!r}")
        (item_type, *_rest) = typing.get_args(annotation)
        return tuple(_coerce(v, item_type, where) for v in value)
    if annotation is bool:
        if isinstance(value, bool):
            return value
    elif annotation is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
    elif annotation is float:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            try:
                return float(value)
            except OverflowError:  # an integer beyond any float
                raise ConfigError(f"{where}: {value!r} is out of range") from None
    elif annotation is str:
        if isinstance(value, str):
            return value
    else:
        return value
    raise ConfigError(f"{where}: expected {annotation.__name__}, got {value!r}")


@functools.cache
def _type_hints(cls: Any) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def section_from_mapping(cls: type[T], mapping: Mapping[str, Any], section: str) -> T:
    """Build one frozen config section from a mapping, refusing unknown keys.

    Args:
        cls: The dataclass of the section.
        mapping: Keys and values read from TOML or overrides.
        section: Section name, for error messages.

    Returns:
        The section instance.

    Raises:
        ConfigError: On an unknown key, a wrongly typed value or a failed check.
    """
    section_class: Any = cls  # a dataclass, hashable (typing sees only type[T])
    hints = _type_hints(section_class)
    fields = {f.name for f in dataclasses.fields(section_class)}
    unknown = sorted(set(mapping) - fields)
    if unknown:
        raise ConfigError(f"unknown key(s) in [{section}]: {', '.join(unknown)} "
                          f"(known: {', '.join(sorted(fields))})")
    values = {k: _coerce(v, hints[k], f"{section}.{k}") for k, v in mapping.items()}
    try:
        return cls(**values)
    except ConfigError:
        raise
    except (ValueError, OverflowError) as exc:  # a section's own checks, as config errors
        raise ConfigError(str(exc)) from None


def parse_override(text: str) -> Override:
    """Parse a ``section.key=value`` override; the value is read as TOML, else as a string.

    A value that is not TOML (``sim.env=pen``) is taken as the bare text; a quoted TOML
    string (``run.out="runs\\try1"``) follows TOML's escapes.

    Args:
        text: The override as typed on the command line.

    Returns:
        The typed override.

    Raises:
        ConfigError: When the text is not of the form ``section.key=value``.
    """
    name, sep, raw = text.partition("=")
    section, dot, key = name.strip().partition(".")
    if not sep or not dot or not section or not key:
        raise ConfigError(f"override {text!r} is not of the form section.key=value")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return Override(section, key.strip(), value)


def toml_value(value: Any) -> str:
    """A value as TOML text, for a ``--set section.key=VALUE`` handed to another process."""
    return tomli_w.dumps({"v": value})[len("v = "):].rstrip("\n")


def merge_overrides(data: Mapping[str, Any], overrides: Iterable[Override]) -> dict[str, Any]:
    """Return a copy of the TOML data with the overrides applied, in order.

    Raises:
        ConfigError: When an override names no section, or a malformed island override.
    """
    merged: dict[str, Any] = {k: dict(v) if isinstance(v, Mapping) else v
                              for k, v in data.items()}
    for section, key, value in overrides:
        if section == "island":  # island.NAME.SECTION.KEY=value
            name, _, rest = key.partition(".")
            inner, _, leaf = rest.partition(".")
            if not name or not inner or not leaf:
                raise ConfigError(f"override island.{key} is not of the form "
                                  f"island.NAME.section.key=value")
            islands = merged.setdefault("island", {})
            islands[name] = {k: dict(v) for k, v in islands.get(name, {}).items()}
            islands[name].setdefault(inner, {})[leaf] = value
            continue
        merged.setdefault(section, {})
        if not isinstance(merged[section], dict):
            raise ConfigError(f"override {section}.{key}: {section} is not a section")
        merged[section][key] = value
    return merged


def config_from_mapping(data: Mapping[str, Any]) -> Config:
    """Build a :class:`Config` from parsed TOML data.

    Raises:
        ConfigError: On an unknown section or key, or a value that fails its checks.
    """
    tables = [_TABLE_OF.get(name, name) for name in _SECTIONS]
    unknown = sorted(set(data) - set(tables))
    if unknown:
        raise ConfigError(f"unknown config section(s): {', '.join(unknown)} "
                          f"(known: {', '.join(tables)})")
    hints = _type_hints(Config)
    built: dict[str, Any] = {}
    for table, value in data.items():
        if not isinstance(value, Mapping) and table != "stages":
            raise ConfigError(f"[{table}] must be a table of keys")
        attribute = _ATTRIBUTE_OF.get(table, table)
        if attribute == "island_overrides":
            built[attribute] = _island_overrides(value)
        elif attribute == "stages":
            built[attribute] = _stages(value)
        else:
            built[attribute] = section_from_mapping(hints[attribute], value, table)
    config = _with_model_file(Config(**built))
    if config.stages:  # a staged run's budget is its stages'
        total = sum(stage.generations for stage in config.stages)
        config = dataclasses.replace(config, gp=dataclasses.replace(config.gp,
                                                                    generations=total))
    for island in config.island_overrides:
        for_island(config, island)  # refuse a bad per-island override now, not mid-run
    for index in range(len(config.stages)):
        for_stage(config, index)  # and a bad stage
    return config


def _with_model_file(config: Config) -> Config:
    """The config with ``problem.model``'s text read into ``mjcf.model_xml`` (where that is
    still empty), so that a run's ``config.toml`` holds the model it ran, not its path
    (``snakebot.common.problems.check_ready`` then compiles it, before a run starts).

    Raises:
        ConfigError: When the file cannot be read, or the model is refused.
    """
    if config.problem.model and not config.mjcf.model_xml:
        path = Path(config.problem.model)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"cannot read the model {path}: {exc}") from None
        try:
            config = dataclasses.replace(config, mjcf=dataclasses.replace(config.mjcf,
                                                                          model_xml=text))
        except ValueError as exc:
            raise ConfigError(f"the model {path}: {exc}") from None
    return config


def _stages(value: Any) -> tuple[StageConfig, ...]:
    if not isinstance(value, (list, tuple)):
        raise ConfigError("stages must be an array of tables ([[stages]])")
    try:
        stages = tuple(stage_from_mapping(item) for item in value)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    names = [stage.name for stage in stages]
    if len(set(names)) != len(names):
        raise ConfigError(f"stages: names must differ, got {names}")
    return stages


def for_stage(config: Config, index: int) -> Config:
    """The config of stage ``index``: the shared sections with the stage's ``sim`` and
    ``gp`` keys, and ``gp.generations`` = the generation at which the stage ends.

    Raises:
        ConfigError: When a stage's override is refused.
    """
    stage = config.stages[index]
    data = config_to_dict(config)
    for section in STAGE_SECTIONS:
        data[section] = {**data[section], **getattr(stage, section)}
    data["gp"]["generations"] = sum(s.generations for s in config.stages[:index + 1])
    data.pop("stages", None)
    data.pop("island", None)
    try:
        resolved = config_from_mapping(data)
    except ConfigError as exc:
        raise ConfigError(f"[[stages]] {stage.name}: {exc}") from None
    return dataclasses.replace(resolved, stages=config.stages,
                               island_overrides=config.island_overrides)


def _island_overrides(value: Mapping[str, Any]) -> dict[str, dict[str, dict[str, Any]]]:
    overrides: dict[str, dict[str, dict[str, Any]]] = {}
    for island, sections in value.items():
        if not isinstance(sections, Mapping) or not all(
                isinstance(v, Mapping) for v in sections.values()):
            raise ConfigError(f"[island.{island}] must hold tables such as "
                              f"[island.{island}.gp]")
        if "island" in sections or "islands" in sections:
            raise ConfigError(f"[island.{island}] cannot override the island settings")
        overrides[str(island)] = {k: dict(v) for k, v in sections.items()}
    return overrides


def for_island(config: Config, name: str) -> Config:
    """The config of one island: the shared sections with its ``[island.NAME]`` overrides.

    Raises:
        ConfigError: When an override is refused.
    """
    data = config_to_dict(config)
    overrides = data.pop("island", {}).get(name, {})
    for section, values in overrides.items():
        if section not in data:
            raise ConfigError(f"[island.{name}.{section}]: unknown config section")
        data[section] = {**data[section], **values}
    try:
        resolved = config_from_mapping(data)
    except ConfigError as exc:
        raise ConfigError(f"[island.{name}]: {exc}") from None
    return dataclasses.replace(resolved, island_overrides=config.island_overrides)


def merge_tables(base: Mapping[str, Any], layer: Mapping[str, Any]) -> dict[str, Any]:
    """Return ``base`` with ``layer`` on top: a table's keys are merged one by one (the
    layer's win), anything else (``[[stages]]``...) is replaced whole.

    Args:
        base: Parsed TOML data.
        layer: Parsed TOML data applied over it.

    Returns:
        A new mapping; neither argument is changed.
    """
    merged = {k: dict(v) if isinstance(v, Mapping) else v for k, v in base.items()}
    for section, values in layer.items():
        if isinstance(values, Mapping) and isinstance(merged.get(section), dict):
            merged[section] = {**merged[section], **values}
        else:
            merged[section] = dict(values) if isinstance(values, Mapping) else values
    return merged


def read_toml(path: Path) -> dict[str, Any]:
    """One config file's parsed TOML.

    Raises:
        ConfigError: When the file cannot be read or parsed.
    """
    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as exc:
        raise ConfigError(f"cannot read config {path}: {exc.strerror}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"config {path} is not valid TOML: {exc}") from exc


def load_config(path: Path | Sequence[Path] | None = None,
                overrides: Iterable[Override] = ()) -> Config:
    """Load a TOML config file (or several, or the defaults) and apply overrides.

    Args:
        path: A TOML file; or several, each one's keys over the ones before (a robot's
            file such as ``configs/paper.toml`` over an experiment's); or ``None`` for the
            built-in defaults.
        overrides: Typed overrides, applied in order (see :func:`parse_override` for
            ``--set`` text).

    Returns:
        The resolved configuration.

    Raises:
        ConfigError: When a file cannot be read or parsed, or a value is refused.
    """
    paths = [] if path is None else [path] if isinstance(path, (str, Path)) else list(path)
    data: dict[str, Any] = {}
    for each in paths:
        data = merge_tables(data, read_toml(Path(each)))
    return config_from_mapping(merge_overrides(data, overrides))


def config_to_dict(config: Config) -> dict[str, Any]:
    """The config as the plain nested mapping of its TOML tables (``island`` included only
    when there are per-island overrides)."""
    data: dict[str, Any] = {}
    for name in _SECTIONS:
        value = getattr(config, name)
        if name == "island_overrides":
            if value:
                data[_TABLE_OF[name]] = {island: {s: dict(v) for s, v in sections.items()}
                                         for island, sections in value.items()}
        elif name == "stages":
            if value:
                data[name] = [stage_to_mapping(stage) for stage in value]
        else:
            data[name] = dataclasses.asdict(value)
    return data


def config_to_toml(config: Config) -> str:
    """The config as TOML text that :func:`load_config` reads back to an equal config.

    Raises:
        ConfigError: When a value cannot be written as TOML.
    """
    try:
        return tomli_w.dumps(config_to_dict(config))
    except TypeError as exc:
        raise ConfigError(f"cannot write the config as TOML: {exc}") from None
