"""Phase 2: the hexapod walking on its CPG, the paper's Table 2 fitness and the leg phases.

The network is stepped every ``hexapod.neuron_dt``; between its steps the servo targets
hold. Leg l's swing target is ``+-(f(x_swing) - 0.5) 2 swing_deg`` (the sign flipped by the
genotype's 65th bit) and its elevation target ``f(x_elevation) lift_deg``: the paper's
linear map theta = x m + b from the neuron's output.

Fitness (Table 2, our reading): 0 when the swing neurons do not oscillate; otherwise, with L
the inches walked along the body's initial axis (positive forward) and T the degrees turned
(the net change of heading), ``|L| - T / 10`` when walking forward and
``backward_credit x |L| - T / 10`` when walking backward, floored at 0.

Gait: each leg's phase is the phase of its swing joint at the oscillation's fundamental
frequency over the trial's second half, relative to leg L1. ``tripod``: L1, R2, L3 in phase
and R1, L2, R3 in antiphase with them (each within 45 degrees); ``wave``: both legs of each
pair in phase and the rows apart (a wave along the body, front and rear rows at least 45
degrees apart); ``ripple``: on both sides the same lag from each leg to the one behind it,
neither near 0 nor near 180 degrees (a metachronal wave along each side, the two sides out of
phase: not the paper's wave, whose pairs move together); ``still``: no oscillation;
``other``: any other pattern.
"""

from __future__ import annotations

import dataclasses
import math
import time

import mujoco
import numpy as np

from snakebot.common.cpg import CpgParameters
from snakebot.common.hexapod_config import INCH, HexapodConfig
from snakebot.common.result import Status
from snakebot.worker.hexapod.model import HexapodModel
from snakebot.worker.hexapod.network import LEG_NAMES, LEGS, Network

TOLERANCE_DEG = 45.0
OSCILLATING = 0.2  # range of a swing neuron's output that counts as oscillating
_DIVERGENCE = (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS,
               mujoco.mjtWarning.mjWARN_BADQVEL)
TRIPOD = {"L1": 0, "R2": 0, "L3": 0, "R1": 180, "L2": 180, "R3": 180}


@dataclasses.dataclass(frozen=True)
class Walk:
    """What a walking trial produced.

    Attributes:
        status: ``ok``, ``unstable`` or ``timeout``.
        error: Why it did not end ``ok``.
        distance_in: L, inches along the initial body axis (negative: backward).
        turn_deg: T, degrees turned (net change of heading, absolute).
        oscillating: Whether the swing neurons oscillated.
        phases_deg: Each leg's swing phase relative to L1, degrees in [0, 360).
        gait: ``tripod``, ``wave``, ``ripple``, ``other`` or ``still``.
        body_path: The body's centre at every control step, (steps + 1, 3).
        contacts: Whether each foot touches the ground at every control step, (steps, 6).
        static_share: Share of control steps with the robot's centre of mass above the
            support polygon of the feet on the ground (statically stable: it would stand
            if frozen there; Rodney "is always statically balanced").
        airborne_share: Share of control steps with no foot on the ground.
        qpos_path: The joint state at every control step (to render frames).
        sim_seconds: Simulated time covered.
    """

    status: Status
    error: str
    distance_in: float
    turn_deg: float
    oscillating: bool
    phases_deg: tuple[float, ...]
    gait: str
    body_path: np.ndarray
    qpos_path: np.ndarray
    sim_seconds: float
    contacts: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, LEGS), bool))
    static_share: float = 0.0
    airborne_share: float = 0.0


def _heading(quaternion: np.ndarray) -> float:
    w, x, y, z = quaternion
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def _phases(swing: np.ndarray) -> tuple[float, ...]:
    """Phase of each leg's swing at the fundamental frequency, relative to leg 0."""
    centred = swing - swing.mean(axis=0)
    spectrum = np.fft.rfft(centred, axis=0)
    power = (np.abs(spectrum) ** 2).sum(axis=1)
    power[0] = 0.0
    peak = int(np.argmax(power))
    angles = np.angle(spectrum[peak])
    relative = np.degrees(angles - angles[0]) % 360.0
    return tuple(float(a) for a in relative)


def _near(a: float, b: float) -> bool:
    return abs((a - b + 180.0) % 360.0 - 180.0) <= TOLERANCE_DEG


def classify(oscillating: bool, phases: tuple[float, ...]) -> str:
    """The gait class of the legs' phases (see the module docstring)."""
    if not oscillating:
        return "still"
    phase = dict(zip(LEG_NAMES, phases, strict=True))
    if all(_near(phase[leg], target) for leg, target in TRIPOD.items()):
        return "tripod"
    rows = [(phase[f"L{r}"], phase[f"R{r}"]) for r in (1, 2, 3)]
    pairs_together = all(_near(left, right) for left, right in rows)
    if pairs_together and not _near(rows[0][0], rows[2][0]):
        return "wave"
    lags = [((phase[f"{side}{row + 1}"] - phase[f"{side}{row}"]) % 360.0)
            for side in "LR" for row in (1, 2)]
    if (all(_near(lag, lags[0]) for lag in lags)
            and not (_near(lags[0], 0.0) or _near(lags[0], 180.0))):
        return "ripple"
    return "other"


