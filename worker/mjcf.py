"""The worker side of the ``mjcf`` problem: a user's MuJoCo robot driven by a GP program.

The program is the Snakebot's kind (``<genotype>``, no range finders). Its outputs drive
the model's actuators (``common/mjcf_model.Drive``): output ``k`` is GenH where ``k`` is
even and GenV where odd, both evaluated with ``segment`` = ``k // 2`` at the control
instants (GenV's ``adf`` is GenH's value there), as the Snakebot's joints hold a horizontal
and a vertical actuator each. An output is the actuator's control, clipped to its control
range: a position servo's target (radians for a hinge), a velocity servo's target speed, a
motor's force or torque in units of its gear (docs/mjcf.md). The fitness is
``common/mjcf_config``'s: the tracked body's travel or forward displacement, weighted, less
a control cost, plus a healthy reward, the trial ending where the robot falls out of its
healthy range. A trial whose state goes non-finite, or whose tracked body moves faster than
``max_speed``, is ``unstable``; one past its wall-clock bound ``timeout``. Every failure is a
result with a status: a worker never dies of a bad program or model.

A worker compiles a model from its request's text and the bundle's assets only, never from
a path: the assets come from the settings where they hold them (the master's own
evaluators), else from the worker's :class:`AssetStore`, which asks the master for the ones
it lacks, by hash, once (``worker/service.py`` gives it the means).
"""

from __future__ import annotations

import collections
import dataclasses
import hashlib
import math
import time
from collections.abc import Callable, Collection, Mapping

import mujoco
import numpy as np

from snakebot.common.compiler import compile_genotype
from snakebot.common.genotype import Genotype, GenotypeError, GenotypeLimits, parse
from snakebot.common.mjcf_config import MjcfConfig
from snakebot.common.mjcf_model import AXES, Drive, compile_bundle, drive_of
from snakebot.common.mjcf_rules import MAX_BUNDLE_BYTES, ModelError, check_model_text, named_assets
from snakebot.common.result import EvalResult, Status
from snakebot.worker.evaluate import parse_then_evaluate
from snakebot.worker.model_cache import BoundedModels, compiled_bytes

STILL_M = 0.05  # a tracked body that moved less than this is ``still``
Fetch = Callable[[Collection[str]], Mapping[str, bytes]]


class AssetStore:
    """A worker's bundle assets by name (their hash), least recently used dropped first
    past ``max_bytes``; the missing ones fetched with ``fetch`` and checked against the
    hash their name carries."""

    def __init__(self, fetch: Fetch | None = None, max_bytes: int = 2 * MAX_BUNDLE_BYTES
                 ) -> None:
        self._fetch = fetch
        self._max_bytes = max_bytes
        self._held: collections.OrderedDict[str, bytes] = collections.OrderedDict()
        self.fetched = 0  # assets fetched so far

    def resolve(self, names: Collection[str], given: Mapping[str, bytes]) -> dict[str, bytes]:
        """The bytes of every asset in ``names``: from ``given``, held, or fetched.

        Raises:
            ModelError: When some cannot be had, or came back with the wrong hash.
        """
        assets = {name: given[name] for name in names if name in given}
        missing = [name for name in names if name not in assets and name not in self._held]
        if missing and self._fetch is not None:
            for name, data in self._fetch(missing).items():
                if name in missing and hashlib.sha256(data).hexdigest() == name[:64]:
                    self._keep(name, data)
                    self.fetched += 1
        for name in names:
            if name not in assets and name in self._held:
                self._held.move_to_end(name)
                assets[name] = self._held[name]
        lacking = sorted(set(names) - set(assets))
        if lacking:
            raise ModelError(f"the model's assets {', '.join(n[:12] for n in lacking[:5])}"
                             f"{'...' if len(lacking) > 5 else ''} are not on this worker and "
                             f"could not be fetched from the master")
        return assets

    def _keep(self, name: str, data: bytes) -> None:
        self._held[name] = data
        while len(self._held) > 1 and sum(map(len, self._held.values())) > self._max_bytes:
            self._held.popitem(last=False)


@dataclasses.dataclass(frozen=True)
class Robot:
    """A user's compiled model and what a trial needs of it.

    Attributes:
        model: The compiled model (its physics step the trial's).
        workspace: A scratch ``MjData`` that trials reset and reuse.
        drive: What the program drives and what the fitness tracks.
    """

    model: mujoco.MjModel
    workspace: mujoco.MjData = dataclasses.field(repr=False)
    drive: Drive


