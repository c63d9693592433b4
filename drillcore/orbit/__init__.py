"""Orbital dynamics of the drill tip in an oversize hole (thesis chapter 4).

The lumped-mass model of section 4.4 (after Basile): the drill tip, of
lateral stiffness K_d, moves in a hole of radial clearance delta; beyond the
clearance the wall pushes back with the work stiffness K_w (eqs 4.7-4.12) and
rubs with friction mu (eqs 4.13-4.17); the cutting imbalance is a radial force
rotating with the drill and amplitude-modulated three times per revolution
(Basile's eqs 4.18/4.19). In the non-dimensional form of eqs 4.40/4.41
(x = X/delta, tau = omega_n t, rho = omega/omega_n, eqs 4.25-4.28), with the
complex coordinate z = x + i y,

    z'' + 2 xi z' + a z + H(r - 1) b (1 + i mu) (1 - 1/r) z = f(tau),
    a = K_d/k = (1 + sqrt(alpha))^2 / (4 alpha)            (eq 4.37)
    b = K_w/k = (1 + sqrt(alpha))^2 / 4                    (eq 4.38)
    f = F/(k delta) [1 - lambda sin(3 rho tau)] e^{i(rho tau + phi)}   (eqs 4.18/4.19)

with r = |z| (eq 4.9). The friction term is the one of eqs 4.40/4.41
(+mu x in the y equation): for a drill turning counter-clockwise the surface
of the drill slides over the wall in +theta, so the friction force on the
drill points in -theta; eq 6.8 prints the opposite sign (see
``discrepancies/ch04.md``).

The package, by concern:

* :mod:`~drillcore.orbit.params` - :class:`OrbitParams` (Table 4.1, SI), :class:`OrbitState` (a state to start
  from), the derived stiffnesses of
  section 4.5 (eqs 4.6, 4.26, 4.27, 4.42, 4.43) and :func:`model_frequencies`;
* :mod:`~drillcore.orbit.model` - the region-wise model: exact free flight, the smooth contact law;
* :mod:`~drillcore.orbit.integrate` - :func:`simulate` and :class:`OrbitIntegrator` (exact free flight,
  DOP853 steps in contact, the switches r = 1 located), the Python loop the compiled one is tested against;
* :mod:`~drillcore.orbit.engine` - the whole orbit compiled (numba): free flight, its wall-crossing root, the
  contact phases of :mod:`~drillcore.orbit.kernel` (the compiled DOP853 contact kernel), the exits;
  :mod:`~drillcore.orbit.sampling` evaluates its record, :mod:`~drillcore.orbit.hole_kernel` cuts the hole and
  fits its minimum zone (compiled);
* :mod:`~drillcore.orbit.results` - :class:`OrbitResult`, which evaluates itself anywhere and draws its
  trajectory and lip locus (``plot_trajectory``, ``plot_lip_locus``);
* :mod:`~drillcore.orbit.reference` - :func:`simulate_reference`, ``solve_ivp`` on eqs 4.40/4.41 as printed;
* :mod:`~drillcore.orbit.hole` - the lip locus and the hole profile it cuts (section 4.6);
* :mod:`~drillcore.orbit.metrics` - hole metrics (lobes, out-of-roundness, offset) and the orbit's shape;
* :mod:`~drillcore.orbit.reruns` - one case rerun with several parameter sets (chapter 8's models).

:mod:`drillcore.repro.ch04_cases`, :mod:`~drillcore.repro.ch04_claims` and :mod:`~drillcore.repro.ch04_figures`
hold the chapter-4 notebook's cases, run cache, tables, claim verdicts and figures: reproduction bookkeeping,
above this package, which never imports them.
"""

from .hole import (
    HoleProfile,
    LipLocus,
    fill_empty_bins,
    hole_profile,
    lip_locus,
    lip_radius,
    minimum_zone,
    revolutions,
)
from .integrate import MAX_DEFAULT_N_OUT, OrbitIntegrator, compiled_available, default_n_out, simulate
from .metrics import HoleHistory, HoleMetrics, OrbitShape, hole_history, hole_metrics, orbit_shape
from .model import RegionModel, free_steady_state
from .params import (
    FORCING_COMPONENTS,
    LIP_ANGLE,
    THESIS_LIP_RADIUS,
    ModelFrequencies,
    OrbitParams,
    OrbitState,
    UnboundedOrbitWarning,
    derived_parameters,
    model_frequencies,
    self_a,
)
from .reference import ReferenceOrbit, rhs_4_40, simulate_reference
from .reruns import OrbitCase, OrbitMetrics, OrbitReruns, orbit_reruns
from .results import WHIRL_CONTACT_PERIODS, FreeFlight, OrbitResult, unbounded_cause

__all__ = [
    "LIP_ANGLE",
    "THESIS_LIP_RADIUS",
    "FORCING_COMPONENTS",
    "UnboundedOrbitWarning",
    "OrbitParams",
    "OrbitState",
    "self_a",
    "derived_parameters",
    "ModelFrequencies",
    "model_frequencies",
    "RegionModel",
    "free_steady_state",
    "FreeFlight",
    "OrbitResult",
    "WHIRL_CONTACT_PERIODS",
    "unbounded_cause",
    "compiled_available",
    "simulate",
    "OrbitIntegrator",
    "MAX_DEFAULT_N_OUT",
    "default_n_out",
    "rhs_4_40",
    "ReferenceOrbit",
    "simulate_reference",
    "LipLocus",
    "lip_radius",
    "lip_locus",
    "HoleProfile",
    "hole_profile",
    "fill_empty_bins",
    "revolutions",
    "minimum_zone",
    "HoleMetrics",
    "hole_metrics",
    "HoleHistory",
    "hole_history",
    "OrbitShape",
    "orbit_shape",
    "OrbitMetrics",
    "OrbitCase",
    "OrbitReruns",
    "orbit_reruns",
]
