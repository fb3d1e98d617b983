"""Benchmark: one 200-genotype generation through each evaluator, and the master's own cost.

The population is the engine's fixed-seed initial population (ramped half-and-half) plus
the hand-written sidewinder. It is evaluated, without the fitness cache, by:

1. ``InProcessEvaluator`` (the master's own process);
2. ``LocalPoolEvaluator`` with 1 and with 2 spawned worker processes.

It prints evaluations/s of each, the 2-vs-1 ratio and the 1-worker-vs-in-process ratio, and
the master's CPU time per generation for the GP itself (ask + serialise + tell). Results
also go to ``bench/out/evolve.json``.

Usage: ``python bench/bench_evolve.py [--population 200]``
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from common.config import GPConfig, SimConfig  # noqa: E402
from common.genotype import parse, serialise  # noqa: E402
from master import engine  # noqa: E402
from master.evaluators import InProcessEvaluator, LocalPoolEvaluator  # noqa: E402


def timed(evaluator, documents: list[str]) -> float:
    """Wall seconds to evaluate the documents once (after a short warm-up)."""
    evaluator.evaluate(documents[:4])
    started = time.perf_counter()
    evaluator.evaluate(documents)
    return time.perf_counter() - started


def master_cpu_per_generation(gp: GPConfig, population: list, repeats: int = 5) -> float:
    """CPU seconds the master spends on the GP for one generation (no evaluation)."""
    rng = np.random.default_rng(0)
    fitness = list(rng.uniform(0, 200, len(population)))
    state = engine.tell(engine.init(gp), gp, population, fitness)
    started = time.process_time()
    for _ in range(repeats):
        children = engine.ask(state, gp, rng)
        _documents = [serialise(g) for g in children]
        state = engine.tell(state, gp, children, fitness)
    return (time.process_time() - started) / repeats


def main() -> int:
    """Run the benchmark and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=200)
    args = parser.parse_args()
    sim = SimConfig()
    gp = GPConfig(population=args.population)
    population = engine.ask(engine.init(gp), gp, np.random.default_rng(2024))
    population[-1] = parse((ROOT / "examples" / "sidewinder.xml").read_text())
    documents = [serialise(g) for g in population]

    rates = {}
    with InProcessEvaluator(sim) as evaluator:
        rates["in process"] = len(documents) / timed(evaluator, documents)
    for workers in (1, 2):
        with LocalPoolEvaluator(sim, workers) as evaluator:
            rates[f"local pool, {workers} worker{'s' * (workers > 1)}"] = \
                len(documents) / timed(evaluator, documents)
        print(f"  measured {workers} worker(s)", file=sys.stderr)
    cpu = master_cpu_per_generation(gp, population)
    generation_s = len(documents) / rates["local pool, 2 workers"]

    print(f"\nOne generation of {len(documents)} genotypes, 16 s trials, "
          f"{os.cpu_count()} cores\n")
    print(f"| {'evaluator':24} | {'evaluations/s':>13} |")
    print(f"|{'-' * 26}|{'-' * 15}|")
    for name, rate in rates.items():
        print(f"| {name:24} | {rate:13.2f} |")
    two_vs_one = rates["local pool, 2 workers"] / rates["local pool, 1 worker"]
    one_vs_in = rates["local pool, 1 worker"] / rates["in process"]
    print(f"\n2 workers / 1 worker: {two_vs_one:.3f}")
    print(f"1 worker / in process: {one_vs_in:.3f}")
    print(f"master CPU per generation (ask + serialise + tell): {cpu * 1000:.1f} ms = "
          f"{100 * cpu / generation_s:.2f}% of the generation's wall time with 2 workers")
    out = ROOT / "bench" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "evolve.json").write_text(json.dumps({
        "population": len(documents), "evaluations_per_s": rates,
        "ratio_2_vs_1_workers": two_vs_one, "ratio_1_worker_vs_in_process": one_vs_in,
        "master_cpu_s_per_generation": cpu}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
