"""The physics settings as a lever: each solver setting against a 2 ms reference.

Programs: the hand-written gaits (examples/*.xml), the best-of-run programs of the emergence
experiment (docs/experiments/emergence/seed-*.xml) and the first ``random`` benchmark
genotypes, 16 s trials on flat ground. The reference is the default model at a 2 ms step;
each candidate is the default 8 ms model with one MuJoCo option changed on the compiled
model (solver iterations and tolerance, line-search iterations, friction cone, Jacobian,
island search, sleeping, contact margin). For each: evaluations/s (CPU time, in process),
the share of failed trials, and against the reference, over the programs that move, the
median relative fitness error and the Spearman rank correlation; the default 8 ms model is
the first row, so a candidate is as faithful as today's model when its error and
correlation match that row.

The same measure in the pile (:func:`measure_pile`), the costliest world, where the
candidates are the levers that matter there: the timestep either side of the default (the
timestep noise a candidate must stay within) and MuJoCo's sleeping at several tolerances,
with every loose box awake at the start or asleep until something touches it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np

from bench.genotypes import benchmark_documents
from snakebot.common.sim_config import SimConfig
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache

ROOT = Path(__file__).resolve().parent.parent
REFERENCE_STEP = 0.002
MOVING = 10.0  # fitness 10 = 0.3 m: the error of programs that hardly move is noise


def _set(field: str, value) -> Callable[[mujoco.MjModel], None]:
    def tweak(model: mujoco.MjModel) -> None:
        setattr(model.opt, field, value)
    return tweak


def _flag(attribute: str, bit: int, on: bool) -> Callable[[mujoco.MjModel], None]:
    def tweak(model: mujoco.MjModel) -> None:
        flags = getattr(model.opt, attribute)
        setattr(model.opt, attribute, flags | bit if on else flags & ~bit)
    return tweak


def _sleeping(tolerance: float) -> Callable[[mujoco.MjModel], None]:
    def tweak(model: mujoco.MjModel) -> None:
        model.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)
        model.opt.sleep_tolerance = tolerance
    return tweak


def _asleep_until_touched(tolerance: float) -> Callable[[mujoco.MjModel], None]:
    """The loose boxes start asleep (MuJoCo's ``init`` sleep policy): untouched, they cost
    nothing until an awake body touches them."""
    def tweak(model: mujoco.MjModel) -> None:
        robot = set(model.body_treeid[model.jnt_bodyid[model.actuator_trnid[:, 0]]].tolist())
        loose = sorted(set(range(model.ntree)) - robot)
        model.tree_sleep_policy[loose] = int(mujoco.mjtSleepPolicy.mjSLEEP_INIT)
        _sleeping(tolerance)(model)
    return tweak


def _margin(value: float) -> Callable[[mujoco.MjModel], None]:
    def tweak(model: mujoco.MjModel) -> None:
        model.geom_margin[:] = value
    return tweak


def _unchanged(model: mujoco.MjModel) -> None:
    del model


# Each candidate: the SimConfig fields it changes and the tweak of the compiled model.
Candidate = tuple[dict, Callable[[mujoco.MjModel], None]]

CANDIDATES: dict[str, Callable[[mujoco.MjModel], None]] = {
    "default (8 ms)": _unchanged,
    "iterations 20 (of 100)": _set("iterations", 20),
    "iterations 5": _set("iterations", 5),
    "tolerance 1e-6 (of 1e-8)": _set("tolerance", 1e-6),
    "tolerance 1e-4": _set("tolerance", 1e-4),
    "line search 10 iterations (of 50)": _set("ls_iterations", 10),
    "elliptic cone (of pyramidal)": _set("cone", int(mujoco.mjtCone.mjCONE_ELLIPTIC)),
    "dense Jacobian (of auto)": _set("jacobian", int(mujoco.mjtJacobian.mjJAC_DENSE)),
    "sparse Jacobian": _set("jacobian", int(mujoco.mjtJacobian.mjJAC_SPARSE)),
    "island search on (off by default where the robot moves alone)":
        _flag("disableflags", int(mujoco.mjtDisableBit.mjDSBL_ISLAND), False),
    "sleeping on": _flag("enableflags", int(mujoco.mjtEnableBit.mjENBL_SLEEP), True),
    "contact margin 2 mm (of 0)": _margin(0.002),
}

PILE_CANDIDATES: dict[str, Candidate] = {
    "default (8 ms)": ({}, _unchanged),
    "5 ms step (timestep noise)": ({"timestep": 0.005}, _unchanged),
    "10 ms step (timestep noise)": ({"timestep": 0.01}, _unchanged),
    "sleeping on, tolerance 1e-3 (MuJoCo's default)": ({}, _sleeping(1e-3)),
    "sleeping on, tolerance 1e-4": ({}, _sleeping(1e-4)),
    "sleeping on, tolerance 1e-5": ({}, _sleeping(1e-5)),
    "boxes asleep until touched, tolerance 1e-8": ({}, _asleep_until_touched(1e-8)),
    "boxes asleep until touched, tolerance 1e-5": ({}, _asleep_until_touched(1e-5)),
}


def _hand_written() -> list[Path]:
    return sorted((ROOT / "examples").glob("*.xml"))


def programs(random: int) -> list[str]:
    """The hand-written gaits, the emergence best-of-run programs, ``random`` genotypes."""
    hand = [p.read_text() for p in _hand_written()]
    evolved = [p.read_text() for p in sorted((ROOT / "docs" / "experiments" / "emergence")
                                             .glob("seed-*.xml"))
               if not p.name.endswith(".top.xml")]
    return hand + evolved + benchmark_documents(200)[:random]


def _run(documents: list[str], sim: SimConfig,
         tweak: Callable[[mujoco.MjModel], None]) -> tuple[np.ndarray, float, float]:
    models = ModelCache()
    tweak(models.get(sim).model)
    evaluate_xml(documents[0], sim, models)  # warm-up
    started = time.process_time()
    results = [evaluate_xml(d, sim, models) for d in documents]
    seconds = time.process_time() - started
    fitness = np.array([r.fitness if r.ok else np.nan for r in results])
    return fitness, len(documents) / seconds, float(np.mean([not r.ok for r in results]))


def _ranks(values: np.ndarray) -> np.ndarray:
    return np.argsort(np.argsort(values)).astype(float)


def _compare(documents: list[str], env: str,
             candidates: dict[str, Candidate]) -> dict:
    """Each candidate against the 2 ms reference in ``env``."""
    reference, reference_rate, _ = _run(documents, SimConfig(env=env, timestep=REFERENCE_STEP),
                                        _unchanged)
    hand = [path.stem for path in _hand_written()]

    def by_gait(values: np.ndarray) -> dict[str, float]:
        return dict(zip(hand, values[:len(hand)].tolist(), strict=True))

    rows = {}
    for name, (fields, tweak) in candidates.items():
        fitness, rate, failed = _run(documents, SimConfig(env=env, **fields), tweak)
        both = np.isfinite(fitness) & np.isfinite(reference) & (reference >= MOVING)
        error = np.abs(fitness[both] - reference[both]) / reference[both]
        rho = float(np.corrcoef(_ranks(fitness[both]), _ranks(reference[both]))[0, 1])
        rows[name] = {"evaluations_per_s": rate, "failed_share": failed,
                      "compared": int(both.sum()),
                      "median_relative_error": float(np.median(error)),
                      "rank_correlation": rho,
                      "hand_written_fitness": by_gait(fitness)}
    return {"programs": len(documents), "env": env, "reference_ms": REFERENCE_STEP * 1000,
            "reference_evaluations_per_s": reference_rate, "candidates": rows,
            "reference_hand_written_fitness": by_gait(reference)}


def measure(random: int = 30) -> dict:
    """Per candidate on flat ground: evaluations/s, failures, median error, rank correlation."""
    return _compare(programs(random), "flat",
                    {name: ({}, tweak) for name, tweak in CANDIDATES.items()})


def measure_pile(random: int = 20) -> dict:
    """The same in the pile, for the timestep either side and sleeping (PILE_CANDIDATES)."""
    return _compare(programs(random), "pile", PILE_CANDIDATES)
