"""drillcore.repro.runs: the parameter check (errors in the units typed), thesis run vs your run, status.json."""

import json
import math
import re

import pytest

from drillcore import Drill
from drillcore.params import section_inertias
from drillcore.repro import plotting, report, runs

STEM = "ch02_static_bending"


@pytest.mark.parametrize(
    "given, message",
    [
        (dict(length_mm="abc"), "length_mm must be a number, got 'abc'"),
        (dict(length_mm=-80), "length_mm must be > 0, got -80"),
        (dict(length_mm=0.0), "length_mm must be > 0, got 0"),
        (dict(length_mm=math.nan), "length_mm must be a number > 0, got nan"),
        (dict(length_mm=math.inf), "length_mm must be finite, got inf"),
        (dict(load_N=0), "load_N must be > 0, got 0"),
        (dict(force_N=0), "force_N must be > 0, got 0"),  # the old name: the error names what was typed
        (dict(pitch_mm=0), "pitch_mm must be non-zero, got 0"),
        (dict(pitch_mm=True), "pitch_mm must be a number, got True"),
        (dict(web_mm=13), "web_mm must be < diameter_mm (13), got 13"),
        (dict(Izz_m4=-1e-12), "Izz_m4 must be > 0, got -1e-12"),
        (dict(run_name="../elsewhere"), "run_name must be letters"),
        (
            dict(lenght_mm=80),
            "unknown parameter lenght_mm for ch02_static_bending; it takes: run_name, drill_file, length_mm",
        ),
    ],
)
def test_bad_parameters_are_named_in_the_units_typed(given, message):
    with pytest.raises(ValueError) as e:
        runs.check_parameters(STEM, given)
    assert str(e.value).startswith(message), str(e.value)


def test_renamed_parameters_keep_their_old_names_for_one_release(isolated):
    """An old name (ch02's force_N, now load_N) is taken with a DeprecationWarning; both names at once, differently,
    is an error; in a notebook's namespace the value lands under the new name, the one the code reads."""
    assert runs.aliases(STEM) == {"force_N": "load_N"}
    with pytest.warns(DeprecationWarning, match="force_N is now called load_N"):
        assert runs.check_parameters(STEM, {"force_N": 2.0})["load_N"] == 2.0
    with pytest.warns(DeprecationWarning):
        assert runs.check_parameters(STEM, {"force_N": 2.0, "load_N": 1.0})["load_N"] == 2.0  # load_N: its default
    with pytest.raises(ValueError, match="force_N is the old name of load_N: give one of them"):
        runs.check_parameters(STEM, {"force_N": 2.0, "load_N": 3.0})
    ns = {"run_name": "", "load_N": 1.0, "force_N": 2.5}  # papermill injected the old name after the defaults
    with pytest.warns(DeprecationWarning):
        run = runs.start(STEM, ns)
    assert run.values["load_N"] == 2.5 and ns["load_N"] == 2.5 and "force_N" not in ns
    every = {old: new for stem in runs.SPECS for old, new in runs.aliases(stem).items()}
    assert every["orbit_lambda"] == "lam" and every["k_N_mm"] == "k_N_per_mm" and every["Kc_Nm_rad"] == "kc_Nm_per_rad"


def test_other_kinds_of_parameter():
    spec = {p.name: p for p in runs.SPECS["ch04_orbit"]}
    assert spec["cases"].check("single") == "single"
    with pytest.raises(ValueError, match=r"cases must be one of 'figures', 'single', got 'all'"):
        spec["cases"].check("all")
    with pytest.raises(ValueError, match="check_convergence must be True or False, got 1"):
        spec["check_convergence"].check(1)
    assert spec["alpha"].check(None) is None
    ints = {p.name: p for p in runs.SPECS["ch03_modal"]}["sweep_points"]
    assert ints.check(11.0) == 11 and isinstance(ints.check(11.0), int)
    with pytest.raises(ValueError, match="sweep_points must be an integer, got 10.5"):
        ints.check(10.5)
    rows = {p.name: p for p in runs.SPECS["ch06_torsional_vibration"]}["coupled_cases"]
    assert rows.check([[200, 0.3, 1.5]] * 3) == [[200.0, 0.3, 1.5]] * 3
    with pytest.raises(ValueError, match=r"coupled_cases F_N must be a number, got 'x' in the row \[200, 'x', 1\]"):
        rows.check([[200, "x", 1]] * 3)
    with pytest.raises(ValueError, match=r"coupled_cases must be a list of 3 \[rpm, F_N, lambda\] rows"):
        rows.check([[200, 0.3, 1.5]])


def test_every_notebook_has_a_spec_with_run_name_and_unique_names():
    for stem, spec in runs.SPECS.items():
        names = [p.name for p in spec]
        assert len(set(names)) == len(names), stem
        assert (names[0] == "run_name") == stem.startswith("ch"), stem  # chapters write runs; the explorer nothing
        checked = runs.check_parameters(stem, {})  # the defaults pass their own checks
        assert set(checked) == set(names)


