"""``snakebot dashboard``, and the ``--dashboard`` option of ``evolve``, ``master`` and
``campaign``: a live web page over runs (docs/dashboard.md)."""

from __future__ import annotations

import argparse
import contextlib
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import zenoh

from snakebot.common.config import Config, ConfigError, TransportConfig
from snakebot.common.protocol import PREFIX
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError, client_config, open_session

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER = 0, 2, 3
DEFAULT_PORT = 8050


class DashboardError(RuntimeError):
    """The dashboard cannot serve (its port is taken or not allowed)."""


def add_parser(commands: argparse._SubParsersAction) -> None:
    """Register ``dashboard``."""
    parser = commands.add_parser(
        "dashboard", help="a live web page over runs and campaigns",
        description="Serve a web page that follows runs live over Zenoh (--connect: every "
                    "master and campaign on that router) and/or from their folders (run "
                    "directories, island runs, folders of runs, campaign results), finished "
                    "or not. Read-only: it changes nothing in a run.")
    parser.add_argument("paths", nargs="*", type=Path, metavar="FOLDER",
                        help="run directories or campaign results to show")
    parser.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                        help="router endpoint to follow live runs on (repeatable)")
    parser.add_argument("--prefix", default=PREFIX, help="key prefix (transport.key_prefix)")
    parser.add_argument("--zenoh-config", default="", metavar="FILE.json5",
                        help="client session config, e.g. deploy/zenoh/client-mtls.json5 with "
                             "a dashboard certificate (--connect replaces its endpoints)")
    add_port_options(parser)
    parser.set_defaults(run=run)


def add_port_options(parser: argparse.ArgumentParser, flag: bool = False) -> None:
    """``--port`` and ``--host`` (and, for the run commands, ``--dashboard``)."""
    if flag:
        parser.add_argument("--dashboard", action="store_true",
                            help="serve the live dashboard beside the run (see --port)")
    parser.add_argument("--port", type=int, default=DEFAULT_PORT,
                        help=f"dashboard port (default {DEFAULT_PORT}; 0 = any free port)")
    parser.add_argument("--host", default="127.0.0.1",
                        help="dashboard address (default loopback; 0.0.0.0 for the network)")


@contextlib.contextmanager
def serving(session: zenoh.Session | None, prefix: str, folders: tuple[Path, ...] = (),
            host: str = "127.0.0.1", port: int = DEFAULT_PORT,
            announce: Callable[[str], None] = lambda line: print(line, flush=True)
            ) -> Iterator[str]:
    """A dashboard for one ``with`` block: it follows ``session``'s live key space and
    ``folders``; yields its URL.

    Raises:
        DashboardError: When the port cannot be bound.
    """
    from snakebot.analysis.dashboard.server import DashboardServer, LiveFollower
    from snakebot.analysis.dashboard.state import DashboardState

    state = DashboardState(folders)
    with contextlib.ExitStack() as stack:
        if session is not None:
            stack.enter_context(LiveFollower(session, state, prefix))
        try:
            server = stack.enter_context(DashboardServer(state, host, port))
        except OSError as exc:
            raise DashboardError(f"the dashboard cannot serve on {host}:{port} ({exc}); "
                                 f"choose another --port (0 = any free port)") from None
        announce(f"snakebot dashboard: {server.url}")
        yield server.url


@contextlib.contextmanager
def dashboard_beside(args: argparse.Namespace, config: Config, session: zenoh.Session | None,
                     folders: tuple[Path, ...] = (),
                     folders_too: bool = False) -> Iterator[str | None]:
    """The ``--dashboard`` of a run command (nothing when the option is not given): it
    follows the run's own session live, and reads ``folders`` where there is no Zenoh
    session (or always, with ``folders_too``: a campaign's finished runs).

    Raises:
        DashboardError: When the port cannot be bound.
    """
    if not getattr(args, "dashboard", False):
        yield None
        return
    shown = folders if folders_too or session is None else ()
    with serving(session, config.transport.key_prefix, shown, args.host, args.port) as url:
        yield url


@contextlib.contextmanager
def dashboard_on_router(args: argparse.Namespace, config: Config,
                        endpoint: str) -> Iterator[str | None]:
    """The ``--dashboard`` of a run whose masters are other processes (``--islands``): its
    own session to their router.

    Raises:
        TransportError: When the router cannot be reached.
        DashboardError: When the port cannot be bound.
    """
    if not getattr(args, "dashboard", False):
        yield None
        return
    with open_session(client_config(config.transport, [endpoint]), "snakebot dashboard",
                      config.transport.connect_patience_s) as session, \
            serving(session, config.transport.key_prefix, (), args.host, args.port) as url:
        yield url


def run(args: argparse.Namespace) -> int:
    """Serve the dashboard until interrupted."""
    if not args.connect and not args.paths:
        print("snakebot dashboard: give run folders to show, or --connect ENDPOINT to follow "
              "live runs (or both)", file=sys.stderr)
        return EXIT_BAD_INPUT
    missing = [str(p) for p in args.paths if not p.is_dir()]
    if missing:
        print(f"snakebot dashboard: no such folder: {', '.join(missing)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        transport = TransportConfig(connect=tuple(args.connect), key_prefix=args.prefix,
                                    zenoh_config=args.zenoh_config)
    except ConfigError as exc:
        print(f"snakebot dashboard: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    with GracefulStop("closing the dashboard (Ctrl-C again to exit at once)") as stop, \
            contextlib.ExitStack() as stack:
        session = None
        if args.connect:
            try:
                client = client_config(transport)
            except TransportError as exc:  # a config file that cannot be read
                print(f"snakebot dashboard: {exc}", file=sys.stderr)
                return EXIT_BAD_INPUT
            try:
                session = stack.enter_context(open_session(
                    client, "snakebot dashboard", transport.connect_patience_s,
                    should_stop=lambda: stop.requested))
            except TransportError as exc:
                print(f"snakebot dashboard: {exc}", file=sys.stderr)
                return EXIT_NO_ROUTER
        try:
            stack.enter_context(serving(session, args.prefix, tuple(args.paths), args.host,
                                        args.port))
        except DashboardError as exc:
            print(f"snakebot dashboard: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        stop.wait()
    return EXIT_OK
