"""MJCF generation for the Fukuoka lab's pneumatic-muscle quadruped (seed 000, sections 2.1-2.2).

A rigid 520 x 280 mm, 7.4 kg torso on four 3-link legs whose joints all turn about the pitch axis (fore: scapula,
shoulder, elbow; hind: hip, knee, ankle). Each leg carries six McKibben muscles as MuJoCo fixed tendons with
constant moment arms: a flexor and an extensor on the proximal and middle joints (four single-joint muscles) and
two two-joint muscles over the middle and distal joints. The muscles are ``motor`` actuators on their tendons
whose tension the body env computes from the muscle pressure and length (:mod:`bioloco_gym.envs.pneumatics`);
MuJoCo only applies it. Elastic strings fore and aft hang the torso from fixed anchors, as on the paper's
treadmill.

Conventions: every joint is 0 in the standing posture; a positive angle **extends** the joint (the proximal joint
swings the leg backwards, the middle and distal joints open). A flexor tendon therefore lengthens with a positive
angle (coefficient +r) and an extensor shortens (-r). All legs are one :class:`PneumaticLeg` description with
fore and hind instances.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from bioloco_gym.envs.mjcf import check_contact_solref, contact_solref_attributes, mjcf_header
from bioloco_gym.envs.pneumatics import MuscleParams
from bioloco_gym.validation import flag, non_negative, require_choice

LEG_NAMES: tuple[str, ...] = ("LF", "RF", "LH", "RH")
#: Radius of the spherical feet (m).
FOOT_RADIUS = 0.02
#: Where the suspension strings hold the torso (:class:`PneumaticTorso`), the model card's first.
STRING_ENDS = ("centre", "corners")
#: Mass of each foot, kg (also with a sole: the sole changes only the contact).
FOOT_MASS = 0.02
#: How much higher than on its running strings the harness hangs the torso, m: the feet swing clear of the belt.
HARNESS_LIFT = 0.15
#: The mocap body that carries the string anchors when they follow the torso (``PneumaticTorso.anchors_follow``).
TROLLEY = "string_trolley"
#: The harness's tendons (:func:`robot_xml` with ``suspended`` or ``placed``): four stiff strings on the torso's corners.
HARNESS_TENDONS = tuple(f"harness_{end}_{side}" for end in ("front", "rear") for side in ("left", "right"))
#: Muscles of a leg, in motoneuron order Mn1..Mn6 (controllers.md 1.4).
MUSCLE_NAMES: tuple[str, ...] = (
    "prox_flexor",
    "prox_extensor",
    "mid_flexor",
    "mid_extensor",
    "biarticular_flexor",
    "biarticular_extensor",
)


@dataclass(frozen=True, kw_only=True)
class PneumaticLeg:
    """One leg (m, kg, rad). Link angles are from the vertical in the standing posture, positive = foot forward.

    Attributes:
        joints: Joint names, proximal to distal.
        lengths: Link lengths.
        angles: Standing link angles (a cat-like zig-zag).
        masses: Link masses.
        joint_range: Range of every joint about standing (+-45 deg; model card choice 1 and "Body search").
        damping: Joint damping, N·m·s/rad (muscle and joint viscosity).
        moment_arm: Moment arm of every muscle about every joint it crosses.
        stop_time_constant: Time constant (s) of MuJoCo's joint-limit constraint, i.e. how hard the joint stops
            are: 0.02 (MuJoCo's default) is a hard stop, larger values a rubber stopper (model card, tried).
        biarticular_middle_ratio: The two-joint muscles' moment arm at the middle joint over their arm at the
            distal joint (1: equal arms, the model card's; a cat's gastrocnemius has the smaller arm at the knee).
        straight_stop: Margin (rad) short of straight at which the middle and distal joints stop extending
            (:data:`STRAIGHT_STOP` in the model card's legs), or None for the symmetric ``joint_range`` alone, which
            lets a joint that stands bent by less than the range (the fore elbow: 35 deg) extend past straight.
        muscle_lengths: Standing length of the single-joint and of the two-joint muscles (m; the seed gives them only
            in its Fig. 3a). With the moment arm they set how far a radian of joint rotation contracts a muscle
            (arm / relaxed length), so how stiff a pressurised pair holds its joint and whether the 34 % contraction
            limit falls inside the joint's range (model card, "Legs that carry the robot").
        foot_width: Lateral length of the foot (m) beyond its round end caps: 0 is the model card's 20 mm sphere;
            a positive width makes the foot a sideways capsule of the same radius, a sole that resists the torso's
            roll while the foot stands (pitch joints only, so the foot rolls with the torso; the seed describes
            no foot shape).
        foot_contact: MuJoCo ``solref`` of the foot's contact with the belt, (time constant s, damping ratio), or
            None for MuJoCo's default (0.02, 1), a hard foot. A larger ratio damps the foot's bounce, a longer time
            constant lets it sink further: a rubber pad (model card, "Where the load falls in the extensor phase").
            The foot geom then takes contact priority, so the contact gets exactly this ``solref`` (MuJoCo would
            otherwise average it with the belt's); friction and ``condim`` are the foot's either way.
    """

    joints: tuple[str, str, str]
    lengths: tuple[float, float, float]
    angles: tuple[float, float, float]
    masses: tuple[float, float, float] = (0.2, 0.18, 0.12)
    joint_range: float = math.radians(45.0)
    damping: float = 1.0
    moment_arm: float = 0.015
    stop_time_constant: float = 0.03
    biarticular_middle_ratio: float = 1.0
    straight_stop: float | None = None
    muscle_lengths: tuple[float, float] = (0.25, 0.30)
    foot_width: float = 0.0
    foot_contact: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if (
            min(*self.lengths, *self.masses, *self.muscle_lengths, self.moment_arm, self.stop_time_constant) <= 0
            or self.damping < 0
        ):
            raise ValueError(
                "leg lengths, masses, muscle lengths, moment arm and stop time constant must be positive, damping >= 0"
            )
        if self.foot_width < 0:
            raise ValueError(f"foot_width must be >= 0 m, got {self.foot_width}")
        check_contact_solref("foot_contact", self.foot_contact)
        if not 0.0 <= self.biarticular_middle_ratio <= 2.0:
            raise ValueError(f"biarticular_middle_ratio must lie in [0, 2], got {self.biarticular_middle_ratio}")
        if not 0.0 < self.joint_range < math.pi / 2:
            raise ValueError(f"joint_range must lie in (0, pi/2) rad, got {self.joint_range}")
        if self.straight_stop is not None and not 0.0 <= self.straight_stop < min(self.bends()):
            raise ValueError(f"straight_stop must lie in [0, {min(self.bends()):.3f}) rad, got {self.straight_stop}")

    @property
    def height(self) -> float:
        """Vertical extent of the standing leg, joint to foot centre."""
        return sum(length * math.cos(a) for length, a in zip(self.lengths, self.angles, strict=True))

    def bends(self) -> tuple[float, float]:
        """How far the middle and distal joints stand bent (rad): the extension that would make them straight."""
        return abs(self.angles[1] - self.angles[0]), abs(self.angles[2] - self.angles[1])

    def extension_limits(self) -> tuple[float, float, float]:
        """Each joint's extension stop (rad from standing): the range, or short of straight (``straight_stop``)."""
        if self.straight_stop is None:
            return self.joint_range, self.joint_range, self.joint_range
        middle, distal = (min(self.joint_range, bend - self.straight_stop) for bend in self.bends())
        return self.joint_range, middle, distal

    def axis_signs(self) -> tuple[int, int, int]:
        """Sign of the y axis that makes a positive angle extend each joint (see the module docstring)."""
        signs = [1]  # proximal: positive about +y swings a downward link backwards
        for upper, lower in zip(self.angles[:-1], self.angles[1:], strict=True):
            signs.append(1 if lower - upper > 0 else -1)
        return signs[0], signs[1], signs[2]


#: How far short of straight the middle and distal joints stop extending (model card choice 1): at straight, since a
#: joint cannot bend backwards (the soft stop lets it overshoot a little under load, as a rubber stopper would). Only
#: the fore elbow, which stands bent by 35 deg, less than the +-45 deg range, is limited by it (ninth session; before,
#: it stood past straight 59 % of the time).
STRAIGHT_STOP = 0.0

#: Fore legs: scapula, upper arm, forearm; hind legs: thigh, shank, metatarsus. Lengths after the cat (seed:
#: "determined based on the biological findings"; values not given), chosen so both stand 0.305 m tall.
FORE_LEG = PneumaticLeg(
    joints=("scapula", "shoulder", "elbow"),
    lengths=(0.09, 0.12, 0.12),
    angles=(math.radians(20.0), math.radians(-30.0), math.radians(5.0)),
    straight_stop=STRAIGHT_STOP,
)
HIND_LEG = PneumaticLeg(
    joints=("hip", "knee", "ankle"),
    lengths=(0.14, 0.13, 0.09),
    angles=(math.radians(30.0), math.radians(-40.0), math.radians(20.0)),
    straight_stop=STRAIGHT_STOP,
)


@dataclass(frozen=True, kw_only=True)
class PneumaticTorso:
    """The rigid torso and its suspension.

    Attributes:
        size: Length (x), width (y), height (z) of the torso box (paper: 520 x 280 mm).
        mass: Torso mass: 7.4 kg minus the legs.
        string_stiffness: Each elastic string, N/m (tension only).
        string_sag: How far below the standing height the strings alone would hold the torso (the paper: ~50 mm
            below the running height; model card choice 7).
        string_height: Height of the string anchors above the torso's running position.
        string_ends: Where the strings hold the torso: ``"centre"``, one string on the middle of its front and one on
            its rear edge (the seed: "an elastic string on each end of the front and rear"); ``"corners"``, the same
            stiffness split between the two top corners of each end (a bridle), which adds a roll stiffness of about
            2 x string_stiffness x (half the width)^2 (model card, "Legs that carry the robot").
        string_spread: With ``"corners"``: how far out the two points of each end sit, as a share of the way from
            the midline to the corner (1 = the corners, 0.5 = halfway); the roll stiffness scales with its square.
        roll_damping: A viscous torque against the torso's roll rate about its long axis, N·m·s/rad (default 0):
            a stand-in for what the seed's setup adds and the model otherwise lacks, the tubes tethering the robot
            and the string a person holds (model card, "A disturbed start"). Passive: no sensor, nothing the
            controller reads.
        anchors_follow: Hang the strings from a trolley that follows the torso fore-aft (default False: anchors fixed
            above the belt). The strings then pull up and never along, and the robot runs at its own speed over the
            belt: a treadmill run exactly at the robot's speed, as the paper's operator ran it (section 2.1), seen
            from the robot (model card, "Towed by its strings").
    """

    size: tuple[float, float, float] = (0.52, 0.28, 0.08)
    mass: float = 5.4
    string_stiffness: float = 700.0
    string_sag: float = 0.075
    string_height: float = 0.6
    string_ends: str = "centre"
    string_spread: float = 1.0
    roll_damping: float = 0.0
    anchors_follow: bool = False

    def __post_init__(self) -> None:
        flag("anchors_follow", self.anchors_follow)
        if self.mass <= 0 or min(self.size) <= 0 or self.string_stiffness <= 0 or self.string_height <= 0:
            raise ValueError("the torso needs a positive mass, size, string stiffness and string height")
        if self.string_sag < 0:
            raise ValueError(f"string_sag must be >= 0, got {self.string_sag}")
        require_choice("string_ends", self.string_ends, STRING_ENDS)
        if not 0.0 <= self.string_spread <= 1.0:
            raise ValueError(f"string_spread must lie in [0, 1], got {self.string_spread}")
        non_negative("roll_damping", self.roll_damping)


@dataclass(frozen=True, kw_only=True)
class PneumaticDesign:
    """Everything about the quadruped's body the paper leaves open, in one value (model card choices 1-9).

    The env's ``design`` keyword takes one, so that a study of the body (softer stops, longer hind legs, other
    strings or pressure dynamics) is a documented variant of the model rather than an edited file.

    Attributes:
        fore: Fore-leg description.
        hind: Hind-leg description.
        torso: Torso and suspension strings.
        muscle: McKibben muscles and valves.
    """

    fore: PneumaticLeg = FORE_LEG
    hind: PneumaticLeg = HIND_LEG
    torso: PneumaticTorso = PneumaticTorso()
    muscle: MuscleParams = MuscleParams(fill_tau_s=0.05)

    @property
    def hanging_height(self) -> float:
        """Height of the torso centre when the strings alone carry the robot (no foot on the belt), m.

        The strings' slack length is set so (:func:`robot_xml`): ``torso.string_sag`` below the standing height. The
        paper's torso runs ~50 mm above it ("the torso would hang ~50 mm lower ... if the feet did not touch").
        """
        return standing_torso_height(self.fore, self.hind, self.torso) - self.torso.string_sag

    @property
    def weight(self) -> float:
        """The robot's weight, N (torso, links and feet; model card, "Masses and dimensions")."""
        return robot_weight(self.fore, self.hind, self.torso)

    def with_legs(self, **changes: Any) -> PneumaticDesign:
        """This design with the same :class:`PneumaticLeg` fields changed in the fore and the hind legs."""
        return replace(self, fore=replace(self.fore, **changes), hind=replace(self.hind, **changes))


#: The body of the first to fifth sessions (the first prototype's values: 12 mm arms, +-30 deg joints with damping
#: 0.5 and hard stops, strings 500 N/m with a 50 mm sag, valves tau 40 ms), kept so that numbers measured on it can
#: be reproduced (``design=FIRST_BODY_DESIGN``): it paces with feedback but does not pronk (model card, CHANGELOG).
FIRST_BODY_DESIGN = PneumaticDesign(
    fore=replace(FORE_LEG, joint_range=math.radians(30.0), damping=0.5, moment_arm=0.012, stop_time_constant=0.02),
    hind=replace(HIND_LEG, joint_range=math.radians(30.0), damping=0.5, moment_arm=0.012, stop_time_constant=0.02),
    torso=PneumaticTorso(string_stiffness=500.0, string_sag=0.05),
    muscle=MuscleParams(fill_tau_s=0.04),
)


#: Legs that stand on a sole with a damped contact (thirteenth session; model card, "Where the load falls in the
#: extensor phase"): the shipped legs a quarter of the way towards the 489 N/m strong pacer of
#: ``scripts/pneumatic_alignment_search.py`` (arms 18 mm, damping 0.98, stops 0.041 s, +-41.5 deg, two-joint middle
#: arm ratio 0.81, valves 49.5 ms), strings 700 N/m relaxed 60 mm below standing, and 160 mm sideways soles whose
#: contact is damped (solref 0.02 s, ratio 1.5; a rubber pad). Run with ``motor_map="paper_touchdown"`` (the seed's
#: synergy), the feet stay on the belt into the end of their extensor phase, so the load feedback lengthens the
#: cycle as in the paper while the pronk and the pace hold. An option for studies, not the default: the soles are wider
#: than the robot's feet are likely to be, and the strong network still paces (model card).
LOADED_STANCE_DESIGN = PneumaticDesign(
    torso=PneumaticTorso(string_stiffness=700.0, string_sag=0.06),
    muscle=MuscleParams(fill_tau_s=0.0495),
).with_legs(
    moment_arm=0.018,
    damping=0.98,
    stop_time_constant=0.041,
    joint_range=math.radians(41.5),
    biarticular_middle_ratio=0.81,
    foot_width=0.16,
    foot_contact=(0.02, 1.5),
)

#: The shipped body on roll-stiff strings (thirty-fifth session; model card, "The body's own roll"): each end's string
#: split over two points of its top edge halfway out to the corner, which gives the torso a roll stiffness (its kicked
#: roll swings back at ~0.8 s). On it the weak network holds a steady pace stride by stride and the strong one does
#: not, the paper's contrast; but only in a narrow band of the spread (0.5-0.55), with no fall, and partly by the strong
#: network's longer cycle. An option for studies, not the default: the seed has one string at each end.
CORNER_STRINGS_DESIGN = PneumaticDesign(torso=PneumaticTorso(string_ends="corners", string_spread=0.5))

#: A body whose legs carry it along the belt at their own speed (thirty-sixth session; model card, "Towed by its
#: strings"): the string anchors on a trolley over the torso (``anchors_follow``, no tow: a belt run at the robot's
#: speed, as the paper's was), legs found by a random search of tow-free bodies for a pace that runs forward
#: (``scripts/pneumatic_body_search.py tow_free``): arms 9.8 mm, damping 0.475, stops 0.04 s, +-41.6 deg, two-joint
#: middle arm ratio 0.2, strings 254 N/m relaxed 112 mm below standing, valves 26 ms. With feedback the weak network
#: paces at 0.86-0.88 m/s over the belt by the criterion and the strong network does not, but the fore feet drag
#: through their swing (0.3-1.5 mm over the belt): the pace is the hind legs'. Without feedback the hind feet land 0.2
#: cycles after the fore feet, no pronk. An option for studies, not the default (model card).
TOW_FREE_DESIGN = PneumaticDesign(
    torso=PneumaticTorso(string_stiffness=254.0, string_sag=0.112, anchors_follow=True),
    muscle=MuscleParams(fill_tau_s=0.026),
).with_legs(
    moment_arm=0.0098,
    damping=0.475,
    stop_time_constant=0.04,
    joint_range=math.radians(41.6),
    biarticular_middle_ratio=0.2,
)

#: A tow-free body whose four feet step (thirty-eighth session; model card, "Towed by its strings"): strings on the
#: trolley as ``TOW_FREE_DESIGN``'s, legs from the ``tow_free_swing`` search's third stage
#: (``scripts/pneumatic_body_search.py tow_free_swing``, the first of its forward pacers with every foot swinging,
#: rounded): arms 14.2 mm, damping 0.755, stops 0.034 s, +-41.7 deg, two-joint middle-arm ratio 0.316, strings 235 N/m
#: relaxed 91 mm below standing, valves 36 ms. With feedback the weak network paces by the criterion on four stepping
#: legs (every foot 8.6 mm or more over the belt in its swing) at 0.54-0.57 m/s over the belt, mostly irregular stride
#: by stride, and the strong network does not; no pronk, the roll not at the pace period. An option for studies.
TOW_FREE_STEPPING_DESIGN = PneumaticDesign(
    torso=PneumaticTorso(string_stiffness=235.0, string_sag=0.091, anchors_follow=True),
    muscle=MuscleParams(fill_tau_s=0.036),
).with_legs(
    moment_arm=0.0142,
    damping=0.755,
    stop_time_constant=0.034,
    joint_range=math.radians(41.7),
    biarticular_middle_ratio=0.316,
)

#: The designs the ``design`` keyword takes by name (from a config file, a command line or a benchmark condition).
DESIGNS: dict[str, PneumaticDesign] = {
    "default": PneumaticDesign(),
    "first_body": FIRST_BODY_DESIGN,
    "loaded_stance": LOADED_STANCE_DESIGN,
    "corner_strings": CORNER_STRINGS_DESIGN,
    "tow_free": TOW_FREE_DESIGN,
    "tow_free_stepping": TOW_FREE_STEPPING_DESIGN,
}


def muscle_table(leg: PneumaticLeg) -> list[tuple[str, dict[int, float]]]:
    """(muscle name, {joint index: tendon coefficient}) in Mn order; +r lengthens with extension (a flexor).

    The two-joint muscles cross the middle and distal joints: the biarticular extensor extends the distal joint
    and flexes the middle one (the gastrocnemius / triceps pattern whose tension estimates the leg load), the
    biarticular flexor the reverse.
    """
    r = leg.moment_arm
    r_mid = r * leg.biarticular_middle_ratio  # the two-joint muscles' arm at the middle joint
    return [
        ("prox_flexor", {0: r}),
        ("prox_extensor", {0: -r}),
        ("mid_flexor", {1: r}),
        ("mid_extensor", {1: -r}),
        ("biarticular_flexor", {1: -r_mid, 2: r}),
        ("biarticular_extensor", {1: r_mid, 2: -r}),
    ]


def _leg_xml(name: str, leg: PneumaticLeg, x: float, y: float, z: float) -> str:
    signs = leg.axis_signs()
    lo = -leg.joint_range
    parts: list[str] = []
    # Nested bodies: each link hangs from its joint along its standing direction.
    px, pz = 0.0, 0.0
    indent = "      "
    limits = leg.extension_limits()
    for i, (joint, length, angle, mass) in enumerate(zip(leg.joints, leg.lengths, leg.angles, leg.masses, strict=True)):
        hi = limits[i]
        pos = f"{x:.4f} {y:.4f} {z:.4f}" if i == 0 else f"{px:.5f} 0 {pz:.5f}"
        ex, ez = length * math.sin(angle), -length * math.cos(angle)
        parts.append(
            f'{indent}<body name="{name}_{joint}_link" pos="{pos}">\n'
            f'{indent}  <joint name="{name}_{joint}" axis="0 {signs[i]} 0" range="{lo:.4f} {hi:.4f}" '
            f'damping="{leg.damping}" armature="0.001" solreflimit="{leg.stop_time_constant} 1"/>\n'
            f'{indent}  <geom class="link" type="capsule" size="0.012" fromto="0 0 0 {ex:.5f} 0 {ez:.5f}" mass="{mass}"/>'
        )
        px, pz = ex, ez
        indent += "  "
    if leg.foot_width > 0:  # a sideways capsule; the touch site encloses it as the sphere's site does the sphere
        half = leg.foot_width / 2
        ends = f'fromto="{px:.5f} {-half:.5f} {pz:.5f} {px:.5f} {half:.5f} {pz:.5f}"'
        foot = f'type="capsule" size="{FOOT_RADIUS}" {ends}'
        site = f'type="capsule" {ends} size="0.024"'
    else:
        foot = f'type="sphere" size="{FOOT_RADIUS}" pos="{px:.5f} 0 {pz:.5f}"'
        site = f'type="sphere" pos="{px:.5f} 0 {pz:.5f}" size="0.024"'
    foot += contact_solref_attributes(leg.foot_contact)
    parts.append(
        f'{indent}<geom name="{name}_foot" class="foot" {foot} mass="{FOOT_MASS}"/>\n'
        f'{indent}<site name="{name}_foot_site" {site} rgba="0 0 0 0"/>'
    )
    for _ in leg.joints:
        indent = indent[:-2]
        parts.append(f"{indent}</body>")
    return "\n".join(parts)


def muscle_rest_lengths(leg: PneumaticLeg, standing_contraction: float = 0.15) -> tuple[float, ...]:
    """Relaxed length of each muscle: its standing length is 15 % contracted (both antagonists can pull)."""
    return tuple(length / (1.0 - standing_contraction) for length in standing_lengths(leg))


def standing_lengths(leg: PneumaticLeg) -> tuple[float, ...]:
    """Muscle length in the standing posture (the tendon's reference; tendon length adds sum(coef q))."""
    single_joint, two_joint = leg.muscle_lengths
    return tuple(single_joint if len(coefs) == 1 else two_joint for _, coefs in muscle_table(leg))


def robot_weight(fore: PneumaticLeg, hind: PneumaticLeg, torso: PneumaticTorso) -> float:
    """The weight of the robot of these legs and torso, N."""
    return 9.81 * (torso.mass + 2 * (sum(fore.masses) + sum(hind.masses)) + 4 * FOOT_MASS)


def standing_torso_height(
    fore: PneumaticLeg = FORE_LEG, hind: PneumaticLeg = HIND_LEG, torso: PneumaticTorso | None = None
) -> float:
    """Height of the torso centre in the standing posture: the taller leg, the 20 mm foot radius, half the torso."""
    return max(fore.height, hind.height) + FOOT_RADIUS + 0.5 * (torso or PneumaticTorso()).size[2]


def robot_xml(
    *,
    fore: PneumaticLeg = FORE_LEG,
    hind: PneumaticLeg = HIND_LEG,
    torso: PneumaticTorso | None = None,
    suspended: bool = False,
    placed: bool = False,
) -> str:
    """The robot MJCF (torso, legs, muscles, foot switches, IMU, suspension strings; no treadmill).

    Args:
        fore: Fore-leg description.
        hind: Hind-leg description.
        torso: Torso and suspension.
        suspended: Hang the robot on the harness instead of its running strings, so that the feet swing clear of the
            belt (the paper's "suspended in the air").
        placed: Hang it on the harness *and* give it its running strings, slack while the harness lifts it: the
            robot that the env sets down on the belt (``placed_at``; :class:`~bioloco_gym.envs.harness.Harness`
            lowers the tendons :data:`HARNESS_TENDONS`).

    Raises:
        ValueError: if both ``suspended`` and ``placed`` are set.
    """
    if suspended and placed:
        raise ValueError("suspended and placed exclude each other: a suspended robot stays in the air")
    torso = torso or PneumaticTorso()
    lx, ly, lz = (0.5 * v for v in torso.size)
    z0 = standing_torso_height(fore, hind, torso)
    legs_xml, tendons, actuators, sensors = [], [], [], []
    for name in LEG_NAMES:
        leg = fore if name[1] == "F" else hind
        x = (lx - 0.04) * (1 if name[1] == "F" else -1)
        y = (ly - 0.03) * (1 if name[0] == "L" else -1)
        legs_xml.append(_leg_xml(name, leg, x, y, -lz))
        for muscle, coefs in muscle_table(leg):
            joints = "".join(
                f'\n      <joint joint="{name}_{leg.joints[j]}" coef="{c}"/>' for j, c in sorted(coefs.items())
            )
            tendons.append(f'    <fixed name="{name}_{muscle}">{joints}\n    </fixed>')
            actuators.append(
                f'    <motor name="{name}_{muscle}" tendon="{name}_{muscle}" gear="1" ctrlrange="-800 0"/>'
            )
        sensors.append(f'    <touch name="{name}_foot_force" site="{name}_foot_site"/>')
    # Strings: from the torso's front and rear top to anchors straight above. Slack length chosen so that the
    # strings alone (no foot on the belt) hold the torso string_sag below its standing height.
    weight = robot_weight(fore, hind, torso)
    ends = [("front", lx - 0.02, 0.0), ("rear", -(lx - 0.02), 0.0)]
    corners = [(f"{e}_{side}", x, y) for e, x, _ in ends for side, y in (("left", ly - 0.02), ("right", -(ly - 0.02)))]
    stiffness = torso.string_stiffness
    if torso.string_ends == "corners":
        # Each end's string split over two points of its top edge, half the stiffness each: the same heave stiffness
        # and carried weight, plus a roll stiffness that grows with the square of their spread.
        ends = [(end, x, torso.string_spread * y) for end, x, y in corners]
        stiffness = 0.5 * torso.string_stiffness
    hang = torso.string_height + torso.string_sag  # anchor-to-torso distance when hanging on the strings
    string_sets = []
    if not suspended:
        string_sets.append(("string", ends, stiffness, hang - weight / (len(ends) * stiffness)))
    if suspended or placed:
        # The harness: HARNESS_LIFT higher, on four stiff corner strings (10x the running strings): with the feet off
        # the belt nothing else would stop the swinging legs from rocking the torso about the line of two centre
        # strings (measured: pitched 40 deg within 2 s on the running strings). It alone carries the robot in the
        # air; the running strings, if any, hang slack until the robot is set down.
        harness_stiffness = 10.0 * torso.string_stiffness
        string_sets.append(
            ("harness", corners, harness_stiffness, hang - weight / (4 * harness_stiffness) - HARNESS_LIFT)
        )
    strings, anchors, torso_sites = [], [], []
    for kind, points, k, slack in string_sets:
        site = "" if kind == "string" else f"{kind}_"  # the running strings' sites keep their first names
        for end, sx, sy in points:
            strings.append(
                f'    <spatial name="{kind}_{end}" stiffness="{k}" springlength="0 {slack:.4f}" width="0.003" '
                f'rgba="0.9 0.9 0.2 1">\n      <site site="{site}anchor_{end}"/>\n'
                f'      <site site="{site}torso_{end}"/>\n    </spatial>'
            )
            anchors.append(
                f'    <site name="{site}anchor_{end}" pos="{sx:.3f} {sy:.3f} '
                f'{z0 + lz + torso.string_height:.4f}" size="0.01"/>'
            )
            torso_sites.append(f'      <site name="{site}torso_{end}" pos="{sx:.3f} {sy:.3f} {lz:.3f}" size="0.01"/>')
    lift = HARNESS_LIFT if suspended or placed else 0.0
    anchor_sites = "\n".join(anchors)
    if torso.anchors_follow:
        # The anchors on a mocap body that the body env moves with the torso's x every sample (the trolley).
        indented = "\n".join("  " + a for a in anchors)
        anchor_sites = f'    <body name="{TROLLEY}" mocap="true" pos="0 0 0">\n{indented}\n    </body>'
    # A passive roll damper on the torso's free joint, after the 24 muscles (the body env's robot actuators): an
    # actuator whose force is bias only, -roll_damping x the roll rate (gear on the joint's local x rotation).
    roll_damper = (
        f'\n    <general name="roll_damper" joint="root" gear="0 0 0 1 0 0" gainprm="0" biastype="affine" '
        f'biasprm="0 0 {-torso.roll_damping}" ctrlrange="0 1"/>'
        if torso.roll_damping > 0
        else ""
    )
    header = mjcf_header("pneumatic_quadruped", "bioloco_gym.envs.pneumatic_model.robot_xml()", foot_friction=1.0)
    return f"""{header}
  <worldbody>
{anchor_sites}
    <body name="torso" pos="0 0 {z0 + 0.003 + (lift - torso.string_sag if lift else 0.0):.4f}">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="{lx} {ly} {lz}" mass="{torso.mass}" contype="2" conaffinity="1"
            rgba="0.3 0.5 0.3 1"/>
      <site name="imu" size="0.01"/>
{chr(10).join(torso_sites)}
      <camera name="track" mode="trackcom" pos="0.3 -1.4 0.5" xyaxes="1 0.2 0 0 0.3 1"/>
{chr(10).join(legs_xml)}
    </body>
  </worldbody>
  <tendon>
{chr(10).join(tendons)}
{chr(10).join(strings)}
  </tendon>
  <actuator>
{chr(10).join(actuators)}{roll_damper}
  </actuator>
  <sensor>
{chr(10).join(sensors)}
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
  </sensor>
</mujoco>
"""