def test_drill_parameters_mean_the_same_everywhere():
    for stem, spec in runs.SPECS.items():
        for p in spec:
            if p.name in runs.DRILL_PARAMETERS:
                ref = runs.DRILL_PARAMETERS[p.name]
                assert (p.kind, p.gt, p.none, p.inf, p.doc) == (ref.kind, ref.gt, ref.none, ref.inf, ref.doc), (
                    stem,
                    p.name,
                )


def test_inertias_follow_the_section():
    assert section_inertias(13, 2)[:2] == (8.0e-12, 357.0e-12)
    Izz, Iyy, where = section_inertias(10, 1.5)
    assert Izz == pytest.approx(10e-3 * 1.5e-3**3 / 12, rel=1e-14, abs=0)
    assert Iyy == pytest.approx(1.5e-3 * 10e-3**3 / 12, rel=1e-14, abs=0)
    assert "10 x 1.5 mm strip" in where
    assert section_inertias(10, 1.5, 3e-12, None)[:2] == (3e-12, Iyy)
    d = Drill.from_thesis_units(diameter_mm=10, web_mm=1.5)
    assert (d.Izz, d.Iyy) == (Izz, Iyy)
    assert Drill.from_thesis_units().is_close(Drill())


def test_thesis_run_writes_the_thesis_folders(isolated, capsys):
    run = runs.start(STEM)
    assert run.is_thesis and run.compare and run.name == "" and run.folder is None
    assert capsys.readouterr().out.startswith("thesis run: figures -> figures/")
    assert report.figures_dir() == isolated / "thesis" / "figures"
    rec = report.Record(STEM, run=run)
    assert rec.check("x", 1.0, 1e-6, ref=1.0)
    assert rec.data["checks"]["x"]["ok"] and not rec.data["checks"]["x"]["skipped"]
    rec.write()
    assert (isolated / "thesis" / "results" / f"{STEM}.json").is_file()
    assert not (isolated / "runs").exists()


def test_your_run_is_named_by_its_parameters_and_never_touches_the_thesis(isolated, capsys):
    run = runs.start(STEM, diameter_mm=10, web_mm=1.5)
    out = capsys.readouterr().out.splitlines()
    assert not run.is_thesis and not run.compare
    assert run.name.startswith(f"{STEM}-") and len(run.name) == len(STEM) + 9
    assert runs.start(STEM, web_mm=1.5, diameter_mm=10.0).name == run.name  # same parameters, same name
    assert runs.start(STEM, diameter_mm=10, web_mm=1.4).name != run.name
    assert out[0].startswith(f"your run '{run.name}'")
    assert out[1] == "thesis comparisons skipped: diameter_mm 10 (thesis 13), web_mm 1.5 (thesis 2)"
    run = runs.start(STEM, diameter_mm=10, web_mm=1.5)
    assert run.status()["state"] == "running"
    fig, ax = plotting.figure("2.6")
    plotting.save(fig)
    rec = report.Record(STEM, run=run)
    assert rec.check("x", 2.0, 1e-6, ref=1.0)  # skipped, not failed
    assert rec.data["checks"]["x"]["skipped"] and rec.failed == []
    assert not (run.record_path).exists()
    rec.write()
    folder = isolated / "runs" / run.name
    assert (folder / "figures" / "figure_2.6.png").is_file()
    assert json.loads((folder / "results" / f"{STEM}.json").read_text())["run_name"] == run.name
    status = json.loads((folder / "status.json").read_text())[STEM]
    assert status["state"] == "ok" and status["figures"] == ["figure_2.6.png"]
    assert not (isolated / "thesis").exists()


def test_a_named_run_at_the_thesis_parameters_compares_but_writes_apart(isolated):
    run = runs.start(STEM, run_name="mine")
    assert run.compare and not run.is_thesis and run.folder == isolated / "runs" / "mine"


def test_neutral_parameters_do_not_make_a_run_yours(isolated):
    assert runs.start("ch04_orbit", show_inline=False).is_thesis
    assert not runs.start("ch04_orbit", check_convergence=False).is_thesis


def test_a_rerun_clears_what_the_previous_run_of_the_notebook_wrote(isolated):
    run = runs.start(STEM, run_name="again", load_N=2.0)
    fig, _ = plotting.figure("2.6")
    plotting.save(fig)
    report.Record(STEM, run=run).write()
    runs.start(STEM, run_name="again", load_N=3.0)
    assert not (isolated / "runs" / "again" / "figures" / "figure_2.6.png").exists()
    assert not (isolated / "runs" / "again" / "results" / f"{STEM}.json").exists()


def test_failed_state(isolated):
    run = runs.start(STEM, run_name="broken", load_N=2.0)
    run.failed(ValueError("tau must lie in [0, 18.15]"))
    assert run.status()["state"] == "failed"
    assert run.status()["error"] == "ValueError: tau must lie in [0, 18.15]"


