"""Reading a user's model from its folder into a bundle: includes inlined, every file its
assets name read from the folder and below only, by hash, bounded, and nothing outside."""

from __future__ import annotations

import os
from pathlib import Path

import mujoco
import pytest

from snakebot.common.mjcf_model import compile_bundle
from snakebot.common.mjcf_rules import ASSET_NAME, MAX_MODEL_BYTES, ModelError, check_model_text
from snakebot.master.model_files import load_bundle
from tests.model_folders import model_folder


def test_a_folder_model_bundles_to_the_model_mujoco_compiles_from_its_path(tmp_path):
    path = model_folder(tmp_path / "robot")
    text, assets = load_bundle(path)
    reference = mujoco.MjModel.from_xml_path(str(path))
    model = compile_bundle(text, assets)
    for count in ("nbody", "nu", "nmesh", "nmeshvert", "ntex", "ntexdata", "nhfield",
                  "nhfielddata"):
        assert getattr(model, count) == getattr(reference, count), count
    assert model.mesh_vert.tobytes() == reference.mesh_vert.tobytes()
    assert len(assets) == 4 and all(ASSET_NAME.fullmatch(name) for name in assets)
    assert "<include" not in text and "meshdir" not in text and "texturedir" not in text
    assert "foot.stl" not in text and "grain.png" not in text
    check_model_text(text, assets)  # a worker's rules pass


def test_a_shared_file_is_one_asset_and_its_name_is_its_hash(tmp_path):
    text, assets = load_bundle(model_folder(tmp_path / "robot"))
    side = (tmp_path / "robot" / "textures" / "side.png").read_bytes()
    names = [n for n, data in assets.items() if data == side]
    assert len(names) == 1 and text.count(names[0]) == 6  # the cube's six faces


def test_an_include_or_asset_outside_the_models_folder_is_refused(tmp_path):
    path = model_folder(tmp_path / "robot")
    (tmp_path / "secret.xml").write_text("<mujoco/>")
    path.write_text(path.read_text().replace("parts/assets.xml", "../secret.xml"))
    with pytest.raises(ModelError, match="outside the model's folder"):
        load_bundle(path)
    path = model_folder(tmp_path / "two")
    assets = tmp_path / "two" / "parts" / "assets.xml"
    assets.write_text(assets.read_text().replace('file="foot.stl"', 'file="/etc/hostname"'))
    with pytest.raises(ModelError, match="'/etc/hostname', outside the model's folder"):
        load_bundle(path)


def test_a_symbolic_link_out_of_the_folder_is_refused(tmp_path):
    path = model_folder(tmp_path / "robot")
    mesh = tmp_path / "robot" / "meshes" / "foot.stl"
    outside = tmp_path / "elsewhere.stl"
    outside.write_bytes(mesh.read_bytes())
    mesh.unlink()
    mesh.symlink_to(outside)
    with pytest.raises(ModelError, match="outside the model's folder"):
        load_bundle(path)


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_a_device_as_the_model_is_refused_without_reading_it(device):
    with pytest.raises(ModelError, match="not a regular file"):
        load_bundle(Path(device))


def test_a_huge_model_file_is_refused_after_its_bound_not_read_whole(tmp_path):
    huge = tmp_path / "huge.xml"
    with open(huge, "wb") as file:  # 20 GB, sparse: reading it whole would not end well
        file.truncate(20 * 1024**3)
    with pytest.raises(ModelError, match=f"over the bound of {MAX_MODEL_BYTES:,} bytes"):
        load_bundle(huge)


def test_an_include_cycle_a_missing_file_and_a_fifo_are_refused(tmp_path):
    loop = tmp_path / "loop.xml"
    loop.write_text("<mujoco><include file='loop.xml'/></mujoco>")
    with pytest.raises(ModelError, match="includes itself"):
        load_bundle(loop)
    path = model_folder(tmp_path / "robot")
    (tmp_path / "robot" / "meshes" / "foot.stl").unlink()
    with pytest.raises(ModelError, match=r"cannot read <mesh file>'s file .*foot\.stl"):
        load_bundle(path)
    os.mkfifo(tmp_path / "robot" / "meshes" / "foot.stl")
    with pytest.raises(ModelError, match="not a regular file"):
        load_bundle(path)  # a pipe would block a reader for ever
