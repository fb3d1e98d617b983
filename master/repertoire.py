"""Filling a repertoire: MAP-Elites (``master/map_elites.py``) driven batch by batch over any
evaluator, with the run folder, fitness cache, checkpoint and exact resume of an evolution.

A repertoire's folder holds what a run's does (``config.toml``, ``log.jsonl`` with one line
per batch, ``best.xml``, ``checkpoint.json`` and ``cache.jsonl``, ``summary.json``) and the
archive: ``archive.xml`` (one program per filled cell, with its cell, fitness, descriptor
and batch) and ``archive.csv`` (the same as a table). The checkpoint keeps the archive as a
population of its elites in cell order; a resume files them again from the cache, which
holds each elite's result, so it goes on with the same archive, random stream and cache.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import time
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from lxml import etree

from snakebot.common.config import Config
from snakebot.common.files import write_atomic
from snakebot.common.provenance import software_versions
from snakebot.master import checkpoint, map_elites
from snakebot.master.cache import BatchEvaluation, FitnessCache
from snakebot.master.engine import Individual, SearchState
from snakebot.master.evaluators import EvaluationStopped, Evaluator
from snakebot.master.map_elites import Archive, Elite, Geometry, RepertoireError
from snakebot.master.pool import choose_seeds
from snakebot.master.rundir import RunDirectory
from snakebot.master.search import search_of
from snakebot.problems import problem_of

ARCHIVE_XML = "archive.xml"
ARCHIVE_CSV = "archive.csv"

__all__ = ["ARCHIVE_CSV", "ARCHIVE_XML", "Repertoire", "RepertoireError", "read_archive"]


class Repertoire:
    """One repertoire, from its start (or its checkpoint) to its last batch.

    Args:
        config: The resolved configuration (its problem, ``[map_elites]``, ``run.seed``).
        evaluator: Evaluates batches of documents.
        run_dir: Where its files go (``None`` writes nothing).
        resume: Its checkpoint, to go on from.

    Raises:
        RepertoireError: When the problem cannot fill one as configured.
        PoolError: When ``[seeding]`` names a pool that cannot be read.
    """

    def __init__(self, config: Config, evaluator: Evaluator, run_dir: RunDirectory | None = None,
                 resume: checkpoint.Checkpoint | None = None) -> None:
        self.config, self.run_dir = config, run_dir
        self.search = search_of(config)
        self.problem = problem_of(config)
        self.params = self.search.params(config)
        self.map = map_elites.geometry(self.problem.descriptors(), config.map_elites,
                                       config.run.seed)
        # [seeding]: the first batch holds the pool's best, as a seeded run's first
        # generation does (the same programs each time: a restart asks for the same batch).
        self.seeds = (tuple(s.genotype for s in choose_seeds(config.seeding, config.genotype))
                      if config.seeding.active and self.search.seeded else ())
        settings = self.problem.settings(config)
        if resume is None:
            self.rng, cache = np.random.default_rng(config.run.seed), FitnessCache()
        else:
            self.rng, cache = resume.generator(), resume.cache
        self.cache = cache
        self.batch = BatchEvaluation(evaluator, cache, settings)
        self.archive: Archive[Any] = (Archive() if resume is None
                                      else self._refiled(resume.state, config))
        self.records: list[dict[str, Any]] = []
        self.stop_reason, self.stop_message = "budget", ""
        self.checkpoints = None if run_dir is None else checkpoint.CheckpointWriter(run_dir.path)
        if run_dir is not None:
            if resume is None:
                run_dir.write_config(config)
            else:
                self.records = run_dir.keep_log(self.archive.batch)

    def _refiled(self, state: SearchState[Any], config: Config) -> Archive[Any]:
        """The archive of a checkpoint: its elites filed again from their cached results.

        Raises:
            RepertoireError: When an elite's result is not in the cache.
        """
        elites = {}
        for individual in state.parents:
            result = self.batch.recall(self.problem.serialise(individual.genotype))
            told = None if result is None else map_elites.outcome(result, self.map)
            if told is None:
                raise RepertoireError("the checkpoint's archive does not match its cache")
            elites[self.map.cell(told[1])] = Elite(individual.genotype, told[0], told[1],
                                                   individual.generation)
        counts = config.map_elites
        evaluated = (counts.initial + (state.generation - 1) * counts.batch_size
                     if state.generation else 0)
        return Archive(batch=state.generation, elites=types.MappingProxyType(elites),
                       evaluated=evaluated)

    def run(self, progress: Callable[[dict[str, Any]], None] | None = None,
            should_stop: Callable[[], bool] = lambda: False) -> dict[str, Any]:
        """Batches until the budget or a stop; the summary."""
        while self.archive.batch < self.config.map_elites.batches:
            record = self.step()
            if record is None:
                break
            if progress is not None:
                progress(record)
            if should_stop() and self.archive.batch < self.config.map_elites.batches:
                self.stop_reason = "interrupted"
                break
        summary = self.summary()
        if self.run_dir is not None:
            self.run_dir.write_summary(summary)
        return summary

    def step(self) -> dict[str, Any] | None:
        """One batch: ask, evaluate, tell; its log record, written with the archive and the
        checkpoint (``None``: the evaluation stopped, nothing recorded)."""
        started = time.monotonic()
        before = self.archive
        variants = map_elites.ask(before, self.search, self.params, self.config.map_elites,
                                  self.rng, self.seeds, self.config.seeding.method)
        try:
            results, simulated, hits = self.batch([self.problem.serialise(v) for v in variants])
        except EvaluationStopped as exc:
            self.stop_reason, self.stop_message = exc.reason, str(exc)
            return None
        except KeyboardInterrupt:
            self.stop_reason, self.stop_message = "interrupted", "stopped during a batch"
            return None
        outcomes = [map_elites.outcome(r, self.map) for r in results]
        self.archive = map_elites.tell(before, self.map, variants, outcomes)
        record = self._record(before, outcomes, simulated, hits, time.monotonic() - started,
                              sum(1 for r in results if not r.ok))
        self.records.append(record)
        self._write(record)
        return record

    def _record(self, before: Archive[Any], outcomes: list[Any], simulated: int, hits: int,
                wall: float, failures: int) -> dict[str, Any]:
        """A batch's line of ``log.jsonl``."""
        after = self.archive
        best = after.best()
        new = set(after.elites) - set(before.elites)
        improved = sum(1 for cell, elite in after.elites.items()
                       if cell in before.elites and elite is not before.elites[cell])
        return {"batch": before.batch, "variants": len(outcomes), "evaluations": simulated,
                "cache_hits": hits, "failures": failures,
                "unfiled": sum(1 for o in outcomes if o is None),
                "filled": len(after.elites), "new_cells": len(new), "improved": improved,
                "coverage": round(map_elites.coverage(after, self.map), 6),
                "qd_score": round(map_elites.qd_score(after), 6),
                "best": None if best is None else best[1].fitness,
                "best_cell": None if best is None else best[0],
                "wall_s": round(wall, 4)}

    def _write(self, record: dict[str, Any]) -> None:
        """The log line, the archive's files, the best program and the checkpoint."""
        if self.run_dir is None or self.checkpoints is None:
            return
        self.run_dir.append_log(record)
        write_atomic(self.run_dir.path / ARCHIVE_XML, archive_xml(self.archive, self.map,
                                                                  self.problem))
        write_atomic(self.run_dir.path / ARCHIVE_CSV, archive_csv(self.archive, self.map))
        best = self.archive.best()
        if best is not None:
            individual = Individual(best[1].genotype, best[1].fitness, best[1].fitness,
                                    best[1].batch)
            self.run_dir.write_best(individual, self.batch.recall(
                self.problem.serialise(best[1].genotype)))
        self.checkpoints.save(self._as_state(), self.rng, self.cache, 0, 0, self.problem.name)

    def _as_state(self) -> SearchState[Any]:
        """The archive as a checkpoint keeps it: its elites in cell order."""
        parents = tuple(Individual(e.genotype, e.fitness, e.fitness, e.batch)
                        for _, e in sorted(self.archive.elites.items()))
        best = self.archive.best()
        return SearchState(generation=self.archive.batch, parents=parents,
                           best=None if best is None else Individual(
                               best[1].genotype, best[1].fitness, best[1].fitness,
                               best[1].batch))

    def summary(self) -> dict[str, Any]:
        """The repertoire's ``summary.json``."""
        best = self.archive.best()
        return {
            "kind": "repertoire", "problem": self.problem.name, "seed": self.config.run.seed,
            "batches": self.archive.batch, "stop_reason": self.stop_reason,
            **({"stop_message": self.stop_message} if self.stop_message else {}),
            "descriptors": list(self.map.names), "cells": self.map.cells,
            "filled": len(self.archive.elites),
            "coverage": map_elites.coverage(self.archive, self.map),
            "qd_score": map_elites.qd_score(self.archive),
            "best": None if best is None else {"cell": best[0], "fitness": best[1].fitness,
                                               "descriptor": list(best[1].descriptor),
                                               "batch": best[1].batch},
            "evaluations": sum(r["evaluations"] for r in self.records),
            "cache_hits": sum(r["cache_hits"] for r in self.records),
            "wall_s": round(sum(r["wall_s"] for r in self.records), 3),
            "versions": software_versions(),
        }


