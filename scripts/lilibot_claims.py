"""Measure every Lilibot claim of the README in one run: python scripts/lilibot_claims.py

Prints markdown tables (the README's Lilibot section is pasted from this output). Last, where the 1.25 kg payload
sits along the trunk (``TrunkGeometry.payload_x``; the paper does not say) against the trot's fore-hind phase.
"""

from dataclasses import replace

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.analysis.criteria import TROT
from bioloco_gym.analysis.energy import specific_resistance
from bioloco_gym.analysis.gait import circular_distance
from bioloco_gym.analysis.oscillators import oscillator_phases, phase_differences
from bioloco_gym.bench.conditions import CONDITIONS
from bioloco_gym.bench.rollout import rollout
from bioloco_gym.claims.lilibot import lilibot_run
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS, LilibotDesign

#: Payload centres along the trunk (m; 0 the trunk's middle, the default; -0.022 over the trunk's centre of mass).
PAYLOAD_PLACEMENTS = (-0.04, -0.022, 0.0, 0.02, 0.04)

PAPER_EPS = {
    c.kwargs["leg_config"]: c.paper["specific_resistance"] for c in CONDITIONS["BioLoco/Lilibot-v0"] if c.paper
}


def main():
    print(
        "| orientation | gait | phases RF, LH, RH (cycles after LF) | max deviation from trot | settled at (s) "
        "| stride (s) | duty factors | speed (m/s) | specific resistance [paper] |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for cfg in LEG_CONFIGS:
        r, g = lilibot_run(leg_config=cfg)
        eps = specific_resistance(r.power, r.step_dt, r.distance, r.weight)
        print(
            f"| {cfg} | {g.label} | {', '.join(f'{p:.2f}' for p in g.relative_phase[1:])} "
            f"| {TROT.deviation(g.relative_phase):.3f} | {g.converged_at:.1f} | {g.period:.2f} "
            f"| {' '.join(f'{d:.2f}' for d in g.duty_factor)} | {r.distance / r.duration:.3f} "
            f"| {eps:.1f} [{PAPER_EPS[cfg]}] |"
        )
    print()
    print(
        "| orientation | random-phase seeds trotting (of 6) | deviations | feedback off: stepping legs, "
        "max CPG phase drift | payload 1.25 kg: gait, deviation |"
    )
    print("|---|---|---|---|---|")
    for cfg in LEG_CONFIGS:
        devs = [
            TROT.deviation(lilibot_run(leg_config=cfg, cpg_init="random", seed=s)[1].relative_phase) for s in range(6)
        ]
        off, goff = lilibot_run(leg_config=cfg, feedback=False)
        drift = float(np.max(circular_distance(phase_differences(oscillator_phases(off.cpg)), 0.0)))
        pay, gpay = lilibot_run(leg_config=cfg, payload_kg=1.25)
        print(
            f"| {cfg} | {sum(d <= 0.12 for d in devs)} | {' '.join(f'{d:.3f}' for d in devs)} "
            f"| {sum(gpay_s for gpay_s in goff.stepping)}, {drift:.4f} | {gpay.label}, "
            f"{TROT.deviation(gpay.relative_phase):.3f} |"
        )
    print()
    for vest in (True, False):
        env = gym.make("BioLoco/Lilibot-v0", terrain="tilt_plane", vestibular=vest, max_episode_steps=2000)
        names = env.get_wrapper_attr("param_names")

        def pause(_i, a, names=names):
            a = a.copy()
            a[names.index("hip_amplitude")] = a[names.index("knee_amplitude")] = -1.0
            return a

        r = rollout(env, bioloco_gym.hand_tuned(env), 32.0, record=("pitch", "roll"), action_override=pause)
        pitch_at, roll_at = int(13.5 / r.step_dt), int(29.5 / r.step_dt)
        print(
            f"tilting plane, vestibular={vest}: body pitch at 13.5 s (plane 10 deg) "
            f"{np.rad2deg(r.infos['pitch'][pitch_at]):.2f} deg, body roll at 29.5 s (plane 10 deg) "
            f"{np.rad2deg(r.infos['roll'][roll_at]):.2f} deg"
        )
    print()
    print_payload_placements()


def print_payload_placements(seeds: tuple[int, ...] = (0, 1)) -> None:
    """Max deviation from the trot (seeds 0 and 1) with the 1.25 kg payload at each of :data:`PAYLOAD_PLACEMENTS`."""
    print("| orientation | " + " | ".join(f"payload at x = {x * 100:+.1f} cm" for x in PAYLOAD_PLACEMENTS) + " |")
    print("|---|" + "---|" * len(PAYLOAD_PLACEMENTS))
    base = LilibotDesign()
    for cfg in LEG_CONFIGS:
        cells = []
        for x in PAYLOAD_PLACEMENTS:
            design = replace(base, trunk=replace(base.trunk, payload_x=x))
            runs = [lilibot_run(leg_config=cfg, payload_kg=1.25, design=design, seed=s) for s in seeds]
            devs = [TROT.deviation(g.relative_phase) for _, g in runs]
            fell = any(r.fallen for r, _ in runs)
            cells.append(" / ".join(f"{d:.3f}" for d in devs) + (" (fell)" if fell else ""))
        print(f"| {cfg} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
