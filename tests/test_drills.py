"""Your drill in one file (issue 19): drills/<name>.toml read and validated once, applied to any chapter, the
standard drills, the maps at a drill, and the report of a drill run."""

import json
import math
import subprocess
import sys

import pytest
from conftest import ROOT

from drillcore import Drill, fluted, lumped, regimes, standard_drill
from drillcore.repro import drill_report, drills, report, runs, specs

DRILLS = ROOT / "drills"


def write(tmp_path, text, name="my.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_the_thesis_file_is_the_thesis_drill():
    df = drills.read_drill_file(DRILLS / "thesis.toml")
    assert df.is_thesis and df.name == "thesis" and df.section == "strip" and df.kt_source == "measured"
    assert drills.drill_of(df.parameters).is_close(Drill())


def test_the_din338_file_is_the_standard_drill():
    df = drills.read_drill_file(DRILLS / "din338-10.toml")
    p = df.parameters
    assert not df.is_thesis and df.name == "din338-10"
    assert (p["diameter_mm"], p["length_mm"]) == (10.0, 87.0)  # DIN 338: 9.5 < D <= 10.6 mm -> flute 87 mm
    assert p["pitch_mm"] == pytest.approx(math.pi * 10.0 / math.tan(math.radians(30.0)), rel=1e-12)
    assert p["web_mm"] == pytest.approx(10.0 * 2.0 / 13.0, rel=1e-12)
    assert any("DIN 338 table" in a for a in df.assumptions)
    assert drills.drill_of(p).is_close(standard_drill(10).to_drill())


def test_a_fluted_file_predicts_its_torsional_stiffness():
    df = drills.read_drill_file(DRILLS / "din338-12-fluted.toml")
    assert df.section == "circular" and df.kt_source == "predicted"
    d = drills.drill_of(df.parameters)
    assert d.section.kind != "strip"
    props = fluted.section_properties(d.diameter, d.web, "circular")  # the section by its own call
    assert d.Izz == pytest.approx(props.I_min, rel=1e-9) and d.mass_per_length() == pytest.approx(
        7850.0 * props.area, rel=1e-9
    )
    kt = df.parameters["kt_Nm_per_rad"]
    sv = d.G * props.J / d.length  # St Venant alone: the pre-twist gain is positive
    assert sv < kt < 3 * sv
    assert kt == pytest.approx(fluted.torsional_stiffness(d, "circular")[3], rel=1e-4)  # five digits printed


@pytest.mark.parametrize(
    "text, message",
    [
        ('[drill]\ndiamter_mm = 10\n', r"\[drill\] unknown key 'diamter_mm'; allowed: standard, diameter_mm"),
        ('[drill]\ndiameter_mm = -10\n', r"\[drill\] diameter_mm = -10: must be > 0, got -10"),
        ('[drill]\ndiameter_mm = "ten"\n', r"\[drill\] diameter_mm = 'ten': must be a number, got 'ten'"),
        ('[drill]\ndiameter_mm = 10\nweb_mm = 12\n', r"\[drill\] web_mm = 12 must be < diameter_mm = 10"),
        ('[section]\nkind = "oval"\n', r"\[section\] kind = 'oval': must be one of 'strip', 'fluted', 'given'"),
        ('[drill]\nstandard = "DIN 338"\ndiameter_mm = 25\n', r"\[drill\] diameter_mm must satisfy 2.12 < diameter_mm <= 20"),
        ('[drill\n', r"not a valid TOML file"),
        ('colour = "red"\n', r"unknown key 'colour'; allowed: name, description"),
        ('[section]\nkind = "given"\nIzz_m4 = 1e-11\n', r"\[section\] kind = 'given' needs Iyy_m4"),
        ('[torsion]\nkt = "predicted"\n', r"kt = 'predicted': needs a fluted section"),
        ('[drill]\nstandard = "DIN 338"\ndiameter_mm = 10\nlength_mm = 90\n', r"length_mm: is set by the standard"),
    ],
)  # fmt: skip
def test_a_bad_file_is_named_with_its_key_value_and_what_is_allowed(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(ValueError, match=message) as e:
        drills.read_drill_file(path)
    assert str(e.value).startswith(f"{path}: ")
    assert [p.name for p in tmp_path.iterdir()] == ["my.toml"]  # nothing written


def test_a_missing_file_says_where_the_ready_ones_are(tmp_path):
    with pytest.raises(ValueError, match=r"no such file \(the project's ready drill files are in drills/\)"):
        drills.read_drill_file(tmp_path / "nope.toml")


def test_every_chapter_takes_the_drill_file_and_every_drill_parameter():
    for stem, spec in specs.SPECS.items():
        if stem.startswith("ch"):
            assert "drill_file" in {p.name for p in spec}, stem
            checked = specs.check_parameters(stem, {n: p.default for n, p in specs.DRILL_PARAMETERS.items()})
            unused = specs.unused_parameters(stem, specs.DRILL_PARAMETERS)
            assert set(unused) | {n for n in checked if n in specs.DRILL_PARAMETERS} == set(specs.DRILL_PARAMETERS)
    assert specs.unused_parameters("ch07_conclusions", {"diameter_mm": 10}) == ["diameter_mm"]
    assert specs.FLUTE_FORMS == fluted.FLUTES
    with pytest.raises(ValueError, match="diameter_mm must be > 0, got -1"):  # unused, still checked
        specs.check_parameters("ch07_conclusions", {"diameter_mm": -1})


def test_a_drill_file_sets_a_chapter_and_names_the_run(isolated, capsys):
    run = runs.start("ch01_introduction", drill_file=str(DRILLS / "din338-10.toml"))
    assert run.name == "din338-10" and not run.compare
    assert run["diameter_mm"] == 10.0 and run["length_mm"] == 87.0
    assert set(run.unused) >= {"E_GPa", "nu", "density_kg_per_m3", "point_angle_deg"}  # ch01 draws geometry only
    rec = report.Record(run.stem, run=run)
    rec.write()
    data = json.loads(run.record_path.read_text())
    assert data["unused_parameters"] == list(run.unused) and data["drill_file"]["name"] == "din338-10"
    assert run.record_path.parent == isolated / "runs" / "din338-10" / "results"
    assert not (isolated / "thesis").exists()


def test_the_thesis_file_is_the_thesis_run(isolated):
    assert runs.start("ch02_static_bending", drill_file=str(DRILLS / "thesis.toml")).is_thesis


def test_a_value_set_twice_differently_is_an_error(isolated):
    with pytest.raises(ValueError, match=r"diameter_mm is set by the drill file .* \(10\) and as a parameter \(12\)"):
        runs.start("ch02_static_bending", drill_file=str(DRILLS / "din338-10.toml"), diameter_mm=12)
    assert not (isolated / "runs").exists()
    run = runs.start("ch02_static_bending", drill_file=str(DRILLS / "din338-10.toml"), diameter_mm=10)  # the same
    assert run["diameter_mm"] == 10.0


def test_a_fluted_section_and_given_inertias_exclude_each_other():
    with pytest.raises(ValueError, match="section_kind = 'circular' has its own inertias"):
        specs.check_parameters("ch02_static_bending", {"section_kind": "circular", "Izz_m4": 1e-11})


def test_the_maps_at_a_drill_use_its_lumped_model():
    d = standard_drill(10).to_drill()
    own = regimes.standard_maps(3, 2, drill=d)
    thesis = regimes.standard_maps(3, 2)
    lp = lumped.lumped_parameters(d, None, "single-plane")
    base = own["rpm_lam"][1]
    assert (base.alpha, base.k, base.omega_n) == (lp.alpha, lp.k, lp.omega_n)
    assert thesis["rpm_lam"][1].alpha == 200.0  # Table 4.1's at the thesis drill
    two = lumped.lumped_parameters(d, None, "two-plane")
    assert own["rpm_force_two"][1].omega_n == two.omega_n


def fake_run(folder, name, kd):
    res = folder / name / "results"
    res.mkdir(parents=True)
    rec = {"notebook": "ch08_two_plane", "parameters": {"diameter_mm": 10.0}, "values": {
        "chapter4_parameters": {m: {"Kd_N_per_m": kd, "alpha": 1.0, "k_N_per_m": 2.0, "omega_n_rad_per_s": 3.0}
                                for m in ("single-plane", "two-plane")}}}  # fmt: skip
    (res / "ch08_two_plane.json").write_text(json.dumps(rec))


def test_the_report_sets_runs_side_by_side(isolated):
    fake_run(isolated / "runs", "a", 1000.0)
    fake_run(isolated / "runs", "b", 2000.0)
    text = drill_report.drill_report(["a", "b"])
    row = next(ln for ln in text.splitlines() if "K_d single / two-plane" in ln)
    assert row.endswith("| 1 / 1 | 2 / 2 |")
    with pytest.raises(ValueError, match="run 'c' has no results records .* runs with records: a, b"):
        drill_report.drill_report(["c"])


def test_a_bad_drill_file_stops_the_drill_run_before_anything_is_written(tmp_path):
    bad = write(tmp_path, "[drill]\ndiameter_mm = -10\n")
    env = {"DRILLCORE_RUNS": str(tmp_path / "runs"), "PATH": "/usr/bin:/bin"}
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "nb.py"), "run", "--drill", str(bad)],
                       capture_output=True, text=True, env=env, cwd=ROOT)  # fmt: skip
    assert p.returncode != 0 and "[drill] diameter_mm = -10: must be > 0" in p.stderr
    assert not (tmp_path / "runs").exists()


