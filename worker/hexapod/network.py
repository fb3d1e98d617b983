"""The Lewis-Fagg-Bekey central pattern generator: leaky-integrator neurons, Euler steps.

Each leg has two neurons, swing (0) and elevation (1):
``tau dx_i/dt = -x_i + sum_j f(x_j) w_ji + t_i``, with the NSL ramp ``f(x) = clip(x, 0, 1)``.
One leg oscillator: ``w01 = W01`` (swing to elevation), ``w10 = W10``, thresholds ``T0``,
``T1``; no neuron feeds itself. The network replicates the oscillator on the six legs and
couples the swing neurons of neighbouring legs (the paper's Fig. 7, read as follows): ``A``
from a left leg to the right leg of its pair, ``B`` from a right leg to the left one, ``C``
from a leg to the leg behind it on the same side, ``D`` from a leg to the leg in front.
Legs are numbered as in the paper: 1, 2 the front pair (left, right), 3, 4 the middle, 5, 6
the rear; index 2 l is leg l + 1's swing neuron and 2 l + 1 its elevation neuron.

The neurons are stepped by explicit Euler, ``x += (dt / tau) (-x + f(x) W + t)``. The step
matters: in continuous time this two-neuron circuit cannot oscillate at all (its divergence
is -2 / tau everywhere, so by Bendixson's criterion it has no closed orbit), and the
oscillations the paper reports come from its discrete-time simulation (NSL). dt / tau = 0.4
by default (docs/hexapod.md).
"""

from __future__ import annotations

import numpy as np

from snakebot.common.cpg import CpgParameters

LEGS = 6
LEG_NAMES = ("L1", "R1", "L2", "R2", "L3", "R3")


def ramp(x: np.ndarray) -> np.ndarray:
    """NSL's saturating nonlinearity: 0 below 0, x in [0, 1], 1 above."""
    clipped: np.ndarray = np.clip(x, 0.0, 1.0)
    return clipped


def oscillator_weights(params: CpgParameters) -> tuple[np.ndarray, np.ndarray]:
    """The 2 x 2 weights ``w[j, i]`` (from j to i) and thresholds of one leg oscillator."""
    weights = np.array([[0.0, params.W01], [params.W10, 0.0]])
    return weights, np.array([params.T0, params.T1])


def network_weights(params: CpgParameters) -> tuple[np.ndarray, np.ndarray]:
    """The 12 x 12 weights ``w[j, i]`` and the thresholds of the coupled network."""
    weights = np.zeros((2 * LEGS, 2 * LEGS))
    oscillator, thresholds = oscillator_weights(params)
    for leg in range(LEGS):
        weights[2 * leg:2 * leg + 2, 2 * leg:2 * leg + 2] = oscillator
    for leg in range(LEGS):
        left, row = leg % 2 == 0, leg // 2
        swing = 2 * leg
        if left:
            weights[swing, swing + 2] = params.A        # left -> right of the pair
        else:
            weights[swing, swing - 2] = params.B        # right -> left of the pair
        if row < 2:
            weights[swing, swing + 4] = params.C        # -> the leg behind
        if row > 0:
            weights[swing, swing - 4] = params.D        # -> the leg in front
    return weights, np.tile(thresholds, LEGS)


def initial_states(count: int, seed: int) -> np.ndarray:
    """The neurons' random initial states (uniform in [0, 1], from ``seed``)."""
    return np.random.default_rng(seed).uniform(0.0, 1.0, count)


def simulate(weights: np.ndarray, thresholds: np.ndarray, x: np.ndarray, rate: float,
             steps: int) -> np.ndarray:
    """The states after each of ``steps`` Euler steps, shape (steps, neurons).

    Non-finite states cannot arise (the inputs are bounded: f is in [0, 1]).
    """
    states = np.empty((steps, x.size))
    x = x.astype(np.float64).copy()
    for step in range(steps):
        x += rate * (-x + ramp(x) @ weights + thresholds)
        states[step] = x
    return states


class Network:
    """The coupled network, stepped one update at a time by the walking controller.

    Args:
        params: The decoded genotype.
        rate: dt / tau.
        seed: Seed of the initial states.
    """

    def __init__(self, params: CpgParameters, rate: float, seed: int) -> None:
        self._weights, self._thresholds = network_weights(params)
        self._rate = rate
        self.state = initial_states(2 * LEGS, seed)

    def step(self) -> np.ndarray:
        """One Euler step; returns the outputs f(x) of the 12 neurons."""
        self.state += self._rate * (-self.state + ramp(self.state) @ self._weights
                                    + self._thresholds)
        return ramp(self.state)
