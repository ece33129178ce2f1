"""UBot's parts (seed 003): the two-output Kimura oscillator (eq. 2), the motor neurons (eqs. 3-5), the sensory
neurons of section IV, and the modular body with its sensors."""

import pickle

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from bioloco_gym import hand_tuned
from bioloco_gym.analysis.oscillators import crossing_phase_lags
from bioloco_gym.envs.base import load_scene
from bioloco_gym.envs.ubot_body import COURSE, OBSTACLE_COURSE, SLOPE_COURSE, STEP_COURSE, UBotBodyEnv
from bioloco_gym.envs.ubot_model import LEG_NAMES, UBotDesign, robot_xml, standing_height
from bioloco_gym.neural.kimura import (
    TROT_WEIGHTS,
    KimuraNetwork,
    KimuraParams,
    euler_reference,
    initial_state,
    kimura_step,
    outputs,
    turn_drive,
)
from bioloco_gym.neural.ubot_motor import (
    FLEXOR_HIP_WEIGHTS,
    HIP_OFFSET,
    KNEE_OFFSET,
    FlexorReflexParams,
    completely_blocked,
    flexor_reflex_rest,
    flexor_reflex_step,
    joint_targets,
    knee_gate,
    turn_signal,
)

PARAMS = KimuraParams()
TROT = np.array([0.5, 0.5, 0.0])  # RF, LH, RH after LF


def _network_lags(coupling: float, seed: int, seconds: float = 20.0, **kwargs) -> np.ndarray:
    u, v = initial_state(4, np.random.default_rng(seed))
    ys = []
    for _ in range(int(seconds / 0.01)):
        u, v = kimura_step(u, v, PARAMS, tonic=1.0, coupling=coupling, weights=TROT_WEIGHTS, duration=0.01, **kwargs)
        ys.append(outputs(u, PARAMS)[0])
    return crossing_phase_lags(np.array(ys)[-500:], 0.01)[1:]


def _cyclic_error(lags: np.ndarray, target: np.ndarray) -> float:
    d = np.abs(lags - target) % 1.0
    return float(np.minimum(d, 1.0 - d).max())


# ------------------------------------------------------------------------------------------------- oscillator
def test_one_oscillator_alone_oscillates_and_its_j10_output_stays_still():
    # Eq. 2 with Matsuoka's condition: a limit cycle without any input but the tonic one; m'1 = m'2 = 0 keeps J10 at 0.
    u, v = initial_state(1)
    trace, j10 = [], []
    for _ in range(300):
        u, v = kimura_step(u, v, PARAMS, tonic=1.0, coupling=0.0, weights=np.zeros((1, 1)), duration=0.01)
        out, out_j10 = outputs(u, PARAMS)
        trace.append(out[0])
        j10.append(out_j10[0])
    late = np.array(trace[100:])
    assert np.ptp(late) > 0.8 and np.all(np.array(j10) == 0.0)
    crossings = np.flatnonzero((late[:-1] < late.mean()) & (late[1:] >= late.mean()))
    assert 0.4 < np.mean(np.diff(crossings)) * 0.01 < 0.8  # T_r 40 ms, T_a 0.3 s: a ~0.57 s cycle


def test_the_step_is_pure_and_batched_over_envs():
    u, v = initial_state(4, np.random.default_rng(0))
    u0, v0 = u.copy(), v.copy()
    one = kimura_step(u, v, PARAMS, tonic=1.0, coupling=0.1, weights=TROT_WEIGHTS, duration=0.05)
    assert np.array_equal(u, u0) and np.array_equal(v, v0)
    batch = kimura_step(
        np.stack([u, u]), np.stack([v, v]), PARAMS, tonic=1.0, coupling=0.1, weights=TROT_WEIGHTS, duration=0.05
    )
    np.testing.assert_allclose(batch[0][1], one[0])


