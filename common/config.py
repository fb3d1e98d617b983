"""Frozen configuration sections, loaded once from TOML and overridden from the command line.

Each section of a config file (``[sim]``, ``[genotype]``, ...) maps onto one frozen
dataclass. Unknown sections or keys are refused with a message that names them, so a typo
in a config file never passes silently. Overrides are typed :class:`Override` triples;
``--set section.key=value`` text becomes one through :func:`parse_override`, the only place
where a value is read from text. The resolved config is written back as TOML by ``tomli-w``
(:func:`config_to_toml`), and reads back to an equal config.

The shared sections are here; every problem's own sections (its evaluation settings and
its search engine's parameters) come from its module in ``snakebot.problems``, whose
registry is the one list of them: the Snakebot's ``[sim]`` is ``common/sim_config.py``, the
GP's ``[gp]`` ``common/gp_config.py``, the hexapod's ``common/hexapod_config.py``, a user
robot's ``common/mjcf_config.py``.
"""

from __future__ import annotations

import dataclasses
import functools
import tomllib
import types
import typing
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple, TypeVar

import tomli_w

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.map_elites_config import MapElitesConfig
from snakebot.common.problem_config import ProblemConfig
from snakebot.common.protocol import PREFIX, valid_key_chunk
from snakebot.common.settings import ConfigError as ConfigError
from snakebot.common.settings import require
from snakebot.common.stages import (
    STAGE_SECTIONS,
    SeedingConfig,
    StageConfig,
    stage_from_mapping,
    stage_to_mapping,
)
from snakebot.common.worker_config import ENGINES, WorkerConfig

T = TypeVar("T")


@dataclasses.dataclass(frozen=True)
class RunConfig:
    """One evolution run: seed, evaluation resources, output.

    Attributes:
        seed: Seed of the run's one random generator.
        workers: Local evaluation processes (0 = evaluate in the master process); ignored
            when ``transport.connect`` names a router (the workers are elsewhere).
        evaluator: ``zenoh`` (an embedded router and worker processes, the default) or
            ``pool`` (a plain local process pool, no Zenoh).
        eval_wall_limit_s: Wall-clock bound of one evaluation in a worker.
        eval_retries: Times a failed or lost evaluation is retried before it scores worst.
        no_worker_timeout_s: End the run (its files written, resumable) after this long
            with no live worker (0 = wait for workers for ever).
        out: Run directory ("" = runs/<date>-<time>-seed<seed>).
        engine: ``mujoco`` (every worker on the CPU engine, bit-for-bit runs) or ``warp``:
            workers on MuJoCo Warp are taken too, given whole batches, and the referee
            corrects their new bests with the CPU engine's trial (docs/simulation.md);
            the embedded default then starts one warp worker and ``workers - 1`` CPU ones.
    """

    seed: int = 1
    workers: int = 2
    evaluator: str = "zenoh"
    eval_wall_limit_s: float = 30.0
    eval_retries: int = 2
    no_worker_timeout_s: float = 0.0
    out: str = ""
    engine: str = "mujoco"

    def __post_init__(self) -> None:
        _require(self.workers >= 0, "run.workers must be >= 0")
        _require(self.evaluator in ("zenoh", "pool"), "run.evaluator must be zenoh or pool")
        _require(self.eval_wall_limit_s > 0, "run.eval_wall_limit_s must be positive")
        _require(self.eval_retries >= 0, "run.eval_retries must be >= 0")
        _require(self.no_worker_timeout_s >= 0, "run.no_worker_timeout_s must be >= 0")
        _require(self.engine in ENGINES, f"run.engine must be one of {', '.join(ENGINES)}")


