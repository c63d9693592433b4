"""The eigen route of chapter 3: beam finite elements for the clamped-free twisted drill (eq 3.1, eq 2.14).

Hermite-cubic displacement fields. The inertia is the consistent Hermite-cubic mass matrix; the
stiffness is the exact *flexibility* of each element, int (x_e - s)^k / (E I_zz(s)) ds for
k = 0, 1, 2, by composite Gauss-Legendre quadrature sized from the analytic strip of 1/I_zz
(:func:`drillcore.section.singularity_distance`). The clamped-free flexibility matrix of the whole
drill is built directly from these integrals (no stiffness matrix is inverted) and the eigenproblem
F M phi = phi / omega^2 is solved for its largest eigenvalues, which is well conditioned at any mesh.
For the strip of the thesis (Iyy/Izz = 45), 1/(E I_zz(x)) is peaked 45:1 at the stations where the
weak axis faces the load, with a half-width of about 1.35 mm (I_zz doubles within 1.35 mm of such a
station; the full 45-fold change takes a quarter pitch, 14 mm), so the curvature of a mode is
sharply peaked there; the textbook element (stiffness int E I N'' N''^T dx with I at Gauss points,
``stiffness="cubic"``, kept for comparison) must resolve that peak and needs ~10x more elements for
the same accuracy. Both are exact for a uniform beam. The exact-flexibility element with the cubic
consistent mass is not a Rayleigh-Ritz discretisation (the flexibility is exact, the mass is not the
one of an admissible field), so its frequencies are no upper bound: for the thesis drill f1
converges from below at coarse meshes (-7.2e-5 relative at 10 elements) while f2, f3 come from
above. The dense matrices limit the mesh to ``MAX_ELEMENTS`` elements and ``MAX_MODES`` modes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import cholesky, eigh, solve_triangular

from ..numerics import gauss_legendre
from ..numerics.axes import axes_or_new
from ..params import MM, Drill, require_finite, require_int, require_positive
from ..section import Izz_along
from ..static import panel_count
from .closed_form import normalise_shapes

__all__ = [
    "STIFFNESS_FORMS",
    "ELEMENTS_PER_MODE",
    "ELEMENTS_PER_HALF_PITCH",
    "MAX_ELEMENTS",
    "MAX_MODES",
    "Segment",
    "Modes",
    "cantilever_modes",
    "modes",
    "natural_frequencies",
    "first_natural_frequency_rad_s",
    "mode_shapes",
    "mass_for_frequency",
    "scaled_drill",
]

STIFFNESS_FORMS = ("flexibility", "cubic")

#: The default mesh: ELEMENTS_PER_MODE * max(2, n_modes) elements, and at least
#: ELEMENTS_PER_HALF_PITCH per half pitch of the most twisted segment (the section
#: repeats every half turn). tests/test_modal.py shows f1, f2 converged to ~1e-7 at
#: this mesh for the thesis drill.
ELEMENTS_PER_MODE = 40
ELEMENTS_PER_HALF_PITCH = 16

#: Caps of the eigen route (dense 2N x 2N matrices; 1000 elements take ~2 s).
MAX_ELEMENTS = 1000
MAX_MODES = 20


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

    @property
    def n_modes(self) -> int:
        return int(self.shapes.shape[0])

    def to_record(self) -> dict:
        """Plain data for ``Record.set``: frequencies [Hz] and the mesh (the shapes are the figure's)."""
        return {"f_Hz": self.frequencies_Hz.tolist(), "n_elements": self.n_elements}

    def plot_shape(self, ax=None, k: int = 0, x_offset: float = 0.0, fmt: str | None = None, **style):
        """Draw mode ``k`` (from 0) against x [mm], shifted by ``x_offset`` [m] (a shank ahead of the flutes)."""
        ax = axes_or_new(ax)
        x = self.x if x_offset == 0.0 else x_offset + self.x
        return ax.plot(x / MM, self.shapes[k], *([fmt] if fmt else []), **style)

    def plot_shapes(self, ax=None, styles=("-", "--", ":"), label="mode {k}: f = {f:z.1f} Hz"):
        """Draw every mode, the line ``styles`` in turn, labelled from ``label`` (``{k}`` from 1, ``{f}`` in Hz)."""
        ax = axes_or_new(ax)
        for k in range(self.n_modes):
            style = styles[k % len(styles)]
            self.plot_shape(ax, k, fmt=style, label=label.format(k=k + 1, f=self.frequencies_Hz[k]))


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
    shapes = normalise_shapes(_hermite(xq, xn, wn, tn))
    return Modes(omega / (2.0 * math.pi), xq * Lt, shapes, int(sum(counts)))


def _drill_segments(drill: Drill, mass_per_length, phase):
    if not isinstance(drill, Drill):
        raise ValueError(f"drill must be a drillcore.Drill, got {type(drill).__name__}")
    m = drill.mass_per_length() if mass_per_length is None else require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    return [Segment(drill.length, m, drill=drill, phase=phase)]


def modes(
    drill: Drill,
    mass_per_length=None,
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
    mass_per_length=None,
    n_modes: int = 2,
    phase=0.0,
    n_elements: int | None = None,
    stiffness: str = "flexibility",
) -> np.ndarray:
    """First ``n_modes`` natural frequencies [Hz] of the clamped-free twisted drill (eq 3.1, eq 2.14).

    Parameters
    ----------
    drill : Drill
    mass_per_length : float, optional
        m [kg/m]; the thesis does not state it. Default: the drill's own,
        ``drill.mass_per_length()`` (its section's area times its material's density).
    n_modes : int
    phase : float
        Phi [rad], the section orientation at the clamp (as in :mod:`drillcore.static`).
    """
    return modes(drill, mass_per_length, n_modes, phase, 2, n_elements, stiffness).frequencies_Hz


def first_natural_frequency_rad_s(drill: Drill, mass_per_length=None, phase=0.0) -> float:
    """omega_n = 2 pi f_1 [rad/s], the lumped model's natural frequency of chapter 4 (section 4.5.4)."""
    return float(2.0 * math.pi * natural_frequencies(drill, mass_per_length, 1, phase)[0])


def mode_shapes(
    drill: Drill, mass_per_length=None, n_modes: int = 2, phase=0.0, n: int = 201, n_elements: int | None = None
) -> Modes:
    """The first ``n_modes`` modes as :class:`Modes` (shapes[k] normalised to max |y| = 1, tip positive).

    Unpacks as ``x [m], shapes`` as it did when it returned that pair; :func:`modes` also selects the stiffness.
    """
    return modes(drill, mass_per_length, n_modes, phase, n, n_elements)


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
