"""MJCF generation for DACBOT (seed 002, Manoonpong lab, "Adaptive parallel reflex- and decoupled CPG-based control").

A planar biped suspended over the treadmill by its support frame: a shaft through the hips sits in rubber
dampers, so the torso may move fore-aft, up and down and pitch (slide x, slide z, hinge y) against their springs,
and nothing else. Both legs are one :class:`BipedLeg` description. Optional
asymmetries of the paper's section 3.2: a mass on one lower leg, a rubber band on one upper leg.

Joint conventions (the env converts to the paper's degrees): hip 0 = vertical, positive = thigh forward;
knee 0 = straight, negative = lower leg bent backwards; ankle 0 = foot flat.
"""

from __future__ import annotations

from dataclasses import dataclass

from bioloco_gym.envs.mjcf import check_contact_solref, contact_solref_attributes, mjcf_header
from bioloco_gym.validation import non_negative_pair

LEG_NAMES: tuple[str, ...] = ("L", "R")


@dataclass(frozen=True, kw_only=True)
class BipedLeg:
    """One DACBOT leg (m, kg, rad).

    Attributes:
        thigh: Upper leg length (paper: 11 cm).
        shank: Lower leg length (paper: 10 cm).
        thigh_mass: Upper leg with its knee motor.
        shank_mass: Lower leg with the foot.
        foot_length: Flat foot, heel to toe.
        hip_range: Hip stops (paper: 60-120 deg, i.e. +-30 deg about vertical).
        knee_range: Knee stops (paper: straight to 90 deg back).
        ankle_stiffness: Ankle spring, N·m/rad (the paper's springy ankles).
        ankle_damping: Ankle damping, N·m·s/rad.
        foot_contact: MuJoCo ``solref`` of the feet's contact with the belt, (time constant s, damping ratio), or
            None for MuJoCo's default (0.02, 1), a hard foot. A larger ratio damps a landing foot's bounce: a rubber
            sole (model card, "Belt speed and the body"; the paper does not describe the soles).
    """

    thigh: float = 0.11
    shank: float = 0.10
    thigh_mass: float = 0.050
    shank_mass: float = 0.025
    foot_length: float = 0.05
    hip_range: tuple[float, float] = (-0.5236, 0.5236)
    knee_range: tuple[float, float] = (-1.5708, 0.0)
    ankle_stiffness: float = 0.5
    ankle_damping: float = 0.05
    foot_contact: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        check_contact_solref("foot_contact", self.foot_contact)


@dataclass(frozen=True, kw_only=True)
class BipedTorso:
    """The torso with the hip motors and electronics.

    Attributes:
        size: Width (y), depth (x), height (z) (paper: 10 x 7 x 6 cm).
        mass: Torso mass (520 g robot minus two legs).
        support_pitch_stiffness: Rubber dampers of the support shaft, N·m/rad about pitch.
        support_pitch_damping: Their damping, N·m·s/rad.
        support_x_stiffness: Rubber dampers fore-aft, N/m (0: x is free).
        support_x_damping: Their damping, N·s/m.
        support_z_stiffness: Rubber dampers up-down, N/m, relaxed at the standing height (0: z is free).
        support_z_damping: Their damping, N·s/m.
        support_z_lift: Height (m) above the standing height at which the up-down dampers are relaxed; above 0 the
            frame carries part of the weight of a robot standing on straight legs (default 0: the legs carry it).
        support_pitch_lean: Pitch (rad, nose down positive) at which the pitch dampers are relaxed: a torso held
            leaning forward, the paper's "running posture" on the faster belt (default 0: upright).
    """

    size: tuple[float, float, float] = (0.10, 0.07, 0.06)
    mass: float = 0.37
    support_pitch_stiffness: float = 20.0
    support_pitch_damping: float = 0.4
    support_x_stiffness: float = 200.0
    support_x_damping: float = 2.0
    support_z_stiffness: float = 100.0
    support_z_damping: float = 1.0
    support_z_lift: float = 0.0
    support_pitch_lean: float = 0.0

    def __post_init__(self) -> None:
        springs = (self.support_pitch_stiffness, self.support_x_stiffness, self.support_z_stiffness)
        dampers = (self.support_pitch_damping, self.support_x_damping, self.support_z_damping)
        if min(springs + dampers) < 0 or self.mass <= 0 or min(self.size) <= 0:
            raise ValueError("the torso needs a positive mass and size and non-negative frame springs and dampers")
        # A lean past 1 rad (57 deg) would start the torso at the env's fall check (60 deg); NaN fails the test too.
        if not abs(self.support_pitch_lean) < 1.0:
            raise ValueError(f"support_pitch_lean must lie within +-1 rad, got {self.support_pitch_lean}")


