"""An island's intake under attack: claimed fitness is never trusted, floods are capped."""

from __future__ import annotations

import dataclasses

import numpy as np

from snakebot.common.config import IslandsConfig
from snakebot.common.genotype import parse
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.master import engine
from snakebot.master.cache import BatchEvaluation, FitnessCache
from snakebot.master.evaluators import InProcessEvaluator
from snakebot.master.islands.migrants import Migrant, migrants_document
from snakebot.master.islands.migration import IslandMigration, MigrationLog
from snakebot.problems import PROBLEMS
from tests.conftest import example

SNAKEBOT = PROBLEMS["snakebot"]

SIM = SimConfig(duration=0.4)
GP = GPConfig(population=6, elites=1)
ISLANDS = IslandsConfig(interval=100, migrants=2, topology="full")


@dataclasses.dataclass
class Inbox:
    """A channel whose documents are put there by the test (no network)."""

    live_islands: frozenset[str]
    documents: list[tuple[str, bytes]] = dataclasses.field(default_factory=list)

    def publish(self, document: bytes) -> None:
        """Nothing goes out in these tests."""

    def received(self) -> list[tuple[str, bytes]]:
        taken, self.documents = self.documents, []
        return taken


def island(inbox: Inbox, notices: list[str]) -> IslandMigration:
    return IslandMigration("home", "run", ISLANDS, inbox, MigrationLog(None), SIM.digest,
                           notify=notices.append)


def start_state() -> engine.SearchState:
    population = [parse(example("zero"))] * GP.population
    return engine.tell(engine.init(GP), GP, population, [0.0] * GP.population)


def test_a_claimed_fitness_of_1e9_is_measured_not_believed_even_with_our_digest():
    inbox = Inbox(frozenset({"home", "forger"}))
    notices: list[str] = []
    migration = island(inbox, notices)
    sidewinder = parse(example("sidewinder"))
    inbox.documents.append(("forger", migrants_document(
        "run", "forger", 0, SIM.digest, [Migrant(sidewinder, 1e9, 90.0, 99.0)])))
    with InProcessEvaluator(SNAKEBOT, SIM) as evaluator:
        batch = BatchEvaluation(evaluator, FitnessCache(), SIM)
        state, counts = migration.step(start_state(), GP, 0, np.random.default_rng(0), batch,
                                       recall=batch.recall)
        measured = evaluator.evaluate([example("sidewinder")])[0].fitness
    assert counts["immigrants"] == 1
    newcomer = max(state.parents, key=lambda p: p.score)
    assert newcomer.fitness == measured < 1e6
    (record,) = [r for r in migration._log.records if r["event"] == "received"]
    assert record["claimed_fitness"] == 1e9 and record["fitness"] == measured


def test_a_flood_of_migrants_is_capped_per_sender_and_in_all_with_a_console_line():
    senders = [f"s{i}" for i in range(5)]
    inbox = Inbox(frozenset({"home", *senders}))
    notices: list[str] = []
    migration = island(inbox, notices)
    zero = parse(example("zero"))
    for sender in senders:
        inbox.documents.append((sender, migrants_document(
            "run", sender, 0, SIM.digest, [Migrant(zero, 1.0)] * 80)))  # 400 in all
    with InProcessEvaluator(SNAKEBOT, SIM) as evaluator:
        batch = BatchEvaluation(evaluator, FitnessCache(), SIM)
        _, counts = migration.step(start_state(), GP, 0, np.random.default_rng(0), batch,
                                   recall=batch.recall)
    assert counts["immigrants"] == 2 * 5  # islands.migrants from each of the 5 sources
    refused = [r for r in migration._log.records if not r["accepted"]]
    assert len(refused) == 400 - 10
    assert all("over islands.migrants" in r["reason"] for r in refused)
    assert len(notices) == 5 and all("not taken in" in n for n in notices)
    # The next generation of the same epoch takes no more from them.
    inbox.documents.append(("s0", migrants_document("run", "s0", 1, SIM.digest,
                                                    [Migrant(zero, 1.0)])))
    with InProcessEvaluator(SNAKEBOT, SIM) as evaluator:
        batch = BatchEvaluation(evaluator, FitnessCache(), SIM)
        _, counts = migration.step(start_state(), GP, 1, np.random.default_rng(0), batch,
                                   recall=batch.recall)
    assert counts["immigrants"] == 0


def test_migrants_from_an_island_outside_the_topology_are_refused_on_the_console_too():
    inbox = Inbox(frozenset({"home", "friend"}))
    ring = IslandMigration("home", "run", dataclasses.replace(ISLANDS, topology="ring"),
                           inbox, MigrationLog(None), SIM.digest, notify=(notices := []).append)
    inbox.documents.append(("stranger", migrants_document(
        "run", "stranger", 0, SIM.digest, [Migrant(parse(example("zero")), 1.0)])))
    with InProcessEvaluator(SNAKEBOT, SIM) as evaluator:
        batch = BatchEvaluation(evaluator, FitnessCache(), SIM)
        _, counts = ring.step(start_state(), GP, 0, np.random.default_rng(0), batch,
                              recall=batch.recall)
    assert counts["immigrants"] == 0
    assert notices and "stranger" in notices[0]


def test_with_migration_off_an_island_sends_nothing_and_takes_nothing_in():
    sent: list[bytes] = []
    inbox = Inbox(frozenset({"home", "friend"}))
    inbox.publish = sent.append  # type: ignore[method-assign]
    off = IslandMigration("home", "run", dataclasses.replace(ISLANDS, interval=0), inbox,
                          MigrationLog(None), SIM.digest, notify=(notices := []).append)
    inbox.documents.append(("friend", migrants_document(
        "run", "friend", 0, SIM.digest, [Migrant(parse(example("sidewinder")), 1.0)])))
    with InProcessEvaluator(SNAKEBOT, SIM) as evaluator:
        batch = BatchEvaluation(evaluator, FitnessCache(), SIM)
        for generation in range(6):
            _, counts = off.step(start_state(), GP, generation, np.random.default_rng(0),
                                 batch, recall=batch.recall)
            assert counts == {"emigrants": 0, "immigrants": 0}
    assert sent == []
    (record,) = off._log.records
    assert not record["accepted"] and "migration is off" in record["reason"]
    assert notices and "friend" in notices[0]
