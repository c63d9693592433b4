"""The chapter-4 figures: the schematics 4.1-4.5.2 redrawn from the model, and each case's trajectory and
lip-locus figures (4.6-4.98), titled by the thesis's captions and written by :mod:`drillcore.repro.plotting`.

Reproduction bookkeeping for ``notebooks/ch04_orbit.ipynb`` (it imports :mod:`drillcore.repro.plotting`, so
:mod:`drillcore.orbit` does not import it). The drawing itself is the results' own
(:meth:`~drillcore.orbit.results.OrbitResult.plot_trajectory`, ``plot_lip_locus``); this module makes the
numbered figure around it, saves it, and (``show_inline`` off) closes it.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass

import matplotlib.patches
import matplotlib.pyplot as plt
import numpy as np

from ..orbit import OrbitParams, OrbitResult, hole_profile, orbit_shape, revolutions, unbounded_cause
from ..orbit.results import plot_wall
from ..params import MM, Drill
from . import plotting

__all__ = [
    "FigureOptions",
    "wrap",
    "trajectory_figure",
    "locus_figure",
    "case_figures",
    "window_missing_figure",
    "window_figures",
    "single_case_figure",
    "SCHEMATICS",
    "schematics",
    "figure_4_1",
    "figure_4_2",
    "figure_4_3",
    "figure_4_4",
    "figure_4_5_1",
    "figure_4_5_2",
]


@dataclass(frozen=True)
class FigureOptions:
    """How the case figures are drawn: lip ``radius`` R = D/2 [m], ``lip_angle`` from the force [rad], loci at
    ``true_scale`` or magnified, and ``show_inline`` (False: each figure closed once written)."""

    radius: float
    lip_angle: float
    true_scale: bool = False
    show_inline: bool = True


def wrap(note: str) -> str:
    return textwrap.fill(note, 72)


def _finish(fig, show_inline: bool) -> None:
    """Write the figure; leave it for the inline display, or close it when ``show_inline`` is off."""
    plotting.save(fig, show=show_inline)
    if not show_inline:
        plt.close(fig)


def trajectory_figure(
    number: str, res: OrbitResult, opts: FigureOptions, t0=0.0, t1=None, *, threed=False, note=None
) -> None:
    """Figure ``number``: the centre's trajectory over [t0, t1] (2-D, or against tau with ``threed``)."""
    note = wrap(note or res.span_note(t0, t1))
    if threed:
        fig, ax = plotting.figure(number, note=note, projection="3d", figsize=(6.0, 5.4))
    else:
        fig, ax = plotting.figure(number, note=note, figsize=(6.4, 6.2))
    res.plot_trajectory(ax, t0, t1, threed=threed)
    _finish(fig, opts.show_inline)


def locus_figure(number: str, res: OrbitResult, opts: FigureOptions, *, threed=False, note=None) -> float:
    """Figure ``number``: both lips' loci over the whole orbit (magnified radial deviation). Returns M."""
    note = wrap(note or res.span_note())
    if threed:
        fig, ax = plotting.figure(number, note=note, projection="3d", figsize=(6.0, 5.4))
    else:
        fig, ax = plotting.figure(number, note=note, figsize=(6.4, 6.2))
    M = res.plot_lip_locus(ax, radius=opts.radius, lip_angle=opts.lip_angle, true_scale=opts.true_scale, threed=threed)
    _finish(fig, opts.show_inline)
    return M


def case_figures(res: OrbitResult, first: str, opts: FigureOptions, kinds=("traj", "traj3d", "locus", "locus3d")):
    """The figures of one case, numbered from ``first`` (a thesis number 4.n), one per kind."""
    n0 = int(first.split(".")[1])
    for i, kind in enumerate(kinds):
        number = f"4.{n0 + i}"
        if kind.startswith("traj"):
            trajectory_figure(number, res, opts, threed=kind.endswith("3d"))
        else:
            locus_figure(number, res, opts, threed=kind.endswith("3d"))


def window_missing_figure(number: str, res: OrbitResult, t0, t1, opts: FigureOptions) -> None:
    """The figure of a tau window the orbit never reached (it left the hole before t0): the wall and a note."""
    fig, ax = plotting.figure(
        number, note=wrap(f"{res.params.label()};  tau = {t0:zg}-{t1:zg}: no orbit in this window"), figsize=(6.4, 6.2)
    )
    plot_wall(ax)
    ax.text(
        0.5,
        0.5,
        f"orbit unbounded: {unbounded_cause(res)}\n(r > {res.r_limit:zg} at tau = {res.tau_stop:z.1f}, before tau = {t0:zg})",
        transform=ax.transAxes,
        ha="center",
        va="center",
        color="tab:red",
    )
    ax.set_xlabel("x = X/delta")
    ax.set_ylabel("y = Y/delta")
    _finish(fig, opts.show_inline)


