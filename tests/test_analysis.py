"""gait_report on synthetic contact patterns with jitter, flicker and a missed step; the claims' gait criteria."""

import numpy as np
import pytest

from bioloco_gym.analysis.criteria import PRONK, TROT, alternates, is_pace, is_pronk, is_trot
from bioloco_gym.analysis.energy import specific_resistance
from bioloco_gym.analysis.gait import GaitReport, circular_distance, gait_report, leading_touchdowns, touchdowns
from bioloco_gym.analysis.oscillators import (
    cycle_averages,
    oscillator_phases,
    phase_differences,
    phase_locking,
    true_runs,
)

DT = 0.005
PERIOD = 1.0


def synthetic(
    offsets,
    duty=0.6,
    seconds=20.0,
    period=PERIOD,
    jitter=0.0,
    flicker=False,
    seed=0,
    switch=None,
    before=None,
    missing=None,
):
    """Contacts of legs whose touchdowns are at (k + offset) * period, plus optional imperfections."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds / DT)) * DT
    c = np.zeros((len(t), len(offsets)), bool)
    for leg, off in enumerate(offsets):
        for k in range(-1, int(seconds / period) + 2):
            phase_off = before[leg] if (before is not None and k * period < switch) else off
            start = (k + phase_off) * period + rng.normal(0, jitter)
            if missing is not None and missing == (leg, k):
                continue
            c[(t >= start) & (t < start + duty * period), leg] = True
    if flicker:  # 10 ms chatter at every touchdown
        for leg in range(c.shape[1]):
            for r in np.flatnonzero(np.diff(c[:, leg].astype(int)) == 1) + 1:
                c[r + 2 : r + 4, leg] = ~c[r + 2 : r + 4, leg]
    return c


QUAD = {
    "pronk": (0, 0, 0, 0),
    "pace": (0, 0.5, 0, 0.5),
    "trot": (0, 0.5, 0.5, 0),
    "bound": (0, 0, 0.5, 0.5),
    "walk": (0, 0.5, 0.75, 0.25),
}


@pytest.mark.parametrize("label", sorted(QUAD))
@pytest.mark.parametrize("imperfect", [False, True])
def test_quadruped_gaits(label, imperfect):
    offsets = QUAD[label]
    duty = 0.75 if label == "walk" else 0.4
    c = synthetic(offsets, duty=duty, jitter=0.01 if imperfect else 0.0, flicker=imperfect)
    r = gait_report(c, DT)
    assert r.label == label
    assert r.period == pytest.approx(PERIOD, rel=0.02)
    expected = np.mod(np.array(offsets), 1.0)
    assert np.all(circular_distance(np.array(r.relative_phase), expected) < 0.03)
    assert np.allclose(r.duty_factor, duty, atol=0.03)


def test_biped_alternating_and_hopping():
    assert gait_report(synthetic((0, 0.5), jitter=0.01, flicker=True), DT).label == "alternating"
    assert gait_report(synthetic((0, 0.0)), DT).label == "hopping"


def test_missing_step_does_not_break_the_report():
    r = gait_report(synthetic(QUAD["trot"], duty=0.4, missing=(2, 10)), DT)
    assert r.label == "trot" and r.period == pytest.approx(PERIOD, rel=0.02)


def test_leg_that_stops_stepping_is_flagged():
    c = synthetic(QUAD["trot"], duty=0.4)
    c[:, 3] = True  # RH stands still
    r = gait_report(c, DT)
    assert r.stepping == (True, True, True, False) and r.label == "irregular"


def test_a_robot_whose_feet_never_leave_or_never_reach_the_ground_is_not_stepping():
    standing = gait_report(np.ones((2000, 4), dtype=bool), DT)
    hanging = gait_report(np.zeros((2000, 2), dtype=bool), DT)
    assert standing.label == hanging.label == "no_stepping" and not any(standing.stepping)
    assert standing.converged_at is None
    # One stepping leg is enough for a gait to be named (here an irregular one).
    c = np.ones((2000, 4), dtype=bool)
    c[:, 0] = synthetic(QUAD["trot"], duty=0.4)[:2000, 0]
    assert gait_report(c, DT).label == "irregular"


def test_converged_at_finds_the_switch_within_one_period():
    switch = 8.0
    c = synthetic(QUAD["trot"], duty=0.4, switch=switch, before=(0, 0.0, 0.0, 0.0), seconds=25.0)
    r = gait_report(c, DT, window_s=5.0)
    assert r.label == "trot"
    assert abs(r.converged_at - switch) <= PERIOD


def test_never_converging_gives_none():
    rng = np.random.default_rng(1)
    c = synthetic((0, 0.5, 0.5, 0), duty=0.3, jitter=0.25, seed=3)
    c[:, 1] = synthetic((rng.uniform(),), period=0.77, duty=0.3)[:, 0]
    r = gait_report(c, DT)
    assert r.converged_at is None or r.converged_at > 15.0


def test_oscillator_phase_differences():
    t = np.arange(200) * 0.05
    phase = 2 * np.pi * 0.8 * t
    lag = np.array([0.0, 0.25, 0.5, 0.75]) * 2 * np.pi
    outputs = np.stack([np.sin(phase[:, None] - lag), np.cos(phase[:, None] - lag)], axis=-1)
    diffs = phase_differences(oscillator_phases(outputs))
    assert np.allclose(diffs[-1], [0.0, 0.25, 0.5, 0.75], atol=1e-9)


def test_specific_resistance_formula():
    assert specific_resistance(np.full(10, 25.0), 0.1, 1.0, 25.0) == pytest.approx(1.0)
    assert np.isnan(specific_resistance(np.ones(3), 0.1, 0.0, 25.0))


@pytest.mark.parametrize("suffix", ["png", "svg"])
def test_plots_are_deterministic(tmp_path, suffix):
    from bioloco_gym.analysis.plots import gait_diagram

    c = synthetic(QUAD["trot"], duty=0.4, seconds=5.0)
    a = gait_diagram(c, DT, ("LF", "RF", "LH", "RH"), tmp_path / f"a.{suffix}")
    b = gait_diagram(c, DT, ("LF", "RF", "LH", "RH"), tmp_path / f"b.{suffix}")
    assert a.read_bytes() == b.read_bytes() and a.stat().st_size > 1000


def test_gait_diagram_zoom_adds_a_panel_of_the_last_strides(tmp_path):
    from bioloco_gym.analysis.plots import gait_diagram

    def png_height(path):
        return int.from_bytes(path.read_bytes()[20:24], "big")  # the IHDR chunk's height field

    c = synthetic(QUAD["pace"], duty=0.4, seconds=20.0)
    whole = gait_diagram(c, DT, ("LF", "RF", "LH", "RH"), tmp_path / "whole.png")
    zoomed = gait_diagram(c, DT, ("LF", "RF", "LH", "RH"), tmp_path / "zoomed.png", zoom_s=5.0 * PERIOD)
    assert png_height(zoomed) > 1.8 * png_height(whole)


def test_cycle_profiles_plot_one_panel_per_entry(tmp_path):
    from bioloco_gym.analysis.plots import cycle_profiles

    panels = {"fore": {"a": np.linspace(0, 1, 20), "b": np.ones(20)}, "hind": {"a": np.zeros(20)}}
    a = cycle_profiles(panels, tmp_path / "a.png", ylabel="share", shade_until=0.5, shade_label="RG-E")
    b = cycle_profiles(panels, tmp_path / "b.png", ylabel="share", shade_until=0.5, shade_label="RG-E")
    assert a.read_bytes() == b.read_bytes() and a.stat().st_size > 1000


def test_time_series_panels_plot_one_panel_per_entry(tmp_path):
    from bioloco_gym.analysis.plots import time_series_panels

    t = np.arange(200) * DT
    panels = {"pronk": {"exact": np.zeros(200), "disturbed": np.sin(t)}, "pace": {"exact": np.cos(t)}}
    a = time_series_panels(panels, DT, tmp_path / "a.png", ylabel="roll (deg)")
    b = time_series_panels(panels, DT, tmp_path / "b.png", ylabel="roll (deg)")
    assert a.read_bytes() == b.read_bytes() and a.stat().st_size > 1000


def test_leading_touchdowns_drop_trailing_scuffs_and_keep_steps():
    # A biped stepping once a second; the right foot also brushes the ground 0.3 s after its lift-off, while its
    # leg is still behind the hip (forward for the first half of each stride, from touchdown on).
    c = synthetic((0.0, 0.5), duty=0.5)
    clean = touchdowns(c)
    t = np.arange(len(c)) * DT
    scuff = (np.mod(t - 0.5, PERIOD) >= 0.8) & (np.mod(t - 0.5, PERIOD) < 0.85)
    c[scuff, 1] = True
    forward = np.stack([np.mod(t - off, PERIOD) < 0.5 for off in (0.0, 0.5)], axis=1)
    every = touchdowns(c)
    steps = leading_touchdowns(c, forward)
    assert len(every[1]) >= 2 * len(clean[1]) - 1  # each scuff counts as a touchdown
    assert all(np.array_equal(s, e) for s, e in zip(steps, clean, strict=True))
    assert np.median(np.diff(steps[1])) * DT == pytest.approx(PERIOD, abs=DT)
    # A leg that never gets ahead of its hip takes no steps.
    assert len(leading_touchdowns(c, np.zeros_like(forward))[0]) == 0


def test_true_runs_finds_whole_runs_and_drops_cut_ones():
    mask = np.array([1, 1, 0, 1, 1, 1, 0, 0, 1, 0, 1], bool)
    assert true_runs(mask) == [(3, 6), (8, 9)]
    assert true_runs(mask, whole_only=False) == [(0, 2), (3, 6), (8, 9), (10, 11)]
    with pytest.raises(ValueError):
        true_runs(np.zeros((3, 2), bool))


def test_cycle_averages_lock_a_signal_to_its_cycle():
    # Cycles of 40 samples starting at each rising edge of a 50 % square wave; the signal is on in the second
    # quarter of leg 0's cycle and in the last quarter of leg 1's, whose cycle starts 10 samples later.
    t = np.arange(400)
    start = np.stack([(t % 40) < 20, ((t - 10) % 40) < 20], axis=1)
    signal = np.stack([(t % 40 >= 10) & (t % 40 < 20), (t - 10) % 40 >= 30], axis=1)
    profile = cycle_averages(signal, start, bins=4)
    np.testing.assert_allclose(profile, [[0, 1, 0, 0], [0, 0, 0, 1]])
    assert np.isnan(cycle_averages(signal[:30], start[:30], bins=4)).all()  # no whole cycle


def test_phase_locking_says_where_in_the_cycle_events_fall_and_how_tightly():
    # Cycles of uneven length; an event a quarter of the way into each, one before the first start (left out).
    starts = np.cumsum([0.0, 0.5, 0.45, 0.55, 0.5, 0.48, 0.52])
    quarter = np.concatenate([[-0.1], starts[:-1] + 0.25 * np.diff(starts)])
    mean, sd = phase_locking(quarter, starts)
    assert mean == pytest.approx(0.25) and sd < 1e-6
    # Events that wrap round the cycle's start (0.95, 0.05) average to its start, not to its middle.
    mean, sd = phase_locking(starts[:-1] + np.tile([0.95, 0.05], 3) * np.diff(starts), starts)
    assert min(mean, 1.0 - mean) < 1e-6 and sd == pytest.approx(0.05, abs=0.01)
    # Events that drift through the cycle are not locked to it.
    drifting = np.random.default_rng(0).uniform(0.0, starts[-1], 200)
    assert phase_locking(drifting, starts)[1] > 0.3
    assert np.isnan(phase_locking(quarter[:2], starts)).all()  # one event in a whole cycle


def _report_with(relative_phase, label="irregular"):
    legs = len(relative_phase)
    return GaitReport(
        period=1.0,
        duty_factor=(0.6,) * legs,
        relative_phase=tuple(relative_phase),
        label=label,
        converged_at=None,
        phase_spread=(0.0,) * legs,
        stepping=(True,) * legs,
        n_strides=10,
    )


@pytest.mark.parametrize(
    "phases, trot, pace, pronk",
    [
        ((0.0, 0.5, 0.5, 0.0), True, False, False),
        ((0.0, 0.5, 0.0, 0.5), False, True, False),
        ((0.0, 0.0, 0.0, 0.0), False, False, True),
        ((0.0, 0.55, 0.45, 0.05), True, False, False),  # every pair within 0.1 of the trot
        ((0.0, 0.5, 0.0, 0.5), False, True, False),
    ],
)
def test_gait_criteria_check_the_leg_pairs(phases, trot, pace, pronk):
    report = _report_with(phases)
    assert (is_trot(report), is_pace(report), is_pronk(report)) == (trot, pace, pronk)


def test_trot_criterion_tolerance_is_on_the_worst_pair():
    # RF is 0.15 off its relation to LH and to RH, the other pairs within 0.1: the worst pair decides.
    report = _report_with((0.0, 0.45, 0.6, 0.1))
    assert TROT.deviation(report.relative_phase) == pytest.approx(0.15)
    assert not is_trot(report) and is_trot(report, tol=0.16)


def test_pronk_criterion_is_every_pair_not_every_leg_against_the_first():
    # RF 0.06 after LF and LH 0.06 before it: each within 0.1 of LF, but RF and LH are 0.12 apart.
    report = _report_with((0.0, 0.06, 0.94, 0.0))
    assert max(circular_distance(p, 0.0) for p in report.relative_phase) < 0.1
    assert PRONK.deviation(report.relative_phase) == pytest.approx(0.12)
    assert not is_pronk(report)


def test_a_leg_that_does_not_step_meets_no_criterion():
    report = _report_with((0.0, 0.5, float("nan"), 0.0))
    assert np.isnan(TROT.deviation(report.relative_phase))
    assert not (is_trot(report) or is_pace(report) or is_pronk(report))


def test_alternation_needs_the_label_and_the_half_cycle():
    assert alternates(_report_with((0.0, 0.55), label="alternating"))
    assert not alternates(_report_with((0.0, 0.65), label="alternating"))
    assert not alternates(_report_with((0.0, 0.5), label="irregular"))  # strides that do not hold it
