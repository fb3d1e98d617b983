"""The XML genotype: parse, validate, serialise, measure. No I/O beyond the packaged schema.

A genotype is two expression trees (``horizontal`` and ``vertical``) and an optional
range-finder chromosome. In memory it is an immutable tree of :class:`Node` values, so
genotypes compare and hash by value and ``parse(serialise(g)) == g`` holds. The XML text is
the file and wire format; :func:`parse` is the only way in and refuses hostile input
(DTDs, entities, oversized or overdeep documents, unknown tags, wrong arity, ``adf`` in the
horizontal branch, non-finite constants) with a :class:`GenotypeError` naming the problem.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Iterable, Iterator, Mapping
from importlib import resources

from lxml import etree

from snakebot.common.grammar import BRANCHES, PRIMITIVES

VERSION = "1"

# Bounds of the range-finder chromosome's alleles, which the GP draws and mutates within.
SENSOR_BOUNDS: Mapping[str, tuple[float, float]] = {
    "orientation": (-math.pi / 2, math.pi / 2),  # radians from the segment's left axis
    "range": (0.1, 2.0),                         # metres
    "threshold": (0.0, math.pi / 4),             # radians of horizontal joint angle
}
METADATA = ("fitness", "generation", "origin", "gait", "sidewinding_index")


@dataclasses.dataclass(frozen=True)
class GenotypeLimits:
    """Bounds on genotype documents, enforced before anything is compiled (``[genotype]``).

    The defaults are generous enough for bloated GP programs of thousands of nodes.

    Attributes:
        max_bytes: Largest accepted document, in bytes of UTF-8 text.
        max_nodes: Largest number of expression nodes over both branches.
        max_depth: Deepest expression tree (a lone terminal has depth 1).

    Raises:
        ValueError: When a bound is out of range (the config reports it as a config error).
    """

    max_bytes: int = 2_000_000
    max_nodes: int = 20_000
    max_depth: int = 200

    def __post_init__(self) -> None:
        if self.max_bytes <= 0:
            raise ValueError("genotype.max_bytes must be positive")
        if self.max_nodes <= 0:
            raise ValueError("genotype.max_nodes must be positive")
        # libxml2 refuses documents nested deeper than 256 elements; the genotype and the
        # branch element take two of those levels.
        if not 0 < self.max_depth <= 254:
            raise ValueError("genotype.max_depth must be in 1..254")


class GenotypeError(ValueError):
    """A genotype document or tree that is refused; the message names the problem."""


@dataclasses.dataclass(frozen=True, slots=True)
class Node:
    """One expression node: a function with children, or a terminal.

    Attributes:
        tag: The element name (``add``, ``sin``, ``time``, ``const``...).
        children: Argument subtrees, in order (empty for terminals).
        value: The constant's value (``const`` only, else ``None``).
    """

    tag: str
    children: tuple[Node, ...] = ()
    value: float | None = None


@dataclasses.dataclass(frozen=True, slots=True)
class Sensor:
    """The range-finder chromosome shared by every segment (sensing robots).

    Attributes:
        orientation: Angle of the ray to the joint's horizontal axis, radians.
        range: Longest distance the ray reads, metres.
        threshold: The finder reads only while the horizontal actuator angle exceeds this.
    """

    orientation: float
    range: float
    threshold: float


@dataclasses.dataclass(frozen=True, slots=True)
class Genotype:
    """A whole program: one expression per actuator axis, and the optional sensor.

    Attributes:
        horizontal: GenH, the desired angle of every joint's horizontal actuator (its
            pitch, in the papers' reading).
        vertical: GenV, the desired angle of every joint's vertical actuator (its yaw);
            may use ``adf`` = GenH.
        sensor: The range-finder chromosome, or ``None`` for a sensorless robot.
    """

    horizontal: Node
    vertical: Node
    sensor: Sensor | None = None

    def branch(self, name: str) -> Node:
        """The root of the branch called ``name`` (``horizontal`` or ``vertical``)."""
        if name not in BRANCHES:
            raise KeyError(name)
        return self.horizontal if name == "horizontal" else self.vertical

    def with_branch(self, name: str, tree: Node) -> Genotype:
        """A copy with the branch called ``name`` replaced by ``tree``."""
        if name not in BRANCHES:
            raise KeyError(name)
        if name == "horizontal":
            return dataclasses.replace(self, horizontal=tree)
        return dataclasses.replace(self, vertical=tree)

    @classmethod
    def of_branches(cls, trees: Iterable[Node], sensor: Sensor | None = None) -> Genotype:
        """A genotype of the trees of :data:`BRANCHES`, in that order."""
        horizontal, vertical = trees
        return cls(horizontal, vertical, sensor)

    @property
    def uses_sensor(self) -> bool:
        """Whether the program reads the range finder (closed-loop control)."""
        return self.sensor is not None and any(
            n.tag == "lrf" for b in BRANCHES for n in iter_nodes(self.branch(b)))


def const(value: float) -> Node:
    """A constant terminal."""
    return Node("const", (), float(value))


def terminal(tag: str) -> Node:
    """A terminal other than a constant (``time``, ``segment``, ``pi``, ``adf``, ``lrf``)."""
    return Node(tag)


def call(tag: str, *children: Node) -> Node:
    """A function node (``add``, ``sub``, ``mul``, ``div``, ``sin``, ``cos``)."""
    return Node(tag, tuple(children))


# ---------------------------------------------------------------------------------------
# Measures

def iter_nodes(root: Node) -> Iterator[Node]:
    """All nodes of a tree in depth-first pre-order (iterative: no recursion limit)."""
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.children))


def size(tree: Node | Genotype) -> int:
    """Number of expression nodes in a tree, or in both branches of a genotype."""
    if isinstance(tree, Genotype):
        return size(tree.horizontal) + size(tree.vertical)
    return sum(1 for _ in iter_nodes(tree))


def depth(tree: Node | Genotype) -> int:
    """Depth of a tree (a terminal alone is 1), or the deeper branch of a genotype."""
    if isinstance(tree, Genotype):
        return max(depth(tree.horizontal), depth(tree.vertical))
    deepest = 0
    stack = [(tree, 1)]
    while stack:
        node, level = stack.pop()
        deepest = max(deepest, level)
        stack.extend((child, level + 1) for child in node.children)
    return deepest


# ---------------------------------------------------------------------------------------
# Validation of in-memory trees (the same rules as the schema, for trees built in code)

def validate(genotype: Genotype, limits: GenotypeLimits = GenotypeLimits()) -> Genotype:
    """Check a genotype against the grammar and the size limits.

    Args:
        genotype: The genotype to check.
        limits: Node and depth bounds.

    Returns:
        The same genotype, for chaining.

    Raises:
        GenotypeError: Naming the first rule broken.
    """
    for branch in BRANCHES:
        for node in iter_nodes(genotype.branch(branch)):
            _check_node(node, branch, genotype.sensor is not None)
    if genotype.sensor is not None:
        _check_sensor(genotype.sensor)
    nodes = size(genotype)
    if nodes > limits.max_nodes:
        raise GenotypeError(f"genotype has {nodes} nodes, over the limit of {limits.max_nodes}")
    deepest = depth(genotype)
    if deepest > limits.max_depth:
        raise GenotypeError(f"genotype is {deepest} deep, over the limit of {limits.max_depth}")
    return genotype


def _check_node(node: Node, branch: str, has_sensor: bool) -> None:
    primitive = PRIMITIVES.get(node.tag)
    if primitive is None:
        raise GenotypeError(f"unknown tag <{node.tag}> in <{branch}>")
    if len(node.children) != primitive.arity:
        raise GenotypeError(f"<{node.tag}> takes {primitive.arity} argument(s), "
                            f"got {len(node.children)} in <{branch}>")
    if branch not in primitive.branches:
        raise GenotypeError(f"<{node.tag}/> is allowed only inside "
                            f"{' and '.join(f'<{b}>' for b in primitive.branches)}")
    if primitive.needs_sensor and not has_sensor:
        raise GenotypeError(f"<{node.tag}/> in <{branch}> needs a <sensor> chromosome")
    if node.tag == "const":
        if node.value is None or not math.isfinite(node.value):
            raise GenotypeError(f"<const> needs a finite value, got {node.value!r}")
    elif node.value is not None:
        raise GenotypeError(f"<{node.tag}> carries a value; only <const> may")


def _check_sensor(sensor: Sensor) -> None:
    for name in ("orientation", "range", "threshold"):
        value = getattr(sensor, name)
        if not isinstance(value, float) or not math.isfinite(value):
            raise GenotypeError(f"<sensor> {name} must be a finite number, got {value!r}")
    if sensor.range <= 0:
        raise GenotypeError(f"<sensor> range must be positive, got {sensor.range!r}")


# ---------------------------------------------------------------------------------------
# XML text in

@functools.cache
def _schema() -> etree.XMLSchema:
    """The packaged XML Schema, read once per process."""
    text = resources.files("snakebot.common").joinpath("genotype.xsd").read_bytes()
    return etree.XMLSchema(etree.fromstring(text, _hardened_parser()))


def schema_text() -> str:
    """The XML Schema document (the source of truth of the grammar)."""
    return resources.files("snakebot.common").joinpath("genotype.xsd").read_text(encoding="utf-8")


def _hardened_parser() -> etree.XMLParser:
    # No DTD loading, no entity resolution, no network: XXE and entity bombs get nowhere.
    return etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False,
                           dtd_validation=False, huge_tree=False, remove_comments=True,
                           remove_pis=True, collect_ids=False)


def parse_untrusted_xml(text: str | bytes, max_bytes: int,
                        error: type[ValueError]) -> etree._Element:
    """Parse untrusted XML text safely: size bound, no DTD, no entities, no network.

    Args:
        text: The document.
        max_bytes: Largest accepted document.
        error: The exception class to raise (its message names the problem).

    Returns:
        The root element.

    Raises:
        ValueError: Of class ``error``, when the text is too big, not well-formed, or
            carries a DTD or entity declarations.
    """
    data = text.encode("utf-8") if isinstance(text, str) else bytes(text)
    if len(data) > max_bytes:
        raise error(f"document is {len(data)} bytes, over the limit of {max_bytes}")
    if b"<!DOCTYPE" in data or b"<!ENTITY" in data:
        raise error("DTDs and entity declarations are not allowed")
    try:
        root = etree.fromstring(data, _hardened_parser())
    except etree.XMLSyntaxError as exc:
        raise error(f"not well-formed XML: {exc}") from None
    if root.getroottree().docinfo.doctype:  # a DTD in another encoding (UTF-16...)
        raise error("DTDs and entity declarations are not allowed")
    return root


def parse_document(text: str | bytes,
                   limits: GenotypeLimits = GenotypeLimits()) -> tuple[Genotype, dict[str, str]]:
    """Parse and validate a genotype document, keeping its metadata attributes.

    Args:
        text: The XML document.
        limits: Byte, node and depth bounds.

    Returns:
        The genotype and the metadata attributes of ``<genotype>`` (``fitness``...).

    Raises:
        GenotypeError: When the text is not a valid genotype; the message names why.
    """
    root = parse_untrusted_xml(text, limits.max_bytes, GenotypeError)
    if root.tag != "genotype":
        raise GenotypeError(f"root element is <{root.tag}>, expected <genotype>")
    if root.get("version") != VERSION:
        raise GenotypeError(f"genotype version {root.get('version')!r} is not supported "
                            f"(this is version {VERSION})")
    _check_depth(root, limits)
    schema = _schema()
    if not schema.validate(root):
        errors = list(schema.error_log)
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise GenotypeError(f"not a valid genotype: line {errors[0].line}: "
                            f"{errors[0].message}{more}")
    genotype = Genotype(
        horizontal=_tree_from_element(root[0][0]),
        vertical=_tree_from_element(root[1][0]),
        sensor=_sensor_from_element(root[2]) if len(root) > 2 else None,
    )
    metadata = {k: root.get(k) for k in METADATA if root.get(k) is not None}
    return validate(genotype, limits), metadata


def parse(text: str | bytes, limits: GenotypeLimits = GenotypeLimits()) -> Genotype:
    """Parse and validate a genotype document (see :func:`parse_document`).

    Raises:
        GenotypeError: When the text is not a valid genotype.
    """
    return parse_document(text, limits)[0]


def _check_depth(root: etree._Element, limits: GenotypeLimits) -> None:
    """Bound node count and expression depth before building any tree."""
    count = 0
    for branch in root:
        stack = [(child, 1) for child in branch]
        while stack:
            element, level = stack.pop()
            count += 1
            if count > limits.max_nodes:
                raise GenotypeError(f"genotype has more than {limits.max_nodes} nodes, "
                                    f"the limit")
            if level > limits.max_depth:
                raise GenotypeError(f"<{branch.tag}> is more than {limits.max_depth} deep, "
                                    f"the limit")
            stack.extend((child, level + 1) for child in element)


def _tree_from_element(element: etree._Element) -> Node:
    # Recursion is safe: depth was bounded by _check_depth before this runs.
    if element.tag == "const":
        return Node("const", (), float(element.get("value")))
    return Node(element.tag, tuple(_tree_from_element(child) for child in element))


def _sensor_from_element(element: etree._Element) -> Sensor:
    return Sensor(orientation=float(element.get("orientation")),
                  range=float(element.get("range")),
                  threshold=float(element.get("threshold")))


# ---------------------------------------------------------------------------------------
# XML text out

def _format_number(value: float) -> str:
    return repr(float(value))


def _element_from_tree(node: Node) -> etree._Element:
    element = etree.Element(node.tag)
    if node.tag == "const":
        element.set("value", _format_number(node.value))  # type: ignore[arg-type]
    for child in node.children:
        element.append(_element_from_tree(child))
    return element


def to_element(genotype: Genotype, metadata: Mapping[str, object] | None = None) -> etree._Element:
    """The genotype as an lxml element (for embedding in larger documents).

    Args:
        genotype: The program.
        metadata: Optional ``fitness``, ``generation``, ``origin`` attributes.

    Returns:
        A ``<genotype>`` element.
    """
    root = etree.Element("genotype", version=VERSION)
    for key, value in (metadata or {}).items():
        if key not in METADATA:
            raise GenotypeError(f"unknown metadata attribute {key!r} (known: {METADATA})")
        root.set(key, _format_number(value) if isinstance(value, float) else str(value))
    for branch in BRANCHES:
        holder = etree.SubElement(root, branch)
        holder.append(_element_from_tree(genotype.branch(branch)))
    if genotype.sensor is not None:
        etree.SubElement(root, "sensor", {
            name: _format_number(getattr(genotype.sensor, name))
            for name in ("orientation", "range", "threshold")})
    return root


def serialise(genotype: Genotype, metadata: Mapping[str, object] | None = None,
              pretty: bool = False) -> str:
    """The canonical XML text of a genotype.

    The compact form (the default) is canonical: one line, attributes in a fixed order,
    constants in shortest round-trip notation, so equal genotypes give equal text.

    Args:
        genotype: The program.
        metadata: Optional ``fitness``, ``generation``, ``origin`` attributes.
        pretty: Indent for people to read (not canonical, still parses to the same tree).

    Returns:
        The XML document as text.
    """
    root = to_element(genotype, metadata)
    if pretty:
        etree.indent(root, space="  ")
    text: str = etree.tostring(root, encoding="unicode")
    return text + ("\n" if pretty else "")


def from_element(element: etree._Element, limits: GenotypeLimits = GenotypeLimits()) -> Genotype:
    """Validate a ``<genotype>`` element taken from a larger document.

    Raises:
        GenotypeError: When the element is not a valid genotype.
    """
    return parse(etree.tostring(element), limits)
