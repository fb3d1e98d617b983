"""What a user's MJCF model may hold, checked from its text alone (no compiling, no I/O).

A model reaches a worker as a **bundle**: its MJCF text, with every ``<include>`` already
inlined by the master, and the files that text names (meshes, textures, heightfields,
skins) as content-addressed assets: each file attribute names an asset by its SHA-256 and
its extension (``<mesh file="3f2a...e9.stl"/>``), and the bytes travel beside the text. MuJoCo
then compiles from the text and the assets only (``MjModel.from_xml_string(text, assets)``)
and opens no file.

Which attributes name files is an explicit allow-list, read from MuJoCo's MJCF schema
(``src/xml/xml_native_reader.cc``): :data:`FILE_ATTRIBUTES` and the folders of
``<compiler>`` (:data:`FOLDER_ATTRIBUTES`). The rules, checked on the master and again on
every worker:

- at most :data:`MAX_MODEL_BYTES` of plain XML (no DTD, no entities), rooted at ``<mujoco>``;
- no element that reads code or other models, or generates bodies its text does not bound
  (:data:`REFUSED_ELEMENTS`); no ``<include>`` left in the text (the master inlines them);
- every file attribute of :data:`FILE_ATTRIBUTES` names an asset of the bundle
  (:data:`ASSET_NAME`), and no other attribute whose name starts with ``file``; no folder
  attribute of ``<compiler>`` (the bundle has no folders);
- at most :data:`MAX_BODIES` bodies, no heightfield or texture grid over
  :data:`MAX_GRID_CELLS`.

The rules that need MuJoCo (what it compiles to, its size) are ``common/mjcf_model.py``'s.
"""

from __future__ import annotations

import re
import types
from collections.abc import Collection, Mapping

from lxml import etree

MAX_MODEL_BYTES = 256_000  # the MJCF text, includes inlined (it travels in every request)
MAX_BODIES = 100
MAX_GRID_CELLS = 1_000_000  # a heightfield's nrow x ncol, a texture's width x height
MAX_ASSETS = 1_000  # files in a bundle
MAX_ASSET_BYTES = 32 * 1024 * 1024  # one file
MAX_BUNDLE_BYTES = 64 * 1024 * 1024  # every file of a bundle together
# Elements that read code or other models, and generators whose output the text does not
# bound (a <replicate count="100000">, a <composite> or <flexcomp> of any size).
REFUSED_ELEMENTS: Mapping[str, str] = types.MappingProxyType({
    "plugin": "loads a plugin", "extension": "loads a plugin", "instance": "loads a plugin",
    "replicate": "generates bodies", "composite": "generates bodies",
    "flexcomp": "generates bodies", "model": "attaches another model file",
    "attach": "attaches another model file",
})
# Every attribute of MuJoCo's schema that names a file, by element (the schema's <include>,
# <asset> children and <flexcomp>); the master reads the BUNDLED ones into the bundle.
FILE_ATTRIBUTES: Mapping[str, frozenset[str]] = types.MappingProxyType({
    "include": frozenset({"file"}),
    "mesh": frozenset({"file"}),
    "hfield": frozenset({"file"}),
    "skin": frozenset({"file"}),
    "texture": frozenset({"file", "fileright", "fileleft", "fileup", "filedown", "filefront",
                          "fileback"}),
    "model": frozenset({"file"}),
    "flexcomp": frozenset({"file"}),
})
BUNDLED = frozenset({"mesh", "hfield", "skin", "texture"})
FOLDER_ATTRIBUTES = frozenset({"meshdir", "texturedir", "assetdir"})  # of <compiler>
ASSET_NAME = re.compile(r"[0-9a-f]{64}(\.[a-z0-9]{1,10})?")
GRIDS = {"hfield": ("nrow", "ncol"), "texture": ("width", "height")}


class ModelError(ValueError):
    """A user's MJCF model that cannot be evolved; the message says why."""


