"""McKibben pneumatic muscles driven by on/off valves (the pneumatic quadruped, seed 000, sections 2.1 and 2.3.2).

Three pieces, each a pure function on arrays of muscles:

* :func:`valve_open` — the paper's valve control: every 50 ms window a muscle is filled for the share
  f(V) / 0.6 of the window (f = 0.4 gives 33 ms filling, 17 ms venting) and vented for the rest;
* :func:`pressure_step` — first-order filling towards the 0.6 MPa supply while open and venting towards
  atmospheric pressure while closed, with a time constant (the hose and valve flow; 40 ms in the prototype);
* :func:`mckibben_force` — the static force law F = F_max (p / p_supply) [(1 - eps)^2 - (1 - eps_max)^2] /
  [1 - (1 - eps_max)^2], which gives the paper's 800 N at 0.6 MPa and no contraction and zero force at the 34 %
  maximum contraction (the Chou-Hannaford form, normalised; the modelling notes' prototype law).

Pressures in MPa (gauge), times in s, contraction eps = (L0 - L) / L0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, kw_only=True)
class MuscleParams:
    """McKibben muscle and valve parameters (seed 000, section 2.1; time constant from the modelling notes).

    Attributes:
        max_force: Tension at supply pressure and zero contraction, N (800).
        max_contraction: Contraction at which the force vanishes (0.34).
        supply_pressure: Compressor supply, MPa gauge (0.6).
        window_s: Valve control window (0.05 s).
        max_activity: Motoneuron output that opens a valve for the whole window (0.6).
        fill_tau_s: Time constant of filling and venting, s.
    """

    max_force: float = 800.0
    max_contraction: float = 0.34
    supply_pressure: float = 0.6
    window_s: float = 0.05
    max_activity: float = 0.6
    fill_tau_s: float = 0.04

    def __post_init__(self) -> None:
        if not 0.0 < self.max_contraction < 1.0:
            raise ValueError("max_contraction must lie in (0, 1)")
        if min(self.max_force, self.supply_pressure, self.window_s, self.max_activity, self.fill_tau_s) <= 0:
            raise ValueError("forces, pressures and times must be positive")


def fill_share(activity: np.ndarray, params: MuscleParams) -> np.ndarray:
    """Share of each 50 ms window a valve stays open: f(V) / 0.6, clipped to [0, 1]."""
    return np.clip(np.asarray(activity, dtype=float) / params.max_activity, 0.0, 1.0)


def valve_open(t: float, share: np.ndarray, params: MuscleParams) -> np.ndarray:
    """Whether each valve is open at time ``t``: open for the first ``share`` of every window."""
    phase = (t % params.window_s) / params.window_s
    return phase < np.asarray(share)


def pressure_step(pressure: np.ndarray, is_open: np.ndarray, dt: float, params: MuscleParams) -> np.ndarray:
    """Muscle pressures after ``dt``: exact first-order relaxation towards supply (open) or atmosphere (closed)."""
    target = np.where(is_open, params.supply_pressure, 0.0)
    return target + (np.asarray(pressure) - target) * np.exp(-dt / params.fill_tau_s)


def mckibben_force(pressure: np.ndarray, contraction: np.ndarray, params: MuscleParams) -> np.ndarray:
    """Tension (N, >= 0) of muscles at ``pressure`` (MPa) and ``contraction`` (share of rest length)."""
    rest = (1.0 - params.max_contraction) ** 2
    shape = ((1.0 - np.asarray(contraction)) ** 2 - rest) / (1.0 - rest)
    force = params.max_force * np.asarray(pressure) / params.supply_pressure * shape
    return np.maximum(force, 0.0)
