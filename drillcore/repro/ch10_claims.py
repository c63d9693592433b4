"""Which thesis claims survive on the real section (ch10, notebooks/ch10_fluted_section): each claim evaluated
with the thesis's parameters (Table 4.1, the strip) and counted over the real-section cases (every flute form and
model), a :class:`~drillcore.repro.report.Claim` record each; and the papermill flags that run any chapter on a
fluted section.

Reproduction bookkeeping: the thesis's K_d (eq 4.43) and alpha (Table 4.1) come from numbers.tsv
(:func:`drillcore.repro.thesis.value`); :mod:`drillcore.fluted` does not import this module.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..params import MM, THESIS_DRILL, is_thesis_section
from . import thesis
from .report import Claim

__all__ = ["SurvivingClaim", "SurvivingClaims", "surviving_claims", "section_flags", "run_flags"]


@dataclass(frozen=True)
class SurvivingClaim:
    """A claim (``key``, the thesis ``section`` making it, ``text``): does it hold with the thesis's parameters,
    and in how many of ``n_cases`` real-section cases."""

    key: str
    section: str
    text: str
    thesis_parameters: bool
    real_section_cases: int
    n_cases: int

    def claim(self) -> Claim:
        """The :class:`~drillcore.repro.report.Claim`: it survives when it holds in every real-section case."""
        evidence = (
            f"with Table 4.1 / the strip {'holds' if self.thesis_parameters else 'fails'}; on the real section "
            f"{self.real_section_cases} of {self.n_cases} cases"
        )
        return Claim(self.key, self.section, self.text, evidence, self.real_section_cases == self.n_cases)

    def to_record(self) -> dict:
        return {
            "thesis_parameters": self.thesis_parameters,
            "real_section_cases": int(self.real_section_cases),
            "n_cases": int(self.n_cases),
        }


@dataclass(frozen=True)
class SurvivingClaims:
    """The claims (:func:`surviving_claims`) and the ratios behind them."""

    claims: tuple  #: SurvivingClaim, ...
    lobe_amplitude_ratio: tuple  #: (min, max) lobe amplitude of the fig 4.6 hole, real section / Table 4.1
    kt_ratios: tuple  #: predicted / measured K_t, four drills, both flutes, small-twist then helical-fibre
    strip_ratios: tuple  #: the 13 mm strip's K_t / measured under the three pre-twist models

    def table(self) -> str:
        """The ratios behind the claims (the claims themselves print as :class:`Claim` lines, :meth:`records`)."""
        a, k, s = self.lobe_amplitude_ratio, self.kt_ratios, self.strip_ratios
        return (
            f"lobe amplitude of the fig 4.6 hole on the real section / Table 4.1's: {a[0]:z.4f}-{a[1]:z.4f}\n"
            f"predicted / measured K_t, four drills, both flutes, pre-twist bracket: {min(k):z.3f}-{max(k):z.3f}; "
            f"the 13 mm strip: {min(s):z.3f} (G J/L) to {max(s):z.3f} (small-twist)"
        )

    def records(self) -> list[Claim]:
        """Each claim as a :class:`~drillcore.repro.report.Claim` (for :meth:`Record.claims`)."""
        return [c.claim() for c in self.claims]

    def to_record(self) -> dict:
        """{claim key: its counts} and the ratios behind them."""
        return {
            "claim_counts": {c.key: c.to_record() for c in self.claims},
            "lobe_amplitude_ratio": list(self.lobe_amplitude_ratio),
        }


def surviving_claims(holes, regimes, chapter4, kt) -> SurvivingClaims:
    """The thesis's claims on the holes (:class:`~drillcore.fluted.chapter4.OrbitHoles`, the set "Table 4.1" and
    one per section and model, at the orbit force and the largest force of the figs 4.6-4.29 sweep), the speed
    regimes (:class:`~drillcore.fluted.chapter4.SpeedRegimeTable`), chapter 4's parameters
    (:class:`~drillcore.fluted.chapter4.Chapter4Table`) and the torsion tests
    (:class:`~drillcore.fluted.study.KtComparison`)."""
    thesis_kd, thesis_alpha = thesis.value("4.43") / MM, thesis.value("T4.1-alpha")  # [N/m], []
    F0, F_max = holes.forces[0], holes.forces[-1]
    real = [c.name for c in chapter4.columns if c.section != "strip"]
    cols = [c for c in chapter4.columns if c.section != "strip"]
    hole = holes.metrics
    t41 = regimes.get("Table 4.1")
    amp = [hole(n, F0).lobe_amplitude_m / hole("Table 4.1", F0).lobe_amplitude_m for n in real]
    ratios, strip = kt.ratios(), kt.strip_ratios()
    n, nk = len(real), len(ratios)

    def window(g):
        return any(lo < 9000 and hi > 7000 for lo, hi in g.unbounded)

    claims = (
        SurvivingClaim(
            "10-three-lobes-fig-4.6",
            "4.6.1",
            "three-lobed hole at the fig 4.6 case (sections 4.6.1, 4.6.4)",
            hole("Table 4.1", F0).lobes == 3,
            sum(hole(c, F0).lobes == 3 for c in real),
            n,
        ),
        SurvivingClaim(
            "10-wall-contact-at-largest-force",
            "4.6.4",
            f"the drill reaches the wall at F = {F_max:zg} N (end of the figs 4.6-4.29 sweep)",
            hole("Table 4.1", F_max).contact_fraction > 0,
            sum(hole(c, F_max).contact_fraction > 0 for c in real),
            n,
        ),
        SurvivingClaim(
            "10-unbounded-window-7000-9000",
            "4.6.6",
            "an unbounded (whirl) window near 7000-9000 rpm at F = 1 N (our chapter 4, section 4.6.6)",
            window(t41),
            sum(window(regimes.get(c)) for c in real),
            n,
        ),
        SurvivingClaim(
            "10-no-contact-above-18000",
            "4.6.6.3",
            "no wall contact at 18000 rpm and above (section 4.6.6.3)",
            not t41.last_contact_rpm >= 18000,
            sum(not regimes.get(c).last_contact_rpm >= 18000 for c in real),
            n,
        ),
        SurvivingClaim(
            "10-Kd-within-10-percent",
            "4.5",
            f"K_d = {thesis_kd * MM:z.1f} N/mm within 10 % (eq 4.43)",
            True,
            sum(abs(c.lumped.Kd / thesis_kd - 1) < 0.1 for c in cols),
            n,
        ),
        SurvivingClaim(
            "10-alpha-within-10-percent",
            "4.5",
            f"alpha = {thesis_alpha:zg} within 10 % (Table 4.1)",
            True,
            sum(abs(c.lumped.alpha / thesis_alpha - 1) < 0.1 for c in cols),
            n,
        ),
        SurvivingClaim(
            "10-section-explains-Kt",
            "5.2",
            "(implied) the bending section explains the measured K_t (0.5-2)",
            min(strip) > 0.5 and max(strip) < 2,
            sum(0.5 < x < 2.0 for x in ratios),
            nk,
        ),
    )
    return SurvivingClaims(claims, (min(amp), max(amp)), tuple(ratios), tuple(strip))


def section_flags(sd) -> str:
    """The papermill flags that run any chapter notebook on the section of ``sd`` (a
    :class:`drillcore.fluted.SectionDrill`): ``-p Izz_m4 <I> -p Iyy_m4 <I> -p density_kg_per_m3 <rho>``, the last making
    the chapters' mass per length density D b equal to rho A; to five significant digits (the finite-element
    properties are converged in the mesh to about 1e-4)."""
    d = sd.drill
    return f"-p Izz_m4 {d.Izz:z.4e} -p Iyy_m4 {d.Iyy:z.4e} -p density_kg_per_m3 {sd.equivalent_density:z.5g}"


def run_flags(comparison) -> dict:
    """{flute: the papermill flags that run any chapter notebook on that section of ``comparison`` (a
    :class:`drillcore.fluted.SectionComparison`)}, with the geometry flags when the drill is not the thesis's
    13 x 2 mm, P = 56 mm."""
    p = comparison.base
    thesis_geometry = is_thesis_section(p.diameter, p.web) and abs(p.pitch / THESIS_DRILL.pitch - 1.0) < 1e-9
    geo = (
        ""
        if thesis_geometry
        else f"-p diameter_mm {p.diameter / MM:zg} -p web_mm {p.web / MM:zg} -p pitch_mm {p.pitch / MM:zg} "
    )
    return {s: geo + section_flags(comparison.drill(s)) for s in comparison.flutes}
