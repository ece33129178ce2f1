"""The harness that sets the pneumatic quadruped down on its belt (``placed_at``; :mod:`bioloco_gym.envs.harness`)."""

import pickle

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from bioloco_gym.envs.base import body_of, load_scene
from bioloco_gym.envs.harness import Harness
from bioloco_gym.envs.pneumatic_model import HARNESS_LIFT, HARNESS_TENDONS, PneumaticDesign, robot_xml

PLACED_AT = 1.0


def placed_body(**kwargs):
    return gym.make("BioLoco/PneumaticQuadrupedBody-v0", placed_at=PLACED_AT, belt_speed=0.5, **kwargs)


def run_half_open(env, seconds: float):
    """Every valve open half of each window for ``seconds``: per env step the time, torso height and foot switches."""
    env.reset(seed=0)
    rows = []
    for _ in range(int(round(seconds / env.unwrapped.dt))):
        _, _, terminated, _, info = env.step(np.zeros(env.action_space.shape))
        rows.append((info["time"], info["torso_height"], info["foot_contact"].copy()))
        assert not terminated
    return rows


def test_the_harness_hangs_the_robot_in_the_air_then_sets_it_down_on_the_belt():
    env = placed_body()
    rows = run_half_open(env, 4.0)
    body = body_of(env)
    hanging = PneumaticDesign().hanging_height
    in_air = [(h, c) for t, h, c in rows if t <= PLACED_AT]
    # In the air: HARNESS_LIFT above where the running strings alone would hold it, no foot on the belt.
    assert all(h == pytest.approx(hanging + HARNESS_LIFT, abs=0.01) and not c.any() for h, c in in_air)
    # Set down: the feet reach the belt, the running strings and the legs hold it (it heaves on them, the valves
    # pulsing every 50 ms), and the harness hangs slack (no tension).
    down = [(h, c) for t, h, c in rows if t > PLACED_AT + 1.0]
    assert hanging < np.mean([h for h, _ in down]) < hanging + 0.05
    assert np.any([c for _, c in down])
    ids = [mujoco.mj_name2id(body.model, mujoco.mjtObj.mjOBJ_TENDON, name) for name in HARNESS_TENDONS]
    assert body.harness.lowered
    assert np.all(body.data.ten_length[ids] < body.model.tendon_lengthspring[ids, 1])
    # A reset pulls it back up: the same episode again, step by step.
    assert [h for _, h, _ in run_half_open(env, 4.0)] == [h for _, h, _ in rows]


def test_a_pickle_taken_while_the_robot_is_set_down_continues_identically():
    env = placed_body()
    env.reset(seed=1)
    rng = np.random.default_rng(0)
    for _ in range(int(1.4 / env.unwrapped.dt)):  # partway down
        env.step(rng.uniform(-1, 1, env.action_space.shape))
    clone = pickle.loads(pickle.dumps(env))
    for _ in range(40):
        action = rng.uniform(-1, 1, env.action_space.shape)
        np.testing.assert_array_equal(env.step(action)[0], clone.step(action)[0])


def test_without_placed_at_the_model_has_no_harness_and_suspended_has_no_running_strings():
    def tendons(xml: str) -> list[str]:
        model = load_scene("pneumatic_quadruped", "treadmill", xml)
        return [
            model.tendon(i).name for i in range(model.ntendon) if model.tendon(i).name.startswith(("string", "harness"))
        ]

    assert tendons(robot_xml()) == ["string_front", "string_rear"]
    assert tendons(robot_xml(suspended=True)) == list(HARNESS_TENDONS)
    assert tendons(robot_xml(placed=True)) == ["string_front", "string_rear", *HARNESS_TENDONS]
    with pytest.raises(ValueError, match="exclude each other"):
        robot_xml(suspended=True, placed=True)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"placed_at": -1.0}, "placed_at"),
        ({"placed_at": float("nan")}, "placed_at"),
        ({"placed_at": "soon"}, "placed_at"),
        ({"placed_at": 2.0, "suspended": True}, "suspended"),
    ],
)
def test_bad_placed_at_is_a_clear_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        gym.make("BioLoco/PneumaticQuadruped-v0", **kwargs)


def test_a_harness_needs_tendons_the_model_has():
    model = load_scene("pneumatic_quadruped", "treadmill", robot_xml())
    with pytest.raises(ValueError, match="harness tendons"):
        Harness(model, HARNESS_TENDONS, 1.0)