def test_the_in_place_network_follows_the_pure_step_through_a_coupling_change_and_a_pickle():
    # The controller's KimuraNetwork must integrate exactly as kimura_step does, rebuild its matrix when the coupling
    # changes (a learned policy changes it every tick), and keep one buffer for its state views after a copy.
    u, v = initial_state(4, np.random.default_rng(1))
    network = KimuraNetwork(PARAMS, TROT_WEIGHTS)
    network.set_state(u, v)
    drive = turn_drive(1.0, 0.3)
    for coupling, duration in [(0.1, 0.05), (0.0, 0.02), (0.25, 0.03)]:
        u, v = kimura_step(
            u, v, PARAMS, tonic=1.1, coupling=coupling, weights=TROT_WEIGHTS, drive=drive, duration=duration
        )
        network.advance(tonic=1.1, coupling=coupling, drive=drive, duration=duration)
        assert np.array_equal(network.u, u) and np.array_equal(network.v, v)
    copy = pickle.loads(pickle.dumps(network))
    for net in (network, copy):
        net.advance(tonic=1.1, coupling=0.25, duration=0.05)
    assert np.array_equal(copy.u, network.u) and not np.array_equal(copy.u, u)
    with pytest.raises(ValueError, match="multiple of dt"):
        network.advance(tonic=1.0, coupling=0.1, duration=0.0105)


@pytest.mark.parametrize("seed", range(5))
def test_the_trot_network_reaches_a_trot_from_any_start(seed):
    # Fig. 8: four oscillators "connected in a fully symmetrical manner" give the trot's phase interlock.
    assert _cyclic_error(_network_lags(0.1, seed), TROT) < 0.05


def test_uncoupled_oscillators_keep_whatever_phases_they_started_with():
    # The mechanism off (a = 0): the same oscillators settle to no common pattern; their starts decide.
    lags = np.array([_network_lags(0.0, seed) for seed in range(5)])
    assert max(_cyclic_error(row, TROT) for row in lags) > 0.15
    assert np.ptp(lags[:, 0]) > 0.2


def test_the_turn_input_raises_one_sides_amplitude_and_lowers_the_others():
    # Section IV.C: lambda S_turn into the left oscillators and -lambda S_turn into the right ones.
    drive = turn_drive(-1.0, 0.5)  # S_turn = -1: turn left
    assert np.array_equal(np.sign(drive), [-1, 1, -1, 1])
    u, v = initial_state(4, np.random.default_rng(0))
    ys = []
    for _ in range(1500):
        u, v = kimura_step(u, v, PARAMS, tonic=1.0, coupling=0.1, weights=TROT_WEIGHTS, drive=drive, duration=0.01)
        ys.append(outputs(u, PARAMS)[0])
    amplitude = np.ptp(np.array(ys)[-500:], axis=0)
    assert amplitude[1] > 1.3 * amplitude[0] and amplitude[3] > 1.3 * amplitude[2]


@pytest.mark.parametrize(
    "kwargs",
    [
        {"mutual_inhibition": 5.0},  # above 1 + beta: no oscillation
        {"m1_j10": 1.0, "m2_j10": 0.0},  # J10 would move against J00 (eq. 1)
        {"m1_j10": 1.0, "m2_j10": 2.0},  # J10 moving, but with another ratio than J00
        {"dt": 0.02},
    ],
)
def test_oscillator_parameters_that_break_the_paper_raise(kwargs):
    with pytest.raises(ValueError):
        KimuraParams(**kwargs)


# ---------------------------------------------------------------------------------------------- motor neurons
def test_the_knee_gate_of_eq_3():
    y = np.array([0.5, -0.5, 0.5, -0.5])
    dy = np.array([0.1, 0.1, -0.1, -0.1])
    assert np.array_equal(knee_gate(y, dy), [-1.0, 1.0, 0.0, 0.0])


