"""K fake workers in one process: real Zenoh sessions that answer every job at once.

Each fake declares its queryable and liveliness token exactly as ``snakebot worker`` does
and answers version-1 requests, version-2 batches (one reply per job) and version-3 batches
(one grouped reply: its jobs take no time, so a real worker would group them all) with an
``ok`` result, without simulating anything: what is left to measure is the dispatch itself
(master, router, protocol). Used by ``bench/bench_dispatch.py``.

Usage: ``python -m bench.fake_workers --connect tcp/127.0.0.1:7447 --prefix P --count K
[--versions 1,2]``
(prints ``ready`` once every token is declared; stops at end of input or SIGTERM).
"""

from __future__ import annotations

import argparse
import contextlib
import sys

import zenoh

from snakebot.common.config import TransportConfig
from snakebot.common.protocol import (
    GROUP_VERSION,
    VERSIONS,
    ProtocolError,
    decode_requests,
    encode_grouped_reply,
    encode_reply,
    worker_eval_key,
    worker_token_key,
)
from snakebot.common.result import EvalResult, Status
from snakebot.common.transport import client_config, direct_callback, open_session

RESULT = EvalResult(status=Status.OK, fitness=1.0, sim_seconds=16.0, wall_seconds=0.0)


def answerer(worker_id: str, versions: tuple[int, ...] = VERSIONS):
    """The queryable callback of one fake worker that serves request ``versions``."""
    def answer(query: zenoh.Query) -> None:
        with query:
            try:
                version, jobs = decode_requests(query.payload.to_bytes())
            except ProtocolError:
                return
            if version == GROUP_VERSION and version in versions:
                query.reply(query.key_expr,
                            encode_grouped_reply([(job.id, RESULT) for job in jobs], worker_id))
                return
            for job in jobs:
                query.reply(query.key_expr,
                            encode_reply(job.id, RESULT, worker_id, version, versions))
    return answer


def main() -> int:
    """Open the sessions, declare the fakes, serve until stdin closes."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--connect", required=True)
    parser.add_argument("--prefix", required=True)
    parser.add_argument("--count", type=int, required=True)
    parser.add_argument("--versions", default=",".join(map(str, VERSIONS)),
                        help="the request versions the fakes say they serve")
    args = parser.parse_args()
    versions = tuple(int(v) for v in args.versions.split(","))
    with contextlib.ExitStack() as stack:
        for index in range(args.count):
            worker_id = f"fake{index}"
            session = stack.enter_context(open_session(
                client_config(TransportConfig(), [args.connect]), f"fake worker {index}"))
            stack.enter_context(session.declare_queryable(
                worker_eval_key(worker_id, args.prefix),
                direct_callback(answerer(worker_id, versions))))
            stack.enter_context(session.liveliness().declare_token(
                worker_token_key(worker_id, str(session.zid()), args.prefix)))
        print("ready", flush=True)
        sys.stdin.read()  # until the benchmark closes our input
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
