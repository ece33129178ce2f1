"""A fingerprint of every env's trajectory, to show that a refactor changed no number (about a minute).

    python scripts/trajectory_fingerprint.py > before.txt     # on the commit before the change
    python scripts/trajectory_fingerprint.py > after.txt      # with the change
    diff before.txt after.txt                                 # empty: the same numbers bit for bit

For each configuration, the sha256 of the observation, reward and every numeric ``info`` entry of each step (keys in
sorted order, values as float64 bytes) over ``--steps`` env steps from ``reset(seed)``: controller envs under their
``hand_tuned`` preset, body envs under seeded uniform random actions. A refactor that claims "the same trajectories bit
for bit" (CHANGELOG) is checked this way; a change that moves a number by one ulp shows, since a chaotic gait carries
it into every later step. ``--steps`` and ``--only`` (a substring of the configuration's name) narrow the run.
"""

from __future__ import annotations

import argparse
import hashlib
from collections.abc import Mapping
from typing import Any

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS

#: Configurations beside every id's defaults: (name, id, gym.make keywords, reset seed). Each is a keyword whose code
#: path the defaults do not take.
VARIANTS: tuple[tuple[str, str, dict[str, Any], int], ...] = (
    ("lilibot/no_feedback", "BioLoco/Lilibot-v0", {"feedback": False}, 0),
    ("lilibot/random_start_knee_current", "BioLoco/Lilibot-v0",
     {"cpg_init": "random", "grf_source": "knee_current"}, 1),
    ("dacbot/reflex_sensor_failure", "BioLoco/DACBOT-v0", {"controller": "reflex", "sensor_failure_time": 5.0}, 0),
    ("dacbot/belt_change", "BioLoco/DACBOT-v0", {"belt_speed": [(0.0, 0.21), (5.0, 0.37)]}, 0),
    ("pneumatic/no_feedback", "BioLoco/PneumaticQuadruped-v0", {"feedback": False}, 0),
    ("pneumatic/strong", "BioLoco/PneumaticQuadruped-v0", {"coupling": "strong"}, 1),
    ("pneumatic/suspended", "BioLoco/PneumaticQuadruped-v0", {"suspended": True}, 0),
    ("pneumatic/loaded_stance_synergy_perturbed", "BioLoco/PneumaticQuadruped-v0",
     {"design": "loaded_stance", "motor_map": "paper_touchdown", "cpg_init": "perturbed", "belt_speed": 0.75}, 3),
    ("mlcpg/slope", "BioLoco/MLCPGQuadruped-v0", {"terrain": "slope"}, 0),
    ("ubot/course", "BioLoco/UBot-v0", {"terrain": "course"}, 0),
)  # fmt: skip


def _feed(digest: Any, value: Any) -> None:
    if isinstance(value, Mapping):
        for key in sorted(value):
            digest.update(str(key).encode())
            _feed(digest, value[key])
    elif isinstance(value, str):
        digest.update(value.encode())
    else:
        digest.update(np.ascontiguousarray(np.asarray(value, dtype=np.float64)).tobytes())


def fingerprint(env_id: str, kwargs: dict[str, Any], seed: int, steps: int) -> tuple[str, int]:
    """(sha256 hex digest, steps taken) of ``steps`` env steps of ``gym.make(env_id, **kwargs)`` from ``seed``."""
    env = gym.make(env_id, **kwargs)
    obs, info = env.reset(seed=seed)
    digest = hashlib.sha256()
    _feed(digest, obs)
    _feed(digest, info)
    is_body = env_id in BODY_ENVS
    rng = np.random.default_rng(seed)
    preset = None if is_body else bioloco_gym.hand_tuned(env).action
    taken = 0
    while taken < steps:
        action = rng.uniform(-1.0, 1.0, env.action_space.shape) if preset is None else preset
        obs, reward, terminated, truncated, info = env.step(action)
        taken += 1
        for part in (obs, reward, info):
            _feed(digest, part)
        if terminated or truncated:
            break
    env.close()
    return digest.hexdigest(), taken


def configurations() -> list[tuple[str, str, dict[str, Any], int]]:
    """Every registered id on its defaults (seed 0), then :data:`VARIANTS`."""
    return [(env_id, env_id, {}, 0) for env_id in (*CONTROLLER_ENVS, *BODY_ENVS)] + list(VARIANTS)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200, help="env steps per configuration")
    parser.add_argument("--only", default="", help="run the configurations whose name contains this")
    args = parser.parse_args()
    for name, env_id, kwargs, seed in configurations():
        if args.only in name:
            digest, taken = fingerprint(env_id, kwargs, seed, args.steps)
            print(f"{name}  steps={taken}  {digest}")


if __name__ == "__main__":
    main()
