"""UBot's claims (seed 003), each beside its mechanism switched off: the trot network, obstacle avoidance, attitude
adjustment and the flexor reflex (section V, Table II)."""

import numpy as np
import pytest

from bioloco_gym.analysis.criteria import is_trot
from bioloco_gym.claims.runs import crossed, furthest_x
from bioloco_gym.claims.ubot import (
    COURSE_MARKS,
    COURSE_S,
    STEP_CLEARED_X,
    STEP_SEEDS,
    WALL_CLEARED_X,
    course_run,
    course_times,
    cpg_lags,
    onto_the_step,
    ramp_pitch,
    speed,
    step_runs,
    ubot_run,
    with_and_without,
)
from bioloco_gym.envs.ubot_body import SLOPE_COURSE

SEEDS = (0, 1, 2, 3)


@pytest.mark.parametrize("seed", SEEDS)
def test_the_trot_network_walks_the_robot_in_a_trot_from_a_random_start(seed):
    # Section III.C, Fig. 8: the trot network's four coupled oscillators, started from a seeded random state, lock
    # into the trot, and the feet follow it.
    run, gait = ubot_run(seed)
    assert not run.fallen
    assert is_trot(gait) and gait.label == "trot", gait
    lags = cpg_lags(run)
    assert np.abs(lags - [0.5, 0.5, 0.0]).max() < 0.05 or np.abs(lags - [0.5, 0.5, 1.0]).max() < 0.05, lags
    assert speed(run) > 0.15


def test_without_the_networks_connections_the_robot_does_not_walk():
    # The mechanism off: the same oscillators uncoupled keep their random starting phases; no seed walks.
    runs = [ubot_run(seed, network="uncoupled") for seed in SEEDS]
    assert all(gait.label != "trot" for _, gait in runs)
    assert all(abs(speed(run)) < 0.06 for run, _ in runs)


@pytest.mark.parametrize("seed", SEEDS)
def test_the_infrared_sensors_turn_the_robot_round_the_wall(seed):
    # Section IV.C, Table II: an obstacle ahead is avoided by turning (S_turn into the oscillators). Without the
    # obstacle-avoidance neuron the robot walks into the wall and stays there.
    with_it, without = with_and_without(seed, "obstacle", "obstacle_avoidance")
    assert crossed(with_it, WALL_CLEARED_X), furthest_x(with_it)
    assert not crossed(without, WALL_CLEARED_X) and furthest_x(without) < WALL_CLEARED_X - 0.25


@pytest.mark.parametrize("seed", SEEDS)
def test_the_pose_neuron_carries_the_robot_over_the_hill_with_its_torso_levelled(seed):
    # Section IV.B, Table II: on a slope "front low back high" uphill and "front high back low" downhill. On the 15
    # degree ramps the torso stays about 5 degrees more level than the ramp, and the robot crosses the hill.
    run, _ = with_and_without(seed, "slope", "pose_reflex")
    up, down = ramp_pitch(run)
    assert crossed(run, SLOPE_COURSE["flat"]), furthest_x(run)
    assert up < 12.0 and down > -14.0, (up, down)


def test_without_the_pose_neuron_the_torso_lies_along_the_ramps():
    # The mechanism off: the torso pitches as steeply as the 15 degree ramps or more (measured 16-18 degrees up, 16-17
    # down, at both timesteps). Two of the four seeds also tip over at the shipped timestep, none at half of it: a
    # result at a threshold, so not asserted (README, "Timestep convergence").
    for seed in SEEDS:
        run = with_and_without(seed, "slope", "pose_reflex")[1]
        up, down = ramp_pitch(run)
        assert up > 15.0 or run.fallen, up
        assert not crossed(run, SLOPE_COURSE["flat"]) or down < -15.0, down


