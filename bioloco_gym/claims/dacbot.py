"""DACBOT's claims (seed 002): a reflex network walks on the belt, decoupled AFDC CPGs learn its rhythm and take over.

Runs use the preset ``dacbot_ras2020`` on the 0.21 m/s belt unless stated; gait metrics come from the foot switches
(``info["foot_contact_samples"]``) with DACBOT's contact debounce, CPG frequencies from ``info["cpg"]``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bioloco_gym.analysis.gait import GaitReport, debounce, leading_touchdowns
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.runs import Overrides, preset_run
from bioloco_gym.envs.dacbot_body import HIP_ZERO_DEG

ENV_ID = "BioLoco/DACBOT-v0"
#: The paper's belt speed (section 3.1), m/s.
BELT = 0.21
#: The paper's belt change (section 3.1.2): 0.21 m/s, then 0.37 m/s from 62 s (after a 2 s ramp).
BELT_CHANGE = ((0.0, 0.21), (60.0, 0.21), (62.0, 0.37))
#: A neighbourhood of reflex parameters (motor gain G, AEA threshold Theta_A in deg) around the preset (2.2, 95):
#: the reflex claims must hold across it, not at one tuned point.
NEIGHBOURHOOD = tuple((g, a) for g in (2.1, 2.2, 2.3) for a in (90.0, 95.0, 100.0))
#: Disturbed starts (``reset_noise_scale``, rad and rad/s) and their seeds: DACBOT draws nothing from its seed
#: otherwise, so a claim that must not hang on the exact start is run from these too.
DISTURBANCE = 0.01
DISTURBED_SEEDS = (0, 1, 2, 3)
#: What every DACBOT claim run records beside the default series.
RECORD = ("driving", "foot_slip", "foot_contact", "joint_angles_deg")


def dacbot_run(seconds: float = 60.0, values: Overrides = (), **kwargs: Any) -> Rollout:
    """A ``BioLoco/DACBOT-v0`` run under its preset, some parameter ``values`` replaced (``kwargs``: ``gym.make``)."""
    return preset_run(ENV_ID, seconds, values=values, record=RECORD, **kwargs)


def reflex_belt_gait(belt: float, values: Overrides = (), **kwargs: Any) -> GaitReport:
    """The belt studies' measure (model card, "Belt speed and the body"): the reflex's gait on a ``belt`` m/s belt.

    The reflex alone for 50 s, its gait over 30-50 s; ``values`` replace preset values, ``kwargs`` go to ``gym.make``.
    """
    return dacbot_run(50.0, values, controller="reflex", belt_speed=belt, **kwargs).gait_between(30.0, 50.0)


def start_kwargs(seed: int | None) -> dict[str, Any]:
    """Run keywords of a start: the exact one for None, else :data:`DISTURBANCE` drawn with ``seed``."""
    return {} if seed is None else {"seed": seed, "reset_noise_scale": DISTURBANCE}


def cpg_hz(run: Rollout, t: float) -> np.ndarray:
    """(2,) The CPG frequencies (Hz) after the env step that ends at time ``t`` (s), ``info["cpg"]``'s third column.

    Raises:
        ValueError: for a ``t`` before the first step's end or after the run (an index there would wrap around).
    """
    step = int(t / run.step_dt) - 1
    if not 0 <= step < len(run.cpg):
        raise ValueError(f"t must lie in [{run.step_dt}, {run.duration}] s, the ends of the run's steps; got {t}")
    return run.cpg[step, :, 2]


def stepping_hz(report: GaitReport) -> float:
    """Stepping frequency (Hz) of a gait report: one over its stride period."""
    return 1.0 / report.period


def belt_change_response(run: Rollout) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per CPG, for a run on :data:`BELT_CHANGE`: its frequency before the change, after it, and how well it settled.

    Returns the frequency (Hz) just before the change, its mean from 10 s after the change on (72 s to the end), and
    that window's peak-to-peak spread over its mean.
    """
    slow = cpg_hz(run, 60.0)
    settled = run.cpg[int(72.0 / run.step_dt) :, :, 2]
    mean = settled.mean(axis=0)
    return slow, mean, np.ptp(settled, axis=0) / mean


def speed_over_belt(run: Rollout, seconds: float = 20.0) -> float:
    """Mean forward speed over the belt (m/s, ground speed plus belt speed) during the last ``seconds``.

    The issue's treadmill-relative speed, which the support frame holds at the belt speed (model card, choice 1).
    """
    return float(np.mean(run.x_velocity[-int(seconds / run.step_dt) :]))


def stance_slip(run: Rollout, seconds: float = 20.0) -> float:
    """Mean speed (m/s) of the feet in contact over the belt during the last ``seconds``.

    The support frame fixes the torso over the belt, so walking shows in the feet: a paralysed stance foot is dragged
    at the belt speed, a stepping one moves with the belt part of the time.
    """
    n = int(seconds / run.step_dt)
    return float(np.abs(run.infos["foot_slip"][-n:][run.infos["foot_contact"][-n:]]).mean())


def flight_share(run: Rollout, t0: float = 30.0) -> float:
    """Share of the foot-switch samples after ``t0`` (s) in which neither foot touches the belt.

    The paper: on the 0.37 m/s belt "there were small periods during which the two feet did not touch the ground"
    (section 3.1.2), so its robot walks with its feet on the belt nearly all the time on the slower belt.
    """
    return float((~run.contacts[int(t0 / run.sample_dt) :].any(axis=1)).mean())


def leg_step_hz(run: Rollout, t0: float = 30.0) -> list[float]:
    """Each leg's stride frequency (Hz) after ``t0`` from its own steps.

    Steps are touchdowns with the leg ahead of the hip (hip angle past vertical, from the encoder the robot has),
    so that a trailing foot brushing the belt as it lifts off is not a second step (modelling notes, DACBOT).
    """
    rows = slice(int(t0 / run.sample_dt), None)
    per_step = int(round(run.step_dt / run.sample_dt))
    hips = np.asarray(run.infos["joint_angles_deg"])[:, 0::2]
    forward = np.repeat(hips, per_step, axis=0)[: len(run.contacts)] > HIP_ZERO_DEG
    steps = leading_touchdowns(debounce(run.contacts[rows], run.sample_dt, *run.debounce), forward[rows])
    return [float(1.0 / (np.median(np.diff(e)) * run.sample_dt)) if len(e) > 1 else float("nan") for e in steps]
