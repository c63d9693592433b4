"""The parameters of the regenerative drill: the thesis's lumped drill (:class:`~drillcore.orbit.OrbitParams`) plus
the lips' regenerative cutting force and the flank's rubbing, and where each coefficient comes from.

**The lips' cutting stiffness** (:func:`lip_cutting_stiffness`). Each lip cuts a chip of thickness h = (f/2) sin
kappa (f the feed per revolution, kappa = half the point angle) and width b = (D/2)/sin kappa (the lip from the
axis to the corner; the web is neglected, as in the Sandvik Coromant torque formula that
:func:`drillcore.torsion.drilling_torque` uses). The specific cutting force is Kienzle's k_c = k_c1 (h/1 mm)^-m_c
with the project's chapter-6 values (k_c1 = 1350 N/mm^2, m_c = 0.21: ISCAR's table for non-alloy steel), so the
tangential force of a lip is F_t = k_c b h and its increment per unit chip thickness is dF_t/dh = (1 - m_c) k_c b.
A lateral shift u of the lip along itself moves the conical cutting edge into the surface by u cos kappa (the
edge's normal in the meridian plane makes the angle kappa with the radius), so the cutting stiffness of one lip,
tangential force per unit radial engagement, is

    k_c = (1 - m_c) k_c1 (h / 1 mm)^-m_c (D/2) cot kappa                       [N/m]

(6.98e6 N/m = 6977 N/mm for the thesis's 13 mm drill at f = 0.2 mm/rev, the chapter-6 feed).

**The cross-coupling** K_t/K_r (:func:`cross_coupling_ratio`). The force normal to the edge, F_n = k_n b h, has the
radial component F_n cos kappa, so K_r = dF_n/dh b cos^2 kappa and K_t/K_r = 1 / (r_n cos kappa) with
r_n = k_n/k_t the ratio of the edge-normal to the tangential specific force. The thesis and the abstracts of the
papers we could read give no r_n; ``NORMAL_FORCE_RATIO`` = 0.5 is our assumption (K_t/K_r = 3.88 at 118 degrees).

**The flank's rubbing** (``process_damping``, ``flank_friction``). When a lip moves into the surface it is cutting,
its flank rubs that surface (Fujii, Marui and Ema 1986, Part 2: "the frictional force occurring due to the
interference between the flank surface of the major cutting edge and the workpiece surface"; Bayly, Lamar and
Calvert 2002: "cutting and 'rubbing' forces"). We write it as process damping (the indentation model of the
machining literature): a radial force C_pd s on each lip against the slope s = (the drill centre's velocity
along the lip) / (the corner's cutting speed Omega R), and a tangential friction force mu_f C_pd s. Neither
paper's coefficient is available to us: both default to 0 (the pure regenerative model) and are parameters.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ..orbit import LIP_ANGLE, THESIS_LIP_RADIUS, OrbitParams
from ..params import MM, require_finite, require_nonnegative, require_positive

__all__ = [
    "KC1",
    "MC",
    "FEED",
    "POINT_ANGLE",
    "NORMAL_FORCE_RATIO",
    "lip_cutting_stiffness",
    "cross_coupling_ratio",
    "LIP_CUTTING_STIFFNESS",
    "CROSS_COUPLING",
    "RegenParams",
]

#: Kienzle's specific cutting force at h = 1 mm [Pa] and its exponent: the chapter-6 notebook's values (ISCAR,
#: material group 1, non-alloy steel; :func:`drillcore.torsion.drilling_torque`)
KC1 = 1350e6
MC = 0.21
#: feed per revolution [m] (the chapter-6 notebook's 0.2 mm/rev)
FEED = 0.2 * MM
#: point angle 2 kappa [rad] (118 degrees, DIN 338 type N; the chapter-10 straight-lip flute)
POINT_ANGLE = math.radians(118.0)
#: edge-normal over tangential specific force, k_n / k_t: our assumption (the thesis and the papers' abstracts
#: give none)
NORMAL_FORCE_RATIO = 0.5


def lip_cutting_stiffness(
    diameter: float, feed: float = FEED, kc1: float = KC1, mc: float = MC, point_angle: float = POINT_ANGLE
) -> float:
    """The cutting stiffness k_c [N/m] of one lip: the tangential force per unit radial engagement,
    (1 - m_c) k_c1 (h/1 mm)^-m_c (D/2) cot kappa with h = (f/2) sin kappa (module docstring).

    diameter D [m], feed f [m/rev], kc1 [Pa] at h = 1 mm, mc in [0, 1), point_angle 2 kappa in (0, pi) [rad]."""
    D = require_positive("diameter", diameter)
    f = require_positive("feed", feed)
    kc1 = require_positive("kc1", kc1)
    mc = require_nonnegative("mc", mc)
    if mc >= 1.0:
        raise ValueError(f"mc must be below 1 (the force must grow with the chip thickness), got {mc!r}")
    kappa = 0.5 * _point_angle(point_angle)
    h = 0.5 * f * math.sin(kappa)
    return (1.0 - mc) * kc1 * (h / MM) ** (-mc) * 0.5 * D / math.tan(kappa)


def cross_coupling_ratio(point_angle: float = POINT_ANGLE, normal_force_ratio: float = NORMAL_FORCE_RATIO) -> float:
    """K_t / K_r = 1 / (r_n cos kappa): the tangential over the radial cutting stiffness of a lip, r_n = k_n / k_t
    the edge-normal over the tangential specific force (module docstring)."""
    kappa = 0.5 * _point_angle(point_angle)
    return 1.0 / (require_positive("normal_force_ratio", normal_force_ratio) * math.cos(kappa))


def _point_angle(value) -> float:
    a = require_positive("point_angle", value)
    if a >= math.pi:
        raise ValueError(f"point_angle must be below pi rad (180 degrees), got {value!r}")
    return a


#: k_c of the thesis's 13 mm drill at the defaults above [N/m]
LIP_CUTTING_STIFFNESS = lip_cutting_stiffness(THESIS_LIP_RADIUS * 2.0)
#: K_t / K_r at 118 degrees and NORMAL_FORCE_RATIO
CROSS_COUPLING = cross_coupling_ratio()


@dataclass(frozen=True)
class RegenParams:
    """The regenerative drill, SI: the thesis's lumped drill and the lips' regenerative force.

    Parameters
    ----------
    orbit : OrbitParams
        The thesis's drill in its hole (Table 4.1: xi, alpha, k, delta, mu, omega_n; rpm, the imbalance force and
        its modulation lambda of eqs 4.18/4.19, phi), unchanged.
    cutting_stiffness : float
        k_c [N/m] >= 0: the tangential cutting force of one lip per unit radial engagement
        (:func:`lip_cutting_stiffness`; default the 13 mm drill's at 0.2 mm/rev in steel, 6977 N/mm).
    cross_coupling : float
        K_t / K_r > 0, or inf for a purely tangential force: the tangential over the radial cutting stiffness
        (:func:`cross_coupling_ratio`, default 3.88).
    process_damping : float
        C_pd [N] >= 0: the flank's radial rubbing force per unit slope of the lip's path (default 0).
    flank_friction : float
        mu_f >= 0: the flank's tangential over its radial rubbing force (default 0).
    lip_radius : float
        R = D/2 [m] of the lips (cutting speed Omega R of the rubbing term; the hole's lips).
    lip_angle : float
        The lips' angle from the imbalance direction [rad] (section 4.2: perpendicular, pi/2; the hole's lips,
        :func:`drillcore.orbit.lip_locus`).
    """

    orbit: OrbitParams = field(default_factory=OrbitParams)
    cutting_stiffness: float = LIP_CUTTING_STIFFNESS
    cross_coupling: float = CROSS_COUPLING
    process_damping: float = 0.0
    flank_friction: float = 0.0
    lip_radius: float = THESIS_LIP_RADIUS
    lip_angle: float = LIP_ANGLE

    def __post_init__(self):
        if not isinstance(self.orbit, OrbitParams):
            raise ValueError(f"orbit must be an OrbitParams, got {type(self.orbit).__name__}")
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name != "orbit" and isinstance(v, (bool, np.bool_)):
                raise ValueError(f"{f.name} must be a real number, not a bool, got {v!r}")
        vals = {
            "cutting_stiffness": require_nonnegative("cutting_stiffness", self.cutting_stiffness),
            "cross_coupling": require_positive("cross_coupling", self.cross_coupling, allow_inf=True),
            "process_damping": require_nonnegative("process_damping", self.process_damping),
            "flank_friction": require_nonnegative("flank_friction", self.flank_friction),
            "lip_radius": require_positive("lip_radius", self.lip_radius),
            "lip_angle": require_finite("lip_angle", self.lip_angle),
        }
        for name, v in vals.items():
            object.__setattr__(self, name, v)

    # the orbit's quantities, so a result evaluates like an OrbitResult (orbit.hole_profile reads these)
    @property
    def rho(self) -> float:
        """rho = omega / omega_n (eq 4.26)."""
        return self.orbit.rho

    @property
    def phi(self) -> float:
        return self.orbit.phi

    @property
    def delta(self) -> float:
        return self.orbit.delta

    @property
    def tau_per_rev(self) -> float:
        """One spindle revolution in tau, 2 pi / rho."""
        return self.orbit.tau_per_rev

    @property
    def tau_d(self) -> float:
        """The delay tau_d = pi / rho: half a revolution, from one lip to the other."""
        return math.pi / self.orbit.rho

    @property
    def kappa_t(self) -> float:
        """K_t / k: the non-dimensional tangential cutting stiffness of a lip (eq 4.36 divides by k delta)."""
        return self.cutting_stiffness / self.orbit.k

    @property
    def kappa_r(self) -> float:
        """K_r / k = kappa_t / (K_t/K_r)."""
        return self.kappa_t / self.cross_coupling

    @property
    def cutting(self) -> complex:
        """K = kappa_r + i kappa_t: a lip's force per unit radial engagement h is -K h e^{i theta}."""
        return complex(self.kappa_r, self.kappa_t)

    @property
    def gamma_r(self) -> float:
        """C_pd / (k R rho): the flank's radial rubbing force per unit of the lip's radial velocity (tau units)."""
        return self.process_damping / (self.orbit.k * self.lip_radius * self.orbit.rho)

    @property
    def rubbing(self) -> complex:
        """G = gamma_r (1 + i mu_f): a lip's rubbing force is -G s e^{i theta}, s = Re(z' e^{-i theta})."""
        return self.gamma_r * complex(1.0, self.flank_friction)

    def label(self) -> str:
        """Short description of the case."""
        return f"{self.orbit.label()}, k_c = {self.cutting_stiffness * MM:z.4g} N/mm"

    def replace(self, **changes) -> "RegenParams":
        """A copy with fields of this class or of its ``orbit`` (rpm, force, lam, mu, ...) changed."""
        own = {f.name for f in dataclasses.fields(self)}
        mine = {k: v for k, v in changes.items() if k in own}
        theirs = {k: v for k, v in changes.items() if k not in own}
        if theirs:
            mine["orbit"] = mine.get("orbit", self.orbit).replace(**theirs)
        return dataclasses.replace(self, **mine)

    def to_record(self) -> dict:
        """Plain data: the orbit's fields and this class's, SI."""
        out = {f"orbit_{k}": v for k, v in dataclasses.asdict(self.orbit).items()}
        out.update({f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name != "orbit"})
        out.update(kappa_r=self.kappa_r, kappa_t=self.kappa_t, gamma_r=self.gamma_r, tau_d=self.tau_d)
        return out
