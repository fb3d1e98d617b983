"""The Snakebot as a MuJoCo model, generated from a :class:`~snakebot.common.config.SimConfig`.

Segments are spheres in a chain along the x axis, the head (segment 0) at +x. Neighbours
are linked by a universal joint made of two hinges, yaw (the papers' *vertical actuator*:
a vertical axis, turning the next segment in the horizontal plane) and pitch (the
*horizontal actuator*: a horizontal axis, turning it in the vertical plane), each driven by
a servo (position by default, velocity as an alternative reading, ``sim.servo``). Joint
``i`` links segment ``i`` and ``i + 1``; its angles are the rotation of segment ``i + 1``
relative to segment ``i``, whichever side of the root the joint lies on, so a constant
angle on every joint bends the body into a uniform arc. ``sim.hinge_order`` says which
hinge comes first from segment ``i`` (``yaw-pitch``: R = Rz(yaw) Ry(pitch)).

The segments are solid: with ``sim.self_collision`` (the default) every pair of segments
collides except neighbours, which MuJoCo's parent-child filter excludes (every neighbour
pair is a parent and its child in the tree; no other pair is excluded).

Two choices keep the simulation stable (see the brief): the free joint sits on the middle
segment, so neither kinematic chain is deeper than half the body, and the servos carry
geared-motor armature and damping.

The model carries the sensors the gait measures read (:data:`SENSOR_LAYOUT`), recorded
once per control step in one copy of ``sensordata``: each segment's contact with the
ground or fixed obstacles, its position and orientation, every actuator's force and
velocity, and last the centre of mass of the whole robot (a ``subtreecom`` sensor on the root
segment, the same value as ``MjData.subtree_com``), so that a trial run by
``mujoco.rollout`` records its path in C.
"""

from __future__ import annotations

import dataclasses

import mujoco
from lxml import etree

from snakebot.common.damage import parse_damage
from snakebot.common.numbers import numbers
from snakebot.common.sim_config import SimConfig
from snakebot.common.worlds import add_world
from snakebot.worker.model_cache import (
    DEFAULT_CAPACITY,
    DEFAULT_MAX_BYTES,
    BoundedModels,
    compiled_bytes,
)

MAX_SERVO_VELOCITY = 2 * 3.141592653589793  # rad/s, the velocity-servo reading's bound

ROBOT_CONTYPE = 1  # robot geoms collide with the world; with each other when self-colliding
WORLD_CONAFFINITY = 1

# The measurement sensors, in sensordata order: (name, values per segment or actuator).
SENSOR_LAYOUT = (("contact", 1), ("position", 3), ("orientation", 4), ("force", 1),
                 ("velocity", 1))


@dataclasses.dataclass(frozen=True)
class SnakeModel:
    """A compiled model and the indices the trial needs.

    Attributes:
        model: The compiled MuJoCo model.
        root_body: Body id of the middle (free) segment: its subtree is the whole robot.
        segment_bodies: Body ids of segments 0..n-1, head first.
        mjcf: The MJCF text the model was compiled from.
        workspace: A scratch ``MjData`` that trials reset and reuse (one trial at a time
            per process: a worker is single-threaded).
    """

    model: mujoco.MjModel
    root_body: int
    segment_bodies: tuple[int, ...]
    mjcf: str
    workspace: mujoco.MjData = dataclasses.field(repr=False, compare=False)

    def sensor_slices(self) -> dict[str, slice]:
        """Where each measurement lies in one row of ``sensordata`` (see SENSOR_LAYOUT)."""
        segments, actuators = len(self.segment_bodies), self.model.nu
        slices, start = {}, 0
        for name, width in SENSOR_LAYOUT:
            count = width * (segments if name in ("contact", "position", "orientation")
                             else actuators)
            slices[name] = slice(start, start + count)
            start += count
        slices["com"] = slice(start, start + 3)
        return slices


_fmt = numbers  # every value of the Snakebot's MJCF in full


def _add_universal_joint(body: etree._Element, joint: int, toward_x: float,
                         head_side: bool, hinge_order: str) -> None:
    # On the head side the child is segment i and its parent segment i+1, so axes flip and
    # the hinge order reverses to keep "rotation of i+1 relative to i" on both sides.
    sign = -1.0 if head_side else 1.0
    hinges = [("yaw", (0.0, 0.0, sign)), ("pitch", (0.0, sign, 0.0))]
    if hinge_order == "pitch-yaw":
        hinges.reverse()
    if head_side:
        hinges.reverse()
    for axis_name, axis in hinges:
        etree.SubElement(body, "joint", name=f"{axis_name}{joint}", type="hinge",
                         pos=_fmt(toward_x, 0, 0), axis=_fmt(*axis))


