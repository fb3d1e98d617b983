"""The shipped mutual-TLS + access-control recipe, brought up for real: generated
certificates, a router process with deploy/zenoh/router-mtls-acl.json5, a worker process
started with --zenoh-config, and each role allowed what it needs and refused the rest."""

from __future__ import annotations

import contextlib
import subprocess
import threading
import time
from pathlib import Path

import pytest
import zenoh

from snakebot.analysis.dashboard.server import LiveFollower
from snakebot.analysis.dashboard.state import DashboardState
from snakebot.common.config import TransportConfig
from snakebot.common.live import history_selector
from snakebot.common.protocol import worker_token_key
from snakebot.common.sim_config import SimConfig
from snakebot.common.transport import (
    TransportError,
    client_config,
    direct_callback,
    free_loopback_endpoint,
    open_session,
)
from snakebot.entry import snakebot_command
from snakebot.master.dispatch import RetryPolicy, ZenohEvaluator
from snakebot.master.live import LivePublisher
from snakebot.problems import PROBLEMS
from tests.master.test_dispatch import documents, reference

SNAKEBOT = PROBLEMS["snakebot"]

ROOT = Path(__file__).resolve().parents[2]
SIM = SimConfig(duration=1.0)
# A denied message has no event to wait for: its absence is observed over this window,
# after the allowed messages sent beside it have arrived.
NEGATIVE_WINDOW_S = 1.0


def configs(tmp_path: Path) -> tuple[Path, dict[str, Path]]:
    """Certificates from the shipped script, and the shipped files pointed at them."""
    certs = tmp_path / "certs"
    subprocess.run([str(ROOT / "deploy" / "tls" / "make-certs.sh"), str(certs), "localhost",
                    "worker", "master", "island", "stranger", "dashboard"], check=True,
                   capture_output=True)
    router = tmp_path / "router.json5"
    router.write_text((ROOT / "deploy/zenoh/router-mtls-acl.json5").read_text()
                      .replace("/etc/snakebot/tls", str(certs)))
    clients = {}
    for role in ("worker", "master", "island", "stranger", "dashboard"):
        clients[role] = tmp_path / f"client-{role}.json5"
        clients[role].write_text((ROOT / "deploy/zenoh/client-mtls.json5").read_text()
                                 .replace("/etc/snakebot/tls", str(certs))
                                 .replace("ROLE", role))
    return router, clients


