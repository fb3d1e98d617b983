"""Real router and worker processes over loopback for the Zenoh tests.

Every test gets its own key prefix and its own router port, multicast scouting off and
explicit endpoints; processes are stopped at the end of the test whatever happens.
Synchronisation is by events (liveliness tokens, replies), never by sleeping.
"""

from __future__ import annotations

import contextlib
import signal
import subprocess
import uuid
from collections.abc import Iterator

import pytest

from snakebot.common.config import TransportConfig, toml_value
from snakebot.common.sim_config import SimConfig
from snakebot.common.transport import client_config, free_loopback_endpoint, open_session
from snakebot.entry import snakebot_command
from snakebot.master.dispatch import RetryPolicy, ZenohEvaluator
from snakebot.problems import PROBLEMS

SNAKEBOT = PROBLEMS["snakebot"]


class Deployment:
    """A router and workers started by a test."""

    def __init__(self, prefix: str) -> None:
        self.prefix = prefix
        self.endpoint = free_loopback_endpoint()
        self.router: subprocess.Popen | None = None
        self.workers: dict[str, subprocess.Popen] = {}

    def start_router(self) -> subprocess.Popen:
        self.router = subprocess.Popen(snakebot_command("router", "--listen", self.endpoint),
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return self.router

    def start_worker(self, worker_id: str, *extra: str) -> subprocess.Popen:
        process = subprocess.Popen(
            snakebot_command("worker", "--id", worker_id, "--connect", self.endpoint,
                             "--set", f"transport.key_prefix={toml_value(self.prefix)}",
                             *extra),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.workers[worker_id] = process
        return process

    def session(self):
        transport = TransportConfig(key_prefix=self.prefix)
        return open_session(client_config(transport, [self.endpoint]), "test client")

    def evaluator(self, session, sim: SimConfig, query_timeout_s: float = 60.0,
                  retries: int = 2, **kwargs) -> ZenohEvaluator:
        return ZenohEvaluator(session, SNAKEBOT, sim, RetryPolicy(query_timeout_s, retries),
                              prefix=self.prefix, notify=lambda line: None, **kwargs)

    def stop(self) -> None:
        processes = [*self.workers.values(), *([self.router] if self.router else [])]
        for process in processes:
            if process.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    process.send_signal(signal.SIGCONT)
                    process.kill()
        for process in processes:
            process.wait(timeout=30)


@pytest.fixture()
def deployment() -> Iterator[Deployment]:
    """A fresh deployment with its router running; workers are started by the test."""
    deployed = Deployment(prefix=f"t{uuid.uuid4().hex[:10]}")
    deployed.start_router()
    try:
        yield deployed
    finally:
        deployed.stop()
