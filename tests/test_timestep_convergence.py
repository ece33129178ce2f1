"""The emergent gaits are the robots', not the integrator's: each headline gait holds at half the physics timestep.

``timestep_divisor=2`` halves every body's timestep and doubles its substeps per sample, every other clock the same
(README, "Timestep convergence", where the results that sit at a threshold and move are listed).
"""

import numpy as np
import pytest

from bioloco_gym.analysis.criteria import TROT, alternates, is_pace, is_pronk, is_trot
from bioloco_gym.claims import dacbot, lilibot, mlcpg, pneumatic, ubot
from bioloco_gym.claims.runs import crossed
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS

HALF = {"timestep_divisor": 2}


@pytest.mark.parametrize("leg_config", sorted(LEG_CONFIGS))
def test_lilibot_trot_emerges_at_half_the_timestep_and_not_without_feedback(leg_config):
    shipped, report = lilibot.lilibot_run(leg_config=leg_config)
    run, half = lilibot.lilibot_run(leg_config=leg_config, **HALF)
    assert not run.fallen and is_trot(half), half
    # The pattern itself is converged: measured within 0.005 cycles of the shipped step's in every orientation.
    assert abs(TROT.deviation(half.relative_phase) - TROT.deviation(report.relative_phase)) < 0.01
    _, unfed = lilibot.lilibot_run(leg_config=leg_config, feedback=False, **HALF)
    assert not any(unfed.stepping), unfed


def test_dacbot_reflex_and_cpgs_repeat_at_half_the_timestep():
    shipped = dacbot.stepping_hz(dacbot.dacbot_run(60.0, controller="reflex").gait_between(40.0, 60.0))
    reflex = dacbot.dacbot_run(60.0, controller="reflex", **HALF)
    report = reflex.gait_between(40.0, 60.0)
    assert not reflex.fallen and alternates(report), report
    assert dacbot.stepping_hz(report) == pytest.approx(shipped, rel=0.01)
    adaptive = dacbot.dacbot_run(60.0, **HALF)
    stepping = dacbot.stepping_hz(adaptive.gait_between(30.0, 60.0))
    assert np.all(np.abs(dacbot.cpg_hz(adaptive, 60.0) - stepping) <= 0.1 * stepping)


def test_pneumatic_pronk_and_pace_hold_at_half_the_timestep():
    run, pronk = pneumatic.pneumatic_run(feedback=False, belt_speed=1.0, **HALF)
    assert not run.fallen and is_pronk(pronk), pronk
    assert pronk.period == pytest.approx(pneumatic.OWN_CYCLE_S, rel=0.1)
    run, pace = pneumatic.pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75, **HALF)
    assert not run.fallen and is_pace(pace), pace
    assert pneumatic.roll_period_s(run) == pytest.approx(pace.period, rel=0.1)


def test_mlcpg_trot_holds_at_half_the_timestep():
    shipped, report = mlcpg.mlcpg_run(0)
    run, half = mlcpg.mlcpg_run(0, **HALF)
    assert not run.fallen and is_trot(half), half
    # Measured: 0.159 against 0.146 m/s (seed 0; seeds 0-3 +4-9 %), strides 0.39 and 0.40 s.
    assert mlcpg.speed(run) == pytest.approx(mlcpg.speed(shipped), rel=0.1)
    assert half.period == pytest.approx(report.period, rel=0.05)


def test_ubot_trot_wall_and_hill_hold_at_half_the_timestep():
    shipped, report = ubot.ubot_run(0)
    run, half = ubot.ubot_run(0, **HALF)
    assert not run.fallen and is_trot(half), half
    # Measured (seed 0): 0.250 against 0.247 m/s; the wall passed (5.76 m).
    assert ubot.speed(run) == pytest.approx(ubot.speed(shipped), rel=0.05)
    assert half.period == pytest.approx(report.period, rel=0.02)
    wall, _ = ubot.ubot_run(0, terrain="obstacle", **HALF)
    assert crossed(wall, ubot.WALL_CLEARED_X)
    hill, shipped_hill = (ubot.with_and_without(0, "slope", "pose_reflex", **kw)[0] for kw in (HALF, {}))
    assert crossed(hill, ubot.SLOPE_COURSE["flat"])
    # Measured: 10.0 / -12.3 against 10.0 / -13.0 degrees (the neuron's levelling is 6-8 degrees).
    np.testing.assert_allclose(ubot.ramp_pitch(hill), ubot.ramp_pitch(shipped_hill), atol=1.0)
