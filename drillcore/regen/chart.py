"""The centred drill's stability over spindle speed x cutting stiffness, the lobes and whirl of its critical mode,
and the stability boundary (the critical cutting stiffness) along the speed axis.

:func:`stability_chart` evaluates :func:`~drillcore.regen.stability` (drill's frame, the critical exponent refined
to rounding, so the chart carries no discretisation error; the semi-discretization at ``steps_per_cycle`` picks
the critical root) on a grid; :func:`stability_boundary` finds, at each speed, the smallest cutting stiffness at
which the centred drill loses stability (the first sign change of ln rho_s on a grid of k_c, then Brent's method
on ln rho_s) and the mode that goes unstable there: its frequency, whirl and lobes (the classical "stability
lobes" of machining, here for the two-lipped drill).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ..numerics.axes import axes_or_new
from ..params import MM, require_int
from .linear import LinearStability, default_steps, stability
from .params import RegenParams

__all__ = ["RegenChart", "stability_chart", "StabilityBoundary", "stability_boundary", "values"]


def values(name: str, v, positive: bool = True) -> np.ndarray:
    """A 1-d array of finite (positive) numbers, strictly increasing, or ValueError naming ``name``."""
    try:
        a = np.array(v, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a 1-d array of finite numbers, got {v!r}") from None
    if a.size == 0 or not np.isfinite(a).all() or (positive and np.any(a <= 0.0)):
        raise ValueError(
            f"{name} must be a non-empty 1-d array of finite {'positive ' if positive else ''}numbers, got {v!r}"
        )
    if np.any(np.diff(a) <= 0.0):
        raise ValueError(f"{name} must be strictly increasing, got {v!r}")
    return a


def _at(base: RegenParams, rpm: float, kc: float, spc: int) -> LinearStability:
    p = base.replace(rpm=float(rpm), cutting_stiffness=float(kc))
    return stability(p, steps=default_steps(p, spc), refine=True)


@dataclass(frozen=True, eq=False)
class RegenChart:
    """The centred drill's stability on the grid ``rpm`` x ``cutting_stiffness`` [N/m] (arrays (n_rpm, n_kc)):
    ``spectral_radius`` rho_s, ``lip_lobes`` n = omega_r / Omega, ``hole_lobes`` (the hole's predicted dominant
    harmonic), ``whirl_frequency`` (signed, rad/s: < 0 backward), ``forward`` (the forward component's share)."""

    base: RegenParams
    rpm: np.ndarray
    cutting_stiffness: np.ndarray
    spectral_radius: np.ndarray
    lip_lobes: np.ndarray
    hole_lobes: np.ndarray
    whirl_frequency: np.ndarray
    forward: np.ndarray
    steps_per_cycle: int

    @property
    def stable(self) -> np.ndarray:
        return self.spectral_radius < 1.0

    def to_record(self) -> dict:
        return {
            "rpm": self.rpm,
            "cutting_stiffness": self.cutting_stiffness,
            "spectral_radius": self.spectral_radius,
            "lip_lobes": self.lip_lobes,
            "hole_lobes": self.hole_lobes,
            "whirl_frequency": self.whirl_frequency,
            "forward": self.forward,
            "steps_per_cycle": self.steps_per_cycle,
        }

    def plot(self, ax=None, max_lobes: int = 15, marks: dict | None = None):
        """Unstable cells coloured by the hole's predicted lobes (odd: the two lips agree; even or > ``max_lobes``
        grey), stable cells white, the contour rho_s = 1, speed across and k_c [N/mm] up (both logarithmic);
        ``marks`` {label: k_c [N/m]} draws horizontal lines. Returns ``ax``."""
        ax = axes_or_new(ax)
        from matplotlib.colors import BoundaryNorm, ListedColormap

        odd = np.arange(1, max_lobes + 1, 2)
        colours = ListedColormap([__import__("matplotlib").colormaps["tab10"](i % 10) for i in range(odd.size)])
        R, K = np.meshgrid(self.rpm, self.cutting_stiffness * MM, indexing="ij")
        lobes = self.hole_lobes.astype(float)
        show = np.where(~self.stable & (lobes % 2 == 1) & (lobes <= max_lobes), lobes, np.nan)
        other = np.where(~self.stable & np.isnan(show), 1.0, np.nan)
        ax.pcolormesh(R, K, other, shading="nearest", cmap=ListedColormap(["0.8"]), vmin=0, vmax=1)
        mesh = ax.pcolormesh(
            R, K, show, shading="nearest", cmap=colours, norm=BoundaryNorm(np.append(odd - 1, odd[-1] + 1), odd.size)
        )
        if self.rho_crosses:
            ax.contour(R, K, np.log(self.spectral_radius), levels=[0.0], colors="k", linewidths=1.2)
        ax.figure.colorbar(mesh, ax=ax, ticks=odd, label="hole lobes (odd); grey: even or more")
        for label, kc in (marks or {}).items():
            ax.axhline(kc * MM, color="k", ls="--", lw=0.8)
            ax.text(self.rpm[0], kc * MM, f" {label}", va="bottom", fontsize="small")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("spindle speed [rpm]")
        ax.set_ylabel("cutting stiffness k_c [N/mm]")
        return ax

    @property
    def rho_crosses(self) -> bool:
        return bool(self.spectral_radius.min() < 1.0 < self.spectral_radius.max())


def stability_chart(base: RegenParams, rpms, cutting_stiffnesses, steps_per_cycle: int = 6) -> RegenChart:
    """The :class:`RegenChart` of ``base`` (its other parameters) on ``rpms`` x ``cutting_stiffnesses`` [N/m]."""
    r = values("rpms", rpms)
    k = values("cutting_stiffnesses", cutting_stiffnesses)
    spc = require_int("steps_per_cycle", steps_per_cycle, minimum=2)
    cells = [[_at(base, a, b, spc) for b in k] for a in r]

    def grid(f, dtype=float):
        return np.array([[f(c) for c in row] for row in cells], dtype=dtype)

    return RegenChart(
        base,
        r,
        k,
        grid(lambda c: c.spectral_radius),
        grid(lambda c: c.lip_lobes),
        grid(lambda c: c.hole_lobes, int),
        grid(lambda c: c.whirl_frequency),
        grid(lambda c: c.forward),
        spc,
    )


@dataclass(frozen=True, eq=False)
class StabilityBoundary:
    """Along the speed axis: ``rpm`` (n,), ``critical`` k_c [N/m] at which the centred drill loses stability (nan
    where it is stable or unstable over the whole k_c range searched), and the mode that goes unstable there:
    ``whirl_frequency`` (signed, rad/s), ``lip_lobes``, ``hole_lobes``, ``forward`` share."""

    base: RegenParams
    rpm: np.ndarray
    critical: np.ndarray
    whirl_frequency: np.ndarray
    lip_lobes: np.ndarray
    hole_lobes: np.ndarray
    forward: np.ndarray

    def to_record(self) -> dict:
        return {
            "rpm": self.rpm,
            "critical": self.critical,
            "whirl_frequency": self.whirl_frequency,
            "lip_lobes": self.lip_lobes,
            "hole_lobes": self.hole_lobes,
            "forward": self.forward,
        }

    def plot(self, ax=None, **kwargs):
        """The critical k_c [N/mm] against the speed on ``ax`` (log-log). Returns ``ax``."""
        ax = axes_or_new(ax)
        ax.plot(self.rpm, self.critical * MM, kwargs.pop("color", "k"), **kwargs)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("spindle speed [rpm]")
        ax.set_ylabel("critical cutting stiffness [N/mm]")
        return ax

    def plot_whirl(self, ax=None, lobes=(1, 3, 5, 7, 9, 11, 13, 15), free_Hz: float | None = None):
        """The onset mode's whirl frequency |f| [Hz] against the speed (filled: backward, open: forward), with the
        kinematic lines (n - 1) N/60 (backward) and (n + 1) N/60 (forward) for the odd ``lobes`` n, and the free
        drill's natural frequency ``free_Hz`` (dotted), on log-log axes (the kinematic lines parallel). Returns
        ``ax``."""
        ax = axes_or_new(ax)
        f = self.whirl_frequency / (2.0 * math.pi)
        rev = self.rpm / 60.0
        top = 1.3 * np.nanmax(np.abs(f)) if np.isfinite(f).any() else 1.0
        for n in lobes:
            ax.plot(self.rpm, (n + 1) * rev, color="C1", lw=0.6, ls="--", alpha=0.7)
            if n > 1:  # the (n - 1) line of n = 1 is f = 0
                ax.plot(self.rpm, (n - 1) * rev, color="C0", lw=0.6, alpha=0.7)
                x = min(self.rpm[-1], 0.9 * top * 60.0 / (n - 1))  # label where the line leaves the axes
                if x > self.rpm[0]:
                    ax.annotate(f"n = {n}", (x, (n - 1) * x / 60.0), fontsize="x-small", color="C0", ha="right")
        back = f < 0
        ax.plot(self.rpm[back], -f[back], "o", color="C3", ms=4, label="backward whirl (onset)")
        ax.plot(self.rpm[~back], f[~back], "o", mfc="none", color="C3", ms=4, label="forward whirl (onset)")
        ax.plot([], [], color="C0", lw=0.6, label="(n - 1) N/60, backward")
        ax.plot([], [], color="C1", lw=0.6, ls="--", label="(n + 1) N/60, forward")
        if free_Hz is not None:
            ax.axhline(free_Hz, color="0.4", ls=":", label="free drill's frequency")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(self.rpm[0], self.rpm[-1])
        ax.set_ylim(top / 4.0, top)
        ax.set_xlabel("spindle speed [rpm]")
        ax.set_ylabel("whirl frequency |f| [Hz]")
        ax.legend(
            loc="lower right",
            fontsize="x-small",
            title="(n + 1) forward = (n + 2 - 1) backward",
            title_fontsize="x-small",
        )
        return ax


def _ln_rho(s: LinearStability) -> float:
    return math.log(s.spectral_radius)


def stability_boundary(
    base: RegenParams, rpms, kc_grid, steps_per_cycle: int = 6, xtol: float = 1e-8
) -> StabilityBoundary:
    """The :class:`StabilityBoundary` of ``base`` at ``rpms``: at each speed the first sign change of ln rho_s on
    ``kc_grid`` [N/m] (increasing), located by Brent's method on ln k_c to ``xtol`` (relative in k_c)."""
    r = values("rpms", rpms)
    grid = values("kc_grid", kc_grid)
    spc = require_int("steps_per_cycle", steps_per_cycle, minimum=2)
    out = {k: np.full(r.size, np.nan) for k in ("critical", "whirl", "lip", "hole", "forward")}
    for i, rpm in enumerate(r):
        seen = {}  # ln k_c -> LinearStability: the grid's ends of the bracket and Brent's last point, computed once

        def at(s, n=rpm, seen=seen):
            if s not in seen:
                seen[s] = _at(base, n, math.exp(s), spc)
            return seen[s]

        logs = [math.log(k) for k in grid]
        j = next((j for j in range(grid.size - 1) if _ln_rho(at(logs[j])) < 0.0 <= _ln_rho(at(logs[j + 1]))), None)
        if j is None:
            continue
        x = brentq(lambda s: _ln_rho(at(s)), logs[j], logs[j + 1], xtol=xtol)
        c = at(x)
        out["critical"][i] = math.exp(x)
        out["whirl"][i], out["lip"][i], out["hole"][i], out["forward"][i] = (
            c.whirl_frequency,
            c.lip_lobes,
            c.hole_lobes,
            c.forward,
        )
    return StabilityBoundary(base, r, out["critical"], out["whirl"], out["lip"], out["hole"], out["forward"])
