"""The integrators of chapter 6's torsional model: a fourth-order Magnus exponential integrator (and its
dense re-integration over windows), scipy's Radau as the independent check, and their helpers.

The torsional natural frequency sqrt(K_t / J) is thousands of times the spindle frequency, so eq 6.6 is stiff
and lightly damped: the Magnus propagator exp(Z) carries the fast mode exactly (Cayley-Hamilton closed form for
2x2), the steps are computed vectorised and chained by a blocked affine scan (both in
:mod:`drillcore.numerics.magnus`), and every half revolution (where K_s jumps or kinks, :func:`switch_times`) is a node.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from ..numerics.magnus import ForcedOscillator, magnus_steps
from .stiffness import high_half, system_stiffness

__all__ = [
    "switch_times",
    "oscillator",
    "stiffness_fun",
    "run_magnus",
    "run_radau",
    "dense_windows",
    "merge_windows",
    "hermite_extreme",
]


def switch_times(t_end, omega, model):
    """Segment edges: every half revolution (where K_s jumps or kinks), 0 and t_end."""
    edges = [0.0, t_end]
    if model != "linear":
        k = np.arange(1, int(math.floor(t_end * omega / math.pi)) + 1)
        edges += list(k * math.pi / omega)
    e = np.unique(np.asarray(edges, dtype=float))
    e = e[(e >= 0.0) & (e <= t_end)]
    keep = np.concatenate([[True], np.diff(e) > 1e-12 * max(t_end, 1.0)])
    e = e[keep]
    e[-1] = t_end  # a switch within rounding of t_end must not replace it (the last samples)
    return e


def stiffness_fun(omega, kt, kc, model):
    """K_s(t) for arrays, evaluated strictly inside a half cycle (steps never straddle a switch)."""
    if model == "linear":
        return lambda t: np.full(np.shape(t), kt)
    return lambda t: system_stiffness(t, omega, kt, kc, model)


def oscillator(p, thc=None) -> ForcedOscillator:
    """Eq 6.6 (``thc`` None) or eq 6.11 (theta_c(t) callable: F = T (1 - lambda sin wt) - K_s theta_c) of the
    :class:`~drillcore.torsion.parameters.TorsionParams` ``p``."""
    T, lam, omega = p.mean_torque, p.lam, p.omega
    Kf = stiffness_fun(omega, p.kt, p.kc, p.model)
    if thc is None:
        ffun = lambda t: T * (1.0 - lam * np.sin(omega * t))  # noqa: E731
    else:
        ffun = lambda t: T * (1.0 - lam * np.sin(omega * t)) - Kf(t) * np.asarray(thc(t), dtype=float)  # noqa: E731
    return ForcedOscillator(Kf, ffun, p.J, p.C)


def run_magnus(p, t_out, edges, thc, y0, h_max):
    """Magnus steps of eq 6.6/6.11 (parameters ``p``, theta_c ``thc`` or None) from ``y0`` = (theta, theta'),
    step <= ``h_max``, with every output time and every edge a node. Returns (theta, theta', steps) at t_out."""
    base = np.union1d(t_out, edges)
    keep = np.concatenate([[True], np.diff(base) > 1e-12 * base[-1]])
    base = base[keep]
    base[-1] = t_out[-1]
    d = np.diff(base)
    m = np.maximum(1, np.ceil(d / h_max - 1e-9)).astype(int)
    first = np.cumsum(m) - m
    idx = np.repeat(np.arange(d.size), m)
    frac = (np.arange(m.sum()) - first[idx]) / m[idx]
    nodes = np.append(base[idx] + d[idx] * frac, base[-1])
    y = magnus_steps(nodes, oscillator(p, thc), list(y0))
    node_of_base = np.append(first, m.sum())
    hi = np.clip(np.searchsorted(base, t_out), 1, base.size - 1)
    pos = np.where(np.abs(base[hi] - t_out) <= np.abs(base[hi - 1] - t_out), hi, hi - 1)  # nearest node
    out = y[node_of_base[pos]]
    return out[:, 0], out[:, 1], int(m.sum())


def run_radau(p, t_out, edges, thc, y0, solver, scale):
    """scipy's Radau on eq 6.6/6.11 in scaled variables (theta / ``scale``, theta' / (scale omega_t)), segment by
    segment between the ``edges``, with the analytic Jacobian (the independent check of :func:`run_magnus`)."""
    T, lam, omega, kt, kc, J, C, model = p.mean_torque, p.lam, p.omega, p.kt, p.kc, p.J, p.C, p.model
    rtol, steps_per_rev = solver.rtol, solver.steps_per_rev
    th0, dth0 = y0
    wn = math.sqrt(kt / J)
    thc_fun = (lambda t: 0.0) if thc is None else (lambda t: float(thc(t)))
    n_out = t_out.size
    theta = np.empty(n_out)
    dtheta = np.empty(n_out)
    theta[0], dtheta[0] = th0, dth0
    y = np.array([th0 / scale, dth0 / (scale * wn)])
    max_step = 2.0 * math.pi / omega / steps_per_rev
    nsteps = 0
    for a, b in zip(edges[:-1], edges[1:]):
        mid = 0.5 * (a + b)
        if model == "half-sine" and bool(high_half(mid, omega)):
            Kfun = lambda t: kt + kc * abs(math.sin(omega * t))  # noqa: E731
        else:
            k_mid = float(system_stiffness(mid, omega, kt, kc, model))
            Kfun = lambda t, _k=k_mid: _k  # noqa: E731

        def rhs(t, u, Kfun=Kfun):
            K = Kfun(t)
            F = T * (1.0 - lam * math.sin(omega * t)) - K * thc_fun(t)
            return [wn * u[1], (F / scale - K * u[0] - C * wn * u[1]) / (J * wn)]

        def jac(t, u, Kfun=Kfun):
            return [[0.0, wn], [-Kfun(t) / (J * wn), -C / J]]

        sol = solve_ivp(
            rhs, (a, b), y, method="Radau", jac=jac, rtol=rtol, atol=rtol * 1e-2, max_step=max_step, dense_output=True
        )
        if not sol.success:
            raise RuntimeError(f"Radau failed on [{a}, {b}] s: {sol.message}")
        nsteps += sol.t.size - 1
        sel = (t_out > a) & (t_out <= b)
        if np.any(sel):
            u = sol.sol(t_out[sel])
            theta[sel] = u[0] * scale
            dtheta[sel] = u[1] * scale * wn
        y = sol.y[:, -1]
    return theta, dtheta, nsteps


def dense_windows(osc, samples, windows, edges, dt):
    """Re-integrate (Magnus, step <= dt) over each window [a, b], starting from the sampled state at the
    last sample t_i <= a (the samples are integrator nodes). Returns the merged samples (t, theta, theta')
    of the input grid and all windows, sorted by time. ``samples`` = (t, theta, theta'), ``osc`` the
    :class:`ForcedOscillator`."""
    t, theta, dtheta = samples
    ts, ths, dths = [t], [theta], [dtheta]
    for a, b in windows:
        i = max(int(np.searchsorted(t, a, side="right")) - 1, 0)
        t0 = float(t[i])
        if b <= t0:
            continue
        n = max(1, int(math.ceil((b - t0) / dt)))
        nodes = np.union1d(np.linspace(t0, b, n + 1), edges[(edges > t0) & (edges < b)])
        y = magnus_steps(nodes, osc, [float(theta[i]), float(dtheta[i])])
        ts.append(nodes[1:])
        ths.append(y[1:, 0])
        dths.append(y[1:, 1])
    tt = np.concatenate(ts)
    order = np.argsort(tt, kind="stable")
    return tt[order], np.concatenate(ths)[order], np.concatenate(dths)[order]


def merge_windows(windows):
    """Sorted union of overlapping intervals [(a, b), ...]."""
    out = []
    for a, b in sorted(windows):
        if out and a <= out[-1][1]:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [tuple(w) for w in out]


def hermite_extreme(t, y, dy, k, sign):
    """Refine a sampled extremum at index k with the cubic Hermite interpolant on its two neighbouring
    intervals (sign +1: maximum, -1: minimum). Returns (t*, y*)."""
    best_t, best_y = float(t[k]), float(y[k])
    s = np.linspace(0.0, 1.0, 257)
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    for i in (k - 1, k):
        if i < 0 or i + 1 >= t.size:
            continue
        h = t[i + 1] - t[i]
        if h <= 0:
            continue
        v = h00 * y[i] + h10 * h * dy[i] + h01 * y[i + 1] + h11 * h * dy[i + 1]
        j = int(np.argmax(sign * v))
        if sign * v[j] > sign * best_y:
            best_t, best_y = float(t[i] + s[j] * h), float(v[j])
    return best_t, best_y
