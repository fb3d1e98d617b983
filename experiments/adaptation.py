"""Experiment pages of the adaptation campaigns: challenging terrain and partial damage.

Tanev, Ray and Shimohara (2006), sections 3.2 and 3.3: a population seeded with the 20 best
flat-ground programs adapts to a challenging terrain (``experiments/campaigns/
terrain-paper.toml`` on the calibrated robot, from sidewinder seeds; earlier
``terrain-adaptation.toml`` on the 3 N m robot) or to 1, 2, 4 or 8 damaged segments
(``damage-paper.toml``, and ``damage-robust-paper.toml`` seeded from the terrain-adapted
programs; earlier ``damage.toml`` and ``damage-robust.toml``). Each page shows the calibrated
robot's runs first and keeps the 3 N m robot's below as a record.

Usage (from the repository's root)::

    python experiments/adaptation.py seeds experiments/campaigns/terrain-paper.toml [--write]
    python experiments/adaptation.py terrain     # docs/experiments/terrain-adaptation.md
    python experiments/adaptation.py damage      # docs/experiments/damage.md

``seeds`` re-evaluates a campaign's seeds intact on flat ground and prints their mean
fitness: the success line of both campaigns (``--write`` puts it in the file). ``terrain``
and ``damage`` read the committed summaries only (plus each run's ``seed-N.best.xml``),
re-simulate the seeds and the adapted programs where the page needs it (the unseen worlds,
the body's elevation), and write the page with its figures; each page states its n.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
import statistics
import sys
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from snakebot.analysis.campaign_report import CaseResults, build_campaign_report, load_results
from snakebot.analysis.gait import record_gait
from snakebot.analysis.stats import fisher_exact, mann_whitney
from snakebot.common.files import write_atomic
from snakebot.common.genotype import Genotype, parse
from snakebot.common.sim_config import SimConfig
from snakebot.master.campaign import load_campaign
from snakebot.master.pool import choose_seeds
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pages import (
    CAMPAIGNS,
    EXPERIMENTS,
    ROOT,
    Section,
    best_of_run_gaits,
    success_interval,
    write_robot_sections,
)

UNSEEN = ("pile", "burial", "high-pen")
CENTRAL_SEGMENT = 7  # of 0..14


CURRENT = "The calibrated robot, the paper's seeds: programs at its stop, and their line"
CEILING = "The calibrated robot, seeds from the end of the emergence runs (the earlier seeding)"
CEILING_NOTE = ("Kept as a record (issue 51): these seeds are the best sidewinders of the "
                "emergence runs' final populations (generation 79), so their line is the "
                "robot's flat-ground ceiling, not the paper's kind of seed: the paper's runs "
                "stop at 100, and it seeds with \"20 best-of-run genetic programs\" of such "
                "runs.")
EARLIER = "Earlier: the 3 N m robot, mixed seeds and the pool's line (superseded)"
TERRAIN_HALF_EXTENT_M = 3.0  # the rocks lie within 3 m of the start (x field_scale)


@dataclasses.dataclass(frozen=True)
class Scored:
    """One program's fitness in each world tried, its elevation on flat ground, and the
    share of its terrain trial spent among the terrain's obstacles."""

    origin: str
    fitness: dict[str, float]
    elevation_m: float  # the central segment's vertical range around the centre of mass
    on_terrain: float = float("nan")


def _intact_flat(sim: SimConfig) -> SimConfig:
    return dataclasses.replace(sim, env="flat", damage="")


def elevation(genotype: Genotype, sim: SimConfig, models: ModelCache) -> float:
    """The central segment's vertical range around the centre of mass (5th to 95th
    percentile of its height minus the centre of mass's), metres: the paper's "elevation
    of the central segment" (Figs. 5a and 10e)."""
    gait = record_gait(genotype, sim, models)
    if gait.measures is None:
        return float("nan")
    relative = gait.segment_paths[:, CENTRAL_SEGMENT, 2] - gait.com_path[:, 2]
    low, high = np.percentile(relative, [5, 95])
    return float(high - low)


