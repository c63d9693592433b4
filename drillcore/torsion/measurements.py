"""The torsion tests of chapter 5 (section 5.2, eqs 5.1-5.4, figures 5.5-5.12) and the fits on them.

:data:`TORSION_TESTS` holds the eight measured torque-twist slopes [Nm/deg] (the thesis's only published
test data; the raw readings are not given). :func:`slope_to_stiffness` converts them to Nm/rad,
:func:`direction_difference` / :func:`direction_differences` recompute the cutting/opposite differences on
a stated base, and :func:`power_law_fit` / :func:`diameter_law` fit K_t ~ D^n (beyond the thesis).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

from ..numerics.axes import axes_or_new
from ..params import MM

__all__ = [
    "TorsionTest",
    "TORSION_TESTS",
    "DIFFERENCE_BASES",
    "slope_to_stiffness",
    "measured_test",
    "measured_kt",
    "tests_table",
    "tested_diameters_mm",
    "direction_difference",
    "DirectionDifferences",
    "direction_differences",
    "PowerLawFit",
    "power_law_fit",
    "DiameterLaw",
    "diameter_law",
]


@dataclass(frozen=True)
class TorsionTest:
    """One torque-twist test of section 5.2: drill diameter, twist direction, measured slope."""

    diameter_mm: float
    direction: str  #: "cutting" or "opposite"
    slope_Nm_per_deg: float  #: slope of the torque v/s twist plot (the measured datum)
    equation: str  #: where the thesis reports it
    number_id: str  #: its id in numbers.tsv (reference for checks)
    figure: str = ""  #: the thesis figure of its torque-twist plot (5.5-5.12)

    @property
    def stiffness(self) -> float:
        """K_t [Nm/rad] = slope x 180/pi."""
        return float(slope_to_stiffness(self.slope_Nm_per_deg))

    def to_record(self) -> dict:
        return {
            "diameter_mm": self.diameter_mm,
            "direction": self.direction,
            "slope_Nm_per_deg": self.slope_Nm_per_deg,
            "stiffness_Nm_rad": self.stiffness,
            "equation": self.equation,
        }

    @property
    def diameter(self) -> float:
        """D [m]."""
        return self.diameter_mm * MM

    @property
    def other(self) -> TorsionTest:
        """The same drill's test in the other direction."""
        return measured_test(self.diameter_mm, "opposite" if self.direction == "cutting" else "cutting")

    def plot_torque_twist(self, ax=None, torque_max: float = 10.0) -> None:
        """Figures 5.5-5.12 reconstructed: the line T = slope x theta over 0..``torque_max`` [N m] (twist in
        degrees), the other direction's line thin and dashed (the raw readings are not published)."""
        ax = axes_or_new(ax)
        T_line = np.linspace(0.0, torque_max, 51)
        other = self.other
        ax.plot(
            T_line / self.slope_Nm_per_deg,
            T_line,
            color="tab:blue",
            label=f"{self.direction} direction: {self.slope_Nm_per_deg:z.4f} Nm/deg = {self.stiffness:z.3f} Nm/rad",
        )
        ax.plot(
            T_line / other.slope_Nm_per_deg,
            T_line,
            color="0.6",
            lw=0.8,
            ls="--",
            label=f"{other.direction} direction (for comparison): {other.slope_Nm_per_deg:z.4f} Nm/deg",
        )
        ax.set_xlabel("twist angle θ [deg]")
        ax.set_ylabel("torque T [Nm]")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.text(
            0.98,
            0.04,
            f"D = {self.diameter_mm:z.1f} mm, eq {self.equation}\nline over 0–{torque_max:zg} Nm (stated range)",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontsize=8,
            color="0.3",
        )
        ax.legend(loc="upper left", fontsize=7.5)


#: The eight measured slopes of section 5.2 (eqs 5.1-5.4). These are the thesis's
#: experimental *data* (inputs, like E = 210 GPa): every stiffness, difference and
#: fit of chapters 5 and 6 is computed from them. The tests check this table
#: against numbers.tsv so a typo here cannot pass.
TORSION_TESTS = (
    TorsionTest(10.5, "cutting", 2.7579, "5.1", "5.1a", "5.5"),
    TorsionTest(10.5, "opposite", 2.8339, "5.1", "5.1b", "5.6"),
    TorsionTest(11.0, "cutting", 3.8205, "5.2", "5.2a", "5.7"),
    TorsionTest(11.0, "opposite", 3.8439, "5.2", "5.2b", "5.8"),
    TorsionTest(12.0, "cutting", 4.3138, "5.3", "5.3a", "5.9"),
    TorsionTest(12.0, "opposite", 4.3428, "5.3", "5.3b", "5.10"),
    TorsionTest(13.0, "cutting", 5.6992, "5.4", "5.4a", "5.11"),
    TorsionTest(13.0, "opposite", 5.5840, "5.4", "5.4b", "5.12"),
)

