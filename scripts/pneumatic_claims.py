"""Measure the pneumatic quadruped's README numbers: python scripts/pneumatic_claims.py (about two minutes).

Last, the same body with the seed's touch-down synergy (``motor_map="paper_touchdown"``): the load estimate's
correlation with the foot force, and the pace runs over a range of the feedback gain w (a fill-in).
"""

from typing import Any

import numpy as np

from bioloco_gym.analysis.criteria import is_pace
from bioloco_gym.claims.pneumatic import PACE_SEEDS, cpg_cycle_s, leg_load_correlation, pneumatic_run, roll_period_s

CONDITIONS: dict[str, dict[str, Any]] = {
    "no feedback, belt 1.0 m/s": {"feedback": False, "belt_speed": 1.0},
    "feedback, belt 0.75 m/s": {"feedback": True, "belt_speed": 0.75},
    "feedback, suspended": {"feedback": True, "suspended": True},
    "strong coupling, feedback, belt 0.75 m/s": {"feedback": True, "belt_speed": 0.75, "coupling": "strong"},
}


def main():
    for name, kwargs in CONDITIONS.items():
        run, g = pneumatic_run(**kwargs)
        phases = ", ".join(f"{p:.2f}" for p in g.relative_phase[1:])
        spread = np.nanmax(g.phase_spread) if g.n_strides else float("nan")
        duty = " ".join(f"{d:.2f}" for d in g.duty_factor)
        cpg_spread = np.ptp(run.cpg[-100:, :, 0], axis=1).max()
        roll = np.rad2deg(np.std(run.infos["roll"][-200:]))
        print(
            f"{name}: {g.label}; RF, LH, RH after LF {phases} (spread {spread:.2f}); footfall cycle {g.period:.3f} s; "
            f"CPG cycle {cpg_cycle_s(run):.3f} s; duty {duty}; CPG RG-F spread {cpg_spread:.3f}; "
            f"roll std {roll:.1f} deg; fell {run.fallen}"
        )
    # The pace test's runs: 30 s with feedback on the 0.75 m/s belt, one per seed.
    for seed in PACE_SEEDS:
        run, g = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75)
        phases = ", ".join(f"{p:.2f}" for p in g.relative_phase[1:])
        print(
            f"pace run, seed {seed}: RF, LH, RH after LF {phases}; footfall cycle {g.period:.3f} s; "
            f"CPG cycle {cpg_cycle_s(run):.3f} s; roll period {roll_period_s(run):.3f} s, peak-to-peak "
            f"{np.rad2deg(np.ptp(run.infos['roll'][-200:])):.0f} deg; fell {run.fallen}"
        )

    paper_touchdown_synergy()


def paper_touchdown_synergy() -> None:
    """The shipped body and preset with ``motor_map="paper_touchdown"`` (model card, "The paper's touch-down
    synergy")."""
    for motor_map in ("fill_in", "paper_touchdown"):
        correlation = np.round(leg_load_correlation(motor_map=motor_map), 2)
        print(f"{motor_map}: leg-load vs foot-force correlation per leg {correlation}")
    for gain in (0.01, 0.03, 0.05, 0.1, 0.2):
        paces, cycles, rolls, roll_periods = 0, [], [], []
        for seed in PACE_SEEDS:
            run, g = pneumatic_run(
                seconds=30.0,
                seed=seed,
                feedback=True,
                belt_speed=0.75,
                motor_map="paper_touchdown",
                values=(("feedback_gain", gain),),
            )
            paces += is_pace(g) and not run.fallen
            cycles.append(g.period)
            rolls.append(np.rad2deg(np.ptp(run.infos["roll"][-200:])))
            roll_periods.append(roll_period_s(run))
        print(
            f"paper_touchdown, w {gain}: pace in {paces} of {len(PACE_SEEDS)} seeds; footfall cycles "
            f"{np.round(cycles, 3)} s; roll peak-to-peak {np.round(rolls, 0)} deg, period {np.round(roll_periods, 2)} s"
        )


if __name__ == "__main__":
    main()
