"""Checkpoints: everything needed to continue a run, written atomically every generation.

``checkpoint.json`` holds the generation count, the random generator's state, the last
evaluated population (as one XML document, with fitness and score), the best individual,
the fitness cache's hit counts, how many lines of the cache's journal belong to it, and the
summaries of the stages reached so far (so that a staged run's ``summary.json`` lists the
stages before a resume too). It is written to a temporary file and renamed over the old
one, so a kill at any moment leaves either the previous or the new checkpoint, never a
torn one.

The fitness cache itself is the journal ``cache.jsonl`` beside it, one result per line in
the order the cache remembered them: a save appends only the results that are new since
the last one (and syncs them) before it renames the checkpoint, so a checkpoint costs the
same at generation 80 as at generation 1. Lines beyond the checkpoint's count (a kill
between the two writes) are ignored, and the first save of a resumed run writes the
journal anew. A resumed run continues with the same random stream and the same cache, so
its log is the one an uninterrupted run would have written (wall times aside).

Format 1 checkpoints (the whole cache inside ``checkpoint.json``) still load; the run's
next save writes format 2.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from lxml import etree

from snakebot.common import runfolder
from snakebot.common.files import FileWriteError, append_text, write_atomic
from snakebot.common.genotype import GenotypeLimits, parse_untrusted_xml
from snakebot.common.provenance import software_versions
from snakebot.common.result import EvalResult
from snakebot.master.cache import FitnessCache
from snakebot.master.engine import Individual, SearchState
from snakebot.problems import DEFAULT as DEFAULT_PROBLEM
from snakebot.problems import PROBLEMS, Problem

FORMAT = 2
READABLE_FORMATS = (1, 2)
NAME = runfolder.CHECKPOINT
JOURNAL = runfolder.CACHE


class CheckpointError(ValueError):
    """A checkpoint that cannot be read; the message says why."""


@dataclasses.dataclass(frozen=True)
class Checkpoint:
    """A run's resumable state.

    Attributes:
        state: The engine state after the last completed generation.
        rng_state: ``numpy.random.Generator.bit_generator.state`` at that point.
        cache: The fitness cache, hit counts included.
        stage: Index of the stage that generation belonged to (0 for unstaged runs).
        stage_start: The generation at which that stage began.
        stage_summaries: The ``summary.json`` line of each stage reached, by stage index
            (empty for an unstaged run and in checkpoints written before they were kept).
        versions: The software versions that wrote it (empty in checkpoints written
            before they were kept).
    """

    state: SearchState[Any]
    rng_state: dict[str, Any]
    cache: FitnessCache
    stage: int = 0
    stage_start: int = 0
    stage_summaries: Mapping[int, Mapping[str, Any]] = dataclasses.field(default_factory=dict)
    versions: Mapping[str, str] = dataclasses.field(default_factory=dict)

    def generator(self) -> np.random.Generator:
        """A generator continuing exactly where the run's left off."""
        rng = np.random.default_rng()
        rng.bit_generator.state = self.rng_state
        return rng


def _individuals_xml(individuals: tuple[Individual[Any], ...], problem: Problem) -> str:
    root = etree.Element("population")
    for individual in individuals:
        element = problem.to_element(individual.genotype, {"generation": individual.generation})
        holder = etree.SubElement(root, "individual", score=repr(float(individual.score)))
        if individual.fitness is not None:
            holder.set("fitness", repr(float(individual.fitness)))
        holder.append(element)
    text: str = etree.tostring(root, encoding="unicode")
    return text


def _individuals_from_xml(text: str, limits: GenotypeLimits,
                          problem: Problem) -> tuple[Individual[Any], ...]:
    root = parse_untrusted_xml(text, 1 << 31, CheckpointError)
    individuals = []
    for holder in root:
        fitness = holder.get("fitness")
        genotype_element = holder[0]
        individuals.append(Individual(
            genotype=problem.from_element(genotype_element, limits),
            fitness=None if fitness is None else float(fitness),
            score=float(holder.get("score")),
            generation=int(genotype_element.get("generation", "0"))))
    return tuple(individuals)


def _journal_lines(entries: Sequence[tuple[str, str, EvalResult]]) -> str:
    return "".join(json.dumps([xml, sim_key, result.summary()]) + "\n"
                   for xml, sim_key, result in entries)


