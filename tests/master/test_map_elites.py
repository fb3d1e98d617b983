"""MAP-Elites as a pure core: cells of a grid and of a tessellation, filing, breeding from
uniformly drawn elites by the problem's own engine, and outcomes as replies carry them."""

from __future__ import annotations

import types

import numpy as np
import pytest

from snakebot.common.genotype import parse
from snakebot.common.gp_config import GPConfig
from snakebot.common.map_elites_config import MapElitesConfig
from snakebot.common.result import EvalResult, Status
from snakebot.master import map_elites
from snakebot.master.map_elites import Archive, Elite, RepertoireError
from snakebot.problems import PROBLEMS

SNAKEBOT = PROBLEMS["snakebot"]
HEXAPOD = PROBLEMS["hexapod"]
PROGRAM = parse("<genotype version='1'><horizontal><time/></horizontal>"
                "<vertical><const value='1'/></vertical></genotype>")


def test_a_grid_files_each_descriptor_in_the_cell_whose_centre_is_nearest():
    grid = map_elites.geometry(SNAKEBOT.descriptors(), MapElitesConfig(bins=(4, 5, 6)), 1)
    assert grid.names == ("roll_turns", "resting_share", "elongation") and grid.cells == 120
    for cell in (0, 7, 63, 119):
        centre = grid.centre(cell)
        lows = np.array([d.low for d in grid.descriptors])
        highs = np.array([d.high for d in grid.descriptors])
        assert grid.cell(lows + centre * (highs - lows)) == cell
    assert grid.cell((-5.0, -1.0, 0.0)) == 0 and grid.cell((99.0, 9.0, 9.0)) == 119  # clipped


def test_a_tessellation_is_the_same_for_a_seed_and_covers_the_cube():
    config = MapElitesConfig(cells=64, cvt_samples=5000)
    first = map_elites.geometry(HEXAPOD.descriptors(), config, seed=3)
    again = map_elites.geometry(HEXAPOD.descriptors(), config, seed=3)
    other = map_elites.geometry(HEXAPOD.descriptors(), config, seed=4)
    assert first.names == tuple(f"duty_{leg}" for leg in ("L1", "R1", "L2", "R2", "L3", "R3"))
    assert np.array_equal(first.centroids, again.centroids)
    assert not np.array_equal(first.centroids, other.centroids)
    assert first.cells == 64 and (first.centroids >= 0).all() and (first.centroids <= 1).all()
    corner = first.cell((0.0,) * 6)
    assert corner == int(np.argmin((first.centroids ** 2).sum(axis=1)))


def test_a_map_the_problem_cannot_make_is_refused_with_the_reason():
    with pytest.raises(RepertoireError, match="names lift; this problem has roll_turns"):
        map_elites.geometry(SNAKEBOT.descriptors(), MapElitesConfig(descriptors=("lift",)), 1)
    with pytest.raises(RepertoireError, match="gives 2 numbers for 3 descriptors"):
        map_elites.geometry(SNAKEBOT.descriptors(), MapElitesConfig(bins=(2, 3)), 1)
    with pytest.raises(RepertoireError, match="no behaviour descriptors"):
        map_elites.geometry({}, MapElitesConfig(), 1)


def test_an_elite_keeps_its_cell_until_a_fitter_program_comes():
    grid = map_elites.geometry(SNAKEBOT.descriptors(), MapElitesConfig(bins=(2,)), 1)
    low, high = (1.0, 0.1, 0.4), (11.0, 0.5, 0.9)
    archive = map_elites.tell(Archive(), grid, ["a", "b", "c"],
                              [(5.0, low), (7.0, high), None])
    assert {e.genotype for e in archive.elites.values()} == {"a", "b"}
    assert archive.batch == 1 and archive.evaluated == 3
    archive = map_elites.tell(archive, grid, ["d", "e"], [(5.0, low), (6.0, low)])
    assert archive.elites[grid.cell(low)].genotype == "e"  # the equal one did not displace
    assert archive.elites[grid.cell(low)].batch == 1
    assert map_elites.coverage(archive, grid) == 2 / 8
    assert map_elites.qd_score(archive) == 13.0 and archive.best()[1].genotype == "b"


def test_batches_are_bred_by_the_problems_engine_from_uniformly_drawn_elites():
    search, gp = SNAKEBOT.search(), GPConfig()
    config = MapElitesConfig(initial=12, batch_size=7)
    first = map_elites.ask(Archive(), search, gp, config, np.random.default_rng(5))
    assert len(first) == 12
    again = map_elites.ask(Archive(), search, gp, config, np.random.default_rng(5))
    assert first == again
    elites = types.MappingProxyType({3: Elite(PROGRAM, 1.0, (0.0, 0.0, 0.5), 0)})
    bred = map_elites.ask(Archive(batch=1, elites=elites), search, gp, config,
                          np.random.default_rng(5))
    assert len(bred) == 7  # every parent is the one elite: crossover and mutation of it
    assert any(child != PROGRAM for child in bred)


def test_an_outcome_is_read_as_a_reply_carries_the_result():
    failed = EvalResult.failure(Status.UNSTABLE, "diverged")
    grid = map_elites.geometry(SNAKEBOT.descriptors(), MapElitesConfig(), 1)
    assert map_elites.outcome(failed, grid) is None
    assert map_elites.outcome(EvalResult(Status.OK, fitness=3.0), grid) is None  # no gait
