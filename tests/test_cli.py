"""The bioloco CLI through subprocess, on tiny budgets; headless rendering."""

import json
import os
import subprocess
import sys
from dataclasses import replace

import gymnasium as gym
import numpy as np
import pytest
from helpers import keywords_of

import bioloco_gym

ENV = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "osmesa")}


def bioloco(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "bioloco_gym.cli", *args],
        check=True,
        capture_output=True,
        text=True,
        env=ENV,
        cwd=cwd,
    )


def test_bench_gaits_quick_writes_report_and_separates_feedback(tmp_path):
    bioloco("bench", "gaits", "--quick", "--out", str(tmp_path), "--workers", "2")
    results = json.loads((tmp_path / "results.json").read_text())
    assert (tmp_path / "report.md").read_text().count("![gait diagram]") == len(results)
    assert (tmp_path / "results.csv").read_text().count("\n") == len(results) + 1
    assert {r["env_id"] for r in results} == set(bioloco_gym.CONTROLLER_ENVS)
    for r in (r for r in results if r["env_id"] == "BioLoco/Lilibot-v0"):
        assert len(r["phase_spread"]) == len(r["relative_phase"]) == 4
        if r["condition"].endswith("payload_1.25kg"):  # walks under the load, trotting or not (README, Lilibot)
            assert r["label"] in ("trot", "walk") and not r["fallen"], r
        else:
            assert (r["label"] == "trot") == r["condition"].endswith("feedback_on"), r
    # The report shows each condition's phase pattern: a Lilibot trot reads about 0.5 for the first diagonal leg.
    report = (tmp_path / "report.md").read_text().splitlines()
    row = next(line for line in report if "all_elbow/feedback_on | 0 |" in line)
    assert abs(float(row.split("|")[5].split()[0]) - 0.5) < 0.12, row
    # The summary counts each condition's gaits over the seeds, beside the paper's.
    summary = next(line for line in report if "all_elbow/feedback_on | trot" in line)
    assert "trot 1/1 [trot] | trot 1/1 |" in summary and summary.endswith("| 0/1 |"), summary
    # ... and the criterion for the paper's gait, which the mean pattern can meet where the strides spread.
    assert all(set(r["criteria"]) == {"trot", "pace", "pronk"} for r in results if r["env_id"] != "BioLoco/DACBOT-v0")
    assert all(set(r["criteria"]) == {"alternating"} for r in results if r["env_id"] == "BioLoco/DACBOT-v0")
    unfed = next(r for r in results if r["condition"] == "all_elbow/feedback_off")
    assert not any(unfed["criteria"].values()), unfed  # legs that do not step meet no gait
    # ... and, where the controller defines a neural stance, the CPGs' own gait: suspended, the strong network paces.
    strong = next(r for r in results if r["condition"] == "strong_coupling/suspended_cpgs_perturbed")
    assert strong["label"] == "no_stepping" and strong["cpg_label"] == "pace", strong
    assert all(r["cpg_label"] is None for r in results if r["env_id"] == "BioLoco/Lilibot-v0")
    assert len(list(tmp_path.glob("*_phases.png"))) == len(results)
    assert len(list(tmp_path.glob("*_cpg.png"))) == len(results)


def test_bench_sweep_maps_the_gait_over_the_feedback_gain(tmp_path):
    # Lilibot's claim as a gait map: with gamma 0 the decoupled CPGs do not step, at the paper's 0.25 they trot; and
    # the preset's other values stay (mi 0.065: at 0.05 the same gain does not step within 15 s).
    bioloco(
        "bench", "sweep", "--env", "BioLoco/Lilibot-v0", "--param", "feedback_gain=0,0.25", "--param", "mi=0.05,0.065",
        "--seconds", "15", "--workers", "2", "--out", str(tmp_path), "--env-kwargs", '{"leg_config": "all_elbow"}',
    )  # fmt: skip
    results = json.loads((tmp_path / "sweep.json").read_text())
    gait = {(r["values"]["feedback_gain"], r["values"]["mi"]): r["label"] for r in results}
    assert gait == {(0.0, 0.05): "no_stepping", (0.0, 0.065): "no_stepping", (0.25, 0.05): "no_stepping",
                    (0.25, 0.065): "trot"}, gait  # fmt: skip
    trot = next(r for r in results if r["label"] == "trot")
    assert trot["criteria"]["trot"] and abs(trot["period"] - 1.2) < 0.1, trot
    report = (tmp_path / "sweep.md").read_text()
    assert "| 0.25 | 0.065 | trot 1/1 | trot 1/1 |" in report, report
    assert (tmp_path / "gait_map.png").stat().st_size > 5000
    assert (tmp_path / "sweep.csv").read_text().count("\n") == len(results) + 1


