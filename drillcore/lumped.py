"""Chapter 4's lumped drill (section 4.5): from a drill and its torsional stiffness to K_d, K_w, alpha, k, omega_n.

The one chain from a :class:`~drillcore.params.Drill` to the parameters of the orbit model (eqs 4.40/4.41):

* K_t (eq 4.42): given, else :func:`drillcore.torsion.drill_torsional_stiffness` (measured at a tested
  diameter - the 13 mm drill's is eq 4.42's 5.6992 N m/deg, eq 5.4 - the chapter-5 fit K_t = c D^n at any other);
* K_d = 1 N / |tip deflection| at the root phase (eq 4.43): the single-plane model of chapter 2
  (:func:`drillcore.static.tip_deflection`) or the two-plane model (:func:`drillcore.twisted.lateral_stiffness`,
  the full inertia tensor);
* omega_n = 2 pi f_1 (section 4.5.4, eq 4.45): chapter 3's eigenproblem (:func:`drillcore.modal.natural_frequencies`)
  or the two-plane Ritz route (:func:`drillcore.twisted.natural_frequencies`), with the drill's mass per length
  (its material's density times its section's area);
* K_w = K_t / r^2 - K_d (eq 4.6, r the lip radius D/2), alpha = K_w / K_d (eq 4.26),
  k = 4 K_d K_w / (sqrt K_d + sqrt K_w)^2 (eq 4.27).

:func:`lumped_parameters` returns one frozen :class:`LumpedParameters` with where each number came from;
:meth:`drillcore.orbit.OrbitParams.from_lumped` makes the orbit's parameters of it. :func:`model_pair` gives both
models of one drill side by side (chapter 8). This module sits above the models it reads (static, modal,
twisted, torsion) and below the orbit's users (orbit, coupling, regimes, fluted).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import modal, static
from . import twisted as tw
from .params import MM, Drill, require_choice, require_positive
from .torsion import drill_torsional_stiffness

__all__ = [
    "MODELS",
    "LumpedParameters",
    "lumped_parameters",
    "lateral_stiffness",
    "first_frequency",
    "work_stiffness",
    "stiffness_ratio",
    "equivalent_stiffness",
    "ModelPair",
    "model_pair",
]

#: the two bending models of the drill, in the order the notebooks tabulate them
MODELS = ("single-plane", "two-plane")


def lateral_stiffness(drill: Drill, model: str = "single-plane", phase: float = 0.0) -> float:
    """K_d = 1 N / |tip deflection along the load| [N/m] at root phase ``phase`` (eq 4.43): chapter 2's twisted
    cantilever (single-plane) or the two-plane model with the full inertia tensor."""
    require_choice("model", model, MODELS)
    if model == "single-plane":
        return 1.0 / abs(static.tip_deflection(drill, phase, 1.0))
    return tw.lateral_stiffness(drill, phase, True)


def first_frequency(drill: Drill, model: str = "single-plane", phase: float = 0.0) -> float:
    """The drill's first natural frequency f_1 [Hz] with its own mass per length: chapter 3's eigenproblem
    (single-plane, at ``phase``) or the two-plane model's Ritz route (which does not depend on the phase)."""
    require_choice("model", model, MODELS)
    m = drill.mass_per_length()
    if model == "single-plane":
        return float(modal.natural_frequencies(drill, m, 1, phase)[0])
    return float(tw.natural_frequencies(drill, m, 1, method="ritz")[0])


def work_stiffness(Kt: float, Kd: float, radius: float, model: str = "") -> float:
    """K_w = K_t / r^2 - K_d [N/m] (eq 4.6), r the lip radius [m].

    K_w <= 0 (a torsional stiffness too small for the drill's lateral one, K_t <= K_d r^2) leaves the lumped
    model without a work stiffness: alpha <= 0 and k is undefined, so no orbit can be computed. That is a
    ValueError naming the inputs (``kt_Nm_per_rad``, ``diameter_mm`` through r, and the drill's K_d) and the least
    K_t that would do, not a warning: there is no approximate answer to give.
    """
    Kt, Kd, r = require_positive("Kt", Kt), require_positive("Kd", Kd), require_positive("radius", radius)
    Kw = Kt / r**2 - Kd
    if not Kw > 0.0:
        who = f" ({model} model)" if model else ""
        raise ValueError(
            f"K_w = K_t/r^2 - K_d = {Kw:z.4g} N/m <= 0{who} (eq 4.6): K_t = {Kt:z.4g} N m/rad over the lip radius "
            f"r = D/2 = {r / MM:zg} mm squared is {Kt / r**2:z.4g} N/m, not above the drill's lateral stiffness "
            f"K_d = {Kd:z.4g} N/m, so chapter 4's lumped model has no work stiffness (alpha = K_w/K_d <= 0). "
            f"K_t is kt_Nm_per_rad (or the chapter-5 value at diameter_mm), r is diameter_mm/2 and K_d follows "
            f"from length_mm, pitch_mm, E_GPa and the section: give kt_Nm_per_rad > K_d r^2 = {Kd * r**2:z.4g} "
            f"N m/rad, or a drill with a smaller K_d (a longer length_mm)"
        )
    return Kw


