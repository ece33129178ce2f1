"""Which quadruped bodies pronk without feedback, and do they pace with it: python scripts/pneumatic_body_search.py.

About 10 minutes on 2 cores. The paper leaves the leg mechanics open (moment arms, joint damping and stops, the
strings' stiffness and sag, the valves' filling time), and with the model card's body the feet do not pronk without
feedback: the hind feet touch down ~0.3 cycles after the fore feet (``scripts/pneumatic_diagnosis.py``). The
network and the preset stay as they are; the body varies:

1. a random search (seed 0) over those parameters, one value for all four legs each: per body the footfalls of a
   20 s run without feedback on the 1.0 m/s belt (the test's pronk run): the largest distance of a foot from the
   first one's phase (cycles; a pronk is <= 0.1) and the footfall cycle against the CPG's own;
2. for the bodies that come closest to a pronk, the test's pace run: feedback on, 0.75 m/s, 30 s, seeds 0 and 1.

Numbers go on the model card (envs_assets/pneumatic_quadruped/README.md, "Body search").

``python scripts/pneumatic_body_search.py keeps_up`` (thirty-sixth session, ~3 minutes with the ``fast`` extra): 400
bodies drawn from the same ranges (seed 36), each with the pronk run and the pace run (seed 0), and whether the legs
keep up with the belt in them: the strings' mean fore-aft pull (``claims.pneumatic.tow_share``) within 3 % of the
weight, as on the paper's treadmill run at the robot's speed (model card, "Towed by its strings").

``python scripts/pneumatic_body_search.py tow_free`` (thirty-sixth session, ~6 minutes with the ``fast`` extra): the
search on strings that cannot tow (``PneumaticTorso.anchors_follow``: the robot runs at its own speed over the belt),
with the two-joint muscles' middle-arm ratio and the motor map drawn too. First 400 bodies from the wide ranges (seed
37); then 150 bodies within +-30 % of each body that paces forward faster than 0.4 m/s, its values rounded to three
decimals (seeds 40, 41, ...). The
fastest of the second stage that paces stride by stride, rounded, is ``pneumatic_model.TOW_FREE_DESIGN``.

``python scripts/pneumatic_body_search.py tow_free_gain`` (thirty-seventh session, ~3.5 minutes with the ``fast``
extra): on ``TOW_FREE_DESIGN`` a feedback gain large enough to lengthen the CPG cycle loses the pace
(``scripts/pneumatic_lever_scans.py tow_free_gain``). Is there a body near it where both hold? 400 bodies within
+-30 % of it, on the trolley, with the hind legs' damping and arm over the fore legs' and the gain w drawn too (seed
70): the pace run (seed 0); for each that paces with the CPG cycle >= 10 % over its own, the pronk run.

``python scripts/pneumatic_body_search.py tow_free_swing`` (thirty-eighth session, ~20 minutes with the ``fast``
extra): ``TOW_FREE_DESIGN``'s fore feet drag through their swing (0.3-1.5 mm over the belt,
``claims.pneumatic.swing_height``), so the pace that its switches read is the hind legs'. Was that the search's pick
or the family's? The ``tow_free`` search again (the same bodies and seeds), each run read for every foot's swing
(``SWING_CLEARANCE_M``): of the pacers and the pronkers, which lift every foot clear of the belt, and which of those
also run forward. Third stage: each second-stage body that paces forward with every foot swinging, over seeds 0-7 x
the in-phase and a perturbed CPG start, the weak and the strong network (``claims.pneumatic.STRINGS_RUNS``): does it
pace on four stepping legs, and does the strong network fail there?
"""

from __future__ import annotations

import math
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np
from body_search import Ranges, random_bodies, within

from bioloco_gym.analysis.criteria import is_pace, is_pronk
from bioloco_gym.analysis.gait import circular_distance
from bioloco_gym.claims.pneumatic import (
    OWN_CYCLE_S,
    STRINGS_RUNS,
    SWING_CLEARANCE_M,
    PaceRun,
    cpg_cycle_s,
    lift_above_hanging_and_feet_share,
    pneumatic_run,
    steady_pace_run,
    swing_height,
    tow_share,
)
from bioloco_gym.envs.pneumatic_model import TOW_FREE_DESIGN, PneumaticDesign, PneumaticLeg

