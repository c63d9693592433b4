"""drillcore.fluted: the two-flute section by FE against closed forms, its limits, the K_t table, the Drill."""

import math

import numpy as np
import pytest
import shapely
import shapely.affinity

from drillcore import Drill, fluted, torsion
from drillcore import twisted as tw
from drillcore.params import MM, THESIS_DRILL

D, B = 13.0e-3, 2.0e-3


@pytest.fixture(scope="module")
def circ():
    return fluted.section_properties(D, B)


@pytest.fixture(scope="module")
def lip():
    return fluted.section_properties(
        D, B, "straight-lip", point_angle=math.radians(118.0), helix_angle=fluted.THESIS_HELIX_ANGLE
    )


@pytest.fixture(scope="module")
def rect():
    # a finer mesh (elements <= 0.02 D = 0.26 mm, 8 across the 2 mm) than the sections' default
    return fluted.polygon_properties(shapely.box(-D / 2, -B / 2, D / 2, B / 2), mesh_size=0.02)


# --- the FE path against closed forms ------------------------------------------------------------


def test_rectangle_inertias_and_torsion_constant(rect):
    assert rect.area == pytest.approx(D * B, rel=1e-12)
    assert rect.I_min == pytest.approx(D * B**3 / 12, rel=1e-4)
    assert rect.I_max == pytest.approx(B * D**3 / 12, rel=1e-4)
    assert rect.principal_angle == pytest.approx(0.0, abs=1e-9)
    assert rect.J == pytest.approx(torsion.rect_torsion_constant(D, B), rel=1e-4)


def test_pretwist_on_the_rectangle_is_the_strips(rect):
    """One pre-twist stiffening (drillcore.torsion.pretwist_stiffening): the FE rectangle's mesh moments give the
    D x b strip's closed form (small-twist) and its Gauss quadrature (helical-fibre)."""
    for model in ("small-twist", "helical-fibre"):
        assert torsion.pretwist_stiffening(THESIS_DRILL, model, moments=rect.moments) == pytest.approx(
            torsion.pretwist_stiffening(THESIS_DRILL, model), rel=1e-8
        )
    assert torsion.pretwist_stiffening(THESIS_DRILL.replace(pitch=math.inf), moments=rect.moments) == 0.0
    assert torsion.pretwist_stiffening(THESIS_DRILL, "none", moments=rect.moments) == 0.0
    with pytest.raises(ValueError, match="model"):
        torsion.pretwist_stiffening(THESIS_DRILL, "exact", moments=rect.moments)


def test_disc_torsion_constant():
    # a 4 x 80-gon; the FE is exact to the polygon, whose J is below the circle's by ~ 2 x its area deficit
    disc = shapely.Point(0, 0).buffer(D / 2, quad_segs=80)
    r = fluted.polygon_properties(disc)
    deficit = 1.0 - disc.area / (math.pi * D**2 / 4)
    assert r.J == pytest.approx(math.pi * D**4 / 32, rel=3 * deficit)
    assert r.J == pytest.approx(math.pi * D**4 / 32, rel=2e-4)
    assert r.I_min == pytest.approx(math.pi * D**4 / 64, rel=2e-4)
    assert r.I_max == pytest.approx(r.I_min, rel=1e-9)


@pytest.mark.parametrize("flute", fluted.FLUTES)
def test_mesh_convergence(flute, circ, lip):
    coarse = {"circular": circ, "straight-lip": lip}[flute]
    fine = fluted.section_properties(D, B, flute, mesh_size=0.7 * fluted.DEFAULT_MESH_SIZE)
    assert fine.n_elements > coarse.n_elements
    assert fine.J == pytest.approx(coarse.J, rel=1e-3)
    assert fine.I_min == pytest.approx(coarse.I_min, rel=1e-3)
    assert fine.area == pytest.approx(coarse.area, rel=1e-3)


# --- the sections -------------------------------------------------------------------------------


