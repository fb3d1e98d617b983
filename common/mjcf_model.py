"""A user's model compiled from its bundle, and what a trial drives and tracks on it.

The rules that need MuJoCo, after those of ``common/mjcf_rules.py``: the bundle compiles
from its text and assets alone; its compiled buffer is at most :data:`MAX_COMPILED_BYTES`
and its data's arena (``<size memory>``, else MuJoCo's default for the model) at most
:data:`MAX_ARENA_BYTES`, each refusal naming the biggest item; every actuator the program
drives has a control range (or, for a position servo, a joint with a range); the tracked
body exists. See docs/mjcf.md.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence

import mujoco
import numpy as np

from snakebot.common.mjcf_rules import MAX_BODIES, ModelError, check_model_text

MAX_COMPILED_BYTES = 160 * 1024 * 1024  # the compiled model's buffer (meshes, textures...)
MAX_ARENA_BYTES = 96 * 1024 * 1024  # its data's arena (<size memory>)
AXES: Mapping[str, tuple[float, float]] = {"x": (1.0, 0.0), "-x": (-1.0, 0.0),
                                           "y": (0.0, 1.0), "-y": (0.0, -1.0)}


@dataclasses.dataclass(frozen=True)
class Drive:
    """What a trial drives and tracks on a compiled model.

    Attributes:
        actuators: The actuators the program drives, in its output order (output ``k``:
            GenH where ``k`` is even, GenV where odd, with ``segment`` = ``k // 2``).
        kinds: Each driven actuator's kind (``motor``, ``position``, ``velocity``,
            ``general``) and transmission, for messages and docs.
        low: Their control ranges' lower ends.
        high: ... and upper ends.
        idle: Names of the actuators left at 0 (not in ``mjcf.actuators``).
        track: The tracked body (its travel is the fitness).
        substeps: Physics steps per control step.
        control_dt: The control period in seconds (``substeps`` x the physics step).
        control_steps: Control steps in a trial.
    """

    actuators: np.ndarray
    kinds: tuple[str, ...]
    low: np.ndarray
    high: np.ndarray
    idle: tuple[str, ...]
    track: int
    substeps: int
    control_dt: float
    control_steps: int


def compile_bundle(text: str, assets: Mapping[str, bytes], timestep: float = 0.0
                   ) -> mujoco.MjModel:
    """Check and compile a bundle: the ``mujoco.MjModel``, its physics step ``timestep``
    where that is not 0 (else the model's own).

    Raises:
        ModelError: When the text breaks a rule of ``common/mjcf_rules.py``, names an asset
            that ``assets`` lacks, does not compile, or is over a size bound.
    """
    check_model_text(text, assets)
    try:
        model = mujoco.MjModel.from_xml_string(text, dict(assets))
    except ValueError as exc:
        raise ModelError(f"MuJoCo does not compile the model: {exc}") from None
    if model.nbody - 1 > MAX_BODIES:
        raise ModelError(f"the model has {model.nbody - 1} bodies, over the bound of "
                         f"{MAX_BODIES}")
    if model.nbuffer > MAX_COMPILED_BYTES:
        item, size = biggest_item(model)
        raise ModelError(f"the compiled model takes {model.nbuffer:,} bytes, over the bound "
                         f"of {MAX_COMPILED_BYTES:,}; its biggest item is {item} "
                         f"({size:,} bytes)")
    if model.narena > MAX_ARENA_BYTES:
        raise ModelError(f"the model's data would take {model.narena:,} bytes of arena "
                         f"(<size memory>, else MuJoCo's default for this model), over the "
                         f"bound of {MAX_ARENA_BYTES:,}")
    if timestep:
        model.opt.timestep = timestep
    return model


def biggest_item(model: mujoco.MjModel) -> tuple[str, int]:
    """The biggest texture, mesh or heightfield of a compiled model and about how many
    bytes it takes (``("nothing", 0)`` when it has none)."""
    items: list[tuple[int, str]] = [(0, "nothing")]
    for t in range(model.ntex):
        size = int(model.tex_width[t]) * int(model.tex_height[t]) * int(model.tex_nchannel[t])
        items.append((size, f"texture {_name(model, mujoco.mjtObj.mjOBJ_TEXTURE, t)!r}"))
    for m in range(model.nmesh):
        size = 12 * (int(model.mesh_vertnum[m]) + int(model.mesh_normalnum[m])
                     + int(model.mesh_facenum[m]))
        items.append((size, f"mesh {_name(model, mujoco.mjtObj.mjOBJ_MESH, m)!r}"))
    for h in range(model.nhfield):
        size = 4 * int(model.hfield_nrow[h]) * int(model.hfield_ncol[h])
        items.append((size, f"heightfield {_name(model, mujoco.mjtObj.mjOBJ_HFIELD, h)!r}"))
    size, item = max(items)
    return item, size


def _name(model: mujoco.MjModel, kind: mujoco.mjtObj, index: int) -> str:
    return mujoco.mj_id2name(model, kind, index) or f"#{index}"


def actuator_kind(model: mujoco.MjModel, actuator: int) -> str:
    """An actuator's kind as MJCF's shortcuts name it, and its transmission."""
    bias = model.actuator_biastype[actuator]
    gain = model.actuator_gaintype[actuator]
    prm = model.actuator_biasprm[actuator]
    fixed_gain = gain == mujoco.mjtGain.mjGAIN_FIXED
    no_dynamics = model.actuator_dyntype[actuator] == mujoco.mjtDyn.mjDYN_NONE
    if fixed_gain and bias == mujoco.mjtBias.mjBIAS_NONE and no_dynamics:
        kind = "motor"
    elif fixed_gain and bias == mujoco.mjtBias.mjBIAS_AFFINE and prm[1] < 0:
        kind = "position"
    elif fixed_gain and bias == mujoco.mjtBias.mjBIAS_AFFINE and prm[1] == 0 and prm[2] < 0:
        kind = "velocity"
    else:
        kind = "general"
    transmission = {mujoco.mjtTrn.mjTRN_JOINT: "joint", mujoco.mjtTrn.mjTRN_TENDON: "tendon",
                    mujoco.mjtTrn.mjTRN_JOINTINPARENT: "joint",
                    mujoco.mjtTrn.mjTRN_SITE: "site", mujoco.mjtTrn.mjTRN_BODY: "body",
                    mujoco.mjtTrn.mjTRN_SLIDERCRANK: "slider-crank"}.get(
                        mujoco.mjtTrn(model.actuator_trntype[actuator]), "other")
    return f"{kind} on a {transmission}"


def control_range(model: mujoco.MjModel, actuator: int) -> tuple[float, float]:
    """An actuator's control range; for a position servo on a joint without one, its
    joint's range.

    Raises:
        ModelError: When it has neither.
    """
    if model.actuator_ctrllimited[actuator]:
        low, high = model.actuator_ctrlrange[actuator]
        return float(low), float(high)
    kind = actuator_kind(model, actuator)
    if kind == "position on a joint":
        joint = model.actuator_trnid[actuator, 0]
        if model.jnt_limited[joint]:
            low, high = model.jnt_range[joint]
            return float(low), float(high)
    name = _name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, actuator)
    raise ModelError(f"actuator {name} ({kind}) has no ctrlrange"
                     + (" and its joint no range" if kind.startswith("position") else "")
                     + ": the program's value cannot be scaled to it (give it a ctrlrange, "
                       "or leave it out of mjcf.actuators)")


def driven_actuators(model: mujoco.MjModel, names: Sequence[str]) -> list[int]:
    """The actuators the program drives: those named, in that order, else all of them in
    the model's order.

    Raises:
        ModelError: On an unknown or repeated name, or a model with no actuator.
    """
    if not names:
        if model.nu == 0:
            raise ModelError("the model has no actuator for the program to drive")
        return list(range(model.nu))
    known = {_name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a): a for a in range(model.nu)}
    chosen = []
    for name in names:
        if name not in known:
            raise ModelError(f"mjcf.actuators names {name!r}, which the model does not have "
                             f"(it has: {', '.join(known) or 'none'})")
        if known[name] in chosen:
            raise ModelError(f"mjcf.actuators names {name!r} twice")
        chosen.append(known[name])
    return chosen


def tracked_body(model: mujoco.MjModel, name: str) -> int:
    """The body whose travel is the fitness: the one named, else the root of the first
    joint's tree (a gymnasium or dm_control robot's torso).

    Raises:
        ModelError: On an unknown name, or a model with no joint.
    """
    if name:
        body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
        if body < 1:
            bodies = [_name(model, mujoco.mjtObj.mjOBJ_BODY, b) for b in range(1, model.nbody)]
            raise ModelError(f"mjcf.track_body names {name!r}, which the model does not have "
                             f"(it has: {', '.join(bodies[:20]) or 'none'})")
        return int(body)
    if model.njnt == 0:
        raise ModelError("the model has no joint: nothing of it can move")
    return int(model.body_rootid[model.jnt_bodyid[0]])


def drive_of(model: mujoco.MjModel, actuators: Sequence[str], track_body: str,
             duration: float, control_dt: float) -> Drive:
    """Inspect a compiled model for a trial (see :class:`Drive`).

    Args:
        model: The compiled model (its physics step already the trial's).
        actuators: ``mjcf.actuators``.
        track_body: ``mjcf.track_body``.
        duration: The trial's length in seconds.
        control_dt: The wanted control period: rounded to a whole number of physics steps.

    Raises:
        ModelError: As :func:`driven_actuators`, :func:`control_range` and
            :func:`tracked_body`.
    """
    driven = driven_actuators(model, actuators)
    ranges = np.array([control_range(model, a) for a in driven], dtype=np.float64)
    idle = tuple(_name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in range(model.nu)
                 if a not in driven)
    timestep = float(model.opt.timestep)
    substeps = max(1, round(control_dt / timestep))
    period = substeps * timestep
    steps = max(1, round(duration / period))
    if not math.isfinite(period) or steps * substeps > 1_000_000:
        raise ModelError(f"a trial of {steps * substeps:,} physics steps (step "
                         f"{timestep:g} s) is over the bound of 1,000,000")
    return Drive(np.array(driven, dtype=np.int64),
                 tuple(actuator_kind(model, a) for a in driven), ranges[:, 0], ranges[:, 1],
                 idle, tracked_body(model, track_body), substeps, period, steps)
