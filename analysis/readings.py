"""The two readings of an emergence run: the 2006 paper's protocol, and ours.

The paper stops a run at normalised fitness 100 ("A normalized fitness of 100 (one of the
termination criteria shown in Table 1) is equivalent to a velocity, which displaced
Snakebot a distance equal to twice its length"), or at its generation budget, and calls a
gait sidewinding when it is "locomotion predominantly perpendicular to the long axis of
Snakebot". A run that goes on past 100 holds the paper's run as its prefix, so one run gives
both readings of its outcome:

- ``paper``: the best of the first generation whose best reached the line, or of the last
  generation when none did (the paper's best-of-run);
- ``extension``: the best of the last generation (ours: the whole budget, no stop).

Each reading's best is judged sidewinding two ways: by the sidewinding index, which is
measured only while the body is elongated (has a long axis; docs/gaits.md), at
:data:`INDEX_LINE` or more (45 degrees or more to that axis: predominantly perpendicular);
and by the gait class, which also asks that the body stays on the ground and does not turn
over. The per-generation classes and indices are the ones the workers measured when the
runs were evaluated (``best_gait``, ``best_sidewinding_index`` of ``log.jsonl``).
"""

from __future__ import annotations

import dataclasses
import statistics
from collections.abc import Mapping, Sequence
from typing import Any

from snakebot.analysis.stats import clopper_pearson, computational_effort, success_probability
from snakebot.common.gait import SIDEWINDING_INDEX

INDEX_LINE = SIDEWINDING_INDEX  # 0.7: 45 degrees or more to the body's long axis
READINGS = ("paper", "extension")


@dataclasses.dataclass(frozen=True)
class RunHistory:
    """Each generation's best of one run: fitness, gait class, sidewinding index.

    Attributes:
        seed: The run's seed.
        best: The best fitness of each generation (``None``: every evaluation failed).
        gait: Its gait class.
        index: Its sidewinding index.
    """

    seed: int
    best: tuple[float | None, ...]
    gait: tuple[str | None, ...]
    index: tuple[float | None, ...]

    def __post_init__(self) -> None:
        if not len(self.best) == len(self.gait) == len(self.index) or not self.best:
            raise ValueError(f"run {self.seed}: the per-generation columns must be "
                             f"non-empty and of one length")

    def with_classes(self, classes: Mapping[int, str]) -> RunHistory:
        """The history with the gait class of some generations' bests replaced (their
        programs re-measured by today's classifier; the others as recorded)."""
        return dataclasses.replace(self, gait=tuple(classes.get(g, c)
                                                    for g, c in enumerate(self.gait)))

    @classmethod
    def from_emergence_record(cls, data: Mapping[str, Any]) -> RunHistory:
        """From a record of ``experiments/emergence.py`` (``best_per_generation``)."""
        rows = data["best_per_generation"]
        return cls(int(data["seed"]), tuple(r[0] for r in rows), tuple(r[1] for r in rows),
                   tuple(r[2] for r in rows))

    @classmethod
    def from_campaign_record(cls, data: Mapping[str, Any]) -> RunHistory:
        """From a campaign summary (``per_generation``; docs/campaigns.md)."""
        columns = data["per_generation"]
        return cls(int(data["seed"]), tuple(columns["best"]), tuple(columns["best_gait"]),
                   tuple(columns["best_sidewinding_index"]))


@dataclasses.dataclass(frozen=True)
class Reading:
    """One reading of a run: which generation's best it takes, and that best.

    Attributes:
        generation: The generation whose best is read.
        fitness: Its fitness (0 when the generation had no valid result).
        gait: Its gait class.
        index: Its sidewinding index.
        reached: Whether it reached the fitness line.
    """

    generation: int
    fitness: float
    gait: str
    index: float
    reached: bool

    @property
    def by_index(self) -> bool:
        """Predominantly perpendicular to the long axis, by the sidewinding index."""
        return self.index >= INDEX_LINE

    @property
    def by_class(self) -> bool:
        """Classed sidewinding."""
        return self.gait == "sidewinding"


def first_reaching(history: RunHistory, line: float) -> int | None:
    """The first generation whose best reached ``line`` (``None``: none did)."""
    return next((g for g, f in enumerate(history.best) if f is not None and f >= line), None)


