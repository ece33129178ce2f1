"""Headless video of an env under a policy (``bioloco render``)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym


def render_video(
    env_id: str, out: str | Path, *, seconds: float = 10.0, seed: int = 0, fps: int = 20, **env_kwargs: Any
) -> Path:
    """Write an MP4 of the hand-tuned policy on ``env_id`` (or zero actions for a body env).

    ``MUJOCO_GL`` defaults to ``osmesa`` when unset, so it runs without a display.
    """
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])
    import imageio.v2 as imageio

    from bioloco_gym.envs.base import body_of
    from bioloco_gym.policies import default_policy

    env = gym.make(env_id, render_mode="rgb_array", **env_kwargs)
    policy = default_policy(env)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    obs, _ = env.reset(seed=seed)
    every = max(1, int(round(1.0 / (fps * body_of(env).dt))))
    try:
        with imageio.get_writer(out, fps=fps, macro_block_size=1) as writer:
            for i in range(int(round(seconds / body_of(env).dt))):
                obs, _, terminated, truncated, _ = env.step(policy.predict(obs)[0])
                if i % every == 0:
                    writer.append_data(env.render())  # type: ignore[attr-defined]
                if terminated or truncated:
                    break
    finally:
        env.close()
    return out
