"""``BioLoco/UBot-v0``: UBot's bionic locomotion control network over the modular quadruped's body env (seed 003).

Env card
--------
Seed 003, sections III-IV (Fig. 10): four coupled two-output Kimura oscillators, the trot network of Fig. 8
(:mod:`bioloco_gym.neural.kimura`), drive the hip, knee and ankle modules of each leg through the motor neurons of
eqs. 3-5 (:mod:`bioloco_gym.neural.ubot_motor`); three sensory neurons modulate them: the flexor reflex (a touch at
an ankle module's front lifts that leg's knee), the pose-sensing neuron (the accelerometer's tilt shifts the hip and
knee offsets, Table I) and the obstacle-avoidance neuron (the infrared sensors turn the robot by raising one side's
oscillator drive and lowering the other's). The J10 joints stay at zero in the quadruped configuration
(m'_1 = m'_2 = 0 of eq. 2). The oscillators start from a seeded random state: the trot is the network's attractor,
reached from any start, not a start the controller sets.

Action (Box(-1, 1, (8,))), ``param_names`` in order:

=====================  ============  =======  ==========================================================
name                   range         unit     meaning
=====================  ============  =======  ==========================================================
``hip_gain``           0.0 - 1.0     rad      a_h of eq. 4: hip swing per unit of CPG output
``knee_gain``          0.0 - 1.5     rad      a_k of eq. 4: knee lift per unit of CPG output
``tonic_input``        0.5 - 2.0     1        u_e of eq. 2 (the oscillators' energy: their amplitude)
``coupling``           0.0 - 0.3     1        a of eq. 2, the trot network's strength
``reflex_lift``        0.0 - 0.8     rad      Delta h of the flexor reflex (section IV.A)
``slope_hip_gain``     -3.0 - 3.0    rad/rad  K K_h of Table I (hip offset per rad of tilt)
``slope_knee_gain``    -3.0 - 3.0    rad/rad  K K_k of Table I (knee offset per rad of tilt)
``turn_gain``          0.0 - 1.0     1        lambda of section IV.C (oscillator drive per unit S_turn)
=====================  ============  =======  ==========================================================

Observation: the body's 38 values, then the oscillators' inner states u (4 x extensor, flexor) and outputs (4).
``info["cpg"]``: (4, 3) per leg the J00 output y (``output_i`` of eq. 2) and the extensor and flexor outputs
y_e, y_f it is made of; ``info["reflex"]``: the flexor reflex outputs (rad),
``info["turn_signal"]``: S_turn, ``info["tilt"]``: the filtered accelerometer tilt alpha (rad, nose up +),
``info["blocked"]``: all three infrared sensors blocked (the seed's deformation trigger; deformation is not modelled).

Clocks: the oscillators are integrated at 1 ms (explicit Euler) within each 10 ms control tick; the motor neurons
and reflexes run once a tick; one env step is 5 ticks (50 ms).

Arguments (besides the body's): ``feedback`` (False: every sensory neuron silent, the oscillators and motor neurons
alone), ``flexor_reflex``, ``pose_reflex``, ``obstacle_avoidance`` (each reflex alone off with False),
``network`` (``"trot"``, Fig. 8; ``"uncoupled"``, no connections), ``tilt_filter`` (0.99: the share of the filtered
tilt kept each tick, a 1 s time constant: the walking's own accelerations would otherwise read as tilt),
``flexor_lift`` (how the flexor reflex moves the hip with the knee: ``"straight"``, the ankle rises straight towards
the hip; ``"forward"``, the fore hips swing forward and the hind hips stay: :data:`FLEXOR_HIP_WEIGHTS`).

Version history: v0, first release; before the first tagged release the flexor reflex's hip weights changed once
(twenty-second session: the twenty-first session's rule is ``flexor_lift="forward"``).
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.controllers.sensors import LowPass
from bioloco_gym.envs.ubot_body import UBotBodyEnv
from bioloco_gym.neural.kimura import TROT_WEIGHTS, KimuraNetwork, KimuraParams, initial_state, outputs, turn_drive
from bioloco_gym.neural.ubot_motor import (
    FLEXOR_HIP_WEIGHTS,
    FlexorReflexParams,
    completely_blocked,
    flexor_reflex_rest,
    flexor_reflex_step,
    joint_targets,
    turn_signal,
)
from bioloco_gym.validation import flag, number_in, require_choice

#: The CPG networks the ``network`` keyword takes (rows receiving, legs LF, RF, LH, RH): the trot network of Fig. 8,
#: and the same four oscillators with no connections (the mechanism of the trot claim switched off).
NETWORKS: dict[str, np.ndarray] = {"trot": TROT_WEIGHTS, "uncoupled": np.zeros((4, 4))}


class UBotController(ControllerWrapper):
    """The UBot bionic locomotion control network; see the module docstring."""

    param_specs = (
        ParamSpec(name="hip_gain", low=0.0, high=1.0, unit="rad", doc="hip motor neuron gain a_h"),
        ParamSpec(name="knee_gain", low=0.0, high=1.5, unit="rad", doc="knee motor neuron gain a_k"),
        ParamSpec(name="tonic_input", low=0.5, high=2.0, unit="1", doc="oscillator tonic input u_e"),
        ParamSpec(name="coupling", low=0.0, high=0.3, unit="1", doc="network coupling coefficient a"),
        ParamSpec(name="reflex_lift", low=0.0, high=0.8, unit="rad", doc="flexor reflex lift Delta h"),
        ParamSpec(name="slope_hip_gain", low=-3.0, high=3.0, unit="rad/rad", doc="pose neuron hip gain K K_h"),
        ParamSpec(name="slope_knee_gain", low=-3.0, high=3.0, unit="rad/rad", doc="pose neuron knee gain K K_k"),
        ParamSpec(name="turn_gain", low=0.0, high=1.0, unit="1", doc="obstacle-avoidance turn gain lambda"),
    )

    def __init__(
        self,
        env: gym.Env[np.ndarray, np.ndarray],
        *,
        feedback: bool = True,
        flexor_reflex: bool = True,
        pose_reflex: bool = True,
        obstacle_avoidance: bool = True,
        network: str = "trot",
        tilt_filter: float = 0.99,
        flexor_lift: str = "straight",
    ) -> None:
        if not isinstance(env.unwrapped, UBotBodyEnv):
            raise TypeError("UBotController wraps a UBotBodyEnv")
        self.robot: UBotBodyEnv = env.unwrapped
        self.feedback = flag("feedback", feedback)
        self.flexor_reflex = flag("flexor_reflex", flexor_reflex) and self.feedback
        self.pose_reflex = flag("pose_reflex", pose_reflex) and self.feedback
        self.obstacle_avoidance = flag("obstacle_avoidance", obstacle_avoidance) and self.feedback
        require_choice("network", network, NETWORKS)
        self.weights = NETWORKS[network]
        self.tilt_filter = number_in("tilt_filter", tilt_filter, 0.0, 1.0, high_open=True)
        require_choice("flexor_lift", flexor_lift, FLEXOR_HIP_WEIGHTS)
        self.flexor_hip_weight = FLEXOR_HIP_WEIGHTS[flexor_lift]
        self.oscillator = KimuraParams()
        self.reflex_params = FlexorReflexParams()
        self._tilt = LowPass(self.tilt_filter, 1.0 - self.tilt_filter)
        self._network = KimuraNetwork(self.oscillator, self.weights)
        self._network.set_state(*initial_state(4))
        self._y = np.zeros(4)
        self._dy = np.zeros(4)
        self._reflex = flexor_reflex_rest()
        self._reflex_out = np.zeros(4)
        self._hip_reflex = np.zeros(4)
        self._turn = 0.0
        self._blocked = False
        self._alpha = 0.0
        self._ctrl = np.zeros(self.robot.nu)  # legs x (hip, knee, ankle) x (J00, J10); the J10 targets stay 0
        super().__init__(
            env,
            feedback=feedback,
            flexor_reflex=flexor_reflex,
            pose_reflex=pose_reflex,
            obstacle_avoidance=obstacle_avoidance,
            network=network,
            tilt_filter=tilt_filter,
            flexor_lift=flexor_lift,
        )

    def reset_controller(self, rng: np.random.Generator) -> None:
        self._network.set_state(*initial_state(4, rng))
        self._y = outputs(self._network.u, self.oscillator)[0]
        self._dy = np.zeros(4)
        self._reflex = flexor_reflex_rest()
        self._reflex_out = np.zeros(4)
        self._turn, self._blocked = 0.0, False
        self._tilt.reset()
        self._alpha = self._measured_tilt()

    def _measured_tilt(self) -> float:
        """The accelerometer's tilt alpha (rad, nose up +), low-passed: gravity's direction in the head's frame."""
        ax, _, az = self._tilt(self.robot.acceleration).tolist()
        return math.atan2(ax, az)

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        hip_gain, knee_gain, tonic, coupling, lift, slope_hip, slope_knee, turn_gain = values.tolist()
        robot = self.robot
        self._alpha = self._measured_tilt()
        if self.obstacle_avoidance:
            seen = (robot.infrared < robot.design.infrared_range).tolist()
            self._turn = turn_signal(*seen)
            self._blocked = completely_blocked(*seen)
        drive = turn_drive(self._turn, turn_gain) if self.obstacle_avoidance else 0.0
        self._network.advance(tonic=tonic, coupling=coupling, drive=drive, duration=robot.tick_dt)
        y = outputs(self._network.u, self.oscillator)[0]
        self._dy, self._y = y - self._y, y
        if self.flexor_reflex:
            self._reflex, self._reflex_out = flexor_reflex_step(
                self._reflex, robot.front_switches, float(robot.data.time), lift, self.reflex_params
            )
        slope_signal = self._alpha if self.pose_reflex else 0.0
        hip, knee, ankle = joint_targets(
            y,
            self._dy,
            hip_gain=hip_gain,
            knee_gain=knee_gain,
            slope_signal=slope_signal,
            slope_hip_gain=slope_hip,
            slope_knee_gain=slope_knee,
            knee_reflex=self._reflex_out,
            hip_reflex=np.multiply(self._reflex_out, self.flexor_hip_weight, out=self._hip_reflex),
        )
        self._ctrl[0::6], self._ctrl[2::6], self._ctrl[4::6] = hip, knee, ankle
        return self._ctrl

    def controller_observation(self) -> np.ndarray:
        return np.concatenate([self._network.u.ravel(), self._y])

    def cpg_info(self) -> Any:
        # Per leg: the J00 output y of eq. 2, then the extensor and flexor neurons' outputs it is made of.
        return np.column_stack([self._y, np.maximum(self._network.u, 0.0)])

    def neural_stance(self, cpg: np.ndarray) -> np.ndarray | None:
        # A leg is in stance while its output falls (phi_1 = 0: the knee still, the hip swinging back).
        y = cpg[:, :, 0]
        falling = np.zeros_like(y, dtype=bool)
        falling[1:] = np.diff(y, axis=0) < 0.0
        return falling

    def controller_info(self) -> dict[str, Any]:
        return {
            "reflex": self._reflex_out.copy(),
            "turn_signal": self._turn,
            "tilt": self._alpha,
            "blocked": self._blocked,
        }


def make_ubot(**kwargs: Any) -> UBotController:
    """Entry point of ``BioLoco/UBot-v0``: the body env wrapped by its controller (kwargs: the env card's)."""
    return make_stack(UBotBodyEnv, UBotController, **kwargs)