#: Search ranges: (low, high, log-uniform) per parameter.
RANGES: Ranges = {
    "moment_arm": (0.008, 0.03, True),
    "damping": (0.05, 1.0, True),
    "stop_time_constant": (0.02, 0.2, True),
    "joint_range_deg": (25.0, 45.0, False),
    "string_stiffness": (150.0, 1000.0, True),
    "string_sag": (0.03, 0.12, False),
    "fill_tau_s": (0.02, 0.06, False),
}
SAMPLES = 120
#: How many of the bodies closest to a pronk get the pace runs.
PACE_CHECKED = 8


def design_from(p: dict[str, float]) -> PneumaticDesign:
    """A body with the given search parameters (the same for fore and hind legs unless a hind ratio is given), the
    rest the model card's.

    ``biarticular_middle_ratio``, ``hind_arm_ratio`` and ``hind_damping_ratio`` (the hind legs' moment arm and damping
    over the fore legs') are optional (``scripts/pneumatic_alignment_search.py`` draws them); the other seven are
    required."""
    base = PneumaticDesign()

    def leg(described: PneumaticLeg, arm_scale: float = 1.0, damping_scale: float = 1.0) -> PneumaticLeg:
        return replace(
            described,
            moment_arm=p["moment_arm"] * arm_scale,
            damping=p["damping"] * damping_scale,
            stop_time_constant=p["stop_time_constant"],
            joint_range=math.radians(p["joint_range_deg"]),
            biarticular_middle_ratio=p.get("biarticular_middle_ratio", described.biarticular_middle_ratio),
        )

    return replace(
        base,
        fore=leg(base.fore),
        hind=leg(base.hind, p.get("hind_arm_ratio", 1.0), p.get("hind_damping_ratio", 1.0)),
        torso=replace(base.torso, string_stiffness=p["string_stiffness"], string_sag=p["string_sag"]),
        muscle=replace(base.muscle, fill_tau_s=p["fill_tau_s"]),
    )


def search_values(design: PneumaticDesign) -> dict[str, float]:
    """The seven required values of :func:`design_from` that give ``design`` (its fore legs' where fore and hind
    differ), plus its two-joint middle-arm ratio: the inverse of :func:`design_from` for a body it can build."""
    leg = design.fore
    return {
        "moment_arm": leg.moment_arm,
        "damping": leg.damping,
        "stop_time_constant": leg.stop_time_constant,
        "joint_range_deg": math.degrees(leg.joint_range),
        "string_stiffness": design.torso.string_stiffness,
        "string_sag": design.torso.string_sag,
        "fill_tau_s": design.muscle.fill_tau_s,
        "biarticular_middle_ratio": leg.biarticular_middle_ratio,
    }


def pronk_run(p: dict[str, float], motor_map: str = "fill_in") -> tuple[float, float, bool]:
    """Without feedback, 1.0 m/s: (largest footfall distance from LF in cycles, footfall cycle / CPG cycle, fell)."""
    run, report = pneumatic_run(feedback=False, belt_speed=1.0, design=design_from(p), motor_map=motor_map)
    phases = np.asarray(report.relative_phase)
    spread = float(max(circular_distance(x, 0.0) for x in phases)) if not np.isnan(phases).any() else float("nan")
    return spread, report.period / OWN_CYCLE_S, run.fallen


def pace_runs(p: dict[str, float]) -> int:
    """Of seeds 0 and 1, how many pace (feet) for 30 s without a fall with feedback on the 0.75 m/s belt."""
    paced = 0
    for seed in (0, 1):
        run, report = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, design=design_from(p))
        paced += int(is_pace(report) and not run.fallen)
    return paced


#: Within how much of the weight the strings' mean fore-aft pull counts as the legs keeping up with the belt.
KEEPS_UP = 0.03


