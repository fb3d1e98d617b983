"""Small read-only subcommands: ``snakebot schema``, ``show`` and ``model``."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

from snakebot.common.config import Config, ConfigError
from snakebot.common.genotype import GenotypeError
from snakebot.common.settings import Settings
from snakebot.evaluate_command import gait_lines
from snakebot.options import (
    add_config_options,
    config_from_args,
    output_file_problem,
    output_folder_problem,
    use_the_runs_config,
)
from snakebot.problems import PROBLEMS, Problem, problem_of_document
from snakebot.worker.side import WorkerModels, evaluate_document


def _at_least_one(text: str) -> int:
    """An argparse type: a whole number of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} frames: give at least 1")
    return value


def add_parsers(commands: argparse._SubParsersAction) -> None:
    """Register ``schema``, ``show`` and ``model``."""
    schema = commands.add_parser("schema", help="print the genotype XML Schema")
    schema.add_argument("--problem", choices=list(PROBLEMS), default="snakebot",
                        help="whose genotype: the Snakebot's <genotype> or the hexapod's <cpg>")
    schema.set_defaults(run=lambda args: _print(PROBLEMS[args.problem].schema_text()))
    show = commands.add_parser(
        "show", help="print a genotype as algebraic formulas (a CPG as its parameters)",
        description="Print GenH and GenV simplified (constants folded, trivial identities "
                    "removed). t = time (s), i = joint index from the head, ADF = GenH; "
                    "'/' is the protected division (1 when the divisor is below 1e-6). A "
                    "hexapod <cpg> document prints its decoded oscillator and coupling "
                    "parameters and its swing mapping.")
    show.add_argument("file", type=Path, metavar="FILE.xml")
    show.add_argument("--digits", type=int, default=6,
                      help="significant digits of constants (17 = exact)")
    show.add_argument("--measure", action="store_true",
                      help="also simulate it once (with --config/--set) and print its gait "
                           "measures and class")
    show.add_argument("--angles", type=Path, metavar="OUT.csv",
                      help="write its servo targets, one row per control step and one column "
                           "per actuator (radians; the control period in the first line), "
                           "under --config/--set: a table to drive a real robot or another "
                           "simulator")
    add_config_options(show)
    show.set_defaults(run=_run_show)
    report = commands.add_parser(
        "report", help="plots and an HTML page of one or more runs",
        description="Fitness convergence, program size, probability of success and "
                    "computational effort (several runs), per-island curves (island runs) "
                    "and the best gait seen from above, as PNG files and index.html. Given a "
                    "campaign's results folder: its cases side by side, with Clopper-Pearson "
                    "and bootstrap intervals, from the committed summaries alone.")
    report.add_argument("runs", nargs="+", type=Path, metavar="RUN_DIR")
    report.add_argument("--out", type=Path, default=Path("report"), help="report folder")
    report.add_argument("--target", type=float,
                        help="target fitness for success (default: the run's gp.target_fitness)")
    report.set_defaults(run=_run_report)
    replay = commands.add_parser(
        "replay", help="render a genotype's gait (gif, mp4, or a png strip)",
        description="Simulate the genotype and render it offscreen with MuJoCo's renderer "
                    "(EGL, else OSMesa; set MUJOCO_GL to choose). .gif and a .png strip of "
                    "--frames stills work as installed; .mp4 needs imageio-ffmpeg.")
    replay.add_argument("file", type=Path, metavar="FILE.xml")
    replay.add_argument("--out", type=Path, required=True, metavar="OUT.gif|mp4|png")
    replay.add_argument("--frames", type=_at_least_one, default=None,
                        help="still frames, evenly spaced (a strip; default 6 for .png)")
    replay.add_argument("--fps", type=float, default=12.5, help="frames per second of video")
    replay.add_argument("--width", type=int, default=480)
    replay.add_argument("--height", type=int, default=360)
    replay.add_argument("--cell", type=int, metavar="N",
                        help="FILE is a repertoire's archive.xml: replay the program of its "
                             "cell N")
    replay.add_argument("--traces", action="store_true",
                        help="draw the ground-contact traces seen from above to OUT.png "
                             "instead (the 2006 paper's Fig. 5b: a sidewinder leaves "
                             "separate parallel tracks, each laid while that part rests)")
    add_config_options(replay)
    replay.set_defaults(run=_run_replay)
    model = commands.add_parser("model", help="print the MJCF model of the robot")
    model.add_argument("--problem", choices=list(PROBLEMS), default="snakebot",
                       help="which robot: the Snakebot or the hexapod")
    add_config_options(model)
    model.set_defaults(run=_run_model)


