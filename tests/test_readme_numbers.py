"""The README's headline numbers are the simulation's: each is measured here and must appear in the README as written.

A change that moves a claim's number (a model, a preset, a neural default) fails here until the README is updated
from ``bioloco claims <robot>``. The runs are the claims tests' (``bioloco_gym.claims``), cached within a worker. Two
rows of the DACBOT research notes (``docs/dacbot.md``, linked from the README's DACBOT part) are checked the same way.
"""

from pathlib import Path

import pytest

from bioloco_gym.analysis.criteria import is_trot
from bioloco_gym.claims import dacbot, lilibot, mlcpg, pneumatic, ubot
from bioloco_gym.claims.runs import furthest_x
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS
from bioloco_gym.envs.pneumatic_model import TOW_FREE_STEPPING_DESIGN

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
#: The DACBOT research notes, where the table of levers tried for the belt change lives (linked from the README).
DACBOT_NOTES = (ROOT / "docs" / "dacbot.md").read_text()
#: The README's order of the orientations: elbow / knee / outward / inward.
ORIENTATIONS = ("all_elbow", "all_knee", "outward", "inward")


def _in_readme(text: str) -> None:
    assert text in README, f"the README should say {text!r} (measured now; see bioloco claims)"


def test_lilibot_settling_times_and_specific_resistance():
    assert set(ORIENTATIONS) == set(LEG_CONFIGS)
    runs = [lilibot.lilibot_run(leg_config=cfg) for cfg in ORIENTATIONS]
    _in_readme("phases settle at " + " / ".join(f"{g.converged_at:.1f}" for _, g in runs) + " s")
    _in_readme("| " + " / ".join(f"{lilibot.specific_resistance_of(r):.1f}" for r, _ in runs) + " |")


def test_lilibot_random_phase_count():
    trotting = sum(
        is_trot(g) and not r.fallen and r.distance > 0.3
        for cfg in ORIENTATIONS
        for r, g in (lilibot.lilibot_run(leg_config=cfg, cpg_init="random", seed=s) for s in range(6))
    )
    _in_readme(f"{trotting} of 24 runs trot")


def test_lilibot_tilting_plane():
    with_reflex, without = lilibot.tilt_run(True), lilibot.tilt_run(False)
    _in_readme(f"body pitch {with_reflex[0]:.2f}°, roll {with_reflex[1]:.2f}° with the reflex")
    _in_readme(f"{without[0]:.2f}°, {without[1]:.2f}° without")


def test_lilibot_hand_push():
    give, left = lilibot.push_deflection_deg(lilibot.push_run(compliant=True))
    stiff, _ = lilibot.push_deflection_deg(lilibot.push_run(compliant=False))
    _in_readme(f"the legs give {give:.2f}° at the most-loaded joint and return to within {left:.3f}°")
    _in_readme(f"(`compliant=False`) they give {stiff:.2f}°")


def test_dacbot_stepping_and_belt_change():
    reflex = dacbot.dacbot_run(60.0, controller="reflex")
    _in_readme(f"alternating 0.50 cycles at {dacbot.stepping_hz(reflex.gait_between(40.0, 60.0)):.3f} Hz")
    belt = dacbot.dacbot_run(100.0, belt_speed=dacbot.BELT_CHANGE)
    slow, fast = (dacbot.stepping_hz(belt.gait_between(t0, t0 + 20.0)) for t0 in (40.0, 80.0))
    _in_readme(f"the reflex slows ({slow:.3f} → {fast:.3f} Hz)")
    fast_belt = dacbot.dacbot_run(60.0, controller="reflex", belt_speed=0.37)
    shares = (100 * dacbot.flight_share(run) for run in (reflex, fast_belt))
    _in_readme("(both feet off {:.1f} % of the time at 0.21 m/s,\n{:.1f} % at 0.37 m/s; a test)".format(*shares))


