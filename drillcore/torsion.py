"""Torsional stiffness of twist drills (thesis ch. 5) and their torsional vibration (ch. 6).

Chapter 5 (section 5.2, eqs 5.1-5.4)
    :data:`TORSION_TESTS` holds the eight measured torque-twist slopes [Nm/deg] (the
    thesis's only published test data; the raw readings are not given).
    :func:`slope_to_stiffness` converts them to Nm/rad, :func:`direction_difference`
    recomputes the cutting/opposite differences on a stated base, and
    :func:`power_law_fit` fits K_t ~ D^n. :func:`rect_torsion_constant` and
    :func:`strip_torsional_stiffness` give the torsional stiffness G J / L that the
    D x b strip idealisation of chapters 2-4 implies (with and without the
    stiffening of a pre-twisted strip).

Chapter 6 (sections 6.2-6.5, eqs 6.1-6.14)
    :func:`system_stiffness` is K_s(t) of the linear, bilinear (6.2.1, eqs 6.2-6.3)
    and linear-plus-half-sine (6.2.2, eqs 6.4-6.5) models; :func:`torque` is the
    right-hand side T (1 - lambda sin wt) of eq 6.6; :func:`simulate` integrates

        J theta'' + C_d theta' + K_s(t) (theta + theta_c(t)) = T (1 - lambda sin wt)

    (eq 6.6 with theta_c = 0; eq 6.11/6.13 with the bending-induced twist
    theta_c = S / R of eqs 6.9-6.10). :func:`simulate_exact` is an independent,
    closed-form route for piecewise-constant stiffness (linear, bilinear) and
    :func:`quasi_static` the limit J, C_d -> 0 (the torsional natural frequency is
    thousands of times the spindle frequency). :func:`simulate_coupled` takes
    theta_c from the chapter-4 orbit model (:mod:`drillcore.orbit`) made
    dimensional: X = x delta, t = tau / omega_n.

Parameters the thesis does not give are derived here in the open:
:func:`tip_inertia` (J of the drill lumped at the tip), :func:`damping_coefficient`
(C_d from a damping ratio) and :func:`drilling_torque` / :func:`drilling_torque_catalogue`
(the mean cutting torque T from two empirical formulas).

Readings of the thesis (see discrepancies/ch06.md):

* "theta" in the stiffness intervals 0 < theta <= pi, pi < theta <= 2 pi is the
  spindle phase omega t (mod 2 pi), not the twist angle: figures 6.2 and 6.3
  plot K_s against time.
* Eq 6.5 writes K_t + K_c sin(omega t) on pi < omega t <= 2 pi, where sin < 0, so
  as printed the stiffness *falls*; the text says it rises gradually as a half
  sine. We use K_t + K_c |sin omega t| = K_t - K_c sin(omega t) there
  (``as_printed=True`` gives the literal formula).
* Eq 6.13 repeats the K_c term on theta_c where the first should act on theta;
  we integrate K_s(t) (theta + theta_c), i.e. eq 6.11 expanded correctly.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy import stats
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

from .params import (
    MM,
    STEEL_DENSITY,
    THESIS_DRILL,
    Drill,
    require_choice,
    require_finite,
    require_int,
    require_nonnegative,
    require_positive,
)

__all__ = [
    "TorsionTest",
    "TORSION_TESTS",
    "DIFFERENCE_BASES",
    "slope_to_stiffness",
    "measured_test",
    "measured_kt",
    "DrillStiffness",
    "drill_torsional_stiffness",
    "direction_difference",
    "PowerLawFit",
    "power_law_fit",
    "shear_modulus",
    "rect_torsion_constant",
    "rect_torsion_constant_roark",
    "PRETWIST_MODELS",
    "pretwist_stiffening",
    "strip_torsional_stiffness",
    "equivalent_strip_thickness",
    "solid_shaft_stiffness",
    "INERTIA_SECTIONS",
    "polar_moment",
    "tip_inertia",
    "damping_coefficient",
    "natural_frequency",
    "drilling_torque",
    "drilling_torque_catalogue",
    "MODELS",
    "system_stiffness",
    "torque",
    "quasi_static",
    "ENGAGEMENT_READINGS",
    "quasi_static_peak_suppression",
    "TorsionResult",
    "METHODS",
    "MIN_STEPS_PER_REV",
    "simulate",
    "Extremes",
    "response_extremes",
    "simulate_exact",
    "coupling_twist",
    "coupling_callable",
    "CoupledResult",
    "simulate_coupled",
    "CouplingDifference",
    "coupling_difference",
]

# --- chapter 5: the measured stiffnesses ----------------------------------------


@dataclass(frozen=True)
class TorsionTest:
    """One torque-twist test of section 5.2: drill diameter, twist direction, measured slope."""

    diameter_mm: float
    direction: str  #: "cutting" or "opposite"
    slope_Nm_per_deg: float  #: slope of the torque v/s twist plot (the measured datum)
    equation: str  #: where the thesis reports it
    number_id: str  #: its id in numbers.tsv (reference for checks)

    @property
    def stiffness(self) -> float:
        """K_t [Nm/rad] = slope x 180/pi."""
        return float(slope_to_stiffness(self.slope_Nm_per_deg))

    @property
    def diameter(self) -> float:
        """D [m]."""
        return self.diameter_mm * MM


#: The eight measured slopes of section 5.2 (eqs 5.1-5.4). These are the thesis's
#: experimental *data* (inputs, like E = 210 GPa): every stiffness, difference and
#: fit of chapters 5 and 6 is computed from them. The tests check this table
#: against numbers.tsv so a typo here cannot pass.
TORSION_TESTS = (
    TorsionTest(10.5, "cutting", 2.7579, "5.1", "5.1a"),
    TorsionTest(10.5, "opposite", 2.8339, "5.1", "5.1b"),
    TorsionTest(11.0, "cutting", 3.8205, "5.2", "5.2a"),
    TorsionTest(11.0, "opposite", 3.8439, "5.2", "5.2b"),
    TorsionTest(12.0, "cutting", 4.3138, "5.3", "5.3a"),
    TorsionTest(12.0, "opposite", 4.3428, "5.3", "5.3b"),
    TorsionTest(13.0, "cutting", 5.6992, "5.4", "5.4a"),
    TorsionTest(13.0, "opposite", 5.5840, "5.4", "5.4b"),
)

DIFFERENCE_BASES = ("cutting", "opposite", "mean")


def slope_to_stiffness(slope_Nm_per_deg):
    """Nm/deg -> Nm/rad: K = slope x 180 / pi (eqs 5.1-5.4, 4.42). Works on arrays."""
    return np.asarray(slope_Nm_per_deg, dtype=float) * (180.0 / np.pi)


def measured_test(diameter_mm: float, direction: str = "cutting") -> TorsionTest:
    """The test of section 5.2 for ``diameter_mm`` (10.5, 11, 12, 13) and ``direction``."""
    if direction not in ("cutting", "opposite"):
        raise ValueError(f"direction must be 'cutting' or 'opposite', got {direction!r}")
    for t in TORSION_TESTS:
        if math.isclose(t.diameter_mm, float(diameter_mm)) and t.direction == direction:
            return t
    have = sorted({t.diameter_mm for t in TORSION_TESTS})
    raise ValueError(f"diameter_mm must be one of the tested drills {have}, got {diameter_mm!r}")


def measured_kt(diameter_mm: float = 13.0, direction: str = "cutting") -> float:
    """Measured torsional stiffness [Nm/rad] of a tested drill (13 mm cutting: eq 5.4, used in ch. 4 and 6)."""
    return measured_test(diameter_mm, direction).stiffness


@dataclass(frozen=True)
class DrillStiffness:
    """The torsional stiffness a chapter uses for a drill, and where it comes from."""

    kt: float  #: K_t [N m/rad]
    source: str  #: 'given', 'measured' or 'fit'
    note: str  #: one line for the notebook, saying which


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
        return DrillStiffness(kt, "given", f"K_t = {kt:.4g} N m/rad (given)")
    D = require_positive("diameter_mm", diameter_mm)
    tested = [t for t in TORSION_TESTS if t.direction == direction and math.isclose(t.diameter_mm, D)]
    if tested:
        t = tested[0]
        return DrillStiffness(
            t.stiffness,
            "measured",
            f"K_t = {t.stiffness:.4f} N m/rad: measured, {D:g} mm drill, {direction} direction (eq {t.equation})",
        )
    rows = [t for t in TORSION_TESTS if t.direction == direction]
    fit = power_law_fit([t.diameter_mm for t in rows], [t.stiffness for t in rows])
    kt = float(fit.predict(D))
    lo, hi = min(t.diameter_mm for t in rows), max(t.diameter_mm for t in rows)
    where = "within" if lo <= D <= hi else "an extrapolation beyond"
    return DrillStiffness(
        kt,
        "fit",
        f"K_t = {kt:.4f} N m/rad: the chapter-5 fit K_t = c D^{fit.exponent:.3f} of the "
        f"four measured drills ({direction} direction) at D = {D:g} mm, {where} the "
        f"tested {lo:g}-{hi:g} mm",
    )


def direction_difference(k_cutting, k_opposite, base: str = "cutting"):
    """Percentage difference (K_opposite - K_cutting) / K_base x 100.

    ``base`` is "cutting" (the reading that reproduces the thesis's +2.76, +0.61,
    +0.67 %), "opposite", or "mean" (the average of the two).
    """
    if base not in DIFFERENCE_BASES:
        raise ValueError(f"base must be one of {DIFFERENCE_BASES}, got {base!r}")
    kc = np.asarray(k_cutting, dtype=float)
    ko = np.asarray(k_opposite, dtype=float)
    ref = {"cutting": kc, "opposite": ko, "mean": 0.5 * (kc + ko)}[base]
    return 100.0 * (ko - kc) / ref


@dataclass(frozen=True)
class PowerLawFit:
    """K = c D^n fitted by least squares on log K vs log D."""

    exponent: float  #: n
    exponent_se: float  #: standard error of n
    ci: tuple  #: (low, high) confidence interval of n
    confidence: float
    prefactor: float  #: c, in the units of K over the units of D^n
    dof: int  #: residual degrees of freedom
    residual_std: float  #: standard deviation of the log residuals

    def predict(self, D):
        return self.prefactor * np.asarray(D, dtype=float) ** self.exponent

    def t_statistic(self, n0: float) -> float:
        """(n - n0) / se: how many standard errors the fit lies from exponent ``n0``."""
        return (self.exponent - n0) / self.exponent_se


def power_law_fit(D, K, confidence: float = 0.95) -> PowerLawFit:
    """Fit K = c D^n (ordinary least squares in log-log) with a Student-t interval on n.

    Beyond the thesis: geometrically similar sections of equal length give n = 4.
    Pass one value per drill (e.g. the mean of the two directions) for a drill-level
    uncertainty: the two directions of one drill are not independent replicates of
    the diameter effect.
    """
    D = np.asarray(D, dtype=float)
    K = np.asarray(K, dtype=float)
    if D.shape != K.shape or D.ndim != 1 or D.size < 3:
        raise ValueError("D and K must be 1-d arrays of equal length >= 3")
    if np.any(~np.isfinite(D)) or np.any(D <= 0) or np.any(~np.isfinite(K)) or np.any(K <= 0):
        raise ValueError("D and K must be finite and positive")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must satisfy 0 < confidence < 1, got {confidence!r}")
    if np.unique(D).size < 2:
        raise ValueError("D needs at least two distinct diameters")
    r = stats.linregress(np.log(D), np.log(K))
    dof = D.size - 2
    q = stats.t.ppf(0.5 + confidence / 2.0, dof)
    resid = np.log(K) - (r.intercept + r.slope * np.log(D))
    return PowerLawFit(
        float(r.slope),
        float(r.stderr),
        (float(r.slope - q * r.stderr), float(r.slope + q * r.stderr)),
        float(confidence),
        float(math.exp(r.intercept)),
        int(dof),
        float(np.sqrt(np.sum(resid**2) / dof)) if dof > 0 else 0.0,
    )


# --- chapter 5, beyond the thesis: what the strip idealisation implies ----------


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


def pretwist_stiffening(drill: Drill, model: str = "small-twist", n_gauss: int = 24) -> float:
    """Extra torsional rigidity [N m^2] of the pre-twisted D x b strip, axially free.

    Under a twist rate phi' the helical fibres of a bar pre-twisted at beta = 2 pi / P
    stretch by beta r^2 phi' (Rosen 1983; Krenk 1983, J. Appl. Mech. 50); with no
    axial force the mean strain adjusts and the rigidity gains

    * ``"small-twist"``: E beta^2 (I_4 - I_p^2 / A)  (leading order in beta r);
    * ``"helical-fibre"``: the same with each fibre's strain and stress taken along
      the helix, weights cos^4 psi = (1 + beta^2 r^2)^-2 — our own uncited heuristic
      (not from Rosen or Krenk) for how much the leading-order result may overstate the
      effect at the rim helix angle of a drill (beta R = 0.73 for the thesis drill);
    * ``"none"``: 0 (Saint-Venant torsion of the straight strip).
    """
    if model not in PRETWIST_MODELS:
        raise ValueError(f"model must be one of {PRETWIST_MODELS}, got {model!r}")
    if model == "none" or not drill.twisted:
        return 0.0
    beta, E, D, b = drill.beta, drill.E, drill.diameter, drill.web
    if model == "small-twist":
        A, Ip, I4 = _rect_moments(D, b)
        return E * beta**2 * (I4 - Ip**2 / A)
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


def strip_torsional_stiffness(drill: Drill = THESIS_DRILL, nu: float = 0.3, pretwist: str = "none") -> float:
    """G J / L [Nm/rad] of the D x b strip idealisation (rectangular torsion constant), plus the
    pre-twist stiffening of :func:`pretwist_stiffening` when ``pretwist`` is not "none"."""
    G = shear_modulus(drill.E, nu)
    J = rect_torsion_constant(drill.diameter, drill.web)
    return (G * J + pretwist_stiffening(drill, pretwist)) / drill.length


def equivalent_strip_thickness(k_t: float, drill: Drill = THESIS_DRILL, nu: float = 0.3) -> float:
    """Thickness b [m] of a D-wide straight strip of the drill's length whose G J / L equals ``k_t``."""
    from scipy.optimize import brentq

    k_t = require_positive("k_t", k_t)
    G = shear_modulus(drill.E, nu)
    f = lambda b: G * rect_torsion_constant(drill.diameter, b) / drill.length - k_t  # noqa: E731
    hi = drill.diameter
    if f(hi) < 0:
        raise ValueError(f"k_t = {k_t} Nm/rad exceeds even a D x D square of length L")
    return brentq(f, 1e-9 * drill.diameter, hi, xtol=1e-15, rtol=1e-13)


