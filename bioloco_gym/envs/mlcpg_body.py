"""``BioLoco/MLCPGQuadrupedBody-v0``: the ML-CPG quadruped's body with position-controlled joints, no controller.

Env card
--------
Liu, Xia, Zhang, Chen, "Multi-Layered CPG for Adaptive Walking of Quadruped Robots" (J. Bionic Eng. 2018; seed 001):
560 x 200 x 300 mm, 7.2 kg, legs A, B fore and C, D hind (here ``LF, RF, LH, RH``), each with a hip and a knee pitch
joint under position control (section 3.3.3), femur and tibia 140 mm (:mod:`bioloco_gym.envs.mlcpg_model`).

Action (8, Box(-1, 1)): joint position targets of ``LF, RF, LH, RH`` x ``hip, knee``, mapped linearly onto each joint's
range (rad, 0 = standing; hip + swings the foot forward, knee + flexes the leg).

Observation (25, float32):

=========  =====================================================  ======
index      quantity                                               unit
=========  =====================================================  ======
0-7        joint positions (position sensors), leg-major          rad
8-15       joint velocities                                       rad/s
16-17      torso roll, pitch from the IMU (right side down,
           nose down positive)                                    rad
18-20      IMU angular rates                                      rad/s
21-24      foot contact force / (m g / 4), with sensor noise      1
=========  =====================================================  ======

Sensors (section 3.1): joint position sensors, an IMU (accelerometer and gyroscope: the torso's inclination) and a
foot contact force sensor per leg (a touch sensor with seeded Gaussian noise, ``grf_noise_n``, 1 N by default,
clipped at 0; ``info["foot_force"]``). ``info["foot_contact"]``: the force above 3 N (three noise deviations).
The paper's GPS only logs the position; here ``x_velocity`` is the torso's speed over the ground.

Reward: the shared terms of :class:`~bioloco_gym.envs.base.MujocoBodyEnv`. Power (``info["power"]``): the joint motors'
mechanical power, sum |tau omega| (the paper gives no motor data, so no electrical model).

Starting state: mid-stride, the diagonal pair LF, RH with its hips 0.15 rad back and RF, LH with theirs 0.3 rad
forward, knees at 0, 5 mm above the ground (a standing robot whose feet are all loaded gives a sensor-driven
controller no first step: the start chooses which diagonal steps first; model card, choice 6). Nothing random unless
``reset_noise_scale`` is set; the foot sensor noise is seeded by ``reset(seed)``.

Episode end: torso tilted over 60 degrees, or its centre less than 8 cm above its lowest foot (collapsed); unstable
physics. Clocks: physics 2 ms (implicitfast); sensors sampled every 5 substeps (10 ms); control tick 10 ms; env step
5 ticks = 50 ms.

Arguments: ``terrain`` (``"flat"``; ``"slope"``: the paper's section 4.2 hill, 12 degrees up and down,
:data:`SLOPE_COURSE`), ``grf_noise_n`` (N), ``design`` (a :class:`~bioloco_gym.envs.mlcpg_model.MLCPGDesign`, or
``"default"``, the model card's), ``target_speed``, ``render_mode``, ``reset_noise_scale`` (a seeded start
disturbance, see :class:`~bioloco_gym.envs.base.MujocoBodyEnv`), ``push`` (:mod:`bioloco_gym.envs.push`),
``timestep_divisor`` (every body's).

Version history: v0, first release.
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np

from bioloco_gym.envs.base import Clock, ForceSensingBodyEnv, load_scene, make_body, object_ids, roll_pitch
from bioloco_gym.envs.mlcpg_model import DESIGNS, JOINTS, LEG_NAMES, MLCPGDesign, robot_xml
from bioloco_gym.envs.push import PushSpec
from bioloco_gym.validation import instance_or_default, non_negative, require_choice

TERRAINS = ("flat", "slope")
#: Physics 2 ms; a sensor sample and a control tick every 5 substeps (10 ms); 5 ticks an env step (50 ms).
CLOCK = Clock(substeps_per_sample=5, samples_per_tick=1, ticks_per_step=5)
#: The ``slope`` scene's course along x (m; ``scene_slope.xml``): the ramp up starts, the plateau starts, the ramp
#: down starts and ends; the plateau is 0.312 m high (12 degrees over 1.5 m).
SLOPE_COURSE = {"ramp_up": 1.0, "plateau": 2.467, "ramp_down": 3.467, "flat": 4.934, "height": 0.312}
#: Hip angles of the mid-stride start (rad, + forward), legs LF, RF, LH, RH.
START_HIPS = (-0.15, 0.3, 0.3, -0.15)
#: Foot force (N) above which ``info["foot_contact"]`` reads stance: three deviations of the default sensor noise.
CONTACT_THRESHOLD_N = 3.0


class MLCPGQuadrupedBodyEnv(ForceSensingBodyEnv):
    """The ML-CPG quadruped's body env; see the module docstring (env card)."""

    leg_names: tuple[str, ...] = LEG_NAMES
    terrains = TERRAINS

    def __init__(
        self,
        *,
        terrain: str = "flat",
        grf_noise_n: float = 1.0,
        design: MLCPGDesign | str | None = None,
        target_speed: float | None = None,
        render_mode: str | None = None,
        reset_noise_scale: float = 0.0,
        timestep_divisor: int = 1,
        push: PushSpec | None = None,
    ) -> None:
        self.design = instance_or_default("design", design, MLCPGDesign, DESIGNS)
        require_choice("terrain", terrain, TERRAINS)
        self.terrain = terrain
        self.grf_noise_n = non_negative("grf_noise_n", grf_noise_n)
        model = load_scene("mlcpg_quadruped", terrain, robot_xml(self.design))
        super().__init__(
            model=model,
            clock=CLOCK,
            render_mode=render_mode,
            target_speed=target_speed,
            reset_noise_scale=reset_noise_scale,
            timestep_divisor=timestep_divisor,
            push=push,
        )

        joints = object_ids(model, mujoco.mjtObj.mjOBJ_JOINT, [f"{leg}_{j}" for leg in LEG_NAMES for j in JOINTS])
        self._qpos_idx = model.jnt_qposadr[joints]
        self._qvel_idx = model.jnt_dofadr[joints]
        self._hip_qpos = self._qpos_idx[0::2]
        self._init_qpos[self._hip_qpos] = START_HIPS
        touch = object_ids(model, mujoco.mjtObj.mjOBJ_SENSOR, [f"{leg}_foot_force" for leg in LEG_NAMES])
        quat = model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "imu_quat")]
        gyro = model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "imu_gyro")]
        self._quat_adr, self._gyro_adr = slice(quat, quat + 4), slice(gyro, gyro + 3)
        self._torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        self._feet = object_ids(model, mujoco.mjtObj.mjOBJ_GEOM, [f"{leg}_foot" for leg in LEG_NAMES])
        self.weight = float(model.body_subtreemass[self._torso]) * 9.81
        self.foot_force = np.zeros(len(LEG_NAMES))
        self.contact_threshold_n = CONTACT_THRESHOLD_N
        self.configure_sampling(model.sensor_adr[touch], self.grf_noise_n)
        self.observation_space = self.observation_box(25)

    # ---------------------------------------------------------------------------------- sensing
    @property
    def joint_positions(self) -> np.ndarray:
        """Position sensor angles (rad), leg-major ``(LF, RF, LH, RH) x (hip, knee)``."""
        return self.data.qpos[self._qpos_idx]

    @property
    def hip_angles(self) -> np.ndarray:
        """The four hip angles (rad, + forward)."""
        return self.data.qpos[self._hip_qpos]

    @property
    def inclination(self) -> tuple[float, float]:
        """IMU roll and pitch (rad; right side down and nose down positive)."""
        return roll_pitch(self.data.sensordata[self._quat_adr])

    def _power_from_samples(self, forces: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        return np.abs(forces * velocities).sum(axis=1)

    def _observation(self) -> np.ndarray:
        roll, pitch = self.inclination
        return np.concatenate(
            [
                self.joint_positions,
                self.data.qvel[self._qvel_idx],
                (roll, pitch),
                self.data.sensordata[self._gyro_adr],
                self.foot_force / (0.25 * self.weight),
            ]
        )

    # ---------------------------------------------------------------------------- task pieces
    def has_fallen(self) -> bool:
        lowest_foot = float(self.data.geom_xpos[self._feet, 2].min())
        clearance = float(self.data.xpos[self._torso, 2]) - lowest_foot
        return bool(clearance < 0.08 or self.data.xmat[self._torso, 8] < 0.5)

    def _extra_info(self) -> dict[str, Any]:
        roll, pitch = self.inclination
        return {
            "joint_positions": self.joint_positions.copy(),
            "foot_force": self.foot_force.copy(),
            "roll": roll,
            "pitch": pitch,
            "torso_x": float(self.data.xpos[self._torso, 0]),
        }


def make_mlcpg_body(**kwargs: Any) -> MLCPGQuadrupedBodyEnv:
    """Entry point of the registered body env (unknown keywords raise ``ValueError``)."""
    return make_body(MLCPGQuadrupedBodyEnv, **kwargs)
