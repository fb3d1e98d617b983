"""The corridor map (issue 51): how far the 2012 paper's stage-2 seeds travel in corridors
of several widths, and P(clear) against width for two cells of its Table 2.

``table`` simulates the 12 stage-2 seeds (the 6 best of each calibrated stage-1 pool,
``docs/experiments/bloat-transposition-paper/stage1``) for 16 s on open ground and in the
corridor at each width, with and without its large blocks and its small boxes, and writes
``docs/experiments/corridor-map/seeds.md`` (one table: distance along the corridor, metres,
and the fitness it gives): what slows them. The widths of the campaign
(``experiments/campaigns/corridor-map.toml``) were chosen from that table before any run.
``page`` reads the committed summaries of the 5 D corridor (Table 2's runs) and of the
corridor-map campaign and writes ``docs/experiments/corridor-map.md`` with the figure
``docs/experiments/corridor-map/p-clear.png``: P(clear) against width per cell, with 95%
Clopper-Pearson intervals and the paper's counts marked.

Usage (from the repository's root)::

    python experiments/corridor_map.py table
    python experiments/corridor_map.py page
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
from collections.abc import Sequence
from pathlib import Path

from snakebot.common.files import write_atomic
from snakebot.common.genotype import Genotype
from snakebot.common.sim_config import SimConfig
from snakebot.master.campaign import load_campaign
from snakebot.master.pool import choose_seeds
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pages import CAMPAIGNS, EXPERIMENTS, Section, gait_name, resimulated

STAGE2 = CAMPAIGNS / "bloat-transposition-paper-stage2.toml"
POOLS = {"pbc": "canonical-pbc", "nobc": "transposition-nobc"}  # a case seeded from each pool
WIDTHS_D = (5, 10, 15, 20, 30)
LAYOUTS = {  # name: (blocks, boxes)
    "walls only": (False, False),
    "walls + blocks": (True, False),
    "walls + boxes": (False, True),
    "all (the paper's)": (True, True),
}
FOLDER = EXPERIMENTS / "corridor-map"


@dataclasses.dataclass(frozen=True)
class Seed:
    """One stage-2 seed: its pool, rank there and program."""

    pool: str
    rank: int
    genotype: Genotype


def stage2_seeds() -> tuple[list[Seed], SimConfig]:
    """The 6 seeds of each pool, as stage 2 chooses them, and stage 2's corridor settings."""
    campaign = load_campaign(STAGE2)
    cases = {case.name: case for case in campaign.cases}
    seeds = []
    for pool, case_name in POOLS.items():
        config = cases[case_name].config
        seeds += [Seed(pool, rank, s.genotype)
                  for rank, s in enumerate(choose_seeds(config.seeding), start=1)]
    return seeds, cases[POOLS["pbc"]].config.sim


def along(genotype: Genotype, sim: SimConfig, models: ModelCache) -> tuple[float, float]:
    """Metres travelled along +x in the trial and the fitness, 0 where the trial failed."""
    result = evaluate_genotype(genotype, sim, models)
    if not result.ok or result.com_path is None:
        return 0.0, 0.0
    return float(result.com_path[-1, 0] - result.com_path[0, 0]), result.fitness


def open_ground(genotype: Genotype, sim: SimConfig, models: ModelCache
                ) -> tuple[float, float, float]:
    """On flat ground: metres from start to end in any direction, metres along +x (the
    corridor's axis, along the starting body) and the heading of travel against the
    starting head direction, degrees (0 where the trial failed)."""
    result = evaluate_genotype(genotype, dataclasses.replace(sim, env="flat"), models)
    if not result.ok or result.com_path is None:
        return 0.0, 0.0, 0.0
    dx = float(result.com_path[-1, 0] - result.com_path[0, 0])
    return result.displacement_m, dx, result.heading_deg


