"""The parts of one DOP853 step that every compiled kernel of drillcore shares (numba; plain Python without it).

A kernel keeps its own right-hand side (the chapter-4 contact law in :mod:`drillcore.orbit.kernel`, the delay
equation in :mod:`drillcore.regen.kernel`) and its own switching logic; the rest of a step is the same to the letter
and lives here: the stage sums, the 8th-order update, the error norm and step-size factors of Hairer's dop853.f,
and the 7th-order continuous extension with its evaluation (Hairer, Norsett and Wanner, *Solving Ordinary
Differential Equations I*, 2nd ed., section II.10; the coefficients are :mod:`drillcore.numerics.dop853`'s).
The state is the complex pair (z, z'); the stage derivatives are ``Kz`` (of z: the velocities) and ``Kv`` (of z').
"""

from __future__ import annotations

import numpy as np

from . import dop853 as _dop

try:  # pragma: no cover - the except branch runs only where numba cannot be imported
    import numba
except ImportError:  # pragma: no cover
    numba = None

__all__ = [
    "A",
    "C",
    "B",
    "E3",
    "E5",
    "D",
    "NS",
    "stage_sum",
    "weighted_sum",
    "error_norm",
    "rejected_step",
    "step_factor",
    "dense_output",
    "record_step",
    "poly",
]

A = np.ascontiguousarray(_dop.A, dtype=np.float64)
C = np.ascontiguousarray(_dop.C, dtype=np.float64)
B = np.ascontiguousarray(_dop.B, dtype=np.float64)
E3 = np.ascontiguousarray(_dop.E3, dtype=np.float64)
E5 = np.ascontiguousarray(_dop.E5, dtype=np.float64)
D = np.ascontiguousarray(_dop.D, dtype=np.float64)
NS = _dop.N_STAGES


def stage_sum(A, s, Kz, Kv):
    """(sum_j A[s, j] Kz[j], sum_j A[s, j] Kv[j]) over j < s, the zero coefficients skipped: stage s's increment
    per unit step."""
    dz = 0j
    dv = 0j
    for j in range(s):
        c = A[s, j]
        if c != 0.0:
            dz += c * Kz[j]
            dv += c * Kv[j]
    return dz, dv


def weighted_sum(W, n, Kz, Kv):
    """(sum_j W[j] Kz[j], sum_j W[j] Kv[j]) over j < n: the update (W = B) of a step."""
    dz = 0j
    dv = 0j
    for j in range(n):
        dz += W[j] * Kz[j]
        dv += W[j] * Kv[j]
    return dz, dv


def error_norm(E5, E3, Kz, Kv, n, hh, sz, sv):
    """dop853's error of a step of length ``hh`` (the 5th-order estimate corrected by the 3rd), scaled by ``sz``
    and ``sv`` (tol + tol |z|, tol + tol |z'|): the step is accepted when it is <= 1."""
    e5z = 0j
    e5v = 0j
    e3z = 0j
    e3v = 0j
    for j in range(n):
        e5z += E5[j] * Kz[j]
        e5v += E5[j] * Kv[j]
        e3z += E3[j] * Kz[j]
        e3v += E3[j] * Kv[j]
    n5 = (abs(e5z) / sz) ** 2 + (abs(e5v) / sv) ** 2
    n3 = (abs(e3z) / sz) ** 2 + (abs(e3v) / sv) ** 2
    return 0.0 if (n5 == 0.0 and n3 == 0.0) else abs(hh) * n5 / np.sqrt((n5 + 0.01 * n3) * 2.0)


def rejected_step(hh, err):
    """The next try after a rejected step of length ``hh`` with error ``err`` (> 1)."""
    return hh * max(0.2, 0.9 * err ** (-1.0 / 8.0))


def step_factor(err, rejected):
    """The growth of the next step after an accepted one (at most 10; at most 1 right after a rejection)."""
    fac = 10.0 if err == 0.0 else min(10.0, 0.9 * err ** (-1.0 / 8.0))
    return min(1.0, fac) if rejected else fac


def dense_output(Fz, Fv, k, Dz, Dv, Kz, Kv, hh, D, ns):
    """Row ``k`` of the continuous extensions ``Fz``, ``Fv`` of a step of length ``hh`` (Dz, Dv its increments;
    ``Kz``, ``Kv`` all 16 stages, ``ns`` the step's stage count): the 7 coefficients :func:`poly` evaluates."""
    Fz[k, 0] = Dz
    Fz[k, 1] = hh * Kz[0] - Dz
    Fz[k, 2] = 2.0 * Dz - hh * (Kz[ns] + Kz[0])
    Fv[k, 0] = Dv
    Fv[k, 1] = hh * Kv[0] - Dv
    Fv[k, 2] = 2.0 * Dv - hh * (Kv[ns] + Kv[0])
    for i in range(4):
        sz = 0j
        sv = 0j
        for j in range(16):
            c = D[i, j]
            if c != 0.0:
                sz += c * Kz[j]
                sv += c * Kv[j]
        Fz[k, 3 + i] = hh * sz
        Fv[k, 3 + i] = hh * sv


def record_step(t0s, hs, zs, vs, t1s, k, t, hh, z, v, t1):
    """Row ``k`` of a step record (the layout :mod:`drillcore.orbit.sampling` reads): the step's start ``t``, its
    length ``hh``, the start state (``z``, ``v``) and where it ends, ``t1`` (t + hh, or earlier when cut at a
    switch); its continuous extension is :func:`dense_output`'s row ``k``."""
    t0s[k] = t
    hs[k] = hh
    zs[k] = z
    vs[k] = v
    t1s[k] = t1


def poly(F, k, x):
    """The continuous extension of step ``k`` at the fraction ``x`` of the step: its value minus the step's start."""
    y = F[k, 6] * x
    y = (y + F[k, 5]) * (1 - x)
    y = (y + F[k, 4]) * x
    y = (y + F[k, 3]) * (1 - x)
    y = (y + F[k, 2]) * x
    y = (y + F[k, 1]) * (1 - x)
    y = (y + F[k, 0]) * x
    return y


if numba is not None:  # pragma: no cover
    stage_sum = numba.njit(cache=True, inline="always")(stage_sum)
    weighted_sum = numba.njit(cache=True, inline="always")(weighted_sum)
    error_norm = numba.njit(cache=True, inline="always")(error_norm)
    rejected_step = numba.njit(cache=True, inline="always")(rejected_step)
    step_factor = numba.njit(cache=True, inline="always")(step_factor)
    dense_output = numba.njit(cache=True, inline="always")(dense_output)
    record_step = numba.njit(cache=True, inline="always")(record_step)
    poly = numba.njit(cache=True, inline="always")(poly)