def score(genotype: Genotype, origin: str, sim: SimConfig, worlds: Sequence[str],
          models: ModelCache, elevation_sim: SimConfig,
          half_extent_m: float = TERRAIN_HALF_EXTENT_M) -> Scored:
    """Fitness of ``genotype`` in each of ``worlds`` (``sim`` otherwise, failures 0), its
    elevation under ``elevation_sim``, and the share of its terrain trial within
    ``half_extent_m`` of the start (among the rocks)."""
    fitness, on_terrain = {}, float("nan")
    for world in worlds:
        result = evaluate_genotype(genotype, dataclasses.replace(sim, env=world), models)
        fitness[world] = result.fitness if result.ok else 0.0
        if world == "terrain" and result.com_path is not None:
            inside = np.abs(result.com_path[:, :2]).max(axis=1) < half_extent_m
            on_terrain = float(inside.mean())
    return Scored(origin, fitness, elevation(genotype, elevation_sim, models), on_terrain)


def campaign_seeds(path: Path) -> tuple[list[Genotype], SimConfig]:
    """The seeds of a campaign's first case and that case's sim settings."""
    campaign = load_campaign(path)
    config = campaign.cases[0].config
    return [seed.genotype for seed in choose_seeds(config.seeding)], config.sim


def intact_fitness(seeds: Sequence[Genotype], sim: SimConfig, models: ModelCache) -> list[float]:
    """Each seed's fitness intact on flat ground (failures 0)."""
    flat = _intact_flat(sim)
    return [(r.fitness if r.ok else 0.0) for r in
            (evaluate_genotype(g, flat, models) for g in seeds)]


def seeds_command(args: argparse.Namespace) -> int:
    """Print the seeds' intact flat-ground fitness; optionally write the mean as the line."""
    seeds, sim = campaign_seeds(args.campaign)
    values = intact_fitness(seeds, sim, ModelCache())
    for index, value in enumerate(values):
        print(f"seed {index:2d}: {value:7.2f}")
    line = statistics.fmean(values)
    print(f"{len(values)} seeds, mean intact flat-ground fitness {line:.1f}")
    if args.write:
        text = args.campaign.read_text(encoding="utf-8")
        for key in ("success_fitness", "target_fitness"):
            text = re.sub(rf"^{key} = [0-9.e+]+", f"{key} = {line:.1f}", text, flags=re.M)
        write_atomic(args.campaign, text)
        print(f"wrote success_fitness = target_fitness = {line:.1f} into {args.campaign}")
    return 0


# -- the pages -----------------------------------------------------------------------------


def _best_programs(results: Path, case: CaseResults) -> list[Genotype]:
    return [parse((results / case.name / f"seed-{run['seed']}.best.xml").read_text())
            for run in case.runs]


def _success_cell(successes: int, runs: int, reached: list[int | None]) -> str:
    """k/n with its interval, unless every success is at generation 0: then the runs did
    not each succeed, their shared seeds did, once (generation 0 is the same 20 seeds in
    every run, evaluated deterministically), and no interval over runs means anything."""
    if successes and all(g == 0 for g in reached if g is not None):
        return (f"{successes}/{runs} at generation 0: one event, not {runs} (the same seeds "
                f"in every run score the same), so no interval")
    return success_interval(successes, runs)


def _against_paper(successes: int, runs: int, reached: list[int | None]) -> str:
    """Fisher's exact test of ``successes`` of ``runs`` against the paper's 9 of 10 (its
    P = 0.9 over 10 runs), unless every success is the seeds' at generation 0."""
    if successes and all(g == 0 for g in reached if g is not None):
        return ""
    p = fisher_exact(successes, runs, 9, 10)
    return f"; against the paper's 9/10, Fisher's exact p = {p:.3f}" if p >= 0.001 else (
        f"; against the paper's 9/10, Fisher's exact p = {p:.1g}")


