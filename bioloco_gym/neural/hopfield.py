"""Hopfield continuous neurons with thresholded sensory inputs: the building block of Liu et al.'s ML-CPG.

Liu, Xia, Zhang, Chen, "Multi-Layered CPG for Adaptive Walking of Quadruped Robots" (J. Bionic Eng. 2018; seed 001),
section 2.2, eq. 2:

    tau_i dy_i/dt = -y_i / R_i + sum_j T_ij g(y_j) + I_i,      g(y) = (1 + tanh(2 sigma y)) / 2
    I_i = (1 + sum_j exp(k_j (Theta_j - x_j)))^-1,              u_i = max(y_i, 0)

The feedback input I is near 1 only when *every* sensed value x_j exceeds its threshold Theta_j (a soft AND), so a
neuron driven by its upper layer (weight +1) and by I sits near 2 when its sensory condition holds and near 1
without it: the ML-CPG's pattern formation and motoneurons read "active" as u > 1 (eqs. 9, 15).

Eqs. 5-6: with W = (T + T^T) / 2 and mu_max its largest eigenvalue, a network whose gains g' never exceed sigma has
one and only one equilibrium if mu_max < 1 / (R sigma). The paper computes mu_max = 2 for its one-joint network
(eq. 4): such a network has no rhythm of its own, so any rhythm of the robot comes from the sensory inputs I.
Batch axis: the leading axes (legs, or envs x legs).
"""

from __future__ import annotations

import numpy as np

#: The one-joint interneuron network of eq. 4 (rows: receiving neuron; RG extensor, RG flexor, PF extensor, PF flexor).
ONE_JOINT_WEIGHTS = np.array(
    [
        [0.0, -1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0, 0.0],
        [1.0, -1.0, 0.0, -1.0],
        [-1.0, 1.0, -1.0, 0.0],
    ]
)


def activation(y: np.ndarray, sigma: float) -> np.ndarray:
    """g(y) = (1 + tanh(2 sigma y)) / 2 of eq. 2; its largest slope is sigma, at y = 0."""
    return 0.5 * (1.0 + np.tanh((2.0 * sigma) * y))


def feedback_input(margins: np.ndarray, slopes: np.ndarray | float) -> np.ndarray:
    """I = 1 / (1 + sum_j exp(-k_j m_j)) of eqs. 2, 13 and 14, over the last axis of ``margins``.

    Args:
        margins: (..., n) sensed value minus threshold, x_j - Theta_j, in each signal's unit (N, rad); a condition
            "x below Theta" enters as Theta - x.
        slopes: k_j, per unit of the margin: a scalar or (n,).

    Returns:
        (...) inputs in (0, 1): near 1 when every margin is well above zero, near 0 when any is well below.
    """
    # exp overflows past ~700; a clip at 50 keeps I exactly representable (e^-50 is below float resolution at 1).
    exponents = np.minimum(-np.asarray(slopes) * margins, 50.0)
    return 1.0 / (1.0 + np.exp(exponents).sum(axis=-1))


def largest_symmetric_eigenvalue(weights: np.ndarray) -> float:
    """mu_max of eq. 5: the largest eigenvalue of W = (T + T^T) / 2."""
    weights = np.asarray(weights, dtype=float)
    return float(np.linalg.eigvalsh(0.5 * (weights + weights.T)).max())


def has_unique_equilibrium(weights: np.ndarray, damping: float, sigma: float) -> bool:
    """The sufficient condition of eq. 6: mu_max < 1 / (R sigma) (one equilibrium, hence no intrinsic rhythm)."""
    return largest_symmetric_eigenvalue(weights) < 1.0 / (damping * sigma)


def euler_step(y: np.ndarray, drive: np.ndarray, tau: float, damping: float | np.ndarray, dt: float) -> np.ndarray:
    """One explicit Euler step of eq. 2: y + dt / tau (-y / R + drive), with ``drive`` = sum T g(y) + I.

    The reference form; :func:`bioloco_gym.neural.mlcpg.mlcpg_step` computes the same step for a whole network in
    fewer array operations (a test holds the two equal).

    The leak alone needs dt < 2 tau R. The steep g (slope up to sigma) couples neurons strongly only while a state
    crosses y = 0, which the sensory inputs drive it through quickly; a caller keeps dt small against tau (the ML-CPG
    controller: 1 ms against 10 ms).
    """
    return y + (dt / tau) * (drive - y / damping)
