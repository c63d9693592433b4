"""The whole orbit compiled (numba): exact free flight, its wall-crossing root, the contact phases and the exits.

The loop of :meth:`drillcore.orbit.OrbitIntegrator.advance` in one compiled call (:func:`advance`): free flight
in closed form (:func:`free_state`, the particular solution of the three rotating harmonics of eqs 4.18/4.19 plus
the two exponentials of z'' + 2 xi z' + a z = f), the instant it reaches the wall r = 1 (eq 4.9) as a bracketed
root of |z|^2 - 1 of that closed form (:func:`find_contact`), the contact phases by the DOP853 kernel of
:mod:`~drillcore.orbit.kernel` (unchanged), and the exits on its continuous extension. The steps follow the Python
loop of :mod:`~drillcore.orbit.integrate` operation for operation: the same scan grid, the same brackets, the root
by scipy's own compiled Brent routine (``scipy.optimize.cython_optimize``, the code behind ``brentq``, called with
compiled callbacks), the contact kernel in calls of at most :data:`CONTACT_CALL` steps. So the compiled orbit is
the Python reference's to rounding, bitwise wherever the two evaluate the closed form alike (tests/test_engine.py).

**Free flights certified without a scan** (issue 21, item 2). In free flight |z(tau)| <= P_max + (|c1| + |c2|)
e^{-xi (tau - t0)}, P_max a rigorous bound of the steady orbit's radius |sum_k P_k e^{i w_k tau}|
(:func:`particular_bound`): once that is below 1 the orbit cannot reach the wall before the span's end, and the
scan stops (no root can exist; its result is the scan's). A free orbit is then its closed form, exactly.

An orbit is recorded as pieces in time order (:func:`new_record`): free flights (kind 0: t0, t1, c1, c2) and
contact steps (kind 1: t0, h, z0, v0, the 7 + 7 coefficients of the continuous extension, t1), which
:mod:`~drillcore.orbit.sampling` evaluates.

numba's cache tracks each source file on its own: after editing :mod:`~drillcore.orbit.kernel` or
:mod:`~drillcore.orbit.sampling`, delete the ``*.nbi``/``*.nbc`` files in ``drillcore/orbit/__pycache__`` (and
``drillcore/regimes/__pycache__``) so the caches of the modules calling them are rebuilt too.
"""

from __future__ import annotations

import cmath
import ctypes
import math

import numpy as np

from . import kernel, sampling
from .model import G_GRAZE, RegionModel

try:  # pragma: no cover - the except branch runs only where numba cannot be imported
    import numba
    from numba import carray, types
    from numba.extending import get_cython_function_address
except ImportError:  # pragma: no cover
    numba = None

__all__ = [
    "CONTACT_CALL",
    "MAX_EVENTS",
    "N_MODEL",
    "N_STATE",
    "ERRORS",
    "available",
    "model_array",
    "particular_bound",
    "free_state",
    "free_horizon",
    "find_contact",
    "new_record",
    "advance",
    "root_functions",
    "state_array",
]

#: contact steps per call of the contact kernel (the Python wrapper's buffer, whose boundaries the kernel sees)
CONTACT_CALL = 1024
#: an orbit with more switches than this raises (as the Python loop)
MAX_EVENTS = 2_000_000
#: the model array: xi, a, rho, lam, c0, B (the contact kernel's parameters), P_k (3), w_k (3), s1, s2, dt_scan,
#: h0 (the first contact step), P_max (:func:`particular_bound`)
N_MODEL = 17
#: the state array: t, z (re, im), v (re, im), in_contact, bounded, pieces, events, accepted, rejected steps, h
N_STATE = 12
#: advance's status codes other than 0 (done): the exception the Python loop raises there and its message
ERRORS = {
    1: (RuntimeError, "more than 2e6 contact events before tau = {t:z.6g} ({label})"),
    2: (ValueError, "f(a) and f(b) must have different signs (the wall-crossing bracket at tau = {t:z.6g}, {label})"),
    3: (RuntimeError, "the wall-crossing root did not converge in 100 iterations (tau = {t:z.6g}, {label})"),
}
N_DATA = 20  # the root callbacks' data block: t0, c1, c2, P_k, w_k, s1, s2 (float64)


def available() -> bool:
    return numba is not None


