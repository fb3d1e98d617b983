"""The Python API for notebooks and scripts: ``import snakebot`` (docs/api.md).

Small on purpose: evaluate a program, run an evolution with a callback per generation, read
a run or a campaign as plain records (``pandas.DataFrame(records)`` takes them as they are),
record a gait, export its joint-angle table, render it. Every function takes its settings
explicitly (a :class:`~snakebot.common.config.Config`, a config file, or ``[sim]`` fields
as keywords) and keeps no state between calls.
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import json
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

from snakebot.analysis.gait import Gait, record_gait
from snakebot.analysis.runs import RunData, load_run
from snakebot.common.compiler import compile_genotype
from snakebot.common.config import (
    Config,
    config_from_mapping,
    config_to_dict,
    load_config,
    parse_override,
    section_from_mapping,
)
from snakebot.common.genotype import Genotype, parse, serialise
from snakebot.common.result import EvalResult
from snakebot.common.settings import Settings
from snakebot.common.sim_config import SimConfig
from snakebot.problems import Problem, problem_of, problem_of_settings
from snakebot.worker.control import control_table
from snakebot.worker.side import WorkerModels, evaluate_document

__all__ = ["Config", "EvalResult", "Gait", "RunData", "campaign_records", "config",
           "evaluate", "evolve", "gait", "joint_angles", "load_run", "render",
           "run_records", "write_joint_angles"]


def config(path: str | Path | None = None, overrides: Iterable[str] = (),
           **sections: Mapping[str, Any]) -> Config:
    """A run's settings: defaults, a TOML file, ``section.key=value`` overrides, and whole
    sections as keywords.

    Args:
        path: A config file (``configs/quick.toml``), or ``None`` for the defaults.
        overrides: ``--set`` style overrides, e.g. ``["sim.env=\\"terrain\\""]``.
        **sections: Tables as mappings, e.g. ``sim={"env": "terrain", "duration": 8.0}``.

    Returns:
        The validated config.

    Raises:
        ConfigError: For unknown keys or values out of range, with the reason.
    """
    base = load_config(Path(path) if path else None,
                       [parse_override(text) for text in overrides])
    if not sections:
        return base
    data = config_to_dict(base)
    for name, values in sections.items():
        data.setdefault(name, {}).update(values)
    return config_from_mapping(data)


def _sim(settings: Config | SimConfig | None, fields: Mapping[str, Any]) -> SimConfig:
    """The Snakebot's settings (``gait`` and ``joint_angles`` record its segments)."""
    _problem, chosen = _settings(settings, fields)
    if not isinstance(chosen, SimConfig):
        raise TypeError(f"this function records the Snakebot's segments: it takes a config "
                        f"of the snakebot problem or a SimConfig, not "
                        f"{type(chosen).__name__}")
    return chosen


def _text(genotype: str | Path | Genotype) -> str:
    if isinstance(genotype, Genotype):
        return serialise(genotype)
    if isinstance(genotype, Path) or (isinstance(genotype, str)
                                      and not genotype.lstrip().startswith("<")):
        return Path(genotype).read_text(encoding="utf-8")
    return genotype


def evaluate(genotype: str | Path | Genotype, settings: Config | Settings | None = None,
             **fields: Any) -> EvalResult:
    """Simulate and score one program, as a worker does, for any problem.

    Args:
        genotype: XML text, a path to an XML file, or a parsed Snakebot genotype.
        settings: A config (the settings of its ``problem.name``: ``[sim]``, ``[hexapod]``,
            ``[mjcf]``), or one problem's settings (a ``SimConfig``...); the Snakebot's
            defaults when ``None``.
        **fields: Fields of those settings to change, e.g. ``env="terrain"``,
            ``duration=8.0``.

    Returns:
        The result: ``status`` says whether it is usable (``ok``, ``invalid_genotype``,
        ``unstable``, ...), ``fitness``, ``displacement_m``, ``gait`` measures.

    Raises:
        ConfigError: For a bad field.
        OSError: When a path cannot be read.
    """
    problem, chosen = _settings(settings, fields)
    return evaluate_document(_text(genotype), problem, chosen, WorkerModels())


