"""Lilibot's vestibular reflex: body inclination extends the downhill legs and flexes the uphill ones.

Sun et al. (Lilibot, seed 004, section 2.3.2 and Fig. 7), in the form of the lab's code (controllers.md 5.5):
per leg, s = W_r roll + W_p pitch (signs make s > 0 when the leg is on the downhill side), then

    n1 = sigma(s + 4),  n2 = sigma(s - 4),  n3 = n1 + n2 - 1            (soft dead zone and saturation)
    n5(t+1) = 0.999 n5(t) + 0.011 n3,   n6(t+1) = 0.999 n6(t) - 0.015 n3  (leaky integrators)
    hip 2 += 0.65 n5 (times the leg's extension sign),  knee += 0.5 n6

so that an inclination is integrated into a leg-length change until the body is level again. The paper's
weights |W_r| = 75, |W_p| = 70; the whole reflex can be scaled by ``gain`` (the controller's action).
Batch axis: legs.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass(frozen=True, kw_only=True)
class VestibularParams:
    """Parameters of the vestibular reflex (rad in, rad out).

    Attributes:
        roll_weight: |W_r|, per rad of roll.
        pitch_weight: |W_p|, per rad of pitch.
        leak: Retention of the integrators n5, n6 per tick.
        hip_rate: Integration rate of n5.
        knee_rate: Integration rate of n6 (negative: the knee extends where the hip does not).
        hip_out: Output weight to hip 2 (rad).
        knee_out: Output weight to the knee (rad).
        gain: Overall scale of the reflex (1 = the paper's values, 0 = off).
    """

    roll_weight: float = 75.0
    pitch_weight: float = 70.0
    leak: float = 0.999
    hip_rate: float = 0.011
    knee_rate: float = -0.015
    hip_out: float = 0.65
    knee_out: float = 0.5
    gain: float = 1.0

    def __post_init__(self) -> None:
        if not 0.0 < self.leak <= 1.0:
            raise ValueError(f"leak must lie in (0, 1], got {self.leak}")
        if self.gain < 0:
            raise ValueError(f"gain must be >= 0, got {self.gain}")

    # Cached: the per-tick update would otherwise build these arrays every tick.
    @cached_property
    def integration_rates(self) -> np.ndarray:
        """(hip_rate, knee_rate) as an array."""
        return np.array([self.hip_rate, self.knee_rate])

    @cached_property
    def output_weights(self) -> np.ndarray:
        """(hip_out, knee_out) as an array."""
        return np.array([self.hip_out, self.knee_out])


def vestibular_step(
    state: np.ndarray,
    params: VestibularParams,
    roll: float,
    pitch: float,
    roll_side: np.ndarray,
    pitch_side: np.ndarray,
    *,
    gain: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """One tick of the per-leg reflexes.

    Args:
        state: (legs, 2) integrator states n5, n6.
        params: Reflex parameters.
        roll: Body roll (rad, right side down positive).
        pitch: Body pitch (rad, nose down positive).
        roll_side: (legs,) +1 for legs that go down when roll is positive (right legs), else -1.
        pitch_side: (legs,) +1 for legs that go down when pitch is positive (front legs), else -1.
        gain: Optional override of ``params.gain``.

    Returns:
        New state (legs, 2) and joint offsets (legs, 2): hip-2 extension term and knee term (rad).
    """
    g = params.gain if gain is None else gain
    s = params.roll_weight * roll_side * roll + params.pitch_weight * pitch_side * pitch
    # sigma(s + 4) + sigma(s - 4) - 1, written with tanh (sigma(x) = (1 + tanh(x / 2)) / 2).
    n3 = 0.5 * (np.tanh(0.5 * s + 2.0) + np.tanh(0.5 * s - 2.0))
    new_state = params.leak * state + (g * n3)[:, None] * params.integration_rates
    return new_state, new_state * params.output_weights