def particular_bound(m: RegionModel) -> float:
    """A rigorous upper bound of max |P(tau)| over all tau, P = sum_k P_k e^{i w_k tau} the free steady orbit.

    |P|^2 = A0 + 2 Re(A3 e^{iu}) + 2 Re(A6 e^{2iu}), u = 3 rho tau (the components rho, 4 rho, -2 rho differ by
    3 rho and 6 rho), with A0 = sum |P_k|^2, A3 = P_2 conj P_1 + P_1 conj P_3, A6 = P_2 conj P_3. Its maximum is at
    most the largest of 256 samples over one period plus the Lipschitz constant 2|A3| + 4|A6| times half the
    sample spacing; never above sum |P_k| (the triangle inequality), a relative 1e-12 added for rounding."""
    return _particular_bound(complex(m.Pk[0]), complex(m.Pk[1]), complex(m.Pk[2]))


def _particular_bound(P1, P2, P3):
    A0 = abs(P1) ** 2 + abs(P2) ** 2 + abs(P3) ** 2
    A3 = P2 * P1.conjugate() + P1 * P3.conjugate()
    A6 = P2 * P3.conjugate()
    top = 0.0
    for j in range(256):
        u = 2.0 * math.pi * j / 256
        f = A0 + 2.0 * (A3 * cmath.exp(1j * u)).real + 2.0 * (A6 * cmath.exp(2j * u)).real
        top = max(top, f)
    bound = math.sqrt(max(0.0, top + (2.0 * abs(A3) + 4.0 * abs(A6)) * math.pi / 256))
    return min(bound, abs(P1) + abs(P2) + abs(P3)) * (1.0 + 1e-12)


def model_array(m: RegionModel) -> np.ndarray:
    """The :data:`N_MODEL` numbers of one parameter set the compiled loop reads (complex128)."""
    out = np.zeros(N_MODEL, np.complex128)
    out[:6] = [m.xi, m.a, m.rho, m.lam, m.c0, m.B]
    out[6:9] = m.Pk
    out[9:12] = m.wk
    out[12], out[13], out[14] = m.s1, m.s2, m.dt_scan
    out[15] = 0.1 / math.sqrt(m.a + abs(m.B))  # a tenth of a radian of the contact oscillation
    out[16] = particular_bound(m)
    return out


def state_array(t: float, z: complex, v: complex, in_contact: bool, bounded: bool = True) -> np.ndarray:
    """The :data:`N_STATE` state numbers of :func:`advance` at (t, z, v), no piece recorded yet."""
    return np.array([t, z.real, z.imag, v.real, v.imag, float(in_contact), float(bounded), 0, 0, 0, 0, 0.0])


def _free_state(m, t, t0, c1, c2):
    """(z, z') of the free flight through (c1, c2) from t0 at t: the Python loop's arithmetic, term by term."""
    z = 0j
    v = 0j
    for k in range(3):
        w = m[9 + k].real
        e = m[6 + k] * cmath.exp(1j * w * t)
        z += e
        v += 1j * w * e
    s1 = m[12]
    s2 = m[13]
    e1 = c1 * cmath.exp(s1 * (t - t0))
    e2 = c2 * cmath.exp(s2 * (t - t0))
    return z + e1 + e2, v + s1 * e1 + s2 * e2


def _free_coeffs(m, t0, z0, v0):
    """(c1, c2) of the free flight leaving (z0, v0) at t0."""
    p, dp = _free_state(m, t0, t0, 0j, 0j)
    w0 = z0 - p
    dw0 = v0 - dp
    c1 = (dw0 - m[13] * w0) / (m[12] - m[13])
    return c1, w0 - c1


def _data_state(d, t):
    """:func:`_free_state` from the callbacks' data block d (t0, c1, c2, P_k, w_k, s1, s2)."""
    z = 0j
    v = 0j
    for k in range(3):
        w = d[11 + k]
        e = complex(d[5 + 2 * k], d[6 + 2 * k]) * cmath.exp(1j * w * t)
        z += e
        v += 1j * w * e
    s1 = complex(d[14], d[15])
    s2 = complex(d[16], d[17])
    e1 = complex(d[1], d[2]) * cmath.exp(s1 * (t - d[0]))
    e2 = complex(d[3], d[4]) * cmath.exp(s2 * (t - d[0]))
    return z + e1 + e2, v + s1 * e1 + s2 * e2


