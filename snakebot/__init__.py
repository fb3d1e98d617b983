"""snakebot: distributed genetic programming of Snakebot locomotion.

The command line is ``snakebot`` (:mod:`snakebot.cli`); ``import snakebot`` gives the Python
API of :mod:`snakebot.api` (docs/api.md), loaded on first use so that the command line
starts without MuJoCo where it does not need it::

    import snakebot
    result = snakebot.evaluate("examples/sidewinder.xml", env="terrain")
"""

from __future__ import annotations

from typing import Any

_API = ("Config", "EvalResult", "Gait", "RunData", "campaign_records", "config", "evaluate",
        "evolve", "gait", "joint_angles", "load_run", "render", "resume", "run_records",
        "write_joint_angles")
__all__ = list(_API)


def __getattr__(name: str) -> Any:
    if name in _API:
        from snakebot import api
        return getattr(api, name)
    raise AttributeError(f"module 'snakebot' has no attribute {name!r}")
