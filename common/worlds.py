"""The worlds of the papers: one catalogue of name, builder, fitness rule and trial facts.

Each :class:`World` says how to build its obstacles into the MJCF model (laid out from
``sim.env_seed``, so every worker builds the same one), how a trial's centre-of-mass path
becomes fitness, and which facts of a trial it reports beside the fitness (a curriculum
reads those: the rising pen raises its walls when a program left the pen). The config
validates ``sim.env`` against :data:`WORLDS`, the worker builds and scores from it, and the
master's curricula read the facts it names; adding a world is one entry here.

Sizes are in segment diameters ``D`` (0.1 m by default); the robot starts straight along
x, centred on the origin, head at +x. Obstacles are in geom group 2, the only group the
range finders see.
"""

from __future__ import annotations

import dataclasses
import math
import types
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING

import numpy as np
from lxml import etree

from snakebot.common.numbers import numbers

if TYPE_CHECKING:  # the config validates names against this catalogue
    from snakebot.common.sim_config import SimConfig

OBSTACLE_GROUP = 2
PEN_HALF_SIZE = 1.2  # metres from the centre to each pen wall (its midline)
PEN_WALL_HALF_THICKNESS = 0.025
OBSTACLE_FIELD_HALF_SIZE = 4.0  # metres from the start to each edge of the field of boxes
TERRAIN_FIELD_HALF_SIZE = 3.0  # the same for the terrain's rocks
# Both fields grow with sim.field_scale (their box counts with their area), the corridor
# with sim.corridor_length (3 m by default: the metres ahead of the start to clear).
# The corridor's walls and large blocks, in metres: walls to follow and blocks to go round
# (the 2012 paper), so taller than the body can reach (it lifts a segment 0.3 m at most in
# the stage-1 runs; one diameter, 0.1 m, let a sidewinder climb out and "clear" the
# corridor beside it).
CORRIDOR_WALL_HEIGHT = 0.5
LOOSE_BOX_MASS = 0.05

Builder = Callable[[etree._Element, "SimConfig", np.random.Generator], None]
FitnessRule = Callable[[np.ndarray, "SimConfig"], float]
Facts = Mapping[str, bool | int | float]
FactsRule = Callable[[np.ndarray, "SimConfig"], Facts]


@dataclasses.dataclass(frozen=True)
class World:
    """One environment.

    Attributes:
        name: The ``sim.env`` value.
        summary: One line for people (help texts, docs).
        build: Adds the world's geometry to the model's ``<worldbody>``.
        fitness: Fitness of a complete centre-of-mass path, shape (n, 3).
        facts: Named facts of a trial that the master may act on (empty for most worlds).
        fact_names: The names ``facts`` returns, for documentation and checks.
        camera_elevation_deg: How steeply ``snakebot replay`` looks down on the robot
            (walls much taller than the body need a view from above).
    """

    name: str
    summary: str
    build: Builder
    fitness: FitnessRule
    facts: FactsRule = lambda path, sim: {}
    fact_names: tuple[str, ...] = ()
    camera_elevation_deg: float = -45.0


# ---------------------------------------------------------------------------------------
# Fitness rules

def displacement_fitness(com_path: np.ndarray, sim: SimConfig) -> float:
    """50 x distance / body length: 100 = two body lengths in the trial.

    The distance is the ground-plane displacement, or with ``sim.forward_only`` the
    displacement along +x, floored at 0.
    """
    dx, dy = (com_path[-1, :2] - com_path[0, :2]).tolist()
    counted = max(dx, 0.0) if sim.forward_only else math.hypot(dx, dy)
    return 50.0 * counted / sim.body_length


def corridor_fitness(com_path: np.ndarray, sim: SimConfig) -> float:
    """120 x the share of the corridor's length (``sim.corridor_length``) travelled along
    +x (120 = cleared)."""
    dx = float(com_path[-1, 0] - com_path[0, 0])
    return 120.0 * min(max(dx, 0.0) / sim.corridor_length, 1.0)


# ---------------------------------------------------------------------------------------
# Facts

def _left_pen(com_path: np.ndarray) -> bool:
    x, y = com_path[-1, :2].tolist()
    return bool(max(abs(x), abs(y)) > PEN_HALF_SIZE)