@dataclass(frozen=True, kw_only=True)
class VoltageMotor:
    """The hip and knee motors driven by the reflex network's voltage U (eq. 3 of the paper).

    A DC motor tau = K/R (U - K omega) (MuJoCo ``dcmotor`` with voltage input), sized so that U = 2.2 (the
    paper's gain G with a fully active motor neuron) stalls at ``stall_torque`` and runs free at ``no_load_speed``.

    Attributes:
        voltage: Nominal drive voltage (= G).
        stall_torque: Torque at rest and full voltage, N·m.
        no_load_speed: Speed at full voltage and no load, rad/s.
        armature: Reflected rotor inertia, kg·m².
    """

    voltage: float = 2.2
    stall_torque: float = 0.7
    no_load_speed: float = 6.0
    armature: float = 0.0005

    def __post_init__(self) -> None:
        if min(self.voltage, self.stall_torque, self.no_load_speed) <= 0 or self.armature < 0:
            raise ValueError("a motor needs positive voltage, stall torque and no-load speed, and armature >= 0")

    @property
    def torque_constant(self) -> float:
        """K of tau = K/R (U - K omega), N·m/A (= V·s/rad): voltage over free speed."""
        return self.voltage / self.no_load_speed

    @property
    def resistance(self) -> float:
        """R of the winding, ohm: K times voltage over stall torque."""
        return self.torque_constant * self.voltage / self.stall_torque


@dataclass(frozen=True, kw_only=True)
class DacbotDesign:
    """Everything about DACBOT's body the paper leaves open, in one value (model card choices 1-4).

    The env's ``design`` keyword takes one, so that a study of the body (a faster knee, a frame that carries
    more weight) is a documented variant of the model rather than an edited file.

    Attributes:
        leg: Leg description shared by both legs.
        torso: Torso and support frame.
        hip_motor: The two hip motors.
        knee_motor: The two knee motors.
    """

    leg: BipedLeg = BipedLeg()
    torso: BipedTorso = BipedTorso()
    hip_motor: VoltageMotor = VoltageMotor()
    knee_motor: VoltageMotor = VoltageMotor()


#: A body in which the reflex gait's cadence follows the belt (model card, "Belt speed and the body"): hip motors
#: slower and weaker than the knee motors, a frame that carries part of the weight (relaxed 1.5 cm above the
#: standing height) and is soft in pitch. Found by the random body search of ``scripts/dacbot_body_search.py``,
#: not measured on the robot; the default design stays the model card's (choices 1-4) because in the search the
#: cadence rises in only a minority of bodies and this one is a searched point.
BELT_ADAPTIVE_DESIGN = DacbotDesign(
    torso=BipedTorso(
        support_x_stiffness=400.0, support_z_stiffness=130.0, support_z_lift=0.015, support_pitch_stiffness=5.0
    ),
    hip_motor=VoltageMotor(no_load_speed=4.0, stall_torque=0.45),
    knee_motor=VoltageMotor(no_load_speed=11.0, stall_torque=1.0),
)

#: The designs the ``design`` keyword takes by name (from a config file, a command line or a benchmark condition).
DESIGNS: dict[str, DacbotDesign] = {"default": DacbotDesign(), "belt_adaptive": BELT_ADAPTIVE_DESIGN}


