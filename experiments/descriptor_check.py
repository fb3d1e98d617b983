"""Do the Snakebot's repertoire descriptors tell its gait classes apart? (issue 54)

``python experiments/descriptor_check.py`` re-simulates the 51 programs labelled by eye in
``docs/experiments/gait-check/labels.csv`` (issue 51), under each one's own config, and
writes ``docs/experiments/trial-and-error/descriptors.md``: every descriptor of the
Snakebot (``problems/snakebot.py``) by labelled class, and the cells of the repertoire's
grid (10 bins each over roll_turns, resting_share, elongation) the classes fall in.
"""

from __future__ import annotations

import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import gait_check

from snakebot.common.map_elites_config import MapElitesConfig
from snakebot.master import map_elites
from snakebot.problems import PROBLEMS
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache

ROOT = Path(__file__).resolve().parent.parent
LABELS = ROOT / "docs" / "experiments" / "gait-check" / "labels.csv"
OUT = ROOT / "docs" / "experiments" / "trial-and-error" / "descriptors.md"


def main() -> int:
    labels = {row["id"]: row["label"] for row in csv.DictReader(LABELS.open())}
    descriptors = PROBLEMS["snakebot"].descriptors()
    grid = map_elites.geometry(descriptors, MapElitesConfig(
        descriptors=("roll_turns", "resting_share", "elongation")), 1)
    values: dict[str, dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    cells: dict[str, set[int]] = defaultdict(set)
    models = ModelCache()
    for number, (_, item) in enumerate(gait_check._all(), start=1):
        label = labels.get(str(number))
        if label is None:
            continue
        config = gait_check._config(item)
        result = evaluate_genotype(gait_check._program(item), config.sim, models)
        for name, descriptor in descriptors.items():
            value = descriptor.measure(result)
            if value is not None:
                values[label][name].append(value)
        told = map_elites.outcome(result, grid)
        if told is not None:
            cells[label].add(grid.cell(told[1]))
    rows = []
    for label in sorted(values):
        columns = [f"{statistics.fmean(v):.2f} ({min(v):.2f}-{max(v):.2f})"
                   for v in (values[label][n] for n in descriptors)]
        rows.append(f"| {label} | {len(values[label]['roll_turns'])} | " + " | ".join(columns)
                    + f" | {len(cells[label])} |")
    shared = {a: {b for b in cells if b != a and cells[a] & cells[b]} for a in cells}
    text = "\n".join([
        "# The Snakebot's descriptors against the gait classes labelled by eye", "",
        "Written by `python experiments/descriptor_check.py` (issue 54): the 51 programs "
        "labelled by eye in issue 51 (docs/experiments/gait-check/), each re-simulated under "
        "its own config; each descriptor's mean (min-max) by label, and how many cells of the "
        "repertoire's grid (10 x 10 x 10 over roll_turns, resting_share, elongation) the "
        "label's programs fall in.", "",
        "| label | n | " + " | ".join(descriptors) + " | grid cells |",
        "|---|---|" + "---|" * len(descriptors) + "---|", *rows, "",
        "Labels sharing a cell with another label: " + "; ".join(
            f"{a}: {', '.join(sorted(b)) or 'none'}" for a, b in sorted(shared.items())) + ".",
        ""])
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(text, encoding="utf-8")
    print(f"wrote {OUT}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
