# %% [markdown]
# # Beyond the thesis — a real fluted section, and what it does downstream
#
# The thesis bends and vibrates a 13 × 2 mm **strip** (section 2.3: I_zz = 8.0e-12, I_yy = 357e-12 m⁴) while it
# describes the body as "cylindrical with two semicircular helical flutes" whose tip forms "two straight cutting
# lips" (section 1.2), and it takes the torsional stiffness K_t from a **measurement** of the real drill
# (chapter 5). Here the section is the real one (`drillcore.fluted`, issue 14): the disc minus two flutes,
# meshed and solved by `sectionproperties` (area, principal second moments, St Venant J with warping), with two
# flute forms:
#
# * **circular** — each flute a circle tangent to the web line whose trace in the section is a half circle:
#   r_f = (√(8R² − b²) − b)/4, centre offset c = r_f + b/2 (4.069 mm and 5.069 mm for 13 × 2 mm);
# * **straight-lip** — the flute profile that makes the conical tip's lips straight for the point angle and the
#   helix angle tan ψ = πD/P (classical construction, Galloway 1957; Fujii, DeVries & Wu 1970; the closed form is
#   derived in the module docstring), heel side mirrored.
#
# What follows: the sections and their properties against web/D; the measured K_t of the four tested drills
# predicted from the section (G J / L_test with the pre-twist gain of a helicoid); and the thesis's chapter-4
# chain (K_d, ω_n, K_w, α, k, F/(kδ), the orbit of fig 4.6 and its hole) redone on the real section, with the
# single-plane model of the thesis (chapters 2–3) and the two-plane model of chapter 8.
#
# **Running every other chapter on the fluted section** (issue 14, item 6): `drillcore.fluted.section_drill`
# (or `drill_from_section`) gives the `Drill`; the notebooks take it through the drill parameters every
# chapter shares. The cell after the section table prints the exact flags, e.g. for the circular flutes
# `-p Izz_m4 2.5143e-10 -p Iyy_m4 1.1324e-09 -p density_kg_per_m3 19570` (the last makes the chapters' mass per
# length density × D × b equal to 7850 kg/m³ × the fluted area). Pass them with the same diameter, web and pitch.
#
# Run headless with other parameters, e.g. `papermill -k python3 notebooks/ch10_fluted_section.ipynb out.ipynb
# -p web_mm 2.6 -p flute circular`; outputs then go to `build/runs/<run_name>/` and no thesis comparison is made.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
# The drill, in the thesis's units (section 2.3)
diameter_mm = 13.0  # drill diameter D
web_mm = 2.0  # web thickness b
length_mm = 96.0  # fluted length L (chapter-4 chain)
pitch_mm = 56.0  # flute pitch P (helix angle: tan psi is pi D / P); inf for untwisted
E_GPa = 210.0  # Young's modulus
nu = 0.3  # Poisson ratio (G is E / 2(1 + nu))
flute = "both"  # flute forms computed downstream: "both", "circular" or "straight-lip"
point_angle_deg = 118.0  # point angle of the straight-lip flute (DIN 338 type N)
test_length_mm = None  # twisted length of the torsion tests; None: the DIN 338 flute length of each diameter
density_kg_per_m3 = 7850.0  # steel (mass per length: density x section area)
kt_Nm_per_rad = None  # K_t of the chapter-4 chain; None: measured (chapter 5) at a tested diameter, else the fit
phase_deg = 0.0  # root phase of K_d and the single-plane omega_n (eq 4.43 uses fig 2.6: 0)
# the chapter-4 orbit case of fig 4.6 (Table 4.1 for the rest)
rpm = 100.0  # spindle speed N
imbalance_N = 0.2  # imbalance force (F_imbx and F_imby)
lam = 1.0  # amplitude modulation factor
revolutions = 2.0  # revolutions simulated; the hole is the last full one

# %%
from drillcore.repro import runs

