"""The dispatcher's bookkeeping driven by hand: events in, queries out, no router."""

from __future__ import annotations

import numpy as np
import pytest

from snakebot.common.result import EvalResult, Status
from snakebot.master.dispatch_core import MAX_BATCH, MIN_MEASURES, DispatchCore, RetryPolicy

POLICY = RetryPolicy(query_timeout_s=5.0, retries=2, first_backoff_s=1.0, max_backoff_s=4.0)


def ok(fitness: float) -> EvalResult:
    return EvalResult(status=Status.OK, fitness=fitness)


def core_with(*workers: str, policy: RetryPolicy = POLICY) -> tuple[DispatchCore, list[str]]:
    notices: list[str] = []
    core = DispatchCore(policy, "m", notify=notices.append)
    for worker in workers:
        core.worker_up(worker)
    return core, notices


def test_each_live_worker_holds_one_query_and_a_reply_frees_it_at_once():
    core, _ = core_with("a", "b", "c")
    core.start_batch(10)
    first = core.queries(0.0)
    assert sorted(q.worker for q in first) == ["a", "b", "c"]
    assert [q.index for q in first] == [0, 1, 2]
    assert core.queries(0.1) == []  # no credit left
    done = core.reply(first[1].tag, first[1].tag, ok(7.0))
    assert (done.index, done.result.fitness, done.worker) == (1, 7.0, first[1].worker)
    (next_query,) = core.queries(0.2)
    assert next_query.worker == first[1].worker and next_query.index == 3
    assert core.ended(first[1].tag, 0.3) == []  # the end after a reply changes nothing
    assert core.stats.ignored == 0  # ... and is expected, not an ignored event
    assert core.ended(first[1].tag, 0.4) == []  # a second end of it is foreign
    assert core.stats.ignored == 1


def test_the_longest_idle_worker_gets_the_next_job():
    core, _ = core_with("a", "b", "c")
    core.start_batch(4)
    queries = {q.worker: q for q in core.queries(0.0)}
    for worker in ("c", "a", "b"):  # they come back in this order
        core.reply(queries[worker].tag, queries[worker].tag, ok(1.0))
    (fourth,) = core.queries(1.0)
    assert fourth.worker == "c"


def test_a_lost_query_is_resubmitted_first_and_its_worker_rests_with_doubling_backoff():
    core, _ = core_with("a", "b")
    core.start_batch(5)
    qa, qb = core.queries(0.0)
    assert core.ended(qa.tag, 0.5) == []  # "a" died: ended without a reply, not a timeout
    assert core.queries(0.6) == []  # "b" is busy, "a" rests until 1.5
    core.reply(qb.tag, qb.tag, ok(1.0))
    (retry,) = core.queries(0.7)
    assert (retry.worker, retry.index) == ("b", qa.index)  # the lost job goes first
    assert retry.tag.endswith(":1")  # its attempt 1
    assert core.queries(1.4) == []
    (woken,) = core.queries(1.6)
    assert (woken.worker, woken.index) == ("a", 2)
    core.ended(woken.tag, 1.7)  # lost again in a row: a rest of 2 s
    assert core.wait_time(1.7, 10.0) == pytest.approx(2.0)
    assert POLICY.rest_after_loss(2.0) == 4.0 and POLICY.rest_after_loss(4.0) == 4.0


def test_a_re_declared_token_ends_the_rest_at_once():
    core, _ = core_with("a")
    core.start_batch(2)
    (q,) = core.queries(0.0)
    core.ended(q.tag, 0.1)
    assert core.queries(0.2) == []
    core.worker_up("a")  # the router came back and the worker declared its token again
    (again,) = core.queries(0.3)
    assert again.worker == "a"


