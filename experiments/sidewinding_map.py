"""Experiment: a map of when sidewinding wins, over the servos' no-load speed.

The emergence experiment (population 200, 80 generations, flat ground, no early stop) at four
levels of the calibration's setting, the servos' no-load speed with 3 N m of torque: 20
rev/min (``experiments/campaigns/sidewinding-map.toml``, case ``rpm-20``), 30 rev/min (the
calibrated robot, ``emergence-paper.toml``), 45 rev/min (``rpm-45``) and the 3 N m robot,
whose servos reach 6 rad/s (57 rev/min; the committed runs of ``experiments/emergence.py``).
For each level both readings of every run (:mod:`snakebot.analysis.readings`): the paper's
(the best of the first generation whose best reached 100) and ours (generation 79), judged
sidewinding by gait class and by the index, with Clopper-Pearson intervals; and, for
reference, what Fig. 4 and the hand-written sidewinder score at the level.

Usage: ``python experiments/sidewinding_map.py [--page]`` (the table is printed; ``--page``
writes ``docs/experiments/sidewinding-map.md`` and its figure).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import platform
import statistics
import sys
from pathlib import Path
from typing import NamedTuple

import numpy as np

from snakebot.analysis.readings import READINGS, ReadingSummary, RunHistory, read, summarise
from snakebot.analysis.stats import (
    block_agreement_test,
    fisher_exact,
    stratified_rank_correlation_test,
)
from snakebot.common.config import load_config
from snakebot.common.genotype import parse
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import controller_for
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache
from snakebot.worker.trial import joint_motion, run_trial

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pages import reclassified

ROOT = Path(__file__).resolve().parent.parent
EXPERIMENTS = ROOT / "docs" / "experiments"
PAGE = EXPERIMENTS / "sidewinding-map.md"
FIGURE = EXPERIMENTS / "sidewinding-map.png"
DISCUSSION = EXPERIMENTS / "sidewinding-map" / "discussion.md"
PAPER_ROBOT = ROOT / "configs" / "paper.toml"
LINE = 100.0
POPULATION = 200
RUNS = 10


class Level(NamedTuple):
    """One cell of the map: a no-load speed and where its runs' summaries are.

    Attributes:
        label: The level's name on the page.
        rpm: The no-load speed in rev/min.
        folder: Its runs' summaries.
        emergence_records: Whether they are ``experiments/emergence.py`` records (the 3 N m
            robot's) rather than campaign summaries.
        command: How its runs are made.
        torque: The servos' stall torque in N m (the map's second axis; 3 on the first).
    """

    label: str
    rpm: float
    folder: Path
    emergence_records: bool
    command: str
    torque: float = 3.0

    def sim(self) -> SimConfig:
        """The robot of this level: its runs' own resolved settings where the results keep
        them (to the bit: the 30 rev/min runs' no-load speed is pi, 30 x 2 pi / 60 is one
        unit in the last place from it, and the trial is chaotic)."""
        if self.emergence_records:
            return SimConfig()
        if (self.folder / "config.toml").exists():
            return load_config(self.folder / "config.toml").sim
        paper = load_config(PAPER_ROBOT).sim
        return dataclasses.replace(paper, no_load_speed=self.rpm * 2 * math.pi / 60,
                                   torque_limit=self.torque)

    def best_program(self, seed: int) -> str:
        """The XML of one run's best-of-run program."""
        name = f"seed-{seed}.xml" if self.emergence_records else f"seed-{seed}.best.xml"
        return (self.folder / name).read_text(encoding="utf-8")

    def histories(self, models: ModelCache) -> list[RunHistory]:
        """The finished runs of this level, by seed, their read bests' classes re-measured
        by today's classifier (:func:`pages.reclassified`)."""
        paths = sorted(self.folder.glob("seed-*.json"),
                       key=lambda p: int(p.name.split(".")[0].split("-")[1]))
        parse = (RunHistory.from_emergence_record if self.emergence_records
                 else RunHistory.from_campaign_record)
        return [reclassified(parse(json.loads(p.read_text())), self.folder, self.sim(), models)
                for p in paths]


