"""The two-level CPG step (eqs. A1-A5 of seed 000) compiled by numba: one call a step instead of ~40 NumPy calls.

:class:`~bioloco_gym.neural.two_level_cpg.TwoLevelNetwork` steps four legs' 16 neurons. On arrays that small
NumPy's per-call cost, not the arithmetic, sets the price (about 45 us a step, 50 steps an env step of the
pneumatic quadruped), so with numba installed (``pip install "bioloco_gym[fast]"``) the network steps through
:func:`step_network` instead. It performs the NumPy step's operations in the same order on the same operands:

- the synaptic sums ``f @ A`` as one fused multiply-add chain over the presynaptic neurons in order, which is what
  the BLAS micro-kernels NumPy's ``matmul`` calls on x86-64 compute (each product added by an FMA, starting from
  0; a zero weight adds an exact zero);
- the five conductances and their currents summed in the order of eq. A1 without fusing (numba does not
  contract ``a * b + c`` unless asked to with ``fastmath``);
- ``exp``, ``cosh`` and ``x ** 4`` from the C library, as NumPy's own loops call them on CPUs without AVX-512.

So on such a CPU the two give the same numbers bit for bit (``scripts/trajectory_fingerprint.py`` compares the
whole env), and elsewhere they agree to rounding (a test bounds the difference over 3 s of rhythm); so do networks
of a single leg, for which NumPy's ``matmul`` takes a matrix-vector kernel that sums in another order. A state set
from outside gets its gates from :func:`update_gates`, the step's own code, so that a compiled network steps alike
whether its state came from a step or not, on any CPU. Without numba nothing here is compiled and :data:`AVAILABLE`
is False.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, cast

import numpy as np

from bioloco_gym.compiled import AVAILABLE, compiled, jitable

__all__ = ["AVAILABLE", "step_network", "update_gates"]

if AVAILABLE:  # else the network keeps its NumPy step
    from numba import types
    from numba.extending import intrinsic

    def _fma_typing(typingctx: Any, a: Any, b: Any, c: Any) -> Any:
        """Numba's typing of the fused multiply-add: float64 operands, LLVM's ``llvm.fma`` (one rounding)."""
        signature = types.float64(types.float64, types.float64, types.float64)

        def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
            return builder.fma(*args)

        return signature, codegen

    #: a * b + c rounded once, callable from compiled code: the accumulate of the BLAS kernels.
    _fma = cast(Callable[[float, float, float], float], intrinsic(_fma_typing))

    @jitable
    def _robot_gates(
        v: np.ndarray,
        gates: np.ndarray,
        robot: int,
        v_th: float,
        per_neuron: np.ndarray,
        gate_offset: np.ndarray,
        gate_scale: np.ndarray,
    ) -> None:  # pragma: no cover - compiled into its callers
        """The gates of one robot's present V (``gates[:, robot]``); f = 0 below V_th (A4)."""
        n_legs, n = v.shape[1], v.shape[2]
        for leg in range(n_legs):
            for i in range(n):
                v_now = v[robot, leg, i]
                # f(V), then the NaP and K gates, which only type-1 neurons use.
                for row in range(4 if per_neuron[3, i] != 0.0 else 1):
                    gates[row, robot, leg, i] = 1.0 / (np.exp((v_now - gate_offset[row, i]) / gate_scale[row, i]) + 1.0)
                if not v_now >= v_th:
                    gates[0, robot, leg, i] = 0.0 * gates[0, robot, leg, i]

    @compiled
    def update_gates(
        v: np.ndarray,
        gates: np.ndarray,
        v_th: float,
        per_neuron: np.ndarray,
        gate_offset: np.ndarray,
        gate_scale: np.ndarray,
    ) -> None:  # pragma: no cover - compiled; tests compare it with the NumPy step
        """The gates of a state that was set, not stepped (reset, a pickle), as :func:`step_network` computes them.

        So a compiled network's numbers do not depend on whether its state came from a step or from outside: on a
        CPU where NumPy's ``exp`` is not the C library's (AVX-512) NumPy's gates would differ from the step's in the
        last bit.
        """
        for robot in range(v.shape[0]):
            _robot_gates(v, gates, robot, v_th, per_neuron, gate_offset, gate_scale)

    @compiled
    def step_network(
        v: np.ndarray,
        h: np.ndarray,
        gates: np.ndarray,
        feedback: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
        drive_input: np.ndarray,
        coupling: np.ndarray,
        scalars: np.ndarray,
        per_neuron: np.ndarray,
        reversal: np.ndarray,
        gate_offset: np.ndarray,
        gate_scale: np.ndarray,
        synaptic: np.ndarray,
        coupling_input: np.ndarray,
        steps: int,
    ) -> None:  # pragma: no cover - compiled; tests compare it with the NumPy step
        """``steps`` exponential-Euler steps of G robots' L legs under one feedback, in place.

        Args:
            v: (G, L, 16) membrane potentials, overwritten with the next step's.
            h: (G, L, 16) NaP inactivation, likewise.
            gates: (4, G, L, 16) f(V), m_NaP, m_K, h_NaP,inf of the present V, overwritten with the next V's.
            feedback: (G, L) leg-load feedback of eq. A5.
            a: (16, 16) excitatory weights (pre, post).
            b: (16, 16) inhibitory weights (pre, post).
            drive_input: (16,) c_i d.
            coupling: (2 L, L) inter-leg weights, excitatory rows then inhibitory ones (receiving leg first); (0, L)
                for none.
            scalars: dt (ms), C, V_th, w (feedback gain), g_SynE, g_SynI, g_L.
            per_neuron: (4, 16) g_NaP, g_K, tau_h,max and 1 for type-1 neurons (0 for interneurons, whose
                m_NaP, m_K and h_NaP,inf rows of ``gates`` the step leaves as they are).
            reversal: (5, 16) reversal potentials of g_NaP, g_K, g_L, g_SynE, g_SynI.
            gate_offset: (4, 16) offsets of the logistics 1 / (1 + exp((V - offset) / scale)).
            gate_scale: (4, 16) their scales.
            synaptic: (2, L, 16) work buffer.
            coupling_input: (2 L, 2) work buffer.
            steps: How many steps.
        """
        dt, capacitance, v_th, gain = scalars[0], scalars[1], scalars[2], scalars[3]
        g_syn_e, g_syn_i, g_leak = scalars[4], scalars[5], scalars[6]
        n_robots, n_legs, n = v.shape
        has_coupling = coupling.shape[0] > 0
        for _ in range(steps):
            for robot in range(n_robots):
                f = gates[0, robot]
                # Synaptic inputs of eq. A3 from the present outputs, before any potential moves.
                for leg in range(n_legs):
                    for i in range(n):
                        exc = 0.0
                        inh = 0.0
                        for j in range(n):
                            exc = _fma(f[leg, j], a[j, i], exc)
                            inh = _fma(f[leg, j], b[j, i], inh)
                        synaptic[0, leg, i] = exc + drive_input[i]
                        synaptic[1, leg, i] = inh
                    synaptic[1, leg, 0] += gain * feedback[robot, leg]  # the leg load inhibits RG-F (A5)
                if has_coupling:  # RG-F couples to RG-F, RG-E to RG-E
                    for row in range(2 * n_legs):
                        for k in range(2):
                            acc = 0.0
                            for leg in range(n_legs):
                                acc = _fma(coupling[row, leg], f[leg, k], acc)
                            coupling_input[row, k] = acc
                    for leg in range(n_legs):
                        for k in range(2):
                            synaptic[0, leg, k] += coupling_input[leg, k]
                            synaptic[1, leg, k] += coupling_input[n_legs + leg, k]
                for leg in range(n_legs):
                    for i in range(n):
                        v_old, h_old = v[robot, leg, i], h[robot, leg, i]
                        g_na = per_neuron[0, i] * gates[1, robot, leg, i] * h_old
                        g_k = gates[2, robot, leg, i] ** 4.0 * per_neuron[1, i]
                        g_exc = synaptic[0, leg, i] * g_syn_e
                        g_inh = synaptic[1, leg, i] * g_syn_i
                        # V relaxes towards the conductance-weighted mean of the reversal potentials over the step.
                        g_total = g_na + g_k + g_leak + g_exc + g_inh
                        current = g_na * reversal[0, i]
                        current = current + g_k * reversal[1, i]
                        current = current + g_leak * reversal[2, i]
                        current = current + g_exc * reversal[3, i]
                        current = current + g_inh * reversal[4, i]
                        v_inf = current / g_total
                        decay = np.exp(-dt * g_total / capacitance)
                        v[robot, leg, i] = (v_old - v_inf) * decay + v_inf
                        if per_neuron[3, i] == 0.0:
                            # An interneuron has no NaP current: h stays 0 (the NumPy step's product with 0 gives
                            # +0.0 too, since h_inf (1 - decay) >= 0) and its g_NaP, g_K are 0 whatever the gates.
                            h[robot, leg, i] = 0.0
                            continue
                        # h_NaP relaxes towards h_inf with tau_h,max / cosh((v + 51) / 8).
                        tau_h = per_neuron[2, i] / np.cosh((v_old + 51.0) / 8.0)
                        h_decay = np.exp(-dt / tau_h)
                        h_inf = gates[3, robot, leg, i]
                        h[robot, leg, i] = ((h_old - h_inf) * h_decay + h_inf) * per_neuron[3, i]
                _robot_gates(v, gates, robot, v_th, per_neuron, gate_offset, gate_scale)
