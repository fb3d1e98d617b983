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
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np

from bench.genotypes import benchmark_documents
from snakebot.common.config import SimConfig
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


def _margin(value: float) -> Callable[[mujoco.MjModel], None]:
    def tweak(model: mujoco.MjModel) -> None:
        model.geom_margin[:] = value
    return tweak


CANDIDATES: dict[str, Callable[[mujoco.MjModel], None]] = {
    "default (8 ms)": lambda model: None,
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


def programs(random: int) -> list[str]:
    """The hand-written gaits, the emergence best-of-run programs, ``random`` genotypes."""
    hand = [p.read_text() for p in sorted((ROOT / "examples").glob("*.xml"))]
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


def measure(random: int = 30) -> dict:
    """Per candidate: evaluations/s, failures, median error and rank correlation."""
    documents = programs(random)
    reference, reference_rate, _ = _run(documents, SimConfig(timestep=REFERENCE_STEP),
                                        lambda model: None)
    rows = {}
    for name, tweak in CANDIDATES.items():
        fitness, rate, failed = _run(documents, SimConfig(), tweak)
        both = np.isfinite(fitness) & np.isfinite(reference) & (reference >= MOVING)
        error = np.abs(fitness[both] - reference[both]) / reference[both]
        rho = float(np.corrcoef(_ranks(fitness[both]), _ranks(reference[both]))[0, 1])
        rows[name] = {"evaluations_per_s": rate, "failed_share": failed,
                      "compared": int(both.sum()),
                      "median_relative_error": float(np.median(error)),
                      "rank_correlation": rho}
    return {"programs": len(documents), "reference_ms": REFERENCE_STEP * 1000,
            "reference_evaluations_per_s": reference_rate, "candidates": rows}
