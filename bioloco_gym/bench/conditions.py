"""The conditions each controller env declares for the gait-emergence benchmark, with the paper's values."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from bioloco_gym.envs.lilibot_model import LEG_CONFIGS


@dataclass(frozen=True)
class Condition:
    """One benchmark condition of an env.

    Attributes:
        name: Short label used in file names and tables.
        kwargs: ``gym.make`` keyword arguments.
        paper: The paper's values for this condition (keys: ``label``, ``period``, ``converged_at``,
            ``specific_resistance``, ...), with ``source``.
    """

    name: str
    kwargs: dict[str, Any]
    paper: dict[str, Any] = field(default_factory=dict)


#: Lilibot (seed 004): specific resistance over 1 m per orientation (section 3.1), trot within 8 s (Fig. 9).
_LILIBOT_EPSILON = {"all_elbow": 3.57, "all_knee": 3.32, "outward": 5.16, "inward": 3.82}

CONDITIONS: dict[str, list[Condition]] = {
    "BioLoco/Lilibot-v0": [
        Condition(
            name=f"{config}/feedback_{'on' if fb else 'off'}",
            kwargs={"leg_config": config, "feedback": fb},
            paper=(
                {
                    "label": "trot",
                    "converged_at": 8.0,
                    "specific_resistance": _LILIBOT_EPSILON[config],
                    "source": "seed 004 section 3.1, Fig. 9",
                }
                if fb
                else {}
            ),
        )
        for config in LEG_CONFIGS
        for fb in (True, False)
    ],
}


def conditions_for(env_id: str) -> list[Condition]:
    """The declared conditions of an env id.

    Raises:
        ValueError: for an env without declared conditions, listing those that have some.
    """
    if env_id not in CONDITIONS:
        raise ValueError(f"no benchmark conditions for {env_id!r}; choose from {sorted(CONDITIONS)}")
    return CONDITIONS[env_id]
