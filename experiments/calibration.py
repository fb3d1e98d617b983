"""Experiment: calibrate the Snakebot on the paper's Fig. 4 program.

The 2006 paper's only printed program (Fig. 4, ``examples/paper-fig4.xml``) is a best-of-run
of runs that stopped at normalised fitness 100 ("one of the termination criteria shown in
Table 1"), so on a robot like the paper's it should score a little over 100; on the 3 N m
robot it scores 157. This script changes one physical setting at a time and measures, for
each value, Fig. 4 and the hand-written sidewinder (``examples/sidewinder.xml``); a value
*calibrates* when Fig. 4 lands in the window [100, 120] and the sidewinder still sidewinds.
For each setting it then measures the model-readings programs (Fig. 4, the hand-written
gaits, the coil) and the committed emergence best-of-run programs at the calibrating value
nearest the window's middle, beside the 3 N m robot and the chosen preset
(``configs/paper.toml``), and checks that the preset's servos keep to their speed limit.

Nothing here reads an emergence outcome: the emergence bests are measured, not fitted.

Usage: ``python experiments/calibration.py [--page]`` (the tables are printed; ``--page``
writes ``docs/experiments/calibration.md`` and its figure).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import platform
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

from snakebot.common.config import load_config
from snakebot.common.files import write_atomic
from snakebot.common.genotype import parse, parse_document, serialise
from snakebot.common.result import EvalResult
from snakebot.common.sim_config import SimConfig
from snakebot.worker.control import controller_for
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache
from snakebot.worker.trial import joint_motion, run_trial

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "experiments" / "calibration.md"
FIGURE = ROOT / "docs" / "experiments" / "calibration.png"
DISCUSSION = ROOT / "docs" / "experiments" / "calibration" / "discussion.md"
PRESET = ROOT / "configs" / "paper.toml"
WINDOW = (100.0, 120.0)  # where a best-of-run of the paper's protocol (stop at 100) lands
HAND = ("paper-fig4", "sidewinder", "caterpillar", "undulation", "coil")
EMERGENCE = ROOT / "docs" / "experiments" / "emergence"


class Candidate(NamedTuple):
    """One physical setting, scanned with every other setting at the 3 N m robot's.

    Attributes:
        name: What it is, for the tables.
        key: The ``[sim]`` key.
        unit: The value's unit.
        values: The values scanned.
        robot_value: The 3 N m robot's value of it (the effective one for the speed).
    """

    name: str
    key: str
    unit: str
    values: tuple[float, ...]
    robot_value: float

    def sim(self, value: float) -> SimConfig:
        """The 3 N m robot with this setting at ``value``."""
        return dataclasses.replace(SimConfig(), **{self.key: float(value)})


def _steps(low: float, high: float, step: float) -> tuple[float, ...]:
    count = round((high - low) / step)
    return tuple(round(low + i * step, 4) for i in range(count + 1))


ROBOT = SimConfig()
CANDIDATES = (
    # The 3 N m robot's servos reach torque_limit / damping = 6 rad/s (docs/simulation.md).
    Candidate("servo no-load speed (torque 3 N m)", "no_load_speed", "rad/s",
              _steps(2.0, 6.0, 0.1), ROBOT.torque_limit / ROBOT.damping),
    Candidate("torque limit (damping 0.5, so the speed falls with it)", "torque_limit", "N m",
              _steps(1.5, 3.0, 0.05), ROBOT.torque_limit),
    Candidate("ground friction", "friction", "", _steps(0.2, 1.0, 0.05), ROBOT.friction),
    Candidate("servo gain kp", "kp", "N m/rad", (4.0, 5.0, 6.0, 7.0, 7.5, 8.0, 8.5, 9.0, 10.0,
                                                 12.0, 15.0, 20.0, 30.0, 50.0), ROBOT.kp),
    Candidate("armature (geared rotor inertia)", "armature", "kg m^2", _steps(0.05, 0.3, 0.01),
              ROBOT.armature),
)


def programs() -> dict[str, str]:
    """The hand-written programs and the committed emergence best-of-run programs."""
    found = {name: (ROOT / "examples" / f"{name}.xml").read_text() for name in HAND}
    for path in sorted(EMERGENCE.glob("seed-*.xml"), key=_seed_number):
        if path.name.endswith(".top.xml"):
            continue
        genotype, _meta = parse_document(path.read_bytes())
        found[f"emergence {path.stem}"] = serialise(genotype)
    return found


def _seed_number(path: Path) -> int:
    return int(path.name.split("-")[1].split(".")[0])


def calibrates(fig4: EvalResult, sidewinder: EvalResult) -> bool:
    """Fig. 4 in the window and the hand-written sidewinder still sidewinding."""
    return (fig4.ok and sidewinder.ok and WINDOW[0] <= fig4.fitness <= WINDOW[1]
            and sidewinder.gait.gait == "sidewinding")


class ScanRow(NamedTuple):
    """One value of a candidate: Fig. 4's and the sidewinder's results."""

    value: float
    fig4: EvalResult
    sidewinder: EvalResult


def scan(candidate: Candidate, texts: dict[str, str], models: ModelCache) -> list[ScanRow]:
    """Fig. 4 and the sidewinder at every value of one candidate."""
    rows = []
    for value in candidate.values:
        sim = candidate.sim(value)
        rows.append(ScanRow(value, evaluate_xml(texts["paper-fig4"], sim, models),
                            evaluate_xml(texts["sidewinder"], sim, models)))
    return rows


def representative(rows: Sequence[ScanRow]) -> float | None:
    """The calibrating value whose Fig. 4 fitness is nearest the window's middle."""
    middle = sum(WINDOW) / 2
    good = [row for row in rows if calibrates(row.fig4, row.sidewinder)]
    return min(good, key=lambda row: abs(row.fig4.fitness - middle)).value if good else None


