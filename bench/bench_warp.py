"""The batch engine (MuJoCo Warp) against the CPU engine: fidelity and speed.

Fidelity: 200 random programs (the engine's fixed-seed initial population) and the 51
evolved programs labelled by eye (docs/experiments/gait-check/: best-of-run and top
programs of every gait class), each a whole 16 s trial on the calibrated robot
(configs/paper.toml) on flat ground, on both engines: Spearman's rank correlation of
fitness, the largest relative difference, the share of gait classes that agree, the
trials unstable on either side; beside them, the CPU engine against itself with float32
controls and with its state rounded to float32 every physics step (the trials' own chaos
under float32's errors: the floor a float32 engine meets). Speed: 16 s-equivalent trials
per second against the number of worlds on whatever device Warp finds (the device named),
beside the CPU engine on one core in the same run.

Usage::

    python bench/bench_warp.py [--device cpu] [--worlds 16,64,256] [--trial-s 2]
                               [--skip-fidelity] [--skip-controls] [--sweep] [--docs]
                               [--out bench/warp.json]

(``make bench ONLY=warp`` runs it as a section of bench/run_all.py with the defaults.)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "experiments"))

from snakebot.analysis.stats import rank_correlation  # noqa: E402
from snakebot.common.compiler import compile_genotype  # noqa: E402
from snakebot.common.config import load_config  # noqa: E402
from snakebot.common.genotype import Genotype  # noqa: E402
from snakebot.common.gp_config import GPConfig  # noqa: E402
from snakebot.common.result import EvalResult  # noqa: E402
from snakebot.common.sim_config import SimConfig  # noqa: E402
from snakebot.master import engine as gp_engine  # noqa: E402
from snakebot.worker.control import control_table  # noqa: E402
from snakebot.worker.evaluate import evaluate_genotype  # noqa: E402
from snakebot.worker.model import ModelCache  # noqa: E402
from snakebot.worker.trial import TableController  # noqa: E402

RANDOM = 200
RANK_GOAL = 0.95  # issue 55: Spearman's rank correlation on the calibrated robot, flat ground


def calibrated() -> SimConfig:
    """The calibrated robot on flat ground, 16 s trials."""
    return load_config([ROOT / "configs" / "paper.toml"]).sim


def random_programs(count: int = RANDOM, seed: int = 2024) -> list[Genotype]:
    """The engine's fixed-seed initial population (ramped half-and-half)."""
    gp = GPConfig(population=max(count, RANDOM))  # a population the default elites fit
    return list(gp_engine.ask(gp_engine.init(gp), gp, np.random.default_rng(seed)))[:count]


def evolved_programs() -> list[tuple[Genotype, str]]:
    """The programs labelled by eye (issue 51), with the label a person gave each."""
    import csv

    import gait_check

    labels = {row["id"]: row["label"] for row in
              csv.DictReader((ROOT / "docs/experiments/gait-check/labels.csv").open())}
    chosen = []
    for number, (_, item) in enumerate(gait_check._all(), start=1):
        if str(number) in labels:
            chosen.append((gait_check._program(item), labels[str(number)]))
    return chosen


def compare(cpu: list[EvalResult], warp: list[EvalResult]) -> dict[str, Any]:
    """The fidelity figures of one set of programs."""
    both = [i for i, (c, w) in enumerate(zip(cpu, warp, strict=True)) if c.ok and w.ok]
    fc = [cpu[i].fitness for i in both]
    fw = [warp[i].fitness for i in both]
    relative = [abs(w - c) / max(abs(c), 1.0) for c, w in zip(fc, fw, strict=True)]
    gaits = [i for i in both if cpu[i].gait is not None and warp[i].gait is not None]
    agree = sum(1 for i in gaits if cpu[i].gait.gait == warp[i].gait.gait)
    worst = int(np.argmax(relative)) if relative else None
    return {
        "n": len(cpu), "compared": len(both),
        "spearman": round(rank_correlation(fc, fw), 4) if len(both) > 2 else None,
        "max_relative_difference": round(max(relative), 4) if relative else None,
        "max_relative_at": ({"cpu": round(fc[worst], 3), "warp": round(fw[worst], 3)}
                            if worst is not None else None),
        "median_relative_difference": round(float(np.median(relative)), 5) if relative else None,
        "share_within_5_percent": round(float(np.mean(np.asarray(relative) <= 0.05)), 3)
        if relative else None,
        "gait_agreement": round(agree / len(gaits), 3) if gaits else None,
        "unstable_cpu": sum(1 for r in cpu if r.status.value == "unstable"),
        "unstable_warp": sum(1 for r in warp if r.status.value == "unstable"),
        "refused_warp": sum(1 for r in warp if r.status.value == "refused"),
    }


