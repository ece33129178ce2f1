"""Presets of the pneumatic quadruped's controller (seed 000): the paper's weak network and its strong one."""

from bioloco_gym.presets.base import Preset, register_preset

_SOURCES = {
    "drive": "fill-in: the seed does not give d; 1.9 gives this model's RG cycle of 0.471 s, the paper's 0.47 s "
    "CPG cycle (section 3.1), measured with bioloco_gym.neural.two_level_cpg",
    "feedback_gain": "fill-in: the seed does not give w; chosen by the sweep on the model card (README, pneumatic "
    "quadruped)",
    "load_gain": "fill-in: the seed does not give k_f; chosen with w by the same sweep",
}

PNEUMATIC_WEAK = register_preset(
    Preset(
        name="pneumatic_fukuoka2022_weak",
        env_id="BioLoco/PneumaticQuadruped-v0",
        values={"drive": 1.9, "feedback_gain": 0.3, "alpha": -0.02, "beta": 0.02, "load_gain": 0.05},
        sources={**_SOURCES, "alpha": "seed 000 section 3: alpha = -0.02", "beta": "seed 000 section 3: beta = +0.02"},
    )
)
PNEUMATIC_STRONG = register_preset(
    Preset(
        name="pneumatic_fukuoka2022_strong",
        env_id="BioLoco/PneumaticQuadruped-v0",
        values={"drive": 1.9, "feedback_gain": 0.3, "alpha": -0.1, "beta": 0.1, "load_gain": 0.05},
        sources={
            **_SOURCES,
            "alpha": "seed 000 section 3: the first, strong network, alpha = -0.1",
            "beta": "seed 000 section 3: beta = +0.1",
        },
    )
)
