"""Lint, type check and packaging: CI enforces what pyproject.toml configures; the README's examples and gap list."""

import ast
import re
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


def test_every_script_imports_with_the_package_alone():
    # Scripts print the README's numbers with the package's claims measures (bioloco_gym.claims); none may reach into
    # tests/ (which a user's install lacks) or break when the package's modules move.
    scripts = sorted(p.stem for p in (ROOT / "scripts").glob("*.py"))
    code = (
        "import importlib, pathlib, sys\n"
        "for name in sys.argv[1:]:\n"
        "    importlib.import_module(name)\n"
        "tests = pathlib.Path('..', 'tests').resolve()\n"
        "files = [pathlib.Path(f).resolve() for m in list(sys.modules.values()) if (f := getattr(m, '__file__', ''))]\n"
        "print([str(f) for f in files if tests in f.parents])\n"
    )
    proc = subprocess.run([sys.executable, "-c", code, *scripts], cwd=ROOT / "scripts", capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]", proc.stdout  # no module from tests/ was imported


def _readme_python_blocks() -> list[str]:
    text = (ROOT / "README.md").read_text()
    return [block.split("```", 1)[0] for block in text.split("```python\n")[1:]]


@pytest.mark.parametrize("index", range(len(_readme_python_blocks())))
def test_readme_python_examples_run(index):
    # The README's examples are what users paste first; an API change that breaks one fails here.
    code = _readme_python_blocks()[index]
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr


def _strict_xfail_tests() -> set[str]:
    """Names of the suite's test functions marked ``pytest.mark.xfail(strict=True)``: its known gaps."""
    names = set()
    for path in (ROOT / "tests").glob("test_*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.FunctionDef):
                continue
            for decorator in node.decorator_list:
                is_xfail = isinstance(decorator, ast.Call) and getattr(decorator.func, "attr", "") == "xfail"
                strict = is_xfail and any(
                    k.arg == "strict" and isinstance(k.value, ast.Constant) and k.value.value is True
                    for k in decorator.keywords
                )
                if strict:
                    names.add(node.name)
    return names


def test_the_readmes_known_gaps_are_the_suites_strict_xfails():
    # The README's table of known gaps names one test per row; a gap closed (its xfail removed) or a new one marked
    # must show there, or a reader is told of a gap that is gone or not told of one that is there.
    text = (ROOT / "README.md").read_text()
    section = text.split("## Known gaps\n", 1)[1].split("\n## ", 1)[0]
    listed = set(re.findall(r"`(test_\w+)`", section))
    gaps = _strict_xfail_tests()
    assert len(gaps) >= 10  # the parser finds the decorators at all
    assert listed == gaps, {"in the README only": listed - gaps, "in the tests only": gaps - listed}


def _github_slug(heading: str) -> str:
    """The anchor GitHub gives a heading: lower case, punctuation but hyphens dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def _heading_slugs(path: Path) -> set[str]:
    """The anchors of a Markdown file's headings."""
    return {_github_slug(line.lstrip("#")) for line in path.read_text().splitlines() if line.startswith("#")}


def test_the_readmes_section_links_point_at_its_headings():
    links = set(re.findall(r"\]\(#([^)]+)\)", (ROOT / "README.md").read_text()))
    assert len(links) >= 10  # the contents line is there
    slugs = _heading_slugs(ROOT / "README.md")
    assert links <= slugs, links - slugs


def test_the_documents_links_point_at_files_and_headings():
    # The README sends readers to docs/ for the research notes and the full benchmark record, and those pages send
    # them back; a moved file, a renamed heading or a figure left behind must not leave a dead link.
    documents = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    assert len(documents) >= 4  # the README and its three notes pages
    checked = 0
    for document in documents:
        text = document.read_text()
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
            if target.startswith(("http://", "https://")):
                continue
            assert (document.parent / target).exists(), f"{document.name} links to {target}, which is not there"
            checked += 1
        for target, anchor in re.findall(r"\]\(([^)#\s]+\.md)#([^)]+)\)", text):
            assert anchor in _heading_slugs(document.parent / target), f"{document.name}: {target}#{anchor}"
    assert checked >= 10  # the figures and the notes pages are found at all
