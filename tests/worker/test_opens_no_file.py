"""A worker opens no file while it reads and compiles a request: its request path runs under
``strace`` (tests/worker/open_probe.py), and every file system call between the probe's marks
is checked. The hostile requests name a real file by every file attribute of MuJoCo's schema;
the bundled model's assets come from the master (here, in memory)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.model_folders import model_folder
from tests.worker.open_probe import REAL, hostile_requests

ROOT = Path(__file__).resolve().parents[2]
# What the C runtime reads of the machine on its own (thread pools): no request names these.
MACHINE = re.compile(r'"/(sys|proc)/')
PATH_CALL = re.compile(r'^\d+\s+(\w+)\((?:AT_FDCWD, )?"([^"]*)"')


def _strace_works() -> bool:
    if shutil.which("strace") is None:
        return False
    return subprocess.run(["strace", "-qq", "-o", "/dev/null", "true"],
                          capture_output=True, check=False).returncode == 0


needs_strace = pytest.mark.skipif(not _strace_works(),
                                  reason="strace is not installed here or ptrace is refused "
                                         "(make test installs it with apt where it can)")


def traced(model: Path, tmp_path: Path, *flags: str) -> tuple[dict[str, list[str]], list[str]]:
    """The probe's reply statuses and the path calls it made between its marks."""
    log = tmp_path / "strace.log"
    proc = subprocess.run(["strace", "-f", "-qq", "-e", "trace=%file,write", "-o", str(log),
                           sys.executable, "-m", "tests.worker.open_probe", str(model), *flags],
                          cwd=ROOT, capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 0, proc.stderr
    calls, inside = [], False
    for line in log.read_text().splitlines():
        if "PROBE-BEGIN" in line:
            inside = True
        elif "PROBE-END" in line:
            inside = False
        elif inside and (match := PATH_CALL.match(line)) and not MACHINE.search(line):
            calls.append(f"{match.group(1)} {match.group(2)}")
    return json.loads(proc.stdout), calls


@needs_strace
def test_a_worker_opens_no_file_for_any_request_and_compiles_bundles_from_memory(tmp_path):
    statuses, calls = traced(model_folder(tmp_path / "robot"), tmp_path)
    assert calls == []
    assert set(statuses) == set(hostile_requests()) | {"bundle"}
    assert statuses.pop("bundle") == ["ok"]
    assert all(status == ["bad_request"] for status in statuses.values()), statuses


@needs_strace
def test_the_check_sees_a_file_opened_past_the_workers_rules(tmp_path):
    _, calls = traced(model_folder(tmp_path / "robot"), tmp_path, "--unguarded")
    assert any(call.endswith(f" {REAL}") for call in calls), calls  # MuJoCo stats it
