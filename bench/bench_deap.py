"""A peer's way: DEAP's ``eaSimple`` with ``multiprocessing.Pool(2)`` mapping our evaluate.

DEAP is a benchmark-only dependency (``pip install deap``; ``make bench`` installs it).
Individuals are one-element lists holding the genotype document; ``toolbox.map`` is the
pool's ``map`` and ``toolbox.evaluate`` our pure evaluate function, in each pool process
exactly as the local pool evaluator runs it. ``eaSimple`` with ``ngen=0`` evaluates the
population once through ``toolbox.map``, which is what a generation costs it.
"""

from __future__ import annotations

import multiprocessing
import time

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.sim_config import SimConfig
from snakebot.master import pool_process


def deap_evaluate(individual: list[str]) -> tuple[float]:
    """DEAP's fitness tuple of one individual, by the same evaluate function."""
    return (pool_process.evaluate(individual[0]).fitness,)


def measure(documents: list[str], workers: int = 2, rounds: int = 3) -> dict:
    """Evaluations/s of one generation through DEAP's loop (best of ``rounds``)."""
    from deap import algorithms, base, creator, tools

    if not hasattr(creator, "SnakebotFitness"):  # DEAP's global registry, benchmark only
        creator.create("SnakebotFitness", base.Fitness, weights=(1.0,))
        creator.create("SnakebotIndividual", list, fitness=creator.SnakebotFitness)
    sim = SimConfig()
    context = multiprocessing.get_context("spawn")
    with context.Pool(workers, initializer=pool_process.initialise,
                      initargs=(sim, GenotypeLimits(), 30.0)) as pool:
        toolbox = base.Toolbox()
        toolbox.register("map", pool.map)
        toolbox.register("evaluate", deap_evaluate)
        toolbox.register("select", tools.selTournament, tournsize=2)
        pool.map(deap_evaluate, [[d] for d in documents[:4]])  # warm-up
        best = float("inf")
        for _ in range(rounds):
            population = [creator.SnakebotIndividual([d]) for d in documents]
            started = time.perf_counter()
            algorithms.eaSimple(population, toolbox, cxpb=0.0, mutpb=0.0, ngen=0,
                                verbose=False)
            best = min(best, time.perf_counter() - started)
    return {"workers": workers, "evaluations_per_s": len(documents) / best}
