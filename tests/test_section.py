"""Cross-section properties, eqs 2.1-2.8 and 2.14."""

import math

import numpy as np
import pytest

from drillcore import Drill, section


def test_eq23_equals_matrix_form_eq24():
    I = section.inertia_matrix(3.0, 7.0, 1.3)
    for th in np.linspace(-3, 3, 13):
        Iuu, Ivv, Iuv = section.rotate_inertia(3.0, 7.0, 1.3, th)
        assert np.allclose(
            section.rotate_inertia_matrix(I, th), [[Iuu, Iuv], [Iuv, Ivv]], rtol=1e-14, atol=1e-14 * 10.0
        )


def test_rotation_keeps_the_invariants():
    Iuu, Ivv, Iuv = section.rotate_inertia(3.0, 7.0, 1.3, 0.7)
    assert Iuu + Ivv == pytest.approx(10.0, rel=1e-12, abs=0)
    assert Iuu * Ivv - Iuv**2 == pytest.approx(3.0 * 7.0 - 1.3**2, rel=1e-12, abs=0)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_general_sum_matches_closed_forms_of_eq28(n):
    assert np.allclose(
        section.fluted_inertia(n, 8e-12, 357e-12),
        section.fluted_inertia_closed_form(n, 8e-12, 357e-12),
        rtol=1e-13,
        atol=1e-24,
    )


@pytest.mark.parametrize("n", [3, 5, 6, 9])
def test_three_or_more_flutes_are_isotropic(n):
    S = section.fluted_inertia(n, 2.0, 5.0, 0.4)
    assert np.allclose(S, n / 2 * 7.0 * np.eye(2), rtol=1e-13, atol=1e-13)


def test_closed_form_rejects_other_flute_counts():
    with pytest.raises(ValueError, match="n_flutes"):
        section.fluted_inertia_closed_form(5, 1.0, 2.0)
    with pytest.raises(ValueError, match="n_flutes"):
        section.fluted_inertia(0, 1.0, 2.0)


def test_eq214_along_the_drill():
    d = Drill()
    x = np.linspace(0, d.pitch, 9)
    Izz = section.Izz_along(d, x, 0.0)
    assert Izz[0] == pytest.approx(d.Izz, rel=1e-12, abs=0) and Izz[2] == pytest.approx(
        d.Iyy, rel=1e-12, abs=0
    )  # quarter pitch: turned 90 deg
    assert np.allclose(Izz[:5], Izz[4:], rtol=1e-12, atol=0)  # two periods per pitch (fig 2.11)
    assert np.allclose(section.Izz_along(d, x, 0.3) + section.Iyy_along(d, x, 0.3), d.Izz + d.Iyy, rtol=1e-13, atol=0)
    assert section.Iyy_along(d, 0.0, 0.0) == pytest.approx(d.Iyy, rel=1e-14, abs=0)


def test_derivative_of_eq34_matches_finite_difference():
    d, x, h = Drill(), 0.0213, 1e-7
    fd = (section.Izz_along(d, x + h, 0.4) - section.Izz_along(d, x - h, 0.4)) / (2 * h)
    assert section.dIzz_dx(d, x, 0.4) == pytest.approx(fd, rel=1e-6, abs=0)


def test_singularity_distance():
    d = Drill()
    dist = section.singularity_distance(d)
    # 1/I has a pole where cos 2(beta x) = -A/B: check |I| vanishes there
    A, B = (d.Izz + d.Iyy) / 2, (d.Izz - d.Iyy) / 2
    z = 1j * dist  # nearest pole sits over x = 0, where I_zz(x) is smallest
    assert abs(A + B * np.cos(2 * d.beta * z)) < 1e-9 * A
    assert section.singularity_distance(Drill(pitch=math.inf)) == math.inf
    assert section.singularity_distance(Drill(Izz=5e-12, Iyy=5e-12)) == math.inf


def test_nonfinite_phase_is_an_error():
    with pytest.raises(ValueError, match="phase"):
        section.Izz_along(Drill(), 0.01, math.nan)


def test_polygon_moments_of_a_rectangle_and_its_rotation():
    y, z = section.strip_section_outline(13.0, 2.0, 0.0)  # long along z (u), thin along y
    Iz, Iy, Iyz = section.polygon_moments(y, z)
    assert Iz == pytest.approx(13.0 * 2.0**3 / 12, rel=1e-13)  # int y^2 dA
    assert Iy == pytest.approx(2.0 * 13.0**3 / 12, rel=1e-13)
    assert Iyz == pytest.approx(0.0, abs=1e-12)
    # the reversed vertex order gives the same moments
    assert section.polygon_moments(y[::-1], z[::-1]) == pytest.approx((Iz, Iy, Iyz), rel=1e-13, abs=1e-12)
    th = 0.4
    Iuu, Ivv, Iuv = section.rotate_inertia(Iz, Iy, 0.0, th)
    y2, z2 = section.strip_section_outline(13.0, 2.0, th)
    assert section.polygon_moments(y2, z2)[:2] == pytest.approx((Iuu, Ivv), rel=1e-12)


def test_weak_axis_stations_are_where_the_section_turns_by_k_pi():
    d = Drill()
    xs = section.weak_axis_stations(d, 0.3)
    assert np.all(np.diff(xs) > 0) and xs.min() >= 0 and xs.max() <= d.length
    turns = (d.beta * xs + 0.3) / math.pi
    assert turns == pytest.approx(np.round(turns), abs=1e-12)
    assert len(xs) == int(np.floor((d.beta * d.length + 0.3) / math.pi))  # every k pi between root and tip
    assert section.Izz_along(d, xs, 0.3) == pytest.approx(d.Izz, rel=1e-9)
    assert section.weak_axis_stations(d.replace(pitch=math.inf)).size == 0
