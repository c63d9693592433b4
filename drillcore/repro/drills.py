"""Drill files: one drill in ``drills/<name>.toml``, read with the standard library's :mod:`tomllib`.

A drill file names a drill in the thesis's units, with its keys named as the notebooks' drill parameters
(:data:`~drillcore.repro.specs.DRILL_PARAMETERS`), at the top level or in tables::

    name = "din338-10"                 # the run's name (default: the file's stem)
    description = "a 10 mm DIN 338 jobber drill"

    [drill]                            # geometry: give standard + diameter_mm, or diameter, length, pitch, web
    standard = "DIN 338"               # optional: lengths, helix, web and point angle from drillcore.standards
    diameter_mm = 10.0
    # length_mm, pitch_mm (or helix_deg), web_mm (or web_fraction), point_angle_deg

    [section]
    kind = "strip"                     # strip (the thesis's D x b strip) | fluted | given
    # flute = "circular"               # fluted: circular | straight-lip (drillcore.fluted)
    # Izz_m4 = 2.5e-10, Iyy_m4 = 1.1e-9  given: the principal second moments

    [material]
    # name = "HSS", E_GPa = 210.0, nu = 0.3, density_kg_per_m3 = 7850.0

    [torsion]
    kt = "measured"                    # measured (chapter 5, or its fit at other diameters) | predicted
                                       # (from the fluted section, chapter 10) | a number [N m/rad]

    [process]                          # optional, used by the chapters that take them
    # rpm = 1000.0, imbalance_N = 1.0, lam = 1.0, delta_mm = 0.04

:func:`read_drill_file` validates the whole file once: a bad file raises one ``ValueError`` naming the file,
the key, the value and what is allowed, before anything is computed or written. Its
:attr:`DrillFile.parameters` are the notebook parameters the file sets; :func:`drillcore.repro.runs.start`
applies them to any chapter (``-p drill_file drills/<name>.toml``) and ``tools/nb.py run --drill`` to all.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from ..params import MM, Drill
from ..standards import STANDARDS, standard_drill
from .parameters import same_value
from .specs import DRILL_FIELDS, DRILL_PARAMETERS, FLUTE_FORMS, as_typed

__all__ = ["SECTION_KINDS", "KT_SOURCES", "DrillFile", "read_drill_file", "drill_of"]


SECTION_KINDS = ("strip", "fluted", "given")
KT_SOURCES = ("measured", "predicted")
#: the keys of each table (and of the top level, which may hold any of them)
KEYS = {
    "drill": (
        "standard",
        "diameter_mm",
        "length_mm",
        "pitch_mm",
        "helix_deg",
        "web_mm",
        "web_fraction",
        "point_angle_deg",
    ),
    "section": ("kind", "flute", "Izz_m4", "Iyy_m4"),
    "material": ("name", "E_GPa", "nu", "density_kg_per_m3"),
    "torsion": ("kt", "kt_Nm_per_rad"),
    "process": ("rpm", "imbalance_N", "lam", "delta_mm"),
}
TOP = ("name", "description")
#: the thesis drill's geometry (section 2.3), the defaults of a file that gives no standard
THESIS_GEOMETRY = {n: DRILL_PARAMETERS[n].default for n in ("diameter_mm", "length_mm", "pitch_mm", "web_mm")}


@dataclass(frozen=True)
class DrillFile:
    """One drill file, validated: its ``name``, ``path``, the notebook ``parameters`` it sets (thesis units),
    the process values it gives, and every ``assumptions`` line (a standard drill's sources, a predicted K_t)."""

    name: str
    path: str
    description: str
    parameters: dict
    section: str  #: 'strip', 'circular', 'straight-lip' or 'given'
    kt_source: str  #: 'measured', 'predicted' or 'given'
    assumptions: tuple

    @property
    def is_thesis(self) -> bool:
        """Every parameter it sets is the thesis drill's (section 2.3): running it is the thesis run."""
        return all(
            n in DRILL_PARAMETERS and same_value(v, DRILL_PARAMETERS[n].default) for n, v in self.parameters.items()
        )

    def to_record(self) -> dict:
        return {
            "name": self.name,
            "path": self.path,
            "description": self.description,
            "parameters": dict(self.parameters),
            "section": self.section,
            "kt_source": self.kt_source,
            "assumptions": list(self.assumptions),
        }

    def table(self) -> str:
        lines = [f"drill file {self.path}: {self.name}" + (f" ({self.description})" if self.description else "")]
        lines += [
            f"  {k} = {as_typed(v) if isinstance(v, (int, float)) else repr(v)}" for k, v in self.parameters.items()
        ]
        lines += [f"  assumed: {a}" for a in self.assumptions]
        return "\n".join(lines)


class _Reader:
    """The checks of one file; every error names the file, the table and the key."""

    def __init__(self, path: Path, data: dict):
        self.path, self.data = path, data

    def fail(self, where: str, message: str):
        raise ValueError(f"{self.path}: {where}{message}")

    def tables(self) -> dict:
        """{table: {key: value}}, top-level keys sorted into their tables."""
        out = {t: {} for t in KEYS}
        owner = {k: t for t, keys in KEYS.items() for k in keys}
        for key, value in self.data.items():
            if key in TOP:
                continue
            if key in KEYS:
                if not isinstance(value, dict):
                    self.fail("", f"[{key}] must be a table, got {value!r}")
                for k, v in value.items():
                    if k not in KEYS[key]:
                        self.fail(f"[{key}] ", f"unknown key {k!r}; allowed: {', '.join(KEYS[key])}")
                    out[key][k] = v
            elif key in owner:
                out[owner[key]][key] = value
            else:
                allowed = ", ".join([*TOP, *(f"[{t}]" for t in KEYS), *owner])
                self.fail("", f"unknown key {key!r}; allowed: {allowed}")
        return out

    def number(self, table: str, key: str, value, gt=None, lt=None, ge=None):
        where = f"[{table}] {key} = {value!r}: "
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            self.fail(where, "must be a finite number")
        if gt is not None and not value > gt:
            self.fail(where, f"must be > {gt:g}")
        if ge is not None and not value >= ge:
            self.fail(where, f"must be >= {ge:g}")
        if lt is not None and not value < lt:
            self.fail(where, f"must be < {lt:g}")
        return float(value)

    def param(self, table: str, key: str, value):
        """A drill parameter, checked by its notebook specification (the same limits as a -p flag)."""
        try:
            return DRILL_PARAMETERS[key].check(value)
        except ValueError as e:
            self.fail(f"[{table}] {key} = {value!r}: ", str(e).removeprefix(f"{key} "))

    def text(self, table: str, key: str, value, allowed=None) -> str:
        if not isinstance(value, str):
            self.fail(f"[{table}] {key} = {value!r}: ", "must be a text")
        if allowed is not None and value not in allowed:
            self.fail(f"[{table}] {key} = {value!r}: ", f"must be one of {', '.join(map(repr, allowed))}")
        return value


def read_drill_file(path) -> DrillFile:
    """Read and validate the drill file ``path`` (see the module docstring); raises ValueError naming the
    file, the key, the value and what is allowed."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"drill_file {str(path)!r}: no such file (the project's ready drill files are in drills/)")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{path}: not a valid TOML file: {e}") from None
    r = _Reader(path, data)
    t = r.tables()
    name = data.get("name", path.stem)
    if not isinstance(name, str) or not name or name.startswith((".", "-")) or "/" in name:
        r.fail("", f"name = {name!r}: must be a folder name (letters, digits, '.', '_', '-')")
    description = r.text("top level", "description", data.get("description", ""))
    params, assumptions = {}, []

    # geometry: a standard drill, or the keys given (the thesis drill's for the rest)
    g = t["drill"]
    if "standard" in g:
        std = r.text("drill", "standard", g["standard"], STANDARDS)
        if "diameter_mm" not in g:
            r.fail("[drill] ", "standard needs diameter_mm")
        kw = {k: r.number("drill", k, g[k], gt=0) for k in ("helix_deg", "web_fraction", "point_angle_deg") if k in g}
        for k in ("length_mm", "pitch_mm", "web_mm"):
            if k in g:
                r.fail(f"[drill] {k}: ", f"is set by the standard {std!r}; give helix_deg or web_fraction instead")
        try:
            sd = standard_drill(r.number("drill", "diameter_mm", g["diameter_mm"], gt=0), std, **kw)
        except ValueError as e:
            r.fail("[drill] ", str(e))
        d = sd.to_drill()
        params.update(diameter_mm=d.diameter / MM, length_mm=d.length / MM, pitch_mm=d.pitch / MM, web_mm=d.web / MM)
        params["point_angle_deg"] = math.degrees(d.point_angle)
        assumptions += list(sd.assumptions)
    else:
        geo = {k: r.param("drill", k, g[k]) for k in ("diameter_mm", "length_mm", "pitch_mm", "web_mm") if k in g}
        geo = {**THESIS_GEOMETRY, **geo}
        if "helix_deg" in g:
            if "pitch_mm" in g:
                r.fail("[drill] ", "give pitch_mm or helix_deg, not both")
            psi = r.number("drill", "helix_deg", g["helix_deg"], gt=0, lt=90)
            geo["pitch_mm"] = math.pi * geo["diameter_mm"] / math.tan(math.radians(psi))
            assumptions.append(f"pitch {geo['pitch_mm']:z.4g} mm = pi D / tan(helix {psi:g} deg)")
        if "web_fraction" in g:
            if "web_mm" in g:
                r.fail("[drill] ", "give web_mm or web_fraction, not both")
            geo["web_mm"] = r.number("drill", "web_fraction", g["web_fraction"], gt=0, lt=1) * geo["diameter_mm"]
        if not geo["web_mm"] < geo["diameter_mm"]:
            r.fail(
                "[drill] ", f"web_mm = {as_typed(geo['web_mm'])} must be < diameter_mm = {as_typed(geo['diameter_mm'])}"
            )
        params.update(geo)
        if "point_angle_deg" in g:
            params["point_angle_deg"] = r.param("drill", "point_angle_deg", g["point_angle_deg"])

    # material
    for k in ("E_GPa", "nu", "density_kg_per_m3"):
        if k in t["material"]:
            params[k] = r.param("material", k, t["material"][k])
    if "name" in t["material"]:
        r.text("material", "name", t["material"]["name"])

    # section
    s = t["section"]
    kind = r.text(
        "section", "kind", s.get("kind", "given" if {"Izz_m4", "Iyy_m4"} & set(s) else "strip"), SECTION_KINDS
    )
    section = kind
    if kind == "fluted":
        section = r.text("section", "flute", s.get("flute", "circular"), FLUTE_FORMS)
        params["section_kind"] = section
    elif "flute" in s:
        r.fail("[section] flute: ", f"only a fluted section has a flute form (kind = {kind!r})")
    if kind == "given":
        for k in ("Izz_m4", "Iyy_m4"):
            if k not in s:
                r.fail("[section] ", f"kind = 'given' needs {k}")
            params[k] = r.param("section", k, s[k])
    elif {"Izz_m4", "Iyy_m4"} & set(s):
        r.fail("[section] ", f"Izz_m4 and Iyy_m4 belong to kind = 'given', not {kind!r}")

    # torsional stiffness
    kt = t["torsion"]
    if "kt" in kt and "kt_Nm_per_rad" in kt:
        r.fail("[torsion] ", "give kt or kt_Nm_per_rad, not both")
    value = kt.get("kt", kt.get("kt_Nm_per_rad", "measured"))
    if isinstance(value, str):
        kt_source = r.text("torsion", "kt", value, KT_SOURCES)
    else:
        kt_source, params["kt_Nm_per_rad"] = "given", r.param("torsion", "kt", value)
    if kt_source == "predicted":
        if kind != "fluted":
            r.fail("[torsion] kt = 'predicted': ", "needs a fluted section ([section] kind = 'fluted')")
        from .. import fluted  # deferred for import time: fluted loads sectionproperties (2 s), needed here only

        J, kt_sv, gain, kt_pred = fluted.torsional_stiffness(drill_of(params), section)
        params["kt_Nm_per_rad"] = float(f"{kt_pred:.5g}")  # five digits: the mesh converges the section to ~1e-4
        assumptions.append(
            f"K_t = {kt_pred:z.5g} N m/rad predicted over the fluted length from the {section} section (chapter 10): "
            f"G J / L = {kt_sv:z.5g} plus the pre-twist gain {gain:z.5g} (small-twist)"
        )

    # the process
    for k, v in t["process"].items():
        params[k] = r.number("process", k, v, ge=0) if k == "lam" else r.number("process", k, v, gt=0)
    return DrillFile(name, str(path), description, params, section, kt_source, tuple(assumptions))


def drill_of(parameters: dict):
    """The :class:`~drillcore.params.Drill` of drill parameters (thesis units; the thesis drill's for the rest),
    with its fluted section when ``parameters['section_kind']`` names one."""
    d = Drill.from_thesis_units(**{n: parameters[n] for n in DRILL_FIELDS if n in parameters})
    section = parameters.get("section_kind", "strip")
    if section == "strip":
        return d
    from .. import fluted  # deferred for import time: fluted loads sectionproperties (2 s), needed here only

    return d.replace(section=fluted.drill_section(d, section)[0])
