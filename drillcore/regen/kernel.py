"""The regenerative drill's time integration compiled (numba): DOP853 steps of the delay equation with the wall
switches located, the delayed position read from the continuous extension of the earlier steps.

The right-hand side (:func:`acc`) is eqs 4.40/4.41 with the lips' force (:mod:`drillcore.regen`):

    z'' = f(tau) - 2 xi z' - a z - K [D + conj(D) e^{2 i theta}] - G [z' + conj(z') e^{2 i theta}]
          - [in contact] b (1 + i mu) (1 - 1/r) z,        D = z(tau) - z(tau - tau_d),

f the thesis's rotating, modulated imbalance (eqs 4.18/4.19). The contact term is switched by a region flag, as in
:mod:`drillcore.orbit.kernel`: in contact the law is continued analytically below r = 1 and a step that leaves the
wall is cut at the exit, located by bisection on its 7th-order continuous extension (8 points a step are checked);
a free step that reaches the wall is cut at the entry in the same way. Each accepted step is recorded as
:mod:`drillcore.orbit.sampling` reads an orbit (kind 1: t0, t1, h, z0, v0 and the 7 + 7 coefficients of the
extension), so the result samples itself, and cuts its hole, with the project's compiled evaluators.

**The delay.** The stages need z(t + c_s h - tau_d): before the start (t_start) the history (the drill centre half
a revolution before the start: a constant), after it the recorded step containing that time, its extension
evaluated there (Hairer's ``contd8``, the same interpolant the result is sampled with: the method of steps with
dense output, Bellen and Zennaro, Numerical Methods for Delay Differential Equations, Oxford 2003, ch. 4). A step
is at most tau_d / 2 long, so the delayed times lie in finished steps. The history's derivative jumps at the start
and reappears, smoothed, tau_d later: the steps end exactly at t_start + k tau_d (k = 1, 2, 3, breakpoints).
The error control, step-size rule and dense output are those of :mod:`drillcore.orbit.kernel` (Hairer's DOP853).

The Python reference is :func:`drillcore.regen.simulate_reference` (``scipy.integrate.solve_ivp``, DOP853, the
method of steps interval by interval with its own events): tests/test_regen.py requires the two to agree.
"""

from __future__ import annotations

import math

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

__all__ = ["A", "C", "B", "E3", "E5", "D", "NS", "N_PAR", "available", "acc", "history", "run", "STATUS"]

#: the parameter array: xi, a, rho, lam, c0 (the force phasor F/(k delta) e^{i phi}), b (1 + i mu), K, G, theta0,
#: tau_d, wall (1: on), t_start, the history's z, h_max
N_PAR = 14
#: run's status codes
STATUS = {0: "end", 1: "unbounded", 2: "record full", 3: "events full"}
#: points of a step's continuous extension checked for a wall crossing
N_CHECK = 8


def available() -> bool:
    return numba is not None


def _history(s, t0s, hs, z0s, Fz, n, kp, t_start, z_hist):
    """(z(s), index of the step it lies in) for s in the past: the history before t_start, else the recorded step
    whose start is the last <= s, searched from the index ``kp`` of the previous call."""
    if s <= t_start or n == 0:
        return z_hist, kp
    if kp >= n:
        kp = n - 1
    while kp > 0 and t0s[kp] > s:
        kp -= 1
    while kp + 1 < n and t0s[kp + 1] <= s:
        kp += 1
    x = (s - t0s[kp]) / hs[kp]
    return z0s[kp] + poly(Fz, kp, x), kp


def _acc(t, z, v, zd, contact, par):
    """z'' of the regenerative drill (module docstring) at t, given z, z' and z(t - tau_d)."""
    xi, a, rho, lam = par[0].real, par[1].real, par[2].real, par[3].real
    th = rho * t
    f = par[4] * (1.0 - lam * math.sin(3.0 * th)) * complex(math.cos(th), math.sin(th))
    ang = 2.0 * (th + par[8].real)
    e2 = complex(math.cos(ang), math.sin(ang))
    dz = z - zd
    out = f - 2.0 * xi * v - a * z - par[6] * (dz + dz.conjugate() * e2) - par[7] * (v + v.conjugate() * e2)
    if contact:
        out -= par[5] * (1.0 - 1.0 / abs(z)) * z
    return out


