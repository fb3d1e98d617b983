"""The page of the bloat and genetic transposition experiment (Tanev, Kuyucu and Shimohara
2012, Table 2), from the committed campaign summaries alone.

Stage 1 (``experiments/campaigns/bloat-transposition-paper-stage1.toml``): flat-ground pools
with parsimony pressure (``pbc``) and without bloat control (``nobc``). Stage 2
(``bloat-transposition-paper-stage2.toml``): sensing Snakebots in the corridor, seeded with
the 6 best programs of a pool, canonically or by neutral genetic transposition: four cells.
The page shows these runs of the calibrated robot first and keeps the 3 N m robot's
(``bloat-transposition-stage1.toml``, ``-stage2.toml``, host transposition) below.

Usage (from the repository's root)::

    python experiments/bloat_transposition.py            # print the tables
    python experiments/bloat_transposition.py --page     # and write the page and figures

The page (docs/experiments/bloat-transposition.md) gives per cell its n, successes with the
95% Clopper-Pearson interval beside the paper's count of 40, Fisher's exact test between the
cells (and the same test on the paper's own counts), the mean best-of-run fitness, the mean
program size of the final generation (the paper's Savr) and of the 6 seeds (SSeedavr),
Koza's effort with its bootstrap interval, and P(success) by generation
(``snakebot report``'s figures of the stage-1 and the stage-2 results).
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
from collections.abc import Callable
from pathlib import Path

from snakebot.analysis.campaign_report import build_campaign_report, case_table, load_results
from snakebot.analysis.stats import fisher_exact
from snakebot.common.genotype import size
from snakebot.master.campaign import load_campaign

sys.path.insert(0, str(Path(__file__).resolve().parent))
from corridor_map import map_section
from pages import CAMPAIGNS, EXPERIMENTS, ROOT, Section, success_interval, write_robot_sections

from snakebot.master.pool import PoolError, choose_seeds

PAGE = EXPERIMENTS / "bloat-transposition.md"
PAPER_RUNS = 40
# Table 2 of the 2012 paper, stage 2: per cell its successes of 40 runs (Rsucc), the final
# generation's average fitness (Favr) and program size (Savr), and the mean size of the
# cell's 6 seeds (SSeedavr).
PAPER = {"canonical-pbc": (3, 68.0, 122, 85), "canonical-nobc": (8, 87.3, 197, 131),
         "transposition-pbc": (6, 89.5, 135, 85), "transposition-nobc": (16, 95.0, 220, 131)}
# Stage 1: per pool Favr and Savr, and SSeedavr of its 6 best (the seeds of stage 2).
PAPER_STAGE1 = {"pbc": (100.5, 82.4, 85), "nobc": (101.0, 105.3, 131)}
PAIRS = (("canonical-pbc", "transposition-nobc"), ("canonical-pbc", "canonical-nobc"),
         ("transposition-pbc", "transposition-nobc"), ("canonical-nobc", "transposition-nobc"),
         ("canonical-pbc", "transposition-pbc"))
CALIBRATED = "The calibrated robot: the paper's protocol, neutral transposition"
EARLIER = "Earlier: the 3 N m robot, host transposition (superseded)"


@dataclasses.dataclass(frozen=True)
class Experiment:
    """One robot's pair of campaigns and where its figures go.

    Attributes:
        stage1: The stage-1 campaign file (the pools).
        stage2: The stage-2 campaign file (the four cells).
        folder: docs/experiments/<folder>: its ``report`` and ``report-stage1`` figures and
            its discussion.md.
    """

    stage1: Path
    stage2: Path
    folder: str

    def results(self, stage2: bool) -> Path:
        """A stage's results folder, as its campaign file names it."""
        return ROOT / load_campaign(self.stage2 if stage2 else self.stage1).spec.results

    def report(self, stage2: bool) -> Path:
        """Where a stage's figures go."""
        return EXPERIMENTS / self.folder / ("report" if stage2 else "report-stage1")


