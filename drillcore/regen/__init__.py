"""The regenerative drill (beyond the thesis): lobed holes as an output of the cutting mechanics, not an input.

The thesis's lumped drill (eqs 4.40/4.41, :mod:`drillcore.orbit`) is kept exactly: non-dimensional x = X/delta,
tau = omega_n t, rho = omega/omega_n, z = x + i y,

    z'' + 2 xi z' + a z + H(r - 1) b (1 + i mu) (1 - 1/r) z = f(tau) + g(tau),

a = K_d/k, b = K_w/k (eqs 4.37/4.38), f Basile's rotating force (1 - lambda sin 3 rho tau) e^{i(rho tau + phi)}
F/(k delta) (eqs 4.18/4.19). Added is g, the force of the two lips on the drill, divided by k delta as eq 4.36 is.

**The lips' force, derived.** Lip 1 lies along e^{i theta}, theta = rho tau + phi + lip angle (pi/2: the lips
perpendicular to the imbalance, section 4.2), lip 2 along -e^{i theta}. Each cuts the cone the other left half a
revolution earlier, tau_d = pi / rho, so a lateral displacement changes lip 1's radial engagement by
h_1 = Re[(z(tau) - z(tau - tau_d)) e^{-i theta}] and lip 2's by h_2 = -h_1 (its direction is reversed). The force on a
lip is along it (radial, K_r) and across it (tangential, against the cut, K_t), F_j = -(K_r + i K_t) h_j e_j, with
e_1 = e^{i theta} = -e_2, so both lips push alike and, with Re(q) = (q + conj q)/2,

    g_cut = -2 K Re[D e^{-i theta}] e^{i theta} = -K [D + conj(D) e^{2 i theta}],    D = z(tau) - z(tau - tau_d),

K = (K_r + i K_t)/k: an isotropic regenerative term plus one that turns at 2 rho, a coefficient periodic with
tau_d itself. The flank's rubbing is written the same way with the lip's radial velocity Re(z' e^{-i theta}) (the
drill centre's velocity along the lip; a static offset rubs nothing) in place of h: g_rub = -G [z' + conj(z')
e^{2 i theta}], G = gamma_r (1 + i mu_f). In the drill's frame, w = z e^{-i theta} = u + i v, both are constant:
g e^{-i theta} = -2 K (u + u(tau - tau_d)) - 2 G (u' - rho v) (:mod:`~drillcore.regen.linear`).

**The coefficients** (:mod:`~drillcore.regen.params`, each a parameter of :class:`RegenParams`):

* ``cutting_stiffness`` k_c = K_t [N/m], a lip's tangential force per unit radial engagement, from Kienzle's
  specific cutting force with the project's chapter-6 values (k_c1 = 1350 N/mm^2, m_c = 0.21, ISCAR's table; feed
  0.2 mm/rev), the lip length (D/2)/sin kappa and the cone's projection cos kappa (kappa = 59 degrees): 6977 N/mm
  for the 13 mm drill (:func:`lip_cutting_stiffness`);
* ``cross_coupling`` K_t/K_r = 1/(r_n cos kappa) = 3.88 with r_n = 0.5, the edge-normal over the tangential
  specific force (our assumption: no source we could read gives it; :func:`cross_coupling_ratio`);
* ``process_damping`` C_pd [N] and ``flank_friction`` mu_f: the flank's rubbing (Fujii, Marui and Ema 1986, Part 2:
  "the frictional force occurring due to the interference between the flank surface of the major cutting edge and
  the workpiece surface"; Bayly, Lamar and Calvert 2002: "cutting and 'rubbing' forces"), gamma_r = C_pd/(k R rho):
  no value is available to us, so both default to 0 (the pure regenerative model) and the notebook shows what
  they change.

The lips stay in the cut while |D| cos kappa is below the chip thickness (f/2) sin kappa = 86 um, i.e. for lateral
motions up to about 4 clearances: the force law is linear wherever the drill is inside its hole.

**What is computed.** :func:`stability` (the homogeneous equation, r < 1: the centred drill; the spectral radius by
:mod:`drillcore.delay`, both frames, the critical root refined exactly; the whirl direction and frequency from the
critical mode; the lobes it cuts, :func:`hole_lobes`), :func:`stability_chart` and :func:`stability_boundary`
(over speed x cutting stiffness), :func:`simulate` (the time domain with the wall and the delay history; compiled
DOP853, :mod:`~drillcore.regen.kernel`) and :func:`simulate_reference` (its ``solve_ivp`` reference),
:class:`RegenResult` (evaluates itself like an :class:`~drillcore.orbit.OrbitResult`: the project's
:func:`~drillcore.orbit.hole_profile` cuts its hole), and the studies :func:`linear_checks` (time domain against
the linear prediction) and :func:`compare_mechanisms` (the regenerative model's holes beside the thesis model's).

**The papers' statements we found** (abstracts only; no number of theirs is used here): Fujii, Marui and Ema,
"Whirling vibration in drilling. Part 1" (J. Eng. Ind. 108 (1986) 157-162, asmedigitalcollection.asme.org): an
elliptical orbit, self-excited, "accompanied by a phase lag with respect to the revolution of the workpiece", its
energy from "the regenerative effect at the major cutting edge, while the chisel edge acts to dampen the vibration";
Part 2 (108 (1986) 163-168, scilit.com): the whirl is "a regenerative chatter vibration" of the major cutting edge
and the flank's friction, its frequency "considerably lower than the natural frequency of the system", and "the odd
number polygon is produced by the regenerative effect"; Bayly, Lamar and Calvert, "Low-frequency regenerative
vibration and the formation of lobed holes in drilling" (J. Manuf. Sci. Eng. 124 (2002) 275-285,
asmedigitalcollection.asme.org): vibrations "at frequencies near multiples of the rotation frequency, even when
these are much lower than the system's first natural frequency", a quasi-static model (inertia and damping
neglected) whose unstable modes are "retrograde 'whirling' modes" of a discrete state-transition matrix; Roukema
and Altintas, "Generalized modeling of drilling vibrations. Part I" (Int. J. Mach. Tools Manuf. 47 (2007)
1455-1473, a scribd.com copy of the first page): whirling "due to lateral drill deflections", the hole wall formed
"by imposing commonly observed whirling motion on the drill", lateral chatter treated apart; Part II (chatter
stability in the frequency domain): its title only.
"""

