"""``import snakebot``: the Python API (snakebot/api.py)."""

from __future__ import annotations

import csv

import pytest

import snakebot
from snakebot.cli import main
from snakebot.common.config import ConfigError
from snakebot.common.genotype import GenotypeError, parse
from tests.conftest import ROOT, example

SIDEWINDER = ROOT / "examples/sidewinder.xml"
SENSING = ("<genotype version='1'><horizontal><mul><lrf/><time/></mul></horizontal>"
           "<vertical><sin><time/></sin></vertical>"
           "<sensor orientation='0' range='1' threshold='0.5'/></genotype>")


def test_a_path_text_and_parsed_program_evaluate_alike():
    by_path = snakebot.evaluate(SIDEWINDER, duration=2.0)
    by_text = snakebot.evaluate(example("sidewinder"), duration=2.0)
    by_tree = snakebot.evaluate(parse(example("sidewinder")), duration=2.0)
    assert by_path.ok and by_path.fitness == by_text.fitness == by_tree.fitness > 0


def test_sim_fields_change_the_world_and_a_bad_field_is_refused():
    flat = snakebot.evaluate(SIDEWINDER, duration=4.0)
    rough = snakebot.evaluate(SIDEWINDER, duration=4.0, env="pen")
    assert flat.fitness != rough.fitness
    with pytest.raises(ConfigError, match="duration"):
        snakebot.evaluate(SIDEWINDER, duration=-1.0)
    with pytest.raises(ConfigError):
        snakebot.config(sim={"no_such_field": 1})


def test_a_bad_program_is_a_result_with_its_status():
    result = snakebot.evaluate("<genotype version='1'><horizontal><bogus/></horizontal>"
                               "</genotype>")
    assert not result.ok and result.status.value == "invalid_genotype" and result.error


def test_joint_angles_are_the_servo_targets_one_column_per_actuator(tmp_path):
    columns, rows, period = snakebot.joint_angles(SIDEWINDER, duration=2.0)
    assert columns[:3] == ["time_s", "joint0_yaw", "joint0_pitch"] and len(columns) == 29
    assert period == 0.04 and len(rows) == 50 and rows[1][0] == pytest.approx(0.04)
    # GenH drives pitch: 0.15 sin(2 pi t + 0.6 i + pi/2) is 0.15 at t = 0 on joint 0
    assert rows[0][2] == pytest.approx(0.15) and rows[0][1] == pytest.approx(0.0)
    out = snakebot.write_joint_angles(SIDEWINDER, tmp_path / "a.csv", duration=2.0)
    lines = out.read_text().splitlines()
    assert "control period 0.04 s" in lines[0]
    table = list(csv.reader(lines[1:]))
    assert table[0] == columns and len(table) == 51
    assert [float(v) for v in table[1]] == pytest.approx(rows[0])


def test_a_sensing_program_has_no_fixed_table():
    with pytest.raises(ValueError, match="range finders"):
        snakebot.joint_angles(SENSING)
    with pytest.raises(GenotypeError):
        snakebot.joint_angles("<genotype/>")


def test_show_writes_the_angle_table(tmp_path, capsys):
    out = tmp_path / "best.csv"
    assert main(["show", str(SIDEWINDER), "--angles", str(out), "--set",
                 "sim.duration=1.0"]) == 0
    assert "servo targets written" in capsys.readouterr().out
    assert len(out.read_text().splitlines()) == 2 + 25
    assert main(["show", str(SIDEWINDER), "--angles", str(tmp_path / "no/such/dir.csv")]) == 2


def test_evolve_calls_back_every_generation_and_returns_the_run(tmp_path):
    seen = []
    settings = snakebot.config(gp={"population": 6, "generations": 2},
                               sim={"duration": 1.0})
    run = snakebot.evolve(settings, out=tmp_path / "run", on_generation=seen.append)
    assert [r["generation"] for r in seen] == [0, 1] and len(run.log) == 2
    records = snakebot.run_records(tmp_path / "run")
    assert records[0]["generation"] == 0 and "best_gait_measures.power_w" in records[0]
    outcome = snakebot.evolve(settings)  # nothing written: the outcome itself
    assert outcome.generations == 2 and outcome.best is not None


def test_campaign_records_are_flat_one_per_run():
    records = snakebot.campaign_records(ROOT / "docs/experiments/terrain-adaptation/results")
    assert records and all(r["case"] == "terrain" for r in records)
    assert all("best.fitness" in r and "per_generation" not in r for r in records)


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        snakebot.nope  # noqa: B018


def test_render_writes_the_strip_or_says_why_it_cannot(tmp_path):
    from snakebot.analysis.render import RenderingUnavailable, usable_backend

    try:
        usable_backend()
    except RenderingUnavailable as exc:  # no OpenGL here: the API says so, as replay does
        with pytest.raises(RuntimeError, match=r"backend|OpenGL|install"):
            snakebot.render(SIDEWINDER, tmp_path / "strip.png", duration=1.0)
        pytest.skip(str(exc))
    out = snakebot.render(SIDEWINDER, tmp_path / "strip.png", duration=1.0)
    assert out.stat().st_size > 1000
    with pytest.raises(RuntimeError, match="bogus"):
        snakebot.render(SIDEWINDER, tmp_path / "strip.bogus", duration=1.0)
