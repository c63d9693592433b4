"""The regenerative drill's simulated orbit (:class:`RegenResult`): its record of DOP853 steps, which it evaluates
anywhere, and what is measured on it: the whirl's frequency and direction, its growth, the hole it cuts.

A result evaluates like a :class:`drillcore.orbit.OrbitResult` (``params`` with rho, phi, delta, tau_per_rev;
``evaluate(tau)`` -> (z, z'); ``packed`` for the compiled evaluators; ``tau_start``, ``tau_stop``, ``bounded``), so
:func:`drillcore.orbit.hole_profile` and :func:`~drillcore.orbit.hole_metrics` cut and measure its hole exactly as
the thesis model's: the envelope of both lips' corners, sector by sector (section 4.6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .. import orbit
from ..numerics.axes import axes_or_new
from ..orbit import engine as orbit_engine
from ..orbit import sampling
from .params import RegenParams

__all__ = ["RegenResult", "WhirlSpectrum"]


@dataclass(frozen=True)
class WhirlSpectrum:
    """The dominant component of z over a window (:meth:`RegenResult.whirl_spectrum`): ``frequency`` [rad/s],
    signed (> 0 forward, with the spindle), ``lip_lobes`` |omega/Omega - 1|, the window [``tau0``, ``tau1``] and its
    resolution ``resolution`` [rad/s] (the spacing of the zero-padded transform's bins before refinement)."""

    frequency: float
    lip_lobes: float
    tau0: float
    tau1: float
    resolution: float

    @property
    def whirl(self) -> str:
        return "forward" if self.frequency > 0.0 else "backward"

    def to_record(self) -> dict:
        return {
            "frequency": self.frequency,
            "lip_lobes": self.lip_lobes,
            "whirl": self.whirl,
            "tau0": self.tau0,
            "tau1": self.tau1,
            "resolution": self.resolution,
        }


@dataclass(frozen=True, eq=False)
class RegenResult:
    """A simulated orbit of the regenerative drill (non-dimensional: x = X/delta, tau = omega_n t).

    ``params`` the :class:`~drillcore.regen.RegenParams`; ``tau``, ``x``, ``y`` samples of the orbit (``n_out``);
    ``bounded`` False when |z| passed ``r_limit`` (the run stopped at ``tau_stop``); ``tau_end`` the requested end;
    ``events`` the wall switches (entry, exit, ...); ``wall`` whether the wall was on; ``n_steps``, ``n_rejected``,
    ``tol`` of the integration; ``record`` the steps as :mod:`drillcore.orbit.sampling` reads them
    (kind, t0, t1, h, z0, v0, Fz, Fv) and ``n_pieces`` their number.
    """

    params: RegenParams
    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    bounded: bool
    tau_end: float
    tau_stop: float
    events: np.ndarray
    wall: bool
    n_steps: int
    n_rejected: int
    tol: float
    record: tuple = field(repr=False)
    n_pieces: int = 0
    tau_start: float = 0.0

    @cached_property
    def packed(self):
        """(model, record, n) as the compiled evaluators read an orbit (:attr:`drillcore.orbit.OrbitResult.packed`;
        every piece is a DOP853 step, so the model array is read for nothing)."""
        return orbit_engine.model_array(orbit.RegionModel(self.params.orbit)), self.record, self.n_pieces

    def evaluate(self, tau):
        """(z, z') at ``tau`` (array within [tau_start, tau_stop]) from the steps' continuous extension."""
        t = np.atleast_1d(np.asarray(tau, dtype=float))
        lo, hi = self.tau_start - 1e-12 * max(1.0, self.tau_start), self.tau_stop * (1 + 1e-12) + 1e-12
        if t.size and (t.min() < lo or t.max() > hi):
            raise ValueError(
                f"tau must lie in [{self.tau_start:zg}, tau_stop = {self.tau_stop:z.6g}], got {t.min():zg} to {t.max():zg}"
            )
        flat = t.ravel()
        z, v = np.empty(flat.shape, complex), np.empty(flat.shape, complex)
        model, rec, n = self.packed
        if flat.size < 2 or np.all(flat[1:] >= flat[:-1]):
            sampling.evaluate_sorted(model, rec, n, flat, z, v)
        else:
            sampling.evaluate_at(model, rec, n, flat, z, v)
        return z.reshape(t.shape), v.reshape(t.shape)

    @property
    def first_contact(self) -> float | None:
        """tau of the first wall contact (None if the drill never reached the wall)."""
        return float(self.events[0]) if self.events.size else None

    def contact_fraction(self, tau0: float | None = None, tau1: float | None = None) -> float:
        """The share of [tau0, tau1] (default: the whole run) spent on the wall."""
        a = self.tau_start if tau0 is None else float(tau0)
        b = self.tau_stop if tau1 is None else float(tau1)
        edges = np.concatenate([[self.tau_start], self.events, [self.tau_stop]])
        on = 0.0
        for i in range(1, edges.size - 1, 2):  # contact from an entry event to the next exit
            lo, hi = max(edges[i], a), min(edges[i + 1], b)
            on += max(0.0, hi - lo)
        return on / (b - a) if b > a else 0.0

    def whirl_spectrum(self, tau0: float, tau1: float | None = None, samples_per_rev: int = 256) -> WhirlSpectrum:
        """The dominant component of z(tau) over [tau0, tau1] (default: to tau_stop): the largest bin of the
        Hann-windowed transform of z (signed frequencies: positive forward), 8 times zero-padded, refined by the
        parabola through its neighbours' log magnitudes. Its growth over the window is removed first (a fitted
        exponential of |z|), so a growing mode's peak is not smeared, then its mean."""
        p = self.params
        tau1 = self.tau_stop if tau1 is None else tau1
        if not self.tau_start <= tau0 < tau1 <= self.tau_stop * (1 + 1e-12):
            raise ValueError(
                f"tau0, tau1 must lie in [{self.tau_start:zg}, {self.tau_stop:z.6g}], got {tau0!r}, {tau1!r}"
            )
        n = max(256, int(samples_per_rev * (tau1 - tau0) / p.tau_per_rev))
        t = np.linspace(tau0, tau1, n)
        z, _ = self.evaluate(t)
        mag = np.abs(z)
        ok = mag > 0.0
        if ok.sum() > 2:
            slope = np.polyfit(t[ok], np.log(mag[ok]), 1)[0]
            z = z * np.exp(-slope * (t - t[0]))
        z = z - z.mean()
        pad = 8 * n
        F = np.abs(np.fft.fft(z * np.hanning(n), pad))
        freq = np.fft.fftfreq(pad, d=(t[1] - t[0])) * 2.0 * math.pi
        k = int(np.argmax(F))
        shift = 0.0
        if 0 < k < pad - 1 and F[k - 1] > 0 and F[k + 1] > 0:
            a, b, c = np.log(F[k - 1]), np.log(F[k]), np.log(F[k + 1])
            shift = 0.5 * (a - c) / (a - 2.0 * b + c) if a - 2.0 * b + c != 0.0 else 0.0
        dw = freq[1] - freq[0]
        w = (freq[k] + shift * dw) * p.orbit.omega_n
        return WhirlSpectrum(w, abs(w / p.orbit.omega - 1.0), float(tau0), float(tau1), abs(dw) * p.orbit.omega_n)

    def growth_per_rev(self, tau0: float, tau1: float | None = None) -> float:
        """ln of the growth of the orbit's amplitude per revolution over [tau0, tau1]: the slope of a straight line
        fitted to ln max|z| per half revolution (one delay), times two."""
        p = self.params
        tau1 = self.tau_stop if tau1 is None else tau1
        k = int((tau1 - tau0) // p.tau_d)
        if k < 3:
            raise ValueError(
                f"the window [{tau0:zg}, {tau1:zg}] must span at least 3 half revolutions ({p.tau_d:z.4g} each)"
            )
        peaks = []
        for j in range(k):
            t = np.linspace(tau0 + j * p.tau_d, tau0 + (j + 1) * p.tau_d, 257)
            peaks.append(np.abs(self.evaluate(t)[0]).max())
        return 2.0 * float(np.polyfit(np.arange(k), np.log(peaks), 1)[0])

    def hole(self, tau0: float | None = None, n_theta: int = 720) -> orbit.HoleProfile:
        """The hole both lips cut over one revolution from ``tau0`` (default: the last full revolution before the
        first wall contact, else the last of the run), by :func:`drillcore.orbit.hole_profile`."""
        p = self.params
        if tau0 is None:
            end = self.first_contact if self.first_contact is not None else self.tau_stop
            tau0 = math.floor((end - self.tau_start) / p.tau_per_rev - 1.0) * p.tau_per_rev + self.tau_start
            if tau0 < self.tau_start:
                raise ValueError(
                    f"the drill reached the wall at tau = {end:z.4g}, before a full revolution ({p.tau_per_rev:z.4g})"
                )
        return orbit.hole_profile(self, tau0, n_theta=n_theta, radius=p.lip_radius, lip_angle=p.lip_angle)

    def plot_trajectory(self, ax=None, tau0: float | None = None, tau1: float | None = None, n: int = 20001, **kwargs):
        """The centre's orbit x = X/delta, y = Y/delta over [tau0, tau1] (default: the whole run) with the wall
        r = 1 on ``ax`` (a new figure when None). Returns ``ax``."""
        ax = axes_or_new(ax)
        t = np.linspace(self.tau_start if tau0 is None else tau0, self.tau_stop if tau1 is None else tau1, n)
        z, _ = self.evaluate(t)
        ax.plot(z.real, z.imag, lw=kwargs.pop("lw", 0.6), **kwargs)
        orbit.results.plot_wall(ax)
        ax.set_xlabel("x = X/delta")
        ax.set_ylabel("y = Y/delta")
        return ax

    def plot_growth(self, ax=None, predicted: float | None = None):
        """ln of the largest |z| in each half revolution against the revolutions, the wall (ln 1 = 0) and, with
        ``predicted`` (ln growth per revolution), the line of that slope through the first contact's half
        revolution (or the last). Returns ``ax``."""
        ax = axes_or_new(ax)
        p = self.params
        k = int((self.tau_stop - self.tau_start) // p.tau_d)
        mid = self.tau_start + (np.arange(k) + 0.5) * p.tau_d
        peaks = [np.abs(self.evaluate(np.linspace(m - 0.5 * p.tau_d, m + 0.5 * p.tau_d, 129))[0]).max() for m in mid]
        revs = (mid - self.tau_start) / p.tau_per_rev
        ax.plot(revs, np.log(peaks), "o-", ms=3, lw=0.8, label="simulated: ln max|z| per half revolution")
        if predicted is not None and k:
            end = self.first_contact if self.first_contact is not None else self.tau_stop
            j = int(np.clip((end - self.tau_start) // p.tau_d - 1, 0, k - 1))
            ax.plot(revs, np.log(peaks[j]) + predicted * (revs - revs[j]), "k--", lw=0.8, label="predicted growth")
        ax.axhline(0.0, color="0.4", lw=0.8, ls=":", label="the wall, r = 1")
        if self.first_contact is not None:
            ax.axvline((self.first_contact - self.tau_start) / p.tau_per_rev, color="C3", lw=0.8, label="first contact")
        ax.set_xlabel("revolutions")
        ax.set_ylabel("ln r")
        ax.legend(loc="lower right", fontsize="x-small")
        return ax

    def plot_spectrum(self, ax=None, tau0: float | None = None, tau1: float | None = None, marks: dict | None = None):
        """|Z(omega)| of z over [tau0, tau1] (default: the revolution before the first contact) against omega/Omega
        (signed: > 0 forward), growth removed as in :meth:`whirl_spectrum`; ``marks`` {label: omega/Omega} draws
        vertical lines. Returns ``ax``."""
        ax = axes_or_new(ax)
        p = self.params
        if tau0 is None:
            h = self.hole()
            tau0, tau1 = h.tau0, h.tau1
        tau1 = self.tau_stop if tau1 is None else tau1
        n = max(256, int(256 * (tau1 - tau0) / p.tau_per_rev))
        t = np.linspace(tau0, tau1, n)
        z, _ = self.evaluate(t)
        slope = np.polyfit(t, np.log(np.maximum(np.abs(z), 1e-300)), 1)[0]
        z = z * np.exp(-slope * (t - t[0]))
        z = z - z.mean()
        F = np.abs(np.fft.fftshift(np.fft.fft(z * np.hanning(n), 8 * n)))
        w = np.fft.fftshift(np.fft.fftfreq(8 * n, d=t[1] - t[0])) * 2.0 * math.pi / p.rho
        ax.plot(w, F / F.max(), lw=0.9)
        for i, (label, x) in enumerate((marks or {}).items()):
            ax.axvline(x, color=f"C{i + 1}", ls="--", lw=0.8, label=label)
        top = max([abs(x) for x in (marks or {}).values()] + [abs(w[np.argmax(F)])])
        ax.set_xlim(-1.5 * top - 1.0, 1.5 * top + 1.0)
        ax.set_xlabel("omega / Omega (signed: > 0 forward)")
        ax.set_ylabel("|Z| (normalised)")
        if marks:
            ax.legend(loc="upper right", fontsize="x-small")
        return ax

    def plot(self, ax=None, **kwargs):
        """:meth:`plot_trajectory` over the whole run."""
        return self.plot_trajectory(ax, **kwargs)

    def to_record(self) -> dict:
        return {
            "params": self.params.to_record(),
            "bounded": self.bounded,
            "tau_end": self.tau_end,
            "tau_stop": self.tau_stop,
            "events": self.events,
            "first_contact": self.first_contact,
            "wall": self.wall,
            "n_steps": self.n_steps,
            "n_rejected": self.n_rejected,
            "tol": self.tol,
        }