def test_thirteen_by_two_values(circ, lip):
    # the rough estimate for the circular flutes: I ~ 2e-10, 1.1e-9, J ~ 2.5e-10 m^4
    assert 2.0e-10 < circ.I_min < 3.0e-10 and 1.0e-9 < circ.I_max < 1.25e-9 and 2.0e-10 < circ.J < 2.8e-10
    strip = Drill()
    for s in (circ, lip):
        assert s.I_min > 10 * strip.Izz and s.I_max > 2 * strip.Iyy
        assert s.J > 4 * torsion.rect_torsion_constant(D, B)
        assert s.area < math.pi * D**2 / 4 and s.I_max < math.pi * D**4 / 64 and s.I_polar < math.pi * D**4 / 32
    assert lip.area < circ.area and lip.J < circ.J


def test_semicircular_rule():
    rf, c = fluted.semicircular_flute(D, B)
    assert c - rf == pytest.approx(B / 2, rel=1e-12)  # tangent to the web line
    assert c**2 + rf**2 == pytest.approx((D / 2) ** 2, rel=1e-12)  # meets the rim at the ends of a diameter
    assert rf == pytest.approx(4.069e-3, rel=1e-3)


@pytest.mark.parametrize("flute", fluted.FLUTES)
def test_point_symmetry(flute, circ, lip):
    s = {"circular": circ, "straight-lip": lip}[flute]
    turned = shapely.affinity.rotate(s.polygon, 180.0, origin=(0, 0))
    assert s.polygon.symmetric_difference(turned).area < 1e-9 * s.area
    assert np.hypot(*s.centroid) < 1e-9 * D
    # product of inertia vanishes in the principal axes
    a = s.principal_angle
    c, si = math.cos(a), math.sin(a)
    ixy_p = (s.Iyy - s.Ixx) * si * c - s.Ixy * (c * c - si * si)
    assert abs(ixy_p) < 1e-9 * s.I_max
    I_u = s.Ixx * c * c - 2 * s.Ixy * si * c + s.Iyy * si * si
    assert I_u == pytest.approx(s.I_min, rel=1e-9)


def test_principal_angles(circ, lip):
    assert circ.principal_angle == pytest.approx(0.0, abs=1e-9)
    assert abs(circ.Ixy) < 1e-9 * circ.I_max
    # the straight-lip section is symmetric about the flute bisector: angle = k x_o (module docstring, step 4)
    R, w = D / 2, B / 2
    k = math.tan(fluted.THESIS_HELIX_ANGLE) / (R * math.tan(math.radians(59.0)))
    assert lip.principal_angle == pytest.approx(k * math.sqrt(R**2 - w**2), rel=1e-6)


def test_web_to_diameter_limit():
    disc_J = math.pi * D**4 / 32
    for flute in fluted.FLUTES:
        s = fluted.section_properties(D, 0.999 * D, flute)
        assert s.J == pytest.approx(disc_J, rel=5e-4)
        assert s.I_min == pytest.approx(math.pi * D**4 / 64, rel=5e-4)
    Js = [fluted.section_properties(D, r * D).J for r in (0.3, 0.6)]
    assert B / D < 0.3 and fluted.section_properties(D, B).J < Js[0] < Js[1] < disc_J


def test_zero_helix_is_the_strip():
    s = fluted.section_properties(D, B, "straight-lip", helix_angle=0.0)
    assert s.principal_angle == pytest.approx(0.0, abs=1e-9)
    # the D x b strip with ends rounded to the rim
    assert s.I_min == pytest.approx(D * B**3 / 12, rel=0.01)
    assert s.J == pytest.approx(torsion.rect_torsion_constant(D, B), rel=0.01)