def test_bench_sweep_takes_a_gym_make_keyword_as_an_axis(tmp_path):
    # A belt-speed axis reaches the treadmill: the frame-held walker's speed over the belt is each belt's (within the
    # issue's 20 %), and the controller parameter beside it stays a preset override.
    from bioloco_gym.bench.sweep import bench_sweep, parse_axis

    axes = [parse_axis("belt_speed=0.21,0.37"), parse_axis("motor_gain=2.2")]
    results = bench_sweep(
        "BioLoco/DACBOT-v0", axes, tmp_path, env_kwargs={"controller": "reflex"}, seconds=40.0, workers=2,
        progress=False,
    )  # fmt: skip
    assert [r["values"] for r in results] == [
        {"belt_speed": 0.21, "motor_gain": 2.2},
        {"belt_speed": 0.37, "motor_gain": 2.2},
    ]
    for r in results:
        assert r["label"] == "alternating" and abs(r["speed"] / r["values"]["belt_speed"] - 1.0) < 0.2, r
    assert "| 0.37 | 2.2 | alternating 1/1 |" in (tmp_path / "sweep.md").read_text()


def test_sweep_axes_parse_and_bad_ones_are_clear_errors(tmp_path):
    from bioloco_gym.bench.sweep import bench_sweep, parse_axis

    assert parse_axis("drive=1.7:2.1:3") == ("drive", (1.7, 1.9, 2.1))  # 1.9 exactly, the preset's value
    assert parse_axis(" feedback_gain = 0,0.03 ") == ("feedback_gain", (0.0, 0.03))
    for bad in ("drive", "drive=", "drive=a,b", "drive=1:2", "drive=1:2:1", "drive=nan", "drive=1.9,1.9"):
        with pytest.raises(ValueError, match="drive|swept parameter"):
            parse_axis(bad)
    env_id = "BioLoco/PneumaticQuadruped-v0"
    cases = [
        ([("tonic", (1.0,))], "feedback_gain.*belt_speed"),  # neither: the message lists parameters and keywords
        ([("belt_speed", (-5.0,))], "belt_speed"),  # a keyword's value the env refuses
        ([("coupling", (1.0,))], "coupling"),  # a keyword that is not a number
        ([("drive", (9.0,))], "drive"),  # outside its range
        ([("drive", (1.9,)), ("drive", (2.0,))], "once"),
        ([("drive", (1.9,)), ("alpha", (-0.02,)), ("beta", (0.02,))], "one or two"),
    ]
    for axes, message in cases:
        with pytest.raises(ValueError, match=message):
            bench_sweep(env_id, axes, tmp_path, workers=1, progress=False)
    with pytest.raises(ValueError, match="seed"):
        bench_sweep(env_id, [("drive", (1.9,))], tmp_path, seeds=[], workers=1, progress=False)
    assert not list(tmp_path.iterdir())  # nothing ran, nothing written


def test_a_bench_conditions_overrides_replace_the_presets_values_in_its_runs(tmp_path, monkeypatch):
    # tow_free/too_large_gain runs the preset with the feedback gain x10 (Condition.overrides): its tasks carry the
    # override and their runs differ from the same body's under the preset as published.
    from bioloco_gym.bench import gaits

    tasks: list = []

    class Built(Exception):
        """Raised once the tasks are built, before anything runs."""

    def capture(batch, *args, **kwargs):
        tasks.extend(batch)
        raise Built

    monkeypatch.setattr(gaits, "run_tasks", capture)
    with pytest.raises(Built):
        gaits.bench_gaits(tmp_path, env_ids=["BioLoco/PneumaticQuadruped-v0"], seeds=[0], progress=False)
    by_name = {t.condition: t for t in tasks}
    assert by_name["tow_free/too_large_gain"].overrides == (("feedback_gain", 0.3),)
    assert by_name["tow_free/feedback_on"].overrides == ()
    overridden = replace(by_name["tow_free/too_large_gain"], seconds=3.0, plot_dir=None)
    plain = replace(overridden, overrides=())
    assert gaits.run_task(overridden)["speed"] != gaits.run_task(plain)["speed"]


