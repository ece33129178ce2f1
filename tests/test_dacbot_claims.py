"""The DACBOT paper's headline claims (seed 002), each with its mechanism switched off where one exists.

Runs use the preset ``dacbot_ras2020`` on the 0.21 m/s belt unless stated; gait metrics come from the foot
switches (``info["foot_contact_samples"]``) with DACBOT's contact debounce, CPG frequencies from ``info["cpg"]``.
Measures and runs: :mod:`bioloco_gym.claims.dacbot`.
"""

import numpy as np
import pytest

from bioloco_gym.analysis.criteria import alternates
from bioloco_gym.analysis.oscillators import oscillator_phases
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.dacbot import (
    BELT,
    BELT_CHANGE,
    DISTURBANCE,
    DISTURBED_SEEDS,
    NEIGHBOURHOOD,
    belt_change_response,
    cpg_hz,
    dacbot_run,
    flight_share,
    leg_step_hz,
    speed_over_belt,
    stance_slip,
    start_kwargs,
    stepping_hz,
)
from bioloco_gym.envs.dacbot_model import BELT_ADAPTIVE_DESIGN


# ------------------------------------------------------------------------------------------- reflex alone
def test_reflex_walks_alternating_on_the_belt_for_60_s():
    run = dacbot_run(60.0, controller="reflex")
    assert not run.fallen and run.duration == pytest.approx(60.0)
    report = run.gait_between(40.0, 60.0)
    assert alternates(report), report
    # Speed over the belt (ground speed plus belt speed), as the issue asks; with the support frame holding
    # the hips over the belt this is the belt speed by construction (model card, choice 1).
    assert abs(speed_over_belt(run) - BELT) <= 0.2 * BELT


@pytest.mark.parametrize("controller", ["reflex", "adaptive"])
def test_the_gait_holds_from_a_disturbed_start(controller):
    # The body started a little off (``reset_noise_scale``: joints and velocities by up to 0.01 rad, rad/s): the same
    # alternating gait at the same 2.3 s stride (seeds 0-1; the adaptive CPGs learn 0.438-0.439 Hz).
    run = dacbot_run(60.0, controller=controller, reset_noise_scale=DISTURBANCE)
    assert not run.fallen and alternates(run.gait_between(40.0, 60.0))


@pytest.mark.parametrize("gain, aea", NEIGHBOURHOOD)
def test_reflex_gait_holds_across_parameters(gain, aea):
    run = dacbot_run(60.0, values=(("motor_gain", gain), ("aea_threshold", aea)), controller="reflex")
    assert not run.fallen
    assert alternates(run.gait_between(40.0, 60.0)), (gain, aea)


def test_reflex_is_paralysed_after_sensor_failure():
    run = dacbot_run(60.0, controller="reflex", sensor_failure_time=30.0)
    assert all(run.gait_between(10.0, 30.0).stepping)
    assert not any(run.gait_between(40.0, 60.0).stepping)


def test_the_feet_stay_on_the_belt_with_brief_flights_that_grow_on_the_faster_belt():
    # Section 3.1.2: at 0.37 m/s "there were small periods during which the two feet did not touch the ground", so on
    # the slower belt the robot walks with a foot on the belt nearly all the time. Measured: both feet off 3.8 % of the
    # time at 0.21 m/s, 8.6 % at 0.37 m/s. The searched body of the belt test below hangs in its frame with both feet
    # off half the time on either belt (model card, "Belt speed and the body").
    slow, fast = (flight_share(dacbot_run(60.0, controller="reflex", belt_speed=belt)) for belt in (BELT, 0.37))
    assert slow < 0.1 and fast > slow, (slow, fast)
    searched = flight_share(dacbot_run(60.0, controller="reflex", design=BELT_ADAPTIVE_DESIGN))
    assert searched > 0.4, searched


def test_walking_legs_carry_the_body_over_the_belt_where_paralysed_ones_are_dragged():
    # The frame fixes the torso's speed over the belt, so walking shows in the feet: a stepping stance foot moves
    # with the belt part of the time, a paralysed one is dragged at the full belt speed. (Measured 0.17 vs 0.21:
    # the legs carry the body at only ~0.04 m/s, a gap the README states.)
    walking = stance_slip(dacbot_run(60.0, controller="reflex"))
    dragged = stance_slip(dacbot_run(60.0, controller="reflex", feedback=False))  # paralysed from the start
    assert dragged == pytest.approx(BELT, rel=0.1)
    assert walking < 0.9 * dragged


# ------------------------------------------------------------------------------------ adaptive controller
def test_cpgs_start_in_phase_and_learn_the_stepping_rhythm_within_45_s():
    run = dacbot_run(60.0)
    start = run.cpg[0]
    assert np.allclose(start[0, :2], start[1, :2])  # in phase
    assert np.allclose(start[:, 2], 0.8, atol=0.05)  # ~0.77 Hz in the paper
    stepping = stepping_hz(run.gait_between(30.0, 60.0))
    learned = run.cpg[int(45.0 / run.step_dt) :, :, 2]
    assert np.all(np.abs(learned - stepping) <= 0.1 * stepping), (stepping, learned[[0, -1]])
    # The left and right CPGs end half a cycle apart, although nothing couples them.
    phases = oscillator_phases(run.cpg[-100:, :, :2])
    lag = np.mod(phases[:, 1] - phases[:, 0], 1.0)
    assert np.all(np.abs(lag - 0.5) <= 0.1), lag[[0, -1]]