def _mean(values: Sequence[float], spec: str = ".1f") -> str:
    """The mean of the finite values, formatted by ``spec`` (``-`` if there are none)."""
    finite = [v for v in values if np.isfinite(v)]
    return format(statistics.fmean(finite), spec) if finite else "-"


def _first_generation(curve: Sequence[float], line: float) -> int | None:
    return next((g for g, value in enumerate(curve) if value >= line), None)


def _success_line(campaign_file: Path) -> float:
    """The campaign's success line; an adaptation campaign without one is an error."""
    line = load_campaign(campaign_file).spec.success_fitness
    if line is None:
        raise ValueError(f"{campaign_file}: an adaptation campaign needs success_fitness")
    return line


def _report(results: Path, out: Path) -> list[CaseResults]:
    cases = load_results(results)
    build_campaign_report(results, out)
    return cases


PAPER_TERRAIN = ("The paper's text (sec. 3.2): \"The fitness of the best-of-run Snakebots "
                 "immediately drops from initial value of 100 in the unconstrained environment "
                 "to only 65 when Snakebot is first tested (at Generation #0) on the "
                 "challenging terrain [...] About 20 generations of computational effort is "
                 "required to reach fitness values of 100 in the challenging environment with "
                 "probability of success 0.9.\"")


def _run_rows(case: CaseResults, reached: list[int | None]) -> list[str]:
    """One row per run: its best at generation 0, the generation it reached the line, its
    final best and gait."""
    rows = ["| run (seed) | best at generation 0 | first generation at the line | best at "
            "the end | gait of the best |", "|---|---|---|---|---|"]
    for run, generation in zip(case.runs, reached, strict=True):
        gait = ((run.get("best") or {}).get("gait") or {}).get("gait", "-")
        rows.append(f"| {run['seed']} | {run['per_generation']['best'][0]:.1f} | "
                    f"{'-' if generation is None else generation} | "
                    f"{run['per_generation']['best_so_far'][-1]:.1f} | {gait} |")
    return rows


