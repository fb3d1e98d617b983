"""MAP-Elites over any problem's genotypes, as a pure ask/tell core (docs/repertoire.md).

::

    archive = Archive()
    while archive.batch < config.batches:
        variants = ask(archive, search, params, config, rng)   # genotypes to evaluate
        outcomes = <evaluate them: (fitness, descriptor) each, None where failed>
        archive = tell(archive, geometry, variants, outcomes)

Mouret and Clune's MAP-Elites (2015): the map's space is the problem's behaviour
descriptors (``Problem.descriptors``), cut into a grid or, for many dimensions, a
centroidal Voronoi tessellation (CVT; Vassiliades et al. 2018); each cell keeps the fittest
program found in it. The first batch is the problem's own initial population; every later
batch is bred by the problem's own operators (its engine's ``ask``) from elites drawn
uniformly, with replacement, from the archive: the engine is asked for a population with no
elites and tournaments of one contestant, so every parent is a uniform draw. Every random
choice comes from ``rng``, so the same seed and config give the same archive whatever
evaluates it.

Written here, not taken from ``ribs``: the archive is an immutable value (its checkpoint
is the run's, ``master/checkpoint.py``), the tessellation a few lines of Lloyd's algorithm
on the run's own seed, and the breeding the problem's own engine; a library archive would
hold mutable arrays and its own random streams beside the run's.
"""

from __future__ import annotations

import dataclasses
import math
import types
from collections.abc import Mapping, Sequence
from typing import Any, Generic, TypeVar

import numpy as np

from snakebot.common.map_elites_config import MapElitesConfig
from snakebot.common.result import EvalResult
from snakebot.master.engine import Individual, SearchState
from snakebot.master.search import Search
from snakebot.problems.base import Descriptor

G = TypeVar("G")
LLOYD_ITERATIONS = 25


class RepertoireError(ValueError):
    """A repertoire that cannot be made as configured; the message says why."""


@dataclasses.dataclass(frozen=True)
class Geometry:
    """How descriptors fall into cells.

    Attributes:
        descriptors: The descriptors, in the map's order.
        bins: Cells per descriptor of a grid (``()`` for a tessellation).
        centroids: A tessellation's centroids in the unit cube, ``(cells, dimensions)``
            (``None`` for a grid).
    """

    descriptors: tuple[Descriptor, ...]
    bins: tuple[int, ...] = ()
    centroids: np.ndarray | None = None

    @property
    def names(self) -> tuple[str, ...]:
        """The descriptors' names."""
        return tuple(d.name for d in self.descriptors)

    @property
    def cells(self) -> int:
        """Cells of the map."""
        if self.centroids is not None:
            return len(self.centroids)
        return math.prod(self.bins)

    def unit(self, descriptor: Sequence[float]) -> np.ndarray:
        """A descriptor scaled to the unit cube (each value clipped to its range)."""
        lows = np.array([d.low for d in self.descriptors])
        highs = np.array([d.high for d in self.descriptors])
        unit: np.ndarray = np.clip(
            (np.asarray(descriptor, dtype=np.float64) - lows) / (highs - lows), 0.0, 1.0)
        return unit

    def cell(self, descriptor: Sequence[float]) -> int:
        """The cell a descriptor falls in."""
        unit = self.unit(descriptor)
        if self.centroids is not None:
            return int(np.argmin(((self.centroids - unit) ** 2).sum(axis=1)))
        index = 0
        for value, count in zip(unit, self.bins, strict=True):
            index = index * count + min(int(value * count), count - 1)
        return index

    def centre(self, cell: int) -> np.ndarray:
        """A cell's centre in the unit cube."""
        if self.centroids is not None:
            centre: np.ndarray = self.centroids[cell]
            return centre
        position = []
        for count in reversed(self.bins):
            position.append((cell % count + 0.5) / count)
            cell //= count
        return np.array(position[::-1])


def geometry(descriptors: Mapping[str, Descriptor], config: MapElitesConfig,
             seed: int) -> Geometry:
    """The map of a config over a problem's descriptors.

    Raises:
        RepertoireError: When the problem has no descriptors, or the config names one it
            does not have, or gives as many ``bins`` as neither one nor the descriptors.
    """
    if not descriptors:
        raise RepertoireError("this problem has no behaviour descriptors: it cannot fill a "
                              "repertoire")
    names = config.descriptors or tuple(n for n, d in descriptors.items() if d.default)
    unknown = [n for n in names if n not in descriptors]
    if unknown:
        raise RepertoireError(f"map_elites.descriptors names {', '.join(unknown)}; this "
                              f"problem has {', '.join(descriptors)}")
    chosen = tuple(descriptors[n] for n in names)
    if config.cells:
        return Geometry(chosen, centroids=cvt_centroids(config.cells, len(chosen),
                                                         config.cvt_samples, seed))
    if len(config.bins) not in (1, len(chosen)):
        raise RepertoireError(f"map_elites.bins gives {len(config.bins)} numbers for "
                              f"{len(chosen)} descriptors (give one, or one each)")
    bins = config.bins * len(chosen) if len(config.bins) == 1 else config.bins
    if math.prod(bins) > 100_000:
        raise RepertoireError(f"a grid of {math.prod(bins):,} cells: use map_elites.cells "
                              f"(a tessellation) for this many dimensions")
    return Geometry(chosen, bins=bins)


