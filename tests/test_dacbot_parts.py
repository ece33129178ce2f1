"""DACBOT's reusable pieces: treadmill schedule, sensor preprocessing and failure, the reflex network's logic."""

import gymnasium as gym
import numpy as np
import pytest

import bioloco_gym  # noqa: F401
from bioloco_gym.claims.dacbot import dacbot_run
from bioloco_gym.claims.runs import preset_run
from bioloco_gym.controllers.sensors import LowPass, SensorFailure
from bioloco_gym.envs.treadmill import BeltSchedule
from bioloco_gym.neural.reflex import ReflexParams, reflex_initial_state, reflex_step


def test_belt_schedule_ramps_and_interpolates():
    belt = BeltSchedule([(0.0, 0.21), (30.0, 0.21), (31.0, 0.37)], ramp_s=2.0)
    assert belt(0.0) == 0.0 and belt(1.0) == pytest.approx(0.105) and belt(10.0) == pytest.approx(0.21)
    assert belt(30.5) == pytest.approx(0.29) and belt(60.0) == pytest.approx(0.37)
    for bad in (-0.1, float("nan"), float("inf"), [(0.0, 0.2), (float("nan"), 0.3)], [(0.0, 0.2), (0.0, 0.3)], [[1.0]]):
        with pytest.raises(ValueError):
            BeltSchedule(bad)


def test_a_constant_belt_gives_the_speeds_of_the_same_schedule_as_keyframes():
    # The constant schedule skips np.interp; a two-key schedule with one speed goes through it.
    constant, keyed = BeltSchedule(0.37), BeltSchedule([(0.0, 0.37), (100.0, 0.37)])
    times = np.linspace(0.0, 50.0, 2001)
    assert [constant(t) for t in times] == [keyed(t) for t in times]
    assert constant(0.5) == pytest.approx(0.37 * 0.25) and constant(3.0) == 0.37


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


def _settle(state, angles, contact, ticks=10, params=None):
    for _ in range(ticks):
        state, u = reflex_step(state, params or ReflexParams(), np.array(angles, float), np.array(contact, float))
    return state, u


def test_reflex_drives_stance_hip_back_and_swing_hip_forward():
    # Left stance (initial), mid-range angles: L hip flexes (backwards), R hip extends (forwards), R knee flexes.
    state, u = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 178], [1, 0])
    l_hip, l_knee, r_hip, r_knee = u
    assert l_hip < -1.0 and r_hip > 1.0 and r_knee < -1.0 and abs(l_knee) < 0.5


def test_knee_state_machine_follows_the_labs_three_rules():
    # controllers.md 3.3, DACBOT variant. Left leg in stance (initial), right foot off the belt (no role change).
    params = ReflexParams(knee_control="state_machine")
    state = reflex_initial_state(np.array([80.0, 80.0]))
    knee_gain = params.knee_gain

    def tick(r_hip: float) -> float:
        nonlocal state
        state, u = reflex_step(state, params, np.array([80.0, 178.0, r_hip, 150.0]), np.array([1.0, 0.0]))
        return float(u[3])

    assert tick(80.0) == 0.0  # no rule has fired yet: no command
    assert tick(85.0) == -knee_gain  # hip forward, below Theta_A, other leg in stance: flex
    assert tick(85.0) == -knee_gain  # hip still: keeps its command
    assert tick(96.0) == knee_gain  # hip beyond Theta_A (95): extend
    assert tick(97.0) == knee_gain  # beyond Theta_A and moving forward: still extend
    assert tick(90.0) == knee_gain  # hip moving backward: extend ("holding power")
    assert tick(92.0) == -knee_gain  # forward again below Theta_A: flex
    # The default network drives the same knee from its motor neurons instead: a graded voltage.
    _, u = reflex_step(
        reflex_initial_state(np.array([80.0, 80.0])),
        ReflexParams(),
        np.array([80, 178, 85, 150.0]),
        np.array([1.0, 0.0]),
    )
    assert abs(u[3]) not in (0.0, knee_gain)
    with pytest.raises(ValueError, match="state_machine"):
        ReflexParams(knee_control="rules")


