"""Migration between islands: what to send, what to accept, and the record of both.

:class:`IslandMigration` is the logic; it talks to the network only through a channel with
``publish(bytes)``, ``received() -> [(sender, bytes)]`` and ``live_islands`` (the Zenoh
:class:`snakebot.master.islands.link.IslandLink`, or anything else in tests). It is called by the
evolution loop once per generation and never blocks: emigrants go out every ``interval``
generations; whatever has arrived is validated, capped, scored under this island's own
settings (never taken at its sender's word) and put in place of the worst individuals.
"""

from __future__ import annotations

import datetime
import json
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from snakebot.common.config import IslandsConfig
from snakebot.common.genotype import GenotypeLimits
from snakebot.common.gp_config import GPConfig
from snakebot.common.result import EvalResult
from snakebot.master import engine
from snakebot.master.islands.migrants import (
    Migrant,
    MigrantsError,
    genotype_hash,
    migrants_document,
    parse_migrants,
    sources,
)
from snakebot.master.selection import selection_score
from snakebot.problems import PROBLEMS, Problem

SNAKEBOT = PROBLEMS["snakebot"]
BatchEvaluate = Callable[[Sequence[str]], tuple[list[EvalResult], int, int]]


class Channel(Protocol):
    """Where migrant documents go out and come in."""

    @property
    def live_islands(self) -> frozenset[str]:
        """The islands whose tokens are live."""
        ...

    def publish(self, document: bytes) -> None:
        """Send one document to every island."""
        ...

    def received(self) -> list[tuple[str, bytes]]:
        """Documents that arrived since the last call, with their senders."""
        ...


class MigrationLog:
    """``migrations.jsonl``: one line per migrant sent or received (and why refused)."""

    def __init__(self, path: Path | None) -> None:
        self._handle = None if path is None else path.open("a", encoding="utf-8")
        self.records: list[dict[str, Any]] = []

    def write(self, **record: Any) -> None:
        """Append one record (time added)."""
        record = {"time": datetime.datetime.now(datetime.UTC).isoformat(timespec="milliseconds"),
                  **record}
        self.records.append(record)
        if self._handle is not None:
            self._handle.write(json.dumps(record) + "\n")
            self._handle.flush()

    def close(self) -> None:
        """Close the file."""
        if self._handle is not None:
            self._handle.close()


