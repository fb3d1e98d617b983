"""A pool of seed genotypes read from files, run directories and folders of run results.

``[seeding] pool`` entries may be:

- a ``.xml`` file: one ``<genotype>``, or a ``<population>`` of them (a run's
  ``population.xml``, a results ``.top.xml``);
- a run directory (it holds ``config.toml`` and ``log.jsonl``): its ``best.xml``
  (``from_run = "best"``) or the ``per_run`` best of its ``population.xml``
  (``from_run = "population"``);
- any other folder: a folder of run results (a campaign's results, or
  ``docs/experiments/emergence/``): for every run in it (a ``seed-N.json``), its best
  (``seed-N.best.xml``, or ``seed-N.xml``) or the ``per_run`` best of its final population
  (``seed-N.top.xml``); and every other ``.xml`` genotype file in it but a staged run's
  ``seed-N.stage-K-seeds.xml`` (the programs a stage started from, not a result).

The pool is ranked by the ``fitness`` attribute each program carries (best first; programs
without one last, in the order read) and the first ``count`` are the seeds; with
``gait`` only programs recorded with that gait class count, and with ``distinct`` each
program once. A results folder's ``seed-N.at-target.xml`` (what a run would have stopped
with) is not read: it is a record, not a result of the run's end. Every program is parsed
as untrusted input.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence
from pathlib import Path

from snakebot.common import runfolder
from snakebot.common.genotype import (
    Genotype,
    GenotypeError,
    GenotypeLimits,
    parse_untrusted_xml,
)
from snakebot.common.stages import SeedingConfig
from snakebot.master.rundir import AT_TARGET_FILE
from snakebot.problems import DEFAULT as DEFAULT_PROBLEM
from snakebot.problems import PROBLEMS, Problem

MAX_POOL_FILE_BYTES = 64_000_000


class PoolError(ValueError):
    """A seed pool that cannot be read; the message names the file and the reason."""


@dataclasses.dataclass(frozen=True)
class Seed:
    """One program of a pool.

    Attributes:
        genotype: The program.
        fitness: The fitness it was recorded with (``None``: unknown).
        origin: Where it came from (a path, and an index inside a population).
    """

    genotype: Genotype
    fitness: float | None
    origin: str
    gait: str | None = None


def _read_xml(path: Path, limits: GenotypeLimits) -> list[Seed]:
    """Every genotype of a genotype or population document, with its recorded fitness."""
    return read_programs(path, PROBLEMS[DEFAULT_PROBLEM], limits)


def read_programs(path: Path, problem: Problem,
                  limits: GenotypeLimits = GenotypeLimits()) -> list[Seed]:
    """Every genotype of one problem in a genotype or population document, with its
    recorded fitness (a run's ``best.xml``, ``population.xml``, a campaign's ``.top.xml``).

    Raises:
        PoolError: When the file is unreadable or holds no valid genotype of the problem.
    """
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise PoolError(f"cannot read seed file {path}: {exc.strerror}") from None
    root = parse_untrusted_xml(data, MAX_POOL_FILE_BYTES, PoolError)
    tag = problem.root_tag
    elements = [root] if root.tag == tag else list(root.iter(tag))
    if not elements:
        raise PoolError(f"{path} holds no <{tag}>")
    seeds = []
    for index, element in enumerate(elements):
        try:
            genotype = problem.from_element(element, limits)
        except GenotypeError as exc:
            raise PoolError(f"{path} (genotype {index}): {exc}") from None
        fitness = element.get("fitness")
        try:
            value = float(fitness) if fitness is not None else None
        except ValueError:
            value = None
        seeds.append(Seed(genotype, value, f"{path}#{index}" if len(elements) > 1
                          else str(path), element.get("gait")))
    return seeds


def best_of(seeds: Sequence[Seed], count: int) -> list[Seed]:
    """The ``count`` programs of highest recorded fitness (unknown fitness last)."""
    ranked = sorted(range(len(seeds)), key=lambda i: (seeds[i].fitness is None,
                                                      -(seeds[i].fitness or 0.0), i))
    return [seeds[i] for i in ranked[:count]]


def _of_class(seeds: list[Seed], seeding: SeedingConfig) -> list[Seed]:
    """The programs recorded with ``seeding.gait`` (all of them without one)."""
    return [s for s in seeds if s.gait == seeding.gait] if seeding.gait else seeds


def _from_run_directory(path: Path, seeding: SeedingConfig,
                        limits: GenotypeLimits) -> list[Seed]:
    if seeding.from_run == "best":
        return _read_xml(path / runfolder.BEST, limits)
    return best_of(_of_class(_read_xml(path / runfolder.POPULATION, limits), seeding),
                   seeding.per_run)


def _from_results(path: Path, seeding: SeedingConfig, limits: GenotypeLimits) -> list[Seed]:
    seeds: list[Seed] = []
    used: set[Path] = set()
    for summary in sorted(path.rglob("seed-*.json")):
        stem = summary.with_suffix("")
        best = next((p for p in (Path(f"{stem}.best.xml"), Path(f"{stem}.xml"))
                     if p.exists()), None)
        top = Path(f"{stem}.top.xml")
        used.update(p for p in (best, top) if p is not None)
        used.update(stem.parent.glob(f"{stem.name}.{runfolder.STAGE_SEEDS}"))  # not a result
        used.update(stem.parent.glob(f"{stem.name}.{AT_TARGET_FILE}"))  # nor this
        if seeding.from_run == "population" and top.exists():  # its best of the class
            seeds += best_of(_of_class(_read_xml(top, limits), seeding), seeding.per_run)
        elif best is not None:
            seeds += _read_xml(best, limits)
    for other in sorted(path.rglob("*.xml")):
        if other not in used and not other.name.endswith(".top.xml"):
            seeds += _read_xml(other, limits)
    return seeds


def read_pool(paths: Iterable[str | Path], seeding: SeedingConfig,
              limits: GenotypeLimits = GenotypeLimits()) -> list[Seed]:
    """Every program of the pool's entries, in the order read (see the module docstring).

    Raises:
        PoolError: When an entry is missing, unreadable or holds an invalid program.
    """
    seeds: list[Seed] = []
    for entry in map(Path, paths):
        if entry.is_file():
            seeds += _read_xml(entry, limits)
        elif (entry / runfolder.CONFIG).exists() and (entry / runfolder.LOG).exists():
            seeds += _from_run_directory(entry, seeding, limits)
        elif entry.is_dir():
            found = _from_results(entry, seeding, limits)
            if not found:
                raise PoolError(f"seed folder {entry} holds no genotypes")
            seeds += found
        else:
            raise PoolError(f"seed pool entry {entry} does not exist")
    return seeds


def choose_seeds(seeding: SeedingConfig,
                 limits: GenotypeLimits = GenotypeLimits()) -> list[Seed]:
    """The ``seeding.count`` best programs of the pool (all of them if it holds fewer).

    Raises:
        PoolError: When the pool cannot be read or is empty.
    """
    pool = read_pool(seeding.pool, seeding, limits)
    if not pool:
        raise PoolError("the seed pool is empty")
    if seeding.gait:
        pool = [seed for seed in pool if seed.gait == seeding.gait]
        if not pool:
            raise PoolError(f"the seed pool holds no program recorded as {seeding.gait}")
    if seeding.distinct:
        pool = _first_of_each(best_of(pool, len(pool)))
    return best_of(pool, seeding.count)


def _first_of_each(seeds: Sequence[Seed]) -> list[Seed]:
    """The seeds in order, each genotype only where it first appears."""
    seen: set[Genotype] = set()
    kept = []
    for seed in seeds:
        if seed.genotype not in seen:
            seen.add(seed.genotype)
            kept.append(seed)
    return kept
