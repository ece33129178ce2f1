"""Discrete-time SO(2) oscillator with local ground-reaction-force feedback (Lilibot's decoupled CPGs).

Implements the CPG of Sun et al. (Lilibot, seed 004, Fig. 6) as written in the lab's public code
(controllers.md 5.1-5.2, "version B"): per leg, two neurons with tanh transfer,

    a_1(t+1) =  W11 o_1(t) + (W12 + MI) o_2(t) + B - gamma F~ cos(o_1(t))
    a_2(t+1) = -(W12 + MI) o_1(t) + W22 o_2(t) + B - gamma F~ sin(o_2(t))
    o_i = tanh(a_i)

with W11 = W22 = 1.4, W12 = -W21 = 0.18 + MI and B = 0.01 (the paper's Fig. 6 gives W12 = 0.21, i.e.
MI = 0.03; the lab's configs use MI = 0.08), and F~ = F / (m g) the low-passed foot force of that leg only.
There is no term linking one leg's oscillator to another's: the four CPGs are decoupled, and their phase
relations can only arise through the body.

Name mapping: ``outputs`` = (o_1, o_2); ``mi`` = MI (frequency modulation); ``feedback_gain`` = gamma.
The leading axis is the batch (legs, or envs x legs); there are no loops over neurons.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_FEEDBACK_SHIFT = np.array([0.0, 0.5 * np.pi])


@dataclass(frozen=True, kw_only=True)
class SO2Params:
    """Parameters of a population of SO(2) CPGs (dimensionless; one tick = one update).

    Attributes:
        self_weight: W11 = W22.
        base_cross_weight: Off-diagonal weight at MI = 0 (0.18); W12 = base + MI, W21 = -(base + MI).
        bias: B1 = B2.
        mi: Frequency modulation input MI; larger is faster (0.08 gives 51.3 ticks per cycle).
        feedback_gain: gamma, weight of the normalised GRF on the activations.
    """

    self_weight: float = 1.4
    base_cross_weight: float = 0.18
    bias: float = 0.01
    mi: float = 0.08
    feedback_gain: float = 0.2

    def __post_init__(self) -> None:
        if not 0.0 <= self.mi <= 0.5:
            raise ValueError(f"mi must lie in [0, 0.5], got {self.mi}")
        if self.feedback_gain < 0:
            raise ValueError(f"feedback_gain must be >= 0, got {self.feedback_gain}")


def so2_initial_outputs(n: int, phases: np.ndarray | None = None, radius: float = 0.2) -> np.ndarray:
    """Initial outputs (n, 2): all equal ("in phase", the paper's start) or on given phases (rad)."""
    if phases is None:
        return np.full((n, 2), radius)
    return radius * np.stack([np.sin(phases), np.cos(phases)], axis=-1)


def so2_step(
    outputs: np.ndarray,
    params: SO2Params,
    grf: np.ndarray,
    *,
    mi: np.ndarray | float | None = None,
    feedback_gain: np.ndarray | float | None = None,
) -> np.ndarray:
    """One tick of a batch of decoupled SO(2) CPGs.

    Args:
        outputs: (..., 2) neuron outputs o_1, o_2 at tick t.
        params: Shared parameters.
        grf: (...) normalised foot force F / (m g) of each oscillator's own leg.
        mi: Optional per-oscillator or per-call override of ``params.mi`` (the action of the controller env).
        feedback_gain: Optional override of ``params.feedback_gain``.

    Returns:
        (..., 2) outputs at tick t + 1 (a new array; ``outputs`` is not modified).
    """
    mi = params.mi if mi is None else mi
    gamma = params.feedback_gain if feedback_gain is None else feedback_gain
    w, c = params.self_weight, params.base_cross_weight + mi
    # Row-vector form a = o M + B with M = [[W11, W21], [W12, W22]]; cos(o - (0, pi/2)) = (cos o_1, sin o_2).
    weights = np.array([[w, -c], [c, w]])
    load = (gamma * np.asarray(grf))[..., None]
    return np.tanh(outputs @ weights + params.bias - load * np.cos(outputs - _FEEDBACK_SHIFT))


def so2_phase(outputs: np.ndarray) -> np.ndarray:
    """Oscillator phase in [0, 2 pi): the angle of (o_1, o_2) with o_1 = sin(phase), o_2 = cos(phase)."""
    return np.mod(np.arctan2(outputs[..., 0], outputs[..., 1]), 2 * np.pi)
