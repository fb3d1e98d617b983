"""What a dashboard knows: runs and campaigns, from live messages or from their folders.

One :class:`DashboardState` gathers both sources: :meth:`DashboardState.apply` takes a live
message (common/live.py), :meth:`DashboardState.refresh` (re-)reads the folders it was
given (a run directory, an island run, a folder of runs, a campaign's results), so the page
works on a run in progress, over Zenoh or not, and on a finished one alike. The snapshot it
serves is plain JSON data.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import threading
import time
import tomllib
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from snakebot.analysis.stats import clopper_pearson
from snakebot.common import runfolder
from snakebot.common.files import read_jsonl
from snakebot.common.live import decode, finite, run_label
from snakebot.problems import DEFAULT as DEFAULT_PROBLEM
from snakebot.problems import (
    PROBLEMS,
    formulas_of_document,
    problem_named,
    problem_of_document,
)

ARCHIVE_CSV = "archive.csv"  # master/repertoire.py's
CURVE_FIELDS = ("generation", "best", "mean", "best_so_far", "mean_nodes", "evals_per_s",
                "evaluations", "failures", "best_gait")


@dataclasses.dataclass
class RunView:
    """One run (or island) as the page shows it."""

    name: str
    source: str  # "live" or the folder it was read from
    records: list[dict[str, Any]] = dataclasses.field(default_factory=list)
    best: dict[str, Any] | None = None
    workers: dict[str, Any] | None = None
    updated: float = 0.0

    def summary(self) -> dict[str, Any]:
        """The JSON the page draws."""
        curves = {field: [r.get(field) for r in self.records] for field in CURVE_FIELDS}
        best = None if self.best is None else {
            key: self.best.get(key) for key in ("generation", "fitness", "formulas", "problem",
                                                "id")}
        return {"name": self.name, "source": self.source, "curves": curves, "best": best,
                "workers": self.workers, "updated": self.updated,
                "generations": len(self.records)}


def _configured_problem(config_toml: str) -> str:
    """The ``problem.name`` of a run's ``config.toml`` (the default where it names none or
    does not parse)."""
    try:
        name = tomllib.loads(config_toml).get("problem", {}).get("name", DEFAULT_PROBLEM)
    except (tomllib.TOMLDecodeError, AttributeError):
        return DEFAULT_PROBLEM
    return name if name in PROBLEMS else DEFAULT_PROBLEM


def _best_of_text(text: str, config_toml: str, problem: str, generation: Any,
                  fitness: Any) -> dict[str, Any]:
    found = formulas_of_document(text, problem_named(problem))
    return {"xml": text, "config_toml": config_toml, "problem": problem, "formulas": found,
            "generation": generation, "fitness": fitness, "id": f"{zlib.crc32(text.encode()):08x}"}


class DashboardState:
    """Runs and campaigns seen so far; thread-safe (Zenoh callbacks write, the server reads).

    Args:
        folders: Run directories, island runs, folders of runs or campaign results to read.
        clock: Wall-clock seconds (for ``updated`` stamps).
    """

    def __init__(self, folders: tuple[Path, ...] = (),
                 clock: Callable[[], float] = time.time) -> None:
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._version = 0  # live messages applied
        self._runs: dict[str, RunView] = {}
        self._campaigns: dict[str, dict[str, Any]] = {}
        self._maps: dict[str, dict[str, Any]] = {}
        self._folders = tuple(Path(f) for f in folders)
        self._seen: dict[Path, float] = {}
        self._clock = clock
        self.refused = 0  # live payloads that were not live messages

    # -- live messages ----------------------------------------------------------------

    def apply_payload(self, payload: bytes) -> str | None:
        """Take one live payload; one that is not a live message is counted and dropped.

        Returns:
            The run's name when this message is the first heard of it (a dashboard then
            asks that run for its history), else ``None``.
        """
        try:
            message = decode(payload)
        except ValueError:
            with self._lock:
                self.refused += 1
            return None
        return self.apply(message)

    def apply(self, message: dict[str, Any]) -> str | None:
        """Take one decoded live message (see :meth:`apply_payload` for what it returns)."""
        kind = message["kind"]
        with self._lock:
            self._version += 1
            self._changed.notify_all()
            if kind == "campaign":
                self._campaigns[message["campaign"]] = {
                    **message, "cases": _with_intervals(message.get("cases")),
                    "updated": self._clock()}
                return None
            new = message["run"] not in self._runs
            view = self._runs.setdefault(message["run"], RunView(message["run"], "live"))
            view.updated = self._clock()
            if kind == "generation":
                _merge_records(view, [message.get("record")], replace=True)
            elif kind == "best":
                view.best = _best_of_message(message) or view.best
            elif kind == "workers":
                view.workers = _workers_of(message)
            elif kind == "history":  # a late join: fill in, never over what came live
                records = message.get("records")
                _merge_records(view, records if isinstance(records, list) else [],
                               replace=False)
                if view.best is None and isinstance(message.get("best"), dict):
                    view.best = _best_of_message(message["best"])
                if view.workers is None and isinstance(message.get("workers"), dict):
                    view.workers = _workers_of(message["workers"])
            return message["run"] if new and kind != "history" else None

    # -- folders ----------------------------------------------------------------------

    def refresh(self) -> None:
        """Re-read every folder whose files changed since the last read."""
        for folder in self._folders:
            for run_dir in _run_dirs(folder):
                stamp = _stamp(run_dir)
                if self._seen.get(run_dir) != stamp:
                    self._seen[run_dir] = stamp
                    if (run_dir / ARCHIVE_CSV).exists():
                        self._read_map(run_dir)
                    else:
                        self._read_run(run_dir)
            if any(folder.glob("*/seed-*.json")):
                self._read_campaign(folder)

    def _read_run(self, run_dir: Path) -> None:
        records = [r for r in read_jsonl(run_dir / runfolder.LOG) if _is_record(r)]
        name = run_label(run_dir.parent.name, run_dir.name)
        best = None
        best_path, config_path = run_dir / runfolder.BEST, run_dir / runfolder.CONFIG
        if best_path.exists() and config_path.exists():
            text = best_path.read_text(encoding="utf-8")
            config_toml = config_path.read_text(encoding="utf-8")
            problem = problem_of_document(text, _configured_problem(config_toml)).name
            best = _best_of_text(text, config_toml, problem, _attribute(text, "generation"),
                                 _attribute(text, "fitness"))
        with self._lock:
            view = self._runs.setdefault(name, RunView(name, str(run_dir)))
            if view.source == "live" and view.records:
                return  # live messages are fresher than the files
            view.records = [finite(r) for r in records]
            view.best = best or view.best
            view.updated = self._clock()

    def _read_map(self, run_dir: Path) -> None:
        """A repertoire's folder: its archive (each elite's descriptor and fitness, the
        descriptors' ranges) and its coverage and QD-score by batch."""
        found = read_map(run_dir)
        if found is None:
            return
        name = run_label(run_dir.parent.name, run_dir.name)
        with self._lock:
            self._maps[name] = {**found, "name": name, "source": str(run_dir),
                                "updated": self._clock()}

    def _read_campaign(self, folder: Path) -> None:
        cases = {}
        for case_dir in sorted(p for p in folder.iterdir() if p.is_dir()):
            runs = [json.loads(p.read_text()) for p in sorted(case_dir.glob("seed-*.json"))]
            if not runs:
                continue
            cases[case_dir.name] = {"done": len(runs), "successes": sum(
                1 for r in runs if r.get("success_generation") is not None)}
        name = str(next((r.get("campaign") for r in _first_runs(folder)), folder.name))
        with self._lock:
            self._campaigns.setdefault(name, {}).update(
                campaign=name, cases=_with_intervals(cases), source=str(folder),
                updated=self._clock(), runs_done=sum(c["done"] for c in cases.values()))

    # -- reading ----------------------------------------------------------------------

    def snapshot(self) -> dict[str, Any]:
        """Every run and campaign, as JSON-ready data."""
        with self._lock:
            runs = [view.summary() for view in sorted(self._runs.values(),
                                                      key=lambda v: v.name)]
            campaigns = [dict(c) for c in self._campaigns.values()]
            maps = [dict(self._maps[name]) for name in sorted(self._maps)]
        return finite({"runs": runs, "campaigns": campaigns, "maps": maps,
                       "time": self._clock()})

    def wait_for(self, predicate: Callable[[dict[str, Any]], Any], timeout_s: float) -> bool:
        """Block until ``predicate(snapshot)`` holds after a live message, or ``timeout_s``
        passes; returns whether it held."""
        deadline = time.monotonic() + timeout_s
        while True:
            with self._lock:
                version = self._version
            if predicate(self.snapshot()):
                return True
            with self._changed:
                while self._version == version:
                    remaining = deadline - time.monotonic()
                    if remaining <= 0:
                        return False
                    self._changed.wait(remaining)

    def best_program(self, run: str) -> dict[str, Any] | None:
        """The run's best program (XML, config TOML, problem), or ``None``."""
        with self._lock:
            view = self._runs.get(run)
            return None if view is None or view.best is None else dict(view.best)