def intervals(values: Sequence[float], flags: Sequence[bool]) -> str:
    """The runs of consecutive scanned values that calibrate, as text."""
    runs, start, last = [], None, None
    for value, flag in zip(values, flags, strict=True):
        if flag and start is None:
            start = value
        if not flag and start is not None:
            runs.append((start, last))
            start = None
        last = value
    if start is not None:
        runs.append((start, last))
    return ", ".join(f"{a:g}" if a == b else f"{a:g}-{b:g}" for a, b in runs) or "none"


def _cell(result: EvalResult) -> str:
    if not result.ok:
        return result.status.value
    return f"{result.fitness:.0f} / {result.gait.sidewinding_index:.2f} / {result.gait.gait}"


def scan_table(candidate: Candidate, rows: Sequence[ScanRow]) -> list[str]:
    """One candidate's scan as a Markdown table (the calibrating values in bold)."""
    unit = f" ({candidate.unit})" if candidate.unit else ""
    lines = [f"| {candidate.key}{unit} | Fig. 4 | hand-written sidewinder | calibrates |",
             "| --- | --- | --- | --- |"]
    for row in rows:
        good = calibrates(row.fig4, row.sidewinder)
        mark = " (the 3 N m robot)" if math.isclose(row.value, candidate.robot_value) else ""
        value = f"**{row.value:g}**" if good else f"{row.value:g}"
        lines.append(f"| {value}{mark} | {_cell(row.fig4)} | {_cell(row.sidewinder)} | "
                     f"{'yes' if good else ''} |")
    return lines