DIFFERENCE_BASES = ("cutting", "opposite", "mean")


def slope_to_stiffness(slope_Nm_per_deg):
    """Nm/deg -> Nm/rad: K = slope x 180 / pi (eqs 5.1-5.4, 4.42). Works on arrays."""
    return np.asarray(slope_Nm_per_deg, dtype=float) * (180.0 / np.pi)


def measured_test(diameter_mm: float, direction: str = "cutting") -> TorsionTest:
    """The test of section 5.2 for ``diameter_mm`` (10.5, 11, 12, 13) and ``direction``."""
    if direction not in ("cutting", "opposite"):
        raise ValueError(f"direction must be 'cutting' or 'opposite', got {direction!r}")
    for t in TORSION_TESTS:
        if math.isclose(t.diameter_mm, float(diameter_mm)) and t.direction == direction:
            return t
    have = sorted({t.diameter_mm for t in TORSION_TESTS})
    raise ValueError(f"diameter_mm must be one of the tested drills {have}, got {diameter_mm!r}")


def measured_kt(diameter_mm: float = 13.0, direction: str = "cutting") -> float:
    """Measured torsional stiffness [Nm/rad] of a tested drill (13 mm cutting: eq 5.4, used in ch. 4 and 6)."""
    return measured_test(diameter_mm, direction).stiffness


def direction_difference(k_cutting, k_opposite, base: str = "cutting"):
    """Percentage difference (K_opposite - K_cutting) / K_base x 100.

    ``base`` is "cutting" (the reading that reproduces the thesis's +2.76, +0.61,
    +0.67 %), "opposite", or "mean" (the average of the two).
    """
    if base not in DIFFERENCE_BASES:
        raise ValueError(f"base must be one of {DIFFERENCE_BASES}, got {base!r}")
    kc = np.asarray(k_cutting, dtype=float)
    ko = np.asarray(k_opposite, dtype=float)
    ref = {"cutting": kc, "opposite": ko, "mean": 0.5 * (kc + ko)}[base]
    return 100.0 * (ko - kc) / ref


@dataclass(frozen=True)
class PowerLawFit:
    """K = c D^n fitted by least squares on log K vs log D."""

    exponent: float  #: n
    exponent_se: float  #: standard error of n
    ci: tuple  #: (low, high) confidence interval of n
    confidence: float
    prefactor: float  #: c, in the units of K over the units of D^n
    dof: int  #: residual degrees of freedom
    residual_std: float  #: standard deviation of the log residuals

    def predict(self, D):
        return self.prefactor * np.asarray(D, dtype=float) ** self.exponent

    def to_record(self) -> dict:
        return {
            "exponent": self.exponent,
            "se": self.exponent_se,
            "ci": list(self.ci),
            "dof": self.dof,
            "prefactor": self.prefactor,
            "t_vs_4": self.t_statistic(4.0),
        }

    def t_statistic(self, n0: float) -> float:
        """(n - n0) / se: how many standard errors the fit lies from exponent ``n0``."""
        return (self.exponent - n0) / self.exponent_se


def power_law_fit(D, K, confidence: float = 0.95) -> PowerLawFit:
    """Fit K = c D^n (ordinary least squares in log-log) with a Student-t interval on n.

    Beyond the thesis: geometrically similar sections of equal length give n = 4.
    Pass one value per drill (e.g. the mean of the two directions) for a drill-level
    uncertainty: the two directions of one drill are not independent replicates of
    the diameter effect.
    """
    D = np.asarray(D, dtype=float)
    K = np.asarray(K, dtype=float)
    if D.shape != K.shape or D.ndim != 1 or D.size < 3:
        raise ValueError("D and K must be 1-d arrays of equal length >= 3")
    if np.any(~np.isfinite(D)) or np.any(D <= 0) or np.any(~np.isfinite(K)) or np.any(K <= 0):
        raise ValueError("D and K must be finite and positive")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must satisfy 0 < confidence < 1, got {confidence!r}")
    if np.unique(D).size < 2:
        raise ValueError("D needs at least two distinct diameters")
    r = stats.linregress(np.log(D), np.log(K))
    dof = D.size - 2
    q = stats.t.ppf(0.5 + confidence / 2.0, dof)
    resid = np.log(K) - (r.intercept + r.slope * np.log(D))
    return PowerLawFit(
        float(r.slope),
        float(r.stderr),
        (float(r.slope - q * r.stderr), float(r.slope + q * r.stderr)),
        float(confidence),
        float(math.exp(r.intercept)),
        int(dof),
        float(np.sqrt(np.sum(resid**2) / dof)) if dof > 0 else 0.0,
    )


