"""Small read-only subcommands: ``snakebot schema`` and ``snakebot model``."""

from __future__ import annotations

import argparse
import sys

from common.config import ConfigError
from common.genotype import schema_text
from snakebot.options import add_config_options, config_from_args
from worker.model import mjcf_text


def add_parsers(commands: argparse._SubParsersAction) -> None:
    """Register ``schema`` and ``model``."""
    schema = commands.add_parser("schema", help="print the genotype XML Schema")
    schema.set_defaults(run=lambda args: _print(schema_text()))
    model = commands.add_parser("model", help="print the MJCF model of the robot")
    add_config_options(model)
    model.set_defaults(run=_run_model)


def _print(text: str) -> int:
    sys.stdout.write(text if text.endswith("\n") else text + "\n")
    return 0


def _run_model(args: argparse.Namespace) -> int:
    try:
        config = config_from_args(args)
    except ConfigError as exc:
        print(f"snakebot model: {exc}", file=sys.stderr)
        return 2
    return _print(mjcf_text(config.sim))
