"""Measure DACBOT's README numbers in one run: python scripts/dacbot_claims.py (about a minute on two cores)."""

from typing import Any

import numpy as np

from bioloco_gym.analysis.oscillators import oscillator_phases
from bioloco_gym.claims.dacbot import NEIGHBOURHOOD, cpg_hz, dacbot_run, leg_step_hz, stepping_hz


def gait_line(run, t0, t1):
    g = run.gait_between(t0, t1)
    return f"{g.label}, phase {g.relative_phase[1]:.2f}, {stepping_hz(g):.3f} Hz, duty {g.duty_factor[0]:.2f}"


def main():
    reflex = dacbot_run(60.0, controller="reflex")
    print(f"reflex, 40-60 s: {gait_line(reflex, 40, 60)}; fell {reflex.fallen}")
    print(f"speed over the belt (last 20 s): {np.mean(reflex.x_velocity[-400:]):.3f} m/s")
    slip = np.abs(reflex.infos["foot_slip"][-400:][reflex.infos["foot_contact"][-400:]]).mean()
    print(f"stance foot slip over the belt: {slip:.3f} m/s")
    labels = [
        dacbot_run(60.0, values=(("motor_gain", g), ("aea_threshold", a)), controller="reflex")
        .gait_between(40, 60)
        .label
        for g, a in NEIGHBOURHOOD
    ]
    print(f"neighbourhood G x Theta_A: {labels.count('alternating')}/{len(labels)} alternating")
    failed = dacbot_run(60.0, controller="reflex", sensor_failure_time=30.0)
    print(f"reflex after a sensor failure at 30 s: stepping {failed.gait_between(40, 60).stepping}")

    adaptive = dacbot_run(60.0)
    hz = [np.round(cpg_hz(adaptive, t), 3).tolist() for t in (0.05, 20, 30, 45, 60)]
    print(f"adaptive: CPG Hz at 0 / 20 / 30 / 45 / 60 s: {hz}")
    phases = oscillator_phases(adaptive.cpg[-100:, :, :2])
    lag = np.mod(phases[:, 1] - phases[:, 0], 1.0)
    print(f"adaptive: left-right CPG lag over the last 5 s {lag.min():.2f}-{lag.max():.2f} cycles")
    frozen = dacbot_run(60.0, values=(("learning_rate", 0.0),))
    print(f"mu = 0: CPG Hz at 60 s {np.round(cpg_hz(frozen, 60), 3).tolist()}")
    takeover = dacbot_run(145.0, sensor_failure_time=110.0)
    print(f"failure at 110 s: fell {takeover.fallen}; 112-145 s: {gait_line(takeover, 112, 145)}")
    belt = dacbot_run(100.0, belt_speed=((0.0, 0.21), (60.0, 0.21), (62.0, 0.37)))
    print(f"belt 0.21 -> 0.37: stepping {gait_line(belt, 40, 60)} -> {gait_line(belt, 80, 100)}")
    print(
        f"belt 0.21 -> 0.37: CPG Hz at 60 / 72 / 100 s {[np.round(cpg_hz(belt, t), 3).tolist() for t in (60, 72, 100)]}"
    )
    asymmetries: tuple[tuple[str, dict[str, Any]], ...] = (
        ("197 g left shank", {"added_mass": (0.197, 0.0)}),
        ("197 g right shank", {"added_mass": (0.0, 0.197)}),
        ("band left thigh", {"elastic_band": (39.4, 0.0)}),
        ("band right thigh", {"elastic_band": (0.0, 39.4)}),
    )
    for name, kwargs in asymmetries:
        run = dacbot_run(60.0, **kwargs)
        steps = ", ".join(f"{hz:.3f}" for hz in leg_step_hz(run))
        print(f"{name}: {gait_line(run, 30, 60)}; left, right steps {steps} Hz")


if __name__ == "__main__":
    main()
