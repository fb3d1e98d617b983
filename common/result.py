"""The outcome of one evaluation: a value that every part of the system passes around.

Failures are values: a result always carries a status, and a failed evaluation has fitness
0 and a message in ``error``. The GP ranks every non-``ok`` result below every ``ok`` one.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from snakebot.common.gait import GaitMeasures


class Status(enum.StrEnum):
    """How an evaluation ended."""

    OK = "ok"
    INVALID_GENOTYPE = "invalid_genotype"
    UNSTABLE = "unstable"
    TIMEOUT = "timeout"
    BAD_REQUEST = "bad_request"
    ERROR = "error"
    REFUSED = "refused"  # an engine that does not simulate it as asked (a CPU worker does)


@dataclasses.dataclass(frozen=True)
class EvalResult:
    """Fitness and measurements of one genotype's trial.

    Attributes:
        status: How the evaluation ended.
        fitness: The problem's fitness of an ``ok`` result, else 0: for the Snakebot the
            world's rule (50 x displacement / body length on open ground and among
            obstacles; 120 x the share of the corridor cleared; docs/environments.md), for
            the hexapod inches walked less the turn penalty (docs/hexapod.md).
        displacement_m: Distance the centre of mass moved over the ground, metres.
        heading_deg: Angle between the displacement and the initial body axis (head
            direction), 0..180 degrees; about 90 means sidewinding.
        sim_seconds: Simulated time covered.
        wall_seconds: Wall-clock time the evaluation took.
        error: What went wrong, empty when ``status`` is ``ok``.
        facts: The world's named facts of the trial (``left_pen``, ``wall_quarters``...;
            see :mod:`snakebot.common.worlds`), empty for most worlds and for failures.
        gait: How the robot moved (sidewinding index, gait class...; see
            :mod:`snakebot.common.gait`), ``None`` when no trial completed.
        com_path: Centre-of-mass positions (x, y, z) at every control step, shape
            (steps + 1, 3), or ``None`` when no trial ran.
    """

    status: Status
    fitness: float = 0.0
    displacement_m: float = 0.0
    heading_deg: float = 0.0
    sim_seconds: float = 0.0
    wall_seconds: float = 0.0
    error: str = ""
    facts: Mapping[str, bool | int | float | str] = dataclasses.field(default_factory=dict)
    gait: GaitMeasures | None = None
    com_path: np.ndarray | None = dataclasses.field(default=None, compare=False, repr=False)

    @property
    def ok(self) -> bool:
        """Whether the evaluation succeeded."""
        return self.status is Status.OK

    @classmethod
    def failure(cls, status: Status, error: str, wall_seconds: float = 0.0,
                sim_seconds: float = 0.0) -> EvalResult:
        """A failed evaluation: worst fitness, with the reason."""
        return cls(status=status, error=error, wall_seconds=wall_seconds,
                   sim_seconds=sim_seconds)

    def summary(self) -> dict[str, Any]:
        """The scalar fields as a JSON-ready dict (no path)."""
        return {
            "status": self.status.value,
            "fitness": _clean(self.fitness),
            "displacement_m": _clean(self.displacement_m),
            "heading_deg": _clean(self.heading_deg),
            "sim_seconds": _clean(self.sim_seconds),
            "wall_seconds": _clean(self.wall_seconds),
            "error": self.error,
            "facts": dict(self.facts),
            "gait": None if self.gait is None else self.gait.to_dict(),
        }

    @classmethod
    def from_summary(cls, data: Mapping[str, Any]) -> EvalResult:
        """Rebuild a result from :meth:`summary` output.

        Raises:
            ValueError: When a field is missing or of the wrong kind.
        """
        try:
            return cls(status=_STATUS_OF[data["status"]], fitness=float(data["fitness"]),
                       displacement_m=float(data["displacement_m"]),
                       heading_deg=float(data["heading_deg"]),
                       sim_seconds=float(data["sim_seconds"]),
                       wall_seconds=float(data["wall_seconds"]), error=str(data["error"]),
                       facts=_facts(data.get("facts", {})),
                       gait=None if data.get("gait") is None
                       else GaitMeasures.from_dict(data["gait"]))
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"not an evaluation result: {exc}") from None


MAX_FACTS = 32
_STATUS_OF = {status.value: status for status in Status}  # a dict lookup: the hot path


def _facts(data: Any) -> dict[str, bool | int | float | str]:
    """Checked facts: at most MAX_FACTS short names, each a bool, a finite number or a
    string of at most 32 characters."""
    if type(data) is dict and not data:  # most results carry none
        return {}
    if not isinstance(data, Mapping) or len(data) > MAX_FACTS:
        raise ValueError(f"facts must be a map of at most {MAX_FACTS} entries")
    facts: dict[str, bool | int | float | str] = {}
    for name, value in data.items():
        if not isinstance(name, str) or not 0 < len(name) <= 64:
            raise ValueError("fact names must be short strings")
        number = isinstance(value, (int, float)) and math.isfinite(value)
        if isinstance(value, bool) or number or (isinstance(value, str) and len(value) <= 32):
            facts[name] = value
        else:
            raise ValueError(f"fact {name!r} must be a bool, a finite number or a string "
                             f"of at most 32 characters")
    return facts


def _clean(value: float) -> float:
    value = float(value)
    return value if math.isfinite(value) else 0.0
