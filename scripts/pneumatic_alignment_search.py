"""Bodies whose feet stand in their CPG's extensor phase: python scripts/pneumatic_alignment_search.py [region].

About 10 minutes per region on the seventh session's 2-core machine (near_body_x, whose bodies rarely fall: 52 minutes
on the eighth session's slower one). In the shipped body the legs lag their CPGs by ~0.4 cycles (suspended,
``scripts/pneumatic_diagnosis.py``): the feet are on the belt mostly in the neural flexor phase, where the eq. A5
feedback (foot switch while RG-E leads) cannot act, so it cannot lengthen the stance (the paper: 0.47 -> 0.58 s).
The lag comes from the joint damping, which dominates the muscles' stiffness, and from the valves. This search draws
bodies (the seven values of ``scripts/pneumatic_body_search.py``), the feedback gain w (a fill-in) and the motor map
(the controller's ``motor_map``: the shipped fill-in or the paper's touch-down synergy) at random, and per body
runs the tests' pronk run (no feedback, 1.0 m/s, 20 s) and pace run (feedback, 0.75 m/s, 30 s, seed 0). It reports
how many pronk, pace, have each foot's stance mostly in the RG-E phase (the tests'
``stance_share_in_extensor_phase`` > 0.5) and lengthen the cycle by 10 %, lists the bodies that pace, and runs each
of them again over seeds 0-3 and with the strong network (pace count, roll period, cycles, strong-network failure).

Regions: ``wide`` (seed 5; damping 0.05-1.0, valves 10-60 ms), ``aligned`` (seed 7; damping 0.05-0.4, valves
10-40 ms, where the lag is shorter), ``aligned_biarticular`` (seed 9; as ``aligned``, with the two-joint muscles'
middle-joint arm 0.1-1 x their distal one), ``near_body_x`` (seed 11; every body value within +-15 % of
:data:`BODY_X`, the one body of ``aligned_biarticular`` that pronks, paces and stands in RG-E, with the shipped
fill-in motor map and w 0.05-0.2) and ``near_body_x_fore_hind`` (seed 13, 150 bodies; within +-10 % of
:data:`BODY_X`, the hind legs' moment arm 0.7-1.4 x and damping 0.5-2 x the fore legs', fill-in map, w 0.05-0.2).
``strong_legs`` (seed 15, 160 bodies, tenth session; ~15 minutes): legs strong enough to carry the robot (arms 24-35
mm), the rest drawn as in ``aligned_biarticular`` with damping 0.05-1.0. Each body also reports, from its pace run,
how high the torso runs above its hanging height (paper ~50 mm) and the feet's share of the weight.
``strong_legs_graded`` (seed 17, 160 bodies): as ``strong_legs``, always with the seed's touch-down synergy and with
the load sigmoid's gain k_f drawn in 0.002-0.01, where it grades the load instead of switching.
``near_strong_pronkers`` (seed 19, 120 bodies): around them, each body value between 0.9 x the smallest and 1.1 x the
largest of the three, the synergy, w 0.03-0.2, k_f 0.002-0.05.
``strong_probe`` (about 5 minutes) runs the two bodies of ``strong_legs_graded`` that pronk in RG-E and its one pacer
(:data:`STRONG_PRONKERS`) at three w and two k_f, seeds 0 and 1.
``probe`` (about 3 minutes) looks closer at :data:`NEAR_X_PACER`, the one body of ``near_body_x`` that pronks and
paces: seeds 0-3 at its own w, other w, and stiffer legs (larger moment arms).
Numbers go on the model card ("Legs out of step with their CPGs").
"""

from __future__ import annotations

import sys
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np
import pneumatic_body_search as search
from body_search import Ranges, random_bodies, within
from pneumatic_synergy_search import BodyClaims, feedback_values, preset_w_claims, pronks_at_own_cycle

from bioloco_gym.analysis.criteria import is_pace, is_pronk
from bioloco_gym.claims.pneumatic import (
    OWN_CYCLE_S,
    cpg_cycle_s,
    lift_above_hanging_and_feet_share,
    pneumatic_run,
    roll_period_s,
    stance_share_in_extensor_phase,
)

#: Besides the body's seven values: the feedback gain w and the motor map (< 0.5 fill-in, >= 0.5 paper synergy).
CONTROL: Ranges = {"w": (0.02, 0.3, True), "synergy": (0.0, 1.0, False)}
#: The load sigmoid's gain k_f, drawn only by the regions that name it (the others keep the preset's 0.05, at which
#: the sigmoid saturates; model card, "Feedback gain").
GRADED: Ranges = {"k_f": (0.002, 0.01, True)}