def _terrain_section(campaign_file: Path, out: Path, setup: str,
                     heading: str) -> tuple[list[str], int]:
    """The lines of one terrain campaign's section and its number of runs (0: nothing to
    show). ``setup`` describes the runs (``{n}`` and ``{line}`` are filled in); ``heading``
    is the Markdown level of the section's own headings."""
    campaign = load_campaign(campaign_file)
    results = ROOT / campaign.spec.results
    if not any(results.glob("*/seed-*.json")):
        return [], 0
    cases = _report(results, out / "report")
    case = cases[0]
    n = len(case.runs)
    line = _success_line(campaign_file)
    seeds, sim = campaign_seeds(campaign_file)
    models = ModelCache()
    worlds = ("flat", "terrain", *UNSEEN)
    flat = _intact_flat(sim)
    print(f"re-simulating {len(seeds)} seeds and {n} adapted programs in {len(worlds)} worlds",
          file=sys.stderr)
    half_extent = TERRAIN_HALF_EXTENT_M * sim.field_scale
    before = [score(g, f"seed {i}", sim, worlds, models, flat, half_extent)
              for i, g in enumerate(seeds)]
    after = [score(g, f"run {run['seed']}", sim, worlds, models, flat, half_extent)
             for g, run in zip(_best_programs(results, case), case.runs, strict=True)]
    curves = [run["per_generation"]["best_so_far"] for run in case.runs]
    start = [run["per_generation"]["best"][0] for run in case.runs]
    reached = [_first_generation(c, line) for c in curves]
    probability = case.success_probability()
    k20 = sum(1 for g in reached if g is not None and g <= 20)
    k_all = sum(1 for g in reached if g is not None)
    generations = campaign.cases[0].config.gp.generations
    rows = [f"| {w} | {_mean([s.fitness[w] for s in before])} | "
            f"{_mean([s.fitness[w] for s in after])} |" for w in worlds]
    seeds_flat = statistics.fmean(s.fitness["flat"] for s in before)
    seeds_terrain = statistics.fmean(s.fitness["terrain"] for s in before)
    fastest = max(s.fitness["flat"] for s in before)
    to_fastest = [_first_generation(c, fastest) for c in curves]
    f20 = sum(1 for g in to_fastest if g is not None and g <= 20)
    f_all = sum(1 for g in to_fastest if g is not None)
    report = out.relative_to(EXPERIMENTS)
    lines = [
        setup.format(n=n, line=line),
        "",
        "| measure | paper (Tanev et al. 2006, sec. 3.2) | ours |",
        "|---|---|---|",
        f"| seeds' flat-ground fitness | 100 | {line:.1f} (mean of {len(seeds)}; "
        f"re-simulated {seeds_flat:.1f}) |",
        f"| seeds on the terrain, mean | - | {seeds_terrain:.1f} "
        f"({seeds_terrain / seeds_flat:.0%} of flat) |",
        f"| best at generation 0 on the terrain | 65 | {_mean(start)} (mean over runs; "
        f"{statistics.fmean(start) / line:.0%} of the line) |",
        f"| P(success) by generation 20 | 0.9 (of 10 runs) | {_success_cell(k20, n, reached)}"
        f"{_against_paper(k20, n, reached)} |",
        f"| P(success) by generation {generations} | - | {_success_cell(k_all, n, reached)} |",
        f"| ours: the fastest seed's flat level, {fastest:.1f}, as the line: best at "
        f"generation 0 | - | {statistics.fmean(start) / fastest:.0%} of it |",
        f"| ours: P(the fastest seed's level) by generation 20 | - | "
        f"{_success_cell(f20, n, to_fastest)}{_against_paper(f20, n, to_fastest)} |",
        f"| ours: P(the fastest seed's level) by generation {generations} | - | "
        f"{_success_cell(f_all, n, to_fastest)} |",
        "| elevation of the central segment, adapted / before | about 2 | "
        f"{_mean([s.elevation_m for s in after], '.3f')} / "
        f"{_mean([s.elevation_m for s in before], '.3f')} m "
        "on flat ground |",
        f"| share of the terrain trial among the rocks (within {half_extent:g} m of the start), "
        f"seeds / adapted | - | {_mean([s.on_terrain for s in before], '.0%')} / "
        f"{_mean([s.on_terrain for s in after], '.0%')} |",
        "",
        PAPER_TERRAIN,
        "",
        f"P(success) by generation (every 5): "
        f"{', '.join(f'{g}: {p:.2f}' for g, p in enumerate(probability) if g % 5 == 0)}.",
        "Gait classes of the best-of-run programs (re-simulated, today's classifier): "
        f"{best_of_run_gaits(results / case.name, case.runs, sim, models)}.",
        "",
        *_run_rows(case, reached),
        "",
        f"![Fitness convergence]({report}/report/convergence.png)",
        f"![P(success)]({report}/report/success.png)",
        "",
        f"{heading} Generality: the unseen worlds",
        "",
        f"Mean fitness of the {len(seeds)} seeds and of the best-of-run adapted programs, each "
        "world simulated anew (a failed trial counts 0). The paper shows snapshots of an "
        "adapted Snakebot clearing a pile of boxes, a burial and a pen 1 D high (Figs. 11-13), "
        "faster than before the adaptation.",
        "",
        "| world | seeds (flat-evolved) | adapted best-of-run |",
        "|---|---|---|",
        *rows,
        "",
        "Elevation: the central segment's vertical range relative to the centre of mass "
        "(5th to 95th percentile) on flat ground.",
        "",
        f"{heading} Campaign summary",
        "",
        (out / "report" / "summary.md").read_text(encoding="utf-8"),
    ]
    return lines, n


