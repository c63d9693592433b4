"""Figure 6.22 redrawn from the model: the bending-torsion coupling, the tip section displaced by S, with the
twist theta_c = S / R it adds (eqs 6.9-6.10)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_or_new
from ..params import MM

__all__ = ["CouplingSketch", "coupling_sketch"]


@dataclass(frozen=True)
class CouplingSketch:
    """Figure 6.22's geometry: the tip section of radius R displaced by S (drawn magnified) at the instant of the
    orbit's largest |z|, in the direction ``angle``."""

    S: float  #: true displacement [m]
    angle: float  #: its direction [rad]
    radius: float  #: R [m]

    def to_record(self) -> dict:
        return {"S_m": self.S, "angle_rad": self.angle, "radius_m": self.radius, "theta_c_rad": self.S / self.radius}

    @property
    def magnification(self) -> float:
        return 0.25 * self.radius / self.S

    def note(self) -> str:
        return f"S = {self.S * 1e6:z.2f} µm drawn x{self.magnification:z.0f}; θ_c = S/R = {1e3 * self.S / self.radius:z.3f} mrad"

    def plot(self, ax=None) -> None:
        """The nominal hole, the displaced section with its lips, S, and the arcs of omega, the static twist
        and theta_c (which points with omega and reduces the twist)."""
        ax = axes_or_new(ax)
        mag = self.magnification
        cx, cy = mag * self.S * math.cos(self.angle) / MM, mag * self.S * math.sin(self.angle) / MM
        Rm = self.radius / MM
        c = np.linspace(0, 2 * np.pi, 361)
        ax.plot(Rm * np.cos(c), Rm * np.sin(c), color="0.6", ls="--", lw=0.8, label="nominal hole")
        ax.plot(
            cx + Rm * np.cos(c), cy + Rm * np.sin(c), color="tab:blue", lw=1.2, label="drill tip section, displaced"
        )
        lip = self.angle + 0.5 * math.pi
        ax.plot(
            [cx - Rm * math.cos(lip), cx + Rm * math.cos(lip)],
            [cy - Rm * math.sin(lip), cy + Rm * math.sin(lip)],
            color="tab:blue",
            lw=2.5,
            label="cutting lips",
        )
        ax.annotate("", xy=(cx, cy), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="k"))
        ax.text(0.5 * cx, 0.5 * cy + 0.4, "S", fontsize=11)
        for r_arc, a0, a1, col, lab in (
            (1.15 * Rm, 0.2, 1.0, "tab:green", "ω (rotation)"),
            (0.75 * Rm, 1.0, 0.5, "tab:purple", "static twist (mean torque)"),
            (0.55 * Rm, 0.4, 0.9, "tab:red", "θ_c = S/R (with ω)"),
        ):
            arc = np.linspace(a0, a1, 40) * math.pi
            ax.plot(cx + r_arc * np.cos(arc), cy + r_arc * np.sin(arc), color=col, lw=1.5, label=lab)
            ax.annotate(
                "",
                xy=(cx + r_arc * math.cos(arc[-1]), cy + r_arc * math.sin(arc[-1])),
                xytext=(cx + r_arc * math.cos(arc[-3]), cy + r_arc * math.sin(arc[-3])),
                arrowprops=dict(arrowstyle="-|>", color=col),
            )
        ax.set_aspect("equal")
        ax.set_xlim(-1.6 * Rm, 1.6 * Rm)
        ax.set_ylim(-1.6 * Rm, 1.6 * Rm)
        ax.set_xlabel("[mm]")
        ax.set_ylabel("[mm]")
        ax.legend(loc="lower left", fontsize=7)


def coupling_sketch(cr) -> CouplingSketch:
    """Figure 6.22 of a :class:`~drillcore.coupling.CoupledResult`: its largest sampled |z|."""
    o, p = cr.orbit, cr.inputs.orbit_params
    k = int(np.argmax(np.hypot(o.x, o.y)))
    return CouplingSketch(p.delta * math.hypot(o.x[k], o.y[k]), math.atan2(o.y[k], o.x[k]), cr.inputs.radius)
