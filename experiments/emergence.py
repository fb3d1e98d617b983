"""Experiment: does sidewinding emerge on flat ground in every run, as in the 2006 paper?

``run`` evolves ``--runs`` independent runs of ``configs/emergence.toml`` (population 200,
80 generations, no early stop), seeds 1..N, one after another with ``snakebot evolve`` into
``runs/emergence/seed-N``. It is resumable: a finished run is skipped, an interrupted one
continues from its checkpoint (``--resume``), so the command can be stopped and started
again at any time. As each run ends its small record goes to
``docs/experiments/emergence/seed-N.json`` (with its best-of-run program as
``seed-N.xml``), which is what gets committed; run directories stay out of git.

``report`` reads those records and the calibrated robot's campaign summaries
(``experiments/campaigns/emergence-paper.toml``) and writes ``docs/experiments/emergence.md``
and ``emergence.png``: for each robot the two readings of every run (the paper's: the best
of the first generation whose best reached the line; ours: the best of generation 79;
:mod:`snakebot.analysis.readings`), each judged sidewinding by the index and by the gait
class with Clopper-Pearson intervals, the generations reached, the mean fitness by class and
Koza's effort for "a sidewinder over the line"; and per run both readings with the final
best's gait measures.

Usage: ``python experiments/emergence.py run [--runs 10] [--workers 2]`` then
``python experiments/emergence.py report [--fitness-line 100]``
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import statistics
import subprocess
import sys
from pathlib import Path

from snakebot.analysis.readings import (
    READINGS,
    ReadingSummary,
    RunHistory,
    mean_by_class,
    read,
    summarise,
)
from snakebot.analysis.stats import clopper_pearson
from snakebot.common import runfolder
from snakebot.common.config import load_config
from snakebot.common.files import read_jsonl, write_atomic
from snakebot.common.genotype import parse_document, size
from snakebot.master.campaign import top_programs
from snakebot.problems import PROBLEMS
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pages import reclassified

# The checkout this script belongs to (configs, run directories, records). The snakebot it
# runs is the one installed for the interpreter, so a long campaign can run on a frozen
# install while the checkout changes (see docs/experiments/emergence.md).
ROOT = Path(__file__).resolve().parent.parent

CONFIG = ROOT / "configs" / "emergence.toml"
RUNS = ROOT / "runs" / "emergence"
RECORDS = ROOT / "docs" / "experiments" / "emergence"
TOP = 6  # programs of each run's final population kept to seed later campaigns
PAGE = ROOT / "docs" / "experiments" / "emergence.md"
CALIBRATED = ROOT / "docs" / "experiments" / "emergence-paper" / "results" / "paper"
CALIBRATION = "e4f12fe"  # the commit that fixed configs/paper.toml, before any run on it


def _finished(run_dir: Path, generations: int) -> bool:
    summary = run_dir / runfolder.SUMMARY
    if not summary.exists():
        return False
    data = json.loads(summary.read_text())
    return data.get("generations") == generations and data.get("stop_reason") == "budget"


def record(seed: int, run_dir: Path) -> dict:
    """The small committed record of one finished run."""
    summary = json.loads((run_dir / runfolder.SUMMARY).read_text())
    log = read_jsonl(run_dir / runfolder.LOG)
    return {
        "seed": seed,
        "command": f"snakebot evolve --config configs/emergence.toml --seed {seed} "
                   f"--out runs/emergence/seed-{seed}",
        "summary": summary,
        "curve": [r["best_so_far"] for r in log],
        "best_per_generation": [[r["best"], r.get("best_gait"),
                                 r.get("best_sidewinding_index")] for r in log],
        "gaits_per_generation": [r.get("gaits", {}) for r in log],
        "mean_nodes": [r["mean_nodes"] for r in log],
    }


def run(args: argparse.Namespace) -> int:
    """Evolve every run not yet finished (resuming interrupted ones); record each."""
    config = load_config(CONFIG)
    RECORDS.mkdir(parents=True, exist_ok=True)
    for seed in range(1, args.runs + 1):
        run_dir = RUNS / f"seed-{seed}"
        if not _finished(run_dir, config.gp.generations):
            if (run_dir / "checkpoint.json").exists():
                options = ["--resume", str(run_dir)]
            else:
                options = ["--config", str(CONFIG), "--seed", str(seed), "--out", str(run_dir)]
            options += ["--workers", str(args.workers)]
            print(f"=== run {seed} of {args.runs}: snakebot evolve {' '.join(options)}",
                  flush=True)
            RUNS.mkdir(parents=True, exist_ok=True)
            # Not in the checkout's root, where ./snakebot would shadow the installed one.
            code = subprocess.run([sys.executable, "-m", "snakebot", "evolve", *options],
                                  cwd=RUNS, check=False).returncode
            if code != 0 or not _finished(run_dir, config.gp.generations):
                print(f"run {seed} stopped (exit {code}); start again to resume it",
                      file=sys.stderr)
                return code or 1
        write_atomic(RECORDS / f"seed-{seed}.json", json.dumps(record(seed, run_dir)) + "\n")
        best = (run_dir / runfolder.BEST).read_text()
        write_atomic(RECORDS / f"seed-{seed}.xml", best)
        write_atomic(RECORDS / f"seed-{seed}.top.xml",
                     top_programs(run_dir, TOP, PROBLEMS["snakebot"]))
    return 0


def _load_records() -> list[tuple[dict, str]]:
    records = []
    for path in sorted(RECORDS.glob("seed-*.json"), key=lambda p: int(p.stem.split("-")[1])):
        records.append((json.loads(path.read_text()), path.with_suffix(".xml").read_text()))
    return records


def _calibrated_records() -> list[dict]:
    """The calibrated robot's finished runs (campaign summaries), by seed."""
    paths = CALIBRATED.glob("seed-*.json")
    return [json.loads(p.read_text()) for p in sorted(paths, key=_seed_of)]