def _print(text: str) -> int:
    sys.stdout.write(text if text.endswith("\n") else text + "\n")
    return 0


def _run_show(args: argparse.Namespace) -> int:
    try:
        text = args.file.read_bytes()
        problem = problem_of_document(text)
        genotype, metadata = problem.parse_document(text)
    except OSError as exc:
        print(f"snakebot show: cannot read {args.file}: {exc.strerror}", file=sys.stderr)
        return 2
    except GenotypeError as exc:
        print(f"snakebot show: {args.file}: {exc}", file=sys.stderr)
        return 2
    extra = ", ".join(f"{k} {v}" for k, v in metadata.items())
    lines = [*problem.describe(genotype, digits=args.digits),
             f"({problem.size_text(genotype)}{', ' + extra if extra else ''})"]
    if args.measure:
        try:
            config = config_from_args(args)
        except ConfigError as exc:
            print(f"snakebot show: {exc}", file=sys.stderr)
            return 2
        lines.extend(_measured(text, problem, problem.settings(config)))
    if args.angles is not None:
        if not problem.has_formulas:
            print(f"snakebot show: --angles writes the servo targets of a program of "
                  f"formulas, which a {problem.name} genotype is not (a hexapod's come from "
                  f"its oscillators: see docs/hexapod.md)", file=sys.stderr)
            return 2
        try:
            from snakebot.api import write_joint_angles
            write_joint_angles(text.decode("utf-8"), args.angles, config_from_args(args))
        except (ConfigError, ValueError, OSError) as exc:
            print(f"snakebot show: --angles: {exc}", file=sys.stderr)
            return 2
        lines.append(f"servo targets written to {args.angles}")
    return _print("\n".join(lines))


def _measured(text: bytes, problem: Problem, settings: Settings) -> list[str]:
    """``show --measure``: one trial's outcome and gait, as lines."""
    result = evaluate_document(text, problem, settings, WorkerModels())
    if not result.ok:
        return [f"trial: {result.status.value} ({result.error})"]
    lines = [f"trial: fitness {result.fitness:.2f}, displacement "
             f"{result.displacement_m:.2f} m"]
    if result.gait is not None:
        lines.append(gait_lines(result.gait))
    elif "gait" in result.facts:
        phases = ", ".join(f"{key[6:8]} {value:.0f}" for key, value in result.facts.items()
                           if key.startswith("phase_"))
        lines.append(f"  walked {result.facts['distance_in']:.1f} in "
                     f"{result.facts['direction']}, turned {result.facts['turn_deg']:.1f} "
                     f"deg; gait {result.facts['gait']} (swing phases {phases} deg)")
    return lines


def _run_report(args: argparse.Namespace) -> int:
    from snakebot.analysis.campaign_report import build_campaign_report, is_campaign_results
    from snakebot.analysis.report import build_report  # matplotlib only when a report is made

    if why := output_folder_problem(args.out):
        print(f"snakebot report: cannot write --out: {why}", file=sys.stderr)
        return 2
    from snakebot.analysis.repertoire_report import build_repertoire_report, is_repertoire

    try:
        if len(args.runs) == 1 and is_repertoire(args.runs[0]):
            index = build_repertoire_report(args.runs[0], args.out)
        elif len(args.runs) == 1 and is_campaign_results(args.runs[0]):
            index = build_campaign_report(args.runs[0], args.out)
        else:
            index = build_report(args.runs, args.out, args.target,
                                 notify=lambda line: print(f"snakebot report: {line}",
                                                           file=sys.stderr))
    except (ValueError, ConfigError) as exc:
        print(f"snakebot report: {exc}", file=sys.stderr)
        return 2
    return _print(f"report: {index}")


