"""Parameters of the chapter-4 orbit model.

:class:`OrbitParams` (Table 4.1, SI) with its non-dimensional groups (eqs 4.20, 4.26-4.28, 4.37/4.38), made from a
drill's section-4.5 parameters by :meth:`OrbitParams.from_lumped` (:mod:`drillcore.lumped`: K_t, K_d, K_w, alpha,
k, omega_n; :func:`derived_parameters` is that chain for the single-plane model); :class:`OrbitState`, a state to
start an orbit from; :func:`model_frequencies`, the natural frequencies the non-dimensional model of eq 4.36
actually has.
"""

from __future__ import annotations

import cmath
import dataclasses
import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..lumped import LumpedParameters, lumped_parameters
from ..params import (
    MM,
    Drill,
    require_complex,
    require_finite,
    require_nonnegative,
    require_positive,
    rpm_to_rad_s,
)
from ..torsion import slope_to_stiffness

__all__ = [
    "LIP_ANGLE",
    "THESIS_LIP_RADIUS",
    "UnboundedOrbitWarning",
    "OrbitParams",
    "OrbitState",
    "self_a",
    "derived_parameters",
    "FORCING_COMPONENTS",
    "ModelFrequencies",
    "model_frequencies",
]

#: Lip radius R = D/2 [m] of the thesis's 13 mm drill (the default :class:`~drillcore.params.Drill`), whose
#: Table 4.1 parameters :class:`OrbitParams` defaults to.
THESIS_LIP_RADIUS = Drill().diameter / 2.0
#: Lip orientation relative to the imbalance direction R [rad] used by :func:`lip_locus`
#: by default. Section 4.2: "Direction 'R' is always perpendicular to cutting lips";
#: 0 would put the lips along the force (see the notebook and discrepancies/ch04.md).
LIP_ANGLE = 0.5 * math.pi


class UnboundedOrbitWarning(RuntimeWarning):
    """The orbit grew past ``r_limit`` clearances (a result, not a crash); the message names the cause
    (:func:`unbounded_cause`: friction-driven whirl, or unbounded)."""


#: the old keyword names of :meth:`OrbitParams.from_thesis_units` and their new ones (one release)
RENAMED_UNITS = {"force_N": "imbalance_N", "k_N_mm": "k_N_per_mm", "omega_n": "omega_n_rad_per_s"}


