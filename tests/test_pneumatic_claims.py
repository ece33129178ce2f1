"""The pneumatic quadruped paper's claims (seed 000, section 3), each against its mechanism switched off.

20 s runs of ``BioLoco/PneumaticQuadruped-v0`` under the preset (weak network, alpha -0.02, beta +0.02) unless
stated; gait metrics from the foot switches over the last 10 s; the CPG cycle from the RG-F outputs.
Measures and runs: :mod:`bioloco_gym.claims.pneumatic`.
"""

from dataclasses import replace

import numpy as np
import pytest

from bioloco_gym.analysis.criteria import is_pace, is_pronk
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.pneumatic import (
    DISTURBANCE,
    OWN_CYCLE_S,
    PACE_SEEDS,
    SWING_CLEARANCE_M,
    TOO_LARGE_GAIN,
    body_roll_sd_deg,
    cpg_cycle_s,
    in_the_air,
    lean_onto_stance,
    leg_load_correlation,
    lift_above_hanging_and_feet_share,
    loaded_stance_run,
    neural_gait,
    pace_counts,
    placed_run,
    pneumatic_run,
    roll_period_s,
    stance_share_in_extensor_phase,
    swing_height,
    touchdowns_in_extensor_cycle,
    tow_free_pace_run,
    tow_share,
)
from bioloco_gym.envs.pneumatic_model import (
    CORNER_STRINGS_DESIGN,
    FIRST_BODY_DESIGN,
    LOADED_STANCE_DESIGN,
    TOW_FREE_DESIGN,
    TOW_FREE_STEPPING_DESIGN,
    PneumaticDesign,
)


# ------------------------------------------------------------------------------------- without feedback
def test_without_feedback_the_four_cpgs_stay_in_phase_and_the_feet_keep_their_cycle():
    run, report = pneumatic_run(feedback=False, belt_speed=1.0)
    assert not run.fallen
    # Nothing reaches the CPGs: they stay exactly in phase although the network couples them.
    assert np.ptp(run.cpg[:, :, 0], axis=1).max() < 1e-9
    # The feet step with the CPG's own cycle (paper: 0.47 s, "the same as the original cycle of the CPG").
    assert report.period == pytest.approx(OWN_CYCLE_S, rel=0.1)
    assert cpg_cycle_s(run) == pytest.approx(OWN_CYCLE_S, rel=0.02)


def test_without_feedback_the_robot_pronks():
    # Section 3.1: the CPGs exactly in phase, the four feet touch down together (within 0.1 cycles). From the exact,
    # symmetric start only: a disturbed start breaks the pronk up (the strict xfail under "from a disturbed start").
    _, report = pneumatic_run(feedback=False, belt_speed=1.0)
    assert is_pronk(report), report
    # Mechanism off: with the load feedback on, the same belt gives no pronk (the feedback moves the CPGs apart).
    _, with_feedback = pneumatic_run(feedback=True, belt_speed=1.0)
    assert not is_pronk(with_feedback), with_feedback


def test_the_pronk_needs_the_searched_body():
    # The body of the first five sessions (the first prototype's mechanics, kept as FIRST_BODY_DESIGN): the same
    # network and preset, but the hind feet land ~0.3 cycles after the fore feet (model card, "Body search").
    _, report = pneumatic_run(feedback=False, belt_speed=1.0, design=FIRST_BODY_DESIGN)
    assert not is_pronk(report), report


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


@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_suspended_the_weak_network_swings_the_legs_in_phase_and_the_strong_one_at_a_pace(seed):
    # Sections 3 and 3.2: suspended in the air, the strong network (alpha -0.1, beta +0.1) "swung its four legs at a
    # pace", the weak one's legs "were swung in phase". From the exact common start both stay in phase by symmetry,
    # so the CPGs start a little apart (cpg_init="perturbed": every potential off by up to 1 mV). Measured (seeds 0-3,
    # last 10 s of 20 s): weak in phase (RG-F outputs within 0.001-0.09 of each other), strong a pace (0.49-0.51).
    # The mechanism is the coupling's strength: the same start, the same network shape, weights x5.
    weak, _ = pneumatic_run(feedback=True, suspended=True, seed=seed, cpg_init="perturbed")
    strong, _ = pneumatic_run(feedback=True, suspended=True, seed=seed, cpg_init="perturbed", coupling="strong")
    assert not weak.contacts.any() and not strong.contacts.any()
    assert is_pronk(neural_gait(weak)), neural_gait(weak)
    assert is_pace(neural_gait(strong)), neural_gait(strong)


