"""Chapter 6's parameters, derived in the open: the thesis gives K_t (eq 5.4) and K_c (eq 6.1) but neither the
tip inertia J, the damping C_d, the mean cutting torque T nor the torque types A and B.

:class:`DrillTorsion` takes a drill, its K_t (:class:`~drillcore.torsion.stiffness.DrillStiffness`) and the
chosen or estimated rest, and gives the :class:`~drillcore.torsion.parameters.TorsionParams` of eq 6.6, a
table saying where every number comes from, and the record. :func:`chapter4_orbit` picks the orbit
parameters of the coupled figures: Table 4.1 at the thesis drill, else derived from the drill.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .. import orbit
from ..lumped import lumped_parameters
from ..numerics.records import fields_record
from ..params import (
    MM,
    THESIS_DRILL,
    Drill,
    require_choice,
    require_nonnegative,
    require_positive,
    rpm_to_rad_s,
)
from ..torsion.cutting import CuttingConditions
from ..torsion.parameters import TorsionParams
from ..torsion.stiffness import (
    INERTIA_SECTIONS,
    DrillStiffness,
    damping_coefficient,
    drill_torsional_stiffness,
    tip_inertia,
)

__all__ = ["DrillTorsion", "OrbitChoice", "chapter4_orbit"]


@dataclass(frozen=True)
class DrillTorsion:
    """The torsional model of a drill: given values where given, derived ones (stated) where not. SI.

    stiffness : the drill's K_t and its source; kc : the work's K_c [Nm/rad] (eq 6.1: 100); J : tip inertia
    [kg m^2], None: the drill lumped at its tip (:func:`~drillcore.torsion.stiffness.tip_inertia` of
    ``inertia_section`` at the drill material's density); zeta : damping ratio; mean_torque : T [N m], None: Sandvik
    Coromant's formula (``cutting``); omega : spindle speed [rad/s].
    """

    drill: Drill = THESIS_DRILL
    stiffness: DrillStiffness = field(default_factory=lambda: drill_torsional_stiffness(13.0))
    kc: float = 100.0
    J_given: float | None = None
    inertia_section: str = "strip"
    zeta: float = 0.07
    torque_given: float | None = None
    cutting: CuttingConditions = CuttingConditions()
    omega: float = float(rpm_to_rad_s(100.0))

    def __post_init__(self):
        require_nonnegative("kc", self.kc)
        require_choice("inertia_section", self.inertia_section, INERTIA_SECTIONS)
        require_nonnegative("zeta", self.zeta)
        require_positive("omega", self.omega)
        if self.J_given is not None:
            require_positive("J", self.J_given)
        if self.torque_given is not None:
            require_positive("mean_torque", self.torque_given)

    @property
    def kt(self) -> float:
        return self.stiffness.kt

    @property
    def density(self) -> float:
        """The drill material's density [kg/m^3] (the tip inertia's)."""
        return self.drill.material.density

    @property
    def J(self) -> float:
        """The tip inertia used [kg m^2]."""
        if self.J_given is not None:
            return float(self.J_given)
        return tip_inertia(self.drill, None, self.inertia_section)

    @property
    def J_other(self) -> float:
        """The tip inertia of the other section (strip <-> cylinder) [kg m^2]."""
        other = "cylinder" if self.inertia_section == "strip" else "strip"
        return tip_inertia(self.drill, None, other)

    @property
    def C(self) -> float:
        return damping_coefficient(self.zeta, self.kt, self.J)

    @property
    def torque_sandvik(self) -> float:
        return self.cutting.torque(self.drill.diameter)

    @property
    def torque_catalogue(self) -> float:
        return self.cutting.torque_catalogue(self.drill.diameter)

    @property
    def mean_torque(self) -> float:
        return self.torque_sandvik if self.torque_given is None else float(self.torque_given)

    def params(self, lam: float = 0.5, model: str = "half-sine") -> TorsionParams:
        """Eq 6.6's parameters at torque fluctuation ``lam`` and stiffness ``model``."""
        return TorsionParams(self.kt, self.kc, self.J, self.zeta, self.mean_torque, lam, self.omega, model)

    def table(self, lams: dict, orbit: OrbitChoice | None = None) -> str:
        """Every parameter of the model, its value and where it comes from (``lams``: torque type -> lambda)."""
        p = self.params()
        wt, omega, c = p.natural_frequency, self.omega, self.cutting
        other = "cylinder" if self.inertia_section == "strip" else "strip"
        J_src = (
            f"{self.inertia_section} section, rho = {self.density:zg} kg/m^3, lumped at the tip: rho I_p L / 3 "
            f"(Rayleigh, static twist shape); the {other} would give {self.J_other:z.3e}"
        )
        T_src = (
            "M_c = k_c f D^2/8, k_c = k_c1 h_m^-mc (1 - gamma/100), h_m = (f/2) sin(point/2) (Sandvik Coromant's "
            f"formula); f = {c.feed / MM:zg} mm/rev, k_c1 = {c.kc1 / 1e6:zg} N/mm^2, m_c = {c.mc:zg} (ISCAR's material "
            "group 1 per DIN/ISO 513 and VDI 3323, non-alloy steel < 0.25 % C), point "
            f"{math.degrees(c.point_angle):zg} deg, gamma = {math.degrees(c.rake):zg} deg"
        )
        rows = [
            ("K_t", f"{self.kt:z.3f} Nm/rad", self.stiffness.note),
            ("K_c", f"{self.kc:z.3f} Nm/rad", "the thesis's choice (eq 6.1)" if self.kc == 100.0 else "parameter"),
            ("J", f"{self.J:z.4e} kg m^2", J_src if self.J_given is None else "parameter"),
            (
                "zeta",
                f"{self.zeta:z.3f}",
                "Table 4.1's damping ratio (lateral), reused for torsion" if self.zeta == 0.07 else "parameter",
            ),
            ("C_d", f"{self.C:z.4e} N m s/rad", "2 zeta sqrt(K_t J)"),
            (
                "omega_t",
                f"{wt:z.1f} rad/s = {wt / 2 / math.pi:z.1f} Hz",
                f"sqrt(K_t/J): {wt / omega:z.0f} x the spindle speed",
            ),
            ("T", f"{self.mean_torque:z.3f} N m", T_src if self.torque_given is None else "parameter"),
            (
                "T (cross-check)",
                f"{self.torque_catalogue:z.3f} N m",
                f"catalogue formula K D^2 (0.630 + 16.84 f) 1e-2, K = {c.catalogue_K:zg} "
                "(Tungaloy, S20C): includes the chisel edge; an upper estimate",
            ),
            *((f"lambda, type {k}", f"{v:z.2f}", f"torque {1 - v:z.2f} T .. {1 + v:z.2f} T") for k, v in lams.items()),
            ("N, omega", f"{omega * 60 / (2 * math.pi):zg} rpm = {omega:z.4f} rad/s", "the speed of figs 6.2-6.14"),
            ("R", f"{self.drill.diameter / 2 / MM:z.2f} mm", "lip radius D/2 in theta_c = S/R (eqs 6.9-6.10)"),
        ]
        if orbit is not None:
            rows.append(("orbit", orbit.name, orbit.note))
        return "\n".join(
            [f"{'parameter':<16s} {'value':<32s} source / reasoning"] + [f"{n:<16s} {v:<32s} {s}" for n, v, s in rows]
        )

    def to_record(self, t_end: float) -> dict:
        """The "derived" record of chapter 6 (``t_end``: the span of the time plots [s])."""
        p = self.params()
        wt = p.natural_frequency
        return {
            "Kt_Nm_rad": self.kt,
            "Kc_Nm_rad": float(self.kc),
            "J_kg_m2": self.J,
            "J_other_section_kg_m2": self.J_other,
            "C_Nms_rad": self.C,
            "omega_t_rad_s": wt,
            "omega_rad_s": self.omega,
            "omega_t_over_omega": wt / self.omega,
            "torque_Nm": self.mean_torque,
            "torque_sandvik_Nm": self.torque_sandvik,
            "torque_catalogue_Nm": self.torque_catalogue,
            "t_end_s": t_end,
        }

    def drill_record(self, orbit: OrbitChoice) -> dict:
        """Where K_t and the orbit come from at a drill that is not the thesis's."""
        return {
            "kt_source": self.stiffness.source,
            "kt_note": self.stiffness.note,
            "orbit": orbit.name,
            "orbit_alpha": orbit.params.alpha,
            "orbit_k_N_per_m": orbit.params.k,
            "orbit_omega_n_rad_s": orbit.params.omega_n,
            "lip_radius_m": self.drill.diameter / 2,
        }


