"""Lilibot's claims (seed 004): a trot emerges from decoupled CPGs through GRF feedback, in every leg orientation."""

from __future__ import annotations

from typing import Any

from bioloco_gym.analysis.gait import GaitReport
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.runs import preset_run

ENV_ID = "BioLoco/Lilibot-v0"
#: Issue 2's analysis window: the gait over the last 5 s of a 20 s run.
GAIT_WINDOW_S = 5.0


def lilibot_run(seconds: float = 20.0, seed: int = 0, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """A run under the paper's preset (``kwargs``: ``gym.make``) and its gait over the last :data:`GAIT_WINDOW_S`."""
    run = preset_run(ENV_ID, seconds, seed, **kwargs)
    return run, run.gait(window_s=GAIT_WINDOW_S)
