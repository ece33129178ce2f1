"""Which DACBOT bodies let the reflex cadence follow the belt: python scripts/dacbot_body_search.py (~4 minutes).

The paper gives DACBOT's size and mass but not its motors or how much of its weight the support frame carries, and
with the model card's body the cadence does not rise with the belt (``scripts/dacbot_diagnosis.py``). This script
asks how common a rising cadence is among plausible bodies, with the network and the preset unchanged:

1. a random search (seed 0) over the free body parameters of :class:`~bioloco_gym.envs.dacbot_model.DacbotDesign`:
   hip and knee motors (free speed, stall torque, each pair drawn on its own), the frame's fore-aft, up-down and
   pitch springs and how far above the standing height its up-down spring is relaxed (how much weight it carries);
   for each body the reflex's stride frequency on the 0.21 and the 0.37 m/s belt (50 s runs, gait over 30-50 s),
   and the share of the bodies that walk alternating on both belts whose cadence rises by more than 5 %, by frame lift
   and by how much of the time both feet are off the slower belt (the paper's robot walks with its feet on it);
2. the searched body :data:`~bioloco_gym.envs.dacbot_model.BELT_ADAPTIVE_DESIGN` under the adaptive controller on
   the paper's belt change (the run of ``test_faster_belt_raises_the_cpg_frequency_within_10_s``), and the same for
   bodies within +-10 % of it in every parameter: how often the CPG frequency rises by 5 % and settles within 2 %.

``python scripts/dacbot_body_search.py slow_hips`` (twenty-fourth session, ~30 s) runs instead a grid of hips slower
than the search's (:data:`SLOW_HIP_SPEEDS` x :data:`SLOW_HIP_TORQUES`, the model card body otherwise): at or below
the ~1 rad/s at which the 0.21 m/s belt would carry a stance leg, does the belt set the stance and so the cadence?
``... fast_knees`` (twenty-fourth session, ~3 minutes) searches slow to middling hips with fast knees and the AEA
threshold (:data:`FAST_KNEE_RANGES`) on the model card's frame, which lifts nothing: does a cadence that follows the
belt need flight there too? ``... damped_frame`` (~3 minutes) draws the frame's up-down damping as well; ``... soles``
(twenty-fifth session, ~12 minutes) runs the ``fast_knees`` bodies on damped rubber soles (:data:`SOLES`, the feet's
contact ``solref``) instead, and the largest riser and its neighbours under the adaptive controller; ``...
soles_preset`` (twenty-ninth session, ~8 minutes) the same on the first sole at the preset's Theta_A, 400 bodies, and
every riser whose feet stay on the belt under the adaptive controller on the paper's belt change; ``...
touchdown_switch`` (thirtieth session, ~5 minutes) 200 bodies of the first search's ranges, the frame relaxed from 3 cm
below to 3 cm above standing, under a network whose legs change roles at touchdown, as the seed's text has it
(``role_switch="touchdown"``), the adaptive controller on the belt change for the risers whose feet stay on the belt,
and the cadence of the four largest of them over seven belt speeds; ``... knee_threshold`` (thirty-second session,
~1 minute) four of those grounded risers (:data:`GROUNDED_RISERS`) under role switches from the seed's to the lab's
(:data:`SWITCHES`) over six belts, and one's stride geometry: what sets the jump at ~0.25 m/s.

Numbers go on the model card (envs_assets/dacbot/README.md, "Belt speed and the body").
"""

from __future__ import annotations

import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np
from body_search import Ranges, random_bodies
from dacbot_diagnosis import network_cadence, network_rollout, reflex_run, stride_geometry

from bioloco_gym.claims.dacbot import (
    BELT_CHANGE,
    RECORD,
    belt_change_response,
    dacbot_run,
    flight_share,
    reflex_belt_gait,
    stance_slip,
)
from bioloco_gym.envs.dacbot_model import BELT_ADAPTIVE_DESIGN, DacbotDesign
from bioloco_gym.neural.reflex import ReflexParams

