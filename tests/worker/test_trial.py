"""The trial's two paths, rollout and stepping, on the real simulator."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from snakebot.common.compiler import compile_genotype
from snakebot.common.genotype import parse
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import control_table
from snakebot.worker.model import ModelCache, SnakeModel
from snakebot.worker.trial import (
    TableController,
    TrialOutcome,
    joint_motion,
    roll_out,
    run_trial,
    step_through,
)
from tests.conftest import example


@dataclasses.dataclass(frozen=True)
class RowByRow:
    """A table read row by row: the controller protocol without the table's type."""

    table: np.ndarray

    def targets(self, step: int, sim_time: float) -> np.ndarray:
        return self.table[step]


def assert_same_trial(first: TrialOutcome, second: TrialOutcome) -> None:
    assert first.status is second.status
    assert first.sim_seconds == second.sim_seconds
    np.testing.assert_array_equal(first.com_path, second.com_path)
    np.testing.assert_array_equal(first.sensor_path, second.sensor_path)
    np.testing.assert_array_equal(first.qpos_path, second.qpos_path)


def table_of(name: str, sim: SimConfig) -> np.ndarray:
    return control_table(compile_genotype(parse(example(name))), sim)


SETTINGS = {  # 150, 25, 125 and 125 control steps: rollout chunks of 100 and less
    "flat": SimConfig(duration=6.0),
    "pile": SimConfig(env="pile", duration=1.0),
    "frozen-joints": SimConfig(damage="frozen:3,frozen:9", duration=5.0),
    "RK4-control-every-step": SimConfig(integrator="RK4", control_dt=0.008, duration=1.0),
}


@pytest.mark.parametrize("gait", ["sidewinder", "caterpillar"])
@pytest.mark.parametrize("setting", list(SETTINGS))
def test_rollout_gives_the_stepped_trial_bit_for_bit(gait, setting, models: ModelCache):
    sim = SETTINGS[setting]
    snake = models.get(sim)
    table = table_of(gait, sim)
    rolled = roll_out(snake, sim, table, record_qpos=True)
    assert rolled is not None, "the rollout path handed a warning-free trial to stepping"
    stepped = step_through(snake, sim, RowByRow(table), record_qpos=True)
    assert stepped.status is Status.OK
    assert_same_trial(rolled, stepped)
    assert np.ptp(rolled.com_path[:, 0]) > 0.01  # the trial moved: the test compares motion


def test_the_centre_of_mass_sensor_reads_the_whole_robot(models: ModelCache):
    sim = SimConfig(duration=1.0)
    snake: SnakeModel = models.get(sim)
    outcome = roll_out(snake, sim, table_of("sidewinder", sim))
    data = snake.workspace
    np.testing.assert_array_equal(outcome.com_path[-1], data.subtree_com[snake.root_body])
    masses = snake.model.body_mass[1:, None]
    whole = (masses * data.xipos[1:]).sum(axis=0) / masses.sum()
    np.testing.assert_allclose(outcome.com_path[-1], whole, atol=1e-12)


def test_a_warning_hands_the_trial_to_stepping(models: ModelCache):
    sim = SimConfig(duration=2.0)
    snake = models.get(sim)
    table = table_of("sidewinder", sim)
    table[10:12] = np.nan  # MuJoCo zeroes bad controls with a warning and goes on
    assert roll_out(snake, sim, table) is None
    outcome = run_trial(snake, sim, TableController(table), record_qpos=True)
    assert snake.workspace.warning[mujoco.mjtWarning.mjWARN_BADCTRL].number > 0
    assert_same_trial(outcome, step_through(snake, sim, RowByRow(table), record_qpos=True))
    assert outcome.status is Status.OK


def test_a_diverging_table_is_unstable_on_both_paths(models: ModelCache):
    violent = SimConfig(timestep=0.04, integrator="Euler", armature=0.0, damping=0.0,
                        kp=5000.0, torque_limit=10000.0, duration=2.0)
    snake = models.get(violent)
    table = table_of("sidewinder", violent)
    outcome = run_trial(snake, violent, TableController(table))
    assert outcome.status is Status.UNSTABLE
    assert_same_trial(outcome, step_through(snake, violent, RowByRow(table)))


def test_the_deadline_stops_a_rolled_out_trial_between_chunks(models: ModelCache):
    sim = SimConfig(duration=4.0)
    outcome = roll_out(models.get(sim), sim, table_of("sidewinder", sim), deadline=0.0)
    assert outcome.status is Status.TIMEOUT
    assert "step 100" in outcome.error
    assert np.isfinite(outcome.com_path[:100]).all() and np.isnan(outcome.com_path[100:]).all()


def test_a_runge_kutta_trial_is_integrated_with_runge_kutta(models: ModelCache):
    every_step = {"control_dt": 0.008, "duration": 1.0}
    runge_kutta = SimConfig(integrator="RK4", **every_step)
    euler = SimConfig(integrator="Euler", **every_step)
    paths = [step_through(models.get(sim), sim, RowByRow(table_of("sidewinder", sim))).com_path
             for sim in (runge_kutta, euler)]
    assert np.abs(paths[0] - paths[1]).max() > 1e-6  # mj_step2 alone would give Euler's


def test_a_table_of_the_wrong_shape_is_refused(models: ModelCache):
    sim = SimConfig(duration=1.0)
    table = table_of("sidewinder", sim)
    with pytest.raises(ValueError, match="control table of shape"):
        roll_out(models.get(sim), sim, table[:, :-1])
    with pytest.raises(ValueError, match="control table of shape"):
        roll_out(models.get(sim), sim, table[:-1])


@pytest.mark.parametrize("sim", [SimConfig(duration=2.0),
                                 SimConfig(duration=2.0, torque_limit=2.0, no_load_speed=3.1)])
def test_joint_motion_reads_each_servo_within_its_torque(sim: SimConfig, models: ModelCache):
    snake = models.get(sim)
    outcome = run_trial(snake, sim, TableController(table_of("sidewinder", sim)))
    speeds, forces = joint_motion(outcome, snake)
    actuators = snake.model.nu
    assert speeds.shape == forces.shape == (outcome.com_path.shape[0], actuators)
    assert speeds.min() >= 0 and forces.min() >= 0
    assert speeds.max() > 0.1  # the joints turned
    assert forces.max() <= sim.torque_limit + 1e-9  # a servo never pushes past its stall torque
    if sim.no_load_speed:
        assert sim.servo_top_speed == pytest.approx(sim.no_load_speed)
    else:
        assert sim.servo_top_speed == pytest.approx(sim.torque_limit / sim.damping)
