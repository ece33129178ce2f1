"""The ML-CPG network's Euler loop (eq. 2 of seed 001) compiled by numba: one call a control tick, not sixty.

:func:`bioloco_gym.neural.mlcpg.mlcpg_step` integrates the 24 Hopfield neurons of one robot at 1 ms, ten steps a
10 ms control tick, each step six NumPy calls on arrays of 24; on arrays that small the calls' own cost, not the
arithmetic, sets the price (about 45 us a tick, five ticks an env step). With numba installed (``pip install
"bioloco_gym[fast]"``) the loop runs as :func:`integrate` instead, the same operations in the same order:

    squashed = tanh(slope y);  y = (y decay + gain squashed) + offset

with ``gain squashed`` summed over the presynaptic neurons in order. NumPy's ``matmul`` hands that product to BLAS,
whose kernels sum in blocks and with fused multiply-adds, and NumPy's ``tanh`` is its own (AVX-512) loop where the
CPU has it; so the two agree to rounding, not bit for bit (a test bounds the difference over a long run). The body
has not seen the difference in any run measured (its trajectory bit for bit the same; a test, and the claims'
conditions up to 90 s): the motoneurons read only which PF neurons are active (u > 1, eq. 15), and a potential that
rounding could move across 1 is one the sensors are driving through it.
Without numba nothing here is compiled and :data:`AVAILABLE` is False.
"""

from __future__ import annotations

import numpy as np

from bioloco_gym.compiled import AVAILABLE, compiled

__all__ = ["AVAILABLE", "integrate"]


@compiled
def integrate(
    y: np.ndarray,
    gain: np.ndarray,
    decay: np.ndarray,
    offset: np.ndarray,
    slope: float,
    steps: int,
    squashed: np.ndarray,
) -> None:  # pragma: no cover - compiled; a test compares it with the NumPy loop
    """``steps`` Euler steps of eq. 2 in place on the flat potentials ``y``, as :func:`~.mlcpg.mlcpg_step` writes them.

    Args:
        y: (n,) potentials, updated in place.
        gain: (n, n) A = dt T / (2 tau).
        decay: (n,) 1 - dt / (tau R).
        offset: (n,) b = dt (T 1 / 2 + I) / tau, the inputs held over the steps.
        slope: 2 sigma.
        steps: How many steps.
        squashed: (n,) scratch for tanh(slope y).
    """
    n = y.shape[0]
    for _ in range(steps):
        for j in range(n):
            squashed[j] = np.tanh(slope * y[j])
        for i in range(n):
            coupled = 0.0
            for j in range(n):
                coupled += gain[i, j] * squashed[j]
            y[i] = y[i] * decay[i] + coupled + offset[i]
