"""The ch10 study of the real section, part 1: one drill (:class:`~drillcore.params.Drill`) -> its sections
compared with the thesis's strip (:func:`compare_sections`, section 2.3) and the four measured torsional
stiffnesses of section 5.2 predicted from the section under the three pre-twist models
(:func:`compare_torsion_tests`). Each result prints its table, records itself and draws its figure."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics.axes import axes_row_or_new
from ..params import GPA, MM, THESIS_DRILL, Drill
from ..torsion import measured_kt, power_law_fit, rect_torsion_constant, strip_torsional_stiffness
from .downstream import SectionDrill, section_drill
from .geometry import DIN338_FLUTE_LENGTH_MM, FLUTES
from .stiffness import PRETWIST_MODELS, KtTable, predict_torsion_tests

__all__ = ["SectionComparison", "compare_sections", "KtComparison", "compare_torsion_tests"]


@dataclass(frozen=True)
class SectionComparison:
    """The strip and the flute forms of one drill (:func:`compare_sections`); ``base`` is the drill they share
    (geometry and material)."""

    base: Drill
    drills: tuple  #: SectionDrill, the strip first
    J_strip: float  #: the strip's torsion constant (the rectangle's series) [m^4]

    @property
    def names(self) -> tuple:
        return tuple(d.section for d in self.drills)

    @property
    def flutes(self) -> tuple:
        return self.names[1:]

    @property
    def strip(self) -> Drill:
        return self.drills[0].drill

    def drill(self, section: str) -> SectionDrill:
        return self.drills[self.names.index(section)]

    def properties(self, section: str) -> dict:
        """Area, principal second moments, J, principal angle and mass per length of one section (SI, deg)."""
        v = self.drill(section)
        p = v.properties
        A, J, ang = (
            (self.strip.area, self.J_strip, 0.0) if p is None else (p.area, p.J, math.degrees(p.principal_angle))
        )
        return {
            "area_m2": A,
            "I_min_m4": v.drill.Izz,
            "I_max_m4": v.drill.Iyy,
            "J_m4": J,
            "principal_angle_deg": ang,
            "mass_per_length_kg_per_m": v.mass_per_length,
            "mesh_elements": 0 if p is None else p.n_elements,
        }

    def to_record(self) -> dict:
        return {s: self.properties(s) for s in self.names}

    def table(self) -> str:
        """The strip drill, the helix and the sections' properties against the strip's."""
        p, strip = self.base, self.strip
        lines = [
            strip.describe(),
            f"helix angle psi = {math.degrees(p.helix_angle):z.2f} deg, point angle {math.degrees(p.point_angle):z.1f} deg, "
            f"G = {p.G / GPA:z.3f} GPa",
            f"{'section':<13s} {'A [mm^2]':>9s} {'I_min [m^4]':>12s} {'I_max [m^4]':>12s} {'J [m^4]':>11s} "
            f"{'axis [deg]':>10s} {'I_min/strip':>11s} {'I_max/strip':>11s} {'J/strip':>8s} {'m [kg/m]':>9s}",
        ]
        for s in self.names:
            v, d = self.properties(s), self.drill(s).drill
            A, J = v["area_m2"], v["J_m4"]
            lines.append(
                f"{s:<13s} {A / MM**2:z9.3f} {d.Izz:z12.4e} {d.Iyy:z12.4e} {J:z11.4e} {v['principal_angle_deg']:z10.2f} "
                f"{d.Izz / strip.Izz:z11.2f} {d.Iyy / strip.Iyy:z11.3f} {J / self.J_strip:z8.2f} "
                f"{v['mass_per_length_kg_per_m']:z9.4f}"
            )
        lines.append(
            "strip: I from section 2.3 (thesis) at 13 x 2 mm, else D b^3/12, b D^3/12; J the rectangle's series; "
            "sections: finite elements, quadratic triangles (the element counts are in the record)"
        )
        return "\n".join(lines)

    def plot_sections(self, axs=None):
        """One panel per section [mm]: the strip (its axes and the drill's circle) and each flute form
        (:meth:`SectionProperties.plot`), titled with I_min, I_max and J."""
        axs = axes_row_or_new(axs, len(self.names))
        R, w = self.base.diameter / MM / 2, self.base.web / MM / 2
        for ax, s in zip(axs, self.names):
            if s == "strip":
                ax.fill([-R, R, R, -R], [-w, -w, w, w], color="0.75", ec="k", lw=0.8)
                ax.plot([-1.1 * R, 1.1 * R], [0, 0], "-", color="C3", lw=1)
                ax.plot([0, 0], [-1.1 * R, 1.1 * R], "--", color="C3", lw=1)
                t = np.linspace(0, 2 * np.pi, 181)
                ax.plot(R * np.cos(t), R * np.sin(t), ":", color="0.4", lw=0.8)
                ax.set_aspect("equal")
                ax.set_xlabel("x along the lips [mm]")
            else:
                self.drill(s).properties.plot(ax=ax)
            v = self.properties(s)
            ax.set_title(
                f"{s}: I_min {v['I_min_m4']:z.3g}, I_max {v['I_max_m4']:z.3g},\nJ {v['J_m4']:z.3g} m^4", fontsize=8
            )
            ax.set_xlim(-1.25 * R, 1.25 * R)
            ax.set_ylim(-1.25 * R, 1.25 * R)
        return axs


def compare_sections(drill: Drill = THESIS_DRILL, flutes=FLUTES) -> SectionComparison:
    """The strip and each of ``flutes`` as sections of ``drill`` (:func:`section_drill`), with the strip's J."""
    drills = tuple(section_drill(s, drill) for s in ("strip", *flutes))
    strip = drills[0].drill
    return SectionComparison(drill, drills, rect_torsion_constant(strip.diameter, strip.web))


@dataclass(frozen=True)
class KtComparison:
    """Predicted against measured K_t of the four tested drills (section 5.2) under the three pre-twist models
    (:func:`compare_torsion_tests`): ``small_twist`` (the upper end of the bracket), ``helical`` (the lower end),
    ``none`` (G J / L); ``test_length_13mm`` [mm] and ``nu`` for the 13 x 2 mm strip's own prediction."""

    small_twist: KtTable
    helical: KtTable
    none: KtTable
    flutes: tuple
    test_length_13mm: float
    nu: float

    def strip_13mm(self, pretwist: str = "small-twist") -> float:
        """(G J + pre-twist gain) / L [N m/rad] of the thesis's 13 x 2 mm strip at the 13 mm test length."""
        return strip_torsional_stiffness(THESIS_DRILL.replace(length=self.test_length_13mm * MM), self.nu, pretwist)

    def strip_ratios(self) -> list:
        """The strip's prediction / the measured 13 mm K_t under each of PRETWIST_MODELS."""
        return [self.strip_13mm(m) / measured_kt(13.0) for m in PRETWIST_MODELS]

    def ratios(self) -> list:
        """Predicted / measured of every drill and flute form, small-twist then helical-fibre."""
        return [r.ratio for r in self.small_twist.rows] + [r.ratio for r in self.helical.rows]

    def measured_exponent(self) -> float:
        rows = self.small_twist.for_flute(self.flutes[0])
        return power_law_fit([r.diameter_mm for r in rows], [r.kt_measured for r in rows]).exponent

    def exponents(self) -> dict:
        """n of K_t ~ D^n: measured and predicted (small-twist) per flute form."""
        return {"measured": self.measured_exponent(), **{s: self.small_twist.exponent(s) for s in self.flutes}}

    def rows(self) -> list:
        """One dict per drill and flute form: J, K_t under each model, measured, ratios."""
        out = []
        for r, r_lo, r_sv in zip(self.small_twist.rows, self.helical.rows, self.none.rows):
            out.append(
                {
                    "diameter_mm": r.diameter_mm,
                    "flute": r.flute,
                    "test_length_mm": r.test_length_mm,
                    "J_m4": r.J,
                    "kt_none": r_sv.kt_predicted,
                    "kt_helical": r_lo.kt_predicted,
                    "kt_small_twist": r.kt_predicted,
                    "kt_measured": r.kt_measured,
                    "ratio": r.ratio,
                    "ratio_helical": r_lo.ratio,
                }
            )
        return out

    def to_record(self) -> dict:
        """{"kt_table", "kt_exponents", "kt_strip_13mm"}: the three record entries."""
        return {"kt_table": self.rows(), "kt_exponents": self.exponents(), "kt_strip_13mm": self.strip_13mm()}

    def table(self) -> str:
        lines = [
            f"{'D [mm]':>6s} {'flute':<13s} {'L [mm]':>6s} {'J [m^4]':>11s} {'GJ/L':>8s} {'helical':>8s} "
            f"{'small-tw':>8s} {'measured':>8s} {'ratio':>6s} {'bracket':>13s} {'L match':>8s}"
        ]
        for r, r_lo, r_sv in zip(self.small_twist.rows, self.helical.rows, self.none.rows):
            lines.append(
                f"{r.diameter_mm:z6.1f} {r.flute:<13s} {r.test_length_mm:z6.1f} {r.J:z11.4e} {r_sv.kt_predicted:z8.2f} "
                f"{r_lo.kt_predicted:z8.2f} {r.kt_predicted:z8.2f} {r.kt_measured:z8.2f} {r.ratio:z6.3f} "
                f"{r_lo.ratio:z6.3f}-{r.ratio:z5.3f} {r.matching_length_mm:z8.1f}"
            )
        lines.append(
            f"D-scaling K_t ~ D^n: measured n = {self.measured_exponent():z.3f}; predicted "
            + ", ".join(f"{s} n = {self.small_twist.exponent(s):z.3f}" for s in self.flutes)
            + " (uniform section at fixed web/D: 4 - 1 = 3 with L ~ D)"
        )
        k, m = self.strip_13mm(), measured_kt(13.0)
        lines.append(
            f"the 13 x 2 mm strip at L = {self.test_length_13mm:z.0f} mm: (G J + small-twist gain)/L = {k:z.2f} "
            f"N m/rad, {k / m:z.3f} of the measured {m:z.2f}"
        )
        return "\n".join(lines)

    def plot(self, axs=None):
        """Left: K_t of the four drills, measured (black squares) and predicted (bars: the pre-twist bracket; open
        dots: G J / L). Right: predicted / measured (small-twist) against the test length, K_t ~ 1 / L (black
        ticks: the lengths used)."""
        axs = axes_row_or_new(axs, 2)
        Ls = np.linspace(60.0, 150.0, 91)
        for j, s in enumerate(self.flutes):
            rows = [
                (r, q, z) for r, q, z in zip(self.small_twist.rows, self.helical.rows, self.none.rows) if r.flute == s
            ]
            Ds = np.array([r.diameter_mm for r, _, _ in rows]) + (j - 0.5) * 0.12
            axs[0].vlines(
                Ds,
                [q.kt_predicted for _, q, _ in rows],
                [r.kt_predicted for r, _, _ in rows],
                color=f"C{j}",
                lw=4,
                label=f"{s}: pre-twist bracket",
            )
            axs[0].plot(Ds, [z.kt_predicted for _, _, z in rows], "o", color=f"C{j}", mfc="none", label=f"{s}: G J / L")
            for r, _, _ in rows:
                axs[1].plot(
                    Ls,
                    [r.at_length(L) / r.kt_measured for L in Ls],
                    color=f"C{j}",
                    lw=0.9,
                    label=s if r.diameter_mm == 13.0 else None,
                )
                axs[1].plot(r.test_length_mm, r.ratio, "|", color="k", ms=8)
        main = self.small_twist.for_flute(self.flutes[0])
        axs[0].plot([r.diameter_mm for r in main], [r.kt_measured for r in main], "ks", label="measured (section 5.2)")
        axs[0].set_xlabel("D [mm]")
        axs[0].set_ylabel("K_t [N m/rad]")
        axs[0].legend(fontsize=7, loc="upper left")
        axs[1].axhline(1.0, color="0.4", lw=0.7)
        axs[1].set_xlabel("test length L [mm]")
        axs[1].set_ylabel("predicted / measured (small-twist)")
        axs[1].legend(fontsize=7)
        return axs


def compare_torsion_tests(drill: Drill = THESIS_DRILL, flutes=FLUTES, test_length_mm=None) -> KtComparison:
    """:func:`predict_torsion_tests` of ``flutes`` with the web ratio, helix angle, point angle, E and nu of
    ``drill`` under each of PRETWIST_MODELS; ``test_length_mm`` None: the DIN 338 flute lengths."""
    p = drill
    tables = {m: predict_torsion_tests(p, flutes, test_length_mm, m) for m in PRETWIST_MODELS}
    L13 = DIN338_FLUTE_LENGTH_MM[13.0] if test_length_mm is None else test_length_mm
    return KtComparison(
        tables["small-twist"], tables["helical-fibre"], tables["none"], tuple(flutes), float(L13), float(p.material.nu)
    )
