"""Sampling an orbit record of :mod:`~drillcore.orbit.engine` (numba): z and z' at given times.

A record holds the pieces of an orbit in time order: free flights (kind 0: t0, t1, c1, c2; the closed form of
eqs 4.40/4.41 in free flight, the particular solution of the rotating harmonics rho, 4 rho, -2 rho of eqs
4.18/4.19 plus c1 e^{s1 (t - t0)} + c2 e^{s2 (t - t0)}) and DOP853 contact steps (kind 1: t0, h, z0, v0 and the
7 + 7 coefficients of the continuous extension). :func:`evaluate_sorted` samples nondecreasing times in one pass,
:func:`evaluate_grid` a uniform grid (free flights by turning phasors), :func:`evaluate_at` any times; the free
flights by :func:`free_eval` (two sines and cosines and one exponential), the steps by :func:`horner`.
"""

from __future__ import annotations

import cmath
import math

import numpy as np

from ..numerics.dop853_step import poly

try:  # pragma: no cover - the except branch runs only where numba cannot be imported
    import numba
except ImportError:  # pragma: no cover
    numba = None

__all__ = ["free_eval", "horner", "piece_value", "evaluate_sorted", "evaluate_grid", "evaluate_at"]


def _free_eval(m, t, t0, c1, c2):
    """(z, z') of the free flight as :func:`drillcore.orbit.engine.free_state`, for sampling (the scans, the output grids, the holes):
    the components rho, 4 rho, -2 rho from one e^{i rho t} (squared, squared again, conjugated) and the two
    exponentials from one e^{-xi (t - t0)} and one e^{i w_d (t - t0)} (s1, s2 = -xi +- i w_d): two sines and
    cosines and one exponential instead of five complex exponentials, equal to a few units in the last place."""
    rho = m[2].real
    th = rho * t
    e1 = complex(math.cos(th), math.sin(th))
    e2 = e1 * e1
    e4 = e2 * e2
    em2 = e2.conjugate()
    a1 = m[6] * e1
    a4 = m[7] * e4
    am2 = m[8] * em2
    z = a1 + a4 + am2
    v = 1j * rho * (a1 + 4.0 * a4 - 2.0 * am2)
    s1 = m[12]
    tau = t - t0
    ex = math.exp(s1.real * tau)
    wd = s1.imag * tau
    r = complex(math.cos(wd), math.sin(wd))
    k1 = c1 * (ex * r)
    k2 = c2 * (ex * r.conjugate())
    return z + k1 + k2, v + s1 * k1 + m[13] * k2


def _piece_value(m, rec, k, t):
    """(z, z') of piece k of the record at t."""
    if rec[0][k] == 0:
        return _free_eval(m, t, rec[1][k], rec[4][k], rec[5][k])
    x = (t - rec[1][k]) / rec[3][k]
    return rec[4][k] + poly(rec[6], k, x), rec[5][k] + poly(rec[7], k, x)


def _evaluate_sorted(m, rec, n, t, z, v):
    """(z, z') at the nondecreasing times t (into z, v) from the first n pieces: piece k serves
    t0_k <= t < t0_{k+1} (the last piece whose start is <= t, as :func:`drillcore.orbit.results.evaluate_orbit`)."""
    if t.size == 0:
        return
    k = max(np.searchsorted(rec[1][:n], t[0], side="right") - 1, 0)
    for i in range(t.size):
        while k + 1 < n and rec[1][k + 1] <= t[i]:
            k += 1
        z[i], v[i] = _piece_value(m, rec, k, t[i])


def _evaluate_grid(m, rec, n, t, z, v):
    """As :func:`evaluate_sorted` on a uniform grid t (the output grids, the sample windows, the hole's samples):
    along a run of samples in one free flight the phasors e^{i rho t} and the two exponentials turn by their
    per-sample factors, recomputed exactly every 32 samples (the values are those at the ideal grid times,
    within a few units in the last place of t of the rounded ones: relative differences ~1e-13 at most)."""
    N = t.size
    if N == 0:
        return
    kind, t0s, _, hs, a, b, Fz, Fv = rec
    rho = m[2].real
    s1 = m[12]
    s2 = m[13]
    P1 = m[6]
    P2 = m[7]
    P3 = m[8]
    k = max(np.searchsorted(t0s[:n], t[0], side="right") - 1, 0)
    i = 0
    while i < N:
        while k + 1 < n and t0s[k + 1] <= t[i]:
            k += 1
        j = i + 1
        if k + 1 < n:
            nxt = t0s[k + 1]
            while j < N and t[j] < nxt:
                j += 1
        else:
            j = N
        if kind[k] == 1:
            for ii in range(i, j):
                x = (t[ii] - t0s[k]) / hs[k]
                z[ii] = a[k] + poly(Fz, k, x)
                v[ii] = b[k] + poly(Fv, k, x)
        elif j - i < 8:
            for ii in range(i, j):
                z[ii], v[ii] = _free_eval(m, t[ii], t0s[k], a[k], b[k])
        else:
            dt = (t[j - 1] - t[i]) / (j - 1 - i)
            R1 = complex(math.cos(rho * dt), math.sin(rho * dt))
            Rs1 = cmath.exp(s1 * dt)
            Rs2 = cmath.exp(s2 * dt)
            E1 = W1 = W2 = 0j
            for ii in range(i, j):
                if (ii - i) % 32 == 0:
                    th = rho * t[ii]
                    E1 = complex(math.cos(th), math.sin(th))
                    tau = t[ii] - t0s[k]
                    ex = math.exp(s1.real * tau)
                    wd = s1.imag * tau
                    r = complex(math.cos(wd), math.sin(wd))
                    W1 = a[k] * (ex * r)
                    W2 = b[k] * (ex * r.conjugate())
                else:
                    E1 = E1 * R1
                    W1 = W1 * Rs1
                    W2 = W2 * Rs2
                E2 = E1 * E1
                a1 = P1 * E1
                a4 = P2 * (E2 * E2)
                am2 = P3 * E2.conjugate()
                z[ii] = a1 + a4 + am2 + W1 + W2
                v[ii] = 1j * rho * (a1 + 4.0 * a4 - 2.0 * am2) + s1 * W1 + s2 * W2
        i = j


def _evaluate_at(m, rec, n, t, z, v):
    """As :func:`evaluate_sorted` at any times (each piece found by bisection on the starts)."""
    starts = rec[1][:n]
    for i in range(t.size):
        k = np.searchsorted(starts, t[i], side="right") - 1
        k = min(max(k, 0), n - 1)
        z[i], v[i] = _piece_value(m, rec, k, t[i])


if numba is not None:  # pragma: no cover
    _free_eval = numba.njit(cache=True, inline="always")(_free_eval)
    _piece_value = numba.njit(cache=True, inline="always")(_piece_value)
    _evaluate_sorted = numba.njit(cache=True)(_evaluate_sorted)
    _evaluate_grid = numba.njit(cache=True)(_evaluate_grid)
    _evaluate_at = numba.njit(cache=True)(_evaluate_at)
free_eval, horner, piece_value = _free_eval, poly, _piece_value  # horner: DOP853's continuous extension
evaluate_sorted, evaluate_grid, evaluate_at = _evaluate_sorted, _evaluate_grid, _evaluate_at