def rounded_cpu(genotype: Genotype, sim: SimConfig, models: ModelCache) -> EvalResult:
    """The CPU engine's trial of a program whose control table is rounded to float32 (the
    batch engine's controls): how far the trial itself moves for a change that small."""
    from snakebot.worker.evaluate import score_outcome
    from snakebot.worker.trial import run_trial

    snake = models.get(sim)
    table = control_table(compile_genotype(genotype), sim).astype(np.float32).astype(float)
    started = time.monotonic()
    outcome = run_trial(snake, sim, TableController(table))
    return score_outcome(outcome, snake, sim, time.monotonic() - started)


def float32_state_cpu(genotype: Genotype, sim: SimConfig, models: ModelCache) -> EvalResult:
    """The CPU engine's trial with its state (positions, velocities, the solver's warm
    start) rounded to float32 at every physics step, through MuJoCo's control callback:
    errors of float32's size injected as the batch engine's float32 state and arithmetic
    inject them, so the trial's own chaos under them is the floor any float32 engine meets.
    """
    from snakebot.worker.evaluate import score_outcome

    snake = models.get(sim)
    started = time.monotonic()
    outcome = _float32_state_trial(snake, sim, control_table(compile_genotype(genotype), sim))
    return score_outcome(outcome, snake, sim, time.monotonic() - started)


def _float32_state_trial(snake: Any, sim: SimConfig, table: np.ndarray) -> Any:
    """The trial of ``table`` stepped with its state rounded to float32 every physics step
    (MuJoCo's control callback is global: it is put back afterwards)."""
    import mujoco

    from snakebot.worker.trial import step_through

    def rounded(model: Any, data: Any) -> None:
        for values in (data.qpos, data.qvel, data.qacc_warmstart):
            values[:] = values.astype(np.float32)

    mujoco.set_mjcb_control(rounded)
    try:
        return step_through(snake, sim, TableController(table))
    finally:
        mujoco.set_mjcb_control(None)


DIVERGENCE_AT_S = (0.04, 0.4, 1.0, 2.0, 4.0, 8.0, 12.0, 16.0)  # simulated seconds


def divergence(engine: Any, sim: SimConfig, count: int = 6) -> dict[str, Any]:
    """When the engines part: the distance between the centres of mass of the CPU trial
    and the batch engine's (and the float32-state CPU trial's) over time, for the first
    ``count`` evolved programs; the median over them at each time of DIVERGENCE_AT_S."""
    from snakebot.worker.trial import roll_out

    models = ModelCache()
    snake = models.get(sim)
    tables = np.stack([control_table(compile_genotype(g), sim)
                       for g, _ in evolved_programs()[:count]])
    warp = engine.run_tables(snake, sim, tables)
    at = [round(t / sim.control_dt) for t in DIVERGENCE_AT_S]
    apart: dict[str, list[list[float]]] = {"warp": [], "cpu_float32_state": []}
    for table, batch in zip(tables, warp, strict=True):
        cpu = roll_out(snake, sim, table)
        if cpu is None:  # MuJoCo warned: no rollout reference for this one
            continue
        state = _float32_state_trial(snake, sim, table)
        for name, path in (("warp", batch.com_path), ("cpu_float32_state", state.com_path)):
            gap = np.linalg.norm(path - cpu.com_path, axis=1)
            apart[name].append([float(gap[i]) for i in at])
    return {"programs": len(apart["warp"]), "seconds": list(DIVERGENCE_AT_S),
            **{name: [float(np.median(column)) for column in zip(*rows, strict=True)]
               for name, rows in apart.items()}}


