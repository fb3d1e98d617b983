"""Frozen configuration sections, loaded once from TOML and overridden from the command line.

Each section of a config file (``[sim]``, ``[genotype]``, ...) maps onto one frozen
dataclass. Unknown sections or keys are refused with a message that names them, so a typo
in a config file never passes silently.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, TypeVar

T = TypeVar("T")


class ConfigError(ValueError):
    """A config file or override that cannot be applied."""


@dataclasses.dataclass(frozen=True)
class GenotypeLimits:
    """Bounds on genotype documents, enforced before anything is compiled.

    The defaults are generous enough for bloated GP programs of thousands of nodes.

    Attributes:
        max_bytes: Largest accepted document, in bytes of UTF-8 text.
        max_nodes: Largest number of expression nodes over both branches.
        max_depth: Deepest expression tree (a lone terminal has depth 1).
    """

    max_bytes: int = 2_000_000
    max_nodes: int = 20_000
    max_depth: int = 200

    def __post_init__(self) -> None:
        _require(self.max_bytes > 0, "genotype.max_bytes must be positive")
        _require(self.max_nodes > 0, "genotype.max_nodes must be positive")
        # libxml2 refuses documents nested deeper than 256 elements; the genotype and the
        # branch element take two of those levels.
        _require(0 < self.max_depth <= 254, "genotype.max_depth must be in 1..254")


@dataclasses.dataclass(frozen=True)
class SimConfig:
    """The Snakebot model and its trial.

    Defaults are the brief's measured ones (MuJoCo, 8 ms step, middle-rooted chain).

    Attributes:
        segments: Number of spherical segments (joints = segments - 1).
        diameter: Segment diameter in metres.
        segment_mass: Mass of one segment in kg.
        joint_limit_deg: Symmetric limit of every hinge, in degrees.
        kp: Position-servo gain in N m/rad.
        torque_limit: Servo torque limit in N m.
        armature: Joint armature (reflected rotor inertia) in kg m^2.
        damping: Joint damping in N m s/rad.
        friction: Sliding friction coefficient of every contact.
        timestep: Physics step in seconds.
        control_dt: Controller period in seconds (a multiple of ``timestep``).
        duration: Trial length in simulated seconds.
        integrator: MuJoCo integrator name.
        solver: MuJoCo constraint solver name.
        forward_only: Fitness counts displacement along the head direction only.
        env: Name of the environment (``flat``; more in later versions).
        max_com_speed: Centre-of-mass speed in m/s above which the state counts as diverged.
        max_com_height: Centre-of-mass height in metres above which it counts as diverged.
    """

    segments: int = 15
    diameter: float = 0.1
    segment_mass: float = 0.5
    joint_limit_deg: float = 45.0
    kp: float = 50.0
    torque_limit: float = 5.0
    armature: float = 0.05
    damping: float = 0.5
    friction: float = 1.0
    timestep: float = 0.008
    control_dt: float = 0.04
    duration: float = 16.0
    integrator: str = "implicitfast"
    solver: str = "Newton"
    forward_only: bool = False
    env: str = "flat"
    max_com_speed: float = 10.0
    max_com_height: float = 1.0

    def __post_init__(self) -> None:
        _require(self.segments >= 2, "sim.segments must be at least 2")
        for name in ("diameter", "segment_mass", "kp", "torque_limit", "timestep",
                     "control_dt", "duration", "max_com_speed", "max_com_height"):
            value = getattr(self, name)
            _require(math.isfinite(value) and value > 0, f"sim.{name} must be a positive number")
        for name in ("armature", "damping", "friction"):
            value = getattr(self, name)
            _require(math.isfinite(value) and value >= 0, f"sim.{name} must be >= 0")
        _require(0 < self.joint_limit_deg <= 180, "sim.joint_limit_deg must be in (0, 180]")
        ratio = self.control_dt / self.timestep
        _require(abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1,
                 "sim.control_dt must be a whole multiple of sim.timestep")
        steps = self.duration / self.control_dt
        _require(abs(steps - round(steps)) < 1e-9,
                 "sim.duration must be a whole multiple of sim.control_dt")
        _require(self.integrator in ("Euler", "implicit", "implicitfast", "RK4"),
                 "sim.integrator must be one of Euler, implicit, implicitfast, RK4")
        _require(self.solver in ("Newton", "CG", "PGS"), "sim.solver must be Newton, CG or PGS")
        _require(self.env == "flat", f"sim.env {self.env!r} is unknown (known: flat)")

    @property
    def joints(self) -> int:
        """Number of universal joints (neighbour pairs)."""
        return self.segments - 1

    @property
    def control_steps(self) -> int:
        """Number of controller updates in one trial."""
        return round(self.duration / self.control_dt)

    @property
    def substeps(self) -> int:
        """Physics steps per control step."""
        return round(self.control_dt / self.timestep)

    @property
    def body_length(self) -> float:
        """Length of the straight robot in metres."""
        return self.segments * self.diameter

    @property
    def joint_limit(self) -> float:
        """Joint limit in radians."""
        return math.radians(self.joint_limit_deg)


@dataclasses.dataclass(frozen=True)
class Config:
    """A whole resolved configuration: one attribute per section."""

    sim: SimConfig = dataclasses.field(default_factory=SimConfig)
    genotype: GenotypeLimits = dataclasses.field(default_factory=GenotypeLimits)


def _require(condition: bool, message: str) -> None:
    if not condition:
        raise ConfigError(message)


def _coerce(value: Any, annotation: Any, where: str) -> Any:
    """Check (and where lossless, convert) ``value`` to the field's annotated type."""
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        for option in typing.get_args(annotation):
            if option is type(None) and value is None:
                return None
            try:
                return _coerce(value, option, where)
            except ConfigError:
                continue
        raise ConfigError(f"{where}: {value!r} does not fit {annotation}")
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where}: expected a list, got {value!r}")
        (item_type, *_rest) = typing.get_args(annotation)
        return tuple(_coerce(v, item_type, where) for v in value)
    if annotation is bool:
        if isinstance(value, bool):
            return value
    elif annotation is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
    elif annotation is float:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
    elif annotation is str:
        if isinstance(value, str):
            return value
    else:
        return value
    raise ConfigError(f"{where}: expected {annotation.__name__}, got {value!r}")


