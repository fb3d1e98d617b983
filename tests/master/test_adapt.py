"""Intelligent trial and error: the model's posterior, the first trial at the map's best,
the stopping criterion and the budget, and the command over a real repertoire."""

from __future__ import annotations

import json

import numpy as np
import pytest

from snakebot.master.adapt import AdaptSettings, adapt, posterior
from tests.master.test_checkpoint import snakebot
from tests.master.test_repertoire import SHORT

POINTS = np.array([[0.0, 0.0], [0.1, 0.0], [1.0, 1.0], [0.5, 0.5]])
PRIOR = np.array([1.0, 0.8, 0.6, 0.2])


def test_the_posterior_follows_a_trial_near_it_and_the_prior_far_from_it():
    mean, sd = posterior(POINTS, PRIOR, [0], [0.1], AdaptSettings())
    assert mean[0] == pytest.approx(0.1, abs=0.01) and sd[0] < 0.05
    assert mean[1] < 0.3  # a near neighbour shares the loss
    assert mean[2] == pytest.approx(0.6, abs=0.05) and sd[2] > 0.9  # far: the prior
    prior_mean, prior_sd = posterior(POINTS, PRIOR, [], [], AdaptSettings())
    assert np.array_equal(prior_mean, PRIOR) and (prior_sd == 1).all()


def test_the_first_trial_is_the_maps_best_and_a_good_one_stops_the_search():
    tried = []
    trials = adapt(POINTS, PRIOR * 100, lambda cell: tried.append(cell) or 95.0)
    assert tried == [0] and len(trials) == 1  # 95 >= 0.9 x the best prediction
    assert trials[0].prior == 100.0 and trials[0].predicted == pytest.approx(100.0)


def test_without_the_stop_a_good_first_trial_still_spends_the_whole_budget():
    trials = adapt(POINTS, PRIOR * 100, lambda cell: 95.0,
                   AdaptSettings(budget=3, stop_early=False))
    assert len(trials) == 3 and len({t.cell for t in trials}) == 3  # all 3, none twice
    assert trials[0].cell == 0 and trials[0].fitness == 95.0


def test_a_robot_that_never_recovers_spends_the_budget_and_tries_no_cell_twice():
    grid = np.array([[x, y] for x in np.linspace(0, 1, 10) for y in np.linspace(0, 1, 10)])
    prior = np.linspace(1.0, 0.5, len(grid))
    tried = []
    trials = adapt(grid, prior, lambda cell: tried.append(cell) or 0.01,
                   AdaptSettings(budget=5))
    assert len(trials) == 5 and len(set(tried)) == 5 and tried[0] == 0
    failed = adapt(grid, prior, lambda cell: None, AdaptSettings(budget=2))
    assert [t.fitness for t in failed] == [None, None]  # failed trials count as 0
    assert failed[0].cell == 0


def test_the_adapt_command_tries_gaits_of_a_repertoire_on_a_damaged_robot(tmp_path):
    folder = tmp_path / "rep"
    assert snakebot("repertoire", *SHORT, "--batches", "2", "--workers", "0",
                    "--out", str(folder)).returncode == 0
    proc = snakebot("adapt", str(folder), "--set", "sim.damage=spread:4", "--trials", "5",
                    "--alpha", "1.0", "--workers", "0")
    assert proc.returncode == 0, proc.stderr
    out = folder / "adapt-spread-4"
    trials = [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()]
    summary = json.loads((out / "summary.json").read_text())
    assert 1 <= len(trials) <= 5 and summary["damage"] == "spread:4"
    assert trials[0]["prior"] == summary["map_best"]
    assert (out / "trials.png").stat().st_size > 10_000
