# %% [markdown]
# # Chapter 2 — Static bending characteristics of twist drills
#
# Reproduces every figure of chapter 2 of Kadam, *Static and Dynamic Analysis of Twist Drills
# Subjected to Cutting Loads*, from its equations, and checks every chapter-2 number the text states.
#
# **Model** (thesis sections 2.2–2.4). The drill is a D × b steel strip twisted uniformly with pitch P,
# clamped at the shank (x = 0) and loaded at the tip (x = L) by a force F in a fixed direction. Its
# section inertia against that load is (eq 2.14, with the phase Φ = the section's orientation at the root)
#
# $$I_{zz}(x) = I_{zz}\cos^2(\beta x + \Phi) + I_{yy}\sin^2(\beta x + \Phi),\qquad \beta = 2\pi/P \quad\text{(eq 2.13)},$$
#
# and the bending equation (eq 2.15) is $y'' = -F(L-x)/(E\,I_{zz}(x))$ (a downward load gives a negative
# deflection, as the thesis prints it). It is solved two independent ways — Gauss–Legendre quadrature of
# the curvature, and `scipy.integrate.solve_bvp` on the cantilever boundary-value problem of eq 2.16 —
# which must agree to 1e-6. All physics lives in `drillcore.section` and `drillcore.static`; this
# notebook sets parameters, calls them, plots, saves, and checks.
#
# Run headless with other parameters, e.g.
# `papermill -k python3 notebooks/ch02_static_bending.ipynb out.ipynb -p pitch_mm 64 -p phase_deg 30 -p length_mm 120`;
# comparisons with the thesis apply only at the thesis's own values and say so when skipped.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
# The drill, in the thesis's units (section 2.3)
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
phase_deg = 0.0  # phase angle Phi: section orientation at the fixed end
diameter_mm = 13.0  # drill diameter D
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
force_N = 1.0  # tip load (positive: downward)

# %%
from drillcore import runs

run = runs.start("ch02_static_bending", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import matplotlib
import numpy as np

from drillcore import plotting, report, section, static, thesis
from drillcore.params import MM, section_inertias, to_deg

plotting.use_style()
np.set_printoptions(precision=5)

drill = run.drill()
phase = np.radians(phase_deg)
F = float(force_N)
strip = drill.replace(pitch=math.inf)  # the same section, untwisted
at_thesis = run.compare  # thesis comparisons apply only at the thesis's parameters
rec = report.Record(run.stem, run=run)
inertia_source = section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]

print(f"{'parameter':<14s} {'value':>12s}  source / reasoning")
for name, val, why in (
    ("length_mm", length_mm, "fluted length L (section 2.3); the shank is a rigid fixed end"),
    ("pitch_mm", pitch_mm, "flute pitch P (section 2.3); beta = 2 pi / P (eq 2.13)"),
    ("phase_deg", phase_deg, "section orientation at the root relative to the load (eq 2.14 with Phi)"),
    ("diameter_mm", diameter_mm, "D: the schematics, and the strip inertias when Izz_m4/Iyy_m4 are None"),
    ("web_mm", web_mm, "b: the schematics, and the strip inertias when Izz_m4/Iyy_m4 are None"),
    ("E_GPa", E_GPa, "steel (section 2.3)"),
    ("Izz_m4", drill.Izz, f"weak principal second moment: {inertia_source}"),
    ("Iyy_m4", drill.Iyy, f"strong principal second moment: {inertia_source}"),
    ("force_N", force_N, "tip load, positive downward (section 2.3: 1 N)"),
):
    print(f"{name:<14s} {val:12.5g}  {why}")
print(drill.describe())
print(f"beta = 2 pi / P = {drill.beta:.4f} rad/m;  F = {F:.3f} N")
Izz_rect, Iyy_rect = drill.strip_inertias()
print(
    f"for reference, a full {diameter_mm:.1f} x {web_mm:.1f} mm rectangle has Izz = {Izz_rect:.4e}, "
    f"Iyy = {Iyy_rect:.4e} m^4 (the thesis states 8.0e-12 and 357e-12 m^4 for its 13 x 2 mm drill)"
)

# %% [markdown]
# ### The drill of the parameters cell
# Tip deflection at `phase_deg` by both routes, and their agreement (required: 1e-6 relative).

