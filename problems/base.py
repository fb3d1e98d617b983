"""What every problem is: one typed protocol over its genotype and its settings.

A problem is one module of ``snakebot.problems`` (or of a package of your own, listed in
``SNAKEBOT_PROBLEMS``) holding one object that satisfies :class:`Problem`. It gives every
role what that role needs of it, by name: its genotype codec and config sections (every
role), its search engine (the master), its evaluator (the worker) and its views (the
analysis). The heavy sides are imported only when asked for, so a worker never loads the
analysis, and a master that evaluates over Zenoh never loads MuJoCo.

:class:`GenotypeCodec` is the codec of problems whose genotype is the Snakebot's XML
program (``<genotype>``), shared by ``snakebot`` and ``mjcf``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, Protocol

from lxml import etree

from snakebot.common import genotype
from snakebot.common.formula import formulas
from snakebot.common.genotype import GenotypeLimits
from snakebot.common.result import EvalResult
from snakebot.common.settings import Settings

if TYPE_CHECKING:  # the sides are imported only when a role asks for them
    from snakebot.analysis.views import Views
    from snakebot.common.config import Config
    from snakebot.master.search import Search
    from snakebot.worker.side import WorkerSide


@dataclasses.dataclass(frozen=True)
class Descriptor:
    """One behaviour descriptor of a problem's trials: a number read off a result, in a
    known range, that files a program in a repertoire's map (``master/map_elites.py``).

    Attributes:
        name: Its name (``[map_elites] descriptors``).
        low: The low end of its range (values below count as ``low``).
        high: The high end (values above count as ``high``).
        measure: ``result -> value``, ``None`` where the result does not give it (a failed
            trial: not filed).
        text: What it measures, for people (docs, the map's axes).
        default: Whether a repertoire uses it when ``[map_elites] descriptors`` names none.
    """

    name: str
    low: float
    high: float
    measure: Callable[[EvalResult], float | None]
    text: str
    default: bool = True


class Problem(Protocol):
    """One problem, as every role sees it.

    Attributes:
        name: Its name (``[problem] name``, the protocol's ``problem`` field).
        summary: What it evolves, in a few words (help texts).
        root_tag: The root element of its genotype documents.
        settings_section: The config section of its evaluation settings (``sim``...).
        settings_type: That section's frozen dataclass (a :class:`Settings`).
        params_section: The config section of its search engine's parameters (``gp``...).
        params_type: That section's frozen dataclass.
        gait_classes: The gait classes its results name (``best_gait``).
        has_formulas: Whether its genotype is a program of formulas (the live views and
            ``snakebot show --angles`` read them).
        uses_model_file: Whether ``[problem] model`` names a file this problem reads.
    """

    name: str
    summary: str
    root_tag: str
    settings_section: str
    settings_type: type[Settings]
    params_section: str
    params_type: type[Any]
    gait_classes: tuple[str, ...]
    has_formulas: bool
    uses_model_file: bool

    def settings(self, config: Config) -> Any:
        """Its evaluation settings in a config."""
        ...

    def params(self, config: Config) -> Any:
        """Its search engine's parameters in a config."""
        ...

    def resolve(self, config: Config) -> Config:
        """The config once loaded, with what the problem reads into it (a model's text).

        Raises:
            ConfigError: When what it reads cannot be read.
        """
        ...

    def ready(self, settings: Any) -> None:
        """Raise ``ValueError`` where the settings cannot start a run (a user's robot that
        does not compile); called once, before a run or a campaign starts."""
        ...

    def parse_document(self, text: str | bytes,
                       limits: GenotypeLimits = ...) -> tuple[Any, dict[str, str]]:
        """Untrusted text to (genotype, metadata); raises ``GenotypeError``."""
        ...

    def from_element(self, element: etree._Element, limits: GenotypeLimits = ...) -> Any:
        """An element (inside a larger document) to a genotype."""
        ...

    def to_element(self, value: Any,
                   metadata: Mapping[str, object] | None = None) -> etree._Element:
        """A genotype (and metadata) to an element."""
        ...

    def serialise(self, value: Any, metadata: Mapping[str, object] | None = None,
                  pretty: bool = False) -> str:
        """A genotype (and metadata) to its canonical text."""
        ...

    def schema_text(self) -> str:
        """Its genotype's XML Schema."""
        ...

    def size(self, value: Any) -> int:
        """A genotype's size (tree nodes, bits)."""
        ...

    def size_text(self, value: Any) -> str:
        """A genotype's size for people (``30 nodes, depth 6``; ``65 bits``)."""
        ...

    def describe(self, value: Any, digits: int = 6) -> list[str]:
        """A genotype as lines for people (``snakebot show``)."""
        ...

    def formulas(self, value: Any) -> list[str]:
        """A genotype's program as formulas (``[]`` where it has none)."""
        ...

    def search(self) -> Search:
        """The master's side: its search engine and its columns of the log."""
        ...

    def worker(self) -> WorkerSide:
        """The worker's side: its evaluator and its model cache."""
        ...

    def views(self) -> Views:
        """The analysis side: how its programs are watched and its runs drawn."""
        ...

    def descriptors(self) -> Mapping[str, Descriptor]:
        """Its behaviour descriptors, by name, the defaults of a repertoire first (empty:
        it has none, and cannot fill a repertoire)."""
        ...


class GenotypeCodec:
    """The codec of the Snakebot's XML programs (``<genotype>``: GenH and GenV, and
    optionally a range-finder chromosome), for problems that evolve them."""

    root_tag = "genotype"
    has_formulas = True

    def parse_document(self, text: str | bytes, limits: GenotypeLimits = GenotypeLimits()
                       ) -> tuple[genotype.Genotype, dict[str, str]]:
        """Untrusted text to (genotype, metadata); raises ``GenotypeError``."""
        return genotype.parse_document(text, limits)

    def from_element(self, element: etree._Element,
                     limits: GenotypeLimits = GenotypeLimits()) -> genotype.Genotype:
        """An element to a genotype."""
        return genotype.from_element(element, limits)

    def to_element(self, value: genotype.Genotype,
                   metadata: Mapping[str, object] | None = None) -> etree._Element:
        """A genotype (and metadata) to an element."""
        return genotype.to_element(value, metadata)

    def serialise(self, value: genotype.Genotype, metadata: Mapping[str, object] | None = None,
                  pretty: bool = False) -> str:
        """A genotype's canonical text."""
        return genotype.serialise(value, metadata, pretty)

    def schema_text(self) -> str:
        """The strongly typed grammar as an XML Schema."""
        return genotype.schema_text()

    def size(self, value: genotype.Genotype) -> int:
        """Expression nodes of both branches."""
        return genotype.size(value)

    def size_text(self, value: genotype.Genotype) -> str:
        """``N nodes, depth D``."""
        return f"{genotype.size(value)} nodes, depth {genotype.depth(value)}"

    def describe(self, value: genotype.Genotype, digits: int = 6) -> list[str]:
        """GenH and GenV as formulas, and the range finders where it has them."""
        gen_h, gen_v = formulas(value, digits)
        lines = [f"GenH = {gen_h}", f"GenV = {gen_v}"]
        if value.sensor is not None:
            sensor = value.sensor
            lines.append(f"LRF: orientation {sensor.orientation:g} rad, range "
                         f"{sensor.range:g} m, threshold {sensor.threshold:g} rad")
        return lines

    def formulas(self, value: genotype.Genotype) -> list[str]:
        """GenH and GenV, to 4 digits."""
        return list(formulas(value, digits=4))
