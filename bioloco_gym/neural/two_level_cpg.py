"""Two-level CPG (rhythm generation + pattern formation + motoneurons) of the Fukuoka lab's pneumatic quadruped.

Seed 000 (Appl. Sci. 2022, 12, 4146), Appendix A, eqs. A1-A5, after Markin et al. 2010; kinetics and values from
controllers.md 1.1-1.4. Activity-based populations:

    C dV/dt = -I_NaP - I_K - I_L - I_SynE - I_SynI               (A1, type-1: RG, PF, Mn)
    C dV/dt =               -I_L - I_SynE - I_SynI               (A2, type-2: interneurons)
    I_SynE = g_SynE (V - E_SynE) (sum_j a_ji f(V_j) + c_i d)
    I_SynI = g_SynI (V - E_SynI) (sum_j b_ji f(V_j) + w_i feedback + inter-leg terms)   (A3)
    f(V) = 1 / (1 + exp(-(V - V_1/2) / k)) if V >= V_th else 0                          (A4)

Integrated by exponential Euler at 1 ms: with the gating frozen over a step V relaxes exponentially towards its
conductance-weighted reversal potential, which is stable at any step although the fastest membrane time
constant is below 1 ms (the reference code's RK2 at 2 ms needs V clipped to stay bounded). h_NaP likewise.
The period shifts by about 2 % against a 0.25 ms step (modelling notes).
:class:`TwoLevelNetwork` integrates in place on buffers it owns (the controller's form); :func:`two_level_step` is
the same step as a pure function. With numba installed (the ``fast`` extra) the network steps through
:mod:`bioloco_gym.neural.two_level_kernel`, the same operations compiled into one call (bit for bit the same numbers
where NumPy's exp is the C library's; to rounding elsewhere).

Network per leg (names in :data:`NEURONS`): the Markin half-centre RG-F / RG-E with In-F / In-E; four PF
neurons; six motoneurons, driven by the PF neurons through a motor map (:data:`MOTOR_MAPS`: the reference notes'
fill-in, or the same with the seed's touch-down synergy). Weights not in the public record are **fill-ins**
(:data:`FILL_IN`, chosen as controllers.md 1.4 suggests and tuned on the burst order, see the tests). Batch axis:
legs (and envs), leading.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np

from bioloco_gym.compiled import STEP_BACKENDS, use_compiled
from bioloco_gym.neural import two_level_kernel
from bioloco_gym.validation import require_choice

#: Neurons of one leg, in array order. Type-1 (NaP + K + leak) first, type-2 (leak only) after.
NEURONS: tuple[str, ...] = (
    "RG_F", "RG_E", "PF_Sw", "PF_St", "PF_Lo", "PF_Td", "Mn1", "Mn2", "Mn3", "Mn4", "Mn5", "Mn6",
    "In_F", "In_E", "In_Td", "In_Lo",
)  # fmt: skip
N_TYPE1 = 12
IDX = {name: i for i, name in enumerate(NEURONS)}

#: Excitatory (pre, post, a) of one leg but the PF -> motoneuron map (:data:`MOTOR_MAPS`). Markin 2010 values where
#: they exist (controllers.md 1.3).
EXCITATORY: tuple[tuple[str, str, float], ...] = (
    ("RG_F", "In_F", 0.41),  # Markin: RG -> its interneuron
    ("RG_E", "In_E", 0.41),
    ("RG_F", "PF_Sw", 0.7),  # Markin RG -> PF
    ("RG_E", "PF_St", 0.7),
    ("RG_E", "PF_Td", 0.3),  # fill-in: touch-down = a phasic burst at the start of the extensor phase
    ("RG_F", "PF_Lo", 0.3),  # fill-in: lift-off = a phasic burst at the start of the flexor phase
    ("PF_Td", "In_Td", 0.41),  # fill-in: relays that hold stance/swing back while a transition bursts
    ("PF_Lo", "In_Lo", 0.41),
)
#: PF -> motoneuron weights (pre, post, a): the fill-in map of controllers.md 1.4 (cat-like; the default).
FILL_IN_MOTOR_MAP: tuple[tuple[str, str, float], ...] = (
    ("PF_Sw", "Mn1", 1.95),
    ("PF_St", "Mn2", 1.3),
    ("PF_Lo", "Mn3", 1.0),
    ("PF_Sw", "Mn3", 1.0),
    ("PF_Td", "Mn4", 1.0),
    ("PF_St", "Mn4", 1.0),
    ("PF_Sw", "Mn5", 1.5),
    ("PF_St", "Mn6", 1.3),
    ("PF_Lo", "Mn6", 1.3),  # push-off: the lift-off burst pressurises the two-joint extensor
)
#: The fill-in map with the seed's touch-down synergy (section 3.2, Fig. 10: when PF_td bursts, "Mn_1 for the
#: scapula flexor, M_4 for the shoulder extensor, and M_6 for the two-joint muscle" burst strongly): PF_td also
#: drives Mn1 (1.0) and Mn6 (1.3, in place of the push-off PF_lo -> Mn6, so that the two-joint extensor, whose tension
#: is the leg-load estimate, is pressurised from touch-down through stance). Weights fill-ins, as above.
PAPER_TOUCHDOWN_MOTOR_MAP: tuple[tuple[str, str, float], ...] = (
    *(edge for edge in FILL_IN_MOTOR_MAP if edge[:2] != ("PF_Lo", "Mn6")),
    ("PF_Td", "Mn1", 1.0),
    ("PF_Td", "Mn6", 1.3),
)
#: The motor maps a :class:`TwoLevelParams` can name.
MOTOR_MAPS: dict[str, tuple[tuple[str, str, float], ...]] = {
    "fill_in": FILL_IN_MOTOR_MAP,
    "paper_touchdown": PAPER_TOUCHDOWN_MOTOR_MAP,
}
#: Inhibitory (pre, post, b) of one leg.
INHIBITORY: tuple[tuple[str, str, float], ...] = (
    ("In_E", "RG_F", 2.2),  # Markin half-centre
    ("In_F", "RG_E", 2.2),
    ("In_E", "PF_Sw", 6.6),  # Markin
    ("In_F", "PF_St", 6.6),
    ("In_Td", "PF_St", 3.0),  # fill-in: the PF neurons inhibit each other (seed, section 2.3.1)
    ("In_Lo", "PF_Sw", 3.0),
    ("In_E", "PF_Lo", 6.6),  # fill-in: no lift-off during the extensor phase, no touch-down during flexion
    ("In_F", "PF_Td", 6.6),
)
#: Tonic drive gains c_i (Markin: 0.08 to RG, 0.4 to PF); motoneurons get none.
DRIVE: dict[str, float] = {"RG_F": 0.08, "RG_E": 0.08, "PF_Sw": 0.4, "PF_St": 0.4}
#: tau_h,max (ms) of the transition neurons: fast NaP inactivation makes them burst phasically (fill-in).
TRANSITION_TAU_H = 40.0
#: g_NaP (nS) of the transition neurons (fill-in; the PF value is 0.5): a strong, fast-inactivating NaP
#: current turns the RG phase switch into a 15-30 ms burst instead of a plateau.
TRANSITION_G_NAP = 3.5
#: How :class:`TwoLevelNetwork` steps: ``"auto"`` (numba's compiled step where numba is installed, else NumPy's),
#: ``"numpy"``, ``"numba"`` (:mod:`bioloco_gym.neural.two_level_kernel`; the same numbers, see there).
BACKENDS = STEP_BACKENDS
#: Which values above are not in the public record.
FILL_IN = ("PF_Lo/PF_Td wiring, drive and tau_h", "In_Td/In_Lo", "motoneuron map weights")


@dataclass(frozen=True, kw_only=True)
class NeuronParams:
    """Membrane parameters (controllers.md 1.2; pF, nS, mV, ms).

    Attributes:
        c: Capacitance.
        g_nap: g_NaP of RG, PF, Mn.
        g_k: g_K of type-1 neurons.
        g_leak: g_L.
        g_syn_e: g_SynE.
        g_syn_i: g_SynI.
        e_na: E_Na.
        e_k: E_K.
        e_leak: E_L of type-1 neurons.
        e_leak_inter: E_L of interneurons.
        e_syn_e: E_SynE.
        e_syn_i: E_SynI.
        tau_h_rg: tau_h,max of RG (Fukuoka code: 300 ms).
        tau_h_other: tau_h,max of PF and Mn (600 ms).
        v_half: V_1/2 of f(V) (RG, PF, interneurons).
        k: k of f(V).
        v_half_mn: V_1/2 of the motoneurons (Fukuoka code).
        k_mn: k of the motoneurons.
        v_th: V_th.
    """

    c: float = 20.0
    g_nap: tuple[float, float, float] = (3.5, 0.5, 0.3)
    g_k: float = 4.5
    g_leak: float = 1.6
    g_syn_e: float = 10.0
    g_syn_i: float = 10.0
    e_na: float = 55.0
    e_k: float = -80.0
    e_leak: float = -64.0
    e_leak_inter: float = -60.0
    e_syn_e: float = -10.0
    e_syn_i: float = -70.0
    tau_h_rg: float = 300.0
    tau_h_other: float = 600.0
    v_half: float = -30.0
    k: float = 8.0
    v_half_mn: float = -40.0
    k_mn: float = 2.0
    v_th: float = -50.0


@dataclass(frozen=True, kw_only=True)
class TwoLevelParams:
    """Parameters of a batch of two-level CPGs.

    Attributes:
        drive: Tonic descending drive d.
        feedback_gain: w, leg-load feedback onto RG-F (A3, A5).
        dt_ms: Integration step.
        neuron: Membrane parameters.
        motor_map: PF -> motoneuron weights, a key of :data:`MOTOR_MAPS` (``"fill_in"``, ``"paper_touchdown"``).
    """

    drive: float = 1.4
    feedback_gain: float = 0.0
    dt_ms: float = 1.0
    neuron: NeuronParams = field(default_factory=NeuronParams)
    motor_map: str = "fill_in"

    def __post_init__(self) -> None:
        if self.drive < 0 or self.feedback_gain < 0 or self.dt_ms <= 0:
            raise ValueError("drive and feedback_gain must be >= 0 and dt_ms > 0")
        require_choice("motor_map", self.motor_map, MOTOR_MAPS)


def _matrix(edges: tuple[tuple[str, str, float], ...]) -> np.ndarray:
    m = np.zeros((len(NEURONS), len(NEURONS)))
    for pre, post, w in edges:
        m[IDX[pre], IDX[post]] = w
    return m


#: Excitatory matrix per motor map: the network's own synapses plus that map's.
_A_BY_MAP = {name: _matrix(EXCITATORY + edges) for name, edges in MOTOR_MAPS.items()}
_B = _matrix(INHIBITORY)
_C = np.array([DRIVE.get(n, 0.0) for n in NEURONS])
_TYPE1 = np.arange(len(NEURONS)) < N_TYPE1
_IS_RG = np.isin(np.arange(len(NEURONS)), [IDX["RG_F"], IDX["RG_E"]])
_IS_MN = np.array([n.startswith("Mn") for n in NEURONS])
_IS_TRANSITION = np.isin(np.arange(len(NEURONS)), [IDX["PF_Td"], IDX["PF_Lo"]])
_RG_F = IDX["RG_F"]
#: RG-F and RG-E, the first two neurons: a slice, so that coupling reads and writes views, not copies.
_RG = slice(IDX["RG_F"], IDX["RG_E"] + 1)
assert (IDX["RG_F"], IDX["RG_E"]) == (0, 1)
#: The gating variables' logistics (controllers.md 1.2) as (offset, scale) of 1 / (1 + exp((V - offset) / scale)):
#: m_NaP = 1 / (1 + exp(-(V + 47.1) / 3.1)), m_K = 1 / (1 + exp(-(V + 44.5) / 5)),
#: h_NaP,inf = 1 / (1 + exp((V + 51) / 4)).
_GATING = ((-47.1, -3.1), (-44.5, -5.0), (-51.0, 4.0))


@dataclass(frozen=True)
class _Constants:
    """Per-neuron constant vectors of one :class:`NeuronParams` (built once, not every step)."""

    g_nap: np.ndarray
    g_k: np.ndarray
    tau_h_max: np.ndarray
    #: (4, 16) offset and scale of the stacked logistics, 1 / (1 + exp((V - offset) / scale)): f(V) of A4
    #: (V_1/2, -k), then :data:`_GATING`.
    gate_offset: np.ndarray
    gate_scale: np.ndarray
    #: (5, 16) reversal potentials of the stacked conductances g_NaP, g_K, g_L, g_SynE, g_SynI.
    reversal: np.ndarray


@lru_cache(maxsize=8)
def _constants(p: NeuronParams) -> _Constants:
    g_nap = np.select([_IS_RG, _IS_MN, _IS_TRANSITION], [p.g_nap[0], p.g_nap[2], TRANSITION_G_NAP], p.g_nap[1])
    v_half, k = np.where(_IS_MN, p.v_half_mn, p.v_half), np.where(_IS_MN, p.k_mn, p.k)
    n = len(NEURONS)
    return _Constants(
        g_nap=g_nap * _TYPE1,
        g_k=p.g_k * _TYPE1,
        tau_h_max=np.select([_IS_RG, _IS_TRANSITION], [p.tau_h_rg, TRANSITION_TAU_H], p.tau_h_other),
        gate_offset=np.stack([v_half, *(np.full(n, offset) for offset, _ in _GATING)]),
        gate_scale=np.stack([-k, *(np.full(n, scale) for _, scale in _GATING)]),
        reversal=np.stack(
            [np.full(n, p.e_na), np.full(n, p.e_k), np.where(_TYPE1, p.e_leak, p.e_leak_inter)]
            + [np.full(n, p.e_syn_e), np.full(n, p.e_syn_i)]
        ),
    )


def _logistic(v: np.ndarray, offset: np.ndarray, scale: np.ndarray, out: np.ndarray) -> np.ndarray:
    """1 / (1 + exp((v - offset) / scale)) into ``out``: f(V) of eq. A4 (offset V_1/2, scale -k) or a gating logistic.

    In one buffer: on arrays this small NumPy's per-call cost, not the arithmetic, is the price, and each temporary
    is a call.
    """
    np.subtract(v, offset, out=out)
    out /= scale
    np.exp(out, out=out)
    out += 1.0
    return np.divide(1.0, out, out=out)


def population_output(v: np.ndarray, p: NeuronParams) -> np.ndarray:
    """f(V) of eq. A4 for every neuron (motoneurons with their own V_1/2 and k)."""
    c = _constants(p)
    f = _logistic(v, c.gate_offset[0], c.gate_scale[0], np.empty(np.shape(v)))
    f *= v >= p.v_th  # f >= 0, so this equals np.where(v >= V_th, f, 0) bit for bit
    return f


@dataclass(frozen=True)
class TwoLevelState:
    """Membrane potentials v (..., 16) and NaP inactivation h (..., 16) of a batch of legs."""

    v: np.ndarray
    h: np.ndarray

    @property
    def outputs(self) -> np.ndarray:
        """Population outputs f(V), (..., 16), with the default membrane parameters."""
        return population_output(self.v, NeuronParams())


def two_level_initial_state(n_legs: int, extensor_first: np.ndarray | None = None) -> TwoLevelState:
    """Initial state: RG-F/RG-E at -20/-40 mV or, for legs marked ``extensor_first``, -40/-20 (as S2)."""
    v = np.full((n_legs, len(NEURONS)), -40.0)
    ext = np.zeros(n_legs, dtype=bool) if extensor_first is None else np.asarray(extensor_first, bool)
    v[:, IDX["RG_F"]] = np.where(ext, -40.0, -20.0)
    v[:, IDX["RG_E"]] = np.where(ext, -20.0, -40.0)
    return TwoLevelState(v=v, h=np.zeros_like(v))


class TwoLevelNetwork:
    """A batch of two-level CPGs integrated in place: the form a controller keeps from tick to tick.

    Holds the state (v, h) and its outputs f(V) in buffers of its own and steps them by exponential Euler. On arrays
    this small each NumPy call costs more than its arithmetic, so the step writes into its own buffers instead of
    allocating temporaries, and it computes like terms of all neurons in one call on stacked buffers: the four
    logistic functions of V (f(V) of eq. A4, m_NaP, m_K, h_NaP,inf) as one (4, ..., 16) array, the five
    conductances and their reversal potentials as (5, ..., 16) arrays summed in the order of eq. A1. Every
    operation is the same IEEE operation on the same operands as in a step written term by term (``-(x) / k`` is
    ``x / (-k)``, ``v + 47.1`` is ``v - (-47.1)``), so the numbers are those of that form bit for bit (the earlier
    version of this class; ``scripts/trajectory_fingerprint.py`` checks it); the synaptic constants of a parameter
    setting (drive input, split coupling) are built once by :meth:`configure`.

    Args:
        params: Parameters.
        batch: Leading shape of the state, legs last (``(4,)`` for one robot; ``(envs, 4)`` for several).
        coupling: Optional (legs, legs) inter-leg RG weights (see :func:`two_level_step`).
        backend: A key of :data:`BACKENDS`; ``"auto"`` steps through the compiled step where numba is installed.
    """

    def __init__(
        self,
        params: TwoLevelParams,
        batch: tuple[int, ...],
        coupling: np.ndarray | None = None,
        *,
        backend: str = "auto",
    ) -> None:
        self._compiled = use_compiled(backend, two_level_kernel.AVAILABLE)
        self.backend = backend
        self._batch = batch
        shape = batch + (len(NEURONS),)
        #: Broadcast shape of a per-row, per-neuron constant against a stacked (rows, *batch, 16) buffer.
        self._row_shape = (-1,) + (1,) * len(batch) + (len(NEURONS),)
        self._v, self._h = np.zeros(shape), np.zeros(shape)
        self._v_next, self._h_next = np.empty(shape), np.empty(shape)
        # Rows: f(V), m_NaP, m_K, h_NaP,inf, all functions of the present V (1 / (1 + exp((V - offset) / scale))).
        self._gates = np.zeros((1 + len(_GATING),) + shape)
        self._f = self._gates[0]
        self._above_threshold = np.empty(shape, dtype=bool)
        # Rows: the conductances g_NaP m h, g_K m^4, g_L, g_SynE (excitation), g_SynI (inhibition) of eq. A1-A3.
        self._conductances = np.empty((5,) + shape)
        self._currents = np.empty((5,) + shape)  # each conductance times its reversal potential
        self._g_total, self._v_inf, self._shifted = np.empty(shape), np.empty(shape), np.empty(shape)
        # Views into those buffers, taken once: each view is a NumPy call of its own.
        self._m_nap, self._m_k, self._h_inf = self._gates[1], self._gates[2], self._gates[3]
        self._g_na, self._g_k, self._exc, self._inh = (self._conductances[i] for i in (0, 1, 3, 4))
        self._synaptic = self._conductances[3:5]
        self._synaptic_rg = self._conductances[3:5, ..., _RG]
        self._inh_rg_f = self._inh[..., _RG_F]
        self._f_rg = self._f[..., _RG]
        self._feedback_input = np.empty(batch)
        # Inter-leg input to RG-F and RG-E, (*batch[:-1], 2 legs, 2): the excitatory rows, then the inhibitory ones;
        # read through a view shaped (2, *batch, 2) like the synaptic rows it is added to.
        self._n_legs = n_legs = batch[-1] if batch else 1
        self._coupling_input = np.empty(batch[:-1] + (2 * n_legs, 2))
        self._coupling_rows = np.moveaxis(self._coupling_input.reshape(batch[:-1] + (2, n_legs, 2)), -3, 0)
        # The compiled step's (robots, legs, 16) views of the state, which it updates in place (no buffer swap).
        robots = (-1, n_legs, len(NEURONS))
        self._v_robots, self._h_robots = self._v.reshape(robots), self._h.reshape(robots)
        self._gates_robots = self._gates.reshape((len(self._gates),) + robots)
        self._feedback_robots = self._feedback_input.reshape(robots[:2])
        self._kernel_synaptic = np.empty((2, n_legs, len(NEURONS)))
        self._kernel_coupling_input = np.empty((2 * n_legs, 2))
        self.configure(params, coupling)
        self.set_state(two_level_initial_state(batch[-1]) if batch else TwoLevelState(self._v, self._h))

    def configure(self, params: TwoLevelParams, coupling: np.ndarray | None = None) -> None:
        """Set the parameters and the coupling (the state is kept)."""
        self.params = params
        p = params.neuron
        self._const = const = _constants(p)
        self._a = _A_BY_MAP[params.motor_map]
        self._drive_input = _C * params.drive
        # The stacked constants, shaped to broadcast against the (rows, *batch, 16) buffers (views, no copies).
        rows = self._row_shape
        self._gate_offset = const.gate_offset.reshape(rows)
        self._gate_scale = const.gate_scale.reshape(rows)
        self._reversal = const.reversal.reshape(rows)
        self._conductances[2] = p.g_leak
        self._synaptic_gain = np.array([p.g_syn_e, p.g_syn_i]).reshape((2,) + (1,) * (len(rows) - 1))
        self._coupling_weights = None if coupling is None else np.array(coupling, dtype=float)
        if coupling is None:
            self._coupling: np.ndarray | None = None
        else:
            # (2 legs, legs): the excitatory weights, then the inhibitory ones, transposed so that a row is the
            # receiving leg: one matrix product gives both inputs.
            self._coupling = np.concatenate([np.maximum(coupling, 0.0).T, np.maximum(-coupling, 0.0).T])
        # 0-d arrays: NumPy converts a Python scalar operand on every call, an array it takes as it is.
        self._scalars = {name: np.array(float(getattr(p, name))) for name in ("c", "v_th")}
        self._scalars["feedback_gain"] = np.array(float(params.feedback_gain))
        # The compiled step's constants (two_level_kernel.step_network's arguments).
        self._kernel_coupling = np.zeros((0, self._n_legs)) if self._coupling is None else self._coupling
        self._kernel_scalars = np.array(
            [params.dt_ms, p.c, p.v_th, params.feedback_gain, p.g_syn_e, p.g_syn_i, p.g_leak], dtype=float
        )
        self._kernel_per_neuron = per_neuron = np.stack([const.g_nap, const.g_k, const.tau_h_max, _TYPE1.astype(float)])
        self._kernel_arguments = (
            self._v_robots, self._h_robots, self._gates_robots, self._feedback_robots, self._a, _B, self._drive_input,
            self._kernel_coupling, self._kernel_scalars, per_neuron, const.reversal, const.gate_offset,
            const.gate_scale, self._kernel_synaptic, self._kernel_coupling_input,
        )  # fmt: skip

    def set_state(self, state: TwoLevelState) -> None:
        """Copy ``state`` in; its f(V) and gating variables are computed from it.

        A network that steps through the compiled step computes them with its code, so that a state set here steps
        as one stepped to, whatever NumPy's ``exp`` rounds to on the CPU.
        """
        self._v[...] = state.v
        self._h[...] = state.h
        self._update_gates()

    def __getstate__(self) -> dict[str, Any]:
        # The buffers are read through views taken once (__init__); a pickle would copy each view apart from its
        # buffer, so the network pickles as what builds it and its state.
        return {
            "params": self.params,
            "batch": self._batch,
            "coupling": self._coupling_weights,
            "backend": self.backend,
            "state": self.state,
        }

    def __setstate__(self, saved: dict[str, Any]) -> None:
        self.__init__(saved["params"], saved["batch"], saved["coupling"], backend=saved["backend"])  # type: ignore[misc]
        self.set_state(saved["state"])

    @property
    def state(self) -> TwoLevelState:
        """A copy of the current state."""
        return TwoLevelState(v=self._v.copy(), h=self._h.copy())

    @property
    def outputs(self) -> np.ndarray:
        """f(V) of the current state, (..., 16): the network's buffer (read it, copy it to keep it)."""
        return self._f

    def _update_gates(self) -> None:
        """f(V), m_NaP, m_K and h_NaP,inf of the present V, one logistic on the stacked buffer."""
        if self._compiled:  # the compiled step's own gates (its exp is the C library's)
            v_th, const = self._kernel_scalars[2], self._const
            two_level_kernel.update_gates(
                self._v_robots, self._gates_robots, v_th, self._kernel_per_neuron, const.gate_offset, const.gate_scale
            )
            return
        _logistic(self._v, self._gate_offset, self._gate_scale, self._gates)
        # f = 0 below V_th (A4); f >= 0, so the product equals np.where(v >= V_th, f, 0) bit for bit.
        self._f *= np.greater_equal(self._v, self._scalars["v_th"], out=self._above_threshold)

    def step(self, feedback: np.ndarray | float = 0.0, steps: int = 1) -> None:
        """``steps`` exponential-Euler steps of ``params.dt_ms`` with the leg-load ``feedback`` (legs,) of eq. A5."""
        if self._compiled:
            self._feedback_input[...] = feedback
            two_level_kernel.step_network(*self._kernel_arguments, steps)
            return
        for _ in range(steps):
            self._numpy_step(feedback)

    def _numpy_step(self, feedback: np.ndarray | float) -> None:
        params, const = self.params, self._const
        v, h, f, g = self._v, self._h, self._f, self._conductances
        g_na, g_k, exc, inh = self._g_na, self._g_k, self._exc, self._inh
        # Synaptic inputs: sum_j a_ji f(V_j) + c_i d and sum_j b_ji f(V_j) + w feedback + inter-leg terms (A3).
        np.matmul(f, self._a, out=exc)
        exc += self._drive_input
        np.matmul(f, _B, out=inh)
        self._inh_rg_f += np.multiply(self._scalars["feedback_gain"], feedback, out=self._feedback_input)
        if self._coupling is not None:  # RG-F couples to RG-F, RG-E to RG-E
            np.matmul(self._coupling, self._f_rg, out=self._coupling_input)
            self._synaptic_rg += self._coupling_rows
        self._synaptic *= self._synaptic_gain
        np.multiply(const.g_nap, self._m_nap, out=g_na)
        g_na *= h
        np.power(self._m_k, 4, out=g_k)
        g_k *= const.g_k
        # V relaxes towards the conductance-weighted mean of the reversal potentials over the step.
        # np.add.reduce is np.sum without its Python wrapper, which costs as much again on arrays this small.
        g_total = np.add.reduce(g, axis=0, out=self._g_total)
        v_inf = np.add.reduce(np.multiply(g, self._reversal, out=self._currents), axis=0, out=self._v_inf)
        v_inf /= g_total
        decay = np.multiply(-params.dt_ms, g_total, out=g_total)
        decay /= self._scalars["c"]
        np.exp(decay, out=decay)
        v_new = np.subtract(v, v_inf, out=self._v_next)
        v_new *= decay
        v_new += v_inf

        # h_NaP relaxes towards h_inf with tau_h,max / cosh((v + 51) / 8).
        tau_h = np.add(v, 51.0, out=self._shifted)
        tau_h /= 8.0
        np.cosh(tau_h, out=tau_h)
        np.divide(const.tau_h_max, tau_h, out=tau_h)
        h_decay = np.divide(-params.dt_ms, tau_h, out=tau_h)
        np.exp(h_decay, out=h_decay)
        h_new = np.subtract(h, self._h_inf, out=self._h_next)
        h_new *= h_decay
        h_new += self._h_inf
        h_new *= _TYPE1  # interneurons have no NaP current: h stays 0 (h_new >= 0, so this is np.where exactly)

        self._v, self._v_next = v_new, v
        self._h, self._h_next = h_new, h
        self._update_gates()


def two_level_step(
    state: TwoLevelState,
    params: TwoLevelParams,
    *,
    feedback: np.ndarray | float = 0.0,
    coupling: np.ndarray | None = None,
) -> TwoLevelState:
    """One exponential-Euler step of a batch of legs (the pure form of :class:`TwoLevelNetwork`).

    Args:
        state: State at t.
        params: Parameters.
        feedback: (legs,) leg-load feedback of eq. A5, inhibiting RG-F with gain w.
        coupling: Optional (legs, legs) inter-leg weights between RG neurons of the same kind (w_kj: from
            leg k to leg j); negative = inhibitory (the paper's alpha), positive = excitatory (beta).
    """
    network = TwoLevelNetwork(params, state.v.shape[:-1], coupling)
    network.set_state(state)
    network.step(feedback)
    return network.state
