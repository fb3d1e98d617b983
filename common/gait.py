"""Gait measures of a trial and the gait class they give: what the robot actually did.

Fitness says how far the robot went; these say how. The worker measures them on every
trial (:func:`snakebot.worker.gait.measure_gait`) and every result carries them. The class
is decided from the measures alone, by :func:`classify`, in this order:

1. ``still``: it moved less than ``STILL_BODY_LENGTHS`` body lengths;
2. ``tumbling``: airborne (no segment on the ground) more than ``AIRBORNE_SHARE`` of the
   time, or touching itself (two segments that are not neighbours in contact) more than
   ``SELF_TOUCH_SHARE`` of the time: knotted, coiled or tangled;
3. ``rolling``: its segments turned over, on average, at least ``ROLL_TURNS`` full turns
   about the horizontal axis across its path (a rolling body or a wheel);
4. ``sidewinding``: sidewinding index at least ``SIDEWINDING_INDEX`` (it moves across its
   own body's axis) and at least ``RESTING_SHARE`` of its ground contacts at rest: the
   2006 paper's picture of sidewinding (Fig. 5b), separate tracks, each laid down while
   that part of the body rests;
5. ``sliding``: across its body too, but its contacts slide or skid instead of resting;
6. ``undulation``: anything else that moves (along its body: undulation, caterpillar).

Until issue 51 (2026-12-24) rule 2 was "elongated less than half the time" and rules 4 and
5 were one (the index alone); 39 programs watched by eye disagreed with that classifier in
11 (docs/experiments/gait-check/), most of them compact sidewinders called tumbling and
skidding bodies called sidewinding.

The sidewinding index: over 1 s windows, the angle between the window's centre-of-mass
displacement and the body's principal axis (PCA of the window's segment positions, each
taken relative to that instant's centre of mass); the displacement-weighted mean of its
|sin|, over the windows in which the body is elongated (head-tail distance over half the
body length, or the PCA eigenvalue ratio over 4) and no two segments overlap. About 1 for a
sidewinder, near 0 for motion along the body.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

GAIT_CLASSES = ("sidewinding", "sliding", "undulation", "rolling", "tumbling", "still")

STILL_BODY_LENGTHS = 0.2
AIRBORNE_SHARE = 0.1
SELF_TOUCH_SHARE = 0.05
ROLL_TURNS = 1.0
SIDEWINDING_INDEX = 0.7
RESTING_SHARE = 0.06
REST_SPEED_FRACTION = 0.2  # a contact rests while its segment moves under this share of the
#                            body's mean speed
TOUCH_GAP_FRACTION = 0.05  # segments closer than (1 + this) diameters touch

_NUMBERS = ("sidewinding_index", "elongation", "elongated_share", "airborne_share",
            "ground_contacts", "max_lift_m", "self_overlap", "roll_turns", "power_w")
_SINCE_ISSUE_51 = ("self_touch", "resting_share")  # absent from earlier records


@dataclasses.dataclass(frozen=True)
class GaitMeasures:
    """How a trial moved.

    Attributes:
        sidewinding_index: 0..1, see the module docstring.
        elongation: Mean head-tail distance over the straight body length (1 = straight).
        elongated_share: Share of the 1 s windows that were elongated and overlap-free
            (those the sidewinding index counts).
        airborne_share: Share of the control steps with no segment touching the ground
            or a fixed obstacle.
        ground_contacts: Mean number of segments touching the ground or a fixed obstacle.
        max_lift_m: Highest any segment's centre rose above its resting height, metres.
        self_overlap: Share of the instants (every 0.2 s) at which two segments that are not
            neighbours overlapped by more than a tenth of a diameter.
        roll_turns: Mean net turns of the segments' cross-sections about the horizontal
            axis across the displacement (a rolling body turns over; a sidewinder's
            segments tilt back and forth without turning over).
        self_touch: Share of the instants (every 0.2 s) at which two segments that are not
            neighbours touch (their centres closer than 1.05 diameters); ``None`` in
            records made before it was measured.
        resting_share: Share of the ground contacts (segment and control step) at which
            that segment rests: its centre moves under ``REST_SPEED_FRACTION`` of the
            body's mean speed; ``None`` in records made before it was measured.
        power_w: Mean mechanical power of all servos, sum of |torque x joint speed|, W.
        cost_of_transport: Energy over weight times displacement (power_w x duration /
            (m g d)); ``None`` when the robot did not move.
        gait: The class :func:`classify` gives.
    """

    sidewinding_index: float
    elongation: float
    elongated_share: float
    airborne_share: float
    ground_contacts: float
    max_lift_m: float
    self_overlap: float
    roll_turns: float
    power_w: float
    cost_of_transport: float | None
    gait: str
    self_touch: float | None = None
    resting_share: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """A JSON- and msgpack-ready dict (numbers rounded to 6 significant digits)."""
        data: dict[str, Any] = {name: float(f"{getattr(self, name):.6g}") for name in _NUMBERS}
        data["cost_of_transport"] = (None if self.cost_of_transport is None
                                     else float(f"{self.cost_of_transport:.6g}"))
        data["gait"] = self.gait
        for name in _SINCE_ISSUE_51:
            value = getattr(self, name)
            data[name] = None if value is None else float(f"{value:.6g}")
        return data

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> GaitMeasures:
        """Read :meth:`to_dict` output (untrusted: from a reply or a file).

        Raises:
            ValueError: When a field is missing, not a finite number, or the class unknown.
        """
        if not isinstance(data, Mapping):
            raise ValueError("gait measures must be a map")
        values: dict[str, Any] = {}
        for name in _NUMBERS:
            values[name] = _finite(data.get(name), name)
        cost = data.get("cost_of_transport")
        values["cost_of_transport"] = None if cost is None else _finite(cost,
                                                                        "cost_of_transport")
        gait = data.get("gait")
        if gait not in GAIT_CLASSES:
            raise ValueError(f"unknown gait class {gait!r} (known: {', '.join(GAIT_CLASSES)})")
        values["gait"] = gait
        for name in _SINCE_ISSUE_51:
            value = data.get(name)
            values[name] = None if value is None else _finite(value, name)
        return cls(**values)


def _finite(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value):
        raise ValueError(f"gait measure {name} must be a finite number, got {value!r}")
    return float(value)


def classify(displacement_body_lengths: float, airborne_share: float, self_touch: float,
             roll_turns: float, sidewinding_index: float, resting_share: float) -> str:
    """The gait class of a trial's measures (see the module docstring for the order).

    Args:
        displacement_body_lengths: Net displacement in body lengths.
        airborne_share: Share of the time with no ground contact.
        self_touch: Share of the time two segments that are not neighbours touched.
        roll_turns: Mean net turns of the segments across the path.
        sidewinding_index: The sidewinding index.
        resting_share: Share of the ground contacts made at rest.

    Returns:
        One of :data:`GAIT_CLASSES`.
    """
    if displacement_body_lengths < STILL_BODY_LENGTHS:
        return "still"
    if airborne_share > AIRBORNE_SHARE or self_touch > SELF_TOUCH_SHARE:
        return "tumbling"
    if roll_turns >= ROLL_TURNS:
        return "rolling"
    if sidewinding_index >= SIDEWINDING_INDEX:
        return "sidewinding" if resting_share >= RESTING_SHARE else "sliding"
    return "undulation"
