"""``snakebot evolve``: breed Snakebot gaits on this machine."""

from __future__ import annotations

import argparse
import contextlib
import datetime
import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.config import (
    Config,
    ConfigError,
    Override,
    config_to_toml,
    for_island,
)
from snakebot.common.files import EXIT_WRITE_FAILED, FileWriteError
from snakebot.common.live import run_label
from snakebot.common.proctitle import set_process_name
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError, client_config, open_session
from snakebot.dashboard_command import (
    DashboardError,
    add_port_options,
    dashboard_beside,
    dashboard_on_router,
)
from snakebot.master import checkpoint
from snakebot.master.evaluation import open_evaluator
from snakebot.master.evolve import evolve
from snakebot.master.islands.archipelago import run_archipelago
from snakebot.master.islands.link import IslandLink
from snakebot.master.islands.migration import IslandMigration, MigrationLog
from snakebot.master.live import LivePublisher
from snakebot.master.pool import PoolError, choose_seeds
from snakebot.master.resume import ResumeError, prepare_resume
from snakebot.master.rundir import RunDirectory, RunDirectoryError, require_unused
from snakebot.master.search import search_of
from snakebot.options import add_config_options, config_from_args
from snakebot.problems import PROBLEMS, problem_of
from snakebot.progress import Progress

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER, EXIT_INTERRUPTED = 0, 2, 3, 130


def next_steps(run_dir: Path) -> str:
    """What a person can do with a finished run, as commands to copy."""
    command = Path(sys.argv[0]).name if sys.argv and sys.argv[0] else "snakebot"
    command = "snakebot" if command in ("__main__.py", "-m", "-c") else sys.argv[0]
    return "\n".join([
        "next:",
        f"  {command} show {run_dir}/best.xml       (the best program as formulas)",
        f"  {command} replay {run_dir}/best.xml --config {run_dir}/config.toml "
        f"--out best.gif   (watch it)",
        f"  {command} report {run_dir} --out {run_dir}/report       (curves and tables)",
        f"  {command} dashboard {run_dir}       (the curves and the gait in the browser)"])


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


def default_run_dir(config: Config, run_id: str = "", island: str = "") -> Path:
    """``runs/<date>-<time>-seed<seed>`` (``runs/<run>/<island>`` for an island) unless
    ``run.out`` names one."""
    if config.run.out:
        return Path(config.run.out)
    if run_id:
        return Path("runs") / run_id / island
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("runs") / f"{stamp}-seed{config.run.seed}"


@contextlib.contextmanager
def island_migration(config: Config, island: str, run_id: str,
                     run_dir: Path) -> Iterator[IslandMigration | None]:
    """This island's migration for the length of a run (``None`` without a run id)."""
    if not run_id:
        yield None
        return
    session_config = client_config(config.transport)
    with open_session(session_config, f"island {island}",
                      config.transport.connect_patience_s) as session, \
            IslandLink(session, run_id, island, config.transport.key_prefix) as link:
        log = MigrationLog(run_dir / runfolder.MIGRATIONS)
        try:
            search = search_of(config)
            yield IslandMigration(island, run_id, config.islands, link, log,
                                  search.problem.settings(config).digest, config.genotype,
                                  search.problem, search.score,
                                  notify=lambda line: print(line, flush=True))
        finally:
            log.close()


def progress_line(generations: int, label: str = "", evaluator: Any = None) -> Progress:
    """The per-generation progress display (live workers shown where the evaluator knows)."""
    def live() -> int | None:
        workers = getattr(evaluator, "live_workers", None)
        return None if workers is None else len(workers)

    return Progress(generations, label, live)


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
    try:
        resumption = prepare_resume(args.resume, generations=args.generations,
                                    workers=args.workers, connect=args.connect,
                                    zenoh_config=getattr(args, "zenoh_config", ""))
        run_dir = RunDirectory(resumption.path, problem_of(resumption.config), resume=True)
    except (ResumeError, RunDirectoryError) as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for notice in resumption.notices:
        print(f"snakebot {args.role}: {notice}", file=sys.stderr)
    config, saved, done = resumption.config, resumption.saved, resumption.generations_done
    print(f"snakebot {args.role}: resuming {run_dir.path} at generation {done} ({done} of "
          f"{search_of(config).params(config).generations} done)", flush=True)
    if saved is None:
        run_dir.keep_log(0)
    return _evolve_in(args, config, run_dir, "", "", saved)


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


