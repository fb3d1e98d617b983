"""The ``snakebot`` command and its subcommands."""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from importlib import metadata

from snakebot.common.protocol import VERSIONS
from snakebot.entry import command_named

# The modules that define the subcommands, in the order of the help, each with the
# commands it defines: a command line imports only its command's module, so that a router
# does not load MuJoCo nor a worker the master's code (each costs start-up time).
COMMAND_MODULES: dict[str, tuple[str, ...]] = {
    "snakebot.evaluate_command": ("evaluate",),
    "snakebot.evolve_command": ("evolve", "master"),
    "snakebot.campaign_command": ("campaign",),
    "snakebot.repertoire_command": ("repertoire", "adapt"),
    "snakebot.dashboard_command": ("dashboard",),
    "snakebot.info_commands": ("schema", "show", "report", "replay", "model"),
    "snakebot.service_commands": ("router", "worker"),
}


def build_parser(command: str = "") -> argparse.ArgumentParser:
    """The argument parser of every subcommand, or of ``command``'s alone (its module is
    then the only one imported).

    Args:
        command: A subcommand's name; "" or an unknown name gives the whole parser (for
            the help and its error messages).
    """
    parser = argparse.ArgumentParser(
        prog="snakebot",
        description="Evolve Snakebot locomotion by distributed genetic programming.")
    parser.add_argument("--version", action=_VersionAction,
                        help="print the versions of snakebot, its protocol, MuJoCo and Zenoh")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    chosen = [name for name, defined in COMMAND_MODULES.items() if command in defined]
    for name in chosen or COMMAND_MODULES:
        module = importlib.import_module(name)
        register = getattr(module, "add_parsers", None) or module.add_parser
        register(commands)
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
    words = list(sys.argv[1:] if argv is None else argv)
    args = build_parser(command_named(words)).parse_args(words)
    try:
        return args.run(args)
    except KeyboardInterrupt:  # the second Ctrl-C of a two-stage shutdown
        print(f"snakebot {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into head and the like
        sys.stderr.close()
        return 0
