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


#: The sections the project's standard asks of every model card, as headings.
MODEL_CARD_SECTIONS = ("Provenance", "Modelling choices", "Masses and dimensions", "MuJoCo settings")


@pytest.mark.parametrize("robot", sorted({name.split("/")[0] for name in _generated_files()}))
def test_every_model_card_has_the_standard_sections(robot):
    headings = [line for line in asset_path(robot, "README.md").read_text().splitlines() if line.startswith("## ")]
    missing = [s for s in MODEL_CARD_SECTIONS if not any(h.startswith(f"## {s}") for h in headings)]
    assert not missing, (robot, missing)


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


def hanging_pneumatic_robot(torso: PneumaticTorso) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """The pneumatic robot on its strings alone (contacts off), its torso at the design's hanging height."""
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign
    from bioloco_gym.envs.pneumatic_model import robot_xml as pneumatic_xml

    design = PneumaticDesign(torso=torso)
    model = load_scene("pneumatic_quadruped", "treadmill", pneumatic_xml(torso=torso))
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    data = mujoco.MjData(model)
    data.qpos[2] = design.hanging_height  # the torso's free joint
    return model, data


def standing_on_open_valves(design, steps: int):
    """The pneumatic body env on a belt at rest with every valve open for ``steps`` env steps, and their infos."""
    from bioloco_gym.envs.pneumatic_body import PneumaticQuadrupedBodyEnv

    env = PneumaticQuadrupedBodyEnv(belt_speed=0.0, design=design)
    env.reset(seed=0)
    open_valves = np.ones(env.nu, dtype=np.float32)
    return env, [env.step(open_valves)[4] for _ in range(steps)]


@pytest.mark.parametrize("ends", ["centre", "corners"])
@pytest.mark.parametrize("sag", [0.05, 0.075, 0.1])
def test_on_its_strings_alone_the_pneumatic_torso_hangs_at_the_designs_hanging_height(sag, ends):
    # The strings' slack is set so that, with no foot on the belt, they hold the torso string_sag below standing
    # (the paper: ~50 mm below the running height). Contacts off, released there: the torso stays about it (released
    # from standing it would heave by more than the strings' static stretch, and they would go slack at the top).
    # Split over the corners, the same stiffness carries the same weight.
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign

    torso_design = PneumaticTorso(string_sag=sag, string_ends=ends)
    model, data = hanging_pneumatic_robot(torso_design)
    assert sum(model.tendon(i).name.startswith("string_") for i in range(model.ntendon)) == (
        2 if ends == "centre" else 4
    )
    torso = data.body("torso")
    heights = []
    for _ in range(4000):
        mujoco.mj_step(model, data)
        heights.append(torso.xpos[2])
    assert np.mean(heights) == pytest.approx(PneumaticDesign(torso=torso_design).hanging_height, abs=0.002)


def test_hung_on_its_harness_the_pneumatic_robot_is_carried_by_the_suspension_pull():
    # The body env's suspension_pull (info) sums each string's tension along itself: with the feet in the air it must
    # carry the weight, and pull neither way along the belt. Valves half open, the legs still swinging a little.
    import gymnasium as gym

    env = gym.make("BioLoco/PneumaticQuadrupedBody-v0", suspended=True, belt_speed=0.0)
    env.reset(seed=0)
    pulls = [env.step(np.zeros(env.action_space.shape))[4]["suspension_pull"] for _ in range(200)]
    mean, weight = np.mean(pulls[100:], axis=0), env.unwrapped.design.weight
    assert mean[2] == pytest.approx(weight, rel=0.01) and abs(mean[0]) < 0.005 * weight, (mean, weight)


