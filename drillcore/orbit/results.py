"""The simulated orbit (:class:`OrbitResult`): its samples, its exact pieces, and the figures it draws.

An orbit of eqs 4.40/4.41 is stored piecewise: closed-form free flights (:class:`FreeFlight`) and DOP853
contact steps with their 7th-order continuous extension, so :meth:`OrbitResult.evaluate` gives z(tau) and
z'(tau) anywhere on [0, tau_stop] to the integration's accuracy. ``plot_trajectory`` draws the centre's
orbit in clearances with the wall r = 1 (figures 4.6, 4.62, ...); ``plot_lip_locus`` the outer corners of
both lips (section 4.6, figures 4.8, 4.63, ...), magnified about the nominal radius R = D/2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..numerics.axes import axes_or_new
from ..numerics.records import fields_record
from ..params import MM, require_finite
from . import engine, sampling
from .model import RegionModel, dense_poly
from .params import OrbitParams

__all__ = [
    "N_PLOT",
    "WHIRL_CONTACT_PERIODS",
    "unbounded_cause",
    "FreeFlight",
    "OrbitResult",
    "evaluate_orbit",
    "pack_pieces",
    "check_window",
    "stopped_note",
    "plot_wall",
    "nice_magnification",
    "line_width",
]

#: points per drawn trajectory/locus (step 0.1 in tau over chapter 4's span tau = 0-2400)
N_PLOT = 24001


@dataclass(frozen=True)
class FreeFlight:
    """One free flight on [t0, t1]: z = particular(tau) + c1 e^{s1 (tau - t0)} + c2 e^{s2 (tau - t0)}."""

    t0: float
    t1: float
    c1: complex
    c2: complex

    def to_record(self) -> dict:
        return fields_record(self)


@dataclass(frozen=True)
class OrbitResult:
    """A simulated orbit (non-dimensional: x = X/delta, tau = omega_n t; eqs 4.25-4.28).

    Attributes
    ----------
    tau, x, y, vx, vy : ndarrays at the output points (truncated at ``tau_stop`` when unbounded).
    bounded : False when r exceeded ``r_limit`` (integration stopped there).
    tau_end : requested end; tau_stop : where integration stopped (== tau_end when bounded).
    events : tau of every switch between free flight and contact.
    n_steps, n_rejected : Runge-Kutta steps in contact (free flight takes none).
    free_flights : the exact free-flight pieces; contact_steps : the packed contact steps
        (t0, h, z0, v0, Fz, Fv, t1) of the continuous extension.
    tau_start : where the orbit starts (0, or the :class:`~drillcore.orbit.OrbitState` it started from).
    pieces : (model, record, n) of the compiled evaluator when the compiled integrator made the result (else
        None: :attr:`packed` builds it from the pieces above on first use).
    """

    params: OrbitParams
    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    bounded: bool
    tau_end: float
    tau_stop: float
    events: np.ndarray
    n_steps: int
    n_rejected: int
    tol: float
    free_flights: tuple = field(default=(), repr=False)
    contact_steps: tuple = field(default=(), repr=False)
    tau_start: float = 0.0
    r_limit: float = 50.0  #: the radius [clearances] past which the orbit is declared unbounded
    pieces: tuple | None = field(default=None, repr=False, compare=False)

    @property
    def r(self) -> np.ndarray:
        return np.hypot(self.x, self.y)

    def evaluate(self, tau):
        """(z, dz/dtau) of the orbit at ``tau`` (array, within [tau_start, tau_stop]) from the exact free-flight
        solution or the Runge-Kutta continuous extension."""
        return evaluate_orbit(self, np.asarray(tau, dtype=float))

    @cached_property
    def packed(self):
        """(model, record, n): the pieces in time order as the compiled evaluator reads them
        (:func:`drillcore.orbit.sampling.evaluate_sorted`): the integrator's own, or packed once per result."""
        if self.pieces is not None:
            return self.pieces
        return engine.model_array(RegionModel(self.params)), *pack_pieces(self.free_flights, self.contact_steps)

    def contact_fraction(self, t0: float = 0.0, t1: float | None = None) -> float:
        """Share of [t0, t1] (default [tau_start, tau_stop], the whole orbit) spent in contact with the wall (exactly
        0 for an orbit that never touches it, 1 for one that never leaves it, whatever the rounding of the summed
        free spans)."""
        if not self.events.size:
            return 0.0 if self.free_flights or self.tau_stop <= self.tau_start else 1.0
        if t1 is None and t0 <= self.tau_start:
            free = sum(s.t1 - s.t0 for s in self.free_flights)
            span = self.tau_stop - self.tau_start
            return min(1.0, max(0.0, 1.0 - free / span)) if span > 0 else 0.0
        t0 = max(t0, self.tau_start)
        t1 = self.tau_stop if t1 is None else t1
        free = sum(max(0.0, min(s.t1, t1) - max(s.t0, t0)) for s in self.free_flights)
        return min(1.0, max(0.0, 1.0 - free / (t1 - t0)))

    def span_note(self, t0: float = 0.0, t1: float | None = None) -> str:
        """'<case>;  tau = t0-t1 (n rev)' and, for an unbounded orbit, where it left the hole."""
        p = self.params
        t1 = self.tau_stop if t1 is None else t1
        txt = f"{p.label()};  tau = {t0:zg}-{t1:zg} ({(t1 - t0) / p.tau_per_rev:z.3g} rev)"
        if not self.bounded:
            txt += f";  UNBOUNDED: r > {self.r_limit:zg} at tau = {self.tau_stop:z.1f}"
        return txt

    def unbounded_text(self) -> str:
        """'orbit unbounded: <cause>\\n(r > r_limit at tau = ...)', the note an unbounded orbit's figure carries."""
        return f"orbit unbounded: {unbounded_cause(self)}\n(r > {self.r_limit:zg} at tau = {self.tau_stop:z.1f})"

    def to_record(self) -> dict:
        """What the orbit says, as plain data: its parameters (SI), whether it stayed in the hole (``r_limit``,
        ``tau_stop``), the span, the largest r, the share in contact, the switches and the step counts (the
        samples themselves are not recorded: :meth:`evaluate` gives any)."""
        return {
            "params": self.params.to_record(),
            "bounded": bool(self.bounded),
            "r_limit": self.r_limit,
            "tau_start": self.tau_start,
            "tau_end": self.tau_end,
            "tau_stop": self.tau_stop,
            "max_r": float(self.r.max()) if self.r.size else None,
            "contact_fraction": self.contact_fraction(),
            "n_events": int(self.events.size),
            "n_steps": int(self.n_steps),
            "n_rejected": int(self.n_rejected),
            "tol": self.tol,
        }

    def plot_trajectory(self, ax=None, t0: float = 0.0, t1: float | None = None, *, n: int = N_PLOT, threed=False):
        """The centre's orbit x = X/delta, y = Y/delta over [t0, t1] (default the whole orbit) on ``ax``, with
        the wall r = 1; on a 3-D axes against tau (with the wall at both ends). Returns the tau grid."""
        ax = axes_or_new(ax, "3d" if threed else None)
        t = np.linspace(max(t0, self.tau_start), self.tau_stop if t1 is None else t1, n)
        z, _ = self.evaluate(t)
        lw = line_width(self.params, t[0], t[-1])
        if threed:
            ax.plot(z.real, z.imag, t, lw=lw)
            a = np.linspace(0, 2 * np.pi, 121)
            for tt in (t[0], t[-1]):
                ax.plot(np.cos(a), np.sin(a), np.full_like(a, tt), color="0.5", lw=0.6, ls="--")
            ax.set_zlabel("tau")
        else:
            ax.plot(z.real, z.imag, lw=lw)
            plot_wall(ax)
            if not self.bounded:
                ax.set_xlim(-3.0, 3.0)
                ax.set_ylim(-3.0, 3.0)
                ax.text(0.02, 0.02, self.unbounded_text(), transform=ax.transAxes, color="tab:red")
        ax.set_xlabel("x = X/delta")
        ax.set_ylabel("y = Y/delta")
        return t

    def plot_lip_locus(
        self,
        ax=None,
        *,
        radius: float,
        lip_angle: float,
        true_scale: bool = False,
        n: int = N_PLOT,
        threed: bool = False,
        t0: float = 0.0,
    ) -> float:
        """Both lips' outer corners over the orbit from ``t0`` (default: the whole orbit) on ``ax`` in mm, at
        R + M (radial deviation) with the magnification M chosen so the deviation spans a quarter of R (M = 1
        with ``true_scale``); on a 3-D axes against tau. ``radius`` R = D/2 [m], ``lip_angle`` from the force
        [rad]. Returns M."""
        ax = axes_or_new(ax, "3d" if threed else None)
        from .hole import lip_locus  # hole.py imports this module

        t = np.linspace(max(t0, self.tau_start), self.tau_stop, n)
        loc = lip_locus(self, t, radius=radius, lip_angle=lip_angle)
        dev = loc.deviation
        M = 1.0 if true_scale else nice_magnification(0.25 * radius / max(np.abs(dev).max(), 1e-30))
        rr = radius + M * dev
        X, Y = rr * np.cos(loc.angle) / MM, rr * np.sin(loc.angle) / MM
        label = "true scale" if M == 1.0 else f"radial deviation magnified x{M:zg}"
        lw = line_width(self.params, t[0], t[-1])
        if threed:
            for kk in (0, 1):
                ax.plot(X[kk], Y[kk], t, lw=lw, color=("tab:blue", "tab:orange")[kk])
            ax.set_zlabel("tau")
            ax.text2D(0.02, 0.95, label, transform=ax.transAxes)
        else:
            for kk in (0, 1):
                ax.plot(X[kk], Y[kk], lw=lw, color=("tab:blue", "tab:orange")[kk], label=f"lip {kk + 1}")
            a = np.linspace(0, 2 * np.pi, 361)
            ax.plot(radius / MM * np.cos(a), radius / MM * np.sin(a), color="0.3", lw=0.7, ls="--", label="R = D/2")
            ax.set_aspect("equal")
            ax.text(
                0.02, 0.02, f"{label}\nlips at {math.degrees(lip_angle):zg} deg from the force", transform=ax.transAxes
            )
            for line in ax.legend(loc="upper right").get_lines():
                line.set_linewidth(max(line.get_linewidth(), 1.5))  # swatches visible even when the loci are hairlines
        ax.set_xlabel("X [mm]")
        ax.set_ylabel("Y [mm]")
        return M


