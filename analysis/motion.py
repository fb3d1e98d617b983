"""A problem's trial recorded for watching: the model to render, its joint states, where
the camera looks (``snakebot replay`` renders it)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import mujoco
import numpy as np

from snakebot.analysis.gait import record_gait
from snakebot.common.cpg import decode
from snakebot.common.cpg import parse as parse_cpg
from snakebot.common.genotype import parse
from snakebot.common.hexapod_config import HexapodConfig
from snakebot.common.mjcf_config import MjcfConfig
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.common.worlds import WORLDS
from snakebot.worker.hexapod.model import HexapodModels
from snakebot.worker.hexapod.trial import walk
from snakebot.worker.mjcf import MjcfModels, record_motion
from snakebot.worker.model import ModelCache, build_model


@dataclasses.dataclass(frozen=True)
class Motion:
    """A recorded trial, ready to render.

    Attributes:
        model: The model to render (the Snakebot's with back stripes).
        qpos_path: Joint state at every control step.
        focus_path: Where the camera looks at every control step (the body's centre).
        distance: Camera distance, metres.
        elevation_deg: Camera elevation (negative: looking down).
    """

    model: mujoco.MjModel
    qpos_path: np.ndarray
    focus_path: np.ndarray
    distance: float
    elevation_deg: float = -45.0


def snakebot_motion(genotype_xml: str, sim: SimConfig) -> Motion:
    """The Snakebot's trial of a ``<genotype>`` document."""
    gait = record_gait(parse(genotype_xml), sim, ModelCache())
    snake = build_model(sim, markers=True)  # the same bodies and joints, with back stripes
    return Motion(snake.model, gait.qpos_path, gait.com_path, 2.0,
                  WORLDS[sim.env].camera_elevation_deg)


def snakebot_traces(genotype_xml: str, sim: SimConfig, out: Path, title: str) -> Path:
    """Draw the ground-contact traces of the Snakebot's trial of a ``<genotype>`` document
    (the 2006 paper's Fig. 5b; :func:`snakebot.analysis.plots.ground_traces`) to ``out``.

    Raises:
        ValueError: When the trial did not end ``ok`` (nothing to trace).
    """
    from snakebot.analysis.plots import ground_traces  # matplotlib only when drawing

    gait = record_gait(parse(genotype_xml), sim, ModelCache())
    if gait.measures is None:
        raise ValueError(f"the trial ended {gait.status.value}: no ground traces to draw")
    return ground_traces(gait, sim.control_dt, out,
                         f"{title}: {gait.measures.gait}, sidewinding index "
                         f"{gait.measures.sidewinding_index:.2f}")


def mjcf_motion(genotype_xml: str, settings: MjcfConfig) -> Motion:
    """A user's robot driven by a ``<genotype>`` document (problem ``mjcf``).

    Raises:
        ValueError: When the model is refused or the trial did not end ``ok``.
    """
    result, robot, qpos_path = record_motion(parse(genotype_xml), settings, MjcfModels())
    if result.status is not Status.OK or result.com_path is None:
        raise ValueError(f"the trial ended {result.status.value}: {result.error}")
    data = mujoco.MjData(robot.model)
    mujoco.mj_forward(robot.model, data)
    bodies = data.xpos[1:]  # the robot's span at the start (the model's extent holds floors)
    span = float(np.ptp(bodies, axis=0).max()) if len(bodies) > 1 else 0.2
    robot.model.vis.headlight.diffuse[:] = 0.7  # a user's model may bring no light
    robot.model.vis.headlight.ambient[:] = 0.3
    return Motion(robot.model, qpos_path, result.com_path, max(0.5, 2.5 * span))


def hexapod_motion(cpg_xml: str, config: HexapodConfig) -> Motion:
    """The hexapod's walk of a ``<cpg>`` document.

    Raises:
        ValueError: When the walk did not end ``ok`` (nothing sensible to show).
    """
    hexapod = HexapodModels().get(config)
    result = walk(decode(parse_cpg(cpg_xml)), config, hexapod, record_qpos=True)
    if result.status is not Status.OK:
        raise ValueError(f"the walk ended {result.status.value}: {result.error}")
    return Motion(hexapod.model, result.qpos_path, result.body_path, 0.9)
