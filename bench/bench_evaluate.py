"""Benchmark: ``evaluate`` in process against bare MuJoCo physics on the same trials.

For the same model, trial length and genotypes (the hand-written sidewinder plus fixed-seed
random programs), it measures, in one process and interleaved over several rounds:

1. bare physics: precomputed control tables stepped with a plain ``mj_step`` loop;
2. ``mujoco.rollout`` of the same tables (MuJoCo's own C loop, recording nothing: the
   states and sensors it can return cost it about 1.5% more);
3. ``snakebot.worker.evaluate.evaluate_xml`` from XML text (parse, validate, compile,
   simulate, score).

Methods are interleaved genotype by genotype in a rotating order and timed in CPU seconds
of this process (pinned to one core); each method's best round is reported. It prints
physics steps/s and evaluations/s of each, and the ratio of (3) to the faster of (1) and
(2). Results also go to ``bench/out/evaluate.json``.

With ``--instructions`` it also counts instructions per trial of (1) and (3) under valgrind's
callgrind: a figure that the load of a shared machine cannot disturb.

Usage: ``python bench/bench_evaluate.py [--genotypes N] [--rounds R] [--instructions]``
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.genotypes import benchmark_documents  # noqa: E402
from snakebot.common.compiler import compile_genotype  # noqa: E402
from snakebot.common.genotype import parse  # noqa: E402
from snakebot.common.sim_config import SimConfig  # noqa: E402
from snakebot.worker.control import control_table  # noqa: E402
from snakebot.worker.evaluate import evaluate_xml  # noqa: E402
from snakebot.worker.model import ModelCache  # noqa: E402


def genotypes(count: int) -> list[str]:
    """The benchmark's genotype texts (see bench/genotypes.py)."""
    return benchmark_documents(count)


def bare_loop(model: mujoco.MjModel, data: mujoco.MjData, table: np.ndarray,
              substeps: int) -> None:
    """Step one precomputed table with a plain mj_step loop."""
    mujoco.mj_resetData(model, data)
    ctrl = data.ctrl
    for row in table:
        ctrl[:] = row
        mujoco.mj_step(model, data, substeps)


def bare_rollout(runner: rollout.Rollout, model: mujoco.MjModel, data: mujoco.MjData,
                 state0: np.ndarray, control: np.ndarray) -> None:
    """Run one precomputed (1, steps, nu) control array through mujoco.rollout, recording
    no state and no sensor (the bare physics)."""
    runner.rollout([model], [data], state0[None], control, skip_checks=True,
                   nstep=control.shape[1], initial_warmstart=None, state=None, sensordata=None)


def _instructions_child(mode: str, index: int, repeats: int) -> None:
    """Run one method ``repeats`` times under valgrind (``none`` = start-up only)."""
    sim, models = SimConfig(), ModelCache()
    snake = models.get(sim)
    text = genotypes(200)[index]
    table = control_table(compile_genotype(parse(text)), sim)
    data = mujoco.MjData(snake.model)
    evaluate_xml(text, sim, models)  # warm caches in every mode alike
    bare_loop(snake.model, data, table, sim.substeps)
    for _ in range(repeats if mode != "none" else 0):
        if mode == "bare":
            bare_loop(snake.model, data, table, sim.substeps)
        else:
            evaluate_xml(text, sim, models)


