"""The gallery of the models researchers already have (issue 53): gymnasium's six
locomotion robots and four of dm_control's, each loaded unmodified from its installed
package, evolved for 20 generations, its best watched (docs/mjcf-gallery.md).

Usage (from the repository's root)::

    python experiments/mjcf_gallery.py run [--only ant,hopper]   # runs/gallery/<name>
    python experiments/mjcf_gallery.py page                      # docs/mjcf-gallery.md

``run`` starts one ``snakebot evolve`` per model with ``examples/gallery/<name>.toml``
(a model's run is skipped where its summary exists); ``page`` re-evaluates the zero program
under each run's own config, renders each best (``snakebot replay``), copies each run's
summary and best program beside the page, and writes it with the labels given after
watching the renders (:data:`WATCHED`).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import shutil
import subprocess
import sys
from pathlib import Path

from snakebot.common.config import load_config
from snakebot.common.files import write_atomic
from snakebot.problems import PROBLEMS
from snakebot.worker.side import WorkerModels, evaluate_document

ROOT = Path(__file__).resolve().parent.parent
GALLERY = ROOT / "examples" / "gallery"
RUNS = ROOT / "runs" / "gallery"
PAGE = ROOT / "docs" / "mjcf-gallery.md"
FIGURES = ROOT / "docs" / "mjcf-gallery"
MODELS = {
    "ant": ("gymnasium", "envs/mujoco/assets/ant.xml", "Ant-v5"),
    "half_cheetah": ("gymnasium", "envs/mujoco/assets/half_cheetah.xml", "HalfCheetah-v5"),
    "hopper": ("gymnasium", "envs/mujoco/assets/hopper.xml", "Hopper-v5"),
    "walker2d": ("gymnasium", "envs/mujoco/assets/walker2d.xml", "Walker2d-v5"),
    "swimmer": ("gymnasium", "envs/mujoco/assets/swimmer.xml", "Swimmer-v5"),
    "humanoid": ("gymnasium", "envs/mujoco/assets/humanoid.xml", "Humanoid-v5"),
    "dm_cheetah": ("dm_control", "suite/cheetah.xml", "cheetah (includes)"),
    "dm_walker": ("dm_control", "suite/walker.xml", "walker (includes)"),
    "dm_quadruped": ("dm_control", "suite/quadruped.xml", "quadruped (includes, tendons)"),
    "dm_dog": ("dm_control", "suite/dog.xml", "dog (includes, 162 meshes, a skin)"),
}
# What each best does, written after watching its render (``page`` leaves "not watched"
# where a model has no entry).
WATCHED: dict[str, str] = {
    "ant": "stands on bent legs and shuffles 0.27 m: it earns the healthy reward, not a walk",
    "half_cheetah": "rocks on its back legs and nose, 1.8 m of travel that nets almost "
                    "nothing forward",
    "hopper": "balances upright, leans, and falls at the end: no hop",
    "walker2d": "crouches on one bent leg and stays up the 8 s, 0.31 m: no walk",
    "swimmer": "folds into a V and swims 1.6 m forward: swims",
    "humanoid": "stoops, staggers a step and falls after about 2.5 s: falls",
    "dm_cheetah": "bounds forward on its legs, 7.7 m in 8 s: runs",
    "dm_walker": "steps forward and falls: falls",
    "dm_quadruped": "rears and tumbles onto its back (2.9 m): falls",
    "dm_dog": "curls up, rolls over and falls: falls",
}


def model_path(package: str, relative: str) -> Path:
    """A model file of an installed package, found without importing it."""
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        raise SystemExit(f"{package} is not installed: pip install -e '.[test]'")
    return Path(next(iter(spec.submodule_search_locations))) / relative


def command(name: str, portable: bool = False) -> list[str]:
    """The evolve command of one model; ``portable``: as the page prints it, the package's
    folder written ``$GYMNASIUM`` or ``$DM_CONTROL`` (the page says how to set them)."""
    package, relative, _ = MODELS[name]
    model = f"${package.upper()}/{relative}" if portable else str(model_path(package, relative))
    return ["snakebot", "evolve", "--config", f"examples/gallery/{name}.toml", "--set",
            f"problem.model={model}", "--workers", "2", "--out", f"runs/gallery/{name}"]


def run(names: list[str]) -> None:
    """Evolve each model not yet run (in-process: the same run as with 2 workers)."""
    for name in names:
        out = RUNS / name
        if (out / "summary.json").exists():
            print(f"{name}: done already", file=sys.stderr)
            continue
        shutil.rmtree(out, ignore_errors=True)
        argv = [sys.executable, "-m", "snakebot", *command(name)[1:]]
        argv[argv.index("--workers") + 1] = "0"
        print(f"{name}: {' '.join(command(name))}", file=sys.stderr, flush=True)
        subprocess.run(argv, cwd=ROOT, check=True)


def _row(name: str) -> tuple[str, str]:
    """A model's table row and its section, from its run."""
    package, relative, title = MODELS[name]
    out = RUNS / name
    summary = json.loads((out / "summary.json").read_text())
    config = load_config(out / "config.toml")
    problem = PROBLEMS["mjcf"]
    zero = evaluate_document((ROOT / "examples" / "zero.xml").read_text(), problem,
                             problem.settings(config), WorkerModels())
    best = summary["best"]
    keep = FIGURES / "runs" / name
    keep.mkdir(parents=True, exist_ok=True)
    for part in ("summary.json", "best.xml", "log.jsonl"):
        shutil.copy2(out / part, keep / part)
    render = FIGURES / f"{name}.png"
    subprocess.run([sys.executable, "-m", "snakebot", "replay", str(out / "best.xml"),
                    "--out", str(render), "--width", "320", "--height", "240"], cwd=ROOT,
                   check=True, capture_output=True)
    watched = WATCHED.get(name, "not watched")
    row = (f"| {title} ({package}) | {best['fitness']:.2f} | {zero.fitness:.2f} "
           f"({zero.facts.get('gait')}) | {(best.get('facts') or {}).get('gait', '-')} | "
           f"{watched} |")
    section = "\n".join([
        f"### {title}", "",
        "```sh", ".venv/bin/" + " ".join(command(name, portable=True)), "```", "",
        f"`{package}/{relative}` as installed; settings `examples/gallery/{name}.toml` "
        f"({config.mjcf.describe_trial()}). Best of 20 generations: fitness "
        f"{best['fitness']:.2f} (the zero program: {zero.fitness:.2f}). Watched: "
        f"{watched}.", "",
        f"![{title}](mjcf-gallery/{name}.png)", ""])
    return row, section


