"""The problems this system evolves: one module each, one line each in :data:`REGISTRY`.

Every other list of problems is derived from this one: the config's sections, the CLI's
``--problem`` choices, the worker's evaluators, the master's search engines, the analysis's
views. A problem module holds one ``PROBLEM`` object satisfying
:class:`snakebot.problems.base.Problem` (docs/architecture.md, "Adding a problem").

- ``snakebot``: the GP of the Snakebot papers; ``<genotype>`` documents; ``[sim]``, ``[gp]``.
- ``hexapod``: the Lewis-Fagg-Bekey CPG; ``<cpg>`` documents; ``[hexapod]``, ``[ga]``.
- ``mjcf``: any MuJoCo robot a user gives, driven by the Snakebot's kind of program;
  ``[mjcf]``, ``[gp]`` (docs/mjcf.md).

Problems of your own: list their modules, comma-separated, in the environment variable
``SNAKEBOT_PROBLEMS`` (every process of a deployment needs the same list: the master's
config names the problem, its workers must know it), e.g.
``SNAKEBOT_PROBLEMS=mylab.problems.quadruped``.
"""

from __future__ import annotations

import importlib
import os
import types
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from snakebot.problems.base import Problem as Problem

if TYPE_CHECKING:
    from snakebot.common.config import Config

REGISTRY = (
    "snakebot.problems.snakebot",
    "snakebot.problems.hexapod",
    "snakebot.problems.mjcf",
)
DEFAULT = "snakebot"
ENVIRONMENT = "SNAKEBOT_PROBLEMS"


def _load() -> Mapping[str, Problem]:
    """Every registered problem by name, the built-in ones first.

    Raises:
        ImportError: When a module listed in ``SNAKEBOT_PROBLEMS`` cannot be imported.
        TypeError: When a module has no ``PROBLEM``, or two problems share a name.
    """
    extra = [m.strip() for m in os.environ.get(ENVIRONMENT, "").split(",") if m.strip()]
    found: dict[str, Problem] = {}
    for module_name in (*REGISTRY, *extra):
        problem = getattr(importlib.import_module(module_name), "PROBLEM", None)
        if problem is None:
            raise TypeError(f"problem module {module_name} has no PROBLEM")
        if problem.name in found:
            raise TypeError(f"two problems are named {problem.name!r} ({module_name})")
        found[problem.name] = problem
    return types.MappingProxyType(found)


PROBLEMS: Mapping[str, Problem] = _load()


def _sections() -> Mapping[str, type[Any]]:
    """Each problem section of the config (settings and search parameters) and its type;
    problems that share a section (the GP's ``[gp]``) share its type.

    Raises:
        TypeError: When two problems give one section two types.
    """
    sections: dict[str, type[Any]] = {}
    for problem in PROBLEMS.values():
        for section, kind in ((problem.settings_section, problem.settings_type),
                              (problem.params_section, problem.params_type)):
            if sections.setdefault(section, kind) is not kind:
                raise TypeError(f"[{section}] is {sections[section].__name__} for one problem "
                                f"and {kind.__name__} for {problem.name}")
    return types.MappingProxyType(sections)


SECTIONS: Mapping[str, type[Any]] = _sections()


def problem_named(name: str) -> Problem:
    """The problem of a name.

    Raises:
        KeyError: Naming the known problems, for an unknown name.
    """
    try:
        return PROBLEMS[name]
    except KeyError:
        raise KeyError(f"unknown problem {name!r} (known: {', '.join(PROBLEMS)})") from None


def problem_of(config: Config) -> Problem:
    """The problem a config evolves."""
    return PROBLEMS[config.problem.name]


def problem_of_settings(settings: Any) -> Problem:
    """The problem whose evaluation settings these are (for the Python API, which takes a
    settings section on its own).

    Raises:
        TypeError: When no registered problem evaluates under their type.
    """
    for problem in PROBLEMS.values():
        if isinstance(settings, problem.settings_type):
            return problem
    raise TypeError(f"no problem evaluates under {type(settings).__name__}")


def check_ready(config: Config) -> Config:
    """The config, once its problem's settings can start a run (``Problem.ready``).

    Raises:
        ConfigError: Naming the settings' section and what is wrong.
    """
    from snakebot.common.settings import ConfigError

    problem = problem_of(config)
    try:
        problem.ready(problem.settings(config))
    except ValueError as exc:
        where = (f"the model {config.problem.model}" if config.problem.model
                 else problem.settings_section)
        raise ConfigError(f"{where}: {exc}") from None
    return config


def formulas_of_document(text: str, problem: Problem) -> list[str] | None:
    """A document's program as formulas (``None``: the problem has none, or the document
    does not parse)."""
    if not problem.has_formulas:
        return None
    try:
        value, _metadata = problem.parse_document(text)
        return problem.formulas(value)
    except (ValueError, RecursionError):  # GenotypeError is a ValueError
        return None


def problem_of_document(text: str | bytes, configured: str = DEFAULT) -> Problem:
    """The problem of a genotype document, from its root element's name (a cheap look,
    before the document is parsed and validated by that problem).

    Args:
        text: The document.
        configured: The problem a config names (``problem.name``): it is the answer when
            its documents have the same root as this one (a ``<genotype>`` is the
            Snakebot's or a user robot's program: only the config tells).
    """
    head = text[:4096].decode("utf-8", "replace") if isinstance(text, bytes) else text[:4096]
    default = PROBLEMS[DEFAULT]
    own = PROBLEMS.get(configured, default)
    for problem in PROBLEMS.values():
        if f"<{problem.root_tag}" in head and problem.root_tag != default.root_tag:
            return own if own.root_tag == problem.root_tag else problem
    return own if own.root_tag == default.root_tag else default
