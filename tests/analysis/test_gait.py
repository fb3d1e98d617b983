"""A recorded gait: the same trial, and the same measures, as its evaluation."""

from __future__ import annotations

from snakebot.analysis.gait import record_gait
from snakebot.common.genotype import parse
from snakebot.common.sim_config import SimConfig
from snakebot.worker.evaluate import evaluate_xml
from tests.conftest import example


def test_a_recorded_gait_carries_the_measures_its_evaluation_reports(models):
    sim = SimConfig(duration=8.0)
    recorded = record_gait(parse(example("sidewinder")), sim, models)
    scored = evaluate_xml(example("sidewinder"), sim, models)
    assert recorded.measures == scored.gait
    assert recorded.measures.gait == "sidewinding"
    assert recorded.segment_paths.shape == (201, 15, 3)
    assert recorded.contacts.any(axis=1).mean() > 0.9  # on the ground nearly all the time


def test_a_sensing_gait_is_recorded_in_closed_loop_exactly_as_it_was_scored(models):
    from snakebot.common.genotype import Genotype, Sensor, call, const, serialise, terminal

    wave = call("add", call("mul", call("mul", const(2.0), terminal("pi")), terminal("time")),
                call("mul", const(0.6), terminal("segment")))
    sensing = Genotype(call("add", call("mul", const(0.5), call("sin", wave)),
                            call("mul", terminal("lrf"), const(0.8))),
                       call("mul", const(0.3), call("cos", call("add", wave, terminal("adf")))),
                       Sensor(orientation=0.3, range=1.0, threshold=-1.0))
    blind = Genotype(sensing.horizontal.children[0], sensing.vertical)
    sim = SimConfig(env="corridor", duration=6.0)
    scored = evaluate_xml(serialise(sensing), sim, models)
    recorded = record_gait(sensing, sim, models)
    assert scored.ok and recorded.status is scored.status
    assert (recorded.com_path == scored.com_path).all()
    # The readings matter here: the open-loop twin ends somewhere else.
    open_loop = record_gait(blind, sim, models)
    assert abs(open_loop.com_path[-1] - recorded.com_path[-1]).max() > 0.01
