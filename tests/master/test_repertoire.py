"""Filling a repertoire end to end: the archive's files, an exact resume, the same archive
on one Zenoh worker or two, and the hexapod's tessellated map of duty factors."""

from __future__ import annotations

import csv
import itertools
import json

from snakebot.master.repertoire import read_archive
from snakebot.problems import PROBLEMS
from tests.master.test_checkpoint import snakebot

SHORT = ["--set", "sim.duration=1.0", "--set", "map_elites.initial=24",
         "--set", "map_elites.batch_size=12", "--seed", "3"]


def without_wall(folder) -> list[dict]:
    return [{k: v for k, v in json.loads(line).items() if k != "wall_s"}
            for line in (folder / "log.jsonl").read_text().splitlines()]


def test_an_archive_fills_and_a_resume_goes_on_to_the_same_archive(tmp_path):
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    assert snakebot("repertoire", *SHORT, "--batches", "4", "--workers", "0",
                    "--out", str(whole)).returncode == 0
    assert snakebot("repertoire", *SHORT, "--batches", "2", "--workers", "0",
                    "--out", str(cut)).returncode == 0
    again = snakebot("repertoire", "--resume", str(cut), "--batches", "4", "--workers", "0")
    assert again.returncode == 0, again.stderr
    assert (whole / "archive.xml").read_text() == (cut / "archive.xml").read_text()
    assert without_wall(whole) == without_wall(cut)
    records = without_wall(whole)
    assert [r["batch"] for r in records] == [0, 1, 2, 3]
    assert all(b["filled"] >= a["filled"] and b["qd_score"] >= a["qd_score"]
               for a, b in itertools.pairwise(records))
    rows = list(csv.DictReader((whole / "archive.csv").open()))
    names, entries = read_archive(whole, PROBLEMS["snakebot"])
    assert names == ["roll_turns", "resting_share", "elongation"]
    assert len(rows) == len(entries) == records[-1]["filled"] > 0
    assert [int(r["cell"]) for r in rows] == [e.cell for e in entries]
    summary = json.loads((whole / "summary.json").read_text())
    assert summary["kind"] == "repertoire" and summary["best"]["fitness"] == max(
        e.fitness for e in entries)


def test_the_same_seed_gives_the_same_archive_on_one_zenoh_worker_or_two(tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    for workers, out in (("1", one), ("2", two)):
        proc = snakebot("repertoire", *SHORT, "--batches", "3", "--workers", workers,
                        "--out", str(out))
        assert proc.returncode == 0, proc.stderr
    assert (one / "archive.xml").read_text() == (two / "archive.xml").read_text()
    assert without_wall(one) == without_wall(two)


def test_the_hexapod_fills_a_tessellation_of_its_six_duty_factors(tmp_path):
    out = tmp_path / "hexapod"
    proc = snakebot("repertoire", "--problem", "hexapod", "--set", "hexapod.duration=1.0",
                    "--set", "map_elites.cells=32", "--set", "map_elites.cvt_samples=2000",
                    "--set", "map_elites.initial=16", "--set", "map_elites.batch_size=8",
                    "--batches", "2", "--workers", "0", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    names, entries = read_archive(out, PROBLEMS["hexapod"])
    assert len(names) == 6 and entries
    assert all(len(e.descriptor) == 6 and all(0 <= v <= 1 for v in e.descriptor)
               for e in entries)


def test_a_problem_without_descriptors_or_a_bad_map_is_refused(tmp_path):
    bad = snakebot("repertoire", "--set", "map_elites.descriptors=['lift']", "--workers", "0",
                   "--out", str(tmp_path / "bad"))
    assert bad.returncode == 2 and "this problem has roll_turns" in bad.stderr


def test_the_report_draws_the_map_and_any_cell_can_be_watched(tmp_path):
    out = tmp_path / "rep"
    assert snakebot("repertoire", *SHORT, "--batches", "2", "--workers", "0",
                    "--out", str(out)).returncode == 0
    report = snakebot("report", str(out), "--out", str(tmp_path / "report"))
    assert report.returncode == 0, report.stderr
    page = (tmp_path / "report" / "index.html").read_text()
    assert "map.png" in page and "growth.png" in page and "--cell" in page
    assert (tmp_path / "report" / "map.png").stat().st_size > 10_000
    _, entries = read_archive(out, PROBLEMS["snakebot"])
    cell = entries[0].cell
    traces = snakebot("replay", str(out / "archive.xml"), "--cell", str(cell), "--traces",
                      "--out", str(tmp_path / "cell.png"))
    assert traces.returncode == 0, traces.stderr
    assert "with its run's config" in traces.stderr  # the repertoire's own robot
    missing = snakebot("replay", str(out / "archive.xml"), "--cell", "999999", "--traces",
                       "--out", str(tmp_path / "none.png"))
    assert missing.returncode == 2 and "no elite in that cell" in missing.stderr


def test_a_seeded_repertoire_starts_from_its_pools_programs(tmp_path):
    from snakebot.common.sim_config import SimConfig
    from snakebot.master.evaluators import InProcessEvaluator
    from tests.conftest import example

    seeded, plain = tmp_path / "seeded", tmp_path / "plain"
    pool = ["--set", 'seeding.pool=["examples/sidewinder.xml"]', "--set", "seeding.count=1"]
    for out, extra in ((seeded, pool), (plain, [])):
        proc = snakebot("repertoire", *SHORT, *extra, "--batches", "1", "--workers", "0",
                        "--out", str(out))
        assert proc.returncode == 0, proc.stderr
    with InProcessEvaluator(PROBLEMS["snakebot"], SimConfig(duration=1.0)) as own:
        sidewinder = own.evaluate([example("sidewinder")])[0].fitness
    fitness = {round(e.fitness, 9) for e in read_archive(seeded, PROBLEMS["snakebot"])[1]}
    assert round(sidewinder, 9) in fitness
    assert round(sidewinder, 9) not in {
        round(e.fitness, 9) for e in read_archive(plain, PROBLEMS["snakebot"])[1]}
    bad = snakebot("repertoire", *SHORT, "--set", 'seeding.pool=["no/such/folder"]',
                   "--set", "seeding.count=1",
                   "--batches", "1", "--workers", "0", "--out", str(tmp_path / "bad"))
    assert bad.returncode == 2 and "no/such/folder" in bad.stderr and "Traceback" not in bad.stderr
