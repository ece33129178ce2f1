"""``BioLoco/Lilibot-v0``: Lilibot's adaptive neural controller over its body env.

Env card
--------
Sun et al. (Lilibot, seed 004, section 2.3, Fig. 5): (I) four decoupled SO(2) CPGs, one per leg, each
modulated only by its own leg's ground reaction force (:mod:`bioloco_gym.neural.so2`); (II) the vestibular
reflex (:mod:`bioloco_gym.neural.vestibular`), on by default, adding hip-2 and knee offsets from the IMU
inclination; (III) the compliant servo control of the body env underneath.

Output mapping (the paper: "two outputs with a phase shift of pi/2 ... to the hip 2 and knee joints"; hip 1
fixed): hip2 = A_hip o_1, knee = A_knee o_2 (knee positive = flexion, zero = standing). With the
oscillator turning so that o_2 leads o_1, the knee flexes first and the hip then swings forward (swing),
and the GRF term, which pulls a loaded oscillator towards o_1 < 0, o_2 = 0, holds a loaded leg at the end
of stance, so that a leg that cannot lift stays on the ground longer (paper, Discussion).

Action (Box(-1, 1, (5,))), ``param_names`` in order:

===================  ==============  ===========  ==================================================
name                 range           unit         meaning
===================  ==============  ===========  ==================================================
``mi``               0.01 - 0.20     1            CPG frequency input MI (0.08: 51.3 ticks per cycle)
``feedback_gain``    0.00 - 0.50     1            gamma, GRF feedback gain on F / (m g)
``hip_amplitude``    0.00 - 0.40     rad          A_hip, hip-2 swing amplitude
``knee_amplitude``   0.00 - 0.40     rad          A_knee, knee flexion amplitude
``vestibular_gain``  0.00 - 2.00     1            scale of the vestibular reflex (1 = paper)
===================  ==============  ===========  ==================================================

Observation: the body's 45 values followed by the 8 CPG outputs (LF, RF, LH, RH) x (o_1, o_2).

Clocks: the CPGs and the reflex tick at 40 Hz (25 ms, the Lilibot repository's control rate); one env
step is 2 ticks (50 ms); physics 2.5 ms. ``info["cpg"]`` holds the (4, 2) CPG outputs at the end of the
step.

Arguments (besides the body's): ``feedback`` (False sets gamma to 0, nothing else changes),
``cpg_init`` (``"in_phase"``, the paper's start, or ``"random"``: seeded uniform phases), ``vestibular``
(False removes the reflex layer), ``grf_source`` (``"foot_sensor"``: the simulated foot force sensor, as
the lab's simulations use; ``"knee_current"``: the paper's eqs. 1-4 estimate from the knee currents),
``grf_filter`` (first-order low-pass coefficient on the force, 0.6 in the lab's code).

Version history: v0, first release.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.envs.lilibot_body import LilibotBodyEnv
from bioloco_gym.neural.so2 import SO2Params, so2_initial_outputs, so2_step
from bioloco_gym.neural.vestibular import VestibularParams, vestibular_step
from bioloco_gym.validation import flag, number_in, require_choice

CPG_INITS = ("in_phase", "random")
GRF_SOURCES = ("foot_sensor", "knee_current")


class LilibotController(ControllerWrapper):
    """Decoupled SO(2) CPGs with GRF feedback plus the vestibular reflex; see the module docstring."""

    param_specs = (
        ParamSpec(name="mi", low=0.01, high=0.20, unit="1", doc="CPG frequency input MI"),
        ParamSpec(name="feedback_gain", low=0.0, high=0.5, unit="1", doc="GRF feedback gain gamma"),
        ParamSpec(name="hip_amplitude", low=0.0, high=0.4, unit="rad", doc="hip-2 amplitude"),
        ParamSpec(name="knee_amplitude", low=0.0, high=0.4, unit="rad", doc="knee amplitude"),
        ParamSpec(name="vestibular_gain", low=0.0, high=2.0, unit="1", doc="vestibular reflex scale"),
    )

    def __init__(
        self,
        env: gym.Env[np.ndarray, np.ndarray],
        *,
        feedback: bool = True,
        cpg_init: str = "in_phase",
        vestibular: bool = True,
        grf_source: str = "foot_sensor",
        grf_filter: float = 0.6,
    ) -> None:
        require_choice("cpg_init", cpg_init, CPG_INITS)
        require_choice("grf_source", grf_source, GRF_SOURCES)
        if not isinstance(env.unwrapped, LilibotBodyEnv):
            raise TypeError("LilibotController wraps a LilibotBodyEnv")
        self.lilibot: LilibotBodyEnv = env.unwrapped
        self.feedback = flag("feedback", feedback)
        self.cpg_init = cpg_init
        self.vestibular = flag("vestibular", vestibular)
        self.grf_source = grf_source
        self.grf_filter = number_in("grf_filter", grf_filter, 0.0, 1.0, low_open=True)
        self.so2 = SO2Params()
        self.reflex = VestibularParams()
        legs = self.lilibot.leg_names
        self._roll_side = np.array([1.0 if leg[0] == "R" else -1.0 for leg in legs])
        self._pitch_side = np.array([1.0 if leg[1] == "F" else -1.0 for leg in legs])
        # Lengthening a leg turns the femur forwards when the knee points back, backwards otherwise.
        self._extension_hip_sign = np.array(
            [1.0 if self.lilibot.knee_direction[leg] == "back" else -1.0 for leg in legs]
        )
        self._outputs = so2_initial_outputs(len(legs))
        self._reflex_state = np.zeros((len(legs), 2))
        self._grf = np.zeros(len(legs))
        self._ctrl = np.zeros(self.lilibot.model.nu)
        super().__init__(
            env,
            feedback=feedback,
            cpg_init=cpg_init,
            vestibular=vestibular,
            grf_source=grf_source,
            grf_filter=grf_filter,
        )

    def reset_controller(self, rng: np.random.Generator) -> None:
        n = len(self.lilibot.leg_names)
        phases = rng.uniform(0.0, 2 * np.pi, n) if self.cpg_init == "random" else None
        self._outputs = so2_initial_outputs(n, phases)
        self._reflex_state = np.zeros((n, 2))
        self._grf = np.zeros(n)

    def _measured_grf(self) -> np.ndarray:
        if self.grf_source == "knee_current":
            return self.lilibot.knee_current_grf()
        return self.lilibot.foot_force / self.lilibot.grf_scale

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        # Python floats: the scalar arithmetic below is cheaper on them than on numpy scalars, and exact alike.
        mi, gamma, hip_amp, knee_amp, vest_gain = values.tolist()
        a = self.grf_filter
        self._grf = a * self._measured_grf() + (1.0 - a) * self._grf
        self._outputs = so2_step(
            self._outputs, self.so2, self._grf, mi=mi, feedback_gain=gamma if self.feedback else 0.0
        )
        # Written straight into the held command (hip 1 stays 0): views of the hip-2 and knee entries.
        ctrl = self._ctrl
        hip, knee = ctrl[1::3], ctrl[2::3]
        np.multiply(self._outputs[:, 0], hip_amp, out=hip)
        np.multiply(self._outputs[:, 1], knee_amp, out=knee)
        if self.vestibular:
            roll, pitch = self.lilibot.inclination
            self._reflex_state, offsets = vestibular_step(
                self._reflex_state,
                self.reflex,
                roll,
                pitch,
                self._roll_side,
                self._pitch_side,
                gain=vest_gain,
            )
            hip += self._extension_hip_sign * offsets[:, 0]
            knee += offsets[:, 1]
        return ctrl

    def controller_observation(self) -> np.ndarray:
        return self._outputs.ravel()

    def cpg_info(self) -> Any:
        return self._outputs.copy()


def make_lilibot(**kwargs: Any) -> LilibotController:
    """Entry point of ``BioLoco/Lilibot-v0``: the body env wrapped by its controller (kwargs: the env card's)."""
    return make_stack(LilibotBodyEnv, LilibotController, **kwargs)