PAPER_EXPERIMENT = Experiment(CAMPAIGNS / "bloat-transposition-paper-stage1.toml",
                              CAMPAIGNS / "bloat-transposition-paper-stage2.toml",
                              "bloat-transposition-paper")
EARLIER_EXPERIMENT = Experiment(CAMPAIGNS / "bloat-transposition-stage1.toml",
                                CAMPAIGNS / "bloat-transposition-stage2.toml",
                                "bloat-transposition")


def _effort(row: dict) -> str:
    if row["effort"] == float("inf"):
        return "unbounded"
    return (f"{row['effort']:,.0f} at gen {row['effort_at']} "
            f"[{row['effort_low']:,.0f}, {row['effort_high']:,.0f}]")


def _size(value: float | None) -> str:
    return "-" if value is None else f"{value:.0f}"


def _figures(report: Path, what: str) -> list[str]:
    folder = report.relative_to(EXPERIMENTS).as_posix()
    return [f"![{what}: fitness convergence]({folder}/convergence.png)",
            f"![{what}: P(success) by generation]({folder}/success.png)",
            f"![{what}: program size]({folder}/size.png)"]


def stage1_lines(experiment: Experiment, figures: bool = True) -> tuple[list[str], int]:
    """The pools beside Table 2's stage-1 rows, with the mean size of each pool's 6 best
    (SSeedavr; their figures into the experiment's stage-1 report if ``figures``), and the
    number of stage-1 runs."""
    stage1 = experiment.results(stage2=False)
    if not any(stage1.glob("*/seed-*.json")):
        return ["No stage-1 run has finished yet."], 0
    cases = load_results(stage1)
    report = experiment.report(stage2=False)
    if figures:
        build_campaign_report(stage1, report)
    seeds = pool_seed_sizes(stage1, experiment.stage2)
    lines = ["| pool | runs | reached 100 (95% CI) | generations run: median (range) | mean "
             "best-of-run fitness (sd) | final generation's mean fitness | mean size: "
             "generation 0, final (Savr) | its 6 best's mean size (SSeedavr) | best-of-run "
             "gaits | paper: Favr, Savr, SSeedavr |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for case, row in zip(cases, case_table(cases), strict=True):
        final_mean = statistics.fmean(r["per_generation"]["mean"][-1] for r in case.runs)
        first_size = statistics.fmean(r["per_generation"]["mean_nodes"][0] for r in case.runs)
        generations = [r["generations"] for r in case.runs]
        favr, savr, seed = PAPER_STAGE1.get(row["case"], (float("nan"),) * 3)
        lines.append(f"| {row['case']} | {row['runs']} | "
                     f"{success_interval(row['successes'], row['runs'])} | "
                     f"{statistics.median(generations):g} ({min(generations)}-"
                     f"{max(generations)}) | "
                     f"{row['best_mean']:.1f} ({row['best_sd']:.1f}) | {final_mean:.1f} | "
                     f"{first_size:.0f}, {row['final_nodes']:.0f} | "
                     f"{_size(seeds.get(row['case']))} | "
                     f"{', '.join(f'{g} {c}' for g, c in row['gaits'].items())} | "
                     f"{favr:g}, {savr:g}, {seed:g} |")
    lines += ["", *_figures(report, "Stage 1")]
    return lines, sum(len(case.runs) for case in cases)


def _cells_seeds(stage1: Path, stage2_file: Path) -> dict[str, tuple[str, float | None]]:
    """Per stage-2 cell: its pool's name and the mean size of its 6 seeds (``None`` where
    the pool, read from ``stage1``, cannot give them yet)."""
    found: dict[str, tuple[str, float | None]] = {}
    for case in load_campaign(stage2_file).cases:
        pools = tuple(str(stage1 / Path(entry).name) for entry in case.config.seeding.pool)
        seeding = dataclasses.replace(case.config.seeding, pool=pools)
        pool = ",".join(Path(entry).name for entry in pools)
        try:
            seeds = choose_seeds(seeding, case.config.genotype)
        except PoolError:
            found[case.name] = (pool, None)
            continue
        found[case.name] = (pool, statistics.fmean(size(seed.genotype) for seed in seeds))
    return found


def seed_sizes(stage1: Path, stage2_file: Path) -> dict[str, float | None]:
    """SSeedavr per stage-2 cell: the mean size of the 6 seeds it starts from (its pool read
    from ``stage1``, where the stage-1 results are)."""
    return {cell: mean for cell, (_, mean) in _cells_seeds(stage1, stage2_file).items()}


def pool_seed_sizes(stage1: Path, stage2_file: Path) -> dict[str, float | None]:
    """SSeedavr per stage-1 pool: the mean size of the 6 seeds stage 2 takes from it."""
    return {pool: mean for pool, mean in _cells_seeds(stage1, stage2_file).values()}


def stage2_lines(experiment: Experiment, figures: bool = True) -> tuple[list[str], int]:
    """Table 2 beside the paper's, the Fisher tests (the figures into the experiment's
    report if ``figures``), and the number of runs."""
    stage2 = experiment.results(stage2=True)
    if not any(stage2.glob("*/seed-*.json")):
        return ["No stage-2 run has finished yet."], 0
    cases = load_results(stage2)
    report = experiment.report(stage2=True)
    if figures:
        build_campaign_report(stage2, report)
    rows = {row["case"]: row for row in case_table(cases)}
    finals = {case.name: statistics.fmean(r["per_generation"]["mean"][-1] for r in case.runs)
              for case in cases}
    seeds = seed_sizes(experiment.results(stage2=False), experiment.stage2)
    lines = ["| cell | n | successes (95% CI) | paper, of 40 | mean best-of-run fitness | "
             "final generation's mean fitness (Favr; paper) | final mean size (Savr; paper) | "
             "seeds' mean size (SSeedavr; paper) | effort E (95% CI) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, (successes, favr, savr, seed_paper) in PAPER.items():
        row = rows.get(name)
        if row is None:
            lines.append(f"| {name} | 0 | - | {successes} | - | - ({favr:g}) | - ({savr}) | "
                         f"- ({seed_paper}) | - |")
            continue
        lines.append(f"| {name} | {row['runs']} | "
                     f"{success_interval(row['successes'], row['runs'])} | {successes} | "
                     f"{row['best_mean']:.1f} | {finals[name]:.1f} ({favr:g}) | "
                     f"{row['final_nodes']:.0f} ({savr}) | {_size(seeds.get(name))} "
                     f"({seed_paper}) | {_effort(row)} |")
    lines += ["", "Fisher's exact test (two-sided) between cells, ours and on the paper's "
              "own counts, and each cell of ours against the paper's count of 40:", "",
              "| cells | ours: p | paper: p |", "|---|---|---|"]
    for first, second in PAIRS:
        paper = fisher_exact(PAPER[first][0], PAPER_RUNS, PAPER[second][0], PAPER_RUNS)
        if first in rows and second in rows:
            a, b = rows[first], rows[second]
            ours = f"{fisher_exact(a['successes'], a['runs'], b['successes'], b['runs']):.3g}"
        else:
            ours = "-"
        lines.append(f"| {first} against {second} | {ours} | {paper:.3g} |")
    lines += ["", "| cell | ours | paper | p (ours against the paper's) |", "|---|---|---|---|"]
    for name, row in rows.items():
        if name in PAPER:
            paper_k = PAPER[name][0]
            p = fisher_exact(row["successes"], row["runs"], paper_k, PAPER_RUNS)
            lines.append(f"| {name} | {row['successes']}/{row['runs']} | {paper_k}/40 | "
                         f"{p:.3g} |")
    lines += ["", *_figures(report, "Stage 2")]
    return lines, sum(row["runs"] for row in rows.values())


def section(experiment: Experiment, setup: Callable[[int, int], str], heading: str,
            figures: bool) -> tuple[list[str], int]:
    """One robot's lines (``setup(stage1_runs, stage2_runs)``, the pools, Table 2) and its
    number of runs, stage 1 and stage 2 together."""
    pools, pool_runs = stage1_lines(experiment, figures)
    table, runs = stage2_lines(experiment, figures)
    return ([setup(pool_runs, runs), "", f"{heading} Stage 1: the pools", "", *pools, "",
             f"{heading} Stage 2: Table 2 beside the paper's", "", *table],
            pool_runs + runs)


def _calibrated_setup(pool_runs: int, runs: int) -> str:
    return (
        f"**n = {pool_runs} stage-1 runs** (40 planned per pool) and **{runs} stage-2 runs** "
        "(per cell below; at least 20 in each extreme cell and 10 in each middle cell "
        "planned), **on the calibrated robot** (`configs/paper.toml`; "
        "docs/experiments/calibration.md). Stage 2 starts once the pools are final, so that "
        "every stage-2 run of a cell has the same 6 seeds. Commands: `snakebot campaign "
        "experiments/campaigns/bloat-transposition-paper-stage1.toml`, then `... "
        "bloat-transposition-paper-stage2.toml --cases canonical-pbc,transposition-nobc "
        "--runs 20` (the two extreme cells) and `... --cases canonical-nobc,"
        "transposition-pbc --runs 10` (the middle cells); this page: `python "
        "experiments/bloat_transposition.py --page`. The paper's protocol: stage 1, "
        "sensorless Snakebots on flat ground with parsimony pressure (fitness - 0.1 x nodes, "
        "pBC) or without bloat control (noBC), 40 runs each, until fitness 100 or 80 "
        "generations; stage 2, sensing Snakebots in the corridor (3.6 m long: the paper's "
        "\"normalized fitness of 120 corresponds to the distance required to be traveled "
        "during the trial in order to clear a narrow corridor\", 2.4 body lengths), "
        "parsimony pressure on, until fitness 120 or 80 generations, seeded with the 6 best "
        "best-of-run programs of a pool, canonically (6 + 194 random) or by neutral genetic "
        "transposition (6 + 194 that each move exactly as one of the seeds, inside random "
        "code, each with its own random sensor chromosome; docs/gp.md).")


def _earlier_setup(pool_runs: int, runs: int) -> str:
    return (
        f"**n = {runs} stage-2 runs** in all (40 planned per cell; per cell below), "
        f"**{pool_runs} stage-1 runs** (40 planned per pool). Commands: `snakebot campaign "
        "experiments/campaigns/bloat-transposition-stage1.toml`, then `... "
        "bloat-transposition-stage2.toml` (the two extreme cells first: `--cases "
        "canonical-pbc,transposition-nobc --runs 20`). Stage 2: sensing Snakebots in the "
        "corridor (3 m long), parsimony pressure on, until fitness 120 (the corridor cleared) "
        "or 80 generations, seeded with the 6 best programs of a stage-1 pool, canonically "
        "(6 + 194 random) or by genetic transposition (6 + 194 built around them). **These "
        "runs are of the 3 N m robot and used the host transposition** (`method = "
        "\"host-transposition\"`, docs/gp.md): each seed's branches at random leaves of "
        "random host trees, so that a transposed individual did not move as its seed; the "
        "paper's transposition is neutral, and `transposition` now is.")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--page", action="store_true", help=f"write {PAGE.relative_to(ROOT)}")
    args = parser.parse_args()
    current, n_current = section(PAPER_EXPERIMENT, _calibrated_setup, "###", args.page)
    earlier, n_earlier = section(EARLIER_EXPERIMENT, _earlier_setup, "###", args.page)
    print("\n".join(current))
    if not args.page:
        return 0
    return write_robot_sections(
        "bloat-transposition", "Bloat and genetic transposition",
        Section(CALIBRATED, current, n_current, PAPER_EXPERIMENT.folder),
        Section(EARLIER, earlier, n_earlier, EARLIER_EXPERIMENT.folder),
        missing="campaigns (`experiments/campaigns/bloat-transposition-paper-stage1.toml`, "
        "`-stage2.toml`) have", superseded="its pools, its transposition and its corridor are",
        records=[map_section()])


if __name__ == "__main__":
    sys.exit(main())
