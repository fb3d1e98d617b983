"""Offscreen rendering of a recorded gait with MuJoCo's renderer (no display needed).

Backends, tried in order unless ``MUJOCO_GL`` is set: ``egl`` (Mesa's EGL works headless
on this kind of machine, software-rendered by llvmpipe), then ``osmesa`` (Debian's
``libosmesa6``). The backend must be chosen before OpenGL is first loaded, so each try runs
in a fresh interpreter; the frames are rendered in the first that works.
"""

from __future__ import annotations

import os
import subprocess
import sys

BACKENDS = ("egl", "osmesa")
INSTALL_HINT = ("no offscreen OpenGL backend works here. Install one: Mesa's EGL "
                "(Debian: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri) or OSMesa "
                "(apt-get install libosmesa6), then run with MUJOCO_GL=egl or MUJOCO_GL=osmesa")


class RenderingUnavailable(RuntimeError):
    """No offscreen OpenGL backend could be started; the message says what to install."""


def usable_backend() -> str:
    """The first backend that renders a frame here (``MUJOCO_GL`` if set to a backend;
    ``disable``, which the commands that do not render set for themselves and their
    children, counts as unset).

    Raises:
        RenderingUnavailable: When none does.
    """
    chosen = os.environ.get("MUJOCO_GL", "")
    candidates = [chosen] if chosen and chosen.lower() != "disable" else list(BACKENDS)
    probe = ("import mujoco; m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom "
             "size=\".1\"/></worldbody></mujoco>'); r = mujoco.Renderer(m, 8, 8); "
             "d = mujoco.MjData(m); r.update_scene(d); r.render(); r.close()")
    for backend in candidates:
        env = {**os.environ, "MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}
        proc = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True,
                              timeout=120)
        if proc.returncode == 0:
            return backend
    raise RenderingUnavailable(INSTALL_HINT)
