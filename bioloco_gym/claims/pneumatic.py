"""The pneumatic quadruped's claims (seed 000, section 3): a pronk without leg-load feedback, a pace with it.

Runs of ``BioLoco/PneumaticQuadruped-v0`` under the preset (the weak network, alpha -0.02, beta +0.02) unless stated;
gait metrics from the foot switches over the last :data:`GAIT_WINDOW_S`; the CPG cycle from the RG-F outputs.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, NamedTuple

import numpy as np

from bioloco_gym.analysis.criteria import LF, LH, RF, RH, is_pace
from bioloco_gym.analysis.gait import GaitReport, debounce, gait_report, touchdowns
from bioloco_gym.analysis.oscillators import phase_locking
from bioloco_gym.bench.rollout import Rollout
from bioloco_gym.claims.runs import preset_run
from bioloco_gym.controllers.pneumatic import extensor_onsets, extensor_phase
from bioloco_gym.envs.pneumatic_model import (
    CORNER_STRINGS_DESIGN,
    LOADED_STANCE_DESIGN,
    TOW_FREE_DESIGN,
    PneumaticDesign,
)

ENV_ID = "BioLoco/PneumaticQuadruped-v0"
#: The CPG's own cycle at the preset drive, s (paper 0.47 s; the network alone: claims.two_level_cpg).
OWN_CYCLE_S = 0.471
#: The seeds every pace claim holds for.
PACE_SEEDS = (0, 1, 2, 3)
#: The start disturbance of the disturbed-start claims (``reset_noise_scale``): every joint angle off by up to 0.01 rad,
#: every joint and torso velocity by up to 0.01 rad/s or m/s. The model is built left-right symmetric and, undisturbed,
#: stays exactly so; a real robot is not (model card, "A disturbed start").
DISTURBANCE = 0.01
#: When the paper's protocol sets the robot down on the belt (``placed_at``), s: "suspended in the air at the
#: beginning", long enough for the strong network to swing the legs at a pace there (it does within 2-4 s from a
#: perturbed start), then "placed on the treadmill" (section 3.2).
PLACED_AT_S = 5.0
#: The gait analysis window at the end of a run, s.
GAIT_WINDOW_S = 10.0
#: What every claim run records beside the default series.
RECORD = ("roll", "load_feedback", "torso_height", "foot_force", "suspension_pull", "foot_height")


def pneumatic_run(seconds: float = 20.0, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """A run under the preset (``kwargs``: ``seed``, ``gym.make``) and its gait over the last :data:`GAIT_WINDOW_S`."""
    run = preset_run(ENV_ID, seconds, record=RECORD, **kwargs)
    return run, run.gait(window_s=GAIT_WINDOW_S)


def placed_run(seconds: float = 30.0, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """The paper's protocol (section 3.2): in the air on the harness, then set down on the belt, under the preset.

    :data:`PLACED_AT_S` in the air, then ``seconds`` on the 0.75 m/s belt (``kwargs``: ``seed``, ``gym.make``).
    """
    return pneumatic_run(PLACED_AT_S + seconds, placed_at=PLACED_AT_S, belt_speed=0.75, **kwargs)


def in_the_air(run: Rollout) -> tuple[np.ndarray, np.ndarray]:
    """Of a :func:`placed_run`: the foot switches (samples, legs) and CPG outputs (steps, legs, ...) in the air."""
    return run.contacts[: int(PLACED_AT_S / run.sample_dt)], run.cpg[: int(PLACED_AT_S / run.step_dt)]


def cpg_gait_in_the_air(run: Rollout, seconds: float = 3.0) -> GaitReport:
    """Of a :func:`placed_run`: the CPGs' own gait (read as by :func:`neural_gait`) over its last ``seconds`` aloft."""
    return gait_report(extensor_phase(in_the_air(run)[1]), run.step_dt, window_s=seconds)


def loaded_stance_run(seconds: float = 20.0, **kwargs: Any) -> tuple[Rollout, GaitReport]:
    """A run of the option body ``LOADED_STANCE_DESIGN`` with the seed's touch-down synergy, under the preset."""
    return pneumatic_run(seconds=seconds, design=LOADED_STANCE_DESIGN, motor_map="paper_touchdown", **kwargs)


#: A feedback gain "excessively increased" (section 3), x10 the preset's, on the tow-free option body: there it holds
#: the stance of the legs the body leans onto too long (model card, "Towed by its strings").
TOO_LARGE_GAIN = 0.3


