"""The embedded local default: a Zenoh router and N workers as child processes of the master.

Children are the module entries of their roles, ``python -m snakebot.common.router`` and
``python -m snakebot.worker.process`` (what ``snakebot router`` / ``snakebot worker`` run;
each names its process for ``ps`` and ``top``), in their own session so that a Ctrl-C at
the terminal reaches only the master, which then stops them in order: workers first (each
finishes its evaluation), the router last. On Linux each child also gets SIGTERM if the
master dies, so none is left behind.
"""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import IO, Any

from snakebot.common.config import toml_value
from snakebot.common.files import FileWriteError
from snakebot.common.proctitle import linux_libc
from snakebot.common.protocol import PREFIX
from snakebot.common.transport import free_loopback_endpoint
from snakebot.common.worker_config import WorkerConfig

_PR_SET_PDEATHSIG = 1
STOP_GRACE_S = 10.0


# The C library, loaded once in the parent: a child between fork and exec must not look it
# up nor ``dlopen`` it (the forked copy of a multithreaded parent can deadlock on a lock
# another thread held).
_LIBC = linux_libc()


def _die_with_parent(signum: int = signal.SIGTERM) -> None:  # in the child, fork to exec
    """Ask the kernel for ``signum`` when the parent dies; if it died already (between the
    fork and here), go at once."""
    parent = os.getppid()
    if _LIBC is not None:
        _LIBC.prctl(_PR_SET_PDEATHSIG, signum, 0, 0, 0)
        if os.getppid() != parent:
            os._exit(1)


def die_with_parent_abruptly() -> None:
    """``preexec_fn`` of children that must not outlive a killed parent even for a moment:
    the embedded router and workers (stateless: nothing is lost) and a campaign's masters
    (their checkpoints make the abrupt end harmless). A graceful SIGTERM would let a worker
    wait for a router that is gone before it closes."""
    _die_with_parent(signal.SIGKILL)


ROUTER_ENTRY = "snakebot.common.router"
WORKER_ENTRY = "snakebot.worker.process"
MASTER_ENTRY = "snakebot.master.process"


def module_command(module: str, *args: str) -> list[str]:
    """The command line that runs a role's module entry with this interpreter."""
    return [sys.executable, "-m", module, *args]


class LocalCluster:
    """A router and ``workers`` worker processes on this machine, for one ``with`` block.

    Args:
        workers: Number of worker processes.
        wall_limit_s: Each worker's bound on one evaluation.
        log_dir: Where each child's output goes (``router.log``, ``worker-<i>.log``);
            ``None`` discards it.
        endpoint: Router endpoint (default: a free loopback port).
        prefix: First key chunk.
        warp: Where given, the first worker (``local-warp``) runs on MuJoCo Warp with these
            settings (``[worker]``), the others on the CPU engine.

    Attributes:
        endpoint: The router's endpoint, for clients to connect to.
        worker_ids: Ids of the workers started.
    """

    def __init__(self, workers: int, wall_limit_s: float = 30.0, log_dir: Path | None = None,
                 endpoint: str = "", prefix: str = PREFIX,
                 warp: WorkerConfig | None = None) -> None:
        self.endpoint = endpoint or free_loopback_endpoint()
        self.worker_ids = [f"local-{i + 1}" for i in range(workers)]
        self._warp = warp
        if warp is not None and self.worker_ids:
            self.worker_ids[0] = "local-warp"
        self._wall_limit_s = wall_limit_s
        self._log_dir = log_dir
        self._prefix = prefix
        self.router: subprocess.Popen[bytes] | None = None
        self.workers: dict[str, subprocess.Popen[bytes]] = {}
        self._logs: list[IO[bytes]] = []

    def _spawn(self, name: str, module: str, args: list[str]) -> subprocess.Popen[bytes]:
        out: Any = subprocess.DEVNULL
        if self._log_dir is not None:
            path = self._log_dir / f"{name}.log"
            try:
                self._log_dir.mkdir(parents=True, exist_ok=True)
                out = path.open("ab")
            except OSError as exc:
                raise FileWriteError(path, exc) from exc
            self._logs.append(out)
        return subprocess.Popen(module_command(module, *args), stdout=out,
                                stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True,
                                preexec_fn=die_with_parent_abruptly)

    def start_router(self) -> None:
        """Start (or restart) the router on the cluster's endpoint."""
        self.router = self._spawn("router", ROUTER_ENTRY, ["--listen", self.endpoint])

    def start_worker(self, worker_id: str) -> subprocess.Popen[bytes]:
        """Start one worker connected to the cluster's router."""
        engine = []
        if self._warp is not None and worker_id == "local-warp":
            engine = [f"worker.{key}={toml_value(value)}" for key, value in (
                ("engine", "warp"), ("worlds", self._warp.worlds),
                ("device", self._warp.device))]
        process = self._spawn(f"worker-{worker_id}", WORKER_ENTRY, [
            "--id", worker_id, "--connect", self.endpoint,
            "--wall-limit", repr(self._wall_limit_s), "--set",
            f"transport.key_prefix={toml_value(self._prefix)}",
            *(arg for setting in engine for arg in ("--set", setting))])
        self.workers[worker_id] = process
        return process

    def __enter__(self) -> LocalCluster:
        self.start_router()
        for worker_id in self.worker_ids:
            self.start_worker(worker_id)
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def stop(self) -> None:
        """Stop the workers (each finishes its evaluation), then the router."""
        for process in self.workers.values():
            _signal(process, signal.SIGINT)
        for process in self.workers.values():
            _reap(process)
        if self.router is not None:
            _signal(self.router, signal.SIGINT)
            _reap(self.router)
        for log in self._logs:
            log.close()
        self._logs.clear()


def _signal(process: subprocess.Popen[bytes], signum: int) -> None:
    if process.poll() is None:
        with contextlib.suppress(ProcessLookupError):
            process.send_signal(signum)


def _reap(process: subprocess.Popen[bytes]) -> None:
    try:
        process.wait(timeout=STOP_GRACE_S)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
