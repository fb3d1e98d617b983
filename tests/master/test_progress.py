"""The progress line: plain text when not on a terminal, with the time left."""

from __future__ import annotations

import io

from snakebot.master.progress import Progress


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
    assert first.startswith("[island-2] gen   0 (1/10)  best  120.00  mean   40.00")
    assert "failed 1" in first and "2 workers" in first and "30.00 ev/s" in first
    assert first.endswith("left ~0m54s") and second.endswith("left ~0m48s")


def test_unknown_worker_count_is_left_out():
    stream = io.StringIO()
    Progress(3, stream=stream)(record(2, 1.0))
    line = stream.getvalue()
    assert "workers" not in line and line.startswith("gen   2 (3/3)") and "left ~0m00s" in line


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_on_a_terminal_a_live_bar_counts_the_generations_evaluations():
    stream = _Terminal()
    with Progress(2, live_workers=lambda: 1, stream=stream) as progress:
        progress.start_generation(4)
        for index in range(3):
            progress.advance(index, None, "w")
        (task,) = progress._bar.tasks
        assert (task.completed, task.total, task.description) == (3, 4, "gen 0 (1/2)")
        progress.advance(3, None, "w")
        progress(record(0, 2.0))
        progress.start_generation(2)
        (task,) = progress._bar.tasks  # one bar: the generation under way
        assert (task.completed, task.total, task.description) == (0, 2, "gen 1 (2/2)")
    shown = stream.getvalue()
    assert "gen 0 (1/2)  best 120.0" in shown and "ev/s" in shown


def test_plain_output_draws_no_bar_and_ignores_the_counts():
    stream = io.StringIO()
    with Progress(1, stream=stream) as progress:
        progress.start_generation(5)
        progress.advance(0, None, "w")
        progress(record(0, 1.0))
    assert stream.getvalue().count("\n") == 1


def test_on_a_narrow_terminal_the_line_keeps_to_its_width():
    progress = Progress(80, label="", live_workers=lambda: 2, stream=io.StringIO(), bar=False)
    full = progress.line(record(3, 6.0))
    short = progress.line(record(4, 6.0), width=80)
    assert len(full) > 80 and len(short) <= 80
    assert short.startswith("gen 4 (5/80)  best 120.0  mean 40.0") and "left ~" in short
    assert "180 sims (1 failed)" in short