def solid_shaft_stiffness(drill: Drill = THESIS_DRILL, nu: float = 0.3) -> float:
    """G (pi D^4 / 32) / L [Nm/rad]: a solid round bar of the drill's diameter and length (upper bound)."""
    return shear_modulus(drill.E, nu) * np.pi * drill.diameter**4 / 32.0 / drill.length


# --- chapter 6: parameters the thesis does not state ------------------------------

INERTIA_SECTIONS = ("strip", "cylinder")


def polar_moment(drill: Drill = THESIS_DRILL, section: str = "strip") -> float:
    """Polar second moment of area I_p [m^4]: the D x b strip, D b (D^2 + b^2) / 12, or a solid disc pi D^4 / 32."""
    if section not in INERTIA_SECTIONS:
        raise ValueError(f"section must be one of {INERTIA_SECTIONS}, got {section!r}")
    if section == "strip":
        return drill.diameter * drill.web * (drill.diameter**2 + drill.web**2) / 12.0
    return np.pi * drill.diameter**4 / 32.0


def tip_inertia(drill: Drill = THESIS_DRILL, density: float = STEEL_DENSITY, section: str = "strip") -> float:
    """Mass moment of inertia J [kg m^2] of the drill lumped at its tip (eq 6.6's J).

    The fluted length twists in its static shape theta(x) = theta_tip x / L under a tip
    torque, so the tip inertia with the same kinetic energy (Rayleigh) is one third of
    the drill's rho I_p L. ``section="strip"`` uses the D x b strip of chapters 2-4
    (the same idealisation that gives the mass of chapter 4); ``"cylinder"`` a solid
    round bar (upper bound: a fluted section has less material at every radius).
    """
    density = require_positive("density", density)
    return density * polar_moment(drill, section) * drill.length / 3.0


