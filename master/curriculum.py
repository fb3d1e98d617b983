"""Curricula: rules that change the simulation settings between generations.

A curriculum reads a generation's results (their fitness and the world's facts, see
:mod:`snakebot.common.worlds`) and returns the settings of the next generation, with the
fields it adds to that generation's log line. It is pure: the evolution loop applies it
after each generation, and on ``--resume`` it rebuilds its settings from the log.

The papers' rising pen is the one rule today: when a program of a generation gets out of
the pen, the walls of the next generation are a quarter diameter higher.
:func:`curriculum_for` chooses a run's curriculum from its settings.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from snakebot.common.result import EvalResult
from snakebot.common.sim_config import SimConfig


class Curriculum(Protocol):
    """A rule that changes the settings between generations.

    Attributes:
        log_fields: The fields it adds to each generation's log line.
    """

    @property
    def log_fields(self) -> tuple[str, ...]:
        """The fields it adds to each generation's log line."""
        ...

    def advance(self, sim: Any,
                results: Sequence[EvalResult]) -> tuple[Any, dict[str, Any]]:
        """The next generation's settings and this generation's log fields.

        Args:
            sim: The settings the generation ran under.
            results: Its results, in population order.
        """
        ...

    def restore(self, sim: Any, records: Sequence[Mapping[str, Any]]) -> Any:
        """The settings of the generation after ``records`` (a resumed run's log)."""
        ...

    def summarise(self, records: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
        """Fields for the run's ``summary.json``."""
        ...


@dataclasses.dataclass(frozen=True)
class RisingPen:
    """The pen's walls rise a quarter diameter each time a generation's program gets out.

    Reads the ``pen`` world's ``left_pen`` fact; logs ``pen_height_quarters`` (the walls of
    the generation) and ``pen_cleared``; sums up ``highest_wall_cleared_quarters``.
    """

    log_fields: tuple[str, ...] = ("pen_height_quarters", "pen_cleared")

    def advance(self, sim: SimConfig,
                results: Sequence[EvalResult]) -> tuple[SimConfig, dict[str, Any]]:
        """Raise the walls if any ``ok`` result left the pen."""
        cleared = any(r.ok and bool(r.facts.get("left_pen")) for r in results)
        fields = {"pen_height_quarters": sim.pen_height_quarters, "pen_cleared": cleared}
        if cleared:
            sim = dataclasses.replace(sim, pen_height_quarters=sim.pen_height_quarters + 1)
        return sim, fields

    def restore(self, sim: SimConfig, records: Sequence[Mapping[str, Any]]) -> SimConfig:
        """The walls as the last logged generation left them."""
        if not records or "pen_height_quarters" not in records[-1]:
            return sim
        last = records[-1]
        return dataclasses.replace(sim, pen_height_quarters=int(last["pen_height_quarters"])
                                   + int(bool(last["pen_cleared"])))

    def summarise(self, records: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
        """``highest_wall_cleared_quarters``: the highest walls a program got over (or None)."""
        return {"highest_wall_cleared_quarters": max(
            (r["pen_height_quarters"] for r in records if r.get("pen_cleared")), default=None)}


# The curriculum of each world that has one (an explicit table: worlds without are static).
CURRICULA: Mapping[str, Curriculum] = {"pen": RisingPen()}


def curriculum_for(sim: Any) -> Curriculum | None:
    """The curriculum of a run's world, or ``None`` when its settings never change (and
    for settings other than the Snakebot's)."""
    return CURRICULA.get(getattr(sim, "env", ""))  # keyed by world: no world, no curriculum
