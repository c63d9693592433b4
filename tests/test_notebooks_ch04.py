"""Chapter 4 notebook: the numbers it records, and papermill runs at other parameters (your runs)."""

import math

import pytest
from conftest import OWN_DRILL, chapter_ids

from drillcore import orbit, torsion
from drillcore.orbit import OrbitParams
from drillcore.params import Drill
from drillcore.repro import runs
from drillcore.repro.report import Claim

STEM = "ch04_orbit"
# Thesis numbers our computation does not reproduce, each explained in discrepancies/ch04.md
KNOWN_DIFFERENCES = {"4.45", "T4.1-wn", "T4.1-Fn-lo", "T4.1-Fn-hi"}


def test_every_chapter4_number_is_checked(results, thesis_checks):
    thesis_checks(results(STEM), chapter_ids("4."), KNOWN_DIFFERENCES, "ch04.md")


#: the lumped parameters' attributes and their record keys (SI, the unit in the key)
RECORD_KEYS = {
    "Kt": "Kt_Nm_per_rad",
    "Kd": "Kd_N_per_m",
    "Kw": "Kw_N_per_m",
    "alpha": "alpha",
    "k": "k_N_per_m",
    "omega_n": "omega_n_rad_per_s",
}


def test_derived_parameters_are_the_model(results):
    rec = results(STEM)
    d = orbit.derived_parameters()
    for k, key in RECORD_KEYS.items():
        assert rec["values"]["derived"][key] == pytest.approx(getattr(d, k), rel=1e-12)
    # F/(k delta) from Table 4.1's own k and delta: 0.0385 and 0.577, not 0.035 and 0.8956
    assert rec["values"]["F_over_k_delta"] == pytest.approx([0.2 / 5.196, 3.0 / 5.196], rel=1e-12)


def test_orbits_converged_and_second_route(results):
    """At the thesis values every case is within 1e-6 of its tol/10 run over its whole figure span."""
    v = results(STEM)["values"]
    assert v["convergence_max_dxdy"] < 1e-6
    conv = v["convergence"]
    assert len(conv) == 25  # 27 figure cases, two shared (0.2 N and 1 N at 100 rpm, lambda = 1)
    for label, c in conv.items():
        assert c["horizon_tau"] is None and c["max_dxdy"] < 1e-6, label
        assert c["compared_to_tau"] == 2400.0 or label.startswith("N = 9000 rpm"), label
    assert v["second_route_100rpm"] < 1e-6 and v["second_route_14000rpm"] < 1e-6


def test_hole_metrics_of_every_case_recorded(results):
    cases = results(STEM)["values"]["cases"]
    assert len(cases["force_sweep"]) == 6 and len(cases["lambda_sweep"]) == 5
    assert len(cases["combined"]) == 3 and len(cases["speed_sweep"]) == 12
    # the lobe count of the last revolution, per case (discrepancy log 4.7): three-lobed everywhere but 14000 rpm
    for group in ("force_sweep", "lambda_sweep", "combined"):
        assert [row["lobes_last"] for row in cases[group]] == [3] * len(cases[group]), group
    by_rpm = {row["rpm"]: row["lobes_last"] for row in cases["speed_sweep"]}
    assert by_rpm == {
        100.0: 3,
        300.0: 3,
        500.0: 3,
        1000.0: 3,
        1200.0: 3,
        3000.0: 3,
        6000.0: 3,
        10000.0: 3,
        14000.0: 4,
        18000.0: 3,
        20000.0: 3,
        25000.0: 3,
    }
    for group in ("force_sweep", "lambda_sweep", "combined", "speed_sweep"):
        for row in cases[group]:
            # the minimum zone is never wider than the least-squares zone, and both are > 0 (lobed holes)
            assert 0.0 < row["ron_mz_um"] <= row["ron_lsc_um"] * (1 + 1e-12)
    assert cases["whirl_9000"]["bounded"] is False
    assert 0 < cases["whirl_9000"]["tau_stop"] < 2400.0  # reported with the tau it stopped at


