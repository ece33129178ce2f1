"""Hand-tuned parameters of the ML-CPG quadruped's controller (Liu et al., seed 001).

The paper's Table 1 is not public, so every value but k_p is a fill-in. They were chosen together with the body's
servo gains and hip height by a random search of 400 controllers and bodies (flat ground, 30 s, foot sensor noise
1 N, two seeds; the score: a trot by the gait classifier in both); of 40 neighbours within +-20 % in every value, 24
trot and none falls (``python scripts/mlcpg_neighbourhood.py``; model card, "How the fill-ins were chosen").
"""

from bioloco_gym.presets.base import Preset, register_preset

_SEARCH = "fill-in (the seed's Table 1 is not public): the model card's random search, "

MLCPG_LIU_2018 = register_preset(
    Preset(
        name="mlcpg_liu2018",
        env_id="BioLoco/MLCPGQuadruped-v0",
        values={
            "hip_extensor_target": -0.061,
            "hip_flexor_target": 0.165,
            "knee_extensor_target": -0.335,
            "knee_flexor_target": 0.543,
            "contact_threshold": 3.84,
            "hip_threshold": 0.101,
            "partner_weight": 0.617,
            "neighbour_weight": 0.955,
            "postural_gain": 0.4,
        },
        sources={
            "hip_extensor_target": _SEARCH + "a short kick back in stance (3.5 degrees behind standing)",
            "hip_flexor_target": _SEARCH + "the swing's forward target (9.5 degrees)",
            "knee_extensor_target": _SEARCH + "the reaching knee of late swing, 19 degrees straighter than standing",
            "knee_flexor_target": _SEARCH + "lift-off and swing knee flexion, 31 degrees",
            "contact_threshold": _SEARCH + "3.84 N, about four deviations of the 1 N sensor noise above zero",
            "hip_threshold": _SEARCH + "a group lands once its mean hip angle is 5.8 degrees forward",
            "partner_weight": _SEARCH + "the A1-C1 excitation of the seed's Fig. 9 (strength not given)",
            "neighbour_weight": _SEARCH + "the A1-B1 inhibition of eq. 11 (strength not given)",
            "postural_gain": "seed 001 section 4.2.1: k_p in [0.2, 0.6] works; the middle of that range",
        },
    )
)