def fidelity(engine: Any, sim: SimConfig, controls: bool = True) -> dict[str, Any]:
    """Random and evolved programs on both engines, whole trials; and, with ``controls``,
    the CPU engine against itself with float32-rounded controls, and with its state rounded
    to float32 every physics step (the chaos of the trials themselves: the same on every
    machine, so a device check may leave them out)."""
    models = ModelCache()
    sets = {"random": random_programs(), "evolved": [g for g, _ in evolved_programs()]}
    out: dict[str, Any] = {}
    every_cpu: list[EvalResult] = []
    every_warp: list[EvalResult] = []
    every_rounded: list[EvalResult] = []
    every_state: list[EvalResult] = []
    for name, programs in sets.items():
        started = time.monotonic()
        cpu = [evaluate_genotype(g, sim, models) for g in programs]
        cpu_s = time.monotonic() - started
        warp: list[EvalResult] = []
        started = time.monotonic()
        for first in range(0, len(programs), engine.capacity):
            warp += engine.evaluate(programs[first:first + engine.capacity], sim, models)
        warp_s = time.monotonic() - started
        out[name] = {**compare(cpu, warp), "cpu_s": round(cpu_s, 2), "warp_s": round(warp_s, 2)}
        if controls:
            rounded = [rounded_cpu(g, sim, models) for g in programs]
            state = [float32_state_cpu(g, sim, models) for g in programs]
            out[name] |= {"cpu_float32_controls": compare(cpu, rounded),
                          "cpu_float32_state": compare(cpu, state)}
            every_rounded += rounded
            every_state += state
        print(f"  fidelity {name}: {out[name]}", file=sys.stderr, flush=True)
        every_cpu += cpu
        every_warp += warp
    out["all"] = compare(every_cpu, every_warp)
    if controls:
        out["all"] |= {"cpu_float32_controls": compare(every_cpu, every_rounded),
                       "cpu_float32_state": compare(every_cpu, every_state)}
    out["goal_spearman"] = RANK_GOAL
    out["goal_met"] = bool(out["all"]["spearman"] is not None
                           and out["all"]["spearman"] >= RANK_GOAL)
    return out


def speed(engine: Any, sim: SimConfig, worlds: list[int], trial_s: float,
          cpu_reference: bool = True) -> dict[str, Any]:
    """Trials per second against worlds (16 s-equivalent: physics steps / 2,000); with
    ``cpu_reference``, the CPU engine's on one core beside them."""
    short = dataclasses.replace(sim, duration=trial_s)
    models = ModelCache()
    snake = models.get(short)
    programs = random_programs(max(worlds))
    tables = np.stack([control_table(compile_genotype(g), short) for g in programs])
    steps_per_16s = calibrated().control_steps * calibrated().substeps
    rows = []
    for count in worlds:
        engine.run_tables(snake, short, tables[:count])  # allocation (and any compile) first
        started = time.monotonic()
        engine.run_tables(snake, short, tables[:count])
        seconds = time.monotonic() - started
        world_steps = count * short.control_steps * short.substeps
        rows.append({"worlds": count, "seconds": round(seconds, 3),
                     "world_steps_per_s": round(world_steps / seconds, 1),
                     "trials_16s_per_s": round(world_steps / seconds / steps_per_16s, 3)})
        print(f"  speed {rows[-1]}", file=sys.stderr, flush=True)
    if not cpu_reference:
        return {"trial_s": trial_s, "rows": rows}
    started = time.monotonic()
    cpu_programs = programs[:20]
    for genotype in cpu_programs:
        evaluate_genotype(genotype, sim, models)
    cpu_trials_per_s = len(cpu_programs) / (time.monotonic() - started)
    return {"trial_s": trial_s, "rows": rows,
            "cpu_engine_trials_16s_per_s_one_core": round(cpu_trials_per_s, 3)}


# Solver settings of the batch engine's device copy tried by --sweep (the CPU engine keeps
# its own: Newton, 100 iterations, 50 line-search iterations, tolerance 1e-8).
CANDIDATES: dict[str, dict[str, float]] = {
    "as the CPU model": {},
    "iterations x2": {"iterations": 200, "ls_iterations": 100},
    "tolerance 1e-6": {"tolerance": 1e-6},
}


