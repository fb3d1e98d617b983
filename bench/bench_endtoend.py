"""End to end: ``snakebot evolve`` against the physical limit and against DEAP's loop.

Measured side by side, in this order, on the same machine:

1. ``snakebot evolve`` (population 200, 8 generations, 2 local workers over the embedded
   router, no target): simulations per second of the whole command, start-up included, and
   of its generations alone (the log's generation times);
2. ``mujoco.rollout`` with 2 threads over a fixed sample of the genotypes run 1 simulated
   (its fitness cache lists them; control tables computed beforehand, untimed), all in one
   call handing out one trial at a time and recording nothing: the physical limit of these
   2 cores on that work (in calls of 25 recording states and sensors, as measured before
   2026-12-14's second bench run, it came out 5% lower: a call's last trial runs alone,
   and the recording costs);
3. DEAP's ``eaSimple`` as a user would write it (tournament of 2, crossover 0.9, mutation
   0.01, the project's own crossover, mutation and evaluate, a spawn
   ``multiprocessing.Pool(2)``, Python's ``random`` seeded), population 200, 8 generations
   from the same initial population: simulations per second, timed after the pool started;
4. ``mujoco.rollout`` over the same size of sample of the genotypes DEAP simulated.

The two loops evolve different populations, so their simulations differ in cost (a coiled
body has more contacts than a straight one): each loop's rate over the limit on its own
genotypes says how much of the physics it delivered, and the ratio of those two compares
the loops per unit of physics, beside the raw ratio of their rates.

The sequence is repeated (two rounds by default) and each rate is the best of its
measurements: on a shared host the machine's speed drifts by 20% within minutes.
"""

from __future__ import annotations

import json
import multiprocessing
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout

from snakebot.common.compiler import compile_genotype
from snakebot.common.files import read_jsonl
from snakebot.common.genotype import GenotypeLimits, parse, serialise
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.entry import snakebot_command
from snakebot.master import pool_process
from snakebot.master.operators import crossover, mutate, ramped_half_and_half
from snakebot.worker.control import control_table
from snakebot.worker.model import ModelCache

POPULATION, GENERATIONS, WORKERS, SEED = 200, 8, 2, 1
LIMIT_SAMPLE = 300  # simulated genotypes the limit is measured on, per loop


def evolve(out: Path) -> dict:
    """One ``snakebot evolve`` run; its simulations per second."""
    started = time.perf_counter()
    subprocess.run(snakebot_command(
        "evolve", "--population", str(POPULATION), "--generations", str(GENERATIONS),
        "--workers", str(WORKERS), "--seed", str(SEED), "--set", "gp.target_fitness=1e9",
        "--out", str(out)), check=True, capture_output=True, timeout=3600)
    wall = time.perf_counter() - started
    simulations = json.loads((out / "summary.json").read_text())["evaluations"]
    generations_s = sum(r["wall_s"] for r in read_jsonl(out / "log.jsonl"))
    documents = [row[0] for row in read_jsonl(out / "cache.jsonl")]
    return {"simulations": simulations, "wall_s": wall, "documents": documents,
            "evaluations_per_s": simulations / wall,
            "evaluations_per_s_generations_only": simulations / generations_s}


def _deap_evaluate(individual: list[str]) -> tuple[float]:
    return (pool_process.evaluate(individual[0]).fitness,)


def deap_loop() -> dict:
    """DEAP's eaSimple with our operators and a Pool(2); simulations per second."""
    from deap import algorithms, base, creator, tools

    if not hasattr(creator, "SnakebotFitness"):  # DEAP's global registry, benchmark only
        creator.create("SnakebotFitness", base.Fitness, weights=(1.0,))
        creator.create("SnakebotIndividual", list, fitness=creator.SnakebotFitness)
    gp, rng = GPConfig(population=POPULATION), np.random.default_rng(SEED)
    random.seed(SEED)  # DEAP's selection and variation draw from Python's random
    documents: list[str] = []

    def mate(a: list[str], b: list[str]):
        a[0], b[0] = (serialise(g) for g in crossover(rng, parse(a[0]), parse(b[0]), gp))
        return a, b

    def mutant(a: list[str]):
        a[0] = serialise(mutate(rng, parse(a[0]), gp))
        return (a,)

    context = multiprocessing.get_context("spawn")
    with context.Pool(WORKERS, initializer=pool_process.initialise,
                      initargs=(SimConfig(), GenotypeLimits(), 30.0)) as pool:
        def counting_map(function, individuals):
            individuals = list(individuals)
            documents.extend(individual[0] for individual in individuals)
            return pool.map(function, individuals)

        toolbox = base.Toolbox()
        toolbox.register("map", counting_map)
        toolbox.register("evaluate", _deap_evaluate)
        toolbox.register("select", tools.selTournament, tournsize=2)
        toolbox.register("mate", mate)
        toolbox.register("mutate", mutant)
        pool.map(_deap_evaluate, [[serialise(g)] for g in
                                  ramped_half_and_half(rng, gp, WORKERS)])  # warm-up
        population = [creator.SnakebotIndividual([serialise(g)])
                      for g in ramped_half_and_half(np.random.default_rng(SEED), gp,
                                                    POPULATION)]
        started = time.perf_counter()
        algorithms.eaSimple(population, toolbox, cxpb=0.9, mutpb=0.01, ngen=GENERATIONS - 1,
                            verbose=False)
        wall = time.perf_counter() - started
    return {"simulations": len(documents), "wall_s": wall, "documents": documents,
            "evaluations_per_s": len(documents) / wall}


