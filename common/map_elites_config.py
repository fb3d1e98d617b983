"""A repertoire's settings, the ``[map_elites]`` section (docs/repertoire.md).

A repertoire is filled by MAP-Elites (Mouret and Clune 2015) over the problem's behaviour
descriptors (``Problem.descriptors``): a grid of ``bins`` cells per descriptor, or, where
``cells`` is set, a centroidal Voronoi tessellation of that many cells (Vassiliades et al.
2018), the archive Cully et al. (2015) filled with six duty factors.
"""

from __future__ import annotations

import dataclasses

from snakebot.common.settings import require

MAX_CELLS = 100_000


@dataclasses.dataclass(frozen=True)
class MapElitesConfig:
    """How a repertoire is filled.

    Attributes:
        descriptors: The problem's descriptors to file programs by (empty: its defaults,
            ``Descriptor.default``).
        bins: Grid cells per descriptor (one number: every descriptor), where ``cells`` is 0.
        cells: Cells of a centroidal Voronoi tessellation of the descriptor space (0: a
            grid of ``bins``); their centroids come from ``run.seed``.
        initial: Random programs evaluated first (the problem's own initial population).
        batch_size: Variants per later batch, each bred by the problem's own crossover and
            mutation from elites drawn uniformly from the archive.
        batches: Batches in all, the initial one included.
        cvt_samples: Uniform samples the tessellation's centroids are fitted to.
    """

    descriptors: tuple[str, ...] = ()
    bins: tuple[int, ...] = (10,)
    cells: int = 0
    initial: int = 200
    batch_size: int = 100
    batches: int = 50
    cvt_samples: int = 20_000

    def __post_init__(self) -> None:
        require(len(self.descriptors) <= 8 and len(set(self.descriptors)) == len(
            self.descriptors), "map_elites.descriptors: at most 8 distinct names")
        require(bool(self.bins) and all(1 <= b <= 1000 for b in self.bins),
                "map_elites.bins: one or more whole numbers of cells, 1..1000")
        require(0 <= self.cells <= MAX_CELLS, f"map_elites.cells must be in 0..{MAX_CELLS:,}")
        require(1 <= self.initial <= 100_000, "map_elites.initial must be in 1..100,000")
        require(1 <= self.batch_size <= 100_000, "map_elites.batch_size must be in 1..100,000")
        require(1 <= self.batches <= 100_000, "map_elites.batches must be in 1..100,000")
        require(self.cells <= self.cvt_samples <= 1_000_000,
                "map_elites.cvt_samples must be in cells..1,000,000")