# %%
tip_quad = static.tip_deflection(drill, phase, F, method="quad")
tip_bvp = static.tip_deflection(drill, phase, F, method="bvp")
static.check_small_deflection(tip_quad, drill.length)  # warns beyond 10 % of L (linear theory)
rec.set("tip_deflection_m", tip_quad)
rec.set("tip_deflection_bvp_m", tip_bvp)
rec.set("lateral_stiffness_N_per_m", F / abs(tip_quad))
print(
    f"tip deflection at phase {phase_deg:.1f} deg: quadrature {report.fmt(tip_quad, 7)} m, "
    f"solve_bvp {report.fmt(tip_bvp, 7)} m; routes agree to 1e-7: {abs(tip_bvp - tip_quad) <= 1e-7 * abs(tip_quad)}"
)
print(f"lateral stiffness F/|delta| = {F / abs(tip_quad) / 1e3:.4f} N/mm")
assert abs(tip_bvp - tip_quad) <= 1e-6 * abs(tip_quad)

# %% [markdown]
# **Convergence under refinement.** Quadrature: the tip deflection as the Gauss–Legendre panels and order grow
# (the default is panels no longer than the analytic strip of 1/I_zz, order 16). BVP: as solve_bvp's
# collocation tolerance tightens. Each column is the relative change against the finest quadrature.

# %%
finest = static.tip_deflection_quadrature(
    drill, phase, F, n_panels=8 * static.panel_count(drill, 0.0, drill.length), order=32
)
print(f"{'panels':>7s} {'order':>6s} {'rel. change':>12s}")
for n_p, order in ((1, 4), (2, 8), (4, 8), (8, 16), (static.panel_count(drill, 0.0, drill.length), 16)):
    q = static.tip_deflection_quadrature(drill, phase, F, n_panels=n_p, order=order)
    err = abs(q - finest) / abs(finest)
    print(f"{n_p:7d} {order:6d} {max(err, 1e-15):12.0e}")
print(f"{'BVP tol':>9s} {'rel. change':>12s}")
for tol in (1e-4, 1e-6, 1e-8, 1e-10):
    err = abs(static.tip_deflection_bvp(drill, phase, F, tol=tol) - finest) / abs(finest)
    print(f"{tol:9.0e} {max(err, 1e-15):12.0e}")

# %% [markdown]
# ## Section 2.2 — moment of inertia of fluted sections (eqs 2.1–2.8)
#
# Eq 2.3 (rotated tensor, written out) and eq 2.4 (the matrix product RᵀIR) are two routes to the same
# tensor; the general n-flute sum (eqs 2.5–2.7) is checked against the closed forms of eq 2.8 for 2, 3 and 4
# flutes. Sector inertias here are the parameters' Izz, Iyy (any values would do).

# %%
th = np.radians(37.0)
Iuu, Ivv, Iuv = section.rotate_inertia(drill.Izz, drill.Iyy, 0.3 * drill.Izz, th)
M = section.rotate_inertia_matrix(section.inertia_matrix(drill.Izz, drill.Iyy, 0.3 * drill.Izz), th)
scale = drill.Izz + drill.Iyy
print(
    f"eq 2.3 and eq 2.4 at theta = 37 deg agree to 1e-14 of Izz + Iyy: "
    f"{np.abs(M - [[Iuu, Iuv], [Iuv, Ivv]]).max() <= 1e-14 * scale}"
)
print(
    f"{'flutes':>6s} {'Iuu (sum, eq 2.7)':>18s} {'Ivv (sum)':>12s} {'|Iuv| (sum)':>12s} {'Iuu (eq 2.8)':>13s} {'Ivv (eq 2.8)':>13s}"
)
for n in (2, 3, 4):
    S = section.fluted_inertia(n, drill.Izz, drill.Iyy)
    C = section.fluted_inertia_closed_form(n, drill.Izz, drill.Iyy)
    assert np.allclose(S, C, rtol=1e-12, atol=1e-14 * scale)
    iuv = "< 1e-14 tr" if abs(S[0, 1]) <= 1e-14 * scale else f"{abs(S[0, 1]):.3e}"
    print(f"{n:6d} {S[0, 0]:18.5e} {S[1, 1]:12.5e} {iuv:>12s} {C[0, 0]:13.5e} {C[1, 1]:13.5e}")
rec.set("fluted_inertia_2_3_4", {n: section.fluted_inertia(n, drill.Izz, drill.Iyy).tolist() for n in (2, 3, 4)})

# %% [markdown]
# ## Figure 2.1 — Schematic of Twist Drill Cross-section
# Redrawn from the model's geometry: the D × b strip that idealises the two-fluted section, the fixed
# YY–ZZ axes (inertial frame) and the UU–VV axes turned by θ (twisted frame, UU along the lips).