def window_figures(windows: dict, result_of, opts: FigureOptions) -> dict:
    """Figures 4.85.1-4.85.8 and 4.96: each tau window's trajectory with its orbit shape (:func:`orbit_shape`)
    beside the caption's word, printed as a table. ``windows`` {number: (t0, t1, caption word)},
    ``result_of(number)`` the orbit of that figure. Returns the record's ``windows`` rows."""
    rows = {}
    print(
        f"{'figure':<8s} {'window':>8s} {'caption':>12s} {'ours':>12s} {'H2/H0':>6s} {'H3/H0':>6s} {'mean r':>7s} {'centroid':>16s}"
    )
    for number, (t0, t1, word) in windows.items():
        res = result_of(number)
        t1_ok = min(t1, res.tau_stop)  # an unbounded orbit ends at tau_stop: draw what exists
        if t1_ok <= t0:
            rows[number] = {
                "window": [t0, t1],
                "caption": word,
                "shape": None,
                "tau_stop": res.tau_stop,
                "note": "the orbit left the hole before this window",
            }
            window_missing_figure(number, res, t0, t1, opts)
            print(
                f"{number:<8s} {t0:3d}-{t1:<4d} {word:>12s} {'-':>12s}  unbounded: the orbit left the hole at "
                f"tau = {res.tau_stop:z.2f}, before this window"
            )
            continue
        shp = orbit_shape(res, t0, t1_ok)
        rows[number] = {"window": [t0, t1], "caption": word, **shp.to_record()}
        cut = "" if t1_ok == t1 else f" (window cut at tau = {t1_ok:z.2f}: the orbit left the hole)"
        if cut:
            rows[number]["tau_stop"] = res.tau_stop
        note = res.span_note(t0, t1_ok) + f"; our shape: {shp.shape}{cut}"
        trajectory_figure(number, res, opts, t0, t1_ok, note=note)
        print(
            f"{number:<8s} {t0:3d}-{t1:<4d} {word:>12s} {shp.shape:>12s} {shp.harmonics[1]:z6.3f} {shp.harmonics[2]:z6.3f} "
            f"{shp.mean_radius:z7.3f}  ({shp.centroid[0]:+z.3f}, {shp.centroid[1]:+z.3f}){cut}"
        )
    return rows


def single_case_figure(res: OrbitResult, opts: FigureOptions):
    """The one-orbit view (not a thesis figure, not written): trajectory, lip locus and the hole profile of the
    last revolution side by side."""
    fig, axs = plt.subplots(1, 3, figsize=(15.0, 5.0))
    fig.suptitle(wrap(f"one orbit: {res.span_note()}"))
    res.plot_trajectory(axs[0])
    axs[0].set_title("trajectory of the drill centre")
    M = res.plot_lip_locus(axs[1], radius=opts.radius, lip_angle=opts.lip_angle, true_scale=opts.true_scale)
    axs[1].set_title("lip locus, " + ("true scale" if M == 1.0 else f"radial deviation x{M:zg}"))
    revs = revolutions(res)
    if revs:
        prof = hole_profile(res, *revs[-1], radius=opts.radius, lip_angle=opts.lip_angle)
        prof.plot(axs[2], f"hole profile, revolution {len(revs)} (tau = {revs[-1][0]:z.4g}-{revs[-1][1]:z.4g})")
    else:
        axs[2].text(
            0.5,
            0.5,
            "less than one revolution before the orbit left the hole",
            ha="center",
            transform=axs[2].transAxes,
            color="tab:red",
        )
        axs[2].set_title("hole profile")
    fig.tight_layout()
    if not opts.show_inline:
        plt.close(fig)
    return fig


# --- the schematics 4.1-4.5.2 -------------------------------------------------------------------------
def _sizes(drill: Drill):
    """D [mm], the clearance as drawn (exaggerated, 0.12 D) and the angle grid of the circles."""
    D = drill.diameter / MM
    return D, 0.12 * D, np.linspace(0, 2 * np.pi, 361)


