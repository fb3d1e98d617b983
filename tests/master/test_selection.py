"""Tournaments, elitism and parsimony pressure."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from snakebot.common.genotype import Genotype, call, const, terminal
from snakebot.common.gp_config import GPConfig
from snakebot.master import engine
from snakebot.master.selection import elite_indices, selection_score, tournament

GP = GPConfig()


def test_binary_tournament_returns_the_better_of_two_and_favours_the_best():
    rng = np.random.default_rng(0)
    scores = [float(i) for i in range(10)]
    wins = np.bincount([tournament(rng, scores, 2) for _ in range(20000)], minlength=10)
    # P(win) of rank r (0 = worst) in a binary tournament with replacement: (2r + 1) / n^2.
    expected = np.array([(2 * r + 1) / 100 for r in range(10)])
    np.testing.assert_allclose(wins / 20000, expected, atol=0.01)


def test_failed_individuals_score_worst_and_lose_every_tournament_against_a_success():
    assert selection_score(None, Genotype(const(0), const(0)), GP) == -math.inf
    rng = np.random.default_rng(1)
    wins = [tournament(rng, [-math.inf, 0.0], 2) for _ in range(20000)]
    # The success wins whenever it is drawn at all: P = 1 - (1/2)^2 = 0.75.
    assert abs(np.mean(wins) - 0.75) < 0.01
    state = engine.tell(engine.init(GP), dataclasses.replace(GP, population=2, elites=1),
                        [Genotype(const(0), const(0)), Genotype(const(1), const(1))],
                        [None, 3.0])
    assert state.parents[0].score == -math.inf and state.best.fitness == 3.0


def test_elites_are_the_best_and_survive_unchanged():
    rng = np.random.default_rng(3)
    gp = dataclasses.replace(GP, population=20, elites=4)
    population = engine.ask(engine.init(gp), gp, rng)
    fitness = [float(i) for i in range(20)]
    state = engine.tell(engine.init(gp), gp, population, fitness)
    children = engine.ask(state, gp, rng)
    assert children[:4] == [population[19], population[18], population[17], population[16]]
    assert elite_indices(fitness, 4) == [19, 18, 17, 16]


def test_parsimony_pressure_reranks_a_bigger_slightly_fitter_program_below_a_small_one():
    small = Genotype(terminal("time"), terminal("adf"))                       # 2 nodes
    big = Genotype(call("add", call("sin", terminal("time")), const(1.0)),   # 4 nodes
                   call("mul", terminal("adf"), call("cos", terminal("segment"))))  # + 4
    parsimony = dataclasses.replace(GP, bloat_control="parsimony")
    # Without bloat control the fitter program ranks first...
    assert selection_score(50.5, big, GP) > selection_score(50.0, small, GP)
    # ...with parsimony (0.1 x nodes) the 0.5 edge is outweighed by 6 extra nodes (0.6).
    assert selection_score(50.5, big, parsimony) == 50.5 - 0.8
    assert selection_score(50.5, big, parsimony) < selection_score(50.0, small, parsimony)


def test_duplicate_children_are_mutated_into_new_programs_unless_disabled():
    same = Genotype(call("sin", terminal("time")), call("cos", terminal("adf")))
    parents = [same] * 20
    for retries, most_unique in ((3, True), (0, False)):
        gp = dataclasses.replace(GP, population=20, elites=2, duplicate_retries=retries,
                                 mutation_ratio=0.0)
        state = engine.tell(engine.init(gp), gp, parents, [1.0] * 20)
        children = engine.ask(state, gp, np.random.default_rng(4))
        unique = len(set(children))
        assert (unique >= 15) if most_unique else (unique == 1)
