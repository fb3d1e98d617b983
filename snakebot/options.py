"""Command-line options shared by several subcommands."""

from __future__ import annotations

from pathlib import Path

from snakebot.common.config import ConfigError, Override
from snakebot.common.config_options import (
    add_config_options,
    config_from_args,
    use_the_runs_config,
)


def output_file_problem(path: Path) -> str:
    """Why ``path`` cannot be written as an output file ("" if it can): checked before
    the work, so that a typo costs a message, not a minute of simulation."""
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        return f"{path} is a folder, not a file"
    if not parent.exists():
        return f"folder {parent} does not exist"
    if not parent.is_dir():
        return f"{parent} is not a folder"
    return ""


def output_folder_problem(path: Path) -> str:
    """Why ``path`` cannot be made or used as an output folder ("" if it can)."""
    for ancestor in (path, *path.parents):
        if ancestor.exists():
            return "" if ancestor.is_dir() else f"{ancestor} is a file, not a folder"
    return ""


__all__ = ["ConfigError", "Override", "add_config_options", "config_from_args",
           "output_file_problem", "output_folder_problem", "use_the_runs_config"]
