"""UBot's motor neurons and sensory neurons: joint targets from a CPG signal, and the three reflexes (seed 003).

Section III.B (eqs. 3-5) turns each leg's CPG output y into the J00 targets of its hip, knee and ankle modules:

    y_h = a_h y + offset_h + w_h S_h                                    (eq. 4, hip)
    y_k = y a_k phi_1(y, dy/dt) + w_k S_k + offset_k                    (eq. 4, knee)
    y_a = -(y_h + y_k) + w_a S_a + offset_a                             (eq. 5, ankle: the foot parallel to the ground)
    phi_1 = -1 if dy/dt >= 0 and y >= 0;  0 if dy/dt < 0;  1 if dy/dt >= 0 and y < 0     (eq. 3)

so the knee flexes only while y rises (the swing: the hip swings forward at the same time) and is still in stance.
Section IV adds sensory neurons: the flexor reflex (IV.A: a touch at the front of the ankle module lifts the leg by
Delta h over Delta t through a cubic, and lets it down the same way after T without a touch; here it acts in swing),
the pose-sensing
neuron (IV.B: S_slope = K alpha shifts the hip and knee offsets by K_h S_slope and -K_k S_slope, Table I), and the
obstacle-avoidance neuron (IV.C: three infrared sensors T, B, C give the turn signal S_turn).

Conventions (:mod:`bioloco_gym.envs.ubot_model`): one joint frame for every leg, J00 positive swings what hangs below
forward. The seed's offsets are mirror images fore and hind (hip +-0.262, knee -+1.047 rad: the fore knees point
forward, the hind knees back), so the hip term has one sign on every leg (each leg swings forward while its y
rises) and the knee term takes the sign of the leg's knee offset: phi_1 always flexes the knee further, "bent inward
to increase the height from the ground" (model card, controller choice 2). Rows: legs ``LF, RF, LH, RH``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Table I's equilibrium offsets (rad) of the walking gait, legs LF, RF, LH, RH.
HIP_OFFSET = np.array([0.262, 0.262, -0.262, -0.262])
KNEE_OFFSET = np.array([-1.047, -1.047, 1.047, 1.047])
#: The direction in which each knee flexes (the sign of its offset).
KNEE_FLEXION = np.sign(KNEE_OFFSET)
#: w_h / w_k of the flexor reflex, by lift rule (section IV.A: its output goes to "the motor neurons of the hip and
#: knee joints, so that the leg can be rapidly bent and lifted"; the weights are not given; model card, controller
#: choice 3). ``"straight"`` (the default): the hip turns the other way by half the knee's extra flexion. The hip-knee
#: and knee-ankle links are equally long (one module edge), so the hip-to-ankle line bisects the knee's angle and keeps
#: its direction: the ankle rises straight towards the hip, fore and hind alike (a test checks it on the model).
#: ``"forward"`` (the twenty-first session's rule): the fore hips swing forward by 1.5 times the knee's extra
#: flexion, carrying the foot over the edge, and the hind hips not at all, since a hind knee's flexion already moves
#: its foot forward; with the whole network the hind feet then meet the step's face and the robot rears over in 6 of
#: 24 seeds (model card).
FLEXOR_HIP_WEIGHTS: dict[str, np.ndarray] = {
    "straight": -0.5 * KNEE_FLEXION,
    "forward": np.array([1.5, 1.5, 0.0, 0.0]),
}


def knee_gate(y: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """phi_1 of eq. 3 for each leg from its CPG output ``y`` and that output's change ``dy`` over the last tick."""
    return np.where(dy < 0.0, 0.0, np.where(y >= 0.0, -1.0, 1.0))