def damping_coefficient(zeta: float, k: float, J: float) -> float:
    """Viscous damping C_d = 2 zeta sqrt(K J) [N m s/rad] for damping ratio ``zeta``."""
    zeta = require_nonnegative("zeta", zeta)
    return 2.0 * zeta * math.sqrt(require_positive("k", k) * require_positive("J", J))


def natural_frequency(k: float, J: float) -> float:
    """Undamped torsional natural frequency sqrt(K / J) [rad/s]."""
    return math.sqrt(require_positive("k", k) / require_positive("J", J))


def drilling_torque(
    diameter: float, feed: float, kc1: float, mc: float, point_angle: float = math.radians(118.0), rake: float = 0.0
) -> float:
    """Mean cutting torque [N m] of a two-lip drill from the specific cutting force (Sandvik Coromant).

    M_c = k_c f D^2 / 8 (each lip cuts a chip f/2 thick and D/2 wide at a mean arm of
    D/4), with k_c = k_c1 (h_m / 1 mm)^-m_c (1 - gamma_0 / 100) and the chip thickness
    h_m = (f / 2) sin(kappa_r), kappa_r = half the point angle. This is Sandvik
    Coromant's drilling formula M_c = P_c 30e3 / (pi n), P_c = f_n v_c D_c k_c / 240e3,
    written in SI. The formula is Sandvik Coromant's; the default k_c1 = 1350 N/mm^2,
    m_c = 0.21 of the notebooks are ISCAR's tabulated values for its material group 1
    ("material groups according to DIN/ISO 513 and VDI 3323": non-alloy steel,
    C < 0.25 %), not Sandvik's table.

    Parameters (SI): diameter D [m], feed f [m/rev], kc1 [Pa] (the specific cutting force at
    h = 1 mm), mc [-], point_angle [rad], rake gamma_0 [rad] (the formula's correction takes
    it in degrees: 1 - gamma_0[deg] / 100).
    """
    D = require_positive("diameter", diameter)
    f = require_positive("feed", feed)
    kc1 = require_positive("kc1", kc1)
    mc = require_nonnegative("mc", mc)
    point_angle = require_positive("point_angle", point_angle)
    if point_angle >= math.pi:
        raise ValueError(f"point_angle must be below pi rad (180 deg), got {point_angle!r}")
    rake_deg = math.degrees(require_finite("rake", rake))
    if rake_deg >= 100.0:
        raise ValueError(f"rake must be below 100 deg for the (1 - gamma/100) correction, got {rake_deg} deg")
    h_mm = (f / 2.0) * math.sin(point_angle / 2.0) / MM
    kc = kc1 * h_mm ** (-mc) * (1.0 - rake_deg / 100.0)
    return kc * f * D**2 / 8.0


def drilling_torque_catalogue(diameter: float, feed: float, material_constant: float) -> float:
    """Cutting torque [N m] of a twist drill by the tool-catalogue formula (Tungaloy technical reference)

    M_c = K D^2 (0.630 + 16.84 f) x 1e-2 N m with D in mm and f in mm/rev; K is the
    material constant (2.22 for low-carbon steel JIS S20C). The 1e-2 is fixed by the
    same catalogue's power formula P_c = K D^2 n (0.647 + 17.29 f) x 1e-6 kW, which gives
    M_c = 9549 P_c / n to within 2 %. An independent, empirical cross-check on
    :func:`drilling_torque`.
    """
    D_mm = require_positive("diameter", diameter) / MM
    f_mm = require_positive("feed", feed) / MM
    K = require_positive("material_constant", material_constant)
    return K * D_mm**2 * (0.630 + 16.84 * f_mm) * 1e-2


# --- chapter 6: stiffness models and torque ----------------------------------------

MODELS = ("linear", "bilinear", "half-sine")


def _high_half(t, omega):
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
    high = _high_half(t, omega)
    if model == "bilinear":
        return np.where(high, kt + kc, kt)
    s = np.sin(omega * t)
    return np.where(high, kt + (kc * s if as_printed else kc * np.abs(s)), kt)


def torque(t, mean_torque, lam, omega):
    """Applied torque T (1 - lambda sin omega t) [N m] (right-hand side of eq 6.6)."""
    mean_torque = require_finite("mean_torque", mean_torque)
    lam = require_nonnegative("lam", lam)
    omega = require_positive("omega", omega)
    return mean_torque * (1.0 - lam * np.sin(omega * np.asarray(t, dtype=float)))


def _stiffness_and_derivatives(t, omega, kt, kc, model):
    """K_s, dK_s/dt, d2K_s/dt2 (one-sided inside each half cycle)."""
    K = system_stiffness(t, omega, kt, kc, model)
    if model != "half-sine":
        return K, np.zeros_like(K), np.zeros_like(K)
    high = _high_half(t, omega)
    wt = omega * np.asarray(t, dtype=float)
    return K, np.where(high, -kc * omega * np.cos(wt), 0.0), np.where(high, kc * omega**2 * np.sin(wt), 0.0)


def quasi_static(t, mean_torque, lam, omega, kt, kc, model, theta_c=None, J=None, C=None):
    """The limit of eq 6.6 (6.11) when the torsional natural frequency is far above the forcing.

    Order 0 (``J`` and ``C`` omitted): theta_qs = T (1 - lambda sin wt) / K_s(t) - theta_c(t).
    With ``J`` and ``C`` (uncoupled only): the first correction
    theta_qs - (J theta_qs'' + C theta_qs') / K_s, valid inside each half cycle.
    ``theta_c`` is an array on ``t`` (coupled case) or None.
    """
    t = np.asarray(t, dtype=float)
    F = torque(t, mean_torque, lam, omega)
    K = system_stiffness(t, omega, kt, kc, model)
    th = F / K
    if theta_c is not None:
        th = th - np.asarray(theta_c, dtype=float)
    if J is None and C is None:
        return th
    if theta_c is not None:
        raise ValueError("the first-order correction is available for the uncoupled case only (theta_c=None)")
    J = require_positive("J", J)
    C = require_nonnegative("C", C)
    wt = omega * t
    F1 = -mean_torque * lam * omega * np.cos(wt)
    F2 = mean_torque * lam * omega**2 * np.sin(wt)
    K, K1, K2 = _stiffness_and_derivatives(t, omega, kt, kc, model)
    d1 = F1 / K - F * K1 / K**2
    d2 = F2 / K - 2.0 * F1 * K1 / K**2 - F * K2 / K**2 + 2.0 * F * K1**2 / K**3
    return th - (J * d2 + C * d1) / K


ENGAGEMENT_READINGS = ("phase", "rate")


