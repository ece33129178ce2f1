"""The pneumatic quadruped paper's claims (seed 000, section 3), each against its mechanism switched off.

20 s runs of ``BioLoco/PneumaticQuadruped-v0`` under the preset (weak network, alpha -0.02, beta +0.02) unless
stated; gait metrics from the foot switches over the last 10 s; the CPG cycle from the RG-F outputs.
"""

import numpy as np
import pytest
from helpers import is_pace, pneumatic_run

from bioloco_gym.analysis.gait import GaitReport, circular_distance
from bioloco_gym.bench.rollout import Rollout

#: The CPG's own cycle at the preset drive (paper 0.47 s; tests/test_two_level_cpg.py measures the model).
OWN_CYCLE_S = 0.471


def cpg_cycle_s(run: Rollout) -> float:
    """Mean cycle of the LF RG-F output over the second half of the run (upward crossings of 0.1)."""
    rg_f = run.cpg[len(run.cpg) // 2 :, 0, 0]
    up = np.flatnonzero((rg_f[:-1] < 0.1) & (rg_f[1:] >= 0.1))
    return float(np.mean(np.diff(up))) * run.step_dt if len(up) > 2 else float("nan")


def is_pronk(report: GaitReport, tol: float = 0.1) -> bool:
    phases = np.asarray(report.relative_phase)
    return bool(not np.isnan(phases).any() and all(circular_distance(p, 0.0) <= tol for p in phases))


# ------------------------------------------------------------------------------------- without feedback
def test_without_feedback_the_four_cpgs_stay_in_phase_and_the_feet_keep_their_cycle():
    run, report = pneumatic_run(feedback=False, belt_speed=1.0)
    assert not run.fallen
    # Nothing reaches the CPGs: they stay exactly in phase although the network couples them.
    assert np.ptp(run.cpg[:, :, 0], axis=1).max() < 1e-9
    # The feet step with the CPG's own cycle (paper: 0.47 s, "the same as the original cycle of the CPG").
    assert report.period == pytest.approx(OWN_CYCLE_S, rel=0.1)
    assert cpg_cycle_s(run) == pytest.approx(OWN_CYCLE_S, rel=0.02)


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): with the CPGs exactly in phase the fore feet touch down "
    "together but the hind feet 0.31 cycles later (duty 0.11: they barely load the belt), so the footfalls are "
    "not a pronk; the paper saw the fore feet 'somewhat delayed'",
)
def test_without_feedback_the_robot_pronks():
    _, report = pneumatic_run(feedback=False, belt_speed=1.0)
    assert is_pronk(report), report


# ----------------------------------------------------------------------------------------- with feedback
def test_leg_load_feedback_is_what_moves_the_cpgs_out_of_phase():
    run, _ = pneumatic_run(feedback=True, belt_speed=0.75)
    assert not run.fallen and run.duration == pytest.approx(20.0)
    assert run.infos["load_feedback"].max() > 0.1  # the stance legs' load reaches RG-F
    # The same network, feedback on: the CPGs no longer hold their common phase.
    assert np.ptp(run.cpg[-100:, :, 0], axis=1).max() > 0.1


def test_suspended_the_feedback_stays_silent_and_the_legs_stay_in_phase():
    run, report = pneumatic_run(feedback=True, suspended=True)
    assert not run.fallen
    assert not run.contacts.any() and run.infos["load_feedback"].max() == 0.0
    assert np.ptp(run.cpg[:, :, 0], axis=1).max() < 1e-9


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): with the weak network and feedback the gait is irregular "
    "(relative phases RF, LH, RH 0.42, 0.64, 0.02 cycles after LF, spread up to 0.30) at a 0.463 s cycle, not a "
    "pace at a lengthened cycle (paper 0.47 -> 0.58 s)",
)
def test_with_feedback_a_pace_emerges_with_a_longer_cycle_locked_to_the_roll():
    run, report = pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75)
    assert not run.fallen
    assert is_pace(report), report
    without, _ = pneumatic_run(feedback=False, belt_speed=1.0)
    assert report.period >= 1.1 * cpg_cycle_s(without)
    roll = run.infos["roll"][-200:]
    spectrum = np.abs(np.fft.rfft(roll - roll.mean()))
    freq = np.fft.rfftfreq(len(roll), run.step_dt)
    assert 1.0 / freq[1 + np.argmax(spectrum[1:])] == pytest.approx(report.period, rel=0.1)


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): the strong network (alpha -0.1, beta +0.1) with feedback "
    "paces steadily here (phases 0.47, 0.01, 0.50; 0.548 s cycle; no fall in 20 s), where the paper's robot "
    "could not run",
)
def test_strong_coupling_does_not_hold_a_steady_pace():
    run, report = pneumatic_run(feedback=True, belt_speed=0.75, coupling="strong")
    assert run.fallen or not is_pace(report), report
