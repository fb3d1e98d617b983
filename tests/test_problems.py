"""The registry of problems, and a fourth problem added by one module and one registry line
that the CLI, the Python API, campaigns, reports and the dashboard all serve."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import pytest

from snakebot.common.config import Config, config_from_mapping, config_to_toml
from snakebot.problems import PROBLEMS, SECTIONS, problem_named
from tests.conftest import ROOT, example

FOURTH = {**os.environ, "SNAKEBOT_PROBLEMS": "tests.problems.twolink",
          "PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT),
                                                      os.environ.get("PYTHONPATH", "")]))}


def fourth(*args: str, cwd=ROOT, timeout: float = 300) -> subprocess.CompletedProcess:
    """``snakebot ARGS`` in a process that knows the fourth problem."""
    return subprocess.run([sys.executable, "-m", "snakebot", *args], capture_output=True,
                          text=True, env=FOURTH, cwd=cwd, timeout=timeout)


@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_every_problem_is_found_whole_from_its_name(name):
    problem = problem_named(name)
    assert problem.name == name
    config = Config()
    assert isinstance(problem.settings(config), problem.settings_type)
    assert isinstance(problem.params(config), problem.params_type)
    assert SECTIONS[problem.settings_section] is problem.settings_type
    search, side, views = problem.search(), problem.worker(), problem.views()
    assert search.problem is problem and search.section == problem.params_section
    assert side.model_bytes > 0 and callable(side.evaluate)
    assert views.fitness_label and callable(views.best_section)
    assert problem.root_tag and problem.gait_classes


def test_the_config_holds_every_problem_section_and_reads_back_to_itself():
    config = Config()
    assert set(config.sections) == set(SECTIONS) >= {"sim", "gp", "hexapod", "ga", "mjcf"}
    text = config_to_toml(config)
    import tomllib

    assert config_from_mapping(tomllib.loads(text)) == config
    assert config.sim is config.section("sim")
    with pytest.raises(AttributeError, match="no section 'moon'"):
        config.moon  # noqa: B018


def test_a_model_file_for_a_problem_that_reads_none_is_refused():
    from snakebot.common.config import ConfigError

    with pytest.raises(ConfigError, match=r"problem\.model .* does not read"):
        config_from_mapping({"problem": {"name": "snakebot", "model": "robot.xml"}})


def test_a_fourth_problem_is_served_by_the_cli_the_api_campaigns_reports_and_dashboard(
        tmp_path):
    program = tmp_path / "program.xml"
    program.write_text(example("sidewinder"), encoding="utf-8")
    # The CLI: its choices, one evaluation, a run on the embedded router and 1 worker.
    assert "twolink" in fourth("evolve", "--help").stdout
    done = fourth("evaluate", str(program), "--problem", "twolink", "--json")
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["status"] == "ok" and result["fitness"] > 0
    run = tmp_path / "run"
    done = fourth("evolve", "--problem", "twolink", "--workers", "1", "--population", "8",
                  "--generations", "3", "--seed", "2", "--out", str(run))
    assert done.returncode == 0, done.stderr
    log = [json.loads(line) for line in (run / "log.jsonl").read_text().splitlines()]
    assert len(log) == 3 and log[-1]["best_so_far"] > 0
    assert "[twolink]" in (run / "config.toml").read_text()
    # A campaign of it, and the report of the campaign's results.
    campaign = tmp_path / "campaign.toml"
    campaign.write_text(textwrap.dedent(f"""
        [campaign]
        name = "arm"
        runs = 2
        parallel = 1
        workers = 1
        results = "{tmp_path / 'results'}"
        runs_dir = "{tmp_path / 'runs'}"
        [problem]
        name = "twolink"
        [gp]
        population = 8
        generations = 2
        target_fitness = 1e9
        stop_at_target = false
        [case.short.twolink]
        duration = 1.0
    """), encoding="utf-8")
    done = fourth("campaign", str(campaign), timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    summaries = sorted((tmp_path / "results" / "short").glob("seed-*.json"))
    assert len(summaries) == 2
    done = fourth("report", str(tmp_path / "results"), "--out", str(tmp_path / "report"))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "report" / "index.html").exists()
    done = fourth("report", str(run), "--out", str(tmp_path / "run-report"))
    assert done.returncode == 0, done.stderr
    assert "tip travel" in (tmp_path / "run-report" / "index.html").read_text()
    # The Python API and the dashboard's state, in a process that knows the problem.
    script = textwrap.dedent(f"""
        import json, snakebot
        from snakebot.analysis.dashboard.state import DashboardState
        from snakebot.common.config import load_config
        config = load_config(overrides=[])
        config = config.replaced(problem=config.problem.__class__("twolink"))
        result = snakebot.evaluate({str(program)!r}, config)
        state = DashboardState(({str(run)!r},))
        state.refresh()
        (view,) = state.snapshot()["runs"]
        view = {{**view, "generations": len(view["curves"]["generation"])}}
        print(json.dumps({{"status": result.status.value, "fitness": result.fitness,
                          "problem": view["best"]["problem"],
                          "formulas": view["best"]["formulas"],
                          "generations": view["generations"]}}))
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=FOURTH, cwd=ROOT, timeout=300)
    assert done.returncode == 0, done.stderr
    seen = json.loads(done.stdout)
    assert seen["status"] == "ok" and seen["fitness"] > 0
    assert seen["problem"] == "twolink" and seen["generations"] == 3 and seen["formulas"]
