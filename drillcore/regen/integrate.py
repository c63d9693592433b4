"""Time simulation of the regenerative drill: :func:`simulate` (the compiled DOP853 integrator of
:mod:`~drillcore.regen.kernel`) and :func:`simulate_reference` (``scipy.integrate.solve_ivp`` by the method of steps,
the independent route the compiled one is tested against).

Both integrate eqs 4.40/4.41 with the lips' regenerative force (:mod:`drillcore.regen`) from a start state, the
drill centre half a revolution earlier given as a constant ``history`` (the surface the previous lip left: by
default the start position, i.e. a hole concentric with the start), with the wall contact of the thesis switched
on at r = 1 (``wall``) or off (the linear equation, for comparison with the stability analysis).
"""

from __future__ import annotations

import bisect
import cmath

import numpy as np
from scipy.integrate import solve_ivp

from ..params import require_complex, require_finite, require_positive
from . import kernel
from .params import RegenParams
from .results import RegenResult

__all__ = ["parameter_array", "simulate", "simulate_reference", "DEFAULT_TOL", "R_LIMIT"]

DEFAULT_TOL = 1e-10  #: the local error tolerance of the DOP853 steps (relative and absolute, in clearances)
R_LIMIT = 50.0  #: the run stops as unbounded when |z| passes this many clearances (as drillcore.orbit.simulate)


def parameter_array(p: RegenParams, wall: bool, tau_start: float, history: complex) -> np.ndarray:
    """The kernel's parameter array (:data:`drillcore.regen.kernel.N_PAR` entries) of ``p``."""
    o = p.orbit
    par = np.zeros(kernel.N_PAR, np.complex128)
    par[:4] = o.xi, o.a, o.rho, o.lam
    par[4] = o.f0 * cmath.exp(1j * o.phi)
    par[5] = o.b * complex(1.0, o.mu)
    par[6], par[7] = p.cutting, p.rubbing
    par[8] = o.phi + p.lip_angle
    par[9] = p.tau_d
    par[10] = 1.0 if wall else 0.0
    par[11] = tau_start
    par[12] = history
    par[13] = min(1.0, 0.5 * p.tau_d)
    return par


def _start(z0, v0, history, tau_start, r_limit, tol):
    z0, v0 = require_complex("z0", z0), require_complex("v0", v0)
    history = z0 if history is None else require_complex("history", history)
    tau_start = require_finite("tau_start", tau_start)
    if tau_start < 0.0:
        raise ValueError(f"tau_start must be >= 0, got {tau_start!r}")
    return z0, v0, history, tau_start, require_positive("r_limit", r_limit), require_positive("tol", tol)


def simulate(
    p: RegenParams,
    tau_end: float,
    *,
    z0=0j,
    v0=0j,
    history=None,
    wall: bool = True,
    tol: float = DEFAULT_TOL,
    r_limit: float = R_LIMIT,
    n_out: int = 4001,
    tau_start: float = 0.0,
) -> RegenResult:
    """Integrate the regenerative drill from (``z0``, ``v0``) at ``tau_start`` to ``tau_end`` (tau = omega_n t).

    Parameters
    ----------
    p : RegenParams
    tau_end : float
        The end of the run (> tau_start).
    z0, v0 : complex
        The start position [clearances] and velocity (default: at rest at the centre, the thesis's start).
    history : complex or None
        The drill centre before the start (the surface the previous lip left), constant; None: ``z0``.
    wall : bool
        The thesis's wall contact at r = 1 (eqs 4.10-4.17); False: the linear equation of
        :func:`~drillcore.regen.stability` (plus the imbalance).
    tol : float
        The steps' local error tolerance.
    r_limit : float
        Stop (``bounded`` False) when |z| passes it.
    n_out : int
        Samples of the result's ``tau``, ``x``, ``y`` (the result evaluates itself anywhere).
    """
    z0, v0, history, tau_start, r_limit, tol = _start(z0, v0, history, tau_start, r_limit, tol)
    tau_end = require_finite("tau_end", tau_end)
    if not tau_end > tau_start:
        raise ValueError(f"tau_end must be > tau_start = {tau_start!r}, got {tau_end!r}")
    par = parameter_array(p, bool(wall), tau_start, history)
    in_contact = bool(wall) and abs(z0) > 1.0
    state = np.array([tau_start, z0, v0, 1.0 if in_contact else 0.0, min(0.01, par[13].real), 1.0], np.complex128)
    cap, cap_ev = 4096, 64
    rec = [np.zeros(cap), np.zeros(cap), np.zeros(cap), np.zeros(cap, complex), np.zeros(cap, complex)]
    Fz, Fv = np.zeros((cap, 7), complex), np.zeros((cap, 7), complex)
    events = np.zeros(cap_ev)
    n_rec = n_ev = n_acc = n_rej = 0
    while True:
        status, n_rec, n_ev, a, r = kernel.run(
            par, state, *rec, Fz, Fv, n_rec, events, n_ev, tau_end, tol, r_limit,
            kernel.A, kernel.C, kernel.B, kernel.E3, kernel.E5, kernel.D,
        )  # fmt: skip
        n_acc, n_rej = n_acc + a, n_rej + r
        if status == 2:  # the record is full: double it, keep going
            rec = [np.concatenate([x, np.zeros_like(x)]) for x in rec]
            Fz, Fv = np.concatenate([Fz, np.zeros_like(Fz)]), np.concatenate([Fv, np.zeros_like(Fv)])
        elif status == 3:
            events = np.concatenate([events, np.zeros_like(events)])
        else:
            break
    t0, t1, h, zs, vs = (x[:n_rec] for x in rec)
    record = (
        np.ones(n_rec, np.int8), np.ascontiguousarray(t0), np.ascontiguousarray(t1), np.ascontiguousarray(h),
        np.ascontiguousarray(zs), np.ascontiguousarray(vs), np.ascontiguousarray(Fz[:n_rec]),
        np.ascontiguousarray(Fv[:n_rec]),
    )  # fmt: skip
    tau_stop = float(state[0].real) if status == 1 else tau_end
    res = RegenResult(
        p, np.empty(0), np.empty(0), np.empty(0), status != 1, tau_end, tau_stop, events[:n_ev].copy(), bool(wall),
        n_acc, n_rej, tol, record, n_rec, tau_start,
    )  # fmt: skip
    t = np.linspace(tau_start, tau_stop, max(2, int(n_out)))
    z, _ = res.evaluate(t)
    object.__setattr__(res, "tau", t)
    object.__setattr__(res, "x", z.real.copy())
    object.__setattr__(res, "y", z.imag.copy())
    return res