def _segment(parent: etree._Element, index: int, x: float) -> etree._Element:
    body = etree.SubElement(parent, "body", name=f"seg{index}", pos=_fmt(x, 0, 0))
    return body


def add_scene_assets(root: etree._Element) -> None:
    """The offscreen frame size and the checkered ground material, shared by every robot's
    model (rendering only)."""
    visual = etree.SubElement(root, "visual")
    etree.SubElement(visual, "global", offwidth="1280", offheight="720")
    asset = etree.SubElement(root, "asset")
    etree.SubElement(asset, "texture", name="grid", type="2d", builtin="checker",
                     rgb1=".82 .80 .74", rgb2=".70 .68 .62", width="512", height="512")
    etree.SubElement(asset, "material", name="ground", texture="grid", texrepeat="20 20")


def mjcf_text(sim: SimConfig, markers: bool = False) -> str:
    """The MJCF document of the robot in its environment, with its damage.

    Args:
        sim: Model and trial parameters.
        markers: Add a massless, collision-free stripe along each segment's back (its local
            +z), so that pictures show how the segments turn (rendering only: the physics
            is the same with or without).

    Returns:
        MJCF XML text.
    """
    radius = sim.diameter / 2
    limit = sim.joint_limit
    root = etree.Element("mujoco", model="snakebot")
    etree.SubElement(root, "compiler", angle="radian", autolimits="true")
    option = etree.SubElement(root, "option", timestep=_fmt(sim.timestep),
                              integrator=sim.integrator, solver=sim.solver, cone="pyramidal")
    add_scene_assets(root)
    default = etree.SubElement(root, "default")
    # Driven joints are damped by their servo (sim.servo_damping); a dead actuator's joint
    # by its gears only (sim.damping), set on the joint below where the two differ.
    etree.SubElement(default, "joint", armature=_fmt(sim.armature),
                     damping=_fmt(sim.servo_damping), range=_fmt(-limit, limit))
    etree.SubElement(default, "geom", type="sphere", size=_fmt(radius),
                     mass=_fmt(sim.segment_mass), friction=_fmt(sim.friction, 0.005, 0.0001),
                     condim="3", contype=str(ROBOT_CONTYPE),
                     conaffinity=str(ROBOT_CONTYPE if sim.self_collision else 0),
                     rgba=".25 .45 .75 1")
    # One servo default only: MuJoCo's actuator shortcuts share one default, the last wins.
    if sim.servo == "position":
        etree.SubElement(default, "position", kp=_fmt(sim.kp),
                         forcerange=_fmt(-sim.torque_limit, sim.torque_limit),
                         ctrlrange=_fmt(-limit, limit))
    else:
        etree.SubElement(default, "velocity", kv=_fmt(sim.kv),
                         forcerange=_fmt(-sim.torque_limit, sim.torque_limit),
                         ctrlrange=_fmt(-MAX_SERVO_VELOCITY, MAX_SERVO_VELOCITY))
    world = etree.SubElement(root, "worldbody")
    etree.SubElement(world, "light", pos="0 0 4", dir="0 0 -1", directional="true")
    etree.SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05",
                     material="ground", contype="0", conaffinity=str(WORLD_CONAFFINITY),
                     friction=_fmt(sim.friction, 0.005, 0.0001))
    add_world(world, sim)
    if world.find(".//freejoint") is None:
        # The robot is the only moving body (one kinematic tree): MuJoCo's island solver
        # can only find the one island, and skipping the search is 4-5% faster with
        # bit-identical trials (docs/benchmarks.md). Worlds of loose boxes keep it.
        etree.SubElement(option, "flag", island="disable")

    n = sim.segments
    middle = n // 2
    spacing = sim.diameter
    root_body = etree.SubElement(world, "body", name=f"seg{middle}",
                                 pos=_fmt((middle - middle) * spacing, 0, radius))
    etree.SubElement(root_body, "freejoint", name="root")
    etree.SubElement(root_body, "geom", name=f"geom{middle}", rgba=".85 .35 .25 1")
    if markers:
        _add_marker(root_body, radius)
    # Head side: segments middle-1 .. 0, each one step further along +x.
    parent = root_body
    for index in range(middle - 1, -1, -1):
        body = _segment(parent, index, spacing)
        _add_universal_joint(body, joint=index, toward_x=-radius, head_side=True,
                             hinge_order=sim.hinge_order)
        etree.SubElement(body, "geom", name=f"geom{index}",
                         **({"rgba": ".95 .75 .2 1"} if index == 0 else {}))
        parent = body
    # Tail side: segments middle+1 .. n-1, each one step further along -x.
    parent = root_body
    for index in range(middle + 1, n):
        body = _segment(parent, index, -spacing)
        _add_universal_joint(body, joint=index - 1, toward_x=radius, head_side=False,
                             hinge_order=sim.hinge_order)
        etree.SubElement(body, "geom", name=f"geom{index}")
        parent = body

    damage = parse_damage(sim.damage, sim.segments)
    dead = {"yaw": damage.dead_yaw | damage.frozen, "pitch": damage.dead_pitch | damage.frozen}
    actuators = etree.SubElement(root, "actuator")
    for joint in range(sim.joints):
        for axis_name in ("yaw", "pitch"):
            servo = etree.SubElement(actuators, sim.servo, name=f"{axis_name}{joint}_servo",
                                     joint=f"{axis_name}{joint}")
            if joint in dead[axis_name]:  # a dead actuator: no torque, the hinge swings free
                servo.set("kp" if sim.servo == "position" else "kv", "0")
                if sim.servo_damping != sim.damping:
                    hinge = root.find(f".//joint[@name='{axis_name}{joint}']")
                    hinge.set("damping", _fmt(sim.damping))
    if damage.frozen:
        equality = etree.SubElement(root, "equality")
        for joint in sorted(damage.frozen):
            for axis_name in ("yaw", "pitch"):  # locked straight
                etree.SubElement(equality, "joint", joint1=f"{axis_name}{joint}",
                                 polycoef="0 0 0 0 0")
    if markers:
        for body in world.iter("body"):
            if body.get("name", "").startswith("seg") and body.get("name") != f"seg{middle}":
                _add_marker(body, radius)
    _add_sensors(root, n, actuators, f"seg{middle}")
    etree.indent(root, space="  ")
    text: str = etree.tostring(root, encoding="unicode")
    return text


