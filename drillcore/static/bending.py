"""Static bending of the twisted drill as a cantilever with a tip load (thesis ch. 2).

The drill is clamped at the shank end x = 0 and loaded at the tip x = L by a
force ``force`` [N] in the fixed vertical direction. The thesis's bending
equation (eq 2.15) with the section inertia of eq 2.14,

    y''(x) = -F (L - x) / (E I_zz(x)),
    I_zz(x) = Izz cos^2(beta x + Phi) + Iyy sin^2(beta x + Phi),

is solved two independent ways:

* ``method="quad"``: the curvature is integrated twice by composite
  Gauss-Legendre quadrature (panels sized from the analytic strip of
  1/I_zz, see :func:`drillcore.section.singularity_distance`), so the tip
  deflection is -F/E * int_0^L (L-x)^2 / I_zz(x) dx.
* ``method="bvp"``: the boundary-value problem of eq 2.16 is handed to
  :func:`scipy.integrate.solve_bvp`, as the thesis did with Matlab's BVP
  solver. State (y, y', M, V) with y'' = M/(E I_zz), M' = V, V' = 0 and the
  four cantilever conditions y(0) = y'(0) = 0, M(L) = 0, V(L) = F. (The
  thesis writes the last one as d^3y/dx^3 = F, which is not dimensionally a
  shear condition; the shear (E I y'')' = F is what a tip load imposes.)

Sign convention: every deflection here is y, measured along the fixed upward axis Y, and a
positive ``force`` pushes the tip down (along -Y), so the deflection of a downward load is negative,
as the thesis prints it. (:func:`drillcore.twisted.tip_displacement` instead measures the tip's
displacement along the load and across it, positive along the load: the same tip of a unit downward
load is ``-tip_deflection`` there.)
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_bvp
from scipy.optimize import minimize_scalar

from ..numerics import GL_ORDER, gauss_legendre
from ..numerics.axes import axes_or_new
from ..params import MM, Drill, require_choice, require_finite, require_int, require_positive, to_deg
from ..section import Izz_along, singularity_distance

__all__ = [
    "METHODS",
    "cantilever_tip_deflection",
    "uniform_cantilever_curve",
    "panel_count",
    "curvature",
    "tip_deflection",
    "LargeDeflectionWarning",
    "SMALL_DEFLECTION_LIMIT",
    "check_small_deflection",
    "tip_deflection_quadrature",
    "tip_deflection_bvp",
    "bvp_solution",
    "tip_deflection_vs_phase",
    "DeflectionCurve",
    "deflection_curve",
    "CURVE_QUANTITIES",
    "PhaseExtremes",
    "phase_extremes",
    "CHARACTERISTIC_DEFINITIONS",
    "characteristic_phase",
    "characteristic_tip_deflection",
    "eq217_G",
    "eq217_tip_deflection",
    "local_extrema",
    "CriticalLengths",
    "critical_lengths",
]

METHODS = ("quad", "bvp")

#: Gauss-Legendre order per panel; with panels no longer than the analytic-strip
#: width this is converged to machine precision (tests/test_static.py shows it).


def cantilever_tip_deflection(force, length, E, I):
    """delta = -F L^3 / (3 E I), the uniform cantilever of eq 2.9 (signed: down is negative).

    ``length`` may be an array of lengths [m].
    """
    require_finite("force", force)
    require_positive("E", E)
    require_positive("I", I)
    L = np.asarray(length, dtype=float)
    if not np.all(np.isfinite(L) & (L > 0)):
        raise ValueError("length must satisfy 0 < length < inf")
    return -force * L**3 / (3.0 * E * I) if L.ndim else float(-force * L**3 / (3.0 * E * I))


def uniform_cantilever_curve(force, x, length, E, I):
    """y(x) = -F x^2 (3L - x) / (6 E I): the deflection curve of the uniform cantilever (eq 2.9 at x = L)."""
    require_finite("force", force)
    require_positive("length", length)
    require_positive("E", E)
    require_positive("I", I)
    x = np.asarray(x, dtype=float)
    return -force * x**2 * (3.0 * length - x) / (6.0 * E * I)


def panel_count(drill: Drill, a: float, b: float) -> int:
    """Gauss-Legendre panels for [a, b]: none longer than the analytic strip width of 1/I_zz(x)
    (:func:`drillcore.section.singularity_distance`, twice it) nor than an eighth of the pitch."""
    d = singularity_distance(drill)
    h = min(abs(b - a), 2.0 * d, abs(drill.pitch) / 8.0 if drill.twisted else math.inf)
    return max(1, int(math.ceil(abs(b - a) / h - 1e-12)))


def curvature(drill: Drill, x, phase=0.0, force=1.0):
    """y''(x) = -F (L - x) / (E I_zz(x)), eq 2.15 [1/m]."""
    x = np.asarray(x, dtype=float)
    return -force * (drill.length - x) / (drill.E * Izz_along(drill, x, phase))


def tip_deflection(drill: Drill, phase=0.0, force=1.0, method="quad") -> float:
    """Tip deflection y(L) [m] of the twisted cantilever (eqs 2.14-2.16), signed along the fixed +Y axis.

    A downward (positive) ``force`` gives a negative value, as the thesis prints it; its magnitude is
    the single-plane model's displacement along the load (``twisted.tip_displacement`` reports the
    two-plane model's, positive along the load).

    Parameters
    ----------
    drill : Drill
    phase : float
        Phi [rad], the orientation of the section at the fixed end (eq 2.14
        written as I_zz(beta x + Phi)).
    force : float
        Tip load [N]; positive is downward, giving a negative deflection.
    method : {"quad", "bvp"}
        Quadrature of -F/E int (L-x)^2 / I dx, or scipy's BVP solver.
    """
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    require_choice("method", method, METHODS)
    if method == "bvp":
        return tip_deflection_bvp(drill, phase, force)
    return tip_deflection_quadrature(drill, phase, force)


class LargeDeflectionWarning(UserWarning):
    """A deflection outside small-deflection beam theory (the models of chapters 2-4 are linear)."""


SMALL_DEFLECTION_LIMIT = 0.10  #: |tip deflection| / length above which small-deflection theory is not trusted


def check_small_deflection(deflection: float, length: float, limit: float = SMALL_DEFLECTION_LIMIT) -> bool:
    """Warn (:class:`LargeDeflectionWarning`) when |deflection| > ``limit`` x ``length``; True when within.

    Eq 2.15 uses the linear curvature y'' and the undeformed geometry, so a tip deflection above about
    10 % of the length is outside its validity: the numbers are still the linear model's, not the drill's.
    """
    ratio = abs(float(deflection)) / require_positive("length", length)
    if ratio > limit:
        warnings.warn(
            f"tip deflection {abs(deflection) * 1e3:z.4g} mm is {100 * ratio:z.3g} % of the length "
            f"{length * 1e3:z.4g} mm: outside small-deflection theory (limit {100 * limit:zg} %); "
            "the result is the linear model's, not the drill's",
            LargeDeflectionWarning,
            stacklevel=2,
        )
        return False
    return True


def tip_deflection_quadrature(drill: Drill, phase=0.0, force=1.0, n_panels=None, order=GL_ORDER) -> float:
    """-F/E int_0^L (L-x)^2 / I_zz(x) dx by composite Gauss-Legendre (``n_panels`` x ``order`` nodes).

    ``n_panels`` defaults to panels no longer than the analytic strip of 1/I_zz; set it
    (and ``order``) to show convergence.
    """
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    L = drill.length
    n_panels = panel_count(drill, 0.0, L) if n_panels is None else require_int("n_panels", n_panels)
    x, w = gauss_legendre(0.0, L, n_panels, require_int("order", order))
    return float(-force / drill.E * np.sum(w * (L - x) ** 2 / Izz_along(drill, x, phase)))


def tip_deflection_bvp(drill: Drill, phase=0.0, force=1.0, tol=1e-8) -> float:
    """Tip deflection from scipy's solve_bvp on eq 2.16 with collocation tolerance ``tol``."""
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    return float(bvp_solution(drill, phase, force, require_positive("tol", tol)).sol(drill.length)[0])


