"""Genetic operators on genotype trees: creation, strongly typed crossover, mutation.

Every operator takes an explicit ``numpy.random.Generator`` and returns new genotypes; none
of them can produce a child outside the grammar: ``adf`` is only ever placed in the
vertical branch, crossover swaps subtrees with the same root tag within the same branch,
and every child is checked against the size limits (an oversized child is replaced by its
parent, as in Koza's GP).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from snakebot.common.genotype import SENSOR_BOUNDS, Genotype, Node, Sensor, depth, size
from snakebot.common.gp_config import GPConfig
from snakebot.common.grammar import ARITY, BRANCHES, FUNCTIONS, terminals_for
from snakebot.master.trees import Path, positions, replace_at


def _random_terminal(rng: np.random.Generator, branch: str, gp: GPConfig,
                     sensing: bool) -> Node:
    options = terminals_for(branch, sensing)
    tag = options[rng.integers(len(options))]
    if tag == "const":
        return Node("const", (), float(rng.uniform(gp.const_min, gp.const_max)))
    return Node(tag)


def random_tree(rng: np.random.Generator, branch: str, max_depth: int, method: str,
                gp: GPConfig, sensing: bool = False) -> Node:
    """A random expression of the branch's grammar.

    Args:
        rng: The run's generator.
        branch: ``horizontal`` or ``vertical``.
        max_depth: Depth of the tree (``full``) or its bound (``grow``).
        method: ``full`` (every path has ``max_depth`` levels) or ``grow``.
        gp: Gives the range of random constants.
        sensing: Whether ``lrf`` may be used.

    Returns:
        A new tree.
    """
    if max_depth <= 1:
        return _random_terminal(rng, branch, gp, sensing)
    n_terminals = len(terminals_for(branch, sensing))
    if method == "grow" and rng.random() < n_terminals / (n_terminals + len(FUNCTIONS)):
        return _random_terminal(rng, branch, gp, sensing)
    tag = FUNCTIONS[rng.integers(len(FUNCTIONS))]
    return Node(tag, tuple(random_tree(rng, branch, max_depth - 1, method, gp, sensing)
                           for _ in range(ARITY[tag])))


def random_sensor(rng: np.random.Generator) -> Sensor:
    """A range-finder chromosome with every allele uniform within its bounds."""
    return Sensor(**{name: float(rng.uniform(*SENSOR_BOUNDS[name]))
                     for name in ("orientation", "range", "threshold")})


def ramped_half_and_half(rng: np.random.Generator, gp: GPConfig, count: int,
                         max_attempts: int = 20,
                         avoid: set[Genotype] | None = None) -> list[Genotype]:
    """The initial population: depths ramped over the configured range, half full, half grow.

    Duplicates (of each other and of ``avoid``, e.g. the seeds of a seeded run) and programs
    over the size limits are redrawn (up to ``max_attempts`` times each, then grown
    shallower) so that the first generation is as diverse as the grammar allows and every
    member fits the limits.
    """
    depths = list(range(gp.init_min_depth, gp.init_max_depth + 1))
    population: list[Genotype] = []
    seen: set[Genotype] = set(avoid or ())
    for i in range(count):
        tree_depth = depths[i % len(depths)]
        method = "full" if (i // len(depths)) % 2 == 0 else "grow"
        genotype = Genotype(Node("time"), Node("time"))
        for attempt in range(max_attempts):
            if attempt == max_attempts - 1 and not fits(genotype, gp):
                tree_depth, method = gp.init_min_depth, "grow"  # last try: small and sure
            trees = [random_tree(rng, b, tree_depth, method, gp, gp.sensing) for b in BRANCHES]
            genotype = Genotype.of_branches(trees, random_sensor(rng) if gp.sensing else None)
            if genotype not in seen and fits(genotype, gp):
                break
        seen.add(genotype)
        population.append(genotype)
    return population


def fits(genotype: Genotype, gp: GPConfig) -> bool:
    """Whether a genotype is within the GP's depth and node limits."""
    return depth(genotype) <= gp.max_depth and size(genotype) <= gp.max_nodes


