"""Shared test helpers: rollouts of the Lilibot controller env and the paper's trot criterion."""

from __future__ import annotations

from functools import lru_cache

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.analysis.gait import GaitReport, circular_distance, gait_report
from bioloco_gym.bench.rollout import Rollout, rollout


@lru_cache(maxsize=64)
def lilibot_run(seconds: float = 20.0, seed: int = 0, **kwargs) -> tuple[Rollout, GaitReport]:
    env = gym.make("BioLoco/Lilibot-v0", **kwargs)
    try:
        run = rollout(env, bioloco_gym.hand_tuned(env), seconds, seed=seed)
    finally:
        env.close()
    return run, gait_report(run.contacts, run.sample_dt, window_s=5.0)


def is_trot(report: GaitReport, tol: float = 0.12) -> bool:
    """The issue's criterion: diagonals within tol cycles, lateral pairs 0.5 +- tol (legs LF, RF, LH, RH)."""
    lf, rf, lh, rh = report.relative_phase
    if np.isnan([lf, rf, lh, rh]).any():
        return False
    diagonal = max(circular_distance(lf, rh), circular_distance(rf, lh))
    lateral = max(abs(circular_distance(lf, lh) - 0.5), abs(circular_distance(rf, rh) - 0.5))
    return bool(diagonal <= tol and lateral <= tol)
