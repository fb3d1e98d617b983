"""The GP engine as a pure ask/tell core over an explicit state and random generator.

::

    state = init(gp)
    while not done(state, gp):
        population = ask(state, gp, rng)        # genotypes to evaluate
        fitness = <evaluate them, any way>      # float, or None for a failed evaluation
        state = tell(state, gp, population, fitness)

The engine never knows how fitness is computed. Every random choice is drawn from ``rng``
inside :func:`ask`, so the same seed and config give the same run whatever evaluates it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Generic, TypeVar

import numpy as np

from snakebot.common.genotype import SENSOR_BOUNDS, Genotype, size
from snakebot.common.gp_config import GPConfig
from snakebot.master.operators import crossover, mutate
from snakebot.master.seeding import initial_population
from snakebot.master.selection import WORST, elite_indices, selection_score, tournament

G = TypeVar("G")  # a problem's genotype: the GP's Genotype, the GA's CpgGenotype


@dataclasses.dataclass(frozen=True)
class Individual(Generic[G]):
    """An evaluated genotype.

    Attributes:
        genotype: The program (of the problem's genotype type).
        fitness: Raw fitness, ``None`` when its evaluation failed.
        score: What selection compares (fitness with any parsimony pressure; -inf failed).
        generation: Generation in which it was evaluated.
    """

    genotype: G
    fitness: float | None
    score: float
    generation: int


@dataclasses.dataclass(frozen=True)
class SearchState(Generic[G]):
    """Where a run stands (the GP's, and of any engine over individuals of ``G``).

    Attributes:
        generation: Number of generations evaluated so far.
        parents: The last evaluated population (empty before the first ``tell`` of a run
            or of a stage).
        best: Best individual of the run (or of its current stage) by score, ``None``
            before the first ``tell``.
        seeds: The seeds of the next initial population (until it is drawn).
        seeding: How those seeds enter it: ``canonical`` or ``transposition``.
        phase: The phase of a staged engine (the hexapod's GA: 1 oscillator, 2 walking;
            0 for the GP, whose stages the evolution loop runs).
    """

    generation: int = 0
    parents: tuple[Individual[G], ...] = ()
    best: Individual[G] | None = None
    seeds: tuple[G, ...] = ()
    seeding: str = "canonical"
    phase: int = 0


def init(gp: GPConfig, seeds: Sequence[Genotype] = (),
         seeding: str = "canonical") -> SearchState[Genotype]:
    """The state of a new run (the first :func:`ask` draws the initial population).

    Args:
        gp: The GP's parameters (the seeds must not outnumber ``gp.population``).
        seeds: Seeds of the initial population (see :mod:`snakebot.master.seeding`).
        seeding: ``canonical`` or ``transposition``.

    Raises:
        ValueError: When there are more seeds than the population holds.
    """
    if len(seeds) > gp.population:
        raise ValueError(f"{len(seeds)} seeds for a population of {gp.population}")
    return SearchState(seeds=tuple(seeds), seeding=seeding)


def restart(state: SearchState[Genotype], seeds: Sequence[Genotype],
            seeding: str = "canonical") -> SearchState[Genotype]:
    """The state at the start of a new stage: the generation count goes on, the next
    population is drawn anew from ``seeds`` (the previous stage's best, or all of it)."""
    return SearchState(generation=state.generation, seeds=tuple(seeds), seeding=seeding)


def best_of(state: SearchState[Genotype], count: int) -> list[Individual[Genotype]]:
    """The ``count`` best individuals of the last population by score, failures excluded."""
    candidates = [p for p in state.parents if p.score > WORST]
    order = elite_indices([p.score for p in candidates], count)
    return [candidates[i] for i in order]


def ask(state: SearchState[Genotype], gp: GPConfig, rng: np.random.Generator) -> list[Genotype]:
    """The next population to evaluate.

    Generation 0 (of a run or of a stage) is ramped half-and-half or seeded (see
    :mod:`snakebot.master.seeding`); later generations are the elites, then children
    of binary tournaments. Under the default reading (``reproduction_means =
    "crossover"``) each draw is a crossover with probability ``reproduction_ratio`` (both
    children enter), else a copy of a winner; under ``"copy"`` (Koza's reproduction) the
    first ``round(reproduction_ratio x places)`` children are copies of winners and the
    rest crossover children. Each child is then mutated (:func:`mutated`); a child that
    duplicates one already chosen is mutated again (up to ``duplicate_retries`` times).

    Args:
        state: The current state.
        gp: Operator parameters.
        rng: The run's generator (advanced).

    Returns:
        ``gp.population`` genotypes, elites first.
    """
    if not state.parents:
        return initial_population(rng, gp, state.seeds, state.seeding)
    parents = state.parents
    scores = [p.score for p in parents]
    children = [parents[i].genotype for i in elite_indices(scores, gp.elites)]
    seen = set(children)
    copies = (round(gp.reproduction_ratio * (gp.population - len(children)))
              if gp.reproduction_means == "copy" else 0)
    while len(children) < gp.population:
        if copies:
            copies -= 1
            offspring = [parents[tournament(rng, scores, gp.tournament_size)].genotype]
        elif gp.reproduction_means == "copy" or rng.random() < gp.reproduction_ratio:
            mother = parents[tournament(rng, scores, gp.tournament_size)].genotype
            father = parents[tournament(rng, scores, gp.tournament_size)].genotype
            offspring = list(crossover(rng, mother, father, gp))
        else:
            offspring = [parents[tournament(rng, scores, gp.tournament_size)].genotype]
        for child in offspring:
            if len(children) == gp.population:
                break
            child = mutated(rng, child, gp)
            for _ in range(gp.duplicate_retries):
                if child not in seen:
                    break
                child = mutate(rng, child, gp)
            seen.add(child)
            children.append(child)
    return children


def mutated(rng: np.random.Generator, child: Genotype, gp: GPConfig) -> Genotype:
    """A new child after mutation: with ``mutation_per = "child"`` one subtree mutation
    with probability ``mutation_ratio``; with ``"node"`` Binomial(nodes, ``mutation_ratio``)
    single-point mutations one after another (a range-finder chromosome's three alleles
    count as nodes)."""
    if gp.mutation_per == "child":
        return mutate(rng, child, gp) if rng.random() < gp.mutation_ratio else child
    points = size(child) + (len(SENSOR_BOUNDS) if child.sensor is not None else 0)
    for _ in range(int(rng.binomial(points, gp.mutation_ratio))):
        child = mutate(rng, child, gp)
    return child


def tell(state: SearchState[Genotype], gp: GPConfig, population: Sequence[Genotype],
         fitness: Sequence[float | None]) -> SearchState[Genotype]:
    """Record the evaluated population and move to the next generation.

    Args:
        state: The state :func:`ask` was called with.
        gp: Gives the selection score (bloat control).
        population: What :func:`ask` returned, in the same order.
        fitness: Raw fitness of each, ``None`` for a failed evaluation (scored worst).

    Returns:
        The new state.

    Raises:
        ValueError: When the lengths differ.
    """
    if len(population) != len(fitness):
        raise ValueError(f"{len(population)} genotypes but {len(fitness)} fitness values")
    return evaluated(state, population, fitness,
                     lambda value, genotype: selection_score(value, genotype, gp))


def evaluated(state: SearchState[G], population: Sequence[G], fitness: Sequence[float | None],
              score: Callable[[float | None, G], float]) -> SearchState[G]:
    """The state after a generation's evaluation, for any engine over :class:`SearchState`: the
    population as the next parents, each with its ``score(fitness, genotype)``, the best kept
    (failed evaluations, scored ``WORST``, never become it), the phase unchanged."""
    individuals = tuple(
        Individual(genotype=g, fitness=f, score=score(f, g), generation=state.generation)
        for g, f in zip(population, fitness, strict=True))
    best = state.best
    for individual in individuals:
        if individual.score > WORST and (best is None or individual.score > best.score):
            best = individual
    return SearchState(generation=state.generation + 1, parents=individuals, best=best,
                   phase=state.phase)


def reached_target(state: SearchState[Genotype], gp: GPConfig) -> bool:
    """Whether an individual of the last generation reached the target raw fitness."""
    return any(p.fitness is not None and p.fitness >= gp.target_fitness for p in state.parents)


def done(state: SearchState[Genotype], gp: GPConfig) -> bool:
    """Whether the run should stop: budget spent or target reached."""
    return state.generation >= gp.generations or (gp.stop_at_target
                                                   and reached_target(state, gp))


def emigrants(state: SearchState[Genotype], gp: GPConfig, count: int, policy: str,
              rng: np.random.Generator) -> list[Individual[Genotype]]:
    """Individuals to send to other islands: the ``count`` best, or tournament winners.

    Failed individuals are never sent.

    Args:
        state: The current state (its last evaluated population).
        gp: Gives the tournament size.
        count: How many to send.
        policy: ``best`` or ``tournament``.
        rng: The run's generator (used by ``tournament`` only).

    Returns:
        Up to ``count`` individuals, best first for ``best``.
    """
    candidates = [p for p in state.parents if p.score > WORST]
    if not candidates:
        return []
    scores = [p.score for p in candidates]
    if policy == "best":
        return [candidates[i] for i in elite_indices(scores, count)]
    return [candidates[tournament(rng, scores, gp.tournament_size)]
            for _ in range(min(count, len(candidates)))]


def replace_worst(state: SearchState[Genotype], gp: GPConfig,
                  immigrants: Sequence[Individual[Genotype]]) -> SearchState[Genotype]:
    """The state with immigrants in place of the worst individuals, never the elites.

    Args:
        state: The current state.
        gp: Gives the number of elites.
        immigrants: Evaluated newcomers (scored under this island's settings).

    Returns:
        The new state; surplus immigrants (more than the non-elite places) are dropped.
    """
    parents = list(state.parents)
    scores = [p.score for p in parents]
    protected = set(elite_indices(scores, gp.elites))
    worst_first = sorted((i for i in range(len(parents)) if i not in protected),
                         key=lambda i: (scores[i], -i))
    best = state.best
    for slot, newcomer in zip(worst_first, immigrants, strict=False):
        parents[slot] = newcomer
        if newcomer.score > WORST and (best is None or newcomer.score > best.score):
            best = newcomer
    return dataclasses.replace(state, parents=tuple(parents), best=best)
