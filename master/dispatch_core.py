"""The dispatcher's bookkeeping, without any I/O: events in, queries to send out.

:class:`DispatchCore` decides which job goes to which worker, when a job is tried again and
when it scores worst. The Zenoh shell (:mod:`snakebot.master.dispatch`) feeds it what the
network says (a worker's token appeared or went, a reply came, a query ended) with the time
it happened, and sends the :class:`Query` values it hands back; a test can drive it the
same way with no router at all.

The rules:

- one query in flight per live worker (credit-based push): fast workers come back sooner
  and get more work, and masters that share workers each hold at most one query per worker;
- idle workers wait in a FIFO queue and resting workers in a heap by wake time, so each job
  costs O(1) bookkeeping however many workers there are (stale entries are skipped lazily);
- a worker is known by its id *and* the Zenoh id of the session that announced it; a reply
  counts only if Zenoh stamped it with that session's id (a queryable that intercepts the
  worker's key, or a second session claiming a live worker's id, is refused and counted);
- workers that have returned a valid result are *proven*: idle proven workers get work
  before unproven ones, a job that has failed once goes to a proven worker that has not
  failed it whenever one is live, and an unproven worker that let a query time out gets no
  more work while any live worker has not timed out: a dead, mute or fake worker costs
  time (one query timeout each), never a result;
- a query that ends without a valid reply costs a resubmission, to a worker that has not
  failed that job if any is live; a job scores worst (``timeout`` when its last query ran
  for the whole query timeout, else ``error``) only after ``retries`` resubmissions *and*
  once every live worker has failed it;
- the worker concerned rests meanwhile: after a timeout for one query timeout, doubling with
  each timeout in a row up to 8 (it may be hung, or a fake that never answers), and 1 s
  doubling to 10 s after a query lost without a reply (it died, or the route is down during a
  router restart), unless its liveliness token is declared anew;
- each job gets exactly one result, and an event whose tag is not in flight (a late reply of
  an earlier batch, another master's) is counted and ignored;
- several jobs per query (protocol version 2) go only to a worker whose reply said it serves
  batches, and only when the round trip is not small beside the evaluations: the batch
  size is the smallest that keeps the measured per-query overhead under
  ``1 / OVERHEAD_SHARE`` of the batch's evaluation time, capped so that a batch lasts about
  ``BATCH_WALL_S`` at most (a slow or dying worker costs at most one batch), that every live
  worker gets a share of the waiting jobs, and by ``MAX_BATCH`` jobs and ``BATCH_BYTES``.
  The worker answers each job of a batch as it finishes (version 2), or, where it said it
  serves version 3, in grouped replies of the jobs done since its last one (at least every
  ``GROUP_FLUSH_S``); when the query ends, its jobs without a result are failed attempts
  like a single job's. A batch query's timeout is the query timeout per job;
- a worker whose reply gave its batch capacity (a warp worker's worlds) gets batches of
  that size, whatever the measures and the share of the other workers, up to
  ``JOB_BYTES`` of documents a job;
- a job a worker answers ``refused`` (its engine does not simulate it as asked: a warp
  worker given a program that reads its sensors) is a failed attempt by that worker and
  goes at once to another worker; a job every live worker refuses scores worst, ``refused``.
"""

from __future__ import annotations

import dataclasses
import heapq
import itertools
import math
from collections import deque
from collections.abc import Callable

from snakebot.common.protocol import JOB_BYTES
from snakebot.common.result import EvalResult, Status

# A query ended this close to its timeout counts as timed out (clock granularity).
TIMEOUT_TOLERANCE_S = 0.005
MAX_BATCH = 64  # jobs per query
BATCH_BYTES = 1_000_000  # documents per query (workers accept 2 MB + 64 KB)
BATCH_WALL_S = 0.5  # a batch's expected evaluation time at most
OVERHEAD_SHARE = 20  # per-query overhead at most 1/20 of a batch's evaluation time
SMOOTHING = 0.2  # weight of a new measurement in the running average of evaluations
OVERHEAD_DRIFT = 1.05  # the overhead estimate (a running minimum) rises this much per query
MIN_MEASURES = 8  # results measured before any batch (the first queries set up routes)