def test_the_knee_lifts_only_while_the_output_rises_and_the_ankle_keeps_the_foot_parallel():
    y = np.full(4, 0.4)
    rising = joint_targets(y, np.full(4, 0.1), hip_gain=0.4, knee_gain=1.0)
    falling = joint_targets(y, np.full(4, -0.1), hip_gain=0.4, knee_gain=1.0)
    assert np.allclose(falling[1], KNEE_OFFSET)  # stance: the knee at its offset
    assert np.all(np.abs(rising[1]) > np.abs(KNEE_OFFSET))  # swing: every knee flexes further
    for hip, knee, ankle in (rising, falling):
        assert np.allclose(hip + knee + ankle, 0.0)  # eq. 5: the foot parallel to the torso
    assert np.allclose(rising[0], HIP_OFFSET + 0.16)  # eq. 4: a_h y + offset_h
    # The flexor reflex changes the swing only: in stance the legs keep their offsets whatever its output.
    lifted = joint_targets(y, np.full(4, -0.1), hip_gain=0.4, knee_gain=1.0, knee_reflex=0.5, hip_reflex=0.5)
    assert np.allclose(lifted[1], KNEE_OFFSET) and np.allclose(lifted[0], falling[0])
    swinging = joint_targets(y, np.full(4, 0.1), hip_gain=0.4, knee_gain=1.0, knee_reflex=0.5)
    assert np.allclose(np.abs(swinging[1]) - np.abs(rising[1]), 0.5)


def test_the_straight_flexor_lift_raises_each_ankle_straight_towards_its_hip():
    # The default lift rule: the hip turns back by half the knee's extra flexion, so on the model (links of one module
    # edge each) the hip-to-ankle line keeps its direction and shortens; the "forward" rule swings the fore feet ahead.
    env = UBotBodyEnv()
    model, data = env.model, env.data
    hips = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{leg}_hip") for leg in LEG_NAMES]
    ankles = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{leg}_ankle") for leg in LEG_NAMES]
    y, rising = np.full(4, -0.3), np.full(4, 0.1)  # in swing

    def hip_to_ankle(rule: str | None) -> np.ndarray:
        lift = 0.0 if rule is None else 0.5
        weights = 0.0 if rule is None else FLEXOR_HIP_WEIGHTS[rule]
        hip, knee, ankle = joint_targets(
            y, rising, hip_gain=0.4, knee_gain=1.0, knee_reflex=lift, hip_reflex=weights * lift
        )
        data.qpos[env._qpos_idx[0::2]] = np.column_stack([hip, knee, ankle]).ravel()
        mujoco.mj_kinematics(model, data)
        return data.xpos[ankles] - data.xpos[hips]

    def heading(d: np.ndarray) -> np.ndarray:
        return np.arctan2(d[:, 0], -d[:, 2])  # the hip-to-ankle line's angle from straight down, + forward

    before, straight, forward = hip_to_ankle(None), hip_to_ankle("straight"), hip_to_ankle("forward")
    np.testing.assert_allclose(heading(straight), heading(before), atol=1e-9)
    assert np.all(np.linalg.norm(straight, axis=1) < np.linalg.norm(before, axis=1) - 0.01)  # the leg shortened
    assert np.all(forward[:2, 0] > straight[:2, 0] + 0.02)  # fore feet ahead


def test_the_pose_neuron_lowers_the_front_and_raises_the_back_uphill():
    # Table I: front knee -1.047 - K_k S_slope (more flexed), back knee 1.047 - K_k S_slope (straighter).
    flat = joint_targets(np.zeros(4), np.zeros(4), hip_gain=0.4, knee_gain=1.0)
    uphill = joint_targets(
        np.zeros(4),
        np.zeros(4),
        hip_gain=0.4,
        knee_gain=1.0,
        slope_signal=0.2,
        slope_hip_gain=1.0,
        slope_knee_gain=2.0,
    )
    design = UBotDesign()
    height = [
        [standing_height(design, hip, knee) for hip, knee in zip(pose[0], pose[1], strict=True)]
        for pose in (flat, uphill)
    ]
    assert height[1][0] < height[0][0] - 0.01 and height[1][2] > height[0][2]  # front lower, back higher


def test_the_flexor_reflex_rises_by_a_cubic_holds_and_comes_down_after_t_without_a_touch():
    params = FlexorReflexParams(rise_time=0.2, hold_time=0.5)
    state = flexor_reflex_rest()
    touch = np.array([True, False, False, False])
    state, out = flexor_reflex_step(state, touch, 1.0, 0.6, params)
    assert out[0] == 0.0
    state, half = flexor_reflex_step(state, ~touch & touch, 1.1, 0.6, params)
    assert half[0] == pytest.approx(0.3) and np.all(half[1:] == 0.0)  # the cubic's midpoint
    state, up = flexor_reflex_step(state, ~touch & touch, 1.45, 0.6, params)
    assert up[0] == pytest.approx(0.6)  # held while T has not passed since the touch
    state, down_start = flexor_reflex_step(state, ~touch & touch, 1.5, 0.6, params)
    state, down = flexor_reflex_step(state, ~touch & touch, 1.7, 0.6, params)
    assert down_start[0] == pytest.approx(0.6) and down[0] == pytest.approx(0.0)


