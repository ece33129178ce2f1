"""Every robot folder is complete and every scene compiles and runs without MuJoCo warnings."""

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from bioloco_gym.assets import asset_path
from bioloco_gym.envs.base import load_scene
from bioloco_gym.envs.dacbot_model import BipedTorso, VoltageMotor
from bioloco_gym.envs.lilibot_model import LEG_CONFIGS, LilibotDesign, ServoModel, TrunkGeometry, robot_xml
from bioloco_gym.envs.pneumatic_model import HIND_LEG, PneumaticTorso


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


def test_payload_sits_where_the_trunk_geometry_puts_it():
    def payload_x(design: LilibotDesign) -> float:
        model = load_scene("lilibot", "flat", robot_xml("all_elbow", payload_kg=1.25, design=design))
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        return float(data.xpos[model.body("payload").id, 0] - data.xpos[model.body("trunk").id, 0])

    base = LilibotDesign()
    assert payload_x(base) == pytest.approx(0.0, abs=1e-9)
    assert payload_x(replace(base, trunk=replace(base.trunk, payload_x=-0.03))) == pytest.approx(-0.03, abs=1e-9)
    with pytest.raises(ValueError, match="payload_x"):
        TrunkGeometry(payload_x=0.1)  # the 12 cm box would overhang the 30 cm trunk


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


def _generated_files():
    """The generator script's table: checked-in robot file -> function that writes it."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "scripts" / "generate_robot_xml.py"
    spec = importlib.util.spec_from_file_location("generate_robot_xml", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.GENERATED


@pytest.mark.parametrize("name", sorted(_generated_files()))
def test_every_checked_in_robot_file_is_the_generator_output_and_has_a_card(name):
    robot, filename = name.split("/")
    assert asset_path(robot, filename).read_text() == _generated_files()[name]()
    for doc in ("README.md", "CHANGELOG.md"):
        assert asset_path(robot, doc).stat().st_size > 0


@pytest.mark.parametrize("suspended", [False, True])
def test_pneumatic_quadruped_matches_the_paper_and_runs_without_warnings(suspended):
    from bioloco_gym.envs.pneumatic_model import robot_xml as pneumatic_xml

    model = load_scene("pneumatic_quadruped", "treadmill", pneumatic_xml(suspended=suspended))
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    assert model.body_subtreemass[torso] == pytest.approx(7.4, abs=0.1)  # paper: 7.4 kg
    size = model.geom_size[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "torso")]
    assert 2 * size[0] == pytest.approx(0.52) and 2 * size[1] == pytest.approx(0.28)  # 520 x 280 mm
    assert model.nu == 24 + 1 and model.njnt == 1 + 12 + 1  # 24 muscles + belt; free, 12 pitch joints, belt
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=1000)
    assert np.isfinite(data.qpos).all()
    assert sum(data.warning[w].number for w in range(len(data.warning))) == 0


@pytest.mark.parametrize(
    "build",
    [
        lambda: ServoModel(torque_limit=0.0),
        lambda: TrunkGeometry(mass=-1.0),
        lambda: VoltageMotor(no_load_speed=0.0),
        lambda: BipedTorso(support_x_damping=-0.1),
        lambda: PneumaticTorso(string_stiffness=0.0),
        lambda: replace(HIND_LEG, joint_range=2.0),
        lambda: replace(HIND_LEG, biarticular_middle_ratio=-0.5),
        lambda: replace(HIND_LEG, straight_stop=-0.1),
    ],
)
def test_design_parts_refuse_unphysical_values(build):
    # A design is user input (the envs' design keyword): a bad value fails at construction, with a message.
    with pytest.raises(ValueError):
        build()


def test_the_biarticular_middle_ratio_scales_only_the_two_joint_muscles_middle_arm():
    from bioloco_gym.envs.pneumatic_model import muscle_table

    equal, reduced = muscle_table(HIND_LEG), muscle_table(replace(HIND_LEG, biarticular_middle_ratio=0.25))
    for (name, arms), (_, arms_reduced) in zip(equal, reduced, strict=True):
        for joint, arm in arms.items():
            scale = 0.25 if name.startswith("biarticular") and joint == 1 else 1.0
            assert arms_reduced[joint] == pytest.approx(scale * arm), (name, joint)


def test_no_pneumatic_leg_joint_extends_past_straight():
    # A knee or elbow cannot bend backwards: the shipped legs' middle and distal joints stop extending where the
    # joint would be straight (the fore elbow stands bent by 35 deg, less than the +-45 deg range, so its stop is
    # the tighter one); without the straight stop the range alone would let the elbow extend past straight.
    from bioloco_gym.envs.pneumatic_model import FORE_LEG
    from bioloco_gym.envs.pneumatic_model import robot_xml as pneumatic_xml

    model = load_scene("pneumatic_quadruped", "treadmill", pneumatic_xml())
    for leg, name in ((FORE_LEG, "LF"), (HIND_LEG, "LH")):
        for joint, bend in zip(leg.joints[1:], leg.bends(), strict=True):
            upper = model.jnt_range[model.joint(f"{name}_{joint}").id, 1]
            assert upper <= bend + 1e-4, (name, joint, upper, bend)
    assert model.jnt_range[model.joint("LF_elbow").id, 1] == pytest.approx(np.radians(35.0), abs=1e-4)
    unstopped = load_scene(
        "pneumatic_quadruped", "treadmill", pneumatic_xml(fore=replace(FORE_LEG, straight_stop=None))
    )
    assert unstopped.jnt_range[unstopped.joint("LF_elbow").id, 1] > np.radians(35.0)


def test_a_design_changes_both_legs_alike():
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign

    base = PneumaticDesign()
    changed = base.with_legs(damping=0.3, moment_arm=0.02)
    assert changed.fore == replace(base.fore, damping=0.3, moment_arm=0.02)
    assert changed.hind == replace(base.hind, damping=0.3, moment_arm=0.02)
    assert (changed.torso, changed.muscle) == (base.torso, base.muscle)


@pytest.mark.parametrize("sag", [0.05, 0.075, 0.1])
def test_on_its_strings_alone_the_pneumatic_torso_hangs_at_the_designs_hanging_height(sag):
    # The strings' slack is set so that, with no foot on the belt, they hold the torso string_sag below standing
    # (the paper: ~50 mm below the running height). Contacts off, released there: the torso stays about it (released
    # from standing it would heave by more than the strings' static stretch, and they would go slack at the top).
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign
    from bioloco_gym.envs.pneumatic_model import robot_xml as pneumatic_xml

    design = PneumaticDesign(torso=PneumaticTorso(string_sag=sag))
    model = load_scene("pneumatic_quadruped", "treadmill", pneumatic_xml(torso=design.torso))
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    data = mujoco.MjData(model)
    data.qpos[2] = design.hanging_height  # the torso's free joint
    torso = data.body("torso")
    heights = []
    for _ in range(4000):
        mujoco.mj_step(model, data)
        heights.append(torso.xpos[2])
    assert np.mean(heights) == pytest.approx(design.hanging_height, abs=0.002)
