"""The evaluation protocol between masters and workers (msgpack over Zenoh queries).

See docs/protocol.md. Key expressions::

    snakebot/worker/<id>/eval   a worker's queryable (one per worker)
    snakebot/worker/<id>        its liveliness token, declared after the queryable

Request payload, version 1: a msgpack map ``{"v": 1, "id": str, "genotype": str, "sim":
{..}, "problem": str}``; version 2 (a batch): ``{"v": 2, "jobs": [[id, genotype], ...],
"sim": {..}, "problem": str}``, one to :data:`MAX_BATCH_JOBS` jobs sharing their settings;
version 3 is the same batch, answered by grouped replies.
Reply payload: a msgpack map ``{"v", "id", "status", "fitness", "displacement_m",
"heading_deg", "sim_seconds", "wall_seconds", "worker", "error", "versions"}``, one reply per
job (a version-2 batch gets one reply per job, each sent as its job finishes, on the same
query), its ``v`` the request's; a version-3 batch gets grouped replies ``{"v": 3,
"worker", "versions", "replies": [{"id", "status", ...}, ...]}``, each carrying the jobs
done since the previous one (at most :data:`GROUP_FLUSH_S` of work apart, and the last job).
``engine`` (optional; absent from older workers) names what decides the worker's trials
(``"mujoco 4.0.1, numpy 2.4.6"``): a master refuses a worker whose engine differs from its
own, since their trials differ (a run with ``run.engine = "warp"`` takes MuJoCo Warp
workers too, whose engine is ``"mujoco-warp ... + "`` its own). ``capacity`` (optional)
is the most jobs a batch worker takes in one query (a warp worker's worlds): a master
sends it batches of that size from then on. ``versions`` lists the request versions the
worker serves: a master sends batches only to a worker whose reply said it serves version 2 or 3
(negotiation), so workers and masters of any age work together. A worker answers every
query (status ``bad_request`` for a request it cannot read); only a dead or hung worker is
silent.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Collection, Mapping, Sequence
from typing import Any

import msgpack

from snakebot.common.result import EvalResult, Status

VERSION = 1  # single requests; every worker serves them
BATCH_VERSION = 2  # a batch, one reply per job
GROUP_VERSION = 3  # a batch answered with grouped replies
VERSIONS = (VERSION, BATCH_VERSION, GROUP_VERSION)
GROUP_FLUSH_S = 0.25  # a worker sends what it has done at least this often
MAX_BATCH_JOBS = 8192  # a warp worker's largest batch (worker.worlds)
JOB_BYTES = 8192  # a batch of n jobs may carry n x this of documents (beyond 1 MB)
PREFIX = "snakebot"
MAX_ID_LENGTH = 200
REPLY_FIELDS = ("id", "status", "fitness", "displacement_m", "heading_deg", "sim_seconds",
                "wall_seconds", "worker", "error")
_REPLY_KEYS = frozenset(REPLY_FIELDS)
_GROUPED_KEYS = _REPLY_KEYS - {"worker"}  # the worker is named once, in the envelope
_ADVERTISED = list(VERSIONS)
_OLDEST = [VERSION]


AssetFetch = Callable[[Collection[str]], Mapping[str, bytes]]
"""A worker's means to get bundle assets it lacks from the master, by name (those it got)."""


class ProtocolError(ValueError):
    """A payload that does not follow the protocol; the message says how."""



def _packed(message: Mapping[str, Any]) -> bytes:
    """A message as msgpack bytes."""
    payload: bytes = msgpack.packb(message, use_bin_type=True)
    return payload

def worker_token_key(worker_id: str, zid: str, prefix: str = PREFIX) -> str:
    """The liveliness token key of a worker: its id and its session's Zenoh id.

    The Zenoh id is what Zenoh itself stamps on every reply (``Reply.replier_id``), so a
    master accepts a reply only from the session that announced the worker it addressed.
    """
    return f"{prefix}/worker/{worker_id}/{zid}"


def worker_eval_key(worker_id: str, prefix: str = PREFIX) -> str:
    """The queryable key of a worker."""
    return f"{prefix}/worker/{worker_id}/eval"


def asset_key(name: str, prefix: str = PREFIX) -> str:
    """The key a master answers a bundle asset on: its content-addressed name (a worker
    that lacks an asset a request's model names asks for it there, once)."""
    return f"{prefix}/assets/{name}"


