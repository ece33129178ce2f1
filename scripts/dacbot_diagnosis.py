"""Why DACBOT's cadence does not rise with the belt: python scripts/dacbot_diagnosis.py (about three minutes).

Prints, for the reflex controller alone (the rhythm the CPGs learn):

1. the stride geometry on the 0.21 and 0.37 m/s belts: where the swing foot lands relative to its hip and with
   what knee angle, how far the belt carries the planted foot, and how long the knee takes to pass 170 degrees
   (the network's role switch, controllers.md 3.3);
2. the cadence at belt 0.21 / 0.29 / 0.37 m/s for body variants the model card lists as tried: a support frame
   that carries more of the weight, faster, slower or weaker motors, the AEA threshold, a frame stiff in z, wider
   hip stops, softer or stiffer frame springs in pitch and fore-aft, a torso held leaning forward or back, softer or
   stiffer ankle springs, shorter or longer feet; for the controller's sensor preprocessing
   (eq. 1) with less lag or none; for a role switch that asks less of the landing knee than the lab's 170 degrees;
   for a foot switch that needs more of the foot's load; for the knees driven by the lab code's three rules
   (``knee_control="state_machine"``) instead of their motor neurons; for the lab code's two other DACBOT gait
   profiles (stretch-receptor ranges and gains); and for levers aimed at a stance foot that rides the belt (a role
   switch at touchdown with more friction, weaker hips or a stiff fore-aft frame, a frame relaxed below standing, a
   rear hip stop nearer vertical), with the feet's slip over the belt.

``python scripts/dacbot_diagnosis.py figure`` draws two strides of the reflex on each belt (hip and knee angles, foot
switches, the network's stance, the foot's reach) into ``docs/dacbot_stride_trace.png``.

All runs are seed 0; the env has no random element. Numbers go on the model card (envs_assets/dacbot/README.md).
"""

from __future__ import annotations

import math
import sys
import warnings
from dataclasses import replace
from typing import Any

import gymnasium as gym
import numpy as np

import bioloco_gym
from bioloco_gym.analysis.gait import debounce, leading_touchdowns
from bioloco_gym.bench.rollout import Rollout, rollout
from bioloco_gym.claims.dacbot import reflex_belt_gait
from bioloco_gym.claims.runs import Overrides, preset_run
from bioloco_gym.envs.base import body_of
from bioloco_gym.envs.dacbot_body import HIP_ZERO_DEG, KNEE_ZERO_DEG
from bioloco_gym.envs.dacbot_model import BipedLeg, BipedTorso, DacbotDesign, VoltageMotor
from bioloco_gym.neural.reflex import ReflexParams

BELTS = (0.21, 0.29, 0.37)
#: The switch threshold of the network (controllers.md 3.3): a leg becomes the stance leg past this knee angle.
SWITCH_KNEE_DEG = 170.0


def reflex_run(seconds: float, belt: float, design: DacbotDesign | None = None, **kwargs: Any) -> Rollout:
    record = ("foot_reach", "foot_slip", "foot_contact", "joint_angles_deg", "reflex_stance")
    return preset_run(
        "BioLoco/DACBOT-v0", seconds, record=record, controller="reflex", belt_speed=belt, design=design, **kwargs
    )


