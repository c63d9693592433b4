"""The code's shape (issue 11), measured by tools/shape.py: thin notebooks, modules of one concern, no private
names across modules. Raising a limit here is a decision to write down, not a fix."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import load_tool

ROOT = Path(__file__).resolve().parent.parent
shape = load_tool("shape")

#: the eight chapter notebooks of the thesis run, together
CHAPTERS_CODE_LINES, CHAPTERS_DEFS = 1300, 10
#: every notebook added after them
LATER_CODE_LINES = 250
LONGEST_CELL = 40
MODULE_LINES = 600


@pytest.fixture(scope="module")
def measured():
    return shape.measure()


def test_chapter_notebooks_are_thin(measured):
    assert measured["chapters_code_lines"] <= CHAPTERS_CODE_LINES
    assert measured["chapters_defs"] <= CHAPTERS_DEFS


@pytest.mark.parametrize("stem", sorted(p.stem for p in (ROOT / "notebooks" / "src").glob("*.py")))
def test_every_notebook_has_short_cells(measured, stem):
    (nb,) = [n for n in measured["notebooks"] if n["stem"] == stem]
    assert nb["longest_cell"] <= LONGEST_CELL
    if not stem.startswith(shape.THESIS_CHAPTERS):
        assert nb["code_lines"] <= LATER_CODE_LINES


def test_modules_are_small(measured):
    assert {m: n for m, n in measured["modules"].items() if n > MODULE_LINES} == {}


def test_no_private_name_crosses_a_module(measured):
    assert measured["private_cross_module_uses"] == []


def _lint_imports(root: Path) -> subprocess.CompletedProcess:
    """import-linter's contracts of pyproject.toml (the layers of docs/architecture.md) on the drillcore in ``root``."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    cmd = [
        sys.executable,
        "-c",
        "import sys; from importlinter.cli import lint_imports_command; sys.exit(lint_imports_command())",
    ]
    return subprocess.run(
        [*cmd, "--config", str(root / "pyproject.toml"), "--no-cache"],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
    )


def test_the_layers_hold():
    """No package imports one above it (import-linter's layers contract, function-level imports included): the
    physics never imports drillcore.repro, and there is no cycle."""
    done = _lint_imports(ROOT)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "1 kept, 0 broken" in done.stdout


def test_the_layers_contract_sees_an_upward_import(tmp_path):
    """The contract can fail: a copy of drillcore whose torsion imports orbit inside a function is refused."""
    shutil.copytree(ROOT / "drillcore", tmp_path / "drillcore", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    f = tmp_path / "drillcore" / "torsion" / "stiffness.py"
    f.write_text(f.read_text(encoding="utf-8") + "\n\ndef _upward():\n    from .. import orbit\n\n    return orbit\n")
    done = _lint_imports(tmp_path)
    assert done.returncode != 0 and "drillcore.torsion.stiffness -> drillcore.orbit" in done.stdout, done.stdout


def test_the_tool_sees_a_private_use(tmp_path, monkeypatch):
    """The measure can fail: a file that reaches into another module's private name is listed, whether it
    imports it absolutely or relatively, or reaches it through a chain of attributes."""
    monkeypatch.setattr(shape, "ROOT", tmp_path)
    (tmp_path / "pkg" / "sub").mkdir(parents=True)
    f = tmp_path / "pkg" / "sub" / "user.py"
    f.write_text(
        "from drillcore.static import _hidden\n"
        "from drillcore import orbit, static\n"
        "orbit._kernel()\n"
        "import scipy._lib\n"
        "from ..other import _secret\n"
        "static.bending._solve()\n"
        "from .mine import public\n"
    )
    assert shape.private_uses(f) == [
        "pkg/sub/user.py:1 drillcore.static._hidden",
        "pkg/sub/user.py:3 drillcore.orbit._kernel",
        "pkg/sub/user.py:4 scipy._lib",
        "pkg/sub/user.py:5 pkg.other._secret",
        "pkg/sub/user.py:6 drillcore.static.bending._solve",
    ]


def test_the_tool_counts_code_lines_defs_and_cells(tmp_path):
    twin = tmp_path / "chX.py"
    twin.write_text(
        "# %% [markdown]\n# # Title\n\n# %%\nimport math\n\n\ndef f(x):\n    return x\n\n# %%\nprint(f(1))\n",
        encoding="utf-8",
    )
    assert shape.notebook_shape(twin) == shape.NotebookShape("chX", code_lines=4, defs=1, longest_cell=3)