def test_dacbot_lever_table_sensor_lag_row():
    # One row of the table of levers tried for the belt change (docs/dacbot.md, the README's DACBOT notes), as
    # scripts/dacbot_diagnosis.py prints it (reflex alone, 30-50 s on each belt): a stale row (the model or network
    # moved) fails here.
    def cadences(**kwargs: float) -> str:
        return " / ".join(f"{dacbot.stepping_hz(dacbot.reflex_belt_gait(b, **kwargs)):.3f}" for b in (0.21, 0.29, 0.37))

    baseline = f"| none: the model card body | — | {cadences()} |"
    assert baseline in DACBOT_NOTES, f"docs/dacbot.md should say {baseline!r}"
    lag = [cadences(sensor_filter=w) for w in (0.55, 0.3, 0.0)]
    row = next(line for line in DACBOT_NOTES.splitlines() if line.startswith("| less sensor lag"))
    # Without the filter (w_r 0) the gait is the row's most irregular: NumPy's AVX-512 kernels, which it picks at run
    # time on CPUs that have them, move its cadence by a step in 20 s, so the row gives both kinds of CPU's values.
    assert f"| {lag[0]}; {lag[1]}; " in row and lag[2] in row, f"docs/dacbot.md's lag row should say {lag} ({row})"


def test_dacbot_speed_slip_and_weighted_shank():
    reflex = dacbot.dacbot_run(60.0, controller="reflex")
    _in_readme(f"{dacbot.speed_over_belt(reflex):.3f} m/s — by construction")
    _in_readme(f"The stance feet slip over the belt at {dacbot.stance_slip(reflex):.2f} m/s")
    right = dacbot.dacbot_run(60.0, added_mass=(0.0, 0.197))
    _in_readme("left / right {:.3f} / {:.3f} Hz (right shank)".format(*dacbot.leg_step_hz(right)))


@pytest.mark.parametrize(
    "kwargs, text",
    [
        ({"feedback": False, "belt_speed": 1.0}, "footfall cycle {period:.3f} s (CPG {cpg:.3f} s)"),
        ({"feedback": False, "belt_speed": 1.0}, "pronk: RF, LH, RH after LF {phases} "),
        ({"feedback": True, "belt_speed": 0.75, "coupling": "strong"}, "paces steadily ({phases}; {period:.3f} s)"),
        ({"seconds": 30.0, "feedback": True, "belt_speed": 0.75}, "(RF, LH, RH after LF {phases} in seed 0"),
    ],
)
def test_pneumatic_cycles(kwargs, text):
    run, report = pneumatic.pneumatic_run(**kwargs)
    phases = ", ".join(f"{p:.2f}" for p in report.relative_phase[1:])
    _in_readme(text.format(period=report.period, cpg=pneumatic.cpg_cycle_s(run), phases=phases))


def test_pneumatic_pace_roll_and_load_estimate():
    runs = [pneumatic.pneumatic_run(seconds=30.0, seed=s, feedback=True, belt_speed=0.75) for s in pneumatic.PACE_SEEDS]
    rolls = {f"{pneumatic.roll_period_s(r):.3f}" for r, _ in runs}
    cycles = sorted(g.period for _, g in runs)
    assert len(rolls) == 1, rolls  # the README gives one roll period for the four seeds
    _in_readme(f"roll peak {rolls.pop()} s against {cycles[0]:.3f}-{cycles[-1]:.3f} s footfall cycles")
    load = pneumatic.leg_load_correlation()
    _in_readme(f"correlation with the foot force −{-min(load):.2f} to −{-max(load):.2f} per leg")


def test_pneumatic_tow():
    # The Known-gaps row of the strings' tow: the pace runs (seeds 0-3), the pronk run, the loaded-stance pace runs.
    paced = sorted(
        pneumatic.tow_share(pneumatic.pneumatic_run(30.0, seed=s, feedback=True, belt_speed=0.75)[0])
        for s in pneumatic.PACE_SEEDS
    )
    pronk = pneumatic.tow_share(pneumatic.pneumatic_run(30.0, feedback=False, belt_speed=1.0)[0])
    loaded = sorted(
        pneumatic.tow_share(pneumatic.loaded_stance_run(30.0, seed=s, feedback=True, belt_speed=0.75)[0])
        for s in pneumatic.PACE_SEEDS
    )
    _in_readme(
        f"their mean fore-aft pull is {paced[0]:.3f}-{paced[-1]:.3f} of the weight while it paces at 0.75 m/s, "
        f"{pronk:.3f} while it pronks at 1.0 m/s (option body {loaded[0]:.3f}-{loaded[-1]:.3f})"
    )