WHIRL_CONTACT_PERIODS = 5.0  # a last contact phase this many contact periods long counts as a whirl


def unbounded_cause(result: OrbitResult) -> str | None:
    """Why an orbit is unbounded: ``"friction-driven whirl"`` when its last contact phase lasted at least
    ``WHIRL_CONTACT_PERIODS`` periods 2 pi / sqrt(a + b) of the contact oscillation (the drill stayed on the
    wall and spiralled out), else ``"unbounded"`` (e.g. a force so large it drives the drill straight through
    the wall's stiffness); None for a bounded orbit."""
    if result.bounded:
        return None
    p = result.params
    t_contact = 2.0 * math.pi / math.sqrt(p.a + p.b)
    entered = result.events[-1] if result.events.size else result.tau_start
    if result.tau_stop - entered >= WHIRL_CONTACT_PERIODS * t_contact:
        return "friction-driven whirl"
    return "unbounded"


def plot_wall(ax, label: str = "wall r = 1 (clearance)") -> None:
    """The hole wall r = 1 (one clearance) as a dashed circle, the axes equal and the legend drawn."""
    a = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(a), np.sin(a), color="0.4", lw=0.8, ls="--", label=label)
    ax.set_aspect("equal")
    ax.legend(loc="upper right")


def nice_magnification(x: float) -> float:
    """Largest 1, 2, 5 x 10^n not above x (at least 1)."""
    if x <= 1:
        return 1.0
    e = 10 ** math.floor(math.log10(x))
    return max(m * e for m in (1, 2, 5) if m * e <= x)


