"""The page of the range-finders experiment (Tanev, Kuyucu and Shimohara 2012, sec. 4), from
the committed campaign summaries and best-of-run programs.

``experiments/campaigns/range-finders-paper.toml`` (the calibrated robot; earlier
``range-finders.toml``, the 3 N m robot, kept below on the page): the corridor without
range finders (``blind``), 10 runs, seeded from the stage-1 pool; the case with range
finders (``sensing``) is the canonical-pbc cell of the bloat experiment's stage 2 (the same
config and seeds: its runs are read from there, not run twice). Per case: n, the
runs that cleared the corridor (fitness 120) with their 95% Clopper-Pearson interval,
Fisher's exact test between the cases, the mean best-of-run fitness and the gait classes of
the best-of-run programs; for the sensing runs, whether each clearing program reads its
finders at all and whether it still clears the corridor with them blinded (every ``lrf``
replaced by 0, simulated again in the same corridor): a program that clears only with its
finders open is sensor-driven. ``snakebot report``'s figures of the results are on the page.

Usage (from the repository's root)::

    python experiments/range_finders.py            # print the tables
    python experiments/range_finders.py --page     # and write the page and its figures
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from snakebot.analysis.campaign_report import CaseResults, case_table, load_results, write_report
from snakebot.analysis.stats import fisher_exact
from snakebot.common.config import load_config
from snakebot.common.genotype import Genotype, Node, const, parse, serialise
from snakebot.common.result import EvalResult
from snakebot.common.sim_config import SimConfig
from snakebot.master.campaign import load_campaign
from snakebot.master.pool import read_programs
from snakebot.problems import DEFAULT as DEFAULT_PROBLEM
from snakebot.problems import PROBLEMS
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from corridor_map import map_section
from pages import CAMPAIGNS, EXPERIMENTS, ROOT, Section, success_interval, write_robot_sections

PAGE = EXPERIMENTS / "range-finders.md"
CLEARED = 120.0
# The paper's canonical cell seeded from the parsimonious pool (Table 2): 3 of 40 cleared.
PAPER_CANONICAL_PBC = 3
PAPER_RUNS = 40


@dataclasses.dataclass(frozen=True)
class Experiment:
    """One robot's blind campaign, its sensing case and where its figures go.

    Attributes:
        campaign: The blind case's campaign file.
        sensing: The sensing case's results: stage 2's canonical cell seeded with the
            parsimonious pool.
        folder: docs/experiments/<folder>: its ``report`` figures and its discussion.md.
    """

    campaign: Path
    sensing: Path
    folder: str


PAPER_EXPERIMENT = Experiment(
    CAMPAIGNS / "range-finders-paper.toml",
    EXPERIMENTS / "bloat-transposition-paper" / "stage2" / "canonical-pbc",
    "range-finders-paper")
EARLIER_EXPERIMENT = Experiment(CAMPAIGNS / "range-finders.toml",
                                EXPERIMENTS / "bloat-transposition" / "stage2" / "canonical-pbc",
                                "range-finders")
CALIBRATED = "The calibrated robot: a corridor of 120 in the papers' normalisation"
EARLIER = "Earlier: the 3 N m robot, a 3 m corridor (superseded)"


def _blinded(node: Node) -> Node:
    if node.tag == "lrf":
        return const(0.0)
    return Node(node.tag, tuple(_blinded(child) for child in node.children), node.value)


def blinded(genotype: Genotype) -> Genotype:
    """The same program with every range-finder reading replaced by 0."""
    return Genotype(horizontal=_blinded(genotype.horizontal),
                    vertical=_blinded(genotype.vertical), sensor=genotype.sensor)


def sensing_lines(case: Path) -> list[str]:
    """Per clearing sensing run (of the case folder ``case``): does its best program read
    its finders, and does it still clear the corridor blinded (simulated again here)."""
    config_path = case / "config.toml"
    if not config_path.exists():
        return []
    sim = load_config(config_path).sim
    models = ModelCache()
    lines = ["| run | best-of-run fitness | gait | reads its finders | fitness blinded "
             "(every lrf = 0) | clears blinded |", "|---|---|---|---|---|---|"]
    clearing, any_from_top = 0, False
    for path in sorted(case.glob("seed-*.best.xml"),
                       key=lambda p: int(p.name.split(".")[0].split("-")[1])):
        found = clearing_program(path, sim, models)
        if found is None:
            continue
        genotype, sighted, note = found
        clearing += 1
        any_from_top = any_from_top or bool(note)
        reads = genotype.uses_sensor
        blind = evaluate_xml(serialise(blinded(genotype)), sim, models) if reads else sighted
        blind_fitness = blind.fitness if blind.ok else 0.0
        gait = sighted.gait.gait if sighted.gait else ""
        lines.append(f"| {path.name.split('.')[0]}{note} | {sighted.fitness:.1f} | {gait} | "
                     f"{'yes' if reads else 'no'} | {blind_fitness:.1f} | "
                     f"{'yes' if blind_fitness >= CLEARED else 'no'} |")
    if not clearing:
        return ["No sensing run's best program clears the corridor."]
    if any_from_top:
        lines += ["", f"{FROM_TOP} The run cleared the corridor, but its best-of-run program "
                  "(ranked with the parsimony pressure) stops just short of it: the row is "
                  "the fittest clearing program among the run's final top programs "
                  "(`seed-N.top.xml`)."]
    return lines


FROM_TOP = "(*)"


def clearing_program(best: Path, sim: SimConfig,
                     models: ModelCache) -> tuple[Genotype, EvalResult, str] | None:
    """A run's program that clears the corridor, simulated again: its best-of-run program
    (``seed-N.best.xml``) where that clears, else the fittest clearing one of its final top
    programs (``seed-N.top.xml``: the best-of-run is ranked with the parsimony pressure, so a
    slightly smaller program just short of the line can outrank the one that cleared).

    Returns:
        The program, its evaluation and the row's mark (``""``, or FROM_TOP for a program
        of the top file); ``None`` where no program of the run clears.
    """
    text = best.read_text(encoding="utf-8")
    result = evaluate_xml(text, sim, models)
    if result.ok and result.fitness >= CLEARED:
        return parse(text), result, ""
    top = best.with_name(best.name.replace(".best.xml", ".top.xml"))
    if not top.exists():
        return None
    for seed in sorted(read_programs(top, PROBLEMS[DEFAULT_PROBLEM]),
                       key=lambda seed: -(seed.fitness or 0.0)):
        result = evaluate_xml(serialise(seed.genotype), sim, models)
        if result.ok and result.fitness >= CLEARED:
            return seed.genotype, result, f" {FROM_TOP}"
    return None


def gathered_cases(folder: Path, sensing: Path) -> list[CaseResults]:
    """The sensing case (the runs of the case folder ``sensing``, under that name) and the
    cases of this campaign's results ``folder``."""
    cases = []
    if any(sensing.glob("seed-*.json")):
        cell = next(c for c in load_results(sensing.parent) if c.name == sensing.name)
        cases.append(dataclasses.replace(cell, name="sensing"))
    if any(folder.glob("*/seed-*.json")):
        cases += load_results(folder)
    return cases


