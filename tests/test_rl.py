"""RL baselines: smoke tests through subprocess on tiny budgets (as RL Zoo's test_train.py does)."""

import os
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
import yaml

import bioloco_gym  # noqa: F401
from bioloco_gym.assets import agents_dir
from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS
from bioloco_gym.rl.config import load_config
from bioloco_gym.rl.curves import read_scalar
from bioloco_gym.rl.policies import load_trained

ENV = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "osmesa")}


def bioloco(*args):
    return subprocess.run(
        [sys.executable, "-m", "bioloco_gym.cli", *args], check=True, capture_output=True, text=True, env=ENV
    )


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs")
    runs = {}
    for algo in ("ppo", "sac"):
        runs[algo] = out / algo
        bioloco(
            "train",
            "--algo",
            algo,
            "--env",
            "BioLoco/Lilibot-v0",
            "--timesteps",
            "300",
            "--n-envs",
            "1",
            "--eval-freq",
            "200",
            "--eval-episodes",
            "1",
            "--out",
            str(runs[algo]),
            "--no-progress",
        )
    return runs


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_writes_model_config_stats_and_gait_scalars(trained, algo):
    run = trained[algo]
    for name in ("model.zip", "config.yaml", "vecnormalize.pkl", "gait_history.json"):
        assert (run / name).is_file()
    for tag in (
        "gait/speed",
        "gait/cost_of_transport",
        "gait/period",
        "gait/fall_rate",
        "gait/label_code",
        "gait/phase_RF",
        "gait/phase_LH",
        "gait/phase_RH",
    ):
        steps, values = read_scalar(run / "tb", tag)
        assert len(steps) >= 2
    assert yaml.safe_load((run / "config.yaml").read_text())["algo"] == algo


def test_evaluate_runs_for_hand_tuned_and_trained(trained, tmp_path):
    out = bioloco(
        "evaluate",
        "--env",
        "BioLoco/Lilibot-v0",
        "--policy",
        "hand-tuned",
        "--policy",
        str(trained["ppo"]),
        "--seeds",
        "0",
        "--seconds",
        "6",
        "--gait-diagram",
        str(tmp_path),
    ).stdout
    assert "| hand-tuned |" in out and f"| {trained['ppo']} |" in out
    assert len(list(tmp_path.glob("*.png"))) == 2


def test_saved_model_replays_same_actions_for_same_seed(trained):
    def actions():
        policy = load_trained(str(trained["ppo"]))
        env = gym.make("BioLoco/Lilibot-v0")
        obs, _ = env.reset(seed=7)
        acts = []
        for _ in range(20):
            action, _ = policy.predict(obs, deterministic=True)
            obs, *_ = env.step(action)
            acts.append(action)
        return np.array(acts)

    np.testing.assert_array_equal(actions(), actions())


def test_rl_zoo_trains_with_the_shipped_hyperparameters(tmp_path):
    pytest.importorskip("rl_zoo3")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "rl_zoo3.train",
            "--algo",
            "ppo",
            "--env",
            "BioLoco/Lilibot-v0",
            "--gym-packages",
            "bioloco_gym",
            "--conf-file",
            str(agents_dir() / "ppo.yml"),
            "-n",
            "1000",
            "--log-folder",
            str(tmp_path),
            "--eval-freq",
            "-1",
        ],
        check=True,
        capture_output=True,
        env=ENV,
    )
    assert list(tmp_path.rglob("*.zip"))


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_every_registered_env_has_hyperparameters(algo):
    for env_id in [*CONTROLLER_ENVS, *BODY_ENVS]:
        config = load_config(algo, env_id)
        assert config.env_id == env_id and config.n_timesteps > 0


def test_bad_algo_and_env_raise_value_errors():
    with pytest.raises(ValueError, match="ppo"):
        load_config("dqn", "BioLoco/Lilibot-v0")
    with pytest.raises(ValueError, match="Lilibot-v0"):
        load_config("ppo", "BioLoco/Nope-v0")


def test_envs_in_worker_processes_give_the_same_rollouts_as_in_one():
    from dataclasses import replace

    from stable_baselines3.common.vec_env import SubprocVecEnv

    from bioloco_gym.rl.train import make_vec

    config = replace(load_config("ppo", "BioLoco/Lilibot-v0"), n_envs=2)
    one, pool = make_vec(config, seed=3, vec_env="dummy"), make_vec(config, seed=3, vec_env="subproc")
    try:
        assert isinstance(pool, SubprocVecEnv)
        assert np.array_equal(one.reset(), pool.reset())
        actions = np.stack([np.full(one.action_space.shape, 0.5), np.full(one.action_space.shape, -0.5)])
        for _ in range(20):
            obs_one, reward_one, _, _ = one.step(actions)
            obs_pool, reward_pool, _, _ = pool.step(actions)
            assert np.array_equal(obs_one, obs_pool)
            # DummyVecEnv keeps rewards as float32, SubprocVecEnv as the env's float64: the same at float32.
            assert np.array_equal(reward_one, reward_pool.astype(np.float32))
        assert not np.array_equal(obs_one[0], obs_one[1])  # the two envs did differ
    finally:
        one.close()
        pool.close()
    with pytest.raises(ValueError, match="subproc"):
        make_vec(config, seed=0, vec_env="threads")


@pytest.mark.parametrize(
    "spec, expected",
    [
        ("hand-tuned", {}),
        ("hand-tuned:motor_gain=2.1", {"motor_gain": 2.1}),
        ("hand-tuned: motor_gain = 2.1 , aea_threshold=90,", {"motor_gain": 2.1, "aea_threshold": 90.0}),
        ("ppo_dacbot", None),
    ],
)
def test_a_hand_tuned_spec_names_its_overrides(spec, expected):
    from bioloco_gym.rl.policies import preset_overrides

    assert preset_overrides(spec) == expected


@pytest.mark.parametrize("spec", ["hand-tuned:motor_gain", "hand-tuned:=2", "hand-tuned:motor_gain=fast"])
def test_a_malformed_hand_tuned_spec_shows_the_form(spec):
    from bioloco_gym.rl.policies import preset_overrides

    with pytest.raises(ValueError, match="name=value"):
        preset_overrides(spec)


def test_evaluate_compares_the_preset_with_a_varied_preset():
    # The same table, the paper's values beside the preset with two of them replaced; only those differ.
    from bioloco_gym.rl.policies import policy_for

    env = gym.make("BioLoco/DACBOT-v0")
    paper, varied = policy_for(env, "hand-tuned"), policy_for(env, "hand-tuned:motor_gain=2.1,aea_threshold=90")
    names = env.get_wrapper_attr("param_names")
    assert [names[i] for i in np.flatnonzero(paper.action != varied.action)] == ["motor_gain", "aea_threshold"]
    spec = "hand-tuned:motor_gain=2.1"
    out = bioloco("evaluate", "--env", "BioLoco/DACBOT-v0", "--policy", "hand-tuned", "--policy", spec, "--seeds", "0")
    assert "| hand-tuned |" in out.stdout and f"| {spec} |" in out.stdout
