"""The paper's touch-down synergy in the motor map, over random bodies: python scripts/pneumatic_synergy_search.py.

About 3 minutes on 2 cores. The seed (section 3.2, Fig. 10) says that when PF_td bursts, "Mn_1 for the scapula
flexor, M_4 for the shoulder extensor, and M_6 for the two-joint muscle" burst strongly. The shipped fill-in motor
map (``bioloco_gym.neural.two_level_cpg.EXCITATORY``) drives Mn4 from PF_td but Mn6, the two-joint extensor whose
tension is the leg-load estimate, from PF_st and the lift-off neuron PF_lo, which keeps that muscle pressurised
into swing (model card, Status: the estimate runs against the load). This study replaces PF_lo -> Mn6 by the
paper's PF_td -> Mn6 (1.3) and adds PF_td -> Mn1 (1.0) — a variant of the network, patched into this process only,
not a shipped option — and repeats the body search of ``scripts/pneumatic_body_search.py`` (seed 1, 160 bodies):
how many pronk, and for the 12 closest to a pronk whether they pace (seeds 0-1, 30 s, 0.75 m/s), their footfall
cycle and the correlation of the leg-load estimate with the foot force.
"""

from __future__ import annotations

import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import pneumatic_body_search as search  # noqa: E402
from body_search import random_bodies  # noqa: E402
from helpers import is_pace, pneumatic_run, preset_run  # noqa: E402

import bioloco_gym.neural.two_level_cpg as network  # noqa: E402

SYNERGY = {("PF_Td", "Mn1"): 1.0, ("PF_Td", "Mn6"): 1.3}
REMOVED = (("PF_Lo", "Mn6"),)


def use_paper_synergy() -> None:
    """Rewrite the network's excitatory matrix in place (the worker processes fork with it)."""
    edges = {(pre, post): w for pre, post, w in network.EXCITATORY}
    for edge in REMOVED:
        edges.pop(edge)
    for edge, w in SYNERGY.items():
        edges[edge] = edges.get(edge, 0.0) + w
    network._A[:] = network._matrix(tuple((pre, post, w) for (pre, post), w in edges.items()))


def pace_and_load(p: dict[str, float]) -> tuple[list[tuple[bool, float]], list[float]]:
    """(pace?, footfall cycle s) for seeds 0 and 1, and the per-leg load-force correlation (seed 0, 20 s)."""
    design = search.design_from(p)
    paces = []
    for seed in (0, 1):
        run, report = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, design=design)
        paces.append((bool(is_pace(report) and not run.fallen), round(report.period, 3)))
    run = preset_run(
        "BioLoco/PneumaticQuadruped-v0",
        20.0,
        record=("leg_load", "foot_force"),
        feedback=True,
        belt_speed=0.75,
        design=design,
    )
    load, force = run.infos["leg_load"][-200:], run.infos["foot_force"][-200:]
    return paces, [round(float(np.corrcoef(load[:, leg], force[:, leg])[0, 1]), 2) for leg in range(4)]


def main() -> None:
    use_paper_synergy()
    rng = np.random.default_rng(1)
    bodies = random_bodies(search.RANGES, 160, rng)
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(search.pronk_run, bodies))
        stepping = [
            (b, r)
            for b, r in zip(bodies, results, strict=True)
            if not r[2] and not np.isnan(r[0]) and abs(r[1] - 1.0) <= 0.1
        ]
        print(
            f"paper's touch-down synergy, 160 random bodies: {len(stepping)} step at the CPG's cycle without a fall, "
            f"{sum(r[0] <= 0.1 for _, r in stepping)} pronk (all feet within 0.1 cycles)"
        )
        closest = sorted(stepping, key=lambda item: item[1][0])[:12]
        details = list(pool.map(pace_and_load, [b for b, _ in closest]))
    for (body, (spread, _, _)), (paces, correlation) in zip(closest, details, strict=True):
        values = ", ".join(f"{k} {v:.3g}" for k, v in body.items())
        print(f"  spread {spread:.2f}; pace (seed 0, 1) {paces}; load-force correlation {correlation}; {values}")


if __name__ == "__main__":
    main()
