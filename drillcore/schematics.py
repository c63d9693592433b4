"""Schematic drawings of the modelled drill: the twisted strip in 3-D and its cross-sections (figs 1.2,
2.1-2.3, 2.25), drawn from the model's own geometry (:func:`drillcore.section.strip_section_outline`),
and the check that the drawing is the model (:func:`outline_check`).

Every function draws on given matplotlib axes (lengths in mm) and uses matplotlib only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import matplotlib.colors
import matplotlib.patches as mpatches
import numpy as np

from . import section
from .params import MM, Drill, to_deg

__all__ = [
    "CHAPTER2_PITCHES_MM",
    "DrillGeometry",
    "drill_geometry",
    "OutlineCheck",
    "outline_check",
    "nice_step",
    "draw_axis_pair",
    "draw_twisted_body",
    "draw_root_section",
    "draw_section",
    "draw_tip_section",
]

#: the pitches of figs 2.18-2.24 [mm]
CHAPTER2_PITCHES_MM = (32.0, 48.0, 52.0, 56.0, 60.0, 64.0, 80.0)


@dataclass(frozen=True)
class DrillGeometry:
    """What the drill of the parameters is, in the numbers chapter 1 lists (SI, angles in rad)."""

    drill: Drill
    twist: float  #: total turn of the section over L, beta L [rad]
    helix: float  #: helix angle of the lands at the periphery, atan(pi D / P) [rad]
    strip_Izz: float  #: D b^3 / 12 [m^4]
    strip_Iyy: float  #: b D^3 / 12 [m^4]
    inertia_source: str  #: where the chapters' Izz, Iyy come from
    helix_for_pitches_deg: dict  #: pitch [mm] -> helix angle [deg] of this diameter (figs 2.18-2.24)

    def to_record(self) -> dict:
        """The record's keys and values (``Record.set`` each)."""
        return {
            "beta_rad_per_m": self.drill.beta,
            "twist_over_length_deg": to_deg(self.twist),
            "helix_angle_deg": to_deg(self.helix),
            "strip_Izz_m4": self.strip_Izz,
            "strip_Iyy_m4": self.strip_Iyy,
            "helix_angle_deg_for_chapter2_pitches": {f"{p:zg}": h for p, h in self.helix_for_pitches_deg.items()},
        }

    def table(self) -> str:
        d = self.drill
        D, b = d.diameter, d.web
        rect = f"{D / MM:zg} x {b / MM:zg} mm rectangle"
        rows = [
            ("twist rate beta = 2 pi / P", d.beta, "rad/m", "eq 2.13"),
            ("section turn over the fluted length, beta L", to_deg(self.twist), "deg", "beta L"),
            ("  = turns of the section", self.twist / (2 * math.pi), "-", "L / P"),
            ("helix angle at the periphery, atan(pi D / P)", to_deg(self.helix), "deg", "lands on the D cylinder"),
            ("strip Izz = D b^3 / 12 (weak axis)", self.strip_Izz, "m^4", rect),
            ("strip Iyy = b D^3 / 12 (strong axis)", self.strip_Iyy, "m^4", rect),
            ("Izz used by the chapters", d.Izz, "m^4", self.inertia_source),
            ("Iyy used by the chapters", d.Iyy, "m^4", self.inertia_source),
        ]
        out = [d.describe(), f"{'quantity':<46s} {'value':>12s}  unit   how"]
        out += [f"{name:<46s} {v:z12.5g}  {unit:<6s} {how}" for name, v, unit, how in rows]
        pitches = list(self.helix_for_pitches_deg)
        out.append("\npitch P [mm]  " + " ".join(f"{p:z6.0f}" for p in pitches))
        out.append("helix psi [deg]" + " ".join(f"{self.helix_for_pitches_deg[p]:z6.2f}" for p in pitches))
        p30 = math.pi * D / math.tan(math.radians(30)) / MM
        out.append(f"a 30 deg helix on this diameter needs P = pi D / tan 30 = {p30:z.2f} mm")
        return "\n".join(out)


def drill_geometry(drill: Drill, inertia_source: str, pitches_mm=CHAPTER2_PITCHES_MM) -> DrillGeometry:
    """Twist, helix angle and strip inertias of ``drill`` (eq 2.13, section 2.3); helix angles for ``pitches_mm``."""
    D = drill.diameter
    helix = math.atan(math.pi * D * abs(drill.beta) / (2 * math.pi)) if drill.twisted else 0.0
    Izz, Iyy = drill.strip_inertias()
    helix_of = {p: to_deg(math.atan(math.pi * D / (p * MM))) for p in pitches_mm}
    return DrillGeometry(drill, drill.beta * drill.length, helix, Izz, Iyy, inertia_source, helix_of)


