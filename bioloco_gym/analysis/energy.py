"""Energetics: specific resistance / cost of transport and speed."""

from __future__ import annotations

import numpy as np


def specific_resistance(power: np.ndarray, dt: float, distance: float, weight: float) -> float:
    """Specific resistance epsilon = E / (m g d), eq. 5 of the Lilibot paper (= dimensionless cost of transport).

    Args:
        power: Actuator power per step, W.
        dt: Seconds per power sample.
        distance: Distance travelled, m (NaN is returned for d <= 0: the robot did not move forward).
        weight: m g, N.
    """
    if distance <= 0:
        return float("nan")
    energy = float(np.sum(power) * dt)
    return energy / (weight * distance)


def mean_speed(x_velocity: np.ndarray) -> float:
    """Mean forward speed, m/s."""
    return float(np.mean(x_velocity)) if len(x_velocity) else float("nan")
