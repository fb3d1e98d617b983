"""Trial and error over repertoires against re-evolution (issue 54; ours, beyond the papers).

Usage (from the repository's root)::

    python experiments/trial_and_error.py archives [--robots snakebot,hexapod] [--seeds 1,2,3]
    python experiments/trial_and_error.py adapt                # every archive, every damage
    python experiments/trial_and_error.py renders              # strips of the gaits found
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

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from snakebot.analysis.stats import clopper_pearson

ROOT = Path(__file__).resolve().parent.parent
RUNS = ROOT / "runs" / "trial-and-error"
DOCS = ROOT / "docs" / "experiments" / "trial-and-error"
PAGE = ROOT / "docs" / "experiments" / "trial-and-error.md"
ROBOTS = {
    "snakebot": ["--config", "configs/paper.toml", "--config",
                 "experiments/repertoires/snakebot.toml"],
    "hexapod": ["--config", "experiments/repertoires/hexapod.toml"],
    # ours: the Snakebot's map with the re-evolution's 20 seeds in its first batch
    "snakebot-seeded": ["--config", "configs/paper.toml", "--config",
                        "experiments/repertoires/snakebot-seeded.toml"],
}
DAMAGES = {
    "snakebot": [("sim.damage", f"spread:{k}") for k in (1, 2, 4, 8)],
    "hexapod": [("hexapod.damage", f"legs:{leg}")
                for leg in ("L1", "R1", "L2", "R2", "L3", "R3")],
    "snakebot-seeded": [("sim.damage", f"spread:{k}") for k in (1, 2, 4, 8)],
}
KEPT = ("archive.xml", "archive.csv", "log.jsonl", "summary.json", "config.toml")
BUDGET = 150
LINE = 112.3  # the damage campaigns' line (docs/experiments/damage-stop/campaign.toml)
REEVOLUTION = ROOT / "docs" / "experiments" / "damage-stop" / "results"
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
            for way, how in (("stop", ["--alpha", "0.9"]), ("budget", ["--no-stop"])):
                out = DOCS / "adapt" / folder.name / f"{case}-{way}"
                if (out / "summary.json").exists():
                    continue
                snakebot("adapt", str(folder), "--set", f"{key}={value}", "--trials",
                         str(BUDGET), *how, "--workers", str(workers), "--out", str(out))
                if way == "budget":
                    (out / "trials.png").unlink(missing_ok=True)  # the stop run's is kept


def renders() -> None:
    """A strip of the best gait trial and error found for each damage, on the damaged
    robot, from each robot's first archive (to watch before believing its fitness)."""
    out = DOCS / "renders"
    out.mkdir(parents=True, exist_ok=True)
    for robot in ROBOTS:
        name = f"{robot}-seed-1"
        folder = DOCS / "archives" / name
        if not folder.exists():
            continue
        for key, value in DAMAGES[robot]:
            case = value.replace(":", "-")
            trials_dir = DOCS / "adapt" / name / f"{case}-budget"
            if not (trials_dir / "trials.jsonl").exists():
                continue
            scored = [t for t in _trials(trials_dir) if t["fitness"] is not None]
            best = max(scored, key=lambda t: t["fitness"])
            target = out / f"{name}-{case}.png"
            if not target.exists():
                snakebot("replay", str(folder / "archive.xml"), "--cell", str(best["cell"]),
                         "--set", f"{key}={value}", "--width", "240", "--height", "180",
                         "--out", str(target))


def _trials(folder: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in (folder / "trials.jsonl").read_text().splitlines()]


def _best_by(trials: list[dict[str, Any]], count: int) -> float:
    scored = [t["fitness"] for t in trials[:count] if t["fitness"] is not None]
    return max(scored, default=0.0)


def _first_at(trials: list[dict[str, Any]], line: float) -> int | None:
    """The number of trials until one reaches ``line`` (None: none of them)."""
    for number, trial in enumerate(trials, start=1):
        if trial["fitness"] is not None and trial["fitness"] >= line:
            return number
    return None


def _cell(values: list[float], digits: int = 0) -> str:
    if not values:
        return "-"
    mean = statistics.fmean(values)
    return f"{mean:.{digits}f} ({min(values):.{digits}f}-{max(values):.{digits}f})"


def _reached(successes: int, runs: int) -> str:
    low, high = clopper_pearson(successes, runs)
    return f"{successes}/{runs} ({low:.2f}-{high:.2f})"