def _g_callback(t, data):
    """|z|^2 - 1 of the free flight (the wall crossing's function)."""
    z, _ = _data_state(carray(data, N_DATA, dtype=np.float64), t)
    return z.real * z.real + z.imag * z.imag - 1.0


def _dg_callback(t, data):
    """d|z|^2/dtau / 1 (the peaks' function): 2 Re(conj(z) z')."""
    z, v = _data_state(carray(data, N_DATA, dtype=np.float64), t)
    return 2.0 * (z.real * v.real + z.imag * v.imag)


_ROOTS: dict = {}


def root_functions():
    """(scipy's compiled brentq, the address of the |z|^2 - 1 callback, that of its derivative), made once.

    brentq is ``scipy.optimize.cython_optimize``'s (the C routine behind ``scipy.optimize.brentq``), called with
    compiled callbacks ``double f(double, void*)`` reading the free flight from a data block."""
    if not _ROOTS:
        addr = get_cython_function_address("scipy.optimize.cython_optimize._zeros", "brentq")
        proto = ctypes.CFUNCTYPE(
            ctypes.c_double,
            ctypes.c_void_p,
            ctypes.c_double,
            ctypes.c_double,
            ctypes.c_void_p,
            ctypes.c_double,
            ctypes.c_double,
            ctypes.c_int,
            ctypes.c_void_p,
        )
        sig = types.float64(types.float64, types.voidptr)
        g = numba.cfunc(sig, cache=True)(_g_callback)
        dg = numba.cfunc(sig, cache=True)(_dg_callback)
        _ROOTS["f"] = (proto(addr), g, dg)
    brentq, g, dg = _ROOTS["f"]
    return brentq, g.address, dg.address


def _brentq(roots, cb, lo, hi, data, info):
    """Root of the callback ``cb`` on [lo, hi] (xtol = rtol = 1e-15, 100 iterations, as the Python loop).
    Returns (root, error): error 0 converged, -1 no sign change, -2 not converged."""
    r = roots[0](cb, lo, hi, data.ctypes, 1e-15, 1e-15, 100, info.ctypes)
    return r, info[2]


def _set_data(data, m, t0, c1, c2):
    data[0] = t0
    data[1] = c1.real
    data[2] = c1.imag
    data[3] = c2.real
    data[4] = c2.imag
    for k in range(3):
        data[5 + 2 * k] = m[6 + k].real
        data[6 + 2 * k] = m[6 + k].imag
        data[11 + k] = m[9 + k].real
    data[14] = m[12].real
    data[15] = m[12].imag
    data[16] = m[13].real
    data[17] = m[13].imag


def _gval(m, t, t0, c1, c2):
    z, _ = _free_state(m, t, t0, c1, c2)
    return z.real * z.real + z.imag * z.imag - 1.0


def _dgval(m, t, t0, c1, c2):
    z, v = _free_state(m, t, t0, c1, c2)
    return 2.0 * (z.real * v.real + z.imag * v.imag)


def _free_horizon(m, t0, c1, c2, level):
    """The tau after which the free flight (c1, c2) from t0 stays below |z| = level: in free flight
    |z| <= P_max + (|c1| + |c2|) e^{-xi (tau - t0)} (:func:`particular_bound`), below ``level`` from
    t0 + ln((|c1| + |c2|) / (level - P_max)) / xi on (xi > 0, as OrbitParams requires); t0 when it is below from
    the start, inf when P_max is not below ``level``."""
    gap = level - m[16].real
    amp = abs(c1) + abs(c2)
    if gap <= 0.0:
        return math.inf
    return t0 if amp < gap else t0 + math.log(amp / gap) / m[0].real


