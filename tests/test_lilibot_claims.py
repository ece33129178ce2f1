"""The Lilibot paper's headline claims (seed 004), each switched off to show the mechanism is the cause."""

import gymnasium as gym
import numpy as np
import pytest

import bioloco_gym
from bioloco_gym.analysis.criteria import is_trot
from bioloco_gym.bench.rollout import rollout
from bioloco_gym.claims.lilibot import (
    cpg_phase_drift,
    lilibot_run,
    push_deflection_deg,
    push_run,
    specific_resistance_of,
    tilt_run,
)
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS

ORIENTATIONS = sorted(LEG_CONFIGS)


@pytest.mark.parametrize("leg_config", ORIENTATIONS)
def test_trot_emerges_from_in_phase_start(leg_config):
    run, report = lilibot_run(leg_config=leg_config)
    assert not run.fallen
    assert is_trot(report), report
    assert run.distance > 0.3  # walks forward: > 1.5 cm/s over 20 s


@pytest.mark.parametrize("leg_config", ORIENTATIONS)
def test_trot_settles_within_ten_seconds(leg_config):
    run, report = lilibot_run(leg_config=leg_config)
    assert is_trot(report)
    # converged_at: phases within 0.1 cycles of their final (trot) values from then on.
    assert report.converged_at is not None and report.converged_at <= 10.0, report


@pytest.mark.parametrize("leg_config", ORIENTATIONS)
def test_trot_emerges_from_random_phases_for_at_least_five_seeds(leg_config):
    trotting = []
    for seed in range(6):
        run, report = lilibot_run(leg_config=leg_config, cpg_init="random", seed=seed)
        trotting.append(is_trot(report) and not run.fallen and run.distance > 0.3)
    assert sum(trotting) >= 5, trotting


@pytest.mark.parametrize("leg_config", ORIENTATIONS)
def test_without_grf_feedback_cpgs_stay_in_phase_and_no_trot(leg_config):
    run, report = lilibot_run(leg_config=leg_config, feedback=False)
    assert not is_trot(report)
    assert cpg_phase_drift(run) < 0.02  # the in-phase start is kept


@pytest.mark.parametrize("leg_config", ORIENTATIONS)
def test_trot_emerges_from_a_disturbed_body_start(leg_config):
    # The body started a little off its exact posture (``reset_noise_scale``: joints and velocities by up to 0.01 rad,
    # rad/s), the CPGs in phase as in the paper: the trot still emerges (seeds 0-1 settle at 5.6-10.6 s).
    run, report = lilibot_run(leg_config=leg_config, reset_noise_scale=0.01)
    assert not run.fallen and is_trot(report), report
    # Mechanism off: no trot from the same start without the GRF feedback.
    _, unfed = lilibot_run(leg_config=leg_config, reset_noise_scale=0.01, feedback=False)
    assert not is_trot(unfed), unfed


@pytest.mark.parametrize("seed", range(4))
def test_keeps_trotting_with_the_paper_payload(seed):
    # The issue's payload claim on the default env (all-elbow); the paper: "with a payload of approximately
    # 1.25 kg, Lilibot can walk". Every orientation is the stricter test below.
    run, report = lilibot_run(seed=seed, payload_kg=1.25)
    assert not run.fallen
    assert is_trot(report), report
    assert run.distance > 0.3


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README): with 1.25 kg on the trunk all four orientations keep walking without a fall; "
    "all-elbow and inward trot, but all-knee and outward walk (fore-hind phase 0.134 / 0.216 cycles off the "
    "trot, tolerance 0.12)",
)
def test_trot_with_paper_payload_in_every_orientation():
    for leg_config in ORIENTATIONS:
        run, report = lilibot_run(leg_config=leg_config, payload_kg=1.25)
        assert not run.fallen
        assert is_trot(report), (leg_config, report)


def test_vestibular_reflex_levels_body_on_tilting_plane():
    pitch, roll, run = tilt_run(vestibular=True)
    assert not run.fallen
    assert abs(pitch) < 3.0 and abs(roll) < 3.0


def test_without_vestibular_reflex_body_follows_plane():
    pitch, roll, run = tilt_run(vestibular=False)
    assert abs(pitch - 10.0) < 1.5 and abs(roll - 10.0) < 1.5


def test_compliant_legs_yield_to_a_hand_push_and_return():
    # Section 3.2 (Fig. 10): the standing robot, CPG and reflex outputs zero, pushed from 3 s to 8.2 s (20 N down on
    # the trunk, a fill-in): the compliant servos let the legs give (measured 2.1 deg at the most-loaded joint) and
    # bring them back once the push ends (0.002 deg left after 3.8 s).
    run = push_run(compliant=True)
    assert not run.fallen
    give, left = push_deflection_deg(run)
    assert give > 1.0 and left < 0.05 * give, (give, left)
    # Mechanism off: the "highly stiff position control" the paper compares it with hardly gives (0.12 deg).
    stiff_give, _ = push_deflection_deg(push_run(compliant=False))
    assert stiff_give < 0.2 * give, (stiff_give, give)


def test_the_trot_needs_the_compliant_servos():
    # A property of this model the README states (the paper: leg compliance is part of what makes its locomotion
    # adaptive): with the stiff position control no orientation trots (measured 0.17-0.25 cycles off the trot).
    for leg_config in ORIENTATIONS:
        run, report = lilibot_run(leg_config=leg_config, compliant=False)
        assert all(report.stepping) and not is_trot(report), (leg_config, report)


def test_specific_resistance_is_finite_for_every_orientation():
    for leg_config in ORIENTATIONS:
        run, _ = lilibot_run(leg_config=leg_config)
        assert 0.5 < specific_resistance_of(run) < 500.0


def test_knee_current_grf_estimate_tracks_foot_load():
    # Eqs. 1-4: the estimate from the knee current is high in stance and near zero in swing.
    env = gym.make("BioLoco/Lilibot-v0")
    run = rollout(env, bioloco_gym.hand_tuned(env), 20.0, seed=0, record=("foot_force", "grf_knee_current"))
    force, estimate = run.infos["foot_force"][100:], run.infos["grf_knee_current"][100:]
    loaded, unloaded = estimate[force > 5.0], estimate[force < 0.5]
    assert loaded.mean() > 0.2 and unloaded.mean() < 0.5 * loaded.mean()
    assert np.all((estimate >= 0) & (estimate <= 1.2))  # f_limit = 1.2