def test_unknown_names_from_a_notebook_namespace(isolated):
    import types

    ns = {
        "__name__": "__main__",
        "In": [],
        "_": None,
        "np": types,
        "run_name": "",
        "length_mm": 80.0,
        "lenght_mm": 70.0,
    }
    with pytest.raises(ValueError, match="unknown parameter lenght_mm"):
        runs.start(STEM, ns)
    ns.pop("lenght_mm")
    ns["_drillcore_parameters_checked"] = True  # a re-run by hand: the notebook's own variables are there
    ns["drill"] = 1.0
    assert runs.start(STEM, ns).values["length_mm"] == 80.0


def test_atomic_json(tmp_path):
    path = tmp_path / "a" / "b.json"
    runs.write_json_atomic(path, {"x": 1})
    assert json.loads(path.read_text()) == {"x": 1}
    assert [p.name for p in path.parent.iterdir()] == ["b.json"]


@pytest.mark.notebook
def test_a_failing_cell_marks_the_run_failed_and_writes_no_record(tmp_path, monkeypatch):
    """In a kernel, a cell that raises after runs.start leaves status.json 'failed' with the error."""
    import nbformat
    import papermill as pm

    monkeypatch.setenv("DRILLCORE_RUNS", str(tmp_path / "runs"))
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    params = nbformat.v4.new_code_cell('run_name = ""\nload_N = 1.0')
    params.metadata["tags"] = ["parameters"]
    nb.cells = [
        params,
        nbformat.v4.new_code_cell(
            "from drillcore.repro import report, runs\n"
            'run = runs.start("ch02_static_bending", globals())\n'
            "rec = report.Record(run.stem, run=run)"
        ),
        nbformat.v4.new_code_cell('raise RuntimeError("boom at tau 18.15")'),
        nbformat.v4.new_code_cell("rec.write()"),
    ]
    src = tmp_path / "fails.ipynb"
    nbformat.write(nb, src)
    with pytest.raises(pm.PapermillExecutionError):
        pm.execute_notebook(
            str(src),
            str(tmp_path / "out.ipynb"),
            parameters={"run_name": "doomed", "load_N": 2.0},
            kernel_name="python3",
            progress_bar=False,
        )
    folder = tmp_path / "runs" / "doomed"
    status = json.loads((folder / "status.json").read_text())["ch02_static_bending"]
    assert status["state"] == "failed" and status["error"] == "RuntimeError: boom at tau 18.15"
    assert not (folder / "results" / "ch02_static_bending.json").exists()


def test_project_root_is_the_checkout():
    """drillcore/repro/runs.py finds the checkout it lives in, from any working directory."""
    from pathlib import Path

    root = runs.project_root()
    assert (root / "pyproject.toml").is_file() and root == Path(__file__).resolve().parent.parent


# The naming rule of notebook parameters: a quantity with a unit ends in its unit, SI-style symbols
# joined by "_" for a product (kg_m2, Nm) and "_per_" for a quotient (kg_per_m3, N_per_mm); a
# dimensionless quantity is named by its symbol alone. One symbol, one name in every notebook.
UNITS = (
    "mm",
    "m4",
    "GPa",
    "N",
    "Nm",
    "deg",
    "rad",
    "Hz",
    "kg_m2",
    "kg_per_m3",
    "kg_per_m",
    "N_per_mm",
    "N_per_mm2",
    "Nm_per_rad",
    "rad_per_s",
    "mm_per_rev",
    "K",
    "rpm",
)
DIMENSIONLESS = {
    "lam",
    "lam_A",
    "lam_B",
    "alpha",
    "mu",
    "nu",
    "xi",
    "zeta",
    "mc",
    "tol",
    "confidence",
    "revolutions",
    "tau_end",
    "rpm",
    "r_n",
    "mu_f",
    "kc_factor",
}  # rpm: the unit is the name (and a suffix: min_rpm); r_n, mu_f: force ratios; kc_factor: k_c over the critical k_c
OLD_SPELLINGS = {
    "lam_orbit",
    "orbit_lambda",
    "Kc_Nm_rad",
    "k_N_mm",
    "omega_n_rad_s",
    "density_kg_m3",
    "force_N",
    "orbit_force_N",
    "orbit_rpm",
    "feed_mm_rev",
    "kc1_N_mm2",
    "mass_per_length_kg_m",
}


def test_every_notebook_parameter_follows_the_naming_rule():
    for stem, spec in runs.SPECS.items():
        for p in spec:
            assert p.name not in OLD_SPELLINGS, (stem, p.name)
            assert not set(p.aliases) - OLD_SPELLINGS - {"orbit_revs"}, (stem, p.aliases)  # aliases are old names
            if p.kind != "number":
                continue
            with_unit = any(p.name.endswith("_" + u) for u in UNITS)
            assert with_unit or p.name in DIMENSIONLESS, f"{stem}: {p.name} carries no unit"
    # the same symbol has one name: the torsional stiffness, lambda, the imbalance, the natural frequency
    names = {p.name for spec in runs.SPECS.values() for p in spec}
    assert {"kt_Nm_per_rad", "lam", "imbalance_N", "omega_n_rad_per_s", "k_N_per_mm"} <= names
    assert not {n for n in names if re.fullmatch(r".*_(mm|N|rad)_(mm|s|rev)\d?", n)}  # no "N_mm" quotients