def read(history: RunHistory, reading: str, line: float = 100.0) -> Reading:
    """The ``paper`` or ``extension`` reading of one run.

    Args:
        history: The run's per-generation bests.
        reading: ``paper`` (the best of the first generation that reached ``line``, else
            of the last) or ``extension`` (the best of the last generation).
        line: The paper's termination line.

    Raises:
        ValueError: For an unknown reading.
    """
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {', '.join(READINGS)}, not {reading!r}")
    last = len(history.best) - 1
    first = first_reaching(history, line)
    generation = first if reading == "paper" and first is not None else last
    fitness = history.best[generation]
    return Reading(generation, float(fitness or 0.0), history.gait[generation] or "",
                   float(history.index[generation] or 0.0),
                   fitness is not None and fitness >= line)


def success_curves(histories: Sequence[RunHistory], reading: str, line: float = 100.0
                   ) -> list[list[float]]:
    """Per run, 1.0 from the generation where it has a sidewinder over ``line`` (by class).

    ``paper``: the run stops at its first best over the line, so it succeeds there if that
    best is classed sidewinding and never otherwise. ``extension``: it succeeds at the first
    generation whose best is over the line and classed sidewinding.
    """
    curves = []
    for history in histories:
        generations = len(history.best)
        if reading == "paper":
            first = first_reaching(history, line)
            at = first if first is not None and history.gait[first] == "sidewinding" else None
        else:
            at = next((g for g, fitness in enumerate(history.best) if fitness is not None
                       and fitness >= line and history.gait[g] == "sidewinding"), None)
        curves.append([1.0 if at is not None and g >= at else 0.0 for g in range(generations)])
    return curves


@dataclasses.dataclass(frozen=True)
class ReadingSummary:
    """One reading over the runs of one robot.

    Attributes:
        runs: n.
        by_index: Runs whose read best sidewinds by the index.
        by_class: Runs whose read best is classed sidewinding.
        reached: Runs whose read best reached the line.
        generations: The first generation whose best reached the line, per run that
            reached it (the same for both readings: where the paper's run stops).
        fitness_by_class: The read bests' fitness, by gait class.
        effort: Koza's minimum computational effort for "a sidewinder over the line"
            (z = 0.99; ``inf`` when no run succeeds).
        effort_generation: The generation where the effort is minimal (-1 with ``inf``).
    """

    runs: int
    by_index: int
    by_class: int
    reached: int
    generations: tuple[int, ...]
    fitness_by_class: dict[str, tuple[float, ...]]
    effort: float
    effort_generation: int

    def interval(self, successes: int) -> tuple[float, float]:
        """The 95% Clopper-Pearson interval of ``successes`` of the runs."""
        return clopper_pearson(successes, self.runs)


def summarise(histories: Sequence[RunHistory], reading: str, population: int,
              line: float = 100.0) -> ReadingSummary:
    """Both judgements, the generations reached, fitness by class and the effort.

    Raises:
        ValueError: With no runs, or an unknown reading.
    """
    if not histories:
        raise ValueError("no runs to summarise")
    reads = [read(h, reading, line) for h in histories]
    by_class: dict[str, list[float]] = {}
    for r in reads:
        by_class.setdefault(r.gait or "failed", []).append(r.fitness)
    effort, at = computational_effort(
        success_probability(success_curves(histories, reading, line), 1.0), population)
    return ReadingSummary(
        runs=len(reads), by_index=sum(r.by_index for r in reads),
        by_class=sum(r.by_class for r in reads), reached=sum(r.reached for r in reads),
        generations=tuple(g for g in (first_reaching(h, line) for h in histories)
                          if g is not None),
        fitness_by_class={c: tuple(v) for c, v in sorted(by_class.items())},
        effort=effort, effort_generation=at)


def mean_by_class(summary: ReadingSummary) -> str:
    """``class mean (n = k); ...``: the read bests' mean fitness by gait class."""
    return "; ".join(f"{c} {statistics.fmean(v):.0f} (n = {len(v)})"
                     for c, v in summary.fitness_by_class.items())