run = runs.start("ch10_fluted_section", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import fluted, torsion
from drillcore.params import MM, THESIS_DRILL
from drillcore.repro import ch10_claims, plotting, report, thesis

plotting.use_style()
rec = report.Record(run.stem, run=run)
thesis_label = "thesis" if run.compare else "thesis drill"
rename = {} if run.compare else {"Table 4.1": "thesis drill, T4.1"}  # how the Table 4.1 set is printed
flutes = fluted.FLUTES if flute == "both" else (flute,)
drill = run.drill()  # geometry and material; the sections follow
sections = fluted.compare_sections(drill, flutes)
print(sections.table())
rec.set("sections", sections.to_record())

# %% [markdown]
# ### Every chapter on the fluted section
# The flags below run any chapter notebook on the section of this notebook's drill (the section does not depend
# on the length, so they also apply to chapter 3's 100 mm drill). Without them a chapter uses the strip.

# %%
flags = ch10_claims.run_flags(sections)
for s, f in flags.items():
    print(f"{s:<13s} papermill -k python3 notebooks/<chapter>.ipynb out.ipynb {f}")
rec.set("run_flags", flags)

# %% [markdown]
# ## B10.1 — the sections
# Drawn from the model with their principal axes (solid: I_min, the thesis's ZZ; dashed: I_max) and the lips
# (blue), beside the strip the thesis computes with.

# %%
fig, axs = plotting.figure(
    "B10.1",
    note=f"D = {diameter_mm:zg} mm, b = {web_mm:zg} mm, psi = {math.degrees(drill.helix_angle):z.1f} deg",
    ncols=len(sections.names),
    figsize=(3.6 * len(sections.names), 4.5),
)
sections.plot_sections(np.atleast_1d(axs))
plotting.save(fig)

# %% [markdown]
# ## B10.2 — properties against web / D
# Area, principal second moments and torsion constant of both flute forms and of the strip, for the drill's
# diameter, helix and point angle (the web of real drills is 0.12–0.2 D and thickens towards the shank).

# %%
ratios = sorted({0.08, 0.12, 0.16, 0.2, 0.3, 0.4, round(web_mm / diameter_mm, 6)})
# a mesh twice as coarse as the default for the sweep: J within about 1e-3 of the converged value, 3x faster
sweep = fluted.web_sweep(diameter_mm * MM, ratios, flutes, drill.point_angle, drill.helix_angle, mesh_size=0.08)
fig, axs = plotting.figure("B10.2", note=f"D = {diameter_mm:zg} mm", ncols=4, figsize=(13.0, 3.6))
sweep.plot_properties(axs, web_mm / diameter_mm)
plotting.save(fig)
print(sweep.table())
rec.set("web_sweep", sweep.to_record())

# %% [markdown]
# ## The measured torsional stiffness, predicted (section 5.2)
# K_t = (G J + pre-twist gain) / L_test for the four tested drills, with the web ratio, helix angle and point angle
# of this notebook's drill (none fitted to the measurement). The thesis does not give the twisted length; we take
# the DIN 338 flute length of each diameter (`test_length_mm` None). The pre-twist gain brackets the prediction:
# the small-twist formula E β²(I₄ − I_p²/A) (upper) and its helical-fibre weighting (lower); "none" is G J / L.

# %%
kt = fluted.compare_torsion_tests(drill, flutes, test_length_mm)
print(kt.table())
rec.set_all(kt)  # kt_table, kt_exponents, kt_strip_13mm

# %% [markdown]
# ## B10.3 — predicted against measured K_t
# Left: the four drills, measured (black) and predicted (bars: the pre-twist bracket; dot: G J/L alone). Right: the
# ratio predicted/measured against the assumed test length (K_t ∝ 1/L); the black ticks mark the DIN 338 lengths.

# %%
fig, axs = plotting.figure(
    "B10.3",
    note=f"web/D = {web_mm / diameter_mm:z.4f}, psi = {math.degrees(drill.helix_angle):z.1f} deg",
    ncols=2,
    figsize=(11.0, 4.2),
)
kt.plot(axs)
plotting.save(fig)

# %% [markdown]
# ## The corrected chapter 4 (section 4.5)
# K_t is the measured one (as the thesis), the rest follows from the section: K_d = 1 N / tip deflection at Φ
# (eq 4.43), ω_n = 2π f₁ with the section's mass (eq 4.45), K_w = K_t/r² − K_d (eq 4.6), α = K_w/K_d (eq 4.26),
# k (eq 4.27), F/(kδ) at the orbit force with δ = 0.04 mm (Table 4.1). Single-plane: chapters 2–3 as the thesis;
# two-plane: chapter 8's full inertia tensor. The strip column reproduces section 4.5 (checked); the thesis's
# ω_n used a mass it does not state (chapter 3), ours uses 7850 kg/m³ × area.

# %%
kts = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)
print(kts.note)
delta = thesis.value("T4.1-delta") * MM
c4 = fluted.chapter4_table(sections, kts.kt, math.radians(phase_deg), imbalance_N, delta)
sp = c4.get("strip", "single-plane")
rec.check("4.43", sp.lumped.Kd / 1e3, 1e-4, label="4.43  strip K_d [N/mm] (single-plane)")
rec.check("4.44", sp.lumped.Kw, 1e-4, label="4.44  strip K_w [N/m]")
rec.check("4.46", sp.lumped.alpha, 1e-4, label="4.46  strip alpha")
rec.check("4.47", sp.lumped.k / 1e3, 1e-4, label="4.47  strip k [N/mm]")
print(c4.table(thesis_label, {nid: thesis.value(nid) for nid in ("4.43", "4.44", "4.45", "4.46", "4.47")}))
print(
    f"Table 4.1 (thesis): alpha {thesis.value('T4.1-alpha'):zg}, k {thesis.value('T4.1-k'):zg} N/mm, omega_n "
    f"{thesis.value('T4.1-wn'):zg} rad/s, F/(k delta) {thesis.value('T4.1-Fn', 0):zg}-{thesis.value('T4.1-Fn', 1):zg} (T4.1-Fn)"
)
rec.set("chapter4_parameters", c4.to_record())

