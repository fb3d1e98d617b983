"""A warp worker beside a CPU worker over real Zenoh: whole batches to the one, refusals to
the other, the referee's corrections counted (Warp's CPU device; ``make test-warp``)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.master.evaluators import InProcessEvaluator
from snakebot.master.verifying import VerifyingEvaluator
from tests.master.test_dispatch import SNAKEBOT, WAIT_S, documents, reference

pytestmark = pytest.mark.warp
pytest.importorskip("mujoco_warp")

SIM = SimConfig(duration=1.0)
SENSING = [Path("docs/experiments/bloat-transposition-paper/stage2/canonical-pbc/"
                f"seed-{seed}.best.xml").read_text() for seed in (12, 14)]
WARP = ("--set", 'worker.engine="warp"', "--set", "worker.worlds=32",
        "--set", 'worker.device="cpu"')


@pytest.fixture(scope="module", autouse=True)
def compiled_kernels():
    """Warp's kernels compiled (or loaded) once, before a worker process needs them: on a
    fresh machine the first compile takes about a minute, longer than a worker is waited for;
    the worker processes then load them from Warp's cache."""
    from snakebot.worker.warp_engine import WarpEngine

    WarpEngine(1, "cpu").warm(SIM)


def test_a_mixed_pool_sends_batches_to_warp_and_what_it_refuses_to_the_cpu(deployment):
    deployment.start_worker("warp", *WARP)
    deployment.start_worker("cpu")
    docs = [*documents(14), *SENSING]
    truth = reference(docs, SIM)
    with deployment.session() as session, \
            deployment.evaluator(session, SIM, accept_warp=True) as zenoh_evaluator, \
            InProcessEvaluator(SNAKEBOT, SIM) as own:
        assert zenoh_evaluator.wait_for_workers(2, WAIT_S)
        evaluator = VerifyingEvaluator(zenoh_evaluator, SIM,
                                       referee=lambda d, s: own.evaluate([d], s)[0])
        first = evaluator.evaluate(docs)  # the warp worker's first query: one job
        results = evaluator.evaluate(docs)  # now it has said its capacity: a batch
        stats = zenoh_evaluator.stats
        assert zenoh_evaluator.approximate("warp") and not zenoh_evaluator.approximate("cpu")
    for batch in (first, results):
        assert all(r.status is Status.OK for r in batch)
        # The sensing programs went to the CPU worker: exactly the CPU engine's fitness.
        assert [(r.status, r.fitness) for r in batch[-2:]] == truth[-2:]
        best = max(range(len(batch)), key=lambda i: batch[i].fitness)
        assert (batch[best].status, batch[best].fitness) in truth  # the best is a CPU trial
    assert stats.refused >= 2 and stats.per_worker.get("warp", 0) >= 10
    assert stats.quarantined == 0 and stats.refereed >= 1  # corrected: test_forgery.py


def test_a_master_of_a_cpu_run_refuses_a_warp_worker(deployment):
    deployment.start_worker("warp", *WARP)
    deployment.start_worker("cpu")
    docs = documents(6)
    with deployment.session() as session, deployment.evaluator(session, SIM) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        results = evaluator.evaluate(docs)
        assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)
        assert not evaluator.approximate("warp")
        assert set(evaluator.stats.per_worker) == {"cpu"}  # bit for bit: CPU trials only


def test_a_warp_run_finishes_with_the_referees_counts_in_its_log(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.run(
        [sys.executable, "-m", "snakebot", "evolve", "--config", "configs/quick.toml",
         "--population", "12", "--generations", "2", "--workers", "2", "--seed", "4",
         "--set", "sim.duration=1.0", "--set", 'run.engine="warp"',
         "--set", 'worker.device="cpu"', "--set", "worker.worlds=32", "--out", str(out)],
        capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    records = [json.loads(line) for line in (out / "log.jsonl").read_text().splitlines()]
    assert len(records) == 2
    for record in records:
        assert {"warp_results", "refused", "refereed", "corrected"} <= record.keys()
    assert sum(r["warp_results"] for r in records) >= 1
    assert sum(r["refereed"] for r in records) >= 1
    # The run's best is the CPU engine's fitness of its best program.
    summary = json.loads((out / "summary.json").read_text())
    best = (out / "best.xml").read_text()
    with InProcessEvaluator(SNAKEBOT, SIM) as own:
        assert own.evaluate([best])[0].fitness == summary["best"]["fitness"]
    assert (out / "worker-local-warp.log").exists() or any(out.rglob("worker-local-warp.log"))
