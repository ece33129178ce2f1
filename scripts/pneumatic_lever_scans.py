"""One lever at a time: python scripts/pneumatic_lever_scans.py [valves|damping|biarticular|shipped_fore_angles|
fore_angles|strings|strong_legs|muscle_length|all], feedback_gain, load_gain, lean, feet, gate_timing,
loaded_stance, lateral_push, drive, seeds, feedback_gate, roll_stiffness, placed, tow,
trolley or tow_free_gain.

About 2-6 minutes per scan on 2 cores (``all``: ~33). The random searches (``scripts/pneumatic_alignment_search.py``)
change seven or more values at once; these scans move one lever at a time from a named body and run every claim of
``pneumatic_synergy_search.design_claims`` (pronk, pace in seeds 0-3, roll at the pace period, cycle over the CPGs' own,
strong network, stance share in RG-E), fill-in motor map. Numbers go on the model card ("Legs out of step", "One lever
at a time").

- ``valves``: the shipped body with quicker valves (time constant 50 -> 12 ms), w 0.03 (the preset) and 0.1: is
  the shipped body's fore stance in RG-F (``scripts/pneumatic_diagnosis.py``'s foot loop) the valves' doing?
- ``damping``: the shipped body with less joint damping (1.0 -> 0.15 N·m·s/rad), with its 15 mm arms and with 20 mm
  ones (the muscles' stiffness about a joint grows with the arm squared): damping over stiffness is the legs' time
  constant, which the foot loop shows is too long.
- ``biarticular``: the shipped body with the two-joint muscles' middle-joint arm reduced (ratio 0.8 -> 0.2), which
  put the quick bodies' stance into RG-E.
- ``shipped_fore_angles``: the shipped body with fore legs whose elbow has room to extend (:data:`ELBOW_ROOM_DEG`):
  does the shipped fore elbow, which can extend past straight, lift the foot in RG-E?
- ``fore_angles``: the fore legs' standing zig-zag (scapula, upper arm, forearm angles from the vertical; the links
  rescaled to the shipped 0.305 m height) on :data:`BODY_X` and :data:`NEAR_X_PACER`, the quick bodies whose fore
  feet land 0.2-0.4 cycles off their left-right anti-phase.
- ``strings``: the string anchors 1.2 and 2.5 m above the torso instead of 0.6 m (a longer pendulum: the quick bodies'
  slow 1.1-1.7 s roll is near the 0.6 m strings' 1.6 s sway) on the shipped body and the two quick ones.
- ``strong_legs`` (tenth session): legs strong enough to carry the robot (25 and 30 mm arms: with every valve open they
  hold it off its strings, which the shipped 15 mm legs cannot; ``scripts/pneumatic_diagnosis.py``, "standing on the
  valves"), with the shipped and a lower damping, with the hind legs' zig-zag on the fore legs, and with a joint range
  of +-25 deg (the strong legs swing from stop to stop).
- ``muscle_length`` (eleventh session): shorter muscles on the shipped 15 mm arms (standing lengths x0.6 / 0.4 / 0.28
  of 0.25 m and 0.30 m), with the shipped and a lower damping. A radian of joint rotation then contracts a muscle more
  (arm over relaxed length: 0.051 per rad shipped, 0.18 at x0.28, where the +-45 deg range spans the 34 % contraction
  limit, as the seed's "the force and the moving range of each joint can be satisfied" suggests), so a pressurised pair
  holds its joint stiffer at the same peak torque: the legs carry more of the weight without stronger muscles.
- ``lean`` (not in ``all``; eleventh session, ~3 minutes): what the torso's roll is made of, seeds 0 and 1 of the pace
  run: its standard deviation, the period of its strongest oscillation, its amplitude at the pace cycle and below it
  (a slow lean), the feet's share of the weight and the extensor phases the load feedback held past 1.5 x their
  median (twelfth session: a held phase keeps one leg extended, the paper's prolonged stance), for the shipped
  body, shorter muscles and
  :data:`~pneumatic_alignment_search.STRONG_PACERS`, each with the strings at the centre of the torso's ends
  (shipped) and split over its corners (``PneumaticTorso.string_ends="corners"``, which adds a roll stiffness).
- ``feet`` (not in ``all``; twelfth session, ~6 minutes): feet with a sole, a sideways capsule 60 or 120 mm long
  between its 20 mm end caps (``PneumaticLeg.foot_width``; the shipped foot is a 20 mm sphere), on the ``lean``
  scan's bodies but the x0.28 muscles: the same roll make-up, seeds 0-1; then every claim of the shipped body and the
  three :data:`~pneumatic_alignment_search.STRONG_PACERS` on 120 mm feet (the 489 N/m pacer on 160 mm too). A leg
  with pitch joints only stands on a line of feet when one side is up; a sole gives the standing side a roll support.
- ``gate_timing`` (not in ``all``; thirteenth session, ~2 minutes): where in the extensor phase the eq. A5 gate is
  open, every 2 ms tick of the pace run (seeds 0-1) of the shipped body, the two quick bodies and the three
  :data:`~pneumatic_alignment_search.STRONG_PACERS` (the 489 N/m one on 160 mm soles too) and
  ``LOADED_STANCE_DESIGN`` (with the seed's synergy; and with its feet's contact hard): its share of the last fifth of
  each extensor phase and of the first four fifths, and the CPG cycle. It draws ``docs/pneumatic_gate_timing.png``.
  In the neural model alone only a load still on in the last fifth lengthens the cycle (``tests/test_two_level_cpg.py``;
  ``scripts/pneumatic_diagnosis.py``).
- ``loaded_stance`` (not in ``all``; thirteenth session, ~3 minutes): ``LOADED_STANCE_DESIGN``, the option body whose
  feet stay on the belt into the end of their extensor phase (160 mm soles with a damped contact,
  ``PneumaticLeg.foot_contact``; legs a quarter of the way to the 489 N/m strong pacer), with the seed's synergy: every
  claim at the preset's w and at 0.046, each pace run's gait, cycle, roll, torso height, the feet's share of the weight
  and lean, and the load estimate. Model card, "Where the load falls in the extensor phase".
- ``load_gain`` (not in ``all``; tenth session, ~10 minutes): the sigmoid gain k_f of eq. A5 small enough that the
  sigmoid grades the load instead of switching (the preset's 0.05 saturates it: the load estimate is 121-338 N, the
  centre 5 N), with the seed's touch-down synergy (k_f 0.003-0.007, w 0.07-0.15) and the fill-in map (k_f
  0.002-0.01, w 0.03 and 0.1), on the shipped body: weak network over seeds 0-3, strong network in seed 0.
- ``lateral_push`` (not in ``all``; eighteenth session, ~4 minutes): the seed's account of the pace is that the load
  feedback holds the stance of the legs the body leans onto, "preventing the robot from falling toward the side".
  The largest sideways push (N, for 0.1 s on the torso, the env's ``push`` keyword; found by bisection, survived = no
  fall within 5 s) that the shipped body takes on the 0.75 m/s belt with the feedback on and off, pushed at eight
  times spread over one CPG cycle after 15 s, seed 0.
- ``feedback_gain`` (not in ``all``; ~8 minutes): the shipped body over the feedback gains :data:`GAINS`, with the
  strong network over seeds 0-3 as well. The preset's w was chosen on the first body; this is its sweep on the present
  one.
- ``drive`` (not in ``all``; twenty-fourth session, ~2 minutes): the seed's reason for the strong network's failure
  is that the legs it swings cannot "synchronize with the roll body oscillation", which the weak network, moved by
  the load feedback, can. If the body's roll had a period of its own, moving the CPGs' own cycle with the tonic drive
  d (:data:`DRIVES`) would find drives at which the strong network loses the pace that the weak one keeps. Both
  networks with feedback on the 0.75 m/s belt, 20 s, seed 0 from the exact start and seed 1 from a 0.01 disturbance,
  on the shipped body (fill-in map) and ``LOADED_STANCE_DESIGN`` (the seed's synergy): pace, fall, footfall cycle and
  the roll's strongest period.
- ``feedback_gate`` (not in ``all``; twenty-ninth session, ~2 minutes with the ``fast`` extra): eq. A5 as the seed
  writes it (the foot switch alone, ``feedback_gate="foot"``) against the lab code's gate (the foot switch while
  RG-E leads, the default), on the shipped body at the preset's w, 0.1 and 0.3 and on ``LOADED_STANCE_DESIGN`` (the
  seed's synergy): pace, cycle, roll period and stance share in RG-E over seeds 0-3, the strong network over 0-1.
- ``roll_stiffness`` (not in ``all``; thirty-fifth session, ~3 minutes): the seed's account of the strong network's
  failure needs a body whose roll swings at a period of its own. The shipped strings hold the torso at the middle of
  each end and give no roll stiffness; split over two points of each end's top edge (corner strings,
  :data:`SPREADS`) they do, growing with the spread squared. First the body's own roll (no controller, valves at 50 %,
  kicked; ``scripts/pneumatic_diagnosis.py``'s ``free_roll``), then both networks with feedback over seeds 0-7 from
  the in-phase and a perturbed CPG start: the pace by the issue's criterion and stride by stride (the gait label);
  then, on the 0.5 spread, the tonic drive moving each network's cycle.
- ``seeds`` (not in ``all``; twenty-fourth session, ~1.5 minutes): the pace test's run (weak network, 30 s) and the
  strong-network test's run (20 s) over seeds 0-11 (the tests run seed 0, or 0-3), on both bodies of ``drive``: how
  many pace without a fall, how far off the pace pattern, and the footfall cycles.
- ``placed`` (not in ``all``; thirty-sixth session, ~40 s with the ``fast`` extra): the paper's protocol, "suspended
  in the air at the beginning" and then "placed on the treadmill" (section 3.2; the env's ``placed_at``): the
  ``roll_stiffness`` scan's pace runs, set down at 5 s, both networks, on the shipped centre strings and the 0.5
  corner strings. The strong network's legs swing at a pace in the air (from the perturbed start) when it is set down,
  as the paper's did: does the belt then break its pace up?
- ``tow`` (not in ``all``; thirty-sixth session, ~1 minute with the ``fast`` extra): the paper ran its treadmill at the
  robot's speed, and its strings only kept the robot straight. The strings' mean fore-aft pull on the torso
  (``info["suspension_pull"]``, a share of the weight; ``claims.pneumatic.tow_share``) tells whether the legs keep up
  with the belt or the strings tow the robot: the shipped body over belts of 0.3-1.0 m/s with and without feedback,
  and with less joint damping (0.5, 0.3) at 0.4 and 0.75 m/s, seeds 0-1.
- ``trolley`` (not in ``all``; thirty-sixth session, ~1 minute with the ``fast`` extra): the strings' anchors on a
  trolley that follows the torso fore-aft (``PneumaticTorso.anchors_follow``), so that the strings cannot tow and the
  robot runs at its own speed over the belt, as on the paper's treadmill run at the robot's speed: the pronk run and
  the pace run of the shipped body, the corner strings and ``LOADED_STANCE_DESIGN`` (the seed's synergy), seeds 0-3,
  with fixed anchors and on the trolley.
- ``tow_free_gain`` (not in ``all``; thirty-seventh session, ~40 s with the ``fast`` extra): the feedback gain w
  (:data:`TOW_FREE_GAINS`) on ``TOW_FREE_DESIGN``, the option body whose legs keep up with the belt on their own: the
  weak network with feedback on the 0.75 m/s belt, 30 s, seeds 0-3, and the same runs without feedback. Per w the
  pace (issue's criterion, stride label), the footfall and CPG cycles, the stance share in RG-E, the torso's height
  above its hanging height, the feet's share of the weight and falls. On the shipped body no w lengthens the cycle
  (``feedback_gain``), because its feet are off the belt when a load would hold the extensor phase; on these legs
  they stand in it. The seed: a too large w held "the legs toward which the body inclined ... in the stance phases too
  long, resulting in the robot failing in the locomotion".
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pneumatic_body_search as search
from pneumatic_alignment_search import BODY_X, NEAR_X_PACER, STRONG_PACERS, body_values
from pneumatic_diagnosis import TICK_S, free_roll, gate_at_extensor_end, record_ticks
from pneumatic_synergy_search import BodyClaims, design_claims, feedback_values

from bioloco_gym.analysis.criteria import PACE, is_pace, is_pronk
from bioloco_gym.analysis.gait import GaitReport
from bioloco_gym.analysis.oscillators import cycle_averages, true_runs
from bioloco_gym.analysis.plots import cycle_profiles
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.pneumatic import (
    OWN_CYCLE_S,
    PLACED_AT_S,
    PaceRun,
    corner_strings_design,
    cpg_cycle_s,
    lean_onto_stance,
    leg_load_correlation,
    lift_above_hanging_and_feet_share,
    pneumatic_run,
    roll_period_s,
    stance_share_in_extensor_phase,
    steady_pace_run,
    tow_free_pace_run,
    tow_share,
)
from bioloco_gym.claims.two_level_cpg import period_ms
from bioloco_gym.controllers.pneumatic import FEEDBACK_GATES, extensor_phase
from bioloco_gym.envs.pneumatic_body import STANCE_FORCE_N
from bioloco_gym.envs.pneumatic_model import (
    CORNER_STRINGS_DESIGN,
    LOADED_STANCE_DESIGN,
    TOW_FREE_DESIGN,
    PneumaticDesign,
)
from bioloco_gym.presets import preset_named

#: The quick bodies and the feedback gain each is run with (body X paced with the fill-in map at w 0.1 in a scratch
#: run of the seventh session; NEAR_X_PACER carries its own drawn w).
QUICK_BODIES: dict[str, tuple[PneumaticDesign, float]] = {
    "body X": (search.design_from(BODY_X), 0.1),
    "near-X pacer": (search.design_from(body_values(NEAR_X_PACER)), NEAR_X_PACER["w"]),
}
SHIPPED = PneumaticDesign()
SCANS = (
    "valves",
    "damping",
    "biarticular",
    "shipped_fore_angles",
    "fore_angles",
    "strings",
    "strong_legs",
    "muscle_length",
)
#: The shipped muscles' standing lengths (single-joint, two-joint), m; ``muscle_length`` scales both.
SHIPPED_MUSCLE_LENGTHS = SHIPPED.fore.muscle_lengths
#: Feedback gains of the ``feedback_gain`` scan (the preset: 0.03, chosen on the first body).
GAINS = (0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3)
#: Fore-leg standing angles (deg; scapula, upper arm, forearm): the shipped one first, then the hind legs' zig-zag
#: and four others with a more or less bent shoulder and elbow.
FORE_ANGLES_DEG = ((20, -30, 5), (30, -40, 20), (10, -25, 15), (25, -40, 10), (15, -35, 20), (20, -30, 25))
#: Fore-leg postures whose elbow bends 50-60 deg (the shipped one: 35 deg, less than the +-45 deg joint range, so the
#: elbow can extend past straight and shorten the leg again).
ELBOW_ROOM_DEG = ((20, -30, 20), (20, -30, 25), (30, -40, 20), (20, -40, 15))


def with_fore_angles(design: PneumaticDesign, degrees: tuple[float, float, float]) -> PneumaticDesign:
    """``design`` with the fore legs standing at ``degrees``, their links scaled to stand as tall as before."""
    fore = design.fore
    scapula, upper_arm, forearm = (math.radians(d) for d in degrees)
    upright = replace(fore, angles=(scapula, upper_arm, forearm))
    scale = fore.height / upright.height
    first, second, third = fore.lengths
    return replace(design, fore=replace(upright, lengths=(first * scale, second * scale, third * scale)))


def with_string_height(design: PneumaticDesign, height: float) -> PneumaticDesign:
    return replace(design, torso=replace(design.torso, string_height=height))


def with_muscles_scaled(design: PneumaticDesign, scale: float, **leg_changes: float) -> PneumaticDesign:
    """``design`` with every muscle's standing length times ``scale`` (and other leg fields changed)."""
    single_joint, two_joint = SHIPPED_MUSCLE_LENGTHS
    return design.with_legs(muscle_lengths=(single_joint * scale, two_joint * scale), **leg_changes)


