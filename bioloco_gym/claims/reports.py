"""``bioloco claims <robot>``: every number of the README's claim sections, measured, as lines of text.

Each report runs the claims' runs (:mod:`bioloco_gym.claims.runs`, shared with the tests through its cache when
called in one process) and yields its lines as they are measured, so a long report shows progress. The README's
tables are pasted from these lines. Times on one core: Lilibot ~20 s, DACBOT ~1 minute, pneumatic ~1.5 minutes, ML-CPG
~30 s, UBot ~1 minute.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import replace
from typing import Any

import numpy as np

from bioloco_gym.analysis.criteria import TROT, is_pace
from bioloco_gym.analysis.oscillators import oscillator_phases
from bioloco_gym.bench.conditions import CONDITIONS
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims import dacbot, lilibot, mlcpg, pneumatic, ubot
from bioloco_gym.claims.runs import crossed, furthest_x, time_at_x
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS, LilibotDesign
from bioloco_gym.envs.mlcpg_body import SLOPE_COURSE
from bioloco_gym.envs.pneumatic_model import (
    CORNER_STRINGS_DESIGN,
    TOW_FREE_DESIGN,
    TOW_FREE_STEPPING_DESIGN,
    PneumaticDesign,
)

#: Payload centres along Lilibot's trunk (m; 0 the trunk's middle, the default; -0.022 over the trunk's centre of
#: mass): the paper does not say where its 1.25 kg sat.
PAYLOAD_PLACEMENTS = (-0.04, -0.022, 0.0, 0.02, 0.04)


def _fmt(values: Any, digits: int = 2, sep: str = ", ") -> str:
    return sep.join(f"{v:.{digits}f}" for v in values)


# --------------------------------------------------------------------------------------------------- Lilibot
def lilibot_report() -> Iterator[str]:
    """Seed 004's claims per leg orientation (markdown tables), the tilting plane, and the payload's placement."""
    paper_eps = {
        c.kwargs["leg_config"]: c.paper["specific_resistance"]
        for c in CONDITIONS[lilibot.ENV_ID]
        if "specific_resistance" in c.paper
    }
    yield (
        "| orientation | gait | phases RF, LH, RH (cycles after LF) | max deviation from trot | settled at (s) "
        "| stride (s) | duty factors | speed (m/s) | specific resistance [paper] |"
    )
    yield "|---|---|---|---|---|---|---|---|---|"
    for cfg in LEG_CONFIGS:
        run, g = lilibot.lilibot_run(leg_config=cfg)
        settled = "never" if g.converged_at is None else f"{g.converged_at:.1f}"
        yield (
            f"| {cfg} | {g.label} | {_fmt(g.relative_phase[1:])} | {TROT.deviation(g.relative_phase):.3f} "
            f"| {settled} | {g.period:.2f} | {_fmt(g.duty_factor, sep=' ')} | {run.distance / run.duration:.3f} "
            f"| {lilibot.specific_resistance_of(run):.1f} [{paper_eps[cfg]}] |"
        )
    yield ""
    yield (
        "| orientation | random-phase seeds trotting (of 6) | deviations | feedback off: stepping legs, "
        "max CPG phase drift | payload 1.25 kg: gait, deviation |"
    )
    yield "|---|---|---|---|---|"
    for cfg in LEG_CONFIGS:
        deviations = [
            TROT.deviation(lilibot.lilibot_run(leg_config=cfg, cpg_init="random", seed=s)[1].relative_phase)
            for s in range(6)
        ]
        unfed, unfed_gait = lilibot.lilibot_run(leg_config=cfg, feedback=False)
        _, loaded = lilibot.lilibot_run(leg_config=cfg, payload_kg=1.25)
        yield (
            f"| {cfg} | {sum(d <= 0.12 for d in deviations)} | {_fmt(deviations, 3, ' ')} "
            f"| {sum(unfed_gait.stepping)}, {lilibot.cpg_phase_drift(unfed):.4f} "
            f"| {loaded.label}, {TROT.deviation(loaded.relative_phase):.3f} |"
        )
    yield ""
    for vestibular in (True, False):
        pitch, roll, _ = lilibot.tilt_run(vestibular)
        read_pitch, read_roll = lilibot.TILT_READ_S
        yield (
            f"tilting plane, vestibular={vestibular}: body pitch at {read_pitch} s (plane 10 deg) {pitch:.2f} deg, "
            f"body roll at {read_roll} s (plane 10 deg) {roll:.2f} deg"
        )
    yield ""
    for compliant in (True, False):
        push = lilibot.push_run(compliant)
        give, left = lilibot.push_deflection_deg(push)
        start, duration, force = lilibot.PUSH
        yield (
            f"hand push {abs(force[2]):.0f} N down on the trunk, {start:.1f}-{start + duration:.1f} s, "
            f"compliant={compliant}: "
            f"largest joint deflection at the end of the push {give:.2f} deg, {left:.3f} deg left at "
            f"{push.duration:.0f} s; fell {push.fallen}"
        )
    yield ""
    yield from _payload_placements()


def _payload_placements(seeds: tuple[int, ...] = (0, 1)) -> Iterator[str]:
    """Max deviation from the trot (per seed) with the 1.25 kg payload at each of :data:`PAYLOAD_PLACEMENTS`."""
    yield "| orientation | " + " | ".join(f"payload at x = {x * 100:+.1f} cm" for x in PAYLOAD_PLACEMENTS) + " |"
    yield "|---|" + "---|" * len(PAYLOAD_PLACEMENTS)
    base = LilibotDesign()
    for cfg in LEG_CONFIGS:
        cells = []
        for x in PAYLOAD_PLACEMENTS:
            design = replace(base, trunk=replace(base.trunk, payload_x=x))
            runs = [lilibot.lilibot_run(leg_config=cfg, payload_kg=1.25, design=design, seed=s) for s in seeds]
            deviations = [TROT.deviation(g.relative_phase) for _, g in runs]
            fell = any(r.fallen for r, _ in runs)
            cells.append(_fmt(deviations, 3, " / ") + (" (fell)" if fell else ""))
        yield f"| {cfg} | " + " | ".join(cells) + " |"


# ---------------------------------------------------------------------------------------------------- DACBOT
def _dacbot_gait(run: Rollout, t0: float, t1: float) -> str:
    g = run.gait_between(t0, t1)
    return f"{g.label}, phase {g.relative_phase[1]:.2f}, {dacbot.stepping_hz(g):.3f} Hz, duty {g.duty_factor[0]:.2f}"


def _hz(run: Rollout, times: tuple[float, ...]) -> list[list[float]]:
    return [np.round(dacbot.cpg_hz(run, t), 3).tolist() for t in times]


def dacbot_report() -> Iterator[str]:
    """Seed 002's claims: the reflex alone, the adaptive CPGs, the sensor failure, the belt change, asymmetries."""
    reflex = dacbot.dacbot_run(60.0, controller="reflex")
    yield f"reflex, 40-60 s: {_dacbot_gait(reflex, 40, 60)}; fell {reflex.fallen}"
    yield f"speed over the belt (last 20 s): {dacbot.speed_over_belt(reflex):.3f} m/s"
    yield f"stance foot slip over the belt: {dacbot.stance_slip(reflex):.3f} m/s"
    for design in ("default", "belt_adaptive"):
        shares = [
            100 * dacbot.flight_share(dacbot.dacbot_run(60.0, controller="reflex", belt_speed=belt, design=design))
            for belt in (dacbot.BELT, 0.37)
        ]
        yield f"{design} body, reflex: both feet off the belt {_fmt(shares, 1, ' / ')} % of the time at 0.21 / 0.37 m/s"
    labels = [
        dacbot.dacbot_run(60.0, values=(("motor_gain", g), ("aea_threshold", a)), controller="reflex")
        .gait_between(40, 60)
        .label
        for g, a in dacbot.NEIGHBOURHOOD
    ]
    yield f"neighbourhood G x Theta_A: {labels.count('alternating')}/{len(labels)} alternating"
    failed = dacbot.dacbot_run(60.0, controller="reflex", sensor_failure_time=30.0)
    yield f"reflex after a sensor failure at 30 s: stepping {failed.gait_between(40, 60).stepping}"

    adaptive = dacbot.dacbot_run(60.0)
    yield f"adaptive: CPG Hz at 0 / 20 / 30 / 45 / 60 s: {_hz(adaptive, (0.05, 20, 30, 45, 60))}"
    phases = oscillator_phases(adaptive.cpg[-100:, :, :2])
    lag = np.mod(phases[:, 1] - phases[:, 0], 1.0)
    yield f"adaptive: left-right CPG lag over the last 5 s {lag.min():.2f}-{lag.max():.2f} cycles"
    frozen = dacbot.dacbot_run(60.0, values=(("learning_rate", 0.0),))
    yield f"mu = 0: CPG Hz at 60 s {_hz(frozen, (60,))[0]}"
    takeover = dacbot.dacbot_run(145.0, sensor_failure_time=110.0)
    yield f"failure at 110 s: fell {takeover.fallen}; 112-145 s: {_dacbot_gait(takeover, 112, 145)}"
    belt = dacbot.dacbot_run(100.0, belt_speed=dacbot.BELT_CHANGE)
    yield f"belt 0.21 -> 0.37: stepping {_dacbot_gait(belt, 40, 60)} -> {_dacbot_gait(belt, 80, 100)}"
    yield f"belt 0.21 -> 0.37: CPG Hz at 60 / 72 / 100 s {_hz(belt, (60, 72, 100))}"
    # The searched body of the model card (choice 8), from the exact start and from disturbed ones.
    for seed in (None, *dacbot.DISTURBED_SEEDS):
        start = dacbot.start_kwargs(seed)
        run = dacbot.dacbot_run(100.0, belt_speed=dacbot.BELT_CHANGE, design="belt_adaptive", **start)
        slow, settled, spread = dacbot.belt_change_response(run)
        yield (
            f"belt_adaptive body, {'exact start' if seed is None else f'disturbed start, seed {seed}'}: CPG Hz "
            f"{_fmt(slow, 3)} -> {_fmt(settled, 3)} (x{_fmt(settled / slow, 3)}), spread after 72 s {_fmt(spread, 3)}"
        )
    asymmetries: tuple[tuple[str, dict[str, Any]], ...] = (
        ("197 g left shank", {"added_mass": (0.197, 0.0)}),
        ("197 g right shank", {"added_mass": (0.0, 0.197)}),
        ("band left thigh", {"elastic_band": (39.4, 0.0)}),
        ("band right thigh", {"elastic_band": (0.0, 39.4)}),
    )
    for name, kwargs in asymmetries:
        run = dacbot.dacbot_run(60.0, **kwargs)
        yield f"{name}: {_dacbot_gait(run, 30, 60)}; left, right steps {_fmt(dacbot.leg_step_hz(run), 3)} Hz"


