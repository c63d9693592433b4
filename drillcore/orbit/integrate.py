"""Integration of eqs 4.40/4.41: exact free flight, DOP853 steps in contact, every switch located.

Free flight (r < 1) is propagated in closed form (:class:`~drillcore.orbit.model.RegionModel`), and the
instant the orbit reaches the wall is a root of |z(tau)|^2 - 1 of that closed form. In contact (r >= 1) an
embedded Runge-Kutta 8(5,3) pair (Hairer's DOP853, coefficients :mod:`drillcore.numerics.dop853`) integrates
the smooth contact law, and the exit is located as the root of |z|^2 - 1 of its 7th-order continuous
extension; so no step straddles r = 1, where the stiffness jumps by 1 + alpha (about 200). The contact loop
runs compiled (numba, a dependency: :mod:`drillcore.orbit.kernel`); the Python loop here is the fallback and
the reference the kernel is tested against (they agree to rounding).

Unbounded orbits: in sustained contact, in the deep-contact limit (r >> 1), the wall is a complex stiffness
b (1 + i mu) and friction feeds a backward whirl with growth rate about mu b / (2 sqrt(a + b)) - xi > 0, so
a drill that stops leaving the wall spirals outward without bound. :func:`simulate` stops when r exceeds
``r_limit``, marks the result ``bounded = False`` and warns (:class:`UnboundedOrbitWarning`).
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
from scipy.optimize import brentq

from ..numerics import dop853 as _dop
from ..params import require_int, require_positive
from . import engine
from .model import RegionModel, dense_poly
from .params import OrbitParams, OrbitState, UnboundedOrbitWarning
from .results import FreeFlight, OrbitResult, evaluate_orbit, unbounded_cause

__all__ = [
    "compiled_available",
    "simulate",
    "OrbitIntegrator",
    "MAX_DEFAULT_N_OUT",
    "default_n_out",
]

_NS = _dop.N_STAGES  # 12
_A = [[float(c) for c in row] for row in _dop.A]
_C = [float(c) for c in _dop.C]
_B = [float(c) for c in _dop.B]
_E3 = [float(c) for c in _dop.E3]
_E5 = [float(c) for c in _dop.E5]
_D = [[float(c) for c in row] for row in _dop.D]
_AROWS = [[(j, _A[s][j]) for j in range(s) if _A[s][j] != 0.0] for s in range(16)]
_BNZ = [(j, _B[j]) for j in range(_NS) if _B[j] != 0.0]
_E3NZ = [(j, _E3[j]) for j in range(_NS + 1) if _E3[j] != 0.0]
_E5NZ = [(j, _E5[j]) for j in range(_NS + 1) if _E5[j] != 0.0]
_DNZ = [[(j, row[j]) for j in range(16) if row[j] != 0.0] for row in _D]


def _stages(acc, t, z, v, h, Kz, Kv, start, stop):
    """Append the Runge-Kutta stages start..stop-1 (rows of _AROWS) to Kz, Kv: the step's own stages
    and, past _NS, those of the continuous extension."""
    for s in range(start, stop):
        dz = 0j
        dv = 0j
        for j, c in _AROWS[s]:
            dz += c * Kz[j]
            dv += c * Kv[j]
        zs = z + h * dz
        vs = v + h * dv
        Kz.append(vs)
        Kv.append(acc(t + _C[s] * h, zs, vs))


def _dop_step(m: RegionModel, t, z, v, az, h):
    """One DOP853 step of (z, v)' = (v, acc). Returns z_new, v_new, a_new, err_norm-pieces, stages."""
    acc = m.acc
    Kz = [v]
    Kv = [az]
    _stages(acc, t, z, v, h, Kz, Kv, 1, _NS)
    dz = 0j
    dv = 0j
    for j, c in _BNZ:
        dz += c * Kz[j]
        dv += c * Kv[j]
    zn = z + h * dz
    vn = v + h * dv
    an = acc(t + h, zn, vn)
    Kz.append(vn)
    Kv.append(an)
    return zn, vn, an, Kz, Kv


