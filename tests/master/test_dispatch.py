"""The Zenoh dispatcher with real router and worker processes over loopback."""

from __future__ import annotations

import contextlib
import os
import signal
import threading

import msgpack
import numpy as np
import pytest

from snakebot.common.genotype import serialise
from snakebot.common.gp_config import GPConfig
from snakebot.common.protocol import (
    GROUP_VERSION,
    decode_requests,
    encode_grouped_reply,
    encode_reply,
    worker_eval_key,
    worker_token_key,
)
from snakebot.common.result import EvalResult, Status
from snakebot.common.sim_config import SimConfig
from snakebot.common.transport import direct_callback
from snakebot.master.evaluators import InProcessEvaluator
from snakebot.master.operators import ramped_half_and_half
from snakebot.problems import PROBLEMS
from tests.conftest import example

SNAKEBOT = PROBLEMS["snakebot"]

SIM = SimConfig(duration=2.0)
WAIT_S = 60.0


def documents(count: int, seed: int = 11) -> list[str]:
    population = ramped_half_and_half(np.random.default_rng(seed), GPConfig(), count - 1)
    return [example("sidewinder"), *(serialise(g) for g in population)]


def reference(docs: list[str], sim: SimConfig = SIM):
    with InProcessEvaluator(SNAKEBOT, sim) as local:
        return [(r.status, r.fitness) for r in local.evaluate(docs)]


def test_generation_on_two_workers_equals_the_in_process_evaluator(deployment):
    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs = documents(16)
    with deployment.session() as session, deployment.evaluator(session, SIM) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        results = evaluator.evaluate(docs)
        assert [(r.status, r.fitness) for r in results] == reference(docs)
        assert set(evaluator.stats.per_worker) == {"a", "b"}  # both took work
        assert evaluator.stats.resubmitted == 0  # none when nothing fails


def test_worker_killed_mid_generation_costs_a_resubmission_not_a_result(deployment):
    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs = documents(14)
    sim = SimConfig(duration=4.0)
    with deployment.session() as session, deployment.evaluator(session, sim) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        killed = []

        def kill_the_other(index, result, worker):
            if len(evaluator.stats.per_worker) and not killed and sum(
                    evaluator.stats.per_worker.values()) == 3:
                victim = "b" if worker == "a" else "a"
                os.kill(deployment.workers[victim].pid, signal.SIGKILL)
                killed.append(victim)

        evaluator.on_result = kill_the_other
        results = evaluator.evaluate(docs)
    assert killed
    assert len(results) == len(docs)  # exactly one result per genotype
    assert [(r.status, r.fitness) for r in results] == reference(docs, sim)


def test_hung_worker_times_out_and_its_job_is_redone_elsewhere(deployment):
    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs = documents(10)
    with deployment.session() as session, \
            deployment.evaluator(session, SIM, query_timeout_s=2.0) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        # Hung but still live (its lease has not expired): it is sent a job and never answers.
        os.kill(deployment.workers["b"].pid, signal.SIGSTOP)
        try:
            results = evaluator.evaluate(docs)
        finally:
            os.kill(deployment.workers["b"].pid, signal.SIGCONT)
        assert evaluator.stats.timeouts >= 1 and evaluator.stats.resubmitted >= 1
        assert evaluator.stats.per_worker == {"a": len(docs)}
    assert [(r.status, r.fitness) for r in results] == reference(docs)


def test_a_job_that_keeps_failing_is_retried_a_bounded_number_of_times_then_scored_worst(
        deployment):
    deployment.start_worker("a")
    with deployment.session() as session, \
            deployment.evaluator(session, SIM, query_timeout_s=1.5, retries=1) as evaluator:
        assert evaluator.wait_for_workers(1, WAIT_S)
        os.kill(deployment.workers["a"].pid, signal.SIGSTOP)
        try:
            (result,) = evaluator.evaluate([example("zero")])
        finally:
            os.kill(deployment.workers["a"].pid, signal.SIGCONT)
        assert result.status is Status.TIMEOUT and "2 attempts" in result.error
        assert evaluator.stats.sent == 2


