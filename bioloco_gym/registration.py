"""The registered env ids (ARCHITECTURE.md section 2); imported by ``bioloco_gym/__init__.py``."""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

#: Controller envs (action = named controller parameters), by id.
CONTROLLER_ENVS: dict[str, str] = {
    "BioLoco/Lilibot-v0": "bioloco_gym.controllers.lilibot:make_lilibot",
    "BioLoco/DACBOT-v0": "bioloco_gym.controllers.dacbot:make_dacbot",
    "BioLoco/PneumaticQuadruped-v0": "bioloco_gym.controllers.pneumatic:make_pneumatic",
    "BioLoco/MLCPGQuadruped-v0": "bioloco_gym.controllers.mlcpg:make_mlcpg",
    "BioLoco/UBot-v0": "bioloco_gym.controllers.ubot:make_ubot",
}
#: Body envs (action = normalised actuator commands), by id.
BODY_ENVS: dict[str, str] = {
    "BioLoco/LilibotBody-v0": "bioloco_gym.envs.lilibot_body:make_lilibot_body",
    "BioLoco/DACBOTBody-v0": "bioloco_gym.envs.dacbot_body:make_dacbot_body",
    "BioLoco/PneumaticQuadrupedBody-v0": "bioloco_gym.envs.pneumatic_body:make_pneumatic_body",
    "BioLoco/MLCPGQuadrupedBody-v0": "bioloco_gym.envs.mlcpg_body:make_mlcpg_body",
    "BioLoco/UBotBody-v0": "bioloco_gym.envs.ubot_body:make_ubot_body",
}
#: Steps per episode of each id (Lilibot: 1000 x 50 ms = 50 s).
MAX_EPISODE_STEPS: dict[str, int] = {
    "BioLoco/Lilibot-v0": 1000,
    "BioLoco/LilibotBody-v0": 1000,
    "BioLoco/DACBOTBody-v0": 1200,  # 60 s at 20 Hz
    "BioLoco/PneumaticQuadruped-v0": 600,  # 30 s of 50 ms valve windows
    "BioLoco/PneumaticQuadrupedBody-v0": 600,
    "BioLoco/MLCPGQuadruped-v0": 1800,  # 90 s of 50 ms steps: over the hill takes 65-80 s (model card)
    "BioLoco/MLCPGQuadrupedBody-v0": 1800,
    "BioLoco/UBot-v0": 2400,  # 120 s of 50 ms steps: one feature takes 15-35 s, the whole course ~50 s (model card)
    "BioLoco/UBotBody-v0": 2400,
    "BioLoco/DACBOT-v0": 3000,  # 150 s: the paper's runs learn for ~40 s and fail the sensors at ~110 s
}


def register_all() -> None:
    """Register every id once (importing the package twice must not warn)."""
    for env_id, entry_point in {**CONTROLLER_ENVS, **BODY_ENVS}.items():
        if env_id not in registry:
            register(id=env_id, entry_point=entry_point, max_episode_steps=MAX_EPISODE_STEPS[env_id])
