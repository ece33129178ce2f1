"""The paper's touch-down synergy in the motor map, over random bodies: python scripts/pneumatic_synergy_search.py.

``python scripts/pneumatic_synergy_search.py near_shipped`` (about 8 minutes) searches around the shipped body instead,
with the feedback gain w drawn too (model card, "The paper's touch-down synergy").

About 12 minutes on 2 cores. The seed (section 3.2, Fig. 10) says that when PF_td bursts, "Mn_1 for the scapula
flexor, M_4 for the shoulder extensor, and M_6 for the two-joint muscle" burst strongly. The shipped fill-in motor
map (``bioloco_gym.neural.two_level_cpg.FILL_IN_MOTOR_MAP``) drives Mn4 from PF_td but Mn6, the two-joint extensor whose
tension is the leg-load estimate, from PF_st and the lift-off neuron PF_lo, which keeps that muscle pressurised
into swing (model card, Status: the estimate runs against the load). This study replaces PF_lo -> Mn6 by the
paper's PF_td -> Mn6 (1.3) and adds PF_td -> Mn1 (1.0) — the controller's ``motor_map="paper_touchdown"`` — and
repeats the body search of ``scripts/pneumatic_body_search.py`` (seed 2, 400 bodies):
how many pronk (the test's criterion and cycle), and for every one that does, the claims it was not selected for:
whether it paces (seeds 0-1, 30 s, 0.75 m/s), its footfall cycle against its CPGs' own (the paper: +23 %), the
correlation of the leg-load estimate with the foot force (the sensor test asks > 0.5), and whether the strong network
fails to hold a steady pace (the paper: it falls). Last, for each body that paces in both seeds, 12 bodies within
+-5 % of it in every parameter: how many pronk, pace in 4 of 4 seeds, keep the roll at the pace period in all four,
and let the strong network fail (the robustness the shipped body has: 15 of 16 pronk and pace).
"""

from __future__ import annotations

import sys
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from typing import NamedTuple

import numpy as np
import pneumatic_body_search as search
from body_search import random_bodies

from bioloco_gym.analysis.criteria import is_pace, is_pronk
from bioloco_gym.analysis.gait import GaitReport
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.pneumatic import (
    OWN_CYCLE_S,
    cpg_cycle_s,
    leg_load_correlation,
    pneumatic_run,
    roll_period_s,
    stance_share_in_extensor_phase,
)
from bioloco_gym.envs.pneumatic_model import PneumaticDesign

#: The seed's touch-down synergy (``bioloco_gym.neural.two_level_cpg.PAPER_TOUCHDOWN_MOTOR_MAP``), every run here.
MAP = "paper_touchdown"


def other_claims(p: dict[str, float]) -> tuple[list[bool], list[float], list[float], bool]:
    """For one body: pace in seeds 0 and 1, their footfall cycles over the CPGs' own cycle, the per-leg load-force
    correlation (seed 0, 20 s) and whether the strong network fails to pace (falls or does not pace, 20 s)."""
    design = search.design_from(p)
    paces, cycles = [], []
    without, _ = pneumatic_run(feedback=False, belt_speed=1.0, design=design, motor_map=MAP)
    for seed in (0, 1):
        run, report = pneumatic_run(
            seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, design=design, motor_map=MAP
        )
        paces.append(bool(is_pace(report) and not run.fallen))
        cycles.append(round(report.period / cpg_cycle_s(without), 3))
    correlation = [round(c, 2) for c in leg_load_correlation(design=design, motor_map=MAP)]
    strong, report = pneumatic_run(feedback=True, belt_speed=0.75, coupling="strong", design=design, motor_map=MAP)
    return paces, cycles, correlation, bool(strong.fallen or not is_pace(report))


def neighbourhood_claims(p: dict[str, float]) -> tuple[bool, int, int, bool]:
    """(pronk, seeds of 4 pacing, seeds whose roll has the pace period, strong network fails) for one body."""
    claims = preset_w_claims(p)
    return claims.pronk, claims.paces, claims.rolls, claims.strong_fails


class BodyClaims(NamedTuple):
    """The claims of one body with one feedback gain and motor map (:func:`design_claims`)."""

    pronk: bool  # no feedback, 1.0 m/s: the test's pronk at the CPGs' own cycle (+-10 %), no fall
    paces: int  # of seeds 0-3, how many pace for 30 s on the 0.75 m/s belt with feedback, no fall
    rolls: int  # of those, how many roll at the pace period (+-10 %)
    cycles: list[float]  # per seed, the footfall cycle over the CPGs' own
    strong_fails: bool  # the strong network falls or does not pace (the paper's result)
    stance_in_rg_e: list[float]  # per leg, the pronk run's stance share in the RG-E phase (> 0.5: aligned)


def pronks_at_own_cycle(run: Rollout, report: GaitReport) -> bool:
    """The tests' pronk (all feet within 0.1 cycles of LF) at the CPGs' own cycle (+-10 %), without a fall."""
    return bool(is_pronk(report) and abs(report.period / OWN_CYCLE_S - 1.0) <= 0.1 and not run.fallen)


def feedback_values(w: float | None = None, k_f: float | None = None) -> tuple[tuple[str, float], ...]:
    """The preset values a run replaces (``pneumatic_run(values=...)``): the feedback gain w and the load sigmoid's
    gain k_f, each only where given."""
    return (() if w is None else (("feedback_gain", w),)) + (() if k_f is None else (("load_gain", k_f),))


