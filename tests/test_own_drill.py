"""Your own drill through every chapter (issue 10): one set of parameters, every notebook, and the thesis
run's files untouched.

The 10 mm drill (D 10 mm, pitch 45 mm, length 80 mm, web 1.5 mm) runs through every chapter notebook
as *your run* (build/runs/<run_name>/, here under a temporary $DRILLCORE_RUNS), plus chapter 4 at a
plausible 2 N imbalance over all its figure cases. figures/ and build/results/ (the thesis run) are
hashed before and after: they must not change. Bad inputs stop a notebook with an error that names the
parameter as it was typed.
"""

import ast

import pytest
from conftest import OWN_DRILL, ROOT, thesis_outputs

from drillcore.repro import runs


@pytest.mark.notebook
def test_the_thesis_run_is_untouched_by_your_runs(own_drill_runs):
    before, after, _ = own_drill_runs
    assert before == after


@pytest.mark.notebook
def test_every_chapter_ran_at_your_drill(own_drill_runs):
    _, _, done = own_drill_runs
    for (stem, name), (rec, status, _) in done.items():
        assert status["state"] == "ok" and status["error"] is None, (stem, name)
        assert rec["run_name"] == name
        assert all(c["skipped"] for c in rec["checks"].values()), stem
        if name == "own10mm" and stem != "ch07_conclusions":
            for k, v in OWN_DRILL.items():
                if k in rec["parameters"]:
                    assert rec["parameters"][k] == v, (stem, k)


@pytest.mark.notebook
def test_chapter4_at_2N_completes_every_figure_case(own_drill_runs):
    _, _, done = own_drill_runs
    rec, status, _ = done[("ch04_orbit", "force2N")]
    assert status["state"] == "ok"
    assert len(status["figures"]) >= 100


@pytest.mark.notebook
@pytest.mark.parametrize(
    "stem, params, message",
    [
        ("ch02_static_bending", dict(length_mm="abc"), "ValueError: length_mm must be a number, got 'abc'"),
        ("ch03_modal", dict(length_mm=-80), "ValueError: length_mm must be > 0, got -80"),
        ("ch04_orbit", dict(imbalance_N=0.0), "ValueError: imbalance_N must be > 0, got 0"),
        ("ch08_two_plane", dict(load_N=0), "ValueError: load_N must be > 0, got 0"),
        ("ch06_torsional_vibration", dict(rpm="fast"), "ValueError: rpm must be a number, got 'fast'"),
        ("ch05_torsion_tests", dict(diamter_mm=10), "ValueError: unknown parameter diamter_mm for ch05_torsion_tests"),
    ],
)
def test_bad_input_names_the_parameter_as_typed(notebook_error, stem, params, message):
    before = thesis_outputs()
    err = notebook_error(stem, **params)
    assert err.startswith(message), err
    assert not (notebook_error.tmp_path / "runs").exists()  # stopped before any output
    assert thesis_outputs() == before


@pytest.mark.parametrize("stem", sorted(runs.SPECS))
def test_notebook_parameters_cell_states_the_spec(stem):
    """Each notebook's parameters cell has exactly the SPECS names, with the SPECS defaults."""
    import papermill as pm

    cell = pm.inspect_notebook(str(ROOT / "notebooks" / f"{stem}.ipynb"))
    spec = {p.name: p.default for p in runs.SPECS[stem]}
    assert sorted(cell) == sorted(spec)
    for name, info in cell.items():
        assert ast.literal_eval(info["default"]) == spec[name], name
