"""Parsing, validation, canonical serialisation and measures of genotypes."""

from __future__ import annotations

import pytest

from snakebot.common.genotype import (
    Genotype,
    GenotypeError,
    GenotypeLimits,
    Node,
    Sensor,
    call,
    const,
    depth,
    parse,
    parse_document,
    serialise,
    size,
    terminal,
    validate,
)
from tests.conftest import EXAMPLES, example


def doc(horizontal: str, vertical: str = "<adf/>", extra: str = "", attrs: str = 'version="1"') -> str:
    return f"<genotype {attrs}><horizontal>{horizontal}</horizontal><vertical>{vertical}</vertical>{extra}</genotype>"


def test_parses_a_valid_document_into_the_expected_tree():
    g = parse(doc('<add><time/><const value="1.25"/></add>', "<sin><adf/></sin>"))
    assert g.horizontal == call("add", terminal("time"), const(1.25))
    assert g.vertical == call("sin", terminal("adf"))
    assert g.sensor is None


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.xml")), ids=lambda p: p.stem)
def test_every_example_round_trips_through_canonical_text(path):
    g = parse(path.read_text())
    text = serialise(g)
    assert parse(text) == g
    assert serialise(parse(text)) == text  # canonical: a fixed point
    assert parse(serialise(g, pretty=True)) == g


def test_round_trip_keeps_constants_exactly_and_the_sensor():
    g = Genotype(call("mul", const(0.1 + 0.2), terminal("lrf")), call("cos", const(-1e-300)),
                 Sensor(orientation=0.5, range=1.5, threshold=0.25))
    back = parse(serialise(g))
    assert back == g
    assert back.horizontal.children[0].value == 0.1 + 0.2


def test_metadata_attributes_are_kept_apart_from_the_program():
    g = parse(example("sidewinder"))
    text = serialise(g, {"fitness": 289.5, "generation": 12, "origin": "island-a"})
    back, meta = parse_document(text)
    assert back == g
    assert meta == {"fitness": "289.5", "generation": "12", "origin": "island-a"}


def test_size_and_depth_count_nodes_and_levels():
    tree = call("add", call("sin", terminal("time")), const(1.0))
    assert size(tree) == 4
    assert depth(tree) == 3
    g = Genotype(tree, terminal("adf"))
    assert size(g) == 5
    assert depth(g) == 3


