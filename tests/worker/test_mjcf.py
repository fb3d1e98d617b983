"""The mjcf problem's worker side without Zenoh: a user's robot driven by a program, and
every kind of refused model, program or trial coming back as a result with a status."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from snakebot.common import mjcf_model
from snakebot.common.genotype import parse
from snakebot.common.mjcf_config import MjcfConfig, ModelError
from snakebot.common.mjcf_model import biggest_item, compile_bundle
from snakebot.common.mjcf_rules import check_model_text
from snakebot.common.result import Status
from snakebot.problems.mjcf import PROBLEM
from snakebot.worker.mjcf import MjcfModels, control_table, evaluate_mjcf_xml, record_motion

ROOT = Path(__file__).resolve().parents[2]
INCHWORM = (ROOT / "examples" / "robots" / "inchworm.xml").read_text()
SIDEWINDER = (ROOT / "examples" / "sidewinder.xml").read_text()
ZERO = (ROOT / "examples" / "zero.xml").read_text()
SHORT = MjcfConfig(model_xml=INCHWORM, duration=2.0)

TWO_LINKS = """<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <geom type="plane" size="5 5 0.1"/>
    <body pos="0 0 0.05">{root}
      <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.03"/>
      <body pos="0.13 0 0">
        <joint name="j" type="hinge" axis="0 0 1" {joint}/>
        <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.03"/>
      </body>
    </body>
  </worldbody>
  <actuator>{actuator}</actuator>
