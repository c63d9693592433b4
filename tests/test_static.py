"""Static bending of the twisted cantilever (ch. 2): two routes, limits, thesis numbers, errors."""

import math

import numpy as np
import pytest

from drillcore import Drill, static
from drillcore.numerics import gauss_legendre
from drillcore.params import MM
from drillcore.repro import thesis

D = Drill()


@pytest.mark.parametrize("phase_deg", [0, 30, 45, 90, 135, 163])
@pytest.mark.parametrize("pitch_mm", [32, 56, 80, math.inf])
def test_quadrature_and_bvp_agree_to_1e6(phase_deg, pitch_mm):
    d = D.replace(pitch=pitch_mm * MM)
    q = static.tip_deflection(d, np.radians(phase_deg), method="quad")
    b = static.tip_deflection(d, np.radians(phase_deg), method="bvp")
    assert b == pytest.approx(q, rel=1e-6, abs=0)


def test_curves_of_both_routes_agree():
    q = static.deflection_curve(D, 0.4, n=97)
    b = static.deflection_curve(D, 0.4, n=97, method="bvp")
    scale = np.abs(q.deflection).max()
    assert np.abs(q.deflection - b.deflection).max() <= 1e-6 * scale
    assert np.abs(q.slope - b.slope).max() <= 1e-6 * np.abs(q.slope).max()
    assert q.tip == pytest.approx(static.tip_deflection(D, 0.4), rel=1e-12, abs=0)


def test_quadrature_is_converged():
    """Doubling the Gauss order changes the tip deflection by rounding only."""
    L = D.length
    ref = static.tip_deflection(D, 0.2)
    x, w = gauss_legendre(0.0, L, 4 * static.panel_count(D, 0.0, L), order=32)
    from drillcore.section import Izz_along

    fine = -1.0 / D.E * np.sum(w * (L - x) ** 2 / Izz_along(D, x, 0.2))
    assert ref == pytest.approx(fine, rel=1e-13, abs=0)


@pytest.mark.parametrize("I, phase", [(8e-12, 0.0), (357e-12, np.pi / 2)])
def test_untwisted_strip_is_the_uniform_cantilever(I, phase):
    s = D.replace(pitch=math.inf)
    expected = -(D.length**3) / (3 * D.E * I)
    assert static.tip_deflection(s, phase) == pytest.approx(expected, rel=1e-13, abs=0)
    c = static.deflection_curve(s, phase, n=51)
    x = c.x
    assert np.allclose(
        c.deflection, -(x**2) * (3 * D.length - x) / (6 * D.E * I), rtol=1e-12, atol=1e-15 * abs(expected)
    )
    assert np.allclose(
        static.uniform_cantilever_curve(1.0, x, D.length, D.E, I), c.deflection, rtol=1e-12, atol=1e-15 * abs(expected)
    )


def test_square_section_does_not_care_about_twist():
    sq = D.replace(Izz=100e-12, Iyy=100e-12)
    for p in (32e-3, 56e-3, math.inf):
        assert static.tip_deflection(sq.replace(pitch=p), 0.7) == pytest.approx(
            static.cantilever_tip_deflection(1.0, D.length, D.E, 100e-12), rel=1e-13, abs=0
        )
    with pytest.raises(ValueError, match="square section"):
        static.phase_extremes(sq)


def test_linear_in_force_and_period_pi_in_phase():
    assert static.tip_deflection(D, 0.3, force=2.5) == pytest.approx(
        2.5 * static.tip_deflection(D, 0.3), rel=1e-14, abs=0
    )
    assert static.tip_deflection(D, 0.3 + np.pi) == pytest.approx(static.tip_deflection(D, 0.3), rel=1e-12, abs=0)
    assert static.tip_deflection(D, 0.3, force=-1.0) > 0


def test_twist_drill_lies_between_the_two_strips():
    d = static.tip_deflection_vs_phase(D, np.linspace(0, np.pi, 37))
    assert np.all(d < static.cantilever_tip_deflection(1.0, D.length, D.E, D.Iyy))
    assert np.all(d > static.cantilever_tip_deflection(1.0, D.length, D.E, D.Izz))


def test_vectorised_phase_matches_scalar():
    ph = np.array([0.0, 0.5, 2.0])
    assert np.allclose(
        static.tip_deflection_vs_phase(D, ph), [static.tip_deflection(D, p) for p in ph], rtol=1e-13, atol=0
    )


