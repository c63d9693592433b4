"""Natural frequencies, mode shapes and tip receptance of the two-plane model (eq 3.1 with the tensor, eqs 3.6-3.9).

The entry point :func:`natural_frequencies` dispatches to the Hermite FE model (:mod:`.fe`), the
Legendre-Ritz method or the shooting route (:mod:`.spectral`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse.linalg import splu

from ..numerics.axes import axes_grid_or_new, axes_or_new
from ..params import (
    MM,
    Drill,
    require_choice,
    require_finite,
    require_int,
    require_nonnegative,
    require_positive,
    to_deg,
)
from .fe import fe_matrices, fe_model, lowest_modes, omega_scale
from .frames import displacement_scale, require_bool, require_drill
from .spectral import ritz_eigenvalues, shooting_eigenvalues

__all__ = ["MODAL_METHODS", "ModeShapes", "natural_frequencies", "mode_shapes", "tip_receptance"]

MODAL_METHODS = ("fe", "ritz", "shooting")


def _modal_args(drill, mass_per_length, n_modes, phase, coupling):
    require_drill(drill)
    return (
        drill.mass_per_length() if mass_per_length is None else require_positive("mass_per_length", mass_per_length),
        require_int("n_modes", n_modes, minimum=1),
        require_finite("phase", phase),
        require_bool("coupling", coupling),
    )


@dataclass(frozen=True)
class ModeShapes:
    """Natural frequencies [Hz] and mode shapes in both planes.

    ``v[i]``, ``w[i]`` are mode i's displacement along the reference
    direction e1 and across it (e2) at the FE nodes ``x`` [m]; each mode is
    scaled so the largest |u| along the drill is 1 and the tip's larger
    component is positive.
    """

    frequencies: np.ndarray
    x: np.ndarray
    v: np.ndarray
    w: np.ndarray

    @property
    def cross_fraction(self) -> np.ndarray:
        """Share of each mode's tip motion across e1: |w(L)| / |u(L)|."""
        return np.abs(self.w[:, -1]) / np.hypot(self.v[:, -1], self.w[:, -1])

    def to_record(self) -> dict:
        """Plain data (SI): frequencies [Hz], the FE nodes [m], v and w of each mode, the tip's cross share."""
        return {
            "frequencies_Hz": self.frequencies,
            "x_m": self.x,
            "v": self.v,
            "w": self.w,
            "cross_fraction": self.cross_fraction,
        }

    def plot_mode(self, ax=None, i: int = 0, single: ModeShapes | None = None) -> None:
        """Mode ``i``'s v (solid) and w (dotted) against x [mm], with mode ``i`` of a single-plane ``single``
        (dashed) when it has one; titled with the frequency and the tip's cross share."""
        ax = axes_or_new(ax)
        ax.plot(self.x / MM, self.v[i], color="tab:red", label="two-plane v")
        ax.plot(self.x / MM, self.w[i], ":", color="tab:red", label="two-plane w")
        if single is not None and i < len(single.frequencies):
            label = f"single-plane mode {i + 1} ({single.frequencies[i]:z.1f} Hz)"
            ax.plot(single.x / MM, single.v[i], "--", color="tab:blue", label=label)
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_title(
            f"two-plane mode {i + 1}: {self.frequencies[i]:z.2f} Hz, tip across share {self.cross_fraction[i]:z.2f}",
            fontsize=8,
        )
        ax.legend(fontsize=6.5, loc="best")  # placed where it hides the least of the curves

    def plot_modes(self, axes=None, single: ModeShapes | None = None) -> None:
        """:meth:`plot_mode` for each mode on a 2-D array of axes (rows x columns; None: two columns on a new
        figure), the outer axes labelled."""
        axes = axes_grid_or_new(axes, (len(self.frequencies) + 1) // 2, 2)
        for i, ax in enumerate(axes.ravel()[: len(self.frequencies)]):
            self.plot_mode(ax, i, single)
        for ax in axes[:, 0]:
            ax.set_ylabel("displacement / |tip| [-]")
        for ax in axes[-1]:
            ax.set_xlabel("x [mm]")

    def tip_table(self) -> str:
        """One line per mode: frequency, tip (v, w) and the tip's direction [deg]."""
        return "\n".join(
            f"mode {i + 1}: {f:z10.4f} Hz, tip (v, w) = ({self.v[i, -1]:+z.4f}, {self.w[i, -1]:+z.4f}), "
            f"tip direction {to_deg(math.atan2(self.w[i, -1], self.v[i, -1])):+z8.2f} deg"
            for i, f in enumerate(self.frequencies)
        )


def _fe_solve(drill, mass_per_length, n_modes, phase, coupling, n_elements):
    planes = 2 if coupling else 1
    model = fe_model(drill, phase, coupling, n_elements, planes)
    lam, q = lowest_modes(model, n_modes)
    omega = np.sqrt(lam) * omega_scale(drill, mass_per_length)
    return omega / (2.0 * math.pi), q, model.n_elements, planes


def natural_frequencies(
    drill: Drill, mass_per_length=None, n_modes=4, phase=0.0, coupling=True, n_elements=None, method="fe", n_terms=None
) -> np.ndarray:
    """The first ``n_modes`` natural frequencies [Hz] of the clamped-free twisted drill.

    The two-plane form of eq 3.1, m u_tt + (E I(x) u'')'' = 0 with the full
    inertia tensor. With ``coupling=False`` it is the chapter-3 single-plane
    model (eq 3.1 with I_zz(x) of eq 2.14, in the plane of the reference
    direction only; ``phase`` as in chapter 2). The coupled frequencies do not
    depend on ``phase``: turning the whole drill about its axis changes nothing.

    Parameters
    ----------
    drill : Drill
    mass_per_length : float, optional
        m [mass/length]; default the drill's own, ``drill.mass_per_length()``.
    n_modes : int
    phase : float
        Phi [rad], the section's orientation at the root.
    coupling : bool
        False: the single-plane model of chapter 3.
    n_elements : int, optional
        Hermite elements for ``method="fe"`` (default :func:`default_elements`).
    method : {"fe", "ritz", "shooting"}
        Hermite-cubic finite elements (default); a Legendre-Ritz method
        (spectral: curvature expanded in ``n_terms`` Legendre polynomials per
        plane; coupled model only); or the determinant of the harmonic ODE's
        free-end conditions swept in frequency (no discretisation in x at all).
    """
    mass_per_length, n_modes, phase, coupling = _modal_args(drill, mass_per_length, n_modes, phase, coupling)
    require_choice("method", method, MODAL_METHODS)
    if method == "shooting":
        lam = shooting_eigenvalues(drill, n_modes, phase, coupling)
    elif method == "ritz":
        lam = ritz_eigenvalues(drill, n_modes, phase, coupling, n_terms)
    else:
        return _fe_solve(drill, mass_per_length, n_modes, phase, coupling, n_elements)[0]
    return np.sqrt(lam) * omega_scale(drill, mass_per_length) / (2.0 * math.pi)


def mode_shapes(drill: Drill, mass_per_length=None, n_modes=4, phase=0.0, coupling=True, n_elements=None) -> ModeShapes:
    """Frequencies [Hz] and FE mode shapes (v, w) at the nodes, see :class:`ModeShapes`.

    With ``coupling=False`` (chapter 3) the modes lie in the reference plane: w = 0.
    """
    mass_per_length, n_modes, phase, coupling = _modal_args(drill, mass_per_length, n_modes, phase, coupling)
    f, q, ne, planes = _fe_solve(drill, mass_per_length, n_modes, phase, coupling, n_elements)
    per = 2 * planes
    full = np.vstack([np.zeros((per, n_modes)), q])  # the clamped root
    v = full[0::per].T
    w = full[2::per].T if planes == 2 else np.zeros_like(v)
    amp = np.hypot(v, w).max(axis=1, keepdims=True)
    tip = np.where(np.abs(v[:, -1]) >= np.abs(w[:, -1]), v[:, -1], w[:, -1])[:, None]
    sign = np.where(tip < 0, -1.0, 1.0)
    x = np.linspace(0.0, drill.length, ne + 1)
    return ModeShapes(f, x, sign * v / amp, sign * w / amp)


def tip_receptance(
    drill: Drill,
    mass_per_length,
    frequencies_Hz,
    phase=0.0,
    load_angle=0.0,
    coupling=True,
    n_elements=None,
    loss_factor=0.0,
) -> np.ndarray:
    """Tip displacement per unit harmonic tip force [m/N], along and across the load.

    The forced problem of eqs 3.6-3.9 (the sweep of thesis fig 3.1) on the
    two-plane FE model: ((1 + i eta) K - lambda M) q = f for each frequency,
    shape (len(frequencies), 2); complex when ``loss_factor`` eta > 0. Its
    peaks sit at :func:`natural_frequencies`.
    """
    require_drill(drill)
    mass_per_length = require_positive("mass_per_length", mass_per_length)
    phase = require_finite("phase", phase)
    load_angle = require_finite("load_angle", load_angle)
    coupling = require_bool("coupling", coupling)
    eta = require_nonnegative("loss_factor", loss_factor)
    f = np.asarray(frequencies_Hz, dtype=float).ravel()
    if not np.all(np.isfinite(f) & (f >= 0)):
        raise ValueError("frequencies_Hz must be finite and >= 0")
    planes = 2 if coupling else 1
    K, M, _ = fe_matrices(drill, phase - load_angle, coupling, n_elements, planes)
    per = 2 * planes
    rhs = np.zeros(K.shape[0])
    rhs[-per] = 1.0  # unit load along e1 at the tip
    lam_f = (2.0 * math.pi * f / omega_scale(drill, mass_per_length)) ** 2
    Kc = K * (1.0 + 1j * eta) if eta > 0 else K
    out = np.zeros((f.size, 2), dtype=complex if eta > 0 else float)
    for i, lf in enumerate(lam_f):
        q = splu((Kc - lf * M).tocsc()).solve(rhs.astype(out.dtype))
        out[i, 0] = q[-per]
        if planes == 2:
            out[i, 1] = q[-per + 2]
    return out * displacement_scale(drill)  # dimensionless -> m/N