def _summary(name: str) -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads((DOCS / "archives" / name / "summary.json").read_text())
    return loaded


def _reevolution(case: str) -> dict[str, Any]:
    """The damage-stop campaign's runs of a damage: simulations to the line, final best."""
    runs = [json.loads(path.read_text()) for path in
            sorted((REEVOLUTION / case).glob("seed-*.json"))]
    to_line = []
    for run in runs:
        reached = run.get("success_generation")
        if reached is not None:
            to_line.append(sum(run["per_generation"]["evaluations"][:reached + 1]))
    return {"n": len(runs), "to_line": to_line,
            "final": [100 * r["best"]["fitness"] / LINE for r in runs],
            "simulations": [r["evaluations"] for r in runs]}


def _growth_figure(robot: str, names: list[str]) -> str:
    """Coverage and QD-score by batch of a robot's archives, one line each."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (left, right) = plt.subplots(1, 2, figsize=(9, 3.2))
    for name in names:
        records = [json.loads(line) for line in
                   (DOCS / "archives" / name / "log.jsonl").read_text().splitlines()]
        batches = [r["batch"] for r in records]
        left.plot(batches, [100 * r["coverage"] for r in records], label=name)
        right.plot(batches, [r["qd_score"] for r in records], label=name)
    left.set_xlabel("batch")
    left.set_ylabel("coverage (% of cells)")
    right.set_xlabel("batch")
    right.set_ylabel("QD-score (sum of fitness)")
    left.legend(fontsize=7)
    figure.tight_layout()
    out = DOCS / f"{robot}-growth.png"
    figure.savefig(out, dpi=100)
    plt.close(figure)
    return out.name


def _archive_lines(robot: str, names: list[str]) -> list[str]:
    lines = [f"## {robot}: the archives", "",
             "| archive | batches | simulations (cache hits) | wall (s) | cells filled | "
             "coverage | QD-score | best, intact |", "|---|---|---|---|---|---|---|---|"]
    for name in names:
        summary = _summary(name)
        lines.append(f"| {name} | {summary['batches']} | {summary['evaluations']:,} "
                     f"({summary['cache_hits']:,}) | {summary['wall_s']:.0f} | "
                     f"{summary['filled']} of {summary['cells']} | {summary['coverage']:.1%} | "
                     f"{summary['qd_score']:.0f} | {summary['best']['fitness']:.1f} |")
    lines += ["", f"![coverage and QD-score by batch](trial-and-error/"
              f"{_growth_figure(robot, names)})", ""]
    return lines


def _adaptation_lines(robot: str, names: list[str]) -> list[str]:
    snake = robot.startswith("snakebot")
    head = ("| damage | n (archives) | trials to the stop | best at the stop, % of intact | "
            "after 17 trials | after 150 trials |")
    rule = "|---|---|---|---|---|---|"
    if snake:
        head += (f" reached the line {LINE} in 150 trials | trials to it | best after 150, "
                 f"% of the line |")
        rule += "---|---|---|"
    lines = [f"## {robot}: trial and error after damage", "",
             "Shares are of the archive's own intact best (Cully et al.'s measure), as mean "
             "(min-max) over the archives; a stop run stops at alpha 0.9 of the best "
             "prediction, a budget run (`--no-stop`) tries all 150.", "", head, rule]
    for _, value in DAMAGES[robot]:
        case = value.replace(":", "-")
        stops, at_stop, early, late, firsts, of_line = [], [], [], [], [], []
        for name in names:
            intact = _summary(name)["best"]["fitness"]
            stop = DOCS / "adapt" / name / f"{case}-stop"
            full = DOCS / "adapt" / name / f"{case}-budget"
            if not (stop / "summary.json").exists() or not (full / "summary.json").exists():
                continue
            stop_trials, full_trials = _trials(stop), _trials(full)
            stops.append(len(stop_trials))
            at_stop.append(100 * _best_by(stop_trials, BUDGET) / intact)
            early.append(100 * _best_by(full_trials, EARLY) / intact)
            late.append(100 * _best_by(full_trials, BUDGET) / intact)
            firsts.append(_first_at(full_trials, LINE))
            of_line.append(100 * _best_by(full_trials, BUDGET) / LINE)
        row = (f"| {value} | {len(stops)} | {_cell(stops)} | {_cell(at_stop)}% | "
               f"{_cell(early)}% | {_cell(late)}% |")
        if snake:
            hits = [f for f in firsts if f is not None]
            row += (f" {_reached(len(hits), len(firsts)) if firsts else '-'} | "
                    f"{_cell([float(h) for h in hits])} | {_cell(of_line)}% |")
        lines.append(row)
    return [*lines, ""]


def _reevolution_lines() -> list[str]:
    lines = ["## The Snakebot: re-evolution of the same damage (the damage-stop campaign)", "",
             "From `docs/experiments/damage-stop/results/` (`snakebot campaign "
             "experiments/campaigns/damage-stop.toml`, issue 51): the 2006 paper's protocol, "
             "20 programs at the line (the best of the emergence runs' first generations at "
             f"100 or more) + 180 random, 30 generations of 200; the line {LINE} is those "
             "seeds' own intact mean. Simulations are those run (cache hits excluded), up to "
             "and including the generation that reached the line.", "",
             "| damage | n (runs) | reached the line | simulations to it | simulations in "
             "all | best after 30 generations, % of the line |", "|---|---|---|---|---|---|"]
    for _, value in DAMAGES["snakebot"]:
        data = _reevolution(value.replace(":", "-"))
        if not data["n"]:
            continue
        lines.append(f"| {value} | {data['n']} | {_reached(len(data['to_line']), data['n'])} | "
                     f"{_cell([float(x) for x in data['to_line']])} | "
                     f"{_cell([float(x) for x in data['simulations']])} | "
                     f"{_cell(data['final'])}% |")
    return [*lines, ""]


def page() -> None:
    """Write the page from the committed archives and adaptations."""
    lines = ["# Trial and error over a repertoire, against re-evolution (issue 54; ours)", "",
             "Written by `python experiments/trial_and_error.py page`. Beyond the papers: the "
             "2006 paper adapts to damage by evolving again, and says of the alternative "
             "that trials \"conducted on-line, might be costly, time and energy consuming, "
             "and even dangerous for the artifact itself\"; Cully, Clune, Tarapore and "
             "Mouret (Nature 521, 2015) make the trials few instead: a map of gaits filled "
             "before deployment, then Bayesian optimisation over it. See PROTOCOL below for "
             "what was run.", ""]
    lines += PROTOCOL
    for robot in ROBOTS:
        names = sorted(p.name for p in (DOCS / "archives").glob(f"{robot}-seed-*"))
        if not names:
            continue
        lines += _archive_lines(robot, names)
        lines += _adaptation_lines(robot, names)
        if robot == "snakebot":
            lines += _reevolution_lines()
    lines += _watched_lines()
    lines += PAPERS
    lines += ["The reading of these tables: [trial-and-error/discussion.md]"
              "(trial-and-error/discussion.md).", ""]
    PAGE.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {PAGE}", file=sys.stderr)


# What each render shows, watched (issue 54: "Watch the chosen gaits before you celebrate
# them"); the class and fitness are `snakebot evaluate` of the rendered program on the
# damaged robot.
WATCHED = {
    "snakebot-seed-1-spread-1": "sliding, 70.3: an S-shaped body creeping diagonally",
    "snakebot-seed-1-spread-2": "sidewinding, 86.2",
    "snakebot-seed-1-spread-4": "tumbling, 61.0: coils into a knot and flails its way along",
    "snakebot-seed-1-spread-8": "rolling, 24.2: a nearly straight body rolling slowly sideways",
    "snakebot-seeded-seed-1-spread-1": "sidewinding, 166.5: an S-wave travelling across the "
                                       "body, round the dead centre joint",
    "snakebot-seeded-seed-1-spread-2": "sidewinding, 221.6",
    "snakebot-seeded-seed-1-spread-4": "sidewinding, 130.6: a long S moving across itself",
    "snakebot-seeded-seed-1-spread-8": "rolling, 69.5",
    "hexapod-seed-1-legs-L3": "walks: the body moves steadily across the floor on its five "
                              "working legs",
    "hexapod-seed-1-legs-R2": "turns and shuffles on five legs: the worst of the six cases",
}


def _watched_lines() -> list[str]:
    """The renders of the best gait found for each damage (first archive of each robot)."""
    lines = ["## Watched: the best gait found for each damage", "",
             "`python experiments/trial_and_error.py renders`: the best trial of each budget "
             "run of each robot's first archive, replayed on the damaged robot (`snakebot "
             "replay ARCHIVE/archive.xml --cell N --set <damage>`), six stills over the 16 s "
             "(the hexapod's 10 s).", ""]
    for path in sorted((DOCS / "renders").glob("*.png")):
        note = WATCHED.get(path.stem, "")
        lines += [f"- {path.stem}{': ' + note if note else ''}",
                  f"  ![{path.stem}](trial-and-error/renders/{path.name})"]
    return [*lines, ""]


PROTOCOL = [
    "## Protocol (ours, written before the runs)", "",
    "- Archives: `python experiments/trial_and_error.py archives` = for each robot and seed "
    "1, 2, 3, `snakebot repertoire` with `experiments/repertoires/<robot>.toml` (the Snakebot "
    "on the calibrated robot, `configs/paper.toml`, a 10 x 10 x 10 grid over roll_turns, "
    "resting_share, elongation; the hexapod a 1,000-cell CVT over its six duty factors), 400 "
    "random programs then 29 batches of 200 variants, in the master's process on one core "
    "(the wall times below were measured while other campaigns shared the machine's 2 "
    "cores: read them as an upper bound).",
    "- Adaptation: `python experiments/trial_and_error.py adapt` = for each archive and damage, "
    "`snakebot adapt ARCHIVE --set sim.damage=spread:K` (K = 1, 2, 4, 8, the damage "
    "campaigns' cases) or `--set hexapod.damage=legs:LEG` (each of six legs dead), twice: "
    "Cully et al.'s stop (a trial at 0.9 of the best prediction; `--alpha 0.9`) and the whole "
    "budget (`--no-stop --trials 150`, for the shares after 17 and 150 trials, the figures "
    "Cully et al. report). kappa 0.05, rho 0.4 (their values).",
    "- n: an adaptation is deterministic given its archive and damage (the Gaussian process, "
    "the UCB choice and the CPU engine's trials all are), so 10 adaptation runs of one "
    "archive would be 10 copies of one: the independent replicates are the archives, 3 per "
    "robot, and every figure below is over those 3 (the issue asked for 10 runs per case; "
    "10 independent archives per robot did not fit this session).",
    "- Seeded archives (ours, decided after the plain archives' bests came out below the "
    "line): `experiments/repertoires/snakebot-seeded.toml`, the same map with the 20 programs "
    "the re-evolution starts from (the damage-stop campaign's seeds) in its first batch of "
    "400, so that both methods start from the same programs; 3 seeds, adapted the same way.",
    "- The line for the Snakebot is the damage campaigns' (112.3, the paper's-stop seeds' "
    "intact mean); the hexapod has no damage campaign, so its figures are shares of its "
    "archive's intact best only.",
    "- Then: `python experiments/trial_and_error.py page` (this page).", ""]

PAPERS = [
    "## Beside the papers", "",
    "- Tanev, Ray and Shimohara (2006), re-evolving from 20 best-of-run programs + 180 "
    "random: \"Snakebot quickly and completely recovers from damage to a single segment, "
    "attaining its previous velocity only in 7 generations. Also in the case of 2 damaged "
    "segments, Snakebot recovers to an average of 100% of its previous velocity. With 4 and "
    "8 damaged segments the degree of recovery is 92% and 72% respectively\" (about 1,400 "
    "simulations for one segment at 200 a generation).",
    "- Cully et al. (2015), as the issue cites them (their paper is not among "
    "docs' sources): the damaged hexapod adapts \"in less than two minutes\", and their "
    "simulation figures report the result after 17 and after 150 trials; their maps hold "
    "thousands of gaits from millions of simulations, ours a few hundred from about 5,000.",
    ""]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    build = commands.add_parser("archives")
    build.add_argument("--robots", default=",".join(ROBOTS))
    build.add_argument("--seeds", default="1,2,3")
    build.add_argument("--workers", type=int, default=2)
    run = commands.add_parser("adapt")
    run.add_argument("--workers", type=int, default=0)
    commands.add_parser("renders")
    commands.add_parser("page")
    args = parser.parse_args()
    if args.command == "archives":
        archives(args.robots.split(","), [int(s) for s in args.seeds.split(",")], args.workers)
    elif args.command == "adapt":
        adapt(args.workers)
    elif args.command == "renders":
        renders()
    else:
        page()


if __name__ == "__main__":
    main()