def test_claims_verdicts(results):
    """The verdicts the discrepancy log states (lips perpendicular to the force, Table 4.1 values), recorded as
    Claim objects (drillcore.repro.report.Claim.to_record) under their keys."""
    claims = results(STEM)["claims"]
    expected = {
        "4.6.4-lobes-grow-with-force": True,
        "4.6.4-lobes-grow-with-lambda": True,
        "4.6.4-unevenness-grows-with-force": True,
        "4.6.6.1-three-lobes-low-speed": True,
        "4.6.6.2-polygonal-mid-speed": False,
        "4.6.6.3-shape-changes-10000-14000": True,
        "4.6.6.3-shape-changes-18000-25000": False,
        "4.6.6.3-centre-wanders-steady": False,
        "4.6.6.3-centre-wanders-start-up": True,
    }
    assert {k: c["holds"] for k, c in claims.items()} == expected
    for key, c in claims.items():
        claim = Claim(key, **c)  # each entry is a Claim as recorded
        assert key.startswith(claim.section) and claim.text and claim.evidence, key
    assert claims["4.6.4-lobes-grow-with-force"]["text"] == "three lobes more prominent as F grows"
    assert "claims" not in results(STEM)["values"]


def test_window_shapes_recorded(results):
    w = results(STEM)["values"]["windows"]
    assert set(w) == {f"4.85.{i}" for i in range(1, 9)} | {"4.96"}
    # the shapes discrepancy log 4.8 states (5 of 9 agree with the captions)
    ours = {k: row["shape"] for k, row in w.items()}
    assert ours == {
        "4.85.1": "three-lobed",
        "4.85.2": "elliptical",
        "4.85.3": "elliptical",
        "4.85.4": "elliptical",
        "4.85.5": "elliptical",
        "4.85.6": "elliptical",
        "4.85.7": "elliptical",
        "4.85.8": "elliptical",
        "4.96": "three-lobed",
    }
    assert sum(row["shape"] == row["caption"] for row in w.values()) == 5


def test_model_frequency_recorded(results):
    mf = results(STEM)["values"]["model_frequencies"]
    p = OrbitParams()
    assert mf["free_rad_s"] == pytest.approx(math.sqrt(p.a) * 2000.0, rel=1e-12)
    assert mf["resonance_rpm"]["rho"] == pytest.approx(10225, rel=1e-3)


def test_renamed_parameters_and_drill_following_defaults():
    """(tests/test_own_drill.py checks that the notebook's parameters cell states exactly runs.SPECS.)"""
    spec = {p.name: p.default for p in runs.SPECS[STEM]}
    # the renamed parameters, and the None defaults that follow the drill
    assert {"kt_Nm_per_rad", "omega_n_rad_per_s"} <= set(spec) and not {"kt_slope_Nm_per_deg", "omega_n"} & set(spec)
    assert spec["alpha"] is spec["k_N_per_mm"] is spec["omega_n_rad_per_s"] is spec["kt_Nm_per_rad"] is None


@pytest.mark.parametrize(
    "params, message",
    [
        (dict(rpm="fast"), "rpm must be a number, got 'fast'"),
        (dict(delta_mm=-0.04), "delta_mm must be > 0, got -0.04"),
        (dict(kt_slope_Nm_per_deg=5.7), "unknown parameter kt_slope_Nm_per_deg for ch04_orbit"),
    ],
)
def test_bad_input_names_the_parameter(params, message):
    """What the notebook's runs.start raises (a kernel run of a bad input is in tests/test_own_drill.py)."""
    with pytest.raises(ValueError) as e:
        runs.check_parameters(STEM, params)
    assert str(e.value).startswith(message), str(e.value)


