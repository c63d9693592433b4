"""Beyond the section: a Drill of the fluted section and the four measured torsional stiffnesses of chapter 5
(section 5.2) predicted from the section (G J and the pre-twist gain of :func:`drillcore.torsion.pretwist_stiffening`
with the section's own moments)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..numerics.records import fields_record
from ..params import MM, THESIS_DRILL, Drill, require_choice, require_positive
from ..torsion import PRETWIST_MODELS, TORSION_TESTS, power_law_fit, pretwist_stiffening
from .downstream import drill_section
from .geometry import DEFAULT_MESH_SIZE, DIN338_FLUTE_LENGTH_MM, FLUTES

__all__ = ["PRETWIST_MODELS", "drill_from_section", "KtRow", "KtTable", "torsional_stiffness", "predict_torsion_tests"]


def drill_from_section(
    diameter_mm: float,
    web_mm: float,
    length_mm: float,
    pitch_mm: float,
    E_GPa: float = 210.0,
    flute: str = "circular",
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> Drill:
    """A :class:`drillcore.params.Drill` of thesis units (mm, GPa) whose section is the fluted ``flute``
    (:func:`~drillcore.fluted.drill_section`: I_zz = I_min, I_yy = I_max, area and J from finite elements; the
    straight-lip flute at the pitch's helix angle, tan psi = pi D / P, and 118 degrees)."""
    d = Drill.from_thesis_units(length_mm, pitch_mm, diameter_mm, web_mm, E_GPa)
    return d.replace(section=drill_section(d, flute, mesh_size)[0])


def torsional_stiffness(
    drill: Drill, flute: str, pretwist: str = "small-twist", mesh_size: float = DEFAULT_MESH_SIZE
) -> tuple[float, float, float, float]:
    """(J [m^4], G J / L, pre-twist gain / L, K_t = (G J + gain) / L) [N m/rad] of ``drill`` over its length
    with the fluted section ``flute``: St Venant's J by finite elements (:func:`~drillcore.fluted.drill_section`)
    and the gain of :func:`drillcore.torsion.pretwist_stiffening` with the mesh's moments (chapter 10)."""
    require_choice("pretwist", pretwist, PRETWIST_MODELS)
    _, s = drill_section(drill, flute, mesh_size)
    gain = pretwist_stiffening(drill, pretwist, moments=s.moments)
    L = drill.length
    return s.J, drill.G * s.J / L, gain / L, (drill.G * s.J + gain) / L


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

    def to_record(self) -> dict:
        return fields_record(self)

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

    def to_record(self) -> dict:
        return fields_record(self)

    def for_flute(self, flute: str) -> tuple:
        return tuple(r for r in self.rows if r.flute == flute)

    def exponent(self, flute: str, which: str = "predicted") -> float:
        """n of the log-log fit K_t ~ D^n of the predicted (or measured) stiffnesses of one flute form."""
        rows = self.for_flute(flute)
        k = [r.kt_predicted if which == "predicted" else r.kt_measured for r in rows]
        return power_law_fit([r.diameter_mm for r in rows], k).exponent


def predict_torsion_tests(
    drill: Drill = THESIS_DRILL,
    flutes=FLUTES,
    test_length_mm=None,
    pretwist: str = "small-twist",
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> KtTable:
    """K_t = (G J + pre-twist gain) / L_test of the four drills of section 5.2, against their cutting-direction K_t.

    The drills take the proportions of ``drill`` (default the thesis drill). Assumptions, none fitted to the
    measurement: web b = b/D of ``drill`` x D (the thesis's 2 mm / 13 mm); its helix angle for all four
    (P = pi D / tan psi, 56 mm at 13 mm); its point angle (118 deg); its material's E and nu (210 GPa, 0.3);
    L_test = the DIN 338 flute length of each diameter (:data:`DIN338_FLUTE_LENGTH_MM`) unless ``test_length_mm``
    gives one length [mm] or a {diameter_mm: length} mapping. The fixture clamps the shank and turns the tip; the
    shank between clamp and flutes is stiffer and is left out (an upper bound on the twisted fluted length is
    then the flute length itself). The pre-twist gain is :func:`drillcore.torsion.pretwist_stiffening` with the
    moments of the section's mesh.
    """
    if not isinstance(drill, Drill):
        raise ValueError(f"drill must be a drillcore.Drill, got {type(drill).__name__}")
    require_choice("pretwist", pretwist, PRETWIST_MODELS)
    br, helix_angle, point_angle = drill.web_ratio, drill.helix_angle, drill.point_angle
    E, nu = drill.E, drill.material.nu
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
        tested = drill.replace(diameter=D, web=br * D, length=L, pitch=math.copysign(P, drill.pitch))
        for flute in flutes:
            J, kt_sv, kt_gain, kt = torsional_stiffness(tested, flute, pretwist, mesh_size)
            rows.append(KtRow(t.diameter_mm, flute, br * D / MM, L / MM, P / MM, J, kt_sv, kt_gain, kt, t.stiffness))
    return KtTable(tuple(rows), br, float(helix_angle), float(point_angle), float(nu), E, pretwist)