def stiffness_ratio(Kw: float, Kd: float) -> float:
    """alpha = K_w / K_d (eq 4.26)."""
    return require_positive("Kw", Kw) / require_positive("Kd", Kd)


def equivalent_stiffness(Kd: float, Kw: float) -> float:
    """k = 4 K_d K_w / (sqrt K_d + sqrt K_w)^2 [N/m] (eq 4.27)."""
    Kd, Kw = require_positive("Kd", Kd), require_positive("Kw", Kw)
    return 4.0 * Kd * Kw / (math.sqrt(Kd) + math.sqrt(Kw)) ** 2


@dataclass(frozen=True)
class LumpedParameters:
    """Chapter 4's lumped drill of section 4.5 (SI) in one bending ``model``: K_t [N m/rad], K_d, K_w, k [N/m],
    alpha, omega_n [rad/s], the lip radius r = D/2 [m], and where K_t, K_d and omega_n came from."""

    model: str
    Kt: float
    Kd: float
    Kw: float
    alpha: float
    k: float
    omega_n: float
    radius: float
    kt_source: str = ""
    kd_source: str = ""
    omega_n_source: str = ""

    @property
    def f1_Hz(self) -> float:
        """f_1 = omega_n / 2 pi [Hz]."""
        return self.omega_n / (2.0 * math.pi)

    @property
    def mass(self) -> float:
        """The lumped mass K_d / omega_n^2 [kg]."""
        return self.Kd / self.omega_n**2

    def orbit_fields(self) -> dict:
        """alpha, k [N/m] and omega_n [rad/s]: the :class:`drillcore.orbit.OrbitParams` fields it sets."""
        return {"alpha": self.alpha, "k": self.k, "omega_n": self.omega_n}

    def f0(self, force: float, delta: float) -> float:
        """F / (k delta), the non-dimensional force of eq 4.20, at ``force`` [N] and clearance ``delta`` [m]."""
        return require_positive("force", force) / (self.k * require_positive("delta", delta))

    def to_record(self) -> dict:
        """Plain data for a results record, the units in the keys."""
        return {
            "model": self.model,
            "Kt_Nm_per_rad": self.Kt,
            "Kd_N_per_m": self.Kd,
            "Kw_N_per_m": self.Kw,
            "alpha": self.alpha,
            "k_N_per_m": self.k,
            "omega_n_rad_per_s": self.omega_n,
            "f1_Hz": self.f1_Hz,
            "lumped_mass_kg": self.mass,
            "radius_m": self.radius,
            "kt_source": self.kt_source,
            "kd_source": self.kd_source,
            "omega_n_source": self.omega_n_source,
        }

    def table(self) -> str:
        """The six numbers in the thesis's units, one line each."""
        return "\n".join(
            [
                self.kt_source or f"K_t = {self.Kt:z.6g} N m/rad",  # the note of drill_torsional_stiffness
                f"K_d = {self.Kd / 1e3:z.6g} N/mm ({self.kd_source})",
                f"omega_n = {self.omega_n:z.6g} rad/s ({self.omega_n_source})",
                f"K_w = {self.Kw / 1e3:z.6g} N/mm, alpha = {self.alpha:z.6g}, k = {self.k / 1e3:z.6g} N/mm",
            ]
        )


def lumped_parameters(
    drill: Drill,
    kt: float | None = None,
    model: str = "single-plane",
    phase: float = 0.0,
    *,
    f1_Hz: float | None = None,
) -> LumpedParameters:
    """The :class:`LumpedParameters` of ``drill`` (section 4.5) in ``model`` ('single-plane': chapters 2-3, the
    thesis's chain; 'two-plane': :mod:`drillcore.twisted`).

    ``kt`` [N m/rad] is K_t, else :func:`drillcore.torsion.drill_torsional_stiffness` at the drill's diameter;
    ``phase`` the root phase of K_d (eq 4.43 uses figure 2.6: 0) and of the single-plane f_1; ``f1_Hz`` a first
    frequency computed elsewhere (else :func:`first_frequency`). Raises ValueError when K_w <= 0
    (:func:`work_stiffness`).
    """
    require_choice("model", model, MODELS)
    if not isinstance(drill, Drill):
        raise ValueError(f"drill must be a drillcore.Drill, got {type(drill).__name__}")
    K = drill_torsional_stiffness(drill.diameter / MM, kt)
    Kd = lateral_stiffness(drill, model, phase)
    r = drill.diameter / 2.0
    Kw = work_stiffness(K.kt, Kd, r, model)
    if f1_Hz is None:
        f1 = first_frequency(drill, model, phase)
        wn_src = "chapter 3's eigenproblem" if model == "single-plane" else "the two-plane Ritz route"
        wn_src += f", m = {drill.mass_per_length():z.5g} kg/m"
    else:
        f1, wn_src = require_positive("f1_Hz", f1_Hz), "given f_1"
    kd_src = "chapter 2's tip deflection (eq 4.43)" if model == "single-plane" else "the two-plane tip deflection"
    return LumpedParameters(
        model,
        K.kt,
        Kd,
        Kw,
        stiffness_ratio(Kw, Kd),
        equivalent_stiffness(Kd, Kw),
        2.0 * math.pi * f1,
        r,
        K.note,
        kd_src,
        wn_src,
    )


