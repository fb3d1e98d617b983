"""The statistics the papers use over independent runs, and honest intervals for them.

- :func:`success_probability`, :func:`effort_at`, :func:`computational_effort`: Koza's
  P(M, i) and I(M, i, z) over the runs' best-so-far curves;
- :func:`clopper_pearson`: the exact binomial confidence interval of a probability
  estimated from k successes in n runs;
- :func:`fisher_exact`: the two-sided exact test of two success counts;
- :func:`rank_correlation`: Spearman's rank correlation, ties given their average rank;
- :func:`rank_correlation_test`: its two-sided permutation p-value (exact for up to 8
  pairs, else from random permutations drawn from the caller's generator), and
  :func:`block_rank_correlation_test` for pairs in dependent blocks (whole blocks permuted);
- :func:`mann_whitney`: the two-sided Mann-Whitney test of two samples (exact for the
  sizes of our experiments);
- :func:`wilcoxon_signed_rank`: the two-sided Wilcoxon signed-rank test of paired samples
  (exact for up to ``MAX_EXACT_PAIRS`` pairs);
- :func:`kruskal_wallis`: the Kruskal-Wallis test of two or more samples (the
  chi-square law of its H).

Pure Python (``math`` only; a caller's ``numpy.random.Generator`` draws the permutations
of :func:`rank_correlation_test`): exact sums over the binomial and hypergeometric laws,
which are small for the tens of runs an experiment has.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np


def success_probability(curves: Sequence[Sequence[float]], target: float) -> list[float]:
    """P(M, i): the share of runs whose best reached ``target`` by generation i.

    Runs that ended early because they reached the target count as successes afterwards.
    """
    length = max(len(c) for c in curves)
    probabilities = []
    for g in range(length):
        hits = sum(1 for c in curves if c and max(c[:g + 1]) >= target)
        probabilities.append(hits / len(curves))
    return probabilities


def effort_at(probability: float, generation: int, population: int, z: float = 0.99) -> float:
    """Koza's I(M, i, z) = M (i + 1) ceil(ln(1 - z) / ln(1 - P(M, i))); inf when P = 0."""
    if probability <= 0:
        return math.inf
    runs = 1 if probability >= 1 else math.ceil(math.log(1 - z) / math.log(1 - probability))
    return population * (generation + 1) * runs


def computational_effort(probabilities: Sequence[float], population: int,
                         z: float = 0.99) -> tuple[float, int]:
    """Koza's minimum computational effort E and the generation where it is reached.

    I(M, i, z) = M (i + 1) ceil(ln(1 - z) / ln(1 - P(M, i))), minimised over i.

    Returns:
        ``(E, i*)``; ``(inf, -1)`` when no run succeeded.
    """
    best, where = math.inf, -1
    for generation, p in enumerate(probabilities):
        effort = effort_at(p, generation, population, z)
        if effort < best:
            best, where = effort, generation
    return best, where


def _binomial_cdf(k: int, n: int, p: float) -> float:
    """P(X <= k) for X ~ Binomial(n, p)."""
    return sum(math.comb(n, i) * p ** i * (1 - p) ** (n - i) for i in range(k + 1))


def _solve(function, target: float) -> float:
    """The p in [0, 1] where the monotone ``function`` crosses ``target`` (bisection)."""
    low, high = 0.0, 1.0
    increasing = function(1.0) > function(0.0)
    for _ in range(100):
        middle = (low + high) / 2
        if (function(middle) < target) == increasing:
            low = middle
        else:
            high = middle
    return (low + high) / 2


def clopper_pearson(successes: int, runs: int, confidence: float = 0.95) -> tuple[float, float]:
    """The exact (Clopper-Pearson) interval of a success probability.

    Args:
        successes: k, the runs that succeeded.
        runs: n, all runs.
        confidence: Coverage of the interval (0.95: a 95% interval).

    Returns:
        ``(low, high)``: the p whose Binomial(n, p) puts probability (1 - confidence) / 2
        at or beyond k on each side; 0 and 1 at the ends.

    Raises:
        ValueError: For counts out of range.
    """
    if runs <= 0 or not 0 <= successes <= runs:
        raise ValueError(f"need 0 <= successes <= runs and runs > 0, got {successes}/{runs}")
    alpha = (1 - confidence) / 2
    low = 0.0 if successes == 0 else _solve(
        lambda p: 1 - _binomial_cdf(successes - 1, runs, p), alpha)
    high = 1.0 if successes == runs else _solve(
        lambda p: _binomial_cdf(successes, runs, p), alpha)
    return low, high