def tests_table() -> str:
    """The eight tests: diameter, direction, measured slope [Nm/deg], K_t [Nm/rad], equation."""
    rows = [f"{'D [mm]':>6s} {'direction':>9s} {'slope [Nm/deg]':>15s} {'K_t [Nm/rad]':>13s}  eq"]
    rows += [
        f"{t.diameter_mm:z6.1f} {t.direction:>9s} {t.slope_Nm_per_deg:z15.4f} {t.stiffness:z13.4f}  {t.equation}"
        for t in TORSION_TESTS
    ]
    return "\n".join(rows)


def tested_diameters_mm() -> list[float]:
    """The four tested drills' diameters [mm], ascending."""
    return sorted({t.diameter_mm for t in TORSION_TESTS})


@dataclass(frozen=True)
class DirectionDifferences:
    """The cutting/opposite stiffnesses of the four drills and their percentage differences (section 5.2)."""

    diameters_mm: tuple  #: the tested drills, ascending
    k_cutting: np.ndarray  #: K_t, cutting direction [Nm/rad]
    k_opposite: np.ndarray  #: K_t, opposite direction [Nm/rad]

    def percent(self, base: str = "cutting") -> np.ndarray:
        """(K_opposite - K_cutting) / K_base x 100 per drill (:func:`direction_difference`)."""
        return direction_difference(self.k_cutting, self.k_opposite, base)

    @property
    def largest(self) -> float:
        """The largest |difference| [%] on any base."""
        return max(float(np.max(np.abs(self.percent(b)))) for b in DIFFERENCE_BASES)

    def number_ids(self) -> list[str]:
        """numbers.tsv id of each drill's opposite-direction test (where the thesis states the difference)."""
        return [measured_test(d, "opposite").number_id for d in self.diameters_mm]

    def table(self, stated=None) -> str:
        """The differences on every base, one row per drill, with the thesis's stated value when given."""
        rows = [f"{'D [mm]':>6s} " + " ".join(f"{'base ' + b:>14s}" for b in DIFFERENCE_BASES) + "   thesis"]
        diffs = {b: self.percent(b) for b in DIFFERENCE_BASES}
        for i, d in enumerate(self.diameters_mm):
            ref = "" if stated is None else f"   {stated[i]:+z.2f}%"
            rows.append(f"{d:z6.1f} " + " ".join(f"{diffs[b][i]:+z13.3f}%" for b in DIFFERENCE_BASES) + ref)
        return "\n".join(rows)

    def to_record(self) -> dict:
        """{base: {"<D>mm": difference [%]}} for every base."""
        keys = [f"{d:zg}mm" for d in self.diameters_mm]
        return {b: dict(zip(keys, self.percent(b).tolist())) for b in DIFFERENCE_BASES}


def direction_differences() -> DirectionDifferences:
    """The measured stiffnesses of the four drills in both directions (eqs 5.1-5.4)."""
    diams = tested_diameters_mm()
    kc = np.array([measured_kt(d, "cutting") for d in diams])
    ko = np.array([measured_kt(d, "opposite") for d in diams])
    return DirectionDifferences(tuple(diams), kc, ko)