def test_bench_summary_says_when_the_seeds_gave_one_run():
    from bioloco_gym.bench.gaits import _summary

    run = {"env_id": "E", "condition": "c", "label": "alternating", "cpg_label": None, "period": 2.3, "fallen": False}
    run["paper"] = {}
    same = [{**run, "seed": s} for s in (0, 1, 2)]
    differing = [*same[:2], {**run, "seed": 2, "period": 2.4}]
    assert "alternating 3/3 (every seed the same run)" in _summary(same)[2]
    assert "alternating 3/3 |" in _summary(differing)[2]
    assert "(every seed the same run)" not in _summary(same[:1])[2]  # one seed is no repeat


def test_bench_gaits_bad_backend_is_a_clear_error(tmp_path):
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "bioloco_gym.cli",
            "bench",
            "gaits",
            "--env",
            "BioLoco/Nope-v0",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        env=ENV,
    )
    assert proc.returncode == 2 and "Lilibot-v0" in proc.stderr


def test_bench_speed_tiny_writes_valid_json(tmp_path):
    out = tmp_path / "speed.json"
    bioloco(
        "bench",
        "speed",
        "--out",
        str(out),
        "--steps",
        "5",
        "--repeats",
        "1",
        "--vec",
        "1",
        "2",
        "--vec-steps",
        "2",
    )
    results = json.loads(out.read_text())
    from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS

    assert {r["env_id"] for r in results} == {*CONTROLLER_ENVS, *BODY_ENVS}
    assert all(r["ratio"] > 0 and set(r["vector"]) == {"1", "2"} for r in results)
    assert all(r["physics_us_per_env_step"] > 0 and np.isfinite(r["rest_us_per_env_step"]) for r in results)
    # Which steps ran is part of the result: the pneumatic and ML-CPG controllers' cost depends on it.
    from bioloco_gym import compiled

    assert {r["compiled_steps"].split()[0] for r in results} == {"numba" if compiled.AVAILABLE else "numpy"}


def test_render_cli_writes_one_second_video(tmp_path):
    out = tmp_path / "run.mp4"
    bioloco("render", "BioLoco/Lilibot-v0", "--policy", "hand-tuned", "--seconds", "1", "--out", str(out))
    import imageio.v2 as imageio

    reader = imageio.get_reader(out)
    assert reader.count_frames() >= 15 and reader.get_data(0).shape == (480, 640, 3)
    reader.close()


def test_rgb_array_frame_shape_and_dtype():
    env = gym.make("BioLoco/Lilibot-v0", render_mode="rgb_array")
    env.reset(seed=0)
    env.step(np.zeros(5))
    frame = env.render()
    env.close()
    assert frame.shape == (480, 640, 3) and frame.dtype == np.uint8 and frame.std() > 1


@pytest.mark.parametrize("env_id", sorted(bioloco_gym.BODY_ENVS))
def test_the_tracking_camera_sees_the_robot(env_id):
    # A scene's extent sets MuJoCo's near clipping plane: a 500 m treadmill belt once clipped the robot away.
    import mujoco

    env = gym.make(env_id)
    env.reset(seed=0)
    body = env.unwrapped
    renderer = mujoco.Renderer(body.model, 120, 160)
    renderer.enable_segmentation_rendering()
    camera = mujoco.mj_name2id(body.model, mujoco.mjtObj.mjOBJ_CAMERA, "track")
    renderer.update_scene(body.data, camera=camera)
    ids, types = renderer.render()[..., 0], renderer.render()[..., 1]
    renderer.close()
    env.close()
    robot_root = body.model.body_rootid[body.model.cam_bodyid[camera]]
    geom = types == int(mujoco.mjtObj.mjOBJ_GEOM)
    robot = np.zeros_like(geom)
    robot[geom] = body.model.body_rootid[body.model.geom_bodyid[ids[geom]]] == robot_root
    assert robot.mean() > 0.02, robot.mean()


def test_list_prints_registered_ids():
    assert "BioLoco/Lilibot-v0" in bioloco("list").stdout


def test_ray_backend_gives_the_same_results_as_the_process_pool(tmp_path):
    pytest.importorskip("ray")
    from bioloco_gym.bench.conditions import conditions_for
    from bioloco_gym.bench.gaits import bench_gaits

    kwargs = dict(env_ids=["BioLoco/Lilibot-v0"], seeds=[0], seconds=3.0, workers=2, progress=False)
    bench_gaits(tmp_path / "pool", backend="process", **kwargs)
    bench_gaits(tmp_path / "ray", backend="ray", **kwargs)
    pool = json.loads((tmp_path / "pool" / "results.json").read_text())
    ray_results = json.loads((tmp_path / "ray" / "results.json").read_text())
    assert pool == ray_results and len(pool) == len(conditions_for("BioLoco/Lilibot-v0"))


