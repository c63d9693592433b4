"""The coupled two-plane model of the pre-twisted drill (drillcore.twisted): limits, routes, convergence."""

import math

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from drillcore import Drill, modal, static
from drillcore import twisted as tw
from drillcore.twisted import frames, statics

THESIS = Drill()
M_STRIP = THESIS.mass_per_length()
BETA_L = np.array([1.87510407, 4.69409113, 7.85475744, 10.99554073])  # uniform clamped-free roots


def uniform_Hz(drill, I, m, n):
    """Uniform clamped-free cantilever frequencies [Hz]: (beta_n L)^2 sqrt(E I / (m L^4)) / (2 pi)."""
    return modal.cantilever_beta_L(n) ** 2 * np.sqrt(drill.E * I / (m * drill.length**4)) / (2 * np.pi)


def rot(t):
    return np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])


# --- statics: limits ----------------------------------------------------------------
def test_uniform_cantilever_roots():
    """The roots the two-plane limits use are modal's (one implementation, no twisted copy)."""
    assert np.allclose(modal.cantilever_beta_L(4), BETA_L, rtol=0, atol=5e-9)
    assert not hasattr(tw, "uniform_cantilever_roots")


@pytest.mark.parametrize("method", ["quad", "bvp", "closed"])
@pytest.mark.parametrize("theta_deg", [0.0, 30.0, 90.0, 127.0])
def test_untwisted_strip_is_the_rotated_uniform_cantilever(method, theta_deg):
    """Zero twist: u = R diag(L^3/3EIzz, L^3/3EIyy) R^T F exactly: the sign of the cross term."""
    d = THESIS.replace(pitch=math.inf)
    th = np.radians(theta_deg)
    C0 = np.diag([d.length**3 / (3 * d.E * d.Izz), d.length**3 / (3 * d.E * d.Iyy)])
    want = (rot(th) @ C0 @ rot(th).T) @ np.array([2.5, 0.0])
    got = tw.tip_displacement(d, th, 2.5, method=method)
    assert np.allclose(got, want, rtol=1e-8, atol=1e-10 * abs(want[0]))
    if 0 < theta_deg < 90:
        assert got[1] > 0  # the tip moves towards the weak (thin) direction, e1 -> e2


def test_untwisted_uncoupled_values_are_eq_2_9_in_each_plane():
    d = THESIS.replace(pitch=math.inf)
    u0 = tw.tip_displacement(d, 0.0)
    u90 = tw.tip_displacement(d, np.pi / 2)
    assert u0[0] == pytest.approx(-static.cantilever_tip_deflection(1.0, d.length, d.E, d.Izz), rel=1e-13)
    assert u90[0] == pytest.approx(-static.cantilever_tip_deflection(1.0, d.length, d.E, d.Iyy), rel=1e-13)
    assert abs(u0[1]) < 1e-15 * u0[0] and abs(u90[1]) < 1e-15 * u0[0]


@pytest.mark.parametrize("pitch_mm", [20.0, 56.0, 300.0, -41.0])
def test_square_section_is_independent_of_pitch(pitch_mm):
    I = 50e-12
    d = THESIS.replace(Izz=I, Iyy=I, pitch=pitch_mm * 1e-3)
    want = d.length**3 / (3 * d.E * I)
    for ph in (0.0, 0.7, 2.0):
        for method in ("quad", "bvp", "closed"):
            u = tw.tip_displacement(d, ph, method=method)
            assert u[0] == pytest.approx(want, rel=1e-9)
            assert abs(u[1]) < 1e-9 * want


@pytest.mark.parametrize("pitch_mm", [32.0, 56.0, 80.0, -64.0])
@pytest.mark.parametrize("phase_deg", [0.0, 45.0, 72.0, 135.0])
def test_dropping_the_product_term_is_chapter_2_exactly(pitch_mm, phase_deg):
    d = THESIS.replace(pitch=pitch_mm * 1e-3)
    ph = np.radians(phase_deg)
    u = tw.tip_displacement(d, ph, 1.0, coupling=False)
    assert u[0] == pytest.approx(-static.tip_deflection(d, ph, 1.0), rel=1e-13)
    assert u[1] == 0.0
    # a load turned by psi is chapter 2 at phase Phi - psi
    u2 = tw.tip_displacement(d, ph, 3.0, load_angle=0.4, coupling=False)
    assert u2[0] == pytest.approx(-static.tip_deflection(d, ph - 0.4, 3.0), rel=1e-13)


