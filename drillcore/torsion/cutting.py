"""The cutting torque of chapter 6: its mean T from two empirical formulas, and its fluctuation (eq 6.6).

The thesis gives neither T nor the torque types A and B; :func:`drilling_torque` (Sandvik Coromant's formula
with ISCAR's tabulated k_c1, m_c) estimates T, :func:`drilling_torque_catalogue` (Tungaloy) cross-checks it,
and :func:`torque` is the right-hand side T (1 - lambda sin omega t) of eq 6.6. :class:`CuttingConditions`
holds the inputs of both formulas (SI).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics.records import fields_record
from ..params import MM, require_finite, require_nonnegative, require_positive

__all__ = ["drilling_torque", "drilling_torque_catalogue", "torque", "CuttingConditions"]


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


def torque(t, mean_torque, lam, omega):
    """Applied torque T (1 - lambda sin omega t) [N m] (right-hand side of eq 6.6)."""
    mean_torque = require_finite("mean_torque", mean_torque)
    lam = require_nonnegative("lam", lam)
    omega = require_positive("omega", omega)
    return mean_torque * (1.0 - lam * np.sin(omega * np.asarray(t, dtype=float)))


@dataclass(frozen=True)
class CuttingConditions:
    """Inputs of the two cutting-torque formulas, SI (defaults: the notebooks' 13 mm drill in non-alloy steel).

    feed [m/rev], kc1 [Pa] (specific cutting force at h = 1 mm), mc [-], point_angle [rad], rake [rad],
    catalogue_K (material constant of the catalogue formula, S20C: 2.22).
    """

    feed: float = 0.2 * MM
    kc1: float = 1350e6
    mc: float = 0.21
    point_angle: float = math.radians(118.0)
    rake: float = 0.0
    catalogue_K: float = 2.22

    def to_record(self) -> dict:
        return fields_record(self)

    def __post_init__(self):
        drilling_torque(13 * MM, self.feed, self.kc1, self.mc, self.point_angle, self.rake)  # validates
        require_positive("catalogue_K", self.catalogue_K)

    def torque(self, diameter: float) -> float:
        """Mean cutting torque M_c [N m] of a drill of ``diameter`` [m] (:func:`drilling_torque`)."""
        return drilling_torque(diameter, self.feed, self.kc1, self.mc, self.point_angle, self.rake)

    def torque_catalogue(self, diameter: float) -> float:
        """The catalogue formula's M_c [N m] (:func:`drilling_torque_catalogue`), the cross-check."""
        return drilling_torque_catalogue(diameter, self.feed, self.catalogue_K)
