"""Lint, type check and packaging: CI enforces what pyproject.toml configures."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_ruff_clean():
    pytest.importorskip("ruff")
    # Through the interpreter, so that the test extra's ruff runs even when the venv's bin/ is not on PATH.
    for command in (["check"], ["format", "--check"]):
        proc = subprocess.run(
            [sys.executable, "-m", "ruff", *command, "bioloco_gym", "tests", "scripts"],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        assert proc.returncode == 0, proc.stdout


def test_mypy_clean():
    pytest.importorskip("mypy")
    proc = subprocess.run([sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout


def test_installed_package_works_from_any_directory(tmp_path):
    code = (
        "import gymnasium as gym, numpy as np\n"
        "env = gym.make('bioloco_gym:BioLoco/Lilibot-v0', leg_config='inward', terrain='tilt_plane')\n"
        "env.reset(seed=0); env.step(np.zeros(5))\n"
        "import bioloco_gym.assets as a; print(a.asset_path('lilibot', 'scene_flat.xml'))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