def test_the_obstacle_avoidance_neuron_follows_the_seeds_rules():
    # Section IV.C: B alone or B with C: turn left (-1); T with B: turn right (+1); nothing: straight on.
    assert turn_signal(False, True, False) == -1.0
    assert turn_signal(False, True, True) == -1.0
    assert turn_signal(True, True, False) == 1.0
    assert turn_signal(False, False, False) == 0.0
    assert completely_blocked(True, True, True) and not completely_blocked(True, True, False)


# ------------------------------------------------------------------------------------------------------ body
def test_the_body_starts_in_the_posture_the_motor_neurons_hold_at_rest():
    # The body's standing pose and the controller's offsets are both Table I's, kept apart so the body has no neural
    # code; they must agree, or every episode would start with a jump to the controller's posture.
    env = UBotBodyEnv()
    env.reset(seed=0)
    j00 = env.joint_positions.reshape(4, 3, 2)[:, :, 0]  # legs x (hip, knee, ankle) x (J00, J10)
    at_rest = joint_targets(np.zeros(4), np.zeros(4), hip_gain=0.4, knee_gain=1.0)  # y = 0: eq. 4's offsets
    np.testing.assert_allclose(j00, np.stack(at_rest, axis=1), rtol=0, atol=1e-12)
    assert np.abs(j00[:, :2]).min() > 0.2  # a bent posture, not every joint at zero


@pytest.mark.parametrize("scene", ["flat", "step", "slope", "obstacle", "course"])
def test_the_ubot_quadruped_is_sixteen_modules_and_stands_without_warnings(scene):
    # Section II: 16 modules, two joints each from -90 to 90 degrees; three modules a leg.
    model = load_scene("ubot", scene, robot_xml())
    design = UBotDesign()
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    assert model.body_subtreemass[torso] == pytest.approx(16 * design.module.mass)
    assert model.nu == 24 and model.njnt == 1 + 24
    assert np.allclose(model.jnt_range[1:], [[-np.pi / 2, np.pi / 2]] * 24)
    env = UBotBodyEnv(terrain=scene)
    env.reset(seed=0)
    standing = env.joint_positions.copy()  # the walking posture of Table I
    for _ in range(20):
        env.begin_step()
        for _ in range(env.clock.ticks_per_step):
            env.tick(standing)
        _, _, terminated, _, info = env.finish_step()
    assert not terminated and info["foot_contact"].all()
    assert sum(env.data.warning[w].number for w in range(len(env.data.warning))) == 0
    assert env.data.xpos[torso, 2] > 0.8 * standing_height(design)


def test_a_j10_target_against_its_j00_target_is_held_at_zero():
    # Eq. 1: alpha_J10 alpha_J00 >= 0, the module's two halves never turn to opposite sides.
    ctrl = np.zeros(24)
    ctrl[0], ctrl[1] = 0.5, -0.3  # LF hip: J00 forward, J10 to the right: not allowed
    ctrl[2], ctrl[3] = 0.5, 0.3  # LF knee: both positive: allowed
    held = UBotBodyEnv.module_limits(ctrl)
    assert held[1] == 0.0 and held[3] == 0.3 and ctrl[1] == -0.3


def test_the_ankle_front_switch_reads_the_step_and_the_foot_switch_the_ground():
    # Section IV.A: "the collision information is obtained through the touch switch at the front of the ankle joint
    # module". Walking into the step without the reflex, a fore leg's front switch fires; on flat ground none does.
    step = gym.make("BioLoco/UBot-v0", terrain="step", flexor_reflex=False, pose_reflex=False)
    flat = gym.make("BioLoco/UBot-v0", flexor_reflex=False, pose_reflex=False)
    for env, fires in ((step, True), (flat, False)):
        policy = hand_tuned(env)
        obs, _ = env.reset(seed=0)
        front = []
        for _ in range(200):
            obs, *_, info = env.step(policy.predict(obs)[0])
            front.append(info["front_switch"].copy())
        front = np.array(front)
        assert front[:, :2].any() == fires, env
        assert not front[:, 2:].any() or fires
        assert info["foot_contact"].any()