def _seed_classes(campaign_file: Path) -> str:
    """How many of a campaign's seeds were recorded as each gait class."""
    config = load_campaign(campaign_file).cases[0].config
    counts = Counter(seed.gait or "-" for seed in choose_seeds(config.seeding))
    return ", ".join(f"{count} {name}" for name, count in counts.most_common())


def terrain_page(args: argparse.Namespace) -> int:
    """Write docs/experiments/terrain-adaptation.md from the committed summaries: the
    calibrated robot's runs from the paper's-stop seeds (terrain-stop.toml), from the
    earlier seeding (terrain-paper.toml), then the 3 N m robot's."""
    stop_setup = (
        "**n = {n} runs** of 10 planned (`snakebot campaign experiments/campaigns/"
        "terrain-stop.toml`; this page: `python experiments/adaptation.py terrain`), **on "
        "the calibrated robot** (`configs/paper.toml`). Population 200 = the paper's kind of "
        "seeds, programs at its stop: the 2 best distinct programs of the population at the "
        "first generation whose best reached 100 of each of the 10 calibrated emergence runs "
        "(`experiments/campaigns/emergence-paper-stop.toml`, which stops those runs there; "
        "each retraced its committed run to that generation, its at-target program byte for "
        "byte), 20 in all, sidewinders or not (recorded classes: "
        + _seed_classes(CAMPAIGNS / "terrain-stop.toml") + ") + 180 random, 40 generations on "
        "the `terrain` world of the earlier seeding (40 small rocks in 6 x 6 m, a wall 0.5 D "
        "high, 3 stairs of 0.33 D, its field of rocks 3.5 times as wide, `sim.field_scale = "
        "3.5`); fitness in any direction. Success, as the paper counts it: the seeds' own "
        "flat-ground level, their mean intact flat fitness **{line:.1f}** (the paper's: "
        "100), reached on the terrain.")
    paper_setup = (
        "**n = {n} runs** of 10 planned (`snakebot campaign experiments/campaigns/"
        "terrain-paper.toml`; this page: `python experiments/adaptation.py terrain`), **on "
        "the calibrated robot** (`configs/paper.toml`; docs/experiments/calibration.md). "
        "Population 200 = seeds of the gait the paper names, sidewinders: the 20 best distinct "
        "sidewinders of the calibrated emergence runs' final populations, at most 3 a run "
        "(only 7 of those 10 best-of-run programs sidewind, fewer than the paper's 20; "
        "the campaign file lists where each comes from) + 180 random, 40 generations on the "
        "`terrain` world (40 small rocks in 6 x 6 m, a wall 0.5 D high, 3 stairs of 0.33 D) "
        "with its field of rocks 3.5 times as wide (`sim.field_scale = 3.5`: 490 rocks over "
        "21 x 21 m, the density kept) so that it covers the whole trial's path at the "
        "calibrated speed; fitness in any direction. Success, as the paper counts it: the "
        "seeds' own flat-ground level, their mean intact flat fitness **{line:.1f}**, "
        "reached on the terrain.")
    earlier_setup = (
        "**n = {n} runs** (`snakebot campaign experiments/campaigns/terrain-adaptation.toml`), "
        "**on the 3 N m robot** (`configs/3nm.toml`; docs/simulation.md). Population 200 = "
        "the 20 best flat-ground programs of the 3 N m emergence experiment (the 2 best "
        "distinct programs of each run's final population: tumblers and rollers as well as "
        "sidewinders) + 180 random, 40 generations on the `terrain` world at its first size "
        "(rocks within 3 m of the start), fitness in any direction. Success: the seeds' mean "
        "intact flat-ground fitness, **{line:.1f}**, reached on the terrain.")
    stop, n_stop = _terrain_section(CAMPAIGNS / "terrain-stop.toml",
                                    EXPERIMENTS / "terrain-stop", stop_setup, "###")
    paper, n_paper = _terrain_section(CAMPAIGNS / "terrain-paper.toml",
                                      EXPERIMENTS / "terrain-paper", paper_setup, "###")
    earlier, n_earlier = _terrain_section(CAMPAIGNS / "terrain-adaptation.toml",
                                  EXPERIMENTS / "terrain-adaptation", earlier_setup, "###")
    return write_robot_sections(
        "terrain-adaptation", "Adaptation to challenging terrain",
        Section(CURRENT, stop, n_stop, "terrain-stop"),
        Section(EARLIER, earlier, n_earlier, "terrain-adaptation"),
        missing="campaign (`experiments/campaigns/terrain-stop.toml`) has",
        superseded="its seeds, line and field are",
        records=[Section(CEILING, paper, n_paper, "terrain-paper", CEILING_NOTE)])


