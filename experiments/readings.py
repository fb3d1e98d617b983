"""The page of Table 1's readings test (issue 51): the GP's ratios read three ways, each on
the emergence protocol and on the terrain protocol of the paper's-stop seeds.

Readings (docs/gp.md, "The other readings"): ``today`` (a draw is a crossover with
probability 0.9, a child mutated with probability 0.01), ``copy`` (Koza's reproduction: 90%
of the non-elite places copied, 10% crossover children) and ``node`` (mutation at 0.01 per
node). Campaigns: ``experiments/campaigns/readings-emergence.toml`` and
``readings-terrain.toml`` (``copy`` and ``node`` each); today's reading is each protocol's
own committed runs (emergence-paper.toml's, terrain-stop.toml's). Per protocol and reading:
n, success with its 95% Clopper-Pearson interval (the campaign's own rule), the generations
to the line, the final best and the distinct programs per generation, each reading against
today's by Fisher's exact test (success) and the exact
two-sided Mann-Whitney test (the rest).

The figure ``docs/experiments/readings/curves.png``: per protocol, each reading's best so far
per generation (median over its runs, the band from the lowest to the highest run) beside the
line, and the new programs simulated per generation (median).

Usage (from the repository's root)::

    python experiments/readings.py        # writes docs/experiments/readings.md and the figure
"""

from __future__ import annotations

import statistics
import sys
from collections.abc import Sequence
from pathlib import Path

from snakebot.analysis.campaign_report import CaseResults, load_results
from snakebot.analysis.stats import fisher_exact, mann_whitney
from snakebot.common.config import load_config
from snakebot.common.genotype import parse_document
from snakebot.common.sim_config import SimConfig
from snakebot.master.campaign import load_campaign
from snakebot.worker.model import ModelCache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pages import (
    CAMPAIGNS,
    EXPERIMENTS,
    ROOT,
    best_of_run_gaits,
    discussion,
    gait_name,
    publish,
    resimulated,
    success_interval,
)

PAGE = EXPERIMENTS / "readings.md"
FIGURE = EXPERIMENTS / "readings" / "curves.png"
READINGS = ("today", "copy", "node")
PROTOCOLS = {  # protocol: (campaign of the other readings, where today's runs are)
    "emergence": ("readings-emergence.toml", ("emergence-paper.toml", "paper")),
    "terrain": ("readings-terrain.toml", ("terrain-stop.toml", "terrain")),
}


def _results(file: str) -> Path:
    return ROOT / load_campaign(CAMPAIGNS / file).spec.results


def _cases(file: str) -> dict[str, CaseResults]:
    results = _results(file)
    if not any(results.glob("*/seed-*.json")):
        return {}
    return {case.name: case for case in load_results(results)}


def _runs(protocol: str) -> dict[str, CaseResults]:
    """Each reading's finished runs on one protocol (readings without runs left out)."""
    others, (today_file, today_case) = PROTOCOLS[protocol]
    found = {name: case for name, case in _cases(others).items() if name != "today"}
    today = _cases(today_file).get(today_case)
    return {name: case for name, case in (("today", today), *found.items())
            if case is not None and case.runs}


def _line(protocol: str) -> float:
    """The line a run must reach: the emergence protocol's 100; on the terrain, the fastest
    seed's intact flat fitness (the seeds' mean, the campaign's own line, is passed at
    generation 0 by the fastest seed in every run: docs/experiments/terrain-adaptation.md)."""
    if protocol == "terrain":
        from adaptation import campaign_seeds, intact_fitness

        seeds, sim = campaign_seeds(CAMPAIGNS / PROTOCOLS[protocol][0])
        return max(intact_fitness(seeds, sim, ModelCache()))
    spec = load_campaign(CAMPAIGNS / PROTOCOLS[protocol][0]).spec
    return float(spec.success_fitness or 0.0)


def _succeeded(protocol: str, run: dict, line: float) -> bool:
    """Emergence: the campaign's rule (a best over 100 classed sidewinding, as recorded);
    terrain: the line reached."""
    if protocol == "terrain":
        return _reached(run, line) is not None
    return run.get("success_generation") is not None


def _folder(protocol: str, reading: str) -> Path:
    """Where a reading's runs of a protocol are (their summaries and kept programs)."""
    others, (today_file, today_case) = PROTOCOLS[protocol]
    return (_results(today_file) / today_case if reading == "today"
            else _results(others) / reading)


def _paper_read_sidewinds(folder: Path, runs: Sequence[dict], line: float, sim: SimConfig,
                          models: ModelCache) -> int:
    """How many runs' paper's read best (the first generation's best at ``line`` or over,
    ``seed-N.at-target.xml``: the best at which the paper's run stops) is sidewinding by
    today's classifier, re-simulated in the run's settings (a run that never reached the
    line counts as no)."""
    count = 0
    for run in runs:
        kept = folder / f"seed-{run['seed']}.at-target.xml"
        if not kept.exists():
            continue
        genotype, metadata = parse_document(kept.read_bytes())
        if float(metadata["fitness"]) < line:
            continue
        result = resimulated(genotype, sim, models, float(metadata["fitness"]), str(kept))
        count += gait_name(result) == "sidewinding"
    return count


