"""``snakebot router`` and ``snakebot worker``: the long-running service processes
(``common/router.py`` and ``worker/process.py``, whose module entries a master starts).

Both stop in two stages: the first SIGINT/SIGTERM finishes the current work and closes
cleanly, the second exits at once.
"""

from __future__ import annotations

import argparse

from snakebot.common.router import add_router_options, run_router
from snakebot.worker.process import add_worker_options, run_worker


def add_parsers(commands: argparse._SubParsersAction) -> None:
    """Register ``router`` and ``worker``."""
    router = commands.add_parser(
        "router", help="run a Zenoh router in this process",
        description="A Zenoh router (mode 'router') that masters and workers connect to. "
                    "The same JSON5 files serve the official zenohd router.")
    add_router_options(router)
    router.set_defaults(run=run_router)

    worker = commands.add_parser(
        "worker", help="serve evaluations to masters over Zenoh",
        description="A stateless evaluation worker: one per core. It declares "
                    "<prefix>/worker/<id>/eval and a liveliness token "
                    "<prefix>/worker/<id>/<zenoh id>.")
    add_worker_options(worker)
    worker.set_defaults(run=run_worker)


