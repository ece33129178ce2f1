"""Gait metrics from :mod:`bioloco_gym.analysis` logged to TensorBoard beside SB3's own scalars."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from bioloco_gym.envs.base import body_of
from bioloco_gym.rl.evaluation import evaluate_policy, summarise
from bioloco_gym.rl.policies import TrainedPolicy

#: Gait labels as numbers, so TensorBoard can plot them (the text label is logged too).
LABEL_CODES = {
    "irregular": 0,
    "pronk": 1,
    "pace": 2,
    "trot": 3,
    "bound": 4,
    "walk": 5,
    "alternating": 6,
    "hopping": 7,
    "no_stepping": 8,
}


class GaitEvalCallback(BaseCallback):
    """Every ``eval_freq`` env steps, evaluate the current policy and log ``gait/*`` scalars.

    Logged: ``gait/speed``, ``gait/cost_of_transport``, ``gait/period``, ``gait/fall_rate``, ``gait/label_code``
    (see :data:`LABEL_CODES`), ``gait/label`` (text), ``gait/phase_<leg>`` (relative phase to the first leg).
    """

    def __init__(
        self, env_id: str, env_kwargs: dict[str, Any], *, eval_freq: int, seconds: float = 20.0, episodes: int = 2
    ) -> None:
        super().__init__()
        self.env_id = env_id
        self.env_kwargs = env_kwargs
        self.eval_freq = eval_freq
        self.seconds = seconds
        self.episodes = episodes
        self._next = eval_freq
        self.history: list[dict[str, Any]] = []
        probe = gym.make(env_id, **env_kwargs)
        self.leg_names = body_of(probe).leg_names
        probe.close()

    def _policy(self) -> TrainedPolicy:
        norm = self.model.get_vec_normalize_env()
        if norm is None:
            return TrainedPolicy(self.model)
        rms: Any = norm.obs_rms  # a RunningMeanStd for Box observations
        return TrainedPolicy(self.model, rms.mean.copy(), rms.var.copy(), norm.clip_obs, norm.epsilon)

    def evaluate_now(self) -> dict[str, Any]:
        """Evaluate and log at the current step."""
        metrics = evaluate_policy(
            self.env_id,
            self._policy(),
            seeds=range(1000, 1000 + self.episodes),
            seconds=self.seconds,
            **self.env_kwargs,
        )
        summary = summarise(metrics)
        for key in ("speed", "cost_of_transport", "period", "fall_rate"):
            value = summary[key]
            self.logger.record(f"gait/{key}", float(value) if np.isfinite(value) else float("nan"))
        self.logger.record("gait/label_code", LABEL_CODES.get(summary["label"], 0))
        self.logger.record("gait/label", summary["label"], exclude=("stdout", "csv", "json", "log"))
        for leg in range(1, len(self.leg_names)):
            phases = [m.relative_phase[leg] for m in metrics if np.isfinite(m.relative_phase[leg])]
            self.logger.record(f"gait/phase_{self.leg_names[leg]}", float(np.mean(phases)) if phases else float("nan"))
        self.logger.dump(self.num_timesteps)
        summary["timesteps"] = self.num_timesteps
        self.history.append(summary)
        return summary

    def _on_step(self) -> bool:
        if self.num_timesteps >= self._next:
            self._next += self.eval_freq
            self.evaluate_now()
        return True