def page_command(args: argparse.Namespace) -> int:
    """docs/experiments/corridor-map.md: the seeds' table, the map, the discussion."""
    from pages import discussion, publish

    lines, runs = map_lines("corridor-map/p-clear.png")
    seeds = (FOLDER / "seeds.md").read_text(encoding="utf-8").split("\n", 2)[2]
    page = ["# The corridor map (issue 51; ours: the 2012 paper gives no width)", "",
            "`python experiments/corridor_map.py page`. The runs: `snakebot campaign "
            "experiments/campaigns/corridor-map.toml` (the two extreme cells of Table 2 at 15 "
            "and 30 D, 10 runs a cell planned; its header says how the widths were chosen, "
            "before any run) beside Table 2's own runs at 5 D "
            "(`experiments/campaigns/bloat-transposition-paper-stage2.toml`, 20 a cell), on "
            "the calibrated robot; the line stays the paper's 120 = 2.4 body lengths (3.6 m) "
            "at every width. n = " + str(runs) + " runs.", "",
            "## What slows the seeds (measured before the runs)", "", seeds, "",
            "## P(clear) against the width", "", *lines, *discussion("corridor-map")]
    return publish(EXPERIMENTS / "corridor-map.md", page, runs, write=True)


def _cell(values: Sequence[float]) -> str:
    return f"{statistics.fmean(values):.2f} ({min(values):.2f}-{max(values):.2f})"


def table_command(args: argparse.Namespace) -> int:
    """Measure the seeds in every width and layout; write seeds.md."""
    seeds, sim = stage2_seeds()
    models = ModelCache()
    ground = [open_ground(s.genotype, sim, models) for s in seeds]
    flat = [g[0] for g in ground]
    flat_x = [g[1] for g in ground]
    print(f"{len(seeds)} seeds; open ground {_cell(flat)} m", file=sys.stderr)
    rows = [f"| no walls (open ground) | - | {_cell(flat_x)} | "
            f"{max(flat_x) / sim.corridor_length:.0%} | "
            f"{sum(1 for x in flat_x if x >= sim.corridor_length)} of {len(seeds)} |"]
    per_seed = {}
    for width in WIDTHS_D:
        for name, (blocks, boxes) in LAYOUTS.items():
            world = dataclasses.replace(sim, corridor_width=float(width),
                                        corridor_blocks=blocks, corridor_boxes=boxes)
            measured = [along(s.genotype, world, models) for s in seeds]
            metres = [m for m, _ in measured]
            cleared = sum(1 for _, f in measured if f >= 120.0)
            per_seed[(width, name)] = metres
            rows.append(f"| {width} D ({width * sim.diameter:.1f} m) | {name} | {_cell(metres)} | "
                        f"{max(metres) / sim.corridor_length:.0%} | {cleared} of {len(seeds)} |")
            print(rows[-1], file=sys.stderr)
    lines = [
        "# The stage-2 seeds in corridors of several widths",
        "",
        "Written by `python experiments/corridor_map.py table` (issue 51). The 12 seeds of the "
        "2012 paper's stage 2 on the calibrated robot (`configs/paper.toml`): the 6 best "
        "best-of-run programs of each stage-1 pool (`docs/experiments/bloat-transposition-"
        "paper/stage1/pbc` and `nobc`), sensorless, simulated once each for 16 s. Open "
        f"ground: {_cell(flat)} m from start to end in any direction (mean, min-max). In "
        f"the corridor ({sim.corridor_length:g} m to clear, fitness 120 = cleared; walls "
        "0.5 m tall; the large blocks reach from a wall to the midline, alternating sides, "
        "every 0.8 m from 1.2 m; small boxes 20 per 3.1 m x 5 D, their density kept) the "
        "distance is along the corridor (+x). A body length is 15 D (1.5 m): below 15 D the "
        "body cannot lie across the corridor, which a sidewinder moving along it needs. "
        "The first row is the same distance along +x on open ground, with no corridor.",
        "",
        "| width | layout | metres along the corridor in 16 s, mean (min-max) | best, "
        "share of the corridor | seeds that clear it |",
        "|---|---|---|---|---|",
        *rows,
        "",
        "Per seed (pool, rank in it: metres along the corridor, all obstacles):",
        "",
        "| seed | open ground: m, any direction | heading to the head direction, deg | "
        "open ground: m along +x | " + " | ".join(f"{w} D" for w in WIDTHS_D) + " |",
        "|---|---|---|---|" + "---|" * len(WIDTHS_D),
        *(f"| {s.pool} {s.rank} | {flat[i]:.2f} | {ground[i][2]:.0f} | {flat_x[i]:.2f} | "
          + " | ".join(
            f"{per_seed[(w, 'all (the paper' + chr(39) + 's)')][i]:.2f}" for w in WIDTHS_D) + " |"
          for i, s in enumerate(seeds)),
        "",
    ]
    FOLDER.mkdir(parents=True, exist_ok=True)
    write_atomic(FOLDER / "seeds.md", "\n".join(lines))
    print(f"wrote {FOLDER / 'seeds.md'}")
    return 0