def _dop_error(Kz, Kv, h, z, v, zn, vn, rtol, atol):
    sz = atol + rtol * max(abs(z), abs(zn))
    sv = atol + rtol * max(abs(v), abs(vn))
    e5z = e5v = e3z = e3v = 0j
    for j, c in _E5NZ:
        e5z += c * Kz[j]
        e5v += c * Kv[j]
    for j, c in _E3NZ:
        e3z += c * Kz[j]
        e3v += c * Kv[j]
    n5 = (abs(e5z) / sz) ** 2 + (abs(e5v) / sv) ** 2
    n3 = (abs(e3z) / sz) ** 2 + (abs(e3v) / sv) ** 2
    if n5 == 0.0 and n3 == 0.0:
        return 0.0
    return abs(h) * n5 / math.sqrt((n5 + 0.01 * n3) * 2.0)


def _dense(m: RegionModel, t, h, z, v, zn, vn, Kz, Kv):
    """Coefficients (7 for z, 7 for v) of DOP853's continuous extension on [t, t + h]."""
    _stages(m.acc, t, z, v, h, Kz, Kv, _NS + 1, 16)
    Dz, Dv = zn - z, vn - v
    Fz = [Dz, h * Kz[0] - Dz, 2.0 * Dz - h * (Kz[_NS] + Kz[0])]
    Fv = [Dv, h * Kv[0] - Dv, 2.0 * Dv - h * (Kv[_NS] + Kv[0])]
    for row in _DNZ:
        sz = 0j
        sv = 0j
        for j, c in row:
            sz += c * Kz[j]
            sv += c * Kv[j]
        Fz.append(h * sz)
        Fv.append(h * sv)
    return Fz, Fv


_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
_XCHECK = (0.25, 0.5, 0.75, 1.0)  # where each contact step is checked for leaving the wall


def _contact_phase(m: RegionModel, t, z, v, t_end, tol, r_limit, h, steps, counts):
    """Integrate in contact from (t, z, v) until the exit r = 1, t_end or r > r_limit.

    Returns (t, z, v, status, h) with status 'exit', 'end' or 'unbounded'.
    """
    rtol = atol = tol
    az = m.acc(t, z, v)
    if h is None or h <= 0:
        h = 0.1 / math.sqrt(m.a + abs(m.B))  # a tenth of a radian of the contact oscillation
    hmax = 1.0
    h = min(h, hmax)
    first = True
    rejected = False
    while True:
        hh = min(h, t_end - t)
        if hh <= 1e-14 * max(1.0, t):
            return t_end, z, v, "end", h
        zn, vn, an, Kz, Kv = _dop_step(m, t, z, v, az, hh)
        err = _dop_error(Kz, Kv, hh, z, v, zn, vn, rtol, atol)
        if err > 1.0:
            counts[1] += 1
            h = hh * max(_MIN_FACTOR, _SAFETY * err ** (-1.0 / 8.0))
            rejected = True
            continue
        counts[0] += 1
        fac = _MAX_FACTOR if err == 0.0 else min(_MAX_FACTOR, _SAFETY * err ** (-1.0 / 8.0))
        if rejected:  # no growth right after a rejection (as Hairer's DOP853)
            fac = min(1.0, fac)
            rejected = False
        h_next = min(hh * fac, hmax)
        Fz, Fv = _dense(m, t, hh, z, v, zn, vn, Kz, Kv)
        rn = abs(zn)
        gq = [abs(z + dense_poly(Fz, x)) ** 2 - 1.0 for x in _XCHECK]
        if min(gq) < 0.0:
            i = next(i for i, g in enumerate(gq) if g < 0.0)
            if i == 0 and first and hh > 1e-9:
                # a contact shorter than a quarter of the step: resolve it with smaller steps
                counts[1] += 1
                h = hh / 8.0
                continue

            def gx(x, z=z, Fz=Fz):  # this step's start and stage polynomial, bound
                return abs(z + dense_poly(Fz, x)) ** 2 - 1.0

            lo = _XCHECK[i - 1] if i else 0.0
            if gx(lo) <= 0.0:  # the step starts on the wall (r = 1)
                lo = 1e-9
            if gx(lo) <= 0.0:  # grazing entry that turns back at once
                x_root = lo
            else:
                x_root = brentq(gx, lo, _XCHECK[i], xtol=1e-15, rtol=1e-15)
            te = t + x_root * hh
            ze = z + dense_poly(Fz, x_root)
            ve = v + dense_poly(Fv, x_root)
            steps.append((t, hh, z, v, Fz, Fv, te))
            return te, ze, ve, "exit", h_next
        steps.append((t, hh, z, v, Fz, Fv, t + hh))
        first = False
        t, z, v, az = t + hh, zn, vn, an
        h = h_next
        if rn > r_limit:
            return t, z, v, "unbounded", h