def pronk_and_pace(design: PneumaticDesign, motor_map: str = "fill_in") -> dict[str, float | bool | str]:
    """One body's pronk run (no feedback, 1.0 m/s, 20 s) and pace run (feedback, 0.75 m/s, 30 s), seed 0.

    The gaits by the issue's criteria (no fall), the pace run's stride label, and per run the strings' tow (share of
    the weight), with the pace run's speed over the belt and weight on the feet over its last 10 s, and per run how
    high the lowest fore and the lowest hind foot swing (``claims.pneumatic.swing_height``).
    """
    unfed, pronk = pneumatic_run(feedback=False, belt_speed=1.0, design=design, motor_map=motor_map)
    fed, pace = pneumatic_run(seconds=30.0, feedback=True, belt_speed=0.75, design=design, motor_map=motor_map)
    swing_pronk, swing_pace = swing_height(unfed), swing_height(fed)
    return {
        "pronk": bool(is_pronk(pronk) and not unfed.fallen),
        "pace": bool(is_pace(pace) and not fed.fallen),
        "pace_label": pace.label,
        "fell": bool(unfed.fallen or fed.fallen),
        "tow_pronk": tow_share(unfed),
        "tow_pace": tow_share(fed),
        "feet_share": lift_above_hanging_and_feet_share(fed, design)[1],
        "speed": float(np.mean(fed.x_velocity[-int(10.0 / fed.step_dt) :])),
        # The lowest swing of a fore and of a hind foot in each run (NaN: a leg without a CPG rhythm to time).
        "fore_swing_pronk": float(np.min(swing_pronk[:2])),
        "hind_swing_pronk": float(np.min(swing_pronk[2:])),
        "fore_swing_pace": float(np.min(swing_pace[:2])),
        "hind_swing_pace": float(np.min(swing_pace[2:])),
    }


def drawn_motor_map(p: dict[str, float]) -> str:
    """The motor map a drawn parameter set names (a search that draws no ``synergy`` keeps the fill-in)."""
    return "paper_touchdown" if p.get("synergy", 0.0) >= 0.5 else "fill_in"


def keeps_up_runs(p: dict[str, float]) -> dict[str, float | bool | str]:
    """:func:`pronk_and_pace` of one body of the ``keeps_up`` search."""
    return pronk_and_pace(design_from(p))


def keeps_up_search(samples: int = 400) -> None:
    """The ``keeps_up`` search (see the module docstring)."""
    bodies = random_bodies(RANGES, samples, np.random.default_rng(36))
    with ProcessPoolExecutor(2) as pool:
        runs = list(pool.map(keeps_up_runs, bodies, chunksize=4))
    standing = [r for r in runs if not r["fell"]]
    pronk = [r for r in standing if r["pronk"]]
    pace = [r for r in standing if r["pace"]]
    both = [r for r in pace if r["pronk"]]

    def keeping_up(rs: list[dict[str, float | bool | str]], key: str) -> int:
        return sum(abs(float(r[key])) < KEEPS_UP for r in rs)

    print(f"{samples} random bodies (seed 36): {len(standing)} run both runs without a fall")
    print(f"  pronk without feedback (1.0 m/s): {len(pronk)}, the legs keeping up in {keeping_up(pronk, 'tow_pronk')}")
    print(f"  pace with feedback (0.75 m/s): {len(pace)}, the legs keeping up in {keeping_up(pace, 'tow_pace')}")
    print(
        f"  both: {len(both)}, the legs keeping up in both runs in "
        f"{sum(abs(float(r['tow_pronk'])) < KEEPS_UP and abs(float(r['tow_pace'])) < KEEPS_UP for r in both)}"
    )
    tows = ", ".join(f"{float(r['tow_pace']):+.3f}" for r in sorted(pace, key=lambda r: float(r["tow_pace"])))
    print(f"  the pacers' tow (share of the weight): {tows}")
    for r, body in zip(runs, bodies, strict=True):
        if r in pace and abs(float(r["tow_pace"])) < KEEPS_UP:
            values = ", ".join(f"{k} {v:.3g}" for k, v in body.items())
            print(
                f"  a pacer that keeps up: {values}; stride label {r['pace_label']}, feet {float(r['feet_share']):.2f}"
            )


#: The ``tow_free`` search's ranges: the body search's, the two-joint middle-arm ratio and the motor map (``synergy``
#: >= 0.5: the seed's touch-down synergy).
TOW_FREE_RANGES: Ranges = {**RANGES, "biarticular_middle_ratio": (0.2, 1.0, False), "synergy": (0.0, 1.0, False)}
#: How fast over the belt (m/s) a tow-free pacer must run to seed the second stage.
FORWARD = 0.4


def on_the_trolley(p: dict[str, float]) -> PneumaticDesign:
    """The body of ``p`` (:func:`design_from`) with its strings on the trolley (they cannot tow)."""
    design = design_from(p)
    return replace(design, torso=replace(design.torso, anchors_follow=True))


def tow_free_runs(p: dict[str, float]) -> dict[str, float | bool | str]:
    """:func:`pronk_and_pace` of one body of the ``tow_free`` search, on strings that cannot tow."""
    return pronk_and_pace(on_the_trolley(p), drawn_motor_map(p))