@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_set_down_on_the_belt_the_legs_that_swung_in_phase_in_the_air_pace(seed):
    # Section 3.2, the paper's protocol: "The four legs were swung in phase, similar to pronking in Section 3.1, when
    # the robot was suspended in the air at the beginning because leg loading feedback was inactive. However, when the
    # robot was placed on the treadmill, it steadily ran at a pace." Here it hangs on its harness for 5 s and is set
    # down over 1 s (placed_at). Measured (seeds 0-3, last 10 s of 30 s on the 0.75 m/s belt): RF, LH, RH after LF
    # 0.50, 0.92-0.95, 0.43-0.44, footfall cycle 0.479-0.487 s, the roll's period 0.476 s, no fall.
    run, report = placed_run(feedback=True, seed=seed)
    contacts, cpg = in_the_air(run)
    assert not contacts.any() and np.ptp(cpg[:, :, 0], axis=1).max() < 1e-9  # in the air: no load, in phase
    assert not run.fallen and is_pace(report), report
    assert roll_period_s(run) == pytest.approx(report.period, rel=0.1)
    # Mechanism off, the same protocol without the feedback: no pace (measured: the feet land together, every
    # ~0.67 s, the CPGs in phase).
    _, unfed = placed_run(feedback=False, seed=seed)
    assert not is_pace(unfed), unfed


@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_with_feedback_a_pace_emerges_and_holds_for_30_s(seed):
    # The paper's pace (section 3.2): ipsilateral legs within 0.12 cycles, left and right 0.5 +- 0.12 apart.
    run, report = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75)
    assert not run.fallen
    assert is_pace(report), report
    # The rhythm generators pace too: their extensor phases (RG-E above RG-F) read as a gait diagram.
    assert is_pace(neural_gait(run)), neural_gait(run)
    # Mechanism off, same belt: without the load feedback nothing moves the CPGs off their common phase.
    _, without = pneumatic_run(seconds=30.0, seed=seed, feedback=False, belt_speed=0.75)
    assert not is_pace(without), without


def test_the_pace_is_steady_stride_by_stride():
    _, report = pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75)
    assert report.label == "pace", report


@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_the_body_roll_oscillates_with_the_pace_cycle(seed):
    run, report = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75)
    assert roll_period_s(run) == pytest.approx(report.period, rel=0.1)


@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_the_body_leans_onto_the_side_whose_legs_stand(seed):
    # Fig. 10: "when the body tilted rightward ..., the two right legs were in the stance phases and the two left legs
    # were in the swing phases", and the reverse: the legs the body leans onto stand (and, through the load feedback,
    # stand longer). Measured 0.57-0.62 (without feedback -0.05 to 0.16).
    run, _ = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75)
    assert lean_onto_stance(run) > 0.4
    # Mechanism off (no feedback, same belt): the sides stand together, and the roll says nothing about them.
    without, _ = pneumatic_run(seconds=30.0, seed=seed, feedback=False, belt_speed=0.75)
    assert abs(lean_onto_stance(without)) < 0.2


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): with feedback the footfall cycle is 0.495 s against the "
    "CPG's own 0.472 s (+5 %; paper 0.47 -> 0.58 s, +23 %); the feet leave the belt before their CPG ends its "
    "extensor phase (the eq. A5 gate is open in none of the ticks of its last fifth, where alone a load lengthens the "
    "neural cycle: test_two_level_cpg), so no feedback gain up to 2.0 lengthens the cycle (model card, 'Feedback "
    "gain', 'Where the load falls')",
)
def test_with_feedback_the_cycle_lengthens_by_at_least_10_percent():
    _, report = pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75)
    without, _ = pneumatic_run(feedback=False, belt_speed=1.0)
    assert report.period >= 1.1 * cpg_cycle_s(without)


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): the strong network (alpha -0.1, beta +0.1) with feedback "
    "paces steadily here (phases 0.49, 0.91, 0.44; 0.548 s cycle; no fall in 20 s), where the paper's robot "
    "could not run; also by the paper's protocol, set down on the belt while its CPGs pace in the air (0.49, 0.92, "
    "0.42-0.44; 0.546-0.550 s in seeds 0-3)",
)
@pytest.mark.parametrize("protocol", ["standing_start", "placed"])
def test_strong_coupling_does_not_hold_a_steady_pace(protocol):
    # Sections 3 and 3.2: "the robot swung its four legs at a pace while being suspended in the air. However, when it
    # was put on the treadmill, running became unstable"; the robot fell. "placed": that protocol, the CPGs a little
    # apart so that they pace in the air (cpg_init="perturbed"; from the exact start they stay in phase by symmetry).
    if protocol == "placed":
        run, report = placed_run(feedback=True, coupling="strong", cpg_init="perturbed")
    else:
        run, report = pneumatic_run(feedback=True, belt_speed=0.75, coupling="strong")
    assert run.fallen or not is_pace(report), report