def _settings(settings: Config | Settings | None,
              fields: Mapping[str, Any]) -> tuple[Problem, Settings]:
    """Any problem's evaluation settings and that problem: a config's (its problem's
    section) or the given section, with ``fields`` over them."""
    chosen = Config() if settings is None else settings
    problem = (problem_of(chosen) if isinstance(chosen, Config)
               else problem_of_settings(chosen))
    base = problem.settings(chosen) if isinstance(chosen, Config) else chosen
    if not fields:
        return problem, base
    return problem, section_from_mapping(problem.settings_type, {**base.to_fields(), **fields},
                                         problem.settings_section)


def gait(genotype: str | Path | Genotype, settings: Config | SimConfig | None = None,
         **sim_fields: Any) -> Gait:
    """Simulate a program once and record everything: every segment's path, contacts,
    joint states, the gait measures (:class:`snakebot.analysis.gait.Gait`).

    Raises:
        GenotypeError: For a program that does not parse or validate.
    """
    return record_gait(parse(_text(genotype)), _sim(settings, sim_fields))


def joint_angles(genotype: str | Path | Genotype, settings: Config | SimConfig | None = None,
                 **sim_fields: Any) -> tuple[list[str], list[list[float]], float]:
    """The program's servo targets over the whole trial: what would drive a real robot.

    Returns:
        ``(columns, rows, control_period_s)``: ``time_s`` then one column per actuator,
        ``joint<i>_yaw`` and ``joint<i>_pitch`` (radians, joint 0 nearest the head),
        one row per control step.

    Raises:
        GenotypeError: For a program that does not parse or validate.
        ValueError: For a program that reads its range finders (its targets depend on what
            it senses, so no table replays it).
    """
    program = parse(_text(genotype))
    sim = _sim(settings, sim_fields)
    if program.uses_sensor:
        raise ValueError("this program reads its range finders: its targets depend on what "
                         "it senses in the world, so a fixed table would not replay it")
    table = control_table(compile_genotype(program), sim)
    columns = ["time_s"] + [f"joint{i}_{hinge}" for i in range(sim.joints)
                            for hinge in ("yaw", "pitch")]
    rows = [[round(step * sim.control_dt, 9), *map(float, row)]
            for step, row in enumerate(table)]
    return columns, rows, sim.control_dt


def write_joint_angles(genotype: str | Path | Genotype, out: str | Path,
                       settings: Config | SimConfig | None = None, **sim_fields: Any) -> Path:
    """Write :func:`joint_angles` as CSV, the control period stated in a first comment line.

    Returns:
        The file written.
    """
    columns, rows, period = joint_angles(genotype, settings, **sim_fields)
    out = Path(out)
    with out.open("w", newline="", encoding="utf-8") as handle:
        handle.write(f"# snakebot servo targets, radians; control period {period} s "
                     f"({1.0 / period:g} Hz); yaw turns in the horizontal plane, pitch in "
                     f"the vertical\n")
        writer = csv.writer(handle)
        writer.writerow(columns)
        writer.writerows(rows)
    return out


def evolve(settings: Config | str | Path | None = None, *, out: str | Path | None = None,
           workers: int = 0,
           on_generation: Callable[[dict[str, Any]], None] | None = None) -> RunData | Any:
    """Run an evolution and return it as data.

    Args:
        settings: A config, or a config file (``configs/quick.toml``); defaults when ``None``.
        out: The run directory to write (``None``: nothing is written, and the outcome is
            returned instead of the run's files).
        workers: 0 evaluates in this process; K starts the embedded default (a local Zenoh
            router and K worker processes) for the run.
        on_generation: Called with each generation's record (the ``log.jsonl`` line) as the
            generation ends: a progress callback.

    Returns:
        The run read back (:class:`snakebot.analysis.runs.RunData`) when ``out`` is given,
        else the :class:`snakebot.master.evolve.RunOutcome`.

    Raises:
        ConfigError: For bad settings.
        TransportError: When the embedded router cannot be reached.
    """
    from snakebot.master.evaluation import open_evaluator
    from snakebot.master.evolve import evolve as run_gp
    from snakebot.master.rundir import RunDirectory

    chosen = settings if isinstance(settings, Config) else load_config(
        Path(settings) if settings else None)
    chosen = dataclasses.replace(chosen, run=dataclasses.replace(chosen.run, workers=workers))
    with contextlib.ExitStack() as stack:
        run_dir = None
        if out is not None:
            run_dir = stack.enter_context(RunDirectory(Path(out), problem_of(chosen)))
        evaluator = stack.enter_context(open_evaluator(
            chosen, None if run_dir is None else run_dir.path / "logs", notify=lambda _: None))
        outcome = run_gp(chosen, evaluator, run_dir, on_generation)
    return outcome if out is None else load_run(Path(out))