# %%
def draw_axes(ax, angle, length, label_u, label_v, color, ls="-"):
    for a, lab in ((angle, label_u), (angle + np.pi / 2, label_v)):
        dz, dy = length * np.cos(a), length * np.sin(a)
        ax.annotate("", xy=(dz, dy), xytext=(-dz, -dy), arrowprops=dict(arrowstyle="->", color=color, lw=1.1, ls=ls))
        ax.text(1.08 * dz, 1.08 * dy, lab, color=color, ha="center", va="center")


def draw_section(ax, theta, show_load=False, title="", show_uv=True):
    D, b = drill.diameter / MM, drill.web / MM
    ax.add_patch(matplotlib.patches.Circle((0, 0), D / 2, fill=False, ls=":", color="0.5"))
    y, z = section.strip_section_outline(D, b, theta)
    ax.fill(z, y, color="tab:blue", alpha=0.35, lw=1.2, ec="tab:blue")
    draw_axes(ax, 0.0, 0.62 * D, "Z", "Y", "k")
    if theta and show_uv:
        draw_axes(ax, theta, 0.52 * D, "U", "V", "tab:red", ls="--")
        arc = np.linspace(0, theta, 30)
        ax.plot(0.3 * D * np.cos(arc), 0.3 * D * np.sin(arc), color="tab:red", lw=1)
        ax.text(0.34 * D * np.cos(theta / 2), 0.34 * D * np.sin(theta / 2), "θ", color="tab:red")
    if show_load:  # the tip load, downward through the centre
        ax.annotate("", xy=(0, 0), xytext=(0, 0.55 * D), arrowprops=dict(arrowstyle="-|>", color="tab:green", lw=2))
        ax.text(0.12 * D, 0.62 * D, "F", color="tab:green", fontsize=11, ha="left", va="center")
    ax.set_aspect("equal")
    ax.set_xlim(-0.75 * D, 0.75 * D)
    ax.set_ylim(-0.75 * D, 0.75 * D)
    ax.set_xlabel("z [mm]")
    ax.set_ylabel("y [mm]")
    if title:
        ax.set_title(title)


def section_schematic(number, theta, show_load=False, note=""):
    fig, ax = plotting.figure(number, note=note, figsize=(5.2, 5.0))
    draw_section(ax, theta, show_load)
    return fig


fig = section_schematic("2.1", np.radians(30.0), note="strip D × b; UU–VV turned by θ from YY–ZZ")
plotting.save(fig)

# %% [markdown]
# ## Figure 2.2 — Schematic of Beam Cross-section and Axes System
# The untwisted strip of section 2.3 with its axes of symmetry; the load normal to the width bends it
# about ZZ (I = Izz), the load parallel to the width about YY (I = Iyy).

# %%
fig, axs = plotting.figure("2.2", ncols=2, figsize=(9.0, 4.8))
draw_section(axs[0], 0.0, show_load=True, show_uv=False, title="placed horizontally: load normal to the width, I = Izz")
draw_section(
    axs[1], np.pi / 2, show_load=True, show_uv=False, title="placed vertically: load parallel to the width, I = Iyy"
)
plotting.save(fig)

# %% [markdown]
# ## Figure 2.3 — Schematic of Twist Drill Cross-section and Axes System
# A section at station x of the twisted drill: turned by βx + Φ from the root orientation, with the load
# in the fixed vertical direction.

# %%
x_demo = 0.2 * drill.length
fig = section_schematic(
    "2.3",
    section.orientation(drill, x_demo, phase) % np.pi,
    show_load=True,
    note=f"section at x = {x_demo / MM:.1f} mm: θ = βx + Φ",
)
plotting.save(fig)

# %% [markdown]
# ## Section 2.3 — uniform cantilever (eq 2.9) and the two untwisted strips
# δ = F L³/(3EI) for the strip with the load normal to its width (I = Izz) and parallel to it (I = Iyy).
# The model with an infinite pitch must reproduce eq 2.9 — the thesis's own validation (section 2.5).

# %%
d_h_formula = static.cantilever_tip_deflection(F, drill.length, drill.E, drill.Izz)
d_v_formula = static.cantilever_tip_deflection(F, drill.length, drill.E, drill.Iyy)
d_h_model = static.tip_deflection(strip, 0.0, F)
d_v_model = static.tip_deflection(strip, np.pi / 2, F)
print(f"horizontal strip (I = Izz): eq 2.9 {report.fmt(d_h_formula, 8)} m, model {report.fmt(d_h_model, 8)} m")
print(f"vertical strip   (I = Iyy): eq 2.9 {report.fmt(d_v_formula, 8)} m, model {report.fmt(d_v_model, 8)} m")
rec.check("2.3a", d_h_formula, 1e-4, label="2.3a  untwisted strip, I = Izz", unit="m", applies=at_thesis)
rec.check("2.3b", d_v_formula, 1e-4, label="2.3b  untwisted strip, I = Iyy", unit="m", applies=at_thesis)


