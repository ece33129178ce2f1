"""Hand-tuned parameters of UBot's bionic locomotion control network (seed 003).

The seed gives the walking offsets (Table I, fixed in :mod:`bioloco_gym.neural.ubot_motor`) and no other value;
every value here is a fill-in, chosen by hand in the env on flat ground and the step, hill and wall scenes (seeds
0-5; the model card's controller choices C3-C7 give what each alternative did).
"""

from bioloco_gym.presets.base import Preset, register_preset

_FILL = "fill-in (seed 003 gives no value; model card "

UBOT_TROT = register_preset(
    Preset(
        name="ubot_trot",
        env_id="BioLoco/UBot-v0",
        values={
            "hip_gain": 0.4,
            "knee_gain": 1.0,
            "tonic_input": 1.0,
            "coupling": 0.1,
            "reflex_lift": 0.5,
            "slope_hip_gain": 1.0,
            "slope_knee_gain": 2.0,
            "turn_gain": 0.5,
        },
        sources={
            "hip_gain": _FILL + "C7): a +-0.25 rad hip swing; 0.5 broke the trot",
            "knee_gain": _FILL + "C7): one walking mode, a trot in 6 of 6 seeds (0.6 gave two modes)",
            "tonic_input": _FILL + "C1/C7): the Matsuoka oscillator's unit drive; 1.3 broke the trot",
            "coupling": _FILL + "C6): the trot network locks within a few cycles; 0.5 stops the oscillation",
            "reflex_lift": _FILL + "C3): 0.5 rad of extra knee flexion in swing (0.3-0.8 tried)",
            "slope_hip_gain": _FILL + "C5): K K_h of Table I with K = 1",
            "slope_knee_gain": _FILL + "C5): K K_k of Table I with K = 1; levels the torso 6-8 degrees on 15",
            "turn_gain": _FILL + "C4): with S_turn = -1 the robot turns ~16 degrees a second, walking on",
        },
    )
)
