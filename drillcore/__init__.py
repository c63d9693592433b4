"""drillcore: the equations of Kadam's "Static and Dynamic Analysis of Twist Drills
Subjected to Cutting Loads", one package per physical model, in SI units.

    section   cross-section inertia (eqs 2.1-2.8, 2.14)
    static    static bending of the twisted cantilever (ch. 2; package: the two routes, the studies)
    modal     natural frequencies, mode shapes, harmonic response (ch. 3; package: closed form, FE, harmonic, studies)
    schematics  the drill and its sections drawn from the model's geometry (figs 1.2, 2.1-2.3, 2.25)
    lumped    chapter 4's lumped drill (section 4.5): K_d, K_w, alpha, k, omega_n of a drill, one chain
    orbit     lumped-mass orbit in an oversize hole, hole metrics (ch. 4)
    torsion   torsional stiffness data and vibration (ch. 5, 6)
    coupling  the bending-torsion coupling: the chapter-4 orbit fed to the torsional model (ch. 6.5-6.7)
    twisted   the coupled two-plane model of the pre-twisted drill (beyond the thesis)
    fluted    the real two-flute section by finite elements, K_t predicted (beyond the thesis)
    regimes   every orbit classified, swept over parameter grids, boundaries located (beyond the thesis)
    explore   the explorer's views and sliders (notebooks/explore.ipynb)
    numerics  shared numerics: Gauss-Legendre quadrature, the DOP853 table, the Magnus step, printing at precision
    delay     stability of delay-differential equations by semi-discretization (beyond the thesis)
    regen     the regenerative drill: lobed holes from the lips' delayed cutting force (beyond the thesis)
    params    the Drill with its Material and Section, units and validation
    standards standard drills: a DIN 338 (ISO 235) jobber drill from its diameter (standard_drill)
    repro     the reproduction bookkeeping, above the physics (which never imports it): the thesis's
              data, every notebook's parameters and run, results records and claims, the figure
              style and save path, the catalogue, chapters 4 and 7's bookkeeping
"""

from importlib import import_module

from .params import STEEL, THESIS_DRILL, Drill, Material, Section  # noqa: F401
from .standards import standard_drill  # noqa: F401  (light: params only)

__version__ = "0.1.0"

_SUBMODULES = (
    "section",
    "static",
    "modal",
    "schematics",
    "lumped",
    "orbit",
    "torsion",
    "coupling",
    "twisted",
    "fluted",
    "regimes",
    "explore",
    "numerics",
    "delay",
    "regen",
    "params",
    "standards",
    "repro",
)
__all__ = ["Drill", "Material", "Section", "STEEL", "THESIS_DRILL", "standard_drill", *_SUBMODULES]


def __getattr__(name):
    """Import submodules on first use, so ``drillcore.static.tip_deflection`` works after ``import drillcore``."""
    if name in _SUBMODULES:
        return import_module(f".{name}", __name__)
    raise AttributeError(f"module 'drillcore' has no attribute {name!r}")