def variants(scan: str) -> list[tuple[str, PneumaticDesign, float | None]]:
    """(label, body, feedback gain or None for the preset's) of one scan."""
    if scan == "valves":
        return [
            (f"valves {tau * 1e3:.0f} ms, w {w}", replace(SHIPPED, muscle=replace(SHIPPED.muscle, fill_tau_s=tau)), w)
            for tau in (0.05, 0.03, 0.02, 0.012)
            for w in (0.03, 0.1)
        ]
    if scan == "biarticular":
        return [
            (f"two-joint middle arm x{ratio}, w {w}", SHIPPED.with_legs(biarticular_middle_ratio=ratio), w)
            for ratio in (0.8, 0.6, 0.4, 0.2)
            for w in (0.03, 0.1)
        ]
    if scan == "damping":
        return [
            (f"damping {damping}, arms {arm * 1e3:.0f} mm", SHIPPED.with_legs(damping=damping, moment_arm=arm), None)
            for arm in (0.015, 0.02)
            for damping in (0.7, 0.5, 0.3, 0.15)
        ]
    if scan == "shipped_fore_angles":
        return [(f"shipped body, fore legs at {d} deg", with_fore_angles(SHIPPED, d), None) for d in ELBOW_ROOM_DEG]
    if scan == "fore_angles":
        return [
            (f"{name}, fore legs at {degrees} deg", with_fore_angles(design, degrees), w)
            for degrees in FORE_ANGLES_DEG
            for name, (design, w) in QUICK_BODIES.items()
        ]
    if scan == "strings":
        bodies = [("shipped body", SHIPPED, None), *((n, d, w) for n, (d, w) in QUICK_BODIES.items())]
        return [
            (f"{name}, anchors {height} m up", with_string_height(design, height), w)
            for height in (1.2, 2.5)
            for name, design, w in bodies
        ]
    if scan == "strong_legs":
        strong = [
            (f"arms {arm * 1e3:.0f} mm, damping {damping}", SHIPPED.with_legs(moment_arm=arm, damping=damping))
            for arm in (0.025, 0.03)
            for damping in (1.0, 0.6)
        ]
        hind_zig_zag = with_fore_angles(SHIPPED.with_legs(moment_arm=0.025, damping=0.6), FORE_ANGLES_DEG[1])
        narrow = SHIPPED.with_legs(moment_arm=0.025, joint_range=math.radians(25.0))
        return [
            *((label, design, None) for label, design in strong),
            ("arms 25 mm, damping 0.6, fore legs at (30, -40, 20) deg", hind_zig_zag, None),
            ("arms 25 mm, damping 1.0, joints +-25 deg", narrow, None),
        ]
    if scan == "muscle_length":
        return [
            (f"muscles x{scale}, damping {damping}", with_muscles_scaled(SHIPPED, scale, damping=damping), None)
            for scale, damping in ((0.6, 1.0), (0.4, 1.0), (0.28, 1.0), (0.6, 0.6), (0.4, 0.5), (0.28, 0.3))
        ]
    raise SystemExit(f"scan must be one of {sorted(SCANS)} or 'all', got {scan!r}")


