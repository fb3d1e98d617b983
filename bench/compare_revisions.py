"""Benchmark: this working tree against an earlier revision, on the same genotypes, in one run.

Checks that a change slowed nothing down: the in-process evaluation rate and the Zenoh
rate (an embedded router and one worker, then two) of the working tree and of ``--base``
(default ``HEAD``), measured alternately round by round (old, new, old, new...) so that the
machine's drift cancels out; each keeps its best round. The base revision is checked out
into ``bench/out/base-<rev>`` (a git worktree, removed afterwards) and run with its own code
on ``PYTHONPATH``; the working tree runs as installed. Prints new / old for each rate.

Usage: ``python bench/compare_revisions.py [--base REV] [--rounds 3] [--count 200]``
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.genotypes import benchmark_documents  # noqa: E402

# Runs inside each tree, in the layout named by its second argument ("namespace": snakebot.*,
# as installed; "top-level": the packages at the top level, before the namespace move), and
# evaluates the documents once per evaluator.
PROBE = r'''
import contextlib, json, sys, time
from snakebot.problems import PROBLEMS  # noqa: E402

SNAKEBOT = PROBLEMS["snakebot"]
if sys.argv[2] == "namespace":
    from snakebot.common.config import TransportConfig
    from snakebot.common.sim_config import SimConfig
    from snakebot.common.transport import client_config, open_session
    from snakebot.master.cluster import LocalCluster
    from snakebot.master.dispatch import ZenohEvaluator
    from snakebot.master.evaluators import InProcessEvaluator
else:
    from common.config import SimConfig, TransportConfig
    from common.transport import client_config, open_session
    from master.cluster import LocalCluster
    from master.dispatch import ZenohEvaluator
    from master.evaluators import InProcessEvaluator
documents = json.load(open(sys.argv[1]))
sim = SimConfig()
rates = {}
with InProcessEvaluator(SNAKEBOT, sim) as local:
    local.evaluate(documents[:2])
    started = time.perf_counter()
    local.evaluate(documents)
    rates["in process"] = len(documents) / (time.perf_counter() - started)
for workers in (1, 2):
    prefix = f"cmp{workers}"
    with contextlib.ExitStack() as stack:
        cluster = stack.enter_context(LocalCluster(workers, prefix=prefix))
        session = stack.enter_context(open_session(
            client_config(TransportConfig(key_prefix=prefix), [cluster.endpoint]), "cmp"))
        zenoh = stack.enter_context(ZenohEvaluator(session, SNAKEBOT, sim, prefix=prefix,
                                                   notify=lambda line: None))
        assert zenoh.wait_for_workers(workers, 120.0)
        zenoh.evaluate(documents[:4])
        started = time.perf_counter()
        zenoh.evaluate(documents)
        rates[f"zenoh, {workers} worker{'s' * (workers > 1)}"] = (
            len(documents) / (time.perf_counter() - started))
print(json.dumps(rates))
'''


def probe(tree: Path | None, documents_file: Path) -> dict[str, float]:
    """One round of the probe in ``tree`` (``None``: the working tree as installed)."""
    env = dict(os.environ)
    layout = "namespace"
    if tree is not None:
        env["PYTHONPATH"] = str(tree)
        layout = "namespace" if (tree / "common" / "grammar.py").exists() else "top-level"
    out = subprocess.run([sys.executable, "-c", PROBE, str(documents_file), layout], env=env,
                         cwd=tree or ROOT, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def measure(base: str = "HEAD", rounds: int = 3, count: int = 200) -> dict:
    """Best rates of both trees and new / old per rate."""
    revision = subprocess.run(["git", "rev-parse", "--short", base], cwd=ROOT, check=True,
                              capture_output=True, text=True).stdout.strip()
    tree = ROOT / "bench" / "out" / f"base-{revision}"
    if not tree.exists():
        subprocess.run(["git", "worktree", "add", "--detach", str(tree), revision], cwd=ROOT,
                       check=True, capture_output=True)
    best: dict[str, dict[str, float]] = {"old": {}, "new": {}}
    try:
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as handle:
            json.dump(benchmark_documents(count), handle)
        for round_index in range(rounds):
            order = [("old", tree), ("new", None)]
            if round_index % 2:
                order.reverse()
            for label, where in order:
                for name, rate in probe(where, Path(handle.name)).items():
                    best[label][name] = max(best[label].get(name, 0.0), rate)
            print(f"  round {round_index + 1}/{rounds} done", file=sys.stderr, flush=True)
    finally:
        Path(handle.name).unlink(missing_ok=True)
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                       capture_output=True)
    ratios = {name: best["new"][name] / best["old"][name] for name in best["new"]}
    return {"base": revision, "count": count, "rounds": rounds, "old": best["old"],
            "new": best["new"], "new_over_old": ratios}


def main() -> int:
    """Run the comparison and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", default="HEAD")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--count", type=int, default=200)
    args = parser.parse_args()
    report = measure(args.base, args.rounds, args.count)
    print(f"\n{report['count']} genotypes, 16 s trials, best of {report['rounds']} alternating "
          f"rounds; base {report['base']}\n")
    print("| rate | base, evaluations/s | this tree, evaluations/s | this / base |")
    print("| --- | --- | --- | --- |")
    for name, ratio in report["new_over_old"].items():
        print(f"| {name} | {report['old'][name]:.2f} | {report['new'][name]:.2f} | "
              f"{ratio:.3f} |")
    out = ROOT / "bench" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "compare.json").write_text(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
