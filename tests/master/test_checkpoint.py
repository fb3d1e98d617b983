"""Checkpoints: a run killed at a random moment resumes to the same log as one never killed."""

from __future__ import annotations

import contextlib
import json
import random
import signal
import subprocess
import sys

import pytest

from snakebot.master import checkpoint

RUN = ["--workers", "0", "--population", "12", "--generations", "8", "--set",
       "sim.duration=1.0", "--seed", "4"]
TIMING = ("wall_s", "evals_per_s")


def snakebot(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "snakebot", *args], capture_output=True,
                          text=True, timeout=300)


def log_without_timing(run_dir):
    return [{k: v for k, v in json.loads(line).items() if k not in TIMING}
            for line in (run_dir / "log.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_run_killed_at_a_random_moment_resumes_to_the_same_log(tmp_path, seed):
    reference = tmp_path / "reference"
    assert snakebot("evolve", *RUN, "--out", str(reference)).returncode == 0
    chance = random.Random(seed)
    generation, extra = chance.randint(1, 6), chance.uniform(0.0, 0.15)
    killed = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "snakebot", "evolve", *RUN, "--out",
                             str(killed)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                            text=True)
    try:
        for line in proc.stdout:
            if line.startswith(f"gen {generation - 1:>3} ({generation}/"):
                break
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(timeout=extra)  # let it run on for a random moment
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    finally:
        proc.kill()
    resumed = snakebot("evolve", "--resume", str(killed))
    assert resumed.returncode == 0, resumed.stderr
    assert "resuming" in resumed.stdout
    assert log_without_timing(killed) == log_without_timing(reference)
    assert (killed / "best.xml").read_text() == (reference / "best.xml").read_text()
    assert (killed / "population.xml").read_text() == (reference / "population.xml").read_text()


def test_resume_can_extend_the_budget_and_refuses_what_is_not_a_run(tmp_path):
    run = tmp_path / "run"
    assert snakebot("evolve", *RUN, "--out", str(run)).returncode == 0
    longer = snakebot("evolve", "--resume", str(run), "--generations", "10")
    assert longer.returncode == 0 and len(log_without_timing(run)) == 10
    proc = snakebot("evolve", "--resume", str(tmp_path / "nothing"))
    assert proc.returncode == 2 and "not a run directory" in proc.stderr
    changed = snakebot("evolve", "--resume", str(run), "--population", "50", "--seed", "9")
    assert changed.returncode == 2  # refused, not silently ignored
    assert "--population, --seed cannot change it" in changed.stderr
    assert len(log_without_timing(run)) == 10  # the run is untouched


def test_a_damaged_checkpoint_is_reported_not_trusted(tmp_path):
    path = tmp_path / checkpoint.NAME
    path.write_text('{"format": 99}')
    with pytest.raises(checkpoint.CheckpointError, match="format"):
        checkpoint.load(path)
    path.write_text("{not json")
    with pytest.raises(checkpoint.CheckpointError, match="cannot read"):
        checkpoint.load(path)
