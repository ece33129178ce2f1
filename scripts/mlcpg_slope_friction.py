"""Does foot friction separate the ML-CPG hill runs with and without the reflex? python scripts/mlcpg_slope_friction.py
(about 1.5 minutes).

The seed's Experiment 1 fails by slipping ("with the increasing slope inclination, the phenomenon of slippage often
occurs"), and its reflex gives "a posture where its head is lower ... to counteract slipping". The model's feet grip
with friction 1.0 (model card, MuJoCo settings), and without the reflex the robot crosses the hill. This script runs
the paper's hill (90 s, seeds 0-3, preset ``mlcpg_liu2018``, k_p 0.4) with and without the reflex at lower sliding
friction: every geom's (a contact takes the larger of its pair's, so feet and ground alike). It prints each run's
furthest torso position (m; the ramp up starts at 1.0 m, the plateau at 2.47 m, the flat beyond the hill at
4.93 m), F for a fall, * for a crossing. Numbers go on the model card (envs_assets/mlcpg_quadruped/README.md).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.bench.rollout import rollout
from bioloco_gym.claims.mlcpg import HILL_S, SLOPE_COURSE
from bioloco_gym.claims.runs import crossed, furthest_x
from bioloco_gym.envs.base import body_of

FRICTIONS = (1.0, 0.8, 0.6, 0.5, 0.4, 0.3)
SEEDS = (0, 1, 2, 3)


def hill_reach(seed: int, postural_reflex: bool, friction: float) -> str:
    """Furthest torso x of one hill run, with F for a fall and * for a crossing."""
    env = gym.make(
        "BioLoco/MLCPGQuadruped-v0", terrain="slope", postural_reflex=postural_reflex, max_episode_steps=10**6
    )
    sliding = body_of(env).model.geom_friction
    sliding[:, 0] = np.where(sliding[:, 0] > 0.0, friction, 0.0)
    run = rollout(env, bioloco_gym.hand_tuned(env), HILL_S, seed=seed, record=("torso_x",))
    env.close()
    marks = ("F" if run.fallen else "") + ("*" if crossed(run, SLOPE_COURSE["flat"]) else "")
    return f"{furthest_x(run):.2f}{marks}"


def main() -> None:
    for friction in FRICTIONS:
        reflex = ", ".join(hill_reach(seed, True, friction) for seed in SEEDS)
        plain = ", ".join(hill_reach(seed, False, friction) for seed in SEEDS)
        print(f"friction {friction}: with the reflex {reflex}; without it {plain}", flush=True)


if __name__ == "__main__":
    main()
