"""``snakebot adapt REPERTOIRE``: recover from damage by trial and error over a repertoire
(``master/adapt.py``; docs/repertoire.md)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from snakebot.common import runfolder
from snakebot.common.config import ConfigError, load_config, parse_override
from snakebot.common.files import write_atomic
from snakebot.common.provenance import software_versions
from snakebot.common.transport import TransportError
from snakebot.master import map_elites
from snakebot.master.adapt import AdaptSettings, Trial, adapt
from snakebot.master.evaluation import open_evaluator
from snakebot.master.repertoire import RepertoireError, read_archive
from snakebot.problems import check_ready, problem_of

EXIT_OK, EXIT_BAD_INPUT, EXIT_NO_ROUTER = 0, 2, 3
TRIALS = "trials.jsonl"


def add_parser(commands: argparse._SubParsersAction) -> None:
    """Register ``adapt``."""
    parser = commands.add_parser(
        "adapt", help="recover from damage by trial and error over a repertoire",
        description="Intelligent trial and error (Cully et al. 2015): a Gaussian process "
                    "over the repertoire's descriptors, its fitness the prior, picks the "
                    "gait to try next on the damaged robot (--set sim.damage=... or "
                    "hexapod.damage=...), until a trial reaches --alpha of the best "
                    "prediction or --trials are spent. Writes trials.jsonl, summary.json "
                    "and trials.png into --out.")
    parser.add_argument("repertoire", type=Path, help="a repertoire's folder")
    parser.add_argument("--set", dest="overrides", action="append", default=[],
                        metavar="SECTION.KEY=VALUE",
                        help="over the repertoire's config: the damage, mostly")
    parser.add_argument("--trials", type=int, default=150, help="most trials (150)")
    parser.add_argument("--alpha", type=float, default=0.9,
                        help="stop at this share of the best prediction (0.9)")
    parser.add_argument("--no-stop", action="store_true",
                        help="try all --trials, whatever the trials give (the best after "
                             "17 and 150 trials, as Cully et al. report)")
    parser.add_argument("--kappa", type=float, default=0.05, help="UCB weight (0.05)")
    parser.add_argument("--rho", type=float, default=0.4, help="kernel length scale (0.4)")
    parser.add_argument("--workers", type=int, help="local workers, 0 = in this process")
    parser.add_argument("--out", type=Path, help="where the trials go (default: "
                                                  "REPERTOIRE/adapt-<damage>)")
    parser.set_defaults(run=run_adapt)


def _out(args: argparse.Namespace) -> Path:
    if args.out is not None:
        return Path(args.out)
    damage = next((o.split("=", 1)[1] for o in args.overrides if "damage=" in o), "intact")
    return args.repertoire / f"adapt-{damage.strip(chr(34)).replace(':', '-')}"


def run_adapt(args: argparse.Namespace) -> int:
    """Adapt to the damage the overrides give, over the repertoire's map."""
    try:
        overrides = [parse_override(text) for text in args.overrides]
        if args.workers is not None:
            overrides.append(parse_override(f"run.workers={args.workers}"))
        config = check_ready(load_config(args.repertoire / runfolder.CONFIG, overrides))
        problem = problem_of(config)
        map_ = map_elites.geometry(problem.descriptors(), config.map_elites, config.run.seed)
        names, entries = read_archive(args.repertoire, problem)
        settings = AdaptSettings(args.alpha, args.kappa, args.rho, budget=args.trials,
                                 stop_early=not args.no_stop)
    except (ConfigError, RepertoireError, ValueError) as exc:
        print(f"snakebot adapt: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if list(names) != list(map_.names) or not entries:
        print(f"snakebot adapt: {args.repertoire} holds no archive of this config's map",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    out = _out(args)
    out.mkdir(parents=True, exist_ok=True)
    points = np.array([map_.unit(e.descriptor) for e in entries])
    prior = np.array([e.fitness for e in entries])
    documents = [problem.serialise(e.genotype) for e in entries]
    damaged = problem.settings(config)
    print(f"snakebot adapt: {len(entries)} gaits of {args.repertoire}; the robot: "
          f"{damaged.describe_trial()}", flush=True)
    lines: list[str] = []
    try:
        with open_evaluator(config, out / runfolder.LOGS) as evaluator:
            def trial(cell: int) -> float | None:
                result = evaluator.evaluate([documents[cell]], damaged)[0]
                return result.fitness if result.ok else None

            def record(done: Trial) -> None:
                line = json.dumps({"trial": done.number, "cell": entries[done.cell].cell,
                                   "descriptor": list(entries[done.cell].descriptor),
                                   "prior": done.prior, "predicted": done.predicted,
                                   "sd": done.sd, "fitness": done.fitness})
                lines.append(line)
                write_atomic(out / TRIALS, "\n".join(lines) + "\n")
                print(f"trial {done.number:3d}: cell {entries[done.cell].cell:6d}  prior "
                      f"{done.prior:8.2f}  predicted {done.predicted:8.2f}  got "
                      f"{'failed' if done.fitness is None else f'{done.fitness:8.2f}'}",
                      flush=True)

            trials = adapt(points, prior, trial, settings, record)
    except TransportError as exc:
        print(f"snakebot adapt: {exc}", file=sys.stderr)
        return EXIT_NO_ROUTER
    summary = _summary(trials, entries, settings, config)
    write_atomic(out / runfolder.SUMMARY, json.dumps(summary, indent=2) + "\n")
    _figure(out / "trials.png", map_, entries, trials)
    best = summary["best"]
    print(f"adapt: {len(trials)} trials, best {best['fitness']:.2f} (cell {best['cell']}, "
          f"trial {best['trial']}); stopped: {summary['stop_reason']}; results in {out}/")
    return EXIT_OK


def _summary(trials: list[Trial], entries: list[Any], settings: AdaptSettings,
             config: Any) -> dict[str, Any]:
    scored = [t for t in trials if t.fitness is not None]
    best = max(scored, key=lambda t: t.fitness or 0.0) if scored else trials[0]
    return {"kind": "adaptation", "trials": len(trials),
            "stop_reason": "budget" if len(trials) >= settings.budget else "criterion",
            "settings": {"alpha": settings.alpha, "kappa": settings.kappa,
                         "rho": settings.rho, "noise": settings.noise,
                         "budget": settings.budget, "stop_early": settings.stop_early},
            "best": {"trial": best.number, "cell": entries[best.cell].cell,
                     "fitness": best.fitness or 0.0, "prior": best.prior},
            "map_best": max(e.fitness for e in entries),
            "damage": getattr(problem_of(config).settings(config), "damage", ""),
            "versions": software_versions()}


def _figure(path: Path, map_: Any, entries: list[Any], trials: list[Trial]) -> None:
    """The map's first two descriptors, each cell coloured by its fitness in the map, the
    trials marked in order."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = map_.names
    xs = [e.descriptor[0] for e in entries]
    ys = [e.descriptor[1] if len(names) > 1 else 0.0 for e in entries]
    figure, axis = plt.subplots(figsize=(6.4, 5.2))
    dots = axis.scatter(xs, ys, c=[e.fitness for e in entries], s=14, cmap="viridis")
    figure.colorbar(dots, label="fitness in the repertoire (intact)")
    tx = [xs[t.cell] for t in trials]
    ty = [ys[t.cell] for t in trials]
    axis.plot(tx, ty, "-", color="0.5", lw=0.8)
    axis.scatter(tx, ty, facecolors="none", edgecolors="red", s=60, label="trials, in order")
    for t in trials[:20]:
        axis.annotate(str(t.number), (xs[t.cell], ys[t.cell]), fontsize=7, color="red")
    best = max((t for t in trials if t.fitness is not None), key=lambda t: t.fitness or 0.0,
               default=None)
    if best is not None:
        axis.scatter([xs[best.cell]], [ys[best.cell]], marker="*", s=220, color="red",
                     label=f"best trial ({best.fitness:.1f})")
    axis.set_xlabel(names[0])
    axis.set_ylabel(names[1] if len(names) > 1 else "")
    axis.set_title(f"Trial and error over the repertoire: {len(trials)} trials")
    axis.legend(fontsize=8, loc="best")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
