"""Torsional stiffness of twist drills (thesis ch. 5) and their torsional vibration (ch. 6).

Parameters -> run -> result:

* :mod:`.measurements` - the eight torque-twist slopes of section 5.2 (eqs 5.1-5.4, figures 5.5-5.12), the
  direction differences and the K_t ~ D^n fits.
* :mod:`.stiffness` - the K_t a chapter uses (:func:`drill_torsional_stiffness`), what the strip
  idealisation implies (beyond the thesis, figure B5.2), the lumped J and C_d, and K_s(t) of eqs 6.2-6.5
  (:func:`system_stiffness`).
* :mod:`.cutting` - the mean cutting torque (two empirical formulas) and T (1 - lambda sin wt) of eq 6.6.
* :mod:`.parameters` - :class:`TorsionParams` (eq 6.6, frozen, validated, SI) and :class:`Solver`.
* :mod:`.integrators` - the Magnus exponential integrator, its dense windows, scipy's Radau.
* :mod:`.vibration` - :func:`simulate` -> :class:`TorsionResult`, :func:`simulate_exact`,
  :func:`quasi_static`, :func:`response_extremes` (sections 6.2-6.4).
* :mod:`.study` - figures 6.2-6.9 and B6.1 and the section-6.4 claims (:func:`response_study`).
* :mod:`.schematics` - figure 6.1.

The bending-torsion coupling of sections 6.5-6.7 (the chapter-4 orbit fed to eq 6.11, figures 6.10-6.22) and
chapter 6's parameters derived in the open are :mod:`drillcore.coupling`: it needs the orbit, which builds on
this package's K_t.

Readings of the thesis (discrepancies/ch06.md): the "theta" of the stiffness intervals is the spindle phase
omega t; eq 6.5 as printed lowers the stiffness, we use K_t + K_c |sin omega t|; eq 6.13 repeats the K_c term
on theta_c, we integrate K_s(t) (theta + theta_c) (eq 6.11 expanded correctly).
"""

from .cutting import CuttingConditions, drilling_torque, drilling_torque_catalogue, torque
from .measurements import (
    DIFFERENCE_BASES,
    TORSION_TESTS,
    DiameterLaw,
    DirectionDifferences,
    PowerLawFit,
    TorsionTest,
    diameter_law,
    direction_difference,
    direction_differences,
    measured_kt,
    measured_test,
    power_law_fit,
    slope_to_stiffness,
    tested_diameters_mm,
    tests_table,
)
from .parameters import METHODS, MIN_STEPS_PER_REV, Solver, TorsionParams
from .schematics import plot_spring_schematic
from .stiffness import (
    INERTIA_SECTIONS,
    MODELS,
    PRETWIST_MODELS,
    DrillStiffness,
    StripComparison,
    damping_coefficient,
    drill_torsional_stiffness,
    equivalent_strip_thickness,
    natural_frequency,
    polar_moment,
    pretwist_stiffening,
    rect_torsion_constant,
    rect_torsion_constant_roark,
    shear_modulus,
    solid_shaft_stiffness,
    strip_comparison,
    strip_torsional_stiffness,
    system_stiffness,
    tip_inertia,
)
from .study import (
    ResponseClaim,
    ResponseStudy,
    RingingStudy,
    plot_stiffness,
    plot_torque,
    response_study,
    ringing_study,
)
from .vibration import (
    ENGAGEMENT_READINGS,
    Extremes,
    TorsionResult,
    quasi_static,
    quasi_static_peak_suppression,
    response_extremes,
    simulate,
    simulate_exact,
)

__all__ = [
    # chapter 5: the tests and their fits
    "TorsionTest",
    "TORSION_TESTS",
    "DIFFERENCE_BASES",
    "slope_to_stiffness",
    "measured_test",
    "measured_kt",
    "tests_table",
    "tested_diameters_mm",
    "direction_difference",
    "DirectionDifferences",
    "direction_differences",
    "PowerLawFit",
    "power_law_fit",
    "DiameterLaw",
    "diameter_law",
    # stiffness
    "DrillStiffness",
    "drill_torsional_stiffness",
    "shear_modulus",
    "rect_torsion_constant",
    "rect_torsion_constant_roark",
    "PRETWIST_MODELS",
    "pretwist_stiffening",
    "strip_torsional_stiffness",
    "equivalent_strip_thickness",
    "solid_shaft_stiffness",
    "StripComparison",
    "strip_comparison",
    "INERTIA_SECTIONS",
    "polar_moment",
    "tip_inertia",
    "damping_coefficient",
    "natural_frequency",
    "MODELS",
    "system_stiffness",
    # cutting torque
    "drilling_torque",
    "drilling_torque_catalogue",
    "torque",
    "CuttingConditions",
    # parameters -> run -> result
    "TorsionParams",
    "Solver",
    "METHODS",
    "MIN_STEPS_PER_REV",
    "TorsionResult",
    "simulate",
    "simulate_exact",
    "quasi_static",
    "ENGAGEMENT_READINGS",
    "quasi_static_peak_suppression",
    "Extremes",
    "response_extremes",
    # chapter-6 studies and figures
    "plot_stiffness",
    "plot_torque",
    "ResponseClaim",
    "ResponseStudy",
    "response_study",
    "RingingStudy",
    "ringing_study",
    "plot_spring_schematic",
]
