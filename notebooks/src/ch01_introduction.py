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
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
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
from drillcore.repro import runs

run = runs.start("ch01_introduction", globals())  # checks every parameter above; prints where this run writes

# %%
import math

from drillcore import schematics
from drillcore.params import MM, section_inertias
from drillcore.repro import plotting, report

plotting.use_style()

drill = run.drill()
phase = math.radians(phase_deg)
rec = report.Record(run.stem, run=run)
geometry = schematics.drill_geometry(drill, section_inertias(diameter_mm, web_mm)[2])
rec.set_all(geometry)
print(geometry.table())  # the thesis gives pitches, never helix angles: those of figs 2.18-2.24 as helix angles

# %% [markdown]
# ### The drawing is the model
# The outline of every drawn section comes from `drillcore.section.strip_section_outline(D, b, θ)`. Its
# second moments about the fixed axes, from the polygon (Green's theorem), must equal the strip's
# (D b³/12, b D³/12) rotated by θ = βx + Φ (eq 2.3), and its principal direction must be θ — two routes to the
# same section. Checked at every station of the 3-D figure.


# %%
outline = schematics.outline_check(drill, phase, run["n_stations"])
assert outline.passed
print(outline)
rec.set_all(outline)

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
    note=f"model geometry: {drill.diameter / MM:zg} × {drill.web / MM:zg} mm strip, P = {drill.pitch / MM:zg} mm, "
    f"L = {drill.length / MM:zg} mm, Φ = {phase_deg:zg}°",
)
axes[0].remove()
ax3 = fig.add_subplot(1, 2, 1, projection="3d")
schematics.draw_twisted_body(ax3, drill, phase, run["n_stations"], elev=elev_deg, azim=azim_deg)
schematics.draw_root_section(axes[1], drill, phase)
plotting.save(fig)

# %% [markdown]
# ## Figure 1.1 — Schematic diagram of a Bench Press and Radial Arm Drilling Machine
# External: drawings of two commercial drilling machines taken from reference [1]. No chapter models the
# machine (the spindle and the workpiece enter only as the clamped shank and the hole wall), so there is
# nothing to compute; the catalogue records it with that reason (`drillcore/repro/data/external_figures.tsv`).

# %%
from drillcore.repro import catalogue

e = catalogue.by_number()["1.1"]
print(f"figure {e.number} ({e.kind}): {e.caption}\n  reason: {e.reason}\n  instead: {e.instead}")

# %% [markdown]
# ## Results record

# %%
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
