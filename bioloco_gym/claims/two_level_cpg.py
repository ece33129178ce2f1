"""The pneumatic quadruped's neural model alone (seed 000, Appendix A): its rhythm, and what leg load does to it.

Runs integrate a :class:`~bioloco_gym.neural.two_level_cpg.TwoLevelNetwork` at its 1 ms step without a body and drop
the first 3 s (the start-up); traces are the populations' outputs f(V), one row per ms.
"""

from __future__ import annotations

import numpy as np

from bioloco_gym.neural.two_level_cpg import IDX, TwoLevelNetwork, TwoLevelParams

#: Milliseconds dropped at the start of every run (the network settles onto its rhythm).
START_UP_MS = 3000


def network_run(drive: float, ms: int = 8000, legs: int = 1, motor_map: str = "fill_in") -> np.ndarray:
    """(ms - :data:`START_UP_MS`, legs, populations) outputs of the uncoupled network at tonic ``drive``, no load."""
    network = TwoLevelNetwork(TwoLevelParams(drive=drive, motor_map=motor_map), (legs,))
    out = []
    for _ in range(ms):
        network.step()
        out.append(network.outputs.copy())
    return np.array(out)[START_UP_MS:]


def period_ms(trace: np.ndarray) -> float | None:
    """Mean period (ms) of a 1 ms trace from its upward crossings of 0.25; None with fewer than three."""
    up = np.flatnonzero((trace[:-1] < 0.25) & (trace[1:] >= 0.25))
    return float(np.mean(np.diff(up))) if len(up) > 2 else None


def gated_feedback_run(
    gain: float,
    ms: int = 10000,
    drive: float = 1.4,
    window: tuple[float, float] = (0.0, np.inf),
    extensor_ms: float = 1.0,
) -> tuple[np.ndarray, np.ndarray]:
    """(RG-E, RG-F) outputs of one leg's network with a unit load fed back (eq. A5, gain w) while the extensor leads.

    The load stands for the robot's stance-gated load signal.

    ``window`` limits the load to part of each extensor phase: from ``window[0]`` to ``window[1]`` x ``extensor_ms``
    after the phase's onset (ms; the default: the whole phase), as a foot that lands late or lifts early.
    """
    network = TwoLevelNetwork(TwoLevelParams(drive=drive, feedback_gain=gain), (1,))
    ext, flex = [], []
    since_onset = 0  # ms into the current extensor phase
    for _ in range(ms):
        rg_e, rg_f = network.outputs[0, IDX["RG_E"]], network.outputs[0, IDX["RG_F"]]
        extensor = rg_e > rg_f
        since_onset = since_onset + 1 if extensor else 0
        loaded = extensor and window[0] * extensor_ms <= since_onset < window[1] * extensor_ms
        network.step(np.array([float(loaded)]))
        ext.append(rg_e)
        flex.append(rg_f)
    return np.array(ext[START_UP_MS:]), np.array(flex[START_UP_MS:])


def extensor_phase_ms(extensor: np.ndarray, flexor: np.ndarray) -> float:
    """Mean length (ms) of an extensor phase (RG-E leading) of a 1 ms trace."""
    period = period_ms(extensor)
    if period is None:
        raise ValueError("the trace holds fewer than three cycles, so it has no extensor phase length")
    return float(np.mean(extensor > flexor)) * period
