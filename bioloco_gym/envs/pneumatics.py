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

from bioloco_gym.compiled import compiled, jitable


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
    return _valve_open(t, np.asarray(share), params.window_s)


def pressure_step(pressure: np.ndarray, is_open: np.ndarray, dt: float, params: MuscleParams) -> np.ndarray:
    """Muscle pressures after ``dt``: exact first-order relaxation towards supply (open) or atmosphere (closed)."""
    return _relaxed_pressure(np.asarray(pressure), is_open, dt, params.supply_pressure, params.fill_tau_s)


def mckibben_force(pressure: np.ndarray, contraction: np.ndarray, params: MuscleParams) -> np.ndarray:
    """Tension (N, >= 0) of muscles at ``pressure`` (MPa) and ``contraction`` (share of rest length)."""
    return _tension(
        np.asarray(pressure), np.asarray(contraction), params.max_force, params.max_contraction, params.supply_pressure
    )


def muscle_constants(params: MuscleParams) -> tuple[float, float, float, float, float]:
    """The scalars :func:`muscle_tick` takes after ``dt``: window, supply pressure, time constant, F_max, eps_max."""
    return params.window_s, params.supply_pressure, params.fill_tau_s, params.max_force, params.max_contraction


# The formulas, once each: plain NumPy when called from Python, compiled into muscle_tick where numba is installed.
@jitable
def _valve_open(t: float, share: np.ndarray, window: float) -> np.ndarray:
    phase = (t % window) / window
    return phase < share


@jitable
def _relaxed_pressure(pressure: np.ndarray, is_open: np.ndarray, dt: float, supply: float, tau: float) -> np.ndarray:
    target = np.where(is_open, supply, 0.0)
    return target + (pressure - target) * np.exp(-dt / tau)


@jitable
def _tension(
    pressure: np.ndarray, contraction: np.ndarray, max_force: float, max_contraction: float, supply: float
) -> np.ndarray:
    rest = (1.0 - max_contraction) ** 2
    shape = ((1.0 - contraction) ** 2 - rest) / (1.0 - rest)
    force = max_force * pressure / supply * shape
    return np.maximum(force, 0.0)


@compiled
def muscle_tick(
    t: float,
    share: np.ndarray,
    pressure: np.ndarray,
    tendon_lengths: np.ndarray,
    tendons: np.ndarray,
    standing_length: np.ndarray,
    rest_length: np.ndarray,
    dt: float,
    window: float,
    supply: float,
    tau: float,
    max_force: float,
    max_contraction: float,
    ctrl: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One control tick of the muscles in one call: valves, pressures, tensions and the tendon motors' controls.

    The same formulas as :func:`valve_open`, :func:`pressure_step` and :func:`mckibben_force` (the functions they
    share), compiled where numba is installed (:mod:`bioloco_gym.compiled`), plain NumPy otherwise.

    Args:
        t: Time at the tick's start (s).
        share: (muscles,) the window's valve duties.
        pressure: (muscles,) pressures at ``t`` (MPa).
        tendon_lengths: MuJoCo's ``ten_length``; ``tendons`` the muscles' tendon ids in it.
        tendons: See ``tendon_lengths``.
        standing_length: (muscles,) each muscle's length at the standing pose (its tendon's zero), m.
        rest_length: (muscles,) each muscle's relaxed length L0, m.
        dt: The tick (s).
        window: Valve window (s).
        supply: Supply pressure (MPa).
        tau: Filling and venting time constant (s).
        max_force: F_max (N).
        max_contraction: eps_max.
        ctrl: MuJoCo's ``ctrl``, whose first (muscles,) entries, the tendon motors', are overwritten with minus the
            tensions (a tendon motor pulls with negative force).

    Returns:
        The pressures after ``dt``, the tensions at them, and each muscle's pressure rise (>= 0) over the tick.
    """
    new = _relaxed_pressure(pressure, _valve_open(t, share, window), dt, supply, tau)
    rise = np.maximum(new - pressure, 0.0)
    contraction = 1.0 - (standing_length + tendon_lengths[tendons]) / rest_length
    tension = _tension(new, contraction, max_force, max_contraction, supply)
    ctrl[: tension.shape[0]] = -tension
    return new, tension, rise
