"""Where the pneumatic quadruped's body stands: python scripts/pneumatic_diagnosis.py (about two minutes).

Prints the numbers of the model card's "Diagnosis" (envs_assets/pneumatic_quadruped/README.md, Status): how much of
the weight the feet carry and how high the torso runs above the height at which the strings alone would hold it, how
much of the weight the legs can hold with every valve held open at one duty (tenth session, with stronger legs too),
how the stance muscles move each foot (quasi-statically), in which neural phase each foot is on the belt, the mean
joint angles per neural phase, each foot's loop in the torso frame per tenth of its CPG's cycle (suspended and on
the belt; ninth session), the motoneuron outputs per phase of the neural model alone, the torso's bounce on its
strings and its own roll (kicked, with every valve held; thirty-fifth session), how often the joints sit on their
stops, and whether the leg-load estimate tracks the foot force. Records
every 2 ms control tick of a 20 s run without feedback on the 1.0 m/s belt (the paper's pronk condition) and of one
with feedback on the 0.75 m/s belt, and uses their last 10 s. Then where the load falls in the neural cycle (how
much of each RG-E phase the stance gate of eq. A5 is open, the foot force per RG phase), how far each joint lags its
CPG's command with the robot suspended (the shipped body and three with less joint damping or quicker valves), and
the neural model's own cycle when the feedback is on through the whole extensor phase, only in its first four fifths
or only from its last fifth on, and how often the gate is open in the last fifth of the robot's extensor phases
(thirteenth session: only a load still on there lengthens the cycle). Last, the body variant the
fifth session tried: harder and softer joint stops (``PneumaticDesign`` through the env's ``design`` keyword),
judged by the tests' pace and pronk criteria.
"""

from dataclasses import replace

import gymnasium as gym
import mujoco
import numpy as np

from bioloco_gym import hand_tuned
from bioloco_gym.analysis.criteria import is_pace, is_pronk
from bioloco_gym.analysis.oscillators import true_runs
from bioloco_gym.claims.pneumatic import (
    OWN_CYCLE_S,
    PACE_SEEDS,
    leg_load_correlation,
    pneumatic_run,
    stance_share_in_extensor_phase,
)
from bioloco_gym.claims.two_level_cpg import extensor_phase_ms, gated_feedback_run, period_ms
from bioloco_gym.claims.two_level_cpg import network_run as network_alone
from bioloco_gym.controllers.pneumatic import extensor_onsets, extensor_phase
from bioloco_gym.envs.base import roll_pitch
from bioloco_gym.envs.pneumatic_body import PneumaticQuadrupedBodyEnv
from bioloco_gym.envs.pneumatic_model import (
    FORE_LEG,
    HIND_LEG,
    LEG_NAMES,
    PneumaticDesign,
    PneumaticTorso,
    muscle_table,
    standing_torso_height,
)
from bioloco_gym.neural.two_level_cpg import IDX, NEURONS

#: The feedback setting and belt (m/s) of the pronk run and of the pace run.
BELTS = ((False, 1.0), (True, 0.75))


def record_ticks(
    seconds: float = 20.0,
    feedback: bool = False,
    belt_speed: float = 1.0,
    suspended: bool = False,
    design: PneumaticDesign | None = None,
    motor_map: str = "fill_in",
    values: tuple[tuple[str, float], ...] = (),
    seed: int = 0,
    keep_s: float = 10.0,
) -> dict[str, np.ndarray]:
    """Every control tick of one run under the preset (``values`` replace some of its parameters), last ``keep_s``."""
    env = gym.make(
        "BioLoco/PneumaticQuadruped-v0",
        max_episode_steps=10**6,
        feedback=feedback,
        belt_speed=belt_speed,
        suspended=suspended,
        design=design or PneumaticDesign(),
        motor_map=motor_map,
    )
    policy = hand_tuned(env, dict(values))
    env.reset(seed=seed)
    body = env.unwrapped
    assert isinstance(body, PneumaticQuadrupedBodyEnv)
    torso = body.data.body("torso")
    controller = env.get_wrapper_attr("cpg_info")
    controller_info = env.get_wrapper_attr("controller_info")
    rows: dict[str, list[np.ndarray]] = {
        "force": [],
        "rg": [],
        "joints": [],
        "height": [],
        "load": [],
        "feet": [],
        "gate": [],
    }
    feet = [body.data.site(f"{leg}_foot_site") for leg in LEG_NAMES]
    tick = body.tick

    def recorded(ctrl: np.ndarray) -> None:
        tick(ctrl)
        rows["force"].append(body.foot_force.copy())
        rows["rg"].append(np.asarray(controller()).copy())  # (legs, 2): f(RG-F), f(RG-E)
        rows["joints"].append(body.data.qpos[7:19].copy())
        rows["height"].append(np.array(torso.xpos[2]))
        rows["load"].append(body.leg_load.copy())
        rows["gate"].append(controller_info()["load_feedback"])  # eq. A5's sigmoid where the stance gate is open
        to_torso = torso.xmat.reshape(3, 3).T  # world -> torso frame: the foot's path as the leg draws it
        rows["feet"].append(np.array([to_torso @ (foot.xpos - torso.xpos) for foot in feet]))

    body.tick = recorded  # type: ignore[method-assign]  # an instance attribute, for this run only
    fell = False
    for _ in range(int(seconds / body.dt)):
        if env.step(policy.action)[2]:
            fell = True
            break
    env.close()
    out = {"fell": np.array(fell)}
    keep = int(keep_s / body.tick_dt)
    out |= {k: np.array(v)[-keep:] for k, v in rows.items()}
    out["weight"] = np.array(body.weight)
    out["joint_limit"] = np.array(FORE_LEG.joint_range)
    # Heave frequency of the torso on its strings: two strings in parallel, the whole robot's mass.
    string_stiffness = 2 * PneumaticTorso().string_stiffness
    out["heave_hz"] = np.array(np.sqrt(string_stiffness * 9.81 / body.weight) / (2 * np.pi))
    return out


