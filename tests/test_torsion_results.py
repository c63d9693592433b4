"""drillcore.torsion's parameter objects, result objects, summaries and figure helpers (chapters 5 and 6)."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from drillcore import THESIS_DRILL, Drill, coupling, orbit, torsion
from drillcore.params import MM, rpm_to_rad_s

W = float(rpm_to_rad_s(100.0))


@pytest.fixture
def ax():
    fig, ax = plt.subplots()
    yield ax
    plt.close(fig)


# --- chapter 5 -------------------------------------------------------------------------------


def test_each_test_knows_its_figure_and_draws_its_line(ax):
    assert [t.figure for t in torsion.TORSION_TESTS] == [f"5.{i}" for i in range(5, 13)]
    t = torsion.measured_test(12.0, "opposite")
    assert t.other == torsion.measured_test(12.0, "cutting") and t.other.other == t
    t.plot_torque_twist(ax, 10.0)
    main, other = ax.get_lines()
    x, y = main.get_data()
    assert y[-1] == 10.0 and x[-1] == pytest.approx(10.0 / t.slope_Nm_per_deg, rel=1e-15, abs=0)
    assert other.get_linestyle() == "--" and "for comparison" in other.get_label()
    assert "5.3" in ax.texts[0].get_text()
    assert torsion.tests_table().count("\n") == 8 and "326.5401" in torsion.tests_table()


def test_direction_differences_on_every_base():
    d = torsion.direction_differences()
    assert d.diameters_mm == (10.5, 11.0, 12.0, 13.0) and d.number_ids() == ["5.1b", "5.2b", "5.3b", "5.4b"]
    rec = d.to_record()
    assert set(rec) == set(torsion.DIFFERENCE_BASES) and list(rec["cutting"]) == ["10.5mm", "11mm", "12mm", "13mm"]
    for base in torsion.DIFFERENCE_BASES:
        assert rec[base]["13mm"] == torsion.direction_difference(d.k_cutting[3], d.k_opposite[3], base)
    assert d.largest == pytest.approx(2.7557, abs=1e-4)
    table = d.table([2.76, 0.61, 0.67, -2.14])
    assert "+2.756%" in table and "-2.14%" in table and len(table.splitlines()) == 5


def test_diameter_law_two_ways_of_counting(ax):
    law = torsion.diameter_law(0.95)
    per = torsion.power_law_fit(law.diameters, law.k_drill)
    assert law.per_drill == per and law.per_drill.dof == 2 and law.all_tests.dof == 6
    rec = law.to_record()
    assert set(rec) == {"fit_all", "fit_per_drill"}
    assert rec["fit_per_drill"] == {
        "exponent": per.exponent,
        "se": per.exponent_se,
        "ci": list(per.ci),
        "dof": 2,
        "prefactor": per.prefactor,
        "t_vs_4": per.t_statistic(4.0),
    }
    pred, band, inside = law.prediction(10e-3)
    assert band[0] < pred < band[1] and not inside and law.prediction(12e-3)[2]
    gm, Km = law.centre
    assert law.band(gm) == pytest.approx([Km, Km], rel=1e-12)  # the band pivots on the geometric means
    assert "True" in law.table().splitlines()[-1] and "(per drill)" in law.note()
    law.plot(ax)
    assert len(ax.get_lines()) == 6 and ax.get_xscale() == "log"


def test_strip_comparison_against_the_reference_kt(ax):
    ref = torsion.drill_torsional_stiffness(13.0)
    s = torsion.strip_comparison(THESIS_DRILL, ref)
    rec = s.to_record()
    assert rec["strip_stiffness_Nm_rad"]["strip, Saint-Venant G J/L"] == torsion.strip_torsional_stiffness()
    assert rec["measured_over_solid_bar"] == ref.kt / torsion.solid_shaft_stiffness()
    assert rec["equivalent_strip_thickness_mm"] == torsion.equivalent_strip_thickness(ref.kt) / MM
    assert abs(s.J_roark - s.J_series) <= 2e-3 * s.J_series
    assert s.labels() == ("measured, 13 mm, cutting (eq 5.4)", "measured (eq 5.4)") and s.what == "measured"
    assert "b = 4.897 mm" in s.table() and "G = 80.8 GPa" in s.note()
    small = Drill.from_thesis_units(diameter_mm=10.0, pitch_mm=45.0, length_mm=80.0, web_mm=1.5)
    fit = torsion.strip_comparison(small, torsion.drill_torsional_stiffness(10.0))
    assert fit.what == "fitted" and fit.labels()[1] == "chapter-5 fit at D = 10 mm"
    given = torsion.strip_comparison(small, torsion.drill_torsional_stiffness(10.0, 200.0))
    assert given.labels() == ("given (kt_Nm_per_rad)", "given K_t")
    s.plot(ax)
    assert len(ax.patches) == 5 and ax.get_yticklabels()[-1].get_text() == "measured (eq 5.4)"


# --- chapter 6: parameters derived in the open ---------------------------------------------------------


def test_cutting_conditions_are_the_two_formulas():
    c = torsion.CuttingConditions()
    D = 13e-3
    assert c.torque(D) == torsion.drilling_torque(D, 0.2e-3, 1350e6, 0.21, math.radians(118.0), 0.0)
    assert c.torque_catalogue(D) == torsion.drilling_torque_catalogue(D, 0.2e-3, 2.22)
    with pytest.raises(ValueError, match="feed"):
        torsion.CuttingConditions(feed=0.0)
    with pytest.raises(ValueError, match="catalogue_K"):
        torsion.CuttingConditions(catalogue_K=-1.0)


def test_drill_torsion_derives_j_cd_and_t_in_the_open():
    s = coupling.DrillTorsion()
    p = s.params(0.2, "bilinear")
    assert p == torsion.TorsionParams(lam=0.2, model="bilinear")  # the defaults are the thesis case
    assert s.J == torsion.tip_inertia() and s.J_other == torsion.tip_inertia(section="cylinder")
    assert s.C == torsion.damping_coefficient(0.07, s.kt, s.J) == p.C
    rec = s.to_record(1.8)
    assert set(rec) == {
        "Kt_Nm_rad",
        "Kc_Nm_rad",
        "J_kg_m2",
        "J_other_section_kg_m2",
        "C_Nms_rad",
        "omega_t_rad_s",
        "omega_rad_s",
        "omega_t_over_omega",
        "torque_Nm",
        "torque_sandvik_Nm",
        "torque_catalogue_Nm",
        "t_end_s",
    }
    assert rec["omega_t_over_omega"] == p.natural_frequency / W and rec["torque_Nm"] == rec["torque_sandvik_Nm"]
    given = coupling.DrillTorsion(J_given=2e-7, torque_given=15.0, zeta=0.05)
    assert given.J == 2e-7 and given.mean_torque == 15.0 and given.params().zeta == 0.05
    table = s.table({"A": 0.5, "B": 0.2}, coupling.chapter4_orbit(THESIS_DRILL, s.kt))
    for row in ("K_t", "K_c", "J", "zeta", "C_d", "omega_t", "T (cross-check)", "lambda, type B", "R", "orbit"):
        assert f"\n{row} " in table
    assert "Table 4.1" in table and "parameter" in given.table({"A": 0.5})
    with pytest.raises(ValueError, match="inertia_section"):
        coupling.DrillTorsion(inertia_section="hollow")


def test_chapter4_orbit_table_4_1_or_derived():
    assert coupling.chapter4_orbit(THESIS_DRILL, 326.54).params == orbit.OrbitParams()
    small = Drill.from_thesis_units(diameter_mm=10.0, pitch_mm=45.0, length_mm=80.0, web_mm=1.5)
    kt = torsion.drill_torsional_stiffness(10.0).kt
    ch = coupling.chapter4_orbit(small, kt, derived=True)
    der = orbit.derived_parameters(small, kt=kt)
    assert ch.name == "derived" and (ch.params.alpha, ch.params.k, ch.params.omega_n) == (der.alpha, der.k, der.omega_n)
    rec = coupling.DrillTorsion(small, torsion.drill_torsional_stiffness(10.0)).drill_record(ch)
    assert rec["kt_source"] == "fit" and rec["lip_radius_m"] == small.diameter / 2 and rec["orbit"] == "derived"


# --- chapter 6: the studies and their figures ----------------------------------------------------------


@pytest.fixture(scope="module")
def study():
    p = torsion.TorsionParams()
    return torsion.response_study(p, {"A": 0.5, "B": 0.2}, "half-sine", 2 * math.pi / W, n_out=1001)


def test_response_study_measures_section_6_4(study, ax):
    rec = study.to_record()
    assert set(rec["section_6_4"]) == {"A_linear", "A_half-sine", "B_linear", "B_half-sine"}
    a = study.claim("A", "half-sine")
    assert a.peak_suppression == pytest.approx(a.peak_suppression_quasi_static, abs=1e-3)
    assert abs(a.peak_suppression_quasi_static_rate_reading) < 1e-9 and a.quasi_static_deviation < 1e-4
    assert study.claim("A", "linear").peak_suppression == 0.0
    assert a.min_mrad == pytest.approx(study.claim("A", "linear").min_mrad, rel=1e-4)
    p = study.params
    assert rec["phase_lag_rad"] == float(np.angle(p.kt - p.J * p.omega**2 + 1j * p.C * p.omega))
    assert rec["phase_lag_s"] == rec["phase_lag_rad"] / W and study.decay == p.decay_time
    assert len(study.table().splitlines()) == 6
    study.plot_response(ax, "A", "half-sine")
    assert [line.get_label() for line in ax.get_lines()][:2] == ["linear stiffness (for comparison)", "θ(t), eq 6.6"]
    assert len(ax.get_lines()) == 4


def test_stiffness_and_torque_figures(ax):
    p = torsion.TorsionParams()
    t = np.linspace(0, 3 * 2 * math.pi / W, 401)
    torsion.plot_stiffness(ax, p, t)
    assert len(ax.get_lines()) == 2 + 6  # K_s, eq 6.5 as printed, a line at each of the six half revolutions
    fig, ax2 = plt.subplots()
    torsion.plot_stiffness(ax2, p.replace(model="bilinear"), t)
    torsion.plot_torque(ax2, p, t, "A", 20.0)
    assert ax2.get_ylim() == (0.0, 20.0)
    plt.close(fig)


def test_ringing_study_resolves_the_bilinear_switch():
    p = torsion.TorsionParams()
    r = torsion.ringing_study(p, 2 * math.pi / W, p.decay_time, n_out=1001)
    assert r.params.model == "bilinear" and r.t_switch == math.pi / W
    assert r.span.max > r.params.static_twist  # the overshoot after the switch back to K_t
    assert "kHz (K_t + K_c)" in r.note() and "quasi-static jump" in r.table()
    fig, (a1, a2) = plt.subplots(1, 2)
    r.plot((a1, a2))
    assert len(a1.get_lines()) == 3 and len(a2.get_lines()) == 2
    plt.close(fig)


# --- chapter 6: the coupled result ------------------------------------------------------------------


@pytest.fixture(scope="module")
def coupled():
    return coupling.simulate_coupled(torsion.TorsionParams(), orbit.OrbitParams(force=0.2), 0.3, n_out=1001)


def test_coupled_result_notes_and_figures(coupled):
    assert set(coupling.COUPLED_LAYOUT) == {"trajectory", "locus", "uncoupled", "coupled", "overlap"}
    assert coupled.figure_note("trajectory").startswith("N = 100 rpm, F = 0.2 N, λ = 1; τ = 0–600 (0.5 revolutions)")
    assert "largest radial deviation" in coupled.figure_note("locus")
    assert coupled.figure_note("coupled") == "torque type A, half-sine stiffness, with coupling, N = 100 rpm"
    assert coupled.figure_note("overlap", "type B").endswith("; type B, half-sine stiffness")
    for kind, layout in coupling.COUPLED_LAYOUT.items():
        fig, ax = plt.subplots(**{k: v for k, v in layout.items() if k != "figsize"})
        coupled.plot(ax, kind)
        plt.close(fig)
    fig, ax = plt.subplots()
    mag = coupled.plot_lip_locus(ax)
    assert mag > 1 and len(ax.get_lines()) == 3
    plt.close(fig)
    with pytest.raises(ValueError, match="kind"):
        coupled.figure_note("spectrum")


def test_coupling_summaries_and_the_table(coupled):
    s = coupled.summary(t_from=0.02)
    rec = s.to_record()
    assert rec["verdict"] == s.verdict and rec["always_smaller"] == (rec["excursion_rad"] < 0)
    assert rec["diff_min_mrad"] == pytest.approx(-rec["max_theta_c_mrad"], rel=1e-3)
    unb = coupling.CouplingSummary(2000.0, 3.0, 5.0, False)
    table = coupling.coupling_table({"6.14": s, "6.21": unb})
    assert "unbounded orbit: no coupled response" in table and f"fig 6.14: {s.verdict}" in table
    assert "strictly smaller at every instant in" in table.splitlines()[-1]
    assert coupling.round_up_2sf(1.234e-7) == pytest.approx(1.3e-7, rel=1e-12)
    assert coupling.round_up_2sf(-9.61e-10) == pytest.approx(-9.7e-10, rel=1e-12)
    assert coupling.round_up_2sf(2.0e-6) == pytest.approx(2.0e-6, rel=1e-12) and coupling.round_up_2sf(0) == 0.0


def test_schematics(coupled):
    xs, ys = torsion.schematics.zigzag(0.0, 2.6, 0.55)
    assert (xs[0], xs[-1], ys[0], ys[-1]) == (0.0, 2.6, 0.55, 0.55) and xs.size == 17
    fig, ax = plt.subplots()
    torsion.plot_spring_schematic(ax, 326.54, 100.0)
    assert len(ax.patches) == 3 and any("K_c = 100.0" in t.get_text() for t in ax.texts)
    plt.close(fig)
    sk = coupling.coupling_sketch(coupled)
    k = int(np.argmax(np.hypot(coupled.orbit.x, coupled.orbit.y)))
    assert sk.S == orbit.OrbitParams().delta * math.hypot(coupled.orbit.x[k], coupled.orbit.y[k])
    assert sk.magnification * sk.S == pytest.approx(0.25 * 6.5e-3, rel=1e-15) and "θ_c = S/R" in sk.note()
    fig, ax = plt.subplots()
    sk.plot(ax)
    assert len(ax.get_lines()) == 6
    plt.close(fig)


def test_results_write_plain_records(coupled):
    import json

    rec = coupled.to_record()
    assert rec["bounded"] and rec["inputs"]["model"] == "half-sine" and rec["coupled"]["coupled"]
    assert rec["uncoupled"]["max_rad"] == float(coupled.uncoupled.theta.max())
    d = coupling.coupling_difference(coupled).to_record()
    assert d["always_smaller"] == (d["excursion"] < 0)
    assert torsion.drill_torsional_stiffness(13.0).to_record()["source"] == "measured"
    assert torsion.TORSION_TESTS[6].to_record()["stiffness_Nm_rad"] == torsion.measured_kt(13.0)
    assert coupling.coupling_sketch(coupled).to_record()["radius_m"] == 6.5e-3
    for r in (rec, d, torsion.TorsionParams().to_record(), torsion.diameter_law().to_record()):
        json.dumps(r)  # plain data
