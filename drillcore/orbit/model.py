"""The region-wise model of eqs 4.40/4.41: exact free flight and the smooth contact law.

In free flight (r < 1) eq 4.40/4.41 is z'' + 2 xi z' + a z = f(tau), a linear oscillator driven by three
rotating harmonics (eqs 4.18/4.19: (1 - lambda sin 3 theta) e^{i theta} = e^{i theta} + (i lambda/2)
(e^{4 i theta} - e^{-2 i theta})), propagated in closed form; :meth:`RegionModel.find_contact` locates the
instant it reaches the wall r = 1 (eq 4.9). In contact the right-hand side is :meth:`RegionModel.acc`, the
contact law b (1 + i mu)(1 - 1/r) z of eqs 4.10-4.17 continued analytically below r = 1.
"""

from __future__ import annotations

import cmath
import math

import numpy as np
from scipy.optimize import brentq

from .params import OrbitParams

__all__ = ["G_GRAZE", "RegionModel", "dense_poly", "free_steady_state"]

#: a free orbit whose r^2 - 1 peaks below this is taken as missing the wall (penetration < 5e-14 delta)
G_GRAZE = 1e-13


def dense_poly(F, x):
    """DOP853's dense-output polynomial (Hairer's ``contd8``) at fraction x (scalar or array), without the
    y_old term; ``F`` its 7 coefficients."""
    y = F[6] * x
    y = (y + F[5]) * (1 - x)
    y = (y + F[4]) * x
    y = (y + F[3]) * (1 - x)
    y = (y + F[2]) * x
    y = (y + F[1]) * (1 - x)
    y = (y + F[0]) * x
    return y


class RegionModel:
    """Region-wise data of one parameter set."""

    def __init__(self, p: OrbitParams):
        self.p = p
        self.xi, self.a, self.rho = p.xi, p.a, p.rho
        self.B = p.b * complex(1.0, p.mu)
        self.c0 = p.f0 * cmath.exp(1j * p.phi)
        self.lam = p.lam
        Fk, wk = p.harmonics()
        self.Fk, self.wk = Fk, wk
        # free flight: particular solution of z'' + 2 xi z' + a z = f
        self.Pk = Fk / (self.a - wk**2 + 2j * p.xi * wk)
        self._pw = [(complex(P), float(w)) for P, w in zip(self.Pk, wk)]
        d = cmath.sqrt(p.xi**2 - self.a)
        self.s1, self.s2 = -p.xi + d, -p.xi - d
        wmax = max(4.0 * p.rho, abs(d.imag), 1e-3)
        self.dt_scan = (2.0 * math.pi / wmax) / 16.0  # maxima of r between samples are found from dr/dt

    # forcing and contact right-hand side
    def acc(self, t, z, v):
        th = self.rho * t
        f = self.c0 * (1.0 - self.lam * math.sin(3.0 * th)) * cmath.exp(1j * th)
        r = abs(z)
        return f - 2.0 * self.xi * v - self.a * z - self.B * (1.0 - 1.0 / r) * z

    # exact free flight
    def particular(self, t):
        e = np.exp(1j * np.multiply.outer(t, self.wk))
        return e @ self.Pk, e @ (1j * self.wk * self.Pk)

    def free_scalar(self, t, t0, c1, c2):
        """(z, z') of the free flight at one time t (Python complex arithmetic)."""
        z = v = 0j
        for P, w in self._pw:
            e = P * cmath.exp(1j * w * t)
            z += e
            v += 1j * w * e
        e1, e2 = c1 * cmath.exp(self.s1 * (t - t0)), c2 * cmath.exp(self.s2 * (t - t0))
        return z + e1 + e2, v + self.s1 * e1 + self.s2 * e2

    def free_coeffs(self, t0, z0, v0):
        p, dp = self.free_scalar(t0, t0, 0j, 0j)
        w0, dw0 = z0 - p, v0 - dp
        c1 = (dw0 - self.s2 * w0) / (self.s1 - self.s2)
        return c1, w0 - c1

    def free_eval(self, t, t0, c1, c2):
        p, dp = self.particular(t)
        e1, e2 = np.exp(self.s1 * (t - t0)), np.exp(self.s2 * (t - t0))
        return p + c1 * e1 + c2 * e2, dp + self.s1 * c1 * e1 + self.s2 * c2 * e2

    def find_contact(self, t0, t_end, c1, c2):
        """First tau in (t0, t_end] where the free orbit reaches r = 1, else None."""

        def g(t):
            z, _ = self.free_scalar(t, t0, c1, c2)
            return z.real * z.real + z.imag * z.imag - 1.0

        def dg(t):
            z, v = self.free_scalar(t, t0, c1, c2)
            return 2.0 * (z.real * v.real + z.imag * v.imag)

        start, n = t0, 32
        while start < t_end:
            ts = start + self.dt_scan * np.arange(n + 1)
            if ts[-1] >= t_end:
                ts = np.append(ts[ts < t_end], t_end)
            z, v = self.free_eval(ts, t0, c1, c2)
            gs = np.abs(z) ** 2 - 1.0
            dgs = 2.0 * (np.conj(z) * v).real
            if start == t0:
                gs[0] = min(gs[0], -1e-300)  # leaving the wall: the start is not a new contact
            cross = (gs[1:] > G_GRAZE) & (gs[:-1] < 0.0)
            peak = (dgs[:-1] > 0.0) & (dgs[1:] <= 0.0)  # a local maximum of r inside
            for i in np.nonzero(cross | peak)[0]:
                lo, hi = float(ts[i]), float(ts[i + 1])
                if not cross[i]:
                    if dg(lo) <= 0.0 or dg(hi) > 0.0:
                        continue
                    hi = brentq(dg, lo, hi, xtol=1e-15, rtol=1e-15)
                    if g(hi) <= G_GRAZE:  # misses the wall, or grazes it by < 1e-13 clearance
                        continue
                if lo == t0:
                    # the orbit starts on the wall (r = 1 to rounding) moving inward: bracket the
                    # return from the bottom of the dip, never from the start itself
                    if dg(lo) < 0.0 and dg(hi) > 0.0:
                        lo = brentq(dg, lo, hi, xtol=1e-15, rtol=1e-15)
                    else:
                        sub = np.linspace(lo, hi, 257)[1:]
                        zz, _ = self.free_eval(sub, t0, c1, c2)
                        lo = float(sub[np.argmin(np.abs(zz))])
                    if g(lo) >= 0.0:
                        return lo
                return brentq(g, lo, hi, xtol=1e-15, rtol=1e-15)
            start = float(ts[-1])
            n = min(4 * n, 8192)
        return None


def free_steady_state(params: OrbitParams, tau):
    """Steady orbit of the linear rotating-force oscillator (no wall): sum of F_k e^{i w_k tau} / (a - w_k^2 + 2 i xi w_k)."""
    return RegionModel(params).particular(np.asarray(tau, dtype=float))[0]
