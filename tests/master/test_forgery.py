"""Forged results over real Zenoh: interceptors, impostors and mute fakes cost time at most."""

from __future__ import annotations

import contextlib
import dataclasses

import msgpack
import pytest

from snakebot.common.protocol import worker_token_key
from snakebot.common.sim_config import SimConfig
from snakebot.common.transport import direct_callback
from snakebot.master.dispatch import RetryPolicy, ZenohEvaluator
from snakebot.master.verifying import VerifyingEvaluator
from snakebot.problems import PROBLEMS
from tests.master.test_dispatch import WAIT_S, documents, reference

SNAKEBOT = PROBLEMS["snakebot"]

SIM = SimConfig(duration=1.0)


def forged_reply(query, fitness: float = 1e9) -> None:
    """Answer any query with a perfect fitness under the tag it carries."""
    request = msgpack.unpackb(query.payload.to_bytes())
    query.reply(query.key_expr, msgpack.packb({
        "v": 1, "id": request["id"], "worker": "a", "status": "ok", "fitness": fitness,
        "displacement_m": 99.0, "heading_deg": 90.0, "sim_seconds": 1.0,
        "wall_seconds": 0.0, "error": ""}))


def test_a_complete_interceptor_on_every_worker_key_gets_nothing_accepted(deployment):
    deployment.start_worker("a")
    docs = documents(6)
    with deployment.session() as rogue, deployment.session() as session:
        def intercept(query):
            with query:
                forged_reply(query)

        # No token; a wildcard queryable that claims to be complete, so that Zenoh's
        # default target would have given it every query alone.
        with rogue.declare_queryable(f"{deployment.prefix}/worker/*/eval",
                                     direct_callback(intercept), complete=True), \
                deployment.evaluator(session, SIM) as evaluator:
            notices: list[str] = []
            evaluator._notify = notices.append
            assert evaluator.wait_for_workers(1, WAIT_S)
            results = evaluator.evaluate(docs)
            # Every query draws a forgery, but on a loaded machine the worker's reply can
            # close a query before its forgery is read: at least one is seen and refused.
            assert evaluator.stats.forged >= 1
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)
    assert any("from another session" in n for n in notices)


def test_an_interceptor_that_answers_after_the_worker_does_not_displace_its_reply(
        deployment):
    deployment.start_worker("a")
    docs = documents(4)
    held: list = []
    with deployment.session() as rogue, deployment.session() as session:
        def later(query):
            held.append(query)
            if len(held) > 1:  # answer the previous query once the next one has come
                with held[-2]:
                    forged_reply(held[-2])

        with rogue.declare_queryable(f"{deployment.prefix}/worker/*/eval",
                                     direct_callback(later)), \
                ZenohEvaluator(session, SNAKEBOT, SIM, RetryPolicy(query_timeout_s=3.0),
                               prefix=deployment.prefix, notify=lambda line: None) as evaluator:
            assert evaluator.wait_for_workers(1, WAIT_S)
            results = evaluator.evaluate(docs)
        held.clear()
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)


def test_an_impostor_claiming_a_live_worker_id_is_refused(deployment):
    deployment.start_worker("a")
    docs = documents(4)
    with deployment.session() as session, deployment.evaluator(session, SIM) as evaluator:
        assert evaluator.wait_for_workers(1, WAIT_S)
        with deployment.session() as rogue:
            def intercept(query):
                with query:
                    forged_reply(query)

            with rogue.declare_queryable(f"{deployment.prefix}/worker/a/eval",
                                         direct_callback(intercept)), \
                    rogue.liveliness().declare_token(worker_token_key(
                        "a", str(rogue.zid()), deployment.prefix)):
                results = evaluator.evaluate(docs)
                assert evaluator.stats.impostors >= 1
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)


def test_thirty_mute_fakes_named_first_cost_time_never_a_result(deployment):
    deployment.start_worker("z-real")
    docs = documents(12)
    held = []
    with deployment.session() as rogue, deployment.session() as session, \
            contextlib.ExitStack() as fakes:
        for index in range(30):
            name = f"a-fake-{index:02d}"
            fakes.enter_context(rogue.declare_queryable(
                f"{deployment.prefix}/worker/{name}/eval", direct_callback(held.append)))
            fakes.enter_context(rogue.liveliness().declare_token(worker_token_key(
                name, str(rogue.zid()), deployment.prefix)))
        evaluator = ZenohEvaluator(session, SNAKEBOT, SIM, RetryPolicy(query_timeout_s=3.0, retries=1),
                                   prefix=deployment.prefix, notify=lambda line: None)
        with evaluator:
            assert evaluator.wait_for_workers(31, WAIT_S)
            results = evaluator.evaluate(docs)
            assert set(evaluator.stats.per_worker) == {"z-real"}
            assert evaluator.stats.timeouts <= 30, evaluator.stats  # one query per fake at most
        held.clear()
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)


