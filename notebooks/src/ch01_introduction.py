# %% [markdown]
# # Chapter 1 — Introduction: the drill the thesis models
#
# Chapter 1 of Kadam, *Static and Dynamic Analysis of Twist Drills Subjected to Cutting Loads*, introduces
# drilling machines (figure 1.1) and the geometry of the twist drill (figure 1.2). Neither figure is a result
# of the thesis: 1.1 is a drawing of two commercial machines taken from reference [1] and is catalogued as
# external (nothing in any chapter models the machine); 1.2 is a drawing of a real drill from reference [2].
#
# Here figure 1.2 is **redrawn from our model**: what chapters 2–4 actually analyse is the fluted body
# idealised as a D × b strip (13 × 2 mm) twisted uniformly with pitch P = 56 mm over the fluted length
# L = 96 mm (sections 2.3–2.4, eq 2.13: the section turns by θ(x) = βx + Φ, β = 2π/P). The figure shows the
# twisted body in 3-D and its cross-section with the fixed axes YY–ZZ, the principal axes UU–VV (UU along
# the lips, the strip's width) and the phase angle Φ, the section's orientation at the fixed end that
# chapter 2 varies. The point geometry of the thesis's figure 1.2 (point angle, chisel edge, lip relief,
# land) is not part of any model in the thesis, so it is not drawn; see `discrepancies/ch01.md`.
#
# The drawing is checked against the model: the second moments and principal direction of the drawn
# outline (computed from the polygon by Green's theorem) must be those of the strip, turned by βx + Φ.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
# The drill, in the thesis's units (section 2.3)
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
diameter_mm = 13.0  # drill diameter D (the strip's width)
web_mm = 2.0  # web thickness b (the strip's thickness)
phase_deg = 30.0  # phase angle Phi drawn (section orientation at the fixed end); chapter 2 sweeps 0-180
elev_deg = 28.0  # 3-D view: elevation
azim_deg = -64.0  # 3-D view: azimuth
n_stations = 241  # stations along the length for the 3-D surface

# %%
from drillcore import runs