def body_values(p: dict[str, float]) -> dict[str, float]:
    """The body's values of a drawn parameter set (without w, k_f and the motor map)."""
    return {k: v for k, v in p.items() if k not in CONTROL and k not in GRADED}


REGIONS: dict[str, tuple[int, Ranges]] = {
    "wide": (
        5,
        {
            **search.RANGES,
            "moment_arm": (0.008, 0.025, True),
            "string_sag": (0.03, 0.15, False),
            "fill_tau_s": (0.01, 0.06, False),
            **CONTROL,
        },
    ),
    "aligned": (
        7,
        {
            **search.RANGES,
            "moment_arm": (0.008, 0.025, True),
            "damping": (0.05, 0.4, True),
            "string_sag": (0.03, 0.15, False),
            "fill_tau_s": (0.01, 0.04, False),
            **CONTROL,
        },
    ),
    # As "aligned", and the two-joint muscles' middle-joint arm reduced (in stance the biarticular extensor, with
    # equal arms, out-pulls the middle-joint extensor and folds the leg; model card, "Legs out of step").
    "aligned_biarticular": (
        9,
        {
            **search.RANGES,
            "moment_arm": (0.008, 0.025, True),
            "damping": (0.05, 0.4, True),
            "string_sag": (0.03, 0.15, False),
            "fill_tau_s": (0.01, 0.04, False),
            "biarticular_middle_ratio": (0.1, 1.0, False),
            **CONTROL,
        },
    ),
}
#: Draw 80 of region ``aligned_biarticular`` (it drew the paper's synergy and w 0.046): pronk, pace and stance in
#: RG-E. With the fill-in map and w 0.1 (a scratch run, seventh session) the stance stayed in RG-E and the cycle
#: lengthened; region ``near_body_x`` is the systematic check.
BODY_X: dict[str, float] = {
    "moment_arm": 0.010062609171262145,
    "damping": 0.34604031087010995,
    "stop_time_constant": 0.03312416675948673,
    "joint_range_deg": 35.74998134238017,
    "string_stiffness": 999.275909338036,
    "string_sag": 0.047350629871892064,
    "fill_tau_s": 0.017708350507255173,
    "biarticular_middle_ratio": 0.5463745422316509,
}
REGIONS["near_body_x"] = (
    11,
    {**within(BODY_X, 0.15), "w": (0.05, 0.2, True)},
)
#: Draw 391 of region ``near_body_x``: it pronks and paces in seed 0 (cycle x1.09, stance in RG-E 0.66-0.84).
NEAR_X_PACER: dict[str, float] = {
    "moment_arm": 0.011510777418117714,
    "damping": 0.3058512966316832,
    "stop_time_constant": 0.028575496501517948,
    "joint_range_deg": 37.769121559790165,
    "string_stiffness": 1117.9650749597167,
    "string_sag": 0.04155421754476921,
    "fill_tau_s": 0.016632966482999313,
    "biarticular_middle_ratio": 0.5760722663352653,
    "w": 0.12159424805992447,
}
# Legs that can carry the robot (tenth session): with arms of 24 mm and more, every valve open holds the robot off its
# strings (``scripts/pneumatic_diagnosis.py``, "standing on the valves"; the shipped 15 mm legs hold 0.67 of it). The
# other body values, w and the motor map drawn as in "aligned_biarticular", damping as in "wide".
REGIONS["strong_legs"] = (
    15,
    {
        **search.RANGES,
        "moment_arm": (0.024, 0.035, True),
        "string_sag": (0.03, 0.15, False),
        "fill_tau_s": (0.01, 0.06, False),
        "biarticular_middle_ratio": (0.1, 1.0, False),
        **CONTROL,
    },
)
# The same strong legs with the seed's touch-down synergy and a load sigmoid that grades the load (k_f 0.002-0.01): the
# fullest version of the paper's mechanism this model has, a loaded stance held longer by graded feedback.
REGIONS["strong_legs_graded"] = (
    17,
    # (synergy re-inserted last, not overwritten in place: the draw follows the key order, and the search's numbers
    # were drawn in this one)
    {**{k: v for k, v in REGIONS["strong_legs"][1].items() if k != "synergy"}, "synergy": (0.5, 1.0, False), **GRADED},
)
#: Of region ``strong_legs_graded``, the two bodies that pronk with every foot mostly in RG-E (as the paper's Fig. 8)
#: and the one that paces in seed 0, values rounded as the search prints them (``strong_probe`` runs them).
STRONG_PRONKERS: tuple[dict[str, float], ...] = (
    {"moment_arm": 0.0295, "damping": 0.814, "stop_time_constant": 0.0568, "joint_range_deg": 44.8,
     "string_stiffness": 338.0, "string_sag": 0.0425, "fill_tau_s": 0.048, "biarticular_middle_ratio": 0.19},
    {"moment_arm": 0.029, "damping": 0.939, "stop_time_constant": 0.0577, "joint_range_deg": 41.7,
     "string_stiffness": 352.0, "string_sag": 0.052, "fill_tau_s": 0.0558, "biarticular_middle_ratio": 0.204},
    {"moment_arm": 0.0276, "damping": 0.882, "stop_time_constant": 0.0784, "joint_range_deg": 33.8,
     "string_stiffness": 499.0, "string_sag": 0.0456, "fill_tau_s": 0.0451, "biarticular_middle_ratio": 0.234},
)  # fmt: skip
#: Of region ``near_strong_pronkers``, three pacers (seed 0) whose legs carry the body (feet 0.42-0.55 of the weight,
#: torso 53-61 mm above its hanging height) and whose strong network fails, with their drawn w and k_f (the seed's
#: synergy); without feedback the first two keep their fore and hind pairs 0.07-0.08 cycles apart, the third 0.31.
#: Values rounded as the search prints them (with them the third no longer paces in seed 0).
#: ``scripts/pneumatic_lever_scans.py lean`` looks at their roll.
STRONG_PACERS: dict[str, dict[str, float]] = {
    "strong pacer, strings 374 N/m": {"moment_arm": 0.0309, "damping": 0.896, "stop_time_constant": 0.082,
        "joint_range_deg": 34.5, "string_stiffness": 374.0, "string_sag": 0.0385, "fill_tau_s": 0.0462,
        "biarticular_middle_ratio": 0.183, "w": 0.125, "k_f": 0.00264},
    "strong pacer, strings 334 N/m": {"moment_arm": 0.0252, "damping": 0.892, "stop_time_constant": 0.0777,
        "joint_range_deg": 40.6, "string_stiffness": 334.0, "string_sag": 0.0451, "fill_tau_s": 0.051,
        "biarticular_middle_ratio": 0.187, "w": 0.172, "k_f": 0.0471},
    "strong pacer, strings 489 N/m": {"moment_arm": 0.0266, "damping": 0.925, "stop_time_constant": 0.0746,
        "joint_range_deg": 30.8, "string_stiffness": 489.0, "string_sag": 0.045, "fill_tau_s": 0.0479,
        "biarticular_middle_ratio": 0.252, "w": 0.096, "k_f": 0.0465},
}  # fmt: skip
# Around STRONG_PRONKERS: every body value between 0.9 x the three bodies' smallest and 1.1 x their largest, the
# seed's synergy, w 0.03-0.2 and k_f 0.002-0.05 (graded to saturated).
REGIONS["near_strong_pronkers"] = (
    19,
    {
        **{
            k: (0.9 * min(b[k] for b in STRONG_PRONKERS), 1.1 * max(b[k] for b in STRONG_PRONKERS), False)
            for k in STRONG_PRONKERS[0]
        },
        "w": (0.03, 0.2, True),
        "synergy": (0.5, 1.0, False),
        "k_f": (0.002, 0.05, True),
    },
)
SAMPLES = 400
#: Regions drawn with fewer bodies (their runs rarely end early in a fall, so they take longer per body).
SAMPLES_BY_REGION = {
    "near_body_x_fore_hind": 150,
    "strong_legs": 160,
    "strong_legs_graded": 160,
    "near_strong_pronkers": 120,
}
# Around body X (+-10 %), the hind legs' moment arm and damping drawn apart from the fore legs': in the quick bodies
# of near_body_x the hind feet land 0.08-0.31 cycles off their fore feet.
REGIONS["near_body_x_fore_hind"] = (
    13,
    {
        **within(BODY_X, 0.1),
        "hind_arm_ratio": (0.7, 1.4, True),
        "hind_damping_ratio": (0.5, 2.0, True),
        "w": (0.05, 0.2, True),
    },
)


