"""Cross-section properties of a fluted drill (thesis section 2.2, eqs 2.1-2.8, 2.14).

Conventions (thesis figure 2.1): the section lies in the YZ plane; ``Izz`` is
the second moment about the z axis (the integral of y^2 dA), ``Iyy`` about the
y axis, ``Izy`` the product. A frame UV turned by ``theta`` from YZ has

    Iuu =  Izz cos^2 + Iyy sin^2 - 2 Izy sin cos                 (eq 2.3)
    Ivv =  Izz sin^2 + Iyy cos^2 + 2 Izy sin cos
    Iuv = (Izz - Iyy) sin cos + Izy (cos^2 - sin^2)

which is R^T I R with R = [[cos, sin], [-sin, cos]] (eq 2.4).
"""

from __future__ import annotations

import math

import numpy as np

from .params import Drill, require_int, require_positive

__all__ = [
    "rotation_matrix",
    "inertia_matrix",
    "rotate_inertia",
    "rotate_inertia_matrix",
    "fluted_inertia",
    "fluted_inertia_closed_form",
    "orientation",
    "Izz_along",
    "Iyy_along",
    "inertia_tensor_along",
    "dIzz_dx",
    "singularity_distance",
    "strip_section_outline",
    "polygon_moments",
    "weak_axis_stations",
]


def rotation_matrix(theta):
    """R(theta) = [[cos, sin], [-sin, cos]] of eq 2.4."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, s], [-s, c]])


def inertia_matrix(Izz, Iyy, Izy=0.0):
    """The 2x2 inertia tensor [[Izz, Izy], [Izy, Iyy]] of eq 2.4."""
    return np.array([[Izz, Izy], [Izy, Iyy]], dtype=float)


def rotate_inertia(Izz, Iyy, Izy, theta):
    """(Iuu, Ivv, Iuv) of a section turned by ``theta`` [rad], eq 2.3.

    Works elementwise on arrays of ``theta``.
    """
    c, s = np.cos(theta), np.sin(theta)
    Iuu = Izz * c**2 + Iyy * s**2 - 2.0 * Izy * s * c
    Ivv = Izz * s**2 + Iyy * c**2 + 2.0 * Izy * s * c
    Iuv = (Izz - Iyy) * s * c + Izy * (c**2 - s**2)
    return Iuu, Ivv, Iuv


def rotate_inertia_matrix(I, theta):
    """R(theta)^T I R(theta), the matrix form of eq 2.4 (an independent route to eq 2.3)."""
    R = rotation_matrix(theta)
    return R.T @ np.asarray(I, dtype=float) @ R


def fluted_inertia(n_flutes, Izz, Iyy, Izy=0.0):
    """Inertia tensor of an n-fluted section, eqs 2.5-2.7.

    The section is n identical sectors, sector i turned by theta_i = 2 pi i / n
    (eq 2.6); each sector has (Izz, Iyy, Izy) about the section centre in its own
    frame. Returns the summed 2x2 tensor [[Iuu, Iuv], [Iuv, Ivv]].
    """
    n = require_int("n_flutes", n_flutes, minimum=1)
    I = inertia_matrix(Izz, Iyy, Izy)
    return sum(rotate_inertia_matrix(I, 2.0 * np.pi * i / n) for i in range(1, n + 1))


def fluted_inertia_closed_form(n_flutes, Ipzz, Ipyy):
    """The simplified 2-, 3- and 4-flute results of eq 2.8 (principal sector inertias).

    2 flutes: diag(2 Ipzz, 2 Ipyy); 3 flutes: (3/2)(Ipzz + Ipyy) I;
    4 flutes: 2 (Ipzz + Ipyy) I. For n >= 3 the general sum of eq 2.7 is
    (n/2)(Ipzz + Ipyy) I: every section with three or more flutes is isotropic.
    """
    n = require_int("n_flutes", n_flutes, minimum=2)
    if n == 2:
        return np.diag([2.0 * Ipzz, 2.0 * Ipyy])
    if n == 3:
        return 1.5 * (Ipzz + Ipyy) * np.eye(2)
    if n == 4:
        return 2.0 * (Ipzz + Ipyy) * np.eye(2)
    raise ValueError(f"n_flutes must be 2, 3 or 4 for the closed forms of eq 2.8, got {n_flutes!r}")


def orientation(drill: Drill, x, phase=0.0):
    """Angle of the section's principal axes at station ``x`` [rad]: beta x + phase."""
    phase = np.asarray(phase, dtype=float)
    if not np.all(np.isfinite(phase)):
        raise ValueError("phase must be finite (radians)")
    return drill.beta * np.asarray(x, dtype=float) + phase


