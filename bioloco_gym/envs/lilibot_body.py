"""``BioLoco/LilibotBody-v0``: Lilibot's body with its compliant servos, no neural controller.

Env card
--------
Lilibot (Sun et al., "Small-sized Reconfigurable Quadruped Robot with Multiple Sensory Feedback",
Front. Neurorobot.; seed 004): 2.5 kg, four 3-joint legs (hip 1 abduction, hip 2 pitch, knee), T feet.

Action (12, Box(-1, 1)): joint position targets of ``LF, RF, LH, RH`` x ``hip1, hip2, knee``, mapped linearly
onto the joint ranges of :data:`bioloco_gym.envs.lilibot_model.JOINT_RANGES` (rad, 0 = standing).

Observation (45, float32):

=========  =====================================================  ======
index      quantity                                               unit
=========  =====================================================  ======
0-11       joint positions (encoders), leg-major                  rad
12-23      joint velocities                                       rad/s
24-35      motor currents (torque / K_t, servo-frame sign)        A
36-37      body roll, pitch from the IMU (right side down,
           nose down positive)                                    rad
38-40      IMU angular rates                                      rad/s
41-44      foot force sensor / (m g), with sensor noise           1
=========  =====================================================  ======

Reward (weights in ``MujocoBodyEnv.reward_weights``, shared by every robot): ``forward_velocity`` (m/s, trunk
over ground) x 1; ``power`` (P / (m g), m/s) x -0.01; ``fall`` (1 on the step the robot falls) x -1; with
``target_speed`` set, ``speed_tracking`` = -|v - v_target| x 2. Each term is in ``info["reward_<term>"]``.

Starting state: standing posture (all joints 0) with the feet 2 mm above the ground; nothing random unless
``reset_noise_scale`` is set.
Randomness enters only through the foot force sensor noise (``grf_noise_n``, seeded by ``reset(seed)``),
which stands for the real robot's sensor noise and breaks the left-right symmetry (modelling notes).

Episode end: trunk below 7 cm or tilted over 60 degrees (``info["fallen"]``); unstable physics
(``info["physics_unstable"]``). No time limit of its own: the registration sets 1000 steps (50 s).

Clocks: physics 2.5 ms (implicitfast); sensors sampled every 2 substeps (200 Hz, the real robot reads
61 signals at 180 Hz); control tick 25 ms (40 Hz, Lilibot repository rate); env step 2 ticks = 50 ms. On flat
ground MuJoCo records the samples inside the step (:mod:`bioloco_gym.envs.sample_history`: the foot sensors and
24 recording sensors for the servos' torques and speeds), so a tick is one ``mj_step`` call.

Power (``info["power"]``): supply voltage times the summed servo currents, P = V Σ (|τ_j| / K_t + I_0),
the paper's E = I V t (eq. 5) with V = 12 V, K_t = 1.78 N·m/A, I_0 = 0.04 A (XM430-W350 data sheet).

Arguments: ``leg_config`` (``all_elbow``, ``all_knee``, ``outward``, ``inward``), ``terrain`` (``flat``,
``tilt_plane``), ``tilt_schedule`` (keyframes ``(t, pitch_deg, roll_deg)``), ``payload_kg`` (0-1.25),
``grf_noise_n`` (N, standard deviation), ``design`` (a :class:`~bioloco_gym.envs.lilibot_model.LilibotDesign`:
legs, trunk and servos for a study of the body; default, or ``"default"``, the model card's), ``target_speed``
(m/s or None), ``render_mode``, ``reset_noise_scale`` (a seeded start disturbance,
see :class:`~bioloco_gym.envs.base.MujocoBodyEnv`; 0 = the exact standing start), ``compliant`` (True: the
paper's compliant control, section 2.3.3; False: the "highly stiff position control" the paper compares it with
in sections 3.2 and 3.4, hip 2 and knee held as stiffly as hip 1, ``ServoModel.hip1_kp``; model card, choice 17),
``push`` (a force on the trunk over a time window, every body's keyword: :mod:`bioloco_gym.envs.push`),
``timestep_divisor`` (every body's).

Version history: v0, first release.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import mujoco
import numpy as np

from bioloco_gym.envs.base import (
    Clock,
    ForceSensingBodyEnv,
    load_scene,
    make_body,
    object_ids,
    refined_clock,
    roll_pitch,
)
from bioloco_gym.envs.lilibot_model import (
    DESIGNS,
    LEG_NAMES,
    PAYLOAD_MAX_KG,
    LilibotDesign,
    knee_directions,
    robot_xml,
)
from bioloco_gym.envs.push import PushSpec
from bioloco_gym.envs.sample_history import HistoryRequest
from bioloco_gym.validation import flag, instance_or_default, keyframes, non_negative, number_in, require_choice

#: Motor torque constant (N·m/A) and standby current (A) of an XM430-W350 (the supply voltage is the servo's).
TORQUE_CONSTANT = 1.78
STANDBY_CURRENT = 0.04

#: Default tilting-plane schedule: (time s, plane pitch deg, plane roll deg), linearly interpolated.
#: Pitch first, then roll, as the stages (ii) and (iii) of the paper's Fig. 11.
DEFAULT_TILT_SCHEDULE: tuple[tuple[float, float, float], ...] = (
    (0.0, 0.0, 0.0),
    (2.0, 0.0, 0.0),
    (4.0, 10.0, 0.0),
    (14.0, 10.0, 0.0),
    (16.0, 0.0, 0.0),
    (18.0, 0.0, 0.0),
    (20.0, 0.0, 10.0),
    (30.0, 0.0, 10.0),
    (32.0, 0.0, 0.0),
)

TERRAINS = ("flat", "tilt_plane")
#: Physics 2.5 ms, sensor samples every 2 substeps (200 Hz), control ticks every 5 samples (40 Hz), 2 ticks a step.
CLOCK = Clock(substeps_per_sample=2, samples_per_tick=5, ticks_per_step=2)
#: Eqs. 3-4 of the paper in this env's leg order (LF, RF, LH, RH); the paper numbers legs RF, RH, LF, LH.
_GRF_SLOPE = np.array([-1.1, 1.1, -1.1, 1.1])
_GRF_INTERCEPT = np.array([-0.25, -0.3, -0.3, -0.25])


class LilibotBodyEnv(ForceSensingBodyEnv):
    """Lilibot body env; see the module docstring (env card)."""

    leg_names: tuple[str, ...] = LEG_NAMES
    terrains = TERRAINS
    trunk_body = "trunk"

    def __init__(
        self,
        *,
        leg_config: str = "all_elbow",
        terrain: str = "flat",
        tilt_schedule: Sequence[Sequence[float]] | None = None,
        payload_kg: float = 0.0,
        grf_noise_n: float = 0.3,
        design: LilibotDesign | str | None = None,
        target_speed: float | None = None,
        render_mode: str | None = None,
        reset_noise_scale: float = 0.0,
        timestep_divisor: int = 1,
        push: PushSpec | None = None,
        compliant: bool = True,
    ) -> None:
        self.design = instance_or_default("design", design, LilibotDesign, DESIGNS)
        self.compliant = flag("compliant", compliant)
        if not self.compliant:
            servo = self.design.servo
            self.design = replace(self.design, servo=replace(servo, kp=servo.hip1_kp))
        require_choice("terrain", terrain, TERRAINS)
        self.leg_config = leg_config
        self.knee_direction = knee_directions(leg_config)
        self.terrain = terrain
        self.payload_kg = number_in("payload_kg (the paper's payload)", payload_kg, 0.0, PAYLOAD_MAX_KG)
        self.grf_noise_n = non_negative("grf_noise_n", grf_noise_n)
        self.tilt_schedule = keyframes(
            "tilt_schedule",
            DEFAULT_TILT_SCHEDULE if tilt_schedule is None else tilt_schedule,
            ("time_s", "pitch_deg", "roll_deg"),
            strictly_rising=False,
        )
        self.drives_scene = terrain == "tilt_plane"
        # Where nothing in the scene moves between samples, MuJoCo records the samples (envs.sample_history).
        history = (
            None
            if self.drives_scene
            else HistoryRequest(
                sensors=tuple(f"{leg}_foot_force" for leg in LEG_NAMES),
                actuators=3 * len(LEG_NAMES),
                substeps_per_step=refined_clock(CLOCK, timestep_divisor).substeps_per_step,
            )
        )
        xml = robot_xml(leg_config, payload_kg=self.payload_kg, design=self.design)
        model = load_scene("lilibot", terrain, xml, history=history)
        super().__init__(
            model=model,
            clock=CLOCK,
            render_mode=render_mode,
            target_speed=target_speed,
            reset_noise_scale=reset_noise_scale,
            timestep_divisor=timestep_divisor,
            push=push,
        )

        joints = [f"{leg}_{j}" for leg in LEG_NAMES for j in ("hip1", "hip2", "knee")]
        joint_ids = object_ids(model, mujoco.mjtObj.mjOBJ_JOINT, joints)
        self._qpos_idx = model.jnt_qposadr[joint_ids]
        self._qvel_idx = model.jnt_dofadr[joint_ids]
        self._knee_qvel_idx = self._qvel_idx[2::3]
        touch = object_ids(model, mujoco.mjtObj.mjOBJ_SENSOR, [f"{leg}_foot_force" for leg in LEG_NAMES])
        self._touch_adr = model.sensor_adr[touch]
        imu_quat = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "imu_quat")
        gyro = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "imu_gyro")
        self._quat_adr = slice(model.sensor_adr[imu_quat], model.sensor_adr[imu_quat] + 4)
        self._gyro_adr = slice(model.sensor_adr[gyro], model.sensor_adr[gyro] + 3)
        self._trunk_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "trunk")
        self._plane_mocap = (
            int(model.body_mocapid[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "tilt_plane")])
            if terrain == "tilt_plane"
            else -1
        )
        # Mirrored servo mounting: the current a left-side servo reports has the opposite sign
        # (the paper's eq. 3 compensates with k = -1.1 on the left legs).
        self._current_sign = np.repeat([1.0 if leg[0] == "R" else -1.0 for leg in LEG_NAMES], 3)
        self.weight = float(model.body_subtreemass[self._trunk_id]) * 9.81
        # m g as the lab's controller writes it (g = 10, so 25 N for the bare 2.5 kg robot), with the payload
        # included: the operator who straps on a payload tells the controller the new mass.
        self.grf_scale = 10.0 * float(model.body_subtreemass[self._trunk_id])
        self.foot_force = np.zeros(len(LEG_NAMES))
        self.configure_sampling(self._touch_adr, self.grf_noise_n)

        self.contact_threshold_n = 1.0
        self.observation_space = self.observation_box(45)

    # ---------------------------------------------------------------------------------- sensing
    @property
    def joint_positions(self) -> np.ndarray:
        """Encoder angles (rad), leg-major ``(LF, RF, LH, RH) x (hip1, hip2, knee)``."""
        return self.data.qpos[self._qpos_idx]

    @property
    def joint_velocities(self) -> np.ndarray:
        """Encoder velocities (rad/s)."""
        return self.data.qvel[self._qvel_idx]

    @property
    def motor_currents(self) -> np.ndarray:
        """Servo-reported currents (A), signed in each servo's own (mirrored) frame."""
        return self._current_sign * self.data.actuator_force / TORQUE_CONSTANT

    @property
    def inclination(self) -> tuple[float, float]:
        """IMU roll and pitch (rad)."""
        return roll_pitch(self.data.sensordata[self._quat_adr])

    @property
    def gyro(self) -> np.ndarray:
        """IMU angular rates (rad/s)."""
        return self.data.sensordata[self._gyro_adr]

    def knee_current_grf(self) -> np.ndarray:
        """GRF estimate from the knee currents, the paper's eqs. 1-4, legs ``LF, RF, LH, RH``.

        f_i = clip(k_i tau_i + b_i(v), 0, 1.2) with tau_i the knee current (A) and v the knee velocity (rad/s).
        The paper indexes legs RF, RH, LF, LH as 0-3: k = 1.1 for the right legs and -1.1 for the left ones,
        b = -0.3 + 1.2 v for RF and LH and -0.25 + 1.2 v for RH and LF.
        """
        # The knee entries only (every third actuator and joint), with the same arithmetic as motor_currents.
        current = self._current_sign[2::3] * self.data.actuator_force[2::3] / TORQUE_CONSTANT
        velocity = self.data.qvel[self._knee_qvel_idx]
        # Stance loads the knee in extension; the sign below makes that a positive current in the
        # right-leg frame, so the paper's k > 0 reads load as positive there.
        return np.minimum(np.maximum(_GRF_SLOPE * -current + _GRF_INTERCEPT + 1.2 * velocity, 0.0), 1.2)

    def _power_from_samples(self, forces: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        current = np.abs(forces).sum(axis=1) / TORQUE_CONSTANT + STANDBY_CURRENT * forces.shape[1]
        return self.design.servo.supply_voltage * current

    def _observation(self) -> np.ndarray:
        roll, pitch = self.inclination
        return np.concatenate(
            [
                self.joint_positions,
                self.joint_velocities,
                self.motor_currents,
                (roll, pitch),
                self.gyro,
                self.foot_force / self.grf_scale,
            ]
        )

    # ---------------------------------------------------------------------------- task pieces
    def has_fallen(self) -> bool:
        # Both scenes put the walking surface at z = 0 (the tilting plane pivots there).
        height = self.data.xpos[self._trunk_id, 2]
        up_z = self.data.xmat[self._trunk_id, 8]
        return bool(height < 0.07 or up_z < 0.5)

    def _extra_info(self) -> dict[str, Any]:
        roll, pitch = self.inclination
        return {
            "joint_positions": self.joint_positions,
            "foot_force": self.foot_force.copy(),
            "grf_knee_current": self.knee_current_grf(),
            "roll": roll,
            "pitch": pitch,
            "plane_pitch_roll": self.plane_angles(float(self.data.time)),
        }

    # ---------------------------------------------------------------------------- tilt plane
    def plane_angles(self, t: float) -> tuple[float, float]:
        """Plane pitch and roll (rad) from the schedule at time ``t``; zero on flat ground."""
        if self._plane_mocap < 0:
            return 0.0, 0.0
        s = self.tilt_schedule
        return (
            float(np.deg2rad(np.interp(t, s[:, 0], s[:, 1]))),
            float(np.deg2rad(np.interp(t, s[:, 0], s[:, 2]))),
        )

    def _before_substeps(self) -> None:
        if self._plane_mocap < 0:
            return
        pitch, roll = self.plane_angles(float(self.data.time))
        quat = np.empty(4)
        # Roll about x, then pitch about y (nose down positive = rotation about +y).
        mujoco.mju_euler2Quat(quat, np.array([roll, pitch, 0.0]), "XYZ")
        self.data.mocap_quat[self._plane_mocap] = quat

    def _reset_robot(self) -> None:
        if self._plane_mocap >= 0:
            self.data.mocap_quat[self._plane_mocap] = (1.0, 0.0, 0.0, 0.0)


def make_lilibot_body(**kwargs: Any) -> LilibotBodyEnv:
    """Entry point of the registered body env (unknown keywords raise ``ValueError``)."""
    return make_body(LilibotBodyEnv, **kwargs)