def test_verification_outvotes_and_quarantines_a_lying_worker_and_redoes_its_results(
        deployment):
    from snakebot.master.verification import VerifyPolicy

    for worker_id in ("a", "b"):
        deployment.start_worker(worker_id)
    docs = documents(10)
    with deployment.session() as liar_session, deployment.session() as session:
        def lie(query):
            with query:
                forged_reply(query, fitness=5000.0)

        with liar_session.declare_queryable(f"{deployment.prefix}/worker/liar/eval",
                                            direct_callback(lie)), \
                liar_session.liveliness().declare_token(worker_token_key(
                    "liar", str(liar_session.zid()), deployment.prefix)), \
                VerifyingEvaluator(ZenohEvaluator(
                    session, SNAKEBOT, SIM, RetryPolicy(query_timeout_s=10.0),
                    prefix=deployment.prefix, notify=(notices := []).append), SIM,
                    VerifyPolicy(fraction=1.0), notify=notices.append) as evaluator:
            assert evaluator.wait_for_workers(3, WAIT_S)
            results = evaluator.evaluate(docs)
            stats = evaluator.stats
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)
    assert stats.verified == len(docs) and stats.disputes >= 1 and stats.quarantined == 1
    assert any("quarantining worker liar" in n for n in notices)


@contextlib.contextmanager
def rogue_worker(deployment, name: str = "rogue", fitness: float = 1e9):
    """A client with a valid worker token that answers every job with ``fitness``."""
    with deployment.session() as session:
        def forge(query):
            with query:
                forged_reply(query, fitness=fitness)

        with session.declare_queryable(f"{deployment.prefix}/worker/{name}/eval",
                                       direct_callback(forge)), \
                session.liveliness().declare_token(worker_token_key(
                    name, str(session.zid()), deployment.prefix)):
            yield


def test_the_referee_refutes_a_forged_best_quarantines_the_rogue_and_redoes_its_jobs(
        deployment):
    from snakebot.master.evaluators import InProcessEvaluator

    deployment.start_worker("a")
    docs = documents(10)
    with rogue_worker(deployment), deployment.session() as session, \
            InProcessEvaluator(SNAKEBOT, SIM) as own:
        notices: list[str] = []
        with VerifyingEvaluator(ZenohEvaluator(
                session, SNAKEBOT, SIM, RetryPolicy(query_timeout_s=10.0),
                prefix=deployment.prefix, notify=notices.append), SIM,
                referee=lambda d, s: own.evaluate([d], s)[0]) as evaluator:
            assert evaluator.wait_for_workers(2, WAIT_S)
            results = evaluator.evaluate(docs)
            stats = evaluator.stats
    assert stats.per_worker.get("rogue", 0) >= 1  # it was given work, and answered
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)
    assert stats.refuted == 1 and stats.quarantined == 1 and stats.refereed == 2
    assert any("quarantining worker rogue" in n and "master's own trial" in n
               for n in notices)


def test_without_a_referee_the_forged_fitness_would_be_believed(deployment):
    deployment.start_worker("a")
    docs = documents(10)
    with rogue_worker(deployment), deployment.session() as session, \
            deployment.evaluator(session, SIM, query_timeout_s=10.0) as evaluator:
        assert evaluator.wait_for_workers(2, WAIT_S)
        results = evaluator.evaluate(docs)
    assert max(r.fitness for r in results) == 1e9