# --- parameters -------------------------------------------------------------------------------
@dataclass(frozen=True)
class OrbitParams:
    """Parameters of the lumped orbit model, SI (Table 4.1 defaults; the force 1 N, lambda 1 and 100 rpm of the
    chapter-4 notebook's base case, the speed sweep of section 4.6.6).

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
    force : imbalance force amplitude F_imbx = F_imby [N], >= 0 (Table 4.1's range 0.2-3 N; default 1 N).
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
    force: float = 1.0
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
                f"xi must be below sqrt(K_d/k) = {math.sqrt(self_a(vals['alpha'])):z.4f} "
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

    def to_record(self) -> dict:
        """The fields (SI: k [N/m], delta [m], omega_n [rad/s], force [N], rpm, phi [rad]) as plain data."""
        return dataclasses.asdict(self)

    @classmethod
    def from_lumped(cls, lumped: LumpedParameters, **fields) -> "OrbitParams":
        """The orbit of a drill's lumped model (section 4.5: alpha, k, omega_n of ``lumped``, a
        :class:`drillcore.lumped.LumpedParameters`), Table 4.1's xi, delta, mu and the chapter-4 case for the
        rest; ``fields`` set any other field (rpm, force, lam, ...)."""
        if not isinstance(lumped, LumpedParameters):
            raise ValueError(f"lumped must be a drillcore.lumped.LumpedParameters, got {type(lumped).__name__}")
        return cls(**{**lumped.orbit_fields(), **fields})

    @classmethod
    def from_thesis_units(
        cls,
        rpm=100.0,
        imbalance_N=1.0,
        lam=1.0,
        delta_mm=0.04,
        mu=0.25,
        xi=0.07,
        alpha=200.0,
        k_N_per_mm=129.9,
        omega_n_rad_per_s=2000.0,
        phi=0.0,
        **renamed,
    ) -> "OrbitParams":
        """Build from the units of Table 4.1 (the force in N, k in N/mm, delta in mm, omega_n in rad/s). The old
        keyword names ``force_N``, ``k_N_mm`` and ``omega_n`` still work, with a DeprecationWarning."""
        given = {"imbalance_N": imbalance_N, "k_N_per_mm": k_N_per_mm, "omega_n_rad_per_s": omega_n_rad_per_s}
        for old, value in renamed.items():
            if old not in RENAMED_UNITS:
                raise TypeError(f"from_thesis_units() got an unexpected keyword argument {old!r}")
            warnings.warn(
                f"OrbitParams.from_thesis_units: {old} is now called {RENAMED_UNITS[old]}", DeprecationWarning, 2
            )
            given[RENAMED_UNITS[old]] = value
        return cls(
            xi=xi,
            alpha=alpha,
            k=require_positive("k_N_per_mm", given["k_N_per_mm"]) / MM,
            delta=require_positive("delta_mm", delta_mm) * MM,
            lam=lam,
            mu=mu,
            omega_n=given["omega_n_rad_per_s"],
            rpm=rpm,
            force=given["imbalance_N"],
            phi=phi,
        )

    def label(self) -> str:
        """Short description of the case (used in warnings and notes)."""
        return f"N = {self.rpm:zg} rpm, F = {self.force:zg} N, lambda = {self.lam:zg}"


@dataclass(frozen=True)
class OrbitState:
    """A state of the drill tip to start an orbit from (non-dimensional, eqs 4.25-4.28): the time ``tau`` >= 0,
    the position ``z`` = x + i y [clearances] and velocity ``v`` = dz/dtau, and whether the drill is on the wall.

    The default is the start of every case of section 4.6: at rest at the hole centre at tau = 0.
    ``in_contact`` None infers it: r = |z| > 1 is in contact, r < 1 free, on the wall r = 1 in contact when
    moving outward (Re(conj(z) v) > 0). Given, it must agree with r to 1e-9 clearance (True needs
    r >= 1 - 1e-9, False r <= 1 + 1e-9: a state the integrator stopped in may lie a rounding error, or a
    graze below 1e-13, on the other side of the wall).
    """

    tau: float = 0.0
    z: complex = 0j
    v: complex = 0j
    in_contact: bool | None = None

    def __post_init__(self):
        tau = require_finite("tau", self.tau)
        if tau < 0.0:
            raise ValueError(f"tau must be >= 0, got {self.tau!r}")
        z, v = require_complex("z", self.z), require_complex("v", self.v)
        r = abs(z)
        if self.in_contact is None:
            inside = r > 1.0 or (r == 1.0 and (z.conjugate() * v).real > 0.0)
        elif isinstance(self.in_contact, (bool, np.bool_)):
            inside = bool(self.in_contact)
            if (inside and r < 1.0 - 1e-9) or (not inside and r > 1.0 + 1e-9):
                raise ValueError(
                    f"in_contact = {inside} contradicts |z| = {r:z.17g} (in contact needs |z| >= 1, free |z| <= 1)"
                )
        else:
            raise ValueError(f"in_contact must be True, False or None (inferred from |z|), got {self.in_contact!r}")
        for name, value in (("tau", tau), ("z", z), ("v", v), ("in_contact", inside)):
            object.__setattr__(self, name, value)

    def to_record(self) -> dict:
        """Plain data: tau, z and v as [real, imag], in_contact."""
        return {
            "tau": self.tau,
            "z": [self.z.real, self.z.imag],
            "v": [self.v.real, self.v.imag],
            "in_contact": self.in_contact,
        }


def self_a(alpha: float) -> float:
    return (1.0 + math.sqrt(alpha)) ** 2 / (4.0 * alpha)


# --- the section-4.5 chain (drillcore.lumped) ----------------------------------------------------------
def derived_parameters(
    drill: Drill | None = None,
    kt_slope_Nm_per_deg: float | None = None,
    density: float | None = None,
    phase: float = 0.0,
    *,
    kt: float | None = None,
) -> LumpedParameters:
    """K_t (eq 4.42), K_d (eq 4.43), K_w (eq 4.6), alpha (eq 4.26), k (eq 4.27) and omega_n (ch. 3) of ``drill``
    (default the thesis drill) in the single-plane model: :func:`drillcore.lumped.lumped_parameters`.

    K_t comes from ``kt`` [N m/rad] when given, else from the torsion-test slope ``kt_slope_Nm_per_deg``
    [N m/degree] (eq 4.42: slope x 180/pi) when given, else from the drill's diameter by
    :func:`drillcore.torsion.drill_torsional_stiffness` (measured at a tested diameter - the 13 mm drill's
    is eq 4.42's 5.6992 N m/deg - the chapter-5 fit K_t = c D^n at any other). Give at most one of the two.
    ``density`` [kg/m^3] replaces the drill material's for the mass per length of omega_n (section 4.5.4).
    """
    drill = Drill() if drill is None else drill
    if kt is not None and kt_slope_Nm_per_deg is not None:
        raise ValueError(
            "give kt [N m/rad] or kt_slope_Nm_per_deg [N m/degree], not both "
            f"(got kt = {kt!r}, kt_slope_Nm_per_deg = {kt_slope_Nm_per_deg!r})"
        )
    if kt_slope_Nm_per_deg is not None:
        kt = float(slope_to_stiffness(require_positive("kt_slope_Nm_per_deg", kt_slope_Nm_per_deg)))
    if density is not None:
        drill = drill.replace(density=density)
    return lumped_parameters(drill, kt, "single-plane", phase)


#: the forcing components of (1 - lambda sin 3 theta) e^{i theta}: rho, 4 rho and -2 rho (eqs 4.18/4.19)
FORCING_COMPONENTS = ("rho", "4rho", "2rho")


@dataclass(frozen=True)
class ModelFrequencies:
    """Natural frequencies the non-dimensional model actually has (eq 4.36 divides by k, not M omega_n^2).

    ``free_tau`` = sqrt(a) = sqrt(K_d/k) and ``contact_tau`` = sqrt(a + b) in tau units, and in rad/s
    (and Hz); ``resonance_rpm`` the spindle speeds at which the forcing components (rho, 4 rho, -2 rho)
    meet the free-drill frequency, ``intended_resonance_rpm`` where they would if M omega_n^2 = K_d;
    ``whirl_growth_tau`` = mu b / (2 sqrt(a + b)) - xi, the deep-contact backward-whirl growth rate.
    """

    free_tau: float
    free_rad_s: float
    free_Hz: float
    contact_tau: float
    contact_rad_s: float
    resonance_rpm: tuple[float, float, float]  #: (rho, 4 rho, 2 rho)
    intended_resonance_rpm: tuple[float, float, float]
    whirl_growth_tau: float

    def to_record(self) -> dict:
        """Plain data for ``Record.set`` (the keys of the results record)."""
        return {
            "free_tau": self.free_tau,
            "free_rad_s": self.free_rad_s,
            "free_Hz": self.free_Hz,
            "contact_tau": self.contact_tau,
            "contact_rad_s": self.contact_rad_s,
            "resonance_rpm": dict(zip(FORCING_COMPONENTS, self.resonance_rpm)),
            "intended_resonance_rpm": dict(zip(FORCING_COMPONENTS, self.intended_resonance_rpm)),
            "whirl_growth_tau": self.whirl_growth_tau,
        }

    def table(self) -> str:
        """The resonance table: each forcing component, as simulated and if M omega_n^2 = K_d [rpm]."""
        lines = [f"{'component':>10s} {'resonance as simulated [rpm]':>30s} {'if M omega_n^2 = K_d [rpm]':>28s}"]
        for c, n, m in zip(FORCING_COMPONENTS, self.resonance_rpm, self.intended_resonance_rpm):
            lines.append(f"{c:>10s} {n:z30.0f} {m:z28.0f}")
        return "\n".join(lines)


def model_frequencies(params: OrbitParams) -> ModelFrequencies:
    """The free and in-contact undamped frequencies of eqs 4.40/4.41 (eqs 4.36-4.38) and the resonant speeds."""
    wf, wc = math.sqrt(params.a), math.sqrt(params.a + params.b)
    per_rpm = params.omega_n * 60.0 / (2.0 * math.pi)
    return ModelFrequencies(
        free_tau=wf,
        free_rad_s=wf * params.omega_n,
        free_Hz=wf * params.omega_n / (2 * math.pi),
        contact_tau=wc,
        contact_rad_s=wc * params.omega_n,
        resonance_rpm=(wf * per_rpm, wf * per_rpm / 4.0, wf * per_rpm / 2.0),
        intended_resonance_rpm=(per_rpm, per_rpm / 4.0, per_rpm / 2.0),
        whirl_growth_tau=params.mu * params.b / (2.0 * wc) - params.xi,
    )
