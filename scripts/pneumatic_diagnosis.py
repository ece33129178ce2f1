"""Where the pneumatic quadruped's body stands: python scripts/pneumatic_diagnosis.py (about a minute).

Prints the numbers of the model card's "Diagnosis" (envs_assets/pneumatic_quadruped/README.md, Status): how much of
the weight the feet carry, in which neural phase each foot is on the belt, the mean joint angles per neural phase, the
motoneuron outputs per phase of the neural model alone, the torso's bounce on its strings, how often the joints sit on
their stops, and whether the leg-load estimate tracks the foot force. Records every 2 ms control tick of a 20 s run
without feedback on the 1.0 m/s belt (the paper's pronk condition) and of one with feedback on the 0.75 m/s belt, and
uses their last 10 s. Then the body variant the fifth session tried: harder and softer joint stops
(``PneumaticDesign`` through the env's ``design`` keyword), judged by the tests' pace and pronk criteria.
"""

import sys
from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.envs.base import body_of
from bioloco_gym.envs.pneumatic_model import (
    FORE_LEG,
    HIND_LEG,
    PneumaticDesign,
    PneumaticTorso,
    standing_torso_height,
)
from bioloco_gym.neural.two_level_cpg import IDX, NEURONS

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from helpers import is_pace, is_pronk, pneumatic_run  # noqa: E402
from test_pneumatic_claims import OWN_CYCLE_S, PACE_SEEDS  # noqa: E402
from test_two_level_cpg import run as network_alone  # noqa: E402


def record_ticks(seconds: float = 20.0, feedback: bool = False, belt_speed: float = 1.0) -> dict[str, np.ndarray]:
    env = gym.make("BioLoco/PneumaticQuadruped-v0", max_episode_steps=10**6, feedback=feedback, belt_speed=belt_speed)
    policy = bioloco_gym.hand_tuned(env)
    env.reset(seed=0)
    body = body_of(env)
    controller = env.get_wrapper_attr("cpg_info")
    rows: dict[str, list[np.ndarray]] = {"force": [], "rg": [], "joints": [], "height": [], "load": []}
    tick = body.tick

    def recorded(ctrl: np.ndarray) -> None:
        tick(ctrl)
        rows["force"].append(body.foot_force.copy())
        rows["rg"].append(np.asarray(controller()).copy())  # (legs, 2): f(RG-F), f(RG-E)
        rows["joints"].append(body.data.qpos[7:19].copy())
        rows["height"].append(np.array(body.data.xpos[body._torso, 2]))
        rows["load"].append(body.leg_load.copy())

    body.tick = recorded  # type: ignore[method-assign]  # an instance attribute, for this run only
    for _ in range(int(seconds / body.dt)):
        if env.step(policy.action)[2]:
            break
    env.close()
    keep = int(10.0 / body.tick_dt)
    out = {k: np.array(v)[-keep:] for k, v in rows.items()}
    out["weight"] = np.array(body.weight)
    out["joint_limit"] = np.array(FORE_LEG.joint_range)
    # Heave frequency of the torso on its strings: two strings in parallel, the whole robot's mass.
    string_stiffness = 2 * PneumaticTorso().string_stiffness
    out["heave_hz"] = np.array(np.sqrt(string_stiffness * 9.81 / body.weight) / (2 * np.pi))
    return out


def motoneurons_alone(drive: float = 1.9) -> None:
    f = network_alone(drive)[:, 0]  # the tests' run of the neural model without a body, one leg
    extensor = f[:, IDX["RG_E"]] > f[:, IDX["RG_F"]]
    for name in NEURONS[6:12]:
        i = IDX[name]
        print(f"  {name}: f {f[extensor, i].mean():.2f} in RG-E, {f[~extensor, i].mean():.2f} in RG-F")


def main() -> None:
    run = record_ticks()
    force, rg, joints = run["force"], run["rg"], run["joints"]
    print(f"feet carry {force.sum(axis=1).mean():.1f} N of the {float(run['weight']):.1f} N weight (mean, last 10 s)")
    for leg, name in enumerate(("LF", "RF", "LH", "RH")):
        stance = force[:, leg] >= 5.0
        extensor = rg[:, leg, 1] > rg[:, leg, 0]
        in_extensor = (stance & extensor).sum() / max(stance.sum(), 1)
        q = joints[:, 3 * leg : 3 * leg + 3]
        q_extensor, q_flexor = np.round(q[extensor].mean(axis=0), 2), np.round(q[~extensor].mean(axis=0), 2)
        print(
            f"{name}: on the belt {stance.mean():.2f} of the time, {in_extensor:.2f} of it in the RG-E phase; "
            f"joints (rad) in RG-E {q_extensor}, in RG-F {q_flexor}"
        )
    print("motoneurons of the neural model alone (d 1.9):")
    motoneurons_alone()
    height = run["height"]
    cycle_hz = 1.0 / OWN_CYCLE_S
    print(
        f"torso centre between {height.min():.3f} and {height.max():.3f} m (standing {standing_torso_height():.3f} m); "
        f"heave frequency on the strings {float(run['heave_hz']):.2f} Hz against the CPG's {cycle_hz:.2f} Hz"
    )
    at_stop = np.mean(np.abs(joints) > 0.95 * float(run["joint_limit"]))
    print(
        f"joints at a stop (within 5 % of +-{np.degrees(float(run['joint_limit'])):.0f} deg): "
        f"{at_stop:.2f} of all samples"
    )
    fed = record_ticks(feedback=True, belt_speed=0.75)
    correlation = [np.corrcoef(fed["load"][:, leg], fed["force"][:, leg])[0, 1] for leg in range(4)]
    print(
        f"with feedback (0.75 m/s): leg-load estimate {fed['load'].min():.0f}-{fed['load'].max():.0f} N, correlation "
        f"with the foot force per leg {np.round(correlation, 2)}"
    )
    print(f"joint stops (joint-limit time constant; model card {FORE_LEG.stop_time_constant} s, 0.02 s hardest):")
    for stop in (0.02, 0.05, 0.1, 0.2):
        design = PneumaticDesign(
            fore=replace(FORE_LEG, stop_time_constant=stop), hind=replace(HIND_LEG, stop_time_constant=stop)
        )
        _, pronk = pneumatic_run(seconds=20.0, feedback=False, belt_speed=1.0, design=design)
        paces = 0
        for seed in PACE_SEEDS:
            paced, report = pneumatic_run(seconds=30.0, seed=seed, feedback=True, belt_speed=0.75, design=design)
            paces += is_pace(report) and not paced.fallen
        print(
            f"  {stop} s: no feedback, feet after LF {np.round(pronk.relative_phase, 2)} (pronk {is_pronk(pronk)}), "
            f"duty {np.round(pronk.duty_factor, 2)}; with feedback {paces} of {len(PACE_SEEDS)} seeds pace"
        )


if __name__ == "__main__":
    main()