def instruction_counts(genotype_index: int = 8, repeats: int = 3) -> dict[str, int]:
    """Instructions of bare stepping and of evaluate, counted by callgrind (noise-free).

    Returns:
        Instructions per trial of each method (start-up subtracted).
    """
    counts = {}
    for mode in ("none", "bare", "eval"):
        out = ROOT / "bench" / "out" / f"callgrind.{mode}"
        proc = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", sys.executable,
             __file__, "--child", mode, str(genotype_index), str(repeats)],
            capture_output=True, text=True, check=True)
        match = re.search(r"Collected : (\d+)", proc.stderr)
        counts[mode] = int(match.group(1)) if match else 0
    return {mode: (counts[mode] - counts["none"]) // repeats for mode in ("bare", "eval")}


def measure(count: int = 200, rounds: int = 3) -> dict:
    """Bare physics, rollout and in-process evaluate on the same genotypes (one core).

    Returns:
        ``evaluations_per_s`` of each method and ``ratio_evaluate_to_bare``.
    """
    pinned = None
    if hasattr(os, "sched_setaffinity"):
        pinned = os.sched_getaffinity(0)
        os.sched_setaffinity(0, {min(pinned)})  # one core: steadier numbers
    try:
        return _measure(count, rounds)
    finally:
        if pinned is not None:
            os.sched_setaffinity(0, pinned)


def _measure(count: int, rounds: int) -> dict:

    sim = SimConfig()
    models = ModelCache()
    snake = models.get(sim)
    texts = genotypes(count)
    tables = [control_table(compile_genotype(parse(t)), sim) for t in texts]
    steps_per_trial = sim.control_steps * sim.substeps
    n = len(texts)
    model, data = snake.model, mujoco.MjData(snake.model)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state0 = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state0, spec)
    controls = [np.repeat(t, sim.substeps, axis=0)[None] for t in tables]
    runner = rollout.Rollout(nthread=0)  # on this thread
    methods = {
        "mj_step loop": lambda i: bare_loop(model, data, tables[i], sim.substeps),
        "mujoco.rollout": lambda i: bare_rollout(runner, model, data, state0, controls[i]),
        "evaluate (in process)": lambda i: evaluate_xml(texts[i], sim, models),
    }
    names = list(methods)
    seconds: dict[str, list[float]] = {name: [] for name in names}
    for i in range(2):  # warm-up
        for name in names:
            methods[name](i)
    for round_index in range(rounds):
        spent = dict.fromkeys(names, 0.0)
        # Interleave per genotype, rotating the order, and count CPU time of this process:
        # slow drifts and time spent descheduled on a shared machine cancel out.
        for i in range(n):
            shift = (i + round_index) % len(names)
            for name in names[shift:] + names[:shift]:
                started = time.process_time()
                methods[name](i)
                spent[name] += time.process_time() - started
        for name in names:
            seconds[name].append(spent[name])
        print(f"round {round_index + 1}/{rounds}: "
              + ", ".join(f"{k} {v[-1]:.2f}s" for k, v in seconds.items()), file=sys.stderr)

    runner.close()
    # Best round of each method: the least disturbed by the rest of a shared machine.
    rates = {k: n / min(v) for k, v in seconds.items()}
    bare = max(rates["mj_step loop"], rates["mujoco.rollout"])
    return {"genotypes": n, "rounds": rounds, "steps_per_trial": steps_per_trial,
            "evaluations_per_s": rates,
            "physics_steps_per_s": {k: v * steps_per_trial for k, v in rates.items()},
            "ratio_evaluate_to_bare": rates["evaluate (in process)"] / bare,
            "mujoco": mujoco.__version__}


def main() -> int:
    """Run the benchmark and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--genotypes", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--instructions", action="store_true",
                        help="also count instructions per trial with valgrind (about 2 min)")
    parser.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        _instructions_child(args.child[0], int(args.child[1]), int(args.child[2]))
        return 0
    report = measure(args.genotypes, args.rounds)
    rates, n = report["evaluations_per_s"], report["genotypes"]
    print(f"\nSnakebot evaluate benchmark: {n} genotypes x {args.rounds} rounds, "
          f"{report['steps_per_trial']} physics steps per trial (MuJoCo {mujoco.__version__}, "
          f"{platform.processor() or platform.machine()})\n")
    print(f"| {'method':24} | {'physics steps/s':>15} | {'evaluations/s':>13} |")
    print(f"|{'-' * 26}|{'-' * 17}|{'-' * 15}|")
    for name, rate in rates.items():
        print(f"| {name:24} | {rate * report['steps_per_trial']:15,.0f} | {rate:13.2f} |")
    print(f"\nevaluate / bare physics (best of loop and rollout): "
          f"{report['ratio_evaluate_to_bare']:.3f}  (target >= 0.95)")
    out = ROOT / "bench" / "out"
    out.mkdir(parents=True, exist_ok=True)
    if args.instructions:
        if shutil.which("valgrind") is None:
            print("--instructions needs valgrind (apt-get install valgrind)", file=sys.stderr)
        else:
            counts = instruction_counts()
            report["instructions_per_trial"] = counts
            print(f"instructions per trial (callgrind, genotype 8): bare {counts['bare']:,}, "
                  f"evaluate {counts['eval']:,}, bare/evaluate "
                  f"{counts['bare'] / counts['eval']:.3f}")
    (out / "evaluate.json").write_text(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