def quasi_static_peak_suppression(lam, kt, kc, model="half-sine", engage="phase", n_phase=200001) -> float:
    """1 - max theta_qs(nonlinear) / max theta_qs(linear) of the quasi-static twist T (1 - lam sin wt) / K_s.

    ``engage="phase"`` (our reading, eqs 6.2-6.5): K_c acts on pi < wt <= 2 pi, and the
    result is the closed form 1 - K_t max(1 / K_t, (1 + lam) / (K_t + K_c)) / (1 + lam)
    (T (1 + lam s) / (K_t + K_c s) is monotone in s = -sin wt in [0, 1]), the same for the
    bilinear and the half-sine models. ``engage="rate"`` reads "the direction of drill
    torsional vibration coincides with the cutting direction" as the sign of theta-dot
    of the quasi-static response: theta' = -T lam w cos(wt) / K_t > 0 on pi/2 < wt < 3 pi/2,
    where K_c (a step, or a half sine K_c |cos wt|) then acts; evaluated on ``n_phase``
    phases. Independent of T.
    """
    require_choice("model", model, MODELS)
    if engage not in ENGAGEMENT_READINGS:
        raise ValueError(f"engage must be one of {ENGAGEMENT_READINGS}, got {engage!r}")
    lam = require_nonnegative("lam", lam)
    kt = require_positive("kt", kt)
    kc = require_nonnegative("kc", kc)
    if model == "linear":
        return 0.0
    if engage == "phase":
        return float(1.0 - kt * max(1.0 / kt, (1.0 + lam) / (kt + kc)) / (1.0 + lam))
    ph = np.linspace(0.0, 2.0 * np.pi, require_int("n_phase", n_phase, minimum=101))
    on = (ph > 0.5 * np.pi) & (ph < 1.5 * np.pi)
    shape = np.ones_like(ph) if model == "bilinear" else np.abs(np.cos(ph))
    K = kt + kc * np.where(on, shape, 0.0)
    return float(1.0 - np.max((1.0 - lam * np.sin(ph)) / K) * kt / (1.0 + lam))


# --- chapter 6: the response --------------------------------------------------------


@dataclass
class TorsionResult:
    """Torsional response of eq 6.6 / 6.11 on an evenly spaced time grid (SI).

    ``theta`` is the drill's twist [rad] (positive in the sense of the mean cutting
    torque), ``dtheta`` its rate [rad/s], ``stiffness`` K_s(t), ``applied`` the torque
    T (1 - lambda sin wt), ``theta_c`` the bending-induced twist (zeros when
    uncoupled) and ``quasi_static`` the limit of :func:`quasi_static`.
    """

    t: np.ndarray
    theta: np.ndarray
    dtheta: np.ndarray
    stiffness: np.ndarray
    applied: np.ndarray
    theta_c: np.ndarray
    quasi_static: np.ndarray
    model: str
    coupled: bool
    natural_frequency: float  #: sqrt(K_t / J) [rad/s]
    omega: float  #: spindle speed [rad/s]
    method: str
    nsteps: int = 0
    info: dict = field(default_factory=dict)

    def after(self, t0: float) -> np.ndarray:
        """Boolean mask of the samples at t >= t0."""
        return self.t >= t0


def _validate_common(t_end, mean_torque, lam, omega, kt, kc, J, C, model, n_out):
    require_choice("model", model, MODELS)
    return (
        require_positive("t_end", t_end),
        require_finite("mean_torque", mean_torque),
        require_nonnegative("lam", lam),
        require_positive("omega", omega),
        require_positive("kt", kt),
        require_nonnegative("kc", kc),
        require_positive("J", J),
        require_nonnegative("C", C),
        require_int("n_out", n_out, minimum=2),
    )


def _switch_times(t_end, omega, model):
    """Segment edges: every half revolution (where K_s jumps or kinks), 0 and t_end."""
    edges = [0.0, t_end]
    if model != "linear":
        k = np.arange(1, int(math.floor(t_end * omega / math.pi)) + 1)
        edges += list(k * math.pi / omega)
    e = np.unique(np.asarray(edges, dtype=float))
    e = e[(e >= 0.0) & (e <= t_end)]
    keep = np.concatenate([[True], np.diff(e) > 1e-12 * max(t_end, 1.0)])
    e = e[keep]
    e[-1] = t_end  # a switch within rounding of t_end must not replace it (the last samples)
    return e


def _coupling_callable(coupling):
    """Turn ``coupling`` (None, callable, or (t, theta_c) arrays) into theta_c(t) and a name."""
    if coupling is None:
        return None
    if callable(coupling):
        return coupling
    try:
        tc, thc = coupling
    except (TypeError, ValueError):
        raise ValueError("coupling must be None, a callable theta_c(t), or a pair of arrays (t, theta_c)") from None
    tc = np.asarray(tc, dtype=float)
    thc = np.asarray(thc, dtype=float)
    if tc.ndim != 1 or tc.shape != thc.shape or tc.size < 4:
        raise ValueError("coupling arrays (t, theta_c) must be 1-d, of equal length >= 4")
    if not (np.all(np.isfinite(tc)) and np.all(np.isfinite(thc))):
        raise ValueError("coupling arrays (t, theta_c) must be finite (is the orbit unbounded?)")
    if np.any(np.diff(tc) <= 0):
        raise ValueError("coupling times must increase strictly")
    return CubicSpline(tc, thc)


METHODS = ("magnus", "radau")
#: Magnus steps per spindle revolution at least (the step is also capped by step_factor / omega_t).
MIN_STEPS_PER_REV = 128


def _expm2(M):
    """exp(M) for a stack (n, 2, 2) of real matrices, in closed form (Cayley-Hamilton)."""
    s = 0.5 * (M[:, 0, 0] + M[:, 1, 1])
    det = M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] * M[:, 1, 0]
    q2 = s * s - det
    q = np.sqrt(q2.astype(complex))
    small = np.abs(q) < 1e-4
    qs = np.where(small, 1.0, q)
    sh = np.where(small, 1.0 + q2 / 6.0 + q2**2 / 120.0, np.sinh(qs) / qs).real
    ch = np.cosh(q).real
    eye = np.eye(2)[None]
    return np.exp(s)[:, None, None] * (ch[:, None, None] * eye + sh[:, None, None] * (M - s[:, None, None] * eye))


def _solve2(M, v):
    """M^-1 v for stacks of 2x2 matrices and 2-vectors."""
    det = M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] * M[:, 1, 0]
    return np.stack(
        [(M[:, 1, 1] * v[:, 0] - M[:, 0, 1] * v[:, 1]) / det, (-M[:, 1, 0] * v[:, 0] + M[:, 0, 0] * v[:, 1]) / det],
        axis=1,
    )


def _mv(M, v):
    return np.einsum("nij,nj->ni", M, v)


def _affine_scan(E, g, y0):
    """y_{n+1} = E_n y_n + g_n for all n, vectorised in sqrt(N) blocks; returns y_0..y_N."""
    n = E.shape[0]
    B = max(1, int(math.ceil(math.sqrt(n))))
    nb = int(math.ceil(n / B))
    pad = nb * B - n
    Ep = np.concatenate([E, np.broadcast_to(np.eye(2), (pad, 2, 2))]).reshape(nb, B, 2, 2)
    gp = np.concatenate([g, np.zeros((pad, 2))]).reshape(nb, B, 2)
    P = np.empty_like(Ep)
    Q = np.empty_like(gp)
    P[:, 0], Q[:, 0] = Ep[:, 0], gp[:, 0]
    for j in range(1, B):  # prefix maps inside every block at once
        P[:, j] = Ep[:, j] @ P[:, j - 1]
        Q[:, j] = _mv(Ep[:, j], Q[:, j - 1]) + gp[:, j]
    starts = np.empty((nb, 2))
    cur = np.asarray(y0, dtype=float)
    for i in range(nb):  # carry the state from block to block
        starts[i] = cur
        cur = P[i, -1] @ cur + Q[i, -1]
    y = np.empty((n + 1, 2))
    y[0] = y0
    y[1:] = (np.einsum("nbij,nj->nbi", P, starts) + Q).reshape(-1, 2)[:n]
    return y