@dataclasses.dataclass(frozen=True)
class TransportConfig:
    """The Zenoh transport between masters and workers.

    Attributes:
        connect: Router endpoints to connect to; empty = start an embedded local router.
        listen: The router's listen endpoint (``snakebot router``).
        zenoh_config: A JSON5 Zenoh config file for sessions ("" = the built-in default,
            the same as deploy/zenoh/client.json5); ``connect`` overrides its endpoints.
        query_timeout_s: Bound of one evaluation query; keep it above the workers' wall
            limit per evaluation.
        key_prefix: First chunk of every key, so that deployments can share a router.
        connect_patience_s: How long a client keeps trying to reach the router at start.
        verify_fraction: Share of results checked on a second worker, for pools that are
            not trusted (0 = none; see master/verification.py).
        verify_best: Check every generation's best result on a second worker too.
        verify_tolerance: Relative fitness difference two workers may show and agree.
        referee: Accept a worker's result that would be a new best of the run only once
            the master's own in-process trial of the same document agrees with it (one
            simulation per new best; docs/protocol.md). A result that does not is
            discarded and its worker quarantined. Off only for pools that are trusted.
        live: Put the run's progress on the live key space for dashboards
            (docs/dashboard.md; Zenoh runs only).
    """

    connect: tuple[str, ...] = ()
    listen: str = "tcp/127.0.0.1:7447"
    zenoh_config: str = ""
    query_timeout_s: float = 60.0
    key_prefix: str = PREFIX
    connect_patience_s: float = 30.0
    verify_fraction: float = 0.0
    verify_best: bool = False
    verify_tolerance: float = 1e-6
    referee: bool = True
    live: bool = True

    def __post_init__(self) -> None:
        _require(0.0 <= self.verify_fraction <= 1.0, "transport.verify_fraction must be in "
                 "[0, 1]")
        _require(0.0 <= self.verify_tolerance < 1.0, "transport.verify_tolerance must be in "
                 "[0, 1)")
        _require(self.connect_patience_s >= 0, "transport.connect_patience_s must be >= 0")
        _require(self.query_timeout_s > 0, "transport.query_timeout_s must be positive")
        _require(valid_key_chunk(self.key_prefix),
                 "transport.key_prefix must be one key chunk without wildcards")


TOPOLOGIES = ("ring", "full", "random")
EMIGRANT_POLICIES = ("best", "tournament")


@dataclasses.dataclass(frozen=True)
class IslandsConfig:
    """The island model: several masters that migrate their best programs.

    Attributes:
        count: Islands that ``snakebot evolve --islands`` starts (1 = no islands).
        interval: Generations between emigrations (an island publishes after generations
            interval - 1, 2 interval - 1, ...); 0 turns migration off: the islands run
            side by side, each sending nothing and taking nothing in (the control that
            tells what migration itself adds).
        migrants: Programs per emigration (k).
        topology: Whom an island takes immigrants from: ``ring`` (its predecessor in name
            order among the live islands), ``full`` (every other island) or ``random``
            (``degree`` others, chosen from a seed).
        degree: Sources per island for the ``random`` topology.
        emigrants: ``best`` (the k best by score) or ``tournament`` (k tournament winners).
        topology_seed: Seed of the ``random`` topology.
    """

    count: int = 1
    interval: int = 5
    migrants: int = 4
    topology: str = "ring"
    degree: int = 2
    emigrants: str = "best"
    topology_seed: int = 0

    def __post_init__(self) -> None:
        _require(self.count >= 1, "islands.count must be >= 1")
        _require(self.interval >= 0, "islands.interval must be >= 0 (0: no migration)")
        _require(self.migrants >= 1, "islands.migrants must be >= 1")
        _require(self.topology in TOPOLOGIES,
                 f"islands.topology must be one of {', '.join(TOPOLOGIES)}")
        _require(self.degree >= 1, "islands.degree must be >= 1")
        _require(self.emigrants in EMIGRANT_POLICIES,
                 f"islands.emigrants must be one of {', '.join(EMIGRANT_POLICIES)}")


def _default_sections() -> dict[str, Any]:
    """Every registered problem's sections, at their defaults."""
    from snakebot.problems import SECTIONS

    return {name: kind() for name, kind in SECTIONS.items()}


