"""The best gait as the page animates it: every segment's path, and the world's obstacles.

The dashboard re-simulates the best program under its run's ``[sim]`` settings (the one
trial evaluation ran: :func:`snakebot.analysis.gait.record_gait`), so the page draws the
segments' recorded centres, not a picture. Loose obstacles (the pile's boxes) are drawn
where they start.
"""

from __future__ import annotations

import math
import tomllib
from typing import Any

import mujoco
import numpy as np

from snakebot.analysis.gait import record_gait
from snakebot.common.config import ConfigError, config_from_mapping
from snakebot.common.genotype import GenotypeError, parse
from snakebot.common.worlds import OBSTACLE_GROUP
from snakebot.worker.model import ModelCache

FRAMES_PER_SECOND = 12.5
_SHAPES = {mujoco.mjtGeom.mjGEOM_BOX: "box", mujoco.mjtGeom.mjGEOM_SPHERE: "sphere",
           mujoco.mjtGeom.mjGEOM_CYLINDER: "cylinder", mujoco.mjtGeom.mjGEOM_CAPSULE: "capsule",
           mujoco.mjtGeom.mjGEOM_ELLIPSOID: "sphere"}


def obstacles(model: mujoco.MjModel) -> list[dict[str, Any]]:
    """The world's obstacle geoms at the start: shape, centre, half sizes, yaw (radians)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    found = []
    for geom in range(model.ngeom):
        shape = _SHAPES.get(int(model.geom_type[geom]))
        if model.geom_group[geom] != OBSTACLE_GROUP or shape is None:
            continue
        matrix = data.geom_xmat[geom].reshape(3, 3)
        found.append({"shape": shape, "pos": np.round(data.geom_xpos[geom], 4).tolist(),
                      "size": np.round(model.geom_size[geom], 4).tolist(),
                      "yaw": round(math.atan2(matrix[1, 0], matrix[0, 0]), 4)})
    return found


def gait_view(xml: str, config_toml: str, models: ModelCache | None = None) -> dict[str, Any]:
    """Simulate a Snakebot program once and return what the page animates.

    Args:
        xml: The program.
        config_toml: Its run's config (``[sim]`` is used).
        models: A model cache to reuse.

    Returns:
        ``{"dt", "frames" (frames x segments x 3, metres), "radius", "obstacles", "status",
        "env"}``, or ``{"error": ...}`` when the program or its config cannot be read.
    """
    try:
        sim = config_from_mapping(tomllib.loads(config_toml)).sim
        genotype = parse(xml)
    except (tomllib.TOMLDecodeError, ConfigError) as exc:
        return {"error": f"the run's config cannot be read: {exc}"}
    except (GenotypeError, RecursionError) as exc:
        return {"error": f"the best program cannot be read: {exc}"}
    models = models or ModelCache()
    gait = record_gait(genotype, sim, models)
    every = max(1, round(1.0 / (FRAMES_PER_SECOND * sim.control_dt)))
    frames = gait.segment_paths[::every]
    frames = frames[np.isfinite(frames).all(axis=(1, 2))]
    return {"dt": every * sim.control_dt, "frames": np.round(frames, 4).tolist(),
            "radius": sim.diameter / 2.0, "obstacles": obstacles(models.get(sim).model),
            "status": str(gait.status), "env": sim.env}
