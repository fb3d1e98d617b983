"""Campaigns with real processes: cases x runs, killed and resumed, summaries and reports."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys

import mujoco
import pytest

from snakebot.analysis.campaign_report import CaseResults, build_campaign_report, load_results
from snakebot.master.campaign import CampaignError, load_campaign

CAMPAIGN = """
[campaign]
name = "tiny"
runs = 2
parallel = 2
workers = 2
results = "{root}/results"
runs_dir = "{root}/runs"
success_fitness = 3.0
top = 3

[gp]
population = 6
generations = 3
stop_at_target = false

[sim]
duration = 0.4

[case.flat]

[case.tunnel.sim]
env = "tunnel"
"""
TIMING = ("wall_s",)


def campaign_file(root) -> str:
    root.mkdir(parents=True, exist_ok=True)
    path = root / "campaign.toml"
    path.write_text(CAMPAIGN.format(root=root))
    return str(path)


def campaign(path: str, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "snakebot", "campaign", path,
                             "--status-every", "1000"], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, **kwargs)


def summaries(root) -> dict:
    found = {}
    for path in sorted((root / "results").glob("*/seed-*.json")):
        record = json.loads(path.read_text())
        for key in TIMING:
            record.pop(key, None)
            record["per_generation"].pop(key, None)
        record["best"].pop("wall_seconds", None)
        found[f"{path.parent.name}/{path.name}"] = record
    return found


def test_a_campaign_killed_and_resumed_gives_the_summaries_of_an_uninterrupted_one(tmp_path):
    whole = campaign(campaign_file(tmp_path / "whole"))
    output, _ = whole.communicate(timeout=600)
    assert whole.returncode == 0, output
    cut_file = campaign_file(tmp_path / "cut")
    cut = campaign(cut_file, start_new_session=True)
    for line in cut.stdout:  # kill it once its first run has finished
        clock, _, event = line.partition(" ")
        if event.startswith("finished"):  # each event after its wall-clock time
            assert re.fullmatch(r"\d\d:\d\d:\d\d", clock), line
            assert re.search(r" in \d+m\d\ds: best \d+\.\d \(", event), line
            os.killpg(cut.pid, signal.SIGKILL)
            break
    cut.wait(timeout=60)
    done = len(list((tmp_path / "cut" / "results").glob("*/seed-*.json")))
    assert 1 <= done < 4
    again = campaign(cut_file)
    output, _ = again.communicate(timeout=600)
    assert again.returncode == 0, output
    assert f"{4 - done} to run" in output  # the finished ones were not run again
    # The first status line already has an ETA: from the runs recorded before the kill.
    status = next(line for line in output.splitlines() if " runs done" in line)
    assert re.search(r"runs done, ETA ~\d+m\d\ds; running: -", status), status
    assert summaries(tmp_path / "cut") == summaries(tmp_path / "whole")
    assert len(summaries(tmp_path / "whole")) == 4
    # What a later campaign seeds from: the best and the top programs of each run.
    assert (tmp_path / "whole" / "results" / "flat" / "seed-1.top.xml").read_text().count(
        "<genotype") == 3
    again = campaign(cut_file)  # a finished campaign runs nothing
    output, _ = again.communicate(timeout=300)
    assert again.returncode == 0 and "0 to run" in output


def test_the_report_of_a_campaign_puts_its_cases_side_by_side(tmp_path, monkeypatch):
    results = tmp_path / "results"
    for case, fitness in (("a", [1.0, 5.0, 6.0]), ("b", [1.0, 2.0, 2.5])):
        (results / case).mkdir(parents=True)
        for seed in (1, 2):
            first = next((g for g, f in enumerate(fitness) if f >= 3.0), None)
            (results / case / f"seed-{seed}.json").write_text(json.dumps({
                "best": {"fitness": fitness[-1], "gait": {"gait": "sidewinding"}},
                "evaluations": 10, "success": {"fitness": 3.0, "gait": ""},
                "success_generation": first,
                "per_generation": {"best": fitness, "best_so_far": fitness,
                                   "mean_nodes": [5, 6, 7], "best_gait": ["x"] * 3}}))
    (results / "campaign.toml").write_text('[case.a]\n[case.b]\n')
    index = build_campaign_report(results, tmp_path / "report")
    table = (tmp_path / "report" / "summary.md").read_text()
    assert index.exists() and (tmp_path / "report" / "success.png").exists()
    assert "| a | 2 | 2/2 [0.16, 1.00]" in table and "| b | 2 | 0/2 [0.00, 0.84]" in table
    assert [c.name for c in load_results(results)] == ["a", "b"]
    # An absolute folder under the current directory is named relative to it.
    monkeypatch.chdir(tmp_path)
    build_campaign_report(results.resolve(), tmp_path / "again")
    heading = (tmp_path / "again" / "index.html").read_text().split("<h1>")[1].split("</h1>")[0]
    assert heading == "results"


def _stopping_runs() -> CaseResults:
    """Two runs of one case: one stopped at its target after 2 generations, one ran 4."""
    return CaseResults(name="a", population=10, runs=(
        {"per_generation": {"best_so_far": [40.0, 120.0], "mean_nodes": [10.0, 30.0]}},
        {"per_generation": {"best_so_far": [None, 20.0, 50.0, 60.0],
                            "mean_nodes": [20.0, 40.0, 50.0, 70.0]}}))


def test_convergence_of_runs_that_stop_at_the_target_runs_to_the_longest_run():
    curves = _stopping_runs().best_so_far_by_generation()
    assert curves.tolist() == [[40.0, 120.0, 120.0, 120.0], [0.0, 20.0, 50.0, 60.0]]


def test_mean_size_counts_only_the_runs_still_going():
    sizes, running = _stopping_runs().mean_size_by_generation()
    assert sizes.tolist() == [15.0, 35.0, 50.0, 70.0]
    assert running.tolist() == [2, 2, 1, 1]


def test_the_report_of_runs_of_unequal_length_draws_all_three_figures(tmp_path):
    results = tmp_path / "results"
    (results / "a").mkdir(parents=True)
    for seed, run in enumerate(_stopping_runs().runs, start=1):
        curve = run["per_generation"]["best_so_far"]
        (results / "a" / f"seed-{seed}.json").write_text(json.dumps({
            "best": {"fitness": curve[-1], "gait": {"gait": "sidewinding"}},
            "evaluations": 10, "success": {"fitness": 100.0, "gait": ""},
            "success_generation": 1 if curve[-1] >= 100 else None,
            "per_generation": {**run["per_generation"], "best": curve,
                               "best_gait": ["x"] * len(curve)}}))
    (results / "campaign.toml").write_text("[case.a]\n")
    build_campaign_report(results, tmp_path / "report")
    for name in ("convergence.png", "success.png", "size.png"):
        assert (tmp_path / "report" / name).stat().st_size > 1000


@pytest.mark.parametrize("text, message", [
    ("[campaign]\nruns = 2\n", "campaign.name"),
    ("[campaign]\nname = 'x'\nrunz = 2\n", "unknown key"),
    ("[campaign]\nname = 'x'\n[case.a.sim]\nenv = 'moon'\n", r"\[case\.a\]"),
    ("[campaign]\nname = 'x'\nsuccess_gait = 'flying'\n", "success_gait"),
    ("[campaign]\nname = 'x'\nsuccess_gait = 'tripod'\n", "gait classes of snakebot"),
])
def test_bad_campaign_files_are_refused_before_anything_runs(tmp_path, text, message):
    path = tmp_path / "c.toml"
    path.write_text(text)
    with pytest.raises(CampaignError, match=message):
        load_campaign(path)
    proc = subprocess.run([sys.executable, "-m", "snakebot", "campaign", str(path)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr


def test_a_case_takes_its_config_files_in_order_before_its_own_tables(tmp_path):
    (tmp_path / "experiment.toml").write_text("[gp]\npopulation = 30\n[sim]\nkp = 40\n")
    (tmp_path / "robot.toml").write_text("[sim]\nkp = 30\nno_load_speed = 2.5\n")
    path = tmp_path / "c.toml"
    path.write_text(f"[campaign]\nname = 'x'\n[gp]\npopulation = 20\n"
                    f"[case.one]\nconfig = '{tmp_path / 'robot.toml'}'\n"
                    f"[case.two]\nconfig = ['{tmp_path / 'experiment.toml'}', "
                    f"'{tmp_path / 'robot.toml'}']\n[case.two.sim]\nno_load_speed = 2.0\n")
    one, two = (case.config for case in load_campaign(path).cases)
    assert (one.gp.population, one.sim.kp, one.sim.no_load_speed) == (20, 30.0, 2.5)
    assert (two.gp.population, two.sim.kp, two.sim.no_load_speed) == (30, 30.0, 2.0)
    for bad, message in ((f"'{tmp_path / 'missing.toml'}'", "cannot read config"),
                         ("3", "a file name or a list")):
        path.write_text(f"[campaign]\nname = 'x'\n[case.one]\nconfig = {bad}\n")
        with pytest.raises(CampaignError, match=message):
            load_campaign(path)


def test_a_campaign_can_run_some_of_its_cases_first(tmp_path):
    whole = load_campaign(campaign_file(tmp_path))
    tunnel = whole.only(["tunnel"])
    assert [(case.name, seed) for case, seed in tunnel.jobs()] == [("tunnel", 1), ("tunnel", 2)]
    assert tunnel.results == whole.results and tunnel.source == whole.source
    with pytest.raises(CampaignError, match=r"no case moon .*its cases: flat, tunnel"):
        whole.only(["moon"])
    proc = subprocess.run([sys.executable, "-m", "snakebot", "campaign",
                           campaign_file(tmp_path), "--cases", "flat,moon"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "no case moon" in proc.stderr
    assert not (tmp_path / "results").exists()
    first = subprocess.run([sys.executable, "-m", "snakebot", "campaign",
                            campaign_file(tmp_path), "--cases", "tunnel", "--runs", "1"],
                           capture_output=True, text=True, timeout=300)
    assert first.returncode == 0, first.stdout + first.stderr
    assert sorted(p.relative_to(tmp_path / "results").as_posix()
                  for p in (tmp_path / "results").glob("*/seed-*.json")) == ["tunnel/seed-1.json"]
    rest = subprocess.run([sys.executable, "-m", "snakebot", "campaign",
                           campaign_file(tmp_path), "--runs", "1"],
                          capture_output=True, text=True, timeout=300)
    assert rest.returncode == 0 and "1 to run" in rest.stdout
    assert (tmp_path / "results" / "flat" / "seed-1.json").exists()


HEXAPOD_CAMPAIGN = """
[campaign]
name = "tiny-hexapod"
runs = 1
first_seed = 3
parallel = 1
workers = 2
results = "{root}/results"
runs_dir = "{root}/runs"
success_fitness = 0.5
top = 2

