"""What a run evolves, the ``[problem]`` section: the name of one registered problem
(``snakebot.problems``) and, for a user's robot, its model file."""

from __future__ import annotations

import dataclasses

from snakebot.common.settings import require


@dataclasses.dataclass(frozen=True)
class ProblemConfig:
    """What a run evolves.

    Attributes:
        name: A registered problem (``snakebot``, ``hexapod``, ``mjcf``: a user's MuJoCo
            robot; ``snakebot.problems.PROBLEMS``).
        model: For ``mjcf``, the robot's MJCF file; its text is read into
            ``mjcf.model_xml`` when the config is loaded (where that holds none yet), so
            that the run's own config holds the model.
    """

    name: str = "snakebot"
    model: str = ""

    def __post_init__(self) -> None:
        from snakebot.problems import PROBLEMS  # the registry imports this module's users

        require(self.name in PROBLEMS,
                f"problem.name must be one of {', '.join(PROBLEMS)}")
