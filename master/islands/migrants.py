"""Migrant documents and island topologies: pure functions, no I/O.

A migration is one XML document::

    <migrants version="1" run="RUN" from="ISLAND" generation="G" sim="DIGEST">
      <migrant fitness="123.4" heading_deg="88.1" displacement_m="3.7">
        <genotype version="1">...</genotype>
      </migrant>
      ...
    </migrants>

``sim`` is the ``sim_digest`` of the sender's simulation settings (``SimConfig.digest``),
and each migrant carries the fitness its sender measured: both for the record only, since
anyone can write them; a receiver evaluates every immigrant itself. Documents are untrusted:
:func:`parse_migrants` refuses a malformed document with a reason, and each migrant's
genotype is validated against the schema.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from lxml import etree

from snakebot.common.genotype import GenotypeError, GenotypeLimits, parse_untrusted_xml
from snakebot.problems import PROBLEMS, Problem

VERSION = "1"
SNAKEBOT = PROBLEMS["snakebot"]
MAX_MIGRANTS = 1000


class MigrantsError(ValueError):
    """A migrant document that is refused; the message says why."""


@dataclasses.dataclass(frozen=True)
class Migrant:
    """One program on the move, with what its sender measured.

    Attributes:
        genotype: The program.
        fitness: Its raw fitness on the sender.
        heading_deg: Its heading on the sender.
        displacement_m: Its displacement on the sender.
    """

    genotype: Any
    fitness: float
    heading_deg: float = 0.0
    displacement_m: float = 0.0


@dataclasses.dataclass(frozen=True)
class Migration:
    """A parsed migrant document.

    Attributes:
        run: Run id of the sender.
        sender: Island that sent it.
        generation: Sender's generation at sending.
        sim_digest: Digest of the sender's simulation settings.
        migrants: Programs whose genotypes passed validation.
        refused: ``(index, reason)`` of migrants refused inside an otherwise good document.
    """

    run: str
    sender: str
    generation: int
    sim_digest: str
    migrants: tuple[Migrant, ...]
    refused: tuple[tuple[int, str], ...] = ()


def genotype_hash(genotype: Any, problem: Problem = SNAKEBOT) -> str:
    """A short hash of a genotype's canonical text (for the migration log)."""
    return hashlib.sha256(problem.serialise(genotype).encode()).hexdigest()[:16]


def migrants_document(run: str, sender: str, generation: int, sim_digest: str,
                      migrants: Sequence[Migrant], problem: Problem = SNAKEBOT) -> bytes:
    """The XML document of one emigration."""
    root = etree.Element("migrants", version=VERSION, run=run, generation=str(generation),
                         sim=sim_digest)
    root.set("from", sender)
    root.set("problem", problem.name)
    for migrant in migrants:
        holder = etree.SubElement(root, "migrant", fitness=repr(float(migrant.fitness)),
                                  heading_deg=repr(float(migrant.heading_deg)),
                                  displacement_m=repr(float(migrant.displacement_m)))
        holder.append(problem.to_element(migrant.genotype))
    payload: bytes = etree.tostring(root, xml_declaration=False, encoding="utf-8")
    return payload


def _finite(element: etree._Element, name: str) -> float:
    try:
        value = float(element.get(name, "nan"))
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise MigrantsError(f"<migrant> {name} must be a finite number")
    return value


def parse_migrants(data: bytes, limits: GenotypeLimits = GenotypeLimits(),
                   problem: Problem = SNAKEBOT) -> Migration:
    """Read and validate a migrant document.

    Args:
        data: The document as received (untrusted).
        limits: Bounds of each genotype.
        problem: The receiving island's problem (a document of another is refused).

    Returns:
        The migration, with the migrants that passed and the reasons for those that did not.

    Raises:
        MigrantsError: When the document as a whole is unusable.
    """
    root = parse_untrusted_xml(data, limits.max_bytes * 4, MigrantsError)
    if root.tag != "migrants":
        raise MigrantsError(f"root element is <{root.tag}>, expected <migrants>")
    if root.get("version") != VERSION:
        raise MigrantsError(f"migrants version {root.get('version')!r} is not supported")
    try:
        generation = int(root.get("generation", ""))
    except ValueError:
        raise MigrantsError("<migrants> needs an integer generation") from None
    sender, run = root.get("from") or "", root.get("run") or ""
    if not sender or not run:
        raise MigrantsError("<migrants> needs run and from attributes")
    if (root.get("problem") or SNAKEBOT.name) != problem.name:
        raise MigrantsError(f"migrants of problem {root.get('problem')!r}, this island "
                            f"evolves {problem.name!r}")
    if len(root) > MAX_MIGRANTS:
        raise MigrantsError(f"more than {MAX_MIGRANTS} migrants in one document")
    accepted, refused = [], []
    for index, holder in enumerate(root):
        try:
            if holder.tag != "migrant" or len(holder) != 1:
                raise MigrantsError("expected <migrant> holding one genotype")
            accepted.append(Migrant(genotype=problem.from_element(holder[0], limits),
                                    fitness=_finite(holder, "fitness"),
                                    heading_deg=_finite(holder, "heading_deg"),
                                    displacement_m=_finite(holder, "displacement_m")))
        except (MigrantsError, GenotypeError) as exc:
            refused.append((index, str(exc)))
    return Migration(run=run, sender=sender, generation=generation,
                     sim_digest=root.get("sim") or "", migrants=tuple(accepted),
                     refused=tuple(refused))


def sources(island: str, islands: Sequence[str], topology: str, degree: int = 2,
            seed: int = 0) -> frozenset[str]:
    """The islands that ``island`` takes immigrants from, among ``islands``.

    Args:
        island: The receiving island.
        islands: Every island known to be live (``island`` included or not).
        topology: ``ring``, ``full`` or ``random``.
        degree: Sources of the ``random`` topology.
        seed: Seed of the ``random`` topology.

    Returns:
        The source islands (empty when ``island`` is alone).
    """
    names = sorted(set(islands) | {island})
    others = [n for n in names if n != island]
    if not others:
        return frozenset()
    if topology == "full":
        return frozenset(others)
    if topology == "ring":
        return frozenset({names[names.index(island) - 1]})
    if topology == "random":
        key = int.from_bytes(hashlib.sha256(island.encode()).digest()[:8], "little")
        rng = np.random.default_rng([seed, key])
        chosen = rng.choice(len(others), size=min(degree, len(others)), replace=False)
        return frozenset(others[i] for i in chosen)
    raise ValueError(f"unknown topology {topology!r}")