# %% [markdown]
# ## B10.4 — the corrected parameters relative to the thesis drill's strip
# Each section's K_d, ω_n, α, k and F/(kδ) over the strip's single-plane value (the thesis's chain, section 4.5).

# %%
fig, ax = plotting.figure("B10.4", note=f"K_t = {kts.kt:z.1f} N m/rad ({kts.source})", figsize=(8.0, 4.0))
c4.plot_ratios(ax)
plotting.save(fig)

# %% [markdown]
# ## B10.5 — the orbit of fig 4.6 and its hole, on the real section
# `drillcore.orbit.simulate` (eqs 4.40/4.41; ξ, δ, μ of Table 4.1) at `rpm`, `imbalance_N`, `lam`
# with α, k, ω_n of each section and model, beside the thesis's Table 4.1 set; the hole is the last full
# revolution cut by lips of radius D/2 across the force (section 4.2). The largest force of the thesis's force
# sweep (3 N, figs 4.26–4.29) is tabulated too: does the drill still reach the wall?

# %%
table41 = fluted.OrbitSet(
    "Table 4.1",
    thesis.value("T4.1-alpha"),
    thesis.value("T4.1-k") * 1e3,
    thesis.value("T4.1-wn"),
    THESIS_DRILL.diameter / 2,
)
sets = (table41, *c4.orbit_sets())
F_max = thesis.value("T4.1-F", 1)
holes = fluted.orbit_holes(sets, rpm, (imbalance_N, F_max), lam, revolutions)
print(holes.table(rename))
rec.set("orbit_holes", holes.to_record())

# %%
fig, axs = plotting.figure(
    "B10.5",
    note=f"N = {rpm:zg} rpm, F = {imbalance_N:zg} N, lambda = {lam:zg}",
    ncols=2,
    figsize=(11.5, 5.0),
)
holes.plot(axs, {} if run.compare else {"Table 4.1": "thesis drill, Table 4.1"})
plotting.save(fig)