def parse_model_xml(text: str | bytes, what: str = "the model") -> etree._Element:
    """The XML root of MJCF text, parsed with no DTD, entities or network.

    Raises:
        ModelError: When it is not well-formed, declares a DTD or entities, or is not
            rooted at ``<mujoco>``.
    """
    data = text.encode("utf-8") if isinstance(text, str) else text
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False,
                             huge_tree=False, remove_comments=True)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        raise ModelError(f"{what} is not well-formed XML: {exc}") from None
    if root.getroottree().docinfo.internalDTD is not None or b"<!ENTITY" in data:
        raise ModelError(f"{what} declares a DTD or entities, which are refused")
    if root.tag != "mujoco":
        raise ModelError(f"{what}'s root is <{root.tag}>, not <mujoco>")
    return root


def check_model_text(text: str, assets: Collection[str] | None = None) -> etree._Element:
    """The model's XML root, once its text passes the rules of the module docstring.

    Args:
        text: The bundle's MJCF text.
        assets: The bundle's asset names, where known (the master's); ``None`` checks only
            that each file attribute names an asset by hash (a worker, which looks the
            names up when it compiles).

    Raises:
        ModelError: Naming the rule it breaks.
    """
    if not text.strip():
        raise ModelError("no model: give one with --problem mjcf --set problem.model=FILE.xml")
    size = len(text.encode("utf-8"))
    if size > MAX_MODEL_BYTES:
        raise ModelError(f"the model is {size:,} bytes, over the bound of {MAX_MODEL_BYTES:,}")
    root = parse_model_xml(text)
    bodies = 0
    for element in root.iter():
        if not isinstance(element.tag, str):
            continue
        _check_element(element, assets)
        bodies += element.tag == "body"
    if bodies > MAX_BODIES:
        raise ModelError(f"the model has {bodies} bodies, over the bound of {MAX_BODIES}")
    return root


def _check_element(element: etree._Element, assets: Collection[str] | None) -> None:
    """One element against the rules (see :func:`check_model_text`)."""
    tag = str(element.tag)
    if tag == "include":
        raise ModelError("the model has an <include> left in it: a worker reads no file "
                         "(load the model with --set problem.model=FILE.xml: the master "
                         "inlines its includes)")
    if tag in REFUSED_ELEMENTS:
        raise ModelError(f"the model has a <{tag}>, which {REFUSED_ELEMENTS[tag]}: refused "
                         f"(docs/mjcf.md)")
    named = FILE_ATTRIBUTES.get(tag, frozenset())
    for name, value in element.attrib.items():
        if tag == "compiler" and name in FOLDER_ATTRIBUTES:
            raise ModelError(f"<compiler {name}=...> names a folder: a bundle has none (load "
                             f"the model from its file: the master bundles what it names)")
        if name in named:
            _check_asset_name(tag, name, str(value), assets)
        elif name.startswith("file"):
            raise ModelError(f"<{tag} {name}=...> is not a file attribute of MuJoCo's schema "
                             f"that this project bundles: refused")
    if tag in GRIDS:
        _check_grid(element, *GRIDS[tag])


def _check_asset_name(tag: str, attribute: str, value: str,
                      assets: Collection[str] | None) -> None:
    """A file attribute must name one of the bundle's assets, by hash."""
    if not ASSET_NAME.fullmatch(value):
        raise ModelError(f"<{tag} {attribute}=\"{value[:80]}\"> names a file: a worker opens "
                         f"no file (load the model with --set problem.model=FILE.xml: the "
                         f"master bundles the files it names)")
    if assets is not None and value not in assets:
        raise ModelError(f"<{tag} {attribute}=\"{value}\"> names an asset the bundle does "
                         f"not hold")


def _check_grid(element: etree._Element, rows: str, columns: str) -> None:
    """Refuse a heightfield or texture whose grid would take more memory than its text."""
    try:
        cells = int(element.get(rows, "0")) * int(element.get(columns, "0"))
    except ValueError:
        return  # not a number: MuJoCo's compiler says so
    if cells > MAX_GRID_CELLS:
        raise ModelError(f"<{element.tag}> of {cells:,} cells is over the bound of "
                         f"{MAX_GRID_CELLS:,}")


def named_assets(root: etree._Element) -> frozenset[str]:
    """The asset names a checked model's file attributes give."""
    return frozenset(str(value) for element in root.iter() if isinstance(element.tag, str)
                     for name, value in element.attrib.items()
                     if name in FILE_ATTRIBUTES.get(str(element.tag), frozenset()))
