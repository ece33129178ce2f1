"""Invariants of the neural models over random states and parameters: what a user who changes a value relies on."""

import numpy as np
import pytest

from bioloco_gym.neural.reflex import ReflexParams, reflex_initial_state, reflex_step
from bioloco_gym.neural.so2 import SO2Params, so2_phase, so2_step
from bioloco_gym.neural.two_level_cpg import (
    NEURONS,
    NeuronParams,
    TwoLevelParams,
    TwoLevelState,
    two_level_step,
)


@pytest.mark.parametrize("dt_ms", [0.25, 1.0, 2.0, 5.0, 10.0])
def test_exponential_euler_keeps_every_potential_between_the_reversal_potentials_at_any_step(dt_ms):
    # The module's claim: with the gating frozen over a step, V relaxes towards a conductance-weighted mean of the
    # reversal potentials, so it cannot leave [E_K, E_Na] and h cannot leave [0, 1], however large the step (the
    # reference code's RK2 at 2 ms needs V clipped). Random states, drives, loads and inter-leg weights.
    rng = np.random.default_rng(0)
    p = NeuronParams()
    low, high = min(p.e_k, p.e_syn_i, p.e_leak), max(p.e_na, p.e_syn_e)
    for _ in range(20):
        params = TwoLevelParams(drive=rng.uniform(0.0, 3.0), feedback_gain=rng.uniform(0.0, 2.0), dt_ms=dt_ms)
        state = TwoLevelState(v=rng.uniform(low, high, (4, len(NEURONS))), h=rng.uniform(0.0, 1.0, (4, len(NEURONS))))
        state.h[:, 12:] = 0.0  # interneurons have no NaP current
        coupling = rng.uniform(-0.5, 0.5, (4, 4))
        for _ in range(200):
            state = two_level_step(state, params, feedback=rng.uniform(0.0, 1.0, 4), coupling=coupling)
            assert np.all(state.v >= low) and np.all(state.v <= high), (dt_ms, state.v.min(), state.v.max())
            assert np.all(state.h >= 0.0) and np.all(state.h <= 1.0)


def test_so2_oscillates_from_any_start():
    # Every start (the paper's in-phase 0.2, the origin, random points) reaches the same limit cycle: the robot's CPGs
    # need no tuned initial state, and a reset that leaves them anywhere keeps them oscillating.
    rng = np.random.default_rng(1)
    params = SO2Params()
    starts = np.vstack([[0.0, 0.0], [0.2, 0.2], rng.uniform(-1.0, 1.0, (30, 2))])
    for mi in (0.03, 0.065, 0.15):
        outputs, trace = starts.copy(), []
        for tick in range(1000):
            outputs = so2_step(outputs, params, np.zeros(len(starts)), mi=mi, feedback_gain=0.0)
            if tick >= 800:  # the last ~2 cycles at the slowest MI
                trace.append(outputs[:, 0].copy())
        amplitude = np.abs(np.array(trace)).max(axis=0)
        assert np.ptp(amplitude) < 0.01 and amplitude.min() > 0.5, (mi, amplitude.min(), amplitude.max())
        turned = np.mod(
            so2_phase(so2_step(outputs, params, np.zeros(len(starts)), mi=mi)) - so2_phase(outputs), 2 * np.pi
        )
        assert np.ptp(turned) < 0.5 and np.all(turned > 0.0), mi  # every oscillator turns the same way


def test_reflex_keeps_exactly_one_stance_leg_and_its_voltages_within_the_gains():
    # Random (filtered) joint angles and foot contacts, with the hip gain and AEA of the action space's ranges: the
    # ground-contact neurons stay latched one-hot and every voltage within its motor's gain, for both knee controls.
    rng = np.random.default_rng(2)
    for knee_control in ("neurons", "state_machine"):
        params = ReflexParams(knee_control=knee_control)
        state = reflex_initial_state(np.array([90.0, 90.0]))
        for _ in range(2000):
            gain, theta_a = rng.uniform(1.0, 3.0), rng.uniform(75.0, 120.0)
            angles = np.array([rng.uniform(55, 125), rng.uniform(85, 185), rng.uniform(55, 125), rng.uniform(85, 185)])
            state, u = reflex_step(state, params, angles, rng.uniform(0, 1, 2), hip_gain=gain, aea_threshold=theta_a)
            assert sorted(state.stance.tolist()) == [0.0, 1.0]
            knee_gain = params.knee_gain * gain / params.hip_gain
            assert np.all(np.abs(u[0::2]) <= gain + 1e-12) and np.all(np.abs(u[1::2]) <= knee_gain + 1e-12)