#: Search ranges: (low, high, log-uniform) per parameter.
RANGES: Ranges = {
    "hip_speed": (2.5, 8.0, False),
    "hip_torque": (0.25, 1.0, False),
    "knee_speed": (3.0, 12.0, False),
    "knee_torque": (0.3, 1.2, False),
    "frame_x": (50.0, 1000.0, True),
    "frame_z": (50.0, 400.0, True),
    "frame_lift": (0.0, 0.03, False),
    "frame_pitch": (1.0, 30.0, True),
}
LIFT_BANDS = ((0.0, 0.005), (0.005, 0.01), (0.01, 0.02), (0.02, 0.03))
FLIGHT_BANDS = ((0.0, 0.2), (0.2, 0.4), (0.4, 1.0))


def design_from(p: dict[str, float]) -> DacbotDesign:
    """A body with the given search parameters, everything else the model card's."""
    base = DacbotDesign()
    torso = replace(
        base.torso,
        support_x_stiffness=p["frame_x"],
        support_z_stiffness=p["frame_z"],
        support_z_lift=p["frame_lift"],
        support_pitch_stiffness=p["frame_pitch"],
        support_z_damping=p.get("frame_z_damping", base.torso.support_z_damping),
    )
    hip = replace(base.hip_motor, no_load_speed=p["hip_speed"], stall_torque=p["hip_torque"])
    knee = replace(base.knee_motor, no_load_speed=p["knee_speed"], stall_torque=p["knee_torque"])
    sole = (p["foot_time"], p["foot_ratio"]) if "foot_time" in p else None
    return replace(base, leg=replace(base.leg, foot_contact=sole), torso=torso, hip_motor=hip, knee_motor=knee)


def parameters_of(design: DacbotDesign) -> dict[str, float]:
    """The search parameters of a body (inverse of :func:`design_from`)."""
    t, h, k = design.torso, design.hip_motor, design.knee_motor
    sole = design.leg.foot_contact
    return ({"foot_time": sole[0], "foot_ratio": sole[1]} if sole else {}) | {
        "hip_speed": h.no_load_speed,
        "hip_torque": h.stall_torque,
        "knee_speed": k.no_load_speed,
        "knee_torque": k.stall_torque,
        "frame_x": t.support_x_stiffness,
        "frame_z": t.support_z_stiffness,
        "frame_lift": t.support_z_lift,
        "frame_pitch": t.support_pitch_stiffness,
    }


def preset_values(p: dict[str, float]) -> tuple[tuple[str, float], ...]:
    """The preset values a body's parameters replace: Theta_A (deg), where ``p`` draws an ``aea_threshold``."""
    return (("aea_threshold", p["aea_threshold"]),) if "aea_threshold" in p else ()


def reflex_cadence(p: dict[str, float]) -> tuple[float, float, float]:
    """Stride frequency (Hz) of the reflex on the 0.21 and 0.37 m/s belts (NaN where it falls or does not
    alternate), and the share of the time both feet are off the slower belt (30-50 s). An ``aea_threshold`` in ``p``
    replaces the preset's Theta_A (deg)."""
    hz, flight = [], 0.0
    for belt in (0.21, 0.37):
        run = reflex_run(50.0, belt, design_from(p), values=preset_values(p))
        report = run.gait_between(30.0, 50.0)
        walks = all(report.stepping) and not run.fallen and report.label == "alternating"
        hz.append(1.0 / report.period if walks else float("nan"))
        flight = flight_share(run) if belt == 0.21 else flight
    return hz[0], hz[1], flight


#: A body's parameters and its :func:`reflex_cadence`.
Walker = tuple[dict[str, float], tuple[float, float, float]]


def walkers_and_risers(pool: ProcessPoolExecutor, bodies: list[dict[str, float]]) -> tuple[list[Walker], list[Walker]]:
    """The ``bodies`` that alternate on both belts, with their :func:`reflex_cadence`, and those of them whose cadence
    rises by more than 5 % from the slower belt to the faster."""
    cadences = list(pool.map(reflex_cadence, bodies))
    walking = [(b, c) for b, c in zip(bodies, cadences, strict=True) if not np.isnan(c).any()]
    return walking, [(b, c) for b, c in walking if c[1] > 1.05 * c[0]]