def stride_geometry(run: Rollout, t0: float = 20.0) -> dict[str, float]:
    """Medians over the left leg's steps after ``t0`` (positions in cm, times in s, at the 50 ms env step).

    Steps are found as in the tests (``leg_step_hz``): touchdowns of the debounced foot switch with the leg ahead of
    the hip (hip encoder past vertical), so the trailing foot brushing the belt at lift-off is not one.
    """
    per_step = int(round(run.step_dt / run.sample_dt))
    first = int(t0 / run.sample_dt)
    angles = np.asarray(run.infos["joint_angles_deg"])
    knee = angles[:, 1]
    reach = 100.0 * np.asarray(run.infos["foot_reach"])[:, 0]
    stance = np.asarray(run.infos["reflex_stance"])[:, 0] > 0.5
    contact = debounce(run.contacts[first:], run.sample_dt, *run.debounce)
    forward = np.repeat(angles[:, 0::2], per_step, axis=0)[first : first + len(contact)] > HIP_ZERO_DEG
    downs = leading_touchdowns(contact, forward)[0]
    rows = []
    for a, b in zip(downs[:-1], downs[1:], strict=True):
        lift = np.flatnonzero(~contact[a:b, 0])
        # Env-step rows of the touchdown and of the lift-off (samples -> steps).
        td, end = (first + a) // per_step, (first + a + (lift[0] if len(lift) else b - a)) // per_step
        straight = np.flatnonzero(knee[td:end] > SWITCH_KNEE_DEG)
        switch = np.flatnonzero(stance[td:end])
        rows.append(
            (
                knee[td],
                reach[td],
                reach[td:end].min() if end > td else np.nan,
                straight[0] * run.step_dt if len(straight) else np.nan,
                switch[0] * run.step_dt if len(switch) else np.nan,
            )
        )
    if not rows:  # no step with the leg ahead of the hip
        rows.append((np.nan,) * 5)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a column with no switch at all is NaN
        knee_td, reach_td, reach_back, to_straight, to_switch = np.nanmedian(np.array(rows), axis=0)
    return {
        "knee_td": knee_td,
        "reach_td": reach_td,
        "reach_back": reach_back,
        "to_straight": to_straight,
        "to_switch": to_switch,
    }


def network_rollout(
    reflex: ReflexParams,
    seconds: float,
    belt_speed: Any,
    *,
    values: Overrides = (),
    design: DacbotDesign | None = None,
    foot_friction: float | None = None,
    record: tuple[str, ...] = ("foot_slip", "foot_contact"),
    **kwargs: Any,
) -> Rollout:
    """A seed-0 run of ``BioLoco/DACBOT-v0`` (``kwargs``: more ``gym.make`` keywords) under another reflex network.

    ``values`` replace preset values; ``foot_friction`` replaces the sliding friction of every geom (a contact takes
    the larger of its pair's, so this is the feet's on the belt).
    """
    env = gym.make("BioLoco/DACBOT-v0", belt_speed=belt_speed, design=design, max_episode_steps=10**6, **kwargs)
    env.set_wrapper_attr("reflex", reflex)
    if foot_friction is not None:
        friction = body_of(env).model.geom_friction
        friction[:, 0] = np.where(friction[:, 0] > 0.0, foot_friction, 0.0)
    run = rollout(env, bioloco_gym.hand_tuned(env, dict(values)), seconds, seed=0, record=record)
    env.close()
    return run


def network_cadence(
    reflex: ReflexParams,
    values: Overrides = (),
    *,
    labels: bool = False,
    design: DacbotDesign | None = None,
    foot_friction: float | None = None,
    slip: bool = False,
    belts: tuple[float, ...] = BELTS,
) -> str:
    """:func:`cadence` under another reflex network (its constants, not a keyword of the env), 30-50 s.

    ``values`` replace preset values (G and Theta_A are the action's), as in :func:`cadence`; ``design`` is the body
    (the model card's by default); ``foot_friction`` the feet's sliding friction (:func:`network_rollout`); with
    ``slip`` each entry adds the feet's mean speed over the belt while their switches are on (m/s); ``belts`` are
    the belt speeds (m/s).
    """
    hz = []
    for belt in belts:
        run = network_rollout(
            reflex, 50.0, belt, values=values, design=design, foot_friction=foot_friction, controller="reflex"
        )
        report = run.gait_between(30.0, 50.0)
        text = f"{1.0 / report.period:.3f}" if report.stepping and math.isfinite(report.period) else "none"
        notes = [report.label] if labels else []
        if slip:
            late = slice(int(30.0 / run.step_dt), None)
            down = np.asarray(run.infos["foot_contact"])[late]
            notes.append(f"slip {np.abs(np.asarray(run.infos['foot_slip'])[late])[down].mean():.2f}")
        hz.append(f"{text} ({', '.join(notes)})" if notes else text)
    return " / ".join(hz)


def cadence(design: DacbotDesign | None, *, labels: bool = False, **kwargs: Any) -> str:
    """Stride frequency (Hz) on each belt of :data:`BELTS`, 30-50 s; with ``labels``, each with its gait label."""
    hz = []
    for belt in BELTS:
        report = reflex_belt_gait(belt, design=design, **kwargs)
        text = f"{1.0 / report.period:.3f}" if report.stepping else "none"
        hz.append(f"{text} ({report.label})" if labels else text)
    return " / ".join(hz)