def test_timeouts_are_told_by_the_time_a_query_ran_not_by_error_text():
    core, notices = core_with("a", policy=RetryPolicy(query_timeout_s=5.0, retries=1))
    core.start_batch(1)
    (q,) = core.queries(0.0)
    core.bad_reply(q.tag, "something that does not say t-i-m-e-o-u-t")
    assert core.ended(q.tag, 5.0) == []  # ran the whole timeout: a timeout, retried
    assert core.stats.timeouts == 1 and any("did not answer in 5 s" in n for n in notices)
    assert core.queries(9.9) == []  # a timed-out worker rests for one timeout
    (second,) = core.queries(10.0)
    (failure,) = core.ended(second.tag, 15.0)
    assert failure.result.status is Status.TIMEOUT
    assert "2 attempts" in failure.result.error and failure.worker == ""
    assert core.done and [r.status for r in core.results()] == [Status.TIMEOUT]


def test_a_job_lost_without_timeouts_scores_error_with_the_last_reason():
    core, _ = core_with("a", "b", policy=RetryPolicy(query_timeout_s=5.0, retries=0))
    core.start_batch(1)
    (q,) = core.queries(0.0)
    core.bad_reply(q.tag, "error reply from the router")
    assert core.ended(q.tag, 0.2) == []  # "b" has not failed it yet: it gets it
    (again,) = core.queries(0.3)
    assert again.worker != q.worker
    core.bad_reply(again.tag, "error reply from the router")
    (failure,) = core.ended(again.tag, 0.4)
    assert failure.result.status is Status.ERROR
    assert "2 attempts" in failure.result.error
    assert "error reply from the router" in failure.result.error


def test_a_job_is_given_up_only_when_every_live_worker_has_failed_it():
    core, _ = core_with("a", "b", "c", policy=RetryPolicy(query_timeout_s=5.0, retries=0))
    core.start_batch(1)
    tried = []
    now = 0.0
    while True:
        (q,) = core.queries(now)
        tried.append(q.worker)
        now += 0.1
        failures = core.ended(q.tag, now)
        if failures:
            (failure,) = failures
            break
        now += 20.0  # past every rest
    assert sorted(tried) == ["a", "b", "c"]  # each tried once, never the same twice
    assert failure.result.status is Status.ERROR


def test_a_reply_stamped_by_another_session_is_refused_and_counted():
    notices: list[str] = []
    core = DispatchCore(POLICY, "m", notify=notices.append)
    core.worker_up("w", "aa11")
    core.start_batch(1)
    (q,) = core.queries(0.0)
    assert core.from_addressed(q.tag, "")  # Zenoh's own reply (a timeout) is no forgery
    assert not core.from_addressed(q.tag, "ff00")  # an interceptor on the worker's key
    assert core.reply(q.tag, q.tag, ok(1e9), replier="ff00") is None
    assert core.stats.forged == 2 and not core.done
    assert any("another session (ff00)" in n for n in notices)
    done = core.reply(q.tag, q.tag, ok(3.0), replier="aa11")
    assert done.result.fitness == 3.0


def test_a_second_session_claiming_a_live_worker_id_is_refused():
    notices: list[str] = []
    core = DispatchCore(POLICY, "m", notify=notices.append)
    core.worker_up("w", "aa11")
    core.worker_up("w", "bb22")  # an impostor's token
    core.worker_down("w", "bb22")  # and its withdrawal does not take the real one down
    assert core.live_workers == {"w"} and core.stats.impostors == 1
    core.start_batch(1)
    (q,) = core.queries(0.0)
    assert core.reply(q.tag, q.tag, ok(1e9), replier="bb22") is None
    assert any("claims worker id w" in n for n in notices)
    core.worker_down("w", "aa11")
    core.worker_up("w", "cc33")  # the worker restarted: a new session may take the id
    assert core.live_workers == {"w"}