def print_flight_bands(cadences: list[tuple[float, float, float]]) -> None:
    """Per :data:`FLIGHT_BANDS` band of the flight share, how many of ``cadences`` (:func:`reflex_cadence`'s) rise by
    more than 5 % from the slower belt to the faster, and the band's range of ratios."""
    for lo, hi in FLIGHT_BANDS:
        ratios = [fast / slow for slow, fast, flight in cadences if lo <= flight < hi]
        spread = f" (x{min(ratios):.2f}-{max(ratios):.2f})" if ratios else ""
        up = sum(r > 1.05 for r in ratios)
        print(f"  both feet off the 0.21 m/s belt {lo:.0%}-{hi:.0%} of the time: {up} of {len(ratios)} rise{spread}")


def belt_change(p: dict[str, float]) -> tuple[float, float, float]:
    """Under the adaptive controller on :data:`BELT_CHANGE`: the smaller CPG rise (ratio), the larger spread, and
    the faster CPG's frequency before the change (Hz; near 2 Hz where the CPGs locked onto a harmonic of the gait)."""
    run = dacbot_run(100.0, preset_values(p), belt_speed=BELT_CHANGE, design=design_from(p))
    slow, settled, spread = belt_change_response(run)
    return float(np.min(settled / slow)), float(np.max(spread)), float(np.max(slow))


def neighbours(
    body: dict[str, float], rng: np.random.Generator, keys: Ranges | None = None, n: int = 20
) -> list[dict[str, float]]:
    """``n`` bodies within +-10 % of ``body`` in each of ``keys`` (default: every parameter), the rest unchanged."""
    return [
        {k: v * float(rng.uniform(0.9, 1.1)) if keys is None or k in keys else v for k, v in body.items()}
        for _ in range(n)
    ]


def print_neighbourhood(others: list[tuple[float, float, float]]) -> None:
    """How :func:`belt_change` went for bodies around a searched one: learned, risen, settled."""
    learned = [r for r in others if r[2] < 1.0]  # the CPGs learned the stride, not a harmonic of it
    print(
        f"  {len(others)} bodies within +-10 %: the CPGs learn the stride in {len(learned)}; of these the CPG rises "
        f"> 5 % in {sum(r[0] > 1.05 for r in learned)} (median x{np.median([r[0] for r in learned]):.2f}) and also "
        f"settles within 2 % in {sum(r[0] > 1.05 and r[1] < 0.02 for r in learned)}"
    )


#: Hip free speeds (rad/s at G = 2.2) and stall torques (N·m) of the ``slow_hips`` grid.
SLOW_HIP_SPEEDS = (0.5, 0.7, 1.0, 1.3, 1.6, 2.0, 2.5, 3.5)
SLOW_HIP_TORQUES = (0.3, 0.5, 0.7, 1.0, 1.5)


def slow_hips() -> None:
    """The reflex cadence on both belts for the :data:`SLOW_HIP_SPEEDS` x :data:`SLOW_HIP_TORQUES` hips."""
    grid = [(v, t) for v in SLOW_HIP_SPEEDS for t in SLOW_HIP_TORQUES]
    bodies = [{**parameters_of(DacbotDesign()), "hip_speed": v, "hip_torque": t} for v, t in grid]
    with ProcessPoolExecutor(2) as pool:
        cadences = list(pool.map(reflex_cadence, bodies))
    walking = [(hip, c) for hip, c in zip(grid, cadences, strict=True) if not np.isnan(c[:2]).any()]
    for (v, t), (slow, fast, flight) in walking:
        print(f"hip {v} rad/s, {t} N·m: {slow:.3f} -> {fast:.3f} Hz (x{fast / slow:.3f}), both feet off {flight:.2f}")
    ratios = np.array([c[1] / c[0] for _, c in walking])
    print(
        f"{len(walking)} of {len(grid)} walk alternating on both belts; the cadence rises > 5 % in "
        f"{int(np.sum(ratios > 1.05))}, stays within x0.98-1.03 in {int(np.sum((ratios >= 0.98) & (ratios <= 1.03)))}"
    )


