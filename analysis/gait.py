"""A genotype's gait recorded in full: centre of mass and every segment, every step."""

from __future__ import annotations

import dataclasses

import numpy as np

from common.compiler import compile_genotype, control_table
from common.config import SimConfig
from common.genotype import Genotype
from common.result import Status
from worker.model import ModelCache
from worker.trial import TableController, control_times, run_trial


@dataclasses.dataclass(frozen=True)
class Gait:
    """What a trial looked like.

    Attributes:
        status: How the trial ended.
        com_path: Centre of mass, (steps + 1, 3).
        segment_paths: Every segment's centre, (steps + 1, segments, 3).
        contacts: Whether each segment touches the ground, (steps + 1, segments).
        times: Time of each row, seconds.
        qpos_path: Joint state of each row (to render frames).
    """

    status: Status
    com_path: np.ndarray
    segment_paths: np.ndarray
    contacts: np.ndarray
    times: np.ndarray
    qpos_path: np.ndarray


def record_gait(genotype: Genotype, sim: SimConfig, models: ModelCache | None = None) -> Gait:
    """Simulate a (sensorless) genotype once, recording every segment.

    A segment counts as touching the ground while its centre is within 5% of its radius
    above the resting height (flat ground).
    """
    models = models or ModelCache()
    table = control_table(compile_genotype(genotype), control_times(sim), sim.joints,
                          sim.joint_limit)
    outcome = run_trial(models.get(sim), sim, TableController(table), record_segments=True)
    radius = sim.diameter / 2
    contacts = outcome.segment_paths[:, :, 2] <= radius * 1.05
    times = np.arange(outcome.com_path.shape[0]) * sim.control_dt
    return Gait(status=outcome.status, com_path=outcome.com_path,
                segment_paths=outcome.segment_paths, contacts=contacts, times=times,
                qpos_path=outcome.qpos_path)
