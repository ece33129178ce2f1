"""Hand-tuned parameters of Lilibot's controller (Sun et al., seed 004)."""

from bioloco_gym.presets.base import Preset, register_preset

LILIBOT_SUN_2020 = register_preset(
    Preset(
        name="lilibot_sun_2020",
        env_id="BioLoco/Lilibot-v0",
        values={
            "mi": 0.065,
            "feedback_gain": 0.25,
            "hip_amplitude": 0.15,
            "knee_amplitude": 0.15,
            "vestibular_gain": 1.0,
        },
        sources={
            "mi": "fill-in: the seed's Fig. 6 gives W12 = 0.21 (MI = 0.03) and the lab's 2021 configs MI = 0.08 "
            "(controllers.md 5.1); at this env's 40 Hz tick MI = 0.065 with the GRF feedback gives strides of "
            "1.12-1.23 s (0.81-0.89 Hz), the paper's 0.85 Hz; chosen with gamma by the sweep of the model card "
            "(Lilibot tuning: trot settled within 10 s in 29 of 32 runs, 8 seeds x 4 orientations)",
            "feedback_gain": "fill-in: the seed does not state gamma; the lab's code uses 0.004-0.03 on a "
            "different force scale; 0.25 on F/(m g) lies inside the working window of modelling-notes.md "
            "(0.1-0.3) and in the middle of the 0.24-0.26 band where the sweep settled fastest; at 0.28 the "
            "all-elbow CPGs freeze in stance",
            "hip_amplitude": "controllers.md 5.4: VRN input 0.04 gives hip +-0.115 rad, the Lilibot demo node "
            "+-0.2 rad; 0.15 rad lies between (modelling-notes.md prototype value)",
            "knee_amplitude": "controllers.md 5.4: Lilibot demo node +-0.15 rad",
            "vestibular_gain": "controllers.md 5.5: the lab's reflex weights at scale 1",
        },
    )
)