@pytest.mark.parametrize("pitch_mm, phase_deg", [(56.0, 0.0), (32.0, 72.0)])
def test_dropping_the_product_term_in_the_bvp_route_is_chapter_2s_bvp(pitch_mm, phase_deg):
    d = THESIS.replace(pitch=pitch_mm * 1e-3)
    ph = np.radians(phase_deg)
    ub = tw.tip_displacement(d, ph, 1.0, coupling=False, method="bvp")
    assert ub[0] == pytest.approx(-static.tip_deflection(d, ph, 1.0, method="bvp"), rel=1e-7)
    assert ub[0] == pytest.approx(-static.tip_deflection(d, ph, 1.0), rel=1e-9)
    assert abs(ub[1]) < 1e-12 * ub[0]


def test_vs_phase_switch_matches_chapter_2_vectorised():
    phases = np.linspace(0, np.pi, 37)
    u = tw.tip_displacement_vs_phase(THESIS, phases, coupling=False)
    assert u.shape == (37, 2)
    assert np.allclose(u[:, 0], -static.tip_deflection_vs_phase(THESIS, phases), rtol=1e-13, atol=0)
    assert np.all(u[:, 1] == 0)


# --- statics: routes, symmetry, convergence ----------------------------------------------
@pytest.mark.parametrize("pitch_mm", [32.0, 56.0, 80.0, 1000.0, -56.0])
def test_three_static_routes_agree(pitch_mm):
    d = THESIS.replace(pitch=pitch_mm * 1e-3)
    for ph in (0.0, 0.9, 2.4):
        q = tw.tip_displacement(d, ph, 1.0)
        b = tw.tip_displacement(d, ph, 1.0, method="bvp")
        c = tw.tip_displacement(d, ph, 1.0, method="closed")
        assert np.allclose(q, c, rtol=1e-12, atol=1e-13 * q[0])
        assert np.allclose(b, c, rtol=1e-7, atol=1e-8 * q[0])


def test_closed_form_small_twist_series_is_continuous():
    """The series branch (|2 beta L| < 0.5) and the closed form meet."""
    L = THESIS.length
    for z in (0.3, 0.5, 0.8):
        a, b = statics.moment_integral(z / L, L, series=True), statics.moment_integral(z / L, L, series=False)
        assert abs(a - b) < 1e-13 * L**3
    assert statics.moment_integral(1e-12, L) == pytest.approx(L**3 / 3, rel=1e-10)


def test_quadrature_converges_to_the_closed_form():
    d = THESIS
    L = d.length
    exact = tw.compliance_matrix(d, 0.3, method="closed")
    from drillcore.numerics import gauss_legendre

    errs = []
    for n_panels in (1, 2, 4, 8):
        x, w = gauss_legendre(0.0, L, n_panels, order=8)
        a11, _, a12 = frames.compliance_density(d, x, 0.3, True)
        wt = w * (L - x) ** 2 / d.E
        errs.append(abs(np.sum(wt * a12) - exact[0, 1]) / abs(exact[0, 1]))
    assert errs[0] > errs[1] > errs[2] > errs[3]
    assert errs[1] / errs[2] > 100 and errs[3] < 1e-12  # spectral: I^-1 is a trigonometric polynomial
    assert np.allclose(tw.compliance_matrix(d, 0.3), exact, rtol=1e-13, atol=1e-13 * exact[0, 0])


def test_compliance_is_symmetric_positive_and_turns_with_the_root():
    C0 = tw.compliance_matrix(THESIS, 0.0)
    assert C0[0, 1] == C0[1, 0]
    assert np.all(np.linalg.eigvalsh(C0) > 0)
    for ph in (0.5, 1.3, 2.9):
        assert np.allclose(
            tw.compliance_matrix(THESIS, ph), rot(ph) @ C0 @ rot(ph).T, rtol=1e-12, atol=1e-13 * C0[0, 0]
        )


