"""scripts/example_own_controller.py: a user's controller class on a shipped body, through the suite's API."""

import importlib.util
import sys
import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

from bioloco_gym.analysis.criteria import is_trot
from bioloco_gym.bench.rollout import rollout

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "example_own_controller.py"


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("example_own_controller", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses and pickling look the module up by name
    spec.loader.exec_module(module)
    module.register()
    return module


def _run(example, seconds, **values):
    env = gym.make(example.ENV_ID)
    action = env.get_wrapper_attr("params").to_action(values)
    return rollout(env, example.ConstantPolicy(action), seconds, seed=0)


def test_the_example_controller_registers_and_passes_the_checker(example):
    env = gym.make(example.ENV_ID)
    assert env.get_wrapper_attr("param_names") == ("frequency", "hip_amplitude", "knee_amplitude")
    assert env.action_space.shape == (3,)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env, warn=True)
    with pytest.raises(ValueError, match="NaN"):
        env.reset(seed=0)
        env.step(np.full(3, np.nan, dtype=np.float32))
    with pytest.raises(ValueError, match="leg_config"):
        gym.make(example.ENV_ID, leg_config="sideways")


def test_the_scripted_trot_is_there_from_the_start_and_its_stride_is_the_commanded_one(example):
    # What the written-in phase offsets give at the paper's 0.85 Hz, unlike the paper's decoupled CPGs (which need
    # ~8 s to find the trot). Faster, the hind feet lag their commands (1.2 Hz: LH 0.30 cycles after LF, a walk),
    # but the stride stays the commanded one: nothing here reads the body.
    for frequency in (0.85, 1.2):
        run = _run(example, 6.0, frequency=frequency, hip_amplitude=0.15, knee_amplitude=0.15)
        report = run.gait_between(1.0, 6.0)
        assert report.period == pytest.approx(1.0 / frequency, rel=0.05)
        if frequency == 0.85:
            assert is_trot(report), report.relative_phase
    still = _run(example, 4.0, frequency=0.85, hip_amplitude=0.0, knee_amplitude=0.0).gait_between(1.0, 4.0)
    assert still.label == "no_stepping"