def pen_facts(com_path: np.ndarray, sim: SimConfig) -> Facts:
    """``left_pen``: the trial ended outside the walls; ``wall_quarters``: their height."""
    return {"left_pen": _left_pen(com_path), "wall_quarters": sim.pen_height_quarters}


def high_pen_facts(com_path: np.ndarray, sim: SimConfig) -> Facts:
    """``left_pen``: the trial ended outside the 1 D walls."""
    return {"left_pen": _left_pen(com_path)}


# ---------------------------------------------------------------------------------------
# Builders

def _fmt(*values: float) -> str:
    return numbers(*values, digits=6)


def _fixed_box(world: etree._Element, name: str, center: tuple[float, float, float],
               half: tuple[float, float, float], rgba: str = ".55 .5 .45 1") -> None:
    etree.SubElement(world, "geom", name=name, type="box", pos=_fmt(*center), size=_fmt(*half),
                     contype="0", conaffinity="1", group=str(OBSTACLE_GROUP), rgba=rgba)


def _loose_box(world: etree._Element, name: str, center: tuple[float, float, float],
               half: float) -> None:
    body = etree.SubElement(world, "body", name=name, pos=_fmt(*center))
    etree.SubElement(body, "freejoint")
    etree.SubElement(body, "geom", type="box", size=_fmt(half, half, half), contype="1",
                     conaffinity="1", group=str(OBSTACLE_GROUP), mass=repr(LOOSE_BOX_MASS),
                     rgba=".75 .55 .3 1")


def _scatter(world: etree._Element, rng: np.random.Generator, count: int, extent: float,
             d: float, prefix: str) -> None:
    """Fixed small boxes in a square of side 2 extent, clear of the robot's start."""
    placed = 0
    while placed < count:
        x, y = rng.uniform(-extent, extent, size=2)
        if abs(x) < 0.85 and abs(y) < 0.25:
            continue  # keep the start free
        half = (rng.uniform(0.2, 0.5) * d, rng.uniform(0.2, 0.5) * d, rng.uniform(0.1, 0.25) * d)
        _fixed_box(world, f"{prefix}{placed}", (x, y, half[2]), half)
        placed += 1


def _walls(world: etree._Element, height: float, prefix: str) -> None:
    h, t = PEN_HALF_SIZE, PEN_WALL_HALF_THICKNESS
    for name, center, half in (("n", (0, h, height / 2), (h + t, t, height / 2)),
                               ("s", (0, -h, height / 2), (h + t, t, height / 2)),
                               ("e", (h, 0, height / 2), (t, h + t, height / 2)),
                               ("w", (-h, 0, height / 2), (t, h + t, height / 2))):
        _fixed_box(world, f"{prefix}{name}", center, half, rgba=".6 .35 .3 1")


