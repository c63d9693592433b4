"""The parameters of the torsional model of chapter 6 (eq 6.6) and of its integrators, frozen and validated (SI).

:class:`TorsionParams` holds eq 6.6's physics,

    J theta'' + C_d theta' + K_s(t) theta = T (1 - lambda sin omega t),

with K_s(t) of :func:`~drillcore.torsion.stiffness.system_stiffness` (``model``); its defaults are the thesis
case the notebook uses: the measured K_t of the 13 mm drill (eq 5.4), K_c = 100 Nm/rad (eq 6.1), J of the
strip lumped at the tip, zeta = 0.07, the estimated mean cutting torque, torque type A (lambda = 0.5),
100 rpm, the half-sine model. :class:`Solver` holds the numerical settings (not physics).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from ..numerics.records import fields_record
from ..params import THESIS_DRILL, require_choice, require_finite, require_int, require_nonnegative, require_positive
from ..params import rpm_to_rad_s as _rpm_to_rad_s
from .cutting import CuttingConditions, torque
from .measurements import measured_kt
from .stiffness import MODELS, damping_coefficient, system_stiffness, tip_inertia

__all__ = ["TorsionParams", "METHODS", "MIN_STEPS_PER_REV", "Solver"]

_KT = measured_kt(13.0, "cutting")
_J = tip_inertia(THESIS_DRILL)


@dataclass(frozen=True)
class TorsionParams:
    """Eq 6.6 (6.11 with a coupling twist), SI.

    kt, kc : K_t and the work's K_c [Nm/rad] (eqs 6.1-6.5); J : tip inertia [kg m^2]; zeta : torsional
    damping ratio (the viscous damping is C_d = 2 zeta sqrt(K_t J), :attr:`C`); mean_torque : T [N m]; lam : the torque's fluctuation factor lambda; omega : spindle
    speed [rad/s]; model : one of :data:`~drillcore.torsion.stiffness.MODELS`.
    """

    kt: float = _KT
    kc: float = 100.0
    J: float = _J
    zeta: float = 0.07
    mean_torque: float = CuttingConditions().torque(THESIS_DRILL.diameter)
    lam: float = 0.5
    omega: float = float(_rpm_to_rad_s(100.0))
    model: str = "half-sine"

    def __post_init__(self):
        require_choice("model", self.model, MODELS)
        checked = {
            "kt": require_positive("kt", self.kt),
            "kc": require_nonnegative("kc", self.kc),
            "J": require_positive("J", self.J),
            "zeta": require_nonnegative("zeta", self.zeta),
            "mean_torque": require_finite("mean_torque", self.mean_torque),
            "lam": require_nonnegative("lam", self.lam),
            "omega": require_positive("omega", self.omega),
        }
        for name, value in checked.items():
            object.__setattr__(self, name, value)

    def replace(self, **changes) -> TorsionParams:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    @property
    def natural_frequency(self) -> float:
        """omega_t = sqrt(K_t / J) [rad/s]."""
        return math.sqrt(self.kt / self.J)

    @property
    def C(self) -> float:
        """Viscous damping C_d = 2 zeta sqrt(K_t J) [N m s/rad] (eq 6.6)."""
        return damping_coefficient(self.zeta, self.kt, self.J)

    @property
    def decay_time(self) -> float:
        """1 / (zeta omega_t) [s]: the e-folding time of the torsional ringing (inf when undamped)."""
        return math.inf if self.zeta == 0.0 else 1.0 / (self.zeta * self.natural_frequency)

    @property
    def static_twist(self) -> float:
        """T / K_t [rad]."""
        return self.mean_torque / self.kt

    def stiffness(self, t, as_printed: bool = False):
        """K_s(t) [Nm/rad] (eqs 6.2-6.5)."""
        return system_stiffness(t, self.omega, self.kt, self.kc, self.model, as_printed)

    def torque(self, t):
        """T (1 - lambda sin omega t) [N m] (eq 6.6)."""
        return torque(t, self.mean_torque, self.lam, self.omega)

    def to_record(self) -> dict:
        """The fields, and C_d and omega_t."""
        return {**dataclasses.asdict(self), "C": self.C, "natural_frequency": self.natural_frequency}


METHODS = ("magnus", "radau")
#: Magnus steps per spindle revolution at least (the step is also capped by step_factor / omega_t).
MIN_STEPS_PER_REV = 128


@dataclass(frozen=True)
class Solver:
    """Numerical settings of :func:`~drillcore.torsion.vibration.simulate` and of the dense re-integration.

    method : "magnus" (fourth-order Magnus exponential integrator, step h <= step_factor / omega_t, 0 < h
    omega_t <= 8) or "radau" (scipy's Radau, local tolerance ``rtol``, ``steps_per_rev`` steps per revolution
    at least). samples_per_period, window_decays : the dense windows of
    :func:`~drillcore.torsion.vibration.response_extremes`. orbit_samples_per_tau : output samples of the
    chapter-4 orbit per unit tau in :func:`~drillcore.coupling.simulate_coupled` (at least 2001).
    """

    method: str = "magnus"
    step_factor: float = 1.0
    rtol: float = 1e-9
    steps_per_rev: int = 400
    samples_per_period: float = 64.0
    window_decays: float = 30.0
    orbit_samples_per_tau: float = 4.0

    def to_record(self) -> dict:
        return fields_record(self)

    def __post_init__(self):
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")
        sf = require_positive("step_factor", self.step_factor)
        if sf > 8.0:
            raise ValueError(f"step_factor (h omega_t) must satisfy 0 < step_factor <= 8, got {self.step_factor!r}")
        require_positive("rtol", self.rtol)
        require_int("steps_per_rev", self.steps_per_rev, minimum=8)
        require_positive("samples_per_period", self.samples_per_period)
        require_positive("window_decays", self.window_decays)
        require_positive("orbit_samples_per_tau", self.orbit_samples_per_tau)

    def max_step(self, params: TorsionParams) -> float:
        """The Magnus step cap: min(step_factor / omega_t, 2 pi / (omega MIN_STEPS_PER_REV)) [s]."""
        return min(self.step_factor / params.natural_frequency, 2.0 * math.pi / (params.omega * MIN_STEPS_PER_REV))
