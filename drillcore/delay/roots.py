"""Characteristic roots of a constant delay equation x'(t) = A x(t) + B x(t - tau), refined by Newton's method.

The exponents lambda of the solutions e^{lambda t} v solve det(lambda I - A - B e^{-lambda tau}) = 0 (a
quasi-polynomial with infinitely many roots; Bellman and Cooke, Differential-Difference Equations, Academic Press
1963, ch. 3). :func:`characteristic_root` refines one from a guess (the semi-discretization's
:attr:`~drillcore.delay.Monodromy.exponent` is a good one): Newton's method on f(s) = det M(s),
M(s) = s I - A - B e^{-s tau}, with f'/f = tr(M^{-1} M') (Jacobi's formula), M' = I + tau B e^{-s tau}, so no
determinant is formed and none overflows. It is exact to rounding, independent of any discretisation: the
reference the semi-discretization's convergence is measured against.
"""

from __future__ import annotations

import cmath

import numpy as np

from ..params import require_int, require_positive
from .system import DelaySystem

__all__ = ["characteristic_root", "characteristic_residual"]


def characteristic_residual(A, B, delay, s: complex) -> float:
    """The smallest singular value of M(s) = s I - A - B e^{-s tau} relative to its largest: 0 at a root."""
    system = DelaySystem(A, B, delay)
    M = complex(s) * np.eye(system.n) - system.A - system.B * cmath.exp(-complex(s) * system.delay)
    sv = np.linalg.svd(M, compute_uv=False)
    return float(sv[-1] / sv[0])


def characteristic_root(A, B, delay, guess: complex, tol: float = 1e-13, max_iter: int = 60) -> complex:
    """The root lambda of det(lambda I - A - B e^{-lambda tau}) = 0 Newton's method reaches from ``guess``.

    Parameters
    ----------
    A, B : array_like (n, n)
        Constant coefficients (a system with periodic coefficients has no characteristic equation of this form).
    delay : float
        tau > 0.
    guess : complex
        The starting point, e.g. ``monodromy(A, B, tau).exponent``.
    tol : float
        Stop when the Newton step is below tol (1 + |lambda|).
    max_iter : int
        Steps before giving up (RuntimeError).
    """
    if callable(A) or callable(B):
        raise ValueError("A and B must be constant arrays for a characteristic root (got a callable)")
    system = DelaySystem(A, B, delay)
    require_positive("tol", tol)
    max_iter = require_int("max_iter", max_iter, minimum=1)
    n, tau = system.n, system.delay
    eye = np.eye(n)
    s = complex(guess)
    for _ in range(max_iter):
        e = cmath.exp(-s * tau)
        M = s * eye - system.A - system.B * e
        dM = eye + tau * system.B * e
        try:
            step = 1.0 / complex(np.trace(np.linalg.solve(M, dM)))
        except np.linalg.LinAlgError:
            return s  # M singular: s is a root to rounding
        s -= step
        if abs(step) < tol * (1.0 + abs(s)):
            return s
    raise RuntimeError(f"characteristic_root: no convergence from {guess!r} in {max_iter} Newton steps (at {s!r})")
