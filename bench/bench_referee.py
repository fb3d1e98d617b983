"""What the referee costs: the same short run with ``transport.referee`` on and off.

Each round runs the same GP (population 60, 10 generations, 16 s trials, seed 1) twice on
the embedded default (a router and 2 local worker processes, the master beside them), once
with the referee (the default) and once without, in alternating order; the time is that of
the generations alone (the evaluator already open). Reported: the simulations the workers
ran, the referee's own trials in the master (one per would-be new best), and the best
generation time of each setting over the rounds. The two runs' logs are the same, fitness
for fitness (the referee only confirms), which the benchmark checks.
"""

from __future__ import annotations

import dataclasses
import time

from snakebot.common.config import Config, RunConfig, TransportConfig
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.master.evaluation import open_evaluator
from snakebot.master.evolve import evolve

POPULATION, GENERATIONS, WORKERS, SEED = 60, 10, 2, 1


def _run(referee: bool) -> tuple[float, int, int, list[float]]:
    config = Config.of(sim=SimConfig(), gp=GPConfig(population=POPULATION,
                                                 generations=GENERATIONS,
                                                 target_fitness=1e9),
                    run=RunConfig(seed=SEED, workers=WORKERS),
                    transport=TransportConfig(referee=referee, live=False))
    with open_evaluator(config, notify=lambda line: None) as evaluator:
        evaluator.wait_for_workers(WORKERS, 60.0)
        started = time.perf_counter()
        outcome = evolve(config, evaluator)
        elapsed = time.perf_counter() - started
        refereed = evaluator.stats.refereed
    simulated = sum(r["evaluations"] for r in outcome.records)
    return elapsed, simulated, refereed, [r["best"] for r in outcome.records]


def measure(rounds: int = 2) -> dict:
    """Best generation time with and without the referee, and the referee's trials."""
    times: dict[bool, list[float]] = {True: [], False: []}
    counts: dict[bool, tuple[int, int]] = {}
    bests: dict[bool, list[float]] = {}
    for round_index in range(rounds):
        for referee in ((True, False) if round_index % 2 == 0 else (False, True)):
            elapsed, simulated, refereed, best = _run(referee)
            times[referee].append(elapsed)
            counts[referee], bests[referee] = (simulated, refereed), best
            print(f"  referee {'on ' if referee else 'off'}: {elapsed:.1f} s, "
                  f"{simulated} simulations, {refereed} refereed", flush=True)
    if bests[True] != bests[False]:
        raise RuntimeError("the referee changed a result: the runs' logs differ")
    on, off = min(times[True]), min(times[False])
    simulated, refereed = counts[True]
    return dataclasses.asdict(RefereeCost(
        population=POPULATION, generations=GENERATIONS, workers=WORKERS, rounds=rounds,
        simulations=simulated, refereed=refereed, seconds_on=round(on, 2),
        seconds_off=round(off, 2), time_ratio=round(on / off, 3)))


@dataclasses.dataclass(frozen=True)
class RefereeCost:
    """One measurement (see the module docstring)."""

    population: int
    generations: int
    workers: int
    rounds: int
    simulations: int
    refereed: int
    seconds_on: float
    seconds_off: float
    time_ratio: float