def assets_selector(prefix: str = PREFIX) -> str:
    """The key expression of every bundle asset a master serves."""
    return f"{prefix}/assets/*"


def worker_tokens_selector(prefix: str = PREFIX) -> str:
    """The key expression matching every worker's liveliness token."""
    return f"{prefix}/worker/*/*"


def worker_id_from_token(key: str, prefix: str = PREFIX) -> tuple[str, str] | None:
    """The (worker id, Zenoh id) of a liveliness token key, or ``None`` if it is not one."""
    head = f"{prefix}/worker/"
    if not key.startswith(head):
        return None
    parts = key[len(head):].split("/")
    if len(parts) != 2 or not parts[0] or not valid_zid(parts[1]):
        return None
    return parts[0], parts[1]


def valid_zid(text: str) -> bool:
    """Whether ``text`` is a Zenoh id as Zenoh prints it: 1 to 32 lowercase hex digits."""
    return 0 < len(text) <= 32 and all(c in "0123456789abcdef" for c in text)


def valid_key_chunk(text: str) -> bool:
    """Whether ``text`` can be one chunk of a Zenoh key: no '/', wildcards or spaces."""
    return (0 < len(text) <= MAX_ID_LENGTH and not any(c in text for c in "/*$?#@ ")
            and text.isprintable())


def valid_worker_id(worker_id: str) -> bool:
    """Whether an id can name a worker (one key chunk, no wildcards)."""
    return valid_key_chunk(worker_id)


@dataclasses.dataclass(frozen=True)
class Request:
    """One evaluation request.

    Attributes:
        id: Tag chosen by the master; the reply carries it back.
        genotype: The genotype XML text (validated by the worker).
        sim: Evaluation settings for this request (the problem's settings keys, ``[sim]``
            for the Snakebot; may be empty).
        problem: The problem the genotype belongs to (``snakebot`` when a request does not
            say: requests of older masters stay valid).
    """

    id: str
    genotype: str
    sim: Mapping[str, Any]
    problem: str = "snakebot"


_MSGPACK_ERRORS = (msgpack.ExtraData, msgpack.FormatError, msgpack.StackError, ValueError,
                   TypeError)


def _load(payload: bytes) -> Any:
    return msgpack.unpackb(payload, raw=False, strict_map_key=True, max_str_len=16_000_000,
                           max_bin_len=16_000_000, max_array_len=100_000, max_map_len=10_000)


def _unpack(payload: bytes, what: str, versions: tuple[int, ...] = (VERSION,)
            ) -> dict[str, Any]:
    try:
        data = _load(payload)
    except _MSGPACK_ERRORS as exc:
        raise ProtocolError(f"{what} is not valid msgpack: {exc}") from None
    if not isinstance(data, dict):
        raise ProtocolError(f"{what} is not a msgpack map (got {type(data).__name__})")
    version = data.get("v")
    if isinstance(version, bool) or version not in versions:
        raise ProtocolError(f"{what} has protocol version {version!r}; this side speaks "
                            f"version {' or '.join(map(str, versions))}")
    return data


def encode_request(request: Request) -> bytes:
    """The msgpack payload of a request."""
    return _packed({"v": VERSION, "id": request.id, "genotype": request.genotype,
                          "sim": dict(request.sim), "problem": request.problem})


def encode_batch_request(jobs: Sequence[tuple[str, str]], sim: Mapping[str, Any],
                         problem: str = "snakebot", version: int = BATCH_VERSION) -> bytes:
    """The msgpack payload of a batch request: ``jobs`` as (id, genotype) pairs, version 2
    (a reply per job) or 3 (grouped replies)."""
    if version not in (BATCH_VERSION, GROUP_VERSION):
        raise ValueError(f"a batch is a version-2 or version-3 request, not version {version}")
    return _packed({"v": version, "jobs": [list(job) for job in jobs],
                          "sim": dict(sim), "problem": problem})