</mujoco>"""


def robot(root="<freejoint/>", joint='range="-1 1"', actuator='<position joint="j" kp="2"/>'):
    return TWO_LINKS.format(root=root, joint=joint, actuator=actuator)


def program(genh: str, genv: str) -> str:
    return (f"<genotype version='1'><horizontal>{genh}</horizontal>"
            f"<vertical>{genv}</vertical></genotype>")


def test_a_program_moves_the_users_robot_and_the_same_trial_gives_the_same_fitness():
    models = MjcfModels()
    first = evaluate_mjcf_xml(SIDEWINDER, SHORT, models)
    again = evaluate_mjcf_xml(SIDEWINDER, SHORT, MjcfModels())
    still = evaluate_mjcf_xml(ZERO, SHORT, models)
    assert first.status is Status.OK and first.fitness > 0.05
    assert first.facts["gait"] == "moving" and still.facts["gait"] == "still"
    assert first.fitness == again.fitness and first.displacement_m == first.fitness
    assert still.fitness < 0.01
    assert first.com_path.shape == (SHORT.control_steps + 1, 3)


def test_actuators_pair_up_as_the_snakebots_joints_genh_then_genv_with_segment_the_pair():
    settings = MjcfConfig(model_xml=INCHWORM, duration=0.08)
    robot_ = MjcfModels().get(settings)
    table = control_table(parse(program("<mul><segment/><const value='0.1'/></mul>",
                                        "<const value='-0.5'/>")), robot_, settings)
    assert table.shape == (2, 8)
    np.testing.assert_allclose(table[0], [0.0, -0.5, 0.1, -0.5, 0.2, -0.5, 0.3, -0.5])


def test_a_target_is_clipped_to_its_actuators_range_or_else_its_joints():
    for actuator in ('<position joint="j" kp="2" ctrllimited="true" ctrlrange="-0.3 0.3"/>',
                     '<position joint="j" kp="2"/>'):
        settings = MjcfConfig(model_xml=robot(joint='range="-0.3 0.3"', actuator=actuator),
                              duration=0.04)
        table = control_table(parse(program("<const value='2'/>", "<const value='2'/>")),
                              MjcfModels().get(settings), settings)
        assert table.tolist() == [[0.3]]


@pytest.mark.parametrize(("text", "words"), [
    ("not xml <", "not well-formed"),
    ("<robot/>", "not <mujoco>"),
    ("<mujoco><include file='other.xml'/></mujoco>", "<include>"),
    ("<mujoco><asset><mesh name='m' file='m.stl'/></asset></mujoco>", "names a file"),
    ("<mujoco><compiler meshdir='/etc'/></mujoco>", "names a folder"),
    ("<mujoco><asset><texture name='t' type='cube' fileright='/etc/passwd'/></asset></mujoco>",
     "names a file"),
    ("<mujoco><asset><texture name='t' filebogus='x'/></asset></mujoco>", "not a file attribute"),
    ("<!DOCTYPE m [<!ENTITY x 'y'>]><mujoco>&x;</mujoco>", "DTD or entities"),
    ("<mujoco><extension><plugin plugin='p'/></extension></mujoco>", "<extension>"),
    ("<mujoco><worldbody>" + "<body><geom size='0.1'/></body>" * 101 + "</worldbody></mujoco>",
     "101 bodies"),
    ("<mujoco><worldbody><replicate count='100000'><body><geom size='0.1'/></body>"
     "</replicate></worldbody></mujoco>", "<replicate>"),
    ("<mujoco><asset><hfield name='h' nrow='100000' ncol='100000' size='1 1 1 1'/></asset>"
     "</mujoco>", "10,000,000,000 cells"),
    ("<mujoco><asset><texture name='t' type='2d' builtin='checker' width='50000' "
     "height='50000'/></asset></mujoco>", "cells is over"),
    ("", "no model"),
])
def test_a_model_breaking_a_rule_is_refused_before_it_is_compiled(text, words):
    with pytest.raises(ModelError, match=words.replace("(", r"\(")):
        check_model_text(text)
    with pytest.raises(ValueError, match=words.replace("(", r"\(")):
        MjcfConfig(model_xml=text or " ")


def test_an_oversized_model_is_refused():
    with pytest.raises(ValueError, match=r"over the bound|longer than"):
        MjcfConfig(model_xml="<mujoco>" + " " * 300_000 + "</mujoco>")


@pytest.mark.parametrize(("text", "words"), [
    (robot(actuator=""), "no actuator"),
    (robot(actuator='<motor joint="j"/>'), "has no ctrlrange"),
    (robot(joint=""), "has no ctrlrange and its joint no range"),
    (robot(actuator='<position joint="nowhere"/>'), "does not compile"),
    (robot().replace("<worldbody>", "<size memory='1G'/><worldbody>"), "<size memory>"),
])
def test_a_model_a_program_cannot_drive_comes_back_as_a_bad_request(text, words):
    result = evaluate_mjcf_xml(SIDEWINDER, MjcfConfig(model_xml=text, duration=0.2),
                               MjcfModels())
    assert result.status is Status.BAD_REQUEST and words in result.error


def test_a_compiled_model_over_its_bound_is_refused_naming_its_biggest_item(monkeypatch):
    sky = robot().replace("<worldbody>", "<asset><texture name='sky' type='skybox' "
                          "builtin='gradient' width='800' height='800'/></asset><worldbody>")
    model = compile_bundle(sky, {})
    assert biggest_item(model) == ("texture 'sky'", 800 * 800 * 6 * 3)
    monkeypatch.setattr(mjcf_model, "MAX_COMPILED_BYTES", 10_000_000)
    with pytest.raises(ModelError, match=r"over the bound of 10,000,000; its biggest item is "
                                         r"texture 'sky' \(11,520,000 bytes\)"):
        compile_bundle(sky, {})
    compile_bundle(robot(), {})  # the same robot without its sky is under it


@pytest.mark.parametrize("document", [
    "<genotype version='1'><horizontal><time/></horizontal><vertical><lrf/></vertical>"
    "<sensor orientation='0' range='1' threshold='0.1'/></genotype>",
    "<genotype version='1'><horizontal><nope/></horizontal></genotype>",
    "<cpg/>", b"\xff\xfe",
])
def test_a_refused_program_is_an_invalid_genotype_and_the_worker_goes_on(document):
    models = MjcfModels()
    result = evaluate_mjcf_xml(document, SHORT, models)
    assert result.status is Status.INVALID_GENOTYPE and result.error
    assert evaluate_mjcf_xml(SIDEWINDER, SHORT, models).status is Status.OK


def test_a_trial_faster_than_its_bound_is_unstable_and_a_nan_program_is_held_at_zero():
    fast = dataclasses.replace(SHORT, max_speed=0.01)
    result = evaluate_mjcf_xml(SIDEWINDER, fast, MjcfModels())
    assert result.status is Status.UNSTABLE and "diverged" in result.error
    nan = program("<div><const value='0'/><const value='0'/></div>",
                  "<mul><const value='1e308'/><const value='1e308'/></mul>")
    assert evaluate_mjcf_xml(nan, SHORT, MjcfModels()).status is Status.OK


def test_a_trial_past_its_wall_clock_bound_is_a_timeout():
    result = evaluate_mjcf_xml(SIDEWINDER, SHORT, MjcfModels(), wall_limit_s=0.0)
    assert result.status is Status.TIMEOUT


# Every kind of actuator a model may have, on the two-link robot's joint (or its tendon).
KINDS = {
    "motor on a joint": '<motor name="a" joint="j" ctrlrange="-1 1" gear="0.05"/>',
    "position on a joint": '<position name="a" joint="j" kp="2" ctrlrange="-0.5 0.5"/>',
    "velocity on a joint": '<velocity name="a" joint="j" kv="0.1" ctrlrange="-2 2"/>',
    "general on a joint": '<general name="a" joint="j" ctrlrange="-1 1" gainprm="0.05" '
                          'dyntype="filter" dynprm="0.05"/>',
    "motor on a tendon": '<motor name="a" tendon="t" ctrlrange="-1 1" gear="0.05"/>',
}
TENDON = '<tendon><fixed name="t"><joint joint="j" coef="1"/></fixed></tendon>'
WAVE = program("<sin><mul><time/><const value='12'/></mul></sin>", "<const value='0'/>")


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_every_kind_of_actuator_is_driven_within_its_control_range(kind):
    text = robot(actuator=KINDS[kind]).replace("<actuator>", TENDON + "<actuator>")
    settings = MjcfConfig(model_xml=text, duration=1.0)
    models = MjcfModels()
    robot_ = models.get(settings)
    assert robot_.drive.kinds == (kind,)
    table = control_table(parse(program("<const value='9'/>", "<const value='9'/>")), robot_,
                          settings)
    assert table.max() == robot_.drive.high[0] == robot_.model.actuator_ctrlrange[0, 1]
    moving = evaluate_mjcf_xml(WAVE, settings, models)
    still = evaluate_mjcf_xml(ZERO, settings, models)
    assert moving.status is Status.OK and moving.fitness > still.fitness


NAMED = robot(actuator='<position name="a" joint="j" kp="2"/>').replace(
    "</actuator>", '<motor name="b" joint="j" ctrlrange="-1 1" gear="0.01"/></actuator>')


def test_a_table_of_names_maps_outputs_to_actuators_and_the_rest_are_warned_of():
    settings = MjcfConfig(model_xml=NAMED, duration=0.04, actuators=("b",))
    robot_ = MjcfModels().get(settings)
    assert robot_.drive.actuators.tolist() == [1] and robot_.drive.idle == ("a",)
    with pytest.warns(UserWarning, match="drives 1 of the model's 2 actuators; left at 0: a"):
        PROBLEM.ready(settings)
    swapped = MjcfModels().get(dataclasses.replace(settings, actuators=("b", "a")))
    assert swapped.drive.actuators.tolist() == [1, 0] and swapped.drive.idle == ()
    for names, words in ((("c",), "does not have"), (("a", "a"), "twice")):
        result = evaluate_mjcf_xml(ZERO, dataclasses.replace(settings, actuators=names),
                                   MjcfModels())
        assert result.status is Status.BAD_REQUEST and words in result.error


PLANAR = robot(root='<joint name="rootx" type="slide" axis="1 0 0"/>'
                    '<joint name="rootz" type="slide" axis="0 0 1"/>'
                    '<joint name="rooty" type="hinge" axis="0 1 0"/>',
               joint='range="-1 1"', actuator='<position joint="j" kp="2"/>').replace(
                   'axis="0 0 1" range', 'axis="0 1 0" range')


def test_a_planar_root_and_a_fixed_base_are_driven_and_tracked():
    planar = MjcfConfig(model_xml=PLANAR, duration=2.0)
    result = evaluate_mjcf_xml(WAVE, planar, MjcfModels())
    assert result.status is Status.OK and result.displacement_m > 0.0
    fixed = robot(root="").replace('<body pos="0.13 0 0">', '<body name="arm" pos="0.13 0 0">')
    base = MjcfConfig(model_xml=fixed, duration=1.0)
    assert evaluate_mjcf_xml(WAVE, base, MjcfModels()).facts["gait"] == "still"
    tip = evaluate_mjcf_xml(WAVE, dataclasses.replace(base, track_body="arm"), MjcfModels())
    assert tip.status is Status.OK and tip.displacement_m == 0.0  # its hinge is at its origin
    unknown = evaluate_mjcf_xml(WAVE, dataclasses.replace(base, track_body="nope"),
                                MjcfModels())
    assert unknown.status is Status.BAD_REQUEST and "track_body names 'nope'" in unknown.error


def test_forward_fitness_has_a_sign_and_the_control_cost_is_charged():
    travel = MjcfConfig(model_xml=INCHWORM, duration=2.0)
    forward = dataclasses.replace(travel, fitness="forward")
    ahead = evaluate_mjcf_xml(SIDEWINDER, forward, MjcfModels())
    behind = evaluate_mjcf_xml(SIDEWINDER, dataclasses.replace(forward, forward_axis="-x"),
                               MjcfModels())
    assert ahead.fitness == -behind.fitness != 0.0
    assert abs(ahead.fitness) <= evaluate_mjcf_xml(SIDEWINDER, travel, MjcfModels()).fitness
    costly = dataclasses.replace(forward, ctrl_cost_weight=0.5, forward_reward_weight=2.0)
    charged = evaluate_mjcf_xml(SIDEWINDER, costly, MjcfModels())
    assert charged.facts["ctrl_cost"] > 0.0
    assert charged.fitness == pytest.approx(2.0 * ahead.fitness
                                            - 0.5 * charged.facts["ctrl_cost"])


# A pole on its end, a little off upright: left alone it falls over.
POLE = """<mujoco>
  <worldbody>
    <geom type="plane" size="5 5 0.1"/>
    <body name="pole" pos="0 0 0.52" euler="0 5 0"><freejoint/>
      <geom type="capsule" fromto="0 0 -0.5 0 0 0.5" size="0.02"/>
      <body pos="0 0 0.5"><joint name="j" axis="0 1 0" range="-1 1"/>
        <geom type="sphere" size="0.03"/></body>
    </body>
  </worldbody>
  <actuator><position joint="j" kp="1"/></actuator>
