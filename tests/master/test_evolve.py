"""The evolution loop on real simulations: reproducible across worker counts, files, failures."""

from __future__ import annotations

import dataclasses
import json
import multiprocessing
import os
import signal
import subprocess
import sys

import pytest
from lxml import etree

from snakebot.common.config import Config, RunConfig, load_config
from snakebot.common.genotype import from_element, parse_document
from snakebot.common.gp_config import GPConfig
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.master.evaluators import InProcessEvaluator, LocalPoolEvaluator
from snakebot.master.evolve import evolve
from snakebot.master.rundir import RunDirectory, RunDirectoryError
from snakebot.problems import PROBLEMS
from tests.conftest import example

SNAKEBOT = PROBLEMS["snakebot"]

TINY = Config.of(sim=SimConfig(duration=1.0), gp=GPConfig(population=12, generations=3,
                                                      target_fitness=1e9),
              run=RunConfig(seed=5))
FITNESS_COLUMNS = ("best", "mean", "median", "best_so_far", "best_heading_deg", "mean_nodes")


def columns(records):
    return [[r[c] for c in FITNESS_COLUMNS] for r in records]


def test_same_seed_and_config_give_the_same_log_with_1_or_2_workers():
    with InProcessEvaluator(SNAKEBOT, TINY.sim) as evaluator:
        in_process = evolve(TINY, evaluator)
    with LocalPoolEvaluator(SNAKEBOT, TINY.sim, workers=1) as evaluator:
        one = evolve(TINY, evaluator)
    with LocalPoolEvaluator(SNAKEBOT, TINY.sim, workers=2) as evaluator:
        two = evolve(TINY, evaluator)
    assert columns(one.records) == columns(two.records) == columns(in_process.records)
    assert one.best.genotype == two.best.genotype
    other_seed = dataclasses.replace(TINY, run=RunConfig(seed=6))
    with InProcessEvaluator(SNAKEBOT, TINY.sim) as evaluator:
        assert columns(evolve(other_seed, evaluator).records) != columns(in_process.records)


def test_cache_spares_elites_and_duplicates_and_counts_the_hits():
    with InProcessEvaluator(SNAKEBOT, TINY.sim) as evaluator:
        outcome = evolve(TINY, evaluator)
    first, *later = outcome.records
    assert first["evaluations"] + first["cache_hits"] == 12
    for record in later:
        assert record["cache_hits"] >= TINY.gp.elites
        assert record["evaluations"] + record["cache_hits"] == 12


def test_failed_evaluations_score_worst_are_counted_and_do_not_stop_the_run():
    violent = SimConfig(timestep=0.04, control_dt=0.04, integrator="Euler", armature=0.0,
                        damping=0.0, kp=5000.0, torque_limit=10000.0, duration=1.0)
    config = TINY.replaced(sim=violent)
    with InProcessEvaluator(SNAKEBOT, violent) as evaluator:
        outcome = evolve(config, evaluator)
    assert outcome.generations == 3
    assert sum(r["failures"] for r in outcome.records) > 0
    for record in outcome.records:
        assert record["failures"] + (record["best"] is not None) >= 1


def test_run_directory_holds_config_log_best_population_and_summary(tmp_path):
    with RunDirectory(tmp_path / "run", SNAKEBOT) as run_dir, InProcessEvaluator(SNAKEBOT, TINY.sim) as evaluator:
        outcome = evolve(TINY, evaluator, run_dir)
    run = tmp_path / "run"
    assert load_config(run / "config.toml") == TINY
    lines = [json.loads(line) for line in (run / "log.jsonl").read_text().splitlines()]
    assert len(lines) == 3 and lines == list(outcome.records)
    for key in ("best", "mean", "median", "mean_nodes", "evaluations", "cache_hits",
                "failures", "wall_s", "evals_per_s"):
        assert key in lines[0]
    best, meta = parse_document((run / "best.xml").read_text())
    assert best == outcome.best.genotype
    assert float(meta["fitness"]) == pytest.approx(outcome.best.fitness)
    assert int(meta["generation"]) == outcome.best.generation
    population = etree.parse(str(run / "population.xml")).getroot()
    assert population.get("size") == "12" and len(population) == 12
    assert all(from_element(e) for e in population)
    # Each program with the gait its evaluation measured (what seeding by gait reads).
    assert sum(e.get("gait") in ("still", "sidewinding", "rolling", "tumbling", "undulation")
               for e in population) >= 10
    summary = json.loads((run / "summary.json").read_text())
    assert summary["stop_reason"] == "budget" and summary["best"]["status"] == "ok"


