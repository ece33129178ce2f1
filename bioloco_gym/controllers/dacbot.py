"""``BioLoco/DACBOT-v0`` (not registered yet): DACBOT's adaptive parallel reflex- and decoupled-CPG control (seed 002).

Env card (draft)
----------------
Sensory preprocessing (eq. 1, :class:`~bioloco_gym.controllers.sensors.LowPass`), optional sensor failure
(:class:`~bioloco_gym.controllers.sensors.SensorFailure`), the RunBot-type reflex network
(:mod:`bioloco_gym.neural.reflex`) giving motor voltages U = G (r_E - r_F); with ``controller="adaptive"`` (the
default) also two decoupled AFDC CPGs (:mod:`bioloco_gym.neural.afdc`), each fed only its own leg's filtered hip
angle rescaled to +-0.2, the Table 1 stage mapping of each CPG's H1 and the control selection
(:mod:`bioloco_gym.neural.stage_mapping`). 20 Hz, one env step = one tick.

Action (Box(-1, 1, (4,))): ``motor_gain`` G (1.0 - 3.0 V, paper 2.2), ``aea_threshold`` Theta_A (75 - 120 deg,
DACBOT gait profile 95), ``learning_rate`` mu (0 - 3, paper 1.0), ``cpg_amplitude`` (0 - 2.2 V).

Observation: the body's 12 values. ``info["cpg"]``: (2, 3), per leg the AFDC outputs H0, H1 and its frequency (Hz).

Arguments (besides the body's): ``controller`` (``"adaptive"``, ``"reflex"``), ``sensor_failure_time`` (s or
None), ``feedback`` (False: the controller reads no sensors at all, as after a failure at t = 0).

Status: the reflex does not walk over the belt in this model and steps irregularly, so the CPGs do not learn a
steady rhythm (README, DACBOT); the id stays unregistered until they do.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.controllers.sensors import LowPass, SensorFailure
from bioloco_gym.envs.dacbot_body import DACBOTBodyEnv
from bioloco_gym.neural.afdc import AFDCParams, AFDCState, afdc_initial_state, afdc_step
from bioloco_gym.neural.reflex import ReflexParams, ReflexState, reflex_initial_state, reflex_step
from bioloco_gym.neural.stage_mapping import SelectionState, select, stage_voltages, stages

CONTROLLERS = ("adaptive", "reflex")


class DACBOTController(ControllerWrapper):
    """DACBOT's reflex network, with decoupled AFDC CPGs and control selection in adaptive mode."""

    param_specs = (
        ParamSpec(name="motor_gain", low=1.0, high=3.0, unit="V", doc="G of eq. 3 (hips; knees scale with it)"),
        ParamSpec(name="aea_threshold", low=75.0, high=120.0, unit="deg", doc="anterior extreme angle Theta_A"),
        ParamSpec(name="learning_rate", low=0.0, high=3.0, unit="1", doc="AFDC learning rate mu (paper 1.0)"),
        ParamSpec(name="cpg_amplitude", low=0.0, high=2.2, unit="V", doc="motor voltage of the CPG stages"),
    )

    def __init__(
        self,
        env: gym.Env[np.ndarray, np.ndarray],
        *,
        controller: str = "adaptive",
        sensor_failure_time: float | None = None,
        feedback: bool = True,
    ) -> None:
        if controller not in CONTROLLERS:
            raise ValueError(f"controller must be one of {list(CONTROLLERS)}, got {controller!r}")
        if not isinstance(env.unwrapped, DACBOTBodyEnv):
            raise TypeError("DACBOTController wraps a DACBOTBodyEnv")
        self.dacbot: DACBOTBodyEnv = env.unwrapped
        self.controller = controller
        self.feedback = bool(feedback)
        self.failure = SensorFailure(0.0 if not feedback else sensor_failure_time)
        self.angle_filter = LowPass()
        self.contact_filter = LowPass()
        self.reflex = ReflexParams()
        self.afdc = AFDCParams()
        self._state: ReflexState = reflex_initial_state(np.full(2, 90.0))
        self._cpg: AFDCState = afdc_initial_state(2, self.afdc)
        self._hip_range = HipRange()
        self._selection = SelectionState()
        self._last_h1 = self._cpg.outputs[:, 1].copy()
        self._driving = "reflex"
        super().__init__(env, controller=controller, sensor_failure_time=sensor_failure_time, feedback=feedback)

    def reset_controller(self, rng: np.random.Generator) -> None:
        self.failure.reset()
        self.angle_filter.reset()
        self.contact_filter.reset()
        self._state = reflex_initial_state(self.dacbot.joint_angles_deg[[0, 2]])
        self._cpg = afdc_initial_state(2, self.afdc)
        self._hip_range = HipRange()
        self._selection = SelectionState()
        self._last_h1 = self._cpg.outputs[:, 1].copy()
        self._driving = "reflex"

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        gain, theta_a, mu, cpg_amplitude = values
        t = float(self.dacbot.data.time)
        angles, contacts = self.failure(t, self.dacbot.joint_angles_deg, self.dacbot.foot_contact().astype(float))
        angles = self.angle_filter(angles)
        contacts = self.contact_filter(contacts)
        self._state, voltage = reflex_step(
            self._state, self.reflex, angles, contacts, hip_gain=gain, aea_threshold=theta_a
        )
        if self.controller == "reflex":
            return voltage
        # Each AFDC hears only its own leg's hip, rescaled to +-0.2; a failed sensor gives it nothing.
        hips = angles[[0, 2]]
        signal = np.zeros(2) if self.failure.failed(t) else self._hip_range(hips)
        self._cpg = afdc_step(self._cpg, self.afdc, signal, mu=mu)
        h1 = self._cpg.outputs[:, 1]
        cpg_voltage = stage_voltages(stages(h1, self._last_h1), cpg_amplitude).ravel()
        self._last_h1 = h1.copy()
        self._selection, out = select(self._selection, contacts, voltage, cpg_voltage)
        self._driving = "cpg" if self._selection.cpg else "reflex"
        return out

    def controller_observation(self) -> np.ndarray:
        return np.zeros(0)

    def cpg_info(self) -> Any:
        """(2, 3): per leg the AFDC outputs H0, H1 and its frequency in Hz."""
        hz = self._cpg.frequency / self.dacbot.tick_dt
        return np.column_stack([self._cpg.outputs[:, :2], hz])


class HipRange:
    """Running min/max of each hip angle, mapping it to [-0.2, 0.2] (the AFDC input, as in the lab's code)."""

    def __init__(self, relax: float = 0.999) -> None:
        self.relax = relax
        self.lo: np.ndarray | None = None
        self.hi: np.ndarray | None = None

    def __call__(self, hips: np.ndarray) -> np.ndarray:
        """Rescaled hip signals (zero until the range spans a degree)."""
        if self.lo is None or self.hi is None:
            self.lo, self.hi = hips.copy(), hips.copy()
        centre = 0.5 * (self.lo + self.hi)
        # The extremes relax slowly towards the centre, so the range follows a changing gait.
        self.lo = np.minimum(hips, centre + self.relax * (self.lo - centre))
        self.hi = np.maximum(hips, centre + self.relax * (self.hi - centre))
        span = self.hi - self.lo
        return np.where(span > 1.0, 0.4 * (hips - self.lo) / np.maximum(span, 1e-9) - 0.2, 0.0)


def make_dacbot(**kwargs: Any) -> DACBOTController:
    """Entry point of the (not yet registered) ``BioLoco/DACBOT-v0`` (kwargs: the env card's)."""
    return make_stack(DACBOTBodyEnv, DACBOTController, **kwargs)