#: The control tick (s) at which record_ticks samples (the robot's 2 ms sampling).
TICK_S = 0.002


def free_roll(
    duty: float,
    belt_speed: float,
    kick_rad_s: float = 0.5,
    seconds: float = 4.0,
    design: PneumaticDesign | None = None,
) -> tuple[float | None, float, float]:
    """The body's own roll, with no controller: every valve held at ``duty``, 2 s to settle on the belt, then the
    torso's roll rate kicked by ``kick_rad_s``.

    Returns the roll's period (s, twice the mean time between its sign changes; None if it does not swing back), its
    largest excursion (deg) and how much of that is left in the last second. A body whose roll swings at a period of
    its own is what the seed's account of the strong network's failure needs ("not able to synchronize ... with the
    roll body oscillation").
    """
    env = gym.make("BioLoco/PneumaticQuadrupedBody-v0", belt_speed=belt_speed, design=design or PneumaticDesign())
    body = env.unwrapped
    assert isinstance(body, PneumaticQuadrupedBodyEnv)
    env.reset(seed=0)
    action = np.full(body.nu, 2.0 * duty - 1.0, dtype=np.float32)  # duty = (a + 1) / 2, one per muscle
    for _ in range(int(2.0 / body.dt)):
        env.step(action)
    level = roll_pitch(body.data.qpos[3:7])[0]
    body.data.qvel[3] += kick_rad_s  # the free joint's angular velocity about the torso's x axis
    roll: list[float] = []
    tick = body.tick

    def recorded(ctrl: np.ndarray) -> None:
        tick(ctrl)
        roll.append(roll_pitch(body.data.qpos[3:7])[0] - level)

    body.tick = recorded  # type: ignore[method-assign]  # an instance attribute, for this run only
    for _ in range(int(seconds / body.dt)):
        env.step(action)
    env.close()
    angle = np.degrees(roll)
    largest = float(np.abs(angle).max())
    changes = np.flatnonzero(np.diff(np.sign(angle)) != 0)
    period = 2.0 * float(np.diff(changes).mean()) * TICK_S if len(changes) > 2 else None
    return period, largest, float(np.abs(angle[-int(1.0 / TICK_S) :]).max() / largest)


def motoneurons_alone(drive: float = 1.9) -> None:
    f = network_alone(drive)[:, 0]  # the tests' run of the neural model without a body, one leg
    extensor = f[:, IDX["RG_E"]] > f[:, IDX["RG_F"]]
    for name in NEURONS[6:12]:
        i = IDX[name]
        print(f"  {name}: f {f[extensor, i].mean():.2f} in RG-E, {f[~extensor, i].mean():.2f} in RG-F")


