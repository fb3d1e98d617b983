"""The GP's parameters, the ``[gp]`` section: the papers' Table 1 and its readings
(docs/gp.md). The Snakebot and the ``mjcf`` problem evolve under it."""

from __future__ import annotations

import dataclasses
import math

from snakebot.common.settings import ConfigError, require


def _require(condition: bool, message: str) -> None:
    require(condition, message, ConfigError)


BLOAT_CONTROLS = ("none", "parsimony")
# The readings of the papers' Table 1 ratios (docs/gp.md, "Our reading of the papers'
# ratios"); each option's first value is today's reading.
REPRODUCTION_MEANS = ("crossover", "copy")
MUTATION_PER = ("child", "node")


@dataclasses.dataclass(frozen=True)
class GPConfig:
    """The genetic-programming engine (the papers' Table 1 as defaults).

    How the papers' ratios are read (see docs/gp.md): by default, after the elites, each
    child is a crossover of two binary-tournament winners with probability
    ``reproduction_ratio``, else (``selection_ratio``) a tournament winner copied unchanged;
    every child is then mutated with probability ``mutation_ratio``. ``reproduction_means``
    and ``mutation_per`` choose the other readings.

    Attributes:
        population: Individuals per generation.
        generations: Generation budget: generations evaluated, the initial one included.
        target_fitness: The fitness that counts as success: the run stops when an ``ok``
            individual's raw fitness reaches it (unless ``stop_at_target`` is off), and
            reports measure the probability of success against it. The default, 300, is
            a gait faster than the hand-written sidewinder (261 with the default model);
            random programs of a first generation stay far below it.
        stop_at_target: Stop the run at the target; off, the whole generation budget runs
            (an emergence experiment must not stop at the first program over a line).
        init_min_depth: Shallowest tree of ramped half-and-half initialisation.
        init_max_depth: Deepest tree of ramped half-and-half initialisation.
        const_min: Lower bound of random constants.
        const_max: Upper bound of random constants.
        tournament_size: Contestants per tournament (2 = binary).
        elites: Best individuals copied unchanged into the next generation.
        selection_ratio: Probability that a breeding draw copies a tournament winner
            (``1 - reproduction_ratio``; with ``reproduction_means = "copy"``: the share of
            the non-elite places bred by crossover).
        reproduction_ratio: Probability that a breeding draw is a crossover, whose two
            children both enter (so about 95% of the children at 0.9); with
            ``reproduction_means = "copy"``: the share of the non-elite places filled by
            copies of tournament winners, Koza's reproduction.
        reproduction_means: What the papers' "reproduction ratio" counts: ``crossover``
            (this project's reading since its start) or ``copy`` (Koza's term: the share of
            the next population copied unchanged; the rest is bred by crossover).
        mutation_ratio: Probability that a child is mutated (with ``mutation_per =
            "node"``: that each of its nodes is a mutation point).
        mutation_per: What ``mutation_ratio`` is a probability of: ``child`` (a child
            gets one subtree mutation) or ``node`` (a child gets one single-point mutation
            per node drawn at that rate: Binomial(its nodes, rate) of them, one after
            another).
        internal_node_prob: Probability that a crossover or mutation point is a function
            node rather than a terminal (Koza's 90/10), where the branch has one.
        mutation_max_depth: Deepest subtree that mutation grows.
        max_depth: Deepest tree a child may have; a larger child is replaced by its parent.
        max_nodes: Most nodes (both branches) a child may have.
        sensing: Breed sensing robots: programs may read ``lrf`` and carry a range-finder
            chromosome, which crossover and mutation also work on.
        duplicate_retries: A non-elite child equal to one already in the next population is
            mutated up to this many times until it is new (0 = keep duplicates, the papers'
            plain scheme); this keeps small populations from collapsing onto one program.
        bloat_control: ``none`` or ``parsimony``.
        parsimony_coefficient: Selection score = fitness - coefficient x nodes (parsimony).
    """

    population: int = 200
    generations: int = 80
    target_fitness: float = 300.0
    stop_at_target: bool = True
    init_min_depth: int = 2
    init_max_depth: int = 6
    const_min: float = 0.0
    const_max: float = 2.0
    tournament_size: int = 2
    elites: int = 4
    selection_ratio: float = 0.1
    reproduction_ratio: float = 0.9
    reproduction_means: str = "crossover"
    mutation_ratio: float = 0.01
    mutation_per: str = "child"
    internal_node_prob: float = 0.9
    mutation_max_depth: int = 4
    max_depth: int = 17
    max_nodes: int = 1000
    duplicate_retries: int = 3
    sensing: bool = False
    bloat_control: str = "none"
    parsimony_coefficient: float = 0.1

    def __post_init__(self) -> None:
        _require(self.population >= 2, "gp.population must be at least 2")
        _require(self.generations >= 1, "gp.generations must be >= 1")
        _require(1 <= self.init_min_depth <= self.init_max_depth,
                 "gp.init_min_depth must be in 1..gp.init_max_depth")
        _require(self.init_max_depth <= self.max_depth, "gp.init_max_depth must be <= gp.max_depth")
        _require(math.isfinite(self.const_min) and math.isfinite(self.const_max)
                 and self.const_min <= self.const_max, "gp.const_min must be <= gp.const_max")
        _require(self.tournament_size >= 1, "gp.tournament_size must be >= 1")
        _require(0 <= self.elites < self.population, "gp.elites must be in 0..population-1")
        for name in ("selection_ratio", "reproduction_ratio", "mutation_ratio",
                     "internal_node_prob"):
            value = getattr(self, name)
            _require(0.0 <= value <= 1.0, f"gp.{name} must be in [0, 1]")
        _require(abs(self.selection_ratio + self.reproduction_ratio - 1.0) < 1e-9,
                 "gp.selection_ratio + gp.reproduction_ratio must be 1")
        _require(self.reproduction_means in REPRODUCTION_MEANS,
                 f"gp.reproduction_means must be one of {', '.join(REPRODUCTION_MEANS)}")
        _require(self.mutation_per in MUTATION_PER,
                 f"gp.mutation_per must be one of {', '.join(MUTATION_PER)}")
        _require(self.mutation_max_depth >= 1, "gp.mutation_max_depth must be >= 1")
        _require(self.max_nodes >= 2, "gp.max_nodes must be >= 2")
        _require(self.duplicate_retries >= 0, "gp.duplicate_retries must be >= 0")
        _require(self.bloat_control in BLOAT_CONTROLS,
                 f"gp.bloat_control must be one of {', '.join(BLOAT_CONTROLS)}")
        _require(self.parsimony_coefficient >= 0, "gp.parsimony_coefficient must be >= 0")
