"""Evaluators: turn a batch of genotype documents into results, in order.

The evolution loop talks only to the :class:`Evaluator` protocol. Two implementations live
here: in the master's own process (for tests and debugging) and a local pool of worker
processes (spawn context). Failures are results, never exceptions: a worker process that
dies costs a retry, and a job that keeps failing comes back as a failed result.

The simulation (MuJoCo) is imported only when one of them is made: a master that evaluates
over Zenoh never loads it.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
from collections.abc import Callable, Sequence
from concurrent.futures.process import BrokenProcessPool
from typing import Protocol

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.result import EvalResult, Status
from snakebot.common.settings import Settings
from snakebot.problems.base import Problem

ResultHook = Callable[[int, EvalResult, str], None]


class EvaluationStopped(Exception):
    """A batch given up before its end (a stop request while no worker could work, or no
    worker for ``run.no_worker_timeout_s``); the run ends after its last whole generation.

    Attributes:
        reason: The run's stop reason (``interrupted``, ``no workers``).
    """

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


class Evaluator(Protocol):
    """Evaluates batches of genotype documents of one problem under its settings.

    Attributes:
        on_result: Optional ``(job index, result, worker)`` hook, called on the evaluating
            thread as each result arrives (progress displays, tests).
    """

    on_result: ResultHook | None

    def evaluate(self, documents: Sequence[str],
                 settings: Settings | None = None) -> list[EvalResult]:
        """One result per document, in the same order, under ``settings`` (default: the
        evaluator's own)."""
        ...

    def close(self) -> None:
        """Release processes and connections."""
        ...


class InProcessEvaluator:
    """Evaluates in the calling process, one genotype after another."""

    WORKER = "in-process"

    def __init__(self, problem: Problem, settings: Settings,
                 limits: GenotypeLimits = GenotypeLimits(),
                 wall_limit_s: float | None = None) -> None:
        from snakebot.master import pool_process
        from snakebot.worker.side import WorkerModels, evaluate_document

        self._problem, self._settings = problem, settings
        self._limits, self._wall_limit_s = limits, wall_limit_s
        self._models = WorkerModels()
        self._evaluate_document, self._without_path = (evaluate_document,
                                                       pool_process.without_path)
        self.on_result: ResultHook | None = None

    def evaluate(self, documents: Sequence[str],
                 settings: Settings | None = None) -> list[EvalResult]:
        """Evaluate every document (paths dropped: the GP needs only the numbers)."""
        results = []
        for index, document in enumerate(documents):
            results.append(self._without_path(self._evaluate_document(
                document, self._problem, settings or self._settings, self._models,
                self._limits, self._wall_limit_s)))
            if self.on_result is not None:
                self.on_result(index, results[-1], self.WORKER)
        return results

    def evaluate_attributed(self, documents: Sequence[str], settings: Settings | None = None,
                            avoid: list[set[str]] | None = None
                            ) -> tuple[list[EvalResult], list[str]]:
        """:meth:`evaluate`, every result this process's (there is no other to avoid)."""
        return self.evaluate(documents, settings), [self.WORKER] * len(documents)

    def quarantine(self, worker: str, reason: str) -> None:
        """Nothing to quarantine: the results are this process's own."""

    def close(self) -> None:
        """Nothing to release."""

    def __enter__(self) -> InProcessEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class LocalPoolEvaluator:
    """Evaluates on ``workers`` local processes started with the spawn context.

    A process that dies mid-batch breaks the pool; the pool is restarted and the jobs that
    did not come back are resubmitted, up to ``retries`` times, then reported as ``error``.
    """

    WORKER = "pool"

    def __init__(self, problem: Problem, settings: Settings, workers: int,
                 limits: GenotypeLimits = GenotypeLimits(),
                 wall_limit_s: float | None = None, retries: int = 2) -> None:
        if workers < 1:
            raise ValueError("a local pool needs at least one worker")
        from snakebot.master import pool_process

        self._process = pool_process  # what the pool's processes run
        self._init_args = (problem.name, settings, limits, wall_limit_s)
        self._workers = workers
        self._retries = retries
        self._pool = self._start()
        self.on_result: ResultHook | None = None

    def _start(self) -> concurrent.futures.ProcessPoolExecutor:
        return concurrent.futures.ProcessPoolExecutor(
            max_workers=self._workers, mp_context=multiprocessing.get_context("spawn"),
            initializer=self._process.initialise, initargs=self._init_args)

    def evaluate(self, documents: Sequence[str],
                 settings: Settings | None = None) -> list[EvalResult]:
        """Evaluate every document on the pool; results in input order."""
        results: list[EvalResult | None] = [None] * len(documents)
        pending = list(range(len(documents)))
        for _attempt in range(self._retries + 1):
            if not pending:
                break
            pending = self._run_once(documents, pending, results, settings)
        for index in pending:
            results[index] = EvalResult.failure(
                Status.ERROR, f"worker process died {self._retries + 1} times on this genotype")
        return [r for r in results if r is not None]

    def _run_once(self, documents: Sequence[str], pending: list[int],
                  results: list[EvalResult | None], settings: Settings | None) -> list[int]:
        """Submit the pending jobs once; return those lost to a dead process."""
        lost: list[int] = []
        if settings is not None and settings.key == self._init_args[1].key:
            settings = None  # the processes hold these already (a model's files can be large)
        try:
            futures = {self._pool.submit(self._process.evaluate, documents[i], settings): i
                       for i in pending}
            for future in concurrent.futures.as_completed(futures):
                try:
                    result = future.result()
                except BrokenProcessPool:
                    lost.append(futures[future])
                    continue
                results[futures[future]] = result
                if self.on_result is not None:
                    self.on_result(futures[future], result, self.WORKER)
        except BrokenProcessPool:  # a process died between batches: nothing was submitted
            lost = [i for i in pending if results[i] is None]
        if lost:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = self._start()
        return sorted(lost)

    def evaluate_attributed(self, documents: Sequence[str], settings: Settings | None = None,
                            avoid: list[set[str]] | None = None
                            ) -> tuple[list[EvalResult], list[str]]:
        """:meth:`evaluate`, the results named for the pool (its processes are anonymous:
        none can be avoided)."""
        return self.evaluate(documents, settings), [self.WORKER] * len(documents)

    def quarantine(self, worker: str, reason: str) -> None:
        """Nothing to quarantine: the pool's processes are the master's own children."""

    def close(self) -> None:
        """Stop the worker processes."""
        self._pool.shutdown(wait=True, cancel_futures=True)

    def __enter__(self) -> LocalPoolEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
