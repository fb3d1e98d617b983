"""The report of a campaign: cases side by side, from the committed run summaries alone.

``snakebot report RESULTS`` (a campaign's results folder) writes, into ``--out``:

- ``convergence.png``: per case, the best fitness so far averaged over its runs, with the
  band from the worst run to the best; stage boundaries dashed; a run that stopped early
  (at its target) keeps its last best, so the curves run to the longest run's end;
- ``success.png``: per case, P(success) by generation with its 95% Clopper-Pearson band,
  success being the campaign's rule (a fitness line, and a gait class if the campaign
  names one);
- ``size.png``: per case, the mean program size by generation, averaged over the runs
  still going at that generation (dotted where fewer than half of them are);
- ``summary.md`` and ``index.html``: per case n, successes k/n with the interval, Koza's
  minimum effort E with a bootstrap interval over runs, the mean best-of-run fitness, the
  gait classes of the best-of-run programs, the mean final program size and the
  simulations actually run.
"""

from __future__ import annotations

import dataclasses
import html
import json
import math
import statistics
import tomllib
from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from snakebot.analysis.plots import generation_axis
from snakebot.analysis.stats import clopper_pearson, computational_effort
from snakebot.common import runfolder
from snakebot.common.config import load_config
from snakebot.master.search import search_of

BOOTSTRAP_SAMPLES = 2000


@dataclasses.dataclass(frozen=True)
class CaseResults:
    """The finished runs of one case.

    Attributes:
        name: The case.
        runs: Their summaries (``seed-N.json``), by seed.
        population: The case's individuals a generation (an island arm's: all its
            islands').
    """

    name: str
    runs: tuple[dict[str, Any], ...]
    population: int

    def successes_by_generation(self) -> list[list[bool]]:
        """Per run, per generation: whether it had succeeded by then."""
        length = max(len(r["per_generation"]["best"]) for r in self.runs)
        rows = []
        for run in self.runs:
            first = run.get("success_generation")
            rows.append([first is not None and g >= first for g in range(length)])
        return rows

    def best_so_far_by_generation(self) -> np.ndarray:
        """Per run (rows), per generation up to the longest run: its best fitness so far.

        A run that stopped early (at its target) keeps its last best; a generation with
        no valid program counts 0.
        """
        curves = [[v or 0.0 for v in r["per_generation"]["best_so_far"]] for r in self.runs]
        length = max(len(c) for c in curves)
        return np.array([c + [c[-1]] * (length - len(c)) for c in curves])

    def mean_size_by_generation(self) -> tuple[np.ndarray, np.ndarray]:
        """The mean program size by generation over the runs still going, and their count.

        Returns:
            (sizes, running): per generation up to the longest run, the mean of the runs'
            own mean sizes, and how many runs reached that generation.
        """
        sizes = [r["per_generation"]["mean_nodes"] for r in self.runs]
        length = max(len(s) for s in sizes)
        table = np.full((len(sizes), length), np.nan)
        for row, values in zip(table, sizes, strict=True):
            row[:len(values)] = values
        running = np.isfinite(table).sum(axis=0)
        return np.nansum(table, axis=0) / running, running

    def success_probability(self) -> list[float]:
        """P(M, i) over the runs."""
        rows = self.successes_by_generation()
        return [sum(column) / len(rows) for column in zip(*rows, strict=True)]


def is_campaign_results(path: Path) -> bool:
    """Whether ``path`` is a campaign's results folder."""
    return (Path(path) / "campaign.toml").exists()


def load_results(folder: Path) -> list[CaseResults]:
    """Every case of a results folder with its finished runs, in the campaign's order.

    Raises:
        ValueError: When the folder holds no finished run.
    """
    folder = Path(folder)
    order: list[str] = []
    campaign = folder / "campaign.toml"
    if campaign.exists():
        order = list(tomllib.loads(campaign.read_text()).get("case", {"main": {}}))
    names = order + sorted(p.name for p in folder.iterdir()
                           if p.is_dir() and p.name not in order)
    cases = []
    for name in names:
        paths = sorted((folder / name).glob("seed-*.json"),
                       key=lambda p: int(p.stem.split("-")[1]))
        runs = tuple(json.loads(p.read_text()) for p in paths)
        if not runs:
            continue
        config_path = folder / name / runfolder.CONFIG
        population = 200
        if config_path.exists():
            config = load_config(config_path)
            # Individuals a generation: an island arm's are all its islands'.
            population = search_of(config).params(config).population * config.islands.count
        cases.append(CaseResults(name, runs, population))
    if not cases:
        raise ValueError(f"{folder} holds no finished run")
    return cases


