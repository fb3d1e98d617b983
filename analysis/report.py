"""``snakebot report``: PNG figures and one HTML page over one or several run directories."""

from __future__ import annotations

import html
import math
from collections.abc import Callable, Sequence
from pathlib import Path

from snakebot.analysis import plots
from snakebot.analysis.runs import RunData, best_so_far, load_runs
from snakebot.analysis.stats import computational_effort, effort_at, success_probability
from snakebot.common import runfolder
from snakebot.master.search import search_of
from snakebot.problems import problem_of


def _best_of(groups: Sequence[Sequence[RunData]]) -> RunData | None:
    runs = [(r, r.summary["best"]) for g in groups for r in g
            if (r.path / runfolder.BEST).exists() and r.summary and r.summary.get("best")]
    return max(runs, key=lambda pair: pair[1]["fitness"], default=(None, None))[0]


def _best_gait(group: Sequence[RunData]) -> dict:
    """The gait measures of the best-of-run of a run (or of its best island), if known."""
    bests = [r.summary["best"] for r in group if r.summary and r.summary.get("best")]
    if not bests:
        return {}
    return max(bests, key=lambda b: b["fitness"]).get("gait") or {}


def _best_facts(group: Sequence[RunData]) -> dict:
    """The facts of the best-of-run (the hexapod's gait class among them), if known."""
    bests = [r.summary["best"] for r in group if r.summary and r.summary.get("best")]
    return max(bests, key=lambda b: b["fitness"]).get("facts") or {} if bests else {}


def build_report(paths: Sequence[Path], out: Path, target: float | None = None,
                 notify: Callable[[str], None] = lambda line: None) -> Path:
    """Write the figures and ``index.html`` into ``out``.

    Args:
        paths: Run directories (single runs, or island runs holding island folders).
        out: The report directory (created).
        target: Target fitness for the probability of success (default: the first run's
            ``gp.target_fitness``, or ``ga.target_fitness`` for the hexapod).
        notify: Receives a line for each folder skipped.

    Returns:
        The HTML page.

    Raises:
        ValueError: When a path holds no run.
    """
    groups = load_runs(paths, notify)
    out.mkdir(parents=True, exist_ok=True)
    params = search_of(groups[0][0].config).params(groups[0][0].config)
    views = problem_of(groups[0][0].config).views()
    target = target if target is not None else params.target_fitness
    figures: list[tuple[str, str]] = [
        (plots.fitness_convergence(groups, out / "fitness.png", views.fitness_label).name,
         "Fitness convergence"),
    ]
    if views.program_sizes:
        figures.append((plots.program_size(groups, out / "size.png").name,
                        "Mean program size"))
    rows = []
    curves = [best_so_far(g) for g in groups]
    for group, curve in zip(groups, curves, strict=True):
        best = max(curve) if curve else float("nan")
        gait = _best_gait(group) or _best_facts(group)
        rows.append((group[0].name.split("/")[0], len(group), len(curve), best,
                     gait.get("gait", "-"), gait.get("sidewinding_index"),
                     sum(r["evaluations"] for run in group for r in run.log)))
    effort_text = ""
    if len(groups) > 1:
        probabilities = success_probability(curves, target)
        population = params.population * len(groups[0])
        # I(M, i, z) at each generation: the effort curve whose minimum is E.
        efforts = [effort_at(p, g, population) for g, p in enumerate(probabilities)]
        effort, at = computational_effort(probabilities, population)
        if any(probabilities):
            figures.append((plots.success(probabilities, efforts, target,
                                          out / "success.png").name,
                            "Probability of success and computational effort"))
        effort_text = (f"Computational effort E = {effort:,.0f} individuals (at generation {at})"
                       if math.isfinite(effort) else
                       f"No run reached the target {target:g}: the effort is unbounded, and "
                       f"the success plot is left out (it would be empty).")
    for group in groups:
        if len(group) > 1:
            name = group[0].name.split("/")[0]
            figures.append((plots.islands(group, out / f"islands-{name}.png").name,
                            f"Islands of {name}"))
    best_run = _best_of(groups)
    best_html = ""
    if best_run is not None:
        best_figures, best_html = views.best_section(best_run, out)
        figures.extend(best_figures)
    table = "".join(f"<tr><td>{html.escape(n)}</td><td>{k}</td><td>{g}</td><td>{b:.2f}</td>"
                    f"<td>{html.escape(c)}</td><td>{'-' if s is None else f'{s:.2f}'}</td>"
                    f"<td>{e}</td></tr>" for n, k, g, b, c, s, e in rows)
    images = "".join(f'<figure><img src="{html.escape(name)}" alt="{html.escape(caption)}">'
                     f"<figcaption>{html.escape(caption)}</figcaption></figure>"
                     for name, caption in figures)
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>snakebot report</title>
<style>body{{font-family:sans-serif;max-width:900px;margin:2em auto;color:#222}}
table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:4px 8px}}
figure{{margin:1.5em 0}}img{{max-width:100%}}pre{{background:#f4f4f4;padding:8px}}</style>
</head><body><h1>snakebot report</h1>
<table><tr><th>run</th><th>islands</th><th>generations</th><th>best fitness</th>
<th>best's gait</th><th>sidewinding index</th><th>simulations</th></tr>{table}</table>
<p>Target fitness {target:g}. {html.escape(effort_text)}</p>
{best_html}{images}</body></html>
"""
    index = out / "index.html"
    index.write_text(page, encoding="utf-8")
    return index