def test_a_run_that_goes_on_past_its_target_keeps_what_it_would_have_stopped_with(tmp_path):
    # A low target that an early generation's best passes, and no stop there: the papers'
    # runs stopped at their target, so at-target.xml holds the program they would have kept.
    config = TINY.replaced(gp=dataclasses.replace(
        TINY.gp, generations=4, target_fitness=5.0, stop_at_target=False))
    with RunDirectory(tmp_path / "run", SNAKEBOT) as run_dir, InProcessEvaluator(SNAKEBOT, TINY.sim) as evaluator:
        outcome = evolve(config, evaluator, run_dir)
    first = next(r["generation"] for r in outcome.records if r["best"] >= 5.0)
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["target_reached_generation"] == first and outcome.generations == 4
    _at_target, meta = parse_document((tmp_path / "run" / "at-target.xml").read_text())
    assert int(meta["generation"]) == first
    assert float(meta["fitness"]) == pytest.approx(outcome.records[first]["best"])
    with RunDirectory(tmp_path / "never", SNAKEBOT) as run_dir, InProcessEvaluator(SNAKEBOT, TINY.sim) as evaluator:
        evolve(TINY, evaluator, run_dir)  # a target of 1e9: never reached, no file
    assert not (tmp_path / "never" / "at-target.xml").exists()


def test_a_used_run_directory_is_refused(tmp_path):
    (tmp_path / "log.jsonl").write_text("{}\n")
    with pytest.raises(RunDirectoryError, match="not empty"):
        RunDirectory(tmp_path, SNAKEBOT)


def test_pool_survives_a_worker_process_killed_between_batches():
    sim = SimConfig(duration=1.0)
    documents = [example("sidewinder"), example("zero"), example("paper-fig4")] * 2
    with LocalPoolEvaluator(SNAKEBOT, sim, workers=2) as evaluator:
        before = evaluator.evaluate(documents)
        children = multiprocessing.active_children()
        assert children
        os.kill(children[0].pid, signal.SIGKILL)
        children[0].join(timeout=30)
        after = evaluator.evaluate(documents)
    assert [r.status for r in after] == [Status.OK] * 6
    assert [r.fitness for r in after] == [r.fitness for r in before]


def test_evolve_command_stops_cleanly_after_the_current_generation_on_ctrl_c(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.Popen(
        [sys.executable, "-m", "snakebot", "evolve", "--population", "8", "--generations", "50",
         "--workers", "1", "--set", "sim.duration=1.0", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        lines = []
        for line in proc.stdout:  # wait for the first generation to be reported
            lines.append(line)
            if line.startswith("gen "):
                break
        proc.send_signal(signal.SIGINT)
        _stdout, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stop_reason"] == "interrupted"
    assert 1 <= summary["generations"] < 50
    assert (out / "best.xml").exists() and (out / "population.xml").exists()


def test_the_worker_reports_leaving_the_pen_and_the_run_logs_the_wall_height():
    with InProcessEvaluator(SNAKEBOT, SimConfig(env="pen", pen_height_quarters=1)) as low:
        (escaped,) = low.evaluate([example("sidewinder")])
        assert escaped.facts == {"left_pen": True, "wall_quarters": 1}
    with InProcessEvaluator(SNAKEBOT, SimConfig(env="pen", pen_height_quarters=4)) as high:
        assert high.evaluate([example("sidewinder")])[0].facts["left_pen"] is False
        assert high.evaluate([example("zero")])[0].facts["left_pen"] is False
    config = TINY.replaced(sim=SimConfig(env="pen", duration=1.0,
                                                     pen_height_quarters=2))
    with InProcessEvaluator(SNAKEBOT, config.sim) as evaluator:
        outcome = evolve(config, evaluator)
    assert [r["pen_height_quarters"] for r in outcome.records] == [2, 2, 2]  # nobody got out
    assert all(r["pen_cleared"] is False for r in outcome.records)