[problem]
name = "hexapod"

[ga]
generations = 7

[hexapod]
duration = 1.0

[case.paper]
"""


def test_a_hexapod_campaign_runs_on_the_same_machinery_and_keeps_cpg_programs(tmp_path):
    path = tmp_path / "hexapod.toml"
    path.write_text(HEXAPOD_CAMPAIGN.format(root=tmp_path))
    proc = campaign(str(path))
    output, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, output
    folder = tmp_path / "results" / "paper"
    record = json.loads((folder / "seed-3.json").read_text())
    phases = record["per_generation"]["phase"]
    assert phases[0] == 1 and phases[-1] == 2  # seed 3 walks from generation 5
    if record["success_generation"] is not None:
        assert phases[record["success_generation"]] == 2  # oscillator scores never count
    assert (folder / "seed-3.top.xml").read_text().count("<cpg ") == 2
    assert (folder / "seed-3.best.xml").read_text().startswith("<cpg ")


def test_the_oscillator_phase_of_a_hexapod_run_is_no_success():
    from snakebot.master.campaign import success_generation
    from snakebot.problems import PROBLEMS

    record = {"per_generation": {"best": [60.0, 60.0, 3.0, 25.0],
                                 "best_gait": [None, None, "other", "tripod"],
                                 "phase": [1, 1, 2, 2]}}
    walking = PROBLEMS["hexapod"].search().counts
    assert success_generation(record, 20.0, "", walking) == 3
    assert success_generation(record, 20.0, "tripod", walking) == 3
    assert success_generation(record, 30.0, "", walking) is None
    assert success_generation(record, 20.0, "") == 0  # a search whose every generation counts


def test_a_campaign_and_its_runs_publish_their_progress_live(deployment, tmp_path):
    from snakebot.analysis.dashboard.server import LiveFollower
    from snakebot.analysis.dashboard.state import DashboardState

    root = tmp_path / "live"
    path = campaign_file(root)
    with open(path, "a") as handle:
        handle.write(f'\n[transport]\nkey_prefix = "{deployment.prefix}"\n')
    for worker in ("w1", "w2"):
        deployment.start_worker(worker)
    state = DashboardState()
    with deployment.session() as session, LiveFollower(session, state, deployment.prefix):
        proc = subprocess.run([sys.executable, "-m", "snakebot", "campaign", path, "--connect",
                               deployment.endpoint, "--status-every", "1000"],
                              capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        done = state.wait_for(lambda snap: snap["campaigns"]
                              and snap["campaigns"][0]["runs_done"] == 4, 60)
    assert done, state.snapshot()["campaigns"]
    (tiny,) = state.snapshot()["campaigns"]
    assert tiny["campaign"] == "tiny" and tiny["runs_total"] == 4
    assert {name: case["done"] for name, case in tiny["cases"].items()} == {"flat": 2,
                                                                             "tunnel": 2}
    runs = {run["name"]: run for run in state.snapshot()["runs"]}
    assert set(runs) == {"flat/seed-1", "flat/seed-2", "tunnel/seed-1", "tunnel/seed-2"}
    assert all(run["generations"] == 3 and run["best"] for run in runs.values())


STAGED = """
[campaign]
name = "staged"
runs = 1
parallel = 1
workers = 2
results = "{root}/results"
runs_dir = "{root}/runs"