CELLS = {  # cell: (its label, the paper's successes of 40, Table 2)
    "canonical-pbc": ("canonical seeding, parsimonious pool (pBC)", 3),
    "transposition-nobc": ("genetic transposition, unbloated pool (noBC)", 16),
}
PAPER_RUNS = 40
FIRST_POINT = EXPERIMENTS / "bloat-transposition-paper" / "stage2"  # Table 2's runs, 5 D
MAP = EXPERIMENTS / "corridor-map" / "results"
FIGURE = FOLDER / "p-clear.png"


GAITS = FOLDER / "gaits.json"  # today's classes of the best-of-run programs (a cache)


def _runs(folder: Path) -> list[dict]:
    """The finished runs' summaries in ``folder``, each best-of-run program's gait class
    (``run["best"]["gait"]["gait"]``) replaced by today's classifier's (:func:`today_gaits`;
    the class the run recorded is kept as ``"recorded_gait"``)."""
    import json

    runs = [json.loads(p.read_text()) for p in sorted(folder.glob("seed-*.json"))]
    classes = today_gaits(folder, runs)
    for run in runs:
        gait = (run.get("best") or {}).get("gait")
        if gait is not None and run["seed"] in classes:
            gait["recorded_gait"] = gait.get("gait")
            gait.update(classes[run["seed"]])
    return runs


def today_gaits(folder: Path, runs: list[dict]) -> dict[int, dict]:
    """The gait measures of each run's best-of-run program (``seed-N.best.xml``),
    re-simulated in its run's settings (``config.toml``) and classed by today's classifier
    (docs/gaits.md; the frozen install that ran the campaign predates its mending in issue
    51). Kept in ``docs/experiments/corridor-map/gaits.json`` by the hash of the program
    and its run's settings, so each is simulated once.

    Raises:
        ValueError: When a program re-simulated does not give its recorded fitness.
    """
    import hashlib
    import json

    from snakebot.common.config import load_config
    from snakebot.common.genotype import parse_document

    cache = json.loads(GAITS.read_text()) if GAITS.exists() else {}
    found: dict[int, dict] = {}
    sim: SimConfig | None = None
    models = ModelCache()
    changed = False
    settings = (folder / "config.toml").read_bytes()
    for run in runs:
        best = folder / f"seed-{run['seed']}.best.xml"
        if not best.exists():
            continue
        text = best.read_bytes()
        key = hashlib.sha256(settings + b"\0" + text).hexdigest()[:16]
        if key not in cache:
            sim = sim or load_config(folder / "config.toml").sim
            genotype, _ = parse_document(text)
            result = resimulated(genotype, sim, models,
                                 float(run["per_generation"]["best_so_far"][-1]), str(best))
            gait = result.gait
            cache[key] = {"program": str(best.relative_to(EXPERIMENTS)),
                          "gait": gait_name(result),
                          "sidewinding_index": gait.sidewinding_index if gait else None,
                          "resting_share": gait.resting_share if gait else None,
                          "roll_turns": gait.roll_turns if gait else None}
            changed = True
        found[int(run["seed"])] = {k: v for k, v in cache[key].items() if k != "program"}
    if changed:
        write_atomic(GAITS, json.dumps(dict(sorted(cache.items(), key=lambda kv:
                                                   kv[1]["program"])), indent=1) + "\n")
    return found


def cell_points() -> dict[str, list[tuple[int, list[dict]]]]:
    """Per cell, the finished runs at each width (5 D: Table 2's runs)."""
    points: dict[str, list[tuple[int, list[dict]]]] = {}
    for cell in CELLS:
        found = [(5, _runs(FIRST_POINT / cell))]
        for width in (15, 30):
            found.append((width, _runs(MAP / f"{cell}-{width}d")))
        points[cell] = [(w, runs) for w, runs in found if runs]
    return points


PLANNED = 10  # runs a cell at each new width (corridor-map.toml)


def _bests(runs: list[dict]) -> list[float]:
    """The runs' best-of-run fitness."""
    return [r["per_generation"]["best_so_far"][-1] for r in runs]


