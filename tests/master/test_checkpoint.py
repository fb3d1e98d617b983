"""Checkpoints: a run killed at a random moment resumes to the same log as one never killed."""

from __future__ import annotations

import contextlib
import json
import random
import signal
import subprocess
import sys

import pytest

from snakebot.master import checkpoint

RUN = ["--workers", "0", "--population", "12", "--generations", "8", "--set",
       "sim.duration=1.0", "--seed", "4"]
TIMING = ("wall_s", "evals_per_s")


def snakebot(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "snakebot", *args], capture_output=True,
                          text=True, timeout=300)


snakebot_cli = snakebot  # for tests that import the package of that name


def log_without_timing(run_dir):
    return [{k: v for k, v in json.loads(line).items() if k not in TIMING}
            for line in (run_dir / "log.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_run_killed_at_a_random_moment_resumes_to_the_same_log(tmp_path, seed):
    reference = tmp_path / "reference"
    assert snakebot("evolve", *RUN, "--out", str(reference)).returncode == 0
    chance = random.Random(seed)
    generation, extra = chance.randint(1, 6), chance.uniform(0.0, 0.15)
    killed = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "snakebot", "evolve", *RUN, "--out",
                             str(killed)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                            text=True)
    try:
        for line in proc.stdout:
            if line.startswith(f"gen {generation - 1:>3} ({generation}/"):
                break
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(timeout=extra)  # let it run on for a random moment
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    finally:
        proc.kill()
    resumed = snakebot("evolve", "--resume", str(killed))
    assert resumed.returncode == 0, resumed.stderr
    assert "resuming" in resumed.stdout
    assert log_without_timing(killed) == log_without_timing(reference)
    assert (killed / "best.xml").read_text() == (reference / "best.xml").read_text()
    assert (killed / "population.xml").read_text() == (reference / "population.xml").read_text()


def test_resume_can_extend_the_budget_and_refuses_what_is_not_a_run(tmp_path):
    run = tmp_path / "run"
    assert snakebot("evolve", *RUN, "--out", str(run)).returncode == 0
    longer = snakebot("evolve", "--resume", str(run), "--generations", "10")
    assert longer.returncode == 0 and len(log_without_timing(run)) == 10
    proc = snakebot("evolve", "--resume", str(tmp_path / "nothing"))
    assert proc.returncode == 2 and "not a run directory" in proc.stderr
    changed = snakebot("evolve", "--resume", str(run), "--population", "50", "--seed", "9")
    assert changed.returncode == 2  # refused, not silently ignored
    assert "--population, --seed cannot change it" in changed.stderr
    assert len(log_without_timing(run)) == 10  # the run is untouched


def test_a_damaged_checkpoint_is_reported_not_trusted(tmp_path):
    path = tmp_path / checkpoint.NAME
    path.write_text('{"format": 99}')
    with pytest.raises(checkpoint.CheckpointError, match="format"):
        checkpoint.load(path)
    path.write_text("{not json")
    with pytest.raises(checkpoint.CheckpointError, match="cannot read"):
        checkpoint.load(path)


def _state_and_cache(count: int):
    import numpy as np

    from snakebot.common.genotype import serialise
    from snakebot.common.gp_config import GPConfig
    from snakebot.common.result import EvalResult, Status
    from snakebot.master import engine
    from snakebot.master.cache import FitnessCache
    from snakebot.master.operators import ramped_half_and_half

    gp, rng = GPConfig(population=count), np.random.default_rng(3)
    population = ramped_half_and_half(rng, gp, count)
    fitness = [float(f) for f in rng.uniform(0, 100, count)]
    state = engine.tell(engine.init(gp), gp, population, fitness)
    cache = FitnessCache()
    results = [EvalResult(status=Status.OK, fitness=f, sim_seconds=16.0) for f in fitness]
    documents = [serialise(g) for g in population]
    return state, rng, cache, list(zip(documents, results, strict=True))


def _cache_content(cache):
    return {key: result.summary() for key, result in cache.items()}


def test_checkpoints_append_only_the_new_results_to_the_cache_journal(tmp_path):
    state, rng, cache, entries = _state_and_cache(30)
    writer = checkpoint.CheckpointWriter(tmp_path)
    for document, result in entries[:10]:
        cache.put(document, "flat", result)
    writer.save(state, rng, cache)
    first = (tmp_path / checkpoint.JOURNAL).read_text()
    small = (tmp_path / checkpoint.NAME).stat().st_size
    for document, result in entries[10:]:
        cache.put(document, "flat", result)
    writer.save(state, rng, cache)
    journal = (tmp_path / checkpoint.JOURNAL).read_text()
    assert journal.startswith(first) and len(journal.splitlines()) == 30
    # The checkpoint itself does not grow with the cache: its results are in the journal.
    assert (tmp_path / checkpoint.NAME).stat().st_size == small
    loaded = checkpoint.load(tmp_path / checkpoint.NAME)
    assert _cache_content(loaded.cache) == _cache_content(cache)
    assert loaded.cache.journal_length == 30


def test_journal_lines_beyond_the_checkpoint_are_ignored_and_a_new_writer_drops_them(tmp_path):
    state, rng, cache, entries = _state_and_cache(12)
    for document, result in entries[:8]:
        cache.put(document, "flat", result)
    checkpoint.CheckpointWriter(tmp_path).save(state, rng, cache)
    reference = _cache_content(cache)
    journal = tmp_path / checkpoint.JOURNAL
    # Killed after appending the next generation's results, before renaming its
    # checkpoint: two whole lines and a torn one the checkpoint does not count.
    extra = journal.read_text().splitlines(keepends=True)[:2]
    journal.write_text(journal.read_text() + "".join(extra) + '["<torn')
    loaded = checkpoint.load(tmp_path / checkpoint.NAME)
    assert _cache_content(loaded.cache) == reference
    # The resumed run's first save writes the journal anew, without the stray lines.
    checkpoint.CheckpointWriter(tmp_path).save(state, rng, loaded.cache)
    assert len(journal.read_text().splitlines()) == 8
    assert _cache_content(checkpoint.load(tmp_path / checkpoint.NAME).cache) == reference


def test_a_missing_or_short_cache_journal_is_reported(tmp_path):
    state, rng, cache, entries = _state_and_cache(6)
    for document, result in entries:
        cache.put(document, "flat", result)
    checkpoint.CheckpointWriter(tmp_path).save(state, rng, cache)
    journal = tmp_path / checkpoint.JOURNAL
    journal.write_text("".join(journal.read_text().splitlines(keepends=True)[:4]))
    with pytest.raises(checkpoint.CheckpointError, match="holds 4 results where"):
        checkpoint.load(tmp_path / checkpoint.NAME)
    journal.write_text('{"not": "an entry"}\n' * 6)
    with pytest.raises(checkpoint.CheckpointError, match="cache entry is damaged"):
        checkpoint.load(tmp_path / checkpoint.NAME)
    journal.unlink()
    with pytest.raises(checkpoint.CheckpointError, match=r"journal .* is missing"):
        checkpoint.load(tmp_path / checkpoint.NAME)


def test_a_format_1_checkpoint_with_its_cache_inline_still_loads(tmp_path):
    state, rng, cache, entries = _state_and_cache(5)
    for document, result in entries:
        cache.put(document, "flat", result)
    checkpoint.CheckpointWriter(tmp_path).save(state, rng, cache)
    data = json.loads((tmp_path / checkpoint.NAME).read_text())
    data["format"] = 1
    data["cache"] = {"hits": 3, "misses": 5,
                     "entries": [[xml, key, result.summary()] for (xml, key), result
                                 in cache.items()]}
    (tmp_path / checkpoint.JOURNAL).unlink()
    (tmp_path / checkpoint.NAME).write_text(json.dumps(data))
    loaded = checkpoint.load(tmp_path / checkpoint.NAME)
    assert _cache_content(loaded.cache) == _cache_content(cache)
    assert (loaded.cache.hits, loaded.cache.misses) == (3, 5)
    assert loaded.state.parents == state.parents


def test_a_run_records_its_software_and_a_resume_under_another_mujoco_is_refused(tmp_path):
    from snakebot.common.provenance import software_versions

    run = tmp_path / "run"
    assert snakebot("evolve", *RUN, "--out", str(run)).returncode == 0
    summary = json.loads((run / "summary.json").read_text())
    assert summary["versions"] == software_versions()
    saved = json.loads((run / checkpoint.NAME).read_text())
    assert checkpoint.load(run / checkpoint.NAME).versions == saved["versions"]
    saved["versions"]["mujoco"] = "3.3.0"
    (run / checkpoint.NAME).write_text(json.dumps(saved))
    log = (run / "log.jsonl").read_text()
    proc = snakebot("evolve", "--resume", str(run), "--generations", "10")
    assert proc.returncode == 2
    assert f"mujoco 3.3.0 -> {software_versions()['mujoco']}" in proc.stderr
    assert (run / "log.jsonl").read_text() == log  # the run is untouched
    saved["versions"] = ["not", "a", "table"]
    (run / checkpoint.NAME).write_text(json.dumps(saved))
    with pytest.raises(checkpoint.CheckpointError, match="versions"):
        checkpoint.load(run / checkpoint.NAME)


def test_the_api_resumes_a_killed_run_to_the_same_log_as_one_never_killed(tmp_path):
    import snakebot
    from snakebot.master.resume import ResumeError

    reference = tmp_path / "reference"
    assert snakebot_cli("evolve", *RUN, "--out", str(reference)).returncode == 0
    killed = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "snakebot", "evolve", *RUN, "--out",
                             str(killed)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                            text=True)
    try:
        for line in proc.stdout:
            if line.startswith("gen   2 (3/"):
                break
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    finally:
        proc.kill()
    seen = []
    run = snakebot.resume(killed, on_generation=seen.append)
    assert seen and seen[0]["generation"] >= 3  # it went on, it did not start again
    assert len(run.log) == 8
    assert log_without_timing(killed) == log_without_timing(reference)
    assert (killed / "best.xml").read_text() == (reference / "best.xml").read_text()
    with pytest.raises(ResumeError, match="not a run directory"):
        snakebot.resume(tmp_path / "nothing")