def table_lines(folder: Path, sensing: Path, report: Path,
                figures: bool = True) -> tuple[list[str], int]:
    """The two cases side by side (their figures into ``report`` if ``figures``), and the
    number of runs."""
    cases = gathered_cases(folder, sensing)
    if not cases:
        return ["No run has finished yet."], 0
    if figures:
        write_report(cases, report, "range finders: sensing (bloat stage 2, canonical-pbc) "
                     "and blind")
    rows = {row["case"]: row for row in case_table(cases)}
    lines = ["| case | n | cleared the corridor (95% CI) | mean best-of-run fitness (sd) | "
             "best-of-run gaits |", "|---|---|---|---|---|"]
    for name, row in rows.items():
        lines.append(f"| {name} | {row['runs']} | "
                     f"{success_interval(row['successes'], row['runs'])} | "
                     f"{row['best_mean']:.1f} ({row['best_sd']:.1f}) | "
                     f"{', '.join(f'{g} {c}' for g, c in row['gaits'].items())} |")
    if "sensing" in rows and "blind" in rows:
        a, b = rows["sensing"], rows["blind"]
        p = fisher_exact(a["successes"], a["runs"], b["successes"], b["runs"])
        lines += ["", f"Fisher's exact test (two-sided), sensing against blind: p = {p:.3g}."]
    for name in ("blind", "sensing"):
        if name in rows:
            row = rows[name]
            p = fisher_exact(row["successes"], row["runs"], PAPER_CANONICAL_PBC, PAPER_RUNS)
            lines += ["", f"{name.capitalize()} against the paper's canonical-pbc cell "
                      f"({PAPER_CANONICAL_PBC} of {PAPER_RUNS} sensing runs cleared; Fisher's "
                      f"exact test, two-sided): {row['successes']}/{row['runs']} against "
                      f"{PAPER_CANONICAL_PBC}/{PAPER_RUNS}, p = {p:.3g}."]
    folder_name = report.relative_to(EXPERIMENTS).as_posix()
    lines += ["", f"![Fitness convergence]({folder_name}/convergence.png)",
              f"![P(clearing the corridor)]({folder_name}/success.png)",
              f"![Program size]({folder_name}/size.png)"]
    return lines, sum(row["runs"] for row in rows.values())


