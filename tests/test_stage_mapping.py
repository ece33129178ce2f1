"""DACBOT's Table 1 stage mapping and control selection, on synthetic signals."""

import numpy as np

from bioloco_gym.neural.stage_mapping import SelectionState, select, stage_voltages, stages


def test_stages_follow_the_derivative_of_h1_in_order():
    t = np.arange(200)
    h1 = np.sin(2 * np.pi * t / 50)
    stage = stages(h1[1:], h1[:-1], delta=0.05)
    changes = stage[np.flatnonzero(np.diff(stage)) + 1]
    # The sequence cycles 1 -> 2 -> 3 -> 4 (indices 0..3) and back.
    assert set(np.diff(changes) % 4) == {1}


def test_table_1_signs():
    v = stage_voltages(np.array([0, 1, 2, 3]), 2.2)
    np.testing.assert_allclose(v[:, 0], [2.2, 0.0, -2.2, 0.0])  # hip: +, 0, -, 0
    np.testing.assert_allclose(v[:, 1], [-2.2, 2.2, 2.2, 2.2])  # knee: -, +, +, +


def test_anti_phase_cpgs_reproduce_the_right_leg_column():
    t = np.arange(100)
    left = np.sin(2 * np.pi * t / 40)
    right = np.sin(2 * np.pi * t / 40 + np.pi)
    s_left, s_right = stages(left[1:], left[:-1], 0.05), stages(right[1:], right[:-1], 0.05)
    # Table 1: right = left two stages on.
    assert np.mean(s_right == (s_left + 2) % 4) > 0.9


def test_selection_keeps_reflex_while_feet_touch_and_hands_over_after_contacts_vanish():
    state = SelectionState()
    reflex, cpg = np.array([2.2, -1.8, -2.2, 1.8]), np.array([2.0, -2.0, -2.0, 2.0])
    for _ in range(30):  # normal walking: a foot down most of the time, one-tick gaps
        state, out = select(state, np.array([1.0, 0.0]), reflex, cpg)
        state, out = select(state, np.array([0.0, 0.0]), reflex, cpg)
        assert not state.cpg
    for _ in range(25):  # sensors fail: no contacts for longer than the hysteresis
        state, out = select(state, np.zeros(2), np.zeros(4), cpg)
    assert state.cpg and np.array_equal(out, cpg)


def test_selection_waits_until_cpg_and_reflex_hips_agree():
    state = SelectionState()
    reflex, opposite = np.array([2.2, 0.0, -2.2, 0.0]), np.array([-2.0, 0.0, 2.0, 0.0])
    state, _ = select(state, np.array([1.0, 0.0]), reflex, opposite)
    for _ in range(30):
        state, out = select(state, np.zeros(2), np.zeros(4), opposite)
    assert not state.cpg  # out of phase: no switch
    state, out = select(state, np.zeros(2), np.zeros(4), -opposite)
    assert state.cpg  # in phase: switch
