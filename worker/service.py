"""The worker's thin Zenoh adapter around the pure evaluation of every problem it knows.

``snakebot.worker.side.evaluate_document`` does the work; a request names its problem
(default ``snakebot``).

A worker declares its own queryable ``<prefix>/worker/<id>/eval`` and then its liveliness
token ``<prefix>/worker/<id>/<zid>`` (its session's Zenoh id), and answers every query with
one reply per job (one for a version-1 request, one per job of a version-2 batch, each sent
as soon as its job is done) or, for a version-3 batch, grouped replies (what is done, at
least every ``GROUP_FLUSH_S``, and at the end), an error status for anything it cannot
read. Queries are taken from Zenoh's FIFO channel on one thread: one evaluation at a time,
as the master's credit (one query per worker) expects. A worker on the batch engine
(``worker.engine = "warp"``, :class:`~snakebot.worker.warp_engine.WarpEngine`) simulates a
query's whole batch at once and says so in its replies: its engine and its capacity.

Stopping: :meth:`WorkerService.stop` lets the evaluation under way finish and be answered,
then withdraws the liveliness token and the queryable.
"""

from __future__ import annotations

import hashlib
import queue
import threading
import time
from collections.abc import Collection, Iterator, Mapping
from typing import TYPE_CHECKING, Any

import zenoh

from snakebot.common.config import ConfigError, section_from_mapping
from snakebot.common.genotype import GenotypeLimits
from snakebot.common.mjcf_rules import ASSET_NAME, MAX_MODEL_BYTES
from snakebot.common.protocol import (
    GROUP_FLUSH_S,
    GROUP_VERSION,
    JOB_BYTES,
    PREFIX,
    ProtocolError,
    asset_key,
    bad_request,
    decode_requests,
    encode_grouped_reply,
    encode_reply,
    job_ids_of,
    worker_eval_key,
    worker_token_key,
)
from snakebot.common.provenance import simulator
from snakebot.common.result import EvalResult, Status
from snakebot.common.settings import Settings
from snakebot.common.transport import direct_callback
from snakebot.problems import DEFAULT as DEFAULT_PROBLEM
from snakebot.problems import problem_named
from snakebot.worker.memory import (
    LARGE_PAYLOAD_BYTES,
    return_freed_memory,
    return_freed_memory_soon,
)
from snakebot.worker.side import WorkerModels, evaluate_document

if TYPE_CHECKING:
    from snakebot.worker.warp_engine import WarpEngine

REQUEST_OVERHEAD_BYTES = MAX_MODEL_BYTES + 65_536  # beyond its genotype: a user's model too
ASSET_TIMEOUT_S = 30.0  # to get one bundle asset from the master
ENGINE = simulator()  # what every reply says this worker simulates with


def sim_from_request(sim_map: Mapping[str, Any], problem: str = DEFAULT_PROBLEM) -> Settings:
    """The evaluation settings of a request: the problem's defaults with its ``sim`` keys.

    Raises:
        ConfigError: On an unknown problem or key, a value out of its bounds, or a trial
            over the physics-step bounds (``snakebot.common.settings``).
    """
    try:
        known = problem_named(problem)
    except KeyError as exc:
        raise ConfigError(str(exc.args[0])) from None
    return section_from_mapping(known.settings_type, sim_map, known.settings_section)


class SimMapCache:
    """Requests' ``sim_map``s already checked, so repeated settings cost a lookup."""

    def __init__(self, capacity: int = 64) -> None:
        self._capacity = capacity
        self._checked: dict[tuple[object, ...], Settings] = {}

    def get(self, sim_map: Mapping[str, Any], problem: str = DEFAULT_PROBLEM) -> Settings:
        """The settings of a request's ``sim_map`` (see :func:`sim_from_request`).

        Raises:
            ConfigError: As :func:`sim_from_request`.
        """
        try:
            key = (problem, *sorted(sim_map.items()))
            hash(key)
        except TypeError:  # unhashable values (lists...): check them every time
            return sim_from_request(sim_map, problem)
        settings = self._checked.get(key)
        if settings is None:
            settings = sim_from_request(sim_map, problem)
            if len(self._checked) >= self._capacity:
                self._checked.clear()
            self._checked[key] = settings
        return settings