def walk(params: CpgParameters, config: HexapodConfig, hexapod: HexapodModel,
         deadline: float | None = None, record_qpos: bool = False) -> Walk:
    """One walking trial of a genotype's network on the hexapod."""
    model, data = hexapod.model, hexapod.workspace
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    network = Network(params, config.rate, config.initial_seed)
    steps, substeps, per_neuron = (config.control_steps, config.substeps,
                                   config.steps_per_neuron)
    swing_sign = -1.0 if params.reverse_swing else 1.0
    swing_amp, lift_amp = math.radians(config.swing_deg), math.radians(config.lift_deg)
    body = data.xpos[hexapod.torso]
    path = np.full((steps + 1, 3), np.nan)
    headings = np.full(steps + 1, np.nan)
    swings = np.full((steps, LEGS), np.nan)
    outputs = np.zeros((steps, 2 * LEGS))
    contacts = np.zeros((steps, LEGS), dtype=bool)
    qpos = np.full((steps + 1, model.nq), np.nan) if record_qpos else None
    status, error = Status.OK, ""
    output = network.step()
    target = _targets(output, swing_sign, swing_amp, lift_amp)
    slew = math.radians(config.servo_speed_dps) * config.control_dt
    stable = 0
    for step in range(steps):
        if step % per_neuron == 0 and step:
            output = network.step()
        wanted = _targets(output, swing_sign, swing_amp, lift_amp)
        target = target + np.clip(wanted - target, -slew, slew) if slew else wanted
        data.ctrl[:] = target
        path[step], headings[step] = body, _heading(data.xquat[hexapod.torso])
        swings[step] = data.qpos[list(hexapod.swing_qpos)]
        outputs[step] = output
        contacts[step] = data.sensordata[:LEGS] > 0
        stable += _statically_stable(data.geom_xpos[list(hexapod.feet)][contacts[step], :2],
                                     data.subtree_com[hexapod.torso, :2])
        if qpos is not None:
            qpos[step] = data.qpos
        mujoco.mj_step(model, data, substeps)
        if deadline is not None and step % 50 == 0 and time.monotonic() > deadline:
            status, error = Status.TIMEOUT, f"wall-clock limit reached at step {step + 1}"
            break
    else:
        path[steps], headings[steps] = body, _heading(data.xquat[hexapod.torso])
        if qpos is not None:
            qpos[steps] = data.qpos
    if status is Status.OK:
        status, error = _stability(data, path, config)
    if status is not Status.OK:
        return Walk(status, error, 0.0, 0.0, False, (0.0,) * LEGS, "still", path,
                    qpos if qpos is not None else np.empty((0, model.nq)), float(data.time))
    distance = float(path[-1, 0] - path[0, 0]) / INCH
    turned = abs(float(np.degrees(np.unwrap(headings)[-1] - headings[0])))
    second = outputs[steps // 2:, 0::2]
    oscillating = bool((np.ptp(second, axis=0) >= OSCILLATING).all())
    phases = _phases(swings[steps // 2:])
    return Walk(status, error, distance, turned, oscillating, phases,
                classify(oscillating, phases), path,
                qpos if qpos is not None else np.empty((0, model.nq)), float(data.time),
                contacts, stable / steps, float((~contacts.any(axis=1)).mean()))


def _targets(output: np.ndarray, swing_sign: float, swing_amp: float,
             lift_amp: float) -> np.ndarray:
    """Servo targets of the 12 joints from the neurons' outputs (theta = x m + b)."""
    target = np.empty(2 * LEGS)
    target[0::2] = swing_sign * (output[0::2] - 0.5) * 2 * swing_amp
    target[1::2] = output[1::2] * lift_amp
    return target


def _statically_stable(feet: np.ndarray, com: np.ndarray) -> bool:
    """Whether ``com`` (x, y) lies in the convex hull of the feet on the ground, (n, 2)."""
    if len(feet) < 3:
        return False
    points = sorted(map(tuple, feet))
    hull: list[tuple[float, float]] = []
    for sweep in (points, points[::-1]):  # Andrew's monotone chain: lower, then upper
        start = len(hull)
        for point in sweep:
            while len(hull) >= start + 2 and _cross(hull[-2], hull[-1], point) <= 0:
                hull.pop()
            hull.append(point)
        hull.pop()
    if len(hull) < 3:
        return False
    return all(_cross(hull[i], hull[(i + 1) % len(hull)], tuple(com)) >= 0
               for i in range(len(hull)))


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))


def _stability(data: mujoco.MjData, path: np.ndarray,
               config: HexapodConfig) -> tuple[Status, str]:
    for warning in _DIVERGENCE:
        if data.warning[warning].number > 0:
            return Status.UNSTABLE, f"simulation diverged ({warning.name})"
    if not (np.isfinite(path).all() and np.isfinite(data.qpos).all()):
        return Status.UNSTABLE, "simulation state became non-finite"
    speeds = np.linalg.norm(np.diff(path, axis=0), axis=1) / config.control_dt
    if speeds.max() > config.max_speed:
        return Status.UNSTABLE, (f"body moved at {speeds.max():.3g} m/s, over "
                                 f"hexapod.max_speed = {config.max_speed}")
    return Status.OK, ""


def walking_fitness(result: Walk, config: HexapodConfig) -> float:
    """Table 2's fitness of a walk (see the module docstring)."""
    if not result.oscillating:
        return 0.0
    credit = 1.0 if result.distance_in >= 0 else config.backward_credit
    return max(0.0, credit * abs(result.distance_in) - config.turn_penalty * result.turn_deg)
