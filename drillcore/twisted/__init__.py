"""The coupled two-plane Euler-Bernoulli model of the pre-twisted drill (beyond the thesis).

Chapters 2 and 3 bend the drill in the plane of the load only, with the
second moment I_zz(x) of eq 2.14. But a twisted strip's principal axes turn
along its length, so in the fixed frame its inertia tensor

    I(x) = [[I_zz(x), I_zy(x)],          I_zz(x) = Izz c^2 + Iyy s^2
            [I_zy(x), I_yy(x)]],         I_yy(x) = Izz s^2 + Iyy c^2
                                         I_zy(x) = (Izz - Iyy) s c,   c, s = cos, sin(beta x + Phi)

(eqs 2.3/2.4 with theta = beta x + Phi) has a product term, and a load in one
plane bends the drill in both. This module keeps it.

Frames and signs
----------------
x runs along the drill from the clamped shank (x = 0) to the tip (x = L).
The transverse frame is the *load frame*: e1 along the tip load, e2 = e_x x e1
(e1 turned by +90 deg about the drill axis). ``phase`` Phi is the angle from the
reference direction to the section's thin (weak-axis) direction at the root,
``load_angle`` psi the angle from the reference direction to the load, both
positive in the same sense as the twist (positive pitch: the thin direction
turns from e1 towards e2 as x grows). Relative to the load, the section at x
is turned by theta(x) = beta x + Phi - psi, and its thin direction is
n = (cos theta, sin theta), its wide direction t = (-sin theta, cos theta), so

    I(x) = Izz n n^T + Iyy t t^T,    I_ab = int r_a r_b dA    (a, b = 1, 2).

The displacement u = (v, w) is taken along (e1, e2). With the axial strain
eps = -(r . u''), the stress resultants *labelled by the displacement they
resist*, m_a = -int sigma r_a dA, satisfy m = E I(x) u''. This is the pairing
that keeps the product term's sign straight: m_1 (the classical M_z) goes with
v'' and m_2 with w'', and it is symmetric, so the off-diagonal I_zy appears with
the same sign in both rows. (Written with the moment *vector* components
(M_y, M_z) instead, one component changes sign, which is the usual trap.)
Moment equilibrium of the part beyond x under the tip load F gives
m(x) = (L - x) F, so the curvature vector is

    u''(x) = (L - x) / E * I(x)^{-1} F,        u(L) = (1/E) int_0^L (L - x)^2 I(x)^{-1} dx F.

Positive components move with the load (chapter 2 prints the along-load
deflection of a downward load as a negative number: ``static.tip_deflection``
equals ``-tip_displacement(...)[0]`` of the single-plane switch).

The single-plane model of chapters 2 and 3 is the same equation with the
off-diagonal term of I(x) in the load frame dropped (``coupling=False``): then
v'' = F (L - x) / (E I_zz(x)), exactly eq 2.15, and w = 0. Physically it is the
drill with its tip and every section restrained from moving across the load.
Because n^T I^{-1} n >= 1 / (n^T I n) (Cauchy-Schwarz), the single-plane model
is always the stiffer one.

Routes
------
Statics: Gauss-Legendre quadrature of the curvature (the chapter-2 nodes,
``numerics.gauss_legendre``/``static.panel_count``), ``solve_bvp`` on the vector BVP (the
chapter-2 BVP of eq 2.16 with a vector state), and, for the coupled model, the
closed form of the integral (I^{-1} is a trigonometric polynomial in x).

Vibration (eq 3.1 with the tensor: m u_tt + (E I(x) u'')'' = 0): a two-plane
Hermite-cubic finite-element model (4 DOF per node: v, v', w, w'; the full
tensor at Gauss points), a Legendre-Ritz method (spectral, coupled model), and a
shooting route: the determinant of the free-end conditions of the harmonic ODE,
swept in frequency and polished with brentq. All are written in the dimensionless variables xi = x/L,
I/Izz, lambda = omega^2 m L^4 / (E Izz), so any consistent unit system works.

Package layout (one submodule per concern): :mod:`.frames` (the tensor in the load frame, validation), :mod:`.statics`
(tip displacement, compliance, deflection curves), :mod:`.fe` (the Hermite FE model),
:mod:`.spectral` (Legendre-Ritz, shooting), :mod:`.vibration` (frequencies, mode shapes,
receptance), :mod:`.compare`, :mod:`.sweeps` and :mod:`.modal_sweeps` (the two models side by side: the
results the ch08 notebook prints and draws). Chapter 4's parameters of both models are
:mod:`drillcore.lumped` (:func:`drillcore.lumped.model_pair`), their orbits :func:`drillcore.orbit.orbit_reruns`.
"""

