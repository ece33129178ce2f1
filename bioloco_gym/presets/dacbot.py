"""Hand-tuned parameters of DACBOT's adaptive parallel reflex- and decoupled-CPG controller (seed 002)."""

from bioloco_gym.presets.base import Preset, register_preset

DACBOT_RAS2020 = register_preset(
    Preset(
        name="dacbot_ras2020",
        env_id="BioLoco/DACBOT-v0",
        values={
            "motor_gain": 2.2,
            "aea_threshold": 95.0,
            "learning_rate": 1.0,
            "cpg_amplitude": 2.2,
        },
        sources={
            "motor_gain": "seed 002 section 2.2.2, eq. 3: G = 2.2 (the lab's DACBOT gait profile gain_hip 2.2)",
            "aea_threshold": "controllers.md 3.3: DACBOT Theta_A = theta_max of the hip in the lab's gait profile "
            "(75, 95, 115, 175): 95 deg",
            "learning_rate": "seed 002 section 2.2.3: mu = 1.0 in eq. 9",
            "cpg_amplitude": "fill-in: the CPG stages drive the motors with the reflex's own full voltage G "
            "(the lab's code uses the running maximum of the reflex hip command, controllers.md 3.4)",
        },
    )
)