def lengthening_alone(drive: float = 1.9) -> None:
    """The neural model's cycle when the load feedback is on through the whole extensor phase (an ideal stance), only
    in its first four fifths (a foot that lifts before its CPG switches) and only from its last fifth on (a foot that
    lands late and stays until the switch); the fifths are of the phase's length without feedback."""
    own = gated_feedback_run(0.0, drive=drive)
    own_ms = period_ms(own[0])
    assert own_ms is not None, f"no rhythm without feedback at drive {drive}"
    extensor_ms = extensor_phase_ms(*own)
    windows = {"whole phase": (0.0, np.inf), "first 4/5": (0.0, 0.8), "last fifth on": (0.8, np.inf)}
    for gain in (0.03, 0.05, 0.07, 0.1):
        shown = []
        for label, window in windows.items():
            period = period_ms(gated_feedback_run(gain, drive=drive, window=window, extensor_ms=extensor_ms)[0])
            shown.append(f"{label} {'held in stance' if period is None else f'x{period / own_ms:.2f}'}")
        print(f"  w {gain}: {'; '.join(shown)} (own cycle {own_ms:.0f} ms)")


def gate_at_extensor_end(run: dict[str, np.ndarray], last: float = 0.2) -> tuple[float, float]:
    """Share of ticks with the eq. A5 gate open (foot switch on while RG-E leads, sigmoid > 0.5) in the last
    ``last`` of each whole extensor phase and in the rest of it, all legs pooled (a :func:`record_ticks` run).

    Only a load still on at the end of the phase lengthens the cycle (:func:`lengthening_alone`)."""
    extensor = extensor_phase(run["rg"])
    gate = run["gate"] > 0.5
    at_end, before = [], []
    for leg in range(extensor.shape[1]):
        for start, end in true_runs(extensor[:, leg]):
            cut = start + int(round((1.0 - last) * (end - start)))
            at_end.append(gate[cut:end, leg].mean())
            before.append(gate[start:cut, leg].mean())
    return float(np.mean(at_end)), float(np.mean(before))


def joint_lag_suspended(design: PneumaticDesign) -> list[float]:
    """How far each joint's angle lags its CPG's extensor command, in the air (no contact: the mechanics alone).

    Per joint of LF and LH (the right legs mirror them), the lag of the peak of the cross-correlation between
    f(RG-E) - f(RG-F) and the joint angle (extension positive), in cycles of the CPG's own rhythm; 0 would be a joint
    that follows its command at once.
    """
    run = record_ticks(suspended=True, design=design)
    command = run["rg"][:, 0, 1] - run["rg"][:, 0, 0]  # the four CPGs are in phase when suspended; LF's stands for all
    command = command - command.mean()
    cycle_ticks = OWN_CYCLE_S / TICK_S
    lags = []
    for leg in (0, 2):
        for joint in range(3):
            angle = run["joints"][:, 3 * leg + joint] - run["joints"][:, 3 * leg + joint].mean()
            xcorr = [np.dot(command[: len(command) - k], angle[k:]) for k in range(int(cycle_ticks))]
            lags.append(round(int(np.argmax(xcorr)) / cycle_ticks, 2))
    return lags


def quicker_legs(damping: float, fill_tau_s: float | None = None) -> PneumaticDesign:
    """The shipped body with another joint damping (and valve time constant)."""
    base = PneumaticDesign().with_legs(damping=damping)
    return base if fill_tau_s is None else replace(base, muscle=replace(base.muscle, fill_tau_s=fill_tau_s))


def foot_loop(run: dict[str, np.ndarray], label: str) -> None:
    """Each foot's path in the torso frame per tenth of its CPG's cycle, counted from the onset of RG-E.

    Height in mm below the foot's highest point (0 = highest), fore-aft in mm about the mean (+ = forward), and the
    share of the tenth with the foot switch on. A leg that steps as the paper describes is low while it moves back
    (RG-E: touch-down and stance) and high while it moves forward (RG-F: lift-off and swing); LF and LH stand for
    their right-hand twins.
    """
    print(f"  {label}:")
    for leg in (0, 2):
        extensor = extensor_phase(run["rg"])[:, leg]
        onsets = extensor_onsets(extensor)
        tenth = np.full(len(extensor), -1)
        for start, end in zip(onsets[:-1], onsets[1:], strict=True):
            tenth[start:end] = (10 * np.arange(end - start)) // (end - start)
        x, z = run["feet"][:, leg, 0], run["feet"][:, leg, 2]
        by_tenth = [tenth == k for k in range(10)]
        height = np.array([z[k].mean() for k in by_tenth])
        fore_aft = np.array([x[k].mean() for k in by_tenth])
        stance = [float(np.mean(run["force"][k, leg] >= 5.0)) for k in by_tenth]
        print(f"    {LEG_NAMES[leg]} height {np.round((height - height.max()) * 1e3).astype(int)}")
        print(f"       fore-aft {np.round((fore_aft - fore_aft.mean()) * 1e3).astype(int)}")
        print(f"       on the belt {np.round(stance, 1)}")


