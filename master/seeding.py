"""Seeded initial populations: canonical seeding and seeding by genetic transposition.

Pure functions of an explicit generator, like the other operators. With k seeds and a
population of M:

- **canonical** (the papers' "20 + 180" and "6 + 194"): the k seeds as they are, then
  M - k programs of ramped half-and-half, none a duplicate of a seed;
- **transposition** (Tanev, Kuyucu and Shimohara 2012, who use it "to create redundant,
  neutral genetic spaces by artificially bloating the bots at the stage of seeding"): the k
  seeds as they are, then M - k programs each holding one seed's whole genome (transposon A)
  inside random code that does not change what it computes, so that each moves exactly as
  its seed does. Individual j (0-based after the seeds) holds seed j mod k, so every seed is
  embedded as evenly as the numbers allow. Each branch of the seed (GenH in GenH, GenV in
  GenV, where ``adf`` keeps its meaning) is wrapped in 1 to 3 neutral layers, each drawn
  uniformly from ``mul(x, F)``, ``mul(F, x)`` and ``div(x, F)``, where the factor
  ``F = cos(mul(0, C))`` (the zero on either side) is exactly 1: ``C`` is a random tree of
  the branch's grammar (grow or full, depth 2..``gp.init_max_depth`` - 1), 0 times any
  finite value is 0 (a non-finite one is 0 by the compiler's rule), cos(0) = 1, and x * 1 and
  x / 1 are x to the bit, signed zeros included. Transposon B is the chain of layers from
  the root down to the seed's branch, transposon C the random trees ``C``. The added code is
  where crossover and mutation can reach it: a mutation of the zero, or a crossover that
  brings in another subtree for it or for a factor, exposes ``C`` or changes the gait
  (``tests/master/test_seeding.py``). A child over the GP's depth or size limits is drawn
  again with one layer fewer and shallower code; if even one layer of depth-2 code does not
  fit, the seed is used as it is.
- **host-transposition**: this project's reading before 2026-12-18, kept for the runs made
  with it: each branch of the seed replaces one leaf of a random ``full`` host tree, so the
  seed's output passes through random functions and the transposed individual does not move
  as its seed (median flat fitness under 10 for seeds of 173 and 271).

In a sensing run (``gp.sensing``) a seed without a range-finder chromosome is given a
random one: its programs do not read the finders, so it moves as it did, and it becomes a
full member of the sensing population (crossover can pass it ``lrf`` subtrees). A transposed
individual of a seed whose programs read no ``lrf`` draws its own random chromosome (the
paper's non-seed material is random); one of a seed that reads its finders keeps the seed's,
which its movement depends on.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from snakebot.common.genotype import Genotype, Node
from snakebot.common.gp_config import GPConfig
from snakebot.common.grammar import BRANCHES
from snakebot.master.operators import fits, ramped_half_and_half, random_sensor, random_tree
from snakebot.master.trees import positions, replace_at

METHODS = ("canonical", "transposition", "host-transposition")
LAYERS = (1, 3)  # neutral layers around each branch of a transposed seed, drawn uniformly


def _sensing_ready(rng: np.random.Generator, seed: Genotype, gp: GPConfig) -> Genotype:
    if gp.sensing and seed.sensor is None:
        return dataclasses.replace(seed, sensor=random_sensor(rng))
    return seed


def _embed(rng: np.random.Generator, branch: str, seed_branch: Node, depth: int,
           gp: GPConfig) -> Node:
    """A random host of ``depth`` levels with one uniformly chosen leaf replaced by the
    seed's branch (``host-transposition``)."""
    host = random_tree(rng, branch, depth, "full", gp, sensing=gp.sensing)
    leaves = [path for path, node in positions(host) if not node.children]
    return replace_at(host, leaves[rng.integers(len(leaves))], seed_branch)