def tow_free_pace_run(seed: int, feedback_gain: float | None = None) -> tuple[Rollout, GaitReport]:
    """The tow-free option body's pace run: ``TOW_FREE_DESIGN``, feedback, 0.75 m/s, 30 s, under the preset.

    ``feedback_gain``: replaces the preset's w where given.
    """
    values = () if feedback_gain is None else (("feedback_gain", feedback_gain),)
    return pneumatic_run(30.0, seed=seed, feedback=True, belt_speed=0.75, design=TOW_FREE_DESIGN, values=values)


def corner_strings_design(spread: float | None) -> PneumaticDesign:
    """The shipped body on corner strings: each end's string split over two points of its top edge.

    ``spread``: how far out the points sit, as a share of the way to the corner (the roll stiffness grows with its
    square); ``None``: the shipped centre strings.
    """
    if spread is None:
        return PneumaticDesign()
    return replace(CORNER_STRINGS_DESIGN, torso=replace(CORNER_STRINGS_DESIGN.torso, string_spread=spread))


class PaceRun(NamedTuple):
    """A pace run (:func:`steady_pace_run`) read three ways."""

    #: Paces by the issue's criterion (the mean pattern), without a fall.
    paced: bool
    #: The stride-by-stride label: "pace" where every stride holds the pattern.
    label: str
    #: The footfall cycle, s.
    period: float
    #: How high the lowest foot swings (:func:`swing_height`), m.
    lowest_swing: float
    #: The mean speed over the belt over the last 10 s, m/s.
    speed: float

    @property
    def stepping(self) -> bool:
        """Paces by the criterion with every foot swinging clear of the belt (:data:`SWING_CLEARANCE_M`)."""
        return self.paced and self.lowest_swing > SWING_CLEARANCE_M


def steady_pace_run(
    design: PneumaticDesign,
    coupling: str,
    seed: int,
    cpg_init: str = "in_phase",
    drive: float | None = None,
    placed_at: float | None = None,
    **env_kwargs: Any,
) -> PaceRun:
    """A pace run read three ways: by the issue's criterion, stride by stride, and whether every foot steps.

    Feedback on the 0.75 m/s belt, 30 s on it, ``drive`` None: the preset's. ``placed_at`` (s): the robot starts in
    the air and is set down on the belt then (the paper's protocol, :data:`PLACED_AT_S`), and the run is that much
    longer. ``env_kwargs``: further ``gym.make`` keywords (e.g. ``motor_map``). The run of the roll-stiffness
    comparison (model card, "The body's own roll") and of the tow-free ones ("Towed by its strings").
    """
    kwargs: dict[str, Any] = dict(env_kwargs) if cpg_init == "in_phase" else {**env_kwargs, "cpg_init": cpg_init}
    if drive is not None:
        kwargs["values"] = (("drive", drive),)
    if placed_at is not None:
        kwargs["placed_at"] = placed_at
    run, report = pneumatic_run(
        30.0 + (placed_at or 0.0), seed=seed, feedback=True, belt_speed=0.75, coupling=coupling, design=design, **kwargs
    )
    lowest = float(np.min(swing_height(run)))  # NaN (not clear) where a leg has no CPG rhythm to time
    speed = float(np.mean(run.x_velocity[-int(10.0 / run.step_dt) :]))
    return PaceRun(bool(is_pace(report) and not run.fallen), report.label, float(report.period), lowest, speed)


#: The runs of the roll-stiffness comparison, (seed, CPG start): seeds 0-7, each from the in-phase and a perturbed
#: CPG start.
STRINGS_RUNS = tuple((seed, start) for seed in range(8) for start in ("in_phase", "perturbed"))


class PaceCounts(NamedTuple):
    """Of :data:`STRINGS_RUNS`' pace runs (:func:`pace_counts`), how many pace, and how."""

    #: By the issue's criterion, without a fall.
    paced: int
    #: With every stride holding the pattern.
    steady: int
    #: By the criterion, on four stepping legs (:attr:`PaceRun.stepping`).
    stepping: int
    runs: int


