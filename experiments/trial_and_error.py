"""Trial and error over repertoires against re-evolution (issue 54; ours, beyond the papers).

Usage (from the repository's root)::

    python experiments/trial_and_error.py archives [--robots snakebot,hexapod] [--seeds 1,2,3]
    python experiments/trial_and_error.py adapt                # every archive, every damage
    python experiments/trial_and_error.py page                 # the page and its figures

``archives`` fills (or resumes, or skips when done) one repertoire per robot and seed in
``runs/trial-and-error/<robot>-seed-<N>`` (``experiments/repertoires/<robot>.toml``; the
Snakebot on the calibrated robot, ``configs/paper.toml``) and copies what a person reads of
each (its archive, log, summary and config) to
``docs/experiments/trial-and-error/archives/``. ``adapt`` runs ``snakebot adapt`` from those
committed archives for each damage: the Snakebot's 1, 2, 4 and 8 damaged segments of the
damage campaigns, the hexapod's six legs one at a time; twice each, once with Cully et al.'s
stop (a trial at 0.9 of the best prediction) and once to the full budget of 150 trials (for
the share of intact speed after 17 and after 150 trials). ``page`` writes
``docs/experiments/trial-and-error.md``.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
RUNS = ROOT / "runs" / "trial-and-error"
DOCS = ROOT / "docs" / "experiments" / "trial-and-error"
PAGE = ROOT / "docs" / "experiments" / "trial-and-error.md"
ROBOTS = {
    "snakebot": ["--config", "configs/paper.toml", "--config",
                 "experiments/repertoires/snakebot.toml"],
    "hexapod": ["--config", "experiments/repertoires/hexapod.toml"],
}
DAMAGES = {
    "snakebot": [("sim.damage", f"spread:{k}") for k in (1, 2, 4, 8)],
    "hexapod": [("hexapod.damage", f"legs:{leg}")
                for leg in ("L1", "R1", "L2", "R2", "L3", "R3")],
}
KEPT = ("archive.xml", "archive.csv", "log.jsonl", "summary.json", "config.toml")
BUDGET = 150
EARLY = 17  # Cully et al.'s simulation figures report after 17 and after 150 trials


def snakebot(*args: str) -> None:
    """Run a snakebot command from the repository's root; stop on its failure."""
    subprocess.run([sys.executable, "-m", "snakebot", *args], cwd=ROOT, check=True)


def archives(robots: list[str], seeds: list[int], workers: int) -> None:
    """Fill, resume or skip each robot's repertoire of each seed; copy what is kept."""
    for robot in robots:
        for seed in seeds:
            name = f"{robot}-seed-{seed}"
            out = RUNS / name
            summary = out / "summary.json"
            done = summary.exists() and json.loads(summary.read_text()).get(
                "stop_reason") == "budget"
            if not done and (out / "checkpoint.json").exists():
                print(f"{name}: resuming", file=sys.stderr, flush=True)
                snakebot("repertoire", "--resume", str(out), "--workers", str(workers))
            elif not done:
                shutil.rmtree(out, ignore_errors=True)
                print(f"{name}: filling", file=sys.stderr, flush=True)
                snakebot("repertoire", *ROBOTS[robot], "--seed", str(seed), "--workers",
                         str(workers), "--out", str(out))
            keep = DOCS / "archives" / name
            keep.mkdir(parents=True, exist_ok=True)
            for part in KEPT:
                shutil.copy2(out / part, keep / part)


def adapt(workers: int) -> None:
    """Every committed archive against every damage of its robot, both ways."""
    for folder in sorted((DOCS / "archives").iterdir()):
        robot = folder.name.split("-seed-")[0]
        for key, value in DAMAGES[robot]:
            case = value.replace(":", "-")
            for way, alpha in (("stop", "0.9"), ("budget", "1.0")):
                out = DOCS / "adapt" / folder.name / f"{case}-{way}"
                if (out / "summary.json").exists():
                    continue
                snakebot("adapt", str(folder), "--set", f"{key}={value}", "--trials",
                         str(BUDGET), "--alpha", alpha, "--workers", str(workers),
                         "--out", str(out))
                if way == "budget":
                    (out / "trials.png").unlink(missing_ok=True)  # the stop run's is kept


def _trials(folder: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in (folder / "trials.jsonl").read_text().splitlines()]


def _best_by(trials: list[dict[str, Any]], count: int) -> float:
    scored = [t["fitness"] for t in trials[:count] if t["fitness"] is not None]
    return max(scored, default=0.0)


def _cell(values: list[float], digits: int = 0) -> str:
    if not values:
        return "-"
    mean = statistics.fmean(values)
    return f"{mean:.{digits}f} ({min(values):.{digits}f}-{max(values):.{digits}f})"


def page() -> None:
    """Write the page from the committed archives and adaptations."""
    lines = ["# Trial and error over a repertoire, against re-evolution (issue 54; ours)", "",
             "Written by `python experiments/trial_and_error.py page`.", ""]
    for robot in ROBOTS:
        names = sorted(p.name for p in (DOCS / "archives").glob(f"{robot}-seed-*"))
        if not names:
            continue
        lines += [f"## {robot}", "", "| archive | batches | simulations | wall (s) | cells "
                  "filled | coverage | QD-score | best (intact) |", "|---|---|---|---|---|---|"
                  "---|---|"]
        for name in names:
            summary = json.loads((DOCS / "archives" / name / "summary.json").read_text())
            lines.append(f"| {name} | {summary['batches']} | {summary['evaluations']:,} | "
                         f"{summary['wall_s']:.0f} | {summary['filled']} of "
                         f"{summary['cells']} | {summary['coverage']:.1%} | "
                         f"{summary['qd_score']:.0f} | {summary['best']['fitness']:.1f} |")
        lines += ["", "| damage | n (archives) | trials to the stop | share of the intact "
                  "best at the stop | after 17 trials | after 150 trials |",
                  "|---|---|---|---|---|---|"]
        for _, value in DAMAGES[robot]:
            case = value.replace(":", "-")
            stops, at_stop, early, late = [], [], [], []
            for name in names:
                intact = json.loads((DOCS / "archives" / name / "summary.json").read_text())[
                    "best"]["fitness"]
                stop = DOCS / "adapt" / name / f"{case}-stop"
                full = DOCS / "adapt" / name / f"{case}-budget"
                if not (stop / "summary.json").exists() or not (full / "summary.json").exists():
                    continue
                stop_trials, full_trials = _trials(stop), _trials(full)
                stops.append(len(stop_trials))
                at_stop.append(100 * _best_by(stop_trials, BUDGET) / intact)
                early.append(100 * _best_by(full_trials, EARLY) / intact)
                late.append(100 * _best_by(full_trials, BUDGET) / intact)
            lines.append(f"| {value} | {len(stops)} | {_cell(stops)} | {_cell(at_stop)}% | "
                         f"{_cell(early)}% | {_cell(late)}% |")
        lines.append("")
    PAGE.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {PAGE}", file=sys.stderr)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    build = commands.add_parser("archives")
    build.add_argument("--robots", default=",".join(ROBOTS))
    build.add_argument("--seeds", default="1,2,3")
    build.add_argument("--workers", type=int, default=2)
    run = commands.add_parser("adapt")
    run.add_argument("--workers", type=int, default=0)
    commands.add_parser("page")
    args = parser.parse_args()
    if args.command == "archives":
        archives(args.robots.split(","), [int(s) for s in args.seeds.split(",")], args.workers)
    elif args.command == "adapt":
        adapt(args.workers)
    else:
        page()


if __name__ == "__main__":
    main()
