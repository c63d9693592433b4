"""Chapters 5 and 6 notebooks: the numbers they record, and papermill runs at other parameters."""

import math

import numpy as np
import pytest
from conftest import OWN_DRILL as DRILL10  # the 10 mm drill of issue 10
from conftest import chapter_ids

from drillcore import THESIS_DRILL, Drill, orbit, torsion
from drillcore.repro import runs

CH5 = "ch05_torsion_tests"
CH6 = "ch06_torsional_vibration"
# Thesis numbers our computation does not reproduce, each explained in discrepancies/ch05.md
KNOWN_DIFFERENCES_CH5 = {"5.1b", "4.42", "5.4b-difference", "5.4b-summary-high", "5.4b-summary-low"}


def test_ch05_every_chapter5_number_is_checked(results, thesis_checks):
    thesis_checks(results(CH5), chapter_ids("5.") | {"4.42"}, KNOWN_DIFFERENCES_CH5, "ch05.md")


def test_ch05_recorded_values_are_the_model(results):
    v = results(CH5)["values"]
    assert v["stiffness_Nm_rad"]["13mm_cutting"] == pytest.approx(5.6992 * 180 / math.pi, rel=1e-14, abs=0)
    D = np.array([10.5, 11.0, 12.0, 13.0]) * 1e-3
    K = np.array(
        [0.5 * (torsion.measured_kt(d, "cutting") + torsion.measured_kt(d, "opposite")) for d in (10.5, 11, 12, 13)]
    )
    assert v["fit_per_drill"]["exponent"] == pytest.approx(torsion.power_law_fit(D, K).exponent, rel=1e-12, abs=0)
    assert v["strip_stiffness_Nm_rad"]["strip, Saint-Venant G J/L"] == pytest.approx(
        torsion.strip_torsional_stiffness(), rel=1e-12, abs=0
    )
    assert 4.5 < v["equivalent_strip_thickness_mm"] < 5.5


def test_ch06_thesis_numbers_and_quasi_static_limit(results):
    rec = results(CH6)
    for key in ("5.4a", "6.1", "6.3"):
        c = rec["checks"][key]
        assert not c["skipped"] and c["ok"], key
    d = rec["values"]["derived"]
    assert d["omega_t_over_omega"] > 1000
    for run, c in rec["values"]["section_6_4"].items():
        assert c["quasi_static_deviation"] < 1e-4, run


def test_ch06_peak_suppression_matches_the_quasi_static_formula(results):
    rec = results(CH6)
    d = rec["values"]["derived"]
    p = rec["parameters"]
    kt, kc = d["Kt_Nm_rad"], d["Kc_Nm_rad"]
    for typ, lam in (("A", p["lam_A"]), ("B", p["lam_B"])):
        c = rec["values"]["section_6_4"][f"{typ}_{p['stiffness_model']}"]
        lin = rec["values"]["section_6_4"][f"{typ}_linear"]
        # the peak falls by 1 - max_s (1 + lam s) K_t / ((1 + lam)(K_t + K_c s)); troughs unchanged
        expected = torsion.quasi_static_peak_suppression(
            torsion.TorsionParams(kt=kt, kc=kc, lam=lam, model=p["stiffness_model"])
        )
        assert c["peak_suppression_quasi_static"] == pytest.approx(expected, rel=1e-12, abs=0)
        assert c["peak_suppression"] == pytest.approx(expected, rel=0, abs=1e-4)
        assert c["min_mrad"] == pytest.approx(lin["min_mrad"], rel=1e-4, abs=0)
        # the theta-dot reading of "direction of vibration" would suppress nothing (discrepancy 6.1)
        assert abs(c["peak_suppression_quasi_static_rate_reading"]) < 1e-9
    assert (
        rec["values"]["section_6_4"]["A_half-sine"]["peak_suppression"]
        > rec["values"]["section_6_4"]["B_half-sine"]["peak_suppression"]
    )


