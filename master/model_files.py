"""Read a user's MJCF model from disk into a bundle, on the master only.

The model file is read with its ``<include>`` files and the files its assets name (meshes,
textures, heightfields, skins), each from the model's own folder or below it (symbolic links
resolved: never outside it), each read up to its bound and never whole, and only regular
files (no device, pipe or socket). The includes are inlined in place (their ``<mujoco>``'s
children replace the ``<include>``), each file attribute is rewritten to the asset's
content-addressed name (its SHA-256 and its extension) and ``<compiler>``'s folders are
dropped, so that the text names nothing on any disk (``common/mjcf_rules.py``).

Paths resolve as MuJoCo 4 resolves them: an include relative to the main model's folder; a
mesh, heightfield or skin relative to ``meshdir``, a texture to ``texturedir`` (each, where
not given, ``assetdir``), themselves relative to the model's folder; for an asset of an
included file, the include's own folder under those is tried next.
"""

from __future__ import annotations

import copy
import hashlib
import os
import re
import stat
from pathlib import Path

from lxml import etree

from snakebot.common.mjcf_rules import (
    BUNDLED,
    FILE_ATTRIBUTES,
    FOLDER_ATTRIBUTES,
    MAX_ASSET_BYTES,
    MAX_ASSETS,
    MAX_BUNDLE_BYTES,
    MAX_MODEL_BYTES,
    ModelError,
    parse_model_xml,
)

MAX_INCLUDES = 100
MAX_INCLUDE_DEPTH = 8
MESH_FOLDER_TAGS = frozenset({"mesh", "hfield", "skin"})  # under meshdir; texture: texturedir
INCLUDED_FROM = "snakebot-included-from"  # marks an included asset while the bundle is made


def read_bounded(path: Path, limit: int, what: str) -> bytes:
    """A regular file's bytes, read up to ``limit`` and no further.

    Raises:
        ModelError: When it is missing, not a regular file, unreadable or over ``limit``.
    """
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            raise ModelError(f"{what} {path} is not a regular file")
        with open(path, "rb") as file:
            if not stat.S_ISREG(os.fstat(file.fileno()).st_mode):
                raise ModelError(f"{what} {path} is not a regular file")
            data = file.read(limit + 1)
    except OSError as exc:
        raise ModelError(f"cannot read {what} {path}: {exc.strerror or exc}") from None
    if len(data) > limit:
        raise ModelError(f"{what} {path} is over the bound of {limit:,} bytes")
    return data


def load_bundle(path: Path) -> tuple[str, dict[str, bytes]]:
    """A model file as a bundle: its MJCF text (includes inlined, file attributes naming
    assets by hash, no folders) and its assets' bytes by name.

    Args:
        path: The model's MJCF file.

    Returns:
        The text and the assets.

    Raises:
        ModelError: Naming the rule a file breaks (outside the model's folder, missing, not
            a regular file, over its bound, not MJCF, an include cycle...).
    """
    main = Path(os.path.abspath(path))
    folder = main.resolve().parent
    root = parse_model_xml(read_bounded(main, MAX_MODEL_BYTES, "the model"),
                           f"the model {path}")
    _inline_includes(root, folder, [main.resolve()], counter=[0])
    meshdir, texturedir = _folders(root)
    assets: dict[str, bytes] = {}
    names: dict[Path, str] = {}
    for element in root.iter():
        tag = element.tag
        if not isinstance(tag, str) or tag not in BUNDLED:
            continue
        base = meshdir if tag in MESH_FOLDER_TAGS else texturedir
        included_from = str(element.attrib.pop(INCLUDED_FROM, ""))
        for attribute in sorted(FILE_ATTRIBUTES[tag] & set(element.attrib)):
            source = _asset_file(folder, base, included_from, str(element.get(attribute)),
                                 f"<{tag} {attribute}>")
            if source not in names:
                data = read_bounded(source, MAX_ASSET_BYTES, f"<{tag} {attribute}>'s file")
                names[source] = _asset_name(data, source)
                assets[names[source]] = data
            element.set(attribute, names[source])
    for compiler in root.iter("compiler"):
        for attribute in FOLDER_ATTRIBUTES:
            compiler.attrib.pop(attribute, None)
    _check_totals(assets)
    return etree.tostring(root, encoding="unicode"), assets