def page() -> None:
    """Write docs/mjcf-gallery.md from the runs (see the module docstring)."""
    rows, sections = [], []
    for name in MODELS:
        if not (RUNS / name / "summary.json").exists():
            print(f"{name}: no run yet", file=sys.stderr)
            continue
        row, section = _row(name)
        rows.append(row)
        sections.append(section)
    text = "\n".join([
        "# Gallery: the MuJoCo models researchers already have, unmodified", "",
        "Written by `python experiments/mjcf_gallery.py page` from the runs of "
        "`python experiments/mjcf_gallery.py run` (issue 53). Each model is loaded as its "
        "package ships it, with its includes, meshes and textures (docs/mjcf.md); one run "
        "each (n = 1, seed 1): population 60, 20 generations; fitness as the model's "
        "settings file says, for gymnasium's the task's reward integrated over the trial "
        "(= dt x return at gymnasium's dt, contact costs left out). The zero program holds "
        "every actuator at 0. One run per model shows that it evolves, not how well this GP "
        "does on it. The commands name the installed packages' folders:", "",
        "```sh",
        "GYMNASIUM=$(.venv/bin/python -c \"import gymnasium, pathlib; "
        "print(pathlib.Path(gymnasium.__file__).parent)\")",
        "DM_CONTROL=$(.venv/bin/python -c \"import importlib.util; "
        "print(importlib.util.find_spec('dm_control').submodule_search_locations[0])\")",
        "```", "",
        "| model | best fitness | the zero program (its gait) | best's gait class | "
        "watched |", "|---|---|---|---|---|", *rows, "",
        "**What this shows.** All ten load, compile and evolve as their packages ship them, "
        "dm_control's dog with its 162 meshes and skin sent to the workers by hash. What they "
        "learn in 20 generations of 60 is modest and said as it is: the swimmer swims and "
        "dm_control's cheetah bounds forward; the legged robots with a healthy reward mostly "
        "learn to stay up (the ant, walker2d) or fall later (hopper, humanoid), and those "
        "without one fall over forward. The programs are open loop (functions of time and "
        "of the actuator's index, no sensing) and the runs short; a gait here is a starting "
        "point, not a benchmark against gymnasium's learned policies.", "", *sections])
    write_atomic(PAGE, text + "\n")
    print(f"wrote {PAGE}", file=sys.stderr)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    runner = commands.add_parser("run", help="evolve each model")
    runner.add_argument("--only", default="", help="comma-separated model names")
    commands.add_parser("page", help="write the gallery page")
    args = parser.parse_args()
    if args.command == "run":
        run([n for n in MODELS if not args.only or n in args.only.split(",")])
    else:
        page()


if __name__ == "__main__":
    main()
