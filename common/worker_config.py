"""A worker's engine, the ``[worker]`` section (docs/simulation.md, "Two engines").

``engine = "mujoco"`` (the default) simulates one trial at a time on the CPU, bit for bit
the same on every machine with the same MuJoCo and numpy. ``engine = "warp"`` simulates a
whole batch of sensorless Snakebot programs at once on MuJoCo Warp (an accelerator, or
Warp's CPU device): close to the CPU engine's trials, not equal, so a master takes such a
worker only in a run with ``run.engine = "warp"``, and referees its new bests on the CPU.
"""

from __future__ import annotations

import dataclasses

from snakebot.common.settings import require

ENGINES = ("mujoco", "warp")
MAX_WORLDS = 8192  # the most programs one batch (one query) holds


@dataclasses.dataclass(frozen=True)
class WorkerConfig:
    """What a worker simulates with.

    Attributes:
        engine: ``mujoco`` (one trial at a time, on the CPU) or ``warp`` (a batch as one
            MuJoCo Warp simulation; needs the ``warp`` install extra).
        worlds: A warp worker's capacity: the most programs it takes in one batch, which
            it advertises to masters (they size its batches from it).
        device: The Warp device (``cpu``, ``cuda:0``...; ``""``: Warp's default, the first
            GPU where there is one).
    """

    engine: str = "mujoco"
    worlds: int = 1024
    device: str = ""

    def __post_init__(self) -> None:
        require(self.engine in ENGINES, f"worker.engine must be one of {', '.join(ENGINES)}")
        require(1 <= self.worlds <= MAX_WORLDS, f"worker.worlds must be in 1..{MAX_WORLDS}")
        require(len(self.device) <= 32 and all(c.isalnum() or c in ":_-" for c in self.device),
                "worker.device must be a Warp device name such as cpu or cuda:0")
