"""MJCF generation for the UBot modular robot in its quadruped configuration (seed 003).

The paper (section II, Figs. 1-2): cubic modules of two halves turning about two perpendicular joints J00 and J10,
each -90 to 90 degrees, like a universal joint; 16 modules make the quadruped: four torso modules (the front one the
head sensor module, with three infrared range sensors and an accelerometer) and three modules a leg, the hip module
docked to the torso, the knee module, the ankle module with micro switches at its foot and at its front. The paper
gives no sizes or masses; each is a modelling choice (model card). ``envs_assets/ubot/ubot.xml`` is this module's
output for the default design (``scripts/generate_robot_xml.py``, checked by a test); the scenes include it.

Kinematics: each module's joints sit at its centre, so the moving part of a joint is the module's lower half with the
upper half of the module docked under it: one module edge between successive joints. J00 turns about -y (a positive
angle swings what hangs below forward), J10 about +x (a positive angle swings it to the left); with every joint at
zero a leg hangs straight down. Conventions: x forward, y left, z up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from bioloco_gym.envs.mjcf import PositionServo, mjcf_header

LEG_NAMES: tuple[str, ...] = ("LF", "RF", "LH", "RH")
#: The modules of a leg, hip (docked to the torso) to ankle (the foot).
MODULES: tuple[str, ...] = ("hip", "knee", "ankle")
#: The two joints of a module (section II): J00 in the leg's sagittal plane, J10 across it.
MODULE_JOINTS: tuple[str, ...] = ("j00", "j10")
#: The infrared range sensors of the head module (section IV.C, Fig. 12): name and heading (rad, + to the left).
#: T looks left, B ahead, C right (the seed's rules: T and B blocked means turn right).
INFRARED: tuple[tuple[str, float], ...] = (("T", math.radians(67.5)), ("B", 0.0), ("C", math.radians(-67.5)))
#: The pose the robot starts in (rad), the hip and knee J00 of legs LF, RF, LH, RH: the walking gait's equilibrium
#: offsets of Table I, the posture the motor neurons hold at y = 0 (the controller's own copy is
#: ``neural.ubot_motor.HIP_OFFSET`` / ``KNEE_OFFSET``, a body knowing nothing of its controller; a test checks that
#: they agree); each ankle keeps its foot parallel to the torso (eq. 5), every J10 at zero.
STANDING_HIP: tuple[float, ...] = (0.262, 0.262, -0.262, -0.262)
STANDING_KNEE: tuple[float, ...] = (-1.047, -1.047, 1.047, 1.047)


@dataclass(frozen=True, kw_only=True)
class UBotModule:
    """One UBot module (model card, choices 1-2); m and kg.

    Attributes:
        edge: Cube edge, the distance between the joints of docked modules.
        mass: Module mass (two halves, motors, battery share).
        joint_range: Range of either joint (the seed: -90 to 90 degrees), rad.
    """

    edge: float = 0.08
    mass: float = 0.25
    joint_range: tuple[float, float] = (-math.pi / 2, math.pi / 2)

    def __post_init__(self) -> None:
        if self.edge <= 0 or self.mass <= 0:
            raise ValueError("module edge and mass must be positive")
        if not self.joint_range[0] < 0 < self.joint_range[1]:
            raise ValueError("the joint range must contain zero")


@dataclass(frozen=True, kw_only=True)
class UBotDesign:
    """Everything about the body the paper leaves open, in one value (the env's ``design`` keyword).

    Attributes:
        module: The module shared by all 16.
        servo: The servo shared by all 24 leg joints.
        infrared_range: Largest distance the infrared sensors report, m (Fig. 12's measurement range).
        infrared_pitch: Upward tilt of the infrared sensors' beams from the head module's front face, rad.
        foot_friction: Sliding friction of the modules on the ground.
    """

    module: UBotModule = UBotModule()
    #: Choice 4 of the model card.
    servo: PositionServo = PositionServo(kp=12.0, kv=0.3, torque_limit=3.0, damping=0.05, armature=0.002)
    infrared_range: float = 0.6
    infrared_pitch: float = 0.0
    foot_friction: float = 0.9

    def __post_init__(self) -> None:
        if self.infrared_range <= 0 or self.foot_friction <= 0:
            raise ValueError("infrared_range and foot_friction must be positive")
        if not 0.0 <= self.infrared_pitch < math.pi / 4:
            raise ValueError("infrared_pitch must lie in [0, pi/4) rad")

    @property
    def mass(self) -> float:
        """The robot's mass: 16 modules."""
        return 16 * self.module.mass


#: The designs the ``design`` keyword takes by name.
DESIGNS: dict[str, UBotDesign] = {"default": UBotDesign()}


def _module_joints(leg: str, module: str, spec: UBotModule, servo: PositionServo) -> str:
    lo, hi = spec.joint_range
    common = f'range="{lo:.5f} {hi:.5f}" damping="{servo.damping}" armature="{servo.armature}"'
    return (
        f'<joint name="{leg}_{module}_j00" axis="0 -1 0" {common}/>'
        f'<joint name="{leg}_{module}_j10" axis="1 0 0" {common}/>'
    )


def _leg_xml(leg: str, spec: UBotModule, servo: PositionServo) -> str:
    e, half_mass = spec.edge, 0.5 * spec.mass
    x = 1.5 * e if leg.endswith("F") else -1.5 * e
    y = e if leg.startswith("L") else -e
    h = 0.5 * e
    # The hip module's upper half is docked to the torso's side: a box on the torso body (written by robot_xml).
    # Each moving body: the lower half of one module and the upper half of the next, one edge tall below the joint.
    link = f'<geom class="module" type="box" size="{h} {h} {h}" pos="0 0 {-h}" mass="{spec.mass}"/>'
    foot = (
        f'<geom name="{leg}_foot" class="foot" type="box" size="{h} {h} {0.5 * h}" pos="0 0 {-0.5 * h}"'
        f' mass="{half_mass}"/>'
        f'<site name="{leg}_sole" type="box" size="{h + 0.002} {h + 0.002} 0.006" pos="0 0 {-h}" rgba="0 0 0 0"/>'
        f'<site name="{leg}_front_lower" type="box" size="{0.5 * h + 0.003} {h + 0.002} {0.5 * h - 0.005}"'
        f' pos="{0.5 * h + 0.003} 0 {0.005 - 0.5 * h}"'
        f' rgba="1 0 0 0"/>'
    )
    # The front switch: the front half of the ankle module, its faces and edges (what meets a step first), but the
    # bottom 10 mm (the sole's edge, on the ground in every stance). The module's upper half rides on the knee's
    # body (tilted with the shank): its part of the switch is a site on its front face there, short of the bottom
    # edge (a flexed shank puts that edge on the ground).
    front_upper = (
        f'<site name="{leg}_front_upper" type="box" size="0.006 {h + 0.002} {0.5 * h - 0.003}"'
        f' pos="{h} 0 {0.003 - 1.5 * h}"'
        f' rgba="1 0 0 0"/>'
    )
    return f"""
      <body name="{leg}_hip" pos="{x} {y} 0">
        {_module_joints(leg, "hip", spec, servo)}
        {link}
        <body name="{leg}_knee" pos="0 0 {-e}">
          {_module_joints(leg, "knee", spec, servo)}
          {link}{front_upper}
          <body name="{leg}_ankle" pos="0 0 {-e}">
            {_module_joints(leg, "ankle", spec, servo)}
            {foot}
          </body>
        </body>
      </body>"""


def standing_height(design: UBotDesign, hip: float = 0.262, knee: float = -1.047) -> float:
    """Height of the hip joints above the ground in the paper's walking posture (Table I offsets, flat foot)."""
    e = design.module.edge
    return e * math.cos(hip) + e * math.cos(hip + knee) + 0.5 * e


def robot_xml(design: UBotDesign | None = None) -> str:
    """The robot-only MJCF (no ground, no lights) for a design (default: the model card's)."""
    design = design or UBotDesign()
    spec, servo = design.module, design.servo
    e, h = spec.edge, 0.5 * spec.edge
    legs = "".join(_leg_xml(n, spec, servo) for n in LEG_NAMES)
    # Torso: four modules in a row, the front one the head sensor module (infrared sensors on its front face, the
    # accelerometer inside); the hip modules' upper halves on the sides of the front and rear torso modules.
    names = ("torso_rear", "torso_mid_rear", "torso_mid_front", "head")
    torso = "".join(
        f'<geom name="{n}" class="module" type="box" size="{h} {h} {h}" pos="{x:.4f} 0 0" mass="{spec.mass}"/>'
        for n, x in zip(names, (-1.5 * e, -0.5 * e, 0.5 * e, 1.5 * e), strict=True)
    )
    hip_halves = "".join(
        f'<geom class="module" type="box" size="{h} {h} {0.5 * h}" pos="{x:.4f} {y} {0.5 * h}" mass="{0.5 * spec.mass}"/>'
        for x in (1.5 * e, -1.5 * e)
        for y in (e, -e)
    )
    tilt = math.cos(design.infrared_pitch)
    infrared = "".join(
        f'<site name="ir_{n}" pos="{2 * e + 0.001:.4f} 0 0" zaxis="{tilt * math.cos(a):.5f} {tilt * math.sin(a):.5f}'
        f' {math.sin(design.infrared_pitch):.5f}"'
        f' size="0.005" rgba="1 0 0 1"/>'
        for n, a in INFRARED
    )
    joints = [f"{leg}_{m}_{j}" for leg in LEG_NAMES for m in MODULES for j in MODULE_JOINTS]
    lo, hi = spec.joint_range
    actuators = "\n".join(
        f'    <position name="{j}" joint="{j}" kp="{servo.kp}" kv="{servo.kv}" ctrlrange="{lo:.5f} {hi:.5f}"'
        f' forcerange="{-servo.torque_limit} {servo.torque_limit}"/>'
        for j in joints
    )
    touch = "\n".join(
        f'    <touch name="{leg}_{part}_switch" site="{leg}_{part}"/>'
        for part in ("sole", "front_lower", "front_upper")
        for leg in LEG_NAMES
    )
    rangefinders = "\n".join(
        f'    <rangefinder name="ir_{n}" site="ir_{n}" cutoff="{design.infrared_range}"/>' for n, _ in INFRARED
    )
    header = mjcf_header("ubot", "bioloco_gym.envs.ubot_model.robot_xml()", foot_friction=design.foot_friction)
    module_class = (
        '\n  <default>\n    <default class="module">\n'
        f'      <geom contype="2" conaffinity="1" friction="{design.foot_friction} 0.02 0.001" condim="3"'
        ' rgba="0.85 0.55 0.2 1"/>\n    </default>\n  </default>'
    )
    z = standing_height(design) + 0.005
    return f"""{header}{module_class}
  <worldbody>
    <body name="torso" pos="0 0 {z:.4f}">
      <freejoint name="root"/>
      {torso}{hip_halves}
      <site name="imu" pos="{1.5 * e:.4f} 0 0" size="0.01"/>{infrared}
      <camera name="track" mode="trackcom" pos="0.2 -0.9 0.35" xyaxes="1 0.2 0 0 0.3 1"/>{legs}
    </body>
  </worldbody>
  <actuator>
{actuators}
  </actuator>
  <sensor>
    <accelerometer name="imu_accel" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
{touch}
{rangefinders}
  </sensor>
</mujoco>
"""
