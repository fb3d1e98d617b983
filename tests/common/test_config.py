"""Loading config files and overrides into frozen sections."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from snakebot.common.config import (
    Config,
    ConfigError,
    Override,
    RunConfig,
    TransportConfig,
    config_from_mapping,
    config_to_toml,
    load_config,
    parse_override,
    toml_value,
)
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig

ROOT = Path(__file__).resolve().parents[2]


def test_defaults_are_the_brief_values():
    config = load_config()
    assert config.sim.segments == 15 and config.sim.timestep == 0.008
    assert config.sim.control_steps == 400 and config.sim.substeps == 5
    assert config.sim.body_length == pytest.approx(1.5)


def test_file_and_overrides_are_applied_in_order(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("[sim]\nduration = 8.0\nkp = 40\n")
    config = load_config(path, [parse_override("sim.duration=4.0"),
                                Override("sim", "forward_only", True)])
    assert config.sim.duration == 4.0 and config.sim.kp == 40.0 and config.sim.forward_only


def test_several_files_apply_in_order_each_over_the_ones_before(tmp_path):
    experiment, robot = tmp_path / "experiment.toml", tmp_path / "robot.toml"
    experiment.write_text("[gp]\npopulation = 40\n[sim]\nduration = 8.0\nkp = 40\n")
    robot.write_text("[sim]\nkp = 30\nno_load_speed = 2.5\n")
    config = load_config([experiment, robot], [parse_override("sim.duration=4.0")])
    assert config.gp.population == 40 and config.sim.duration == 4.0
    assert config.sim.kp == 30.0 and config.sim.no_load_speed == 2.5
    assert load_config([robot, experiment]).sim.kp == 40.0  # the last file wins
    assert load_config([]) == load_config()
    with pytest.raises(ConfigError, match=r"cannot read config .*missing\.toml"):
        load_config([experiment, tmp_path / "missing.toml"])


def test_the_robot_files_name_the_3nm_and_the_calibrated_robot():
    strong = load_config(ROOT / "configs" / "3nm.toml").sim
    paper = load_config(ROOT / "configs" / "paper.toml").sim
    assert strong == SimConfig()  # the 3 N m robot is the built-in default
    assert paper == dataclasses.replace(SimConfig(), no_load_speed=math.pi)  # one setting
    # Over an experiment's file the robot's keys win and the rest is the experiment's.
    emergence = ROOT / "configs" / "emergence.toml"
    both = load_config([emergence, ROOT / "configs" / "paper.toml"])
    assert both.sim.no_load_speed == math.pi and both.gp == load_config(emergence).gp
    assert load_config([ROOT / "configs" / "paper.toml", ROOT / "configs" / "3nm.toml"]
                       ).sim == SimConfig()


@pytest.mark.parametrize("value", ["-1.0", "nan", "1e9"])
def test_a_bad_no_load_speed_is_refused(value):
    with pytest.raises(ConfigError, match="no_load_speed"):
        load_config(None, [parse_override(f"sim.no_load_speed={value}")])


def test_sections_are_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        SimConfig().kp = 1.0  # type: ignore[misc]


@pytest.mark.parametrize("override, message", [
    ("sim.kpp=3", "unknown key"),
    ("simulation.kp=3", "unknown config section"),
    ("sim.kp='fast'", "expected float"),
    ("sim.segments=1.5", "expected int"),
    ("sim.timestep=-1", r"sim.timestep = -1.0 is outside its bounds \[1e-05, 0.1\]"),
    ("sim.segments=9223372036854775807", "sim.segments .* outside its bounds"),
    ("sim.control_dt=0.03", "multiple"),
    ("sim.env='moon'", "unknown"),
    ("kp=3", "section.key=value"),
])
def test_bad_overrides_are_refused_with_a_message_naming_them(override, message):
    with pytest.raises(ConfigError, match=message):
        load_config(None, [parse_override(override)])


def test_bad_toml_is_refused(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[sim\n")
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_config(path)
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "missing.toml")


def test_override_values_are_read_as_toml_else_as_text():
    assert parse_override("sim.kp=3.5") == ("sim", "kp", 3.5)
    assert parse_override("sim.env=flat") == ("sim", "env", "flat")


AWKWARD_STRINGS = ['runs\\try1', 'say "hi"', "two\nlines", "tab\there", "quote ' and \\\" both",
                   "unicode \u00e9\u6f22", "trailing backslash \\"]


@pytest.mark.parametrize("text", AWKWARD_STRINGS)
def test_every_config_round_trips_through_its_toml_even_with_awkward_strings(text, tmp_path):
    config = Config.of(sim=SimConfig(damage="dead:3", env="pen"),
                    gp=GPConfig(population=7, parsimony_coefficient=0.25),
                    run=RunConfig(out=text, seed=9),
                    transport=TransportConfig(connect=("tcp/127.0.0.1:7447", text),
                                              zenoh_config=text),
                    island_overrides={"a": {"gp": {"population": 5}}, "b.c": {"sim": {
                        "damage": "spread:2"}}, text: {"run": {"out": text}}})
    path = tmp_path / "config.toml"
    path.write_text(config_to_toml(config), encoding="utf-8")
    assert load_config(path) == config


def test_the_default_config_round_trips_and_has_no_island_table():
    text = config_to_toml(Config())
    assert "[island." not in text
    assert config_from_mapping({}) == Config()


@pytest.mark.parametrize("text", AWKWARD_STRINGS)
def test_a_value_handed_to_another_process_reads_back_as_the_same_value(text):
    assert parse_override(f"run.out={toml_value(text)}").value == text


def test_command_line_flags_are_typed_overrides_never_text():
    from snakebot.cli import build_parser
    from snakebot.evolve_command import _shorthand_overrides
    from snakebot.options import config_from_args

    args = build_parser().parse_args(["evolve", "--out", "runs\\try1", "--seed", "3",
                                      "--connect", "tcp/127.0.0.1:1", "--set", "gp.elites=2"])
    config = config_from_args(args, _shorthand_overrides(args))
    assert config.run.out == "runs\\try1"
    assert config.run.seed == 3 and config.gp.elites == 2
    assert config.transport.connect == ("tcp/127.0.0.1:1",)


def test_island_overrides_from_set_reach_their_table():
    config = load_config(None, [parse_override("island.a.gp.population=9")])
    assert config.island_overrides == {"a": {"gp": {"population": 9}}}
    with pytest.raises(ConfigError, match=r"island\.NAME\.section\.key"):
        load_config(None, [parse_override("island.a.population=9")])
