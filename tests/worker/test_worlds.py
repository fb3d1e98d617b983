"""The papers' worlds, damage and range finders, on the real simulator."""

from __future__ import annotations

import dataclasses
import json
import subprocess

import mujoco
import numpy as np
import pytest

from snakebot.common.compiler import compile_genotype
from snakebot.common.config import ConfigError
from snakebot.common.damage import DamageError, parse_damage, spread
from snakebot.common.genotype import Genotype, Sensor, call, const, parse, serialise, terminal
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.common.worlds import WORLDS
from snakebot.entry import snakebot_command
from snakebot.worker.control import TableController, control_table
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache, build_model
from snakebot.worker.sensing import RangeFinders
from snakebot.worker.trial import run_trial
from tests.conftest import EXAMPLES, example


@pytest.mark.parametrize("env", list(WORLDS))
def test_every_environment_builds_and_runs_a_short_trial(env, models):
    result = evaluate_xml(example("sidewinder"), SimConfig(env=env, duration=1.0), models)
    assert result.status is Status.OK, result.error
    assert np.isfinite(result.fitness)


def test_the_same_seed_gives_the_same_layout_in_two_processes():
    def model_text(seed: int) -> str:
        return subprocess.run(snakebot_command("model", "--set", "sim.env='terrain'", "--set",
                                               f"sim.env_seed={seed}"),
                              capture_output=True, text=True, check=True).stdout
    assert model_text(5) == model_text(5)
    assert model_text(5) != model_text(6)
    assert model_text(5).count('name="rock') == 40


def test_sidewinder_is_slower_on_terrain_than_on_flat_ground(sim, models):
    flat = evaluate_xml(example("sidewinder"), sim, models)
    terrain = evaluate_xml(example("sidewinder"), dataclasses.replace(sim, env="terrain"),
                           models)
    assert terrain.fitness < 0.95 * flat.fitness


def test_obstacle_speed_counts_the_distance_made_not_the_path_wandered(sim):
    # Until 2026-12-14 it was the path length sampled at the control rate, and stage 2 of the
    # incremental splits evolved a tumbler that thrashed in place: path 7.6 m, net 0.70 m,
    # fitness 253 against the hand-written sidewinder's 212 (4.4 m made among the boxes).
    obstacles = dataclasses.replace(sim, env="obstacles")
    angle = np.linspace(0, 40 * np.pi, 401)
    thrashing = np.stack([0.05 * np.sin(angle), 0.05 * np.cos(angle) - 0.05,
                          np.full_like(angle, 0.05)], axis=1)  # 20 circles back to the start
    straight = np.linspace([0, 0, 0.05], [sim.body_length, 0, 0.05], 401)
    assert WORLDS["obstacles"].fitness(thrashing, obstacles) == pytest.approx(0, abs=1e-9)
    assert WORLDS["obstacles"].fitness(straight, obstacles) == pytest.approx(50.0)


def _boxes(sim: SimConfig, prefix: str) -> list[np.ndarray]:
    model = build_model(sim).model
    return [model.geom_pos[g].copy() for g in range(model.ngeom)
            if mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g).startswith(prefix)]


@pytest.mark.parametrize("env, prefix, count, half", [("terrain", "rock", 40, 3.0),
                                                      ("obstacles", "obstacle", 150, 4.0)])
def test_a_scaled_field_keeps_its_density_and_covers_more_ground(env, prefix, count, half):
    boxes = _boxes(SimConfig(env=env), prefix)
    assert len(boxes) == count and max(np.abs(b[:2]).max() for b in boxes) <= half
    wide = _boxes(SimConfig(env=env, field_scale=2.5), prefix)
    assert len(wide) == round(count * 2.5 ** 2)
    assert half < max(np.abs(b[:2]).max() for b in wide) <= 2.5 * half
    with pytest.raises(ConfigError, match="field_scale"):
        SimConfig(env=env, field_scale=0.0)


def test_a_longer_corridor_needs_more_ground_for_120():
    three, seven = SimConfig(env="corridor"), SimConfig(env="corridor", corridor_length=7.0)
    path = np.linspace([0, 0, 0.05], [4.0, 0, 0.05], 401)  # 4 m straight along the corridor
    assert WORLDS["corridor"].fitness(path, three) == 120.0
    assert WORLDS["corridor"].fitness(path, seven) == pytest.approx(120.0 * 4 / 7)
    blocks = _boxes(seven, "block")
    assert len(_boxes(three, "block")) == 3 and len(blocks) == 8  # every 0.8 m to 6.8 m
    assert max(b[0] for b in blocks) == pytest.approx(6.8)
    assert len(_boxes(seven, "pebble")) > len(_boxes(three, "pebble")) == 20
    wall = build_model(seven).model
    left = mujoco.mj_name2id(wall, mujoco.mjtObj.mjOBJ_GEOM, "corridorl")
    assert wall.geom_pos[left][0] + wall.geom_size[left][0] == pytest.approx(8.5)


