"""Regenerate envs_assets/lilibot/lilibot.xml (the all-elbow robot) from the one leg description."""

from pathlib import Path

from bioloco_gym.envs.lilibot_model import robot_xml

if __name__ == "__main__":
    target = Path(__file__).resolve().parents[1] / "envs_assets" / "lilibot" / "lilibot.xml"
    target.write_text(robot_xml("all_elbow"))
    print(f"wrote {target}")