def _damage_rows(results: Path, cases: list[CaseResults], line: float, fastest: float,
                 paper: dict[str, str], campaign_file: Path, models: ModelCache) -> list[str]:
    rows = []
    settings = {case.name: case.config.sim for case in load_campaign(campaign_file).cases}
    for case in cases:
        n = len(case.runs)
        curves = [run["per_generation"]["best_so_far"] for run in case.runs]
        final = [c[-1] for c in curves]
        start = [run["per_generation"]["best"][0] for run in case.runs]
        mean_curve = np.mean(np.array(curves, dtype=float), axis=0)
        recovered = _first_generation(list(mean_curve), line)
        reached = [_first_generation(c, line) for c in curves]
        k = sum(1 for g in reached if g is not None)
        to_fastest = [_first_generation(c, fastest) for c in curves]
        k_fastest = sum(1 for g in to_fastest if g is not None)
        rows.append(
            f"| {results.name}/{case.name} | {n} | {100 * statistics.fmean(start) / line:.0f}% "
            f"({100 * statistics.fmean(start) / fastest:.0f}%) "
            f"| {100 * statistics.fmean(final) / line:.0f}% "
            f"({100 * statistics.fmean(final) / fastest:.0f}%) | {paper.get(case.name, '-')} | "
            f"{'-' if recovered is None else recovered} | {_success_cell(k, n, reached)} | "
            f"{_success_cell(k_fastest, n, to_fastest)} | "
            f"{best_of_run_gaits(results / case.name, case.runs, settings[case.name], models)} |")
    return rows


def _robust_against_flat(flat: dict[str, list[float]],
                         robust: dict[str, list[float]]) -> list[str]:
    """Per case, the final best fitness from robust seeds against flat-evolved ones: the
    medians, the share of (robust, flat) pairs the robust run wins, and the two-sided
    Mann-Whitney p-value (exact at these sizes)."""
    shared = [name for name in flat if name in robust]
    if not shared:
        return []
    lines = ["**Robust against flat-evolved seeds**, the best fitness after 30 generations "
             "(Mann-Whitney, two-sided, exact):", "",
             "| case | flat-evolved: n, median | terrain-adapted: n, median | pairs won by "
             "the terrain-adapted run | p |", "|---|---|---|---|---|"]
    for name in shared:
        u, p = mann_whitney(robust[name], flat[name])
        pairs = len(robust[name]) * len(flat[name])
        p_text = f"{p:.3f}" if p >= 0.001 else f"{p:.1g}"  # exact p, not 0.000
        lines.append(f"| {name} | {len(flat[name])}, {statistics.median(flat[name]):.1f} | "
                     f"{len(robust[name])}, {statistics.median(robust[name]):.1f} | "
                     f"{u:g} of {pairs} | {p_text} |")
    return [*lines, ""]


PAPER_DAMAGE = {"spread-1": "100%", "spread-2": "100%", "spread-4": "92%", "spread-8": "72%"}


