"""The MuJoCo models researchers already have, unmodified: gymnasium's six locomotion
robots and dm_control's (with includes, meshes, a skin and textures from files) load from
the installed packages, compile as MuJoCo compiles them from their paths, are driven by a
program, and evolve; a falling robot's fall is not travel under gymnasium's healthy rule."""

from __future__ import annotations

import dataclasses
import json

import mujoco
import pytest

from snakebot.common.config import load_config
from snakebot.common.mjcf_config import MjcfConfig, encode_assets
from snakebot.common.result import Status
from snakebot.master.model_files import load_bundle
from snakebot.worker.mjcf import MjcfModels, evaluate_mjcf_xml
from tests.conftest import EXAMPLES
from tests.master.test_checkpoint import snakebot
from tests.model_folders import DM_CONTROL, GYMNASIUM, installed_model

SIDEWINDER = (EXAMPLES / "sidewinder.xml").read_text()
ZERO = (EXAMPLES / "zero.xml").read_text()
MODELS = ([("gymnasium", f"envs/mujoco/assets/{name}.xml") for name in GYMNASIUM]
          + [("dm_control", f"suite/{name}.xml") for name in DM_CONTROL])


def bundled(package: str, relative: str, **fields: object) -> MjcfConfig:
    text, assets = load_bundle(installed_model(package, relative))
    return MjcfConfig(model_xml=text, model_assets=encode_assets(assets), **fields)


@pytest.mark.parametrize(("package", "relative"), MODELS)
def test_a_model_as_its_package_ships_it_compiles_and_is_driven(package, relative):
    settings = bundled(package, relative, duration=0.5)
    robot = MjcfModels().get(settings)
    reference = mujoco.MjModel.from_xml_path(str(installed_model(package, relative)))
    for count in ("nbody", "nq", "nu", "nmesh", "nmeshvert", "ntex", "ntexdata", "nskin"):
        assert getattr(robot.model, count) == getattr(reference, count), count
    assert robot.model.opt.timestep == reference.opt.timestep  # its own step is kept
    assert len(robot.drive.actuators) == reference.nu and robot.drive.idle == ()
    result = evaluate_mjcf_xml(SIDEWINDER, settings, MjcfModels())
    assert result.status is Status.OK and result.sim_seconds > 0.4


def test_dm_controls_dog_brings_its_meshes_skin_and_includes_in_its_bundle():
    dog = bundled("dm_control", "suite/dog.xml")
    assert len(dog.model_assets) > 150 and "<include" not in dog.model_xml
    assert "dog_assets" not in dog.model_xml and ".skn" in dog.model_xml


def test_the_humanoids_fall_is_travel_without_the_healthy_rule_and_ends_the_trial_with_it():
    loose = bundled("gymnasium", "envs/mujoco/assets/humanoid.xml", duration=8.0)
    fallen = evaluate_mjcf_xml(ZERO, loose, MjcfModels())
    assert fallen.status is Status.OK and fallen.fitness > 0.3  # the zero program "travels"
    healthy = dataclasses.replace(loose, healthy_z_range=(1.0, 2.0))  # gymnasium's Humanoid
    ruled = evaluate_mjcf_xml(ZERO, healthy, MjcfModels())
    assert ruled.facts["gait"] == "fell" and ruled.sim_seconds < 1.0
    assert ruled.fitness < 0.1 < fallen.fitness / 3


@pytest.mark.parametrize(("package", "relative", "extra"), [
    ("gymnasium", "envs/mujoco/assets/swimmer.xml", []),
    ("dm_control", "suite/walker.xml", ["--set", "mjcf.fitness=forward"]),
])
def test_a_shipped_model_evolves_from_its_package_folder(tmp_path, package, relative, extra):
    model = installed_model(package, relative)
    run = tmp_path / "run"
    proc = snakebot("evolve", "--problem", "mjcf", "--set", f"problem.model={model}",
                    "--set", "mjcf.duration=1.0", *extra, "--generations", "2",
                    "--population", "8", "--seed", "1", "--workers", "0", "--out", str(run))
    assert proc.returncode == 0, proc.stderr
    records = [json.loads(line) for line in (run / "log.jsonl").read_text().splitlines()]
    assert len(records) == 2 and records[-1]["best_so_far"] >= records[0]["best"]
    assert load_config(run / "config.toml").mjcf.model_xml == load_bundle(model)[0]
