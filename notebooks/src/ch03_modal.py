# %% [markdown]
# # Chapter 3 — Natural frequencies and mode shapes of the twisted drill
#
# Reproduces the figures and numbers of chapter 3 of Kadam, *Static and Dynamic Analysis of Twist Drills
# Subjected to Cutting Loads*, from its equations.
#
# **Model** (thesis section 3.2). The fluted part of the drill is an Euler–Bernoulli cantilever, clamped at the
# shank (x = 0), free at the tip (x = L), whose bending stiffness follows the twisted section (eq 3.1 with eq 2.14,
# Φ the section's orientation at the root):
#
# $$m\,\frac{\partial^2 y}{\partial t^2} + \frac{\partial^2}{\partial x^2}\Big[E\,I_{zz}(x)\,\frac{\partial^2 y}{\partial x^2}\Big] = f(x,t),
# \qquad I_{zz}(x) = I_{zz}\cos^2(\beta x+\Phi) + I_{yy}\sin^2(\beta x+\Phi).$$
#
# **Two routes** (all physics in `drillcore.modal`):
#
# 1. *The thesis's method* (section 3.3.1): a tip force F cos ωt, y = Y(x) cos ωt turns eq 3.1 into the
#    boundary-value problem of eqs 3.7–3.9, solved at every forcing frequency of a sweep; the peaks of |Y(L)|
#    are the natural frequencies (fig 3.1). We solve it by linear shooting (superposition of the two fundamental
#    solutions that satisfy the clamp, DOP853, all frequencies at once) and check it against `solve_bvp` on eq 3.9
#    as printed. The undamped peaks are poles; each is refined to the zero of the characteristic determinant
#    between the two grid points that bracket it.
# 2. *An eigenproblem* with the same I(x): Hermite-cubic beam elements (consistent mass) whose stiffness is each
#    element's exact flexibility ∫(x_e − s)^k / EI(s) ds by Gauss–Legendre quadrature. It gives f1, f2 converged
#    to 1e-7 in milliseconds; the sweep exists to reproduce fig 3.1, and its refined peaks must agree with the
#    eigenfrequencies to 1e-4.
#
# **Choices the thesis leaves open** (see the parameter table and `discrepancies/ch03.md`): the mass per unit
# length m is never stated — we use the D × b steel strip whose inertias the model uses, and report what m the
# thesis's 333 Hz would need; the amplitude boundary condition "d³y/dx³ = F" is replaced by the shear
# condition (E I y″)′ = F; eq 3.2's printed inertia is replaced by eq 2.14 (which eq 3.4's derivatives belong to).
#
# Run headless with other parameters, e.g.
# `papermill -k python3 notebooks/ch03_modal.ipynb out.ipynb -p length_mm 96 -p phase_deg 30 -p mass_per_length_kg_per_m 0.3`;
# comparisons with the thesis apply only at the thesis's parameters and say so when skipped. With `run_name`
# (or any parameter changed) the outputs go to `build/runs/<run_name>/`; a new diameter or web without
# `Izz_m4`/`Iyy_m4` takes the inertias of the D × b strip, and the mass follows the same strip.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
# The drill, in the thesis's units (section 2.3; figs 3.2, 3.3 state L = 100 mm)
length_mm = 100.0  # fluted length L (chapter 4 uses 96 mm)
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
phase_deg = 0.0  # phase angle Phi: section orientation at the fixed end
diameter_mm = 13.0  # drill diameter D
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
# The mass per unit length (not stated in the thesis)
density_kg_per_m3 = 7850.0  # steel; the strip has m: density x D x b
mass_per_length_kg_per_m = 0.0  # m [kg/m]; 0 means the D x b strip at density_kg_per_m3
# The forcing-frequency sweep of fig 3.1
load_N = 1.0  # tip force amplitude (the response is linear in it)
sweep_max_Hz = 3000.0  # upper end of the sweep; 0 means automatic (1.25 x the eigen route's f2)
sweep_points = 1201  # forcing frequencies from 0 to sweep_max_Hz

# %%
from drillcore.repro import runs