def _checked(request_id: Any, genotype: Any, sim: Any, problem: Any) -> Request:
    if not isinstance(request_id, str) or len(request_id) > MAX_ID_LENGTH:
        raise ProtocolError(f"request id must be a string of at most {MAX_ID_LENGTH} "
                            f"characters, got {type(request_id).__name__}")
    if not isinstance(genotype, str):
        raise ProtocolError(f"request genotype must be XML text, got {type(genotype).__name__}")
    if not isinstance(sim, dict) or not all(isinstance(k, str) for k in sim):
        raise ProtocolError("request sim must be a map of [sim] keys")
    if not isinstance(problem, str) or len(problem) > 64:
        raise ProtocolError("request problem must be a problem's name")
    return Request(id=request_id, genotype=genotype, sim=sim, problem=problem)


def decode_request(payload: bytes) -> Request:
    """Read a version-1 request payload.

    Raises:
        ProtocolError: When the payload is not a version-1 request.
    """
    data = _unpack(payload, "request")
    return _checked(data.get("id"), data.get("genotype"), data.get("sim", {}),
                    data.get("problem", "snakebot"))


def decode_requests(payload: bytes) -> tuple[int, list[Request]]:
    """Read a request payload of either version: its version and its jobs (one for
    version 1), in order.

    Raises:
        ProtocolError: When the payload is neither a version-1 request nor a batch of 1 to
            ``MAX_BATCH_JOBS`` well-formed jobs with distinct ids.
    """
    data = _unpack(payload, "request", VERSIONS)
    sim, problem = data.get("sim", {}), data.get("problem", "snakebot")
    version = data["v"]
    if version == VERSION:
        return VERSION, [_checked(data.get("id"), data.get("genotype"), sim, problem)]
    jobs = data.get("jobs")
    if not isinstance(jobs, list) or not 0 < len(jobs) <= MAX_BATCH_JOBS:
        raise ProtocolError(f"a version-{version} request needs 1 to {MAX_BATCH_JOBS} jobs")
    if not all(isinstance(job, list) and len(job) == 2 for job in jobs):
        raise ProtocolError(f"each job of a version-{version} request is an [id, genotype] "
                            f"pair")
    requests = [_checked(job[0], job[1], sim, problem) for job in jobs]
    if len({r.id for r in requests}) != len(requests):
        raise ProtocolError(f"the jobs of a version-{version} request need distinct ids")
    return version, requests


def job_ids_of(payload: bytes) -> list[str]:
    """Best-effort ids of the jobs of a payload that may not decode (for error replies):
    a version-1 request's id, a batch's readable job ids, else none."""
    try:
        data = _load(payload)
    except _MSGPACK_ERRORS:
        return []
    if not isinstance(data, dict):
        return []
    if isinstance(data.get("id"), str):
        return [data["id"][:MAX_ID_LENGTH]]
    jobs = data.get("jobs")
    if not isinstance(jobs, list):
        return []
    return [job[0][:MAX_ID_LENGTH] for job in jobs[:MAX_BATCH_JOBS]
            if isinstance(job, list) and job and isinstance(job[0], str)]


def request_id_of(payload: bytes) -> str:
    """Best-effort id of a payload that may not decode (for error replies), else ``""``."""
    ids = job_ids_of(payload)
    return ids[0] if ids else ""


def encode_reply(request_id: str, result: EvalResult, worker: str,
                 version: int = VERSION, versions: Sequence[int] = VERSIONS,
                 engine: str = "", capacity: int = 0) -> bytes:
    """The msgpack payload of a reply (to a request of ``version``), with the request
    versions this worker serves (all of this module's unless it says fewer), its
    simulator (``engine``) and its batch capacity (each left out when empty)."""
    return _packed({"v": version, "id": request_id, "worker": worker,
                          **result.summary(), "versions": list(versions),
                          **_envelope(engine, capacity)})


def _envelope(engine: str, capacity: int) -> dict[str, Any]:
    return {**({"engine": engine} if engine else {}),
            **({"capacity": capacity} if capacity else {})}


def encode_grouped_reply(results: Sequence[tuple[str, EvalResult]], worker: str,
                         engine: str = "", capacity: int = 0) -> bytes:
    """The msgpack payload of a grouped reply (to a version-3 batch): the results of
    ``results``' (job id, result) pairs, in order, under one envelope (with the worker's
    simulator, ``engine``, and its batch capacity, where given)."""
    return _packed({"v": GROUP_VERSION, "worker": worker, "versions": list(VERSIONS),
                          **_envelope(engine, capacity),
                          "replies": [{"id": job_id, **result.summary()}
                                      for job_id, result in results]})


