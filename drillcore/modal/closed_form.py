"""The analytic limit of chapter 3: the uniform clamped-free Euler-Bernoulli beam.

Its characteristic equation 1 + cos(bL) cosh(bL) = 0, frequencies and mode shapes are what eq 3.1
reduces to for an untwisted strip (or a square section); the notebooks and tests verify the
twisted-drill routes against them.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from ..params import require_int, require_positive

__all__ = [
    "cantilever_beta_L",
    "uniform_cantilever_shape",
    "uniform_cantilever_frequencies",
    "uniform_cantilever_node",
    "normalise_shapes",
]


def normalise_shapes(shapes) -> np.ndarray:
    """Scale each row so max |y| = 1 with the tip value positive (the normalisation of every mode shape here)."""
    out = np.array(shapes, dtype=float)
    for r in out:
        r /= r[np.argmax(np.abs(r))]
        if r[-1] < 0:
            r *= -1.0
    return out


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
    """Clamped-free mode shape cosh - cos - sigma (sinh - sin) at xi = x / L, normalised as :func:`normalise_shapes`."""
    bl = require_positive("beta_L", beta_L)
    z = bl * np.asarray(xi, dtype=float)
    sigma = (math.cosh(bl) + math.cos(bl)) / (math.sinh(bl) + math.sin(bl))
    y = np.cosh(z) - np.cos(z) - sigma * (np.sinh(z) - np.sin(z))
    return normalise_shapes([y])[0]


def uniform_cantilever_frequencies(length, EI, mass_per_length, n_modes: int = 3) -> np.ndarray:
    """f_n = (beta_n L)^2 / (2 pi L^2) sqrt(E I / m) [Hz] of a uniform clamped-free beam."""
    L = require_positive("length", length)
    EI = require_positive("EI", EI)
    m = require_positive("mass_per_length", mass_per_length)
    bl = cantilever_beta_L(n_modes)
    return bl**2 / (2.0 * math.pi * L**2) * math.sqrt(EI / m)


def uniform_cantilever_node(mode: int = 2, n: int = 100001) -> float:
    """xi = x / L of the first interior node of the uniform cantilever's mode ``mode`` (>= 2).

    Sampled on ``n`` points and interpolated linearly inside the sign change (0.783 L for mode 2).
    """
    k = require_int("mode", mode, minimum=2)
    xi = np.linspace(0.0, 1.0, require_int("n", n, minimum=3))
    s = uniform_cantilever_shape(cantilever_beta_L(k)[k - 1], xi)
    i = np.nonzero(np.diff(np.sign(s[1:])))[0][0] + 1  # sign change between xi[i] and xi[i + 1]
    return float(xi[i] - s[i] * (xi[i + 1] - xi[i]) / (s[i + 1] - s[i]))