def stance_alignment(run: dict[str, np.ndarray]) -> None:
    """Per leg: how much of the RG-E phase the stance gate of eq. A5 is open, and the foot force per RG phase."""
    force, rg = run["force"], run["rg"]
    for leg, name in enumerate(("LF", "RF", "LH", "RH")):
        extensor = extensor_phase(rg)[:, leg]
        gate_open = np.mean(force[extensor, leg] >= 5.0)
        in_extensor, in_flexor = force[extensor, leg].mean(), force[~extensor, leg].mean()
        print(
            f"  {name}: foot switch on in {gate_open:.2f} of the RG-E phase; foot force {in_extensor:.1f} N in RG-E, "
            f"{in_flexor:.1f} N in RG-F"
        )


def standing_on_the_valves(arms: tuple[float, ...] = (0.015, 0.02, 0.025, 0.03)) -> None:
    """Belt at rest, every valve held at one duty for 5 s: torso height and the weight on the feet (last 2 s).

    The seed (section 2.1): the robot is "slightly suspended", a "weak constraint" that "cannot prevent our robot from
    falling", the torso hanging ~50 mm lower without the feet on the ground than when it runs; and the muscles' lengths
    and attachments were chosen "such that the force and the moving range of each joint can be satisfied". So the
    legs should be able to hold the robot off its strings. Shipped arms 15 mm; the others are ``strong_legs`` in
    ``scripts/pneumatic_lever_scans.py``.
    """
    for arm in arms:
        design = PneumaticDesign().with_legs(moment_arm=arm)
        cells = []
        for duty in (0.0, 0.5, 1.0):
            env = PneumaticQuadrupedBodyEnv(belt_speed=0.0, design=design)
            env.reset(seed=0)
            action = np.full(env.nu, 2.0 * duty - 1.0, dtype=np.float32)
            heights, feet = [], []
            for step in range(100):
                info = env.step(action)[4]
                if step >= 60:
                    heights.append(info["torso_height"])
                    feet.append(info["foot_force"].sum())
            lift_mm = (np.mean(heights) - design.hanging_height) * 1e3
            cells.append(f"duty {duty}: feet {np.mean(feet) / env.weight:.2f} of the weight, {lift_mm:+.0f} mm")
            env.close()
        print(f"  arms {arm * 1e3:.0f} mm: " + "; ".join(cells))


def stance_muscles_and_leg_length(design: PneumaticDesign | None = None) -> None:
    """How each leg's stance muscles (Mn2, Mn4, Mn6) move its foot, quasi-statically.

    Each muscle, contracting, turns the joints it crosses in proportion to its moment arms (equal stiffness at every
    joint, as in the model's equal arms); the foot's displacement per radian of that turn is the leg's kinematics at
    standing. A leg that steps as the paper's should lengthen (foot down) in stance and shorten in swing (the reverse
    set, Mn1, Mn3, Mn5).
    """
    design = design or PneumaticDesign()
    env = PneumaticQuadrupedBodyEnv(design=design)
    env.reset(seed=0)
    model, data = env.model, env.data
    stance_muscles = ("prox_extensor", "mid_extensor", "biarticular_extensor")
    for leg_name, leg in (("LF", design.fore), ("LH", design.hind)):
        qpos_adr = [model.joint(f"{leg_name}_{joint}").qposadr[0] for joint in leg.joints]
        site_id = model.site(f"{leg_name}_foot_site").id

        def foot(q: np.ndarray, adr: list[int] = qpos_adr, site: int = site_id) -> np.ndarray:
            data.qpos[adr] = q
            mujoco.mj_kinematics(model, data)
            return data.site_xpos[site, [0, 2]].copy()

        rest = foot(np.zeros(3))
        jacobian = np.array([(foot(1e-5 * np.eye(3)[j]) - rest) / 1e-5 for j in range(3)])
        foot(np.zeros(3))
        moves = {}
        for muscle, coefs in muscle_table(leg):
            turn = np.zeros(3)
            for joint, coef in coefs.items():
                turn[joint] = -coef / leg.moment_arm  # contracting shortens the muscle: against its coefficient
            moves[muscle] = turn @ jacobian
        stance = np.sum([moves[m] for m in stance_muscles], axis=0)
        parts = ", ".join(f"{m} {1e3 * moves[m][1]:+.0f}" for m in stance_muscles)
        print(
            f"  {leg_name}: stance set moves the foot {1e3 * stance[0]:+.0f} mm fore-aft and {1e3 * stance[1]:+.0f} mm "
            f"up per radian (negative = the leg lengthens; {parts})"
        )
    env.close()


