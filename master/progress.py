"""Live progress of a run: a bar for the generation under way, a line per generation done.

On a terminal, ``rich`` draws a live bar at the bottom of the screen: the evaluations done
in the current generation out of those it needs (cache hits cost none), their rate and the
time the generation has left; each finished generation's line scrolls above it. Elsewhere
(a file, a pipe, CI) only the generation lines are printed, one per generation, plain.

A generation line shows the generation, best and mean fitness, the best's gait class and
sidewinding index and the mean program size (for the hexapod: the GA's phase, the best's
gait class, distance walked and degrees turned), simulations and cache hits, failures,
evaluations/s, live workers and the estimated time the run has left.
"""

from __future__ import annotations

import statistics
import sys
from collections.abc import Callable
from typing import Any, TextIO


def _fmt(value: Any, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def _gait(record: dict[str, Any]) -> str:
    """The generation best's gait class and sidewinding index, e.g. ``sidewinding 0.93``."""
    gait, index = record.get("best_gait"), record.get("best_sidewinding_index")
    return f"{gait or '-':>11} {_fmt(index, '4.2f')}"


def _details(record: dict[str, Any]) -> str:
    """The problem's own columns: the Snakebot's gait and program size, or the hexapod's
    GA phase, gait and walked distance."""
    if "phase" in record:
        return (f"phase {record['phase']}  {record.get('best_gait') or '-':>6}  "
                f"walked {_fmt(record.get('best_distance_in'), '6.1f')} in  "
                f"turned {_fmt(record.get('best_turn_deg'), '5.1f')} deg")
    return f"{_gait(record)}  nodes {record['mean_nodes']:6.1f}"


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}h{minutes:02d}m" if hours else f"{minutes}m{secs:02d}s"


class Progress:
    """The progress display of one run; use it in a ``with`` block.

    Call :meth:`start_generation` when a generation's simulations begin (the evolution
    loop's ``on_batch_start``), :meth:`advance` as each result arrives (the evaluator's
    ``on_result``), and the object itself with each generation's log record.

    Args:
        generations: The generation budget.
        label: A prefix (the island's name), or "".
        live_workers: Returns the number of live workers, if known.
        stream: Where to write (default: standard output).
        bar: Draw the live bar (default: when ``stream`` is a terminal).
    """

    def __init__(self, generations: int, label: str = "",
                 live_workers: Callable[[], int | None] = lambda: None,
                 stream: TextIO | None = None, bar: bool | None = None) -> None:
        self._generations = generations
        self._prefix = f"[{label}] " if label else ""
        self._live_workers = live_workers
        self._stream = stream or sys.stdout
        self._walls: list[float] = []
        self._bar = None
        self._task = None
        self._generation = 0
        if self._stream.isatty() if bar is None else bar:
            self._bar = _live_bar(self._stream)

    def __enter__(self) -> Progress:
        if self._bar is not None:
            self._bar.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.stop()

    def start_generation(self, simulations: int) -> None:
        """A generation begins, needing ``simulations`` simulations (cache hits aside)."""
        self._generation += 1
        if self._bar is None:
            return
        if self._task is not None:
            self._bar.remove_task(self._task)
        self._task = self._bar.add_task(
            f"{self._prefix}gen {self._generation - 1} ({self._generation}/{self._generations})",
            total=simulations)

    def advance(self, *_result: Any) -> None:
        """One simulation of the current generation is done (any ``on_result`` arguments)."""
        if self._bar is not None and self._task is not None:
            self._bar.advance(self._task)

    def line(self, record: dict[str, Any], width: int | None = None) -> str:
        """The progress text of one generation's record; within ``width`` columns when
        given (a terminal's), the short form: generation, best, mean, gait, simulations,
        failures and time left."""
        self._walls.append(record["wall_s"])
        done = record["generation"] + 1
        left = max(0, self._generations - done) * statistics.fmean(self._walls[-10:])
        workers = self._live_workers()
        migrated = (f"  migrants out {record['emigrants']} in {record['immigrants']}"
                    if "immigrants" in record else "")
        number = record["generation"]
        full = (f"{self._prefix}gen {number:>3} ({done}/{self._generations})  "
                f"best {_fmt(record['best'], '7.2f')}  mean {_fmt(record['mean'], '7.2f')}  "
                f"{_details(record)}  evals {record['evaluations']:>4} "
                f"(hits {record['cache_hits']}, failed {record['failures']})  "
                f"{_fmt(record['evals_per_s'], '6.2f')} ev/s  "
                f"{'' if workers is None else f'{workers} workers  '}"
                f"{record['wall_s']:6.1f} s  left ~{_duration(left)}{migrated}")
        if width is None or len(full) <= width:
            return full
        gait = record.get("best_gait") or "-"
        failed = f" ({record['failures']} failed)" if record["failures"] else ""
        return (f"{self._prefix}gen {number} ({done}/{self._generations})  best "
                f"{_fmt(record['best'], '.1f')}  mean {_fmt(record['mean'], '.1f')}  {gait}  "
                f"{record['evaluations']} sims{failed}  left ~{_duration(left)}")[:width]

    def __call__(self, record: dict[str, Any]) -> None:
        if self._bar is not None:
            from rich.text import Text

            console = self._bar.console
            text = self.line(record, console.width)
            improved = record["best"] is not None and record["best"] == record.get("best_so_far")
            console.print(Text(text, style="bold" if improved else "", no_wrap=True,
                               overflow="ellipsis"))
        else:
            # One write of the whole line: islands share a stdout, and two writes (the
            # text, then its newline) from two processes interleave.
            self._stream.write(self.line(record) + "\n")
            self._stream.flush()


def _live_bar(stream: TextIO) -> Any:
    """A rich live bar: description, bar, done/total, rate, time left (only on terminals)."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        ProgressColumn,
        TextColumn,
        TimeRemainingColumn,
    )
    from rich.text import Text

    class RateColumn(ProgressColumn):
        """Evaluations per second of the current generation."""

        def render(self, task: Any) -> Text:
            speed = task.finished_speed or task.speed
            return Text("- ev/s" if speed is None else f"{speed:.1f} ev/s")

    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                    RateColumn(), TextColumn("left"), TimeRemainingColumn(),
                    console=Console(file=stream, highlight=False), transient=True,
                    auto_refresh=True)
