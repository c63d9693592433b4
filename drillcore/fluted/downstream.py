"""The corrected thesis downstream (issue 14, items 4 and 6): a section as the drill of chapters 2-4, chapter 4's
lumped parameters on it (section 4.5), one orbit and its hole (eqs 4.40/4.41), properties against web / D, and the
speed regimes of one parameter set (:mod:`drillcore.regimes`)."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, fields

import numpy as np

from .. import orbit, regimes
from ..lumped import MODELS, lumped_parameters
from ..numerics.axes import axes_row_or_new
from ..numerics.records import fields_record
from ..params import MM, THESIS_DRILL, Drill, Section, require_choice, require_positive
from ..torsion import rect_torsion_constant
from .fe import SectionProperties, section_properties
from .geometry import DEFAULT_MESH_SIZE, DEFAULT_POINT_ANGLE, FLUTES, THESIS_HELIX_ANGLE

__all__ = [
    "SECTIONS",
    "MODELS",
    "SectionDrill",
    "drill_section",
    "section_drill",
    "chapter4_parameters",
    "orbit_hole",
    "OrbitHole",
    "web_sweep",
    "WebSweep",
    "SweepCurve",
    "speed_regimes",
]

#: the drill sections compared downstream: the thesis's strip and the two flute forms
SECTIONS = ("strip",) + FLUTES


@dataclass(frozen=True)
class SectionDrill:
    """A drill of one section: its :class:`~drillcore.params.Drill` (whose :class:`~drillcore.params.Section` is
    that section) and, for a flute form, the finite-element :class:`SectionProperties` behind it.

    ``section`` is "strip" (the thesis's D x b strip: the stated 8.0e-12 / 357e-12 m^4 at 13 x 2 mm,
    :meth:`drillcore.params.Section.strip` elsewhere, area D b), "circular" or "straight-lip"
    (:func:`drill_section`: I_zz = I_min, I_yy = I_max, the area and J of the mesh). The root phase Phi of
    chapters 2-4 is then measured from the section's minimum principal axis (for the straight-lip
    section that axis makes ``principal_angle`` with the lips).
    """

    section: str
    drill: Drill
    properties: SectionProperties | None  #: None for the strip

    def to_record(self) -> dict:
        return fields_record(self)

    @property
    def density(self) -> float:
        """The material's density [kg/m^3]."""
        return self.drill.material.density

    @property
    def mass_per_length(self) -> float:
        """density x the section's area [kg/m]."""
        return self.drill.mass_per_length()

    @property
    def equivalent_density(self) -> float:
        """The density [kg/m^3] that gives this mass per length through the D x b strip's area: what a chapter
        notebook run on the strip with this section's inertias needs (:mod:`drillcore.repro.ch10`)."""
        return self.mass_per_length / (self.drill.diameter * self.drill.web)


def drill_section(drill: Drill, flute: str, mesh_size: float = DEFAULT_MESH_SIZE) -> tuple[Section, SectionProperties]:
    """The fluted ``flute`` section of ``drill`` ("circular" or "straight-lip", :data:`FLUTES`) as the drill's
    :class:`~drillcore.params.Section` (finite elements: I_min, I_max, area, J, principal angle) and the
    :class:`SectionProperties` it comes from. The straight-lip flute takes the drill's helix angle,
    tan psi = pi D / |P| (0 untwisted), and its point angle."""
    require_choice("flute", flute, FLUTES)
    geom = {"point_angle": drill.point_angle, "helix_angle": drill.helix_angle} if flute == "straight-lip" else {}
    s = section_properties(drill.diameter, drill.web, flute, mesh_size=mesh_size, **geom)
    where = f"finite elements, {flute} flute (drillcore.fluted)"
    return Section(flute, s.I_min, s.I_max, s.area, s.J, s.principal_angle, where), s


