"""The pronk and the pace from a disturbed start: python scripts/pneumatic_disturbed_start.py [quick|figure].

The model is built left-right symmetric, and an undisturbed run without feedback (where the foot switches' noise
reaches nothing) stays exactly symmetric until rounding errors grow.
This script starts every run a little off (``reset_noise_scale``: joint angles by up to the scale in rad, joint and
torso velocities by up to it in rad/s or m/s; seeded) and prints, per body, disturbance, seed and feedback state: the
gait label stride by stride, the mean phases after LF, the largest stride spread, the footfall cycle, the roll's
standard deviation and the period of its strongest oscillation over the last 10 s, and when the phases settled.

Bodies: the shipped one and ``LOADED_STANCE_DESIGN`` with the seed's synergy (seeds 0-3); then, at seed 0, the
shipped legs on strings split over two points of each end (``PneumaticTorso(string_ends="corners",
string_spread=...)``, a roll stiffness growing with the spread squared), the loaded-stance legs on corner strings, and
the shipped body with a passive roll damper (``PneumaticTorso(roll_damping=...)``, N m s/rad). Runs of 30 s; the
pronk at 1.0 m/s without feedback, the pace at 0.75 m/s with it. About 4 minutes on 2 cores (``quick``: seed 0 only,
~1.5 minutes). Numbers go on the model
card ("A disturbed start") and into the xfail reasons of ``tests/test_pneumatic_claims.py``. ``figure`` draws
``docs/pneumatic_disturbed_roll.png`` instead: the shipped body's roll over the 30 s of the pronk and the pace runs
(seed 0), from the exact and from the disturbed (0.01) start (~20 s).
"""

from __future__ import annotations

import itertools
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from bioloco_gym.analysis.criteria import is_pace, is_pronk
from bioloco_gym.analysis.plots import time_series_panels
from bioloco_gym.claims.pneumatic import body_roll_sd_deg, pneumatic_run, roll_period_s
from bioloco_gym.envs.pneumatic_model import LOADED_STANCE_DESIGN, PneumaticDesign, PneumaticTorso

FIGURE = Path(__file__).resolve().parents[1] / "docs" / "pneumatic_disturbed_roll.png"

LOADED = {"design": LOADED_STANCE_DESIGN, "motor_map": "paper_touchdown"}
#: Run over seeds 0-3 and both disturbances.
BODIES: dict[str, dict[str, Any]] = {"shipped": {}, "loaded-stance": LOADED}
#: Variants for a study of the roll, run at seed 0 and the larger disturbance.
STUDIES: dict[str, dict[str, Any]] = {
    **{
        f"shipped, corner strings at {spread:.0%}": {
            "design": PneumaticDesign(torso=PneumaticTorso(string_ends="corners", string_spread=spread))
        }
        for spread in (0.5, 0.6, 0.7, 1.0)
    },
    "loaded-stance, corner strings": {
        **LOADED,
        "design": replace(LOADED_STANCE_DESIGN, torso=replace(LOADED_STANCE_DESIGN.torso, string_ends="corners")),
    },
    **{
        f"shipped, roll damper {c:g} N m s/rad": {"design": PneumaticDesign(torso=PneumaticTorso(roll_damping=c))}
        for c in (1.0, 2.0, 3.0, 5.0)
    },
}
DISTURBANCES = (0.003, 0.01)


def one_run(job: tuple[str, float, int, bool]) -> str:
    body, scale, seed, feedback = job
    run, report = pneumatic_run(
        seconds=30.0,
        seed=seed,
        feedback=feedback,
        belt_speed=0.75 if feedback else 1.0,
        reset_noise_scale=scale,
        **{**BODIES, **STUDIES}[body],
    )
    claim = f"pace {is_pace(report)}" if feedback else f"pronk {is_pronk(report)}"
    settled = "-" if report.converged_at is None else f"{report.converged_at:.1f} s"
    return (
        f"{body}, disturbance {scale}, seed {seed}, feedback {'on' if feedback else 'off'}: "
        f"{'fell, ' if run.fallen else ''}{report.label} ({claim}), RF, LH, RH after LF "
        f"{np.round(report.relative_phase[1:], 2)}, stride spread {np.nanmax(report.phase_spread):.2f}, cycle "
        f"{report.period:.3f} s, roll sd {body_roll_sd_deg(run):.1f} deg at a period of "
        f"{roll_period_s(run):.2f} s, settled {settled}"
    )


def roll_deg(job: tuple[bool, float]) -> tuple[np.ndarray, float]:
    """The shipped body's roll (deg, every env step) over a 30 s run, seed 0, and the env step (s)."""
    feedback, scale = job
    run, _ = pneumatic_run(
        seconds=30.0, feedback=feedback, belt_speed=0.75 if feedback else 1.0, reset_noise_scale=scale
    )
    return np.degrees(run.infos["roll"]), run.step_dt


def figure() -> None:
    """``docs/pneumatic_disturbed_roll.png``: the roll of the pronk and the pace runs from both starts."""
    jobs = [(feedback, scale) for feedback in (False, True) for scale in (0.0, 0.01)]
    with ProcessPoolExecutor(2) as pool:
        rolls = dict(zip(jobs, pool.map(roll_deg, jobs), strict=True))
    panels = {
        f"{'pace run: feedback on, 0.75 m/s' if feedback else 'pronk run: no feedback, 1.0 m/s'}": {
            "exact start": rolls[(feedback, 0.0)][0],
            "disturbed start (reset_noise_scale 0.01)": rolls[(feedback, 0.01)][0],
        }
        for feedback in (False, True)
    }
    step_dt = rolls[(False, 0.0)][1]
    path = time_series_panels(
        panels, step_dt, FIGURE, ylabel="roll (deg)", title="shipped body, seed 0: body roll (right side down positive)"
    )
    print(f"wrote {path}")


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "figure":
        figure()
        return
    quick = len(sys.argv) > 1 and sys.argv[1] == "quick"
    jobs = []
    for body in BODIES:
        seeds, scales = ((0,), (0.01,)) if quick else ((0, 1, 2, 3), DISTURBANCES)
        jobs += list(itertools.product([body], scales, seeds, (False, True)))
    jobs += list(itertools.product(STUDIES, (0.01,), (0,), (False, True)))
    with ProcessPoolExecutor(2) as pool:
        for line in pool.map(one_run, jobs):
            print(line, flush=True)


if __name__ == "__main__":
    main()
