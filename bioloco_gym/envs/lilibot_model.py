"""MJCF generation for Lilibot (seed 004, Sun et al., Front. Neurorobot.).

The four leg orientations of the paper (Fig. 4: all-elbow, all-knee, outward-pointing, inward-pointing) are
one leg description, :class:`LegGeometry`, instantiated four times with a knee direction per leg. Nothing
is hand-copied: ``envs_assets/lilibot/lilibot.xml`` is this module's output for ``all_elbow`` (regenerated
by ``scripts/generate_robot_xml.py``, checked by a test) and the scenes include it by name, so the same
scene files serve every orientation through MuJoCo's asset dictionary.

Conventions (used by the body env, the controller and the vestibular reflex):

* world and trunk frame: x forward, y left, z up;
* ``hip1`` (abduction) turns about +x; ``hip2`` (pitch) turns about -y, so a positive angle swings the
  foot forward; ``knee`` turns so that a positive angle *flexes* the leg (shortens hip-foot distance),
  whichever way the knee points. Zero on every joint is the standing posture.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from bioloco_gym.envs.mjcf import mjcf_header
from bioloco_gym.validation import number_in, require_choice

KneeDirection = Literal["back", "forward"]

LEG_NAMES: tuple[str, ...] = ("LF", "RF", "LH", "RH")

#: Knee direction of (front legs, hind legs) for each orientation of the paper's Fig. 4.
LEG_CONFIGS: dict[str, tuple[KneeDirection, KneeDirection]] = {
    "all_elbow": ("back", "back"),  # Fig. 4B: every knee points backwards, like a forelimb elbow
    "all_knee": ("forward", "forward"),  # Fig. 4C: every knee points forwards, like a hindlimb knee
    "outward": ("forward", "back"),  # Fig. 4D: knees point away from the body centre
    "inward": ("back", "forward"),  # Fig. 4E: knees point towards the body centre (HyQ, BigDog)
}


@dataclass(frozen=True, kw_only=True)
class LegGeometry:
    """One Lilibot leg; every length in m, mass in kg (model card, choices 3-6).

    Attributes:
        femur: Hip-2 to knee distance.
        tibia: Knee to foot-bar centre distance.
        hip_mass: Hip-1/hip-2 servo block, carried at the hip.
        femur_mass: Femur with the knee servo near its top.
        tibia_mass: Carbon tibia with the T foot.
        foot_half_width: Half length of the sideways foot bar (the T of the paper's Fig. 3C).
        foot_radius: Radius of the foot bar capsule.
        standing_height: Hip height above the ground in the standing posture.
    """

    femur: float = 0.10
    tibia: float = 0.10
    hip_mass: float = 0.09
    femur_mass: float = 0.08
    tibia_mass: float = 0.03
    foot_half_width: float = 0.04
    foot_radius: float = 0.012
    standing_height: float = 0.15

    def __post_init__(self) -> None:
        if min(self.femur, self.tibia, self.foot_radius) <= 0:
            raise ValueError("leg lengths must be positive")
        reach = self.standing_height - self.foot_radius
        if not 0 < reach < self.femur + self.tibia:
            raise ValueError("standing_height must be reachable by femur + tibia")

    @property
    def standing_angles(self) -> tuple[float, float]:
        """Femur and tibia inclinations from vertical (rad) that put the foot under the hip."""
        reach = self.standing_height - self.foot_radius
        # Law of cosines with the foot straight below the hip.
        femur_angle = math.acos((self.femur**2 + reach**2 - self.tibia**2) / (2 * self.femur * reach))
        tibia_angle = math.asin(self.femur * math.sin(femur_angle) / self.tibia)
        return femur_angle, tibia_angle

    @property
    def mass(self) -> float:
        """Mass of the whole leg."""
        return self.hip_mass + self.femur_mass + self.tibia_mass


#: The paper's payload (kg): "with a payload of approximately 1.25 kg, Lilibot can walk" (section 2.2.1).
PAYLOAD_MAX_KG = 1.25
#: Half-sizes (m) of the payload box strapped on the trunk top (model card choice 15: 12 x 10 x 4 cm).
PAYLOAD_HALF_SIZE = (0.06, 0.05, 0.02)


@dataclass(frozen=True, kw_only=True)
class TrunkGeometry:
    """The rigid trunk (IMU, PC and battery inside); m and kg.

    Attributes:
        size: Full length, width and height of the trunk box.
        mass: Trunk mass (2.5 kg robot minus four legs).
        hip_x: Fore-aft distance of the hips from the trunk centre.
        hip_y: Lateral distance of the leg planes from the trunk centre.
        com_offset_x: Centre of mass offset along x (battery placement).
        payload_x: Fore-aft position of the payload box's centre on the trunk top (0: the trunk's middle, the
            model card's; the paper does not say where its load sat). Only used with ``payload_kg`` > 0.
    """

    size: tuple[float, float, float] = (0.30, 0.175, 0.06)
    mass: float = 1.7
    hip_x: float = 0.13
    hip_y: float = 0.0875
    com_offset_x: float = -0.022
    payload_x: float = 0.0

    def __post_init__(self) -> None:
        if self.mass <= 0 or min(self.size) <= 0:
            raise ValueError("the trunk needs a positive mass and size")
        room = 0.5 * self.size[0] - PAYLOAD_HALF_SIZE[0]
        if abs(self.payload_x) > room:
            raise ValueError(f"payload_x must lie in [-{room:.3f}, {room:.3f}] m (on the trunk), got {self.payload_x}")


@dataclass(frozen=True, kw_only=True)
class ServoModel:
    """XM430-type servo under the paper's compliant control (model card, choice 7).

    The compliant controller of Fig. 8 (feedforward + high-gain position PD + current PD) is modelled as a
    position PD in torque space whose torque the current loop delivers until the supply voltage limits it
    (MuJoCo ``dcmotor``): at most the stall torque at rest, falling linearly to zero at the no-load speed.

    Attributes:
        kp: Effective position stiffness of hip 2 and knee, N·m/rad.
        hip1_kp: Stiffness of hip 1, which the paper holds at a fixed position; a stiff servo rather than a
            removed joint keeps the 12-joint action space of the body env.
        kv: Effective velocity damping, N·m·s/rad.
        torque_limit: Stall torque, N·m (XM430: 4.2).
        no_load_speed: Speed at which the torque the motor can deliver falls to zero, rad/s (XM430-W350 at
            12 V: 46 rpm); MuJoCo's dcmotor applies the speed-torque line between the two.
        supply_voltage: Servo supply voltage, V (the drive voltage limit of the dcmotor controller).
        armature: Reflected rotor inertia, kg·m².
        damping: Passive joint damping (gearbox), N·m·s/rad.
    """

    kp: float = 14.0
    hip1_kp: float = 200.0
    kv: float = 0.15
    torque_limit: float = 4.2
    no_load_speed: float = 4.8
    supply_voltage: float = 12.0
    armature: float = 0.002
    damping: float = 0.02

    def __post_init__(self) -> None:
        if min(self.kp, self.hip1_kp, self.torque_limit, self.no_load_speed, self.supply_voltage) <= 0:
            raise ValueError("servo gains, torque limit, no-load speed and supply voltage must be positive")
        if min(self.kv, self.armature, self.damping) < 0:
            raise ValueError("servo damping and armature must be >= 0")


@dataclass(frozen=True, kw_only=True)
class LilibotDesign:
    """Everything about Lilibot's body the paper leaves open, in one value (model card choices).

    The env's ``design`` keyword takes one, so that a study of the body (stiffer servos, another trunk mass
    distribution) is a documented variant of the model rather than an edited file. The leg orientation and the
    payload are the paper's own conditions and stay keywords of their own (``leg_config``, ``payload_kg``).

    Attributes:
        leg: Leg description shared by all four legs.
        trunk: Trunk description.
        servo: Servo description shared by all twelve joints.
    """

    leg: LegGeometry = LegGeometry()
    trunk: TrunkGeometry = TrunkGeometry()
    servo: ServoModel = ServoModel()


#: The designs the ``design`` keyword takes by name (one for Lilibot: its model card's).
DESIGNS: dict[str, LilibotDesign] = {"default": LilibotDesign()}

#: Joint ranges (rad, relative to standing) for hip 1, hip 2 and knee.
JOINT_RANGES: dict[str, tuple[float, float]] = {
    "hip1": (-0.6, 0.6),
    "hip2": (-1.3, 1.3),
    "knee": (-1.2, 1.6),
}


def knee_directions(leg_config: str) -> dict[str, KneeDirection]:
    """Knee direction of every leg for a named orientation.

    Raises:
        ValueError: if ``leg_config`` is not one of :data:`LEG_CONFIGS`.
    """
    require_choice("leg_config", leg_config, sorted(LEG_CONFIGS))
    front, hind = LEG_CONFIGS[leg_config]
    return {name: (front if name.endswith("F") else hind) for name in LEG_NAMES}


def _leg_xml(
    name: str,
    knee: KneeDirection,
    leg: LegGeometry,
    trunk: TrunkGeometry,
    servo: ServoModel,
) -> str:
    x = trunk.hip_x if name.endswith("F") else -trunk.hip_x
    y = trunk.hip_y if name.startswith("L") else -trunk.hip_y
    femur_angle, tibia_angle = leg.standing_angles
    # A knee pointing back puts the knee behind the hip and the tibia slanting forwards, and vice versa.
    s = -1.0 if knee == "back" else 1.0
    kx, kz = s * leg.femur * math.sin(femur_angle), -leg.femur * math.cos(femur_angle)
    fx, fz = -s * leg.tibia * math.sin(tibia_angle), -leg.tibia * math.cos(tibia_angle)
    # Flexion moves the foot towards the hip: for a back-pointing knee that is the tibia turning forwards,
    # i.e. about -y; for a forward-pointing knee about +y.
    knee_axis = "0 -1 0" if knee == "back" else "0 1 0"
    w, r = leg.foot_half_width, leg.foot_radius
    ranges = {k: f"{lo:.4f} {hi:.4f}" for k, (lo, hi) in JOINT_RANGES.items()}
    j = f'armature="{servo.armature}" damping="{servo.damping}"'
    return f"""
      <body name="{name}_hip" pos="{x:.4f} {y:.4f} 0">
        <joint name="{name}_hip1" axis="1 0 0" range="{ranges["hip1"]}" {j}/>
        <geom class="link" type="cylinder" size="0.015 0.02" euler="0 1.5708 0" mass="{leg.hip_mass}"/>
        <body name="{name}_femur">
          <joint name="{name}_hip2" axis="0 -1 0" range="{ranges["hip2"]}" {j}/>
          <geom class="link" type="capsule" size="0.009" fromto="0 0 0 {kx:.5f} 0 {kz:.5f}"
                mass="{leg.femur_mass}"/>
          <body name="{name}_tibia" pos="{kx:.5f} 0 {kz:.5f}">
            <joint name="{name}_knee" axis="{knee_axis}" range="{ranges["knee"]}" {j}/>
            <geom class="link" type="capsule" size="0.006" fromto="0 0 0 {fx:.5f} 0 {fz:.5f}"
                  mass="{0.5 * leg.tibia_mass}"/>
            <geom name="{name}_foot" class="foot" type="capsule" size="{r}"
                  fromto="{fx:.5f} {-w} {fz:.5f} {fx:.5f} {w} {fz:.5f}" mass="{0.5 * leg.tibia_mass}"/>
            <site name="{name}_foot_site" type="box" pos="{fx:.5f} 0 {fz:.5f}"
                  size="{r + 0.006} {w + r + 0.006} {r + 0.006}" rgba="0 0 0 0"/>
          </body>
        </body>
      </body>"""


def robot_xml(
    leg_config: str = "all_elbow",
    *,
    payload_kg: float = 0.0,
    design: LilibotDesign | None = None,
) -> str:
    """The robot-only MJCF (no floor, no lights) for one leg orientation.

    Args:
        leg_config: One of :data:`LEG_CONFIGS`.
        payload_kg: Mass of a box strapped on the trunk (paper: up to 1.25 kg); 0 adds nothing.
        design: Legs, trunk and servos (default: the model card's).

    Raises:
        ValueError: on an unknown ``leg_config`` or a payload outside [0, 1.25] kg.
    """
    design = design or LilibotDesign()
    leg, trunk, servo = design.leg, design.trunk, design.servo
    payload_kg = number_in("payload_kg (the paper's payload)", payload_kg, 0.0, PAYLOAD_MAX_KG)
    knees = knee_directions(leg_config)
    legs = "".join(_leg_xml(n, knees[n], leg, trunk, servo) for n in LEG_NAMES)
    lx, ly, lz = (0.5 * v for v in trunk.size)
    inertia = " ".join(f"{trunk.mass * (a**2 + b**2) / 3:.6f}" for a, b in ((ly, lz), (lx, lz), (lx, ly)))
    # The payload is a body of its own: the trunk's explicit <inertial> would ignore a geom's mass.
    payload = (
        f'\n      <body name="payload" pos="{trunk.payload_x} 0 {lz + PAYLOAD_HALF_SIZE[2]:.3f}">'
        f'\n        <geom name="payload" type="box" size="{" ".join(map(str, PAYLOAD_HALF_SIZE))}" mass="{payload_kg}"'
        f' rgba="0.8 0.5 0.1 1" contype="2" conaffinity="1"/>\n      </body>'
        if payload_kg > 0
        else ""
    )
    t = servo.torque_limit
    stiffness = {"hip1": servo.hip1_kp, "hip2": servo.kp, "knee": servo.kp}
    # MuJoCo's dcmotor with a position input is the servo of choice 7: a torque-space PD whose torque a
    # current-controlled driver delivers exactly (back-EMF compensated) until the supply voltage runs out,
    # which gives the stall torque at rest and no torque at the no-load speed.
    nominal = f"{servo.supply_voltage} {t} {servo.no_load_speed}"
    actuators = "\n".join(
        f'    <dcmotor name="{n}_{j}" joint="{n}_{j}" input="pos" nominal="{nominal}"'
        f' controller="{stiffness[j]} 0 {servo.kv} 0 0 {servo.supply_voltage}" saturation="{t} 0 0"'
        f' ctrlrange="{JOINT_RANGES[j][0]:.4f} {JOINT_RANGES[j][1]:.4f}"/>'
        for n in LEG_NAMES
        for j in ("hip1", "hip2", "knee")
    )
    touch = "\n".join(f'    <touch name="{n}_foot_force" site="{n}_foot_site"/>' for n in LEG_NAMES)
    header = mjcf_header(
        f"lilibot_{leg_config}",
        f"bioloco_gym.envs.lilibot_model.robot_xml({leg_config!r})",
        foot_friction=1.0,
        link_rgba="0.25 0.25 0.28 1",
        foot_rgba="0.9 0.9 0.9 1",
    )
    return f"""{header}
  <worldbody>
    <body name="trunk" pos="0 0 {leg.standing_height + 0.002:.3f}">
      <freejoint name="root"/>
      <inertial pos="{trunk.com_offset_x} 0 0" mass="{trunk.mass}"
                diaginertia="{inertia}"/>
      <geom name="trunk" type="box" size="{lx} {ly} {lz}" contype="2" conaffinity="1" mass="0"
            rgba="0.85 0.3 0.2 1"/>{payload}
      <site name="imu" pos="0 0 0" size="0.01"/>
      <camera name="track" mode="trackcom" pos="0.2 -0.9 0.35" xyaxes="1 0.2 0 0 0.3 1"/>{legs}
    </body>
  </worldbody>
  <actuator>
{actuators}
  </actuator>
  <sensor>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_acc" site="imu"/>
    <velocimeter name="imu_vel" site="imu"/>
{touch}
  </sensor>
</mujoco>
"""
