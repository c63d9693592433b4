"""Both models' statics swept over phase, pitch and length: the results the ch08 figures draw.

Each result is frozen, has typed fields, writes itself with ``to_record()`` ({record key: plain data})
and draws its figure kind on given matplotlib axes (``plot*``): the phase sweep of figs 2.18-2.24
(:class:`PhaseSweep`), the deflection out of the load plane (:class:`OutOfPlane`) and the characteristic
end-deflection curve of fig 2.27 (:class:`CharacteristicCurves`); :mod:`.modal_sweeps` holds the vibration
ones. Lengths are drawn in mm, as the thesis's figures.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_or_new, axes_row_or_new
from ..numerics.records import fields_record
from ..params import MM, Drill, to_deg
from ..static import characteristic_tip_deflection, local_extrema, tip_deflection_vs_phase
from .statics import TwoPlaneDeflection, characteristic_tip_displacement, deflection_curve, tip_displacement_vs_phase

__all__ = [
    "PitchExtremes",
    "PhaseSweep",
    "phase_sweep",
    "OutOfPlane",
    "out_of_plane",
    "CharacteristicCurve",
    "TransitionZones",
    "CharacteristicCurves",
    "characteristic_curves",
]


@dataclass(frozen=True)
class PitchExtremes:
    """Extremes over the root phase at one pitch: both models' along-load tip deflection [m], the two-plane
    cross-load one, and the ratio two-plane / single-plane along the load."""

    pitch_mm: int  # as given to phase_sweep (ch08's are whole mm: the record key "56")
    single_min_m: float
    single_max_m: float
    two_min_m: float
    two_max_m: float
    two_across_maxabs_m: float
    ratio_min: float
    ratio_max: float

    def to_record(self) -> dict:
        """Every extreme by field name (the pitch is the key it is recorded under)."""
        return {
            "single_min_m": self.single_min_m,
            "single_max_m": self.single_max_m,
            "two_min_m": self.two_min_m,
            "two_max_m": self.two_max_m,
            "two_across_maxabs_m": self.two_across_maxabs_m,
            "ratio_min": self.ratio_min,
            "ratio_max": self.ratio_max,
        }


@dataclass(frozen=True)
class PhaseSweep:
    """Tip displacement [m] of both models over the root phase for several pitches (figs 2.18-2.24).

    ``single``, ``two``: shape (pitches, phases, 2), along and across the load.
    """

    drill: Drill
    force: float
    phases: np.ndarray
    pitches_mm: tuple
    single: np.ndarray
    two: np.ndarray

    @property
    def limit_ratio(self) -> float:
        """Many-turn limit of two-plane / single-plane, (sqrt r + 1/sqrt r) / 2 with r = Iyy / Izz."""
        r = self.drill.Iyy / self.drill.Izz
        return 0.5 * (math.sqrt(r) + 1 / math.sqrt(r))

    def matches_chapter2(self) -> bool:
        """The single-plane switch equals chapter 2's tip_deflection_vs_phase (rtol 1e-12) at every pitch."""
        return all(
            np.allclose(one[:, 0], -tip_deflection_vs_phase(self.drill.replace(pitch=p * MM), self.phases, self.force))
            for p, one in zip(self.pitches_mm, self.single)
        )

    @property
    def extremes(self) -> tuple[PitchExtremes, ...]:
        """:class:`PitchExtremes` at each pitch, in the order of ``pitches_mm``."""
        out = []
        for p, one, two in zip(self.pitches_mm, self.single, self.two):
            ratio = two[:, 0] / one[:, 0]
            out.append(
                PitchExtremes(
                    p,
                    float(one[:, 0].min()),
                    float(one[:, 0].max()),
                    float(two[:, 0].min()),
                    float(two[:, 0].max()),
                    float(np.abs(two[:, 1]).max()),
                    float(ratio.min()),
                    float(ratio.max()),
                )
            )
        return tuple(out)

    def plot(self, axes=None, figure_numbers=None) -> None:
        """One panel per pitch (in chapter 2's sign: a downward load, a negative deflection; titled with the
        thesis's ``figure_numbers`` when given), the last the ratio."""
        axes = axes_row_or_new(axes, len(self.pitches_mm) + 1)
        ph = to_deg(self.phases)
        numbers = [None] * len(self.pitches_mm) if figure_numbers is None else figure_numbers
        for ax, number, p, one, two in zip(axes, numbers, self.pitches_mm, self.single, self.two):
            ax.plot(ph, -one[:, 0] / MM, "--", color="tab:blue", label="single-plane (thesis)")
            ax.plot(ph, -two[:, 0] / MM, "-", color="tab:red", label="two-plane, along the load")
            ax.plot(ph, -two[:, 1] / MM, ":", color="tab:red", label="two-plane, across the load")
            ax.axhline(0, color="0.6", lw=0.6)
            ax.set_title(f"P = {p} mm" + ("" if number is None else f" (as fig {number})"), fontsize=8.5)
            ax.set_ylabel("tip deflection y [mm]")
        ax = axes[-1]
        for p, one, two in zip(self.pitches_mm, self.single, self.two):
            ax.plot(ph, two[:, 0] / one[:, 0], lw=1, label=f"P = {p} mm")
        ax.axhline(self.limit_ratio, color="k", ls="--", lw=0.8, label="many-turn limit (√r + 1/√r)/2")
        ax.set_title("two-plane / single-plane, along the load", fontsize=8.5)
        ax.set_ylabel("ratio [-]")
        ax.legend(fontsize=6.5, ncol=2, loc="upper right")
        axes[0].legend(fontsize=7, loc="best")
        for a in axes[-2:]:
            a.set_xlabel("phase angle Φ [deg]")
            a.set_xticks(range(0, 181, 30))

    def table(self) -> str:
        lines = [
            f"{'P [mm]':>6s} {'single min..max [mm]':>22s} {'two-plane min..max [mm]':>25s} "
            f"{'max|across| [mm]':>17s} {'ratio two/single':>17s}"
        ]
        for v in self.extremes:
            lines.append(
                f"{v.pitch_mm:6d} {v.single_min_m / MM:z10.6f}..{v.single_max_m / MM:z9.6f} "
                f"{v.two_min_m / MM:z12.6f}..{v.two_max_m / MM:z10.6f}"
                f" {v.two_across_maxabs_m / MM:z17.6f} {v.ratio_min:z8.3f}..{v.ratio_max:z6.3f}"
            )
        lines.append(f"many-turn limit of the ratio, (sqrt(r) + 1/sqrt(r))/2 with r = Iyy/Izz: {self.limit_ratio:z.4f}")
        return "\n".join(lines)

    def to_record(self) -> dict:
        return {
            "phase_sweep_by_pitch_mm": {str(v.pitch_mm): v.to_record() for v in self.extremes},
            "many_turn_ratio_limit": self.limit_ratio,
        }

    def differences(self) -> list[tuple]:
        return [
            (f"largest tip deflection over Phi, P = {v.pitch_mm} mm", v.single_max_m, v.two_max_m, None, "m")
            for v in self.extremes
        ]


