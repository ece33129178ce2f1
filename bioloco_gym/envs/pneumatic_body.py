"""``BioLoco/PneumaticQuadrupedBody-v0``: the pneumatic-muscle quadruped on its treadmill, 24 valves, no controller.

Env card
--------
The Fukuoka lab's quadruped (seed 000, "Pace Running of a Quadruped Robot Driven by Pneumatic Muscle Actuators",
Appl. Sci. 2022): 520 x 280 mm, 7.4 kg rigid torso, 12 pitch joints (fore: scapula, shoulder, elbow; hind: hip,
knee, ankle), six McKibben muscles a leg (:mod:`bioloco_gym.envs.pneumatic_model`), hung from elastic strings
fore and aft over a treadmill.

Action (24, Box(-1, 1)): the valve duty of every muscle, legs ``LF, RF, LH, RH`` x muscles ``Mn1..Mn6``
(:data:`~bioloco_gym.envs.pneumatic_model.MUSCLE_NAMES`), mapped to the share of each 50 ms window the valve
fills the muscle ((a + 1) / 2); for the rest of the window it vents (section 2.3.2).

Muscles: pressure relaxes towards the 0.6 MPa supply while the valve fills and towards atmosphere while it vents,
first order with tau 50 ms (the design's ``muscle.fill_tau_s``); tension from pressure and contraction by the
McKibben law of :func:`~bioloco_gym.envs.pneumatics.mckibben_force` (800 N at 0.6 MPa and no contraction, 0 at
34 %), applied to the muscle's tendon every 2 ms control tick (:func:`~bioloco_gym.envs.pneumatics.muscle_tick`, one
call a tick, compiled where numba is installed: the same numbers).

Observation (57, float32): joint angles (12, rad, 0 = standing, positive = extension), joint velocities (12),
muscle pressures / 0.6 MPa (24), foot switches (4, 0/1), IMU roll and pitch (rad, right side down and nose down
positive) and angular rates (3). The paper's controller reads only the foot switches and the leg load.

Leg load (``info["leg_load"]``, N): the tension of each leg's two-joint extensor computed from its pressure and
length, the paper's estimate "from the extension of the two-joint muscle actuator". Foot switch: the touch sensor
under the foot with seeded Gaussian noise (``grf_noise_n``, 1 N), stance at >= 5 N (eq. A5).

Also in ``info``: ``torso_height`` (m, the torso centre above the belt; for logging, as the paper logs body angles;
compare ``design.hanging_height``, where the strings alone would hold it) and ``suspension_pull`` ((3,) N, world
frame: what the strings pull on the torso; a robot that keeps up with its belt on its own legs is pulled up, not
along) and ``foot_height`` ((4,) m, each foot's lowest point above the belt: whether a swing clears it).

Reward: the shared terms; ``forward_velocity`` is the speed over the belt. Power (``info["power"]``): the
pneumatic work of pressurising the muscles, sum over muscles of V dp/dt while the pressure rises (V = 0.15 L, a
30 mm x 0.25 m muscle), a lower bound on the compressor's work.

Starting state: standing (hanging on the harness with ``suspended`` or ``placed_at``), all muscles vented, belt at
rest (it ramps to its speed over 2 s); exactly left-right symmetric unless ``reset_noise_scale`` is set (model card,
"A disturbed start"). Episode end: torso centre below 0.2 m or tilted over 45 degrees; unstable physics. Clocks:
physics 1 ms (implicitfast); foot switches sampled every 2 ms; control tick 2 ms (the paper's sampling time); env step
25 ticks = 50 ms (one valve window).

Arguments: ``terrain`` (``"treadmill"``, the only scene), ``belt_speed`` (m/s or keyframes; 1.0 = the paper's
pronk), ``suspended`` (hung 15 cm higher on a harness so the feet cannot touch), ``placed_at`` (s: the robot starts
on the harness and is set down on the running belt from then on, over 1 s, as the paper ran its experiments,
section 3.2; :class:`~bioloco_gym.envs.harness.Harness`; None, the default: it starts standing on the belt),
``grf_noise_n``,
``design`` (a :class:`~bioloco_gym.envs.pneumatic_model.PneumaticDesign`: legs, joint stops, torso, strings and
muscles for a study of the body, or the name of one in ``pneumatic_model.DESIGNS``: ``"default"``, the model card's,
``"loaded_stance"`` (the option body whose feet stay loaded into the end of their extensor phase),
``"corner_strings"`` (the shipped body on roll-stiff strings), ``"tow_free"`` (legs that run at their own speed on
strings that cannot tow, the fore feet dragged), ``"tow_free_stepping"`` (the same strings, legs whose every foot
steps) or ``"first_body"``),
``target_speed``, ``render_mode``, ``reset_noise_scale`` (a seeded start disturbance, see
:class:`~bioloco_gym.envs.base.MujocoBodyEnv`; 0 = the exact standing start), ``push`` (a force on the torso over a
time window: :mod:`bioloco_gym.envs.push`), ``timestep_divisor`` (every body's).

Version history: v0, first release; before the first tagged release its default body changed once (sixth
session: the body search of the model card; the earlier body is ``pneumatic_model.FIRST_BODY_DESIGN``); the
``placed_at`` keyword came in the thirty-sixth session (without it, the dynamics are as before).
"""