def _magnus_steps(nodes, kfun, ffun, J, C, y0):
    """Fourth-order Magnus exponential integrator for y' = A(t) y + b(t), y = (theta, theta').

    A(t) = [[0, 1], [-K(t)/J, -C/J]], b = (0, F(t)/J). Per step h the homogeneous
    propagator is exp(Z), Z = h/2 (A1 + A2) + sqrt(3) h^2/12 [A2, A1] at the two Gauss
    points (exact when K is constant); the forcing enters exactly for b linear over
    the step through phi_1(Z), phi_2(Z). Stable for any h (the fast mode is
    propagated, not stepped); accurate for h omega_t <~ 1 when K varies.
    """
    h = np.diff(nodes)
    c = math.sqrt(3.0) / 6.0
    t1 = nodes[:-1] + h * (0.5 - c)
    t2 = nodes[:-1] + h * (0.5 + c)
    n = h.size

    def A(t):
        M = np.zeros((n, 2, 2))
        M[:, 0, 1] = 1.0
        M[:, 1, 0] = -kfun(t) / J
        M[:, 1, 1] = -C / J
        return M

    A1, A2 = A(t1), A(t2)
    hh = h[:, None, None]
    Z = 0.5 * hh * (A1 + A2) + (math.sqrt(3.0) / 12.0) * hh**2 * (A2 @ A1 - A1 @ A2)
    E = _expm2(Z)
    f1, f2 = ffun(t1) / J, ffun(t2) / J
    bm = np.zeros((n, 2))
    bd = np.zeros((n, 2))
    bm[:, 1] = 0.5 * (f1 + f2)
    bd[:, 1] = (f2 - f1) / (2.0 * c * h)
    b0 = bm - 0.5 * h[:, None] * bd  # b(t_n + s) = b0 + s bd
    p1b0 = _solve2(Z, _mv(E, b0) - b0)  # phi_1(Z) b0 = Z^-1 (e^Z - I) b0
    p1bd = _solve2(Z, _mv(E, bd) - bd)
    p2bd = _solve2(Z, p1bd - bd)  # phi_2(Z) bd = Z^-1 (phi_1(Z) - I) bd
    g = h[:, None] * p1b0 + h[:, None] ** 2 * p2bd
    return _affine_scan(E, g, y0)


def _initial_twist(theta0, T, K0, thc0):
    if isinstance(theta0, str):
        if theta0 == "static":
            return T / K0 - thc0
        if theta0 == "rest":
            return 0.0
        raise ValueError(f"theta0 must be 'static', 'rest' or a number [rad], got {theta0!r}")
    return require_finite("theta0", theta0)


def simulate(
    t_end,
    mean_torque,
    lam,
    omega,
    kt,
    kc,
    J,
    C,
    model="half-sine",
    coupling=None,
    theta0="static",
    dtheta0=0.0,
    n_out=4001,
    method="magnus",
    step_factor=1.0,
    rtol=1e-9,
    steps_per_rev=400,
) -> TorsionResult:
    """Integrate J theta'' + C theta' + K_s(t) (theta + theta_c(t)) = T (1 - lambda sin wt).

    Eq 6.6 when ``coupling`` is None; eq 6.11 (6.13 as intended) when ``coupling`` gives
    the bending-induced twist theta_c [rad] as a callable of t [s] or as sampled arrays
    (t, theta_c), which are interpolated by a cubic spline (see :func:`coupling_twist`).

    The torsional natural frequency omega_t = sqrt(K_t / J) is thousands of times the
    spindle frequency: the problem is stiff and lightly damped. Two integrators:

    * ``method="magnus"`` (default): a fourth-order Magnus exponential integrator with
      exact treatment of the forcing (:func:`_magnus_steps`), step h <= ``step_factor`` /
      omega_t, with every half-revolution instant (where K_s jumps or kinks) and every
      output time a step boundary, and h <= 2 pi / (omega MIN_STEPS_PER_REV) so that a
      step never spans more than 1/128 of a revolution when omega_t is not >> omega.
      Fourth order in h for every model: the homogeneous propagator is exact for
      piecewise-constant stiffness, but the forcing is interpolated linearly over each
      step, so against :func:`simulate_exact` the error is ~2e-11 of theta at
      h omega_t = 1 (2e-10 at 2, 2e-9 at 4, 2e-8 at 8; bilinear, 100 rpm); ~2e-8 at
      h omega_t = 1 for the half-sine model. The steps are computed vectorised and chained by a blocked affine scan.
    * ``method="radau"``: scipy's Radau in scaled variables with the analytic Jacobian,
      segment by segment, ``max_step`` one ``steps_per_rev``-th of a revolution (the
      independent check; slower).

    :func:`simulate_exact` is the closed-form route for piecewise-constant stiffness.

    Parameters (SI): t_end [s]; mean_torque T [N m]; lam, the fluctuation factor lambda;
    omega, spindle speed [rad/s]; kt, kc [Nm/rad]; J [kg m^2]; C [N m s/rad]; model in
    :data:`MODELS`; theta0 = "static" (the twist under the mean torque, T / K_s(0+) -
    theta_c(0): the thesis's "initial displacement"), "rest" (0) or a number [rad];
    dtheta0 [rad/s]; n_out output samples evenly spaced on [0, t_end].
    """
    t_end, T, lam, omega, kt, kc, J, C, n_out = _validate_common(
        t_end, mean_torque, lam, omega, kt, kc, J, C, model, n_out
    )
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    dtheta0 = require_finite("dtheta0", dtheta0)
    thc = _coupling_callable(coupling)
    wn = math.sqrt(kt / J)
    t_out = np.linspace(0.0, t_end, n_out)
    theta_c_out = np.zeros(n_out) if thc is None else np.asarray(thc(t_out), dtype=float)
    if not np.all(np.isfinite(theta_c_out)):
        raise ValueError("theta_c(t) must be finite on [0, t_end]")
    K0 = float(system_stiffness(min(1e-9 * math.pi / omega, t_end / 2), omega, kt, kc, model))  # K_s(0+)
    th0 = _initial_twist(theta0, T, K0, float(theta_c_out[0]))
    edges = _switch_times(t_end, omega, model)
    if method == "magnus":
        step_factor = require_positive("step_factor", step_factor)
        if step_factor > 8.0:
            raise ValueError(f"step_factor (h omega_t) must satisfy 0 < step_factor <= 8, got {step_factor!r}")
        h_max = min(step_factor / wn, 2.0 * math.pi / (omega * MIN_STEPS_PER_REV))
        theta, dtheta, nsteps = _run_magnus(t_out, edges, T, lam, omega, kt, kc, J, C, model, thc, th0, dtheta0, h_max)
        info = {"step_factor": step_factor, "segments": len(edges) - 1, "theta0": th0}
    else:
        theta, dtheta, nsteps = _run_radau(
            t_out,
            edges,
            T,
            lam,
            omega,
            kt,
            kc,
            J,
            C,
            model,
            thc,
            th0,
            dtheta0,
            require_positive("rtol", rtol),
            require_int("steps_per_rev", steps_per_rev, minimum=8),
            max(abs(T) / kt, float(np.max(np.abs(theta_c_out))), abs(th0), 1e-300),
        )
        info = {"rtol": rtol, "steps_per_rev": steps_per_rev, "segments": len(edges) - 1, "theta0": th0}
    K_out = system_stiffness(t_out, omega, kt, kc, model)
    qs = quasi_static(t_out, T, lam, omega, kt, kc, model, theta_c=None if thc is None else theta_c_out)
    return TorsionResult(
        t_out,
        theta,
        dtheta,
        K_out,
        torque(t_out, T, lam, omega),
        theta_c_out,
        qs,
        model,
        thc is not None,
        wn,
        omega,
        method,
        nsteps,
        info,
    )