def _run_replay(args: argparse.Namespace) -> int:
    from snakebot.analysis.render import RenderingUnavailable, usable_backend

    use_the_runs_config(args, args.file, "replay")
    try:
        config = config_from_args(args)
        text = args.file.read_bytes()
        if args.cell is not None:
            text = _cell_program(text, args.cell, config)
            args.file = _program_file(text, args.out)
        problem = problem_of_document(text, config.problem.name)
        problem.parse_document(text)
    except (ConfigError, GenotypeError) as exc:
        print(f"snakebot replay: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"snakebot replay: cannot read {args.file}: {exc.strerror}", file=sys.stderr)
        return 2
    if why := output_file_problem(args.out):
        print(f"snakebot replay: cannot write --out: {why}", file=sys.stderr)
        return 2
    if args.traces:
        return _write_traces(args, text, problem, config)
    if args.out.suffix.lower() not in (".gif", ".mp4", ".png"):
        print(f"snakebot replay: cannot write {args.out.name}: use .gif, .mp4 or .png",
              file=sys.stderr)
        return 2
    try:
        backend = usable_backend()
    except RenderingUnavailable as exc:
        print(f"snakebot replay: {exc}", file=sys.stderr)
        return 3
    env = {**os.environ, "MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}
    command = [sys.executable, "-m", "snakebot.analysis.replay", str(args.file),
               "--out", str(args.out), "--frames", str(args.frames or 0), "--fps", str(args.fps),
               "--width", str(args.width), "--height", str(args.height),
               "--problem", problem.name, "--settings", "-"]
    fields = json.dumps(problem.settings(config).to_fields())  # a model can be large
    try:
        return subprocess.run(command, env=env, check=False,
                              input=fields.encode("utf-8")).returncode
    except KeyboardInterrupt:  # the renderer got the same Ctrl-C and stops quietly too
        print("snakebot replay: interrupted", file=sys.stderr)
        return 130


def _cell_program(text: bytes, cell: int, config: Config) -> bytes:
    """The program a repertoire's ``archive.xml`` holds in ``cell``.

    Raises:
        ConfigError: When the text is no archive or the cell is empty.
    """
    from snakebot.common.genotype import parse_untrusted_xml
    from snakebot.master.repertoire import RepertoireError

    try:
        root = parse_untrusted_xml(text, 1 << 30, RepertoireError)
    except RepertoireError as exc:
        raise ConfigError(str(exc)) from None
    if root.tag != "repertoire":
        raise ConfigError("--cell: the file is not a repertoire's archive.xml")
    for elite in root.iter("elite"):
        if elite.get("cell") == str(cell) and len(elite) == 1:
            problem = PROBLEMS[config.problem.name]
            genotype = problem.from_element(elite[0])
            return problem.serialise(genotype, {"fitness": float(elite.get("fitness", "0"))}
                                     ).encode("utf-8")
    raise ConfigError(f"--cell {cell}: the archive has no elite in that cell")


def _program_file(text: bytes, out: Path) -> Path:
    """A file beside ``out`` holding one program (what the renderer's process reads)."""
    path = out.with_name(out.stem + ".program.xml")
    path.write_bytes(text)
    return path


def _write_traces(args: argparse.Namespace, text: bytes, problem: Problem,
                  config: Config) -> int:
    """``replay --traces``: the ground-contact traces of the trial, as a PNG."""
    draw = problem.views().traces
    if draw is None:
        print(f"snakebot replay: --traces draws a Snakebot's ground contacts; a {problem.name} "
              f"program has none to draw", file=sys.stderr)
        return 2
    if args.out.suffix.lower() != ".png":
        print(f"snakebot replay: --traces writes a .png, not {args.out.name}", file=sys.stderr)
        return 2
    try:
        draw(text.decode("utf-8"), problem.settings(config), args.out, args.file.name)
    except ValueError as exc:
        print(f"snakebot replay: {exc}", file=sys.stderr)
        return 1
    return _print(f"wrote {args.out} (ground-contact traces)")


def _run_model(args: argparse.Namespace) -> int:
    try:
        config = config_from_args(args)
    except ConfigError as exc:
        print(f"snakebot model: {exc}", file=sys.stderr)
        return 2
    problem = PROBLEMS[args.problem or config.problem.name]
    return _print(problem.worker().mjcf(problem.settings(config)))
