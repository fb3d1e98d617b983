"""The Zenoh evaluator: a thin shell that feeds the dispatch core and sends its queries.

Workers are discovered through their liveliness tokens (a subscriber with history); every
query is tagged ``<master>:<batch>:<job>:<attempt>`` and bounded by the query timeout. All
Zenoh callbacks only put events on one queue; the evaluating thread takes them off, hands
them to :class:`snakebot.master.dispatch_core.DispatchCore` with the time they were taken,
and sends the queries the core returns. The rules (one query per worker, resubmission,
rests, one result per job) are the core's; see that module.
"""

from __future__ import annotations

import contextlib
import dataclasses
import queue
import sys
import time
import uuid
from collections.abc import Callable, Sequence
from typing import Any

import zenoh

from snakebot.common.protocol import (
    BATCH_VERSION,
    GROUP_VERSION,
    PREFIX,
    ProtocolError,
    Request,
    asset_key,
    assets_selector,
    decode_replies,
    encode_batch_request,
    encode_request,
    worker_eval_key,
    worker_id_from_token,
    worker_tokens_selector,
)
from snakebot.common.provenance import simulator
from snakebot.common.result import EvalResult, Status
from snakebot.common.settings import Settings
from snakebot.common.transport import direct_callback
from snakebot.master.dispatch_core import (
    Completed,
    DispatchCore,
    DispatchStats,
    Query,
    RetryPolicy,
)
from snakebot.master.evaluators import EvaluationStopped
from snakebot.problems.base import Problem

NO_WORKER_NOTICE_S = 10.0

__all__ = ["DispatchStats", "RetryPolicy", "ZenohEvaluator"]


@dataclasses.dataclass(frozen=True)
class _Live:
    worker: str
    zid: str
    alive: bool


@dataclasses.dataclass(frozen=True)
class _Answer:
    tag: str
    payload: bytes | None
    error: str
    replier: str = ""


@dataclasses.dataclass(frozen=True)
class _Ended:
    tag: str


@dataclasses.dataclass(frozen=True)
class _Cancel:
    """A stop was requested (a signal): give up waiting when nothing is in flight."""


