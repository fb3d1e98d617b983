"""Gait classes checked by eye (issue 51): a sample of best-of-run and population programs
across the classes and robots, each rendered for a person to label, and the agreement of
those labels with the classifier (``snakebot.common.gait.classify``).

``render`` simulates every program of the sample (fixed below, chosen before any label) in
its own settings, writes ``docs/experiments/gait-check/sample.csv`` (its measures and class)
and, for each, one picture under ``scratch/gait-check/`` (not committed): 6 frames over the
whole trial, 6 frames 0.2 s apart in its middle (rolling and lifting show there: the
replay's white stripe on each segment's back turns under the body when it rolls), and its
ground-contact traces (the 2006 paper's Fig. 5b). A person watches each picture and writes
what the body does into ``docs/experiments/gait-check/labels.csv``; ``page`` writes the
agreement table (label x class, with the sidewinding index) to
``docs/experiments/gait-check/agreement.md`` (docs/gaits.md includes it) and the
ground-trace figure of one program of each class to ``docs/gaits-traces/``.

Usage (from the repository's root)::

    python experiments/gait_check.py render
    python experiments/gait_check.py page
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import os
import sys
from collections import Counter
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported: frames are rendered
os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])

import numpy as np

from snakebot.analysis import plots
from snakebot.analysis.gait import record_gait
from snakebot.common.config import Config, config_from_mapping, merge_tables, read_toml
from snakebot.common.files import write_atomic
from snakebot.common.gait import GAIT_CLASSES, GaitMeasures
from snakebot.common.genotype import Genotype
from snakebot.common.sim_config import SimConfig
from snakebot.master.pool import read_programs
from snakebot.problems import PROBLEMS
from snakebot.worker.model import ModelCache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pages import EXPERIMENTS, ROOT

FOLDER = EXPERIMENTS / "gait-check"
SCRATCH = ROOT / "scratch" / "gait-check"
TRACES = ROOT / "docs" / "gaits-traces"
PAPER = ("configs/paper.toml",)
THREE_NM = ("configs/3nm.toml",)
STOP = "docs/experiments/emergence-paper/stop/paper"
FINAL = "docs/experiments/emergence-paper/results/paper"
CLASSES = ("sidewinding", "sliding", "rolling", "tumbling", "undulation", "still")


@dataclasses.dataclass(frozen=True)
class Item:
    """One program of the sample: where it is, which of that file's programs (0 = the
    best), the robot's config files and the world's settings it ran in."""

    source: str
    index: int = 0
    configs: tuple[str, ...] = PAPER
    sim: tuple[tuple[str, object], ...] = ()

    @property
    def name(self) -> str:
        where = self.source.replace("docs/experiments/", "").replace("/", "-")
        return f"{where.removesuffix('.xml')}-{self.index}"


def _sample() -> list[Item]:
    """The sample, fixed before any label: the populations at the paper's stop of the
    calibrated emergence runs (their 10 best distinct programs each, every class among
    them), the runs' final bests, the 3 N m robot's emergence bests, the terrain-adapted and
    damaged robots' bests in their own worlds, and the hand-written examples."""
    items = []
    for seed, indices in ((1, (0, 3, 6)), (2, (0, 4, 8)), (3, (0, 5, 9)), (4, (1, 5, 9)),
                          (5, (0, 4, 8)), (6, (0, 5)), (7, (2, 7)), (8, (3, 8)),
                          (9, (1, 6)), (10, (2, 7))):
        items += [Item(f"{STOP}/seed-{seed}.top.xml", i) for i in indices]
    items += [Item(f"{FINAL}/seed-{seed}.best.xml") for seed in (1, 4, 6, 9)]
    items += [Item(f"docs/experiments/emergence/seed-{seed}.xml", 0, THREE_NM)
              for seed in (1, 5)]
    items += [Item(f"docs/experiments/terrain-paper/results/terrain/seed-{seed}.best.xml", 0,
                   PAPER, (("env", "terrain"), ("field_scale", 3.5))) for seed in (1, 9)]
    items += [Item(f"docs/experiments/damage-paper/results/spread-{k}/seed-1.best.xml", 0,
                   PAPER, (("damage", f"spread:{k}"),)) for k in (4, 8)]
    items += [Item(f"examples/{name}.xml", 0, THREE_NM)
              for name in ("sidewinder", "paper-fig4", "caterpillar", "undulation")]
    return items