@contextlib.contextmanager
def process(*args: str):
    proc = subprocess.Popen(snakebot_command(*args), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        yield proc
    finally:
        proc.kill()
        proc.wait(timeout=30)


def session(client: Path, endpoint: str) -> zenoh.Session:
    return open_session(client_config(TransportConfig(zenoh_config=str(client)), [endpoint]),
                        "test client", 30.0)


def received_through_router(subscriber: zenoh.Session, pattern: str,
                            sends: list[tuple[zenoh.Session, str, bytes]]) -> list[bytes]:
    """What ``subscriber`` receives on ``pattern`` while each (session, key, payload) of
    ``sends`` is put: again until something arrives (the subscription takes a moment to
    reach the router), then for NEGATIVE_WINDOW_S more, for what must not come."""
    received: list[bytes] = []
    arrived = threading.Event()

    def on_sample(sample: zenoh.Sample) -> None:
        received.append(sample.payload.to_bytes())
        arrived.set()

    with subscriber.declare_subscriber(pattern, direct_callback(on_sample)):
        for _attempt in range(20):
            for session_, key, payload in sends:
                session_.put(key, payload)
            if arrived.wait(0.5):
                break
        time.sleep(NEGATIVE_WINDOW_S)
    return received


def test_each_role_gets_what_it_needs_and_nothing_else(tmp_path):
    router, clients = configs(tmp_path)
    endpoint = free_loopback_endpoint().replace("tcp/127.0.0.1", "tls/localhost")
    docs = documents(4)
    with process("router", "--zenoh-config", str(router), "--listen", endpoint), \
            process("worker", "--id", "w1", "--zenoh-config", str(clients["worker"]),
                    "--connect", endpoint), \
            session(clients["master"], endpoint) as master, \
            session(clients["stranger"], endpoint) as stranger, \
            session(clients["worker"], endpoint) as worker_role, \
            session(clients["island"], endpoint) as island:
        # A stranger (a certificate from the CA, no role) cannot announce a worker nor
        # answer for one; the master sees the real worker only and gets its results.
        forged = []
        with stranger.liveliness().declare_token(worker_token_key(
                "evil", str(stranger.zid()))), \
                stranger.declare_queryable("snakebot/worker/*/eval",
                                           direct_callback(forged.append), complete=True), \
                ZenohEvaluator(master, SNAKEBOT, SIM, RetryPolicy(query_timeout_s=20.0),
                               notify=lambda line: None) as evaluator:
            assert evaluator.wait_for_workers(1, 60.0)
            time.sleep(NEGATIVE_WINDOW_S)
            assert evaluator.live_workers == {"w1"}
            results = evaluator.evaluate(docs)
            assert evaluator.stats.forged == 0 and not forged  # queries never reached it
        assert [(r.status, r.fitness) for r in results] == reference(docs, SIM)
        # Neither the stranger nor a worker certificate may query a worker.
        for other in (stranger, worker_role):
            replies = list(other.get("snakebot/worker/w1/eval", payload=b"x", timeout=3.0))
            assert not [r for r in replies if r.ok is not None]
        # Only an island certificate may send migrants.
        key = "snakebot/run/r/island/{}/migrants"
        received = received_through_router(island, key.format("*"), [
            (worker_role, key.format("w"), b"from a worker"),
            (stranger, key.format("s"), b"from a stranger"),
            (island, key.format("i"), b"from an island")])
        assert set(received) == {b"from an island"}
        assert received == [b"from an island"]


def test_a_client_without_a_certificate_cannot_connect(tmp_path):
    router, clients = configs(tmp_path)
    endpoint = free_loopback_endpoint().replace("tcp/127.0.0.1", "tls/localhost")
    anonymous = tmp_path / "anonymous.json5"
    anonymous.write_text((ROOT / "deploy/zenoh/client-tls.json5").read_text()
                         .replace("/etc/snakebot/tls", str(tmp_path / "certs")))
    with process("router", "--zenoh-config", str(router), "--listen", endpoint):
        with session(clients["master"], endpoint):  # the router is up and takes a role
            pass
        with pytest.raises(TransportError):
            open_session(client_config(TransportConfig(zenoh_config=str(anonymous)),
                                       [endpoint]), "anonymous", 3.0)


@pytest.mark.parametrize("role", [["worker", "--id", "w"], ["master"]])
def test_zenoh_config_flag_is_read_by_workers_and_masters(tmp_path, role):
    missing = tmp_path / "nowhere.json5"
    proc = subprocess.run(snakebot_command(*role, "--zenoh-config", str(missing),
                                           "--connect", "tcp/127.0.0.1:9"),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert "cannot load Zenoh config" in proc.stderr and str(missing) in proc.stderr


def history_routed(session: zenoh.Session, run: str, tries: int = 30) -> bool:
    """Whether a history query of ``run`` gets an answer within ``tries`` queries of a
    second each: the router has the master's queryable (a query sent before the
    declaration has travelled gets no reply, under load more often)."""
    return any(any(reply.ok is not None
                   for reply in session.get(history_selector(run), timeout=1.0))
               for _ in range(tries))


def test_only_masters_publish_progress_and_a_dashboard_only_watches(tmp_path):
    router, clients = configs(tmp_path)
    endpoint = free_loopback_endpoint().replace("tcp/127.0.0.1", "tls/localhost")
    key = "snakebot/live/run/r/{}"
    with process("router", "--zenoh-config", str(router), "--listen", endpoint), \
            session(clients["master"], endpoint) as master, \
            session(clients["worker"], endpoint) as worker_role, \
            session(clients["stranger"], endpoint) as stranger, \
            session(clients["dashboard"], endpoint) as dashboard, \
            session(clients["dashboard"], endpoint) as other_dashboard:
        received = received_through_router(dashboard, key.format("*"), [
            (worker_role, key.format("generation"), b"from a worker"),
            (stranger, key.format("generation"), b"from a stranger"),
            (other_dashboard, key.format("generation"), b"from a dashboard"),
            (master, key.format("generation"), b"from a master")])
        assert set(received) == {b"from a master"}
        # A dashboard joining late gets a master's history from its queryable.
        with LivePublisher(master, "r", "") as publisher:
            publisher.generation({"generation": 0, "best": 1.0})
            assert history_routed(dashboard, "r")  # the master's queryable has reached it
            state = DashboardState()
            with LiveFollower(dashboard, state):
                assert state.wait_for(lambda snap: snap["runs"]
                                      and snap["runs"][0]["generations"] == 1, 30)
        # A dashboard certificate may not ask a worker anything.
        replies = list(dashboard.get("snakebot/worker/w1/eval", payload=b"x", timeout=3.0))
        assert not [r for r in replies if r.ok is not None]
