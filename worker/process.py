"""A worker process: ``python -m snakebot.worker.process --id ID --connect ENDPOINT``
(what ``snakebot worker`` runs, and what a master starts as its embedded workers). It
serves evaluations until interrupted; two-stage stop: the first SIGINT/SIGTERM finishes
the current evaluation and closes cleanly, the second exits at once."""

from __future__ import annotations

import argparse
import os
import socket
import sys
import threading
from typing import TYPE_CHECKING

from snakebot.common.config import ConfigError, Override
from snakebot.common.config_options import add_config_options, config_from_args
from snakebot.common.proctitle import set_process_name
from snakebot.common.protocol import valid_worker_id
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError, client_config, open_session

if TYPE_CHECKING:
    from snakebot.worker.service import WorkerService

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER = 0, 2, 3


def add_worker_options(parser: argparse.ArgumentParser) -> None:
    """Add the worker's options (``--id``, ``--connect``, ``--zenoh-config``,
    ``--wall-limit``, ``--config``, ``--set``)."""
    parser.add_argument("--id", dest="worker_id", default="", metavar="ID",
                        help="worker id (default: <host>-<pid>)")
    parser.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                        help="router endpoint, e.g. tcp/10.0.0.5:7447 (repeatable)")
    parser.add_argument("--zenoh-config", default="", metavar="FILE.json5",
                        help="client session config, e.g. deploy/zenoh/client-mtls.json5 "
                             "(transport.zenoh_config; default: deploy/zenoh/client.json5 "
                             "settings); --connect replaces its endpoints")
    parser.add_argument("--wall-limit", type=float, metavar="SECONDS",
                        help="wall-clock bound of one evaluation (run.eval_wall_limit_s)")
    add_config_options(parser)


def run_worker(args: argparse.Namespace) -> int:
    """Serve evaluations until interrupted."""
    from snakebot.worker.service import WorkerService  # MuJoCo: loaded when serving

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
    batch_engine = None
    if config.worker.engine == "warp":
        from snakebot.worker.warp_engine import WarpEngine, WarpUnavailable

        try:
            batch_engine = WarpEngine(config.worker.worlds, config.worker.device)
        except WarpUnavailable as exc:
            print(f"snakebot worker: worker.engine = \"warp\": {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        print(f"snakebot worker {worker_id}: {batch_engine.name}, up to "
              f"{batch_engine.capacity} worlds a batch; compiling its kernels...", flush=True)
        print(f"snakebot worker {worker_id}: kernels ready in {batch_engine.warm():.1f} s",
              flush=True)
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
                                    config.run.eval_wall_limit_s, config.transport.key_prefix,
                                    batch_engine)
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


def main(argv: list[str] | None = None) -> int:
    """The module entry."""
    parser = argparse.ArgumentParser(prog="python -m snakebot.worker.process",
                                     description=__doc__.splitlines()[0])
    add_worker_options(parser)
    return run_worker(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
