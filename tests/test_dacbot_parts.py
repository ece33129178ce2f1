"""DACBOT's reusable pieces: treadmill schedule, sensor preprocessing and failure, the reflex network's logic."""

import gymnasium as gym
import numpy as np
import pytest

import bioloco_gym  # noqa: F401
from bioloco_gym.controllers.sensors import LowPass, SensorFailure
from bioloco_gym.envs.treadmill import BeltSchedule
from bioloco_gym.neural.reflex import ReflexParams, reflex_initial_state, reflex_step


def test_belt_schedule_ramps_and_interpolates():
    belt = BeltSchedule([(0.0, 0.21), (30.0, 0.21), (31.0, 0.37)], ramp_s=2.0)
    assert belt(0.0) == 0.0 and belt(1.0) == pytest.approx(0.105) and belt(10.0) == pytest.approx(0.21)
    assert belt(30.5) == pytest.approx(0.29) and belt(60.0) == pytest.approx(0.37)
    for bad in (-0.1, [(0.0, 0.2), (0.0, 0.3)], [[1.0]]):
        with pytest.raises(ValueError):
            BeltSchedule(bad)


def test_treadmill_belt_follows_schedule():
    env = gym.make("BioLoco/DACBOTBody-v0", belt_speed=0.3)
    env.reset(seed=0)
    for _ in range(60):  # 3 s
        _, _, _, _, info = env.step(np.zeros(4))
    assert info["belt_speed"] == pytest.approx(0.3, abs=0.01)


def test_low_pass_is_the_papers_eq_1():
    f = LowPass()
    assert f(np.array([1.0]))[0] == pytest.approx(1.0)  # starts in steady state
    assert f(np.array([0.0]))[0] == pytest.approx(0.8)
    assert f(np.array([0.0]))[0] == pytest.approx(0.64)


def test_sensor_failure_switches_contacts_off_and_freezes_angles():
    fail = SensorFailure(1.0)
    a, c = fail(0.5, np.array([90.0, 170.0]), np.array([1.0, 0.0]))
    assert list(a) == [90.0, 170.0] and list(c) == [1.0, 0.0]
    a, c = fail(1.0, np.array([95.0, 160.0]), np.array([1.0, 1.0]))
    a2, c2 = fail(2.0, np.array([60.0, 120.0]), np.array([1.0, 1.0]))
    assert list(a2) == [95.0, 160.0] and not c2.any()
    with pytest.raises(ValueError):
        SensorFailure(-1.0)


def _settle(state, angles, contact, ticks=10):
    for _ in range(ticks):
        state, u = reflex_step(state, ReflexParams(), np.array(angles, float), np.array(contact, float))
    return state, u


def test_reflex_drives_stance_hip_back_and_swing_hip_forward():
    # Left stance (initial), mid-range angles: L hip flexes (backwards), R hip extends (forwards), R knee flexes.
    state, u = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 178], [1, 0])
    l_hip, l_knee, r_hip, r_knee = u
    assert l_hip < -1.0 and r_hip > 1.0 and r_knee < -1.0 and abs(l_knee) < 0.5


def test_reflex_aea_extends_the_swing_knee_and_contact_passes_stance():
    state, _ = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 150], [1, 0])
    state, u = _settle(state, [80, 178, 100, 150], [1, 0])  # R hip beyond its AEA (95 deg)
    assert state.aea[1] == 1.0 and u[3] > 1.0  # swing knee now extends
    state, u = _settle(state, [80, 178, 100, 175], [1, 1])  # R knee straight, R foot down
    assert list(state.stance) == [0.0, 1.0]
    assert u[2] < -1.0 and u[0] > 1.0  # roles swapped: R hip backwards, L hip forwards


def test_reflex_is_paralysed_without_sensor_changes():
    # Frozen angles and no contact: the network settles and the drive stops changing (paper: "paralysed").
    state, u1 = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 178], [0, 0], ticks=40)
    state, u2 = _settle(state, [85, 178, 85, 178], [0, 0], ticks=5)
    np.testing.assert_allclose(u1, u2, atol=1e-9)


