"""Headless video of an env under a policy (``bioloco render``)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym


def render_video(
    env_id: str,
    out: str | Path,
    *,
    policy: str = "hand-tuned",
    seconds: float = 10.0,
    seed: int = 0,
    fps: int = 20,
    **env_kwargs: Any,
) -> Path:
    """Write an MP4 of ``env_id`` under a policy.

    Args:
        env_id: A registered id.
        out: The MP4 to write (its folder is created).
        policy: ``"hand-tuned"`` (the paper's preset; zero actions on a body env, which has none),
            ``"hand-tuned:name=value,..."`` (the preset with some values replaced), a run folder of ``bioloco train``
            or a shipped agent's name (``bioloco_gym.rl.policies.policy_for``).
        seconds: Simulated time.
        seed: Reset seed.
        fps: Frames per simulated second.
        **env_kwargs: Passed to ``gym.make``.

    ``MUJOCO_GL`` defaults to ``osmesa`` when unset, so it runs without a display.

    Raises:
        ValueError: if ``policy`` names no model, or one trained on other observations.
    """
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])
    import imageio.v2 as imageio

    from bioloco_gym.envs.base import body_of
    from bioloco_gym.policies import default_policy
    from bioloco_gym.rl.policies import HAND_TUNED, policy_for

    env = gym.make(env_id, render_mode="rgb_array", **env_kwargs)
    out = Path(out)
    try:
        actor = default_policy(env) if policy == HAND_TUNED else policy_for(env, policy)
        out.parent.mkdir(parents=True, exist_ok=True)
        obs, _ = env.reset(seed=seed)
        every = max(1, int(round(1.0 / (fps * body_of(env).dt))))
        with imageio.get_writer(out, fps=fps, macro_block_size=1) as writer:
            for i in range(int(round(seconds / body_of(env).dt))):
                obs, _, terminated, truncated, _ = env.step(actor.predict(obs)[0])
                if i % every == 0:
                    # ImageIO before 2.39 has no types for its writer; from 2.39 it has them.
                    writer.append_data(env.render())  # type: ignore[attr-defined, unused-ignore]
                if terminated or truncated:
                    break
    finally:
        env.close()
    return out
