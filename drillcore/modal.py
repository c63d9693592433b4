"""Natural frequencies, mode shapes and harmonic response of the twisted drill (thesis ch. 3).

The drill is the clamped-free Euler-Bernoulli beam of eq 3.1 with the
section inertia of eq 2.14 (written with the root phase Phi),

    m d2y/dt2 + d2/dx2 [ E I_zz(x) d2y/dx2 ] = f(x, t),
    I_zz(x) = Izz cos^2(beta x + Phi) + Iyy sin^2(beta x + Phi),

clamped at the shank (x = 0) and free at the tip (x = L). Two independent
routes give its natural frequencies:

* **Eigenproblem** (:func:`natural_frequencies`, :func:`mode_shapes`):
  beam finite elements with Hermite-cubic displacement fields. The inertia
  is the consistent Hermite-cubic mass matrix; the stiffness is the exact
  *flexibility* of each element, int (x_e - s)^k / (E I_zz(s)) ds for
  k = 0, 1, 2, by composite Gauss-Legendre quadrature sized from the analytic
  strip of 1/I_zz (:func:`drillcore.section.singularity_distance`). The
  clamped-free flexibility matrix of the whole drill is built directly from
  these integrals (no stiffness matrix is inverted) and the eigenproblem
  F M phi = phi / omega^2 is solved for its largest eigenvalues, which is
  well conditioned at any mesh. For the strip of the thesis (Iyy/Izz = 45),
  1/(E I_zz(x)) is peaked 45:1 at the stations where the weak axis faces the
  load, with a half-width of about 1.35 mm (I_zz doubles within 1.35 mm of such
  a station; the full 45-fold change takes a quarter pitch, 14 mm), so the
  curvature of a mode is sharply peaked there; the textbook element
  (stiffness int E I N'' N''^T dx with I at Gauss points, ``stiffness="cubic"``,
  kept for comparison) must resolve that peak and needs ~10x more elements
  for the same accuracy. Both are exact for a uniform beam. The
  exact-flexibility element with the cubic consistent mass is not a
  Rayleigh-Ritz discretisation (the flexibility is exact, the mass is not
  the one of an admissible field), so its frequencies are no upper bound: for
  the thesis drill f1 converges from below at coarse meshes (-7.2e-5 relative
  at 10 elements) while f2, f3 come from above. The dense matrices limit the
  mesh to ``MAX_ELEMENTS`` elements and ``MAX_MODES`` modes.

* **Harmonic response** (:func:`harmonic_tip_response`, :func:`harmonic_sweep`),
  the thesis's method (section 3.3.1): with y = Y(x) cos(omega t) and a tip
  force F cos(omega t), eq 3.1 becomes the boundary-value problem of
  eqs 3.7-3.9, solved at each forcing frequency; the peaks of |Y(L)| against
  frequency are the natural frequencies. ``method="shooting"`` solves the
  linear BVP exactly by superposition of the two fundamental solutions that
  satisfy the clamp, integrated with DOP853 in the equivalent first-order form
  (y, y', M = E I y'', V = M'), vectorised over all frequencies;
  ``method="bvp"`` hands eq 3.9 as printed, y'''' + j y''' + g y'' -
  (m omega^2 / E) h y = 0 with j, g, h of eq 3.10, to scipy's ``solve_bvp``
  (Matlab's bvp4c in the thesis). Undamped, each peak is a pole of Y(L): it is
  located to machine precision as the zero of the characteristic determinant
  (equivalently of 1/Y(L)) between the grid points bracketing it
  (:func:`refine_peaks`, Illinois steps on all peaks at once).

Boundary conditions (section 3.3.1): y(0) = y'(0) = 0, y''(L) = 0 and the
tip shear (E I y'')'(L) = F, i.e. y'''(L) = F / (E I_zz(L)) since y''(L) = 0.
The thesis writes the last one as d3y/dx3 = F, which is not a shear
condition (wrong dimension; it scales the amplitude by E I_zz(L) but leaves
the resonance frequencies unchanged). Eqs 3.2 and 3.5 print the inertia as
(Iyy - Izz) cos^2(beta x) + Iyy, which is not eq 2.14; eq 3.4's derivatives
are those of eq 2.14 and we use eq 2.14 throughout
(:func:`printed_eq39_resonances` integrates the printed forms for comparison).

Sign convention as :mod:`drillcore.static`: a positive force pushes the tip
down, so the static (omega -> 0) tip response of a unit force is negative
and equals :func:`drillcore.static.tip_deflection`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_bvp, solve_ivp
from scipy.linalg import cholesky, eigh, solve_triangular
from scipy.optimize import brentq

from .numerics import gauss_legendre
from .params import Drill, require_choice, require_finite, require_int, require_nonnegative, require_positive
from .section import Izz_along, dIzz_dx, orientation
from .static import panel_count

__all__ = [
    "STIFFNESS_FORMS",
    "RESPONSE_METHODS",
    "ELEMENTS_PER_MODE",
    "ELEMENTS_PER_HALF_PITCH",
    "MAX_ELEMENTS",
    "MAX_MODES",
    "SHOOT_RTOL",
    "cantilever_beta_L",
    "uniform_cantilever_shape",
    "uniform_cantilever_frequencies",
    "Segment",
    "Modes",
    "cantilever_modes",
    "modes",
    "natural_frequencies",
    "first_natural_frequency_rad_s",
    "mode_shapes",
    "mass_for_frequency",
    "scaled_drill",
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

STIFFNESS_FORMS = ("flexibility", "cubic")
RESPONSE_METHODS = ("shooting", "bvp")

#: The default mesh: ELEMENTS_PER_MODE * max(2, n_modes) elements, and at least
#: ELEMENTS_PER_HALF_PITCH per half pitch of the most twisted segment (the section
#: repeats every half turn). tests/test_modal.py shows f1, f2 converged to ~1e-7 at
#: this mesh for the thesis drill.
ELEMENTS_PER_MODE = 40
ELEMENTS_PER_HALF_PITCH = 16

#: Caps of the eigen route (dense 2N x 2N matrices; 1000 elements take ~2 s).
MAX_ELEMENTS = 1000
MAX_MODES = 20

#: Relative tolerance of the DOP853 shooting integration.
SHOOT_RTOL = 1e-11


# --- analytic limit: the uniform cantilever --------------------------------------------
def cantilever_beta_L(n_modes: int = 3) -> np.ndarray:
    """Roots beta_n L of the clamped-free characteristic equation 1 + cos(bL) cosh(bL) = 0.

    Solved as cos(b) + 1/cosh(b) = 0 (the same roots, well scaled), one root in
    each interval ((k-1) pi, k pi). 1.87510407, 4.69409113, 7.85475744, ...
    """
    n = require_int("n_modes", n_modes, minimum=1)

    def f(b):
        return math.cos(b) + 1.0 / math.cosh(b)

    return np.array(
        [brentq(f, max((k - 1) * math.pi, 0.1), k * math.pi, xtol=1e-15, rtol=1e-15) for k in range(1, n + 1)]
    )


def uniform_cantilever_shape(beta_L: float, xi) -> np.ndarray:
    """Clamped-free mode shape cosh - cos - sigma (sinh - sin) at xi = x / L, normalised as :func:`mode_shapes`."""
    bl = require_positive("beta_L", beta_L)
    z = bl * np.asarray(xi, dtype=float)
    sigma = (math.cosh(bl) + math.cos(bl)) / (math.sinh(bl) + math.sin(bl))
    y = np.cosh(z) - np.cos(z) - sigma * (np.sinh(z) - np.sin(z))
    return _normalise([y])[0]


def uniform_cantilever_frequencies(length, EI, mass_per_length, n_modes: int = 3) -> np.ndarray:
    """f_n = (beta_n L)^2 / (2 pi L^2) sqrt(E I / m) [Hz] of a uniform clamped-free beam."""
    L = require_positive("length", length)
    EI = require_positive("EI", EI)
    m = require_positive("mass_per_length", mass_per_length)
    bl = cantilever_beta_L(n_modes)
    return bl**2 / (2.0 * math.pi * L**2) * math.sqrt(EI / m)


# --- the beam the eigen route works on ---------------------------------------------------
@dataclass(frozen=True)
class Segment:
    """One stretch of a clamped-free beam, counted from the clamp.

    Either a uniform beam (``EI`` given, [N m^2]) or a length of twisted drill
    (``drill`` given: E I_zz(s) of eq 2.14 at the local coordinate s from the
    segment's start, with ``phase`` the orientation there). ``mass_per_length``
    is in kg/m. A drill-only beam is ``[Segment(drill.length, m, drill=drill, phase=phase)]``.
    """

    length: float
    mass_per_length: float
    EI: float | None = None
    drill: Drill | None = None
    phase: float = 0.0

    def __post_init__(self):
        require_positive("length", self.length)
        require_positive("mass_per_length", self.mass_per_length)
        require_finite("phase", self.phase)
        if (self.EI is None) == (self.drill is None):
            raise ValueError("a Segment needs exactly one of EI (uniform) or drill (twisted section)")
        if self.EI is not None:
            require_positive("EI", self.EI)

    def bending_stiffness(self, s):
        """E I at local coordinates ``s`` [m] from the segment start [N m^2]."""
        s = np.asarray(s, dtype=float)
        if self.drill is None:
            return np.full(s.shape, float(self.EI))
        return self.drill.E * Izz_along(self.drill, s, self.phase)

    def panels(self, h: float) -> int:
        """Gauss-Legendre panels for an element of length ``h`` (1 for a uniform segment)."""
        return 1 if self.drill is None else panel_count(self.drill, 0.0, h)


def _check_segments(segments) -> tuple:
    segs = tuple(segments)
    if not segs or not all(isinstance(s, Segment) for s in segs):
        raise ValueError("segments must be a non-empty sequence of modal.Segment")
    return segs


def _default_elements(segments, n_modes: int) -> int:
    """ELEMENTS_PER_MODE per mode (at least two modes' worth), and enough for every half pitch."""
    total = sum(s.length for s in segments)
    half_pitches = max(
        [total / (abs(s.drill.pitch) / 2.0) for s in segments if s.drill is not None and s.drill.twisted] or [0.0]
    )
    return min(
        MAX_ELEMENTS, max(ELEMENTS_PER_MODE * max(2, n_modes), int(math.ceil(ELEMENTS_PER_HALF_PITCH * half_pitches)))
    )


def _mesh(segments, n_elements: int):
    """Element counts per segment (proportional to length, at least 2 each)."""
    total = sum(s.length for s in segments)
    return [max(2, int(round(n_elements * s.length / total))) for s in segments]


def _element_integrals(segments, counts, Lt, EI0):
    """Per element, a_k = int_e (xi_e - s)^k r(s) ds for k = 0, 1, 2 (xi = x / Lt, r = EI0 / EI)."""
    h_all, a_all, m_all = [], [], []
    for seg, ne in zip(segments, counts):
        h = seg.length / ne  # physical element length
        s, w = gauss_legendre(0.0, h, seg.panels(h))
        starts = h * np.arange(ne)[:, None]
        r = EI0 / seg.bending_stiffness(starts + s[None, :])  # (ne, q)
        d = (h - s)[None, :] / Lt  # (xi_end - xi) in dimensionless units
        wr = (w / Lt)[None, :] * r
        a_all.append(np.stack([wr.sum(1), (wr * d).sum(1), (wr * d * d).sum(1)], axis=1))
        h_all.append(np.full(ne, h / Lt))
        m_all.append(np.full(ne, seg.mass_per_length))
    return np.concatenate(h_all), np.concatenate(a_all), np.concatenate(m_all)


def _flexibility_matrix(h, a):
    """Clamped-free flexibility of the nodes 1..N (dimensionless), DOFs [w_1..w_N, theta_1..theta_N].

    With A_k(x_j) = int_0^{x_j} (x_j - s)^k r ds (accumulated without cancellation):
    w_i due to a unit force at x_j: |x_i - x_j| A_1 + A_2 at min(x_i, x_j);
    theta_i due to a unit moment at x_j: A_0; w_i due to a unit moment at x_j:
    A_1(min) + (x_i - x_j)_+ A_0(min).
    """
    n = h.size
    A0, A1, A2 = np.zeros(n), np.zeros(n), np.zeros(n)
    p0 = p1 = p2 = 0.0
    for e in range(n):
        he = h[e]
        q0 = p0 + a[e, 0]
        q1 = p1 + he * p0 + a[e, 1]
        q2 = p2 + 2.0 * he * p1 + he * he * p0 + a[e, 2]
        A0[e], A1[e], A2[e] = q0, q1, q2
        p0, p1, p2 = q0, q1, q2
    x = np.cumsum(h)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    k = np.minimum(i, j)
    dx = x[:, None] - x[None, :]
    Fww = np.abs(dx) * A1[k] + A2[k]
    Fwt = A1[k] + np.maximum(dx, 0.0) * A0[k]
    Ftt = A0[k]
    return np.block([[Fww, Fwt], [Fwt.T, Ftt]])


def _mass_matrix(h, mt):
    """Consistent Hermite-cubic mass matrix of the free nodes, DOFs [w_1..w_N, theta_1..theta_N]."""
    n = h.size
    M = np.zeros((2 * n + 2, 2 * n + 2))  # local order (w0, t0, w1, t1, ...), clamp included
    for e in range(n):
        he, c = h[e], mt[e] * h[e] / 420.0
        me = c * np.array(
            [
                [156, 22 * he, 54, -13 * he],
                [22 * he, 4 * he**2, 13 * he, -3 * he**2],
                [54, 13 * he, 156, -22 * he],
                [-13 * he, -3 * he**2, -22 * he, 4 * he**2],
            ]
        )
        sl = slice(2 * e, 2 * e + 4)
        M[sl, sl] += me
    order = np.r_[np.arange(2, 2 * n + 2, 2), np.arange(3, 2 * n + 2, 2)]
    return M[np.ix_(order, order)]


def _cubic_stiffness(segments, counts, h, Lt, EI0, n_gauss=6):
    """Textbook Hermite-cubic stiffness int r^-1 N'' N''^T with EI at Gauss points (dimensionless)."""
    t, w = np.polynomial.legendre.leggauss(n_gauss)
    xi, w = 0.5 * (t + 1.0), 0.5 * w
    n = h.size
    K = np.zeros((2 * n + 2, 2 * n + 2))
    e = 0
    for seg, ne in zip(segments, counts):
        hp = seg.length / ne
        for k in range(ne):
            he = h[e]
            EI = seg.bending_stiffness(hp * (k + xi)) / EI0
            B = np.stack([(-6 + 12 * xi) / he**2, (-4 + 6 * xi) / he, (6 - 12 * xi) / he**2, (-2 + 6 * xi) / he], 1)
            sl = slice(2 * e, 2 * e + 4)
            K[sl, sl] += (B.T * (w * he * EI)) @ B
            e += 1
    order = np.r_[np.arange(2, 2 * n + 2, 2), np.arange(3, 2 * n + 2, 2)]
    return K[np.ix_(order, order)]


@dataclass(frozen=True)
class Modes:
    """Result of the eigen route: frequencies [Hz] and mode shapes on a grid (SI)."""

    frequencies_Hz: np.ndarray
    x: np.ndarray  #: stations from the clamp [m]
    shapes: np.ndarray  #: (n_modes, n) normalised: max |y| = 1, tip value positive
    n_elements: int

    @property
    def omega_rad_s(self) -> np.ndarray:
        return 2.0 * math.pi * self.frequencies_Hz


def _normalise(shapes):
    """Scale each row so max |y| = 1 with the tip value positive."""
    out = np.array(shapes, dtype=float)
    for r in out:
        r /= r[np.argmax(np.abs(r))]
        if r[-1] < 0:
            r *= -1.0
    return out


def _hermite(xq, xn, w, t):
    """Hermite-cubic interpolation of nodal (w, w') at the query points ``xq``."""
    e = np.clip(np.searchsorted(xn, xq, side="right") - 1, 0, xn.size - 2)
    h = xn[e + 1] - xn[e]
    s = (xq - xn[e]) / h
    return (
        (1 - 3 * s**2 + 2 * s**3) * w[..., e]
        + h * (s - 2 * s**2 + s**3) * t[..., e]
        + (3 * s**2 - 2 * s**3) * w[..., e + 1]
        + h * (-(s**2) + s**3) * t[..., e + 1]
    )


def cantilever_modes(
    segments, n_modes: int = 2, n_elements: int | None = None, n: int = 201, stiffness: str = "flexibility"
) -> Modes:
    """Natural frequencies and mode shapes of a clamped-free beam made of ``segments``.

    The eigen route of this module (see the module docstring): Hermite-cubic
    consistent mass with exact element flexibilities (``stiffness="flexibility"``),
    or the textbook cubic stiffness with EI at 6 Gauss points per element
    (``stiffness="cubic"``). ``n_elements`` is shared between segments in proportion to
    their length; ``n`` stations for the shapes. The default is
    ``ELEMENTS_PER_MODE * max(2, n_modes)``, raised to give at least
    ``ELEMENTS_PER_HALF_PITCH`` elements per half pitch of a twisted segment (and capped
    at ``MAX_ELEMENTS``). ``n_modes <= MAX_MODES``, ``n_elements <= MAX_ELEMENTS``; the
    frequencies are not upper bounds (see the module docstring).
    """
    segs = _check_segments(segments)
    nm = require_int("n_modes", n_modes, minimum=1)
    if nm > MAX_MODES:
        raise ValueError(f"n_modes must be <= {MAX_MODES} (MAX_MODES), got {nm}")
    ne_req = _default_elements(segs, nm) if n_elements is None else require_int("n_elements", n_elements, 1)
    if ne_req > MAX_ELEMENTS:
        raise ValueError(f"n_elements must be <= {MAX_ELEMENTS} (MAX_ELEMENTS: dense matrices), got {ne_req}")
    n = require_int("n", n, minimum=2)
    if stiffness not in STIFFNESS_FORMS:
        raise ValueError(f"stiffness must be one of {STIFFNESS_FORMS}, got {stiffness!r}")
    counts = _mesh(segs, ne_req)
    ndof = 2 * sum(counts)
    if nm > ndof:
        raise ValueError(f"n_modes must be <= {ndof} (2 x n_elements) for this mesh, got {nm}")
    Lt = sum(s.length for s in segs)
    EI0 = float(segs[0].bending_stiffness(np.zeros(1))[0])
    m0 = segs[0].mass_per_length
    h, a, m = _element_integrals(segs, counts, Lt, EI0)
    M = _mass_matrix(h, m / m0)
    if stiffness == "flexibility":
        # F M phi = mu phi, symmetrised with M = R R^T: (R^T F R) psi = mu psi, phi = R^-T psi
        R = cholesky(M, lower=True)
        S = R.T @ _flexibility_matrix(h, a) @ R
        mu, psi = eigh(S, subset_by_index=[ndof - nm, ndof - 1])
        phi = solve_triangular(R.T, psi, lower=False)
    else:
        K = _cubic_stiffness(segs, counts, h, Lt, EI0)
        mu, phi = eigh(M, K, subset_by_index=[ndof - nm, ndof - 1])
    mu, phi = mu[::-1], phi[:, ::-1]
    omega = np.sqrt(EI0 / (m0 * Lt**4) / mu)
    N = ndof // 2
    xn = np.r_[0.0, np.cumsum(h)]
    wn = np.hstack([np.zeros((nm, 1)), phi[:N].T])
    tn = np.hstack([np.zeros((nm, 1)), phi[N:].T])
    xq = np.linspace(0.0, 1.0, n)
    shapes = _normalise(_hermite(xq, xn, wn, tn))
    return Modes(omega / (2.0 * math.pi), xq * Lt, shapes, int(sum(counts)))


def _drill_segments(drill: Drill, mass_per_length, phase):
    if not isinstance(drill, Drill):
        raise ValueError(f"drill must be a drillcore.Drill, got {type(drill).__name__}")
    m = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    return [Segment(drill.length, m, drill=drill, phase=phase)]


def modes(
    drill: Drill,
    mass_per_length,
    n_modes: int = 2,
    phase=0.0,
    n: int = 201,
    n_elements: int | None = None,
    stiffness: str = "flexibility",
) -> Modes:
    """Frequencies and mode shapes of the twisted drill (eq 3.1 with eq 2.14), the eigen route."""
    return cantilever_modes(_drill_segments(drill, mass_per_length, phase), n_modes, n_elements, n, stiffness)


def natural_frequencies(
    drill: Drill,
    mass_per_length,
    n_modes: int = 2,
    phase=0.0,
    n_elements: int | None = None,
    stiffness: str = "flexibility",
) -> np.ndarray:
    """First ``n_modes`` natural frequencies [Hz] of the clamped-free twisted drill (eq 3.1, eq 2.14).

    Parameters
    ----------
    drill : Drill
    mass_per_length : float
        m [kg/m]; the thesis does not state it (``drill.mass_per_length()`` is the
        D x b steel strip).
    n_modes : int
    phase : float
        Phi [rad], the section orientation at the clamp (as in :mod:`drillcore.static`).
    """
    return modes(drill, mass_per_length, n_modes, phase, 2, n_elements, stiffness).frequencies_Hz


def first_natural_frequency_rad_s(drill: Drill, mass_per_length, phase=0.0) -> float:
    """omega_n = 2 pi f_1 [rad/s], the lumped model's natural frequency of chapter 4 (section 4.5.4)."""
    return float(2.0 * math.pi * natural_frequencies(drill, mass_per_length, 1, phase)[0])


def mode_shapes(
    drill: Drill, mass_per_length, n_modes: int = 2, phase=0.0, n: int = 201, n_elements: int | None = None
):
    """(x [m], shapes) of the first ``n_modes`` modes; shapes[k] normalised to max |y| = 1, tip positive."""
    md = modes(drill, mass_per_length, n_modes, phase, n, n_elements)
    return md.x, md.shapes


def mass_for_frequency(drill: Drill, f1_Hz, phase=0.0) -> float:
    """The mass per unit length [kg/m] that puts the first natural frequency at ``f1_Hz``.

    omega^2 scales as 1/m for fixed E I(x), so m = m_ref (f_ref / f1)^2 exactly.
    Used to ask which m the thesis's 333 Hz implies (it does not state m).
    """
    f1 = require_positive("f1_Hz", f1_Hz)
    m_ref = drill.mass_per_length()
    return m_ref * (natural_frequencies(drill, m_ref, 1, phase)[0] / f1) ** 2


def scaled_drill(drill: Drill, diameter, length) -> Drill:
    """The drill scaled geometrically to ``diameter`` [m] (web and pitch with D, inertias with D^4), at ``length``.

    Used to run our model on the drills of figs 3.4 and 3.5, whose sections the
    thesis does not give: same web/D and P/D (helix angle) as the thesis drill.
    """
    D = require_positive("diameter", diameter)
    k = D / drill.diameter
    return drill.replace(
        diameter=D,
        length=require_positive("length", length),
        web=drill.web * k,
        pitch=drill.pitch * k,
        Izz=drill.Izz * k**4,
        Iyy=drill.Iyy * k**4,
    )


# --- the harmonic response (thesis method, eqs 3.6-3.10) -----------------------------------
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
        raise RuntimeError(f"solve_bvp (eq 3.9) did not converge at {f:.3f} Hz: {sol.message}")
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
    drill: Drill, mass_per_length, freq_Hz, phase=0.0, force=1.0, n: int = 201, method: str = "shooting"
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
    return xi * drill.length, _normalise([a * U[0, 0] + b * U[0, 1]])[0]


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
        raise ValueError(f"f_lo={a[bad]:.6g} Hz and f_hi={b[bad]:.6g} Hz do not bracket a natural frequency")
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


def harmonic_sweep(
    drill: Drill, mass_per_length, f_max_Hz, n: int = 1201, phase=0.0, force=1.0, f_min_Hz=0.0, refine: bool = True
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
