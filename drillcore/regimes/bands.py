"""The classes of a sweep along the speed axis: each bisected change of class (:class:`SpeedEdge`, with its
bracket) and the bands between them (:class:`SpeedRegimes`), of a one-dimensional speed sweep (ch10's
:func:`drillcore.fluted.speed_regimes`) or of a row of a map (:func:`speed_row`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_or_new
from ..numerics.printing import bracket
from .steady import CONTACT_CLASSES

__all__ = ["SpeedEdge", "SpeedRegimes", "TOUCHING", "CONTACT_COLORS", "speed_row", "map_row"]

#: colours of the contact classes (CONTACT_CLASSES order)
CONTACT_COLORS = ("#cfe8cf", "#f6d37a", "#e07b39", "#7a1f1f", "#b07cc6", "#888888")


@dataclass(frozen=True)
class SpeedEdge:
    """A change of contact class along the speed axis, located by bisection: it lies between ``lo`` and ``hi``
    [rpm] (the final bracket; ``rpm`` its middle), class ``below`` under it and ``above`` over it."""

    rpm: float
    lo: float
    hi: float
    below: str
    above: str

    def line(self) -> str:
        """``2620±130``: the middle rounded to two significant digits of the half-bracket, which is rounded up
        (so the printed range holds the bracket): digits beyond it are not determined."""
        return bracket(self.lo, self.hi)

    def to_record(self) -> dict:
        return {"rpm": self.rpm, "lo": self.lo, "hi": self.hi, "below": self.below, "above": self.above}


#: the contact classes of an orbit that touches the wall (or left the hole, or may do either)
TOUCHING = ("intermittent", "continuous", "unbounded", "sensitive")


@dataclass(frozen=True)
class SpeedRegimes:
    """Where along the speed axis one chapter-4 parameter set leaves the hole, stays off the wall, or has a
    verdict rounding can flip.

    ``rpm``, ``contact`` and ``lobes`` are the swept speeds and their :func:`classify` contact class
    ('sensitive': the runs from a rounding-level perturbation disagree) and lobe count, ``edges`` every change
    of contact class between them, bisected (:class:`SpeedEdge`, in increasing speed). :meth:`bands` gives the speed ranges of
    one class; ``unbounded`` and ``sensitive`` their (low, high) [rpm] (edge middles), ``last_contact`` the
    edge above which the drill no longer touches the wall (None: it never touches it, or still does at the
    top speed: then ``last_contact_rpm`` is nan or the top speed).
    """

    rpm: np.ndarray
    contact: tuple
    lobes: np.ndarray
    edges: tuple

    def bands(self, cls: str) -> tuple:
        """The runs of class ``cls`` along the sweep: ((start, end), ...), each a :class:`SpeedEdge` or, at the
        ends of the sweep, the first or last speed [rpm]."""
        out, start, current = [], float(self.rpm[0]), self.contact[0]
        for e in self.edges:
            if current == cls and e.above != cls:
                out.append((start, e))
            if current != cls and e.above == cls:
                start = e
            current = e.above
        if current == cls:
            out.append((start, float(self.rpm[-1])))
        return tuple(out)

    @staticmethod
    def _mid(x) -> float:
        return x.rpm if isinstance(x, SpeedEdge) else float(x)

    @property
    def unbounded(self) -> tuple:
        """(low, high) [rpm] of each unbounded band (the middles of its edges)."""
        return tuple((self._mid(a), self._mid(b)) for a, b in self.bands("unbounded"))

    @property
    def sensitive(self) -> tuple:
        """(low, high) [rpm] of each band whose verdict rounding can flip."""
        return tuple((self._mid(a), self._mid(b)) for a, b in self.bands("sensitive"))

    @property
    def last_contact(self) -> SpeedEdge | None:
        down = [e for e in self.edges if e.below in TOUCHING and e.above == "free"]
        return down[-1] if down and self.contact[-1] == "free" else None

    @property
    def last_contact_rpm(self) -> float:
        """The speed above which the drill no longer touches the wall: the middle of :attr:`last_contact`; nan
        when it never touches it over the sweep, the top speed when it still does there."""
        if self.last_contact is not None:
            return self.last_contact.rpm
        return math.nan if all(c == "free" for c in self.contact) else float(self.rpm[-1])

    @property
    def sensitive_zone(self) -> tuple | None:
        """(first edge into, last edge out of) a sensitive band: the speed range in which a verdict depends on
        rounding (bands of other classes may lie inside it); None when there is none."""
        bands = self.bands("sensitive")
        return (bands[0][0], bands[-1][1]) if bands else None

    def resolved_bands(self, cls: str) -> tuple:
        """The bands of ``cls`` except those inside the sensitive zone that hold no swept speed: bisection found
        them between two cells, among the interleaved classes of a sensitive range, narrower than the grid."""
        zone = self.sensitive_zone
        if zone is None:
            return self.bands(cls)
        z0, z1 = self._mid(zone[0]), self._mid(zone[1])
        out = []
        for a, b in self.bands(cls):
            lo, hi = self._mid(a), self._mid(b)
            inside = z0 <= lo and hi <= z1
            if not inside or np.any((self.rpm >= lo) & (self.rpm <= hi)):
                out.append((a, b))
        return tuple(out)

    @staticmethod
    def _show(x) -> str:
        return x.line() if isinstance(x, SpeedEdge) else f"{x:z.0f}"

    @property
    def sensitive_cells(self) -> tuple | None:
        """(low, high) [rpm]: the swept speeds that enclose the sensitive zone. Its own edges are fuzzy - the
        amplification of a perturbation rises through the limit irregularly near a whirl boundary, so a bisected
        edge can move by a bracket with the arithmetic - while the cells around it are what the sweep resolves."""
        zone = self.sensitive_zone
        if zone is None:
            return None
        lo = self.rpm[self.rpm <= (zone[0].lo if isinstance(zone[0], SpeedEdge) else zone[0])]
        hi = self.rpm[self.rpm >= (zone[1].hi if isinstance(zone[1], SpeedEdge) else zone[1])]
        return float(lo.max()), float(hi.min())

    def band_text(self, cls: str) -> str:
        """The resolved bands of ``cls`` (:meth:`resolved_bands`) as ``2620±130-3450±130, (3974..5734)-19110±130,
        ...`` ('none'; an edge to a sensitive band by its enclosing speeds: :meth:`_edge_text`); for
        'sensitive', the swept speeds enclosing the sensitive zone, ``within 5748-17351``."""
        if cls == "sensitive":
            cells = self.sensitive_cells
            return "none" if cells is None else f"within {cells[0]:z.0f}-{cells[1]:z.0f}"
        return ", ".join(f"{self._edge_text(a)}-{self._edge_text(b)}" for a, b in self.resolved_bands(cls)) or "none"

    def _edge_text(self, x) -> str:
        """One end of a band: a bisected edge as its bracket (``2620±130``), except an edge to a sensitive band,
        which moves with the arithmetic (see :attr:`sensitive_cells`): it is printed as the two swept speeds
        enclosing it, ``(3974..5734)``, what the sweep resolves; an end of the sweep as its speed."""
        if isinstance(x, SpeedEdge) and "sensitive" in (x.below, x.above):
            lo, hi = self.rpm[self.rpm <= x.lo], self.rpm[self.rpm >= x.hi]
            return f"({lo.max():z.0f}..{hi.min():z.0f})"
        return self._show(x)

    def last_contact_text(self) -> str:
        """The last contact edge as its bracket, 'never', or '>= top speed'."""
        if self.last_contact is not None:
            return self.last_contact.line()
        return "never" if all(c == "free" for c in self.contact) else f">= {self.rpm[-1]:z.0f}"

    @property
    def bounds(self) -> np.ndarray:
        """The edges' middles [rpm], increasing."""
        return np.array([e.rpm for e in self.edges])

    @property
    def widths(self) -> np.ndarray:
        """The edges' final brackets hi - lo [rpm]."""
        return np.array([e.hi - e.lo for e in self.edges])

    def class_at(self, N: float) -> str:
        """The contact class at speed ``N`` [rpm]: the class above the last edge below N (the first cell's
        below all edges); 'boundary' within an edge's final bracket (the sweep cannot tell)."""
        if any(e.lo <= N <= e.hi for e in self.edges):
            return "boundary"
        below = [e for e in self.edges if e.hi < N]
        return below[-1].above if below else self.contact[0]

    @property
    def unbounded_window(self) -> tuple | None:
        """(low, high) [rpm] of the widest unbounded band; None when there is none."""
        w = self.unbounded
        return max(w, key=lambda b: b[1] - b[0]) if w else None

    def between(self, lo: float, hi: float = np.inf) -> np.ndarray:
        """Mask of the cells with lo <= rpm <= hi."""
        return (self.rpm >= lo) & (self.rpm <= hi)

    def to_record(self) -> dict:
        """The unbounded and sensitive windows, the last contact speed and every edge (what ch10 records)."""
        return {
            "unbounded_rpm": [list(w) for w in self.unbounded],
            "sensitive_rpm": [list(w) for w in self.sensitive],
            "last_contact_rpm": self.last_contact_rpm,
            "edges": [e.to_record() for e in self.edges],
        }

    def plot(self, ax=None, y: float = 0.0, height: float = 0.8):
        """The classes along the speed axis as one bar at ``y`` on ``ax`` (log speed; colours of
        :data:`CONTACT_COLORS`, sensitive bands hatched), each edge's bracket drawn."""
        ax = axes_or_new(ax)
        pts = [float(self.rpm[0])] + [e.rpm for e in self.edges] + [float(self.rpm[-1])]
        classes = [self.contact[0]] + [e.above for e in self.edges]
        for a, b, c in zip(pts[:-1], pts[1:], classes):
            col = CONTACT_COLORS[CONTACT_CLASSES.index(c)]
            ax.barh(y, b - a, left=a, height=height, color=col, hatch="///" if c == "sensitive" else None, lw=0)
        for e in self.edges:
            ax.plot([e.lo, e.hi], [y, y], color="k", lw=1.2)
        ax.set_xscale("log")
        return ax


def speed_row(ds, **at) -> SpeedRegimes:
    """The :class:`SpeedRegimes` of a :func:`~drillcore.regimes.sweep` dataset along its rpm axis: the whole
    sweep when rpm is its only dimension, else the row nearest ``at`` (e.g. force=1.0), with the contact-class
    edges bisected along rpm on it."""
    r = ds.sel(**at, method="nearest") if at else ds
    keep = (ds.boundary_axis.values == "rpm") & (ds.boundary_field.values == "contact")
    for k in at:
        keep &= ds[f"boundary_{k}"].values == float(r[k])
    columns = (ds[f"boundary_{k}"].values[keep] for k in ("rpm", "lo", "hi", "low", "high"))
    edges = [SpeedEdge(float(x), float(lo), float(hi), str(a), str(b)) for x, lo, hi, a, b in zip(*columns)]
    return SpeedRegimes(
        r.rpm.values,
        tuple(str(c) for c in r.contact.values),
        r.lobes.values,
        tuple(sorted(edges, key=lambda e: e.rpm)),
    )


#: the row of a map nearest ``at`` (e.g. ``map_row(ds, force=1.0)``): :func:`speed_row`
map_row = speed_row
