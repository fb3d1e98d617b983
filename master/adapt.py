"""Intelligent trial and error over a repertoire (Cully, Clune, Tarapore and Mouret 2015):
after damage, choose which gait of the map to try next by Bayesian optimisation, the map's
own fitness as the prior (docs/repertoire.md).

A Gaussian process models how the damaged robot's fitness differs from the map's: its mean
at a cell is the map's fitness there plus what the trials so far say of the difference
nearby (a Matérn 5/2 kernel over the descriptors in the unit cube, length scale ``rho``),
its variance how little they say. Each trial is the untried cell of highest upper
confidence bound, ``mean + kappa x sd``: the first is the map's best (nothing is known yet,
so every cell is as uncertain). The search stops when a trial reaches ``alpha`` times the
highest mean the model predicts for any cell (Cully et al.'s criterion), or after
``budget`` trials. Fitness is scaled by the map's best, so ``kappa``, ``rho`` and the
noise mean what they mean in the paper whatever the robot's units.

Written here, not with scikit-learn: the model has fixed hyperparameters, as the paper's,
and is a few lines of linear algebra; a library's would fit them to a handful of points.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence

import numpy as np


@dataclasses.dataclass(frozen=True)
class AdaptSettings:
    """The trial-and-error search's settings (Cully et al.'s values by default).

    Attributes:
        alpha: Stop when a trial reaches this share of the highest predicted mean.
        kappa: The upper confidence bound's weight of the standard deviation.
        rho: The kernel's length scale, in the unit cube of the descriptors.
        noise: The observations' noise variance (in the scaled fitness).
        budget: Most trials.
        stop_early: Stop at ``alpha`` (Cully et al.'s criterion); ``False``: try the whole
            budget whatever the trials give (to read the best after 17 and 150 trials).
    """

    alpha: float = 0.9
    kappa: float = 0.05
    rho: float = 0.4
    noise: float = 0.001
    budget: int = 150
    stop_early: bool = True

    def __post_init__(self) -> None:
        if not (0 < self.alpha <= 1 and self.kappa >= 0 and self.rho > 0 and self.noise > 0
                and 1 <= self.budget <= 100_000):
            raise ValueError("adapt: alpha in (0, 1], kappa >= 0, rho > 0, noise > 0 and a "
                             "budget of 1..100,000 trials")


@dataclasses.dataclass(frozen=True)
class Trial:
    """One trial of a gait on the damaged robot.

    Attributes:
        number: 1 for the first.
        cell: The map's cell tried (an index into the points given).
        prior: The map's fitness there.
        predicted: The model's mean there before the trial.
        sd: Its standard deviation there before the trial.
        fitness: What the damaged robot did (``None``: the trial failed, counted as 0).
    """

    number: int
    cell: int
    prior: float
    predicted: float
    sd: float
    fitness: float | None


def matern52(a: np.ndarray, b: np.ndarray, rho: float) -> np.ndarray:
    """The Matérn 5/2 kernel between two sets of points, ``(len(a), len(b))``."""
    distance = np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)) / rho
    root5 = np.sqrt(5.0) * distance
    kernel: np.ndarray = (1.0 + root5 + 5.0 * distance ** 2 / 3.0) * np.exp(-root5)
    return kernel


def posterior(points: np.ndarray, prior: np.ndarray, tried: Sequence[int],
              observed: Sequence[float], settings: AdaptSettings
              ) -> tuple[np.ndarray, np.ndarray]:
    """The model's mean and standard deviation at every point (scaled fitness).

    Args:
        points: Every cell's descriptor in the unit cube, ``(cells, dimensions)``.
        prior: The map's scaled fitness at each.
        tried: The cells tried so far.
        observed: Their scaled fitness on the damaged robot.
        settings: The kernel's length scale and noise.
    """
    if not tried:
        return prior.copy(), np.ones(len(points))
    at = points[list(tried)]
    gram = matern52(at, at, settings.rho) + settings.noise * np.eye(len(tried))
    cross = matern52(points, at, settings.rho)
    residual = np.asarray(observed) - prior[list(tried)]
    factor = np.linalg.cholesky(gram)
    weights = np.linalg.solve(factor.T, np.linalg.solve(factor, residual))
    mean = prior + cross @ weights
    solved = np.linalg.solve(factor, cross.T)
    variance = np.clip(1.0 - (solved ** 2).sum(axis=0), 0.0, None)
    return mean, np.sqrt(variance)


def adapt(points: np.ndarray, prior: np.ndarray, trial: Callable[[int], float | None],
          settings: AdaptSettings = AdaptSettings(),
          on_trial: Callable[[Trial], None] | None = None) -> list[Trial]:
    """Trial and error until the stopping criterion or the budget.

    Args:
        points: Every cell's descriptor in the unit cube, ``(cells, dimensions)``.
        prior: The map's fitness at each (its own units).
        trial: ``cell -> the damaged robot's fitness with that cell's program`` (``None``
            for a failed trial, counted as 0).
        settings: The search's settings.
        on_trial: Called with each trial as it is done.

    Returns:
        The trials, in order.

    Raises:
        ValueError: On an empty map or a map whose best fitness is not above 0.
    """
    if len(points) == 0 or len(points) != len(prior):
        raise ValueError("adapt needs a map: one prior fitness per point")
    scale = float(np.max(prior))
    if not scale > 0:
        raise ValueError("adapt needs a map whose best fitness is above 0")
    scaled = np.asarray(prior, dtype=np.float64) / scale
    tried: list[int] = []
    observed: list[float] = []
    trials: list[Trial] = []
    for number in range(1, min(settings.budget, len(points)) + 1):
        mean, sd = posterior(points, scaled, tried, observed, settings)
        bound = mean + settings.kappa * sd
        bound[tried] = -np.inf  # the simulator is deterministic: a cell tried is known
        cell = int(np.argmax(bound))
        fitness = trial(cell)
        done = Trial(number, cell, float(prior[cell]), float(mean[cell] * scale),
                     float(sd[cell] * scale), fitness)
        trials.append(done)
        if on_trial is not None:
            on_trial(done)
        tried.append(cell)
        observed.append((fitness or 0.0) / scale)
        mean, _ = posterior(points, scaled, tried, observed, settings)
        if settings.stop_early and max(observed) >= settings.alpha * float(np.max(mean)):
            break
    return trials
