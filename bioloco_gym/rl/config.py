"""Hyperparameters (RL Baselines3 Zoo format, ``agents/<algo>.yml``) and env configuration (``agents/envs.yml``)."""

from __future__ import annotations

import ast
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from bioloco_gym.assets import agents_dir
from bioloco_gym.validation import require_choice

ALGOS = ("ppo", "sac")
#: Zoo keys that configure the run rather than the algorithm's constructor.
RUN_KEYS = ("n_envs", "n_timesteps", "policy", "normalize")
#: Vectorisation of the training envs, named as RL Zoo's ``--vec-env``: one process (``dummy``) or one per env.
VEC_ENVS = ("dummy", "subproc")


@dataclass(frozen=True)
class RunConfig:
    """A resolved training configuration.

    Attributes:
        algo: ``ppo`` or ``sac``.
        env_id: Env id.
        policy: SB3 policy name.
        n_envs: Parallel envs (sync vectorisation).
        n_timesteps: Default training budget.
        normalize: Whether observations and rewards go through ``VecNormalize``.
        algo_kwargs: Constructor arguments of the SB3 algorithm.
        env_kwargs: ``gym.make`` keyword arguments.
        max_episode_steps: Episode length for training.
    """

    algo: str
    env_id: str
    policy: str
    n_envs: int
    n_timesteps: int
    normalize: bool
    algo_kwargs: dict[str, Any] = field(default_factory=dict)
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    max_episode_steps: int | None = None

    def to_yaml(self) -> str:
        """The configuration as YAML (written next to every trained model)."""
        return yaml.safe_dump(self.__dict__, sort_keys=True)


def _policy_kwargs(text: str) -> dict[str, Any]:
    """Parse the zoo's ``"dict(net_arch=[64, 64], ...)"`` string without eval."""
    call = ast.parse(text, mode="eval").body
    if not (isinstance(call, ast.Call) and isinstance(call.func, ast.Name) and call.func.id == "dict"):
        raise ValueError(f"policy_kwargs must be a dict(...) expression, got {text!r}")
    return {kw.arg: ast.literal_eval(kw.value) for kw in call.keywords if kw.arg}


def load_config(algo: str, env_id: str, conf_dir: str | Path | None = None) -> RunConfig:
    """Resolve the hyperparameters of ``algo`` for ``env_id`` and its env configuration.

    Raises:
        ValueError: on an unknown algorithm or an env id without an entry (the message lists the choices).
    """
    require_choice("algo", algo, ALGOS)
    folder = Path(conf_dir) if conf_dir else agents_dir()
    hyper = yaml.safe_load((folder / f"{algo}.yml").read_text())
    if env_id not in hyper:
        raise ValueError(f"no {algo} hyperparameters for {env_id!r}; entries exist for {sorted(hyper)}")
    params = dict(hyper[env_id])
    envs = yaml.safe_load((folder / "envs.yml").read_text()) or {}
    env_conf = envs.get(env_id, {})
    algo_kwargs = {k: v for k, v in params.items() if k not in RUN_KEYS}
    if "policy_kwargs" in algo_kwargs:
        algo_kwargs["policy_kwargs"] = _policy_kwargs(algo_kwargs["policy_kwargs"])
    return RunConfig(
        algo=algo,
        env_id=env_id,
        policy=params.get("policy", "MlpPolicy"),
        n_envs=int(params.get("n_envs", 1)),
        n_timesteps=int(params.get("n_timesteps", 100_000)),
        normalize=bool(params.get("normalize", False)),
        algo_kwargs=algo_kwargs,
        env_kwargs=dict(env_conf.get("env_kwargs", {})),
        max_episode_steps=env_conf.get("max_episode_steps"),
    )
