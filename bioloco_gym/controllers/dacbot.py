"""``BioLoco/DACBOT-v0``: DACBOT's adaptive parallel reflex- and decoupled-CPG control (seed 002) over its body.

Env card
--------
Sensory preprocessing (eq. 1, :class:`~bioloco_gym.controllers.sensors.LowPass`), optional sensor failure
(:class:`~bioloco_gym.controllers.sensors.SensorFailure`), the RunBot-type reflex network
(:mod:`bioloco_gym.neural.reflex`) giving motor voltages U = G (r_E - r_F); with ``controller="adaptive"`` (the
default) also two decoupled AFDC CPGs (:mod:`bioloco_gym.neural.afdc`), each fed only its own leg's filtered hip
angle (centred and rescaled to +-0.2, :class:`HipRange`), the Table 1 stage mapping of each CPG's H1 and the
control selection (:mod:`bioloco_gym.neural.stage_mapping`): the reflex drives while the foot switches report,
the CPGs when they have been silent for 1 s. 20 Hz, one env step = one tick.

Action (Box(-1, 1, (4,))), ``param_names`` in order:

==================  ============  =====  =======================================================
name                range         unit   meaning
==================  ============  =====  =======================================================
``motor_gain``      1.0 - 3.0     V      G of eq. 3 (hips; the knees scale with it), paper 2.2
``aea_threshold``   75 - 120      deg    Theta_A, the hip's anterior extreme angle, lab 95
``learning_rate``   0 - 3         1      AFDC learning rate mu (eq. 9), paper 1.0
``cpg_amplitude``   0 - 2.2       V      motor voltage of the CPG stages
==================  ============  =====  =======================================================

Observation (18): the body's 12 values followed by the AFDC outputs H0, H1 of the left and right CPG and their
frequencies (Hz). ``info["cpg"]``: (2, 3), per leg H0, H1 and the frequency in Hz; ``info["driving"]``:
``"reflex"`` or ``"cpg"``; ``info["reflex_stance"]``: (2,) the reflex network's ground-contact neurons G_L, G_R
(1 = the leg it treats as the stance leg; the roles change when the swing leg touches down past its AEA with the
knee extended, controllers.md 3.3, or at touchdown with ``role_switch="touchdown"``).

Arguments (besides the body's): ``controller`` (``"adaptive"``, ``"reflex"``), ``sensor_failure_time`` (s or
None: from then on the contacts read off and the joint angles freeze, as in the paper), ``feedback`` (False: the
controller reads no sensors at all, as after a failure at t = 0), ``sensor_filter`` (the recurrent weight w_r of
the preprocessing neuron, eq. 1, with input weight 1 - w_r; paper 0.8, i.e. a 0.22 s lag at 20 Hz; 0 = raw
sensors; for studies of the filter's lag, see the model card), ``knee_control`` (``"neurons"``, default: the knees
driven by their motor neurons like the hips, the RunBot II network of the paper's Fig. 4; ``"state_machine"``: the
three knee rules of the lab's DACBOT code, controllers.md 3.3; measured against each other on the model card),
``role_switch`` (``"knee_straight"``, default: the swing leg takes over stance when its foot touches down past its
AEA with the knee extended past 170 deg, the lab's code; ``"touchdown"``: at touchdown past its AEA, however the knee
is bent, the seed's text, section 2.2.2; model card, Status).

Version history: v0, first release.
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
from bioloco_gym.validation import flag, number_in, require_choice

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
        sensor_filter: float = 0.8,
        knee_control: str = "neurons",
        role_switch: str = "knee_straight",
    ) -> None:
        require_choice("controller", controller, CONTROLLERS)
        if not isinstance(env.unwrapped, DACBOTBodyEnv):
            raise TypeError("DACBOTController wraps a DACBOTBodyEnv")
        self.dacbot: DACBOTBodyEnv = env.unwrapped
        self.controller = controller
        self.feedback = flag("feedback", feedback)
        self.failure = SensorFailure(0.0 if not self.feedback else sensor_failure_time)
        self.sensor_filter = number_in("sensor_filter (w_r of eq. 1)", sensor_filter, 0.0, 1.0, high_open=True)
        # Rounded so that the paper's w_r = 0.8 gives its w_i = 0.2 exactly (1 - 0.8 is 0.19999999999999996).
        input_weight = round(1.0 - self.sensor_filter, 12)
        self.angle_filter = LowPass(self.sensor_filter, input_weight)
        self.contact_filter = LowPass(self.sensor_filter, input_weight)
        # ValueErrors naming the choices for a bad one.
        self.reflex = ReflexParams(knee_control=knee_control, role_switch=role_switch)
        self.afdc = AFDCParams()
        self._state: ReflexState = reflex_initial_state(np.full(2, 90.0))
        self._cpg: AFDCState = afdc_initial_state(2, self.afdc)
        self._hip_range = HipRange()
        self._selection = SelectionState()
        self._last_h1 = self._cpg.outputs[:, 1].copy()
        self._driving = "reflex"
        super().__init__(
            env,
            controller=controller,
            sensor_failure_time=sensor_failure_time,
            feedback=feedback,
            sensor_filter=sensor_filter,
            knee_control=knee_control,
            role_switch=role_switch,
        )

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
        hz = self._cpg.frequency / self.dacbot.tick_dt
        return np.concatenate([self._cpg.outputs[:, :2].ravel(), hz])

    def controller_info(self) -> dict[str, Any]:
        return {"driving": self._driving, "reflex_stance": self._state.stance.copy()}

    def cpg_info(self) -> Any:
        """(2, 3): per leg the AFDC outputs H0, H1 and its frequency in Hz."""
        hz = self._cpg.frequency / self.dacbot.tick_dt
        return np.column_stack([self._cpg.outputs[:, :2], hz])


class HipRange:
    """Each hip angle as the AFDC input: centred on its running mean, scaled by its running range to +-0.2.

    The lab's code rescales the hip by its running min/max to [-0.2, 0.2] (controllers.md 3.4). Here the centre
    is a running mean instead of the min/max midpoint: the stance hip rests at its rear stop longer than the
    swing hip at its front one, and the DC offset that the midpoint leaves (-0.08 of 0.2, measured) drives
    the AFDC's phi down past the stepping frequency towards zero; a rhythm without it is learned (README, DACBOT).

    Args:
        relax: Per-tick retention of the running extremes (they relax towards the centre so the range follows
            a changing gait).
        mean_retention: Per-tick retention of the running mean (0.98: ~2.5 s at 20 Hz, about one stride).
    """

    def __init__(self, relax: float = 0.999, mean_retention: float = 0.98) -> None:
        self.relax = relax
        self.mean_retention = mean_retention
        self.lo: np.ndarray | None = None
        self.hi: np.ndarray | None = None
        self.mean: np.ndarray | None = None

    def __call__(self, hips: np.ndarray) -> np.ndarray:
        """Centred, rescaled hip signals (zero until the range spans a degree)."""
        if self.lo is None or self.hi is None or self.mean is None:
            self.lo, self.hi, self.mean = hips.copy(), hips.copy(), hips.copy()
        centre = 0.5 * (self.lo + self.hi)
        self.lo = np.minimum(hips, centre + self.relax * (self.lo - centre))
        self.hi = np.maximum(hips, centre + self.relax * (self.hi - centre))
        self.mean = self.mean_retention * self.mean + (1.0 - self.mean_retention) * hips
        span = self.hi - self.lo
        return np.where(span > 1.0, 0.4 * (hips - self.mean) / np.maximum(span, 1e-9), 0.0)


def make_dacbot(**kwargs: Any) -> DACBOTController:
    """Entry point of ``BioLoco/DACBOT-v0``: the body env wrapped by its controller (kwargs: the env card's)."""
    return make_stack(DACBOTBodyEnv, DACBOTController, **kwargs)