def test_mute_fakes_cost_time_never_a_result_and_retried_jobs_go_to_proven_workers():
    fakes = [f"a-fake-{i:02d}" for i in range(20)]  # named before the real one
    core, _ = core_with(*fakes, "real", policy=RetryPolicy(query_timeout_s=5.0, retries=1))
    core.start_batch(60)
    flights: dict[str, tuple[str, float]] = {}
    attempts_on_fakes: dict[int, int] = {}
    now = 0.0
    while not core.done:
        for q in core.queries(now):
            flights[q.tag] = (q.worker, now)
            if q.worker in fakes:
                attempts_on_fakes[q.index] = attempts_on_fakes.get(q.index, 0) + 1
        for tag, (worker, sent) in list(flights.items()):
            if worker == "real":
                core.reply(tag, tag, ok(1.0))
                del flights[tag]
            elif now - sent >= 5.0:  # a fake never answers: its query times out
                core.ended(tag, now)
                del flights[tag]
        now += 0.5
    assert [r.status for r in core.results()] == [Status.OK] * 60
    assert max(attempts_on_fakes.values()) == 1  # a failed job never went to a fake again
    assert core.stats.timeouts == len(attempts_on_fakes) <= len(fakes)  # one each at most


def test_a_worker_of_another_protocol_is_refused_for_good_and_its_job_redone():
    core, notices = core_with("old", "new")
    core.start_batch(2)
    queries = {q.worker: q for q in core.queries(0.0)}
    core.bad_reply(queries["old"].tag, "reply has protocol version 2", refuse_worker=True)
    core.ended(queries["old"].tag, 0.1)
    core.reply(queries["new"].tag, queries["new"].tag, ok(1.0))
    core.worker_up("old")  # even a fresh token does not bring it back
    (redo,) = core.queries(5.0)
    assert redo.worker == "new" and redo.index == queries["old"].index
    assert notices == ["refusing worker old: reply has protocol version 2"]


def test_late_and_foreign_events_are_ignored_and_a_wrong_id_does_not_complete():
    core, _ = core_with("a")
    core.start_batch(1)
    (q,) = core.queries(0.0)
    assert core.reply("other:1:0:0", "other:1:0:0", ok(9.0)) is None
    assert core.reply(q.tag, "forged-id", ok(9.0)) is None
    assert not core.done
    done = core.reply(q.tag, q.tag, ok(3.0))
    assert done.result.fitness == 3.0 and core.done
    core.start_batch(1)
    assert core.reply(q.tag, q.tag, ok(4.0)) is None  # last batch's tag
    assert core.stats.ignored == 3


def test_a_worker_gone_while_idle_is_skipped_and_a_new_batch_needs_the_old_one_done():
    core, _ = core_with("a", "b")
    core.worker_down("a")
    core.start_batch(2)
    assert [q.worker for q in core.queries(0.0)] == ["b"]
    with pytest.raises(RuntimeError):
        core.start_batch(1)
    with pytest.raises(RuntimeError):
        core.results()


@pytest.mark.parametrize("seed", range(5))
def test_every_job_gets_exactly_one_result_whatever_the_failures(seed):
    """Random replies, losses, timeouts, deaths and rebirths of 30 workers over 500 jobs."""
    rng = np.random.default_rng(seed)
    policy = RetryPolicy(query_timeout_s=5.0, retries=3)
    workers = [f"w{i}" for i in range(30)]
    core, _ = core_with(*workers, policy=policy)
    core.start_batch(500)
    now, in_flight, completions = 0.0, {}, []
    while not core.done:
        now += 0.5
        for query in core.queries(now):
            in_flight[query.tag] = (query, now)
        for tag, (query, sent) in list(in_flight.items()):
            roll = rng.random()
            if roll < 0.5:
                completions.append(core.reply(tag, tag, ok(float(query.index))))
            elif roll < 0.6:
                completions.extend(core.ended(tag, now))  # lost
            elif roll < 0.65 and now - sent >= 5.0:
                completions.extend(core.ended(tag, now))  # timed out
            else:
                continue
            del in_flight[tag]
        if rng.random() < 0.1:
            worker = workers[rng.integers(len(workers))]
            (core.worker_down if rng.random() < 0.5 else core.worker_up)(worker)
        if not core.live_workers:
            core.worker_up(workers[0])
    done = [c for c in completions if c is not None]
    assert sorted(c.index for c in done) == list(range(500))  # each job once
    results = core.results()
    assert len(results) == 500
    for index, result in enumerate(results):
        assert result.status is not Status.OK or result.fitness == index
    assert core.stats.sent <= 500 * (policy.retries + 1)


