"""The studies of chapter 2 built on :mod:`drillcore.static`: each a result that tabulates and plots itself.

* :func:`plot_deflection_study`: a deflection, slope or curvature curve by both routes of
  :mod:`drillcore.static` (quadrature line, solve_bvp markers), the two untwisted strips or the vertical
  strip beside it (figs 2.4-2.10, 2.12-2.17);
* :func:`quadrature_convergence`: the tip deflection as the Gauss-Legendre panels, the order and
  solve_bvp's tolerance are refined (:class:`Convergence`);
* :func:`fluted_inertia_check`: eqs 2.3, 2.4 as two routes to the rotated tensor, and the n-flute sum
  of eqs 2.5-2.7 against the closed forms of eq 2.8 (:class:`FlutedInertiaCheck`);
* :func:`phase_study`: the tip deflection against the root phase Phi with its extremes (section 2.5,
  figs 2.18-2.24, :class:`PhaseStudy`);
* :func:`characteristic_study`: the characteristic end-deflection curve under the three readings of
  the characteristic phase, with the critical lengths (section 2.6, figs 2.26, 2.27,
  :class:`CharacteristicStudy`).

The plot functions draw on a given matplotlib axes and use matplotlib only; figures are the notebook's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import section
from ..numerics.axes import axes_or_new
from ..params import MM, Drill, to_deg
from . import bending as static

__all__ = [
    "plot_deflection_study",
    "plot_closed_form_strip",
    "plot_half_pitch_lines",
    "Convergence",
    "quadrature_convergence",
    "FlutedInertiaCheck",
    "fluted_inertia_check",
    "PhaseStudy",
    "phase_study",
    "phase_table",
    "phase_readings",
    "thesis_angles_note",
    "range_grows",
    "CharacteristicStudy",
    "characteristic_study",
    "plot_characteristic_phases",
]

#: the untwisted strips drawn beside a twist drill: (root phase, label, colour)
_STRIPS = ((0.0, "strip, I = Izz (horizontal)", "0.55"), (np.pi / 2, "strip, I = Iyy (vertical)", "0.3"))


def plot_half_pitch_lines(ax, drill: Drill) -> None:
    """Thin vertical lines at every multiple of half a pitch along the drill (x in mm)."""
    if drill.twisted:
        for k in range(1, int(drill.length / (abs(drill.pitch) / 2)) + 1):
            ax.axvline(k * abs(drill.pitch) / 2 / MM, color="0.8", lw=0.8, zorder=0)


def plot_deflection_study(
    ax, drill: Drill, phase, force=1.0, quantity="deflection", compare_strips=False, overlay: Drill | None = None
) -> static.DeflectionCurve:
    """One deflection/slope/curvature figure of chapter 2 drawn on ``ax``; returns the quadrature curve.

    Quadrature (eq 2.15, 241 stations) as a line, solve_bvp (eq 2.16, 25 stations) as markers; with
    ``compare_strips`` the two untwisted strips (dashed, figs 2.6-2.10), with ``overlay`` that drill as
    the strip placed vertically (figs 2.15, 2.17). Half pitches are marked on a twist drill.
    """
    c = static.deflection_curve(drill, phase, force, n=241)
    cb = static.deflection_curve(drill, phase, force, n=25, method="bvp")
    scale, unit = c.scale(quantity)
    c.plot(ax, quantity, scale, color="tab:blue", label=("twist drill" if drill.twisted else "strip") + " — quadrature")
    cb.plot(ax, quantity, scale, "o", mfc="none", color="tab:orange", ms=5, label="solve_bvp (eq 2.16)")
    if compare_strips:
        for p, lab, col in _STRIPS:
            s = static.deflection_curve(drill.replace(pitch=math.inf), p, force, n=241)
            s.plot(ax, quantity, scale, ls="--", color=col, lw=1, label=lab)
        lo = getattr(c, quantity).min() * scale
        ax.set_ylim(1.6 * lo, -0.1 * lo)
    if overlay is not None:
        o = static.deflection_curve(overlay, np.pi / 2, force, n=241)
        o.plot(ax, quantity, scale, ls="--", color="0.3", lw=1, label="strip placed vertically")
    plot_half_pitch_lines(ax, drill)
    ax.set_xlabel("distance from the fixed end x [mm]")
    ax.set_ylabel(unit)
    ax.legend(loc="best")
    return c


def plot_closed_form_strip(ax, curve: static.DeflectionCurve, drill: Drill, I, force=1.0) -> None:
    """The uniform cantilever y = -F x^2 (3L - x) / (6 E I) (eq 2.9's curve) over ``curve``'s stations, in mm."""
    x = curve.x
    y = static.uniform_cantilever_curve(force, x, drill.length, drill.E, I)
    ax.plot(x / MM, y / MM, ":", color="k", lw=1, label="closed form F x²(3L−x)/6EI")
    ax.legend(loc="best")


@dataclass(frozen=True)
class Convergence:
    """Relative change of the tip deflection against the finest quadrature (8x the panels, order 32)."""

    finest: float  #: the finest quadrature's tip deflection [m]
    quadrature: tuple  #: ((panels, order, relative change), ...)
    bvp: tuple  #: ((solve_bvp tolerance, relative change), ...)

    def table(self) -> str:
        rows = [f"{'panels':>7s} {'order':>6s} {'rel. change':>12s}"]
        rows += [f"{n_p:7d} {order:6d} {max(err, 1e-15):z12.0e}" for n_p, order, err in self.quadrature]
        rows.append(f"{'BVP tol':>9s} {'rel. change':>12s}")
        rows += [f"{tol:z9.0e} {max(err, 1e-15):z12.0e}" for tol, err in self.bvp]
        return "\n".join(rows)

    def to_record(self) -> dict:
        return {"finest_m": self.finest, "quadrature": [list(r) for r in self.quadrature], "bvp": list(self.bvp)}


def quadrature_convergence(drill: Drill, phase=0.0, force=1.0) -> Convergence:
    """The tip deflection as the panels and order grow (the default: panels no longer than the analytic
    strip of 1/I_zz, order 16) and as solve_bvp's collocation tolerance tightens."""
    n_default = static.panel_count(drill, 0.0, drill.length)
    finest = static.tip_deflection_quadrature(drill, phase, force, n_panels=8 * n_default, order=32)
    quad = []
    for n_p, order in ((1, 4), (2, 8), (4, 8), (8, 16), (n_default, 16)):
        q = static.tip_deflection_quadrature(drill, phase, force, n_panels=n_p, order=order)
        quad.append((n_p, order, abs(q - finest) / abs(finest)))
    bvp = tuple(
        (tol, abs(static.tip_deflection_bvp(drill, phase, force, tol=tol) - finest) / abs(finest))
        for tol in (1e-4, 1e-6, 1e-8, 1e-10)
    )
    return Convergence(finest, tuple(quad), bvp)


@dataclass(frozen=True)
class FlutedInertiaCheck:
    """Eq 2.3 against eq 2.4 at one angle, and the n-flute sums (eq 2.7) against eq 2.8 (section 2.2)."""

    rotation_agrees: bool  #: eq 2.3 and eq 2.4 agree to 1e-14 of Izz + Iyy
    sums: dict  #: n -> 2x2 tensor of eq 2.7 [m^4]
    closed_forms: dict  #: n -> 2x2 tensor of eq 2.8 [m^4]
    scale: float  #: Izz + Iyy [m^4]

    @property
    def sums_agree(self) -> bool:
        return all(
            np.allclose(self.sums[n], self.closed_forms[n], rtol=1e-12, atol=1e-14 * self.scale) for n in self.sums
        )

    def table(self) -> str:
        rows = [
            f"eq 2.3 and eq 2.4 at theta = 37 deg agree to 1e-14 of Izz + Iyy: {self.rotation_agrees}",
            f"{'flutes':>6s} {'Iuu (sum, eq 2.7)':>18s} {'Ivv (sum)':>12s} {'|Iuv| (sum)':>12s} "
            f"{'Iuu (eq 2.8)':>13s} {'Ivv (eq 2.8)':>13s}",
        ]
        for n, S in self.sums.items():
            C = self.closed_forms[n]
            iuv = "< 1e-14 tr" if abs(S[0, 1]) <= 1e-14 * self.scale else f"{abs(S[0, 1]):z.3e}"
            rows.append(f"{n:6d} {S[0, 0]:z18.5e} {S[1, 1]:z12.5e} {iuv:>12s} {C[0, 0]:z13.5e} {C[1, 1]:z13.5e}")
        return "\n".join(rows)

    def to_record(self) -> dict:
        """The n-flute sums, as the record's ``fluted_inertia_2_3_4``."""
        return {n: S.tolist() for n, S in self.sums.items()}


def fluted_inertia_check(Izz: float, Iyy: float, theta_deg: float = 37.0, Izy_share: float = 0.3):
    """Eqs 2.3/2.4 at ``theta_deg`` with Izy = ``Izy_share`` Izz, and eqs 2.7/2.8 for 2, 3, 4 flutes."""
    th = np.radians(theta_deg)
    Iuu, Ivv, Iuv = section.rotate_inertia(Izz, Iyy, Izy_share * Izz, th)
    M = section.rotate_inertia_matrix(section.inertia_matrix(Izz, Iyy, Izy_share * Izz), th)
    scale = Izz + Iyy
    agrees = bool(np.abs(M - [[Iuu, Iuv], [Iuv, Ivv]]).max() <= 1e-14 * scale)
    sums = {n: section.fluted_inertia(n, Izz, Iyy) for n in (2, 3, 4)}
    closed = {n: section.fluted_inertia_closed_form(n, Izz, Iyy) for n in (2, 3, 4)}
    return FlutedInertiaCheck(agrees, sums, closed, scale)


@dataclass(frozen=True)
class PhaseStudy:
    """Tip deflection [m] against the root phase Phi [rad] (quadrature grid, solve_bvp points) and its
    extremes (section 2.5, figs 2.18-2.24)."""

    drill: Drill
    phases: np.ndarray
    tips: np.ndarray
    bvp_phases: np.ndarray
    bvp_tips: np.ndarray
    extremes: static.PhaseExtremes

    def to_record(self) -> dict:
        return self.extremes.to_record()

    def plot(self, ax=None, marks=()) -> None:
        """Figs 2.18-2.24: the curve, the solve_bvp points, the extremes; ``marks`` ((deg, label), ...) as
        dotted vertical lines (the thesis's readings on fig 2.18)."""
        ax = axes_or_new(ax)
        ax.plot(to_deg(self.phases), self.tips / MM, label="quadrature")
        ax.plot(
            to_deg(self.bvp_phases),
            self.bvp_tips / MM,
            "o",
            mfc="none",
            ms=5,
            color="tab:orange",
            label="solve_bvp",
        )
        self.extremes.plot_markers(ax)
        for a, lab in marks:
            ax.axvline(a, color="0.5", ls=":", lw=1)
            ax.text(
                a + 1.5,
                0.03,
                lab,
                transform=ax.get_xaxis_transform(),
                fontsize=7.5,
                rotation=90,
                va="bottom",
                color="0.35",
            )
        ax.set_xlabel("phase angle Φ [deg]")
        ax.set_ylabel("end deflection [mm]")
        ax.set_xticks(range(0, 181, 30))
        ax.legend(loc="best", fontsize=7.5)


def phase_study(drill: Drill, force=1.0, n=181, bvp_step_deg=15) -> PhaseStudy:
    """The tip deflection over Phi in [0, 180] deg on ``n`` phases (quadrature) and every ``bvp_step_deg``
    (solve_bvp), with :func:`drillcore.static.phase_extremes`."""
    grid = np.linspace(0.0, np.pi, n)
    tips = static.tip_deflection_vs_phase(drill, grid, force)
    ph_b = np.radians(np.arange(0, 181, bvp_step_deg))
    bvp = np.array([static.tip_deflection(drill, p, force, method="bvp") for p in ph_b])
    return PhaseStudy(drill, grid, tips, ph_b, bvp, static.phase_extremes(drill, force))


def phase_table(studies: dict) -> str:
    """The extremes of several :class:`PhaseStudy` keyed by pitch [mm], one row each."""
    rows = [
        f"{'P [mm]':>6s} {'Phi(max|d|)':>12s} {'Phi(min|d|)':>12s} {'max |d| [mm]':>13s} "
        f"{'min |d| [mm]':>13s} {'ratio':>6s}"
    ]
    for p_mm, st in studies.items():
        e = st.extremes
        a, b = e.phases_deg
        rows.append(
            f"{p_mm:6d} {a:z12.2f} {b:z12.2f} {abs(e.largest) / MM:z13.6f} {abs(e.smallest) / MM:z13.6f} {e.ratio:z6.3f}"
        )
    return "\n".join(rows)


def phase_readings(extremes: static.PhaseExtremes) -> tuple:
    """The thesis's claim of section 2.5 (largest |deflection| near 72 deg, smallest near 112 deg at
    P = 80 mm) as (record key, our phase [deg], index of the thesis's value, label): as stated, and under
    the hypothesis that the thesis measured Phi from the other principal axis (a 90 deg shift)."""
    a, b = extremes.phases_deg
    return (
        ("2.5-phase-max", a, 0, "P = 80: phase of largest deflection [deg]"),
        ("2.5-phase-min", b, 1, "P = 80: phase of smallest deflection [deg]"),
        ("2.5-phase-max-shifted", (a - 90) % 180, 0, "  same, Phi from the other axis (-90 deg)"),
        ("2.5-phase-min-shifted", (b + 90) % 180, 1, "  same, Phi from the other axis (+90 deg)"),
    )


def thesis_angles_note(drill: Drill, force=1.0) -> str:
    """The tip deflection at the thesis's 72 and 112 deg and beta L mod 180 deg for ``drill`` (P = 80 mm)."""
    return (
        f"at the thesis's angles: delta(72 deg) = {static.tip_deflection(drill, np.radians(72), force):z.5e} m, "
        f"delta(112 deg) = {static.tip_deflection(drill, np.radians(112), force):z.5e} m; "
        f"beta L mod 180 deg for L = {drill.length / MM:zg}, P = {drill.pitch / MM:zg} mm: "
        f"{to_deg((drill.beta * drill.length) % np.pi):z.3f} deg"
    )


def range_grows(studies: dict) -> bool:
    """Whether largest/smallest deflection grows with the pitch across ``studies`` (pitch -> PhaseStudy)."""
    return bool(np.all(np.diff([studies[p].extremes.ratio for p in sorted(studies)]) > 0))


@dataclass(frozen=True)
class CharacteristicStudy:
    """|tip deflection| at the characteristic phase against the drill length, three readings
    (section 2.6, fig 2.27), and the critical lengths of the thesis reading."""

    drill: Drill
    lengths: np.ndarray  #: [m]
    deflections: dict  #: reading -> signed tip deflection [m] at each length
    critical: static.CriticalLengths

    @property
    def monotonic(self) -> dict:
        """reading -> whether |tip deflection| increases strictly with L."""
        return {dfn: bool(np.all(np.diff(np.abs(d)) > 0)) for dfn, d in self.deflections.items()}

    def to_record(self) -> dict:
        return {"critical_lengths_mm": self.critical.to_record(), "characteristic_monotonic": self.monotonic}

    def table(self) -> str:
        mono = ", ".join(f"{k}: {v}" for k, v in self.monotonic.items())
        return self.critical.table(abs(self.drill.pitch)) + f"\n|tip deflection| strictly increasing with L: {mono}"

    def plot(self, ax=None, force=1.0) -> None:
        """Fig 2.27 in µm: the three readings, the untwisted strip (I = Iyy), the critical lengths, 0-P shaded."""
        ax = axes_or_new(ax)
        UM = 1e-6
        Ls, d = self.lengths, self.drill
        for dfn, style in (("thesis", "-"), ("acute", "--"), ("physical", ":")):
            ax.plot(Ls / MM, np.abs(self.deflections[dfn]) / UM, style, label=f"{dfn} reading")
        strip = static.cantilever_tip_deflection(force, Ls, d.E, d.Iyy)
        ax.plot(Ls / MM, np.abs(strip) / UM, color="0.6", lw=0.8, label="untwisted strip, I = Iyy")
        self.critical.plot_markers(ax, UM)
        ax.axvspan(0, abs(d.pitch) / MM if d.twisted else 0, color="0.92", zorder=0)
        ax.set_xlabel("drill length L [mm]")
        ax.set_ylabel("|end deflection| at Φ_c [µm]")
        ax.legend(loc="upper left", fontsize=7)


def characteristic_study(drill: Drill, force=1.0) -> CharacteristicStudy:
    """Fig 2.27's lengths (0.2 mm to 1.15 P, 1200 of them; 1 mm to L for an untwisted drill), the three
    readings of :func:`drillcore.static.characteristic_tip_deflection`, and the critical lengths."""
    P = abs(drill.pitch)
    Ls = np.linspace(0.2 * MM, 1.15 * P, 1200) if drill.twisted else np.linspace(1 * MM, drill.length, 200)
    char = {
        dfn: static.characteristic_tip_deflection(drill, Ls, dfn, force) for dfn in static.CHARACTERISTIC_DEFINITIONS
    }
    crit = static.critical_lengths(drill, Ls, "thesis", force) if drill.twisted else static.CriticalLengths.none()
    return CharacteristicStudy(drill, Ls, char, crit)


def plot_characteristic_phases(axs, drill: Drill) -> None:
    """Fig 2.26: Phi_c [deg] against L in 0-300 mm under the three readings, one axes each."""
    Ls = np.linspace(0.0, 0.300, 1501)
    for ax, (definition, col) in zip(axs, (("thesis", "tab:blue"), ("acute", "tab:orange"), ("physical", "tab:green"))):
        phc = np.array(
            [to_deg(static.characteristic_phase(drill.replace(length=max(Lv, 1e-9)), definition)) for Lv in Ls]
        )
        phc[1:][np.abs(np.diff(phc)) > 90] = np.nan  # do not draw the wrap-around jumps
        ax.plot(Ls / MM, phc, color=col)
        ax.set_ylabel("Φ_c [deg]")
        ax.set_yticks(range(0, 181, 45))
        ax.set_title(f"{definition} reading", fontsize=8.5, loc="left")
    axs[-1].set_xlabel("drill length L [mm]")