def _gaits(runs: list[dict]) -> str:
    """The gait classes of the runs' best-of-run programs (today's classifier), most common
    first."""
    from collections import Counter

    classes = Counter((r.get("best") or {}).get("gait", {}).get("gait", "?") for r in runs)
    return ", ".join(f"{name} {count}" for name, count in classes.most_common())


def _cleared(runs: list[dict]) -> int:
    """How many of the runs cleared the corridor."""
    return sum(1 for r in runs if r.get("success_generation") is not None)


def map_lines(figure_link: str, points: dict[str, list[tuple[int, list[dict]]]] | None = None
              ) -> tuple[list[str], int]:
    """The map's table and figure as page lines, and its number of runs (the 5 D point
    included), from ``points`` (default: :func:`cell_points`)."""
    from pages import success_interval

    from snakebot.analysis.stats import fisher_exact

    points = cell_points() if points is None else points
    total = sum(len(runs) for cell in points.values() for _, runs in cell)
    if not total:
        return [], 0
    rows = ["| cell | width | n | cleared (95% CI) | against the paper's count, Fisher p | "
            "best of run, mean (min-max) | generations to clear, median | the best-of-run "
            "programs' gait classes (re-simulated, today's classifier) |",
            "|---|---|---|---|---|---|---|---|"]
    for cell, (label, paper) in CELLS.items():
        for width, runs in points.get(cell, []):
            cleared = [r["success_generation"] for r in runs
                       if r.get("success_generation") is not None]
            bests = _bests(runs)
            p = fisher_exact(len(cleared), len(runs), paper, PAPER_RUNS)
            rows.append(f"| {label} | {width} D | {len(runs)} | "
                        f"{success_interval(len(cleared), len(runs))} | {paper}/{PAPER_RUNS}: "
                        f"{p:.3g} | {statistics.fmean(bests):.1f} ({min(bests):.1f}-"
                        f"{max(bests):.1f}) | "
                        f"{statistics.median(cleared) if cleared else '-'} | "
                        f"{_gaits(runs)} |")
    rows += ["", *_between_cells(points)]
    pending = [f"{width} D" for width in (15, 30)
               if not any(w == width for cell in points.values() for w, _ in cell)]
    short = any(0 < len(runs) < PLANNED for cell in points.values() for w, runs in cell
                if w != 5)
    note = []
    if pending or short:
        note = [" ".join(filter(None, [
            f"Not run yet: {' and '.join(pending)}." if pending else "",
            f"A width with fewer than {PLANNED} runs a cell is a campaign still under way "
            f"(`snakebot campaign experiments/campaigns/corridor-map.toml`)." if short
            else "(`snakebot campaign experiments/campaigns/corridor-map.toml`, "
                 f"{PLANNED} runs a cell planned.)"])), ""]
    _figure(points)
    return [*rows, "", *note, f"![P(clear) against the corridor's width]({figure_link})",
            ""], total


def _between_cells(points: dict[str, list[tuple[int, list[dict]]]]) -> list[str]:
    """Does seeding and bloat control matter at a width: the two cells against each other
    (Fisher's exact test on the runs that clear, the exact Mann-Whitney test on the
    best-of-run fitness, U as the share of pairs the transposition run wins)."""
    from snakebot.analysis.stats import fisher_exact, mann_whitney

    canonical, transposition = (dict(points.get(cell, [])) for cell in CELLS)
    rows = ["| width | runs (pBC / noBC) | cleared, Fisher p | best of run, median pBC / noBC | "
            "pairs noBC wins, Mann-Whitney p |", "|---|---|---|---|---|"]
    for width in sorted(set(canonical) & set(transposition)):
        first, second = canonical[width], transposition[width]
        clear = [_cleared(runs) for runs in (first, second)]
        bests = [_bests(runs) for runs in (first, second)]
        u, p = mann_whitney(bests[1], bests[0])
        rows.append(f"| {width} D | {len(first)} / {len(second)} | {clear[0]} / {clear[1]}: "
                    f"{fisher_exact(clear[0], len(first), clear[1], len(second)):.3g} | "
                    f"{statistics.median(bests[0]):.1f} / {statistics.median(bests[1]):.1f} | "
                    f"{u / (len(first) * len(second)):.0%}: {p:.3g} |")
    return ["The two cells against each other at each width (does seeding and bloat control "
            "matter there?):", "", *rows]


