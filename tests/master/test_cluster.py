"""The embedded local default: router and workers as named child processes."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from snakebot.common.config import Config, RunConfig, TransportConfig
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.common.transport import client_config, open_session
from snakebot.master.cluster import LocalCluster
from snakebot.master.dispatch import ZenohEvaluator
from snakebot.master.evaluation import open_evaluator
from snakebot.master.evaluators import InProcessEvaluator
from snakebot.master.evolve import evolve
from snakebot.problems import PROBLEMS
from tests.master.test_evolve import columns

SNAKEBOT = PROBLEMS["snakebot"]


def test_cluster_children_name_their_roles_and_stop_cleanly(tmp_path):
    with LocalCluster(2, log_dir=tmp_path, prefix="tcluster") as cluster:
        transport = TransportConfig(key_prefix="tcluster")
        with open_session(client_config(transport, [cluster.endpoint]), "test") as session, \
                ZenohEvaluator(session, SNAKEBOT, SimConfig(), prefix="tcluster",
                               notify=lambda line: None) as watcher:
            assert watcher.wait_for_workers(2, 60.0)
        cmdlines = {name: Path(f"/proc/{p.pid}/cmdline").read_bytes().replace(b"\0", b" ")
                    for name, p in [("router", cluster.router), *cluster.workers.items()]}
        comms = {name: Path(f"/proc/{p.pid}/comm").read_text().strip()
                 for name, p in [("router", cluster.router), *cluster.workers.items()]}
    assert b"-m snakebot.common.router" in cmdlines["router"]  # a module entry, not the CLI
    assert b"-m snakebot.worker.process --id local-1" in cmdlines["local-1"]
    assert comms["local-2"] == "sb-worker-local"  # the 15 bytes top shows
    assert comms["router"] == "snakebot-router"
    assert cluster.router.returncode == 0
    assert all(p.returncode == 0 for p in cluster.workers.values())
    assert "stopped after" in (tmp_path / "worker-local-1.log").read_text()


def test_embedded_zenoh_run_equals_the_in_process_run(tmp_path):
    config = Config.of(sim=SimConfig(duration=1.0),
                    gp=GPConfig(population=10, generations=3, target_fitness=1e9),
                    run=RunConfig(seed=9, workers=2),
                    transport=TransportConfig(key_prefix="tembedded"))
    with open_evaluator(config, tmp_path / "logs", notify=lambda line: None) as evaluator:
        assert isinstance(evaluator.inner, ZenohEvaluator)
        zenoh_run = evolve(config, evaluator)
    local = dataclasses.replace(config, run=dataclasses.replace(config.run, workers=0))
    with open_evaluator(local) as evaluator:
        assert isinstance(evaluator.inner, InProcessEvaluator)
        in_process = evolve(local, evaluator)
    assert columns(zenoh_run.records) == columns(in_process.records)
