"""tools/nb.py: the thesis run is staged and swapped in whole only when every notebook succeeded."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import load_tool

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def nb(tmp_path, monkeypatch):
    mod = load_tool("nb")
    monkeypatch.setattr(mod, "STAGING", tmp_path / "staging")
    monkeypatch.setenv("DRILLCORE_FIGURES", str(tmp_path / "figures"))
    monkeypatch.setenv("DRILLCORE_RESULTS", str(tmp_path / "results"))
    return mod


def _stage(tmp_path, manifest, files, records):
    (tmp_path / "staging" / "figures").mkdir(parents=True)
    (tmp_path / "staging" / "results").mkdir(parents=True)
    for f in files:
        (tmp_path / "staging" / "figures" / f).write_text("new " + f)
    (tmp_path / "staging" / "figures" / "manifest.json").write_text(json.dumps(manifest))
    for r in records:
        (tmp_path / "staging" / "results" / f"{r}.json").write_text("{}")


def test_full_run_replaces_both_folders(nb, tmp_path):
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "stale.png").write_text("old")
    _stage(tmp_path, {"ch02_static_bending": ["figure_2.1.png"]}, ["figure_2.1.png"], ["ch02_static_bending"])
    nb.swap_in(["ch02_static_bending"], everything=True)
    assert sorted(p.name for p in (tmp_path / "figures").iterdir()) == ["figure_2.1.png", "manifest.json"]
    assert (tmp_path / "results" / "ch02_static_bending.json").is_file()


def test_partial_run_replaces_only_its_notebooks(nb, tmp_path):
    figs = tmp_path / "figures"
    figs.mkdir()
    for f in ("figure_2.1.png", "figure_2.99.png", "figure_3.1.png"):
        (figs / f).write_text("old " + f)
    (figs / "manifest.json").write_text(
        json.dumps({"ch02_static_bending": ["figure_2.1.png", "figure_2.99.png"], "ch03_modal": ["figure_3.1.png"]})
    )
    _stage(tmp_path, {"ch02_static_bending": ["figure_2.1.png"]}, ["figure_2.1.png"], ["ch02_static_bending"])
    nb.swap_in(["ch02_static_bending"], everything=False)
    assert (figs / "figure_2.1.png").read_text() == "new figure_2.1.png"
    assert not (figs / "figure_2.99.png").exists()  # no longer written by ch02
    assert (figs / "figure_3.1.png").read_text() == "old figure_3.1.png"
    man = json.loads((figs / "manifest.json").read_text())
    assert man == {"ch02_static_bending": ["figure_2.1.png"], "ch03_modal": ["figure_3.1.png"]}


@pytest.mark.parametrize("args", [["--help"], ["run", "--help"]])
def test_help_changes_nothing(args):
    before = (ROOT / "REPRODUCTION.md").read_bytes()
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "nb.py"), *args], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.startswith("usage:")
    assert (ROOT / "REPRODUCTION.md").read_bytes() == before


@pytest.mark.parametrize("tool", ["nb.py", "report.py", "catalogue.py", "gallery.py"])
def test_tools_reject_unknown_flags(tool):
    before = (ROOT / "REPRODUCTION.md").read_bytes()
    out = subprocess.run([sys.executable, str(ROOT / "tools" / tool), "--no-such-flag"], capture_output=True, text=True)
    assert out.returncode == 2 and "error:" in out.stderr, out.stderr
    assert (ROOT / "REPRODUCTION.md").read_bytes() == before
    helped = subprocess.run([sys.executable, str(ROOT / "tools" / tool), "--help"], capture_output=True, text=True)
    assert helped.returncode == 0 and helped.stdout.startswith("usage:")
    assert (ROOT / "REPRODUCTION.md").read_bytes() == before


def test_committed_notebooks_are_light_and_show_their_figures():
    """Issue 13: all committed notebooks together at most 4.5 MiB (4 MiB until ch11_regenerative, 155 kB, took the
    total to 4.09 MiB), every inline figure still there (as a palette PNG, tools/nb.py lighten_png), and no
    notebook that saves figures without showing them."""
    import base64
    import io

    import nbformat
    from PIL import Image

    paths = sorted((ROOT / "notebooks").glob("*.ipynb"))
    assert sum(p.stat().st_size for p in paths) <= 4.5 * 2**20
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        saves = images = 0
        for cell in nb.cells:
            if cell.cell_type != "code":
                continue
            saves += "plotting.save(" in cell.source
            for out in cell.get("outputs", []):
                png = out.get("data", {}).get("image/png")
                if png:
                    images += 1
                    assert Image.open(io.BytesIO(base64.b64decode(png))).mode == "P", path.name
        assert images >= min(saves, 1), f"{path.name} saves figures but shows none inline"


def test_nbval_markers_stand_alone():
    """nbval honours ``# NBVAL_IGNORE_OUTPUT`` only as the whole comment: an explanation goes on its own line."""
    import re

    for twin in sorted((ROOT / "notebooks" / "src").glob("*.py")):
        bad = re.findall(r"^#\s*NBVAL_[A-Z_]+[ \t]+\S.*$", twin.read_text(encoding="utf-8"), flags=re.M)
        assert not bad, f"{twin.name}: {bad}"


def test_a_kernel_that_did_not_start_is_started_again(nb, tmp_path, monkeypatch):
    """Two notebooks at a time can race for a kernel port (the CI failure of stop 15): the run starts the
    kernel again; any other error, and the third failed start, still stop it."""
    import papermill as pm

    calls = []

    def flaky(src, dst, **kw):
        calls.append(kw["parameters"])
        if len(calls) < 3:
            raise RuntimeError(nb.KERNEL_START_FAILED)

    monkeypatch.setattr(pm, "execute_notebook", flaky)
    nb.execute(tmp_path / "a.ipynb", tmp_path / "b.ipynb", progress=False, parameters={"rpm": 1})
    assert calls == [{"rpm": 1}] * 3

    def dead(src, dst, **kw):
        calls.append(1)
        raise RuntimeError(nb.KERNEL_START_FAILED)

    calls.clear()
    monkeypatch.setattr(pm, "execute_notebook", dead)
    with pytest.raises(RuntimeError, match="kernel_info"):
        nb.execute(tmp_path / "a.ipynb", tmp_path / "b.ipynb", progress=False)
    assert len(calls) == 3 == nb.KERNEL_START_ATTEMPTS

    def broken(src, dst, **kw):
        calls.append(1)
        raise RuntimeError("something else")

    calls.clear()
    monkeypatch.setattr(pm, "execute_notebook", broken)
    with pytest.raises(RuntimeError, match="something else"):
        nb.execute(tmp_path / "a.ipynb", tmp_path / "b.ipynb")
    assert calls == [1]