# ------------------------------------------------------------------------------------------ pneumatic quadruped
#: The section-3 conditions of the first lines: name and ``gym.make`` keywords.
PNEUMATIC_CONDITIONS: dict[str, dict[str, Any]] = {
    "no feedback, belt 1.0 m/s": {"feedback": False, "belt_speed": 1.0},
    "feedback, belt 0.75 m/s": {"feedback": True, "belt_speed": 0.75},
    "feedback, suspended": {"feedback": True, "suspended": True},
    "strong coupling, feedback, belt 0.75 m/s": {"feedback": True, "belt_speed": 0.75, "coupling": "strong"},
}


def _last_roll_deg(run: Rollout, seconds: float = 10.0) -> np.ndarray:
    """The body roll over the last ``seconds``, deg."""
    return np.rad2deg(run.infos["roll"][-int(seconds / run.step_dt) :])


def pneumatic_report() -> Iterator[str]:
    """Seed 000's claims: the section-3 conditions, the pace runs per seed, the touch-down synergy, the strings.

    The synergy lines (``motor_map="paper_touchdown"``): the load estimate, and the pace over a range of the fill-in
    feedback gain w. The strings lines: both networks' pace, by the issue's criterion and stride by stride, on the
    roll-stiff corner strings, on the shipped ones and on the tow-free option body.
    """
    for name, kwargs in PNEUMATIC_CONDITIONS.items():
        run, g = pneumatic.pneumatic_run(**kwargs)
        spread = np.nanmax(g.phase_spread) if g.n_strides else float("nan")
        yield (
            f"{name}: {g.label}; RF, LH, RH after LF {_fmt(g.relative_phase[1:])} (spread {spread:.2f}); "
            f"footfall cycle {g.period:.3f} s; CPG cycle {pneumatic.cpg_cycle_s(run):.3f} s; duty "
            f"{_fmt(g.duty_factor, sep=' ')}; CPG RG-F spread {np.ptp(run.cpg[-100:, :, 0], axis=1).max():.3f}; "
            f"roll std {np.std(_last_roll_deg(run)):.1f} deg; fell {run.fallen}"
        )
    # The pace test's runs: 30 s with feedback on the 0.75 m/s belt, one per seed.
    for seed in pneumatic.PACE_SEEDS:
        run, g = pneumatic.pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75)
        yield (
            f"pace run, seed {seed}: RF, LH, RH after LF {_fmt(g.relative_phase[1:])}; "
            f"footfall cycle {g.period:.3f} s; CPG cycle {pneumatic.cpg_cycle_s(run):.3f} s; "
            f"roll period {pneumatic.roll_period_s(run):.3f} s, "
            f"peak-to-peak {np.ptp(_last_roll_deg(run)):.0f} deg; the strings' tow {pneumatic.tow_share(run):+.3f} "
            f"of the weight; the feet rise {_fmt(1000 * pneumatic.swing_height(run), digits=1)} mm in a cycle; "
            f"fell {run.fallen}"
        )
    # The tow test's other runs: the pronk (30 s, 1.0 m/s) and the loaded-stance option body's pace runs.
    unfed, _ = pneumatic.pneumatic_run(seconds=30.0, feedback=False, belt_speed=1.0)
    loaded = [
        pneumatic.tow_share(pneumatic.loaded_stance_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75)[0])
        for seed in pneumatic.PACE_SEEDS
    ]
    yield (
        f"the strings' tow (share of the weight, + forward): pronking at 1.0 m/s {pneumatic.tow_share(unfed):+.3f}; "
        f"the loaded-stance body pacing at 0.75 m/s {_fmt(loaded, digits=3)}"
    )
    # The paper's protocol: in the air on the harness, then set down on the 0.75 m/s belt (the set-down test's runs,
    # and the strong network's, its CPGs a little apart so that they pace in the air).
    strong: dict[str, Any] = {"coupling": "strong", "cpg_init": "perturbed"}
    for seed in pneumatic.PACE_SEEDS:
        parts = []
        for name, kwargs in (("weak", {}), ("strong", strong)):
            run, g = pneumatic.placed_run(seed=seed, feedback=True, **kwargs)
            touched = pneumatic.in_the_air(run)[0].any()
            parts.append(
                f"{name} network: in the air {'a foot touched' if touched else 'no foot touched'}, the CPGs "
                f"{pneumatic.cpg_gait_in_the_air(run).label}; on the belt {g.label}, RF, LH, RH after LF "
                f"{_fmt(g.relative_phase[1:])}, footfall cycle {g.period:.3f} s, pace {is_pace(g)}, fell {run.fallen}"
            )
        yield f"set down on the belt at {pneumatic.PLACED_AT_S:.0f} s, seed {seed}: " + "; ".join(parts)
    for motor_map in ("fill_in", "paper_touchdown"):
        correlation = np.round(pneumatic.leg_load_correlation(motor_map=motor_map), 2)
        yield f"{motor_map}: leg-load vs foot-force correlation per leg {correlation}"
    for gain in (0.01, 0.03, 0.05, 0.1, 0.2):
        paces, cycles, rolls, roll_periods = 0, [], [], []
        for seed in pneumatic.PACE_SEEDS:
            run, g = pneumatic.pneumatic_run(
                seconds=30.0,
                seed=seed,
                feedback=True,
                belt_speed=0.75,
                motor_map="paper_touchdown",
                values=(("feedback_gain", gain),),
            )
            paces += is_pace(g) and not run.fallen
            cycles.append(g.period)
            rolls.append(np.ptp(_last_roll_deg(run)))
            roll_periods.append(pneumatic.roll_period_s(run))
        yield (
            f"paper_touchdown, w {gain}: pace in {paces} of {len(pneumatic.PACE_SEEDS)} seeds; footfall cycles "
            f"{np.round(cycles, 3)} s; roll peak-to-peak {np.round(rolls, 0)} deg, period {np.round(roll_periods, 2)} s"
        )
    # Both networks on roll-stiff corner strings, on the shipped ones and on the two tow-free option bodies, by the
    # criterion, stride by stride and on four stepping legs (model card, "The body's own roll", "Towed by its
    # strings"): 16 pace runs each, seeds 0-7 from the in-phase and a perturbed CPG start.
    bodies = (
        ("corner strings", CORNER_STRINGS_DESIGN),
        ("shipped strings", PneumaticDesign()),
        ("tow-free option body", TOW_FREE_DESIGN),
        ("tow-free stepping option body", TOW_FREE_STEPPING_DESIGN),
    )
    for name, design in bodies:
        counts = []
        for coupling in ("weak", "strong"):
            n = pneumatic.pace_counts(design, coupling)
            counts.append(
                f"{coupling} network paces in {n.paced} of {n.runs} runs, stride by stride in {n.steady}, on four "
                f"stepping legs in {n.stepping}"
            )
        yield f"{name}, feedback, belt 0.75 m/s: " + "; ".join(counts)
    # Too large a feedback gain on the tow-free option body (section 3), against the preset's (the claim test's runs).
    for w in (None, pneumatic.TOO_LARGE_GAIN):
        tow_free = [pneumatic.tow_free_pace_run(seed, w) for seed in pneumatic.PACE_SEEDS]
        paced = sum(is_pace(g) and not run.fallen for run, g in tow_free)
        fore, hind = np.split(np.array([pneumatic.stance_share_in_extensor_phase(run) for run, _ in tow_free]), 2, 1)
        cpg_cycles = _fmt([pneumatic.cpg_cycle_s(run) for run, _ in tow_free], digits=3)
        roll_sds = _fmt([pneumatic.body_roll_sd_deg(run) for run, _ in tow_free], digits=1)
        leans = _fmt([pneumatic.lean_onto_stance(run) for run, _ in tow_free])
        fore_up, hind_up = np.split(1000 * np.array([pneumatic.swing_height(run) for run, _ in tow_free]), 2, 1)
        yield (
            f"tow-free option body, w {'of the preset' if w is None else w}: pace in {paced} of {len(tow_free)} "
            f"seeds; stance in RG-E fore {fore.min():.2f}-{fore.max():.2f}, hind {hind.min():.2f}-{hind.max():.2f}; "
            f"CPG cycle {cpg_cycles} s; roll sd {roll_sds} deg; lean onto the stance {leans}; the feet rise fore "
            f"{fore_up.min():.1f}-{fore_up.max():.1f}, hind {hind_up.min():.1f}-{hind_up.max():.1f} mm in a cycle; "
            f"fell {sum(run.fallen for run, _ in tow_free)}"
        )


