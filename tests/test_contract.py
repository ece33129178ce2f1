"""ARCHITECTURE.md section 3, over every registered id."""

import pickle
import sys
import warnings

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from helpers import keywords_of
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import bioloco_gym
from bioloco_gym.controllers.base import controller_of
from bioloco_gym.envs.base import body_of
from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS

ALL_IDS = sorted({**CONTROLLER_ENVS, **BODY_ENVS})


def _rollout(env, n=30, seed=3):
    """Moderate random actions; the episode is reset when it ends, so every run has n + 1 entries."""
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(0)
    trace = [obs]
    for _ in range(n):
        obs, reward, terminated, truncated, info = env.step(0.3 * rng.uniform(-1, 1, env.action_space.shape))
        trace.append(np.append(obs, reward))
        if terminated or truncated:
            obs, _ = env.reset()
    return trace


#: The one checker warning the README lists: a controller env *is* a wrapper over its body env.
WRAPPED_WARNING = "is different from the unwrapped version"


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_gymnasium_checker(env_id):
    env = gym.make(env_id)
    # The controller wrapper, below gym.make's own wrappers; a body env's own class.
    target = controller_of(env) if env_id in CONTROLLER_ENVS else env.unwrapped
    assert target is not None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gym_check_env(target, skip_render_check=True)
    unexpected = [str(w.message) for w in caught if WRAPPED_WARNING not in str(w.message)]
    assert not unexpected


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_sb3_checker(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check_env(gym.make(env_id), warn=True)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_same_seed_same_rollout(env_id):
    a, b = _rollout(gym.make(env_id)), _rollout(gym.make(env_id))
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_pickle_round_trip_continues_identically(env_id):
    # Mid-episode (neural state, filters, sensor-noise generator and all) and for many steps, under changing actions:
    # what a checkpoint or a SubprocVecEnv worker relies on.
    env = gym.make(env_id)
    env.reset(seed=1)
    rng = np.random.default_rng(0)
    for _ in range(30):
        env.step(rng.uniform(-1, 1, env.action_space.shape))
    clone = pickle.loads(pickle.dumps(env))
    for _ in range(40):
        action = rng.uniform(-1, 1, env.action_space.shape)
        (obs, reward, *_), (clone_obs, clone_reward, *_) = env.step(action), clone.step(action)
        np.testing.assert_array_equal(obs, clone_obs)
        assert reward == clone_reward


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_extreme_actions_keep_the_physics_stable(env_id):
    # What an RL agent explores first: every parameter (or command) at its bound, and random bang-bang switching
    # between the bounds. The robot may fall (an episode end), but MuJoCo must not go unstable.
    env = gym.make(env_id)
    n, rng = env.action_space.shape[0], np.random.default_rng(0)
    for pattern in ("high", "low", "bang-bang"):
        env.reset(seed=0)
        for i in range(100):
            action = {"high": np.ones(n), "low": -np.ones(n)}.get(pattern, rng.choice([-1.0, 1.0], n))
            obs, reward, terminated, truncated, info = env.step(action)
            assert not info["physics_unstable"], (pattern, i)
            assert np.isfinite(obs).all() and np.isfinite(reward)
            if terminated or truncated:
                env.reset(seed=i)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_nan_action_raises(env_id):
    env = gym.make(env_id)
    env.reset(seed=0)
    action = np.zeros(env.action_space.shape)
    action[0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        env.step(action)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_info_contract(env_id):
    env = gym.make(env_id)
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.zeros(env.action_space.shape))
    legs = env.unwrapped.leg_names
    assert info["foot_contact"].dtype == bool and info["foot_contact"].shape == (len(legs),)
    assert np.isfinite(info["x_velocity"]) and info["power"] > 0
    assert info["fallen"] in (True, False)
    if env_id in CONTROLLER_ENVS:
        # One row per leg's oscillator: its outputs (and, where the controller learns one, its frequency).
        cpg = np.asarray(info["cpg"])
        assert cpg.ndim == 2 and cpg.shape[0] == len(legs) and cpg.shape[1] >= 2 and np.isfinite(cpg).all()
        names = env.get_wrapper_attr("param_names")
        assert len(names) == env.action_space.shape[0]


@pytest.mark.parametrize("target_speed", [None, 0.1])
@pytest.mark.parametrize("env_id", ALL_IDS)
def test_reward_is_weighted_sum_of_terms(env_id, target_speed):
    env = gym.make(env_id, target_speed=target_speed)
    env.reset(seed=0)
    weights = env.unwrapped.reward_weights
    for _ in range(5):
        _, reward, _, _, info = env.step(env.action_space.sample())
        terms = {k[len("reward_") :]: v for k, v in info.items() if k.startswith("reward_")}
        assert ("speed_tracking" in terms) == (target_speed is not None)
        assert terms and reward == pytest.approx(sum(weights[k] * v for k, v in terms.items()))


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_no_constant_observation_element(env_id):
    env = gym.make(env_id)
    trace = np.array([t[: env.observation_space.shape[0]] for t in _rollout(env, n=60)])
    constant = np.flatnonzero(np.ptp(trace, axis=0) == 0)
    # Event sensors (an obstacle's switch, a range sensor) are declared by the body and tested in their own scenes.
    unexplained = sorted(set(constant.tolist()) - set(env.unwrapped.event_observations))
    assert not unexplained, f"constant observation indices {unexplained}"


def test_bad_leg_config_lists_valid_names():
    with pytest.raises(ValueError) as err:
        gym.make("BioLoco/Lilibot-v0", leg_config="sideways")
    for name in ("all_elbow", "all_knee", "outward", "inward"):
        assert name in str(err.value)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        ({"terrain": "ice"}, "tilt_plane"),
        ({"cpg_init": "zero"}, "in_phase"),
        ({"payload_kg": 2.0}, "1.25"),
        ({"render_mode": "video"}, "rgb_array"),
        ({"grf_source": "magic"}, "knee_current"),
        ({"leg_cfg": "inward"}, "leg_config"),
    ],
)
def test_bad_kwargs_raise_value_error(kwargs, needle):
    with pytest.raises(ValueError, match=needle):
        gym.make("BioLoco/Lilibot-v0", **kwargs)