class ZenohEvaluator:
    """Evaluates batches on whatever workers are live, over an open Zenoh session.

    Args:
        session: An open session (the caller closes it, after this evaluator).
        problem: The problem the requests name (its workers evaluate its documents).
        settings: Its evaluation settings, sent with every request (unless a batch names
            its own).
        policy: Query timeout, retries and back-off.
        prefix: First key chunk.
        name: This master's name in query tags (default: a random one).
        notify: Called with a line of text for notable events (no workers, timeouts).
        no_worker_timeout_s: Give a batch up (``EvaluationStopped``) after this long with
            no live worker (0 = wait for ever).
        batches: Whether several genotypes may go in one query to workers that serve
            protocol version 2 (when evaluations are short beside the round trip).
        accept_warp: Take workers on MuJoCo Warp too (``run.engine = "warp"``): engines
            ``"mujoco-warp ... + "`` this master's own; their results are approximate
            (:meth:`approximate`), for the referee to correct.

    Attributes:
        on_result: Optional ``(job index, result, worker)`` hook, called on the evaluating
            thread as each result arrives (progress displays, tests).
        assets_served: Bundle assets sent to workers that asked for them (a user's model
            with files: once per worker and asset, not per request).
    """

    def __init__(self, session: zenoh.Session, problem: Problem, settings: Settings,
                 policy: RetryPolicy = RetryPolicy(), prefix: str = PREFIX, name: str = "",
                 notify: Callable[[str], None] | None = None,
                 no_worker_timeout_s: float = 0.0, batches: bool = True,
                 accept_warp: bool = False) -> None:
        self._session = session
        self._no_worker_timeout_s = no_worker_timeout_s
        self._problem, self._settings = problem, settings
        self._prefix = prefix
        self._engine = simulator()  # a worker simulating otherwise is refused
        self._accept_warp = accept_warp
        self._approximate: set[str] = set()  # workers on an approximate engine (warp)
        self._notify = notify or (lambda line: print(line, file=sys.stderr, flush=True))
        self._core = DispatchCore(policy, name or uuid.uuid4().hex[:8],
                                  notify=lambda line: self._notify(line), batches=batches)
        self._events: queue.SimpleQueue[_Live | _Answer | _Ended | _Cancel] = queue.SimpleQueue()
        self._cancelled = False
        self.on_result: Callable[[int, EvalResult, str], None] | None = None
        self._assets: dict[str, bytes] = dict(settings.bundle_assets())
        self.assets_served = 0  # bundle assets sent to workers that lacked them
        self._subscriber = session.liveliness().declare_subscriber(
            worker_tokens_selector(prefix), direct_callback(self._on_token), history=True)
        self._asset_queryable = session.declare_queryable(assets_selector(prefix),
                                                          direct_callback(self._on_asset))

    @property
    def stats(self) -> DispatchStats:
        """Counters over the evaluator's life."""
        return self._core.stats

    # -- Zenoh callbacks: only queue events (or serve a bundle's bytes) ----------------

    def _on_asset(self, query: zenoh.Query) -> None:
        """A worker asks for a bundle asset it lacks: its bytes, where this master's
        settings hold it (content-addressed: the worker checks the hash)."""
        with query:
            name = str(query.key_expr).rpartition("/")[2]
            data = self._assets.get(name)
            if data is not None:
                query.reply(asset_key(name, self._prefix), data)
                self.assets_served += 1

    def _on_token(self, sample: zenoh.Sample) -> None:
        announced = worker_id_from_token(str(sample.key_expr), self._prefix)
        if announced is not None:
            worker, zid = announced
            self._events.put(_Live(worker, zid, sample.kind == zenoh.SampleKind.PUT))

    def _send(self, query: Query, documents: Sequence[str], sim_map: dict[str, Any],
              problem: str) -> None:
        tag = query.tag

        def on_reply(reply: zenoh.Reply) -> None:
            replier = str(reply.replier_id.zid) if reply.replier_id is not None else ""
            if reply.ok is not None:
                self._events.put(_Answer(tag, reply.ok.payload.to_bytes(), "", replier))
            else:
                error = reply.err.payload.to_string() if reply.err is not None else "no reply"
                self._events.put(_Answer(tag, None, error, replier))

        if query.batched:
            payload = encode_batch_request(
                [(job_id, documents[i]) for job_id, i in zip(query.ids, query.indices,
                                                             strict=True)], sim_map, problem,
                GROUP_VERSION if query.grouped else BATCH_VERSION)
        else:
            payload = encode_request(Request(id=tag, genotype=documents[query.index],
                                             sim=sim_map, problem=problem))
        # Every queryable on the key gets the query (a "complete" interceptor cannot take
        # it alone), and every reply comes through as it arrives (no consolidation, which
        # would keep only the latest, perhaps a forger's): only the worker's own session's
        # reply counts (DispatchCore.from_addressed).
        self._session.get(worker_eval_key(query.worker, self._prefix), payload=payload,
                          target=zenoh.QueryTarget.ALL,
                          consolidation=zenoh.ConsolidationMode.NONE,
                          timeout=query.timeout_s,
                          handler=direct_callback(on_reply, lambda: self._events.put(_Ended(tag))))

    # -- events into the core, on the evaluating thread --------------------------------

    def cancel(self) -> None:
        """Ask an evaluation in progress to give up as soon as no query is in flight (safe
        from a signal handler: it only queues an event)."""
        self._events.put(_Cancel())

    def _apply(self, event: _Live | _Answer | _Ended | _Cancel) -> list[Completed]:
        core = self._core
        if isinstance(event, _Cancel):
            self._cancelled = True
            return []
        if isinstance(event, _Live):
            if event.alive:
                core.worker_up(event.worker, event.zid)
            else:
                core.worker_down(event.worker, event.zid)
            return []
        if isinstance(event, _Ended):
            return core.ended(event.tag, time.monotonic())
        if event.payload is None:  # an error reply (Zenoh's own timeout, a worker's error)
            core.bad_reply(event.tag, event.error or "error reply")
            return []
        if not core.from_addressed(event.tag, event.replier):
            return []  # another session's answer: refused and counted, the query goes on
        try:
            replies = decode_replies(event.payload)
        except ProtocolError as exc:
            core.bad_reply(event.tag, str(exc), refuse_worker=True)
            return []
        engine = replies[0].engine
        if engine and engine != self._engine:  # a worker that does not say is not known
            if not self._takes_warp(engine):
                core.bad_reply(event.tag, f"it simulates with {engine} and this master with "
                               f"{self._engine}, so their trials differ", refuse_worker=True)
                return []
            self._approximate.add(core.worker_of(event.tag) or replies[0].worker)
        versions = replies[0].versions
        if BATCH_VERSION in versions:
            core.serves_batches_at(event.tag, grouped=GROUP_VERSION in versions,
                                   capacity=replies[0].capacity)
        now = time.monotonic()
        # A grouped reply's first job stands for the round trip of the whole group.
        covered = sum(r.result.wall_seconds for r in replies) if len(replies) > 1 else None
        done = []
        for reply in replies:
            if reply.result.status is Status.REFUSED:
                completed = core.refused(event.tag, reply.id, reply.result.error,
                                         event.replier)
            else:
                completed = core.reply(event.tag, reply.id, reply.result, event.replier, now,
                                       covered)
            covered = None
            if completed is not None:
                done.append(completed)
        return done

    def _takes_warp(self, engine: str) -> bool:
        """Whether this master takes a worker simulating with ``engine`` as a warp worker
        over its own CPU engine (its referee's)."""
        return (self._accept_warp and engine.startswith("mujoco-warp ")
                and engine.endswith(f" + {self._engine}"))

    def approximate(self, worker: str) -> bool:
        """Whether ``worker`` simulates on an approximate engine (MuJoCo Warp): its
        results are close to the CPU engine's, not equal, and the referee corrects them
        without quarantining it."""
        return worker in self._approximate

    def engine_counts(self) -> dict[str, int]:
        """Counts over the evaluator's life for a warp run's log: results from warp
        workers, jobs refused, would-be bests refereed, warp results corrected."""
        stats = self._core.stats
        return {"warp_results": sum(n for worker, n in stats.per_worker.items()
                                    if worker in self._approximate),
                "refused": stats.refused, "refereed": stats.refereed,
                "corrected": stats.corrected}

    def _drain(self) -> None:
        while True:
            try:
                self._apply(self._events.get_nowait())
            except queue.Empty:
                return

    @property
    def live_workers(self) -> frozenset[str]:
        """Workers seen live (as of the last processed event)."""
        self._drain()
        return self._core.live_workers

    @property
    def busy_workers(self) -> frozenset[str]:
        """Workers with a query of this master in flight (as of the last processed event)."""
        return self._core.busy_workers

    @property
    def session(self) -> zenoh.Session:
        """The Zenoh session the evaluator queries on (for the master's other traffic:
        its live updates)."""
        return self._session

    def wait_for_workers(self, count: int, timeout_s: float) -> bool:
        """Block until ``count`` workers are live or ``timeout_s`` passes."""
        deadline = time.monotonic() + timeout_s
        while len(self._core.live_workers) < count:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return False
            try:
                self._apply(self._events.get(timeout=remaining))
            except queue.Empty:
                return False
        return True

    def evaluate(self, documents: Sequence[str],
                 settings: Settings | None = None) -> list[EvalResult]:
        """Evaluate every document on the live workers; results in input order.

        Blocks while no worker is live (with a notice every 10 s). Checks on a second
        worker and the referee are a wrapper's (``master/verifying.py``), which
        ``open_evaluator`` puts around every evaluator.
        """
        return self.evaluate_attributed(documents, settings)[0]

    def evaluate_attributed(self, documents: Sequence[str], settings: Settings | None = None,
                            avoid: list[set[str]] | None = None
                            ) -> tuple[list[EvalResult], list[str]]:
        """Results in input order and the worker that gave each (``""``: a failure), each
        job kept off the workers of its ``avoid`` set."""
        return self._run_batch(documents, settings or self._settings, avoid)

    def quarantine(self, worker: str, reason: str) -> None:
        """Give ``worker`` no more work, and say why."""
        self._core.quarantine(worker, reason)

    def _run_batch(self, documents: Sequence[str], settings: Any,
                   avoid: list[set[str]] | None = None) -> tuple[list[EvalResult], list[str]]:
        """One batch through the core: the results and who gave each ("" = a failure)."""
        core = self._core
        sim_map, problem = settings.to_map(), self._problem.name
        self._assets.update(settings.bundle_assets())  # what its workers may ask for
        self._drain()
        core.start_batch(len(documents), avoid, [len(d) for d in documents])
        workers = [""] * len(documents)
        quiet_since = alone_since = time.monotonic()
        while not core.done:
            now = time.monotonic()
            for query in core.queries(now):
                self._send(query, documents, sim_map, problem)
            if core.live_workers:
                alone_since = now
            self._give_up_if_stuck(now - alone_since)
            event: _Live | _Answer | _Ended | _Cancel | None
            try:
                event = self._events.get(timeout=core.wait_time(now, min(
                    NO_WORKER_NOTICE_S, self._no_worker_timeout_s or NO_WORKER_NOTICE_S)))
            except queue.Empty:
                if not core.in_flight and time.monotonic() - quiet_since > NO_WORKER_NOTICE_S:
                    self._notify(self._waiting_notice())
                    quiet_since = time.monotonic()
                continue
            while event is not None:  # every event already queued, then new queries
                for completed in self._apply(event):
                    workers[completed.index] = completed.worker
                    if self.on_result is not None and avoid is None:
                        self.on_result(completed.index, completed.result, completed.worker)
                try:
                    event = self._events.get_nowait() if not core.done else None
                except queue.Empty:
                    event = None
        return core.results(), workers

    def _give_up_if_stuck(self, alone_s: float) -> None:
        """Raise ``EvaluationStopped`` when a stop was requested and nothing is in flight,
        or when no worker has been live for ``no_worker_timeout_s``."""
        if self._core.in_flight:
            return
        if self._cancelled:
            self._cancelled = False
            self._core.abandon()
            raise EvaluationStopped("interrupted", "stop requested while no worker could "
                                                   "take the generation's work")
        if self._no_worker_timeout_s and alone_s >= self._no_worker_timeout_s:
            self._core.abandon()
            raise EvaluationStopped("no workers", f"no live worker for "
                                                  f"{self._no_worker_timeout_s:g} s "
                                                  f"(run.no_worker_timeout_s)")

    def _waiting_notice(self) -> str:
        live = self._core.live_workers
        if not live:
            return f"waiting for workers: none live on {worker_tokens_selector(self._prefix)}"
        return (f"waiting for workers: {len(live)} live but none available (resting after "
                f"failed queries, or refused)")

    def close(self) -> None:
        """Stop watching worker tokens."""
        with contextlib.suppress(zenoh.ZError):  # the session may already be closed
            self._subscriber.undeclare()
        with contextlib.suppress(zenoh.ZError):
            self._asset_queryable.undeclare()

    def __enter__(self) -> ZenohEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
