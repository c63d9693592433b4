"""The parameters of a drill and its section, in the thesis's units (section 2.3): :class:`SectionParams`."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..params import GPA, require_finite, require_positive

__all__ = ["SectionParams", "THESIS_SECTION"]


@dataclass(frozen=True)
class SectionParams:
    """A drill in the thesis's units (section 2.3): D, b, fluted length L, pitch P (inf: untwisted) [mm], E [GPa],
    Poisson ratio, point angle of the straight-lip flute [deg], density [kg/m^3]. Validated on construction."""

    diameter_mm: float = 13.0
    web_mm: float = 2.0
    length_mm: float = 96.0
    pitch_mm: float = 56.0
    E_GPa: float = 210.0
    nu: float = 0.3
    point_angle_deg: float = 118.0
    density_kg_m3: float = 7850.0

    def __post_init__(self):
        for name in ("diameter_mm", "web_mm", "length_mm", "E_GPa", "point_angle_deg", "density_kg_m3"):
            require_positive(name, getattr(self, name))
        if not self.web_mm < self.diameter_mm:
            raise ValueError(f"web_mm must be < diameter_mm, got {self.web_mm!r} >= {self.diameter_mm!r}")
        if math.isnan(float(self.pitch_mm)) or self.pitch_mm == 0.0:
            raise ValueError(f"pitch_mm must be non-zero (inf: untwisted), got {self.pitch_mm!r}")
        if not -1.0 < require_finite("nu", self.nu) < 0.5:
            raise ValueError(f"nu must satisfy -1 < nu < 0.5, got {self.nu!r}")

    @property
    def helix_angle(self) -> float:
        """psi [rad], tan psi = pi D / |P| (0 untwisted)."""
        return math.atan(math.pi * self.diameter_mm / abs(self.pitch_mm)) if math.isfinite(self.pitch_mm) else 0.0

    @property
    def point_angle(self) -> float:
        """[rad]"""
        return math.radians(self.point_angle_deg)

    @property
    def web_ratio(self) -> float:
        return self.web_mm / self.diameter_mm

    @property
    def G(self) -> float:
        """Shear modulus E / 2(1 + nu) [Pa]."""
        from ..torsion import shear_modulus

        return shear_modulus(self.E_GPa * GPA, self.nu)

    def drill(self, section: str):
        """:func:`~drillcore.fluted.section_drill` of ``section`` ("strip" or a flute form)."""
        from .downstream import section_drill

        return section_drill(section, self)


#: the thesis drill (13 x 2 mm, L = 96 mm, P = 56 mm, E = 210 GPa, nu = 0.3, 118 deg, steel): the default
THESIS_SECTION = SectionParams()