def test_a_wider_corridor_moves_its_walls_and_blocks_and_keeps_its_box_density():
    five, twenty = SimConfig(env="corridor"), SimConfig(env="corridor", corridor_width=20.0)
    for sim in (five, twenty):
        model = build_model(sim).model
        left = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "corridorl")
        inner = model.geom_pos[left][1] - model.geom_size[left][1]
        assert inner == pytest.approx(sim.corridor_width * sim.diameter / 2)
        for block in _boxes(sim, "block"):  # from the midline to a wall
            assert abs(block[1]) == pytest.approx(inner / 2)
    assert len(_boxes(twenty, "pebble")) == 4 * len(_boxes(five, "pebble")) == 80
    assert max(abs(b[1]) for b in _boxes(twenty, "pebble")) > 2.5 * five.diameter


def test_the_corridor_can_lose_its_blocks_or_its_boxes():
    no_blocks = SimConfig(env="corridor", corridor_blocks=False)
    no_boxes = SimConfig(env="corridor", corridor_boxes=False)
    assert not _boxes(no_blocks, "block") and len(_boxes(no_blocks, "pebble")) == 20
    assert not _boxes(no_boxes, "pebble") and len(_boxes(no_boxes, "block")) == 3
    with pytest.raises(ConfigError, match="corridor_width"):
        SimConfig(env="corridor", corridor_width=0.5)


def test_sidewinder_is_slower_among_obstacles_than_on_flat_ground(sim, models):
    flat = evaluate_xml(example("sidewinder"), sim, models)
    obstacles = evaluate_xml(example("sidewinder"), dataclasses.replace(sim, env="obstacles"),
                             models)
    assert obstacles.status is Status.OK and obstacles.fitness < 0.9 * flat.fitness


def test_damaging_eight_segments_slows_it_and_one_slows_it_less(sim, models):
    intact = evaluate_xml(example("sidewinder"), sim, models).fitness
    one = evaluate_xml(example("sidewinder"), dataclasses.replace(sim, damage="spread:1"),
                       models).fitness
    eight = evaluate_xml(example("sidewinder"), dataclasses.replace(sim, damage="spread:8"),
                         models).fitness
    assert eight < one < intact and eight < 0.5 * intact


def test_a_frozen_joint_does_not_move_while_the_others_do():
    sim = SimConfig(duration=4.0, damage="frozen:5")
    snake = build_model(sim)
    table = np.full((sim.control_steps, 2 * sim.joints), 0.4)
    table[:, 0::2] *= np.sin(np.arange(sim.control_steps) * 0.3)[:, None]
    outcome = run_trial(snake, sim, TableController(table), record_qpos=True)
    def angle(name: str) -> np.ndarray:
        joint = mujoco.mj_name2id(snake.model, mujoco.mjtObj.mjOBJ_JOINT, name)
        return outcome.qpos_path[:, snake.model.jnt_qposadr[joint]]
    assert np.abs(angle("yaw5")).max() < 0.01 and np.abs(angle("pitch5")).max() < 0.01
    assert np.abs(angle("yaw4")).max() > 0.3


def test_damage_specs_and_their_shorthands():
    assert spread(1, 15) == [7] and len(spread(8, 15)) == 8 and spread(2, 15) == [0, 13]
    damage = parse_damage("dead:3+7, dead-yaw:1, frozen:9")
    assert damage.dead_yaw == {1, 3, 7} and damage.dead_pitch == {3, 7}
    assert damage.frozen == {9}
    assert parse_damage("tail-frozen:6").frozen == frozenset(spread(6, 15))
    assert parse_damage("").intact
    for bad in ("dead:14", "dead:x", "melted:2", "spread:0", "dead"):
        with pytest.raises(DamageError):
            parse_damage(bad)
    with pytest.raises(ConfigError, match=r"sim\.damage"):
        SimConfig(damage="dead:99")