def test_pneumatic_too_large_gain():
    # The claims row "too large a feedback gain": the tow-free option body at w 0.3 and at the preset's w, seeds 0-3.
    runs = [pneumatic.tow_free_pace_run(s, pneumatic.TOO_LARGE_GAIN)[0] for s in pneumatic.PACE_SEEDS]
    stance = [share for r in runs for share in pneumatic.stance_share_in_extensor_phase(r)]
    cycles = [pneumatic.cpg_cycle_s(r) / pneumatic.OWN_CYCLE_S for r in runs]
    rolls = [pneumatic.body_roll_sd_deg(r) for r in runs]
    preset = [pneumatic.body_roll_sd_deg(pneumatic.tow_free_pace_run(s)[0]) for s in pneumatic.PACE_SEEDS]
    _in_readme(
        f"every leg stands {min(stance):.2f}-{max(stance):.2f} of its stance in RG-E, the CPG cycle "
        f"×{min(cycles):.2f}-{max(cycles):.2f}, the body leans over onto its standing legs (roll sd "
        f"{min(rolls):.0f}-{max(rolls):.0f}° against {min(preset):.1f}-{max(preset):.1f}° at the preset's w)"
    )


def test_pneumatic_swing_heights():
    # The claims row "every foot steps": the shipped body's pace (30 s) and pronk (20 s) runs and the tow-free option
    # body's pace runs, seeds 0-3; the highest each foot rises over the belt in a CPG cycle, mm.
    def fore_hind(runs: list) -> tuple[list[float], list[float]]:
        heights = [1000 * pneumatic.swing_height(run) for run in runs]
        return [h for r in heights for h in r[:2]], [h for r in heights for h in r[2:]]

    runs = [pneumatic.pneumatic_run(30.0, seed=s, feedback=True, belt_speed=0.75)[0] for s in pneumatic.PACE_SEEDS]
    fore, hind = fore_hind(runs)
    pronk = 1000 * pneumatic.swing_height(pneumatic.pneumatic_run(feedback=False, belt_speed=1.0)[0])
    dragged, swung = fore_hind([pneumatic.tow_free_pace_run(s)[0] for s in pneumatic.PACE_SEEDS])
    _in_readme(
        f"pacing {min(fore):.0f}-{max(fore):.0f} mm (fore) and {min(hind):.0f}-{max(hind):.0f} mm (hind), pronking "
        f"{pronk[:2].min():.0f} / {pronk[2:].min():.0f} mm (the hind feet least); the tow-free option body's fore feet "
        f"{min(dragged):.1f}-{max(dragged):.1f} mm, dragged (its hind feet {min(swung):.0f}-{max(swung):.0f} mm)"
    )


def test_pneumatic_tow_free_stepping_counts():
    # The README's strong-coupling rows (Known gaps, claims): the tow-free stepping option body's 16 runs per network.
    weak, strong = (pneumatic.pace_counts(TOW_FREE_STEPPING_DESIGN, coupling) for coupling in ("weak", "strong"))
    _in_readme(
        f"weak {weak.stepping} of {weak.runs} and strong {strong.stepping} of {strong.runs} on four stepping legs"
    )
    _in_readme(f"the weak network paces in {weak.stepping} of {weak.runs} runs (stride by stride {weak.steady};")


def test_mlcpg_flat_speed_range():
    speeds = [mlcpg.speed(mlcpg.mlcpg_run(seed)[0]) for seed in range(4)]
    _in_readme(f"**{min(speeds):.3f}-{max(speeds):.3f} m/s**, 60 s, seeds 0-3")


def test_ubot_trot_speed_wall_and_hill():
    speeds = [ubot.speed(ubot.ubot_run(seed)[0]) for seed in range(4)]
    _in_readme(f"**{min(speeds):.3f}-{max(speeds):.3f} m/s**")
    walls = [furthest_x(ubot.with_and_without(seed, "obstacle", "obstacle_avoidance")[0]) for seed in range(4)]
    _in_readme(f"**furthest x {min(walls):.2f}-{max(walls):.2f} m**")
    pitch = [ubot.ramp_pitch(ubot.with_and_without(seed, "slope", "pose_reflex")[0]) for seed in range(4)]
    up, down = sorted(p[0] for p in pitch), sorted(p[1] for p in pitch)
    _in_readme(f"**{up[0]:.1f}-{up[-1]:.1f}° up and −{-down[-1]:.1f} to −{-down[0]:.1f}° down**")
