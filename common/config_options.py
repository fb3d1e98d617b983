"""The command-line options every process takes to read its config: ``--config FILE``
(repeatable, each file over the ones before) and ``--set section.key=value``, for the CLI
and for the module entries a master starts its children with."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

from snakebot.common.config import (
    Config,
    Override,
    config_from_mapping,
    merge_overrides,
    parse_override,
    problem_name_of,
    read_tomls,
    refuse_other_problems_overrides,
)
from snakebot.problems import check_ready


def add_config_options(parser: argparse.ArgumentParser) -> None:
    """Add repeatable ``--config FILE.toml`` and ``--set section.key=value``."""
    parser.add_argument("--config", type=Path, metavar="FILE.toml", action="append",
                        default=[], help="configuration file (default: built-in defaults); "
                        "repeated, each file's keys go over the ones before (e.g. "
                        "--config configs/emergence.toml --config configs/paper.toml)")
    parser.add_argument("--set", dest="overrides", action="append", default=[],
                        metavar="SECTION.KEY=VALUE", help="override one config value (repeatable)")


RUN_CONFIG = "config.toml"  # a run folder's config, beside its best.xml


def use_the_runs_config(args: argparse.Namespace, program: Path, command: str) -> None:
    """Where no ``--config`` is given and ``program`` lies in a run's folder (a
    ``config.toml`` beside it), take that run's config, and say so in one line: a program
    of a run is watched or scored on its own run's robot, never quietly on the default one.
    """
    beside = program.parent / RUN_CONFIG
    if args.config or str(program) == "-" or not beside.is_file():
        return
    args.config = [beside]
    print(f"snakebot {command}: with its run's config {beside} (--config to choose another)",
          file=sys.stderr)


def config_from_args(args: argparse.Namespace, extra: list[Override] | None = None,
                     extra_for: Callable[[str], list[Override]] | None = None) -> Config:
    """Load the config named by the options, once: the files in order, then ``--set``
    texts, then ``extra`` and ``extra_for``'s, checked ready to run.

    Args:
        args: The parsed command line (``--config``, a list, and ``--set``).
        extra: Typed overrides from the command's own flags (``--seed``, ``--out``...),
            applied last; their values are never read as text.
        extra_for: ``problem name -> more such overrides``, for flags whose section is
            the problem's own (``--generations`` goes to its engine's section).

    Raises:
        ConfigError: When the file or an override is refused, or the problem's settings
            cannot start a run (``snakebot.problems.check_ready``).
    """
    given = [parse_override(text) for text in args.overrides]
    data = merge_overrides(read_tomls(args.config or None), given)
    more = [*(extra or []), *(extra_for(problem_name_of(data)) if extra_for else [])]
    data = merge_overrides(data, more)
    refuse_other_problems_overrides(problem_name_of(data), given)
    return check_ready(config_from_mapping(data))
