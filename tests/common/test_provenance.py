"""The software versions a run records, and which changes break its reproduction."""

from __future__ import annotations

import tomllib
from pathlib import Path

import mujoco
import numpy as np

from snakebot.common.provenance import deciding_changes, simulator, software_versions

ROOT = Path(__file__).resolve().parents[2]


def test_the_versions_name_the_simulator_actually_imported():
    versions = software_versions()
    assert versions["mujoco"] == mujoco.__version__
    assert versions["numpy"] == np.__version__
    assert versions["python"].count(".") == 2
    assert set(versions) >= {"eclipse-zenoh", "lxml", "snakebot"}
    # What a worker names in its replies: the packages that decide a trial.
    assert simulator() == f"mujoco {mujoco.__version__}, numpy {np.__version__}"


def test_only_a_deciding_package_that_changed_is_reported():
    then = {"python": "3.11.7", "mujoco": "4.0.1", "numpy": "2.4.6", "snakebot": "0.1.0"}
    assert deciding_changes(then, dict(then)) == []
    # Python and our own version are recorded for the reader, not compared.
    assert deciding_changes(then, {**then, "python": "3.12.1", "snakebot": "0.2.0"}) == []
    now = {**then, "mujoco": "4.1.0", "numpy": "2.5.0"}
    assert deciding_changes(then, now) == ["mujoco 4.0.1 -> 4.1.0", "numpy 2.4.6 -> 2.5.0"]
    assert deciding_changes(then, {"numpy": "2.4.6"}) == ["mujoco 4.0.1 -> not installed"]


def test_a_record_from_before_versions_were_kept_is_not_a_change():
    assert deciding_changes({}, software_versions()) == []
    assert deciding_changes({"numpy": np.__version__}, software_versions()) == []


def test_the_project_allows_a_mujoco_range_and_installs_the_release_it_runs_on():
    dependencies = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "dependencies"]
    assert [d for d in dependencies if d.startswith("mujoco")] == ["mujoco>=4.0.1,<5"]
    constraints = (ROOT / "constraints.txt").read_text().split()
    assert f"mujoco=={mujoco.__version__}" in constraints  # make installs the tested release
    assert "-c constraints.txt" in (ROOT / "Makefile").read_text()