def host_transposed(rng: np.random.Generator, seed: Genotype, gp: GPConfig) -> Genotype:
    """One individual with the seed's branches at random leaves of random hosts (the
    project's earlier, non-neutral reading; see the module docstring)."""
    depth = int(rng.integers(2, max(2, gp.init_max_depth) + 1))
    while depth >= 2:
        child = Genotype.of_branches([_embed(rng, branch, seed.branch(branch), depth, gp)
                                      for branch in BRANCHES], sensor=seed.sensor)
        if fits(child, gp):
            return child
        depth -= 1
    return seed


def neutral_factor(rng: np.random.Generator, branch: str, depth: int, gp: GPConfig) -> Node:
    """``cos(mul(0, C))`` with the zero on a random side: exactly 1, whatever the random
    code ``C`` (of ``depth`` levels, grow or full) computes."""
    method = "full" if rng.random() < 0.5 else "grow"
    code = random_tree(rng, branch, depth, method, gp, sensing=gp.sensing)
    zero = Node("const", (), 0.0)
    return Node("cos", (Node("mul", (zero, code) if rng.random() < 0.5 else (code, zero)),))


def _neutral_layers(rng: np.random.Generator, branch: str, inner: Node, layers: int,
                    depth: int, gp: GPConfig) -> Node:
    tree = inner
    for _ in range(layers):
        factor = neutral_factor(rng, branch, depth, gp)
        shape = int(rng.integers(3))
        tree = (Node("mul", (tree, factor)) if shape == 0 else
                Node("mul", (factor, tree)) if shape == 1 else Node("div", (tree, factor)))
    return tree


def transposed(rng: np.random.Generator, seed: Genotype, gp: GPConfig) -> Genotype:
    """One individual that moves exactly as ``seed`` (see the module docstring).

    Args:
        rng: The run's generator.
        seed: Transposon A (already given a chromosome in a sensing run).
        gp: Depth of the random code, limits, constants, sensing.

    Returns:
        The new individual, or the seed itself when not even the smallest wrapping fits
        the limits.
    """
    layers = int(rng.integers(LAYERS[0], LAYERS[1] + 1))
    depth = int(rng.integers(2, max(2, gp.init_max_depth - 1) + 1))
    sensor = random_sensor(rng) if gp.sensing and not seed.uses_sensor else seed.sensor
    while layers >= 1:
        child = Genotype.of_branches(
            [_neutral_layers(rng, branch, seed.branch(branch), layers, depth, gp)
             for branch in BRANCHES], sensor=sensor)
        if fits(child, gp):
            return child
        layers, depth = (layers, depth - 1) if depth > 2 else (layers - 1, depth)
    return seed


def initial_population(rng: np.random.Generator, gp: GPConfig, seeds: Sequence[Genotype],
                       method: str = "canonical") -> list[Genotype]:
    """The initial population of a run: ramped half-and-half, or seeded.

    Args:
        rng: The run's generator.
        gp: Population size, limits, sensing.
        seeds: The seeds (at most ``gp.population``; none: plain ramped half-and-half).
        method: ``canonical``, ``transposition`` or ``host-transposition``.

    Returns:
        ``gp.population`` genotypes, the seeds first.

    Raises:
        ValueError: For an unknown method or more seeds than the population.
    """
    if method not in METHODS:
        raise ValueError(f"unknown seeding method {method!r} (known: {', '.join(METHODS)})")
    if not seeds:
        return ramped_half_and_half(rng, gp, gp.population)
    if len(seeds) > gp.population:
        raise ValueError(f"{len(seeds)} seeds for a population of {gp.population}")
    ready = [_sensing_ready(rng, seed, gp) for seed in seeds]
    rest = gp.population - len(ready)
    if method == "canonical":
        return ready + ramped_half_and_half(rng, gp, rest, avoid=set(ready))
    build = transposed if method == "transposition" else host_transposed
    return ready + [build(rng, ready[j % len(ready)], gp) for j in range(rest)]
