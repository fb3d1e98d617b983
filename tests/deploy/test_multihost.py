"""Several machines, as deploy/README.md describes them, in network namespaces.

The router, two workers and the master each run in a network namespace of their own, with
their own address on a virtual LAN (a bridge in a fifth namespace), connected only by the
endpoints given on their command lines. Mid-run one worker's link is cut; the run must end
with the results an uninterrupted run gives (the GP's results do not depend on which worker
evaluated what). Needs root and iproute2 (network namespaces); skipped with the reason
where they are missing.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import subprocess
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest

from snakebot.common.files import read_jsonl
from snakebot.entry import snakebot_command

pytestmark = pytest.mark.slow

SUBNET = "10.213.77"
HOSTS = {"router": 1, "worker1": 2, "worker2": 3, "master": 4}
RUN = ["--set", "gp.population=16", "--set", "gp.generations=20",
       "--set", "gp.target_fitness=1e9", "--set", "sim.duration=2.0", "--seed", "5"]
WAIT_S = 120.0


def _ip(*args: str) -> None:
    subprocess.run(["ip", *args], check=True, capture_output=True, timeout=30)


def _why_no_namespaces() -> str:
    if shutil.which("ip") is None:
        return "iproute2 (the ip command) is not installed"
    if os.geteuid() != 0:
        return "network namespaces need root"
    probe = f"sbprobe{uuid.uuid4().hex[:6]}"
    try:
        _ip("netns", "add", probe)
    except (subprocess.CalledProcessError, OSError) as exc:
        return f"cannot create a network namespace here ({exc})"
    _ip("netns", "del", probe)
    return ""


class Lan:
    """Namespaces named ``<tag>-<host>`` on a bridge in ``<tag>-sw``."""

    def __init__(self) -> None:
        self.tag = f"sb{uuid.uuid4().hex[:5]}"
        self.switch = f"{self.tag}-sw"
        self.made: list[str] = []

    def namespace(self, host: str) -> str:
        return f"{self.tag}-{host}"

    def address(self, host: str) -> str:
        return f"{SUBNET}.{HOSTS[host]}"

    def build(self) -> None:
        _ip("netns", "add", self.switch)
        self.made.append(self.switch)
        _ip("-n", self.switch, "link", "add", "br0", "type", "bridge")
        _ip("-n", self.switch, "link", "set", "br0", "up")
        for index, host in enumerate(HOSTS):
            space = self.namespace(host)
            _ip("netns", "add", space)
            self.made.append(space)
            outer, inner = f"{self.tag}p{index}", f"{self.tag}h{index}"
            _ip("link", "add", outer, "type", "veth", "peer", "name", inner)
            _ip("link", "set", outer, "netns", self.switch)
            _ip("link", "set", inner, "netns", space)
            _ip("-n", self.switch, "link", "set", outer, "master", "br0", "up")
            _ip("-n", space, "link", "set", inner, "name", "eth0")
            _ip("-n", space, "addr", "add", f"{self.address(host)}/24", "dev", "eth0")
            _ip("-n", space, "link", "set", "eth0", "up")
            _ip("-n", space, "link", "set", "lo", "up")

    def cut(self, host: str) -> None:
        """Pull the cable: the host's link goes down on the switch's side."""
        _ip("-n", self.switch, "link", "set", f"{self.tag}p{list(HOSTS).index(host)}", "down")

    def run(self, host: str, command: list[str], log: Path) -> subprocess.Popen:
        with log.open("w") as out:
            return subprocess.Popen(["ip", "netns", "exec", self.namespace(host), *command],
                                    stdout=out, stderr=subprocess.STDOUT)

    def destroy(self) -> None:
        for space in reversed(self.made):
            with contextlib.suppress(subprocess.CalledProcessError, OSError):
                _ip("netns", "del", space)


@pytest.fixture()
def lan() -> Iterator[Lan]:
    reason = _why_no_namespaces()
    if reason:
        pytest.skip(f"multi-host test skipped: {reason}")
    network = Lan()
    try:
        network.build()
        yield network
    finally:
        network.destroy()


def _wait_for(condition, timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.2)  # polling files written by other processes, not synchronisation


def _fitness_columns(run_dir: Path) -> list[tuple]:
    return [(r["generation"], r["best"], r["mean"], r["best_so_far"])
            for r in read_jsonl(run_dir / "log.jsonl")]


def test_router_workers_and_master_on_separate_hosts_survive_a_cut_link(lan, tmp_path):
    endpoint = f"tcp/{lan.address('router')}:7447"
    processes = []
    try:
        processes.append(lan.run("router", snakebot_command("router", "--listen", endpoint),
                                 tmp_path / "router.log"))
        for worker in ("worker1", "worker2"):
            processes.append(lan.run(worker, snakebot_command(
                "worker", "--id", worker, "--connect", endpoint), tmp_path / f"{worker}.log"))
        out = tmp_path / "run"
        master = lan.run("master", snakebot_command(
            "master", "--connect", endpoint, "--out", str(out), *RUN,
            "--set", "transport.query_timeout_s=15.0"), tmp_path / "master.log")
        processes.append(master)
        _wait_for(lambda: (out / "log.jsonl").exists()
                  and len((out / "log.jsonl").read_text().splitlines()) >= 2, WAIT_S,
                  "two generations on the namespaced hosts")
        # 20 generations, so that the cut falls inside the run even on a fast machine (one
        # ran all of 6 generations between two polls, and no job was lost to the cut).
        assert master.poll() is None, "the run ended before the link was cut"
        lan.cut("worker1")
        assert master.wait(timeout=WAIT_S) == 0, (tmp_path / "master.log").read_text()
    finally:
        for process in processes:
            if process.poll() is None:
                process.kill()
            process.wait(timeout=30)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["generations"] == 20 and summary["failures"] == 0
    reference = tmp_path / "reference"
    subprocess.run(snakebot_command("evolve", "--workers", "1", "--out", str(reference), *RUN),
                   check=True, capture_output=True, timeout=600)
    assert _fitness_columns(out) == _fitness_columns(reference)
    log = (tmp_path / "master.log").read_text()
    assert any(line.startswith("worker worker1 ") and "resubmitting" in line
               for line in log.splitlines())  # the lost worker was reported