def fisher_exact(successes_a: int, runs_a: int, successes_b: int, runs_b: int) -> float:
    """Two-sided p-value of Fisher's exact test of two success counts.

    The 2 x 2 table (successes, failures) x (a, b), its margins fixed; the p-value sums the
    probabilities of every table no more likely than the one observed.

    Raises:
        ValueError: For counts out of range.
    """
    if not (0 <= successes_a <= runs_a and 0 <= successes_b <= runs_b) or runs_a + runs_b == 0:
        raise ValueError("counts out of range")
    total_successes, total = successes_a + successes_b, runs_a + runs_b

    def probability(x: int) -> float:
        return (math.comb(runs_a, x) * math.comb(runs_b, total_successes - x)
                / math.comb(total, total_successes))

    observed = probability(successes_a)
    low, high = max(0, total_successes - runs_b), min(runs_a, total_successes)
    return min(1.0, sum(p for x in range(low, high + 1)
                        if (p := probability(x)) <= observed * (1 + 1e-9)))


def _average_ranks(values: Sequence[float]) -> list[float]:
    """Ranks from 1, tied values sharing the mean of the ranks they span."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    start = 0
    while start < len(order):
        end = start
        while end + 1 < len(order) and values[order[end + 1]] == values[order[start]]:
            end += 1
        for position in range(start, end + 1):
            ranks[order[position]] = (start + end) / 2 + 1
        start = end + 1
    return ranks


def _pearson(a: Sequence[float], b: Sequence[float]) -> float:
    mean_a, mean_b = sum(a) / len(a), sum(b) / len(b)
    cov = sum((x - mean_a) * (y - mean_b) for x, y in zip(a, b, strict=True))
    var_a = sum((x - mean_a) ** 2 for x in a)
    var_b = sum((y - mean_b) ** 2 for y in b)
    return cov / math.sqrt(var_a * var_b) if var_a > 0 and var_b > 0 else math.nan


def rank_correlation(first: Sequence[float], second: Sequence[float]) -> float:
    """Spearman's rank correlation of two paired samples (the Pearson correlation of their
    average ranks); NaN where either sample is constant.

    Raises:
        ValueError: When the samples differ in length or hold fewer than 2 pairs.
    """
    if len(first) != len(second) or len(first) < 2:
        raise ValueError("rank correlation needs two paired samples of 2 or more")
    return _pearson(_average_ranks(first), _average_ranks(second))


EXACT_RANK_PAIRS = 8  # up to this many pairs (8! = 40,320 orders) the test enumerates them


def rank_correlation_test(first: Sequence[float], second: Sequence[float],
                          rng: np.random.Generator, draws: int = 20_000,
                          exact_up_to: int = EXACT_RANK_PAIRS) -> tuple[float, float]:
    """Spearman's rho of two paired samples and its two-sided permutation p-value.

    Under the null hypothesis every pairing of ``second``'s ranks with ``first``'s is
    equally likely; p is the share of pairings whose |rho| reaches the observed one. With
    up to ``exact_up_to`` pairs every pairing is enumerated (exact); beyond, ``draws``
    random pairings from ``rng`` estimate it as (1 + extreme) / (1 + draws), which never
    claims p = 0 (its standard error is at most 0.5 / sqrt(draws)). Ties keep their
    average ranks, so they are handled.

    Args:
        first: One sample (e.g. the sidewinders among each run's seeds).
        second: The paired sample (e.g. each run's outcome).
        rng: The generator the random pairings are drawn from (unused when exact).
        draws: How many random pairings beyond ``exact_up_to`` pairs.
        exact_up_to: The largest number of pairs that is enumerated.

    Returns:
        rho and p; (NaN, 1.0) where either sample is constant.

    Raises:
        ValueError: When the samples differ in length, hold fewer than 3 pairs, or
            ``draws`` is below 1.
    """
    if len(first) != len(second) or len(first) < 3:
        raise ValueError("the rank correlation test needs two paired samples of 3 or more")
    return block_rank_correlation_test([[x] for x in first], [[y] for y in second], rng,
                                       draws, exact_up_to)


def block_rank_correlation_test(first_blocks: Sequence[Sequence[float]],
                                second_blocks: Sequence[Sequence[float]],
                                rng: np.random.Generator, draws: int = 20_000,
                                exact_up_to: int = EXACT_RANK_PAIRS) -> tuple[float, float]:
    """Spearman's rho of paired samples that come in dependent blocks, and its two-sided
    permutation p-value that moves whole blocks.

    The pairs of one block are not independent of each other (e.g. the three splits of one
    seed share their first stage), while blocks are. So under the null hypothesis every
    pairing of ``second``'s blocks with ``first``'s is equally likely, each block keeping
    the order of its pairs (e.g. by split); rho is over all pairs pooled, ranked together.
    Enumerated up to ``exact_up_to`` blocks, else estimated from ``draws`` random pairings
    as (1 + extreme) / (1 + draws). Blocks of one pair each give the ordinary test.

    Args:
        first_blocks: One sample, in blocks of equal length.
        second_blocks: The paired sample, in the same blocks.
        rng: The generator the random pairings are drawn from (unused when exact).
        draws: How many random pairings beyond ``exact_up_to`` blocks.
        exact_up_to: The largest number of blocks whose pairings are enumerated.

    Returns:
        rho and p; (NaN, 1.0) where either sample is constant.

    Raises:
        ValueError: When there are fewer than 3 blocks, the two differ in their blocks,
            the blocks differ in length or are empty, or ``draws`` is below 1.
    """
    if len(first_blocks) != len(second_blocks) or len(first_blocks) < 3:
        raise ValueError("the rank correlation test needs 3 or more paired blocks")
    size = len(first_blocks[0])
    if size < 1 or any(len(block) != size for block in [*first_blocks, *second_blocks]):
        raise ValueError("the blocks of a rank correlation test must be non-empty and of "
                         "one length")
    if draws < 1:
        raise ValueError(f"draws must be 1 or more, got {draws}")
    a = _average_ranks([x for block in first_blocks for x in block])
    b_flat = _average_ranks([y for block in second_blocks for y in block])
    b = [b_flat[i * size:(i + 1) * size] for i in range(len(second_blocks))]
    rho = _pearson(a, b_flat)
    if math.isnan(rho):
        return rho, 1.0
    threshold = abs(rho) - 1e-9

    def reaches(order: Sequence[int]) -> bool:
        return abs(_pearson(a, [y for i in order for y in b[i]])) >= threshold

    if len(b) <= exact_up_to:
        extreme = sum(1 for order in itertools.permutations(range(len(b))) if reaches(order))
        return rho, min(1.0, extreme / math.factorial(len(b)))
    extreme = sum(1 for _ in range(draws) if reaches(rng.permutation(len(b)).tolist()))
    return rho, min(1.0, (1 + extreme) / (1 + draws))


EXACT_STRATIFIED_ORDERS = 40_320  # up to this many within-stratum orders: enumerated


def stratified_rank_correlation_test(first: Sequence[float], second: Sequence[float],
                                     strata: Sequence[object], rng: np.random.Generator,
                                     draws: int = 20_000) -> tuple[float, float]:
    """Spearman's rho of paired samples and its two-sided permutation p-value, the pairs'
    ``second`` values permuted only within their stratum.

    For pairs that share something within a stratum but not across strata (e.g. runs of one
    seed at several levels of a setting, which start from one generation 0): under the null
    hypothesis each stratum's ``second`` values are exchangeable among its pairs. rho is over
    all pairs pooled. Every within-stratum order is enumerated while there are at most
    :data:`EXACT_STRATIFIED_ORDERS` of them (exact), else ``draws`` random ones from ``rng``
    estimate p as (1 + extreme) / (1 + draws).

    Args:
        first: One sample (e.g. each run's level).
        second: The paired sample (e.g. 1 where the run succeeded).
        strata: Each pair's stratum (e.g. its seed).
        rng: The generator the random orders are drawn from (unused when exact).
        draws: How many random orders when they are too many to enumerate.

    Returns:
        rho and p; (NaN, 1.0) where either sample is constant.

    Raises:
        ValueError: When the three differ in length, hold fewer than 3 pairs, or ``draws``
            is below 1.
    """
    if not len(first) == len(second) == len(strata) or len(first) < 3:
        raise ValueError("the stratified rank correlation test needs three sequences of one "
                         "length, 3 or more")
    if draws < 1:
        raise ValueError(f"draws must be 1 or more, got {draws}")
    a, b = _average_ranks(first), _average_ranks(second)
    rho = _pearson(a, b)
    if math.isnan(rho):
        return rho, 1.0
    threshold = abs(rho) - 1e-9
    groups: dict[object, list[int]] = {}
    for position, stratum in enumerate(strata):
        groups.setdefault(stratum, []).append(position)
    members = list(groups.values())

    def reaches(orders: Sequence[Sequence[int]]) -> bool:
        shuffled = list(b)
        for positions, order in zip(members, orders, strict=True):
            for target, source in zip(positions, order, strict=True):
                shuffled[target] = b[source]
        return abs(_pearson(a, shuffled)) >= threshold

    total = math.prod(math.factorial(len(positions)) for positions in members)
    if total <= EXACT_STRATIFIED_ORDERS:
        every = itertools.product(*(itertools.permutations(m) for m in members))
        return rho, min(1.0, sum(1 for orders in every if reaches(orders)) / total)
    extreme = sum(1 for _ in range(draws)
                  if reaches([rng.permutation(m).tolist() for m in members]))
    return rho, min(1.0, (1 + extreme) / (1 + draws))


def block_agreement_test(blocks: Sequence[Sequence[object]], rng: np.random.Generator,
                         draws: int = 20_000) -> tuple[int, float, float]:
    """Do the outcomes of one block agree across conditions more than chance allows?

    ``blocks[i][j]`` is block i's outcome (a category) under condition j: e.g. the gait a
    seed's run evolved at each level of a setting. The statistic is the number of pairs of
    conditions within a block that share an outcome, summed over the blocks. Under the null
    hypothesis a block carries nothing from one condition to another, so each condition's
    outcomes are exchangeable among the blocks: p is the share of ``draws`` random
    permutations of each condition's column, independently, whose statistic reaches the
    observed one, as (1 + extreme) / (1 + draws).

    Args:
        blocks: One row per block, one outcome per condition (rows of one length, 2 or more).
        rng: The generator the permutations are drawn from.
        draws: How many random permutations.

    Returns:
        The observed statistic, its mean under the permutations, and p (one-sided).

    Raises:
        ValueError: With fewer than 2 blocks or 2 conditions, rows of different lengths, or
            ``draws`` below 1.
    """
    if len(blocks) < 2 or len(blocks[0]) < 2 or any(len(r) != len(blocks[0]) for r in blocks):
        raise ValueError("the agreement test needs 2 or more blocks of one length, 2 or more")
    if draws < 1:
        raise ValueError(f"draws must be 1 or more, got {draws}")
    columns = [[row[j] for row in blocks] for j in range(len(blocks[0]))]

    def agreement(cols: Sequence[Sequence[object]]) -> int:
        return sum(cols[a][i] == cols[b][i] for i in range(len(blocks))
                   for a, b in itertools.combinations(range(len(cols)), 2))

    observed = agreement(columns)
    total, extreme = 0, 0
    for _ in range(draws):
        value = agreement([[column[k] for k in rng.permutation(len(column))]
                           for column in columns])
        total += value
        extreme += value >= observed
    return observed, total / draws, (1 + extreme) / (1 + draws)


MAX_EXACT_SPLITS = 200_000  # beyond this many ways to split the pooled samples: normal law


def mann_whitney(first: Sequence[float], second: Sequence[float]) -> tuple[float, float]:
    """Mann-Whitney U of ``first`` against ``second`` and its two-sided p-value.

    The p-value is exact (a permutation test on the average ranks, so ties are handled)
    when the pooled samples split in at most ``MAX_EXACT_SPLITS`` ways (10 against 10
    runs and below), else from the normal approximation with the tie correction.

    Returns:
        U (the number of pairs in which ``first``'s value is the larger, ties counting a
        half) and p.

    Raises:
        ValueError: When either sample is empty.
    """
    if not first or not second:
        raise ValueError("the Mann-Whitney test needs two non-empty samples")
    n, m = len(first), len(second)
    ranks = _average_ranks([*first, *second])
    expected = n * (n + m + 1) / 2
    observed = abs(sum(ranks[:n]) - expected)
    u = sum(1.0 if a > b else 0.5 if a == b else 0.0 for a in first for b in second)
    if math.comb(n + m, n) <= MAX_EXACT_SPLITS:
        splits = itertools.combinations(ranks, n)
        extreme = sum(1 for split in splits if abs(sum(split) - expected) >= observed - 1e-9)
        return u, min(1.0, extreme / math.comb(n + m, n))
    total = n + m
    ties = sum(c ** 3 - c for c in _tie_sizes(ranks))
    variance = n * m / 12 * (total + 1 - ties / (total * (total - 1)))
    if variance <= 0:
        return u, 1.0
    z = observed / math.sqrt(variance)
    return u, min(1.0, math.erfc(z / math.sqrt(2)))


MAX_EXACT_PAIRS = 16  # beyond this many non-zero differences: the normal law


def wilcoxon_signed_rank(first: Sequence[float], second: Sequence[float]
                         ) -> tuple[float, float, int]:
    """Wilcoxon's signed-rank test of paired samples, two-sided.

    The differences ``first[i] - second[i]`` that are zero are dropped (Wilcoxon's own
    convention); the others are ranked by size, ties given their average rank. The
    p-value is exact (every assignment of signs to the ranks) for up to
    ``MAX_EXACT_PAIRS`` non-zero differences, else from the normal approximation with the
    tie correction.

    Returns:
        The statistic (the smaller of the positive and the negative rank sums), p and the
        number of non-zero differences it used (p is 1 where there is none).

    Raises:
        ValueError: When the samples are empty or of different lengths.
    """
    if not first or len(first) != len(second):
        raise ValueError("the signed-rank test needs two non-empty samples of one length")
    differences = [a - b for a, b in zip(first, second, strict=True) if a != b]
    n = len(differences)
    if n == 0:
        return 0.0, 1.0, 0
    ranks = _average_ranks([abs(d) for d in differences])
    positive = sum(r for r, d in zip(ranks, differences, strict=True) if d > 0)
    statistic = min(positive, sum(ranks) - positive)
    expected = sum(ranks) / 2
    observed = abs(positive - expected)
    if n <= MAX_EXACT_PAIRS:
        extreme = sum(1 for signs in itertools.product((0, 1), repeat=n)
                      if abs(sum(r for r, s in zip(ranks, signs, strict=True) if s)
                             - expected) >= observed - 1e-9)
        return statistic, min(1.0, extreme / 2 ** n), n
    ties = sum(c ** 3 - c for c in _tie_sizes(ranks))
    variance = n * (n + 1) * (2 * n + 1) / 24 - ties / 48
    if variance <= 0:
        return statistic, 1.0, n
    return statistic, min(1.0, math.erfc(observed / math.sqrt(variance) / math.sqrt(2))), n


def _tie_sizes(ranks: Sequence[float]) -> list[int]:
    counts: dict[float, int] = {}
    for rank in ranks:
        counts[rank] = counts.get(rank, 0) + 1
    return [c for c in counts.values() if c > 1]


def chi_square_survival(statistic: float, degrees: int) -> float:
    """P(X >= ``statistic``) for X chi-square with an integer number of degrees of freedom.

    Exact, from the recurrence of the regularised upper incomplete gamma function
    Q(a + 1, y) = Q(a, y) + y^a e^-y / Gamma(a + 1), started at Q(1, y) = e^-y (even
    degrees) or Q(1/2, y) = erfc(sqrt y) (odd).

    Raises:
        ValueError: When ``degrees`` is below 1.
    """
    if degrees < 1:
        raise ValueError(f"chi-square needs 1 or more degrees of freedom, got {degrees}")
    if statistic <= 0:
        return 1.0
    y = statistic / 2
    a, survival = (1.0, math.exp(-y)) if degrees % 2 == 0 else (0.5, math.erfc(math.sqrt(y)))
    while a < degrees / 2:
        survival += math.exp(a * math.log(y) - y - math.lgamma(a + 1))
        a += 1
    return min(1.0, survival)


def kruskal_wallis(groups: Sequence[Sequence[float]]) -> tuple[float, float]:
    """The Kruskal-Wallis H of independent samples, corrected for ties, and its p-value.

    The p-value is the chi-square law's with (number of samples - 1) degrees of freedom,
    the usual approximation (good from about 5 values per sample).

    Returns:
        H and p (p = 1 where every value is tied).

    Raises:
        ValueError: When there are fewer than 2 samples or any is empty.
    """
    if len(groups) < 2 or any(not group for group in groups):
        raise ValueError("the Kruskal-Wallis test needs 2 or more non-empty samples")
    pooled = [value for group in groups for value in group]
    ranks = _average_ranks(pooled)
    total = len(pooled)
    h, start = 0.0, 0
    for group in groups:
        h += sum(ranks[start:start + len(group)]) ** 2 / len(group)
        start += len(group)
    h = 12 / (total * (total + 1)) * h - 3 * (total + 1)
    correction = 1 - sum(c ** 3 - c for c in _tie_sizes(ranks)) / (total ** 3 - total)
    if correction <= 0:
        return 0.0, 1.0
    h /= correction
    return h, chi_square_survival(h, len(groups) - 1)