@dataclasses.dataclass(frozen=True)
class Config:
    """A whole resolved configuration: one attribute per shared section, and the sections
    of every registered problem (``snakebot.problems``) in ``sections``.

    ``problem`` says what the run evolves; its problem reads its own sections (the
    Snakebot ``[sim]`` and ``[gp]``, the hexapod ``[hexapod]`` and ``[ga]``, a user's
    robot ``[mjcf]`` and ``[gp]``), and the other problems' sections are ignored. A
    problem section reads as an attribute too (``config.sim``). ``island_overrides`` holds
    per-island overrides, ``{name: {section: {key: value}}}``, read from
    ``[island.NAME.SECTION]`` tables; :func:`for_island` applies them. ``stages``
    (``[[stages]]`` tables) split a run into stages; :func:`for_stage` resolves one, and a
    staged run's generation budget is the sum of its stages'.
    """

    problem: ProblemConfig = dataclasses.field(default_factory=ProblemConfig)
    genotype: GenotypeLimits = dataclasses.field(default_factory=GenotypeLimits)
    run: RunConfig = dataclasses.field(default_factory=RunConfig)
    transport: TransportConfig = dataclasses.field(default_factory=TransportConfig)
    islands: IslandsConfig = dataclasses.field(default_factory=IslandsConfig)
    seeding: SeedingConfig = dataclasses.field(default_factory=SeedingConfig)
    map_elites: MapElitesConfig = dataclasses.field(default_factory=MapElitesConfig)
    worker: WorkerConfig = dataclasses.field(default_factory=WorkerConfig)
    stages: tuple[StageConfig, ...] = ()
    island_overrides: Mapping[str, Mapping[str, Mapping[str, Any]]] = dataclasses.field(
        default_factory=dict)
    sections: Mapping[str, Any] = dataclasses.field(default_factory=_default_sections)

    def __getattr__(self, name: str) -> Any:
        sections = self.__dict__.get("sections")  # not there while unpickling
        if sections is not None and name in sections:
            return sections[name]
        raise AttributeError(f"a config has no section {name!r}")

    def section(self, name: str) -> Any:
        """A problem section (``sim``, ``gp``...).

        Raises:
            KeyError: For a section no registered problem has.
        """
        return self.sections[name]

    def with_section(self, name: str, value: Any) -> Config:
        """The config with one problem section replaced."""
        return self.replaced(**{name: value})

    def replaced(self, **changes: Any) -> Config:
        """The config with some shared sections and problem sections replaced, by name
        (``config.replaced(sim=..., run=...)``).

        Raises:
            KeyError: For a name that is no section.
        """
        shared = {k: v for k, v in changes.items() if k not in self.sections}
        unknown = sorted(set(shared) - set(_SECTIONS))
        if unknown:
            raise KeyError(f"no config section {', '.join(unknown)}")
        sections = {k: v for k, v in changes.items() if k in self.sections}
        return dataclasses.replace(self, **shared, sections={**self.sections, **sections})

    @classmethod
    def of(cls, **sections: Any) -> Config:
        """A config of the defaults with some sections given, shared or a problem's
        (``Config.of(sim=SimConfig(duration=1.0), run=RunConfig(seed=5))``)."""
        return cls().replaced(**sections)


# The TOML table of each Config attribute (the same name, but for the island overrides);
# the problem sections are tables of their own, between [problem] and [genotype].
_TABLE_OF = {"island_overrides": "island"}
_ATTRIBUTE_OF = {table: attribute for attribute, table in _TABLE_OF.items()}
_SECTIONS = tuple(f.name for f in dataclasses.fields(Config) if f.name != "sections")


class Override(NamedTuple):
    """One typed override: ``section.key = value``.

    ``section`` is a config section (``sim``, ``gp``...), or ``island`` with ``key`` of the
    form ``NAME.SECTION.KEY`` for a per-island override.
    """

    section: str
    key: str
    value: Any


def _require(condition: bool, message: str) -> None:
    require(condition, message, ConfigError)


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
            try:
                return float(value)
            except OverflowError:  # an integer beyond any float
                raise ConfigError(f"{where}: {value!r} is out of range") from None
    elif annotation is str:
        if isinstance(value, str):
            return value
    else:
        return value
    raise ConfigError(f"{where}: expected {annotation.__name__}, got {value!r}")


