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
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
# The drill, in the thesis's units (section 2.3)
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
phase_deg = 0.0  # phase angle Phi: section orientation at the fixed end
diameter_mm = 13.0  # drill diameter D
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
load_N = 1.0  # tip load (positive: downward)

# %%
from drillcore.repro import runs

run = runs.start("ch02_static_bending", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import schematics, section, static
from drillcore.params import MM, section_inertias, to_deg
from drillcore.repro import plotting, report, thesis

plotting.use_style()
drill = run.drill()
phase = np.radians(phase_deg)
F = float(load_N)
strip = drill.replace(pitch=math.inf)  # the same section, untwisted
at_thesis = run.compare  # thesis comparisons apply only at the thesis's parameters
rec = report.Record(run.stem, run=run)
in_m = dict(unit="m", applies=at_thesis)  # the thesis comparisons of deflections
print(drill.describe(), f"\nIzz, Iyy: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]}; F = {F:z.3f} N")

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
    f"tip deflection at phase {phase_deg:z.1f} deg: quadrature {report.fmt(tip_quad, 7)} m, solve_bvp {report.fmt(tip_bvp, 7)} m"
)
print(f"lateral stiffness F/|delta| = {F / abs(tip_quad) / 1e3:z.4f} N/mm")
assert abs(tip_bvp - tip_quad) <= 1e-6 * abs(tip_quad)

# %% [markdown]
# **Convergence under refinement.** Quadrature: the tip deflection as the Gauss–Legendre panels and order grow
# (the default is panels no longer than the analytic strip of 1/I_zz, order 16). BVP: as solve_bvp's
# collocation tolerance tightens. Each column is the relative change against the finest quadrature.

# %%
print(static.studies.quadrature_convergence(drill, phase, F).table())

# %% [markdown]
# ## Section 2.2 — moment of inertia of fluted sections (eqs 2.1–2.8)
#
# Eq 2.3 (rotated tensor, written out) and eq 2.4 (the matrix product RᵀIR) are two routes to the same
# tensor; the general n-flute sum (eqs 2.5–2.7) is checked against the closed forms of eq 2.8 for 2, 3 and 4
# flutes. Sector inertias here are the parameters' Izz, Iyy (any values would do).

# %%
fluted = static.studies.fluted_inertia_check(drill.Izz, drill.Iyy)
assert fluted.rotation_agrees and fluted.sums_agree
print(fluted.table())
rec.set("fluted_inertia_2_3_4", fluted.to_record())

# %% [markdown]
# ## Figure 2.1 — Schematic of Twist Drill Cross-section
# Redrawn from the model's geometry: the D × b strip that idealises the two-fluted section, the fixed
# YY–ZZ axes (inertial frame) and the UU–VV axes turned by θ (twisted frame, UU along the lips).


# %%
fig, ax = plotting.figure("2.1", note="strip D × b; UU–VV turned by θ from YY–ZZ", figsize=(5.2, 5.0))
schematics.draw_section(ax, drill, np.radians(30.0))
plotting.save(fig)

# %% [markdown]
# ## Figure 2.2 — Schematic of Beam Cross-section and Axes System
# The untwisted strip of section 2.3 with its axes of symmetry; the load normal to the width bends it
# about ZZ (I = Izz), the load parallel to the width about YY (I = Iyy).

# %%
fig, axs = plotting.figure("2.2", ncols=2, figsize=(9.0, 4.8))
for ax, th, title in (
    (axs[0], 0.0, "horizontally: load normal to the width, I = Izz"),
    (axs[1], np.pi / 2, "vertically: load parallel to the width, I = Iyy"),
):
    schematics.draw_section(ax, drill, th, show_load=True, show_uv=False, title=f"placed {title}")
plotting.save(fig)

# %% [markdown]
# ## Figure 2.3 — Schematic of Twist Drill Cross-section and Axes System
# A section at station x of the twisted drill: turned by βx + Φ from the root orientation, with the load
# in the fixed vertical direction.

# %%
x_demo = 0.2 * drill.length
fig, ax = plotting.figure("2.3", note=f"section at x = {x_demo / MM:z.1f} mm: θ = βx + Φ", figsize=(5.2, 5.0))
schematics.draw_section(ax, drill, section.orientation(drill, x_demo, phase) % np.pi, show_load=True)
plotting.save(fig)

# %% [markdown]
# ## Section 2.3 — uniform cantilever (eq 2.9) and the two untwisted strips
# δ = F L³/(3EI) for the strip with the load normal to its width (I = Izz) and parallel to it (I = Iyy).
# The model with an infinite pitch must reproduce eq 2.9 — the thesis's own validation (section 2.5).