def test_scaling_and_cache(circ):
    s2 = fluted.section_properties(2 * D, 2 * B)
    assert s2.J == pytest.approx(16 * circ.J, rel=1e-9)
    assert s2.area == pytest.approx(4 * circ.area, rel=1e-9)
    assert fluted.section_properties(D, B) == circ


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(diameter=D, web=D), "web"),
        (dict(diameter=D, web=1.2 * D), "web"),
        (dict(diameter=D, web=0.0), "web"),
        (dict(diameter=D, web=-1e-3), "web"),
        (dict(diameter=-D, web=B), "diameter"),
        (dict(diameter=D, web=B, flute="elliptic"), "flute"),
        (dict(diameter=D, web=B, flute="circular", flute_radius=1e-3), "flute_radius"),
        (dict(diameter=D, web=B, flute="circular", point_angle=2.0), "geometry"),
        (dict(diameter=D, web=B, flute="straight-lip", helix_angle=1.5), "helix_angle"),
        (dict(diameter=D, web=B, flute="straight-lip", helix_angle=-0.1), "helix_angle"),
        (dict(diameter=D, web=B, flute="straight-lip", point_angle=math.pi), "point_angle"),
        (dict(diameter=D, web=B, mesh_size=0.0), "mesh_size"),
    ],
)
def test_bad_geometry(kwargs, name):
    with pytest.raises(ValueError, match=name):
        fluted.section_properties(**kwargs)


def test_plot(circ, lip):
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2)
    circ.plot(axs[0])
    lip.plot(axs[1])
    assert axs[1].lines
    plt.close(fig)


# --- the measured stiffness, predicted, and the Drill ---------------------------------------------


def test_kt_table():
    tab = fluted.predict_torsion_tests()
    assert len(tab.rows) == 8 and len(tab.for_flute("circular")) == 4
    meas = {t.diameter_mm: t.stiffness for t in torsion.TORSION_TESTS if t.direction == "cutting"}
    for r in tab.rows:
        assert r.kt_measured == meas[r.diameter_mm]
        assert r.test_length_mm == fluted.DIN338_FLUTE_LENGTH_MM[r.diameter_mm]
        assert np.isfinite(r.ratio) and r.ratio > 0
        assert r.kt_predicted == pytest.approx(r.kt_saint_venant + r.kt_pretwist, rel=1e-12)
        assert r.at_length(2 * r.test_length_mm) == pytest.approx(r.kt_predicted / 2, rel=1e-12)
        assert r.matching_length_mm == pytest.approx(r.test_length_mm * r.ratio, rel=1e-12)
    # the 13 mm row is G J / L of the 13 x 2 mm section over its DIN 338 flute length
    r13 = [r for r in tab.for_flute("circular") if r.diameter_mm == 13.0][0]
    G = torsion.shear_modulus(210e9, 0.3)
    assert r13.kt_saint_venant == pytest.approx(G * fluted.section_properties(D, B).J / 0.101, rel=1e-12)
    assert r13.pitch_mm == pytest.approx(56.0, rel=1e-9)
    assert np.isfinite(tab.exponent("straight-lip")) and tab.exponent("circular", "measured") == pytest.approx(
        torsion.power_law_fit(list(meas), list(meas.values())).exponent, rel=1e-12
    )
    sv = fluted.predict_torsion_tests(flutes=("circular",), pretwist="none", test_length_mm=100.0)
    assert all(r.kt_pretwist == 0.0 and r.test_length_mm == 100.0 for r in sv.rows)


def test_drill_from_section(circ, lip):
    d = fluted.drill_from_section(13.0, 2.0, 96.0, 56.0)
    assert isinstance(d, Drill)
    assert d.Izz == pytest.approx(circ.I_min, rel=1e-12) and d.Iyy == pytest.approx(circ.I_max, rel=1e-12)
    assert (d.diameter, d.length, d.pitch, d.web) == pytest.approx((13 * MM, 96 * MM, 56 * MM, 2 * MM), rel=1e-12)
    d2 = fluted.drill_from_section(13.0, 2.0, 96.0, 56.0, flute="straight-lip")  # helix from the pitch
    assert d2.Izz == pytest.approx(lip.I_min, rel=1e-12) and d2.Iyy == pytest.approx(lip.I_max, rel=1e-12)
    with pytest.raises(ValueError, match="web"):
        fluted.drill_from_section(13.0, 13.0, 96.0, 56.0)


