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


def trot_onset(run: Rollout, tol: float = 0.12) -> float | None:
    """First stride time after which every stride meets the trot criterion (None if the run never settles)."""
    from bioloco_gym.analysis.gait import debounce, stride_phases, touchdowns

    times, phases = stride_phases(touchdowns(debounce(run.contacts, run.sample_dt)), run.sample_dt)
    ok = [
        not np.isnan(p).any()
        and max(circular_distance(p[0], p[3]), circular_distance(p[1], p[2])) <= tol
        and max(abs(circular_distance(p[0], p[2]) - 0.5), abs(circular_distance(p[1], p[3]) - 0.5)) <= tol
        for p in phases
    ]
    tail = len(ok)
    while tail > 0 and ok[tail - 1]:
        tail -= 1
    return float(times[tail]) if tail < len(ok) else None