@pytest.mark.parametrize(
    "env_id, kwargs, needle",
    [
        ("BioLoco/DACBOT-v0", {"controller": "cpg_only"}, "adaptive"),
        ("BioLoco/DACBOT-v0", {"belt_speed": -0.2}, "belt_speed"),
        ("BioLoco/DACBOT-v0", {"belt_speed": [(0.0, 0.2), (5.0, -0.1)]}, "speeds >= 0"),
        ("BioLoco/DACBOT-v0", {"sensor_failure_time": -1.0}, "sensor_failure_time"),
        ("BioLoco/DACBOT-v0", {"sensor_filter": 1.0}, "sensor_filter"),
        ("BioLoco/DACBOT-v0", {"added_mass": (-0.1, 0.0)}, "added_mass"),
        ("BioLoco/PneumaticQuadruped-v0", {"coupling": "medium"}, "weak"),
        ("BioLoco/PneumaticQuadruped-v0", {"motor_map": "paper"}, "paper_touchdown"),
        ("BioLoco/PneumaticQuadruped-v0", {"cpg_init": "random"}, "perturbed"),
        ("BioLoco/PneumaticQuadruped-v0", {"feedback_gate": "extensor"}, "foot_and_extensor"),
        ("BioLoco/PneumaticQuadruped-v0", {"belt_speed": [(0.0, 1.0), (0.0, 0.5)]}, "strictly rising"),
        ("BioLoco/PneumaticQuadruped-v0", {"grf_noise_n": -1.0}, "grf_noise_n"),
        ("BioLoco/DACBOT-v0", {"terrain": "flat"}, "treadmill"),
        ("BioLoco/PneumaticQuadruped-v0", {"terrain": "slope"}, "treadmill"),
        ("BioLoco/DACBOTBody-v0", {"terrain": "tilt_plane"}, "treadmill"),
    ],
)
def test_bad_kwargs_of_the_other_robots_raise_value_error(env_id, kwargs, needle):
    with pytest.raises(ValueError, match=needle):
        gym.make(env_id, **kwargs)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_every_keyword_turns_a_value_of_the_wrong_kind_into_a_value_error_that_names_it(env_id):
    # Not a TypeError from deep inside the model builder, and not silently taken (a string "False" for a switch
    # is truthy and would switch the mechanism on).
    keywords = keywords_of(env_id)
    assert len(keywords) >= 8
    for keyword in keywords:
        for wrong in ("junk", [1.0, 2.0, 3.0], float("nan"), {"a": 1}):
            with pytest.raises(ValueError, match=keyword):
                gym.make(env_id, **{keyword: wrong})


