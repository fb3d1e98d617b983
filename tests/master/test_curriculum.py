"""The rising pen as a curriculum: real trials' facts raise the walls between generations."""

from __future__ import annotations

import dataclasses

from snakebot.common.result import EvalResult, Status
from snakebot.common.sim_config import SimConfig
from snakebot.master.curriculum import RisingPen, curriculum_for
from snakebot.master.evaluators import InProcessEvaluator
from snakebot.problems import PROBLEMS
from tests.conftest import example

SNAKEBOT = PROBLEMS["snakebot"]


def test_only_the_pen_world_has_a_curriculum():
    assert isinstance(curriculum_for(SimConfig(env="pen")), RisingPen)
    assert curriculum_for(SimConfig()) is None
    assert curriculum_for(SimConfig(env="high-pen")) is None


def test_walls_rise_a_quarter_each_time_a_real_trial_gets_out_and_stop_when_none_does():
    pen, sim, log = RisingPen(), SimConfig(env="pen", pen_height_quarters=1), []
    with InProcessEvaluator(SNAKEBOT, sim) as evaluator:
        for _ in range(4):
            results = evaluator.evaluate([example("sidewinder"), example("zero")], sim)
            sim, fields = pen.advance(sim, results)
            log.append(fields)
    heights = [r["pen_height_quarters"] for r in log]
    cleared = [r["pen_cleared"] for r in log]
    assert heights[0] == 1 and cleared[0]  # the sidewinder gets over a quarter diameter
    assert all(b == a + int(c) for a, b, c in zip(heights, heights[1:], cleared, strict=False))
    assert not cleared[-1]  # and not over a whole diameter: the walls stop rising
    assert pen.summarise(log)["highest_wall_cleared_quarters"] == max(
        h for h, c in zip(heights, cleared, strict=True) if c)
    assert pen.restore(SimConfig(env="pen"), log).pen_height_quarters == sim.pen_height_quarters


def test_a_failed_trial_never_raises_the_walls():
    sim = SimConfig(env="pen", pen_height_quarters=3)
    failed = dataclasses.replace(EvalResult.failure(Status.UNSTABLE, "diverged"),
                                 facts={"left_pen": True})
    after, fields = RisingPen().advance(sim, [failed])
    assert after == sim and fields == {"pen_height_quarters": 3, "pen_cleared": False}
    assert RisingPen().summarise([fields]) == {"highest_wall_cleared_quarters": None}
    assert RisingPen().restore(sim, []) == sim