def steady_paces(coupling: str, design: PneumaticDesign) -> int:
    """In how many of the 16 pace runs (``claims.pneumatic.STRINGS_RUNS``) the strides hold the pace."""
    return pace_counts(design, coupling).steady


def test_on_roll_stiff_strings_the_strong_network_loses_the_steady_pace_that_the_weak_one_holds():
    # The seed's account of the strong network's failure is a body whose roll oscillation the legs it swings cannot
    # follow. The shipped centre strings give the torso no roll stiffness; corner strings at spread 0.5
    # (CORNER_STRINGS_DESIGN, design="corner_strings") do: its kicked roll swings back at ~0.8 s
    # (scripts/pneumatic_lever_scans.py roll_stiffness). On them the two networks part the paper's way stride by
    # stride, though the strong one still paces on average and does not fall (the strict xfail above): weak 14 of 16
    # steady, strong 4 of 16 (thirty-fifth session). A narrow band (spread 0.4: both steady; 0.6: neither) and the
    # cycle's doing as much as the coupling's (docs/pneumatic.md), so a variant, not the default.
    weak, strong = steady_paces("weak", CORNER_STRINGS_DESIGN), steady_paces("strong", CORNER_STRINGS_DESIGN)
    assert weak >= 11 and strong <= 7, (weak, strong)
    # Mechanism off, the shipped strings: no part (weak 9, strong 11 of 16).
    assert steady_paces("strong", PneumaticDesign()) >= steady_paces("weak", PneumaticDesign()) - 3


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): the robot does not keep up with its belt on its own legs: the "
    "strings tow it forward with 0.107-0.123 of its weight while it paces on the 0.75 m/s belt (seeds 0-3) and 0.111 "
    "while it pronks at 1.0 m/s (the loaded-stance body: 0.147-0.151). On belts of 0.3-0.4 m/s it outruns them, but "
    "does not pace; the joint damping brakes the legs the belt sweeps back (damping 0.5 instead of 1.0: 0.02, no "
    "pace; model card, 'Towed by its strings')",
)
@pytest.mark.parametrize("gait, feedback, belt_speed", [("pace", True, 0.75), ("pronk", False, 1.0)])
def test_the_robot_keeps_up_with_the_belt_on_its_own_legs(gait, feedback, belt_speed):
    # Sections 2.1, 3.1, 3.2: the treadmill's speed "can be manually controlled according to the robot's speed", the
    # robot "steadily ran at a pace at a constant speed of 0.75 m/s" (a pronk at 1.0 m/s), and the strings "help the
    # robot go almost straight": they hold it up, not along. A robot that runs at its belt's speed is pulled along by
    # about nothing on average; 3 % of its weight (2.2 N) leaves room for an operator's imperfect match.
    run, report = pneumatic_run(seconds=30.0, feedback=feedback, belt_speed=belt_speed)
    assert (is_pace if gait == "pace" else is_pronk)(report), report
    assert abs(tow_share(run)) < 0.03, tow_share(run)


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): the tow-free option body's fore feet drag through their swing "
    "(they rise 0.3-0.7 mm over the belt, the hind feet 37-46 mm; weak network, seeds 0-7 x two CPG starts), so its "
    "pace is the hind legs' with the fore switches reading the dragged feet's skips; by the criterion the weak network "
    "paces in 16 of 16 runs and the strong one in 1 of 16 (model card, 'Towed by its strings')",
)
def test_on_a_belt_at_its_own_speed_the_weak_network_paces_and_the_strong_one_does_not():
    # Sections 2.1 and 3: on the paper's treadmill, run at the robot's speed, the weak network paced and the strong
    # one could not. TOW_FREE_DESIGN runs so: its strings ride a trolley over the torso (no tow) and its legs, found by
    # a search of tow-free bodies for a forward pace (scripts/pneumatic_body_search.py tow_free; the strong network was
    # not a criterion), carry it along at 0.86-0.88 m/s. Measured over seeds 0-7 x the in-phase and a perturbed CPG
    # start (30 s, feedback): the weak network paces by the criterion in 16 of 16 runs (stride by stride 12),
    # the strong one in 1 of 16, no fall (the paper's robot fell). Its pronk does not hold (hind feet 0.2 cycles late).
    # A pace is four legs stepping: every foot must swing clear of the belt (Fig. 4's lift-off and swing), or the
    # criterion reads a dragged foot's skips on its switch as footfalls.
    run, _ = tow_free_pace_run(0)
    assert np.all(swing_height(run) > SWING_CLEARANCE_M), swing_height(run)
    weak, strong = pace_counts(TOW_FREE_DESIGN, "weak"), pace_counts(TOW_FREE_DESIGN, "strong")
    assert weak.paced >= 14 and strong.paced <= 3, (weak, strong)
    # Mechanism off, the weak network without its feedback: no pace (the CPGs stay in phase).
    _, unfed = pneumatic_run(seconds=30.0, feedback=False, belt_speed=0.75, design=TOW_FREE_DESIGN)
    assert not is_pace(unfed), unfed


