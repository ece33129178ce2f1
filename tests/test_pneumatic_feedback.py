"""Eq. A5 of the pneumatic quadruped's seed: the leg-load feedback to RG-F, gated by the foot switch (and the RG)."""

import gymnasium as gym
import numpy as np
import pytest

import bioloco_gym  # noqa: F401  (registers the ids)
from bioloco_gym.neural.two_level_cpg import IDX

#: The range of the shipped body's leg-load estimate (the two-joint extensor's tension) in the pace runs, N.
LOAD_RANGE_N = (121.0, 338.0)


@pytest.fixture
def controller_env():
    env = gym.make("BioLoco/PneumaticQuadruped-v0")
    env.reset(seed=0)
    yield env
    env.close()


@pytest.mark.parametrize(
    "feedback_gate, open_legs",
    [("foot_and_extensor", [True, False, True, False]), ("foot", [True, True, True, False])],
)
def test_leg_feedback_is_the_load_sigmoid_while_the_foot_stands_in_the_extensor_phase(feedback_gate, open_legs):
    # The default gate is the lab code's (foot switch and RG-E leading); "foot" is eq. A5 as the seed writes it, open
    # in the flexor phase too.
    controller_env = gym.make("BioLoco/PneumaticQuadruped-v0", feedback_gate=feedback_gate)
    controller_env.reset(seed=0)
    body = controller_env.unwrapped
    outputs = controller_env.get_wrapper_attr("_network").outputs  # f(V) of the current state, (legs, neurons)
    outputs[:, IDX["RG_F"]] = (0.1, 0.9, 0.1, 0.1)  # RF in its flexor phase, the others extending
    outputs[:, IDX["RG_E"]] = (0.9, 0.1, 0.9, 0.9)
    body.foot_force[:] = (20.0, 20.0, 20.0, 0.0)  # RH in the air
    load = np.array([121.0, 200.0, 338.0, 338.0])
    body.tension[body._load_muscle] = load
    k_f = 0.005
    expected = np.where(open_legs, 1.0 / (1.0 + np.exp(-(load - 5.0) * k_f)), 0.0)
    np.testing.assert_allclose(controller_env.get_wrapper_attr("leg_feedback")(k_f), expected)
    controller_env.close()


@pytest.mark.parametrize("k_f, graded", [(0.05, False), (0.005, True)])
def test_the_preset_sigmoid_gain_saturates_over_the_load_range_and_a_small_one_grades_it(controller_env, k_f, graded):
    # Centred at 5 N (the seed), the sigmoid saturates over the 121-338 N the tension estimate spans at the preset's
    # k_f 0.05 (it then acts as the stance gate alone; model card, "Feedback gain"), and grades it at k_f 0.005.
    body = controller_env.unwrapped
    outputs = controller_env.get_wrapper_attr("_network").outputs
    outputs[:, IDX["RG_F"]], outputs[:, IDX["RG_E"]] = 0.1, 0.9
    body.foot_force[:] = 20.0
    body.tension[body._load_muscle] = (*LOAD_RANGE_N, *LOAD_RANGE_N)
    feedback = controller_env.get_wrapper_attr("leg_feedback")(k_f)
    spread = feedback[1] - feedback[0]
    assert (spread > 0.1) == graded, feedback