MAP_HEADING = "The corridor map: Table 2's extreme cells in wider corridors (issue 51; ours)"
MAP_NOTE = (
    "The 2012 paper's corridor is \"narrow\" and its text gives no width; ours is 5 D "
    "(0.5 m), which the seeds' 1.5 m body cannot lie across. The two extreme cells of Table "
    "2, again at 15 D (one body length) and 30 D, widths fixed before any run from the seeds' "
    "table (corridor-map.md, which holds the whole map); the 5 D rows are Table 2's own runs "
    "(bloat-transposition.md). `snakebot campaign experiments/campaigns/corridor-map.toml`; "
    "`python experiments/corridor_map.py page`.")


def map_section() -> Section:
    """The map as a section of another page (range-finders.md, bloat-transposition.md).

    Returns:
        The section; its ``runs`` counts the map's own runs (15 and 30 D), not Table 2's
        5 D runs, which the page's own sections hold.
    """
    points = cell_points()
    lines, total = map_lines("corridor-map/p-clear.png", points)
    first = sum(len(runs) for cell in points.values() for width, runs in cell if width == 5)
    return Section(MAP_HEADING, lines, total - first, "corridor-map", MAP_NOTE)


def _figure(points: dict[str, list[tuple[int, list[dict]]]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from snakebot.analysis.stats import clopper_pearson

    figure, (axis, fitness) = plt.subplots(1, 2, figsize=(11, 4.2),
                                           gridspec_kw={"width_ratios": [1.25, 1]})
    for k, (cell, (label, paper)) in enumerate(CELLS.items()):
        widths, shares, low, high = [], [], [], []
        color = f"C{k}"
        for width, runs in points.get(cell, []):
            cleared = _cleared(runs)
            lo, hi = clopper_pearson(cleared, len(runs))
            widths.append(width + (k - 0.5) * 0.6)
            shares.append(cleared / len(runs))
            low.append(cleared / len(runs) - lo)
            high.append(hi - cleared / len(runs))
            bests = _bests(runs)
            fitness.scatter([width + (k - 0.5) * 1.2] * len(bests), bests, s=14, color=color,
                            alpha=0.6, label=label if width == 5 else None)
            fitness.plot([width + (k - 0.5) * 1.2 - 0.5, width + (k - 0.5) * 1.2 + 0.5],
                         [statistics.median(bests)] * 2, color=color, lw=2)
        axis.errorbar(widths, shares, yerr=[low, high], fmt="o-", color=color, capsize=4,
                      label=f"{label} (ours)")
        axis.axhline(paper / PAPER_RUNS, color=color, ls="--", lw=1,
                     label=f"the paper's {paper}/{PAPER_RUNS} (width not given)")
    for panel in (axis, fitness):
        panel.axvline(15, color="0.6", ls=":", lw=1)
        panel.set_xlabel("corridor width (segment diameters)")
        panel.set_xticks([5, 15, 30])
        panel.grid(alpha=0.3)
    axis.text(15.3, 0.5, "one body length", color="0.4", fontsize=8, va="center")
    axis.set_ylabel("P(clear the 3.6 m corridor in 80 generations)")
    axis.set_ylim(-0.03, 1.0)
    axis.legend(fontsize=7, loc="upper right")
    axis.set_title("P(clear) per cell (95% intervals)", fontsize=10)
    fitness.axhline(120, color="0.3", ls="--", lw=1, label="120: the corridor cleared")
    fitness.set_ylabel("best-of-run fitness (a dot a run, bar the median)")
    fitness.set_ylim(0, 130)
    fitness.legend(fontsize=7, loc="lower right")
    fitness.set_title("How far the runs get", fontsize=10)
    figure.suptitle("Table 2's extreme cells against the corridor's width", fontsize=11)
    figure.tight_layout()
    FOLDER.mkdir(parents=True, exist_ok=True)
    figure.savefig(FIGURE, dpi=110)
    plt.close(figure)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("table", help="the seeds in every width and layout").set_defaults(
        handler=table_command)
    commands.add_parser("page", help="the map's page and figure").set_defaults(
        handler=page_command)
    args = parser.parse_args()
    return args.handler(args)


if __name__ == "__main__":
    sys.exit(main())