@dataclasses.dataclass(frozen=True)
class Reply:
    """A decoded reply: the request id, the worker that answered, the result, the
    request versions the worker serves (``(1,)`` for workers that do not say), its
    simulator (``""`` for workers that do not say) and its batch capacity (0: none said)."""

    id: str
    worker: str
    result: EvalResult
    versions: tuple[int, ...] = (VERSION,)
    engine: str = ""
    capacity: int = 0


def _engine_of(data: Mapping[str, Any]) -> str:
    engine = data.get("engine", "")
    if not isinstance(engine, str) or len(engine) > MAX_ID_LENGTH:
        raise ProtocolError(f"a reply's engine is text of at most {MAX_ID_LENGTH} characters")
    return engine


def _capacity_of(data: Mapping[str, Any]) -> int:
    capacity = data.get("capacity", 0)
    if isinstance(capacity, bool) or not isinstance(capacity, int) \
            or not 0 <= capacity <= MAX_BATCH_JOBS:
        raise ProtocolError(f"a reply's capacity is a whole number of 0 to {MAX_BATCH_JOBS} "
                            f"jobs")
    return capacity


def _versions_of(served: Any) -> tuple[int, ...]:
    if served == _ADVERTISED:
        return VERSIONS
    if isinstance(served, list):
        return tuple(v for v in served if v in VERSIONS and not isinstance(v, bool)) \
            or (VERSION,)
    return (VERSION,)


def _reply_of(fields: Mapping[str, Any], worker: Any, versions: tuple[int, ...],
              engine: str, capacity: int = 0) -> Reply:
    """One job's reply from its fields (a map already known to hold the reply keys)."""
    try:
        result = EvalResult.from_summary(fields)
    except ValueError as exc:
        raise ProtocolError(f"reply fields are malformed: {exc}") from None
    if not (math.isfinite(result.fitness) and math.isfinite(result.displacement_m)
            and math.isfinite(result.heading_deg)):
        raise ProtocolError("reply carries non-finite numbers")
    return Reply(id=str(fields["id"]), worker=str(worker), result=result, versions=versions,
                 engine=engine, capacity=capacity)


def decode_reply(payload: bytes) -> Reply:
    """Read a reply payload of one job (version 1 or 2).

    Raises:
        ProtocolError: When the payload is not a one-job reply (a grouped reply included:
            read those with :func:`decode_replies`).
    """
    return _single_reply(_unpack(payload, "reply", (VERSION, BATCH_VERSION)))


def _single_reply(data: dict[str, Any]) -> Reply:
    if not data.keys() >= _REPLY_KEYS:
        missing = [f for f in REPLY_FIELDS if f not in data]
        raise ProtocolError(f"reply lacks {', '.join(missing)}")
    return _reply_of(data, data["worker"], _versions_of(data.get("versions", _OLDEST)),
                     _engine_of(data), _capacity_of(data))


def decode_replies(payload: bytes) -> list[Reply]:
    """Read a reply payload of any version: its jobs' replies, in order (one for versions
    1 and 2, one to :data:`MAX_BATCH_JOBS` for a grouped reply).

    Raises:
        ProtocolError: When the payload is not a reply, or any job of a grouped reply is
            malformed (the whole payload is refused).
    """
    data = _unpack(payload, "reply", VERSIONS)
    if data["v"] != GROUP_VERSION:
        return [_single_reply(data)]
    entries, worker = data.get("replies"), data.get("worker")
    if not isinstance(entries, list) or not 0 < len(entries) <= MAX_BATCH_JOBS:
        raise ProtocolError(f"a grouped reply holds 1 to {MAX_BATCH_JOBS} replies")
    if not isinstance(worker, str):
        raise ProtocolError("a grouped reply names its worker")
    versions, engine = _versions_of(data.get("versions", _OLDEST)), _engine_of(data)
    capacity = _capacity_of(data)
    replies = []
    for entry in entries:
        if not isinstance(entry, dict) or not entry.keys() >= _GROUPED_KEYS:
            raise ProtocolError(f"each entry of a grouped reply is a map of "
                                f"{', '.join(f for f in REPLY_FIELDS if f != 'worker')}")
        replies.append(_reply_of(entry, worker, versions, engine, capacity))
    return replies


def bad_request(error: str) -> EvalResult:
    """The result a worker returns for a request it cannot read."""
    return EvalResult.failure(Status.BAD_REQUEST, error)
