"""The hexapod of Lewis, Fagg and Bekey: a Gray-coded GA of its leg oscillators, in stages
(one oscillator, then walking), ``[hexapod]`` and ``[ga]`` (docs/hexapod.md)."""

from __future__ import annotations

import collections
import dataclasses
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from lxml import etree

from snakebot.common import cpg
from snakebot.common.genotype import GenotypeLimits
from snakebot.common.hexapod_config import HEXAPOD_GAITS, GAConfig, HexapodConfig
from snakebot.common.result import EvalResult
from snakebot.common.settings import Settings
from snakebot.problems.base import Descriptor

if TYPE_CHECKING:
    from snakebot.analysis.views import Views
    from snakebot.common.config import Config
    from snakebot.master.engine import SearchState
    from snakebot.master.search import Search
    from snakebot.worker.side import WorkerSide

MODEL_BYTES = 32 * 1024 * 1024  # its share of a worker's 128 MB of compiled models


class HexapodProblem:
    """The hexapod (see the module docstring)."""

    name = "hexapod"
    summary = "the hexapod's Gray-coded GA of its oscillators"
    root_tag = "cpg"
    settings_section = "hexapod"
    settings_type: type[Settings] = HexapodConfig
    params_section = "ga"
    params_type: type[Any] = GAConfig
    gait_classes: tuple[str, ...] = HEXAPOD_GAITS
    has_formulas = False
    uses_model_file = False

    def settings(self, config: Config) -> HexapodConfig:
        """``[hexapod]``."""
        settings: HexapodConfig = config.section(self.settings_section)
        return settings

    def params(self, config: Config) -> GAConfig:
        """``[ga]``."""
        params: GAConfig = config.section(self.params_section)
        return params

    def resolve(self, config: Config) -> Config:
        """Nothing to read."""
        return config

    def ready(self, settings: Any) -> None:
        """Every valid ``[hexapod]`` can start a run."""

    def parse_document(self, text: str | bytes, limits: GenotypeLimits = GenotypeLimits()
                       ) -> tuple[cpg.CpgGenotype, dict[str, str]]:
        """A ``<cpg>`` document; raises ``GenotypeError``."""
        return cpg.parse_document(text, limits)

    def from_element(self, element: etree._Element,
                     limits: GenotypeLimits = GenotypeLimits()) -> cpg.CpgGenotype:
        """A ``<cpg>`` element."""
        return cpg.from_element(element, limits)

    def to_element(self, value: cpg.CpgGenotype,
                   metadata: Mapping[str, object] | None = None) -> etree._Element:
        """The ``<cpg>`` element of a genotype."""
        return cpg.to_element(value, metadata)

    def serialise(self, value: cpg.CpgGenotype, metadata: Mapping[str, object] | None = None,
                  pretty: bool = False) -> str:
        """A genotype's canonical text."""
        return cpg.serialise(value, metadata, pretty)

    def schema_text(self) -> str:
        """The ``<cpg>`` schema."""
        return cpg.schema_text()

    def size(self, value: cpg.CpgGenotype) -> int:
        """Bits (every genotype has the same number)."""
        return cpg.GENOME_BITS

    def size_text(self, value: cpg.CpgGenotype) -> str:
        """``65 bits``."""
        return f"{cpg.GENOME_BITS} bits"

    def describe(self, value: cpg.CpgGenotype, digits: int = 6) -> list[str]:
        """The decoded oscillator and coupling parameters."""
        return cpg.describe(value)

    def formulas(self, value: cpg.CpgGenotype) -> list[str]:
        """None: a CPG is no program of formulas."""
        return []

    def record(self, population: Sequence[Any], results: Sequence[EvalResult],
               best_index: int) -> dict[str, Any]:
        """Its log columns: the phase, the best's walk, the gaits, the genome's size."""
        best = results[best_index]
        gait = best.facts.get("gait") if best.ok else None
        return {
            "phase": best.facts.get("stage"),
            "best_gait": gait,
            "best_distance_in": best.facts.get("distance_in"),
            "best_turn_deg": best.facts.get("turn_deg"),
            "gaits": dict(collections.Counter(r.facts["gait"] for r in results
                                              if r.ok and "gait" in r.facts)),
            "best_nodes": cpg.GENOME_BITS,
            "mean_nodes": float(cpg.GENOME_BITS),
        }

    def search(self) -> Search:
        """The GA of ``master/ga.py``; a generation is evaluated in its phase's stage."""
        from snakebot.master import ga
        from snakebot.master.search import Search

        def init(params: GAConfig, seeds: Sequence[Any], seeding: str) -> SearchState[Any]:
            if seeds:
                raise ValueError("the hexapod's GA is not seeded")
            return ga.init(params)

        return Search(
            problem=self, init=init, ask=ga.ask, tell=ga.tell, done=ga.done,
            reached_target=ga.reached_target,
            score=lambda fitness, genotype, params: ga.score(fitness), record=self.record,
            seeded=False,
            adjust=lambda settings, state: dataclasses.replace(settings, stage=state.phase or 1),
            own_columns=("phase", "best_distance_in", "best_turn_deg", "gaits"),
            counts=_walking)

    def worker(self) -> WorkerSide:
        """``worker/hexapod`` on the compiled hexapod models."""
        from snakebot.worker.hexapod.evaluate import evaluate_cpg_xml
        from snakebot.worker.hexapod.model import HexapodModels, mjcf_text
        from snakebot.worker.side import WorkerSide

        return WorkerSide(evaluate_cpg_xml, lambda size, fetch: HexapodModels(max_bytes=size),
                          MODEL_BYTES, mjcf_text)

    def views(self) -> Views:
        """Replays and the report's footfall diagram."""
        from snakebot.analysis.best_sections import hexapod_best
        from snakebot.analysis.motion import hexapod_motion
        from snakebot.analysis.views import Views

        return Views(hexapod_motion, "fitness (|L| - T/10, inches)", False, False,
                     hexapod_best)

    def descriptors(self) -> Mapping[str, Descriptor]:
        """Each leg's duty factor, Cully et al.'s six-dimensional descriptor (2015)."""
        return DESCRIPTORS


def _duty(leg: str) -> Any:
    def measure(result: EvalResult) -> float | None:
        value = result.facts.get(f"duty_{leg}") if result.ok else None
        return float(value) if isinstance(value, (int, float)) else None
    return measure


LEG_ORDER = ("L1", "R1", "L2", "R2", "L3", "R3")  # worker/hexapod/network.py's LEG_NAMES
DESCRIPTORS: Mapping[str, Descriptor] = {
    f"duty_{leg}": Descriptor(f"duty_{leg}", 0.0, 1.0, _duty(leg),
                              f"share of the walk leg {leg}'s foot touches the ground")
    for leg in LEG_ORDER}


def _walking(columns: Mapping[str, Sequence[Any]], generation: int) -> bool:
    """Whether a generation scored walking: the oscillator phase (1) scores no walk."""
    phases = columns.get("phase")
    return not phases or phases[generation] != 1


PROBLEM = HexapodProblem()