def line_width(params: OrbitParams, t0: float, t1: float) -> float:
    """Thinner lines when many revolutions overlap (0.5 below 30 revolutions, else 0.15)."""
    return 0.5 if (t1 - t0) / params.tau_per_rev < 30 else 0.15


def stopped_note(res: OrbitResult) -> str:
    """' (the orbit ..., unbounded, stopped at tau = ...)' for an unbounded result, '' otherwise."""
    if res.bounded:
        return ""
    return (
        f" (the orbit {res.params.label()} is unbounded: it left the hole and stopped at "
        f"tau = {res.tau_stop:z.6g}; check result.bounded and result.tau_stop)"
    )


def check_window(res: OrbitResult, tau0, tau1) -> None:
    """ValueError naming tau0/tau1 unless tau_start <= tau0 < tau1 <= tau_stop (tau_start 0 from rest)."""
    tau0, tau1 = require_finite("tau0", tau0), require_finite("tau1", tau1)
    if not (res.tau_start * (1 - 1e-12) <= tau0 < tau1 <= res.tau_stop * (1 + 1e-12)):
        raise ValueError(
            f"tau0, tau1 must satisfy {res.tau_start:zg} <= tau0 < tau1 <= tau_stop = {res.tau_stop:z.6g}, "
            f"got tau0 = {tau0:zg}, tau1 = {tau1:zg}{stopped_note(res)}"
        )