def _holdout() -> list[Item]:
    """A second sample of the same sources, drawn, watched and labelled after the classifier
    was mended on the first (its agreement is the mended classifier's test)."""
    items = [Item(f"{STOP}/seed-{seed}.top.xml", i)
             for seed, i in ((1, 9), (3, 2), (6, 8), (8, 5), (10, 5))]
    items += [Item(f"{FINAL}/seed-{seed}.best.xml") for seed in (2, 7)]
    items += [Item(f"docs/experiments/emergence/seed-{seed}.xml", 0, THREE_NM)
              for seed in (3, 8)]
    items += [Item("docs/experiments/terrain-paper/results/terrain/seed-4.best.xml", 0, PAPER,
                   (("env", "terrain"), ("field_scale", 3.5)))]
    items += [Item(f"docs/experiments/damage-paper/results/spread-{k}/seed-{seed}.best.xml", 0,
                   PAPER, (("damage", f"spread:{k}"),)) for k, seed in ((1, 2), (2, 3))]
    return items


def _all() -> list[tuple[str, Item]]:
    """Every program watched, numbered from 1, with its set (``sample``, ``hold-out``)."""
    return [*(("sample", item) for item in _sample()), *(("hold-out", item) for item in _holdout())]


def _config(item: Item) -> Config:
    mapping: dict = {}
    for path in item.configs:
        mapping = merge_tables(mapping, read_toml(ROOT / path))
    return config_from_mapping(merge_tables(mapping, {"sim": dict(item.sim)}))


def _program(item: Item) -> Genotype:
    return read_programs(ROOT / item.source, PROBLEMS["snakebot"])[item.index].genotype


def _picture(item: Item, genotype: Genotype, sim: SimConfig, gait, out: Path) -> None:
    """Frames over the trial and around its middle, and the traces, in one PNG."""
    from PIL import Image

    from snakebot.analysis.motion import Motion
    from snakebot.analysis.replay import frames
    from snakebot.common.worlds import WORLDS
    from snakebot.worker.model import build_model

    snake = build_model(sim, markers=True)
    motion = Motion(snake.model, gait.qpos_path, gait.com_path, 1.6,
                    WORLDS[sim.env].camera_elevation_deg)
    steps = len(gait.qpos_path) - 1
    middle = steps // 2
    rows = [np.linspace(0, steps, 6).round().astype(int),
            np.arange(middle, middle + 30, 5)]
    strips = [np.concatenate(frames(motion, r, 260, 195), axis=1) for r in rows]
    traces = SCRATCH / f"{item.name}.traces.png"
    plots.ground_traces(gait, sim.control_dt, traces, item.name)
    with Image.open(traces) as picture:
        drawn = picture.convert("RGB")
        drawn = drawn.resize((round(drawn.width * 560 / drawn.height), 560))
        canvas = Image.new("RGB", (strips[0].shape[1], 2 * 195 + 560), "white")
        canvas.paste(Image.fromarray(strips[0]), (0, 0))
        canvas.paste(Image.fromarray(strips[1]), (0, 195))
        canvas.paste(drawn, (0, 390))
        canvas.save(out)
    traces.unlink()


SAMPLE_COLUMNS = ("id", "set", "name", "source", "index", "robot", "world", "fitness", "gait",
                  "gait_before", "sidewinding_index", "roll_turns", "airborne_share",
                  "elongated_share", "self_touch", "resting_share")