HOSTILE = {
    "not well-formed": ("<genotype version='1'><horizontal><time/></horizontal>", "well-formed"),
    "empty": ("", "well-formed"),
    "binary garbage": ("\x00\xff\xfe garbage", "well-formed"),
    "unknown tag": (doc("<exp><time/></exp>"), "exp"),
    "unknown terminal": (doc("<x/>"), "x"),
    "too few arguments": (doc("<add><time/></add>"), "Missing child"),
    "too many arguments": (doc("<sin><time/><time/></sin>"), "not expected"),
    "adf in horizontal": (doc("<adf/>"), "adf"),
    "adf deep in horizontal": (doc("<add><time/><sin><adf/></sin></add>"), "adf"),
    "NaN constant": (doc('<const value="NaN"/>'), "NaN"),
    "infinite constant": (doc('<const value="INF"/>'), "INF"),
    "overflowing constant": (doc('<const value="1e400"/>'), "1e400"),
    "constant without value": (doc("<const/>"), "value"),
    "constant not a number": (doc('<const value="one"/>'), "one"),
    "text inside an expression": (doc("<sin>time</sin>"), "Character content"),
    "missing vertical": ("<genotype version='1'><horizontal><time/></horizontal></genotype>", "vertical"),
    "wrong root": ("<program version='1'/>", "root element"),
    "unsupported version": (doc("<time/>", attrs='version="2"'), "version"),
    "missing version": (doc("<time/>", attrs=""), "version"),
    "lrf without sensor": (doc("<lrf/>"), "sensor"),
    "non-positive sensor range": (doc("<lrf/>", extra='<sensor orientation="0" range="0" threshold="0"/>'), "range"),
    "namespaced element": (doc('<x:add xmlns:x="urn:x"><time/><time/></x:add>'), "add"),
    "unknown attribute": (doc('<time unit="s"/>'), "unit"),
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_hostile_and_malformed_documents_are_refused_with_a_clear_message(name):
    text, expected = HOSTILE[name]
    with pytest.raises(GenotypeError) as info:
        parse(text)
    assert expected.lower() in str(info.value).lower()


XXE = """<?xml version="1.0"?>
<!DOCTYPE genotype [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>
<genotype version="1"><horizontal><const value="&xxe;"/></horizontal><vertical><adf/></vertical></genotype>"""

BILLION_LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
 <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
 <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
 <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
<genotype version="1"><horizontal><const value="&lol9;"/></horizontal><vertical><adf/></vertical></genotype>"""


@pytest.mark.parametrize("payload", [XXE, BILLION_LAUGHS], ids=["xxe", "billion-laughs"])
@pytest.mark.parametrize("encoding", ["utf-8", "utf-16"])
def test_dtds_and_entities_are_refused_without_expansion_or_file_access(payload, encoding):
    data = payload.replace('<?xml version="1.0"?>', f'<?xml version="1.0" encoding="{encoding}"?>')
    with pytest.raises(GenotypeError) as info:
        parse(data.encode(encoding))
    message = str(info.value)
    assert "DTD" in message or "entit" in message.lower()
    assert "root:" not in message  # nothing of /etc/passwd leaked into the message


def _chain(levels: int) -> str:
    return "<sin>" * (levels - 1) + "<time/>" + "</sin>" * (levels - 1)


def test_documents_over_the_depth_limit_are_refused():
    limits = GenotypeLimits(max_depth=20)
    parse(doc(_chain(20)), limits)
    with pytest.raises(GenotypeError, match="deep"):
        parse(doc(_chain(21)), limits)


def test_documents_deeper_than_the_xml_parser_allows_are_refused_cleanly():
    with pytest.raises(GenotypeError):
        parse(doc(_chain(5000)))


def test_documents_over_the_node_limit_are_refused():
    limits = GenotypeLimits(max_nodes=101)
    wide = "<add>" * 50 + "<time/>" + "<time/></add>" * 50  # 101 nodes
    parse(doc(wide, '<const value="1"/>'), GenotypeLimits(max_nodes=102))
    with pytest.raises(GenotypeError, match="nodes"):
        parse(doc(wide, '<const value="1"/>'), limits)


def test_documents_over_the_byte_limit_are_refused():
    text = doc('<const value="1"/>') + " " * 1000
    with pytest.raises(GenotypeError, match="bytes"):
        parse(text, GenotypeLimits(max_bytes=500))


def test_default_limits_accept_a_bloated_program_of_thousands_of_nodes():
    balanced = "<time/>"
    for _ in range(12):  # 2^13 - 1 = 8191 nodes, depth 13
        balanced = f"<add>{balanced}{balanced}</add>"
    g = parse(doc(balanced))
    assert size(g.horizontal) == 8191


def test_validate_refuses_trees_built_wrongly_in_code():
    with pytest.raises(GenotypeError, match="adf"):
        validate(Genotype(terminal("adf"), terminal("time")))
    with pytest.raises(GenotypeError, match="argument"):
        validate(Genotype(Node("add", (terminal("time"),)), terminal("time")))
    with pytest.raises(GenotypeError, match="finite"):
        validate(Genotype(const(float("nan")), terminal("time")))
    with pytest.raises(GenotypeError, match="unknown tag"):
        validate(Genotype(Node("exp", (terminal("time"),)), terminal("time")))


def test_comments_are_ignored():
    g = parse(doc("<!-- a note --><time/>"))
    assert g.horizontal == terminal("time")


def test_every_gait_class_a_program_problem_names_is_a_valid_metadata_value():
    from snakebot.problems import PROBLEMS

    for problem in PROBLEMS.values():
        if problem.root_tag != "genotype":
            continue
        for gait in problem.gait_classes:
            document = (f"<genotype version='1' gait='{gait}'><horizontal><time/></horizontal>"
                        f"<vertical><const value='1'/></vertical></genotype>")
            assert parse_document(document)[1]["gait"] == gait, (problem.name, gait)
