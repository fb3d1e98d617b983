"""The report's figures, drawn with matplotlib (Agg: no display needed)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator

from snakebot.analysis.gait import Gait
from snakebot.analysis.runs import RunData, best_so_far
from snakebot.worker import gait as worker_gait

DPI = 110


def generation_axis(axis: plt.Axes, label: str = "generation") -> None:
    """Label an x axis of generations, with whole-number ticks only."""
    axis.set_xlabel(label)
    axis.xaxis.set_major_locator(MaxNLocator(integer=True))


def _save(figure: plt.Figure, path: Path) -> Path:
    figure.tight_layout()
    figure.savefig(path, dpi=DPI)
    plt.close(figure)
    return path


def fitness_convergence(groups: Sequence[Sequence[RunData]], path: Path,
                        ylabel: str = "fitness (100 = two body lengths)") -> Path:
    """Best and mean fitness per generation; mean and min-max band over several runs."""
    figure, axis = plt.subplots(figsize=(7, 4))
    curves = [best_so_far(g) for g in groups]
    means = [[np.mean([r.log[i]["mean"] or 0.0 for r in g])
              for i in range(min(len(r.log) for r in g))] for g in groups]
    if len(groups) == 1:
        axis.plot(curves[0], label="best so far", color="C0", lw=2)
        axis.plot(means[0], label="population mean", color="C1")
    else:
        # A run that stopped early (target reached) keeps its last value to the end.
        length = max(len(c) for c in curves)
        best = np.array([list(c) + [c[-1]] * (length - len(c)) for c in curves])
        mean = np.array([list(m) + [m[-1]] * (length - len(m)) for m in means])
        generations = np.arange(length)
        axis.plot(generations, best.mean(axis=0), color="C0", lw=2,
                  label=f"best so far, mean of {len(groups)} runs")
        axis.fill_between(generations, best.min(axis=0), best.max(axis=0), color="C0",
                          alpha=0.2, label="best so far, min-max")
        axis.plot(generations, mean.mean(axis=0), color="C1", label="population mean")
    generation_axis(axis)
    axis.set_ylabel(ylabel)
    axis.set_title("Fitness convergence")
    axis.grid(alpha=0.3)
    axis.legend()
    return _save(figure, path)


def program_size(groups: Sequence[Sequence[RunData]], path: Path) -> Path:
    """Mean program size (nodes) per generation, one line per run."""
    figure, axis = plt.subplots(figsize=(7, 3.5))
    for group in groups:
        for run in group:
            axis.plot([r["mean_nodes"] for r in run.log], label=run.name, lw=1.2)
    generation_axis(axis)
    axis.set_ylabel("mean nodes")
    axis.set_title("Mean program size")
    axis.grid(alpha=0.3)
    if sum(len(g) for g in groups) <= 12:
        axis.legend(fontsize=8)
    return _save(figure, path)


def success(probabilities: Sequence[float], efforts: Sequence[float], target: float,
            path: Path) -> Path:
    """Probability of success by generation and Koza's I(M, i, z) curve."""
    figure, left = plt.subplots(figsize=(7, 3.8))
    left.plot(probabilities, color="C2", lw=2, label=f"P(success), target {target:g}")
    left.set_ylim(-0.02, 1.02)
    generation_axis(left)
    left.set_ylabel("probability of success")
    right = left.twinx()
    finite = [e if np.isfinite(e) else np.nan for e in efforts]
    right.plot(finite, color="C3", ls="--", label="I(M, i, 0.99)")
    right.set_ylabel("individuals to process")
    left.set_title("Probability of success and computational effort")
    left.grid(alpha=0.3)
    lines = left.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    labels = left.get_legend_handles_labels()[1] + right.get_legend_handles_labels()[1]
    left.legend(lines, labels, fontsize=8, loc="center right")
    return _save(figure, path)


def islands(group: Sequence[RunData], path: Path) -> Path:
    """Per-island best-so-far curves, with a tick where each island took immigrants in."""
    figure, axis = plt.subplots(figsize=(7, 4))
    for index, run in enumerate(group):
        curve = [r["best_so_far"] or 0.0 for r in run.log]
        color = f"C{index % 10}"
        axis.plot(curve, color=color, label=run.name.split("/")[-1])
        arrivals = sorted({m["generation"] for m in run.migrations
                           if m["event"] == "received" and m["accepted"]})
        arrivals = [g for g in arrivals if g < len(curve)]
        axis.plot(arrivals, [curve[g] for g in arrivals], "v", color=color, ms=5)
    generation_axis(axis)
    axis.set_ylabel("best so far")
    axis.set_title("Islands (triangles: immigrants accepted)")
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8)
    return _save(figure, path)


def _save_map(figure: plt.Figure, axis: plt.Axes, path: Path, title: str,
              xlabel: str = "x (m)") -> Path:
    """Finish and save a view from above: equal axes in metres, a grid, the legend."""
    axis.set_aspect("equal", adjustable="datalim")
    axis.set_xlabel(xlabel)
    axis.set_ylabel("y (m)")
    axis.set_title(title)
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8, loc="best")
    return _save(figure, path)


