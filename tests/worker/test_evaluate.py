"""Whole evaluations on the real simulator: the gaits, the failures as values."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from snakebot.common.config import load_config
from snakebot.common.genotype import Genotype, Node, const, serialise, terminal
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.worker.evaluate import evaluate_xml
from tests.common.test_genotype import BILLION_LAUGHS, XXE
from tests.conftest import ROOT, example

FUNCTIONS = {"add": 2, "sub": 2, "mul": 2, "div": 2, "sin": 1, "cos": 1}


def random_tree(rng: np.random.Generator, depth: int, adf: bool) -> Node:
    """A grown random expression (test helper, independent of the GP engine)."""
    leaves = ["time", "segment", "pi", "const"] + (["adf"] if adf else [])
    if depth <= 1 or rng.random() < 0.3:
        leaf = leaves[rng.integers(len(leaves))]
        return const(float(rng.uniform(0, 2))) if leaf == "const" else terminal(leaf)
    name = list(FUNCTIONS)[rng.integers(len(FUNCTIONS))]
    return Node(name, tuple(random_tree(rng, depth - 1, adf) for _ in range(FUNCTIONS[name])))


def test_zero_program_stays_put(sim, models):
    result = evaluate_xml(example("zero"), sim, models)
    assert result.status is Status.OK
    assert result.fitness < 2.0
    assert result.displacement_m < 0.06


def test_hand_written_sidewinder_moves_sideways_and_far_beyond_random_programs(sim, models):
    side = evaluate_xml(example("sidewinder"), sim, models)
    assert side.status is Status.OK
    assert 60.0 <= side.heading_deg <= 120.0
    assert side.fitness > 200.0
    rng = np.random.default_rng(7)
    randoms = []
    for _ in range(6):
        g = Genotype(random_tree(rng, 5, adf=False), random_tree(rng, 5, adf=True))
        r = evaluate_xml(serialise(g), sim, models)
        randoms.append(r.fitness if r.ok else 0.0)
    assert side.fitness > 3.0 * float(np.median(randoms))
    assert side.fitness > max(randoms)


def test_result_carries_the_whole_centre_of_mass_path(sim, models):
    result = evaluate_xml(example("sidewinder"), sim, models)
    assert result.com_path.shape == (401, 3)
    assert np.isfinite(result.com_path).all()
    travelled = np.linalg.norm(result.com_path[-1, :2] - result.com_path[0, :2])
    assert travelled == pytest.approx(result.displacement_m)
    assert result.sim_seconds == pytest.approx(16.0)


def test_same_genotype_gives_the_same_result_twice(short_sim, models):
    a = evaluate_xml(example("paper-fig4"), short_sim, models)
    b = evaluate_xml(example("paper-fig4"), short_sim, models)
    assert a.fitness == b.fitness and np.array_equal(a.com_path, b.com_path)


def test_forward_only_fitness_counts_only_head_direction(sim, models):
    side_any = evaluate_xml(example("sidewinder"), sim, models)
    side_fwd = evaluate_xml(example("sidewinder"), dataclasses.replace(sim, forward_only=True),
                            models)
    assert side_fwd.fitness < 0.2 * side_any.fitness
    assert side_fwd.displacement_m == pytest.approx(side_any.displacement_m)


def test_diverging_model_is_reported_unstable_not_raised(models):
    violent = SimConfig(timestep=0.04, integrator="Euler", armature=0.0, damping=0.0,
                        kp=5000.0, torque_limit=10000.0, duration=2.0)
    result = evaluate_xml(example("sidewinder"), violent, models)
    assert result.status is Status.UNSTABLE
    assert result.fitness == 0.0
    assert "diverged" in result.error or "non-finite" in result.error


def test_wall_clock_limit_stops_the_trial_as_timeout(sim, models):
    result = evaluate_xml(example("sidewinder"), sim, models, wall_limit_s=0.0)
    assert result.status is Status.TIMEOUT
    assert result.sim_seconds < sim.duration


@pytest.mark.parametrize("text", [XXE, BILLION_LAUGHS, "<genotype", "<genotype version='1'/>",
                                  b"\xff\xfe\x00"], ids=["xxe", "laughs", "truncated", "empty",
                                                         "bytes"])
def test_invalid_documents_give_an_invalid_genotype_result(text, short_sim, models):
    result = evaluate_xml(text, short_sim, models)
    assert result.status is Status.INVALID_GENOTYPE
    assert result.error and result.fitness == 0.0 and result.com_path is None


def test_the_calibrated_robot_puts_fig4_at_the_papers_line_and_keeps_the_sidewinder(models):
    # configs/paper.toml was calibrated on the paper's Fig. 4 program, a best-of-run of runs
    # that stopped at fitness 100 (docs/experiments/calibration.md): 100 to 120 here.
    paper = load_config(ROOT / "configs" / "paper.toml").sim
    fig4 = evaluate_xml(example("paper-fig4"), paper, models)
    sidewinder = evaluate_xml(example("sidewinder"), paper, models)
    assert fig4.ok and 100 <= fig4.fitness <= 120 and fig4.gait.gait == "sidewinding"
    assert sidewinder.ok and sidewinder.gait.gait == "sidewinding"
    # ... where the 3 N m robot is too fast for the paper's line.
    assert evaluate_xml(example("paper-fig4"), SimConfig(), models).fitness > 150
