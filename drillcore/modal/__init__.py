"""Natural frequencies, mode shapes and harmonic response of the twisted drill (thesis ch. 3).

The drill is the clamped-free Euler-Bernoulli beam of eq 3.1 with the section inertia of eq 2.14
(written with the root phase Phi),

    m d2y/dt2 + d2/dx2 [ E I_zz(x) d2y/dx2 ] = f(x, t),
    I_zz(x) = Izz cos^2(beta x + Phi) + Iyy sin^2(beta x + Phi),

clamped at the shank (x = 0) and free at the tip (x = L). Two independent routes give its natural
frequencies, one module each:

* :mod:`.fe`, the **eigenproblem** (:func:`natural_frequencies`, :func:`modes`, :func:`mode_shapes`):
  Hermite-cubic beam elements with exact element flexibilities; results as :class:`Modes`.
* :mod:`.harmonic`, the **harmonic response**, the thesis's method (section 3.3.1, eqs 3.6-3.10):
  the boundary-value problem at each forcing frequency, its peaks refined to the zeros of the
  characteristic determinant (:func:`harmonic_sweep` -> :class:`Sweep`).

:mod:`.closed_form` holds the uniform cantilever both are verified against, and :mod:`.studies` the
chapter-3 verifications and comparisons (mesh convergence, the missing mass, the phase scan) as
result objects that tabulate, record and plot themselves.

Boundary conditions (section 3.3.1): y(0) = y'(0) = 0, y''(L) = 0 and the tip shear
(E I y'')'(L) = F, i.e. y'''(L) = F / (E I_zz(L)) since y''(L) = 0. The thesis writes the last one
as d3y/dx3 = F, which is not a shear condition (wrong dimension; it scales the amplitude by
E I_zz(L) but leaves the resonance frequencies unchanged). Eqs 3.2 and 3.5 print the inertia as
(Iyy - Izz) cos^2(beta x) + Iyy, which is not eq 2.14; eq 3.4's derivatives are those of eq 2.14 and
we use eq 2.14 throughout (:func:`printed_eq39_resonances` integrates the printed forms for comparison).

Sign convention as :mod:`drillcore.static`: a positive force pushes the tip down, so the static
(omega -> 0) tip response of a unit force is negative and equals
:func:`drillcore.static.tip_deflection`.
"""

from . import closed_form, fe, harmonic, studies
from .closed_form import *  # noqa: F403
from .fe import *  # noqa: F403
from .harmonic import *  # noqa: F403
from .studies import *  # noqa: F403

__all__ = [*closed_form.__all__, *fe.__all__, *harmonic.__all__, *studies.__all__]
