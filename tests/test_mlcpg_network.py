"""The ML-CPG quadruped's network (seed 001): the Hopfield neuron of eqs. 2 and 4-6 and the layers of eqs. 11-16."""

import gymnasium as gym
import numpy as np
import pytest

import bioloco_gym
from bioloco_gym.neural import mlcpg_kernel
from bioloco_gym.neural.hopfield import (
    ONE_JOINT_WEIGHTS,
    activation,
    euler_step,
    feedback_input,
    has_unique_equilibrium,
    largest_symmetric_eigenvalue,
)
from bioloco_gym.neural.mlcpg import (
    HIP_EXTENSOR,
    HIP_FLEXOR,
    KNEE_FLEXOR,
    RG_E,
    RG_F,
    MLCPGParams,
    active_pattern,
    mlcpg_step,
    network_weights,
    sensory_inputs,
)

PARAMS = MLCPGParams()
WEIGHTS = {"partner_weight": 0.617, "neighbour_weight": 0.955}
#: The Euler loops this install has: NumPy's, and numba's compiled one with the ``fast`` extra.
INSTALLED_BACKENDS = ["numpy"] + (["numba"] if mlcpg_kernel.AVAILABLE else [])
NEEDS_NUMBA = pytest.mark.skipif(not mlcpg_kernel.AVAILABLE, reason="numba is not installed (the 'fast' extra)")


def test_the_papers_one_joint_network_has_mu_max_two_and_one_equilibrium_below_its_bound():
    # Eqs. 4-6: "Obtain mu_max = 2 ...; with R sigma < 0.5 the neural network has one and only one equilibrium point."
    assert largest_symmetric_eigenvalue(ONE_JOINT_WEIGHTS) == pytest.approx(2.0)
    assert has_unique_equilibrium(ONE_JOINT_WEIGHTS, damping=1.0, sigma=0.45)
    assert not has_unique_equilibrium(ONE_JOINT_WEIGHTS, damping=1.0, sigma=0.55)


def test_the_feedback_input_is_near_one_only_when_every_signal_is_above_its_threshold():
    both = feedback_input(np.array([5.0, 5.0]), 1.0)
    one_short = feedback_input(np.array([5.0, -5.0]), 1.0)
    assert both > 0.98 and one_short < 0.01
    # Steeper slopes sharpen the gate; a margin of zero is the half-way point for a single signal.
    assert feedback_input(np.array([0.0]), 1.0) == pytest.approx(0.5)
    assert feedback_input(np.array([0.2]), 40.0) > feedback_input(np.array([0.2]), 1.0)


def test_without_sensory_input_the_network_comes_to_rest_from_any_start():
    # No rhythm of its own: every step of the robot must come from its sensors.
    rng = np.random.default_rng(0)
    for _ in range(5):
        state = mlcpg_step(rng.uniform(-2, 2, (4, 6)), PARAMS, np.zeros((4, 6)), duration=2.0, **WEIGHTS)
        later = mlcpg_step(state, PARAMS, np.zeros((4, 6)), duration=1.0, **WEIGHTS)
        assert np.abs(later - state).max() < 1e-9
        assert not active_pattern(later).any()


def test_a_loaded_foot_drives_its_extensor_and_a_lifted_one_its_flexor():
    # Eq. 13: contact above Theta_c excites RG-E, below it RG-F. LF and RH stand (40 N), RF and LH are lifted.
    force = np.array([40.0, 0.0, 0.0, 40.0])
    hips = np.array([0.0, 0.3, 0.3, 0.0])
    inputs = sensory_inputs(force, hips, params=PARAMS, contact_threshold=3.84, hip_threshold=0.1)
    state = mlcpg_step(np.zeros((4, 6)), PARAMS, inputs, duration=0.2, **WEIGHTS)
    stance = state[:, RG_E] > state[:, RG_F]
    np.testing.assert_array_equal(stance, [True, False, False, True])
    active = active_pattern(state)
    # Stance legs kick back (both group feet loaded); swing legs swing forward (the other group loaded). The swing
    # group's hips are forward of Theta_h, so its knees no longer flex: it reaches for the ground.
    np.testing.assert_array_equal(active[:, HIP_EXTENSOR - 2], stance)
    np.testing.assert_array_equal(active[:, HIP_FLEXOR - 2], ~stance)
    assert not active[:, KNEE_FLEXOR - 2].any()


