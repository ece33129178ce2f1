"""Adaptive SO(2) oscillator with fast dynamical coupling (AFDC; Nachstedt, Tetzlaff & Manoonpong 2017) for DACBOT.

DACBOT (seed 002, section 2.2.3, eqs. 4-10): an SO(2) pair H0, H1 with weights
w00 = w11 = alpha cos(phi), w01 = -w10 = alpha sin(phi), and a perturbation neuron H2 fed by the external
signal F (DACBOT: its own leg's preprocessed hip angle):

    H0(t+1) = tanh(w00 H0 + w01 H1 + w02 H2)          H1(t+1) = tanh(w10 H0 + w11 H1)
    H2(t+1) = tanh(w20 H0 + w2F F)                                                  (eqs. 7, 8)
    d phi   = mu w02 H2 w01 H1                                                       (eq. 9)
    d w02   = -A H0 H2 - B (w02 - w02_0)     d w20 = -A H0 H2 - B (w20 - w20_0)
    d w2F   =  A F H2  - B (w2F - w2F_0)                                             (eq. 10)

The paper's eq. 8a omits the w02 H2 term of H0 that eq. 9 implies; it is kept here as in the lab's code
(controllers.md 3.2). One update per control tick (a discrete map, no dt); frequency = phi / (2 pi) cycles per
tick for alpha = 1.01. The learning rules use the new outputs (the gorobots order). Batch axis: leading
(e.g. the two legs); oscillators in a batch are independent (decoupled).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, kw_only=True)
class AFDCParams:
    """Parameters of the AFDC (the paper's section 2.2.3 values).

    Attributes:
        alpha: SO(2) gain (1.01: near-harmonic, frequency ~ phi / 2 pi).
        phi0: Initial phi, rad per tick (0.08 pi: 0.04 cycles per tick, 0.8 Hz at 20 Hz).
        mu: Learning rate of phi.
        a: Hebbian rate A.
        b: Decay rate B towards the relaxation values.
        w02_0: Relaxation value of w02.
        w20_0: Relaxation value of w20.
        w2f_0: Relaxation value of w2F.
        initial_output: H0, H1 and H2 at the start (0.2).
    """

    alpha: float = 1.01
    phi0: float = 0.08 * np.pi
    mu: float = 1.0
    a: float = 1.0
    b: float = 0.01
    w02_0: float = 1.0
    w20_0: float = 0.0
    w2f_0: float = 0.01
    initial_output: float = 0.2

    def __post_init__(self) -> None:
        if not 0.0 < self.phi0 < np.pi:
            raise ValueError("phi0 must lie in (0, pi) rad per tick")
        if self.mu < 0 or self.a < 0 or self.b < 0:
            raise ValueError("mu, a and b must be >= 0")


@dataclass(frozen=True)
class AFDCState:
    """State of a batch of AFDCs: outputs (..., 3) of H0, H1, H2; phi (...); weights (..., 3) w02, w20, w2F."""

    outputs: np.ndarray
    phi: np.ndarray
    weights: np.ndarray

    @property
    def frequency(self) -> np.ndarray:
        """Oscillation frequency, cycles per tick."""
        return self.phi / (2 * np.pi)


def afdc_initial_state(n: int, params: AFDCParams) -> AFDCState:
    """``n`` oscillators started in phase (the paper's start: all outputs 0.2)."""
    return AFDCState(
        outputs=np.full((n, 3), params.initial_output),
        phi=np.full(n, params.phi0),
        weights=np.tile([params.w02_0, params.w20_0, params.w2f_0], (n, 1)).astype(float),
    )


def afdc_step(state: AFDCState, params: AFDCParams, signal: np.ndarray, *, mu: float | None = None) -> AFDCState:
    """One tick of a batch of AFDCs driven by ``signal`` (..., one value per oscillator; 0 = no input)."""
    mu = params.mu if mu is None else mu
    h0, h1, h2 = state.outputs[..., 0], state.outputs[..., 1], state.outputs[..., 2]
    w02, w20, w2f = state.weights[..., 0], state.weights[..., 1], state.weights[..., 2]
    c, s = params.alpha * np.cos(state.phi), params.alpha * np.sin(state.phi)
    # Filled column by column instead of np.stack, whose Python-level dispatch costs more than the arithmetic on
    # the two oscillators a robot has (the same for the weights and for the clip below).
    activity = np.empty(state.outputs.shape)
    activity[..., 0] = c * h0 + s * h1 + w02 * h2
    activity[..., 1] = -s * h0 + c * h1
    activity[..., 2] = w20 * h0 + w2f * signal
    outputs = np.tanh(activity)
    n0, n1, n2 = outputs[..., 0], outputs[..., 1], outputs[..., 2]
    phi = state.phi + mu * w02 * n2 * s * n1
    hebb = params.a * n0 * n2
    weights = np.empty(state.weights.shape)
    weights[..., 0] = w02 - hebb - params.b * (w02 - params.w02_0)
    weights[..., 1] = w20 - hebb - params.b * (w20 - params.w20_0)
    weights[..., 2] = w2f + params.a * signal * n2 - params.b * (w2f - params.w2f_0)
    return AFDCState(outputs, np.minimum(np.maximum(phi, 1e-4), np.pi - 1e-4), weights)
