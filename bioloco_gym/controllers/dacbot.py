"""``BioLoco/DACBOT-v0``: DACBOT's adaptive parallel reflex- and decoupled-CPG-based controller (seed 002).

Env card
--------
Sensory preprocessing (eq. 1, :class:`~bioloco_gym.controllers.sensors.LowPass`), optional sensor failure
(:class:`~bioloco_gym.controllers.sensors.SensorFailure`), the RunBot-type reflex network
(:mod:`bioloco_gym.neural.reflex`) driving the four motors with voltages U = G (r_E - r_F), at the paper's 20 Hz
(one env step = one tick). The decoupled AFDC CPGs and the control selection are not built yet
(``controller="adaptive"`` raises); see the README's DACBOT section.

Action (Box(-1, 1, (2,))): ``motor_gain`` G (1.0 - 3.0, paper 2.2) and ``aea_threshold`` Theta_A (75 - 120 deg,
DACBOT gait profile 95).

Observation: the body's 12 values. ``info["cpg"]``: a (2, 2) array of zeros until the CPGs exist.

Arguments (besides the body's): ``controller`` (``"reflex"``), ``sensor_failure_time`` (s or None),
``feedback`` (False: the controller reads no sensors at all, as after a failure at t = 0).

Version history: v0, first release.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.controllers.sensors import LowPass, SensorFailure
from bioloco_gym.envs.dacbot_body import DACBOTBodyEnv
from bioloco_gym.neural.reflex import ReflexParams, ReflexState, reflex_initial_state, reflex_step

CONTROLLERS = ("reflex",)


class DACBOTController(ControllerWrapper):
    """Reflex control of DACBOT; see the module docstring."""

    param_specs = (
        ParamSpec(name="motor_gain", low=1.0, high=3.0, unit="V", doc="G of eq. 3 (hips; knees scale with it)"),
        ParamSpec(name="aea_threshold", low=75.0, high=120.0, unit="deg", doc="anterior extreme angle Theta_A"),
    )

    def __init__(
        self,
        env: gym.Env[np.ndarray, np.ndarray],
        *,
        controller: str = "reflex",
        sensor_failure_time: float | None = None,
        feedback: bool = True,
    ) -> None:
        if controller not in CONTROLLERS:
            raise ValueError(
                f"controller must be one of {list(CONTROLLERS)} ('adaptive' is not built yet), got {controller!r}"
            )
        if not isinstance(env.unwrapped, DACBOTBodyEnv):
            raise TypeError("DACBOTController wraps a DACBOTBodyEnv")
        self.dacbot: DACBOTBodyEnv = env.unwrapped
        self.controller = controller
        self.feedback = bool(feedback)
        self.failure = SensorFailure(0.0 if not feedback else sensor_failure_time)
        self.angle_filter = LowPass()
        self.contact_filter = LowPass()
        self.reflex = ReflexParams()
        self._state: ReflexState = reflex_initial_state(np.full(2, 90.0))
        super().__init__(env, controller=controller, sensor_failure_time=sensor_failure_time, feedback=feedback)

    def reset_controller(self, rng: np.random.Generator) -> None:
        self.failure.reset()
        self.angle_filter.reset()
        self.contact_filter.reset()
        self._state = reflex_initial_state(self.dacbot.joint_angles_deg[[0, 2]])

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        gain, theta_a = values
        angles, contacts = self.failure(
            float(self.dacbot.data.time), self.dacbot.joint_angles_deg, self.dacbot.foot_contact().astype(float)
        )
        angles = self.angle_filter(angles)
        contacts = self.contact_filter(contacts)
        self._state, voltage = reflex_step(
            self._state, self.reflex, angles, contacts, hip_gain=gain, aea_threshold=theta_a
        )
        # Body actions are normalised by the motors' 2.2 V range; the tick takes voltages directly.
        return voltage

    def controller_observation(self) -> np.ndarray:
        return np.zeros(0)

    def cpg_info(self) -> Any:
        return np.zeros((2, 2))


def make_dacbot(**kwargs: Any) -> DACBOTController:
    """Entry point of the (not yet registered) ``BioLoco/DACBOT-v0`` (kwargs: the env card's)."""
    return make_stack(DACBOTBodyEnv, DACBOTController, **kwargs)