def pace_counts(design: PneumaticDesign, coupling: str, placed_at: float | None = None) -> PaceCounts:
    """How many of the pace runs over :data:`STRINGS_RUNS` pace, hold it stride by stride, and step on every foot.

    Each run is :func:`steady_pace_run` of ``design``, ``coupling`` and ``placed_at``.
    """
    runs = [steady_pace_run(design, coupling, seed, start, placed_at=placed_at) for seed, start in STRINGS_RUNS]
    return PaceCounts(
        sum(r.paced for r in runs), sum(r.label == "pace" for r in runs), sum(r.stepping for r in runs), len(runs)
    )


def leg_load_correlation(**kwargs: Any) -> list[float]:
    """Per leg, the correlation of the leg-load estimate with the foot force (the load-sensor run).

    The run: preset, feedback on the 0.75 m/s belt, 20 s (``kwargs`` for the env); the estimate is the two-joint
    muscle's tension (section 2.1), correlated over the last 10 s.
    """
    run = preset_run(ENV_ID, 20.0, record=("leg_load", "foot_force"), feedback=True, belt_speed=0.75, **kwargs)
    last = int(10.0 / run.step_dt)
    load, force = run.infos["leg_load"][-last:], run.infos["foot_force"][-last:]
    return [float(np.corrcoef(load[:, leg], force[:, leg])[0, 1]) for leg in range(4)]