def _flat(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    del world, sim, rng


def _tunnel(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    d, t = sim.diameter, 0.025
    for side in (1, -1):
        _fixed_box(world, f"tunnel{'l' if side > 0 else 'r'}",
                   (0, side * (1.5 * d + t), d / 2), (10.0, t, d / 2), rgba=".6 .6 .65 1")


def _scaled(count: int, half_size: float, sim: SimConfig) -> tuple[int, float]:
    """A field's box count and half-size at ``sim.field_scale`` (the density kept)."""
    return round(count * sim.field_scale ** 2), half_size * sim.field_scale


def _terrain(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    d = sim.diameter
    _scatter(world, rng, *_scaled(40, TERRAIN_FIELD_HALF_SIZE, sim), d, "rock")
    _fixed_box(world, "wall", (0, 1.3, 0.25 * d), (1.5, 0.025, 0.25 * d), rgba=".6 .35 .3 1")
    for step in range(1, 4):  # a flight of 3 stairs going up towards -y
        height = 0.33 * d * step
        _fixed_box(world, f"stair{step}", (0, -1.1 - 0.3 * step, height / 2),
                   (1.5, 0.15, height / 2), rgba=".5 .5 .55 1")


def _obstacles(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    _scatter(world, rng, *_scaled(150, OBSTACLE_FIELD_HALF_SIZE, sim), sim.diameter,
             "obstacle")


def _pen(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    _walls(world, max(sim.pen_height_quarters, 0) * sim.diameter / 4 or 0.001, "pen")


def _high_pen(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    _walls(world, sim.diameter, "highpen")


def _corridor(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    d, t, half_height = sim.diameter, 0.025, CORRIDOR_WALL_HEIGHT / 2
    half_width, length = sim.corridor_width * d / 2, sim.corridor_length
    for side in (1, -1):  # from 1.5 m behind the start to 1.5 m past the line
        _fixed_box(world, f"corridor{'l' if side > 0 else 'r'}",
                   (length / 2, side * (half_width + t), half_height),
                   (length / 2 + 1.5, t, half_height), rgba=".6 .6 .65 1")
    if sim.corridor_blocks:  # large obstacles, alternating sides, each from a wall to the midline
        for index, x in enumerate(np.arange(1.2, length - 0.2 + 1e-9, 0.8)):  # 1.2, 2.0, 2.8 m
            side = 1 if index % 2 == 0 else -1
            _fixed_box(world, f"block{index}", (float(x), side * half_width / 2, half_height),
                       (d, half_width / 2, half_height))
    if sim.corridor_boxes:  # 20 small boxes for 3 m x 5 D, the density kept
        count = round(20 * (length + 0.1) / 3.1 * sim.corridor_width / 5)
        for index in range(count):
            x = rng.uniform(0.9, length + 1.0)
            y = rng.uniform(-half_width + 0.01, half_width - 0.01)
            _fixed_box(world, f"pebble{index}", (x, y, 0.1 * d), (0.15 * d, 0.15 * d, 0.1 * d))


def _pile(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    half = sim.diameter / 2
    for layer in range(2):
        for i, x in enumerate(np.arange(-0.8, 0.81, 0.2)):
            for j, y in enumerate((0.35, 0.47, 0.59, -0.35, -0.47, -0.59)):
                jitter = rng.uniform(-0.02, 0.02, size=2)
                _loose_box(world, f"pile{layer}_{i}_{j}",
                           (x + jitter[0], y + jitter[1], half + layer * 2 * half + 0.001), half)


def _burial(world: etree._Element, sim: SimConfig, rng: np.random.Generator) -> None:
    half = sim.diameter / 2
    for i, x in enumerate(np.arange(-0.7, 0.71, 0.14)):
        for j, y in enumerate((-0.06, 0.06)):
            _loose_box(world, f"cover{i}_{j}", (x + rng.uniform(-0.01, 0.01), y,
                                                sim.diameter + half + 0.005), half)


# ---------------------------------------------------------------------------------------
# The catalogue

_CATALOGUE = (
    World("flat", "the ground alone", _flat, displacement_fitness),
    World("tunnel", "two walls 1 D high along x, 3 D apart, the robot between them",
          _tunnel, displacement_fitness),
    World("terrain", "40 small fixed boxes in 6 x 6 m (x field_scale), a wall 0.5 D high, 3 "
                     "stairs of 0.33 D",
          _terrain, displacement_fitness),
    World("obstacles", "150 small fixed boxes in 8 x 8 m (x field_scale); fitness is the "
                       "average speed "
                       "(start to end, as on flat ground)",
          _obstacles, displacement_fitness),
    World("pen", "four walls around the robot (a 2.4 m square), pen_height_quarters / 4 D "
                 "high; they rise as programs get out", _pen, displacement_fitness,
          pen_facts, ("left_pen", "wall_quarters")),
    World("corridor", "a corridor 5 D wide (corridor_width) along +x with 3 large obstacles "
                      "and 20 small boxes (for corridor_length 3 m); fitness 120 = its "
                      "length cleared",
          _corridor, corridor_fitness,
          camera_elevation_deg=-80.0),
    World("pile", "2 layers of loose boxes along both sides of the robot", _pile,
          displacement_fitness),
    World("burial", "the robot starts under a layer of loose boxes", _burial,
          displacement_fitness),
    World("high-pen", "the pen with walls 1 D high", _high_pen, displacement_fitness,
          high_pen_facts, ("left_pen",)),
)

WORLDS: Mapping[str, World] = types.MappingProxyType({w.name: w for w in _CATALOGUE})


def add_world(worldbody: etree._Element, sim: SimConfig) -> None:
    """Add the world named by ``sim.env`` to the model's ``<worldbody>``.

    Raises:
        KeyError: For an unknown world (the config refuses those first).
    """
    WORLDS[sim.env].build(worldbody, sim, np.random.default_rng(sim.env_seed))