def _damage_section(files: tuple[str, str], out: Path, setup: str,
                    heading: str) -> tuple[list[str], int]:
    """The lines of one pair of damage campaigns (flat-evolved seeds, terrain-adapted
    seeds) and their number of runs (0: nothing to show). ``setup`` describes the runs
    (``{n}``, ``{line}`` and ``{fastest}`` are filled in)."""
    flat_file, robust_file = files
    if not any((ROOT / load_campaign(CAMPAIGNS / file).spec.results).glob("*/seed-*.json")
               for file in files):
        return [], 0
    line = _success_line(CAMPAIGNS / flat_file)
    seeds, sim = campaign_seeds(CAMPAIGNS / flat_file)
    models = ModelCache()
    fastest = max(intact_fitness(seeds, sim, models))
    rows, figures, summaries = [], [], []
    finals: dict[str, dict[str, list[float]]] = {}
    for file, label in ((flat_file, "flat-evolved seeds"), (robust_file, "terrain-adapted seeds")):
        results = ROOT / load_campaign(CAMPAIGNS / file).spec.results
        if not any(results.glob("*/seed-*.json")):
            continue  # that campaign has no finished run yet
        cases = _report(results, out / f"report-{results.name}")
        rows += _damage_rows(results, cases, line, fastest, PAPER_DAMAGE, CAMPAIGNS / file,
                             models)
        finals[file] = {case.name: [run["per_generation"]["best_so_far"][-1]
                                    for run in case.runs] for case in cases}
        figures += [f"![Fitness convergence, {label}]({out.relative_to(EXPERIMENTS)}/"
                    f"report-{results.name}/convergence.png)"]
        summaries += [f"{heading} {label}", "",
                      (out / f"report-{results.name}" / "summary.md").read_text()]
    total = sum(int(r.split("|")[2]) for r in rows)
    lines = [
        setup.format(n=total, line=line, fastest=fastest),
        "",
        "| results/case | n | generation 0 (damaged seeds) | generation 30 (mean best) | "
        "paper, recovered | generation the mean best reaches 100% | P(success) by 30 | "
        "ours: P(the fastest seed's intact level) by 30 | best-of-run gaits (re-simulated, "
        "today's classifier) |",
        "|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        "The paper (Fig. 14) recovers 100, 100, 92 and 72% of the intact speed for 1, 2, 4 "
        "and 8 damaged segments, one damaged segment in about 7 generations, and faster and "
        "higher from robust (terrain-adapted) seeds: \"Snakebot quickly and completely "
        "recovers from damage to a single segment, attaining its previous velocity only in 7 "
        "generations\" (sec. 3.3).",
        "",
        *_robust_against_flat(finals.get(flat_file, {}), finals.get(robust_file, {})),
        *figures,
        "",
        f"{heading[:-1]} Campaign summaries",
        "",
        *summaries,
    ]
    return lines, total