def tip_deflection_vs_phase(drill: Drill, phases, force=1.0) -> np.ndarray:
    """Tip deflection [m] for each phase in ``phases`` [rad] (vectorised quadrature)."""
    phases = np.asarray(phases, dtype=float)
    if not np.all(np.isfinite(phases)):
        raise ValueError("phases must all be finite (radians)")
    force = require_finite("force", force)
    L = drill.length
    x, w = gauss_legendre(0.0, L, panel_count(drill, 0.0, L))
    I = Izz_along(drill, x[None, :], phases.reshape(-1, 1))
    out = -force / drill.E * ((w * (L - x) ** 2)[None, :] / I).sum(axis=1)
    return out.reshape(phases.shape)


#: the quantities a :class:`DeflectionCurve` draws, with their axis labels (SI)
CURVE_QUANTITIES = {
    "deflection": "deflection y [mm]",
    "slope": "slope dy/dx [-]",
    "curvature": "curvature d²y/dx² [1/m]",
}


@dataclass(frozen=True)
class DeflectionCurve:
    """Deflection y, slope dy/dx and curvature d2y/dx2 along the drill (SI)."""

    x: np.ndarray
    deflection: np.ndarray
    slope: np.ndarray
    curvature: np.ndarray

    @property
    def tip(self) -> float:
        return float(self.deflection[-1])

    def __iter__(self):
        """Unpack as ``x, y, slope, curvature = deflection_curve(...)``."""
        return iter((self.x, self.deflection, self.slope, self.curvature))

    def scale(self, quantity: str = "deflection") -> tuple[float, str]:
        """(factor, axis label) to plot ``quantity``: mm for deflections (µm when below 0.01 mm), SI otherwise."""
        require_choice("quantity", quantity, CURVE_QUANTITIES)
        if quantity != "deflection":
            return 1.0, CURVE_QUANTITIES[quantity]
        if np.abs(self.deflection).max() / MM < 0.01:  # µm-size: no "1e-3" offset above mm
            return 1e6, "deflection y [µm]"
        return 1 / MM, CURVE_QUANTITIES[quantity]

    def plot(self, ax=None, quantity: str = "deflection", scale: float = 1.0, fmt: str | None = None, **style):
        """Draw ``quantity`` ("deflection", "slope" or "curvature") times ``scale`` against x [mm]."""
        ax = axes_or_new(ax)
        require_choice("quantity", quantity, CURVE_QUANTITIES)
        return ax.plot(self.x / MM, getattr(self, quantity) * scale, *([fmt] if fmt else []), **style)

    def to_record(self) -> dict:
        """Plain data for ``Record.set``: the tip deflection [m] and the curve's stations."""
        return {"tip_m": self.tip, "n": int(self.x.size)}