run = runs.start("ch03_modal", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import modal, twisted
from drillcore.params import MM, section_inertias
from drillcore.repro import plotting, report, thesis

plotting.use_style()
np.set_printoptions(precision=5)
drill = run.drill()
phase = np.radians(phase_deg)
F = float(load_N)
density = drill.material.density  # density_kg_per_m3, carried by the drill
m, mass_source = modal.strip_mass(drill, density, mass_per_length_kg_per_m)
at_thesis = run.compare  # thesis comparisons apply only at the thesis's parameters
thesis_label = "thesis" if at_thesis else "thesis drill"  # thesis numbers beside another drill are the thesis drill's
thesis_Hz = (thesis.value("3.3a"), thesis.value("3.3b"))
rec = report.Record(run.stem, run=run)
print(drill.describe())
print(f"beta = 2 pi / P = {drill.beta:z.4f} rad/m;  Phi = {phase_deg:z.1f} deg;  m = {m:z.6f} kg/m ({mass_source})")
print(f"Izz, Iyy: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]}")

# %% [markdown]
# ### Parameters and where they come from
#
# | quantity | value | source / reasoning |
# |---|---|---|
# | D, b, P, E, Izz, Iyy | 13 mm, 2 mm, 56 mm, 210 GPa, 8.0e-12, 357e-12 m⁴ | thesis section 2.3, as in chapter 2 |
# | L | 100 mm | the captions of figs 3.2, 3.3; chapter 4 uses 96 mm, so both are reported |
# | Φ | 0° | not stated for chapter 3; 0 is chapter 2's fig 2.6 (weak axis facing the load at the root) |
# | m | ρ D b (0.2041 kg/m for 7850 kg/m³) | **not stated**; the D × b steel strip is the body whose inertias the model uses, so its mass is the consistent one. The m that would give the thesis's 333 Hz is computed below, not used |
# | F | 1 N | scales the amplitude of fig 3.1 only |
# | sweep | 0–3000 Hz, 1201 points | covers both peaks of fig 3.1; the grid only brackets the peaks, which are then refined |
#
# The frequencies scale exactly as √(E/m): any other m or E moves every frequency by the same factor and leaves
# f2/f1 unchanged, so f2/f1 is the mass-free test of the model against the thesis.

# %% [markdown]
# ## The eigen route: verification and mesh convergence
# **Uniform cantilever.** With an infinite pitch the model must give f_n = (β_nL)²/(2πL²)·√(EI/m), with β_nL the
# roots of 1 + cos βL cosh βL = 0 (computed here by root search, compared with the textbook 1.87510407,
# 4.69409113, 7.85475744). Required: 1e-5 for the first three modes.

# %%
uniform = modal.uniform_check(drill, m)
assert uniform.passed
print(uniform.table())
_ = rec.set("uniform_cantilever", uniform.to_record())

# %% [markdown]
# **Square section.** With Izz = Iyy the section has no preferred axis, so twist cannot matter: the frequencies
# must be the uniform cantilever's for every pitch (and every phase).

# %%
square = modal.square_section_check(drill, m)
assert square.max_rel_err < 1e-6
print(square.table())
_ = rec.set("square_section_max_rel_err", square.max_rel_err)

# %% [markdown]
# **Mesh convergence for the twisted drill.** Relative difference of f1, f2, f3 from a 320-element solution, for
# the element used here (exact element flexibility) and the textbook element (stiffness ∫EI N″N″ᵀ with EI at six
# Gauss points). The strip's 1/EI is peaked 45:1 where the weak axis faces the load, with a half-width of about
# 1.35 mm (I_zz doubles within 1.35 mm of such a station; the full 45-fold change takes a quarter pitch, 14 mm);
# the curvature of a mode is sharply peaked there, which the textbook element must resolve, while the flexibility
# element integrates it exactly. The flexibility element with the cubic consistent mass is not a Rayleigh–Ritz
# method, so its frequencies are no upper bound: f1 converges from below (negative differences at coarse meshes). The default mesh (`ELEMENTS_PER_MODE` × max(2, n_modes), at least
# `ELEMENTS_PER_HALF_PITCH` per half pitch) is marked *.

# %%
conv = modal.mesh_convergence(drill, m, phase)
print(conv.table())
rec.set("convergence", conv.to_record())
assert conv.default_converged

# %% [markdown]
# ## Figure 3.1 — Displacement Amplitude v/s Forcing Frequency
# |Y(L)| of the undamped drill under a tip force F cos ωt, from the BVP at each forcing frequency. Solid: the
# parameters' m; dashed: the m that makes f1 = 333 Hz (the thesis's first peak — shown to locate its second
# peak, not used elsewhere). Circles: solve_bvp on eq 3.9 as printed (with the tip shear condition). Vertical
# lines: the eigen route's f1, f2 (solid), the thesis's 333 and 1950 Hz (dotted, labelled beside the dashed curve's
# f2, the like-for-like comparison with 1950 Hz). The peaks are poles, so their
# drawn height is set by the grid; the thesis's amplitude condition y‴(L) = F would scale the whole curve by
# E I_zz(L) and move no peak.

# %%
res = modal.resonance_study(drill, m, sweep_max_Hz, run["sweep_points"], phase, F, thesis_Hz[0])
assert res.bvp_diff < 1e-6
assert abs(res.sweep.tip[0] / res.static_tip - 1) < 1e-8  # the sweep starts at 0 Hz: chapter 2's static deflection
note = f"L = {drill.length / MM:z.0f} mm, P = {drill.pitch / MM:z.0f} mm, Φ = {phase_deg:z.0f}°, F = {F:z.0f} N; m = {m:z.4f} kg/m (ours)"
fig, ax = plotting.figure("3.1", note=note)
res.plot(ax, thesis_Hz, thesis_label)
plotting.save(fig)
print(res.table())
assert res.sweep.peaks_Hz.size >= 2 or sweep_max_Hz > 0, "the automatic sweep must reach f2"
assert max(res.peak_errors) < 1e-4
rec.set_all(res)

# %% [markdown]
# ### The single-plane model and the coupled one
# Eq 3.1 with I_zz(x) is the thesis's scalar model: it bends the drill in the plane of the load only and drops the
# product of inertia I_zy(x) = (Izz − Iyy) sin(βx+Φ) cos(βx+Φ) that couples the two bending planes of a pre-twisted
# strip (physically, it restrains every section from moving across the load). The project's coupled model
# (`drillcore.twisted`, the beyond-the-thesis notebook `ch08_two_plane`, discrepancy 3.7 and `discrepancies/ch08.md`)
# keeps the full inertia tensor. Its modes come in pairs split by the twist, do not depend on Φ, and lie near
# **half** the single-plane frequencies for the same m: the chapter-3 frequencies (and chapter 4's ω_n) are those of
# the restrained strip. We reproduce the thesis's model here; the coupled numbers below are computed, not typed.

# %%
two_plane = twisted.two_plane_comparison(drill, m, phase)
print(two_plane.table())
rec.set("f_two_plane_Hz", twisted.natural_frequencies(drill, m, n_modes=4, phase=phase))
_ = rec.set("two_plane_by_length", two_plane.to_record())

# %% [markdown]
# ### The natural frequencies against the thesis's
# f1 and f2 of the parameters' drill and m (eigen route), f2/f1 (independent of m and E), and f2 with the m that
# puts f1 at 333 Hz.

# %%
f1, f2, f3 = res.eigen_Hz[0], res.eigen_Hz[1], res.eigen_all_Hz[2]
results = {"f1_Hz": f1, "f2_Hz": f2, "f3_Hz": f3, "f2_over_f1": f2 / f1, "mass_per_length_kg_per_m": m}
results.update(mass_source=mass_source, length_mm=drill.length / MM, omega_n_rad_per_s=2 * math.pi * f1)
for key, value in results.items():
    rec.set(key, value)
print(
    f"f1 = {f1:z.4f} Hz, f2 = {f2:z.4f} Hz, f3 = {f3:z.4f} Hz; f2/f1 = {f2 / f1:z.5f}; omega_n = 2 pi f1 = {2 * math.pi * f1:z.4f} rad/s"
)
rec.check("3.3a", f1, 0.01, label="3.3a first natural frequency", unit="Hz")  # skipped at other parameters
rec.check("3.3b", f2, 0.01, label="3.3b second natural frequency", unit="Hz")
rec.check("f2_over_f1", f2 / f1, 0.01, ref=thesis_Hz[1] / thesis_Hz[0], number_id="3.3b", label="f2/f1 (mass-free)")
# f2 with m set for f1 = 333 Hz is (f2/f1) x 333 Hz: the same comparison as f2/f1, recorded but not checked twice
_ = rec.set("f2_Hz_m333", res.target_Hz[1])

# %% [markdown]
# ## The missing mass
# The thesis never states m, and uses L = 100 mm for the mode shapes but 96 mm in chapter 4. f1, f2 and f2/f1 for
# (a) the D × b strip (13 × 2 mm for the thesis drill) at the parameters' density (`drill.mass_per_length()`),
# (b) the m that makes f1 = 333 Hz, each at L = 96 and 100 mm and the parameters' L (the parameters' Φ, section and
# E). m/ρ is the section area that m implies.

# %%
rows = modal.mass_table(drill, density, phase, thesis_Hz[0])
rec.set("mass_table", [r.to_record() for r in rows])
print(f"the notebook uses m = {m:z.5f} kg/m ({mass_source})")

# %% [markdown]
# f2/f1 does not depend on m (or E), so no choice of mass reproduces both thesis frequencies at once; figure B3.3
# shows how the frequencies and f2/f1 move with the root phase Φ.

# %%
print(modal.mass_table_text(rows, density, thesis_Hz, thesis_label, at_thesis))

# %% [markdown]
# ## Figure 3.2 — First Mode Shape for fluted drill (D = 13.0 mm, L = 100.0 mm)
# Line: the eigen route; circles: the continuous equation (eq 3.9) solved at the refined first peak (the
# clamp-satisfying solution with M(L) = V(L) = 0). Dashed: the static deflection under a tip load (chapter 2),
# which section 3.3.2 says the first mode resembles; dotted: the untwisted strip's mode (I = Izz). Shapes are
# normalised to max |y| = 1 (at the tip). Thin vertical lines: the weak-axis stations βx + Φ = kπ, where I_zz is
# smallest and the modes kink.

# %%
modes = modal.mode_comparison(drill, m, phase, res.sweep.peaks_Hz, F)
note = f"ours: L = {drill.length / MM:z.0f} mm, P = {drill.pitch / MM:z.0f} mm, Φ = {phase_deg:z.0f}°"
fig, ax = plotting.figure("3.2", note=f"{note}, f1 = {modes.modes.frequencies_Hz[0]:z.1f} Hz")
modes.plot_mode(ax, 0)
plotting.save(fig)
print(
    f"mode 1: eigen route vs eq 3.9 at the peak, largest difference {modes.shape_diffs[0]:z.1e}; vs the static deflection shape {modes.static_diff:z.4f}"
)
_ = rec.set("mode1_vs_static_max_diff", modes.static_diff)

# %% [markdown]
# ## Figure 3.3 — Second Mode Shape for fluted drill (D = 13.0 mm, L = 100.0 mm)

# %%
fig, ax = plotting.figure("3.3", note=f"{note}, f2 = {modes.modes.frequencies_Hz[1]:z.1f} Hz")
modes.plot_mode(ax, 1)
plotting.save(fig)
node = modes.node_mm
print(
    f"mode 2: eigen route vs eq 3.9 at the peak, largest difference {modes.shape_diffs[1]:z.1e}; "
    f"node at x = {node:z.1f} mm = {node * MM / drill.length:z.3f} L (uniform cantilever: {modal.uniform_cantilever_node(2):z.3f} L)"
)
assert max(modes.shape_diffs) < 1e-4
rec.set("mode_shape_routes_max_diff", max(modes.shape_diffs))
_ = rec.set("mode2_node_mm", node)

# %% [markdown]
# ## Figures 3.4, 3.5 — other authors' mode shapes (external) and ours for their drills
# Figs 3.4 (B. W. Huang, analytical, micro-drill) and 3.5 (M. Kohring, measured, 19.05 mm drill) are other
# authors' results whose data the thesis does not give; they stay catalogued as external. We do not draw under
# their numbers (a file `figure_3.4.png` would read as Huang's result): our model's modes for the same drills are
# the beyond-the-thesis figures **B3.1** and **B3.2**. The thesis gives only D and L (and the micro-drill's shank), so:
#
# * the fluted section is the thesis drill's, scaled geometrically with D: web b = (2/13) D, pitch P = (56/13) D
#   (the same helix angle, atan(πD/P) = 36°), Izz and Iyy scaled by (D/13 mm)⁴ (`modal.scaled_drill`);
# * the micro-drill's shank is a round steel rod, D_s = 1.0 mm, L_s = 3.0 mm, clamped at its far end, with the
#   flutes (D = 0.3 mm, L = 5.5 mm) on it; no taper; the 19.05 mm drill is fluted over its whole 305 mm, clamped;
# * the same E and density as the parameters (a carbide micro-drill has other values: the frequencies scale as
#   √(E/ρ), the shapes do not change because the whole drill is one material).
#
# With the strip's Iyy/Izz = 45 the bending concentrates where the weak axis faces the load, once every half pitch,
# so the modes look almost polygonal between those stations (clearest in B3.2, 7.4 half pitches long). A real
# fluted section is far less anisotropic; this is a property of the thesis's strip idealisation, not of the solver
# (the two routes agree on it).

# %%
micro = modal.micro_drill(drill, density, phase)  # the parameters' section, scaled with D
assert micro.converged
note = f"ours, not Huang's: P = {micro.drill.pitch / MM:z.2f} mm, scaled strip section, round steel shank"
fig, axes = plotting.figure("B3.1", note=note, ncols=2, figsize=(8.6, 4.0))
micro.plot(axes)
plotting.save(fig)
print(micro)
_ = rec.set("micro_drill", micro.to_record())

# %%
kohring = modal.scaled_drill(drill, 19.05 * MM, 305.0 * MM)
mk = modal.modes(kohring, kohring.mass_per_length(density), 3, phase, n=301)
note = f"ours, not Kohring's: P = {kohring.pitch / MM:z.1f} mm, scaled strip section, clamped at the shank"
fig, ax = plotting.figure("B3.2", note=note)
mk.plot_shapes(ax)
modal.plot_weak_axis_lines(ax, kohring, phase)
ax.axhline(0, color="0.6", lw=0.7)
ax.set_xlabel("distance from the fixed end x [mm]")
ax.set_ylabel("normalised deflection")
ax.legend(loc="upper left")
plotting.save(fig)
print(f"19.05 mm drill, L = 305 mm: f = {mk.frequencies_Hz.round(2)} Hz (steel)")
_ = rec.set("kohring_drill", {"f_Hz": mk.frequencies_Hz, "pitch_mm": kohring.pitch / MM})

# %% [markdown]
# ## Figure B3.3 — the natural frequencies against the root phase angle
# Beyond the thesis: f1, f2 (left) and f2/f1 (right) against Φ at L = 96 and 100 mm with the parameters' m, on a
# 1° grid. Because I_zz(x) has period π in Φ, so do the frequencies; Φ runs over −90°…90° so that the sharp dip of
# f2/f1 just above Φ = 0 (equivalently just above 180°) is drawn whole. The thesis's ratio 5.86 is drawn dotted.

# %%
scan = modal.phase_scan(drill, m)
fig, (axf, axr) = plotting.figure(
    "B3.3", note=f"P = {drill.pitch / MM:z.0f} mm, m = {m:z.4f} kg/m", ncols=2, figsize=(8.6, 4.0)
)
scan.plot((axf, axr), thesis_Hz, thesis_label)
plotting.save(fig)
print(scan.table())
_ = rec.set("phase_scan", scan.to_record())

# %% [markdown]
# ## For chapter 4: the natural frequency ω_n
# Chapter 4's lumped model takes ω_n from this chapter (section 4.5.4) for the L = 96 mm drill. It is computed here
# (`drillcore.modal.first_natural_frequency_rad_s`) with the parameters' section, Φ and m, and recorded; the
# thesis's 2092.3 rad/s is 2π × 333 Hz. At the chapter's default L = 100 mm that is the thesis's 96 mm chapter-4
# drill; with `length_mm` given, chapter 4 uses the same drill (`-p length_mm` means the same in both), so ω_n is
# computed at that length.

# %%
# chapter 3's default L (100 mm, figs 3.2, 3.3) stands for the thesis's drill, whose chapter-4 length is 96 mm
# (chapter 4's default); any other length_mm is the drill's length in both chapters
L4_mm = 96.0 if run["length_mm"] == 100.0 else drill.length / MM
d96 = drill.replace(length=L4_mm * MM)
m96 = d96.mass_per_length(density) if mass_per_length_kg_per_m == 0.0 else m
w96 = modal.first_natural_frequency_rad_s(d96, m96, phase)
ch4 = {"length_mm": L4_mm, "mass_per_length_kg_per_m": m96, "phase_deg": phase_deg, "f1_Hz": w96 / (2 * math.pi)}
rec.set("chapter4", {**ch4, "omega_n_rad_per_s": w96})
print(
    f"L = {L4_mm:zg} mm, m = {m96:z.5f} kg/m: f1 = {w96 / (2 * math.pi):z.4f} Hz, omega_n = {w96:z.4f} rad/s "
    f"({thesis_label}, section 4.5.4: {thesis.value('4.45'):z.4f} rad/s)"
)

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
