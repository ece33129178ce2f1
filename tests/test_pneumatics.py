"""McKibben muscle and on/off valve models of the pneumatic quadruped (seed 000) against the paper's numbers."""

import numpy as np
import pytest
from helpers import compiled_code_matches_numpy_bit_for_bit

from bioloco_gym import compiled
from bioloco_gym.envs.pneumatics import (
    MuscleParams,
    fill_share,
    mckibben_force,
    muscle_constants,
    muscle_tick,
    pressure_step,
    valve_open,
)

P = MuscleParams()


def test_force_law_matches_the_papers_muscle():
    assert mckibben_force(0.6, 0.0, P) == pytest.approx(800.0)  # max tension 800 N at 0.6 MPa
    assert mckibben_force(0.6, 0.34, P) == pytest.approx(0.0, abs=1e-9)  # max contraction 34 %
    assert mckibben_force(0.3, 0.0, P) == pytest.approx(400.0)  # proportional to pressure
    forces = mckibben_force(0.6, np.linspace(0.0, 0.34, 20), P)
    assert np.all(np.diff(forces) < 0)  # falls as the muscle shortens
    assert mckibben_force(0.6, 0.5, P) == 0.0  # never pushes


def test_valve_fills_for_the_papers_share_of_each_50_ms_window():
    share = fill_share(np.array([0.4, 0.6, 0.9, 0.0]), P)
    np.testing.assert_allclose(share, [2 / 3, 1.0, 1.0, 0.0])
    times = np.arange(0.0, 0.05, 0.001)
    open_ms = sum(valve_open(t, share, P) for t in times)
    np.testing.assert_array_equal(open_ms, [34, 50, 50, 0])  # f = 0.4: ~33 ms in, ~17 ms out


def test_pressure_fills_and_vents_with_its_time_constant():
    p = np.zeros(1)
    for _ in range(40):  # 40 ms open
        p = pressure_step(p, np.array([True]), 0.001, P)
    assert p[0] == pytest.approx(0.6 * (1 - np.exp(-1)), rel=1e-6)
    for _ in range(400):
        p = pressure_step(p, np.array([False]), 0.001, P)
    assert p[0] < 1e-4


def test_duty_cycled_pressure_settles_near_share_times_supply():
    p, share = np.zeros(1), fill_share(np.array([0.3]), P)  # half of each window
    for step in range(2000):
        p = pressure_step(p, valve_open(step * 0.001, share, P), 0.001, P)
    assert 0.2 < p[0] < 0.4  # mean pressure ~ 0.3 MPa with a 40 ms time constant


def test_bad_parameters_raise():
    with pytest.raises(ValueError):
        MuscleParams(max_contraction=1.5)


def test_a_design_variant_changes_the_model():
    from dataclasses import replace

    import gymnasium as gym

    import bioloco_gym  # noqa: F401
    from bioloco_gym.envs.base import body_of
    from bioloco_gym.envs.pneumatic_model import FORE_LEG, PneumaticDesign

    soft_fore = PneumaticDesign(fore=replace(FORE_LEG, stop_time_constant=0.1), muscle=MuscleParams(fill_tau_s=0.02))
    default = body_of(gym.make("BioLoco/PneumaticQuadrupedBody-v0"))
    variant = body_of(gym.make("BioLoco/PneumaticQuadrupedBody-v0", design=soft_fore))
    stops = {
        name: variant.model.joint(f"{name}").solref[0] for name in ("LF_scapula", "RF_elbow", "LH_hip", "RH_ankle")
    }
    assert stops == {"LF_scapula": 0.1, "RF_elbow": 0.1, "LH_hip": 0.03, "RH_ankle": 0.03}
    assert default.model.joint("LF_scapula").solref[0] == 0.03
    assert variant.muscle.fill_tau_s == 0.02 and default.muscle.fill_tau_s == 0.05


def test_the_muscle_tick_is_the_valve_pressure_and_force_laws_in_one_call():
    # The body's per-tick update (compiled where numba is installed) against the three laws called one by one: the
    # same formulas, so the same numbers; bit for bit as plain Python always, compiled where NumPy's exp is libm's.
    rng = np.random.default_rng(0)
    tendons = rng.permutation(30)[:24]
    tendon_lengths = rng.uniform(-0.05, 0.05, 30)
    standing = rng.uniform(0.2, 0.3, 24)
    rest = standing * rng.uniform(1.0, 1.3, 24)
    share, pressure = rng.uniform(0.0, 1.0, 24), rng.uniform(0.0, 0.6, 24)
    ticks = [getattr(muscle_tick, "py_func", muscle_tick)]
    exact = [True]
    if compiled.AVAILABLE:
        ticks.append(muscle_tick)
        exact.append(compiled_code_matches_numpy_bit_for_bit())
    filled = vented = False
    for t in rng.uniform(0.0, 10.0, 20):
        expected = pressure_step(pressure, valve_open(t, share, P), 0.002, P)
        tension = mckibben_force(expected, 1.0 - (standing + tendon_lengths[tendons]) / rest, P)
        for tick, bitwise in zip(ticks, exact, strict=True):
            ctrl = np.full(30, 7.0)
            new, got, rise = tick(
                t, share, pressure, tendon_lengths, tendons, standing, rest, 0.002, *muscle_constants(P), ctrl
            )
            check = np.testing.assert_array_equal if bitwise else lambda a, b: np.testing.assert_allclose(a, b, 1e-14)
            check(new, expected)
            check(got, tension)
            check(rise, np.maximum(expected - pressure, 0.0))
            check(ctrl[:24], -tension)
            assert np.all(ctrl[24:] == 7.0)  # the other actuators' controls untouched
        filled, vented = filled or np.any(expected > pressure), vented or np.any(expected < pressure)
        assert np.ptp(tension) > 100.0
        pressure = expected
    assert filled and vented
