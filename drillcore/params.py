"""The drill (its geometry, :class:`Material` and :class:`Section`), unit conversions and input validation.

drillcore works in SI throughout (metres, newtons, pascals, radians, seconds).
Thesis units (mm, degrees, rpm, GPa) appear only at the edges: in notebook
parameters and in the helpers below that convert them.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "MM",
    "GPA",
    "STEEL_DENSITY",
    "deg",
    "to_deg",
    "rpm_to_rad_s",
    "require_finite",
    "require_complex",
    "require_positive",
    "require_nonnegative",
    "require_choice",
    "require_int",
    "Material",
    "STEEL",
    "Section",
    "SECTION_KINDS",
    "Drill",
    "THESIS_DRILL",
    "THESIS_SECTION_MM",
    "THESIS_INERTIAS",
    "POINT_ANGLE",
    "is_thesis_section",
    "section_inertias",
]

# --- unit conversions -------------------------------------------------------
MM = 1e-3  #: one millimetre in metres
GPA = 1e9  #: one gigapascal in pascals
STEEL_DENSITY = 7850.0  #: kg/m^3, plain carbon / high-speed steel


def deg(angle_deg):
    """Degrees -> radians (works on arrays)."""
    return np.radians(angle_deg)


def to_deg(angle_rad):
    """Radians -> degrees (works on arrays)."""
    return np.degrees(angle_rad)


def rpm_to_rad_s(rpm):
    """Spindle speed in rev/min -> angular speed in rad/s (Table 4.1: w = 2 pi N / 60)."""
    return 2.0 * np.pi * np.asarray(rpm, dtype=float) / 60.0


# --- validation -------------------------------------------------------------
def _as_float(value) -> float:
    if isinstance(value, (str, bytes)):
        raise TypeError("a string is not a number")
    return float(value)


def require_finite(name: str, value) -> float:
    """Return ``value`` as float, or raise ``ValueError`` naming ``name``."""
    try:
        v = _as_float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite real number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return v


def require_complex(name: str, value) -> complex:
    """Return ``value`` as a finite complex number, or raise ``ValueError`` naming ``name`` (a bool or a text is
    not one)."""
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise ValueError(f"{name} must be a finite complex number, got {value!r}")
    try:
        c = complex(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite complex number, got {value!r}") from None
    if not (math.isfinite(c.real) and math.isfinite(c.imag)):
        raise ValueError(f"{name} must be a finite complex number, got {value!r}")
    return c


def require_positive(name: str, value, allow_inf: bool = False) -> float:
    """Return ``value`` as float if it is > 0 (and finite unless ``allow_inf``)."""
    try:
        v = _as_float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a positive real number, got {value!r}") from None
    if math.isnan(v) or v <= 0 or (math.isinf(v) and not allow_inf):
        allowed = "0 < value <= inf" if allow_inf else "0 < value < inf"
        raise ValueError(f"{name} must satisfy {allowed}, got {value!r}")
    return v


def require_nonnegative(name: str, value) -> float:
    """Return ``value`` as float if it is finite and >= 0."""
    v = require_finite(name, value)
    if v < 0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return v


def require_choice(name: str, value, allowed):
    """Return ``value`` if it is one of ``allowed``, or raise ``ValueError`` naming ``name`` and the choices."""
    if isinstance(value, str) and value in allowed:
        return value
    if not isinstance(value, str) and any(value is a or (type(value) is type(a) and value == a) for a in allowed):
        return value
    raise ValueError(f"{name} must be one of {tuple(allowed)}, got {value!r}")


def require_int(name: str, value, minimum: int = 1) -> int:
    """Return ``value`` as int if it is an integer >= ``minimum``."""
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if not ok and isinstance(value, (float, np.floating)) and float(value).is_integer():
        ok = True
    if not ok:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    v = int(value)
    if v < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return v


# --- the drill: its material, its section, its geometry -------------------------------------------
#: the D x b section of the thesis drill [mm], whose stated inertias (section 2.3) apply to it alone
THESIS_SECTION_MM = (13.0, 2.0)
#: the thesis's stated principal second moments of its 13 x 2 mm section [m^4] (section 2.3)
THESIS_INERTIAS = (8.0e-12, 357.0e-12)
#: the point angle of a type-N twist drill (DIN 338, DIN 1412), the thesis's 118 degrees [rad]
POINT_ANGLE = math.radians(118.0)


def is_thesis_section(diameter: float, web: float) -> bool:
    """Whether a D x b section [m] is the thesis drill's 13 x 2 mm (to 1e-9, whatever the unit conversion's last
    bits): the one test of it, for its stated inertias."""
    return math.isclose(diameter, THESIS_SECTION_MM[0] * MM, rel_tol=1e-9) and math.isclose(
        web, THESIS_SECTION_MM[1] * MM, rel_tol=1e-9
    )


@dataclass(frozen=True)
class Material:
    """The drill's material, SI (as ROSS's ``Material``): Young's modulus ``E`` [Pa], Poisson's ratio ``nu``, the
    ``density`` [kg/m^3]; the shear modulus G = E / 2(1 + nu) follows. The default is the thesis's steel: E 210
    GPa (section 2.3), nu 0.3 and 7850 kg/m^3 (high-speed steel; the thesis states neither)."""

    E: float = 210.0e9
    nu: float = 0.3
    density: float = STEEL_DENSITY
    name: str = "steel"

    def __post_init__(self):
        E, nu, rho = (
            require_positive("E", self.E),
            require_finite("nu", self.nu),
            require_positive("density", self.density),
        )
        if not -1.0 < nu < 0.5:
            raise ValueError(f"nu must satisfy -1 < nu < 0.5 (Poisson's ratio of an isotropic solid), got {self.nu!r}")
        for name, v in (("E", E), ("nu", nu), ("density", rho)):
            object.__setattr__(self, name, v)

    @property
    def G(self) -> float:
        """Shear modulus E / 2(1 + nu) [Pa]."""
        return self.E / (2.0 * (1.0 + self.nu))

    @classmethod
    def from_thesis_units(cls, E_GPa=210.0, nu=0.3, density_kg_per_m3=STEEL_DENSITY, name="steel") -> "Material":
        """From the notebooks' units (GPa, kg/m^3)."""
        return cls(
            require_positive("E_GPa", E_GPa) * GPA, nu, require_positive("density_kg_per_m3", density_kg_per_m3), name
        )

    def to_record(self) -> dict:
        return {"name": self.name, "E_Pa": self.E, "nu": self.nu, "density_kg_per_m3": self.density, "G_Pa": self.G}