def cpg_cycle_s(run: Rollout) -> float:
    """Mean cycle of the LF RG-F output over the second half of the run (upward crossings of 0.1), s."""
    rg_f = run.cpg[len(run.cpg) // 2 :, 0, 0]
    up = np.flatnonzero((rg_f[:-1] < 0.1) & (rg_f[1:] >= 0.1))
    return float(np.mean(np.diff(up))) * run.step_dt if len(up) > 2 else float("nan")


def roll_period_s(run: Rollout, seconds: float = 10.0) -> float:
    """Period of the strongest oscillation of the body roll over the last ``seconds`` (FFT peak, DC excluded), s."""
    roll = run.infos["roll"][-int(seconds / run.step_dt) :]
    spectrum = np.abs(np.fft.rfft(roll - roll.mean()))
    freq = np.fft.rfftfreq(len(roll), run.step_dt)
    return float(1.0 / freq[1 + np.argmax(spectrum[1:])])


def body_roll_sd_deg(run: Rollout, seconds: float = 10.0) -> float:
    """Standard deviation of the body roll over the last ``seconds``, deg."""
    return float(np.degrees(np.std(run.infos["roll"][-int(seconds / run.step_dt) :])))


def neural_gait(run: Rollout) -> GaitReport:
    """The CPGs' own 'gait': each leg's extensor phase (f(RG-E) > f(RG-F)) as its stance, over the last 10 s."""
    return gait_report(extensor_phase(run.cpg), run.step_dt, window_s=GAIT_WINDOW_S)


def _contacts_per_step(run: Rollout) -> np.ndarray:
    """(steps, legs, samples per step) the foot switches grouped by the env step they belong to."""
    per_step = int(round(run.step_dt / run.sample_dt))
    return run.contacts[: len(run.cpg) * per_step].reshape(len(run.cpg), per_step, -1).transpose(0, 2, 1)


def lean_onto_stance(run: Rollout, seconds: float = 10.0) -> float:
    """Correlation of the body roll with which side's feet are on the belt, over the last ``seconds``.

    Roll is right side down positive; the side count is how many more right than left feet are on the belt (per env
    step, from the foot switches). Fig. 10: the body leans onto the standing side.
    """
    steps = int(seconds / run.step_dt)
    on_belt = _contacts_per_step(run).mean(axis=2)[-steps:]
    right_minus_left = on_belt[:, RF] + on_belt[:, RH] - on_belt[:, LF] - on_belt[:, LH]
    return float(np.corrcoef(run.infos["roll"][-steps:], right_minus_left)[0, 1])


def stance_share_in_extensor_phase(run: Rollout, seconds: float = 10.0) -> np.ndarray:
    """(legs,) Of each foot's time on the belt over the last ``seconds``, the share in its CPG's extensor phase.

    Foot time from the foot switch; the extensor phase is f(RG-E) > f(RG-F) at the end of the env step the sample
    belongs to.
    """
    steps = int(seconds / run.step_dt)
    contact = _contacts_per_step(run)[-steps:]
    extensor = extensor_phase(run.cpg[-steps:])[:, :, None]
    return (contact & extensor).sum(axis=(0, 2)) / np.maximum(contact.sum(axis=(0, 2)), 1)


def touchdowns_in_extensor_cycle(run: Rollout, seconds: float = 10.0) -> np.ndarray:
    """(legs, 2) Where in its own CPG's cycle each foot lands, and how tightly: circular mean and sd, cycles.

    Over the last ``seconds``: each touchdown of the debounced foot switch, as a phase of the cycle from one RG-E
    onset (f(RG-E) rising above f(RG-F)) to the next (:func:`~bioloco_gym.analysis.oscillators.phase_locking`). The
    seed's legs touch down "after a short time delay" behind their PF_td burst at the RG-E onset (Figs. 8, 10), every
    stride alike: a small mean, a small sd. The CPG is recorded once an env step (50 ms, ~0.1 of its cycle), which
    puts a floor of ~0.03 cycles under the sd. NaN for a foot that does not land twice in whole cycles.
    """
    steps = int(seconds / run.step_dt)
    extensor = extensor_phase(run.cpg[-steps:])
    rows = int(round(steps * run.step_dt / run.sample_dt))
    fill_gap_s, min_stance_s = run.debounce
    contacts = debounce(run.contacts[-rows:], run.sample_dt, fill_gap_s=fill_gap_s, min_stance_s=min_stance_s)
    out = np.full((extensor.shape[1], 2), np.nan)
    for leg, landed in enumerate(touchdowns(contacts)):
        onsets = extensor_onsets(extensor[:, leg])
        out[leg] = phase_locking(landed * run.sample_dt, onsets * run.step_dt)
    return out


#: How high a foot must rise over the belt in its CPG's cycle (:func:`swing_height`) to count as swinging, m: the
#: shipped body's feet rise 7-78 mm (the pronk's hind feet least), the tow-free option body's fore feet 0.3-1.5 mm,
#: dragged through their swing (model card, "Towed by its strings").
SWING_CLEARANCE_M = 0.005


def swing_height(run: Rollout, seconds: float = 10.0) -> np.ndarray:
    """(legs,) How high each foot lifts: its highest point over the belt in each of its CPG's cycles, median, m.

    Over the last ``seconds``, in each cycle from one RG-E onset to the next, the highest that the foot's lowest point
    (``info["foot_height"]``, once an env step) rises. A leg that swings lifts its foot clear of the belt every cycle
    (the seed's lift-off and swing phases, Fig. 4); one whose foot only skims the belt (a few mm) drags it through its
    swing, and its foot switch then reads the dragged foot's skips as footfalls. NaN for a leg without two onsets.
    """
    steps = int(seconds / run.step_dt)
    height, extensor = run.infos["foot_height"][-steps:], extensor_phase(run.cpg[-steps:])
    out = np.full(height.shape[1], np.nan)
    for leg in range(height.shape[1]):
        onsets = extensor_onsets(extensor[:, leg])
        if len(onsets) >= 2:
            out[leg] = np.median([height[a:b, leg].max() for a, b in zip(onsets[:-1], onsets[1:], strict=True)])
    return out


def tow_share(run: Rollout, seconds: float = 10.0) -> float:
    """The strings' mean fore-aft pull on the torso over the last ``seconds``, a share of the weight (+: forward).

    Sections 2.1 and 3.2: the treadmill's speed was "manually controlled according to the robot's speed", and the
    strings only "help the robot go almost straight". A robot that keeps up with its belt on its own legs is pulled
    about nil along it; one that cannot is towed by its strings.
    """
    steps = int(seconds / run.step_dt)
    return float(np.mean(run.infos["suspension_pull"][-steps:, 0]) / run.weight)


def lift_above_hanging_and_feet_share(
    run: Rollout, design: PneumaticDesign | None = None, seconds: float = 10.0
) -> tuple[float, float]:
    """How far the legs lift the torso above its hanging height (m), and the share of the weight on the feet.

    Over the last ``seconds``: the mean torso height above the height at which the strings alone would hold it (the
    run's ``design``, default the shipped one), and the mean share of the weight on the feet (foot switches' force).
    Section 2.1: the torso runs ~50 mm above its hanging height, the legs carry the body.
    """
    steps = int(seconds / run.step_dt)
    lift = float(np.mean(run.infos["torso_height"][-steps:])) - (design or PneumaticDesign()).hanging_height
    return lift, float(np.mean(run.infos["foot_force"][-steps:].sum(axis=1)) / run.weight)
