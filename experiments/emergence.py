"""Experiment: does sidewinding emerge on flat ground in every run, as in the 2006 paper?

``run`` evolves ``--runs`` independent runs of ``configs/emergence.toml`` (population 200,
80 generations, no early stop), seeds 1..N, one after another with ``snakebot evolve`` into
``runs/emergence/seed-N``. It is resumable: a finished run is skipped, an interrupted one
continues from its checkpoint (``--resume``), so the command can be stopped and started
again at any time. As each run ends its small record goes to
``docs/experiments/emergence/seed-N.json`` (with its best-of-run program as
``seed-N.xml``), which is what gets committed; run directories stay out of git.

``report`` reads those records (re-measuring each best-of-run program with the current gait
measures) and writes ``docs/experiments/emergence.md`` and ``emergence.png``: per run the
best fitness, the generation it was found, its gait class, sidewinding index and size;
P(sidewinding best-of-run) with a Clopper-Pearson interval; the mean best fitness by gait
class; and Koza's effort for "a sidewinder with fitness over F".

Usage: ``python experiments/emergence.py run [--runs 10] [--workers 2]`` then
``python experiments/emergence.py report [--fitness-line 100]``
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
from collections import Counter
from pathlib import Path

from snakebot.analysis.stats import clopper_pearson, computational_effort, success_probability
from snakebot.common.config import load_config
from snakebot.common.files import read_jsonl, write_atomic
from snakebot.common.genotype import parse_document, size
from snakebot.common.problems import PROBLEMS
from snakebot.master.campaign import top_programs
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache

# The checkout this script belongs to (configs, run directories, records). The snakebot it
# runs is the one installed for the interpreter, so a long campaign can run on a frozen
# install while the checkout changes (see docs/experiments/emergence.md).
ROOT = Path(__file__).resolve().parent.parent

CONFIG = ROOT / "configs" / "emergence.toml"
RUNS = ROOT / "runs" / "emergence"
RECORDS = ROOT / "docs" / "experiments" / "emergence"
TOP = 6  # programs of each run's final population kept to seed later campaigns
PAGE = ROOT / "docs" / "experiments" / "emergence.md"


def _finished(run_dir: Path, generations: int) -> bool:
    summary = run_dir / "summary.json"
    if not summary.exists():
        return False
    data = json.loads(summary.read_text())
    return data.get("generations") == generations and data.get("stop_reason") == "budget"


def record(seed: int, run_dir: Path) -> dict:
    """The small committed record of one finished run."""
    summary = json.loads((run_dir / "summary.json").read_text())
    log = read_jsonl(run_dir / "log.jsonl")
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
        best = (run_dir / "best.xml").read_text()
        write_atomic(RECORDS / f"seed-{seed}.xml", best)
        write_atomic(RECORDS / f"seed-{seed}.top.xml",
                     top_programs(run_dir, TOP, PROBLEMS["snakebot"]))
    return 0


def _load_records() -> list[tuple[dict, str]]:
    records = []
    for path in sorted(RECORDS.glob("seed-*.json"), key=lambda p: int(p.stem.split("-")[1])):
        records.append((json.loads(path.read_text()), path.with_suffix(".xml").read_text()))
    return records


def report(args: argparse.Namespace) -> int:
    """Write the page and the figure from the committed records."""
    config = load_config(CONFIG)
    records = _load_records()
    if not records:
        print("no finished runs yet", file=sys.stderr)
        return 1
    models = ModelCache()
    line = args.fitness_line
    rows, classes, sidewinder_curves = [], Counter(), []
    fitness_by_class: dict[str, list[float]] = {}
    for data, xml in records:
        genotype, _meta = parse_document(xml)
        remeasured = evaluate_genotype(genotype, config.sim, models)
        gait = remeasured.gait
        best = data["summary"]["best"]
        classes[gait.gait] += 1
        fitness_by_class.setdefault(gait.gait, []).append(remeasured.fitness)
        rows.append(f"| {data['seed']} | {remeasured.fitness:.1f} | {best['generation']} | "
                    f"{gait.gait} | {gait.sidewinding_index:.2f} | {size(genotype)} | "
                    f"{gait.airborne_share:.2f} | {gait.max_lift_m:.2f} | "
                    f"{gait.roll_turns:.1f} | {data['summary']['evaluations']} |")
        # Success by generation i: some generation's best up to i sidewinds with fitness
        # over the line (its class as measured when it was evaluated).
        curve, reached = [], 0.0
        for fitness, gait_class, _index in data["best_per_generation"]:
            if fitness is not None and fitness >= line and gait_class == "sidewinding":
                reached = 1.0
            curve.append(reached)
        sidewinder_curves.append(curve)
    n = len(records)
    k = classes["sidewinding"]
    low, high = clopper_pearson(k, n)
    probabilities = success_probability(sidewinder_curves, 1.0)
    effort, at = computational_effort(probabilities, config.gp.population)
    effort_text = (f"{effort:,.0f} individuals (at generation {at})" if effort != float("inf")
                   else "unbounded (no run succeeded)")
    _figure(records, ROOT / "docs" / "experiments" / "emergence.png")
    page = [
        "# Experiment: emergence of sidewinding on flat ground", "",
        f"`python experiments/emergence.py run --runs {n}` (each run: "
        f"`snakebot evolve --config configs/emergence.toml --seed N`), then "
        f"`python experiments/emergence.py report --fitness-line {line:g}`. "
        f"{platform.machine()}, 2 local workers. Population {config.gp.population}, "
        f"{config.gp.generations} generations, no early stop, flat ground, fitness in any "
        "direction, the papers' GP (docs/gp.md), the solid 3 N m Snakebot "
        "(docs/simulation.md). n = {n} runs finished.".replace("{n}", str(n)), "",
        "## Per run (best-of-run programs re-measured with the current gait measures)", "",
        "| seed | best fitness | found in generation | gait | sidewinding index | nodes "
        "| airborne | highest lift (m) | turned over | simulations |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        *rows, "",
        "## Against the paper", "",
        "| | the paper (Tanev et al. 2006, Fig. 3) | here |",
        "| --- | --- | --- |",
        f"| runs | 10 | {n} |",
        f"| best-of-run sidewinds | 10 of 10 | {k} of {n}: P = {k / n:.2f}, 95% "
        f"Clopper-Pearson [{low:.2f}, {high:.2f}] |",
        "| gait classes of the best-of-run programs | sidewinding only | "
        + ", ".join(f"{c} {v}" for c, v in classes.most_common()) + " |",
        f"| effort for a sidewinder with fitness over {line:g} (Koza, z = 0.99) | not "
        f"reported | {effort_text} |", "",
        "Mean best-of-run fitness by gait class: " + "; ".join(
            f"{c} {statistics.fmean(v):.1f} (n = {len(v)})"
            for c, v in sorted(fitness_by_class.items())) + ".", "",
        "![best so far, each run](emergence.png)", "",
    ]
    write_atomic(PAGE, "\n".join(page) + "\n" + _discussion())
    print(f"wrote {PAGE}")
    return 0


def _discussion() -> str:
    path = RECORDS / "discussion.md"
    return path.read_text() if path.exists() else ""


def _figure(records: list[tuple[dict, str]], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axis = plt.subplots(figsize=(7, 4))
    for data, _xml in records:
        axis.plot(data["curve"], label=f"seed {data['seed']}")
    axis.set_xlabel("generation")
    axis.set_ylabel("best fitness so far")
    axis.set_title("Emergence on flat ground: each run's best so far")
    axis.grid(alpha=0.3)
    axis.legend(fontsize=7, ncol=2)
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
