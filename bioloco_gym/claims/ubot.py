"""UBot's claims (seed 003): the trot network, and the reflexes of its course (section V, Table II).

The paper's robot walks a 3.8 m course: a step (crossed by the flexor reflex), uphill and downhill (attitude
adjustment by the pose-sensing neuron), an obstacle (avoided by turning on the infrared sensors), and a blocked path
(deformation, not modelled here). It reports behaviours, not numbers; each claim here is a measured run with its
mechanism switched off beside it. The scenes are :data:`~bioloco_gym.envs.ubot_body.STEP_COURSE`,
:data:`~bioloco_gym.envs.ubot_body.SLOPE_COURSE` and :data:`~bioloco_gym.envs.ubot_body.OBSTACLE_COURSE`, one
feature each, and :data:`~bioloco_gym.envs.ubot_body.COURSE`, the three in a row.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np

from bioloco_gym.analysis.gait import GaitReport
from bioloco_gym.analysis.oscillators import crossing_phase_lags
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.runs import crossed, final_speed, preset_run, time_at_x
from bioloco_gym.envs.ubot_body import COURSE, OBSTACLE_COURSE, SLOPE_COURSE, STEP_COURSE

ENV_ID = "BioLoco/UBot-v0"
#: A run's length: the step, hill and wall scenes take 15-25 s to cross at the trot's speed.
RUN_S = 30.0
#: A run over the hill: it takes 32-36 s with the pose neuron (which slows the climb), 18 s without.
HILL_S = 50.0
#: A run over the whole course: 50 s past the wall where the network gets there.
COURSE_S = 120.0
#: The course's features in order, with the torso x past which each is behind the robot.
COURSE_MARKS = {"step": COURSE["step_end"], "hill": COURSE["flat"], "wall": COURSE["wall"] + 0.3}
#: The gait and the speed are read over the last 10 s (16 strides).
WINDOW_S = 10.0
#: Past this torso x the whole robot is on the step (the hind hips 0.12 m behind the torso's centre, and margin).
STEP_CLEARED_X = STEP_COURSE["face"] + 0.4
#: Past this torso x the robot has got round the wall (its far face is 0.05 m behind the near one).
WALL_CLEARED_X = OBSTACLE_COURSE["face"] + 0.3
#: Runs record the torso's pose and the flexor reflex units' outputs as well as the gait.
RECORD = ("torso_x", "torso_y", "yaw", "pitch", "reflex")
#: The step claim's seeds: where in its stride each foot meets the step's face depends on the oscillators' random
#: start, so the claim is a count over twelve starts.
STEP_SEEDS = tuple(range(12))


def ubot_run(seed: int = 0, seconds: float = RUN_S, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """A run under the preset (``kwargs``: ``gym.make``), with the torso's pose, and its gait over :data:`WINDOW_S`."""
    run = preset_run(ENV_ID, seconds, seed, record=RECORD, **kwargs)
    return run, run.gait(window_s=min(WINDOW_S, 0.5 * run.duration))


def with_and_without(seed: int, terrain: str, mechanism: str, **kwargs: Any) -> tuple[Rollout, Rollout]:
    """Runs on ``terrain`` with the controller keyword ``mechanism`` on and off (the rest as ``kwargs``).

    The hill's runs last :data:`HILL_S` unless ``kwargs`` say otherwise.
    """
    if terrain == "slope":
        kwargs.setdefault("seconds", HILL_S)
    on = ubot_run(seed, terrain=terrain, **kwargs)[0]
    off = ubot_run(seed, terrain=terrain, **{mechanism: False, **kwargs})[0]
    return on, off


def step_runs(*, seeds: Iterable[int] = STEP_SEEDS, **kwargs: Any) -> list[Rollout]:
    """One :data:`RUN_S` run a seed on the step scene under the preset (``kwargs``: ``gym.make``)."""
    return [ubot_run(seed, terrain="step", **kwargs)[0] for seed in seeds]


def onto_the_step(runs: Iterable[Rollout]) -> int:
    """How many of ``runs`` got the whole robot onto the step (the torso past :data:`STEP_CLEARED_X`, no fall)."""
    return sum(crossed(run, STEP_CLEARED_X) for run in runs)


def speed(run: Rollout) -> float:
    """Mean forward speed over the last :data:`WINDOW_S` seconds, m/s."""
    return final_speed(run, WINDOW_S)


def cpg_lags(run: Rollout) -> np.ndarray:
    """Phase lags (cycles) of the RF, LH and RH oscillators' outputs behind LF's, over the last :data:`WINDOW_S`."""
    steps = int(round(WINDOW_S / run.step_dt))
    return crossing_phase_lags(run.cpg[-steps:, :, 0], run.step_dt)[1:]


def ramp_pitch(run: Rollout) -> tuple[float, float]:
    """Mean torso pitch (degrees, nose up +) while the torso is on the ramp up and on the ramp down.

    Only the ramps' middles count (from 0.3 m past a ramp's foot or top to 0.1 m before its end), where the whole
    robot stands on the incline, and not in the last second before a fall (the tipping over). NaN for a ramp the
    robot never reached.
    """
    standing = len(run.infos["torso_x"]) - (int(round(1.0 / run.step_dt)) if run.fallen else 0)  # the tipping
    x = run.infos["torso_x"][:standing]
    nose_up = -np.degrees(run.infos["pitch"][:standing])
    up = (x > SLOPE_COURSE["ramp_up"] + 0.3) & (x < SLOPE_COURSE["plateau"] - 0.1)
    down = (x > SLOPE_COURSE["ramp_down"] + 0.3) & (x < SLOPE_COURSE["flat"] - 0.1)
    return (
        float(nose_up[up].mean()) if up.any() else math.nan,
        float(nose_up[down].mean()) if down.any() else math.nan,
    )


def course_run(seed: int = 0, **kwargs: Any) -> Rollout:
    """A :data:`COURSE_S` run over the ``course`` scene (``kwargs``: ``gym.make``)."""
    return ubot_run(seed, seconds=COURSE_S, terrain="course", **kwargs)[0]


def course_times(run: Rollout) -> dict[str, float]:
    """When the torso got past each feature of the course (:data:`COURSE_MARKS`; s, NaN if it never did)."""
    return {name: time_at_x(run, x) for name, x in COURSE_MARKS.items()}