def _reached(run: dict, line: float) -> int | None:
    return next((g for g, f in enumerate(run["per_generation"]["best"])
                 if f is not None and f >= line), None)


def _distinct(run: dict) -> list[float]:
    return [float(d) for d in run["per_generation"].get("distinct") or [] if d is not None]


def _new(run: dict) -> float:
    """Programs simulated per generation after the first, on average: the ones never seen
    before in the run (the fitness cache answers for the others)."""
    simulated = [e for e in run["per_generation"]["evaluations"][1:] if e is not None]
    return statistics.fmean(simulated) if simulated else 0.0


def _median(values: Sequence[float]) -> str:
    return f"{statistics.median(values):.1f}" if values else "-"


def _p(values: Sequence[float], reference: Sequence[float]) -> str:
    if not values or not reference:
        return "-"
    p = mann_whitney(list(values), list(reference))[1]
    return f"{p:.3f}" if p >= 0.001 else f"{p:.1g}"


def protocol_lines(protocol: str, runs: dict[str, CaseResults],
                   line: float) -> tuple[list[str], int]:
    """The table of one protocol (its readings' ``runs``, success at ``line``) and its
    number of runs."""
    if not runs:
        return [f"No run of the {protocol} protocol has finished yet.", ""], 0
    today = runs.get("today")
    reread = protocol == "emergence"  # its success also read at the paper's stop, today
    models = ModelCache()
    rows = ["| reading | n | success (95% CI) | p (Fisher) against today's | "
            + ("the paper's read best sidewinding by today's classifier (95% CI) | p | "
               if reread else "")
            + f"generations to {line:.1f}, median (reached) | p | final best, median | p | "
            "new programs simulated per generation, median | p | distinct programs per "
            "generation, median | gaits of the best-of-run programs (today's classifier) |",
            "|---|---|---|---|" + "---|---|" * reread + "---|---|---|---|---|---|---|---|"]
    ref_read = 0
    if reread and today is not None:
        folder = _folder(protocol, "today")
        ref_read = _paper_read_sidewinds(folder, today.runs, line,
                                         load_config(folder / "config.toml").sim, models)
    for name in READINGS:
        case = runs.get(name)
        if case is None:
            rows.append(f"| {name} | 0 | not run yet |" + " |" * (9 + 2 * reread))
            continue
        successes = sum(1 for r in case.runs if _succeeded(protocol, r, line))
        reached = [g for g in (_reached(r, line) for r in case.runs) if g is not None]
        final = [r["per_generation"]["best_so_far"][-1] for r in case.runs]
        diversity = [_new(r) for r in case.runs]
        distinct = [statistics.fmean(d) for d in map(_distinct, case.runs) if d]
        ref = today.runs if today is not None else []
        ref_successes = sum(1 for r in ref if _succeeded(protocol, r, line))
        fisher = (f"{fisher_exact(successes, len(case.runs), ref_successes, len(ref)):.3f}"
                  if ref and name != "today" else "-")
        ref_reached = [g for g in (_reached(r, line) for r in ref) if g is not None]
        ref_final = [r["per_generation"]["best_so_far"][-1] for r in ref]
        ref_diversity = [_new(r) for r in ref]
        other = name != "today"
        folder = _folder(protocol, name)
        sim = load_config(folder / "config.toml").sim
        read = ""
        if reread:
            k = _paper_read_sidewinds(folder, case.runs, line, sim, models)
            read_p = (f"{fisher_exact(k, len(case.runs), ref_read, len(ref)):.3f}"
                      if ref and other else "-")
            read = f"{success_interval(k, len(case.runs))} | {read_p} | "
        rows.append(
            f"| {name} | {len(case.runs)} | {success_interval(successes, len(case.runs))} | "
            f"{fisher} | {read}{_median(reached)} ({len(reached)} of {len(case.runs)}) | "
            f"{_p(reached, ref_reached) if other else '-'} | {_median(final)} | "
            f"{_p(final, ref_final) if other else '-'} | {_median(diversity)} | "
            f"{_p(diversity, ref_diversity) if other else '-'} | {_median(distinct)} | "
            f"{best_of_run_gaits(folder, case.runs, sim, models)} |")
    return [*rows, ""], sum(len(case.runs) for case in runs.values())


def _per_generation(runs: Sequence[dict], key: str) -> list[list[float]]:
    """One list a generation of the runs' values of ``key`` (the runs that have it)."""
    columns: list[list[float]] = []
    for run in runs:
        for generation, value in enumerate(run["per_generation"][key]):
            while len(columns) <= generation:
                columns.append([])
            if value is not None:
                columns[generation].append(float(value))
    return columns