FIGURE = "docs/dacbot_stride_trace.png"


def figure(path: str = FIGURE, t0: float = 24.0, seconds: float = 4.6) -> None:
    """Two strides of the reflex alone on each belt: where the half-cycle goes (the README's DACBOT section).

    Per belt: the hip and knee encoder angles of both legs (the network's receptor limits dashed), and per leg the foot
    switch (thin bar) under the network's stance (the ground-contact neuron, thick bar), with the foot's position
    relative to its hip.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    reflex = ReflexParams()
    fig, axes = plt.subplots(3, 2, figsize=(11, 7.5), sharex=True, sharey="row")
    for column, belt in enumerate((0.21, 0.37)):
        run = reflex_run(t0 + seconds, belt)
        rows = slice(int(round(t0 / run.step_dt)), None)
        time = np.arange(len(run.x_velocity))[rows] * run.step_dt
        angles = np.asarray(run.infos["joint_angles_deg"])[rows]
        stance = np.asarray(run.infos["reflex_stance"])[rows] > 0.5
        contact = np.asarray(run.infos["foot_contact"])[rows]
        reach = 100.0 * np.asarray(run.infos["foot_reach"])[rows]
        hip_ax, knee_ax, foot_ax = axes[:, column]
        for leg, (name, colour) in enumerate((("L", "tab:blue"), ("R", "tab:red"))):
            hip_ax.plot(time, angles[:, 2 * leg], color=colour, label=f"hip {name}")
            knee_ax.plot(time, angles[:, 2 * leg + 1], color=colour, label=f"knee {name}")
            base = 1.5 * (1 - leg)
            foot_ax.fill_between(time, base, base + 0.9, where=stance[:, leg], color=colour, alpha=0.35, step="mid")
            foot_ax.fill_between(time, base + 0.35, base + 0.55, where=contact[:, leg], color=colour, step="mid")
            foot_ax.plot(time, base + 0.45 + reach[:, leg] / 20.0, color="k", lw=0.8)
        for limit in reflex.hip_range:
            hip_ax.axhline(limit, color="0.5", ls="--", lw=0.8)
        knee_ax.axhline(SWITCH_KNEE_DEG, color="0.5", ls="--", lw=0.8)
        hip_ax.set_title(f"belt {belt} m/s, reflex alone (seed 0)", fontsize=10)
        foot_ax.set_xlabel("time (s)")
    axes[0, 0].set_ylabel("hip (deg; 90 vertical)")
    axes[1, 0].set_ylabel("knee (deg; 180 straight)")
    axes[2, 0].set_ylabel("L (top), R")
    axes[2, 0].set_yticks([])
    axes[0, 0].legend(fontsize=8, loc="lower left")
    axes[1, 0].legend(fontsize=8, loc="lower left")
    fig.suptitle(
        "wide bars: the network's stance (its ground-contact neuron); narrow bars: the foot switch; black: the foot's"
        " position relative to its hip\n(18 cm a wide bar's height, its middle 0, down = behind); dashed: the hip"
        " receptors' 75 and 95 deg, the network's 170 deg role switch",
        fontsize=9,
    )
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.93))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")


def main() -> None:
    if sys.argv[1:] == ["figure"]:
        figure()
        return
    print(f"hip = {HIP_ZERO_DEG:.0f} deg vertical, knee {KNEE_ZERO_DEG:.0f} deg straight; left leg, 20-40 s")
    for belt in (0.21, 0.37):
        g = stride_geometry(reflex_run(40.0, belt))
        print(
            f"belt {belt} m/s: touchdown at knee {g['knee_td']:.0f} deg, foot {g['reach_td']:+.1f} cm from the hip; "
            f"carried back to {g['reach_back']:+.1f} cm; after touchdown the knee passes {SWITCH_KNEE_DEG:.0f} deg in "
            f"{g['to_straight']:.2f} s, the network switches roles in {g['to_switch']:.2f} s (filtered angles)"
        )
    print(f"cadence (Hz) at belt {' / '.join(map(str, BELTS))} m/s:")
    print(f"  model card body: {cadence(None)}")
    for lift in (0.01, 0.02, 0.03):
        lifted = DacbotDesign(torso=BipedTorso(support_z_lift=lift))
        print(f"  frame relaxed {100 * lift:.0f} cm above standing: {cadence(lifted)}")
    motor = VoltageMotor()
    for stall in (0.5, 0.35, 0.25):
        weak = replace(motor, stall_torque=stall)
        print(
            f"  all four motors {stall} N·m stall (0.7 now): {cadence(DacbotDesign(hip_motor=weak, knee_motor=weak))}"
        )
    for aea in (88.0, 90.0, 92.0, 98.0, 100.0):
        print(f"  AEA threshold {aea:.0f} deg (preset 95): {cadence(None, values=(('aea_threshold', aea),))}")
    variants = {
        "knees 9 rad/s": DacbotDesign(knee_motor=replace(motor, no_load_speed=9.0)),
        "knees 12 rad/s": DacbotDesign(knee_motor=replace(motor, no_load_speed=12.0)),
        "hips 4 rad/s, knees 9 rad/s": DacbotDesign(
            hip_motor=replace(motor, no_load_speed=4.0), knee_motor=replace(motor, no_load_speed=9.0)
        ),
    }
    for name, design in variants.items():
        print(f"  {name}: {cadence(design)}")
    # A frame stiff in z, relaxed a little below standing: the swing foot lands in front with the knee straight.
    stiff = DacbotDesign(torso=BipedTorso(support_z_stiffness=1000.0, support_z_lift=-0.007))
    g = stride_geometry(reflex_run(40.0, 0.21, stiff))
    print(
        f"  frame 1000 N/m in z, relaxed 0.7 cm below standing: {cadence(stiff)} (on 0.21 m/s: touchdown at knee "
        f"{g['knee_td']:.0f} deg, {g['reach_td']:+.1f} cm from the hip, roles switched {g['to_switch']:.2f} s later)"
    )
    # Wider hip stops (the paper: "around 120 and 60 deg"): a rear stop further back would let the planted foot ride
    # the belt longer while its knee straightens, instead of slipping at the stop.
    for rear, front in ((35, 30), (40, 30), (45, 30), (35, 35), (40, 40)):
        wide = DacbotDesign(leg=BipedLeg(hip_range=(-math.radians(rear), math.radians(front))))
        print(f"  hip stops {rear} deg back, {front} deg forward (30 / 30 now): {cadence(wide, labels=True)}")
    torso = BipedTorso()
    for pitch in (1.0, 3.0, 10.0):
        springy = DacbotDesign(torso=replace(torso, support_pitch_stiffness=pitch))
        print(f"  frame {pitch:.0f} N·m/rad in pitch: {cadence(springy)}")
    for fore_aft in (20.0, 1000.0):
        soft = DacbotDesign(torso=replace(torso, support_x_stiffness=fore_aft))
        print(f"  frame {fore_aft:.0f} N/m fore-aft: {cadence(soft)}")
    # The paper's "running posture" on the faster belt: the frame holding the torso leant forward (or back), so that
    # the hips' stops sit further back (or forward) relative to the belt. 10 deg forward: pitch 8.5 deg in walking.
    for lean in (-10.0, -5.0, 5.0, 10.0):
        leaning = DacbotDesign(torso=replace(torso, support_pitch_lean=math.radians(lean)))
        print(f"  torso leant {lean:+.0f} deg (nose down +; upright now): {cadence(leaning, labels=True)}")
    # The springy ankles (section 2.1, stiffness not given): a softer one keeps the flat foot on the belt longer as
    # the leg turns, a stiffer one tips it onto its edge.
    for ankle in (0.1, 2.0, 5.0):
        sprung = DacbotDesign(leg=BipedLeg(ankle_stiffness=ankle))
        print(f"  ankle springs {ankle} N·m/rad (0.5 now): {cadence(sprung, labels=True)}")
    # The flat foot's length heel to toe (not given; 5 cm now): a longer sole touches the belt sooner in the swing and
    # keeps its switch on longer as the leg turns over it.
    for length in (0.03, 0.08, 0.11):
        footed = DacbotDesign(leg=BipedLeg(foot_length=length))
        print(f"  feet {100 * length:.0f} cm long (5 now): {cadence(footed, labels=True)}")
    # The controller's preprocessing (eq. 1, w_r 0.8 in the paper: a 0.22 s lag at 20 Hz) with less lag or none.
    for w_r in (0.55, 0.3, 0.0):
        print(f"  sensor filter w_r {w_r}: {cadence(None, sensor_filter=w_r)}")
    # A foot switch that needs more of the foot's load (the lab code's piezo window, controllers.md 3.3): the roles
    # would change only once the landed foot carries weight, which a faster belt might bring sooner.
    for threshold in (1.5, 2.0, 2.5, 3.0):
        print(
            f"  foot switch on above {threshold} N (1 now): {cadence(None, labels=True, contact_threshold_n=threshold)}"
        )
    for knee in (150.0, 130.0, 100.0):
        stance = ReflexParams(stance_knee=knee)
        print(f"  roles switch once the landing knee passes {knee:.0f} deg (lab: 170): {network_cadence(stance)}")
    # The lab code's DACBOT knee rules instead of the knee motor neurons (controllers.md 3.3), with the paper's
    # filter and with less lag (the lab code filters its angles with 0.55 on top of its input).
    for w_r in (0.8, 0.55, 0.3):
        rules = cadence(None, labels=True, knee_control="state_machine", sensor_filter=w_r)
        print(f"  knee state machine, sensor filter w_r {w_r}: {rules}")
    # The lab code's two other DACBOT gait profiles (controllers.md 3.3, cGaitProfile: hip and knee stretch-receptor
    # ranges, hip and knee gains; Theta_A = the hip's theta_max as in the default profile).
    profiles: tuple[tuple[tuple[float, float], tuple[float, float], float, float], ...] = (
        ((78.0, 97.0), (115.0, 175.0), 2.0, 1.5),
        ((78.0, 115.0), (115.0, 175.0), 2.0, 2.7),
    )
    for hip_range, knee_range, hip_gain, knee_gain in profiles:
        profile = ReflexParams(hip_range=hip_range, knee_range=knee_range, hip_gain=hip_gain, knee_gain=knee_gain)
        text = network_cadence(profile, (("motor_gain", hip_gain), ("aea_threshold", hip_range[1])), labels=True)
        shown = (*hip_range, *knee_range, hip_gain, knee_gain)
        print(f"  lab gait profile {shown} (default (75, 95, 115, 175, 2.2, 1.8)): {text}")
    # A stance foot that rides the belt (thirtieth session): the roles switched at touchdown (the seed's text)
    # with a foot that grips (friction 3.0), weaker hips or a stiff fore-aft frame; a frame relaxed below standing,
    # which leaves more of the weight to the feet; a rear hip stop nearer vertical, so that the hips sag less.
    touchdown = ReflexParams(role_switch="touchdown")
    lab = ReflexParams()
    print(f"  roles switch at touchdown, foot friction 3.0: {network_cadence(touchdown, foot_friction=3.0, slip=True)}")
    weak_hips = DacbotDesign(hip_motor=replace(motor, stall_torque=0.35))
    print(f"  roles switch at touchdown, hips 0.35 N·m: {network_cadence(touchdown, design=weak_hips, slip=True)}")
    held = DacbotDesign(torso=replace(torso, support_x_stiffness=1000.0))
    text = network_cadence(touchdown, design=held, foot_friction=3.0, slip=True)
    print(f"  roles switch at touchdown, friction 3.0, frame 1000 N/m fore-aft: {text}")
    for lift in (-0.02, -0.04):
        for stiffness in (100.0, 30.0):
            low = DacbotDesign(torso=replace(torso, support_z_lift=lift, support_z_stiffness=stiffness))
            for name, network in (("lab switch", lab), ("switch at touchdown", touchdown)):
                text = network_cadence(network, design=low, labels=True, slip=True)
                frame = f"frame relaxed {-100 * lift:.0f} cm below standing, {stiffness:.0f} N/m up-down"
                print(f"  {frame}, {name}: {text}")
    for rear in (10, 15, 20):
        upright = DacbotDesign(leg=BipedLeg(hip_range=(-math.radians(rear), math.radians(30))))
        for name, network in (("lab switch", lab), ("switch at touchdown", touchdown)):
            text = network_cadence(network, design=upright, labels=True, slip=True)
            print(f"  rear hip stop {rear} deg back (30 now), {name}: {text}")


if __name__ == "__main__":
    main()