class CheckpointWriter:
    """Writes a run directory's checkpoints, the cache as an append-only journal.

    Args:
        directory: The run directory (``checkpoint.json`` and ``cache.jsonl`` go there).
    """

    def __init__(self, directory: Path) -> None:
        self.path = Path(directory) / NAME
        self._journal = Path(directory) / JOURNAL
        self._written: int | None = None  # journal lines this writer has put on disk
        self._versions = software_versions()

    def save(self, state: SearchState[Any], rng: np.random.Generator, cache: FitnessCache,
             stage: int = 0, stage_start: int = 0, problem: str = DEFAULT_PROBLEM,
             stage_summaries: Mapping[int, Mapping[str, Any]] | None = None) -> None:
        """Append the cache's new results to the journal (synced), then write the
        checkpoint atomically.

        Args:
            state: The engine state after the generation just completed.
            rng: The run's generator, as the next generation will find it.
            cache: The run's fitness cache.
            stage: Index of the stage that generation belonged to.
            stage_start: The generation at which that stage began.
            problem: The problem's name (its genotype codec).
            stage_summaries: The summary of each stage reached, by stage index.
        """
        length = cache.journal_length
        if self._written is None:  # this process's first save: the journal anew
            write_atomic(self._journal, _journal_lines(cache.journal()), durable=True)
        elif length > self._written:
            try:
                handle = self._journal.open("a", encoding="utf-8")
            except OSError as exc:
                raise FileWriteError(self._journal, exc) from exc
            try:  # a failed append leaves the checkpoint behind it, still whole
                append_text(handle, self._journal,
                            _journal_lines(cache.journal(self._written)), durable=True)
            finally:
                with contextlib.suppress(OSError):  # what could not be flushed is lost
                    handle.close()
        self._written = length
        codec = PROBLEMS[problem]
        data = {
            "format": FORMAT,
            "problem": problem,
            "generation": state.generation,
            "phase": state.phase,
            "stage": stage,
            "stage_start": stage_start,
            "stage_summaries": {str(i): dict(s) for i, s in (stage_summaries or {}).items()},
            "versions": self._versions,
            "rng_state": rng.bit_generator.state,
            "parents": _individuals_xml(state.parents, codec),
            "best": _individuals_xml((state.best,), codec) if state.best else None,
            "cache": {"hits": cache.hits, "misses": cache.misses, "journal": JOURNAL,
                      "entries": length},
        }
        write_atomic(self.path, json.dumps(data), durable=True)


def _cache_entries(data: dict[str, Any], path: Path) -> list[Any]:
    """The ``[xml, sim_key, summary]`` entries a checkpoint's cache holds: inline (format
    1) or the first ``entries`` lines of its journal (format 2)."""
    if data["format"] == 1:
        inline: list[Any] = data["cache"]["entries"]
        return inline
    wanted = int(data["cache"]["entries"])
    journal = path.with_name(JOURNAL)
    entries: list[Any] = []
    try:
        with journal.open(encoding="utf-8") as handle:
            for line in handle:
                if len(entries) == wanted:
                    break
                entries.append(json.loads(line))
    except FileNotFoundError:
        raise CheckpointError(f"{path} needs its cache journal {journal}, which is missing"
                              ) from None
    except (OSError, ValueError) as exc:
        raise CheckpointError(f"cannot read {journal}: {exc}") from None
    if len(entries) < wanted:
        raise CheckpointError(f"{journal} holds {len(entries)} results where {path} "
                              f"counts {wanted}")
    return entries


def load(path: Path, limits: GenotypeLimits = GenotypeLimits()) -> Checkpoint:
    """Read a checkpoint written by :meth:`CheckpointWriter.save` (or a format-1 one).

    Raises:
        CheckpointError: When it is missing, unreadable or of another format.
    """
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CheckpointError(f"no checkpoint in {path.parent}") from None
    except (OSError, ValueError) as exc:
        raise CheckpointError(f"cannot read {path}: {exc}") from None
    if data.get("format") not in READABLE_FORMATS:
        raise CheckpointError(f"{path} has checkpoint format {data.get('format')!r}, "
                              f"expected one of {', '.join(map(str, READABLE_FORMATS))}")
    codec = PROBLEMS.get(str(data.get("problem", DEFAULT_PROBLEM)))
    if codec is None:
        raise CheckpointError(f"{path} is of an unknown problem {data.get('problem')!r}")
    best = _individuals_from_xml(data["best"], limits, codec)[0] if data["best"] else None
    state = SearchState(generation=int(data["generation"]),
                    parents=_individuals_from_xml(data["parents"], limits, codec), best=best,
                    phase=int(data.get("phase", 0)))
    cache = FitnessCache()
    entries = _cache_entries(data, path)
    try:
        for xml, sim_key, summary in entries:
            cache.put(xml, sim_key, EvalResult.from_summary(summary))
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: a cache entry is damaged ({exc})") from None
    cache.hits, cache.misses = int(data["cache"]["hits"]), int(data["cache"]["misses"])
    versions = data.get("versions", {})
    if not isinstance(versions, dict):
        raise CheckpointError(f"{path}: its versions are not a table ({versions!r})")
    return Checkpoint(state=state, rng_state=data["rng_state"], cache=cache,
                      stage=int(data.get("stage", 0)), stage_start=int(data.get("stage_start", 0)),
                      stage_summaries={int(i): s for i, s in
                                       data.get("stage_summaries", {}).items()},
                      versions={str(k): str(v) for k, v in versions.items()})
