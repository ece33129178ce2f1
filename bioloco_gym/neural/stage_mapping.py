"""DACBOT's CPG output mapping (seed 002, Table 1) and its control selection module (section 2.2.4).

Stage mapping: a leg's CPG output H1 is cut into four stages by its first derivative (per tick):

========  ========================  ==========  ==========
stage     H1                        hip         knee
========  ========================  ==========  ==========
1         rising (dH1 > delta)      + (swing)   - (flex)
2         near its top              0           +
3         falling (dH1 < -delta)    - (stance)  +
4         near its bottom           0           +
========  ========================  ==========  ==========

(+ = extension, - = flexion, 0 = no drive; the table's right-leg column is the left one two stages on, which the
anti-phase CPGs produce by themselves.) Motor voltage = amplitude x sign.

Control selection: the reflex drives while the foot contact switches report; when neither foot has touched for
``missing_ticks`` ticks, the CPG takes over at the first tick where its hip commands agree in sign with those
the reflex gave on the last tick with contact, on every hip the reflex was driving (at least a quarter of the
larger drive) (the paper: "the coherence ... is monitored through its phase before the switching occurs");
contacts present again for ``missing_ticks`` ticks hand control back. A one-tick rule misfires during normal
walking (modelling notes), hence the duration.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Drive signs (hip, knee) of stages 1-4 (Table 1, left leg).
STAGE_SIGNS = np.array([[1.0, -1.0], [0.0, 1.0], [-1.0, 1.0], [0.0, 1.0]])


def stages(h1: np.ndarray, previous_h1: np.ndarray, delta: float = 0.01) -> np.ndarray:
    """Stage index (0-3 for stages 1-4) of each leg's CPG output from its change over the last tick."""
    h1, previous = np.asarray(h1, dtype=float), np.asarray(previous_h1, dtype=float)
    rate = h1 - previous
    return np.where(rate > delta, 0, np.where(rate < -delta, 2, np.where(h1 >= 0, 1, 3)))


def stage_voltages(stage: np.ndarray, amplitude: float) -> np.ndarray:
    """(legs, 2) hip and knee motor voltages of each leg's stage."""
    return amplitude * STAGE_SIGNS[np.asarray(stage)]


@dataclass(frozen=True)
class SelectionState:
    """Which source drives (``cpg``), ticks since the last contact / with contacts, the reflex's last hip drive."""

    cpg: bool = False
    ticks_without_contact: int = 0
    ticks_with_contact: int = 0
    last_reflex_hips: tuple[float, float] = (0.0, 0.0)


def select(
    state: SelectionState,
    contacts: np.ndarray,
    reflex_voltage: np.ndarray,
    cpg_voltage: np.ndarray,
    *,
    missing_ticks: int = 20,
) -> tuple[SelectionState, np.ndarray]:
    """One tick of the control selection.

    Args:
        state: Selection state.
        contacts: (2,) foot contact signals (L, R) as the controller reads them.
        reflex_voltage: (4,) reflex motor voltages (L_hip, L_knee, R_hip, R_knee).
        cpg_voltage: (4,) CPG motor voltages, same order.
        missing_ticks: How long contacts must be absent (or back) before the source changes.

    Returns:
        New state and the (4,) voltages to apply.
    """
    touching = bool(np.any(np.asarray(contacts) > 0.5))
    without = 0 if touching else state.ticks_without_contact + 1
    with_ = state.ticks_with_contact + 1 if touching else 0
    hips = np.asarray(reflex_voltage)[[0, 2]]
    # The reference phase is the reflex's drive while it still walked: once the contacts are gone its output
    # is the paralysed one, which says nothing about the gait the CPGs learned.
    last_hips = (float(hips[0]), float(hips[1])) if touching and np.any(hips) else state.last_reflex_hips
    cpg = state.cpg
    if not cpg and without >= missing_ticks:
        reference = np.asarray(last_hips)
        driven = np.abs(reference) >= 0.25 * np.max(np.abs(reference))  # hips the reflex was really driving
        agree = np.sign(np.asarray(cpg_voltage)[[0, 2]]) == np.sign(reference)
        cpg = bool(np.any(driven) and np.all(agree[driven]))
    elif cpg and with_ >= missing_ticks:
        cpg = False
    new_state = SelectionState(cpg, without, with_, last_hips)
    return new_state, np.asarray(cpg_voltage if cpg else reflex_voltage, dtype=float)
