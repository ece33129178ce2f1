"""The two-output Kimura (Matsuoka) oscillator of the UBot modules and its coupled networks.

"Bio-inspired Locomotion Control for UBot Self-reconfigurable Modular Robot" (seed 003), section III.A, eq. 2, after
Kimura's CPG model (the seed's ref. 29; Matsuoka 1985). Per oscillator i an extensor e and a flexor f neuron:

    T_r du_{e,i}/dt = -u_{e,i} - w_0 y_{f,i} - beta v_{e,i} + u_e + feed_{e,i} + a sum_j W_ij u_{e,j} + drive_i
    T_a dv_{e,i}/dt = -v_{e,i} + y_{e,i},      y_{e,i} = max(0, u_{e,i})       (and the same with e <-> f)
    output_i  = -m_1  y_{e,i} + m_2  y_{f,i}      (joint J00 of the module)
    output'_i = -m'_1 y_{e,i} + m'_2 y_{f,i}      (joint J10)

``drive_i`` is the turning term of section IV.C, +lambda S_turn for the left legs' oscillators and -lambda S_turn
for the right ones (:func:`turn_drive`); it raises one side's amplitude and lowers the other's. The network W couples
the inner states u (not the outputs y), as eq. 2 writes it. Mutual inhibition (w_0 > 0) with self-adaptation
(beta, T_a) makes each oscillator a half-centre with a limit cycle when 1 + T_r / T_a < w_0 < 1 + beta (Matsuoka's
condition); no oscillator needs a sensory input to oscillate.

The UBot module's two joints may not turn to opposite sides of zero at once (eq. 1, alpha_J10 alpha_J00 >= 0), so
the J10 output must either stay at zero (m'_1 = m'_2 = 0) or move with J00 (m_1 / m_2 = m'_1 / m'_2);
:meth:`KimuraParams.__post_init__` holds the output weights to one of the two.

State: (..., N, 2) arrays u and v, columns (extensor, flexor), any leading batch axes (envs), N oscillators.
Integration is explicit Euler at ``dt`` (T_r = 40 ms here against a 1 ms step: the Matsuoka oscillator is not stiff;
../shared/reference/controllers.md section 6), with eq. 2's linear terms folded into one matrix:
:class:`KimuraNetwork` integrates in place on buffers it owns (the controller's form), :func:`kimura_step` is the
same as a pure function, and :func:`euler_reference` is eq. 2 written out term by term, the check of the fused
update.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Legs of the quadruped configuration, the order of every network's rows.
LEGS: tuple[str, ...] = ("LF", "RF", "LH", "RH")
#: +1 for the left legs' oscillators, -1 for the right ones: the sign of the turning input (section IV.C).
TURN_SIDE = np.array([1.0, -1.0, 1.0, -1.0])
#: The trot network of the seed's Fig. 8, four oscillators connected "in a fully symmetrical manner": every leg
#: inhibits the leg beside it and the leg behind or in front of it, and excites its diagonal partner (the strengths,
#: -1 and +1, are scaled by the coupling coefficient a; rows receive, legs LF, RF, LH, RH).
TROT_WEIGHTS = np.array(
    [
        [0.0, -1.0, -1.0, 1.0],
        [-1.0, 0.0, 1.0, -1.0],
        [-1.0, 1.0, 0.0, -1.0],
        [1.0, -1.0, -1.0, 0.0],
    ]
)


@dataclass(frozen=True, kw_only=True)
class KimuraParams:
    """Fixed oscillator parameters (the seed gives none: each a fill-in, model card's controller section).

    Attributes:
        rise_time: T_r, s.
        adaptation_time: T_a, s.
        mutual_inhibition: w_0 (> 0: the flexor's output inhibits the extensor and back).
        adaptation_gain: beta.
        m1: Extensor weight of the J00 output.
        m2: Flexor weight of the J00 output.
        m1_j10: Extensor weight of the J10 output.
        m2_j10: Flexor weight of the J10 output.
        dt: Euler step, s.
    """

    rise_time: float = 0.04
    adaptation_time: float = 0.3
    mutual_inhibition: float = 2.0
    adaptation_gain: float = 3.0
    m1: float = 1.0
    m2: float = 1.0
    m1_j10: float = 0.0
    m2_j10: float = 0.0
    dt: float = 0.001

    def __post_init__(self) -> None:
        if min(self.rise_time, self.adaptation_time, self.dt) <= 0:
            raise ValueError("time constants and dt must be positive")
        if self.dt > 0.25 * self.rise_time:
            raise ValueError("dt must be at most a quarter of rise_time for the Euler step")
        if not 1.0 + self.rise_time / self.adaptation_time < self.mutual_inhibition < 1.0 + self.adaptation_gain:
            raise ValueError("Matsuoka's condition 1 + T_r/T_a < w_0 < 1 + beta must hold for an oscillation")
        j10_still = self.m1_j10 == 0.0 and self.m2_j10 == 0.0
        same_ratio = self.m1 * self.m2_j10 == self.m2 * self.m1_j10
        if not (j10_still or (self.m1_j10 * self.m2_j10 != 0.0 and same_ratio)):
            raise ValueError(
                "eq. 1 of the module: the J10 output must be still (m1_j10 = m2_j10 = 0) or move with J00 "
                "(m1 / m2 = m1_j10 / m2_j10)"
            )


def initial_state(n: int, rng: np.random.Generator | None = None, spread: float = 0.5) -> tuple[np.ndarray, ...]:
    """(u, v) of ``n`` oscillators: all at rest with the extensor ahead, or uniform in [0, spread) with ``rng``."""
    if rng is None:
        u = np.zeros((n, 2))
        u[:, 0] = 0.1
        return u, np.zeros((n, 2))
    return rng.uniform(0.0, spread, (n, 2)), rng.uniform(0.0, spread, (n, 2))


def turn_drive(turn_signal: float, gain: float) -> np.ndarray:
    """The drive of each leg's oscillator for a turn signal S_turn (+1 right, -1 left) with gain lambda (sec. IV.C)."""
    return (gain * turn_signal) * TURN_SIDE


#: 0-d zero: np.maximum converts a Python scalar on every call, an array it takes as it is.
_ZERO = np.zeros(())


def _update_matrix(params: KimuraParams, coupling: float, weights: np.ndarray) -> np.ndarray:
    """The transposed matrix of one Euler step of eq. 2 on w = (u, v, y), each (n x 2) flattened: (6n, 4n).

    u' = (1 - r) u + r a (W x I2) u - r beta v - r w_0 S y + r c and v' = (1 - q) v + q y, with r = dt / T_r,
    q = dt / T_a and S swapping each oscillator's extensor and flexor (c, the constant inputs, is added apart).
    """
    n = weights.shape[0]
    r, q = params.dt / params.rise_time, params.dt / params.adaptation_time
    m = 2 * n
    eye = np.eye(m)
    coupled = np.kron(weights, np.eye(2))
    swap = np.kron(np.eye(n), np.array([[0.0, 1.0], [1.0, 0.0]]))
    step = np.zeros((2 * m, 3 * m))
    step[:m, :m] = (1.0 - r) * eye + (r * coupling) * coupled
    step[:m, m : 2 * m] = -r * params.adaptation_gain * eye
    step[:m, 2 * m :] = -r * params.mutual_inhibition * swap
    step[m:, m : 2 * m] = (1.0 - q) * eye
    step[m:, 2 * m :] = q * eye
    return np.ascontiguousarray(step.T)


class KimuraNetwork:
    """A network of N coupled Kimura oscillators (eq. 2) over any leading batch axes, integrated in place.

    The state lives in one work vector w = (u, v, y) per batch element; :attr:`u` and :attr:`v` are (..., N, 2)
    views of it. The update matrix is rebuilt only when the coupling coefficient changes (a learned policy may change
    it every tick, the presets never), and every buffer is allocated here, so :meth:`advance` allocates nothing but
    the input broadcast (the controller's tick is the env's inner loop).

    Args:
        params: Oscillator parameters.
        weights: (N, N) W, rows receiving.
        batch: Leading batch shape (``()`` for one network).
    """

    def __init__(self, params: KimuraParams, weights: np.ndarray, batch: tuple[int, ...] = ()) -> None:
        self.params = params
        self.weights = np.array(weights, dtype=float)
        if self.weights.ndim != 2 or self.weights.shape[0] != self.weights.shape[1]:
            raise ValueError(f"weights must be a square (N, N) matrix, got shape {self.weights.shape}")
        n = self.weights.shape[0]
        self._m = m = 2 * n
        self._work = np.zeros(batch + (3 * m,))
        self._next = np.empty(batch + (2 * m,))
        self._constant = np.zeros(batch + (2 * m,))
        self._coupling: float | None = None
        self._step_t = np.empty((3 * m, 2 * m))

    # Views are made on access, not stored: a pickled or copied network then keeps one buffer, not copies of it.
    @property
    def u(self) -> np.ndarray:
        """(..., N, 2) view of the inner states (extensor, flexor)."""
        return self._work[..., : self._m].reshape(self._work.shape[:-1] + (-1, 2))

    @property
    def v(self) -> np.ndarray:
        """(..., N, 2) view of the self-inhibition states."""
        return self._work[..., self._m : 2 * self._m].reshape(self._work.shape[:-1] + (-1, 2))

    def set_state(self, u: np.ndarray, v: np.ndarray) -> None:
        """Copy (u, v), each broadcastable to (..., N, 2), into the network."""
        self.u[...] = u
        self.v[...] = v

    def advance(
        self,
        *,
        tonic: float,
        coupling: float,
        feed: np.ndarray | float = 0.0,
        drive: np.ndarray | float = 0.0,
        duration: float,
    ) -> None:
        """Integrate eq. 2 for ``duration`` seconds in place (explicit Euler at ``params.dt``, every neuron at once).

        Args:
            tonic: u_e, the external tonic input.
            coupling: a, the influence coefficient of the other oscillators.
            feed: feed_{e,f,i}, broadcast to (..., N, 2) (sensory feedback; 0 in the paper's walking network).
            drive: a per-oscillator input to both neurons, broadcast to (..., N) (the turning term).
            duration: Seconds to integrate (a whole number of ``params.dt``).
        """
        params = self.params
        steps = int(round(duration / params.dt))
        if steps < 1 or abs(steps * params.dt - duration) > 1e-9:
            raise ValueError(f"duration must be a positive multiple of dt = {params.dt} s, got {duration}")
        if coupling != self._coupling:
            self._step_t[...] = _update_matrix(params, float(coupling), self.weights)
            self._coupling = coupling
        # The constant inputs of the u rows, r (u_e + feed + drive): one value per neuron for the whole duration.
        inputs = self._constant[..., : self._m].reshape(self._constant.shape[:-1] + (-1, 2))
        inputs[...] = tonic
        if not _is_zero(feed):
            inputs += feed
        if not _is_zero(drive):
            inputs += np.asarray(drive, dtype=float)[..., None]
        inputs *= params.dt / params.rise_time
        m, w, z, step_t, constant = self._m, self._work, self._next, self._step_t, self._constant
        u, y, uv = w[..., :m], w[..., 2 * m :], w[..., : 2 * m]
        for _ in range(steps):
            np.maximum(u, _ZERO, out=y)  # y = max(0, u) of the state the step starts from
            np.dot(w, step_t, out=z)  # for these sizes np.dot's call costs less than np.matmul's
            z += constant
            uv[...] = z


def _is_zero(term: np.ndarray | float) -> bool:
    """Whether an input term is the scalar 0 (the default, skipped); an array is added whatever it holds."""
    return not isinstance(term, np.ndarray) and term == 0.0


def kimura_step(
    u: np.ndarray,
    v: np.ndarray,
    params: KimuraParams,
    *,
    tonic: float,
    coupling: float,
    weights: np.ndarray,
    feed: np.ndarray | float = 0.0,
    drive: np.ndarray | float = 0.0,
    duration: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Integrate eq. 2 for ``duration`` seconds; returns the new (u, v) (inputs are not modified).

    The pure form of :class:`KimuraNetwork` (which a controller keeps, to integrate in place): a network is built
    for the call, so repeated calls rebuild its update matrix.

    Args:
        u: (..., N, 2) inner states (extensor, flexor).
        v: (..., N, 2) self-inhibition states.
        params: Oscillator parameters.
        tonic: u_e, the external tonic input.
        coupling: a, the influence coefficient of the other oscillators.
        weights: (N, N) W, rows receiving.
        feed: feed_{e,f,i}, broadcast to (..., N, 2).
        drive: a per-oscillator input to both neurons, broadcast to (..., N).
        duration: Seconds to integrate (a whole number of ``params.dt``).
    """
    network = KimuraNetwork(params, weights, batch=u.shape[:-2])
    network.set_state(u, v)
    network.advance(tonic=tonic, coupling=coupling, feed=feed, drive=drive, duration=duration)
    return network.u.copy(), network.v.copy()


def euler_reference(
    u: np.ndarray,
    v: np.ndarray,
    params: KimuraParams,
    *,
    tonic: float,
    coupling: float,
    weights: np.ndarray,
    drive: np.ndarray | float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """One Euler step of eq. 2 as the paper writes it, term by term (a check; :func:`kimura_step` is the fast form)."""
    y = np.maximum(u, 0.0)
    du = (
        -u
        - params.mutual_inhibition * y[..., ::-1]
        - params.adaptation_gain * v
        + tonic
        + np.asarray(drive, dtype=float)[..., None]
        + coupling * (np.asarray(weights) @ u)
    )
    return u + (params.dt / params.rise_time) * du, v + (params.dt / params.adaptation_time) * (y - v)


def outputs(u: np.ndarray, params: KimuraParams) -> tuple[np.ndarray, np.ndarray]:
    """(output, output') of eq. 2: the J00 and J10 signals of each oscillator, shape (..., N)."""
    y = np.maximum(u, 0.0)
    return (
        -params.m1 * y[..., 0] + params.m2 * y[..., 1],
        -params.m1_j10 * y[..., 0] + params.m2_j10 * y[..., 1],
    )