def test_render_a_shipped_agent(tmp_path):
    from bioloco_gym.bench.render import render_video

    out = render_video("BioLoco/Lilibot-v0", tmp_path / "agent.mp4", policy="ppo_lilibot", seconds=1.0)
    import imageio.v2 as imageio

    reader = imageio.get_reader(out)
    assert reader.count_frames() >= 15
    reader.close()


@pytest.mark.parametrize("policy", ["no_such_agent", "ppo_dacbot"])  # unknown; trained on other observations
def test_render_with_an_unusable_policy_is_a_clear_error_and_writes_nothing(tmp_path, policy):
    from bioloco_gym.bench.render import render_video

    with pytest.raises(ValueError, match="ppo_lilibot" if policy == "no_such_agent" else "trained on"):
        render_video("BioLoco/Lilibot-v0", tmp_path / "x.mp4", policy=policy, seconds=1.0)
    assert not (tmp_path / "x.mp4").exists()


def _options_of(parser):
    import argparse

    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from ((f"{name} {path}", a) for path, a in _options_of(sub))
        elif action.option_strings and action.dest != "help":
            yield action.option_strings[0], action


def test_every_cli_option_says_what_it_does():
    from bioloco_gym.cli import build_parser

    options = list(_options_of(build_parser()))
    assert len(options) > 30
    assert not [path for path, action in options if not action.help], "options without help"


@pytest.mark.parametrize("env_id", [*bioloco_gym.CONTROLLER_ENVS, *bioloco_gym.BODY_ENVS])
def test_env_card_lists_every_action_component_and_keyword(env_id):
    from bioloco_gym.cards import env_card
    from bioloco_gym.envs.base import body_of

    card = env_card(env_id)
    env = gym.make(env_id)
    assert str(env.observation_space) in card and str(env.action_space) in card
    if env_id in bioloco_gym.CONTROLLER_ENVS:
        preset = bioloco_gym.hand_tuned(env).preset
        assert f"preset `{preset.name}`" in card
        for name in env.get_wrapper_attr("param_names"):  # each with its preset value in its row
            row = next(line for line in card.splitlines() if line.startswith("| ") and f"`{name}`" in line)
            assert f"| {preset.values[name]:g} |" in row, row
    else:
        body = body_of(env)
        assert all(f"`{body.model.actuator(i).name}`" in card for i in range(body.nu))
    for keyword in keywords_of(env_id):  # the keywords gym.make takes, each on the card
        assert f"- `{keyword}` = " in card, keyword
    # A design is a dataclass, so its default shows as None; the card names the designs a config file can choose.
    assert "`design` by name (None: the model card's body): 'default'" in card
    env.close()


def test_env_card_of_an_unknown_id_lists_the_registered_ones():
    from bioloco_gym.cards import env_card

    with pytest.raises(ValueError, match="BioLoco/DACBOT-v0"):
        env_card("BioLoco/Dacbot-v0")


def test_info_cli_prints_the_card():
    out = bioloco("info", "BioLoco/DACBOT-v0").stdout
    assert out.startswith("# BioLoco/DACBOT-v0") and "`knee_control` = 'neurons'" in out and "Env card" in out


def test_claims_cli_offers_every_report_and_refuses_an_unknown_one():
    from bioloco_gym.claims.reports import REPORTS
    from bioloco_gym.cli import CLAIM_REPORTS

    assert tuple(REPORTS) == CLAIM_REPORTS
    proc = subprocess.run(
        [sys.executable, "-m", "bioloco_gym.cli", "claims", "lilibot", "walker"],
        capture_output=True,
        text=True,
        env=ENV,
    )
    assert proc.returncode == 2 and str(list(CLAIM_REPORTS)) in proc.stderr and not proc.stdout


@pytest.mark.parametrize(
    "robot, lines, expected",
    [
        ("lilibot", 3, "| all_elbow | trot |"),
        ("dacbot", 1, "reflex, 40-60 s: alternating"),
        ("pneumatic", 1, ": pronk;"),
        ("mlcpg", 1, "flat, seed 0: trot;"),
    ],
)
def test_each_claims_report_starts_with_the_papers_first_claim(robot, lines, expected):
    # The first measured line of each report: Lilibot's trot (all-elbow), DACBOT's reflex walk, the pneumatic pronk,
    # the ML-CPG quadruped's trot.
    from itertools import islice

    from bioloco_gym.claims.reports import REPORTS

    first = list(islice(REPORTS[robot](), lines))
    assert expected in first[-1], first