def top_view(gait: Gait, path: Path, title: str) -> Path:
    """The gait from above: centre-of-mass path and the segments' ground-contact traces."""
    figure, axis = plt.subplots(figsize=(6.5, 6.5))
    segments = gait.segment_paths
    count = segments.shape[1]
    colors = plt.cm.viridis(np.linspace(0, 1, count))
    for index in range(count):
        touching = gait.contacts[:, index]
        axis.plot(segments[touching, index, 0], segments[touching, index, 1], ".", ms=1.5,
                  color=colors[index], alpha=0.6)
    axis.plot(gait.com_path[:, 0], gait.com_path[:, 1], color="crimson", lw=2,
              label="centre of mass")
    for row, style in ((0, "k-"), (-1, "k--")):
        axis.plot(segments[row, :, 0], segments[row, :, 1], style, lw=3, alpha=0.8,
                  label="body at start" if row == 0 else "body at end")
        axis.plot(segments[row, 0, 0], segments[row, 0, 1], "o", color="gold", ms=7)
    return _save_map(figure, axis, path, title, "x (m)  [head points +x at the start]")


def resting_contacts(gait: Gait, control_dt: float) -> np.ndarray:
    """Per row and segment: whether the segment touched the ground at rest (see
    :func:`snakebot.worker.gait.resting_contacts`, what the classifier counts)."""
    return worker_gait.resting_contacts(gait.segment_paths, gait.contacts, gait.com_path,
                                        control_dt)


def ground_traces(gait: Gait, control_dt: float, path: Path, title: str) -> Path:
    """The 2006 paper's picture of sidewinding (Fig. 5b): the traces of the body's ground
    contacts seen from above. A contact at rest (:func:`resting_contacts`) is a dark dot
    coloured by time, a moving one (rolling, sliding) a light grey dot: a sidewinder
    leaves separate parallel tracks of dark dots, a roller broad smears of grey."""
    figure, axis = plt.subplots(figsize=(6.5, 6.5))
    resting = resting_contacts(gait, control_dt)
    moving = gait.contacts & ~resting
    xy = gait.segment_paths[:, :, :2]
    rows = np.broadcast_to(gait.times[:, None], resting.shape)
    axis.plot(xy[moving][:, 0], xy[moving][:, 1], ".", ms=2, color="0.75",
              label="moving contact")
    dots = axis.scatter(xy[resting][:, 0], xy[resting][:, 1], s=4, c=rows[resting],
                        cmap="viridis", label="contact at rest")
    figure.colorbar(dots, ax=axis, shrink=0.7, label="time (s)")
    axis.plot(gait.com_path[:, 0], gait.com_path[:, 1], color="crimson", lw=1,
              label="centre of mass")
    axis.plot(xy[0, :, 0], xy[0, :, 1], "k-", lw=2, alpha=0.6, label="body at start")
    share = resting.sum() / max(gait.contacts.sum(), 1)
    return _save_map(figure, axis, path, f"{title}\n{share:.0%} of the contacts at rest")


def root_path(path_xyz: np.ndarray, out: Path, title: str) -> Path:
    """A user robot's trial from above: its root body's path over the ground."""
    figure, axis = plt.subplots(figsize=(6.5, 6.5))
    axis.plot(path_xyz[:, 0], path_xyz[:, 1], color="crimson", lw=2, label="root body")
    axis.plot(path_xyz[0, 0], path_xyz[0, 1], "ko", ms=6, label="start")
    axis.plot(path_xyz[-1, 0], path_xyz[-1, 1], "k*", ms=10, label="end")
    return _save_map(figure, axis, out, title)


def footfall(contacts: np.ndarray, control_dt: float, legs: Sequence[str], path: Path,
             title: str, seconds: float = 4.0) -> Path:
    """The classic gait diagram: a bar where each foot is on the ground, over the last
    ``seconds`` of a walk, one row per leg (left legs above right legs)."""
    figure, axis = plt.subplots(figsize=(7, 3.2))
    steps = contacts.shape[0]
    start = max(0, steps - round(seconds / control_dt))
    order = sorted(range(len(legs)), key=lambda i: (legs[i][0] != "L", legs[i]))
    for row, leg in enumerate(order):
        touching = contacts[start:, leg]
        edges = np.flatnonzero(np.diff(np.concatenate(([0], touching.astype(int), [0]))))
        spans = [((start + a) * control_dt, (b - a) * control_dt)
                 for a, b in zip(edges[0::2], edges[1::2], strict=True)]
        axis.broken_barh(spans, (row - 0.35, 0.7), color="0.2")
    axis.set_yticks(range(len(order)), [legs[i] for i in order])
    axis.invert_yaxis()
    axis.set_xlabel("time (s)  [bars: foot on the ground]")
    axis.set_title(title)
    axis.grid(alpha=0.3, axis="x")
    return _save(figure, path)