@dataclass(frozen=True)
class OutlineCheck:
    """The drawn outlines against the model: largest moment error (/ Iyy) and principal-angle error [rad]."""

    n_stations: int
    moment_error: float
    angle_error: float

    @property
    def passed(self) -> bool:
        return self.moment_error < 1e-12 and self.angle_error < 1e-12

    def __str__(self) -> str:
        return self.table()

    def table(self) -> str:
        return (
            f"{self.n_stations} stations: max |polygon moment - rotated strip moment| / Iyy < 1e-12 and "
            f"max principal-angle error < 1e-12 rad (round-off level; exact values in the results record)"
        )

    def to_record(self) -> dict:
        return {"drawing_moment_error": self.moment_error, "drawing_angle_error_rad": self.angle_error}


def outline_check(drill: Drill, phase: float, n_stations: int) -> OutlineCheck:
    """Second moments of every drawn outline (:func:`drillcore.section.polygon_moments`, Green's theorem)
    against the strip's rotated by beta x + Phi (eq 2.3), and its principal direction against beta x + Phi."""
    Izz, Iyy = drill.strip_inertias()
    worst_I, worst_angle = 0.0, 0.0
    for th in section.orientation(drill, np.linspace(0.0, drill.length, n_stations), phase):
        y, z = section.strip_section_outline(drill.diameter, drill.web, th)
        Iz, Iy, Iyz = section.polygon_moments(y, z)
        Iuu, Ivv, _ = section.rotate_inertia(Izz, Iyy, 0.0, th)
        worst_I = max(worst_I, abs(Iz - Iuu) / Iyy, abs(Iy - Ivv) / Iyy)
        # principal direction of the weak axis (the strip's width, UU) from the polygon's tensor
        ang = 0.5 * math.atan2(2 * Iyz, Iy - Iz)
        worst_angle = max(worst_angle, abs((ang - th + math.pi / 2) % math.pi - math.pi / 2))
    return OutlineCheck(n_stations, worst_I, worst_angle)


def nice_step(x: float) -> float:
    """The 1-2-5 number nearest to ``x`` (in ratio): the tick spacing of a drawing."""
    base = 10.0 ** math.floor(math.log10(x))
    return min((c * base for c in (1, 2, 5, 10)), key=lambda v: abs(math.log(v / x)))


def draw_axis_pair(ax, angle, length, labels, color, ls="-", label_at=1.1) -> None:
    """Two perpendicular arrows through the origin, the first at ``angle`` [rad], labelled ``labels``."""
    for a, lab in ((angle, labels[0]), (angle + np.pi / 2, labels[1])):
        dz, dy = length * np.cos(a), length * np.sin(a)
        ax.annotate("", xy=(dz, dy), xytext=(-dz, -dy), arrowprops=dict(arrowstyle="->", color=color, lw=1.1, ls=ls))
        ax.text(label_at * dz, label_at * dy, lab, color=color, ha="center", va="center")