STEEL = Material()

#: the kinds of section a drill has: the thesis's D x b strip, inertias given, or a fluted section computed by
#: :mod:`drillcore.fluted` (finite elements)
SECTION_KINDS = ("strip", "given", "circular", "straight-lip", "polygon")


@dataclass(frozen=True)
class Section:
    """The drill's cross-section: principal second moments ``Izz`` (the weak one, the thesis's ZZ) and ``Iyy``
    [m^4], the ``area`` [m^2] (the mass per length is density x area), the St Venant torsion constant ``J``
    [m^4] (None: not known), the weak axis's angle from the lips ``principal_angle`` [rad] and where the numbers
    come from (``source``).

    ``kind``: 'strip' (the thesis's idealisation, section 2.3: the D x b rectangle, with the thesis's stated
    inertias at its own 13 x 2 mm; :meth:`strip`), 'given' (inertias given, area the strip's; :meth:`given`), or a
    fluted section of :mod:`drillcore.fluted` ('circular', 'straight-lip', 'polygon'), whose finite-element
    values it carries. Any positive pair is accepted: Izz > Iyy simply swaps the roles.
    """

    kind: str
    Izz: float
    Iyy: float
    area: float
    J: float | None = None
    principal_angle: float = 0.0
    source: str = ""

    def __post_init__(self):
        require_choice("kind", self.kind, SECTION_KINDS)
        vals = {n: require_positive(n, getattr(self, n)) for n in ("Izz", "Iyy", "area")}
        vals["J"] = None if self.J is None else require_positive("J", self.J)
        vals["principal_angle"] = require_finite("principal_angle", self.principal_angle)
        for name, v in vals.items():
            object.__setattr__(self, name, v)

    @classmethod
    def strip(cls, diameter: float, web: float) -> "Section":
        """The D x b strip [m] of the thesis (section 2.3): its stated 8.0e-12 / 357e-12 m^4 at 13 x 2 mm (a
        little below the rectangle's 8.67e-12 / 366e-12), D b^3/12 and b D^3/12 at any other size."""
        D, b = require_positive("diameter", diameter), require_positive("web", web)
        if is_thesis_section(D, b):
            return cls("strip", *THESIS_INERTIAS, D * b, None, 0.0, "the thesis's stated values (section 2.3)")
        where = f"the {D / MM:zg} x {b / MM:zg} mm strip (D b^3/12, b D^3/12)"
        return cls("strip", D * b**3 / 12.0, b * D**3 / 12.0, D * b, None, 0.0, where)

    @classmethod
    def given(cls, diameter: float, web: float, Izz: float | None = None, Iyy: float | None = None) -> "Section":
        """Inertias given [m^4]; one left None is the strip's (:meth:`strip`); the area is the strip's D b."""
        strip = cls.strip(diameter, web)
        if Izz is None and Iyy is None:
            return strip
        where = "given" if Izz is not None and Iyy is not None else f"given / {strip.source}"
        Izz = strip.Izz if Izz is None else Izz
        Iyy = strip.Iyy if Iyy is None else Iyy
        return cls("given", Izz, Iyy, strip.area, None, 0.0, where)

    def to_record(self) -> dict:
        return {
            "kind": self.kind,
            "Izz_m4": self.Izz,
            "Iyy_m4": self.Iyy,
            "area_m2": self.area,
            "J_m4": self.J,
            "principal_angle_rad": self.principal_angle,
            "source": self.source,
        }