def section_from_mapping(cls: type[T], mapping: Mapping[str, Any], section: str) -> T:
    """Build one frozen config section from a mapping, refusing unknown keys.

    Args:
        cls: The dataclass of the section.
        mapping: Keys and values read from TOML or overrides.
        section: Section name, for error messages.

    Returns:
        The section instance.

    Raises:
        ConfigError: On an unknown key, a wrongly typed value or a failed check.
    """
    hints = typing.get_type_hints(cls)
    fields = {f.name for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    unknown = sorted(set(mapping) - fields)
    if unknown:
        raise ConfigError(f"unknown key(s) in [{section}]: {', '.join(unknown)} "
                          f"(known: {', '.join(sorted(fields))})")
    values = {k: _coerce(v, hints[k], f"{section}.{k}") for k, v in mapping.items()}
    return cls(**values)


def parse_override(text: str) -> tuple[str, str, Any]:
    """Parse a ``section.key=value`` override; the value is read as TOML, else as a string.

    Args:
        text: The override as typed on the command line.

    Returns:
        ``(section, key, value)``.

    Raises:
        ConfigError: When the text is not of the form ``section.key=value``.
    """
    name, sep, raw = text.partition("=")
    section, dot, key = name.strip().partition(".")
    if not sep or not dot or not section or not key:
        raise ConfigError(f"override {text!r} is not of the form section.key=value")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return section, key, value


def merge_overrides(data: Mapping[str, Any], overrides: Iterable[str]) -> dict[str, Any]:
    """Return a copy of the TOML data with ``section.key=value`` overrides applied."""
    merged: dict[str, Any] = {k: dict(v) if isinstance(v, Mapping) else v
                              for k, v in data.items()}
    for text in overrides:
        section, key, value = parse_override(text)
        merged.setdefault(section, {})
        if not isinstance(merged[section], dict):
            raise ConfigError(f"override {text!r}: {section} is not a section")
        merged[section][key] = value
    return merged


def config_from_mapping(data: Mapping[str, Any]) -> Config:
    """Build a :class:`Config` from parsed TOML data.

    Raises:
        ConfigError: On an unknown section or key, or a value that fails its checks.
    """
    sections = {f.name: f for f in dataclasses.fields(Config)}
    unknown = sorted(set(data) - set(sections))
    if unknown:
        raise ConfigError(f"unknown config section(s): {', '.join(unknown)} "
                          f"(known: {', '.join(sections)})")
    hints = typing.get_type_hints(Config)
    built = {}
    for name, value in data.items():
        if not isinstance(value, Mapping):
            raise ConfigError(f"[{name}] must be a table of keys")
        built[name] = section_from_mapping(hints[name], value, name)
    return Config(**built)


def load_config(path: Path | None = None, overrides: Iterable[str] = ()) -> Config:
    """Load a TOML config file (or the defaults) and apply command-line overrides.

    Args:
        path: A TOML file, or ``None`` for the built-in defaults.
        overrides: ``section.key=value`` strings, applied in order.

    Returns:
        The resolved configuration.

    Raises:
        ConfigError: When the file cannot be read or parsed, or a value is refused.
    """
    data: dict[str, Any] = {}
    if path is not None:
        try:
            data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
        except OSError as exc:
            raise ConfigError(f"cannot read config {path}: {exc.strerror}") from exc
        except tomllib.TOMLDecodeError as exc:
            raise ConfigError(f"config {path} is not valid TOML: {exc}") from exc
    return config_from_mapping(merge_overrides(data, overrides))


def config_to_dict(config: Any) -> dict[str, Any]:
    """A plain nested dict of a config (for writing the resolved config of a run)."""
    return dataclasses.asdict(config)
