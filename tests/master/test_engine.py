"""The ask/tell engine: determinism, bookkeeping, and finding a known target."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from snakebot.common.compiler import compile_genotype
from snakebot.common.genotype import Genotype
from snakebot.common.gp_config import GPConfig
from snakebot.master import engine

SMALL = GPConfig(population=30, generations=5, target_fitness=1e9)


def run(gp: GPConfig, seed: int, fitness_fn) -> list[list[Genotype]]:
    rng = np.random.default_rng(seed)
    state = engine.init(gp)
    history = []
    while not engine.done(state, gp):
        population = engine.ask(state, gp, rng)
        history.append(population)
        state = engine.tell(state, gp, population, [fitness_fn(g) for g in population])
    return history


def size_fitness(g: Genotype) -> float:
    from snakebot.common.genotype import size
    return float(size(g))


def test_same_seed_gives_the_same_populations_and_another_seed_does_not():
    a = run(SMALL, 7, size_fitness)
    b = run(SMALL, 7, size_fitness)
    c = run(SMALL, 8, size_fitness)
    assert a == b
    assert a != c
    assert len(a) == SMALL.generations


def test_tell_refuses_mismatched_lengths():
    population = engine.ask(engine.init(SMALL), SMALL, np.random.default_rng(0))
    with pytest.raises(ValueError, match="fitness"):
        engine.tell(engine.init(SMALL), SMALL, population, [1.0])


def test_generation_budget_and_target_end_the_run():
    gp = dataclasses.replace(SMALL, generations=3, target_fitness=1e9)
    assert len(run(gp, 1, size_fitness)) == 3
    gp = dataclasses.replace(SMALL, generations=50, target_fitness=0.0)
    assert len(run(gp, 1, size_fitness)) == 1  # every program reaches fitness 0 at once


T = np.linspace(0, 4, 41).reshape(-1, 1)
S = np.arange(14, dtype=float).reshape(1, -1)
TARGET_H = np.broadcast_to(T + S, (41, 14))  # GenH = time + segment
TARGET_V = np.sin(TARGET_H)  # GenV = sin(adf)


def regression_fitness(g: Genotype) -> float:
    """100 / (1 + RMS error) against the target pair: 100 = exact. No simulation."""
    h, v = compile_genotype(g).angles(T, S)
    error = np.sqrt(np.mean((h - TARGET_H) ** 2) + np.mean((v - TARGET_V) ** 2))
    return float(100.0 / (1.0 + error))


def test_gp_finds_a_known_target_expression_within_a_bounded_number_of_generations():
    gp = GPConfig(population=200, generations=30, target_fitness=99.999, max_depth=10,
                  max_nodes=200, mutation_ratio=0.05)
    rng = np.random.default_rng(1)
    state = engine.init(gp)
    while not engine.done(state, gp):
        population = engine.ask(state, gp, rng)
        state = engine.tell(state, gp, population, [regression_fitness(g) for g in population])
    assert engine.reached_target(state, gp), f"best {state.best.fitness} after {state.generation}"
    assert state.generation <= 30


# -- the readings of Table 1's ratios (docs/gp.md) ------------------------------------------


def _children_of_random_parents(gp: GPConfig, seed: int = 3) -> tuple[list, list]:
    """One generation bred from a random population of distinct programs (all fitness 1)."""
    rng = np.random.default_rng(seed)
    parents = engine.ask(engine.init(gp), gp, rng)
    state = engine.tell(engine.init(gp), gp, parents, [1.0] * len(parents))
    return parents, engine.ask(state, gp, rng)[gp.elites:]


def test_each_reading_of_the_ratios_loads_from_a_config_and_a_wrong_one_is_refused():
    from snakebot.common.config import ConfigError, config_from_mapping
    config = config_from_mapping({"gp": {"reproduction_means": "copy", "mutation_per": "node"}})
    assert config.gp.reproduction_means == "copy" and config.gp.mutation_per == "node"
    with pytest.raises(ConfigError, match="reproduction_means must be one of crossover, copy"):
        config_from_mapping({"gp": {"reproduction_means": "clone"}})
    with pytest.raises(ConfigError, match="mutation_per must be one of child, node"):
        config_from_mapping({"gp": {"mutation_per": "gene"}})


def test_the_copy_reading_copies_nine_children_in_ten_and_crosses_one():
    plain = GPConfig(population=200, mutation_ratio=0.0, duplicate_retries=0)
    copy = dataclasses.replace(plain, reproduction_means="copy")
    shares = {}
    for gp in (plain, copy):
        parents, children = _children_of_random_parents(gp)
        shares[gp.reproduction_means] = sum(c in set(parents) for c in children) / len(children)
    assert shares["copy"] > 0.9 > 0.6 > shares["crossover"], shares


def test_mutation_per_node_mutates_most_children_where_per_child_mutates_few():
    copies = GPConfig(population=200, selection_ratio=1.0, reproduction_ratio=0.0,
                      mutation_ratio=0.05, duplicate_retries=0)  # every child a copy
    changed = {}
    for unit in ("child", "node"):
        gp = dataclasses.replace(copies, mutation_per=unit)
        parents, children = _children_of_random_parents(gp)
        changed[unit] = sum(c not in set(parents) for c in children) / len(children)
    assert changed["child"] < 0.15 < 0.3 < changed["node"], changed
