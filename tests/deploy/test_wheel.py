"""The built wheel installs under the one namespace ``snakebot`` and works from a fresh venv."""

from __future__ import annotations

import shutil
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

from tests.conftest import ROOT

# What a source checkout holds that a build must not see (and that is slow to copy).
_NOT_SOURCE = shutil.ignore_patterns(".venv", ".git", "runs", "build", "*.egg-info",
                                     "__pycache__", ".pytest_cache", ".ruff_cache", "report",
                                     "scratch", "bench")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A wheel built from a copy of this checkout (so no build files land in the tree)."""
    source = tmp_path_factory.mktemp("source") / "snakebot"
    shutil.copytree(ROOT, source, ignore=_NOT_SOURCE)
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--no-build-isolation", "--wheel-dir", str(out), str(source)],
                   check=True, capture_output=True)
    (built,) = out.glob("snakebot-*.whl")
    return built


def test_the_wheels_only_top_level_name_is_snakebot(wheel):
    with zipfile.ZipFile(wheel) as archive:
        names = archive.namelist()
        tops = {name.split("/")[0] for name in names}
        (top_level,) = [n for n in names if n.endswith(".dist-info/top_level.txt")]
        declared = archive.read(top_level).decode().split()
    assert {t for t in tops if not t.endswith(".dist-info")} == {"snakebot"}
    assert declared == ["snakebot"]
    for package in ("common", "master", "worker", "analysis"):  # every module, under snakebot
        for module in (ROOT / package).rglob("*.py"):
            assert f"snakebot/{module.relative_to(ROOT)}" in names
    assert "snakebot/common/genotype.xsd" in names  # package data travels too
    assert "snakebot/analysis/dashboard/static/dashboard.js" in names  # and the page


def test_the_wheel_installed_in_a_fresh_venv_imports_and_evaluates(wheel, tmp_path):
    fresh = tmp_path / "venv"
    venv.EnvBuilder(with_pip=False).create(fresh)
    python = fresh / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
                    "--no-deps", "--no-index", str(wheel)], check=True, capture_output=True)
    # The dependencies (mujoco, zenoh...) come from this venv's site-packages, added after
    # the fresh one's: a path in a .pth file is searched, but its own .pth files (this
    # checkout's editable install) are not run, so only the wheel provides `snakebot`.
    purelib = subprocess.run([str(python), "-c", "import sysconfig; "
                              "print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()
    (Path(purelib) / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    probe = ("import importlib.util, snakebot, snakebot.worker.evaluate as e; "
             "print(e.__file__); print(importlib.util.find_spec('common'))")
    shown = subprocess.run([str(python), "-c", probe], cwd=tmp_path, check=True,
                           capture_output=True, text=True).stdout.split("\n")
    assert shown[0].startswith(str(fresh)), shown[0]
    assert shown[1] == "None"  # no top-level `common` to clash with other projects
    evaluated = subprocess.run([str(fresh / "bin" / "snakebot"), "evaluate", "--json", "-",
                                "--set", "sim.duration=0.4"], cwd=tmp_path,
                               input=(ROOT / "examples" / "sidewinder.xml").read_text(),
                               capture_output=True, text=True)
    assert evaluated.returncode == 0, evaluated.stderr
    assert '"status": "ok"' in evaluated.stdout
