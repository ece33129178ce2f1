"""A controller of your own on a shipped body: python scripts/example_own_controller.py (about 5 seconds).

The suite's bodies are plain Gymnasium envs and its controllers are wrappers over them (``ControllerWrapper``), so a
new controller is one class: the parameters its action drives (``param_specs``), its state and one control tick.
This one is the usual open-loop baseline of the field, a *scripted* trot: each of Lilibot's legs follows a sine of
fixed frequency with the trot's phase offsets written in (diagonal legs together, the pairs of a side half a cycle
apart) and no sensory input at all. It is the opposite of the paper's controller, whose decoupled CPGs find the trot
through the ground reaction forces (``BioLoco/Lilibot-v0``), and so a baseline to compare it with, not a result.

The script registers the controller as ``Example/LilibotOpenLoopTrot-v0``, checks it with stable-baselines3's env
checker, runs both controllers for 20 s through the suite's own rollout and gait analysis, and prints each one's gait
from the feet. The same class, registered so, trains with ``bioloco train``'s SB3 code or any other Gymnasium tooling.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.env_checker import check_env

import bioloco_gym
from bioloco_gym.analysis.criteria import is_trot
from bioloco_gym.bench.rollout import rollout
from bioloco_gym.controllers.base import ControllerWrapper, ParamSpec, make_stack
from bioloco_gym.envs.base import body_of
from bioloco_gym.envs.lilibot_body import LilibotBodyEnv

ENV_ID = "Example/LilibotOpenLoopTrot-v0"
#: Each leg's phase offset (cycles; legs in ``LilibotBodyEnv.leg_names`` order LF, RF, LH, RH): a trot, written in.
TROT_OFFSETS = np.array([0.0, 0.5, 0.5, 0.0])


class OpenLoopTrot(ControllerWrapper):
    """Hip 2 = A_hip sin(phi), knee = A_knee cos(phi), phi = 2 pi (f t + offset); hip 1 held at 0; no feedback.

    The output mapping is Lilibot's (``bioloco_gym.controllers.lilibot``: the knee's output leads the hip's by a
    quarter cycle), so only the rhythm's source differs from the paper's controller.
    """

    param_specs = (
        ParamSpec(name="frequency", low=0.3, high=2.0, unit="Hz", doc="stride frequency f"),
        ParamSpec(name="hip_amplitude", low=0.0, high=0.4, unit="rad", doc="hip-2 amplitude A_hip"),
        ParamSpec(name="knee_amplitude", low=0.0, high=0.4, unit="rad", doc="knee amplitude A_knee"),
    )

    def __init__(self, env: gym.Env[np.ndarray, np.ndarray]) -> None:
        # State first: the base class sizes the observation from controller_observation().
        self._cycles = 0.0  # the clock, in strides since reset
        self._angles = np.zeros(len(TROT_OFFSETS))
        super().__init__(env)
        self._ctrl = np.zeros(self.body.nu)  # the body's actuator commands, held between ticks

    def reset_controller(self, rng: np.random.Generator) -> None:
        self._cycles = 0.0
        self._angles = 2.0 * math.pi * TROT_OFFSETS

    def control_tick(self, values: np.ndarray) -> np.ndarray:
        frequency, hip_amplitude, knee_amplitude = values.tolist()
        self._cycles += frequency * self.body.tick_dt
        self._angles = 2.0 * math.pi * (self._cycles + TROT_OFFSETS)
        self._ctrl[1::3] = hip_amplitude * np.sin(self._angles)  # (hip 1, hip 2, knee) per leg
        self._ctrl[2::3] = knee_amplitude * np.cos(self._angles)
        return self._ctrl

    def controller_observation(self) -> np.ndarray:
        return np.array([math.sin(self._angles[0]), math.cos(self._angles[0])])

    def cpg_info(self) -> Any:
        return np.stack([np.sin(self._angles), np.cos(self._angles)], axis=1)


def make_open_loop_trot(**kwargs: Any) -> OpenLoopTrot:
    """Lilibot's body with the open-loop trot over it; keywords go to the body (``leg_config``, ``terrain``, ...)."""
    return make_stack(LilibotBodyEnv, OpenLoopTrot, **kwargs)


class ConstantPolicy:
    """The same action at every step, behind SB3's ``predict`` (what ``bioloco_gym.hand_tuned`` returns for presets)."""

    def __init__(self, action: np.ndarray) -> None:
        self.action = action

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = True):
        return self.action, state


def register() -> None:
    """Register :data:`ENV_ID` (once per process)."""
    if ENV_ID not in gym.registry:
        gym.register(ENV_ID, entry_point=make_open_loop_trot, max_episode_steps=400)


def main() -> None:
    register()
    env = gym.make(ENV_ID)
    check_env(env)  # SB3's checker, which the suite's own envs pass without a warning
    # Lilibot's stride with the paper's GRF feedback (0.85 Hz) and the paper preset's amplitudes.
    values = {"frequency": 0.85, "hip_amplitude": 0.15, "knee_amplitude": 0.15}
    policy = ConstantPolicy(env.get_wrapper_attr("params").to_action(values))
    runs = {"open-loop trot (scripted)": rollout(env, policy, 20.0, seed=0)}
    paper = gym.make("BioLoco/Lilibot-v0")
    runs["decoupled CPGs with GRF feedback (the paper's)"] = rollout(paper, bioloco_gym.hand_tuned(paper), 20.0, seed=0)
    for name, run in runs.items():
        late = run.gait_between(15.0, 20.0)
        early = run.gait_between(0.0, 5.0)
        phases = ", ".join(f"{p:.2f}" for p in late.relative_phase[1:])
        print(
            f"{name}: first 5 s {early.label} (trot {is_trot(early)}), last 5 s {late.label} (trot {is_trot(late)}), "
            f"phases RF, LH, RH after LF {phases}, stride {late.period:.2f} s, {np.mean(run.x_velocity):.3f} m/s"
        )
    print(f"{ENV_ID}: {body_of(env).dt * 1000:.0f} ms an env step, action {env.get_wrapper_attr('param_names')}")


if __name__ == "__main__":
    main()