def test_on_a_belt_at_its_own_speed_on_four_stepping_legs_the_weak_network_paces_and_the_strong_one_does_not():
    # The same claim on legs whose every foot steps. TOW_FREE_STEPPING_DESIGN: strings on the trolley (no tow), legs
    # from the third stage of scripts/pneumatic_body_search.py tow_free_swing (the first of the 9 bodies that pace
    # forward with every foot swinging clear; the strong network was not a criterion). Measured over seeds 0-7 x the
    # in-phase and a perturbed CPG start (30 s, feedback): the weak network paces by the criterion on four
    # stepping legs in 11 of 16 runs (stride by stride 2; every foot 8.6 mm or more over the belt in its swing, the
    # hind feet 46-53 mm; 0.54-0.57 m/s over the belt), the strong one in 1 of 16 (its right hind foot drifts to
    # 0.32-0.37 cycles after LF, the cycle x1.2); no fall (the paper's robot fell). In all 9 bodies of that stage the
    # weak network paces in 3-12 of 16 runs and the strong in 0-1.
    weak = pace_counts(TOW_FREE_STEPPING_DESIGN, "weak")
    strong = pace_counts(TOW_FREE_STEPPING_DESIGN, "strong")
    assert weak.stepping >= 9 and strong.stepping <= 3, (weak, strong)
    # Mechanism off, the weak network without its feedback: no pace (the CPGs stay in phase).
    _, unfed = pneumatic_run(seconds=30.0, feedback=False, belt_speed=0.75, design=TOW_FREE_STEPPING_DESIGN)
    assert not is_pace(unfed), unfed


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): on the tow-free option body the preset's pace, the mechanism-off "
    "twin, is the hind legs' alone: the fore feet drag through their swing (0.3-0.7 mm over the belt; seeds 0-3); at w "
    "0.3 they rise 3-27 mm, the hind legs stand 0.89-0.96 of their stance in RG-E, the CPG cycle x1.14-1.54, the body "
    "leans over (roll sd 9-15 deg) and there is no pace (model card, 'Towed by its strings')",
)
@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_on_a_belt_at_its_own_speed_too_large_a_feedback_gain_holds_the_leaning_side_in_stance_too_long(seed):
    # Section 3: "When the gain of leg loading feedback (w_i in Equation (A3)) was excessively increased, the legs
    # toward which the body inclined were in the stance phases too long, resulting in the robot failing in the
    # locomotion." On TOW_FREE_DESIGN, whose feet stand in their extensor phase, w 0.3 (x10 the preset) holds them
    # there: measured (seeds 0-3, scripts/pneumatic_lever_scans.py tow_free_gain) stance in RG-E 0.70-0.86 (fore),
    # 0.89-0.96 (hind), the CPG cycle x1.14-1.54 of its own, the body leaning over onto its standing legs (roll sd
    # 9-15 deg, lean 0.44-0.68), and no pace; no fall. On the shipped body no w does this ("Feedback gain" on the model
    # card): its feet are off the belt when a load could hold the phase.
    run, report = tow_free_pace_run(seed, TOO_LARGE_GAIN)
    assert np.all(stance_share_in_extensor_phase(run) > 0.65), stance_share_in_extensor_phase(run)
    assert cpg_cycle_s(run) >= 1.1 * OWN_CYCLE_S, cpg_cycle_s(run)
    assert body_roll_sd_deg(run) > 5.0 and lean_onto_stance(run) > 0.3, (body_roll_sd_deg(run), lean_onto_stance(run))
    assert not is_pace(report), report
    # Mechanism off, the preset's gain on the same body and seed: a pace, the body near level (roll sd 1.5-1.9 deg),
    # the fore feet standing less than half their stance in RG-E.
    preset, paced = tow_free_pace_run(seed)
    assert np.all(swing_height(preset) > SWING_CLEARANCE_M), swing_height(preset)  # a pace of four stepping legs
    assert is_pace(paced) and body_roll_sd_deg(preset) < 3.0, (paced, body_roll_sd_deg(preset))
    assert np.all(stance_share_in_extensor_phase(preset)[:2] < 0.5), stance_share_in_extensor_phase(preset)


