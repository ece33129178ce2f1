"""MJCF generation for the ML-CPG quadruped (seed 001, Liu, Xia, Zhang, Chen, J. Bionic Eng. 2018).

The paper's robot (section 3.1, Fig. 7): 560 x 200 x 300 mm without the head, 7.2 kg, two active pitch joints per
leg (hip, knee), femur and tibia 140 mm each; simulated in Webots with position-controlled joints (section 3.3.3).
Everything else is a modelling choice (model card). ``envs_assets/mlcpg_quadruped/mlcpg_quadruped.xml`` is this
module's output for the default design (``scripts/generate_robot_xml.py``, checked by a test); the scenes include it.

Conventions: x forward, y left, z up; the hip turns about -y, so a positive angle swings the foot forward; the knee
turns so that a positive angle flexes the leg (fore knees point backwards like elbows, hind knees forwards); zero on
every joint is the standing posture with the foot under the hip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from bioloco_gym.envs.mjcf import PositionServo, mjcf_header

LEG_NAMES: tuple[str, ...] = ("LF", "RF", "LH", "RH")
JOINTS: tuple[str, ...] = ("hip", "knee")


@dataclass(frozen=True, kw_only=True)
class MLCPGLeg:
    """One leg; m and kg (model card, choices 1-2).

    Attributes:
        femur: Hip to knee, the paper's 140 mm.
        tibia: Knee to foot centre, the paper's 140 mm.
        femur_mass: Femur with the knee motor.
        tibia_mass: Tibia.
        foot_mass: Foot sphere.
        foot_radius: Radius of the foot sphere.
        hip_height: Hip height above the ground standing (both joints at 0).
        hip_range: Hip joint range about standing, rad.
        knee_range: Knee joint range about standing, rad (+ flexion).
    """

    femur: float = 0.14
    tibia: float = 0.14
    femur_mass: float = 0.35
    tibia_mass: float = 0.2
    foot_mass: float = 0.05
    foot_radius: float = 0.015
    hip_height: float = 0.205
    hip_range: tuple[float, float] = (-1.0, 1.0)
    knee_range: tuple[float, float] = (-0.6, 1.4)

    def __post_init__(self) -> None:
        if min(self.femur, self.tibia, self.foot_radius, self.femur_mass, self.tibia_mass) <= 0:
            raise ValueError("leg lengths and masses must be positive")
        if not 0 < self.hip_height - self.foot_radius < self.femur + self.tibia:
            raise ValueError("hip_height must be reachable by femur + tibia")

    @property
    def standing_angle(self) -> float:
        """Femur and tibia inclination from vertical (rad) with the foot straight under the hip (equal links)."""
        reach = self.hip_height - self.foot_radius
        return math.acos(reach / (self.femur + self.tibia))

    @property
    def mass(self) -> float:
        """Mass of the whole leg."""
        return self.femur_mass + self.tibia_mass + self.foot_mass


@dataclass(frozen=True, kw_only=True)
class MLCPGTorso:
    """The rigid torso; m and kg (choice 3).

    Attributes:
        size: Full length, width and height (the paper's 560 x 200 mm; 100 mm deep, so that the robot stands 300 mm).
        mass: Torso mass (7.2 kg minus four legs).
        hip_x: Fore-aft distance of the hips from the torso centre.
        hip_y: Lateral distance of the legs from the torso centre (at the torso's sides).
        hip_z: Height of the hip axes below the torso centre.
    """

    size: tuple[float, float, float] = (0.56, 0.20, 0.10)
    mass: float = 4.8
    hip_x: float = 0.23
    hip_y: float = 0.10
    hip_z: float = 0.03

    def __post_init__(self) -> None:
        if self.mass <= 0 or min(self.size) <= 0:
            raise ValueError("the torso needs a positive mass and size")


@dataclass(frozen=True, kw_only=True)
class MLCPGDesign:
    """Everything about the body the paper leaves open, in one value (the env's ``design`` keyword).

    Attributes:
        leg: Leg description shared by all four legs (the knee direction follows the leg's girdle).
        torso: Torso description.
        servo: Servo description shared by all eight joints.
    """

    leg: MLCPGLeg = MLCPGLeg()
    torso: MLCPGTorso = MLCPGTorso()
    #: Choice 4 of the model card.
    servo: PositionServo = PositionServo(kp=41.0, kv=2.3, torque_limit=8.0, damping=0.1, armature=0.01)


#: The designs the ``design`` keyword takes by name.
DESIGNS: dict[str, MLCPGDesign] = {"default": MLCPGDesign()}


def _leg_xml(name: str, leg: MLCPGLeg, torso: MLCPGTorso, servo: PositionServo) -> str:
    x = torso.hip_x if name.endswith("F") else -torso.hip_x
    y = torso.hip_y if name.startswith("L") else -torso.hip_y
    # Fore knees behind the hip (an elbow), hind knees in front of it (a knee): the paper's Fig. 7 robot.
    s = -1.0 if name.endswith("F") else 1.0
    a = leg.standing_angle
    kx, kz = s * leg.femur * math.sin(a), -leg.femur * math.cos(a)
    fx, fz = -s * leg.tibia * math.sin(a), -leg.tibia * math.cos(a)
    knee_axis = "0 -1 0" if s < 0 else "0 1 0"  # + flexion either way: the foot moves towards the hip
    j = f'damping="{servo.damping}" armature="{servo.armature}"'
    r = leg.foot_radius
    return f"""
      <body name="{name}_femur" pos="{x} {y} {-torso.hip_z}">
        <joint name="{name}_hip" axis="0 -1 0" range="{leg.hip_range[0]} {leg.hip_range[1]}" {j}/>
        <geom class="link" type="capsule" size="0.015" fromto="0 0 0 {kx:.5f} 0 {kz:.5f}" mass="{leg.femur_mass}"/>
        <body name="{name}_tibia" pos="{kx:.5f} 0 {kz:.5f}">
          <joint name="{name}_knee" axis="{knee_axis}" range="{leg.knee_range[0]} {leg.knee_range[1]}" {j}/>
          <geom class="link" type="capsule" size="0.012" fromto="0 0 0 {fx:.5f} 0 {fz:.5f}" mass="{leg.tibia_mass}"/>
          <geom name="{name}_foot" class="foot" type="sphere" size="{r}" pos="{fx:.5f} 0 {fz:.5f}" mass="{leg.foot_mass}"/>
          <site name="{name}_foot_site" type="sphere" pos="{fx:.5f} 0 {fz:.5f}" size="{r + 0.005}" rgba="0 0 0 0"/>
        </body>
      </body>"""


def robot_xml(design: MLCPGDesign | None = None) -> str:
    """The robot-only MJCF (no ground, no lights) for a design (default: the model card's)."""
    design = design or MLCPGDesign()
    leg, torso, servo = design.leg, design.torso, design.servo
    legs = "".join(_leg_xml(n, leg, torso, servo) for n in LEG_NAMES)
    lx, ly, lz = (0.5 * v for v in torso.size)
    ranges = {"hip": leg.hip_range, "knee": leg.knee_range}
    actuators = "\n".join(
        f'    <position name="{n}_{j}" joint="{n}_{j}" kp="{servo.kp}" kv="{servo.kv}"'
        f' ctrlrange="{ranges[j][0]} {ranges[j][1]}" forcerange="{-servo.torque_limit} {servo.torque_limit}"/>'
        for n in LEG_NAMES
        for j in JOINTS
    )
    touch = "\n".join(f'    <touch name="{n}_foot_force" site="{n}_foot_site"/>' for n in LEG_NAMES)
    header = mjcf_header("mlcpg_quadruped", "bioloco_gym.envs.mlcpg_model.robot_xml()", foot_friction=1.0)
    return f"""{header}
  <worldbody>
    <body name="torso" pos="0 0 {leg.hip_height + torso.hip_z + 0.005:.4f}">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="{lx} {ly} {lz}" mass="{torso.mass}" contype="2" conaffinity="1"
            rgba="0.3 0.45 0.7 1"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <camera name="track" mode="trackcom" pos="0.3 -1.2 0.45" xyaxes="1 0.25 0 0 0.3 1"/>{legs}
    </body>
  </worldbody>
  <actuator>
{actuators}
  </actuator>
  <sensor>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
{touch}
  </sensor>
</mujoco>
"""
