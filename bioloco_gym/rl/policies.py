"""Trained SB3 models as policies for the shared evaluation code (same ``predict`` as the hand-tuned ones)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.assets import agents_dir


class TrainedPolicy:
    """An SB3 model with its (frozen) ``VecNormalize`` observation statistics.

    Args:
        model: The loaded SB3 model.
        obs_mean: Observation mean of VecNormalize (None: no normalisation).
        obs_var: Observation variance.
        clip_obs: VecNormalize's clip.
        epsilon: VecNormalize's epsilon.
    """

    def __init__(
        self,
        model: Any,
        obs_mean: np.ndarray | None = None,
        obs_var: np.ndarray | None = None,
        clip_obs: float = 10.0,
        epsilon: float = 1e-8,
    ) -> None:
        self.model = model
        self.obs_mean = obs_mean
        self.obs_var = obs_var
        self.clip_obs = clip_obs
        self.epsilon = epsilon

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """Observation as the policy saw it in training."""
        if self.obs_mean is None or self.obs_var is None:
            return obs
        return np.clip((obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon), -self.clip_obs, self.clip_obs)

    def predict(
        self, observation: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True
    ) -> tuple[np.ndarray, Any]:
        """SB3-compatible predict on raw env observations."""
        return self.model.predict(self.normalize(observation), state, episode_start, deterministic)


def resolve_model_dir(spec: str) -> Path:
    """A run folder from a path, or the name of a reference agent shipped in ``agents/``.

    Raises:
        ValueError: if neither exists; the message lists the shipped agents.
    """
    path = Path(spec)
    if path.is_file() and path.suffix == ".zip":
        return path.parent
    if (path / "model.zip").is_file():
        return path
    shipped = agents_dir() / spec
    if (shipped / "model.zip").is_file():
        return shipped
    names = sorted(p.name for p in agents_dir().iterdir() if (p / "model.zip").is_file())
    raise ValueError(f"no model at {spec!r}; give a run folder or one of the shipped agents {names}")


def load_trained(spec: str) -> TrainedPolicy:
    """Load a model saved by ``bioloco train`` (``model.zip``, ``config.yaml``, ``vecnormalize.pkl``)."""
    import pickle

    import yaml
    from stable_baselines3 import PPO, SAC

    folder = resolve_model_dir(spec)
    config = yaml.safe_load((folder / "config.yaml").read_text())
    model = (PPO if config["algo"] == "ppo" else SAC).load(folder / "model.zip", device="cpu")
    stats = folder / "vecnormalize.pkl"
    if stats.is_file():
        with stats.open("rb") as f:
            vecnorm = pickle.load(f)
        return TrainedPolicy(model, vecnorm.obs_rms.mean, vecnorm.obs_rms.var, vecnorm.clip_obs, vecnorm.epsilon)
    return TrainedPolicy(model)


#: The spec of the paper's preset; ``"hand-tuned:name=value,..."`` replaces some of its values.
HAND_TUNED = "hand-tuned"


def preset_overrides(spec: str) -> dict[str, float] | None:
    """The overrides of a hand-tuned spec (``{}`` for the plain preset), or None if ``spec`` names a trained model.

    ``"hand-tuned:motor_gain=2.1,aea_threshold=90"`` gives ``{"motor_gain": 2.1, "aea_threshold": 90.0}``.

    Raises:
        ValueError: for a malformed override list (the message shows the form it takes).
    """
    name, _, overrides = spec.partition(":")
    if name != HAND_TUNED:
        return None
    values: dict[str, float] = {}
    for item in filter(None, (part.strip() for part in overrides.split(","))):
        key, _, value = item.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = None
        if not key.strip() or number is None:
            raise ValueError(f"{spec!r}: overrides take the form 'hand-tuned:name=value,name=value'")
        values[key.strip()] = number
    return values


def policy_for(env: gym.Env[Any, Any], spec: str) -> Any:
    """The policy a spec names: the paper's preset, the preset with some values replaced, or a trained model.

    ``"hand-tuned"``, ``"hand-tuned:name=value,..."`` (:func:`preset_overrides`), or a trained model's run folder or
    shipped name.
    """
    overrides = preset_overrides(spec)
    if overrides is not None:
        from bioloco_gym.policies import hand_tuned

        return hand_tuned(env, overrides)
    policy = load_trained(spec)
    expected = policy.model.observation_space.shape
    if expected != env.observation_space.shape:
        trained_on = load_config_env(spec)
        raise ValueError(
            f"model {spec!r} was trained on {trained_on} (observations {expected}); this env gives "
            f"{env.observation_space.shape}"
        )
    return policy


def load_config_env(spec: str) -> str:
    """The env id a saved model was trained on (from its ``config.yaml``)."""
    import yaml

    return str(yaml.safe_load((resolve_model_dir(spec) / "config.yaml").read_text())["env_id"])