def evaluate_orbit(res: OrbitResult, tau: np.ndarray, compiled: bool | None = None):
    """(z, z') of ``res`` at ``tau`` from its free-flight pieces and contact steps: compiled on the packed pieces
    (default, when numba imports), or with ``compiled=False`` by the numpy formulas (the reference)."""
    tau = np.atleast_1d(np.asarray(tau, dtype=float))
    lo = res.tau_start * (1 - 1e-12) - 1e-12 if res.tau_start > 0 else 0.0
    if tau.size and (tau.min() < lo or tau.max() > res.tau_stop * (1 + 1e-12) + 1e-12):
        raise ValueError(
            f"tau must lie in [{res.tau_start:zg}, tau_stop = {res.tau_stop:z.6g}], got tau from {tau.min():zg} to "
            f"{tau.max():zg}{stopped_note(res)}"
        )
    if engine.available() if compiled is None else compiled:  # the compiled evaluator on the packed pieces
        model, rec, n = res.packed
        flat = tau.ravel()
        z, v = np.empty(flat.shape, complex), np.empty(flat.shape, complex)
        if n:
            if flat.size < 2 or np.all(flat[1:] >= flat[:-1]):
                sampling.evaluate_sorted(model, rec, n, flat, z, v)
            else:
                sampling.evaluate_at(model, rec, n, flat, z, v)
        return z.reshape(tau.shape), v.reshape(tau.shape)
    m = RegionModel(res.params)
    f_t0 = np.array([s.t0 for s in res.free_flights])
    nf = f_t0.size
    s_t0 = res.contact_steps[0] if res.contact_steps else np.empty(0)
    starts = np.concatenate([f_t0, s_t0])
    order = np.argsort(starts, kind="stable")
    piece = order[np.clip(np.searchsorted(starts[order], tau, side="right") - 1, 0, starts.size - 1)]
    z = np.empty(tau.shape, complex)
    v = np.empty(tau.shape, complex)
    fsel = piece < nf
    if fsel.any():
        k = piece[fsel]
        c1 = np.array([s.c1 for s in res.free_flights])[k]
        c2 = np.array([s.c2 for s in res.free_flights])[k]
        t = tau[fsel]
        p, dp = m.particular(t)
        e1, e2 = np.exp(m.s1 * (t - f_t0[k])), np.exp(m.s2 * (t - f_t0[k]))
        z[fsel] = p + c1 * e1 + c2 * e2
        v[fsel] = dp + m.s1 * c1 * e1 + m.s2 * c2 * e2
    if (~fsel).any():
        t0, h, z0, v0, Fz, Fv, t1 = res.contact_steps
        k = piece[~fsel] - nf
        x = (tau[~fsel] - t0[k]) / h[k]
        z[~fsel] = z0[k] + dense_poly(Fz[k].T, x)
        v[~fsel] = v0[k] + dense_poly(Fv[k].T, x)
    return z, v


def pack_pieces(free_flights, contact_steps):
    """(record, n) of :mod:`~drillcore.orbit.engine` holding the free flights and contact steps of a result in
    the order of their starts (a free flight before a step starting with it, as :func:`evaluate_orbit`)."""
    nf = len(free_flights)
    ns = contact_steps[0].size if contact_steps else 0
    ff = np.array([(f.t0, f.t1) for f in free_flights], dtype=float).reshape(nf, 2)
    fc = np.array([(f.c1, f.c2) for f in free_flights], dtype=complex).reshape(nf, 2)
    if ns:
        t0, h, z0, v0, Fz, Fv, t1 = contact_steps
    else:
        t0 = h = t1 = np.empty(0)
        z0 = v0 = np.empty(0, complex)
        Fz = Fv = np.empty((0, 7), complex)
    starts = np.concatenate([ff[:, 0], t0])
    order = np.argsort(starts, kind="stable")
    rec = (
        np.concatenate([np.zeros(nf, np.int8), np.ones(ns, np.int8)])[order],
        starts[order],
        np.concatenate([ff[:, 1], t1])[order],
        np.concatenate([np.zeros(nf), h])[order],
        np.concatenate([fc[:, 0], z0])[order],
        np.concatenate([fc[:, 1], v0])[order],
        np.ascontiguousarray(np.concatenate([np.zeros((nf, 7), complex), Fz])[order]),
        np.ascontiguousarray(np.concatenate([np.zeros((nf, 7), complex), Fv])[order]),
    )
    return rec, nf + ns