def tow_free_search() -> None:
    """The ``tow_free`` search (see the module docstring)."""
    with ProcessPoolExecutor(2) as pool:
        wide = random_bodies(TOW_FREE_RANGES, 400, np.random.default_rng(37))
        runs = list(pool.map(tow_free_runs, wide, chunksize=4))
        standing = [r for r in runs if not r["fell"]]
        print(
            f"400 bodies on strings that cannot tow (seed 37): {len(standing)} stand, "
            f"{sum(bool(r['pronk']) for r in standing)} pronk, {sum(bool(r['pace']) for r in standing)} pace, "
            f"{sum(bool(r['pronk'] and r['pace']) for r in standing)} both"
        )
        forward = [b for b, r in zip(wide, runs, strict=True) if r["pace"] and float(r["speed"]) > FORWARD]
        near: list[dict[str, float]] = []
        for i, found in enumerate(forward):
            body = {k: round(v, 3) for k, v in found.items()}  # as the first stage printed them
            drawn = random_bodies(
                within({k: v for k, v in body.items() if k != "synergy"}, 0.3), 150, np.random.default_rng(40 + i)
            )
            near += [{**b, "synergy": body["synergy"]} for b in drawn]
        near_runs = list(pool.map(tow_free_runs, near, chunksize=4))
    steady = [(b, r) for b, r in zip(near, near_runs, strict=True) if r["pace"] and r["pace_label"] == "pace"]
    print(
        f"{len(forward)} pace forward faster than {FORWARD} m/s; {len(near)} bodies within +-30 % of them: "
        f"{sum(bool(r['pace']) for r in near_runs)} pace, {len(steady)} stride by stride, "
        f"{sum(bool(r['pronk']) for r in near_runs)} pronk, "
        f"{sum(bool(r['pronk'] and r['pace']) for r in near_runs)} both"
    )
    body, run = max(steady, key=lambda item: float(item[1]["speed"]))
    values = ", ".join(f"{k} {v:.4g}" for k, v in body.items())
    print(f"the fastest steady pacer ({float(run['speed']):.2f} m/s): {values}")


def swings(run: dict[str, float | bool | str], gait: str) -> bool:
    """Whether every foot of a :func:`pronk_and_pace` run (``gait``: "pronk" or "pace") swings clear of the belt."""
    return min(float(run[f"fore_swing_{gait}"]), float(run[f"hind_swing_{gait}"])) > SWING_CLEARANCE_M


def stepping_pace(p: dict[str, float], coupling: str, seed: int, start: str) -> PaceRun:
    """One pace run of a ``tow_free`` body on the trolley (the ``tow_free_swing`` third stage): ``coupling`` and the
    CPG ``start`` as in ``claims.pneumatic.steady_pace_run``, the body's drawn motor map."""
    return steady_pace_run(on_the_trolley(p), coupling, seed, start, motor_map=drawn_motor_map(p))