# ------------------------------------------------------------------------------------ legs and their CPGs
@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): the feet are on the belt mostly in the neural flexor phase: of "
    "their stance 0.06-0.08 (fore) and 0.52-0.54 (hind) falls in RG-E without feedback, 0.33-0.41 with it "
    "(seeds 0-3); suspended, the joints lag their CPG's command by 0.36-0.44 cycles (model card, 'Legs out of step "
    "with their CPGs')",
)
@pytest.mark.parametrize("feedback, belt_speed", [(False, 1.0), (True, 0.75)])
def test_the_feet_are_on_the_belt_in_the_extensor_phase(feedback, belt_speed):
    # Figs. 8 and 10: each leg touches down, stands, lifts off and swings as PF_td, PF_st, PF_lf and PF_sw burst,
    # "after a short time delay": stance belongs to the RG extensor phase. The eq. A5 feedback (foot switch while
    # RG-E leads) can only lengthen a stance that falls there.
    run, _ = pneumatic_run(seconds=30.0, feedback=feedback, belt_speed=belt_speed)
    assert np.all(stance_share_in_extensor_phase(run) > 0.5), stance_share_in_extensor_phase(run)


@pytest.mark.parametrize("feedback, belt_speed, seconds", [(False, 1.0, 20.0), (True, 0.75, 30.0)])
def test_every_leg_swings_its_foot_clear_of_the_belt(feedback, belt_speed, seconds):
    # Fig. 4 and section 3: each leg touches down, stands, lifts off and swings; the gait criteria read footfalls from
    # the foot switches, which only mean steps where a foot leaves the belt between them. Measured (seeds 0-3): every
    # foot rises 40-78 mm (fore) and 7-29 mm (hind; the pronk's hind feet least, 7 mm) in each CPG cycle.
    run, _ = pneumatic_run(seconds=seconds, feedback=feedback, belt_speed=belt_speed)
    assert np.all(swing_height(run) > SWING_CLEARANCE_M), swing_height(run)
    # The measure tells a dragged foot apart: the tow-free option body's fore feet skim the belt (0.3-0.7 mm, seeds 0-3)
    # while its hind feet swing (39-44 mm).
    dragged, _ = tow_free_pace_run(0)
    assert np.all(swing_height(dragged)[:2] < SWING_CLEARANCE_M) and np.all(swing_height(dragged)[2:] > 0.02)


