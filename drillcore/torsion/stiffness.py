"""Torsional stiffness (chapters 5 and 6): the drill's K_t, what the strip idealisation implies, and K_s(t).

* :func:`drill_torsional_stiffness`: the K_t a chapter uses for a drill (given, measured, or the chapter-5 fit).
* Beyond the thesis (section 5.2's comparison): :func:`rect_torsion_constant` and
  :func:`strip_torsional_stiffness` give the G J / L that the D x b strip of chapters 2-4 implies, with and
  without the stiffening of a pre-twisted strip; :func:`strip_comparison` sets them beside the measured K_t.
* The lumped model's J and C_d (not given by the thesis): :func:`tip_inertia`, :func:`damping_coefficient`.
* :func:`system_stiffness`: K_s(t) of the linear, bilinear (6.2.1, eqs 6.2-6.3) and linear-plus-half-sine
  (6.2.2, eqs 6.4-6.5) models. "theta" in the intervals 0 < theta <= pi, pi < theta <= 2 pi is read as the
  spindle phase omega t (mod 2 pi); eq 6.5 as printed lowers the stiffness (sin < 0 there), so we use
  K_t + K_c |sin omega t| (``as_printed=True`` gives the literal formula; discrepancies/ch06.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ..numerics.axes import axes_or_new
from ..params import (
    GPA,
    MM,
    THESIS_DRILL,
    Drill,
    require_choice,
    require_finite,
    require_int,
    require_nonnegative,
    require_positive,
)
from .measurements import TORSION_TESTS, measured_test, power_law_fit

__all__ = [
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
    "high_half",
    "system_stiffness",
    "stiffness_and_derivatives",
]


@dataclass(frozen=True)
class DrillStiffness:
    """The torsional stiffness a chapter uses for a drill, and where it comes from."""

    kt: float  #: K_t [N m/rad]
    source: str  #: 'given', 'measured' or 'fit'
    note: str  #: one line for the notebook, saying which

    def to_record(self) -> dict:
        return {"kt_Nm_per_rad": self.kt, "source": self.source, "note": self.note}


def drill_torsional_stiffness(
    diameter_mm: float, kt_Nm_per_rad: float | None = None, direction: str = "cutting"
) -> DrillStiffness:
    """K_t of a drill of diameter ``diameter_mm`` for chapters 4, 6 and 8.

    Given (``kt_Nm_per_rad``): used as it is. Otherwise, at a tested diameter (10.5, 11, 12, 13 mm) the
    measured stiffness of section 5.2 in ``direction`` (the thesis's 13 mm, cutting direction, is eq 5.4);
    at any other diameter the chapter-5 power law K_t = c D^n fitted (log-log least squares) to the four
    measured stiffnesses in ``direction``, evaluated at D; outside the tested 10.5-13 mm the note says
    it is an extrapolation. K_t is measured, not computed from the section, so it has no other route.
    """
    if kt_Nm_per_rad is not None:
        kt = require_positive("kt_Nm_per_rad", kt_Nm_per_rad)
        return DrillStiffness(kt, "given", f"K_t = {kt:z.4g} N m/rad (given)")
    D = require_positive("diameter_mm", diameter_mm)
    tested = [t for t in TORSION_TESTS if t.direction == direction and math.isclose(t.diameter_mm, D)]
    if tested:
        t = tested[0]
        return DrillStiffness(
            t.stiffness,
            "measured",
            f"K_t = {t.stiffness:z.4f} N m/rad: measured, {D:zg} mm drill, {direction} direction (eq {t.equation})",
        )
    rows = [t for t in TORSION_TESTS if t.direction == direction]
    fit = power_law_fit([t.diameter_mm for t in rows], [t.stiffness for t in rows])
    kt = float(fit.predict(D))
    lo, hi = min(t.diameter_mm for t in rows), max(t.diameter_mm for t in rows)
    where = "within" if lo <= D <= hi else "an extrapolation beyond"
    return DrillStiffness(
        kt,
        "fit",
        f"K_t = {kt:z.4f} N m/rad: the chapter-5 fit K_t = c D^{fit.exponent:z.3f} of the "
        f"four measured drills ({direction} direction) at D = {D:zg} mm, {where} the "
        f"tested {lo:zg}-{hi:zg} mm",
    )


def shear_modulus(E: float, nu: float = 0.3) -> float:
    """G = E / (2 (1 + nu)) [Pa] (isotropic; nu = 0.3 for tool steel)."""
    E = require_positive("E", E)
    nu = require_finite("nu", nu)
    if not -1.0 < nu < 0.5:
        raise ValueError(f"nu must satisfy -1 < nu < 0.5, got {nu!r}")
    return E / (2.0 * (1.0 + nu))


def rect_torsion_constant(a: float, b: float, n_terms: int = 500) -> float:
    """Saint-Venant torsion constant of a solid a x b rectangle [m^4] (exact series).

    J = (a b^3 / 3) [1 - (192 / pi^5) (b / a) sum_{n odd} tanh(n pi a / 2 b) / n^5],
    a >= b (the arguments may come in either order). Timoshenko & Goodier, Theory of
    Elasticity, sec. 109. The thin-strip limit is a b^3 / 3; the square 0.1406 a^4.
    """
    a = require_positive("a", a)
    b = require_positive("b", b)
    n_terms = require_int("n_terms", n_terms, minimum=1)
    a, b = max(a, b), min(a, b)
    n = 2.0 * np.arange(n_terms) + 1.0
    s = np.sum(np.tanh(n * np.pi * a / (2.0 * b)) / n**5)
    return a * b**3 / 3.0 * (1.0 - 192.0 / np.pi**5 * (b / a) * s)


def rect_torsion_constant_roark(a: float, b: float) -> float:
    """Roark's closed-form approximation a b^3 [1/3 - 0.21 (b/a)(1 - b^4 / 12 a^4)] (second route, ~0.1 %)."""
    a = require_positive("a", a)
    b = require_positive("b", b)
    a, b = max(a, b), min(a, b)
    return a * b**3 * (1.0 / 3.0 - 0.21 * (b / a) * (1.0 - b**4 / (12.0 * a**4)))


PRETWIST_MODELS = ("none", "small-twist", "helical-fibre")


def _rect_moments(D: float, b: float):
    """(A, I_p, I_4) of the D x b rectangle about its centre: int dA, int r^2 dA, int r^4 dA."""
    A = D * b
    Ip = b * D**3 / 12.0 + D * b**3 / 12.0
    I4 = b * D**5 / 80.0 + D * b**5 / 80.0 + 2.0 * (D**3 / 12.0) * (b**3 / 12.0)
    return A, Ip, I4


def pretwist_stiffening(drill: Drill, model: str = "small-twist", n_gauss: int = 24, moments=None) -> float:
    """Extra torsional rigidity [N m^2] of the drill's section pre-twisted at beta = 2 pi / P, axially free.

    Under a twist rate phi' the helical fibres of a bar pre-twisted at beta stretch by beta r^2 phi' (Rosen 1983;
    Krenk 1983, J. Appl. Mech. 50); with no axial force the mean strain adjusts and the rigidity gains

    * ``"small-twist"``: E beta^2 (I_4 - I_p^2 / A)  (leading order in beta r);
    * ``"helical-fibre"``: the same with each fibre's strain and stress taken along
      the helix, weights cos^4 psi = (1 + beta^2 r^2)^-2 — our own uncited heuristic
      (not from Rosen or Krenk) for how much the leading-order result may overstate the
      effect at the rim helix angle of a drill (beta R = 0.73 for the thesis drill);
    * ``"none"``: 0 (Saint-Venant torsion of the straight strip).

    The moments are int c dA, int c r^2 dA, int c r^4 dA about the twist axis, c = 1 (small-twist) or
    (1 + beta^2 r^2)^-2: ``moments``, a callable beta -> (m0, m2, m4) (a fluted section's
    :meth:`drillcore.fluted.SectionProperties.moments`, integrated over its mesh; it is called with beta = 0 for
    "small-twist"), else those of the drill's D x b rectangle (closed form; ``n_gauss`` Gauss points a side for
    "helical-fibre").
    """
    require_choice("model", model, PRETWIST_MODELS)
    if model == "none" or not drill.twisted:
        return 0.0
    beta, E, D, b = drill.beta, drill.E, drill.diameter, drill.web
    weight_beta = 0.0 if model == "small-twist" else beta
    if moments is not None:
        m0, m2, m4 = moments(weight_beta)
    elif model == "small-twist":
        m0, m2, m4 = _rect_moments(D, b)
    else:
        n_gauss = require_int("n_gauss", n_gauss, minimum=2)
        t, w = np.polynomial.legendre.leggauss(n_gauss)
        y, wy = 0.5 * D * t, 0.5 * D * w
        z, wz = 0.5 * b * t, 0.5 * b * w
        Y, Z = np.meshgrid(y, z, indexing="ij")
        W = np.outer(wy, wz)
        r2 = Y**2 + Z**2
        c4 = 1.0 / (1.0 + beta**2 * r2) ** 2
        m0, m2, m4 = np.sum(W * c4), np.sum(W * c4 * r2), np.sum(W * c4 * r2**2)
    return E * beta**2 * (m4 - m2**2 / m0)


def _poisson(drill: Drill, nu) -> float:
    """``nu`` if given (a number), else the drill material's Poisson's ratio."""
    return drill.material.nu if nu is None else require_finite("nu", nu)


def strip_torsional_stiffness(drill: Drill = THESIS_DRILL, nu: float | None = None, pretwist: str = "none") -> float:
    """G J / L [Nm/rad] of the D x b strip idealisation (rectangular torsion constant), plus the
    pre-twist stiffening of :func:`pretwist_stiffening` when ``pretwist`` is not "none" (``nu``: the
    material's unless given)."""
    G = shear_modulus(drill.E, _poisson(drill, nu))
    J = rect_torsion_constant(drill.diameter, drill.web)
    return (G * J + pretwist_stiffening(drill, pretwist)) / drill.length


def equivalent_strip_thickness(k_t: float, drill: Drill = THESIS_DRILL, nu: float | None = None) -> float:
    """Thickness b [m] of a D-wide straight strip of the drill's length whose G J / L equals ``k_t``."""
    k_t = require_positive("k_t", k_t)
    G = shear_modulus(drill.E, _poisson(drill, nu))
    f = lambda b: G * rect_torsion_constant(drill.diameter, b) / drill.length - k_t  # noqa: E731
    hi = drill.diameter
    if f(hi) < 0:
        raise ValueError(f"k_t = {k_t} Nm/rad exceeds even a D x D square of length L")
    return brentq(f, 1e-9 * drill.diameter, hi, xtol=1e-15, rtol=1e-13)


def solid_shaft_stiffness(drill: Drill = THESIS_DRILL, nu: float | None = None) -> float:
    """G (pi D^4 / 32) / L [Nm/rad]: a solid round bar of the drill's diameter and length (upper bound)."""
    return shear_modulus(drill.E, _poisson(drill, nu)) * np.pi * drill.diameter**4 / 32.0 / drill.length


@dataclass(frozen=True)
class StripComparison:
    """Figure B5.2 (beyond the thesis): the torsional stiffness of the drill's D x b strip idealisation by four
    models, against the drill's reference K_t (measured, fitted or given: :class:`DrillStiffness`)."""

    drill: Drill
    nu: float
    reference: DrillStiffness
    models: tuple  #: (name, K [Nm/rad]) of the strip (Saint-Venant; + pre-twist, two ways) and the solid bar
    J_series: float  #: torsion constant of the D x b rectangle, exact series [m^4]
    J_roark: float  #: the same by Roark's formula [m^4]
    equivalent_thickness: float  #: b [m] of a straight D-wide strip whose G J / L is the reference K_t

    @property
    def stiffness(self) -> dict:
        """{model name: K [Nm/rad]}."""
        return dict(self.models)

    @property
    def what(self) -> str:
        return {"measured": "measured", "fit": "fitted"}.get(self.reference.source, "given")

    def labels(self) -> tuple[str, str]:
        """The reference's (table row, bar) labels."""
        D = self.drill.diameter / MM
        if self.reference.source == "measured":
            eq = measured_test(D).equation
            return f"measured, {D:zg} mm, cutting (eq {eq})", f"measured (eq {eq})"
        if self.reference.source == "fit":
            return f"chapter-5 fit c D^n at {D:zg} mm", f"chapter-5 fit at D = {D:zg} mm"
        return "given (kt_Nm_per_rad)", "given K_t"

    def table(self) -> str:
        """The torsion constants, every model's K_t and its ratio to the reference, and what they say."""
        d, kt, what, k = self.drill, self.reference.kt, self.what, self.stiffness
        Js, Jr = self.J_series, self.J_roark
        lines = [
            f"torsion constant of the {d.diameter / MM:zg} x {d.web / MM:zg} mm rectangle: series {Js:z.5e} m^4, "
            f"Roark {Jr:z.5e} m^4 (relative difference {abs(Jr - Js) / Js:z.1e}); "
            f"thin-strip D b^3/3 = {d.diameter * d.web**3 / 3:z.5e} m^4",
            f"{'model':<36s} {'K_t [Nm/rad]':>13s} {'/ ' + what:>11s}",
        ]
        lines += [f"{name:<36s} {v:z13.3f} {v / kt:z11.4f}" for name, v in self.models]
        lines.append(f"{self.labels()[0]:<36s} {kt:z13.3f} {1.0:z11.4f}")
        b_eq, bar = self.equivalent_thickness, k["solid round bar, D"]
        k_sv = k["strip, Saint-Venant G J/L"]
        k_pt = max(k["strip + pre-twist (helical fibre)"], k["strip + pre-twist (small twist)"])
        lines.append(
            f"a straight D-wide strip needs b = {b_eq / MM:z.3f} mm (not {d.web / MM:zg} mm) to match the {what} K_t; "
            f"the {what} K_t is {kt / bar:z.3f} of the solid bar's"
        )
        lines.append(
            f"the strip's Saint-Venant stiffness is 1/{kt / k_sv:z.1f} of the {what} one; with the pre-twist "
            f"stiffening at most {k_pt / kt:z.2f} of it; the {what} K_t is a straight strip {b_eq / MM:z.2f} mm "
            f"thick, or {100 * kt / bar:z.1f} % of a solid round bar"
        )
        return "\n".join(lines)

    def to_record(self) -> dict:
        """strip_stiffness_Nm_rad, equivalent_strip_thickness_mm, measured_over_solid_bar (the reference K_t)."""
        return {
            "strip_stiffness_Nm_rad": self.stiffness,
            "equivalent_strip_thickness_mm": self.equivalent_thickness / MM,
            "measured_over_solid_bar": self.reference.kt / self.stiffness["solid round bar, D"],
        }

    def note(self) -> str:
        d = self.drill
        return (
            f"strip {d.diameter / MM:zg} x {d.web / MM:zg} mm, L = {d.length / MM:zg} mm, "
            f"P = {d.pitch / MM:zg} mm, G = {shear_modulus(d.E, self.nu) / GPA:z.1f} GPa"
        )

    def plot(self, ax=None) -> None:
        """Figure B5.2: horizontal bars (log scale) of every model and the reference K_t."""
        ax = axes_or_new(ax)
        names = [name for name, _ in self.models] + [self.labels()[1]]
        vals = [v for _, v in self.models] + [self.reference.kt]
        colors = ["tab:blue", "tab:cyan", "tab:purple", "0.6", "tab:red"]
        ax.barh(range(len(vals)), vals, color=colors)
        for i, v in enumerate(vals):
            ax.text(v * 1.08, i, f"{v:z.1f}", va="center", fontsize=8)
        ax.set_xscale("log")
        ax.set_yticks(range(len(vals)))
        ax.set_yticklabels(names, fontsize=8)
        ax.set_xlabel("torsional stiffness [Nm/rad]")
        ax.set_xlim(10, 10000)


def strip_comparison(drill: Drill, reference: DrillStiffness, nu: float | None = None) -> StripComparison:
    """The strip idealisation's torsional stiffness by four models beside ``reference`` (:class:`StripComparison`;
    ``nu``: the drill material's unless given)."""
    nu = _poisson(drill, nu)
    models = (
        ("strip, Saint-Venant G J/L", strip_torsional_stiffness(drill, nu, "none")),
        ("strip + pre-twist (helical fibre)", strip_torsional_stiffness(drill, nu, "helical-fibre")),
        ("strip + pre-twist (small twist)", strip_torsional_stiffness(drill, nu, "small-twist")),
        ("solid round bar, D", solid_shaft_stiffness(drill, nu)),
    )
    return StripComparison(
        drill,
        nu,
        reference,
        models,
        rect_torsion_constant(drill.diameter, drill.web),
        rect_torsion_constant_roark(drill.diameter, drill.web),
        equivalent_strip_thickness(reference.kt, drill, nu),
    )


# --- chapter 6: parameters the thesis does not state ------------------------------

INERTIA_SECTIONS = ("strip", "cylinder")


def polar_moment(drill: Drill = THESIS_DRILL, section: str = "strip") -> float:
    """Polar second moment of area I_p [m^4]: the D x b strip, D b (D^2 + b^2) / 12, or a solid disc pi D^4 / 32."""
    if section not in INERTIA_SECTIONS:
        raise ValueError(f"section must be one of {INERTIA_SECTIONS}, got {section!r}")
    if section == "strip":
        return drill.diameter * drill.web * (drill.diameter**2 + drill.web**2) / 12.0
    return np.pi * drill.diameter**4 / 32.0


def tip_inertia(drill: Drill = THESIS_DRILL, density: float | None = None, section: str = "strip") -> float:
    """Mass moment of inertia J [kg m^2] of the drill lumped at its tip (eq 6.6's J).

    The fluted length twists in its static shape theta(x) = theta_tip x / L under a tip
    torque, so the tip inertia with the same kinetic energy (Rayleigh) is one third of
    the drill's rho I_p L. ``section="strip"`` uses the D x b strip of chapters 2-4
    (the same idealisation that gives the mass of chapter 4); ``"cylinder"`` a solid
    round bar (upper bound: a fluted section has less material at every radius). ``density`` [kg/m^3]: the drill
    material's unless given.
    """
    density = drill.material.density if density is None else require_positive("density", density)
    return density * polar_moment(drill, section) * drill.length / 3.0


def damping_coefficient(zeta: float, k: float, J: float) -> float:
    """Viscous damping C_d = 2 zeta sqrt(K J) [N m s/rad] for damping ratio ``zeta``."""
    zeta = require_nonnegative("zeta", zeta)
    return 2.0 * zeta * math.sqrt(require_positive("k", k) * require_positive("J", J))


def natural_frequency(k: float, J: float) -> float:
    """Undamped torsional natural frequency sqrt(K / J) [rad/s]."""
    return math.sqrt(require_positive("k", k) / require_positive("J", J))


# --- chapter 6: stiffness models ------------------------------------------------------

MODELS = ("linear", "bilinear", "half-sine")


def high_half(t, omega):
    """True where the spindle phase omega t (mod 2 pi) lies in (pi, 2 pi] (phase 0 counts as 2 pi)."""
    ph = np.mod(omega * np.asarray(t, dtype=float), 2.0 * np.pi)
    return (ph > np.pi) | (ph == 0.0)


def system_stiffness(t, omega, kt, kc, model, as_printed: bool = False):
    """System torsional stiffness K_s(t) [Nm/rad] (eqs 6.2-6.5, 6.7, 6.12).

    * ``"linear"``: K_t.
    * ``"bilinear"`` (6.2.1): K_t for 0 < omega t <= pi, K_t + K_c for pi < omega t <= 2 pi (mod 2 pi).
    * ``"half-sine"`` (6.2.2): K_t, then K_t + K_c |sin omega t| on the second half
      cycle — the gradual half-sinusoidal rise the text describes. ``as_printed=True``
      uses eq 6.5 literally, K_t + K_c sin(omega t), which *lowers* the stiffness
      there (sin < 0).

    ``t`` [s] may be an array; ``omega`` [rad/s] is the spindle speed.
    """
    require_choice("model", model, MODELS)
    omega = require_positive("omega", omega)
    kt = require_positive("kt", kt)
    kc = require_nonnegative("kc", kc)
    t = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(t)):
        raise ValueError("t must be finite (seconds)")
    if model == "linear":
        return np.full(t.shape, kt)
    high = high_half(t, omega)
    if model == "bilinear":
        return np.where(high, kt + kc, kt)
    s = np.sin(omega * t)
    return np.where(high, kt + (kc * s if as_printed else kc * np.abs(s)), kt)


def stiffness_and_derivatives(t, omega, kt, kc, model):
    """K_s, dK_s/dt, d2K_s/dt2 (one-sided inside each half cycle)."""
    K = system_stiffness(t, omega, kt, kc, model)
    if model != "half-sine":
        return K, np.zeros_like(K), np.zeros_like(K)
    high = high_half(t, omega)
    wt = omega * np.asarray(t, dtype=float)
    return K, np.where(high, -kc * omega * np.cos(wt), 0.0), np.where(high, kc * omega**2 * np.sin(wt), 0.0)