#: Ranges of the ``fast_knees`` search: slow to middling hips, fast knees, and the AEA threshold (deg); the frame
#: stays the model card's, so the feet stay on the belt unless the gait itself lifts them.
FAST_KNEE_RANGES: Ranges = {
    "hip_speed": (0.7, 4.0, False),
    "hip_torque": (0.2, 1.0, False),
    "knee_speed": (6.0, 16.0, False),
    "knee_torque": (0.5, 1.5, False),
    "aea_threshold": (85.0, 100.0, False),
}


#: The ``damped_frame`` search: :data:`FAST_KNEE_RANGES` with the frame's up-down damping drawn too (N·s/m; the
#: model card's 1.0), to damp the bouncing landings that the fast knees' rising cadences come with.
DAMPED_FRAME_RANGES: Ranges = {**FAST_KNEE_RANGES, "frame_z_damping": (1.0, 20.0, True)}


def fast_knees(samples: int = 200, ranges: Ranges = FAST_KNEE_RANGES, seed: int = 1) -> None:
    """A random search over ``ranges`` (:data:`FAST_KNEE_RANGES`): rising cadences by the share of flight."""
    frame = parameters_of(DacbotDesign())
    bodies = [{**frame, **b} for b in random_bodies(ranges, samples, np.random.default_rng(seed))]
    with ProcessPoolExecutor(2) as pool:
        walking, rising = walkers_and_risers(pool, bodies)
    print(f"{samples} random bodies: {len(walking)} alternate on both belts, {len(rising)} of them rise > 5 %")
    print_flight_bands([c for _, c in walking])
    speeds = np.array([b["knee_speed"] for b, _ in walking])
    flights = np.array([c[2] for _, c in walking])
    print(
        f"  knee free speed against flight: correlation {np.corrcoef(speeds, flights)[0, 1]:.2f}; rising bodies' knees"
    )
    print("  " + ", ".join(f"{b['knee_speed']:.1f}" for b, _ in sorted(rising, key=lambda r: r[0]["knee_speed"])))
    if "frame_z_damping" in ranges:
        damping = np.log([b["frame_z_damping"] for b, _ in walking])
        print(f"  frame up-down damping (log) against flight: correlation {np.corrcoef(damping, flights)[0, 1]:.2f}")


def damped_frame() -> None:
    """:func:`fast_knees` over :data:`DAMPED_FRAME_RANGES` (seed 2)."""
    fast_knees(ranges=DAMPED_FRAME_RANGES, seed=2)


#: Damped foot contacts (MuJoCo ``solref``: time constant s, damping ratio; a rubber sole) of the ``soles`` search;
#: the model card's feet are hard (MuJoCo's default, 0.02 s and ratio 1).
SOLES = ((0.04, 1.5), (0.06, 2.0))


def soles() -> None:
    """The :func:`fast_knees` bodies (seed 1) on each of :data:`SOLES`: does the rise still need flight?

    Then, for the first sole, the riser whose reflex cadence rises most under the adaptive controller on the paper's
    belt change, the same with the preset's Theta_A, and 20 bodies within +-10 % of it in the drawn values.
    """
    frame = parameters_of(DacbotDesign())
    drawn = random_bodies(FAST_KNEE_RANGES, 200, np.random.default_rng(1))
    with ProcessPoolExecutor(2) as pool:
        risers: list[Walker] = []
        for time, ratio in SOLES:
            bodies = [{**frame, **b, "foot_time": time, "foot_ratio": ratio} for b in drawn]
            walking, rising = walkers_and_risers(pool, bodies)
            print(
                f"soles {time} s, ratio {ratio}: {len(walking)} of 200 alternate on both belts, {len(rising)} rise "
                "> 5 %"
            )
            print_flight_bands([c for _, c in walking])
            for b, c in rising:
                drawn_values = ", ".join(f"{k} {b[k]:.2f}" for k in FAST_KNEE_RANGES)
                print(f"    {drawn_values}: {c[0]:.3f} -> {c[1]:.3f} Hz, both feet off {c[2]:.2f}")
            risers = risers or rising
        best = max(risers, key=lambda r: r[1][1] / r[1][0])[0]
        own, at_preset = pool.map(belt_change, [best, {k: v for k, v in best.items() if k != "aea_threshold"}])
        others = list(pool.map(belt_change, neighbours(best, np.random.default_rng(3), FAST_KNEE_RANGES)))
    print(
        f"the largest riser, adaptive controller, belt 0.21 -> 0.37 m/s: CPG x{own[0]:.3f}, spread {100 * own[1]:.1f} %"
    )
    print(f"  the same with the preset's Theta_A: CPG x{at_preset[0]:.3f}, spread {100 * at_preset[1]:.1f} %")
    print_neighbourhood(others)