def test_ch06_coupled_displacement_is_smaller_by_theta_c(results):
    rec = results(CH6)
    for fig, c in rec["values"]["coupling"].items():
        assert c["bounded"], fig
        assert c["diff_min_mrad"] == pytest.approx(-c["max_theta_c_mrad"], rel=1e-3, abs=0)
        # smaller by theta_c to within the inertial term (a small fraction of theta_c) ...
        assert c["bound_rad"] < 1e-3 * 1e-3 * c["max_theta_c_mrad"]
        assert c["verdict"].startswith("smaller by θ_c to within")
        assert c["always_smaller"] == (c["excursion_rad"] < 0)
        assert c["max_r"] < 1.0  # no wall contact in any chapter-6 case
    # ... but not strictly: fig 6.14 (100 rpm, 0.2 N, lambda = 1) passes the centre and turns positive there
    c = rec["values"]["coupling"]["6.14"]
    assert 0 < c["excursion_rad"] < 1e-8 and c["theta_c_at_excursion_rad"] < 2e-8 and not c["always_smaller"]
    assert "not strictly" in c["verdict"]


@pytest.mark.notebook
def test_ch05_papermill_at_other_parameters(run_notebook):
    rec = run_notebook(CH5, torque_max_Nm=20.0, web_mm=2.5, difference_base="mean")
    assert rec["values"]["strip_stiffness_Nm_rad"]["strip, Saint-Venant G J/L"] == pytest.approx(
        torsion.strip_torsional_stiffness(THESIS_DRILL.replace(web=2.5e-3)), rel=1e-12, abs=0
    )
    assert all(c["skipped"] for c in rec["checks"].values())
    # a 13 mm drill: the reference K_t is still the measured one (eq 5.4)
    assert rec["values"]["drill_kt"]["source"] == "measured"
    assert rec["values"]["drill_kt"]["kt_Nm_per_rad"] == torsion.measured_kt(13.0)
    written = sorted(p.name for p in run_notebook.figures_dir.glob("*.png"))
    assert len(written) == 10 and "figure_5.5.png" in written and "figure_B5.2.png" in written


@pytest.mark.notebook
def test_ch05_at_the_10mm_drill(own_drill_runs):
    """Your drill: its K_t is the chapter-5 fit at D = 10 mm (said so), its strip is compared with that K_t; the
    measured drills' data and figures are unchanged; every thesis check is skipped."""
    rec, status, _ = own_drill_runs[2][(CH5, "own10mm")]
    fit = torsion.drill_torsional_stiffness(10.0)
    v = rec["values"]
    assert fit.source == "fit"
    assert v["drill_kt"]["kt_Nm_per_rad"] == pytest.approx(fit.kt, rel=1e-14, abs=0)
    assert v["drill_kt"]["source"] == "fit" and v["drill_kt"]["note"] == fit.note
    drill = Drill.from_thesis_units(**DRILL10)
    assert v["strip_stiffness_Nm_rad"]["strip, Saint-Venant G J/L"] == pytest.approx(
        torsion.strip_torsional_stiffness(drill), rel=1e-12, abs=0
    )
    assert v["equivalent_strip_thickness_mm"] == pytest.approx(
        1e3 * torsion.equivalent_strip_thickness(fit.kt, drill), rel=1e-9, abs=0
    )
    assert v["measured_over_solid_bar"] == pytest.approx(
        fit.kt / torsion.solid_shaft_stiffness(drill), rel=1e-12, abs=0
    )
    assert v["stiffness_Nm_rad"]["13mm_cutting"] == torsion.measured_kt(13.0)  # the measured data stay
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
    assert len(status["figures"]) == 10


def test_ch05_rejects_a_confidence_out_of_range():
    with pytest.raises(ValueError, match="^confidence must be < 1, got 2$"):
        runs.check_parameters(CH5, {"confidence": 2})