def claims_of(variant: tuple[str, PneumaticDesign, float | None]) -> BodyClaims:
    _, design, w = variant
    return design_claims(design, w, motor_map="fill_in")


def strong_network_fails(w: float, seed: int) -> bool:
    """The strong-coupling test's run (20 s, feedback, 0.75 m/s) on the shipped body at ``w`` and ``seed``: fell or
    no pace."""
    run, report = belt_run(seed, w, None, "fill_in", coupling="strong", seconds=20.0)
    return bool(run.fallen or not is_pace(report))


def feedback_gain_scan() -> None:
    """The shipped body over :data:`GAINS`: every claim, and the strong network over seeds 0-3 (the test: seed 0)."""
    runs = [(f"shipped body, w {w}", SHIPPED, w) for w in GAINS]
    jobs = [(w, seed) for w in GAINS for seed in (1, 2, 3)]  # seed 0 is design_claims' own strong run
    with ProcessPoolExecutor(2) as pool:
        claims = list(pool.map(claims_of, runs))
        strong = dict(zip(jobs, pool.map(strong_network_fails, *zip(*jobs, strict=True)), strict=True))
    for w, c in zip(GAINS, claims, strict=True):
        strong[(w, 0)] = c.strong_fails
        fails = [seed for seed in range(4) if strong[(w, seed)]]
        print(
            f"w {w}: pronk {c.pronk}; pace in {c.paces} of 4 seeds, roll at the pace period in {c.rolls}, cycles "
            f"x{c.cycles}; strong network fails in seeds {fails} of 0-3",
            flush=True,
        )


#: (motor map, k_f, w) of the ``load_gain`` scan.
LOAD_GAIN_RUNS = [
    *(("paper_touchdown", k_f, w) for k_f in (0.003, 0.005, 0.007) for w in (0.07, 0.1, 0.15)),
    *(("fill_in", k_f, w) for k_f in (0.002, 0.005, 0.01) for w in (0.03, 0.1)),
]


