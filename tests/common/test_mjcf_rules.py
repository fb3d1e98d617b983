"""The allow-list of file attributes from MuJoCo's schema: every one of them is either
bundled by the master (rewritten to an asset named by its hash) or refused, and a worker
refuses any of them that names a path."""

from __future__ import annotations

import pytest

from snakebot.common.mjcf_rules import (
    BUNDLED,
    FILE_ATTRIBUTES,
    FOLDER_ATTRIBUTES,
    ModelError,
    check_model_text,
)
from snakebot.master.model_files import load_bundle
from tests.model_folders import png, stl_tetrahedron

HASHED = "a" * 64 + ".png"
EVERY_FILE_ATTRIBUTE = sorted((tag, name) for tag, names in FILE_ATTRIBUTES.items()
                              for name in names)
# Where each element sits in a model, and the rest of what it needs to compile.
PLACES = {"mesh": "<asset><mesh name='m' {attr}/></asset>",
          "hfield": "<asset><hfield name='h' size='1 1 1 1' {attr}/></asset>",
          "skin": "<asset><skin {attr}/></asset>",
          "texture": "<asset><texture name='t' type='cube' {attr}/></asset>",
          "model": "<asset><model name='x' {attr}/></asset>",
          "flexcomp": "<worldbody><flexcomp name='f' type='mesh' {attr}/></worldbody>",
          "include": "<include {attr}/>"}


def test_the_allow_list_names_every_element_of_the_schema_with_a_file_attribute():
    assert set(PLACES) == set(FILE_ATTRIBUTES)
    assert FILE_ATTRIBUTES["texture"] == {"file", "fileright", "fileleft", "fileup",
                                          "filedown", "filefront", "fileback"}
    assert {"meshdir", "texturedir", "assetdir"} == FOLDER_ATTRIBUTES


@pytest.mark.parametrize(("tag", "attribute"), EVERY_FILE_ATTRIBUTE)
def test_a_worker_refuses_every_file_attribute_that_names_a_path(tag, attribute):
    text = "<mujoco>" + PLACES[tag].format(attr=f"{attribute}='/etc/passwd'") + "</mujoco>"
    with pytest.raises(ModelError, match=r"names a file|<include>|refused"):
        check_model_text(text)


@pytest.mark.parametrize(("tag", "attribute"), EVERY_FILE_ATTRIBUTE)
def test_the_master_bundles_or_refuses_every_file_attribute(tag, attribute, tmp_path):
    (tmp_path / "asset.bin").write_bytes(stl_tetrahedron() if tag == "mesh" else png(4, 4))
    (tmp_path / "part.xml").write_text("<mujoco/>")
    name = "part.xml" if tag == "include" else "asset.bin"
    (tmp_path / "model.xml").write_text(
        "<mujoco>" + PLACES[tag].format(attr=f"{attribute}='{name}'") + "</mujoco>")
    if tag in BUNDLED:
        text, assets = load_bundle(tmp_path / "model.xml")
        assert list(assets.values()) == [(tmp_path / "asset.bin").read_bytes()]
        assert f"{attribute}=\"{next(iter(assets))}\"" in text
        check_model_text(text, assets)
    elif tag == "include":
        text, assets = load_bundle(tmp_path / "model.xml")
        assert "include" not in text and not assets
    else:
        with pytest.raises(ModelError, match=f"<{tag}>.*refused"):
            check_model_text(load_bundle(tmp_path / "model.xml")[0])


@pytest.mark.parametrize("attribute", sorted(FOLDER_ATTRIBUTES))
def test_compilers_folders_are_dropped_by_the_master_and_refused_on_a_worker(attribute,
                                                                            tmp_path):
    text = f"<mujoco><compiler {attribute}='/etc'/></mujoco>"
    with pytest.raises(ModelError, match="names a folder"):
        check_model_text(text)
    (tmp_path / "model.xml").write_text(text)
    assert attribute not in load_bundle(tmp_path / "model.xml")[0]


def test_attributes_that_only_end_in_dir_or_file_are_no_files():
    check_model_text("<mujoco><worldbody><light dir='0 0 -1'/></worldbody></mujoco>")
    with pytest.raises(ModelError, match="not a file attribute"):
        check_model_text("<mujoco><asset><texture name='t' filemiddle='x'/></asset></mujoco>")


def test_a_hashed_name_passes_and_the_master_checks_it_is_in_the_bundle():
    text = f"<mujoco><asset><texture name='t' type='2d' file='{HASHED}'/></asset></mujoco>"
    check_model_text(text)  # a worker looks the name up when it compiles
    check_model_text(text, {HASHED})
    with pytest.raises(ModelError, match="an asset the bundle does not hold"):
        check_model_text(text, set())