def _run(
    par,
    state,
    rec_t0,
    rec_t1,
    rec_h,
    rec_z,
    rec_v,
    rec_Fz,
    rec_Fv,
    n_rec,
    events,
    n_ev,
    t_end,
    tol,
    r_limit,
    A,
    C,
    B,
    E3,
    E5,
    D,
):
    """Integrate from ``state`` = [t, z, v, contact, h, first] to ``t_end``, appending steps to the record (n_rec
    used) and switch times to ``events``. Returns (status, n_rec, n_ev, accepted, rejected); ``state`` is updated.
    status: 0 end, 1 unbounded (|z| > r_limit), 2 record full, 3 events full (call again after growing them)."""
    t = state[0].real
    z = state[1]
    v = state[2]
    contact = state[3].real > 0.5
    h = state[4].real
    first = state[5].real > 0.5
    tau_d = par[9].real
    wall = par[10].real > 0.5
    t_start = par[11].real
    z_hist = par[12]
    hmax = par[13].real
    cap, cap_ev = rec_t0.size, events.size
    Kz = np.empty(16, np.complex128)
    Kv = np.empty(16, np.complex128)
    n_acc = 0
    n_rej = 0
    rejected = False
    kp = max(n_rec - 1, 0)
    zd, kp = _history(t - tau_d, rec_t0, rec_h, rec_z, rec_Fz, n_rec, kp, t_start, z_hist)
    az = _acc(t, z, v, zd, contact, par)
    status = 0
    while True:
        if n_rec >= cap:
            status = 2
            break
        if n_ev >= cap_ev:
            status = 3
            break
        hh = min(h, hmax, t_end - t)
        for kb in range(1, 4):  # the history's derivative jumps, tau_d apart from the start
            bp = t_start + kb * tau_d
            if bp > t + 1e-12 * max(1.0, t) and bp - t < hh:
                hh = bp - t
        if hh <= 1e-14 * max(1.0, t):
            break
        Kz[0] = v
        Kv[0] = az
        for s in range(1, NS):
            dz, dv = stage_sum(A, s, Kz, Kv)
            zs = z + hh * dz
            vs = v + hh * dv
            zd, kp = _history(t + C[s] * hh - tau_d, rec_t0, rec_h, rec_z, rec_Fz, n_rec, kp, t_start, z_hist)
            Kz[s] = vs
            Kv[s] = _acc(t + C[s] * hh, zs, vs, zd, contact, par)
        dz, dv = weighted_sum(B, NS, Kz, Kv)
        zn = z + hh * dz
        vn = v + hh * dv
        zd, kp = _history(t + hh - tau_d, rec_t0, rec_h, rec_z, rec_Fz, n_rec, kp, t_start, z_hist)
        an = _acc(t + hh, zn, vn, zd, contact, par)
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
        h_next = hh * step_factor(err, rejected)
        rejected = False
        for s in range(NS + 1, 16):  # the continuous extension's extra stages
            dz, dv = stage_sum(A, s, Kz, Kv)
            zs = z + hh * dz
            vs = v + hh * dv
            zd, kp = _history(t + C[s] * hh - tau_d, rec_t0, rec_h, rec_z, rec_Fz, n_rec, kp, t_start, z_hist)
            Kz[s] = vs
            Kv[s] = _acc(t + C[s] * hh, zs, vs, zd, contact, par)
        k = n_rec
        dense_output(rec_Fz, rec_Fv, k, zn - z, vn - v, Kz, Kv, hh, D, NS)
        # a wall crossing inside this step: free -> |z| > 1, contact -> |z| < 1
        icross = -1
        if wall:
            for i in range(1, N_CHECK + 1):
                w = z + poly(rec_Fz, k, i / N_CHECK)
                g = w.real * w.real + w.imag * w.imag - 1.0
                if (contact and g < 0.0) or (not contact and g > 0.0):
                    icross = i
                    break
        if icross >= 0:
            if icross == 1 and first and hh > 1e-9:  # starting on the wall: resolve it with a shorter step
                n_rej += 1
                h = hh / 8.0
                continue
            lo = (icross - 1) / N_CHECK
            hi = icross / N_CHECK
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if mid <= lo or mid >= hi:
                    break
                w = z + poly(rec_Fz, k, mid)
                g = w.real * w.real + w.imag * w.imag - 1.0
                if (contact and g < 0.0) or (not contact and g > 0.0):
                    hi = mid
                else:
                    lo = mid
            xr = hi
            record_step(rec_t0, rec_h, rec_z, rec_v, rec_t1, k, t, hh, z, v, t + xr * hh)
            n_rec += 1
            n_acc += 1
            z = z + poly(rec_Fz, k, xr)
            v = v + poly(rec_Fv, k, xr)
            t = t + xr * hh
            contact = not contact
            events[n_ev] = t
            n_ev += 1
            first = True
            h = h_next
            zd, kp = _history(t - tau_d, rec_t0, rec_h, rec_z, rec_Fz, n_rec, kp, t_start, z_hist)
            az = _acc(t, z, v, zd, contact, par)
            continue
        record_step(rec_t0, rec_h, rec_z, rec_v, rec_t1, k, t, hh, z, v, t + hh)
        n_rec += 1
        n_acc += 1
        first = False
        t = t + hh
        z = zn
        v = vn
        az = an
        h = h_next
        if abs(z) > r_limit:
            status = 1
            break
    state[0] = t
    state[1] = z
    state[2] = v
    state[3] = 1.0 if contact else 0.0
    state[4] = h
    state[5] = 1.0 if first else 0.0
    return status, n_rec, n_ev, n_acc, n_rej


#: the same functions in Python (the compiled ones are numba's versions of them)
acc, history = _acc, _history
if numba is not None:  # pragma: no cover
    _history = numba.njit(cache=True)(_history)
    _acc = numba.njit(cache=True)(_acc)
    run = numba.njit(cache=True)(_run)
else:  # pragma: no cover
    run = _run
