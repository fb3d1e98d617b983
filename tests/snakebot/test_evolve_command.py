"""``snakebot evolve`` as a person runs it."""

from __future__ import annotations

import json
import subprocess
import sys


def snakebot(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "snakebot", *args], capture_output=True,
                          text=True, timeout=300)


def test_short_run_prints_one_line_per_generation_and_where_the_results_are(tmp_path):
    out = tmp_path / "run"
    proc = snakebot("evolve", "--config", "configs/quick.toml", "--population", "6",
                    "--generations", "2", "--workers", "2", "--seed", "3",
                    "--set", "sim.duration=1.0", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert [line[:13] for line in proc.stdout.splitlines() if line.startswith("gen ")] == \
        ["gen   0 (1/2)", "gen   1 (2/2)"]
    assert str(out) in proc.stdout
    config = (out / "config.toml").read_text()
    assert "seed = 3" in config and "population = 6" in config and "workers = 2" in config
    assert len((out / "log.jsonl").read_text().splitlines()) == 2
    assert json.loads((out / "summary.json").read_text())["seed"] == 3
    # It ends by saying what to try next, as commands that work as printed.
    hints = proc.stdout.split("next:\n", 1)[1].splitlines()
    assert [h.split()[1] for h in hints] == ["show", "replay", "report", "dashboard"]
    show = snakebot(*hints[0].split()[1:3])
    assert show.returncode == 0 and show.stdout.startswith("GenH = ")


def test_bad_config_values_exit_2_with_a_message(tmp_path):
    proc = snakebot("evolve", "--population", "1", "--out", str(tmp_path / "r"))
    assert proc.returncode == 2 and "gp.population" in proc.stderr
    proc = snakebot("evolve", "--set", "gp.bloat_control=magic", "--out", str(tmp_path / "r"))
    assert proc.returncode == 2 and "bloat_control" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_islands_without_workers_are_refused_with_the_reason(tmp_path):
    proc = snakebot("evolve", "--islands", "3", "--workers", "0", "--population", "8",
                    "--out", str(tmp_path / "run"))
    assert proc.returncode == 2 and "--islands needs embedded workers" in proc.stderr
    assert not (tmp_path / "run").exists()