# ----------------------------------------------------------------------------------------------------- ML-CPG
def mlcpg_report() -> Iterator[str]:
    """Seed 001's claims: the flat-ground trot per seed (with the limit cycle), without feedback, and the hill."""
    for seed in (0, 1, 2, 3):
        run, g = mlcpg.mlcpg_run(seed)
        spread = mlcpg.limit_cycle_spread(run)
        yield (
            f"flat, seed {seed}: {g.label}; RF, LH, RH after LF {_fmt(g.relative_phase[1:])}; stride {g.period:.2f} s; "
            f"duty {_fmt(g.duty_factor, sep=' ')}; speed {mlcpg.speed(run):.3f} m/s [paper {mlcpg.PAPER_SPEED}]; "
            f"limit-cycle spread roll {spread['roll']:.2f}, pitch {spread['pitch']:.2f}; fell {run.fallen}"
        )
    run, g = mlcpg.mlcpg_run(0, seconds=10.0, feedback=False)
    yield f"feedback off, seed 0: {g.label}; distance {run.distance:.3f} m"
    for reflex in (True, False):
        for seed in (0, 1, 2, 3):
            run = mlcpg.hill_run(seed, postural_reflex=reflex)
            at = [time_at_x(run, SLOPE_COURSE[mark]) for mark in ("ramp_up", "plateau", "flat")]
            yield (
                f"hill, postural reflex {'on' if reflex else 'off'}, seed {seed}: furthest x "
                f"{furthest_x(run):.2f} m (the hill ends at 4.93 m); crossed {mlcpg.crossed_the_hill(run)}; "
                f"fell {run.fallen} after {run.duration:.1f} s; torso past the ramp's foot, the plateau, the foot "
                f"of the ramp down at {_fmt(at, 1)} s"
            )