@dataclass(frozen=True, init=False)
class Drill:
    """A twist drill: its geometry, its :class:`Material` and its :class:`Section` (thesis section 2.1: the fluted
    body idealised as a uniformly twisted section). All in SI; the defaults are the thesis drill of section 2.3.
    ``drill.E``, ``drill.Izz``, ``drill.Iyy`` read the material and the section; :meth:`replace` changes any of
    these (``E``, ``Izz``, ``Iyy``, ``density``, ``nu`` included).

    Parameters
    ----------
    diameter : float
        Drill diameter D [m] (13 mm). Also the strip width and the lip radius D/2.
    length : float
        Fluted length L [m] (96 mm); the shank is taken as a rigid fixed end.
    pitch : float
        Flute pitch P [m] (56 mm): the length over which the section turns by 2 pi (eq 2.13, beta = 2 pi / P).
        ``math.inf`` is an untwisted strip; a negative pitch twists the other way (left hand).
    web : float
        Web thickness b [m] (2 mm). Also the strip thickness.
    E : float, optional
        Young's modulus [Pa]: the material's (210 GPa steel by default); give it or ``material``.
    Izz, Iyy : float, optional
        Principal second moments [m^4]: a 'given' section (the other one, if None, the strip's); give them or
        ``section``. Neither: the D x b strip (:meth:`Section.strip`: the thesis's 8.0e-12 and 357e-12 m^4 at
        13 x 2 mm, D b^3/12 and b D^3/12 at any other size).
    material : Material, optional
        E, nu, density (default steel, with ``E`` if given).
    section : Section, optional
        A section of its own (e.g. a fluted one from :mod:`drillcore.fluted`); a 'strip' section always follows
        the drill's D and b.
    point_angle : float
        The point angle [rad] (118 degrees, type N); the fluted sections' straight lips depend on it.

    """

    diameter: float
    length: float
    pitch: float
    web: float
    material: Material
    section: Section
    point_angle: float

    def __init__(
        self,
        diameter: float = 13.0e-3,
        length: float = 96.0e-3,
        pitch: float = 56.0e-3,
        web: float = 2.0e-3,
        E: float | None = None,
        Izz: float | None = None,
        Iyy: float | None = None,
        *,
        material: Material | None = None,
        section: Section | None = None,
        point_angle: float = POINT_ANGLE,
    ):
        D, L, b = (
            require_positive("diameter", diameter),
            require_positive("length", length),
            require_positive("web", web),
        )
        try:
            P = _as_float(pitch)
        except (TypeError, ValueError):
            raise ValueError(f"pitch must be a non-zero real number or +/-inf, got {pitch!r}") from None
        if math.isnan(P) or P == 0.0:
            raise ValueError(f"pitch must be a non-zero real number or +/-inf (untwisted), got {pitch!r}")
        if material is None:
            material = Material() if E is None else Material(E=require_positive("E", E))
        elif not isinstance(material, Material):
            raise ValueError(f"material must be a drillcore.Material, got {type(material).__name__}")
        elif E is not None and not math.isclose(require_positive("E", E), material.E, rel_tol=1e-12):
            raise ValueError(f"E = {E!r} Pa contradicts material.E = {material.E!r} Pa: give one of them")
        if section is None:
            section = Section.given(D, b, None if Izz is None else require_positive("Izz", Izz), Iyy)
        elif not isinstance(section, Section):
            raise ValueError(f"section must be a drillcore.Section, got {type(section).__name__}")
        else:
            if section.kind == "strip":
                section = Section.strip(D, b)  # the strip is always this drill's own D x b
            for name, v in (("Izz", Izz), ("Iyy", Iyy)):
                if v is not None and not math.isclose(require_positive(name, v), getattr(section, name), rel_tol=1e-12):
                    raise ValueError(f"{name} = {v!r} m^4 contradicts section.{name} = {getattr(section, name)!r}")
        angle = require_positive("point_angle", point_angle)
        if not angle < math.pi:
            raise ValueError(f"point_angle must be below pi rad (180 degrees), got {point_angle!r}")
        for name, v in (("diameter", D), ("length", L), ("pitch", P), ("web", b)):
            object.__setattr__(self, name, v)
        object.__setattr__(self, "material", material)
        object.__setattr__(self, "section", section)
        object.__setattr__(self, "point_angle", angle)

    @property
    def E(self) -> float:
        """Young's modulus [Pa] (the material's)."""
        return self.material.E

    @property
    def Izz(self) -> float:
        """The weak principal second moment [m^4] (the section's)."""
        return self.section.Izz

    @property
    def Iyy(self) -> float:
        """The strong principal second moment [m^4] (the section's)."""
        return self.section.Iyy

    @property
    def beta(self) -> float:
        """Twist per unit length beta = 2 pi / P [rad/m] (eq 2.13); 0 for an untwisted strip."""
        return 0.0 if math.isinf(self.pitch) else 2.0 * math.pi / self.pitch

    @property
    def twisted(self) -> bool:
        return self.beta != 0.0

    @property
    def helix_angle(self) -> float:
        """The helix angle psi [rad], tan psi = pi D / |P| (0 untwisted)."""
        return 0.0 if math.isinf(self.pitch) else math.atan(math.pi * self.diameter / abs(self.pitch))

    @property
    def area(self) -> float:
        """The section's area [m^2] (the D x b strip's unless the section is a fluted one)."""
        return self.section.area

    @property
    def web_ratio(self) -> float:
        """b / D."""
        return self.web / self.diameter

    @property
    def G(self) -> float:
        """The material's shear modulus E / 2(1 + nu) [Pa]."""
        return self.material.G

    @property
    def is_thesis_section(self) -> bool:
        """Whether the section is the thesis's 13 x 2 mm strip (:func:`is_thesis_section`)."""
        return self.section.kind == "strip" and is_thesis_section(self.diameter, self.web)

    def strip_inertias(self) -> tuple[float, float]:
        """(Izz, Iyy) of a full D x b rectangle, D b^3/12 and b D^3/12 [m^4].

        The thesis states 8.0e-12 and 357e-12 m^4, a little below these (8.67e-12, 366e-12 for 13 x 2 mm).
        """
        D, b = self.diameter, self.web
        return D * b**3 / 12.0, b * D**3 / 12.0

    def mass_per_length(self, density: float | None = None) -> float:
        """Mass per unit length [kg/m]: ``density`` [kg/m^3] (default the material's) times the section's area."""
        rho = self.material.density if density is None else require_positive("density", density)
        return rho * self.area

    def is_close(self, other: "Drill", rtol: float = 1e-12) -> bool:
        """True when the geometry, the material and the section agree with ``other``'s to ``rtol`` (thesis-unit
        inputs round in binary)."""

        def numbers(d):
            m, s = d.material, d.section
            return (d.diameter, d.length, d.pitch, d.web, d.point_angle, m.E, m.nu, m.density, s.Izz, s.Iyy, s.area)

        same_kind = (self.section.kind, self.material.name) == (other.section.kind, other.material.name)
        return same_kind and all(math.isclose(a, b, rel_tol=rtol) for a, b in zip(numbers(self), numbers(other)))

    def replace(self, **changes) -> "Drill":
        """A copy with some fields changed (validated again): the geometry, ``material``, ``section``,
        ``point_angle``, and ``E``, ``nu``, ``density`` (the material's) or ``Izz``, ``Iyy`` (a 'given' section)."""
        mat = {k: changes.pop(k) for k in ("E", "nu", "density") if k in changes}
        if mat:
            changes["material"] = dataclasses.replace(changes.get("material", self.material), **mat)
        if "Izz" in changes or "Iyy" in changes:
            if "section" in changes:
                raise ValueError("give section or Izz/Iyy, not both")
            Izz, Iyy = changes.pop("Izz", self.Izz), changes.pop("Iyy", self.Iyy)
            D, b = changes.get("diameter", self.diameter), changes.get("web", self.web)
            area = D * b if self.section.kind in ("strip", "given") else self.area
            changes["section"] = Section("given", Izz, Iyy, area, None, 0.0, "given")
        return dataclasses.replace(self, **changes)

    @classmethod
    def from_thesis_units(
        cls,
        length_mm=96.0,
        pitch_mm=56.0,
        diameter_mm=13.0,
        web_mm=2.0,
        E_GPa=210.0,
        Izz_m4=None,
        Iyy_m4=None,
        *,
        nu=0.3,
        density_kg_per_m3=STEEL_DENSITY,
        point_angle_deg=118.0,
    ) -> "Drill":
        """Build a Drill from the thesis's units (mm, GPa, m^4, kg/m^3, degrees) as the notebooks' parameters give
        them. An inertia left as None follows from the section (:meth:`Section.given`): the thesis's stated
        8.0e-12 / 357e-12 m^4 for its 13 x 2 mm section, the D x b strip's D b^3/12 / b D^3/12 for any other,
        never the 13 mm drill's values for another drill."""
        return cls(
            diameter=require_positive("diameter_mm", diameter_mm) * MM,
            length=require_positive("length_mm", length_mm) * MM,
            pitch=float(pitch_mm) * MM,
            web=require_positive("web_mm", web_mm) * MM,
            Izz=None if Izz_m4 is None else require_positive("Izz_m4", Izz_m4),
            Iyy=None if Iyy_m4 is None else require_positive("Iyy_m4", Iyy_m4),
            material=Material.from_thesis_units(E_GPa, nu, density_kg_per_m3),
            point_angle=math.radians(require_positive("point_angle_deg", point_angle_deg)),
        )

    def describe(self) -> str:
        """One line in thesis units, for notebooks."""
        p = "inf (untwisted)" if math.isinf(self.pitch) else f"{self.pitch / MM:z.6g} mm"
        return (
            f"D = {self.diameter / MM:z.6g} mm, L = {self.length / MM:z.6g} mm, P = {p}, "
            f"b = {self.web / MM:z.6g} mm, E = {self.E / GPA:z.6g} GPa, "
            f"Izz = {self.Izz:z.4e} m^4, Iyy = {self.Iyy:z.4e} m^4"
        )

    def to_record(self) -> dict:
        """The drill as plain data (SI): geometry, material, section."""
        return {
            "diameter_m": self.diameter,
            "length_m": self.length,
            "pitch_m": self.pitch,
            "web_m": self.web,
            "point_angle_rad": self.point_angle,
            "material": self.material.to_record(),
            "section": self.section.to_record(),
        }


THESIS_DRILL = Drill()


def section_inertias(diameter_mm, web_mm, Izz_m4=None, Iyy_m4=None) -> tuple[float, float, str]:
    """(Izz, Iyy [m^4], where they come from) for a drill section given in mm (:meth:`Section.given`).

    A value given is used as it is. A value left None is the thesis's stated one (8.0e-12, 357e-12 m^4,
    section 2.3) when the section is the thesis's 13 x 2 mm, else the full D x b rectangle's
    (D b^3/12, b D^3/12): the same strip idealisation the thesis makes, at your drill's size.
    """
    D, b = require_positive("diameter_mm", diameter_mm), require_positive("web_mm", web_mm)
    s = Section.given(D * MM, b * MM, Izz_m4, Iyy_m4)
    return s.Izz, s.Iyy, s.source
