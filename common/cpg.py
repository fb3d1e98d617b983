"""The hexapod's genotype: a 65-bit string of Gray-coded CPG parameters (Lewis, Fagg, Bekey).

Eight parameters of 8 bits each, in this order: the leg oscillator's weights ``W01`` (from
the swing neuron 0 to the elevation neuron 1) and ``W10`` (from 1 to 0) and thresholds
``T0`` and ``T1``, shared by all six legs; then the coupling weights ``A``, ``B``, ``C``,
``D`` between neighbouring legs (docs/hexapod.md). Each 8-bit field is a Gray code of a
level k = 0..255, whose value is -8 + 16 k / 256: the range [-8, 8) in steps of 1/16, with
0 exactly at k = 128 (the paper starts the coupling weights at 0). The 65th bit flips the
mapping of the swing neuron to the swing joint (forward or backward).

In memory a :class:`CpgGenotype` is an immutable tuple of bits (hashable, compared by
value); its file and wire form is XML, ``<cpg version="1" bits="0110..."/>``, validated
by ``cpg.xsd`` and the same hostile-input rules as every genotype document.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Mapping
from importlib import resources

from lxml import etree

from snakebot.common.genotype import GenotypeError, GenotypeLimits, parse_untrusted_xml

VERSION = "1"
PARAMETERS = ("W01", "W10", "T0", "T1", "A", "B", "C", "D")
OSCILLATOR = PARAMETERS[:4]
COUPLING = PARAMETERS[4:]
BITS_PER_PARAMETER = 8
LEVELS = 1 << BITS_PER_PARAMETER
GENOME_BITS = len(PARAMETERS) * BITS_PER_PARAMETER + 1
LOW, HIGH = -8.0, 8.0
ZERO_LEVEL = LEVELS // 2
METADATA = ("fitness", "generation", "origin", "gait")


@dataclasses.dataclass(frozen=True, slots=True)
class CpgGenotype:
    """65 bits: eight Gray-coded 8-bit parameters and the swing-direction bit.

    Attributes:
        bits: The bits, each 0 or 1, most significant first within each parameter.
    """

    bits: tuple[int, ...]

    def __post_init__(self) -> None:
        if len(self.bits) != GENOME_BITS or any(b not in (0, 1) for b in self.bits):
            raise GenotypeError(f"a CPG genotype is {GENOME_BITS} bits of 0 and 1")

    def field(self, name: str) -> tuple[int, ...]:
        """The 8 bits of one parameter."""
        start = PARAMETERS.index(name) * BITS_PER_PARAMETER
        return self.bits[start:start + BITS_PER_PARAMETER]

    @property
    def reverse_swing(self) -> bool:
        """The 65th bit: the swing neuron drives the swing joint backwards."""
        return bool(self.bits[-1])


def gray_encode(level: int) -> tuple[int, ...]:
    """The 8-bit Gray code of a level 0..255, most significant bit first."""
    code = level ^ (level >> 1)
    return tuple((code >> (BITS_PER_PARAMETER - 1 - i)) & 1 for i in range(BITS_PER_PARAMETER))


def gray_decode(bits: tuple[int, ...]) -> int:
    """The level 0..255 of an 8-bit Gray code."""
    level, previous = 0, 0
    for bit in bits:
        previous ^= bit
        level = (level << 1) | previous
    return level


def level_value(level: int) -> float:
    """The parameter value of a level: -8 + 16 k / 256."""
    return LOW + (HIGH - LOW) * level / LEVELS


def value_level(value: float) -> int:
    """The level nearest to a value (clipped to the range)."""
    return max(0, min(LEVELS - 1, round((value - LOW) * LEVELS / (HIGH - LOW))))


@dataclasses.dataclass(frozen=True)
class CpgParameters:
    """The decoded parameters of a genotype (see the module docstring)."""

    W01: float
    W10: float
    T0: float
    T1: float
    A: float
    B: float
    C: float
    D: float
    reverse_swing: bool

    def as_dict(self) -> dict[str, float | bool]:
        """Name -> value."""
        return dataclasses.asdict(self)


def decode(genotype: CpgGenotype) -> CpgParameters:
    """The parameter values a genotype encodes."""
    values = {name: level_value(gray_decode(genotype.field(name))) for name in PARAMETERS}
    return CpgParameters(**values, reverse_swing=genotype.reverse_swing)


def encode(values: Mapping[str, float], reverse_swing: bool = False) -> CpgGenotype:
    """The genotype whose levels are nearest to ``values`` (missing parameters: 0)."""
    bits: list[int] = []
    for name in PARAMETERS:
        bits.extend(gray_encode(value_level(float(values.get(name, 0.0)))))
    return CpgGenotype((*bits, int(reverse_swing)))


def with_zero_coupling(genotype: CpgGenotype) -> CpgGenotype:
    """The genotype with A, B, C and D at exactly 0 (the start of the walking stage)."""
    zero = gray_encode(ZERO_LEVEL)
    oscillator = genotype.bits[:len(OSCILLATOR) * BITS_PER_PARAMETER]
    return CpgGenotype(oscillator + zero * len(COUPLING) + (genotype.bits[-1],))


# ---------------------------------------------------------------------------------------
# XML

@functools.cache
def _schema() -> etree.XMLSchema:
    text = resources.files("snakebot.common").joinpath("cpg.xsd").read_bytes()
    return etree.XMLSchema(etree.fromstring(text))


def schema_text() -> str:
    """The XML Schema of CPG genotype documents."""
    return resources.files("snakebot.common").joinpath("cpg.xsd").read_text(encoding="utf-8")


def parse_document(text: str | bytes, limits: GenotypeLimits = GenotypeLimits()
                   ) -> tuple[CpgGenotype, dict[str, str]]:
    """Parse and validate a CPG genotype document, keeping its metadata attributes.

    Raises:
        GenotypeError: When the text is not a valid CPG genotype; the message names why.
    """
    root = parse_untrusted_xml(text, limits.max_bytes, GenotypeError)
    return from_element(root), {k: root.get(k) for k in METADATA if root.get(k) is not None}


def from_element(element: etree._Element,
                 limits: GenotypeLimits = GenotypeLimits()) -> CpgGenotype:
    """Validate a ``<cpg>`` element (from a document or a larger one).

    Raises:
        GenotypeError: When the element is not a valid CPG genotype.
    """
    del limits  # a CPG genotype has a fixed size
    if element.tag != "cpg":
        raise GenotypeError(f"root element is <{element.tag}>, expected <cpg>")
    if element.get("version") != VERSION:
        raise GenotypeError(f"cpg version {element.get('version')!r} is not supported "
                            f"(this is version {VERSION})")
    schema = _schema()
    if not schema.validate(element):
        errors = list(schema.error_log)
        raise GenotypeError(f"not a valid CPG genotype: {errors[0].message}")
    return CpgGenotype(tuple(int(c) for c in element.get("bits")))


def parse(text: str | bytes, limits: GenotypeLimits = GenotypeLimits()) -> CpgGenotype:
    """Parse and validate a CPG genotype document (see :func:`parse_document`)."""
    return parse_document(text, limits)[0]


def to_element(genotype: CpgGenotype,
               metadata: Mapping[str, object] | None = None) -> etree._Element:
    """The genotype as a ``<cpg>`` element."""
    root = etree.Element("cpg", version=VERSION)
    for key, value in (metadata or {}).items():
        if key not in METADATA:
            continue  # metadata of the other problem (nodes, sidewinding...) does not apply
        root.set(key, repr(float(value)) if isinstance(value, float) else str(value))
    root.set("bits", "".join(map(str, genotype.bits)))
    return root


def serialise(genotype: CpgGenotype, metadata: Mapping[str, object] | None = None,
              pretty: bool = False) -> str:
    """The canonical XML text of a genotype (one line; ``pretty`` adds a newline)."""
    text: str = etree.tostring(to_element(genotype, metadata), encoding="unicode")
    return text + (
        "\n" if pretty else "")


def describe(genotype: CpgGenotype) -> list[str]:
    """The decoded parameters, for people (``snakebot show``)."""
    params = decode(genotype)
    oscillator = ", ".join(f"{n} {getattr(params, n):+.4f}" for n in OSCILLATOR)
    coupling = ", ".join(f"{n} {getattr(params, n):+.4f}" for n in COUPLING)
    return [f"oscillator: {oscillator}", f"coupling:   {coupling}",
            f"swing:      {'backward' if params.reverse_swing else 'forward'} mapping (bit 65)"]
