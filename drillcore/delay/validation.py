"""The engine's checks against exact results, as results a notebook prints: the Hayes equation's spectral radius
(Lambert W) and the 1-DOF turning lobe minimum (Tlusty's w_lim), with their errors and observed orders.

The same cases as tests/test_delay.py, where the tolerances are held; here they are computed for display
(:class:`ConvergenceCheck`: the spectral radius, or a traced boundary, against its exact value at several step
counts, the errors and the observed order log2(e_k / e_2k)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import lambertw

from ..params import require_int
from .boundary import stability_boundary
from .semidiscretization import spectral_radius

__all__ = ["ConvergenceCheck", "hayes_check", "turning_check", "TURNING"]


@dataclass(frozen=True, eq=False)
class ConvergenceCheck:
    """``name``: what is checked; ``steps`` (k,) the step counts, ``ours`` (k,) the computed values, ``exact`` the
    exact value, ``errors`` (k,) relative errors |ours/exact - 1|; ``orders`` (k - 1,) log2(e_k / e_{k+1}) between
    successive step counts (each doubled)."""

    name: str
    steps: tuple[int, ...]
    ours: np.ndarray
    exact: float
    errors: np.ndarray

    @property
    def orders(self) -> np.ndarray:
        e = self.errors
        return np.log2(e[:-1] / e[1:])

    def table(self) -> str:
        """One line per step count: k, value, relative error, observed order (errors at rounding level as
        bounds)."""
        lines = [f"{self.name}: exact {self.exact:z.8g}", f"{'steps':>7s} {'ours':>16s} {'rel err':>9s} {'order':>6s}"]
        for i, (k, v, e) in enumerate(zip(self.steps, self.ours, self.errors)):
            order = f"{self.orders[i - 1]:z6.2f}" if i and e > 1e-12 and self.errors[i - 1] > 1e-12 else ""
            err = f"{e:.2e}" if e >= 1e-12 else "<1e-12"  # a rounding-level error is printed as its bound
            lines.append(f"{k:7d} {v:z16.8g} {err:>9s} {order:>6s}")
        return "\n".join(lines)

    def to_record(self) -> dict:
        return {
            "name": self.name,
            "steps": list(self.steps),
            "ours": self.ours.tolist(),
            "exact": self.exact,
            "errors": self.errors.tolist(),
        }


def _steps(steps) -> tuple[int, ...]:
    out = tuple(require_int("steps", k, minimum=2) for k in steps)
    if not out:
        raise ValueError(f"steps must hold one or more step counts, got {steps!r}")
    return out


def hayes_check(a: float = 0.5, b: float = -1.2, steps=(10, 20, 40, 80, 160), order: int = 1) -> ConvergenceCheck:
    """The spectral radius of x'(t) = a x(t) + b x(t - 1) against exp(Re lambda), lambda = a + W_0(b e^{-a}) (the
    rightmost root, principal branch of Lambert W; Hayes, J. London Math. Soc. 25 (1950) 226-232)."""
    ks = _steps(steps)
    exact = math.exp(complex(a + lambertw(b * math.exp(-a), 0)).real)
    ours = np.array([spectral_radius([[a]], [[b]], 1.0, None, k, order) for k in ks])
    sign = "-" if b < 0 else "+"
    name = f"Hayes x' = {a:zg} x {sign} {abs(b):zg} x(t - 1), spectral radius"
    return ConvergenceCheck(name, ks, ours, exact, np.abs(ours / exact - 1.0))


#: the 1-DOF turning case: natural frequency 500 Hz, damping ratio 0.02, stiffness 2e7 N/m, K_f 6e8 N/m^2
TURNING = {"f_n_Hz": 500.0, "zeta": 0.02, "k_N_per_m": 2.0e7, "Kf_N_per_m2": 6.0e8}


def turning_check(steps=(15, 30, 60), bisections: int = 14) -> ConvergenceCheck:
    """The limiting width of 1-DOF turning, m x'' + c x' + k x = -K_f w [x(t) - x(t - T)], traced at the speed of
    lobe 1's minimum against Tlusty's w_lim = 2 k zeta (1 + zeta) / K_f (Tlusty and Polacek 1963; reached at the
    chatter frequency omega_c = omega_n sqrt(1 + 2 zeta), omega_c T = 2 pi + eps with eps = 2 pi - 2 arctan((m
    omega_c^2 - k) / (c omega_c)) from the frequency response; the derivation is in tests/test_delay.py)."""
    ks = _steps(steps)
    wn, z, k, kf = 2.0 * math.pi * TURNING["f_n_Hz"], TURNING["zeta"], TURNING["k_N_per_m"], TURNING["Kf_N_per_m2"]
    m = k / wn**2
    c = 2.0 * z * math.sqrt(k * m)
    w_lim = 2.0 * k * z * (1.0 + z) / kf
    omega = wn * math.sqrt(1.0 + 2.0 * z)
    eps = 2.0 * math.pi - 2.0 * math.atan((m * omega**2 - k) / (c * omega))
    T = (2.0 * math.pi + eps) / omega  # lobe 1

    def system(p, w):
        return ([[0.0, 1.0], [-(k + kf * w) / m, -c / m]], [[0.0, 0.0], [kf * w / m, 0.0]], T, None)

    grid = np.linspace(0.5 * w_lim, 2.0 * w_lim, 7)
    ours = []
    for s in ks:
        (cr,) = stability_boundary(system, [60.0 / T], grid, bisections=bisections, steps=s).crossings
        ours.append(cr.q)
    ours = np.array(ours)
    return ConvergenceCheck(
        f"turning lobe 1 minimum ({60.0 / T:z.0f} rpm), limiting width w_lim [m]",
        ks,
        ours,
        w_lim,
        np.abs(ours / w_lim - 1.0),
    )
