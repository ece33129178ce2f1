"""The conditions each controller env declares for the gait-emergence benchmark, with the paper's values."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from bioloco_gym.claims.dacbot import BELT_CHANGE
from bioloco_gym.claims.pneumatic import PLACED_AT_S, TOO_LARGE_GAIN
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS


@dataclass(frozen=True)
class Condition:
    """One benchmark condition of an env.

    Attributes:
        name: Short label used in file names and tables.
        kwargs: ``gym.make`` keyword arguments.
        paper: The paper's values for this condition (keys: ``label``, ``period``, ``converged_at``,
            ``specific_resistance``, ...), with ``source``.
        min_seconds: Shortest run the condition needs (a slow gait, a rhythm to learn, a fault to inject);
            the benchmark runs ``max(seconds, min_seconds)``.
        overrides: (parameter, physical value) pairs that replace the preset's in this condition
            (``hand_tuned(env, overrides)``): a claim about a parameter the action sets, such as the feedback gain.
    """

    name: str
    kwargs: dict[str, Any]
    paper: dict[str, Any] = field(default_factory=dict)
    min_seconds: float = 0.0
    overrides: tuple[tuple[str, float], ...] = ()


#: Lilibot (seed 004): specific resistance over 1 m per orientation (section 3.1), trot within 8 s (Fig. 9).
_LILIBOT_EPSILON = {"all_elbow": 3.57, "all_knee": 3.32, "outward": 5.16, "inward": 3.82}

#: The pneumatic quadruped (seed 000): without feedback a pronk with the CPG's own 0.47 s cycle (section 3.1); with it a
#: pace with a 0.58 s cycle (section 3.2).
_PNEUMATIC_PRONK = {"label": "pronk", "cpg_label": "pronk", "period": 0.47, "source": "seed 000 section 3.1, Fig. 8"}
_PNEUMATIC_PACE = {"label": "pace", "cpg_label": "pace", "period": 0.58, "source": "seed 000 section 3.2, Fig. 10"}

CONDITIONS: dict[str, list[Condition]] = {
    "BioLoco/Lilibot-v0": [
        Condition(
            name=f"{config}/feedback_{'on' if fb else 'off'}",
            kwargs={"leg_config": config, "feedback": fb},
            paper=(
                {
                    "label": "trot",
                    "converged_at": 8.0,
                    "specific_resistance": _LILIBOT_EPSILON[config],
                    "source": "seed 004 section 3.1, Fig. 9",
                }
                if fb
                else {}
            ),
        )
        for config in LEG_CONFIGS
        for fb in (True, False)
    ]
    # With the paper's payload (section 2.2.1: "with a payload of approximately 1.25 kg, Lilibot can walk"; no gait
    # named): the issue asks for the trot in the default orientation.
    + [
        Condition(
            name=f"{config}/payload_1.25kg",
            kwargs={"leg_config": config, "payload_kg": 1.25},
            paper={"source": "seed 004 section 2.2.1 (walks with ~1.25 kg)"},
        )
        for config in LEG_CONFIGS
    ],
    # DACBOT (seed 002): 0.45 Hz stepping on the 0.21 m/s belt (section 3.1); after a sensor failure the reflex
    # alone is paralysed, the adaptive controller walks on with its CPGs (sections 3.1-3.2). Runs of 60 s with a
    # failure at 30 s.
    "BioLoco/DACBOT-v0": [
        Condition(
            name=f"{controller}/{fault}",
            kwargs={"controller": controller, **({"sensor_failure_time": 30.0} if fault == "sensor_failure" else {})},
            paper=(
                {}
                if (controller, fault) == ("reflex", "sensor_failure")
                else {"label": "alternating", "period": round(1 / 0.45, 2), "source": "seed 002 sections 3.1-3.2"}
            ),
            min_seconds=60.0,
        )
        for controller in ("reflex", "adaptive")
        for fault in ("sensors_ok", "sensor_failure")
    ]
    # DACBOT draws nothing from its seed (no sensor noise), so its seeds above repeat one run; from a slightly
    # disturbed start (``reset_noise_scale``) each seed is its own robot.
    + [
        Condition(
            name=f"{controller}/disturbed_start",
            kwargs={"controller": controller, "reset_noise_scale": 0.01},
            paper={"label": "alternating", "period": round(1 / 0.45, 2), "source": "seed 002 sections 3.1-3.2"},
            min_seconds=60.0,
        )
        for controller in ("reflex", "adaptive")
    ]
    # The paper's belt change (section 3.1.2, Fig. 9): 0.21 m/s, then 0.37 m/s from 62 s; the CPGs went from 0.45 to
    # 0.53 Hz within ~6 s. The analysis window (the last 20 s) lies on the faster belt.
    + [
        Condition(
            name=f"{prefix}adaptive/belt_change",
            kwargs={"controller": "adaptive", "belt_speed": BELT_CHANGE, **design},
            paper={"label": "alternating", "period": round(1 / 0.53, 2), "source": "seed 002 section 3.1.2, Fig. 9"},
            min_seconds=100.0,
        )
        # ... and in the searched body whose reflex cadence follows the belt (model card choice 8): the default body's
        # gap and the option's rise side by side in one report.
        for prefix, design in (("", {}), ("belt_adaptive/", {"design": "belt_adaptive"}))
    ],
    # Pneumatic quadruped (seed 000, section 3): without leg-load feedback a pronk at 1.0 m/s with the CPG's own
    # 0.47 s cycle; with it a pace at 0.75 m/s, cycle 0.58 s; suspended, the legs stay in phase; the strong
    # network (alpha -0.1, beta +0.1) did not run steadily.
    "BioLoco/PneumaticQuadruped-v0": [
        Condition(
            name="feedback_off",
            kwargs={"feedback": False, "belt_speed": 1.0},
            paper=_PNEUMATIC_PRONK,
            min_seconds=20.0,
        ),
        Condition(
            name="feedback_on",
            kwargs={"feedback": True, "belt_speed": 0.75},
            paper=_PNEUMATIC_PACE,
            min_seconds=20.0,
        ),
        # The same two from a slightly disturbed start (``reset_noise_scale``): the model is left-right symmetric
        # and, undisturbed, stays exactly so, which no real robot does (model card, "A disturbed start").
        Condition(
            name="feedback_off/disturbed_start",
            kwargs={"feedback": False, "belt_speed": 1.0, "reset_noise_scale": 0.01},
            paper=_PNEUMATIC_PRONK,
            min_seconds=20.0,
        ),
        Condition(
            name="feedback_on/disturbed_start",
            kwargs={"feedback": True, "belt_speed": 0.75, "reset_noise_scale": 0.01},
            paper=_PNEUMATIC_PACE,
            min_seconds=20.0,
        ),
        Condition(name="suspended", kwargs={"feedback": True, "suspended": True}, min_seconds=20.0),
        # Suspended from CPGs a little apart (``cpg_init="perturbed"``; from the exact start identical CPGs stay in
        # phase by symmetry): the weak network's legs swung in phase, the strong network's at a pace (section 3).
        Condition(
            name="suspended/cpgs_perturbed",
            kwargs={"feedback": True, "suspended": True, "cpg_init": "perturbed"},
            paper={"cpg_label": "pronk", "source": "seed 000 section 3.2"},
            min_seconds=20.0,
        ),
        Condition(
            name="strong_coupling/suspended_cpgs_perturbed",
            kwargs={"feedback": True, "suspended": True, "cpg_init": "perturbed", "coupling": "strong"},
            paper={"cpg_label": "pace", "source": "seed 000 section 3"},
            min_seconds=20.0,
        ),
        Condition(
            name="strong_coupling",
            kwargs={"feedback": True, "belt_speed": 0.75, "coupling": "strong"},
            min_seconds=20.0,
        ),
        # The paper's protocol (section 3.2): in the air on a harness for PLACED_AT_S, where the weak network's legs
        # swing in phase and the strong one's (from CPGs a little apart) at a pace, then set down on the belt
        # (``placed_at``).
        Condition(
            name="placed_on_belt",
            kwargs={"feedback": True, "belt_speed": 0.75, "placed_at": PLACED_AT_S},
            paper=_PNEUMATIC_PACE,
            min_seconds=25.0,
        ),
        Condition(
            name="strong_coupling/placed_on_belt",
            kwargs={
                "feedback": True,
                "belt_speed": 0.75,
                "placed_at": PLACED_AT_S,
                "coupling": "strong",
                "cpg_init": "perturbed",
            },
            min_seconds=25.0,
        ),
    ]
    # Both networks on the option bodies where they part the paper's way, the weak network holding the pace and the
    # strong one not (no fall): roll-stiff strings (model card, "The body's own roll"), and legs that run at their own
    # speed on strings that cannot tow (model card, "Towed by its strings"), with the fore feet dragged (tow_free) or
    # every foot stepping (tow_free_stepping).
    + [
        Condition(
            name=f"{design}/{name}",
            kwargs={"feedback": True, "belt_speed": 0.75, "coupling": coupling, "design": design},
            paper=paper,
            min_seconds=20.0,
        )
        for design in ("corner_strings", "tow_free", "tow_free_stepping")
        for name, coupling, paper in (("feedback_on", "weak", _PNEUMATIC_PACE), ("strong_coupling", "strong", {}))
    ]
    # Too large a feedback gain on the tow-free legs, whose feet stand in their extensor phase (section 3: the legs
    # toward which the body inclined stayed in stance too long and the robot failed; model card, "Towed by its
    # strings").
    + [
        Condition(
            name="tow_free/too_large_gain",
            kwargs={"feedback": True, "belt_speed": 0.75, "design": "tow_free"},
            min_seconds=20.0,
            overrides=(("feedback_gain", TOO_LARGE_GAIN),),
        )
    ]
    # The option body whose feet stay loaded into the end of their extensor phase, with the seed's touch-down synergy
    # (model card, "Where the load falls in the extensor phase"): there the load feedback lengthens the cycle.
    + [
        Condition(
            name=f"loaded_stance/feedback_{'on' if feedback else 'off'}",
            kwargs={
                "feedback": feedback,
                "belt_speed": 0.75 if feedback else 1.0,
                "design": "loaded_stance",
                "motor_map": "paper_touchdown",
            },
            paper=paper,
            min_seconds=20.0,
        )
        for feedback, paper in (
            (False, _PNEUMATIC_PRONK),
            (True, _PNEUMATIC_PACE),
        )
    ],
    # The ML-CPG quadruped (seed 001): a trot at 0.15 m/s on flat ground (section 4.1; 600 steps in 240 s), none without
    # the sensory inputs (the Hopfield layers have no rhythm of their own), and the 12 degree hill with and without
    # the postural reflex (section 4.2: without it the robot slips uphill; with it it walks over; the model card's gap).
    "BioLoco/MLCPGQuadruped-v0": [
        Condition(
            name="flat",
            kwargs={},
            paper={"label": "trot", "source": "seed 001 section 4.1 (0.15 m/s; legs A with C: diagonals, model card)"},
        ),
        Condition(name="feedback_off", kwargs={"feedback": False}),
        Condition(
            name="slope/reflex",
            kwargs={"terrain": "slope"},
            paper={"source": "seed 001 section 4.2: walks up, down and across the transitions"},
            min_seconds=90.0,
        ),
        Condition(
            name="slope/no_reflex",
            kwargs={"terrain": "slope", "postural_reflex": False},
            paper={"source": "seed 001 section 4.2, experiment 1: slips uphill, capsizes downhill"},
            min_seconds=90.0,
        ),
    ],
    # UBot (seed 003): the trot network on flat ground and its oscillators uncoupled; each reflex with its scene, on
    # and off, the rest of the network running (section V, Table II).
    "BioLoco/UBot-v0": [
        Condition(name="flat", kwargs={}, paper={"label": "trot", "source": "seed 003 section III.C, Fig. 8"}),
        Condition(name="uncoupled", kwargs={"network": "uncoupled"}),
        Condition(
            name="step/flexor_reflex",
            kwargs={"terrain": "step"},
            paper={"source": "seed 003 section IV.A, Table II: crossed by the flexor reflex"},
        ),
        Condition(name="step/no_flexor_reflex", kwargs={"terrain": "step", "flexor_reflex": False}),
        Condition(
            name="slope/pose_reflex",
            kwargs={"terrain": "slope"},
            paper={"source": "seed 003 section IV.B, Table II: attitude adjustment up and down"},
            min_seconds=50.0,
        ),
        Condition(name="slope/no_pose_reflex", kwargs={"terrain": "slope", "pose_reflex": False}, min_seconds=50.0),
        Condition(
            name="obstacle/avoidance",
            kwargs={"terrain": "obstacle"},
            paper={"source": "seed 003 section IV.C, Table II: turns to avoid the obstacle"},
        ),
        Condition(name="obstacle/no_avoidance", kwargs={"terrain": "obstacle", "obstacle_avoidance": False}),
        Condition(
            name="course",
            kwargs={"terrain": "course"},
            paper={"source": "seed 003 section V, Figs. 13-14: the whole course crossed autonomously"},
            min_seconds=120.0,
        ),
        Condition(name="course/feedback_off", kwargs={"terrain": "course", "feedback": False}, min_seconds=120.0),
    ],
}


def conditions_for(env_id: str) -> list[Condition]:
    """The declared conditions of an env id.

    Raises:
        ValueError: for an env without declared conditions, listing those that have some.
    """
    if env_id not in CONDITIONS:
        raise ValueError(f"no benchmark conditions for {env_id!r}; choose from {sorted(CONDITIONS)}")
    return CONDITIONS[env_id]
