"""``snakebot evolve``: breed Snakebot gaits on this machine."""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path
from typing import Any

from snakebot.common.config import Config, ConfigError, Override
from snakebot.common.files import EXIT_WRITE_FAILED, FileWriteError
from snakebot.common.proctitle import set_process_name
from snakebot.dashboard_command import (
    DashboardError,
    add_port_options,
    dashboard_beside,
    dashboard_on_router,
)
from snakebot.master.process import (
    Beside,
    archipelago,
    resumed,
    started,
    write_failure,
)
from snakebot.options import add_config_options, config_from_args
from snakebot.problems import PROBLEMS

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER, EXIT_INTERRUPTED = 0, 2, 3, 130


def add_parser(commands: argparse._SubParsersAction) -> None:
    """Register the ``evolve`` and ``master`` subcommands."""
    parser = commands.add_parser(
        "evolve", help="evolve gaits by genetic programming",
        description="Run the GP. With no --connect this is the embedded default: a local "
                    "Zenoh router and --workers worker processes are started and stopped "
                    "with the run. Writes config.toml, log.jsonl, best.xml, population.xml "
                    "and summary.json into the run directory. Ctrl-C once stops after the "
                    "current generation; twice aborts.")
    _add_run_options(parser)
    parser.set_defaults(run=run, role="evolve")
    master = commands.add_parser(
        "master", help="run the GP against workers on a Zenoh router",
        description="The GP loop of 'evolve', evaluating on the workers of a running "
                    "router (snakebot router / zenohd) given by --connect.")
    _add_run_options(master)
    master.add_argument("--island", default="main",
                        help="this master's island name; its [island.NAME] overrides apply")
    master.add_argument("--run", dest="run_id", default="",
                        help="run id shared by the islands that migrate to each other "
                             "(none: no migration)")
    master.set_defaults(run=run, role="master")
    parser.add_argument("--islands", type=int, metavar="K",
                        help="run K islands (masters) on the embedded router (islands.count)")


def _add_run_options(parser: argparse.ArgumentParser) -> None:
    add_config_options(parser)
    add_port_options(parser, flag=True)
    parser.add_argument("--problem", choices=list(PROBLEMS), default="",
                        help="what to evolve (problem.name): " + "; ".join(
                            f"{name}, {problem.summary}" for name, problem in PROBLEMS.items()))
    parser.add_argument("--seed", type=int, help="seed of the run (run.seed)")
    parser.add_argument("--generations", type=int, help="generation budget (gp.generations)")
    parser.add_argument("--population", type=int, help="population size (gp.population)")
    parser.add_argument("--workers", type=int,
                        help="local worker processes, 0 = in this process (run.workers)")
    parser.add_argument("--out", type=Path, help="run directory (run.out)")
    parser.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                        help="router endpoint of an existing deployment (transport.connect)")
    parser.add_argument("--zenoh-config", default="", metavar="FILE.json5",
                        help="client session config, e.g. deploy/zenoh/client-mtls.json5 "
                             "(transport.zenoh_config)")
    parser.add_argument("--resume", type=Path, metavar="RUN_DIR",
                        help="continue an interrupted run from its checkpoint, with its own "
                             "config.toml (--generations may extend the budget)")


def _engine_section(problem: str) -> str:
    """The config section holding a problem's population and generation budget."""
    return PROBLEMS[problem].params_section


def _shorthand_overrides(args: argparse.Namespace, engine: str = "gp") -> list[Override]:
    """The typed overrides of the command's own flags (never read back from text).

    ``--generations`` and ``--population`` go to the engine's section: ``gp`` for the
    Snakebot, ``ga`` for the hexapod.
    """
    flags = [("run", "seed", args.seed), (engine, "generations", args.generations),
             (engine, "population", args.population), ("run", "workers", args.workers),
             ("islands", "count", getattr(args, "islands", None)),
             ("problem", "name", args.problem or None),
             ("run", "out", None if args.out is None else str(args.out)),
             ("transport", "connect", list(args.connect) or None),
             ("transport", "zenoh_config", getattr(args, "zenoh_config", "") or None)]
    return [Override(section, key, value) for section, key, value in flags if value is not None]


# Options that would change the science of a run being resumed: refused, not ignored.
FIXED_ON_RESUME = (("population", "--population"), ("seed", "--seed"), ("out", "--out"),
                   ("config", "--config"), ("overrides", "--set"), ("problem", "--problem"),
                   ("islands", "--islands"))


def _refused_on_resume(args: argparse.Namespace) -> list[str]:
    """The options given with ``--resume`` that a resumed run cannot take."""
    return [flag for name, flag in FIXED_ON_RESUME if getattr(args, name, None)]


def _resume(args: argparse.Namespace) -> int:
    """``--resume RUN_DIR``: the run's own config, its checkpoint, the same directory."""
    refused = _refused_on_resume(args)
    if refused:
        print(f"snakebot {args.role}: --resume continues a run with its own config.toml; "
              f"{', '.join(refused)} cannot change it (only --generations, --workers, "
              f"--connect and --zenoh-config may be given)", file=sys.stderr)
        return EXIT_BAD_INPUT
    return resumed(args.resume, args.role, _dashboard(args), _after(args),
                   generations=args.generations, workers=args.workers,
                   connect=args.connect, zenoh_config=getattr(args, "zenoh_config", ""))


def _dashboard(args: argparse.Namespace) -> Beside | None:
    """The ``--dashboard`` beside a run (``None`` without the option)."""
    if not getattr(args, "dashboard", False):
        return None

    def beside(session: Any, config: Config,
               run_dir: Path) -> contextlib.AbstractContextManager[Any]:
        return dashboard_beside(args, config, session, (run_dir,))
    return beside


def _after(args: argparse.Namespace) -> list[str]:
    """What the command says once its run is over."""
    if not getattr(args, "dashboard", False):
        return []
    return ["(the dashboard stopped with the run; `snakebot dashboard RUN_DIR` shows it "
            "again)"]


def run(args: argparse.Namespace) -> int:
    """Evolve with the configuration named on the command line; a file that cannot be
    written (a full disk, a read-only folder) stops the run at once (exit 4), its last
    complete checkpoint and log kept for ``--resume``."""
    try:
        return _run(args)
    except FileWriteError as exc:
        islands = bool(getattr(args, "island", "")) or (getattr(args, "islands", None) or 0) > 1
        print(write_failure(args.role, exc, islands), file=sys.stderr, flush=True)
        return EXIT_WRITE_FAILED


def _run(args: argparse.Namespace) -> int:
    island = getattr(args, "island", "")
    run_id = getattr(args, "run_id", "")
    set_process_name(f"sb-master-{island}" if island else "snakebot-evolve")
    try:
        if args.resume is not None:
            return _resume(args)
        config = config_from_args(args, extra_for=lambda named: _shorthand_overrides(
            args, _engine_section(args.problem or named)))
        if args.role == "master" and not config.transport.connect:
            raise ConfigError("snakebot master needs --connect ENDPOINT (or "
                              "transport.connect); for a local run use snakebot evolve")
        if args.role == "evolve" and config.islands.count > 1:
            if not config.transport.connect and config.run.workers < 1:
                raise ConfigError("--islands needs embedded workers for its masters to "
                                  "share: give --workers N with N >= 1 (run.workers)")
            return archipelago(config, args.role, beside=lambda endpoint:
                               dashboard_on_router(args, config, endpoint))
    except ConfigError as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except DashboardError as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        return started(config, island, run_id, args.role, _dashboard(args), _after(args))
    except DashboardError as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
