"""The independent route: ``scipy.integrate.solve_ivp`` on eqs 4.40/4.41 as printed.

:func:`rhs_4_40` is the right-hand side of eqs 4.40/4.41 for s = (x, y, x', y'), with the Heaviside switch of
eq 4.9 or one region's law; :func:`simulate_reference` integrates it, restarted at every located switch so
no step straddles r = 1. Used by the tests, the benchmark and the chapter-4 notebook's second route.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from .params import OrbitParams

__all__ = ["rhs_4_40", "ReferenceOrbit", "simulate_reference"]


def rhs_4_40(params: OrbitParams, region: str = "heaviside"):
    """f(tau, s) for s = (x, y, x', y') of eqs 4.40/4.41.

    ``region="heaviside"``: the switch H(r - 1) of eq 4.9 inside the right-hand side;
    ``"free"`` / ``"contact"``: one region's law everywhere (for integration between
    located switches, so no step sees the kink).
    """
    p = params
    a, b, xi, mu, f0, lam, rho, phi = p.a, p.b, p.xi, p.mu, p.f0, p.lam, p.rho, p.phi
    if region not in ("heaviside", "free", "contact"):
        raise ValueError(f"region must be 'heaviside', 'free' or 'contact', got {region!r}")

    def rhs(t, s):
        x, y, vx, vy = s
        r = math.hypot(x, y)
        if region == "contact" or (region == "heaviside" and r > 1.0):
            g = b * (1.0 - 1.0 / r)
        else:
            g = 0.0
        m = f0 * (1.0 - lam * math.sin(3.0 * rho * t))
        fx = m * math.cos(rho * t + phi)
        fy = m * math.sin(rho * t + phi)
        return [vx, vy, fx - 2 * xi * vx - a * x - g * x + g * mu * y, fy - 2 * xi * vy - a * y - g * y - g * mu * x]

    return rhs


@dataclass(frozen=True, eq=False)
class ReferenceOrbit:
    """The orbit by ``solve_ivp`` (:func:`simulate_reference`): samples ``tau``, ``x``, ``y``, ``vx``, ``vy``,
    the right-hand-side evaluations ``nfev`` and steps ``n_steps``, and ``bounded``."""

    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    nfev: int
    n_steps: int
    bounded: bool

    def to_record(self) -> dict:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}


def simulate_reference(
    params: OrbitParams,
    tau_end: float,
    tau_out=None,
    *,
    method: str = "DOP853",
    rtol: float = 1e-10,
    atol: float | None = None,
    events: bool = True,
    r_limit: float = 50.0,
):
    """Reference orbit by ``scipy.integrate.solve_ivp`` on eqs 4.40/4.41 (independent of :func:`simulate`).

    With ``events=True`` the switch r = 1 is located by solve_ivp's event finder and the
    integration restarted there with the other region's law, so no step straddles it;
    with ``events=False`` the Heaviside right-hand side is integrated straight through
    (what a plain ``solve_ivp`` call on eqs 4.40/4.41 does). Returns a :class:`ReferenceOrbit` (samples at
    ``tau_out`` when given).
    """
    rhs_h = rhs_4_40(params)
    rhs_free, rhs_contact = rhs_4_40(params, "free"), rhs_4_40(params, "contact")
    atol = rtol if atol is None else atol
    tau_out = None if tau_out is None else np.asarray(tau_out, dtype=float)

    def big(t, s):
        return math.hypot(s[0], s[1]) - r_limit

    big.terminal = True

    t, s = 0.0, np.zeros(4)
    ts, ys, nfev, nsteps, bounded = [], [], 0, 0, True
    inside = False  # the drill starts at rest at the centre

    while t < tau_end:

        def ev(t, s):
            return math.hypot(s[0], s[1]) - 1.0

        ev.terminal = True
        ev.direction = -1.0 if inside else 1.0  # the next switch: leaving or reaching the wall
        rhs = (rhs_contact if inside else rhs_free) if events else rhs_h
        sol = solve_ivp(
            rhs,
            (t, tau_end),
            s,
            method=method,
            rtol=rtol,
            atol=atol,
            events=[ev, big] if events else [big],
            dense_output=tau_out is not None,
        )
        nfev += sol.nfev
        nsteps += sol.t.size - 1
        if tau_out is not None:
            sel = (tau_out >= t) & (tau_out <= sol.t[-1])
            if sel.any():
                ts.append(tau_out[sel])
                ys.append(sol.sol(tau_out[sel]))
                tau_out = tau_out[~sel]
        else:
            ts.append(sol.t)
            ys.append(sol.y)
        if sol.status == 1:
            if sol.t_events[-1].size:
                bounded = False
                break
            t = float(sol.t_events[0][0])
            s = sol.y_events[0][0].copy()
            inside = not inside
        else:
            t = sol.t[-1]
    tt = np.concatenate(ts) if ts else np.empty(0)
    yy = np.concatenate(ys, axis=1) if ys else np.empty((4, 0))
    return ReferenceOrbit(tt, yy[0], yy[1], yy[2], yy[3], nfev, nsteps, bounded)
