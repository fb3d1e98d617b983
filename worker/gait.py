"""The gait measures of a trial, computed from its recorded sensors (see common/gait.py).

Every row of the trial's ``sensor_path`` is one control step: the segments' contacts with
the ground and fixed obstacles, their positions and orientations, and every servo's force
and velocity. All measures are vectorised over the rows; none runs inside the simulation
loop.
"""

from __future__ import annotations

import math

import numpy as np

from snakebot.common.gait import (
    REST_SPEED_FRACTION,
    TOUCH_GAP_FRACTION,
    GaitMeasures,
    classify,
)
from snakebot.common.sim_config import SimConfig
from snakebot.worker.model import SnakeModel

GRAVITY = 9.81
OVERLAP_FRACTION = 0.1  # overlap beyond this share of a diameter counts as passing through
ELONGATED_RATIO = 0.5  # head-tail distance over body length
EIGENVALUE_RATIO = 4.0
WINDOW_S = 1.0
SAMPLE_S = 0.2  # shapes, overlaps and rolling are read at this interval
IN_PLANE = 0.7  # an axis counts for rolling while this much of it lies in the rolling plane


def _side_and_up_axes(quaternions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The local y (left) and z (up) axes in world coordinates of unit quaternions
    (w, x, y, z), shape (..., 4) -> two arrays (..., 3)."""
    q = quaternions / np.linalg.norm(quaternions, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    side = np.stack([2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)], -1)
    up = np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], -1)
    return side, up


def roll_turns(quaternions: np.ndarray, direction: np.ndarray) -> float:
    """Mean net turns of the segments about the horizontal axis across ``direction``.

    A segment rolls when its cross-section turns over: its up axis (or its left axis, for a
    segment lying on its side) winds around the horizontal axis perpendicular to the path.
    The axis's angle in the vertical plane along the path is read at the rows where the
    axis lies well in that plane (``IN_PLANE``; an axis along the rolling axis says
    nothing), consecutive readings joined by the shorter way round, and its net change, in
    turns, counts. A sidewinder's segments tilt back and forth (their orientations trace
    cones) without turning over; a rolling body's and a wheel's turn.

    Args:
        quaternions: Segment orientations, shape (rows, segments, 4).
        direction: Unit horizontal vector of the net displacement.
    """
    rows = np.arange(quaternions.shape[0])[None, :, None]
    axes = np.stack(_side_and_up_axes(quaternions))  # (2, rows, segments, 3)
    along, vertical = axes @ direction, axes[..., 2]  # (2, rows, segments)
    in_plane = along * along + vertical * vertical > IN_PLANE * IN_PLANE
    angle = np.arctan2(along, vertical)
    # Hold each reading through the rows where the axis leaves the plane (before the first
    # reading: the first one), then unwrap: gaps are joined the shorter way round.
    last = np.maximum.accumulate(np.where(in_plane, rows, -1), axis=1)
    first = np.argmax(in_plane, axis=1)[:, None, :]
    held = np.take_along_axis(angle, np.where(last < 0, first, last), axis=1)
    unwrapped = np.unwrap(held, axis=1)
    net = np.where(in_plane.any(axis=1), unwrapped[:, -1] - unwrapped[:, 0], 0.0)
    return float(np.abs(net).max(axis=0).mean() / (2 * math.pi))


def _closest_pairs(positions: np.ndarray) -> np.ndarray:
    """Per row: the smallest distance between two segments that are not neighbours."""
    count = positions.shape[1]
    first, second = np.triu_indices(count, k=2)  # every pair but neighbours
    difference = positions[:, first] - positions[:, second]
    closest: np.ndarray = np.sqrt(np.einsum("rpk,rpk->rp", difference, difference).min(axis=1))
    return closest


def resting_contacts(positions: np.ndarray, contacts: np.ndarray, com: np.ndarray,
                     control_dt: float) -> np.ndarray:
    """Per row and segment: whether the segment touches the ground at rest, its centre's
    horizontal speed under ``REST_SPEED_FRACTION`` of the body's mean speed (net
    displacement over the trial's duration, at least 1 cm/s). A sidewinder lays each track
    down while that part of the body rests; a rolling, sliding or skidding segment moves
    while it touches.

    Args:
        positions: Segment centres per row, (rows, segments, 3).
        contacts: Per row and segment, whether it touches the ground or a fixed obstacle.
        com: Centre of mass per row, (rows, 3).
        control_dt: Seconds between rows.
    """
    xy = positions[:, :, :2]
    speed = np.zeros(xy.shape[:2])
    if len(xy) > 2:
        speed[1:-1] = np.linalg.norm(xy[2:] - xy[:-2], axis=-1) / (2 * control_dt)
        speed[0], speed[-1] = speed[1], speed[-2]
    duration = control_dt * max(len(xy) - 1, 1)
    body_speed = float(np.linalg.norm(com[-1, :2] - com[0, :2])) / duration
    resting: np.ndarray = contacts & (speed < REST_SPEED_FRACTION * max(body_speed, 0.01))
    return resting


def sidewinding_index(com: np.ndarray, positions: np.ndarray, overlap: np.ndarray,
                      rows_per_window: int, body_length: float) -> tuple[float, float]:
    """The sidewinding index and the share of windows it counted (vectorised over windows).

    Args:
        com: Centre of mass per row, (rows, 3).
        positions: Segment centres per row, (rows, segments, 3).
        overlap: Per row, whether segments overlapped.
        rows_per_window: Rows in one window (1 s).
        body_length: The straight body's length.
    """
    starts = np.arange(0, com.shape[0] - rows_per_window, rows_per_window)
    if starts.size == 0:
        return 0.0, 0.0
    rows = starts[:, None] + np.arange(rows_per_window + 1)[None, :]  # (W, R), ends shared
    relative = positions[rows, :, :2] - com[rows, None, :2]          # (W, R, S, 2)
    points = relative.reshape(len(starts), -1, 2)
    centred = points - points.mean(axis=1, keepdims=True)
    sxx = (centred[..., 0] ** 2).mean(axis=1)
    syy = (centred[..., 1] ** 2).mean(axis=1)
    sxy = (centred[..., 0] * centred[..., 1]).mean(axis=1)
    # Eigen-decomposition of each 2 x 2 covariance, in closed form.
    half_trace, gap = (sxx + syy) / 2, np.hypot((sxx - syy) / 2, sxy)
    major, minor = half_trace + gap, half_trace - gap
    angle = 0.5 * np.arctan2(2 * sxy, sxx - syy)  # of the major axis
    axis = np.stack([np.cos(angle), np.sin(angle)], -1)
    head_tail = np.linalg.norm(positions[rows, 0, :2] - positions[rows, -1, :2],
                               axis=-1).mean(axis=1)
    elongated = (head_tail > ELONGATED_RATIO * body_length) | (
        major > EIGENVALUE_RATIO * np.maximum(minor, 1e-12))
    counted = elongated & ~overlap[rows].any(axis=1)
    displacement = com[rows[:, -1], :2] - com[rows[:, 0], :2]
    length = np.linalg.norm(displacement, axis=-1)
    cross = np.abs(displacement[:, 0] * axis[:, 1] - displacement[:, 1] * axis[:, 0])
    total = length[counted].sum()
    index = float(cross[counted].sum() / total) if total > 0 else 0.0
    return index, float(counted.mean())


def measure_gait(com: np.ndarray, sensor_path: np.ndarray, snake: SnakeModel,
                 sim: SimConfig) -> GaitMeasures:
    """Every gait measure of a complete trial, and its class.

    Args:
        com: Centre-of-mass path, (rows, 3), every row finite.
        sensor_path: The trial's sensor rows, (rows, nsensordata).
        snake: The model (gives the sensors' layout).
        sim: Body size, mass, control period, duration.

    Returns:
        The measures.
    """
    slices = snake.sensor_slices()
    rows = sensor_path.shape[0]
    segments = len(snake.segment_bodies)
    contacts = sensor_path[:, slices["contact"]] > 0
    positions = sensor_path[:, slices["position"]].reshape(rows, segments, 3)
    quaternions = sensor_path[:, slices["orientation"]].reshape(rows, segments, 4)
    power = np.abs(sensor_path[:, slices["force"]] * sensor_path[:, slices["velocity"]]).sum(
        axis=1)
    radius = sim.diameter / 2
    # Shapes, overlaps and rolling are read every SAMPLE_S (5 samples a second): enough for
    # 1 s windows and for a body turning over up to about 15 rad/s, at a fraction of the
    # cost of every row.
    stride = max(1, round(SAMPLE_S / sim.control_dt))
    sampled = slice(0, rows, stride)
    closest = _closest_pairs(positions[sampled])
    overlap = closest < sim.diameter * (1.0 - OVERLAP_FRACTION)
    touching = float((closest < sim.diameter * (1.0 + TOUCH_GAP_FRACTION)).mean())
    resting = resting_contacts(positions, contacts, com, sim.control_dt)
    resting_share = float(resting.sum() / contacts.sum()) if contacts.any() else 0.0
    displacement = com[-1, :2] - com[0, :2]
    distance = float(np.linalg.norm(displacement))
    if distance > 1e-9:
        turns = roll_turns(quaternions[sampled],
                           np.array([displacement[0], displacement[1], 0.0]) / distance)
    else:
        turns = 0.0
    index, elongated = sidewinding_index(com[sampled], positions[sampled], overlap,
                                         max(1, round(WINDOW_S / (stride * sim.control_dt))),
                                         sim.body_length)
    airborne = float((~contacts.any(axis=1)).mean())
    mean_power = float(power[:-1].mean()) if rows > 1 else 0.0
    weight = sim.segments * sim.segment_mass * GRAVITY
    cost = mean_power * sim.duration / (weight * distance) if distance > 1e-3 else None
    head_tail = np.linalg.norm(positions[:, 0, :] - positions[:, -1, :], axis=-1)
    return GaitMeasures(
        sidewinding_index=index,
        elongation=float(head_tail.mean() / ((segments - 1) * sim.diameter)),
        elongated_share=elongated,
        airborne_share=airborne,
        ground_contacts=float(contacts.sum(axis=1).mean()),
        max_lift_m=float(positions[:, :, 2].max() - radius),
        self_overlap=float(overlap.mean()),
        roll_turns=turns,
        power_w=mean_power,
        cost_of_transport=cost,
        gait=classify(distance / sim.body_length, airborne, touching, turns, index,
                      resting_share),
        self_touch=touching,
        resting_share=resting_share,
    )
