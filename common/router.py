"""A Zenoh router in this process: ``python -m snakebot.common.router --listen ENDPOINT``
(what ``snakebot router`` runs, and what a master starts as its embedded router). Two-stage
stop: the first SIGINT/SIGTERM closes the router cleanly, the second exits at once."""

from __future__ import annotations

import argparse
import sys

import zenoh

from snakebot.common.proctitle import set_process_name
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError, router_config

EXIT_OK, EXIT_BAD_INPUT = 0, 2


def add_router_options(parser: argparse.ArgumentParser) -> None:
    """Add the router's options (``--listen``, ``--zenoh-config``)."""
    parser.add_argument("--listen", action="append", default=[], metavar="ENDPOINT",
                        help="listen endpoint, e.g. tcp/0.0.0.0:7447 (repeatable; "
                             "default from the config file, else tcp/127.0.0.1:7447)")
    parser.add_argument("--zenoh-config", default="", metavar="FILE.json5",
                        help="router config (default: deploy/zenoh/router.json5 settings)")


def run_router(args: argparse.Namespace) -> int:
    """Route until interrupted."""
    set_process_name("snakebot-router")
    try:
        config = router_config(args.zenoh_config, args.listen)
    except TransportError as exc:
        print(f"snakebot router: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    with GracefulStop("closing the router (Ctrl-C again to exit at once)") as stop:
        try:
            session = zenoh.open(config)
        except zenoh.ZError as exc:
            print(f"snakebot router: cannot start: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        with session:
            endpoints = session.info.locators() if hasattr(session.info, "locators") else []
            print(f"snakebot router: routing on {config.get_json('listen/endpoints')}"
                  f"{' ' + str(endpoints) if endpoints else ''}", flush=True)
            stop.wait()
    return EXIT_OK


def main(argv: list[str] | None = None) -> int:
    """The module entry."""
    parser = argparse.ArgumentParser(prog="python -m snakebot.common.router",
                                     description=__doc__.splitlines()[0])
    add_router_options(parser)
    return run_router(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
