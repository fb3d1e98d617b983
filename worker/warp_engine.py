"""The batch engine: a batch of sensorless Snakebot programs as one MuJoCo Warp batch.

A sensorless program runs open loop from its control table (:func:`control_table`), so a
batch of them is one MuJoCo Warp simulation of as many worlds, which differ only in their
control rows. :class:`WarpEngine` builds the worlds of a batch, steps them together, records
each world's sensors at every control instant as the CPU engine does
(:func:`snakebot.worker.trial.roll_out`), and scores each world with the CPU engine's own
fitness and gait measures: the same result records, every gait measure included (the model
carries the sensors they read).

What differs (docs/simulation.md, "Two engines"): MuJoCo Warp computes in float32 and is not
bit-deterministic, so a warp result is close to the CPU engine's, not equal
(``make bench ONLY=warp`` measures how close), and a run on it has its new bests refereed on
the CPU engine. It refuses, with status ``refused`` and the reason, what it cannot simulate
as the CPU engine would: a program that reads its range finders (closed loop), a world other
than flat ground (the only one its fidelity is measured on), a world whose contacts or
constraints overflow what was allocated for it, a batch larger than its capacity; the master
gives a refused job to a CPU worker.

It needs the ``warp`` install extra (``pip install -e '.[warp]'``): ``mujoco-warp`` with
the MuJoCo it is built for (:data:`SUPPORTED_MUJOCO`); :func:`unavailable` says why it
cannot start.
"""

from __future__ import annotations

import copy
import dataclasses
import time
import warnings
from collections.abc import Callable, Mapping, Sequence
from importlib import metadata
from typing import Any

import mujoco
import numpy as np

from snakebot.common.compiler import compile_genotype
from snakebot.common.genotype import Genotype, GenotypeError, GenotypeLimits, parse
from snakebot.common.provenance import simulator
from snakebot.common.result import EvalResult, Status
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import control_table
from snakebot.worker.evaluate import score_outcome
from snakebot.worker.model import ModelCache, SnakeModel, model_key
from snakebot.worker.trial import TrialOutcome, check_path

SUPPORTED_MUJOCO = "4.0."  # mujoco-warp 4.0.0 reads MuJoCo 4.0.x's model (4.2 lacks a field)
WARP_WORLDS = frozenset({"flat"})  # worlds whose fidelity the benchmark measures
CONTACTS_PER_WORLD = 64  # a 15-sphere body on a plane touches it at most 15 times, itself ~20
_ACCELERATION_STAGE = int(mujoco.mjtStage.mjSTAGE_ACC)
_DEADLINE_CHECK_EVERY = 25  # control steps between wall-clock checks
_KEPT_DATA = 2  # device data of this many (model, batch size) pairs stay allocated
# Overflows that make a world's physics wrong (a solver's iteration cap is not one: the CPU
# engine stops at its own).
_FATAL_OVERFLOWS = ("NEFC", "NJMAX_NNZ", "BROADPHASE", "NARROWPHASE", "CCD", "HFIELD",
                    "CONTACT_MATCH", "NVMAX", "EPA_HORIZON")


class WarpUnavailable(RuntimeError):
    """The batch engine cannot run here (the message says why)."""


def unavailable(mujoco_version: str = mujoco.__version__) -> str:
    """Why the batch engine cannot run in this process (beside MuJoCo ``mujoco_version``,
    this process's); ``""`` when it can."""
    try:
        version = metadata.version("mujoco-warp")
    except metadata.PackageNotFoundError:
        return ("mujoco-warp is not installed: install the warp extra "
                "(pip install -e '.[warp]')")
    if not mujoco_version.startswith(SUPPORTED_MUJOCO):
        return (f"mujoco-warp {version} is built for MuJoCo {SUPPORTED_MUJOCO}x and this "
                f"process has MuJoCo {mujoco_version}: install the warp extra, which pins "
                f"it (pip install -e '.[warp]')")
    try:
        import warp

        warp.config.quiet = True  # no banner
        warp.config.log_level = warp.LOG_WARNING  # no line per kernel module loaded
        import mujoco_warp  # noqa: F401
    except ImportError as exc:  # a broken install
        return f"mujoco-warp {version} does not load: {exc}"
    return ""


