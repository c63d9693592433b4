"""The code's shape (issue 11), measured by tools/shape.py: thin notebooks, modules of one concern, no private
names across modules. Raising a limit here is a decision to write down, not a fix."""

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


#: the explorer is a front end (the notebooks' layer): it may use the figure style of drillcore.repro.plotting
FRONT_ENDS = {"drillcore/explore.py"}


def test_the_physics_never_imports_the_bookkeeping():
    """Layers: drillcore.repro (thesis data, runs, records, figures) sits above the physics and numerics."""
    import ast

    for path in sorted((ROOT / "drillcore").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel.startswith("drillcore/repro/") or rel in FRONT_ENDS:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                mods = [node.module or ""] + [f"{node.module or ''}.{a.name}" for a in node.names]
            elif isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            else:
                continue
            assert not any("repro" in m.split(".") for m in mods), f"{rel}:{node.lineno} imports the bookkeeping"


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