def compiled_available() -> bool:
    """True when numba can be imported (it is a dependency), so :func:`simulate` runs the whole orbit compiled
    (:mod:`~drillcore.orbit.engine`); False only in a broken install, where the Python loop is the fallback."""
    return engine.available()


def simulate(
    params: OrbitParams,
    tau_end: float,
    n_out: int | None = None,
    *,
    tol: float = 1e-11,
    r_limit: float = 50.0,
    warn: bool = True,
    compiled: bool | None = None,
    initial: OrbitState | None = None,
) -> OrbitResult:
    """Orbit of the drill tip from rest at the hole centre (or from ``initial``) to ``tau_end`` (eqs 4.40/4.41).

    Parameters
    ----------
    params : OrbitParams
    tau_end : non-dimensional end time (tau = omega_n t), > 0 (and > ``initial.tau``).
    n_out : number of evenly spaced output points over [tau0, tau_end] (tau0 = 0, or ``initial.tau``); by
        default enough to resolve the contact oscillation and the revolution (see ``default_n_out``).
    tol : local error tolerance (relative and absolute) of the contact Runge-Kutta steps;
        free flight is exact.
    r_limit : the orbit is declared unbounded (and integration stops) when r > r_limit.
    warn : issue :class:`UnboundedOrbitWarning` for an unbounded orbit.
    compiled : run the whole orbit compiled (:mod:`~drillcore.orbit.engine`, numba, a dependency; default: whenever
        numba imports). ``False`` runs the Python loop, the fallback and the reference the compiled loop is
        tested against; ``True`` without an importable numba raises ``ValueError``. Same algorithm, same
        results to rounding.
    initial : :class:`OrbitState` to start from (tau0, z0, z0', in contact or not); default at rest at the
        centre at tau = 0, as every case of section 4.6.
    """
    if not isinstance(params, OrbitParams):
        raise ValueError(f"params must be an OrbitParams, got {type(params).__name__}")
    if initial is not None and not isinstance(initial, OrbitState):
        raise ValueError(f"initial must be an OrbitState or None, got {type(initial).__name__}")
    tau0 = 0.0 if initial is None else initial.tau
    tau_end = require_positive("tau_end", tau_end)
    if not tau_end > tau0:
        raise ValueError(f"tau_end must be > initial.tau = {tau0:zg}, got {tau_end!r}")
    tol = require_positive("tol", tol)
    if not 1e-14 <= tol <= 1e-3:
        raise ValueError(f"tol must satisfy 1e-14 <= tol <= 1e-3 (below 1e-14 the steps are rounding), got {tol!r}")
    r_limit = require_positive("r_limit", r_limit)
    if r_limit <= 1.0:
        raise ValueError(f"r_limit must be > 1 (clearances), got {r_limit!r}")
    if n_out is None:
        n_out = default_n_out(params, tau_end - tau0)
    n_out = require_int("n_out", n_out, minimum=2)

    if compiled is None:
        compiled = compiled_available()
    elif compiled and not compiled_available():
        raise ValueError("compiled must be False or None: numba (a dependency of drillcore) cannot be imported")
    res = OrbitIntegrator(params, tol, r_limit, compiled, initial=initial).advance(tau_end)
    bounded, tau_stop = res.bounded, res.tau_stop
    tau = np.linspace(tau0, tau_end, n_out)
    tau = tau[tau <= tau_stop]
    zz, vv = evaluate_orbit(res, tau)
    res = dataclasses.replace(res, tau_end=tau_end, tau=tau, x=zz.real, y=zz.imag, vx=vv.real, vy=vv.imag)
    if not bounded and warn:
        warnings.warn(
            f"unbounded orbit ({params.label()}): r exceeded {r_limit:zg} clearances at "
            f"tau = {tau_stop:z.2f}; {unbounded_cause(res)}, integration stopped",
            UnboundedOrbitWarning,
            stacklevel=2,
        )
    return res


