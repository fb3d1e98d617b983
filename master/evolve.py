"""The evolution loop: drive the ask/tell engine with an evaluator, record every generation.

Per generation: ``ask`` the engine, evaluate through the fitness cache, ``tell`` the
engine, let the island migration (if any) swap programs, let the curriculum (if the world
has one) change the settings of the next generation, then write the log line, the best
program and the checkpoint.
"""

from __future__ import annotations

import dataclasses
import statistics
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from snakebot.common import runfolder
from snakebot.common.config import Config
from snakebot.common.genotype import Genotype
from snakebot.common.provenance import software_versions
from snakebot.common.result import EvalResult
from snakebot.master import checkpoint, engine
from snakebot.master.cache import BatchEvaluation, FitnessCache
from snakebot.master.curriculum import curriculum_for
from snakebot.master.evaluators import EvaluationStopped, Evaluator
from snakebot.master.islands.migration import IslandMigration
from snakebot.master.pool import choose_seeds, read_pool
from snakebot.master.prefixes import first_stage, save_snapshot
from snakebot.master.rundir import AT_TARGET_FILE, SEEDS_FILE, RunDirectory
from snakebot.master.search import Search, search_of
from snakebot.master.staging import (
    Stage,
    carried,
    enter,
    stage_params,
    stages_of,
)


@dataclasses.dataclass(frozen=True)
class RunOutcome:
    """How a run ended.

    Attributes:
        generations: Generations evaluated.
        stop_reason: ``target``, ``budget``, ``interrupted`` or ``no workers``.
        best: The best-of-run individual.
        best_result: Its evaluation result.
        records: The log records, one per generation.
        stop_message: Why a run stopped early, for people ("" otherwise).
    """

    generations: int
    stop_reason: str
    best: engine.Individual[Any] | None
    best_result: EvalResult | None
    records: tuple[dict[str, Any], ...]
    stop_message: str = ""


def generation_record(generation: int, population: Sequence[Any],
                      results: Sequence[EvalResult], state: engine.SearchState[Any],
                      simulated: int, hits: int, wall: float, search: Search) -> dict[str, Any]:
    """The ``log.jsonl`` line of one generation (the problem adds its own columns)."""
    ok = [r.fitness for r in results if r.ok]
    best_index = max(range(len(results)), key=lambda i: (results[i].ok, results[i].fitness))
    best = results[best_index]
    return {
        "generation": generation,
        "best": best.fitness if best.ok else None,
        "mean": statistics.fmean(ok) if ok else None,
        "median": statistics.median(ok) if ok else None,
        "best_so_far": state.best.fitness if state.best else None,
        "best_heading_deg": best.heading_deg if best.ok else None,
        "best_displacement_m": best.displacement_m if best.ok else None,
        **search.record(population, results, best_index),
        "distinct": len(set(population)),
        "evaluations": simulated,
        "cache_hits": hits,
        "failures": sum(1 for r in results if not r.ok),
        "wall_s": round(wall, 4),
        "evals_per_s": round(simulated / wall, 3) if wall > 0 else None,
    }


def _seeds(config: Config, run_dir: RunDirectory | None) -> list[Genotype]:
    """The seeds of a new run: ``seeds.xml`` of its directory if it has one (a restart of
    a run killed before its first generation), else the ``[seeding]`` pool's best, which
    are then written to ``seeds.xml`` so that the run can be restarted the same way."""
    if not config.seeding.active:
        return []
    if run_dir is not None and (run_dir.path / SEEDS_FILE).exists():
        return [s.genotype for s in read_pool([run_dir.path / SEEDS_FILE], config.seeding,
                                              config.genotype)]
    chosen = choose_seeds(config.seeding, config.genotype)
    if run_dir is not None:
        run_dir.write_seeds(chosen)
    return [s.genotype for s in chosen]


