"""Benchmark: one 200-genotype generation through each evaluator, and the master's own cost.

The population is the engine's fixed-seed initial population (ramped half-and-half) plus
the hand-written sidewinder. It is evaluated, without the fitness cache, by:

1. ``InProcessEvaluator`` (the master's own process);
2. ``LocalPoolEvaluator`` with 1 and with 2 spawned worker processes (no Zenoh);
3. ``ZenohEvaluator`` on an embedded router with 1 and with 2 ``snakebot worker`` processes.

All are started first, then each evaluates the generation once per round, in an order
that rotates from round to round (``--rounds``, default 3); each keeps its best round. It
prints evaluations/s of each, the 2-vs-1 ratios, the 1-worker-vs-in-process ratios, and
the master's CPU time per generation for the GP itself (ask + serialise + tell) and for
Zenoh dispatch, and the master's whole per-generation work in a long run (``evolve`` with an
instant evaluator, 80 generations into a run directory: the GP, the log, the best program
and the checkpoint), early and late in the run. Results also go to ``bench/out/evolve.json``.

Usage: ``python bench/bench_evolve.py [--population 200] [--rounds 3]``
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import tempfile
import time
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.genotypes import benchmark_documents  # noqa: E402
from snakebot.common.config import (  # noqa: E402
    TransportConfig,
    load_config,
    parse_override,
)
from snakebot.common.genotype import parse, serialise  # noqa: E402
from snakebot.common.gp_config import GPConfig  # noqa: E402
from snakebot.common.result import EvalResult  # noqa: E402
from snakebot.common.sim_config import SimConfig  # noqa: E402
from snakebot.common.transport import client_config, open_session  # noqa: E402
from snakebot.master import engine  # noqa: E402
from snakebot.master.cluster import LocalCluster  # noqa: E402
from snakebot.master.dispatch import ZenohEvaluator  # noqa: E402
from snakebot.master.evaluators import InProcessEvaluator, LocalPoolEvaluator  # noqa: E402
from snakebot.master.evolve import evolve  # noqa: E402
from snakebot.master.rundir import RunDirectory  # noqa: E402
from snakebot.problems import PROBLEMS  # noqa: E402
from snakebot.worker.evaluate import evaluate_xml  # noqa: E402
from snakebot.worker.model import ModelCache  # noqa: E402

SNAKEBOT = PROBLEMS["snakebot"]

LONG_RUN_GENERATIONS = 80


def zenoh_evaluator(stack: contextlib.ExitStack, sim: SimConfig,
                    workers: int) -> tuple[ZenohEvaluator, LocalCluster]:
    """An embedded router with ``workers`` worker processes, and a dispatcher on it."""
    prefix = f"bench{workers}"
    cluster = stack.enter_context(LocalCluster(workers, prefix=prefix))
    session = stack.enter_context(open_session(
        client_config(TransportConfig(key_prefix=prefix), [cluster.endpoint]), "bench"))
    evaluator = stack.enter_context(ZenohEvaluator(session, SNAKEBOT, sim, prefix=prefix,
                                                   notify=lambda line: None))
    if not evaluator.wait_for_workers(workers, 120.0):
        raise RuntimeError("the benchmark's workers did not start")
    return evaluator, cluster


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


class InstantEvaluator:
    """Answers at once with a real result's fields and a fitness drawn from the document
    (the master's own costs alone: no simulation, the cache and files as in a real run)."""

    on_result = None

    def __init__(self, template: EvalResult) -> None:
        self._summary = template.summary()

    def evaluate(self, documents: list[str], sim: SimConfig | None = None) -> list[EvalResult]:
        """A result per document, its fitness a hash of the document."""
        return [EvalResult.from_summary({**self._summary,
                                         "fitness": zlib.crc32(d.encode()) % 20_000 / 100})
                for d in documents]

    def close(self) -> None:
        """Nothing to release."""


def master_cpu_in_a_long_run(count: int, generations: int = LONG_RUN_GENERATIONS) -> dict:
    """The master's CPU per generation in an ``evolve`` run into a run directory, with an
    instant evaluator: the mean of the first and of the last 10 generations (and the last
    10's wall time: the checkpoint's syncs wait without CPU)."""
    template = evaluate_xml((ROOT / "examples" / "sidewinder.xml").read_text(), SimConfig(),
                            ModelCache())
    config = load_config(None, [parse_override(text) for text in (
        f"gp.population={count}", f"gp.generations={generations}", "gp.target_fitness=1e9")])
    times: list[tuple[float, float]] = []  # (CPU, wall) per generation
    last = [(time.process_time(), time.perf_counter())]

    def progress(record: dict) -> None:
        now = (time.process_time(), time.perf_counter())
        times.append((now[0] - last[0][0], now[1] - last[0][1]))
        last[0] = now

    with tempfile.TemporaryDirectory() as scratch:
        with RunDirectory(Path(scratch) / "run", SNAKEBOT, config=config) as run_dir:
            evolve(config, InstantEvaluator(template), run_dir, progress=progress)
        files = [Path(scratch) / "run" / name for name in ("checkpoint.json", "cache.jsonl")]
        checkpoint_mb = sum(f.stat().st_size for f in files if f.exists()) / 1e6
    cpu, wall = np.array(times).T
    return {"generations": generations, "population": count,
            "first_10_s": float(np.mean(cpu[:10])),
            "last_10_s": float(np.mean(cpu[-10:])), "last_10_wall_s": float(np.mean(wall[-10:])),
            "checkpoint_mb": checkpoint_mb}


def measure(count: int = 200, rounds: int = 3) -> dict:
    """Evaluators on one generation of the benchmark genotypes, and the master's costs.

    Returns:
        ``evaluations_per_s`` per evaluator, ``ratios``, the master's CPU seconds per
        generation for the GP and for dispatch, and the Zenoh workers' peak RSS in MB.
    """
    sim = SimConfig()
    gp = GPConfig(population=count)
    documents = benchmark_documents(count)
    population = [parse(d) for d in documents]

    n = len(documents)
    best: dict[str, tuple[float, float]] = {}
    with contextlib.ExitStack() as stack:
        evaluators = {"in process": stack.enter_context(InProcessEvaluator(SNAKEBOT, sim))}
        clusters: dict[str, LocalCluster] = {}
        for workers in (1, 2):
            label = f"{workers} worker{'s' * (workers > 1)}"
            evaluators[f"local pool, {label}"] = stack.enter_context(
                LocalPoolEvaluator(SNAKEBOT, sim, workers))
            evaluators[f"zenoh, {label}"], clusters[f"zenoh, {label}"] = zenoh_evaluator(
                stack, sim, workers)
        for evaluator in evaluators.values():
            evaluator.evaluate(documents[:4])  # warm-up: models compiled, workers seen
        names = list(evaluators)
        for round_index in range(rounds):
            # Every evaluator once per round, the order rotating: drift cancels out.
            shift = round_index % len(names)
            for name in names[shift:] + names[:shift]:
                started, cpu_started = time.perf_counter(), time.process_time()
                evaluators[name].evaluate(documents)
                measured = (time.perf_counter() - started, time.process_time() - cpu_started)
                best[name] = min(best.get(name, (float("inf"), 0.0)), measured)
            print(f"  round {round_index + 1}/{rounds} done", file=sys.stderr)
        worker_rss = {f"{name} / {wid}": peak_rss_mb(process.pid)
                      for name, cluster in clusters.items()
                      for wid, process in cluster.workers.items()}
    order = ["in process", "local pool, 1 worker", "zenoh, 1 worker", "local pool, 2 workers",
             "zenoh, 2 workers"]
    rates = {name: n / best[name][0] for name in order}
    master_cpu = {name: best[name][1] for name in order}
    cpu = master_cpu_per_generation(gp, population)
    long_run = master_cpu_in_a_long_run(count)
    generation_s = n / rates["zenoh, 2 workers"]
    ratios = {
        "zenoh 2 workers / 1 worker (target >= 1.85)":
            rates["zenoh, 2 workers"] / rates["zenoh, 1 worker"],
        "zenoh 1 worker / in process (target >= 0.95)":
            rates["zenoh, 1 worker"] / rates["in process"],
        "pool 2 workers / 1 worker": rates["local pool, 2 workers"] / rates["local pool, 1 worker"],
        "pool 1 worker / in process": rates["local pool, 1 worker"] / rates["in process"],
    }
    return {"population": n, "evaluations_per_s": rates, "ratios": ratios,
            "master_cpu_s_per_generation_gp": cpu,
            "master_cpu_s_per_generation_dispatch": master_cpu["zenoh, 2 workers"],
            "master_cpu_long_run": long_run,
            "generation_s_2_zenoh_workers": generation_s, "worker_peak_rss_mb": worker_rss}


def peak_rss_mb(pid: int) -> float:
    """Peak resident memory (VmHWM) of a live process, in MB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def main() -> int:
    """Run the benchmark and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    report = measure(args.population, args.rounds)
    print(f"\nOne generation of {report['population']} genotypes, 16 s trials, "
          f"{os.cpu_count()} cores\n")
    print(f"| {'evaluator':24} | {'evaluations/s':>13} |")
    print(f"|{'-' * 26}|{'-' * 15}|")
    for name, rate in report["evaluations_per_s"].items():
        print(f"| {name:24} | {rate:13.2f} |")
    print()
    for name, value in report["ratios"].items():
        print(f"{name}: {value:.3f}")
    print(f"master CPU per generation: GP {report['master_cpu_s_per_generation_gp'] * 1000:.1f}"
          f" ms, Zenoh dispatch {report['master_cpu_s_per_generation_dispatch'] * 1000:.1f} ms"
          f" (generation {report['generation_s_2_zenoh_workers']:.1f} s on 2 workers)")
    run = report["master_cpu_long_run"]
    print(f"master CPU per generation of a {run['generations']}-generation run, files "
          f"included: {run['first_10_s'] * 1000:.0f} ms early, {run['last_10_s'] * 1000:.0f} ms "
          f"late")
    print(f"worker peak RSS (MB): {report['worker_peak_rss_mb']}")
    out = ROOT / "bench" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "evolve.json").write_text(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
