"""Compiled programs compute the same angles as a direct numpy formula."""

from __future__ import annotations

import numpy as np

from snakebot.common.compiler import compile_genotype
from snakebot.common.genotype import Genotype, call, const, parse, terminal
from tests.conftest import example

T = np.linspace(0.0, 16.0, 37).reshape(-1, 1)
S = np.arange(14, dtype=float).reshape(1, -1)


def test_sidewinder_table_equals_the_formula_at_sample_points():
    compiled = compile_genotype(parse(example("sidewinder")))
    h, v = compiled.angles(T, S)
    np.testing.assert_allclose(h, 0.15 * np.sin(2 * np.pi * T + 0.6 * S + np.pi / 2), atol=1e-12)
    np.testing.assert_allclose(v, 0.5 * np.sin(2 * np.pi * T + 0.6 * S), rtol=0, atol=1e-12)


def test_paper_program_with_adf_equals_its_formula():
    compiled = compile_genotype(parse(example("paper-fig4")))
    h, v = compiled.angles(T, S)
    expected_h = np.sin(np.sin(-8) * (S - T) + 3 * T) / np.sin(-8)
    np.testing.assert_allclose(h, expected_h, atol=1e-12)
    np.testing.assert_allclose(v, np.sin(expected_h), atol=1e-12)


def test_every_operator_matches_numpy():
    t, s = terminal("time"), terminal("segment")
    cases = {
        "add": (call("add", t, s), T + S),
        "sub": (call("sub", t, s), T - S),
        "mul": (call("mul", t, s), T * S),
        "div": (call("div", t, call("add", s, const(1.0))), T / (S + 1)),
        "sin": (call("sin", call("mul", t, s)), np.sin(T * S)),
        "cos": (call("cos", call("mul", t, s)), np.cos(T * S)),
        "pi": (call("mul", terminal("pi"), t), np.pi * T + 0 * S),
    }
    for name, (tree, expected) in cases.items():
        h, _ = compile_genotype(Genotype(tree, const(0.0))).angles(T, S)
        np.testing.assert_allclose(h, expected, atol=1e-12, err_msg=name)


def test_protected_division_gives_one_for_tiny_divisors():
    tree = call("div", terminal("time"), call("sub", terminal("segment"), terminal("segment")))
    h, _ = compile_genotype(Genotype(tree, const(0.0))).angles(T, S)
    assert np.all(h == 1.0)
    tree = call("div", const(3.0), const(5e-7))
    h, _ = compile_genotype(Genotype(tree, const(0.0))).angles(T, S)
    assert np.all(h == 1.0)


def test_non_finite_values_become_zero_at_the_node_where_they_appear():
    huge = const(1e300)
    overflow = call("mul", call("mul", huge, huge), terminal("time"))  # inf -> 0
    h, v = compile_genotype(Genotype(overflow, call("cos", overflow))).angles(T, S)
    assert np.all(h == 0.0)
    assert np.all(v == 1.0)  # cos(0): the overflow became 0 before cos saw it
    # inf - inf would be NaN; sanitised children make it 0 - 0.
    tree = call("sub", call("mul", huge, huge), call("mul", huge, huge))
    h, _ = compile_genotype(Genotype(tree, const(0.0))).angles(T, S)
    assert np.all(h == 0.0) and np.isfinite(h).all()


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


def test_a_program_run_step_by_step_gives_the_whole_trees_angles_bit_for_bit():
    from snakebot.common.gp_config import GPConfig
    from snakebot.master.operators import ramped_half_and_half
    rng = np.random.default_rng(7)
    huge = const(1e200)
    lrf = terminal("lrf")
    # Errors at some steps only: overflow once time or the readings grow, division by a
    # reading of 0, and both branches free of the readings.
    crafted = [Genotype(call("add", call("mul", call("mul", terminal("time"), huge), const(
                   1e108)), lrf), call("cos", terminal("adf"))),  # overflows from t = 1.8
               Genotype(call("mul", call("mul", huge, lrf), huge), call("div", terminal(
                   "time"), lrf)),
               Genotype(call("sin", terminal("time")), call("mul", terminal("segment"), const(
                   2.0)))]
    programs = crafted + ramped_half_and_half(
        rng, GPConfig(sensing=True, init_max_depth=6), 120)
    times, segments = T, S
    readings = [np.zeros((1, 14)), *(rng.uniform(0, 1, (1, 14)) * (rng.random((1, 14)) < 0.5)
                                     for _ in range(len(times) - 1))]
    for program in programs:
        compiled = compile_genotype(program)
        stepped = compiled.stepped(times, segments)
        for step, reading in enumerate(readings):
            expected = compiled.angles(times[step:step + 1], segments, lrf=reading)
            got = stepped.angles(step, lrf=reading)
            assert all(_same_bits(g, e) for g, e in zip(got, expected, strict=True)), (
                program, step)
    # The first crafted one took the sanitised path at the late steps only.
    h = [compile_genotype(crafted[0]).angles(times[s:s + 1], segments, lrf=readings[s])[0]
         for s in range(len(times))]
    assert (h[1] != readings[1]).all() and (h[-1] == readings[-1]).all()
