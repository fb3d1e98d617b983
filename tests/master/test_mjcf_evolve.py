"""A user's MuJoCo robot on the Snakebot's machinery: the model read once from its file
into the run's own config (a bundle), sent to real Zenoh workers in every request, evolved
the same with one worker or two, and refused with a clear message when it cannot be driven."""

from __future__ import annotations

import json

from snakebot.common.config import load_config
from snakebot.common.genotype import parse_document
from snakebot.master.model_files import load_bundle
from tests.conftest import EXAMPLES
from tests.master.test_checkpoint import log_without_timing, snakebot

MODEL = EXAMPLES / "robots" / "inchworm.xml"
RUN = ["--problem", "mjcf", "--set", f"problem.model={MODEL}", "--set", "mjcf.duration=2.0",
       "--generations", "3", "--population", "16", "--seed", "5"]


def test_the_users_robot_evolves_the_same_on_one_zenoh_worker_or_two(tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    first = snakebot("evolve", *RUN, "--workers", "1", "--out", str(one))
    assert first.returncode == 0, first.stderr
    second = snakebot("evolve", *RUN, "--workers", "2", "--out", str(two))
    assert second.returncode == 0, second.stderr
    assert log_without_timing(one) == log_without_timing(two)
    assert (one / "best.xml").read_text() == (two / "best.xml").read_text()
    config = load_config(one / "config.toml")
    assert config.problem.name == "mjcf"
    assert config.mjcf.model_xml == load_bundle(MODEL)[0]  # the run holds its model, not a path
    assert "yaw4" in config.mjcf.model_xml and config.mjcf.model_assets == ()
    summary = json.loads((one / "summary.json").read_text())
    assert summary["problem"] == "mjcf" and summary["best"]["fitness"] > 0
    _, metadata = parse_document((one / "best.xml").read_bytes())
    assert metadata["gait"] in ("moving", "still")


# A robot written here: a box on four hinged legs, one servo each (two pairs of GenH, GenV).
QUADRUPED = """<mujoco model="table">
  <compiler angle="radian"/>
  <default><joint damping="0.2" range="-0.8 0.8"/>
    <position kp="3" forcelimited="true" forcerange="-1 1"/></default>
  <worldbody>
    <geom type="plane" size="10 10 0.1"/>
    <body name="torso" pos="0 0 0.12"><freejoint/>
      <geom type="box" size="0.12 0.06 0.02" density="500"/>
      <body pos="0.1 0.07 0"><joint name="a" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.015"/></body>
      <body pos="0.1 -0.07 0"><joint name="b" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.015"/></body>
      <body pos="-0.1 0.07 0"><joint name="c" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.015"/></body>
      <body pos="-0.1 -0.07 0"><joint name="d" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.015"/></body>
    </body>
  </worldbody>
  <actuator><position joint="a"/><position joint="b"/><position joint="c"/>
    <position joint="d"/></actuator>
</mujoco>"""


def test_a_robot_written_here_walks_somewhere_over_two_zenoh_workers(tmp_path):
    model = tmp_path / "table.xml"
    model.write_text(QUADRUPED)
    run = tmp_path / "run"
    proc = snakebot("evolve", "--problem", "mjcf", "--set", f"problem.model={model}",
                    "--set", "mjcf.duration=2.0", "--generations", "3", "--population", "16",
                    "--seed", "2", "--workers", "2", "--out", str(run))
    assert proc.returncode == 0, proc.stderr
    records = [json.loads(line) for line in (run / "log.jsonl").read_text().splitlines()]
    assert len(records) == 3 and records[-1]["best_so_far"] > 0.0
    assert records[-1]["best_so_far"] >= records[0]["best"]
    assert load_config(run / "config.toml").mjcf.model_xml == load_bundle(model)[0]


def test_show_evaluate_and_report_read_a_users_robot_run(tmp_path):
    run = tmp_path / "run"
    assert snakebot("evolve", *RUN, "--workers", "0", "--out", str(run)).returncode == 0
    best = json.loads((run / "summary.json").read_text())["best"]["fitness"]
    evaluated = snakebot("evaluate", str(run / "best.xml"), "--config",
                         str(run / "config.toml"), "--json")
    assert evaluated.returncode == 0, evaluated.stderr
    assert json.loads(evaluated.stdout)["fitness"] == best  # the same robot, the same trial
    report = snakebot("report", str(run), "--out", str(tmp_path / "report"))
    assert report.returncode == 0, report.stderr
    page = (tmp_path / "report" / "index.html").read_text()
    assert "travelled" in page and "root-path.png" in page


def test_a_missing_or_undrivable_model_stops_the_run_before_it_starts(tmp_path):
    missing = snakebot("evolve", "--problem", "mjcf", "--workers", "0", "--out",
                       str(tmp_path / "a"))
    assert missing.returncode == 2 and "problem.model=FILE.xml" in missing.stderr
    unread = snakebot("evolve", "--problem", "mjcf", "--set", "problem.model=/no/such.xml",
                      "--workers", "0", "--out", str(tmp_path / "b"))
    assert unread.returncode == 2 and "cannot read the model" in unread.stderr
    motors = tmp_path / "motors.xml"
    motors.write_text(MODEL.read_text().replace("<position joint", "<motor joint")
                      .replace('ctrllimited="true" ctrlrange="-1 1"', ""))
    refused = snakebot("evolve", "--problem", "mjcf", "--set", f"problem.model={motors}",
                       "--workers", "0", "--out", str(tmp_path / "c"))
    assert refused.returncode == 2 and "(motor on a joint) has no ctrlrange" in refused.stderr
    assert not (tmp_path / "c").exists()


def test_no_option_or_command_quietly_changes_the_robot(tmp_path):
    run = tmp_path / "run"
    assert snakebot("evolve", *RUN, "--workers", "0", "--out", str(run)).returncode == 0
    best = json.loads((run / "summary.json").read_text())["best"]["fitness"]
    own = snakebot("evaluate", str(run / "best.xml"), "--json")  # no --config: the run's
    assert own.returncode == 0 and json.loads(own.stdout)["fitness"] == best
    assert f"with its run's config {run / 'config.toml'}" in own.stderr
    for flag in (["--env", "pen"], ["--damage", "spread:2"], ["--forward"]):
        refused = snakebot("evaluate", str(run / "best.xml"), *flag)
        assert refused.returncode == 2 and "the Snakebot's options ([sim])" in refused.stderr
    other = snakebot("evolve", "--set", "mjcf.duration=2", "--workers", "0",
                     "--out", str(tmp_path / "snake"))
    assert other.returncode == 2 and "[mjcf] is read by problem mjcf" in other.stderr
    model = snakebot("evolve", "--set", f"problem.model={MODEL}", "--workers", "0",
                     "--out", str(tmp_path / "snake"))
    assert model.returncode == 2 and "--problem mjcf" in model.stderr
    assert not (tmp_path / "snake").exists()
    shown = snakebot("evaluate", str(run / "best.xml"))
    assert "of your robot, fitness 1 x travel in any direction" in shown.stdout
    assert "world" not in shown.stdout and "stage" not in shown.stdout