from __future__ import annotations

import math
from typing import Any

import mujoco
import numpy as np

from bioloco_gym.envs.base import Clock, ForceSensingBodyEnv, load_scene, make_body, roll_pitch
from bioloco_gym.envs.harness import Harness
from bioloco_gym.envs.pneumatic_model import (
    DESIGNS,
    HARNESS_TENDONS,
    LEG_NAMES,
    MUSCLE_NAMES,
    TROLLEY,
    PneumaticDesign,
    muscle_rest_lengths,
    robot_xml,
    standing_lengths,
)
from bioloco_gym.envs.pneumatics import muscle_constants, muscle_tick
from bioloco_gym.envs.push import PushSpec
from bioloco_gym.envs.treadmill import BeltSchedule, BeltSpeed, Treadmill
from bioloco_gym.validation import flag, instance_or_default, non_negative, require_choice

#: Volume of one muscle (m^3): 30 mm diameter x 0.25 m, for the pneumatic power.
MUSCLE_VOLUME = 0.15e-3
#: Foot force at which a leg counts as in stance (eq. A5).
STANCE_FORCE_N = 5.0


#: Scenes (``envs_assets/pneumatic_quadruped/scene_<name>.xml``): the paper's treadmill only.
TERRAINS = ("treadmill",)


class PneumaticQuadrupedBodyEnv(ForceSensingBodyEnv):
    """Pneumatic quadruped body env; see the module docstring (env card)."""

    leg_names: tuple[str, ...] = LEG_NAMES
    terrains = TERRAINS
    drives_scene = True  # the treadmill belt

    def __init__(
        self,
        *,
        terrain: str = "treadmill",
        belt_speed: BeltSpeed = 1.0,
        suspended: bool = False,
        placed_at: float | None = None,
        grf_noise_n: float = 1.0,
        design: PneumaticDesign | str | None = None,
        target_speed: float | None = None,
        render_mode: str | None = None,
        reset_noise_scale: float = 0.0,
        timestep_divisor: int = 1,
        push: PushSpec | None = None,
    ) -> None:
        require_choice("terrain", terrain, TERRAINS)
        self.design = instance_or_default("design", design, PneumaticDesign, DESIGNS)
        self.belt = BeltSchedule(belt_speed)
        self.suspended = flag("suspended", suspended)
        placed_at = None if placed_at is None else non_negative("placed_at (s)", placed_at)
        if placed_at is not None and self.suspended:
            raise ValueError("placed_at sets a suspended robot down on the belt; give it without suspended=True")
        self.grf_noise_n = non_negative("grf_noise_n", grf_noise_n)
        model = load_scene(
            "pneumatic_quadruped",
            terrain,
            robot_xml(
                fore=self.design.fore,
                hind=self.design.hind,
                torso=self.design.torso,
                suspended=self.suspended,
                placed=placed_at is not None,
            ),
        )
        n_muscles = len(LEG_NAMES) * len(MUSCLE_NAMES)
        super().__init__(
            model=model,
            clock=Clock(substeps_per_sample=2, samples_per_tick=1, ticks_per_step=25),
            render_mode=render_mode,
            target_speed=target_speed,
            reset_noise_scale=reset_noise_scale,
            robot_actuators=n_muscles,
            timestep_divisor=timestep_divisor,
            push=push,
        )
        self.treadmill = Treadmill(model, self.belt)
        # Set down on the belt at placed_at (section 3.2): in the air on the harness until then.
        self.harness = None if placed_at is None else Harness(model, HARNESS_TENDONS, placed_at)
        self.muscle = self.design.muscle

        def sensor_adr(name: str) -> int:
            return int(model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)])

        legs = [self.design.fore if leg[1] == "F" else self.design.hind for leg in LEG_NAMES]
        joints = [f"{name}_{j}" for name, leg in zip(LEG_NAMES, legs, strict=True) for j in leg.joints]
        joint_ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in joints]
        self._qpos_idx = model.jnt_qposadr[joint_ids]
        self._qvel_idx = model.jnt_dofadr[joint_ids]
        tendons = [
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, f"{leg}_{m}")
            for leg in LEG_NAMES
            for m in MUSCLE_NAMES
        ]
        self._tendon_ids = np.array(tendons)
        self._standing_length = np.concatenate([standing_lengths(leg) for leg in legs])
        self._rest_length = np.concatenate([muscle_rest_lengths(leg) for leg in legs])
        self._load_muscle = np.arange(len(LEG_NAMES)) * len(MUSCLE_NAMES) + MUSCLE_NAMES.index("biarticular_extensor")
        self.configure_sampling(np.array([sensor_adr(f"{leg}_foot_force") for leg in LEG_NAMES]), self.grf_noise_n)
        self._quat_adr = slice(sensor_adr("imu_quat"), sensor_adr("imu_quat") + 4)
        self._gyro_adr = slice(sensor_adr("imu_gyro"), sensor_adr("imu_gyro") + 3)
        self._torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        # The feet, for their height over the belt: a sphere, or a sideways capsule (a sole) of half-length size[1].
        self._feet = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{leg}_foot") for leg in LEG_NAMES])
        is_capsule = model.geom_type[self._feet] == mujoco.mjtGeom.mjGEOM_CAPSULE
        self._foot_radius = model.geom_size[self._feet, 0].copy()
        self._foot_half_length = np.where(is_capsule, model.geom_size[self._feet, 1], 0.0)
        # The suspension: every string (and harness string) is a spatial tendon from its anchor site to its torso site.
        strings = [i for i in range(model.ntendon) if model.tendon(i).name.startswith(("string_", "harness_"))]
        self._string_ids = np.array(strings)
        self._string_sites = np.array(
            [model.wrap_objid[model.tendon_adr[i] : model.tendon_adr[i] + 2] for i in strings]
        )
        # Anchors on a trolley that follows the torso fore-aft (PneumaticTorso.anchors_follow): its mocap index.
        trolley = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, TROLLEY)
        self._trolley = None if trolley < 0 else int(model.body_mocapid[trolley])
        self.weight = 9.81 * float(model.body_subtreemass[self._torso])
        self.pressure = np.zeros(n_muscles)
        self.tension = np.zeros(n_muscles)
        self._muscle_constants = muscle_constants(self.muscle)
        self.foot_force = np.zeros(len(LEG_NAMES))
        self._fill_power = np.zeros(self._force_buf.shape[0])
        self.contact_threshold_n = STANCE_FORCE_N
        self.contact_at_threshold = True  # the seed: stance at >= 5 N
        self.observation_space = self.observation_box(57)

    # ----------------------------------------------------------------------------- valves, muscles
    def command_from_action(self, action: np.ndarray) -> np.ndarray:
        """Valve duties in [0, 1] from a normalised action in [-1, 1] (raises on bad shape or NaN)."""
        return 0.5 * (np.minimum(np.maximum(self.validated_action(action), -1.0), 1.0) + 1.0)

    def muscle_lengths(self) -> np.ndarray:
        """Current length of every muscle (m): standing length plus the tendon's excursion."""
        return self._standing_length + self.data.ten_length[self._tendon_ids]

    def _apply_command(self, ctrl: np.ndarray) -> None:
        # ctrl: the 24 valve duties of this window. Valves, then pressures over the tick, then tensions, in one call.
        self.pressure, self.tension, rise = muscle_tick(
            float(self.data.time),
            ctrl,
            self.pressure,
            self.data.ten_length,
            self._tendon_ids,
            self._standing_length,
            self._rest_length,
            self.tick_dt,
            *self._muscle_constants,
            self.data.ctrl,
        )
        if self._sample_index < len(self._fill_power):
            self._fill_power[self._sample_index] = MUSCLE_VOLUME * 1e6 * float(rise.sum()) / self.tick_dt

    def _power_from_samples(self, forces: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        return self._fill_power[: len(forces)].copy()

    @property
    def leg_load(self) -> np.ndarray:
        """(4,) tension of each leg's two-joint extensor (N): the paper's leg-load estimate."""
        return self.tension[self._load_muscle]

    def suspension_pull(self) -> np.ndarray:
        """(3,) the suspension strings' pull on the torso, N, world frame (x forward, z up).

        Each string pulls along itself towards its anchor with its spring tension (tension only, MuJoCo's
        ``springlength`` dead band). Not a robot sensor: the paper's strings only "help the robot go almost
        straight" on a treadmill run at the robot's speed, so their mean fore-aft pull tells a robot that runs at
        the belt's speed (about nil) from one the strings tow (model card, "Towed by its strings").
        """
        model, data = self.model, self.data
        ids = self._string_ids
        tension = model.tendon_stiffness[ids] * np.maximum(
            data.ten_length[ids] - model.tendon_lengthspring[ids, 1], 0.0
        )
        along = data.site_xpos[self._string_sites[:, 0]] - data.site_xpos[self._string_sites[:, 1]]
        return (tension / np.linalg.norm(along, axis=1)) @ along

    def foot_height(self) -> np.ndarray:
        """(legs,) each foot's lowest point above the belt's surface, m (negative: pressed into it).

        Not a robot sensor (the paper logs joint and body angles): how high a foot lifts in its swing, e.g. whether
        it clears the belt or drags over it. The belt's top is at z = 0; a sole's lowest point is the lower of its
        end caps.
        """
        data = self.data
        axis_z = np.abs(data.geom_xmat[self._feet, 8])  # the capsule axis' (geom z) vertical part
        return data.geom_xpos[self._feet, 2] - self._foot_half_length * axis_z - self._foot_radius

    # ---------------------------------------------------------------------------------- sensing
    @property
    def inclination(self) -> tuple[float, float]:
        """IMU roll and pitch (rad)."""
        return roll_pitch(self.data.sensordata[self._quat_adr])

    def _observation(self) -> np.ndarray:
        roll, pitch = self.inclination
        return np.concatenate(
            [
                self.data.qpos[self._qpos_idx],
                self.data.qvel[self._qvel_idx],
                self.pressure / self.muscle.supply_pressure,
                self.foot_contact().astype(float),
                (roll, pitch),
                self.data.sensordata[self._gyro_adr],
            ]
        )

    # ----------------------------------------------------------------------------- task pieces
    def _before_substeps(self) -> None:
        self.treadmill.drive(self.data)
        if self.harness is not None:
            self.harness.lower(float(self.data.time))
        if self._trolley is not None:
            self.data.mocap_pos[self._trolley, 0] = self.data.xpos[self._torso, 0]

    def _base_info(self, n: int) -> dict[str, Any]:
        info = super()._base_info(n)
        info["x_velocity"] += self.treadmill.speed(self.data)  # speed over the belt
        return info

    def has_fallen(self) -> bool:
        up_z = self.data.xmat[self._torso, 8]
        return bool(self.data.xpos[self._torso, 2] < 0.2 or up_z < math.cos(math.radians(45.0)))

    def _reset_robot(self) -> None:
        if self.harness is not None:
            self.harness.reset()
        if self._trolley is not None:
            self.data.mocap_pos[self._trolley, 0] = self.data.qpos[0]  # over the torso's start
        self.pressure[:] = 0.0
        self.tension[:] = 0.0
        self._fill_power[:] = 0.0

    def _extra_info(self) -> dict[str, Any]:
        roll, pitch = self.inclination
        return {
            "leg_load": self.leg_load.copy(),
            "foot_force": self.foot_force.copy(),
            "roll": roll,
            "pitch": pitch,
            "torso_height": float(self.data.xpos[self._torso, 2]),
            "suspension_pull": self.suspension_pull(),
            "foot_height": self.foot_height(),
            "belt_speed": self.treadmill.speed(self.data),
        }


def make_pneumatic_body(**kwargs: Any) -> PneumaticQuadrupedBodyEnv:
    """Entry point of the registered body env (unknown keywords raise ``ValueError``)."""
    return make_body(PneumaticQuadrupedBodyEnv, **kwargs)