def _pick_position(rng: np.random.Generator, candidates: list[tuple[Path, Node]],
                   gp: GPConfig) -> tuple[Path, Node]:
    internal = [c for c in candidates if c[1].children]
    leaves = [c for c in candidates if not c[1].children]
    pool = internal if internal and (not leaves or rng.random() < gp.internal_node_prob) \
        else leaves
    return pool[rng.integers(len(pool))]


def _with_branch(genotype: Genotype, branch: str, tree: Node) -> Genotype:
    return genotype.with_branch(branch, tree)


def crossover(rng: np.random.Generator, mother: Genotype, father: Genotype,
              gp: GPConfig, max_attempts: int = 10) -> tuple[Genotype, Genotype]:
    """Strongly typed subtree crossover.

    A branch is chosen at random; a point is chosen in the mother's branch, and a point with
    the same root tag in the father's same branch; the two subtrees are swapped. A child
    over the size limits is replaced by its parent. When both parents carry a range-finder
    chromosome, the crossover point is chosen among the three components (chromosome,
    horizontal, vertical); in the chromosome it is a one-point crossover of the alleles.

    Args:
        rng: The run's generator.
        mother: First parent.
        father: Second parent.
        gp: Limits and the internal-node bias.
        max_attempts: Points tried before giving up when the father has no matching tag.

    Returns:
        Two children (copies of the parents when no swap was possible).
    """
    if mother.sensor is not None and father.sensor is not None and rng.integers(3) == 0:
        return _sensor_crossover(rng, mother, father)
    for _ in range(max_attempts):
        branch = BRANCHES[rng.integers(len(BRANCHES))]
        path_m, node_m = _pick_position(rng, positions(mother.branch(branch)), gp)
        matches = [(p, n) for p, n in positions(father.branch(branch)) if n.tag == node_m.tag]
        if not matches:
            continue
        path_f, node_f = matches[rng.integers(len(matches))]
        child_a = _with_branch(mother, branch, replace_at(mother.branch(branch), path_m, node_f))
        child_b = _with_branch(father, branch, replace_at(father.branch(branch), path_f, node_m))
        return (child_a if fits(child_a, gp) else mother,
                child_b if fits(child_b, gp) else father)
    return mother, father


_ALLELES = ("orientation", "range", "threshold")


def _sensor_crossover(rng: np.random.Generator, mother: Genotype,
                      father: Genotype) -> tuple[Genotype, Genotype]:
    cut = int(rng.integers(1, len(_ALLELES)))
    m = [getattr(mother.sensor, a) for a in _ALLELES]
    f = [getattr(father.sensor, a) for a in _ALLELES]
    return (dataclasses.replace(mother, sensor=Sensor(*(m[:cut] + f[cut:]))),
            dataclasses.replace(father, sensor=Sensor(*(f[:cut] + m[cut:]))))


def mutate(rng: np.random.Generator, genotype: Genotype, gp: GPConfig,
           max_attempts: int = 10) -> Genotype:
    """Subtree mutation: a random node replaced by a random subtree grown from the grammar.

    Args:
        rng: The run's generator.
        genotype: The parent.
        gp: Limits, the depth of new subtrees and the constant range.
        max_attempts: Tries to produce a child within the limits before returning the parent.

    Returns:
        The mutant (or the parent when every try exceeded the limits).

    With a range-finder chromosome, one time in three it is one allele that changes instead
    (drawn anew within its bounds, ``snakebot.common.genotype.SENSOR_BOUNDS``).
    """
    if genotype.sensor is not None and rng.integers(3) == 0:
        allele = _ALLELES[rng.integers(len(_ALLELES))]
        value = float(rng.uniform(*SENSOR_BOUNDS[allele]))
        return dataclasses.replace(genotype, sensor=dataclasses.replace(genotype.sensor,
                                                                        **{allele: value}))
    for _ in range(max_attempts):
        branch = BRANCHES[rng.integers(len(BRANCHES))]
        tree = genotype.branch(branch)
        candidates = positions(tree)
        path, _node = candidates[rng.integers(len(candidates))]
        new = random_tree(rng, branch, int(rng.integers(1, gp.mutation_max_depth + 1)), "grow",
                          gp, sensing=genotype.sensor is not None)
        child = _with_branch(genotype, branch, replace_at(tree, path, new))
        if fits(child, gp):
            return child
    return genotype
