"""The ``snakebot`` command and its subcommands."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from importlib import metadata

from snakebot import (
    campaign_command,
    dashboard_command,
    evaluate_command,
    evolve_command,
    info_commands,
    service_commands,
)
from snakebot.common.protocol import VERSIONS


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand."""
    parser = argparse.ArgumentParser(
        prog="snakebot",
        description="Evolve Snakebot locomotion by distributed genetic programming.")
    parser.add_argument("--version", action=_VersionAction,
                        help="print the versions of snakebot, its protocol, MuJoCo and Zenoh")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    evaluate_command.add_parser(commands)
    evolve_command.add_parser(commands)
    campaign_command.add_parser(commands)
    dashboard_command.add_parser(commands)
    info_commands.add_parsers(commands)
    service_commands.add_parsers(commands)
    return parser


class _VersionAction(argparse.Action):
    """``--version``: the versions, looked up only when asked (MuJoCo loads slowly)."""

    def __init__(self, option_strings: list[str], dest: str, **kwargs) -> None:
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        print(f"snakebot {_version()} (protocol versions {', '.join(map(str, VERSIONS))}, "
              f"MuJoCo {mujoco_version()}, eclipse-zenoh {zenoh_version()})")
        parser.exit()


def _version() -> str:
    try:
        return metadata.version("snakebot")
    except metadata.PackageNotFoundError:  # a source tree that was never installed
        return "unknown"


def mujoco_version() -> str:
    """The installed MuJoCo's version (imported only when asked)."""
    import mujoco

    return mujoco.__version__


def zenoh_version() -> str:
    """The installed eclipse-zenoh's version."""
    try:
        return metadata.version("eclipse-zenoh")
    except metadata.PackageNotFoundError:
        return "unknown"


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line.

    Args:
        argv: Arguments without the program name (default: ``sys.argv[1:]``).

    Returns:
        The process exit status.
    """
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except KeyboardInterrupt:  # the second Ctrl-C of a two-stage shutdown
        print(f"snakebot {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into head and the like
        sys.stderr.close()
        return 0