@pytest.mark.parametrize(
    "nid, kw",
    [
        ("fig2.6", dict(phase=0)),
        ("fig2.7", dict(phase=45)),
        ("fig2.8", dict(phase=90)),
        ("fig2.9", dict(phase=135)),
        ("fig2.10", dict(phase=180)),
        ("fig2.12", dict(phase=0, length=112)),
        ("fig2.13", dict(phase=90, length=112, pitch=math.inf)),
        ("2.3a", dict(phase=0, pitch=math.inf)),
        ("2.3b", dict(phase=90, pitch=math.inf)),
    ],
)
def test_thesis_tip_deflections_to_1e4(nid, kw):
    """The thesis prints five digits: 0.01 % is its rounding."""
    d = D.replace(length=kw.get("length", 96) * MM, pitch=kw.get("pitch", 56) * MM)
    assert static.tip_deflection(d, np.radians(kw["phase"])) == pytest.approx(thesis.value(nid), rel=1e-4, abs=0)


@pytest.mark.parametrize("pitch_mm", [32, 56, 80])
def test_phase_extremes_match_a_brute_force_grid(pitch_mm):
    """The polished extremes against an independent grid evaluated with scipy's adaptive quad."""
    from scipy.integrate import quad

    d = D.replace(pitch=pitch_mm * MM)
    e = static.phase_extremes(d)
    pmax, pmin, dmax, dmin = e.phase_of_largest, e.phase_of_smallest, e.largest, e.smallest
    grid = np.radians(np.arange(0.0, 180.0, 0.5))
    b = d.beta
    mag = np.array(
        [
            quad(
                lambda x, p=p: (d.length - x) ** 2 / (d.Izz * np.cos(b * x + p) ** 2 + d.Iyy * np.sin(b * x + p) ** 2),
                0,
                d.length,
                limit=200,
                epsrel=1e-11,
            )[0]
            / d.E
            for p in grid
        ]
    )
    assert abs(np.degrees(pmax) - np.degrees(grid[np.argmax(mag)])) <= 0.5
    assert abs(np.degrees(pmin) - np.degrees(grid[np.argmin(mag)])) <= 0.5
    assert abs(dmax) >= mag.max() * (1 - 1e-12) and abs(dmax) == pytest.approx(mag.max(), rel=1e-4, abs=0)
    assert abs(dmin) <= mag.min() * (1 + 1e-12) and abs(dmin) == pytest.approx(mag.min(), rel=1e-4, abs=0)


def test_thesis_phase_claim_is_ours_shifted_by_90_degrees():
    """The thesis's 72/112 deg (P = 80 mm) are not our extremes, but are near them shifted by 90 deg."""
    pmax, pmin = static.phase_extremes(D.replace(pitch=80 * MM)).phases_deg
    assert abs(pmax - thesis.value("2.5-phase", 0)) > 45 and abs(pmin - thesis.value("2.5-phase", 1)) > 45
    assert abs((pmax - 90) % 180 - thesis.value("2.5-phase", 0)) < 5
    assert abs((pmin + 90) % 180 - thesis.value("2.5-phase", 1)) < 5


def test_eq217_G_and_its_sign():
    """G of eq 2.17 is beta (Iyy - Izz); entering with the printed + sign the tip moves by 2 %."""
    for p_mm, idx in ((48, 2), (52, 3), (56, 4), (60, 5), (64, 6), (80, 7)):
        G = static.eq217_G(D.replace(pitch=p_mm * MM))
        assert G == pytest.approx(0.5 * thesis.value("2.17-G", idx) * 1e-7, rel=1e-6, abs=0)
    G32 = static.eq217_G(D.replace(pitch=32 * MM))
    assert G32 == pytest.approx(
        10 * 0.5 * thesis.value("2.17-G", 1) * 1e-7, rel=1e-6, abs=0
    )  # decimal slip in the thesis
    assert static.eq217_tip_deflection(D, G_sign=-1.0) == pytest.approx(static.tip_deflection(D), rel=1e-10, abs=0)
    printed = static.eq217_tip_deflection(D, G_sign=+1.0)
    # independent route for the printed equation: integrate y3 = -(F/E)[G (L-x) sin 2bx - I]/I^2 (load down)
    # as an initial-value problem, shooting on y''(0) so that y''(L) = 0 (the problem is linear)
    from scipy.integrate import solve_ivp

    from drillcore.section import Izz_along

    G, L, E = static.eq217_G(D), D.length, D.E

    def f(x, u):
        return [u[1], u[2], -1.0 / E * (G * (L - x) * np.sin(2 * D.beta * x) - Izz_along(D, x)) / Izz_along(D, x) ** 2]

    ends = [solve_ivp(f, (0, L), [0, 0, c], rtol=1e-11, atol=1e-20, method="DOP853").y[:, -1] for c in (0.0, 1.0)]
    c = -ends[0][2] / (ends[1][2] - ends[0][2])
    tip = ends[0][0] + c * (ends[1][0] - ends[0][0])
    assert printed == pytest.approx(tip, rel=1e-7, abs=0)
    assert abs(printed / static.tip_deflection(D) - 1) > 0.01  # the printed sign moves the tip by 2 %