def reply_payloads(payload: bytes, worker_id: str, models: WorkerModels,
                   limits: GenotypeLimits, wall_limit_s: float,
                   sim_maps: SimMapCache | None = None,
                   flush_s: float = GROUP_FLUSH_S,
                   batch_engine: WarpEngine | None = None) -> Iterator[bytes]:
    """The replies to one request payload (pure: no Zenoh), never raising: one per job,
    each yielded as its job is done (a version-2 batch gets one per job, in order), or
    for a version-3 batch grouped replies of the jobs done since the last one, yielded
    once ``flush_s`` has passed since it (or the batch began) and after the last job.

    Args:
        payload: The query payload as received (untrusted).
        worker_id: This worker's id, echoed in each reply.
        models: The worker's compiled models.
        limits: Genotype document bounds (a whole batch must fit ``max_bytes`` too).
        wall_limit_s: Wall-clock bound of one evaluation.
        sim_maps: Checked ``sim_map``s of earlier requests.
        flush_s: Longest a version-3 batch holds a finished job's result back (0: a
            grouped reply per job).
        batch_engine: Simulate the whole batch at once on this engine (its replies name
            it and its capacity; a batch may then carry ``JOB_BYTES`` a job).

    Yields:
        The msgpack reply payloads; a request that cannot be read gets one
        ``bad_request`` reply per job id that can be read (or one with an empty id). A batch
        stops once it has run for ``wall_limit_s`` (its later jobs get no reply: the master
        resubmits them), so that one query costs at most about one evaluation's bound.
    """
    engine = ENGINE if batch_engine is None else batch_engine.name
    capacity = 0 if batch_engine is None else batch_engine.capacity

    def refused(error: str) -> Iterator[bytes]:
        for job_id in job_ids_of(payload) or [""]:
            yield encode_reply(job_id, bad_request(error), worker_id, engine=engine,
                               capacity=capacity)

    bound = max(limits.max_bytes, capacity * JOB_BYTES) + REQUEST_OVERHEAD_BYTES
    if len(payload) > bound:
        yield from refused(f"a request of {len(payload):,} bytes is over this worker's bound "
                           f"of {bound:,} (genotype.max_bytes, or its capacity x "
                           f"{JOB_BYTES:,}, plus {REQUEST_OVERHEAD_BYTES:,})")
        return
    try:
        version, requests = decode_requests(payload)
        sim = (sim_maps or SimMapCache()).get(requests[0].sim, requests[0].problem)
        problem = problem_named(requests[0].problem)  # known: its settings were read
    except (ProtocolError, ConfigError) as exc:
        yield from refused(str(exc))
        return
    except Exception as exc:  # whatever a hostile payload provokes is its own fault
        yield from refused(f"{type(exc).__name__}: {exc}")
        return
    if batch_engine is not None:
        results = batch_engine.evaluate_documents(
            [r.genotype for r in requests], sim, models.side(problem)[1], limits, wall_limit_s)
        if version == GROUP_VERSION:
            yield encode_grouped_reply([(r.id, result) for r, result in
                                        zip(requests, results, strict=True)],
                                       worker_id, engine, capacity)
            return
        for request, result in zip(requests, results, strict=True):
            yield encode_reply(request.id, result, worker_id, version, engine=engine,
                               capacity=capacity)
        return
    batch_started = flushed = time.monotonic()
    held: list[tuple[str, EvalResult]] = []  # a version-3 batch's results not yet sent
    for number, request in enumerate(requests):
        if number and time.monotonic() - batch_started > wall_limit_s:
            break  # a batch may cost one evaluation's wall bound: the rest go unanswered,
            # and the master resubmits them (a hostile batch of 256 costs no more)
        started = time.monotonic()
        try:
            result = evaluate_document(request.genotype, problem, sim, models, limits,
                                       wall_limit_s)
        except Exception as exc:  # a worker never dies of its input: report and serve on
            result = EvalResult.failure(Status.ERROR, f"{type(exc).__name__}: {exc}",
                                        wall_seconds=time.monotonic() - started)
        if version != GROUP_VERSION:
            yield encode_reply(request.id, result, worker_id, version, engine=ENGINE)
            continue
        held.append((request.id, result))
        if time.monotonic() - flushed >= flush_s:
            yield encode_grouped_reply(held, worker_id, ENGINE)
            held, flushed = [], time.monotonic()
    if held:
        yield encode_grouped_reply(held, worker_id, ENGINE)