def figure_4_1(base: OrbitParams, drill: Drill, show_inline: bool = True):
    """Figure 4.1: the drill in its oversize hole (clearance exaggerated) and the bilinear radial force law of eqs 4.7-4.12."""
    D, dd, a = _sizes(drill)
    fig, (ax, ax2) = plotting.figure(
        "4.1",
        note=wrap("clearance drawn exaggerated; right: radial force law (eqs 4.7-4.12)"),
        ncols=2,
        figsize=(9.0, 4.4),
    )
    a = np.linspace(0, 2 * np.pi, 361)
    ax.fill(np.cos(a) * (D / 2 + dd) * 1.25, np.sin(a) * (D / 2 + dd) * 1.25, color="0.85")
    ax.fill(np.cos(a) * (D / 2 + dd), np.sin(a) * (D / 2 + dd), color="white")
    ax.plot(np.cos(a) * D / 2 + 0.5 * dd, np.sin(a) * D / 2, color="tab:blue", lw=1.5)
    ax.annotate("", xy=(D / 2 + dd, 0), xytext=(D / 2 + 0.5 * dd, 0), arrowprops=dict(arrowstyle="<->"))
    ax.text(D / 2 + 0.8 * dd, 0.6, "δ", ha="center")
    ax.text(0, 0, "drill", ha="center", color="tab:blue")
    ax.text(0, -(D / 2 + dd) * 1.12, "work-piece (hole wall)", ha="center")
    ax.set_aspect("equal")
    ax.axis("off")
    rr = np.linspace(0, 2.0, 401)
    Fr = base.k * base.delta * (base.a * rr + base.b * np.maximum(rr - 1, 0))  # K_d X + K_w (X - delta) H
    ax2.plot(rr, Fr, color="tab:red")
    ax2.axvline(1.0, color="0.5", ls="--")
    ax2.set_xlabel("radial displacement r = |X|/delta")
    ax2.set_ylabel("restoring force [N]")
    ax2.text(
        0.15,
        Fr[-1] * 0.5,
        f"K_d = {base.a * base.k / 1e3:z.1f} N/mm\nK_d + K_w = {(base.a + base.b) * base.k / 1e3:z.0f} N/mm",
    )
    _finish(fig, show_inline)