def deflection_curve(drill: Drill, phase=0.0, force=1.0, n=401, method="quad") -> DeflectionCurve:
    """Deflection, slope and curvature at ``n`` evenly spaced stations on [0, L].

    ``method="quad"`` integrates the curvature of eq 2.15 exactly (to rounding)
    interval by interval: slope(x) = int_0^x y'', y(x) = int_0^x (x - s) y''(s) ds.
    ``method="bvp"`` samples the solve_bvp solution of eq 2.16.
    """
    phase = require_finite("phase", phase)
    force = require_finite("force", force)
    n = require_int("n", n, minimum=2)
    require_choice("method", method, METHODS)
    L = drill.length
    xs = np.linspace(0.0, L, n)
    kappa = curvature(drill, xs, phase, force)
    if method == "bvp":
        sol = bvp_solution(drill, phase, force).sol(xs)
        return DeflectionCurve(xs, sol[0], sol[1], sol[2] / (drill.E * Izz_along(drill, xs, phase)))
    per = panel_count(drill, 0.0, L / (n - 1))
    t, w = gauss_legendre(0.0, 1.0, per)  # reference panel layout on [0, 1]
    a, h = xs[:-1, None], np.diff(xs)[:, None]
    s = a + h * t[None, :]  # quadrature nodes inside each interval
    k = curvature(drill, s, phase, force)
    dslope = (h * w[None, :] * k).sum(axis=1)  # int_a^b k
    dmoment = (h * w[None, :] * (a + h - s) * k).sum(axis=1)  # int_a^b (b - s) k
    slope = np.concatenate([[0.0], np.cumsum(dslope)])
    y = np.zeros(n)
    for i in range(n - 1):  # y(b) = y(a) + slope(a) h + int_a^b (b - s) k ds
        y[i + 1] = y[i] + slope[i] * h[i, 0] + dmoment[i]
    return DeflectionCurve(xs, y, slope, kappa)


