"""``make bench``: every performance figure of the project in one run, one table.

On the same model and the same 200 genotypes (bench/genotypes.py) it measures the physical
limit (bare ``mj_step`` and ``mujoco.rollout``), ``evaluate`` in process, the local pool and
Zenoh with 1 and 2 workers, DEAP + Pool(2), the master's CPU per generation and the workers'
memory, the hexapod's evaluation cost and the dispatcher's ceiling with fake workers, checks
each target, writes ``bench/results.json`` and prints the page. It rewrites the tracked
``docs/benchmarks.md`` only when asked (``--docs``, or ``make bench-docs`` afterwards).

Usage: ``python bench/run_all.py [--rounds 3] [--only dispatch,worlds] [--docs]``
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import mujoco  # noqa: E402
import zenoh  # noqa: E402

from bench import (  # noqa: E402
    bench_deap,
    bench_dispatch,
    bench_endtoend,
    bench_evaluate,
    bench_evolve,
    bench_hexapod,
    bench_physics,
    bench_referee,
    bench_timestep,
    bench_warp,
    bench_worlds,
    report,
)
from bench.genotypes import benchmark_documents  # noqa: E402

GENERATIONS = 80


def cpu_model() -> str:
    """The processor's name, from /proc/cpuinfo where there is one."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


SECTIONS = {
    "physics": ("physics limit and evaluate in process",
                lambda docs, rounds: bench_evaluate.measure(len(docs), rounds)),
    "evaluators": ("evaluators, Zenoh, master costs",
                   lambda docs, rounds: bench_evolve.measure(len(docs), rounds)),
    "deap": ("DEAP + Pool(2)", lambda docs, rounds: bench_deap.measure(docs, 2, rounds)),
    "worlds": ("environments and sensing", lambda docs, rounds: bench_worlds.measure()),
    "timestep": ("the timestep lever", lambda docs, rounds: bench_timestep.measure()),
    "solver": ("the physics settings lever", lambda docs, rounds: bench_physics.measure()),
    "solver-pile": ("the physics settings lever in the pile",
                    lambda docs, rounds: bench_physics.measure_pile()),
    "hexapod": ("the hexapod", lambda docs, rounds: bench_hexapod.measure()),
    "endtoend": ("end to end: snakebot evolve, DEAP's loop, rollout on 2 threads",
                 lambda docs, rounds: bench_endtoend.measure()),
    "dispatch": ("the dispatcher's ceiling with fake workers",
                 lambda docs, rounds: bench_dispatch.measure(rounds=rounds)),
    "referee": ("the referee's cost (transport.referee on and off)",
                lambda docs, rounds: bench_referee.measure(rounds=2)),
    "warp": ("the batch engine (MuJoCo Warp): fidelity and speed",
             lambda docs, rounds: bench_warp.measure()),
}


def _master_gp_and_files_s(evolve: dict) -> float:
    """The master's CPU per generation outside dispatch: late in a long run, files
    included, where measured (older results: the GP alone)."""
    long_run = evolve.get("master_cpu_long_run")
    return long_run["last_10_s"] if long_run else evolve["master_cpu_s_per_generation_gp"]