def test_a_worker_started_late_joins_and_receives_work(deployment):
    deployment.start_worker("early")
    docs = documents(8)
    with deployment.session() as session, deployment.evaluator(session, SIM) as evaluator:
        assert evaluator.wait_for_workers(1, WAIT_S)
        evaluator.evaluate(docs)
        assert set(evaluator.stats.per_worker) == {"early"}
        deployment.start_worker("late")
        assert evaluator.wait_for_workers(2, WAIT_S)
        results = evaluator.evaluate(docs)
        assert evaluator.stats.per_worker.get("late", 0) > 0
    assert [(r.status, r.fitness) for r in results] == reference(docs)


def test_the_run_carries_on_when_the_router_is_killed_and_restarted(deployment):
    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs = documents(12)
    with deployment.session() as session, deployment.evaluator(session, SIM) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        first = evaluator.evaluate(docs)
        restarted = []

        def restart_router(index, result, worker):
            if not restarted:
                deployment.router.kill()
                deployment.router.wait()
                deployment.start_router()
                restarted.append(True)

        evaluator.on_result = restart_router
        second = evaluator.evaluate(docs)
        assert restarted
        evaluator.on_result = None
        third = evaluator.evaluate(docs)  # and the one after that, with workers back
    expected = reference(docs)
    for results in (first, second, third):
        assert [(r.status, r.fitness) for r in results] == expected


@pytest.mark.parametrize("workers", [1, 2])
def test_same_results_whatever_the_number_of_workers(deployment, workers):
    for i in range(workers):
        deployment.start_worker(f"w{i}")
    docs = documents(9, seed=3)
    with deployment.session() as session, deployment.evaluator(session, SIM) as evaluator:
        assert evaluator.wait_for_workers(workers, WAIT_S)
        assert [(r.status, r.fitness) for r in evaluator.evaluate(docs)] == reference(docs)


@contextlib.contextmanager
def hand_made_worker(session, prefix: str, name: str, answer):
    """A worker written by hand in the test's session: its queryable and token."""
    with session.declare_queryable(worker_eval_key(name, prefix), direct_callback(answer)), \
            session.liveliness().declare_token(worker_token_key(name, str(session.zid()),
                                                                prefix)):
        yield


def hand_made_reply(version: int, reply_id: str, worker: str, **more) -> bytes:
    """An ok reply written by hand (as another version's worker would send it), without
    the ``versions`` field (unless ``more`` gives it)."""
    return msgpack.packb({"v": version, "id": reply_id, "status": "ok", "fitness": 1.0,
                          "displacement_m": 0.0, "heading_deg": 0.0, "sim_seconds": 0.0,
                          "wall_seconds": 0.0001, "worker": worker, "error": "", **more})


def refused_beside_a_good_worker(deployment, name: str, answer) -> list[str]:
    """Evaluate 6 documents on a real worker and the hand-made worker ``name`` (answering
    with ``answer``); check that ``name`` did none of them and that all came out as on one
    worker alone, and return the evaluator's notices."""
    deployment.start_worker("good")
    notices: list[str] = []
    docs = documents(6)
    with deployment.session() as session, \
            hand_made_worker(session, deployment.prefix, name, answer), \
            deployment.evaluator(session, SIM) as evaluator:
        evaluator._notify = notices.append
        assert evaluator.wait_for_workers(2, WAIT_S)
        results = evaluator.evaluate(docs)
        assert name not in evaluator.stats.per_worker
    assert [(r.status, r.fitness) for r in results] == reference(docs)
    return notices


def test_a_worker_speaking_another_protocol_version_is_refused_and_its_jobs_redone(
        deployment):
    def answer(query):  # a worker of a future version: it answers every query with v = 9
        with query:
            query.reply(query.key_expr, hand_made_reply(9, "?", "future"))

    notices = refused_beside_a_good_worker(deployment, "future", answer)
    assert any("refusing worker future" in n and "version 9" in n for n in notices)


def test_a_worker_on_another_simulator_is_refused_and_its_jobs_redone(deployment):
    def answer(query):  # our protocol on another MuJoCo release: its trials would differ
        with query:
            request = decode_requests(query.payload.to_bytes())[1][0]
            query.reply(query.key_expr, hand_made_reply(1, request.id, "elsewhere",
                                                        engine="mujoco 0.0.1"))

    notices = refused_beside_a_good_worker(deployment, "elsewhere", answer)
    assert any("refusing worker elsewhere" in n and "mujoco 0.0.1" in n for n in notices)


TINY = SimConfig(duration=0.04)  # evaluations of a few milliseconds: batches pay


