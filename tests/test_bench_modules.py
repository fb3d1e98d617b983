"""Every benchmark module imports against today's code (a moved name breaks `make bench`,
which no other test runs)."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODULES = sorted(p.stem for p in (ROOT / "bench").glob("*.py") if p.stem != "__init__")


@pytest.mark.parametrize("name", MODULES)
def test_the_benchmark_module_imports(name):
    module = importlib.import_module(f"bench.{name}")
    assert module.__doc__, f"bench/{name}.py says what it measures"


def test_the_float32_state_control_perturbs_the_trial_and_leaves_no_callback():
    import dataclasses

    import mujoco
    import numpy as np

    from bench import bench_warp
    from snakebot.worker.evaluate import evaluate_genotype
    from snakebot.worker.model import ModelCache

    sim = dataclasses.replace(bench_warp.calibrated(), duration=1.0)
    models = ModelCache()
    exact, program = next((result, program) for program in bench_warp.random_programs()
                          if (result := evaluate_genotype(program, sim, models)).fitness > 1)
    rounded = bench_warp.float32_state_cpu(program, sim, models)
    assert exact.ok and rounded.ok
    assert mujoco.get_mjcb_control() is None  # MuJoCo's callback is global: it is put back
    # float32's errors, not another trial: the same fitness to a few parts in a million,
    # and not bit for bit (the rounding did run)
    assert np.isclose(rounded.fitness, exact.fitness, rtol=1e-4, atol=1e-6)
    assert rounded.fitness != exact.fitness
    again = evaluate_genotype(program, sim, models)
    assert again.fitness == exact.fitness  # the CPU engine is untouched afterwards
