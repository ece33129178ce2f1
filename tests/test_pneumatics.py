"""McKibben muscle and on/off valve models of the pneumatic quadruped (seed 000) against the paper's numbers."""

import numpy as np
import pytest

from bioloco_gym.envs.pneumatics import MuscleParams, fill_share, mckibben_force, pressure_step, valve_open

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