def test_the_pneumatic_body_reports_each_foots_height_over_the_belt():
    # info["foot_height"]: each foot's lowest point over the belt's top (z = 0). Standing, the feet rest on it (the soft
    # contact lets them sink a few mm); on the harness (suspended) they hang clear, ~7 cm up; a sole's lowest
    # point is its lower end cap, so on a rolled torso it reads below the sole's centre by its half-length's drop.
    import gymnasium as gym

    from bioloco_gym.envs.pneumatic_model import LOADED_STANCE_DESIGN

    def heights(**kwargs) -> np.ndarray:
        env = gym.make("BioLoco/PneumaticQuadrupedBody-v0", belt_speed=0.0, **kwargs)
        env.reset(seed=0)
        return np.array([env.step(np.zeros(env.action_space.shape))[4]["foot_height"] for _ in range(20)])[-1]

    standing, hung = heights(), heights(suspended=True)
    assert np.all(np.abs(standing) < 0.005) and np.all(hung > 0.05), (standing, hung)
    env = gym.make("BioLoco/PneumaticQuadrupedBody-v0", design=LOADED_STANCE_DESIGN, suspended=True)
    env.reset(seed=0)
    body = env.unwrapped
    mujoco.mju_axisAngle2Quat(body.data.qpos[3:7], np.array([1.0, 0.0, 0.0]), np.radians(10.0))
    mujoco.mj_kinematics(body.model, body.data)
    half = LOADED_STANCE_DESIGN.fore.foot_width / 2
    # The rolled sole tilts with the torso (pitch joints only): its lowest point is half sin(10 deg) below its centre.
    lowest = body.data.geom_xpos[body._feet, 2] - body._foot_radius - half * np.sin(np.radians(10.0))
    np.testing.assert_allclose(body.foot_height(), lowest, atol=1e-6)


def test_on_a_trolley_the_strings_hold_the_robot_up_and_not_along():
    # PneumaticTorso.anchors_follow: the anchors ride a trolley over the torso, as if the belt ran at the robot's own
    # speed. Fixed anchors tow the pacing robot forward with ~11 % of its weight (model card, "Towed by its strings");
    # on the trolley the fore-aft pull is nil and the strings still carry weight.
    from bioloco_gym.claims.pneumatic import pneumatic_run, tow_share
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign

    base = PneumaticDesign()
    trolley = replace(base, torso=replace(base.torso, anchors_follow=True))
    towed, _ = pneumatic_run(seconds=20.0, feedback=True, belt_speed=0.75)
    carried, _ = pneumatic_run(seconds=20.0, feedback=True, belt_speed=0.75, design=trolley)
    assert tow_share(towed) > 0.05 and abs(tow_share(carried)) < 0.005, (tow_share(towed), tow_share(carried))
    assert np.mean(carried.infos["suspension_pull"][-200:, 2]) > 0.3 * carried.weight


def test_corner_strings_hold_the_hanging_torso_against_roll():
    # Rolled by 10 deg on its strings alone and let go, the torso hung at the centre of its ends swings back only
    # under the pendulum of the strings' attachment above its centre of mass; on corner strings the tension difference
    # between the sides adds a roll stiffness of ~2 k (w/2)^2 (~25 N m/rad at 700 N/m), so it swings back through
    # level about twice as soon (a quarter of a period; the stiffness ~4 x).
    # Halfway out (string_spread 0.5) the stiffness is a quarter of the corners', so the swing back takes longer.
    def seconds_to_level(ends: str, spread: float = 1.0) -> float:
        model, data = hanging_pneumatic_robot(PneumaticTorso(string_ends=ends, string_spread=spread))
        mujoco.mju_axisAngle2Quat(data.qpos[3:7], np.array([1.0, 0.0, 0.0]), np.radians(10.0))
        while data.qpos[4] > 0.0 and data.time < 2.0:  # the quaternion's x: the sign of the roll
            mujoco.mj_step(model, data)
        return float(data.time)

    centre, corners, halfway = seconds_to_level("centre"), seconds_to_level("corners"), seconds_to_level("corners", 0.5)
    assert corners < 0.7 * centre < 1.0, (centre, corners)
    assert corners < halfway < centre, (centre, halfway, corners)
    with pytest.raises(ValueError, match="string_spread"):
        PneumaticTorso(string_ends="corners", string_spread=1.5)