def _find_contact(m, t0, t_end, c1, c2, roots, ts, gs, dgs, data, info):
    """First tau in (t0, t_end] where the free flight (c1, c2) from t0 reaches r = 1: (found, tau, error).

    :meth:`drillcore.orbit.RegionModel.find_contact` step for step (scan chunks of 32, 128, ... 8192 samples
    dt_scan apart, crossings and maxima of r bracketed, the start on the wall handled alike), and stopped as
    soon as the bound P_max + (|c1| + |c2|) e^{-xi (tau - t0)} of |z| is below 1 (:func:`free_horizon`: no
    crossing can follow)."""
    _set_data(data, m, t0, c1, c2)
    dt = m[14].real
    clear = _free_horizon(m, t0, c1, c2, 1.0)
    start = t0
    n = 32
    while start < t_end:
        if start >= clear:
            return False, 0.0, 0
        k = 0
        for i in range(n + 1):
            t = start + dt * i
            if t >= t_end and start + dt * n >= t_end:
                break
            ts[k] = t
            k += 1
        if start + dt * n >= t_end:
            ts[k] = t_end
            k += 1
        for i in range(k):
            z, v = sampling.free_eval(m, ts[i], t0, c1, c2)
            gs[i] = abs(z) ** 2 - 1.0
            dgs[i] = 2.0 * (z.real * v.real + z.imag * v.imag)
        if start == t0:
            gs[0] = min(gs[0], -1e-300)  # leaving the wall: the start is not a new contact
        for i in range(k - 1):
            cross = gs[i + 1] > G_GRAZE and gs[i] < 0.0
            peak = dgs[i] > 0.0 and dgs[i + 1] <= 0.0  # a local maximum of r inside
            if not (cross or peak):
                continue
            lo = ts[i]
            hi = ts[i + 1]
            if not cross:
                if _dgval(m, lo, t0, c1, c2) <= 0.0 or _dgval(m, hi, t0, c1, c2) > 0.0:
                    continue
                hi, err = _brentq(roots, roots[2], lo, hi, data, info)
                if err != 0:
                    return False, hi, err
                if _gval(m, hi, t0, c1, c2) <= G_GRAZE:  # misses the wall, or grazes it by < 1e-13 clearance
                    continue
            if lo == t0:
                # the orbit starts on the wall moving inward: bracket the return from the bottom of the dip
                if _dgval(m, lo, t0, c1, c2) < 0.0 and _dgval(m, hi, t0, c1, c2) > 0.0:
                    lo, err = _brentq(roots, roots[2], lo, hi, data, info)
                    if err != 0:
                        return False, lo, err
                else:
                    step = (hi - lo) / 256
                    best = lo
                    rbest = np.inf
                    for j in range(1, 257):
                        s = j * 1.0 * step + lo if j < 256 else hi
                        z, _ = sampling.free_eval(m, s, t0, c1, c2)
                        if abs(z) < rbest:
                            rbest = abs(z)
                            best = s
                    lo = best
                if _gval(m, lo, t0, c1, c2) >= 0.0:
                    return True, lo, 0
            r, err = _brentq(roots, roots[1], lo, hi, data, info)
            return err == 0, r, err
        start = ts[k - 1]
        n = min(4 * n, 8192)
    return False, 0.0, 0


# --- the record of an orbit ------------------------------------------------------------------------------
def _new_record(cap_pieces, cap_events):
    """Empty record arrays: kind (0 free flight, 1 contact step), t0, t1, h, a (c1 or z0), b (c2 or v0),
    Fz, Fv (the steps' continuous extension), and the events."""
    return (
        (
            np.zeros(cap_pieces, np.int8),
            np.empty(cap_pieces),
            np.empty(cap_pieces),
            np.empty(cap_pieces),
            np.empty(cap_pieces, np.complex128),
            np.empty(cap_pieces, np.complex128),
            np.empty((cap_pieces, 7), np.complex128),
            np.empty((cap_pieces, 7), np.complex128),
        ),
        np.empty(cap_events),
    )


def _grow(rec, need):
    cap = rec[0].size
    if need <= cap:
        return rec
    new = max(2 * cap, need)
    kind = np.zeros(new, np.int8)
    t0 = np.empty(new)
    t1 = np.empty(new)
    h = np.empty(new)
    a = np.empty(new, np.complex128)
    b = np.empty(new, np.complex128)
    Fz = np.empty((new, 7), np.complex128)
    Fv = np.empty((new, 7), np.complex128)
    kind[:cap] = rec[0]
    t0[:cap] = rec[1]
    t1[:cap] = rec[2]
    h[:cap] = rec[3]
    a[:cap] = rec[4]
    b[:cap] = rec[5]
    Fz[:cap] = rec[6]
    Fv[:cap] = rec[7]
    return (kind, t0, t1, h, a, b, Fz, Fv)


