"""An external push on the robot's trunk over a time window: every body env's ``push`` keyword.

Lilibot's compliance experiment (seed 004, section 3.2, Fig. 10) pushes the standing robot's body by hand from
about 3 s to 8.2 s and watches the legs yield and come back; the same perturbation is a push-recovery test for any
robot. The force (N, world frame) acts at the trunk's centre of mass through MuJoCo's ``xfrc_applied``, set at the
start of every control tick: on from the first tick that starts at or after ``start_s``, off from the first that
starts at or after ``start_s + duration_s`` (so in whole ticks, as a controller would see it).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, TypeGuard

import numpy as np

from bioloco_gym.validation import finite_number, non_negative, number_in

#: The ``push`` keyword's form: (start_s, duration_s, (fx, fy, fz)).
PushSpec = tuple[float, float, Sequence[float]]
#: How the ``push`` keyword is written, for error messages.
PUSH_FORM = "None or (start_s, duration_s, (fx, fy, fz)): seconds, seconds, newtons in the world frame"


@dataclass(frozen=True)
class Push:
    """A constant force on the trunk from ``start_s`` for ``duration_s`` seconds (module docstring)."""

    start_s: float
    duration_s: float
    force_n: tuple[float, float, float]

    def active(self, t: float, tolerance: float) -> bool:
        """Whether a tick that starts at time ``t`` lies in the window (``tolerance``: half a physics step)."""
        return self.start_s - tolerance <= t < self.start_s + self.duration_s - tolerance


def push_from_keyword(value: object) -> Push | None:
    """The ``push`` keyword's value as a :class:`Push` (None: no push).

    Raises:
        ValueError: unless ``value`` is None or (start_s >= 0, duration_s > 0, three finite force components).
    """
    if value is None:
        return None
    if not _three_items(value):
        raise ValueError(f"push must be {PUSH_FORM}, got {value!r}")
    start, duration, force = value
    if not _three_items(force):
        raise ValueError(f"push must be {PUSH_FORM}; its force is not three numbers: {force!r}")
    fx, fy, fz = (finite_number("push force component (N)", f) for f in force)
    return Push(
        start_s=non_negative("push start_s", start),
        duration_s=number_in("push duration_s", duration, 0.0, low_open=True),
        force_n=(fx, fy, fz),
    )


def _three_items(value: object) -> TypeGuard[Sequence[Any]]:
    """Whether ``value`` is a sequence (not a string or mapping) of three items."""
    return isinstance(value, Sequence | np.ndarray) and not isinstance(value, str | bytes) and len(value) == 3
