"""Regenerate the checked-in robot files (envs_assets/<robot>/<robot>.xml) from their one-leg descriptions."""

from pathlib import Path

from bioloco_gym.envs import dacbot_model, lilibot_model, mlcpg_model, pneumatic_model, ubot_model

ASSETS = Path(__file__).resolve().parents[1] / "envs_assets"
GENERATED = {
    "lilibot/lilibot.xml": lambda: lilibot_model.robot_xml("all_elbow"),
    "dacbot/dacbot.xml": lambda: dacbot_model.robot_xml(),
    "pneumatic_quadruped/pneumatic_quadruped.xml": lambda: pneumatic_model.robot_xml(),
    "mlcpg_quadruped/mlcpg_quadruped.xml": lambda: mlcpg_model.robot_xml(),
    "ubot/ubot.xml": lambda: ubot_model.robot_xml(),
}

if __name__ == "__main__":
    for name, generate in GENERATED.items():
        (ASSETS / name).write_text(generate())
        print(f"wrote {ASSETS / name}")
