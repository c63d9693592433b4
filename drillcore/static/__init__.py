"""Static bending of the twisted drill as a cantilever with a tip load (thesis ch. 2).

The drill is clamped at the shank end x = 0 and loaded at the tip x = L by a
force ``force`` [N] in the fixed vertical direction. The thesis's bending
equation (eq 2.15) with the section inertia of eq 2.14,

    y''(x) = -F (L - x) / (E I_zz(x)),
    I_zz(x) = Izz cos^2(beta x + Phi) + Iyy sin^2(beta x + Phi),

is solved two independent ways:

* ``method="quad"``: the curvature is integrated twice by composite
  Gauss-Legendre quadrature (panels sized from the analytic strip of
  1/I_zz, see :func:`drillcore.section.singularity_distance`), so the tip
  deflection is -F/E * int_0^L (L-x)^2 / I_zz(x) dx.
* ``method="bvp"``: the boundary-value problem of eq 2.16 is handed to
  :func:`scipy.integrate.solve_bvp`, as the thesis did with Matlab's BVP
  solver. State (y, y', M, V) with y'' = M/(E I_zz), M' = V, V' = 0 and the
  four cantilever conditions y(0) = y'(0) = 0, M(L) = 0, V(L) = F. (The
  thesis writes the last one as d^3y/dx^3 = F, which is not dimensionally a
  shear condition; the shear (E I y'')' = F is what a tip load imposes.)

Sign convention: every deflection here is y, measured along the fixed upward axis Y, and a
positive ``force`` pushes the tip down (along -Y), so the deflection of a downward load is negative,
as the thesis prints it. (:func:`drillcore.twisted.tip_displacement` instead measures the tip's
displacement along the load and across it, positive along the load: the same tip of a unit downward
load is ``-tip_deflection`` there.)

The package: :mod:`~drillcore.static.bending` (the two routes, the phase and characteristic-length results) and
:mod:`~drillcore.static.studies` (chapter 2's studies behind its figures: quadrature convergence, the phase
sweeps, the characteristic curves, each a result that records and plots itself).
"""

from . import studies
from .bending import (
    CHARACTERISTIC_DEFINITIONS,
    CURVE_QUANTITIES,
    METHODS,
    SMALL_DEFLECTION_LIMIT,
    CriticalLengths,
    DeflectionCurve,
    LargeDeflectionWarning,
    PhaseExtremes,
    bvp_solution,
    cantilever_tip_deflection,
    characteristic_phase,
    characteristic_tip_deflection,
    check_small_deflection,
    critical_lengths,
    curvature,
    deflection_curve,
    eq217_G,
    eq217_tip_deflection,
    local_extrema,
    panel_count,
    phase_extremes,
    tip_deflection,
    tip_deflection_bvp,
    tip_deflection_quadrature,
    tip_deflection_vs_phase,
    uniform_cantilever_curve,
)

__all__ = [
    "METHODS",
    "cantilever_tip_deflection",
    "uniform_cantilever_curve",
    "panel_count",
    "curvature",
    "tip_deflection",
    "LargeDeflectionWarning",
    "SMALL_DEFLECTION_LIMIT",
    "check_small_deflection",
    "tip_deflection_quadrature",
    "tip_deflection_bvp",
    "bvp_solution",
    "tip_deflection_vs_phase",
    "DeflectionCurve",
    "deflection_curve",
    "CURVE_QUANTITIES",
    "PhaseExtremes",
    "phase_extremes",
    "CHARACTERISTIC_DEFINITIONS",
    "characteristic_phase",
    "characteristic_tip_deflection",
    "eq217_G",
    "eq217_tip_deflection",
    "local_extrema",
    "CriticalLengths",
    "critical_lengths",
    "studies",
]