def classify_before(measures: GaitMeasures, displacement_body_lengths: float) -> str:
    """The classifier as it was before issue 51 (kept here to compare): tumbling when
    airborne over 10% or elongated under half the time, rolling at one turn, sidewinding
    at an index of 0.7, else undulation."""
    if displacement_body_lengths < 0.2:
        return "still"
    if measures.airborne_share > 0.1 or measures.elongated_share < 0.5:
        return "tumbling"
    if measures.roll_turns >= 1.0:
        return "rolling"
    return "sidewinding" if measures.sidewinding_index >= 0.7 else "undulation"


def render_command(args: argparse.Namespace) -> int:
    """Simulate and draw every program of the sample; write sample.csv."""
    SCRATCH.mkdir(parents=True, exist_ok=True)
    models = ModelCache()
    rows = []
    for number, (which, item) in enumerate(_all(), start=1):
        if args.only and which != args.only:
            continue
        config = _config(item)
        genotype = _program(item)
        gait = record_gait(genotype, config.sim, models)
        if gait.measures is None:
            print(f"{item.name}: {gait.status.value}, skipped", file=sys.stderr)
            continue
        measures = gait.measures
        distance = float(np.linalg.norm(gait.com_path[-1, :2] - gait.com_path[0, :2]))
        rows.append({
            "id": number, "set": which, "name": item.name, "source": item.source,
            "index": item.index,
            "robot": "calibrated" if "configs/paper.toml" in item.configs else "3 N m",
            "world": ", ".join(f"{k}={v}" for k, v in item.sim) or "flat",
            "fitness": f"{50 * distance / config.sim.body_length:.1f}",
            "gait": measures.gait,
            "gait_before": classify_before(measures, distance / config.sim.body_length),
            "sidewinding_index": f"{measures.sidewinding_index:.2f}",
            "roll_turns": f"{measures.roll_turns:.2f}",
            "airborne_share": f"{measures.airborne_share:.2f}",
            "elongated_share": f"{measures.elongated_share:.2f}",
            "self_touch": f"{measures.self_touch:.2f}",
            "resting_share": f"{measures.resting_share:.2f}"})
        if not args.table_only:
            _picture(item, genotype, config.sim, gait, SCRATCH / f"{number:02d}.png")
        print(f"{number:2d} {item.name}", file=sys.stderr)  # no class: labels come blind
    FOLDER.mkdir(parents=True, exist_ok=True)
    with open(FOLDER / "sample.csv", "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, SAMPLE_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {FOLDER / 'sample.csv'} ({len(rows)} programs); pictures in {SCRATCH}")
    return 0


