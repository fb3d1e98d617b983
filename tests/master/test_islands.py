"""Islands as real processes: migration in a ring, bad migrants, dead and late islands."""

from __future__ import annotations

import json
import signal
import subprocess

import numpy as np
import pytest

from snakebot.common.config import IslandsConfig
from snakebot.common.files import read_jsonl
from snakebot.common.genotype import Genotype, const, serialise, terminal
from snakebot.common.gp_config import GPConfig
from snakebot.entry import snakebot_command
from snakebot.master import engine
from snakebot.master.islands.link import migrants_key
from snakebot.master.islands.migrants import Migrant, migrants_document, parse_migrants, sources
from tests.common.test_genotype import XXE

FAST = ["--population", "6", "--set", "sim.duration=0.4", "--set", "islands.interval=1",
        "--set", "islands.migrants=2"]


def start_master(deployment, island, run, out, generations, *extra):
    return subprocess.Popen(
        snakebot_command("master", "--island", island, "--run", run, "--connect",
                         deployment.endpoint, "--set",
                         f"transport.key_prefix={deployment.prefix!r}", "--generations",
                         str(generations), "--out", str(out), *FAST, *extra),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_generation(process) -> None:
    """Block until the master reports its first generation (reads its output)."""
    for line in process.stdout:
        if "gen " in line:
            return
    raise AssertionError(f"master ended early: {process.stderr.read()}")


def test_two_islands_on_two_workers_exchange_migrants_in_a_ring(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.run(snakebot_command(
        "evolve", "--islands", "2", "--workers", "2", "--generations", "30", "--out",
        str(out), "--set", "transport.key_prefix='tring'", *FAST),
        capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    for island, other in (("island-1", "island-2"), ("island-2", "island-1")):
        records = read_jsonl(out / island / "migrations.jsonl")
        sent = [r for r in records if r["event"] == "sent"]
        received = [r for r in records if r["event"] == "received" and r["accepted"]]
        assert sent and received, island
        assert {r["from"] for r in received} == {other}
        log = read_jsonl(out / island / "log.jsonl")
        assert len(log) == 30 and sum(r["immigrants"] for r in log) > 0
    seeds = {json.loads((out / i / "summary.json").read_text())["seed"]
             for i in ("island-1", "island-2")}
    assert len(seeds) == 2  # islands differ by seed


def test_invalid_migrant_documents_are_refused_and_logged_and_the_island_carries_on(
        deployment, tmp_path):
    deployment.start_worker("w")
    master = start_master(deployment, "solo", "r1", tmp_path / "solo", 60)
    try:
        wait_for_generation(master)
        bad_genotype = migrants_document("r1", "evil", 0, "x", [
            Migrant(Genotype(const(1.0), terminal("adf")), 1.0)]).replace(
            b'<const value="1.0"/>', b"<adf/>")
        with deployment.session() as session:
            key = migrants_key(deployment.prefix, "r1", "evil")
            for payload in (b"<migrants", XXE.encode(), bad_genotype,
                            migrants_document("other-run", "evil", 0, "x", [])):
                session.put(key, payload)
        assert master.wait(timeout=300) == 0
    finally:
        master.kill()
    records = [r for r in read_jsonl(tmp_path / "solo" / "migrations.jsonl")
               if r["from"] == "evil"]
    reasons = " | ".join(r["reason"] for r in records)
    assert all(not r["accepted"] for r in records)
    assert "not well-formed" in reasons and "DTD" in reasons and "adf" in reasons
    assert "run 'other-run'" in reasons
    assert json.loads((tmp_path / "solo" / "summary.json").read_text())["generations"] == 60


def test_killing_one_island_mid_run_leaves_the_other_to_finish(deployment, tmp_path):
    for worker_id in ("w1", "w2"):
        deployment.start_worker(worker_id)
    a = start_master(deployment, "a", "r2", tmp_path / "a", 40)
    b = start_master(deployment, "b", "r2", tmp_path / "b", 400)
    try:
        wait_for_generation(b)
        b.send_signal(signal.SIGKILL)
        assert a.wait(timeout=300) == 0
    finally:
        a.kill()
        b.kill()
    summary = json.loads((tmp_path / "a" / "summary.json").read_text())
    assert summary["generations"] == 40 and summary["stop_reason"] == "budget"


def test_an_island_started_late_receives_migrants(deployment, tmp_path):
    deployment.start_worker("w1")
    early = start_master(deployment, "early", "r3", tmp_path / "early", 2000)
    try:
        wait_for_generation(early)
        late = start_master(deployment, "late", "r3", tmp_path / "late", 15)
        assert late.wait(timeout=300) == 0
        early.send_signal(signal.SIGINT)
        assert early.wait(timeout=120) == 130
    finally:
        early.kill()
    received = [r for r in read_jsonl(tmp_path / "late" / "migrations.jsonl")
                if r["event"] == "received" and r["accepted"]]
    assert received and {r["from"] for r in received} == {"early"}


def test_topologies_name_the_expected_sources():
    names = ["a", "b", "c", "d"]
    assert sources("a", names, "ring") == {"d"} and sources("c", names, "ring") == {"b"}
    assert sources("a", names, "full") == {"b", "c", "d"}
    picked = sources("a", names, "random", degree=2, seed=5)
    assert len(picked) == 2 and "a" not in picked
    assert picked == sources("a", names, "random", degree=2, seed=5)  # from the seed
    assert sources("a", ["a"], "ring") == frozenset()


def test_migrant_documents_round_trip_and_hostile_ones_are_refused():
    g = Genotype(terminal("time"), terminal("adf"))
    doc = migrants_document("r", "x", 3, "d", [Migrant(g, 12.5, 88.0, 3.0)])
    migration = parse_migrants(doc)
    assert migration.sender == "x" and migration.generation == 3
    assert migration.migrants == (Migrant(g, 12.5, 88.0, 3.0),)
    with pytest.raises(ValueError, match="DTD"):
        parse_migrants(XXE.encode())
    nan = doc.replace(b'fitness="12.5"', b'fitness="nan"')
    assert parse_migrants(nan).refused and not parse_migrants(nan).migrants


def test_immigrants_replace_the_worst_never_the_elites():
    gp = GPConfig(population=6, elites=2)
    population = [Genotype(const(float(i)), const(0.0)) for i in range(6)]
    state = engine.tell(engine.init(gp), gp, population, [5.0, 1.0, 4.0, 0.0, 3.0, 2.0])
    newcomers = [engine.Individual(Genotype(terminal("time"), terminal("adf")), f, f, 1)
                 for f in (0.5, 0.7, 0.9, 1.1, 1.3)]
    after = engine.replace_worst(state, gp, newcomers)
    kept = {serialise(p.genotype) for p in after.parents}
    assert serialise(population[0]) in kept and serialise(population[2]) in kept  # elites
    # Worst first among non-elites: slots 3 (0.0), 1 (1.0), 5 (2.0), 4 (3.0); 1.3 has no slot.
    assert [p.fitness for p in after.parents] == [5.0, 0.7, 4.0, 0.5, 1.1, 0.9]
    chosen = engine.emigrants(state, gp, 2, "best", np.random.default_rng(0))
    assert [c.fitness for c in chosen] == [5.0, 4.0]
    assert IslandsConfig().topology == "ring"


def test_island_overrides_reach_the_island(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text('[island.b.gp]\nbloat_control = "parsimony"\n')
    proc = subprocess.run(snakebot_command("master", "--island", "b", "--config", str(path)),
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "--connect" in proc.stderr  # parsed, then refused
    path.write_text('[island.b.gp]\nbloat_control = "magic"\n')
    proc = subprocess.run(snakebot_command("master", "--island", "b", "--config", str(path)),
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "[island.b]" in proc.stderr and "bloat_control" in proc.stderr