def belt_run(
    seed: int,
    w: float | None,
    k_f: float | None,
    motor_map: str,
    design: PneumaticDesign | None = None,
    coupling: str = "weak",
    seconds: float = 30.0,
    drive: float | None = None,
    reset_noise_scale: float = 0.0,
    feedback_gate: str = "foot_and_extensor",
) -> tuple[Rollout, GaitReport]:
    """A run with feedback on the pace tests' 0.75 m/s belt (w, k_f and drive None: the preset's)."""
    return pneumatic_run(
        seconds=seconds,
        seed=seed,
        feedback=True,
        belt_speed=0.75,
        coupling=coupling,
        design=design,
        motor_map=motor_map,
        reset_noise_scale=reset_noise_scale,
        feedback_gate=feedback_gate,
        values=feedback_values(w, k_f) + (() if drive is None else (("drive", drive),)),
    )


def graded_feedback_run(motor_map: str, k_f: float, w: float, seed: int, coupling: str) -> str:
    """One run of the ``load_gain`` scan: the pace run (weak network, 30 s) or the strong test's run (20 s)."""
    run, report = belt_run(seed, w, k_f, motor_map, coupling=coupling, seconds=30.0 if coupling == "weak" else 20.0)
    paced = bool(is_pace(report) and not run.fallen)
    roll = "fell" if run.fallen else f"roll period x{roll_period_s(run) / report.period:.1f} of the footfall cycle"
    return f"{'paces' if paced else 'no pace'} (cycle x{report.period / OWN_CYCLE_S:.2f}, {report.label}; {roll})"


def load_gain_scan() -> None:
    """:data:`LOAD_GAIN_RUNS` on the shipped body: seeds 0-3 of the pace run and the strong network in seed 0."""
    jobs = [(*run, seed, "weak") for run in LOAD_GAIN_RUNS for seed in range(4)]
    jobs += [(*run, 0, "strong") for run in LOAD_GAIN_RUNS]
    with ProcessPoolExecutor(2) as pool:
        lines = dict(zip(jobs, pool.map(graded_feedback_run, *zip(*jobs, strict=True)), strict=True))
    for motor_map, k_f, w in LOAD_GAIN_RUNS:
        print(f"{motor_map}, k_f {k_f}, w {w}:", flush=True)
        for seed in range(4):
            print(f"  seed {seed}: {lines[(motor_map, k_f, w, seed, 'weak')]}")
        print(f"  strong network, seed 0: {lines[(motor_map, k_f, w, 0, 'strong')]}")


#: A scan's run: (label, body, motor map, w, k_f); None keeps the preset's value.
BodyRun = tuple[str, PneumaticDesign, str, float | None, float | None]
#: The :data:`~pneumatic_alignment_search.STRONG_PACERS`, each with the seed's synergy and its own drawn w and k_f.
STRONG_PACER_RUNS: list[BodyRun] = [
    (name, search.design_from(body_values(p)), "paper_touchdown", p["w"], p["k_f"]) for name, p in STRONG_PACERS.items()
]
#: The runs of the ``lean`` scan.
LEAN_BODIES: list[BodyRun] = [
    ("shipped body", SHIPPED, "fill_in", None, None),
    ("muscles x0.4", with_muscles_scaled(SHIPPED, 0.4), "fill_in", None, None),
    ("muscles x0.28, damping 0.3", with_muscles_scaled(SHIPPED, 0.28, damping=0.3), "fill_in", None, None),
    *STRONG_PACER_RUNS,
]


def held_extensor_phases(run: Rollout, seconds: float = 25.0) -> tuple[float, float, float]:
    """Extensor phases (f(RG-E) > f(RG-F)) the load feedback held: over the last ``seconds``, all legs pooled.

    Returns the share of extensor phases longer than 1.5 x their median, the longest phase (s), and the share of
    env steps the foot is on the belt (>= 5 N) within those long phases (NaN without any). Resolution: one env step.
    """
    window = slice(-int(round(seconds / run.step_dt)), None)
    extensor = extensor_phase(run.cpg[window])
    on_belt = run.infos["foot_force"][window] >= STANCE_FORCE_N
    durations, standing = [], []
    for leg in range(extensor.shape[1]):
        for start, end in true_runs(extensor[:, leg]):
            durations.append((end - start) * run.step_dt)
            standing.append(on_belt[start:end, leg].mean())
    held = np.asarray(durations) > 1.5 * np.median(durations)
    on_belt_held = float(np.mean(np.asarray(standing)[held])) if held.any() else math.nan
    return float(held.mean()), float(max(durations)), on_belt_held


def roll_make_up(
    label: str, design: PneumaticDesign, motor_map: str, w: float | None, k_f: float | None, seed: int
) -> str:
    """One pace run (feedback, 0.75 m/s, 30 s): the roll over the last 10 s, the weight on the feet and the
    extensor phases the feedback held (:func:`held_extensor_phases`)."""
    run, report = belt_run(seed, w, k_f, motor_map, design)
    held, longest, held_on_belt = held_extensor_phases(run)
    roll = np.degrees(run.infos["roll"][-200:])
    amplitude = 2.0 * np.abs(np.fft.rfft(roll - roll.mean())) / len(roll)  # deg, per frequency bin
    freq = np.fft.rfftfreq(len(roll), run.step_dt)
    cycle = report.period
    pace_band = (freq > 0.9 / cycle) & (freq < 1.1 / cycle)
    slow = (freq > 0.0) & (freq < 0.7 / cycle)
    _, feet = lift_above_hanging_and_feet_share(run, design)
    return (
        f"{label}, strings at the {design.torso.string_ends}, seed {seed}: "
        f"{'fell' if run.fallen else ('paces' if is_pace(report) else 'no pace')}, cycle {cycle:.3f} s; roll sd "
        f"{roll.std():.1f} deg, strongest at {roll_period_s(run):.2f} s, largest amplitude at the pace cycle "
        f"{np.max(amplitude[pace_band]) if pace_band.any() else 0.0:.1f} deg and below it "
        f"{np.max(amplitude[slow]):.1f} deg; feet {feet:.2f} of the weight; extensor phases held past 1.5 x their "
        f"median {held:.2f} (longest {longest:.2f} s; foot on the belt in them {held_on_belt:.2f})"
    )


def lean_scan() -> None:
    """:data:`LEAN_BODIES` with centre and corner strings, seeds 0 and 1 (see the module docstring)."""
    jobs = [
        (label, replace(design, torso=replace(design.torso, string_ends=ends)), motor_map, w, k_f, seed)
        for label, design, motor_map, w, k_f in LEAN_BODIES
        for ends in ("centre", "corners")
        for seed in (0, 1)
    ]
    with ProcessPoolExecutor(2) as pool:
        for line in pool.map(roll_make_up, *zip(*jobs, strict=True)):
            print(line, flush=True)


#: Lateral foot lengths (m) of the ``feet`` scan, beyond the 20 mm end caps (0: the shipped spheres).
FOOT_WIDTHS = (0.06, 0.12)
#: (label, body, motor map, w, k_f, foot width) whose every claim the ``feet`` scan checks.
WIDE_FOOT_CLAIMS = [
    ("shipped body", SHIPPED, "fill_in", None, None, 0.12),
    *(
        (*run, width)
        for run in STRONG_PACER_RUNS
        for width in ((0.12, 0.16) if run[0].endswith("489 N/m") else (0.12,))
    ),
]