#: The ``soles_preset`` search: :data:`FAST_KNEE_RANGES` without the AEA threshold (the preset's 95 deg, the lab
#: code's theta_max of the hip), on the first of :data:`SOLES`.
PRESET_AEA_RANGES: Ranges = {k: v for k, v in FAST_KNEE_RANGES.items() if k != "aea_threshold"}


def soles_preset(samples: int = 400) -> None:
    """Fast-knee bodies on damped soles at the preset's Theta_A (seed 4): does a rising cadence with the feet on the
    belt need a lower AEA threshold, as the ``soles`` search's risers all had?"""
    frame = parameters_of(DacbotDesign())
    time, ratio = SOLES[0]
    drawn = random_bodies(PRESET_AEA_RANGES, samples, np.random.default_rng(4))
    bodies = [{**frame, **b, "foot_time": time, "foot_ratio": ratio} for b in drawn]
    with ProcessPoolExecutor(2) as pool:
        walking, rising = walkers_and_risers(pool, bodies)
        grounded = [r for r in rising if r[1][2] < 0.2]
        changes = list(pool.map(belt_change, [b for b, _ in grounded]))
    print(f"soles {time} s, ratio {ratio}, Theta_A 95: {len(walking)} of {samples} alternate on both belts, ", end="")
    print(f"{len(rising)} rise > 5 %")
    print_flight_bands([c for _, c in walking])
    for (b, c), (rise, spread, _) in zip(grounded, changes, strict=True):
        drawn_values = ", ".join(f"{k} {b[k]:.2f}" for k in PRESET_AEA_RANGES)
        print(
            f"    {drawn_values}: {c[0]:.3f} -> {c[1]:.3f} Hz, both feet off {c[2]:.2f}; adaptive belt change: CPG "
            f"x{rise:.3f}, spread {100 * spread:.1f} %"
        )


#: The ``touchdown_switch`` search: :data:`RANGES` with the frame relaxed from 3 cm below to 3 cm above standing (so
#: that the feet may carry all of the weight), under a network whose legs change roles at touchdown.
TOUCHDOWN_RANGES: Ranges = {**RANGES, "frame_lift": (-0.03, 0.03, False)}


def touchdown_cadence(p: dict[str, float]) -> tuple[float, float, float]:
    """:func:`reflex_cadence` with the legs changing roles at touchdown (``role_switch="touchdown"``, the seed's text:
    "this swing leg makes contact with the ground and exchanges its role with the current stance leg") instead of
    the lab code's once the landing knee has straightened."""
    hz, flight = [], 0.0
    for belt in (0.21, 0.37):
        run = reflex_run(50.0, belt, design_from(p), role_switch="touchdown")
        report = run.gait_between(30.0, 50.0)
        walks = all(report.stepping) and not run.fallen and report.label == "alternating"
        hz.append(1.0 / report.period if walks else float("nan"))
        flight = flight_share(run) if belt == 0.21 else flight
    return hz[0], hz[1], flight


def touchdown_belt_change(p: dict[str, float]) -> tuple[float, float, float]:
    """:func:`belt_change` with ``role_switch="touchdown"``."""
    run = dacbot_run(100.0, belt_speed=BELT_CHANGE, design=design_from(p), role_switch="touchdown")
    slow, settled, spread = belt_change_response(run)
    return float(np.min(settled / slow)), float(np.max(spread)), float(np.max(slow))


#: Belt speeds (m/s) over which ``touchdown_switch`` follows the cadence of its grounded risers.
GRADED_BELTS = (0.17, 0.21, 0.25, 0.29, 0.33, 0.37, 0.41)


