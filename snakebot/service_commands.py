"""``snakebot router`` and ``snakebot worker``: the long-running service processes.

Both stop in two stages: the first SIGINT/SIGTERM finishes the current work and closes
cleanly, the second exits at once.
"""

from __future__ import annotations

import argparse
import os
import socket
import sys
import threading
from typing import TYPE_CHECKING

import zenoh

from snakebot.common.config import ConfigError
from snakebot.common.proctitle import set_process_name
from snakebot.common.protocol import valid_worker_id
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError, client_config, open_session, router_config
from snakebot.options import Override, add_config_options, config_from_args

if TYPE_CHECKING:
    from snakebot.worker.service import WorkerService

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER = 0, 2, 3


def add_parsers(commands: argparse._SubParsersAction) -> None:
    """Register ``router`` and ``worker``."""
    router = commands.add_parser(
        "router", help="run a Zenoh router in this process",
        description="A Zenoh router (mode 'router') that masters and workers connect to. "
                    "The same JSON5 files serve the official zenohd router.")
    router.add_argument("--listen", action="append", default=[], metavar="ENDPOINT",
                        help="listen endpoint, e.g. tcp/0.0.0.0:7447 (repeatable; "
                             "default from the config file, else tcp/127.0.0.1:7447)")
    router.add_argument("--zenoh-config", default="", metavar="FILE.json5",
                        help="router config (default: deploy/zenoh/router.json5 settings)")
    router.set_defaults(run=run_router)

    worker = commands.add_parser(
        "worker", help="serve evaluations to masters over Zenoh",
        description="A stateless evaluation worker: one per core. It declares "
                    "<prefix>/worker/<id>/eval and a liveliness token "
                    "<prefix>/worker/<id>/<zenoh id>.")
    worker.add_argument("--id", dest="worker_id", default="", metavar="ID",
                        help="worker id (default: <host>-<pid>)")
    worker.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                        help="router endpoint, e.g. tcp/10.0.0.5:7447 (repeatable)")
    worker.add_argument("--zenoh-config", default="", metavar="FILE.json5",
                        help="client session config, e.g. deploy/zenoh/client-mtls.json5 "
                             "(transport.zenoh_config; default: deploy/zenoh/client.json5 "
                             "settings); --connect replaces its endpoints")
    worker.add_argument("--wall-limit", type=float, metavar="SECONDS",
                        help="wall-clock bound of one evaluation (run.eval_wall_limit_s)")
    add_config_options(worker)
    worker.set_defaults(run=run_worker)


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


def run_worker(args: argparse.Namespace) -> int:
    """Serve evaluations until interrupted."""
    from snakebot.worker.service import WorkerService  # MuJoCo: loaded by workers only

    worker_id = args.worker_id or f"{socket.gethostname()}-{os.getpid()}"
    if not valid_worker_id(worker_id):
        print(f"snakebot worker: {worker_id!r} cannot name a worker (one key chunk, no "
              f"'/', '*', '$', '?', '#', '@' or spaces)", file=sys.stderr)
        return EXIT_BAD_INPUT
    set_process_name(f"sb-worker-{worker_id}")
    try:
        extra = ([] if args.wall_limit is None
                 else [Override("run", "eval_wall_limit_s", args.wall_limit)])
        if args.zenoh_config:
            extra.append(Override("transport", "zenoh_config", args.zenoh_config))
        config = config_from_args(args, extra)
        session_config = client_config(config.transport, args.connect)
    except (ConfigError, TransportError) as exc:
        print(f"snakebot worker: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    with GracefulStop("finishing the current evaluation (Ctrl-C again to exit at once)") \
            as stop:
        try:
            session = open_session(session_config, f"worker {worker_id}",
                                   config.transport.connect_patience_s,
                                   should_stop=lambda: stop.requested)
        except TransportError as exc:
            print(f"snakebot worker: {exc}", file=sys.stderr)
            return EXIT_NO_ROUTER
        with session:
            service = WorkerService(session, worker_id, config.genotype,
                                    config.run.eval_wall_limit_s, config.transport.key_prefix)
            ready = threading.Event()
            thread = threading.Thread(target=_serve_then_signal, args=(service, ready, stop),
                                      name=f"worker-{worker_id}")
            thread.start()
            ready.wait()
            print(f"snakebot worker {worker_id}: serving", flush=True)
            stop.wait()
            service.stop()
            thread.join()
            print(f"snakebot worker {worker_id}: stopped after {service.served} evaluations",
                  flush=True)
    return EXIT_OK


def _serve_then_signal(service: WorkerService, ready: threading.Event,
                       stop: GracefulStop) -> None:
    try:
        service.serve(ready)
    finally:
        ready.set()
        stop.request()  # if serving ends on its own, let the main thread close the session