def damage_page(args: argparse.Namespace) -> int:
    """Write docs/experiments/damage.md from the committed summaries: the calibrated
    robot's runs from the paper's-stop seeds (damage-stop.toml, damage-robust-stop.toml),
    from the earlier seeding (damage-paper.toml, damage-robust-paper.toml), then the 3 N m
    robot's."""
    common = ("1, 2, 4 or 8 of the 15 segments, evenly spread, lose both actuators of their "
              "joint (`sim.damage = \"spread:K\"`: the joint is not frozen, it swings free); "
              "30 generations on flat ground. ")
    placement = ("The placement is `spread:K` of common/damage.py, the paper's \"The damaged "
                 "segments are evenly distributed along the body\" read as the K joints spaced "
                 "evenly over 0-13, ends included where K > 1: one is the central joint (7), "
                 "two the end joints (0, 13), four 0, 4, 9, 13, eight 0, 2, 4, 6, 7, 9, 11, "
                 "13. It is the earlier seeding's, so the two seedings compare case for "
                 "case; the paper does not say where it put one or two.")
    stop_setup = (
        "**n = {n} runs** in all (10 planned per case; per case below). Commands: `snakebot "
        "campaign experiments/campaigns/damage-stop.toml` (then `damage-robust-stop.toml`, "
        "after terrain-stop.toml); this page: `python experiments/adaptation.py damage`; "
        "**on the calibrated robot** (`configs/paper.toml`). " + common + placement + " "
        "Population 200 = the paper's kind of seeds, those of terrain-stop.toml (the 2 best "
        "distinct programs of each calibrated emergence run's population at its first "
        "generation over 100) + 180 random; the robust seeding: the 2 best distinct programs "
        "of each terrain-stop run's final population, the best-of-run first, 20 in all. "
        "Success, as the paper counts it (\"attaining its previous velocity\"): the seeds' "
        "own intact flat-ground level, their mean **{line:.1f}** (the paper's: 100), reached "
        "again with the damage; in brackets, fractions of the fastest seed's intact fitness, "
        "**{fastest:.1f}**.")
    paper_setup = (
        "**n = {n} runs** in all (10 planned per case; per case below). Commands: `snakebot "
        "campaign experiments/campaigns/damage-paper.toml` (then `damage-robust-paper.toml`, "
        "after terrain-paper.toml); this page: `python experiments/adaptation.py damage`; "
        "**on the calibrated robot** (`configs/paper.toml`; docs/experiments/calibration.md). "
        + common +
        "Population 200 = seeds of the gait the paper names: the 20 best distinct "
        "sidewinders of the calibrated emergence runs' final populations (those of "
        "terrain-paper.toml) + 180 random. Success, as the paper counts it: the seeds' own "
        "intact flat-ground level, their mean **{line:.1f}**, reached again with the "
        "damage; in brackets, fractions of the fastest seed's intact fitness, "
        "**{fastest:.1f}**.")
    earlier_setup = (
        "**n = {n} runs** in all. Commands: `snakebot campaign experiments/campaigns/"
        "damage.toml` (then `damage-robust.toml`); **on the 3 N m robot** (`configs/3nm.toml`; "
        "docs/simulation.md). " + common +
        "Population 200 = the 20 best flat-ground programs of the 3 N m emergence experiment "
        "(the 2 best distinct of each run: tumblers and rollers as well as sidewinders) + 180 "
        "random. Speeds are fractions of the seeds' mean intact fitness, **{line:.1f}**, and "
        "in brackets of the fastest seed's, **{fastest:.1f}**; success is reaching the mean "
        "again with the damage.")
    stop, n_stop = _damage_section(("damage-stop.toml", "damage-robust-stop.toml"),
                                   EXPERIMENTS / "damage-stop", stop_setup, "####")
    paper, n_paper = _damage_section(("damage-paper.toml", "damage-robust-paper.toml"),
                                     EXPERIMENTS / "damage-paper", paper_setup, "####")
    earlier, n_earlier = _damage_section(("damage.toml", "damage-robust.toml"),
                                 EXPERIMENTS / "damage", earlier_setup, "####")
    return write_robot_sections(
        "damage", "Adaptation to partial damage",
        Section(CURRENT, stop, n_stop, "damage-stop"),
        Section(EARLIER, earlier, n_earlier, "damage"),
        missing="campaigns (`experiments/campaigns/damage-stop.toml`, "
        "`damage-robust-stop.toml`) have", superseded="its seeds and line are",
        records=[Section(CEILING, paper, n_paper, "damage-paper", CEILING_NOTE)])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    seeds = commands.add_parser("seeds", help="the seeds' mean intact flat-ground fitness")
    seeds.add_argument("campaign", type=Path)
    seeds.add_argument("--write", action="store_true",
                       help="write it as success_fitness and target_fitness into the file")
    seeds.set_defaults(handler=seeds_command)
    commands.add_parser("terrain", help="write the terrain page").set_defaults(
        handler=terrain_page)
    commands.add_parser("damage", help="write the damage page").set_defaults(
        handler=damage_page)
    args = parser.parse_args()
    return args.handler(args)


if __name__ == "__main__":
    sys.exit(main())
