"""Compiled contact-phase kernel for :mod:`drillcore.orbit.integrate` (numba; the default contact integrator).

The same algorithm as the Python contact loop of :mod:`drillcore.orbit.integrate` — DOP853 steps of the smooth contact law with the
exit r = 1 located on the 7th-order continuous extension — written for ``numba.njit``. numba is a
declared dependency of drillcore (pyproject.toml, environment.md: the contact loop is ~77x RK45 at 1e-6
compiled, ~7x in pure Python). The Python loop in integrate.py is the fallback, used when numba cannot be
imported (then :func:`available` is False), and the reference this kernel is tested against:
tests/test_orbit.py requires the two to agree to rounding.
"""

from __future__ import annotations

import numpy as np

from ..numerics.dop853_step import (
    E3,
    E5,
    NS,
    A,
    B,
    C,
    D,
    dense_output,
    error_norm,
    poly,
    record_step,
    rejected_step,
    stage_sum,
    step_factor,
    weighted_sum,
)

try:  # pragma: no cover - the except branch runs only where numba cannot be imported
    import numba
except ImportError:  # pragma: no cover
    numba = None

__all__ = ["A", "C", "B", "E3", "E5", "D", "NS", "available", "contact", "poly"]


def available() -> bool:
    return numba is not None


def _acc(t, z, v, xi, a, rho, lam, c0, Bw):
    th = rho * t
    f = c0 * (1.0 - lam * np.sin(3.0 * th)) * complex(np.cos(th), np.sin(th))  # = exp(i th): exp(0) = 1 exactly
    r = abs(z)
    return f - 2.0 * xi * v - a * z - Bw * (1.0 - 1.0 / r) * z


def _contact(
    t, z, v, t_end, tol, r_limit, h, par, rec_t, rec_h, rec_z, rec_v, rec_Fz, rec_Fv, rec_t1, A, C, B, E3, E5, D
):
    """Integrate in contact. Returns (t, z, v, status, h, n_rec, n_acc, n_rej).

    status: 0 end, 1 exit (r = 1), 2 unbounded, 3 record buffer full (call again to continue).
    """
    xi, a, rho, lam = par[0].real, par[1].real, par[2].real, par[3].real
    c0, Bw = par[4], par[5]
    Kz = np.empty(16, np.complex128)
    Kv = np.empty(16, np.complex128)
    cap = rec_t.size
    n_rec = 0
    n_acc = 0
    n_rej = 0
    hmax = 1.0
    if h > hmax:
        h = hmax
    first = True
    rejected = False
    az = _acc(t, z, v, xi, a, rho, lam, c0, Bw)
    xs = np.array([0.25, 0.5, 0.75, 1.0])
    while True:
        hh = min(h, t_end - t)
        if hh <= 1e-14 * max(1.0, t):
            return t_end, z, v, 0, h, n_rec, n_acc, n_rej
        Kz[0] = v
        Kv[0] = az
        for s in range(1, NS):
            dz, dv = stage_sum(A, s, Kz, Kv)
            zs = z + hh * dz
            vs = v + hh * dv
            Kz[s] = vs
            Kv[s] = _acc(t + C[s] * hh, zs, vs, xi, a, rho, lam, c0, Bw)
        dz, dv = weighted_sum(B, NS, Kz, Kv)
        zn = z + hh * dz
        vn = v + hh * dv
        an = _acc(t + hh, zn, vn, xi, a, rho, lam, c0, Bw)
        Kz[NS] = vn
        Kv[NS] = an
        sz = tol + tol * max(abs(z), abs(zn))
        sv = tol + tol * max(abs(v), abs(vn))
        err = error_norm(E5, E3, Kz, Kv, NS + 1, hh, sz, sv)
        if err > 1.0:
            n_rej += 1
            h = rejected_step(hh, err)
            rejected = True
            continue
        h_next = min(hh * step_factor(err, rejected), hmax)
        rejected = False
        # continuous extension
        for s in range(NS + 1, 16):
            dz, dv = stage_sum(A, s, Kz, Kv)
            zs = z + hh * dz
            vs = v + hh * dv
            Kz[s] = vs
            Kv[s] = _acc(t + C[s] * hh, zs, vs, xi, a, rho, lam, c0, Bw)
        k = n_rec
        dense_output(rec_Fz, rec_Fv, k, zn - z, vn - v, Kz, Kv, hh, D, NS)
        # leaving the wall inside this step?
        ineg = -1
        for i in range(4):
            w = z + poly(rec_Fz, k, xs[i])
            if w.real * w.real + w.imag * w.imag - 1.0 < 0.0:
                ineg = i
                break
        if ineg >= 0:
            if ineg == 0 and first and hh > 1e-9:
                n_rej += 1
                h = hh / 8.0
                continue
            lo = 0.0 if ineg == 0 else xs[ineg - 1]
            hi = xs[ineg]
            w = z + poly(rec_Fz, k, lo)
            glo = w.real * w.real + w.imag * w.imag - 1.0
            if glo <= 0.0:
                lo = 1e-9
                w = z + poly(rec_Fz, k, lo)
                glo = w.real * w.real + w.imag * w.imag - 1.0
            if glo <= 0.0:
                xr = lo
            else:
                # bisection to machine precision on the continuous extension
                for _ in range(200):
                    mid = 0.5 * (lo + hi)
                    if mid <= lo or mid >= hi:
                        break
                    w = z + poly(rec_Fz, k, mid)
                    if w.real * w.real + w.imag * w.imag - 1.0 > 0.0:
                        lo = mid
                    else:
                        hi = mid
                xr = 0.5 * (lo + hi)
            record_step(rec_t, rec_h, rec_z, rec_v, rec_t1, k, t, hh, z, v, t + xr * hh)
            n_rec += 1
            n_acc += 1
            ze = z + poly(rec_Fz, k, xr)
            ve = v + poly(rec_Fv, k, xr)
            return t + xr * hh, ze, ve, 1, h_next, n_rec, n_acc, n_rej
        record_step(rec_t, rec_h, rec_z, rec_v, rec_t1, k, t, hh, z, v, t + hh)
        n_rec += 1
        n_acc += 1
        first = False
        t = t + hh
        z = zn
        v = vn
        az = an
        h = h_next
        if abs(zn) > r_limit:
            return t, z, v, 2, h, n_rec, n_acc, n_rej
        if n_rec == cap:
            return t, z, v, 3, h, n_rec, n_acc, n_rej


if numba is not None:  # pragma: no cover
    _acc = numba.njit(cache=True)(_acc)
    contact = numba.njit(cache=True)(_contact)
else:
    contact = None
