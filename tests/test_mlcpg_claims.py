"""The ML-CPG quadruped paper's claims (seed 001), each with its mechanism switched off."""

import gymnasium as gym
import numpy as np
import pytest

from bioloco_gym.analysis.criteria import is_trot
from bioloco_gym.claims.mlcpg import (
    PAPER_SPEED,
    crossed_the_hill,
    hill_run,
    limit_cycle_spread,
    mlcpg_run,
    speed,
)
from bioloco_gym.claims.runs import furthest_x
from bioloco_gym.neural.mlcpg import EQ16_POSTURAL_SIGNS


@pytest.mark.parametrize("seed", [0, 1])
def test_a_trot_emerges_on_flat_ground_at_the_papers_speed(seed):
    # Section 4.1: "the robot moves forward on a flat surface with a forward velocity of 0.15 m/s".
    run, gait = mlcpg_run(seed)
    assert not run.fallen
    assert is_trot(gait) and gait.label == "trot", gait
    assert abs(speed(run) - PAPER_SPEED) < 0.2 * PAPER_SPEED, speed(run)


def test_the_torso_settles_on_a_limit_cycle():
    # Fig. 13: roll, pitch and yaw phase trajectories converge to a periodic attractor. Here: the torso passes
    # through the same roll and pitch at every left fore touchdown, within a fifth of each angle's range.
    run, _ = mlcpg_run(0)
    spread = limit_cycle_spread(run)
    assert spread["roll"] < 0.2 and spread["pitch"] < 0.2, spread


def test_without_sensory_feedback_the_robot_does_not_step():
    # The mechanism off: the Hopfield layers have no rhythm of their own, so without the contact and joint inputs
    # nothing starts a step.
    run, gait = mlcpg_run(0, seconds=10.0, feedback=False)
    assert gait.label == "no_stepping", gait
    assert abs(run.distance) < 0.05


@pytest.mark.xfail(
    strict=True,
    reason="known gap (model card, 'Gap, the slope'): with the postural reflex (k_p 0.4) the robot falls sideways at "
    "the foot of the 12 degree ramp in 4 of 4 seeds (furthest x 1.24-1.27 m; also k_p 0.2 and 0.6), and without it "
    "it crosses the hill in 4 of 4 (90 s), slowly uphill; the paper: without the reflex it slips, with it it walks. "
    "Of six readings of eq. 16's signs (postural_signs; scripts/mlcpg_reflex_readings.py) two cross and four fall, "
    "and none is needed, since the robot without the reflex crosses",
)
def test_the_postural_reflex_carries_the_robot_over_the_hill():
    with_reflex = [hill_run(s) for s in (0, 1)]
    without = [hill_run(s, postural_reflex=False) for s in (0, 1)]
    assert all(crossed_the_hill(r) for r in with_reflex), [furthest_x(r) for r in with_reflex]
    assert not any(crossed_the_hill(r) for r in without), [furthest_x(r) for r in without]


def test_bad_controller_keywords_raise_value_errors():
    with pytest.raises(ValueError, match="contact_filter"):
        gym.make("BioLoco/MLCPGQuadruped-v0", contact_filter=1.0)
    with pytest.raises(ValueError, match="flat"):
        gym.make("BioLoco/MLCPGQuadruped-v0", terrain="ice")
    with pytest.raises(ValueError, match="postural_reflex"):
        gym.make("BioLoco/MLCPGQuadruped-v0", postural_reflex="yes")
    with pytest.raises(ValueError, match=r"fore hip, hind hip, fore knee, hind knee"):
        gym.make("BioLoco/MLCPGQuadruped-v0", postural_signs=(1.0, -1.0))
    with pytest.raises(ValueError, match=r"postural_signs \(hind knee\)"):
        gym.make("BioLoco/MLCPGQuadruped-v0", postural_signs=(1.0, -1.0, 1.0, -2.0))


def test_the_postural_signs_choose_the_reading_of_eq_16():
    # The reflex acts only through its signs: all four at 0 is the reflex off, and another reading of them moves the
    # robot differently on the ramp (reached at 8-10 s).
    seconds = 15.0
    off = hill_run(0, postural_reflex=False)
    zero = mlcpg_run(0, seconds=seconds, terrain="slope", postural_signs=(0.0, 0.0, 0.0, 0.0))[0]
    default = mlcpg_run(0, seconds=seconds, terrain="slope", postural_signs=EQ16_POSTURAL_SIGNS)[0]
    knees = mlcpg_run(0, seconds=seconds, terrain="slope", postural_signs=(0.0, 0.0, 1.0, -1.0))[0]
    steps = len(zero.infos["torso_x"])
    np.testing.assert_array_equal(zero.infos["torso_x"], off.infos["torso_x"][:steps])
    np.testing.assert_array_equal(default.infos["torso_x"], hill_run(0).infos["torso_x"][:steps])
    assert not np.array_equal(default.infos["pitch"], knees.infos["pitch"])
    assert not np.array_equal(knees.infos["pitch"], zero.infos["pitch"])
