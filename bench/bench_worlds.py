"""Cost of each environment relative to flat ground, and of sensing relative to not.

The first ``count`` benchmark genotypes are evaluated in process (16 s trials) in every
environment; then each gets a sensing twin (its deepest ``time`` leaf of GenH read as
``time + 0 x lrf``, with a range-finder chromosome: the same motion, plus the rays and the
per-step evaluation of every node from that leaf to the root, as in an evolved sensing
program whose readings enter low in the tree), evaluated on flat ground and on terrain.
All are interleaved genotype by genotype, in a rotating order, and timed in CPU seconds, so
that drift on a shared machine cancels out.
"""

from __future__ import annotations

import time

from bench.genotypes import benchmark_documents
from snakebot.common.genotype import Node, Sensor, call, const, parse, serialise, terminal
from snakebot.common.sim_config import SimConfig
from snakebot.common.worlds import WORLDS
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache


def _interleaved(jobs: dict[str, tuple[list[str], SimConfig]],
                 models: ModelCache) -> dict[str, float]:
    """CPU seconds of each job, genotype by genotype in a rotating order (drift cancels)."""
    for documents, sim in jobs.values():
        evaluate_xml(documents[0], sim, models)  # compile every model first
    names = list(jobs)
    spent = dict.fromkeys(names, 0.0)
    for index in range(len(next(iter(jobs.values()))[0])):
        shift = index % len(names)
        for name in names[shift:] + names[:shift]:
            documents, sim = jobs[name]
            started = time.process_time()
            evaluate_xml(documents[index], sim, models)
            spent[name] += time.process_time() - started
    return spent


def _deepest_time(node: Node, depth: int = 0) -> tuple[int, tuple[int, ...]] | None:
    """The depth and child-index path of the deepest ``time`` leaf (the first of equals)."""
    if node.tag == "time":
        return depth, ()
    found = [(-deepest[0], index, deepest) for index, child in enumerate(node.children)
             if (deepest := _deepest_time(child, depth + 1)) is not None]
    if not found:
        return None
    _, index, (deepest, path) = min(found)
    return deepest, (index, *path)


def _reading_at(node: Node, path: tuple[int, ...]) -> Node:
    if not path:
        return call("add", node, call("mul", const(0.0), terminal("lrf")))
    children = list(node.children)
    children[path[0]] = _reading_at(children[path[0]], path[1:])
    return Node(node.tag, tuple(children), node.value)


def sensing_twin(document: str) -> str:
    """The same program reading its range finders (to no effect on its output) at its
    deepest ``time`` leaf of GenH (at the root where GenH has none)."""
    genotype = parse(document)
    deepest = _deepest_time(genotype.horizontal)
    return serialise(type(genotype)(
        horizontal=_reading_at(genotype.horizontal, () if deepest is None else deepest[1]),
        vertical=genotype.vertical, sensor=Sensor(orientation=0.0, range=1.0, threshold=0.0)))


def measure(count: int = 10) -> dict:
    """Evaluations/s per environment and relative to flat; sensing cost factors."""
    documents = benchmark_documents(200)[:count]
    twins = [sensing_twin(d) for d in documents]
    models = ModelCache()
    jobs = {env: (documents, SimConfig(env=env)) for env in WORLDS}
    jobs.update({f"sensing {env}": (twins, SimConfig(env=env)) for env in ("flat", "terrain")})
    spent = _interleaved(jobs, models)
    seconds = {env: spent[env] for env in WORLDS}
    sensing = {env: spent[f"sensing {env}"] / spent[env] for env in ("flat", "terrain")}
    return {"genotypes": count,
            "evaluations_per_s": {env: count / s for env, s in seconds.items()},
            "cost_relative_to_flat": {env: s / seconds["flat"] for env, s in seconds.items()},
            "sensing_cost_relative_to_sensorless": sensing}
