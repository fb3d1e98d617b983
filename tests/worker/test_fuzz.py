"""A real worker process under a stream of hostile requests (tests/fuzz.py): every request
answered with a proper status, the worker alive, its memory flat, its results unchanged."""

from __future__ import annotations

import dataclasses
import sys
import uuid
from collections import Counter
from pathlib import Path

import msgpack

from snakebot.common.protocol import Request, decode_reply, encode_request, worker_eval_key
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from tests.fuzz import SIDEWINDER, fuzz_requests
from tests.zenoh_fixtures import Deployment

CI_CASES = 2000
RSS_GROWTH_MB = 200.0  # the model caches (128 MB) plus allocator slack; 100,000 cases: 156
OVERSIZE_MB = (2, 10, 100)  # payloads far over the worker's bound, sent after the cases
OVERSIZE_RSS_RATIO = 1.5  # the worker's RSS after them, against before them
QUERY_TIMEOUT_S = 60.0  # a hang shows as a query with no reply
STATUSES = {s.value for s in Status}


@dataclasses.dataclass
class FuzzReport:
    """What a fuzz run saw."""

    statuses: list[str] = dataclasses.field(default_factory=list)
    unanswered: list[str] = dataclasses.field(default_factory=list)
    malformed: list[str] = dataclasses.field(default_factory=list)
    rss_start_mb: float = 0.0
    rss_end_mb: float = 0.0
    rss_before_oversize_mb: float = 0.0
    rss_after_oversize_mb: float = 0.0
    alive: bool = False
    fitness_before: float = 0.0
    fitness_after: float = 0.0

    @property
    def ok(self) -> bool:
        """Every request answered, the worker alive and flat, its results unchanged."""
        return (not self.unanswered and not self.malformed and self.alive
                and self.rss_end_mb - self.rss_start_mb <= RSS_GROWTH_MB
                and self.oversize_ratio <= OVERSIZE_RSS_RATIO
                and self.fitness_after == self.fitness_before)

    @property
    def oversize_ratio(self) -> float:
        """The worker's RSS after the oversize payloads over its RSS before them."""
        if not self.rss_before_oversize_mb:
            return float("inf")
        return self.rss_after_oversize_mb / self.rss_before_oversize_mb


def rss_mb(pid: int) -> float:
    """Resident memory of a live process, MB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no VmRSS for process {pid}")


def _ask(session, key: str, payload: bytes):
    replies = list(session.get(key, payload=payload, timeout=QUERY_TIMEOUT_S))
    return [decode_reply(r.ok.payload.to_bytes()) for r in replies if r.ok is not None]


def fuzz_worker(seed: int, count: int, progress: bool = False) -> FuzzReport:
    """Start a router and a worker, send ``count`` fuzz cases, and report."""
    deployment = Deployment(prefix=f"fz{uuid.uuid4().hex[:10]}")
    report = FuzzReport()
    normal = encode_request(Request("normal", SIDEWINDER, {"duration": 2.0}))
    try:
        deployment.start_router()
        worker = deployment.start_worker("fuzzed")
        with deployment.session() as session:
            waiter = deployment.evaluator(session, SimConfig())
            if not waiter.wait_for_workers(1, 60.0):
                raise RuntimeError("the worker did not come up")
            waiter.close()
            key = worker_eval_key("fuzzed", deployment.prefix)
            (before,) = _ask(session, key, normal)
            report.fitness_before = before.result.fitness
            for _kind, payload in fuzz_requests(seed + 1000, 50):  # warm the caches up
                _ask(session, key, payload)
            report.rss_start_mb = rss_mb(worker.pid)
            for index, (kind, payload) in enumerate(fuzz_requests(seed, count)):
                try:
                    replies = _ask(session, key, payload)
                except ValueError as exc:  # a reply that is not a protocol reply
                    report.malformed.append(f"{index} {kind}: {exc}")
                    continue
                if len(replies) != 1:
                    report.unanswered.append(f"{index} {kind}: {len(replies)} replies")
                    if worker.poll() is not None:
                        break
                    continue
                status = replies[0].result.status.value
                if status not in STATUSES:
                    report.malformed.append(f"{index} {kind}: status {status!r}")
                report.statuses.append(status)
                if progress and index % 5000 == 0:
                    print(f"{index}/{count} {dict(Counter(report.statuses).most_common(4))} "
                          f"RSS {rss_mb(worker.pid):.0f} MB", file=sys.stderr, flush=True)
            report.alive = worker.poll() is None
            if report.alive:
                report.rss_end_mb = rss_mb(worker.pid)
                report.rss_before_oversize_mb = rss_mb(worker.pid)
                for size in OVERSIZE_MB:  # refused, and their memory handed back
                    (reply,) = _ask(session, key, msgpack.packb({
                        "v": 1, "id": f"over{size}", "genotype": "<" * (size * 1_000_000),
                        "sim": {}}))
                    if reply.result.status is Status.OK:
                        report.malformed.append(f"a {size} MB payload was evaluated")
                (after,) = _ask(session, key, normal)  # the next request after them
                report.rss_after_oversize_mb = rss_mb(worker.pid)
                report.fitness_after = after.result.fitness
                report.alive = worker.poll() is None
    finally:
        deployment.stop()
    return report


def test_a_worker_answers_thousands_of_hostile_requests_and_stays_well():
    report = fuzz_worker(seed=1, count=CI_CASES)
    assert not report.unanswered, report.unanswered[:10]
    assert not report.malformed, report.malformed[:10]
    assert report.alive
    assert report.rss_end_mb - report.rss_start_mb <= RSS_GROWTH_MB, (
        report.rss_start_mb, report.rss_end_mb)
    assert report.fitness_after == report.fitness_before
    assert report.oversize_ratio <= OVERSIZE_RSS_RATIO, (report.rss_before_oversize_mb,
                                                         report.rss_after_oversize_mb)
    counts = Counter(report.statuses)
    assert counts["bad_request"] > CI_CASES / 3  # most cases are refused, not attempted
    assert counts["ok"] > 0 and counts["invalid_genotype"] > 0


def test_the_requests_that_killed_or_hung_a_worker_are_refused_at_once():
    deployment = Deployment(prefix=f"fz{uuid.uuid4().hex[:10]}")
    try:
        deployment.start_router()
        worker = deployment.start_worker("w")
        with deployment.session() as session:
            waiter = deployment.evaluator(session, SimConfig())
            assert waiter.wait_for_workers(1, 60.0)
            waiter.close()
            key = worker_eval_key("w", deployment.prefix)
            for sim in ({"control_dt": 1e308, "timestep": 1e-10},
                        {"segments": 9223372036854775807}, {"segments": 10**6},
                        {"duration": 3600.0, "timestep": 1e-5, "control_dt": 1e-5}):
                (reply,) = _ask(session, key, encode_request(Request("x", SIDEWINDER, sim)))
                assert reply.result.status is Status.BAD_REQUEST, sim
                assert "bound" in reply.result.error, reply.result.error
            (good,) = _ask(session, key, encode_request(Request("y", SIDEWINDER,
                                                                {"duration": 1.0})))
            assert good.result.status is Status.OK
            assert worker.poll() is None
    finally:
        deployment.stop()
