"""The single-plane model beside the two-plane one: route checks, tip cases and the table of differences.

The single-plane model of chapters 2 and 3 is the two-plane model with the product term I_zy of the
inertia tensor dropped (eq 2.15 against the full tensor, eqs 2.3/2.4). The results here hold both
models' numbers for one drill; :class:`DifferenceTable` says where the single-plane model stands.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..modal import cantilever_beta_L
from ..modal import natural_frequencies as chapter3_frequencies
from ..numerics.printing import bound, pct
from ..numerics.records import fields_record
from ..params import Drill, require_positive
from ..static import tip_deflection
from .frames import require_drill
from .statics import tip_displacement
from .vibration import natural_frequencies

__all__ = [
    "AGREEMENT",
    "agreement",
    "pct",
    "first_crossing",
    "uniform_frequencies",
    "RouteCheck",
    "verify_routes",
    "TipCase",
    "TipCases",
    "tip_cases",
    "Difference",
    "DifferenceTable",
]

#: where the single-plane model stands, by |relative error|: within 1 %, within 10 %, or worse
AGREEMENT = ("within 1 %", "within 10 %", "worse than 10 %")


def agreement(rel: float) -> str:
    """Where the single-plane model stands: within 1 %, within 10 %, or worse (one of :data:`AGREEMENT`)."""
    a = abs(rel)
    return AGREEMENT[0] if a <= 0.01 else (AGREEMENT[1] if a <= 0.10 else AGREEMENT[2])


def first_crossing(x, y, level: float) -> float:
    """First x where |y| reaches ``level`` (linear interpolation in log-log), else nan (also when |y[0]| does)."""
    a = np.abs(y)
    i = np.nonzero(a >= level)[0]
    if i.size == 0 or i[0] == 0:
        return float("nan")
    j = i[0]
    t = (math.log(level) - math.log(a[j - 1])) / (math.log(a[j]) - math.log(a[j - 1]))
    return float(math.exp(math.log(x[j - 1]) + t * (math.log(x[j]) - math.log(x[j - 1]))))


def uniform_frequencies(drill: Drill, mass_per_length: float, I: float, n: int) -> np.ndarray:
    """First ``n`` (<= 3) frequencies [Hz] of the uniform clamped-free beam E I, m, L of ``drill``.

    f_n = (beta_n L)^2 sqrt(E I / (m L^4)) / (2 pi) with beta_n L from :func:`drillcore.modal.cantilever_beta_L`
    (the untwisted limits, and with I = sqrt(Izz Iyy) or 2 / (1/Izz + 1/Iyy) the many-turn limits).
    """
    bl = cantilever_beta_L(3)
    return bl[:n] ** 2 * np.sqrt(drill.E * I / (mass_per_length * drill.length**4)) / (2 * np.pi)


@dataclass(frozen=True)
class RouteCheck:
    """Every static and modal route of both models at one drill, and chapters 2 and 3 beside the switch.

    Tips [m] (along, across the load), frequencies [Hz]. ``tip_chapter2`` is
    :func:`drillcore.static.tip_deflection` (negative for a load along e1), ``f_chapter3``
    :func:`drillcore.modal.natural_frequencies`.
    """

    tip_quad: np.ndarray
    tip_bvp: np.ndarray
    tip_closed: np.ndarray
    tip_single: np.ndarray
    tip_chapter2: float
    f_fe: np.ndarray
    f_ritz: np.ndarray
    f_shoot: np.ndarray
    f_single_fe: np.ndarray
    f_chapter3: np.ndarray

    @property
    def static_errors(self) -> tuple[float, float]:
        """Largest relative deviation of solve_bvp and of the closed form from the quadrature."""
        u = self.tip_quad
        return np.abs(self.tip_bvp - u).max() / abs(u[0]), np.abs(self.tip_closed - u).max() / abs(u[0])

    @property
    def modal_errors(self) -> tuple[float, float, float]:
        """FE vs Ritz, shooting vs Ritz, the single-plane switch vs chapter 3 (largest relative deviations)."""
        return (
            np.abs(self.f_fe / self.f_ritz - 1).max(),
            np.abs(self.f_shoot / self.f_ritz[: self.f_shoot.size] - 1).max(),
            np.abs(self.f_single_fe / self.f_chapter3 - 1).max(),
        )

    @property
    def ok(self) -> bool:
        """The routes agree (1e-8, 1e-10 statics; 2e-5, 1e-8 modal) and the switch is chapters 2 and 3."""
        u1, ch2 = self.tip_single, self.tip_chapter2
        bvp, closed = self.static_errors
        fe, shoot, ch3 = self.modal_errors
        statics = bvp <= 1e-8 and closed <= 1e-10 and abs(u1[0] + ch2) <= 1e-12 * abs(ch2) and u1[1] == 0.0
        return bool(statics and fe < 2e-5 and shoot < 1e-8 and ch3 < 1e-5)

    @property
    def tip_error(self) -> float:
        """Relative error of the single-plane along-load tip deflection: delta_1 / delta_2 - 1."""
        return self.tip_single[0] / self.tip_quad[0] - 1

    @property
    def f1_error(self) -> float:
        """Relative error of the single-plane (chapter 3) first frequency: f_1 / f_2 - 1."""
        return self.f_chapter3[0] / self.f_ritz[0] - 1

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        u, u1, ch2 = self.tip_quad, self.tip_single, self.tip_chapter2
        bvp, closed = self.static_errors
        fe, shoot, ch3 = self.modal_errors
        f1, c3 = self.f_single_fe, self.f_chapter3
        return "\n".join(
            [
                f"two-plane tip displacement (along, across) [m]: quadrature {u[0]:z.8e}, {u[1]:z.8e}",
                f"  solve_bvp differs by {bound(bvp)}, closed form by {bound(closed)} (relative)",
                f"single-plane switch {u1[0]:z.8e} m, chapter 2 {ch2:z.8e} m: "
                f"difference {bound(abs(u1[0] + ch2) / abs(ch2))}, across {u1[1]:z.1e}",
                f"two-plane frequencies [Hz]  FE:    {'  '.join(f'{f:z10.4f}' for f in self.f_fe)}",
                f"                            Ritz:  {'  '.join(f'{f:z10.4f}' for f in self.f_ritz)}",
                f"                            shoot: {'  '.join(f'{f:z10.4f}' for f in self.f_shoot)}",
                f"single-plane switch [Hz]: {f1[0]:z.4f}, {f1[1]:z.4f};  chapter 3 (drillcore.modal): "
                f"{c3[0]:z.4f}, {c3[1]:z.4f}",
                f"FE vs Ritz {bound(fe)}, shooting vs Ritz {bound(shoot)}, switch vs chapter 3 {bound(ch3)}",
            ]
        )

    def to_record(self) -> dict:
        """{record key: value}: the two tips [m] and the frequencies [Hz] ch08 records."""
        return {
            "tip_two_plane_m": self.tip_quad,
            "tip_single_plane_m": self.tip_single,
            "frequencies_two_plane_Hz": self.f_ritz,
            "frequencies_two_plane_fe_Hz": self.f_fe,
            "frequencies_single_plane_Hz": self.f_chapter3,
        }

    def across_difference(self) -> tuple:
        """The (label, single, two, thesis, unit) row of the cross-load tip deflection."""
        return ("tip deflection across the load, Phi = 0", self.tip_single[1], self.tip_quad[1], None, "m")

    def frequency_differences(self) -> list[tuple]:
        """Rows of the second single-plane frequency against the two-plane f2 and f3."""
        c3, rz = self.f_chapter3, self.f_ritz
        return [
            ("second natural frequency (second sweep peak)", c3[1], rz[1], None, "Hz"),
            ("second bending family: single f2 vs two-plane f3", c3[1], rz[2], None, "Hz"),
        ]


def verify_routes(drill: Drill, mass_per_length: float, phase=0.0, force=1.0, n_modes=4) -> RouteCheck:
    """The three static routes and the single-plane switch at root phase ``phase`` (load ``force``), the three
    modal routes (``n_modes`` FE and Ritz frequencies, two by shooting) and the switch against chapter 3."""
    require_drill(drill)
    m = require_positive("mass_per_length", mass_per_length)
    return RouteCheck(
        tip_quad=tip_displacement(drill, phase, force),
        tip_bvp=tip_displacement(drill, phase, force, method="bvp"),
        tip_closed=tip_displacement(drill, phase, force, method="closed"),
        tip_single=tip_displacement(drill, phase, force, coupling=False),
        tip_chapter2=tip_deflection(drill, phase, force),
        f_fe=natural_frequencies(drill, m, n_modes),
        f_ritz=natural_frequencies(drill, m, n_modes, method="ritz"),
        f_shoot=natural_frequencies(drill, m, 2, method="shooting"),
        f_single_fe=natural_frequencies(drill, m, 2, phase, coupling=False),
        f_chapter3=chapter3_frequencies(drill, m, 2, phase),
    )


@dataclass(frozen=True)
class TipCase:
    """Both models' tip displacement [m] (along, across the load) at one root phase [deg]."""

    phase_deg: float
    single: np.ndarray
    two: np.ndarray

    def to_record(self) -> dict:
        return fields_record(self)

    def line(self) -> str:
        one, two = self.single, self.two
        return (
            f"      two-plane: along {two[0]:z.5e} m, across {two[1]:z.5e} m "
            f"(single-plane / two-plane = {one[0] / two[0]:z.4f})"
        )