def phase_sweep(drill: Drill, pitches_mm, phases, force=1.0) -> PhaseSweep:
    """Both models' tip displacement over ``phases`` [rad] at each pitch in ``pitches_mm`` [mm]."""
    one, two = [], []
    for p in pitches_mm:
        d = drill.replace(pitch=p * MM)
        one.append(tip_displacement_vs_phase(d, phases, force, coupling=False))
        two.append(tip_displacement_vs_phase(d, phases, force))
    return PhaseSweep(drill, force, np.asarray(phases), tuple(pitches_mm), np.array(one), np.array(two))


@dataclass(frozen=True)
class OutOfPlane:
    """Deflection curves of both models at one phase, and the two-plane one by solve_bvp (markers)."""

    two: TwoPlaneDeflection
    single: TwoPlaneDeflection
    bvp: TwoPlaneDeflection

    @property
    def tip_direction_deg(self) -> float:
        """Angle of the two-plane tip displacement off the load line [deg]."""
        return to_deg(math.atan2(self.two.tip[1], self.two.tip[0]))

    def plot_along(self, ax=None) -> None:
        """v and w against x [mm]."""
        ax = axes_or_new(ax)
        c1, c2, cb = self.single, self.two, self.bvp
        ax.plot(c1.x / MM, c1.v / MM, "--", color="tab:blue", label="single-plane v (ch. 2)")
        ax.plot(c2.x / MM, c2.v / MM, color="tab:red", label="two-plane v (along the load)")
        ax.plot(c2.x / MM, c2.w / MM, ":", color="tab:red", label="two-plane w (across)")
        ax.plot(cb.x / MM, cb.v / MM, "o", mfc="none", ms=4, color="k", label="two-plane, solve_bvp")
        ax.plot(cb.x / MM, cb.w / MM, "o", mfc="none", ms=4, color="k")
        ax.set_xlabel("distance from the fixed end x [mm]")
        ax.set_ylabel("deflection [mm]")
        ax.legend(fontsize=7.5, loc="upper left")

    def plot_end_view(self, ax=None) -> None:
        """The centre line seen from the tip, the load pointing up."""
        ax = axes_or_new(ax)
        c1, c2 = self.single, self.two
        ax.plot(c2.w / MM, c2.v / MM, color="tab:red", label="two-plane")
        ax.plot(np.zeros_like(c1.v), c1.v / MM, "--", color="tab:blue", label="single-plane")
        ax.plot(c2.w[-1] / MM, c2.v[-1] / MM, "o", color="tab:red")
        vmax = c2.v.max() / MM
        ax.annotate(
            "F",
            xy=(-0.3 * vmax, 0.45 * vmax),
            xytext=(-0.3 * vmax, 0.1 * vmax),
            color="tab:green",
            ha="center",
            arrowprops=dict(arrowstyle="-|>", color="tab:green"),
        )
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("w, across the load [mm]")
        ax.set_ylabel("v, along the load [mm]")
        ax.legend(fontsize=7.5, loc="lower right")

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        t2, t1 = self.two.tip, self.single.tip
        return (
            f"tip: two-plane v = {t2[0]:z.5e} m, w = {t2[1]:z.5e} m "
            f"(tip moves {self.tip_direction_deg:z.2f} deg off the load line); single-plane v = {t1[0]:z.5e} m"
        )

    def to_record(self) -> dict:
        return {"tip_direction_off_load_deg": self.tip_direction_deg}


