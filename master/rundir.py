"""The files of a run directory: what a person reads and plots after (and during) a run.

- ``config.toml``: the resolved configuration (``snakebot evolve --config`` reads it back);
- ``log.jsonl``: one JSON object per generation;
- ``best.xml``: the best-of-run genotype, with ``fitness`` and ``generation`` attributes;
- ``at-target.xml``: the best program of the first generation whose best reached the
  target fitness (of the last stage): what the run would have returned had it stopped at
  its target, as the papers' runs did (written once, also when the run goes on);
- ``population.xml``: the final population, one ``<genotype>`` per individual;
- ``summary.json``: how the run ended and its best individual's measurements;
- ``seeds.xml``: the seeds of a seeded run, as they were chosen from its pool.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, TextIO

from lxml import etree

from snakebot.common import runfolder
from snakebot.common.config import Config, config_to_toml
from snakebot.common.files import FileWriteError, append_text, read_jsonl, write_atomic
from snakebot.common.result import EvalResult
from snakebot.master.engine import Individual
from snakebot.problems import Problem

SEEDS_FILE = runfolder.SEEDS
BEST_FILE = runfolder.BEST
AT_TARGET_FILE = runfolder.AT_TARGET


class RunDirectoryError(RuntimeError):
    """A run directory that cannot be used."""


def require_unused(path: Path) -> None:
    """Refuse a directory that already holds something (a run is never overwritten).

    Raises:
        RunDirectoryError: When ``path`` exists and is not empty.
    """
    if path.exists() and not path.is_dir():
        raise RunDirectoryError(f"run directory {path} is a file; choose another --out")
    if path.exists() and any(path.iterdir()):
        raise RunDirectoryError(f"run directory {path} exists and is not empty; "
                                f"choose another --out, or --resume it")


class RunDirectory:
    """Writes one run's files into a directory that it creates.

    Args:
        path: The directory.
        problem: What the run evolves (its genotype codec writes the programs).
        resume: Continue the run already there (it must hold a ``config.toml``).
        config: Write this resolved config as ``config.toml`` before anything else, so
            that a run killed at any moment after can be resumed with ``--resume``.

    Raises:
        RunDirectoryError: When the directory exists and is not empty (or, to resume,
            holds no ``config.toml``), or cannot be created.
    """

    def __init__(self, path: Path, problem: Problem, resume: bool = False,
                 config: Config | None = None) -> None:
        self.path = Path(path)
        self.problem = problem
        if resume:
            if not (self.path / runfolder.CONFIG).exists():
                raise RunDirectoryError(f"{self.path} is not a run directory (no config.toml)")
        else:
            require_unused(self.path)
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise RunDirectoryError(f"cannot create run directory {self.path}: "
                                    f"{exc.strerror}") from None
        if config is not None and not resume:
            self.write_config(config)
        self._log = self._open_log()

    def _open_log(self) -> TextIO:
        path = self.path / runfolder.LOG
        try:
            return path.open("a", encoding="utf-8")
        except OSError as exc:
            raise FileWriteError(path, exc) from exc

    def keep_log(self, generations: int) -> list[dict[str, Any]]:
        """Cut ``log.jsonl`` to its first ``generations`` lines (a resumed run goes on from
        its checkpoint, which may be a line behind the log) and return those records.

        Raises:
            FileWriteError: When the log cannot be rewritten (it is left as it was).
        """
        self.close()
        path = self.path / runfolder.LOG
        records = read_jsonl(path)[:generations]  # a torn line: the checkpoint is behind it
        write_atomic(path, "".join(json.dumps(r) + "\n" for r in records))
        self._log = self._open_log()
        return records

    def write_config(self, config: Config) -> None:
        """Write the resolved configuration."""
        write_atomic(self.path / runfolder.CONFIG, config_to_toml(config))

    def append_log(self, record: Mapping[str, Any]) -> None:
        """Append one generation's record to ``log.jsonl`` (flushed at once).

        Raises:
            FileWriteError: When the line cannot be written (a torn line, if any, is
                ignored by a reader and cut by a resume).
        """
        append_text(self._log, self.path / runfolder.LOG, json.dumps(record) + "\n")

    def write_best(self, best: Individual[Any], result: EvalResult | None = None,
                   name: str = BEST_FILE) -> None:
        """Write ``best.xml`` (or ``name``, such as :data:`AT_TARGET_FILE`): the best-of-run
        genotype with its fitness and generation, and its gait class and sidewinding index
        when its result is known."""
        metadata: dict[str, object] = {"fitness": float(best.fitness or 0.0),
                                       "generation": best.generation}
        if result is not None and result.gait is not None:
            metadata.update(gait=result.gait.gait,
                            sidewinding_index=round(result.gait.sidewinding_index, 4))
        elif result is not None and isinstance(result.facts.get("gait"), str):
            metadata["gait"] = result.facts["gait"]
        text = self.problem.serialise(best.genotype, metadata, pretty=True)
        write_atomic(self.path / name, text)

    def write_population(self, individuals: Sequence[Individual[Any]], generation: int,
                         name: str = runfolder.POPULATION,
                         results: Sequence[EvalResult | None] = ()) -> None:
        """Write ``population.xml`` (or ``name``): the individuals of a generation, with
        their fitness and, where ``results`` holds theirs, their gait class and index.

        Args:
            individuals: The programs.
            generation: The generation they are of.
            name: The file name (``stage-1-seeds.xml``: the programs a stage starts from).
            results: Each individual's evaluation, where known.
        """
        root = etree.Element("population", generation=str(generation),
                             size=str(len(individuals)))
        for position, individual in enumerate(individuals):
            metadata: dict[str, object] = {"generation": individual.generation}
            if individual.fitness is not None:
                metadata["fitness"] = float(individual.fitness)
            result = results[position] if position < len(results) else None
            if result is not None and result.gait is not None:
                metadata.update(gait=result.gait.gait,
                                sidewinding_index=round(result.gait.sidewinding_index, 4))
            root.append(self.problem.to_element(individual.genotype, metadata))
        etree.indent(root, space="  ")
        write_atomic(self.path / name, etree.tostring(root, encoding="unicode") + "\n")

    def write_seeds(self, seeds: Sequence[Any]) -> None:
        """Write ``seeds.xml``: the chosen seeds (``master.pool.Seed``), best first, with
        the fitness they were recorded with and where they came from."""
        root = etree.Element("population", size=str(len(seeds)))
        for seed in seeds:
            metadata: dict[str, object] = {"origin": str(seed.origin)[-200:]}
            if seed.fitness is not None:
                metadata["fitness"] = float(seed.fitness)
            root.append(self.problem.to_element(seed.genotype, metadata))
        etree.indent(root, space="  ")
        write_atomic(self.path / SEEDS_FILE, etree.tostring(root, encoding="unicode") + "\n")

    def write_summary(self, summary: Mapping[str, Any]) -> None:
        """Write ``summary.json``."""
        write_atomic(self.path / runfolder.SUMMARY, json.dumps(summary, indent=2) + "\n")

    def close(self) -> None:
        """Close the log (every line was flushed as it was written: what a full disk kept
        from the last one is a torn line, which readers skip)."""
        with contextlib.suppress(OSError):
            self._log.close()

    def __enter__(self) -> RunDirectory:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