def read_map(run_dir: Path) -> dict[str, Any] | None:
    """A repertoire's map as the page draws it (``None`` where it cannot be read yet): its
    descriptors with their ranges, every elite as ``[value, ..., fitness]``, and its
    coverage and QD-score by batch."""
    try:
        rows = list(csv.reader((run_dir / ARCHIVE_CSV).read_text(encoding="utf-8")
                               .splitlines()))
        config = tomllib.loads((run_dir / runfolder.CONFIG).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return None
    if not rows or rows[0][:1] != ["cell"] or rows[0][-2:] != ["fitness", "batch"]:
        return None
    names = rows[0][1:-2]
    problem = _problem_name(config)
    known = problem_named(problem).descriptors()
    if any(n not in known for n in names):
        return None
    elites = []
    for row in rows[1:]:
        try:
            elites.append([float(v) for v in row[1:-1]])
        except ValueError:
            continue  # a torn line of a file being written
    batches = [r for r in read_jsonl(run_dir / runfolder.LOG) if isinstance(r, dict)
               and isinstance(r.get("batch"), int)]
    return {"descriptors": [{"name": n, "low": known[n].low, "high": known[n].high,
                             "text": known[n].text} for n in names],
            "elites": elites, "cells": _cells_of(config, len(names)),
            "batches": [r["batch"] for r in batches],
            "coverage": [r.get("coverage") for r in batches],
            "qd_score": [r.get("qd_score") for r in batches],
            "problem": problem}


def _cells_of(config: dict[str, Any], dimensions: int) -> int | None:
    """The map's cell count from its config's ``[map_elites]``: its tessellation's cells,
    or its grid's bins over ``dimensions`` descriptors (``None``: not readable)."""
    section = config.get("map_elites", {})
    if not isinstance(section, dict):
        return None
    if section.get("cells"):
        return int(section["cells"])
    bins = section.get("bins") or [10]
    if not isinstance(bins, list) or not all(isinstance(b, int) for b in bins):
        return None
    counts = bins * dimensions if len(bins) == 1 else bins
    total = 1
    for count in counts:
        total *= count
    return total


def _problem_name(config: dict[str, Any]) -> str:
    """A parsed config's ``problem.name`` (the default where it names no known one)."""
    problem = config.get("problem")
    name = problem.get("name", DEFAULT_PROBLEM) if isinstance(problem, dict) else None
    return name if isinstance(name, str) and name in PROBLEMS else DEFAULT_PROBLEM


def _merge_records(view: RunView, records: list[Any], replace: bool) -> None:
    """Add the valid generation records to the view (a generation already held is kept,
    or replaced with ``replace``), in generation order."""
    held = {r["generation"]: r for r in view.records}
    for record in records:
        if _is_record(record) and (replace or record["generation"] not in held):
            held[record["generation"]] = record
    view.records = [held[g] for g in sorted(held)]


def _best_of_message(message: dict[str, Any]) -> dict[str, Any] | None:
    if not isinstance(message.get("xml"), str):
        return None
    return _best_of_text(message["xml"], str(message.get("config_toml", "")),
                         str(message.get("problem", "snakebot")), message.get("generation"),
                         message.get("fitness"))


def _workers_of(message: dict[str, Any]) -> dict[str, Any]:
    return {key: message.get(key) for key in ("live", "busy", "per_worker", "sent", "lost",
                                              "resubmitted", "timeouts", "refereed",
                                              "refuted", "quarantined")}


def _is_record(record: Any) -> bool:
    """A generation record as a master writes it: a mapping with an integer generation."""
    return (isinstance(record, dict) and isinstance(record.get("generation"), int)
            and not isinstance(record.get("generation"), bool))


def _with_intervals(cases: Any) -> dict[str, Any]:
    """Each case's counts with its 95% Clopper-Pearson interval of P(success)."""
    if not isinstance(cases, dict):
        return {}
    found = {}
    for name, case in cases.items():
        done, successes = (case.get("done"), case.get("successes")) if isinstance(
            case, dict) else (None, None)
        if not (isinstance(done, int) and isinstance(successes, int)
                and 0 <= successes <= done):
            continue
        low, high = clopper_pearson(successes, done) if done else (0.0, 1.0)
        found[str(name)] = {**case, "done": done, "successes": successes, "p_low": low,
                            "p_high": high}
    return found


def _attribute(text: str, name: str) -> float | None:
    """A number from the root element's attributes (``fitness="..."``), read leniently."""
    head = text[:400]
    marker = f' {name}="'
    if marker not in head:
        return None
    try:
        return float(head.split(marker, 1)[1].split('"', 1)[0])
    except ValueError:
        return None


def _run_dirs(folder: Path) -> list[Path]:
    """The run directories in or under ``folder`` (two levels down at most)."""
    if (folder / runfolder.LOG).exists():
        return [folder]
    found = sorted(p.parent for p in folder.glob("*/log.jsonl"))
    return found or sorted(p.parent for p in folder.glob("*/*/log.jsonl"))


def _first_runs(folder: Path) -> list[dict[str, Any]]:
    path = next(iter(sorted(folder.glob("*/seed-*.json"))), None)
    return [] if path is None else [json.loads(path.read_text())]


def _stamp(run_dir: Path) -> float:
    stamps = [p.stat().st_mtime for p in (run_dir / runfolder.LOG, run_dir / runfolder.BEST,
                                          run_dir / ARCHIVE_CSV) if p.exists()]
    return max(stamps, default=0.0)