CAMPAIGN = "snakebot campaign experiments/campaigns/"
LEVELS = (
    Level("20 rev/min", 20.0, EXPERIMENTS / "sidewinding-map" / "results" / "rpm-20", False,
          CAMPAIGN + "sidewinding-map.toml --cases rpm-20"),
    Level("30 rev/min, the calibrated robot", 30.0,
          EXPERIMENTS / "emergence-paper" / "results" / "paper", False,
          CAMPAIGN + "emergence-paper.toml"),
    Level("45 rev/min", 45.0, EXPERIMENTS / "sidewinding-map" / "results" / "rpm-45", False,
          CAMPAIGN + "sidewinding-map.toml --cases rpm-45"),
    Level("57 rev/min, the 3 N m robot (torque / damping = 6 rad/s)", 6 * 60 / (2 * math.pi),
          EXPERIMENTS / "emergence", True, "python experiments/emergence.py run --runs 10"),
    Level("30 rev/min, 2 N m", 30.0, EXPERIMENTS / "sidewinding-map" / "torque" / "nm-2", False,
          CAMPAIGN + "sidewinding-map-torque.toml --cases nm-2", torque=2.0),
    Level("30 rev/min, 4 N m", 30.0, EXPERIMENTS / "sidewinding-map" / "torque" / "nm-4", False,
          CAMPAIGN + "sidewinding-map-torque.toml --cases nm-4", torque=4.0),
)
TORQUE_MARKERS = {2.0: "v", 4.0: "^"}  # the second axis, drawn at 30 rev/min


def _share(k: int, n: int, summary: ReadingSummary) -> str:
    low, high = summary.interval(k)
    return f"{k}/{n} [{low:.2f}, {high:.2f}]"