def wide_foot_claims(
    label: str, design: PneumaticDesign, motor_map: str, w: float | None, k_f: float | None, width: float
) -> str:
    """Every claim of one body on feet with a sole ``width`` long (one row of :data:`WIDE_FOOT_CLAIMS`)."""
    c = design_claims(design.with_legs(foot_width=width), w, motor_map, k_f)
    return (
        f"{label}, feet {1000 * width:.0f} mm wide: pronk {c.pronk}, stance in RG-E {c.stance_in_rg_e}; pace in "
        f"{c.paces} of 4 seeds, roll at the pace period in {c.rolls}, cycles x{c.cycles}, strong network "
        f"{'fails' if c.strong_fails else 'paces'}"
    )


def feet_scan() -> None:
    """Feet with a sole: the lean scan's roll make-up over :data:`FOOT_WIDTHS` (seeds 0-1), then every claim of
    :data:`WIDE_FOOT_CLAIMS` (see the module docstring)."""
    jobs = [
        (f"{label}, feet {1000 * width:.0f} mm wide", design.with_legs(foot_width=width), motor_map, w, k_f, seed)
        for label, design, motor_map, w, k_f in LEAN_BODIES
        if "x0.28" not in label
        for width in FOOT_WIDTHS
        for seed in (0, 1)
    ]
    with ProcessPoolExecutor(2) as pool:
        for line in pool.map(roll_make_up, *zip(*jobs, strict=True)):
            print(line, flush=True)
        for line in pool.map(wide_foot_claims, *zip(*WIDE_FOOT_CLAIMS, strict=True)):
            print(line, flush=True)


#: The runs of the ``gate_timing`` scan.
GATE_TIMING_BODIES: list[BodyRun] = [
    ("shipped body", SHIPPED, "fill_in", None, None),
    *((name, design, "fill_in", w, None) for name, (design, w) in QUICK_BODIES.items()),
    *STRONG_PACER_RUNS,
    *(
        (f"{name}, feet 160 mm wide", design.with_legs(foot_width=0.16), motor_map, w, k_f)
        for name, design, motor_map, w, k_f in STRONG_PACER_RUNS
        if name.endswith("489 N/m")
    ),
    ("loaded-stance body", LOADED_STANCE_DESIGN, "paper_touchdown", None, None),
    (
        "loaded-stance body, hard foot contact",
        LOADED_STANCE_DESIGN.with_legs(foot_contact=None),
        "paper_touchdown",
        None,
        None,
    ),
]


#: The figure the ``gate_timing`` scan writes (seed 0 of the shipped body and of the loaded-stance body).
GATE_TIMING_FIGURE = Path(__file__).resolve().parents[1] / "docs" / "pneumatic_gate_timing.png"


def gate_timing(
    label: str, design: PneumaticDesign, motor_map: str, w: float | None, k_f: float | None, seed: int
) -> tuple[str, np.ndarray, np.ndarray, float]:
    """One pace run (feedback, 0.75 m/s, 30 s) recorded every tick: a line with the eq. A5 gate at the end of the
    extensor phases and before it (:func:`~pneumatic_diagnosis.gate_at_extensor_end`, last 10 s) and LF's CPG cycle;
    the foot switch and the open gate per twentieth of the CPG cycle from the RG-E onset, (legs, 20) each; and the
    extensor phase's mean share of the cycle."""
    run = record_ticks(
        seconds=30.0,
        feedback=True,
        belt_speed=0.75,
        design=design,
        motor_map=motor_map,
        values=feedback_values(w, k_f),
        seed=seed,
    )
    at_end, before = gate_at_extensor_end(run)
    ticks = period_ms(run["rg"][:, 0, 1])  # period_ms counts samples: here 2 ms ticks
    assert ticks is not None, "LF's CPG holds no rhythm in this run"
    cycle = ticks * TICK_S
    extensor = extensor_phase(run["rg"])
    line = (
        f"{label}, seed {seed}: {'fell, ' if run['fell'] else ''}CPG cycle {cycle:.3f} s (x{cycle / OWN_CYCLE_S:.2f} "
        f"of its own); gate open in the last fifth of the extensor phases {at_end:.2f}, before it {before:.2f}"
    )
    on_belt = cycle_averages(run["force"] >= STANCE_FORCE_N, extensor)
    gate = cycle_averages(run["gate"] > 0.5, extensor)
    return line, on_belt, gate, float(extensor.mean())


def gate_timing_scan() -> None:
    """:data:`GATE_TIMING_BODIES`, seeds 0 and 1 (see the module docstring), and :data:`GATE_TIMING_FIGURE`."""
    jobs = [(*body, seed) for body in GATE_TIMING_BODIES for seed in (0, 1)]
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(gate_timing, *zip(*jobs, strict=True)))
    for line, *_ in results:
        print(line, flush=True)
    shown = ("shipped body", "loaded-stance body")
    by_label = {job[0]: result for job, result in zip(jobs, results, strict=True) if job[-1] == 0}
    panels: dict[str, dict[str, np.ndarray]] = {}
    for legs, rows in (("fore legs", slice(0, 2)), ("hind legs", slice(2, 4))):
        panels[legs] = {}
        for label in shown:
            _, on_belt, gate, _ = by_label[label]
            panels[legs][f"{label}: foot on the belt"] = on_belt[rows].mean(axis=0)
            panels[legs][f"{label}: eq. A5 gate open"] = gate[rows].mean(axis=0)
    extensor_share = float(np.mean([by_label[label][3] for label in shown]))
    path = cycle_profiles(
        panels,
        GATE_TIMING_FIGURE,
        ylabel="share of the cycles",
        shade_until=extensor_share,
        shade_label="RG-E leads (mean)",
        title="pace run, seed 0, last 10 s: cycles from each CPG's RG-E onset",
    )
    print(f"wrote {path}")


def loaded_stance_pace(seed: int) -> str:
    """One pace run of ``LOADED_STANCE_DESIGN`` (seed's synergy, preset, 0.75 m/s, 30 s): gait, cycle, roll, the
    torso's height above its hanging height, the feet's share of the weight and the lean onto the standing side."""
    run, report = belt_run(seed, None, None, "paper_touchdown", LOADED_STANCE_DESIGN)
    lift, feet = lift_above_hanging_and_feet_share(run, LOADED_STANCE_DESIGN)
    return (
        f"loaded-stance body, seed {seed}: {'fell' if run.fallen else report.label}, RF, LH, RH after LF "
        f"{np.round(report.relative_phase[1:], 2)}, cycle {report.period:.3f} s (x{report.period / OWN_CYCLE_S:.2f}), "
        f"roll period {roll_period_s(run):.3f} s; torso {1000 * lift:.0f} mm above its hanging height, feet "
        f"{feet:.2f} of the weight; lean onto the standing side {lean_onto_stance(run):+.2f}"
    )


def loaded_stance_scan() -> None:
    """``LOADED_STANCE_DESIGN`` (see the module docstring): every claim at w 0.03 (the preset) and 0.046, the pace
    runs' make-up over seeds 0-3, the load estimate and the strong network."""
    gains = (None, 0.046)
    with ProcessPoolExecutor(2) as pool:
        claims = list(pool.map(design_claims, [LOADED_STANCE_DESIGN] * 2, gains, ["paper_touchdown"] * 2))
        paces = list(pool.map(loaded_stance_pace, range(4)))
    for w, c in zip(gains, claims, strict=True):
        print(
            f"loaded-stance body, w {w or 'of the preset'}: pronk {c.pronk}, stance in RG-E {c.stance_in_rg_e}; "
            f"pace in {c.paces} of 4 seeds, roll at the pace period in {c.rolls}, cycles x{c.cycles}, strong network "
            f"{'fails' if c.strong_fails else 'paces'}",
            flush=True,
        )
    for line in paces:
        print(line)
    correlation = leg_load_correlation(design=LOADED_STANCE_DESIGN, motor_map="paper_touchdown")
    print(f"loaded-stance body: load estimate against the foot force, per leg {np.round(correlation, 2)}")