@pytest.mark.notebook
def test_single_case_with_derived_parameters_at_the_thesis_drill(run_notebook):
    """cases = "single" with use_derived: one orbit with alpha, k, omega_n of section 4.5, no figure files."""
    rec = run_notebook(STEM, cases="single", use_derived=True, tau_end=600.0, rpm=3000.0, lip_angle_deg=0.0)
    d = orbit.derived_parameters()
    single = rec["values"]["single"]
    assert single["source"] == {"alpha": "derived", "k_N_per_mm": "derived", "omega_n_rad_per_s": "derived"}
    assert single["alpha"] == pytest.approx(d.alpha, rel=1e-12)
    assert single["omega_n_rad_per_s"] == pytest.approx(d.omega_n, rel=1e-12)
    a = (1 + math.sqrt(d.alpha)) ** 2 / (4 * d.alpha)
    assert rec["values"]["model_frequencies"]["free_rad_s"] == pytest.approx(math.sqrt(a) * d.omega_n, rel=1e-12)
    assert single["rpm"] == 3000.0 and single["lip_radius_mm"] == 6.5 and single["revolutions"] >= 1
    assert "claims" not in rec and "claims" not in rec["values"] and "cases" not in rec["values"]
    assert all(c["skipped"] for c in rec["checks"].values())
    assert not list(run_notebook.figures_dir.glob("*.png"))


@pytest.mark.notebook
def test_single_case_at_your_drill(own_drill_runs):
    """The 10 mm drill in cases = "single": alpha, k, omega_n derived from that drill (K_t from the chapter-5
    fit at D = 10 mm), the lip radius 5 mm, every thesis check skipped, no claim verdicts."""
    rec, status, seconds = own_drill_runs[2][(STEM, "own10mm")]
    assert status["state"] == "ok" and status["figures"] == []
    drill = Drill.from_thesis_units(**OWN_DRILL)
    kt = torsion.drill_torsional_stiffness(10.0)
    assert kt.source == "fit"
    d = orbit.derived_parameters(drill, kt=kt.kt)
    assert d.Kt == orbit.derived_parameters(drill).Kt
    for k, key in RECORD_KEYS.items():
        assert rec["values"]["derived"][key] == pytest.approx(getattr(d, k), rel=1e-12), k
    single = rec["values"]["single"]
    assert single["source"] == {"alpha": "derived", "k_N_per_mm": "derived", "omega_n_rad_per_s": "derived"}
    assert single["alpha"] == pytest.approx(d.alpha, rel=1e-12)
    assert single["k_N_per_mm"] == pytest.approx(d.k / 1e3, rel=1e-12)
    assert single["omega_n_rad_per_s"] == pytest.approx(d.omega_n, rel=1e-12)
    assert single["lip_radius_mm"] == pytest.approx(5.0, rel=1e-12)
    assert (single["rpm"], single["force_N"], single["lam"]) == (100.0, 1.0, 1.0)
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
    assert "claims" not in rec and "claims" not in rec["values"]


@pytest.mark.notebook
def test_force_2N_runs_every_figure_case(own_drill_runs):
    """F = 2 N: the 14000 rpm case leaves the hole; it is reported unbounded with its tau, its windows are drawn
    with a note (what exists of them), and every later case and figure still runs."""
    rec, status, seconds = own_drill_runs[2][(STEM, "force2N")]
    assert status["state"] == "ok"
    assert len(status["figures"]) == 103  # 102 thesis figures and B4.1
    v = rec["values"]
    by_rpm = {row["rpm"]: row for row in v["cases"]["speed_sweep"]}
    assert by_rpm[14000.0]["bounded"] is False and 0 < by_rpm[14000.0]["tau_stop"] < 50.0
    w = v["windows"]
    assert w["4.85.6"]["shape"] is None and w["4.85.6"]["tau_stop"] == by_rpm[14000.0]["tau_stop"]
    assert "claims" not in v and "claims" not in rec
    assert all(c["skipped"] for c in rec["checks"].values())
