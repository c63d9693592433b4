"""Chapter-7 notebook: it must run, and say what is missing, whatever results exist; on your run's records it
shows the numbers but evaluates no thesis conclusion on evidence from other parameters."""

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
STEM = "ch07_conclusions"


def text_of(run_notebook):
    """The printed output of the notebook run_notebook last executed."""
    out = run_notebook.tmp_path / f"{STEM}.out.ipynb"
    return "".join(
        "".join(o.get("text", ""))
        for c in json.loads(out.read_text())["cells"]
        for o in c.get("outputs", [])
        if o.get("output_type") == "stream"
    )


def chapter2_record(**parameters):
    """A synthetic chapter-2 record: one reproduced number and the length evidence of conclusion I."""
    checks = {
        "fig2.6": {
            "ours": -2.69212e-5,
            "thesis": -2.6921e-5,
            "rel_err": 8e-6,
            "rtol": 1e-4,
            "ok": True,
            "number_id": "fig2.6",
            "skipped": False,
        }
    }
    return {
        "notebook": "ch02_static_bending",
        "parameters": parameters,
        "checks": checks,
        "values": {
            "tip_deflection_m": -2.69212e-5,
            "lateral_stiffness_N_per_m": 37145.4,
            "characteristic_monotonic": {"physical": True, "thesis": False},
        },
    }


@pytest.mark.notebook
def test_ch07_rejects_a_results_path_that_is_not_a_text(notebook_error):
    assert notebook_error(STEM, results_path=3).startswith("ValueError: results_path must be a text, got 3")


@pytest.mark.notebook
def test_ch07_without_any_results(run_notebook):
    empty = run_notebook.tmp_path / "none"
    empty.mkdir()
    rec = run_notebook(STEM, results_path=str(empty), figures_path=str(empty))
    text = text_of(run_notebook)
    assert rec["values"]["chapters_missing_results"] == [1, 2, 3, 4, 5, 6]
    assert "incomplete: no results yet for chapter(s) 1, 2, 3, 4, 5, 6" in text
    card = rec["values"]["scorecard"]
    assert card["total"]["w"] == 0 and card["total"]["ok"] == 0 and card["total"]["pe"] == 41


@pytest.mark.notebook
def test_ch07_with_one_chapter(run_notebook):
    """Only a chapter-2 record (synthetic, at the thesis's parameters): chapter 2's conclusion is evaluated, the
    others say they are missing."""
    some = run_notebook.tmp_path / "some"
    some.mkdir()
    (some / "ch02_static_bending.json").write_text(json.dumps(chapter2_record()))
    rec = run_notebook(STEM, results_path=str(some))
    text = text_of(run_notebook)
    missing = rec["values"]["chapters_missing_results"]
    assert 2 not in missing and {3, 4, 5, 6} <= set(missing)
    assert "tip deflection of the thesis drill at phase 0" in text
    assert "lateral stiffness Kd = 37.1454 N/mm" in text
    assert "verdict: SUPPORTED that stiffness depends on pitch and length" in text
    assert rec["values"]["scorecard"]["2"]["ok"] == 1


@pytest.mark.notebook
def test_ch07_on_your_run_judges_the_conclusions_for_your_drill(run_notebook):
    """run_name: the records of build/runs/<run_name>/results (here a chapter-2 record of the 10 mm drill) are read
    and said to be; their numbers are shown, the verdict is said to be about that drill, and the record goes to
    that run's folder."""
    results = run_notebook.tmp_path / "runs" / "mine" / "results"
    results.mkdir(parents=True)
    other = chapter2_record(diameter_mm=10.0, pitch_mm=45.0, length_mm=80.0, web_mm=1.5)
    (results / "ch02_static_bending.json").write_text(json.dumps(other))
    rec = run_notebook(STEM, run_name="mine")
    text = text_of(run_notebook)
    assert f"reading the records of your run 'mine': {results}" in text
    line = next(ln for ln in text.splitlines() if "chapter 2: this record is at other parameters" in ln)
    assert "length_mm 80 (thesis 96), pitch_mm 45 (thesis 56), diameter_mm 10 (thesis 13)" in line
    assert "tip deflection of the run's drill at phase 0" in text and "thesis drill at phase 0" not in text
    assert "verdict: for this run's drill (length_mm 80 (thesis 96), pitch_mm 45 (thesis 56)" in text
    assert rec["values"]["conclusions"]["I"].startswith("verdict: for this run's drill (")
    assert rec["run_name"] == "mine" and 2 not in rec["values"]["chapters_missing_results"]
    assert (results / f"{STEM}.json").is_file()
