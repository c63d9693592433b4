"""Chapter 2's result objects: phase extremes, critical lengths and the studies that tabulate and plot."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from drillcore import Drill, static
from drillcore.params import MM

D = Drill()


def test_phase_extremes_is_a_typed_result():
    e = static.phase_extremes(D.replace(pitch=80 * MM))
    pmax, pmin, dmax, dmin = e.phase_of_largest, e.phase_of_smallest, e.largest, e.smallest
    assert abs(dmax) > abs(dmin) and e.ratio == dmax / dmin
    assert e.phases_deg == pytest.approx((math.degrees(pmax), math.degrees(pmin)), rel=1e-15)
    assert e.to_record() == {"phases_deg": list(e.phases_deg), "deflections_m": [dmax, dmin]}
    with pytest.raises(AttributeError):
        e.largest = 0.0  # frozen


def test_phase_readings_shift_by_a_quarter_turn():
    e = static.PhaseExtremes(math.radians(24.0), math.radians(114.0), -2.0, -1.0)
    readings = static.studies.phase_readings(e)
    assert [r[0] for r in readings] == [
        "2.5-phase-max",
        "2.5-phase-min",
        "2.5-phase-max-shifted",
        "2.5-phase-min-shifted",
    ]
    assert [r[1] for r in readings] == pytest.approx([24.0, 114.0, 114.0, 24.0], abs=1e-12)
    assert [r[2] for r in readings] == [0, 1, 0, 1]


def test_critical_lengths_record_and_none():
    Ls = np.linspace(0.2 * MM, 1.15 * D.pitch, 400)
    cl = static.critical_lengths(D, Ls, "thesis")
    xmx, xmn = cl.lengths_max, cl.lengths_min
    assert cl.to_record() == {"unfavourable": (xmx / MM).tolist(), "favourable": (xmn / MM).tolist()}
    assert "unfavourable L" in cl.table(D.pitch)
    empty = static.CriticalLengths.none()
    fields = (empty.lengths_max, empty.deflection_max, empty.lengths_min, empty.deflection_min)
    assert all(a.size == 0 for a in fields) and empty.to_record() == {"unfavourable": [], "favourable": []}


def test_characteristic_study_reproduces_the_monotonic_flags():
    st = static.studies.characteristic_study(D)
    assert st.monotonic == {"thesis": False, "acute": False, "physical": True}
    assert st.critical.lengths_max.size >= 1
    assert st.to_record()["characteristic_monotonic"] == st.monotonic
    flat = static.studies.characteristic_study(D.replace(pitch=math.inf))
    assert flat.critical.lengths_max.size == 0 and flat.lengths.size == 200


def test_phase_study_holds_both_routes_and_its_extremes():
    d = D.replace(pitch=64 * MM)
    st = static.studies.phase_study(d)
    assert st.tips == pytest.approx(static.tip_deflection_vs_phase(d, st.phases), rel=1e-15)
    assert st.bvp_tips == pytest.approx([static.tip_deflection(d, p) for p in st.bvp_phases], rel=1e-6)
    assert st.extremes == static.phase_extremes(d)
    assert "64" in static.studies.phase_table({64: st})
    studies = {p: static.studies.phase_study(D.replace(pitch=p * MM), n=31) for p in (48, 64, 80)}
    assert static.studies.range_grows(studies)


def test_convergence_and_fluted_inertia_checks():
    c = static.studies.quadrature_convergence(D)
    assert c.quadrature[-1][2] < 1e-12  # the default panels are converged (to round-off)
    assert c.bvp[-1][1] < 1e-8 and "BVP tol" in c.table()
    f = static.studies.fluted_inertia_check(D.Izz, D.Iyy)
    assert f.rotation_agrees and f.sums_agree
    assert f.to_record()[3] == pytest.approx(1.5 * (D.Izz + D.Iyy) * np.eye(2), rel=1e-12, abs=1e-25)


def test_deflection_curve_scales_and_plots_itself():
    c = static.deflection_curve(D, 0.0, n=41)
    assert c.scale("deflection") == (1 / MM, "deflection y [mm]")
    assert c.scale("slope")[0] == 1.0
    tiny = static.deflection_curve(D, 0.0, force=1e-3, n=11)
    assert tiny.scale()[1] == "deflection y [µm]"
    fig, ax = plt.subplots()
    (line,) = c.plot(ax, "curvature", 2.0, "--")
    assert np.array_equal(line.get_ydata(), c.curvature * 2.0) and line.get_linestyle() == "--"
    with pytest.raises(ValueError, match="quantity"):
        c.plot(ax, "moment")
    plt.close(fig)


def test_plot_deflection_study_draws_both_routes_and_the_strips():
    fig, ax = plt.subplots()
    c = static.studies.plot_deflection_study(ax, D, 0.0, compare_strips=True)
    assert c.tip == pytest.approx(static.tip_deflection(D), rel=1e-9)
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert labels[:4] == [
        "twist drill — quadrature",
        "solve_bvp (eq 2.16)",
        "strip, I = Izz (horizontal)",
        "strip, I = Iyy (vertical)",
    ]
    assert len(ax.get_lines()) == 4 + int(D.length / (D.pitch / 2))  # and the half-pitch lines
    plt.close(fig)
