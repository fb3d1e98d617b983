"""One trial of the Snakebot: step the physics under a controller, record the path.

The simulator knows controllers only through :class:`Controller`;
:func:`snakebot.worker.control.controller_for` chooses a genotype's (open-loop table or
closed-loop sensing), for evaluation and recording alike.

An open-loop trial (a :class:`TableController`) runs through ``mujoco.rollout``, the physics
stepped in C a chunk of control steps at a time; a closed-loop one is stepped from Python,
one control step at a time. Both record the same instants and give the same trial bit for
bit (tests/worker/test_trial.py): the rollout path reads the sensors of each control instant
from the rollout's rows, the acceleration-stage ones (the actuator forces) from the physics
step before it as stepping does, and it hands the trial to stepping whenever MuJoCo raises a
warning in a chunk (``mujoco.rollout`` stops integrating at a warning, where stepping goes
on).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Protocol

import mujoco
import numpy as np
from mujoco import rollout

from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.worker.model import SnakeModel

_DIVERGENCE_WARNINGS = (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS,
                        mujoco.mjtWarning.mjWARN_BADQVEL)
_DEADLINE_CHECK_EVERY = 25  # control steps between wall-clock checks, stepping
_ROLLOUT_CHUNK = 100  # control steps per rollout call (the deadline is checked between them)
_FULL_PHYSICS = mujoco.mjtState.mjSTATE_FULLPHYSICS
_ACCELERATION_STAGE = int(mujoco.mjtStage.mjSTAGE_ACC)


class Controller(Protocol):
    """Chooses the actuator targets of each control step.

    ``targets`` returns an array of length ``2 * joints``: joint ``i``'s yaw servo target at
    index ``2 i``, its pitch servo target at ``2 i + 1``.
    """

    def targets(self, step: int, sim_time: float) -> np.ndarray:
        """Targets for control step ``step`` at simulated time ``sim_time``."""
        ...


@dataclasses.dataclass(frozen=True)
class TableController:
    """Open-loop control from a precomputed (steps, 2 * joints) table."""

    table: np.ndarray

    def targets(self, step: int, sim_time: float) -> np.ndarray:
        """Row ``step`` of the table."""
        row: np.ndarray = self.table[step]
        return row


@dataclasses.dataclass(frozen=True)
class TrialOutcome:
    """What a trial produced, before any fitness is computed.

    Attributes:
        status: ``ok``, ``unstable`` (the state diverged) or ``timeout`` (wall limit hit).
        com_path: Centre of mass at the start of every control step and at the end,
            shape (steps + 1, 3); rows after an early stop are NaN.
        sim_seconds: Simulated time covered.
        error: Why the trial did not end ``ok``.
        sensor_path: The model's measurement sensors (``SnakeModel.sensor_slices``) at the
            same instants, shape (steps + 1, nsensordata): contacts, segment positions and
            orientations, actuator forces and velocities.
        qpos_path: The joint state ``qpos`` at the same instants, when recorded (for
            rendering), else ``None``.
    """

    status: Status
    com_path: np.ndarray
    sim_seconds: float
    sensor_path: np.ndarray
    error: str = ""
    qpos_path: np.ndarray | None = None


def joint_motion(outcome: TrialOutcome, snake: SnakeModel) -> tuple[np.ndarray, np.ndarray]:
    """How fast the driven joints turned and how hard their servos pushed over a trial.

    Args:
        outcome: A trial of ``snake`` (:func:`run_trial`).
        snake: The model the trial ran on (its sensor layout).

    Returns:
        The absolute joint speeds (rad/s) and actuator forces (N m), each of shape
        (steps + 1, actuators).
    """
    slices = snake.sensor_slices()
    return (np.abs(outcome.sensor_path[:, slices["velocity"]]),
            np.abs(outcome.sensor_path[:, slices["force"]]))


def run_trial(snake: SnakeModel, sim: SimConfig, controller: Controller,
              deadline: float | None = None, record_qpos: bool = False) -> TrialOutcome:
    """Simulate one trial from the resting straight pose.

    Args:
        snake: The compiled model; its workspace ``MjData`` is reset and reused.
        sim: Trial parameters (duration, control period).
        controller: Supplies the actuator targets.
        deadline: ``time.monotonic()`` value after which the trial stops as ``timeout``.
        record_qpos: Also record the joint state every control step (to render frames).

    Returns:
        The outcome, never raising for a diverging simulation: :func:`roll_out`'s for an
        open-loop table where MuJoCo raised no warning, else :func:`step_through`'s.
    """
    if isinstance(controller, TableController):
        outcome = roll_out(snake, sim, controller.table, deadline, record_qpos)
        if outcome is not None:
            return outcome
    return step_through(snake, sim, controller, deadline, record_qpos)


def step_through(snake: SnakeModel, sim: SimConfig, controller: Controller,
                 deadline: float | None = None, record_qpos: bool = False) -> TrialOutcome:
    """The trial stepped from Python, the controller asked every control step.

    Arguments and result as :func:`run_trial`'s, for any controller.
    """
    model = snake.model
    data = snake.workspace
    mujoco.mj_resetData(model, data)  # also clears the warning counters
    mujoco.mj_forward(model, data)
    steps = sim.control_steps
    substeps = sim.substeps
    runge_kutta = sim.integrator == "RK4"
    com = data.subtree_com[snake.root_body]
    ctrl = data.ctrl
    sensordata = data.sensordata
    path = np.full((steps + 1, 3), np.nan)
    sensors = np.full((steps + 1, model.nsensordata), np.nan)
    qpos = np.full((steps + 1, model.nq), np.nan) if record_qpos else None
    status, error = Status.OK, ""
    for step in range(steps):
        ctrl[:] = controller.targets(step, data.time)
        # step1 computes positions (and the position and velocity sensors) at the current
        # state: the exact centre of mass now.
        mujoco.mj_step1(model, data)
        path[step] = com
        sensors[step] = sensordata
        if qpos is not None:
            qpos[step] = data.qpos
        if runge_kutta:  # mj_step2 would integrate this physics step with Euler
            mujoco.mj_step(model, data, substeps)
        else:
            mujoco.mj_step2(model, data)
            if substeps > 1:
                mujoco.mj_step(model, data, substeps - 1)
        if deadline is not None and step % _DEADLINE_CHECK_EVERY == 0 \
                and time.monotonic() > deadline:
            status, error = Status.TIMEOUT, f"wall-clock limit reached at step {step + 1}"
            break
    else:
        mujoco.mj_forward(model, data)  # the final state, sensors included
        path[steps] = com
        sensors[steps] = sensordata
        if qpos is not None:
            qpos[steps] = data.qpos
    if status is Status.OK:
        status, error = _check_stability(data, path, sim)
    return TrialOutcome(status=status, com_path=path, sim_seconds=float(data.time), error=error,
                        sensor_path=sensors, qpos_path=qpos)


def roll_out(snake: SnakeModel, sim: SimConfig, table: np.ndarray,
             deadline: float | None = None, record_qpos: bool = False) -> TrialOutcome | None:
    """The open-loop trial of a control table through ``mujoco.rollout``.

    Each chunk of control steps is one rollout from the state and warmstart the last one
    left, so the chunks are one uninterrupted simulation, and the deadline is checked
    between them.

    Args:
        snake: The compiled model; its workspace ``MjData`` is reset and reused.
        sim: Trial parameters (duration, control period).
        table: The servo targets of every control step, (control steps, actuators).
        deadline: ``time.monotonic()`` value after which the trial stops as ``timeout``.
        record_qpos: Also record the joint state every control step.

    Returns:
        The outcome :func:`step_through` gives for the same table, or ``None`` where MuJoCo
        raised a warning (the rollout stopped integrating there: step the trial instead).

    Raises:
        ValueError: When the table is not one row of targets per control step (the rollout
            reads its memory unchecked).
    """
    model, data = snake.model, snake.workspace
    table = np.ascontiguousarray(table, dtype=np.float64)
    if table.shape != (sim.control_steps, model.nu):
        raise ValueError(f"a control table of shape {table.shape} for a trial of "
                         f"{sim.control_steps} control steps and {model.nu} actuators")
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    steps, substeps, nq = sim.control_steps, sim.substeps, model.nq
    state = np.empty((1, mujoco.mj_stateSize(model, _FULL_PHYSICS)))
    mujoco.mj_getState(model, data, state[0], _FULL_PHYSICS)
    warmstart = np.zeros((1, model.nv))
    chunk = min(_ROLLOUT_CHUNK, steps) * substeps
    states = np.empty((1, chunk, state.shape[1]))  # the states rollout records, if asked
    rows = np.empty((1, chunk, model.nsensordata))
    sensors = np.full((steps + 1, model.nsensordata), np.nan)
    qpos = np.full((steps + 1, nq), np.nan) if record_qpos else None
    qpos_at = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_TIME)
    lagged = _acceleration_columns(model)
    before = data.sensordata[lagged]  # what stepping reads at the first control instant
    status, error = Status.OK, ""
    with rollout.Rollout(nthread=0) as runner:
        for first in range(0, steps, _ROLLOUT_CHUNK):
            count = min(_ROLLOUT_CHUNK, steps - first)
            length = count * substeps
            controls = np.repeat(table[first:first + count], substeps, axis=0)[None]
            runner.rollout([model], [data], state, controls, skip_checks=True, nstep=length,
                           initial_warmstart=warmstart,
                           state=None if qpos is None else states[:, :length],
                           sensordata=rows[:, :length])
            if data.warning.number.any():
                return None
            # Row j holds the sensors computed in physics step j, at the state it started from.
            sensors[first:first + count] = rows[0, :length:substeps]
            sensors[first, lagged] = before
            sensors[first + 1:first + count, lagged] = \
                rows[0, substeps - 1:length - substeps:substeps][:, lagged]
            before = rows[0, length - 1, lagged]
            if qpos is not None:  # state row j is the state after physics step j
                qpos[first] = state[0, qpos_at:qpos_at + nq]
                qpos[first + 1:first + count] = \
                    states[0, substeps - 1:length - substeps:substeps, qpos_at:qpos_at + nq]
            mujoco.mj_getState(model, data, state[0], _FULL_PHYSICS)
            warmstart[0] = data.qacc_warmstart
            if deadline is not None and time.monotonic() > deadline:
                status = Status.TIMEOUT
                error = f"wall-clock limit reached at step {first + count}"
                break
    if status is Status.OK:
        data.ctrl[:] = table[steps - 1]
        mujoco.mj_forward(model, data)  # the final state, sensors included
        sensors[steps] = data.sensordata
        if qpos is not None:
            qpos[steps] = data.qpos
    path = sensors[:, snake.sensor_slices()["com"]].copy()
    if status is Status.OK:
        status, error = _check_stability(data, path, sim)
    return TrialOutcome(status=status, com_path=path, sim_seconds=float(data.time), error=error,
                        sensor_path=sensors, qpos_path=qpos)


def _acceleration_columns(model: mujoco.MjModel) -> np.ndarray:
    """The ``sensordata`` columns computed at the acceleration stage (after the controls).

    ``sensordata`` holds the sensors one after the other, each ``sensor_dim`` wide.
    """
    return np.flatnonzero(np.repeat(model.sensor_needstage == _ACCELERATION_STAGE,
                                    model.sensor_dim))


def _check_stability(data: mujoco.MjData, path: np.ndarray,
                     sim: SimConfig) -> tuple[Status, str]:
    for warning in _DIVERGENCE_WARNINGS:
        if data.warning[warning].number > 0:
            return Status.UNSTABLE, f"simulation diverged ({warning.name})"
    return check_path(path, data.qpos, data.qvel, sim)


def check_path(path: np.ndarray, qpos: np.ndarray, qvel: np.ndarray,
               sim: SimConfig) -> tuple[Status, str]:
    """Whether a trial's recorded path and final state are physically possible.

    Args:
        path: The centre of mass at every control instant, (steps + 1, 3).
        qpos: The final joint positions.
        qvel: The final joint velocities.
        sim: The speed and height bounds.

    Returns:
        ``ok``, or ``unstable`` and why: a non-finite state, or the centre of mass moving
        faster than ``sim.max_com_speed`` or rising over ``sim.max_com_height``.
    """
    if not (np.isfinite(path).all() and np.isfinite(qpos).all() and np.isfinite(qvel).all()):
        return Status.UNSTABLE, "simulation state became non-finite"
    speeds = np.linalg.norm(np.diff(path, axis=0), axis=1) / sim.control_dt
    if speeds.max() > sim.max_com_speed:
        return Status.UNSTABLE, (f"centre of mass moved at {speeds.max():.3g} m/s, "
                                 f"over sim.max_com_speed = {sim.max_com_speed}")
    height = path[:, 2].max()
    if height > sim.max_com_height:
        return Status.UNSTABLE, (f"centre of mass rose to {height:.3g} m, "
                                 f"over sim.max_com_height = {sim.max_com_height}")
    return Status.OK, ""