def test_touchdowns_are_read_as_phases_of_each_legs_own_cpg_cycle():
    # A synthetic record: CPG cycles of 10 env steps (0.5 s), RG-E leading in the first half of each; foot switches at
    # 500 Hz. Legs 0-2 land 2.5 steps (0.25 cycles) after their RG-E onset, leg 1's CPG 0.3 cycles late and leg 2
    # jittered by up to +-0.05 cycles; leg 3 lands at random.
    steps, per_step, rng = 400, 25, np.random.default_rng(1)
    shift = np.array([0, 3, 0, 0])
    t = np.arange(steps)[:, None] - shift
    rg_e = (t % 10 < 5).astype(float)
    cpg = np.stack([1.0 - rg_e, rg_e], axis=-1)
    contacts = np.zeros((steps * per_step, 4), bool)
    for k in range(1, steps // 10 - 1):
        for leg, jitter in ((0, 0.0), (1, 0.0), (2, rng.uniform(-0.5, 0.5)), (3, rng.uniform(-5.0, 5.0))):
            landed = int((10 * k + shift[leg] + 2.5 + jitter) * per_step)
            contacts[landed : landed + 4 * per_step, leg] = True
    run = Rollout(contacts, 0.002, 0.05, np.zeros(steps), np.zeros(steps), cpg, False, False, 73.0)
    locking = touchdowns_in_extensor_cycle(run, seconds=15.0)
    np.testing.assert_allclose(locking[:3, 0], 0.25, atol=0.02)
    assert locking[0, 1] < 0.01 and locking[1, 1] < 0.01, locking
    assert 0.01 < locking[2, 1] < 0.05 and locking[3, 1] > 0.2, locking


def test_swing_height_is_each_foots_highest_lift_in_its_cpgs_cycle():
    # A synthetic record: CPG cycles of 10 env steps, RG-E leading in the first half. Each foot rises once a cycle:
    # leg 0 to 40 mm, leg 1 to 2 mm (a dragged foot), leg 2 to 30 mm in every second cycle only (median over cycles:
    # the higher of the two), leg 3 to 20 mm in its own CPG's cycle, which runs 4 steps late.
    steps = 300
    shift = np.array([0, 0, 0, 4])
    t = np.arange(steps)[:, None] - shift
    rg_e = (t % 10 < 5).astype(float)
    cpg = np.stack([1.0 - rg_e, rg_e], axis=-1)
    cycle, lifted = t // 10, t % 10 == 7
    height = np.where(lifted, np.array([0.04, 0.002, 0.03, 0.02]), 0.0)
    height[:, 2] = np.where(cycle[:, 2] % 2 == 0, height[:, 2], 0.01)  # every second cycle it rises 10 mm only
    run = Rollout(np.zeros((steps, 4), bool), 0.05, 0.05, np.zeros(steps), np.zeros(steps), cpg, False, False, 73.0)
    run.infos["foot_height"] = height
    lift = swing_height(run, seconds=10.0)
    assert lift[0] == pytest.approx(0.04) and lift[1] == pytest.approx(0.002) and lift[3] == pytest.approx(0.02)
    assert 0.01 <= lift[2] <= 0.03, lift
    # A foot whose CPG never switches has no cycle to time: NaN.
    run.cpg[..., 0], run.cpg[..., 1] = 1.0, 0.0
    assert np.all(np.isnan(swing_height(run, seconds=10.0))), swing_height(run, seconds=10.0)


# ---------------------------------------------------------------------------------- the legs carry the body
@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): pacing, the torso runs 21-22 mm above its hanging height (paper "
    "~50 mm) and the feet carry 0.16-0.17 of the weight (seeds 0-3), the strings the rest: no more than limp legs "
    "resting on their stops carry (0.19); with every valve open the shipped legs hold 0.67 of it (model card, 'Legs "
    "that carry the robot')",
)
def test_the_legs_hold_the_torso_about_50_mm_above_its_hanging_height():
    # Section 2.1: the robot is "slightly suspended" by a string fore and aft "such that the height of the torso is
    # approximately 50 mm lower without the legs touching the ground than when the robot usually locomotes. This weak
    # constraint cannot prevent our robot from falling": the legs, not the strings, carry the body.
    run, _ = pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75)
    lift, feet_share = lift_above_hanging_and_feet_share(run)
    assert lift == pytest.approx(0.05, abs=0.02), (lift, feet_share)
    assert feet_share > 0.5, (lift, feet_share)