def bvp_solution(drill: Drill, phase: float, force: float, tol: float = 1e-8, guess: str = "moment"):
    """Eq 2.16 as a first-order boundary-value problem for (y, y', M, V), solved by :func:`scipy.integrate.solve_bvp`
    to ``tol`` from the initial ``guess`` ("moment": the cantilever's M and V; "zero"); returns its solution
    (``.sol(x)`` evaluates the state anywhere)."""
    L, E = drill.length, drill.E

    def rhs(x, u):
        return np.vstack([u[1], u[2] / (E * Izz_along(drill, x, phase)), u[3], np.zeros_like(x)])

    def bc(ua, ub):
        return np.array([ua[0], ua[1], ub[2], ub[3] - force])

    n0 = max(101, 4 * panel_count(drill, 0.0, L) + 1)
    x0 = np.linspace(0.0, L, n0)
    # a reasonable start: the moment of a tip load is known, -F (L - x); guess="zero" starts from nothing
    u0 = np.zeros((4, x0.size))
    if guess == "moment":
        u0[2], u0[3] = -force * (L - x0), force
    sol = solve_bvp(rhs, bc, x0, u0, tol=tol * max(1.0, abs(force)), max_nodes=200000, bc_tol=1e-12)
    if not sol.success:
        raise RuntimeError(f"solve_bvp did not converge for {drill.describe()}, phase={phase}: {sol.message}")
    return sol


# --- the phase study of sections 2.5 and 2.6 -----------------------------------
@dataclass(frozen=True)
class PhaseExtremes:
    """The phases [rad, in 0..pi) of the largest and smallest |tip deflection| and those deflections
    (signed as :func:`tip_deflection` gives them) [m], section 2.5."""

    phase_of_largest: float
    phase_of_smallest: float
    largest: float
    smallest: float

    @property
    def phases_deg(self) -> tuple[float, float]:
        """(phase of the largest, of the smallest |deflection|) [deg]."""
        return to_deg(self.phase_of_largest), to_deg(self.phase_of_smallest)

    @property
    def ratio(self) -> float:
        """largest / smallest deflection, the range of the deflection over the phase."""
        return self.largest / self.smallest

    def to_record(self) -> dict:
        return {"phases_deg": list(self.phases_deg), "deflections_m": [self.largest, self.smallest]}

    def plot_markers(self, ax=None):
        """The two extremes as markers on a deflection [mm] against phase [deg] plot (figs 2.18-2.24)."""
        ax = axes_or_new(ax)
        a, b = self.phases_deg
        ax.plot(a, self.largest / MM, "v", color="tab:red", ms=8, label=f"largest |δ| at Φ = {a:z.1f}°")
        ax.plot(b, self.smallest / MM, "^", color="tab:green", ms=8, label=f"smallest |δ| at Φ = {b:z.1f}°")


def phase_extremes(drill: Drill, force=1.0, n_grid=721):
    """Phases [rad, in 0..pi) of the largest and smallest |tip deflection|.

    A grid over one period (the deflection has period pi in Phi) brackets each
    extreme, which is then polished with a bounded scalar minimisation.
    Returns :class:`PhaseExtremes` (which unpacks as (phase_of_largest,
    phase_of_smallest, largest, smallest)).
    """
    if drill.Izz == drill.Iyy:
        raise ValueError(
            "phase extremes are undefined for a square section (Izz == Iyy): "
            "the tip deflection does not depend on the phase"
        )
    grid = np.linspace(0.0, np.pi, n_grid, endpoint=False)
    mag = np.abs(tip_deflection_vs_phase(drill, grid, force))
    step = grid[1] - grid[0]
    out = []
    for sign, i in ((-1.0, int(np.argmax(mag))), (1.0, int(np.argmin(mag)))):
        res = minimize_scalar(
            lambda p, sign=sign: sign * abs(tip_deflection(drill, p, force)),
            bounds=(grid[i] - step, grid[i] + step),
            method="bounded",
            options={"xatol": 1e-10},
        )
        out.append(float(res.x % np.pi))
    return PhaseExtremes(out[0], out[1], tip_deflection(drill, out[0], force), tip_deflection(drill, out[1], force))