[gp]
population = 6
target_fitness = 1e9
stop_at_target = false

[sim]
duration = 0.4

[[case.pen.stages]]
name = "flat"
generations = 2
[[case.pen.stages]]
name = "pen"
generations = 2
carry = "best"
seeds = 3
sim = {{ env = "pen" }}
"""


def test_a_staged_campaign_keeps_its_stage_seeds_and_the_pens_walls(tmp_path):
    root = tmp_path / "staged"
    root.mkdir()
    (root / "campaign.toml").write_text(STAGED.format(root=root))
    proc = campaign(str(root / "campaign.toml"))
    out, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, out
    record = json.loads((root / "results/pen/seed-1.json").read_text())
    assert record["per_generation"]["stage"] == ["flat", "flat", "pen", "pen"]
    assert record["per_generation"]["pen_height_quarters"][:2] == [None, None]
    assert all(isinstance(h, int) for h in record["per_generation"]["pen_height_quarters"][2:])
    assert "highest_wall_cleared_quarters" in record
    assert record["versions"]["mujoco"] == mujoco.__version__  # what computed the run
    seeds = (root / "results/pen/seed-1.stage-1-seeds.xml").read_text()
    assert seeds.count("<genotype") == 3


def test_a_stopped_campaign_with_runs_left_exits_and_they_resume(tmp_path):
    path = campaign_file(tmp_path / "stopped")  # 4 runs, 2 at a time
    proc = campaign(path)
    for line in proc.stdout:  # stop it once its first runs are under way
        if line.partition(" ")[2].startswith("started"):
            proc.send_signal(signal.SIGINT)
            break
    rest, _ = proc.communicate(timeout=300)  # it exits, the runs left not started
    assert proc.returncode == 130, rest
    assert "stopped flat/seed-1" in rest and "seed-2" not in rest.split("SIGINT")[1]