# ------------------------------------------------------------------------------------------ the load sensor
@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped): the two-joint extensor's tension (121-338 N) is higher in "
    "swing than in stance: its correlation with the foot force is -0.50 to -0.25 per leg over env steps: the "
    "fill-in push-off synapse PF_lo -> Mn6 keeps it pressurised into swing. With the seed's touch-down synergy "
    "(below) it turns positive, 0.19-0.36, still short of 0.5",
)
def test_the_leg_load_estimate_tracks_the_foot_force():
    # Section 2.1: the leg load is estimated from the two-joint muscle; the pace mechanism needs it to rise on
    # the legs the body leans onto. A sensor check, independent of the gait.
    correlation = leg_load_correlation()
    assert min(correlation) > 0.5, correlation


def test_with_the_papers_touch_down_synergy_the_load_estimate_rises_with_the_load():
    # The seed's synergy (PF_td drives Mn6, the two-joint extensor whose tension is the estimate) pressurises that
    # muscle from touch-down through stance. Mechanism off (the fill-in map's push-off PF_lo -> Mn6 instead): the
    # estimate runs against the load. Same body, preset and belt.
    paper, fill_in = leg_load_correlation(motor_map="paper_touchdown"), leg_load_correlation(motor_map="fill_in")
    assert min(paper) > 0.1 and max(fill_in) < -0.1, (paper, fill_in)


# --------------------------------------------------------------- legs whose feet stay loaded (an option)
def test_on_loaded_stance_legs_the_pronk_turns_into_a_pace_with_the_papers_lengthened_cycle():
    # The paper's whole sequence (sections 3.1-3.2) in the option body whose feet stay on the belt into the end of
    # their extensor phase, where eq. A5 can hold the stance (model card, "Where the load falls in the extensor
    # phase"): without feedback a pronk at the CPG's cycle; with it a pace whose cycle is >= 10 % longer (paper
    # 0.47 -> 0.58 s; measured x1.11-1.12 in seeds 0-3) and whose roll has the pace period.
    without, pronk = loaded_stance_run(feedback=False, belt_speed=1.0)
    own_cycle = cpg_cycle_s(without)
    assert is_pronk(pronk) and pronk.period == pytest.approx(own_cycle, rel=0.1), pronk
    run, report = loaded_stance_run(seconds=30.0, feedback=True, belt_speed=0.75)
    assert not run.fallen and is_pace(report), report
    assert report.period >= 1.1 * own_cycle, (report.period, own_cycle)
    assert roll_period_s(run) == pytest.approx(report.period, rel=0.1)
    # Here the legs carry the body as the seed's (section 2.1): the torso runs ~50 mm above its hanging height
    # (measured 55-56 mm, feet 0.52-0.56 of the weight; the shipped body: 21-22 mm, 0.16-0.17).
    lift, feet_share = lift_above_hanging_and_feet_share(run, LOADED_STANCE_DESIGN)
    assert lift == pytest.approx(0.05, abs=0.02) and feet_share > 0.5, (lift, feet_share)
    # Mechanism off, same belt: no pace, and the feet keep the CPG's own cycle.
    _, unfed = loaded_stance_run(seconds=30.0, feedback=False, belt_speed=0.75)
    assert not is_pace(unfed) and unfed.period < 1.05 * own_cycle, unfed


@pytest.mark.xfail(
    strict=True,
    reason="known gap (model card, 'Where the load falls in the extensor phase'): on the loaded-stance legs the roll "
    "runs against the standing side, correlation -0.79 to -0.81 (seeds 0-3; the shipped body +0.57-0.62): legs that "
    "carry the body push their side up while they stand",
)
def test_on_loaded_stance_legs_the_body_leans_onto_the_side_whose_legs_stand():
    run, _ = loaded_stance_run(seconds=30.0, feedback=True, belt_speed=0.75)
    assert lean_onto_stance(run) > 0.4


# ------------------------------------------------------------------------------- from a disturbed start
@pytest.mark.parametrize("seed", PACE_SEEDS)
def test_from_a_disturbed_start_the_pace_still_emerges_with_feedback(seed):
    # Measured (seeds 0-3): the pace's phases 0.49-0.50, 0.94-0.95, 0.43-0.44 after LF, cycle 0.478-0.492 s.
    run, report = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, reset_noise_scale=DISTURBANCE)
    assert not run.fallen and is_pace(report), report
    # Mechanism off: the same disturbance without the load feedback gives no pace.
    _, without = pneumatic_run(seconds=30.0, seed=seed, feedback=False, belt_speed=0.75, reset_noise_scale=DISTURBANCE)
    assert not is_pace(without), without


