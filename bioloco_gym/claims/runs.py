"""Rollouts of a controller env under its preset, the runs every claim is measured on."""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.bench.rollout import Rollout, rollout

#: Parameter values that replace the preset's, as (name, value) pairs.
Overrides = tuple[tuple[str, float], ...]


def preset_run(
    env_id: str,
    seconds: float,
    seed: int = 0,
    values: Overrides = (),
    record: tuple[str, ...] = (),
    **kwargs: Any,
) -> Rollout:
    """A rollout of ``env_id`` under its preset (:func:`bioloco_gym.hand_tuned`), some parameter ``values`` replaced.

    ``record`` names extra ``info`` series, ``kwargs`` go to ``gym.make``.

    Cached (up to 128 runs) where every argument is hashable (a schedule given as a list is run afresh each time):
    envs are deterministic given the seed, so a claim and its mechanism-off control, or a test and the report that
    prints its number, share one simulation. The returned rollout is shared between callers: read it, do not change
    it. :func:`clear_cache` frees the cache.
    """
    values, record = tuple(values), tuple(record)
    try:
        hash((env_id, seconds, seed, values, record, tuple(kwargs.items())))
    except TypeError:
        return _run(env_id, seconds, seed, values, record, **kwargs)
    return _cached_run(env_id, seconds, seed, values, record, **kwargs)


def clear_cache() -> None:
    """Drop the cached runs of :func:`preset_run`."""
    _cached_run.cache_clear()


def _run(env_id: str, seconds: float, seed: int, values: Overrides, record: tuple[str, ...], **kwargs: Any) -> Rollout:
    env = gym.make(env_id, max_episode_steps=10**6, **kwargs)
    try:
        return rollout(env, bioloco_gym.hand_tuned(env, dict(values)), seconds, seed=seed, record=record)
    finally:
        env.close()


_cached_run = lru_cache(maxsize=128)(_run)


def furthest_x(run: Rollout) -> float:
    """The torso's furthest position along a course (m; needs ``record=("torso_x",)``)."""
    return float(np.max(run.infos["torso_x"]))


def crossed(run: Rollout, x: float) -> bool:
    """Whether the torso got past ``x`` without a fall (needs ``record=("torso_x",)``)."""
    return not run.fallen and furthest_x(run) > x


def time_at_x(run: Rollout, x: float) -> float:
    """When the torso first got past ``x`` (s; NaN if it never did; needs ``record=("torso_x",)``)."""
    past = np.flatnonzero(run.infos["torso_x"] > x)
    return float((past[0] + 1) * run.step_dt) if len(past) else float("nan")


def final_speed(run: Rollout, window_s: float) -> float:
    """Mean forward speed over the last ``window_s`` seconds of a run, m/s."""
    steps = int(round(window_s / run.step_dt))
    return float(np.mean(run.x_velocity[-steps:]))
