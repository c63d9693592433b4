"""One chapter-4 orbit case rerun with each model's alpha, k and omega_n (section 4.5, eqs 4.40/4.41).

:func:`orbit_reruns` integrates the case with :func:`drillcore.orbit.simulate` for each parameter set
(Table 4.1's, and the lumped parameters of either bending model, :mod:`drillcore.lumped`) and measures the hole the lips
leave in the last full revolution (chapter 4's hole metrics). :class:`OrbitReruns` draws the orbits
(figure B8.8), prints the table and gives the rows of the table of differences.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_or_new
from ..params import MM
from .hole import hole_profile, revolutions
from .integrate import simulate
from .metrics import hole_metrics
from .params import UnboundedOrbitWarning

__all__ = ["OrbitMetrics", "OrbitCase", "OrbitReruns", "orbit_reruns", "ORBIT_STYLES"]

#: colour and line style of each parameter set's orbit
ORBIT_STYLES = {"thesis Table 4.1": ("0.35", "-"), "single-plane": ("tab:blue", "--"), "two-plane": ("tab:red", "-")}


@dataclass(frozen=True)
class OrbitMetrics:
    """The orbit's largest excursion r/delta, contact share and boundedness, and the hole's metrics [m]."""

    max_r: float
    contact_fraction: float
    bounded: bool
    oversize_m: float
    ron_mz_m: float
    lobes: int
    lobe_amplitude_m: float
    offset_m: float

    def to_record(self) -> dict:
        return {
            "max_r": self.max_r,
            "contact_fraction": self.contact_fraction,
            "bounded": self.bounded,
            "oversize_m": self.oversize_m,
            "ron_mz_m": self.ron_mz_m,
            "lobes": self.lobes,
            "lobe_amplitude_m": self.lobe_amplitude_m,
            "offset_m": self.offset_m,
        }


@dataclass(frozen=True)
class OrbitCase:
    """One parameter set's orbit: its name, the label it is shown with, the OrbitParams, result and metrics."""

    name: str
    label: str
    params: object
    result: object
    metrics: OrbitMetrics

    def to_record(self) -> dict:
        p = self.params
        return {
            "params": {"alpha": p.alpha, "k": p.k, "omega_n": p.omega_n, "rho": p.rho, "f0": p.f0},
            "metrics": self.metrics.to_record(),
        }

    def line(self) -> str:
        p, m = self.params, self.metrics
        return (
            f"{self.label:<18s} {p.f0:z11.5f} {m.max_r:z12.5f} {m.contact_fraction:z8.4f} {str(m.bounded):>8s} "
            f"{1e6 * m.oversize_m:z13.4f} {1e6 * m.ron_mz_m:z12.4f} {m.lobes:6d} "
            f"{1e6 * m.lobe_amplitude_m:z14.4f} {1e6 * m.offset_m:z12.4f}"
        )


#: rows of :meth:`OrbitReruns.differences`: metric, label, unit
DIFFERENCE_ROWS = (
    ("max_r", "orbit: largest excursion r/delta", ""),
    ("oversize_m", "hole: mean oversize (radius)", "m"),
    ("ron_mz_m", "hole: out-of-roundness (minimum zone)", "m"),
    ("lobe_amplitude_m", "hole: amplitude of the dominant lobes", "m"),
)


@dataclass(frozen=True)
class OrbitReruns:
    """The reruns, in order (the first is the reference set, Table 4.1's)."""

    cases: tuple

    def case(self, name: str) -> OrbitCase:
        return next(c for c in self.cases if c.name == name)

    def plot(self, ax=None, model: str | None = None) -> None:
        """Orbits in um (``model``'s drawn thicker) and the clearance circle of the first set."""
        ax = axes_or_new(ax)
        for c in self.cases:
            col, ls = ORBIT_STYLES[c.name]
            p, res = c.params, c.result
            ax.plot(
                res.x * p.delta / MM * 1e3,
                res.y * p.delta / MM * 1e3,
                ls,
                color=col,
                lw=1.6 if c.name == model else 0.9,
                label=f"{c.label}: α = {p.alpha:z.1f}, k = {p.k * MM:z.2f} N/mm, ω_n = {p.omega_n:z.0f} rad/s",
            )
        th = np.linspace(0, 2 * np.pi, 361)
        delta_um = self.cases[0].params.delta / MM * 1e3
        ax.plot(delta_um * np.cos(th), delta_um * np.sin(th), color="k", lw=0.8, ls=":", label="clearance δ")
        ax.set_aspect("equal")
        ax.set_xlabel("X [µm]")
        ax.set_ylabel("Y [µm]")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1)

    def table(self) -> str:
        head = (
            f"{'parameters':<18s} {'F/(k delta)':>11s} {'max r/delta':>12s} {'contact':>8s} {'bounded':>8s} "
            f"{'oversize [um]':>13s} {'RON mz [um]':>12s} {'lobes':>6s} {'lobe amp [um]':>14s} {'offset [um]':>12s}"
        )
        return "\n".join([head, *(c.line() for c in self.cases)])

    def to_record(self) -> dict:
        return {"orbit": {c.name: c.to_record() for c in self.cases}}

    def differences(self) -> list[tuple]:
        """Rows (label, single-plane, two-plane, reference set, unit) of the orbit and hole metrics."""
        one, two, ref = self.case("single-plane"), self.case("two-plane"), self.cases[0]
        return [
            (label, getattr(one.metrics, k), getattr(two.metrics, k), getattr(ref.metrics, k), unit)
            for k, label, unit in DIFFERENCE_ROWS
        ]


def orbit_reruns(sets, revs: float) -> OrbitReruns:
    """Simulate ``revs`` revolutions for each (name, label, OrbitParams, lip radius [m]) in ``sets`` and measure
    the hole of the last full revolution; an unbounded orbit is reported in its metrics, not warned about."""
    cases = []
    for name, label, p, radius in sets:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UnboundedOrbitWarning)  # reported in the metrics, not hidden
            res = simulate(p, revs * p.tau_per_rev)
        last = revolutions(res)[-1]  # the last full revolution: the hole left behind
        hm = hole_metrics(hole_profile(res, *last, radius=radius))
        metrics = OrbitMetrics(
            max_r=float(res.r.max()),
            contact_fraction=res.contact_fraction(),
            bounded=res.bounded,
            oversize_m=hm.mean_deviation,
            ron_mz_m=hm.ron_mz,
            lobes=hm.lobes,
            lobe_amplitude_m=hm.lobe_amplitude,
            offset_m=hm.offset,
        )
        cases.append(OrbitCase(name, label, p, res, metrics))
    return OrbitReruns(tuple(cases))