def summary_table(candidates: Sequence[Candidate], scans: Sequence[Sequence[ScanRow]]
                  ) -> list[str]:
    """Per candidate: where it calibrates and how the sidewinder fares over the scan."""
    lines = ["| setting | the 3 N m robot | scanned | calibrates at | share of the scan | "
             "sidewinder sidewinds (whole scan) | sidewinder fitness where it calibrates |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for candidate, rows in zip(candidates, scans, strict=True):
        flags = [calibrates(r.fig4, r.sidewinder) for r in rows]
        kept = sum(r.sidewinder.ok and r.sidewinder.gait.gait == "sidewinding" for r in rows)
        speeds = [r.sidewinder.fitness for r, f in zip(rows, flags, strict=True) if f]
        spread = f"{min(speeds):.0f}-{max(speeds):.0f}" if speeds else "-"
        lines.append(
            f"| {candidate.name} (`{candidate.key}`) | {candidate.robot_value:g} | "
            f"{candidate.values[0]:g}-{candidate.values[-1]:g} ({len(rows)} values) | "
            f"{intervals(candidate.values, flags)} | {sum(flags)} of {len(rows)} | "
            f"{kept} of {len(rows)} | {spread} |")
    return lines


def programs_table(columns: Sequence[tuple[str, SimConfig]], texts: dict[str, str],
                   models: ModelCache) -> list[str]:
    """Every program (rows) under every robot (columns): fitness / index / class."""
    lines = ["| program | " + " | ".join(label for label, _sim in columns) + " |",
             "| --- |" + " --- |" * len(columns)]
    for name, text in texts.items():
        cells = [_cell(evaluate_xml(text, sim, models)) for _label, sim in columns]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def servo_check(texts: dict[str, str], robots: Sequence[tuple[str, SimConfig]],
                models: ModelCache) -> list[str]:
    """How fast the joints turn and how hard the servos push, per robot, for two programs."""
    lines = ["| robot | program | no-load speed (rad/s) | joint speed, 99th percentile "
             "(rad/s) | fastest joint (rad/s) | joint samples over the no-load speed | "
             "peak servo torque (N m) | sum of \\|torque x joint speed\\| over the 28 servos, "
             "mean (W) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for label, sim in robots:
        snake = models.get(sim)
        limit = sim.servo_top_speed
        for name in ("paper-fig4", "sidewinder"):
            genotype = parse(texts[name])
            speeds, forces = joint_motion(
                run_trial(snake, sim, controller_for(genotype, snake, sim)), snake)
            result = evaluate_xml(texts[name], sim, models)
            lines.append(f"| {label} | {name} | {limit:.2f} | {np.percentile(speeds, 99):.2f} "
                         f"| {speeds.max():.2f} | {(speeds > limit).mean():.1%} | "
                         f"{forces.max():.2f} | {result.gait.power_w:.0f} |")
    return [*lines, "", POWER_NOTE]


POWER_NOTE = ("The last column is not the power a servo delivers: it adds |torque x joint "
              "speed| of all 28 servos, every term counted positive, the work a servo does "
              "against its own damping included; the datasheet powers below are one servo's "
              "peak mechanical power.")


def _figure(candidates: Sequence[Candidate], scans: Sequence[Sequence[ScanRow]],
            chosen: SimConfig, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, grid = plt.subplots(2, 3, figsize=(13, 7.5), sharey=True)
    axes = list(grid.flat)
    for axis, candidate, rows in zip(axes, candidates, scans, strict=False):
        values = [r.value for r in rows]
        axis.axhspan(*WINDOW, color="tab:green", alpha=0.15, label="window 100-120")
        axis.plot(values, [r.fig4.fitness for r in rows], "o-", ms=3, label="Fig. 4")
        sidewinds = [r.sidewinder.ok and r.sidewinder.gait.gait == "sidewinding" for r in rows]
        axis.plot(values, [r.sidewinder.fitness for r in rows], "-", color="tab:orange",
                  label="hand-written sidewinder")
        lost = [r for r, s in zip(rows, sidewinds, strict=True) if not s]
        axis.plot([r.value for r in lost], [r.sidewinder.fitness for r in lost], "x",
                  color="tab:red", ms=7, label="sidewinder lost its gait")
        axis.axvline(candidate.robot_value, color="k", ls=":", lw=1, label="the 3 N m robot")
        if candidate.key == "no_load_speed":
            axis.axvline(chosen.no_load_speed, color="tab:purple", lw=1.5,
                         label="configs/paper.toml")
        axis.set_xlabel(f"{candidate.key} ({candidate.unit})" if candidate.unit
                        else candidate.key)
        axis.set_title(candidate.name.split(" (")[0], fontsize=10)
        axis.grid(alpha=0.3)
    for axis in (axes[0], axes[3]):
        axis.set_ylabel("fitness (100 = two body lengths in 16 s)")
    handles = {label: handle for axis in axes[:len(candidates)]
               for handle, label in zip(*axis.get_legend_handles_labels(), strict=True)}
    for axis in axes[len(candidates):]:
        axis.axis("off")
    axes[-1].legend(handles.values(), handles.keys(), loc="center", fontsize=10)
    figure.tight_layout()
    figure.savefig(out, dpi=90)
    plt.close(figure)


def page(scans: Sequence[Sequence[ScanRow]], chosen: SimConfig, texts: dict[str, str],
         models: ModelCache, draw: Callable[[], None] | None) -> str:
    """The calibration page (tables computed now, then the committed discussion)."""
    columns = [("the 3 N m robot", SimConfig())]
    for candidate, rows in zip(CANDIDATES, scans, strict=True):
        value = representative(rows)
        if value is not None:
            columns.append((f"{candidate.key} = {value:g}", candidate.sim(value)))
    columns.append((f"configs/paper.toml (no_load_speed = {chosen.no_load_speed:.4g})",
                    chosen))
    if draw is not None:
        draw()
    lines = [
        "# Experiment: calibrating the Snakebot on the paper's Fig. 4", "",
        f"`python experiments/calibration.py --page`; {platform.machine()}, MuJoCo, one 16 s "
        "trial per cell on flat ground (the simulation is deterministic: one trial is the "
        "measurement). Each setting is changed alone from the 3 N m robot "
        "(docs/simulation.md). A value **calibrates** when the paper's Fig. 4 program scores "
        f"{WINDOW[0]:g} to {WINDOW[1]:g} and the hand-written sidewinder is still classed "
        "sidewinding. Cells: fitness / sidewinding index / gait class (docs/gaits.md).", "",
        "## Where each setting calibrates", "",
        *summary_table(CANDIDATES, scans), "",
        "![Fig. 4 and the sidewinder against each setting](calibration.png)", "",
        "## Every program at each setting's calibrating value nearest fitness 110", "",
        "The columns are the 3 N m robot, each setting at the calibrating value whose Fig. 4 "
        "fitness is nearest the window's middle, and the chosen preset. The emergence "
        "programs are the committed best-of-run programs of the 3 N m robot's emergence runs "
        "(docs/experiments/emergence.md), measured, never used to choose.", "",
        *programs_table(columns, texts, models), "",
        "## How fast the joints turn", "",
        "Joint speeds (all 28 hinges) and servo torques recorded once per control step; the "
        "torque is the servo's push before the back-EMF damping takes its share.", "",
        *servo_check(texts, [("the 3 N m robot", SimConfig()), ("configs/paper.toml", chosen)],
                     models), "",
        "## The scans", "",
    ]
    for candidate, rows in zip(CANDIDATES, scans, strict=True):
        lines += [f"### {candidate.name}", "", *scan_table(candidate, rows), ""]
    discussion = DISCUSSION.read_text(encoding="utf-8") if DISCUSSION.exists() else ""
    return "\n".join(lines) + "\n" + discussion


def main() -> int:
    """Scan every candidate, measure the programs, print or write the page."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--page", action="store_true",
                        help="write docs/experiments/calibration.md and its figure")
    args = parser.parse_args()
    models = ModelCache()
    texts = programs()
    chosen = load_config(PRESET).sim
    scans = []
    for candidate in CANDIDATES:
        rows = scan(candidate, texts, models)
        flags = [calibrates(r.fig4, r.sidewinder) for r in rows]
        print(f"{candidate.key}: calibrates at {intervals(candidate.values, flags)}",
              flush=True)
        scans.append(rows)
    draw = (lambda: _figure(CANDIDATES, scans, chosen, FIGURE)) if args.page else None
    text = page(scans, chosen, texts, models, draw)
    if not args.page:
        print(text)
        return 0
    write_atomic(PAGE, text)
    print(f"wrote {PAGE} and {FIGURE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