def _figure(protocols: dict[str, tuple[dict[str, CaseResults], float]]) -> None:
    """The readings' curves, a row a protocol (``FIGURE``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(len(protocols), 2, figsize=(11, 4 * len(protocols)),
                                squeeze=False)
    for (protocol, (runs, line)), (best, new) in zip(protocols.items(), axes, strict=True):
        for k, name in enumerate(READINGS):
            case = runs.get(name)
            if case is None:
                continue
            color = f"C{k}"
            columns = _per_generation(case.runs, "best_so_far")
            generations = range(len(columns))
            best.plot(generations, [statistics.median(c) for c in columns], color=color,
                      lw=2, label=f"{name} (n = {len(case.runs)}, median)")
            best.fill_between(generations, [min(c) for c in columns],
                              [max(c) for c in columns], color=color, alpha=0.15)
            simulated = _per_generation(case.runs, "evaluations")[1:]
            new.plot(range(1, len(simulated) + 1),
                     [statistics.median(c) if c else float("nan") for c in simulated],
                     color=color, lw=1.5, label=name)
        best.axhline(line, color="0.3", ls="--", lw=1, label=f"the line, {line:.1f}")
        best.set_ylabel("best fitness so far")
        best.set_title(f"{protocol}: best so far (band: lowest to highest run)", fontsize=10)
        new.set_ylabel("new programs simulated (of 200), median")
        new.set_ylim(0, 205)
        new.set_title(f"{protocol}: exploration per generation", fontsize=10)
        for axis in (best, new):
            axis.set_xlabel("generation")
            axis.grid(alpha=0.3)
            axis.legend(fontsize=7, loc="lower right")
    figure.suptitle("Table 1's readings: today, copy (Koza's reproduction), node (mutation "
                    "per node)", fontsize=11)
    figure.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(FIGURE, dpi=100)
    plt.close(figure)


def main() -> int:
    found = {protocol: (_runs(protocol), _line(protocol)) for protocol in PROTOCOLS}
    emergence, n_emergence = protocol_lines("emergence", *found["emergence"])
    terrain, n_terrain = protocol_lines("terrain", *found["terrain"])
    _figure(found)
    lines = [
        "# Table 1's readings tested (issue 51)", "",
        "The papers' Table 1 gives \"Binary Selection ratio: 0.1, Reproduction ratio: 0.9\" "
        "and a mutation rate of 0.01 (\"Random, single point, ratio: 0.01\" in Mukosaka et "
        "al.) and defines none of them. Three readings (docs/gp.md): **today** (this "
        "project's: a breeding draw is a crossover with probability 0.9, else a copy; a "
        "child is mutated with probability 0.01), **copy** (Koza's reproduction: 90% of the "
        "non-elite places are tournament winners copied, 10% crossover children) and "
        "**node** (mutation at 0.01 per node of the child). Each on two protocols, 10 runs a "
        "reading, on the calibrated robot (`configs/paper.toml`):", "",
        "- **emergence** (`snakebot campaign experiments/campaigns/readings-emergence.toml`): "
        "the emergence protocol of emergence-paper.toml, 80 generations on flat ground, no "
        "stop; success = a generation's best of 100 or more classed sidewinding (the class "
        "the workers recorded during the run: the classifier before its mending in issue 51, "
        "the same for every reading), and beside it the paper's own read (its run stops at "
        "its first best of 100 or more, so that best must sidewind; emergence.md's reading): "
        "that best re-simulated and classed by today's classifier; today's runs are "
        "emergence-paper.toml's (the same configuration and seeds; their summaries predate "
        "the count of distinct programs);",
        "- **terrain** (`snakebot campaign experiments/campaigns/readings-terrain.toml`): "
        "the terrain protocol of terrain-stop.toml (the 20 paper's-stop seeds + 180 random, "
        "40 generations on the terrain); success = the fastest seed's intact flat level "
        "reached (the seeds' mean, that campaign's line, is passed at generation 0 in every "
        "run); today's runs are terrain-stop.toml's.", "",
        "This page: `python experiments/readings.py`. p: Fisher's exact test (success) or "
        "the exact two-sided Mann-Whitney test, each reading against today's; the "
        "generations to the line count only the runs that reached it. Diversity: the "
        "distinct programs of a generation are nearly always all 200 (a child equal to one "
        "already chosen is mutated until it is new, `gp.duplicate_retries`), so the "
        "exploration is read from the programs never simulated before in the run, per "
        "generation after the first (the fitness cache answers for the rest).", "",
        "![Each reading's best so far and new programs per generation, per protocol]"
        "(readings/curves.png)", "",
        "## Emergence", "", *emergence,
        "## Terrain (the paper's-stop seeds)", "", *terrain,
        *discussion("readings"),
    ]
    return publish(PAGE, lines, n_emergence + n_terrain, write=True)


if __name__ == "__main__":
    sys.exit(main())
