"""drillcore.fluted's ch10 study: a Drill -> the sections compared, the torsion tests predicted, chapter 4
redone, the orbits and holes, the speed regimes and the surviving claims, each tested as a result (its fields,
its record, its table, its figure), the claims on hand-built cases."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from drillcore import fluted, torsion
from drillcore.fluted import (
    Chapter4Table,
    LumpedColumn,
    OrbitHoles,
    OrbitSet,
    SpeedEdge,
    SpeedRegimes,
    SpeedRegimeTable,
)
from drillcore.lumped import LumpedParameters
from drillcore.params import MM, THESIS_DRILL, Drill
from drillcore.repro import ch10_claims


@pytest.fixture(scope="module")
def sections():
    return fluted.compare_sections(THESIS_DRILL, fluted.FLUTES)


@pytest.fixture(scope="module")
def c4(sections):
    return fluted.chapter4_table(sections, torsion.measured_kt(13.0), 0.0, 0.2, 0.04e-3)


def test_the_study_takes_a_drill_with_its_material():
    """The ch10 study reads geometry, material (E, nu, density) and point angle off one Drill."""
    d = Drill.from_thesis_units(80.0, -45.0, 10.0, 1.5, 200.0, nu=0.28, density_kg_per_m3=8000.0, point_angle_deg=130.0)
    s = fluted.compare_sections(d, ("straight-lip",))
    assert s.base is d and s.strip.section.kind == "strip" and s.strip.material == d.material
    lip = s.drill("straight-lip")
    assert lip.drill.section.kind == "straight-lip" and lip.drill.material == d.material
    assert lip.mass_per_length == pytest.approx(8000.0 * lip.properties.area, rel=1e-15)
    assert lip.equivalent_density == pytest.approx(8000.0 * lip.properties.area / (10e-3 * 1.5e-3), rel=1e-15)
    geom = dict(lip.properties.geometry)
    assert geom["point_angle"] == pytest.approx(math.radians(130.0), rel=1e-12) and geom[
        "helix_angle"
    ] == pytest.approx(math.atan(math.pi * 10.0 / 45.0), rel=1e-12)
    assert "G = 78.125 GPa" in s.table().splitlines()[1]  # 200 / 2.56
    with pytest.raises(ValueError, match="drill must be a drillcore.Drill"):
        fluted.compare_sections("13 mm")


def test_compare_sections_is_section_drill(sections):
    assert sections.names == ("strip", "circular", "straight-lip") and sections.flutes == fluted.FLUTES
    circ = fluted.section_drill("circular")
    assert sections.drill("circular").drill == circ.drill
    rec = sections.to_record()
    assert rec["circular"]["J_m4"] == circ.properties.J and rec["strip"]["principal_angle_deg"] == 0.0
    assert rec["strip"]["J_m4"] == torsion.rect_torsion_constant(13e-3, 2e-3)
    assert rec["straight-lip"]["principal_angle_deg"] == pytest.approx(24.8, abs=0.1)
    flags = ch10_claims.run_flags(sections)
    assert flags == {s: ch10_claims.section_flags(fluted.section_drill(s)) for s in fluted.FLUTES}
    assert flags["circular"].startswith("-p Izz_m4 2.5") and "-p density_kg_per_m3 19570" in flags["circular"]
    other = fluted.compare_sections(Drill.from_thesis_units(pitch_mm=45.0, diameter_mm=10.0, web_mm=1.5), ("circular",))
    assert ch10_claims.run_flags(other)["circular"].startswith(
        "-p diameter_mm 10 -p web_mm 1.5 -p pitch_mm 45 -p Izz_m4"
    )
    lines = sections.table().splitlines()
    assert lines[1].startswith("helix angle psi = 36.10 deg, point angle 118.0 deg, G = 80.769 GPa")
    assert lines[3].startswith("strip ") and lines[4].startswith("circular ") and "quadratic triangles" in lines[-1]


def test_plot_sections_one_panel_each(sections):
    fig, axs = plt.subplots(1, 3)
    sections.plot_sections(axs)
    assert axs[0].get_title().startswith("strip: I_min 8e-12") and axs[1].get_title().startswith("circular:")
    assert axs[2].get_xlim() == pytest.approx((-1.25 * 6.5, 1.25 * 6.5))
    plt.close(fig)


def test_compare_torsion_tests_brackets_the_prediction():
    kt = fluted.compare_torsion_tests(THESIS_DRILL, fluted.FLUTES)
    ref = fluted.predict_torsion_tests()
    assert [r.kt_predicted for r in kt.small_twist.rows] == [r.kt_predicted for r in ref.rows]
    for hi, lo, sv in zip(kt.small_twist.rows, kt.helical.rows, kt.none.rows):
        assert sv.kt_predicted < lo.kt_predicted < hi.kt_predicted
    rec = kt.to_record()
    assert set(rec) == {"kt_table", "kt_exponents", "kt_strip_13mm"} and len(rec["kt_table"]) == 8
    assert rec["kt_table"][0]["kt_none"] == kt.none.rows[0].kt_predicted
    assert rec["kt_exponents"]["circular"] == pytest.approx(3.3149, abs=1e-4)
    assert kt.test_length_13mm == 101.0 and len(kt.ratios()) == 16 and len(kt.strip_ratios()) == 3
    assert kt.strip_13mm() == pytest.approx(133.078, rel=1e-5)
    assert kt.table().splitlines()[-1].startswith("the 13 x 2 mm strip at L = 101 mm")
    assert fluted.compare_torsion_tests(THESIS_DRILL, ("circular",), 120.0).test_length_13mm == 120.0
    fig, axs = plt.subplots(1, 2)
    kt.plot(axs)
    assert axs[1].get_ylabel() == "predicted / measured (small-twist)" and len(axs[0].get_legend().texts) == 5
    plt.close(fig)


def test_chapter4_table_is_chapter4_parameters(sections, c4):
    assert [(c.section, c.model) for c in c4.columns] == [(s, m) for s in sections.names for m in fluted.MODELS]
    ref = fluted.chapter4_parameters(sections.drill("circular"), torsion.measured_kt(13.0), "two-plane")
    got = c4.get("circular", "two-plane")
    assert got.lumped == ref and got.model == "two-plane" and got.name == "circular, two-plane"
    assert got.to_record() == {
        **{k: v for k, v in ref.to_record().items() if k != "model"},
        "f0": 0.2 / (ref.k * 0.04e-3),
    }
    assert got.to_record()["Kt_Nm_per_rad"] == torsion.measured_kt(13.0)
    assert c4.to_record()["strip"]["single-plane"]["alpha"] == pytest.approx(207.07, abs=0.01)
    lines = c4.table("thesis", {"4.43": 37.1, "4.44": 7.6e6, "4.45": 2000.0, "4.46": 200.0, "4.47": 130.0})
    assert lines.splitlines()[3].split()[:5] == ["K_w", "[N/mm]", "7600.0000", "(4.44)", "7691.6"]
    assert lines.splitlines()[-1].startswith("F/(k delta), F = 0.2 N") and c4.radius == pytest.approx(6.5e-3)
    sets = c4.orbit_sets()
    assert [s.name for s in sets][:2] == ["strip, single-plane", "strip, two-plane"]
    assert (sets[2].color, sets[2].linestyle, sets[3].linestyle) == ("C1", "-", "--")
    with pytest.raises(ValueError, match="no column"):
        c4.get("strip", "three-plane")
    fig, ax = plt.subplots()
    c4.plot_ratios(ax)
    assert [t.get_text() for t in ax.get_xticklabels()] == ["K_d", "omega_n", "alpha", "k", "F/(k delta)"]
    plt.close(fig)


def test_orbit_holes_and_their_figure():
    t41 = OrbitSet("Table 4.1", 200.0, 129.9e3, 2000.0, 6.5e-3)
    stiff = OrbitSet("stiff", 20.0, 1.0e6, 5600.0, 6.5e-3, "C1", "--")
    holes = fluted.orbit_holes((t41, stiff), 100.0, (0.2, 3.0), 1.0, 2.0)
    ref = fluted.orbit_hole(t41.params(rpm=100.0, force=0.2, lam=1.0), 6.5e-3)
    assert holes.metrics("Table 4.1", 0.2).to_record() == ref.to_record()
    assert holes.metrics("Table 4.1", 3.0).contact_fraction > 0 and holes.metrics("stiff", 0.2).lobes == 3
    assert list(holes.to_record()) == [
        "Table 4.1 | F = 0.2 N",
        "Table 4.1 | F = 3 N",
        "stiff | F = 0.2 N",
        "stiff | F = 3 N",
    ]
    assert (
        holes.table({"Table 4.1": "thesis drill, T4.1"}).splitlines()[1].startswith("thesis drill, T4.1          0.20")
    )
    with pytest.raises(ValueError, match="no hole"):
        holes.metrics("stiff", 1.0)
    fig, axs = plt.subplots(1, 2)
    holes.plot(axs)
    assert [t.get_text() for t in axs[0].get_legend().texts] == ["Table 4.1", "stiff"]
    assert axs[1].get_yscale() == "symlog"
    plt.close(fig)


def _edge(rpm, below, above, half=10.0):
    return SpeedEdge(rpm, rpm - half, rpm + half, below, above)


def _regimes(windows, last, sensitive=()):
    """Speed regimes from 100 to 25000 rpm: intermittent, the unbounded ``windows`` and ``sensitive`` bands
    ((lo, hi) pairs), free above ``last`` (nan: free everywhere)."""
    if math.isnan(last):
        return SpeedRegimes(np.array([100.0, 25000.0]), ("free", "free"), np.array([0, 0]), ())
    edges = []
    for cls, bands in (("unbounded", windows), ("sensitive", sensitive)):
        for lo, hi in bands:
            edges += [_edge(lo, "intermittent", cls), _edge(hi, cls, "intermittent")]
    if last < 25000.0:
        edges.append(_edge(last, "intermittent", "free"))
    top = "free" if last < 25000.0 else "intermittent"
    edges = tuple(sorted(edges, key=lambda e: e.rpm))
    return SpeedRegimes(np.array([100.0, 25000.0]), ("intermittent", top), np.array([3, 3]), edges)


def test_speed_regime_table_records_and_prints():
    a = _regimes(((6500.0, 9100.0),), 14700.0, sensitive=((3000.0, 3400.0),))
    t = SpeedRegimeTable(("a", "b"), (a, _regimes((), math.nan)))
    assert t.get("b").unbounded == () and a.sensitive == ((3000.0, 3400.0),)
    rec = t.to_record()
    assert rec["a"]["unbounded_rpm"] == [[6500.0, 9100.0]] and rec["a"]["last_contact_rpm"] == 14700.0
    assert rec["a"]["sensitive_rpm"] == [[3000.0, 3400.0]] and len(rec["a"]["edges"]) == 5
    assert rec["b"]["unbounded_rpm"] == [] and math.isnan(rec["b"]["last_contact_rpm"])
    lines = t.table({"a": "thesis drill, T4.1"}).splitlines()
    # each edge as its bracket: the middle, and the half-bracket 10 rounded up to two digits
    # the sensitive zone as the swept speeds enclosing it (its own edges are fuzzy)
    assert lines[1].split() == ["thesis", "drill,", "T4.1", "6500±10-9100±10", "within", "100-25000", "14700±10"]
    assert lines[2].split()[1:] == ["none", "none", "never"] and a.sensitive_cells == (100.0, 25000.0)
    assert a.class_at(3200.0) == "sensitive" and a.class_at(3005.0) == "boundary" and a.class_at(20000.0) == "free"


def test_speed_regime_table_runs_speed_regimes():
    s = OrbitSet("Table 4.1", 200.0, 129.9e3, 2000.0, 6.5e-3)
    speeds = np.array([100.0, 8000.0, 25000.0])
    t = fluted.speed_regime_table((s,), speeds, boundary_steps=1)
    ref = fluted.speed_regimes(s.params(force=1.0), speeds, boundary_steps=1, radius=6.5e-3)
    assert t.get("Table 4.1").unbounded == ref.unbounded and t.get("Table 4.1").contact == ref.contact


def _column(section, model, Kd, alpha):
    lp = LumpedParameters(model, 326.5, Kd, alpha * Kd, alpha, 1e5, 2000.0, 6.5e-3)
    return LumpedColumn(section, lp, 0.05)


def test_surviving_claims_count_the_real_section_cases():
    cols = (
        _column("strip", "single-plane", 37145.0, 207.0),
        _column("circular", "single-plane", 38000.0, 60.0),  # K_d within 10 %
        _column("circular", "two-plane", 120000.0, 195.0),  # alpha within 10 %
    )
    c4 = Chapter4Table(cols, ("strip", "circular"), 326.5, 0.2, 6.5e-3)

    def hole(lobes, contact, amp):
        return fluted.OrbitHole(None, None, 0.1, 0.5, contact, True, lobes, amp, 2 * amp, 2 * amp, amp, 0.0)

    sets = [OrbitSet(n, 1.0, 1.0, 1.0, 1.0) for n in ("Table 4.1", "circular, single-plane", "circular, two-plane")]
    holes = OrbitHoles(
        tuple(sets),
        (0.2, 3.0),
        (
            (sets[0], 0.2, hole(3, 0.0, 2e-8)),
            (sets[0], 3.0, hole(3, 0.6, 4e-6)),
            (sets[1], 0.2, hole(3, 0.0, 1e-9)),
            (sets[1], 3.0, hole(3, 0.0, 1e-8)),
            (sets[2], 0.2, hole(2, 0.0, 4e-9)),
            (sets[2], 3.0, hole(3, 0.1, 1e-8)),
        ),
    )
    regimes = SpeedRegimeTable(
        tuple(s.name for s in sets),
        (_regimes(((6500.0, 9100.0),), 14700.0), _regimes((), math.nan), _regimes(((7500.0, 20000.0),), 25000.0)),
    )

    class Kt:  # the two methods surviving_claims reads
        def ratios(self):
            return [0.4, 0.9, 1.5, 2.5]

        def strip_ratios(self):
            return [0.08, 0.2, 0.41]

    claims = ch10_claims.surviving_claims(holes, regimes, c4, Kt())
    got = {c.text: (c.thesis_parameters, c.real_section_cases, c.n_cases) for c in claims.claims}
    assert got == {
        "three-lobed hole at the fig 4.6 case (sections 4.6.1, 4.6.4)": (True, 1, 2),
        "the drill reaches the wall at F = 3 N (end of the figs 4.6-4.29 sweep)": (True, 1, 2),
        "an unbounded (whirl) window near 7000-9000 rpm at F = 1 N (our chapter 4, section 4.6.6)": (True, 1, 2),
        "no wall contact at 18000 rpm and above (section 4.6.6.3)": (True, 1, 2),
        "K_d = 37.1 N/mm within 10 % (eq 4.43)": (True, 1, 2),
        "alpha = 200 within 10 % (Table 4.1)": (True, 1, 2),
        "(implied) the bending section explains the measured K_t (0.5-2)": (False, 2, 4),
    }
    assert claims.lobe_amplitude_ratio == pytest.approx((0.05, 0.2))
    rec = claims.to_record()["claim_counts"]
    assert rec["10-Kd-within-10-percent"] == {"thesis_parameters": True, "real_section_cases": 1, "n_cases": 2}
    records = {c.key: c for c in claims.records()}
    assert len(records) == 7 and not records["10-Kd-within-10-percent"].holds
    assert (
        records["10-section-explains-Kt"].evidence
        == "with Table 4.1 / the strip fails; on the real section 2 of 4 cases"
    )
    assert claims.table().splitlines()[1].endswith("the 13 mm strip: 0.080 (G J/L) to 0.410 (small-twist)")


def test_web_sweep_figure():
    sw = fluted.web_sweep(13.0 * MM, [0.1, 0.2], ("circular",), mesh_size=0.08)
    fig, axs = plt.subplots(1, 4)
    sw.plot_properties(axs, 2.0 / 13.0)
    assert [ax.get_ylabel() for ax in axs] == ["A [mm^2]", "I_min [m^4]", "I_max [m^4]", "J [m^4]"]
    assert [t.get_text() for t in axs[0].get_legend().texts] == ["strip", "circular"]
    plt.close(fig)
