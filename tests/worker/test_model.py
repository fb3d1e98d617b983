"""The generated MuJoCo model: structure and the joint-angle convention."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from snakebot.common.damage import parse_damage
from snakebot.common.genotype import parse
from snakebot.common.sim_config import SimConfig
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache, build_model
from tests.conftest import example


def test_model_has_a_middle_free_joint_and_two_servos_per_joint(sim):
    snake = build_model(sim)
    m = snake.model
    assert m.nu == 2 * sim.joints == 28
    assert m.nq == 7 + 28
    free = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "root")
    assert m.jnt_bodyid[free] == snake.root_body == snake.segment_bodies[7]
    assert m.opt.timestep == pytest.approx(0.008)
    assert m.body_subtreemass[snake.root_body] == pytest.approx(7.5)


def test_without_self_collision_the_robot_passes_through_itself(sim):
    import dataclasses

    m = build_model(dataclasses.replace(sim, self_collision=False)).model
    robot = [g for g in range(m.ngeom) if m.geom_bodyid[g] != 0]
    for a in robot:
        for b in robot:
            assert not (m.geom_contype[a] & m.geom_conaffinity[b])


@pytest.mark.parametrize("axis", ["yaw", "pitch"])
def test_same_angle_on_every_joint_bends_both_halves_the_same_way(sim, axis):
    """Joint i's angle is segment i+1 relative to segment i on both sides of the root."""
    snake = build_model(sim)
    m = snake.model
    d = mujoco.MjData(m)
    for j in range(sim.joints):
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{axis}{j}")
        d.qpos[m.jnt_qposadr[jid]] = 0.2
    mujoco.mj_kinematics(m, d)
    pos = d.xpos[list(snake.segment_bodies)]
    # Heading of each link from segment i+1 to segment i (tail to head direction).
    vec = pos[:-1] - pos[1:]
    plane = (0, 1) if axis == "yaw" else (0, 2)
    angles = np.unwrap(np.arctan2(vec[:, plane[1]], vec[:, plane[0]]))
    turns = np.diff(angles)
    # A uniform arc: every neighbour pair turns by the same angle, in the same sense.
    np.testing.assert_allclose(np.abs(turns), 0.2, atol=1e-9)
    assert len(set(np.sign(turns).tolist())) == 1


def test_cache_compiles_a_model_once_per_model_relevant_config(sim):
    cache = ModelCache()
    first = cache.get(sim)
    assert cache.get(dataclasses.replace(sim, duration=4.0, forward_only=True)) is first
    assert cache.get(dataclasses.replace(sim, kp=40.0)) is not first


def test_model_follows_its_config():
    sim = SimConfig(segments=9, diameter=0.2, joint_limit_deg=30.0)
    m = build_model(sim).model
    assert m.nu == 16
    assert m.jnt_range[1] == pytest.approx(np.radians([-30, 30]))


@pytest.mark.parametrize("env, skipped", [("flat", True), ("terrain", True), ("pile", False)])
def test_the_island_search_is_skipped_only_where_the_robot_moves_alone(env, skipped):
    sim = SimConfig(env=env, duration=2.0)
    models = ModelCache()
    model = models.get(sim).model
    island_bit = int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
    assert bool(model.opt.disableflags & island_bit) is skipped
    if skipped:  # and the trial is the same, bit for bit, with the search on
        genotype = parse(example("sidewinder"))
        without = evaluate_genotype(genotype, sim, models)
        model.opt.disableflags &= ~island_bit
        assert evaluate_genotype(genotype, sim, models).fitness == without.fitness


def _free_servo_peak_speed(sim: SimConfig, seconds: float = 0.6) -> float:
    """Peak speed of one yaw servo driving two segments in zero gravity without contacts:
    the servo's own torque and damping are the only torques on the joint."""
    snake = build_model(sim)
    model, data = snake.model, snake.workspace
    model.opt.gravity[:] = 0.0
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    mujoco.mj_resetData(model, data)
    servo = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "yaw0_servo")
    dof = model.jnt_dofadr[model.actuator_trnid[servo, 0]]
    data.ctrl[servo] = sim.joint_limit  # far from 0: the servo saturates at once
    peak = 0.0
    for _ in range(round(seconds / model.opt.timestep)):
        mujoco.mj_step(model, data)
        peak = max(peak, abs(float(data.qvel[dof])))
    return peak


@pytest.mark.parametrize("speed", [1.0, 2.0, math.pi])
def test_a_servo_turning_freely_reaches_but_never_passes_its_no_load_speed(speed):
    sim = SimConfig(segments=2, joint_limit_deg=90.0, no_load_speed=speed)
    peak = _free_servo_peak_speed(sim)
    assert 0.9 * speed < peak <= speed * (1 + 1e-6)


def test_without_a_no_load_speed_the_damping_sets_the_speed_as_before():
    sim = SimConfig(segments=2, joint_limit_deg=90.0)
    assert sim.servo_damping == sim.damping
    assert 0.9 * 6.0 < _free_servo_peak_speed(sim) <= 6.0 * (1 + 1e-6)  # 3 N m / 0.5
    # The 3 N m robot is the no-load speed 6 rad/s robot, to the byte.
    assert (build_model(SimConfig()).mjcf
            == build_model(SimConfig(no_load_speed=6.0)).mjcf)


def test_the_no_load_speed_damps_driven_joints_and_leaves_dead_ones_to_their_gears():
    sim = SimConfig(no_load_speed=2.0, damage="spread:2")
    damage = parse_damage(sim.damage, sim.segments)
    dead = {"yaw": damage.dead_yaw, "pitch": damage.dead_pitch}
    assert dead["yaw"] and dead["pitch"]
    model = build_model(sim).model
    for joint in range(sim.joints):
        for axis_name in ("yaw", "pitch"):
            jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{axis_name}{joint}")
            expected = sim.damping if joint in dead[axis_name] else sim.torque_limit / 2.0
            assert model.dof_damping[model.jnt_dofadr[jid]] == pytest.approx(expected)
    assert model.dof_damping[:6].tolist() == [0.0] * 6  # the free joint is never damped
