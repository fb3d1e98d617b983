"""Is a program's escape from the rising pen physically possible? Simulate it at a wall
height and report how deep any segment sinks into a wall, how high the snake rises, and where
its centre of mass ends.

Usage (from the repository's root)::

    python experiments/pen_escape_check.py PROGRAM.xml --config CONFIG.toml --quarters 13

A segment sinking by more than a few millimetres (MuJoCo's contacts are soft) would mean the
snake passed through a wall rather than over it.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

import snakebot
from snakebot.common.config import load_config
from snakebot.common.worlds import PEN_HALF_SIZE, WORLDS
from snakebot.common.worlds import PEN_WALL_HALF_THICKNESS as WALL_HALF_THICKNESS


def deepest_sinking(segments: np.ndarray, height: float, radius: float) -> float:
    """The deepest any segment centre's sphere reaches into the pen's four walls, metres.

    Args:
        segments: Segment centres, (steps, segments, 3).
        height: The walls' height.
        radius: A segment's radius.
    """
    inner, outer = PEN_HALF_SIZE - WALL_HALF_THICKNESS, PEN_HALF_SIZE + WALL_HALF_THICKNESS
    deepest = 0.0
    for axis, other in ((0, 1), (1, 0)):
        for sign in (1, -1):
            low, high = sorted((sign * inner, sign * outer))
            across = np.maximum(np.maximum(low - segments[..., axis],
                                           segments[..., axis] - high), 0)
            along = np.maximum(np.abs(segments[..., other]) - outer, 0)
            up = np.maximum(np.maximum(-segments[..., 2], segments[..., 2] - height), 0)
            distance = np.sqrt(across ** 2 + along ** 2 + up ** 2)
            inside = distance == 0  # the centre itself is in the wall: deeper than a radius
            deepest = max(deepest, float(np.where(inside, radius + WALL_HALF_THICKNESS,
                                                  radius - distance).max()))
    return deepest


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("program", type=Path)
    parser.add_argument("--config", type=Path, required=True)
    parser.add_argument("--quarters", type=int, required=True, help="wall height, quarter D")
    args = parser.parse_args()
    sim = dataclasses.replace(load_config(args.config).sim, env="pen",
                              pen_height_quarters=args.quarters)
    gait = snakebot.gait(args.program.read_text(encoding="utf-8"), sim)
    height = args.quarters * sim.diameter / 4
    sinking = deepest_sinking(gait.segment_paths, height, sim.diameter / 2)
    end = gait.com_path[-1]
    left = WORLDS["pen"].facts(gait.com_path, sim)["left_pen"]
    print(f"status {gait.status.value}; walls {height:.3f} m; deepest a segment sinks into a "
          f"wall {sinking * 1000:.1f} mm; highest segment {gait.segment_paths[..., 2].max():.3f}"
          f" m; centre of mass ends at ({end[0]:.3f}, {end[1]:.3f}, {end[2]:.3f}) m, "
          f"{'outside' if left else 'inside'} the pen")
    return 0


if __name__ == "__main__":
    sys.exit(main())