def rollout_limit(documents: list[str]) -> dict:
    """mujoco.rollout with 2 threads over a fixed sample of simulated genotypes.

    Args:
        documents: The genotype documents a loop simulated.

    Returns:
        The sample's size, the wall time and the simulations per second.
    """
    sim = SimConfig()
    model = ModelCache().get(sim).model
    sample = np.random.default_rng(SEED).permutation(len(documents))[:LIMIT_SAMPLE]
    controls = [np.repeat(control_table(compile_genotype(parse(documents[i])), sim),
                          sim.substeps, axis=0) for i in np.sort(sample)]
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    datas = [mujoco.MjData(model) for _ in range(WORKERS)]
    state0 = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, datas[0], state0, spec)
    batch = np.stack(controls)
    with rollout.Rollout(nthread=WORKERS) as runner:
        def run(count: int) -> None:  # all in one call, nothing recorded: the bare physics
            runner.rollout([model] * count, datas, np.repeat(state0[None], count, axis=0),
                           np.ascontiguousarray(batch[:count]), skip_checks=True,
                           nstep=batch.shape[1], initial_warmstart=None, state=None,
                           sensordata=None, chunk_size=1)

        run(WORKERS)  # warm-up
        started = time.perf_counter()
        run(len(controls))
        wall = time.perf_counter() - started
    return {"genotypes": len(controls), "threads": WORKERS, "wall_s": wall,
            "evaluations_per_s": len(controls) / wall}


def measure(rounds: int = 2) -> dict:
    """The rates and their ratios, best of ``rounds`` alternations (evolve, the limit on
    its genotypes, DEAP, the limit on DEAP's: the machine's speed drifts on a shared host,
    and drift only ever slows a run down; each loop is seeded, so every round repeats the
    same work)."""
    evolves, deaps, limits, deap_limits = [], [], [], []
    with tempfile.TemporaryDirectory() as scratch:
        for number in range(1, rounds + 1):
            run = Path(scratch) / f"run-{number}"
            print(f"  round {number}/{rounds}: snakebot evolve ...", file=sys.stderr,
                  flush=True)
            evolves.append(evolve(run))
            print("  mujoco.rollout, 2 threads, on its genotypes ...", file=sys.stderr,
                  flush=True)
            limits.append(rollout_limit(evolves[-1].pop("documents")))
            print("  DEAP eaSimple + Pool(2) ...", file=sys.stderr, flush=True)
            deaps.append(deap_loop())
            print("  mujoco.rollout, 2 threads, on DEAP's genotypes ...", file=sys.stderr,
                  flush=True)
            deap_limits.append(rollout_limit(deaps[-1].pop("documents")))

    def fastest(rows: list[dict]) -> dict:
        return max(rows, key=lambda row: row["evaluations_per_s"])

    ours, deap = fastest(evolves), fastest(deaps)
    limit, deap_limit = fastest(limits), fastest(deap_limits)
    evolve_share = ours["evaluations_per_s"] / limit["evaluations_per_s"]
    deap_share = deap["evaluations_per_s"] / deap_limit["evaluations_per_s"]
    return {"population": POPULATION, "generations": GENERATIONS, "rounds": rounds,
            "evolve": ours, "deap": deap, "rollout": limit, "rollout_deap": deap_limit,
            "evolve_rates": [row["evaluations_per_s"] for row in evolves],
            "deap_rates": [row["evaluations_per_s"] for row in deaps],
            "rollout_rates": [row["evaluations_per_s"] for row in limits],
            "rollout_deap_rates": [row["evaluations_per_s"] for row in deap_limits],
            "evolve_to_rollout": evolve_share,
            "evolve_generations_to_rollout": (ours["evaluations_per_s_generations_only"]
                                              / limit["evaluations_per_s"]),
            "deap_to_rollout": deap_share,
            "evolve_to_deap": ours["evaluations_per_s"] / deap["evaluations_per_s"],
            "evolve_to_deap_per_physics": evolve_share / deap_share}


if __name__ == "__main__":
    print(json.dumps(measure(), indent=2))