def write_failure(role: str, exc: FileWriteError, islands: bool = False) -> str:
    """What a stopped run says of a failed write: the file, the cause, what is kept and how
    to go on (an island run is not resumed: its islands migrate asynchronously, so a
    resumed one would not be the run it was)."""
    if islands:
        return (f"snakebot {role}: {exc}; the island run stopped at once, each island's "
                f"checkpoint and log whole. An island run cannot be resumed (its migrations "
                f"are asynchronous, docs/islands.md): once the cause is gone, start it "
                f"again in a new folder")
    run_dir = next((folder for folder in (exc.path.parent, *exc.path.parent.parents)
                    if (folder / runfolder.CONFIG).is_file()), None)
    if run_dir is None:
        return f"snakebot {role}: {exc}; stopped"
    kept = ""
    with contextlib.suppress(OSError, ValueError, KeyError, TypeError):
        data = json.loads((run_dir / checkpoint.NAME).read_text(encoding="utf-8"))
        kept = f" (generations 0 to {int(data['generation']) - 1})"
    return (f"snakebot {role}: {exc}; the run stopped at once. Its last complete checkpoint"
            f"{kept} and log lines are kept: free space on the disk (or make the folder "
            f"writable again) and go on with `snakebot {role} --resume {run_dir}`")


def _run(args: argparse.Namespace) -> int:
    island = getattr(args, "island", "")
    run_id = getattr(args, "run_id", "")
    set_process_name(f"sb-master-{island}" if island else "snakebot-evolve")
    try:
        if args.resume is not None:
            return _resume(args)
        problem = args.problem or config_from_args(args).problem.name
        config = config_from_args(args, _shorthand_overrides(args, _engine_section(problem)))
        if island:
            config = for_island(config, island)
        if args.role == "master" and not config.transport.connect:
            raise ConfigError("snakebot master needs --connect ENDPOINT (or "
                              "transport.connect); for a local run use snakebot evolve")
        if args.role == "evolve" and config.islands.count > 1:
            if not config.transport.connect and config.run.workers < 1:
                raise ConfigError("--islands needs embedded workers for its masters to "
                                  "share: give --workers N with N >= 1 (run.workers)")
            stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
            run_id = f"{stamp}-seed{config.run.seed}"
            root = Path(config.run.out) if config.run.out else Path("runs") / run_id
            require_unused(root)
            try:
                return run_archipelago(config, root, run_id, beside=lambda endpoint:
                                       dashboard_on_router(args, config, endpoint))
            except DashboardError as exc:
                print(f"snakebot {args.role}: {exc}", file=sys.stderr)
                return EXIT_BAD_INPUT
        if config.seeding.active:
            choose_seeds(config.seeding, config.genotype)  # a bad pool: refused before a run
        if config.transport.connect or config.transport.zenoh_config:
            client_config(config.transport)  # a bad Zenoh config: refused before a run
        run_dir = RunDirectory(default_run_dir(config, run_id, island), problem_of(config),
                               config=config)
    except (ConfigError, RunDirectoryError, PoolError, TransportError) as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return _evolve_in(args, config, run_dir, island, run_id, None)


@contextlib.contextmanager
def _announced(line: str) -> Iterator[None]:
    """Print the run's first line once the stop signals are handled (a signal from then on
    stops the run cleanly)."""
    print(line, flush=True)
    yield