def test_the_pneumatic_roll_damper_resists_the_torso_roll_rate_and_nothing_else():
    # PneumaticTorso.roll_damping: a passive torque -c x (roll rate about the torso's long axis), after the 24 muscles
    # so that the body env's actuators stay the muscles; absent (and the XML unchanged) at 0.
    import gymnasium as gym

    from bioloco_gym.envs.pneumatic_model import PneumaticDesign

    env = gym.make("BioLoco/PneumaticQuadrupedBody-v0", design=PneumaticDesign(torso=PneumaticTorso(roll_damping=3.0)))
    body = env.unwrapped
    body.reset(seed=0)
    assert body.nu == 24 and body.model.actuator(24).name == "roll_damper"
    body.data.qvel[3:6] = (0.5, 0.0, 0.0)  # the free joint's rotation, in the torso's frame: roll
    mujoco.mj_forward(body.model, body.data)
    np.testing.assert_allclose(body.data.qfrc_actuator[3:6], (-1.5, 0.0, 0.0))
    body.data.qvel[3:6] = (0.0, 0.5, 0.5)  # pitch and yaw rates: no torque
    mujoco.mj_forward(body.model, body.data)
    np.testing.assert_allclose(body.data.qfrc_actuator[3:6], 0.0, atol=1e-12)
    plain = gym.make("BioLoco/PneumaticQuadrupedBody-v0").unwrapped
    assert plain.model.nu == 25  # 24 muscles and the belt
    with pytest.raises(ValueError, match="roll_damping"):
        PneumaticTorso(roll_damping=-1.0)


def test_a_pneumatic_foot_with_a_sole_holds_the_standing_torso_against_roll():
    # Legs with pitch joints only roll with the torso, so a foot's shape is all that resists a roll at the ground
    # besides the spread of the legs. Belt at rest, every valve open, then 3 N m of roll on the torso for 1 s: on the
    # shipped 20 mm spheres the torso rolls ~10 deg, on feet 120 mm long sideways (a capsule) under half a degree.
    # The foot switch's site encloses either foot, so it reads the same weight.
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign

    def roll_under_torque(foot_width: float) -> tuple[float, float]:
        env, infos = standing_on_open_valves(PneumaticDesign().with_legs(foot_width=foot_width), steps=40)
        share = float(infos[-1]["foot_force"].sum()) / env.weight
        env.data.body("torso").xfrc_applied[3] = 3.0
        roll = max(abs(env.step(np.ones(env.nu, dtype=np.float32))[4]["roll"]) for _ in range(20))
        env.close()
        return float(np.degrees(roll)), share

    (sphere_roll, sphere_share), (sole_roll, sole_share) = roll_under_torque(0.0), roll_under_torque(0.12)
    assert sole_roll < 0.2 * sphere_roll, (sphere_roll, sole_roll)
    assert sole_share == pytest.approx(sphere_share, abs=0.05)
    with pytest.raises(ValueError, match="foot_width"):
        replace(HIND_LEG, foot_width=-0.01)


def test_a_damped_pneumatic_foot_contact_gets_its_solref_and_softens_the_landing():
    # PneumaticLeg.foot_contact: the foot-belt contact takes exactly the given solref (the foot has contact priority,
    # so MuJoCo does not average it with the belt's), and a larger damping ratio lowers the landing's peak force.
    import mujoco

    from bioloco_gym.envs.pneumatic_body import PneumaticQuadrupedBodyEnv
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign, robot_xml

    assert "priority" not in robot_xml()  # the default foot: MuJoCo's own contact, the XML as before

    def landing(contact):
        env = PneumaticQuadrupedBodyEnv(belt_speed=0.0, design=PneumaticDesign().with_legs(foot_contact=contact))
        env.reset(seed=0)
        env.data.qpos[2] += 0.03  # dropped from 3 cm
        mujoco.mj_forward(env.model, env.data)
        half_open = np.full(env.nu, 0.5, dtype=np.float32)
        peak = max(float(env.step(half_open)[4]["foot_force"].max()) for _ in range(10))
        solrefs = {tuple(np.round(c.solref, 6)) for c in env.data.contact[: env.data.ncon]}
        env.close()
        return peak, solrefs

    hard_peak, hard_solrefs = landing(None)
    damped_peak, damped_solrefs = landing((0.02, 2.0))
    assert hard_solrefs == {(0.02, 1.0)} and damped_solrefs == {(0.02, 2.0)}
    assert damped_peak < 0.95 * hard_peak, (hard_peak, damped_peak)
    with pytest.raises(ValueError, match="foot_contact"):
        replace(HIND_LEG, foot_contact=(0.02, 0.0))