def _add_marker(body: etree._Element, radius: float) -> None:
    """A white stripe across the top of a segment: visible, massless, never colliding."""
    etree.SubElement(body, "geom", type="box", size=_fmt(radius * 0.2, radius * 0.75, 0.004),
                     pos=_fmt(0, 0, radius), mass="0", contype="0", conaffinity="0",
                     rgba=".95 .95 .95 1")


def _add_sensors(root: etree._Element, segments: int, actuators: etree._Element,
                 root_body: str) -> None:
    """The measurement sensors, in SENSOR_LAYOUT order, then the centre of mass."""
    sensor = etree.SubElement(root, "sensor")
    for index in range(segments):  # contacts with the ground and fixed obstacles
        etree.SubElement(sensor, "contact", name=f"touch{index}", geom1=f"geom{index}",
                         body2="world", data="found")
    for index in range(segments):
        etree.SubElement(sensor, "framepos", objtype="body", objname=f"seg{index}")
    for index in range(segments):
        etree.SubElement(sensor, "framequat", objtype="body", objname=f"seg{index}")
    for kind in ("actuatorfrc", "actuatorvel"):
        for servo in actuators:
            etree.SubElement(sensor, kind, actuator=servo.get("name"))
    etree.SubElement(sensor, "subtreecom", name="com", body=root_body)


# Fields of SimConfig that only concern the trial or the fitness, not the compiled model.
_TRIAL_ONLY = frozenset({"control_dt", "duration", "forward_only", "max_com_speed",
                         "max_com_height", "genh_drives", "time_unit", "segment_index",
                         "angle_unit"})


def model_key(sim: SimConfig) -> tuple[tuple[str, object], ...]:
    """The part of a config that decides the compiled model (a hashable key)."""
    return tuple((f.name, getattr(sim, f.name)) for f in dataclasses.fields(sim)
                 if f.name not in _TRIAL_ONLY)


class ModelCache(BoundedModels[SimConfig, SnakeModel]):
    """Compiled Snakebot models by model-relevant config (see
    :class:`snakebot.worker.model_cache.BoundedModels`: bounded by count and memory).

    A worker owns one, so that each model is compiled once and reused across trials.
    """

    def __init__(self, capacity: int = DEFAULT_CAPACITY,
                 max_bytes: int = DEFAULT_MAX_BYTES) -> None:
        super().__init__(build_model, model_key,
                         lambda snake: compiled_bytes(snake.model, snake.workspace),
                         capacity, max_bytes)


def build_model(sim: SimConfig, markers: bool = False) -> SnakeModel:
    """Compile the model for a config.

    Args:
        sim: Model and trial parameters.
        markers: Add the segments' back stripes (for rendering; see :func:`mjcf_text`).

    Returns:
        The compiled model with its body indices. Treat it as read-only.

    Raises:
        ValueError: When MuJoCo refuses the generated model.
    """
    text = mjcf_text(sim, markers)
    model = mujoco.MjModel.from_xml_string(text)
    segment_bodies = tuple(
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"seg{i}") for i in range(sim.segments))
    return SnakeModel(model=model, root_body=segment_bodies[sim.segments // 2],
                      segment_bodies=segment_bodies, mjcf=text, workspace=mujoco.MjData(model))
