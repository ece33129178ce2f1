"""``BioLoco/DACBOTBody-v0``: DACBOT's planar body on a treadmill, its four voltage-driven motors, no controller.

Env card
--------
DACBOT (seed 002, Manoonpong lab, "Adaptive parallel reflex- and decoupled CPG-based control for complex bipedal
locomotion", section 2.1): 0.27 m tall planar biped, 520 g, hips and knees driven by four motors, springy ankles,
flat feet with contact switches, held in the sagittal plane by a support frame, on a treadmill.

Action (4, Box(-1, 1)): motor voltages of ``L_hip, L_knee, R_hip, R_knee``, times 2.2 V (the paper's G).
Positive = forward (hip) / extension (knee).

Observation (12, float32): hip and knee angles in the paper's degrees (hip 90 = vertical, larger = forward;
knee 180 = straight), their velocities (deg/s), foot contact switches (0/1), torso pitch (rad) and pitch rate
(rad/s) from the IMU. The paper's controller reads only angles and contacts; the IMU was for logging.

Reward: the shared terms of :class:`~bioloco_gym.envs.base.MujocoBodyEnv`, with ``forward_velocity`` the speed
at which the stance feet carry the robot over the belt: belt speed minus the mean slip of the feet that touch
(0 with no foot down). The torso's own speed over the belt (``info["x_velocity"]``) is the belt speed whatever
the legs do, because the support frame holds the hips (model card, choice 1), so it cannot reward walking.

Starting state: standing with both legs straight, the belt at rest; the belt ramps to its speed over 2 s.

Episode end: torso below 12 cm (hip) or pitched over 60 degrees (fallen); unstable physics.

Clocks: physics 1 ms (implicitfast); sensors sampled every 5 ms; control tick 50 ms (20 Hz, the paper's
update rate) = one env step.

Power (``info["power"]``): electrical power of the four DC motors, sum of max(0, i^2 R + tau omega).

Arguments: ``terrain`` (``"treadmill"``, the only scene), ``belt_speed`` (m/s, or a list of (time_s, speed)
keyframes), ``added_mass`` ((left, right) kg on
the lower legs), ``elastic_band`` ((left, right) N/m on the upper legs), ``contact_threshold_n`` (foot switch),
``design`` (a :class:`~bioloco_gym.envs.dacbot_model.DacbotDesign`: legs, frame and motors for a study of the body,
or the name of one in ``dacbot_model.DESIGNS``: ``"default"``, the model card's, or ``"belt_adaptive"``, the
searched body whose cadence follows the belt), ``target_speed``, ``render_mode``, ``reset_noise_scale`` (a seeded start
disturbance, see :class:`~bioloco_gym.envs.base.MujocoBodyEnv`; 0 = the exact standing start), ``push`` (a force
on the torso over a time window: :mod:`bioloco_gym.envs.push`), ``timestep_divisor`` (every body's).

Analysis entries of ``info`` (ground truth, not sensors): ``foot_slip`` (each foot's speed over the belt, m/s) and
``foot_reach`` (each foot's fore-aft position relative to its hip, m).

Version history: v0, first release.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import mujoco
import numpy as np

from bioloco_gym.envs.base import Clock, ForceSensingBodyEnv, load_scene, make_body
from bioloco_gym.envs.dacbot_model import DESIGNS, LEG_NAMES, DacbotDesign, robot_xml
from bioloco_gym.envs.push import PushSpec
from bioloco_gym.envs.treadmill import BeltSchedule, BeltSpeed, Treadmill
from bioloco_gym.validation import instance_or_default, non_negative_pair, number_in, require_choice

#: Paper convention offsets: hip 90 deg = vertical; knee 180 deg = straight.
HIP_ZERO_DEG = 90.0
KNEE_ZERO_DEG = 180.0


#: Scenes (``envs_assets/dacbot/scene_<name>.xml``): the paper's treadmill only.
TERRAINS = ("treadmill",)


class DACBOTBodyEnv(ForceSensingBodyEnv):
    """DACBOT body env; see the module docstring (env card)."""

    leg_names: tuple[str, ...] = LEG_NAMES
    terrains = TERRAINS
    drives_scene = True  # the treadmill belt is driven every sample
    # A foot bounces off the belt for up to ~0.1 s at touchdown and the swing toe brushes it: at a 2.2 s stride
    # a stance shorter than 0.25 s (11 % of the cycle) is a scuff, and gaps up to 0.15 s are one stance.
    contact_debounce = (0.15, 0.25)
    gait_window_s = 20.0  # nine 2.2 s strides

    def __init__(
        self,
        *,
        terrain: str = "treadmill",
        belt_speed: BeltSpeed = 0.21,
        added_mass: Sequence[float] = (0.0, 0.0),
        elastic_band: Sequence[float] = (0.0, 0.0),
        contact_threshold_n: float = 1.0,
        design: DacbotDesign | str | None = None,
        target_speed: float | None = None,
        render_mode: str | None = None,
        reset_noise_scale: float = 0.0,
        timestep_divisor: int = 1,
        push: PushSpec | None = None,
    ) -> None:
        require_choice("terrain", terrain, TERRAINS)
        self.design = instance_or_default("design", design, DacbotDesign, DESIGNS)
        self.belt = BeltSchedule(belt_speed)
        self.added_mass = non_negative_pair("added_mass (kg)", added_mass)
        self.elastic_band = non_negative_pair("elastic_band (N/m)", elastic_band)
        xml = robot_xml(added_mass=self.added_mass, elastic_band=self.elastic_band, design=self.design)
        model = load_scene("dacbot", terrain, xml)
        super().__init__(
            model=model,
            clock=Clock(substeps_per_sample=5, samples_per_tick=10, ticks_per_step=1),
            render_mode=render_mode,
            target_speed=target_speed,
            robot_actuators=4,
            reset_noise_scale=reset_noise_scale,
            timestep_divisor=timestep_divisor,
            push=push,
        )
        self.treadmill = Treadmill(model, self.belt)

        def joint(name: str) -> tuple[int, int]:
            j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            return int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])

        names = [f"{side}_{j}" for side in LEG_NAMES for j in ("hip", "knee")]
        self._qpos_idx = np.array([joint(n)[0] for n in names])
        self._qvel_idx = np.array([joint(n)[1] for n in names])
        self._root_x = joint("root_x")
        self._root_z = joint("root_z")
        self._pitch = joint("root_pitch")
        touch = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, f"{s}_contact") for s in LEG_NAMES]
        self.contact_threshold_n = number_in("contact_threshold_n", contact_threshold_n, 0.0, low_open=True)
        self.configure_sampling(model.sensor_adr[touch], 0.0)
        self.foot_force = np.zeros(len(LEG_NAMES))
        self._torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        # Index arrays, not lists: the per-step foot_reach indexes with them, and a list is converted every call.
        self._feet = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{s}_foot") for s in LEG_NAMES])
        self._thighs = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{s}_thigh") for s in LEG_NAMES])
        self._velocity6 = np.zeros(6)
        self._step_slip = np.zeros(len(LEG_NAMES))
        self.weight = 9.81 * float(model.body_subtreemass[self._torso])
        # Per actuator (L_hip, L_knee, R_hip, R_knee), for the electrical power.
        motors = (self.design.hip_motor, self.design.knee_motor) * len(LEG_NAMES)
        self._motor_k = np.array([m.torque_constant for m in motors])
        self._motor_r = np.array([m.resistance for m in motors])
        self.observation_space = self.observation_box(12)

    # ------------------------------------------------------------------------------------ sensing
    @property
    def joint_angles_deg(self) -> np.ndarray:
        """Hip and knee angles in the paper's convention (deg): ``L_hip, L_knee, R_hip, R_knee``."""
        q = np.rad2deg(self.data.qpos[self._qpos_idx])
        q[0::2] += HIP_ZERO_DEG
        q[1::2] += KNEE_ZERO_DEG
        return q

    @property
    def joint_velocities_deg(self) -> np.ndarray:
        """Hip and knee velocities (deg/s)."""
        return np.rad2deg(self.data.qvel[self._qvel_idx])

    @property
    def pitch(self) -> float:
        """Torso pitch (rad, nose down positive)."""
        return float(self.data.qpos[self._pitch[0]])

    def _power_from_samples(self, forces: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        current = forces / self._motor_k
        return np.maximum(current**2 * self._motor_r + forces * velocities, 0.0).sum(axis=1)

    def _observation(self) -> np.ndarray:
        return np.concatenate(
            [
                self.joint_angles_deg,
                self.joint_velocities_deg,
                self.foot_contact().astype(float),
                (self.pitch, float(self.data.qvel[self._pitch[1]])),
            ]
        )

    # ------------------------------------------------------------------------------ treadmill, task
    def _before_substeps(self) -> None:
        self.treadmill.drive(self.data)

    def _base_info(self, n: int) -> dict[str, Any]:
        info = super()._base_info(n)
        # Speed over the belt: ground speed plus the belt speed (the belt runs backwards).
        info["x_velocity"] += self.treadmill.speed(self.data)
        return info

    def has_fallen(self) -> bool:
        hip_height = self.data.xpos[self._torso, 2] - 0.03
        return bool(hip_height < 0.12 or abs(self.pitch) > math.radians(60))

    def reward_terms(self, x_velocity: float, energy: float, fallen: bool) -> dict[str, float]:
        # finish_step builds info (and with it self._step_slip) before it weighs the reward.
        belt = self.treadmill.speed(self.data)
        down = self.foot_contact()
        carried = belt - float(np.abs(self._step_slip[down]).mean()) if down.any() else 0.0
        return super().reward_terms(carried, energy, fallen)

    def foot_slip(self) -> np.ndarray:
        """Fore-aft speed of each foot over the belt (m/s, L, R): ground truth for analysis, not a sensor.

        A foot that walks on the belt moves with it (slip near 0 in stance); a foot dragged along does not.
        """
        belt = -self.treadmill.speed(self.data)  # belt velocity along +x
        slip = np.empty(len(self._feet))
        for i, foot in enumerate(self._feet.tolist()):
            mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_BODY, foot, self._velocity6, 0)
            slip[i] = self._velocity6[3] - belt
        return slip

    def foot_reach(self) -> np.ndarray:
        """Fore-aft position of each foot relative to its hip (m, L, R; positive = in front): for analysis only.

        Where a swing foot lands and how far the belt carries it tell how much of a stance the belt drives.
        """
        return self.data.xpos[self._feet, 0] - self.data.xpos[self._thighs, 0]

    def _extra_info(self) -> dict[str, Any]:
        self._step_slip = self.foot_slip()
        return {
            "foot_slip": self._step_slip.copy(),
            "foot_reach": self.foot_reach(),
            "belt_speed": self.treadmill.speed(self.data),
            "joint_angles_deg": self.joint_angles_deg,
            "pitch": self.pitch,
        }


def make_dacbot_body(**kwargs: Any) -> DACBOTBodyEnv:
    """Entry point of the registered body env (unknown keywords raise ``ValueError``)."""
    return make_body(DACBOTBodyEnv, **kwargs)