def test_the_stance_group_lifts_off_once_the_other_group_has_landed_behind_it():
    # Double support after a touchdown: RF and LH landed with their hips forward, LF and RH stand with theirs back.
    force = np.full(4, 20.0)
    hips = np.array([-0.1, 0.2, 0.2, -0.1])
    inputs = sensory_inputs(force, hips, params=PARAMS, contact_threshold=3.84, hip_threshold=0.1)
    state = np.zeros((4, 6))
    state[:, RG_E] = 2.0
    state = mlcpg_step(state, PARAMS, inputs, duration=0.1, **WEIGHTS)
    np.testing.assert_array_equal(active_pattern(state)[:, KNEE_FLEXOR - 2], [True, False, False, True])


@pytest.mark.parametrize("backend", INSTALLED_BACKENDS)
def test_the_network_step_is_pure_and_takes_one_robots_four_legs(backend):
    state = np.random.default_rng(1).uniform(-1, 1, (4, 6))
    inputs = np.full((4, 6), 0.5)
    before, inputs_before = state.copy(), inputs.copy()
    out = mlcpg_step(state, PARAMS, inputs, duration=0.01, backend=backend, **WEIGHTS)
    np.testing.assert_array_equal(state, before)
    np.testing.assert_array_equal(inputs, inputs_before)
    assert out.shape == (4, 6) and not np.array_equal(out, state)
    with pytest.raises(ValueError, match="4 legs"):
        mlcpg_step(np.zeros((2, 6)), PARAMS, np.zeros((2, 6)), duration=0.01, backend=backend, **WEIGHTS)


def test_the_network_step_names_its_backends_and_falls_back_to_numpy_without_numba(monkeypatch):
    state, inputs = np.zeros((4, 6)), np.full((4, 6), 0.5)
    with pytest.raises(ValueError, match="auto.*numpy.*numba"):
        mlcpg_step(state, PARAMS, inputs, duration=0.01, backend="cython", **WEIGHTS)
    expected = mlcpg_step(state, PARAMS, inputs, duration=0.01, backend="numpy", **WEIGHTS)
    monkeypatch.setattr(mlcpg_kernel, "AVAILABLE", False)
    with pytest.raises(ValueError, match="fast"):
        mlcpg_step(state, PARAMS, inputs, duration=0.01, backend="numba", **WEIGHTS)
    np.testing.assert_array_equal(mlcpg_step(state, PARAMS, inputs, duration=0.01, **WEIGHTS), expected)


@NEEDS_NUMBA
def test_the_compiled_loop_follows_the_numpy_loop_over_a_long_run():
    # 20 s of network time from rest, the inputs switched every 0.2 s at random as a walking robot's sensors switch
    # them: the two loops agree to rounding (BLAS and NumPy's tanh round differently from the compiled sums and the C
    # library's tanh), and never disagree on which PF neuron is active, the one thing the motoneurons read (eq. 15).
    rng = np.random.default_rng(3)
    numpy_state = compiled_state = np.zeros((4, 6))
    crossings = 0
    for tick in range(2000):
        if tick % 20 == 0:
            inputs = np.where(rng.uniform(size=(4, 6)) > 0.5, 0.99, 0.01)
            before = active_pattern(numpy_state)
        numpy_state = mlcpg_step(numpy_state, PARAMS, inputs, duration=0.01, backend="numpy", **WEIGHTS)
        compiled_state = mlcpg_step(compiled_state, PARAMS, inputs, duration=0.01, backend="numba", **WEIGHTS)
        np.testing.assert_allclose(compiled_state, numpy_state, rtol=0, atol=1e-8)
        np.testing.assert_array_equal(active_pattern(compiled_state), active_pattern(numpy_state))
        crossings += int((active_pattern(numpy_state) != before).sum()) if tick % 20 == 19 else 0
    assert crossings > 100  # the run switches PF neurons on and off, so the last assertion is a real one


