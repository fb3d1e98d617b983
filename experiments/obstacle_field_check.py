"""How long does each obstacle run's best program stay among the boxes? Simulate the best
program of every ``obstacles-N`` run and report when its centre of mass leaves the field of
boxes (a square of 8 x 8 m about the start) and how far it had come by then.

Usage (from the repository's root)::

    python experiments/obstacle_field_check.py [RESULTS]

``RESULTS`` defaults to ``docs/experiments/incremental-splits/results``. A program that
leaves the field early makes the rest of its trial on open ground, so its fitness says more
about its speed on flat ground than about getting past obstacles; its speed among the boxes
(the distance at the exit over the time it took) says how much the boxes slowed it.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

import snakebot
from snakebot.common.config import load_config
from snakebot.common.worlds import OBSTACLE_FIELD_HALF_SIZE

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "docs" / "experiments" / "incremental-splits" / "results"


def field_exit(com_path: np.ndarray, times: np.ndarray,
               half_size: float = OBSTACLE_FIELD_HALF_SIZE) -> tuple[float | None, float]:
    """When the centre of mass first leaves the square field, and its distance from the
    start (in the ground plane) then.

    Args:
        com_path: Centre of mass, (rows, 3).
        times: Each row's time, seconds.
        half_size: The field's half side, metres, about the start.

    Returns:
        The time (``None`` when it never leaves) and the distance from the start at that
        time (at the trial's end when it never leaves), metres.
    """
    outside = np.flatnonzero(np.abs(com_path[:, :2]).max(axis=1) > half_size)
    row = int(outside[0]) if outside.size else com_path.shape[0] - 1
    distance = float(np.linalg.norm(com_path[row, :2] - com_path[0, :2]))
    return (float(times[row]) if outside.size else None), distance


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, nargs="?", default=RESULTS)
    args = parser.parse_args()
    print("| case | seed | fitness | gait | distance in the trial (m) | mean speed (m/s) | "
          "leaves the field at (s) | distance then (m) | speed among the boxes (m/s) |\n"
          "|---|---|---|---|---|---|---|---|---|")
    for case in sorted(args.results.glob("obstacles-*"), key=lambda p: int(p.name.split("-")[1])):
        sim = dataclasses.replace(load_config(case / "config.toml").sim, env="obstacles")
        for summary in sorted(case.glob("seed-*.json"), key=lambda p: int(p.stem.split("-")[1])):
            best = json.loads(summary.read_text(encoding="utf-8"))["best"]
            program = summary.with_name(f"{summary.stem}.best.xml")
            gait = snakebot.gait(program.read_text(encoding="utf-8"), sim)
            left_at, distance = field_exit(gait.com_path, gait.times)
            end = float(np.linalg.norm(gait.com_path[-1, :2] - gait.com_path[0, :2]))
            inside_s = float(gait.times[-1]) if left_at is None else left_at
            print(f"| {case.name} | {summary.stem.split('-')[1]} | {best['fitness']:.1f} | "
                  f"{best['gait']['gait']} | {end:.2f} | {end / gait.times[-1]:.2f} | "
                  f"{'-' if left_at is None else f'{left_at:.1f}'} | {distance:.2f} | "
                  f"{distance / inside_s:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