#: When the lateral pushes start (s): eight times over one 0.47 s CPG cycle, after the gait has settled.
PUSH_TIMES = tuple(15.0 + 0.06 * k for k in range(8))


#: Tonic drives of the ``drive`` scan (the preset: 1.9, the paper's 0.47 s CPG cycle).
DRIVES = (1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.4)
#: The bodies of the ``drive`` and ``seeds`` scans by label: (motor map, design; None is the shipped body).
DRIVE_BODIES: dict[str, tuple[str, PneumaticDesign | None]] = {
    "shipped body": ("fill_in", None),
    "loaded_stance": ("paper_touchdown", LOADED_STANCE_DESIGN),
}


def drive_run(body: str, coupling: str, drive: float, seed: int) -> tuple[bool, float, float]:
    """One run of the ``drive`` scan: (paces without a fall, footfall cycle s, roll period s)."""
    noise = 0.01 if seed else 0.0
    run, report = belt_run(seed, None, None, *DRIVE_BODIES[body], coupling, 20.0, drive=drive, reset_noise_scale=noise)
    return bool(is_pace(report) and not run.fallen), float(report.period), roll_period_s(run)


def drive_scan() -> None:
    jobs = [(body, c, d, seed) for body in DRIVE_BODIES for c in ("weak", "strong") for d in DRIVES for seed in (0, 1)]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(drive_run, *zip(*jobs, strict=True)), strict=True))
    for body in DRIVE_BODIES:
        print(f"{body}:")
        for coupling in ("weak", "strong"):
            cells = []
            for d in DRIVES:
                both = [runs[(body, coupling, d, seed)] for seed in (0, 1)]
                paces = sum(paced for paced, _, _ in both)
                cycles = "/".join(f"{cycle:.2f}" for _, cycle, _ in both)
                rolls = "/".join(f"{roll:.2f}" for _, _, roll in both)
                cells.append(f"d {d}: pace {paces}/2, cycle {cycles} s, roll {rolls} s")
            print(f"  {coupling} network: " + "; ".join(cells), flush=True)


def seed_run(body: str, coupling: str, seed: int) -> tuple[bool, float, float]:
    """One run of the ``seeds`` scan: (paces without a fall, cycles off the pace pattern, footfall cycle s)."""
    run, report = belt_run(seed, None, None, *DRIVE_BODIES[body], coupling, 30.0 if coupling == "weak" else 20.0)
    return bool(is_pace(report) and not run.fallen), PACE.deviation(report.relative_phase), float(report.period)


def seeds_scan(seeds: range = range(12)) -> None:
    jobs = [(body, c, seed) for body in DRIVE_BODIES for c in ("weak", "strong") for seed in seeds]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(seed_run, *zip(*jobs, strict=True)), strict=True))
    for body in DRIVE_BODIES:
        for coupling in ("weak", "strong"):
            rs = [runs[(body, coupling, seed)] for seed in seeds]
            print(
                f"{body}, {coupling} network: pace in {sum(r[0] for r in rs)} of {len(rs)} seeds; "
                f"{min(r[1] for r in rs):.3f}-{max(r[1] for r in rs):.3f} off the pattern, "
                f"cycles {min(r[2] for r in rs):.3f}-{max(r[2] for r in rs):.3f} s",
                flush=True,
            )


def survives_push(feedback: bool, start: float, force: float) -> bool:
    """Whether the shipped body stays up for 5 s after a sideways push of ``force`` N for 0.1 s at ``start``."""
    run, _ = pneumatic_run(start + 5.0, feedback=feedback, belt_speed=0.75, push=(start, 0.1, (0.0, force, 0.0)))
    return not run.fallen


def critical_push(case: tuple[bool, float], low: float = 40.0, high: float = 160.0, halvings: int = 6) -> float:
    """The largest push (N, to within (high - low) / 2**halvings) survived, for (feedback, start time)."""
    feedback, start = case
    if not survives_push(feedback, start, low):
        return low
    for _ in range(halvings):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if survives_push(feedback, start, middle) else (low, middle)
    return low


def lateral_push_scan() -> None:
    cases = [(feedback, t) for feedback in (True, False) for t in PUSH_TIMES]
    with ProcessPoolExecutor(2) as pool:
        critical = dict(zip(cases, pool.map(critical_push, cases), strict=True))
    for feedback in (True, False):
        forces = [critical[(feedback, t)] for t in PUSH_TIMES]
        print(
            f"feedback {'on ' if feedback else 'off'}: largest sideways push survived (N for 0.1 s) at "
            f"{', '.join(f'{t:.2f}' for t in PUSH_TIMES)} s: {', '.join(f'{f:.0f}' for f in forces)}; "
            f"median {np.median(forces):.0f} N"
        )


#: The ``feedback_gate`` scan's bodies and feedback gains (None: the preset's).
GATE_RUNS: tuple[tuple[str, float | None], ...] = (
    ("shipped body", None),
    ("shipped body", 0.1),
    ("shipped body", 0.3),
    ("loaded_stance", None),
)


def gated_run(body: str, w: float | None, gate: str, coupling: str, seed: int) -> tuple[bool, float, float, float]:
    """One run of the ``feedback_gate`` scan: (paces without a fall, footfall cycle / the CPGs' own, roll period /
    footfall cycle, smallest stance share in RG-E over the feet)."""
    motor_map, design = DRIVE_BODIES[body]
    seconds = 30.0 if coupling == "weak" else 20.0
    run, report = belt_run(seed, w, None, motor_map, design, coupling, seconds, feedback_gate=gate)
    paced = bool(is_pace(report) and not run.fallen)
    share = float(np.min(stance_share_in_extensor_phase(run)))
    return paced, report.period / OWN_CYCLE_S, roll_period_s(run) / report.period, share


def feedback_gate_scan() -> None:
    """:data:`GATE_RUNS` with each eq. A5 gate: the weak network over seeds 0-3, the strong one over seeds 0-1."""
    jobs = [
        (body, w, gate, coupling, seed)
        for body, w in GATE_RUNS
        for gate in FEEDBACK_GATES
        for coupling, seeds in (("weak", range(4)), ("strong", range(2)))
        for seed in seeds
    ]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(gated_run, *zip(*jobs, strict=True)), strict=True))
    for body, w in GATE_RUNS:
        for gate in FEEDBACK_GATES:
            weak = [runs[(body, w, gate, "weak", seed)] for seed in range(4)]
            strong = [runs[(body, w, gate, "strong", seed)] for seed in range(2)]
            print(
                f"{body}, w {'preset' if w is None else w}, gate {gate}: pace in {sum(r[0] for r in weak)} of 4 "
                f"seeds, cycles x{min(r[1] for r in weak):.2f}-{max(r[1] for r in weak):.2f} of the CPGs' own, roll "
                f"period x{min(r[2] for r in weak):.2f}-{max(r[2] for r in weak):.2f} of the footfall cycle, stance "
                f"in RG-E >= {min(r[3] for r in weak):.2f}; strong network paces in {sum(r[0] for r in strong)} of 2 "
                f"(cycles x{min(r[1] for r in strong):.2f}-{max(r[1] for r in strong):.2f})",
                flush=True,
            )