def table(summaries: list[dict[str, ReadingSummary | None]], references: list[str]
          ) -> list[str]:
    """One row per level: both readings, both judgements, the effort, the references."""
    lines = ["| servos | runs | Fig. 4 / hand-written sidewinder here | the paper's "
             "reading: classed sidewinding | by the index | ours (gen. 79): classed "
             "sidewinding | by the index | first best over 100 (median generation) | "
             "effort, a sidewinder over 100: the paper's / ours |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for level, by_reading, reference in zip(LEVELS, summaries, references, strict=True):
        paper, ours = by_reading["paper"], by_reading["extension"]
        if paper is None or ours is None:
            lines.append(f"| {level.label} | 0 of {RUNS} (not run yet) | {reference} | | | | "
                         "| | |")
            continue
        n = paper.runs
        generations = paper.generations
        median = (f"{len(generations)}/{n} (generation {statistics.median(generations):g})"
                  if generations else f"0/{n}")
        efforts = " / ".join("none" if s.effort == math.inf else f"{s.effort:,.0f}"
                             for s in (paper, ours))
        lines.append(
            f"| {level.label} | {n} of {RUNS} | {reference} | "
            f"{_share(paper.by_class, n, paper)} | {_share(paper.by_index, n, paper)} | "
            f"{_share(ours.by_class, n, ours)} | {_share(ours.by_index, n, ours)} | "
            f"{median} | {efforts} |")
    return lines


def winners(summaries: list[dict[str, ReadingSummary | None]]) -> list[str]:
    """Per level and reading: how many read bests fell in each gait class, and their mean
    fitness."""
    lines = ["| servos | the paper's reading (first best over 100) | ours (generation 79) |",
             "| --- | --- | --- |"]
    for level, by_reading in zip(LEVELS, summaries, strict=True):
        cells = []
        for reading in READINGS:
            summary = by_reading[reading]
            if summary is None:
                cells.append("")
                continue
            classes = sorted(summary.fitness_by_class.items(), key=lambda item: -len(item[1]))
            cells.append("; ".join(f"{name} {len(values)} ({statistics.mean(values):.0f})"
                                   for name, values in classes))
        lines.append(f"| {level.label} | {cells[0]} | {cells[1]} |")
    return lines


def joint_speed(text: str, sim: SimConfig, models: ModelCache) -> float:
    """The 99th percentile of a program's joint speeds over its trial, over the no-load
    speed (above 1: its joints are carried past what their own servos can do)."""
    snake = models.get(sim)
    genotype = parse(text)
    speeds, _ = joint_motion(run_trial(snake, sim, controller_for(genotype, snake, sim)),
                             snake)
    return float(np.percentile(speeds, 99)) / sim.servo_top_speed


def per_run(level: Level, histories: list[RunHistory], models: ModelCache) -> list[str]:
    """One row per run of a level: both readings' generation, fitness, class and index, and
    how fast the joints of the run's best turn."""
    lines = ["| seed | the paper's: generation | fitness | class | index | ours (gen. 79): "
             "fitness | class | index | best of run: joint speed, 99th percentile / no-load "
             "speed |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    sim = level.sim()
    for history in histories:
        ratio = joint_speed(level.best_program(history.seed), sim, models)
        paper, ours = (read(history, r, LINE) for r in READINGS)
        stop = str(paper.generation) if paper.reached else f"none ({paper.generation})"
        lines.append(f"| {history.seed} | {stop} | {paper.fitness:.1f} | {paper.gait} | "
                     f"{paper.index:.2f} | {ours.fitness:.1f} | {ours.gait} | "
                     f"{ours.index:.2f} | {ratio:.2f} |")
    return lines


def trend(levels_runs: list[tuple[Level, list[RunHistory]]]) -> list[str]:
    """Does sidewinding fall or rise with the servos' speed? Spearman's rho between each
    run's level and whether its read best sidewinds, with a permutation p (seeded)."""
    speeds = [level.rpm for level, histories in levels_runs for _ in histories]
    seeds = [history.seed for _, histories in levels_runs for history in histories]
    if len(speeds) < 3 or len({*speeds}) < 2:
        return []
    lines = ["## A trend with the speed? (Spearman's rho, permutation p, two-sided)", "",
             "Each run is one pair: its level's no-load speed, and 1 where its read best "
             "sidewinds, 0 where not. Runs of one seed at different levels start from the "
             "same generation 0, so the outcomes are permuted only among the runs of one "
             "seed: p is the share of 20,000 such permutations "
             "(`numpy.random.default_rng(0)`) whose |rho| reaches the observed one.", "",
             "| reading | judged by | runs | rho | p |", "| --- | --- | --- | --- | --- |"]
    names = {"paper": "the paper's (first best over 100)", "extension": "ours (generation 79)"}
    for reading in READINGS:
        for judge in ("by_class", "by_index"):
            hits = [float(getattr(read(history, reading, LINE), judge))
                    for _, histories in levels_runs for history in histories]
            rho, p = stratified_rank_correlation_test(speeds, hits, seeds,
                                                      np.random.default_rng(0))
            shown = "constant" if math.isnan(rho) else f"{rho:+.2f}"
            judged = "gait class" if judge == "by_class" else "the index"
            lines.append(f"| {names[reading]} | {judged} | {len(hits)} | {shown} | {p:.3f} |")
    return [*lines, "", "With 4 tests, Bonferroni's line is 0.0125.", ""]


def seed_effect(levels_runs: list[tuple[Level, list[RunHistory]]]) -> list[str]:
    """Does a seed carry its gait from level to level? The read bests' classes of the seeds
    run at every level, and the agreement test (:func:`block_agreement_test`)."""
    by_level = [{h.seed: h for h in histories} for _, histories in levels_runs]
    seeds = sorted(set.intersection(*(set(runs) for runs in by_level))) if by_level else []
    if len(seeds) < 2 or len(levels_runs) < 2:
        return []
    names = {"paper": "the paper's reading", "extension": "ours (generation 79)"}
    lines = ["## Does a seed carry its gait from level to level?", "",
             "A seed fixes a run's generation 0, the same at every level. Below, the class "
             "of each seed's read best at each level; then, per reading, the pairs of levels "
             "at which a seed's bests share a class, summed over the seeds, against the same "
             "count with each level's classes shuffled among the seeds (20,000 shuffles, "
             "`numpy.random.default_rng(0)`; one-sided p).", "",
             "| seed | " + " | ".join(f"{level.label.split(',')[0]}: the paper's / ours"
                                      for level, _ in levels_runs) + " |",
             "| --- |" + " --- |" * len(levels_runs)]
    for seed in seeds:
        cells = [" / ".join(read(runs[seed], r, LINE).gait for r in READINGS)
                 for runs in by_level]
        lines.append(f"| {seed} | " + " | ".join(cells) + " |")
    lines += ["", "| reading | seeds | pairs sharing a class | expected by chance | p |",
              "| --- | --- | --- | --- | --- |"]
    for reading in READINGS:
        blocks = [[read(runs[seed], reading, LINE).gait for runs in by_level]
                  for seed in seeds]
        observed, expected, p = block_agreement_test(blocks, np.random.default_rng(0))
        pairs = len(seeds) * len(by_level) * (len(by_level) - 1) // 2
        lines.append(f"| {names[reading]} | {len(seeds)} | {observed} of {pairs} | "
                     f"{expected:.1f} | {p:.4f} |")
    return [*lines, ""]


def _figure(summaries: list[dict[str, ReadingSummary | None]], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, 2, figsize=(12, 4.4), sharey=True)
    styles = {"paper": ("o-", "the paper's reading (first best over 100)"),
              "extension": ("s--", "ours (generation 79)")}
    for axis, judge in zip(axes, ("by_class", "by_index"), strict=True):
        for reading in READINGS:
            xs, ys, low, high = [], [], [], []
            for level, by_reading in zip(LEVELS, summaries, strict=True):
                summary = by_reading[reading]
                if summary is None or level.torque != 3.0:
                    continue
                k = getattr(summary, judge)
                p = k / summary.runs
                lo, hi = summary.interval(k)
                xs.append(level.rpm)
                ys.append(p)
                low.append(p - lo)
                high.append(hi - p)
            offset = -0.6 if reading == "paper" else 0.6
            style, label = styles[reading]
            axis.errorbar([x + offset for x in xs], ys, yerr=[low, high], fmt=style,
                          capsize=4, label=label)
            color = axis.lines[-1].get_color()
            for level, by_reading in zip(LEVELS, summaries, strict=True):
                summary = by_reading[reading]
                if summary is None or level.torque == 3.0:
                    continue
                k = getattr(summary, judge)
                lo, hi = summary.interval(k)
                side = -3.5 if level.torque < 3.0 else 3.5
                axis.errorbar([level.rpm + side + offset], [k / summary.runs],
                              yerr=[[k / summary.runs - lo], [hi - k / summary.runs]],
                              fmt=TORQUE_MARKERS[level.torque], color=color, capsize=3,
                              mfc="none", label=f"{'the paper' if reading == 'paper' else 'ours'}: "
                                    f"{level.torque:g} N m, 30 rev/min")
        axis.axvline(30.0, color="tab:purple", lw=1, ls=":", label="the calibrated robot")
        axis.axhline(1.0, color="k", lw=0.8, ls=":", label="the paper: 10 of 10")
        axis.set_xlabel("servo no-load speed (rev/min), 3 N m")
        axis.set_title("classed sidewinding" if judge == "by_class"
                       else "sidewinding index >= 0.7 (elongated body)", fontsize=10)
        axis.set_ylim(-0.05, 1.08)
        axis.set_xlim(15, 62)
        axis.grid(alpha=0.3)
    axes[0].set_ylabel("P(the read best sidewinds), 95% Clopper-Pearson")
    axes[1].legend(fontsize=8, loc="lower left")
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    plt.close(figure)


def main() -> int:
    """Summarise every level; print the table or write the page."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--page", action="store_true",
                        help="write docs/experiments/sidewinding-map.md and its figure")
    args = parser.parse_args()
    models = ModelCache()
    fig4 = (ROOT / "examples" / "paper-fig4.xml").read_text()
    sidewinder = (ROOT / "examples" / "sidewinder.xml").read_text()
    summaries, references, finished = [], [], {}
    for level in LEVELS:
        histories = level.histories(models)
        finished[level.label] = histories
        summaries.append({r: summarise(histories, r, POPULATION, LINE) if histories else None
                          for r in READINGS})
        a, b = (evaluate_xml(t, level.sim(), models) for t in (fig4, sidewinder))
        references.append(f"{a.fitness:.0f} / {b.fitness:.0f} {b.gait.gait}")
    lines = [
        "# Experiment: a map of when sidewinding wins (ours; no paper has one)", "",
        "The emergence experiment of docs/experiments/emergence.md (population 200, 80 "
        "generations, flat ground, fitness in any direction, no early stop, seeds 1 to 10) at "
        "four levels of the setting the calibration chose, the servos' no-load speed "
        "(docs/simulation.md; every other setting is the 3 N m robot's), and on a second "
        "axis, the servos' stall torque at the calibrated speed (2 and 4 N m about its 3; "
        "the calibration found the torque the other setting that changes gaits). Each run is read "
        "twice (analysis/readings.py): the paper's protocol, the best of the first generation "
        "whose best reached 100; ours, the best of generation 79; each read best judged "
        "sidewinding by its gait class, re-measured by today's classifier where the run "
        "kept its program (docs/gaits.md: mended in issue 51; the 3 N m robot's runs kept "
        "only their generation-79 programs), and, for comparison, by its sidewinding index "
        "(0.7 or more, measured while the body is elongated), which 96% of the 2,400 "
        "generation bests of the 20, 30 and 45 rev/min runs pass. The effort is Koza's "
        "(z = 0.99) for a generation's best of fitness 100 or more classed sidewinding. `python "
        f"experiments/sidewinding_map.py --page`; {platform.machine()}, 2 local workers.", "",
        *table(summaries, references), "",
        "The paper (Tanev, Ray and Shimohara 2006): sidewinding \"emerged in all 10 "
        "independent runs\" (10 of 10). Intervals: 95% Clopper-Pearson.", "",
        "![P(sidewinding) against the servos' speed](sidewinding-map.png)", "",
        "## What won: the read bests by gait class (runs, and their mean fitness)", "",
        *winners(summaries), "",
        "## The cells and their commands", "",
        "| level | runs finished | command |", "| --- | --- | --- |",
        *(f"| {level.label} | {len(finished[level.label])} of {RUNS} | `{level.command}` |"
          for level in LEVELS), "",
    ]
    for level in LEVELS:
        if finished[level.label]:
            rows = per_run(level, finished[level.label], models)
            lines += [f"## Per run: {level.label}", "", *rows, ""]
    tested = [(level, s["paper"]) for level, s in zip(LEVELS, summaries, strict=True)
              if s["paper"] is not None]
    if len(tested) >= 2:
        lines += ["## Against the paper, cell by cell (Fisher's exact test, two-sided)", "",
                  "| level | the paper's reading, classed sidewinding | p against 10 of 10 "
                  "| by the index | p against 10 of 10 |", "| --- | --- | --- | --- | --- |"]
        for level, summary in tested:
            lines.append(
                f"| {level.label} | {summary.by_class}/{summary.runs} | "
                f"{fisher_exact(summary.by_class, summary.runs, 10, 10):.3f} | "
                f"{summary.by_index}/{summary.runs} | "
                f"{fisher_exact(summary.by_index, summary.runs, 10, 10):.3f} |")
        lines += ["", f"With {len(tested)} cells tested, Bonferroni's line is "
                      f"{0.05 / len(tested):.4f}.", ""]
    speed_axis = [(level, finished[level.label]) for level in LEVELS
                  if level.torque == 3.0 and finished[level.label]]
    lines += trend(speed_axis)
    lines += seed_effect(speed_axis)
    if DISCUSSION.exists():
        lines.append(DISCUSSION.read_text(encoding="utf-8"))
    text = "\n".join(lines) + "\n"
    if not args.page:
        print(text)
        return 0
    _figure(summaries, FIGURE)
    PAGE.write_text(text, encoding="utf-8")
    print(f"wrote {PAGE} and {FIGURE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
