"""The ch10 study of the real section, part 2: chapter 4 redone on it (section 4.5: K_d, omega_n, K_w, alpha, k,
F/(k delta); :func:`chapter4_table`), the orbit of fig 4.6 and its hole for each parameter set
(:func:`orbit_holes`, eqs 4.40/4.41) and the regime boundaries along the speed axis (:func:`speed_regime_table`,
:mod:`drillcore.regimes`). Each result prints its table, records itself and draws its figure."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import orbit, regimes
from ..lumped import LumpedParameters
from ..numerics.axes import axes_or_new, axes_row_or_new
from ..numerics.printing import sig
from ..numerics.records import fields_record
from ..orbit import OrbitParams
from ..params import MM
from ..regimes import SpeedRegimes
from .downstream import MODELS, OrbitHole, chapter4_parameters, orbit_hole, speed_regimes

__all__ = [
    "LumpedColumn",
    "Chapter4Table",
    "chapter4_table",
    "OrbitSet",
    "OrbitHoles",
    "orbit_holes",
    "SpeedRegimeTable",
    "speed_regime_table",
    "QUANTITIES",
]


@dataclass(frozen=True)
class LumpedColumn:
    """One section's chapter-4 parameters in one model (:func:`chapter4_parameters`, a
    :class:`drillcore.lumped.LumpedParameters`) and F/(k delta) at the orbit force."""

    section: str
    lumped: LumpedParameters
    f0: float

    @property
    def model(self) -> str:
        return self.lumped.model

    @property
    def name(self) -> str:
        return f"{self.section}, {self.model}"

    def value(self, key: str) -> float:
        """``f0`` or a :class:`~drillcore.lumped.LumpedParameters` attribute (SI)."""
        return self.f0 if key == "f0" else getattr(self.lumped, key)

    def to_record(self) -> dict:
        rec = {k: v for k, v in self.lumped.to_record().items() if k != "model"}
        return {**rec, "f0": self.f0}


#: the rows of :meth:`Chapter4Table.table`: (label, attribute, factor, thesis number id); the force label is set there
QUANTITIES = (
    ("K_d [N/mm]", "Kd", 1e-3, "4.43"),
    ("omega_n [rad/s]", "omega_n", 1.0, "4.45"),
    ("K_w [N/mm]", "Kw", 1e-3, "4.44"),
    ("alpha", "alpha", 1.0, "4.46"),
    ("k [N/mm]", "k", 1e-3, "4.47"),
    ("F/(k delta), F = {force:zg} N", "f0", 1.0, None),
)


@dataclass(frozen=True)
class Chapter4Table:
    """:class:`LumpedColumn` of every section and model (:func:`chapter4_table`), K_t and the orbit force."""

    columns: tuple  #: LumpedColumn, sections in order, each in MODELS order
    sections: tuple
    kt: float  #: [N m/rad]
    force_N: float
    radius: float  #: lip radius D/2 [m]

    def get(self, section: str, model: str = "single-plane") -> LumpedColumn:
        for c in self.columns:
            if (c.section, c.model) == (section, model):
                return c
        raise ValueError(f"no column {section!r}, {model!r}")

    def to_record(self) -> dict:
        return {s: {c.model: c.to_record() for c in self.columns if c.section == s} for s in self.sections}

    def quantities(self) -> tuple:
        return tuple((lab.format(force=self.force_N), key, sc, nid) for lab, key, sc, nid in QUANTITIES)

    def table(self, ref_label: str, refs: dict) -> str:
        """Each quantity beside its thesis value (``refs``: {number id: value}, headed ``ref_label``)."""
        cols = self.columns
        lines = [
            f"{'quantity':<24s} {ref_label + ' (id)':>19s} "
            + " ".join(f"{c.section[:8] + ' ' + c.model[:3]:>13s}" for c in cols)
        ]
        for lab, key, sc, nid in self.quantities():
            ref = f"{refs[nid] * (1e-3 if nid == '4.44' else 1.0):z10.4f} ({nid})" if nid else f"{'-':>19s}"
            # five significant digits: the fluted sections' values come from a mesh converged to about 1e-4
            lines.append(f"{lab:<24s} {ref:>19s} " + " ".join(f"{sig(c.value(key) * sc, 5):>13s}" for c in cols))
        return "\n".join(lines)

    def plot_ratios(self, ax=None):
        """Bars: each section's K_d, omega_n, alpha, k and F/(k delta) over the strip's single-plane value
        (logarithmic; light: two-plane)."""
        ax = axes_or_new(ax)
        sp = self.get("strip", "single-plane")
        keys = [q for q in self.quantities() if q[1] != "Kw"]
        x = np.arange(len(keys))
        n = len(self.columns)
        for i, c in enumerate(self.columns):
            ax.bar(
                x + (i - (n - 1) / 2) * 0.8 / n,
                [c.value(k) / sp.value(k) for _, k, _, _ in keys],
                0.8 / n,
                label=c.name,
                color=f"C{self.sections.index(c.section)}",
                alpha=1.0 if c.model == "single-plane" else 0.5,
            )
        ax.set_yscale("log")
        ax.axhline(1.0, color="k", lw=0.7)
        ax.set_xticks(x, [k[0].split(" [")[0].split(",")[0] for k in keys])
        ax.set_ylabel("value / strip single-plane (thesis chain)")
        ax.legend(fontsize=7, ncol=2)
        return ax

    def orbit_sets(self) -> tuple:
        """The :class:`OrbitSet` of every column (lip radius D/2 of the section's drill)."""
        return tuple(
            OrbitSet(
                c.name,
                c.lumped.alpha,
                c.lumped.k,
                c.lumped.omega_n,
                self.radius,
                f"C{self.sections.index(c.section)}",
                "-" if "single" in c.name else "--",
            )
            for c in self.columns
        )


def chapter4_table(comparison, kt: float, phase: float, force_N: float, delta: float) -> Chapter4Table:
    """:func:`chapter4_parameters` of every section of ``comparison`` (a
    :class:`~drillcore.fluted.study.SectionComparison`) in both MODELS with torsional stiffness ``kt``
    [N m/rad] at root phase ``phase`` [rad], and F/(k delta) at ``force_N`` [N] with clearance ``delta`` [m]."""
    cols = []
    for s in comparison.names:
        sd = comparison.drill(s)
        for m in MODELS:
            lp = chapter4_parameters(sd, kt, m, phase)
            cols.append(LumpedColumn(s, lp, lp.f0(force_N, delta)))
    return Chapter4Table(tuple(cols), comparison.names, float(kt), float(force_N), comparison.strip.diameter / 2)


@dataclass(frozen=True)
class OrbitSet:
    """One chapter-4 parameter set: alpha, k [N/m], omega_n [rad/s], lip radius [m], and how its curves are drawn."""

    name: str
    alpha: float
    k: float
    omega_n: float
    radius: float
    color: str = "0.3"
    linestyle: str = "-"

    def to_record(self) -> dict:
        return fields_record(self)

    def params(self, **fields_):
        """Its :class:`~drillcore.orbit.OrbitParams` (the rest of Table 4.1), with ``fields_`` set."""
        return OrbitParams(alpha=self.alpha, k=self.k, omega_n=self.omega_n, **fields_)


def _nm(v) -> str:
    return f"{1e9 * v:z13.4f}" if v is not None else f"{'-':>13s}"


@dataclass(frozen=True)
class OrbitHoles:
    """The orbit of each :class:`OrbitSet` at each force and its hole (:func:`orbit_holes`); ``holes`` holds
    (set, force, :class:`~drillcore.fluted.OrbitHole`) in set-then-force order."""

    sets: tuple
    forces: tuple
    holes: tuple

    def metrics(self, name: str, force: float) -> OrbitHole:
        out = None
        for s, F, m in self.holes:
            if s.name == name and F == force:
                out = m  # the last, as a dict keyed by name would keep
        if out is None:
            raise ValueError(f"no hole of {name!r} at F = {force:zg} N")
        return out

    def to_record(self) -> dict:
        return {f"{s.name} | F = {F:zg} N": h.to_record() for s, F, h in self.holes}

    def table(self, rename: dict | None = None) -> str:
        """One row per set and force (``rename``: {set name: the name printed})."""
        rename = rename or {}
        lines = [
            f"{'parameters':<26s} {'F [N]':>5s} {'F/(k d)':>8s} {'max r/d':>8s} {'contact':>7s} {'lobes':>5s} "
            f"{'oversize [nm]':>13s} {'RON mz [nm]':>11s} {'lobe amp [nm]':>13s}"
        ]
        for s, F, h in self.holes:
            lines.append(
                f"{rename.get(s.name, s.name):<26s} {F:z5.2f} {h.f0:z8.5f} {h.max_r:z8.4f} "
                f"{h.contact_fraction:z7.4f} {str(h.lobes):>5s} {_nm(h.oversize_m)} "
                f"{_nm(h.ron_mz_m)[2:]} {_nm(h.lobe_amplitude_m)}"
            )
        return "\n".join(lines)

    def plot(self, axs=None, rename: dict | None = None):
        """Left: each set's orbit at the first force [um]; right: its hole over the last full revolution, radius
        - D/2 [nm] against the polar angle (symlog)."""
        axs = axes_row_or_new(axs, 2)
        rename = rename or {}
        first = {}
        for s, F, h in self.holes:
            if F == self.forces[0]:
                first[s.name] = (s, h.params, h.result)
        for s, p, res in first.values():
            shown = rename.get(s.name, s.name)
            ls, col = s.linestyle, s.color
            axs[0].plot(res.x * p.delta / MM * 1e3, res.y * p.delta / MM * 1e3, ls, color=col, lw=0.9, label=shown)
            if orbit.revolutions(res):
                prof = orbit.hole_profile(res, *orbit.revolutions(res)[-1], radius=s.radius)
                axs[1].plot(np.degrees(prof.theta), prof.deviation * 1e9, ls, color=col, lw=0.9, label=shown)
        axs[0].set_aspect("equal")
        axs[0].set_xlabel("X [um]")
        axs[0].set_ylabel("Y [um]")
        axs[0].legend(fontsize=7)
        axs[1].set_yscale("symlog", linthresh=0.1)
        axs[1].set_xlabel("polar angle [deg]")
        axs[1].set_ylabel("hole radius - D/2 [nm] (last revolution)")
        return axs


def orbit_holes(sets, rpm: float, forces, lam: float, revolutions: float) -> OrbitHoles:
    """:func:`orbit_hole` of every :class:`OrbitSet` at ``rpm`` and each of ``forces`` [N], modulation ``lam``
    (the rest of Table 4.1: xi, delta, mu), ``revolutions`` simulated (the hole: the last full one)."""
    holes = []
    for s in sets:
        for F in forces:
            holes.append((s, F, orbit_hole(s.params(rpm=rpm, force=F, lam=lam), s.radius, revolutions)))
    return OrbitHoles(tuple(sets), tuple(forces), tuple(holes))


@dataclass(frozen=True)
class SpeedRegimeTable:
    """:class:`~drillcore.fluted.SpeedRegimes` of each :class:`OrbitSet` (:func:`speed_regime_table`)."""

    names: tuple
    regimes: tuple  #: SpeedRegimes, in ``names`` order

    def get(self, name: str) -> SpeedRegimes:
        return self.regimes[self.names.index(name)]

    def to_record(self) -> dict:
        return {n: g.to_record() for n, g in zip(self.names, self.regimes)}

    def table(self, rename: dict | None = None) -> str:
        """Per set: the unbounded bands, the sensitive zone (where a verdict rounding can flip lies; narrower
        bands of the other classes interleave in it: :meth:`SpeedRegimes.resolved_bands`) and the last speed with
        wall contact [rpm], each bisected edge as its bracket (``2620±130``)."""
        rename = rename or {}
        lines = [
            f"{'parameters':<26s} {'unbounded [rpm]':>34s} {'sensitive zone [rpm]':>22s} {'last contact [rpm]':>19s}"
        ]
        for n, g in zip(self.names, self.regimes):
            lines.append(
                f"{rename.get(n, n):<26s} {g.band_text('unbounded'):>34s} {g.band_text('sensitive'):>22s} "
                f"{g.last_contact_text():>19s}"
            )
        return "\n".join(lines)

    def plot(self, ax=None, rename: dict | None = None):
        """Each set's classes along the speed axis, one bar per set (:meth:`SpeedRegimes.plot`), with a legend
        of the classes present."""
        from matplotlib.patches import Patch

        ax = axes_or_new(ax)
        rename = rename or {}
        for k, g in enumerate(self.regimes):
            g.plot(ax, y=-k)
        ax.set_yticks([-k for k in range(len(self.names))], [rename.get(n, n) for n in self.names], fontsize=7)
        present = sorted(
            {c for g in self.regimes for c in (*g.contact, *(e.above for e in g.edges))},
            key=regimes.CONTACT_CLASSES.index,
        )
        handles = [
            Patch(
                color=regimes.CONTACT_COLORS[regimes.CONTACT_CLASSES.index(c)],
                hatch="///" if c == "sensitive" else None,
                label=c,
            )
            for c in present
        ]
        ax.legend(handles=handles, fontsize=7, loc="lower left")
        ax.set_xlabel("spindle speed N [rpm]")
        return ax


def speed_regime_table(sets, rpm, boundary_steps: int = 5, force: float = 1.0) -> SpeedRegimeTable:
    """:func:`speed_regimes` of every :class:`OrbitSet` at ``force`` [N] (lambda = 1) over the speeds ``rpm``."""
    return SpeedRegimeTable(
        tuple(s.name for s in sets),
        tuple(speed_regimes(s.params(force=force), rpm, boundary_steps=boundary_steps, radius=s.radius) for s in sets),
    )