def _stiffness_fun(omega, kt, kc, model):
    """K_s(t) for arrays, evaluated strictly inside a half cycle (steps never straddle a switch)."""
    if model == "linear":
        return lambda t: np.full(np.shape(t), kt)
    return lambda t: system_stiffness(t, omega, kt, kc, model)


def _run_magnus(t_out, edges, T, lam, omega, kt, kc, J, C, model, thc, th0, dth0, h_max):
    base = np.union1d(t_out, edges)
    keep = np.concatenate([[True], np.diff(base) > 1e-12 * base[-1]])
    base = base[keep]
    base[-1] = t_out[-1]
    d = np.diff(base)
    m = np.maximum(1, np.ceil(d / h_max - 1e-9)).astype(int)
    first = np.cumsum(m) - m
    idx = np.repeat(np.arange(d.size), m)
    frac = (np.arange(m.sum()) - first[idx]) / m[idx]
    nodes = np.append(base[idx] + d[idx] * frac, base[-1])
    Kf = _stiffness_fun(omega, kt, kc, model)
    if thc is None:
        ffun = lambda t: T * (1.0 - lam * np.sin(omega * t))  # noqa: E731
    else:
        ffun = lambda t: T * (1.0 - lam * np.sin(omega * t)) - Kf(t) * np.asarray(thc(t), dtype=float)  # noqa: E731
    y = _magnus_steps(nodes, Kf, ffun, J, C, [th0, dth0])
    node_of_base = np.append(first, m.sum())
    hi = np.clip(np.searchsorted(base, t_out), 1, base.size - 1)
    pos = np.where(np.abs(base[hi] - t_out) <= np.abs(base[hi - 1] - t_out), hi, hi - 1)  # nearest node
    out = y[node_of_base[pos]]
    return out[:, 0], out[:, 1], int(m.sum())


def _run_radau(t_out, edges, T, lam, omega, kt, kc, J, C, model, thc, th0, dth0, rtol, steps_per_rev, scale):
    wn = math.sqrt(kt / J)
    thc_fun = (lambda t: 0.0) if thc is None else (lambda t: float(thc(t)))
    n_out = t_out.size
    theta = np.empty(n_out)
    dtheta = np.empty(n_out)
    theta[0], dtheta[0] = th0, dth0
    y = np.array([th0 / scale, dth0 / (scale * wn)])
    max_step = 2.0 * math.pi / omega / steps_per_rev
    nsteps = 0
    for a, b in zip(edges[:-1], edges[1:]):
        mid = 0.5 * (a + b)
        if model == "half-sine" and bool(_high_half(mid, omega)):
            Kfun = lambda t: kt + kc * abs(math.sin(omega * t))  # noqa: E731
        else:
            k_mid = float(system_stiffness(mid, omega, kt, kc, model))
            Kfun = lambda t, _k=k_mid: _k  # noqa: E731

        def rhs(t, u, Kfun=Kfun):
            K = Kfun(t)
            F = T * (1.0 - lam * math.sin(omega * t)) - K * thc_fun(t)
            return [wn * u[1], (F / scale - K * u[0] - C * wn * u[1]) / (J * wn)]

        def jac(t, u, Kfun=Kfun):
            return [[0.0, wn], [-Kfun(t) / (J * wn), -C / J]]

        sol = solve_ivp(
            rhs, (a, b), y, method="Radau", jac=jac, rtol=rtol, atol=rtol * 1e-2, max_step=max_step, dense_output=True
        )
        if not sol.success:
            raise RuntimeError(f"Radau failed on [{a}, {b}] s: {sol.message}")
        nsteps += sol.t.size - 1
        sel = (t_out > a) & (t_out <= b)
        if np.any(sel):
            u = sol.sol(t_out[sel])
            theta[sel] = u[0] * scale
            dtheta[sel] = u[1] * scale * wn
        y = sol.y[:, -1]
    return theta, dtheta, nsteps


def _dense_windows(t, theta, dtheta, windows, edges, Kf, ffun, J, C, dt):
    """Re-integrate (Magnus, step <= dt) over each window [a, b], starting from the sampled state at the
    last sample t_i <= a (the samples are integrator nodes). Returns the merged samples (t, theta, theta')
    of the input grid and all windows, sorted by time."""
    ts, ths, dths = [t], [theta], [dtheta]
    for a, b in windows:
        i = max(int(np.searchsorted(t, a, side="right")) - 1, 0)
        t0 = float(t[i])
        if b <= t0:
            continue
        n = max(1, int(math.ceil((b - t0) / dt)))
        nodes = np.union1d(np.linspace(t0, b, n + 1), edges[(edges > t0) & (edges < b)])
        y = _magnus_steps(nodes, Kf, ffun, J, C, [float(theta[i]), float(dtheta[i])])
        ts.append(nodes[1:])
        ths.append(y[1:, 0])
        dths.append(y[1:, 1])
    tt = np.concatenate(ts)
    order = np.argsort(tt, kind="stable")
    return tt[order], np.concatenate(ths)[order], np.concatenate(dths)[order]


def _merge(windows):
    out = []
    for a, b in sorted(windows):
        if out and a <= out[-1][1]:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [tuple(w) for w in out]


def _hermite_extreme(t, y, dy, k, sign):
    """Refine a sampled extremum at index k with the cubic Hermite interpolant on its two neighbouring
    intervals (sign +1: maximum, -1: minimum). Returns (t*, y*)."""
    best_t, best_y = float(t[k]), float(y[k])
    s = np.linspace(0.0, 1.0, 257)
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    for i in (k - 1, k):
        if i < 0 or i + 1 >= t.size:
            continue
        h = t[i + 1] - t[i]
        if h <= 0:
            continue
        v = h00 * y[i] + h10 * h * dy[i] + h01 * y[i + 1] + h11 * h * dy[i + 1]
        j = int(np.argmax(sign * v))
        if sign * v[j] > sign * best_y:
            best_t, best_y = float(t[i] + s[j] * h), float(v[j])
    return best_t, best_y


@dataclass
class Extremes:
    """Largest and smallest twist of a response, resolved through the ringing (see :func:`response_extremes`)."""

    max: float
    t_max: float
    min: float
    t_min: float
    t: np.ndarray  #: merged samples: the output grid plus the dense windows [s]
    theta: np.ndarray  #: theta at ``t`` [rad]


