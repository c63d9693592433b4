"""drillcore.numerics: composite Gauss-Legendre and drillcore's own DOP853 table."""

import math

import numpy as np
import pytest

from drillcore.numerics import dop853, gauss_legendre


def test_gauss_legendre_is_exact_to_degree_2n_minus_1():
    x, w = gauss_legendre(-1.0, 2.0, 3, order=4)
    for k in range(8):
        assert np.sum(w * x**k) == pytest.approx((2.0 ** (k + 1) - (-1.0) ** (k + 1)) / (k + 1), rel=1e-13, abs=1e-13)
    assert np.sum(w * x**8) != pytest.approx((2.0**9 + 1.0) / 9, rel=1e-13)  # degree 8 is not (1 panel of 4)
    x, w = gauss_legendre(0.0, math.pi, 4)
    assert np.sum(w * np.sin(x)) == pytest.approx(2.0, rel=1e-15)


def _tree_weights(b, A, c):
    """The order conditions of a Runge-Kutta method up to order 4 (b.1, b.c, b.c^2, b.Ac, b.c^3, b.cAc, b.Ac^2, b.AAc)."""
    one = np.ones_like(c)
    return [
        b @ one - 1,
        b @ c - 1 / 2,
        b @ c**2 - 1 / 3,
        b @ (A @ c) - 1 / 6,
        b @ c**3 - 1 / 4,
        b @ (c * (A @ c)) - 1 / 8,
        b @ (A @ c**2) - 1 / 12,
        b @ (A @ (A @ c)) - 1 / 24,
    ]


def test_dop853_table_satisfies_the_order_conditions():
    n = dop853.N_STAGES
    A, b, c = dop853.A[:n, :n], dop853.B, dop853.C[:n]
    assert np.allclose(A.sum(axis=1), c, rtol=0, atol=1e-14)  # row sums are the nodes
    assert np.abs(_tree_weights(b, A, c)).max() < 1e-14
    # the bushy trees b . c^(k-1) = 1/k up to order 8
    for k in range(1, 9):
        assert b @ c ** (k - 1) == pytest.approx(1.0 / k, rel=1e-13, abs=1e-15), k
    assert b @ c**8 != pytest.approx(1.0 / 9, rel=1e-10)  # and no further
    assert abs(dop853.E5.sum()) < 1e-14 and abs(dop853.E3.sum()) < 1e-14  # error estimators: differences of weights


def test_dop853_step_has_order_8():
    """One step of the table on y' = y: the local error shrinks as h^9."""
    n = dop853.N_STAGES

    def step(h):
        k = np.zeros(n)
        for s in range(n):
            k[s] = 1.0 + h * dop853.A[s, :s] @ k[:s]
        return 1.0 + h * dop853.B @ k

    errs = [abs(step(h) - math.exp(h)) for h in (0.4, 0.2)]
    assert math.log2(errs[0] / errs[1]) == pytest.approx(9.0, abs=0.3)
