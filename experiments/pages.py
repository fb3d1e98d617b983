"""What the experiment scripts share: where pages go, their discussions, writing them."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

from snakebot.analysis.stats import clopper_pearson
from snakebot.common.files import write_atomic

ROOT = Path(__file__).resolve().parent.parent
CAMPAIGNS = ROOT / "experiments" / "campaigns"
EXPERIMENTS = ROOT / "docs" / "experiments"


def success_interval(successes: int, runs: int) -> str:
    """``k/n (low-high)``: successes with their 95% Clopper-Pearson interval."""
    low, high = clopper_pearson(successes, runs)
    return f"{successes}/{runs} ({low:.2f}-{high:.2f})"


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
    """

    heading: str
    lines: list[str]
    runs: int
    discussion: str


def write_robot_sections(name: str, title: str, current: Section, earlier: Section, *,
                         missing: str, superseded: str) -> int:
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

    Returns:
        The exit status (0; 1 if neither section has a run).
    """
    page = [f"# {title}", ""]
    if current.runs:
        page += [f"## {current.heading}", "", *current.lines,
                 *_discussion_text(current.discussion).splitlines(), ""]
    else:
        page += [f"The calibrated robot's {missing} no finished run yet.", ""]
    page += [f"## {earlier.heading}", "",
             f"Kept as a record; {superseded} those issue 35 found not to test what the "
             "paper tested.", "", *earlier.lines,
             *_discussion_text(earlier.discussion).replace("\n## ", "\n### ").splitlines()]
    return publish(EXPERIMENTS / f"{name}.md", page, current.runs + earlier.runs, write=True)


def _discussion_text(name: str) -> str:
    return "".join("\n" + text.lstrip("\n") for text in discussion(name))