def out_of_plane(drill: Drill, phase=0.0, force=1.0, n=241, n_bvp=25) -> OutOfPlane:
    """Both models' deflection curves at ``n`` stations, and solve_bvp's at ``n_bvp``."""
    return OutOfPlane(
        deflection_curve(drill, phase, force, n=n),
        deflection_curve(drill, phase, force, n=n, coupling=False),
        deflection_curve(drill, phase, force, n=n_bvp, method="bvp"),
    )


#: line style (style, colour) of each curve of :class:`CharacteristicCurves`, by (reading, model)
CHARACTERISTIC_STYLE = {
    ("thesis", "single"): ("--", "tab:blue"),
    ("thesis", "two"): ("-", "tab:red"),
    ("physical", "single"): ("--", "tab:cyan"),
    ("physical", "two"): ("-", "tab:orange"),
}


@dataclass(frozen=True)
class CharacteristicCurve:
    """Tip displacement (along, across the load) [m] at the characteristic phase of each length, shape
    (lengths, 2), under one reading of that phase ('thesis' or 'physical') in one model ('single' or 'two')."""

    reading: str
    model: str
    tip_m: np.ndarray

    def to_record(self) -> dict:
        return fields_record(self)

    @property
    def label(self) -> str:
        """The legend entry, e.g. 'two-plane, thesis reading'."""
        return f"{self.model}-plane, {self.reading} reading"


