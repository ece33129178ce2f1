"""A treadmill belt whose speed follows a schedule, for any robot that walks on one (DACBOT, the pneumatic quadruped).

The belt is a long box on a slide joint driven by a stiff velocity servo (``belt`` actuator in the scene); the
robot walks on its top surface. Speed over the belt is the robot's ground speed plus the belt speed.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from bioloco_gym.validation import keyframes, non_negative

BeltSpeed = float | Sequence[Sequence[float]]


class BeltSchedule:
    """Belt speed over time: a constant (m/s) or keyframes ``[(t, speed), ...]`` linearly interpolated.

    The belt starts from rest and ramps to the first speed over ``ramp_s`` seconds (a standing robot on an
    instantly moving belt is swept off its feet; the prototype needed the ramp).

    Raises:
        ValueError: on negative or non-finite speeds or times, non-increasing times or a malformed schedule.
    """

    def __init__(self, speed: BeltSpeed, ramp_s: float = 2.0) -> None:
        if np.ndim(speed) == 0:
            keys = np.array([[0.0, non_negative("belt_speed (m/s)", speed)]])
        else:
            keys = keyframes("belt_speed", speed, ("time_s", "speed_m_s"), strictly_rising=True)
            if np.any(keys[:, 1] < 0):
                raise ValueError(f"belt_speed must have speeds >= 0, got {speed!r}")
        self.keys = keys
        self.ramp_s = float(ramp_s)
        # A constant belt skips np.interp (called every sensor sample; it returns the one speed for any t).
        self._constant = float(keys[0, 1]) if len(keys) == 1 else None

    def __call__(self, t: float) -> float:
        """Belt speed (m/s) at time ``t``."""
        speed = self._constant if self._constant is not None else float(np.interp(t, self.keys[:, 0], self.keys[:, 1]))
        return speed * min(1.0, t / self.ramp_s) if self.ramp_s > 0 else speed


class Treadmill:
    """Drives the belt of a compiled scene: the slide joint ``belt`` and the velocity actuator ``belt``."""

    def __init__(self, model: mujoco.MjModel, schedule: BeltSchedule) -> None:
        self.schedule = schedule
        self._actuator = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "belt")
        joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "belt")
        if self._actuator < 0 or joint < 0:
            raise ValueError("the scene has no 'belt' joint and actuator")
        self._dof = int(model.jnt_dofadr[joint])

    def drive(self, data: mujoco.MjData) -> None:
        """Set the belt's velocity command for the current time (the belt runs towards -x)."""
        data.ctrl[self._actuator] = -self.schedule(float(data.time))

    def speed(self, data: mujoco.MjData) -> float:
        """Measured belt speed (m/s, positive = running backwards under the robot)."""
        return -float(data.qvel[self._dof])