def figure_4_2(base: OrbitParams, drill: Drill, show_inline: bool = True):
    """Figure 4.2: the lumped mass at the tip on springs K_d, the imbalance direction R turning at omega."""
    D, dd, a = _sizes(drill)
    fig, ax = plotting.figure(
        "4.2", note=wrap("lumped mass at the tip, springs K_d, R rotates with the drill at omega"), figsize=(5.4, 5.2)
    )
    th = math.radians(35.0)
    ax.plot(np.cos(a) * (D / 2 + dd), np.sin(a) * (D / 2 + dd), color="0.4", ls="--")
    cx, cy = 0.4 * dd, 0.25 * dd
    ax.add_patch(matplotlib.patches.Circle((cx, cy), 0.9, color="tab:blue"))
    for ang in (0, np.pi / 2, np.pi, 3 * np.pi / 2):
        xs = np.linspace(0, 1, 60)
        zig = 0.25 * np.sign(np.sin(xs * 12 * np.pi)) * (xs > 0.15) * (xs < 0.85)
        L0 = D / 2 + dd - 0.9
        px = cx + np.cos(ang) * (0.9 + xs * (L0 - 0.4)) - np.sin(ang) * zig
        py = cy + np.sin(ang) * (0.9 + xs * (L0 - 0.4)) + np.cos(ang) * zig
        ax.plot(px, py, color="0.2", lw=0.9)
    ax.annotate(
        "",
        xy=(cx + 5 * np.cos(th), cy + 5 * np.sin(th)),
        xytext=(cx, cy),
        arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.8),
    )
    ax.text(cx + 5.4 * np.cos(th), cy + 5.4 * np.sin(th), "R, F", color="tab:red")
    ax.annotate("", xy=(D / 2 + dd + 1, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.annotate("", xy=(0, D / 2 + dd + 1), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.text(D / 2 + dd + 1.2, 0, "X")
    ax.text(0, D / 2 + dd + 1.3, "Y")
    arc = np.linspace(0, th, 30)
    ax.plot(2.2 * np.cos(arc) + cx, 2.2 * np.sin(arc) + cy, color="tab:red", lw=0.8)
    ax.text(cx + 2.5, cy + 0.7, "ωt + φ", color="tab:red", fontsize=8)
    ax.text(-D / 2, -D / 2 - dd, "K_d", fontsize=9)
    ax.set_aspect("equal")
    ax.axis("off")
    _finish(fig, show_inline)


def figure_4_3(base: OrbitParams, drill: Drill, show_inline: bool = True):
    """Figure 4.3: the two lips E1-C and E2-C along a diameter, R normal to them (section 4.2)."""
    D, dd, a = _sizes(drill)
    fig, ax = plotting.figure(
        "4.3", note=wrap("two lips E1-C and E2-C along a diameter; rotation counter-clockwise"), figsize=(5.2, 5.0)
    )
    ax.plot(np.cos(a) * D / 2, np.sin(a) * D / 2, color="0.3")
    ax.plot([-D / 2, D / 2], [0, 0], color="tab:blue", lw=3)
    ax.plot([0], [0], "ko")
    for x0, lab in ((-D / 2, "E1"), (D / 2, "E2")):
        ax.text(x0 * 1.1, 0.4, lab, ha="center")
    ax.text(0.2, -0.8, "C")
    ax.annotate(
        "",
        xy=(D / 2 * np.cos(1.0), D / 2 * np.sin(1.0)),
        xytext=(D / 2 * np.cos(0.6), D / 2 * np.sin(0.6)),
        arrowprops=dict(arrowstyle="-|>", connectionstyle="arc3,rad=0.2", color="tab:green"),
    )
    ax.text(D / 2 * 0.9 * np.cos(0.8) + 0.6, D / 2 * np.sin(0.8), "ω", color="tab:green")
    ax.annotate("", xy=(0, 4), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red"))
    ax.text(0.3, 3.6, "R (normal to the lips)", color="tab:red", fontsize=8)
    ax.set_aspect("equal")
    ax.axis("off")
    _finish(fig, show_inline)


def figure_4_4(base: OrbitParams, drill: Drill, show_inline: bool = True):
    """Figure 4.4: the lip line turned by psi = S/r about E1 (eq 4.1), S drawn exaggerated."""
    D, dd, a = _sizes(drill)
    S_draw = 0.8  # displacement S drawn exaggerated [mm]
    psi = S_draw / (D / 2)  # eq 4.1: S = r psi
    fig, ax = plotting.figure(
        "4.4", note=wrap("lip line turned by psi = S/r about E1 (eq 4.1); S drawn exaggerated"), figsize=(5.4, 4.6)
    )
    ax.plot([-D / 2, D / 2], [0, 0], color="0.6", lw=2, ls="--", label="undisplaced")
    E1 = np.array([-D / 2, 0.0])
    E2 = E1 + D * np.array([np.cos(psi), -np.sin(psi)])
    ax.plot([E1[0], E2[0]], [E1[1], E2[1]], color="tab:blue", lw=3, label="displaced")
    Cn = 0.5 * (E1 + E2)
    ax.annotate("", xy=Cn, xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red"))
    ax.text(0.3, -0.5 * S_draw, "S", color="tab:red")
    ax.text(E1[0] - 0.3, 0.3, "E1 (hinge)")
    ax.text(E2[0] - 0.4, E2[1] - 0.6, "E2 cuts")
    ax.text(-2.5, -0.45, "ψ", fontsize=11)
    ax.set_aspect("equal")
    ax.set_ylim(-2.5, 1.5)
    ax.legend(loc="upper right")
    ax.axis("off")
    _finish(fig, show_inline)


def figure_4_5_1(base: OrbitParams, drill: Drill, show_inline: bool = True):
    """Figure 4.5.1: the tangential cutting forces on the lips (torque) and the imbalance F along R."""
    D, dd, a = _sizes(drill)
    fig, ax = plotting.figure(
        "4.5.1",
        note=wrap("tangential cutting forces on the lips (torque) and the imbalance F along R"),
        figsize=(5.2, 5.0),
    )
    ax.plot(np.cos(a) * D / 2, np.sin(a) * D / 2, color="0.3")
    ax.plot([-D / 2, D / 2], [0, 0], color="tab:blue", lw=3)
    for x0, sgn in ((0.6 * D / 2, 1), (-0.6 * D / 2, -1)):
        ax.annotate("", xy=(x0, -sgn * 2.5), xytext=(x0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:purple"))
    ax.text(0.6 * D / 2 + 0.3, -2.3, "F_c", color="tab:purple")
    ax.text(-0.6 * D / 2 + 0.3, 2.3, "F_c", color="tab:purple")
    ax.annotate("", xy=(0, 3.6), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.8))
    ax.text(0.3, 3.2, "F (imbalance, along R)", color="tab:red", fontsize=8)
    ax.annotate(
        "",
        xy=(D / 2 * np.cos(2.2), D / 2 * np.sin(2.2)),
        xytext=(D / 2 * np.cos(1.8), D / 2 * np.sin(1.8)),
        arrowprops=dict(arrowstyle="-|>", connectionstyle="arc3,rad=0.2", color="tab:green"),
    )
    ax.text(-3.2, 6.4, "ω, torque T", color="tab:green")
    ax.set_aspect("equal")
    ax.axis("off")
    _finish(fig, show_inline)


def figure_4_5_2(base: OrbitParams, drill: Drill, show_inline: bool = True):
    """Figure 4.5.2: the free body at r = 1.5 delta, theta = 30 deg, with the forces of eqs 4.13-4.17; returns them as text."""
    D, dd, a = _sizes(drill)
    # free body at a displaced position r = 1.5 delta (drawn), forces from eqs 4.13-4.17 (model values)
    r_fb, th_fb = 1.5, math.radians(30.0)
    Frn = base.b * base.k * base.delta * (r_fb - 1.0)  # K_w (r - delta) [N]
    Ff = base.mu * Frn
    Fx = -Frn * math.cos(th_fb) + Ff * math.sin(th_fb)
    Fy = -Frn * math.sin(th_fb) - Ff * math.cos(th_fb)
    fig, ax = plotting.figure(
        "4.5.2",
        note=wrap(
            f"r = {r_fb:zg} delta at theta = 30 deg: F_r = K_w(r - delta) = {Frn:z.1f} N, "
            f"F_f = mu F_r = {Ff:z.1f} N (in -theta)"
        ),
        figsize=(5.6, 5.2),
    )
    ax.plot(np.cos(a) * (D / 2 + dd), np.sin(a) * (D / 2 + dd), color="0.4", ls="--")
    c0 = np.array([math.cos(th_fb), math.sin(th_fb)]) * (dd * r_fb)
    ax.plot(c0[0] + np.cos(a) * D / 2, c0[1] + np.sin(a) * D / 2, color="tab:blue")
    P = c0 + np.array([math.cos(th_fb), math.sin(th_fb)]) * D / 2
    sc = 4.0 / Frn
    ax.annotate(
        "",
        xy=P - sc * Frn * np.array([math.cos(th_fb), math.sin(th_fb)]),
        xytext=P,
        arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.6),
    )
    ax.annotate(
        "",
        xy=P + sc * Ff * np.array([math.sin(th_fb), -math.cos(th_fb)]),
        xytext=P,
        arrowprops=dict(arrowstyle="-|>", color="tab:orange", lw=1.6),
    )
    ax.text(*(P - sc * Frn * np.array([math.cos(th_fb), math.sin(th_fb)]) + [-1.2, 0.3]), "F_r", color="tab:red")
    ax.text(*(P + sc * Ff * np.array([math.sin(th_fb), -math.cos(th_fb)]) + [0.2, -0.4]), "F_f", color="tab:orange")
    ax.annotate(
        "",
        xy=(c0[0] + 2.2 * math.cos(2.0), c0[1] + 2.2 * math.sin(2.0)),
        xytext=(c0[0] + 2.2 * math.cos(1.4), c0[1] + 2.2 * math.sin(1.4)),
        arrowprops=dict(arrowstyle="-|>", connectionstyle="arc3,rad=0.3", color="tab:green"),
    )
    ax.text(c0[0] - 0.5, c0[1] + 2.6, "ω", color="tab:green")
    ax.text(-D / 2, -D / 2 - 1.5, f"F_x = {Fx:+z.2f} N, F_y = {Fy:+z.2f} N (eqs 4.13/4.14)", fontsize=8)
    ax.set_aspect("equal")
    ax.axis("off")
    _finish(fig, show_inline)
    return (
        f"free body at r = {r_fb} delta, theta = 30 deg: F_r = {Frn:z.3f} N, F_f = {Ff:z.3f} N, "
        f"F_x = {Fx:+z.3f} N, F_y = {Fy:+z.3f} N"
    )


SCHEMATICS = ("4.1", "4.2", "4.3", "4.4", "4.5.1", "4.5.2")


def schematics(base: OrbitParams, drill: Drill, show_inline: bool = True) -> str:
    """Figures 4.1-4.5.2 drawn with the model's own quantities; returns the free-body forces of 4.5.2 as text."""
    for f in (figure_4_1, figure_4_2, figure_4_3, figure_4_4, figure_4_5_1):
        f(base, drill, show_inline)
    return figure_4_5_2(base, drill, show_inline)