def cvt_centroids(cells: int, dimensions: int, samples: int, seed: int) -> np.ndarray:
    """Centroids of a centroidal Voronoi tessellation of the unit cube: Lloyd's algorithm
    on ``samples`` uniform points, started from ``cells`` of them, all drawn from ``seed``."""
    rng = np.random.default_rng([seed, cells, dimensions])
    points = rng.random((samples, dimensions))
    centroids = points[rng.choice(samples, cells, replace=False)].copy()
    squares = (points ** 2).sum(axis=1)
    for _ in range(LLOYD_ITERATIONS):
        nearest = np.empty(samples, dtype=np.int64)
        centre_squares = (centroids ** 2).sum(axis=1)
        for start in range(0, samples, 8192):  # bounded memory: 8192 x cells distances
            chunk = points[start:start + 8192]
            distances = (squares[start:start + 8192, None] + centre_squares[None, :]
                         - 2.0 * chunk @ centroids.T)
            nearest[start:start + 8192] = distances.argmin(axis=1)
        counts = np.bincount(nearest, minlength=cells)
        sums = np.zeros_like(centroids)
        np.add.at(sums, nearest, points)
        filled = counts > 0
        centroids[filled] = sums[filled] / counts[filled, None]
    return centroids


@dataclasses.dataclass(frozen=True)
class Elite(Generic[G]):
    """The fittest program found in a cell.

    Attributes:
        genotype: The program.
        fitness: Its fitness.
        descriptor: Its descriptor values, in the map's order.
        batch: The batch that found it.
    """

    genotype: G
    fitness: float
    descriptor: tuple[float, ...]
    batch: int


@dataclasses.dataclass(frozen=True)
class Archive(Generic[G]):
    """A repertoire as it stands.

    Attributes:
        batch: Batches told so far.
        elites: The elite of each filled cell, by cell.
        evaluated: Programs told so far (cache hits included).
    """

    batch: int = 0
    elites: Mapping[int, Elite[G]] = dataclasses.field(
        default_factory=lambda: types.MappingProxyType({}))
    evaluated: int = 0

    def best(self) -> tuple[int, Elite[G]] | None:
        """The fittest elite and its cell (the lowest cell among equals)."""
        if not self.elites:
            return None
        return max(sorted(self.elites.items()), key=lambda item: item[1].fitness)


def coverage(archive: Archive[Any], map_: Geometry) -> float:
    """The share of the map's cells that hold an elite."""
    return len(archive.elites) / map_.cells


def qd_score(archive: Archive[Any]) -> float:
    """The QD-score: the sum of the elites' fitness, each counted from 0 (a negative
    fitness adds nothing)."""
    return float(sum(max(e.fitness, 0.0) for e in archive.elites.values()))


def _sized(params: Any, count: int) -> Any:
    """The engine's parameters for a population of ``count`` bred with no elites and
    tournaments of one (every parent a uniform draw)."""
    return dataclasses.replace(params, population=count, elites=0, tournament_size=1)


def ask(archive: Archive[G], search: Search, params: Any, config: MapElitesConfig,
        rng: np.random.Generator, seeds: Sequence[G] = (),
        method: str = "canonical") -> list[G]:
    """The next batch: the problem's initial population first (with ``seeds`` in it, as
    its engine seeds a run, by ``method``), then variants bred by its own operators from
    elites drawn uniformly (see the module docstring)."""
    if not archive.elites:
        initial = _sized(params, config.initial)
        return list(search.ask(search.init(initial, tuple(seeds), method), initial, rng))
    cells = sorted(archive.elites)
    drawn = rng.integers(len(cells), size=config.batch_size)
    parents = tuple(Individual(genotype=archive.elites[cells[i]].genotype,
                               fitness=archive.elites[cells[i]].fitness,
                               score=archive.elites[cells[i]].fitness,
                               generation=archive.batch) for i in drawn)
    state: SearchState[G] = SearchState(generation=archive.batch, parents=parents)
    return list(search.ask(state, _sized(params, config.batch_size), rng))


def outcome(result: EvalResult, map_: Geometry) -> tuple[float, tuple[float, ...]] | None:
    """A result as the archive files it: its fitness and descriptor, read from the result
    as a reply carries it (so that a run's archive is the same evaluated in this process,
    on Zenoh workers or read back from its cache); ``None`` where it gives no fitness or
    some descriptor."""
    if not result.ok or result.fitness is None or not math.isfinite(result.fitness):
        return None
    carried = EvalResult.from_summary(result.summary())
    values = [d.measure(carried) for d in map_.descriptors]
    if any(v is None or not math.isfinite(v) for v in values):
        return None
    return float(carried.fitness), tuple(float(v) for v in values if v is not None)


def tell(archive: Archive[G], map_: Geometry, variants: Sequence[G],
         outcomes: Sequence[tuple[float, tuple[float, ...]] | None]) -> Archive[G]:
    """The archive with each variant filed: it takes its cell where the cell is empty or
    its elite less fit (an equal one stays).

    Raises:
        ValueError: When the lengths differ.
    """
    if len(variants) != len(outcomes):
        raise ValueError(f"{len(variants)} variants but {len(outcomes)} outcomes")
    elites = dict(archive.elites)
    for genotype, told in zip(variants, outcomes, strict=True):
        if told is None:
            continue
        fitness, descriptor = told
        cell = map_.cell(descriptor)
        held = elites.get(cell)
        if held is None or fitness > held.fitness:
            elites[cell] = Elite(genotype, fitness, descriptor, archive.batch)
    return Archive(batch=archive.batch + 1, elites=types.MappingProxyType(elites),
                   evaluated=archive.evaluated + len(variants))