MAX_DEFAULT_N_OUT = 10_000_000  # 5 arrays of float64: 400 MB


def default_n_out(params: OrbitParams, tau_end: float) -> int:
    """Output points resolving the contact oscillation (>= 16 per period) and 720 per revolution over a span
    ``tau_end`` (from tau = 0)."""
    wc = math.sqrt(params.a + params.b)
    dt = min(2.0 * math.pi / wc / 16.0, params.tau_per_rev / 720.0)
    n = math.ceil(require_positive("tau_end", tau_end) / dt) + 1
    if n > MAX_DEFAULT_N_OUT:
        raise ValueError(
            f"tau_end = {tau_end:zg} at {params.rpm:zg} rpm needs {n:z.3g} output points by default, "
            f"more than {MAX_DEFAULT_N_OUT:z.0e}: pass n_out (e.g. n_out=2 and use result.evaluate) "
            "or a shorter tau_end"
        )
    return int(n)


def _pack_steps(steps):
    if not steps:
        return ()
    t0 = np.array([s[0] for s in steps])
    h = np.array([s[1] for s in steps])
    z0 = np.array([s[2] for s in steps])
    v0 = np.array([s[3] for s in steps])
    Fz = np.array([s[4] for s in steps])
    Fv = np.array([s[5] for s in steps])
    t1 = np.array([s[6] for s in steps])
    return (t0, h, z0, v0, Fz, Fv, t1)


