"""What every problem's evaluation settings share: their map, key and digest forms.

A settings section (``[sim]`` for the Snakebot, ``[hexapod]`` for the hexapod) is a frozen
dataclass; mixing in :class:`Settings` gives it the forms it takes along the path: the
``sim_map`` a request carries, the ``sim_key`` the fitness cache keys on and the
``sim_digest`` migrant documents carry; and, from its ``duration``, ``control_dt`` and
``timestep``, the trial's step counts.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import math
from collections.abc import Mapping
from typing import Any

MAX_TEXT = 256  # characters of any text setting (a world's name, a damage spec...)
MAX_PHYSICS_STEPS = 1_000_000  # physics steps of one trial
MAX_BODY_STEPS = 15_000_000  # physics steps x moving bodies (15 segments x 1e6 steps)
MAX_CONTROL_STEPS = 100_000  # controller updates of one trial (each costs Python time)


class ConfigError(ValueError):
    """A config file, override or settings value that cannot be applied."""


def require(condition: bool, message: str, error: type[Exception] = ValueError) -> None:
    """Raise ``error(message)`` unless ``condition``: the settings sections' checks."""
    if not condition:
        raise error(message)


def check_bounds(settings: Any, section: str,
                 bounds: Mapping[str, tuple[float, float]],
                 text_limits: Mapping[str, int] | None = None) -> None:
    """Refuse any numeric setting outside its documented bounds, and any long text.

    Called first in a section's ``__post_init__``, before any arithmetic on the values, so
    that absurd values from an untrusted request (``1e308``, ``2**63 - 1``, NaN) give a
    clear error instead of an overflow, a hang or a huge model.

    Args:
        settings: The section.
        section: Its name, for the messages.
        bounds: Each numeric setting's (low, high).
        text_limits: Characters a text setting may have beyond :data:`MAX_TEXT` (a
            model's text), by name.

    Raises:
        ValueError: Naming the setting and its bounds.
    """
    for field in dataclasses.fields(settings):
        value = getattr(settings, field.name)
        if isinstance(value, str):
            limit = (text_limits or {}).get(field.name, MAX_TEXT)
            if len(value) > limit:
                raise ValueError(f"{section}.{field.name} is longer than {limit:,} "
                                 f"characters")
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            continue
        low, high = bounds[field.name]
        if not (math.isfinite(value) and low <= value <= high):
            raise ValueError(f"{section}.{field.name} = {value!r} is outside its bounds "
                             f"[{low:g}, {high:g}]")


class Settings:
    """Mixin of frozen dataclass settings sections (see the module docstring).

    Attributes:
        duration: Trial length in simulated seconds (every section has it).
        control_dt: Controller period in seconds.
        timestep: Physics step in seconds.
    """

    duration: float
    control_dt: float
    timestep: float

    def to_map(self) -> dict[str, Any]:
        """The ``sim_map``: every key and its value (what a request carries)."""
        mapping: dict[str, Any] = dataclasses.asdict(self)  # type: ignore[call-overload]
        return mapping

    def describe_trial(self) -> str:
        """The trial these settings run, in a line for people (``snakebot evaluate``)."""
        return f"a {self.duration:g} s trial"

    def to_fields(self) -> dict[str, Any]:
        """Every field and its value, to rebuild the section (:meth:`to_map` may leave out
        what a request does not carry)."""
        fields: dict[str, Any] = dataclasses.asdict(self)  # type: ignore[call-overload]
        return fields

    def bundle_assets(self) -> Mapping[str, bytes]:
        """The files its model's text names, by content-addressed name: what a worker may
        ask the master for (none here: a model built from the settings alone)."""
        return {}

    @functools.cached_property
    def key(self) -> str:
        """The ``sim_key``: canonical text of every setting (the fitness cache's key)."""
        return json.dumps(self.to_map(), sort_keys=True)

    @functools.cached_property
    def digest(self) -> str:
        """The ``sim_digest``: a short hash of :attr:`key` (carried by migrant documents)."""
        return hashlib.sha256(self.key.encode()).hexdigest()[:16]

    @property
    def control_steps(self) -> int:
        """Controller (servo) updates in one trial: ``duration / control_dt``."""
        return round(self.duration / self.control_dt)

    @property
    def substeps(self) -> int:
        """Physics steps per control step: ``control_dt / timestep``."""
        return round(self.control_dt / self.timestep)
