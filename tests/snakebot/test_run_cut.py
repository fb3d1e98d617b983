"""Every way a run can be cut: signals while waiting for workers, no workers at all, the
master killed at any moment, a run killed before its first generation, bad output paths."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from snakebot.common.config import Config, RunConfig, load_config
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.entry import snakebot_command
from snakebot.master.rundir import RunDirectory
from snakebot.problems import PROBLEMS
from tests.conftest import EXAMPLES
from tests.master.test_checkpoint import log_without_timing

SNAKEBOT = PROBLEMS["snakebot"]

TINY = ["--population", "6", "--generations", "3", "--seed", "2", "--set",
        "sim.duration=0.4"]
EXIT_INTERRUPTED, EXIT_NO_WORKERS = 130, 3


def master(deployment, out: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen(
        snakebot_command("master", "--connect", deployment.endpoint, "--set",
                         f"transport.key_prefix={deployment.prefix!r}", "--out", str(out),
                         *TINY, *extra),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_line(proc: subprocess.Popen, start: str) -> None:
    for line in proc.stdout:
        if line.startswith(start):
            return
    raise AssertionError(f"the master ended before {start!r}: {proc.stderr.read()}")


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_stop_signal_while_no_worker_is_live_ends_the_run_with_its_files(
        deployment, tmp_path, signum):
    out = tmp_path / "run"
    proc = master(deployment, out)
    try:
        wait_for_line(proc, "snakebot master: run directory")
        proc.send_signal(signum)
        _stdout, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == EXIT_INTERRUPTED, stderr
    assert "Traceback" not in stderr and "--resume" in stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stop_reason"] == "interrupted" and summary["generations"] == 0
    # Workers come; the run resumes and finishes.
    deployment.start_worker("late")
    resumed = subprocess.run(snakebot_command(
        "master", "--resume", str(out), "--connect", deployment.endpoint),
        capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    assert len(log_without_timing(out)) == 3


def test_no_worker_for_run_no_worker_timeout_s_ends_the_run_with_a_clear_message(
        deployment, tmp_path):
    out = tmp_path / "run"
    proc = master(deployment, out, "--set", "run.no_worker_timeout_s=1.5")
    _stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == EXIT_NO_WORKERS, stderr
    assert "no live worker for 1.5 s (run.no_worker_timeout_s)" in stderr
    assert json.loads((out / "summary.json").read_text())["stop_reason"] == "no workers"


def children(pid: int) -> list[int]:
    """Every descendant of a live process (from /proc)."""
    found, queue = [], [pid]
    while queue:
        parent = queue.pop()
        try:
            text = Path(f"/proc/{parent}/task/{parent}/children").read_text()
        except OSError:
            continue
        for child in map(int, text.split()):
            found.append(child)
            queue.append(child)
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="parent-death signal")
def test_the_embedded_router_and_workers_die_with_a_master_killed_at_any_moment(tmp_path):
    chance = random.Random(15)
    for trial in range(20):
        out = tmp_path / f"run-{trial}"
        proc = subprocess.Popen(snakebot_command(
            "evolve", "--workers", "2", "--population", "6", "--generations", "50",
            "--set", "sim.duration=0.4", "--out", str(out)),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(chance.uniform(0.3, 4.0))  # a random phase: start-up, first gens, later
        descendants = children(proc.pid)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        deadline = time.monotonic() + 15.0
        while any(alive(c) for c in descendants) and time.monotonic() < deadline:
            time.sleep(0.05)
        survivors = [c for c in descendants if alive(c)]
        for survivor in survivors:
            os.kill(survivor, signal.SIGKILL)
        assert not survivors, f"trial {trial}: {len(survivors)} children outlived the master"


def test_a_run_killed_before_its_first_generation_resumes_from_generation_0(tmp_path):
    config = Config.of(sim=SimConfig(duration=0.4), gp=GPConfig(population=6, generations=3),
                    run=RunConfig(seed=3, workers=0))
    killed = tmp_path / "killed"
    with RunDirectory(killed, SNAKEBOT, config=config):  # what a kill right after the start leaves
        assert load_config(killed / "config.toml") == config  # written first
    resumed = subprocess.run(snakebot_command("evolve", "--resume", str(killed)),
                             capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    fresh = tmp_path / "fresh"
    subprocess.run(snakebot_command("evolve", "--workers", "0", "--population", "6",
                                    "--generations", "3", "--seed", "3", "--set",
                                    "sim.duration=0.4", "--out", str(fresh)), check=True,
                   capture_output=True, timeout=300)
    assert log_without_timing(killed) == log_without_timing(fresh)


@pytest.mark.parametrize(("args", "message"), [
    (["replay", str(EXAMPLES / "zero.xml"), "--out", "{tmp}/missing/gait.gif"],
     "folder {tmp}/missing does not exist"),
    (["replay", str(EXAMPLES / "zero.xml"), "--out", "{tmp}"], "is a folder, not a file"),
    (["evaluate", str(EXAMPLES / "zero.xml"), "--trajectory", "{tmp}/missing/path.csv"],
     "folder {tmp}/missing does not exist"),
    (["evolve", "--workers", "0", "--out", "{tmp}/file/run"], "cannot create run directory"),
    (["report", str(EXAMPLES), "--out", "{tmp}/file/report"], "is a file, not a folder"),
])
def test_bad_output_paths_are_refused_before_any_work(tmp_path, args, message):
    (tmp_path / "file").write_text("not a folder")
    command = [a.format(tmp=tmp_path) for a in args]
    proc = subprocess.run(snakebot_command(*command), capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert message.format(tmp=tmp_path) in proc.stderr
    assert "Traceback" not in proc.stderr