def joint_targets(
    y: np.ndarray,
    dy: np.ndarray,
    *,
    hip_gain: float,
    knee_gain: float,
    slope_signal: float = 0.0,
    slope_hip_gain: float = 0.0,
    slope_knee_gain: float = 0.0,
    knee_reflex: np.ndarray | float = 0.0,
    hip_reflex: np.ndarray | float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(hip, knee, ankle) J00 targets (rad) of each leg by eqs. 3-5 and Table I.

    Args:
        y: (4,) CPG outputs (eq. 2's output_i).
        dy: (4,) their change over the last tick (the sign of dy/dt).
        hip_gain: a_h.
        knee_gain: a_k (> 0 flexes the knee: the sign per leg is :data:`KNEE_FLEXION`).
        slope_signal: S_slope = K alpha of the pose-sensing neuron (rad; alpha > 0 nose up).
        slope_hip_gain: K_h of Table I.
        slope_knee_gain: K_k of Table I.
        knee_reflex: w_k S_k, the flexor reflex's knee output (rad of extra flexion, >= 0).
        hip_reflex: w_h S_h, the flexor reflex's hip output (rad forward).

    The reflex terms act in swing only (phi_1 != 0): the seed's flexor reflex changes "the swing amplitude of the knee
    joint" (model card, controller choice 3).
    """
    phi = knee_gate(y, dy)
    swing = np.abs(phi)  # 1 while y rises (the swing), 0 in stance
    hip = hip_gain * y + HIP_OFFSET + slope_hip_gain * slope_signal + hip_reflex * swing
    flex = -knee_gain * y * phi + knee_reflex * swing  # eq. 3 makes y phi_1 <= 0: -y phi_1 is the lift
    knee = KNEE_OFFSET + KNEE_FLEXION * flex - slope_knee_gain * slope_signal
    ankle = -(hip + knee)
    return hip, knee, ankle


@dataclass(frozen=True, kw_only=True)
class FlexorReflexParams:
    """The flexor reflex unit of section IV.A (values not given in the seed: fill-ins, model card).

    Attributes:
        rise_time: Delta t, the cubic's duration up and down, s.
        hold_time: T, how long after the last touch the leg stays lifted, s.
    """

    rise_time: float = 0.15
    hold_time: float = 0.6

    def __post_init__(self) -> None:
        if self.rise_time <= 0 or self.hold_time < 0:
            raise ValueError("rise_time must be positive and hold_time >= 0")


@dataclass(frozen=True)
class FlexorReflexState:
    """Per leg: the level the cubic starts from and goes to, when it started, and the last touch's time (s)."""

    start_level: np.ndarray
    end_level: np.ndarray
    ramp_start: np.ndarray
    last_touch: np.ndarray


def flexor_reflex_rest(n: int = 4) -> FlexorReflexState:
    """Every unit at 0, never touched."""
    return FlexorReflexState(np.zeros(n), np.zeros(n), np.full(n, -np.inf), np.full(n, -np.inf))


def _cubic(state: FlexorReflexState, time: float, rise_time: float) -> np.ndarray:
    s = np.clip((time - state.ramp_start) / rise_time, 0.0, 1.0)
    return state.start_level + (state.end_level - state.start_level) * (s * s * (3.0 - 2.0 * s))


def flexor_reflex_step(
    state: FlexorReflexState, touched: np.ndarray, time: float, lift: float, params: FlexorReflexParams
) -> tuple[FlexorReflexState, np.ndarray]:
    """Advance the flexor reflex units to ``time`` (s) given which front switches read a touch; returns the outputs.

    A touch on a unit that is down or going down starts a cubic from its present level up to ``lift`` (Delta h) over
    ``params.rise_time``; a unit that is up and has had no touch for ``params.hold_time`` starts a cubic down to 0.
    The output (rad) is the knee's extra flexion w_k S_k.
    """
    touched = np.asarray(touched, dtype=bool)
    if not touched.any() and not state.end_level.any() and (time - state.ramp_start >= params.rise_time).all():
        return state, np.zeros_like(state.end_level)  # every unit down and still: the walking gait's usual tick
    level = _cubic(state, time, params.rise_time)
    last_touch = np.where(touched, time, state.last_touch)
    going_up = state.end_level > 0.0
    start_up = touched & ~going_up
    start_down = going_up & ~touched & (time - last_touch >= params.hold_time)
    starting = start_up | start_down
    new = FlexorReflexState(
        start_level=np.where(starting, level, state.start_level),
        end_level=np.where(start_up, lift, np.where(start_down, 0.0, state.end_level)),
        ramp_start=np.where(starting, time, state.ramp_start),
        last_touch=last_touch,
    )
    return new, _cubic(new, time, params.rise_time)


def turn_signal(left: bool, ahead: bool, right: bool) -> float:
    """S_turn of the obstacle-avoidance neuron (section IV.C) from the infrared sensors T (left), B, C (right).

    The seed's rules: B alone, or B and C (an obstacle ahead or to the right front), turn left (-1, its default); T and
    B, turn right (+1). It gives none for a side sensor alone; here T alone turns right and C alone left, away from the
    obstacle, as its rules do when B sees it too (without them the robot walks into the end of a wall it has turned
    towards: model card, controller choice 4). T and C without B (a gap ahead): no turn. All three blocked is the
    seed's trigger for deformation (not modelled: :func:`completely_blocked`); the robot turns left as for B alone.
    """
    if left and not right:
        return 1.0
    if right and not left:
        return -1.0
    return -1.0 if ahead else 0.0


def completely_blocked(left: bool, ahead: bool, right: bool) -> bool:
    """All three infrared sensors blocked: the seed's trigger for deforming into the H configurations (IV.D)."""
    return left and ahead and right