def _best_gait_class(record: dict[str, Any]) -> str:
    """The gait class of a run's best: the Snakebot's measures, or the hexapod's facts."""
    best = record.get("best") or {}
    return (best.get("gait") or {}).get("gait") or (best.get("facts") or {}).get("gait", "-")


def bootstrap_effort(case: CaseResults, samples: int = BOOTSTRAP_SAMPLES,
                     seed: int = 0) -> tuple[float, float]:
    """A 95% percentile-bootstrap interval of Koza's E, runs resampled with replacement.

    Returns:
        ``(low, high)``; ``high`` is infinite when more than 2.5% of the resamples have no
        success at all.
    """
    rng = np.random.default_rng(seed)
    rows = np.array(case.successes_by_generation(), dtype=float)
    efforts = []
    for _ in range(samples):
        chosen = rows[rng.integers(len(rows), size=len(rows))]
        efforts.append(computational_effort(list(chosen.mean(axis=0)), case.population)[0])
    efforts.sort()
    return efforts[int(0.025 * samples)], efforts[min(samples - 1, int(0.975 * samples))]


def case_table(cases: Sequence[CaseResults]) -> list[dict[str, Any]]:
    """One row of numbers per case (see the module docstring)."""
    rows = []
    for case in cases:
        n = len(case.runs)
        k = sum(1 for r in case.runs if r.get("success_generation") is not None)
        low, high = clopper_pearson(k, n)
        effort, at = computational_effort(case.success_probability(), case.population)
        effort_low, effort_high = bootstrap_effort(case)
        bests = [(r.get("best") or {}).get("fitness", 0.0) for r in case.runs]
        classes = Counter(_best_gait_class(r) for r in case.runs)
        rows.append({
            "case": case.name, "runs": n, "successes": k, "p_low": low, "p_high": high,
            "effort": effort, "effort_at": at, "effort_low": effort_low,
            "effort_high": effort_high,
            "best_mean": statistics.fmean(bests),
            "best_sd": statistics.stdev(bests) if n > 1 else 0.0,
            "gaits": dict(classes.most_common()),
            "final_nodes": statistics.fmean(r["per_generation"]["mean_nodes"][-1]
                                            for r in case.runs),
            "simulations": sum(r.get("evaluations") or 0 for r in case.runs),
            "rule": case.runs[0].get("success", {}),
        })
    return rows


def _effort_text(value: float) -> str:
    return "unbounded" if math.isinf(value) else f"{value:,.0f}"