def test_short_evaluations_travel_in_batches_with_the_same_results(deployment):
    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs = documents(400)
    with deployment.session() as session, deployment.evaluator(session, TINY) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        for _ in range(2):  # the first generation measures, the second batches
            results = evaluator.evaluate(docs)
            assert [(r.status, r.fitness) for r in results] == reference(docs, TINY)
        assert evaluator.stats.sent < 2 * len(docs) - 100  # several jobs per query
        assert evaluator.stats.ignored == 0 and evaluator.stats.resubmitted == 0


def test_a_worker_of_protocol_version_1_only_gets_single_requests(deployment):
    deployment.start_worker("new")
    received: list[int] = []
    docs = documents(300)
    with deployment.session() as session:
        # An older worker: it reads version-1 requests only and does not say "versions".
        def answer(query):
            with query:
                data = msgpack.unpackb(query.payload.to_bytes())
                received.append(data["v"])
                query.reply(query.key_expr, hand_made_reply(1, data.get("id", ""), "old"))

        with hand_made_worker(session, deployment.prefix, "old", answer), \
                deployment.evaluator(session, TINY) as evaluator:
            assert evaluator.wait_for_workers(2, WAIT_S)
            for _ in range(2):
                results = evaluator.evaluate(docs)
                assert all(r.status is Status.OK for r in results)
            assert evaluator.stats.per_worker.get("old", 0) == len(received) > 0
    assert set(received) == {1}  # never a batch


def versioned_answerer(name: str, versions: tuple[int, ...], received: list[int]):
    """A hand-made worker serving request ``versions`` (a grouped reply to a version-3
    batch, else a reply per job), recording the version of every request it gets."""
    # No evaluation time at all: the round trip is then never small beside the evaluations,
    # so the second generation batches on any machine (0.1 ms fake evaluations batched only
    # where the measured overhead passed 5 us, which a fast machine's loopback may not).
    ok = EvalResult(status=Status.OK, fitness=1.0, wall_seconds=0.0)

    def answer(query):
        with query:
            version, jobs = decode_requests(query.payload.to_bytes())
            received.append(version)
            if version == GROUP_VERSION:
                query.reply(query.key_expr,
                            encode_grouped_reply([(job.id, ok) for job in jobs], name))
                return
            for job in jobs:
                query.reply(query.key_expr, encode_reply(job.id, ok, name, version, versions))
    return answer


def test_grouped_batches_go_only_to_workers_that_serve_version_3(deployment):
    received: dict[str, list[int]] = {"two": [], "three": []}
    docs = documents(300)
    with deployment.session() as session, \
            hand_made_worker(session, deployment.prefix, "two",
                             versioned_answerer("two", (1, 2), received["two"])), \
            hand_made_worker(session, deployment.prefix, "three",
                             versioned_answerer("three", (1, 2, 3), received["three"])), \
            deployment.evaluator(session, TINY) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        for _ in range(2):  # the first generation measures, the second batches
            results = evaluator.evaluate(docs)
            assert all(r.status is Status.OK and r.fitness == 1.0 for r in results)
        assert evaluator.stats.ignored == 0 and evaluator.stats.resubmitted == 0
        assert sum(evaluator.stats.per_worker.values()) == 2 * len(docs)
    assert set(received["two"]) == {1, 2} and set(received["three"]) == {1, 3}


def test_two_masters_share_the_same_workers_and_both_get_their_results(deployment):
    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs_one, docs_two = documents(12, seed=1), documents(12, seed=2)
    outcomes: dict[str, list] = {}
    with deployment.session() as session_one, deployment.session() as session_two, \
            deployment.evaluator(session_one, SIM, name="one") as one, \
            deployment.evaluator(session_two, SIM, name="two") as two:
        assert one.wait_for_workers(2, WAIT_S) and two.wait_for_workers(2, WAIT_S)
        thread = threading.Thread(target=lambda: outcomes.update(two=two.evaluate(docs_two)))
        thread.start()
        outcomes["one"] = one.evaluate(docs_one)
        thread.join()
        # Each master held at most one query per worker, so both used both workers.
        assert set(one.stats.per_worker) == set(two.stats.per_worker) == {"a", "b"}
    assert [(r.status, r.fitness) for r in outcomes["one"]] == reference(docs_one)
    assert [(r.status, r.fitness) for r in outcomes["two"]] == reference(docs_two)