def test_coupling_kwarg_chooses_the_papers_network_for_hand_tuned():
    weak = bioloco_gym.hand_tuned(gym.make("BioLoco/PneumaticQuadruped-v0"))
    strong = bioloco_gym.hand_tuned(gym.make("BioLoco/PneumaticQuadruped-v0", coupling="strong"))
    assert (weak.preset.values["alpha"], weak.preset.values["beta"]) == (-0.02, 0.02)
    assert (strong.preset.values["alpha"], strong.preset.values["beta"]) == (-0.1, 0.1)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_every_env_takes_the_common_terrain_keyword(env_id):
    # ARCHITECTURE.md section 3: ``terrain`` names a scene for every robot; the default scene is the first one.
    body = body_of(gym.make(env_id))
    assert body.terrains
    for terrain in body.terrains:
        assert type(body_of(gym.make(env_id, terrain=terrain))) is type(body)
    with pytest.raises(ValueError, match=body.terrains[0]):
        gym.make(env_id, terrain="lava")


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_every_env_takes_a_design_value_of_its_own_robot(env_id):
    # The body's free modelling choices are one frozen dataclass; its default is the shipped model.
    import dataclasses

    body = body_of(gym.make(env_id))
    design = type(body.design)
    assert dataclasses.is_dataclass(design) and design.__dataclass_params__.frozen
    same = body_of(gym.make(env_id, design=design()))
    assert same.model.nbody == body.model.nbody and np.array_equal(same.model.body_mass, body.model.body_mass)
    with pytest.raises(ValueError, match=design.__name__):
        gym.make(env_id, design={"mass": 1.0})
    # By name too (a config file or a command line's JSON holds strings, not dataclasses): "default" is the shipped
    # model, every other name its module's design of that name, and an unknown name is refused with the valid ones.
    named = sys.modules[design.__module__].DESIGNS
    assert named["default"] == design() and body_of(gym.make(env_id, design="default")).design == design()
    for name, value in named.items():
        assert body_of(gym.make(env_id, design=name)).design is value
    with pytest.raises(ValueError, match=r"one of \['default'"):
        gym.make(env_id, design="stiffer")


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_reset_noise_scale_disturbs_the_start_by_the_seed_and_only_within_its_bounds(env_id):
    # A symmetric model stays exactly symmetric unless something breaks it; the start disturbance is the
    # imperfect robot. It moves hinge angles and joint velocities by at most the scale, repeats with the seed,
    # and leaves the default start untouched.
    plain = body_of(gym.make(env_id))
    plain.reset(seed=0)
    start_qpos, start_qvel = plain.data.qpos.copy(), plain.data.qvel.copy()
    scale = 0.01
    env = gym.make(env_id, reset_noise_scale=scale)
    body = body_of(env)
    env.reset(seed=4)
    qpos, qvel = body.data.qpos.copy(), body.data.qvel.copy()
    hinges = body.model.jnt_qposadr[body.model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE]
    assert np.abs(qpos - start_qpos).max() <= scale + 1e-12 and np.abs(qvel - start_qvel).max() <= scale + 1e-12
    assert np.abs(qpos[hinges] - start_qpos[hinges]).min() > 0  # every hinge moved (a draw of exactly 0 aside)
    env.reset(seed=4)
    np.testing.assert_array_equal(body.data.qpos, qpos)
    env.reset(seed=5)
    assert not np.array_equal(body.data.qpos, qpos)
    for bad in (-0.1, float("nan"), "small"):
        with pytest.raises(ValueError, match="reset_noise_scale"):
            gym.make(env_id, reset_noise_scale=bad)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_push_acts_on_the_trunk_inside_its_window_only(env_id):
    # Every body's ``push`` keyword: a force on the trunk from start_s for duration_s, in whole control ticks. Before
    # the window the run is the unpushed one bit for bit; inside it the force is on (and moves the robot); after it the
    # force is off again.
    plain = gym.make(env_id)
    dt = body_of(plain).dt
    start, duration, force = 2 * dt, 3 * dt, (0.0, 0.0, -30.0)
    pushed = gym.make(env_id, push=(start, duration, force))
    body = body_of(pushed)
    action = np.zeros(plain.action_space.shape)
    plain.reset(seed=0)
    pushed.reset(seed=0)
    applied = []
    for _ in range(2):
        plain.step(action)
        pushed.step(action)
    np.testing.assert_array_equal(body.data.qpos, body_of(plain).data.qpos)
    for _ in range(5):
        pushed.step(action)
        plain.step(action)
        applied.append(body.data.xfrc_applied[body._push_body, :3].copy())
    np.testing.assert_array_equal(applied[:3], [force] * 3)
    np.testing.assert_array_equal(applied[3:], np.zeros((2, 3)))
    assert not np.array_equal(body.data.qpos, body_of(plain).data.qpos)
    for bad in ((-1.0, 1.0, force), (1.0, 0.0, force), (1.0, 1.0, (0.0, 0.0))):
        with pytest.raises(ValueError, match="push"):
            gym.make(env_id, push=bad)


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_unknown_keyword_is_a_value_error_listing_valid_ones(env_id):
    with pytest.raises(ValueError, match="render_mode"):
        gym.make(env_id, no_such_option=1)