def sweep(device: str = "") -> dict[str, Any]:
    """The random programs' fidelity under each candidate solver setting (the CPU trials
    computed once)."""
    from snakebot.worker.warp_engine import WarpEngine

    sim, models = calibrated(), ModelCache()
    programs = random_programs()
    cpu = [evaluate_genotype(g, sim, models) for g in programs]
    rows = {}
    for name, solver in CANDIDATES.items():
        engine = WarpEngine(capacity=len(programs), device=device, solver=solver)
        started = time.monotonic()
        warp = engine.evaluate(programs, sim, models)
        rows[name] = {**compare(cpu, warp), "solver": solver,
                      "warp_s": round(time.monotonic() - started, 1)}
        print(f"  sweep {name}: {rows[name]}", file=sys.stderr, flush=True)
    return {"device": WarpEngine(1, device).name, "programs": "random", "rows": rows}


def measure(device: str = "", worlds: list[int] | None = None, trial_s: float | None = None,
            with_fidelity: bool = True, controls: bool = True) -> dict[str, Any]:
    """Both measurements on one device (the bench section's entry)."""
    from snakebot.worker.warp_engine import WarpEngine, unavailable

    reason = unavailable()
    if reason:
        return {"skipped": reason}
    capacity = max(worlds or [256])
    engine = WarpEngine(capacity=max(capacity, 256), device=device)
    on_cpu = engine.device.alias == "cpu"
    worlds = worlds or ([16, 64, 256] if on_cpu else [256, 1024, 4096, 8192])
    trial_s = trial_s or (2.0 if on_cpu else 16.0)
    sim = calibrated()
    started = time.monotonic()
    compile_s = engine.warm(sim)
    result: dict[str, Any] = {"device": engine.name, "kernels_s": round(compile_s, 1),
                              "speed": speed(engine, sim, worlds, trial_s),
                              "graphs": engine.graphs}
    if engine.graphs:  # the same worlds, each step's kernels launched one by one
        launched = WarpEngine(capacity=engine.capacity, device=device, graphs=False)
        result["speed_without_graphs"] = speed(launched, sim, worlds, trial_s,
                                               cpu_reference=False)
    if with_fidelity:
        result["fidelity"] = fidelity(engine, sim, controls)
        result["divergence"] = divergence(engine, sim)
    result["seconds"] = round(time.monotonic() - started, 1)
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--device", default="", help="a Warp device (default: Warp's own)")
    parser.add_argument("--worlds", default="", help="comma-separated world counts")
    parser.add_argument("--trial-s", type=float, default=None,
                        help="trial length for the speed rows (default: 2 on CPU, 16 else)")
    parser.add_argument("--skip-fidelity", action="store_true")
    parser.add_argument("--skip-controls", action="store_true",
                        help="leave out the CPU-against-CPU controls (the same on any device)")
    parser.add_argument("--sweep", action="store_true",
                        help="also the solver candidates' fidelity on the random programs")
    parser.add_argument("--out", default="", help="also write the figures to this JSON file")
    parser.add_argument("--docs", action="store_true",
                        help="also write its section of docs/benchmarks.md")
    args = parser.parse_args()
    worlds = [int(w) for w in args.worlds.split(",") if w.strip()] or None
    result = measure(args.device, worlds, args.trial_s, not args.skip_fidelity,
                     not args.skip_controls)
    if args.sweep and "skipped" not in result:
        result["sweep"] = sweep(args.device)
    text = json.dumps(result, indent=2)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n")
    if args.docs:
        write_section(result)
    return 0


def write_section(result: dict[str, Any]) -> None:
    """Put this measurement's section into docs/benchmarks.md (in place of the last one,
    else before "Levers tried and not adopted")."""
    from bench import report

    page = report.PAGE.read_text()
    section = "\n".join(report.warp_lines(result)).rstrip("\n") + "\n\n"
    if report.WARP_HEADING in page:
        start = page.index(report.WARP_HEADING)
        end = page.find("\n## ", start + 1)
        page = page[:start] + section + (page[end + 1:] if end >= 0 else "")
    else:
        anchor = page.index("## Levers tried and not adopted")
        page = page[:anchor] + section + page[anchor:]
    report.PAGE.write_text(page)
    print(f"wrote {report.PAGE}", file=sys.stderr)


if __name__ == "__main__":
    raise SystemExit(main())