# %%
d_h_formula = static.cantilever_tip_deflection(F, drill.length, drill.E, drill.Izz)
d_v_formula = static.cantilever_tip_deflection(F, drill.length, drill.E, drill.Iyy)
print(
    f"horizontal strip (I = Izz): eq 2.9 {report.fmt(d_h_formula, 8)} m, model {report.fmt(static.tip_deflection(strip, 0.0, F), 8)} m"
)
print(
    f"vertical strip   (I = Iyy): eq 2.9 {report.fmt(d_v_formula, 8)} m, model {report.fmt(static.tip_deflection(strip, np.pi / 2, F), 8)} m"
)
rec.check("2.3a", d_h_formula, 1e-4, label="2.3a  untwisted strip, I = Izz", **in_m)
rec.check("2.3b", d_v_formula, 1e-4, label="2.3b  untwisted strip, I = Iyy", **in_m)

# %% [markdown]
# ## Figure 2.4 — Deflection Curves for Rectangular Strip Placed Vertically
# Load parallel to the width (I = Iyy), L from the parameters. The closed form y = −F x²(3L − x)/(6EI) is
# drawn as a third route.


# %% [markdown]
# ## Figure 2.5 — Deflection Curves for Rectangular Strip Placed Horizontally
# Load normal to the width (I = Izz).

# %%
for number, ph, I, where, number_id in (
    ("2.4", np.pi / 2, drill.Iyy, "vertically", "2.3b"),
    ("2.5", 0.0, drill.Izz, "horizontally", "2.3a"),
):
    fig, ax = plotting.figure(number, note=f"L = {strip.length / MM:z.0f} mm, I = {I:z.3e} m^4")
    c = static.studies.plot_deflection_study(ax, strip, ph, F)
    static.studies.plot_closed_form_strip(ax, c, strip, I, F)
    plotting.save(fig)
    print(f"fig {number}: tip deflection {report.fmt(c.tip)} m = {c.tip / MM:z.7f} mm")
    rec.check(f"fig{number}", c.tip, 1e-4, number_id=number_id, label=f"fig {number}  strip placed {where}", **in_m)

# %% [markdown]
# ## Figures 2.6–2.10 — Deflection Curves for Twist Drill (Φ = 0, 45, 90, 135, 180 degree)
# The twisted drill of the parameters cell at the five phases of the thesis, with the two untwisted strips
# (dashed) for comparison: the twist drill deflects more than the strip loaded along its width and less than
# the strip loaded across it (section 2.5). Vertical lines mark multiples of half a pitch.

# %%
for number, ph_deg in (("2.6", 0), ("2.7", 45), ("2.8", 90), ("2.9", 135), ("2.10", 180)):
    fig, ax = plotting.figure(
        number, note=f"L = {drill.length / MM:z.0f} mm, P = {drill.pitch / MM:z.0f} mm, Φ = {ph_deg} deg"
    )
    c = static.studies.plot_deflection_study(ax, drill, np.radians(ph_deg), F, compare_strips=True)
    plotting.save(fig)
    rec.check(f"fig{number}", c.tip, 1e-4, label=f"fig {number:<5s} twist drill, Phi = {ph_deg:3d} deg", **in_m)

# %% [markdown]
# ## Figure 2.11 — Area Moment of Inertia Variations along the Length of Twist Drill
# I_zz(x) over one pitch (eq 2.14, Φ from the parameters): two cosine periods per pitch, since a
# two-fluted section repeats every half turn.

