"""The numbers of generated MJCF text: one way to write them, for every model builder."""

from __future__ import annotations


def numbers(*values: float, digits: int | None = None) -> str:
    """Values as an MJCF attribute (``"0.1 0.0 0.05"``): each in full (``repr``), or
    rounded to ``digits`` decimals first (the worlds' and the hexapod's layouts)."""
    return " ".join(repr(float(v) if digits is None else round(float(v), digits))
                    for v in values)
