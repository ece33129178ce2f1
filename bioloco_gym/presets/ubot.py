"""Hand-tuned parameters of UBot's bionic locomotion control network (seed 003).

The seed gives the walking offsets (Table I, fixed in :mod:`bioloco_gym.neural.ubot_motor`) and no other value;
each value here is a fill-in, chosen as the model card's "How the fill-ins were chosen" says.
"""

from bioloco_gym.presets.base import Preset, register_preset

_FILL = "fill-in (seed 003 gives no value): "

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
            "hip_gain": _FILL + "hip swing",
            "knee_gain": _FILL + "knee lift",
            "tonic_input": _FILL + "oscillator drive",
            "coupling": _FILL + "trot network strength",
            "reflex_lift": _FILL + "flexor reflex lift",
            "slope_hip_gain": _FILL + "pose neuron hip gain",
            "slope_knee_gain": _FILL + "pose neuron knee gain",
            "turn_gain": _FILL + "turn gain",
        },
    )
)
