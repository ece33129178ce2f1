"""Gait metrics from foot-contact time series: period, duty factor, relative phase, gait label, convergence.

Phases are taken from touchdown events, as in the seed papers' gait diagrams (a leg's stance starts when
its foot force crosses a threshold). Raw contact flags of a light robot chatter at touchdown and graze the
ground in swing (modelling-notes.md), so contacts are debounced first: gaps shorter than ``fill_gap_s``
inside a stance are filled, then stance runs shorter than ``min_stance_s`` are dropped.

Relative phase of leg j (cycles in [0, 1)): for every stride of the reference leg (touchdown t0 to the next
touchdown t1), the first touchdown t of leg j in [t0, t1) gives (t - t0) / (t1 - t0); strides are averaged
on the circle. Quadruped legs are ordered ``LF, RF, LH, RH``, bipeds ``L, R``, reference = the first leg.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Quadruped gait templates: relative phase of (RF, LH, RH) to LF, in cycles. One comment per row.
QUADRUPED_GAITS: dict[str, tuple[float, float, float]] = {
    "pronk": (0.0, 0.0, 0.0),  # all four feet together
    "pace": (0.5, 0.0, 0.5),  # ipsilateral pairs together, left and right in anti-phase
    "trot": (0.5, 0.5, 0.0),  # diagonal pairs together
    "bound": (0.0, 0.5, 0.5),  # fore pair and hind pair, in anti-phase
    "walk": (0.5, 0.75, 0.25),  # lateral-sequence walk: LF, RH, RF, LH a quarter cycle apart
    "walk_diagonal": (0.5, 0.25, 0.75),  # diagonal-sequence walk: LF, LH, RF, RH (reported as "walk")
}
#: Biped templates: relative phase of R to L.
BIPED_GAITS: dict[str, tuple[float]] = {
    "alternating": (0.5,),  # left and right in anti-phase
    "hopping": (0.0,),  # both feet together
}


#: The label of a window in which no leg steps.
NO_STEPPING = "no_stepping"


@dataclass(frozen=True)
class GaitReport:
    """What :func:`gait_report` measures.

    Attributes:
        period: Median stride period over stepping legs, s (NaN if no leg steps).
        duty_factor: Stance share of each leg over the analysed window.
        relative_phase: Per leg, cycles in [0, 1) after the reference leg (NaN for a leg that does not step).
        label: Gait name (quadrupeds: pronk, pace, trot, bound, walk, irregular; bipeds: alternating,
            hopping, irregular; any robot: ``no_stepping`` when no leg makes two touchdowns in the window, e.g.
            feet that never leave the ground or never reach it).
        converged_at: First time (s) after which the per-stride phase relations stay within ``tolerance``
            of their final values; None if they never settle.
        phase_spread: Per leg, circular standard deviation of the per-stride phases, cycles.
        stepping: Per leg, whether it made at least two touchdowns in the window.
        n_strides: Number of reference-leg strides in the window.
    """

    period: float
    duty_factor: tuple[float, ...]
    relative_phase: tuple[float, ...]
    label: str
    converged_at: float | None
    phase_spread: tuple[float, ...]
    stepping: tuple[bool, ...]
    n_strides: int


def debounce(contacts: np.ndarray, dt: float, fill_gap_s: float = 0.06, min_stance_s: float = 0.04) -> np.ndarray:
    """Contacts with short swing gaps filled and short stance blips removed, per leg.

    Args:
        contacts: (T, n_legs) bool.
        dt: Seconds per row.
        fill_gap_s: Swing runs shorter than this between two stances become stance.
        min_stance_s: Stance runs shorter than this (after filling) become swing.
    """
    c = np.asarray(contacts, dtype=bool).copy()
    if c.ndim != 2:
        raise ValueError(f"contacts must be (T, n_legs), got shape {c.shape}")
    for leg in range(c.shape[1]):
        _fill_runs(c[:, leg], value=False, max_len=int(round(fill_gap_s / dt)), interior_only=True)
        _fill_runs(c[:, leg], value=True, max_len=int(round(min_stance_s / dt)), interior_only=False)
    return c


def _fill_runs(x: np.ndarray, *, value: bool, max_len: int, interior_only: bool) -> None:
    """Flip runs of ``value`` shorter than ``max_len`` in place (interior runs only, if asked)."""
    if max_len <= 0 or len(x) == 0:
        return
    edges = np.flatnonzero(np.diff(x.astype(np.int8))) + 1
    starts = np.concatenate([[0], edges])
    ends = np.concatenate([edges, [len(x)]])
    for s, e in zip(starts, ends, strict=True):
        if x[s] == value and e - s < max_len:
            if interior_only and (s == 0 or e == len(x)):
                continue
            x[s:e] = not value


def touchdowns(contacts: np.ndarray) -> list[np.ndarray]:
    """Row indices of swing-to-stance transitions, per leg."""
    c = np.asarray(contacts, dtype=bool)
    rising = np.diff(c.astype(np.int8), axis=0) == 1
    return [np.flatnonzero(rising[:, leg]) + 1 for leg in range(c.shape[1])]


def leading_touchdowns(contacts: np.ndarray, leg_forward: np.ndarray) -> list[np.ndarray]:
    """Touchdowns at which the leg is ahead of the hip: steps, without the scuffs of a trailing foot.

    A foot lifting off behind the body can brush the ground at the start of its swing; its switch then reports a
    second touchdown per stride although the leg steps once. Counting only touchdowns with the leg forward (the
    modelling notes' rule for DACBOT) keeps one per step.

    Args:
        contacts: (n, legs) debounced contact flags.
        leg_forward: (n, legs) whether each leg is ahead of its hip (e.g. hip angle beyond vertical).

    Returns:
        Per leg, the row indices of its leading touchdowns.
    """
    forward = np.asarray(leg_forward, dtype=bool)
    return [events[forward[events, leg]] for leg, events in enumerate(touchdowns(contacts))]


def circular_mean(x: np.ndarray) -> float:
    """Mean of phases (cycles) on the circle, in [0, 1); NaN for none."""
    if len(x) == 0:
        return float("nan")
    z = np.exp(2j * np.pi * np.asarray(x)).mean()
    return float(np.mod(np.angle(z) / (2 * np.pi), 1.0))


def circular_sd(x: np.ndarray) -> float:
    """Circular standard deviation of phases (cycles): sqrt(-2 ln R) / 2 pi, R the mean resultant length."""
    if len(x) == 0:
        return float("nan")
    r = min(abs(np.exp(2j * np.pi * np.asarray(x)).mean()), 1.0)
    return float(np.sqrt(-2 * np.log(max(r, 1e-12))) / (2 * np.pi))


def circular_distance(a: np.ndarray | float, b: np.ndarray | float) -> np.ndarray:
    """Distance between phases in cycles, in [0, 0.5]."""
    d = np.mod(np.asarray(a) - np.asarray(b), 1.0)
    return np.minimum(d, 1.0 - d)


def stride_phases(events: list[np.ndarray], dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-stride relative phases of every leg to the reference leg (leg 0).

    Returns:
        Stride start times (s), shape (S,), and phases (S, n_legs) in cycles (NaN where a leg did not touch
        down during that stride).
    """
    ref = events[0]
    n_legs = len(events)
    if len(ref) < 2:
        return np.zeros(0), np.zeros((0, n_legs))
    phases = np.full((len(ref) - 1, n_legs), np.nan)
    for s, (t0, t1) in enumerate(zip(ref[:-1], ref[1:], strict=True)):
        phases[s, 0] = 0.0
        for leg in range(1, n_legs):
            inside = events[leg][(events[leg] >= t0) & (events[leg] < t1)]
            if len(inside):
                phases[s, leg] = (inside[0] - t0) / (t1 - t0)
    return ref[:-1] * dt, phases


def classify(relative_phase: np.ndarray, tolerance: float = 0.125) -> str:
    """Nearest gait template within ``tolerance`` cycles on every leg, else ``"irregular"``."""
    phase = np.asarray(relative_phase, dtype=float)
    if phase.shape[0] == 4:
        templates: dict[str, tuple[float, ...]] = dict(QUADRUPED_GAITS)
    elif phase.shape[0] == 2:
        templates = dict(BIPED_GAITS)
    else:
        raise ValueError(f"gait labels exist for 2 or 4 legs, got {phase.shape[0]}")
    if np.any(np.isnan(phase)):
        return "irregular"
    best, best_err = "irregular", np.inf
    for name, template in templates.items():
        err = float(np.max(circular_distance(phase[1:], np.array(template))))
        if err <= tolerance and err < best_err:
            best, best_err = name, err
    return "walk" if best == "walk_diagonal" else best


def converged_time(times: np.ndarray, phases: np.ndarray, tolerance: float = 0.1, min_strides: int = 3) -> float | None:
    """First stride time after which every later stride's phases stay within ``tolerance`` of the final ones.

    The final phase relation is the circular mean of the last ``min_strides`` strides; None if the stable tail
    is shorter than ``min_strides`` strides (the phases never settle).
    """
    if len(times) < min_strides:
        return None
    final = np.array([circular_mean(p[~np.isnan(p)]) for p in phases[-min_strides:].T])
    within = np.all(circular_distance(phases, final) <= tolerance, axis=1)  # NaN compares False
    tail = len(within)
    while tail > 0 and within[tail - 1]:
        tail -= 1
    if len(within) - tail < min_strides:
        return None
    return float(times[tail])


def gait_report(
    contacts: np.ndarray,
    dt: float,
    *,
    window_s: float | None = None,
    tolerance: float = 0.125,
    convergence_tolerance: float = 0.1,
    fill_gap_s: float = 0.06,
    min_stance_s: float = 0.04,
) -> GaitReport:
    """Gait metrics of a contact time series.

    Args:
        contacts: (T, n_legs) bool, legs in the env's ``leg_names`` order.
        dt: Seconds per row.
        window_s: Analyse period, duty factor, phases and label over the last ``window_s`` seconds only
            (convergence always uses the whole series). None: the whole series.
        tolerance: Label tolerance in cycles on every leg's phase.
        convergence_tolerance: Tolerance of ``converged_at`` in cycles.
        fill_gap_s: Debounce: longest swing gap filled (s).
        min_stance_s: Debounce: shortest stance kept (s).
    """
    c = debounce(contacts, dt, fill_gap_s, min_stance_s)
    n_rows, n_legs = c.shape
    events = touchdowns(c)
    start = 0 if window_s is None else max(0, n_rows - int(round(window_s / dt)))
    window_events = [e[e >= start] for e in events]
    stepping = tuple(len(e) >= 2 for e in window_events)
    periods = [np.median(np.diff(e)) * dt for e, ok in zip(window_events, stepping, strict=True) if ok]
    period = float(np.median(periods)) if periods else float("nan")
    duty = tuple(float(x) for x in c[start:].mean(axis=0))

    _, window_phases = stride_phases(window_events, dt)
    rel = np.full(n_legs, np.nan)
    spread = np.full(n_legs, np.nan)
    for leg in range(n_legs):
        if stepping[leg] and stepping[0]:
            p = window_phases[:, leg]
            p = p[~np.isnan(p)]
            rel[leg], spread[leg] = circular_mean(p), circular_sd(p)
    label = classify(rel, tolerance) if n_legs in (2, 4) else "irregular"
    if label != "irregular" and np.nanmax(spread) > tolerance:
        label = "irregular"  # the mean matches a template but the strides do not hold it
    times, phases = stride_phases(events, dt)
    converged_at = converged_time(times, phases, convergence_tolerance)
    if not any(stepping):
        # Standing, or hanging clear of the ground: no gait to call irregular, and none to have converged to.
        label, converged_at = NO_STEPPING, None
    return GaitReport(
        period=period,
        duty_factor=duty,
        relative_phase=tuple(float(x) for x in rel),
        label=label,
        converged_at=converged_at,
        phase_spread=tuple(float(x) for x in spread),
        stepping=stepping,
        n_strides=len(window_phases),
    )
