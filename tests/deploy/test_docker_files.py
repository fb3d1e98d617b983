"""The container files: the image installs from exactly what its Dockerfile copies."""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
import zipfile

from tests.conftest import ROOT

DOCKERFILE = ROOT / "deploy" / "Dockerfile"


def copied_paths() -> list[str]:
    """The sources of every COPY line of the Dockerfile (its destinations dropped)."""
    paths = []
    for line in DOCKERFILE.read_text().splitlines():
        words = line.split()
        if words and words[0] == "COPY":
            paths += words[1:-1]
    return paths


def package_folders() -> list[str]:
    """The repository's top-level package folders, as pyproject.toml lists them."""
    packages = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"][
        "packages"]
    return sorted({name.split(".")[1] if "." in name else name for name in packages})


def test_the_dockerfile_copies_every_package_folder_and_the_wheel_builds_from_them(tmp_path):
    copied = copied_paths()
    assert "problems" in package_folders()
    for package in package_folders():
        assert package in copied, f"deploy/Dockerfile does not copy {package}/"
    assert "constraints.txt" in copied and "-c constraints.txt" in DOCKERFILE.read_text()
    context = tmp_path / "context"
    context.mkdir()
    for path in copied:
        source = ROOT / path
        if source.is_dir():
            shutil.copytree(source, context / path,
                            ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(source, context / path)
    out = tmp_path / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--no-build-isolation", "--wheel-dir", str(out), str(context)],
                   check=True, capture_output=True)
    (wheel,) = out.glob("snakebot-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
    for package in set(package_folders()) - {"snakebot"}:  # snakebot/ is the wheel's root
        for module in (ROOT / package).rglob("*.py"):
            assert f"snakebot/{module.relative_to(ROOT)}" in names


def test_the_build_context_leaves_out_what_is_not_source():
    ignored = set((ROOT / ".dockerignore").read_text().split())
    assert {".venv", ".git", "runs"} <= ignored
    assert not {path.split("/")[0] for path in copied_paths()} & ignored


def test_compose_pins_the_router_and_writes_to_a_named_volume():
    compose = (ROOT / "deploy" / "compose.yaml").read_text()
    assert "eclipse/zenoh:latest" not in compose and "image: eclipse/zenoh:1." in compose
    assert "- runs:/runs" in compose and "../runs" not in compose
    assert "--resume /runs/flat" in compose  # a second `up` resumes instead of refusing
    assert "chown snakebot /runs" in DOCKERFILE.read_text()
