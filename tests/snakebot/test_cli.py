"""The command line: every subcommand reachable, each loading only what it needs."""

from __future__ import annotations

import subprocess
import sys

import pytest

from snakebot.cli import COMMAND_MODULES, build_parser


def _subcommands(parser) -> set[str]:
    (action,) = [a for a in parser._actions if a.dest == "command"]
    return set(action.choices)


def test_the_whole_parser_has_exactly_the_commands_of_the_module_table():
    listed = {command for commands in COMMAND_MODULES.values() for command in commands}
    assert _subcommands(build_parser()) == listed
    assert _subcommands(build_parser("no-such-command")) == listed  # for its error message


@pytest.mark.parametrize("command", ["router", "worker", "evolve", "replay"])
def test_a_commands_own_parser_knows_it_and_its_module_siblings(command):
    (module,) = [m for m, commands in COMMAND_MODULES.items() if command in commands]
    assert _subcommands(build_parser(command)) == set(COMMAND_MODULES[module])


LOADED = """
import sys
from snakebot.cli import build_parser
build_parser(sys.argv[1])
print(sorted(m for m in ("mujoco", "matplotlib", "snakebot.master.campaign",
                          "snakebot.worker.service") if m in sys.modules))
"""


@pytest.mark.parametrize("command, loaded", [
    ("router", "[]"),  # neither the simulation nor any master or worker code
    ("worker", "[]"),  # MuJoCo comes when it serves, not with its arguments
    ("evolve", "[]"),
    ("campaign", "['snakebot.master.campaign']"),
])
def test_a_command_line_imports_only_its_commands_module(command, loaded):
    proc = subprocess.run([sys.executable, "-c", LOADED, command], capture_output=True,
                          text=True, check=True)
    assert proc.stdout.strip() == loaded