@pytest.mark.xfail(
    strict=True,
    reason="known gap (model card, 'A disturbed start'): from a disturbed start the shipped body's pace holds on "
    "average (above) but its strides spread 0.14-0.17 cycles in 6 of 8 runs (seeds 0-3, disturbances 0.003 and 0.01; "
    "label irregular), where the undisturbed pace spreads 0.11-0.12",
)
def test_from_a_disturbed_start_the_pace_is_steady_stride_by_stride():
    _, report = pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75, reset_noise_scale=DISTURBANCE)
    assert report.label == "pace", report


@pytest.mark.xfail(
    strict=True,
    reason="known gap (README, pneumatic quadruped; model card, 'A disturbed start'): the pronk's symmetric state "
    "is unstable in roll. From a disturbed start the shipped body rolls at about twice the pronk's period "
    "(0.91-0.95 s against 0.47 s, sd 8.3 deg) and its strides spread 0.16-0.22 cycles (seeds 0-3; the mean phases "
    "stay within 0.1); the loaded-stance body rolls 9-12 deg and falls in 2 of 8 runs. Undisturbed, the exactly "
    "symmetric simulation holds the pronk until rounding errors have grown, ~22 s",
)
@pytest.mark.parametrize("body", ["shipped", "loaded_stance"])
def test_from_a_disturbed_start_the_pronk_holds_stride_by_stride_with_the_body_level(body):
    # Section 3.1: without feedback the robot "steadily runs with a pronk". On the loaded-stance legs the roll
    # reaches sd 9-12 deg and 2 of 8 runs (seeds 0-3, disturbances 0.003 and 0.01) fall.
    design = {"design": LOADED_STANCE_DESIGN, "motor_map": "paper_touchdown"} if body == "loaded_stance" else {}
    run, report = pneumatic_run(seconds=30.0, feedback=False, belt_speed=1.0, reset_noise_scale=DISTURBANCE, **design)
    assert not run.fallen and report.label == "pronk" and body_roll_sd_deg(run) < 3.0, (report, body_roll_sd_deg(run))


def test_a_roll_damper_steadies_the_disturbed_pronk_and_the_pace_still_emerges():
    # What the pronk lacks (above) is something that takes energy out of the roll: with a passive roll damper on the
    # torso (PneumaticTorso.roll_damping 2 N m s/rad, a stand-in for the tether and the hand-held string) the
    # disturbed pronk is steady stride by stride in seeds 0-3 (strides within 0.04-0.09 cycles, roll sd 2.3-2.7 deg),
    # and the pace still emerges by the criterion (4 of 4), though its strides spread 0.15-0.21 cycles.
    # Mechanism off: the same start without the damper, the strict xfail above.
    design = PneumaticDesign(torso=replace(PneumaticDesign().torso, roll_damping=2.0))
    run, report = pneumatic_run(
        seconds=30.0, feedback=False, belt_speed=1.0, reset_noise_scale=DISTURBANCE, design=design
    )
    assert not run.fallen and report.label == "pronk" and body_roll_sd_deg(run) < 3.0, (report, body_roll_sd_deg(run))
    run, report = pneumatic_run(
        seconds=30.0, feedback=True, belt_speed=0.75, reset_noise_scale=DISTURBANCE, design=design
    )
    assert not run.fallen and is_pace(report), report


def test_on_loaded_stance_legs_a_disturbed_start_settles_into_a_steady_pace_with_the_lengthened_cycle():
    # From a disturbed start the option body's pace is steady stride by stride: measured (seeds 0-3) a pace from
    # 2.5-4.3 s, strides within 0.03 cycles, cycle 0.524-0.529 s (x1.11-1.12 of the CPG's own), roll sd 1.3-1.5 deg.
    run, report = loaded_stance_run(seconds=30.0, feedback=True, belt_speed=0.75, reset_noise_scale=DISTURBANCE)
    assert not run.fallen and report.label == "pace", report
    assert report.converged_at is not None and report.converged_at < 8.0, report
    assert report.period >= 1.1 * OWN_CYCLE_S, report
    # Mechanism off: without the load feedback the same start gives no pace.
    _, without = loaded_stance_run(seconds=30.0, feedback=False, belt_speed=0.75, reset_noise_scale=DISTURBANCE)
    assert not is_pace(without), without