def graded_cadence(p: dict[str, float]) -> str:
    """The reflex cadence (Hz, "irregular" where it does not alternate) of a body under ``role_switch="touchdown"`` on
    each of :data:`GRADED_BELTS`."""
    hz = []
    for belt in GRADED_BELTS:
        report = reflex_run(50.0, belt, design_from(p), role_switch="touchdown").gait_between(30.0, 50.0)
        hz.append(f"{1.0 / report.period:.2f}" if report.label == "alternating" else report.label)
    return " / ".join(hz)


def touchdown_switch(samples: int = 200) -> None:
    """Random bodies (:data:`TOUCHDOWN_RANGES`, seed 5) with the legs changing roles at touchdown: does the seed's
    role switch let the cadence follow the belt on plausible bodies whose feet stay on it? The same bodies under the
    lab code's switch first, as the control. Then, for the touchdown risers that fly under 20 % of the time, the
    adaptive controller on the paper's belt change."""
    bodies = random_bodies(TOUCHDOWN_RANGES, samples, np.random.default_rng(5))
    with ProcessPoolExecutor(2) as pool:
        # The control: the same bodies under the lab code's role switch.
        lab_walking, lab_rising = walkers_and_risers(pool, bodies)
        cadences = list(pool.map(touchdown_cadence, bodies))
        walking = [(b, c) for b, c in zip(bodies, cadences, strict=True) if not np.isnan(c[:2]).any()]
        rising = [(b, c) for b, c in walking if c[1] > 1.05 * c[0]]
        grounded = sorted((r for r in rising if r[1][2] < 0.2), key=lambda r: r[1][1] / r[1][0])
        changes = list(pool.map(touchdown_belt_change, [b for b, _ in grounded]))
        graded = list(pool.map(graded_cadence, [b for b, _ in grounded[-4:]]))
    print(f"{samples} random bodies, the lab's role switch: {len(lab_walking)} alternate on both belts, ", end="")
    print(f"{len(lab_rising)} of them rise > 5 %")
    below = [c for b, c in lab_walking if b["frame_lift"] < -0.01]
    print(f"  frame lift -3 to -1 cm: {sum(c[1] > 1.05 * c[0] for c in below)} of {len(below)} rise")
    print_flight_bands([c for _, c in lab_walking])
    print(f"the same bodies, roles switched at touchdown: {len(walking)} alternate on both belts, ", end="")
    print(f"{len(rising)} of them rise > 5 %")
    for lo, hi in ((-0.03, -0.01), (-0.01, 0.0), (0.0, 0.01), (0.01, 0.03)):
        band = [(b, c) for b, c in walking if lo <= b["frame_lift"] < hi]
        up = [(b, c) for b, c in band if c[1] > 1.05 * c[0]]
        print(f"  frame lift {100 * lo:+.0f} to {100 * hi:+.0f} cm: {len(up)} of {len(band)} rise")
    print_flight_bands([c for _, c in walking])
    low = [(b, c) for b, c in walking if b["frame_lift"] < -0.01]
    for name in ("knee_speed", "frame_x", "hip_speed"):
        risen = [b[name] for b, c in low if c[1] > 1.05 * c[0]]
        level = [b[name] for b, c in low if c[1] <= 1.05 * c[0]]
        if risen and level:
            medians = f"median {np.median(risen):.3g} in the risers, {np.median(level):.3g} in the others"
            print(f"  frame below -1 cm, {name}: {medians}")
    for (b, c), (rise, spread, slow) in zip(grounded, changes, strict=True):
        drawn = ", ".join(f"{k} {b[k]:.3g}" for k in TOUCHDOWN_RANGES)
        print(
            f"    {drawn}: {c[0]:.3f} -> {c[1]:.3f} Hz, both feet off {c[2]:.2f}; adaptive belt change: CPG "
            f"{slow:.3f} Hz x{rise:.2f}, spread {100 * spread:.0f} %"
        )
    belts = " / ".join(f"{v:.2f}" for v in GRADED_BELTS)
    print(f"  the four largest of those risers over the belts {belts} m/s (Hz):")
    for line in graded:
        print(f"    {line}")


