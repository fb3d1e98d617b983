"""The third problem's settings: any MuJoCo robot a user gives (``[mjcf]``).

A user's model comes as a file (``--problem mjcf --set problem.model=robot.xml``): when the
config is loaded, the master reads it with its includes and the files it names, from the
model's own folder and below, into a bundle (``master/model_files.py``): ``mjcf.model_xml``
holds the MJCF text with its includes inlined and each file attribute naming an asset by its
hash, ``mjcf.model_assets`` the assets' bytes (base64). So a run's ``config.toml`` holds the
model itself, and a request carries the text and the assets' names only: a worker gets the
bytes once, by hash, and never opens a file (docs/mjcf.md). The text is checked against
``common/mjcf_rules.py`` here, on the master and on every worker; what needs MuJoCo
(compiling, sizes, actuators, the tracked body) is ``common/mjcf_model.py``'s.

The fitness (docs/mjcf.md) is gymnasium's locomotion reward integrated over the trial::

    forward_reward_weight x distance + healthy_reward x healthy seconds
        - ctrl_cost_weight x integral of sum(ctrl^2) dt

where the distance is the tracked body's travel over the ground (``fitness = "travel"``, in
any direction) or its displacement along ``forward_axis`` (``"forward"``); with a
``healthy_z_range`` or a ``healthy_max_tilt_deg``, a trial whose tracked body leaves them
ends there (``terminate_when_unhealthy``), or earns no healthy reward while out.
"""

from __future__ import annotations

import base64
import binascii
import dataclasses
import functools
import hashlib
import math
import types
from collections.abc import Mapping
from typing import Any

from snakebot.common.mjcf_rules import (
    ASSET_NAME,
    MAX_ASSET_BYTES,
    MAX_ASSETS,
    MAX_BUNDLE_BYTES,
    MAX_MODEL_BYTES,
    ModelError,
    check_model_text,
)
from snakebot.common.settings import MAX_CONTROL_STEPS, Settings, check_bounds, require

__all__ = ["FITNESSES", "MJCF_BOUNDS", "MjcfConfig", "ModelError", "asset_bytes",
           "encode_assets"]

FITNESSES = ("travel", "forward")
FORWARD_AXES = ("x", "-x", "y", "-y")
MJCF_BOUNDS: Mapping[str, tuple[float, float]] = types.MappingProxyType({
    "timestep": (0.0, 0.1), "control_dt": (1e-5, 1.0), "duration": (0.001, 600.0),
    "max_speed": (0.001, 1e4), "forward_reward_weight": (-1e6, 1e6),
    "ctrl_cost_weight": (0.0, 1e6), "healthy_reward": (-1e6, 1e6),
    "healthy_max_tilt_deg": (0.0, 180.0),
})
MIN_TIMESTEP = 1e-5


def encode_assets(assets: Mapping[str, bytes]) -> tuple[tuple[str, str], ...]:
    """Assets as ``mjcf.model_assets`` holds them: (name, base64) pairs, sorted by name."""
    return tuple((name, base64.b64encode(data).decode("ascii"))
                 for name, data in sorted(assets.items()))


def asset_bytes(pairs: tuple[tuple[str, str], ...]) -> dict[str, bytes]:
    """``mjcf.model_assets`` as bytes by name, each checked against the hash its name
    carries.

    Raises:
        ModelError: On a bad name, bad base64, a hash that does not match, or a bundle
            over its bounds.
    """
    if len(pairs) > MAX_ASSETS:
        raise ModelError(f"the bundle has {len(pairs):,} assets, over the bound of "
                         f"{MAX_ASSETS:,}")
    assets: dict[str, bytes] = {}
    total = 0
    for pair in pairs:
        if len(pair) != 2:
            raise ModelError("mjcf.model_assets holds [name, base64] pairs")
        name, text = pair
        if not ASSET_NAME.fullmatch(name):
            raise ModelError(f"asset name {name[:80]!r} is not a SHA-256 and an extension")
        if len(text) > MAX_ASSET_BYTES * 4 // 3 + 4:
            raise ModelError(f"asset {name} is over the bound of {MAX_ASSET_BYTES:,} bytes")
        try:
            data = base64.b64decode(text, validate=True)
        except (binascii.Error, ValueError):
            raise ModelError(f"asset {name} is not base64") from None
        if hashlib.sha256(data).hexdigest() != name[:64]:
            raise ModelError(f"asset {name}'s bytes do not have the hash its name says")
        total += len(data)
        assets[name] = data
    if total > MAX_BUNDLE_BYTES:
        raise ModelError(f"the bundle's assets take {total:,} bytes, over the bound of "
                         f"{MAX_BUNDLE_BYTES:,}")
    return assets