def _read(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def _agreement(sample: dict[str, dict[str, str]], labels: dict[str, dict[str, str]],
               column: str, title: str) -> list[str]:
    """The label x class table of one set under one classifier (``column``)."""
    seen = [labels[i]["label"] for i in sample]
    label_names = [*[c for c in CLASSES if c in seen], *sorted(set(seen) - set(CLASSES))]
    counts = Counter((labels[i]["label"], sample[i][column]) for i in sample)
    agree = sum(counts[(c, c)] for c in CLASSES)
    lines = [f"**{title}: {agree} of {len(sample)} agree.**", "",
             "| watched \\ classed | " + " | ".join(CLASSES) + " | sidewinding index, "
             "median (range) |", "|---|" + "---|" * (len(CLASSES) + 1)]
    for label in label_names:
        ids = [i for i in sample if labels[i]["label"] == label]
        index = sorted(float(sample[i]["sidewinding_index"]) for i in ids)
        lines.append(f"| {label} | " + " | ".join(str(counts[(label, c)] or "")
                                                 for c in CLASSES)
                     + f" | {np.median(index):.2f} ({index[0]:.2f}-{index[-1]:.2f}) |")
    return [*lines, ""]


def page_command(args: argparse.Namespace) -> int:
    """The agreement tables and one ground-trace figure per class."""
    rows = {row["id"]: row for row in _read(FOLDER / "sample.csv")}
    labels = {row["id"]: row for row in _read(FOLDER / "labels.csv")}
    missing = sorted(set(rows) - set(labels), key=int)
    if missing:
        print(f"labels.csv has no label for {', '.join(missing)}", file=sys.stderr)
        return 1
    sets = {name: {i: r for i, r in rows.items() if r["set"] == name}
            for name in ("sample", "hold-out")}
    lines = [
        f"{len(rows)} programs watched (`python experiments/gait_check.py render`, then "
        "labelled by eye in `docs/experiments/gait-check/labels.csv` before their classes "
        "were looked at): rows are what the body did, columns the class the classifier "
        f"gave. The first {len(sets['sample'])} (the sample) found the old classifier's "
        "faults and set the mended one's two new thresholds; the other "
        f"{len(sets['hold-out'])} (the hold-out) were drawn, watched and labelled after "
        "the mend, and test it.",
        "",
        *_agreement(sets["sample"], labels, "gait_before", "Sample, the classifier before "
                    "issue 51"),
        *_agreement(sets["sample"], labels, "gait", "Sample, the mended classifier"),
        *_agreement(sets["hold-out"], labels, "gait_before", "Hold-out, the classifier "
                    "before issue 51"),
        *_agreement(sets["hold-out"], labels, "gait", "Hold-out, the mended classifier"),
        "| # | set | program | robot, world | fitness | class (before) | index | turned "
        "over | airborne | touching itself | contacts at rest | watched | what the body "
        "does |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for i, row in rows.items():
        lines.append(f"| {i} | {row['set']} | `{row['source']}` #{row['index']} | "
                     f"{row['robot']}, {row['world']} | {row['fitness']} | {row['gait']} "
                     f"({row['gait_before']}) | {row['sidewinding_index']} | "
                     f"{row['roll_turns']} | {row['airborne_share']} | {row['self_touch']} | "
                     f"{row['resting_share']} | {labels[i]['label']} | {labels[i]['note']} |")
    write_atomic(FOLDER / "agreement.md", "\n".join(lines) + "\n")
    print(f"wrote {FOLDER / 'agreement.md'}")
    gaits = ROOT / "docs" / "gaits.md"
    text = gaits.read_text(encoding="utf-8")
    begin, end = "<!-- gait-check:begin -->", "<!-- gait-check:end -->"
    head, _, rest = text.partition(begin)
    summary = lines[2:lines.index(next(line for line in lines if line.startswith("| # |")))]
    write_atomic(gaits, head + begin + "\n" + "\n".join(summary) + end
                 + rest.partition(end)[2])
    print(f"wrote the agreement tables into {gaits}")
    TRACES.mkdir(parents=True, exist_ok=True)
    items = {str(n): item for n, (_, item) in enumerate(_all(), start=1)}
    models = ModelCache()
    for name in GAIT_CLASSES:
        chosen = [i for i in rows if rows[i]["gait"] == name and labels[i]["label"] == name]
        if not chosen:
            continue
        item = items[chosen[0]]
        config = _config(item)
        gait = record_gait(_program(item), config.sim, models)
        plots.ground_traces(gait, config.sim.control_dt, TRACES / f"{name}.png",
                            f"{name}: #{chosen[0]} {item.source.split('/')[-1]}")
        print(f"wrote {TRACES / (name + '.png')}")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    render = commands.add_parser("render", help="simulate and draw the sample")
    render.add_argument("--table-only", action="store_true", help="sample.csv, no pictures")
    render.add_argument("--only", choices=("sample", "hold-out"), default="",
                        help="draw only one set's pictures (sample.csv gets that set only)")
    render.set_defaults(handler=render_command)
    commands.add_parser("page", help="the agreement table and the class figures").set_defaults(
        handler=page_command)
    args = parser.parse_args()
    return args.handler(args)


if __name__ == "__main__":
    sys.exit(main())