def tow_free_swing_search() -> None:
    """The ``tow_free_swing`` search (see the module docstring)."""

    def counts(runs: list[dict[str, float | bool | str]]) -> str:
        standing = [r for r in runs if not r["fell"]]
        pace = [r for r in standing if r["pace"]]
        pace_swinging = [r for r in pace if swings(r, "pace")]
        pronk_swinging = [r for r in standing if r["pronk"] and swings(r, "pronk")]
        return (
            f"{len(standing)} stand; {len(pace)} pace, {sum(swings(r, 'pace') for r in pace)} of them with every foot "
            f"swinging ({sum(r['pace_label'] == 'pace' for r in pace_swinging)} stride by stride, "
            f"{sum(float(r['speed']) > FORWARD for r in pace_swinging)} forward faster than {FORWARD} m/s); "
            f"{sum(bool(r['pronk']) for r in standing)} pronk, {len(pronk_swinging)} with every foot swinging; "
            f"both with every foot swinging {sum(swings(r, 'pace') for r in pronk_swinging if r['pace'])}"
        )

    with ProcessPoolExecutor(2) as pool:
        wide = random_bodies(TOW_FREE_RANGES, 400, np.random.default_rng(37))
        runs = list(pool.map(tow_free_runs, wide, chunksize=4))
        print(f"400 bodies on strings that cannot tow (seed 37, the tow_free search's): {counts(runs)}")
        fore = [float(r["fore_swing_pace"]) for r in runs if r["pace"] and not r["fell"]]
        print(f"  the pacers' fore feet swing {min(fore) * 1000:.1f}-{max(fore) * 1000:.1f} mm (lowest fore foot)")
        forward = [b for b, r in zip(wide, runs, strict=True) if r["pace"] and float(r["speed"]) > FORWARD]
        stepping: list[dict[str, float]] = []  # the second stage's forward pacers with every foot swinging
        for i, found in enumerate(forward):  # the tow_free search's second stage, read for the swing too
            body = {k: round(v, 3) for k, v in found.items()}
            print(f"  forward pacer {i + 1}: " + ", ".join(f"{k} {v:.3g}" for k, v in body.items()))
            drawn = random_bodies(
                within({k: v for k, v in body.items() if k != "synergy"}, 0.3), 150, np.random.default_rng(40 + i)
            )
            near_bodies = [{**b, "synergy": body["synergy"]} for b in drawn]
            near = list(pool.map(tow_free_runs, near_bodies, chunksize=4))
            fore = [float(r["fore_swing_pace"]) for r in near if r["pace"] and not r["fell"]]
            print(
                f"  150 bodies within +-30 % of forward pacer {i + 1} (seed {40 + i}): {counts(near)}; their pacers' "
                f"fore feet swing {min(fore) * 1000:.1f}-{max(fore) * 1000:.1f} mm"
            )
            stepping += [
                b
                for b, r in zip(near_bodies, near, strict=True)
                if r["pace"] and not r["fell"] and swings(r, "pace") and float(r["speed"]) > FORWARD
            ]
        # Third stage: do those pace over seeds and CPG starts, and does the strong network fail there?
        print(f"{len(stepping)} forward pacers with every foot swinging; each over seeds 0-7 x two CPG starts:")
        for body in stepping:
            jobs = [(body, coupling, seed, start) for coupling in ("weak", "strong") for seed, start in STRINGS_RUNS]
            out = list(pool.map(stepping_pace, *zip(*jobs, strict=True)))
            weak, strong = out[: len(STRINGS_RUNS)], out[len(STRINGS_RUNS) :]

            def tally(rs: list[PaceRun]) -> str:
                swing, speed = [r.lowest_swing for r in rs], [r.speed for r in rs]
                return (
                    f"{sum(r.stepping for r in rs)} of {len(rs)} pace on four stepping legs "
                    f"({sum(r.stepping and r.label == 'pace' for r in rs)} stride by stride), the lowest "
                    f"foot {min(swing) * 1000:.1f}-{max(swing) * 1000:.1f} mm, {min(speed):.2f}-{max(speed):.2f} m/s"
                )

            print(f"  {', '.join(f'{k} {v:.3g}' for k, v in body.items())}: weak {tally(weak)}; strong {tally(strong)}")


#: The option body's values, as :func:`design_from` reads them (on the trolley: :func:`on_the_trolley`).
TOW_FREE_VALUES = search_values(TOW_FREE_DESIGN)
#: The ``tow_free_gain`` search's ranges: +-30 % of the option body, the hind legs' damping and arm ratios and w.
TOW_FREE_GAIN_RANGES: Ranges = {
    **within(TOW_FREE_VALUES, 0.3),
    "hind_damping_ratio": (0.6, 1.3, False),
    "hind_arm_ratio": (0.8, 1.3, False),
    "w": (0.04, 0.6, True),
}


def gain_pace_run(p: dict[str, float]) -> dict[str, float | bool | str]:
    """The pace run (feedback at ``p["w"]``, 0.75 m/s, 30 s, seed 0) of one ``tow_free_gain`` body on the trolley
    (:func:`design_from` reads the body's values and leaves ``w``)."""
    run, report = pneumatic_run(
        seconds=30.0,
        feedback=True,
        belt_speed=0.75,
        design=on_the_trolley(p),
        values=(("feedback_gain", p["w"]),),
    )
    return {
        "pace": bool(is_pace(report) and not run.fallen),
        "label": report.label,
        "fell": run.fallen,
        "cpg": cpg_cycle_s(run) / OWN_CYCLE_S,
        "speed": float(np.mean(run.x_velocity[-int(10.0 / run.step_dt) :])),
    }