# --- downstream: a section as the drill of chapters 2-4 --------------------------------------------


def test_section_drill_takes_a_drill():
    own = Drill.from_thesis_units(80.0, 45.0, 10.0, 1.5)
    sd = fluted.section_drill("circular", own)
    assert sd.drill.diameter == pytest.approx(10e-3) and sd.drill.pitch == pytest.approx(45e-3)
    assert sd.drill.section.kind == "circular" and sd.drill.section.J == sd.properties.J
    assert sd.drill.section.area == sd.properties.area and sd.drill.material == own.material
    # SI inside, the same drills as the thesis-unit constructors give
    assert fluted.section_drill("strip", own).drill == own
    lip = fluted.drill_from_section(10.0, 1.5, 80.0, 45.0, flute="straight-lip")
    assert fluted.section_drill("straight-lip", own).drill == lip
    with pytest.raises(ValueError, match="drill must be a drillcore.Drill"):
        fluted.section_drill("circular", 13.0)


def test_section_drill_and_its_mass():
    strip = fluted.section_drill("strip")
    assert strip.drill.is_close(Drill()) and strip.properties is None
    assert strip.mass_per_length == pytest.approx(Drill().mass_per_length(), rel=1e-12)
    for s in fluted.FLUTES:
        sd = fluted.section_drill(s)
        assert sd.drill.Izz == sd.properties.I_min and sd.drill.Iyy == sd.properties.I_max
        assert sd.mass_per_length == pytest.approx(7850.0 * sd.properties.area, rel=1e-12)
        # a strip drill with this section's inertias and the equivalent density has this mass per length
        as_strip = Drill(E=sd.drill.E, Izz=sd.drill.Izz, Iyy=sd.drill.Iyy).replace(density=sd.equivalent_density)
        assert as_strip.mass_per_length() == pytest.approx(sd.mass_per_length, rel=1e-12)
    lip = fluted.section_drill("straight-lip")
    assert lip.properties.geometry == (
        ("helix_angle", pytest.approx(fluted.THESIS_HELIX_ANGLE, rel=1e-12)),
        ("point_angle", pytest.approx(math.radians(118.0), rel=1e-12)),
    )
    with pytest.raises(ValueError, match="section must be one of"):
        fluted.section_drill("square")


def test_chapter4_parameters():
    strip = fluted.section_drill("strip")
    one = fluted.chapter4_parameters(strip, 326.54)
    assert one.Kd / 1e3 == pytest.approx(37.1457, rel=1e-4)  # eq 4.43
    assert one.alpha == pytest.approx(207.06, rel=1e-4)  # eq 4.46
    two = fluted.chapter4_parameters(strip, 326.54, "two-plane")
    assert two.Kd == pytest.approx(1.0 / tw.tip_displacement(Drill(), method="closed")[0], rel=1e-6)
    circ = fluted.section_drill("circular")
    c1 = fluted.chapter4_parameters(circ, 326.54)
    # K_w = K_t/r^2 - K_d, alpha = K_w/K_d (eqs 4.6, 4.26); the fluted drill is ~10 x stiffer laterally
    assert c1.Kw == pytest.approx(326.54 / 6.5e-3**2 - c1.Kd, rel=1e-12)
    assert c1.alpha == pytest.approx(c1.Kw / c1.Kd, rel=1e-12)
    assert 8 < c1.Kd / one.Kd < 12 and c1.alpha < 25
    # the mass is the fluted area's (7850 kg/m^3 x A = 0.5088 kg/m, not the strip's 0.2041)
    assert c1.omega_n_source.endswith("m = 0.50882 kg/m") and one.omega_n_source.endswith("m = 0.2041 kg/m")
    with pytest.raises(ValueError, match="model must be one of"):
        fluted.chapter4_parameters(circ, 326.54, "three-plane")
    with pytest.raises(ValueError, match="K_w"):
        fluted.chapter4_parameters(circ, 1.0)


