"""Experiment: does migrating XML programs help, against islands that never migrate?

Three arms of ``experiments/campaigns/islands-paper.toml`` on the calibrated robot, equal
budget (200 individuals a generation, 80 generations): one population of 200 (``single``),
4 islands of 50 in a ring with 4 migrants every 5 generations (``ring``), and 4 islands of
50 that never migrate (``isolated``, ``islands.interval = 0``). Per arm: the best fitness at
equal numbers of simulations (median and a 95% bootstrap interval of the median), the best
by the paper's reading and at generation 79 with its gait, success and Koza's effort, wall
time, migrants; Mann-Whitney between arms (exact p, Bonferroni line). ``repeat`` runs one
seed of an island arm a second time, as a user would, and compares it with the campaign's:
which parts of an island run repeat exactly.

Usage::

    python experiments/islands.py            # print the tables
    python experiments/islands.py --page     # write docs/experiments/islands.md + figure
    python experiments/islands.py repeat --case ring --seed 1   # the second run (~10 min)
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import statistics
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from snakebot.analysis.readings import READINGS, ReadingSummary, RunHistory, read, summarise
from snakebot.analysis.stats import mann_whitney, wilcoxon_signed_rank
from snakebot.common import runfolder

ROOT = Path(__file__).resolve().parent.parent
EXPERIMENTS = ROOT / "docs" / "experiments"
RESULTS = EXPERIMENTS / "islands" / "results"
PAGE = EXPERIMENTS / "islands.md"
FIGURE = EXPERIMENTS / "islands.png"
REPEAT = EXPERIMENTS / "islands" / "repeat.json"
# The single arm's configuration is the emergence campaign's (the same two files, seeds 1
# to 10), so its runs are those runs again: where the islands campaign has not run a seed
# of the single arm, its record is taken from there (marked borrowed; its wall time, at 2
# runs at once, is left out), once the seeds it did run are shown to repeat them.
EMERGENCE = EXPERIMENTS / "emergence-paper" / "results" / "paper"
# Runs whose wall time was measured beside other work on the same 2 cores (the test suite,
# say): their fitness is the same as alone (a run depends only on its config and seed),
# their wall time is not, so it is left out of the wall-time columns.
CONTENDED = EXPERIMENTS / "islands" / "contended.json"
BORROWED = "_borrowed"
NOT_COMPARED = {"wall_s", "wall_seconds", "campaign", "command", "case", "versions"}
CAMPAIGN_FILE = "experiments/campaigns/islands-paper.toml"
RUNS_DIR = ROOT / "runs" / "campaigns" / "islands-paper"
ARMS = {"single": "1 x 200", "ring": "4 x 50, ring, 4 migrants / 5 generations",
        "isolated": "4 x 50, no migration (the control)", "full": "4 x 50, full topology"}
LINE, POPULATION, RUNS, GENERATIONS = 100.0, 200, 10, 80
CHECKPOINTS = (2_500, 5_000, 7_500, 10_000)  # simulations
ALPHA = 0.05


def records(case: str, results: Path = RESULTS) -> list[dict[str, Any]]:
    """The finished runs of an arm, by seed."""
    paths = sorted((results / case).glob("seed-*.json"),
                   key=lambda p: int(p.name.split(".")[0].split("-")[1]))
    return [json.loads(p.read_text()) for p in paths]


def contended() -> list[dict[str, Any]]:
    """The runs timed beside other work (``case``, ``seed``, ``why``)."""
    return json.loads(CONTENDED.read_text())["runs"] if CONTENDED.exists() else []


def first_difference(first: dict[str, Any], second: dict[str, Any]) -> str | None:
    """Where two records of one configuration and seed first differ, wall times and
    provenance aside (``None``: nowhere)."""
    for column, values in first["per_generation"].items():
        if column in NOT_COMPARED:
            continue
        other = second["per_generation"].get(column)
        if other != values:
            at = next((g for g, (a, b) in enumerate(zip(values, other or [], strict=False))
                       if a != b), min(len(values), len(other or [])))
            return f"{column} at generation {at}"
    for key in sorted(set(first) | set(second)):
        if key in NOT_COMPARED or key == "per_generation":
            continue
        a, b = first.get(key), second.get(key)
        if isinstance(a, dict) and isinstance(b, dict):
            a = {k: v for k, v in a.items() if k not in NOT_COMPARED}
            b = {k: v for k, v in b.items() if k not in NOT_COMPARED}
        if a != b:
            return key
    return None


def single_arm(results: Path = RESULTS, emergence: Path = EMERGENCE
               ) -> tuple[list[dict[str, Any]], list[str]]:
    """The single arm's records, seeds 1 to 10 (the campaign's own, else the emergence
    campaign's, marked borrowed), and the lines that show whether the ones run here repeat
    the emergence campaign's exactly."""
    own = {r["seed"]: r for r in records("single", results)}
    earlier = {r["seed"]: r for r in records(emergence.name, emergence.parent)}
    lines = ["| seed | run here (1 at a time) | the emergence campaign's (2 at a time) | "
             "first difference |", "| --- | --- | --- | --- |"]
    runs = []
    for seed in range(1, RUNS + 1):
        if seed in own:
            runs.append(own[seed])
            if seed in earlier:
                where = first_difference(own[seed], earlier[seed])
                lines.append(f"| {seed} | {_final(own[seed]):.1f}, {own[seed]['wall_s'] / 60:.1f}"
                             f" min | {_final(earlier[seed]):.1f}, "
                             f"{earlier[seed]['wall_s'] / 60:.1f} min | "
                             f"{where or 'none: the same run'} |")
        elif seed in earlier:
            runs.append({**earlier[seed], BORROWED: True})
    return runs, lines