@dataclasses.dataclass(frozen=True)
class RetryPolicy:
    """How long a query may take, and what a failed one costs.

    Attributes:
        query_timeout_s: Bound of one query.
        retries: Resubmissions of a job before it scores worst.
        first_backoff_s: Rest of a worker after its first query lost without a reply.
        max_backoff_s: Longest such rest (each loss in a row doubles it).
    """

    query_timeout_s: float = 60.0
    retries: int = 2
    first_backoff_s: float = 1.0
    max_backoff_s: float = 10.0

    def __post_init__(self) -> None:
        if not self.query_timeout_s > 0:
            raise ValueError("query_timeout_s must be positive")
        if self.retries < 0:
            raise ValueError("retries must be >= 0")
        if not 0 < self.first_backoff_s <= self.max_backoff_s:
            raise ValueError("backoffs must satisfy 0 < first_backoff_s <= max_backoff_s")

    def rest_after_loss(self, previous: float | None) -> float:
        """The rest after a lost query, given the rest after the one before (or none)."""
        if previous is None:
            return self.first_backoff_s
        return min(2 * previous, self.max_backoff_s)


@dataclasses.dataclass(frozen=True)
class Query:
    """A query to send to ``worker``, tagged ``tag``: jobs ``indices`` of the batch, each
    under its own id (``ids``; a single job's id is the tag), bounded by ``timeout_s``;
    ``grouped`` when the worker may answer a batch in grouped replies (version 3)."""

    tag: str
    worker: str
    indices: tuple[int, ...]
    ids: tuple[str, ...]
    timeout_s: float
    grouped: bool = False

    @property
    def index(self) -> int:
        """The first (for a single-job query, the only) job."""
        return self.indices[0]

    @property
    def batched(self) -> bool:
        """Whether the query is a version-2 batch (else a version-1 request)."""
        return len(self.indices) > 1


@dataclasses.dataclass(frozen=True)
class Completed:
    """A job that has its one result (``worker`` is who answered, or "" for a failure)."""

    index: int
    result: EvalResult
    worker: str


@dataclasses.dataclass
class DispatchStats:
    """Counters over the dispatcher's life (for logs and tests).

    Attributes:
        sent: Queries sent.
        resubmitted: Jobs sent again after a query ended without a valid reply.
        timeouts: Queries that hit the query timeout.
        ignored: Late or foreign events ignored: a reply or an end for a query not in
            flight (a late reply of an earlier batch, another master's query, a second
            reply to a query already answered). The end that follows every answered query
            is expected and not counted.
        lost: Queries that ended early without a valid reply (the worker died, dropped
            off the router, or the route was down), each followed by a resubmission.
        forged: Replies refused because Zenoh stamped them with another session's id than
            the worker's (an interceptor, an impostor).
        impostors: Tokens refused because another session already holds that worker id.
        verified: Results checked on a second worker (``master/verification.py``).
        disputes: Checks where the two workers disagreed.
        refereed: Would-be new bests checked by the master's own trial (the referee).
        refuted: Of those, the results the master's trial did not confirm (each one's
            worker quarantined, but for an approximate engine's).
        corrected: Of those, the results of an approximate engine (MuJoCo Warp) replaced
            by the master's trial (their workers are not quarantined).
        refused: Jobs a worker answered ``refused`` (sent on to another worker).
        quarantined: Workers given no more work because they were outvoted or refuted.
        per_worker: Results received from each worker.
    """

    sent: int = 0
    resubmitted: int = 0
    timeouts: int = 0
    ignored: int = 0
    lost: int = 0
    forged: int = 0
    impostors: int = 0
    verified: int = 0
    disputes: int = 0
    refereed: int = 0
    refuted: int = 0
    corrected: int = 0
    refused: int = 0
    quarantined: int = 0
    per_worker: dict[str, int] = dataclasses.field(default_factory=dict)


