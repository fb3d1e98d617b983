"""``snakebot repertoire``: fill a map of different gaits (MAP-Elites), and ``snakebot
adapt``: recover from damage by trial and error over such a map (docs/repertoire.md)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.config import Config, ConfigError, Override, load_config
from snakebot.common.files import EXIT_WRITE_FAILED, FileWriteError
from snakebot.common.shutdown import GracefulStop
from snakebot.common.transport import TransportError
from snakebot.master import checkpoint
from snakebot.master.evaluation import open_evaluator
from snakebot.master.pool import PoolError
from snakebot.master.repertoire import Repertoire, RepertoireError
from snakebot.master.rundir import RunDirectory, RunDirectoryError
from snakebot.options import add_config_options, config_from_args
from snakebot.problems import PROBLEMS

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER, EXIT_INTERRUPTED = 0, 2, 3, 130


def add_parsers(commands: argparse._SubParsersAction) -> None:
    """Register ``repertoire`` and ``adapt``."""
    parser = commands.add_parser(
        "repertoire", help="fill a map of different gaits (MAP-Elites)",
        description="Fill a repertoire: MAP-Elites over the problem's behaviour descriptors "
                    "([map_elites]), on the same evaluators as 'evolve' (--workers local "
                    "processes, 0 = in this process, or --connect a router). Writes "
                    "archive.xml (one program per cell), archive.csv, log.jsonl (coverage "
                    "and QD-score per batch), best.xml, checkpoint.json and summary.json. "
                    "Ctrl-C once stops after the current batch (--resume goes on).")
    add_config_options(parser)
    parser.add_argument("--problem", choices=list(PROBLEMS), default="",
                        help="what to map (problem.name)")
    parser.add_argument("--seed", type=int, help="run.seed")
    parser.add_argument("--batches", type=int, help="batches in all (map_elites.batches)")
    parser.add_argument("--workers", type=int, help="local workers, 0 = in this process")
    parser.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                        help="router endpoint of an existing deployment")
    parser.add_argument("--out", type=Path, help="the repertoire's folder (run.out)")
    parser.add_argument("--resume", type=Path, metavar="DIR",
                        help="go on from a repertoire's checkpoint, with its own config "
                             "(--batches may extend its budget)")
    parser.set_defaults(run=run_repertoire)
    from snakebot.adapt_command import add_parser as add_adapt

    add_adapt(commands)


def _config(args: argparse.Namespace) -> Config:
    """The repertoire's config: its own on --resume, else the options'."""
    extra = [Override(section, key, value) for section, key, value in (
        ("problem", "name", args.problem or None), ("run", "seed", args.seed),
        ("map_elites", "batches", args.batches), ("run", "workers", args.workers),
        ("transport", "connect", list(args.connect) or None),
        ("run", "out", None if args.out is None else str(args.out))) if value is not None]
    if args.resume is None:
        return config_from_args(args, extra)
    if args.config or args.overrides or args.problem or args.seed is not None or args.out:
        raise ConfigError("--resume goes on with the repertoire's own config.toml; only "
                          "--batches, --workers and --connect may be given")
    return load_config(args.resume / runfolder.CONFIG, [
        o for o in extra if o.section != "problem"])


def run_repertoire(args: argparse.Namespace) -> int:
    """Fill (or go on filling) a repertoire."""
    try:
        config = _config(args)
        out = args.resume or Path(config.run.out or f"runs/repertoire-seed{config.run.seed}")
        resume = (checkpoint.load(out / checkpoint.NAME, config.genotype)
                  if args.resume else None)
        run_dir = RunDirectory(out, PROBLEMS[config.problem.name], resume=resume is not None)
    except (ConfigError, checkpoint.CheckpointError, RunDirectoryError) as exc:
        print(f"snakebot repertoire: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    settings = config.map_elites
    print(f"snakebot repertoire: {out}  ({config.problem.name}, {settings.batches} batches: "
          f"{settings.initial} random, then {settings.batch_size} a batch; seed "
          f"{config.run.seed})", flush=True)
    try:
        with run_dir, GracefulStop() as stop, \
                open_evaluator(config, out / runfolder.LOGS) as evaluator:
            if hasattr(evaluator, "cancel"):
                stop.on_request(evaluator.cancel)
            repertoire = Repertoire(config, evaluator, run_dir, resume)
            summary = repertoire.run(_progress(settings.batches),
                                     should_stop=lambda: stop.requested)
    except (RepertoireError, PoolError) as exc:
        print(f"snakebot repertoire: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except TransportError as exc:
        print(f"snakebot repertoire: {exc}", file=sys.stderr)
        return EXIT_NO_ROUTER
    except FileWriteError as exc:
        print(f"snakebot repertoire: {exc}; its last checkpoint is kept (--resume {out})",
              file=sys.stderr)
        return EXIT_WRITE_FAILED
    print(f"repertoire: {summary['filled']} of {summary['cells']} cells filled "
          f"({summary['coverage']:.1%}), QD-score {summary['qd_score']:.1f}, best "
          f"{(summary['best'] or {}).get('fitness', float('nan')):.2f}; stopped: "
          f"{summary['stop_reason']}")
    print(f"results in {out}/ (archive.xml, archive.csv, log.jsonl, summary.json)")
    return EXIT_INTERRUPTED if summary["stop_reason"] == "interrupted" else EXIT_OK


def _progress(batches: int) -> Callable[[dict[str, Any]], None]:
    def show(record: dict[str, Any]) -> None:
        best = record["best"]
        print(f"batch {record['batch']:4d} ({record['batch'] + 1}/{batches})  filled "
              f"{record['filled']:5d} ({record['coverage']:6.1%})  new {record['new_cells']:4d}"
              f"  improved {record['improved']:4d}  QD {record['qd_score']:10.1f}  best "
              f"{best if best is None else round(best, 2)}  evals {record['evaluations']:4d}"
              f" (hits {record['cache_hits']})  {record['wall_s']:.1f} s", flush=True)
    return show


__all__ = ["add_parsers"]