# %% [markdown]
# ## B10.6 — regime boundaries along the speed axis (`drillcore.regimes`)
# The speed claims of section 4.6.6 rest on where the drill leaves the hole and where it stops touching the
# wall. `fluted.speed_regimes` classifies each parameter set above at 16 speeds from 100 to 25000 rpm (F = 1 N,
# λ = 1: the speed sweep of figs 4.62–4.96) and bisects every change of contact class five times
# (`regimes.sweep`): the friction-driven unbounded window and the last speed with wall contact. Each edge is
# printed as its bisection bracket, middle ± half (digits beyond it are not determined).
#
# **Sensitive verdicts.** An orbit that touches the wall goes through the contact switch, where the model is not
# smooth; `regimes.classify` runs it again from a start moved by 10⁻¹² clearance and compares the two orbits. Where
# they come apart by more than 10⁶ times the perturbation (a chaotic transient, a graze, the approach to the
# friction-driven whirl) or end in different classes, the speed is *sensitive*: from rest at the centre the drill
# may settle or whirl out depending on the last bits of the arithmetic, so no class is stated. The table gives the
# swept speeds that enclose the sensitive zone (its own edges are fuzzy: the amplification rises through the limit
# irregularly; the figure shows the bisected bands) and the unbounded bands the grid resolves.

# %%
regime_sets = fluted.speed_regime_table(sets, np.geomspace(100.0, 25000.0, 16), boundary_steps=5)
print(regime_sets.table(rename))
rec.set("speed_regimes", regime_sets.to_record())
fig, ax = plotting.figure("B10.6", note="F = 1 N, λ = 1; hatched: sensitive", figsize=(9.0, 4.2))
regime_sets.plot(ax, rename)
plotting.save(fig)

# %% [markdown]
# ## Which thesis claims survive
# Each claim with the thesis's parameters (Table 4.1, the strip) and on the real section (every flute form and
# model above), the speed claims read off the regime boundaries just computed.

# %%
claims = ch10_claims.surviving_claims(holes, regime_sets, c4, kt)
print(claims.table())
if run.compare:
    rec.set_all(claims)  # claim_counts, lobe_amplitude_ratio
else:
    rec.set("lobe_amplitude_ratio", list(claims.lobe_amplitude_ratio))
rec.claims(claims.records())  # a claim survives when it holds in every real-section case

# %% [markdown]
# ### What changes (the thesis drill; `discrepancies/ch10.md`)
# * **The section.** The strip is the web alone: the circular-flute section has 31 × the strip's I_min, 3.2 × its
#   I_max and 7.7 × its torsion constant; the straight-lip section 12 ×, 2.5 × and 4.6 × (its weak axis 24.8° off
#   the lips).
# * **K_t.** The measured stiffness belongs to the fluted section: predicted/measured 0.94–1.47 (circular) and
#   0.65–1.05 (straight-lip) over the pre-twist bracket with DIN 338 test lengths; the strip explains 8–41 %.
# * **Chapter 4.** K_d rises from 37.1 to 121–376 N/mm, ω_n from 2092 (Table 4.1: 2000) to 3420–5609 rad/s, α falls
#   from 207 (200) to 20–63, k rises from 130 to 382–1001 N/mm, F/(kδ) at 0.2 N falls from 0.038 to 0.005–0.013.
# * **Holes.** The fig 4.6 hole keeps its three lobes, but they are 2–14 % of Table 4.1's (0.4–2.7 nm instead of
#   18.5 nm); at 3 N only one of the four real-section cases still reaches the wall.
# * **Regime boundaries** (F = 1 N, 100–25000 rpm, above): Table 4.1's drill leaves the hole at about 6650–9150 rpm
#   and touches the wall up to about 14 700 rpm, with sensitive (chaotic) speeds on both sides of its whirl window;
#   the strip in the two-plane model is unbounded from about 5200 to 19 100 rpm and sensitive below that, down to
#   about 1300 rpm (bounded or whirling out depending on rounding); none of the four real-section cases has an
#   unbounded window or touches the wall at any speed (the speed maps of every parameter are chapter 9's).

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