@dataclasses.dataclass
class _Flight:
    pending: dict[str, int]  # job id -> job index, until its result comes
    worker: str
    sent_at: float
    timeout_s: float
    answered: bool = False  # a valid result has come back
    error: str = ""


@dataclasses.dataclass
class _Batch:
    """One batch's jobs: which wait, how often each was tried and by whom, their results.

    Attributes:
        number: The batch's number (the second part of its query tags).
        waiting: Jobs waiting for a worker, in the order they go out.
        attempts: Per job, attempts that ended without a result.
        failed_by: Per job, the workers that failed it (or should not take it).
        results: Per job, its result once it has one.
        sizes: Per job, its document's bytes.
        open: Jobs without a result yet.
    """

    number: int = 0
    waiting: deque[int] = dataclasses.field(default_factory=deque)
    attempts: list[int] = dataclasses.field(default_factory=list)
    failed_by: list[set[str]] = dataclasses.field(default_factory=list)
    results: list[EvalResult | None] = dataclasses.field(default_factory=list)
    sizes: list[int] = dataclasses.field(default_factory=list)
    open: int = 0


@dataclasses.dataclass
class _Worker:
    """What the core knows of one worker (one record; the core's only other per-worker
    state is the two indexes it keeps with it: the live and the live proven workers).

    Attributes:
        zid: The Zenoh id of the session that announced it.
        live: Its liveliness token is up.
        proven: It has given a valid result (since this process announced it).
        busy: It has a query in flight.
        refused: It gets no more work (another protocol or simulator, or quarantined).
        queued: It is in an idle queue (the entry may be stale).
        timeouts_in_row: Queries it let time out since its last valid result.
        rest_until: When its rest ends (``None``: not resting).
        backoff: Its last rest after a query lost without a reply (``None``: none).
        batching: It said it serves version-2 (batch) requests.
        grouping: ... and version 3 (grouped replies).
        capacity: The batch size it asked for (0: none, the measures decide).
    """

    zid: str = ""
    live: bool = False
    proven: bool = False
    busy: bool = False
    refused: bool = False
    queued: bool = False
    timeouts_in_row: int = 0
    rest_until: float | None = None
    backoff: float | None = None
    batching: bool = False
    grouping: bool = False
    capacity: int = 0


