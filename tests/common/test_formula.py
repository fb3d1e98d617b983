"""``snakebot show`` formulas: simplified, and evaluating to the same angles as the XML."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from snakebot.common.compiler import compile_genotype
from snakebot.common.formula import evaluate_text, formulas, simplify, to_text
from snakebot.common.genotype import Genotype, call, const, parse, size, terminal
from snakebot.common.gp_config import GPConfig
from snakebot.master.operators import ramped_half_and_half
from tests.conftest import EXAMPLES, example

T = np.linspace(0, 16, 33).reshape(-1, 1)
S = np.arange(14, dtype=float).reshape(1, -1)


def assert_formulas_match(genotype: Genotype, digits: int, rtol: float) -> None:
    h, v = compile_genotype(genotype).angles(T, S)
    text_h, text_v = formulas(genotype, digits)
    got_h = np.broadcast_to(evaluate_text(text_h, T, S), h.shape)
    got_v = np.broadcast_to(evaluate_text(text_v, T, S, adf=h), v.shape)
    np.testing.assert_allclose(got_h, h, rtol=rtol, atol=rtol)
    np.testing.assert_allclose(got_v, v, rtol=rtol, atol=rtol)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.xml")), ids=lambda p: p.stem)
def test_example_formulas_evaluate_to_the_xml_angles(path):
    assert_formulas_match(parse(path.read_text()), digits=17, rtol=1e-12)
    assert_formulas_match(parse(path.read_text()), digits=6, rtol=1e-4)


def test_random_programs_formulas_evaluate_to_the_same_angles():
    population = ramped_half_and_half(np.random.default_rng(8), GPConfig(), 150)
    for genotype in population:
        assert_formulas_match(genotype, digits=17, rtol=1e-9)
        assert size(simplify(genotype.horizontal)) <= size(genotype.horizontal)


def test_the_paper_program_prints_like_its_figure_4():
    gen_h, gen_v = formulas(parse(example("paper-fig4")))
    assert gen_h == "sin((-0.989358) * (i - t) + 3 * t) / (-0.989358)"
    assert gen_v == "sin(ADF)"


def test_identities_and_constants_are_simplified():
    t, i = terminal("time"), terminal("segment")
    cases = {
        call("add", t, const(0.0)): "t",
        call("mul", const(1.0), i): "i",
        call("mul", call("sin", t), const(0.0)): "0",
        call("sub", call("cos", t), call("cos", t)): "0",
        call("div", i, i): "1",
        call("div", t, const(1.0)): "t",
        call("add", const(2.0), call("mul", const(3.0), const(4.0))): "14",
        call("div", const(1.0), const(0.0)): "1",  # protected
        call("sub", t, call("sub", i, t)): "t - (i - t)",
    }
    for tree, text in cases.items():
        assert to_text(simplify(tree)) == text


def test_formula_reader_refuses_anything_but_the_grammar():
    for text in ("__import__('os').system('true')", "t ** 2", "open('x')", "[t]"):
        with pytest.raises(ValueError, match="grammar"):
            evaluate_text(text, T, S)


def test_show_command_prints_both_formulas_and_refuses_bad_files(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "snakebot", "show",
                           str(EXAMPLES / "sidewinder.xml")], capture_output=True, text=True)
    assert proc.returncode == 0
    assert "GenV = 0.5 * sin(6.28319 * t + 0.6 * i)" in proc.stdout and "GenH =" in proc.stdout
    bad = tmp_path / "bad.xml"
    bad.write_text("<genotype/>")
    proc = subprocess.run([sys.executable, "-m", "snakebot", "show", str(bad)],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
