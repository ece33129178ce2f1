"""Phase relations of oscillator outputs (``info["cpg"]``), independent of the body."""

from __future__ import annotations

import numpy as np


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


def phase_differences(phases: np.ndarray, reference: int = 0) -> np.ndarray:
    """Phase of every oscillator after the reference one, cycles in [0, 1), per time step: (T, n)."""
    phases = np.asarray(phases, dtype=float)
    return np.mod(phases[:, reference : reference + 1] - phases, 1.0)