def claims(p: dict[str, float]) -> dict[str, Any]:
    """The pronk run and the seed-0 pace run of one body (and its w and motor map)."""
    motor_map = search.drawn_motor_map(p)
    design = search.design_from(body_values(p))
    run, report = pneumatic_run(feedback=False, belt_speed=1.0, design=design, motor_map=motor_map)
    out: dict[str, Any] = {
        "pronk": pronks_at_own_cycle(run, report),
        "pronk_phases": np.round(report.relative_phase, 2),
        "pronk_stance_in_rg_e": np.round(stance_share_in_extensor_phase(run), 2),
    }
    own_cycle = cpg_cycle_s(run)
    run, report = pneumatic_run(
        seconds=30.0,
        feedback=True,
        belt_speed=0.75,
        design=design,
        motor_map=motor_map,
        values=feedback_values(p["w"], p.get("k_f")),  # k_f only where the region draws it
    )
    out.update(
        fell=run.fallen,
        pace=bool(is_pace(report) and not run.fallen),
        pace_phases=np.round(report.relative_phase, 2),
        pace_stance_in_rg_e=np.round(stance_share_in_extensor_phase(run), 2),
        cycle=report.period / own_cycle,
        lift_and_feet_share=np.round(lift_above_hanging_and_feet_share(run, design), 3),
    )
    return out