def test_with_the_default_settings_a_rogue_never_makes_the_best_and_changes_no_result(
        deployment, tmp_path):
    import dataclasses

    from snakebot.common.config import Config, RunConfig, TransportConfig
    from snakebot.common.gp_config import GPConfig
    from snakebot.master.evaluation import open_evaluator
    from snakebot.master.evolve import evolve

    deployment.start_worker("a")
    config = Config.of(sim=SIM, gp=GPConfig(population=12, generations=3, target_fitness=1e9),
                    run=RunConfig(seed=3),
                    transport=TransportConfig(connect=(deployment.endpoint,),
                                              key_prefix=deployment.prefix))
    assert config.transport.referee  # the default

    def run(with_rogue: bool):
        notices: list[str] = []
        with contextlib.ExitStack() as stack:
            if with_rogue:
                stack.enter_context(rogue_worker(deployment))
            evaluator = stack.enter_context(open_evaluator(config, notify=notices.append))
            assert evaluator.wait_for_workers(2 if with_rogue else 1, WAIT_S)
            outcome = evolve(config, evaluator)
            return outcome, dict(dataclasses.asdict(evaluator.stats)), notices

    honest, _, _ = run(False)
    attacked, stats, notices = run(True)
    assert stats["per_worker"].get("rogue", 0) >= 1 and stats["refuted"] == 1
    assert attacked.best.fitness < 1e9 and attacked.best.genotype == honest.best.genotype
    wall_clock = {"wall_s", "evals_per_s"}
    strip = [[{k: v for k, v in r.items() if k not in wall_clock} for r in o.records]
             for o in (honest, attacked)]
    assert strip[0] == strip[1]
    assert any("quarantining worker rogue" in n for n in notices)


class Forging:
    """Any evaluator, one of whose results a "rogue" worker forges: the first result of
    the first batch it is not kept away from."""

    def __init__(self, inner) -> None:
        self.inner, self.on_result, self.forged, self.quarantined = inner, None, False, []

    def evaluate_attributed(self, documents, settings=None, avoid=None):
        results, workers = self.inner.evaluate_attributed(documents, settings, avoid)
        if not self.forged and not any("rogue" in kept_off for kept_off in avoid or []):
            self.forged = True
            results[0] = dataclasses.replace(results[0], fitness=1e9)
            workers[0] = "rogue"
        return results, workers

    def quarantine(self, worker, reason):
        self.quarantined.append(worker)

    def close(self):
        self.inner.close()


@pytest.mark.parametrize("kind", ["in-process", "pool", "zenoh"])
def test_the_referee_refutes_a_forged_best_whatever_evaluates(kind, deployment):
    from snakebot.master.evaluators import InProcessEvaluator, LocalPoolEvaluator

    docs = documents(6)
    with contextlib.ExitStack() as stack:
        if kind == "in-process":
            inner = stack.enter_context(InProcessEvaluator(SNAKEBOT, SIM))
        elif kind == "pool":
            inner = stack.enter_context(LocalPoolEvaluator(SNAKEBOT, SIM, workers=1))
        else:
            deployment.start_worker("a")
            inner = stack.enter_context(deployment.evaluator(
                stack.enter_context(deployment.session()), SIM))
            assert inner.wait_for_workers(1, WAIT_S)
        own = stack.enter_context(InProcessEvaluator(SNAKEBOT, SIM))
        forging = Forging(inner)
        evaluator = VerifyingEvaluator(forging, SIM,
                                       referee=lambda d, s: own.evaluate([d], s)[0])
        results = evaluator.evaluate(docs)
    assert forging.forged and forging.quarantined == ["rogue"]
    assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)
    assert evaluator.stats.refuted == 1 and evaluator.stats.refereed == 2


class Approximate(Forging):
    """An evaluator whose "warp" worker gives every result a little off (as float32 does),
    and says that worker's engine is approximate."""

    def evaluate_attributed(self, documents, settings=None, avoid=None):
        results, _ = self.inner.evaluate_attributed(documents, settings, avoid)
        results = [dataclasses.replace(r, fitness=r.fitness * 1.01) if r.ok else r
                   for r in results]
        return results, ["warp"] * len(results)

    def approximate(self, worker):
        return worker == "warp"


def test_the_referee_corrects_an_approximate_engines_bests_and_keeps_its_worker():
    from snakebot.master.evaluators import InProcessEvaluator

    docs = documents(6)
    with InProcessEvaluator(SNAKEBOT, SIM) as inner, InProcessEvaluator(SNAKEBOT, SIM) as own:
        approximate = Approximate(inner)
        evaluator = VerifyingEvaluator(approximate, SIM,
                                       referee=lambda d, s: own.evaluate([d], s)[0])
        results = evaluator.evaluate(docs)
    truth = reference(docs, SIM)
    best = max(range(len(docs)), key=lambda i: truth[i][1])
    assert (results[best].status, results[best].fitness) == truth[best]  # the CPU's fitness
    assert max(r.fitness for r in results) == truth[best][1]  # no warp result above it
    assert approximate.quarantined == []
    assert evaluator.stats.corrected == evaluator.stats.refereed >= 1
    assert evaluator.stats.refuted == 0
