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

Integration (:func:`simulate`). The equation is *linear* in each region
except for the unit vector z/r of the contact term:

* **no contact** (r < 1): z'' + 2 xi z' + a z = f is a linear oscillator
  driven by three rotating harmonics (frequencies rho, 4 rho, -2 rho:
  (1 - lambda sin 3 theta) e^{i theta} = e^{i theta} + (i lambda/2)
  (e^{4 i theta} - e^{-2 i theta})). It is propagated *exactly*, in closed
  form (particular solution + two complex exponentials), and the instant the
  orbit reaches the wall is located as a root of |z(tau)|^2 - 1 of that closed
  form (every local maximum of |z| is checked, so grazing contacts are not
  missed);
* **contact** (r >= 1): integrated by an embedded Runge-Kutta 8(5,3) pair
  (the coefficients of Hairer's DOP853) with
  its 7th-order continuous extension; the right-hand side is the smooth contact
  law (its analytic continuation just below r = 1), and the exit from contact is
  located as the root of |z|^2 - 1 of the continuous extension. The contact
  loop runs compiled (numba, a dependency: :mod:`drillcore._orbit_kernel`);
  the Python loop here (scalar complex arithmetic) is the fallback and the
  reference the kernel is tested against (they agree to rounding).

So no step straddles the switch at r = 1, where the stiffness jumps by a factor
1 + alpha (about 200). :func:`simulate_reference` is an independent route
(``scipy.integrate.solve_ivp`` on eqs 4.40/4.41 as printed, restarted at every
located switch) used by the tests and the benchmark.

Unbounded orbits: in sustained contact, in the deep-contact limit (r >> 1),
the wall is a complex stiffness b (1 + i mu) and friction feeds a backward
whirl with growth rate about mu b / (2 sqrt(a + b)) - xi > 0, so a drill that stops leaving the wall
spirals outward without bound. :func:`simulate` stops when r exceeds
``r_limit``, marks the result ``bounded = False`` and warns
(:class:`UnboundedOrbitWarning`) naming the case.

Hole geometry (:func:`lip_locus`, :func:`hole_profile`, :func:`hole_metrics`):
the outer corner of each cutting lip is at the drill centre plus the lip
radius R = D/2 turned with the drill; the hole is the envelope of both lips
(at each polar angle the largest radius any lip reaches), per revolution.
"""

from __future__ import annotations

import cmath
import dataclasses
import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, linprog

from .modal import first_natural_frequency_rad_s
from .numerics import dop853 as _dop
from .params import (
    MM,
    STEEL_DENSITY,
    Drill,
    require_finite,
    require_int,
    require_nonnegative,
    require_positive,
    rpm_to_rad_s,
)

__all__ = [
    "KT_SLOPE_NM_PER_DEG",
    "LIP_ANGLE",
    "UnboundedOrbitWarning",
    "OrbitParams",
    "self_a",
    "torsional_stiffness",
    "lateral_stiffness",
    "work_stiffness",
    "stiffness_ratio",
    "equivalent_stiffness",
    "natural_frequency",
    "DerivedParameters",
    "derived_parameters",
    "model_frequencies",
    "OrbitResult",
    "compiled_available",
    "simulate",
    "OrbitIntegrator",
    "WHIRL_CONTACT_PERIODS",
    "unbounded_cause",
    "MAX_DEFAULT_N_OUT",
    "default_n_out",
    "rhs_4_40",
    "simulate_reference",
    "free_steady_state",
    "LipLocus",
    "lip_radius",
    "lip_locus",
    "HoleProfile",
    "hole_profile",
    "revolutions",
    "minimum_zone",
    "hole_metrics",
    "hole_history",
    "orbit_shape",
]

# --- measured input (not a thesis result to reproduce) ---------------------------------------
#: Slope of the torsion test curve of the 13 mm drill, cutting direction [N m / degree]:
#: chapter 5, figure 5.9, quoted in section 4.5.1 (eq 4.42). Measured data, so an input.
KT_SLOPE_NM_PER_DEG = 5.6992

#: Lip orientation relative to the imbalance direction R [rad] used by :func:`lip_locus`
#: by default. Section 4.2: "Direction 'R' is always perpendicular to cutting lips";
#: 0 would put the lips along the force (see the notebook and discrepancies/ch04.md).
LIP_ANGLE = 0.5 * math.pi


class UnboundedOrbitWarning(RuntimeWarning):
    """The orbit grew past ``r_limit`` clearances (a result, not a crash); the message names the cause
    (:func:`unbounded_cause`: friction-driven whirl, or unbounded)."""


# --- parameters -------------------------------------------------------------------------------
@dataclass(frozen=True)
class OrbitParams:
    """Parameters of the lumped orbit model, SI (Table 4.1 defaults).

    Parameters
    ----------
    xi : damping ratio C_d / (2 M omega_n) (eq 4.27), > 0.
    alpha : stiffness ratio K_w / K_d (eq 4.26), > 0.
    k : equivalent stiffness 4 K_d K_w / (sqrt K_d + sqrt K_w)^2 [N/m] (eq 4.27).
    delta : radial clearance [m].
    lam : amplitude modulation factor lambda (eqs 4.18/4.19), >= 0.
    mu : wall friction coefficient, >= 0.
    omega_n : natural frequency used to scale time, tau = omega_n t [rad/s] (eq 4.28).
    rpm : spindle speed N [rev/min]; omega = 2 pi N / 60, rho = omega / omega_n.
    force : imbalance force amplitude F_imbx = F_imby [N], >= 0.
    phi : phase of the rotating force [rad] (Table 4.1: 0).
    """

    xi: float = 0.07
    alpha: float = 200.0
    k: float = 129.9e3
    delta: float = 40e-6
    lam: float = 1.0
    mu: float = 0.25
    omega_n: float = 2000.0
    rpm: float = 100.0
    force: float = 0.2
    phi: float = 0.0

    def __post_init__(self):
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, (bool, np.bool_)):
                raise ValueError(f"{f.name} must be a real number, not a bool, got {v!r}")
        vals = {
            "xi": require_positive("xi", self.xi),
            "alpha": require_positive("alpha", self.alpha),
            "k": require_positive("k", self.k),
            "delta": require_positive("delta", self.delta),
            "lam": require_nonnegative("lam", self.lam),
            "mu": require_nonnegative("mu", self.mu),
            "omega_n": require_positive("omega_n", self.omega_n),
            "rpm": require_positive("rpm", self.rpm),
            "force": require_nonnegative("force", self.force),
            "phi": require_finite("phi", self.phi),
        }
        if vals["xi"] ** 2 >= self_a(vals["alpha"]) * (1 - 1e-9):
            raise ValueError(
                f"xi must be below sqrt(K_d/k) = {math.sqrt(self_a(vals['alpha'])):.4f} "
                f"(an under-damped free drill), got {self.xi!r}"
            )
        for name, v in vals.items():
            object.__setattr__(self, name, v)

    # derived, non-dimensional
    @property
    def omega(self) -> float:
        """Forcing (spindle) angular speed omega = 2 pi N / 60 [rad/s] (section 4.5.5)."""
        return float(rpm_to_rad_s(self.rpm))

    @property
    def rho(self) -> float:
        """Frequency ratio rho = omega / omega_n (eq 4.26)."""
        return self.omega / self.omega_n

    @property
    def f0(self) -> float:
        """Non-dimensional force amplitude F / (k delta) (eq 4.20)."""
        return self.force / (self.k * self.delta)

    @property
    def a(self) -> float:
        """K_d / k = (1 + sqrt alpha)^2 / (4 alpha) (eq 4.37): the free drill's tau-stiffness."""
        return self_a(self.alpha)

    @property
    def b(self) -> float:
        """K_w / k = (1 + sqrt alpha)^2 / 4 (eq 4.38): the wall's tau-stiffness."""
        return (1.0 + math.sqrt(self.alpha)) ** 2 / 4.0

    @property
    def tau_per_rev(self) -> float:
        """Non-dimensional time of one spindle revolution, 2 pi / rho."""
        return 2.0 * math.pi / self.rho

    def harmonics(self):
        """(amplitudes F_k, frequencies w_k) with f(tau) = sum F_k exp(i w_k tau) (eqs 4.18/4.19)."""
        c = self.f0 * cmath.exp(1j * self.phi)
        h = 0.5j * self.lam
        return (np.array([c, c * h, -c * h]), np.array([1.0, 4.0, -2.0]) * self.rho)

    def replace(self, **changes) -> "OrbitParams":
        return dataclasses.replace(self, **changes)

    @classmethod
    def from_thesis_units(
        cls,
        rpm=100.0,
        force_N=0.2,
        lam=1.0,
        delta_mm=0.04,
        mu=0.25,
        xi=0.07,
        alpha=200.0,
        k_N_mm=129.9,
        omega_n=2000.0,
        phi=0.0,
    ) -> "OrbitParams":
        """Build from the units of Table 4.1 (k in N/mm, delta in mm, omega_n in rad/s)."""
        return cls(
            xi=xi,
            alpha=alpha,
            k=require_positive("k_N_mm", k_N_mm) / MM,
            delta=require_positive("delta_mm", delta_mm) * MM,
            lam=lam,
            mu=mu,
            omega_n=omega_n,
            rpm=rpm,
            force=force_N,
            phi=phi,
        )

    def label(self) -> str:
        """Short description of the case (used in warnings and notes)."""
        return f"N = {self.rpm:g} rpm, F = {self.force:g} N, lambda = {self.lam:g}"


def self_a(alpha: float) -> float:
    return (1.0 + math.sqrt(alpha)) ** 2 / (4.0 * alpha)


# --- derived parameters (section 4.5) ---------------------------------------------------------
def torsional_stiffness(slope_Nm_per_deg: float = KT_SLOPE_NM_PER_DEG) -> float:
    """K_t [N m/rad] from the torsion-test slope in N m/degree (eq 4.42): slope * 180 / pi."""
    return require_positive("slope_Nm_per_deg", slope_Nm_per_deg) * 180.0 / math.pi


def lateral_stiffness(drill: Drill | None = None, phase: float = 0.0) -> float:
    """K_d = 1 N / |tip deflection| [N/m] of the twisted cantilever of chapter 2 (eq 4.43)."""
    from .static import tip_deflection

    return 1.0 / abs(tip_deflection(drill or Drill(), phase, 1.0))


def work_stiffness(Kt: float, Kd: float, radius: float) -> float:
    """K_w = K_t / r^2 - K_d [N/m] (eq 4.6), r the drill radius [m]."""
    return require_positive("Kt", Kt) / require_positive("radius", radius) ** 2 - require_positive("Kd", Kd)


def stiffness_ratio(Kw: float, Kd: float) -> float:
    """alpha = K_w / K_d (eq 4.26)."""
    return require_positive("Kw", Kw) / require_positive("Kd", Kd)


def equivalent_stiffness(Kd: float, Kw: float) -> float:
    """k = 4 K_d K_w / (sqrt K_d + sqrt K_w)^2 [N/m] (eq 4.27)."""
    Kd, Kw = require_positive("Kd", Kd), require_positive("Kw", Kw)
    return 4.0 * Kd * Kw / (math.sqrt(Kd) + math.sqrt(Kw)) ** 2


def natural_frequency(drill: Drill | None = None, density: float = STEEL_DENSITY, phase: float = 0.0) -> float:
    """omega_n [rad/s]: the first bending natural frequency of chapter 3 (section 4.5.4).

    :func:`drillcore.modal.first_natural_frequency_rad_s` for the drill with the mass per length of its
    D x b strip at ``density``.
    """
    drill = drill or Drill()
    return first_natural_frequency_rad_s(drill, drill.mass_per_length(density), phase)


@dataclass(frozen=True)
class DerivedParameters:
    """Section 4.5 parameters derived from chapters 2, 3 and 5 (SI)."""

    Kt: float
    Kd: float
    Kw: float
    alpha: float
    k: float
    omega_n: float | None
    omega_n_note: str = ""

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def derived_parameters(
    drill: Drill | None = None,
    kt_slope_Nm_per_deg: float | None = None,
    density: float = STEEL_DENSITY,
    phase: float = 0.0,
    *,
    kt: float | None = None,
) -> DerivedParameters:
    """K_t (eq 4.42), K_d (eq 4.43), K_w (eq 4.6), alpha (eq 4.26), k (eq 4.27) and omega_n (ch. 3).

    K_t comes from ``kt`` [N m/rad] when given, else from the torsion-test slope ``kt_slope_Nm_per_deg``
    [N m/degree] (eq 4.42) when given, else from the drill's diameter by
    :func:`drillcore.torsion.drill_torsional_stiffness` (measured at a tested diameter - the 13 mm drill's
    is eq 4.42's 5.6992 N m/deg - the chapter-5 fit K_t = c D^n at any other). Give at most one of the two.
    """
    drill = drill or Drill()
    if kt is not None and kt_slope_Nm_per_deg is not None:
        raise ValueError(
            "give kt [N m/rad] or kt_slope_Nm_per_deg [N m/degree], not both "
            f"(got kt = {kt!r}, kt_slope_Nm_per_deg = {kt_slope_Nm_per_deg!r})"
        )
    if kt is not None:
        Kt = require_positive("kt", kt)
    elif kt_slope_Nm_per_deg is not None:
        Kt = torsional_stiffness(kt_slope_Nm_per_deg)
    else:
        from .torsion import drill_torsional_stiffness

        Kt = drill_torsional_stiffness(drill.diameter / MM).kt
    Kd = lateral_stiffness(drill, phase)
    Kw = work_stiffness(Kt, Kd, drill.diameter / 2.0)
    if not Kw > 0.0:
        raise ValueError(
            f"K_w = K_t/r^2 - K_d = {Kw:.4g} N/m is not positive for this drill (K_t = {Kt:.4g} N m/rad, "
            f"r = D/2 = {drill.diameter / 2 / MM:.4g} mm, K_d = {Kd:.4g} N/m): eq 4.6 gives no work "
            "stiffness; give alpha, k_N_mm and omega_n_rad_s instead of deriving them"
        )
    try:
        wn, note = natural_frequency(drill, density, phase), "drillcore.modal, first mode"
    except RuntimeError as e:
        wn, note = None, str(e)
    return DerivedParameters(Kt, Kd, Kw, stiffness_ratio(Kw, Kd), equivalent_stiffness(Kd, Kw), wn, note)


def model_frequencies(params: OrbitParams) -> dict:
    """Natural frequencies the non-dimensional model actually has (eq 4.36 divides by k, not M omega_n^2).

    Returns the free and in-contact undamped frequencies in tau units and in rad/s,
    and the spindle speeds [rpm] at which the forcing components (rho, 4 rho, -2 rho)
    meet the free-drill frequency.
    """
    wf, wc = math.sqrt(params.a), math.sqrt(params.a + params.b)
    per_rpm = params.omega_n * 60.0 / (2.0 * math.pi)
    return {
        "free_tau": wf,
        "free_rad_s": wf * params.omega_n,
        "free_Hz": wf * params.omega_n / (2 * math.pi),
        "contact_tau": wc,
        "contact_rad_s": wc * params.omega_n,
        "resonance_rpm": {"rho": wf * per_rpm, "4rho": wf * per_rpm / 4.0, "2rho": wf * per_rpm / 2.0},
        "intended_resonance_rpm": {"rho": per_rpm, "4rho": per_rpm / 4.0, "2rho": per_rpm / 2.0},
        "whirl_growth_tau": params.mu * params.b / (2.0 * wc) - params.xi,
    }


# --- the integrator ---------------------------------------------------------------------------
_NS = _dop.N_STAGES  # 12
_A = [[float(c) for c in row] for row in _dop.A]
_C = [float(c) for c in _dop.C]
_B = [float(c) for c in _dop.B]
_E3 = [float(c) for c in _dop.E3]
_E5 = [float(c) for c in _dop.E5]
_D = [[float(c) for c in row] for row in _dop.D]
_AROWS = [[(j, _A[s][j]) for j in range(s) if _A[s][j] != 0.0] for s in range(16)]
_BNZ = [(j, _B[j]) for j in range(_NS) if _B[j] != 0.0]
_E3NZ = [(j, _E3[j]) for j in range(_NS + 1) if _E3[j] != 0.0]
_E5NZ = [(j, _E5[j]) for j in range(_NS + 1) if _E5[j] != 0.0]
_DNZ = [[(j, row[j]) for j in range(16) if row[j] != 0.0] for row in _D]


@dataclass
class _Free:
    t0: float
    t1: float
    c1: complex
    c2: complex


@dataclass
class OrbitResult:
    """A simulated orbit (non-dimensional: x = X/delta, tau = omega_n t).

    Attributes
    ----------
    tau, x, y, vx, vy : ndarrays at the output points (truncated at ``tau_stop`` when unbounded).
    bounded : False when r exceeded ``r_limit`` (integration stopped there).
    tau_end : requested end; tau_stop : where integration stopped (== tau_end when bounded).
    events : tau of every switch between free flight and contact.
    n_steps, n_rejected : Runge-Kutta steps in contact (free flight takes none).
    """

    params: OrbitParams
    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    bounded: bool
    tau_end: float
    tau_stop: float
    events: np.ndarray
    n_steps: int
    n_rejected: int
    tol: float
    _free: list = field(default_factory=list, repr=False)
    _steps: tuple = field(default=(), repr=False)

    @property
    def r(self) -> np.ndarray:
        return np.hypot(self.x, self.y)

    def evaluate(self, tau):
        """(z, dz/dtau) of the orbit at ``tau`` (array, within [0, tau_stop]) from the exact free-flight
        solution or the Runge-Kutta continuous extension."""
        return _evaluate(self, np.asarray(tau, dtype=float))

    def contact_fraction(self) -> float:
        """Share of [0, tau_stop] spent in contact with the wall."""
        free = sum(s.t1 - s.t0 for s in self._free)
        return 1.0 - free / self.tau_stop if self.tau_stop > 0 else 0.0


class _Model:
    """Region-wise data of one parameter set."""

    def __init__(self, p: OrbitParams):
        self.p = p
        self.xi, self.a, self.rho = p.xi, p.a, p.rho
        self.B = p.b * complex(1.0, p.mu)
        self.c0 = p.f0 * cmath.exp(1j * p.phi)
        self.lam = p.lam
        Fk, wk = p.harmonics()
        self.Fk, self.wk = Fk, wk
        # free flight: particular solution of z'' + 2 xi z' + a z = f
        self.Pk = Fk / (self.a - wk**2 + 2j * p.xi * wk)
        self._pw = [(complex(P), float(w)) for P, w in zip(self.Pk, wk)]
        d = cmath.sqrt(p.xi**2 - self.a)
        self.s1, self.s2 = -p.xi + d, -p.xi - d
        wmax = max(4.0 * p.rho, abs(d.imag), 1e-3)
        self.dt_scan = (2.0 * math.pi / wmax) / 16.0  # maxima of r between samples are found from dr/dt

    # forcing and contact right-hand side
    def acc(self, t, z, v):
        th = self.rho * t
        f = self.c0 * (1.0 - self.lam * math.sin(3.0 * th)) * cmath.exp(1j * th)
        r = abs(z)
        return f - 2.0 * self.xi * v - self.a * z - self.B * (1.0 - 1.0 / r) * z

    # exact free flight
    def particular(self, t):
        e = np.exp(1j * np.multiply.outer(t, self.wk))
        return e @ self.Pk, e @ (1j * self.wk * self.Pk)

    def free_scalar(self, t, t0, c1, c2):
        """(z, z') of the free flight at one time t (Python complex arithmetic)."""
        z = v = 0j
        for P, w in self._pw:
            e = P * cmath.exp(1j * w * t)
            z += e
            v += 1j * w * e
        e1, e2 = c1 * cmath.exp(self.s1 * (t - t0)), c2 * cmath.exp(self.s2 * (t - t0))
        return z + e1 + e2, v + self.s1 * e1 + self.s2 * e2

    def free_coeffs(self, t0, z0, v0):
        p, dp = self.free_scalar(t0, t0, 0j, 0j)
        w0, dw0 = z0 - p, v0 - dp
        c1 = (dw0 - self.s2 * w0) / (self.s1 - self.s2)
        return c1, w0 - c1

    def free_eval(self, t, t0, c1, c2):
        p, dp = self.particular(t)
        e1, e2 = np.exp(self.s1 * (t - t0)), np.exp(self.s2 * (t - t0))
        return p + c1 * e1 + c2 * e2, dp + self.s1 * c1 * e1 + self.s2 * c2 * e2

    def find_contact(self, t0, t_end, c1, c2):
        """First tau in (t0, t_end] where the free orbit reaches r = 1, else None."""

        def g(t):
            z, _ = self.free_scalar(t, t0, c1, c2)
            return z.real * z.real + z.imag * z.imag - 1.0

        def dg(t):
            z, v = self.free_scalar(t, t0, c1, c2)
            return 2.0 * (z.real * v.real + z.imag * v.imag)

        start, n = t0, 32
        while start < t_end:
            ts = start + self.dt_scan * np.arange(n + 1)
            if ts[-1] >= t_end:
                ts = np.append(ts[ts < t_end], t_end)
            z, v = self.free_eval(ts, t0, c1, c2)
            gs = np.abs(z) ** 2 - 1.0
            dgs = 2.0 * (np.conj(z) * v).real
            if start == t0:
                gs[0] = min(gs[0], -1e-300)  # leaving the wall: the start is not a new contact
            cross = (gs[1:] > _G_GRAZE) & (gs[:-1] < 0.0)
            peak = (dgs[:-1] > 0.0) & (dgs[1:] <= 0.0)  # a local maximum of r inside
            for i in np.nonzero(cross | peak)[0]:
                lo, hi = float(ts[i]), float(ts[i + 1])
                if not cross[i]:
                    if dg(lo) <= 0.0 or dg(hi) > 0.0:
                        continue
                    hi = brentq(dg, lo, hi, xtol=1e-15, rtol=1e-15)
                    if g(hi) <= _G_GRAZE:  # misses the wall, or grazes it by < 1e-13 clearance
                        continue
                if lo == t0:
                    # the orbit starts on the wall (r = 1 to rounding) moving inward: bracket the
                    # return from the bottom of the dip, never from the start itself
                    if dg(lo) < 0.0 and dg(hi) > 0.0:
                        lo = brentq(dg, lo, hi, xtol=1e-15, rtol=1e-15)
                    else:
                        sub = np.linspace(lo, hi, 257)[1:]
                        zz, _ = self.free_eval(sub, t0, c1, c2)
                        lo = float(sub[np.argmin(np.abs(zz))])
                    if g(lo) >= 0.0:
                        return lo
                return brentq(g, lo, hi, xtol=1e-15, rtol=1e-15)
            start = float(ts[-1])
            n = min(4 * n, 8192)
        return None


def _stages(acc, t, z, v, h, Kz, Kv, start, stop):
    """Append the Runge-Kutta stages start..stop-1 (rows of _AROWS) to Kz, Kv: the step's own stages
    and, past _NS, those of the continuous extension."""
    for s in range(start, stop):
        dz = 0j
        dv = 0j
        for j, c in _AROWS[s]:
            dz += c * Kz[j]
            dv += c * Kv[j]
        zs = z + h * dz
        vs = v + h * dv
        Kz.append(vs)
        Kv.append(acc(t + _C[s] * h, zs, vs))


def _dop_step(m: _Model, t, z, v, az, h):
    """One DOP853 step of (z, v)' = (v, acc). Returns z_new, v_new, a_new, err_norm-pieces, stages."""
    acc = m.acc
    Kz = [v]
    Kv = [az]
    _stages(acc, t, z, v, h, Kz, Kv, 1, _NS)
    dz = 0j
    dv = 0j
    for j, c in _BNZ:
        dz += c * Kz[j]
        dv += c * Kv[j]
    zn = z + h * dz
    vn = v + h * dv
    an = acc(t + h, zn, vn)
    Kz.append(vn)
    Kv.append(an)
    return zn, vn, an, Kz, Kv


def _dop_error(Kz, Kv, h, z, v, zn, vn, rtol, atol):
    sz = atol + rtol * max(abs(z), abs(zn))
    sv = atol + rtol * max(abs(v), abs(vn))
    e5z = e5v = e3z = e3v = 0j
    for j, c in _E5NZ:
        e5z += c * Kz[j]
        e5v += c * Kv[j]
    for j, c in _E3NZ:
        e3z += c * Kz[j]
        e3v += c * Kv[j]
    n5 = (abs(e5z) / sz) ** 2 + (abs(e5v) / sv) ** 2
    n3 = (abs(e3z) / sz) ** 2 + (abs(e3v) / sv) ** 2
    if n5 == 0.0 and n3 == 0.0:
        return 0.0
    return abs(h) * n5 / math.sqrt((n5 + 0.01 * n3) * 2.0)


def _dense(m: _Model, t, h, z, v, zn, vn, Kz, Kv):
    """Coefficients (7 for z, 7 for v) of DOP853's continuous extension on [t, t + h]."""
    _stages(m.acc, t, z, v, h, Kz, Kv, _NS + 1, 16)
    Dz, Dv = zn - z, vn - v
    Fz = [Dz, h * Kz[0] - Dz, 2.0 * Dz - h * (Kz[_NS] + Kz[0])]
    Fv = [Dv, h * Kv[0] - Dv, 2.0 * Dv - h * (Kv[_NS] + Kv[0])]
    for row in _DNZ:
        sz = 0j
        sv = 0j
        for j, c in row:
            sz += c * Kz[j]
            sv += c * Kv[j]
        Fz.append(h * sz)
        Fv.append(h * sv)
    return Fz, Fv


def _poly(F, x):
    """DOP853 dense polynomial at fraction x (scalar or array), without the y_old term."""
    y = F[6] * x
    y = (y + F[5]) * (1 - x)
    y = (y + F[4]) * x
    y = (y + F[3]) * (1 - x)
    y = (y + F[2]) * x
    y = (y + F[1]) * (1 - x)
    y = (y + F[0]) * x
    return y


#: a free orbit whose r^2 - 1 peaks below this is taken as missing the wall (penetration < 5e-14 delta)
_G_GRAZE = 1e-13
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
_XCHECK = (0.25, 0.5, 0.75, 1.0)  # where each contact step is checked for leaving the wall


def _contact_phase(m: _Model, t, z, v, t_end, tol, r_limit, h, steps, counts):
    """Integrate in contact from (t, z, v) until the exit r = 1, t_end or r > r_limit.

    Returns (t, z, v, status, h) with status 'exit', 'end' or 'unbounded'.
    """
    rtol = atol = tol
    az = m.acc(t, z, v)
    if h is None or h <= 0:
        h = 0.1 / math.sqrt(m.a + abs(m.B))  # a tenth of a radian of the contact oscillation
    hmax = 1.0
    h = min(h, hmax)
    first = True
    rejected = False
    while True:
        hh = min(h, t_end - t)
        if hh <= 1e-14 * max(1.0, t):
            return t_end, z, v, "end", h
        zn, vn, an, Kz, Kv = _dop_step(m, t, z, v, az, hh)
        err = _dop_error(Kz, Kv, hh, z, v, zn, vn, rtol, atol)
        if err > 1.0:
            counts[1] += 1
            h = hh * max(_MIN_FACTOR, _SAFETY * err ** (-1.0 / 8.0))
            rejected = True
            continue
        counts[0] += 1
        fac = _MAX_FACTOR if err == 0.0 else min(_MAX_FACTOR, _SAFETY * err ** (-1.0 / 8.0))
        if rejected:  # no growth right after a rejection (as Hairer's DOP853)
            fac = min(1.0, fac)
            rejected = False
        h_next = min(hh * fac, hmax)
        Fz, Fv = _dense(m, t, hh, z, v, zn, vn, Kz, Kv)
        rn = abs(zn)
        gq = [abs(z + _poly(Fz, x)) ** 2 - 1.0 for x in _XCHECK]
        if min(gq) < 0.0:
            i = next(i for i, g in enumerate(gq) if g < 0.0)
            if i == 0 and first and hh > 1e-9:
                # a contact shorter than a quarter of the step: resolve it with smaller steps
                counts[1] += 1
                h = hh / 8.0
                continue

            def gx(x, z=z, Fz=Fz):  # this step's start and stage polynomial, bound
                return abs(z + _poly(Fz, x)) ** 2 - 1.0

            lo = _XCHECK[i - 1] if i else 0.0
            if gx(lo) <= 0.0:  # the step starts on the wall (r = 1)
                lo = 1e-9
            if gx(lo) <= 0.0:  # grazing entry that turns back at once
                x_root = lo
            else:
                x_root = brentq(gx, lo, _XCHECK[i], xtol=1e-15, rtol=1e-15)
            te = t + x_root * hh
            ze = z + _poly(Fz, x_root)
            ve = v + _poly(Fv, x_root)
            steps.append((t, hh, z, v, Fz, Fv, te))
            return te, ze, ve, "exit", h_next
        steps.append((t, hh, z, v, Fz, Fv, t + hh))
        first = False
        t, z, v, az = t + hh, zn, vn, an
        h = h_next
        if rn > r_limit:
            return t, z, v, "unbounded", h


def _contact_phase_compiled(m: _Model, t, z, v, t_end, tol, r_limit, chunks, counts):
    """The contact phase by the numba kernel of :mod:`drillcore._orbit_kernel` (same algorithm)."""
    from . import _orbit_kernel as K

    par = np.array([m.xi, m.a, m.rho, m.lam, m.c0, m.B], dtype=np.complex128)
    h = 0.1 / math.sqrt(m.a + abs(m.B))
    cap = 1024
    while True:
        rec = (
            np.empty(cap),
            np.empty(cap),
            np.empty(cap, complex),
            np.empty(cap, complex),
            np.empty((cap, 7), complex),
            np.empty((cap, 7), complex),
            np.empty(cap),
        )
        t, z, v, status, h, n, n_acc, n_rej = K.contact(
            t,
            z,
            v,
            t_end,
            tol,
            r_limit,
            h,
            par,
            rec[0],
            rec[1],
            rec[2],
            rec[3],
            rec[4],
            rec[5],
            rec[6],
            K.A,
            K.C,
            K.B,
            K.E3,
            K.E5,
            K.D,
        )
        counts[0] += n_acc
        counts[1] += n_rej
        if n:
            chunks.append(tuple(r[:n] for r in rec))
        if status != 3:
            return t, z, v, ("end", "exit", "unbounded")[status]


def compiled_available() -> bool:
    """True when numba can be imported (it is a dependency), so :func:`simulate` uses the compiled
    contact kernel; False only in a broken install, where the Python loop is the fallback."""
    from . import _orbit_kernel

    return _orbit_kernel.available()


def simulate(
    params: OrbitParams,
    tau_end: float,
    n_out: int | None = None,
    *,
    tol: float = 1e-11,
    r_limit: float = 50.0,
    warn: bool = True,
    compiled: bool | None = None,
) -> OrbitResult:
    """Orbit of the drill tip from rest at the hole centre over [0, tau_end] (eqs 4.40/4.41).

    Parameters
    ----------
    params : OrbitParams
    tau_end : non-dimensional end time (tau = omega_n t), > 0.
    n_out : number of evenly spaced output points over [0, tau_end]; by default
        enough to resolve the contact oscillation and the revolution (see ``default_n_out``).
    tol : local error tolerance (relative and absolute) of the contact Runge-Kutta steps;
        free flight is exact.
    r_limit : the orbit is declared unbounded (and integration stops) when r > r_limit.
    warn : issue :class:`UnboundedOrbitWarning` for an unbounded orbit.
    compiled : use the numba kernel (a dependency) for the contact phases (default: whenever numba
        imports). ``False`` runs the Python loop, the fallback and the reference the kernel is tested
        against; ``True`` without an importable numba raises ``ValueError``. Same algorithm, same
        results to rounding.
    """
    if not isinstance(params, OrbitParams):
        raise ValueError(f"params must be an OrbitParams, got {type(params).__name__}")
    tau_end = require_positive("tau_end", tau_end)
    tol = require_positive("tol", tol)
    if not 1e-14 <= tol <= 1e-3:
        raise ValueError(f"tol must satisfy 1e-14 <= tol <= 1e-3 (below 1e-14 the steps are rounding), got {tol!r}")
    r_limit = require_positive("r_limit", r_limit)
    if r_limit <= 1.0:
        raise ValueError(f"r_limit must be > 1 (clearances), got {r_limit!r}")
    if n_out is None:
        n_out = default_n_out(params, tau_end)
    n_out = require_int("n_out", n_out, minimum=2)

    if compiled is None:
        compiled = compiled_available()
    elif compiled and not compiled_available():
        raise ValueError("compiled must be False or None: numba (a dependency of drillcore) cannot be imported")
    res = OrbitIntegrator(params, tol, r_limit, compiled).advance(tau_end)
    res.tau_end = tau_end
    bounded, tau_stop = res.bounded, res.tau_stop
    tau = np.linspace(0.0, tau_end, n_out)
    tau = tau[tau <= tau_stop]
    zz, vv = _evaluate(res, tau)
    res.tau, res.x, res.y, res.vx, res.vy = tau, zz.real, zz.imag, vv.real, vv.imag
    if not bounded and warn:
        warnings.warn(
            f"unbounded orbit ({params.label()}): r exceeded {r_limit:g} clearances at "
            f"tau = {tau_stop:.2f}; {unbounded_cause(res)}, integration stopped",
            UnboundedOrbitWarning,
            stacklevel=2,
        )
    return res


WHIRL_CONTACT_PERIODS = 5.0  # a last contact phase this many contact periods long counts as a whirl


def unbounded_cause(result: OrbitResult) -> str | None:
    """Why an orbit is unbounded: ``"friction-driven whirl"`` when its last contact phase lasted at least
    ``WHIRL_CONTACT_PERIODS`` periods 2 pi / sqrt(a + b) of the contact oscillation (the drill stayed on the
    wall and spiralled out), else ``"unbounded"`` (e.g. a force so large it drives the drill straight through
    the wall's stiffness); None for a bounded orbit."""
    if result.bounded:
        return None
    p = result.params
    t_contact = 2.0 * math.pi / math.sqrt(p.a + p.b)
    entered = result.events[-1] if result.events.size else 0.0
    if result.tau_stop - entered >= WHIRL_CONTACT_PERIODS * t_contact:
        return "friction-driven whirl"
    return "unbounded"


MAX_DEFAULT_N_OUT = 10_000_000  # 5 arrays of float64: 400 MB


def default_n_out(params: OrbitParams, tau_end: float) -> int:
    """Output points resolving the contact oscillation (>= 16 per period) and 720 per revolution."""
    wc = math.sqrt(params.a + params.b)
    dt = min(2.0 * math.pi / wc / 16.0, params.tau_per_rev / 720.0)
    n = math.ceil(require_positive("tau_end", tau_end) / dt) + 1
    if n > MAX_DEFAULT_N_OUT:
        raise ValueError(
            f"tau_end = {tau_end:g} at {params.rpm:g} rpm needs {n:.3g} output points by default, "
            f"more than {MAX_DEFAULT_N_OUT:.0e}: pass n_out (e.g. n_out=2 and use result.evaluate) "
            "or a shorter tau_end"
        )
    return int(n)


def _pack_steps(steps):
    if not steps:
        return ()
    t0 = np.array([s[0] for s in steps])
    h = np.array([s[1] for s in steps])
    z0 = np.array([s[2] for s in steps])
    v0 = np.array([s[3] for s in steps])
    Fz = np.array([s[4] for s in steps])
    Fv = np.array([s[5] for s in steps])
    t1 = np.array([s[6] for s in steps])
    return (t0, h, z0, v0, Fz, Fv, t1)


def _pack_chunks(chunks):
    if not chunks:
        return ()
    return tuple(np.concatenate([c[i] for c in chunks]) for i in range(7))


def _stopped(res: OrbitResult) -> str:
    """' (the orbit ..., unbounded, stopped at tau = ...)' for an unbounded result, '' otherwise."""
    if res.bounded:
        return ""
    return (
        f" (the orbit {res.params.label()} is unbounded: it left the hole and stopped at "
        f"tau = {res.tau_stop:.6g}; check result.bounded and result.tau_stop)"
    )


def _check_window(res: OrbitResult, tau0, tau1) -> None:
    """ValueError naming tau0/tau1 unless 0 <= tau0 < tau1 <= tau_stop."""
    tau0, tau1 = require_finite("tau0", tau0), require_finite("tau1", tau1)
    if not (0.0 <= tau0 < tau1 <= res.tau_stop * (1 + 1e-12)):
        raise ValueError(
            f"tau0, tau1 must satisfy 0 <= tau0 < tau1 <= tau_stop = {res.tau_stop:.6g}, "
            f"got tau0 = {tau0:g}, tau1 = {tau1:g}{_stopped(res)}"
        )


def _evaluate(res: OrbitResult, tau: np.ndarray):
    tau = np.atleast_1d(np.asarray(tau, dtype=float))
    if tau.size and (tau.min() < 0 or tau.max() > res.tau_stop * (1 + 1e-12) + 1e-12):
        raise ValueError(
            f"tau must lie in [0, tau_stop = {res.tau_stop:.6g}], got tau from {tau.min():g} to "
            f"{tau.max():g}{_stopped(res)}"
        )
    m = _Model(res.params)
    f_t0 = np.array([s.t0 for s in res._free])
    nf = f_t0.size
    s_t0 = res._steps[0] if res._steps else np.empty(0)
    starts = np.concatenate([f_t0, s_t0])
    order = np.argsort(starts, kind="stable")
    piece = order[np.clip(np.searchsorted(starts[order], tau, side="right") - 1, 0, starts.size - 1)]
    z = np.empty(tau.shape, complex)
    v = np.empty(tau.shape, complex)
    fsel = piece < nf
    if fsel.any():
        k = piece[fsel]
        c1 = np.array([s.c1 for s in res._free])[k]
        c2 = np.array([s.c2 for s in res._free])[k]
        t = tau[fsel]
        p, dp = m.particular(t)
        e1, e2 = np.exp(m.s1 * (t - f_t0[k])), np.exp(m.s2 * (t - f_t0[k]))
        z[fsel] = p + c1 * e1 + c2 * e2
        v[fsel] = dp + m.s1 * c1 * e1 + m.s2 * c2 * e2
    if (~fsel).any():
        t0, h, z0, v0, Fz, Fv, t1 = res._steps
        k = piece[~fsel] - nf
        x = (tau[~fsel] - t0[k]) / h[k]
        z[~fsel] = z0[k] + _poly(Fz[k].T, x)
        v[~fsel] = v0[k] + _poly(Fv[k].T, x)
    return z, v


# --- the independent route: solve_ivp on eqs 4.40/4.41 as printed -------------------------------
def rhs_4_40(params: OrbitParams, region: str = "heaviside"):
    """f(tau, s) for s = (x, y, x', y') of eqs 4.40/4.41.

    ``region="heaviside"``: the switch H(r - 1) of eq 4.9 inside the right-hand side;
    ``"free"`` / ``"contact"``: one region's law everywhere (for integration between
    located switches, so no step sees the kink).
    """
    p = params
    a, b, xi, mu, f0, lam, rho, phi = p.a, p.b, p.xi, p.mu, p.f0, p.lam, p.rho, p.phi
    if region not in ("heaviside", "free", "contact"):
        raise ValueError(f"region must be 'heaviside', 'free' or 'contact', got {region!r}")

    def rhs(t, s):
        x, y, vx, vy = s
        r = math.hypot(x, y)
        if region == "contact" or (region == "heaviside" and r > 1.0):
            g = b * (1.0 - 1.0 / r)
        else:
            g = 0.0
        m = f0 * (1.0 - lam * math.sin(3.0 * rho * t))
        fx = m * math.cos(rho * t + phi)
        fy = m * math.sin(rho * t + phi)
        return [vx, vy, fx - 2 * xi * vx - a * x - g * x + g * mu * y, fy - 2 * xi * vy - a * y - g * y - g * mu * x]

    return rhs


class OrbitIntegrator:
    """The orbit integrator of :func:`simulate` (exact free flight, DOP853 steps in contact: the compiled
    kernel, or with ``compiled=False`` the Python loop; switches located) that can be continued: :meth:`advance` to a later tau returns the orbit so far.
    One advance from 0 is simulate's orbit exactly; continuing only restarts the contact step-size
    control. Used by :mod:`drillcore.regimes` to extend an orbit that has not settled instead of
    recomputing it."""

    def __init__(self, params: OrbitParams, tol: float, r_limit: float, compiled: bool = True):
        if compiled and not compiled_available():
            raise RuntimeError("numba (a dependency of drillcore) cannot be imported: reinstall drillcore")
        self.p, self.tol, self.r_limit, self.compiled = params, tol, r_limit, bool(compiled)
        self.m = _Model(params)
        self.t, self.z, self.v, self.in_contact, self.bounded = 0.0, 0j, 0j, False, True
        self.free, self.chunks, self.steps, self.events, self.counts = [], [], [], [], [0, 0]

    def advance(self, tau_end: float) -> OrbitResult:
        """Integrate on to ``tau_end`` (or until the orbit leaves the hole); the result has no output grid."""
        m, t, z, v = self.m, self.t, self.z, self.v
        while t < tau_end and self.bounded:
            if len(self.events) > 2_000_000:
                raise RuntimeError(f"more than 2e6 contact events before tau = {t:.6g} ({self.p.label()})")
            if self.in_contact:
                if self.compiled:
                    t, z, v, status = _contact_phase_compiled(
                        m, t, z, v, tau_end, self.tol, self.r_limit, self.chunks, self.counts
                    )
                else:
                    t, z, v, status, _ = _contact_phase(
                        m, t, z, v, tau_end, self.tol, self.r_limit, None, self.steps, self.counts
                    )
                if status == "unbounded":
                    self.bounded = False
                elif status == "exit":
                    z = z / abs(z)
                    self.events.append(t)
                    self.in_contact = False
                continue
            c1, c2 = m.free_coeffs(t, z, v)
            te = m.find_contact(t, tau_end, c1, c2)
            t_next = tau_end if te is None else te
            self.free.append(_Free(t, t_next, c1, c2))
            z, v = m.free_scalar(t_next, t, c1, c2)
            t = t_next
            if te is not None:
                z = z / abs(z)  # exactly on the wall
                self.events.append(te)
                self.in_contact = True
        self.t, self.z, self.v = t, z, v
        return self.result()

    def result(self) -> OrbitResult:
        e = np.empty(0)
        return OrbitResult(
            params=self.p,
            tau=e,
            x=e,
            y=e,
            vx=e,
            vy=e,
            bounded=self.bounded,
            tau_end=self.t,
            tau_stop=self.t,
            events=np.array(self.events),
            n_steps=self.counts[0],
            n_rejected=self.counts[1],
            tol=self.tol,
            _free=list(self.free),
            _steps=_pack_chunks(self.chunks) if self.compiled else _pack_steps(self.steps),
        )


def simulate_reference(
    params: OrbitParams,
    tau_end: float,
    tau_out=None,
    *,
    method: str = "DOP853",
    rtol: float = 1e-10,
    atol: float | None = None,
    events: bool = True,
    r_limit: float = 50.0,
):
    """Reference orbit by ``scipy.integrate.solve_ivp`` on eqs 4.40/4.41 (independent of :func:`simulate`).

    With ``events=True`` the switch r = 1 is located by solve_ivp's event finder and the
    integration restarted there with the other region's law, so no step straddles it;
    with ``events=False`` the Heaviside right-hand side is integrated straight through
    (what a plain ``solve_ivp`` call on eqs 4.40/4.41 does). Returns a dict with ``tau``,
    ``x``, ``y`` (at ``tau_out`` when given), ``nfev``, ``n_steps``, ``bounded``.
    """
    rhs_h = rhs_4_40(params)
    rhs_free, rhs_contact = rhs_4_40(params, "free"), rhs_4_40(params, "contact")
    atol = rtol if atol is None else atol
    tau_out = None if tau_out is None else np.asarray(tau_out, dtype=float)

    def big(t, s):
        return math.hypot(s[0], s[1]) - r_limit

    big.terminal = True

    t, s = 0.0, np.zeros(4)
    ts, ys, nfev, nsteps, bounded = [], [], 0, 0, True
    inside = False  # the drill starts at rest at the centre

    while t < tau_end:

        def ev(t, s):
            return math.hypot(s[0], s[1]) - 1.0

        ev.terminal = True
        ev.direction = -1.0 if inside else 1.0  # the next switch: leaving or reaching the wall
        rhs = (rhs_contact if inside else rhs_free) if events else rhs_h
        sol = solve_ivp(
            rhs,
            (t, tau_end),
            s,
            method=method,
            rtol=rtol,
            atol=atol,
            events=[ev, big] if events else [big],
            dense_output=tau_out is not None,
        )
        nfev += sol.nfev
        nsteps += sol.t.size - 1
        if tau_out is not None:
            sel = (tau_out >= t) & (tau_out <= sol.t[-1])
            if sel.any():
                ts.append(tau_out[sel])
                ys.append(sol.sol(tau_out[sel]))
                tau_out = tau_out[~sel]
        else:
            ts.append(sol.t)
            ys.append(sol.y)
        if sol.status == 1:
            if sol.t_events[-1].size:
                bounded = False
                break
            t = float(sol.t_events[0][0])
            s = sol.y_events[0][0].copy()
            inside = not inside
        else:
            t = sol.t[-1]
    tt = np.concatenate(ts) if ts else np.empty(0)
    yy = np.concatenate(ys, axis=1) if ys else np.empty((4, 0))
    return {
        "tau": tt,
        "x": yy[0],
        "y": yy[1],
        "vx": yy[2],
        "vy": yy[3],
        "nfev": nfev,
        "n_steps": nsteps,
        "bounded": bounded,
    }


# --- steady state of the no-contact oscillator (analytic check) --------------------------------
def free_steady_state(params: OrbitParams, tau):
    """Steady orbit of the linear rotating-force oscillator (no wall): sum of F_k e^{i w_k tau} / (a - w_k^2 + 2 i xi w_k)."""
    return _Model(params).particular(np.asarray(tau, dtype=float))[0]


# --- the lip locus and the hole it cuts -----------------------------------------------------------
@dataclass
class LipLocus:
    """Outer corners of the two cutting lips (section 4.6, "locus of outermost point of cutting lip").

    ``x``, ``y`` [m], shape (2, n): lip k at the drill centre delta * z(tau) plus the lip radius R
    turned to rho tau + phi + lip_angle + k pi. ``deviation`` [m] = |lip position| - R, the radial
    departure from the nominal circle (computed without cancellation); ``angle`` its polar angle.
    """

    tau: np.ndarray
    x: np.ndarray
    y: np.ndarray
    deviation: np.ndarray
    angle: np.ndarray
    radius: float
    lip_angle: float


def lip_radius(radius: float | None = None, drill: Drill | None = None) -> float:
    """The lip radius R [m]: ``radius`` when given, else D/2 of ``drill``; one of them is required (there is
    no default drill here: a 10 mm drill must not be cut with the 13 mm drill's 6.5 mm lips)."""
    if radius is not None:
        if drill is not None and not math.isclose(radius, drill.diameter / 2.0, rel_tol=1e-12):
            raise ValueError(
                f"radius = {radius!r} m contradicts drill.diameter / 2 = {drill.diameter / 2.0!r} m: give one of them"
            )
        return require_positive("radius", radius)
    if drill is not None:
        return require_positive("drill.diameter", drill.diameter) / 2.0
    raise ValueError(
        "give the lip radius: radius=D/2 [m] or drill=<the Drill> (e.g. radius=6.5e-3 for the thesis's 13 mm drill)"
    )


def lip_locus(
    result: OrbitResult,
    tau=None,
    *,
    radius: float | None = None,
    drill: Drill | None = None,
    lip_angle: float = LIP_ANGLE,
) -> LipLocus:
    """Lip-corner positions over ``tau`` (default: the result's output points).

    radius : lip radius R = D/2 [m]; or ``drill``, whose D/2 it is (one of the two is required).
    lip_angle : angle of the lips from the imbalance direction R [rad] (default pi/2, section 4.2).
    """
    radius = lip_radius(radius, drill)
    lip_angle = require_finite("lip_angle", lip_angle)
    p = result.params
    if tau is None:
        tau = result.tau
        z = result.x + 1j * result.y
    else:
        tau = np.asarray(tau, dtype=float)
        z, _ = result.evaluate(tau)
    c = p.delta * z
    ang0 = p.rho * tau + p.phi + lip_angle
    xs, ys, dev, angs = [], [], [], []
    for k in (0, 1):
        u = np.exp(1j * (ang0 + k * math.pi))
        q = c + radius * u
        s = (c * np.conj(u)).real
        d = (2.0 * radius * s + np.abs(c) ** 2) / (np.abs(q) + radius)
        xs.append(q.real)
        ys.append(q.imag)
        dev.append(d)
        angs.append(np.angle(q))
    return LipLocus(tau, np.array(xs), np.array(ys), np.array(dev), np.array(angs), radius, lip_angle)


@dataclass
class HoleProfile:
    """Radius of the hole cut over [tau0, tau1] (one revolution): at each polar angle the largest
    radius either lip reached. ``deviation`` [m] from the nominal radius R on the ``theta`` grid."""

    theta: np.ndarray
    deviation: np.ndarray
    tau0: float
    tau1: float
    radius: float


def hole_profile(
    result: OrbitResult,
    tau0: float,
    tau1: float | None = None,
    *,
    n_theta: int = 720,
    samples_per_bin: int = 6,
    radius: float | None = None,
    drill: Drill | None = None,
    lip_angle: float = LIP_ANGLE,
) -> HoleProfile:
    """Hole profile cut by both lips between ``tau0`` and ``tau1`` (default: one revolution later).

    radius : lip radius R = D/2 [m]; or ``drill``, whose D/2 it is (one of the two is required).
    """
    p = result.params
    radius = lip_radius(radius, drill)
    tau1 = tau0 + p.tau_per_rev if tau1 is None else tau1
    n_theta = require_int("n_theta", n_theta, minimum=8)
    spb = require_int("samples_per_bin", samples_per_bin, minimum=1)
    _check_window(result, tau0, tau1)
    n = int(math.ceil(n_theta * spb * (tau1 - tau0) / p.tau_per_rev)) + 1
    loc = lip_locus(result, np.linspace(tau0, tau1, n), radius=radius, lip_angle=lip_angle)
    bins = (np.floor((loc.angle.ravel() % (2 * math.pi)) / (2 * math.pi) * n_theta).astype(int)) % n_theta
    dev = np.full(n_theta, -np.inf)
    np.maximum.at(dev, bins, loc.deviation.ravel())
    theta = (np.arange(n_theta) + 0.5) * 2 * math.pi / n_theta
    empty = ~np.isfinite(dev)
    if empty.any():
        if empty.mean() > 0.05:
            raise ValueError(
                f"{int(empty.sum())} of {n_theta} angle bins not reached by a lip between "
                f"tau = {tau0} and {tau1}: give at least one revolution"
            )
        dev[empty] = np.interp(theta[empty], theta[~empty], dev[~empty], period=2 * math.pi)
    return HoleProfile(theta, dev, float(tau0), float(tau1), radius)


def revolutions(result: OrbitResult, skip: int = 0):
    """(tau0, tau1) of each complete revolution within [0, tau_stop], from revolution ``skip``."""
    T = result.params.tau_per_rev
    n = int(math.floor(result.tau_stop / T * (1 + 1e-12)))
    return [(k * T, (k + 1) * T) for k in range(skip, n)]


def minimum_zone(theta, deviation):
    """Minimum-zone out-of-roundness (two concentric circles, centre free) of a near-circular
    profile: linear programme on the limacon r ~ r0 + cx cos t + cy sin t. Returns (width, cx, cy)."""
    c, s = np.cos(theta), np.sin(theta)
    n = theta.size
    # variables cx, cy, lo, w; minimise w subject to lo <= d - cx cos - cy sin <= lo + w
    mean = float(np.mean(deviation))
    scale = float(np.max(np.abs(deviation - mean)))
    if scale == 0.0:
        return 0.0, 0.0, 0.0
    d = (deviation - mean) / scale  # O(1) data for the solver
    A_ub = np.vstack(
        [np.column_stack([c, s, np.ones(n), np.zeros(n)]), np.column_stack([-c, -s, -np.ones(n), -np.ones(n)])]
    )
    b_ub = np.concatenate([d, -d])
    res = linprog([0, 0, 0, 1], A_ub=A_ub, b_ub=b_ub, bounds=[(None, None)] * 3 + [(0, None)], method="highs")
    if not res.success:
        raise RuntimeError(f"minimum-zone fit failed: {res.message}")
    cx, cy, _, w = res.x
    return w * scale, cx * scale, cy * scale


def hole_metrics(profile: HoleProfile, minimum_zone_fit: bool = True) -> dict:
    """Numbers describing one hole profile (all lengths in m).

    ``lobes``: dominant harmonic n >= 2 of r(theta) (FFT); ``harmonics``: amplitudes of n = 0..12;
    ``ron_lsc``: peak-to-valley about the least-squares circle; ``ron_mz``: minimum-zone width;
    ``centre``: least-squares centre (x, y), ``offset`` its distance from the spindle axis;
    ``polygonality``: share of the n >= 2 harmonic power in n >= 6 (sharp corners).
    """
    th, d = profile.theta, profile.deviation
    n = th.size
    C = np.fft.rfft(d) / n
    amp = np.abs(C) * 2.0
    amp[0] = abs(C[0].real)
    lobes = int(np.argmax(amp[2 : n // 4]) + 2)
    G = np.column_stack([np.ones(n), np.cos(th), np.sin(th)])
    coef, *_ = np.linalg.lstsq(G, d, rcond=None)
    resid = d - G @ coef
    p2 = np.sum(amp[2:] ** 2)
    out = {
        "mean_deviation": float(coef[0]),
        "lobes": lobes,
        "lobe_amplitude": float(amp[lobes]),
        "harmonics": [float(a) for a in amp[:13]],
        "ron_lsc": float(resid.max() - resid.min()),
        "centre": [float(coef[1]), float(coef[2])],
        "offset": float(math.hypot(coef[1], coef[2])),
        "polygonality": float(np.sum(amp[6:] ** 2) / p2) if p2 > 0 else 0.0,
    }
    if minimum_zone_fit:
        w, cx, cy = minimum_zone(th, d)
        out["ron_mz"] = float(w)
        out["centre_mz"] = [float(cx), float(cy)]
    return out


def hole_history(
    result: OrbitResult,
    *,
    n_theta: int = 720,
    radius: float | None = None,
    drill: Drill | None = None,
    lip_angle: float = LIP_ANGLE,
    max_revolutions: int | None = None,
) -> dict:
    """Per-revolution hole metrics over the whole orbit (minimum zone only for the last revolution).

    Returns arrays ``lobes``, ``ron_lsc``, ``lobe_amplitude``, ``a3``, ``offset``, ``centre`` (m) and
    ``polygonality`` over revolutions, and ``last`` (the full :func:`hole_metrics` of the last one).
    ``radius`` (the lip radius D/2 [m]) or ``drill`` is required, as for :func:`hole_profile`.
    """
    radius = lip_radius(radius, drill)
    revs = revolutions(result)
    if not revs:
        raise ValueError(
            f"the orbit ({result.params.label()}) spans less than one revolution "
            f"(tau_stop = {result.tau_stop:.4g} < {result.params.tau_per_rev:.4g})"
        )
    if max_revolutions is not None and len(revs) > max_revolutions:
        idx = np.unique(np.linspace(0, len(revs) - 1, max_revolutions).round().astype(int))
        revs = [revs[i] for i in idx]
    rows = []
    for i, (a, b) in enumerate(revs):
        prof = hole_profile(result, a, b, n_theta=n_theta, radius=radius, lip_angle=lip_angle)
        rows.append(hole_metrics(prof, minimum_zone_fit=(i == len(revs) - 1)))
    hist = {
        "tau0": np.array([a for a, _ in revs]),
        "lobes": np.array([r["lobes"] for r in rows]),
        "ron_lsc": np.array([r["ron_lsc"] for r in rows]),
        "lobe_amplitude": np.array([r["lobe_amplitude"] for r in rows]),
        "a3": np.array([r["harmonics"][3] for r in rows]),
        "offset": np.array([r["offset"] for r in rows]),
        "centre": np.array([r["centre"] for r in rows]),
        "polygonality": np.array([r["polygonality"] for r in rows]),
        "last": rows[-1],
    }
    return hist


def orbit_shape(result: OrbitResult, tau0: float, tau1: float, n_bins: int = 90) -> dict:
    """Shape of the centre orbit over a window: outer envelope of |z - centroid| against angle.

    Returns the centroid (x, y) [clearances], mean radius, the envelope harmonics 1..4 relative to
    the mean radius, and ``shape``: 'circular' (no harmonic above 0.1), else 'elliptical' (2 largest)
    or 'three-lobed' (3 largest) or 'n-lobed'. The window must lie within the orbit (an unbounded
    orbit ends at ``result.tau_stop``).
    """
    _check_window(result, tau0, tau1)
    t = np.linspace(tau0, tau1, 4000)
    z, _ = result.evaluate(t)
    c = z.mean()
    w = z - c
    bins = (np.floor((np.angle(w) % (2 * math.pi)) / (2 * math.pi) * n_bins).astype(int)) % n_bins
    env = np.full(n_bins, np.nan)
    np.fmax.at(env, bins, np.abs(w))
    th = (np.arange(n_bins) + 0.5) * 2 * math.pi / n_bins
    ok = np.isfinite(env)
    env = np.interp(th, th[ok], env[ok], period=2 * math.pi)
    C = np.fft.rfft(env) / n_bins
    r0 = abs(C[0].real)
    rel = [float(2 * abs(C[k]) / r0) for k in range(1, 5)]
    k = int(np.argmax(rel[1:]) + 2)
    if max(rel[1:]) < 0.1:
        shape = "circular"
    else:
        shape = {2: "elliptical", 3: "three-lobed"}.get(k, f"{k}-lobed")
    return {"centroid": [float(c.real), float(c.imag)], "mean_radius": float(r0), "harmonics": rel, "shape": shape}
