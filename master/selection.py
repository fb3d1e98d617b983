"""Selection scores, tournaments and elites."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from snakebot.common.genotype import Genotype, size
from snakebot.common.gp_config import GPConfig

WORST = -math.inf


def selection_score(fitness: float | None, genotype: Genotype, gp: GPConfig) -> float:
    """The value selection compares: raw fitness, less parsimony pressure if configured.

    Args:
        fitness: Raw fitness, or ``None`` for a failed evaluation (scores worst).
        genotype: The individual (its node count for parsimony).
        gp: The bloat-control setting.

    Returns:
        ``fitness - coefficient x nodes`` with parsimony, ``fitness`` without; ``-inf``
        for a failure.
    """
    if fitness is None or not math.isfinite(fitness):
        return WORST
    if gp.bloat_control == "parsimony":
        return fitness - gp.parsimony_coefficient * size(genotype)
    return fitness


def tournament(rng: np.random.Generator, scores: Sequence[float], size_: int) -> int:
    """Index of the winner of a tournament of ``size_`` contestants drawn with replacement.

    Ties go to the contestant drawn first.
    """
    contestants = rng.integers(len(scores), size=size_)
    best = int(contestants[0])
    for index in contestants[1:]:
        if scores[int(index)] > scores[best]:
            best = int(index)
    return best


def elite_indices(scores: Sequence[float], count: int) -> list[int]:
    """Indices of the ``count`` best scores, best first (stable: earlier index wins ties)."""
    order = sorted(range(len(scores)), key=lambda i: (-scores[i], i))
    return order[:count]
