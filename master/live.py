"""A master's side of the live key space: it puts what a dashboard shows (common/live.py).

Publishing never slows or stops a run: a put that fails is dropped (a dashboard misses one
update and catches up with the next), and nothing a reader does comes back here.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import zenoh

from snakebot.common import live
from snakebot.common.protocol import PREFIX
from snakebot.common.transport import direct_callback
from snakebot.problems import formulas_of_document, problem_named


class LivePublisher:
    """Puts one run's generations, best program and workers on the live key space.

    Use in a ``with`` block (the publishers are declared on entry, undeclared on exit).

    Args:
        session: An open Zenoh session (the master's own).
        run: The run's name on the key space (:func:`snakebot.common.live.run_label`).
        config_toml: The run's config, sent with each best so a dashboard can re-simulate it.
        problem: The problem's name (``snakebot`` programs get formulas).
        prefix: The key prefix.
        clock: Seconds, for the workers' rate limit (tests pass their own).
    """

    def __init__(self, session: zenoh.Session, run: str, config_toml: str,
                 problem: str = "snakebot", prefix: str = PREFIX,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self._session = session
        self.run = run
        self._config_toml = config_toml
        self._problem = problem
        self._prefix = prefix
        self._clock = clock
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._queryable: zenoh.Queryable[None] | None = None
        self._last_best: str | None = None
        self._last_workers = float("-inf")
        # What a late dashboard asks for (read from Zenoh's thread: replaced, never mutated).
        self._records: tuple[dict[str, Any], ...] = ()
        self._latest: dict[str, dict[str, Any]] = {}

    def __enter__(self) -> LivePublisher:
        for kind in ("generation", "best", "workers"):
            self._publishers[kind] = self._session.declare_publisher(
                live.run_key(self.run, kind, self._prefix))
        self._queryable = self._session.declare_queryable(
            live.run_key(self.run, "history", self._prefix), direct_callback(self._history))
        return self

    def __exit__(self, *exc: object) -> None:
        handles: list[Any] = [*self._publishers.values(),
                              *([self._queryable] if self._queryable else [])]
        for handle in handles:
            with contextlib.suppress(zenoh.ZError):  # a closing session: nothing to undeclare
                handle.undeclare()
        self._publishers.clear()
        self._queryable = None

    def _history(self, query: zenoh.Query) -> None:
        """Answer a late dashboard: every record so far, the best and the workers."""
        with contextlib.suppress(zenoh.ZError, TypeError, ValueError):
            query.reply(query.key_expr, live.encode("history", {
                "run": self.run, "records": list(self._records), **self._latest}))

    def _put(self, kind: str, body: dict[str, Any]) -> None:
        publisher = self._publishers.get(kind)
        if publisher is None:
            return
        body = live.finite(body)
        try:
            payload = live.encode(kind, {"run": self.run, **body})
        except (TypeError, ValueError):  # a value JSON cannot carry: this update is dropped
            return
        if kind == "generation":
            self._records = (*self._records, body["record"])
        else:
            self._latest = {**self._latest, kind: body}
        with contextlib.suppress(zenoh.ZError):  # a dashboard misses one update; the run goes on
            publisher.put(payload)

    def generation(self, record: dict[str, Any], best_xml: Path | None = None) -> None:
        """Publish a generation's log record, and the best program when it changed.

        Args:
            record: The generation's ``log.jsonl`` record.
            best_xml: The run's ``best.xml`` (read only when the best changed).
        """
        self._put("generation", {"record": record})
        if best_xml is None or record.get("best") is None:
            return
        try:
            text = best_xml.read_text(encoding="utf-8")
        except OSError:
            return
        if text == self._last_best:
            return
        self._last_best = text
        self._put("best", {"generation": record.get("generation"), "fitness": record["best"],
                           "xml": text, "formulas": formulas_of_document(
                               text, problem_named(self._problem)),
                           "problem": self._problem, "config_toml": self._config_toml})

    def workers(self, evaluator: Any, force: bool = False) -> None:
        """Publish the evaluator's workers (at most every ``live.WORKERS_EVERY_S``).

        Args:
            evaluator: The Zenoh evaluator (its ``live_workers``, ``busy_workers`` and
                ``stats``).
            force: Publish now, whatever the rate limit.
        """
        now = self._clock()
        if not force and now - self._last_workers < live.WORKERS_EVERY_S:
            return
        self._last_workers = now
        stats = evaluator.stats
        self._put("workers", {
            "live": sorted(evaluator.live_workers),
            "busy": sorted(getattr(evaluator, "busy_workers", ())),
            "per_worker": dict(stats.per_worker), "sent": stats.sent, "lost": stats.lost,
            "resubmitted": stats.resubmitted, "timeouts": stats.timeouts,
            "refereed": stats.refereed, "refuted": stats.refuted,
            "corrected": stats.corrected, "refused": stats.refused,
            "quarantined": stats.quarantined})


class CampaignPublisher:
    """Puts a campaign's progress (:meth:`CampaignRunner.progress`) on the live key space;
    a callable for ``CampaignRunner.on_progress``, declared for one ``with`` block."""

    def __init__(self, session: zenoh.Session, name: str, prefix: str = PREFIX) -> None:
        self._session = session
        self._key = live.campaign_key(name, prefix)
        self._publisher: zenoh.Publisher | None = None

    def __enter__(self) -> CampaignPublisher:
        self._publisher = self._session.declare_publisher(self._key)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._publisher is not None:
            with contextlib.suppress(zenoh.ZError):
                self._publisher.undeclare()
            self._publisher = None

    def __call__(self, progress: dict[str, Any]) -> None:
        if self._publisher is None:
            return
        with contextlib.suppress(zenoh.ZError):
            self._publisher.put(live.encode("campaign", live.finite(progress)))