def refusal(genotype: Genotype, sim: SimConfig) -> str:
    """Why the batch engine would not simulate ``genotype`` under ``sim`` as the CPU
    engine does; ``""`` when it would."""
    if genotype.uses_sensor and genotype.sensor is not None:
        return "it reads its range finders (closed loop): a CPU worker's"
    if sim.env not in WARP_WORLDS:
        return (f"world {sim.env!r}: the batch engine's fidelity is measured on "
                f"{', '.join(sorted(WARP_WORLDS))} only")
    return ""


@dataclasses.dataclass
class _Worlds:
    """One model's device copy, the data of ``count`` worlds and the captured graph of
    one physics step of them (captured on first use; ``None`` without graphs)."""

    model: Any
    data: Any
    count: int
    step_graph: Any = None


class WarpEngine:
    """Simulates batches of control tables on one Warp device.

    Args:
        capacity: The most worlds (programs) one batch holds (the worker advertises it).
        device: A Warp device name (``"cpu"``, ``"cuda:0"``; ``""``: Warp's default).
        solver: MuJoCo ``opt`` fields set on the device copy only (``iterations``,
            ``ls_iterations``, ``tolerance``...): the benchmark's candidates
            (``bench/bench_warp.py --sweep``); none by default, the CPU model's own.
        graphs: Replay one physics step as a captured graph (MuJoCo Warp's own way of
            stepping fast: on a GPU a CUDA graph, one launch in place of each of its
            kernels'; Warp's CPU device records and replays the launches too, with the
            same results); :attr:`graphs` says whether it is on.

    Raises:
        WarpUnavailable: When mujoco-warp cannot run here (:func:`unavailable`).
    """

    def __init__(self, capacity: int, device: str = "",
                 solver: Mapping[str, float] | None = None, graphs: bool = True) -> None:
        reason = unavailable()
        if reason:
            raise WarpUnavailable(reason)
        import warp as wp

        self._wp = wp
        wp.init()
        try:
            self.device = wp.get_device(device or None)
        except (RuntimeError, ValueError) as exc:
            raise WarpUnavailable(f"Warp has no device {device!r} here: {exc}") from None
        self.capacity = capacity
        self._solver = dict(solver or {})
        self._worlds: dict[tuple[object, ...], _Worlds] = {}
        self.graphs = graphs

    @property
    def name(self) -> str:
        """What decides its trials, as its replies say: mujoco-warp, Warp and the device
        over the CPU engine's own (``simulator()``), which its runs are refereed on."""
        device = self.device.alias
        label = getattr(self.device, "name", "") or device
        where = device if label.lower() == device.lower() else f"{device} ({label})"
        return (f"mujoco-warp {metadata.version('mujoco-warp')} on {where} (warp "
                f"{metadata.version('warp-lang')}) + {simulator()}")

    def warm(self, sim: SimConfig = SimConfig()) -> float:
        """Compile (or load from Warp's kernel cache) the kernels of ``sim``'s model: one
        world, one control step. Returns the seconds it took."""
        started = time.monotonic()
        short = dataclasses.replace(sim, duration=sim.control_dt)
        models = ModelCache()
        snake = models.get(short)
        self.run_tables(snake, short, np.zeros((1, short.control_steps, snake.model.nu)))
        return time.monotonic() - started

    def evaluate_documents(self, texts: Sequence[str | bytes], settings: Any, models: Any,
                           limits: GenotypeLimits = GenotypeLimits(),
                           wall_limit_s: float | None = None) -> list[EvalResult]:
        """A batch of untrusted documents in, one result each out, never raising.

        Args:
            texts: The genotype documents.
            settings: The request's settings: the Snakebot's ``[sim]`` (any other
                problem's are refused: this engine simulates the Snakebot only).
            models: The worker's compiled Snakebot models.
            limits: Document bounds.
            wall_limit_s: Bound of one trial; the batch may take this much per program.

        Returns:
            ``invalid_genotype`` for a document that does not parse, ``refused`` for what
            this engine does not simulate, else as :meth:`evaluate`.
        """
        if not isinstance(settings, SimConfig):
            why = "the batch engine simulates the Snakebot's programs only"
            return [EvalResult.failure(Status.REFUSED, why) for _ in texts]
        results: list[EvalResult | None] = [None] * len(texts)
        genotypes, chosen = [], []
        for index, text in enumerate(texts):
            try:
                genotypes.append(parse(text, limits))
                chosen.append(index)
            except GenotypeError as exc:
                results[index] = EvalResult.failure(Status.INVALID_GENOTYPE, str(exc))
        if genotypes:
            deadline = (None if wall_limit_s is None
                        else time.monotonic() + wall_limit_s * len(genotypes))
            try:
                batch = self.evaluate(genotypes, settings, models, deadline)
            except Exception as exc:  # a worker never dies of its input: report, serve on
                batch = [EvalResult.failure(Status.ERROR, f"{type(exc).__name__}: {exc}")
                         for _ in genotypes]
            for index, result in zip(chosen, batch, strict=True):
                results[index] = result
        return [r for r in results if r is not None]

    def evaluate(self, genotypes: Sequence[Genotype], sim: SimConfig,
                 models: ModelCache, deadline: float | None = None) -> list[EvalResult]:
        """Simulate and score a batch of validated genotypes under one setting.

        Args:
            genotypes: The batch, at most :attr:`capacity` programs.
            sim: Model and trial parameters.
            models: The worker's compiled (CPU) models: the model and its sensor layout.
            deadline: ``time.monotonic()`` value after which the batch stops, every trial
                ``timeout``.

        Returns:
            One result per genotype, in order: ``refused`` (and why) for those this engine
            does not simulate (:func:`refusal`, or a batch over its capacity), else as
            :func:`snakebot.worker.evaluate.evaluate_genotype` returns.
        """
        started = time.monotonic()
        if len(genotypes) > self.capacity:
            why = f"a batch of {len(genotypes)} is over this engine's {self.capacity} worlds"
            return [EvalResult.failure(Status.REFUSED, why) for _ in genotypes]
        results: list[EvalResult | None] = [None] * len(genotypes)
        tables, chosen = [], []
        for index, genotype in enumerate(genotypes):
            why = refusal(genotype, sim)
            if why:
                results[index] = EvalResult.failure(Status.REFUSED, why)
                continue
            try:
                tables.append(control_table(compile_genotype(genotype), sim))
            except (ValueError, FloatingPointError, MemoryError, RecursionError) as exc:
                results[index] = EvalResult.failure(Status.ERROR, f"{type(exc).__name__}: {exc}")
                continue
            chosen.append(index)
        if chosen:
            snake = models.get(sim)
            outcomes = self.run_tables(snake, sim, np.stack(tables), deadline)
            wall = (time.monotonic() - started) / len(chosen)  # the batch's time, shared
            for index, outcome in zip(chosen, outcomes, strict=True):
                results[index] = score_outcome(outcome, snake, sim, wall)
        return [r for r in results if r is not None]

    def run_tables(self, snake: SnakeModel, sim: SimConfig, tables: np.ndarray,
                   deadline: float | None = None) -> list[TrialOutcome]:
        """The trials of a batch of control tables, one world each, stepped together.

        Each world records what :func:`snakebot.worker.trial.roll_out` records: its sensors
        at the start of every control step (the acceleration-stage ones from the physics
        step before, as stepping reads them) and at the end.

        Args:
            snake: The compiled model (its CPU copy; its device copy is made once).
            sim: Trial parameters.
            tables: (worlds, control steps, actuators) servo targets.
            deadline: ``time.monotonic()`` value after which every trial stops ``timeout``.

        Returns:
            One outcome per world; ``refused`` (in place of ``ok``) for a world whose
            contacts or constraints overflowed the space allocated for them.

        Raises:
            ValueError: When the tables do not fit the trial or the engine's capacity.
        """
        wp = self._wp
        import mujoco_warp as mjw

        model = snake.model
        count, steps, substeps = tables.shape[0], sim.control_steps, sim.substeps
        if tables.shape[1:] != (steps, model.nu) or not 0 < count <= self.capacity:
            raise ValueError(f"control tables of shape {tables.shape} for {steps} control "
                             f"steps, {model.nu} actuators and at most {self.capacity} worlds")
        worlds = self._worlds_for(snake, sim, count)
        m, d = worlds.model, worlds.data
        physics_step = self._stepper(worlds)
        with wp.ScopedDevice(self.device):
            mjw.reset_data(m, d)
            mjw.forward(m, d)
            lagged = np.flatnonzero(np.repeat(model.sensor_needstage == _ACCELERATION_STAGE,
                                              model.sensor_dim))
            before = d.sensordata.numpy()[:, lagged]
            controls = wp.array(np.ascontiguousarray(tables.transpose(1, 0, 2)),
                                dtype=wp.float32)
            first = wp.zeros((steps + 1, count, model.nsensordata), dtype=wp.float32)
            last = wp.zeros((steps, count, model.nsensordata), dtype=wp.float32)
            for step in range(steps):
                if deadline is not None and step % _DEADLINE_CHECK_EVERY == 0 \
                        and time.monotonic() > deadline:
                    return [_timed_out(step, steps, model.nsensordata)
                            for _ in range(count)]
                wp.copy(d.ctrl, controls[step])
                physics_step()  # its sensors: the state at the start of the control step
                wp.copy(first[step], d.sensordata)
                for _ in range(substeps - 1):
                    physics_step()
                wp.copy(last[step], d.sensordata)
            mjw.forward(m, d)  # the final state, sensors included
            wp.copy(first[steps], d.sensordata)
            sensors = first.numpy().astype(np.float64).transpose(1, 0, 2)
            acceleration = last.numpy().astype(np.float64).transpose(1, 0, 2)
            qpos, qvel = d.qpos.numpy(), d.qvel.numpy()
            overflow = d.overflow.numpy()
        sensors[:, 0, lagged] = before
        sensors[:, 1:steps, lagged] = acceleration[:, :steps - 1][:, :, lagged]
        fatal = _fatal_overflow_mask()
        outcomes = []
        com = snake.sensor_slices()["com"]
        for world in range(count):
            path = sensors[world][:, com].copy()
            status, error = check_path(path, qpos[world], qvel[world], sim)
            if int(overflow[world]) & fatal:
                status, error = Status.REFUSED, ("its contacts or constraints overflowed the "
                                                 "batch engine's allocation")
            outcomes.append(TrialOutcome(status=status, com_path=path,
                                         sim_seconds=sim.duration, error=error,
                                         sensor_path=sensors[world]))
        return outcomes

    def _stepper(self, worlds: _Worlds) -> Callable[[], None]:
        """One physics step of every world: with :attr:`graphs` on, the captured graph of
        ``mujoco_warp.step`` replayed (captured once per worlds, as MuJoCo Warp's own
        viewer and benchmark do; if capture fails, graphs are switched off with a warning
        and the step is launched kernel by kernel), else the step itself."""
        import mujoco_warp as mjw

        wp, m, d = self._wp, worlds.model, worlds.data
        if self.graphs and worlds.step_graph is None:
            try:
                with wp.ScopedDevice(self.device), wp.ScopedCapture() as capture:
                    mjw.step(m, d)
                worlds.step_graph = capture.graph
            except RuntimeError as exc:
                warnings.warn(f"CUDA graph capture failed, stepping without graphs: {exc}",
                              RuntimeWarning, stacklevel=2)
                self.graphs = False
        if self.graphs and worlds.step_graph is not None:
            graph = worlds.step_graph
            return lambda: wp.capture_launch(graph)
        return lambda: mjw.step(m, d)

    def _worlds_for(self, snake: SnakeModel, sim: SimConfig, count: int) -> _Worlds:
        """The device model and data for ``count`` worlds of ``snake`` (kept for reuse)."""
        key = (*model_key(sim), count)
        worlds = self._worlds.get(key)
        if worlds is None:
            import mujoco_warp as mjw

            with self._wp.ScopedDevice(self.device):
                source = snake.model
                if self._solver:
                    source = copy.copy(snake.model)
                    for name, value in self._solver.items():
                        setattr(source.opt, name, value)
                model = mjw.put_model(source)
                nconmax = CONTACTS_PER_WORLD
                # Pyramidal cones: 2 (condim - 1) = 4 rows per contact, plus joint limits.
                njmax = 4 * nconmax + snake.model.njnt + snake.model.neq
                data = mjw.make_data(snake.model, nworld=count, nconmax=nconmax, njmax=njmax)
            while len(self._worlds) >= _KEPT_DATA:
                del self._worlds[next(iter(self._worlds))]
            worlds = self._worlds[key] = _Worlds(model, data, count)
        return worlds


def _fatal_overflow_mask() -> int:
    import mujoco_warp as mjw

    mask = 0
    for name in _FATAL_OVERFLOWS:
        flag = getattr(mjw.OverflowType, name, None)
        if flag is not None:
            mask |= int(flag)
    return mask


def _timed_out(step: int, steps: int, width: int) -> TrialOutcome:
    """A world of a batch stopped by its deadline at control step ``step``."""
    return TrialOutcome(status=Status.TIMEOUT, com_path=np.full((steps + 1, 3), np.nan),
                        sim_seconds=0.0, sensor_path=np.full((steps + 1, width), np.nan),
                        error=f"the batch's wall-clock limit was reached at step {step + 1}")
