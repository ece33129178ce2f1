"""Lilibot's claims (seed 004): a trot emerges from decoupled CPGs through GRF feedback, in every leg orientation.

Also the vestibular reflex on the tilting plane (section 3.3) and the compliant legs under a hand push (section 3.2).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.analysis.energy import specific_resistance
from bioloco_gym.analysis.gait import GaitReport, circular_distance
from bioloco_gym.analysis.oscillators import oscillator_phases, phase_differences
from bioloco_gym.bench.rollout import Rollout, rollout
from bioloco_gym.claims.runs import preset_run
from bioloco_gym.policies import hand_tuned

ENV_ID = "BioLoco/Lilibot-v0"
#: Issue 2's analysis window: the gait over the last 5 s of a 20 s run.
GAIT_WINDOW_S = 5.0


def lilibot_run(seconds: float = 20.0, seed: int = 0, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """A run under the paper's preset (``kwargs``: ``gym.make``) and its gait over the last :data:`GAIT_WINDOW_S`."""
    run = preset_run(ENV_ID, seconds, seed, **kwargs)
    return run, run.gait(window_s=GAIT_WINDOW_S)


def specific_resistance_of(run: Rollout) -> float:
    """Eq. 5's specific resistance epsilon = E / (m g d) of a run (electrical energy of the servo model)."""
    return specific_resistance(run.power, run.step_dt, run.distance, run.weight)


def cpg_phase_drift(run: Rollout) -> float:
    """Largest distance (cycles) of any CPG from the first one's phase over the run: 0 for CPGs that stay in phase."""
    return float(np.max(circular_distance(phase_differences(oscillator_phases(run.cpg)), 0.0)))


#: The default tilt schedule's held tilts: plane pitch 10 deg over 4-14 s, roll 10 deg over 20-30 s; the body is read
#: near the end of each hold.
TILT_READ_S = (13.5, 29.5)


def tilt_run(vestibular: bool, seconds: float = 32.0) -> tuple[float, float, Rollout]:
    """The vestibular reflex's test (section 2.3.2): body pitch and roll (deg) on the tilting plane, and the run.

    On ``terrain="tilt_plane"`` with the CPGs paused (both amplitudes 0); pitch and roll are read near the end of the
    plane's pitch and roll holds (:data:`TILT_READ_S`).
    """
    env = gym.make(ENV_ID, terrain="tilt_plane", vestibular=vestibular, max_episode_steps=10**6)
    names = env.get_wrapper_attr("param_names")

    def pause_cpgs(_step: int, action: np.ndarray) -> np.ndarray:
        paused = action.copy()
        paused[names.index("hip_amplitude")] = paused[names.index("knee_amplitude")] = -1.0  # amplitude 0
        return paused

    try:
        run = rollout(env, hand_tuned(env), seconds, seed=0, record=("roll", "pitch"), action_override=pause_cpgs)
    finally:
        env.close()
    pitch_at, roll_at = (int(t / run.step_dt) for t in TILT_READ_S)
    return float(np.rad2deg(run.infos["pitch"][pitch_at])), float(np.rad2deg(run.infos["roll"][roll_at])), run


#: Section 3.2's hand push (Fig. 10): the standing robot, pushed from about 3 s to 8.2 s. The paper gives no force;
#: 20 N down on the trunk's centre (a firm hand, 0.8 of the robot's weight) is a fill-in.
PUSH = (3.0, 5.2, (0.0, 0.0, -20.0))
#: The CPG and reflex outputs set to zero, as the paper does for the push: the servos hold the standing posture.
OUTPUTS_OFF = (("hip_amplitude", 0.0), ("knee_amplitude", 0.0), ("vestibular_gain", 0.0))
#: Length of a push run (s): the push, then as long again as the paper's recovery stage (iii) to read the posture.
PUSH_RUN_S = 12.0


def push_run(compliant: bool = True, **kwargs: Any) -> Rollout:
    """Section 3.2's experiment: the standing robot under :data:`PUSH`, with compliant or stiff servos.

    ``compliant=False`` is the paper's comparison, the "highly stiff position control" (the env's keyword);
    ``kwargs`` go to ``gym.make``.
    """
    return preset_run(
        ENV_ID, PUSH_RUN_S, values=OUTPUTS_OFF, record=("joint_positions",), push=PUSH, compliant=compliant, **kwargs
    )


def push_deflection_deg(run: Rollout) -> tuple[float, float]:
    """The largest joint deflection (deg) at the end of the push and after it, from the posture before it.

    Joint means over the push's last second and over the run's last second, each against the second before the
    push starts; the largest over the twelve joints.
    """
    start, duration, _ = PUSH
    angles = np.rad2deg(run.infos["joint_positions"])

    def mean_over(t0: float, t1: float) -> np.ndarray:
        return angles[int(round(t0 / run.step_dt)) : int(round(t1 / run.step_dt))].mean(axis=0)

    before = mean_over(start - 1.0, start)
    pushed = mean_over(start + duration - 1.0, start + duration)
    after = mean_over(run.duration - 1.0, run.duration)
    return float(np.abs(pushed - before).max()), float(np.abs(after - before).max())