def _final(record: dict[str, Any]) -> float:
    return float(record["per_generation"]["best_so_far"][-1])


def paired_table(arms: dict[str, list[dict[str, Any]]]) -> list[str]:
    """Ring against isolated, seed by seed: their islands start from the same seeds, so
    they are one run until migration changes one; where they part, and the signed-rank
    test of the final bests."""
    ring = {r["seed"]: r for r in arms.get("ring", [])}
    isolated = {r["seed"]: r for r in arms.get("isolated", [])}
    seeds = sorted(set(ring) & set(isolated))
    if not seeds:
        return ["No seed has run in both arms yet."]
    lines = ["| seed | ring: first generation with immigrants | first generation an island "
             "of the two runs differs (best) | ring: best at gen. 79 | isolated | "
             "ring - isolated |", "| --- | --- | --- | --- | --- | --- |"]
    for seed in seeds:
        first_in = min((g for island in ring[seed]["islands"].values()
                        for g, k in enumerate(island["per_generation"]["immigrants"]) if k),
                       default=None)
        parted = min((g for name, island in ring[seed]["islands"].items()
                      for g in _differs(island["per_generation"]["best"],
                                        isolated[seed]["islands"][name]["per_generation"]
                                        ["best"])), default=None)
        a, b = _final(ring[seed]), _final(isolated[seed])
        lines.append(f"| {seed} | {first_in} | {'never' if parted is None else parted} | "
                     f"{a:.1f} | {b:.1f} | {a - b:+.1f} |")
    w, p, used = wilcoxon_signed_rank([_final(ring[s]) for s in seeds],
                                      [_final(isolated[s]) for s in seeds])
    lines += ["", f"Wilcoxon signed-rank, two-sided, exact, over the {used} seeds whose bests "
              f"differ: W = {w:g}, p = {p:.4f}."]
    return lines


def _differs(first: Sequence[Any], second: Sequence[Any]) -> list[int]:
    return [g for g, (a, b) in enumerate(zip(first, second, strict=False)) if a != b]


def best_after(record: dict[str, Any], simulations: float) -> float | None:
    """The run's best so far once it had made ``simulations`` simulations (``None``: it
    made fewer in all)."""
    columns = record["per_generation"]
    done = 0
    for evaluations, best in zip(columns["evaluations"], columns["best_so_far"], strict=True):
        done += evaluations or 0
        if done >= simulations:
            return best
    return None