def gain_pronk_run(p: dict[str, float]) -> tuple[bool, float]:
    """The pronk run (no feedback, 1.0 m/s, 20 s) of one ``tow_free_gain`` body: (pronks, footfall / CPG cycle)."""
    run, report = pneumatic_run(feedback=False, belt_speed=1.0, design=on_the_trolley(p))
    return bool(is_pronk(report) and not run.fallen), report.period / OWN_CYCLE_S


def tow_free_gain_search(samples: int = 400) -> None:
    """The ``tow_free_gain`` search (see the module docstring)."""
    bodies = random_bodies(TOW_FREE_GAIN_RANGES, samples, np.random.default_rng(70))
    with ProcessPoolExecutor(2) as pool:
        runs = list(pool.map(gain_pace_run, bodies, chunksize=4))
        longer = [(b, r) for b, r in zip(bodies, runs, strict=True) if r["pace"] and float(r["cpg"]) >= 1.1]
        pronks = list(pool.map(gain_pronk_run, [b for b, _ in longer]))
    steady = sum(bool(r["pace"]) and r["label"] == "pace" for r in runs)
    print(
        f"{samples} bodies near TOW_FREE_DESIGN with w drawn (seed 70): {sum(not r['fell'] for r in runs)} stand, "
        f"{sum(bool(r['pace']) for r in runs)} pace, {steady} stride by stride, {len(longer)} pace with the CPG cycle "
        f">= 10 % over its own"
    )
    for low, high in ((0.04, 0.08), (0.08, 0.15), (0.15, 0.3), (0.3, 0.6)):
        rs = [r for b, r in zip(bodies, runs, strict=True) if low <= b["w"] < high and not r["fell"]]
        cycles = [float(r["cpg"]) for r in rs if math.isfinite(float(r["cpg"]))]  # nan: no CPG rhythm to time
        print(
            f"  w {low}-{high}: {len(rs)} stand, {sum(bool(r['pace']) for r in rs)} pace, CPG cycle "
            f"x{np.median(cycles):.2f} (median; x{min(cycles):.2f}-{max(cycles):.2f}; "
            f"{len(rs) - len(cycles)} without one)"
        )
    for (body, run), (pronk, cycle) in zip(longer, pronks, strict=True):
        print(
            f"  a pacer with a longer cycle: w {body['w']:.3f}, CPG cycle x{float(run['cpg']):.2f}, stride label "
            f"{run['label']}, {float(run['speed']):.2f} m/s; without feedback pronk {pronk} (footfalls x{cycle:.2f})"
        )


#: The named searches (``python scripts/pneumatic_body_search.py NAME``; none: the body search).
SEARCHES = {
    "tow_free_swing": tow_free_swing_search,
    "tow_free_gain": tow_free_gain_search,
    "keeps_up": keeps_up_search,
    "tow_free": tow_free_search,
}


def main() -> None:
    if len(sys.argv) == 2 and sys.argv[1] in SEARCHES:
        SEARCHES[sys.argv[1]]()
        return
    rng = np.random.default_rng(0)
    bodies = random_bodies(RANGES, SAMPLES, rng)
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(pronk_run, bodies))
        standing = [(b, r) for b, r in zip(bodies, results, strict=True) if not r[2] and not np.isnan(r[0])]
        spreads = np.array([r[0] for _, r in standing])
        print(f"{SAMPLES} random bodies, no feedback, 1.0 m/s: {len(standing)} step without a fall")
        for tol in (0.1, 0.15, 0.2, 0.3):
            print(f"  all four feet within {tol} cycles of LF: {int(np.sum(spreads <= tol))}")
        pronks = sum(
            is_pronk(pneumatic_run(feedback=False, belt_speed=1.0, design=design_from(b))[1]) and abs(r[1] - 1.0) <= 0.1
            for b, r in standing
            if r[0] <= 0.1
        )
        print(f"  pronk by the test's criterion (and the footfall cycle within 10 % of the CPG's): {pronks}")
        closest = sorted(standing, key=lambda item: item[1][0])[:PACE_CHECKED]
        paces = list(pool.map(pace_runs, [b for b, _ in closest]))
    print(f"the {PACE_CHECKED} bodies closest to a pronk, with feedback at 0.75 m/s (seeds 0, 1 pacing):")
    for (body, (spread, cycle, _)), paced in zip(closest, paces, strict=True):
        values = ", ".join(f"{k} {v:.3g}" for k, v in body.items())
        print(f"  spread {spread:.2f} cycles, cycle x{cycle:.2f}; pace {paced}/2; {values}")


if __name__ == "__main__":
    main()
