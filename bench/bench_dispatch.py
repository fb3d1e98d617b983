"""Benchmark: the dispatcher's ceiling, one master and K fake workers that answer at once.

An embedded router (``snakebot router``), one process holding K fake worker sessions
(``bench/fake_workers.py``: real queryables and tokens, no simulation), and the master's
``ZenohEvaluator`` in this process. Each K is measured with batches off (protocol version 1,
one genotype per query), on with a reply per job (version 2: the fakes say they serve 1 and
2) and on with grouped replies (version 3), the batch size chosen by the dispatcher, on
max(2,000, 20 K) genotypes per evaluation (the benchmark's 200 genotypes over and over), after
a warm-up evaluation; best of ``rounds``. Master CPU is this process's user + system time per
genotype.

Usage: ``python bench/bench_dispatch.py [--workers 1,10,100,1000] [--rounds 3]``
"""

from __future__ import annotations

import argparse
import contextlib
import json
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.genotypes import benchmark_documents  # noqa: E402
from snakebot.common.config import TransportConfig  # noqa: E402
from snakebot.common.result import EvalResult, Status  # noqa: E402
from snakebot.common.sim_config import SimConfig  # noqa: E402
from snakebot.common.transport import (  # noqa: E402
    client_config,
    free_loopback_endpoint,
    open_session,
)
from snakebot.entry import snakebot_command  # noqa: E402
from snakebot.master.dispatch import ZenohEvaluator  # noqa: E402
from snakebot.master.dispatch_core import DispatchCore, RetryPolicy  # noqa: E402
from snakebot.problems import PROBLEMS  # noqa: E402

SNAKEBOT = PROBLEMS["snakebot"]

WORKERS = (1, 10, 100, 1000)
PROTOCOLS = (1, 2, 3)


@contextlib.contextmanager
def fake_deployment(count: int, versions: str = "1,2,3") -> Iterator[tuple[str, str]]:
    """A router and ``count`` fake workers serving request ``versions``; yields (endpoint,
    key prefix)."""
    endpoint, prefix = free_loopback_endpoint(), f"bench{uuid.uuid4().hex[:8]}"
    router = subprocess.Popen(snakebot_command("router", "--listen", endpoint),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    fakes = None
    try:
        fakes = subprocess.Popen(
            [sys.executable, "-m", "bench.fake_workers", "--connect", endpoint, "--prefix",
             prefix, "--count", str(count), "--versions", versions], cwd=ROOT,
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        if fakes.stdout.readline().strip() != "ready":
            raise RuntimeError("the fake workers did not start")
        yield endpoint, prefix
    finally:
        for process in (fakes, router):
            if process is not None:
                with contextlib.suppress(OSError):
                    if process.stdin:
                        process.stdin.close()
                process.terminate()
                try:
                    process.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    process.kill()


def one_setting(count: int, protocol: int, documents: Sequence[str], rounds: int) -> dict:
    """Jobs/s and master CPU per job with ``count`` fakes, up to request version
    ``protocol`` (1: no batches)."""
    jobs = max(2000, 20 * count)
    work = [documents[i % len(documents)] for i in range(jobs)]
    batches = protocol > 1
    versions = ",".join(map(str, range(1, max(protocol, 2) + 1)))
    with fake_deployment(count, versions) as (endpoint, prefix), open_session(
            client_config(TransportConfig(key_prefix=prefix), [endpoint]), "bench") as session, \
            ZenohEvaluator(session, SNAKEBOT, SimConfig(), prefix=prefix, notify=lambda line: None,
                           batches=batches) as evaluator:
        if not evaluator.wait_for_workers(count, 300.0):
            raise RuntimeError(f"only {len(evaluator.live_workers)} of {count} fakes live")
        evaluator.evaluate(work)  # warm-up: routes, measures, negotiation
        best = None
        for _ in range(rounds):
            sent = evaluator.stats.sent
            cpu, wall = time.process_time(), time.perf_counter()
            results = evaluator.evaluate(work)
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            if len(results) != jobs or not all(r.ok for r in results):
                raise RuntimeError("a fake evaluation failed")
            row = {"workers": count, "protocol": protocol, "jobs": jobs,
                   "batch": round(jobs / max(1, evaluator.stats.sent - sent), 1),
                   "jobs_per_s": jobs / wall, "master_cpu_us_per_job": 1e6 * cpu / jobs}
            if best is None or row["jobs_per_s"] > best["jobs_per_s"]:
                best = row
        return best


CORE_WORKERS = (10, 100, 1000, 5000)


def core_only(count: int, jobs: int = 20_000) -> dict:
    """The dispatch core's own CPU per job with ``count`` workers answering at once (no
    Zenoh: the bookkeeping alone, one job per query)."""
    core = DispatchCore(RetryPolicy(), "bench", batches=False)
    for index in range(count):
        core.worker_up(f"w{index}", f"{index:x}")
    ok = EvalResult(status=Status.OK, fitness=1.0)
    core.start_batch(jobs)
    started, now = time.process_time(), 0.0
    while not core.done:
        now += 0.001
        for query in core.queries(now):
            core.reply(query.tag, query.tag, ok, f"{int(query.worker[1:]):x}", now)
            core.ended(query.tag, now)
    return {"workers": count, "jobs": jobs,
            "core_cpu_us_per_job": 1e6 * (time.process_time() - started) / jobs}


def measure(workers: Sequence[int] = WORKERS, rounds: int = 3) -> dict:
    """Every K with protocol versions 1, 2 and 3, and the core alone at 10 to 5,000
    workers."""
    documents = benchmark_documents(200)
    core_rows = [core_only(count) for count in CORE_WORKERS]
    rows = []
    for count in workers:
        for protocol in PROTOCOLS:
            print(f"  {count} fake workers, protocol version {protocol}",
                  file=sys.stderr, flush=True)
            rows.append(one_setting(count, protocol, documents, rounds))
    return {"jobs": "max(2000, 20 K)", "rounds": rounds, "rows": rows, "core": core_rows}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", default=",".join(map(str, WORKERS)))
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    result = measure([int(k) for k in args.workers.split(",")], args.rounds)
    for row in result["rows"]:
        print(f"K = {row['workers']:5d}  v{row['protocol']}  {row['batch']:6.1f} per query  "
              f"{row['jobs_per_s']:9,.0f} jobs/s  {row['master_cpu_us_per_job']:6.1f} us CPU/job")
    out = ROOT / "bench" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "dispatch.json").write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
