"""Statics of the two-plane model: tip displacement, compliance, deflection curves (eqs 2.14-2.16 with the tensor).

u(L) = (1/E) int_0^L (L - x)^2 I(x)^{-1} dx F by Gauss-Legendre quadrature on the chapter-2 nodes,
by solve_bvp on the vector form of the BVP of eq 2.16, or (coupled model) in closed form.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_bvp

from ..numerics import gauss_legendre
from ..params import Drill, require_choice, require_finite, require_int
from ..static import characteristic_phase, panel_count
from .frames import compliance_density, curvature, displacement_scale, require_bool, require_drill

__all__ = [
    "STATIC_METHODS",
    "tip_displacement",
    "tip_displacement_vs_phase",
    "compliance_matrix",
    "moment_integral",
    "TwoPlaneDeflection",
    "deflection_curve",
    "characteristic_tip_displacement",
    "lateral_stiffness",
]

STATIC_METHODS = ("quad", "bvp", "closed")


# --- statics -------------------------------------------------------------------
def _static_args(drill, phase, force, load_angle, coupling):
    require_drill(drill)
    return (
        require_finite("phase", phase),
        require_finite("force", force),
        require_finite("load_angle", load_angle),
        require_bool("coupling", coupling),
    )


def tip_displacement(drill: Drill, phase=0.0, force=1.0, load_angle=0.0, coupling=True, method="quad") -> np.ndarray:
    """Tip displacement [m] along and across the load, numpy array (2,).

    The two-plane generalisation of eqs 2.14-2.16: u(L) = (1/E) int_0^L (L-x)^2
    I(x)^{-1} dx F (see the module docstring for frames and signs).

    Parameters
    ----------
    drill : Drill
        Any rectangular strip (``Izz``, ``Iyy``) in any consistent units.
    phase : float
        Phi [rad]: orientation of the section at the fixed end, as in chapter 2
        (phase 0 with load_angle 0: the load is along the thin direction at the root).
    force : float
        Tip load; positive components of the result move with it.
    load_angle : float
        psi [rad]: direction of the load, measured like ``phase``. Only
        Phi - psi matters.
    coupling : bool
        False drops the product term I_12 in the load frame: the single-plane
        model of chapter 2 (then ``result[0] == -static.tip_deflection(drill,
        phase - load_angle, force)`` and ``result[1] == 0``).
    method : {"quad", "bvp", "closed"}
        Gauss-Legendre quadrature (default), solve_bvp on the vector BVP, or
        the closed form (coupled model only).
    """
    phase, force, load_angle, coupling = _static_args(drill, phase, force, load_angle, coupling)
    require_choice("method", method, STATIC_METHODS)
    rel = phase - load_angle
    if method == "bvp":
        return force * _solve_bvp_unit(drill, rel, coupling).sol(1.0)[:2] * displacement_scale(drill)
    if method == "closed":
        if not coupling:
            raise ValueError(
                "method='closed' needs coupling=True (the single-plane integral has no "
                "simple closed form); use method='quad' or 'bvp'"
            )
        C = compliance_matrix(drill, rel, method="closed")
        return force * C[:, 0]
    return tip_displacement_vs_phase(drill, [rel], force, 0.0, coupling)[0]


def tip_displacement_vs_phase(drill: Drill, phases, force=1.0, load_angle=0.0, coupling=True) -> np.ndarray:
    """Tip displacement [m] (along, across the load) for each phase [rad]: shape ``phases.shape + (2,)``.

    Vectorised quadrature on the nodes of :func:`drillcore.static.tip_deflection`
    (so ``coupling=False`` reproduces it to rounding).
    """
    require_drill(drill)
    phases = np.asarray(phases, dtype=float)
    if not np.all(np.isfinite(phases)):
        raise ValueError("phases must all be finite (radians)")
    force = require_finite("force", force)
    load_angle = require_finite("load_angle", load_angle)
    coupling = require_bool("coupling", coupling)
    L = drill.length
    x, w = gauss_legendre(0.0, L, panel_count(drill, 0.0, L))
    a11, _, a12 = compliance_density(drill, x[None, :], phases.reshape(-1, 1) - load_angle, coupling)
    wt = (w * (L - x) ** 2)[None, :] * force / drill.E
    out = np.stack([(wt * a11).sum(axis=1), (wt * a12).sum(axis=1)], axis=-1)
    return out.reshape(phases.shape + (2,))


def compliance_matrix(drill: Drill, phase=0.0, method="quad") -> np.ndarray:
    """Tip compliance matrix C [m/N] of the coupled model, 2x2, in the reference frame.

    A tip load F (cos psi, sin psi) moves the tip by C @ F, with C =
    (1/E) int_0^L (L-x)^2 I(x)^{-1} dx. Symmetric (Maxwell-Betti) and positive
    definite; rotating the root by Phi rotates it: C(Phi) = R C(0) R^T.

    ``method="closed"`` evaluates the integral in closed form: with
    a = 1/Izz, b = 1/Iyy and k = 2 beta,

        E C = (a + b) L^3/6 * Id + (a - b)/2 * [[Re J, Im J], [Im J, -Re J]],
        J = e^{2 i Phi} int_0^L (L-x)^2 e^{i k x} dx
          = e^{2 i Phi} [i L^2/k + 2 L/k^2 - 2 i (1 - e^{i k L})/k^3]

    (a Taylor series replaces the bracket when |k L| is small).
    """
    require_drill(drill)
    phase = require_finite("phase", phase)
    require_choice("method", method, ("quad", "closed"))
    L, E = drill.length, drill.E
    if method == "quad":
        x, w = gauss_legendre(0.0, L, panel_count(drill, 0.0, L))
        a11, a22, a12 = compliance_density(drill, x, phase, True)
        wt = w * (L - x) ** 2 / E
        return np.array([[np.sum(wt * a11), np.sum(wt * a12)], [np.sum(wt * a12), np.sum(wt * a22)]])
    a, b = 1.0 / drill.Izz, 1.0 / drill.Iyy
    J = np.exp(2j * phase) * moment_integral(2.0 * drill.beta, L)
    iso = (a + b) * L**3 / 6.0
    dev = 0.5 * (a - b)
    return np.array([[iso + dev * J.real, dev * J.imag], [dev * J.imag, iso - dev * J.real]]) / E


def moment_integral(k: float, L: float, series=None) -> complex:
    """int_0^L (L - x)^2 exp(i k x) dx, closed form (series for small |k L|, or as ``series`` says)."""
    z = k * L
    if abs(z) < 0.5 if series is None else series:
        # exp(i k L) int_0^1 s^2 exp(-i z s) ds L^3, series of the integral in z
        terms = sum((-1j * z) ** n / math.factorial(n) / (n + 3) for n in range(30))
        return complex(np.exp(1j * z) * terms * L**3)
    return complex(1j * L**2 / k + 2.0 * L / k**2 - 2j * (1.0 - np.exp(1j * z)) / k**3)


def _solve_bvp_unit(drill: Drill, rel_phase: float, coupling: bool, tol: float = 1e-9):
    """The vector cantilever BVP for a unit load, dimensionless (xi = x/L, I in units of Izz).

    State (v, w, v', w', m1, m2, q1, q2): u'' = I^{-1} m, m' = q, q' = 0;
    u(0) = u'(0) = 0, m(1) = 0, q(1) = -e1. This is eq 2.16 with a vector
    state (and the shear condition on q = m', not on d^3y/dx^3). The problem
    is linear, so the exact Jacobians are passed to solve_bvp.
    """
    L = drill.length

    def tensor(xi):
        a11, a22, a12 = compliance_density(drill, xi * L, rel_phase, coupling)
        return a11 * drill.Izz, a22 * drill.Izz, a12 * drill.Izz

    def rhs(xi, s):
        a11, a22, a12 = tensor(xi)
        return np.vstack(
            [
                s[2],
                s[3],
                a11 * s[4] + a12 * s[5],
                a12 * s[4] + a22 * s[5],
                s[6],
                s[7],
                np.zeros_like(xi),
                np.zeros_like(xi),
            ]
        )

    def jac(xi, s):
        a11, a22, a12 = tensor(xi)
        J = np.zeros((8, 8, xi.size))
        J[0, 2] = J[1, 3] = J[4, 6] = J[5, 7] = 1.0
        J[2, 4], J[2, 5], J[3, 4], J[3, 5] = a11, a12, a12, a22
        return J

    def bc(sa, sb):
        return np.array([sa[0], sa[1], sa[2], sa[3], sb[4], sb[5], sb[6] + 1.0, sb[7]])

    Ja, Jb = np.zeros((8, 8)), np.zeros((8, 8))
    Ja[[0, 1, 2, 3], [0, 1, 2, 3]] = 1.0
    Jb[[4, 5, 6, 7], [4, 5, 6, 7]] = 1.0

    n0 = max(41, 8 * panel_count(drill, 0.0, L) + 1)
    xi = np.linspace(0.0, 1.0, n0)
    s0 = np.zeros((8, n0))
    s0[4], s0[6] = 1.0 - xi, -1.0
    sol = solve_bvp(rhs, bc, xi, s0, fun_jac=jac, bc_jac=lambda a, b: (Ja, Jb), tol=tol, max_nodes=200000, bc_tol=1e-12)
    if not sol.success:
        raise RuntimeError(f"solve_bvp did not converge for {drill.describe()}, phase={rel_phase}: {sol.message}")
    return sol


@dataclass(frozen=True)
class TwoPlaneDeflection:
    """The deflection curve in both planes (eq 2.16 in vector form): v along, w across the load, slopes and
    curvatures along the drill (SI); :func:`deflection_curve`'s result for either model."""

    x: np.ndarray
    v: np.ndarray
    w: np.ndarray
    slope: np.ndarray  # (2, n): v', w'
    curvature: np.ndarray  # (2, n): v'', w''

    @property
    def tip(self) -> np.ndarray:
        """Tip displacement (v, w) [m]."""
        return np.array([self.v[-1], self.w[-1]])

    def to_record(self) -> dict:
        """Plain data (SI): stations, both components, slopes and curvatures."""
        return {"x_m": self.x, "v_m": self.v, "w_m": self.w, "slope": self.slope, "curvature_1_per_m": self.curvature}


def deflection_curve(
    drill: Drill, phase=0.0, force=1.0, load_angle=0.0, coupling=True, n=401, method="quad"
) -> TwoPlaneDeflection:
    """Deflection, slope and curvature in both planes at ``n`` evenly spaced stations.

    ``method="quad"`` integrates the curvature interval by interval on
    Gauss-Legendre nodes (slope = int u'', u(b) = u(a) + u'(a) h + int_a^b (b-s) u'' ds);
    ``method="bvp"`` samples the solve_bvp solution.
    """
    phase, force, load_angle, coupling = _static_args(drill, phase, force, load_angle, coupling)
    n = require_int("n", n, minimum=2)
    require_choice("method", method, ("quad", "bvp"))
    L = drill.length
    xs = np.linspace(0.0, L, n)
    kappa = curvature(drill, xs, phase, force, load_angle, coupling)
    if method == "bvp":
        s = _solve_bvp_unit(drill, phase - load_angle, coupling).sol(xs / L)
        sc = force * displacement_scale(drill)
        return TwoPlaneDeflection(xs, sc * s[0], sc * s[1], sc / L * s[2:4], kappa)
    per = panel_count(drill, 0.0, L / (n - 1))
    t, wq = gauss_legendre(0.0, 1.0, per)
    a, h = xs[:-1, None], np.diff(xs)[:, None]
    sq = a + h * t[None, :]
    k = curvature(drill, sq.ravel(), phase, force, load_angle, coupling).reshape(2, *sq.shape)
    dslope = (h * wq * k).sum(axis=2)  # (2, n-1)
    dmom = (h * wq * (a + h - sq) * k).sum(axis=2)
    slope = np.concatenate([np.zeros((2, 1)), np.cumsum(dslope, axis=1)], axis=1)
    u = np.zeros((2, n))
    for i in range(n - 1):
        u[:, i + 1] = u[:, i] + slope[:, i] * h[i, 0] + dmom[:, i]
    return TwoPlaneDeflection(xs, u[0], u[1], slope, kappa)


def characteristic_tip_displacement(drill: Drill, lengths, definition="thesis", force=1.0, coupling=True) -> np.ndarray:
    """Tip displacement (along, across) [m] at the characteristic phase of each length, shape (n, 2).

    The phase is chapter 2's :func:`drillcore.static.characteristic_phase`
    for each length (fig 2.27); the load is along the reference direction.
    """
    require_drill(drill)
    lengths = np.asarray(lengths, dtype=float).ravel()
    out = np.empty((lengths.size, 2))
    for i, L in enumerate(lengths):
        d = drill.replace(length=L)
        out[i] = tip_displacement(d, characteristic_phase(d, definition), force, 0.0, coupling)
    return out


def lateral_stiffness(drill: Drill, phase=0.0, coupling=True, definition="along") -> float:
    """Tip lateral stiffness Kd [N/m] from a unit tip load (section 4.5.2, eq 4.43 generalised).

    ``"along"``: F / |u_along| (the thesis's force over end deflection in the
    load's direction; the work-conjugate stiffness); ``"magnitude"``: F / |u|
    with the cross-plane component included.
    """
    require_choice("definition", definition, ("along", "magnitude"))
    u = tip_displacement(drill, phase, 1.0, 0.0, coupling)
    return float(1.0 / (abs(u[0]) if definition == "along" else np.hypot(*u)))