@dataclass(frozen=True)
class TipCases:
    """:class:`TipCase` at several root phases (the thesis's figs 2.6-2.9: 0, 45, 90, 135 deg)."""

    cases: tuple

    def to_record(self) -> dict:
        return {
            "tip_cases_deg_single_two_m": {str(c.phase_deg): {"single": c.single, "two": c.two} for c in self.cases}
        }

    def differences(self, thesis_values) -> list[tuple]:
        """Rows of the along-load deflection, with the thesis's value (along the load, positive) of each case."""
        return [
            (f"tip deflection along the load, Phi = {c.phase_deg} deg", c.single[0], c.two[0], ref, "m")
            for c, ref in zip(self.cases, thesis_values)
        ]


def tip_cases(drill: Drill, phases_deg, force=1.0) -> TipCases:
    """Both models' tip displacement at each root phase in ``phases_deg`` [deg] (load along the reference)."""
    require_drill(drill)
    return TipCases(
        tuple(
            TipCase(
                ph,
                tip_displacement(drill, np.radians(ph), force, coupling=False),
                tip_displacement(drill, np.radians(ph), force),
            )
            for ph in phases_deg
        )
    )


@dataclass(frozen=True)
class Difference:
    """One quantity in both models: the single-plane model's error relative to the two-plane one."""

    quantity: str
    single_plane: float
    two_plane: float
    thesis: float | None = None
    unit: str = ""

    @property
    def rel_err(self) -> float:
        one, two = self.single_plane, self.two_plane
        return (one - two) / abs(two) if two != 0 else (0.0 if one == 0 else math.inf)

    @property
    def agreement(self) -> str:
        return agreement(self.rel_err)

    def line(self) -> str:
        ref = f"{self.thesis:z12.5g}" if self.thesis is not None else f"{'-':>12s}"
        err = pct(self.rel_err) if math.isfinite(self.rel_err) else "   -inf %"
        return (
            f"{self.quantity:<46s} {ref} {self.single_plane:z13.5g} {self.two_plane:z12.5g} {self.unit:>6s} "
            f"{err:>9s}  {self.agreement}"
        )

    def to_record(self) -> dict:
        return {
            "quantity": self.quantity,
            "single_plane": self.single_plane,
            "two_plane": self.two_plane,
            "thesis": self.thesis,
            "unit": self.unit,
            "rel_err": self.rel_err,
            "agreement": self.agreement,
        }


@dataclass(frozen=True)
class DifferenceTable:
    """Every compared quantity, in order; :meth:`of` builds it from (label, single, two, thesis, unit) rows."""

    rows: tuple

    @classmethod
    def of(cls, rows) -> DifferenceTable:
        return cls(tuple(r if isinstance(r, Difference) else Difference(*r) for r in rows))

    @property
    def counts(self) -> dict:
        """{agreement: number of rows} for each of :data:`AGREEMENT`."""
        return {c: sum(r.agreement == c for r in self.rows) for c in AGREEMENT}

    def table(self, thesis_label: str = "thesis") -> str:
        head = (
            f"{'quantity':<46s} {thesis_label:>12s} {'single-plane':>13s} {'two-plane':>12s} {'unit':>6s} "
            f"{'error':>9s}  where"
        )
        tail = "single-plane model: " + ", ".join(f"{n} {c}" for c, n in self.counts.items())
        return "\n".join([head, *(r.line() for r in self.rows), tail + f" (of {len(self.rows)})"])

    def to_record(self) -> dict:
        return {"differences": [r.to_record() for r in self.rows], "difference_counts": self.counts}