def targets(results: dict) -> list[dict]:
    """Each target with its measured value (those whose sections were measured)."""
    physics, evolve, deap = (results.get(k) for k in ("physics", "evaluators", "deap"))
    if not (physics and evolve and deap):
        return []
    rates = evolve["evaluations_per_s"]
    generation_s = evolve["generation_s_2_zenoh_workers"]
    rss = max(evolve["worker_peak_rss_mb"].values())
    checks = [
        ("in-process evaluate / bare physics", physics["ratio_evaluate_to_bare"], 0.95),
        ("2 Zenoh workers / 1 Zenoh worker", rates["zenoh, 2 workers"] / rates["zenoh, 1 worker"],
         1.85),
        ("1 Zenoh worker / in process", rates["zenoh, 1 worker"] / rates["in process"], 0.95),
        ("2 Zenoh workers / DEAP + Pool(2)",
         rates["zenoh, 2 workers"] / deap["evaluations_per_s"], 1.0),
        ("master CPU per generation / generation time (target <= 2%)",
         (_master_gp_and_files_s(evolve)
          + evolve["master_cpu_s_per_generation_dispatch"]) / generation_s, 0.02),
        ("worker peak RSS, MB (target <= 200)", rss, 200.0),
    ]
    end = results.get("endtoend")
    if end:
        checks += [("snakebot evolve / mujoco.rollout on 2 threads, end to end",
                    end["evolve_to_rollout"], 0.95),
                   ("snakebot evolve / DEAP eaSimple + Pool(2), end to end",
                    end["evolve_to_deap"], 1.0)]
    dispatch = results.get("dispatch")
    thousand = [row["jobs_per_s"] for row in (dispatch or {}).get("rows", [])
                if row["workers"] == 1000]
    if thousand:
        checks.append(("genotypes/s through one master, 1,000 fake workers (best protocol)",
                       max(thousand), 16000.0))
    lower_is_better = {"master CPU per generation / generation time (target <= 2%)",
                       "worker peak RSS, MB (target <= 200)"}
    return [{"what": w, "value": v, "target": t,
             "met": v <= t if w in lower_is_better else v >= t} for w, v, t in checks]


def main() -> int:
    """Measure, check the targets, write bench/results.json (and the page if asked)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--only", default="",
                        help=f"comma-separated sections, merged into the last results "
                             f"({', '.join(SECTIONS)})")
    parser.add_argument("--docs", action="store_true",
                        help="also rewrite docs/benchmarks.md (else: make bench-docs)")
    args = parser.parse_args()
    chosen = [name.strip() for name in args.only.split(",") if name.strip()] or list(SECTIONS)
    unknown = sorted(set(chosen) - set(SECTIONS))
    if unknown:
        parser.error(f"unknown section(s) {', '.join(unknown)} (known: {', '.join(SECTIONS)})")
    results_path = ROOT / "bench" / "results.json"
    results = (json.loads(results_path.read_text())
               if args.only and results_path.exists() else {})
    documents = benchmark_documents(200)
    for number, name in enumerate(chosen, start=1):
        title, measure = SECTIONS[name]
        print(f"{number}/{len(chosen)} {title} ...", file=sys.stderr, flush=True)
        results[name] = measure(documents, args.rounds)
    today = datetime.date.today().isoformat()
    measured_on = results.setdefault("measured_on", {})
    for name in SECTIONS:  # results of before this field: the day of their whole run
        if name in results and name not in measured_on and "date" in results:
            measured_on[name] = results["date"]
    measured_on.update({name: today for name in chosen})
    results.update({
        "date": today if set(chosen) == set(SECTIONS) else results.get("date", today),
        "rounds": args.rounds,
        "machine": {"cpu": cpu_model(), "cores": os.cpu_count(),
                    "python": platform.python_version(), "mujoco": mujoco.__version__,
                    "zenoh": getattr(zenoh, "__version__", "1.x")},
    })
    if "evaluators" in results:
        results["projected_80_generation_run_s"] = (
            GENERATIONS * results["evaluators"]["generation_s_2_zenoh_workers"])
    results["targets"] = targets(results)
    results_path.parent.mkdir(exist_ok=True)
    results_path.write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {results_path}", file=sys.stderr)
    for line in report.slowed_host_lines(results):
        print(line, file=sys.stderr)
    optional = ("dispatch", "solver", "solver-pile", "endtoend", "referee", "warp")
    if all(k in results for k in SECTIONS if k not in optional):
        page = report.render(results)
        print(page)
        if args.docs:
            report.PAGE.write_text(page + "\n")
            print(f"wrote {report.PAGE}", file=sys.stderr)
    else:
        print(json.dumps({k: results[k] for k in chosen}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