@pytest.mark.parametrize("psi", [0.3, np.pi / 2, 2.0])
def test_load_angle_projects_the_compliance_matrix(psi):
    ph = 0.8
    C = tw.compliance_matrix(THESIS, ph)
    e, ep = np.array([np.cos(psi), np.sin(psi)]), np.array([-np.sin(psi), np.cos(psi)])
    u = tw.tip_displacement(THESIS, ph, 2.0, load_angle=psi)
    assert u[0] == pytest.approx(2.0 * e @ C @ e, rel=1e-12)
    assert u[1] == pytest.approx(2.0 * ep @ C @ e, rel=1e-10)


def test_maxwell_reciprocity_by_the_bvp_route():
    """Cross response to a load along e1 == e1 response to a load along e2 (solved independently)."""
    ph = 0.6
    a = tw.tip_displacement(THESIS, ph, 1.0, 0.0, method="bvp")[1]  # e2 . u(e1 load)
    b = -tw.tip_displacement(THESIS, ph, 1.0, np.pi / 2, method="bvp")[1]  # e1 . u(e2 load)
    assert a == pytest.approx(b, rel=1e-7)


def test_single_plane_model_is_stiffer_everywhere():
    """n^T I^-1 n >= 1/(n^T I n): the restrained (single-plane) drill is always the stiffer."""
    phases = np.linspace(0, np.pi, 91)
    for pitch_mm in (32.0, 56.0, 80.0):
        d = THESIS.replace(pitch=pitch_mm * 1e-3)
        two = tw.tip_displacement_vs_phase(d, phases)
        one = tw.tip_displacement_vs_phase(d, phases, coupling=False)
        assert np.all(two[:, 0] > one[:, 0])


def test_handedness_flips_only_the_cross_component():
    ph = 0.0
    r = tw.tip_displacement(THESIS, ph)
    l = tw.tip_displacement(THESIS.replace(pitch=-THESIS.pitch), -ph)
    assert l[0] == pytest.approx(r[0], rel=1e-13)
    assert l[1] == pytest.approx(-r[1], rel=1e-12)
    assert abs(r[1]) > 0.05 * r[0]  # the thesis drill does move across the load


def test_any_consistent_unit_system():
    """mm, N, MPa: lengths scale by 1e3, the results are the same displacement in mm."""
    d = THESIS
    mm = Drill(diameter=13.0, length=96.0, pitch=56.0, web=2.0, E=210e3, Izz=8.0, Iyy=357.0)
    assert np.allclose(tw.tip_displacement(mm, 0.4), 1e3 * tw.tip_displacement(d, 0.4), rtol=1e-12)
    assert np.allclose(tw.tip_displacement(mm, 0.4, method="bvp"), 1e3 * tw.tip_displacement(d, 0.4), rtol=1e-7)
    # mass per length in t/mm (N s^2/mm^2 per mm): 1 kg/m = 1e-6 t/mm
    f_mm = tw.natural_frequencies(mm, 1e-6 * M_STRIP, 2)
    assert np.allclose(f_mm, tw.natural_frequencies(d, M_STRIP, 2), rtol=1e-10)


def test_deflection_curves_agree_and_end_at_the_tip():
    for coupling in (True, False):
        q = tw.deflection_curve(THESIS, 0.5, 1.0, coupling=coupling, n=97)
        b = tw.deflection_curve(THESIS, 0.5, 1.0, coupling=coupling, n=97, method="bvp")
        tip = tw.tip_displacement(THESIS, 0.5, 1.0, coupling=coupling)
        assert np.allclose(q.tip, tip, rtol=1e-12, atol=1e-14)
        scale = abs(q.v).max()
        assert np.abs(q.v - b.v).max() < 1e-7 * scale and np.abs(q.w - b.w).max() < 1e-7 * scale
        assert np.abs(q.slope - b.slope).max() < 1e-6 * np.abs(q.slope).max()
    c = tw.deflection_curve(THESIS, 0.5, 1.0, coupling=False, n=97)
    s = static.deflection_curve(THESIS, 0.5, 1.0, n=97)
    assert np.allclose(c.v, -s.deflection, rtol=1e-12, atol=1e-18)


