"""Where the package's data folders are, installed or in a source checkout.

``envs_assets/`` and ``agents/`` live at the top of the repository and are mapped into the
``bioloco_gym`` namespace at install time (``bioloco_gym.envs_assets``, ``bioloco_gym.agents``), so that a
plain non-editable ``pip install .`` carries them and no top-level package named ``agents`` is installed.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path


def _data_root(name: str) -> Path:
    spec = importlib.util.find_spec(f"bioloco_gym.{name}")
    if spec is not None and spec.submodule_search_locations:
        return Path(next(iter(spec.submodule_search_locations)))
    # Source checkout without install: the folder sits beside the package.
    return Path(__file__).resolve().parents[1] / name


def asset_path(robot: str, filename: str) -> Path:
    """Path of ``envs_assets/<robot>/<filename>``.

    Raises:
        FileNotFoundError: if the file does not exist.
    """
    path = _data_root("envs_assets") / robot / filename
    if not path.is_file():
        raise FileNotFoundError(f"asset {robot}/{filename} not found at {path}")
    return path


def agents_dir() -> Path:
    """The folder of the RL baselines' hyperparameters and reference agents."""
    return _data_root("agents")