def markdown_table(rows: Sequence[Mapping[str, Any]]) -> str:
    """The case table as Markdown."""
    lines = ["| case | runs | successes (95% CI) | effort E (95% bootstrap CI) | mean best "
             "fitness (sd) | best-of-run gaits | final mean size | simulations |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for row in rows:
        gaits = ", ".join(f"{g} {c}" for g, c in row["gaits"].items())
        at = f" at gen {row['effort_at']}" if row["effort_at"] >= 0 else ""
        lines.append(
            f"| {row['case']} | {row['runs']} | {row['successes']}/{row['runs']} "
            f"[{row['p_low']:.2f}, {row['p_high']:.2f}] | {_effort_text(row['effort'])}{at} "
            f"[{_effort_text(row['effort_low'])}, {_effort_text(row['effort_high'])}] | "
            f"{row['best_mean']:.1f} ({row['best_sd']:.1f}) | {gaits} | "
            f"{row['final_nodes']:.0f} | {row['simulations']:,} |")
    rule = rows[0]["rule"] if rows else {}
    if rule:
        lines.append("")
        lines.append(f"Success: a generation's best with fitness >= {rule.get('fitness')}"
                     + (f" and gait `{rule['gait']}`" if rule.get("gait") else "") + ".")
    return "\n".join(lines)


def _stage_starts(case: CaseResults) -> list[int]:
    stages = case.runs[0]["per_generation"].get("stage")
    if not stages:
        return []
    return [g for g in range(1, len(stages)) if stages[g] != stages[g - 1]]


def _plot_convergence(axis: Any, cases: Sequence[CaseResults]) -> None:
    for index, case in enumerate(cases):
        values = case.best_so_far_by_generation()
        color = f"C{index % 10}"
        axis.plot(values.mean(axis=0), color=color, label=f"{case.name} (n = {len(values)})")
        axis.fill_between(range(values.shape[1]), values.min(axis=0), values.max(axis=0),
                          color=color, alpha=0.15)
        for start in _stage_starts(case):
            axis.axvline(start, color=color, ls="--", lw=1)
    axis.set_ylabel("best fitness so far")
    axis.set_title("Mean over runs, band from the worst run to the best\n"
                   "(a run stopped at its target keeps its last best)", fontsize=10)


def _plot_success(axis: Any, cases: Sequence[CaseResults]) -> None:
    for index, case in enumerate(cases):
        rows = case.successes_by_generation()
        n = len(rows)
        counts = [sum(column) for column in zip(*rows, strict=True)]
        bands = [clopper_pearson(k, n) for k in counts]
        color = f"C{index % 10}"
        axis.step(range(len(counts)), [k / n for k in counts], where="post", color=color,
                  label=f"{case.name} (n = {n})")
        axis.fill_between(range(len(counts)), [b[0] for b in bands], [b[1] for b in bands],
                          step="post", color=color, alpha=0.15)
    axis.set_ylim(-0.02, 1.02)
    axis.set_ylabel("P(success)")
    axis.set_title("Probability of success, 95% Clopper-Pearson band")


def _plot_size(axis: Any, cases: Sequence[CaseResults]) -> None:
    for index, case in enumerate(cases):
        sizes, running = case.mean_size_by_generation()
        color = f"C{index % 10}"
        most = running * 2 >= len(case.runs)  # from the start to where half have stopped
        last = int(np.flatnonzero(most)[-1])
        axis.plot(range(last + 1), sizes[:last + 1], color=color, label=case.name)
        if last + 1 < len(sizes):
            axis.plot(range(last, len(sizes)), sizes[last:], color=color, ls=":")
    axis.set_ylabel("mean program size (nodes)")
    axis.set_title("Mean over the runs still going (dotted: fewer than half of them)",
                   fontsize=10)


_FIGURES = (
    ("convergence.png", "Fitness convergence", (7.5, 4.5), _plot_convergence),
    ("success.png", "Probability of success by generation", (7.5, 4.5), _plot_success),
    ("size.png", "Mean program size", (7.5, 4.0), _plot_size),
)


def figures(cases: Sequence[CaseResults], out: Path) -> list[tuple[str, str]]:
    """The three figures; returns (file name, caption) pairs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    made = []
    for name, caption, size, plot in _FIGURES:
        figure, axis = plt.subplots(figsize=size)
        plot(axis, cases)
        generation_axis(axis)
        axis.grid(alpha=0.3)
        axis.legend(fontsize=8)
        figure.tight_layout()
        figure.savefig(out / name, dpi=100)
        plt.close(figure)
        made.append((name, caption))
    return made


def build_campaign_report(folder: Path, out: Path) -> Path:
    """Write the figures, ``summary.md`` and ``index.html`` of a campaign's results.

    Raises:
        ValueError: When the folder holds no finished run.
    """
    return write_report(load_results(folder), out, _shown(folder))


def _shown(folder: Path) -> str:
    """The folder as the report names it: relative to the current directory where it lies
    inside it, so that a committed report does not name the machine it was made on."""
    try:
        return Path(folder).resolve().relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(folder)


def write_report(cases: Sequence[CaseResults], out: Path, title: str) -> Path:
    """Write the figures, ``summary.md`` and ``index.html`` of some cases side by side
    (a campaign's, or cases gathered from several campaigns' results).

    Returns:
        The ``index.html`` written.
    """
    out.mkdir(parents=True, exist_ok=True)
    made = figures(cases, out)
    table = markdown_table(case_table(cases))
    (out / "summary.md").write_text(table + "\n", encoding="utf-8")
    images = "".join(f'<figure><img src="{html.escape(n)}" alt="{html.escape(c)}">'
                     f"<figcaption>{html.escape(c)}</figcaption></figure>" for n, c in made)
    page = (f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>campaign report</title></head><body><h1>{html.escape(title)}"
            f"</h1><pre>{html.escape(table)}</pre>{images}</body></html>\n")
    index = out / "index.html"
    index.write_text(page, encoding="utf-8")
    return index
