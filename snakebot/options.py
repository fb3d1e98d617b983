"""Command-line options shared by several subcommands."""

from __future__ import annotations

import argparse
from pathlib import Path

from snakebot.common.config import Config, ConfigError, Override, load_config, parse_override
from snakebot.problems import check_ready


def add_config_options(parser: argparse.ArgumentParser) -> None:
    """Add repeatable ``--config FILE.toml`` and ``--set section.key=value``."""
    parser.add_argument("--config", type=Path, metavar="FILE.toml", action="append",
                        default=[], help="configuration file (default: built-in defaults); "
                        "repeated, each file's keys go over the ones before (e.g. "
                        "--config configs/emergence.toml --config configs/paper.toml)")
    parser.add_argument("--set", dest="overrides", action="append", default=[],
                        metavar="SECTION.KEY=VALUE", help="override one config value (repeatable)")


def config_from_args(args: argparse.Namespace, extra: list[Override] | None = None) -> Config:
    """Load the config named by the options: the files in order, then ``--set`` texts,
    then ``extra``.

    Args:
        args: The parsed command line (``--config``, a list, and ``--set``).
        extra: Typed overrides from the command's own flags (``--seed``, ``--out``...),
            applied last; their values are never read as text.

    Raises:
        ConfigError: When the file or an override is refused, or the problem's settings
            cannot start a run (``snakebot.problems.check_ready``).
    """
    overrides = [parse_override(text) for text in args.overrides]
    return check_ready(load_config(args.config or None, [*overrides, *(extra or [])]))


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
           "output_file_problem", "output_folder_problem"]
