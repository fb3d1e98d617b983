"""Running a campaign: its pending runs as ``snakebot master`` processes on shared workers,
several at once, each recorded when it finishes; resumable at any moment."""

from __future__ import annotations

import contextlib
import dataclasses
import errno
import json
import math
import re
import shutil
import signal
import statistics
import subprocess
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from snakebot.common import runfolder
from snakebot.common.config import Override, config_to_toml, load_config
from snakebot.common.files import (
    EXIT_WRITE_FAILED,
    FileWriteError,
    probe_writable,
    write_atomic,
)
from snakebot.master import prefixes
from snakebot.master.campaign.island_records import island_run_record, island_top_programs
from snakebot.master.campaign.records import run_record, top_programs
from snakebot.master.campaign.spec import Campaign, Case, is_island_case
from snakebot.master.cluster import MASTER_ENTRY, die_with_parent_abruptly, module_command
from snakebot.master.rundir import AT_TARGET_FILE
from snakebot.problems import PROBLEMS


@dataclasses.dataclass
class _Running:
    case: Case
    seed: int
    run_dir: Path
    process: subprocess.Popen[bytes]
    started: float


class CampaignRunner:
    """Runs a campaign's pending runs, ``parallel`` at a time, on one set of workers.

    Args:
        campaign: The loaded campaign.
        notify: Receives one line per event (a run started, finished or failed; status).
        on_progress: Receives :meth:`progress` at the start and after every finished run
            (the campaign's live updates).
    """

    def __init__(self, campaign: Campaign,
                 notify: Callable[[str], None] = lambda line: print(line, flush=True),
                 on_progress: Callable[[dict[str, Any]], None] = lambda progress: None) -> None:
        self.campaign = campaign
        self._notify = notify
        self.on_progress = on_progress
        self._durations: list[float] = []
        self._donors = prefixes.donors([(case.name, case.config) for case in campaign.cases])

    def progress(self) -> dict[str, Any]:
        """Runs done and successes by case, read from the results folder."""
        cases = {}
        for case in self.campaign.cases:
            records = [json.loads(self.result_path(case, seed).read_text(encoding="utf-8"))
                       for seed in self.campaign.seeds()
                       if self.result_path(case, seed).exists()]
            cases[case.name] = {"done": len(records), "total": len(self.campaign.seeds()),
                                "successes": sum(1 for r in records
                                                 if r.get("success_generation") is not None)}
        return {"campaign": self.campaign.spec.name, "cases": cases,
                "runs_done": sum(c["done"] for c in cases.values()),
                "runs_total": len(self.campaign.jobs())}

    def _recorded_wall_s(self, case: Case, seed: int) -> float:
        """A recorded run's wall time (its generations'), 0 where unreadable."""
        try:
            record = json.loads(self.result_path(case, seed).read_text(encoding="utf-8"))
            return float(record.get("wall_s") or 0.0)
        except (OSError, ValueError, TypeError, AttributeError):
            return 0.0

    def result_path(self, case: Case, seed: int) -> Path:
        """Where a run's summary goes."""
        return self.campaign.results / case.name / f"seed-{seed}.json"

    def pending(self) -> list[tuple[Case, int]]:
        """The runs without a summary in the results folder."""
        return [(case, seed) for case, seed in self.campaign.jobs()
                if not self.result_path(case, seed).exists()]

    def prepare(self) -> None:
        """Write each case's resolved config (for its runs) and the campaign's own file."""
        results, runs = self.campaign.results, self.campaign.runs_dir
        results.mkdir(parents=True, exist_ok=True)
        write_atomic(results / "campaign.toml", self.campaign.source)
        for case in self.campaign.cases:
            for folder in (results / case.name, runs / case.name):
                folder.mkdir(parents=True, exist_ok=True)
            text = config_to_toml(case.config)
            write_atomic(runs / case.name / runfolder.CONFIG, text)
            write_atomic(results / case.name / runfolder.CONFIG, text)

    def record(self, case: Case, seed: int, run_dir: Path) -> dict[str, Any]:
        """Write a finished run's summary, best program and top programs to the results
        (an island run's: the islands together, its best island's best)."""
        problem, top = PROBLEMS[case.config.problem.name], self.campaign.spec.top
        folder = self.campaign.results / case.name
        if is_island_case(case):
            record = island_run_record(self.campaign, case, seed, run_dir)
            best_dir = run_dir / record["best"]["island"]
            programs = island_top_programs(run_dir, top, problem)
        else:
            record = run_record(self.campaign, case, seed, run_dir)
            best_dir, programs = run_dir, top_programs(run_dir, top, problem)
        write_atomic(folder / f"seed-{seed}.best.xml",
                     (best_dir / runfolder.BEST).read_text(encoding="utf-8"))
        write_atomic(folder / f"seed-{seed}.top.xml", programs)
        if (run_dir / AT_TARGET_FILE).exists():  # what the run would have stopped with
            write_atomic(folder / f"seed-{seed}.{AT_TARGET_FILE}",
                         (run_dir / AT_TARGET_FILE).read_text(encoding="utf-8"))
        for carried in sorted(run_dir.glob(runfolder.STAGE_SEEDS)):  # what each stage began from
            write_atomic(folder / f"seed-{seed}.{carried.name}",
                         carried.read_text(encoding="utf-8"))
        write_atomic(self.result_path(case, seed), json.dumps(record) + "\n")
        return record

    def run_dir(self, case: Case, seed: int) -> Path:
        """A run's directory."""
        return self.campaign.runs_dir / case.name / f"seed-{seed}"

    def _donor_run(self, case: Case, seed: int, waiting: Sequence[tuple[Case, int]]
                   ) -> tuple[Path | None, bool]:
        """The run directory a pending run starts from (``None``: from scratch), and
        whether it can start now.

        A run already begun resumes; one whose donor has kept its snapshot forks from it;
        one whose donor is still to run or running waits for it; one whose donor will not
        run (failed, or its directory gone) runs its first stage itself.
        """
        donor = self._donors.get(case.name)
        if donor is None or (self.run_dir(case, seed) / runfolder.CONFIG).exists():
            return None, True
        donor_case = next(c for c in self.campaign.cases if c.name == donor[0])
        donor_run = self.run_dir(donor_case, seed)
        if prefixes.has_snapshot(donor_run):
            return donor_run, True
        return None, (donor_case, seed) not in waiting

    def _next_ready(self, queue: Sequence[tuple[Case, int]], running: Sequence[_Running]
                    ) -> tuple[tuple[Case, int], Path | None] | None:
        """The first pending run that can start now, with the run it starts from."""
        waiting = [*queue, *((job.case, job.seed) for job in running)]
        for case, seed in queue:
            donor_run, now = self._donor_run(case, seed, waiting)
            if now:
                return (case, seed), donor_run
        return None

    def _start(self, case: Case, seed: int, endpoint: str, log_dir: Path,
               donor_run: Path | None = None) -> _Running:
        run_dir = self.run_dir(case, seed)
        if donor_run is not None:
            config = load_config(self.campaign.runs_dir / case.name / runfolder.CONFIG, [
                Override("run", "seed", seed), Override("run", "out", str(run_dir)),
                Override("transport", "connect", [endpoint])])
            prefixes.fork(donor_run, run_dir, config_to_toml(config))
        if is_island_case(case):
            options = self._island_options(case, seed, run_dir, endpoint)
        elif (run_dir / runfolder.CHECKPOINT).exists() or (run_dir / runfolder.CONFIG).exists():
            options = ["--resume", str(run_dir)]
        else:
            options = ["--config", str(self.campaign.runs_dir / case.name / runfolder.CONFIG),
                       "--seed", str(seed), "--out", str(run_dir)]
        log_path = log_dir / f"{case.name}-seed-{seed}.log"
        try:
            log_dir.mkdir(parents=True, exist_ok=True)
            log = log_path.open("ab")
        except OSError as exc:
            raise FileWriteError(log_path, exc) from exc
        process = subprocess.Popen(
            module_command(MASTER_ENTRY, "--connect", endpoint, *options),
            stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True, preexec_fn=die_with_parent_abruptly)
        log.close()
        return _Running(case, seed, run_dir, process, time.monotonic())

    def _island_options(self, case: Case, seed: int, run_dir: Path, endpoint: str
                        ) -> list[str]:
        """An archipelago of K islands on the campaign's router and workers, as
        ``snakebot evolve --islands K`` starts one. An island run does not resume (its
        islands migrate asynchronously, docs/islands.md): one cut short starts again from
        scratch."""
        if run_dir.exists():
            self._notify(f"{case.name}/seed-{seed}: an island run cut short starts again "
                         f"from scratch (island runs do not resume)")
            shutil.rmtree(run_dir)
        return ["--islands", str(case.config.islands.count), "--config",
                str(self.campaign.runs_dir / case.name / runfolder.CONFIG),
                "--seed", str(seed), "--out", str(run_dir)]

    def _write_failure(self, job: _Running, name: str) -> FileWriteError:
        """Why a run stopped on a file it could not write: the file and the cause its
        master printed last (where its log took the line), else what a probe write in its
        folder meets now, else that it could not."""
        log = self.campaign.runs_dir / runfolder.LOGS / f"{job.case.name}-seed-{job.seed}.log"
        with contextlib.suppress(OSError):
            with log.open("rb") as handle:
                handle.seek(max(0, log.stat().st_size - 8192))
                tail = handle.read().decode("utf-8", "replace")
            found = re.findall(r"cannot write (\S+): ([^;\n]+);", tail)
            if found:
                path, cause = found[-1]
                return FileWriteError(Path(path), OSError(errno.EIO, cause))
        return probe_writable(job.run_dir) or FileWriteError(
            job.run_dir, OSError(errno.EIO, f"run {name} could not write its files (see "
                                            f"its log, {log})"))

    def _status(self, done: int, total: int, running: Sequence[_Running]) -> str:
        states = []
        for job in running:
            islands = runfolder.island_folders(job.run_dir)
            logs = [runfolder.read_log(path) for path in islands or [job.run_dir]]
            log = min(logs, key=len) if islands else logs[0]
            generation = (f"gen {len(log) - 1} ({len(log)}/{job.case.generations})" if log
                          else "starting")
            states.append(f"{job.case.name}/seed-{job.seed} {generation}")
        left = total - done
        if self._durations and left:
            eta = math.ceil(left / self.campaign.spec.parallel) * statistics.median(
                self._durations)
            eta_text = f", ETA ~{_duration(eta)}"
        else:
            eta_text = ""
        return (f"campaign {self.campaign.spec.name}: {done}/{total} runs done"
                f"{eta_text}; running: {', '.join(states) or '-'}")

    def run(self, endpoint: str, should_stop: Callable[[], bool] = lambda: False,
            status_every_s: float = 60.0) -> int:
        """Run every pending run; return 0, 130 if stopped, 1 if a run failed.

        Args:
            endpoint: The router the masters connect to.
            should_stop: Polled; ``True`` asks the running masters to finish their
                generation, and starts no more runs.
            status_every_s: Interval of the status line.

        Raises:
            FileWriteError: When a file of the campaign, or of one of its runs, cannot be
                written (a full disk, a read-only folder): every running run is asked to
                stop and has, once they have, and none is started; the finished runs'
                summaries are kept and the others resume from their checkpoints.
        """
        self.prepare()
        sitting = _Sitting(queue=self.pending(), total=len(self.campaign.jobs()))
        sitting.done = sitting.total - len(sitting.queue)
        self._record_unrecorded(sitting)
        # The ETA's run length: the median of the runs recorded so far (an earlier sitting's
        # too, by their generations' wall time) and of those that finish now.
        recorded = (self._recorded_wall_s(case, seed) for case, seed in self.campaign.jobs()
                    if (case, seed) not in sitting.queue)
        self._durations = [wall for wall in recorded if wall > 0]
        last_status = time.monotonic()
        self._notify(self._status(sitting.done, sitting.total, sitting.running))
        self.on_progress(self.progress())
        while (sitting.queue and not sitting.stopping) or sitting.running:
            self._start_ready(sitting, endpoint)  # a stop starts no more runs
            if should_stop() and not sitting.stopping:
                sitting.stop()
            for job in list(sitting.running):
                try:
                    code = job.process.wait(timeout=0.5 / max(1, len(sitting.running)))
                except subprocess.TimeoutExpired:
                    continue
                sitting.running.remove(job)
                self._ended(sitting, job, code)
            if time.monotonic() - last_status > status_every_s:
                self._notify(self._status(sitting.done, sitting.total, sitting.running))
                last_status = time.monotonic()
        self._notify(self._status(sitting.done, sitting.total, sitting.running))
        if sitting.write_error is not None:
            raise sitting.write_error
        if sitting.stopping:
            return 130
        return 1 if sitting.failed else 0

    def _record_unrecorded(self, sitting: _Sitting) -> None:
        """Runs finished before a kill, but not yet recorded: record them now."""
        for case, seed in list(sitting.queue):
            run_dir = self.run_dir(case, seed)
            if runfolder.finished(run_dir):
                self.record(case, seed, run_dir)
                sitting.queue.remove((case, seed))
                sitting.done += 1

    def _start_ready(self, sitting: _Sitting, endpoint: str) -> None:
        """Start pending runs while there is room, each once its donor (if any) allows."""
        while sitting.queue and len(sitting.running) < self.campaign.spec.parallel \
                and not sitting.stopping:
            ready = self._next_ready(sitting.queue, sitting.running)
            if ready is None:  # each pending run waits for a donor still running
                if not sitting.waiting_said:
                    self._notify(f"{len(sitting.queue)} run(s) wait for the first stage of a "
                                 f"run still going: {len(sitting.running)} of "
                                 f"{self.campaign.spec.parallel} at once until it ends")
                    sitting.waiting_said = True
                return
            sitting.waiting_said = False
            (case, seed), donor_run = ready
            try:
                started = self._start(case, seed, endpoint,
                                      self.campaign.runs_dir / runfolder.LOGS, donor_run)
            except FileWriteError as exc:
                sitting.stop(exc)
                return
            sitting.queue.remove((case, seed))
            sitting.running.append(started)
            self._notify(f"started {case.name}/seed-{seed}" + (
                "" if donor_run is None else
                f" from {donor_run.parent.name}/{donor_run.name} at the end of its "
                f"first stage"))

    def _ended(self, sitting: _Sitting, job: _Running, code: int) -> None:
        """A run's master exited: record it, or say why not."""
        name = f"{job.case.name}/seed-{job.seed}"
        if code == EXIT_WRITE_FAILED and sitting.write_error is None:
            sitting.stop(self._write_failure(job, name))
            return
        if code == 0 and runfolder.finished(job.run_dir):
            try:
                record = self.record(job.case, job.seed, job.run_dir)
            except FileWriteError as exc:  # recorded the next time, as a kill's
                sitting.stop(sitting.write_error or exc)
                return
            took = time.monotonic() - job.started
            self._durations.append(took)
            sitting.done += 1
            best = record.get("best") or {}
            gait = ((best.get("gait") or {}).get("gait")
                    or (best.get("facts") or {}).get("gait", "-"))
            success = record["success_generation"]
            self._notify(f"finished {name} in {_duration(took)}: best "
                         f"{best.get('fitness', 0.0):.1f} ({gait}), "
                         + ("no success" if success is None
                            else f"success at generation {success}"))
            self.on_progress(self.progress())
        elif sitting.stopping:
            self._notify(f"stopped {name} (it resumes next time)")
        else:
            sitting.failed.append(name)
            self._notify(f"run {name} failed (exit {code}); see "
                         f"{self.campaign.runs_dir / runfolder.LOGS}; it resumes next time")


@dataclasses.dataclass
class _Sitting:
    """One ``CampaignRunner.run``: its runs to start, running and failed, and whether it
    is stopping (and why)."""

    queue: list[tuple[Case, int]]
    total: int
    done: int = 0
    running: list[_Running] = dataclasses.field(default_factory=list)
    failed: list[str] = dataclasses.field(default_factory=list)
    stopping: bool = False
    waiting_said: bool = False
    write_error: FileWriteError | None = None

    def stop(self, write_error: FileWriteError | None = None) -> None:
        """Start no more runs and ask the running ones to finish their generation."""
        self.stopping = True
        if write_error is not None:
            self.write_error = write_error
        for job in self.running:
            with contextlib.suppress(ProcessLookupError):
                job.process.send_signal(signal.SIGINT)


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    hours, rest = divmod(seconds, 3600)
    return f"{hours}h{rest // 60:02d}m" if hours else f"{rest // 60}m{rest % 60:02d}s"