def response_extremes(
    t_end,
    mean_torque,
    lam,
    omega,
    kt,
    kc,
    J,
    C,
    model="half-sine",
    coupling=None,
    theta0="static",
    dtheta0=0.0,
    n_out=4001,
    t_from=0.0,
    samples_per_period=64,
    window_decays=30.0,
) -> Extremes:
    """max and min of theta(t) on [t_from, t_end] of :func:`simulate`, not limited by the output spacing.

    The torsional ringing (period 2 pi / omega_t ~ 0.1 ms for the thesis drill) that follows every
    switch of the stiffness (bilinear: a jump; half-sine: a kink) and the start is far shorter than the
    output spacing, so sampled extremes alias. The response is re-integrated at ``samples_per_period``
    steps per period of sqrt((K_t + K_c)/J) over a window of ``window_decays`` decay times
    1/(zeta omega_t) after the start and every switch (the whole half cycle if undamped), and
    around the sampled extremes; each extreme is then refined by cubic Hermite interpolation
    (theta, theta') between the dense samples. ``Extremes.t, .theta`` hold the merged samples
    (the envelope of the ringing for a plot).
    """
    r = simulate(
        t_end,
        mean_torque,
        lam,
        omega,
        kt,
        kc,
        J,
        C,
        model,
        coupling=coupling,
        theta0=theta0,
        dtheta0=dtheta0,
        n_out=n_out,
    )
    t_from = require_nonnegative("t_from", t_from)
    if t_from >= t_end:
        raise ValueError(f"t_from must be below t_end = {t_end} s, got {t_from!r}")
    spp = require_positive("samples_per_period", samples_per_period)
    window_decays = require_positive("window_decays", window_decays)
    w_hi = math.sqrt((kt + kc) / J)
    dt = 2.0 * math.pi / w_hi / spp
    zeta_t = C / (2.0 * math.sqrt(kt * J))
    edges = _switch_times(t_end, omega, model)
    span = math.pi / omega if zeta_t == 0.0 else min(window_decays / (zeta_t * r.natural_frequency), math.pi / omega)
    windows = [(e, min(e + span, t_end)) for e in edges[:-1]]
    late = r.t >= t_from
    for k in (int(np.flatnonzero(late)[np.argmax(r.theta[late])]), int(np.flatnonzero(late)[np.argmin(r.theta[late])])):
        windows.append((float(r.t[max(k - 1, 0)]), float(r.t[min(k + 1, r.t.size - 1)])))
    thc = _coupling_callable(coupling)
    Kf = _stiffness_fun(omega, kt, kc, model)
    T = float(mean_torque)
    if thc is None:
        ffun = lambda t: T * (1.0 - lam * np.sin(omega * t))  # noqa: E731
    else:
        ffun = lambda t: T * (1.0 - lam * np.sin(omega * t)) - Kf(t) * np.asarray(thc(t), dtype=float)  # noqa: E731
    tt, th, dth = _dense_windows(r.t, r.theta, r.dtheta, _merge(windows), edges, Kf, ffun, J, C, dt)
    sel = np.flatnonzero(tt >= t_from)
    kmax, kmin = sel[np.argmax(th[sel])], sel[np.argmin(th[sel])]
    tmax, vmax = _hermite_extreme(tt, th, dth, kmax, +1)
    tmin, vmin = _hermite_extreme(tt, th, dth, kmin, -1)
    return Extremes(vmax, tmax, vmin, tmin, tt, th)


def simulate_exact(
    t_end, mean_torque, lam, omega, kt, kc, J, C, model="linear", theta0="static", dtheta0=0.0, n_out=4001
) -> TorsionResult:
    """Closed-form response of eq 6.6 for piecewise-constant stiffness ("linear", "bilinear"), uncoupled.

    On each half revolution K_s is constant, so theta = T/K + Im(-T lambda H e^{i w t})
    (H = 1 / (K - J w^2 + i C w)) plus the damped free vibration that matches theta and
    theta' at the segment start. Exact to rounding: the independent route for
    :func:`simulate`. Needs an underdamped system (zeta < 1 at every K_s).
    """
    t_end, T, lam, omega, kt, kc, J, C, n_out = _validate_common(
        t_end, mean_torque, lam, omega, kt, kc, J, C, model, n_out
    )
    if model == "half-sine":
        raise ValueError("simulate_exact needs piecewise-constant stiffness: model must be 'linear' or 'bilinear'")
    dtheta0 = require_finite("dtheta0", dtheta0)
    t_out = np.linspace(0.0, t_end, n_out)
    edges = _switch_times(t_end, omega, model)
    K0 = float(system_stiffness(min(1e-9 * math.pi / omega, t_end / 2), omega, kt, kc, model))
    th = _initial_twist(theta0, T, K0, 0.0)
    dth = dtheta0
    theta = np.empty(n_out)
    dtheta = np.empty(n_out)
    theta[0], dtheta[0] = th, dth

    def particular(t, K):
        H = 1.0 / (K - J * omega**2 + 1j * C * omega)
        e = np.exp(1j * omega * t)
        return T / K + np.imag(-T * lam * H * e), np.imag(-T * lam * H * 1j * omega * e)

    for a, b in zip(edges[:-1], edges[1:]):
        K = float(system_stiffness(0.5 * (a + b), omega, kt, kc, model))
        ws = math.sqrt(K / J)
        zeta = C / (2.0 * math.sqrt(K * J))
        if zeta >= 1.0:
            raise ValueError(f"simulate_exact needs an underdamped system, got zeta = {zeta:.3g} at K = {K} Nm/rad")
        sig, wd = zeta * ws, ws * math.sqrt(1.0 - zeta**2)
        pa, pda = particular(a, K)
        A = th - pa
        B = (dth - pda + sig * A) / wd

        def state(t, a=a, sig=sig, wd=wd, K=K, A=A, B=B):  # this segment's constants, bound
            tau = np.asarray(t) - a
            e = np.exp(-sig * tau)
            c, s = np.cos(wd * tau), np.sin(wd * tau)
            p, pd = particular(t, K)
            return p + e * (A * c + B * s), pd + e * ((-sig * A + wd * B) * c + (-sig * B - wd * A) * s)

        sel = (t_out > a) & (t_out <= b)
        if np.any(sel):
            theta[sel], dtheta[sel] = state(t_out[sel])
        th, dth = (float(v) for v in state(b))
    K_out = system_stiffness(t_out, omega, kt, kc, model)
    qs = quasi_static(t_out, T, lam, omega, kt, kc, model)
    return TorsionResult(
        t_out,
        theta,
        dtheta,
        K_out,
        torque(t_out, T, lam, omega),
        np.zeros(n_out),
        qs,
        model,
        False,
        math.sqrt(kt / J),
        omega,
        "exact",
        0,
        {"segments": len(edges) - 1},
    )


# --- chapter 6: bending-torsion coupling ----------------------------------------------


def coupling_twist(orbit_result, orbit_params, radius: float = THESIS_DRILL.diameter / 2.0):
    """Bending-induced twist theta_c = S / R (eqs 6.9, 6.10) from a chapter-4 orbit.

    The orbit is non-dimensional (x = X / delta, tau = omega_n t; eqs 4.25, 4.28), so
    t = tau / omega_n, S = delta sqrt(x^2 + y^2) and theta_c = S / R with R the drill
    radius [m]. Returns (t [s], theta_c [rad]).
    """
    radius = require_positive("radius", radius)
    tau = np.asarray(orbit_result.tau, dtype=float)
    x = np.asarray(orbit_result.x, dtype=float)
    y = np.asarray(orbit_result.y, dtype=float)
    t = tau / float(orbit_params.omega_n)
    S = float(orbit_params.delta) * np.hypot(x, y)
    return t, S / radius


def coupling_callable(orbit_result, orbit_params, radius: float = THESIS_DRILL.diameter / 2.0):
    """theta_c(t) = delta |z(omega_n t)| / R as a callable of t [s].

    Exact when the orbit result has ``evaluate(tau)`` (:class:`drillcore.orbit.OrbitResult`:
    closed-form free flight, Runge-Kutta continuous extension in contact); otherwise cubic
    splines of the sampled x(t), y(t) (the components rather than |z|, which has a corner
    whenever the orbit passes close to the hole centre; with 4 orbit samples per unit tau the
    spline error is a few 1e-6 of max theta_c, i.e. ~5e-9 rad, more than the inertial
    excursions :func:`coupling_difference` measures).
    """
    radius = require_positive("radius", radius)
    k = float(orbit_params.delta) / radius
    if callable(getattr(orbit_result, "evaluate", None)):
        wn = float(orbit_params.omega_n)
        tau_stop = float(getattr(orbit_result, "tau_stop", np.inf))

        def exact(tt):
            tau = np.minimum(np.asarray(tt, dtype=float) * wn, tau_stop)
            return k * np.abs(orbit_result.evaluate(tau)[0]).reshape(np.shape(tt))

        return exact
    t = np.asarray(orbit_result.tau, dtype=float) / float(orbit_params.omega_n)
    x = np.asarray(orbit_result.x, dtype=float)
    y = np.asarray(orbit_result.y, dtype=float)
    if t.size < 4 or not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("the orbit must have >= 4 finite samples to interpolate theta_c")
    sx, sy = CubicSpline(t, x), CubicSpline(t, y)
    return lambda tt: k * np.hypot(sx(tt), sy(tt))


