"""The hexapod's genetic algorithm: a pure ask/tell core, staged like the paper's.

The same state as the GP engine (:class:`snakebot.master.engine.SearchState`: the generation
count, the last evaluated population, the best) with its ``phase``: 1 while the leg
oscillator evolves (Table 1 scores), 2 once it walks (Table 2). Every random choice comes
from the run's one generator, inside :func:`ask`.

- Generation 0: ``ga.population`` random 65-bit strings.
- Later generations: the ``ga.elites`` best unchanged, then children of binary tournaments:
  a one-point crossover of two winners with probability ``ga.crossover_rate``, else a copy
  of one; every bit of every child then flips with probability ``ga.mutation_rate``.
- Phase 2 begins when at least ``ga.oscillator_share`` of an evaluated phase-1 population
  scores ``ga.oscillator_score`` or more ("once at least half of the population begins to
  achieve scores near 60"): the parents' coupling weights A-D are set to 0 before the first
  walking generation is bred from them (as the paper does), and the run's best restarts,
  walking fitness not being comparable with oscillator scores.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from snakebot.common.cpg import GENOME_BITS, CpgGenotype, with_zero_coupling
from snakebot.common.hexapod_config import GAConfig
from snakebot.master.engine import Individual, SearchState, evaluated
from snakebot.master.selection import WORST, elite_indices, tournament

OSCILLATOR, WALKING = 1, 2


def score(fitness: float | None) -> float:
    """What selection compares: the fitness, or -inf for a failed evaluation."""
    return WORST if fitness is None else float(fitness)


def init(ga: GAConfig) -> SearchState[CpgGenotype]:
    """The state of a new run, in the oscillator phase."""
    del ga
    return SearchState(phase=OSCILLATOR)


def _random(rng: np.random.Generator) -> CpgGenotype:
    return CpgGenotype(tuple(int(b) for b in rng.integers(0, 2, GENOME_BITS)))


def _mutated(rng: np.random.Generator, bits: tuple[int, ...], rate: float) -> CpgGenotype:
    flips = rng.random(len(bits)) < rate
    return CpgGenotype(tuple(b ^ int(f) for b, f in zip(bits, flips, strict=True)))


def ask(state: SearchState[CpgGenotype], ga: GAConfig,
        rng: np.random.Generator) -> list[CpgGenotype]:
    """The next population to evaluate (see the module docstring)."""
    if not state.parents:
        return [_random(rng) for _ in range(ga.population)]
    parents = state.parents
    scores = [p.score for p in parents]
    children = [parents[i].genotype for i in elite_indices(scores, ga.elites)]
    while len(children) < ga.population:
        mother = parents[tournament(rng, scores, ga.tournament_size)].genotype.bits
        if rng.random() < ga.crossover_rate:
            father = parents[tournament(rng, scores, ga.tournament_size)].genotype.bits
            cut = int(rng.integers(1, GENOME_BITS))
            bits = mother[:cut] + father[cut:]
        else:
            bits = mother
        children.append(_mutated(rng, bits, ga.mutation_rate))
    return children


def tell(state: SearchState[CpgGenotype], ga: GAConfig, population: Sequence[CpgGenotype],
         fitness: Sequence[float | None]) -> SearchState[CpgGenotype]:
    """Record the evaluated population; enter the walking phase when the oscillator is ready.

    Raises:
        ValueError: When the lengths differ.
    """
    if len(population) != len(fitness):
        raise ValueError(f"{len(population)} genotypes but {len(fitness)} fitness values")
    new = evaluated(state, population, fitness, lambda value, genotype: score(value))
    individuals = new.parents
    if state.phase == OSCILLATOR and _oscillator_ready(individuals, ga):
        # Their oscillator scores still rank them for the first walking generation, but
        # are no walking fitness (fitness None), so no target is reached by them.
        zeroed = tuple(dataclasses.replace(i, genotype=with_zero_coupling(i.genotype),
                                           fitness=None) for i in individuals)
        new = SearchState(generation=new.generation, parents=zeroed, best=None, phase=WALKING)
    return new


def _oscillator_ready(individuals: Sequence[Individual[CpgGenotype]], ga: GAConfig) -> bool:
    ready = sum(1 for i in individuals if (i.fitness or 0.0) >= ga.oscillator_score)
    return ready >= ga.oscillator_share * len(individuals)


def reached_target(state: SearchState[CpgGenotype], ga: GAConfig) -> bool:
    """Whether a walker of the last generation reached the target fitness."""
    return state.phase == WALKING and any(
        p.fitness is not None and p.fitness >= ga.target_fitness for p in state.parents)


def done(state: SearchState[CpgGenotype], ga: GAConfig) -> bool:
    """Budget spent, or target reached (when the run stops at targets)."""
    return state.generation >= ga.generations or (ga.stop_at_target
                                                  and reached_target(state, ga))