def evolve(config: Config, evaluator: Evaluator, run_dir: RunDirectory | None = None,
           progress: Callable[[dict[str, Any]], None] | None = None,
           should_stop: Callable[[], bool] = lambda: False,
           migration: IslandMigration | None = None,
           resume: checkpoint.Checkpoint | None = None,
           on_batch_start: Callable[[int], None] | None = None) -> RunOutcome:
    """Run the GP (stage by stage) until the generation budget, a target or a stop request.

    Args:
        config: The resolved configuration (``gp``, ``sim``, ``seeding``, ``stages`` and
            ``run.seed`` are used).
        evaluator: Evaluates batches of genotype documents.
        run_dir: Where to write the run's files (``None`` writes nothing).
        progress: Called with each generation's log record.
        should_stop: Polled after each generation; ``True`` ends the run there.
        migration: This island's migration, for island runs (emigrants out every
            ``islands.interval`` generations, immigrants in as they arrive).
        resume: A checkpoint to continue from (its run directory's log is cut to match).
        on_batch_start: Called with the number of simulations each generation will run,
            before they run (progress displays; see also the evaluator's ``on_result``).

    Returns:
        How the run ended.

    Raises:
        PoolError: When the seed pool cannot be read.
        FileWriteError: When a file of the run cannot be written.
    """
    run = Evolution(config, evaluator, run_dir, migration, resume, on_batch_start)
    return run.run(progress, should_stop)


