"""How firmly the ML-CPG preset trots: python scripts/mlcpg_neighbourhood.py (~1 minute on 2 cores).

The paper's Table 1 is not public, so the preset's values (``bioloco_gym.presets.mlcpg``) are fill-ins from a random
search (model card, "How the fill-ins were chosen"). A trot that holds only at the chosen point would say little
about the model; this script runs the flat-ground claim (30 s, gait over the last 10 s) at 40 random points within
+-20 % of every preset value (the postural gain left at the paper's 0.4; seed 0 of the foot sensor noise) and on
the paper's hill with and without the reflex at the preset, and prints how many trot and how far each got.
Numbers go on the model card (envs_assets/mlcpg_quadruped/README.md).
"""

from __future__ import annotations

from collections import Counter
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from bioloco_gym.claims.mlcpg import hill_run, mlcpg_run, speed
from bioloco_gym.claims.runs import furthest_x
from bioloco_gym.presets.mlcpg import MLCPG_LIU_2018

#: Preset values the neighbourhood moves (the postural gain is the paper's own).
MOVED = [name for name in MLCPG_LIU_2018.values if name != "postural_gain"]


def neighbour(index: int) -> tuple[tuple[str, float], ...]:
    """The preset with every moved value scaled by a factor in [0.8, 1.2] (index 0: the preset itself)."""
    rng = np.random.default_rng(index)
    scale = np.ones(len(MOVED)) if index == 0 else rng.uniform(0.8, 1.2, len(MOVED))
    return tuple((name, float(MLCPG_LIU_2018.values[name] * s)) for name, s in zip(MOVED, scale, strict=True))


def flat_gait(index: int) -> tuple[int, str, float]:
    run, gait = mlcpg_run(0, seconds=30.0, values=neighbour(index))
    return index, "fell" if run.fallen else gait.label, speed(run, 10.0)


def hill(args: tuple[int, bool]) -> tuple[int, bool, float, float]:
    seed, reflex = args
    run = hill_run(seed, postural_reflex=reflex)
    return seed, reflex, furthest_x(run), run.duration


if __name__ == "__main__":
    with ProcessPoolExecutor(2) as pool:
        flat = list(pool.map(flat_gait, range(41)))
        hills = list(pool.map(hill, [(s, r) for r in (True, False) for s in range(4)]))
    print(f"preset: {flat[0][1]}, {flat[0][2]:.3f} m/s")
    labels = Counter(label for _, label, _ in flat[1:])
    trotting = [v for _, label, v in flat[1:] if label == "trot"]
    print(f"40 neighbours within +-20 %: {dict(labels)}; trotting at {min(trotting):.3f}-{max(trotting):.3f} m/s")
    for seed, reflex, x, duration in hills:
        print(f"hill, seed {seed}, reflex {'on ' if reflex else 'off'}: furthest x {x:.2f} m, ran {duration:.1f} s")