def test_reflex_aea_extends_the_swing_knee_and_contact_passes_stance():
    state, _ = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 150], [1, 0])
    state, u = _settle(state, [80, 178, 100, 150], [1, 0])  # R hip beyond its AEA (95 deg)
    assert state.aea[1] == 1.0 and u[3] > 1.0  # swing knee now extends
    state, u = _settle(state, [80, 178, 100, 175], [1, 1])  # R knee straight, R foot down
    assert list(state.stance) == [0.0, 1.0]
    assert u[2] < -1.0 and u[0] > 1.0  # roles swapped: R hip backwards, L hip forwards


def test_the_seeds_role_switch_hands_over_stance_at_touchdown_with_the_knee_still_bent():
    # Right leg swinging past its AEA, its foot down, its knee at 150 deg: the lab code's network waits for the knee
    # to pass 170 deg; role_switch="touchdown" (the seed's "makes contact ... and exchanges its role") does not.
    for role_switch, stance in (("knee_straight", [1.0, 0.0]), ("touchdown", [0.0, 1.0])):
        params = ReflexParams(role_switch=role_switch)
        state, _ = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 150], [1, 0])
        state, _ = _settle(state, [80, 178, 100, 150], [1, 0])  # past the AEA, foot still up: no change yet
        assert list(state.stance) == [1.0, 0.0]
        state, _ = _settle(state, [80, 178, 100, 150], [1, 1], params=params)
        assert list(state.stance) == stance, role_switch
    with pytest.raises(ValueError, match="touchdown"):
        ReflexParams(role_switch="contact")


def test_with_the_seeds_role_switch_the_network_takes_a_landed_leg_as_stance_at_once():
    # In the env (reflex alone, 0.21 m/s belt, 30 s): the time from a foot's touchdown to its leg's ground-contact
    # neuron switching on, measured over every switch. The lab code's network waits ~0.7 s for the filtered knee to
    # pass 170 deg (README, DACBOT: the belt-carried part of the stance falls inside the network's swing).
    def median_delay(role_switch: str) -> float:
        record = ("reflex_stance", "foot_contact")
        run = preset_run("BioLoco/DACBOT-v0", 30.0, controller="reflex", role_switch=role_switch, record=record)
        stance, contact = run.infos["reflex_stance"] > 0.5, run.infos["foot_contact"]
        delays = []
        for step, leg in zip(*np.nonzero(stance[1:] & ~stance[:-1]), strict=True):
            down = step + 1
            while down > 0 and contact[down - 1, leg]:
                down -= 1
            delays.append((step + 1 - down) * run.step_dt)
        return float(np.median(delays[2:]))  # after the start's first steps

    assert median_delay("knee_straight") > 0.5
    assert median_delay("touchdown") < 0.2


def test_reflex_is_paralysed_without_sensor_changes():
    # Frozen angles and no contact: the network settles and the drive stops changing (paper: "paralysed").
    state, u1 = _settle(reflex_initial_state(np.array([85.0, 85.0])), [85, 178, 85, 178], [0, 0], ticks=40)
    state, u2 = _settle(state, [85, 178, 85, 178], [0, 0], ticks=5)
    np.testing.assert_allclose(u1, u2, atol=1e-9)


# ----------------------------------------------------------------------------------- body design hook
def test_a_design_variant_changes_the_model():
    from dataclasses import replace

    from bioloco_gym.envs.base import body_of
    from bioloco_gym.envs.dacbot_model import BipedTorso, DacbotDesign, VoltageMotor

    fast_knee = DacbotDesign(knee_motor=replace(VoltageMotor(), no_load_speed=12.0))
    lifted = DacbotDesign(torso=BipedTorso(support_z_lift=0.02))
    default, knee, frame = (body_of(gym.make("BioLoco/DACBOTBody-v0", design=d)) for d in (None, fast_knee, lifted))
    # Motor gains: MuJoCo's dcmotor stores K/R and K^2/R per actuator; only the knees (1, 3) change.
    changed = ~np.isclose(knee.model.actuator_gainprm[:4, 0], default.model.actuator_gainprm[:4, 0])
    np.testing.assert_array_equal(changed, [False, True, False, True])
    with pytest.raises(ValueError, match="stall torque"):
        VoltageMotor(stall_torque=0.0)
    with pytest.raises(ValueError, match="frame springs"):
        BipedTorso(support_z_stiffness=-1.0)
    z = frame.model.jnt_qposadr[frame.model.joint("root_z").id]
    assert frame.model.qpos_spring[z] == pytest.approx(0.02) and default.model.qpos_spring[z] == 0.0