def build_robot(settings: MjcfConfig, store: AssetStore | None = None) -> Robot:
    """Compile and inspect the settings' model from its bundle.

    Raises:
        ModelError: When the model is refused (``common/mjcf_rules.py``,
            ``common/mjcf_model.py``) or its assets cannot be had.
    """
    root = check_model_text(settings.model_xml)
    given = settings.assets if settings.model_assets else {}
    assets = (store or AssetStore()).resolve(named_assets(root), given)
    model = compile_bundle(settings.model_xml, assets, settings.timestep)
    drive = drive_of(model, settings.actuators, settings.track_body, settings.duration,
                     settings.control_dt)
    return Robot(model, mujoco.MjData(model), drive)


def _key(settings: MjcfConfig) -> tuple[object, ...]:
    return (hashlib.sha256(settings.model_xml.encode()).hexdigest(), settings.timestep,
            settings.actuators, settings.track_body, settings.duration, settings.control_dt)


class MjcfModels(BoundedModels[MjcfConfig, Robot]):
    """A worker's compiled user models, by bundle and the settings that shape a trial,
    bounded by count and memory (see :class:`snakebot.worker.model_cache.BoundedModels`),
    with the worker's :class:`AssetStore`."""

    def __init__(self, capacity: int = 4, max_bytes: int = 320 * 1024 * 1024,
                 fetch: Fetch | None = None) -> None:
        self.store = AssetStore(fetch)
        super().__init__(lambda settings: build_robot(settings, self.store), _key,
                         lambda robot: compiled_bytes(robot.model, robot.workspace),
                         capacity, max_bytes)