def test_range_finder_reads_higher_as_the_wall_gets_closer_and_zero_on_open_ground():
    models = ModelCache()
    for env, expect_hit in (("high-pen", True), ("flat", False)):
        sim = SimConfig(env=env)
        snake = models.get(sim)
        data = snake.workspace
        mujoco.mj_resetData(snake.model, data)
        finders = RangeFinders(snake, Sensor(orientation=0.0, range=2.0, threshold=-1.0),
                               sim.joints)
        readings = []
        for y in (0.0, 0.5, 1.0):  # the robot moved towards the north wall (y = 1.2)
            data.qpos[1] = y
            mujoco.mj_forward(snake.model, data)
            readings.append(finders.readings(data))
        if expect_hit:
            assert np.all(readings[0] > 0) and np.all(np.diff([r[0] for r in readings]) > 0)
        else:
            assert all(np.all(r == 0) for r in readings)
        silent = RangeFinders(snake, Sensor(0.0, 2.0, threshold=0.5), sim.joints)
        assert np.all(silent.readings(data) == 0)  # not firing: the joint is straight


def test_range_finders_cast_rays_for_the_firing_ones_only_and_read_as_every_ray_would(models):
    sim = SimConfig(env="corridor", duration=3.0)
    snake = models.get(sim)
    sensor = Sensor(orientation=0.3, range=1.5, threshold=0.05)
    finders = RangeFinders(snake, sensor, sim.joints)
    gates = [snake.model.jnt_qposadr[mujoco.mj_name2id(snake.model, mujoco.mjtObj.mjOBJ_JOINT,
                                                       f"pitch{j}")] for j in range(sim.joints)]
    drive = TableController(control_table(compile_genotype(parse(example("sidewinder"))), sim))
    seen = []

    class Checking:
        def targets(self, step: int, sim_time: float) -> np.ndarray:
            data = snake.workspace
            distance = finders.distances(data)
            firing = data.qpos[gates] > sensor.threshold
            expected = np.where(firing & (distance <= sensor.range), (sensor.range - np.minimum(
                distance, sensor.range)) / sensor.range, 0.0)
            readings = finders.readings(data)
            assert np.array_equal(readings, expected), step
            seen.append((firing.sum(), (readings > 0).sum()))
            return drive.targets(step, sim_time)

    assert run_trial(snake, sim, Checking()).status is Status.OK
    firing, hits = np.array(seen).T
    assert (firing > 0).any() and (firing < sim.joints).any() and hits.sum() > 0


def test_sensing_genotype_runs_closed_loop_and_reacts_to_what_it_sees(models):
    program = call("sin", call("add", call("mul", terminal("time"), const(6.0)),
                               call("mul", terminal("lrf"), const(3.0))))
    sensing = Genotype(program, call("mul", terminal("adf"), const(0.5)),
                       Sensor(orientation=0.0, range=2.0, threshold=-1.0))
    blind = Genotype(call("sin", call("mul", terminal("time"), const(6.0))),
                     call("mul", terminal("adf"), const(0.5)))
    for env, same in (("flat", True), ("high-pen", False)):
        sim = SimConfig(env=env, duration=4.0)
        a = evaluate_xml(serialise(sensing), sim, models)
        b = evaluate_xml(serialise(blind), sim, models)
        assert a.status is b.status is Status.OK
        # No obstacle: lrf reads 0 all along, and the closed loop drives the robot as the
        # precomputed table does (to the last bits of numpy's vectorised sin).
        close = abs(a.fitness - b.fitness) <= 1e-6 * max(1.0, b.fitness)
        assert close is same


def test_evaluate_command_takes_env_and_damage():
    proc = subprocess.run(snakebot_command("evaluate", str(EXAMPLES / 'sidewinder.xml'), "--json", "--env",
                                           "tunnel", "--damage", "spread:2", "--set",
                                           "sim.duration=1.0"),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and json.loads(proc.stdout)["status"] == "ok"
    proc = subprocess.run(snakebot_command("evaluate", str(EXAMPLES / 'sidewinder.xml'), "--env", "moon"),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "moon" in proc.stderr


@pytest.mark.parametrize("env", list(WORLDS))
def test_evolve_works_in_every_environment(env, tmp_path):
    proc = subprocess.run(snakebot_command(
        "evolve", "--workers", "0", "--population", "6", "--generations", "1", "--set",
        f"sim.env={env!r}", "--set", "sim.duration=0.4", "--out", str(tmp_path / env)),
        capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert json.loads((tmp_path / env / "summary.json").read_text())["generations"] == 1


def test_the_corridor_keeps_a_sidewinder_between_its_walls(models):
    sim = SimConfig(env="corridor")
    result = evaluate_xml(example("sidewinder"), sim, models)
    assert result.status is Status.OK, result.error
    assert np.abs(result.com_path[:, 1]).max() < 2.5 * sim.diameter  # the half width
    assert result.fitness < 120.0  # going round the corridor is not clearing it