def ubot_report() -> Iterator[str]:
    """Seed 003's claims: the trot network, the wall, the hill, the step and the course.

    Per seed, but the step: counted over :data:`~bioloco_gym.claims.ubot.STEP_SEEDS`, its two reflexes each on and off.
    """
    for seed in (0, 1, 2, 3):
        run, g = ubot.ubot_run(seed)
        off, g_off = ubot.ubot_run(seed, network="uncoupled")
        yield (
            f"flat, seed {seed}: {g.label}; feet RF, LH, RH after LF {_fmt(g.relative_phase[1:])}; oscillators "
            f"{_fmt(ubot.cpg_lags(run))}; stride {g.period:.2f} s; speed {ubot.speed(run):.3f} m/s; fell {run.fallen}"
            f" | uncoupled: {g_off.label}, oscillators {_fmt(ubot.cpg_lags(off))}, speed {ubot.speed(off):.3f} m/s"
        )
    for seed in (0, 1, 2, 3):
        on, off = ubot.with_and_without(seed, "obstacle", "obstacle_avoidance")
        yield (
            f"wall, seed {seed}: furthest x with avoidance {furthest_x(on):.2f} m (past the wall: "
            f"{crossed(on, ubot.WALL_CLEARED_X)}), without {furthest_x(off):.2f} m "
            f"({crossed(off, ubot.WALL_CLEARED_X)}); the wall's face at 1.20 m"
        )
    for seed in (0, 1, 2, 3):
        on, off = ubot.with_and_without(seed, "slope", "pose_reflex")
        yield (
            f"hill 15 deg, seed {seed}: torso pitch on the ramps up, down (deg, nose up +) with the pose neuron "
            f"{_fmt(ubot.ramp_pitch(on), 1)}, without {_fmt(ubot.ramp_pitch(off), 1)}; crossed "
            f"{crossed(on, ubot.SLOPE_COURSE['flat'])} at {time_at_x(on, ubot.SLOPE_COURSE['flat']):.1f} s, "
            f"{crossed(off, ubot.SLOPE_COURSE['flat'])}; fell {on.fallen}, {off.fallen}"
        )
    step_cases: dict[str, dict[str, Any]] = {
        "whole network": {},
        "no flexor reflex": {"flexor_reflex": False},
        "no pose neuron": {"pose_reflex": False},
        "neither": {"pose_reflex": False, "flexor_reflex": False},
    }
    for name, kw in step_cases.items():
        runs = ubot.step_runs(**kw)
        yield (
            f"step 40 mm, {name}: onto the step in {ubot.onto_the_step(runs)} of {len(runs)} seeds, fell in "
            f"{sum(run.fallen for run in runs)}; furthest x {_fmt([furthest_x(run) for run in runs])} m"
        )
    for height in (0.03, 0.05):  # what the reflex adds to what the gait climbs
        pair = [ubot.step_runs(step_height=height, flexor_reflex=on) for on in (True, False)]
        yield (
            f"step {1000 * height:.0f} mm, whole network, seeds 0-{len(pair[0]) - 1}: onto the step with the flexor "
            f"reflex in {ubot.onto_the_step(pair[0])} of {len(pair[0])}, without it in {ubot.onto_the_step(pair[1])}; "
            f"fell in {sum(run.fallen for run in pair[0])} and {sum(run.fallen for run in pair[1])}"
        )
    for feedback in (True, False):
        for seed in (0, 1, 2, 3):
            run = ubot.course_run(seed, feedback=feedback)
            times = ubot.course_times(run)
            yield (
                f"course, feedback {'on' if feedback else 'off'}, seed {seed}: past the step, hill, wall at "
                f"{_fmt(times.values(), 1)} s; furthest x {furthest_x(run):.2f} m; fell {run.fallen} at "
                f"{run.duration:.1f} s"
            )


#: ``bioloco claims <name>``: the report of each system.
REPORTS: dict[str, Callable[[], Iterator[str]]] = {
    "lilibot": lilibot_report,
    "dacbot": dacbot_report,
    "pneumatic": pneumatic_report,
    "mlcpg": mlcpg_report,
    "ubot": ubot_report,
}
