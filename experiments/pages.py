"""What the experiment scripts share: where pages go, their discussions, writing them."""

from __future__ import annotations

import dataclasses
import sys
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

from snakebot.analysis.readings import RunHistory
from snakebot.analysis.stats import clopper_pearson
from snakebot.common.files import write_atomic
from snakebot.common.genotype import Genotype, parse_document
from snakebot.common.result import EvalResult
from snakebot.common.sim_config import SimConfig
from snakebot.master.pool import read_programs
from snakebot.problems import PROBLEMS
from snakebot.worker.evaluate import evaluate_genotype
from snakebot.worker.model import ModelCache

ROOT = Path(__file__).resolve().parent.parent
CAMPAIGNS = ROOT / "experiments" / "campaigns"
EXPERIMENTS = ROOT / "docs" / "experiments"


def success_interval(successes: int, runs: int) -> str:
    """``k/n (low-high)``: successes with their 95% Clopper-Pearson interval."""
    low, high = clopper_pearson(successes, runs)
    return f"{successes}/{runs} ({low:.2f}-{high:.2f})"


def reclassified(history: RunHistory, folder: Path, sim: SimConfig,
                 models: ModelCache) -> RunHistory:
    """A run's history with its two read bests' classes re-measured by today's classifier
    (docs/gaits.md; mended in issue 51), where the run's folder keeps their programs: the
    paper's read best (``seed-N.at-target.xml``, at its generation) and ours (the best of
    the final population, the first of ``seed-N.top.xml``, at the last generation). Every
    other generation's best keeps the class recorded during the run.

    Raises:
        ValueError: When a program re-simulated does not give its recorded fitness (the
            settings are not the run's).
    """
    classes: dict[int, str] = {}
    at_target = folder / f"seed-{history.seed}.at-target.xml"
    top = folder / f"seed-{history.seed}.top.xml"
    kept: list[tuple[int, Genotype, float | None]] = []
    if at_target.exists():
        genotype, metadata = parse_document(at_target.read_bytes())
        kept.append((int(metadata["generation"]), genotype, float(metadata["fitness"])))
    if top.exists():
        final = read_programs(top, PROBLEMS["snakebot"])[0]
        kept.append((len(history.best) - 1, final.genotype, final.fitness))
    for generation, genotype, recorded in kept:
        result = resimulated(genotype, sim, models, recorded,
                             f"{folder.name} seed {history.seed}: generation {generation}'s best")
        if result.gait is not None:
            classes[generation] = result.gait.gait
    return history.with_classes(classes)


def resimulated(genotype: Genotype, sim: SimConfig, models: ModelCache,
                recorded: float | None, where: str) -> EvalResult:
    """A recorded program simulated again in its run's settings, so that today's gait
    classifier (docs/gaits.md; mended in issue 51) classes it: the frozen installs that ran
    the campaigns recorded the classes of the classifier before its mending.

    Args:
        genotype: The program.
        sim: Its run's simulation settings.
        models: The compiled models to reuse.
        recorded: The fitness its run recorded for it (None: not checked).
        where: Names the program in the error.

    Returns:
        The evaluation's result (its ``gait`` holds today's measures and class).

    Raises:
        ValueError: When it does not give its recorded fitness (the settings are not the
            run's).
    """
    result = evaluate_genotype(genotype, sim, models)
    if recorded is not None and abs(result.fitness - recorded) > 1e-6 * max(recorded, 1.0):
        raise ValueError(f"{where} gives {result.fitness:.4f} here, recorded {recorded:.4f} "
                         "(the settings are not the run's)")
    return result


def gait_name(result: EvalResult) -> str:
    """Its gait class, or its status where it has no gait measures (a failed evaluation)."""
    return result.gait.gait if result.gait is not None else result.status.value


def best_of_run_gaits(folder: Path, runs: Sequence[dict], sim: SimConfig,
                      models: ModelCache) -> str:
    """The best-of-run programs' gait classes, counted: each run's ``seed-N.best.xml`` in
    ``folder`` re-simulated in ``sim`` (its run's settings) and classed by today's
    classifier (:func:`resimulated`; the summaries keep the class of the classifier that
    ran).

    Raises:
        ValueError: When a program does not give its run's final best.
    """
    counts: Counter[str] = Counter()
    for run in runs:
        kept = folder / f"seed-{run['seed']}.best.xml"
        genotype, _ = parse_document(kept.read_bytes())
        counts[gait_name(resimulated(genotype, sim, models,
                                     float(run["per_generation"]["best_so_far"][-1]),
                                     str(kept)))] += 1
    return ", ".join(f"{name} {count}" for name, count in counts.most_common())


def discussion(name: str) -> list[str]:
    """The page's hand-written discussion (``docs/experiments/<name>/discussion.md``)."""
    path = EXPERIMENTS / name / "discussion.md"
    return [path.read_text(encoding="utf-8")] if path.exists() else []


def publish(page: Path, lines: list[str], runs: int, write: bool) -> int:
    """Write ``page`` when asked and there is something to show; the exit status."""
    if not write:
        return 0
    if runs == 0:
        print(f"no run has finished: {page.name} not written", file=sys.stderr)
        return 1
    write_atomic(page, "\n".join(lines) + "\n")
    print(f"wrote {page}")
    return 0


@dataclasses.dataclass(frozen=True)
class Section:
    """One robot's part of an experiment page.

    Attributes:
        heading: Its heading, without the ``## ``.
        lines: Its lines (set-up, tables, figures).
        runs: Its number of finished runs (0: nothing to show).
        discussion: The folder under docs/experiments whose discussion.md follows it.
        note: Said under its heading (a record's: why it is kept).
    """

    heading: str
    lines: list[str]
    runs: int
    discussion: str
    note: str = ""


def write_robot_sections(name: str, title: str, current: Section, earlier: Section, *,
                         missing: str, superseded: str, records: Sequence[Section] = ()) -> int:
    """Write docs/experiments/<name>.md: the calibrated robot's section with its discussion,
    then the 3 N m robot's kept below as a record (its discussion's headings one level
    down).

    Args:
        name: The page's name (``docs/experiments/<name>.md``).
        title: The page's title.
        current: The calibrated robot's section.
        earlier: The 3 N m robot's section.
        missing: What has no run yet, said when ``current`` has none
            ("campaign (`...`) has").
        superseded: What of the earlier runs did not test what the paper tested.
        records: Sections between the two (earlier runs of the calibrated robot), each
            with its note; the ones without runs are left out.

    Returns:
        The exit status (0; 1 if neither section has a run).
    """
    page = [f"# {title}", ""]
    if current.runs:
        page += [f"## {current.heading}", "", *current.lines,
                 *_discussion_text(current.discussion).splitlines(), ""]
    else:
        page += [f"The calibrated robot's {missing} no finished run yet.", ""]
    for record in (r for r in records if r.runs):
        page += [f"## {record.heading}", "", *([record.note, ""] if record.note else []),
                 *record.lines,
                 *_discussion_text(record.discussion).replace("\n## ", "\n### ").splitlines(),
                 ""]
    page += [f"## {earlier.heading}", "",
             f"Kept as a record; {superseded} those issue 35 found not to test what the "
             "paper tested.", "", *earlier.lines,
             *_discussion_text(earlier.discussion).replace("\n## ", "\n### ").splitlines()]
    runs = current.runs + earlier.runs + sum(r.runs for r in records)
    return publish(EXPERIMENTS / f"{name}.md", page, runs, write=True)


def _discussion_text(name: str) -> str:
    return "".join("\n" + text.lstrip("\n") for text in discussion(name))
