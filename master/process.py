"""A master process: one run (or an island of one), from its config to its outcome.

What ``snakebot evolve`` and ``snakebot master`` run in their own process, and what a
master starts its other masters with, a campaign's runs and an archipelago's islands, by
this module's entry (never the CLI's)::

    python -m snakebot.master.process --connect ENDPOINT --config FILE --seed N --out DIR
    python -m snakebot.master.process --connect ENDPOINT --resume DIR
    python -m snakebot.master.process --connect ENDPOINT --config FILE --out DIR \
        --island NAME --run RUN_ID
    python -m snakebot.master.process --connect ENDPOINT --config FILE --seed N \
        --out DIR --islands K

A first SIGINT/SIGTERM finishes the current generation and writes the files (exit 130); a
second aborts. A file that cannot be written stops the run at once (exit 4), its last
complete checkpoint and log kept.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import json
import sys
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.config import Config, ConfigError, Override, config_to_toml, for_island
from snakebot.common.config_options import add_config_options, config_from_args
from snakebot.common.files import EXIT_WRITE_FAILED, FileWriteError
from snakebot.common.live import run_label
from snakebot.common.proctitle import set_process_name
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError, client_config, open_session
from snakebot.master import checkpoint
from snakebot.master.evaluation import open_evaluator
from snakebot.master.evolve import evolve
from snakebot.master.islands.link import IslandLink
from snakebot.master.islands.migration import IslandMigration, MigrationLog
from snakebot.master.live import LivePublisher
from snakebot.master.pool import PoolError, choose_seeds
from snakebot.master.progress import Progress
from snakebot.master.resume import ResumeError, prepare_resume
from snakebot.master.rundir import RunDirectory, RunDirectoryError, require_unused
from snakebot.master.search import search_of
from snakebot.problems import problem_of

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


Beside = Callable[[Any, Config, Path], contextlib.AbstractContextManager[Any]]


@contextlib.contextmanager
def _nothing(session: Any, config: Config, run_dir: Path) -> Iterator[None]:
    yield


def run_master(config: Config, run_dir: RunDirectory, *, role: str = "master",
               island: str = "", run_id: str = "", resume: checkpoint.Checkpoint | None = None,
               beside: Beside | None = None, after: Sequence[str] = ()) -> int:
    """Run (or continue) the search in ``run_dir`` as a master process does: stop signals
    handled in two stages, its evaluator (``open_evaluator``), its island's migration, a
    progress line per generation, its live updates; then the outcome, printed.

    Args:
        config: The run's resolved config.
        run_dir: Its run directory (new, or kept to resume).
        role: How its lines name it (``evolve``, ``master``).
        island: Its island's name (an archipelago's master).
        run_id: The archipelago's run id (none: no migration).
        resume: The checkpoint to go on from.
        beside: ``(the evaluator's Zenoh session or None, the config, the run directory)
            -> a context`` that lives as long as the run (the CLI's dashboard).
        after: Lines to print once the run is over.

    Returns:
        The exit status (0; 3 with no router or no workers; 130 interrupted).

    Raises:
        DashboardError: (or whatever ``beside`` raises) when it cannot start.
    """
    params = search_of(config).params(config)
    where = (f"workers on {', '.join(config.transport.connect)}" if config.transport.connect
             else f"{config.run.workers} local workers")
    try:
        with run_dir, GracefulStop() as stop, \
                _announced(f"snakebot {role}: run directory {run_dir.path}  "
                           f"({config.problem.name}, population {params.population}, "
                           f"{params.generations} generations, {where}, "
                           f"seed {config.run.seed})"), \
                open_evaluator(config, run_dir.path / runfolder.LOGS, name=island) as evaluator, \
                island_migration(config, island, run_id, run_dir.path) as migration, \
                progress_line(params.generations, island if run_id else "",
                              evaluator) as progress, \
                live_updates(config, evaluator, run_dir.path) as publisher, \
                (beside or _nothing)(getattr(evaluator, "session", None), config,
                                     run_dir.path):
            evaluator.on_result = _with_workers(progress.advance, publisher, evaluator)
            if hasattr(evaluator, "cancel"):  # a stop request ends a wait for workers
                stop.on_request(evaluator.cancel)
            outcome = evolve(config, evaluator, run_dir,
                             _with_generation(progress, publisher, run_dir.path / runfolder.BEST),
                             should_stop=lambda: stop.requested, migration=migration,
                             resume=resume, on_batch_start=progress.start_generation)
    except TransportError as exc:
        print(f"snakebot {role}: {exc}", file=sys.stderr)
        return EXIT_NO_ROUTER
    best = outcome.best_result
    if best is not None:
        print(f"best of run: fitness {best.fitness:.2f}, heading {best.heading_deg:.1f} deg, "
              f"displacement {best.displacement_m:.2f} m (generation "
              f"{outcome.best.generation if outcome.best else '-'}); stopped: "
              f"{outcome.stop_reason}")
    if outcome.stop_message:
        print(f"snakebot {role}: {outcome.stop_message}; stopped with generations 0 to "
              f"{outcome.generations - 1} done (resume with --resume {run_dir.path})",
              file=sys.stderr)
    print(f"results in {run_dir.path}/ (best.xml, log.jsonl, population.xml, summary.json)")
    if best is not None:
        print(next_steps(run_dir.path))
    for line in after:
        print(line)
    if outcome.stop_reason == "no workers":
        return EXIT_NO_ROUTER
    return EXIT_INTERRUPTED if outcome.stop_reason == "interrupted" else EXIT_OK


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m snakebot.master.process",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                        required=True, help="the router its workers are on")
    add_config_options(parser)
    parser.add_argument("--seed", type=int, help="run.seed")
    parser.add_argument("--out", type=Path, help="run directory (run.out)")
    parser.add_argument("--resume", type=Path, metavar="RUN_DIR",
                        help="go on with this run, with its own config.toml")
    parser.add_argument("--island", default="", help="this master's island name")
    parser.add_argument("--run", dest="run_id", default="",
                        help="the run id its islands share (none: no migration)")
    parser.add_argument("--islands", type=int, default=0, metavar="K",
                        help="run K islands, each a master process of its own")
    return parser


def _overrides(args: argparse.Namespace) -> list[Override]:
    overrides = [Override("transport", "connect", list(args.connect))]
    if args.seed is not None:
        overrides.append(Override("run", "seed", args.seed))
    if args.out is not None:
        overrides.append(Override("run", "out", str(args.out)))
    if args.islands:
        overrides.append(Override("islands", "count", args.islands))
    return overrides


def resumed(path: Path, role: str = "master", beside: Beside | None = None,
            after: Sequence[str] = (), **resources: Any) -> int:
    """Go on with the run in ``path``, with the resources of ``prepare_resume``
    (``generations``, ``workers``, ``connect``, ``zenoh_config``)."""
    try:
        resumption = prepare_resume(path, **resources)
        run_dir = RunDirectory(resumption.path, problem_of(resumption.config), resume=True)
    except (ResumeError, RunDirectoryError) as exc:
        print(f"snakebot {role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for notice in resumption.notices:
        print(f"snakebot {role}: {notice}", file=sys.stderr)
    config, done = resumption.config, resumption.generations_done
    print(f"snakebot {role}: resuming {run_dir.path} at generation {done} ({done} of "
          f"{search_of(config).params(config).generations} done)", flush=True)
    if resumption.saved is None:
        run_dir.keep_log(0)
    return run_master(config, run_dir, role=role, resume=resumption.saved, beside=beside,
                      after=after)


def started(config: Config, island: str = "", run_id: str = "", role: str = "master",
            beside: Beside | None = None, after: Sequence[str] = ()) -> int:
    """Start a new run of ``config`` (an island's, with ``island`` and ``run_id``)."""
    try:
        if island:
            config = for_island(config, island)
        if config.seeding.active:
            choose_seeds(config.seeding, config.genotype)  # a bad pool: refused before a run
        if config.transport.connect or config.transport.zenoh_config:
            client_config(config.transport)  # a bad Zenoh config: refused before a run
        run_dir = RunDirectory(default_run_dir(config, run_id, island), problem_of(config),
                               config=config)
    except (ConfigError, RunDirectoryError, PoolError, TransportError) as exc:
        print(f"snakebot {role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return run_master(config, run_dir, role=role, island=island, run_id=run_id,
                      beside=beside, after=after)


def archipelago(config: Config, role: str = "evolve",
                beside: Callable[[str], contextlib.AbstractContextManager[Any]] | None = None
                ) -> int:
    """Run ``islands.count`` islands, each a master process of its own, migrating."""
    from snakebot.master.islands.archipelago import run_archipelago

    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    run_id = f"{stamp}-seed{config.run.seed}"
    root = Path(config.run.out) if config.run.out else Path("runs") / run_id
    try:
        require_unused(root)
    except RunDirectoryError as exc:
        print(f"snakebot {role}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return run_archipelago(config, root, run_id, beside=beside)


def main(argv: list[str] | None = None) -> int:
    """The module entry (see the module docstring)."""
    args = _parser().parse_args(argv)
    set_process_name(f"sb-master-{args.island}" if args.island else "snakebot-master")
    try:
        if args.resume is not None:
            return resumed(args.resume, connect=args.connect)
        try:
            config = config_from_args(args, _overrides(args))
        except ConfigError as exc:
            print(f"snakebot master: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        if args.islands:
            return archipelago(config, "evolve")
        return started(config, args.island, args.run_id)
    except FileWriteError as exc:
        islands = bool(args.island) or args.islands > 1
        print(write_failure("master", exc, islands), file=sys.stderr, flush=True)
        return EXIT_WRITE_FAILED


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:  # a second signal while the files are written: no traceback
        sys.exit(EXIT_INTERRUPTED)