def _reflex_run(seconds=60.0, gain=2.2, aea=90.0, controller="reflex", **kwargs):
    from bioloco_gym.controllers.dacbot import make_dacbot

    env = make_dacbot(controller=controller, **kwargs)
    obs, _ = env.reset(seed=0)
    values = {"motor_gain": gain, "aea_threshold": aea, "learning_rate": 1.0, "cpg_amplitude": 2.2}
    action = env.get_wrapper_attr("params").to_action(values)
    contacts, speed, fell = [], [], False
    for _ in range(int(seconds / env.unwrapped.dt)):
        obs, _, terminated, _, info = env.step(action)
        contacts.append(info["foot_contact_samples"])
        speed.append(info["x_velocity"])
        if terminated:
            fell = True
            break
    c = np.concatenate(contacts)
    return c, env.unwrapped.sample_dt, np.array(speed), fell


#: A neighbourhood of reflex parameters around G = 2.2, Theta_A = 90 deg: claims must hold across it.
NEIGHBOURHOOD = [(g, a) for g in (2.1, 2.2, 2.3) for a in (89.0, 90.0, 91.0)]


def test_dacbot_reflex_steps_for_60_s_without_falling_across_parameters():
    from bioloco_gym.analysis.gait import gait_report

    for gain, aea in NEIGHBOURHOOD:
        c, dt, _, fell = _reflex_run(gain=gain, aea=aea)
        assert not fell, (gain, aea)
        assert all(gait_report(c, dt, window_s=20.0).stepping), (gain, aea)


@pytest.mark.xfail(
    strict=True,
    reason="known gap (envs_assets/dacbot/README.md): left-right alternation (0.5 +- 0.1) holds in only 2 of the 9 "
    "neighbouring (G, Theta_A) settings; the others step irregularly",
)
def test_dacbot_reflex_alternates_across_parameters():
    from bioloco_gym.analysis.gait import gait_report

    labels = [gait_report(*_reflex_run(gain=g, aea=a)[:2], window_s=20.0).label for g, a in NEIGHBOURHOOD]
    assert labels.count("alternating") >= 8, labels


def test_dacbot_reflex_is_paralysed_after_sensor_failure():
    from bioloco_gym.analysis.gait import gait_report

    c, dt, _, _ = _reflex_run(sensor_failure_time=30.0)
    before = gait_report(c[: len(c) // 2], dt, window_s=10.0)
    after = gait_report(c[-int(20.0 / dt) :], dt)
    assert all(before.stepping) and not any(after.stepping)


@pytest.mark.xfail(
    strict=True,
    reason="known gap (envs_assets/dacbot/README.md): the reflex steps in place and the 0.21 m/s belt carries the "
    "robot backwards; measured speed over the belt -0.01 to -0.05 m/s",
)
def test_dacbot_reflex_walks_at_the_belt_speed():
    _, _, speed, _ = _reflex_run()
    assert abs(np.mean(speed[-400:]) - 0.21) <= 0.2 * 0.21


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, DACBOT): the reflex steps irregularly (0.3-1.1 Hz over 10 s windows), and the AFDCs "
    "settle at 0.23 Hz instead of the stepping frequency",
)
def test_dacbot_cpgs_learn_the_stepping_frequency_within_45_s():
    from bioloco_gym.analysis.gait import gait_report
    from bioloco_gym.controllers.dacbot import make_dacbot

    env = make_dacbot(controller="adaptive")
    obs, _ = env.reset(seed=0)
    values = {"motor_gain": 2.2, "aea_threshold": 90.0, "learning_rate": 1.0, "cpg_amplitude": 2.2}
    action = env.get_wrapper_attr("params").to_action(values)
    contacts, freq = [], []
    for _ in range(int(60.0 / env.unwrapped.dt)):
        obs, _, _, _, info = env.step(action)
        contacts.append(info["foot_contact_samples"])
        freq.append(info["cpg"][:, 2])
    report = gait_report(np.concatenate(contacts), env.unwrapped.sample_dt, window_s=15.0)
    stepping_hz = 1.0 / report.period
    assert np.all(np.abs(np.array(freq)[int(45.0 / env.unwrapped.dt) :] - stepping_hz) < 0.1 * stepping_hz)
