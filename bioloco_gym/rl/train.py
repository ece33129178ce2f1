"""``bioloco train``: SB3 on a bioloco env with the zoo hyperparameters of ``agents/``.

Writes into ``out``: ``model.zip``, ``config.yaml`` (the resolved configuration), ``vecnormalize.pkl`` (when the
configuration normalises), ``tb/`` (TensorBoard: SB3's scalars and the ``gait/*`` scalars of
:class:`~bioloco_gym.rl.callbacks.GaitEvalCallback`), and ``gait_history.json``.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import gymnasium as gym

from bioloco_gym.rl.callbacks import GaitEvalCallback
from bioloco_gym.rl.config import VEC_ENVS, RunConfig, load_config
from bioloco_gym.validation import require_choice


def make_vec(config: RunConfig, seed: int, vec_env: str = "dummy") -> Any:
    """The training envs: stepped in turn in this process (``dummy``), or each in its own process (``subproc``).

    The env step is Python-bound (README, Benchmarks), so on a machine with cores to spare ``subproc`` multiplies the
    sampling rate; on two cores the process pool does not pay. Both give the same rollouts for one seed.

    Raises:
        ValueError: on an unknown ``vec_env``.
    """
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    require_choice("vec_env", vec_env, VEC_ENVS)

    def make() -> gym.Env[Any, Any]:
        import bioloco_gym  # noqa: F401  (registers the ids, also in a worker process)

        return gym.make(config.env_id, max_episode_steps=config.max_episode_steps, **config.env_kwargs)

    vec_env_cls = SubprocVecEnv if vec_env == "subproc" else DummyVecEnv
    return make_vec_env(make, n_envs=config.n_envs, seed=seed, vec_env_cls=vec_env_cls)


def train(
    algo: str,
    env_id: str,
    out: str | Path,
    *,
    timesteps: int | None = None,
    seed: int = 0,
    n_envs: int | None = None,
    vec_env: str = "dummy",
    eval_freq: int = 10_000,
    eval_episodes: int = 2,
    eval_seconds: float = 20.0,
    progress_bar: bool = True,
    conf_dir: str | Path | None = None,
) -> dict[str, Any]:
    """Train and save; returns the final gait evaluation summary.

    Raises:
        ValueError: on an unknown algorithm or env id (from :func:`load_config`), or ``vec_env`` (:func:`make_vec`).
    """
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.vec_env import VecNormalize

    require_choice("vec_env", vec_env, VEC_ENVS)
    config = load_config(algo, env_id, conf_dir)
    if n_envs is not None:
        config = replace(config, n_envs=n_envs)
    if timesteps is not None:
        config = replace(config, n_timesteps=timesteps)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "config.yaml").write_text(config.to_yaml() + f"seed: {seed}\n")

    venv = make_vec(config, seed, vec_env)
    if config.normalize:
        venv = VecNormalize(venv, gamma=config.algo_kwargs.get("gamma", 0.99))
    cls = {"ppo": PPO, "sac": SAC}[algo]
    model = cls(
        config.policy, venv, seed=seed, device="cpu", tensorboard_log=str(out / "tb"), verbose=0, **config.algo_kwargs
    )
    callback = GaitEvalCallback(
        env_id, config.env_kwargs, eval_freq=eval_freq, seconds=eval_seconds, episodes=eval_episodes
    )
    model.learn(config.n_timesteps, callback=callback, progress_bar=progress_bar, tb_log_name=algo)
    callback.evaluate_now()
    model.save(out / "model.zip")
    if config.normalize:
        venv.save(str(out / "vecnormalize.pkl"))
    (out / "gait_history.json").write_text(json.dumps(callback.history, indent=1))
    venv.close()
    return callback.history[-1]
