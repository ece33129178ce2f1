"""Shared test helpers: rollouts of the controller envs under their presets, and the paper's trot criterion."""

from __future__ import annotations

from functools import lru_cache

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.analysis.gait import GaitReport, circular_distance
from bioloco_gym.bench.rollout import Rollout, rollout


@lru_cache(maxsize=64)
def lilibot_run(seconds: float = 20.0, seed: int = 0, **kwargs) -> tuple[Rollout, GaitReport]:
    env = gym.make("BioLoco/Lilibot-v0", **kwargs)
    try:
        run = rollout(env, bioloco_gym.hand_tuned(env), seconds, seed=seed)
    finally:
        env.close()
    return run, run.gait(window_s=5.0)


def is_trot(report: GaitReport, tol: float = 0.12) -> bool:
    """The issue's criterion: diagonals within tol cycles, lateral pairs 0.5 +- tol (legs LF, RF, LH, RH)."""
    lf, rf, lh, rh = report.relative_phase
    if np.isnan([lf, rf, lh, rh]).any():
        return False
    diagonal = max(circular_distance(lf, rh), circular_distance(rf, lh))
    lateral = max(abs(circular_distance(lf, lh) - 0.5), abs(circular_distance(rf, rh) - 0.5))
    return bool(diagonal <= tol and lateral <= tol)


@lru_cache(maxsize=32)
def dacbot_run(seconds: float = 60.0, values: tuple[tuple[str, float], ...] = (), **kwargs) -> Rollout:
    """A ``BioLoco/DACBOT-v0`` rollout under its preset, with some parameter ``values`` replaced."""
    env = gym.make("BioLoco/DACBOT-v0", max_episode_steps=10**6, **kwargs)
    try:
        policy = bioloco_gym.hand_tuned(env)
        if values:
            physical = {**policy.preset.values, **dict(values)}
            policy.action = env.get_wrapper_attr("params").to_action(physical).astype(np.float32)
        return rollout(env, policy, seconds, seed=0, record=("driving", "foot_slip", "foot_contact"))
    finally:
        env.close()