def test_make_without_import_prefix():
    env = gym.make("bioloco_gym:BioLoco/Lilibot-v0")
    assert env.action_space.shape == (5,)


@pytest.mark.parametrize("env_id", sorted(CONTROLLER_ENVS))
def test_hand_tuned_has_sb3_predict_and_cites_sources(env_id):
    env = gym.make(env_id)
    policy = bioloco_gym.hand_tuned(env)
    obs, _ = env.reset(seed=0)
    action, state = policy.predict(obs, state=None, episode_start=None, deterministic=True)
    assert action.shape == env.action_space.shape and state is None
    assert set(policy.preset.sources) == set(env.get_wrapper_attr("param_names"))
    assert all(len(source) > 10 for source in policy.preset.sources.values())
    batch, _ = policy.predict(np.stack([obs, obs]))
    assert batch.shape == (2, *env.action_space.shape)


def test_hand_tuned_overrides_replace_only_the_named_values():
    env = gym.make("BioLoco/DACBOT-v0")
    params = env.get_wrapper_attr("params")
    paper = bioloco_gym.hand_tuned(env)
    varied = bioloco_gym.hand_tuned(env, {"motor_gain": 2.1})
    names = list(env.get_wrapper_attr("param_names"))
    changed = np.flatnonzero(varied.action != paper.action)
    assert [names[i] for i in changed] == ["motor_gain"]
    assert varied.action[changed[0]] == params.to_action({**paper.preset.values, "motor_gain": 2.1})[changed[0]]
    assert dict(varied.overrides) == {"motor_gain": 2.1} and dict(paper.overrides) == {}
    assert varied.preset is paper.preset  # the published preset stays as it is