class OrbitIntegrator:
    """The orbit integrator of :func:`simulate` that can be continued: :meth:`advance` to a later tau returns the
    orbit so far. Exact free flight, DOP853 steps in contact, switches located: the whole loop compiled
    (:func:`drillcore.orbit.engine.advance`, one call per advance), or with ``compiled=False`` the Python loop,
    the reference. It starts from ``initial`` (an :class:`OrbitState`; default at rest at the centre, tau = 0).
    One advance is simulate's orbit exactly; continuing only restarts the contact step-size control. Used by
    :mod:`drillcore.regimes` to extend an orbit that has not settled instead of recomputing it.

    ``t``, ``z``, ``v``, ``in_contact``, ``bounded``: the state reached; :attr:`state` as an :class:`OrbitState`.
    """

    def __init__(
        self, params: OrbitParams, tol: float, r_limit: float, compiled: bool = True, initial: OrbitState | None = None
    ):
        if compiled and not compiled_available():
            raise RuntimeError("numba (a dependency of drillcore) cannot be imported: reinstall drillcore")
        if initial is not None and not isinstance(initial, OrbitState):
            raise ValueError(f"initial must be an OrbitState or None, got {type(initial).__name__}")
        st = OrbitState() if initial is None else initial
        self.p, self.tol, self.r_limit, self.compiled = params, tol, r_limit, bool(compiled)
        self.m = RegionModel(params)
        self.tau_start = st.tau
        self.t, self.z, self.v, self.in_contact, self.bounded = st.tau, st.z, st.v, st.in_contact, True
        if self.compiled:
            self.model = engine.model_array(self.m)
            self.S = engine.state_array(st.tau, st.z, st.v, st.in_contact)
            self.record, self.event_buffer = engine.new_record(4096, 1024)
            self.roots = engine.root_functions()
        else:
            self.free, self.steps, self.events, self.counts = [], [], [], [0, 0]

    @property
    def state(self) -> OrbitState:
        """The state reached (tau, z, z', in contact)."""
        return OrbitState(self.t, self.z, self.v, self.in_contact)

    def advance(self, tau_end: float) -> OrbitResult:
        """Integrate on to ``tau_end`` (or until the orbit leaves the hole); the result has no output grid."""
        if self.compiled:
            self.record, self.event_buffer, status = engine.advance(
                self.model, self.S, self.record, self.event_buffer, tau_end, self.tol, self.r_limit, self.roots
            )
            S = self.S
            self.t, self.z, self.v = float(S[0]), complex(S[1], S[2]), complex(S[3], S[4])
            self.in_contact, self.bounded = bool(S[5]), bool(S[6])
            if status:
                kind, text = engine.ERRORS[status]
                raise kind(text.format(t=self.t, label=self.p.label()))
            return self.result()
        m, t, z, v = self.m, self.t, self.z, self.v
        while t < tau_end and self.bounded:
            if len(self.events) > engine.MAX_EVENTS:
                raise RuntimeError(f"more than 2e6 contact events before tau = {t:z.6g} ({self.p.label()})")
            if self.in_contact:
                t, z, v, status, _ = _contact_phase(
                    m, t, z, v, tau_end, self.tol, self.r_limit, None, self.steps, self.counts
                )
                if status == "unbounded":
                    self.bounded = False
                elif status == "exit":
                    z = z / abs(z)
                    self.events.append(t)
                    self.in_contact = False
                continue
            c1, c2 = m.free_coeffs(t, z, v)
            te = m.find_contact(t, tau_end, c1, c2)
            t_next = tau_end if te is None else te
            self.free.append(FreeFlight(t, t_next, c1, c2))
            z, v = m.free_scalar(t_next, t, c1, c2)
            t = t_next
            if te is not None:
                z = z / abs(z)  # exactly on the wall
                self.events.append(te)
                self.in_contact = True
        self.t, self.z, self.v = t, z, v
        return self.result()

    def result(self) -> OrbitResult:
        e = np.empty(0)
        if self.compiled:
            n, ne = int(self.S[7]), int(self.S[8])
            kind, t0, t1, h, a, b, Fz, Fv = (x[:n] for x in self.record)
            f = kind == 0
            free = tuple(FreeFlight(*row) for row in zip(t0[f].tolist(), t1[f].tolist(), a[f].tolist(), b[f].tolist()))
            s = ~f
            steps = (t0[s], h[s], a[s], b[s], Fz[s], Fv[s], t1[s]) if s.any() else ()
            events, counts = self.event_buffer[:ne].copy(), (int(self.S[9]), int(self.S[10]))
            # the record's first n pieces are never written again (advancing appends): views, no copy
            pieces = (self.model, tuple(x[:n] for x in self.record), n)
        else:
            free, steps, events, counts = tuple(self.free), _pack_steps(self.steps), np.array(self.events), self.counts
            pieces = None
        return OrbitResult(
            params=self.p,
            tau=e,
            x=e,
            y=e,
            vx=e,
            vy=e,
            bounded=self.bounded,
            tau_end=self.t,
            tau_stop=self.t,
            events=events,
            n_steps=counts[0],
            n_rejected=counts[1],
            tol=self.tol,
            free_flights=free,
            contact_steps=steps,
            tau_start=self.tau_start,
            r_limit=self.r_limit,
            pieces=pieces,
        )
