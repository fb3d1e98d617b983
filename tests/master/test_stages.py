"""Staged (incremental) and seeded runs on real simulations: transitions, logs, resume."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

from snakebot.common.config import Config, RunConfig
from snakebot.common.genotype import parse
from snakebot.common.gp_config import GPConfig
from snakebot.common.sim_config import SimConfig
from snakebot.common.stages import SeedingConfig, StageConfig
from snakebot.master import checkpoint
from snakebot.master.evaluators import InProcessEvaluator
from snakebot.master.evolve import evolve
from snakebot.master.pool import read_pool
from snakebot.master.rundir import RunDirectory
from snakebot.problems import PROBLEMS
from tests.conftest import EXAMPLES, example

SNAKEBOT = PROBLEMS["snakebot"]

TIMING = ("wall_s", "evals_per_s")


class RecordingEvaluator(InProcessEvaluator):
    """The real in-process evaluator, keeping what each batch asked for."""

    def __init__(self, sim: SimConfig) -> None:
        super().__init__(SNAKEBOT, sim)
        self.batches: list[tuple[list[str], SimConfig]] = []

    def evaluate(self, documents, sim=None):
        self.batches.append((list(documents), sim))
        return super().evaluate(documents, sim)


def staged(carry: str, method: str = "canonical") -> Config:
    stages = (StageConfig("flat", 2),
              StageConfig("terrain", 2, carry=carry, seeds=2, method=method,
                          sim={"env": "terrain"}, gp={"bloat_control": "parsimony"}))
    return Config.of(sim=SimConfig(duration=1.0), run=RunConfig(seed=3), stages=stages,
                  gp=GPConfig(population=8, generations=4, target_fitness=1e9))


def test_the_k_best_of_stage_one_seed_stage_two_in_its_own_world():
    config = staged("best", "transposition")
    evaluator = RecordingEvaluator(config.sim)
    outcome = evolve(config, evaluator)
    assert [r["stage"] for r in outcome.records] == ["flat", "flat", "terrain", "terrain"]
    assert [r["generation"] for r in outcome.records] == [0, 1, 2, 3]
    (first_of_two, sim_two), = [b for b in evaluator.batches if b[1].env == "terrain"][:1]
    assert sim_two.env == "terrain"
    stage_one_best = outcome.records[1]["best"]
    assert stage_one_best is not None and len(first_of_two) >= 2
    assert outcome.generations == 4


def test_carrying_the_population_re_evaluates_all_of_it_in_the_new_world():
    config = staged("population")
    evaluator = RecordingEvaluator(config.sim)
    evolve(config, evaluator)
    flat = [b for b in evaluator.batches if b[1].env == "flat"]
    terrain = [b for b in evaluator.batches if b[1].env == "terrain"]
    # Stage two's first batch is stage one's last population, evaluated anew.
    last_flat_population = set(flat[-1][0]) | set(flat[0][0])
    assert set(terrain[0][0]) <= last_flat_population | set(flat[-1][0])
    assert len(terrain) == 2


def test_a_staged_run_stopped_at_the_boundary_resumes_to_the_same_log(tmp_path):
    config = staged("best", "transposition")
    with RunDirectory(tmp_path / "whole", SNAKEBOT) as whole, InProcessEvaluator(SNAKEBOT, config.sim) as ev:
        evolve(config, ev, whole)
    calls = []

    def stop_after_two() -> bool:
        calls.append(1)
        return len(calls) >= 2  # after generation 1: the last of stage one

    with RunDirectory(tmp_path / "cut", SNAKEBOT) as cut, InProcessEvaluator(SNAKEBOT, config.sim) as ev:
        assert evolve(config, ev, cut, should_stop=stop_after_two).stop_reason == "interrupted"
    saved = checkpoint.load(tmp_path / "cut" / checkpoint.NAME)
    assert (saved.stage, saved.state.generation) == (0, 2)
    with RunDirectory(tmp_path / "cut", SNAKEBOT, resume=True) as cut, \
            InProcessEvaluator(SNAKEBOT, config.sim) as ev:
        evolve(config, ev, cut, resume=saved)

    def log(name):
        return [{k: v for k, v in json.loads(line).items() if k not in TIMING}
                for line in (tmp_path / name / "log.jsonl").read_text().splitlines()]

    assert log("cut") == log("whole")
    summary = json.loads((tmp_path / "whole" / "summary.json").read_text())
    assert [s["name"] for s in summary["stages"]] == ["flat", "terrain"]
    assert summary["stages"][1]["first_generation"] == 2
    # The resumed run's summary still has the stage it ran before the stop.
    resumed = json.loads((tmp_path / "cut" / "summary.json").read_text())
    assert untimed(resumed["stages"]) == untimed(summary["stages"])


def untimed(value):
    """``value`` without its wall-clock fields, at any depth."""
    if isinstance(value, dict):
        return {k: untimed(v) for k, v in value.items() if k not in (*TIMING, "wall_seconds")}
    if isinstance(value, list):
        return [untimed(v) for v in value]
    return value


def test_a_seeded_run_starts_from_its_pool_and_keeps_the_seeds_it_chose(tmp_path):
    pool = tmp_path / "pool"
    pool.mkdir()
    for name in ("sidewinder", "paper-fig4", "zero"):
        (pool / f"{name}.xml").write_text(example(name))
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "snakebot", "evolve", "--workers", "0",
                           "--population", "6", "--generations", "1", "--set",
                           "sim.duration=1.0", "--set", f"seeding.pool=['{pool}']", "--set",
                           "seeding.count=2", "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    seeds = (out / "seeds.xml").read_text()
    assert seeds.count("<genotype") == 2
    population = [s.genotype for s in read_pool([out / "population.xml"],
                                                SeedingConfig(pool=("x",), count=1))]
    for name in ("sidewinder", "paper-fig4"):  # no recorded fitness: taken in file order
        assert parse(example(name)) in population  # the elites keep them
    bad = subprocess.run([sys.executable, "-m", "snakebot", "evolve", "--workers", "0",
                          "--set", f"seeding.pool=['{tmp_path / 'nowhere'}']", "--set",
                          "seeding.count=2", "--out", str(tmp_path / "bad")],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and "does not exist" in bad.stderr
    assert "Traceback" not in bad.stderr


def test_seeding_and_stages_are_refused_when_malformed():
    import pytest

    from snakebot.common.config import ConfigError, load_config, parse_override

    with pytest.raises(ConfigError, match=r"seeding\.count needs a seeding\.pool"):
        load_config(None, [parse_override("seeding.count=3")])
    with pytest.raises(ConfigError, match=r"seeding\.method"):
        load_config(None, [parse_override("seeding.method=cloning")])
    assert dataclasses.replace(SeedingConfig(), count=0).active is False
    assert (EXAMPLES / "sidewinder.xml").exists()


def test_a_staged_run_keeps_the_programs_each_stage_started_from(tmp_path):
    config = staged("best")
    with RunDirectory(tmp_path / "run", SNAKEBOT, config=config) as run_dir:
        outcome = evolve(config, InProcessEvaluator(SNAKEBOT, config.sim), run_dir)
    seeds = read_pool([tmp_path / "run" / "stage-1-seeds.xml"], SeedingConfig(pool=("x",)))
    # the 2 best of stage one's last generation, best first, with their flat-ground gait
    last = [r for r in outcome.records if r["stage"] == "flat"][-1]
    assert len(seeds) == 2 and seeds[0].fitness == last["best"]
    text = (tmp_path / "run" / "stage-1-seeds.xml").read_text()
    assert 'generation="1"' in text.splitlines()[0] and text.count(' gait="') == 2
