"""A solid robot and honest gait measures, on real trials."""

from __future__ import annotations

import dataclasses
import itertools

import mujoco
import numpy as np
import pytest

from snakebot.common.gait import GAIT_CLASSES, GaitMeasures, classify
from snakebot.common.sim_config import SimConfig
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.gait import roll_turns
from tests.conftest import example


def test_only_neighbours_are_excluded_from_self_collision(models):
    snake = models.get(SimConfig())
    model = snake.model
    assert model.nexclude == 0 and model.npair == 0
    assert not model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT
    geoms = {i: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"geom{i}")
             for i in range(15)}
    for i, j in itertools.combinations(range(15), 2):
        a, b = geoms[i], geoms[j]
        compatible = (model.geom_contype[a] & model.geom_conaffinity[b]) or (
            model.geom_contype[b] & model.geom_conaffinity[a])
        body_a, body_b = model.geom_bodyid[a], model.geom_bodyid[b]
        parent_child = body_a == model.body_parentid[body_b] or body_b == model.body_parentid[
            body_a]
        assert bool(compatible)  # every pair may collide ...
        assert parent_child == (abs(i - j) == 1)  # ... and MuJoCo filters neighbours only


def test_the_coil_passes_through_itself_only_without_self_collision(models):
    # At the strength it evolved under (5 N m), the coil without self-collision is the old
    # wheel; with it, it cannot fold through itself, there or at the default strength.
    strong = SimConfig(torque_limit=5.0)
    ghost = evaluate_xml(example("coil"), dataclasses.replace(strong, self_collision=False),
                         models)
    solid = evaluate_xml(example("coil"), strong, models)
    assert ghost.gait.self_overlap > 0.8 and ghost.fitness > 280
    assert solid.gait.self_overlap < 0.05
    assert solid.fitness < 0.1 * evaluate_xml(example("sidewinder"), strong, models).fitness
    assert ghost.gait.gait == solid.gait.gait == "tumbling"  # curled: not a snake gait
    default = evaluate_xml(example("coil"), SimConfig(), models)
    sidewinder = evaluate_xml(example("sidewinder"), SimConfig(), models)
    assert sidewinder.fitness > 250 and default.fitness < 0.1 * sidewinder.fitness


def test_the_hand_written_sidewinder_sidewinds_and_the_caterpillar_does_not(models):
    sim = SimConfig()
    sidewinder = evaluate_xml(example("sidewinder"), sim, models).gait
    caterpillar = evaluate_xml(example("caterpillar"), sim, models).gait
    zero = evaluate_xml(example("zero"), sim, models).gait
    assert sidewinder.gait == "sidewinding" and sidewinder.sidewinding_index > 0.9
    assert sidewinder.roll_turns < 0.5 and sidewinder.airborne_share < 0.1
    assert caterpillar.gait == "undulation" and caterpillar.sidewinding_index < 0.3
    assert zero.gait == "still" and zero.power_w < 1e-3 and zero.cost_of_transport is None


def test_a_wheel_turns_and_a_tilting_segment_does_not():
    rows = 81
    angle = np.linspace(0, 4 * np.pi, rows)  # two turns about the y axis
    wheel = np.stack([np.cos(angle / 2), 0 * angle, np.sin(angle / 2), 0 * angle], -1)
    tilt = 0.4 * np.sin(np.linspace(0, 8 * np.pi, rows))  # back and forth
    rocking = np.stack([np.cos(tilt / 2), 0 * tilt, np.sin(tilt / 2), 0 * tilt], -1)
    direction = np.array([1.0, 0.0, 0.0])
    assert roll_turns(wheel[:, None, :], direction) == pytest.approx(2.0, abs=0.02)
    assert roll_turns(rocking[:, None, :], direction) < 0.01


def test_classes_follow_the_documented_order():
    # (body lengths, airborne, touching itself, turns, index, contacts at rest)
    assert classify(0.1, 0.5, 0.5, 5.0, 1.0, 0.5) == "still"
    assert classify(3.0, 0.2, 0.0, 0.0, 1.0, 0.5) == "tumbling"
    assert classify(3.0, 0.0, 0.3, 0.0, 1.0, 0.5) == "tumbling"  # knotted
    assert classify(3.0, 0.0, 0.0, 2.0, 1.0, 0.5) == "rolling"
    assert classify(3.0, 0.0, 0.0, 0.2, 0.8, 0.3) == "sidewinding"
    assert classify(3.0, 0.0, 0.0, 0.2, 0.8, 0.02) == "sliding"  # across, but skidding
    assert classify(3.0, 0.0, 0.0, 0.2, 0.3, 0.3) == "undulation"
    assert set(GAIT_CLASSES) == {"sidewinding", "sliding", "undulation", "rolling", "tumbling",
                                 "still"}


def test_a_compact_sidewinder_on_its_tracks_is_no_tumbler(models):
    # The 3 N m emergence run 5's best: a C/S-shaped body elongated in 6% of the windows
    # (the classifier before issue 51 called it tumbling), that touches nothing of itself
    # and lays separate tracks at rest (docs/experiments/gait-check/, #31).
    from tests.conftest import ROOT

    text = (ROOT / "docs" / "experiments" / "emergence" / "seed-5.xml").read_text()
    gait = evaluate_xml(text, SimConfig(), models).gait
    assert gait.elongated_share < 0.5 and gait.self_touch < 0.05
    assert gait.resting_share > 0.3 and gait.gait == "sidewinding"


def test_measures_round_trip_and_bad_ones_are_refused(models):
    measures = evaluate_xml(example("sidewinder"), SimConfig(duration=4.0), models).gait
    again = GaitMeasures.from_dict(measures.to_dict())
    assert again.gait == measures.gait
    assert again.sidewinding_index == pytest.approx(measures.sidewinding_index, rel=1e-5)
    assert again.resting_share == pytest.approx(measures.resting_share, rel=1e-5)
    earlier = {k: v for k, v in measures.to_dict().items()
               if k not in ("self_touch", "resting_share")}  # a record made before issue 51
    assert GaitMeasures.from_dict(earlier).resting_share is None
    for bad in ({**measures.to_dict(), "gait": "flying"},
                {**measures.to_dict(), "power_w": float("nan")},
                {k: v for k, v in measures.to_dict().items() if k != "elongation"}):
        with pytest.raises(ValueError):
            GaitMeasures.from_dict(bad)
    assert dataclasses.replace(measures, cost_of_transport=None).to_dict()[
        "cost_of_transport"] is None


@pytest.mark.parametrize("index, expected", [(1, "rolling"), (2, "tumbling"), (3, "tumbling")])
def test_recorded_evolved_programs_are_classed_as_they_move(models, index, expected):
    from tests.conftest import ROOT

    text = (ROOT / "docs" / "experiments" / "model-readings" /
            f"evolved-5nm-{index}.xml").read_text()
    gait = evaluate_xml(text, SimConfig(torque_limit=5.0), models).gait
    assert gait.gait == expected
    if expected == "tumbling":  # these fly: more than a tenth of the trial off the ground
        assert gait.airborne_share > 0.1