from .compare import (
    AGREEMENT,
    Difference,
    DifferenceTable,
    RouteCheck,
    TipCase,
    TipCases,
    agreement,
    first_crossing,
    pct,
    tip_cases,
    uniform_frequencies,
    verify_routes,
)
from .fe import ELEMENTS_PER_HALF_PITCH, FE_GAUSS, MIN_ELEMENTS, anisotropy, default_elements, fe_matrices
from .frames import curvature, describe_twist, inertia_in_load_frame
from .modal_sweeps import (
    AnisotropyLimits,
    FrequencySweep,
    PhaseRanges,
    PhaseShare,
    PitchFrequencies,
    Receptance,
    SinglePlaneError,
    TwoPlaneComparison,
    frequency_sweep,
    phase_ranges,
    pitch_frequencies,
    receptance,
    single_plane_error,
    two_plane_comparison,
)
from .spectral import ritz_eigenvalues, shooting_eigenvalues
from .statics import (
    STATIC_METHODS,
    TwoPlaneDeflection,
    characteristic_tip_displacement,
    compliance_matrix,
    deflection_curve,
    lateral_stiffness,
    tip_displacement,
    tip_displacement_vs_phase,
)
from .sweeps import (
    CharacteristicCurve,
    CharacteristicCurves,
    OutOfPlane,
    PhaseSweep,
    PitchExtremes,
    TransitionZones,
    characteristic_curves,
    out_of_plane,
    phase_sweep,
)
from .vibration import MODAL_METHODS, ModeShapes, mode_shapes, natural_frequencies, tip_receptance

__all__ = [
    "STATIC_METHODS",
    "MODAL_METHODS",
    "MIN_ELEMENTS",
    "ELEMENTS_PER_HALF_PITCH",
    "FE_GAUSS",
    "inertia_in_load_frame",
    "curvature",
    "describe_twist",
    "tip_displacement",
    "tip_displacement_vs_phase",
    "compliance_matrix",
    "TwoPlaneDeflection",
    "deflection_curve",
    "characteristic_tip_displacement",
    "lateral_stiffness",
    "anisotropy",
    "default_elements",
    "fe_matrices",
    "ModeShapes",
    "natural_frequencies",
    "mode_shapes",
    "tip_receptance",
    "ritz_eigenvalues",
    "shooting_eigenvalues",
    "AGREEMENT",
    "agreement",
    "pct",
    "first_crossing",
    "uniform_frequencies",
    "RouteCheck",
    "verify_routes",
    "TipCase",
    "TipCases",
    "tip_cases",
    "Difference",
    "DifferenceTable",
    "PitchExtremes",
    "PhaseSweep",
    "phase_sweep",
    "OutOfPlane",
    "out_of_plane",
    "CharacteristicCurve",
    "TransitionZones",
    "CharacteristicCurves",
    "characteristic_curves",
    "FrequencySweep",
    "frequency_sweep",
    "PitchFrequencies",
    "pitch_frequencies",
    "PhaseRanges",
    "phase_ranges",
    "Receptance",
    "receptance",
    "AnisotropyLimits",
    "PhaseShare",
    "SinglePlaneError",
    "single_plane_error",
    "TwoPlaneComparison",
    "two_plane_comparison",
]