def handle_payload(payload: bytes, worker_id: str, models: WorkerModels,
                   limits: GenotypeLimits, wall_limit_s: float,
                   sim_maps: SimMapCache | None = None) -> bytes:
    """The reply to a single (version-1) request payload, never raising; for a batch,
    its first reply (see :func:`reply_payloads`)."""
    return next(reply_payloads(payload, worker_id, models, limits, wall_limit_s, sim_maps))


class WorkerService:
    """Serves evaluation queries on an open session until stopped.

    Zenoh's callback only queues each query; :meth:`serve` answers them one at a time on
    its own thread. :meth:`stop` queues a sentinel: the evaluation under way finishes and
    is answered, then the token and the queryable are undeclared (leaving their ``with``
    blocks). Queries still queued behind the sentinel are dropped unanswered, which a
    master sees as "no reply" and resubmits elsewhere.

    Args:
        session: An open Zenoh session (the caller closes it).
        worker_id: This worker's id (one key chunk).
        limits: Genotype document bounds.
        wall_limit_s: Wall-clock bound of one evaluation.
        prefix: First key chunk.
        batch_engine: Simulate each query's batch at once on this engine (a warp worker).
    """

    def __init__(self, session: zenoh.Session, worker_id: str,
                 limits: GenotypeLimits = GenotypeLimits(), wall_limit_s: float = 30.0,
                 prefix: str = PREFIX, batch_engine: WarpEngine | None = None) -> None:
        self._session = session
        self.worker_id = worker_id
        self._limits = limits
        self._wall_limit_s = wall_limit_s
        self._prefix = prefix
        self._models = WorkerModels(fetch_assets=self._fetch_assets)
        self._sim_maps = SimMapCache()
        self._batch_engine = batch_engine
        self._queries: queue.Queue[zenoh.Query | None] = queue.Queue()
        self.served = 0

    def serve(self, ready: threading.Event | None = None) -> None:
        """Declare the queryable, then the token, and answer queries until stopped."""
        with self._session.declare_queryable(worker_eval_key(self.worker_id, self._prefix),
                                             direct_callback(self._queries.put)), \
                self._session.liveliness().declare_token(
                    worker_token_key(self.worker_id, str(self._session.zid()), self._prefix)):
            if ready is not None:
                ready.set()
            trim_due = False  # a large request's pages, once Zenoh has let go of them
            while (query := self._queries.get()) is not None:
                if trim_due:
                    return_freed_memory()
                with query:  # the final reply goes out when the query is dropped
                    size = self._answer(query)
                del query  # its payload too, before the memory is handed back
                trim_due = size >= LARGE_PAYLOAD_BYTES
                if trim_due:
                    return_freed_memory_soon()
                self.served += 1
        while not self._queries.empty():  # after the queryable is gone: drop the rest
            leftover = self._queries.get_nowait()
            if leftover is not None:
                leftover.drop()

    def _answer(self, query: zenoh.Query) -> int:
        """Reply to one query; the size of its payload."""
        payload = query.payload.to_bytes() if query.payload is not None else b""
        for reply in reply_payloads(payload, self.worker_id, self._models, self._limits,
                                    self._wall_limit_s, self._sim_maps,
                                    batch_engine=self._batch_engine):
            query.reply(query.key_expr, reply)  # each job's result as soon as it is done
        return len(payload)

    def _fetch_assets(self, names: Collection[str]) -> dict[str, bytes]:
        """Bundle assets this worker lacks, asked of the masters by name; those that came
        back with the hash their name carries (the others are left out)."""
        fetched: dict[str, bytes] = {}
        for name in names:
            if not ASSET_NAME.fullmatch(name):
                continue
            for reply in self._session.get(asset_key(name, self._prefix),
                                           timeout=ASSET_TIMEOUT_S):
                if reply.ok is None:
                    continue
                data = reply.ok.payload.to_bytes()
                if hashlib.sha256(data).hexdigest() == name[:64]:
                    fetched[name] = data
                    break
        return fetched

    def stop(self) -> None:
        """Finish the current evaluation, then undeclare and return from :meth:`serve`."""
        self._queries.put(None)