def test_orbit_hole_of_the_fig_4_6_case():
    from drillcore.orbit import OrbitParams

    fig46 = OrbitParams(force=0.2)  # Table 4.1, fig 4.6
    h = fluted.orbit_hole(fig46, 6.5e-3)
    assert h.f0 == pytest.approx(0.2 / (129.9e3 * 0.04e-3), rel=1e-12) and h.params == fig46
    assert h.bounded and h.contact_fraction == 0.0 and h.lobes == 3
    assert 0 < h.oversize_m < h.ron_mz_m < 1e-7
    assert h.result.tau_end == pytest.approx(2 * fig46.tau_per_rev)
    rec = h.to_record()
    assert set(rec) == {
        "f0",
        "max_r",
        "contact_fraction",
        "bounded",
        "lobes",
        "oversize_m",
        "ron_mz_m",
        "ron_lsc_m",
    } | {
        "lobe_amplitude_m",
        "offset_m",
    }
    stiff = fluted.orbit_hole(fig46.replace(alpha=20.0, k=1.0e6, omega_n=5600.0), 6.5e-3)
    assert stiff.lobes == 3 and stiff.lobe_amplitude_m < 0.1 * h.lobe_amplitude_m
    gone = fluted.orbit_hole(OrbitParams(rpm=9000.0, force=1.0), 6.5e-3, revolutions=50.0)  # leaves the hole
    assert not gone.bounded and gone.max_r > 1.0  # its hole: the last full revolution before it left


def test_web_sweep():
    sw = fluted.web_sweep(D, [0.1, 0.3], ("circular",))
    assert sw.sections == ("strip", "circular") and set(sw.to_record()) == {"web_ratio", "strip", "circular"}
    strip, circ = sw.curve("strip"), sw.curve("circular")
    assert strip.I_min[0] == pytest.approx(D * (0.1 * D) ** 3 / 12, rel=1e-12)
    assert strip.J[1] == pytest.approx(torsion.rect_torsion_constant(D, 0.3 * D), rel=1e-12)
    assert circ.J[0] < circ.J[1]
    assert circ.J[1] == pytest.approx(fluted.section_properties(D, 0.3 * D).J, rel=1e-12)
    assert sw.to_record()["circular"]["J"] is circ.J
    assert sw.table().splitlines()[0].split() == ["web/D", "strip", "J", "circular", "J"]
    assert sw.table().splitlines()[2].startswith(" 0.300 ")
    with pytest.raises(ValueError, match="section must be one of"):
        sw.curve("straight-lip")
    with pytest.raises(ValueError, match="web_ratios"):
        fluted.web_sweep(D, [0.0, 1.2])


def test_speed_regimes_find_the_whirl_window_and_the_last_contact():
    """Table 4.1 at F = 1 N: the unbounded window of chapter 4 (bounded at 6000 and 10000 rpm, unbounded at
    7000-9000) and no contact at 18000 rpm and above; a stiff drill (the real section's k) never touches."""
    from drillcore.orbit import OrbitParams

    speeds = np.geomspace(100.0, 25000.0, 16)
    g = fluted.speed_regimes(OrbitParams(force=1.0), speeds, boundary_steps=4)
    ((lo, hi),) = g.unbounded
    assert 6000 < lo < 7000 and 9000 < hi < 10000
    assert 10000 < g.last_contact_rpm < 18000
    for e in g.edges:  # each edge bisected 4 times inside its cell: a bracket of 1/16 of the cell
        k = np.searchsorted(speeds, e.rpm) - 1
        assert speeds[k] <= e.lo < e.rpm < e.hi <= speeds[k + 1]
        assert e.hi - e.lo == pytest.approx((speeds[k + 1] - speeds[k]) / 16, rel=1e-12)
    stiff = fluted.speed_regimes(OrbitParams(force=1.0, k=1.0e6, alpha=20.0, omega_n=5600.0), speeds, 2)
    assert stiff.unbounded == () and math.isnan(stiff.last_contact_rpm) and set(stiff.contact) == {"free"}
