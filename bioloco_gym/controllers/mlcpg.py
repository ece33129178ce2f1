"""``BioLoco/MLCPGQuadruped-v0``: Liu et al.'s multi-layered CPG with its reflexes over the quadruped's body env.

Env card
--------
Seed 001 (Liu, Xia, Zhang, Chen, J. Bionic Eng. 2018), sections 3.2-4.2: per leg a rhythm generator (RG), pattern
formation (PF) and motoneurons (MN) of Hopfield neurons (:mod:`bioloco_gym.neural.mlcpg`), fed by the foot contact
forces (RG, PF), the hip angles (PF; the paper's "delay ... adjusted based on the position") and the torso pitch
(the postural reflex of eq. 16 in the MN layer). The neurons have one equilibrium and no rhythm of their own; every
step is started and ended by the body's sensors. The legs move in two groups, LF with RH and RF with LH (the paper's
A with C, B with D: diagonal pairs, model card choice 7).

Action (Box(-1, 1, (9,))), ``param_names`` in order:

========================  ============  =====  =======================================================
name                      range         unit   meaning
========================  ============  =====  =======================================================
``hip_extensor_target``   -0.40 - 0.00  rad    Delta s of the hip extensor MN (stance: the leg kicks back)
``hip_flexor_target``     0.00 - 0.50   rad    Delta s of the hip flexor MN (swing: the leg swings forward)
``knee_extensor_target``  -0.50 - 0.00  rad    Delta s of the knee extensor MN (late swing: the leg reaches)
``knee_flexor_target``    0.00 - 0.80   rad    Delta s of the knee flexor MN (lift-off and swing)
``contact_threshold``     1.0 - 10.0    N      Theta_c of the contact inputs (eqs. 13-14)
``hip_threshold``         -0.20 - 0.40  rad    Theta_h: a group whose mean hip angle passes it lands
``partner_weight``        0.0 - 2.0     1      RG excitation between the legs of a group (A1-C1 of Fig. 9)
``neighbour_weight``      0.0 - 2.0     1      RG inhibition between the fore legs and between the hind legs
``postural_gain``         0.0 - 1.0     rad/rad  k_p of the postural reflex (eq. 16; paper: 0.2-0.6 works)
========================  ============  =====  =======================================================

Observation: the body's 25 values followed by the 24 membrane potentials, legs ``LF, RF, LH, RH`` x (RG extensor, RG
flexor, PF hip extensor, hip flexor, knee extensor, knee flexor). ``info["cpg"]``: the (4, 2) RG potentials (extensor,
flexor); ``info["pf_active"]``: (4, 4) which PF neurons are active (u > 1).

Clocks: the network is integrated at 1 ms (explicit Euler) within each 10 ms control tick, on the sensor values of
the tick's start; the foot forces pass a first-order filter (``contact_filter``, the share of the previous value kept
each tick; :class:`~bioloco_gym.controllers.sensors.LowPass`); one env step is 5 ticks (50 ms).

Arguments (besides the body's): ``feedback`` (False: the sensory inputs of the RG and PF layers are zero; the
postural reflex is a separate switch), ``postural_reflex`` (False: k_p acts as 0, the paper's Experiment 1),
``postural_signs`` (the multipliers of k_p phi_pitch on the (fore hip, hind hip, fore knee, hind knee), each in
[-1, 1]; default ``EQ16_POSTURAL_SIGNS`` = (1, -1, 1, -1), eq. 16 read on this model's joints; the seed gives the
signs in its own, unpublished joint frames, so other readings are a keyword: model card choice 11),
``contact_filter`` (0.3).

Version history: v0, first release.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.controllers.sensors import LowPass
from bioloco_gym.envs.mlcpg_body import MLCPGQuadrupedBodyEnv
from bioloco_gym.neural.mlcpg import (
    EQ16_POSTURAL_SIGNS,
    MLCPGParams,
    active_pattern,
    initial_state,
    mlcpg_step,
    motor_targets,
    postural_sides,
    sensory_inputs,
)
from bioloco_gym.validation import flag, number_in, numbers_in


class MLCPGController(ControllerWrapper):
    """The ML-CPG network with contact, hip-angle and postural feedback; see the module docstring."""

    param_specs = (
        ParamSpec(name="hip_extensor_target", low=-0.4, high=0.0, unit="rad", doc="hip extensor MN Delta s"),
        ParamSpec(name="hip_flexor_target", low=0.0, high=0.5, unit="rad", doc="hip flexor MN Delta s"),
        ParamSpec(name="knee_extensor_target", low=-0.5, high=0.0, unit="rad", doc="knee extensor MN Delta s"),
        ParamSpec(name="knee_flexor_target", low=0.0, high=0.8, unit="rad", doc="knee flexor MN Delta s"),
        ParamSpec(name="contact_threshold", low=1.0, high=10.0, unit="N", doc="contact threshold Theta_c"),
        ParamSpec(name="hip_threshold", low=-0.2, high=0.4, unit="rad", doc="landing hip angle Theta_h"),
        ParamSpec(name="partner_weight", low=0.0, high=2.0, unit="1", doc="RG excitation within a group"),
        ParamSpec(name="neighbour_weight", low=0.0, high=2.0, unit="1", doc="RG inhibition within a girdle"),
        ParamSpec(name="postural_gain", low=0.0, high=1.0, unit="rad/rad", doc="postural reflex gain k_p"),
    )

    def __init__(
        self,
        env: gym.Env[np.ndarray, np.ndarray],
        *,
        feedback: bool = True,
        postural_reflex: bool = True,
        postural_signs: tuple[float, float, float, float] = EQ16_POSTURAL_SIGNS,
        contact_filter: float = 0.3,
    ) -> None:
        if not isinstance(env.unwrapped, MLCPGQuadrupedBodyEnv):
            raise TypeError("MLCPGController wraps an MLCPGQuadrupedBodyEnv")
        self.robot: MLCPGQuadrupedBodyEnv = env.unwrapped
        self.feedback = flag("feedback", feedback)
        self.postural_reflex = flag("postural_reflex", postural_reflex)
        self.postural_signs = numbers_in(
            "postural_signs", postural_signs, ("fore hip", "hind hip", "fore knee", "hind knee"), -1.0, 1.0
        )
        self._hip_side, self._knee_side = postural_sides(self.postural_signs)
        self.contact_filter = number_in("contact_filter", contact_filter, 0.0, 1.0, high_open=True)
        self.network = MLCPGParams()
        self._state = initial_state(len(self.robot.leg_names))
        self._contact = LowPass(self.contact_filter, 1.0 - self.contact_filter)
        self._no_input = np.zeros_like(self._state)
        self._ctrl = np.zeros(self.robot.nu)
        super().__init__(
            env,
            feedback=feedback,
            postural_reflex=postural_reflex,
            postural_signs=self.postural_signs,
            contact_filter=contact_filter,
        )

    def reset_controller(self, rng: np.random.Generator) -> None:
        self._state = initial_state(len(self.robot.leg_names))
        self._contact.reset()
        self._contact(self.robot.foot_force)  # the filter starts at the standing reading

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        hip_e, hip_f, knee_e, knee_f, contact_threshold, hip_threshold, w_partner, w_neighbour, k_p = values.tolist()
        contact = self._contact(self.robot.foot_force)
        inputs = (
            sensory_inputs(
                contact,
                self.robot.hip_angles,
                params=self.network,
                contact_threshold=contact_threshold,
                hip_threshold=hip_threshold,
            )
            if self.feedback
            else self._no_input
        )
        self._state = mlcpg_step(
            self._state,
            self.network,
            inputs,
            partner_weight=w_partner,
            neighbour_weight=w_neighbour,
            duration=self.robot.tick_dt,
        )
        # Eq. 16 with the paper's sign: phi_pitch > 0 walking uphill (nose up); the IMU's pitch is nose down positive.
        pitch_up = -self.robot.inclination[1]
        reflex = k_p * pitch_up if self.postural_reflex else 0.0
        hip, knee = motor_targets(
            self._state,
            hip_extensor=hip_e,
            hip_flexor=hip_f,
            knee_extensor=knee_e,
            knee_flexor=knee_f,
            hip_offset=reflex * self._hip_side,
            knee_offset=reflex * self._knee_side,
        )
        self._ctrl[0::2] = hip
        self._ctrl[1::2] = knee
        return self._ctrl

    def controller_observation(self) -> np.ndarray:
        return self._state.ravel()

    def cpg_info(self) -> Any:
        return self._state[:, :2].copy()

    def neural_stance(self, cpg: np.ndarray) -> np.ndarray | None:
        # The RG extensor leading its flexor: the network's stance of each leg.
        return cpg[:, :, 0] > cpg[:, :, 1]

    def controller_info(self) -> dict[str, Any]:
        return {"pf_active": active_pattern(self._state)}


def make_mlcpg(**kwargs: Any) -> MLCPGController:
    """Entry point of ``BioLoco/MLCPGQuadruped-v0``: the body env wrapped by its controller (kwargs: the env card's)."""
    return make_stack(MLCPGQuadrupedBodyEnv, MLCPGController, **kwargs)
