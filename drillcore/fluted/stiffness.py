"""Beyond the section: the pre-twist gain of torsional rigidity, a Drill of the section, and the four measured
torsional stiffnesses of chapter 5 (section 5.2) predicted from the section."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..params import GPA, MM, Drill, require_positive
from ..torsion.stiffness import PRETWIST_MODELS  # the pre-twist models of the strip, applied to the real section
from .fe import SectionProperties, section_properties
from .geometry import (
    DEFAULT_MESH_SIZE,
    DIN338_FLUTE_LENGTH_MM,
    FLUTES,
)
from .spec import THESIS_SECTION, SectionParams

__all__ = ["PRETWIST_MODELS", "pretwist_stiffening", "drill_from_section", "KtRow", "KtTable", "predict_torsion_tests"]


def pretwist_stiffening(section: SectionProperties, pitch: float, E: float, model: str = "small-twist") -> float:
    """Extra torsional rigidity [N m^2] of the section pre-twisted at beta = 2 pi / ``pitch``, axially free.

    :func:`drillcore.torsion.pretwist_stiffening` evaluates E beta^2 (I_4 - I_p^2 / A) (Rosen 1983;
    Krenk 1983, J. Appl. Mech. 50) and its "helical-fibre" weighting with the moments of the D x b
    *rectangle* (it reads only ``drill.diameter`` and ``drill.web``, whatever I_zz, I_yy the Drill
    carries). The formula itself holds for any section (moments about the twist axis, here the
    centroid); this function evaluates it with this section's moments int r^k dA, integrated over its
    FE mesh with a degree-5 rule (exact on each straight triangle for the polynomial "small-twist").
    """
    if model not in PRETWIST_MODELS:
        raise ValueError(f"model must be one of {PRETWIST_MODELS}, got {model!r}")
    try:
        pitch = float(pitch)
    except (TypeError, ValueError):
        raise ValueError(f"pitch must be a non-zero real number or +/-inf, got {pitch!r}") from None
    if math.isnan(pitch) or pitch == 0.0:
        raise ValueError("pitch must be non-zero (math.inf: untwisted)")
    E = require_positive("E", E)
    beta = 0.0 if math.isinf(pitch) else 2.0 * math.pi / pitch
    if model == "none" or beta == 0.0:
        return 0.0
    m0, m2, m4 = section.moments(0.0 if model == "small-twist" else beta)
    return E * beta**2 * (m4 - m2**2 / m0)


def drill_from_section(
    diameter_mm: float,
    web_mm: float,
    length_mm: float,
    pitch_mm: float,
    E_GPa: float = 210.0,
    flute: str = "circular",
    **geometry,
) -> Drill:
    """A :class:`drillcore.params.Drill` whose I_zz = I_min, I_yy = I_max come from the fluted section.

    Thesis units in (mm, GPa). For ``flute="straight-lip"`` the helix angle defaults to the pitch's,
    tan psi = pi D / P (0 for an infinite pitch), the point angle to 118 deg; ``geometry`` is passed to
    :func:`section_properties` (radians, metres).
    """
    D = require_positive("diameter_mm", diameter_mm) * MM
    P = float(pitch_mm)
    if flute == "straight-lip" and "helix_angle" not in geometry:
        geometry["helix_angle"] = 0.0 if math.isinf(P) else math.atan(math.pi * D / abs(P * MM))
    s = section_properties(D, require_positive("web_mm", web_mm) * MM, flute, **geometry)
    return Drill(
        diameter=D,
        length=require_positive("length_mm", length_mm) * MM,
        pitch=P * MM,
        web=s.web,
        E=require_positive("E_GPa", E_GPa) * GPA,
        Izz=s.I_min,
        Iyy=s.I_max,
    )


@dataclass(frozen=True)
class KtRow:
    """One tested drill: the section's prediction of its torsional stiffness against the measurement."""

    diameter_mm: float
    flute: str
    web_mm: float
    test_length_mm: float
    pitch_mm: float
    J: float  #: St Venant torsion constant [m^4]
    kt_saint_venant: float  #: G J / L [N m/rad]
    kt_pretwist: float  #: the pre-twist gain / L [N m/rad]
    kt_predicted: float  #: (G J + gain) / L [N m/rad]
    kt_measured: float  #: section 5.2, cutting direction [N m/rad]

    @property
    def ratio(self) -> float:
        """Predicted / measured."""
        return self.kt_predicted / self.kt_measured

    @property
    def matching_length_mm(self) -> float:
        """Test length [mm] at which the prediction would equal the measurement (K_t ~ 1/L): a diagnostic."""
        return self.test_length_mm * self.ratio

    def at_length(self, test_length_mm: float) -> float:
        """Predicted K_t [N m/rad] at another test length (uniform section: K_t ~ 1 / L)."""
        return self.kt_predicted * self.test_length_mm / require_positive("test_length_mm", test_length_mm)