def draw_twisted_body(ax3, drill: Drill, phase: float, n_stations: int, elev=28.0, azim=-64.0) -> None:
    """Fig 1.2 (left): the twisted strip on 3-D axes, its lands, sections every quarter pitch, clamp and load.

    The four faces come from the section outline at each of ``n_stations`` stations, in one collection
    so matplotlib sorts all faces by depth together, shaded by a fixed light.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    D, L = drill.diameter, drill.length
    xs = np.linspace(0.0, L, n_stations)
    thetas = section.orientation(drill, xs, phase)
    Y = np.empty((5, n_stations))
    Z = np.empty((5, n_stations))
    for j, th in enumerate(thetas):
        Y[:, j], Z[:, j] = section.strip_section_outline(D, drill.web, th)
    Xmm, Ymm, Zmm = xs / MM, Y / MM, Z / MM
    quads, normals = [], []
    for k in range(4):
        for j in range(n_stations - 1):
            q = np.array(
                [
                    [Xmm[j], Zmm[k, j], Ymm[k, j]],
                    [Xmm[j + 1], Zmm[k, j + 1], Ymm[k, j + 1]],
                    [Xmm[j + 1], Zmm[k + 1, j + 1], Ymm[k + 1, j + 1]],
                    [Xmm[j], Zmm[k + 1, j], Ymm[k + 1, j]],
                ]
            )
            quads.append(q)
            nrm = np.cross(q[2] - q[0], q[3] - q[1])
            normals.append(nrm / np.linalg.norm(nrm))
    light = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    shade = 0.35 + 0.65 * np.abs(np.array(normals) @ light)
    base = np.array(matplotlib.colors.to_rgb("#7fa6d0"))
    body = Poly3DCollection(quads, facecolors=np.clip(shade[:, None] * base, 0, 1), edgecolors="none")
    ax3.add_collection3d(body)
    ax3.computed_zorder = False  # the lines below are drawn over the body
    for sgn in (1.0, -1.0):  # the lands (long edges, u = +/- D/2): helices on the D cylinder
        ax3.plot(Xmm, sgn * (D / 2) * np.cos(thetas) / MM, sgn * (D / 2) * np.sin(thetas) / MM, color="k", lw=0.7)
    marks = np.arange(0.0, L + 1e-12, abs(drill.pitch) / 4) if drill.twisted else np.array([0.0])
    for xm in np.unique(np.append(marks, L)):  # section outlines at the root, every quarter pitch and the tip
        yo, zo = section.strip_section_outline(D, drill.web, section.orientation(drill, xm, phase))
        ax3.plot(np.full_like(yo, xm / MM), zo / MM, yo / MM, color="tab:red" if xm == 0 else "0.2", lw=1.0)
    ax3.plot([0, 0], [-0.75 * D / MM, 0.75 * D / MM], [0, 0], color="0.4", lw=3, solid_capstyle="butt")  # clamp
    ax3.plot([L / MM, L / MM], [0, 0], [1.1 * D / MM, 0.12 * D / MM], color="tab:green", lw=1.8)  # load
    ax3.plot([L / MM], [0], [0.12 * D / MM], marker="v", color="tab:green", ms=7)
    ax3.text(L / MM, 0, 1.2 * D / MM, "F", color="tab:green", ha="center")
    ax3.text(0, 0, -0.95 * D / MM, "clamped\nshank", fontsize=7, ha="center", va="top")
    ax3.set_xlabel("x [mm]")
    ax3.set_ylabel("z [mm]")
    ax3.set_zlabel("y [mm]", labelpad=2)
    ax3.set_xlim(-0.03 * L / MM, 1.03 * L / MM)
    ax3.set_ylim(-0.75 * D / MM, 0.75 * D / MM)
    ax3.set_zlim(-0.75 * D / MM, 1.25 * D / MM)
    ax3.set_box_aspect((L / MM, 1.5 * D / MM, 2.0 * D / MM), zoom=1.25)
    tick = nice_step(0.385 * D / MM)  # 5 mm for the 13 mm drill: ticks at 0 and +-tick inside +-0.75 D
    for setter in (ax3.set_yticks, ax3.set_zticks):
        setter([-tick, 0, tick])
    ax3.view_init(elev=elev, azim=azim)
    for artist in ax3.lines + ax3.texts + [body]:
        artist.set_clip_on(False)  # the zoomed 3-D box reaches past the axes rectangle
        artist.set_in_layout(False)
    twist = drill.beta * L
    helix = math.atan(math.pi * D * abs(drill.beta) / (2 * math.pi)) if drill.twisted else 0.0
    ax3.set_title(
        f"twisted fluted body: {twist / (2 * math.pi):z.2f} turns over L, helix angle ψ = {to_deg(helix):z.1f}°",
        fontsize=8.5,
    )


def draw_root_section(ax2, drill: Drill, phase: float) -> None:
    """Fig 1.2 (right): the root section with the fixed axes YZ, the principal axes UV turned by Phi, the
    load, and the tip section (turned by beta L + Phi) behind it."""
    Dm, bm = drill.diameter / MM, drill.web / MM
    twist = drill.beta * drill.length
    ax2.add_patch(mpatches.Circle((0, 0), Dm / 2, fill=False, ls=":", color="0.5"))
    yt, zt = section.strip_section_outline(Dm, bm, section.orientation(drill, drill.length, phase))
    tip_label = f"tip section, θ = βL + Φ = {to_deg(twist + phase) % 360:z.0f}° (mod 360°)"
    ax2.fill(zt, yt, color="0.85", ec="0.55", lw=0.8, ls="--", label=tip_label)
    y0, z0 = section.strip_section_outline(Dm, bm, phase)
    ax2.fill(z0, y0, color="tab:blue", alpha=0.45, ec="tab:blue", lw=1.2, label="root section (x = 0)")
    _axis_pair_math(ax2, 0.0, 0.66 * Dm, ("Z", "Y"), "k", "-")
    _axis_pair_math(ax2, phase, 0.56 * Dm, ("U", "V"), "tab:red", "--")
    arc = np.linspace(0.0, phase, 40)
    ax2.plot(0.33 * Dm * np.cos(arc), 0.33 * Dm * np.sin(arc), color="tab:red", lw=1.0)
    ax2.text(
        0.38 * Dm * math.cos(phase / 2), 0.38 * Dm * math.sin(phase / 2), "Φ", color="tab:red", ha="left", va="center"
    )
    ax2.annotate(
        "",
        xy=(-0.08 * Dm, 0.06 * Dm),
        xytext=(-0.08 * Dm, 0.6 * Dm),
        arrowprops=dict(arrowstyle="-|>", color="tab:green", lw=1.8),
    )
    ax2.text(-0.12 * Dm, 0.6 * Dm, "F", color="tab:green", ha="right", va="top")
    ax2.set_aspect("equal")
    ax2.set_xlim(-0.8 * Dm, 0.8 * Dm)
    ax2.set_ylim(-0.8 * Dm, 0.8 * Dm)
    ax2.set_xlabel("z [mm]")
    ax2.set_ylabel("y [mm]")
    ax2.legend(loc="lower left", fontsize=7)
    ax2.set_title("cross-section: fixed axes YZ, principal axes UV, phase Φ", fontsize=8.5)


def _axis_pair_math(ax, angle, length, labels, color, ls):
    """:func:`draw_axis_pair` with scalar ``math`` trigonometry, as fig 1.2 is drawn."""
    for a, lab in ((angle, labels[0]), (angle + math.pi / 2, labels[1])):
        dz, dy = length * math.cos(a), length * math.sin(a)
        ax.annotate("", xy=(dz, dy), xytext=(-dz, -dy), arrowprops=dict(arrowstyle="->", color=color, lw=1.1, ls=ls))
        ax.text(1.1 * dz, 1.1 * dy, lab, color=color, ha="center", va="center")


def _frame(ax, D) -> None:
    ax.set_aspect("equal")
    ax.set_xlim(-0.75 * D, 0.75 * D)
    ax.set_ylim(-0.75 * D, 0.75 * D)
    ax.set_xlabel("z [mm]")
    ax.set_ylabel("y [mm]")


def draw_section(ax, drill: Drill, theta, show_load=False, title="", show_uv=True) -> None:
    """Figs 2.1-2.3: the D x b strip turned by ``theta`` [rad] in the fixed axes YZ, with the turned
    axes UV and the angle (``show_uv``, when theta != 0) and the tip load through the centre (``show_load``)."""
    D, b = drill.diameter / MM, drill.web / MM
    ax.add_patch(mpatches.Circle((0, 0), D / 2, fill=False, ls=":", color="0.5"))
    y, z = section.strip_section_outline(D, b, theta)
    ax.fill(z, y, color="tab:blue", alpha=0.35, lw=1.2, ec="tab:blue")
    draw_axis_pair(ax, 0.0, 0.62 * D, ("Z", "Y"), "k", label_at=1.08)
    if theta and show_uv:
        draw_axis_pair(ax, theta, 0.52 * D, ("U", "V"), "tab:red", ls="--", label_at=1.08)
        arc = np.linspace(0, theta, 30)
        ax.plot(0.3 * D * np.cos(arc), 0.3 * D * np.sin(arc), color="tab:red", lw=1)
        ax.text(0.34 * D * np.cos(theta / 2), 0.34 * D * np.sin(theta / 2), "θ", color="tab:red")
    if show_load:  # the tip load, downward through the centre
        ax.annotate("", xy=(0, 0), xytext=(0, 0.55 * D), arrowprops=dict(arrowstyle="-|>", color="tab:green", lw=2))
        ax.text(0.12 * D, 0.62 * D, "F", color="tab:green", fontsize=11, ha="left", va="center")
    _frame(ax, D)
    if title:
        ax.set_title(title)


def draw_tip_section(ax, drill: Drill) -> None:
    """Fig 2.25: the root section (the phase's reference) and the tip section turned by beta L from it,
    with the cutting force normal to the lips (to the tip section's long axis)."""
    D, b = drill.diameter / MM, drill.web / MM
    turn = (drill.beta * drill.length) % np.pi
    for th_, col, lab in ((0.0, "0.45", "root section (reference)"), (turn, "tab:blue", "tip section (cutting lips)")):
        y, z = section.strip_section_outline(D, b, th_)
        ax.fill(z, y, color=col, alpha=0.35, ec=col, label=lab)
    ax.add_patch(mpatches.Circle((0, 0), D / 2, fill=False, ls=":", color="0.5"))
    arc = np.linspace(0, turn, 40)
    ax.plot(0.35 * D * np.cos(arc), 0.35 * D * np.sin(arc), color="tab:red")
    ax.text(0.4 * D * np.cos(turn / 2), 0.4 * D * np.sin(turn / 2), f"Φ = {to_deg(turn):z.0f}°", color="tab:red")
    n_dir = turn + np.pi / 2
    ax.annotate(
        "F",
        xy=(0, 0),
        xytext=(0.55 * D * np.cos(n_dir), 0.55 * D * np.sin(n_dir)),
        color="tab:green",
        arrowprops=dict(arrowstyle="<|-", color="tab:green", lw=2),
        fontsize=11,
    )
    _frame(ax, D)
    ax.legend(loc="lower right", fontsize=7.5)
