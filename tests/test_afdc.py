"""The AFDC adaptive oscillator (DACBOT's decoupled CPGs) against the paper's adaptation claims, without a body."""

import numpy as np
import pytest

from bioloco_gym.analysis.gait import circular_distance
from bioloco_gym.neural.afdc import AFDCParams, afdc_initial_state, afdc_step

TICK_HZ = 20.0  # the paper's control rate


def drive(freqs_hz, seconds, state=None, amplitude=0.2, phase=(0.0, 0.5)):
    """Two oscillators, each fed its own sine (amplitude 0.2, as the hip signal rescaled to +-0.2)."""
    p = AFDCParams()
    state = state or afdc_initial_state(2, p)
    trace = []
    for t in range(int(seconds * TICK_HZ)):
        signal = amplitude * np.sin(2 * np.pi * (np.asarray(freqs_hz) * t / TICK_HZ - np.asarray(phase)))
        state = afdc_step(state, p, signal)
        trace.append((state.frequency * TICK_HZ, state.outputs[:, 1].copy()))
    return state, np.array([f for f, _ in trace]), np.array([o for _, o in trace])


def test_starts_in_phase_near_077_hz():
    state = afdc_initial_state(2, AFDCParams())
    assert np.allclose(state.frequency * TICK_HZ, 0.8) and np.ptp(state.outputs[:, :2]) == 0


def test_learns_the_walking_rhythm_within_45_s_and_keeps_it():
    state, freq, _ = drive([0.45, 0.45], 60.0)
    within = np.abs(freq[:, 0] - 0.45) < 0.045
    first = np.flatnonzero(within)[0] / TICK_HZ
    assert first < 45.0  # paper: ~38 s
    assert within[-200:].all()
    # Input removed: the learned frequency stays (the paper's memory of the gait).
    quiet, freq_after, _ = drive([0.0, 0.0], 30.0, state=state, amplitude=0.0)
    assert freq_after[-1, 0] == pytest.approx(0.45, rel=0.05)


def test_decoupled_oscillators_learn_their_own_legs_and_end_in_anti_phase():
    _, freq, outputs = drive([0.45, 0.45], 80.0, phase=(0.0, 0.5))
    assert np.allclose(freq[-1], 0.45, rtol=0.05)
    # Phase of each H1 over the last cycles: zero crossings upwards.
    times = [np.flatnonzero((o[:-1] < 0) & (o[1:] >= 0))[-3:] for o in outputs[-400:].T]
    period = TICK_HZ / 0.45
    lag = (times[1][-1] - times[0][-1]) / period
    assert circular_distance(lag, 0.5) < 0.1


def test_speed_change_raises_the_frequency_within_10_s():
    state, _, _ = drive([0.45, 0.45], 60.0)
    _, freq, _ = drive([0.53, 0.53], 20.0, state=state)
    settled = np.flatnonzero(np.abs(freq[:, 0] - 0.53) < 0.053)
    assert settled.size and settled[0] / TICK_HZ < 10.0  # paper: 0.45 -> 0.53 Hz in ~6 s


def test_without_learning_the_frequency_stays_put():
    # The mechanism switched off (mu = 0): the same input leaves the oscillators at their 0.8 Hz.
    p = AFDCParams()
    state = afdc_initial_state(2, p)
    for t in range(int(60 * TICK_HZ)):
        signal = 0.2 * np.sin(2 * np.pi * 0.45 * t / TICK_HZ - np.array([0.0, np.pi]))
        state = afdc_step(state, p, signal, mu=0.0)
    assert np.allclose(state.frequency * TICK_HZ, 0.8)
