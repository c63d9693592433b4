"""Stability over two parameters: the spectral radius on a grid (:func:`stability_chart`) and the traced
boundary rho = 1 (:func:`stability_boundary`), for a family of delay equations ``system(p, q)``.

``system(p, q)`` returns the equation at the parameters (p, q): a :class:`~drillcore.delay.DelaySystem` or the
tuple (A, B, delay, period) of its arguments. For each p the boundary is found along q as
:func:`drillcore.regimes.sweep` finds class boundaries: rho is evaluated on the grid of q, and every sign change
of rho - 1 between neighbouring grid values is bisected a given number of times, which brackets the crossing to
(grid spacing) / 2^bisections.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_or_new
from ..params import require_choice, require_int
from .semidiscretization import DEFAULT_STEPS, ORDERS, monodromy, spectral_radius
from .system import as_system

__all__ = ["StabilityChart", "stability_chart", "Crossing", "StabilityBoundary", "stability_boundary"]


def _rho(system: Callable, p: float, q: float, steps: int, order: int) -> float:
    s = as_system(system(p, q))
    return spectral_radius(s.A, s.B, s.delay, s.period, steps, order)


def _values(name: str, values, increasing: bool = False) -> np.ndarray:
    """A 1-d finite array (strictly increasing, of two or more values, when ``increasing``), or ValueError."""
    try:
        v = np.array(values, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a 1-d array of finite real numbers, got {values!r}") from None
    if v.size == 0 or not np.isfinite(v).all():
        raise ValueError(f"{name} must be a non-empty 1-d array of finite real numbers, got {values!r}")
    if increasing and (v.size < 2 or np.any(np.diff(v) <= 0.0)):
        raise ValueError(f"{name} must hold two or more strictly increasing values, got {values!r}")
    return v


@dataclass(frozen=True, eq=False)
class StabilityChart:
    """The spectral radius ``rho`` (len(p_values), len(q_values)) of ``system(p, q)`` on a grid, by
    semi-discretization with ``steps`` per period and ``order``."""

    p_values: np.ndarray
    q_values: np.ndarray
    rho: np.ndarray
    steps: int
    order: int

    @property
    def stable(self) -> np.ndarray:
        """rho < 1 on the grid (bool array like ``rho``)."""
        return self.rho < 1.0

    def to_record(self) -> dict:
        return {
            "p_values": self.p_values.tolist(),
            "q_values": self.q_values.tolist(),
            "rho": self.rho.tolist(),
            "steps": self.steps,
            "order": self.order,
        }

    def plot(self, ax=None, xlabel="p", ylabel="q", color="0.85"):
        """Shade the unstable cells (rho >= 1) in ``color`` and draw the contour rho = 1, p across and q up, on
        ``ax`` (a new figure when None). Returns ``ax``."""
        ax = axes_or_new(ax)
        from matplotlib.colors import ListedColormap

        P, Q = np.meshgrid(self.p_values, self.q_values, indexing="ij")
        cells = (~self.stable).astype(float)
        ax.pcolormesh(P, Q, cells, shading="nearest", cmap=ListedColormap(["white", color]), vmin=0.0, vmax=1.0)
        if self.p_values.size > 1 and self.rho.min() < 1.0 < self.rho.max():
            ax.contour(P, Q, self.rho, levels=[1.0], colors="k", linewidths=1.0)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        return ax


def stability_chart(system: Callable, p_values, q_values, steps=DEFAULT_STEPS, order=1) -> StabilityChart:
    """The :class:`StabilityChart` of ``system(p, q)`` (module docstring) on the grid ``p_values`` x
    ``q_values``: one :func:`~drillcore.delay.spectral_radius` per point, ``steps`` per period, ``order`` 0 or 1.
    """
    p = _values("p_values", p_values)
    q = _values("q_values", q_values)
    steps = require_int("steps", steps, minimum=2)
    order = require_choice("order", order, ORDERS)
    rho = np.array([[_rho(system, a, b, steps, order) for b in q] for a in p])
    return StabilityChart(p, q, rho, steps, order)


@dataclass(frozen=True)
class Crossing:
    """One crossing of rho = 1 along q at fixed p.

    ``q``: the middle of the final bracket [``lo``, ``hi``]; ``direction``: +1 when rho < 1 below it and
    rho >= 1 above (stable -> unstable as q grows), -1 the reverse; ``frequency``: the critical mode's angular
    frequency [rad/s] at q (:class:`~drillcore.delay.Monodromy`).
    """

    p: float
    q: float
    lo: float
    hi: float
    direction: int
    frequency: float

    @property
    def destabilising(self) -> bool:
        """True when the equation loses stability as q grows through the crossing."""
        return self.direction > 0

    def to_record(self) -> dict:
        return {f: getattr(self, f) for f in ("p", "q", "lo", "hi", "direction", "frequency")}


@dataclass(frozen=True, eq=False)
class StabilityBoundary:
    """The crossings of rho = 1 along q for each p (:func:`stability_boundary`), ordered by p then q, and the
    ``chart`` of the scan that found them; ``bisections`` per crossing."""

    crossings: tuple[Crossing, ...]
    chart: StabilityChart
    bisections: int

    def curve(self, direction: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(p, q, frequency) arrays of the crossings, of one ``direction`` (+1 or -1) or all (None)."""
        c = [x for x in self.crossings if direction is None or x.direction == direction]
        return tuple(np.array([getattr(x, f) for x in c], dtype=float) for f in ("p", "q", "frequency"))

    def to_record(self) -> dict:
        return {
            "crossings": [c.to_record() for c in self.crossings],
            "bisections": self.bisections,
            "steps": self.chart.steps,
            "order": self.chart.order,
        }

    def plot(self, ax=None, xlabel="p", ylabel="q", chart=True, **kwargs):
        """Draw the crossings on ``ax`` (a new figure when None): stable -> unstable as q grows as filled dots,
        the reverse as open ones, over the scan's chart (with ``chart``). ``kwargs`` go to ``ax.plot``."""
        ax = axes_or_new(ax)
        if chart:
            self.chart.plot(ax, xlabel, ylabel)
        color, ms = kwargs.pop("color", "C3"), kwargs.pop("ms", 4)
        for direction, face in ((1, color), (-1, "none")):
            p, q, _ = self.curve(direction)
            ax.plot(p, q, "o", color=color, mfc=face, ms=ms, **kwargs)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        return ax