run = runs.start("ch01_introduction", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import matplotlib
import matplotlib.patches as mpatches
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from drillcore import plotting, report, section
from drillcore.params import MM, section_inertias, to_deg

plotting.use_style()

drill = run.drill()
phase = math.radians(phase_deg)
n_st = run["n_stations"]  # as checked (an integer)
rec = report.Record(run.stem, run=run)
inertia_source = section_inertias(diameter_mm, web_mm)[2]

D, b, L = drill.diameter, drill.web, drill.length
twist = drill.beta * L  # total turn of the section over L [rad]
helix = math.atan(math.pi * D * abs(drill.beta) / (2 * math.pi)) if drill.twisted else 0.0
Izz_strip, Iyy_strip = drill.strip_inertias()
rec.set("beta_rad_per_m", drill.beta)
rec.set("twist_over_length_deg", to_deg(twist))
rec.set("helix_angle_deg", to_deg(helix))
rec.set("strip_Izz_m4", Izz_strip)
rec.set("strip_Iyy_m4", Iyy_strip)

print(drill.describe())
print(f"{'quantity':<46s} {'value':>12s}  unit   how")
rows = [
    ("twist rate beta = 2 pi / P", drill.beta, "rad/m", "eq 2.13"),
    ("section turn over the fluted length, beta L", to_deg(twist), "deg", "beta L"),
    ("  = turns of the section", twist / (2 * math.pi), "-", "L / P"),
    ("helix angle at the periphery, atan(pi D / P)", to_deg(helix), "deg", "lands on the D cylinder"),
    ("strip Izz = D b^3 / 12 (weak axis)", Izz_strip, "m^4", f"{D / MM:g} x {b / MM:g} mm rectangle"),
    ("strip Iyy = b D^3 / 12 (strong axis)", Iyy_strip, "m^4", f"{D / MM:g} x {b / MM:g} mm rectangle"),
]
if run.compare:  # the thesis's parameters: its stated values
    rows += [
        ("Izz used by the chapters (thesis, sec 2.3)", drill.Izz, "m^4", "stated"),
        ("Iyy used by the chapters (thesis, sec 2.3)", drill.Iyy, "m^4", "stated"),
    ]
else:
    rows += [
        ("Izz used by the chapters", drill.Izz, "m^4", inertia_source),
        ("Iyy used by the chapters", drill.Iyy, "m^4", inertia_source),
    ]
for name, v, unit, how in rows:
    print(f"{name:<46s} {v:12.5g}  {unit:<6s} {how}")

# The thesis gives pitches, never helix angles: the pitches of figs 2.18-2.24 as helix angles of this drill
chapter2_pitches_mm = [32.0, 48.0, 52.0, 56.0, 60.0, 64.0, 80.0]
helix_of = {p: to_deg(math.atan(math.pi * D / (p * MM))) for p in chapter2_pitches_mm}
print("\npitch P [mm]  " + " ".join(f"{p:6.0f}" for p in chapter2_pitches_mm))
print("helix psi [deg]" + " ".join(f"{helix_of[p]:6.2f}" for p in chapter2_pitches_mm))
print(
    f"a 30 deg helix on this diameter needs P = pi D / tan 30 = {math.pi * D / math.tan(math.radians(30)) / MM:.2f} mm"
)
rec.set("helix_angle_deg_for_chapter2_pitches", {f"{p:g}": helix_of[p] for p in chapter2_pitches_mm})


# %% [markdown]
# ### The drawing is the model
# The outline of every drawn section comes from `drillcore.section.strip_section_outline(D, b, θ)`. Its
# second moments about the fixed axes, from the polygon (Green's theorem), must equal the strip's
# (D b³/12, b D³/12) rotated by θ = βx + Φ (eq 2.3), and its principal direction must be θ — two routes to the
# same section. Checked at every station of the 3-D figure.


# %%
def polygon_moments(y, z):
    """(int y^2 dA, int z^2 dA, int y z dA) of a closed polygon (vertices in order), by Green's theorem."""
    y0, z0, y1, z1 = y[:-1], z[:-1], y[1:], z[1:]
    cross = z0 * y1 - z1 * y0
    Iz = np.sum(cross * (y0**2 + y0 * y1 + y1**2)) / 12.0  # about the z axis: int y^2
    Iy = np.sum(cross * (z0**2 + z0 * z1 + z1**2)) / 12.0  # about the y axis: int z^2
    Iyz = np.sum(cross * (z0 * y1 + 2 * z0 * y0 + 2 * z1 * y1 + z1 * y0)) / 24.0
    s = np.sign(np.sum(cross))  # orientation of the vertex order
    return s * Iz, s * Iy, s * Iyz


xs = np.linspace(0.0, L, n_st)
thetas = section.orientation(drill, xs, phase)
worst_I, worst_angle = 0.0, 0.0
for th in thetas:
    y, z = section.strip_section_outline(D, b, th)
    Iz, Iy, Iyz = polygon_moments(y, z)
    Iuu, Ivv, _ = section.rotate_inertia(Izz_strip, Iyy_strip, 0.0, th)
    worst_I = max(worst_I, abs(Iz - Iuu) / Iyy_strip, abs(Iy - Ivv) / Iyy_strip)
    # principal direction of the weak axis (the strip's width, UU) from the polygon's tensor
    ang = 0.5 * math.atan2(2 * Iyz, Iy - Iz)
    worst_angle = max(worst_angle, abs((ang - th + math.pi / 2) % math.pi - math.pi / 2))
assert worst_I < 1e-12 and worst_angle < 1e-12
print(
    f"{n_st} stations: max |polygon moment - rotated strip moment| / Iyy < 1e-12 and "
    f"max principal-angle error < 1e-12 rad (round-off level; exact values in the results record)"
)
rec.set("drawing_moment_error", worst_I)
rec.set("drawing_angle_error_rad", worst_angle)

# %% [markdown]
# ## Figure 1.2 — Twist Drill Geometry
# Left: the fluted body as chapters 2–4 model it, the D × b strip twisted at pitch P over L (shank clamped
# at x = 0, the cutting load F at the tip x = L in the fixed direction −Y). The two long edges are the lands on
# the D cylinder (helix angle ψ = atan(πD/P)); sections are outlined at the root, every quarter pitch and the
# tip. Right: the cross-section at the fixed end with the fixed axes YY–ZZ, the principal axes UU (along the
# lips) and VV turned by the phase angle Φ, and the tip section (turned by βL + Φ) for comparison.
# Parameters: D, b, P, L and Φ of the parameters cell (thesis values, Φ = 30° so the angle can be seen).

# %%
fig, axes = plotting.figure(
    "1.2",
    ncols=2,
    figsize=(11.0, 5.0),
    gridspec_kw={"width_ratios": [1.9, 1.0]},
    note=f"model geometry: {D / MM:g} × {b / MM:g} mm strip, P = {drill.pitch / MM:g} mm, "
    f"L = {L / MM:g} mm, Φ = {phase_deg:g}°",
)
axes[0].remove()
ax3 = fig.add_subplot(1, 2, 1, projection="3d")
ax2 = axes[1]


def nice_step(x):
    """The 1-2-5 number nearest to ``x`` (in ratio): the tick spacing of the drawing."""
    base = 10.0 ** math.floor(math.log10(x))
    return min((c * base for c in (1, 2, 5, 10)), key=lambda v: abs(math.log(v / x)))


# --- 3-D body: the four faces of the twisted strip, from the section outline at each station,
# in one collection so matplotlib sorts all faces by depth together; shaded by a fixed light.
Y = np.empty((5, n_st))
Z = np.empty((5, n_st))
for j, th in enumerate(thetas):
    Y[:, j], Z[:, j] = section.strip_section_outline(D, b, th)
Xmm, Ymm, Zmm = xs / MM, Y / MM, Z / MM
quads, normals = [], []
for k in range(4):
    for j in range(n_st - 1):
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
# the lands (long edges of the strip, u = +/- D/2): helices on the D cylinder
for sgn in (1.0, -1.0):
    ax3.plot(Xmm, sgn * (D / 2) * np.cos(thetas) / MM, sgn * (D / 2) * np.sin(thetas) / MM, color="k", lw=0.7)
# section outlines at the root, every quarter pitch and the tip
marks = np.arange(0.0, L + 1e-12, abs(drill.pitch) / 4) if drill.twisted else np.array([0.0])
marks = np.unique(np.append(marks, L))
for xm in marks:
    yo, zo = section.strip_section_outline(D, b, section.orientation(drill, xm, phase))
    ax3.plot(np.full_like(yo, xm / MM), zo / MM, yo / MM, color="tab:red" if xm == 0 else "0.2", lw=1.0)
# clamp and load
ax3.plot([0, 0], [-0.75 * D / MM, 0.75 * D / MM], [0, 0], color="0.4", lw=3, solid_capstyle="butt")
ax3.plot([L / MM, L / MM], [0, 0], [1.1 * D / MM, 0.12 * D / MM], color="tab:green", lw=1.8)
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
ax3.view_init(elev=elev_deg, azim=azim_deg)
for artist in ax3.lines + ax3.texts + [body]:
    artist.set_clip_on(False)  # the zoomed 3-D box reaches past the axes rectangle
    artist.set_in_layout(False)
ax3.set_title(
    f"twisted fluted body: {twist / (2 * math.pi):.2f} turns over L, helix angle ψ = {to_deg(helix):.1f}°", fontsize=8.5
)

# --- cross-section at the fixed end
Dm, bm = D / MM, b / MM
ax2.add_patch(mpatches.Circle((0, 0), Dm / 2, fill=False, ls=":", color="0.5"))
yt, zt = section.strip_section_outline(Dm, bm, section.orientation(drill, L, phase))
ax2.fill(
    zt,
    yt,
    color="0.85",
    ec="0.55",
    lw=0.8,
    ls="--",
    label=f"tip section, θ = βL + Φ = {to_deg(twist + phase) % 360:.0f}° (mod 360°)",
)
y0, z0 = section.strip_section_outline(Dm, bm, phase)
ax2.fill(z0, y0, color="tab:blue", alpha=0.45, ec="tab:blue", lw=1.2, label="root section (x = 0)")


def axis_pair(angle, length, labels, color, ls):
    for a, lab in ((angle, labels[0]), (angle + math.pi / 2, labels[1])):
        dz, dy = length * math.cos(a), length * math.sin(a)
        ax2.annotate("", xy=(dz, dy), xytext=(-dz, -dy), arrowprops=dict(arrowstyle="->", color=color, lw=1.1, ls=ls))
        ax2.text(1.1 * dz, 1.1 * dy, lab, color=color, ha="center", va="center")


axis_pair(0.0, 0.66 * Dm, ("Z", "Y"), "k", "-")
axis_pair(phase, 0.56 * Dm, ("U", "V"), "tab:red", "--")
arc = np.linspace(0.0, phase, 40)
ax2.plot(0.33 * Dm * np.cos(arc), 0.33 * Dm * np.sin(arc), color="tab:red", lw=1.0)
ax2.text(0.38 * Dm * math.cos(phase / 2), 0.38 * Dm * math.sin(phase / 2), "Φ", color="tab:red", ha="left", va="center")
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
plotting.save(fig)

# %% [markdown]
# ## Figure 1.1 — Schematic diagram of a Bench Press and Radial Arm Drilling Machine
# External: drawings of two commercial drilling machines taken from reference [1]. No chapter models the
# machine (the spindle and the workpiece enter only as the clamped shank and the hole wall), so there is
# nothing to compute; the catalogue records it with that reason (`drillcore/data/external_figures.tsv`).

# %%
from drillcore import catalogue

e = catalogue.by_number()["1.1"]
print(f"figure {e.number} ({e.kind}): {e.caption}\n  reason: {e.reason}\n  instead: {e.instead}")

# %% [markdown]
# ## Results record

# %%
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