def control_table(genotype: Genotype, robot: Robot, settings: MjcfConfig) -> np.ndarray:
    """Every control step's controls of the driven actuators, (T, actuators)."""
    drive = robot.drive
    times = (np.arange(drive.control_steps) * drive.control_dt)[:, None]
    order = np.arange(len(drive.actuators))
    joints = (order // 2).astype(np.float64)[None, :]
    genh, genv = compile_genotype(genotype).angles(times, joints)
    value = np.where(order[None, :] % 2 == 0, genh, genv)
    return np.clip(value, drive.low, drive.high)


def evaluate_program(genotype: Genotype, settings: MjcfConfig, models: MjcfModels,
                     wall_limit_s: float | None = None) -> EvalResult:
    """Drive the user's robot with a validated program and score its trial."""
    started = time.monotonic()
    if genotype.sensor is not None:
        return EvalResult.failure(Status.INVALID_GENOTYPE, "an mjcf robot has no range "
                                  "finders: the program may not carry a <sensor>",
                                  wall_seconds=time.monotonic() - started)
    try:
        robot = models.get(settings)
    except ModelError as exc:
        return EvalResult.failure(Status.BAD_REQUEST, str(exc),
                                  wall_seconds=time.monotonic() - started)
    try:
        return _trial(genotype, robot, settings, started, wall_limit_s)
    except (ValueError, RuntimeError, FloatingPointError, MemoryError, RecursionError) as exc:
        return EvalResult.failure(Status.ERROR, f"{type(exc).__name__}: {exc}",
                                  wall_seconds=time.monotonic() - started)


def record_motion(genotype: Genotype, settings: MjcfConfig,
                  models: MjcfModels) -> tuple[EvalResult, Robot, np.ndarray]:
    """A trial as :func:`evaluate_program` runs it, with the joint state at every control
    step to its end (rows past a failure stay NaN), to render it.

    Raises:
        ModelError: When the model is refused.
    """
    robot = models.get(settings)
    qpos_path = np.full((robot.drive.control_steps + 1, robot.model.nq), np.nan)
    result = _trial(genotype, robot, settings, time.monotonic(), None, qpos_path)
    if result.com_path is not None:  # a trial that ended when the robot fell is shorter
        qpos_path = qpos_path[:len(result.com_path)]
    return result, robot, qpos_path


def _healthy(data: mujoco.MjData, body: int, settings: MjcfConfig) -> bool:
    """Whether the tracked body is within its healthy height and tilt."""
    if settings.healthy_z_range:
        low, high = settings.healthy_z_range
        if not low <= float(data.xpos[body, 2]) <= high:
            return False
    if settings.healthy_max_tilt_deg < 180.0:
        up = float(np.clip(data.xmat[body, 8], -1.0, 1.0))  # z axis . world z
        if math.degrees(math.acos(up)) > settings.healthy_max_tilt_deg:
            return False
    return True


@dataclasses.dataclass
class _Tally:
    """What a trial adds up as it goes."""

    ctrl_cost: float = 0.0  # integral of sum(ctrl^2) dt
    healthy_s: float = 0.0
    ended_unhealthy_at: float | None = None


def _trial(genotype: Genotype, robot: Robot, settings: MjcfConfig, started: float,
           wall_limit_s: float | None, qpos_path: np.ndarray | None = None) -> EvalResult:
    """One trial of a program on a robot (see the module docstring); it fills
    ``qpos_path``'s rows where one is given."""
    table = control_table(genotype, robot, settings)
    model, data, drive = robot.model, robot.workspace, robot.drive
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    path = np.full((drive.control_steps + 1, 3), np.nan)
    path[0] = data.xpos[drive.track]
    if qpos_path is not None:
        qpos_path[0] = data.qpos
    deadline = None if wall_limit_s is None else started + wall_limit_s
    tally, end = _Tally(), drive.control_steps
    for step in range(drive.control_steps):
        data.ctrl[drive.actuators] = table[step]
        for _ in range(drive.substeps):
            mujoco.mj_step(model, data)
        path[step + 1] = data.xpos[drive.track]
        if qpos_path is not None:
            qpos_path[step + 1] = data.qpos
        speed = float(np.linalg.norm(path[step + 1] - path[step])) / drive.control_dt
        if not np.isfinite(data.qpos).all() or not math.isfinite(speed) \
                or speed > settings.max_speed:
            return EvalResult(status=Status.UNSTABLE, sim_seconds=float(data.time),
                              wall_seconds=time.monotonic() - started,
                              error=f"the state diverged at {data.time:.2f} s "
                                    f"(tracked body's speed {speed:.3g} m/s)", com_path=path)
        if deadline is not None and time.monotonic() > deadline:
            return EvalResult(status=Status.TIMEOUT, sim_seconds=float(data.time),
                              wall_seconds=time.monotonic() - started,
                              error=f"the trial ran over {wall_limit_s:g} s of wall time",
                              com_path=path)
        tally.ctrl_cost += float(np.sum(table[step] ** 2)) * drive.control_dt
        if _healthy(data, drive.track, settings):
            tally.healthy_s += drive.control_dt
        elif settings.terminate_when_unhealthy:
            tally.ended_unhealthy_at, end = float(data.time), step + 1
            break
    return _scored(path[:end + 1], tally, settings, data, started)


def _scored(path: np.ndarray, tally: _Tally, settings: MjcfConfig, data: mujoco.MjData,
            started: float) -> EvalResult:
    """A finished trial's result (``path``: the tracked body's, to where it ended)."""
    dx, dy = (path[-1, :2] - path[0, :2]).tolist()
    travel = math.hypot(dx, dy)
    axis = AXES[settings.forward_axis]
    distance = travel if settings.fitness == "travel" else dx * axis[0] + dy * axis[1]
    fitness = (settings.forward_reward_weight * distance
               + settings.healthy_reward * tally.healthy_s
               - settings.ctrl_cost_weight * tally.ctrl_cost)
    fell_at = tally.ended_unhealthy_at
    gait = "fell" if fell_at is not None else "still" if travel < STILL_M else "moving"
    facts: dict[str, bool | int | float | str] = {
        "gait": gait, "ctrl_cost": tally.ctrl_cost, "healthy_s": tally.healthy_s}
    if fell_at is not None:
        facts["unhealthy_at_s"] = fell_at
    return EvalResult(status=Status.OK, fitness=fitness, displacement_m=travel,
                      heading_deg=abs(math.degrees(math.atan2(dy, dx))),
                      sim_seconds=float(data.time), wall_seconds=time.monotonic() - started,
                      facts=facts, com_path=path)


def evaluate_mjcf_xml(text: str | bytes, settings: MjcfConfig, models: MjcfModels,
                      limits: GenotypeLimits = GenotypeLimits(),
                      wall_limit_s: float | None = None) -> EvalResult:
    """Any untrusted document in, a result out (``invalid_genotype`` for a refused one)."""
    return parse_then_evaluate(
        text, lambda document: parse(document, limits),
        lambda genotype: evaluate_program(genotype, settings, models, wall_limit_s))


__all__ = ["AssetStore", "GenotypeError", "MjcfModels", "Robot", "build_robot",
           "control_table", "evaluate_mjcf_xml", "evaluate_program", "record_motion"]