def design_claims(
    design: PneumaticDesign, w: float | None = None, motor_map: str = MAP, k_f: float | None = None
) -> BodyClaims:
    """The claims of one body, with the preset's feedback gain or ``w``, the preset's load sigmoid gain or ``k_f``
    (and the synergy unless ``motor_map``)."""
    values = feedback_values(w, k_f)
    run, report = pneumatic_run(feedback=False, belt_speed=1.0, design=design, motor_map=motor_map)
    pronk = pronks_at_own_cycle(run, report)
    stance_in_rg_e = [round(float(s), 2) for s in stance_share_in_extensor_phase(run)]
    own_cycle = cpg_cycle_s(run)
    paces = rolls = 0
    cycles = []
    for seed in range(4):
        run, report = pneumatic_run(
            seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, design=design, motor_map=motor_map, values=values
        )
        paced = bool(is_pace(report) and not run.fallen)
        paces += paced
        rolls += paced and abs(roll_period_s(run) / report.period - 1.0) <= 0.1
        cycles.append(round(report.period / own_cycle, 3))
    strong, report = pneumatic_run(
        feedback=True, belt_speed=0.75, coupling="strong", design=design, motor_map=motor_map, values=values
    )
    return BodyClaims(pronk, paces, rolls, cycles, bool(strong.fallen or not is_pace(report)), stance_in_rg_e)


def preset_w_claims(
    p: dict[str, float], w: float | None = None, motor_map: str = MAP, k_f: float | None = None
) -> BodyClaims:
    """:func:`design_claims` of the body a search draws (``pneumatic_body_search.design_from``)."""
    return design_claims(search.design_from(p), w, motor_map, k_f)


def near_the_shipped_body() -> None:
    """120 bodies within +-20 % of the shipped one (seed 21), w drawn log-uniformly in 0.01-0.08, with the synergy."""
    rng = np.random.default_rng(21)
    shipped = {
        "moment_arm": 0.015,
        "damping": 1.0,
        "stop_time_constant": 0.03,
        "joint_range_deg": 45.0,
        "string_stiffness": 700.0,
        "string_sag": 0.075,
        "fill_tau_s": 0.05,
    }
    bodies, gains = [], []
    for _ in range(120):
        body = {k: v * float(rng.uniform(0.8, 1.2)) for k, v in shipped.items()}
        body["joint_range_deg"] = min(body["joint_range_deg"], 49.0)  # PneumaticLeg needs a range below 90 deg
        bodies.append(body)
        gains.append(float(np.exp(rng.uniform(np.log(0.01), np.log(0.08)))))
    with ProcessPoolExecutor(2) as pool:
        claims = list(pool.map(preset_w_claims, bodies, gains))
    pacers = [(b, w, c) for b, w, c in zip(bodies, gains, claims, strict=True) if c.pronk and c.paces == 4]
    print(
        f"paper's touch-down synergy, 120 bodies within +-20 % of the shipped one, w 0.01-0.08: pronk "
        f"{sum(c.pronk for c in claims)}; pronk and pace in 4 of 4 seeds {len(pacers)}; of these, roll at the pace "
        f"period in all 4 {sum(c.rolls == 4 for *_, c in pacers)}, strong network fails "
        f"{sum(c.strong_fails for *_, c in pacers)}"
    )
    for body, w, c in pacers:
        values = ", ".join(f"{k} {v:.4g}" for k, v in body.items())
        print(
            f"  w {w:.3g}: cycle x{c.cycles}, roll at the pace period in {c.rolls} of 4, strong network "
            f"{'fails' if c.strong_fails else 'paces'}; {values}"
        )


def main() -> None:
    rng = np.random.default_rng(2)
    bodies = random_bodies(search.RANGES, 400, rng)
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(partial(search.pronk_run, motor_map=MAP), bodies))
        pronks = [
            b
            for b, (spread, cycle, fell) in zip(bodies, results, strict=True)
            if not fell and spread <= 0.1 and abs(cycle - 1.0) <= 0.1
        ]
        print(f"paper's touch-down synergy, 400 random bodies: {len(pronks)} pronk at the CPG's cycle")
        details = list(pool.map(other_claims, pronks))
    both = [d for d in details if all(d[0])]
    print(
        f"  of these, pace in seeds 0 and 1: {len(both)}; strong network fails: {sum(d[3] for d in details)}; "
        f"load-force correlation > 0 on every leg: {sum(min(d[2]) > 0 for d in details)}, > 0.5: "
        f"{sum(min(d[2]) > 0.5 for d in details)}; cycle >= 1.1 x the CPG's in both seeds: "
        f"{sum(min(d[1]) >= 1.1 for d in details)}"
    )
    for body, (paces, cycles, correlation, strong_fails) in zip(pronks, details, strict=True):
        values = ", ".join(f"{k} {v:.3g}" for k, v in body.items())
        print(
            f"  pace {paces}, cycle x{cycles}, load-force {correlation}, strong network "
            f"{'fails' if strong_fails else 'paces'}; {values}"
        )
    pacers = [b for b, d in zip(pronks, details, strict=True) if all(d[0])]
    with ProcessPoolExecutor(2) as pool:
        for body in pacers:
            near = [{k: v * float(rng.uniform(0.95, 1.05)) for k, v in body.items()} for _ in range(12)]
            claims = list(pool.map(neighbourhood_claims, near))
            pronk, pace, roll, strong = (
                sum(c[0] for c in claims),
                sum(c[1] == 4 for c in claims),
                sum(c[2] == 4 for c in claims),
                sum(c[3] for c in claims),
            )
            print(
                f"  12 bodies within +-5 % of the pacer with arms {body['moment_arm']:.3g}: pronk {pronk}, pace in "
                f"4 of 4 seeds {pace}, roll at the pace period in all 4 {roll}, strong network fails {strong}"
            )


if __name__ == "__main__":
    if sys.argv[1:] == ["near_shipped"]:
        near_the_shipped_body()
    else:
        main()
