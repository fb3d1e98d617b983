"""The hexapod as a MuJoCo model: Rodney's proportions, two servos per leg.

A box body (14 x 5 inches by default) with six legs at its sides, front, middle and rear.
Each leg hangs from its hip by two hinges: *swing* about the vertical axis (positive moves
the foot forward, +x) and *elevation* about the body's long axis (positive lifts the foot
up and out); each leg is one capsule from the hip outward and down to a spherical foot.
Position servos drive every hinge. The body starts level on its six feet, head at +x.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
from lxml import etree

from snakebot.common.hexapod_config import HexapodConfig, dead_legs
from snakebot.common.numbers import numbers
from snakebot.worker.hexapod.network import LEG_NAMES, LEGS
from snakebot.worker.model import add_scene_assets
from snakebot.worker.model_cache import DEFAULT_MAX_BYTES, BoundedModels, compiled_bytes

FOOT_RADIUS = 0.01
LEG_OUTWARD = 0.35  # share of the leg's length that points outward (the rest, down)


@dataclasses.dataclass(frozen=True)
class HexapodModel:
    """A compiled hexapod model and the indices a trial needs.

    Attributes:
        model: The compiled model.
        torso: Body id of the body.
        swing_qpos: qpos addresses of the six swing hinges, leg order L1, R1, L2, R2, L3, R3.
        feet: Geom ids of the six feet, in the same order.
        mjcf: The MJCF text.
        workspace: A scratch ``MjData`` that trials reset and reuse.
    """

    model: mujoco.MjModel
    torso: int
    swing_qpos: tuple[int, ...]
    feet: tuple[int, ...]
    mjcf: str
    workspace: mujoco.MjData = dataclasses.field(repr=False, compare=False)


def _fmt(*values: float) -> str:
    return numbers(*values, digits=6)


def hips(config: HexapodConfig) -> list[tuple[float, float]]:
    """(x, y) of each hip on the body, leg order L1, R1, L2, R2, L3, R3."""
    front = 0.4 * config.body_length
    return [(front * (1 - row), (1 if leg % 2 == 0 else -1) * config.body_width / 2)
            for leg in range(LEGS) for row in [leg // 2]]


def standing_height(config: HexapodConfig) -> float:
    """Height of the body's centre when it stands on straight-down legs."""
    down = config.leg_length * math.sqrt(1 - LEG_OUTWARD ** 2)
    return down + FOOT_RADIUS


def mjcf_text(config: HexapodConfig) -> str:
    """The MJCF document of the hexapod on flat ground."""
    root = etree.Element("mujoco", model="hexapod")
    etree.SubElement(root, "compiler", angle="radian", autolimits="true",
                     balanceinertia="true")
    etree.SubElement(root, "option", timestep=repr(config.timestep), integrator="implicitfast")
    add_scene_assets(root)
    default = etree.SubElement(root, "default")
    etree.SubElement(default, "joint", damping=repr(config.damping),
                     armature=repr(config.armature), range=_fmt(-math.pi / 2, math.pi / 2))
    etree.SubElement(default, "geom", friction=_fmt(config.friction, 0.005, 0.0001),
                     condim="3")
    etree.SubElement(default, "position", kp=repr(config.kp),
                     forcerange=_fmt(-config.torque_limit, config.torque_limit),
                     ctrlrange=_fmt(-math.pi / 2, math.pi / 2))
    world = etree.SubElement(root, "worldbody")
    etree.SubElement(world, "light", pos="0 0 3", dir="0 0 -1", directional="true")
    etree.SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05",
                     material="ground")
    height = standing_height(config) + 0.002
    torso = etree.SubElement(world, "body", name="torso", pos=_fmt(0, 0, height))
    etree.SubElement(torso, "freejoint", name="root")
    etree.SubElement(torso, "geom", name="body", type="box",
                     size=_fmt(config.body_length / 2, config.body_width / 2,
                               config.body_height / 2), mass=repr(config.body_mass),
                     rgba=".85 .35 .25 1")
    out = config.leg_length * LEG_OUTWARD
    down = config.leg_length * math.sqrt(1 - LEG_OUTWARD ** 2)
    for leg, (x, y) in enumerate(hips(config)):
        side = 1.0 if y > 0 else -1.0
        body = etree.SubElement(torso, "body", name=f"leg{leg}", pos=_fmt(x, y, 0))
        # Positive swing moves the foot forward, positive elevation lifts it, on both sides.
        etree.SubElement(body, "joint", name=f"swing{leg}", type="hinge",
                         axis=_fmt(0, 0, -side))
        etree.SubElement(body, "joint", name=f"lift{leg}", type="hinge", axis=_fmt(side, 0, 0))
        etree.SubElement(body, "geom", type="capsule", size="0.006",
                         fromto=_fmt(0, 0, 0, 0, side * out, -down), mass=repr(config.leg_mass),
                         rgba=".3 .5 .7 1")
        etree.SubElement(body, "geom", name=f"foot{leg}", type="sphere",
                         size=repr(FOOT_RADIUS), pos=_fmt(0, side * out, -down),
                         mass=repr(config.leg_mass / 4), rgba=".2 .2 .2 1")
    actuators = etree.SubElement(root, "actuator")
    dead = dead_legs(config.damage)
    for leg in range(LEGS):
        for joint in ("swing", "lift"):
            servo = etree.SubElement(actuators, "position", name=f"{joint}{leg}_servo",
                                     joint=f"{joint}{leg}")
            if leg in dead:  # a dead servo: no torque, the leg swings free (damped)
                servo.set("kp", "0")
    sensor = etree.SubElement(root, "sensor")
    for leg in range(LEGS):
        etree.SubElement(sensor, "contact", name=f"touch{leg}", geom1=f"foot{leg}",
                         body2="world", data="found")
    etree.indent(root, space="  ")
    text: str = etree.tostring(root, encoding="unicode")
    return text


def build_model(config: HexapodConfig) -> HexapodModel:
    """Compile the hexapod for a config.

    Raises:
        ValueError: When MuJoCo refuses the generated model.
    """
    text = mjcf_text(config)
    model = mujoco.MjModel.from_xml_string(text)
    swing = tuple(model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT,
                                                      f"swing{leg}")] for leg in range(LEGS))
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    feet = tuple(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"foot{leg}")
                 for leg in range(LEGS))
    return HexapodModel(model, torso, swing, feet, text, mujoco.MjData(model))


_MODEL_KEYS = ("body_length", "body_width", "body_height", "body_mass", "leg_length",
               "leg_mass", "kp", "torque_limit", "damping", "armature", "friction",
               "timestep", "damage")


def model_key(config: HexapodConfig) -> tuple[object, ...]:
    """The part of a config that decides the compiled model."""
    return tuple(getattr(config, name) for name in _MODEL_KEYS)


class HexapodModels(BoundedModels[HexapodConfig, HexapodModel]):
    """Compiled hexapods by model-relevant settings (bounded by count and memory)."""

    def __init__(self, capacity: int = 4, max_bytes: int = DEFAULT_MAX_BYTES) -> None:
        super().__init__(build_model, model_key,
                         lambda hexapod: compiled_bytes(hexapod.model, hexapod.workspace),
                         capacity, max_bytes)


__all__ = ["LEG_NAMES", "HexapodModel", "HexapodModels", "build_model", "mjcf_text"]