CHARACTERISTIC_DEFINITIONS = ("thesis", "acute", "physical")


def characteristic_phase(drill: Drill, definition="thesis"):
    """The "characteristic phase angle" of section 2.6 for this drill's length [rad].

    The section turns by beta L between root and tip. Three readings:

    * ``"thesis"``: Phi_c = (beta L) mod pi, the tip's turn from the root
      taken as the root phase; this is the reading that reproduces the
      transition zones the thesis describes near L = P/2 and L = P (figs 2.26, 2.27).
    * ``"acute"``: the acute angle between the tip and root axes, min(Phi, pi - Phi)
      with Phi = (beta L) mod pi, as section 2.6 words it.
    * ``"physical"``: the load acts normal to the cutting lips, so it is fixed
      to the *tip* section; the root then sits at Phi_c = (-beta L) mod pi.
      Under this reading the tip deflection is int_0^L s^2/(E I(beta s)) ds,
      which grows monotonically with L: there are no transition zones.
    """
    if definition not in CHARACTERISTIC_DEFINITIONS:
        raise ValueError(f"definition must be one of {CHARACTERISTIC_DEFINITIONS}, got {definition!r}")
    turn = (drill.beta * drill.length) % np.pi
    if definition == "thesis":
        return float(turn)
    if definition == "acute":
        return float(min(turn, np.pi - turn))
    return float((-drill.beta * drill.length) % np.pi)


def characteristic_tip_deflection(drill: Drill, lengths, definition="thesis", force=1.0) -> np.ndarray:
    """Tip deflection [m] at the characteristic phase for each drill length in ``lengths`` [m]."""
    lengths = np.asarray(lengths, dtype=float)
    out = np.empty(lengths.shape)
    for i, L in np.ndenumerate(lengths):
        d = drill.replace(length=L)
        out[i] = tip_deflection(d, characteristic_phase(d, definition), force)
    return out


def eq217_G(drill: Drill) -> float:
    """The "numerical constant" G of eq 2.17 [m^4/m]: beta (Iyy - Izz) = 2 pi (Iyy - Izz) / P.

    It is the amplitude of dI_zz/dx = beta (Iyy - Izz) sin(2 beta x) (eq 3.4), which
    differentiating eq 2.15 brings in; it enters eq 2.17 with a minus sign.
    """
    return drill.beta * (drill.Iyy - drill.Izz)


def eq217_tip_deflection(drill: Drill, phase=0.0, force=1.0, G_sign=1.0) -> float:
    """Tip deflection from eq 2.17 as printed, with the constant G = G_sign * beta (Iyy - Izz).

    Eq 2.17 writes y''' = (F/E) [G (L-x) sin(2 beta x) - I_zz(x)] / I_zz(x)^2.
    Differentiating eq 2.15 gives the numerator -(L-x) dI/dx - I_zz with
    dI/dx = beta (Iyy - Izz) sin(2 beta x), i.e. G = -beta (Iyy - Izz). This
    integrates the printed form (y(0) = y'(0) = 0, y''(L) = 0, phase 0 as the
    thesis has it) so the effect of the printed sign can be measured.
    Returns the signed tip deflection for a downward ``force``.
    """
    require_finite("phase", phase)
    force = require_finite("force", force)
    G = require_finite("G_sign", G_sign) * eq217_G(drill)
    L, E = drill.length, drill.E

    def y3(x):
        th = drill.beta * x + phase
        I = Izz_along(drill, x, phase)
        return -force / E * (G * (L - x) * np.sin(2.0 * th) - I) / I**2

    # y''(x) = -int_x^L y3, y(L) = int_0^L (L - x) y''(x) dx
    #        = -int_0^L y3(s) int_0^s (L - x) dx ds = -int_0^L y3(s) (L s - s^2/2) ds
    x, w = gauss_legendre(0.0, L, panel_count(drill, 0.0, L))
    return float(-np.sum(w * y3(x) * (L * x - 0.5 * x**2)))


