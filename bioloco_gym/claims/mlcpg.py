"""The ML-CPG quadruped's claims (seed 001): a flat-ground trot, the torso's limit cycle, the postural reflex.

Section 4: a trot on flat ground from contact-driven Hopfield layers, a stable limit cycle of the torso, and the
postural reflex on a 12 degree hill.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bioloco_gym.analysis.gait import GaitReport, debounce, touchdowns
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.runs import crossed, final_speed, preset_run
from bioloco_gym.envs.mlcpg_body import SLOPE_COURSE

ENV_ID = "BioLoco/MLCPGQuadruped-v0"
#: A run's length: the paper walks for 240 s on flat ground; 60 s (~150 strides) shows the same attractor here.
RUN_S = 60.0
#: The gait and the limit cycle are read over the last 20 s.
WINDOW_S = 20.0
#: The paper's flat-ground speed (section 4.1), m/s.
PAPER_SPEED = 0.15
#: A run on the hill: long enough to cross it at a third of the flat-ground speed (~5 m of course).
HILL_S = 90.0


def mlcpg_run(seed: int = 0, seconds: float = RUN_S, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """A run under the preset (``kwargs``: ``gym.make``), with the torso's roll, pitch and x, and its gait."""
    run = preset_run(ENV_ID, seconds, seed, record=("roll", "pitch", "torso_x"), **kwargs)
    return run, run.gait(window_s=min(WINDOW_S, 0.5 * run.duration))


def speed(run: Rollout, window_s: float = WINDOW_S) -> float:
    """Mean forward speed over the last ``window_s`` seconds, m/s."""
    return final_speed(run, window_s)


def limit_cycle_spread(run: Rollout, window_s: float = WINDOW_S) -> dict[str, float]:
    """How tightly the torso returns to one state each stride (the paper's Fig. 13: a periodic attractor).

    For roll and pitch: the spread (standard deviation) of the angle at the left fore foot's touchdowns over the last
    ``window_s`` seconds, as a share of the angle's peak-to-peak range over the same window. Near 0: every stride
    passes through the same point of the cycle; near 0.3 (a sine's spread at random phases): no cycle.
    """
    contacts = debounce(run.contacts, run.sample_dt, *run.debounce)
    start = len(run.contacts) - int(round(window_s / run.sample_dt))
    lf = touchdowns(contacts)[0]
    steps = (lf[lf >= start] * run.sample_dt / run.step_dt).astype(int)
    steps = steps[steps < len(run.x_velocity)]
    window = slice(len(run.x_velocity) - int(round(window_s / run.step_dt)), None)
    out = {}
    for name in ("roll", "pitch"):
        angle = run.infos[name]
        span = float(np.ptp(angle[window]))
        out[name] = float(np.std(angle[steps]) / span) if span > 0 and len(steps) > 2 else float("nan")
    return out


def hill_run(seed: int = 0, postural_reflex: bool = True, **kwargs: Any) -> Rollout:
    """A :data:`HILL_S` run over the ``slope`` scene's hill, with or without the postural reflex."""
    return mlcpg_run(seed, seconds=HILL_S, terrain="slope", postural_reflex=postural_reflex, **kwargs)[0]


def crossed_the_hill(run: Rollout) -> bool:
    """Whether the torso got past the foot of the ramp down (:data:`SLOPE_COURSE`) without a fall."""
    return crossed(run, SLOPE_COURSE["flat"])
