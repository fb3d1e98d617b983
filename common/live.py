"""The live key space: what masters and campaigns publish for dashboards (docs/dashboard.md).

Everything here is read-only for its readers: a master *puts* what a dashboard shows, a
dashboard only subscribes; nothing a dashboard does reaches a run. Keys (``P`` is
``transport.key_prefix``, ``RUN`` one or more chunks naming the run, e.g. ``terrain/seed-7``):

- ``P/live/run/RUN/generation``: one generation's ``log.jsonl`` record, when it ends;
- ``P/live/run/RUN/best``: the best program so far, when it changes (XML and formulas, the
  run's ``[sim]`` settings as TOML, so that a dashboard can re-simulate the gait);
- ``P/live/run/RUN/workers``: the dispatcher's view of its workers (live, busy, results per
  worker, lost, resubmitted, timeouts), at most every ``WORKERS_EVERY_S``;
- ``P/live/campaign/NAME``: a campaign's progress (runs done, successes by case);
- ``P/live/run/RUN/history``: a queryable of each master, for dashboards that join late:
  one reply with every generation record so far, the best and the workers (``history``).

Payloads are UTF-8 JSON objects with ``"kind"`` (``generation``, ``best``, ``workers``,
``campaign``) and ``"run"`` (or ``"campaign"``); this module builds and reads them and does
no I/O.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from typing import Any

from snakebot.common.protocol import PREFIX

KINDS = ("generation", "best", "workers", "history", "campaign")
RUN_KINDS = KINDS[:4]
HISTORY_TIMEOUT_S = 10.0  # a dashboard's bound on one history query
WORKERS_EVERY_S = 0.5  # a master publishes its workers' state at most this often
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


class LiveMessageError(ValueError):
    """A payload on the live key space that is not one of its messages."""


def run_label(*parts: str) -> str:
    """A run's name on the live key space: its parts as key chunks, wildcards removed.

    >>> run_label("terrain", "seed-7")
    'terrain/seed-7'
    """
    chunks = [_UNSAFE.sub("_", part).strip("_") or "_" for part in parts if part]
    return "/".join(chunks) or "_"


def run_key(run: str, kind: str, prefix: str = PREFIX) -> str:
    """The key one of a run's messages is put on."""
    if kind not in RUN_KINDS:
        raise ValueError(f"unknown run message kind {kind!r}")
    return f"{prefix}/live/run/{run}/{kind}"


def campaign_key(name: str, prefix: str = PREFIX) -> str:
    """The key a campaign's progress is put on."""
    return f"{prefix}/live/campaign/{run_label(name)}"


def history_selector(run: str = "**", prefix: str = PREFIX) -> str:
    """The history queryables of one run, or of every run (``**``)."""
    return f"{prefix}/live/run/{run}/history"


def live_selector(prefix: str = PREFIX) -> str:
    """Everything on the live key space of one prefix."""
    return f"{prefix}/live/**"


def encode(kind: str, body: Mapping[str, Any]) -> bytes:
    """A message's payload."""
    return json.dumps({"kind": kind, **body}, allow_nan=False,
                      separators=(",", ":")).encode("utf-8")


def decode(payload: bytes) -> dict[str, Any]:
    """A payload read back.

    Raises:
        LiveMessageError: When it is not JSON, not an object, or of no known kind.
    """
    try:
        message = json.loads(payload.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise LiveMessageError(f"not a JSON message ({exc})") from None
    if not isinstance(message, dict) or message.get("kind") not in KINDS:
        raise LiveMessageError("not a live message (no known 'kind')")
    name = message.get("campaign" if message["kind"] == "campaign" else "run")
    if not isinstance(name, str) or not name:
        raise LiveMessageError(f"a {message['kind']} message without its name")
    return message


def finite(value: Any) -> Any:
    """``value`` with every non-finite float made ``None`` (JSON has no NaN)."""
    if isinstance(value, float):
        return value if value == value and abs(value) != float("inf") else None
    if isinstance(value, Mapping):
        return {key: finite(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [finite(item) for item in value]
    return value
