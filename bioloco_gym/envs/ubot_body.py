"""``BioLoco/UBotBody-v0``: the UBot modular robot as a quadruped, position-servoed joints, no controller.

Env card
--------
"Bio-inspired Locomotion Control for UBot Self-reconfigurable Modular Robot" (seed 003), sections II and V: 16 cubic
modules with two perpendicular joints each (J00, J10; -90 to 90 degrees), four in the torso (the front one the head
sensor module) and three a leg (hip, knee, ankle), legs ``LF, RF, LH, RH`` (:mod:`bioloco_gym.envs.ubot_model`).

Action (24, Box(-1, 1)): joint position targets, legs ``LF, RF, LH, RH`` x modules ``hip, knee, ankle`` x joints
``j00, j10``, mapped linearly onto -90..90 degrees (J00 + swings what hangs below forward, J10 + to the left). The
module's two halves cannot turn to opposite sides at once (eq. 1, alpha_J10 alpha_J00 >= 0): a J10 target of the
opposite sign to its J00 target is replaced by 0 (the module's mechanical stop, approximated at the command).

Observation (38, float32):

=========  =====================================================  ======
index      quantity                                               unit
=========  =====================================================  ======
0-23       joint positions (the action's order)                    rad
24-26      accelerometer (specific force, head-module frame)       m/s²
27-30      foot micro switches (1 pressed)                         1
31-34      ankle-front micro switches (1 pressed)                  1
35-37      infrared ranges T (left), B (ahead), C (right) / range  1
=========  =====================================================  ======

Sensors (section II, IV): micro switches at each foot and at the front of each ankle module (MuJoCo touch sensors,
pressed above ``switch_threshold_n``, 0.5 N), the head module's three infrared range sensors at 67.5 degrees left,
ahead and 67.5 degrees right (rangefinders, cut off at ``design.infrared_range``, reading the range when nothing is
seen), and an accelerometer. ``info["foot_contact"]``: the foot switches. ``info["x_velocity"]``: the torso's
speed along x (the paper's course runs along x); ``info["torso_x"]``, ``"torso_y"``, ``"yaw"``, ``"pitch"`` are
logging, read by nothing in the controller.

Reward: the shared terms of :class:`~bioloco_gym.envs.base.MujocoBodyEnv`. Power (``info["power"]``): the servos'
mechanical power, sum |tau omega|.

Starting state: the walking posture of Table I (hips +-0.262, knees -+1.047 rad, ankles keeping the feet flat,
every J10 at 0), 5 mm above the ground. Nothing random unless ``reset_noise_scale`` is set.

Episode end: the torso tilted over 60 degrees, or its centre less than 4 cm above its lowest foot; unstable physics.
Clocks: physics 2 ms (implicitfast); sensors sampled every 5 substeps (10 ms); control tick 10 ms; env step 5 ticks =
50 ms.

Arguments: ``terrain`` (``"flat"``; ``"step"``: a 40 mm step up at x = 0.6 m, :data:`STEP_COURSE`; ``"slope"``: up
and down a 15 degree hill, :data:`SLOPE_COURSE`; ``"obstacle"``: a wall across the path at x = 1.2 m, open on the
left, :data:`OBSTACLE_COURSE`; ``"course"``: the three in a row, :data:`COURSE`), ``step_height`` (m, 0.005-0.08:
the ``step`` scene's step at that height instead of 40 mm, for studies of what the flexor reflex adds), ``design`` (a
:class:`~bioloco_gym.envs.ubot_model.UBotDesign`, or ``"default"``), ``switch_threshold_n`` (N), ``target_speed``,
``render_mode``, ``reset_noise_scale``, ``push``, ``timestep_divisor`` (every body's).

Version history: v0, first release.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import mujoco
import numpy as np

from bioloco_gym.envs.base import Clock, MujocoBodyEnv, load_scene, make_body, object_ids, roll_pitch
from bioloco_gym.envs.push import PushSpec
from bioloco_gym.envs.ubot_model import (
    DESIGNS,
    INFRARED,
    LEG_NAMES,
    MODULE_JOINTS,
    MODULES,
    STANDING_HIP,
    STANDING_KNEE,
    UBotDesign,
    robot_xml,
)
from bioloco_gym.validation import instance_or_default, number_in, require_choice

TERRAINS = ("flat", "step", "slope", "obstacle", "course")
#: Physics 2 ms; a sensor sample and a control tick every 5 substeps (10 ms); 5 ticks an env step (50 ms).
CLOCK = Clock(substeps_per_sample=5, samples_per_tick=1, ticks_per_step=5)
#: The ``step`` scene: where the step's face stands along x and its height, m.
STEP_COURSE = {"face": 0.6, "height": 0.04}
#: The ``slope`` scene along x, m: the ramp up starts, the plateau starts, the ramp down starts and ends; the
#: plateau's height (15 degrees over 0.8 m of ramp).
SLOPE_COURSE = {"ramp_up": 0.6, "plateau": 1.3727, "ramp_down": 1.8727, "flat": 2.6455, "height": 0.2071}
#: The ``obstacle`` scene: the wall's near face along x, and the lateral extent it blocks (y from -1 to ``open_y``).
OBSTACLE_COURSE = {"face": 1.2, "open_y": 0.15}
#: The ``course`` scene along x, m: the three features in a row (the step up and down again, the hill, the wall).
COURSE = {
    "step_face": 0.6,
    "step_end": 1.4,
    "ramp_up": 1.9,
    "plateau": 2.6727,
    "ramp_down": 3.1727,
    "flat": 3.9455,
    "wall": 4.6455,
}


class UBotBodyEnv(MujocoBodyEnv):
    """The UBot quadruped's body env; see the module docstring (env card)."""

    leg_names: tuple[str, ...] = LEG_NAMES
    terrains = TERRAINS
    #: Eq. 3 lifts the knee by a_k |y|, which is 0 where the CPG output crosses zero in mid-swing: the foot grazes
    #: the ground there for 20-90 ms. Gait analysis keeps stances of 120 ms or more (a stance lasts ~0.3 s).
    contact_debounce = (0.06, 0.12)
    gait_window_s = 10.0
    #: The ankle-front switches and the infrared sensors read nothing on open flat ground (tested in the step and
    #: obstacle scenes).
    event_observations = tuple(range(31, 38))

    def __init__(
        self,
        *,
        terrain: str = "flat",
        design: UBotDesign | str | None = None,
        switch_threshold_n: float = 0.5,
        step_height: float | None = None,
        target_speed: float | None = None,
        render_mode: str | None = None,
        reset_noise_scale: float = 0.0,
        timestep_divisor: int = 1,
        push: PushSpec | None = None,
    ) -> None:
        self.design = instance_or_default("design", design, UBotDesign, DESIGNS)
        require_choice("terrain", terrain, TERRAINS)
        self.terrain = terrain
        self.switch_threshold_n = number_in("switch_threshold_n", switch_threshold_n, 0.0, low_open=True)
        edit = None
        if step_height is not None:
            if terrain != "step":
                raise ValueError(f"step_height needs terrain='step', got terrain={terrain!r}")
            edit = _step_at(number_in("step_height", step_height, 0.005, 0.08))
        model = load_scene("ubot", terrain, robot_xml(self.design), edit=edit)
        super().__init__(
            model=model,
            clock=CLOCK,
            render_mode=render_mode,
            target_speed=target_speed,
            reset_noise_scale=reset_noise_scale,
            timestep_divisor=timestep_divisor,
            push=push,
        )
        names = [f"{leg}_{m}_{j}" for leg in LEG_NAMES for m in MODULES for j in MODULE_JOINTS]
        joints = object_ids(model, mujoco.mjtObj.mjOBJ_JOINT, names)
        self._qpos_idx = model.jnt_qposadr[joints]
        hip, knee = np.array(STANDING_HIP), np.array(STANDING_KNEE)
        standing = np.stack([hip, knee, -(hip + knee)], axis=1).ravel()
        self._init_qpos[self._qpos_idx[0::2]] = standing  # the J00 joints; every J10 stays at 0
        sensor = mujoco.mjtObj.mjOBJ_SENSOR
        # Sampled: the foot switches, then the two halves of each ankle-front switch (one site on either body).
        switches = object_ids(
            model,
            sensor,
            [f"{leg}_{part}_switch" for part in ("sole", "front_lower", "front_upper") for leg in LEG_NAMES],
        )
        self._ir_adr = model.sensor_adr[object_ids(model, sensor, [f"ir_{n}" for n, _ in INFRARED])]
        accel = model.sensor_adr[mujoco.mj_name2id(model, sensor, "imu_accel")]
        quat = model.sensor_adr[mujoco.mj_name2id(model, sensor, "imu_quat")]
        self._accel_adr, self._quat_adr = slice(accel, accel + 3), slice(quat, quat + 4)
        self._torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        self._feet = object_ids(model, mujoco.mjtObj.mjOBJ_GEOM, [f"{leg}_foot" for leg in LEG_NAMES])
        self.weight = float(model.body_subtreemass[self._torso]) * 9.81
        self.switches = np.zeros(2 * len(LEG_NAMES), dtype=bool)
        self.configure_sampling(model.sensor_adr[switches], 0.0)
        self.observation_space = self.observation_box(38)

    # ---------------------------------------------------------------------------------- commands
    def command_from_action(self, action: np.ndarray) -> np.ndarray:
        return self.module_limits(super().command_from_action(action))

    @staticmethod
    def module_limits(ctrl: np.ndarray) -> np.ndarray:
        """Targets with eq. 1 held: a J10 target on the other side of zero from its J00 target becomes 0 (a copy)."""
        ctrl = ctrl.copy()
        j00, j10 = ctrl[0::2], ctrl[1::2]
        j10[j00 * j10 < 0.0] = 0.0
        return ctrl

    # ---------------------------------------------------------------------------------- sensing
    def _on_tick(self, latest_sample: np.ndarray) -> None:
        np.greater(latest_sample[:4], self.switch_threshold_n, out=self.switches[:4])
        np.greater(latest_sample[4:8] + latest_sample[8:], self.switch_threshold_n, out=self.switches[4:])

    def foot_contact(self) -> np.ndarray:
        return self.switches[:4].copy()

    def _contacts_from_samples(self, samples: np.ndarray) -> np.ndarray:
        return samples[:, :4] > self.switch_threshold_n

    @property
    def front_switches(self) -> np.ndarray:
        """The four ankle-front micro switches (pressed), legs ``LF, RF, LH, RH``."""
        return self.switches[4:]

    @property
    def joint_positions(self) -> np.ndarray:
        """Joint angles (rad), the action's order."""
        return self.data.qpos[self._qpos_idx]

    @property
    def infrared(self) -> np.ndarray:
        """Ranges seen by T (left), B (ahead), C (right), m; ``design.infrared_range`` where nothing is in range."""
        ranges = self.data.sensordata[self._ir_adr]
        return np.where(ranges < 0.0, self.design.infrared_range, ranges)

    @property
    def acceleration(self) -> np.ndarray:
        """The accelerometer's specific force in the head module's frame, m/s² (x forward, z up)."""
        return self.data.sensordata[self._accel_adr]

    def _power_from_samples(self, forces: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        return np.abs(forces * velocities).sum(axis=1)

    def _observation(self) -> np.ndarray:
        return np.concatenate(
            [
                self.joint_positions,
                self.acceleration,
                self.switches,
                self.infrared / self.design.infrared_range,
            ]
        )

    # ---------------------------------------------------------------------------- task pieces
    def has_fallen(self) -> bool:
        lowest_foot = float(self.data.geom_xpos[self._feet, 2].min())
        clearance = float(self.data.xpos[self._torso, 2]) - lowest_foot
        return bool(clearance < 0.04 or self.data.xmat[self._torso, 8] < 0.5)

    def _extra_info(self) -> dict[str, Any]:
        roll, pitch = roll_pitch(self.data.sensordata[self._quat_adr])
        xmat = self.data.xmat[self._torso]
        return {
            "front_switch": self.front_switches.copy(),
            "infrared": self.infrared.copy(),
            "roll": roll,
            "pitch": pitch,
            "yaw": math.atan2(float(xmat[3]), float(xmat[0])),
            "torso_x": float(self.data.xpos[self._torso, 0]),
            "torso_y": float(self.data.xpos[self._torso, 1]),
        }


def _step_at(height: float) -> Callable[[mujoco.MjSpec], None]:
    """An edit of the ``step`` scene that puts the step's top at ``height`` (m) above the floor."""

    def edit(spec: mujoco.MjSpec) -> None:
        step = spec.geom("step")
        step.size[2] = step.pos[2] = 0.5 * height

    return edit


def make_ubot_body(**kwargs: Any) -> UBotBodyEnv:
    """Entry point of the registered body env (unknown keywords raise ``ValueError``)."""
    return make_body(UBotBodyEnv, **kwargs)