def test_damped_dacbot_soles_get_their_solref():
    # BipedLeg.foot_contact (the soles of the model card's "Belt speed and the body"): the feet's contacts with the
    # belt take exactly the given solref through the shared MJCF helper; the default feet keep MuJoCo's own.
    from bioloco_gym.envs.dacbot_body import DACBOTBodyEnv
    from bioloco_gym.envs.dacbot_model import BipedLeg, DacbotDesign
    from bioloco_gym.envs.dacbot_model import robot_xml as dacbot_xml

    assert "priority" not in dacbot_xml()

    def solrefs(sole):
        env = DACBOTBodyEnv(belt_speed=0.0, design=DacbotDesign(leg=BipedLeg(foot_contact=sole)))
        env.reset(seed=0)
        for _ in range(4):
            env.step(np.zeros(env.action_space.shape, dtype=np.float32))
        found = {tuple(np.round(c.solref, 6)) for c in env.data.contact[: env.data.ncon]}
        env.close()
        return found

    assert solrefs(None) == {(0.02, 1.0)}
    assert solrefs((0.04, 1.5)) == {(0.04, 1.5)}
    with pytest.raises(ValueError, match="foot_contact"):
        BipedLeg(foot_contact=(0.04, -1.0))


def test_bad_string_ends_raise_naming_the_choices():
    with pytest.raises(ValueError, match="centre.*corners"):
        PneumaticTorso(string_ends="sides")


def test_shorter_pneumatic_muscles_contract_more_per_radian_and_hold_the_robot_up():
    # With the moment arm fixed, a joint turn contracts a muscle by arm / relaxed length per radian: at 0.4 x the
    # standing lengths 2.5 x as much, so a pressurised antagonist pair holds its joint stiffer. Belt at rest, every
    # valve open for 5 s: the shipped legs carry two thirds of the weight, the shorter ones all of it.
    from bioloco_gym.envs.pneumatic_model import PneumaticDesign, standing_lengths

    shipped = PneumaticDesign()
    short = shipped.with_legs(muscle_lengths=(0.1, 0.12))
    assert standing_lengths(short.fore) == pytest.approx([0.1 if i < 4 else 0.12 for i in range(6)])

    def feet_share(design: PneumaticDesign) -> float:
        env, infos = standing_on_open_valves(design, steps=100)
        share = float(np.mean([info["foot_force"].sum() for info in infos[60:]])) / env.weight
        env.close()
        return share

    assert feet_share(shipped) < 0.75 < 0.95 < feet_share(short)
    with pytest.raises(ValueError, match="muscle lengths"):
        replace(HIND_LEG, muscle_lengths=(0.0, 0.3))


@pytest.mark.parametrize("scene", ["flat", "slope"])
def test_mlcpg_quadruped_matches_the_paper_and_stands_without_warnings(scene):
    # Seed 001 section 3.1: 560 x 200 x 300 mm, 7.2 kg, two active joints a leg, femur and tibia 140 mm each.
    from bioloco_gym.envs.mlcpg_model import MLCPGLeg, robot_xml

    model = load_scene("mlcpg_quadruped", scene, robot_xml())
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    assert model.body_subtreemass[torso] == pytest.approx(7.2)
    size = model.geom_size[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "torso")]
    assert 2 * size[0] == pytest.approx(0.56) and 2 * size[1] == pytest.approx(0.20)
    assert model.nu == 8 and model.njnt == 1 + 8
    leg = MLCPGLeg()
    assert (leg.femur, leg.tibia) == (0.14, 0.14)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert data.geom_xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "LF_foot"), 2] == pytest.approx(
        leg.foot_radius + 0.005, abs=1e-4
    )  # the foot straight under the hip, 5 mm above the ground
    top = data.xpos[torso, 2] + size[2]
    assert top == pytest.approx(0.30, abs=0.015)  # standing 300 mm tall
    mujoco.mj_step(model, data, nstep=1000)  # held at the standing targets, it stands
    assert data.xpos[torso, 2] > 0.2 and sum(data.warning[w].number for w in range(len(data.warning))) == 0