def _seed_of(path: Path) -> int:
    return int(path.name.split(".")[0].split("-")[1])


def _share(k: int, n: int) -> str:
    low, high = clopper_pearson(k, n)
    return f"{k} of {n}: P = {k / n:.2f} [{low:.2f}, {high:.2f}]"


def _generations(summary: ReadingSummary) -> str:
    if not summary.generations:
        return f"0 of {summary.runs}"
    values = sorted(summary.generations)
    return (f"{len(values)} of {summary.runs}, first at generation {values[0]} to "
            f"{values[-1]} (median {statistics.median(values):g})")


def _effort(summary: ReadingSummary) -> str:
    if summary.effort == float("inf"):
        return "unbounded (no success)"
    return f"{summary.effort:,.0f} (at generation {summary.effort_generation})"


def readings_table(robots: list[tuple[str, list[RunHistory]]], population: int,
                   line: float) -> list[str]:
    """Robot x reading: the paper's protocol and ours, side by side with the paper."""
    lines = ["| robot | reading | runs | a best reached the line | sidewinding by the index "
             "(>= 0.7, elongated body) | classed sidewinding | mean fitness of the read bests "
             f"by class | Koza's effort, a sidewinder over {line:g} |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |",
             "| the paper (Tanev et al. 2006, Fig. 3) | stop at 100 | 10 | plotted in Fig. 3(b), "
             "its probability of success (the values are not in our copy) "
             "| 10 of 10 (\"emerged in all 10 independent runs\") | - | not reported "
             "| not reported |"]
    names = {"paper": f"the paper's: first best over {line:g}", "extension":
             "ours: generation 79"}
    for robot, histories in robots:
        if not histories:
            lines.append(f"| {robot} | - | 0 (not run yet) | | | | | |")
            continue
        for reading in READINGS:
            summary = summarise(histories, reading, population, line)
            lines.append(
                f"| {robot} | {names[reading]} | {summary.runs} | {_generations(summary)} | "
                f"{_share(summary.by_index, summary.runs)} | "
                f"{_share(summary.by_class, summary.runs)} | {mean_by_class(summary)} | "
                f"{_effort(summary)} |")
    return lines