def section_drill(section: str, drill: Drill = THESIS_DRILL, mesh_size: float = DEFAULT_MESH_SIZE) -> SectionDrill:
    """``drill`` (its geometry and material) with the ``section`` of :data:`SECTIONS` (see :class:`SectionDrill`)."""
    require_choice("section", section, SECTIONS)
    if not isinstance(drill, Drill):
        raise ValueError(f"drill must be a drillcore.Drill, got {type(drill).__name__}")
    if section == "strip":
        return SectionDrill(section, drill.replace(section=Section.strip(drill.diameter, drill.web)), None)
    sec, props = drill_section(drill, section, mesh_size)
    return SectionDrill(section, drill.replace(section=sec), props)


def chapter4_parameters(sd: SectionDrill, kt: float, model: str = "single-plane", phase: float = 0.0):
    """Chapter 4's lumped parameters (section 4.5) of a :class:`SectionDrill` with torsional stiffness ``kt``
    [N m/rad] in ``model`` (:func:`drillcore.lumped.lumped_parameters`: K_d at root phase ``phase``, f_1 with the
    section's mass per length, K_w, alpha, k): a :class:`drillcore.lumped.LumpedParameters` (SI)."""
    return lumped_parameters(sd.drill, kt, model, phase)


@dataclass(frozen=True)
class OrbitHole:
    """One chapter-4 orbit (:func:`orbit_hole`) and the hole of its last full revolution: ``f0`` = F/(k delta),
    ``max_r`` (r/delta), ``contact_fraction``, ``bounded``, and :func:`drillcore.orbit.hole_metrics`'s ``lobes``,
    ``oversize_m`` (mean deviation), ``ron_mz_m``, ``ron_lsc_m``, ``lobe_amplitude_m``, ``offset_m`` (SI); the hole
    entries are None when less than one full revolution was simulated (an unbounded orbit)."""

    params: object  #: OrbitParams
    result: object  #: OrbitResult
    f0: float
    max_r: float
    contact_fraction: float
    bounded: bool
    lobes: int | None
    oversize_m: float | None
    ron_mz_m: float | None
    ron_lsc_m: float | None
    lobe_amplitude_m: float | None
    offset_m: float | None

    def to_record(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("params", "result")}


def orbit_hole(params, radius: float, revolutions: float = 2.0, lip_angle: float = math.pi / 2) -> OrbitHole:
    """One chapter-4 orbit of ``params`` (an :class:`~drillcore.orbit.OrbitParams`; eqs 4.40/4.41) over
    ``revolutions`` and the hole of its last full revolution, cut by lips of ``radius`` [m] at ``lip_angle``
    from the force (section 4.2): an :class:`OrbitHole`."""
    p = params
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)  # reported by "bounded"
        res = orbit.simulate(p, require_positive("revolutions", revolutions) * p.tau_per_rev)
    head = (p, res, p.f0, float(res.r.max()), float(res.contact_fraction()), bool(res.bounded))
    revs = orbit.revolutions(res)
    if not revs:
        return OrbitHole(*head, None, None, None, None, None, None)
    hm = orbit.hole_metrics(orbit.hole_profile(res, *revs[-1], radius=radius, lip_angle=lip_angle))
    keys = ("lobes", "mean_deviation", "ron_mz", "ron_lsc", "lobe_amplitude", "offset")
    return OrbitHole(*head, *(getattr(hm, k) for k in keys))


@dataclass(frozen=True)
class SweepCurve:
    """One section's properties against web / D (SI): area [m^2], I_min, I_max, J [m^4]."""

    section: str
    area: np.ndarray
    I_min: np.ndarray
    I_max: np.ndarray
    J: np.ndarray

    def to_record(self) -> dict:
        return {"area": self.area, "I_min": self.I_min, "I_max": self.I_max, "J": self.J}


#: the panels of :meth:`WebSweep.plot_properties`: (property, axis label, factor from SI) and the sections' styles
SWEEP_PANELS = (
    ("area", "A [mm^2]", MM**-2),
    ("I_min", "I_min [m^4]", 1.0),
    ("I_max", "I_max [m^4]", 1.0),
    ("J", "J [m^4]", 1.0),
)
SWEEP_STYLES = (("strip", "k--"), ("circular", "C0-o"), ("straight-lip", "C1-s"))


