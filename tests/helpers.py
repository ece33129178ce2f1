"""Shared test helpers: rollouts of the controller envs under their presets, and the paper's trot criterion."""

from __future__ import annotations

import ast
from functools import lru_cache

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.analysis.gait import GaitReport, circular_distance
from bioloco_gym.bench.rollout import Rollout, rollout
from bioloco_gym.policies import HandTunedPolicy

#: Pairs of leg indices.
PAIRS = tuple[tuple[int, int], ...]


@lru_cache(maxsize=128)
def preset_run(
    env_id: str,
    seconds: float,
    seed: int = 0,
    values: tuple[tuple[str, float], ...] = (),
    record: tuple[str, ...] = (),
    **kwargs,
) -> Rollout:
    """A rollout of a controller env under its preset (some parameter ``values`` replaced), cached across tests."""
    env = gym.make(env_id, max_episode_steps=10**6, **kwargs)
    try:
        return rollout(env, preset_policy(env, values), seconds, seed=seed, record=record)
    finally:
        env.close()


def keywords_of(env_id: str) -> list[str]:
    """The keywords ``gym.make(env_id, ...)`` accepts, as its error for an unknown one lists them."""
    try:
        gym.make(env_id, no_such_keyword=1)
    except ValueError as err:
        return ast.literal_eval(str(err).split("valid: ")[1])
    raise AssertionError(f"{env_id} accepted an unknown keyword")


def preset_policy(env: gym.Env, values: tuple[tuple[str, float], ...] = ()) -> HandTunedPolicy:
    """The env's preset (``bioloco_gym.hand_tuned``) with some parameter ``values`` replaced."""
    policy = bioloco_gym.hand_tuned(env)
    if values:
        physical = {**policy.preset.values, **dict(values)}
        policy.action = env.get_wrapper_attr("params").to_action(physical).astype(np.float32)
    return policy


def lilibot_run(seconds: float = 20.0, seed: int = 0, **kwargs) -> tuple[Rollout, GaitReport]:
    run = preset_run("BioLoco/Lilibot-v0", seconds, seed, **kwargs)
    return run, run.gait(window_s=5.0)


def phase_pattern(report: GaitReport, together: PAIRS, apart: PAIRS, tol: float) -> bool:
    """Whether the leg pairs ``together`` touch down within tol cycles and those ``apart`` 0.5 +- tol apart."""
    phases = report.relative_phase
    if np.isnan(phases).any():
        return False
    same = max(circular_distance(phases[i], phases[j]) for i, j in together)
    half = max(abs(circular_distance(phases[i], phases[j]) - 0.5) for i, j in apart)
    return bool(same <= tol and half <= tol)


# Leg indices in the order LF, RF, LH, RH.
LF, RF, LH, RH = range(4)


def is_trot(report: GaitReport, tol: float = 0.12) -> bool:
    """The issue's criterion: diagonals within tol cycles, lateral pairs 0.5 +- tol."""
    return phase_pattern(report, together=((LF, RH), (RF, LH)), apart=((LF, LH), (RF, RH)), tol=tol)


def is_pace(report: GaitReport, tol: float = 0.12) -> bool:
    """Ipsilateral pairs within tol cycles, left and right 0.5 +- tol apart."""
    return phase_pattern(report, together=((LF, LH), (RF, RH)), apart=((LF, RF), (LH, RH)), tol=tol)


def is_pronk(report: GaitReport, tol: float = 0.1) -> bool:
    """The issue's pronk: all four feet touch down within tol cycles of the first."""
    phases = np.asarray(report.relative_phase)
    return bool(not np.isnan(phases).any() and all(circular_distance(p, 0.0) <= tol for p in phases))


def dacbot_run(seconds: float = 60.0, values: tuple[tuple[str, float], ...] = (), **kwargs) -> Rollout:
    """A ``BioLoco/DACBOT-v0`` rollout under its preset, with some parameter ``values`` replaced."""
    record = ("driving", "foot_slip", "foot_contact", "joint_angles_deg")
    return preset_run("BioLoco/DACBOT-v0", seconds, values=values, record=record, **kwargs)


def cpg_hz(run: Rollout, t: float) -> np.ndarray:
    """(2,) DACBOT's CPG frequencies (Hz) at time t (``info["cpg"]``'s third column)."""
    return run.cpg[int(t / run.step_dt) - 1, :, 2]


#: The paper's belt change (section 3.1.2): 0.21 m/s, then 0.37 m/s from 62 s (after a 2 s ramp).
BELT_CHANGE = ((0.0, 0.21), (60.0, 0.21), (62.0, 0.37))


def belt_change_response(run: Rollout) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per CPG, for a run on :data:`BELT_CHANGE`: its frequency (Hz) just before the change, its mean from 10 s after
    the change on (72 s to the end), and that window's peak-to-peak spread over its mean (how well it settled)."""
    slow = cpg_hz(run, 60.0)
    settled = run.cpg[int(72.0 / run.step_dt) :, :, 2]
    mean = settled.mean(axis=0)
    return slow, mean, np.ptp(settled, axis=0) / mean


def leg_load_correlation(**kwargs) -> list[float]:
    """The load-sensor run (``BioLoco/PneumaticQuadruped-v0``, preset, feedback on the 0.75 m/s belt, 20 s; ``kwargs``
    for the env): per leg, the correlation of the leg-load estimate with the foot force over the last 10 s."""
    run = preset_run(
        "BioLoco/PneumaticQuadruped-v0",
        20.0,
        record=("leg_load", "foot_force"),
        feedback=True,
        belt_speed=0.75,
        **kwargs,
    )
    load, force = run.infos["leg_load"][-200:], run.infos["foot_force"][-200:]
    return [float(np.corrcoef(load[:, leg], force[:, leg])[0, 1]) for leg in range(4)]


def pneumatic_run(seconds: float = 20.0, **kwargs) -> tuple[Rollout, GaitReport]:
    """A ``BioLoco/PneumaticQuadruped-v0`` rollout under its preset and its gait over the last 10 s."""
    record = ("roll", "load_feedback", "torso_height", "foot_force")
    run = preset_run("BioLoco/PneumaticQuadruped-v0", seconds, record=record, **kwargs)
    return run, run.gait(window_s=10.0)
