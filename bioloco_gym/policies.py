"""Hand-tuned policies: the paper's parameter values behind SB3's ``predict`` interface."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.presets import Preset, preset_for, preset_named


class HandTunedPolicy:
    """Applies a preset's parameter values at every step, through the same API as an SB3 model.

    Args:
        action: The normalised action that encodes the preset.
        preset: The preset it encodes.
        overrides: Physical values that replace the preset's for some parameters (empty: the preset as published).
    """

    def __init__(self, action: np.ndarray, preset: Preset, overrides: Mapping[str, float] | None = None) -> None:
        self.action = np.asarray(action, dtype=np.float32)
        self.preset = preset
        self.overrides: Mapping[str, float] = MappingProxyType(dict(overrides or {}))

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3-compatible: the preset's action, batched like ``observation``."""
        obs = np.asarray(observation)
        if obs.ndim >= 2:  # a VecEnv batch
            return np.tile(self.action, (obs.shape[0], 1)), state
        return self.action.copy(), state


def hand_tuned(env: gym.Env[Any, Any], overrides: Mapping[str, float] | None = None) -> HandTunedPolicy:
    """The paper's hand-tuned parameters for a controller env, as an SB3-style policy.

    A controller that offers several of the paper's settings names the one its keyword arguments chose in a
    ``preset_name`` attribute (e.g. the pneumatic quadruped's weak or strong network); otherwise the env id's
    default preset applies.

    Args:
        env: A controller env made with ``gym.make``.
        overrides: Physical values (units of ``env.params``) that replace the preset's for some parameters, e.g.
            ``{"motor_gain": 2.1}`` to test a claim in a neighbourhood of the paper's values.

    Raises:
        ValueError: if the env is a body env or has no preset, or an override names an unknown parameter (the
            message lists the env's parameters) or lies outside its range.
    """
    if env.spec is None:
        raise ValueError("hand_tuned needs an env made with gym.make (it looks the preset up by id)")
    try:
        preset = preset_named(env.get_wrapper_attr("preset_name"))
    except AttributeError:
        preset = preset_for(env.spec.id)
    param_map = env.get_wrapper_attr("params")
    values = {**preset.values, **(overrides or {})}
    return HandTunedPolicy(param_map.to_action(values), preset, overrides)


def default_policy(env: gym.Env[Any, Any]) -> HandTunedPolicy:
    """The hand-tuned policy where the env has a preset; otherwise the all-zero (mid-range) action.

    Used by benchmarks and rendering, which must run on body envs too.
    """
    try:
        return hand_tuned(env)
    except ValueError:
        zero = np.zeros(env.action_space.shape or (), dtype=np.float32)
        return HandTunedPolicy(zero, Preset(name="mid_range", env_id=env.spec.id if env.spec else "", values={}))