# %%
def curve_figure(number, d, ph, quantity="deflection", compare_strips=False, note="", overlay=None):
    """One deflection/slope/curvature figure: quadrature line, solve_bvp markers, optional strips."""
    fig, ax = plotting.figure(number, note=note)
    c = static.deflection_curve(d, ph, F, n=241)
    cb = static.deflection_curve(d, ph, F, n=25, method="bvp")
    scale = {"deflection": 1 / MM, "slope": 1.0, "curvature": 1.0}[quantity]
    unit = {"deflection": "deflection y [mm]", "slope": "slope dy/dx [-]", "curvature": "curvature d²y/dx² [1/m]"}[
        quantity
    ]
    if quantity == "deflection" and np.abs(c.deflection).max() / MM < 0.01:  # µm-size: no "1e-3" offset above mm
        scale, unit = 1e6, "deflection y [µm]"
    ax.plot(
        c.x / MM,
        getattr(c, quantity) * scale,
        color="tab:blue",
        label=("twist drill" if d.twisted else "strip") + " — quadrature",
    )
    ax.plot(
        cb.x / MM, getattr(cb, quantity) * scale, "o", mfc="none", color="tab:orange", ms=5, label="solve_bvp (eq 2.16)"
    )
    if compare_strips:
        for p, lab, col in (
            (0.0, "strip, I = Izz (horizontal)", "0.55"),
            (np.pi / 2, "strip, I = Iyy (vertical)", "0.3"),
        ):
            s = static.deflection_curve(d.replace(pitch=math.inf), p, F, n=241)
            ax.plot(s.x / MM, getattr(s, quantity) * scale, ls="--", color=col, lw=1, label=lab)
        lo = getattr(c, quantity).min() * scale
        ax.set_ylim(1.6 * lo, -0.1 * lo)
    if overlay is not None:  # the vertical strip, for comparison (figs 2.15, 2.17)
        o = static.deflection_curve(overlay, np.pi / 2, F, n=241)
        ax.plot(o.x / MM, getattr(o, quantity) * scale, ls="--", color="0.3", lw=1, label="strip placed vertically")
    if d.twisted:
        for k in range(1, int(d.length / (abs(d.pitch) / 2)) + 1):
            ax.axvline(k * abs(d.pitch) / 2 / MM, color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("distance from the fixed end x [mm]")
    ax.set_ylabel(unit)
    ax.legend(loc="best")
    return fig, c


# %% [markdown]
# ## Figure 2.4 — Deflection Curves for Rectangular Strip Placed Vertically
# Load parallel to the width (I = Iyy), L from the parameters. The closed form y = −F x²(3L − x)/(6EI) is
# drawn as a third route.


# %%
def strip_figure(number, d, ph, I):
    fig, c = curve_figure(number, d, ph, note=f"L = {d.length / MM:.0f} mm, I = {I:.3e} m^4")
    x = c.x
    fig.axes[0].plot(
        x / MM,
        static.uniform_cantilever_curve(F, x, d.length, d.E, I) / MM,
        ":",
        color="k",
        lw=1,
        label="closed form F x²(3L−x)/6EI",
    )
    fig.axes[0].legend(loc="best")
    plotting.save(fig)
    return c


c = strip_figure("2.4", strip, np.pi / 2, drill.Iyy)
print(f"tip deflection {report.fmt(c.tip)} m = {c.tip / MM:.7f} mm")
rec.check(
    "fig2.4", c.tip, 1e-4, number_id="2.3b", label="fig 2.4  strip placed vertically", unit="m", applies=at_thesis
)

# %% [markdown]
# ## Figure 2.5 — Deflection Curves for Rectangular Strip Placed Horizontally
# Load normal to the width (I = Izz).

# %%
c = strip_figure("2.5", strip, 0.0, drill.Izz)
print(f"tip deflection {report.fmt(c.tip)} m = {c.tip / MM:.6f} mm")
rec.check(
    "fig2.5", c.tip, 1e-4, number_id="2.3a", label="fig 2.5  strip placed horizontally", unit="m", applies=at_thesis
)

# %% [markdown]
# ## Figures 2.6–2.10 — Deflection Curves for Twist Drill (Φ = 0, 45, 90, 135, 180 degree)
# The twisted drill of the parameters cell at the five phases of the thesis, with the two untwisted strips
# (dashed) for comparison: the twist drill deflects more than the strip loaded along its width and less than
# the strip loaded across it (section 2.5). Vertical lines mark multiples of half a pitch.

# %%
for number, ph_deg in (("2.6", 0), ("2.7", 45), ("2.8", 90), ("2.9", 135), ("2.10", 180)):
    fig, c = curve_figure(
        number,
        drill,
        np.radians(ph_deg),
        compare_strips=True,
        note=f"L = {drill.length / MM:.0f} mm, P = {drill.pitch / MM:.0f} mm, Φ = {ph_deg} deg",
    )
    plotting.save(fig)
    rec.check(
        f"fig{number}",
        c.tip,
        1e-4,
        label=f"fig {number:<5s} twist drill, Phi = {ph_deg:3d} deg",
        unit="m",
        applies=at_thesis,
    )

# %% [markdown]
# ## Figure 2.11 — Area Moment of Inertia Variations along the Length of Twist Drill
# I_zz(x) over one pitch (eq 2.14, Φ from the parameters): two cosine periods per pitch, since a
# two-fluted section repeats every half turn.

# %%
fig, ax = plotting.figure("2.11", note=f"P = {drill.pitch / MM:.0f} mm, Φ = {phase_deg:.0f} deg")
xp = np.linspace(0, abs(drill.pitch) if drill.twisted else drill.length, 400)
ax.plot(xp / MM, section.Izz_along(drill, xp, phase) * 1e12, label="I_zz(x)")
ax.plot(xp / MM, section.Iyy_along(drill, xp, phase) * 1e12, "--", label="I_yy(x)")
ax.set_xlabel("x [mm]")
ax.set_ylabel("second moment of area [10⁻¹² m⁴]")
ax.legend()
plotting.save(fig)

# %% [markdown]
# ## Figures 2.12–2.17 — the drill two pitches long (L = 2P), against the vertical strip
# Deflection, slope and curvature of the twist drill (Φ = 0) and of the strip placed vertically, L = 2P
# (112 mm for the thesis drill). The slope pattern repeats every half pitch and the curvature peaks at
# multiples of half a pitch (where the weak axis faces the load), as section 2.5 describes.

# %%
long_drill = drill.replace(length=2 * abs(drill.pitch)) if drill.twisted else drill
long_strip = long_drill.replace(pitch=math.inf)
note_d = f"L = 2P = {long_drill.length / MM:.0f} mm, Φ = 0"
note_s = f"L = {long_drill.length / MM:.0f} mm, I = Iyy"
fig, c12 = curve_figure("2.12", long_drill, 0.0, note=note_d)
plotting.save(fig)
rec.check("fig2.12", c12.tip, 1e-4, label="fig 2.12 twist drill, L = 2P, Phi = 0", unit="m", applies=at_thesis)
fig, c13 = curve_figure("2.13", long_strip, np.pi / 2, note=note_s)
plotting.save(fig)
rec.check("fig2.13", c13.tip, 1e-4, label="fig 2.13 strip placed vertically, L = 2P", unit="m", applies=at_thesis)
for number, d, ph, q, note, over in (
    ("2.14", long_strip, np.pi / 2, "slope", note_s, None),
    ("2.15", long_drill, 0.0, "slope", note_d, long_strip),
    ("2.16", long_strip, np.pi / 2, "curvature", note_s, None),
    ("2.17", long_drill, 0.0, "curvature", note_d, long_strip),
):
    fig, _ = curve_figure(number, d, ph, quantity=q, note=note, overlay=over)
    plotting.save(fig)

# %% [markdown]
# ## Figures 2.18–2.24 — End Deflection Variation with Phase Angle (P = 80, 64, 60, 56, 52, 48, 32 mm)
# Tip deflection against Φ over 0–180° at the parameters' length, one figure per pitch, quadrature line with
# solve_bvp markers. The phases of the largest and smallest |deflection| are located by a bounded search.
#
# **The thesis's claim** (section 2.5): the deflection is largest "around Φ = 72°" and smallest "around
# Φ = 112°" (circled points of figure 2.18, P = 80 mm). We locate the extremes under the phase convention that
# reproduces figures 2.6–2.10 to five digits, and test the claim as stated and under one hypothesis: that the
# thesis read figure 2.18 with Φ measured from the other principal axis (a 90° shift). The thesis reads the
# angles off a plotted curve ("around"), so we allow ±5° a priori. Both are marked on figure 2.18; the
# table below and the discrepancy log give the numbers.

# %%
pitches_mm = {"2.18": 80, "2.19": 64, "2.20": 60, "2.21": 56, "2.22": 52, "2.23": 48, "2.24": 32}
phase_grid = np.linspace(0.0, np.pi, 181)
extremes = {}
for number, p_mm in pitches_mm.items():
    d = drill.replace(pitch=math.copysign(p_mm, drill.pitch) * MM)  # keep the parameters' hand of twist
    tips = static.tip_deflection_vs_phase(d, phase_grid, F)
    p_max, p_min, d_max, d_min = static.phase_extremes(d, F)
    extremes[p_mm] = (to_deg(p_max), to_deg(p_min), d_max, d_min)
    fig, ax = plotting.figure(number, note=f"L = {d.length / MM:.0f} mm, P = {p_mm} mm")
    ax.plot(to_deg(phase_grid), tips / MM, label="quadrature")
    ph_b = np.radians(np.arange(0, 181, 15))
    ax.plot(
        to_deg(ph_b),
        [static.tip_deflection(d, p, F, method="bvp") / MM for p in ph_b],
        "o",
        mfc="none",
        ms=5,
        color="tab:orange",
        label="solve_bvp",
    )
    ax.plot(to_deg(p_max), d_max / MM, "v", color="tab:red", ms=8, label=f"largest |δ| at Φ = {to_deg(p_max):.1f}°")
    ax.plot(to_deg(p_min), d_min / MM, "^", color="tab:green", ms=8, label=f"smallest |δ| at Φ = {to_deg(p_min):.1f}°")
    if number == "2.18":
        for a, lab in ((72, "thesis: largest near 72°"), (112, "thesis: smallest near 112°")):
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
    plotting.save(fig)

print(
    f"{'P [mm]':>6s} {'Phi(max|d|)':>12s} {'Phi(min|d|)':>12s} {'max |d| [mm]':>13s} {'min |d| [mm]':>13s} {'ratio':>6s}"
)
for p_mm, (a, b_, dmax, dmin) in extremes.items():
    print(f"{p_mm:6d} {a:12.2f} {b_:12.2f} {abs(dmax) / MM:13.6f} {abs(dmin) / MM:13.6f} {dmax / dmin:6.3f}")
rec.set("phase_extremes_deg", {str(p): [a, b_] for p, (a, b_, _, _) in extremes.items()})
rec.set("phase_extreme_deflections_m", {str(p): [dmax, dmin] for p, (_, _, dmax, dmin) in extremes.items()})
a80, b80 = extremes[80][:2]
for key, ours, idx, lab in (
    ("2.5-phase-max", a80, 0, "P = 80: phase of largest deflection [deg]"),
    ("2.5-phase-min", b80, 1, "P = 80: phase of smallest deflection [deg]"),
    ("2.5-phase-max-shifted", (a80 - 90) % 180, 0, "  same, Phi from the other axis (-90 deg)"),
    ("2.5-phase-min-shifted", (b80 + 90) % 180, 1, "  same, Phi from the other axis (+90 deg)"),
):
    rec.check(
        key,
        ours,
        0.0,
        ref=thesis.value("2.5-phase", idx),
        number_id="2.5-phase",
        label=lab,
        unit="deg",
        applies=at_thesis,
        digits=4,
        atol=5.0,
    )
if at_thesis:
    print(
        f"at the thesis's angles: delta(72 deg) = {report.fmt(static.tip_deflection(drill.replace(pitch=80 * MM), np.radians(72), F))} m, "
        f"delta(112 deg) = {report.fmt(static.tip_deflection(drill.replace(pitch=80 * MM), np.radians(112), F))} m; "
        f"beta L mod 180 deg for L = 96, P = 80 mm: {to_deg((drill.replace(pitch=80 * MM).beta * drill.length) % np.pi):.3f} deg"
    )
print(
    "The range of the end deflection grows with the pitch (section 2.5):",
    all(np.diff([extremes[p][2] / extremes[p][3] for p in sorted(extremes)]) > 0),
)

# %% [markdown]
# ## Eq 2.17 — the constant G
# Differentiating eq 2.15 gives $d/dx[(L-x)/I_{zz}] = -[I_{zz} + (L-x)\,I'_{zz}]/I_{zz}^2$ with
# $I'_{zz} = \beta(I_{yy}-I_{zz})\sin 2\beta x$ (eq 3.4), so the thesis's "numerical constant from Maple" is
# G = β (I_yy − I_zz) = 2π (I_yy − I_zz)/P, entering with a minus sign. We compute it for the seven pitches and
# integrate eq 2.17 as printed (+G) and with the derived sign (−G).

# %%
G_thesis = {32: 1, 48: 2, 56: 4, 52: 3, 60: 5, 64: 6, 80: 7}  # position of each pitch's value in numbers.tsv
for p_mm in sorted(G_thesis):
    G = static.eq217_G(drill.replace(pitch=p_mm * MM))
    ref = 0.5 * thesis.value("2.17-G", G_thesis[p_mm]) * 1e-7
    rec.check(
        f"2.17-G-P{p_mm}",
        G,
        1e-6,
        ref=ref,
        number_id="2.17-G",
        label=f"G of eq 2.17, P = {p_mm} mm",
        unit="m^3",
        applies=at_thesis,
        digits=8,
    )
d_plus = static.eq217_tip_deflection(drill, 0.0, F, G_sign=+1.0)
d_minus = static.eq217_tip_deflection(drill, 0.0, F, G_sign=-1.0)
rec.set("eq217_tip_printed_sign_m", d_plus)
rec.set("eq217_tip_derived_sign_m", d_minus)
print(
    f"eq 2.17 integrated with +G (as printed): tip {report.fmt(d_plus)} m;  with -G (derived): {report.fmt(d_minus)} m;"
    f"  eq 2.15 directly: {report.fmt(static.tip_deflection(drill, 0.0, F))} m"
)

# %% [markdown]
# ## Figure 2.25 — Schematic of Cross-section at Drill Tip
# The root section (fixed, reference for the phase, horizontal) and the tip section turned by βL from it; the
# cutting force acts normal to the lips, i.e. normal to the tip section's long axis.

# %%
fig, ax = plotting.figure(
    "2.25",
    note=f"L = {drill.length / MM:.0f} mm, P = {drill.pitch / MM:.0f} mm: "
    f"tip turned by βL = {to_deg(drill.beta * drill.length):.1f}°",
    figsize=(5.2, 5.0),
)
D, b = drill.diameter / MM, drill.web / MM
turn = (drill.beta * drill.length) % np.pi
for th_, col, lab in ((0.0, "0.45", "root section (reference)"), (turn, "tab:blue", "tip section (cutting lips)")):
    y, z = section.strip_section_outline(D, b, th_)
    ax.fill(z, y, color=col, alpha=0.35, ec=col, label=lab)
ax.add_patch(matplotlib.patches.Circle((0, 0), D / 2, fill=False, ls=":", color="0.5"))
arc = np.linspace(0, turn, 40)
ax.plot(0.35 * D * np.cos(arc), 0.35 * D * np.sin(arc), color="tab:red")
ax.text(0.4 * D * np.cos(turn / 2), 0.4 * D * np.sin(turn / 2), f"Φ = {to_deg(turn):.0f}°", color="tab:red")
n_dir = turn + np.pi / 2
ax.annotate(
    "F",
    xy=(0, 0),
    xytext=(0.55 * D * np.cos(n_dir), 0.55 * D * np.sin(n_dir)),
    color="tab:green",
    arrowprops=dict(arrowstyle="<|-", color="tab:green", lw=2),
    fontsize=11,
)
ax.set_aspect("equal")
ax.set_xlim(-0.75 * D, 0.75 * D)
ax.set_ylim(-0.75 * D, 0.75 * D)
ax.set_xlabel("z [mm]")
ax.set_ylabel("y [mm]")
ax.legend(loc="lower right", fontsize=7.5)
plotting.save(fig)

# %% [markdown]
# ## Figures 2.26, 2.27 — the characteristic phase angle and the characteristic end-deflection curve
#
# Section 2.6: regrinding shortens the drill, so each length has its own phase between the tip (where the
# force acts normal to the lips) and the root. Three readings of the "characteristic phase angle"
# (`drillcore.static.characteristic_phase`):
#
# | reading | Φ_c(L) | transition zones near P/2 and P? |
# |---|---|---|
# | **thesis** | (βL) mod 180° — the tip's turn from the root used as the root phase | yes: reproduces section 2.6 |
# | acute | the acute angle between tip and root axes, min(Φ, 180° − Φ) | one cusp at P/2, P |
# | physical | (−βL) mod 180°: the load is fixed to the tip section, so the root sits at −βL | none |
#
# Under the physical reading the tip deflection is $\int_0^L s^2/(E I_{zz}(\beta s))\,ds$ with s measured
# from the tip, and $d|\delta|/dL = L^2/(E I_{zz}(\beta L)) > 0$: the deflection **grows monotonically with L**
# and a shorter drill is always stiffer. The "critical drill lengths" of section 2.6 come from the thesis
# reading: with the root at +βL the tip section ends up turned 2βL from the load, so the load is no longer
# normal to the lips (equivalently, the twist is taken with the opposite hand). We draw the thesis reading
# (to reproduce the figures) with the other two beside it, and log it.


# %%
def fig226():
    fig, axs = plotting.figure("2.26", note=f"P = {drill.pitch / MM:.6g} mm", nrows=3, sharex=True, figsize=(6.4, 6.4))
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
    plotting.save(fig)


fig226() if drill.twisted else print("figure 2.26 needs a twisted drill")

# %%
P_abs = abs(drill.pitch)
Ls = np.linspace(0.2 * MM, 1.15 * P_abs, 1200) if drill.twisted else np.linspace(1 * MM, drill.length, 200)
char = {dfn: static.characteristic_tip_deflection(drill, Ls, dfn, F) for dfn in static.CHARACTERISTIC_DEFINITIONS}
fig, ax = plotting.figure("2.27", note=f"P = {P_abs / MM:.6g} mm; the thesis plots 0–P (shaded)")
UM = 1e-6
for dfn, style in (("thesis", "-"), ("acute", "--"), ("physical", ":")):
    ax.plot(Ls / MM, np.abs(char[dfn]) / UM, style, label=f"{dfn} reading")
ax.plot(
    Ls / MM,
    np.abs(static.cantilever_tip_deflection(F, Ls, drill.E, drill.Iyy)) / UM,
    color="0.6",
    lw=0.8,
    label="untwisted strip, I = Iyy",
)
if drill.twisted:
    xmx, ymx, xmn, ymn = static.critical_lengths(drill, Ls, "thesis", F)
else:
    xmx = ymx = xmn = ymn = np.array([])
ax.plot(xmx / MM, ymx / UM, "v", color="tab:red", label="critical length: local max |δ| (unfavourable)")
ax.plot(xmn / MM, ymn / UM, "^", color="tab:green", label="critical length: local min |δ| (favourable)")
ax.axvspan(0, P_abs / MM if drill.twisted else 0, color="0.92", zorder=0)
ax.set_xlabel("drill length L [mm]")
ax.set_ylabel("|end deflection| at Φ_c [µm]")
ax.legend(loc="upper left", fontsize=7)
plotting.save(fig)

print("critical lengths under the thesis reading (local extrema of |tip deflection| vs L, polished):")
for xa, ya, xb, yb in zip(xmx, ymx, xmn, ymn):
    print(
        f"  unfavourable L = {xa / MM:7.3f} mm (|d| = {ya / MM:.6f} mm), favourable L = {xb / MM:7.3f} mm "
        f"(|d| = {yb / MM:.6f} mm); zone in units of P/2: {xa / (P_abs / 2):.3f}-{xb / (P_abs / 2):.3f}"
    )
mono = {dfn: bool(np.all(np.diff(np.abs(char[dfn])) > 0)) for dfn in char}
print("|tip deflection| strictly increasing with L:", ", ".join(f"{k}: {v}" for k, v in mono.items()))
rec.set("critical_lengths_mm", {"unfavourable": (xmx / MM).tolist(), "favourable": (xmn / MM).tolist()})
rec.set("characteristic_monotonic", mono)

# %% [markdown]
# ## What the single-plane model leaves out
# Eq 2.15 bends the drill in the load plane only, with I_zz(x); it drops the product term I_zy(x) of the rotated
# tensor (eq 2.3), which is what lets a twisted strip bend *out* of the load plane as well. The thesis's model is
# therefore one whose tip is restrained laterally. The full two-plane model is the subject of the
# "beyond the thesis" notebook `ch08_two_plane`; for the drill of the parameters cell it gives:

# %%
from drillcore import twisted  # noqa: E402

two_plane = twisted.tip_displacement(drill, phase, F)
print(
    f"single-plane (eq 2.15) |tip|: {abs(tip_quad) / MM:.6f} mm;  two-plane: along the load "
    f"{abs(two_plane[0]) / MM:.6f} mm, across it {abs(two_plane[1]) / MM:.6f} mm "
    f"(ratio along/single-plane {abs(two_plane[0]) / abs(tip_quad):.3f})"
)
rec.set("two_plane_tip_displacement_m", two_plane)

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
