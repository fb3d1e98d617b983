"""A campaign file read and checked: its ``[campaign]`` table and every case's config."""

from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from snakebot.common.config import (
    Config,
    ConfigError,
    config_from_mapping,
    merge_tables,
    read_toml,
)
from snakebot.master.search import search_of
from snakebot.problems import PROBLEMS, check_ready


class CampaignError(ValueError):
    """A campaign file that cannot be run; the message says why."""


@dataclasses.dataclass(frozen=True)
class CampaignSpec:
    """The ``[campaign]`` table.

    Attributes:
        name: The campaign's name.
        runs: Runs per case.
        first_seed: Seed of each case's first run (the others follow).
        parallel: Runs evaluated at once.
        workers: Embedded worker processes (ignored with ``transport.connect``).
        results: Folder of the committed summaries (one sub-folder per case).
        runs_dir: Folder of the run directories (one sub-folder per case).
        top: Programs of each run's final population kept with its results (seeds for
            later campaigns).
        success_fitness: Fitness a run's best must reach to count as a success (default:
            the case's ``gp.target_fitness``).
        success_gait: Gait class the best must also have ("" = any): a coil over the
            fitness line is not a sidewinder.
    """

    name: str
    runs: int = 10
    first_seed: int = 1
    parallel: int = 2
    workers: int = 2
    results: str = ""
    runs_dir: str = ""
    top: int = 6
    success_fitness: float | None = None
    success_gait: str = ""

    def __post_init__(self) -> None:
        checks = [(bool(self.name) and "/" not in self.name, "campaign.name must be a name"),
                  (self.runs >= 1, "campaign.runs must be >= 1"),
                  (self.parallel >= 1, "campaign.parallel must be >= 1"),
                  (self.workers >= 1, "campaign.workers must be >= 1"),
                  (self.top >= 1, "campaign.top must be >= 1")]
        for ok, message in checks:
            if not ok:
                raise CampaignError(message)


def is_island_case(case: Case) -> bool:
    """Whether a case's runs are island runs (``islands.count`` > 1)."""
    return case.config.islands.count > 1


@dataclasses.dataclass(frozen=True)
class Case:
    """One case of a campaign: a name and its resolved config."""

    name: str
    config: Config

    def success_rule(self, spec: CampaignSpec) -> tuple[float, str]:
        """The fitness line and the gait class (or "") a success needs."""
        line = (spec.success_fitness if spec.success_fitness is not None
                else search_of(self.config).params(self.config).target_fitness)
        return line, spec.success_gait

    @property
    def generations(self) -> int:
        """The case's generation budget (``gp`` or, for the hexapod, ``ga``)."""
        generations: int = search_of(self.config).params(self.config).generations
        return generations


@dataclasses.dataclass(frozen=True)
class Campaign:
    """A loaded campaign: its table, its cases, where its files go.

    Attributes:
        spec: The ``[campaign]`` table.
        cases: The cases, in file order.
        source: The campaign file's text (kept with the results).
    """

    spec: CampaignSpec
    cases: tuple[Case, ...]
    source: str

    @property
    def results(self) -> Path:
        """The results folder."""
        return Path(self.spec.results or f"results/{self.spec.name}")

    @property
    def runs_dir(self) -> Path:
        """The folder of the run directories."""
        return Path(self.spec.runs_dir or f"runs/campaigns/{self.spec.name}")

    def seeds(self) -> range:
        """The seeds of every case's runs."""
        return range(self.spec.first_seed, self.spec.first_seed + self.spec.runs)

    def jobs(self) -> list[tuple[Case, int]]:
        """Every (case, seed), run-major: each case's first run before any second one."""
        return [(case, seed) for seed in self.seeds() for case in self.cases]

    def only(self, names: Sequence[str]) -> Campaign:
        """The same campaign restricted to some of its cases (file order kept).

        The results folder and the campaign file kept with it are the same, so the other
        cases' runs, recorded or still to come, are untouched.

        Raises:
            CampaignError: When a name is not one of the campaign's cases.
        """
        known = [case.name for case in self.cases]
        unknown = [name for name in names if name not in known]
        if unknown or not names:
            raise CampaignError(f"no case {', '.join(unknown) or '(none named)'} in campaign "
                                f"{self.spec.name} (its cases: {', '.join(known)})")
        return dataclasses.replace(self, cases=tuple(c for c in self.cases if c.name in names))


def load_campaign(path: Path, overrides: Mapping[str, Any] | None = None) -> Campaign:
    """Read and check a campaign file, every case's config included.

    Args:
        path: The campaign file.
        overrides: ``[campaign]`` keys to change (the command line's ``--runs``...).

    Raises:
        CampaignError: When the file, its table or any case is refused.
    """
    try:
        source = Path(path).read_text(encoding="utf-8")
        data = tomllib.loads(source)
    except OSError as exc:
        raise CampaignError(f"cannot read campaign {path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise CampaignError(f"campaign {path} is not valid TOML: {exc}") from None
    spec = _spec({**data.pop("campaign", {}), **(overrides or {})})
    case_tables = data.pop("case", {}) or {"main": {}}
    cases = tuple(_case(name, case_data, data, spec) for name, case_data in case_tables.items())
    return Campaign(spec, cases, source)


def _spec(table: Mapping[str, Any]) -> CampaignSpec:
    """The ``[campaign]`` table, its keys and their types checked."""
    types = {f.name: f.type for f in dataclasses.fields(CampaignSpec)}
    unknown = sorted(set(table) - set(types))
    if unknown:
        raise CampaignError(f"unknown key(s) in [campaign]: {', '.join(unknown)} "
                            f"(known: {', '.join(sorted(types))})")
    if "name" not in table:
        raise CampaignError("[campaign] needs a name (campaign.name)")
    known_kinds: dict[str, type | tuple[type, ...]] = {"int": int, "str": str,
                                                      "float | None": (int, float)}
    for key, value in table.items():
        kinds = known_kinds.get(str(types[key]))
        if kinds and (isinstance(value, bool) or not isinstance(value, kinds)):
            raise CampaignError(f"campaign.{key}: {value!r} is not a {types[key]}")
    return CampaignSpec(**table)


def _case(name: str, case_data: Any, base: Mapping[str, Any], spec: CampaignSpec) -> Case:
    """One ``[case.NAME]``: its config files over the base, then its own tables."""
    if not isinstance(case_data, Mapping) or "/" in name:
        raise CampaignError(f"[case.{name}] must be a table named by a plain word")
    case_data = dict(case_data)
    config_files = case_data.pop("config", [])
    if isinstance(config_files, str):
        config_files = [config_files]
    if not isinstance(config_files, list) or not all(isinstance(f, str) for f in config_files):
        raise CampaignError(f"[case.{name}] config must be a file name or a list of them")
    mapping = dict(base)
    try:
        for config_file in config_files:  # each over the ones before
            mapping = merge_tables(mapping, read_toml(Path(config_file)))
        config = check_ready(config_from_mapping(merge_tables(mapping, case_data)))
    except ConfigError as exc:
        raise CampaignError(f"[case.{name}]: {exc}") from None
    gaits = PROBLEMS[config.problem.name].gait_classes
    if spec.success_gait and spec.success_gait not in gaits:
        raise CampaignError(f"campaign.success_gait must be one of {', '.join(gaits)} "
                            f"(the gait classes of {config.problem.name})")
    return Case(name, config)
