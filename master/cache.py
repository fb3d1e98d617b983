"""Fitness cache: a genotype simulated once per simulation setting, whatever its count.

:class:`FitnessCache` holds results by canonical genotype XML and ``sim_key``;
:class:`BatchEvaluation` evaluates a generation through it, so that elites, copies and
duplicates are simulated once.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from snakebot.common.result import EvalResult, Status
from snakebot.common.settings import Settings
from snakebot.master.evaluators import Evaluator

# Outcomes that the same genotype and settings always reproduce; timeouts and errors are
# transient (a slow machine, a lost worker) and are evaluated again next time.
CACHEABLE = frozenset({Status.OK, Status.INVALID_GENOTYPE, Status.UNSTABLE})


class FitnessCache:
    """Results keyed by canonical genotype XML and ``sim_key``.

    Attributes:
        hits: Lookups answered from the cache since creation.
        misses: Lookups that were not.
    """

    def __init__(self) -> None:
        self._results: dict[tuple[str, str], EvalResult] = {}
        self._journal: list[tuple[str, str, EvalResult]] = []
        self.hits = 0
        self.misses = 0

    def __len__(self) -> int:
        return len(self._results)

    def get(self, xml: str, sim_key: str) -> EvalResult | None:
        """The cached result of ``xml`` under ``sim_key``, counting the hit or miss."""
        result = self._results.get((xml, sim_key))
        if result is None:
            self.misses += 1
        else:
            self.hits += 1
        return result

    def items(self) -> Iterable[tuple[tuple[str, str], EvalResult]]:
        """``((xml, sim_key), result)`` pairs held."""
        return self._results.items()

    def journal(self, start: int = 0) -> Sequence[tuple[str, str, EvalResult]]:
        """Every ``(xml, sim_key, result)`` remembered, in order, from the ``start``-th on:
        replaying them into an empty cache rebuilds this one (checkpoints append only what
        is new since their last save)."""
        return self._journal[start:]

    @property
    def journal_length(self) -> int:
        """How many results have been remembered (overwrites included)."""
        return len(self._journal)

    def peek(self, xml: str, sim_key: str) -> EvalResult | None:
        """The cached result without counting a lookup."""
        return self._results.get((xml, sim_key))

    def put(self, xml: str, sim_key: str, result: EvalResult) -> None:
        """Remember a result if it is deterministic (see ``CACHEABLE``)."""
        if result.status in CACHEABLE:
            self._results[(xml, sim_key)] = result
            self._journal.append((xml, sim_key, result))


class BatchEvaluation:
    """Evaluates one generation through the cache: duplicates and elites simulate once.

    Args:
        evaluator: Simulates what the cache does not hold.
        cache: The run's fitness cache.
        settings: The settings evaluations run under (a curriculum may change them).

    Attributes:
        settings: The settings evaluations run under.
        on_start: Optional hook called with the number of simulations a batch will run,
            before it runs them (progress displays).
    """

    def __init__(self, evaluator: Evaluator, cache: FitnessCache, settings: Settings) -> None:
        self._evaluator, self._cache = evaluator, cache
        self.settings = settings
        self.on_start: Callable[[int], None] | None = None

    def remember(self, document: str, result: EvalResult) -> None:
        """Put a result in the cache under the current settings."""
        self._cache.put(document, self.settings.key, result)

    def recall(self, document: str) -> EvalResult | None:
        """The cached result of a document under the current settings (not counted)."""
        return self._cache.peek(document, self.settings.key)

    def __call__(self, documents: Sequence[str]) -> tuple[list[EvalResult], int, int]:
        """Results in order, the number of simulations run and the number of cache hits."""
        sim_key = self.settings.key
        found: dict[str, EvalResult] = {}
        hits = 0
        for document in documents:
            if document in found:
                hits += 1  # a duplicate within this generation
                continue
            cached = self._cache.get(document, sim_key)
            if cached is not None:
                found[document] = cached
                hits += 1
        missing = [d for d in dict.fromkeys(documents) if d not in found]
        if self.on_start is not None:
            self.on_start(len(missing))
        results = self._evaluator.evaluate(missing, self.settings) if missing else []
        for document, result in zip(missing, results, strict=True):
            found[document] = result
            self._cache.put(document, sim_key, result)
        return [found[d] for d in documents], len(missing), hits