def seeds_and_strong_network(p: dict[str, float]) -> BodyClaims:
    """``pneumatic_synergy_search.preset_w_claims`` for a drawn body with its own w and motor map."""
    return preset_w_claims(body_values(p), p["w"], search.drawn_motor_map(p), p.get("k_f"))


def probe_run(moment_arm: float, w: float | None, seed: int) -> str:
    """One run of :data:`NEAR_X_PACER` with its arms at ``moment_arm``: the pronk run (``w`` None) or a pace run."""
    design = search.design_from({**body_values(NEAR_X_PACER), "moment_arm": moment_arm})
    if w is None:
        run, report = pneumatic_run(feedback=False, belt_speed=1.0, design=design)
        return (
            f"arms {moment_arm * 1e3:.1f} mm, no feedback: pronk {is_pronk(report) and not run.fallen}, feet after LF "
            f"{np.round(report.relative_phase, 2)}, footfall cycle {report.period:.3f} s (CPGs {cpg_cycle_s(run):.3f})"
        )
    run, report = pneumatic_run(
        seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, design=design, values=feedback_values(w)
    )
    return (
        f"arms {moment_arm * 1e3:.1f} mm, w {w:.3g}, seed {seed}: fell {run.fallen}, pace {is_pace(report)}, feet "
        f"after LF {np.round(report.relative_phase, 2)}, cycle {report.period:.3f} s, roll period "
        f"{roll_period_s(run):.2f} s, stance in RG-E {np.round(stance_share_in_extensor_phase(run), 2)}"
    )


def probe() -> None:
    """:data:`NEAR_X_PACER` over seeds 0-3 at its own w and at four others, and with stiffer legs (fill-in map)."""
    arm, own_w = NEAR_X_PACER["moment_arm"], NEAR_X_PACER["w"]
    jobs: list[tuple[float, float | None, int]] = [(arm, None, 0)]
    jobs += [(arm, w, seed) for w in (own_w, 0.03, 0.05, 0.08, 0.2) for seed in range(4)]
    for stiffer in (0.013, 0.015, 0.018):
        jobs += [(stiffer, None, 0)] + [(stiffer, w, seed) for w in (0.05, own_w) for seed in range(4)]
    with ProcessPoolExecutor(2) as pool:
        for line in pool.map(probe_run, *zip(*jobs, strict=True)):
            print(line)


def strong_probe_run(body: int, w: float, k_f: float, seed: int) -> str:
    """One pace run (feedback, 0.75 m/s, 30 s, the seed's synergy) of :data:`STRONG_PRONKERS` ``[body]``; its
    footfall cycle over the network's own (the same network in every body)."""
    run, report = pneumatic_run(
        seconds=30.0,
        seed=seed,
        feedback=True,
        belt_speed=0.75,
        design=search.design_from(STRONG_PRONKERS[body]),
        motor_map="paper_touchdown",
        values=feedback_values(w, k_f),
    )
    return (
        f"body {body}, w {w}, k_f {k_f}, seed {seed}: pace {is_pace(report) and not run.fallen}, fell {run.fallen}, "
        f"feet after LF {np.round(report.relative_phase, 2)}, cycle x{report.period / OWN_CYCLE_S:.2f}, "
        f"stance in RG-E {np.round(stance_share_in_extensor_phase(run), 2)}"
    )