@dataclass
class CoupledResult:
    """The orbit (chapter 4), and the torsional response with and without the coupling."""

    orbit: object
    coupled: TorsionResult | None  #: None when the orbit is unbounded
    uncoupled: TorsionResult
    t_c: np.ndarray  #: orbit sample times [s]
    theta_c: np.ndarray  #: theta_c at t_c [rad]
    bounded: bool
    inputs: dict = field(default_factory=dict)  #: the torsional model's inputs (for :func:`coupling_difference`)


def simulate_coupled(
    orbit_params,
    t_end,
    mean_torque,
    lam,
    kt,
    kc,
    J,
    C,
    model="half-sine",
    radius: float = THESIS_DRILL.diameter / 2.0,
    n_out=4001,
    orbit_samples_per_tau=4.0,
    warn: bool = True,
    **kwargs,
) -> CoupledResult:
    """The coupled model of section 6.5: eqs 4.40/4.41 (the orbit) with eq 6.11.

    The coupling is one-way (the text: "twisting does not induce any additional
    lateral displacement"), so the orbit is simulated once by
    :func:`drillcore.orbit.simulate` over tau_end = omega_n t_end (the drill starting at
    rest at the hole centre), turned into theta_c(t) = S / R by :func:`coupling_callable`,
    and fed to :func:`simulate`. The spindle speed of the torsional model is the orbit's
    (``orbit_params.rpm``). ``lam`` is the torque's fluctuation factor (the orbit's force
    modulation is ``orbit_params.lam``). Extra keyword arguments go to :func:`simulate`.
    An unbounded orbit (chapter 4: friction-driven whirl) gives ``coupled = None`` and
    ``bounded = False``, with one RuntimeWarning (``warn=False``: none; check ``bounded``).
    theta_c is the orbit's exact evaluation (:func:`coupling_callable`).
    """
    from . import orbit
    from .params import rpm_to_rad_s

    t_end = require_positive("t_end", t_end)
    n_orbit = max(
        2001,
        int(
            math.ceil(
                require_positive("orbit_samples_per_tau", orbit_samples_per_tau) * float(orbit_params.omega_n) * t_end
            )
        )
        + 1,
    )
    res = orbit.simulate(orbit_params, float(orbit_params.omega_n) * t_end, n_out=n_orbit, warn=False)
    bounded = bool(getattr(res, "bounded", True))
    omega = float(rpm_to_rad_s(orbit_params.rpm))
    unc = simulate(t_end, mean_torque, lam, omega, kt, kc, J, C, model, n_out=n_out, **kwargs)
    inputs = dict(
        t_end=t_end,
        mean_torque=mean_torque,
        lam=lam,
        omega=omega,
        kt=kt,
        kc=kc,
        J=J,
        C=C,
        model=model,
        radius=radius,
        orbit_params=orbit_params,
        kwargs=dict(kwargs),
    )
    if not bounded and warn:
        warnings.warn(
            f"the orbit is unbounded ({orbit_params}): theta_c grows without limit, so the "
            "coupled torsional response is not computed",
            RuntimeWarning,
            stacklevel=2,
        )
    t_c, th_c = coupling_twist(res, orbit_params, radius)
    if not bounded:
        return CoupledResult(res, None, unc, t_c, th_c, False, inputs)
    cpl = simulate(
        t_end,
        mean_torque,
        lam,
        omega,
        kt,
        kc,
        J,
        C,
        model,
        coupling=coupling_callable(res, orbit_params, radius),
        n_out=n_out,
        **kwargs,
    )
    return CoupledResult(res, cpl, unc, t_c, th_c, True, inputs)


@dataclass
class CouplingDifference:
    """theta_coupled - theta_uncoupled = d(t) after ``t_from``, resolved on a dense grid (SI, rad)."""

    bound: float  #: max |d + theta_c|: how closely d follows -theta_c
    excursion: float  #: max d (> 0: the coupled twist exceeds the uncoupled one there)
    t_excursion: float  #: where [s]
    theta_c_at_excursion: float
    n_positive: int  #: dense samples with d > 0
    min: float  #: min d
    dt: float  #: spacing of the dense windows [s]
    n_windows: int  #: centre passages (local minima of theta_c) resolved

    @property
    def always_smaller(self) -> bool:
        return self.excursion < 0.0


def coupling_difference(
    cr: CoupledResult, t_from: float = 0.02, dt: float = 1e-6, half_window: float = 2e-4
) -> CouplingDifference:
    """The coupled-minus-uncoupled twist d(t) of a :func:`simulate_coupled` run, on a dense grid.

    By linearity d obeys J d'' + C_d d' + K_s(t) d = -K_s(t) theta_c(t) (eq 6.11 minus eq 6.6), whatever
    the torque, so it is integrated directly (:func:`simulate` with T = 0, from d(0) = -theta_c(0)) at
    the Magnus step spacing 1/omega_t, with the exact theta_c of the orbit, then re-integrated at ``dt``
    over +-``half_window`` around every local minimum of theta_c after ``t_from`` — the orbit's passes
    near the hole centre, where theta_c is smallest and most sharply curved and the inertial term
    (J theta_c'' + C_d theta_c')/K_s can exceed theta_c. Quasi-statically d = -theta_c.
    """
    if not cr.bounded:
        raise ValueError("the orbit is unbounded: there is no coupled response (check CoupledResult.bounded)")
    a = cr.inputs
    t_from = require_nonnegative("t_from", t_from)
    dt = require_positive("dt", dt)
    half_window = require_positive("half_window", half_window)
    thc = coupling_callable(cr.orbit, a["orbit_params"], a["radius"])
    wt = math.sqrt(a["kt"] / a["J"])
    n_mid = int(math.ceil(a["t_end"] * wt)) + 1
    d = simulate(
        a["t_end"], 0.0, 0.0, a["omega"], a["kt"], a["kc"], a["J"], a["C"], a["model"], coupling=thc, n_out=n_mid
    )
    late = np.flatnonzero(d.t >= t_from)
    th = d.theta_c
    mins = [k for k in late[1:-1] if th[k] <= th[k - 1] and th[k] < th[k + 1]]
    windows = _merge([(max(d.t[k] - half_window, 0.0), min(d.t[k] + half_window, a["t_end"])) for k in mins])
    Kf = _stiffness_fun(a["omega"], a["kt"], a["kc"], a["model"])
    ffun = lambda t: -Kf(t) * np.asarray(thc(t), dtype=float)  # noqa: E731
    edges = _switch_times(a["t_end"], a["omega"], a["model"])
    tt, dd, _ = _dense_windows(d.t, d.theta, d.dtheta, windows, edges, Kf, ffun, a["J"], a["C"], dt)
    sel = tt >= t_from
    tt, dd = tt[sel], dd[sel]
    tc = np.asarray(thc(tt), dtype=float)
    k = int(np.argmax(dd))
    return CouplingDifference(
        float(np.max(np.abs(dd + tc))),
        float(dd[k]),
        float(tt[k]),
        float(tc[k]),
        int(np.count_nonzero(dd > 0)),
        float(dd.min()),
        dt,
        len(windows),
    )
