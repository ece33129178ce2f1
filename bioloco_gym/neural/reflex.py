"""RunBot-type reflexive neural network for a planar biped (DACBOT, seed 002, section 2.2.2 and Fig. 4).

Geng, Porr, Wörgötter and Manoonpong's network as written in the lab's RunBot II / DACBOT code
(controllers.md 3.3). Per joint (L_hip, L_knee, R_hip, R_knee) an extensor and a flexor sensor neuron (ES, FS:
joint stretch receptors), an extensor and a flexor interneuron (EI, FI) and an extensor and a flexor motor
neuron (EM, FM); per leg a ground-contact neuron (G, latched stance/swing) and an anterior-extreme-angle
stretch receptor (A) at the hip.

    y(t+1) = T y(t) + (1 - T) sum_i w_i r_i,   r = 1 / (1 + exp(-alpha_N (y - theta_N)))     (paper eq. 2)
    U = G (zeta_E r_EM + zeta_F r_FM) = G (r_EM - r_FM)                                    (paper eq. 3)

with T = exp(-1) per tick (tau = 1 tick), alpha_N = 1, theta_N = 5. Angles are in the paper's degrees: hip 90 =
vertical and larger = forward; knee 180 = straight. U > 0 drives a hip forward and a knee into extension.

The knees are driven by their motor neurons like the hips (the network of the paper's Fig. 4, the default), or,
with ``ReflexParams(knee_control="state_machine")``, by the three rules of the lab's DACBOT code
(:func:`knee_state_machine`), which computes the knee neurons but does not use them.

Name mapping: ``extensor_gain`` = G of eq. 3 for the hips (the knees use ``knee_gain``); ``aea_threshold`` =
Theta_A. Batch axis: none (one robot); the joint axis is vectorised, and the two legs' ground-contact and AEA
logic runs in scalar arithmetic (two values each, cheaper than array calls).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from bioloco_gym.validation import require_choice

#: How the knees are driven: ``"neurons"``, by their motor neurons like the hips (RunBot II's network); or
#: ``"state_machine"``, by the three rules of the lab's DACBOT code (controllers.md 3.3, "DACBOT variant").
KNEE_CONTROLS = ("neurons", "state_machine")

#: When the swing leg takes over stance: ``"knee_straight"``, once its foot touches down past its AEA with the knee
#: extended past ``stance_knee`` (the lab's RunBot II / DACBOT code, controllers.md 3.3); or ``"touchdown"``, as soon
#: as its foot touches down past its AEA, with no condition on the knee (the seed's text, section 2.2.2: "this swing
#: leg makes contact with the ground and exchanges its role with the current stance leg").
ROLE_SWITCHES = ("knee_straight", "touchdown")

#: Joint order of every per-joint array.
JOINTS: tuple[str, ...] = ("L_hip", "L_knee", "R_hip", "R_knee")
_HIP = np.array([True, False, True, False])


@dataclass(frozen=True, kw_only=True)
class ReflexParams:
    """Parameters of the reflex network (degrees, per tick).

    Attributes:
        hip_range: (theta_min, theta_max) of the hip stretch receptors (DACBOT gait profile 75, 95).
        knee_range: (theta_min, theta_max) of the knee stretch receptors (115, 175).
        aea_threshold: Theta_A, the hip's anterior extreme angle (DACBOT: theta_max of the hip).
        aea_slope: alpha_A of the AEA receptor (DACBOT: 100, a near step).
        aea_latch: A swing leg's AEA latches once its receptor exceeds this (DACBOT: 0.25).
        sensor_slope: alpha_S of the joint stretch receptors (4 per degree).
        stance_knee: Knee angle above which a touching foot may take over stance (170 deg; ``"knee_straight"`` only).
        hip_gain: G for the hip motors (2.2).
        knee_gain: G for the knee motors (1.8).
        threshold: theta_N of interneurons and motor neurons (5).
        retention: T, the per-tick retention of the neuron state (exp(-1)).
        knee_control: A key of :data:`KNEE_CONTROLS`.
        role_switch: A key of :data:`ROLE_SWITCHES`.
    """

    hip_range: tuple[float, float] = (75.0, 95.0)
    knee_range: tuple[float, float] = (115.0, 175.0)
    aea_threshold: float = 95.0
    aea_slope: float = 100.0
    aea_latch: float = 0.25
    sensor_slope: float = 4.0
    stance_knee: float = 170.0
    hip_gain: float = 2.2
    knee_gain: float = 1.8
    threshold: float = 5.0
    retention: float = float(np.exp(-1.0))
    knee_control: str = "neurons"
    role_switch: str = "knee_straight"

    def __post_init__(self) -> None:
        require_choice("knee_control", self.knee_control, KNEE_CONTROLS)
        require_choice("role_switch", self.role_switch, ROLE_SWITCHES)
        for name in ("hip_range", "knee_range"):
            lo, hi = getattr(self, name)
            if not lo < hi:
                raise ValueError(f"{name} must be (min, max) with min < max")
        if not 0.0 <= self.retention < 1.0:
            raise ValueError("retention must lie in [0, 1)")

    # Cached: constant per parameter set, and the per-tick step would otherwise rebuild them every tick.
    @cached_property
    def joint_min(self) -> np.ndarray:
        """(4,) theta_min of every joint's stretch receptors, in :data:`JOINTS` order."""
        return np.where(_HIP, self.hip_range[0], self.knee_range[0])

    @cached_property
    def joint_max(self) -> np.ndarray:
        """(4,) theta_max of every joint's stretch receptors, in :data:`JOINTS` order."""
        return np.where(_HIP, self.hip_range[1], self.knee_range[1])

    @cached_property
    def switch_knee(self) -> float:
        """The knee angle a landing leg must exceed to take over stance (-inf for ``"touchdown"``: no condition)."""
        return self.stance_knee if self.role_switch == "knee_straight" else -np.inf


