"""Verification and the referee as a wrapper around any evaluator.

:class:`VerifyingEvaluator` checks the results of the evaluator it wraps, the same way
whatever that is (the master's own process, a local pool, Zenoh workers):

- with a :class:`~snakebot.master.verification.VerifyPolicy`, the chosen results are
  evaluated again on another worker, a dispute settled by a third, a worker outvoted 2 to
  1 quarantined and its results of the batch redone (``master/verification.py`` decides);
- with a referee (the master's own trial, the one evaluation a run trusts), every result
  that would raise the best fitness seen under its settings is accepted only once the
  referee agrees; one that does not is replaced by the referee's, its worker quarantined
  and that worker's other results of the batch redone, until a candidate holds; a result
  of a worker on an approximate engine (MuJoCo Warp: the wrapped evaluator's
  ``approximate(worker)`` says) is corrected instead, replaced by the referee's and counted
  (``corrected``), its worker kept, so that a run's best is always the CPU engine's fitness.

The wrapped evaluator says who gave each result (:class:`Attributing`); an evaluator
with one worker (the master's own process) or anonymous ones (a pool) names them all
alike, so a second opinion cannot come from elsewhere there and the checks on a second
worker find nothing to dispute; the referee applies to all.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, Protocol

from snakebot.common.result import EvalResult
from snakebot.common.settings import Settings
from snakebot.master.evaluators import ResultHook
from snakebot.master.verification import VerifyPolicy, agree, settle, to_check

Referee = Callable[[str, Any], EvalResult]


class Attributing(Protocol):
    """An evaluator that says which worker gave each result.

    Attributes:
        on_result: Optional ``(job index, result, worker)`` hook.
    """

    on_result: ResultHook | None

    def evaluate_attributed(self, documents: Sequence[str], settings: Settings | None = None,
                            avoid: list[set[str]] | None = None
                            ) -> tuple[list[EvalResult], list[str]]:
        """Results in order and the worker that gave each (``""``: a failure), each job
        kept off the workers of its ``avoid`` set where others can take it."""
        ...

    def quarantine(self, worker: str, reason: str) -> None:
        """Give ``worker`` no more work, and say why."""
        ...

    def close(self) -> None:
        """Release processes and connections."""
        ...


class VerificationStats:
    """Counters of the checks (an evaluator's own ``stats`` receives them where it has
    these fields, the dispatcher's ``DispatchStats``).

    Attributes:
        verified: Results checked on a second worker.
        disputes: Checks where the two workers disagreed.
        refereed: Would-be new bests checked by the referee.
        refuted: Of those, the results the referee did not confirm.
        corrected: Of those, an approximate engine's results replaced by the referee's.
    """

    def __init__(self) -> None:
        self.verified = self.disputes = self.refereed = self.refuted = self.corrected = 0


class VerifyingEvaluator:
    """Checks the results of ``inner`` (see the module docstring); every other attribute
    is the wrapped evaluator's (its live workers, its session, its cancel...).

    Args:
        inner: The evaluator whose results are checked.
        settings: The settings it evaluates under when a batch names none.
        policy: Which results to check on a second worker.
        referee: The trusted evaluation of one document under given settings, or ``None``.
        notify: Receives notable events as text.
    """

    def __init__(self, inner: Attributing, settings: Settings,
                 policy: VerifyPolicy = VerifyPolicy(), referee: Referee | None = None,
                 notify: Callable[[str], None] = lambda line: None) -> None:
        self.inner, self._settings = inner, settings
        self._policy, self._referee, self._notify = policy, referee, notify
        self._confirmed: dict[str, float] = {}  # settings key -> best fitness confirmed
        own = getattr(inner, "stats", None)
        self.stats = own if own is not None and hasattr(own, "refereed") \
            else VerificationStats()

    def __getattr__(self, name: str) -> Any:
        return getattr(self.__dict__["inner"], name)

    @property
    def on_result(self) -> ResultHook | None:
        """The wrapped evaluator's per-result hook."""
        return self.inner.on_result

    @on_result.setter
    def on_result(self, hook: ResultHook | None) -> None:
        self.inner.on_result = hook

    def evaluate(self, documents: Sequence[str],
                 settings: Settings | None = None) -> list[EvalResult]:
        """Results in input order, checked."""
        settings = settings or self._settings
        results, workers = self.inner.evaluate_attributed(documents, settings)
        if self._policy.active:
            results = self._verified(documents, settings, results, workers)
        if self._referee is not None:
            results = self._refereed(documents, settings, results, workers)
        return results

    def _again(self, documents: Sequence[str], settings: Settings,
               avoid: list[set[str]]) -> tuple[list[EvalResult], list[str]]:
        """Jobs evaluated again away from some workers, with no per-result hook (a
        progress display counts a generation's first results only)."""
        hook, self.inner.on_result = self.inner.on_result, None
        try:
            return self.inner.evaluate_attributed(documents, settings, avoid)
        finally:
            self.inner.on_result = hook

    def _refereed(self, documents: Sequence[str], settings: Settings,
                  results: list[EvalResult], workers: list[str]) -> list[EvalResult]:
        """Confirm every would-be new best with the referee, best first, until one holds."""
        referee = self._referee
        if referee is None or not results:
            return results
        key = settings.key
        results, workers = list(results), list(workers)
        best = self._confirmed.get(key, -math.inf)
        while True:
            candidates = [i for i, r in enumerate(results)
                          if workers[i] and r.ok and r.fitness > best]
            if not candidates:
                return results
            i = max(candidates, key=lambda j: results[j].fitness)
            trusted = referee(documents[i], settings)
            self.stats.refereed += 1
            if agree(results[i], trusted, self._policy.tolerance):
                self._confirmed[key] = results[i].fitness
                return results
            culprit = workers[i]
            approximate = getattr(self.inner, "approximate", None)
            if approximate is not None and approximate(culprit):
                self.stats.corrected += 1  # close, not equal: the CPU's fitness stands
                results[i], workers[i] = trusted, ""
                if trusted.ok and trusted.fitness > best:
                    best = self._confirmed[key] = trusted.fitness
                continue
            self.stats.refuted += 1
            self.inner.quarantine(culprit, f"its fitness {results[i].fitness:.6g} for a new "
                                           f"best is not what the master's own trial gives "
                                           f"({trusted.fitness:.6g}); its results of this "
                                           f"batch are redone")
            results[i], workers[i] = trusted, ""
            redo = [j for j, worker in enumerate(workers) if worker == culprit]
            if redo:
                again, others = self._again([documents[j] for j in redo], settings,
                                            [{culprit} for _ in redo])
                for j, result, worker in zip(redo, again, others, strict=True):
                    results[j], workers[j] = result, worker

    def _verified(self, documents: Sequence[str], settings: Settings,
                  results: list[EvalResult], workers: list[str]) -> list[EvalResult]:
        """Check the chosen results on a second worker; settle disputes by a third."""
        policy = self._policy
        chosen = to_check(documents, results, workers, policy)
        if not chosen:
            return results
        self.stats.verified += len(chosen)
        second, second_workers = self._again(
            [documents[i] for i in chosen], settings, [{workers[i]} for i in chosen])
        disputed = [(i, second[k], second_workers[k]) for k, i in enumerate(chosen)
                    if second_workers[k] and second_workers[k] != workers[i]
                    and not agree(results[i], second[k], policy.tolerance)]
        if not disputed:
            return results
        self.stats.disputes += len(disputed)
        third, third_workers = self._again(
            [documents[i] for i, _, _ in disputed], settings,
            [{workers[i], other} for i, _, other in disputed])
        results = list(results)
        culprits: set[str] = set()
        for k, (i, result, other) in enumerate(disputed):
            independent = third_workers[k] not in ("", workers[i], other)
            verdict = settle(results[i], workers[i], result, other,
                             third[k] if independent else None, policy.tolerance)
            results[i] = verdict.result
            if verdict.culprit:
                culprits.add(verdict.culprit)
            else:
                self._notify(f"workers {workers[i]} and {other} disagree on a result and no "
                             f"third worker could settle it: the worse result is kept")
        for culprit in culprits:
            self.inner.quarantine(culprit, "its result was outvoted 2 to 1 by other workers")
        redo = [i for i, worker in enumerate(workers) if worker in culprits]
        if redo:
            again, _ = self._again([documents[i] for i in redo], settings,
                                   [set(culprits) for _ in redo])
            for i, result in zip(redo, again, strict=True):
                results[i] = result
        return results

    def close(self) -> None:
        """Close the wrapped evaluator."""
        self.inner.close()

    def __enter__(self) -> VerifyingEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