@dataclass(frozen=True)
class TransitionZones:
    """The transition zones of one characteristic curve (section 2.6, fig 2.27): the lengths [mm] of the local
    maxima (unfavourable) and minima (favourable) of |end deflection|, the dip depth (y_max - y_min) / y_max of
    each maximum-minimum pair, and whether |end deflection| rises monotonically with the length."""

    reading: str
    model: str
    unfavourable_mm: tuple[float, ...]
    favourable_mm: tuple[float, ...]
    depth: tuple[float, ...]
    monotonic: bool

    @property
    def key(self) -> str:
        """The record key, '<model>_<reading>'."""
        return f"{self.model}_{self.reading}"

    def line(self) -> str:
        """One printed line: the lengths of the maxima and minima [mm], the dips [%], monotonic or not."""
        mx = ", ".join(f"{v:z6.2f}" for v in self.unfavourable_mm) or "-"
        mn = ", ".join(f"{v:z6.2f}" for v in self.favourable_mm) or "-"
        dip = ", ".join(f"{100 * d:z5.1f} %" for d in self.depth) or "-"
        return (
            f"{self.model:>6s}-plane, {self.reading:<8s}: local max at L = {mx:<16s} mm, local min at {mn:<16s} mm, "
            f"dip {dip:<16s} monotonic: {self.monotonic}"
        )

    def to_record(self) -> dict:
        return {
            "unfavourable_mm": list(self.unfavourable_mm),
            "favourable_mm": list(self.favourable_mm),
            "depth": list(self.depth),
            "monotonic": self.monotonic,
        }


@dataclass(frozen=True)
class CharacteristicCurves:
    """The characteristic end-deflection curves (fig 2.27) over ``lengths`` [m]: one
    :class:`CharacteristicCurve` per reading and model, in the order thesis single, thesis two, physical single,
    physical two."""

    drill: Drill
    force: float
    lengths: np.ndarray
    curves: tuple[CharacteristicCurve, ...]

    def curve(self, reading: str, model: str) -> CharacteristicCurve:
        """The curve of one reading ('thesis', 'physical') and model ('single', 'two')."""
        return next(c for c in self.curves if (c.reading, c.model) == (reading, model))

    def matches_chapter2(self) -> bool:
        """The single-plane switch under the thesis reading equals chapter 2's (rtol 1e-12)."""
        ch2 = characteristic_tip_deflection(self.drill, self.lengths, "thesis", self.force)
        return bool(np.allclose(self.curve("thesis", "single").tip_m[:, 0], -ch2, rtol=1e-12))

    def plot(self, ax=None) -> None:
        """|end deflection| [mm] against L [mm], one pitch shaded."""
        ax = axes_or_new(ax)
        for c in self.curves:
            ls, col = CHARACTERISTIC_STYLE[(c.reading, c.model)]
            ax.semilogy(self.lengths / MM, np.abs(c.tip_m[:, 0]) / MM, ls, color=col, label=c.label)
        ax.axvspan(0, abs(self.drill.pitch) / MM if self.drill.twisted else 0, color="0.9", zorder=0)
        ax.set_xlabel("drill length L [mm]")
        ax.set_ylabel("|end deflection| at Φ_c [mm]")
        ax.legend(fontsize=7, loc="lower right")

    def zones(self) -> tuple[TransitionZones, ...]:
        """:class:`TransitionZones` of each curve, in the order of ``curves``."""
        out = []
        for c in self.curves:
            y = np.abs(c.tip_m[:, 0])
            xmx, ymx, xmn, ymn = local_extrema(self.lengths, y)
            depth = tuple(float((ya - yb) / ya) for ya, yb in zip(ymx, ymn))
            monotonic = bool(np.all(np.diff(y) > 0))
            out.append(
                TransitionZones(
                    c.reading, c.model, tuple((xmx / MM).tolist()), tuple((xmn / MM).tolist()), depth, monotonic
                )
            )
        return tuple(out)

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        return "\n".join(z.line() for z in self.zones())

    def to_record(self) -> dict:
        return {"characteristic_zones": {z.key: z.to_record() for z in self.zones()}}


def characteristic_curves(drill: Drill, force=1.0, lengths=None) -> CharacteristicCurves:
    """:class:`CharacteristicCurves` over ``lengths`` [m] (default: 0.2 mm to 1.15 pitches, or up to L untwisted)."""
    if lengths is None:
        if drill.twisted:
            lengths = np.linspace(0.2 * MM, 1.15 * abs(drill.pitch), 500)
        else:
            lengths = np.linspace(1 * MM, drill.length, 200)
    curves = tuple(
        CharacteristicCurve(reading, model, characteristic_tip_displacement(drill, lengths, reading, force, coupling))
        for reading in ("thesis", "physical")  # drillcore.static.characteristic_phase's two readings
        for model, coupling in (("single", False), ("two", True))
    )
    return CharacteristicCurves(drill, force, lengths, curves)
