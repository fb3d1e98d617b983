"""Experiment: the open readings of the papers, and the robot's strength, measured.

Two tables, each cell one 16 s trial on flat ground (deterministic: one trial is the
measurement):

1. **Readings.** The paper's Fig. 4 program and the hand-written gaits under each open
   reading of the papers (``[sim]`` keys ``genh_drives``, ``hinge_order``, ``servo``,
   ``time_unit``, ``segment_index``, ``angle_unit``), one changed at a time from the
   defaults, and the project's earlier model (GenH on yaw, no self-collision).
2. **Strength.** The same programs and evolved ones (``--evolved best.xml ...``) with the
   torque limit at 5, 3 and 2 N m and the joint limits at +-45 and +-30 degrees.

For each: fitness, the sidewinding index, the gait class, airborne share and highest lift.
Writes ``docs/experiments/model-readings.md``.

Usage: ``python experiments/model_readings.py [--evolved FILE.xml ...] [--page]`` (the
tables are printed; ``--page`` writes the page and its figure).
"""

from __future__ import annotations

import argparse
import dataclasses
import platform
from pathlib import Path

import numpy as np

from snakebot.common.genotype import parse_document, serialise
from snakebot.common.sim_config import READINGS, SimConfig
from snakebot.worker.evaluate import evaluate_xml
from snakebot.worker.model import ModelCache

ROOT = Path(__file__).resolve().parent.parent

PROGRAMS = ("paper-fig4", "sidewinder", "caterpillar", "undulation", "coil")


def readings(base: SimConfig) -> list[tuple[str, SimConfig]]:
    """The base settings, each alternative reading alone, and the earlier model."""
    rows = [("defaults", base)]
    for key, options in READINGS.items():
        rows.extend((f"{key} = {option}", dataclasses.replace(base, **{key: option}))
                    for option in options[1:])
    rows.append(("no self-collision", dataclasses.replace(base, self_collision=False)))
    rows.append(("earlier model (GenH on yaw, no self-collision)",
                 dataclasses.replace(base, genh_drives="yaw", self_collision=False)))
    return rows


def strengths() -> list[tuple[str, SimConfig]]:
    """Torque limits 5, 3, 2 N m and joint limits 45, 30 degrees."""
    base = SimConfig()
    return [(f"{torque:g} N m, +-{limit:g} deg",
             dataclasses.replace(base, torque_limit=torque, joint_limit_deg=limit))
            for torque in (5.0, 3.0, 2.0) for limit in (45.0, 30.0)]


def cell(text: str, sim: SimConfig, models: ModelCache) -> str:
    """One trial as a table cell: fitness, index, class, airborne share, lift."""
    result = evaluate_xml(text, sim, models)
    if not result.ok:
        return result.status.value
    gait = result.gait
    return (f"{result.fitness:.0f} / {gait.sidewinding_index:.2f} / {gait.gait} / "
            f"{gait.airborne_share:.2f} / {gait.max_lift_m:.2f}")


def table(rows: list[tuple[str, SimConfig]], programs: dict[str, str],
          models: ModelCache) -> list[str]:
    """A Markdown table: one row per setting, one column per program."""
    lines = ["| setting | " + " | ".join(programs) + " |",
             "| --- |" + " --- |" * len(programs)]
    for label, sim in rows:
        cells = [cell(text, sim, models) for text in programs.values()]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
        print(lines[-1], flush=True)
    return lines


def _fig4_figure(text: str, models: ModelCache, out: Path) -> None:
    """Fig. 4 seen from above, GenH on pitch (the papers) beside GenH on yaw."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from snakebot.analysis.gait import record_gait
    from snakebot.common.genotype import parse

    figure, axes = plt.subplots(2, 2, figsize=(11, 11))
    panels = [(f"GenH drives {drives} ({'the papers' if drives == 'pitch' else 'earlier'}), "
               f"{torque:g} N m", SimConfig(genh_drives=drives, torque_limit=torque))
              for torque in (3.0, 5.0) for drives in ("pitch", "yaw")]
    for axis, (label, sim) in zip(axes.flat, panels, strict=True):
        gait = record_gait(parse(text), sim, models)
        count = gait.segment_paths.shape[1]
        colors = plt.cm.viridis(np.linspace(0, 1, count))
        for index in range(count):
            touching = gait.contacts[:, index]
            axis.plot(gait.segment_paths[touching, index, 0],
                      gait.segment_paths[touching, index, 1], ".", ms=1.5,
                      color=colors[index])
        axis.plot(gait.com_path[:, 0], gait.com_path[:, 1], color="crimson", lw=2)
        axis.plot(gait.segment_paths[0, :, 0], gait.segment_paths[0, :, 1], "k-", lw=3)
        axis.set_aspect("equal", adjustable="datalim")
        measures = gait.measures
        axis.set_title(f"{label}\n{measures.gait}, sidewinding index "
                       f"{measures.sidewinding_index:.2f}", fontsize=10)
        axis.set_xlabel("x (m)")
        axis.set_ylabel("y (m)")
        axis.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(out, dpi=90)
    plt.close(figure)


def main() -> int:
    """Run both tables and write the page."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evolved", nargs="*", type=Path, default=[],
                        help="evolved programs for the strength table (best.xml files)")
    parser.add_argument("--page", action="store_true",
                        help="write docs/experiments/model-readings.md and its figure "
                             "(else the tables are printed)")
    args = parser.parse_args()
    models = ModelCache()
    programs = {name: (ROOT / "examples" / f"{name}.xml").read_text() for name in PROGRAMS}
    evolved = {}
    for index, path in enumerate(args.evolved, start=1):
        genotype, _meta = parse_document(path.read_bytes())
        evolved[f"evolved {index}"] = serialise(genotype)
    command = "python experiments/model_readings.py" + "".join(
        f" {p}" for p in (["--evolved", *map(str, args.evolved)] if args.evolved else [])
    ) + (" --page" if args.page else "")
    page = [
        "# Experiment: the papers' open readings and the robot's strength", "",
        f"`{command}`; {platform.machine()}, one 16 s trial per cell on flat ground (the "
        "simulation is deterministic, so one trial is the measurement).", "",
        "Each cell: fitness / sidewinding index / gait class / airborne share / highest "
        "lift of a segment's centre (m). See docs/simulation.md for what each reading "
        "means and docs/gaits.md for the measures.", "",
        "## Readings (one changed at a time from the defaults), at the 3 N m default", "",
        *table(readings(SimConfig()), programs, models), "",
        "## The same at 5 N m (the strength of the earlier model)", "",
        *table(readings(SimConfig(torque_limit=5.0)), programs, models), "",
        "## Strength (torque limit, joint limits)", "",
        *table(strengths(), {**{k: programs[k] for k in ("paper-fig4", "sidewinder",
                                                          "coil")}, **evolved}, models), "",
    ]
    if evolved:
        page += ["The evolved programs:", ""]
        page += [f"- {name}: `{path}`" for name, path in zip(evolved, args.evolved,
                                                               strict=True)]
        page.append("")
    page += ["Fig. 4 from above under the two mappings and the two strengths: ground "
             "contacts as dots coloured head to tail, the centre of mass in red, the body "
             "at the start in black (head at +x).", "",
             "![Fig. 4 from above](model-readings-fig4.png)", ""]
    if not args.page:
        print("\n".join(page))
        return 0
    _fig4_figure(programs["paper-fig4"], models,
                 ROOT / "docs" / "experiments" / "model-readings-fig4.png")
    out = ROOT / "docs" / "experiments" / "model-readings.md"
    out.write_text("\n".join(page), encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
