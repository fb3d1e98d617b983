"""The progress line: plain text when not on a terminal, with the time left."""

from __future__ import annotations

import io

from snakebot.progress import Progress


def record(generation: int, wall: float) -> dict:
    return {"generation": generation, "best": 120.0, "best_so_far": 120.0, "mean": 40.0,
            "best_heading_deg": 90.0, "mean_nodes": 22.5, "evaluations": 180,
            "cache_hits": 20, "failures": 1, "evals_per_s": 30.0, "wall_s": wall}


def test_plain_lines_show_the_numbers_live_workers_and_time_left():
    stream = io.StringIO()
    progress = Progress(10, label="island-2", live_workers=lambda: 2, stream=stream)
    progress(record(0, 6.0))
    progress(record(1, 6.0))
    first, second = stream.getvalue().splitlines()
    assert first.startswith("[island-2] gen   1/10  best  120.00  mean   40.00")
    assert "failed 1" in first and "2 workers" in first and "30.00 ev/s" in first
    assert first.endswith("left ~0m54s") and second.endswith("left ~0m48s")


def test_unknown_worker_count_is_left_out():
    stream = io.StringIO()
    Progress(3, stream=stream)(record(2, 1.0))
    line = stream.getvalue()
    assert "workers" not in line and line.startswith("gen   3/3") and "left ~0m00s" in line