def test_fe_static_solution_converges_to_the_quadrature():
    """K u = f with the FE stiffness (the full tensor at Gauss points) against the exact integral.

    This is the sign check of the FE coupling term: a wrong sign of I_12 in
    K would give a cross component of the wrong sign, not a small error.
    """
    d = THESIS
    exact = tw.tip_displacement(d, 0.3)
    errs = []
    for ne in (24, 48, 96):
        K, M, _ = tw.fe_matrices(d, 0.3, True, ne)
        f = np.zeros(K.shape[0])
        f[-4] = 1.0
        u = spla.spsolve(K, f) * frames.displacement_scale(d)
        got = np.array([u[-4], u[-2]])
        errs.append(np.abs(got - exact).max() / abs(exact[0]))
        assert np.sign(got[1]) == np.sign(exact[1])
    assert errs[0] > errs[1] > errs[2]
    assert errs[1] / errs[2] > 10  # O(h^4): ~16 on halving
    assert errs[2] < 1e-4


# --- vibration ------------------------------------------------------------------------
@pytest.mark.parametrize("method, rtol", [("fe", 5e-6), ("ritz", 1e-10)])
def test_untwisted_frequencies_are_both_uniform_planes(method, rtol):
    d = THESIS.replace(pitch=math.inf)
    want = np.sort(np.r_[uniform_Hz(d, d.Izz, M_STRIP, 4), uniform_Hz(d, d.Iyy, M_STRIP, 4)])[:5]
    got = tw.natural_frequencies(d, M_STRIP, 5, method=method)
    assert np.allclose(got, want, rtol=rtol)
    assert np.all(got >= want * (1 - 1e-12))  # Rayleigh-Ritz bounds from above
    one = tw.natural_frequencies(d, M_STRIP, 3, coupling=False)
    assert np.allclose(one, uniform_Hz(d, d.Izz, M_STRIP, 3), rtol=1e-6)


def test_square_section_frequencies_are_pitch_independent_and_double():
    I = 50e-12
    for pitch in (0.03, 0.056, -0.1):
        d = THESIS.replace(Izz=I, Iyy=I, pitch=pitch)
        want = np.repeat(uniform_Hz(d, I, M_STRIP, 2), 2)
        assert np.allclose(tw.natural_frequencies(d, M_STRIP, 4), want, rtol=1e-6)
        assert np.allclose(tw.natural_frequencies(d, M_STRIP, 4, method="ritz"), want, rtol=1e-10)


def test_shooting_route_matches_fe_and_ritz_on_the_thesis_drill():
    sh = tw.natural_frequencies(THESIS, M_STRIP, 4, method="shooting")
    ri = tw.natural_frequencies(THESIS, M_STRIP, 4, method="ritz")
    fe = tw.natural_frequencies(THESIS, M_STRIP, 4)
    assert np.allclose(ri, sh, rtol=1e-9)
    assert np.allclose(fe, sh, rtol=2e-5)
    assert np.all(fe >= sh * (1 - 1e-7))  # Rayleigh-Ritz: FE from above


def test_shooting_route_matches_fe_single_plane():
    sh = tw.natural_frequencies(THESIS, M_STRIP, 2, coupling=False, method="shooting")
    fe = tw.natural_frequencies(THESIS, M_STRIP, 2, coupling=False)
    assert np.allclose(fe, sh, rtol=2e-5)


def test_shooting_isotropic_and_untwisted_limits():
    d = THESIS.replace(Izz=50e-12, Iyy=50e-12)
    want = np.repeat(uniform_Hz(d, 50e-12, M_STRIP, 1), 2)
    assert np.allclose(tw.natural_frequencies(d, M_STRIP, 2, method="shooting"), want, rtol=1e-9)
    u = THESIS.replace(pitch=math.inf)
    want = np.sort(np.r_[uniform_Hz(u, u.Izz, M_STRIP, 2), uniform_Hz(u, u.Iyy, M_STRIP, 1)])
    assert np.allclose(tw.natural_frequencies(u, M_STRIP, 3, method="shooting"), want, rtol=1e-9)


def test_fe_converges_at_fourth_order():
    ref = tw.natural_frequencies(THESIS, M_STRIP, 2, method="ritz")
    errs = [tw.natural_frequencies(THESIS, M_STRIP, 2, n_elements=ne)[0] / ref[0] - 1 for ne in (48, 96, 192)]
    assert all(e > 0 for e in errs)  # upper bounds
    assert 8 < errs[0] / errs[1] < 24 and 12 < errs[1] / errs[2] < 24
    default = tw.natural_frequencies(THESIS, M_STRIP, 4)
    assert np.allclose(default, tw.natural_frequencies(THESIS, M_STRIP, 4, method="ritz"), rtol=1e-5)