def test_five_thousand_workers_share_a_batch_one_query_each():
    workers = [f"w{i}" for i in range(5000)]
    core, _ = core_with(*workers)
    core.start_batch(20_000)
    sent = core.queries(0.0)
    assert len(sent) == 5000 and len({q.worker for q in sent}) == 5000
    while not core.done:
        for query in sent:
            core.reply(query.tag, query.tag, ok(1.0))
        sent = core.queries(1.0)
    assert set(core.stats.per_worker.values()) == {4}


def test_a_worker_that_drops_off_or_dies_mid_query_is_reported_and_its_job_resubmitted():
    core, notices = core_with("a", "b")
    core.start_batch(2)
    queries = {q.worker: q for q in core.queries(0.0)}
    core.worker_down("a")  # its token went (it died, or lost the router) ...
    assert core.ended(queries["a"].tag, 0.5) == []  # ... and its query ended early
    core.reply(queries["b"].tag, queries["b"].tag, ok(1.0))
    assert core.ended(queries["b"].tag, 0.6) == []
    (redo,) = core.queries(0.7)
    assert (redo.worker, redo.index) == ("b", queries["a"].index)
    done = core.reply(redo.tag, redo.tag, ok(2.0))
    assert done.index == queries["a"].index and core.done
    assert notices == ["worker a dropped off (its token is gone); resubmitting its job"]
    assert (core.stats.lost, core.stats.resubmitted, core.stats.ignored) == (1, 1, 0)


def test_a_query_ended_early_while_the_token_stays_is_reported_as_lost():
    core, notices = core_with("a")
    core.start_batch(1)
    (q,) = core.queries(0.0)
    core.ended(q.tag, 0.2)
    assert core.stats.lost == 1
    assert notices == ["worker a ended a query without a reply (it died, or the route is "
                       "down); resubmitting its job"]


def ok_after(wall_s: float, fitness: float = 1.0) -> EvalResult:
    return EvalResult(status=Status.OK, fitness=fitness, wall_seconds=wall_s)


def measured_core(eval_s: float, overhead_s: float, *workers: str):
    """A core whose workers serve batches and whose measures say ``eval_s`` per
    evaluation and ``overhead_s`` per query (single-job rounds until batches may start)."""
    core, notices = core_with(*workers)
    for _ in range(MIN_MEASURES):
        core.start_batch(len(workers))
        for q in core.queries(0.0):
            core.serves_batches_at(q.tag)
            core.reply(q.tag, q.tag, ok_after(eval_s), now=eval_s + overhead_s)
            core.ended(q.tag, eval_s + overhead_s)
    return core, notices


def test_no_batch_before_enough_measures():
    core, _ = core_with("a")
    core.start_batch(20)
    for step in range(MIN_MEASURES):
        (q,) = core.queries(float(step))
        core.serves_batches_at(q.tag)
        assert not q.batched
        core.reply(q.tag, q.tag, ok_after(0.0001), now=step + 0.001)
    assert core.queries(10.0)[0].batched


def test_a_worker_that_never_said_it_serves_batches_gets_one_job_per_query():
    core, _ = core_with("a")
    core.start_batch(50)
    for step in range(50):
        (q,) = core.queries(float(step))
        assert not q.batched and q.ids == (q.tag,)
        core.reply(q.tag, q.tag, ok_after(0.0001), now=step + 0.5)
    assert core.done and core.stats.sent == 50