def test_characteristic_phase_readings():
    d = D.replace(length=80 * MM, pitch=80 * MM * 96 / 80)  # any length
    turn = (d.beta * d.length) % np.pi
    assert static.characteristic_phase(d, "thesis") == pytest.approx(turn, rel=1e-12, abs=0)
    assert static.characteristic_phase(d, "acute") == pytest.approx(min(turn, np.pi - turn), rel=1e-12, abs=0)
    assert static.characteristic_phase(d, "physical") == pytest.approx((-turn) % np.pi, rel=1e-12, abs=0)
    with pytest.raises(ValueError, match="definition"):
        static.characteristic_phase(d, "tip")


def test_physical_reading_is_monotonic_thesis_reading_has_transition_zones():
    Ls = np.linspace(1, 62, 611) * MM
    phys = np.abs(static.characteristic_tip_deflection(D, Ls, "physical"))
    assert np.all(np.diff(phys) > 0)
    th = np.abs(static.characteristic_tip_deflection(D, Ls, "thesis"))
    xmx, _, xmn, _ = static.local_extrema(Ls, th)
    cl = static.critical_lengths(D, Ls, "thesis")
    pmx, pmn = cl.lengths_max, cl.lengths_min
    assert np.allclose(pmx, xmx, rtol=0, atol=Ls[1] - Ls[0]) and np.allclose(pmn, xmn, rtol=0, atol=Ls[1] - Ls[0])
    # one zone just below half a pitch and one just below a pitch, as section 2.6 describes
    assert len(xmx) == 2 and len(xmn) == 2
    assert 0.9 < xmx[0] / (D.pitch / 2) < 1.0 < xmn[0] / (D.pitch / 2) < 1.15
    assert 0.95 < xmx[1] / D.pitch < 1.0 < xmn[1] / D.pitch < 1.1


@pytest.mark.parametrize(
    "kw, name",
    [
        (dict(phase=math.nan), "phase"),
        (dict(phase=math.inf), "phase"),
        (dict(force=math.nan), "force"),
        (dict(method="fem"), "method"),
    ],
)
def test_bad_arguments_raise(kw, name):
    with pytest.raises(ValueError, match=name):
        static.tip_deflection(D, **kw)


def test_bad_curve_arguments_raise():
    with pytest.raises(ValueError, match="n must be"):
        static.deflection_curve(D, n=1)
    with pytest.raises(ValueError, match="length"):
        static.cantilever_tip_deflection(1.0, -1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="phases"):
        static.tip_deflection_vs_phase(D, [0.0, math.nan])


def test_bvp_converges_from_a_zero_guess_and_under_tightening():
    zero = static.bvp_solution(D, 0.3, 1.0, guess="zero").sol(D.length)[0]
    ref = static.tip_deflection(D, 0.3)
    assert zero == pytest.approx(ref, rel=1e-6, abs=0)
    errs = [abs(static.tip_deflection_bvp(D, 0.3, tol=t) / ref - 1) for t in (1e-4, 1e-6, 1e-8)]
    assert errs[0] > errs[1] > errs[2] and errs[2] < 1e-7


def test_quadrature_converges_under_refinement():
    ref = static.tip_deflection(D, 0.3)
    errs = [abs(static.tip_deflection_quadrature(D, 0.3, n_panels=n, order=8) / ref - 1) for n in (4, 8, 16, 32, 64)]
    assert all(a > 5 * b for a, b in zip(errs, errs[1:])) and errs[-1] < 1e-9


def test_deflection_curve_unpacks():
    x, y, slope, kappa = static.deflection_curve(D, n=11)
    assert x.shape == y.shape == slope.shape == kappa.shape == (11,)


def test_left_hand_twist_mirrors_the_phase():
    left = D.replace(pitch=-D.pitch)
    assert static.tip_deflection(left, 0.6) == pytest.approx(static.tip_deflection(D, -0.6), rel=1e-12, abs=0)


def test_eq217_rejects_a_nan_force():
    with pytest.raises(ValueError, match="force"):
        static.eq217_tip_deflection(D, force=math.nan)
