"""The software a run was computed with, and whether a resumed run would compute the same.

A run's trials are only reproducible on the same simulator: MuJoCo's releases change the
simulated trials (4.1.0 scores a committed program 148.44 where 4.0.1 gives 148.80), and
numpy's generators promise the same stream only within a release line. So a run records
:func:`software_versions` in its checkpoint and summary, and a resume compares them.
"""

from __future__ import annotations

import platform
from collections.abc import Mapping
from importlib import metadata

#: The packages whose version decides a run's numbers (a change breaks reproduction).
DECIDING = ("mujoco", "numpy")
#: Recorded for the reader, not compared.
RECORDED = ("eclipse-zenoh", "lxml", "snakebot")
NOT_INSTALLED = "not installed"


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return NOT_INSTALLED


def software_versions() -> dict[str, str]:
    """The versions of Python and of the packages that compute or carry a run.

    Returns:
        ``{"python": "3.11.7", "mujoco": "4.0.1", "numpy": ..., ...}``; a package that is
        not installed reads ``"not installed"``.
    """
    return {"python": platform.python_version(),
            **{package: _version(package) for package in (*DECIDING, *RECORDED)}}


def deciding_changes(recorded: Mapping[str, str], current: Mapping[str, str]) -> list[str]:
    """The packages deciding a run's numbers whose version differs from the recorded one.

    A package the record does not name (a run from before versions were kept) is not a
    change: nothing is known to compare.

    Args:
        recorded: The versions a run recorded (:func:`software_versions` then).
        current: The versions now.

    Returns:
        One ``"mujoco 4.0.1 -> 4.1.0"`` line per changed package, in :data:`DECIDING`'s
        order; empty when the run would compute the same.
    """
    now = {package: current.get(package, NOT_INSTALLED) for package in DECIDING}
    return [f"{package} {recorded[package]} -> {now[package]}" for package in DECIDING
            if package in recorded and recorded[package] != now[package]]


def simulator() -> str:
    """What decides this process's trials, as a worker announces it in its replies
    (``"mujoco 4.0.1, numpy 2.4.6"``: the physics, and the generator that lays out the
    worlds' terrain and obstacles): a master refuses a worker whose engine differs from its
    own."""
    return ", ".join(f"{package} {_version(package)}" for package in DECIDING)
