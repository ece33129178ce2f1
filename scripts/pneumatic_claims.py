"""Measure the pneumatic quadruped's README numbers: python scripts/pneumatic_claims.py (about half a minute)."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from helpers import pneumatic_run  # noqa: E402
from test_pneumatic_claims import PACE_SEEDS, cpg_cycle_s, roll_period_s  # noqa: E402

CONDITIONS = {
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
            f"CPG cycle {cpg_cycle_s(run):.3f} s; roll period {roll_period_s(run):.3f} s; fell {run.fallen}"
        )


if __name__ == "__main__":
    main()