class DispatchCore:
    """Which worker does which job of a batch; pure bookkeeping over explicit times.

    Args:
        policy: Timeouts, retries and back-off.
        name: This master's name, the first part of every query tag.
        notify: Receives a line of text for notable events (timeouts, refused workers).
        batches: Whether several jobs may go in one query (protocol version 2).
    """

    def __init__(self, policy: RetryPolicy, name: str,
                 notify: Callable[[str], None] = lambda line: None,
                 batches: bool = True) -> None:
        self.policy = policy
        self.batching = batches  # whether a query may carry several jobs
        self.name = name
        self.notify = notify
        self.stats = DispatchStats()
        self._batch_numbers = itertools.count(1)
        self._batch = _Batch()
        self._workers: dict[str, _Worker] = {}
        self._live: set[str] = set()  # index: the workers whose record says live
        self._proven_live: set[str] = set()  # index: ... live and proven
        self._timing_out = 0  # live workers with a timeout since their last valid result
        self._idle_proven: deque[str] = deque()
        self._idle_new: deque[str] = deque()
        self._reported: set[str] = set()  # forging sessions already reported (by Zenoh id)
        self._resting: list[tuple[float, int, str]] = []  # heap of (wake, seq, worker)
        self._rest_seq = itertools.count()
        self._flights: dict[str, _Flight] = {}
        self._answered: dict[str, int] = {}  # tag -> batch: answered, its end not yet seen
        self._queries = itertools.count(1)
        self._eval_s: float | None = None  # running average of one evaluation's wall time
        self._overhead_s: float | None = None  # least time of a query beyond its evaluation
        self._measures = 0

    # -- workers --------------------------------------------------------------------

    def _worker(self, name: str) -> _Worker:
        """The record of worker ``name`` (a new one the first time it is named)."""
        record = self._workers.get(name)
        if record is None:
            record = self._workers[name] = _Worker()
        return record

    def _set_live(self, name: str, live: bool) -> None:
        """Mark a worker live or not, keeping the indexes."""
        record = self._worker(name)
        if record.live == live:
            return
        record.live = live
        if live:
            self._live.add(name)
            if record.proven:
                self._proven_live.add(name)
            self._timing_out += record.timeouts_in_row > 0
        else:
            self._live.discard(name)
            self._proven_live.discard(name)
            self._timing_out -= record.timeouts_in_row > 0

    def _set_timeouts(self, name: str, count: int) -> None:
        """Set a worker's timeouts in a row, keeping the count of live ones timing out."""
        record = self._worker(name)
        if record.live:
            self._timing_out += (count > 0) - (record.timeouts_in_row > 0)
        record.timeouts_in_row = count

    @property
    def busy_workers(self) -> frozenset[str]:
        """Workers with a query in flight."""
        return frozenset(name for name, record in self._workers.items() if record.busy)

    @property
    def live_workers(self) -> frozenset[str]:
        """Workers whose liveliness token is up."""
        return frozenset(self._live)

    def worker_up(self, worker: str, zid: str = "") -> None:
        """A worker's token was declared (again) by session ``zid``: a fresh start for it.

        A second session claiming the id of a live worker is refused (and counted).
        """
        known = worker in self._workers
        record = self._worker(worker)
        if record.live and record.zid != zid:
            self.stats.impostors += 1
            self.notify(f"refusing a second session ({zid or '?'}) that claims worker id "
                        f"{worker}, held by {record.zid or '?'}")
            return
        if known and record.zid != zid:  # the same id, another process: no record yet
            self._set_live(worker, False)
            record.proven = record.batching = record.grouping = False
            record.capacity = 0
        record.zid = zid
        self._set_live(worker, True)
        record.rest_until = record.backoff = None
        self._set_timeouts(worker, 0)
        self._make_idle(worker)

    def worker_down(self, worker: str, zid: str = "") -> None:
        """A worker's token was withdrawn (it stopped, died or lost the router)."""
        record = self._workers.get(worker)
        if record is not None and record.zid == zid:
            self._set_live(worker, False)  # its queue entry, if any, is skipped when reached

    def serves_batches_at(self, tag: str, grouped: bool = False, capacity: int = 0) -> None:
        """The worker of query ``tag`` said it serves version-2 (batch) requests, with
        ``grouped`` version 3 (batches answered in grouped replies) as well, and with a
        ``capacity`` the batch size it takes."""
        flight = self._flights.get(tag)
        if flight is not None:
            record = self._worker(flight.worker)
            record.batching = True
            record.grouping = record.grouping or grouped
            record.capacity = capacity if self.batching else 0

    def _make_idle(self, worker: str) -> None:
        record = self._worker(worker)
        if self._available(record) and not record.queued:
            (self._idle_proven if record.proven else self._idle_new).append(worker)
            record.queued = True

    @staticmethod
    def _available(record: _Worker) -> bool:
        return (record.live and not record.busy and not record.refused
                and record.rest_until is None)

    def _rest(self, worker: str, until: float) -> None:
        self._worker(worker).rest_until = until
        heapq.heappush(self._resting, (until, next(self._rest_seq), worker))

    def _wake(self, now: float) -> None:
        while self._resting and self._resting[0][0] <= now:
            until, _seq, worker = heapq.heappop(self._resting)
            record = self._workers[worker]
            if record.rest_until == until:  # else a stale entry
                record.rest_until = None
                self._make_idle(worker)

    # -- a batch --------------------------------------------------------------------

    def start_batch(self, jobs: int, avoid: list[set[str]] | None = None,
                    sizes: list[int] | None = None) -> None:
        """Begin a batch of ``jobs`` jobs (the previous batch must be complete).

        Args:
            jobs: Number of jobs.
            avoid: Per job, workers that should not do it unless no other is live (a
                result being checked goes to another worker than the first).
            sizes: Per job, its document's bytes (bounds a query's jobs by ``BATCH_BYTES``).

        Raises:
            RuntimeError: When the previous batch still has open jobs.
        """
        if self._batch.open:
            raise RuntimeError("the previous batch is not complete")
        number = next(self._batch_numbers)
        self._batch = _Batch(number, deque(range(jobs)), [0] * jobs,
                             [set(a) for a in avoid] if avoid else [set() for _ in range(jobs)],
                             [None] * jobs, list(sizes) if sizes else [0] * jobs, jobs)
        self._flights = {}
        # Ends of answered queries older than the previous batch will not come any more.
        self._answered = {t: b for t, b in self._answered.items() if b >= number - 1}

    @property
    def done(self) -> bool:
        """Whether every job of the batch has its result."""
        return self._batch.open == 0

    @property
    def in_flight(self) -> int:
        """Queries sent and not yet ended."""
        return len(self._flights)

    def results(self) -> list[EvalResult]:
        """The batch's results, in job order.

        Raises:
            RuntimeError: When the batch is not complete.
        """
        if self._batch.open:
            raise RuntimeError(f"{self._batch.open} jobs still have no result")
        return [r for r in self._batch.results if r is not None]

    def queries(self, now: float) -> list[Query]:
        """Give waiting jobs to idle workers, proven ones first; the caller sends each
        query returned."""
        self._wake(now)
        sent: list[Query] = []
        if not self._batch.waiting or not (self._idle_proven or self._idle_new):
            return sent
        # Live workers without a timeout since their last valid result: while any is
        # live, a worker that timed out and never answered waits (a fake costs one query).
        healthy_live = len(self._live) > self._timing_out
        share = max(1, math.ceil(len(self._batch.waiting) / max(1, len(self._live))))
        for idle in (self._idle_proven, self._idle_new):
            kept: list[str] = []
            while self._batch.waiting and idle:
                worker = idle.popleft()
                record = self._workers[worker]
                record.queued = False
                if not self._available(record):
                    continue  # a stale entry: gone, busy, refused or resting since it queued
                suspect = record.timeouts_in_row > 0 and not record.proven
                index = None if suspect and healthy_live else self._job_for(worker)
                if index is None:  # every waiting job is better left to another worker
                    kept.append(worker)
                    continue
                indices = [index]
                limit, size = self._batch_size(worker), self._batch.sizes[index]
                room = BATCH_BYTES
                if record.capacity:  # as many as it asked for, whatever the others' share
                    room = max(BATCH_BYTES, limit * JOB_BYTES)
                else:
                    limit = min(limit, share)
                while len(indices) < limit and self._batch.waiting:
                    more = self._job_for(worker, room - size)
                    if more is None:
                        break
                    indices.append(more)
                    size += self._batch.sizes[more]
                ids = tuple(f"{self.name}:{self._batch.number}:{i}:{self._batch.attempts[i]}"
                            for i in indices)
                tag = ids[0] if len(ids) == 1 else \
                    f"{self.name}:{self._batch.number}:q{next(self._queries)}"
                timeout = self.policy.query_timeout_s * len(ids)
                self._flights[tag] = _Flight(dict(zip(ids, indices, strict=True)), worker,
                                             now, timeout)
                record.busy = True
                self.stats.sent += 1
                sent.append(Query(tag, worker, tuple(indices), ids, timeout,
                                  len(ids) > 1 and record.grouping))
            for worker in kept:
                self._make_idle(worker)
        return sent

    def _job_for(self, worker: str, room: int | None = None) -> int | None:
        """The first waiting job ``worker`` may take (see the module's rules); for a batch
        under way, only one whose document fits in ``room`` bytes (the first that does
        not ends the batch, so that jobs go in order)."""
        for position, index in enumerate(self._batch.waiting):
            if self._may_take(worker, index):
                if room is not None and self._batch.sizes[index] > room:
                    return None
                del self._batch.waiting[position]
                return index
            if room is not None:
                return None  # a batch takes jobs in order only (O(1) per job)
        return None

    def _batch_size(self, worker: str) -> int:
        """How many jobs the next query to ``worker`` carries (see the module's rules)."""
        record = self._worker(worker)
        if self.batching and record.capacity:
            return record.capacity
        if (not self.batching or not record.batching
                or self._measures < MIN_MEASURES
                or self._eval_s is None or self._overhead_s is None):
            return 1
        evaluation = max(self._eval_s, 1e-6)
        wanted = math.ceil(OVERHEAD_SHARE * self._overhead_s / evaluation)
        longest = max(1, int(BATCH_WALL_S / evaluation))
        return max(1, min(wanted, longest, MAX_BATCH))

    def _measure(self, flight: _Flight, result: EvalResult, now: float,
                 evaluated_s: float | None) -> None:
        """The running average of an evaluation's time, and the running minimum (rising
        slowly) of a query's overhead: its round trip beyond the evaluations its first
        reply covers (``evaluated_s``, else this one's), which queueing only lengthens."""
        evaluation = max(result.wall_seconds, 0.0)
        self._measures += 1
        self._eval_s = (evaluation if self._eval_s is None
                        else self._eval_s + SMOOTHING * (evaluation - self._eval_s))
        if not flight.answered:  # the first reply of a query: round trip + its evaluations
            covered = evaluation if evaluated_s is None else max(evaluated_s, 0.0)
            overhead = max(now - flight.sent_at - covered, 0.0)
            self._overhead_s = (overhead if self._overhead_s is None
                                else min(overhead, self._overhead_s * OVERHEAD_DRIFT))

    def _may_take(self, worker: str, index: int) -> bool:
        failed = self._batch.failed_by[index]
        if not failed:
            return True
        if worker in failed:
            return not self._others_live(failed)  # only when every live worker failed it
        if self._workers[worker].proven:
            return True
        # An unproven worker leaves it to a live proven worker that has not failed it.
        return len(self._proven_live) == sum(1 for w in failed if w in self._proven_live)

    def _others_live(self, failed: set[str]) -> bool:
        """Whether a live worker has not failed the job (O(failed), not O(live))."""
        return len(self._live) > sum(1 for w in failed if w in self._live)

    def reply(self, tag: str, reply_id: str, result: EvalResult,
              replier: str = "", now: float | None = None,
              evaluated_s: float | None = None) -> Completed | None:
        """A decoded reply arrived for query ``tag`` (``reply_id`` is the job id it
        carries, ``replier`` the Zenoh id Zenoh stamped on it, ``now`` when it came: it
        feeds the batch size; ``evaluated_s`` is the evaluation time the payload it came
        in covers, the whole group's for the first job of a grouped reply).

        A valid reply from the addressed worker's session completes its job at once; once
        every job of the query has its result, the worker takes the next query and the
        query's end, which follows, changes nothing. A reply stamped with any other
        session's id is refused.
        """
        taken = self._take(tag, reply_id, replier)
        if taken is None:
            return None
        flight, index = taken
        worker = flight.worker
        if now is not None:
            self._measure(flight, result, now, evaluated_s)
        flight.answered = True
        record = self._worker(worker)
        record.backoff = None
        self._set_timeouts(worker, 0)
        record.proven = True
        if record.live:
            self._proven_live.add(worker)
        self._release_if_answered(tag, flight)
        self.stats.per_worker[worker] = self.stats.per_worker.get(worker, 0) + 1
        return self._complete(index, result, worker)

    def _take(self, tag: str, reply_id: str, replier: str) -> tuple[_Flight, int] | None:
        """The flight and job index of an answer from the addressed worker's session;
        ``None`` (counted) for a foreign or late one."""
        flight = self._flights.get(tag)
        if flight is None or reply_id not in flight.pending:
            self.stats.ignored += 1
            return None
        if not self.from_addressed(tag, replier):
            return None
        return flight, flight.pending.pop(reply_id)

    def _release_if_answered(self, tag: str, flight: _Flight) -> None:
        """Once every job of a query is answered, its worker takes the next."""
        if not flight.pending:
            del self._flights[tag]
            self._worker(flight.worker).busy = False
            self._answered[tag] = self._batch.number
            self._make_idle(flight.worker)

    def refused(self, tag: str, reply_id: str, reason: str, replier: str = "") -> Completed | None:
        """Job ``reply_id`` of query ``tag`` came back ``refused`` (the worker's engine does
        not simulate it as asked): a failed attempt by that worker, the job sent on at once
        to another (see the module's rules).

        Returns:
            The job's failure, once every live worker has refused or failed it and its
            retries are used up; else ``None``.
        """
        taken = self._take(tag, reply_id, replier)
        if taken is None:
            return None
        flight, index = taken
        worker = flight.worker
        flight.answered = True  # it is alive and answering: not a lost query
        self.stats.refused += 1
        self._release_if_answered(tag, flight)
        return self._failed_attempt(index, worker, flight, False, f"refused: {reason}",
                                    Status.REFUSED)

    def worker_of(self, tag: str) -> str:
        """The worker query ``tag`` went to (``""``: not in flight)."""
        flight = self._flights.get(tag)
        return flight.worker if flight is not None else ""

    def from_addressed(self, tag: str, replier: str) -> bool:
        """Whether a reply to query ``tag`` comes from the session of the worker it was
        sent to (by the Zenoh id stamped on it); refuses and counts any other.

        Unknown tags pass (they are ignored later); so do replies without a replier id
        (Zenoh's own, such as a query's timeout: no remote session can send one) and
        workers announced without a Zenoh id (tests driving the core directly).
        """
        flight = self._flights.get(tag)
        if flight is None or not replier:  # no replier: the local session's own (a timeout)
            return True
        expected = self._worker(flight.worker).zid
        if not expected or replier == expected:
            return True
        self.stats.forged += 1
        if replier not in self._reported:
            self._reported.add(replier)
            self.notify(f"refusing a reply for worker {flight.worker} from another session "
                        f"({replier or '?'}): only {expected} may answer it")
        return False

    def abandon(self) -> None:
        """Give the batch up: forget its waiting jobs and queries (their late events are
        then ignored), so that another batch may start."""
        self._batch.waiting.clear()
        self._flights.clear()
        self._answered.clear()
        for record in self._workers.values():
            record.busy = False
        for worker in list(self._live):
            self._make_idle(worker)
        self._batch.open = 0

    def quarantine(self, worker: str, reason: str) -> None:
        """Give ``worker`` no more work (its results were outvoted or refuted), and say so."""
        if worker and not self._worker(worker).refused:
            self._worker(worker).refused = True
            self.stats.quarantined += 1
            self.notify(f"quarantining worker {worker}: {reason}")

    def bad_reply(self, tag: str, error: str, refuse_worker: bool = False) -> None:
        """A reply that is not a usable result (an error reply, an unreadable payload).

        Args:
            tag: The query it answered.
            error: What was wrong (kept as the reason should the job fail for good).
            refuse_worker: The worker cannot serve this master (it speaks another protocol,
                or simulates on another MuJoCo or numpy): give it no more work.
        """
        flight = self._flights.get(tag)
        if flight is None:
            self.stats.ignored += 1
            return
        flight.error = error
        if refuse_worker and not self._worker(flight.worker).refused:
            self._worker(flight.worker).refused = True
            self.notify(f"refusing worker {flight.worker}: {error}")

    def ended(self, tag: str, now: float) -> list[Completed]:
        """Query ``tag`` ended; each of its jobs without a valid reply is a failed attempt.

        Returns:
            The failure results of the jobs that have used up their retries (the others
            wait for another worker); none when every job had its result.
        """
        flight = self._flights.pop(tag, None)
        if flight is None:
            if self._answered.pop(tag, None) is None:
                self.stats.ignored += 1  # not a query of ours in flight
            return []
        worker = flight.worker
        record = self._worker(worker)
        record.busy = False
        timed_out = now - flight.sent_at >= flight.timeout_s - TIMEOUT_TOLERANCE_S
        if timed_out:
            self.stats.timeouts += 1
            # A worker that let a query time out may be hung (or a fake that never
            # answers): rest it for one timeout, doubling with each timeout in a row.
            in_row = record.timeouts_in_row + 1
            self._set_timeouts(worker, in_row)
            self._rest(worker, now + self.policy.query_timeout_s * min(8, 2 ** (in_row - 1)))
            self.notify(f"worker {worker} did not answer in {flight.timeout_s:g} s; "
                        f"resubmitting")
        elif flight.answered:
            self._make_idle(worker)  # it answered, then stopped: a batch cut short
        else:
            # Ended with no reply: the worker died, or the route is down (a router
            # restart). Rest it, doubling each time, so that attempts are not spent while
            # the network recovers; a re-declared token ends the rest at once.
            rest = self.policy.rest_after_loss(record.backoff)
            record.backoff = rest
            self._rest(worker, now + rest)
        if not flight.error and not timed_out:  # no reply (a bad one was dealt with)
            self.stats.lost += 1
            gone = ("dropped off (its token is gone)" if not record.live else
                    "ended a query without a reply (it died, or the route is down)")
            self.notify(f"worker {worker} {gone}; resubmitting its job"
                        + ("s" if len(flight.pending) > 1 else ""))
        failures = []
        for index in reversed(list(flight.pending.values())):  # they wait in their order
            failure = self._failed_attempt(index, worker, flight, timed_out)
            if failure is not None:
                failures.append(failure)
        return failures

    def _failed_attempt(self, index: int, worker: str, flight: _Flight, timed_out: bool,
                        why: str = "", status: Status | None = None) -> Completed | None:
        """Job ``index`` went without a result from ``worker`` (``why``, where it said):
        resubmit it or fail it (with ``status``, where given)."""
        self._batch.attempts[index] += 1
        failed = self._batch.failed_by[index]
        failed.add(worker)
        if self._batch.attempts[index] <= self.policy.retries or self._others_live(failed):
            self.stats.resubmitted += 1
            self._batch.waiting.appendleft(index)
            return None
        reason = why or flight.error or (f"worker {worker} did not answer in "
                                  f"{flight.timeout_s:g} s" if timed_out else
                                  f"worker {worker} ended the query without a reply")
        failure = EvalResult.failure(
            status or (Status.TIMEOUT if timed_out else Status.ERROR),
            f"no result after {self._batch.attempts[index]} attempts (last: {reason})")
        return self._complete(index, failure, "")

    def _complete(self, index: int, result: EvalResult, worker: str) -> Completed:
        self._batch.results[index] = result
        self._batch.open -= 1
        return Completed(index, result, worker)

    def wait_time(self, now: float, longest: float) -> float:
        """How long the shell may wait for an event before the next worker wakes."""
        soonest = self._resting[0][0] - now if self._resting else longest
        return max(0.01, min(soonest, longest))