</mujoco>"""


def test_a_fall_is_not_travel_under_the_healthy_rule():
    loose = MjcfConfig(model_xml=POLE, duration=3.0)
    fallen = evaluate_mjcf_xml(ZERO, loose, MjcfModels())
    assert fallen.status is Status.OK and fallen.fitness > 0.3  # the fall "travels"
    healthy = dataclasses.replace(loose, healthy_z_range=(0.45, 2.0), healthy_max_tilt_deg=20.0)
    ruled = evaluate_mjcf_xml(ZERO, healthy, MjcfModels())
    assert ruled.facts["gait"] == "fell" and ruled.facts["unhealthy_at_s"] < 3.0
    assert ruled.fitness < 0.5 * fallen.fitness
    assert ruled.sim_seconds == pytest.approx(ruled.facts["unhealthy_at_s"])
    rewarded = dataclasses.replace(healthy, healthy_reward=1.0, terminate_when_unhealthy=False)
    staying = evaluate_mjcf_xml(ZERO, rewarded, MjcfModels())
    assert staying.sim_seconds == pytest.approx(3.0) and staying.facts["gait"] != "fell"
    assert staying.facts["healthy_s"] == pytest.approx(ruled.facts["unhealthy_at_s"], abs=0.05)


def test_the_models_own_step_is_kept_and_the_control_period_rounded_to_it():
    own = MjcfModels().get(MjcfConfig(model_xml=INCHWORM, duration=1.0))
    assert own.model.opt.timestep == 0.008 and own.drive.substeps == 5
    odd = INCHWORM.replace('timestep="0.008"', 'timestep="0.003"')
    rounded = MjcfModels().get(MjcfConfig(model_xml=odd, duration=1.0))
    assert rounded.drive.substeps == 13 and rounded.drive.control_dt == pytest.approx(0.039)
    given = MjcfModels().get(MjcfConfig(model_xml=odd, duration=1.0, timestep=0.004))
    assert given.model.opt.timestep == 0.004 and given.drive.substeps == 10


def test_a_trial_ended_by_a_fall_records_its_motion_to_the_fall():
    healthy = MjcfConfig(model_xml=POLE, duration=3.0, healthy_max_tilt_deg=20.0)
    result, _, qpos_path = record_motion(parse(ZERO), healthy, MjcfModels())
    assert result.facts["gait"] == "fell"
    assert len(qpos_path) == len(result.com_path) < healthy.control_steps + 1
    assert np.isfinite(qpos_path).all()