@dataclass(frozen=True)
class DiameterLaw:
    """K_t = c D^n fitted to the tests two ways (beyond the thesis): all eight tests, and one value per drill
    (the mean of its two directions: the two directions of one drill are not independent replicates of the
    diameter effect). Geometrically similar sections of equal length would give n = 4."""

    tests: DirectionDifferences
    all_tests: PowerLawFit  #: the eight tests (6 degrees of freedom)
    per_drill: PowerLawFit  #: the four drill means (2 degrees of freedom)

    @property
    def diameters(self) -> np.ndarray:
        """The drills' D [m]."""
        return np.array(self.tests.diameters_mm) * MM

    @property
    def k_drill(self) -> np.ndarray:
        """Mean of the two directions per drill [Nm/rad]."""
        return 0.5 * (self.tests.k_cutting + self.tests.k_opposite)

    @property
    def centre(self) -> tuple[float, float]:
        """Geometric means (D [m], K [Nm/rad]) of the drills: the pivot of the exponent band and of D^4."""
        return math.exp(np.mean(np.log(self.diameters))), math.exp(np.mean(np.log(self.k_drill)))

    def band(self, D) -> list:
        """K at ``D`` [m] with the per-drill exponent at the two ends of its interval (through :attr:`centre`)."""
        gm, Km = self.centre
        return sorted(Km * (D / gm) ** n for n in self.per_drill.ci)

    def table(self) -> str:
        """One line per way of counting: n, se, interval, dof, (n - 4)/se, log-residual sd; and D^4 inside?"""
        pc = 100 * self.per_drill.confidence
        lines = [
            f"{name:<31s} n = {f.exponent:z.3f} ± {f.exponent_se:z.3f} (se), {pc:z.0f} % interval "
            f"[{f.ci[0]:z.2f}, {f.ci[1]:z.2f}], dof {f.dof}, (n - 4)/se = {f.t_statistic(4.0):+z.2f}, "
            f"log-residual sd {f.residual_std:z.3f}"
            for name, f in (("all eight tests", self.all_tests), ("per drill (mean of directions)", self.per_drill))
        ]
        f4, f8 = self.per_drill, self.all_tests
        lines.append(
            f"D^4 inside the per-drill interval: {f4.ci[0] <= 4.0 <= f4.ci[1]} "
            f"| inside the eight-test interval: {f8.ci[0] <= 4.0 <= f8.ci[1]}"
        )
        return "\n".join(lines)

    def to_record(self) -> dict:
        """{"fit_all": ..., "fit_per_drill": ...}: exponent, se, ci, dof, prefactor, t_vs_4 of each fit."""
        return {"fit_all": self.all_tests.to_record(), "fit_per_drill": self.per_drill.to_record()}

    def note(self) -> str:
        f = self.per_drill
        return (
            f"n = {f.exponent:z.2f}, {100 * f.confidence:z.0f} % interval [{f.ci[0]:z.2f}, {f.ci[1]:z.2f}] (per drill)"
        )

    def prediction(self, D: float) -> tuple[float, list, bool]:
        """(K_t of the per-drill fit at ``D`` [m], its exponent band, whether D lies within the tested range)."""
        D_drill = self.diameters
        return float(self.per_drill.predict(D)), self.band(D), bool(D_drill.min() <= D <= D_drill.max())

    def plot(self, ax=None) -> None:
        """Figure B5.1: the measured K_t of both directions against D (log-log), the per-drill fit, the
        exponent at the ends of its interval and the D^4 of similar sections."""
        ax = axes_or_new(ax)
        import matplotlib.ticker as mticker

        f = self.per_drill
        pc = 100 * f.confidence
        gm, Km = self.centre
        D_drill = self.diameters
        Dg = np.linspace(10.0, 13.5, 100) * MM
        ax.loglog(D_drill / MM, self.tests.k_cutting, "v", color="tab:blue", label="cutting direction (measured slope)")
        ax.loglog(D_drill / MM, self.tests.k_opposite, "^", color="tab:orange", label="opposite direction")
        ax.loglog(Dg / MM, f.predict(Dg), color="k", label=f"fit K = c Dⁿ, n = {f.exponent:z.2f}")
        for i, lim in enumerate(f.ci):
            ax.loglog(
                Dg / MM,
                Km * (Dg / gm) ** lim,
                ":",
                color="0.5",
                lw=0.8,
                label=f"exponent at the ends of its {pc:z.0f} % interval" if i == 0 else None,
            )
        ax.loglog(Dg / MM, Km * (Dg / gm) ** 4, "--", color="tab:red", label="D⁴ (similar sections, equal length)")
        ax.set_xlabel("drill diameter D [mm]")
        ax.set_ylabel("torsional stiffness K_t [Nm/rad]")
        for axis, ticks in ((ax.xaxis, [10.5, 11, 12, 13]), (ax.yaxis, [100, 150, 200, 250, 300, 400])):
            axis.set_major_locator(mticker.FixedLocator(ticks))
            axis.set_major_formatter(mticker.FormatStrFormatter("%g"))
            axis.set_minor_formatter(mticker.NullFormatter())
        ax.legend(loc="upper left", fontsize=7.5)


def diameter_law(confidence: float = 0.95) -> DiameterLaw:
    """Fit K_t = c D^n to the eight tests and to the four drill means (:class:`DiameterLaw`)."""
    tests = direction_differences()
    D_all = np.array([t.diameter for t in TORSION_TESTS])
    K_all = np.array([t.stiffness for t in TORSION_TESTS])
    fit8 = power_law_fit(D_all, K_all, confidence)
    D_drill = np.array(tests.diameters_mm) * MM
    fit4 = power_law_fit(D_drill, 0.5 * (tests.k_cutting + tests.k_opposite), confidence)
    return DiameterLaw(tests, fit8, fit4)