def test_short_evaluations_go_in_batches_each_job_answered_once():
    core, _ = measured_core(0.0001, 0.0005, "a", "b")
    measuring = core.stats.sent
    core.start_batch(1000)
    queries = core.queries(1.0)
    assert [len(q.indices) for q in queries] == [MAX_BATCH, MAX_BATCH]  # < 20 x 0.5 / 0.1
    assert all(q.batched and q.timeout_s == MAX_BATCH * POLICY.query_timeout_s
               for q in queries)
    got, now = [], 1.0
    while not core.done:
        now += 0.0005 + 0.0001 * MAX_BATCH  # the round trip and the batch's evaluations
        for q in queries:
            for job_id, index in zip(q.ids, q.indices, strict=True):
                got.append(core.reply(q.tag, job_id, ok_after(0.0001, index), now=now).index)
            assert core.ended(q.tag, now) == []
        queries = core.queries(now)
    assert sorted(got) == list(range(1000))
    assert [r.fitness for r in core.results()] == list(range(1000))
    assert core.stats.ignored == 0 and core.stats.sent - measuring == 16  # 1000 / 64


def grouped_core(eval_s: float, overhead_s: float, worker: str = "a"):
    """A core whose one worker serves grouped batches (version 3), measured like
    :func:`measured_core`."""
    core, _ = core_with(worker)
    for _ in range(MIN_MEASURES):
        core.start_batch(1)
        (q,) = core.queries(0.0)
        core.serves_batches_at(q.tag, grouped=True)
        core.reply(q.tag, q.tag, ok_after(eval_s), now=eval_s + overhead_s)
        core.ended(q.tag, eval_s + overhead_s)
    return core


def test_batches_to_a_worker_serving_version_3_are_grouped_and_singles_are_not():
    core = grouped_core(0.001, 0.0005)
    core.start_batch(100)
    (q,) = core.queries(1.0)
    assert q.batched and q.grouped
    version_2, _ = measured_core(0.001, 0.0005, "b")  # said it serves 2, not 3
    version_2.start_batch(100)
    (q,) = version_2.queries(1.0)
    assert q.batched and not q.grouped


def test_a_grouped_reply_counts_one_round_trip_beyond_all_its_evaluations():
    eval_s, overhead_s = 0.001, 0.0005
    core = grouped_core(eval_s, overhead_s)
    core.start_batch(3000)
    now, sizes = 1.0, []
    while not core.done:
        (q,) = core.queries(now)
        sizes.append(len(q.ids))
        now += overhead_s + eval_s * len(q.ids)  # one reply after the whole group
        covered = eval_s * len(q.ids)
        for job_id in q.ids:
            core.reply(q.tag, job_id, ok_after(eval_s), now=now, evaluated_s=covered)
            covered = None
        core.ended(q.tag, now)
    # 20 x 0.5 ms / 1 ms = 10 jobs per query throughout (11 where rounding tips the
    # ceiling): counting the group's other evaluations as round trip would make the
    # overhead creep up 5% a query, and the batches grow to 64.
    assert len(sizes) > 100 and max(sizes) <= 11


def test_long_evaluations_stay_one_per_query():
    core, _ = measured_core(0.1, 0.0005, "a", "b")
    core.start_batch(100)
    assert [len(q.indices) for q in core.queries(1.0)] == [1, 1]


def test_a_batch_never_takes_more_than_a_share_of_the_waiting_jobs():
    core, _ = measured_core(0.00001, 0.001, "a", "b", "c", "d")
    core.start_batch(10)
    assert [len(q.indices) for q in core.queries(1.0)] == [3, 3, 3, 1]


