"""Name a process for ``top`` (Linux thread name); ``ps`` shows the command line anyway."""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

_PR_SET_NAME = 15


def set_process_name(name: str) -> None:
    """Set the name ``top`` shows (at most 15 bytes on Linux); a no-op elsewhere."""
    if not sys.platform.startswith("linux"):
        return
    libc_path = ctypes.util.find_library("c")
    if libc_path is None:
        return
    libc = ctypes.CDLL(libc_path, use_errno=True)
    libc.prctl(_PR_SET_NAME, ctypes.c_char_p(name.encode()[:15]), 0, 0, 0)