def test_fe_single_plane_converges():
    ref = tw.natural_frequencies(THESIS, M_STRIP, 1, coupling=False, n_elements=384)[0]
    errs = [
        tw.natural_frequencies(THESIS, M_STRIP, 1, coupling=False, n_elements=ne)[0] / ref - 1 for ne in (48, 96, 192)
    ]
    assert errs[0] > errs[1] > errs[2] > 0
    assert errs[1] / errs[2] > 8


def test_ritz_converges_spectrally():
    ref = tw.natural_frequencies(THESIS, M_STRIP, 4, method="ritz", n_terms=60)
    e16 = np.abs(tw.natural_frequencies(THESIS, M_STRIP, 4, method="ritz", n_terms=16) / ref - 1).max()
    e24 = np.abs(tw.natural_frequencies(THESIS, M_STRIP, 4, method="ritz", n_terms=24) / ref - 1).max()
    e32 = np.abs(tw.natural_frequencies(THESIS, M_STRIP, 4, method="ritz", n_terms=32) / ref - 1).max()
    assert e16 > 1e4 * e32 and e24 > e32 and e32 < 1e-11


def test_coupled_frequencies_do_not_depend_on_phase_but_single_plane_ones_do():
    f0 = tw.natural_frequencies(THESIS, M_STRIP, 4)
    for ph in (0.4, 1.2, 2.5):
        assert np.allclose(tw.natural_frequencies(THESIS, M_STRIP, 4, phase=ph), f0, rtol=1e-9)
    s = [tw.natural_frequencies(THESIS, M_STRIP, 1, phase=ph, coupling=False)[0] for ph in (0.0, np.pi / 4)]
    assert abs(s[1] / s[0] - 1) > 0.05


def test_two_plane_fundamental_lies_between_the_uniform_weak_and_strong_strips():
    f1 = tw.natural_frequencies(THESIS, M_STRIP, 1)[0]
    lo, hi = uniform_Hz(THESIS, THESIS.Izz, M_STRIP, 1)[0], uniform_Hz(THESIS, THESIS.Iyy, M_STRIP, 1)[0]
    assert lo < f1 < hi
    assert f1 < tw.natural_frequencies(THESIS, M_STRIP, 1, coupling=False)[0]


def test_mode_shapes_planes():
    u = THESIS.replace(pitch=math.inf)
    m0 = tw.mode_shapes(u, M_STRIP, 3, phase=0.0)
    assert np.abs(m0.w[0]).max() < 1e-8 and m0.v[0, -1] == pytest.approx(1.0)
    m90 = tw.mode_shapes(u, M_STRIP, 1, phase=np.pi / 2)
    assert np.abs(m90.v[0]).max() < 1e-8 and m90.w[0, -1] == pytest.approx(1.0)
    single = tw.mode_shapes(THESIS, M_STRIP, 2, coupling=False)
    assert np.all(single.w == 0)
    coupled = tw.mode_shapes(THESIS, M_STRIP, 4)
    assert np.allclose(coupled.frequencies, tw.natural_frequencies(THESIS, M_STRIP, 4), rtol=1e-12)
    assert np.all(coupled.cross_fraction > 0.05)  # every mode moves in both planes
    assert np.allclose(np.hypot(coupled.v, coupled.w).max(axis=1), 1.0)
    # the fundamental mode looks like the static deflection under a tip load along its tip motion
    tip_dir = np.arctan2(coupled.w[0, -1], coupled.v[0, -1])
    c = tw.deflection_curve(THESIS, 0.0, 1.0, load_angle=tip_dir, coupling=True, n=coupled.x.size)
    ux = np.cos(tip_dir) * c.v - np.sin(tip_dir) * c.w
    uy = np.sin(tip_dir) * c.v + np.cos(tip_dir) * c.w
    corr = (ux @ coupled.v[0] + uy @ coupled.w[0]) / np.sqrt(
        (ux @ ux + uy @ uy) * (coupled.v[0] @ coupled.v[0] + coupled.w[0] @ coupled.w[0])
    )
    assert corr > 0.95