@dataclass(frozen=True)
class ReflexState:
    """State of the network between ticks.

    Attributes:
        neurons: (4 joints, 4) potentials y of EI, FI, EM, FM.
        stance: (2,) ground-contact neurons G_L, G_R (1 = that leg is the stance leg).
        aea: (2,) AEA receptor outputs (latched while the leg swings).
        last_hip: (2,) hip angles of the previous tick (for "moving forward").
        knee_command: (2,) the knee state machine's command, +1 extend, -1 flex, 0 none yet (L, R).
    """

    neurons: np.ndarray
    stance: np.ndarray
    aea: np.ndarray
    last_hip: np.ndarray
    knee_command: np.ndarray = field(default_factory=lambda: np.zeros(2))


def reflex_initial_state(hip_angles: np.ndarray) -> ReflexState:
    """Left leg in stance, right leg swinging (the code's initial G_L = 1, G_R = 0)."""
    return ReflexState(np.zeros((4, 4)), np.array([1.0, 0.0]), np.zeros(2), np.asarray(hip_angles, float).copy())


def _sigmoid(x: np.ndarray) -> np.ndarray:
    # np.minimum(np.maximum()) is np.clip without its Python-level dispatch (arrays of 2-8 values here).
    return 1.0 / (1.0 + np.exp(-np.minimum(np.maximum(x, -50.0), 50.0)))


