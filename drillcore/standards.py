"""Standard drills: the nominal geometry of a DIN 338 (ISO 235) jobber drill from its diameter (issue 19, item 2).

A user rarely knows a drill's web thickness or flute pitch; they know "a 10 mm DIN 338 jobber drill".
:func:`standard_drill` turns that into a :class:`StandardDrill`: the nominal geometry in SI, each number with
where it came from (:attr:`StandardDrill.assumptions`), and :meth:`StandardDrill.to_drill`, the
:class:`drillcore.params.Drill` the models take.

What each number is and where it comes from
-------------------------------------------
Flute length l2 and overall length l1
    Looked up in :data:`DIN338_TABLE_MM`, the DIN 338 (short series, "jobber") table, by diameter range. A row
    holds "over d1 up to and including d2": a diameter on a row's upper limit takes that row's lengths
    (listings exactly at 8.50 mm and 9.50 mm carry the lengths of the row they close, not of the next one;
    the type-N helix table below is headed the same way, "over / up to and incl.").
Helix angle
    30 deg by default, a parameter (``helix_deg``). Type N ("normal", the general-purpose type of DIN 338
    drills) spans, by diameter, 22-28 deg (1 < D <= 3.2 mm), 24-30 (3.2-5), 25-31 (5-10) and 27-34 deg
    (10-40 mm) (:data:`TYPE_N_HELIX_RANGES_DEG`, Birla Precision's technical specifications, which also
    state type N with a 118 deg point: http://birlaprecision.org/division1/d1twistspecification.html); GSR's
    catalogue gives 27 deg for its type N drills
    (https://www.atsejahtera.co.id/fennerproduct/page/Drill-Hole-Making-GSR-Jerman/fenner.html); JacoTools'
    guide 28-32 deg as "standard helix"; the thesis drill's is 36.1 deg (tan psi = pi D / P, D = 13,
    P = 56 mm).
    The flute pitch follows from it: P = pi D / tan(psi) (a helix of lead P on the diameter D).
Web (core) thickness at the point
    ``web_fraction`` x D, by default the thesis drill's 2 mm / 13 mm = 0.154 (section 2.3;
    :data:`drillcore.params.THESIS_SECTION_MM`), a parameter. Sources disagree on the value and none found
    gives it per diameter: Schroeder (Modern Machine Shop, "Widening Interest In Twist Drills") gives 10 to
    20 per cent of a standard drill's diameter (33-40 per cent for wide-web drills;
    https://mmsonline.com/articles/widening-interest-in-twist-drills), which contains the thesis's; Canadian
    Woodworking ("A Bit About Twist Drills", https://canadianwoodworking.com/tools/a-bit-about-twist-drills/)
    says "about 25%", without saying where along the drill. No standard giving it was
    found (DIN 338 and ISO 235 fix lengths, not the section). The web thickens towards the shank; the
    :class:`~drillcore.params.Drill` takes the value at the point as uniform, as the thesis does.
Point angle
    118 deg, type N (Birla Precision; GSR: "118 deg or 135 deg"; Dormer lists its 2ACO DIN 338 cobalt
    drills with 135 deg). A parameter (``point_angle_deg``); the strip model does not use it.

Sources checked for the table, and where they agree
---------------------------------------------------
- DIN 338 (Beuth) and ISO 235 are not public and were not read. A copy of ISO/R 235, 1st edition, December
  1961 ("Parallel shank twist drills, jobber and stub series, and Morse taper shank twist drills") is at
  https://r859.com/standards/iso/44556.html, but only its opening (title, history) could be read through the
  project's search tool, not its table.
- The rows 2.12 < D <= 20 mm as a whole: a public transcription of the DIN 338 table in a GitHub file
  (LGPL-2.1; a CAM tool-library module, "Werkzeugkiste der Hersteller", table ``_DIN_338`` of (diameter up
  to, l1, l2) with ``d <= bis``; the search index did not show the repository's name). It is second-hand:
  each row's ``listings`` says which manufacturers' listings confirm it.
- Manufacturers' listings (distributors' pages reproducing them), all agreeing with the rows they fall in:
  Dormer A002 jobber drills (https://howcroft-group1.odoo.com/shop/, items dora002s32, s70, s80, s85, s90,
  s100, s120: 3.2 mm 65/36, 7.0 109/69, 8.0 117/75, 8.5 117/75, 9.0 125/81, 10.0 133/87, 12.0 151/101 mm
  overall/flute); Dormer 2ACO, standard "DIN 338" (https://tri-advantech.odoo.com/en/shop/, items 6000708,
  6000598: 4.2 mm 75/43, 9.8 mm 133/87); Dormer A900 (tri-advantech items 5971115, 5970958: 4.0 mm 75/43,
  9.0 mm 125/81); Irwin HSS cobalt drills (howcroft items irw10502524, 531, 534, 535, 536: 4.5 mm 80/47,
  6.5 101/63, 8.0 117/75, 8.5 117/75, 9.0 125/81), Irwin HSS TCT 10.0 mm 133/87 (irw10502689) and
  reduced-shank drills 14.0 mm 160/108, 16.0 mm 178/120 (irw10502405, irw10502409; a reduced shank, but the
  row's lengths); a cobalt jobber 9.5 mm 125/81
  (https://certifix-ltd-bak-15-2.odoo.com/shop/a0003-623009501-hss-cobalt-jobber-9-5mm-x-125mm-wallet-6136);
  OWL cobalt drills, overall length only (https://cfixings1.odoo.com/shop/, COB040, COB110, COB120: 4.0 x 75,
  11.0 x 142, 12.0 x 151 mm). drillcore.fluted.geometry's DIN338_FLUTE_LENGTH_MM (10-12 mm) agrees too.
- Where they differ: Irwin's 16 mm TCT-tipped drill is 180 mm overall against the table's 178 (same 120 mm
  flute), a product's own length, not the standard's.
- Left out: DIN 338 runs from about 0.2 mm, but no reproduction of its rows below 2.12 mm (nor of the lower
  limit of the row that ends at 2.12 mm) was found, so those rows are not here; Dormer's 1.00 mm (34/12) and
  1.50 mm (40/18) listings are points, not rows. Eleven rows (2.12-3.00, 3.35-3.75, 4.75-6.00, 14-15 and
  16-20 mm, among them the 3 mm drill's) rest on the transcription alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .numerics.records import fields_record
from .params import MM, THESIS_SECTION_MM, Drill, deg, require_finite, section_inertias

__all__ = [
    "Din338Row",
    "DIN338_TABLE_MM",
    "DIN338_RANGE_MM",
    "STANDARDS",
    "TYPE_N_HELIX_DEG",
    "TYPE_N_HELIX_RANGES_DEG",
    "TYPE_N_POINT_ANGLE_DEG",
    "THESIS_WEB_FRACTION",
    "STANDARD_WEB_FRACTION_RANGE",
    "din338_row",
    "StandardDrill",
    "standard_drill",
]


@dataclass(frozen=True)
class Din338Row:
    """One row of the DIN 338 table: drills of over_mm < D <= up_to_mm [mm] have these lengths [mm].

    ``listings`` names the manufacturers' listings found inside the row that agree with it (empty: the row
    rests on the transcription alone; module docstring).
    """

    over_mm: float
    up_to_mm: float
    flute_length_mm: float  #: l2, the fluted length
    overall_length_mm: float  #: l1, point to shank end
    listings: tuple[str, ...] = ()

    def __post_init__(self):
        if not 0.0 < self.over_mm < self.up_to_mm:
            raise ValueError(f"a row needs 0 < over_mm < up_to_mm, got {self.over_mm!r}, {self.up_to_mm!r}")
        if not 0.0 < self.flute_length_mm < self.overall_length_mm:
            raise ValueError(
                "a row needs 0 < flute_length_mm < overall_length_mm, "
                f"got {self.flute_length_mm!r}, {self.overall_length_mm!r}"
            )

    def to_record(self) -> dict:
        return fields_record(self)

    def contains(self, diameter_mm: float) -> bool:
        """over_mm < diameter_mm <= up_to_mm (the table's "over ... up to and including")."""
        return self.over_mm < diameter_mm <= self.up_to_mm

    def label(self) -> str:
        """'9.5 < D <= 10.6 mm'."""
        return f"{self.over_mm:g} < D <= {self.up_to_mm:g} mm"


def _row(over, up_to, flute, overall, *listings):
    return Din338Row(over, up_to, flute, overall, tuple(listings))


#: the DIN 338 (= ISO 235 jobber series) rows sourced here [mm]: (over, up to and including, flute l2,
#: overall l1, listings); module docstring for the sources. Contiguous, 2.12 < D <= 20 mm.
DIN338_TABLE_MM: tuple[Din338Row, ...] = (
    _row(2.12, 2.36, 27, 53),
    _row(2.36, 2.65, 30, 57),
    _row(2.65, 3.00, 33, 61),
    _row(3.00, 3.35, 36, 65, "Dormer A002 3.2 mm"),
    _row(3.35, 3.75, 39, 70),
    _row(3.75, 4.25, 43, 75, "Dormer A900 4.0 mm", "Dormer 2ACO 4.2 mm", "OWL 4.0 mm (overall)"),
    _row(4.25, 4.75, 47, 80, "Irwin HSS cobalt 4.5 mm"),
    _row(4.75, 5.30, 52, 86),
    _row(5.30, 6.00, 57, 93),
    _row(6.00, 6.70, 63, 101, "Irwin HSS cobalt 6.5 mm"),
    _row(6.70, 7.50, 69, 109, "Dormer A002 7.0 mm"),
    _row(7.50, 8.50, 75, 117, "Dormer A002 8.0, 8.5 mm", "Irwin HSS cobalt 8.0, 8.5 mm"),
    _row(8.50, 9.50, 81, 125, "Dormer A002 9.0 mm", "Dormer A900 9.0 mm", "Irwin 9.0 mm", "cobalt jobber 9.5 mm"),
    _row(9.50, 10.60, 87, 133, "Dormer 2ACO 9.8 mm", "Dormer A002 10.0 mm", "Irwin TCT 10.0 mm"),
    _row(10.60, 11.80, 94, 142, "OWL 11.0 mm (overall)"),
    _row(11.80, 13.20, 101, 151, "Dormer A002 12.0 mm", "OWL 12.0 mm (overall)"),
    _row(13.20, 14.00, 108, 160, "Irwin reduced-shank 14.0 mm"),
    _row(14.00, 15.00, 114, 169),
    _row(15.00, 16.00, 120, 178, "Irwin reduced-shank 16.0 mm"),
    _row(16.00, 17.00, 125, 184),
    _row(17.00, 18.00, 130, 191),
    _row(18.00, 19.00, 135, 198),
    _row(19.00, 20.00, 140, 205),
)

#: (over, up to and including) [mm]: the diameters the sourced rows cover
DIN338_RANGE_MM = (DIN338_TABLE_MM[0].over_mm, DIN338_TABLE_MM[-1].up_to_mm)

#: the standards accepted (case and spaces ignored); ISO 235 is read as DIN 338's jobber series
STANDARDS = ("DIN 338", "ISO 235")
_ALIASES = {"din338": "DIN 338", "iso235": "DIN 338", "iso235-1": "DIN 338"}

#: the default helix angle [deg] of the type-N drill (module docstring)
TYPE_N_HELIX_DEG = 30.0
#: type-N helix angle ranges [deg] by diameter [mm]: (over, up to and incl., low, high) (Birla Precision,
#: http://birlaprecision.org/division1/d1twistspecification.html)
TYPE_N_HELIX_RANGES_DEG = (
    (1.0, 3.2, 22.0, 28.0),
    (3.2, 5.0, 24.0, 30.0),
    (5.0, 10.0, 25.0, 31.0),
    (10.0, 40.0, 27.0, 34.0),
)
#: the type-N point angle [deg]
TYPE_N_POINT_ANGLE_DEG = 118.0
#: web / D of the thesis drill, 2 mm / 13 mm (section 2.3): the default web fraction
THESIS_WEB_FRACTION = THESIS_SECTION_MM[1] / THESIS_SECTION_MM[0]
#: web / D of standard drills (Schroeder, Modern Machine Shop,
#: https://mmsonline.com/articles/widening-interest-in-twist-drills)
STANDARD_WEB_FRACTION_RANGE = (0.10, 0.20)

_TABLE_SOURCE = "row from a public transcription of DIN 338, see drillcore.standards"
_WEB_SOURCE = (
    "the 0.10-0.20 D that Schroeder gives for standard drills (Modern Machine Shop, "
    "https://mmsonline.com/articles/widening-interest-in-twist-drills; Canadian Woodworking says 'about 25%')"
)


def _diameter_mm(diameter_mm) -> float:
    lo, hi = DIN338_RANGE_MM
    allowed = f"{lo:g} < diameter_mm <= {hi:g} (mm, the DIN 338 rows sourced here)"
    try:
        d = require_finite("diameter_mm", diameter_mm)
    except ValueError:
        raise ValueError(f"diameter_mm must be a real number with {allowed}, got {diameter_mm!r}") from None
    if not lo < d <= hi:
        raise ValueError(f"diameter_mm must satisfy {allowed}, got {diameter_mm!r}")
    return d


def _standard(standard) -> str:
    key = "".join(standard.split()).lower() if isinstance(standard, str) else None
    if key not in _ALIASES:
        raise ValueError(f"standard must be one of {STANDARDS} (case and spaces ignored), got {standard!r}")
    return _ALIASES[key]


def _open_interval(name: str, value, lo: float, hi: float, unit: str = "") -> float:
    try:
        v = require_finite(name, value)
    except ValueError:
        v = math.nan
    if not lo < v < hi:
        raise ValueError(f"{name} must satisfy {lo:g} < {name} < {hi:g}{unit}, got {value!r}")
    return v


def din338_row(diameter_mm) -> Din338Row:
    """The :data:`DIN338_TABLE_MM` row of a drill of ``diameter_mm`` [mm] (over d1, up to and including d2).

    Raises
    ------
    ValueError
        ``diameter_mm`` is not a real number, or lies outside :data:`DIN338_RANGE_MM`.
    """
    d = _diameter_mm(diameter_mm)
    return next(r for r in DIN338_TABLE_MM if r.contains(d))


def _given_or(value: float, default: float, source: str, name: str) -> str:
    """``source`` when ``value`` is the default, else 'given (name)'."""
    return source if math.isclose(value, default, rel_tol=1e-12) else f"given ({name})"


def _helix_note(diameter_mm: float, helix_deg: float) -> str:
    """Where ``helix_deg`` lies against the type-N range at ``diameter_mm``."""
    for over, up_to, low, high in TYPE_N_HELIX_RANGES_DEG:
        if over < diameter_mm <= up_to:
            where = "within" if low <= helix_deg <= high else "outside"
            return f"{where} the type-N range {low:g}-{high:g} deg for {over:g} < D <= {up_to:g} mm (Birla Precision)"
    return "no type-N range found for this diameter"


@dataclass(frozen=True)
class StandardDrill:
    """A standard drill's nominal geometry (SI) and where each number came from.

    Parameters
    ----------
    standard : str
        The standard, "DIN 338".
    diameter : float
        Nominal diameter D [m].
    flute_length, overall_length : float
        Fluted length l2 and overall length l1 [m], from ``row``.
    helix_angle : float
        Helix angle psi at the diameter [rad].
    pitch : float
        Flute pitch (lead) P = pi D / tan(psi) [m].
    web_fraction : float
        Web thickness at the point / D.
    web : float
        Web thickness at the point, ``web_fraction`` D [m].
    point_angle : float
        Point angle [rad].
    row : Din338Row
        The table row used.
    assumptions : tuple of str
        One plain-text line per number: its value and its source.
    """

    standard: str
    diameter: float
    flute_length: float
    overall_length: float
    helix_angle: float
    pitch: float
    web_fraction: float
    web: float
    point_angle: float
    row: Din338Row
    assumptions: tuple[str, ...]

    def __post_init__(self):
        for name in ("diameter", "flute_length", "overall_length", "pitch", "web"):
            object.__setattr__(self, name, _open_interval(name, getattr(self, name), 0.0, math.inf))
        object.__setattr__(self, "helix_angle", _open_interval("helix_angle", self.helix_angle, 0.0, math.pi / 2))
        object.__setattr__(self, "point_angle", _open_interval("point_angle", self.point_angle, 0.0, math.pi))
        object.__setattr__(self, "web_fraction", _open_interval("web_fraction", self.web_fraction, 0.0, 1.0))
        if not self.flute_length < self.overall_length:
            raise ValueError(
                f"flute_length must be < overall_length, got {self.flute_length!r} >= {self.overall_length!r}"
            )
        object.__setattr__(self, "assumptions", tuple(str(a) for a in self.assumptions))

    def to_drill(self) -> Drill:
        """The :class:`~drillcore.params.Drill` of this drill: D, fluted length as its length, P and web.

        E and the inertias are left to :meth:`Drill.from_thesis_units
        <drillcore.params.Drill.from_thesis_units>` (210 GPa; I_zz, I_yy by
        :func:`~drillcore.params.section_inertias`: the D x b strip's D b^3/12, b D^3/12, or the thesis's
        stated values for its own 13 x 2 mm section).
        """
        return Drill.from_thesis_units(
            length_mm=self.flute_length / MM,
            pitch_mm=self.pitch / MM,
            diameter_mm=self.diameter / MM,
            web_mm=self.web / MM,
            point_angle_deg=math.degrees(self.point_angle),
        )

    def to_record(self) -> dict:
        """Plain data for ``Record.set`` (SI numbers, the row in mm, the assumptions as a list)."""
        return {
            "standard": self.standard,
            "diameter": self.diameter,
            "flute_length": self.flute_length,
            "overall_length": self.overall_length,
            "helix_angle": self.helix_angle,
            "pitch": self.pitch,
            "web_fraction": self.web_fraction,
            "web": self.web,
            "point_angle": self.point_angle,
            "row": {
                "over_mm": self.row.over_mm,
                "up_to_mm": self.row.up_to_mm,
                "flute_length_mm": self.row.flute_length_mm,
                "overall_length_mm": self.row.overall_length_mm,
                "listings": list(self.row.listings),
            },
            "assumptions": list(self.assumptions),
        }

    def describe(self) -> str:
        """One line in mm and degrees, for notebooks."""
        return (
            f"{self.standard} jobber drill, D = {self.diameter / MM:g} mm: flute {self.flute_length / MM:g} mm, "
            f"overall {self.overall_length / MM:g} mm, helix {math.degrees(self.helix_angle):.4g} deg "
            f"(P = {self.pitch / MM:.4g} mm), web {self.web / MM:.4g} mm ({self.web_fraction:.3g} D), "
            f"point {math.degrees(self.point_angle):.4g} deg"
        )

    def table(self) -> str:
        """The drill in one line, then each assumption with its source."""
        return "\n".join([self.describe(), *(f"  - {a}" for a in self.assumptions)])

    def __str__(self) -> str:
        return self.table()


def standard_drill(
    diameter_mm,
    standard: str = "DIN 338",
    *,
    helix_deg: float = TYPE_N_HELIX_DEG,
    web_fraction: float = THESIS_WEB_FRACTION,
    point_angle_deg: float = TYPE_N_POINT_ANGLE_DEG,
) -> StandardDrill:
    """The nominal geometry of a standard jobber drill of ``diameter_mm`` and where each number came from.

    Parameters
    ----------
    diameter_mm : float
        Nominal diameter [mm], 2.12 < diameter_mm <= 20 (the DIN 338 rows sourced here).
    standard : str
        "DIN 338" or "ISO 235" (its jobber series; case and spaces ignored).
    helix_deg : float
        Helix angle [deg], 0 < helix_deg < 90; type N by default (30 deg). Sets the pitch
        P = pi D / tan(helix).
    web_fraction : float
        Web thickness at the point / D, 0 < web_fraction < 1; the thesis drill's 2/13 by default.
    point_angle_deg : float
        Point angle [deg], 0 < point_angle_deg < 180; type N's 118 deg by default.

    Returns
    -------
    StandardDrill
        SI geometry, the table row and the ``assumptions`` lines; ``.to_drill()`` gives the
        :class:`~drillcore.params.Drill`.

    Raises
    ------
    ValueError
        A parameter out of its range or of the wrong kind, or an unknown standard (the message names the
        parameter, the value and what is allowed).
    """
    name = _standard(standard)
    d_mm = _diameter_mm(diameter_mm)
    helix = _open_interval("helix_deg", helix_deg, 0.0, 90.0, " (deg)")
    frac = _open_interval("web_fraction", web_fraction, 0.0, 1.0)
    point = _open_interval("point_angle_deg", point_angle_deg, 0.0, 180.0, " (deg)")
    row = din338_row(d_mm)
    pitch_mm = math.pi * d_mm / math.tan(math.radians(helix))
    web_mm = frac * d_mm
    evidence = f"agrees with {', '.join(row.listings)}" if row.listings else "no manufacturer's listing checked"
    where_table = f"{name} table, {row.label()} ({_TABLE_SOURCE}; {evidence})"
    web_source = _given_or(frac, THESIS_WEB_FRACTION, "the thesis drill's 2 mm / 13 mm (section 2.3)", "web_fraction")
    in_range = STANDARD_WEB_FRACTION_RANGE[0] <= frac <= STANDARD_WEB_FRACTION_RANGE[1]
    _, _, inertia_source = section_inertias(d_mm, web_mm)
    assumptions = (
        f"standard: {name} (short series, 'jobber'; ISO 235's jobber series), type N",
        f"diameter {d_mm:g} mm: nominal, as given",
        f"flute length {row.flute_length_mm:g} mm: {where_table}",
        f"overall length {row.overall_length_mm:g} mm: {where_table}",
        f"helix {helix:g} deg: {_given_or(helix, TYPE_N_HELIX_DEG, 'type N default', 'helix_deg')}, "
        f"{_helix_note(d_mm, helix)}",
        f"pitch {pitch_mm:.4g} mm: P = pi D / tan(helix)",
        f"web {frac:.3g} D = {web_mm:.4g} mm at the point: {web_source}; "
        f"{'inside' if in_range else 'outside'} {_WEB_SOURCE}; the web thickens towards the shank, "
        "the Drill takes it uniform",
        f"point angle {point:g} deg: "
        f"{_given_or(point, TYPE_N_POINT_ANGLE_DEG, 'type N (Birla Precision; GSR catalogue)', 'point_angle_deg')}; "
        "not used by the strip model",
        "Drill: length = the fluted length (shank a rigid fixed end), E = 210 GPa (Drill's default), "
        f"Izz, Iyy from {inertia_source}",
    )
    return StandardDrill(
        standard=name,
        diameter=d_mm * MM,
        flute_length=row.flute_length_mm * MM,
        overall_length=row.overall_length_mm * MM,
        helix_angle=float(deg(helix)),
        pitch=pitch_mm * MM,
        web_fraction=frac,
        web=web_mm * MM,
        point_angle=float(deg(point)),
        row=row,
        assumptions=assumptions,
    )