def local_extrema(x, y):
    """Interior local maxima and minima of samples y(x): (x_max, y_max, x_min, y_min) arrays.

    Used to locate the "critical drill lengths" of section 2.6 on a fine grid of
    the characteristic end-deflection curve (the grid spacing bounds the error).
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    d = np.diff(y)
    i = np.arange(1, len(y) - 1)
    is_max = (d[:-1] > 0) & (d[1:] <= 0)
    is_min = (d[:-1] < 0) & (d[1:] >= 0)
    return x[i[is_max]], y[i[is_max]], x[i[is_min]], y[i[is_min]]


@dataclass(frozen=True)
class CriticalLengths:
    """The "critical drill lengths" of section 2.6 [m] and their |tip deflection| [m]: local maxima
    (locally least stiff, unfavourable) and minima (favourable)."""

    lengths_max: np.ndarray
    deflection_max: np.ndarray
    lengths_min: np.ndarray
    deflection_min: np.ndarray

    @classmethod
    def none(cls) -> "CriticalLengths":
        """No critical length (an untwisted drill)."""
        e = np.array([])
        return cls(e, e, e, e)

    def to_record(self) -> dict:
        """The lengths [mm] under the record's keys."""
        return {"unfavourable": (self.lengths_max / MM).tolist(), "favourable": (self.lengths_min / MM).tolist()}

    def table(self, pitch: float) -> str:
        """One line per (unfavourable, favourable) pair, with the zone in units of P/2 (``pitch`` [m])."""
        rows = ["critical lengths under the thesis reading (local extrema of |tip deflection| vs L, polished):"]
        for xa, ya, xb, yb in zip(self.lengths_max, self.deflection_max, self.lengths_min, self.deflection_min):
            rows.append(
                f"  unfavourable L = {xa / MM:z7.3f} mm (|d| = {ya / MM:z.6f} mm), favourable L = {xb / MM:z7.3f} mm "
                f"(|d| = {yb / MM:z.6f} mm); zone in units of P/2: {xa / (pitch / 2):z.3f}-{xb / (pitch / 2):z.3f}"
            )
        return "\n".join(rows)

    def plot_markers(self, ax=None, unit: float = 1e-6):
        """Markers at the critical lengths [mm] on a plot of |deflection| in ``unit`` [m] (fig 2.27: µm)."""
        ax = axes_or_new(ax)
        ax.plot(
            self.lengths_max / MM,
            self.deflection_max / unit,
            "v",
            color="tab:red",
            label="critical length: local max |δ| (unfavourable)",
        )
        ax.plot(
            self.lengths_min / MM,
            self.deflection_min / unit,
            "^",
            color="tab:green",
            label="critical length: local min |δ| (favourable)",
        )


def critical_lengths(drill: Drill, lengths, definition="thesis", force=1.0):
    """The "critical drill lengths" of section 2.6: local extrema of |tip deflection| at Phi_c(L).

    Extrema are bracketed on the grid ``lengths`` [m] (evenly spaced) and polished by a
    bounded scalar search, so the result does not depend on the grid spacing.
    Returns :class:`CriticalLengths` (which unpacks as (L_max, |d|_max, L_min, |d|_min)).
    """
    lengths = np.asarray(lengths, dtype=float)
    mag = np.abs(characteristic_tip_deflection(drill, lengths, definition, force))
    xmx, _, xmn, _ = local_extrema(lengths, mag)
    h = lengths[1] - lengths[0]

    def f(L):
        d = drill.replace(length=L)
        return abs(tip_deflection(d, characteristic_phase(d, definition), force))

    out = []
    for sign, xs in ((-1.0, xmx), (1.0, xmn)):
        pol = [
            minimize_scalar(
                lambda L, sign=sign: sign * f(L), bounds=(x - h, x + h), method="bounded", options={"xatol": 1e-10}
            ).x
            for x in xs
        ]
        out += [np.array(pol), np.array([f(L) for L in pol])]
    return CriticalLengths(*out)