@dataclass(frozen=True)
class WebSweep:
    """Section properties against web / D (:func:`web_sweep`): the strip's curve first, then each flute form's."""

    diameter: float  #: D [m]
    web_ratio: np.ndarray
    curves: tuple  #: SweepCurve, ...

    @property
    def sections(self) -> tuple:
        return tuple(c.section for c in self.curves)

    def curve(self, section: str) -> SweepCurve:
        for c in self.curves:
            if c.section == section:
                return c
        raise ValueError(f"section must be one of {self.sections}, got {section!r}")

    def to_record(self) -> dict:
        return {"web_ratio": self.web_ratio, **{c.section: c.to_record() for c in self.curves}}

    def table(self) -> str:
        """web / D against each section's J [m^4], to four significant digits (the sweep's coarser mesh gives J
        within about 1e-3 of the converged value)."""
        lines = [f"{'web/D':>6s} " + " ".join(f"{s + ' J':>16s}" for s in self.sections)]
        for i, q in enumerate(self.web_ratio):
            lines.append(f"{q:z6.3f} " + " ".join(f"{c.J[i]:z16.3e}" for c in self.curves))
        return "\n".join(lines)

    def plot_properties(self, axs=None, web_ratio: float | None = None):
        """Area, I_min, I_max and J against web / D on four axes (logarithmic), a dotted line at ``web_ratio``."""
        axs = axes_row_or_new(axs, 4)
        for ax, (key, lab, sc) in zip(axs, SWEEP_PANELS):
            for s, st in SWEEP_STYLES:
                if s in self.sections:
                    ax.semilogy(self.web_ratio, getattr(self.curve(s), key) * sc, st, ms=3, label=s)
            if web_ratio is not None:
                ax.axvline(web_ratio, color="0.5", lw=0.7, ls=":")
            ax.set_xlabel("web / D")
            ax.set_ylabel(lab)
        axs[0].legend(fontsize=7)
        return axs


def web_sweep(
    diameter: float,
    web_ratios,
    flutes=FLUTES,
    point_angle: float = DEFAULT_POINT_ANGLE,
    helix_angle: float = THESIS_HELIX_ANGLE,
    mesh_size: float = DEFAULT_MESH_SIZE,
) -> WebSweep:
    """Section properties against web / D (:class:`WebSweep`) of the strip and each of ``flutes``.

    The strip's are the D x b rectangle's closed forms (D b^3/12, b D^3/12, the series torsion constant
    :func:`drillcore.torsion.rect_torsion_constant`); the flutes' by :func:`section_properties` (SI).
    """
    D = require_positive("diameter", diameter)
    q = np.asarray(web_ratios, dtype=float)
    if q.ndim != 1 or q.size == 0 or not np.all((q > 0) & (q < 1)):
        raise ValueError(f"web_ratios must be a 1-D list of web / D in (0, 1), got {web_ratios!r}")
    b = q * D
    J = np.array([rect_torsion_constant(D, x) for x in b])
    curves = [SweepCurve("strip", D * b, D * b**3 / 12, b * D**3 / 12, J)]
    for fl in flutes:
        g = dict(point_angle=point_angle, helix_angle=helix_angle) if fl == "straight-lip" else {}
        ss = [section_properties(D, x, fl, mesh_size=mesh_size, **g) for x in b]
        curves.append(SweepCurve(fl, *(np.array([getattr(s, n) for s in ss]) for n in ("area", "I_min", "I_max", "J"))))
    return WebSweep(D, q, tuple(curves))


def speed_regimes(params, rpm, boundary_steps: int = 4, radius: float | None = None):
    """Classify ``params`` (an :class:`~drillcore.orbit.OrbitParams`) at every speed of ``rpm`` (increasing)
    and bisect each change of contact class ``boundary_steps`` times (:func:`drillcore.regimes.sweep`,
    serial; a third class met inside a bracket, e.g. a sensitive band, gets both of its edges): the
    :class:`drillcore.regimes.SpeedRegimes` along the speed axis. ``radius`` is the lip radius [m] (default:
    the thesis drill's)."""
    opts = {} if radius is None else {"radius": radius}
    grid = {"rpm": np.asarray(rpm, dtype=float)}
    ds = regimes.sweep(grid, base=params, progress=False, workers=1, boundary_steps=boundary_steps, **opts)
    return regimes.speed_row(ds)
