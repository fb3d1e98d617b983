"""Name a process for ``top`` (Linux thread name); ``ps`` shows the command line anyway."""

from __future__ import annotations

import ctypes
import sys

_PR_SET_NAME = 15


def linux_libc() -> ctypes.CDLL | None:
    """The C library on Linux (``None`` elsewhere), from the process's own symbols.

    ``dlopen(NULL)`` finds ``prctl`` in the libc that Python already links, where
    ``ctypes.util.find_library`` would start ``ldconfig`` (a subprocess) to look it up.
    """
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl  # noqa: B018  (the symbol must be there)
    except (OSError, AttributeError):
        return None
    return libc


def set_process_name(name: str) -> None:
    """Set the name ``top`` shows (at most 15 bytes on Linux); a no-op elsewhere."""
    libc = linux_libc()
    if libc is not None:
        libc.prctl(_PR_SET_NAME, ctypes.c_char_p(name.encode()[:15]), 0, 0, 0)
