"""``BioLoco/PneumaticQuadruped-v0``: four two-level CPGs with leg-loading feedback driving 24 valved muscles.

Env card
--------
Seed 000 (Fukuoka lab, Appl. Sci. 2022), section 2.3 and Appendix A. Per leg one two-level CPG
(:mod:`bioloco_gym.neural.two_level_cpg`: RG-F / RG-E half-centre, PF_td / PF_st / PF_lf / PF_sw, six
motoneurons); the RG neurons of contralateral legs inhibit each other with weight alpha and those of ipsilateral
legs excite each other with beta (Fig. 6: a pace network); the leg load inhibits that leg's RG-F (eq. A5):

    feedback = 1 / (1 + exp(-(load_leg - 5) k_f))   while the foot switch reads >= 5 N (and, as in the lab's
                                                    code, while the RG extensor is the more active), else 0

with load_leg the tension of the leg's two-joint extensor (:attr:`PneumaticQuadrupedBodyEnv.leg_load`). Every
50 ms each motoneuron's f(V) sets its muscle's valve duty, f / 0.6 of the window (section 2.3.2). The CPGs are
integrated by exponential Euler at 1 ms, two steps per 2 ms control tick (the robot's sampling time); an env step
is one 50 ms valve window. With numba installed (``pip install "bioloco_gym[fast]"``) the CPGs step compiled, the same
numbers about five times faster (:mod:`bioloco_gym.neural.two_level_kernel`).

Action (Box(-1, 1, (5,))), ``param_names`` in order:

==================  =============  =====  ==============================================================
name                range          unit   meaning
==================  =============  =====  ==============================================================
``drive``           1.0 - 3.0      1      tonic descending drive d (sets the CPG's own cycle)
``feedback_gain``   0.0 - 2.0      1      w of eq. A3, leg load onto RG-F
``alpha``           -0.2 - 0.0     1      contralateral RG coupling (negative = inhibitory)
``beta``            0.0 - 0.2      1      ipsilateral RG coupling (positive = excitatory)
``load_gain``       0.0 - 0.2      1/N    k_f of eq. A5
==================  =============  =====  ==============================================================

Observation: the body's 57 values and f(RG-F), f(RG-E) of the four legs. ``info["cpg"]``: (4, 2) the same.

Arguments (besides the body's): ``feedback`` (False sets w to 0, nothing else changes), ``coupling``
(``"weak"``: the paper's alpha = -0.02, beta = +0.02, the default; ``"strong"``: -0.1, +0.1): which preset
``bioloco_gym.hand_tuned(env)`` applies; ``motor_map`` (``"fill_in"``, the default: the reference notes' cat-like
PF -> motoneuron map, with which the shipped body's claims were measured; ``"paper_touchdown"``: the same with the
seed's touch-down synergy, PF_td driving Mn1, Mn4 and Mn6, for studies of the load signal; model card, "The
paper's touch-down synergy"); ``cpg_init`` (``"in_phase"``, the default: the four CPGs in one state, the paper's
start; ``"perturbed"``: each neuron's potential off by up to :data:`PERTURBED_START_MV`, seeded by ``reset``);
``feedback_gate`` (``"foot_and_extensor"``, the default: the lab code's condition above; ``"foot"``: the foot switch
alone, eq. A5 as the seed writes it, for comparison; model card, "Eq. A5 as the seed writes it").

Version history: v0, first release; before the first tagged release its default body changed once (sixth
session: the body search of the model card; the earlier body is ``pneumatic_model.FIRST_BODY_DESIGN``); the seventh
added ``motor_map`` (default unchanged), the twenty-ninth ``feedback_gate`` (default unchanged).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.envs.pneumatic_body import PneumaticQuadrupedBodyEnv
from bioloco_gym.envs.pneumatics import fill_share
from bioloco_gym.neural.two_level_cpg import IDX, TwoLevelNetwork, TwoLevelParams, two_level_initial_state
from bioloco_gym.validation import flag, require_choice

COUPLINGS = ("weak", "strong")


def extensor_phase(cpg: np.ndarray) -> np.ndarray:
    """(..., legs) True where a leg's RG extensor leads its flexor, f(RG-E) > f(RG-F), in recorded ``info["cpg"]``.

    The neural stance: the seed's Figs. 8 and 10 read the gait of the CPGs from their RG outputs.
    """
    cpg = np.asarray(cpg)
    return cpg[..., 1] > cpg[..., 0]


def extensor_onsets(extensor: np.ndarray) -> np.ndarray:
    """The sample indices where a leg's extensor phase begins (RG-E takes the lead), from its :func:`extensor_phase`.

    ``extensor``: (samples,) bools of one leg. The onsets cut its record into the CPG's cycles.
    """
    return np.flatnonzero(~extensor[:-1] & extensor[1:]) + 1


CPG_INITS = ("in_phase", "perturbed")
#: When eq. A5's feedback is on: ``"foot_and_extensor"`` (the default) while the foot switch reads >= 5 N and the RG
#: extensor is the more active, as the lab's robot code gates it (controllers.md 1.4); ``"foot"``: while the foot
#: switch reads >= 5 N, eq. A5 as the seed writes it.
FEEDBACK_GATES = ("foot_and_extensor", "foot")
#: ``cpg_init="perturbed"``: every neuron of every leg starts off the common state by up to this much (mV, uniform,
#: seeded), legs that are in phase as in the paper's start but, as no four real circuits are, not identical.
PERTURBED_START_MV = 1.0
#: Centre of the load sigmoid of eq. A5 (N): feedback = 1 / (1 + exp(-(load_leg - 5) k_f)).
LOAD_CENTRE_N = 5.0
#: Motoneuron columns of :data:`~bioloco_gym.neural.two_level_cpg.NEURONS`, in muscle order Mn1..Mn6, and the RG-F,
#: RG-E columns: slices, so that the per-tick reads are views (a list index copies, at several times the cost).
_MN = slice(IDX["Mn1"], IDX["Mn6"] + 1)
_RG = slice(IDX["RG_F"], IDX["RG_E"] + 1)
assert [IDX[f"Mn{i}"] for i in range(1, 7)] == list(range(IDX["Mn1"], IDX["Mn6"] + 1))
assert IDX["RG_E"] == IDX["RG_F"] + 1


def coupling_matrix(leg_names: tuple[str, ...], alpha: float, beta: float) -> np.ndarray:
    """(legs, legs) RG coupling of Fig. 6: alpha between contralateral legs, beta between ipsilateral ones."""
    n = len(leg_names)
    c = np.zeros((n, n))
    for i, a in enumerate(leg_names):
        for j, b in enumerate(leg_names):
            if a[1] == b[1] and a[0] != b[0]:  # same girdle, other side
                c[i, j] = alpha
            elif a[0] == b[0] and a[1] != b[1]:  # same side, other girdle
                c[i, j] = beta
    return c


class PneumaticQuadrupedController(ControllerWrapper):
    """Two-level CPGs with leg-load feedback and the pace network; see the module docstring."""

    param_specs = (
        ParamSpec(name="drive", low=1.0, high=3.0, unit="1", doc="tonic descending drive d"),
        ParamSpec(name="feedback_gain", low=0.0, high=2.0, unit="1", doc="leg-load feedback gain w"),
        ParamSpec(name="alpha", low=-0.2, high=0.0, unit="1", doc="contralateral RG coupling alpha"),
        ParamSpec(name="beta", low=0.0, high=0.2, unit="1", doc="ipsilateral RG coupling beta"),
        ParamSpec(name="load_gain", low=0.0, high=0.2, unit="1/N", doc="sigmoid gain k_f of eq. A5"),
    )

    def __init__(
        self,
        env: gym.Env[np.ndarray, np.ndarray],
        *,
        feedback: bool = True,
        coupling: str = "weak",
        motor_map: str = "fill_in",
        cpg_init: str = "in_phase",
        feedback_gate: str = "foot_and_extensor",
    ) -> None:
        require_choice("coupling", coupling, COUPLINGS)
        require_choice("cpg_init", cpg_init, CPG_INITS)
        require_choice("feedback_gate", feedback_gate, FEEDBACK_GATES)
        self.cpg_init = cpg_init
        self.feedback_gate = feedback_gate
        if not isinstance(env.unwrapped, PneumaticQuadrupedBodyEnv):
            raise TypeError("PneumaticQuadrupedController wraps a PneumaticQuadrupedBodyEnv")
        self.quadruped: PneumaticQuadrupedBodyEnv = env.unwrapped
        self.feedback = flag("feedback", feedback)
        self.coupling = coupling
        self.motor_map = motor_map
        #: The preset ``hand_tuned`` applies: the paper's weak network or its strong one.
        self.preset_name = f"pneumatic_fukuoka2022_{coupling}"
        self.cpg = TwoLevelParams(motor_map=motor_map)  # raises ValueError naming the maps for an unknown one
        n = len(self.quadruped.leg_names)
        self._network = TwoLevelNetwork(self.cpg, (n,))  # the four CPGs' state and outputs f(V), integrated in place
        self._network_key: tuple[float, ...] | None = None  # the parameters the network was last configured with
        # 1 ms exponential-Euler steps per control tick (2 per 2 ms tick).
        self._cpg_steps = max(1, int(round(self.quadruped.tick_dt * 1000.0 / self.cpg.dt_ms)))
        self._shares = np.zeros(self.quadruped.nu)
        self._feedback = np.zeros(n)
        self._tick_in_step = 0
        super().__init__(
            env,
            feedback=feedback,
            coupling=coupling,
            motor_map=motor_map,
            cpg_init=cpg_init,
            feedback_gate=feedback_gate,
        )

    def reset_controller(self, rng: np.random.Generator) -> None:
        # All four CPGs start in the same state (the paper: legs in phase while suspended); only the foot
        # switches' noise and the body can pull them apart. "perturbed": the same, each potential off by a little.
        state = two_level_initial_state(len(self.quadruped.leg_names))
        if self.cpg_init == "perturbed":
            state.v[:] += rng.uniform(-PERTURBED_START_MV, PERTURBED_START_MV, state.v.shape)
        self._network.set_state(state)
        self._shares[:] = 0.0
        self._feedback[:] = 0.0
        self._tick_in_step = 0

    def leg_feedback(self, load_gain: float, out: np.ndarray | None = None) -> np.ndarray:
        """(legs,) eq. A5, on while the stance gate :attr:`feedback_gate` is open.

        ``out``: a (legs,) float array to write into and return (the control tick passes its own, so that the 2 ms
        tick allocates nothing for the sigmoid); None, a new one.
        """
        stance = self.quadruped.foot_contact()  # foot switch >= 5 N
        if self.feedback_gate == "foot_and_extensor":
            stance &= extensor_phase(self._network.outputs[:, _RG])
        sigmoid = np.empty(stance.shape) if out is None else out
        # 1 / (1 + exp(-(load - 5) k_f)), step by step in place: the same operations, so the same bits.
        np.subtract(self.quadruped.leg_load, LOAD_CENTRE_N, out=sigmoid)
        np.multiply(sigmoid, -load_gain, out=sigmoid)
        np.exp(sigmoid, out=sigmoid)
        np.add(sigmoid, 1.0, out=sigmoid)
        np.divide(1.0, sigmoid, out=sigmoid)
        return np.multiply(sigmoid, stance, out=sigmoid)  # 0 off the gate, the sigmoid itself on it

    def _configure_network(self, drive: float, gain: float, alpha: float, beta: float) -> None:
        # Only when the parameters change (a learned policy changes them per step, the presets never).
        key = (drive, gain, alpha, beta)
        if key != self._network_key:
            params = TwoLevelParams(drive=drive, feedback_gain=gain, motor_map=self.motor_map)
            self._network.configure(params, coupling_matrix(self.quadruped.leg_names, alpha, beta))
            self._network_key = key

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        drive, gain, alpha, beta, load_gain = values.tolist()
        self._configure_network(drive, gain if self.feedback else 0.0, alpha, beta)
        self.leg_feedback(float(load_gain), out=self._feedback)
        self._network.step(self._feedback, self._cpg_steps)
        outputs = self._network.outputs
        # The valve duty of a 50 ms window is set at its start from the motoneurons' f(V) (section 2.3.2).
        if self._tick_in_step == 0:
            self._shares = fill_share(outputs[:, _MN], self.quadruped.muscle).ravel()
        self._tick_in_step = (self._tick_in_step + 1) % self.quadruped.clock.ticks_per_step
        return self._shares

    def controller_observation(self) -> np.ndarray:
        return self._network.outputs[:, _RG].ravel()

    def neural_stance(self, cpg: np.ndarray) -> np.ndarray | None:
        return extensor_phase(cpg)

    def cpg_info(self) -> Any:
        return self._network.outputs[:, _RG].copy()

    def controller_info(self) -> dict[str, Any]:
        return {"load_feedback": self._feedback.copy()}


def make_pneumatic(**kwargs: Any) -> PneumaticQuadrupedController:
    """Entry point of ``BioLoco/PneumaticQuadruped-v0`` (kwargs: the env card's)."""
    return make_stack(PneumaticQuadrupedBodyEnv, PneumaticQuadrupedController, **kwargs)
