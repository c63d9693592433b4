"""Spectral routes to the two-plane eigenvalues: Legendre-Ritz and shooting on the harmonic ODE (eq 3.1).

Both return the dimensionless lambda = omega^2 m L^4 / (E Izz); no discretisation in x for shooting.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eigh
from scipy.optimize import brentq

from ..params import Drill, require_finite, require_int, require_positive
from .fe import plane_tensor
from .frames import require_bool, require_drill

__all__ = ["ritz_eigenvalues", "shooting_eigenvalues"]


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
    require_drill(drill)
    n_modes = require_int("n_modes", n_modes, minimum=1)
    phase = require_finite("phase", phase)
    coupling = require_bool("coupling", coupling)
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
    Ihat = plane_tensor(drill, xi, phase, coupling, p)  # (q, p, p)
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
        A = np.linalg.inv(plane_tensor(drill, np.array(xi), rel_phase, coupling, p))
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
    require_drill(drill)
    n_modes = require_int("n_modes", n_modes, minimum=1)
    phase = require_finite("phase", phase)
    coupling = require_bool("coupling", coupling)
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