class IslandMigration:
    """One island's side of migration.

    Immigrants are never taken at their word: each is evaluated under this island's own
    settings (through the fitness cache, so a program already seen costs nothing) before it
    can be selected or logged; the fitness its sender claimed is only recorded beside the
    measured one. At most ``islands.migrants`` immigrants per sender and epoch (``interval``
    generations) are taken in, and at most ``islands.migrants`` x the number of sources in
    all; the excess is dropped with a log line, so that a flood of documents cannot stall a
    generation.

    Args:
        island: This island's name.
        run: The run id (documents of another run are refused).
        islands: Interval, number of migrants, topology, emigrant policy.
        channel: The network side.
        log: Where every migrant sent and received is recorded.
        sim_digest: Digest of this island's simulation settings (``SimConfig.digest``),
            carried by its documents for information.
        limits: Bounds of each received genotype.
        problem: What the islands evolve (its genotype codec).
        score: The selection score of an immigrant, ``(fitness, genotype, params)``
            (default: the GP's, with its bloat control).
        notify: Receives a line for the console when migrants are refused or dropped.
    """

    def __init__(self, island: str, run: str, islands: IslandsConfig, channel: Channel,
                 log: MigrationLog, sim_digest: str,
                 limits: GenotypeLimits = GenotypeLimits(), problem: Problem = SNAKEBOT,
                 score: Callable[[float | None, Any, Any], float] = selection_score,
                 notify: Callable[[str], None] = lambda line: None) -> None:
        self.island, self.run = island, run
        self._cfg, self._channel, self._log = islands, channel, log
        self._sim_digest, self._limits = sim_digest, limits
        self._problem, self._score = problem, score
        self._notify = notify
        self._epoch = -1
        self._taken: Counter[str] = Counter()  # immigrants taken this epoch, per sender

    def step(self, state: engine.SearchState[Any], gp: GPConfig, generation: int,
             rng: np.random.Generator, evaluate: BatchEvaluate,
             recall: Callable[[str], EvalResult | None], sim_digest: str | None = None
             ) -> tuple[engine.SearchState[Any], dict[str, int]]:
        """Emigrate if it is time, then take in whatever has arrived.

        Args:
            state: The state after this generation's ``tell``.
            gp: Operator parameters (elites, tournament size).
            generation: The generation just evaluated.
            rng: The island's generator (tournament emigrants only).
            evaluate: Scores genotype documents under this island's settings (cached).
            recall: The cached result of a genotype document (for emigrants' numbers).
            sim_digest: Digest of the settings this generation was evaluated under, when
                they change during a run (a curriculum's walls, the hexapod's phase).

        Returns:
            The new state and counts for the generation's log line.
        """
        if sim_digest is not None:
            self._sim_digest = sim_digest
        sent = self._emigrate(state, gp, generation, rng, recall)
        arrivals = self._arrivals(generation)
        if not arrivals:
            return state, {"emigrants": sent, "immigrants": 0}
        documents = [self._problem.serialise(m.genotype) for m, _ in arrivals]
        results, _simulated, _hits = evaluate(documents)
        newcomers = []
        for (migrant, sender), result in zip(arrivals, results, strict=True):
            fitness = result.fitness if result.ok else None
            self._log.write(event="received", **{"from": sender}, to=self.island,
                            generation=generation,
                            hash=genotype_hash(migrant.genotype, self._problem),
                            fitness=fitness, claimed_fitness=migrant.fitness, accepted=True,
                            reason="" if result.ok else f"evaluated {result.status.value}")
            newcomers.append(engine.Individual(
                genotype=migrant.genotype, fitness=fitness,
                score=self._score(fitness, migrant.genotype, gp), generation=generation))
        return engine.replace_worst(state, gp, newcomers), {"emigrants": sent,
                                                             "immigrants": len(newcomers)}

    def _emigrate(self, state: engine.SearchState[Any], gp: GPConfig, generation: int,
                  rng: np.random.Generator,
                  recall: Callable[[str], EvalResult | None]) -> int:
        if self._cfg.interval == 0 or (generation + 1) % self._cfg.interval != 0:
            return 0
        chosen = engine.emigrants(state, gp, self._cfg.migrants, self._cfg.emigrants, rng)
        if not chosen:
            return 0
        migrants = []
        for individual in chosen:
            result = recall(self._problem.serialise(individual.genotype))
            migrants.append(Migrant(
                genotype=individual.genotype, fitness=float(individual.fitness or 0.0),
                heading_deg=result.heading_deg if result else 0.0,
                displacement_m=result.displacement_m if result else 0.0))
        self._channel.publish(migrants_document(self.run, self.island, generation,
                                                self._sim_digest, migrants, self._problem))
        for migrant in migrants:
            self._log.write(event="sent", **{"from": self.island}, to="*",
                            generation=generation,
                            hash=genotype_hash(migrant.genotype, self._problem),
                            fitness=migrant.fitness, accepted=True, reason="")
        return len(migrants)

    def _refuse(self, sender: str, generation: int, hash_: str, fitness: float | None,
                reason: str) -> None:
        self._log.write(event="received", **{"from": sender}, to=self.island,
                        generation=generation, hash=hash_, fitness=None,
                        claimed_fitness=fitness, accepted=False, reason=reason)

    def _arrivals(self, generation: int) -> list[tuple[Migrant, str]]:
        """The migrants to take in now, each with its sender; the rest refused or dropped,
        with a record of why (and a console line per sender)."""
        epoch = generation // self._cfg.interval if self._cfg.interval else 0
        if epoch != self._epoch:
            self._epoch, self._taken = epoch, Counter()
        live = self._channel.live_islands
        allowed = sources(self.island, sorted(live), self._cfg.topology, self._cfg.degree,
                          self._cfg.topology_seed)
        total = self._cfg.migrants * max(1, len(allowed))
        accepted: list[tuple[Migrant, str]] = []
        refused: Counter[tuple[str, str]] = Counter()
        for sender, data in self._channel.received():
            try:
                migration = parse_migrants(data, self._limits, self._problem)
                if migration.run != self.run:
                    raise MigrantsError(f"document of run {migration.run!r}, not {self.run!r}")
                if migration.sender != sender:
                    raise MigrantsError(f"published on {sender!r}'s key but signed "
                                        f"{migration.sender!r}")
            except MigrantsError as exc:
                self._refuse(sender, generation, "", None, f"document refused: {exc}")
                refused[(sender, "document refused")] += 1
                continue
            for index, reason in migration.refused:
                self._refuse(sender, generation, f"#{index}", None,
                             f"migrant refused: {reason}")
                refused[(sender, "invalid migrants")] += 1
            for migrant in migration.migrants:
                hash_ = genotype_hash(migrant.genotype, self._problem)
                if self._cfg.interval == 0:
                    reason = f"migration is off on {self.island} (islands.interval = 0)"
                elif sender not in allowed:
                    reason = (f"{sender} is not a source of {self.island} in the "
                              f"{self._cfg.topology}")
                elif self._taken[sender] >= self._cfg.migrants:
                    reason = (f"over islands.migrants = {self._cfg.migrants} from {sender} "
                              f"this epoch")
                elif sum(self._taken.values()) >= total:
                    reason = f"over {total} immigrants this epoch"
                else:
                    self._taken[sender] += 1
                    accepted.append((migrant, sender))
                    continue
                self._refuse(sender, generation, hash_, migrant.fitness, reason)
                refused[(sender, reason.split(" from ")[0].split(" of ")[0])] += 1
        for (sender, why), count in sorted(refused.items()):
            self._notify(f"[{self.island}] generation {generation}: {count} migrant(s) from "
                         f"{sender} not taken in ({why}); see migrations.jsonl")
        return accepted