@dataclass(frozen=True)
class KtTable:
    """Predicted against measured K_t of the four tested drills, with the assumptions that produced it."""

    rows: tuple
    web_ratio: float
    helix_angle: float
    point_angle: float
    nu: float
    E: float
    pretwist: str

    def for_flute(self, flute: str) -> tuple:
        return tuple(r for r in self.rows if r.flute == flute)

    def exponent(self, flute: str, which: str = "predicted") -> float:
        """n of the log-log fit K_t ~ D^n of the predicted (or measured) stiffnesses of one flute form."""
        from ..torsion import power_law_fit

        rows = self.for_flute(flute)
        k = [r.kt_predicted if which == "predicted" else r.kt_measured for r in rows]
        return power_law_fit([r.diameter_mm for r in rows], k).exponent


def predict_torsion_tests(
    params: SectionParams = THESIS_SECTION,
    flutes=FLUTES,
    test_length_mm=None,
    pretwist: str = "small-twist",
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> KtTable:
    """K_t = (G J + pre-twist gain) / L_test of the four drills of section 5.2, against their cutting-direction K_t.

    The drills take the proportions of ``params`` (a :class:`SectionParams`; default the thesis drill).
    Assumptions, none fitted to the measurement: web b = web/D of ``params`` x D (the thesis's 2 mm / 13 mm);
    the helix angle of ``params`` for all four (P = pi D / tan psi, 56 mm at 13 mm); its point angle
    (118 deg); its E and nu (210 GPa, 0.3); L_test = the DIN 338 flute length of each diameter
    (:data:`DIN338_FLUTE_LENGTH_MM`) unless ``test_length_mm`` gives one length [mm] or a
    {diameter_mm: length} mapping. The fixture clamps the shank and turns the tip; the shank between
    clamp and flutes is stiffer and is left out (an upper bound on the twisted fluted length is then
    the flute length itself).
    """
    from ..torsion import TORSION_TESTS, shear_modulus

    if not isinstance(params, SectionParams):
        raise ValueError(f"params must be a SectionParams, got {type(params).__name__}")
    br, helix_angle, point_angle, nu = params.web_ratio, params.helix_angle, params.point_angle, params.nu
    E = params.E
    G = shear_modulus(E, nu)
    rows = []
    for t in (t for t in TORSION_TESTS if t.direction == "cutting"):
        if test_length_mm is None:
            L_mm = DIN338_FLUTE_LENGTH_MM[t.diameter_mm]
        elif isinstance(test_length_mm, dict):
            L_mm = test_length_mm[t.diameter_mm]
        else:
            L_mm = test_length_mm
        L = require_positive("test_length_mm", L_mm) * MM
        D = t.diameter
        P = math.pi * D / math.tan(helix_angle) if helix_angle > 0 else math.inf
        for flute in flutes:
            g = dict(point_angle=point_angle, helix_angle=helix_angle) if flute == "straight-lip" else {}
            s = section_properties(D, br * D, flute, mesh_size=mesh_size, **g)
            gain = pretwist_stiffening(s, P, E, pretwist)
            rows.append(
                KtRow(
                    t.diameter_mm,
                    flute,
                    br * D / MM,
                    L / MM,
                    P / MM,
                    s.J,
                    G * s.J / L,
                    gain / L,
                    (G * s.J + gain) / L,
                    t.stiffness,
                )
            )
    return KtTable(tuple(rows), br, float(helix_angle), float(point_angle), float(nu), E, pretwist)
