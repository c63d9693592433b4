"""Stability of linear delay-differential equations x'(t) = A(t) x(t) + B(t) x(t - tau).

A bottom layer beside :mod:`drillcore.numerics` (numpy, scipy and :mod:`drillcore.params` only).

- :mod:`~drillcore.delay.system`: :class:`DelaySystem`, the equation validated once (A and B constant arrays
  or callables of t periodic with T; the delay tau).
- :mod:`~drillcore.delay.semidiscretization`: the monodromy by semi-discretization (Insperger and Stepan,
  Int. J. Numer. Meth. Engng 55 (2002) 503-518 and 61 (2004) 117-141; their book Semi-Discretization for
  Time-Delay Systems, Springer 2011), :func:`monodromy` (multipliers, stability, the critical mode's frequency)
  and :func:`spectral_radius`.
- :mod:`~drillcore.delay.boundary`: the spectral radius over two parameters (:func:`stability_chart`) and
  the boundary rho = 1 traced by scanning and bisecting (:func:`stability_boundary`).
- :mod:`~drillcore.delay.steps`: the independent time-domain route, the method of steps with
  ``solve_ivp`` (:func:`method_of_steps`), for checks.
- :mod:`~drillcore.delay.roots`: the exact route for a constant system, a characteristic root refined by Newton's
  method (:func:`characteristic_root`).
- :mod:`~drillcore.delay.validation`: the engine's checks against exact results as printable results (the Hayes
  equation's spectral radius, the turning lobe minimum; :func:`hayes_check`, :func:`turning_check`).

**The discretisation.** The period T (for a constant system T = tau, the delay) is cut into k = ``steps``
steps h = T / k; the delay spans r = int(tau / h + 1/2) of them, the integer nearest tau / h. A delay that is
no multiple of h is kept exactly by order 1, in its interpolation weights (offset delta = r - tau / h, -1/2 <
delta <= 1/2), and rounded to r h by order 0.
On each step A(t) and B(t) are replaced by their step averages (two-point Gauss-Legendre), the undelayed part
is integrated exactly (one ``scipy.linalg.expm`` of an augmented matrix gives e^{A h} and both integrals) and
the delayed term is

- order 1 (the default; 2004, the "updated" method): interpolated linearly between the two delayed grid
  values y_{i-r}, y_{i-r+1} at t - tau. The multipliers converge as h^2 (measured in the tests: order 2.00).
- order 0 (2002): held at the grid value y_{i-r}. They converge as h (order 0.97-1.00), with errors 60 to 1000
  times larger at k = 10 to 160 (Hayes equation); kept for comparison with zeroth-order results.

**The cost.** The discretised state holds x and the history of the delayed coordinates only (the non-zero
columns of B, d of the n): Phi is N x N with N = n + r d. Building Phi costs k steps of O(n N (n + 2 d))
(and, for time-periodic coefficients, 2 k calls of each callable and k small matrix exponentials in one
vectorised call); the eigenvalues (LAPACK ``geev`` through ``scipy.linalg.eigvals``; eigenvectors too in
:func:`monodromy`, about 1.5 times the cost) are O(N^3) and dominate from N of about 50. For n = 4 with two
delayed coordinates, k = 20 / 50 / 100 gives N = 44 / 104 / 204 and about 0.5 / 2.3 / 9 ms per
:func:`spectral_radius` on one core, of which the eigenvalues take 0.3 / 1.7 / 7.4 ms.
"""

from .boundary import Crossing, StabilityBoundary, StabilityChart, stability_boundary, stability_chart
from .roots import characteristic_residual, characteristic_root
from .semidiscretization import DEFAULT_STEPS, ORDERS, Monodromy, monodromy, monodromy_matrix, spectral_radius
from .steps import Trajectory, method_of_steps
from .system import DelaySystem, as_system
from .validation import ConvergenceCheck, hayes_check, turning_check

__all__ = [
    "DelaySystem",
    "as_system",
    "Monodromy",
    "monodromy",
    "spectral_radius",
    "monodromy_matrix",
    "ORDERS",
    "DEFAULT_STEPS",
    "StabilityChart",
    "stability_chart",
    "Crossing",
    "StabilityBoundary",
    "stability_boundary",
    "Trajectory",
    "method_of_steps",
    "characteristic_root",
    "characteristic_residual",
    "ConvergenceCheck",
    "hayes_check",
    "turning_check",
]
