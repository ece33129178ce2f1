"""Sensor-side pieces that compose with any controller: low-pass preprocessing and sensor failure injection.

They act on the sensor values a controller reads at each of its ticks (not on the RL observation), because a
neural controller reads its sensors once per tick, several times per env step.
"""

from __future__ import annotations

import numpy as np

from bioloco_gym.validation import non_negative


class LowPass:
    """First-order recurrent low-pass neuron y_t = w_r y_{t-1} + w_i s_t (DACBOT, seed 002, eq. 1: 0.8, 0.2).

    The state starts at the first reading, so a filter does not ramp up from zero after a reset.
    """

    def __init__(self, recurrent: float = 0.8, input_weight: float = 0.2) -> None:
        if not 0.0 <= recurrent < 1.0:
            raise ValueError("recurrent must lie in [0, 1)")
        self.recurrent = recurrent
        self.input_weight = input_weight
        self._y: np.ndarray | None = None

    def reset(self) -> None:
        """Forget the filter state."""
        self._y = None

    def __call__(self, raw: np.ndarray) -> np.ndarray:
        """Filter one reading (returns a new array)."""
        raw = np.asarray(raw, dtype=float)
        if self._y is None:
            # Start in steady state for this input: y = w_i s / (1 - w_r).
            self._y = raw * self.input_weight / (1.0 - self.recurrent)
        self._y = self.recurrent * self._y + self.input_weight * raw
        return self._y.copy()


class SensorFailure:
    """From ``time_s`` on, contacts read "off" and angles freeze at their last value (DACBOT, section 3.1.1).

    ``time_s = None`` never fails.
    """

    def __init__(self, time_s: float | None) -> None:
        self.time_s = None if time_s is None else non_negative("sensor_failure_time (s, or None)", time_s)
        self._frozen: np.ndarray | None = None

    def reset(self) -> None:
        """Working sensors again."""
        self._frozen = None

    def failed(self, t: float) -> bool:
        """Whether the sensors have failed at time ``t``."""
        return self.time_s is not None and t >= self.time_s

    def __call__(self, t: float, angles: np.ndarray, contacts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The angles and contacts the controller sees at time ``t``."""
        if not self.failed(t):
            return angles, contacts
        if self._frozen is None:
            self._frozen = np.asarray(angles, dtype=float).copy()
        return self._frozen, np.zeros_like(contacts)