def _grow_events(ev, need):
    if need <= ev.size:
        return ev
    new = np.empty(max(2 * ev.size, need))
    new[: ev.size] = ev
    return new


def _advance(m, S, rec, ev, t_end, tol, r_limit, roots):
    """Integrate the orbit in state S on to t_end (or until r > r_limit): :meth:`OrbitIntegrator.advance`'s loop.

    S (:data:`N_STATE`) is updated in place; returns (rec, ev, status), the record arrays grown as needed."""
    t = S[0]
    z = complex(S[1], S[2])
    v = complex(S[3], S[4])
    in_contact = S[5] != 0.0
    bounded = S[6] != 0.0
    n = int(S[7])
    ne = int(S[8])
    h = S[11]
    par = m[:6]
    ts = np.empty(8194)
    gs = np.empty(8194)
    dgs = np.empty(8194)
    data = np.zeros(N_DATA)
    info = np.zeros(6, np.int32)
    status = 0
    while t < t_end and bounded:
        if ne > MAX_EVENTS:
            status = 1
            break
        if in_contact:
            if h <= 0.0:
                h = m[15].real
            st = 3
            while st == 3:
                rec = _grow(rec, n + CONTACT_CALL)
                e = n + CONTACT_CALL
                t, z, v, st, h, k, n_acc, n_rej = kernel.contact(
                    t,
                    z,
                    v,
                    t_end,
                    tol,
                    r_limit,
                    h,
                    par,
                    rec[1][n:e],
                    rec[3][n:e],
                    rec[4][n:e],
                    rec[5][n:e],
                    rec[6][n:e],
                    rec[7][n:e],
                    rec[2][n:e],
                    kernel.A,
                    kernel.C,
                    kernel.B,
                    kernel.E3,
                    kernel.E5,
                    kernel.D,
                )
                rec[0][n : n + k] = 1
                n += k
                S[9] += n_acc
                S[10] += n_rej
            h = 0.0  # the next contact phase starts its step-size control afresh
            if st == 2:
                bounded = False
            elif st == 1:
                z = z / abs(z)
                ev = _grow_events(ev, ne + 1)
                ev[ne] = t
                ne += 1
                in_contact = False
            continue
        c1, c2 = _free_coeffs(m, t, z, v)
        found, te, err = _find_contact(m, t, t_end, c1, c2, roots, ts, gs, dgs, data, info)
        if err != 0:
            status = 2 if err == -1 else 3
            break
        t_next = te if found else t_end
        rec = _grow(rec, n + 1)
        rec[0][n] = 0
        rec[1][n] = t
        rec[2][n] = t_next
        rec[3][n] = 0.0
        rec[4][n] = c1
        rec[5][n] = c2
        n += 1
        z, v = _free_state(m, t_next, t, c1, c2)
        t = t_next
        if found:
            z = z / abs(z)  # exactly on the wall
            ev = _grow_events(ev, ne + 1)
            ev[ne] = te
            ne += 1
            in_contact = True
    S[0] = t
    S[1] = z.real
    S[2] = z.imag
    S[3] = v.real
    S[4] = v.imag
    S[5] = 1.0 if in_contact else 0.0
    S[6] = 1.0 if bounded else 0.0
    S[7] = n
    S[8] = ne
    S[11] = h
    return rec, ev, status


if numba is not None:  # pragma: no cover
    _particular_bound = numba.njit(cache=True)(_particular_bound)
    _free_state = numba.njit(cache=True)(_free_state)
    _free_coeffs = numba.njit(cache=True)(_free_coeffs)
    _data_state = numba.njit(cache=True)(_data_state)
    _brentq = numba.njit(cache=True)(_brentq)
    _set_data = numba.njit(cache=True)(_set_data)
    _gval = numba.njit(cache=True)(_gval)
    _dgval = numba.njit(cache=True)(_dgval)
    _free_horizon = numba.njit(cache=True)(_free_horizon)
    _find_contact = numba.njit(cache=True)(_find_contact)
    _grow = numba.njit(cache=True)(_grow)
    _grow_events = numba.njit(cache=True)(_grow_events)
    _advance = numba.njit(cache=True)(_advance)
    _new_record = numba.njit(cache=True)(_new_record)
free_state, find_contact, advance, new_record = _free_state, _find_contact, _advance, _new_record
free_horizon = _free_horizon
