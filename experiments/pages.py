"""What the experiment scripts share: where pages go, their discussions, writing them."""

from __future__ import annotations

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