def run_table(histories: list[RunHistory], finals: list[dict], line: float) -> list[str]:
    """Per run: the paper's reading beside ours, with the final best's gait measures."""
    lines = ["| seed | the paper's: generation | fitness | class | index | ours: fitness "
             "(gen. 79) | class | index | airborne | elongated | turned over | nodes |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for history, final in zip(histories, finals, strict=True):
        paper, ours = read(history, "paper", line), read(history, "extension", line)
        mark = "" if paper.reached else " (never reached)"
        lines.append(
            f"| {history.seed} | {paper.generation}{mark} | {paper.fitness:.1f} | {paper.gait} "
            f"| {paper.index:.2f} | {ours.fitness:.1f} | {ours.gait} | {ours.index:.2f} | "
            f"{final['airborne_share']:.2f} | {final['elongated_share']:.2f} | "
            f"{final['roll_turns']:.1f} | {final['nodes']} |")
    return lines


def report(args: argparse.Namespace) -> int:
    """Write the page and the figure from the committed records."""
    config = load_config(CONFIG)
    records = _load_records()
    if not records:
        print("no finished runs yet", file=sys.stderr)
        return 1
    models = ModelCache()
    line = args.fitness_line
    strong, strong_finals = [], []
    for data, xml in records:
        genotype, _meta = parse_document(xml)
        gait = evaluate_genotype(genotype, config.sim, models).gait
        strong.append(reclassified(RunHistory.from_emergence_record(data), RECORDS,
                                   config.sim, models))
        strong_finals.append({**dataclasses.asdict(gait), "nodes": size(genotype)})
    calibrated_data = _calibrated_records()
    paper_sim = load_config([CONFIG, ROOT / "configs" / "paper.toml"]).sim
    calibrated = [reclassified(RunHistory.from_campaign_record(d), CALIBRATED, paper_sim, models)
                  for d in calibrated_data]
    calibrated_finals = [{**d["best"]["gait"], "nodes": d["best"]["nodes"]}
                         for d in calibrated_data]
    _figure([("the 3 N m robot", [d["curve"] for d, _xml in records]),
             ("the calibrated robot", [d["per_generation"]["best_so_far"]
                                       for d in calibrated_data])],
            ROOT / "docs" / "experiments" / "emergence.png", line)
    population = config.gp.population
    page = [
        "# Experiment: emergence of sidewinding on flat ground", "",
        "The 2006 paper (Tanev, Ray and Shimohara, sec. 3.1, Table 1, Fig. 3): 10 independent "
        "runs, population 200, on flat ground, fitness the distance in any direction, "
        "\"sidewinding locomotion (defined as locomotion predominantly perpendicular to the "
        "long axis of Snakebot) emerged in all 10 independent runs of GP\". A run ends at "
        "\"a normalized fitness of 100 (one of the termination criteria shown in Table 1)\" "
        "or at its generation budget. Our runs go on to 80 generations with no stop; a run "
        "that stops at 100 is their prefix, so each run gives two readings (analysis/"
        "readings.py): **the paper's**, the best of the first generation whose best reached "
        f"{line:g} (of the last generation where none did), and **ours**, the extension, the "
        "best of generation 79. Each read best is judged sidewinding by its gait class "
        "(docs/gaits.md), re-measured by today's classifier (mended in issue 51 after 51 "
        "programs were watched) where the run kept the read best's program (both readings "
        "of the calibrated robot's runs; the 3 N m robot's kept only generation 79's), and, "
        "beside it, by the sidewinding index alone (measured only while the body is "
        "elongated; 0.7 or more = 45 degrees or more to its long axis), which says little: "
        "it is passed by 98% of the 800 generation bests of the calibrated robot's runs and "
        "91% of the 3 N m robot's, rollers and knots among them. Every other generation's "
        "best keeps the class recorded during the run (Koza's effort reads those). Koza's "
        "effort (z = 0.99) counts a "
        f"success at a generation's best of fitness {line:g} or more classed sidewinding; "
        "under the paper's protocol the run stops at its first best over the line, so only "
        "that best can succeed.", "",
        "- **The 3 N m robot** (docs/simulation.md): `python experiments/emergence.py run "
        f"--runs 10` (each run `snakebot evolve --config configs/emergence.toml --seed N`); "
        f"n = {len(strong)} runs, records in docs/experiments/emergence/.",
        "- **The calibrated robot** (`configs/paper.toml`: the same robot with its servos' "
        f"no-load speed at 30 rev/min; calibrated on Fig. 4 alone in commit {CALIBRATION}, "
        "before any run on it; docs/experiments/calibration.md): `snakebot campaign "
        "experiments/campaigns/emergence-paper.toml` (each run as `snakebot evolve --config "
        "configs/emergence.toml --config configs/paper.toml --seed N`); "
        f"n = {len(calibrated)} of 10 runs finished, summaries in "
        "docs/experiments/emergence-paper/results/paper/ (`seed-N.at-target.xml`: the "
        "paper's best-of-run program).", "",
        f"Then `python experiments/emergence.py report --fitness-line {line:g}`; "
        f"{platform.machine()}, 2 local workers, MuJoCo 4.0.1.", "",
        "## Robot x reading", "",
        *readings_table([("the 3 N m robot", strong), ("the calibrated robot", calibrated)],
                        population, line), "",
        "Intervals: 95% Clopper-Pearson.", "",
        "## Per run: the 3 N m robot", "",
        "The final best re-measured with the current gait measures (airborne: share of the "
        "control steps with no segment on the ground; elongated: share of the 1 s windows with "
        "the body elongated).", "",
        *run_table(strong, strong_finals, line), "",
        "## Per run: the calibrated robot", "",
        *(run_table(calibrated, calibrated_finals, line) if calibrated
          else ["No run has finished yet."]), "",
        "![best so far, each run](emergence.png)", "",
    ]
    write_atomic(PAGE, "\n".join(page) + "\n" + _discussion())
    print(f"wrote {PAGE}")
    return 0


def _discussion() -> str:
    path = RECORDS / "discussion.md"
    return path.read_text() if path.exists() else ""


def _figure(robots: list[tuple[str, list[list[float]]]], out: Path, line: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, len(robots), figsize=(12, 4.2), sharey=True)
    for axis, (label, curves) in zip(axes, robots, strict=True):
        for seed, curve in enumerate(curves, start=1):
            axis.plot(curve, label=f"seed {seed}")
        axis.axhline(line, color="k", ls=":", lw=1, label=f"the paper's stop ({line:g})")
        axis.set_xlabel("generation")
        axis.set_title(f"{label}: each run's best so far (n = {len(curves)})", fontsize=10)
        axis.grid(alpha=0.3)
    axes[0].set_ylabel("best fitness so far")
    axes[0].legend(fontsize=7, ncol=2)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    plt.close(figure)


def main() -> int:
    """``run`` or ``report``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    run_parser = commands.add_parser("run", help="evolve (or resume) the runs")
    run_parser.add_argument("--runs", type=int, default=10)
    run_parser.add_argument("--workers", type=int, default=2)
    run_parser.set_defaults(handler=run)
    report_parser = commands.add_parser("report", help="write the page from the records")
    report_parser.add_argument("--fitness-line", type=float, default=100.0)
    report_parser.set_defaults(handler=report)
    args = parser.parse_args()
    return args.handler(args)


if __name__ == "__main__":
    raise SystemExit(main())