@contextlib.contextmanager
def live_updates(config: Config, evaluator: Any, run_dir: Path) -> Iterator[LivePublisher | None]:
    """The run's live publisher on the evaluator's session (``None`` where there is no
    Zenoh session or ``transport.live`` is off)."""
    session = getattr(evaluator, "session", None)
    if session is None or not config.transport.live:
        yield None
        return
    label = run_label(run_dir.parent.name, run_dir.name)
    with LivePublisher(session, label, config_to_toml(config), config.problem.name,
                       config.transport.key_prefix) as publisher:
        yield publisher


def _with_workers(advance: Callable[..., None], publisher: LivePublisher | None,
                  evaluator: Any) -> Callable[..., None]:
    if publisher is None:
        return advance

    def on_result(*args: Any) -> None:
        advance(*args)
        publisher.workers(evaluator)
    return on_result


def _with_generation(progress: Callable[[dict[str, Any]], None],
                     publisher: LivePublisher | None,
                     best_xml: Path) -> Callable[[dict[str, Any]], None]:
    if publisher is None:
        return progress

    def on_generation(record: dict[str, Any]) -> None:
        progress(record)
        publisher.generation(record, best_xml)
    return on_generation


def _evolve_in(args: argparse.Namespace, config: Config, run_dir: RunDirectory, island: str,
               run_id: str, resume: checkpoint.Checkpoint | None) -> int:
    """Run (or continue) the GP in ``run_dir`` and report the outcome."""
    params = search_of(config).params(config)
    where = (f"workers on {', '.join(config.transport.connect)}" if config.transport.connect
             else f"{config.run.workers} local workers")
    try:
        with run_dir, GracefulStop() as stop, \
                _announced(f"snakebot {args.role}: run directory {run_dir.path}  "
                           f"({config.problem.name}, population {params.population}, "
                           f"{params.generations} generations, {where}, "
                           f"seed {config.run.seed})"), \
                open_evaluator(config, run_dir.path / runfolder.LOGS, name=island) as evaluator, \
                island_migration(config, island, run_id, run_dir.path) as migration, \
                progress_line(params.generations, island if run_id else "",
                              evaluator) as progress, \
                live_updates(config, evaluator, run_dir.path) as publisher, \
                dashboard_beside(args, config, getattr(evaluator, "session", None),
                                 (run_dir.path,)):
            evaluator.on_result = _with_workers(progress.advance, publisher, evaluator)
            if hasattr(evaluator, "cancel"):  # a stop request ends a wait for workers
                stop.on_request(evaluator.cancel)
            outcome = evolve(config, evaluator, run_dir,
                             _with_generation(progress, publisher, run_dir.path / runfolder.BEST),
                             should_stop=lambda: stop.requested, migration=migration,
                             resume=resume, on_batch_start=progress.start_generation)
    except TransportError as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_NO_ROUTER
    except DashboardError as exc:
        print(f"snakebot {args.role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    best = outcome.best_result
    if best is not None:
        print(f"best of run: fitness {best.fitness:.2f}, heading {best.heading_deg:.1f} deg, "
              f"displacement {best.displacement_m:.2f} m (generation "
              f"{outcome.best.generation if outcome.best else '-'}); stopped: "
              f"{outcome.stop_reason}")
    if outcome.stop_message:
        print(f"snakebot {args.role}: {outcome.stop_message}; stopped with generations 0 to "
              f"{outcome.generations - 1} done (resume with --resume {run_dir.path})",
              file=sys.stderr)
    print(f"results in {run_dir.path}/ (best.xml, log.jsonl, population.xml, summary.json)")
    if best is not None:
        print(next_steps(run_dir.path))
    if getattr(args, "dashboard", False):
        print(f"(the dashboard stopped with the run; `snakebot dashboard {run_dir.path}` "
              f"shows it again)")
    if outcome.stop_reason == "no workers":
        return EXIT_NO_ROUTER
    return EXIT_INTERRUPTED if outcome.stop_reason == "interrupted" else EXIT_OK
