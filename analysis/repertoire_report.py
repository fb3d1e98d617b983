"""``snakebot report REPERTOIRE``: a repertoire's map as a heat map, its coverage and
QD-score by batch, its fittest elites, and how to watch any cell (docs/repertoire.md)."""

from __future__ import annotations

import html
import json
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from snakebot.common import runfolder
from snakebot.common.config import load_config
from snakebot.common.files import read_jsonl
from snakebot.master import map_elites
from snakebot.master.repertoire import ARCHIVE_CSV, ARCHIVE_XML, read_archive
from snakebot.problems import problem_of

BINS = 20


def is_repertoire(path: Path) -> bool:
    """Whether a folder is a repertoire's (it holds an archive)."""
    return (path / ARCHIVE_CSV).exists() and (path / ARCHIVE_XML).exists()


def heat_map(points: np.ndarray, fitness: np.ndarray, names: list[str],
             ranges: list[tuple[float, float]], out: Path, title: str,
             marks: list[tuple[float, float]] | None = None) -> Path:
    """The map's first two descriptors binned ``BINS`` x ``BINS``, each bin coloured by the
    fittest elite in it (over the other descriptors); ``marks`` (descriptor values) drawn
    in order on top."""
    grid = np.full((BINS, BINS), np.nan)
    (x0, x1), (y0, y1) = ranges[0], ranges[1] if len(ranges) > 1 else (0.0, 1.0)
    for point, value in zip(points, fitness, strict=True):
        ix = min(BINS - 1, max(0, int((point[0] - x0) / (x1 - x0) * BINS)))
        y = point[1] if len(point) > 1 else 0.0
        iy = min(BINS - 1, max(0, int((y - y0) / (y1 - y0) * BINS)))
        if np.isnan(grid[iy, ix]) or value > grid[iy, ix]:
            grid[iy, ix] = value
    figure, axis = plt.subplots(figsize=(6.4, 5.0))
    shown = axis.imshow(grid, origin="lower", extent=(x0, x1, y0, y1), aspect="auto",
                        cmap="viridis", interpolation="nearest")
    figure.colorbar(shown, label="fitness (the fittest elite of the bin)")
    if marks:
        xs, ys = zip(*marks, strict=True)
        axis.plot(xs, ys, "-o", color="red", ms=4, lw=0.8, label="trials, in order")
        axis.legend(fontsize=8)
    axis.set_xlabel(names[0])
    axis.set_ylabel(names[1] if len(names) > 1 else "")
    axis.set_title(title)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    plt.close(figure)
    return out


def _curves(records: list[dict[str, Any]], out: Path) -> Path:
    figure, (left, right) = plt.subplots(1, 2, figsize=(9, 3.4))
    batches = [r["batch"] for r in records]
    left.plot(batches, [100 * r["coverage"] for r in records], color="C0")
    left.set_xlabel("batch")
    left.set_ylabel("coverage (% of cells)")
    right.plot(batches, [r["qd_score"] for r in records], color="C1")
    right.set_xlabel("batch")
    right.set_ylabel("QD-score (sum of fitness)")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    plt.close(figure)
    return out


def build_repertoire_report(folder: Path, out: Path) -> Path:
    """Write a repertoire's report (figures and ``index.html``) into ``out``.

    Raises:
        ValueError: When the folder's archive or config cannot be read.
    """
    config = load_config(folder / runfolder.CONFIG)
    problem = problem_of(config)
    map_ = map_elites.geometry(problem.descriptors(), config.map_elites, config.run.seed)
    names, entries = read_archive(folder, problem)
    if not entries:
        raise ValueError(f"{folder} holds no elite yet")
    out.mkdir(parents=True, exist_ok=True)
    points = np.array([e.descriptor for e in entries])
    fitness = np.array([e.fitness for e in entries])
    ranges = [(d.low, d.high) for d in map_.descriptors]
    records = [r for r in read_jsonl(folder / runfolder.LOG) if isinstance(r, dict)]
    heat_map(points, fitness, names, ranges, out / "map.png",
             f"{len(entries)} elites of {map_.cells} cells")
    _curves(records, out / "growth.png")
    summary = json.loads((folder / runfolder.SUMMARY).read_text()) if (
        folder / runfolder.SUMMARY).exists() else {}
    fittest = sorted(entries, key=lambda e: -e.fitness)[:10]
    rows = "".join(
        f"<tr><td>{e.cell}</td>" + "".join(f"<td>{v:.3g}</td>" for v in e.descriptor)
        + f"<td>{e.fitness:.2f}</td><td>{e.batch}</td><td><code>snakebot replay "
          f"{html.escape(str(folder / ARCHIVE_XML))} --cell {e.cell} --out cell-{e.cell}.gif"
          f"</code></td></tr>" for e in fittest)
    axes = "".join(f"<li><b>{html.escape(d.name)}</b> ({d.low:g} to {d.high:g}): "
                   f"{html.escape(d.text)}</li>" for d in map_.descriptors)
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>snakebot repertoire</title>
<style>body{{font-family:sans-serif;max-width:980px;margin:2em auto;color:#222}}
table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:4px 8px}}
img{{max-width:100%}}</style></head><body><h1>Repertoire: {html.escape(str(folder))}</h1>
<p>{html.escape(problem.name)}, {len(records)} batches, {len(entries)} of {map_.cells}
cells filled ({len(entries) / map_.cells:.1%}), QD-score
{summary.get('qd_score', float(np.clip(fitness, 0, None).sum())):.1f},
{summary.get('evaluations', '?')} simulations.</p>
<ul>{axes}</ul>
<figure><img src="map.png" alt="the map"><figcaption>The map: the first two
descriptors, each bin the fittest elite in it.</figcaption></figure>
<figure><img src="growth.png" alt="coverage and QD-score by batch"><figcaption>Coverage and
QD-score by batch.</figcaption></figure>
<h2>The fittest elites</h2><table><tr><th>cell</th>
{''.join(f'<th>{html.escape(n)}</th>' for n in names)}<th>fitness</th><th>batch</th>
<th>watch it</th></tr>{rows}</table></body></html>
"""
    index = out / "index.html"
    index.write_text(page, encoding="utf-8")
    return index
