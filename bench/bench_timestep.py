"""The timestep lever: speed, stability and accuracy of 4 to 10 ms physics steps.

The first ``count`` benchmark genotypes are simulated (16 s trials) at a 2 ms reference step
and at each candidate step (control period 40 ms throughout). For each candidate it reports
evaluations/s, the share of failed (unstable) trials, the median relative fitness error
against the reference and the Spearman rank correlation of the fitness.
"""

from __future__ import annotations

import time

import numpy as np

from bench.genotypes import benchmark_documents
from snakebot.common.sim_config import SimConfig
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache

CANDIDATES = (0.004, 0.005, 0.008, 0.010)
REFERENCE = 0.002


def _ranks(values: np.ndarray) -> np.ndarray:
    return np.argsort(np.argsort(values)).astype(float)


def measure(count: int = 60) -> dict:
    """Per timestep: evaluations/s, failure share, median error, rank correlation."""
    documents = benchmark_documents(200)[:count]
    models = ModelCache()

    def run(step: float) -> tuple[np.ndarray, float, float]:
        sim = SimConfig(timestep=step)
        evaluate_xml(documents[0], sim, models)
        started = time.process_time()
        results = [evaluate_xml(d, sim, models) for d in documents]
        seconds = time.process_time() - started
        fitness = np.array([r.fitness if r.ok else np.nan for r in results])
        return fitness, count / seconds, float(np.mean([not r.ok for r in results]))

    reference, reference_rate, _ = run(REFERENCE)
    rows = {}
    for step in CANDIDATES:
        fitness, rate, failed = run(step)
        # Only programs that move (fitness 10 = 0.3 m): the error of near-zero ones is noise.
        both = np.isfinite(fitness) & np.isfinite(reference) & (reference >= 10.0)
        error = np.abs(fitness[both] - reference[both]) / reference[both]
        rho = float(np.corrcoef(_ranks(fitness[both]), _ranks(reference[both]))[0, 1])
        rows[f"{step * 1000:g} ms"] = {"evaluations_per_s": rate, "failed_share": failed,
                                      "compared": int(both.sum()),
                                      "median_relative_error": float(np.median(error)),
                                      "rank_correlation": rho}
    return {"genotypes": count, "reference_ms": REFERENCE * 1000,
            "reference_evaluations_per_s": reference_rate, "candidates": rows}
