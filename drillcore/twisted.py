"""The coupled two-plane Euler-Bernoulli model of the pre-twisted drill (beyond the thesis).

Chapters 2 and 3 bend the drill in the plane of the load only, with the
second moment I_zz(x) of eq 2.14. But a twisted strip's principal axes turn
along its length, so in the fixed frame its inertia tensor

    I(x) = [[I_zz(x), I_zy(x)],          I_zz(x) = Izz c^2 + Iyy s^2
            [I_zy(x), I_yy(x)]],         I_yy(x) = Izz s^2 + Iyy c^2
                                         I_zy(x) = (Izz - Iyy) s c,   c, s = cos, sin(beta x + Phi)

(eqs 2.3/2.4 with theta = beta x + Phi) has a product term, and a load in one
plane bends the drill in both. This module keeps it.

Frames and signs
----------------
x runs along the drill from the clamped shank (x = 0) to the tip (x = L).
The transverse frame is the *load frame*: e1 along the tip load, e2 = e_x x e1
(e1 turned by +90 deg about the drill axis). ``phase`` Phi is the angle from the
reference direction to the section's thin (weak-axis) direction at the root,
``load_angle`` psi the angle from the reference direction to the load, both
positive in the same sense as the twist (positive pitch: the thin direction
turns from e1 towards e2 as x grows). Relative to the load, the section at x
is turned by theta(x) = beta x + Phi - psi, and its thin direction is
n = (cos theta, sin theta), its wide direction t = (-sin theta, cos theta), so

    I(x) = Izz n n^T + Iyy t t^T,    I_ab = int r_a r_b dA    (a, b = 1, 2).

The displacement u = (v, w) is taken along (e1, e2). With the axial strain
eps = -(r . u''), the stress resultants *labelled by the displacement they
resist*, m_a = -int sigma r_a dA, satisfy m = E I(x) u''. This is the pairing
that keeps the product term's sign straight: m_1 (the classical M_z) goes with
v'' and m_2 with w'', and it is symmetric, so the off-diagonal I_zy appears with
the same sign in both rows. (Written with the moment *vector* components
(M_y, M_z) instead, one component changes sign, which is the usual trap.)
Moment equilibrium of the part beyond x under the tip load F gives
m(x) = (L - x) F, so the curvature vector is

    u''(x) = (L - x) / E * I(x)^{-1} F,        u(L) = (1/E) int_0^L (L - x)^2 I(x)^{-1} dx F.

Positive components move with the load (chapter 2 prints the along-load
deflection of a downward load as a negative number: ``static.tip_deflection``
equals ``-tip_displacement(...)[0]`` of the single-plane switch).

The single-plane model of chapters 2 and 3 is the same equation with the
off-diagonal term of I(x) in the load frame dropped (``coupling=False``): then
v'' = F (L - x) / (E I_zz(x)), exactly eq 2.15, and w = 0. Physically it is the
drill with its tip and every section restrained from moving across the load.
Because n^T I^{-1} n >= 1 / (n^T I n) (Cauchy-Schwarz), the single-plane model
is always the stiffer one.

Routes
------
Statics: Gauss-Legendre quadrature of the curvature (the chapter-2 nodes,
``numerics.gauss_legendre``/``static.panel_count``), ``solve_bvp`` on the vector BVP (the
chapter-2 BVP of eq 2.16 with a vector state), and, for the coupled model, the
closed form of the integral (I^{-1} is a trigonometric polynomial in x).

Vibration (eq 3.1 with the tensor: m u_tt + (E I(x) u'')'' = 0): a two-plane
Hermite-cubic finite-element model (4 DOF per node: v, v', w, w'; the full
tensor at Gauss points), and a shooting route: the determinant of the
free-end conditions of the harmonic ODE, swept in frequency and polished with
brentq. Both are written in the dimensionless variables xi = x/L,
I/Izz, lambda = omega^2 m L^4 / (E Izz), so any consistent unit system works.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.integrate import solve_bvp, solve_ivp
from scipy.linalg import eigh
from scipy.optimize import brentq
from scipy.sparse.linalg import eigsh, splu

from .modal import cantilever_beta_L
from .numerics import gauss_legendre
from .params import Drill, require_choice, require_finite, require_int, require_nonnegative, require_positive
from .section import inertia_tensor_along, singularity_distance
from .static import characteristic_phase, panel_count

__all__ = [
    "STATIC_METHODS",
    "MODAL_METHODS",
    "MIN_ELEMENTS",
    "ELEMENTS_PER_HALF_PITCH",
    "FE_GAUSS",
    "inertia_in_load_frame",
    "curvature",
    "tip_displacement",
    "tip_displacement_vs_phase",
    "compliance_matrix",
    "DeflectionCurve2",
    "deflection_curve",
    "characteristic_tip_displacement",
    "lateral_stiffness",
    "lumped_parameters",
    "anisotropy",
    "default_elements",
    "fe_matrices",
    "ModeShapes",
    "natural_frequencies",
    "mode_shapes",
    "tip_receptance",
    "ritz_eigenvalues",
    "shooting_eigenvalues",
    "uniform_cantilever_roots",
]

STATIC_METHODS = ("quad", "bvp", "closed")
MODAL_METHODS = ("fe", "ritz", "shooting")

#: fewest Hermite elements of the default mesh (see :func:`default_elements`)
MIN_ELEMENTS = 48
#: elements per half pitch (the period of I(x)), times (Iyy/Izz)^(1/4)
ELEMENTS_PER_HALF_PITCH = 16
#: Gauss points per element for the element matrices
FE_GAUSS = 6


# --- validation ----------------------------------------------------------------
def _check_drill(drill):
    if not isinstance(drill, Drill):
        raise ValueError(f"drill must be a drillcore.Drill, got {type(drill).__name__}")
    return drill


def _check_bool(name, value):
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


# --- the section tensor in the load frame ---------------------------------------------
def inertia_in_load_frame(drill: Drill, x, phase=0.0, load_angle=0.0, coupling=True):
    """(I_11, I_22, I_12)(x) in the load frame: thesis eq 2.14 plus the product term.

    I_11 is the chapter-2 I_zz(x) taken with the phase measured from the load,
    Phi - psi; I_12 = (Izz - Iyy) s c is what eq 2.15 leaves out (set to 0 when
    ``coupling`` is False).
    """
    I11, I22, I12 = inertia_tensor_along(drill, x, phase - load_angle)
    if not coupling:
        I12 = np.zeros_like(I12)
    return I11, I22, I12


def _compliance_density(drill: Drill, x, rel_phase, coupling):
    """Entries (a11, a22, a12) of I(x)^{-1} [1/m^4] in the load frame."""
    I11, I22, I12 = inertia_in_load_frame(drill, x, rel_phase, 0.0, coupling)
    det = I11 * I22 - I12**2  # = Izz Iyy when coupled, an invariant of the rotation
    return I22 / det, I11 / det, -I12 / det


def curvature(drill: Drill, x, phase=0.0, force=1.0, load_angle=0.0, coupling=True):
    """Curvature vector (v'', w'') [1/m] at stations ``x``, shape (2, len(x)).

    u''(x) = (L - x) / E * I(x)^{-1} F with F = (force, 0) in the load frame;
    with ``coupling=False`` the first row is eq 2.15 (with the sign convention
    of this module: positive along the load).
    """
    x = np.asarray(x, dtype=float)
    a11, _, a12 = _compliance_density(drill, x, phase - load_angle, coupling)
    lever = force * (drill.length - x) / drill.E
    return np.array([lever * a11, lever * a12])


# --- statics -------------------------------------------------------------------
def _static_args(drill, phase, force, load_angle, coupling):
    _check_drill(drill)
    return (
        require_finite("phase", phase),
        require_finite("force", force),
        require_finite("load_angle", load_angle),
        _check_bool("coupling", coupling),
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
        return force * _solve_bvp_unit(drill, rel, coupling).sol(1.0)[:2] * _bvp_scale(drill)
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
    _check_drill(drill)
    phases = np.asarray(phases, dtype=float)
    if not np.all(np.isfinite(phases)):
        raise ValueError("phases must all be finite (radians)")
    force = require_finite("force", force)
    load_angle = require_finite("load_angle", load_angle)
    coupling = _check_bool("coupling", coupling)
    L = drill.length
    x, w = gauss_legendre(0.0, L, panel_count(drill, 0.0, L))
    a11, _, a12 = _compliance_density(drill, x[None, :], phases.reshape(-1, 1) - load_angle, coupling)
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
    _check_drill(drill)
    phase = require_finite("phase", phase)
    require_choice("method", method, ("quad", "closed"))
    L, E = drill.length, drill.E
    if method == "quad":
        x, w = gauss_legendre(0.0, L, panel_count(drill, 0.0, L))
        a11, a22, a12 = _compliance_density(drill, x, phase, True)
        wt = w * (L - x) ** 2 / E
        return np.array([[np.sum(wt * a11), np.sum(wt * a12)], [np.sum(wt * a12), np.sum(wt * a22)]])
    a, b = 1.0 / drill.Izz, 1.0 / drill.Iyy
    J = np.exp(2j * phase) * _moment_integral(2.0 * drill.beta, L)
    iso = (a + b) * L**3 / 6.0
    dev = 0.5 * (a - b)
    return np.array([[iso + dev * J.real, dev * J.imag], [dev * J.imag, iso - dev * J.real]]) / E


def _moment_integral(k: float, L: float, series=None) -> complex:
    """int_0^L (L - x)^2 exp(i k x) dx, closed form (series for small |k L|, or as ``series`` says)."""
    z = k * L
    if abs(z) < 0.5 if series is None else series:
        # exp(i k L) int_0^1 s^2 exp(-i z s) ds L^3, series of the integral in z
        terms = sum((-1j * z) ** n / math.factorial(n) / (n + 3) for n in range(30))
        return complex(np.exp(1j * z) * terms * L**3)
    return complex(1j * L**2 / k + 2.0 * L / k**2 - 2j * (1.0 - np.exp(1j * z)) / k**3)


def _bvp_scale(drill):
    """Displacement unit of the dimensionless BVP: L^3 / (E Izz) per unit force."""
    return drill.length**3 / (drill.E * drill.Izz)


def _solve_bvp_unit(drill: Drill, rel_phase: float, coupling: bool, tol: float = 1e-9):
    """The vector cantilever BVP for a unit load, dimensionless (xi = x/L, I in units of Izz).

    State (v, w, v', w', m1, m2, q1, q2): u'' = I^{-1} m, m' = q, q' = 0;
    u(0) = u'(0) = 0, m(1) = 0, q(1) = -e1. This is eq 2.16 with a vector
    state (and the shear condition on q = m', not on d^3y/dx^3). The problem
    is linear, so the exact Jacobians are passed to solve_bvp.
    """
    L = drill.length

    def tensor(xi):
        a11, a22, a12 = _compliance_density(drill, xi * L, rel_phase, coupling)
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
class DeflectionCurve2:
    """Deflection (v along, w across the load), slopes and curvatures along the drill (SI)."""

    x: np.ndarray
    v: np.ndarray
    w: np.ndarray
    slope: np.ndarray  # (2, n): v', w'
    curvature: np.ndarray  # (2, n): v'', w''

    @property
    def tip(self) -> np.ndarray:
        return np.array([self.v[-1], self.w[-1]])


def deflection_curve(
    drill: Drill, phase=0.0, force=1.0, load_angle=0.0, coupling=True, n=401, method="quad"
) -> DeflectionCurve2:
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
        sc = force * _bvp_scale(drill)
        return DeflectionCurve2(xs, sc * s[0], sc * s[1], sc / L * s[2:4], kappa)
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
    return DeflectionCurve2(xs, u[0], u[1], slope, kappa)


def characteristic_tip_displacement(drill: Drill, lengths, definition="thesis", force=1.0, coupling=True) -> np.ndarray:
    """Tip displacement (along, across) [m] at the characteristic phase of each length, shape (n, 2).

    The phase is chapter 2's :func:`drillcore.static.characteristic_phase`
    for each length (fig 2.27); the load is along the reference direction.
    """
    _check_drill(drill)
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


def lumped_parameters(Kt: float, Kd: float, f1_Hz: float, radius: float, model: str = "") -> dict:
    """Chapter 4's lumped-model parameters of one drill from its stiffnesses (section 4.5).

    K_w = K_t / r^2 - K_d (eq 4.6, r the lip radius D/2 [m]), alpha = K_w / K_d (eq 4.26),
    k = 4 K_d K_w / (sqrt K_d + sqrt K_w)^2 (eq 4.27), omega_n = 2 pi f1 (eq 4.45) and the lumped mass
    K_d / omega_n^2. ``Kt`` [N m/rad], ``Kd`` [N/m] (:func:`lateral_stiffness`), ``f1_Hz`` the first
    natural frequency of the same model. Returns the dict ch08 records (SI).

    K_w <= 0 (a torsional stiffness too small for the drill's lateral one, K_t <= K_d r^2) leaves the
    lumped model without a work stiffness: alpha <= 0 and k is undefined, so no orbit can be computed.
    That is a ValueError naming the inputs (``kt_Nm_per_rad``, ``diameter_mm`` through r, and the drill's
    K_d) and the least K_t that would do, not a warning: there is no approximate answer to give.
    """
    from . import orbit

    Kt, Kd, f1 = require_positive("Kt", Kt), require_positive("Kd", Kd), require_positive("f1_Hz", f1_Hz)
    r = require_positive("radius", radius)
    Kw = Kt / r**2 - Kd
    if not Kw > 0.0:
        who = f" ({model} model)" if model else ""
        raise ValueError(
            f"K_w = K_t/r^2 - K_d = {Kw:.4g} N/m <= 0{who} (eq 4.6): K_t = {Kt:.4g} N m/rad over the lip radius "
            f"r = D/2 = {r * 1e3:g} mm squared is {Kt / r**2:.4g} N/m, not above the drill's lateral stiffness "
            f"K_d = {Kd:.4g} N/m, so chapter 4's lumped model has no work stiffness (alpha = K_w/K_d <= 0). "
            f"K_t is kt_Nm_per_rad (or the chapter-5 value at diameter_mm), r is diameter_mm/2 and K_d follows "
            f"from length_mm, pitch_mm, E_GPa and the section: give kt_Nm_per_rad > K_d r^2 = {Kd * r**2:.4g} "
            f"N m/rad, or a drill with a smaller K_d (a longer length_mm)"
        )
    return {
        "Kd_N_per_m": Kd,
        "omega_n_rad_s": 2 * math.pi * f1,
        "f1_Hz": f1,
        "Kw_N_per_m": Kw,
        "alpha": orbit.stiffness_ratio(Kw, Kd),
        "k_N_per_m": orbit.equivalent_stiffness(Kd, Kw),
        "lumped_mass_kg": Kd / (2 * math.pi * f1) ** 2,
    }


# --- vibration: Hermite finite elements -----------------------------------------------
def anisotropy(drill: Drill) -> float:
    """max(Izz, Iyy) / min(Izz, Iyy) of the section (1 for a square or round one)."""
    return max(drill.Izz, drill.Iyy) / min(drill.Izz, drill.Iyy)


def default_elements(drill: Drill, coupling=True) -> int:
    """Hermite elements for the FE model (about 1e-5 relative on the first frequencies).

    Coupled model: the curvature must follow the turning weak axis, and the
    cubic's linear curvature misses it by O((beta h)^2); the strong axis
    charges that error at Iyy/Izz times the weak-axis rate, so the eigenvalue
    error goes as (Iyy/Izz) (beta h)^4 and the mesh keeps
    (Iyy/Izz)^(1/4) |beta| h fixed. Single-plane model: the curvature
    F(L-x)/(E I_zz(x)) peaks sharply where the weak axis faces the load, on the
    scale of the analytic-strip half-width d of 1/I_zz
    (:func:`drillcore.section.singularity_distance`), so h <= d/6.
    tests/test_twisted.py measures both rates. Never below MIN_ELEMENTS.
    """
    if coupling:
        half_pitches = abs(drill.beta) * drill.length / math.pi
        n = ELEMENTS_PER_HALF_PITCH * half_pitches * anisotropy(drill) ** 0.25
    else:
        n = 6.0 * drill.length / singularity_distance(drill)
    return max(MIN_ELEMENTS, int(math.ceil(n - 1e-9)))


def _hermite(h: float, s):
    """Hermite cubic shape functions on an element of length h at local s in [0, 1]: (N, N'')."""
    s = np.asarray(s, dtype=float)
    N = np.stack([1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, h * (-(s**2) + s**3)], -1)
    N2 = np.stack([-6 + 12 * s, h * (-4 + 6 * s), 6 - 12 * s, h * (-2 + 6 * s)], -1) / h**2
    return N, N2


def _plane_tensor(drill, xi, rel_phase, coupling, planes):
    """Dimensionless section tensor (I / Izz) at xi = x / L, shape xi.shape + (p, p)."""
    I11, I22, I12 = inertia_in_load_frame(drill, np.asarray(xi) * drill.length, rel_phase, 0.0, coupling)
    I11, I22, I12 = I11 / drill.Izz, I22 / drill.Izz, I12 / drill.Izz
    if planes == 1:
        return I11[..., None, None]
    return np.stack([np.stack([I11, I12], -1), np.stack([I12, I22], -1)], -2)


def _check_planes(planes):
    p = require_int("planes", planes, minimum=1)
    if p > 2:
        raise ValueError(f"planes must be 1 or 2, got {planes!r}")
    return p


@dataclass(frozen=True)
class _FEModel:
    """The assembled clamped Hermite model and what its Rayleigh quotient needs (dimensionless)."""

    K: sp.csc_matrix
    M: sp.csc_matrix
    n_elements: int
    per_node: int
    B: np.ndarray  # (g, p, 4p) curvature rows at the Gauss points
    weights: np.ndarray  # (g,) Gauss weights times h
    Ihat: np.ndarray  # (e, g, p, p) section tensor / Izz

    def element_dofs(self, q):
        """Element DOF arrays (e, 4p, ...) of global vectors q (clamped DOFs excluded)."""
        full = np.concatenate([np.zeros((self.per_node,) + q.shape[1:]), q])
        idx = np.arange(self.n_elements)[:, None] * self.per_node + np.arange(2 * self.per_node)[None, :]
        return full[idx]

    def rayleigh(self, q):
        """Rayleigh quotients of the columns of q with the strain energy summed from curvatures.

        q^T K q, formed as sum_e int kappa^T I kappa with kappa = B q_e, keeps
        relative accuracy where the assembled K (condition ~1e11 for the
        thesis drill) would lose it; the quotient's error is quadratic in the
        eigenvector's, so eigsh's rounding (~1e-7) drops out.
        """
        kap = np.einsum("gaj,ejm->egam", self.B, self.element_dofs(q))
        U = np.einsum("g,egam,egab,egbm->m", self.weights, kap, self.Ihat, kap)
        return U / np.einsum("im,im->m", q, self.M @ q)


def _fe_model(drill: Drill, phase=0.0, coupling=True, n_elements=None, planes=2) -> _FEModel:
    _check_drill(drill)
    phase = require_finite("phase", phase)
    coupling = _check_bool("coupling", coupling)
    p = _check_planes(planes)
    ne = default_elements(drill, coupling) if n_elements is None else require_int("n_elements", n_elements, minimum=1)
    h = 1.0 / ne
    t, wg = np.polynomial.legendre.leggauss(FE_GAUSS)
    s, wg = 0.5 * (t + 1.0), 0.5 * wg
    N, N2 = _hermite(h, s)  # (g, 4), ordered (node, k): k = 0 value, 1 slope
    eye = np.eye(p)
    # B[g, a, j]: component a at Gauss point g from element DOF j = (node, plane, k)
    B = np.einsum("gnk,ab->ganbk", N2.reshape(-1, 2, 2), eye).reshape(len(s), p, 4 * p)
    Nm = np.einsum("gnk,ab->ganbk", N.reshape(-1, 2, 2), eye).reshape(len(s), p, 4 * p)
    xi = (np.arange(ne)[:, None] + s[None, :]) * h  # (e, g)
    Ihat = _plane_tensor(drill, xi, phase, coupling, p)  # (e, g, p, p)
    Ke = h * np.einsum("g,gai,egab,gbj->eij", wg, B, Ihat, B)
    Me = h * np.einsum("g,gai,gaj->ij", wg, Nm, Nm)
    per = 2 * p
    n = per * (ne + 1)
    idx = np.arange(ne)[:, None] * per + np.arange(2 * per)[None, :]
    rows = np.broadcast_to(idx[:, :, None], Ke.shape).ravel()
    cols = np.broadcast_to(idx[:, None, :], Ke.shape).ravel()
    K = sp.coo_matrix((Ke.ravel(), (rows, cols)), shape=(n, n)).tocsc()[per:, per:]
    M = sp.coo_matrix((np.broadcast_to(Me, Ke.shape).ravel(), (rows, cols)), shape=(n, n)).tocsc()[per:, per:]
    return _FEModel(K.tocsc(), M.tocsc(), ne, per, B, h * wg, Ihat)


def fe_matrices(drill: Drill, phase=0.0, coupling=True, n_elements=None, planes=2):
    """Assembled dimensionless stiffness and mass matrices (sparse CSC) of the clamped drill.

    Hermite cubics, DOFs per node (v, v', w, w') for ``planes=2`` (slopes per
    unit xi = x/L), (v, v') for ``planes=1`` (the chapter-3 single-plane beam
    with I_zz(x); set ``coupling=False``). K = sum_e int B^T (I/Izz) B dxi with
    the tensor at FE_GAUSS Gauss points per element, B the rows (v'', w'');
    M = sum_e int N^T N dxi. K q = lambda M q with lambda = omega^2 m L^4 / (E Izz);
    the root node's DOFs are removed. Returns (K, M, n_elements).
    """
    model = _fe_model(drill, phase, coupling, n_elements, planes)
    return model.K, model.M, model.n_elements


def _omega_scale(drill: Drill, mass_per_length: float) -> float:
    """omega = sqrt(lambda) * sqrt(E Izz / (m L^4)) [rad/s]."""
    return math.sqrt(drill.E * drill.Izz / (mass_per_length * drill.length**4))


def _lowest_modes(model: _FEModel, n_modes):
    """The n_modes lowest eigenpairs of K q = lambda M q, eigenvalues polished by the Rayleigh quotient.

    eigsh in shift-invert mode about 0 (dense eigh of M q = mu K q for small
    meshes); eigenvectors M-orthonormal.
    """
    K, M = model.K, model.M
    n = K.shape[0]
    if n_modes > n:
        raise ValueError(f"n_modes must be <= {n} for this mesh, got {n_modes}")
    if n <= 60 or n_modes >= n - 1:
        mu, q = eigh(M.toarray(), K.toarray())
        q = q[:, ::-1][:, :n_modes]
    else:
        lam, q = eigsh(K, n_modes, M, sigma=0.0, which="LM", tol=0.0, v0=np.ones(n))  # deterministic start
        q = q[:, np.argsort(lam)]
    q = q / np.sqrt(np.einsum("ij,ij->j", q, M @ q))
    lam = model.rayleigh(q)
    order = np.argsort(lam)
    return lam[order], q[:, order]


def _modal_args(drill, mass_per_length, n_modes, phase, coupling):
    _check_drill(drill)
    return (
        require_positive("mass_per_length", mass_per_length),
        require_int("n_modes", n_modes, minimum=1),
        require_finite("phase", phase),
        _check_bool("coupling", coupling),
    )


@dataclass(frozen=True)
class ModeShapes:
    """Natural frequencies [Hz] and mode shapes in both planes.

    ``v[i]``, ``w[i]`` are mode i's displacement along the reference
    direction e1 and across it (e2) at the FE nodes ``x`` [m]; each mode is
    scaled so the largest |u| along the drill is 1 and the tip's larger
    component is positive.
    """

    frequencies: np.ndarray
    x: np.ndarray
    v: np.ndarray
    w: np.ndarray

    @property
    def cross_fraction(self) -> np.ndarray:
        """Share of each mode's tip motion across e1: |w(L)| / |u(L)|."""
        return np.abs(self.w[:, -1]) / np.hypot(self.v[:, -1], self.w[:, -1])


def _fe_solve(drill, mass_per_length, n_modes, phase, coupling, n_elements):
    planes = 2 if coupling else 1
    model = _fe_model(drill, phase, coupling, n_elements, planes)
    lam, q = _lowest_modes(model, n_modes)
    omega = np.sqrt(lam) * _omega_scale(drill, mass_per_length)
    return omega / (2.0 * math.pi), q, model.n_elements, planes


def natural_frequencies(
    drill: Drill, mass_per_length, n_modes=4, phase=0.0, coupling=True, n_elements=None, method="fe", n_terms=None
) -> np.ndarray:
    """The first ``n_modes`` natural frequencies [Hz] of the clamped-free twisted drill.

    The two-plane form of eq 3.1, m u_tt + (E I(x) u'')'' = 0 with the full
    inertia tensor. With ``coupling=False`` it is the chapter-3 single-plane
    model (eq 3.1 with I_zz(x) of eq 2.14, in the plane of the reference
    direction only; ``phase`` as in chapter 2). The coupled frequencies do not
    depend on ``phase``: turning the whole drill about its axis changes nothing.

    Parameters
    ----------
    drill : Drill
    mass_per_length : float
        m [mass/length], e.g. ``drill.mass_per_length()`` for the D x b steel strip.
    n_modes : int
    phase : float
        Phi [rad], the section's orientation at the root.
    coupling : bool
        False: the single-plane model of chapter 3.
    n_elements : int, optional
        Hermite elements for ``method="fe"`` (default :func:`default_elements`).
    method : {"fe", "ritz", "shooting"}
        Hermite-cubic finite elements (default); a Legendre-Ritz method
        (spectral: curvature expanded in ``n_terms`` Legendre polynomials per
        plane; coupled model only); or the determinant of the harmonic ODE's
        free-end conditions swept in frequency (no discretisation in x at all).
    """
    mass_per_length, n_modes, phase, coupling = _modal_args(drill, mass_per_length, n_modes, phase, coupling)
    require_choice("method", method, MODAL_METHODS)
    if method == "shooting":
        lam = shooting_eigenvalues(drill, n_modes, phase, coupling)
    elif method == "ritz":
        lam = ritz_eigenvalues(drill, n_modes, phase, coupling, n_terms)
    else:
        return _fe_solve(drill, mass_per_length, n_modes, phase, coupling, n_elements)[0]
    return np.sqrt(lam) * _omega_scale(drill, mass_per_length) / (2.0 * math.pi)


def mode_shapes(drill: Drill, mass_per_length, n_modes=4, phase=0.0, coupling=True, n_elements=None) -> ModeShapes:
    """Frequencies [Hz] and FE mode shapes (v, w) at the nodes, see :class:`ModeShapes`.

    With ``coupling=False`` (chapter 3) the modes lie in the reference plane: w = 0.
    """
    mass_per_length, n_modes, phase, coupling = _modal_args(drill, mass_per_length, n_modes, phase, coupling)
    f, q, ne, planes = _fe_solve(drill, mass_per_length, n_modes, phase, coupling, n_elements)
    per = 2 * planes
    full = np.vstack([np.zeros((per, n_modes)), q])  # the clamped root
    v = full[0::per].T
    w = full[2::per].T if planes == 2 else np.zeros_like(v)
    amp = np.hypot(v, w).max(axis=1, keepdims=True)
    tip = np.where(np.abs(v[:, -1]) >= np.abs(w[:, -1]), v[:, -1], w[:, -1])[:, None]
    sign = np.where(tip < 0, -1.0, 1.0)
    x = np.linspace(0.0, drill.length, ne + 1)
    return ModeShapes(f, x, sign * v / amp, sign * w / amp)


def tip_receptance(
    drill: Drill,
    mass_per_length,
    frequencies_hz,
    phase=0.0,
    load_angle=0.0,
    coupling=True,
    n_elements=None,
    loss_factor=0.0,
) -> np.ndarray:
    """Tip displacement per unit harmonic tip force [m/N], along and across the load.

    The forced problem of eqs 3.6-3.9 (the sweep of thesis fig 3.1) on the
    two-plane FE model: ((1 + i eta) K - lambda M) q = f for each frequency,
    shape (len(frequencies), 2); complex when ``loss_factor`` eta > 0. Its
    peaks sit at :func:`natural_frequencies`.
    """
    _check_drill(drill)
    mass_per_length = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    load_angle = require_finite("load_angle", load_angle)
    coupling = _check_bool("coupling", coupling)
    eta = require_nonnegative("loss_factor", loss_factor)
    f = np.asarray(frequencies_hz, dtype=float).ravel()
    if not np.all(np.isfinite(f) & (f >= 0)):
        raise ValueError("frequencies_hz must be finite and >= 0")
    planes = 2 if coupling else 1
    K, M, _ = fe_matrices(drill, phase - load_angle, coupling, n_elements, planes)
    per = 2 * planes
    rhs = np.zeros(K.shape[0])
    rhs[-per] = 1.0  # unit load along e1 at the tip
    lam_f = (2.0 * math.pi * f / _omega_scale(drill, mass_per_length)) ** 2
    Kc = K * (1.0 + 1j * eta) if eta > 0 else K
    out = np.zeros((f.size, 2), dtype=complex if eta > 0 else float)
    for i, lf in enumerate(lam_f):
        q = splu((Kc - lf * M).tocsc()).solve(rhs.astype(out.dtype))
        out[i, 0] = q[-per]
        if planes == 2:
            out[i, 1] = q[-per + 2]
    return out * _bvp_scale(drill)  # dimensionless -> m/N


# --- vibration: Legendre-Ritz (spectral) ------------------------------------------------
def ritz_eigenvalues(drill: Drill, n_modes=4, phase=0.0, coupling=True, n_terms=None):
    """Dimensionless eigenvalues lambda = omega^2 m L^4/(E Izz) by a Legendre-Ritz method.

    The curvature of each plane is expanded in Legendre polynomials of
    2 xi - 1, u'' = sum c_k P_k, so u = sum c_k phi_k with phi_k the double
    integral from the clamp (u(0) = u'(0) = 0 built in). Stiffness
    int P_i (I/Izz) P_j dxi is well conditioned (the Legendre Gram matrix times
    the bounded tensor), mass int phi_i phi_j dxi is exact by Gauss-Legendre.
    Convergence is spectral because the coupled curvature I(x)^{-1} m(x) is an
    entire function (I^{-1} is a trigonometric polynomial); ``n_terms`` per
    plane defaults to 24 plus 4 per half pitch.

    Coupled model only: the single-plane curvature m / I_zz(x) has poles at
    the distance d of :func:`drillcore.section.singularity_distance` from the
    axis, where a polynomial basis converges like exp(-2 N d / L) (hundreds
    of terms for the thesis drill); use the FE or shooting routes for it.
    """
    _check_drill(drill)
    n_modes = require_int("n_modes", n_modes, minimum=1)
    phase = require_finite("phase", phase)
    coupling = _check_bool("coupling", coupling)
    if not coupling:
        raise ValueError(
            "method='ritz' needs coupling=True (the single-plane curvature is not smooth enough "
            "for a global polynomial basis); use method='fe' or 'shooting'"
        )
    half_pitches = abs(drill.beta) * drill.length / math.pi
    nt = (24 + int(math.ceil(4 * half_pitches))) if n_terms is None else require_int("n_terms", n_terms, minimum=2)
    p = 2 if coupling else 1
    if n_modes > p * nt:
        raise ValueError(f"n_modes must be <= {p * nt} for n_terms={nt}, got {n_modes}")
    nq = 2 * nt + 2 * int(math.ceil(abs(drill.beta) * drill.length)) + 24
    t, wq = np.polynomial.legendre.leggauss(nq)
    xi, wq = 0.5 * (t + 1.0), 0.5 * wq
    P = np.polynomial.legendre.legvander(t, nt - 1)  # (q, k) curvature basis
    ints = np.polynomial.legendre.legint(np.eye(nt), m=2, lbnd=-1, axis=0) / 4.0  # d xi = dt / 2, twice
    Phi = np.polynomial.legendre.legval(t, ints).T  # (q, k) displacement basis
    Ihat = _plane_tensor(drill, xi, phase, coupling, p)  # (q, p, p)
    K = np.einsum("q,qi,qab,qj->aibj", wq, P, Ihat, P).reshape(p * nt, p * nt)
    M1 = np.einsum("q,qi,qj->ij", wq, Phi, Phi)
    M = np.kron(np.eye(p), M1)
    mu = eigh(M, K, eigvals_only=True)
    return np.sort(1.0 / mu[::-1][:n_modes])


# --- vibration: shooting on the harmonic ODE ------------------------------------------
def _shoot_matrix(drill, lams, rel_phase, coupling, planes, rtol=1e-11):
    """Free-end matrix D(lambda) for each lambda: columns = unit initial (m, q) at the clamp.

    Dimensionless harmonic ODE (per plane component): u' = p, p' = I^{-1} m,
    m' = q, q' = lambda u with u(0) = p(0) = 0; D = [m(1); q(1)].
    """
    lams = np.atleast_1d(np.asarray(lams, dtype=float))
    nl, p = lams.size, planes
    y0 = np.zeros((nl, 4 * p, 2 * p))
    y0[:, 2 * p :, :] = np.eye(2 * p)

    def rhs(xi, y):
        Y = y.reshape(nl, 4 * p, 2 * p)
        u, pp, m, q = Y[:, :p], Y[:, p : 2 * p], Y[:, 2 * p : 3 * p], Y[:, 3 * p :]
        A = np.linalg.inv(_plane_tensor(drill, np.array(xi), rel_phase, coupling, p))
        dp = np.einsum("ab,lbj->laj", A, m)
        return np.concatenate([pp, dp, q, lams[:, None, None] * u], axis=1).ravel()

    sol = solve_ivp(rhs, (0.0, 1.0), y0.ravel(), method="DOP853", rtol=rtol, atol=1e-14)
    if not sol.success:
        raise RuntimeError(f"shooting integration failed: {sol.message}")
    return sol.y[:, -1].reshape(nl, 4 * p, 2 * p)[:, 2 * p :, :]


def _shoot_det(drill, lams, rel_phase, coupling, planes):
    return np.linalg.det(_shoot_matrix(drill, lams, rel_phase, coupling, planes))


def shooting_eigenvalues(drill: Drill, n_modes=4, phase=0.0, coupling=True, step=0.04):
    """Dimensionless eigenvalues lambda = omega^2 m L^4/(E Izz) by shooting.

    det D(lambda) is swept on a grid uniform in lambda^(1/4) (steps of
    ``step``, small against the spacing of the roots), sign changes bracket the
    roots, and brentq polishes each. A section with Izz = Iyy has every root
    double (det does not change sign there), so it is solved one plane at a
    time and each root listed twice.
    """
    _check_drill(drill)
    n_modes = require_int("n_modes", n_modes, minimum=1)
    phase = require_finite("phase", phase)
    coupling = _check_bool("coupling", coupling)
    step = require_positive("step", step)
    planes = 2 if coupling else 1
    if coupling and math.isclose(drill.Izz, drill.Iyy, rel_tol=1e-12):
        lam = shooting_eigenvalues(drill, (n_modes + 1) // 2, phase, False, step)
        return np.repeat(lam, 2)[:n_modes]
    roots = []
    lo = 0.5 * min(1.0, (min(drill.Izz, drill.Iyy) / drill.Izz) ** 0.25)  # below the weakest first root
    while len(roots) < n_modes:
        grid = np.arange(lo, lo + 4.0 + 0.5 * step, step)
        dets = _shoot_det(drill, grid**4, phase, coupling, planes)
        flips = np.nonzero(np.sign(dets[:-1]) * np.sign(dets[1:]) < 0)[0]
        for i in flips:
            r = brentq(
                lambda b: float(_shoot_det(drill, [b**4], phase, coupling, planes)[0]),
                grid[i],
                grid[i + 1],
                xtol=1e-13,
                rtol=1e-13,
            )
            roots.append(r**4)
        lo = grid[-1]
        if lo > 400.0:
            raise RuntimeError(f"shooting found only {len(roots)} roots below lambda^(1/4) = 400")
    return np.array(sorted(roots)[:n_modes])


def uniform_cantilever_roots(n: int) -> np.ndarray:
    """beta_n L of the uniform clamped-free beam, roots of 1 + cos(b) cosh(b) = 0 (1.87510407, 4.69409113, ...):
    :func:`drillcore.modal.cantilever_beta_L`, under the name this module has always given it."""
    return cantilever_beta_L(require_int("n", n, minimum=1))