def Izz_along(drill: Drill, x, phase=0.0):
    """I_zz(x) = Izz cos^2(beta x + Phi) + Iyy sin^2(beta x + Phi)  (eq 2.14, with the phase).

    This is the second moment that resists a load in the fixed vertical
    direction; ``phase`` Phi is the section's orientation at the fixed end
    (Phi = 0: the load is along the strip's thin direction at the root).
    """
    Iuu, _, _ = rotate_inertia(drill.Izz, drill.Iyy, 0.0, orientation(drill, x, phase))
    return Iuu


def Iyy_along(drill: Drill, x, phase=0.0):
    """I_yy(x) = Iyy cos^2(beta x + Phi) + Izz sin^2(beta x + Phi)  (eq 2.14)."""
    _, Ivv, _ = rotate_inertia(drill.Izz, drill.Iyy, 0.0, orientation(drill, x, phase))
    return Ivv


def inertia_tensor_along(drill: Drill, x, phase=0.0):
    """(I_zz(x), I_yy(x), I_zy(x)) in the fixed frame along the twisted drill.

    The product term I_zy(x) = (Izz - Iyy) sin cos is what the single-plane
    model of eq 2.15 leaves out (see :mod:`drillcore.twisted`).
    """
    return rotate_inertia(drill.Izz, drill.Iyy, 0.0, orientation(drill, x, phase))


def dIzz_dx(drill: Drill, x, phase=0.0):
    """d I_zz / dx = beta (Iyy - Izz) sin(2 (beta x + Phi))  (eq 3.4)."""
    th = orientation(drill, x, phase)
    return drill.beta * (drill.Iyy - drill.Izz) * np.sin(2.0 * th)


def singularity_distance(drill: Drill) -> float:
    """Distance [m] from the real axis to the nearest complex pole of 1 / I_zz(x).

    1/I_zz(x) = 1/(A + B cos 2(beta x + Phi)) with A = (Izz+Iyy)/2 and
    B = (Izz-Iyy)/2 is analytic in a strip of half-width acosh(A/|B|) / (2|beta|).
    The quadrature in :mod:`drillcore.static` sizes its panels from it. Returns
    ``inf`` for an untwisted strip or a square section.
    """
    A = 0.5 * (drill.Izz + drill.Iyy)
    B = 0.5 * abs(drill.Izz - drill.Iyy)
    if drill.beta == 0.0 or B == 0.0:
        return np.inf
    return float(np.arccosh(A / B) / (2.0 * abs(drill.beta)))


def strip_section_outline(diameter: float, web: float, theta=0.0):
    """Corners (y, z) of the D x b strip turned by ``theta``, closed polygon, for schematics."""
    require_positive("diameter", diameter)
    require_positive("web", web)
    h, w = diameter / 2.0, web / 2.0
    # strip long along u (the lip direction), thin along v
    pts = np.array([[-h, -w], [h, -w], [h, w], [-h, w], [-h, -w]])
    c, s = np.cos(theta), np.sin(theta)
    z = pts[:, 0] * c - pts[:, 1] * s
    y = pts[:, 0] * s + pts[:, 1] * c
    return y, z


def polygon_moments(y, z):
    """(int y^2 dA, int z^2 dA, int y z dA) of a closed polygon (vertices in order, first repeated last),
    by Green's theorem; independent of the vertex orientation. Checks drawn outlines against eq 2.3."""
    y, z = np.asarray(y, dtype=float), np.asarray(z, dtype=float)
    y0, z0, y1, z1 = y[:-1], z[:-1], y[1:], z[1:]
    cross = z0 * y1 - z1 * y0
    Iz = np.sum(cross * (y0**2 + y0 * y1 + y1**2)) / 12.0  # about the z axis: int y^2
    Iy = np.sum(cross * (z0**2 + z0 * z1 + z1**2)) / 12.0  # about the y axis: int z^2
    Iyz = np.sum(cross * (z0 * y1 + 2 * z0 * y0 + 2 * z1 * y1 + z1 * y0)) / 24.0
    s = np.sign(np.sum(cross))  # orientation of the vertex order
    return s * Iz, s * Iy, s * Iyz


def weak_axis_stations(drill: Drill, phase=0.0) -> np.ndarray:
    """Stations x [m] in [0, L] where beta x + Phi = k pi: the weak axis faces the load, I_zz(x) = Izz is
    smallest and the modes of chapter 3 kink. Empty for an untwisted drill."""
    if not drill.twisted:
        return np.array([])
    n = int(math.ceil((abs(drill.beta) * drill.length + abs(phase)) / math.pi)) + 1
    xk = (np.arange(-n, n + 1) * math.pi - phase) / drill.beta
    return np.sort(xk[(xk >= 0.0) & (xk <= drill.length)])
