"""What a campaign keeps of a finished island run: the islands taken together, as the run
a researcher compares with one population, and each island beside them.

At a generation the run's best is its best island's (its gait too), its evaluations and
cache hits the islands' sum, its wall time the slowest island's (they run at once); the
best of the run is the best island's best. Each island keeps its own curves and what it
sent, took in and refused (``migrations.jsonl``).
"""

from __future__ import annotations

import collections
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.files import read_jsonl
from snakebot.master.campaign.records import (
    FORMAT,
    LOG_COLUMNS,
    best_programs,
    success_generation,
)
from snakebot.master.campaign.spec import Campaign, CampaignError, Case
from snakebot.master.search import search_of
from snakebot.problems import Problem

SUMMED = ("evaluations", "cache_hits", "failures")
OF_THE_BEST = ("best_gait", "best_nodes")  # and the search's own columns
ISLAND_COLUMNS = ("best", "best_so_far", "evaluations", "emigrants", "immigrants")


def _combined(logs: Sequence[Sequence[dict[str, Any]]],
              own: Sequence[str]) -> dict[str, list[Any]]:
    """The islands' generation records as one run's columns (see the module docstring),
    up to the generation every island reached; the search's ``own`` columns are the best
    island's."""
    length = min(len(log) for log in logs)
    columns: dict[str, list[Any]] = {column: [] for column in (*LOG_COLUMNS, *own)}
    for generation in range(length):
        rows = [log[generation] for log in logs]
        best = max(rows, key=lambda row: -float("inf") if row.get("best") is None
                   else row["best"])
        for column in columns:
            values = [row.get(column) for row in rows]
            known = [v for v in values if v is not None]
            if column in SUMMED:
                value: Any = sum(known) if known else None
            elif column in OF_THE_BEST or column in own or column == "best":
                value = best.get(column)
            elif column in ("best_so_far", "wall_s"):
                value = max(known, default=None)
            else:  # mean, mean_nodes: the islands are of one size
                value = statistics.fmean(known) if known else None
            columns[column].append(value)
    return columns


# Why a migrant was not taken in (master/islands/migration.py's reasons), by kind.
REFUSAL_KINDS = (("is not a source of", "not a source in the topology"),
                 ("over islands.migrants", "over the cap per sender and epoch"),
                 ("immigrants this epoch", "over the cap per epoch"),
                 ("migration is off", "migration off"),
                 ("document refused", "document refused"),
                 ("migrant refused", "invalid migrant"))


def refusal_kind(reason: str) -> str:
    """The kind of a refusal's reason (the reason itself where it is of no known kind)."""
    return next((kind for words, kind in REFUSAL_KINDS if words in reason), reason)


def migration_counts(island: Path) -> dict[str, Any]:
    """What an island sent, took in and refused (by reason), from ``migrations.jsonl``."""
    events = read_jsonl(island / runfolder.MIGRATIONS)
    refused = collections.Counter(
        refusal_kind(str(e.get("reason", ""))) for e in events
        if e.get("event") == "received" and not e.get("accepted"))
    return {"sent": sum(1 for e in events if e.get("event") == "sent"),
            "accepted": sum(1 for e in events
                            if e.get("event") == "received" and e.get("accepted")),
            "refused": sum(refused.values()), "refused_by_reason": dict(refused)}


def island_run_record(campaign: Campaign, case: Case, seed: int, root: Path
                      ) -> dict[str, Any]:
    """The small committed summary of one finished island run."""
    islands = runfolder.island_folders(root)
    read = {path.name: runfolder.read_summary(path) for path in islands}
    summaries = {name: summary for name, summary in read.items() if summary is not None}
    if not islands or len(summaries) < len(islands):
        raise CampaignError(f"{root} is not a finished island run")
    logs = [runfolder.read_log(path) for path in islands]
    best_island = max(summaries, key=lambda name: (summaries[name].get("best") or {})
                      .get("fitness") or -float("inf"))
    line, gait = case.success_rule(campaign.spec)
    search = search_of(case.config)
    first = summaries[islands[0].name]
    record = {
        "format": FORMAT, "campaign": campaign.spec.name, "case": case.name, "seed": seed,
        "command": f"snakebot campaign <file> (case {case.name}, seed {seed}: snakebot "
                   f"evolve --islands {len(islands)})",
        "generations": min(len(log) for log in logs),
        "stop_reason": first.get("stop_reason"),
        **{k: sum(s.get(k) or 0 for s in summaries.values()) for k in SUMMED},
        "wall_s": max(s.get("wall_s") or 0.0 for s in summaries.values()),
        **{k: first.get(k) for k in ("target_fitness", "versions")},
        "target_reached_generation": min(
            (s["target_reached_generation"] for s in summaries.values()
             if s.get("target_reached_generation") is not None), default=None),
        "best": {**(summaries[best_island].get("best") or {}), "island": best_island},
        "success": {"fitness": line, "gait": gait},
        "per_generation": _combined(logs, search.own_columns),
        "islands": {path.name: {
            "seed": summaries[path.name].get("seed"),
            "best_fitness": (summaries[path.name].get("best") or {}).get("fitness"),
            "migrations": migration_counts(path),
            "per_generation": {c: [r.get(c) for r in log] for c in ISLAND_COLUMNS},
        } for path, log in zip(islands, logs, strict=True)},
    }
    record["success_generation"] = success_generation(record, line, gait, search.counts)
    return record


def island_top_programs(root: Path, count: int, problem: Problem) -> str:
    """The ``count`` best distinct programs of all the islands' final populations."""
    return best_programs([island / runfolder.POPULATION
                          for island in runfolder.island_folders(root)], count, problem)