def robot_xml(
    *,
    added_mass: tuple[float, float] = (0.0, 0.0),
    elastic_band: tuple[float, float] = (0.0, 0.0),
    design: DacbotDesign | None = None,
) -> str:
    """The robot-only MJCF (torso, legs, motors, sensors; no treadmill).

    Args:
        added_mass: Extra mass (kg) on the (left, right) lower leg (paper: 197 g on one leg).
        elastic_band: Stiffness (N/m) of a rubber band from the torso's back to the (left, right) upper leg,
            slack at the hip's rear stop and stretched by a forward swing (paper: 39.4 N/m on one leg).
        design: Legs, torso, frame and motors (default: the model card's).

    Raises:
        ValueError: unless the masses and stiffnesses are (left, right) pairs of finite numbers >= 0.
    """
    design = design or DacbotDesign()
    leg, torso = design.leg, design.torso
    added_mass = non_negative_pair("added_mass (kg)", added_mass)
    elastic_band = non_negative_pair("elastic_band (N/m)", elastic_band)
    w, d, h = torso.size
    hip_z = leg.thigh + leg.shank + 0.012
    legs, tendons = [], []
    for side, y, mass, band in zip(LEG_NAMES, (0.025, -0.025), added_mass, elastic_band, strict=True):
        extra = (
            f'\n            <geom name="{side}_added_mass" type="box" size="0.012 0.008 0.012" pos="0 0 {-0.5 * leg.shank}"'
            f' mass="{mass}" rgba="0.9 0.7 0.1 1"/>'
            if mass > 0
            else ""
        )
        legs.append(f"""
      <body name="{side}_thigh" pos="0 {y} {-0.5 * h}">
        <joint name="{side}_hip" axis="0 -1 0" range="{leg.hip_range[0]} {leg.hip_range[1]}" armature="{design.hip_motor.armature}"/>
        <geom class="link" type="capsule" size="0.008" fromto="0 0 0 0 0 {-leg.thigh}" mass="{leg.thigh_mass}"/>
        <site name="{side}_band_thigh" pos="0 0 {-0.6 * leg.thigh}" size="0.004"/>
        <body name="{side}_shank" pos="0 0 {-leg.thigh}">
          <joint name="{side}_knee" axis="0 -1 0" range="{leg.knee_range[0]} {leg.knee_range[1]}" armature="{design.knee_motor.armature}"/>
          <geom class="link" type="capsule" size="0.007" fromto="0 0 0 0 0 {-leg.shank}" mass="{0.7 * leg.shank_mass}"/>{extra}
          <body name="{side}_foot" pos="0 0 {-leg.shank}">
            <joint name="{side}_ankle" axis="0 -1 0" range="-0.5 0.5" stiffness="{leg.ankle_stiffness}" damping="{leg.ankle_damping}"/>
            <geom name="{side}_foot" class="foot" type="box" size="{0.5 * leg.foot_length} 0.012 0.006"
                  pos="0.008 0 -0.006" mass="{0.3 * leg.shank_mass}"{contact_solref_attributes(leg.foot_contact)}/>
            <site name="{side}_foot_site" type="box" pos="0.008 0 -0.006" size="{0.5 * leg.foot_length + 0.004} 0.016 0.010"
                  rgba="0 0 0 0"/>
          </body>
        </body>
      </body>""")
        if band > 0:
            # Slack length = the thigh-site distance at the rear hip stop: the band only pulls when stretched.
            tendons.append(
                f'    <spatial name="{side}_band" stiffness="{band}" springlength="0 {_band_rest_length(leg, d)}"'
                f' rgba="0.9 0.2 0.2 1" width="0.002">\n      <site site="band_anchor"/>\n'
                f'      <site site="{side}_band_thigh"/>\n    </spatial>'
            )
    motors = "\n".join(
        f'    <dcmotor name="{side}_{joint}" joint="{side}_{joint}" input="voltage"'
        f' nominal="{motor.voltage} {motor.stall_torque} {motor.no_load_speed}" ctrlrange="{-motor.voltage} {motor.voltage}"/>'
        for side in LEG_NAMES
        for joint, motor in (("hip", design.hip_motor), ("knee", design.knee_motor))
    )
    sensors = "\n".join(f'    <touch name="{side}_contact" site="{side}_foot_site"/>' for side in LEG_NAMES)
    tendon_block = f"\n  <tendon>\n{chr(10).join(tendons)}\n  </tendon>" if tendons else ""
    header = mjcf_header("dacbot", "bioloco_gym.envs.dacbot_model.robot_xml()", foot_friction=0.9)
    # Written only when set, so that the shipped dacbot.xml (upright) stays as it was.
    lean = f' springref="{torso.support_pitch_lean}"' if torso.support_pitch_lean else ""
    return f"""{header}
  <worldbody>
    <body name="torso" pos="0 0 {hip_z + 0.5 * h + 0.003:.4f}">
      <joint name="root_x" type="slide" axis="1 0 0" stiffness="{torso.support_x_stiffness}"
             damping="{torso.support_x_damping}"/>
      <joint name="root_z" type="slide" axis="0 0 1" stiffness="{torso.support_z_stiffness}"
             damping="{torso.support_z_damping}" springref="{torso.support_z_lift}"/>
      <joint name="root_pitch" type="hinge" axis="0 -1 0" stiffness="{torso.support_pitch_stiffness}"
             damping="{torso.support_pitch_damping}"{lean}/>
      <geom name="torso" type="box" size="{0.5 * d} {0.5 * w} {0.5 * h}" mass="{torso.mass}" contype="2" conaffinity="1"
            rgba="0.2 0.4 0.8 1"/>
      <site name="imu" size="0.005"/>
      <site name="band_anchor" pos="{-0.5 * d} 0 {-0.5 * h}" size="0.004"/>
      <camera name="track" mode="trackcom" pos="0.3 -0.45 -0.1" xyaxes="0.83 0.55 0 0 0.1 1"/>{"".join(legs)}
    </body>
  </worldbody>{tendon_block}
  <actuator>
{motors}
  </actuator>
  <sensor>
{sensors}
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
  </sensor>
</mujoco>
"""


def _band_rest_length(leg: BipedLeg, torso_depth: float) -> float:
    """Distance anchor-to-thigh site with the hip at its rear stop (the band's slack length).

    The anchor sits on the torso's back edge level with the hips, half the torso depth behind them.
    """
    import math

    r = 0.6 * leg.thigh
    q = leg.hip_range[0]
    # Thigh site relative to the hip: (r sin q, -r cos q); anchor relative to the hip: (-d/2, 0).
    dx = r * math.sin(q) + 0.5 * torso_depth
    dz = -r * math.cos(q)
    return round(math.hypot(dx, dz), 5)
