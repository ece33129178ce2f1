"""The installed distribution carries everything the source tree ships (CI installs it non-editable).

The tests run from the repository root, where the source tree would shadow an incomplete install, so a module,
model or agent file left out of ``pyproject.toml``'s package lists would pass every other test and break a user's
``pip install``. This test reads the installed distribution's file record instead.
"""

import json
import sysconfig
from importlib import metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: Source folder -> its place in the installed package (``[tool.setuptools] package-dir``).
SHIPPED = {"bioloco_gym": "bioloco_gym", "envs_assets": "bioloco_gym/envs_assets", "agents": "bioloco_gym/agents"}
DATA_SUFFIXES = {".py", ".xml", ".md", ".zip", ".pkl", ".yaml", ".yml", ".typed"}


def _installed_files() -> set[str]:
    # Looked up in site-packages only: from the repository root, a build's bioloco_gym.egg-info would answer first.
    site = [sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]]
    dist = next(iter(metadata.distributions(name="bioloco_gym", path=site)), None)
    if dist is None:
        pytest.skip("bioloco_gym is not installed in this environment")
    if json.loads(dist.read_text("direct_url.json") or "{}").get("dir_info", {}).get("editable"):
        pytest.skip("an editable install imports the source tree itself")
    return {str(path) for path in dist.files or ()}


def test_the_installed_distribution_has_every_module_model_and_agent_file():
    installed = _installed_files()
    expected = {
        f"{target}/{path.relative_to(ROOT / source).as_posix()}"
        for source, target in SHIPPED.items()
        for path in (ROOT / source).rglob("*")
        if path.is_file() and path.suffix in DATA_SUFFIXES and "__pycache__" not in path.parts
    }
    assert len(expected) > 50
    assert not sorted(expected - installed), "in the source tree but not installed (pyproject package lists)"
