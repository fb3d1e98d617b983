"""The benchmark's genotypes: the same 200 for every measurement.

The engine's fixed-seed initial population (ramped half-and-half, seed 2024) with the
hand-written gaits of ``examples/`` in place of its last members.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from snakebot.common.genotype import serialise
from snakebot.common.gp_config import GPConfig
from snakebot.master import engine

ROOT = Path(__file__).resolve().parent.parent
HAND_WRITTEN = ("sidewinder", "paper-fig4", "undulation", "caterpillar")


def benchmark_documents(count: int = 200, seed: int = 2024) -> list[str]:
    """``count`` genotype documents: random programs, then the hand-written gaits."""
    gp = GPConfig(population=max(count, 2))
    population = engine.ask(engine.init(gp), gp, np.random.default_rng(seed))
    documents = [serialise(g) for g in population[:count - len(HAND_WRITTEN)]]
    documents += [(ROOT / "examples" / f"{name}.xml").read_text() for name in HAND_WRITTEN]
    return documents[:count]