def test_without_learning_the_cpgs_keep_their_own_frequency():
    run = dacbot_run(60.0, values=(("learning_rate", 0.0),))
    assert np.allclose(cpg_hz(run, 60.0), 0.8, atol=0.01)
    stepping = stepping_hz(run.gait_between(30.0, 60.0))
    assert np.all(np.abs(cpg_hz(run, 60.0) - stepping) > 0.1 * stepping)


def test_after_sensor_failure_the_cpgs_keep_it_walking_for_30_s():
    run = dacbot_run(145.0, sensor_failure_time=110.0)
    assert not run.fallen and run.duration == pytest.approx(145.0)
    driving = run.infos["driving"]
    after = slice(int(112.0 / run.step_dt), None)
    assert np.all(driving[after] == "cpg") and np.all(driving[: int(110.0 / run.step_dt)] == "reflex")
    report = run.gait_between(112.0, 145.0)
    assert alternates(report), report


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, DACBOT): on the 0.37 m/s belt the reflex steps more slowly (0.435 -> 0.417 Hz) "
    "and the CPGs follow it down (0.44 -> 0.42 Hz, settled within 10 s); in the paper the cadence rises, 0.45 -> "
    "0.53 Hz. Here the stance hip is swept by its motor to the rear stop, not carried by the belt; only a minority "
    "of bodies (27 of 200 in scripts/dacbot_body_search.py) let the cadence rise, e.g. BELT_ADAPTIVE_DESIGN (below), "
    "and nearly all of them hang in the frame with both feet off the belt much of the time (1 of 35 that fly under "
    "20 % of the time rise; the paper's robot walks with its feet on the belt); on damped soles a few fast-knee "
    "bodies rise with their feet on the belt, most with Theta_A lowered to 85-92 deg; at the preset's 95 deg 6 of 380 "
    "walkers rise x1.05-1.09 and their CPGs at most x1.085, none also settling within 2 % (soles_preset search); with "
    "the seed's role switch (role_switch='touchdown') 25 of 91 grounded random bodies rise (6 of 76 of the same bodies "
    "under the lab's switch), carried by the belt up to ~0.25 m/s and then jumping to a flat 0.8-1.0 Hz, and the "
    "default body steps at 0.87 -> 0.77 Hz (touchdown_switch); past the jump the landed foot slides and the "
    "switch's knee threshold sets the cadence, and the paper's 0.53 Hz at 0.37 m/s needs 35 cm of belt a stance "
    "against the leg's 22 cm stroke (knee_threshold)",
)
def test_faster_belt_raises_the_cpg_frequency_within_10_s():
    slow, settled, spread = belt_change_response(dacbot_run(100.0, belt_speed=BELT_CHANGE))
    assert np.all(settled > 1.05 * slow)
    assert np.all(spread < 0.02)


@pytest.mark.parametrize("seed", (None, *DISTURBED_SEEDS))
def test_in_the_belt_adaptive_body_the_cpgs_speed_up_with_the_belt(seed):
    # The same network and preset in the searched body of the model card (weak, slow hips; a frame that carries part
    # of the weight): there the reflex cadence follows the belt and the CPGs learn it, from the exact start (measured
    # x1.15, 0.486 -> 0.557 Hz) and from disturbed ones (seeds 0-3: x1.11-1.15, settled at 0.557-0.559 Hz, the
    # stepping on the faster belt 0.555 Hz). Their peak-to-peak spread after 72 s, 1.1-3.3 %, straddles the 2 % bound
    # above (the per-step frequency ripples +-1-2 % within a stride), so the rise and the rhythm it settles on are
    # asserted here, not the spread.
    run = dacbot_run(100.0, belt_speed=BELT_CHANGE, design=BELT_ADAPTIVE_DESIGN, **start_kwargs(seed))
    slow, settled, _ = belt_change_response(run)
    assert np.all(settled > 1.1 * slow), (slow, settled)
    fast_stepping = stepping_hz(run.gait_between(80.0, 100.0))
    assert np.all(np.abs(settled - fast_stepping) < 0.02 * fast_stepping), (settled, fast_stepping)


# ------------------------------------------------------------------------------------------- asymmetries
def _both_legs_step_at_one_frequency(run: Rollout) -> None:
    assert not run.fallen and run.duration == pytest.approx(60.0)
    report = run.gait_between(30.0, 60.0)
    assert all(report.stepping), report
    hz = leg_step_hz(run)
    assert abs(hz[0] - hz[1]) <= 0.05 * np.mean(hz), hz


@pytest.mark.parametrize("side", ["left", "right"])
def test_walks_with_a_weighted_leg(side):
    mass = (0.197, 0.0) if side == "left" else (0.0, 0.197)
    _both_legs_step_at_one_frequency(dacbot_run(60.0, added_mass=mass))


@pytest.mark.parametrize("side", ["left", "right"])
def test_walks_with_an_elastic_band_on_one_leg(side):
    band = (39.4, 0.0) if side == "left" else (0.0, 39.4)
    _both_legs_step_at_one_frequency(dacbot_run(60.0, elastic_band=band))