class Evolution:
    """One run of the GP, from its start (or its checkpoint) to its end, one generation at
    a time: what :func:`evolve` drives, and what the command line, the API and campaigns
    drive through it.

    Args:
        config: The resolved configuration.
        evaluator: Evaluates batches of genotype documents.
        run_dir: Where to write the run's files (``None`` writes nothing).
        migration: This island's migration, for island runs.
        resume: A checkpoint to continue from.
        on_batch_start: Called with the number of simulations of each generation.

    Attributes:
        records: The log records so far (a resumed run's logged ones first).
        stop_reason: How the run ended so far (``budget`` unless something else happened).
        stop_message: Why a run stopped early, for people.
    """

    def __init__(self, config: Config, evaluator: Evaluator,
                 run_dir: RunDirectory | None = None,
                 migration: IslandMigration | None = None,
                 resume: checkpoint.Checkpoint | None = None,
                 on_batch_start: Callable[[int], None] | None = None) -> None:
        self.config, self.run_dir, self.migration = config, run_dir, migration
        self.evaluator = evaluator
        self._engine_counts: dict[str, int] = {}  # a warp run's counts at the last record
        self.search = search = search_of(config)
        self.problem = search.problem
        if run_dir is not None and run_dir.problem is not self.problem:
            raise ValueError(f"the run directory {run_dir.path} is for problem "
                             f"{run_dir.problem.name}, the config evolves {self.problem.name}")
        self.stages = (stages_of(config) if search.seeded
                       else stages_of(dataclasses.replace(config, stages=()),
                                      search.params(config).generations))
        if resume is None:
            self.index, self.start = 0, 0
            self.rng, cache = np.random.default_rng(config.run.seed), FitnessCache()
            seeds = _seeds(config, run_dir) if search.seeded else []
            self.state = search.init(search.params(self.stages[0].config), seeds,
                                     config.seeding.method)
        else:
            self.rng, self.state, cache = resume.generator(), resume.state, resume.cache
            self.index, self.start = resume.stage, resume.stage_start
        self.cache = cache
        self.batch = BatchEvaluation(evaluator, cache, self.problem.settings(self.stage.config))
        self.batch.on_start = on_batch_start
        self.curriculum = curriculum_for(self.batch.settings)
        self.records: list[dict[str, Any]] = []
        self.checkpoints = None if run_dir is None else checkpoint.CheckpointWriter(run_dir.path)
        if run_dir is not None:
            self._open_files(run_dir, resume is not None)
        self.target = search.params(self.stage.config).target_fitness
        self.best_result = (self.batch.recall(self.problem.serialise(self.state.best.genotype))
                            if self.state.best else None)
        self.stop_reason, self.stop_message = "budget", ""
        self.stage_bests: dict[int, Any] = ({} if resume is None
                                            else dict(resume.stage_summaries))
        self.reached_at = next((r["generation"] for r in self.records
                                if r.get("stage_index", 0) == self.index
                                and r["best"] is not None and r["best"] >= self.target), None)

    @property
    def stage(self) -> Stage:
        """The stage the run is in."""
        return self.stages[self.index]

    @property
    def last_stage(self) -> bool:
        """Whether the run is in its last stage."""
        return self.index + 1 == len(self.stages)

    def _open_files(self, run_dir: RunDirectory, resumed: bool) -> None:
        """A new run writes its config; a resumed one cuts its log back to its checkpoint
        and puts the curriculum's settings where the logged generations left them."""
        if not resumed:
            run_dir.write_config(self.config)
            return
        self.records = run_dir.keep_log(self.state.generation)
        if self.curriculum is not None:
            self.batch.settings = self.curriculum.restore(self.batch.settings, [
                r for r in self.records if r.get("stage_index", 0) == self.index])

    def run(self, progress: Callable[[dict[str, Any]], None] | None = None,
            should_stop: Callable[[], bool] = lambda: False) -> RunOutcome:
        """Generations until the budget, the target or a stop; then the final files."""
        while True:
            params = stage_params(self.search.params(self.stage.config), self.stage, self.start)
            if self.search.done(self.state, params) and self.state.parents:
                if self.last_stage:
                    break
                self._save_snapshot()
                if should_stop():
                    self.stop_reason = "interrupted"
                    break
                self.next_stage()
                continue
            if self.state.generation >= params.generations:  # a resumed run's budget was spent
                break
            record = self.generation(params)
            if record is None:
                break
            if progress is not None:
                progress(record)
            if params.stop_at_target and self.reached_at is not None and self.last_stage:
                self.stop_reason = "target"
            elif should_stop() and not self.search.done(self.state, params):
                self.stop_reason = "interrupted"
                break
        return self.finish()

    def next_stage(self) -> None:
        """Leave a stage for the next: the programs the next stage starts from, its
        settings and target."""
        run_dir, state = self.run_dir, self.state
        self.index, self.start = self.index + 1, state.generation
        if run_dir is not None:  # the programs it starts from, as the last stage saw them
            starters = carried(state, self.stage)
            run_dir.write_population(
                starters, state.generation - 1, runfolder.stage_seeds_file(self.index),
                [self.batch.recall(self.problem.serialise(s.genotype)) for s in starters])
        self.state = enter(state, self.stage)
        self.batch.settings = self.problem.settings(self.stage.config)
        self.curriculum, self.reached_at = curriculum_for(self.batch.settings), None
        self.target = self.search.params(self.stage.config).target_fitness
        self.best_result = None

    def _save_snapshot(self) -> None:
        """At the end of the first stage: what runs with a longer first stage go on from."""
        if (self.run_dir is not None and self.index == 0
                and first_stage(self.config) is not None):
            save_snapshot(self.run_dir.path)

    def generation(self, params: Any) -> dict[str, Any] | None:
        """Ask, evaluate, tell, migrate; the generation's record, written with the best
        program and the checkpoint (``None``: the evaluation stopped, nothing recorded)."""
        search, problem, batch = self.search, self.problem, self.batch
        started = time.monotonic()
        batch.settings = search.adjust(batch.settings, self.state)  # the hexapod's phase
        population = search.ask(self.state, params, self.rng)
        try:
            results, simulated, hits = batch([problem.serialise(g) for g in population])
        except EvaluationStopped as exc:  # the checkpoint of the last whole generation stays
            self.stop_reason, self.stop_message = exc.reason, str(exc)
            return None
        except KeyboardInterrupt:  # a second signal: stop now, the files written
            self.stop_reason, self.stop_message = "interrupted", "stopped during a generation"
            return None
        generation, phase_before = self.state.generation, self.state.phase
        self.state = search.tell(self.state, params, population,
                                 [r.fitness if r.ok else None for r in results])
        counts: dict[str, int] = {}
        if self.migration is not None:
            self.state, counts = self.migration.step(
                self.state, params, generation, self.rng, batch, recall=batch.recall,
                sim_digest=batch.settings.digest)
        record = generation_record(generation, population, results, self.state, simulated,
                                   hits, time.monotonic() - started, search)
        if self.stage.spec is not None:
            record.update(stage=self.stage.name, stage_index=self.index)
        record.update(counts)
        if self.config.run.engine == "warp":
            record.update(self._engine_columns())
        self._follow_best(phase_before)
        if self.curriculum is not None:
            batch.settings, fields = self.curriculum.advance(batch.settings, results)
            record.update(fields)
        if search.reached_target(self.state, params) and self.reached_at is None:
            self.reached_at = generation
            self._write_at_target()
        if self.stage.spec is not None:
            self.stage_bests[self.index] = self._stage_summary()
        self.records.append(record)
        self._write_generation(record)
        return record

    def _engine_columns(self) -> dict[str, int]:
        """A warp run's log columns of the generation: results from warp workers, jobs
        they refused (sent on to CPU workers), would-be bests refereed on the CPU engine
        and warp results the referee corrected."""
        counts = getattr(self.evaluator, "engine_counts", None)
        now: dict[str, int] = counts() if counts is not None else {}
        columns = {name: value - self._engine_counts.get(name, 0) for name, value in now.items()}
        self._engine_counts = now
        return columns

    def _follow_best(self, phase_before: int) -> None:
        """The best's result, looked up before a curriculum changes the settings."""
        if self.state.best is not None:
            self.best_result = (self.batch.recall(self.problem.serialise(
                self.state.best.genotype)) or self.best_result)
        elif self.state.phase != phase_before:
            self.best_result = None  # a new phase of the engine: its best starts again

    def _write_at_target(self) -> None:
        """``at-target.xml``: the papers' stop, in the last stage."""
        if self.run_dir is not None and self.state.best is not None and self.last_stage:
            self.run_dir.write_best(self.state.best, self.best_result, AT_TARGET_FILE)

    def _write_generation(self, record: dict[str, Any]) -> None:
        """The log line, the best program and the checkpoint of a generation."""
        if self.run_dir is None or self.checkpoints is None:
            return
        self.run_dir.append_log(record)
        if self.state.best is not None:
            self.run_dir.write_best(self.state.best, self.best_result)
        self.checkpoints.save(self.state, self.rng, self.cache, self.index, self.start,
                              self.problem.name, self.stage_bests)

    def _best_block(self) -> dict[str, Any] | None:
        """The best individual's block of a summary (``None`` before there is one)."""
        best = self.state.best
        if self.best_result is None or best is None:
            return None
        return {"generation": best.generation, "nodes": self.problem.size(best.genotype),
                **self.best_result.summary()}

    def _stage_summary(self) -> dict[str, Any]:
        """The current stage's line of ``summary.json``: its generations, best, target."""
        return {"name": self.stage.name, "first_generation": self.start,
                "last_generation": self.state.generation - 1,
                "target_fitness": self.search.params(self.stage.config).target_fitness,
                "target_reached_generation": self.reached_at, "best": self._best_block()}

    def summary(self) -> dict[str, Any]:
        """The run's ``summary.json``: how it ended, its best, its counts and software."""
        records, curriculum = self.records, self.curriculum
        stage_records = [r for r in records if r.get("stage_index", 0) == self.index]
        return {
            "generations": self.state.generation, "stop_reason": self.stop_reason,
            **({"stop_message": self.stop_message} if self.stop_message else {}),
            "problem": self.problem.name,
            "seed": self.config.run.seed, "target_fitness": self.target,
            "target_reached_generation": self.reached_at,
            "best": self._best_block(),
            "evaluations": sum(r["evaluations"] for r in records),
            "cache_hits": sum(r["cache_hits"] for r in records),
            "failures": sum(r["failures"] for r in records),
            "wall_s": round(sum(r["wall_s"] for r in records), 3),
            "versions": software_versions(),
            **({"stages": [self.stage_bests[i] for i in sorted(self.stage_bests)]}
               if self.stage_bests else {}),
            **(curriculum.summarise(stage_records) if curriculum is not None else {}),
        }

    def finish(self) -> RunOutcome:
        """Write the final population (with each program's gait) and the summary."""
        if self.run_dir is not None:
            self.run_dir.write_population(self.state.parents, self.state.generation - 1,
                                          results=[self.batch.recall(self.problem.serialise(
                                              p.genotype)) for p in self.state.parents])
            self.run_dir.write_summary(self.summary())
        return RunOutcome(generations=self.state.generation, stop_reason=self.stop_reason,
                          stop_message=self.stop_message, best=self.state.best,
                          best_result=self.best_result, records=tuple(self.records))