def test_step_height_sets_the_step_scenes_step_and_nothing_else():
    step_top = {}
    for height in (None, 0.03, 0.06):
        env = UBotBodyEnv(terrain="step", step_height=height)
        step = mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_GEOM, "step")
        step_top[height] = env.model.geom_pos[step, 2] + env.model.geom_size[step, 2]
    assert step_top == pytest.approx({None: STEP_COURSE["height"], 0.03: 0.03, 0.06: 0.06})
    with pytest.raises(ValueError, match="terrain='step'"):
        UBotBodyEnv(terrain="flat", step_height=0.03)
    with pytest.raises(ValueError, match="step_height"):
        UBotBodyEnv(terrain="step", step_height=0.2)


def test_the_infrared_sensors_see_the_wall_ahead_and_nothing_on_open_ground():
    env = UBotBodyEnv(terrain="obstacle")
    env.reset(seed=0)
    assert np.all(env.infrared == env.design.infrared_range)
    env.data.qpos[0] = OBSTACLE_COURSE["face"] - 0.16 - 0.2  # the head's front 0.2 m from the wall
    mujoco.mj_forward(env.model, env.data)
    left, ahead, right = env.infrared
    assert ahead == pytest.approx(0.2, abs=0.005) and left == env.design.infrared_range  # the way on is to the left
    assert right == pytest.approx(0.2 / np.cos(np.radians(67.5)), abs=0.01)  # C, 67.5 degrees right, meets the wall


def test_tilted_infrared_beams_rise_by_their_pitch_and_meet_the_wall_further_along():
    # UBotDesign(infrared_pitch=...): the beams tilt up from the head's front face (a study keyword; level by default).
    pitch = np.radians(10.0)
    env = UBotBodyEnv(terrain="obstacle", design=UBotDesign(infrared_pitch=pitch))
    env.reset(seed=0)
    env.data.qpos[0] = OBSTACLE_COURSE["face"] - 0.16 - 0.2  # the head's front 0.2 m from the wall, as above
    mujoco.mj_forward(env.model, env.data)
    beam = env.data.site_xmat[mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_SITE, "ir_B")].reshape(3, 3)[:, 2]
    assert beam[2] == pytest.approx(np.sin(pitch), abs=0.01)  # the torso stands level
    assert env.infrared[1] == pytest.approx(0.2 / np.cos(pitch), abs=0.005)
    with pytest.raises(ValueError, match="infrared_pitch"):
        UBotDesign(infrared_pitch=-0.1)


def test_the_accelerometer_reads_the_tilt_of_gravity_as_the_robot_stands():
    # Section IV.B: the acceleration sensor judges the tilt angle. Gravity turned 10 degrees backwards is a 10 degree
    # uphill under the standing robot (it stands on its feet's friction); the filtered reading's tilt is 10 degrees.
    env = UBotBodyEnv(terrain="flat")
    angle = np.radians(10.0)
    env.model.opt.gravity[:] = (-9.81 * np.sin(angle), 0.0, -9.81 * np.cos(angle))
    env.reset(seed=0)
    standing = env.joint_positions.copy()
    readings = []
    for _ in range(20):
        env.begin_step()
        for _ in range(env.clock.ticks_per_step):
            env.tick(standing)
            readings.append(env.acceleration.copy())
        env.finish_step()
    ax, _, az = np.mean(readings[50:], axis=0)
    assert np.degrees(np.arctan2(ax, az)) == pytest.approx(10.0, abs=0.5)


