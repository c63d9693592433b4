"""The two models side by side (drillcore.twisted.compare, .sweeps, .modal_sweeps, .lumped, .rerun): the result
objects the ch08 notebook prints and draws, tested as objects (numbers, records, plots)."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from drillcore import Drill, lumped, modal, orbit, static
from drillcore import twisted as tw
from drillcore.params import MM

D = Drill()
M = D.mass_per_length()


@pytest.fixture(scope="module")
def check():
    return tw.verify_routes(D, M, 0.0, 1.0, 4)


@pytest.fixture
def ax():
    fig, ax = plt.subplots()
    yield ax
    plt.close(fig)


# --- small pieces ---------------------------------------------------------------------------------
def test_agreement_words_and_pct():
    assert [tw.agreement(x) for x in (0.0, -0.01, 0.0101, 0.1, -0.2, math.inf)] == [
        "within 1 %",
        "within 1 %",
        "within 10 %",
        "within 10 %",
        "worse than 10 %",
        "worse than 10 %",
    ]
    assert tw.pct(-0.70359) == "-70.36 %" and tw.pct(0.0) == "+0.00 %"


def test_first_crossing_interpolates_in_log_log():
    x = np.array([1.0, 10.0, 100.0])
    y = np.array([1e-3, 1e-2, 1e-1])  # y = 1e-3 x: crosses 0.05 at x = 50
    assert tw.first_crossing(x, y, 0.05) == pytest.approx(50.0, rel=1e-12)
    assert tw.first_crossing(x, -y, 0.05) == pytest.approx(50.0, rel=1e-12)  # |y|
    assert math.isnan(tw.first_crossing(x, y, 1.0))  # never reached
    assert math.isnan(tw.first_crossing(x, y, 1e-4))  # already at the first point


def test_uniform_frequencies_are_modals_cantilever():
    f = tw.uniform_frequencies(D, M, D.Izz, 3)
    ref = modal.uniform_cantilever_frequencies(D.length, D.E * D.Izz, M, 3)
    assert f == pytest.approx(ref, rel=1e-13)
    assert tw.uniform_frequencies(D, M, D.Iyy, 2).shape == (2,)


def test_difference_rows_and_table():
    d = tw.Difference("x", 2.0, 1.0, None, "m")
    assert d.rel_err == 1.0 and d.agreement == "worse than 10 %"
    assert tw.Difference("zero", 0.0, 0.0).rel_err == 0.0
    assert tw.Difference("inf", 1.0, 0.0).rel_err == math.inf
    assert tw.Difference("across", 0.0, 1.2e-5).rel_err == -1.0
    t = tw.DifferenceTable.of([("a", 1.001, 1.0), ("b", 1.05, 1.0, 1.04, "Hz"), d])
    assert t.counts == {"within 1 %": 1, "within 10 %": 1, "worse than 10 %": 1}
    rec = t.to_record()
    assert rec["difference_counts"] == t.counts and [r["quantity"] for r in rec["differences"]] == ["a", "b", "x"]
    assert rec["differences"][1] == {
        "quantity": "b",
        "single_plane": 1.05,
        "two_plane": 1.0,
        "thesis": 1.04,
        "unit": "Hz",
        "rel_err": pytest.approx(0.05),
        "agreement": "within 10 %",
    }
    text = t.table("thesis")
    assert text.splitlines()[-1] == "single-plane model: 1 within 1 %, 1 within 10 %, 1 worse than 10 % (of 3)"
    assert "-inf %" in tw.DifferenceTable.of([("neg", -1.0, 0.0)]).table()


# --- route check and tip cases ---------------------------------------------------------------------
def test_route_check_at_the_thesis_drill(check):
    assert check.ok
    assert np.array_equal(check.tip_quad, tw.tip_displacement(D))
    assert check.tip_chapter2 == static.tip_deflection(D)
    assert np.array_equal(check.f_chapter3, modal.natural_frequencies(D, M, 2))
    assert check.tip_error == pytest.approx(check.tip_single[0] / check.tip_quad[0] - 1)
    assert -0.75 < check.tip_error < -0.65 and 0.9 < check.f1_error < 1.0  # ~3.4 x too stiff, ~2 x too high
    rec = check.to_record()
    assert set(rec) == {
        "tip_two_plane_m",
        "tip_single_plane_m",
        "frequencies_two_plane_Hz",
        "frequencies_two_plane_fe_Hz",
        "frequencies_single_plane_Hz",
    }
    assert str(check).splitlines()[0].startswith("two-plane tip displacement (along, across) [m]: quadrature 9.0825")
    across = check.across_difference()
    assert across[1] == 0.0 and across[2] == check.tip_quad[1]
    assert [r[2] for r in check.frequency_differences()] == [check.f_ritz[1], check.f_ritz[2]]


def test_route_check_fails_when_a_route_disagrees(check):
    from dataclasses import replace

    assert not replace(check, tip_bvp=check.tip_quad * (1 + 1e-6)).ok
    assert not replace(check, f_fe=check.f_ritz * (1 + 1e-4)).ok
    assert not replace(check, tip_chapter2=-check.tip_single[0] * (1 + 1e-9)).ok


def test_tip_cases():
    tips = tw.tip_cases(D, (0, 45), 2.0)
    assert [c.phase_deg for c in tips.cases] == [0, 45]
    c = tips.cases[1]
    assert np.array_equal(c.single, tw.tip_displacement(D, np.radians(45), 2.0, coupling=False))
    assert c.line().startswith("      two-plane: along ") and "single-plane / two-plane = " in c.line()
    rec = tips.to_record()["tip_cases_deg_single_two_m"]
    assert set(rec) == {"0", "45"} and np.array_equal(rec["0"]["two"], tips.cases[0].two)
    rows = tips.differences([1.0, 2.0])
    assert rows[1] == ("tip deflection along the load, Phi = 45 deg", c.single[0], c.two[0], 2.0, "m")


# --- sweeps ------------------------------------------------------------------------------------------
def test_phase_sweep(ax):
    ph = np.linspace(0.0, np.pi, 37)
    s = tw.phase_sweep(D, (80, 56), ph)
    assert s.single.shape == (2, 37, 2) and s.matches_chapter2()
    r = D.Iyy / D.Izz
    assert s.limit_ratio == pytest.approx(0.5 * (math.sqrt(r) + 1 / math.sqrt(r)))
    assert [v.pitch_mm for v in s.extremes] == [80, 56]
    v = s.extremes[1]
    two = tw.tip_displacement_vs_phase(D.replace(pitch=56 * MM), ph)
    assert v.two_max_m == two[:, 0].max() and 2.5 < v.ratio_min < v.ratio_max < 4.6
    rec = s.to_record()
    assert set(rec) == {"phase_sweep_by_pitch_mm", "many_turn_ratio_limit"}
    assert list(rec["phase_sweep_by_pitch_mm"]) == ["80", "56"]
    assert rec["phase_sweep_by_pitch_mm"]["56"] == {
        "single_min_m": v.single_min_m,
        "single_max_m": v.single_max_m,
        "two_min_m": v.two_min_m,
        "two_max_m": v.two_max_m,
        "two_across_maxabs_m": v.two_across_maxabs_m,
        "ratio_min": v.ratio_min,
        "ratio_max": v.ratio_max,
    }
    assert len(s.differences()) == 2 and s.table().count("\n") == 3
    fig, axes = plt.subplots(3)
    s.plot(axes, ("2.18", "2.21"))
    assert len(axes[0].lines) == 4 and len(axes[-1].lines) == 3  # three curves + zero line; two ratios + limit
    assert axes[1].get_title() == "P = 56 mm (as fig 2.21)"
    plt.close(fig)


def test_out_of_plane(ax):
    b = tw.out_of_plane(D, 0.0, 1.0, n=41, n_bvp=5)
    assert all(isinstance(c, tw.TwoPlaneDeflection) for c in (b.two, b.single, b.bvp))
    assert b.two.tip == pytest.approx(tw.tip_displacement(D), rel=1e-9)
    assert np.all(b.single.w == 0)
    assert b.tip_direction_deg == pytest.approx(math.degrees(math.atan2(b.two.tip[1], b.two.tip[0])))
    assert b.to_record() == {"tip_direction_off_load_deg": b.tip_direction_deg}
    assert set(b.two.to_record()) == {"x_m", "v_m", "w_m", "slope", "curvature_1_per_m"}
    b.plot_along(ax)
    assert len(ax.lines) == 5
    b.plot_end_view(ax)
    assert "off the load line" in str(b)


def test_characteristic_curves(ax):
    c = tw.characteristic_curves(D, 1.0, np.linspace(1 * MM, 60 * MM, 120))
    assert c.matches_chapter2()
    assert [(k.reading, k.model) for k in c.curves] == [
        ("thesis", "single"),
        ("thesis", "two"),
        ("physical", "single"),
        ("physical", "two"),
    ]
    assert c.curve("physical", "two").tip_m.shape == (120, 2)
    z = c.zones()
    assert [q.key for q in z] == ["single_thesis", "two_thesis", "single_physical", "two_physical"]
    assert z[2].monotonic and not z[0].monotonic and z[0].unfavourable_mm and len(z[0].depth) >= 1
    zones = c.to_record()["characteristic_zones"]
    assert list(zones) == [q.key for q in z]
    assert zones["single_thesis"] == {
        "unfavourable_mm": list(z[0].unfavourable_mm),
        "favourable_mm": list(z[0].favourable_mm),
        "depth": list(z[0].depth),
        "monotonic": False,
    }
    assert len(str(c).splitlines()) == 4
    c.plot(ax)
    assert len(ax.lines) == 4
    assert tw.characteristic_curves(D.replace(pitch=math.inf)).lengths[-1] == D.length


def test_frequency_sweep_and_pitch_frequencies(ax):
    s = tw.frequency_sweep(D, M, 0.0, 2, pitch_mm=[30.0, 56.0, 2000.0], band_phases=[0.0, 1.0])
    assert s.two.shape == (3, 2) and s.band.shape == (2, 2) and np.array_equal(s.band_mm, [30.0, 2000.0])
    assert s.two[1] == pytest.approx(tw.natural_frequencies(D, M, 2), rel=1e-12)
    geo, harm = s.many_turn
    assert harm[0] < geo[0]
    rec = s.to_record()
    assert set(rec) == {"frequency_sweep", "many_turn_limits_Hz"}
    s.plot(ax, 0.0)
    assert "many-turn limits" in str(s)
    p = tw.pitch_frequencies(D, M, (56, 80))
    assert p.two[0] == pytest.approx(s.two[1], rel=1e-12)
    assert set(p.to_record()["frequencies_by_pitch_Hz"]) == {"56", "80"}
    assert p.differences()[0][:3] == ("first natural frequency, P = 56 mm", p.single[0][0], p.two[0][0])


def test_phase_ranges_and_receptance(ax, check):
    r = tw.phase_ranges(D, M, check.f_ritz[0], n=8)
    assert r.Kd_single.size == 8 and r.f1_single.size == 4
    assert r.Kd_two.min() < r.Kd_two.max() < r.Kd_single.min()
    assert "(22.5 deg steps)" in str(r) and set(r.to_record()) == {
        "Kd_range_over_phase_N_per_m",
        "single_plane_f1_range_over_phase_Hz",
    }
    h = tw.receptance(D, M, 0.0, check.f_chapter3[1], n=40)
    assert h.frequencies_Hz[-1] == 3000.0 and h.two.shape == (40, 2)
    assert tw.receptance(D, M, 0.0, 3000.0, n=3).frequencies_Hz[-1] == 3750.0
    h.plot(ax, check.f_ritz, check.f_chapter3)
    assert str(h).startswith("static limits [m/N]: two-plane ")


def test_single_plane_error_summaries(ax):
    ratios = np.array([1.0001, 1.1, 2.0, 10.0])
    e = tw.SinglePlaneError(
        D,
        np.array([20.0, 96.0, 2000.0]),
        np.linspace(0.0, np.pi, 3),
        np.array([[-0.7, -0.6, -0.7], [-0.5, -0.4, -0.5], [-0.005, -0.2, 0.0]]),
        ratios,
        np.array([1e-5, 0.005, 0.05, 0.5]),
        np.array([1e-5, 0.02, 0.2, 0.9]),
    )
    h = e.holds_to
    assert 1.1 < h.static_1pct < 2.0 and 1.0001 < h.f1_1pct < 1.1
    assert h.static_1pct < h.static_10pct and h.f1_1pct < h.f1_10pct
    assert e.untwisted_share.within_1pct == pytest.approx(2 / 3) and e.untwisted_share.within_10pct == pytest.approx(
        2 / 3
    )
    rec = e.to_record()
    assert rec["single_plane_holds_to_anisotropy"] == {
        "static_1pct": h.static_1pct,
        "static_10pct": h.static_10pct,
        "f1_1pct": h.f1_1pct,
        "f1_10pct": h.f1_10pct,
    }
    assert rec["untwisted_phase_share_within"] == {"1pct": pytest.approx(2 / 3), "10pct": pytest.approx(2 / 3)}
    text = e.table(-0.7, 0.96)
    assert "tip deflection -70.00 %, f1 +96.00 %" in text and "-70.00 % .. -40.00 %" in text
    e.plot_anisotropy(ax)
    fig, ax2 = plt.subplots()
    e.plot_map(ax2)
    assert len(fig.axes) == 2  # the colour bar
    plt.close(fig)


def test_orbit_reruns(ax):
    pair = lumped.model_pair(D, 326.54, f1_single_Hz=440.22, f1_two_Hz=224.44)
    sets = [("thesis Table 4.1", "thesis Table 4.1", dict(alpha=200.0, k=129.9e3, omega_n=2000.0))]
    sets += [(n, n, pair.model(n).orbit_fields()) for n in lumped.MODELS]
    runs_ = orbit.orbit_reruns(
        [(n, lab, orbit.OrbitParams(rpm=100.0, force=0.2, **s), 6.5e-3) for n, lab, s in sets], 2.0
    )
    assert [c.name for c in runs_.cases] == ["thesis Table 4.1", "single-plane", "two-plane"]
    two = runs_.case("two-plane")
    assert two.params.alpha == pair.two.alpha and two.metrics.bounded and two.metrics.lobes == 3
    assert runs_.case("single-plane").metrics.max_r < two.metrics.max_r < 1.0  # the softer drill swings further
    rec = runs_.to_record()["orbit"]
    assert rec["two-plane"]["params"]["alpha"] == pair.two.alpha and set(rec["two-plane"]["metrics"]) == {
        "max_r",
        "contact_fraction",
        "bounded",
        "oversize_m",
        "ron_mz_m",
        "lobes",
        "lobe_amplitude_m",
        "offset_m",
    }
    rows = runs_.differences()
    assert rows[0] == ("orbit: largest excursion r/delta", runs_.cases[1].metrics.max_r, two.metrics.max_r,
                       runs_.cases[0].metrics.max_r, "")  # fmt: skip
    runs_.plot(ax, "two-plane")
    assert len(ax.lines) == 4 and max(line.get_linewidth() for line in ax.lines) == 1.6
    assert len(runs_.table().splitlines()) == 4


def test_mode_shapes_plot(ax):
    ms2 = tw.mode_shapes(D, M, 4)
    ms1 = tw.mode_shapes(D, M, 2, coupling=False)
    fig, axes = plt.subplots(2, 2, squeeze=False)
    ms2.plot_modes(axes, ms1)
    assert len(axes[0, 0].lines) == 4 and len(axes[1, 1].lines) == 3  # no single-plane mode 4
    assert axes[1, 0].get_xlabel() == "x [mm]"
    plt.close(fig)
    assert len(ms2.tip_table().splitlines()) == 4 and ms2.tip_table().startswith("mode 1: ")
    rec = ms2.to_record()
    assert np.array_equal(rec["cross_fraction"], ms2.cross_fraction) and rec["v"].shape == ms2.v.shape


def test_describe_twist():
    assert tw.describe_twist(D).startswith("beta = 112.1997 rad/m, beta L = 10.7712 rad (3.429 half turns)")