def test_receptance_static_limit_and_resonance():
    H = tw.tip_receptance(THESIS, M_STRIP, [0.0])
    assert np.allclose(H[0], tw.tip_displacement(THESIS, 0.0), rtol=2e-5, atol=1e-6 * H[0, 0])
    f1 = tw.natural_frequencies(THESIS, M_STRIP, 1)[0]
    near = tw.tip_receptance(THESIS, M_STRIP, [f1 * (1 - 1e-4)])
    assert abs(near[0, 0]) > 100 * abs(H[0, 0])
    Hs = tw.tip_receptance(THESIS, M_STRIP, [0.0], coupling=False)
    assert Hs[0, 0] == pytest.approx(-static.tip_deflection(THESIS, 0.0), rel=2e-5) and Hs[0, 1] == 0
    damped = tw.tip_receptance(THESIS, M_STRIP, [f1], loss_factor=0.02)
    assert np.iscomplexobj(damped) and np.isfinite(damped).all()


def test_lateral_stiffness_definitions():
    k_along = tw.lateral_stiffness(THESIS)
    k_mag = tw.lateral_stiffness(THESIS, definition="magnitude")
    u = tw.tip_displacement(THESIS)
    assert k_along == pytest.approx(1 / u[0]) and k_mag == pytest.approx(1 / np.hypot(*u))
    assert tw.lateral_stiffness(THESIS, coupling=False) == pytest.approx(1 / abs(static.tip_deflection(THESIS)))


def test_characteristic_curve_switch():
    Ls = np.linspace(5e-3, 56e-3, 6)
    one = tw.characteristic_tip_displacement(THESIS, Ls, coupling=False)
    assert np.allclose(one[:, 0], -static.characteristic_tip_deflection(THESIS, Ls), rtol=1e-13)
    two = tw.characteristic_tip_displacement(THESIS, Ls)
    assert two.shape == (6, 2) and np.all(two[:, 0] > one[:, 0])


# --- bad input -------------------------------------------------------------------------
@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: tw.tip_displacement(THESIS, float("nan")), "phase"),
        (lambda: tw.tip_displacement(THESIS, 0.0, "x"), "force"),
        (lambda: tw.tip_displacement(THESIS, 0.0, 1.0, float("inf")), "load_angle"),
        (lambda: tw.tip_displacement(THESIS, coupling="no"), "coupling"),
        (lambda: tw.tip_displacement(THESIS, method="fem"), "method"),
        (lambda: tw.tip_displacement(THESIS, coupling=False, method="closed"), "coupling"),
        (lambda: tw.tip_displacement("drill"), "drill"),
        (lambda: tw.natural_frequencies(THESIS, -1.0), "mass_per_length"),
        (lambda: tw.natural_frequencies(THESIS, M_STRIP, 0), "n_modes"),
        (lambda: tw.natural_frequencies(THESIS, M_STRIP, 2.5), "n_modes"),
        (lambda: tw.natural_frequencies(THESIS, M_STRIP, 2, n_elements=0), "n_elements"),
        (lambda: tw.natural_frequencies(THESIS, M_STRIP, 2, method="sweep"), "method"),
        (lambda: tw.natural_frequencies(THESIS, M_STRIP, 2, coupling=False, method="ritz"), "coupling"),
        (lambda: tw.tip_receptance(THESIS, M_STRIP, [-1.0]), "frequencies_Hz"),
        (lambda: tw.tip_receptance(THESIS, M_STRIP, [1.0], loss_factor=-0.1), "loss_factor"),
        (lambda: tw.lateral_stiffness(THESIS, definition="mean"), "definition"),
        (lambda: tw.tip_displacement_vs_phase(THESIS, [0.0, np.nan]), "phases"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


@pytest.mark.parametrize("pitch_mm, phase_deg", [(56.0, 0.0), (32.0, 40.0), (80.0, 115.0)])
def test_dropping_the_product_term_reproduces_chapter_3(pitch_mm, phase_deg):
    """coupling=False is drillcore.modal's single-plane model (its exact-flexibility FE, to our mesh's 1e-6)."""
    d = THESIS.replace(pitch=pitch_mm * 1e-3)
    ph = np.radians(phase_deg)
    ours = tw.natural_frequencies(d, M_STRIP, 2, phase=ph, coupling=False)
    assert np.allclose(ours, modal.natural_frequencies(d, M_STRIP, 2, ph), rtol=3e-6)
