"""The lip locus and the hole it cuts (section 4.6).

The outer corner of each cutting lip is at the drill centre delta z(tau) plus the lip radius R = D/2 turned
with the drill to rho tau + phi + lip angle (+ pi for the second lip; section 4.2 puts the imbalance direction R
perpendicular to the lips). The hole is the envelope of both lips: at each polar angle the largest radius any
lip reaches, per revolution (:func:`hole_profile`); :func:`minimum_zone` its minimum-zone out-of-roundness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog

from ..numerics.axes import axes_or_new
from ..numerics.records import fields_record
from ..params import Drill, require_choice, require_finite, require_int, require_positive
from . import hole_kernel
from .params import LIP_ANGLE, THESIS_LIP_RADIUS
from .results import OrbitResult, check_window

__all__ = [
    "LipLocus",
    "lip_radius",
    "lip_locus",
    "HoleProfile",
    "hole_profile",
    "sector_maxima",
    "fill_empty_bins",
    "revolutions",
    "minimum_zone",
]


@dataclass(frozen=True)
class LipLocus:
    """Outer corners of the two cutting lips (section 4.6, "locus of outermost point of cutting lip").

    ``x``, ``y`` [m], shape (2, n): lip k at the drill centre delta * z(tau) plus the lip radius R
    turned to rho tau + phi + lip_angle + k pi. ``deviation`` [m] = |lip position| - R, the radial
    departure from the nominal circle (computed without cancellation); ``angle`` its polar angle.
    """

    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    deviation: np.ndarray
    angle: np.ndarray
    radius: float
    lip_angle: float

    def to_record(self) -> dict:
        return fields_record(self)


def lip_radius(radius: float | None = None, drill: Drill | None = None) -> float:
    """The lip radius R [m]: ``radius`` when given, else D/2 of ``drill``; one of them is required (there is
    no default drill here: a 10 mm drill must not be cut with the 13 mm drill's 6.5 mm lips)."""
    if radius is not None:
        if drill is not None and not math.isclose(radius, drill.diameter / 2.0, rel_tol=1e-12):
            raise ValueError(
                f"radius = {radius!r} m contradicts drill.diameter / 2 = {drill.diameter / 2.0!r} m: give one of them"
            )
        return require_positive("radius", radius)
    if drill is not None:
        return require_positive("drill.diameter", drill.diameter) / 2.0
    raise ValueError(
        f"give the lip radius: radius=D/2 [m] or drill=<the Drill> (e.g. radius={THESIS_LIP_RADIUS!r} for the thesis's 13 mm drill)"
    )


def lip_locus(
    result: OrbitResult,
    tau=None,
    *,
    radius: float | None = None,
    drill: Drill | None = None,
    lip_angle: float = LIP_ANGLE,
) -> LipLocus:
    """Lip-corner positions over ``tau`` (default: the result's output points).

    radius : lip radius R = D/2 [m]; or ``drill``, whose D/2 it is (one of the two is required).
    lip_angle : angle of the lips from the imbalance direction R [rad] (default pi/2, section 4.2).
    """
    radius = lip_radius(radius, drill)
    lip_angle = require_finite("lip_angle", lip_angle)
    p = result.params
    if tau is None:
        tau = result.tau
        z = result.x + 1j * result.y
    else:
        tau = np.asarray(tau, dtype=float)
        z, _ = result.evaluate(tau)
    c = p.delta * z
    ang0 = p.rho * tau + p.phi + lip_angle
    xs, ys, dev, angs = [], [], [], []
    for k in (0, 1):
        u = np.exp(1j * (ang0 + k * math.pi))
        q = c + radius * u
        s = (c * np.conj(u)).real
        d = (2.0 * radius * s + np.abs(c) ** 2) / (np.abs(q) + radius)
        xs.append(q.real)
        ys.append(q.imag)
        dev.append(d)
        angs.append(np.angle(q))
    return LipLocus(tau, np.array(xs), np.array(ys), np.array(dev), np.array(angs), radius, lip_angle)


@dataclass(frozen=True)
class HoleProfile:
    """Radius of the hole cut over [tau0, tau1] (one revolution): at each polar angle the largest
    radius either lip reached. ``deviation`` [m] from the nominal radius R on the ``theta`` grid."""

    theta: np.ndarray
    deviation: np.ndarray
    tau0: float
    tau1: float
    radius: float

    def to_record(self) -> dict:
        return {
            "theta": self.theta,
            "deviation": self.deviation,
            "tau0": self.tau0,
            "tau1": self.tau1,
            "radius": self.radius,
        }

    def plot(self, ax=None, title: str | None = None) -> None:
        """The profile's radius - D/2 [um] against the polar angle [deg] on ``ax``."""
        ax = axes_or_new(ax)
        ax.plot(np.degrees(self.theta), self.deviation / 1e-6)
        if title is not None:
            ax.set_title(title)
        ax.set_xlabel("polar angle [deg]")
        ax.set_ylabel("radius - D/2 [um]")

    plot_hole_profile = plot


def hole_profile(
    result: OrbitResult,
    tau0: float,
    tau1: float | None = None,
    *,
    n_theta: int = 720,
    samples_per_bin: int = 6,
    radius: float | None = None,
    drill: Drill | None = None,
    lip_angle: float = LIP_ANGLE,
) -> HoleProfile:
    """Hole profile cut by both lips between ``tau0`` and ``tau1`` (default: one revolution later).

    radius : lip radius R = D/2 [m]; or ``drill``, whose D/2 it is (one of the two is required).
    """
    p = result.params
    radius = lip_radius(radius, drill)
    tau1 = tau0 + p.tau_per_rev if tau1 is None else tau1
    n_theta = require_int("n_theta", n_theta, minimum=8)
    spb = require_int("samples_per_bin", samples_per_bin, minimum=1)
    check_window(result, tau0, tau1)
    lip_angle = require_finite("lip_angle", lip_angle)
    n = int(math.ceil(n_theta * spb * (tau1 - tau0) / p.tau_per_rev)) + 1
    theta = (np.arange(n_theta) + 0.5) * 2 * math.pi / n_theta
    if hole_kernel.available():  # the same samples, lip paths and sectors, compiled (one pass, no arrays)
        dev = np.full(n_theta, -np.inf)
        model, rec, n_pieces = result.packed
        hole_kernel.profile(model, rec, n_pieces, tau0, tau1, n, n_theta, radius, lip_angle, p.delta, p.rho, p.phi, dev)
    else:
        loc = lip_locus(result, np.linspace(tau0, tau1, n), radius=radius, lip_angle=lip_angle)
        dev = sector_maxima(loc.angle, loc.deviation, n_theta)
    return HoleProfile(theta, fill_empty_bins(theta, dev, tau0, tau1), float(tau0), float(tau1), radius)


def fill_empty_bins(theta, deviation, tau0: float, tau1: float) -> np.ndarray:
    """A hole profile by sectors with its empty ones (-inf: no lip passed) interpolated periodically from the
    others; ValueError when more than 5 % are empty (less than a revolution between ``tau0`` and ``tau1``)."""
    dev = np.array(deviation, dtype=float)
    empty = ~np.isfinite(dev)
    if empty.any():
        if empty.mean() > 0.05:
            raise ValueError(
                f"{int(empty.sum())} of {dev.size} angle bins not reached by a lip between "
                f"tau = {tau0} and {tau1}: give at least one revolution"
            )
        dev[empty] = np.interp(theta[empty], theta[~empty], dev[~empty], period=2 * math.pi)
    return dev


def sector_maxima(angle: np.ndarray, deviation: np.ndarray, n_theta: int) -> np.ndarray:
    """The largest radial deviation each lip path reaches in each of ``n_theta`` equal sectors of the circle
    (sector j: polar angles [j, j + 1) 2 pi / n_theta), -inf where no lip passes.

    ``angle`` [rad] and ``deviation`` [m], shape (lips, samples), are the lips' polar angles and deviations at
    increasing times. Each lip's path is the polyline through its samples (angles unwrapped: a sample turns
    the lip by far less than pi), so a sector's maximum is the largest of its own samples and of the path's
    values where it crosses the sector's two edges (linear interpolation). That makes the profile a
    continuous function of the orbit: a sample that moves across an edge - by the last bit of the arithmetic -
    changes the maximum by as little as it moved, where counting samples per sector alone jumps by the
    path's slope times the sample spacing (~1e-4 of the lobe amplitude with 6 samples per sector).
    """
    width = 2.0 * math.pi / n_theta
    dev = np.full(n_theta, -np.inf)
    for psi, d in zip(np.unwrap(angle, axis=-1), deviation):
        np.maximum.at(dev, np.floor(psi / width).astype(np.int64) % n_theta, d)  # the samples, by sector
        a, b, da, db = psi[:-1], psi[1:], d[:-1], d[1:]
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        first = np.ceil(lo / width).astype(np.int64)  # the sector edges m * width crossed by segment i
        count = np.maximum(np.floor(hi / width).astype(np.int64) - first + 1, 0)
        seg = np.repeat(np.arange(a.size), count)
        edge = first[seg] + np.arange(seg.size) - np.repeat(np.cumsum(count) - count, count)
        span = b[seg] - a[seg]
        w = np.divide(edge * width - a[seg], span, out=np.zeros(seg.size), where=span != 0.0)
        v = da[seg] + w * (db[seg] - da[seg])  # the path's deviation on the edge: both sectors share it
        np.maximum.at(dev, edge % n_theta, v)
        np.maximum.at(dev, (edge - 1) % n_theta, v)
    return dev


def revolutions(result: OrbitResult, skip: int = 0):
    """(tau0, tau1) = (k T, (k + 1) T) of each complete revolution k within [tau_start, tau_stop] (T = 2 pi/rho:
    revolutions of the spindle, counted from tau = 0), from the ``skip``-th of them."""
    T = result.params.tau_per_rev
    n = int(math.floor(result.tau_stop / T * (1 + 1e-12)))
    k0 = int(math.ceil(result.tau_start / T * (1 - 1e-12))) if result.tau_start > 0 else 0
    return [(k * T, (k + 1) * T) for k in range(k0 + skip, n)]


def minimum_zone(theta, deviation, method: str = "exchange"):
    """Minimum-zone out-of-roundness (two concentric circles, centre free) of a near-circular profile in the
    limacon model r ~ r0 + cx cos t + cy sin t: min over (cx, cy) of the spread of d - cx cos t - cy sin t.
    Returns (width, cx, cy).

    ``method="exchange"`` (default): Stiefel's exchange on a levelled reference of 4 alternating points,
    compiled (:func:`drillcore.orbit.hole_kernel.minimum_zone`): exact to rounding, O(n) per exchange and a
    handful of exchanges; it falls back to the LP where it cannot run (no numba, fewer than 4 points, repeated
    angles). ``"lp"``: the same problem as a linear programme (scipy's HiGHS), the second route."""
    method = require_choice("method", method, ("exchange", "lp"))
    theta = np.asarray(theta, dtype=float)
    deviation = np.asarray(deviation, dtype=float)
    mean = float(np.mean(deviation))
    scale = float(np.max(np.abs(deviation - mean)))
    if scale == 0.0:
        return 0.0, 0.0, 0.0
    if method == "exchange" and hole_kernel.available() and theta.size >= 4:
        w, cx, cy, _, status = hole_kernel.minimum_zone(theta, deviation - mean)
        if status == 0:
            return float(w), float(cx), float(cy)
    c, s = np.cos(theta), np.sin(theta)
    n = theta.size
    # variables cx, cy, lo, w; minimise w subject to lo <= d - cx cos - cy sin <= lo + w
    d = (deviation - mean) / scale  # O(1) data for the solver
    A_ub = np.vstack(
        [np.column_stack([c, s, np.ones(n), np.zeros(n)]), np.column_stack([-c, -s, -np.ones(n), -np.ones(n)])]
    )
    b_ub = np.concatenate([d, -d])
    res = linprog([0, 0, 0, 1], A_ub=A_ub, b_ub=b_ub, bounds=[(None, None)] * 3 + [(0, None)], method="highs")
    if not res.success:
        raise RuntimeError(f"minimum-zone fit failed: {res.message}")
    cx, cy, _, w = res.x
    return w * scale, cx * scale, cy * scale
