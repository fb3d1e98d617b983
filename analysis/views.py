"""The analysis side of a problem: how its programs are watched and its runs drawn.

A problem's module builds its :class:`Views` (``Problem.views``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import Any

from snakebot.analysis.best_sections import Section
from snakebot.analysis.motion import Motion
from snakebot.analysis.runs import RunData


@dataclasses.dataclass(frozen=True)
class Views:
    """How the analysis shows one problem.

    Attributes:
        motion: ``(document text, settings) -> Motion``: a program's trial to render
            (``None``: it has nothing to render).
        fitness_label: The fitness axis of its curves.
        program_sizes: Whether its programs vary in size (a size curve says something).
        gait_view: Whether the dashboard animates its programs (a Snakebot's from above).
        best_section: ``(best run, report folder) -> (figures, HTML)``: the report's
            section on the best-of-run.
        traces: ``(document text, settings, out.png, title) -> out.png``: draws where the
            body touched the ground (``snakebot replay --traces``); ``None``: the problem
            has no such figure.
    """

    motion: Callable[[str, Any], Motion] | None
    fitness_label: str
    program_sizes: bool
    gait_view: bool
    best_section: Callable[[RunData, Path], Section]
    traces: Callable[[str, Any, Path, str], Path] | None = None