#: Four of the grounded risers of ``touchdown_switch`` (both feet off the 0.21 m/s belt under 20 % of the time,
#: frames relaxed 2.5-2.9 cm below standing), their parameters to three figures as it prints them.
GROUNDED_RISERS: dict[str, dict[str, float]] = {
    "A": {"hip_speed": 4.43, "hip_torque": 0.75, "knee_speed": 7.66, "knee_torque": 1.05, "frame_x": 321.0,
          "frame_z": 224.0, "frame_lift": -0.029, "frame_pitch": 9.96},
    "B": {"hip_speed": 5.22, "hip_torque": 0.989, "knee_speed": 8.85, "knee_torque": 0.81, "frame_x": 352.0,
          "frame_z": 122.0, "frame_lift": -0.0275, "frame_pitch": 4.37},
    "C": {"hip_speed": 4.88, "hip_torque": 0.323, "knee_speed": 6.51, "knee_torque": 0.376, "frame_x": 503.0,
          "frame_z": 399.0, "frame_lift": -0.0255, "frame_pitch": 3.41},
    "D": {"hip_speed": 3.82, "hip_torque": 0.37, "knee_speed": 8.0, "knee_torque": 0.813, "frame_x": 954.0,
          "frame_z": 266.0, "frame_lift": -0.0289, "frame_pitch": 1.79},
}  # fmt: skip
#: Role switches from the seed's (at touchdown, however the knee is bent) to the lab code's (knee past 170 deg).
SWITCHES: dict[str, ReflexParams] = {
    "at touchdown": ReflexParams(role_switch="touchdown"),
    "knee past 130 deg": ReflexParams(stance_knee=130.0),
    "knee past 150 deg": ReflexParams(stance_knee=150.0),
    "knee past 170 deg (lab)": ReflexParams(),
}
#: The belts of the knee-threshold comparison (m/s).
SWITCH_BELTS = GRADED_BELTS[:-1]


def switch_cadence(job: tuple[str, str]) -> str:
    """The reflex cadence of one of :data:`GROUNDED_RISERS` under one of :data:`SWITCHES` on :data:`SWITCH_BELTS`."""
    body, switch = job
    return network_cadence(SWITCHES[switch], design=design_from(GROUNDED_RISERS[body]), belts=SWITCH_BELTS)


def touchdown_stride(belt: float) -> dict[str, float]:
    """Body A's stride under the switch at touchdown on one belt: :func:`dacbot_diagnosis.stride_geometry` (30-50 s)
    with the feet's mean slip over the belt while their switches are on (m/s)."""
    run = reflex_run(50.0, belt, design_from(GROUNDED_RISERS["A"]), role_switch="touchdown")
    left_down = np.asarray(run.infos["foot_contact"])[int(30.0 / run.step_dt) :, 0]
    hz = 1.0 / run.gait_between(30.0, 50.0).period
    # The left foot's time off the belt a stride: its swing.
    return stride_geometry(run, 30.0) | {"slip": stance_slip(run), "hz": hz, "swing": (1.0 - left_down.mean()) / hz}


#: Knee thresholds (deg) between the lab's 170 and none, for the adaptive controller on the paper's belt change.
MIDDLE_KNEES = (140.0, 150.0, 160.0)


def threshold_belt_change(job: tuple[str, float]) -> tuple[float, float]:
    """:func:`belt_change` for one of :data:`GROUNDED_RISERS` with the roles switched past a knee of ``job[1]`` deg:
    the CPGs' smallest rise and largest spread."""
    body, knee = job
    reflex = ReflexParams(stance_knee=knee)
    run = network_rollout(reflex, 100.0, BELT_CHANGE, design=design_from(GROUNDED_RISERS[body]), record=RECORD)
    slow, settled, spread = belt_change_response(run)
    return float(np.min(settled / slow)), float(np.max(spread))