def test_the_scenes_are_the_courses_the_body_env_names():
    def top_at(model, data, x: float) -> float:
        geomid = np.zeros(1, dtype=np.int32)
        return 2.0 - mujoco.mj_ray(
            model, data, np.array([x, 0.0, 2.0]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid
        )

    model = load_scene("ubot", "slope", robot_xml())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert top_at(model, data, SLOPE_COURSE["ramp_up"] - 0.05) == pytest.approx(0.0, abs=1e-3)
    assert top_at(model, data, SLOPE_COURSE["ramp_up"] + 0.4) == pytest.approx(0.4 * np.tan(np.radians(15)), abs=2e-3)
    assert top_at(model, data, SLOPE_COURSE["plateau"] + 0.25) == pytest.approx(SLOPE_COURSE["height"], abs=2e-3)
    assert top_at(model, data, SLOPE_COURSE["flat"] + 0.05) == pytest.approx(0.0, abs=1e-3)
    model = load_scene("ubot", "step", robot_xml())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert top_at(model, data, STEP_COURSE["face"] - 0.01) == pytest.approx(0.0, abs=1e-3)
    assert top_at(model, data, STEP_COURSE["face"] + 0.01) == pytest.approx(STEP_COURSE["height"], abs=1e-3)
    model = load_scene("ubot", "course", robot_xml())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    for x, height in (
        (COURSE["step_face"] + 0.01, STEP_COURSE["height"]),
        (COURSE["step_end"] + 0.01, 0.0),
        (COURSE["ramp_up"] - 0.05, 0.0),
        (COURSE["plateau"] + 0.25, SLOPE_COURSE["height"]),
        (COURSE["flat"] + 0.05, 0.0),
    ):
        assert top_at(model, data, x) == pytest.approx(height, abs=2e-3), x
    geomid = np.zeros(1, dtype=np.int32)
    to_wall = mujoco.mj_ray(
        model, data, np.array([COURSE["flat"] + 0.1, 0.0, 0.1]), np.array([1.0, 0.0, 0.0]), None, 1, -1, geomid
    )
    assert COURSE["flat"] + 0.1 + to_wall == pytest.approx(COURSE["wall"], abs=1e-3)


def test_every_leg_is_named_in_the_contract_order():
    assert LEG_NAMES == ("LF", "RF", "LH", "RH")


@pytest.mark.parametrize("network", ["trot", "asymmetric"])
def test_the_fused_update_is_eq_2_term_by_term(network):
    # kimura_step folds eq. 2's linear terms into one matrix; the reference writes every term out. The trot network
    # is symmetric, so a random one (rows receiving) checks that the matrix is not transposed.
    rng = np.random.default_rng(3)
    weights = TROT_WEIGHTS if network == "trot" else rng.uniform(-1.0, 1.0, (4, 4)) * (1.0 - np.eye(4))
    u, v = rng.uniform(-0.5, 1.0, (4, 2)), rng.uniform(0.0, 0.5, (4, 2))
    drive = turn_drive(-1.0, 0.4)
    fast = kimura_step(u, v, PARAMS, tonic=1.2, coupling=0.15, weights=weights, drive=drive, duration=0.05)
    ref = (u, v)
    for _ in range(50):
        ref = euler_reference(*ref, PARAMS, tonic=1.2, coupling=0.15, weights=weights, drive=drive)
    np.testing.assert_allclose(fast[0], ref[0], atol=1e-12)
    np.testing.assert_allclose(fast[1], ref[1], atol=1e-12)


@pytest.mark.parametrize(("terrain", "indices"), [("step", range(31, 35)), ("obstacle", range(35, 38))])
def test_the_event_observations_read_their_events_in_their_scenes(terrain, indices):
    # The contract's no-constant-observation test exempts these elements on open ground (event_observations); in
    # the scene made for them each changes: the ankle-front switches at the step, the infrared ranges at the wall.
    env = gym.make("BioLoco/UBot-v0", terrain=terrain)
    assert set(indices) <= set(env.unwrapped.event_observations)
    policy = hand_tuned(env)
    obs, _ = env.reset(seed=0)
    trace = []
    for _ in range(300):
        obs, *_ = env.step(policy.predict(obs)[0])
        trace.append(obs[list(indices)])
    moved = np.ptp(np.array(trace), axis=0) > 0
    # At the step the fore legs' switches; at the wall B (ahead) and C (right, where the wall runs on).
    assert moved[:2].all() if terrain == "step" else moved[1:].all(), moved
