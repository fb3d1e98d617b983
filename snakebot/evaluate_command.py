"""``snakebot evaluate FILE.xml``: simulate one genotype and say how far and which way it went."""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from snakebot.common.config import Config, ConfigError
from snakebot.common.gait import GaitMeasures
from snakebot.common.result import EvalResult
from snakebot.common.worlds import WORLDS
from snakebot.options import (
    Override,
    add_config_options,
    config_from_args,
    output_file_problem,
    use_the_runs_config,
)
from snakebot.problems import PROBLEMS, Problem, problem_named, problem_of_document
from snakebot.worker.side import WorkerModels, evaluate_document

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


def add_parser(commands: argparse._SubParsersAction) -> None:
    """Register the ``evaluate`` subcommand."""
    parser = commands.add_parser(
        "evaluate", help="simulate one genotype and print its fitness",
        description="Simulate one genotype (an XML file) for one trial and print fitness, "
                    "displacement, heading and status. Exit status: 0 ok, 1 the trial "
                    "failed (unstable, timeout), 2 bad input.")
    parser.add_argument("file", type=Path, metavar="FILE.xml",
                        help="genotype document ('-' reads standard input)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--forward", action="store_true",
                        help="count only displacement along the head direction")
    parser.add_argument("--trajectory", type=Path, metavar="OUT.csv",
                        help="write the centre-of-mass path (one row per control step)")
    parser.add_argument("--env", metavar="NAME",
                        help=f"world: {', '.join(WORLDS)} (sim.env)")
    parser.add_argument("--damage", metavar="SPEC",
                        help="damage, e.g. spread:4, dead:3+7, frozen:5, tail-frozen:6 "
                             "(sim.damage)")
    parser.add_argument("--problem", choices=list(PROBLEMS), default="",
                        help="the genotype's problem (default: from its root element: "
                             "<genotype> the Snakebot, <cpg> the hexapod)")
    add_config_options(parser)
    parser.set_defaults(run=run)


def _read(path: Path) -> bytes:
    if str(path) == "-":
        return sys.stdin.buffer.read()
    return path.read_bytes()


def write_trajectory(path: Path, result: EvalResult, control_dt: float) -> None:
    """Write the centre-of-mass path (the hexapod's: its body's) as CSV: step, time_s,
    x_m, y_m, z_m."""
    com = result.com_path if result.com_path is not None else np.empty((0, 3))
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["step", "time_s", "x_m", "y_m", "z_m"])
        for step, (x, y, z) in enumerate(com):
            writer.writerow([step, f"{step * control_dt:.6g}", f"{x:.6f}", f"{y:.6f}",
                             f"{z:.6f}"])


def gait_lines(gait: GaitMeasures) -> str:
    """The gait measures as indented lines for people (see docs/gaits.md)."""
    cost = "-" if gait.cost_of_transport is None else f"{gait.cost_of_transport:.2f}"
    return "\n".join([
        f"  gait          {gait.gait:>10}  (sidewinding index {gait.sidewinding_index:.2f}: "
        f"1 = across the body)",
        f"  body          elongation {gait.elongation:.2f}, elongated {gait.elongated_share:.0%}"
        f" of the time, self-overlap {gait.self_overlap:.0%}, turned over "
        f"{gait.roll_turns:.1f} times",
        f"  ground        {gait.ground_contacts:.1f} segments touching, airborne "
        f"{gait.airborne_share:.0%}, highest lift {gait.max_lift_m:.2f} m",
        f"  effort        {gait.power_w:.1f} W mechanical, cost of transport {cost}",
    ])