def test_the_flexor_reflex_is_what_carries_the_robot_up_the_step():
    # Section IV.A, Table II: at the step the front switch's touch lifts the leg over it; the whole network runs, as
    # on the paper's course. Measured over STEP_SEEDS: with the reflex 12 of 12 get onto the 40 mm step, none falls;
    # without it 9 of 12 stop with the hind feet against its face (torso x 0.66-0.70 m) and 3 climb it anyway.
    with_it = step_runs()
    without = step_runs(flexor_reflex=False)
    assert onto_the_step(with_it) == len(STEP_SEEDS) and not any(run.fallen for run in with_it)
    assert onto_the_step(without) <= len(STEP_SEEDS) // 3
    # What lifts them is mostly the hind legs' reflex: their units fired in 10 of the 12 runs (the fore legs climb on
    # the gait; with the reflex on the hind legs alone 12 of 12 get up, on the fore legs alone 5: scratch, model card).
    assert sum(np.max(run.infos["reflex"][:, 2:]) > 0.0 for run in with_it) >= 2 * len(STEP_SEEDS) // 3


def test_a_higher_step_is_climbed_only_with_the_flexor_reflex():
    # What the reflex adds to what the gait climbs, at a step 10 mm higher than the course's. Measured over
    # STEP_SEEDS (bioloco claims ubot): with the reflex 6 of 12 get onto the 50 mm step (4 fall at its face), without
    # it none (2 fall); the same counts on MuJoCo 4.1 and 4.2, though which seeds climb differs between them (the runs
    # part where the feet meet the edge). At 30 mm the gait alone climbs in 12 of 12.
    with_it = step_runs(step_height=0.05)
    without = step_runs(step_height=0.05, flexor_reflex=False)
    assert onto_the_step(with_it) >= len(STEP_SEEDS) // 4
    assert onto_the_step(without) <= 1


@pytest.mark.xfail(
    strict=True,
    reason="known gap (model card, 'Status'): without the pose neuron the gait alone climbs the 40 mm step (4 of 4 "
    "seeds, furthest x 3.1-4.9 m), and with the reflex's straight lift only 1 of 4 does (the hind feet rise but stay "
    "below the edge, torso x 0.58-0.64 m): the reflex is needed, and suffices, only with the whole network, whose pose "
    "neuron straightens the hind knees as the fore legs climb.",
)
def test_without_the_pose_neuron_the_flexor_reflex_is_what_carries_the_robot_up_the_step():
    # The same claim with the pose neuron off: the flexor reflex against the gait alone.
    for seed in SEEDS:
        with_it, without = with_and_without(seed, "step", "flexor_reflex", pose_reflex=False)
        assert crossed(with_it, STEP_CLEARED_X)
        assert not crossed(without, STEP_CLEARED_X)


def test_the_flexor_reflex_fires_at_the_step_and_lifts_only_the_legs_that_touched():
    # The reflex's mechanism, apart from the claim about what it achieves: at the step the fore legs' front switches
    # fire and their flexor units rise to Delta h (0.5 rad); on flat ground no unit leaves zero.
    step, _ = ubot_run(0, terrain="step")
    flat, _ = ubot_run(0)
    at_step = np.max(step.infos["reflex"], axis=0)
    assert np.all(at_step[:2] == pytest.approx(0.5)), at_step
    assert not np.any(flat.infos["reflex"])


@pytest.mark.xfail(
    strict=True,
    reason="known gap (model card, 'Status'): over the course (the step, the 15 degree hill and the wall in a row, "
    "120 s) the whole network gets past all three in 3 of 4 seeds (the wall behind it at 44.6-50.0 s); seed 3 "
    "stalls on the ramp up (furthest x 2.59 m). Without feedback all 4 cross the step and the hill and stop at the "
    "wall (4.47-4.57 m).",
)
def test_the_whole_network_crosses_the_whole_course():
    # Section V, Figs. 13-14: the robot crosses the course autonomously, each feature by its reflex.
    for seed in SEEDS:
        run = course_run(seed)
        assert not run.fallen and all(t < COURSE_S for t in course_times(run).values()), course_times(run)


def test_without_feedback_the_course_ends_at_the_wall():
    # The sensory neurons off: the gait alone climbs the step and the hill (the two gaps above) and walks into the
    # wall, where it stays; the infrared sensors are what gets a robot past it.
    for seed in SEEDS:
        run = course_run(seed, feedback=False)
        times = course_times(run)
        assert times["hill"] < COURSE_S and not times["wall"] < COURSE_S, times
        assert COURSE_MARKS["wall"] - 0.5 < furthest_x(run) < COURSE_MARKS["wall"], furthest_x(run)