def test_a_leaning_frame_holds_the_torso_pitched_forward():
    # BipedTorso.support_pitch_lean (the paper's "running posture", a lever of the model card's belt study): the pitch
    # dampers relax at the lean, so the standing torso tips nose down; the default stays upright.
    from bioloco_gym.envs.dacbot_model import BipedTorso, DacbotDesign

    def standing_pitch(design):
        env = gym.make("BioLoco/DACBOTBody-v0", belt_speed=0.0, design=design)
        env.reset(seed=0)
        for _ in range(20):  # 1 s, motors off
            env.step(np.zeros(4, dtype=np.float32))
        pitch = env.unwrapped.pitch
        env.close()
        return pitch

    upright, leaning = standing_pitch(None), standing_pitch(DacbotDesign(torso=BipedTorso(support_pitch_lean=0.2)))
    assert abs(upright) < 0.05 and leaning > 0.1, (upright, leaning)
    for bad in (float("nan"), 1.2):
        with pytest.raises(ValueError, match="support_pitch_lean"):
            BipedTorso(support_pitch_lean=bad)


def test_info_carries_the_foot_reach_and_the_networks_stance_leg():
    env = gym.make("BioLoco/DACBOT-v0", controller="reflex")
    _, info = env.reset(seed=0)
    # Standing on straight legs: both ankles under their hips; the network starts with the left leg in stance.
    np.testing.assert_allclose(info["foot_reach"], 0.0, atol=1e-3)
    np.testing.assert_array_equal(info["reflex_stance"], [1.0, 0.0])
    reach, stance = [], []
    for _ in range(100):  # 5 s of reflex stepping
        _, _, _, _, info = env.step(env.action_space.sample() * 0.0)
        reach.append(info["foot_reach"])
        stance.append(info["reflex_stance"])
    reach, stance = np.array(reach), np.array(stance)
    assert np.ptp(reach[:, 0] - reach[:, 1]) > 0.1  # the legs scissor by more than 10 cm
    assert np.all(stance.sum(axis=1) == 1.0) and len(np.unique(stance[:, 0])) == 2  # one stance leg; it changes


def test_sensor_filter_is_eq_1_and_its_lag_lengthens_the_step():
    # The paper's w_r = 0.8 gives w_i = 0.2 exactly; raw sensors (w_r = 0) switch the legs' roles sooner.
    env = gym.make("BioLoco/DACBOT-v0")
    assert (env.get_wrapper_attr("angle_filter").recurrent, env.get_wrapper_attr("angle_filter").input_weight) == (
        0.8,
        0.2,
    )
    paper = dacbot_run(50.0, controller="reflex").gait_between(30.0, 50.0)
    raw = dacbot_run(50.0, controller="reflex", sensor_filter=0.0).gait_between(30.0, 50.0)
    assert all(paper.stepping) and all(raw.stepping)
    assert raw.period < 0.9 * paper.period  # measured 1.95 s against 2.30 s


def test_cpg_frequency_is_read_only_within_the_run():
    from bioloco_gym.claims.dacbot import cpg_hz

    run = dacbot_run(2.0)
    assert np.allclose(cpg_hz(run, run.step_dt), 0.8)  # after the first step: the CPGs' start, ~0.77 Hz in the paper
    for t in (0.0, 2.5):  # before the first step's end (an index of -1 read the last step), after the run
        with pytest.raises(ValueError, match="must lie in"):
            cpg_hz(run, t)


def test_a_claims_run_takes_a_schedule_given_as_a_list():
    # A belt schedule as a list (as gym.make takes it) cannot be a cache key: the run is made afresh, not refused.
    listed = dacbot_run(2.0, belt_speed=[(0.0, 0.21), (1.0, 0.3)])
    as_tuple = dacbot_run(2.0, belt_speed=((0.0, 0.21), (1.0, 0.3)))
    np.testing.assert_array_equal(listed.x_velocity, as_tuple.x_velocity)
    assert dacbot_run(2.0, belt_speed=((0.0, 0.21), (1.0, 0.3))) is as_tuple  # hashable arguments: cached
    assert dacbot_run(2.0, belt_speed=[(0.0, 0.21), (1.0, 0.3)]) is not listed