def archive_xml(archive: Archive[Any], map_: Geometry, problem: Any) -> str:
    """``archive.xml``: every elite, in cell order: an ``<elite>`` with its cell, fitness,
    descriptor and batch, holding its program."""
    root = etree.Element("repertoire", problem=problem.name, batches=str(archive.batch),
                         cells=str(map_.cells), descriptors=" ".join(map_.names))
    for cell, elite in sorted(archive.elites.items()):
        holder = etree.SubElement(root, "elite", cell=str(cell), fitness=repr(elite.fitness),
                                  batch=str(elite.batch),
                                  descriptor=" ".join(repr(v) for v in elite.descriptor))
        holder.append(problem.to_element(elite.genotype, {"fitness": elite.fitness}))
    etree.indent(root, space="  ")
    text: str = etree.tostring(root, encoding="unicode")
    return text + "\n"


def archive_csv(archive: Archive[Any], map_: Geometry) -> str:
    """``archive.csv``: cell, each descriptor, fitness and batch of every elite."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["cell", *map_.names, "fitness", "batch"])
    for cell, elite in sorted(archive.elites.items()):
        writer.writerow([cell, *(f"{v:.6g}" for v in elite.descriptor), repr(elite.fitness),
                         elite.batch])
    text: str = out.getvalue()
    return text


@dataclasses.dataclass(frozen=True)
class ArchiveEntry:
    """One elite as ``archive.xml`` holds it."""

    cell: int
    fitness: float
    descriptor: tuple[float, ...]
    batch: int
    genotype: Any


def read_archive(path: Path, problem: Any) -> tuple[list[str], list[ArchiveEntry]]:
    """A repertoire's ``archive.xml`` (a folder's, or the file): its descriptor names and
    its elites, in cell order.

    Raises:
        RepertoireError: When it cannot be read.
    """
    from snakebot.common.genotype import GenotypeLimits, parse_untrusted_xml

    file = path / ARCHIVE_XML if path.is_dir() else path
    try:
        root = parse_untrusted_xml(file.read_bytes(), 1 << 30, RepertoireError)
    except OSError as exc:
        raise RepertoireError(f"cannot read {file}: {exc.strerror}") from None
    if root.tag != "repertoire":
        raise RepertoireError(f"{file} is not a repertoire's archive")
    names = (root.get("descriptors") or "").split()
    entries = []
    for element in root:
        try:
            if element.tag != "elite" or len(element) != 1:
                raise ValueError("an <elite> holds one program")
            entries.append(ArchiveEntry(
                int(element.get("cell", "")), float(element.get("fitness", "")),
                tuple(float(v) for v in (element.get("descriptor") or "").split()),
                int(element.get("batch", "0")),
                problem.from_element(element[0], GenotypeLimits())))
        except ValueError as exc:
            raise RepertoireError(f"{file}: an elite cannot be read ({exc})") from None
    return names, entries