#: rows of :meth:`ModelPair.table`: label, attribute, scale to the printed unit
TABLE_ROWS = (
    ("K_d [N/mm]", "Kd", 1e-3),
    ("omega_n [rad/s]", "omega_n", 1.0),
    ("K_w [N/mm]", "Kw", 1e-3),
    ("alpha = K_w/K_d", "alpha", 1.0),
    ("k [N/mm]", "k", 1e-3),
    ("lumped mass K_d/omega_n^2 [g]", "mass", 1e3),
)


@dataclass(frozen=True)
class ModelPair:
    """Both models' lumped parameters of one drill, with the two-plane tip stiffness beside them (chapter 8).

    ``Kd_magnitude`` is |F| / |u| of the two-plane tip (the cross-plane motion included) [N/m],
    ``tip_principal_stiffness`` the principal values of its 2 x 2 tip stiffness (eq 4.43 generalised) [N/m].
    """

    single: LumpedParameters
    two: LumpedParameters
    Kd_magnitude: float
    tip_principal_stiffness: np.ndarray

    def model(self, name: str) -> LumpedParameters:
        """The parameters of ``name`` ('single-plane' or 'two-plane')."""
        require_choice("model", name, MODELS)
        return self.single if name == "single-plane" else self.two

    def to_record(self) -> dict:
        """{'single-plane': {...}, 'two-plane': {..., the two-plane tip stiffnesses}} (SI)."""
        two = self.two.to_record()
        two["Kd_magnitude_N_per_m"] = self.Kd_magnitude
        two["tip_principal_stiffness_N_per_m"] = self.tip_principal_stiffness
        return {"single-plane": self.single.to_record(), "two-plane": two}

    def table(self, thesis_values, thesis_label: str = "thesis") -> str:
        """The side-by-side table of :data:`TABLE_ROWS` with ``thesis_values`` (one per row, in the printed unit)."""
        lines = [
            f"{'quantity':<30s} {thesis_label + ' (sec. 4.5)':>18s} {'single-plane':>14s} {'two-plane':>12s} "
            f"{'two/single':>11s}"
        ]
        for (label, key, scale), ref in zip(TABLE_ROWS, thesis_values):
            a, b = getattr(self.single, key) * scale, getattr(self.two, key) * scale
            lines.append(f"{label:<30s} {ref:z18.4f} {a:z14.4f} {b:z12.4f} {b / a:z11.4f}")
        Kp = self.tip_principal_stiffness
        lines.append(
            f"two-plane tip stiffness: along-load {self.two.Kd * 1e-3:z.4f}, |F|/|u| "
            f"{self.Kd_magnitude * 1e-3:z.4f}, principal {Kp[0] * 1e-3:z.4f} / {Kp[1] * 1e-3:z.4f} N/mm"
        )
        return "\n".join(lines)

    def differences(self, thesis_values) -> list[tuple]:
        """Rows (label, single, two, thesis, unit) of the first five table rows (chapter 8's difference table)."""
        out = []
        for (label, key, scale), ref in zip(TABLE_ROWS[:5], thesis_values):
            unit = label.split("[")[1].rstrip("]") if "[" in label else ""
            out.append(
                (label.split(" [")[0], getattr(self.single, key) * scale, getattr(self.two, key) * scale, ref, unit)
            )
        return out


def model_pair(
    drill: Drill, kt: float | None = None, phase: float = 0.0, f1_single_Hz: float | None = None, f1_two_Hz=None
) -> ModelPair:
    """Both models' :class:`LumpedParameters` of ``drill`` at root phase ``phase`` (the first frequencies given
    or computed by :func:`first_frequency`) and the two-plane tip's |F|/|u| and principal stiffnesses."""
    single = lumped_parameters(drill, kt, "single-plane", phase, f1_Hz=f1_single_Hz)
    two = lumped_parameters(drill, kt, "two-plane", phase, f1_Hz=f1_two_Hz)
    Kp = np.linalg.eigvalsh(np.linalg.inv(tw.compliance_matrix(drill, phase)))
    return ModelPair(single, two, tw.lateral_stiffness(drill, phase, True, "magnitude"), Kp)