#: The string spreads of the ``roll_stiffness`` scan (None: the shipped centre strings; else corner strings,
#: ``PneumaticTorso(string_ends="corners", string_spread=...)``, whose roll stiffness grows with the spread squared).
SPREADS: tuple[float | None, ...] = (None, 0.4, 0.5, 0.55, 0.6, 0.7)
#: The CPG starts of the ``roll_stiffness`` scan: the paper's in-phase start and one off it by up to 1 mV.
CPG_STARTS = ("in_phase", "perturbed")


def roll_stiffness_run(spread: float | None, coupling: str, drive: float, start: str, seed: int) -> PaceRun:
    """One run of the ``roll_stiffness`` scan: :func:`~bioloco_gym.claims.pneumatic.steady_pace_run`."""
    return steady_pace_run(corner_strings_design(spread), coupling, seed, start, drive)


def roll_stiffness_scan(seeds: range = range(8)) -> None:
    """The ``roll_stiffness`` scan (see the module docstring)."""
    print("the body's own roll, every valve at 50 %, the roll rate kicked 0.5 rad/s on the 0.75 m/s belt:")
    for spread in SPREADS:
        period, largest, left = free_roll(0.5, 0.75, design=corner_strings_design(spread))
        swing = "no swing back" if period is None else f"swings at {period:.2f} s"
        print(f"  strings {spread or 'centre'}: rolls {largest:.2f} deg, {swing}, {left:.2f} of it left 3-4 s on")
    preset_drive = preset_named("pneumatic_fukuoka2022_weak").values["drive"]
    jobs = [
        (sp, c, preset_drive, st, seed)
        for sp in SPREADS
        for c in ("weak", "strong")
        for st in CPG_STARTS
        for seed in seeds
    ]
    jobs += [
        (0.5, c, d, "perturbed", seed)
        for c, ds in (("weak", (1.7, 2.1)), ("strong", (2.1, 2.3, 2.5)))
        for d in ds
        for seed in seeds
    ]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(roll_stiffness_run, *zip(*jobs, strict=True)), strict=True))

    def cell(rs: list[PaceRun]) -> str:
        labels = [r.label for r in rs]
        others = ", ".join(f"{labels.count(label)} {label}" for label in sorted(set(labels) - {"pace"}))
        cycle = float(np.median([r.period for r in rs]))
        paced, steady = sum(r.paced for r in rs), labels.count("pace")
        return f"pace {paced}/{len(rs)}, steady {steady}/{len(rs)} ({others or '-'}), {cycle:.3f} s"

    print(
        f"pace with feedback (0.75 m/s, 30 s, seeds {seeds.start}-{seeds.stop - 1}; by the issue's criterion, "
        "then stride by stride):"
    )
    for spread in SPREADS:
        for coupling in ("weak", "strong"):
            cells = [cell([runs[(spread, coupling, preset_drive, st, s)] for s in seeds]) for st in CPG_STARTS]
            print(
                f"  strings {spread or 'centre'}, {coupling}: "
                + "; ".join(f"{st} {c}" for st, c in zip(CPG_STARTS, cells, strict=True)),
                flush=True,
            )
    print("corner strings 0.5, perturbed start, the tonic drive moving each network's cycle:")
    for coupling, drives in (("weak", (1.7, preset_drive, 2.1)), ("strong", (preset_drive, 2.1, 2.3, 2.5))):
        for d in drives:
            print(f"  {coupling}, d {d}: {cell([runs[(0.5, coupling, d, 'perturbed', s)] for s in seeds])}", flush=True)


def placed_run(spread: float | None, coupling: str, start: str, seed: int) -> PaceRun:
    """One run of the ``placed`` scan: :func:`~bioloco_gym.claims.pneumatic.steady_pace_run`, set down at 5 s."""
    return steady_pace_run(corner_strings_design(spread), coupling, seed, start, placed_at=PLACED_AT_S)


def placed_scan(seeds: range = range(8)) -> None:
    """The ``placed`` scan (see the module docstring)."""
    jobs = [(sp, c, st, seed) for sp in (None, 0.5) for c in ("weak", "strong") for st in CPG_STARTS for seed in seeds]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(placed_run, *zip(*jobs, strict=True)), strict=True))
    print(
        f"set down on the 0.75 m/s belt at {PLACED_AT_S:.0f} s, feedback on, 30 s on the belt, seeds "
        f"{seeds.start}-{seeds.stop - 1} (pace by the issue's criterion / steady stride by stride, median cycle):"
    )
    for spread in (None, 0.5):
        for coupling in ("weak", "strong"):
            for st in CPG_STARTS:
                rs = [runs[(spread, coupling, st, s)] for s in seeds]
                print(
                    f"  strings {spread or 'centre'}, {coupling}, {st}: {sum(r.paced for r in rs)} / "
                    f"{sum(r.label == 'pace' for r in rs)} of {len(rs)}, "
                    f"{float(np.median([r.period for r in rs])):.3f} s",
                    flush=True,
                )


#: The belts of the ``tow`` scan, m/s.
TOW_BELTS = (0.3, 0.4, 0.5, 0.6, 0.75, 1.0)


def tow_run(belt: float, feedback: bool, seed: int, damping: float | None) -> tuple[float, str, float]:
    """One run of the ``tow`` scan (30 s): the strings' mean fore-aft pull over the last 10 s (share of the weight),
    the gait (pace or pronk by the issue's criterion, else the label) and the footfall cycle."""
    design = PneumaticDesign() if damping is None else PneumaticDesign().with_legs(damping=damping)
    run, report = pneumatic_run(30.0, seed=seed, feedback=feedback, belt_speed=belt, design=design)
    gait = "pace" if is_pace(report) else "pronk" if is_pronk(report) else report.label
    return tow_share(run), gait + (" (fell)" if run.fallen else ""), float(report.period)


def tow_scan(seeds: range = range(2)) -> None:
    """The ``tow`` scan (see the module docstring)."""
    jobs: list[tuple[float, bool, int, float | None]] = [
        (v, fb, s, None) for fb in (False, True) for v in TOW_BELTS for s in seeds
    ]
    jobs += [(v, True, s, c) for c in (0.5, 0.3) for v in (0.4, 0.75) for s in seeds]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(tow_run, *zip(*jobs, strict=True)), strict=True))
    print(
        f"the strings' mean fore-aft pull (share of the weight, + forward), seeds {seeds.start}-{seeds.stop - 1}, 30 s:"
    )
    for (belt, feedback, seed, damping), (tow, gait, cycle) in runs.items():
        body = "shipped body" if damping is None else f"damping {damping}"
        print(f"  {body}, belt {belt} m/s, feedback {feedback}, seed {seed}: {tow:+.3f}, {gait}, {cycle:.3f} s")


def on_a_trolley(design: PneumaticDesign) -> PneumaticDesign:
    """``design`` with its string anchors on a trolley that follows the torso (no tow; the robot at its own speed)."""
    return replace(design, torso=replace(design.torso, anchors_follow=True))