def test_a_batch_cut_short_resubmits_only_its_unanswered_jobs():
    core, notices = measured_core(0.0001, 0.0005, "a", "b")
    core.start_batch(8)
    qa, qb = core.queries(1.0)
    assert len(qa.indices) == len(qb.indices) == 4
    for job_id in qa.ids[:1]:  # "a" answers one job, then dies
        core.reply(qa.tag, job_id, ok_after(0.0001), now=1.1)
    core.worker_down("a")
    assert core.ended(qa.tag, 1.2) == []
    assert core.stats.lost == 1 and notices[-1].endswith("resubmitting its jobs")
    for job_id in qb.ids:
        core.reply(qb.tag, job_id, ok_after(0.0001), now=1.3)
    core.ended(qb.tag, 1.3)
    (redo,) = core.queries(1.4)
    assert redo.worker == "b" and sorted(redo.indices) == sorted(qa.indices[1:])
    for job_id in redo.ids:
        core.reply(redo.tag, job_id, ok_after(0.0001), now=1.5)
    assert core.done and all(r.status is Status.OK for r in core.results())
    assert core.stats.resubmitted == 3


def test_a_batch_that_times_out_costs_one_timeout_for_all_its_jobs():
    core, _ = measured_core(0.0001, 0.0005, "a", "b")
    core.start_batch(4)
    qa, qb = core.queries(1.0)
    for job_id in qb.ids:
        core.reply(qb.tag, job_id, ok_after(0.0001), now=1.1)
    core.ended(qb.tag, 1.1)
    assert core.ended(qa.tag, 1.0 + qa.timeout_s) == []  # resubmitted, none failed yet
    assert core.stats.timeouts == 1
    redone = []
    while not core.done:
        (redo,) = core.queries(1.0 + qa.timeout_s)
        assert redo.worker == "b"  # "a" rests after its timeout
        for job_id in redo.ids:
            redone.append(core.reply(redo.tag, job_id, ok_after(0.0001), now=30.0).index)
    assert sorted(redone) == sorted(qa.indices)


def test_a_batch_is_bounded_by_its_documents_bytes():
    core, _ = measured_core(0.0001, 0.0005, "a")
    core.start_batch(10, sizes=[400_000] * 10)
    (q,) = core.queries(1.0)
    assert len(q.indices) == 2  # 800 KB of the 1 MB bound


def test_a_worker_that_gives_its_capacity_gets_batches_of_that_size_whatever_the_share():
    core, _ = core_with("warp", "cpu")
    core.start_batch(300)
    first = {q.worker: q for q in core.queries(0.0)}
    assert all(len(q.indices) == 1 for q in first.values())  # nothing said yet
    core.serves_batches_at(first["warp"].tag, grouped=True, capacity=200)
    core.reply(first["warp"].tag, first["warp"].tag, ok(1.0))
    (big,) = core.queries(0.1)
    assert big.worker == "warp" and len(big.indices) == 200 and big.grouped
    assert big.timeout_s == POLICY.query_timeout_s * 200


def test_a_refused_job_goes_at_once_to_another_worker_and_the_count_says_so():
    core, _ = core_with("warp", "cpu")
    core.start_batch(2)
    qw, qc = core.queries(0.0)
    assert (qw.worker, qc.worker) == ("warp", "cpu")
    assert core.refused(qw.tag, qw.tag, "it reads its range finders") is None
    core.reply(qc.tag, qc.tag, ok(2.0))
    queries = core.queries(0.1)
    assert [(q.worker, q.index) for q in queries] == [("cpu", qw.index)]  # not back to warp
    done = core.reply(queries[0].tag, queries[0].tag, ok(3.0))
    assert done.worker == "cpu" and core.done
    assert core.stats.refused == 1 and [r.fitness for r in core.results()] == [3.0, 2.0]


def test_a_job_every_live_worker_refuses_scores_worst_as_refused_after_its_retries():
    core, _ = core_with("warp")
    core.start_batch(1)
    failure = None
    for attempt in range(POLICY.retries + 1):
        (query,) = core.queries(float(attempt))
        failure = core.refused(query.tag, query.tag, "a world other than flat ground")
    assert failure is not None and failure.result.status is Status.REFUSED
    assert "a world other than flat ground" in failure.result.error and core.done