@pytest.mark.parametrize(("leg", "eq16_knee_sign"), [("LF", 1.0), ("LH", -1.0)])
def test_mlcpg_joint_conventions_of_the_postural_readings(leg, eq16_knee_sign):
    # The joint conventions that the readings of eq. 16 (scripts/mlcpg_reflex_readings.py) rest on: a knee's + flexes
    # its leg, fore (elbow) and hind (knee) alike, and a hip's + swings its foot forward. With equal links, eq. 16's
    # knee offsets (fore +k phi, flexing; hind -k phi, extending) and every hip at -k phi / 2 keep each foot straight
    # under its hip (the "leg length alone" reading).
    from bioloco_gym.envs.mlcpg_model import robot_xml

    model = load_scene("mlcpg_quadruped", "flat", robot_xml())
    data = mujoco.MjData(model)
    hip = model.joint(f"{leg}_hip")

    def foot_from_hip(hip_angle: float, knee_angle: float) -> np.ndarray:
        data.qpos[:] = model.qpos0
        data.qpos[hip.qposadr[0]] = hip_angle
        data.qpos[model.joint(f"{leg}_knee").qposadr[0]] = knee_angle
        mujoco.mj_kinematics(model, data)
        return (data.geom(f"{leg}_foot").xpos - data.xanchor[hip.id])[[0, 2]]

    standing = foot_from_hip(0.0, 0.0)
    assert standing[0] == pytest.approx(0.0, abs=1e-6)
    assert foot_from_hip(0.0, 0.2)[1] > standing[1] + 0.01  # flexed: the foot nearer the hip
    assert foot_from_hip(0.1, 0.0)[0] > 0.01  # the hip's +: the foot forward
    assert foot_from_hip(-0.1, 0.2 * eq16_knee_sign)[0] == pytest.approx(0.0, abs=1e-6)
    assert foot_from_hip(0.0, 0.2 * eq16_knee_sign)[0] > 0.01  # the knee alone moves the foot forward, fore and hind


def test_the_mlcpg_slope_scene_is_the_course_the_body_env_names():
    # scene_slope.xml's boxes and mlcpg_body.SLOPE_COURSE describe one hill: ramp faces at 12 degrees meeting the
    # ground and the plateau at the named x and height.
    from bioloco_gym.envs.mlcpg_body import SLOPE_COURSE
    from bioloco_gym.envs.mlcpg_model import robot_xml

    model = load_scene("mlcpg_quadruped", "slope", robot_xml())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)

    def top_at(x: float) -> float:
        # Height of the course's top surface at x, by a ray cast straight down.
        geomid = np.zeros(1, dtype=np.int32)
        distance = mujoco.mj_ray(model, data, np.array([x, 0.0, 2.0]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        return 2.0 - distance

    height = SLOPE_COURSE["height"]
    assert top_at(SLOPE_COURSE["ramp_up"] - 0.05) == pytest.approx(0.0, abs=1e-3)
    assert top_at(SLOPE_COURSE["ramp_up"] + 0.5) == pytest.approx(0.5 * np.tan(np.radians(12)), abs=2e-3)
    assert top_at(0.5 * (SLOPE_COURSE["plateau"] + SLOPE_COURSE["ramp_down"])) == pytest.approx(height, abs=2e-3)
    assert top_at(SLOPE_COURSE["flat"] + 0.05) == pytest.approx(0.0, abs=1e-3)
