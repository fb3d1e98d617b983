"""Live progress of a run: one status line per generation.

On a terminal the line is drawn with ``rich`` (a live status bar above the log of finished
generations); elsewhere (a file, a pipe, CI) plain lines are printed, one per generation.
Both show the generation, best and mean fitness, heading, mean program size, simulations
and cache hits, failures, evaluations/s, live workers and the estimated time left.
"""

from __future__ import annotations

import statistics
import sys
from collections.abc import Callable
from typing import Any, TextIO


def _fmt(value: Any, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}h{minutes:02d}m" if hours else f"{minutes}m{secs:02d}s"


class Progress:
    """Called with each generation's log record; prints or draws the progress line.

    Args:
        generations: The generation budget.
        label: A prefix (the island's name), or "".
        live_workers: Returns the number of live workers, if known.
        stream: Where to write (default: standard output).
    """

    def __init__(self, generations: int, label: str = "",
                 live_workers: Callable[[], int | None] = lambda: None,
                 stream: TextIO | None = None) -> None:
        self._generations = generations
        self._prefix = f"[{label}] " if label else ""
        self._live_workers = live_workers
        self._stream = stream or sys.stdout
        self._walls: list[float] = []
        self._console = None
        if self._stream.isatty():
            from rich.console import Console  # only on a terminal

            self._console = Console(file=self._stream, highlight=False)

    def line(self, record: dict[str, Any]) -> str:
        """The progress text of one record."""
        self._walls.append(record["wall_s"])
        done = record["generation"] + 1
        left = max(0, self._generations - done) * statistics.fmean(self._walls[-10:])
        workers = self._live_workers()
        migrated = (f"  migrants out {record['emigrants']} in {record['immigrants']}"
                    if "immigrants" in record else "")
        return (f"{self._prefix}gen {done:>3}/{self._generations}  "
                f"best {_fmt(record['best'], '7.2f')}  mean {_fmt(record['mean'], '7.2f')}  "
                f"heading {_fmt(record['best_heading_deg'], '5.1f')}  "
                f"nodes {record['mean_nodes']:6.1f}  evals {record['evaluations']:>4} "
                f"(hits {record['cache_hits']}, failed {record['failures']})  "
                f"{_fmt(record['evals_per_s'], '6.2f')} ev/s  "
                f"{'' if workers is None else f'{workers} workers  '}"
                f"{record['wall_s']:6.1f} s  left ~{_duration(left)}{migrated}")

    def __call__(self, record: dict[str, Any]) -> None:
        text = self.line(record)
        if self._console is not None:
            self._console.print(text, style="bold" if record["best"] == record.get(
                "best_so_far") else None)
        else:
            print(text, file=self._stream, flush=True)