def sims_curve(record: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """Cumulative simulations and best so far, generation by generation."""
    columns = record["per_generation"]
    sims = np.cumsum([e or 0 for e in columns["evaluations"]])
    best = np.array([b if b is not None else np.nan for b in columns["best_so_far"]])
    return sims, best


def median_interval(values: Sequence[float], rng: np.random.Generator,
                    resamples: int = 2000) -> tuple[float, float, float]:
    """The median and a 95% percentile-bootstrap interval of it."""
    data = np.asarray(values, dtype=float)
    medians = np.median(rng.choice(data, size=(resamples, len(data))), axis=1)
    return (float(np.median(data)), float(np.percentile(medians, 2.5)),
            float(np.percentile(medians, 97.5)))


def _cell(values: Sequence[float | None], rng: np.random.Generator) -> str:
    known = [v for v in values if v is not None]
    if not known:
        return "-"
    middle, low, high = median_interval(known, rng)
    missing = f" (n = {len(known)})" if len(known) < len(values) else ""
    return f"{middle:.1f} [{low:.1f}, {high:.1f}]{missing}"


def fitness_table(arms: dict[str, list[dict[str, Any]]],
                  shared: list[dict[str, Any]]) -> list[str]:
    """Best so far at equal numbers of simulations and at the end, per arm; the wall
    times leave out the runs of ``shared`` (:func:`contended`)."""
    rng = np.random.default_rng(38)
    untimed = {(run["case"], run["seed"]) for run in shared}
    head = " | ".join(f"best after {c:,} sims" for c in CHECKPOINTS)
    lines = [f"| arm | runs | {head} | best at generation 79 | simulations | wall (min) | "
             "simulations a second |",
             "| --- | --- | " + "--- | " * len(CHECKPOINTS) + "--- | --- | --- | --- |"]
    for case, runs in arms.items():
        cells = [_cell([best_after(r, c) for r in runs], rng) for c in CHECKPOINTS]
        final = _cell([r["per_generation"]["best_so_far"][-1] for r in runs], rng)
        sims = statistics.median(sum(e or 0 for e in r["per_generation"]["evaluations"])
                                 for r in runs)
        timed = [r for r in runs if not r.get(BORROWED) and (case, r["seed"]) not in untimed]
        walls = [r["wall_s"] / 60 for r in timed]
        wall = (f"{statistics.median(walls):.1f} ({min(walls):.1f}-{max(walls):.1f}; "
                f"n = {len(walls)})" if walls else "-")
        rate = (f"{statistics.median(r['evaluations'] / r['wall_s'] for r in timed):.1f}"
                if timed else "-")
        borrowed = sum(1 for r in runs if r.get(BORROWED))
        count = f"{len(runs)} of {RUNS}" + (f" ({borrowed} borrowed)" if borrowed else "")
        lines.append(f"| {ARMS[case]} | {count} | {' | '.join(cells)} | {final} "
                     f"| {sims:,.0f} | {wall} | {rate} |")
    return lines


def gait_table(arms: dict[str, list[dict[str, Any]]]) -> list[str]:
    """Both readings of every run, per arm: sidewinders by class and index, success."""
    lines = ["| arm | reading | best fitness (median) | classed sidewinding | by the index | "
             "success (first sidewinder over 100) | Koza's effort |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for case, runs in arms.items():
        histories = [RunHistory.from_campaign_record(r) for r in runs]
        successes = sum(1 for r in runs if r.get("success_generation") is not None)
        for reading in READINGS:
            summary = summarise(histories, reading, POPULATION, LINE)
            fitness = statistics.median(read(h, reading, LINE).fitness for h in histories)
            label = ("the paper's (first best over 100)" if reading == "paper"
                     else "ours (generation 79)")
            effort = "none" if summary.effort == math.inf else f"{summary.effort:,.0f}"
            success = _share(successes, summary) if reading == "paper" else ""
            lines.append(f"| {ARMS[case]} | {label} | {fitness:.1f} | "
                         f"{_share(summary.by_class, summary)} | "
                         f"{_share(summary.by_index, summary)} | {success} | {effort} |")
    return lines


def _share(k: int, summary: ReadingSummary) -> str:
    low, high = summary.interval(k)
    return f"{k}/{summary.runs} [{low:.2f}, {high:.2f}]"


def tests_table(arms: dict[str, list[dict[str, Any]]]) -> list[str]:
    """Mann-Whitney between every two arms, on the best at generation 79 and after
    5,000 simulations, with the Bonferroni line."""
    names = list(arms)
    pairs = [(a, b) for i, a in enumerate(names) for b in names[i + 1:]]
    outcomes = (("best at generation 79", lambda r: r["per_generation"]["best_so_far"][-1]),
                ("best after 5,000 sims", lambda r: best_after(r, 5_000)))
    tests = len(pairs) * len(outcomes)
    line = ALPHA / max(1, tests)
    lines = [f"Mann-Whitney U, two-sided, exact p (every split of the pooled runs); {tests} tests, "
             f"Bonferroni line p < {line:.4f} for a family-wise {ALPHA}.", "",
             "| outcome | arms | U | p | under the line |", "| --- | --- | --- | --- | --- |"]
    for outcome, value in outcomes:
        for a, b in pairs:
            first = [v for v in map(value, arms[a]) if v is not None]
            second = [v for v in map(value, arms[b]) if v is not None]
            if not first or not second:
                continue
            u, p = mann_whitney(first, second)
            lines.append(f"| {outcome} | {a} ({len(first)}) vs {b} ({len(second)}) | "
                         f"{u:g} | {p:.4f} | {'yes' if p < line else 'no'} |")
    return lines


def migration_table(arms: dict[str, list[dict[str, Any]]]) -> list[str]:
    """Migrants per island run: sent, taken in, refused (and why)."""
    lines = ["| arm | runs | sent (per run) | taken in | refused | refused, why (all runs) | "
             "the islands' final bests: spread (max - min), median [range] | "
             "distinct (of 4), median |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for case, runs in arms.items():
        if not runs or "islands" not in runs[0]:
            continue
        counts = [[i["migrations"] for i in r["islands"].values()] for r in runs]
        sent = [sum(m["sent"] for m in run) for run in counts]
        taken = [sum(m["accepted"] for m in run) for run in counts]
        refused = [sum(m["refused"] for m in run) for run in counts]
        reasons: dict[str, int] = {}
        for run in counts:
            for m in run:
                for why, k in m["refused_by_reason"].items():
                    reasons[why] = reasons.get(why, 0) + k
        why = "; ".join(f"{k} x {w}" for w, k in sorted(reasons.items())) or "-"
        bests = [[i["best_fitness"] for i in r["islands"].values()] for r in runs]
        spreads = [max(b) - min(b) for b in bests]
        distinct = [len({round(v, 6) for v in b}) for b in bests]
        lines.append(f"| {ARMS[case]} | {len(runs)} | {statistics.median(sent):g} | "
                     f"{statistics.median(taken):g} | {statistics.median(refused):g} | "
                     f"{why} | {statistics.median(spreads):.1f} [{min(spreads):.1f}, "
                     f"{max(spreads):.1f}] | {statistics.median(distinct):g} |")
    return lines


def figure(arms: dict[str, list[dict[str, Any]]], out: Path) -> None:
    """Median best so far against simulations, each arm with its 95% interval band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rng = np.random.default_rng(38)
    most = max(sims_curve(run)[0][-1] for runs in arms.values() for run in runs)
    grid = np.linspace(0, most, 111)
    fig, axis = plt.subplots(figsize=(8, 4.8))
    for case, runs in arms.items():
        if not runs:
            continue
        curves = []
        for run in runs:
            sims, best = sims_curve(run)
            at = np.searchsorted(sims, grid, side="right") - 1
            curves.append(np.where((at >= 0) & (grid <= sims[-1]), best[np.clip(at, 0, None)],
                                   np.nan))
        stacked = np.array(curves)
        middle, low, high = [], [], []
        for column in stacked.T:
            known = column[~np.isnan(column)]
            if len(known) < len(runs):  # up to the arm's shortest run: no survivor bias
                middle.append(np.nan)
                low.append(np.nan)
                high.append(np.nan)
                continue
            m, lo, hi = median_interval(known, rng, 500)
            middle.append(m)
            low.append(lo)
            high.append(hi)
        line, = axis.plot(grid, middle, label=f"{ARMS[case]} (n = {len(runs)})")
        axis.fill_between(grid, low, high, color=line.get_color(), alpha=0.18)
    axis.axhline(LINE, color="k", lw=0.8, ls=":", label="100: two body lengths (the line)")
    axis.set_xlabel("simulations (the budget; cache hits are free)")
    axis.set_ylabel("best fitness so far (median, 95% interval)")
    axis.set_title("Islands against one population, the calibrated robot")
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def repeat(case: str, seed: int) -> int:
    """Run one island run of the campaign a second time, as a user would, and record
    which of its islands' columns repeat the campaign's run exactly."""
    first = RUNS_DIR / case / f"seed-{seed}"
    if not runfolder.finished(first):
        print(f"{first} has not finished: run the campaign first", file=sys.stderr)
        return 2
    second = ROOT / "runs" / "islands-repeat" / case / f"seed-{seed}"
    if not runfolder.finished(second):
        command = [sys.executable, "-m", "snakebot", "evolve", "--config",
                   str(RUNS_DIR / case / runfolder.CONFIG), "--seed", str(seed),
                   "--workers", "2", "--out", str(second)]
        print(" ".join(command[2:]), flush=True)
        code = subprocess.run(command, check=False).returncode
        if code != 0:
            return code
    comparison = compare_islands(first, second)
    comparison.update(case=case, seed=seed, command=f"snakebot evolve --config "
                      f"runs/campaigns/islands-paper/{case}/config.toml --seed {seed} "
                      f"--workers 2 (islands.count 4 in the config)")
    REPEAT.parent.mkdir(parents=True, exist_ok=True)
    REPEAT.write_text(json.dumps(comparison, indent=1) + "\n")
    print(json.dumps(comparison, indent=1))
    return 0


COMPARED = ("best", "mean", "best_so_far", "evaluations", "mean_nodes", "immigrants")


def compare_islands(first: Path, second: Path) -> dict[str, Any]:
    """Per island: the first generation at which each column differs between two runs
    (``None``: never), and when the island first took immigrants in."""
    islands = {}
    for island in runfolder.island_folders(first):
        a = runfolder.read_log(island)
        b = runfolder.read_log(second / island.name)
        differs = {}
        for column in COMPARED:
            differs[column] = next((g for g, (x, y) in enumerate(zip(a, b, strict=False))
                                    if x.get(column) != y.get(column)), None)
        immigrants = [g for g, r in enumerate(a) if r.get("immigrants")]
        islands[island.name] = {
            "first_difference": differs,
            "first_immigrants": immigrants[0] if immigrants else None,
            "immigrant_generations": [immigrants,
                                      [g for g, r in enumerate(b) if r.get("immigrants")]],
            "best_fitness": [_best_fitness(island), _best_fitness(second / island.name)],
            "best_xml_equal": (island / runfolder.BEST).read_text()
            == (second / island.name / runfolder.BEST).read_text(),
        }
    return {"islands": islands}


def _best_fitness(island: Path) -> float | None:
    summary = runfolder.read_summary(island) or {}
    return (summary.get("best") or {}).get("fitness")


def main(argv: Sequence[str] | None = None) -> int:
    """Print the tables, write the page, or run the repeat."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("action", nargs="?", default="tables", choices=("tables", "repeat"))
    parser.add_argument("--page", action="store_true", help=f"write {PAGE.name} and figure")
    parser.add_argument("--case", default="ring")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--results", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    if args.action == "repeat":
        return repeat(args.case, args.seed)
    arms = {case: records(case, args.results) for case in ARMS}
    arms["single"], reproduced = single_arm(args.results)
    arms = {case: runs for case, runs in arms.items() if runs}
    if not arms:
        print(f"no finished run under {args.results}", file=sys.stderr)
        return 1
    lines = page(arms, reproduced)
    if not args.page:
        print("\n".join(lines))
        return 0
    figure(arms, FIGURE)
    PAGE.write_text("\n".join(lines) + "\n")
    print(f"wrote {PAGE} and {FIGURE}")
    return 0


def page(arms: dict[str, list[dict[str, Any]]], reproduced: list[str]) -> list[str]:
    """The page's lines."""
    finished = ", ".join(f"{case} {sum(1 for r in runs if not r.get(BORROWED))}"
                         for case, runs in arms.items())
    borrowed = [r["seed"] for r in arms.get("single", []) if r.get(BORROWED)]
    repeat_lines = _repeat_lines()
    shared = contended()
    discussion = EXPERIMENTS / "islands" / "discussion.md"
    return [
        "# Experiment: islands that migrate, islands that do not, one population (ours)", "",
        "The 2006 paper proposes migrating XML programs between nodes but runs no island "
        "experiment: XML is \"a flat file format, feasible for migration of genetic programs "
        "among the computational nodes in an eventual distributed implementation of the GP\". "
        "So every arm runs the paper's emergence protocol (docs/experiments/emergence.md: "
        "80 generations, no early stop, the line 100 = two body lengths in 16 s, success a "
        "generation's best over 100 classed sidewinding, seeds 1 to 10) on the calibrated "
        "robot (configs/paper.toml), at an equal budget of 200 individuals a generation. The "
        "arms are ours. The earlier page, on the superseded model and without a control, is "
        "kept as a record: [islands-vs-single.md](islands-vs-single.md).", "",
        f"Command: `snakebot campaign {CAMPAIGN_FILE}` (one run at a time on 2 local "
        "workers; each island run is `snakebot evolve --islands 4` on the campaign's router, "
        "island i of seed N seeded 1000 N + i); the page: `python experiments/islands.py "
        f"--page`. Runs finished: {finished} (of {RUNS} each). Machine: "
        f"{platform.machine()}, 2 cores.", "",
        "## The single arm is the emergence campaign", "",
        "The single arm's configuration is the emergence campaign's "
        "(`configs/emergence.toml` + `configs/paper.toml`, seeds 1 to 10), and a run depends "
        "only on its configuration and seed, not on how many runs share the workers. So the "
        "single arm's seeds run here are compared with that campaign's records, every "
        "column but the wall times:", "", *reproduced, "",
        (f"Seeds {', '.join(map(str, borrowed))} of the single arm are taken from the "
         "emergence campaign (docs/experiments/emergence-paper/results/paper/), their wall "
         "times left out (that campaign ran 2 runs at once)." if borrowed
         else "Every seed of the single arm was run here."), "",
        "## Best fitness at equal numbers of simulations", "",
        "Median over runs and a 95% percentile-bootstrap interval of the median; an island "
        "run's best is its best island's, its simulations the islands' sum, its wall time "
        "the run's (the islands run at once); wall times and simulations a second (median) "
        "of the runs made here, one at a time on the 2 workers.", "",
        *fitness_table(arms, shared), "",
        "![best so far against simulations](islands.png)", "",
        *(["Wall time left out (timed beside other work on the 2 cores): "
           + "; ".join(f"{r['case']} seed {r['seed']} ({r['why']})" for r in shared)
           + ".", ""] if shared else []),
        "Each arm's curve ends at its shortest run's simulations (beyond it, a median of the "
        "runs still going would not be of all runs).", "",
        "## The best's gait, both readings", "",
        "The paper's reading takes the best of the first generation whose best reached 100 "
        "(the last generation's where none did); ours, generation 79's. Sidewinding by gait "
        "class and by the sidewinding index (0.7 or more while elongated); 95% "
        "Clopper-Pearson intervals; effort z = 0.99, population 200 (the arm's individuals "
        "a generation).", "",
        *gait_table(arms), "",
        "## Between arms", "",
        *tests_table(arms), "",
        "## Ring against isolated, seed by seed", "",
        "Island i of seed N is seeded 1000 N + i in both arms, so a ring run and the "
        "isolated run of its seed are the same run until a migrant changes one of its "
        "islands.", "",
        *paired_table(arms), "",
        "## Migrants, and how alike the islands end", "",
        "Sent, taken in and refused: medians per run; the reasons: summed over the runs.", "",
        *migration_table(arms), "",
        "## What asynchrony does to reproducibility", "",
        *repeat_lines, "",
        *([discussion.read_text()] if discussion.exists() else []),
    ]


def _repeat_lines() -> list[str]:
    if not REPEAT.exists():
        return ["Not measured yet (`python experiments/islands.py repeat --case ring "
                "--seed 1`)."]
    data = json.loads(REPEAT.read_text())
    lines = [f"`{data['command']}` run a second time after the campaign's; per island, the "
             "first generation at which a column of its log differs between the two runs "
             "(- : never), and the generations at which it took immigrants in, in each run "
             "(the first six).", "",
             "| island | " + " | ".join(COMPARED) + " | took immigrants at (first run) | "
             "(second run) | best fitness, first run | second run | best.xml equal |",
             "| --- | " + "--- | " * len(COMPARED) + "--- | --- | --- | --- | --- |"]
    for name, island in data["islands"].items():
        cells = " | ".join("-" if island["first_difference"][c] is None
                           else str(island["first_difference"][c]) for c in COMPARED)
        first, second = island["immigrant_generations"]
        fitness = " | ".join("-" if f is None else f"{f:.1f}" for f in island["best_fitness"])
        lines.append(f"| {name} | {cells} | {_generations(first)} | {_generations(second)} | "
                     f"{fitness} | {'yes' if island['best_xml_equal'] else 'no'} |")
    return lines


def _generations(values: Sequence[int | None]) -> str:
    return ", ".join(str(g) for g in values[:6] if g is not None) or "-"


if __name__ == "__main__":
    raise SystemExit(main())
