"""Going on with a run: a master operation, whoever asks for it (``snakebot evolve
--resume``, ``snakebot.resume()``, a campaign's runs, an archipelago's islands).

A run directory holds everything a run needs to go on: its own ``config.toml`` (the
science, fixed) and its ``checkpoint.json`` (the state after its last whole generation).
:func:`prepare_resume` reads them, with only the run's resources changed (its generation
budget, its workers, its router), and refuses a run computed with other software (its
trials would mix two simulators'); the evolution loop then goes on from the checkpoint to
the same log as a run never interrupted.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.config import (
    Config,
    ConfigError,
    Override,
    config_from_mapping,
    merge_overrides,
    read_toml,
)
from snakebot.common.provenance import deciding_changes, software_versions
from snakebot.master import checkpoint
from snakebot.problems import DEFAULT, PROBLEMS


class ResumeError(ValueError):
    """A run that cannot be resumed; the message says why and what to do."""


@dataclasses.dataclass(frozen=True)
class Resumption:
    """A run ready to go on.

    Attributes:
        config: Its own config, with the resource changes asked for.
        path: Its run directory.
        saved: Its checkpoint (``None``: none could be read, and the run starts again from
            generation 0 in the same directory).
        notices: What a person should know (a checkpoint that could not be read).
    """

    config: Config
    path: Path
    saved: checkpoint.Checkpoint | None
    notices: tuple[str, ...] = ()

    @property
    def generations_done(self) -> int:
        """Generations already evaluated."""
        return self.saved.state.generation if self.saved is not None else 0


def resource_overrides(config_data: Mapping[str, Any], *, generations: int | None = None,
                       workers: int | None = None, connect: Sequence[str] = (),
                       zenoh_config: str = "", out: Path | None = None) -> list[Override]:
    """The overrides a resumed run may take: its budget (in its problem's engine section),
    its workers, its router and its Zenoh config; nothing of its science."""
    name = str(dict(config_data.get("problem") or {}).get("name", DEFAULT))
    overrides = [] if out is None else [Override("run", "out", str(out))]
    if generations is not None and name in PROBLEMS:
        overrides.append(Override(PROBLEMS[name].params_section, "generations", generations))
    if workers is not None:
        overrides.append(Override("run", "workers", workers))
    if connect:
        overrides.append(Override("transport", "connect", list(connect)))
    if zenoh_config:
        overrides.append(Override("transport", "zenoh_config", zenoh_config))
    return overrides


def prepare_resume(path: str | Path, *, generations: int | None = None,
                   workers: int | None = None, connect: Sequence[str] = (),
                   zenoh_config: str = "") -> Resumption:
    """Read a run directory to go on with it (see the module docstring).

    Args:
        path: The run directory.
        generations: A new generation budget (to extend a finished run).
        workers: Local workers to evaluate on now.
        connect: A router to evaluate on now (a campaign's has a new port each start).
        zenoh_config: A client session config to use now.

    Raises:
        ResumeError: When the folder is no run directory, its config cannot be read, or
            its checkpoint was computed with other software.
    """
    folder = Path(path)
    config_file = folder / runfolder.CONFIG
    if not config_file.is_file():
        raise ResumeError(f"{folder} is not a run directory (no {runfolder.CONFIG})")
    try:
        data = read_toml(config_file)
        config = config_from_mapping(merge_overrides(data, resource_overrides(
            data, generations=generations, workers=workers, connect=connect,
            zenoh_config=zenoh_config, out=folder)))
    except ConfigError as exc:
        raise ResumeError(f"{config_file}: {exc}") from None
    notices: list[str] = []
    try:
        saved: checkpoint.Checkpoint | None = checkpoint.load(folder / checkpoint.NAME,
                                                              config.genotype)
    except checkpoint.CheckpointError as exc:
        notices.append(f"{exc}; starting the run again from generation 0")
        saved = None
    changed = deciding_changes(saved.versions, software_versions()) if saved else []
    if changed:
        raise ResumeError(f"{folder} was computed with other software ({'; '.join(changed)}), "
                          f"and resuming would mix two simulators' trials in one run; install "
                          f"the versions its checkpoint.json records under 'versions', or "
                          f"start the run again in a new directory")
    return Resumption(config, folder, saved, tuple(notices))