@NEEDS_NUMBA
def test_the_robot_walks_the_same_steps_on_either_loop(monkeypatch):
    # The compiled loop is a speed-up only: 10 s of the hand-tuned trot on flat ground, the body's state bit for bit
    # the same at every step (the motoneurons read thresholds, which rounding does not move the potentials across).
    def body_states() -> np.ndarray:
        env = gym.make("BioLoco/MLCPGQuadruped-v0")
        policy = bioloco_gym.hand_tuned(env)
        obs, _ = env.reset(seed=1)
        states = []
        for _ in range(200):
            obs, *_ = env.step(policy.predict(obs)[0])
            states.append(env.unwrapped.data.qpos.copy())
        return np.array(states)

    compiled = body_states()
    monkeypatch.setattr(mlcpg_kernel, "AVAILABLE", False)
    np.testing.assert_array_equal(compiled, body_states())


def test_network_parameters_refuse_unphysical_values():
    with pytest.raises(ValueError, match="dt"):
        MLCPGParams(dt=0.02)
    with pytest.raises(ValueError, match="positive"):
        MLCPGParams(sigma=0.0)


@pytest.mark.parametrize("backend", INSTALLED_BACKENDS)
def test_the_fused_network_step_is_eq_2_by_euler(backend):
    # mlcpg_step writes eq. 2's Euler step for all 24 neurons as y (1 - dt / (tau R)) + A tanh(2 sigma y) + b; it must
    # be the plain step, T g(y) + I with the network's weights, to rounding (either loop).
    rng = np.random.default_rng(2)
    weights = network_weights(4, **WEIGHTS)
    damping = np.tile([PARAMS.rg_damping] * 2 + [PARAMS.pf_damping] * 4, 4)
    for _ in range(3):
        state, inputs = rng.uniform(-2, 2, (4, 6)), rng.uniform(0, 1, (4, 6))
        fused = mlcpg_step(state, PARAMS, inputs, duration=0.01, backend=backend, **WEIGHTS)
        drive = inputs.copy()
        drive[:, :2] *= PARAMS.contact_gain
        y = state.ravel()
        for _ in range(10):
            y = euler_step(y, weights @ activation(y, PARAMS.sigma) + drive.ravel(), PARAMS.tau, damping, PARAMS.dt)
        np.testing.assert_allclose(fused, y.reshape(4, 6), rtol=0, atol=1e-12)


def test_the_network_weights_are_the_papers_connections():
    # Eq. 3-4 within a leg (RG mutual inhibition, PF from RG) and eq. 11 between legs, leg-major (6 neurons a leg).
    w = network_weights(4, partner_weight=0.6, neighbour_weight=0.9).reshape(4, 6, 4, 6)
    assert w[0, RG_E, 0, RG_F] == w[0, RG_F, 0, RG_E] == -1.0
    assert w[0, RG_E, 3, RG_E] == 0.6  # LF's extensor from its diagonal partner RH's
    assert w[0, RG_E, 1, RG_E] == w[0, RG_F, 1, RG_F] == -0.9  # from RF, the other fore leg
    assert w[0, HIP_EXTENSOR, 0, RG_E] == 1.0 and w[0, HIP_EXTENSOR, 0, RG_F] == -1.0
    assert w[0, KNEE_FLEXOR, 0, RG_E] == w[0, KNEE_FLEXOR, 0, RG_F] == 1.0
    assert not w[0, 2:, 1:].any()  # no PF neuron listens to another leg