def knee_threshold() -> None:
    """What sets the grounded risers' jump at ~0.25 m/s: their cadence over the belts under four role switches, and
    body A's stride geometry on each belt; then the adaptive controller on the paper's belt change under
    :data:`MIDDLE_KNEES`."""
    jobs = [(body, switch) for body in GROUNDED_RISERS for switch in SWITCHES]
    changes = [(body, knee) for body in GROUNDED_RISERS for knee in MIDDLE_KNEES]
    with ProcessPoolExecutor(2) as pool:
        cadences = dict(zip(jobs, pool.map(switch_cadence, jobs), strict=True))
        strides = list(pool.map(touchdown_stride, SWITCH_BELTS))
        responses = dict(zip(changes, pool.map(threshold_belt_change, changes), strict=True))
    print("reflex cadence (Hz) on the belts " + " / ".join(f"{b:.2f}" for b in SWITCH_BELTS) + " m/s, 30-50 s:")
    for job, text in cadences.items():
        print(f"  body {job[0]}, roles switched {job[1]}: {text}")
    print("body A, roles switched at touchdown (medians over the left leg's steps, 30-50 s):")
    for belt, g in zip(SWITCH_BELTS, strides, strict=True):
        print(
            f"  belt {belt:.2f} m/s: {g['hz']:.3f} Hz; touchdown at knee {g['knee_td']:.0f} deg, foot"
            f" {g['reach_td']:+.1f} cm from the hip, carried to {g['reach_back']:+.1f} cm; feet down slip"
            f" {g['slip']:.2f} m/s over the belt; the left foot off it {g['swing']:.2f} s a stride"
        )
    span = max(g["reach_td"] - g["reach_back"] for g in strides)
    print(f"the longest stance stroke: {span:.1f} cm; the paper's robot, one foot down at a time, covers the belt")
    for belt, hz in ((0.21, 0.45), (0.37, 0.53)):
        print(f"  at {belt} m/s and {hz} Hz: {100 * belt / (2 * hz):.1f} cm a stance")
    print("adaptive controller, belt 0.21 -> 0.37 m/s (the claim: CPGs x1.05 or more, settled within 2 %):")
    for (body, knee), (rise, spread) in responses.items():
        print(f"  body {body}, roles switched past {knee:.0f} deg: CPG x{rise:.3f}, spread {100 * spread:.1f} %")


def main(samples: int = 200) -> None:
    rng = np.random.default_rng(0)
    bodies = random_bodies(RANGES, samples, rng)
    with ProcessPoolExecutor(2) as pool:
        walking, rising = walkers_and_risers(pool, bodies)
        print(f"{samples} random bodies: {len(walking)} alternate on both belts, {len(rising)} of them rise > 5 %")
        for lo, hi in LIFT_BANDS:
            band = [c for b, c in walking if lo <= b["frame_lift"] < hi]
            up = sum(c[1] > 1.05 * c[0] for c in band)
            print(f"  frame lift {100 * lo:.1f}-{100 * hi:.1f} cm: {up} of {len(band)} rise")
        # The paper's robot walks with its feet on the belt (flight only "small periods" on the faster belt): how
        # many of the bodies that do so let the cadence rise?
        print_flight_bands([c for _, c in walking])

        searched = parameters_of(BELT_ADAPTIVE_DESIGN)
        near = neighbours(searched, rng)
        own, *others = pool.map(belt_change, [searched, *near])
    reports = [reflex_belt_gait(belt, design=BELT_ADAPTIVE_DESIGN) for belt in (0.21, 0.29, 0.37)]
    hz = " / ".join(f"{1.0 / r.period:.3f}" for r in reports)
    print(f"BELT_ADAPTIVE_DESIGN: reflex {hz} Hz on the 0.21 / 0.29 / 0.37 m/s belts ({reports[0].label})")
    print(f"  adaptive controller, belt 0.21 -> 0.37 m/s: CPG x{own[0]:.3f}, spread {100 * own[1]:.1f} %")
    print_neighbourhood(others)


if __name__ == "__main__":
    searches = {"slow_hips": slow_hips, "fast_knees": fast_knees, "damped_frame": damped_frame, "soles": soles}
    searches["soles_preset"] = soles_preset
    searches["touchdown_switch"] = touchdown_switch
    searches["knee_threshold"] = knee_threshold
    searches.get(sys.argv[1] if len(sys.argv) > 1 else "", main)()
