"""Liu et al.'s multi-layered CPG for a quadruped: rhythm generation, pattern formation and motoneurons per leg.

Seed 001 (Liu, Xia, Zhang, Chen, J. Bionic Eng. 2018), sections 3.2-3.3 and 4.2, built from the Hopfield neurons of
:mod:`bioloco_gym.neural.hopfield`. Rows: the four legs ``LF, RF, LH, RH`` of one robot (the paper's A, B fore, C, D
hind; the legs are coupled, so a state is one robot's network, vectorised over its 24 neurons). Per leg:

* **RG** (eqs. 11, 13): an extensor E and a flexor F neuron, mutually inhibiting (weight -1). The foot's contact force
  x_c drives E when it exceeds Theta_c and F when it falls below (I_E = (1 + e^{k(Theta_c - x_c)})^-1, I_F the
  mirror), with weight ``contact_gain``. Between legs: E is excited by the E of the leg in its group (A with C, B with
  D: here the diagonal partners, ``partner_weight``) and E and F are inhibited by the same neurons of the other leg of
  the girdle (``neighbour_weight``).
* **PF** (eqs. 12, 14): four neurons, hip extensor, hip flexor, knee extensor, knee flexor. Each is excited by one RG
  neuron and inhibited by the other (the knee flexor is excited by both: it lifts a stance leg and keeps a swing
  leg lifted) and gated by its sensory condition (a soft AND, eq. 2): hip extensor, own and partner foot loaded
  (x_cA x_cC of eq. 14); hip flexor, the other group's feet loaded (x_cB x_cD); knee flexor, the other group loaded
  and the group's hips not yet forward of Theta_h; knee extensor, the group's hips forward of Theta_h. A PF neuron is
  active when u > 1 (eq. 15), i.e. when its RG phase and its sensory condition hold together.
* **MN** (eqs. 15-16): each active PF neuron moves its joint's position target by its Delta s (inactive: s_0 = 0,
  the standing posture), plus the postural reflex Delta theta = k_p phi_pitch on the fore hips and knees and minus
  that on the hind ones (:data:`EQ16_POSTURAL_SIGNS`; :func:`postural_sides` takes other readings of those signs).

The network has no rhythm of its own: without sensory input it comes to rest from any start (with the steep
sigma = 80 of the paper's Figs. 3-4 the uniqueness condition of eq. 6 does not hold, so it may rest in one of several
states, but it never oscillates), and the stepping sequence exists only through the body (touchdowns, loading, joint
angles). Which legs share a group is the paper's wiring (Fig. 9: A with C); the trot comes from that, the timing of
every step from the sensors.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from bioloco_gym.compiled import use_compiled
from bioloco_gym.neural import mlcpg_kernel
from bioloco_gym.neural.hopfield import feedback_input

#: The diagonal partner of each leg (LF-RH, RF-LH) and the other leg of its girdle, in the order LF, RF, LH, RH.
PARTNER = np.array([3, 2, 1, 0])
NEIGHBOUR = np.array([1, 0, 3, 2])
#: State columns: RG extensor, RG flexor, then the PF hip extensor, hip flexor, knee extensor, knee flexor.
RG_E, RG_F, HIP_EXTENSOR, HIP_FLEXOR, KNEE_EXTENSOR, KNEE_FLEXOR = range(6)
#: PF weights from (g(E), g(F)), rows in the PF order above.
_PF_FROM_RG = np.array([[1.0, -1.0], [-1.0, 1.0], [-1.0, 1.0], [1.0, 1.0]])
#: Eq. 16's signs on this model's joints, (fore hip, hind hip, fore knee, hind knee): the fore legs take +k_p phi,
#: the hind ones -k_p phi, on hips whose + swings the foot forward and knees whose + flexes (model card, choice 11).
EQ16_POSTURAL_SIGNS = (1.0, -1.0, 1.0, -1.0)
#: 1 for each fore leg, in the order LF, RF, LH, RH.
_FORE = np.array([1.0, 1.0, 0.0, 0.0])


def postural_sides(signs: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """Per-leg multipliers of k_p phi_pitch (eq. 16) for the hips and the knees, each (4,), from ``signs``.

    Args:
        signs: (fore hip, hind hip, fore knee, hind knee), e.g. :data:`EQ16_POSTURAL_SIGNS`.
    """
    fore_hip, hind_hip, fore_knee, hind_knee = signs
    hip = fore_hip * _FORE + hind_hip * (1.0 - _FORE)
    knee = fore_knee * _FORE + hind_knee * (1.0 - _FORE)
    return hip, knee


@dataclass(frozen=True, kw_only=True)
class MLCPGParams:
    """Fixed parameters of the network (the controller's action sets the rest; every value a fill-in, model card).

    The paper's Table 1 is not public; its Figs. 3-4 use tau = 0.1 s, R = 1, sigma = 80 for a demonstration with a
    2 pi s period. A robot's step needs faster neurons: tau = 10 ms (choice of the ML-CPG section of the model card).

    Attributes:
        tau: Time constant of every neuron, s.
        rg_damping: R of the RG neurons.
        pf_damping: R of the PF neurons (< 1, so that the RG drive alone, 1, leaves u below the active level 1).
        sigma: Gain of g.
        contact_gain: Weight of the contact inputs I_E, I_F on the RG neurons.
        contact_slope: k of the contact inputs, per N.
        hip_slope: k of the hip-angle inputs, per rad.
        dt: Integration step, s (explicit Euler).
    """

    tau: float = 0.01
    rg_damping: float = 1.0
    pf_damping: float = 0.8
    sigma: float = 80.0
    contact_gain: float = 2.0
    contact_slope: float = 1.0
    hip_slope: float = 40.0
    dt: float = 0.001

    def __post_init__(self) -> None:
        if min(self.tau, self.rg_damping, self.pf_damping, self.sigma, self.contact_slope, self.hip_slope) <= 0:
            raise ValueError("tau, dampings, sigma and slopes must be positive")
        if not 0 < self.dt < self.tau:
            raise ValueError(f"dt must lie in (0, tau = {self.tau}), got {self.dt}")


def initial_state(n_legs: int = 4) -> np.ndarray:
    """(legs, 6) membrane potentials at rest (y(t0) = 0)."""
    return np.zeros((n_legs, 6))


def _input_slots() -> np.ndarray:
    """(4, 6, 3) index of each soft AND's signals into :func:`sensory_inputs`' signal vector (see there)."""
    legs = np.arange(len(PARTNER))
    loaded, unloaded, forward, back, unused = legs, 4 + legs, 8 + legs, 12 + legs, 16
    slots = np.full((len(legs), 6, 3), unused)
    slots[:, RG_E, 0] = loaded
    slots[:, RG_F, 0] = unloaded
    slots[:, HIP_EXTENSOR, :2] = np.stack([loaded, loaded[PARTNER]], axis=1)
    other_group = np.stack([loaded[NEIGHBOUR], loaded[PARTNER[NEIGHBOUR]]], axis=1)
    slots[:, HIP_FLEXOR, :2] = other_group
    slots[:, KNEE_EXTENSOR, 0] = forward
    slots[:, KNEE_FLEXOR, :2] = other_group
    slots[:, KNEE_FLEXOR, 2] = back
    slots.setflags(write=False)
    return slots


#: Which signal each of the three slots of each neuron's soft AND reads (eqs. 13-14): own foot loaded (RG-E, hip
#: extensor), unloaded (RG-F), the partner's foot loaded (hip extensor), the other group's feet loaded (hip flexor,
#: knee flexor), the group's hips forward of Theta_h (knee extensor) or not yet (knee flexor), or nothing.
_INPUT_SLOTS = _input_slots()


def sensory_inputs(
    contact: np.ndarray,
    hip: np.ndarray,
    *,
    params: MLCPGParams,
    contact_threshold: float,
    hip_threshold: float,
) -> np.ndarray:
    """(legs, 6) feedback inputs I of eqs. 13-14 from the foot forces (N) and hip angles (rad, + forward)."""
    # One soft AND per neuron over up to three signals, each margin already times its slope, gathered from one
    # vector (loaded, unloaded, forward, back per leg, then +inf for an unused slot, whose term exp(-inf) = 0 drops
    # out of the gate's sum): one gather instead of an assignment per connection, a control tick's inner loop.
    loaded = params.contact_slope * (contact - contact_threshold)
    group_hips = 0.5 * (hip + hip[PARTNER])  # a group lands together: its knees follow its mean hip angle
    forward = params.hip_slope * (group_hips - hip_threshold)
    signals = np.concatenate((loaded, -loaded, forward, -forward, _UNUSED))
    return feedback_input(signals[_INPUT_SLOTS], 1.0)


#: The signal of an unused slot of :data:`_INPUT_SLOTS`.
_UNUSED = np.array([np.inf])


def network_weights(n_legs: int, partner_weight: float, neighbour_weight: float) -> np.ndarray:
    """T of eq. 2 for the whole network: (6 n, 6 n) from neuron j (column) to neuron i (row), state flattened leg-major.

    Within a leg: RG extensor and flexor inhibit each other (-1, eq. 3's T_12 = T_21); each PF neuron takes
    :data:`_PF_FROM_RG` from its leg's RG. Between legs (eq. 11): E takes +``partner_weight`` from its group partner's
    E, and E and F take -``neighbour_weight`` from the same neuron of the other leg of the girdle.
    """
    weights = np.zeros((n_legs, 6, n_legs, 6))
    legs = np.arange(n_legs)
    weights[legs, RG_E, legs, RG_F] = -1.0
    weights[legs, RG_F, legs, RG_E] = -1.0
    weights[legs, 2:, legs, :2] = _PF_FROM_RG
    for rg in (RG_E, RG_F):
        weights[legs, rg, NEIGHBOUR[:n_legs], rg] = -neighbour_weight
    weights[legs, RG_E, PARTNER[:n_legs], RG_E] += partner_weight
    return weights.reshape(6 * n_legs, 6 * n_legs)


def mlcpg_step(
    state: np.ndarray,
    params: MLCPGParams,
    inputs: np.ndarray,
    *,
    partner_weight: float,
    neighbour_weight: float,
    duration: float,
    backend: str = "auto",
) -> np.ndarray:
    """Integrate the RG and PF layers for ``duration`` seconds with the inputs held; returns the new state.

    Eq. 2 for every neuron at once, explicit Euler at ``params.dt``. With g(y) = (1 + tanh(2 sigma y)) / 2, one step
    y + (dt / tau) (-y / R + T g(y) + I) is y (1 - dt / (tau R)) + A tanh(2 sigma y) + b with A = dt T / (2 tau) and
    b = dt (T 1 / 2 + I) / tau, which the loop computes in six array operations (the per-call cost of numpy, not
    arithmetic, is what a step of 24 neurons costs), or, compiled, in one call for the whole duration
    (:mod:`bioloco_gym.neural.mlcpg_kernel`: the same operations, equal to rounding).

    Args:
        state: (legs, 6) potentials (columns :data:`RG_E` ... :data:`KNEE_FLEXOR`); not modified.
        params: Fixed parameters.
        inputs: (legs, 6) feedback inputs (:func:`sensory_inputs`; zeros for a network without feedback).
        partner_weight: Excitation of E by the group partner's E.
        neighbour_weight: Inhibition of E and F by the girdle neighbour's E and F.
        duration: Seconds to integrate (a whole number of ``params.dt``).
        backend: A key of :data:`bioloco_gym.compiled.STEP_BACKENDS`; ``"auto"`` runs the compiled loop where numba
            is installed.
    """
    if state.shape != (len(PARTNER), 6) or inputs.shape != state.shape:
        raise ValueError(f"state and inputs must be (4 legs, 6 neurons), got {state.shape} and {inputs.shape}")
    gain, decay, half_sums, input_scale = _step_constants(len(state), partner_weight, neighbour_weight, params)
    offset = half_sums + input_scale * inputs.ravel()
    slope = 2.0 * params.sigma
    steps = max(1, round(duration / params.dt))
    y = state.ravel().copy()
    squashed = np.empty_like(y)
    if use_compiled(backend, mlcpg_kernel.AVAILABLE):
        mlcpg_kernel.integrate(y, gain, decay, offset, slope, steps, squashed)
        return y.reshape(state.shape)
    coupled = np.empty_like(y)
    for _ in range(steps):
        np.multiply(y, slope, out=squashed)
        np.tanh(squashed, out=squashed)
        np.matmul(gain, squashed, out=coupled)
        y *= decay
        y += coupled
        y += offset
    return y.reshape(state.shape)


@lru_cache(maxsize=64)
def _step_constants(
    n_legs: int, partner_weight: float, neighbour_weight: float, params: MLCPGParams
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A, 1 - dt / (tau R), dt T 1 / (2 tau) and the inputs' scale dt w / tau of :func:`mlcpg_step` (read-only).

    Cached: a controller keeps its weights for many ticks (the preset for a whole run).
    """
    weights = network_weights(n_legs, partner_weight, neighbour_weight)
    rate = params.dt / params.tau
    damping = np.tile(np.r_[np.full(2, params.rg_damping), np.full(4, params.pf_damping)], n_legs)
    input_weight = np.tile(np.r_[np.full(2, params.contact_gain), np.ones(4)], n_legs)
    constants = ((0.5 * rate) * weights, 1.0 - rate / damping, rate * 0.5 * weights.sum(axis=1), rate * input_weight)
    for array in constants:
        array.setflags(write=False)
    return constants


def active_pattern(state: np.ndarray) -> np.ndarray:
    """(legs, 4) which PF neurons are active, u = max(y, 0) > 1 (eq. 15)."""
    return state[:, 2:] > 1.0


def motor_targets(
    state: np.ndarray,
    *,
    hip_extensor: float,
    hip_flexor: float,
    knee_extensor: float,
    knee_flexor: float,
    hip_offset: np.ndarray,
    knee_offset: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Hip and knee position targets (rad, 0 = standing) of eqs. 15-16, each (legs,).

    Args:
        state: (legs, 6) potentials.
        hip_extensor: Delta s of the hip extensor motoneuron (rad, + forward), applied while its PF neuron is active.
        hip_flexor: Delta s of the hip flexor motoneuron (rad).
        knee_extensor: Delta s of the knee extensor motoneuron (rad, + flexion).
        knee_flexor: Delta s of the knee flexor motoneuron (rad).
        hip_offset: (legs,) Delta theta of eq. 16 on the hips (zeros without the reflex).
        knee_offset: (legs,) Delta theta of eq. 16 on the knees.
    """
    active = active_pattern(state)
    hip = hip_extensor * active[:, 0] + hip_flexor * active[:, 1] + hip_offset
    knee = knee_extensor * active[:, 2] + knee_flexor * active[:, 3] + knee_offset
    return hip, knee