def resume(run_dir: str | Path, *, workers: int = 0, generations: int | None = None,
           on_generation: Callable[[dict[str, Any]], None] | None = None) -> RunData:
    """Go on with a run that was stopped or killed, from its checkpoint, to the same log an
    uninterrupted run gives (the master's own operation, ``master/resume.py``).

    Args:
        run_dir: The run directory (it holds the run's ``config.toml``).
        workers: 0 evaluates in this process; K starts the embedded default for the rest.
        generations: A new generation budget (to extend a finished run).
        on_generation: Called with each further generation's record.

    Returns:
        The run read back, whole.

    Raises:
        ResumeError: When the folder is no run, or its checkpoint was computed with other
            software.
        TransportError: When the embedded router cannot be reached.
    """
    from snakebot.master.evaluation import open_evaluator
    from snakebot.master.evolve import evolve as run_gp
    from snakebot.master.resume import prepare_resume
    from snakebot.master.rundir import RunDirectory

    resumption = prepare_resume(run_dir, generations=generations, workers=workers)
    config = resumption.config
    with RunDirectory(resumption.path, problem_of(config), resume=True) as folder, \
            open_evaluator(config, folder.path / "logs", notify=lambda _: None) as evaluator:
        if resumption.saved is None:
            folder.keep_log(0)
        run_gp(config, evaluator, folder, on_generation, resume=resumption.saved)
    return load_run(resumption.path)


def run_records(path: str | Path) -> list[dict[str, Any]]:
    """A run's generations as flat records (``pandas.DataFrame(run_records(path))``).

    Nested measures (``best_gait_measures``, ``gaits``) are flattened to
    ``best_gait_measures.power_w``-style columns.
    """
    return [_flat(record) for record in load_run(Path(path)).log]


def campaign_records(results: str | Path) -> list[dict[str, Any]]:
    """A campaign's finished runs, one flat record each: ``case``, ``seed``,
    ``success_generation``, ``best.fitness``, ``best.gait.gait`` ... (its results folder,
    e.g. ``docs/experiments/terrain-adaptation/results``)."""
    found = []
    for path in sorted(Path(results).glob("*/seed-*.json")):
        record = json.loads(path.read_text(encoding="utf-8"))
        record.pop("per_generation", None)
        found.append(_flat(record))
    return found


def render(genotype: str | Path | Genotype, out: str | Path,
           settings: Config | SimConfig | None = None, **sim_fields: Any) -> Path:
    """Render the gait to a GIF, MP4 or PNG strip, as ``snakebot replay`` does (in a child
    process, which chooses the OpenGL backend before MuJoCo loads: see docs/reports.md).

    Raises:
        RuntimeError: When rendering fails (no usable backend: the message says what to
            install).
    """
    import subprocess
    import tempfile

    from snakebot.common.config import config_to_toml
    from snakebot.entry import snakebot_command

    sim = _sim(settings, sim_fields)
    with tempfile.TemporaryDirectory() as scratch:
        program, config_file = Path(scratch) / "program.xml", Path(scratch) / "config.toml"
        program.write_text(_text(genotype), encoding="utf-8")
        config_file.write_text(config_to_toml(Config().with_section("sim", sim)),
                               encoding="utf-8")
        done = subprocess.run(snakebot_command("replay", str(program), "--config",
                                               str(config_file), "--out", str(out)),
                              capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError((done.stderr or done.stdout).strip() or "rendering failed")
    return Path(out)


def _flat(record: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in record.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            flat.update(_flat(value, f"{name}."))
        else:
            flat[name] = value
    return flat
