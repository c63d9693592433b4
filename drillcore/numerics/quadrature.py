"""Composite Gauss-Legendre quadrature (the chapter-2 route of drillcore.static, reused by modal and twisted).

A panel of order ``n`` integrates polynomials of degree 2n - 1 exactly (Abramowitz & Stegun 25.4.29);
equal panels keep each one clear of the integrand's complex singularities (the panel count is the
model's business, e.g. :func:`drillcore.static.panel_count`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["GL_ORDER", "gauss_legendre"]

GL_ORDER = 16  #: default nodes per panel


def gauss_legendre(a: float, b: float, n_panels: int, order: int = GL_ORDER) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights of composite Gauss-Legendre on [a, b] with ``n_panels`` equal panels of ``order`` nodes."""
    t, w = np.polynomial.legendre.leggauss(order)
    edges = np.linspace(a, b, n_panels + 1)
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[:-1] + edges[1:])
    x = (mid[:, None] + half[:, None] * t[None, :]).ravel()
    wt = (half[:, None] * w[None, :]).ravel()
    return x, wt