def strong_probe() -> None:
    """:data:`STRONG_PRONKERS` at w 0.03 / 0.07 / 0.15 and k_f 0.004 (graded) / 0.05 (saturated), seeds 0 and 1."""
    jobs = [
        (body, w, k_f, seed)
        for body in range(len(STRONG_PRONKERS))
        for w in (0.03, 0.07, 0.15)
        for k_f in (0.004, 0.05)
        for seed in (0, 1)
    ]
    with ProcessPoolExecutor(2) as pool:
        for line in pool.map(strong_probe_run, *zip(*jobs, strict=True)):
            print(line, flush=True)


def described(body: dict[str, float]) -> str:
    """A drawn parameter set as the search prints it (3 significant digits, as :data:`STRONG_PRONKERS` records)."""
    return ", ".join(f"{k} {v:.3g}" for k, v in body.items())


def main() -> None:
    region = sys.argv[1] if len(sys.argv) > 1 else "aligned"
    if region == "probe":
        probe()
        return
    if region == "strong_probe":
        strong_probe()
        return
    if region not in REGIONS:
        raise SystemExit(f"region must be one of {sorted(REGIONS)} or 'probe', got {region!r}")
    seed, ranges = REGIONS[region]
    samples = SAMPLES_BY_REGION.get(region, SAMPLES)
    bodies = random_bodies(ranges, samples, np.random.default_rng(seed))
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(claims, bodies, chunksize=4))
    standing = [r for r in results if not r["fell"]]
    aligned = [r for r in results if min(r["pronk_stance_in_rg_e"]) > 0.5]
    print(f"region {region}: {samples} bodies; {len(standing)} stand through the pace run")
    print(
        f"  pronk {sum(r['pronk'] for r in results)}; pace (seed 0) {sum(r['pace'] for r in standing)}; both "
        f"{sum(r['pronk'] and r['pace'] for r in standing)}"
    )
    print(
        f"  stance mostly in RG-E, every foot: pronk run {len(aligned)} (of them pronk "
        f"{sum(r['pronk'] for r in aligned)}), pace run {sum(min(r['pace_stance_in_rg_e']) > 0.5 for r in standing)}"
    )
    print(
        f"  cycle >= 1.1 x the CPG's own: {sum(r['cycle'] >= 1.1 for r in standing)}, of them pace "
        f"{sum(r['cycle'] >= 1.1 and r['pace'] for r in standing)}"
    )
    carried = [r for r in standing if r["lift_and_feet_share"][1] > 0.5]
    print(
        f"  pace run, feet carry more than half the weight: {len(carried)} (of them pace "
        f"{sum(r['pace'] for r in carried)}); torso 30-70 mm above its hanging height: "
        f"{sum(0.03 <= r['lift_and_feet_share'][0] <= 0.07 for r in standing)}"
    )
    for body, r in zip(bodies, results, strict=True):
        if r["pronk"] and min(r["pronk_stance_in_rg_e"]) > 0.5:
            print(
                f"  pronks in RG-E {r['pronk_stance_in_rg_e']}; pace run: fell {r['fell']}, feet after LF "
                f"{r['pace_phases']}, cycle x{r['cycle']:.2f}; {described(body)}"
            )
    paced = [(body, r) for body, r in zip(bodies, results, strict=True) if r["pace"]]
    for body, r in paced:
        print(
            f"  paces: cycle x{r['cycle']:.2f}, stance in RG-E {r['pace_stance_in_rg_e']}, pronk {r['pronk']} "
            f"(feet after LF {r['pronk_phases']}), torso lift (m) and feet's share {r['lift_and_feet_share']}; "
            f"{described(body)}"
        )
    # The seed-0 pace may be luck: every pacer again over seeds 0-3 and with the strong network.
    pacers = [body for body, _ in paced]
    with ProcessPoolExecutor(2) as pool:
        checks = list(pool.map(seeds_and_strong_network, pacers))
    for body, c in zip(pacers, checks, strict=True):
        print(
            f"  pacer with arms {body['moment_arm']:.3g}, damping {body['damping']:.3g}: pace in {c.paces} of 4 seeds, "
            f"roll at the pace period in {c.rolls}, cycles x{c.cycles}, strong network "
            f"{'fails' if c.strong_fails else 'paces'} (pronk {c.pronk})"
        )


if __name__ == "__main__":
    main()
