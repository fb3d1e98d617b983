"""From program values to servo targets: the papers' mapping and the open readings."""

from __future__ import annotations

import math

import numpy as np
import pytest

from snakebot.common.compiler import compile_genotype
from snakebot.common.genotype import Genotype, call, const, terminal
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import control_table
from snakebot.worker.model import MAX_SERVO_VELOCITY

YAW, PITCH = slice(0, None, 2), slice(1, None, 2)


def table(genh, genv, **sim):
    return control_table(compile_genotype(Genotype(genh, genv)), SimConfig(**sim))


def test_genh_drives_pitch_and_genv_yaw_as_the_papers_say():
    targets = table(const(0.2), const(-0.1))
    assert targets.shape == (400, 28)
    assert np.all(targets[:, PITCH] == 0.2) and np.all(targets[:, YAW] == -0.1)
    legacy = table(const(0.2), const(-0.1), genh_drives="yaw")
    assert np.all(legacy[:, YAW] == 0.2) and np.all(legacy[:, PITCH] == -0.1)


@pytest.mark.parametrize("value", [5.0, -5.0])
def test_targets_are_clipped_to_the_joint_limits(value):
    targets = table(const(value), terminal("adf"), duration=0.4)
    assert np.all(np.abs(targets) == pytest.approx(math.radians(45)))


def test_adf_sees_the_unclipped_horizontal_value():
    targets = table(const(2.0), call("sub", terminal("adf"), const(1.5)), duration=0.12)
    assert targets[0, 0] == pytest.approx(0.5)  # yaw = 2.0 - 1.5, not clip(2.0) - 1.5


def test_units_and_what_time_and_segment_count():
    assert table(const(30.0), const(0.0), angle_unit="degree")[0, 1] == pytest.approx(
        math.radians(30))
    assert table(const(0.5), const(0.0), angle_unit="limit")[0, 1] == pytest.approx(
        math.radians(22.5))
    seconds = table(terminal("time"), const(0.0), joint_limit_deg=180, duration=0.4)
    steps = table(terminal("time"), const(0.0), joint_limit_deg=180, duration=0.4,
                  time_unit="control-steps")
    assert seconds[3, 1] == pytest.approx(0.12) and steps[3, 1] == 3.0
    index = {reading: table(call("mul", const(0.01), terminal("segment")), const(0.0),
                            segment_index=reading, duration=0.12)[0, PITCH] * 100
             for reading in ("joint", "turned-segment", "from-tail")}
    assert index["joint"] == pytest.approx(list(range(14)))
    assert index["turned-segment"] == pytest.approx(list(range(1, 15)))
    assert index["from-tail"] == pytest.approx(list(range(13, -1, -1)))


def test_velocity_servos_take_rad_per_s_within_their_bound():
    targets = table(const(100.0), const(1.0), servo="velocity", duration=0.12)
    assert targets[0, 1] == MAX_SERVO_VELOCITY and targets[0, 0] == 1.0