@pytest.mark.notebook
def test_ch06_papermill_at_other_parameters(run_notebook):
    rec = run_notebook(
        CH6,
        rpm=300.0,
        stiffness_model="bilinear",
        torque_Nm=15.0,
        kt_Nm_per_rad=300.0,
        kc_Nm_per_rad=80.0,
        J_kg_m2=2e-7,
        zeta=0.05,
        lam_A=0.6,
        lam_B=0.1,
        revolutions=2.0,
        coupled_cases=[[300.0, 0.2, 1.0], [400.0, 0.2, 1.0], [2000.0, 3.0, 5.0]],
    )
    d = rec["values"]["derived"]
    assert d["Kt_Nm_rad"] == 300.0 and rec["values"]["drill"]["kt_source"] == "given"
    assert d["torque_Nm"] == 15.0 and d["J_kg_m2"] == 2e-7
    assert d["C_Nms_rad"] == pytest.approx(2 * 0.05 * math.sqrt(300.0 * 2e-7), rel=1e-12, abs=0)
    assert all(c["skipped"] for c in rec["checks"].values())
    assert rec["values"]["section_6_4"]["A_bilinear"]["quasi_static_deviation"] < 1e-4
    cpl = rec["values"]["coupling"]
    assert not cpl["6.21"]["bounded"]  # friction-driven whirl: skipped, not a crash
    for fig in ("6.14", "6.17"):
        assert cpl[fig]["bounded"] and cpl[fig]["bound_rad"] < 1e-3 * 1e-3 * cpl[fig]["max_theta_c_mrad"]
    written = sorted(p.name for p in run_notebook.figures_dir.glob("*.png"))
    assert len(written) == 22 and "figure_6.21.png" not in written


@pytest.mark.notebook
def test_ch06_at_the_10mm_drill(own_drill_runs):
    """Your drill: K_t from the chapter-5 fit, J of its strip, and the orbits with the chapter-4 parameters derived
    from it (not Table 4.1) and its lip radius D/2; every thesis check skipped."""
    rec, status, _ = own_drill_runs[2][(CH6, "own10mm")]
    fit = torsion.drill_torsional_stiffness(10.0)
    v = rec["values"]
    assert v["derived"]["Kt_Nm_rad"] == pytest.approx(fit.kt, rel=1e-14, abs=0)
    assert v["drill"]["kt_source"] == "fit" and v["drill"]["kt_note"] == fit.note
    drill = Drill.from_thesis_units(**DRILL10)
    assert v["derived"]["J_kg_m2"] == pytest.approx(torsion.tip_inertia(drill), rel=1e-12, abs=0)
    der = orbit.derived_parameters(drill, kt=fit.kt)
    assert v["drill"]["orbit"] == "derived"
    assert v["drill"]["orbit_alpha"] == pytest.approx(der.alpha, rel=1e-12, abs=0)
    assert v["drill"]["orbit_k_N_per_m"] == pytest.approx(der.k, rel=1e-12, abs=0)
    assert v["drill"]["orbit_omega_n_rad_s"] == pytest.approx(der.omega_n, rel=1e-9, abs=0)
    assert v["drill"]["lip_radius_m"] == pytest.approx(5e-3, rel=1e-15, abs=0)
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
    assert all(c["bounded"] for c in v["coupling"].values())
    assert len(status["figures"]) == 23


def test_ch06_rejects_a_bad_stiffness_model():
    with pytest.raises(ValueError, match="^stiffness_model must be one of 'half-sine', 'bilinear', got 'cubic'$"):
        runs.check_parameters(CH6, {"stiffness_model": "cubic"})


@pytest.mark.parametrize(
    "change, message",
    [
        ({"rpm": "abc"}, "rpm must be a number, got 'abc'"),
        ({"torque_Nm": 0.0}, "torque_Nm must be > 0, got 0"),
        ({"kc_Nm_per_rad": -1.0}, "kc_Nm_per_rad must be >= 0, got -1"),
        ({"feed_mm_per_rev": 0.0}, "feed_mm_per_rev must be > 0, got 0"),
        ({"coupled_cases": [[200.0, 0.2]]}, "coupled_cases must be a list of 3 [rpm, F_N, lambda] rows"),
        ({"coupled_cases": [[200, 0.2, 1], [200, -0.2, 1], [200, 0.2, 1]]}, "coupled_cases F_N must be > 0, got -0.2"),
        ({"lam_A": 0.1}, "lam_A must be > lam_B (0.2)"),
    ],
)
def test_ch06_rejects_bad_parameters_by_name(change, message):
    """The notebook's runs.start applies exactly these checks (a kernel run of one is in test_own_drill.py)."""
    from drillcore.repro import runs

    with pytest.raises(ValueError) as e:
        runs.check_parameters(CH6, change)
    assert str(e.value).startswith(message), str(e.value)