def reflex_step(
    state: ReflexState,
    params: ReflexParams,
    angles: np.ndarray,
    contact: np.ndarray,
    *,
    hip_gain: float | None = None,
    aea_threshold: float | None = None,
) -> tuple[ReflexState, np.ndarray]:
    """One tick of the reflex network.

    Args:
        state: State at tick t.
        params: Parameters.
        angles: (4,) preprocessed joint angles (deg) in :data:`JOINTS` order.
        contact: (2,) preprocessed foot contact signals in [0, 1] (L, R).
        hip_gain: Optional override of G for the hips (the knee gain scales with it).
        aea_threshold: Optional override of Theta_A.

    Returns:
        The new state and the (4,) motor voltages U.
    """
    g_hip = params.hip_gain if hip_gain is None else hip_gain
    theta_a = params.aea_threshold if aea_threshold is None else aea_threshold

    # Stretch receptors of every joint: ES is silent beyond the joint's maximum, FS below its minimum.
    stretch = np.empty(8)
    np.subtract(params.joint_max, angles, out=stretch[:4])
    np.subtract(angles, params.joint_min, out=stretch[4:])
    receptors = _sigmoid(params.sensor_slope * stretch)
    es, fs = receptors[:4], receptors[4:]

    # The two legs' AEA receptors and ground-contact neurons, in scalar arithmetic (two values each).
    hip = angles[0::2]
    raw_aea = _sigmoid(params.aea_slope * (hip - theta_a)).tolist()
    hips, knees = hip.tolist(), angles[1::2].tolist()
    stance, last_hip, last_aea = state.stance.tolist(), state.last_hip.tolist(), state.aea.tolist()
    swinging = [g < 0.5 for g in stance]
    aea = []
    for leg in (0, 1):
        # A swing leg's receptor latches once it fires (or once the hip passes Theta_A moving forward).
        forward = hips[leg] > last_hip[leg]
        latched = swinging[leg] and (
            last_aea[leg] > params.aea_latch or raw_aea[leg] > params.aea_latch or (hips[leg] > theta_a and forward)
        )
        aea.append(1.0 if latched else raw_aea[leg])
    # Ground contact: the swing leg takes over stance when it has reached its AEA and its foot touches the ground,
    # with its knee extended (``role_switch="knee_straight"``) or however it is bent (``"touchdown"``).
    switch_knee = params.switch_knee
    for leg in (0, 1):
        if swinging[leg] and aea[leg] > 0.5 and knees[leg] > switch_knee and contact[leg] > 0.5:
            stance = [1.0, 0.0] if leg == 0 else [0.0, 1.0]
    aea = [raw_aea[leg] if stance[leg] > 0.5 else aea[leg] for leg in (0, 1)]
    gl, gr = stance
    a_l, a_r = aea

    # Interneuron inputs (EI, FI) per joint: the stance leg's hip flexes (backwards) and its knee extends; the
    # swing leg's hip extends (forwards) and its knee flexes until the AEA receptor extends it (controllers.md 3.3).
    inputs = np.array(
        [
            [10.0 * gr, 10.0 * gl],
            [10.0 * gl + 10.0 * a_l, 10.0 * gr - 20.0 * a_l],
            [10.0 * gl, 10.0 * gr],
            [10.0 * gr + 10.0 * a_r, 10.0 * gl - 20.0 * a_r],
        ]
    )

    T = params.retention
    y = state.neurons
    neurons = np.empty((4, 4))
    inter, motor = neurons[:, :2], neurons[:, 2:]
    np.add(T * y[:, :2], (1.0 - T) * inputs, out=inter)
    r_inter = _sigmoid(inter - params.threshold)
    r_ei, r_fi = r_inter[:, 0], r_inter[:, 1]
    motor_in = np.empty((4, 2))
    motor_in[:, 0] = 10.0 * es + 0.1 * r_ei - 10.0 * r_fi
    motor_in[:, 1] = 10.0 * fs + 0.1 * r_fi - 10.0 * r_ei
    np.add(T * y[:, 2:], (1.0 - T) * motor_in, out=motor)
    r_motor = _sigmoid(motor - params.threshold)

    knee_gain = params.knee_gain * g_hip / params.hip_gain
    voltage = np.array([g_hip, knee_gain, g_hip, knee_gain]) * (r_motor[:, 0] - r_motor[:, 1])
    knee_command = state.knee_command
    if params.knee_control == "state_machine":
        knee_command = knee_state_machine(knee_command.tolist(), hips, last_hip, theta_a, stance)
        voltage[1::2] = knee_gain * knee_command
    new_state = ReflexState(neurons, np.array(stance), np.array(aea), hip.copy(), knee_command)
    return new_state, voltage


def knee_state_machine(
    command: list[float], hips: list[float], last_hip: list[float], theta_a: float, stance: list[float]
) -> np.ndarray:
    """The lab's DACBOT knee state machine (controllers.md 3.3), applied in its order, later rules winning.

    Per leg: the knee extends while its hip is beyond Theta_A; it extends ("holding power") while its hip moves
    backward; it flexes while its hip moves forward below Theta_A and the other leg is the stance leg. Otherwise
    it keeps its last command. Hip angles are the preprocessed ones of this and the previous tick.
    """
    for leg in (0, 1):
        if hips[leg] > theta_a:
            command[leg] = 1.0
        if hips[leg] < last_hip[leg]:
            command[leg] = 1.0
        if hips[leg] > last_hip[leg] and hips[leg] < theta_a and stance[1 - leg] > 0.5:
            command[leg] = -1.0
    return np.array(command)