#: The bodies of the ``trolley`` scan: (body, motor map).
TROLLEY_BODIES = {
    "shipped body": (PneumaticDesign(), "fill_in"),
    "corner strings 0.5": (CORNER_STRINGS_DESIGN, "fill_in"),
    "loaded_stance": (LOADED_STANCE_DESIGN, "paper_touchdown"),
}


def trolley_run(body: str, trolley: bool, feedback: bool, seed: int) -> str:
    """One run of the ``trolley`` scan (30 s; the pronk run's 1.0 m/s belt without feedback, the pace run's 0.75
    m/s with it): the gait by the issue's criteria, the stride label, the speed over the belt, the tow, the weight
    on the feet."""
    design, motor_map = TROLLEY_BODIES[body]
    design = on_a_trolley(design) if trolley else design
    belt = 0.75 if feedback else 1.0
    run, report = pneumatic_run(30.0, seed=seed, feedback=feedback, belt_speed=belt, design=design, motor_map=motor_map)
    gait = "pace" if is_pace(report) else "pronk" if is_pronk(report) else "-"
    speed = float(np.mean(run.x_velocity[-int(10.0 / run.step_dt) :]))
    feet = lift_above_hanging_and_feet_share(run, design)[1]
    fell = ", fell" if run.fallen else ""
    return (
        f"{gait} ({report.label}), {speed:.2f} m/s over the belt, tow {tow_share(run):+.3f}, feet {feet:.2f}, "
        f"cycle {report.period:.3f} s{fell}"
    )


def trolley_scan(seeds: range = range(4)) -> None:
    """The ``trolley`` scan (see the module docstring)."""
    jobs = [(b, t, fb, s) for b in TROLLEY_BODIES for t in (False, True) for fb in (False, True) for s in seeds]
    with ProcessPoolExecutor(2) as pool:
        runs = list(pool.map(trolley_run, *zip(*jobs, strict=True)))
    for (body, trolley, feedback, seed), line in zip(jobs, runs, strict=True):
        strings = "anchors on a trolley" if trolley else "fixed anchors"
        print(f"  {body}, {strings}, feedback {feedback}, seed {seed}: {line}", flush=True)


#: Feedback gains of the ``tow_free_gain`` scan (``None``: the same run without feedback; the preset: 0.03).
TOW_FREE_GAINS = (None, 0.01, 0.02, 0.03, 0.04, 0.05, 0.1, 0.2, 0.3, 0.5)


class GainRun(NamedTuple):
    """One run of the ``tow_free_gain`` scan."""

    paced: bool  # by the criterion, without a fall
    label: str  # stride by stride
    footfall_cycle_s: float
    cpg_cycle_s: float
    stance_in_rg_e: np.ndarray  # (legs,) share of each foot's stance
    lift_m: float  # torso above its hanging height
    feet_share: float  # of the weight
    fell: bool


def tow_free_gain_run(w: float | None, seed: int) -> GainRun:
    """The tow-free option body's pace run (``claims.pneumatic.tow_free_pace_run``) at feedback gain ``w``; ``None``:
    the same run without feedback."""
    if w is None:
        run, report = pneumatic_run(30.0, seed=seed, feedback=False, belt_speed=0.75, design=TOW_FREE_DESIGN)
    else:
        run, report = tow_free_pace_run(seed, w)
    lift, feet = lift_above_hanging_and_feet_share(run, TOW_FREE_DESIGN)
    return GainRun(
        paced=bool(is_pace(report) and not run.fallen),
        label=report.label,
        footfall_cycle_s=float(report.period),
        cpg_cycle_s=cpg_cycle_s(run),
        stance_in_rg_e=stance_share_in_extensor_phase(run),
        lift_m=lift,
        feet_share=feet,
        fell=run.fallen,
    )


def span(values: Sequence[float] | np.ndarray, scale: float = 1.0, digits: int = 3) -> str:
    """\"low-high\" of ``values`` times ``scale``, to ``digits`` decimals."""
    return f"{scale * min(values):.{digits}f}-{scale * max(values):.{digits}f}"


def tow_free_gain_scan(seeds: range = range(4)) -> None:
    """The ``tow_free_gain`` scan (see the module docstring)."""
    jobs = [(w, s) for w in TOW_FREE_GAINS for s in seeds]
    with ProcessPoolExecutor(2) as pool:
        runs = dict(zip(jobs, pool.map(tow_free_gain_run, *zip(*jobs, strict=True)), strict=True))
    print(f"TOW_FREE_DESIGN, weak network, 0.75 m/s belt, 30 s, seeds {seeds.start}-{seeds.stop - 1}:")
    for w in TOW_FREE_GAINS:
        rs = [runs[(w, s)] for s in seeds]
        stance = np.array([r.stance_in_rg_e for r in rs])
        fore, hind = span(stance[:, :2].ravel(), digits=2), span(stance[:, 2:].ravel(), digits=2)
        cpg = [r.cpg_cycle_s for r in rs]
        lift, feet = span([r.lift_m for r in rs], 1000.0, 0), span([r.feet_share for r in rs], digits=2)
        print(
            f"  {'no feedback' if w is None else f'w {w}'}: pace {sum(r.paced for r in rs)} of {len(rs)} "
            f"(stride by stride {sum(r.label == 'pace' for r in rs)}), footfall cycle "
            f"{span([r.footfall_cycle_s for r in rs])} s, CPG cycle {span(cpg)} s "
            f"(x{span([c / OWN_CYCLE_S for c in cpg], digits=2)}), stance in RG-E fore {fore} hind {hind}, torso "
            f"{lift} mm above hanging, feet {feet} of the weight, falls {sum(r.fell for r in rs)}",
            flush=True,
        )


#: The scans that are not one lever on every claim (not in ``all``), by name.
NAMED_SCANS = {
    "lateral_push": lateral_push_scan,
    "lean": lean_scan,
    "feet": feet_scan,
    "gate_timing": gate_timing_scan,
    "loaded_stance": loaded_stance_scan,
    "feedback_gain": feedback_gain_scan,
    "load_gain": load_gain_scan,
    "drive": drive_scan,
    "seeds": seeds_scan,
    "feedback_gate": feedback_gate_scan,
    "roll_stiffness": roll_stiffness_scan,
    "placed": placed_scan,
    "tow": tow_scan,
    "trolley": trolley_scan,
    "tow_free_gain": tow_free_gain_scan,
}


def main() -> None:
    scan = sys.argv[1] if len(sys.argv) > 1 else "all"
    if scan in NAMED_SCANS:
        NAMED_SCANS[scan]()
        return
    chosen = SCANS if scan == "all" else (scan,)
    runs = [v for s in chosen for v in variants(s)]
    with ProcessPoolExecutor(2) as pool:
        for (label, _, _), c in zip(runs, pool.map(claims_of, runs), strict=True):
            print(
                f"{label}: pronk {c.pronk}, stance in RG-E {c.stance_in_rg_e}; pace in {c.paces} of 4 seeds, roll at "
                f"the pace period in {c.rolls}, cycles x{c.cycles}, strong network "
                f"{'fails' if c.strong_fails else 'paces'}",
                flush=True,
            )


if __name__ == "__main__":
    main()
