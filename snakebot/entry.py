"""The ``snakebot`` entry point: the command line, guarded against a broken ``MUJOCO_GL``.

MuJoCo binds its OpenGL backend when it is imported; with ``MUJOCO_GL`` naming a backend
whose library is missing, or no backend at all, the import itself fails. Only ``snakebot
replay`` renders, so every other command runs with ``MUJOCO_GL=disable`` (its child
processes too: the workers and router of a local cluster): MuJoCo then binds no backend at
all, which also spares every process GLFW's library search at import (it starts a Python
subprocess: about 0.1 s of each worker's start-up). For ``replay`` an unknown value is
refused as such, a ``disable`` inherited from another command counts as unset, and a
backend that will not load gets a message saying what to install.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence

EXIT_BAD_INPUT = 2
EXIT_NO_BACKEND = 3
RENDERING_COMMANDS = frozenset({"replay"})
BACKENDS = ("egl", "osmesa", "glfw")  # MuJoCo's values of MUJOCO_GL on Linux
NO_BACKEND = "disable"  # MuJoCo's value for no OpenGL at all


def snakebot_command(*args: str) -> list[str]:
    """The command line that runs ``snakebot ARGS`` with this interpreter (the CLI's own
    children: ``replay`` renders in one)."""
    return [sys.executable, "-m", "snakebot", *args]


def command_named(argv: Sequence[str]) -> str:
    """The subcommand named on the command line ("" when none is)."""
    return next((word for word in argv if not word.startswith("-")), "")


def main(argv: Sequence[str] | None = None) -> int:
    """Import and run the command line."""
    words = list(sys.argv[1:] if argv is None else argv)
    renders = command_named(words) in RENDERING_COMMANDS
    if not renders:
        os.environ["MUJOCO_GL"] = NO_BACKEND  # nothing here renders: no backend to bind
    elif os.environ.get("MUJOCO_GL", "").lower() == NO_BACKEND:
        del os.environ["MUJOCO_GL"]  # inherited from a command that does not render
    backend = os.environ.get("MUJOCO_GL") if renders else None
    if backend is not None and backend.lower() not in BACKENDS:
        print(f"snakebot: invalid value MUJOCO_GL={backend!r} (MuJoCo knows "
              f"{', '.join(BACKENDS)}; or unset it and 'snakebot replay' finds a backend "
              f"by itself)", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        from snakebot.cli import main as cli_main

        if backend:  # a rendering command with its backend chosen
            import mujoco  # noqa: F401  (it binds the backend now: a failure is explained)
    except (ImportError, AttributeError, RuntimeError, OSError) as exc:
        if not backend:
            raise
        from snakebot.analysis.render import INSTALL_HINT

        print(f"snakebot: MuJoCo cannot load the OpenGL backend MUJOCO_GL={backend} "
              f"({type(exc).__name__}: {exc}): {INSTALL_HINT}; or unset MUJOCO_GL (only "
              f"'snakebot replay' renders, and it finds a backend by itself)", file=sys.stderr)
        return EXIT_NO_BACKEND
    return cli_main(words)
