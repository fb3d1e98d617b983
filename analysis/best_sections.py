"""The best-of-run section of a report, for each problem: its figure and its program."""

from __future__ import annotations

import dataclasses
import html
from pathlib import Path
from typing import Any

from snakebot.analysis import plots
from snakebot.analysis.gait import record_gait
from snakebot.analysis.runs import RunData
from snakebot.common import cpg, runfolder
from snakebot.common.formula import formulas
from snakebot.common.genotype import parse_document
from snakebot.worker.hexapod.model import HexapodModels
from snakebot.worker.hexapod.network import LEG_NAMES
from snakebot.worker.hexapod.trial import walk
from snakebot.worker.mjcf import MjcfModels, record_motion

Section = tuple[list[tuple[str, str]], str]  # (figure file, caption) pairs and HTML


def _best_summary(run: RunData) -> dict[str, Any]:
    """The best-of-run block of a run's ``summary.json`` (the run was chosen for it)."""
    if not run.summary or not run.summary.get("best"):
        raise ValueError(f"{run.path} has no best-of-run in its summary")
    return run.summary["best"]


def snakebot_best(best_run: RunData, out: Path) -> tuple[list[tuple[str, str]], str]:
    """The Snakebot's best-of-run: its gait from above and its program as formulas."""
    genotype, metadata = parse_document((best_run.path / runfolder.BEST).read_bytes())
    gait = record_gait(genotype, best_run.config.sim)
    summary = _best_summary(best_run)
    measures = gait.measures.to_dict() if gait.measures else {}
    title = (f"Best gait ({best_run.name}): fitness {summary['fitness']:.1f}, "
             f"{measures.get('gait', gait.status.value)}")
    figures = [(plots.top_view(gait, out / "gait-top.png", title).name, "Best gait from above")]
    if gait.measures is not None:
        traces = plots.ground_traces(gait, best_run.config.sim.control_dt,
                                     out / "ground-traces.png", title)
        figures.append((traces.name, "Its ground-contact traces (dark: at rest; the 2006 "
                                     "paper's Fig. 5b)"))
    gen_h, gen_v = formulas(genotype)
    text = (f"<h2>Best program</h2><p>{html.escape(best_run.name)}, generation "
            f"{html.escape(metadata.get('generation', '?'))}, fitness "
            f"{summary['fitness']:.2f}, heading {summary['heading_deg']:.1f} deg, "
            f"displacement {summary['displacement_m']:.2f} m</p>"
            f"{_measures_table(measures)}"
            f"<pre>GenH = {html.escape(gen_h)}\nGenV = {html.escape(gen_v)}</pre>")
    return figures, text


def mjcf_best(best_run: RunData, out: Path) -> tuple[list[tuple[str, str]], str]:
    """A user robot's best-of-run: its root body's path and its program as formulas."""
    genotype, metadata = parse_document((best_run.path / runfolder.BEST).read_bytes())
    result, _, _ = record_motion(genotype, best_run.config.mjcf, MjcfModels())
    summary = _best_summary(best_run)
    figures = []
    if result.com_path is not None:
        title = f"Best trial ({best_run.name}): fitness {result.fitness:.2f}"
        figures.append((plots.root_path(result.com_path, out / "root-path.png", title).name,
                        "Best trial from above: the root body's path"))
    gen_h, gen_v = formulas(genotype)
    trial = html.escape(best_run.config.mjcf.describe_trial())
    text = (f"<h2>Best program</h2><p>{html.escape(best_run.name)}, generation "
            f"{html.escape(metadata.get('generation', '?'))}, fitness "
            f"{summary['fitness']:.2f} ({trial}), travelled "
            f"{summary['displacement_m']:.2f} m, heading {summary['heading_deg']:.1f} deg "
            f"(re-simulated: {html.escape(result.status.value)}, {result.fitness:.2f})</p>"
            f"<pre>GenH = {html.escape(gen_h)}\nGenV = {html.escape(gen_v)}</pre>")
    return figures, text


def hexapod_best(best_run: RunData, out: Path) -> tuple[list[tuple[str, str]], str]:
    """The hexapod's best-of-run: its footfall diagram and its decoded parameters."""
    genotype, metadata = cpg.parse_document((best_run.path / runfolder.BEST).read_bytes())
    settings = dataclasses.replace(best_run.config.hexapod, stage=2)
    result = walk(cpg.decode(genotype), settings, HexapodModels().get(settings))
    summary = _best_summary(best_run)
    facts = summary.get("facts") or {}
    phases = dict(zip(LEG_NAMES, result.phases_deg, strict=True))
    title = (f"Best walk ({best_run.name}): fitness {summary['fitness']:.1f}, "
             f"{result.gait}")
    figures = []
    if result.contacts.size:
        figures.append((plots.footfall(result.contacts, settings.control_dt, LEG_NAMES,
                                       out / "footfall.png", title).name,
                        "Best walk: footfall diagram of its last 4 s"))
    walked = (f"walked {result.distance_in:.1f} in "
              f"{'forward' if result.distance_in >= 0 else 'backward'}, turned "
              f"{result.turn_deg:.1f} deg") if result.status.value == "ok" else result.error
    text = (f"<h2>Best controller</h2><p>{html.escape(best_run.name)}, generation "
            f"{html.escape(metadata.get('generation', '?'))}, fitness "
            f"{summary['fitness']:.2f}; {html.escape(walked)}</p>"
            f"{_measures_table({'gait': facts.get('gait', result.gait), **phases})}"
            f"<pre>{html.escape(chr(10).join(cpg.describe(genotype)))}</pre>")
    return figures, text


def _measures_table(measures: dict) -> str:
    """The gait measures as a small HTML table (see docs/gaits.md)."""
    if not measures:
        return ""
    cells = "".join(f"<tr><td>{html.escape(k)}</td><td>{html.escape(str(v))}</td></tr>"
                    for k, v in measures.items())
    return f"<table><tr><th>gait measure</th><th>value</th></tr>{cells}</table>"
