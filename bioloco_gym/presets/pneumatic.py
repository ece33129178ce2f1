"""Presets of the pneumatic quadruped's controller (seed 000): the paper's weak network and its strong one."""

from bioloco_gym.presets.base import Preset, register_preset

_SOURCES = {
    "drive": "fill-in: the seed does not give d; 1.9 gives this model's RG cycle of 0.471 s, the paper's 0.47 s "
    "CPG cycle (section 3.1), measured with bioloco_gym.neural.two_level_cpg",
    "feedback_gain": "fill-in: the seed does not give w; 0.03 paced at the feet in 4 of 4 seeds in the sweep of w "
    "0.02-2.0 on the first body, where w >= 0.07 failed as the paper's too large a gain did (model card, 'Feedback "
    "gain'); on the present body w 0.02-0.3 pace alike (4 of 4 seeds each) and none lengthens the cycle or stops the "
    "strong network's pace (python scripts/pneumatic_lever_scans.py feedback_gain), so 0.03 stays",
    "load_gain": "fill-in: the seed does not give k_f; with the muscle-tension load estimate (121-338 N) the sigmoid "
    "centred at 5 N saturates for any k_f >= 0.01 (tests/test_pneumatic_feedback.py), so at 0.05 it is the stance "
    "gate alone; a smaller k_f grades the load (0.005: 0.64-0.84) and leaves every verdict of the fill-in map as it "
    "is (pace in 4 of 4 seeds, cycle x0.97-1.04, python scripts/pneumatic_lever_scans.py load_gain), so 0.05 stays",
}

PNEUMATIC_WEAK = register_preset(
    Preset(
        name="pneumatic_fukuoka2022_weak",
        env_id="BioLoco/PneumaticQuadruped-v0",
        values={"drive": 1.9, "feedback_gain": 0.03, "alpha": -0.02, "beta": 0.02, "load_gain": 0.05},
        sources={**_SOURCES, "alpha": "seed 000 section 3: alpha = -0.02", "beta": "seed 000 section 3: beta = +0.02"},
    )
)
PNEUMATIC_STRONG = register_preset(
    Preset(
        name="pneumatic_fukuoka2022_strong",
        env_id="BioLoco/PneumaticQuadruped-v0",
        values={"drive": 1.9, "feedback_gain": 0.03, "alpha": -0.1, "beta": 0.1, "load_gain": 0.05},
        sources={
            **_SOURCES,
            "alpha": "seed 000 section 3: the first, strong network, alpha = -0.1",
            "beta": "seed 000 section 3: beta = +0.1",
        },
    )
)
