"""The hexapod's evaluation cost: the oscillator score (phase 1) and a 10 s walk (phase 2),
beside the Snakebot's 16 s trial, in process, interleaved genotype by genotype in CPU
seconds (so that drift on a shared machine cancels out)."""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from bench.genotypes import benchmark_documents
from snakebot.common import cpg
from snakebot.common.hexapod_config import HexapodConfig
from snakebot.common.sim_config import SimConfig
from snakebot.problems import PROBLEMS
from snakebot.worker.side import WorkerModels, evaluate_document

HEXAPOD_PROBLEM = PROBLEMS["hexapod"]


def random_cpg_documents(count: int, seed: int = 0) -> list[str]:
    """Random 65-bit genotypes (a first generation), as documents."""
    rng = np.random.default_rng(seed)
    return [cpg.serialise(cpg.CpgGenotype(tuple(int(b) for b in rng.integers(0, 2, 65))))
            for _ in range(count)]


def measure(count: int = 30) -> dict:
    """Evaluations/s of each kind, and the walk's cost relative to a Snakebot trial."""
    walking = HexapodConfig()
    oscillator = dataclasses.replace(walking, stage=1)
    snakebot = SimConfig()
    tripod = cpg.serialise(cpg.encode({"W01": -5, "W10": 5, "T0": -3, "T1": 2, "A": -2,
                                       "B": -2, "C": -2, "D": -2}))
    jobs = {
        "hexapod phase 1 (oscillator score)": (random_cpg_documents(count), oscillator,
                                               HEXAPOD_PROBLEM),
        "hexapod phase 2 (10 s walk)": ([*random_cpg_documents(count, 1)[:-1], tripod],
                                        walking, HEXAPOD_PROBLEM),
        "snakebot (16 s trial)": (benchmark_documents(200)[:count], snakebot,
                                  PROBLEMS["snakebot"]),
    }
    models = WorkerModels()
    for documents, settings, problem in jobs.values():
        evaluate_document(documents[0], problem, settings, models)  # compile every model first
    names = list(jobs)
    spent = dict.fromkeys(names, 0.0)
    for index in range(count):
        shift = index % len(names)
        for name in names[shift:] + names[:shift]:
            documents, settings, problem = jobs[name]
            started = time.process_time()
            evaluate_document(documents[index], problem, settings, models)
            spent[name] += time.process_time() - started
    walk = spent["hexapod phase 2 (10 s walk)"]
    return {"genotypes": count,
            "evaluations_per_s": {name: count / seconds for name, seconds in spent.items()},
            "ms_per_evaluation": {name: 1000 * seconds / count
                                  for name, seconds in spent.items()},
            "walk_cost_relative_to_snakebot": walk / spent["snakebot (16 s trial)"],
            "physics_steps_per_walk": round(walking.duration / walking.timestep)}


def main() -> int:
    """Run the benchmark and print its numbers."""
    result = measure()
    for name, rate in result["evaluations_per_s"].items():
        print(f"{name}: {rate:.1f} evaluations/s "
              f"({result['ms_per_evaluation'][name]:.1f} ms each)")
    print(f"a walk costs {result['walk_cost_relative_to_snakebot']:.2f} x a Snakebot trial")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
