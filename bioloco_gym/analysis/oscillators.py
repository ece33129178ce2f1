"""Phase relations of oscillator outputs (``info["cpg"]``), independent of the body."""

from __future__ import annotations

import numpy as np

from bioloco_gym.analysis.gait import circular_mean, circular_sd


def oscillator_phases(outputs: np.ndarray) -> np.ndarray:
    """Phase (cycles in [0, 1)) of two-neuron oscillators from their outputs.

    Args:
        outputs: (T, n, 2) outputs (o_1, o_2) of n oscillators; o_1 = sin(phase), o_2 = cos(phase) for the
            SO(2) family.
    """
    outputs = np.asarray(outputs, dtype=float)
    if outputs.ndim != 3 or outputs.shape[-1] != 2:
        raise ValueError(f"outputs must be (T, n, 2), got {outputs.shape}")
    return np.mod(np.arctan2(outputs[..., 0], outputs[..., 1]) / (2 * np.pi), 1.0)


def crossing_phase_lags(outputs: np.ndarray, dt: float) -> np.ndarray:
    """Phase lag (cycles in [0, 1)) of each oscillator behind the first, from upward crossings of its mean.

    For oscillators without a phase variable (e.g. Matsuoka's half-centres): each output's last upward crossing of
    its own mean, against the first output's crossings and its mean cycle. NaN where an output does not cross.

    Args:
        outputs: (T, n) one output per oscillator, sampled every ``dt`` seconds.
        dt: Sampling interval, s.
    """
    y = np.asarray(outputs, dtype=float)
    y = y - y.mean(axis=0)
    rising = [np.flatnonzero((y[:-1, i] < 0) & (y[1:, i] >= 0)) for i in range(y.shape[1])]
    if len(rising[0]) < 2:
        return np.full(y.shape[1], np.nan)
    period = float(np.mean(np.diff(rising[0])))
    return np.array([((r[-1] - rising[0][-1]) / period) % 1.0 if len(r) else np.nan for r in rising])


def phase_differences(phases: np.ndarray, reference: int = 0) -> np.ndarray:
    """Phase of every oscillator after the reference one, cycles in [0, 1), per time step: (T, n)."""
    phases = np.asarray(phases, dtype=float)
    return np.mod(phases[:, reference : reference + 1] - phases, 1.0)


def true_runs(mask: np.ndarray, *, whole_only: bool = True) -> list[tuple[int, int]]:
    """``(start, end)`` index pairs (end exclusive) of the runs of True in a 1-D boolean series.

    E.g. the extensor phases ``f(RG-E) > f(RG-F)`` of one CPG. ``whole_only`` drops a run cut by either end of the
    series.
    """
    mask = np.asarray(mask, dtype=bool)
    if mask.ndim != 1:
        raise ValueError(f"mask must be 1-D, got shape {mask.shape}")
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    runs = zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist(), strict=True)
    return [(s, e) for s, e in runs if not whole_only or (s > 0 and e < len(mask))]


def cycle_averages(signal: np.ndarray, cycle_start: np.ndarray, bins: int = 20) -> np.ndarray:
    """Phase-locked average of a signal over oscillator cycles.

    Per column, the signal's mean in each of ``bins`` equal parts of every whole cycle, the cycles running from one
    rising edge of ``cycle_start`` to the next (e.g. from each extensor-phase onset: the foot switch per tenth of the
    cycle shows where a leg stands in its CPG's rhythm).

    Args:
        signal: (T, n) float or bool, e.g. the foot switch of n legs.
        cycle_start: (T, n) bool whose rising edges start the cycles.
        bins: parts per cycle.

    Returns:
        (n, bins); NaN in a column with fewer than two rising edges.
    """
    signal = np.asarray(signal, dtype=float)
    cycle_start = np.asarray(cycle_start, dtype=bool)
    if signal.shape != cycle_start.shape or signal.ndim != 2:
        raise ValueError(f"signal and cycle_start must be one (T, n) shape, got {signal.shape}, {cycle_start.shape}")
    out = np.full((signal.shape[1], bins), np.nan)
    for col in range(signal.shape[1]):
        onsets = [s for s, _ in true_runs(cycle_start[:, col], whole_only=False) if s > 0]
        if len(onsets) < 2:
            continue
        sums, counts = np.zeros(bins), np.zeros(bins)
        for start, end in zip(onsets[:-1], onsets[1:], strict=True):
            part = (np.arange(end - start) * bins) // (end - start)
            np.add.at(sums, part, signal[start:end, col])
            np.add.at(counts, part, 1.0)
        out[col] = sums / np.maximum(counts, 1.0)
    return out


def phase_locking(events: np.ndarray, cycle_starts: np.ndarray) -> tuple[float, float]:
    """Where in an oscillator's cycle a series of events falls, and how tightly: (circular mean, circular sd), cycles.

    Each event at time t between two cycle starts c_k <= t < c_{k+1} has the phase (t - c_k) / (c_{k+1} - c_k);
    events before the first or from the last start on are left out. A sd near 0 means the events lock to the
    oscillator (e.g. a foot landing at the same point of its CPG's cycle every stride); a sd of ~0.3 or more, that
    they drift through it. Times in any one unit (seconds, or row indices of the same series). NaN, NaN with
    fewer than two events in whole cycles.
    """
    events, starts = np.asarray(events, dtype=float), np.asarray(cycle_starts, dtype=float)
    k = np.searchsorted(starts, events, side="right") - 1
    inside = (k >= 0) & (k < len(starts) - 1)
    if np.count_nonzero(inside) < 2:
        return float("nan"), float("nan")
    k = k[inside]
    phases = (events[inside] - starts[k]) / (starts[k + 1] - starts[k])
    return circular_mean(phases), circular_sd(phases)
