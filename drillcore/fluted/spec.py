"""The parameters of a drill and its section (section 2.3), in SI: :class:`SectionParams`."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from ..params import GPA, MM, STEEL_DENSITY, require_finite, require_positive

__all__ = ["SectionParams", "THESIS_SECTION"]


@dataclass(frozen=True)
class SectionParams:
    """A drill and its section (section 2.3), all in SI; defaults are the thesis drill. Validated on construction;
    :meth:`from_thesis_units` builds one from the thesis's mm, GPa and degrees.

    Parameters
    ----------
    diameter, web, length : float
        Drill diameter D, web thickness b (< D) and fluted length L [m] (13, 2, 96 mm).
    pitch : float
        Flute pitch P [m] (56 mm); ``math.inf`` untwisted, negative left hand.
    E : float
        Young's modulus [Pa] (210 GPa).
    nu : float
        Poisson's ratio (0.3), -1 < nu < 0.5.
    point_angle : float
        Point angle of the straight-lip flute [rad] (118 deg), 0 < point_angle < pi.
    density : float
        Density [kg/m^3] (7850, steel).
    """

    diameter: float = 13.0 * MM
    web: float = 2.0 * MM
    length: float = 96.0 * MM
    pitch: float = 56.0 * MM
    E: float = 210.0 * GPA
    nu: float = 0.3
    point_angle: float = math.radians(118.0)
    density: float = STEEL_DENSITY

    def __post_init__(self):
        for name in ("diameter", "web", "length", "E", "point_angle", "density"):
            require_positive(name, getattr(self, name))
        if not self.web < self.diameter:
            raise ValueError(f"web must be < diameter, got {self.web!r} >= {self.diameter!r}")
        _nonzero("pitch", self.pitch)
        if not -1.0 < require_finite("nu", self.nu) < 0.5:
            raise ValueError(f"nu must satisfy -1 < nu < 0.5, got {self.nu!r}")
        if not self.point_angle < math.pi:
            raise ValueError(f"point_angle must be below pi rad (180 deg), got {self.point_angle!r}")
        for f in dataclasses.fields(self):
            object.__setattr__(self, f.name, float(getattr(self, f.name)))

    @classmethod
    def from_thesis_units(
        cls,
        diameter_mm=13.0,
        web_mm=2.0,
        length_mm=96.0,
        pitch_mm=56.0,
        E_GPa=210.0,
        nu=0.3,
        point_angle_deg=118.0,
        density_kg_m3=7850.0,
    ) -> "SectionParams":
        """Build from the thesis's units (mm, GPa, deg) as the notebooks' parameters give them; a bad value is
        named as given (``web_mm``, ...)."""
        D, b = require_positive("diameter_mm", diameter_mm), require_positive("web_mm", web_mm)
        if not b < D:
            raise ValueError(f"web_mm must be < diameter_mm, got {web_mm!r} >= {diameter_mm!r}")
        if not require_positive("point_angle_deg", point_angle_deg) < 180.0:
            raise ValueError(f"point_angle_deg must be below 180, got {point_angle_deg!r}")
        return cls(
            diameter=diameter_mm * MM,
            web=web_mm * MM,
            length=require_positive("length_mm", length_mm) * MM,
            pitch=_nonzero("pitch_mm", pitch_mm) * MM,
            E=require_positive("E_GPa", E_GPa) * GPA,
            nu=nu,
            point_angle=math.radians(point_angle_deg),
            density=require_positive("density_kg_m3", density_kg_m3),
        )

    @property
    def helix_angle(self) -> float:
        """psi [rad], tan psi = pi D / |P| (0 untwisted), D and P taken in mm as the thesis gives them."""
        return math.atan(math.pi * (self.diameter / MM) / abs(self.pitch / MM)) if math.isfinite(self.pitch) else 0.0

    @property
    def web_ratio(self) -> float:
        """b / D, taken in mm (``web_mm / diameter_mm`` of a drill given in thesis units, to the last bit)."""
        return (self.web / MM) / (self.diameter / MM)

    @property
    def G(self) -> float:
        """Shear modulus E / 2(1 + nu) [Pa]."""
        from ..torsion import shear_modulus

        return shear_modulus(self.E, self.nu)

    def drill(self, section: str):
        """:func:`~drillcore.fluted.section_drill` of ``section`` ("strip" or a flute form)."""
        from .downstream import section_drill

        return section_drill(section, self)


def _nonzero(name: str, value) -> float:
    """``value`` as float if it is a non-zero real number or +/-inf (a pitch), else ``ValueError`` naming ``name``."""
    try:
        v = math.nan if isinstance(value, (str, bytes)) else float(value)
    except (TypeError, ValueError):
        v = math.nan
    if math.isnan(v) or v == 0.0:
        raise ValueError(f"{name} must be a non-zero real number or +/-inf (inf: untwisted), got {value!r}")
    return v


#: the thesis drill (13 x 2 mm, L = 96 mm, P = 56 mm, E = 210 GPa, nu = 0.3, 118 deg, steel): the default
THESIS_SECTION = SectionParams.from_thesis_units()
