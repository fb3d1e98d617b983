"""What a campaign keeps of a finished run: its small summary, its best and top programs."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from lxml import etree

from snakebot.common import runfolder
from snakebot.master.campaign.spec import Campaign, CampaignError, Case
from snakebot.master.curriculum import CURRICULA
from snakebot.master.pool import Seed, best_of, read_programs
from snakebot.master.search import search_of
from snakebot.problems import Problem

FORMAT = 1
# What the curricula add: their log fields per generation, their summary's fields per run.
CURRICULUM_COLUMNS = tuple(field for rule in CURRICULA.values() for field in rule.log_fields)
CURRICULUM_SUMMARY = tuple(key for rule in CURRICULA.values() for key in rule.summarise([]))
LOG_COLUMNS = ("best", "mean", "best_so_far", "best_gait", "best_nodes", "mean_nodes",
               "distinct", "evaluations", "cache_hits", "failures", "wall_s")


def success_generation(record: Mapping[str, Any], line: float, gait: str,
                       counts: Callable[[Mapping[str, Sequence[Any]], int], bool]
                       = lambda columns, generation: True) -> int | None:
    """The first generation whose best reached ``line`` (with class ``gait``, if given),
    among the generations its search lets count (``Search.counts``: a hexapod run's
    oscillator phase never does, its scores are not walking fitness)."""
    columns = record["per_generation"]
    for index, (fitness, best_gait) in enumerate(zip(columns["best"], columns["best_gait"],
                                                     strict=True)):
        if not counts(columns, index):
            continue
        if fitness is not None and fitness >= line and (not gait or best_gait == gait):
            return index
    return None


def run_record(campaign: Campaign, case: Case, seed: int, run_dir: Path) -> dict[str, Any]:
    """The small committed summary of one finished run."""
    summary = runfolder.read_summary(run_dir)
    if summary is None:
        raise CampaignError(f"{run_dir} has no {runfolder.SUMMARY}: it has not finished")
    log = runfolder.read_log(run_dir)
    per_generation = {column: [r.get(column) for r in log] for column in LOG_COLUMNS}
    if case.config.stages:
        per_generation["stage"] = [r.get("stage") for r in log]
    for column in CURRICULUM_COLUMNS:  # a curriculum's fields (the pen's walls), where logged
        if any(column in r for r in log):
            per_generation[column] = [r.get(column) for r in log]
    search = search_of(case.config)
    for column in search.own_columns:
        per_generation[column] = [r.get(column) for r in log]
    line, gait = case.success_rule(campaign.spec)
    record = {
        "format": FORMAT, "campaign": campaign.spec.name, "case": case.name, "seed": seed,
        "command": f"snakebot campaign <file> (case {case.name}, seed {seed})",
        **{k: summary.get(k) for k in ("generations", "stop_reason", "evaluations",
                                       "cache_hits", "failures", "wall_s", "target_fitness",
                                       "target_reached_generation", "best", "stages")},
        **{k: summary[k] for k in (*CURRICULUM_SUMMARY, "versions") if k in summary},
        "success": {"fitness": line, "gait": gait},
        "per_generation": per_generation,
    }
    record["success_generation"] = success_generation(record, line, gait, search.counts)
    return record


def top_programs(run_dir: Path, count: int, problem: Problem) -> str:
    """The ``count`` best distinct programs of the run's final population, as a population
    document (copies of one program, common in a converged population, count once), each
    with its fitness and, where the population recorded it, its gait class."""
    return best_programs([run_dir / runfolder.POPULATION], count, problem)


def best_programs(populations: Sequence[Path], count: int, problem: Problem) -> str:
    """The ``count`` best distinct programs of some population files, as one population
    document (see :func:`top_programs`)."""
    distinct: dict[str, Seed] = {}
    for population in populations:
        for program in read_programs(population, problem):
            text = etree.tostring(problem.to_element(program.genotype, {}), encoding="unicode")
            kept = distinct.get(text)
            if kept is None or (program.fitness or 0.0) > (kept.fitness or 0.0):
                distinct[text] = program
    best = best_of(list(distinct.values()), count)
    root = etree.Element("population", size=str(len(best)))
    for seed in best:
        metadata = {key: value for key, value in (("fitness", seed.fitness),
                                                  ("gait", seed.gait)) if value is not None}
        root.append(problem.to_element(seed.genotype, metadata))
    etree.indent(root, space="  ")
    document: str = etree.tostring(root, encoding="unicode")
    return document + "\n"
