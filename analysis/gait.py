"""A genotype's gait recorded in full: centre of mass, every segment, every control step."""

from __future__ import annotations

import dataclasses

import numpy as np

from snakebot.common.gait import GaitMeasures
from snakebot.common.genotype import Genotype
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import controller_for
from snakebot.worker.gait import measure_gait
from snakebot.worker.model import ModelCache
from snakebot.worker.trial import run_trial


@dataclasses.dataclass(frozen=True)
class Gait:
    """What a trial looked like.

    Attributes:
        status: How the trial ended.
        com_path: Centre of mass, (steps + 1, 3).
        segment_paths: Every segment's centre, (steps + 1, segments, 3).
        contacts: Whether each segment touches the ground or a fixed obstacle,
            (steps + 1, segments).
        times: Time of each row, seconds.
        qpos_path: Joint state of each row (to render frames).
        measures: The gait measures and class (``None`` unless the trial ended ``ok``).
    """

    status: Status
    com_path: np.ndarray
    segment_paths: np.ndarray
    contacts: np.ndarray
    times: np.ndarray
    qpos_path: np.ndarray
    measures: GaitMeasures | None


def record_gait(genotype: Genotype, sim: SimConfig, models: ModelCache | None = None) -> Gait:
    """Simulate a genotype once, recording every segment.

    The controller is the one evaluation uses (:func:`snakebot.worker.control.controller_for`),
    so a sensing program is recorded in closed loop, exactly as it was scored; the measures
    are the ones its evaluation reports.
    """
    models = models or ModelCache()
    snake = models.get(sim)
    outcome = run_trial(snake, sim, controller_for(genotype, snake, sim), record_qpos=True)
    if outcome.qpos_path is None:
        raise RuntimeError("the trial recorded no joint state")
    slices = snake.sensor_slices()
    rows, segments = outcome.sensor_path.shape[0], len(snake.segment_bodies)
    positions = outcome.sensor_path[:, slices["position"]].reshape(rows, segments, 3)
    contacts = outcome.sensor_path[:, slices["contact"]] > 0
    measures = (measure_gait(outcome.com_path, outcome.sensor_path, snake, sim)
                if outcome.status is Status.OK else None)
    times = np.arange(outcome.com_path.shape[0]) * sim.control_dt
    return Gait(status=outcome.status, com_path=outcome.com_path, segment_paths=positions,
                contacts=contacts, times=times, qpos_path=outcome.qpos_path, measures=measures)
