"""Cost of each environment relative to flat ground, and of sensing relative to not.

The first ``count`` benchmark genotypes are evaluated in process (16 s trials) in every
environment; then each gets a sensing twin (GenH + 0 x lrf, with a range-finder chromosome:
the same motion, plus the rays and the per-step program evaluation of the closed loop),
evaluated on flat ground and on terrain.
"""

from __future__ import annotations

import time

from bench.genotypes import benchmark_documents
from common.config import ENVIRONMENTS, SimConfig
from common.genotype import Sensor, call, const, parse, serialise, terminal
from worker.evaluate import evaluate_xml
from worker.model import ModelCache


def _seconds(documents: list[str], sim: SimConfig, models: ModelCache) -> float:
    evaluate_xml(documents[0], sim, models)  # compile the model first
    started = time.process_time()
    for document in documents:
        evaluate_xml(document, sim, models)
    return time.process_time() - started


def sensing_twin(document: str) -> str:
    """The same program reading its range finders (to no effect on its output)."""
    genotype = parse(document)
    return serialise(type(genotype)(
        horizontal=call("add", genotype.horizontal,
                        call("mul", const(0.0), terminal("lrf"))),
        vertical=genotype.vertical, sensor=Sensor(orientation=0.0, range=1.0, threshold=0.0)))


def measure(count: int = 10) -> dict:
    """Evaluations/s per environment and relative to flat; sensing cost factors."""
    documents = benchmark_documents(200)[:count]
    models = ModelCache()
    seconds = {env: _seconds(documents, SimConfig(env=env), models) for env in ENVIRONMENTS}
    twins = [sensing_twin(d) for d in documents]
    sensing = {}
    for env in ("flat", "terrain"):
        sim = SimConfig(env=env)
        sensing[env] = _seconds(twins, sim, models) / seconds[env]
    return {"genotypes": count,
            "evaluations_per_s": {env: count / s for env, s in seconds.items()},
            "cost_relative_to_flat": {env: s / seconds["flat"] for env, s in seconds.items()},
            "sensing_cost_relative_to_sensorless": sensing}