@dataclass(frozen=True)
class OrbitChoice:
    """The chapter-4 orbit parameters of the coupled figures, and where they come from."""

    params: object  #: :class:`drillcore.orbit.OrbitParams`
    name: str  #: "Table 4.1" or "derived"
    note: str

    def to_record(self) -> dict:
        return fields_record(self)


def chapter4_orbit(drill: Drill, kt: float, derived: bool = False) -> OrbitChoice:
    """Table 4.1 (``derived`` False: the thesis drill), else alpha, k, omega_n of ``drill``'s lumped model with
    its K_t ``kt`` [N m/rad] (:func:`drillcore.lumped.lumped_parameters`: eqs 4.6, 4.26, 4.27, chapter 3, the
    drill material's density; xi, delta, mu of Table 4.1)."""
    if not derived:
        note = "xi, alpha, k, delta, mu, omega_n of chapter 4 (drillcore.orbit.OrbitParams defaults)"
        return OrbitChoice(orbit.OrbitParams(), "Table 4.1", note)
    der = lumped_parameters(drill, kt)
    note = (
        f"derived from this drill (eqs 4.6, 4.26, 4.27, ch. 3): alpha = {der.alpha:z.4g}, "
        f"k = {der.k / 1e3:z.4g} N/mm, omega_n = {der.omega_n:z.4g} rad/s; xi, delta, mu of Table 4.1"
    )
    return OrbitChoice(orbit.OrbitParams.from_lumped(der), "derived", note)
