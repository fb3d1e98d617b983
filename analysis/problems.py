"""The analysis side of every problem: how its programs are watched and its runs drawn.

The same names as ``snakebot.common.problems``: one entry here per problem, beside its
entries there and in the master's and the worker's registries.
"""

from __future__ import annotations

import dataclasses
import types
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from snakebot.analysis.best_sections import Section, hexapod_best, mjcf_best, snakebot_best
from snakebot.analysis.motion import (
    Motion,
    hexapod_motion,
    mjcf_motion,
    snakebot_motion,
    snakebot_traces,
)
from snakebot.analysis.runs import RunData


@dataclasses.dataclass(frozen=True)
class Views:
    """How the analysis shows one problem.

    Attributes:
        motion: ``(document text, settings) -> Motion``: a program's trial to render.
        fitness_label: The fitness axis of its curves.
        program_sizes: Whether its programs vary in size (a size curve says something).
        gait_view: Whether the dashboard animates its programs (a Snakebot's from above).
        best_section: ``(best run, report folder) -> (figures, HTML)``: the report's
            section on the best-of-run.
        traces: ``(document text, settings, out.png, title) -> out.png``: draws where the
            body touched the ground (``snakebot replay --traces``); ``None``: the problem
            has no such figure.
    """

    motion: Callable[[str, Any], Motion]
    fitness_label: str
    program_sizes: bool
    gait_view: bool
    best_section: Callable[[RunData, Path], Section]
    traces: Callable[[str, Any, Path, str], Path] | None = None


VIEWS: Mapping[str, Views] = types.MappingProxyType({
    "snakebot": Views(snakebot_motion, "fitness (100 = two body lengths)", True, True,
                      snakebot_best, snakebot_traces),
    "hexapod": Views(hexapod_motion, "fitness (|L| - T/10, inches)", False, False,
                     hexapod_best),
    "mjcf": Views(mjcf_motion, "distance travelled (m)", True, False, mjcf_best),
})