@dataclasses.dataclass(frozen=True)
class MjcfConfig(Settings):
    """A user's robot and its trial (``[mjcf]``).

    Attributes:
        model_xml: The bundle's MJCF text (read from ``problem.model`` when the config is
            loaded; see the module docstring).
        model_assets: The bundle's assets: (name, base64) pairs; a request carries none
            (a worker gets them by hash).
        duration: Trial length in simulated seconds.
        control_dt: Controller period in seconds; with the model's own physics step it is
            rounded to a whole number of steps.
        timestep: Physics step in seconds; 0 keeps the model's own.
        max_speed: Tracked body speed in m/s above which the trial counts as diverged.
        actuators: The actuators the program drives, by name, in its output order; empty:
            every actuator, in the model's order.
        track_body: The body whose travel is the fitness; empty: the root of the first
            joint's tree (the torso of gymnasium's and dm_control's robots).
        fitness: ``travel`` (over the ground, any direction) or ``forward`` (along
            ``forward_axis``, negative backwards).
        forward_axis: ``x``, ``-x``, ``y`` or ``-y``.
        forward_reward_weight: Fitness per metre of distance.
        ctrl_cost_weight: Fitness lost per second of unit squared control, summed over the
            driven actuators.
        healthy_reward: Fitness per second the robot is healthy.
        healthy_z_range: The tracked body's healthy height range [low, high] in metres;
            empty: no height rule.
        healthy_max_tilt_deg: The tracked body's largest healthy tilt from upright (its
            z axis from the world's), degrees; 180: no tilt rule.
        terminate_when_unhealthy: End the trial when the robot becomes unhealthy (else it
            only earns no healthy reward while it is).
    """

    model_xml: str = ""
    model_assets: tuple[tuple[str, str], ...] = ()
    duration: float = 8.0
    control_dt: float = 0.04
    timestep: float = 0.0
    max_speed: float = 10.0
    actuators: tuple[str, ...] = ()
    track_body: str = ""
    fitness: str = "travel"
    forward_axis: str = "x"
    forward_reward_weight: float = 1.0
    ctrl_cost_weight: float = 0.0
    healthy_reward: float = 0.0
    healthy_z_range: tuple[float, ...] = ()
    healthy_max_tilt_deg: float = 180.0
    terminate_when_unhealthy: bool = True

    def __post_init__(self) -> None:
        check_bounds(self, "mjcf", MJCF_BOUNDS, {"model_xml": MAX_MODEL_BYTES})
        require(self.timestep == 0.0 or self.timestep >= MIN_TIMESTEP,
                f"mjcf.timestep must be 0 (the model's own) or at least {MIN_TIMESTEP:g} s")
        if self.timestep:
            ratio = self.control_dt / self.timestep
            require(abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1,
                    "mjcf.control_dt must be a whole multiple of mjcf.timestep")
        steps = self.duration / self.control_dt
        require(math.isfinite(steps) and self.control_steps <= MAX_CONTROL_STEPS,
                f"a trial of {steps:,.0f} control steps is over the bound of "
                f"{MAX_CONTROL_STEPS:,}")
        require(self.fitness in FITNESSES,
                f"mjcf.fitness must be one of {', '.join(FITNESSES)}, not {self.fitness!r}")
        require(self.forward_axis in FORWARD_AXES, f"mjcf.forward_axis must be one of "
                f"{', '.join(FORWARD_AXES)}, not {self.forward_axis!r}")
        self._check_lists()
        if self.model_xml:
            check_model_text(self.model_xml, self.asset_names if self.model_assets else None)
        if self.model_assets:
            asset_bytes(self.model_assets)

    def _check_lists(self) -> None:
        require(len(self.actuators) <= 1000 and all(0 < len(a) <= 256 for a in self.actuators),
                "mjcf.actuators is a list of at most 1000 actuator names")
        z = self.healthy_z_range
        require(len(z) in (0, 2), "mjcf.healthy_z_range is [low, high] or empty")
        require(all(math.isfinite(v) and abs(v) <= 1e4 for v in z) and (not z or z[0] < z[1]),
                "mjcf.healthy_z_range must be two finite heights in metres, low < high")

    @property
    def asset_names(self) -> frozenset[str]:
        """The names of the bundle's assets."""
        return frozenset(name for name, _ in self.model_assets)

    @functools.cached_property
    def assets(self) -> dict[str, bytes]:
        """The bundle's assets as bytes by name (checked in ``__post_init__``)."""
        return asset_bytes(self.model_assets)

    def bundle_assets(self) -> Mapping[str, bytes]:
        """The bundle's assets, which a worker asks the master for by name."""
        return self.assets

    @property
    def substeps(self) -> int:
        """Physics steps per control step, where the physics step is given (with the
        model's own, the compiled model decides: ``common/mjcf_model.Drive``)."""
        return round(self.control_dt / self.timestep) if self.timestep else 1

    @property
    def healthy_rule(self) -> bool:
        """Whether any healthy rule applies."""
        return bool(self.healthy_z_range) or self.healthy_max_tilt_deg < 180.0

    def describe_trial(self) -> str:
        """The trial, its fitness and its healthy rule."""
        what = ("travel in any direction" if self.fitness == "travel"
                else f"displacement along {self.forward_axis}")
        rules = []
        if self.healthy_z_range:
            rules.append(f"height in [{self.healthy_z_range[0]:g}, "
                         f"{self.healthy_z_range[1]:g}] m")
        if self.healthy_max_tilt_deg < 180.0:
            rules.append(f"tilt under {self.healthy_max_tilt_deg:g} deg")
        healthy = (f"; healthy: {' and '.join(rules)}"
                   + (", else it ends" if self.terminate_when_unhealthy else "")
                   if rules else "")
        return (f"{self.duration:g} s of your robot, fitness {self.forward_reward_weight:g} x "
                f"{what}" + (f" - {self.ctrl_cost_weight:g} x control cost"
                             if self.ctrl_cost_weight else "")
                + (f" + {self.healthy_reward:g} per healthy second" if self.healthy_reward
                   else "") + healthy)

    def to_map(self) -> dict[str, Any]:
        """The ``sim_map`` a request carries: every key but the assets' bytes (a worker
        gets those by the hashes the text names)."""
        mapping = super().to_map()
        mapping.pop("model_assets")
        return mapping