# %%
fig, ax = plotting.figure("2.11", note=f"P = {drill.pitch / MM:z.0f} mm, Φ = {phase_deg:z.0f} deg")
xp = np.linspace(0, abs(drill.pitch) if drill.twisted else drill.length, 400)
ax.plot(xp / MM, section.Izz_along(drill, xp, phase) * 1e12, label="I_zz(x)")
ax.plot(xp / MM, section.Iyy_along(drill, xp, phase) * 1e12, "--", label="I_yy(x)")
ax.set(xlabel="x [mm]", ylabel="second moment of area [10⁻¹² m⁴]")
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
note_d, note_s = f"L = 2P = {long_drill.length / MM:z.0f} mm, Φ = 0", f"L = {long_drill.length / MM:z.0f} mm, I = Iyy"
for number, d, ph, q, note, over, label in (
    ("2.12", long_drill, 0.0, "deflection", note_d, None, "fig 2.12 twist drill, L = 2P, Phi = 0"),
    ("2.13", long_strip, np.pi / 2, "deflection", note_s, None, "fig 2.13 strip placed vertically, L = 2P"),
    ("2.14", long_strip, np.pi / 2, "slope", note_s, None, None),
    ("2.15", long_drill, 0.0, "slope", note_d, long_strip, None),
    ("2.16", long_strip, np.pi / 2, "curvature", note_s, None, None),
    ("2.17", long_drill, 0.0, "curvature", note_d, long_strip, None),
):
    fig, ax = plotting.figure(number, note=note)
    c = static.studies.plot_deflection_study(ax, d, ph, F, quantity=q, overlay=over)
    plotting.save(fig)
    if label:
        rec.check(f"fig{number}", c.tip, 1e-4, label=label, **in_m)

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
THESIS_MARKS = ((72, "thesis: largest near 72°"), (112, "thesis: smallest near 112°"))
studies = {}
for number, p_mm in pitches_mm.items():
    d = drill.replace(pitch=math.copysign(p_mm, drill.pitch) * MM)  # keep the parameters' hand of twist
    studies[p_mm] = static.studies.phase_study(d, F)
    fig, ax = plotting.figure(number, note=f"L = {d.length / MM:z.0f} mm, P = {p_mm} mm")
    studies[p_mm].plot(ax, marks=THESIS_MARKS if number == "2.18" else ())
    plotting.save(fig)
print(static.studies.phase_table(studies))
rec.set("phase_extremes_deg", {str(p): st.to_record()["phases_deg"] for p, st in studies.items()})
rec.set("phase_extreme_deflections_m", {str(p): st.to_record()["deflections_m"] for p, st in studies.items()})
for key, ours, idx, lab in static.studies.phase_readings(studies[80].extremes):  # as stated, and 90 deg shifted
    ref = thesis.value("2.5-phase", idx)
    rec.check(
        key, ours, 0.0, ref=ref, number_id="2.5-phase", label=lab, unit="deg", applies=at_thesis, digits=4, atol=5.0
    )
print(static.studies.thesis_angles_note(drill.replace(pitch=80 * MM), F) if at_thesis else "")
print("The range of the end deflection grows with the pitch (section 2.5):", static.studies.range_grows(studies))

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
    label = f"G of eq 2.17, P = {p_mm} mm"
    rec.check(
        f"2.17-G-P{p_mm}", G, 1e-6, ref=ref, number_id="2.17-G", label=label, unit="m^3", applies=at_thesis, digits=9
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
note = f"L = {drill.length / MM:z.0f} mm, P = {drill.pitch / MM:z.0f} mm: tip turned by βL = {to_deg(drill.beta * drill.length):z.1f}°"
fig, ax = plotting.figure("2.25", note=note, figsize=(5.2, 5.0))
schematics.draw_tip_section(ax, drill)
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
if drill.twisted:
    fig, axs = plotting.figure("2.26", note=f"P = {drill.pitch / MM:z.6g} mm", nrows=3, sharex=True, figsize=(6.4, 6.4))
    static.studies.plot_characteristic_phases(axs, drill)
    plotting.save(fig)
else:
    print("figure 2.26 needs a twisted drill")

# %%
char = static.studies.characteristic_study(drill, F)
fig, ax = plotting.figure("2.27", note=f"P = {abs(drill.pitch) / MM:z.6g} mm; the thesis plots 0–P (shaded)")
char.plot(ax, F)
plotting.save(fig)
print(char.table())
rec.set_all(char)

# %% [markdown]
# ## What the single-plane model leaves out
# Eq 2.15 bends the drill in the load plane only, with I_zz(x); it drops the product term I_zy(x) of the rotated
# tensor (eq 2.3), which is what lets a twisted strip bend *out* of the load plane as well. The thesis's model is
# therefore one whose tip is restrained laterally. The full two-plane model is the subject of the
# "beyond the thesis" notebook `ch08_two_plane`; for the drill of the parameters cell it gives:

# %%
from drillcore import twisted  # noqa: E402

two_plane = twisted.tip_displacement(drill, phase, F)  # (along the load, across it), positive along the load
print(
    f"single-plane (eq 2.15) |tip|: {abs(tip_quad) / MM:z.6f} mm;  two-plane: along the load "
    f"{abs(two_plane[0]) / MM:z.6f} mm, across it {abs(two_plane[1]) / MM:z.6f} mm "
    f"(ratio along/single-plane {abs(two_plane[0]) / abs(tip_quad):z.3f})"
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
