"""The batch engine on Warp's CPU device: a batch of worlds against the CPU engine's trials.

Marked ``warp``: ``make test-warp`` installs the extra and runs them (the first run compiles
Warp's kernels, about a minute, then cached).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import msgpack
import numpy as np
import pytest

from snakebot.common.genotype import GenotypeLimits, parse, serialise
from snakebot.common.gp_config import GPConfig
from snakebot.common.hexapod_config import HexapodConfig
from snakebot.common.protocol import GROUP_VERSION, decode_replies, encode_batch_request
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.master.operators import ramped_half_and_half
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache
from snakebot.worker.service import reply_payloads
from snakebot.worker.side import WorkerModels
from tests.conftest import example

pytestmark = pytest.mark.warp
warp_engine = pytest.importorskip("snakebot.worker.warp_engine")
pytest.importorskip("mujoco_warp")

SIM = SimConfig(duration=1.0)  # 25 control steps: the trials stay close in float32
# The bound a short trial's fitness keeps to (the benchmark measures whole trials).
RELATIVE = 0.02
SENSING = "docs/experiments/bloat-transposition-paper/stage2/canonical-pbc/seed-12.best.xml"


@pytest.fixture(scope="module")
def engine():
    return warp_engine.WarpEngine(capacity=16, device="cpu")


def programs(count: int) -> list:
    population = ramped_half_and_half(np.random.default_rng(5), GPConfig(), count - 2)
    return [parse(example("sidewinder")), parse(example("paper-fig4")), *population]


def test_a_batch_gives_each_world_the_cpu_engines_result_within_the_bound(engine):
    genotypes = programs(8)
    models = ModelCache()
    batch = engine.evaluate(genotypes, SIM, models)
    cpu = [evaluate_genotype(g, SIM, models) for g in genotypes]
    assert [r.status for r in batch] == [r.status for r in cpu]
    for warp, own in zip(batch, cpu, strict=True):
        assert warp.fitness == pytest.approx(own.fitness, rel=RELATIVE, abs=0.05)
        assert warp.gait is not None and own.gait is not None
        assert warp.gait.gait == own.gait.gait  # every gait measure is there to class it
        assert warp.com_path.shape == own.com_path.shape
    assert len({round(r.fitness, 6) for r in batch}) == len(batch)  # worlds are their own


def test_a_world_alone_and_in_a_batch_gives_the_same_trial(engine):
    genotypes = programs(4)
    models = ModelCache()
    alone = engine.evaluate(genotypes[1:2], SIM, models)[0]
    together = engine.evaluate(genotypes, SIM, models)[1]
    assert together.fitness == pytest.approx(alone.fitness, rel=1e-4, abs=1e-4)


def test_a_step_replayed_as_a_captured_graph_gives_the_launched_steps_trial(engine):
    genotypes = programs(4)
    models = ModelCache()
    assert engine.graphs  # the default, on Warp's CPU device too
    replayed = engine.evaluate(genotypes, SIM, models)
    launched = warp_engine.WarpEngine(capacity=16, device="cpu", graphs=False)
    assert not launched.graphs
    stepped = launched.evaluate(genotypes, SIM, models)
    for graph, kernels in zip(replayed, stepped, strict=True):
        assert graph.ok and kernels.ok
        np.testing.assert_array_equal(graph.com_path, kernels.com_path)


def test_what_it_does_not_simulate_as_the_cpu_engine_does_is_refused_with_the_reason(engine):
    models = ModelCache()
    sensing = parse(Path(SENSING).read_text())
    assert sensing.uses_sensor
    (refused,) = engine.evaluate([sensing], SIM, models)
    assert refused.status is Status.REFUSED and "range finders" in refused.error
    (world,) = engine.evaluate(programs(2)[:1], dataclasses.replace(SIM, env="terrain"),
                              models)
    assert world.status is Status.REFUSED and "terrain" in world.error
    over = engine.evaluate(programs(2)[:1] * 17, SIM, models)
    assert {r.status for r in over} == {Status.REFUSED} and "16 worlds" in over[0].error
    (hexapod,) = engine.evaluate_documents([example("sidewinder")], HexapodConfig(), models)
    assert hexapod.status is Status.REFUSED and "Snakebot" in hexapod.error


def test_a_batch_of_documents_never_raises_and_answers_each_in_order(engine):
    texts = [example("sidewinder"), "<not xml", "<genotype><unknown/></genotype>",
             serialise(programs(3)[2])]
    results = engine.evaluate_documents(texts, SIM, ModelCache())
    assert [r.status for r in results] == [Status.OK, Status.INVALID_GENOTYPE,
                                           Status.INVALID_GENOTYPE, Status.OK]


def test_a_batch_past_its_wall_limit_stops_as_timeouts(engine):
    (result,) = engine.evaluate_documents([example("sidewinder")], SIM, ModelCache(),
                                          wall_limit_s=1e-9)
    assert result.status is Status.TIMEOUT


def test_a_warp_worker_answers_a_batch_in_one_grouped_reply_naming_engine_and_capacity(engine):
    texts = [example("sidewinder"), serialise(programs(3)[2])]
    payload = encode_batch_request([("m:1:0:0", texts[0]), ("m:1:1:0", texts[1])],
                                   SIM.to_map(), version=GROUP_VERSION)
    (reply,) = list(reply_payloads(payload, "w", WorkerModels(), GenotypeLimits(), 30.0,
                                   batch_engine=engine))
    replies = decode_replies(reply)
    assert [r.id for r in replies] == ["m:1:0:0", "m:1:1:0"]
    assert all(r.result.status is Status.OK for r in replies)
    assert replies[0].engine == engine.name and replies[0].engine.startswith("mujoco-warp ")
    assert replies[0].capacity == 16
    assert msgpack.unpackb(reply)["capacity"] == 16


def test_the_engine_refuses_to_start_beside_another_mujoco_and_says_why():
    assert warp_engine.unavailable() == ""  # this install: the extra's MuJoCo
    reason = warp_engine.unavailable(mujoco_version="4.2.0")
    assert "MuJoCo 4.0.x" in reason and "4.2.0" in reason and ".[warp]" in reason
    with pytest.raises(warp_engine.WarpUnavailable, match="no device"):
        warp_engine.WarpEngine(4, "cuda:7")
