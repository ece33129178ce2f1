"""Neural models: paper-level properties, purity, golden values."""

import numpy as np
import pytest

from bioloco_gym.neural.so2 import SO2Params, so2_initial_outputs, so2_step
from bioloco_gym.neural.vestibular import VestibularParams, vestibular_step


def _period_ticks(mi: float, n: int = 2000) -> float:
    o = so2_initial_outputs(1)
    x = []
    for _ in range(n):
        o = so2_step(o, SO2Params(mi=mi), np.zeros(1))
        x.append(o[0, 0])
    x = np.array(x[500:])
    up = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    return float(np.mean(np.diff(up)))


@pytest.mark.parametrize("mi, ticks", [(0.05, 68.0), (0.08, 51.3), (0.15, 34.4)])
def test_so2_intrinsic_period_matches_reference(mi, ticks):
    # controllers.md 5.1, sim-checked: MI 0.05 -> 68, 0.08 -> 51.3, 0.15 -> 34.4 ticks per cycle.
    assert _period_ticks(mi) == pytest.approx(ticks, rel=0.02)


def test_so2_step_is_pure_and_batched():
    o = np.random.default_rng(0).uniform(-0.5, 0.5, (3, 4, 2))
    before = o.copy()
    grf = np.full((3, 4), 0.3)
    out = so2_step(o, SO2Params(), grf)
    np.testing.assert_array_equal(o, before)
    assert out.shape == (3, 4, 2)
    np.testing.assert_allclose(out[1], so2_step(o[1], SO2Params(), grf[1]))


def test_load_holds_oscillator_with_hip_back():
    # Full body weight on the leg (F/mg = 1) with gamma 0.5 stops the rhythm with o1 < 0 (hip back: the
    # end of stance) until the leg is unloaded; without load it keeps oscillating.
    trace = []
    o = so2_initial_outputs(1)
    for _ in range(400):
        o = so2_step(o, SO2Params(feedback_gain=0.5, mi=0.05), np.ones(1))
        trace.append(o[0].copy())
    tail = np.array(trace[-100:])
    assert np.ptp(tail, axis=0).max() < 1e-6 and tail[-1, 0] < -0.5
    assert _period_ticks(0.05) < 100  # the unloaded oscillator does cycle


def test_so2_golden_values():
    o = so2_step(np.array([[0.2, 0.2]]), SO2Params(mi=0.08, feedback_gain=0.2), np.array([0.25]))
    np.testing.assert_allclose(o, [[0.28489, 0.22419]], atol=1e-4)  # hand-checked from the equations


def test_vestibular_extends_downhill_legs_and_decays():
    legs = ("LF", "RF", "LH", "RH")
    roll_side = np.array([-1.0, 1.0, -1.0, 1.0])
    pitch_side = np.array([1.0, 1.0, -1.0, -1.0])
    state = np.zeros((4, 2))
    for _ in range(40):
        state, offsets = vestibular_step(state, VestibularParams(), 0.0, np.deg2rad(10), roll_side, pitch_side)
    front = [legs.index("LF"), legs.index("RF")]
    hind = [legs.index("LH"), legs.index("RH")]
    assert np.all(offsets[front, 1] < 0) and np.all(offsets[hind, 1] > 0)  # knees: front extend, hind flex
    off_state, off = vestibular_step(state, VestibularParams(gain=0.0), 0.0, 0.0, roll_side, pitch_side)
    assert np.all(np.abs(off_state) < np.abs(state))  # leaky: decays without input


def test_params_validate():
    with pytest.raises(ValueError):
        SO2Params(mi=-0.1)
    with pytest.raises(ValueError):
        VestibularParams(leak=1.5)