from .chart import RegenChart, StabilityBoundary, stability_boundary, stability_chart
from .integrate import DEFAULT_TOL, R_LIMIT, simulate, simulate_reference
from .linear import (
    FRAMES,
    LinearStability,
    convergence,
    default_steps,
    exact_exponent,
    fixed_frame_components,
    frequency_bound,
    hole_lobes,
    linear_system,
    stability,
)
from .params import (
    CROSS_COUPLING,
    FEED,
    KC1,
    LIP_CUTTING_STIFFNESS,
    MC,
    NORMAL_FORCE_RATIO,
    POINT_ANGLE,
    RegenParams,
    cross_coupling_ratio,
    lip_cutting_stiffness,
)
from .results import RegenResult, WhirlSpectrum
from .studies import LinearCheck, MechanismComparison, MechanismRow, compare_mechanisms, linear_checks

__all__ = [
    "RegenParams",
    "lip_cutting_stiffness",
    "cross_coupling_ratio",
    "KC1",
    "MC",
    "FEED",
    "POINT_ANGLE",
    "NORMAL_FORCE_RATIO",
    "LIP_CUTTING_STIFFNESS",
    "CROSS_COUPLING",
    "FRAMES",
    "linear_system",
    "frequency_bound",
    "default_steps",
    "stability",
    "LinearStability",
    "exact_exponent",
    "convergence",
    "hole_lobes",
    "fixed_frame_components",
    "RegenChart",
    "stability_chart",
    "StabilityBoundary",
    "stability_boundary",
    "simulate",
    "simulate_reference",
    "DEFAULT_TOL",
    "R_LIMIT",
    "RegenResult",
    "WhirlSpectrum",
    "LinearCheck",
    "linear_checks",
    "MechanismRow",
    "MechanismComparison",
    "compare_mechanisms",
]