@functools.cache
def _type_hints(cls: Any) -> dict[str, Any]:
    return typing.get_type_hints(cls)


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
    section_class: Any = cls  # a dataclass, hashable (typing sees only type[T])
    hints = _type_hints(section_class)
    fields = {f.name for f in dataclasses.fields(section_class)}
    unknown = sorted(set(mapping) - fields)
    if unknown:
        raise ConfigError(f"unknown key(s) in [{section}]: {', '.join(unknown)} "
                          f"(known: {', '.join(sorted(fields))})")
    values = {k: _coerce(v, hints[k], f"{section}.{k}") for k, v in mapping.items()}
    try:
        return cls(**values)
    except ConfigError:
        raise
    except (ValueError, OverflowError) as exc:  # a section's own checks, as config errors
        raise ConfigError(str(exc)) from None


def parse_override(text: str) -> Override:
    """Parse a ``section.key=value`` override; the value is read as TOML, else as a string.

    A value that is not TOML (``sim.env=pen``) is taken as the bare text; a quoted TOML
    string (``run.out="runs\\try1"``) follows TOML's escapes.

    Args:
        text: The override as typed on the command line.

    Returns:
        The typed override.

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
    return Override(section, key.strip(), value)


def toml_value(value: Any) -> str:
    """A value as TOML text, for a ``--set section.key=VALUE`` handed to another process."""
    return tomli_w.dumps({"v": value})[len("v = "):].rstrip("\n")


def merge_overrides(data: Mapping[str, Any], overrides: Iterable[Override]) -> dict[str, Any]:
    """Return a copy of the TOML data with the overrides applied, in order.

    Raises:
        ConfigError: When an override names no section, or a malformed island override.
    """
    merged: dict[str, Any] = {k: dict(v) if isinstance(v, Mapping) else v
                              for k, v in data.items()}
    for section, key, value in overrides:
        if section == "island":  # island.NAME.SECTION.KEY=value
            name, _, rest = key.partition(".")
            inner, _, leaf = rest.partition(".")
            if not name or not inner or not leaf:
                raise ConfigError(f"override island.{key} is not of the form "
                                  f"island.NAME.section.key=value")
            islands = merged.setdefault("island", {})
            islands[name] = {k: dict(v) for k, v in islands.get(name, {}).items()}
            islands[name].setdefault(inner, {})[leaf] = value
            continue
        merged.setdefault(section, {})
        if not isinstance(merged[section], dict):
            raise ConfigError(f"override {section}.{key}: {section} is not a section")
        merged[section][key] = value
    return merged


def _tables() -> list[str]:
    """Every TOML table a config may have, in the order it is written."""
    from snakebot.problems import SECTIONS

    shared = [_TABLE_OF.get(name, name) for name in _SECTIONS]
    return [shared[0], *SECTIONS, *shared[1:]]


def config_from_mapping(data: Mapping[str, Any]) -> Config:
    """Build a :class:`Config` from parsed TOML data.

    Raises:
        ConfigError: On an unknown section or key, or a value that fails its checks.
    """
    from snakebot.problems import PROBLEMS, SECTIONS

    tables = _tables()
    unknown = sorted(set(data) - set(tables))
    if unknown:
        raise ConfigError(f"unknown config section(s): {', '.join(unknown)} "
                          f"(known: {', '.join(tables)})")
    hints = _type_hints(Config)
    built: dict[str, Any] = {}
    sections = _default_sections()
    for table, value in data.items():
        if not isinstance(value, Mapping) and table != "stages":
            raise ConfigError(f"[{table}] must be a table of keys")
        attribute = _ATTRIBUTE_OF.get(table, table)
        if attribute == "island_overrides":
            built[attribute] = _island_overrides(value)
        elif attribute == "stages":
            built[attribute] = _stages(value)
        elif attribute in SECTIONS:
            sections[attribute] = section_from_mapping(SECTIONS[attribute], value, table)
        else:
            built[attribute] = section_from_mapping(hints[attribute], value, table)
    config = Config(**built, sections=sections)
    problem = PROBLEMS[config.problem.name]
    if config.problem.model and not problem.uses_model_file:
        raise ConfigError(f"problem.model names a robot's model file, which problem "
                          f"{problem.name} does not read (the mjcf problem does: "
                          f"--problem mjcf)")
    config = problem.resolve(config)
    if config.stages:  # a staged run's budget is its stages'
        total = sum(stage.generations for stage in config.stages)
        config = config.with_section("gp", dataclasses.replace(config.gp, generations=total))
    for island in config.island_overrides:
        for_island(config, island)  # refuse a bad per-island override now, not mid-run
    for index in range(len(config.stages)):
        for_stage(config, index)  # and a bad stage
    return config


def _stages(value: Any) -> tuple[StageConfig, ...]:
    if not isinstance(value, (list, tuple)):
        raise ConfigError("stages must be an array of tables ([[stages]])")
    try:
        stages = tuple(stage_from_mapping(item) for item in value)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    names = [stage.name for stage in stages]
    if len(set(names)) != len(names):
        raise ConfigError(f"stages: names must differ, got {names}")
    return stages


def for_stage(config: Config, index: int) -> Config:
    """The config of stage ``index``: the shared sections with the stage's ``sim`` and
    ``gp`` keys, and ``gp.generations`` = the generation at which the stage ends.

    Raises:
        ConfigError: When a stage's override is refused.
    """
    stage = config.stages[index]
    data = config_to_dict(config)
    for section in STAGE_SECTIONS:
        data[section] = {**data[section], **getattr(stage, section)}
    data["gp"]["generations"] = sum(s.generations for s in config.stages[:index + 1])
    data.pop("stages", None)
    data.pop("island", None)
    try:
        resolved = config_from_mapping(data)
    except ConfigError as exc:
        raise ConfigError(f"[[stages]] {stage.name}: {exc}") from None
    return dataclasses.replace(resolved, stages=config.stages,
                               island_overrides=config.island_overrides)


def _island_overrides(value: Mapping[str, Any]) -> dict[str, dict[str, dict[str, Any]]]:
    overrides: dict[str, dict[str, dict[str, Any]]] = {}
    for island, sections in value.items():
        if not isinstance(sections, Mapping) or not all(
                isinstance(v, Mapping) for v in sections.values()):
            raise ConfigError(f"[island.{island}] must hold tables such as "
                              f"[island.{island}.gp]")
        if "island" in sections or "islands" in sections:
            raise ConfigError(f"[island.{island}] cannot override the island settings")
        overrides[str(island)] = {k: dict(v) for k, v in sections.items()}
    return overrides


def for_island(config: Config, name: str) -> Config:
    """The config of one island: the shared sections with its ``[island.NAME]`` overrides.

    Raises:
        ConfigError: When an override is refused.
    """
    data = config_to_dict(config)
    overrides = data.pop("island", {}).get(name, {})
    for section, values in overrides.items():
        if section not in data:
            raise ConfigError(f"[island.{name}.{section}]: unknown config section")
        data[section] = {**data[section], **values}
    try:
        resolved = config_from_mapping(data)
    except ConfigError as exc:
        raise ConfigError(f"[island.{name}]: {exc}") from None
    return dataclasses.replace(resolved, island_overrides=config.island_overrides)


def merge_tables(base: Mapping[str, Any], layer: Mapping[str, Any]) -> dict[str, Any]:
    """Return ``base`` with ``layer`` on top: a table's keys are merged one by one (the
    layer's win), anything else (``[[stages]]``...) is replaced whole.

    Args:
        base: Parsed TOML data.
        layer: Parsed TOML data applied over it.

    Returns:
        A new mapping; neither argument is changed.
    """
    merged = {k: dict(v) if isinstance(v, Mapping) else v for k, v in base.items()}
    for section, values in layer.items():
        if isinstance(values, Mapping) and isinstance(merged.get(section), dict):
            merged[section] = {**merged[section], **values}
        else:
            merged[section] = dict(values) if isinstance(values, Mapping) else values
    return merged


def read_toml(path: Path) -> dict[str, Any]:
    """One config file's parsed TOML.

    Raises:
        ConfigError: When the file cannot be read or parsed.
    """
    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as exc:
        raise ConfigError(f"cannot read config {path}: {exc.strerror}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"config {path} is not valid TOML: {exc}") from exc


def load_config(path: Path | Sequence[Path] | None = None,
                overrides: Iterable[Override] = ()) -> Config:
    """Load a TOML config file (or several, or the defaults) and apply overrides.

    Args:
        path: A TOML file; or several, each one's keys over the ones before (a robot's
            file such as ``configs/paper.toml`` over an experiment's); or ``None`` for the
            built-in defaults.
        overrides: Typed overrides, applied in order (see :func:`parse_override` for
            ``--set`` text).

    Returns:
        The resolved configuration.

    Raises:
        ConfigError: When a file cannot be read or parsed, or a value is refused.
    """
    overrides = list(overrides)
    data = merge_overrides(read_tomls(path), overrides)
    refuse_other_problems_overrides(problem_name_of(data), overrides)
    return config_from_mapping(data)


def refuse_other_problems_overrides(problem: str, overrides: Sequence[Override]) -> None:
    """Refuse a ``--set`` of a section only other problems read (``mjcf.duration`` on a
    Snakebot run): it would change nothing, silently.

    Raises:
        ConfigError: Naming the section's problems.
    """
    from snakebot.problems import PROBLEMS

    owners: dict[str, list[str]] = {}
    for known in PROBLEMS.values():
        for section in dict.fromkeys((known.settings_section, known.params_section)):
            owners.setdefault(section, []).append(known.name)
    for override in overrides:
        users = owners.get(override.section)
        if users and problem not in users:
            raise ConfigError(f"--set {override.section}.{override.key}: [{override.section}] "
                              f"is read by problem {' and '.join(users)}, and this run "
                              f"evolves {problem} (add --problem {users[0]}?)")


def read_tomls(path: Path | Sequence[Path] | None = None) -> dict[str, Any]:
    """The parsed TOML of one config file or several, each one's keys over the ones
    before (``{}`` for none).

    Raises:
        ConfigError: When a file cannot be read or parsed.
    """
    paths = [] if path is None else [path] if isinstance(path, (str, Path)) else list(path)
    data: dict[str, Any] = {}
    for each in paths:
        data = merge_tables(data, read_toml(Path(each)))
    return data


def problem_name_of(data: Mapping[str, Any]) -> str:
    """The ``problem.name`` of parsed TOML data (the default where it names none), before
    the config is built: which engine section a command's own flags go to."""
    from snakebot.problems import DEFAULT

    problem = data.get("problem")
    name = problem.get("name", DEFAULT) if isinstance(problem, Mapping) else DEFAULT
    return str(name)


def config_to_dict(config: Config) -> dict[str, Any]:
    """The config as the plain nested mapping of its TOML tables (``island`` included only
    when there are per-island overrides)."""
    data: dict[str, Any] = {}
    for table in _tables():
        attribute = _ATTRIBUTE_OF.get(table, table)
        if attribute in config.sections:
            data[table] = dataclasses.asdict(config.sections[attribute])
            continue
        value = getattr(config, attribute)
        if attribute == "island_overrides":
            if value:
                data[table] = {island: {s: dict(v) for s, v in sections.items()}
                               for island, sections in value.items()}
        elif attribute == "stages":
            if value:
                data[table] = [stage_to_mapping(stage) for stage in value]
        else:
            data[table] = dataclasses.asdict(value)
    return data


def config_to_toml(config: Config) -> str:
    """The config as TOML text that :func:`load_config` reads back to an equal config.

    Raises:
        ConfigError: When a value cannot be written as TOML.
    """
    try:
        return tomli_w.dumps(config_to_dict(config))
    except TypeError as exc:
        raise ConfigError(f"cannot write the config as TOML: {exc}") from None