class _Past:
    """The solution so far, piece by piece (each a solve_ivp dense output on [a, b]), and the constant history."""

    def __init__(self, tau_start: float, history: complex):
        self.tau_start, self.history = tau_start, history
        self.starts, self.pieces = [], []

    def add(self, a: float, sol) -> None:
        self.starts.append(a)
        self.pieces.append(sol)

    def __call__(self, s: float) -> complex:
        if s <= self.tau_start or not self.pieces:
            return self.history
        i = max(bisect.bisect_right(self.starts, s) - 1, 0)
        y = self.pieces[i](s)
        return complex(y[0], y[1])


def simulate_reference(
    p: RegenParams,
    tau_end: float,
    *,
    z0=0j,
    v0=0j,
    history=None,
    wall: bool = True,
    tol: float = 1e-11,
    r_limit: float = R_LIMIT,
) -> tuple[np.ndarray, np.ndarray]:
    """The same run by ``solve_ivp`` (DOP853 at rtol = atol = ``tol``): the method of steps on intervals of at most
    tau_d / 2 (the delayed term known from the pieces already integrated), the wall switches as solve_ivp events of
    |z|^2 - 1 (restarted in the other region), the breakpoints t_start + k tau_d (k = 1, 2, 3) as interval ends.
    Returns (tau, z): the ends of every solve_ivp step. Slow (a Python right-hand side): for short runs and checks.
    """
    z0, v0, history, tau_start, r_limit, tol = _start(z0, v0, history, tau_start=0.0, r_limit=r_limit, tol=tol)
    par = parameter_array(p, bool(wall), 0.0, history)
    past = _Past(0.0, history)
    tau_d = p.tau_d
    contact = bool(wall) and abs(z0) > 1.0
    t, y = 0.0, np.array([z0.real, z0.imag, v0.real, v0.imag])
    breaks = [k * tau_d for k in (1, 2, 3)]
    ts, zs = [t], [z0]
    while t < tau_end:
        b = min(t + 0.5 * tau_d, tau_end, *[x for x in breaks if x > t + 1e-12])

        def rhs(s, u, on=contact):
            a = kernel.acc(s, complex(u[0], u[1]), complex(u[2], u[3]), past(s - tau_d), on, par)
            return [u[2], u[3], a.real, a.imag]

        def wall_event(s, u):
            return u[0] * u[0] + u[1] * u[1] - 1.0

        wall_event.terminal = True
        wall_event.direction = -1.0 if contact else 1.0
        events = [wall_event] if wall else None
        sol = solve_ivp(rhs, (t, b), y, "DOP853", rtol=tol, atol=tol, dense_output=True, events=events)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed on [{t:.6g}, {b:.6g}]: {sol.message}")
        past.add(t, sol.sol)
        ts.extend(sol.t[1:])
        zs.extend(sol.y[0, 1:] + 1j * sol.y[1, 1:])
        t, y = float(sol.t[-1]), sol.y[:, -1]
        if sol.status == 1:  # a wall crossing: the other region from here
            contact = not contact
        if abs(complex(y[0], y[1])) > r_limit:
            break
    return np.array(ts), np.array(zs)
