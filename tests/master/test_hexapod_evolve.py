"""The hexapod on the Snakebot's machinery: the same loop, evaluators, Zenoh workers,
run directories, checkpoints and reports, with the GA and its two phases."""

from __future__ import annotations

import json

from snakebot.common import cpg
from snakebot.common.config import Config, RunConfig, TransportConfig, load_config
from snakebot.common.hexapod_config import GAConfig, HexapodConfig
from snakebot.common.problem_config import ProblemConfig
from snakebot.master.dispatch import ZenohEvaluator
from snakebot.master.evaluation import open_evaluator
from snakebot.master.evaluators import InProcessEvaluator, LocalPoolEvaluator
from snakebot.master.evolve import evolve
from snakebot.master.rundir import RunDirectory
from snakebot.problems import PROBLEMS
from tests.master.test_checkpoint import log_without_timing, snakebot

HEXAPOD_PROBLEM = PROBLEMS["hexapod"]

# Seed 3 reaches the walking phase at generation 5 under the paper's criterion.
HEXAPOD = Config.of(problem=ProblemConfig("hexapod"), hexapod=HexapodConfig(duration=2.0),
                 ga=GAConfig(generations=8), run=RunConfig(seed=3))
COLUMNS = ("phase", "best", "mean", "best_so_far", "best_gait", "best_distance_in", "gaits")
CLI = ["--problem", "hexapod", "--workers", "0", "--seed", "3", "--set",
       "hexapod.duration=2.0"]


def columns(records):
    return [[r[c] for c in COLUMNS] for r in records]


def test_the_oscillator_phase_gives_way_to_walking_with_the_couplings_at_zero():
    with InProcessEvaluator(HEXAPOD_PROBLEM, HEXAPOD.hexapod) as evaluator:
        outcome = evolve(HEXAPOD, evaluator)
    phases = [r["phase"] for r in outcome.records]
    assert phases[0] == 1 and phases[-1] == 2 and phases == sorted(phases)
    first_walk = phases.index(2)
    assert outcome.records[first_walk - 1]["best"] >= 55.0  # the oscillators were ready
    assert outcome.records[first_walk]["best_distance_in"] is not None
    assert outcome.best.generation >= first_walk  # the best is a walker, not an oscillator
    assert isinstance(outcome.best.genotype, cpg.CpgGenotype)


def test_the_same_run_on_one_process_two_processes_and_two_zenoh_workers(tmp_path):
    with InProcessEvaluator(HEXAPOD_PROBLEM, HEXAPOD.hexapod) as evaluator:
        in_process = evolve(HEXAPOD, evaluator)
    with LocalPoolEvaluator(HEXAPOD_PROBLEM, HEXAPOD.hexapod, workers=2) as evaluator:
        pool = evolve(HEXAPOD, evaluator)
    embedded = Config.of(problem=HEXAPOD.problem, hexapod=HEXAPOD.hexapod, ga=HEXAPOD.ga,
                      run=RunConfig(seed=3, workers=2),
                      transport=TransportConfig(key_prefix="thexapod"))
    with open_evaluator(embedded, tmp_path / "logs", notify=lambda line: None) as evaluator:
        assert isinstance(evaluator.inner, ZenohEvaluator)
        zenoh = evolve(embedded, evaluator)
    assert columns(in_process.records) == columns(pool.records) == columns(zenoh.records)
    assert in_process.best.genotype == zenoh.best.genotype


def test_the_run_directory_holds_cpg_documents_and_the_problem(tmp_path):
    with RunDirectory(tmp_path / "run", HEXAPOD_PROBLEM) as run_dir, \
            InProcessEvaluator(HEXAPOD_PROBLEM, HEXAPOD.hexapod) as evaluator:
        evolve(HEXAPOD, evaluator, run_dir)
    run = tmp_path / "run"
    assert load_config(run / "config.toml") == HEXAPOD
    _best, metadata = cpg.parse_document((run / "best.xml").read_bytes())
    assert "fitness" in metadata and "gait" in metadata
    summary = json.loads((run / "summary.json").read_text())
    assert summary["problem"] == "hexapod"
    assert summary["best"]["facts"]["stage"] == 2
    assert (run / "population.xml").read_text().count("<cpg ") == HEXAPOD.ga.population


def test_the_command_line_run_resumes_and_extends_the_ga_budget(tmp_path):
    straight, extended = tmp_path / "straight", tmp_path / "extended"
    assert snakebot("evolve", *CLI, "--generations", "8", "--out", str(straight)).returncode == 0
    first = snakebot("evolve", *CLI, "--generations", "6", "--out", str(extended))
    assert first.returncode == 0, first.stderr
    assert "phase 2" in first.stdout  # the progress line shows the GA's phase
    resumed = snakebot("evolve", "--resume", str(extended), "--generations", "8")
    assert resumed.returncode == 0, resumed.stderr
    assert log_without_timing(extended) == log_without_timing(straight)
    assert (extended / "best.xml").read_text() == (straight / "best.xml").read_text()


def test_evaluate_show_and_report_read_a_hexapod_run(tmp_path):
    run = tmp_path / "run"
    assert snakebot("evolve", *CLI, "--generations", "7", "--out", str(run)).returncode == 0
    shown = snakebot("show", str(run / "best.xml"))
    assert shown.returncode == 0 and "oscillator: W01" in shown.stdout
    assert "coupling:   A" in shown.stdout and "65 bits" in shown.stdout
    evaluated = snakebot("evaluate", str(run / "best.xml"), "--set", "hexapod.duration=2.0",
                         "--json")
    assert evaluated.returncode == 0
    assert json.loads(evaluated.stdout)["facts"]["stage"] == 2
    report = snakebot("report", str(run), "--out", str(tmp_path / "report"))
    assert report.returncode == 0, report.stderr
    page = (tmp_path / "report" / "index.html").read_text()
    assert "Best controller" in page and "footfall.png" in page
    assert (tmp_path / "report" / "footfall.png").stat().st_size > 0


def test_hexapod_islands_migrate_cpg_programs_and_report(tmp_path):
    root = tmp_path / "islands"
    proc = snakebot("evolve", "--problem", "hexapod", "--islands", "2", "--workers", "2",
                    "--generations", "12", "--seed", "3", "--set", "hexapod.duration=1.0",
                    "--set", "islands.interval=2", "--out", str(root))
    assert proc.returncode == 0, proc.stderr
    for island in ("island-1", "island-2"):
        events = [json.loads(line) for line in
                  (root / island / "migrations.jsonl").read_text().splitlines()]
        received = [e for e in events if e["event"] == "received" and e["accepted"]]
        assert received and any(e["event"] == "sent" for e in events)
        assert cpg.parse((root / island / "best.xml").read_bytes())
    report = snakebot("report", str(root), "--out", str(tmp_path / "report"))
    assert report.returncode == 0, report.stderr
