"""Choose and set up the evaluator a config asks for, for the length of a ``with`` block."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from snakebot.common.config import Config, ConfigError
from snakebot.common.result import EvalResult
from snakebot.common.settings import Settings
from snakebot.common.transport import client_config, open_session
from snakebot.master.cluster import LocalCluster
from snakebot.master.dispatch import RetryPolicy, ZenohEvaluator
from snakebot.master.evaluators import Evaluator, InProcessEvaluator, LocalPoolEvaluator
from snakebot.master.verification import VerifyPolicy
from snakebot.master.verifying import Attributing, VerifyingEvaluator
from snakebot.problems import Problem, problem_of

WORKER_START_PATIENCE_S = 120.0


def _stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


@contextlib.contextmanager
def open_evaluator(config: Config, log_dir: Path | None = None, name: str = "",
                   notify: Callable[[str], None] = _stderr) -> Iterator[Evaluator]:
    """The evaluator of a config, started and, at the end of the block, shut down.

    - ``transport.connect`` set: a Zenoh evaluator on that router (workers are elsewhere);
    - ``run.workers = 0``: in the master's own process;
    - ``run.evaluator = "pool"``: a local process pool;
    - otherwise the embedded default: a local router and ``run.workers`` worker processes.

    Args:
        config: The resolved configuration.
        log_dir: Where embedded children write their output.
        name: This master's name in query tags.
        notify: Receives notable events as text.

    Every evaluator comes wrapped in a :class:`VerifyingEvaluator`: the checks of
    ``transport.verify_*`` and the referee (``transport.referee``) are the same whatever
    evaluates.

    Yields:
        The evaluator.

    Raises:
        TransportError: When no router can be reached.
    """
    run, transport = config.run, config.transport
    if run.engine == "warp" and not transport.connect and (run.workers == 0
                                                           or run.evaluator == "pool"):
        raise ConfigError("run.engine = \"warp\" evaluates on Zenoh workers: give "
                          "run.workers >= 1 with run.evaluator = \"zenoh\", or "
                          "transport.connect")
    problem = problem_of(config)
    settings = problem.settings(config)
    policy = VerifyPolicy(transport.verify_fraction, transport.verify_best,
                          transport.verify_tolerance)
    with contextlib.ExitStack() as stack:
        inner: Attributing
        if not transport.connect and run.workers == 0:
            inner = stack.enter_context(InProcessEvaluator(
                problem, settings, config.genotype, run.eval_wall_limit_s))
        elif not transport.connect and run.evaluator == "pool":
            inner = stack.enter_context(LocalPoolEvaluator(
                problem, settings, run.workers, config.genotype, run.eval_wall_limit_s,
                run.eval_retries))
        else:
            inner = stack.enter_context(_zenoh_evaluator(config, problem, settings, log_dir,
                                                         name, notify))
        referee = None
        if transport.referee:  # the master's own trial: the one evaluation the run trusts
            own = stack.enter_context(InProcessEvaluator(problem, settings, config.genotype))

            def referee(document: str, chosen: Any) -> EvalResult:
                return own.evaluate([document], chosen)[0]
        yield VerifyingEvaluator(inner, settings, policy, referee, notify)


@contextlib.contextmanager
def _zenoh_evaluator(config: Config, problem: Problem, settings: Settings,
                     log_dir: Path | None, name: str,
                     notify: Callable[[str], None]) -> Iterator[ZenohEvaluator]:
    """A Zenoh evaluator on the config's router, or on an embedded router and
    ``run.workers`` local workers it starts."""
    run, transport = config.run, config.transport
    with contextlib.ExitStack() as stack:
        endpoints = list(transport.connect)
        if not endpoints:
            cluster = stack.enter_context(LocalCluster(
                run.workers, run.eval_wall_limit_s, log_dir, prefix=transport.key_prefix,
                warp=config.worker if run.engine == "warp" else None))
            endpoints = [cluster.endpoint]
        session = stack.enter_context(open_session(client_config(transport, endpoints),
                                                   f"master {name}".strip(),
                                                   transport.connect_patience_s))
        evaluator = stack.enter_context(ZenohEvaluator(
            session, problem, settings, RetryPolicy(transport.query_timeout_s,
                                                    run.eval_retries),
            transport.key_prefix, name=name, notify=notify,
            no_worker_timeout_s=run.no_worker_timeout_s, accept_warp=run.engine == "warp"))
        if not transport.connect and not evaluator.wait_for_workers(
                run.workers, WORKER_START_PATIENCE_S):
            notify(f"only {len(evaluator.live_workers)} of {run.workers} local workers "
                   f"started; going on with those")
        yield evaluator
