"""A user's model folder as researchers have them, written by the tests: a main MJCF file
with includes, ``<compiler>`` folders, and real asset files (a binary STL mesh, PNG
textures, a PNG heightfield), for the bundle tests."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path


def stl_tetrahedron(scale: float = 0.05) -> bytes:
    """A binary STL of a tetrahedron (4 triangles)."""
    a, b, c, d = (0, 0, 0), (scale, 0, 0), (0, scale, 0), (0, 0, scale)
    faces = [(a, c, b), (a, b, d), (a, d, c), (b, c, d)]
    body = b"".join(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v) for v in f)
                    + b"\0\0" for f in faces)
    return b"snakebot test mesh".ljust(80, b"\0") + struct.pack("<I", len(faces)) + body


def png(width: int, height: int, shade: int = 128) -> bytes:
    """A grey 8-bit RGB PNG."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    rows = b"".join(b"\0" + bytes([shade, shade // 2, 255 - shade]) * width
                    for _ in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows))
            + chunk(b"IEND", b""))


MAIN = """<mujoco model="folder robot">
  <compiler angle="radian" meshdir="meshes" texturedir="textures"/>
  <include file="parts/assets.xml"/>
  <asset>
    <hfield name="ground" file="ground.png" size="5 5 0.1 0.1"/>
  </asset>
  <worldbody>
    <light dir="0 0 -1" pos="0 0 3"/>
    <geom type="hfield" hfield="ground"/>
    <body name="torso" pos="0 0 0.2">
      <freejoint/>
      <geom type="box" size="0.1 0.05 0.02" material="skin"/>
      <include file="parts/legs.xml"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="hip" ctrlrange="-1 1" gear="0.5"/>
    <position joint="knee" kp="2" ctrlrange="-0.5 0.5"/>
  </actuator>
</mujoco>
"""

ASSETS = """<mujoco>
  <asset>
    <mesh name="foot" file="foot.stl"/>
    <texture name="grain" type="2d" file="grain.png"/>
    <texture name="box" type="cube" fileright="side.png" fileleft="side.png"
             fileup="side.png" filedown="side.png" filefront="side.png" fileback="side.png"/>
    <material name="skin" texture="grain"/>
  </asset>
</mujoco>
"""

LEGS = """<mujoco>
  <body name="leg" pos="0.1 0 0">
    <joint name="hip" axis="0 1 0" range="-1 1"/>
    <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.01"/>
    <body name="shin" pos="0 0 -0.1">
      <joint name="knee" axis="0 1 0" range="-1 1"/>
      <geom type="mesh" mesh="foot"/>
    </body>
  </body>
</mujoco>
"""


def model_folder(root: Path) -> Path:
    """Write the model folder under ``root``; the main file's path."""
    (root / "parts").mkdir(parents=True)
    (root / "meshes").mkdir()
    (root / "textures").mkdir()
    (root / "robot.xml").write_text(MAIN)
    (root / "parts" / "assets.xml").write_text(ASSETS)
    (root / "parts" / "legs.xml").write_text(LEGS)
    (root / "meshes" / "foot.stl").write_bytes(stl_tetrahedron())
    (root / "meshes" / "ground.png").write_bytes(png(16, 16, 90))  # a heightfield: meshdir
    (root / "textures" / "grain.png").write_bytes(png(8, 8, 200))
    (root / "textures" / "side.png").write_bytes(png(4, 4, 40))
    return root / "robot.xml"


def installed_model(package: str, relative: str) -> Path:
    """A model file shipped by an installed package (gymnasium's and dm_control's robots,
    the test extras), found without importing the package; the test is skipped, with the
    reason, where the package is not installed."""
    import importlib.util

    import pytest

    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        pytest.skip(f"{package} is not installed (pip install -e '.[test]')")
    return Path(next(iter(spec.submodule_search_locations))) / relative


GYMNASIUM = ("ant", "half_cheetah", "hopper", "walker2d", "swimmer", "humanoid")
DM_CONTROL = ("cheetah", "walker", "quadruped", "dog")  # dog: meshes, skin and includes
