"""Sensor samples recorded by MuJoCo inside the step (envs.sample_history) equal the per-sample Python loop's."""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import bioloco_gym  # noqa: F401  (registers the ids)
from bioloco_gym.envs.base import load_scene
from bioloco_gym.envs.lilibot_body import CLOCK, LilibotBodyEnv
from bioloco_gym.envs.lilibot_model import robot_xml
from bioloco_gym.envs.sample_history import HistoryRequest
from bioloco_gym.policies import default_policy

SAMPLED = ("foot_contact_samples", "power", "x_velocity", "foot_force", "grf_knee_current")


def _rollout(env: gym.Env, steps: int) -> list[tuple]:
    obs, _ = env.reset(seed=4)
    action = default_policy(env).action
    out = []
    for _ in range(steps):
        obs, reward, _, _, info = env.step(action)
        out.append((obs.copy(), reward, *(np.copy(info[k]) for k in SAMPLED)))
    return out


def test_recorded_samples_equal_the_sample_loop_while_lilibot_trots():
    recorded = gym.make("BioLoco/Lilibot-v0")
    assert recorded.unwrapped._history is not None  # the flat scene records its samples
    looped = gym.make("BioLoco/Lilibot-v0")
    looped.unwrapped._history = None  # the same model, stepped sample by sample
    a, b = _rollout(recorded, 200), _rollout(looped, 200)  # 10 s: from standing into the trot
    for step_a, step_b in zip(a, b, strict=True):
        for x, y in zip(step_a, step_b, strict=True):
            assert np.array_equal(x, y)
    # The run has feet landing and lifting, so the samples within a step differ (a shifted sample would show).
    contacts = np.array([s[2] for s in a])
    assert 0.2 < contacts.mean() < 0.9 and (contacts.std(axis=1) > 0).any()


def test_recording_sensors_leave_the_physics_unchanged():
    env = LilibotBodyEnv()
    env.reset(seed=0)
    plain = load_scene("lilibot", "flat", robot_xml("all_elbow"))
    assert plain.nsensor < env.model.nsensor
    data = mujoco.MjData(plain)
    action = np.full(env.action_space.shape, 0.3, dtype=np.float32)
    for _ in range(40):
        env.step(action)
    data.ctrl[:] = env.data.ctrl
    mujoco.mj_step(plain, data, nstep=40 * CLOCK.substeps_per_step)
    assert np.array_equal(data.qpos, env.data.qpos)


def test_scenes_that_move_between_samples_use_the_sample_loop():
    assert gym.make("BioLoco/Lilibot-v0", terrain="tilt_plane").unwrapped._history is None
    assert gym.make("BioLoco/DACBOT-v0").unwrapped._history is None
    assert gym.make("BioLoco/PneumaticQuadrupedBody-v0").unwrapped._history is None


def test_a_history_that_does_not_end_at_the_last_substep_raises():
    env = gym.make("BioLoco/LilibotBody-v0")
    env.reset(seed=0)
    env.step(env.action_space.sample())
    body = env.unwrapped
    body.begin_step()
    for _ in range(CLOCK.ticks_per_step):
        body.tick(body.data.ctrl[: body.nu].copy())
    body.data.history[:] = 0.0  # every time stamp wrong: what a changed layout would read as
    with pytest.raises(RuntimeError, match="sensor history"):
        body.finish_step()


def test_a_request_for_a_missing_sensor_raises():
    request = HistoryRequest(sensors=("no_such_sensor",), actuators=0, substeps_per_step=20)
    with pytest.raises(ValueError, match="no_such_sensor"):
        load_scene("lilibot", "flat", robot_xml("all_elbow"), history=request)
