"""Seeded initial populations and seed pools, on real genotypes and real run files."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from snakebot.common.genotype import (
    GenotypeLimits,
    Node,
    parse,
    parse_document,
    serialise,
    size,
    validate,
)
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.common.stages import SeedingConfig
from snakebot.master import engine
from snakebot.master.operators import fits, mutate, ramped_half_and_half, random_sensor
from snakebot.master.pool import PoolError, choose_seeds, read_pool
from snakebot.master.seeding import host_transposed, initial_population, transposed
from snakebot.master.trees import positions, replace_at, subtree_at
from snakebot.worker.evaluate import evaluate_xml
from tests.conftest import ROOT, example

GP = GPConfig(population=30)
EMERGENCE = ROOT / "docs" / "experiments" / "emergence"
SEEDS = [parse(example(name)) for name in ("sidewinder", "paper-fig4", "caterpillar")]


def contains(tree, subtree) -> bool:
    return any(node == subtree for _path, node in positions(tree))


def test_canonical_seeding_keeps_the_seeds_and_draws_the_rest_new():
    population = initial_population(np.random.default_rng(1), GP, SEEDS, "canonical")
    assert population[:3] == SEEDS and len(population) == 30
    assert len(set(population)) == 30  # no duplicates, none of a seed
    unseeded = initial_population(np.random.default_rng(1), GP, [], "canonical")
    assert unseeded == ramped_half_and_half(np.random.default_rng(1), GP, 30)


@pytest.mark.parametrize("rng_seed", [1, 2, 3])
def test_every_transposed_individual_holds_one_seeds_branches_and_obeys_the_grammar(rng_seed):
    population = initial_population(np.random.default_rng(rng_seed), GP, SEEDS,
                                    "transposition")
    assert population[:3] == SEEDS and len(population) == 30
    for j, individual in enumerate(population[3:]):
        seed = SEEDS[j % 3]  # seeds in turn
        assert contains(individual.horizontal, seed.horizontal)
        assert contains(individual.vertical, seed.vertical)
        assert individual != seed and fits(individual, GP)
        assert parse(serialise(validate(individual))) == individual  # passes the schema


@pytest.mark.parametrize("method", ["transposition", "host-transposition"])
def test_a_seed_too_big_to_wrap_is_used_as_it_is(method):
    build = transposed if method == "transposition" else host_transposed
    tight = dataclasses.replace(GP, max_nodes=60)
    big = parse(example("coil"))
    assert build(np.random.default_rng(0), big, dataclasses.replace(tight, max_nodes=21)) == big
    child = build(np.random.default_rng(0), big, tight)
    assert fits(child, tight) and contains(child.vertical, big.vertical) and child != big


# Six seeds of different gaits, as a stage-2 pool has: the hand-written ones and three
# committed emergence best-of-run programs.
POOL = [*SEEDS, *(parse_document((EMERGENCE / f"seed-{n}.xml").read_bytes())[0]
                  for n in (2, 4, 7))]


def test_every_transposed_individual_moves_exactly_as_its_seed(models):
    gp = GPConfig()  # the papers' 6 + 194
    population = initial_population(np.random.default_rng(11), gp, POOL, "transposition")
    assert population[:6] == POOL and len(population) == 200
    sim = SimConfig()
    seeds = [evaluate_xml(serialise(seed), sim, models) for seed in POOL]
    for j, individual in enumerate(population[6:]):
        seed, expected = POOL[j % 6], seeds[j % 6]
        assert individual != seed and size(individual) > size(seed)
        assert fits(individual, gp) and parse(serialise(validate(individual))) == individual
        result = evaluate_xml(serialise(individual), sim, models)
        assert result.fitness == expected.fitness, f"individual {j} of seed {j % 6}"
        assert np.array_equal(result.com_path, expected.com_path)
        assert result.gait == expected.gait


def test_transposed_sensing_individuals_draw_their_own_chromosomes_and_move_as_their_seed(
        models):
    sensing = dataclasses.replace(GP, sensing=True)
    population = initial_population(np.random.default_rng(12), sensing, SEEDS, "transposition")
    chromosomes = {g.sensor for g in population}
    assert len(chromosomes) == len(population)  # the seeds' and each transposed one's own
    sim = SimConfig(env="corridor", duration=4.0)
    for j, individual in enumerate(population[3:12]):
        seed = population[j % 3]  # the seed as the run holds it, with its chromosome
        assert (evaluate_xml(serialise(individual), sim, models).fitness
                == evaluate_xml(serialise(seed), sim, models).fitness)
    reader = dataclasses.replace(SEEDS[0], horizontal=Node("mul", (Node("lrf"),
                                                                   SEEDS[0].horizontal)))
    reader = dataclasses.replace(reader, sensor=random_sensor(np.random.default_rng(0)))
    child = transposed(np.random.default_rng(1), reader, sensing)
    assert child.sensor == reader.sensor  # a seed that reads its finders keeps its own


def test_the_added_code_is_reachable_by_the_operators_and_exposes_itself(models):
    seed = SEEDS[0]
    sim = SimConfig(duration=4.0)
    child = transposed(np.random.default_rng(3), seed, GP)
    expected = evaluate_xml(serialise(seed), sim, models).fitness
    assert evaluate_xml(serialise(child), sim, models).fitness == expected
    for branch in ("horizontal", "vertical"):
        tree, inner = child.branch(branch), seed.branch(branch)
        everywhere = positions(tree)
        zeros = [path for path, node in everywhere if node.tag == "const" and node.value == 0.0
                 and path[:-1] and subtree_at(tree, path[:-1]).tag == "mul"]
        assert zeros  # a neutral layer's zero, a node crossover and mutation can pick
        # Giving a zero another value, as a mutation can, exposes its random code.
        exposed = replace_at(tree, zeros[0], Node("const", (), 1.0))
        mutant = dataclasses.replace(child, **{branch: exposed})
        assert evaluate_xml(serialise(mutant), sim, models).fitness != expected
        assert len(everywhere) > len(positions(inner))  # more points than the seed's own
    # Real mutations of real transposed individuals land in the added code and change gaits.
    moved = 0
    for n in range(30):
        rng = np.random.default_rng(100 + n)
        individual = transposed(rng, seed, GP)
        mutant = mutate(rng, individual, GP)
        moved += evaluate_xml(serialise(mutant), sim, models).fitness != expected
    assert moved >= 10


def test_in_a_sensing_run_seeds_get_a_chromosome_and_move_as_before(models):
    sensing = dataclasses.replace(GP, sensing=True)
    population = initial_population(np.random.default_rng(4), sensing, SEEDS[:1], "canonical")
    seed = population[0]
    assert seed.sensor is not None and seed.horizontal == SEEDS[0].horizontal
    sim = SimConfig(duration=4.0)
    assert evaluate_xml(serialise(seed), sim, models).fitness == evaluate_xml(
        serialise(SEEDS[0]), sim, models).fitness
    assert all(g.sensor is not None for g in population)


def test_the_engine_draws_its_first_generation_from_the_seeds():
    state = engine.init(GP, SEEDS, "transposition")
    population = engine.ask(state, GP, np.random.default_rng(5))
    assert population[:3] == SEEDS
    later = engine.tell(state, GP, population, [1.0] * 30)
    assert later.seeds == ()  # used once
    with pytest.raises(ValueError, match="seeds for a population"):
        engine.init(dataclasses.replace(GP, population=2, elites=1), SEEDS)


def _run_dir(path, best, others):
    path.mkdir(parents=True)
    (path / "config.toml").write_text("")
    (path / "log.jsonl").write_text("")
    (path / "best.xml").write_text(serialise(best, {"fitness": 50.0}))
    population = "".join(serialise(g, {"fitness": f}) for g, f in others)
    (path / "population.xml").write_text(f"<population>{population}</population>")


def test_pools_read_files_run_directories_and_results_folders_best_first(tmp_path):
    a, b, c = SEEDS
    _run_dir(tmp_path / "run", a, [(b, 10.0), (a, 50.0), (c, 30.0)])
    results = tmp_path / "results" / "case"
    results.mkdir(parents=True)
    (results / "seed-1.json").write_text(json.dumps({}))
    (results / "seed-1.best.xml").write_text(serialise(c, {"fitness": 70.0}))
    (results / "seed-1.top.xml").write_text(
        f"<population>{serialise(c, {'fitness': 70.0})}{serialise(b, {'fitness': 60.0})}"
        f"</population>")
    (results / "seed-1.stage-1-seeds.xml").write_text(  # what a stage began from: not read
        f"<population>{serialise(a, {'fitness': 99.0})}</population>")
    (results / "seed-1.at-target.xml").write_text(  # where it would have stopped: not read
        serialise(a, {"fitness": 98.0}))
    (tmp_path / "one.xml").write_text(serialise(b))  # no recorded fitness: ranked last
    best = SeedingConfig(pool=("x",), count=10)
    population = dataclasses.replace(best, from_run="population", per_run=2)
    assert [s.genotype for s in read_pool([tmp_path / "run"], best)] == [a]
    assert [s.genotype for s in read_pool([tmp_path / "run"], population)] == [a, c]
    assert [s.genotype for s in read_pool([tmp_path / "results"], best)] == [c]
    assert [s.genotype for s in read_pool([tmp_path / "results"], population)] == [c, b]
    chosen = choose_seeds(dataclasses.replace(population, pool=(
        str(tmp_path / "one.xml"), str(tmp_path / "run"), str(tmp_path / "results")), count=3))
    assert [(s.genotype, s.fitness) for s in chosen] == [(c, 70.0), (b, 60.0), (a, 50.0)]


def test_a_pool_can_keep_one_gait_class_and_each_program_once(tmp_path):
    a, b, c = SEEDS
    results = tmp_path / "results"
    results.mkdir()
    for n, (genotype, fitness, gait) in enumerate([(a, 90.0, "sidewinding"),
                                                   (b, 95.0, "tumbling"),
                                                   (a, 80.0, "sidewinding"),
                                                   (c, 70.0, "sidewinding")], start=1):
        (results / f"seed-{n}.json").write_text("{}")
        (results / f"seed-{n}.best.xml").write_text(
            serialise(genotype, {"fitness": fitness, "gait": gait}))
    base = SeedingConfig(pool=(str(results),), count=3)
    assert [s.fitness for s in choose_seeds(base)] == [95.0, 90.0, 80.0]
    sidewinders = dataclasses.replace(base, gait="sidewinding")
    assert [s.fitness for s in choose_seeds(sidewinders)] == [90.0, 80.0, 70.0]
    distinct = dataclasses.replace(sidewinders, distinct=True)
    assert [(s.genotype, s.fitness) for s in choose_seeds(distinct)] == [(a, 90.0), (c, 70.0)]
    with pytest.raises(PoolError, match="no program recorded as rolling"):
        choose_seeds(dataclasses.replace(base, gait="rolling"))


def test_bad_pools_are_refused_with_the_file_named(tmp_path):
    seeding = SeedingConfig(pool=("x",), count=1)
    with pytest.raises(PoolError, match="does not exist"):
        read_pool([tmp_path / "missing"], seeding)
    (tmp_path / "bad.xml").write_text("<genotype version='1'><horizontal><moon/>"
                                      "</horizontal><vertical><pi/></vertical></genotype>")
    with pytest.raises(PoolError, match=r"bad\.xml"):
        read_pool([tmp_path / "bad.xml"], seeding)
    (tmp_path / "dtd.xml").write_text("<!DOCTYPE x [<!ENTITY a 'b'>]><genotype/>")
    with pytest.raises(PoolError, match="DTD"):
        read_pool([tmp_path / "dtd.xml"], seeding, GenotypeLimits())
    (tmp_path / "empty").mkdir()
    with pytest.raises(PoolError, match="holds no genotypes"):
        read_pool([tmp_path / "empty"], seeding)
