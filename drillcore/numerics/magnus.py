"""A fourth-order Magnus exponential integrator for a forced, damped linear oscillator with time-varying
stiffness, J theta'' + C theta' + K(t) theta = F(t) (chapter 6's torsional model, eqs 6.6 and 6.11), and its 2x2
linear algebra: the matrix exponential in closed form, solves, and the blocked affine scan that chains the steps.

The steps are computed vectorised: every step's propagator exp(Z) at once (Cayley-Hamilton closed form for 2x2,
:func:`expm2`), then chained by :func:`affine_scan`. The fast mode is propagated, not stepped, so the scheme is
stable for any step and exact when K and the forcing's slope are constant over a step (Blanes, Casas, Oteo and
Ros, "The Magnus expansion and some of its applications", Phys. Rep. 470 (2009), section 5).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = ["ForcedOscillator", "magnus_steps", "expm2", "solve2", "mv", "affine_scan"]


@dataclass(frozen=True)
class ForcedOscillator:
    """J theta'' + C theta' + K(t) theta = F(t) as y' = A(t) y + b(t), y = (theta, theta'): what the steppers take."""

    stiffness: Callable  #: K(t) [Nm/rad], arrays in and out
    force: Callable  #: F(t) [N m]
    J: float
    C: float


def expm2(M):
    """exp(M) for a stack (n, 2, 2) of real matrices, in closed form (Cayley-Hamilton)."""
    s = 0.5 * (M[:, 0, 0] + M[:, 1, 1])
    det = M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] * M[:, 1, 0]
    q2 = s * s - det
    q = np.sqrt(q2.astype(complex))
    small = np.abs(q) < 1e-4
    qs = np.where(small, 1.0, q)
    sh = np.where(small, 1.0 + q2 / 6.0 + q2**2 / 120.0, np.sinh(qs) / qs).real
    ch = np.cosh(q).real
    eye = np.eye(2)[None]
    return np.exp(s)[:, None, None] * (ch[:, None, None] * eye + sh[:, None, None] * (M - s[:, None, None] * eye))


def solve2(M, v):
    """M^-1 v for stacks of 2x2 matrices and 2-vectors."""
    det = M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] * M[:, 1, 0]
    return np.stack(
        [(M[:, 1, 1] * v[:, 0] - M[:, 0, 1] * v[:, 1]) / det, (-M[:, 1, 0] * v[:, 0] + M[:, 0, 0] * v[:, 1]) / det],
        axis=1,
    )


def mv(M, v):
    """M v for stacks of 2x2 matrices and 2-vectors."""
    return np.einsum("nij,nj->ni", M, v)


def affine_scan(E, g, y0):
    """y_{n+1} = E_n y_n + g_n for all n, vectorised in sqrt(N) blocks; returns y_0..y_N."""
    n = E.shape[0]
    B = max(1, int(math.ceil(math.sqrt(n))))
    nb = int(math.ceil(n / B))
    pad = nb * B - n
    Ep = np.concatenate([E, np.broadcast_to(np.eye(2), (pad, 2, 2))]).reshape(nb, B, 2, 2)
    gp = np.concatenate([g, np.zeros((pad, 2))]).reshape(nb, B, 2)
    P = np.empty_like(Ep)
    Q = np.empty_like(gp)
    P[:, 0], Q[:, 0] = Ep[:, 0], gp[:, 0]
    for j in range(1, B):  # prefix maps inside every block at once
        P[:, j] = Ep[:, j] @ P[:, j - 1]
        Q[:, j] = mv(Ep[:, j], Q[:, j - 1]) + gp[:, j]
    starts = np.empty((nb, 2))
    cur = np.asarray(y0, dtype=float)
    for i in range(nb):  # carry the state from block to block
        starts[i] = cur
        cur = P[i, -1] @ cur + Q[i, -1]
    y = np.empty((n + 1, 2))
    y[0] = y0
    y[1:] = (np.einsum("nbij,nj->nbi", P, starts) + Q).reshape(-1, 2)[:n]
    return y


def magnus_steps(nodes, osc, y0):
    """Fourth-order Magnus exponential integrator for y' = A(t) y + b(t), y = (theta, theta').

    A(t) = [[0, 1], [-K(t)/J, -C/J]], b = (0, F(t)/J). Per step h the homogeneous
    propagator is exp(Z), Z = h/2 (A1 + A2) + sqrt(3) h^2/12 [A2, A1] at the two Gauss
    points (exact when K is constant); the forcing enters exactly for b linear over
    the step through phi_1(Z), phi_2(Z). Stable for any h (the fast mode is
    propagated, not stepped); accurate for h omega_t <~ 1 when K varies. ``osc`` is the
    :class:`ForcedOscillator` (K(t), F(t), J, C).
    """
    kfun, ffun, J, C = osc.stiffness, osc.force, osc.J, osc.C
    h = np.diff(nodes)
    c = math.sqrt(3.0) / 6.0
    t1 = nodes[:-1] + h * (0.5 - c)
    t2 = nodes[:-1] + h * (0.5 + c)
    n = h.size

    def A(t):
        M = np.zeros((n, 2, 2))
        M[:, 0, 1] = 1.0
        M[:, 1, 0] = -kfun(t) / J
        M[:, 1, 1] = -C / J
        return M

    A1, A2 = A(t1), A(t2)
    hh = h[:, None, None]
    Z = 0.5 * hh * (A1 + A2) + (math.sqrt(3.0) / 12.0) * hh**2 * (A2 @ A1 - A1 @ A2)
    E = expm2(Z)
    f1, f2 = ffun(t1) / J, ffun(t2) / J
    bm = np.zeros((n, 2))
    bd = np.zeros((n, 2))
    bm[:, 1] = 0.5 * (f1 + f2)
    bd[:, 1] = (f2 - f1) / (2.0 * c * h)
    b0 = bm - 0.5 * h[:, None] * bd  # b(t_n + s) = b0 + s bd
    p1b0 = solve2(Z, mv(E, b0) - b0)  # phi_1(Z) b0 = Z^-1 (e^Z - I) b0
    p1bd = solve2(Z, mv(E, bd) - bd)
    p2bd = solve2(Z, p1bd - bd)  # phi_2(Z) bd = Z^-1 (phi_1(Z) - I) bd
    g = h[:, None] * p1b0 + h[:, None] ** 2 * p2bd
    return affine_scan(E, g, y0)