def _inline_includes(element: etree._Element, folder: Path, chain: list[Path],
                     counter: list[int]) -> None:
    """Replace every ``<include>`` under ``element`` by its file's ``<mujoco>`` children,
    recursively (``chain``: the files being inlined, to refuse a cycle)."""
    for include in list(element.iter("include")):
        counter[0] += 1
        if counter[0] > MAX_INCLUDES:
            raise ModelError(f"the model has more than {MAX_INCLUDES} includes")
        if len(chain) > MAX_INCLUDE_DEPTH:
            raise ModelError(f"the model's includes nest deeper than {MAX_INCLUDE_DEPTH}")
        name = include.get("file")
        if not name:
            raise ModelError("an <include> without a file")
        source = _inside(folder, "", name, "<include file>")
        if source in chain:
            raise ModelError(f"<include file=\"{name}\"> includes itself (a cycle)")
        included = parse_model_xml(read_bounded(source, MAX_MODEL_BYTES, "<include>'s file"),
                                   f"the included {name}")
        _inline_includes(included, folder, [*chain, source], counter)
        for asset in included.iter(*BUNDLED):
            if INCLUDED_FROM not in asset.attrib:
                asset.set(INCLUDED_FROM, str(source.parent.relative_to(folder)))
        parent = include.getparent()
        if parent is None:
            raise ModelError("an <include> at the model's root")
        position = parent.index(include)
        parent.remove(include)
        for offset, child in enumerate(included):
            parent.insert(position + offset, copy.deepcopy(child))


def _folders(root: etree._Element) -> tuple[str, str]:
    """``meshdir`` and ``texturedir`` as MuJoCo applies them: the last ``<compiler>``'s
    that sets one wins; ``assetdir`` stands in for either one not given."""
    meshdir = texturedir = assetdir = ""
    for compiler in root.iter("compiler"):
        meshdir = compiler.get("meshdir", meshdir)
        texturedir = compiler.get("texturedir", texturedir)
        assetdir = compiler.get("assetdir", assetdir)
    return meshdir or assetdir, texturedir or assetdir


def _asset_file(folder: Path, base: str, included_from: str, name: str, what: str) -> Path:
    """An asset's file: ``base/name``, else (for an included file's asset)
    ``base/<the include's folder>/name``, the first that exists, each inside ``folder``."""
    first = _inside(folder, base, name, what)
    if first.exists() or not included_from or os.path.isabs(name):
        return first
    second = _inside(folder, os.path.join(base, included_from), name, what)
    return second if second.exists() else first


def _inside(folder: Path, base: str, name: str, what: str) -> Path:
    """``name`` (under ``base``, both relative to ``folder`` unless absolute), resolved,
    and refused unless it lies in ``folder`` or below."""
    candidate = Path(name) if os.path.isabs(name) else folder / base / name
    resolved = candidate.resolve()
    if not resolved.is_relative_to(folder):
        raise ModelError(f"{what} names {name!r}, outside the model's folder {folder}: a "
                         f"model reads files from its own folder and below only")
    return resolved


def _asset_name(data: bytes, source: Path) -> str:
    """An asset's content-addressed name: its SHA-256 and its file's extension (MuJoCo
    reads a file's type from it)."""
    extension = source.suffix.lower().lstrip(".")
    digest = hashlib.sha256(data).hexdigest()
    return f"{digest}.{extension}" if re.fullmatch(r"[a-z0-9]{1,10}", extension) else digest


def _check_totals(assets: dict[str, bytes]) -> None:
    if len(assets) > MAX_ASSETS:
        raise ModelError(f"the model names {len(assets):,} files, over the bound of "
                         f"{MAX_ASSETS:,}")
    total = sum(len(data) for data in assets.values())
    if total > MAX_BUNDLE_BYTES:
        biggest = max(assets, key=lambda name: len(assets[name]))
        raise ModelError(f"the model's files take {total:,} bytes, over the bound of "
                         f"{MAX_BUNDLE_BYTES:,} (the biggest: {biggest}, "
                         f"{len(assets[biggest]):,} bytes)")
