"""The thesis's route of chapter 3: the harmonic response of the twisted drill (section 3.3.1, eqs 3.6-3.10).

With y = Y(x) cos(omega t) and a tip force F cos(omega t), eq 3.1 becomes the boundary-value problem
of eqs 3.7-3.9, solved at each forcing frequency; the peaks of |Y(L)| against frequency are the
natural frequencies. ``method="shooting"`` solves the linear BVP exactly by superposition of the two
fundamental solutions that satisfy the clamp, integrated with DOP853 in the equivalent first-order
form (y, y', M = E I y'', V = M'), vectorised over all frequencies; ``method="bvp"`` hands eq 3.9 as
printed, y'''' + j y''' + g y'' - (m omega^2 / E) h y = 0 with j, g, h of eq 3.10, to scipy's
``solve_bvp`` (Matlab's bvp4c in the thesis). Undamped, each peak is a pole of Y(L): it is located to
machine precision as the zero of the characteristic determinant (equivalently of 1/Y(L)) between the
grid points bracketing it (:func:`refine_peaks`, Illinois steps on all peaks at once).
:func:`printed_eq39_resonances` integrates the inertia as eqs 3.5-3.10 print it, for comparison.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_bvp, solve_ivp
from scipy.optimize import brentq

from ..numerics.axes import axes_or_new
from ..params import MM, Drill, require_choice, require_finite, require_int, require_nonnegative, require_positive
from ..section import Izz_along, dIzz_dx, orientation
from ..static import panel_count
from .closed_form import normalise_shapes

__all__ = [
    "RESPONSE_METHODS",
    "SHOOT_RTOL",
    "characteristic_determinant",
    "PRINTED_FORMS",
    "printed_eq39_determinant",
    "printed_eq39_resonances",
    "harmonic_tip_response",
    "harmonic_response",
    "resonance_mode_shape",
    "refine_peaks",
    "refine_peak",
    "Sweep",
    "harmonic_sweep",
]

RESPONSE_METHODS = ("shooting", "bvp")

#: Relative tolerance of the DOP853 shooting integration.
SHOOT_RTOL = 1e-11


def _freqs(freq_Hz, name="freq_Hz"):
    f = np.atleast_1d(np.asarray(freq_Hz, dtype=float))
    if f.ndim != 1 or f.size == 0 or not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ValueError(f"{name} must be finite frequencies >= 0 Hz, got {freq_Hz!r}")
    return f


def _scales(drill, m, f):
    """EI0 = E Izz (the weak axis), lambda = m omega^2 L^4 / EI0 (dimensionless)."""
    EI0 = drill.E * drill.Izz
    return EI0, m * (2.0 * math.pi * f) ** 2 * drill.length**4 / EI0


def _shoot(drill, phase, lam, xi_eval=None, rtol=SHOOT_RTOL):
    """Fundamental solutions of u' = A u on xi in [0, 1], u = (Y, Y', Mt, Vt), for each lambda.

    Y = y / L, Mt = M L / EI0, Vt = V L^2 / EI0:  Y' = Y', Y'' = r Mt, Mt' = Vt,
    Vt' = lambda Y with r = EI0 / EI(x). Columns start from (0, 0, 1, 0) and
    (0, 0, 0, 1), the two solutions that satisfy the clamp. Returns an array
    (4, 2, n_lambda) at xi = 1, or (4, 2, n_lambda, n_eval) at ``xi_eval``.
    """
    L = drill.length
    lam = np.asarray(lam, dtype=float)
    nl = lam.size
    u0 = np.zeros((4, 2, nl))
    u0[2, 0] = 1.0
    u0[3, 1] = 1.0

    # r(xi) = Izz / I_zz(x) of eq 2.14 written as 1 / (A + B cos 2(beta x + Phi)), for speed
    A = 0.5 * (drill.Izz + drill.Iyy) / drill.Izz
    B = 0.5 * (drill.Izz - drill.Iyy) / drill.Izz
    k2, p2 = 2.0 * drill.beta * L, 2.0 * phase
    out = np.empty((4, 2, nl))

    def rhs(xi, u):
        u = u.reshape(4, 2, nl)
        out[0] = u[1]
        np.multiply(u[2], 1.0 / (A + B * math.cos(k2 * xi + p2)), out=out[1])
        out[2] = u[3]
        np.multiply(lam, u[0], out=out[3])
        return out.ravel().copy()

    span = 2.0 * max(1, panel_count(drill, 0.0, L))
    sol = solve_ivp(
        rhs,
        (0.0, 1.0),
        u0.ravel(),
        method="DOP853",
        rtol=rtol,
        atol=rtol * 1e-3,
        t_eval=None if xi_eval is None else xi_eval,
        max_step=1.0 / span,
    )
    if not sol.success:
        raise RuntimeError(f"shooting integration failed for {drill.describe()}: {sol.message}")
    if xi_eval is None:
        return sol.y[:, -1].reshape(4, 2, nl)
    return sol.y.reshape(4, 2, nl, -1)


def _tip_from_fundamental(U, q):
    """Tip Y(1) and determinant D for the tip conditions Mt(1) = 0, Vt(1) = q."""
    Ya, Yb = U[0, 0], U[0, 1]
    Ma, Mb = U[2, 0], U[2, 1]
    Va, Vb = U[3, 0], U[3, 1]
    D = Ma * Vb - Mb * Va
    with np.errstate(divide="ignore", invalid="ignore"):
        Y = q * (Ma * Yb - Mb * Ya) / D
    return Y, D


def characteristic_determinant(drill: Drill, mass_per_length, freq_Hz, phase=0.0) -> np.ndarray:
    """D(f) = M_a V_b - M_b V_a at the tip (dimensionless); its zeros are the natural frequencies.

    The free-tip conditions M(L) = V(L) = 0 on the two clamp-satisfying
    fundamental solutions have a non-trivial solution exactly when D = 0; the
    forced tip response is Y(L) = N(f) / D(f), so the peaks of fig 3.1 are the zeros of D.
    """
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    f = _freqs(freq_Hz)
    _, lam = _scales(drill, m, f)
    return _tip_from_fundamental(_shoot(drill, phase, lam), 1.0)[1]


def _eq39_bvp(drill, m, f, phase, force, n_eval=None, tol=1e-7):
    """Solve eq 3.9 as printed (j, g, h of eq 3.10, with I of eq 2.14) with solve_bvp.

    Scaled: xi = x / L, y = s u with s = F L^3 / (E Izz);
    u'''' + L j u''' + L^2 g u'' - lambda (Izz / I) u = 0,
    u(0) = u'(0) = 0, u''(1) = 0, u'''(1) = Izz / I(L) (the tip shear F).
    """
    L = drill.length
    _, lam = _scales(drill, m, np.array([f]))
    lam = float(lam[0])
    s_scale = force * L**3 / (drill.E * drill.Izz)
    beta = drill.beta

    def coeffs(xi):
        x = xi * L
        I = Izz_along(drill, x, phase)
        I1 = dIzz_dx(drill, x, phase)
        I2 = 2.0 * beta**2 * (drill.Iyy - drill.Izz) * np.cos(2.0 * orientation(drill, x, phase))
        return 2.0 * I1 / I, I2 / I, drill.Izz / I  # j, g, h (x) Izz of eq 3.10

    def fun(xi, u):
        j, g, h = coeffs(xi)
        return np.vstack([u[1], u[2], u[3], -L * j * u[3] - L**2 * g * u[2] + lam * h * u[0]])

    def jac(xi, u):
        j, g, h = coeffs(xi)
        J = np.zeros((4, 4, xi.size))
        J[0, 1] = J[1, 2] = J[2, 3] = 1.0
        J[3, 0], J[3, 2], J[3, 3] = lam * h, -(L**2) * g, -L * j
        return J

    tip = drill.Izz / float(Izz_along(drill, L, phase))

    def bc(ua, ub):
        return np.array([ua[0], ua[1], ub[2], ub[3] - tip])

    Ja, Jb = np.zeros((4, 4)), np.zeros((4, 4))
    Ja[0, 0] = Ja[1, 1] = Jb[2, 2] = Jb[3, 3] = 1.0

    def bc_jac(ua, ub):
        return Ja, Jb

    n0 = max(41, 8 * panel_count(drill, 0.0, L) + 1)
    xi0 = np.linspace(0.0, 1.0, n0)
    u0 = np.vstack([-(xi0**2) * (3 - xi0) / 6, -xi0 * (2 - xi0) / 2, -(1 - xi0), np.ones_like(xi0)])
    sol = solve_bvp(fun, bc, xi0, u0, fun_jac=jac, bc_jac=bc_jac, tol=tol, max_nodes=200000, bc_tol=1e-12)
    if not sol.success:
        raise RuntimeError(f"solve_bvp (eq 3.9) did not converge at {f:z.3f} Hz: {sol.message}")
    if n_eval is None:
        return s_scale * float(sol.sol(1.0)[0])
    xi = np.linspace(0.0, 1.0, n_eval)
    return xi * L, s_scale * sol.sol(xi)[0]


PRINTED_FORMS = ("literal", "consistent")


def printed_eq39_determinant(drill: Drill, mass_per_length, freq_Hz, phase=0.0, form: str = "literal") -> np.ndarray:
    """Free-end determinant of eq 3.9 with the inertia *as printed* in eqs 3.5-3.10 (discrepancy 3.4).

    Eqs 3.5-3.10 write the denominator as Q cos^2(theta) + Iyy (Q = Iyy - Izz, theta = beta x + Phi;
    eq 3.2, not eq 2.14). ``form="literal"``: the equation exactly as printed, with eq 3.4's
    numerators j = 2 beta Q sin 2theta / den, g = 2 beta^2 Q cos 2theta / den (the derivatives of
    eq 2.14, not of the printed denominator: the operator is not self-adjoint).
    ``form="consistent"``: the printed I(x) with its own derivatives, i.e. (E I y'')'' = m omega^2 y
    with I = Q cos^2 + Iyy. The zeros of D(f) under y(0) = y'(0) = 0 and y'' = y''' = 0 at the
    tip are the resonances that form would show; used only to test which inertia the thesis's
    code used.
    """
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    if form not in PRINTED_FORMS:
        raise ValueError(f"form must be one of {PRINTED_FORMS}, got {form!r}")
    f = _freqs(freq_Hz)
    _, lam = _scales(drill, m, f)
    L, b, Q = drill.length, drill.beta, drill.Iyy - drill.Izz
    sgn = 1.0 if form == "literal" else -1.0
    nl = lam.size
    u0 = np.zeros((4, 2, nl))
    u0[2, 0] = 1.0
    u0[3, 1] = 1.0

    def rhs(xi, u):
        u = u.reshape(4, 2, nl)
        th = b * L * xi + phase
        den = Q * math.cos(th) ** 2 + drill.Iyy
        j = sgn * 2.0 * b * Q * math.sin(2.0 * th) / den
        g = sgn * 2.0 * b * b * Q * math.cos(2.0 * th) / den
        y4 = -L * j * u[3] - L * L * g * u[2] + lam * (drill.Izz / den) * u[0]
        return np.stack([u[1], u[2], u[3], y4]).ravel()

    span = 2.0 * max(1, panel_count(drill, 0.0, L))
    sol = solve_ivp(
        rhs, (0.0, 1.0), u0.ravel(), method="DOP853", rtol=SHOOT_RTOL, atol=SHOOT_RTOL * 1e-3, max_step=1.0 / span
    )
    if not sol.success:
        raise RuntimeError(f"printed eq 3.9 integration failed: {sol.message}")
    U = sol.y[:, -1].reshape(4, 2, nl)
    return U[2, 0] * U[3, 1] - U[2, 1] * U[3, 0]


def printed_eq39_resonances(
    drill: Drill, mass_per_length, f_max_Hz, phase=0.0, form: str = "literal", n: int = 601
) -> np.ndarray:
    """Real resonances [Hz] below ``f_max_Hz`` of eq 3.9 with the printed inertia (:func:`printed_eq39_determinant`).

    The sign changes of D on ``n`` frequencies in (0, f_max], each refined by Brent's method.
    """
    fmax = require_positive("f_max_Hz", f_max_Hz)
    n = require_int("n", n, minimum=3)
    f = np.linspace(fmax / n, fmax, n)
    D = printed_eq39_determinant(drill, mass_per_length, f, phase, form)
    idx = np.nonzero(np.sign(D[:-1]) * np.sign(D[1:]) < 0)[0]

    def d1(fk):
        return float(printed_eq39_determinant(drill, mass_per_length, [fk], phase, form)[0])

    return np.array([brentq(d1, f[i], f[i + 1], xtol=1e-10, rtol=1e-13) for i in idx])


def harmonic_tip_response(
    drill: Drill, mass_per_length, freq_Hz, phase=0.0, force=1.0, method: str = "shooting"
) -> np.ndarray:
    """Signed tip amplitude Y(L) [m] for a tip force ``force`` cos(2 pi f t), eqs 3.6-3.9.

    Y changes sign through each natural frequency (a pole of the undamped
    response); |Y| is the "displacement amplitude" of fig 3.1. At f = 0 it is
    the static tip deflection of :func:`drillcore.static.tip_deflection`.
    ``method="shooting"`` (all frequencies in one vectorised integration) or
    ``"bvp"`` (solve_bvp on eq 3.9 as printed, one frequency at a time).
    """
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    require_choice("method", method, RESPONSE_METHODS)
    f = _freqs(freq_Hz)
    if method == "bvp":
        return np.array([_eq39_bvp(drill, m, fk, phase, force) for fk in f])
    EI0, lam = _scales(drill, m, f)
    Y, _ = _tip_from_fundamental(_shoot(drill, phase, lam), force * drill.length**2 / EI0)
    return drill.length * Y


def harmonic_response(
    drill: Drill, mass_per_length, freq_Hz, phase=0.0, force=1.0, *, n: int = 201, method: str = "shooting"
):
    """(x [m], Y(x) [m]): the forced deflection along the drill at one forcing frequency."""
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    n = require_int("n", n, minimum=2)
    require_choice("method", method, RESPONSE_METHODS)
    f = _freqs(freq_Hz)
    if f.size != 1:
        raise ValueError(f"freq_Hz must be a single frequency here, got {f.size}")
    if method == "bvp":
        return _eq39_bvp(drill, m, float(f[0]), phase, force, n_eval=n)
    EI0, lam = _scales(drill, m, f)
    xi = np.linspace(0.0, 1.0, n)
    U = _shoot(drill, phase, lam, xi_eval=xi)[:, :, 0, :]  # (4, 2, n)
    q = force * drill.length**2 / EI0
    Ma, Mb, Va, Vb = U[2, 0, -1], U[2, 1, -1], U[3, 0, -1], U[3, 1, -1]
    D = Ma * Vb - Mb * Va
    a, b = -Mb * q / D, Ma * q / D
    return xi * drill.length, drill.length * (a * U[0, 0] + b * U[0, 1])


def resonance_mode_shape(drill: Drill, mass_per_length, freq_Hz, phase=0.0, n: int = 201):
    """(x, shape) of the free vibration at a natural frequency ``freq_Hz`` from the continuous equation.

    At a zero of the characteristic determinant the clamp-satisfying solution
    with M(L) = 0, a Y_a + b Y_b with (a, b) = (M_b, -M_a), also has V(L) = 0:
    it is the mode shape of eq 3.9 (the second route to figs 3.2, 3.3).
    Normalised as :func:`mode_shapes`.
    """
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    n = require_int("n", n, minimum=2)
    f = _freqs(freq_Hz)
    _, lam = _scales(drill, m, f[:1])
    xi = np.linspace(0.0, 1.0, n)
    U = _shoot(drill, phase, lam, xi_eval=xi)[:, :, 0, :]
    a, b = U[2, 1, -1], -U[2, 0, -1]
    return xi * drill.length, normalise_shapes([a * U[0, 0] + b * U[0, 1]])[0]


def refine_peaks(drill: Drill, mass_per_length, f_lo, f_hi, phase=0.0, xtol_rel=1e-12) -> np.ndarray:
    """Natural frequencies [Hz] in the brackets [f_lo[i], f_hi[i]]: the zeros of D(f), the poles of |Y(L)|.

    Each bracket must hold one sign change of the characteristic determinant
    (one peak of the sweep). All brackets are refined together by the Illinois
    (modified regula falsi) method, one vectorised shooting integration per step,
    until the step is below ``xtol_rel`` relative.
    """
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    a = np.atleast_1d(np.asarray(f_lo, dtype=float)).copy()
    b = np.atleast_1d(np.asarray(f_hi, dtype=float)).copy()
    if a.shape != b.shape or a.ndim != 1 or not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise ValueError("f_lo and f_hi must be finite frequencies of the same length")
    if np.any(a < 0) or np.any(b <= a):
        raise ValueError(f"each bracket needs 0 <= f_lo < f_hi, got f_lo={f_lo!r}, f_hi={f_hi!r}")
    D = lambda f: characteristic_determinant(drill, m, f, phase)  # noqa: E731
    Da, Db = D(a), D(b)
    if np.any(Da * Db > 0):
        bad = np.nonzero(Da * Db > 0)[0][0]
        raise ValueError(f"f_lo={a[bad]:z.6g} Hz and f_hi={b[bad]:z.6g} Hz do not bracket a natural frequency")
    root = np.where(Da == 0, a, np.where(Db == 0, b, np.nan))
    todo = np.isnan(root)
    for _ in range(100):
        if not todo.any():
            break
        i = np.nonzero(todo)[0]
        c = (a[i] * Db[i] - b[i] * Da[i]) / (Db[i] - Da[i])
        Dc = D(c)
        step = np.abs(c - b[i])
        flip = Dc * Db[i] < 0
        a[i] = np.where(flip, b[i], a[i])
        Da[i] = np.where(flip, Db[i], 0.5 * Da[i])  # Illinois: halve the stale end
        b[i], Db[i] = c, Dc
        done = (Dc == 0) | (step <= xtol_rel * c) | (np.abs(b[i] - a[i]) <= xtol_rel * c)
        root[i[done]] = c[done]
        todo[i[done]] = False
    if todo.any():
        raise RuntimeError("peak refinement did not converge")
    return root


def refine_peak(drill: Drill, mass_per_length, f_lo, f_hi, phase=0.0, xtol_rel=1e-12) -> float:
    """The natural frequency [Hz] between ``f_lo`` and ``f_hi`` (one peak of the sweep); see :func:`refine_peaks`."""
    lo, hi = require_nonnegative("f_lo", f_lo), require_positive("f_hi", f_hi)
    if not hi > lo:
        raise ValueError(f"f_hi must exceed f_lo, got f_lo={f_lo!r}, f_hi={f_hi!r}")
    return float(refine_peaks(drill, mass_per_length, [lo], [hi], phase, xtol_rel)[0])


@dataclass(frozen=True)
class Sweep:
    """A forcing-frequency sweep of the tip response (fig 3.1) and its peaks."""

    freq_Hz: np.ndarray  #: the forcing frequencies [Hz]
    tip: np.ndarray  #: signed tip amplitude Y(L) [m]
    determinant: np.ndarray  #: D(f), dimensionless
    peaks_grid_Hz: np.ndarray  #: grid frequency of the largest |Y(L)| at each peak
    peaks_Hz: np.ndarray  #: the peaks refined to the zeros of D

    @property
    def amplitude(self) -> np.ndarray:
        """|Y(L)| [m], the displacement amplitude of fig 3.1."""
        return np.abs(self.tip)

    def to_record(self) -> dict:
        """Plain data for ``Record.set``: the peaks, refined and on the grid [Hz]."""
        return {"peaks_Hz": self.peaks_Hz.tolist(), "peaks_grid_Hz": self.peaks_grid_Hz.tolist()}

    def plot_amplitude(self, ax=None, fmt: str | None = None, **style):
        """|Y(L)| [mm] against the forcing frequency [Hz] on a log scale (fig 3.1)."""
        ax = axes_or_new(ax)
        return ax.semilogy(self.freq_Hz, self.amplitude / MM, *([fmt] if fmt else []), **style)


def harmonic_sweep(
    drill: Drill, mass_per_length, f_max_Hz, phase=0.0, force=1.0, *, n: int = 1201, f_min_Hz=0.0, refine: bool = True
) -> Sweep:
    """Tip response on ``n`` evenly spaced forcing frequencies in [f_min, f_max] and its peaks.

    The thesis's method (section 3.3.1). Each peak is bracketed by the two grid
    points between which D(f) changes sign and refined with :func:`refine_peaks`.
    """
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    n = require_int("n", n, minimum=3)
    fmin = require_nonnegative("f_min_Hz", f_min_Hz)
    fmax = require_positive("f_max_Hz", f_max_Hz)
    if not fmax > fmin:
        raise ValueError(f"f_max_Hz must exceed f_min_Hz, got {f_min_Hz!r} and {f_max_Hz!r}")
    f = np.linspace(fmin, fmax, n)
    EI0, lam = _scales(drill, m, f)
    Y, D = _tip_from_fundamental(_shoot(drill, phase, lam), force * drill.length**2 / EI0)
    tip = drill.length * Y
    idx = np.nonzero(np.sign(D[:-1]) * np.sign(D[1:]) < 0)[0]
    idx = np.union1d(idx, np.nonzero(D[:-1] == 0)[0])  # a grid point exactly on a root
    grid = np.array([f[i] if abs(tip[i]) >= abs(tip[i + 1]) else f[i + 1] for i in idx])
    refined = refine_peaks(drill, m, f[idx], f[idx + 1], phase) if refine and idx.size else np.array([])
    return Sweep(f, tip, D, grid, refined)