@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"no_such_parameter": 1.0}, "motor_gain"),
        ({"motor_gain": float("nan")}, "motor_gain"),
        ({"motor_gain": 1e6}, "outside"),
    ],
)
def test_hand_tuned_refuses_bad_overrides(overrides, message):
    with pytest.raises(ValueError, match=message):
        bioloco_gym.hand_tuned(gym.make("BioLoco/DACBOT-v0"), overrides)


def test_hand_tuned_refuses_body_env():
    with pytest.raises(ValueError, match="Lilibot-v0"):
        bioloco_gym.hand_tuned(gym.make("BioLoco/LilibotBody-v0"))


def test_feedback_false_changes_only_gamma():
    on, off = gym.make("BioLoco/Lilibot-v0"), gym.make("BioLoco/Lilibot-v0", feedback=False)
    for env in (on, off):
        env.reset(seed=0)
    action = bioloco_gym.hand_tuned(on).action
    _, _, _, _, info_on = on.step(action)
    _, _, _, _, info_off = off.step(action)
    assert info_on["controller_params"] == info_off["controller_params"]
    assert not np.array_equal(info_on["cpg"], info_off["cpg"])  # only the feedback differs


@pytest.mark.parametrize("env_id", ALL_IDS)
@pytest.mark.parametrize("steps_before", [0, 5])
def test_unstable_physics_ends_episode_with_finite_observation(env_id, steps_before):
    env = gym.make(env_id)
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape)
    for _ in range(steps_before):
        env.step(zero)
    env.unwrapped.data.qvel[:] = 1e12  # blow the simulation up
    obs, _, terminated, _, info = env.step(zero)
    assert terminated and info["physics_unstable"]
    assert np.all(np.isfinite(obs))


@pytest.mark.parametrize(
    "env_id, at_threshold",
    [
        ("BioLoco/LilibotBody-v0", False),
        ("BioLoco/DACBOTBody-v0", False),
        ("BioLoco/MLCPGQuadrupedBody-v0", False),
        ("BioLoco/PneumaticQuadrupedBody-v0", True),  # the seed: stance at >= 5 N
    ],
)
def test_force_sensing_feet_switch_at_their_threshold(env_id, at_threshold):
    from bioloco_gym.envs.base import ForceSensingBodyEnv

    env = gym.make(env_id)
    env.reset(seed=0)
    body = env.unwrapped
    assert isinstance(body, ForceSensingBodyEnv)
    threshold, legs = body.contact_threshold_n, len(body.leg_names)
    # One row per reading, the same on every leg: just below, at, just above the threshold, and a negative (noisy) one.
    readings = np.array([threshold - 1e-9, threshold, threshold + 1e-9, -1.0])
    contacts = body._contacts_from_samples(np.repeat(readings[:, None], legs, axis=1))
    assert contacts.tolist() == [[flag] * legs for flag in (False, at_threshold, True, False)]
    for _ in range(5):
        _, _, _, _, info = env.step(np.zeros(env.action_space.shape))
        # The tick's reading, clipped at 0, is what the switch compares; info reports the same flags.
        assert np.all(body.foot_force >= 0.0)
        expected = body.foot_force >= threshold if at_threshold else body.foot_force > threshold
        assert np.array_equal(info["foot_contact"], expected)
    env.close()


def test_human_rendering_without_a_display_is_a_value_error_at_make(monkeypatch):
    # MuJoCo's viewer ends the process where GLFW finds no display; the env asks GLFW first and raises instead.
    glfw = pytest.importorskip("glfw")
    monkeypatch.setattr(glfw, "init", lambda: False)
    with pytest.raises(ValueError, match="rgb_array"):
        gym.make("BioLoco/DACBOT-v0", render_mode="human")
    monkeypatch.setattr(glfw, "init", lambda: True)
    env = gym.make("BioLoco/DACBOT-v0", render_mode="human")  # a display: the window opens at the first frame
    assert env.unwrapped.render_mode == "human"
    env.close()  # no frame was drawn, so no window to close
