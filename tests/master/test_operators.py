"""GP operators: every child valid, crossover typed and branch-local, limits held."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from snakebot.common.genotype import BRANCHES, Genotype, depth, iter_nodes, parse, serialise, size
from snakebot.common.gp_config import GPConfig
from snakebot.master.operators import crossover, fits, mutate, ramped_half_and_half, random_tree
from snakebot.master.trees import positions, replace_at, subtree_at

GP = GPConfig()


@pytest.fixture()
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)


@pytest.fixture()
def population(rng) -> list[Genotype]:
    return ramped_half_and_half(rng, GP, 60)


def assert_schema_valid(genotype: Genotype) -> None:
    """The strongest check: through the XML Schema and back."""
    assert parse(serialise(genotype)) == genotype


def test_initial_population_is_ramped_diverse_and_valid(population):
    depths = {depth(g.horizontal) for g in population} | {depth(g.vertical) for g in population}
    assert min(depths) >= 1 and max(depths) <= GP.init_max_depth
    assert GP.init_max_depth in depths and GP.init_min_depth in depths
    assert len(set(population)) == len(population)
    for g in population:
        assert_schema_valid(g)
        assert all(n.tag != "adf" for n in iter_nodes(g.horizontal))
        for n in iter_nodes(g.horizontal):
            if n.tag == "const":
                assert GP.const_min <= n.value <= GP.const_max


def test_full_trees_have_every_leaf_at_the_full_depth(rng):
    tree = random_tree(rng, "vertical", 5, "full", GP)
    assert depth(tree) == 5
    assert size(tree) >= 5


def test_adf_appears_in_vertical_trees_only(rng):
    verticals = [random_tree(rng, "vertical", 6, "grow", GP) for _ in range(200)]
    horizontals = [random_tree(rng, "horizontal", 6, "grow", GP) for _ in range(200)]
    assert any(n.tag == "adf" for t in verticals for n in iter_nodes(t))
    assert not any(n.tag == "adf" for t in horizontals for n in iter_nodes(t))


def _first_difference(a, b) -> tuple[int, ...]:
    """Path to the shallowest node where two different trees stop agreeing."""
    path: tuple[int, ...] = ()
    while True:
        x, y = subtree_at(a, path), subtree_at(b, path)
        if x.tag != y.tag or x.value != y.value or len(x.children) != len(y.children):
            return path
        differing = [i for i, (u, v) in enumerate(zip(x.children, y.children, strict=False)) if u != v]
        if len(differing) != 1:
            return path
        path = (*path, differing[0])


def _is_typed_swap(parent: Genotype, child: Genotype, other: Genotype, branch: str) -> bool:
    """Whether child = parent with one subtree replaced by a same-tag subtree of ``other``."""
    before, after = parent.branch(branch), child.branch(branch)
    donors = {n for _, n in positions(other.branch(branch))}
    diff = _first_difference(before, after)
    # The swap point is the first difference or one of its ancestors.
    for cut in range(len(diff), -1, -1):
        point = diff[:cut]
        incoming = subtree_at(after, point)
        if incoming.tag == subtree_at(before, point).tag and incoming in donors \
                and replace_at(before, point, incoming) == after:
            return True
    return False


def test_crossover_children_are_valid_and_swap_same_tag_subtrees_in_one_branch(rng, population):
    swaps = 0
    for _ in range(300):
        mother, father = (population[i] for i in rng.integers(len(population), size=2))
        child_a, child_b = crossover(rng, mother, father, GP)
        for child, parent, other in ((child_a, mother, father), (child_b, father, mother)):
            assert_schema_valid(child)
            assert fits(child, GP)
            changed = [b for b in BRANCHES if child.branch(b) != parent.branch(b)]
            assert len(changed) <= 1  # only one branch ever changes
            if changed:
                swaps += 1
                assert _is_typed_swap(parent, child, other, changed[0])
    assert swaps > 100  # the operator does swap, not just copy


def test_crossover_respects_size_limits(rng):
    small = dataclasses.replace(GP, max_depth=6, max_nodes=40)
    population = ramped_half_and_half(rng, small, 40)
    assert all(fits(g, small) for g in population)
    for _ in range(300):
        a, b = (population[i] for i in rng.integers(len(population), size=2))
        for child in crossover(rng, a, b, small):
            assert depth(child) <= 6 and size(child) <= 40
            population.append(child)


def test_mutation_children_are_valid_and_within_limits(rng, population):
    small = dataclasses.replace(GP, max_depth=7, max_nodes=60)
    changed = 0
    for g in population * 5:
        if not fits(g, small):
            continue
        child = mutate(rng, g, small)
        assert_schema_valid(child)
        assert fits(child, small)
        changed += child != g
    assert changed > 0.6 * len(population) * 5 * 0.5


def test_replace_at_rebuilds_only_the_path(population):
    tree = population[10].horizontal
    for path, node in positions(tree):
        assert subtree_at(tree, path) == node
        assert replace_at(tree, path, node) == tree


def test_sensing_programs_carry_a_chromosome_that_crossover_and_mutation_work_on(rng):
    from snakebot.common.genotype import SENSOR_BOUNDS

    sensing = dataclasses.replace(GP, sensing=True)
    population = ramped_half_and_half(rng, sensing, 40)
    assert all(g.sensor is not None for g in population)
    assert any(n.tag == "lrf" for g in population for n in iter_nodes(g.horizontal))
    swapped_alleles = mutated_alleles = 0
    for _ in range(300):
        a, b = (population[i] for i in rng.integers(len(population), size=2))
        for child in (*crossover(rng, a, b, sensing), mutate(rng, a, sensing)):
            assert_schema_valid(child)
            for name, (low, high) in SENSOR_BOUNDS.items():
                assert low <= getattr(child.sensor, name) <= high
        child_a, _ = crossover(rng, a, b, sensing)
        if child_a.sensor not in (a.sensor, b.sensor) and child_a.horizontal == a.horizontal:
            swapped_alleles += 1
        mutant = mutate(rng, a, sensing)
        if mutant.sensor != a.sensor and mutant.horizontal == a.horizontal:
            mutated_alleles += 1
    assert swapped_alleles > 10 and mutated_alleles > 10