def stability_boundary(
    system: Callable, p_values, q_grid, bisections=12, steps=DEFAULT_STEPS, order=1
) -> StabilityBoundary:
    """Trace the boundary rho = 1 of ``system(p, q)`` along q in [q_grid[0], q_grid[-1]] for each p.

    Parameters
    ----------
    system : callable
        ``system(p, q)`` -> :class:`~drillcore.delay.DelaySystem` or (A, B, delay, period).
    p_values : array_like
        The values of the first parameter, each traced on its own.
    q_grid : array_like
        Strictly increasing values of the second parameter, the scan's grid: a crossing between two grid
        values is found, two crossings between the same two are not.
    bisections : int
        Bisections of each sign change of rho - 1 (>= 1): the bracket shrinks to spacing / 2^bisections.
    steps, order
        The semi-discretization's steps per period and order (:func:`~drillcore.delay.monodromy`).

    Returns
    -------
    StabilityBoundary
        Each crossing with its bracket, direction and the critical frequency at its middle; cost
        len(p) (len(q_grid) + crossings (bisections + 1)) evaluations of rho.
    """
    bisections = require_int("bisections", bisections, minimum=1)
    chart = stability_chart(system, p_values, _values("q_grid", q_grid, increasing=True), steps, order)
    steps, order = chart.steps, chart.order
    found = []
    for p, rho in zip(chart.p_values, chart.rho):
        unstable = rho >= 1.0
        for i in np.flatnonzero(unstable[:-1] != unstable[1:]):
            lo, hi, low_unstable = chart.q_values[i], chart.q_values[i + 1], unstable[i]
            for _ in range(bisections):
                mid = 0.5 * (lo + hi)
                if (_rho(system, p, mid, steps, order) >= 1.0) == low_unstable:
                    lo = mid
                else:
                    hi = mid
            q = 0.5 * (lo + hi)
            s = as_system(system(p, q))
            m = monodromy(s.A, s.B, s.delay, s.period, steps, order)
            found.append(Crossing(float(p), float(q), float(lo), float(hi), -1 if low_unstable else 1, m.frequency))
    return StabilityBoundary(tuple(found), chart, bisections)