def _with_snakebot_flags(args: argparse.Namespace, config: Config, problem: Problem) -> Config:
    """The config with ``--forward``, ``--env`` and ``--damage`` applied: the Snakebot's
    ``[sim]`` options, refused for a program of another problem (never quietly dropped).

    Raises:
        ConfigError: For a flag the problem has no use for, or a value ``[sim]`` refuses.
    """
    flags = {"forward_only": True if args.forward else None, "env": args.env,
             "damage": args.damage}
    given = {key: value for key, value in flags.items() if value is not None}
    if not given:
        return config
    if problem.settings_section != "sim":
        names = ", ".join(f"--{'forward' if k == 'forward_only' else k}" for k in given)
        raise ConfigError(f"{names}: the Snakebot's options ([sim]); this program is problem "
                          f"{problem.name}'s ([{problem.settings_section}])")
    try:
        return config.with_section("sim", dataclasses.replace(config.sim, **given))
    except ValueError as exc:
        raise ConfigError(str(exc)) from None


def _print_human(result: EvalResult, name: str, settings: Any) -> None:
    print(f"{name}: {result.status.value}")
    print(f"  trial         {settings.describe_trial()}")
    if result.ok:
        print(f"  fitness       {result.fitness:10.2f}")
        print(f"  displacement  {result.displacement_m:10.3f} m")
        print(f"  heading       {result.heading_deg:10.1f} deg  (to the initial head direction)")
        if result.gait is not None:
            print(gait_lines(result.gait))
        elif "distance_in" in result.facts:  # the hexapod
            facts = result.facts
            print(f"  walked        {facts['distance_in']:10.1f} in {facts['direction']}, "
                  f"turned {facts['turn_deg']:.1f} deg")
            print(f"  gait          {facts['gait']:>10}  (the legs' phase pattern)")
            phases = [f"{key[6:8]} {value:.0f}" for key, value in facts.items()
                      if key.startswith("phase_")]
            if phases:
                print(f"  swing phases  {', '.join(phases)} deg (relative to L1)")
            if "feet_down" in facts:
                print(f"  support       {facts['feet_down']:10.1f} feet on the ground (mean)")
        elif "ctrl_cost" in result.facts:  # a user's robot
            facts = result.facts
            ended = (f", fell at {facts['unhealthy_at_s']:.2f} s"
                     if "unhealthy_at_s" in facts else "")
            print(f"  gait          {facts['gait']:>10}  (healthy {facts['healthy_s']:.2f} s"
                  f"{ended}; control cost {facts['ctrl_cost']:.3g})")
        elif "oscillator_score" in result.facts:
            print(f"  oscillator    {result.facts['oscillator_score']:10.0f}  (Table 1 score)")
    else:
        print(f"  error         {result.error}")
    print(f"  simulated     {result.sim_seconds:10.2f} s in {result.wall_seconds:.3f} s wall")


def run(args: argparse.Namespace) -> int:
    """Evaluate the file named on the command line."""
    if args.file != Path("-"):
        use_the_runs_config(args, args.file, "evaluate")
    named = [Override("problem", "name", args.problem)] if args.problem else []
    try:
        config = config_from_args(args, named)
    except ConfigError as exc:
        print(f"snakebot evaluate: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.trajectory is not None and (why := output_file_problem(args.trajectory)):
        print(f"snakebot evaluate: cannot write --trajectory: {why}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        text = _read(args.file)
    except OSError as exc:
        print(f"snakebot evaluate: cannot read {args.file}: {exc.strerror}", file=sys.stderr)
        return EXIT_BAD_INPUT
    problem = (problem_named(args.problem) if args.problem
               else problem_of_document(text, config.problem.name))
    try:
        config = _with_snakebot_flags(args, config, problem)
    except ConfigError as exc:
        print(f"snakebot evaluate: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    settings = problem.settings(config)
    result = evaluate_document(text, problem, settings, WorkerModels(), config.genotype)
    if args.trajectory is not None and result.com_path is not None:
        write_trajectory(args.trajectory, result, settings.control_dt)
    if args.json:
        print(json.dumps(result.summary()))
    else:
        _print_human(result, str(args.file), settings)
    if result.status.value == "invalid_genotype":
        if not args.json:
            print(f"snakebot evaluate: {args.file}: {result.error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return EXIT_OK if result.ok else EXIT_FAILED