def section(experiment: Experiment, setup: str, figures: bool) -> tuple[list[str], int]:
    """One robot's lines (``setup`` with its ``{n}`` filled in, the two cases, the sensing
    programs blinded) and its number of runs."""
    folder = ROOT / load_campaign(experiment.campaign).spec.results
    report = EXPERIMENTS / experiment.folder / "report"
    table, runs = table_lines(folder, experiment.sensing, report, figures=figures)
    sensing = sensing_lines(experiment.sensing) if runs else []
    return [setup.format(n=runs), "", "### Clearing the corridor", "", *table, "",
            "### Are the clearing programs sensor-driven?", "",
            "Each sensing run whose best program clears the corridor, simulated again with its "
            "range finders open and blinded (every `lrf` replaced by 0, the same corridor):",
            "", *(sensing or ["No sensing run yet."]), "",
            "The paper (sec. 4, after its ref. [11]) gives no success counts for this "
            "comparison: it reports that the evolved sensing Snakebots follow the walls, with "
            "and without touching them, by sensor-driven differential steering of a fast "
            "sidewinding gait."], runs


BOTH_CASES = (
    "The corridor is 5 D wide, with 3 large obstacles (0.5 m tall) on alternating sides and "
    "20 small boxes; fitness 120 = the corridor cleared (docs/environments.md). Both cases: "
    "the 6 best programs of the stage-1 pool + 194 random, parsimony pressure on, until 120 "
    "or 80 generations; `sensing` adds the range-finder chromosome and the `lrf` terminal.")
CALIBRATED_SETUP = (
    "**n = {n} runs** in all, **on the calibrated robot** (`configs/paper.toml`; "
    "docs/experiments/calibration.md) (per case below: blind, 10 planned; sensing, the runs "
    "of the bloat experiment's stage-2 canonical-pbc cell, 20 planned). Commands: `snakebot "
    "campaign experiments/campaigns/range-finders-paper.toml` (the blind case) and `snakebot "
    "campaign experiments/campaigns/bloat-transposition-paper-stage2.toml --cases "
    "canonical-pbc,transposition-nobc --runs 20` (the sensing case: that cell has the same "
    "config and seeds, so its runs are not made twice; a test keeps the two files in step), "
    "both after `bloat-transposition-paper-stage1.toml`, whose parsimonious pool seeds both "
    "cases; this page: `python experiments/range_finders.py --page`. The corridor is 3.6 m "
    "long: the paper's \"normalized fitness of 120 corresponds to the distance required to "
    "be traveled during the trial in order to clear a narrow corridor\", and 120 in the "
    "papers' normalisation (100 = two body lengths) is 2.4 body lengths of our 1.5 m robot. "
    + BOTH_CASES)
EARLIER_SETUP = (
    "**n = {n} runs** in all, **on the 3 N m robot** (`configs/3nm.toml`; docs/simulation.md) "
    "(per case below: blind, 10 planned; sensing, the runs of the bloat experiment's stage-2 "
    "canonical-pbc cell, 20 planned). Commands: `snakebot campaign experiments/campaigns/"
    "range-finders.toml` (the blind case) and `snakebot campaign experiments/campaigns/"
    "bloat-transposition-stage2.toml --cases canonical-pbc,transposition-nobc --runs 20` (the "
    "sensing case), both after `bloat-transposition-stage1.toml`, in a corridor 3 m long. "
    + BOTH_CASES)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--page", action="store_true", help=f"write {PAGE.relative_to(ROOT)}")
    args = parser.parse_args()
    current, n_current = section(PAPER_EXPERIMENT, CALIBRATED_SETUP, args.page)
    earlier, n_earlier = section(EARLIER_EXPERIMENT, EARLIER_SETUP, args.page)
    print("\n".join(current))
    if not args.page:
        return 0
    return write_robot_sections(
        "range-finders", "Range finders: the corridor with and without sensing",
        Section(CALIBRATED, current, n_current, PAPER_EXPERIMENT.folder),
        Section(EARLIER, earlier, n_earlier, EARLIER_EXPERIMENT.folder),
        missing="campaigns (`experiments/campaigns/range-finders-paper.toml`, "
        "`bloat-transposition-paper-stage2.toml`'s canonical-pbc cell) have",
        superseded="its corridor (cleared by walking 3 m, which the seeds did in the open) "
        "and its pool are",
        records=[map_section()])


if __name__ == "__main__":
    sys.exit(main())