def main() -> None:
    run = record_ticks()
    force, rg, joints = run["force"], run["rg"], run["joints"]
    print(f"feet carry {force.sum(axis=1).mean():.1f} N of the {float(run['weight']):.1f} N weight (mean, last 10 s)")
    for leg, name in enumerate(("LF", "RF", "LH", "RH")):
        stance = force[:, leg] >= 5.0
        extensor = extensor_phase(rg)[:, leg]
        in_extensor = (stance & extensor).sum() / max(stance.sum(), 1)
        q = joints[:, 3 * leg : 3 * leg + 3]
        q_extensor, q_flexor = np.round(q[extensor].mean(axis=0), 2), np.round(q[~extensor].mean(axis=0), 2)
        print(
            f"{name}: on the belt {stance.mean():.2f} of the time, {in_extensor:.2f} of it in the RG-E phase; "
            f"joints (rad) in RG-E {q_extensor}, in RG-F {q_flexor}"
        )
    # The same share as the claims test measures it: env steps (50 ms) of a 30 s run, its last 10 s.
    shares = {fb: stance_share_in_extensor_phase(pneumatic_run(30.0, feedback=fb, belt_speed=b)[0]) for fb, b in BELTS}
    print(
        f"  over env steps (the claims test's measure): stance in RG-E {np.round(shares[False], 2)} without feedback "
        f"(1.0 m/s), {np.round(shares[True], 2)} with it (0.75 m/s)"
    )
    print(
        f"torso centre {1e3 * (run['height'].mean() - PneumaticDesign().hanging_height):+.0f} mm above its hanging "
        f"height (the strings alone; paper: ~50 mm)"
    )
    print("standing on the valves (belt at rest, every valve at one duty; height above the hanging height):")
    standing_on_the_valves()
    print("the stance muscles and the leg's length (quasi-static, the shipped legs):")
    stance_muscles_and_leg_length()
    print("foot loops per tenth of the CPG cycle from the RG-E onset (mm; the shipped body):")
    foot_loop(record_ticks(suspended=True), "suspended")
    foot_loop(run, "no feedback, 1.0 m/s belt")
    print("motoneurons of the neural model alone (d 1.9):")
    motoneurons_alone()
    height = run["height"]
    cycle_hz = 1.0 / OWN_CYCLE_S
    print(
        f"torso centre between {height.min():.3f} and {height.max():.3f} m (standing {standing_torso_height():.3f} m); "
        f"heave frequency on the strings {float(run['heave_hz']):.2f} Hz against the CPG's {cycle_hz:.2f} Hz"
    )
    print("the body's own roll (no controller, every valve at one duty, the roll rate kicked 0.5 rad/s):")
    for belt in (0.0, 0.75):
        for duty in (0.0, 0.5, 1.0):
            period, largest, left = free_roll(duty, belt)
            swing = "no swing back" if period is None else f"swings at {period:.2f} s"
            print(f"  belt {belt} m/s, duty {duty}: rolls {largest:.2f} deg, {swing}, {left:.2f} of it left 3-4 s on")
    at_stop = np.mean(np.abs(joints) > 0.95 * float(run["joint_limit"]))
    print(
        f"joints at a stop (within 5 % of +-{np.degrees(float(run['joint_limit'])):.0f} deg): "
        f"{at_stop:.2f} of all samples"
    )
    fed = record_ticks(feedback=True, belt_speed=0.75)
    correlation = [np.corrcoef(fed["load"][:, leg], fed["force"][:, leg])[0, 1] for leg in range(4)]
    print(
        f"with feedback (0.75 m/s): leg-load estimate {fed['load'].min():.0f}-{fed['load'].max():.0f} N, correlation "
        f"with the foot force per leg {np.round(correlation, 2)} over 2 ms ticks, "
        f"{np.round(leg_load_correlation(), 2)} over env steps (the claims test's measure)"
    )
    print("with feedback, where the load falls in the neural cycle (the gate of eq. A5 needs the foot on the belt):")
    stance_alignment(fed)
    at_end, before = gate_at_extensor_end(fed)
    print(f"  gate open in the last fifth of the extensor phases {at_end:.2f}, in their first four fifths {before:.2f}")
    print("suspended, each joint's lag behind its CPG's extensor command (cycles; LF then LH, proximal to distal):")
    print(f"  shipped body: {joint_lag_suspended(PneumaticDesign())}")
    for damping, tau in ((0.3, None), (0.1, None), (0.1, 0.015)):
        valves = "" if tau is None else f", valves tau {tau * 1000:.0f} ms"
        print(f"  damping {damping}{valves}: {joint_lag_suspended(quicker_legs(damping, tau))}")
    print("neural model alone, feedback on through the extensor phase or part of it (preset drive 1.9):")
    lengthening_alone()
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
