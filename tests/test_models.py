"""Every robot folder is complete and every scene compiles and runs without MuJoCo warnings."""

import mujoco
import numpy as np
import pytest

from bioloco_gym.assets import asset_path
from bioloco_gym.envs.base import load_scene
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS, robot_xml


def test_checked_in_lilibot_xml_is_the_generator_output():
    assert asset_path("lilibot", "lilibot.xml").read_text() == robot_xml("all_elbow")


@pytest.mark.parametrize(
    "filename", ["README.md", "CHANGELOG.md", "lilibot.xml", "scene_flat.xml", "scene_tilt_plane.xml"]
)
def test_lilibot_folder_complete(filename):
    assert asset_path("lilibot", filename).stat().st_size > 0


@pytest.mark.parametrize("scene", ["flat", "tilt_plane"])
@pytest.mark.parametrize("leg_config", sorted(LEG_CONFIGS))
def test_scene_runs_a_second_without_warnings(scene, leg_config):
    model = load_scene("lilibot", scene, robot_xml(leg_config))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    lo, hi = model.actuator_ctrlrange.T
    for _ in range(int(1.0 / model.opt.timestep)):
        data.ctrl[:] = rng.uniform(lo, hi) * 0.3
        mujoco.mj_step(model, data)
    assert sum(w.number for w in data.warning) == 0


def test_lilibot_mass_and_size_match_paper():
    model = load_scene("lilibot", "flat", robot_xml("all_elbow"))
    trunk = model.body("trunk").id
    assert model.body_subtreemass[trunk] == pytest.approx(2.5, abs=1e-6)  # Table 1: 2.5 kg
    payload = load_scene("lilibot", "flat", robot_xml("all_elbow", payload_kg=1.25))
    assert payload.body_subtreemass[trunk] == pytest.approx(3.75, abs=1e-6)


@pytest.mark.parametrize("leg_config", sorted(LEG_CONFIGS))
def test_knee_directions_follow_orientation(leg_config):
    model = load_scene("lilibot", "flat", robot_xml(leg_config))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    front, hind = LEG_CONFIGS[leg_config]
    for leg in ("LF", "RF", "LH", "RH"):
        knee_x = data.xpos[model.body(f"{leg}_tibia").id, 0] - data.xpos[model.body(f"{leg}_femur").id, 0]
        expected = front if leg.endswith("F") else hind
        assert (knee_x < 0) == (expected == "back")
