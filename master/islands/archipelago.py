"""``snakebot evolve --islands K``: one router, N workers and K master processes locally
(or K masters on the router of ``--connect``, whose workers they share).

Each island is a separate ``snakebot master --island NAME --run RUN`` process sharing the
embedded router and workers; the islands find each other through liveliness and migrate
over pub/sub. Island ``island-i`` gets seed ``1000 x run.seed + i`` unless its
``[island.island-i.run]`` table says otherwise, so that the islands of runs with different
seeds never share a seed. A Ctrl-C reaches every master, which
finishes its generation; the workers and the router are stopped after the masters.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import signal
import subprocess
import sys
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.config import Config, config_to_toml
from snakebot.common.files import EXIT_WRITE_FAILED, write_atomic
from snakebot.common.shutdown import GracefulStop
from snakebot.master.cluster import (
    MASTER_ENTRY,
    LocalCluster,
    die_with_parent_abruptly,
    module_command,
)


def island_names(count: int) -> list[str]:
    """The names of an embedded archipelago's islands."""
    return [f"island-{i + 1}" for i in range(count)]


def with_island_seeds(config: Config, names: list[str]) -> Config:
    """The config with a distinct seed per island (1000 x run.seed + i), where none is set."""
    island: dict[str, dict[str, dict[str, Any]]] = {
        n: {s: dict(v) for s, v in config.island_overrides.get(n, {}).items()} for n in names}
    for index, name in enumerate(names, start=1):
        run = island[name].setdefault("run", {})
        run.setdefault("seed", 1000 * config.run.seed + index)
    return dataclasses.replace(config, island_overrides={**config.island_overrides, **island})


def run_archipelago(config: Config, root: Path, run_id: str,
                    beside: Callable[[str], contextlib.AbstractContextManager[Any]] | None = None
                    ) -> int:
    """Run the islands to the end; return the exit status (130 if interrupted).

    Args:
        config: The shared configuration (``islands.count`` islands).
        root: The run directory; each island writes into ``root/<island>``.
        run_id: The run id that the islands share.
        beside: Given the embedded router's endpoint, a context that lives as long as the
            islands run (the dashboard of ``--dashboard``).
    """
    names = island_names(config.islands.count)
    config = with_island_seeds(config, names)
    root.mkdir(parents=True, exist_ok=True)
    write_atomic(root / runfolder.CONFIG, config_to_toml(config))
    workers = (f"the workers of {config.transport.connect[0]}" if config.transport.connect
               else f"{config.run.workers} local workers")
    print(f"snakebot evolve: {len(names)} islands, {workers}, run {run_id} in {root}",
          flush=True)
    codes: dict[str, int] = {}
    with _router(config, root) as endpoint, \
            GracefulStop("the islands stop after their current generation "
                         "(Ctrl-C again to abort)") as stop, \
            (beside or (lambda endpoint: contextlib.nullcontext()))(endpoint):
        # Each master in a session of its own: a stop reaches it once, from here, whether it
        # came from a terminal's Ctrl-C (the whole foreground group) or a kill of this
        # process alone (a service manager, a test).
        masters = {name: subprocess.Popen(module_command(
            MASTER_ENTRY, "--island", name, "--run", run_id, "--connect", endpoint,
            "--config", str(root / runfolder.CONFIG), "--out", str(root / name)),
            stdin=subprocess.DEVNULL, start_new_session=True,
            preexec_fn=die_with_parent_abruptly) for name in names}
        stop.on_request(lambda: _interrupt_all(masters.values()))
        try:
            codes.update(_wait_all(masters))
        except KeyboardInterrupt:
            for process in masters.values():
                process.kill()
            raise
    summaries = {}
    for name in names:
        path = root / name / runfolder.SUMMARY
        summaries[name] = json.loads(path.read_text()) if path.exists() else None
    write_atomic(root / runfolder.SUMMARY, json.dumps(
        {"run": run_id, "islands": summaries, "exit_codes": codes}, indent=2) + "\n")
    for name, summary in summaries.items():
        best = (summary or {}).get("best") or {}
        print(f"{name}: best fitness {best.get('fitness', float('nan')):.2f}, heading "
              f"{best.get('heading_deg', float('nan')):.1f} deg, exit {codes.get(name)}",
              file=sys.stdout)
    print(f"results in {root}/ (one folder per island, migrations.jsonl in each)", flush=True)
    if any(code == EXIT_WRITE_FAILED for code in codes.values()):
        return EXIT_WRITE_FAILED  # what each island kept is above, in its own lines
    return 130 if any(code == 130 for code in codes.values()) else max(codes.values(),
                                                                          default=0)


@contextlib.contextmanager
def _router(config: Config, root: Path) -> Iterator[str]:
    """The endpoint the islands' masters connect to: ``transport.connect``'s first (a
    deployment's router and workers, or a campaign's), else an embedded router with
    ``run.workers`` workers, started here and stopped after the masters."""
    if config.transport.connect:
        yield config.transport.connect[0]
        return
    with LocalCluster(config.run.workers, config.run.eval_wall_limit_s, root / runfolder.LOGS,
                      prefix=config.transport.key_prefix) as cluster:
        yield cluster.endpoint


def _wait_all(masters: dict[str, subprocess.Popen[bytes]]) -> dict[str, int]:
    """Every island master's exit status; when one stops on a file it could not write (a
    full disk, a read-only folder), the others are asked to stop at once too: their
    files are on the same disk, and an island run goes on only whole."""
    codes: dict[str, int] = {}
    stopping = False
    while len(codes) < len(masters):
        for name, process in masters.items():
            if name in codes:
                continue
            try:
                codes[name] = process.wait(timeout=0.2)
            except subprocess.TimeoutExpired:
                continue
            if codes[name] == EXIT_WRITE_FAILED and not stopping:
                stopping = True
                _interrupt_all(masters.values())
    return codes


def _interrupt_all(processes: Iterable[subprocess.Popen[bytes]]) -> None:
    """Ask every island's master to finish its generation (from a signal handler)."""
    for process in processes:
        _interrupt(process)


def _interrupt(process: subprocess.Popen[bytes]) -> None:
    """Ask one island's master to finish its generation (from a signal handler)."""
    with contextlib.suppress(ProcessLookupError):
        if process.poll() is None:
            process.send_signal(signal.SIGINT)