def test_one_set_of_flags_describes_one_drill_in_every_chapter():
    flags = dict(length_mm=80, pitch_mm=45, diameter_mm=10, web_mm=1.5, E_GPa=200, Izz_m4=None, Iyy_m4=None,
                 density_kg_per_m3=7800, kt_Nm_per_rad=150)  # fmt: skip
    for stem in (s for s in specs.SPECS if s.startswith("ch")):
        checked = specs.check_parameters(stem, flags)
        for k, v in flags.items():
            assert checked.get(k, v) == v, (stem, k)
    with pytest.warns(DeprecationWarning, match="density_kg_m3 is now called density_kg_per_m3"):
        specs.check_parameters("ch03_modal", {"density_kg_m3": 7800})
    assert specs.unused_parameters("ch01_introduction", {"density_kg_m3": 7800}) == ["density_kg_m3"]


def test_the_process_goes_where_a_chapter_takes_it(isolated, tmp_path):
    path = write(tmp_path, 'name = "fast"\n[drill]\ndiameter_mm = 10\nweb_mm = 1.5\n[process]\nrpm = 3000\nlam = 0\n')
    ch04 = runs.start("ch04_orbit", drill_file=str(path), cases="single")
    assert (ch04["rpm"], ch04["lam"], ch04.name) == (3000.0, 0.0, "fast")
    ch02 = runs.start("ch02_static_bending", drill_file=str(path))
    assert {"rpm", "lam"} <= set(ch02.unused)
    bad = write(tmp_path, "[process]\nlam = -1\n", "bad.toml")
    with pytest.raises(ValueError, match=r"\[process\] lam = -1: must be >= 0"):
        drills.read_drill_file(bad)
