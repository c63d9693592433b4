"""A real two-flute drill section and its properties by finite elements (issue 14), and what it does downstream.

The thesis computes with a D x b strip (section 2.3) while describing the body as "cylindrical with two
semicircular helical flutes ground on periphery" whose conical tip forms "two straight cutting lips" (section
1.2). :mod:`~drillcore.fluted.geometry` builds that body's cross-section normal to the axis for two flute forms
("circular", "straight-lip"; the derivation is in its docstring); :mod:`~drillcore.fluted.fe` meshes it and
computes, with ``sectionproperties``, the area, centroid, principal second moments and their orientation
relative to the lips, and the torsion constant J (:func:`section_properties`).

The section of a drill (:mod:`~drillcore.fluted.downstream`): :func:`drill_section` (a fluted section as the
drill's :class:`drillcore.params.Section`, its I_zz, I_yy, area and J from the mesh) and :func:`section_drill`
(a drill of the strip or a flute form). Beyond the section (:mod:`~drillcore.fluted.stiffness`):
:func:`drill_from_section` (the same in thesis units) and :func:`predict_torsion_tests` (the four measured
stiffnesses of chapter 5 against G J / L + the pre-twist gain of :func:`drillcore.torsion.pretwist_stiffening`
with the section's own moments, the test length a stated parameter). Downstream (the ch10 notebook):
:func:`chapter4_parameters` (section 4.5 by :func:`drillcore.lumped.lumped_parameters`, single-plane or
two-plane), :func:`orbit_hole` (one chapter-4 orbit and its hole metrics), :func:`web_sweep` (properties against
web / D) and :func:`speed_regimes`. The ch10 study (:mod:`~drillcore.fluted.study`,
:mod:`~drillcore.fluted.chapter4`): one :class:`~drillcore.params.Drill` -> the sections compared, the torsion
tests predicted, chapter 4 redone, the orbits and holes, the speed regimes, each a result that prints, records and
draws itself (which thesis claims survive, and the flags that run a chapter on a section, are reproduction
bookkeeping: :mod:`drillcore.repro.ch10_claims`).
"""

from ..regimes import SpeedEdge as SpeedEdge  # speed_regimes gives drillcore.regimes.SpeedRegimes (importable here)
from ..regimes import SpeedRegimes as SpeedRegimes
from .chapter4 import (
    QUANTITIES,
    Chapter4Table,
    LumpedColumn,
    OrbitHoles,
    OrbitSet,
    SpeedRegimeTable,
    chapter4_table,
    orbit_holes,
    speed_regime_table,
)
from .downstream import (
    MODELS,
    SECTIONS,
    OrbitHole,
    SectionDrill,
    SweepCurve,
    WebSweep,
    chapter4_parameters,
    drill_section,
    orbit_hole,
    section_drill,
    speed_regimes,
    web_sweep,
)
from .fe import SectionProperties, polygon_properties, section_properties
from .geometry import (
    DEFAULT_MESH_SIZE,
    DEFAULT_POINT_ANGLE,
    DIN338_FLUTE_LENGTH_MM,
    FLUTES,
    THESIS_HELIX_ANGLE,
    THESIS_WEB_RATIO,
    section_polygon,
    semicircular_flute,
)
from .stiffness import PRETWIST_MODELS, KtRow, KtTable, drill_from_section, predict_torsion_tests, torsional_stiffness
from .study import KtComparison, SectionComparison, compare_sections, compare_torsion_tests

__all__ = [
    "speed_regimes",
    "FLUTES",
    "DEFAULT_MESH_SIZE",
    "DEFAULT_POINT_ANGLE",
    "THESIS_HELIX_ANGLE",
    "THESIS_WEB_RATIO",
    "DIN338_FLUTE_LENGTH_MM",
    "PRETWIST_MODELS",
    "SectionProperties",
    "section_polygon",
    "section_properties",
    "polygon_properties",
    "semicircular_flute",
    "drill_from_section",
    "KtRow",
    "KtTable",
    "predict_torsion_tests",
    "torsional_stiffness",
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
    "SectionComparison",
    "compare_sections",
    "KtComparison",
    "compare_torsion_tests",
    "LumpedColumn",
    "Chapter4Table",
    "chapter4_table",
    "QUANTITIES",
    "OrbitSet",
    "OrbitHoles",
    "orbit_holes",
    "SpeedRegimeTable",
    "speed_regime_table",
]
