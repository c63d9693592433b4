"""The classification of one orbit (:func:`classify`) and the test of its verdict by a perturbed run.

:func:`classify` measures the orbit (:func:`~drillcore.regimes.steady.measure_compiled`, or the Python route)
and, when it touched the wall, measures it again from a start moved by ``PERTURBATION`` and judges the two
(:func:`verdict`): see :func:`classify`'s docstring for the criterion.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from ..orbit import OrbitParams, OrbitState
from . import core
from .steady import (
    AMPLIFICATION_LIMIT,
    LOBES_SENSITIVE,
    PERTURBATION,
    ClassifyOptions,
    Regime,
    measure,
    measure_compiled,
    sample_step,
)

__all__ = ["classify", "classify_reference", "perturbed_options", "verdict"]


def classify(params: OrbitParams, options: ClassifyOptions | None = None, **fields) -> Regime:
    """Classify the steady state of one orbit of eqs 4.40/4.41 (see :class:`Regime` for the fields).

    **Settle criterion** (stated, then verified). The orbit starts from rest at the hole centre (or from
    ``options.initial``, the spans below then counted from its tau). The span
    skipped is :func:`settle_span`, tau_s = ln(1/settle_tol)/xi (164 tau at xi = 0.07, settle_tol = 1e-5):
    by then every linear transient of the free and of the in-contact oscillator has decayed below settle_tol
    of its start. It is then *verified* on the reduced Poincare section (module docstring): the orbit is
    measured over the next revolution and the points Q_j, every T/3, must repeat to ``period_tol`` (1e-4
    clearances in z and in z'/w_c, w_c = sqrt(a + b)) with some lag q, the pattern seen twice. If they do
    not, the orbit is continued: settle span doubled (at least one more revolution), two revolutions measured
    (lags up to 3); then doubled again with 2 ``max_period`` revolutions measured, within ``max_tau``. An
    orbit that still does not repeat is non-periodic (period 0) and its measured window is re-run from the
    same start state at tol/10: ``chaotic`` when the two depart by more than ``SENSITIVE_TOL`` (the
    chapter-4 notebook's test for chaotic cases, over the measured span).

    **A verdict that rounding can flip** (``perturbations``, on by default). An orbit that never came within
    ``NEAR_WALL`` (1 %) of the wall, start-up included, is the closed-form linear solution throughout: a
    perturbation at rounding level changes it at rounding level, so its class stands. An orbit that touched
    the wall (or came that near) went through the contact switch, where the model is not smooth: grazing
    contacts and the friction-driven whirl make its end state depend on how the switches fall. It is
    classified once more, from a start moved by ``PERTURBATION`` (1e-12 clearance), and the two orbits
    compared: if they come apart by more than ``AMPLIFICATION_LIMIT`` (1e6) times the perturbation - the
    dynamics amplify a difference so much that a rounding-level one reaches the contact switch's decisions -
    or the run ends in another contact class, the cell is 'sensitive'; if they agree on the class but not on
    the lobe count, the lobes are ``LOBES_SENSITIVE``. The amplification is a property of the orbit, not a
    draw of which class a perturbed start falls in, so the verdict is the same on any machine.

    **Measured span**: one revolution for a period-1 orbit (more when a longer period or none was found).
    The hole is the envelope cut by both lips over the measured span (:func:`drillcore.orbit.hole_profile`,
    ``n_theta`` bins); ``whirl``/``frequency_ratio`` come from the Fourier transform of z over the last whole
    period (the whole measured span when non-periodic).

    ``options`` is a :class:`ClassifyOptions`, or give its fields as keywords: ``radius`` lip radius D/2 [m]
    (default the thesis drill's 6.5 mm, whose Table 4.1 parameters are OrbitParams' defaults - give your
    drill's), ``lip_angle`` [rad], ``tol`` (contact steps, default
    1e-9), ``settle_tol``, ``period_tol``, ``max_period`` [revolutions], ``max_tau``, ``n_theta``,
    ``sensitivity`` (run the tol/10 test), ``r_limit`` [clearances], ``initial`` (an
    :class:`~drillcore.orbit.OrbitState` to start from).

    **Computed** in one compiled call (:func:`drillcore.regimes.core.classify_orbit`: the orbit, the Poincare
    section, the tol/10 rerun, the samples and the hole profile), then one FFT for the whirl and the hole
    metrics (:func:`drillcore.orbit.hole_metrics`); :func:`classify_reference` is the same classification by
    the Python route, the reference it is tested against. A free orbit is its closed form throughout (no
    Runge-Kutta step; see :mod:`drillcore.orbit.engine`), so its classification is exact to rounding.
    """
    if not isinstance(params, OrbitParams):
        raise ValueError(f"params must be an OrbitParams, got {type(params).__name__}")
    if options is not None and fields:
        raise ValueError(f"give a ClassifyOptions or its fields ({', '.join(fields)}), not both")
    o = ClassifyOptions(**fields) if options is None else options
    one = measure_compiled if core.available() else functools.partial(measure, compiled=False)
    return _tested(params, o, one)


def _tested(p: OrbitParams, o: ClassifyOptions, one) -> Regime:
    """``one(p, o)`` -> :class:`~drillcore.regimes.steady.Measured`; an orbit that touched the wall is run again from the start of
    :func:`perturbed_options` and the two compared (:func:`verdict`)."""
    run = one(p, o)
    if not (run.touched and o.perturbations):
        return run.regime
    label, po = perturbed_options(o)
    other = one(p, po)
    t1 = min(run.t1, other.t1)
    t = np.linspace(run.t0, t1, max(2, int(math.ceil((t1 - run.t0) / sample_step(p))) + 1))
    z = run.z(t)
    inside = np.abs(z) <= 2.0  # beyond two clearances an unbounded orbit is only growing
    apart = float(np.max(np.abs(z[inside] - other.z(t[inside])))) if inside.any() else 0.0
    return verdict(run.regime, label, other.regime, apart / PERTURBATION)


def perturbed_options(o: ClassifyOptions) -> tuple:
    """(label, ClassifyOptions) of the run that tests a verdict: the start moved by ``PERTURBATION`` clearances
    at 45 degrees. It is not tested again, and a non-periodic run is not rerun at tol/10 (``sensitivity``
    off): :func:`verdict` reads its contact class and lobes, which that rerun does not change, never its
    ``chaotic`` flag."""
    start = OrbitState() if o.initial is None else o.initial
    shifted = OrbitState(start.tau, start.z + PERTURBATION * complex(math.sqrt(0.5), math.sqrt(0.5)), start.v)
    return f"z0 + {PERTURBATION:.0e}", dataclasses.replace(o, initial=shifted, perturbations=False, sensitivity=False)


def verdict(nominal: Regime, label: str, other: Regime, amplification: float) -> Regime:
    """The nominal classification judged against the run from the perturbed start (``label``, its Regime
    ``other``, and how far the two orbits came apart over the perturbation's size, ``amplification``):
    'sensitive' when the perturbation grew past ``AMPLIFICATION_LIMIT`` or the run ends in another contact
    class; else lobes ``LOBES_SENSITIVE`` when it cuts another lobe count. ``variants`` says what the run gave."""
    lobes = f" {other.lobes}" if other.lobes >= 0 else ""
    variants = f"{label}: {other.contact}{lobes}, apart x{amplification:z.0e}"
    changes = {"amplification": float(amplification), "variants": variants}
    if other.contact != nominal.contact or not amplification <= AMPLIFICATION_LIMIT:
        changes["contact"] = "sensitive"
    elif other.lobes != nominal.lobes:
        changes["lobes"] = LOBES_SENSITIVE
    return dataclasses.replace(nominal, **changes)


def classify_reference(
    params: OrbitParams, options: ClassifyOptions | None = None, *, compiled: bool = False, **fields
) -> Regime:
    """:func:`classify` by the Python route, the reference the compiled classification is tested against:
    :class:`~drillcore.orbit.OrbitIntegrator` advanced attempt by attempt (``compiled=False``: the Python loop
    of eqs 4.40/4.41; True: the compiled engine) and every measurement by the public functions on the
    :class:`~drillcore.orbit.OrbitResult` (``evaluate``, :func:`drillcore.orbit.hole_profile`, which sample
    compiled where numba imports: tests/test_orbit_compiled.py holds those to their numpy formulas)."""
    if not isinstance(params, OrbitParams):
        raise ValueError(f"params must be an OrbitParams, got {type(params).__name__}")
    if options is not None and fields:
        raise ValueError(f"give a ClassifyOptions or its fields ({', '.join(fields)}), not both")
    o = ClassifyOptions(**fields) if options is None else options
    return _tested(params, o, functools.partial(measure, compiled=compiled))
