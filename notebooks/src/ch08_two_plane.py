# %% [markdown]
# # Beyond the thesis — the full two-plane model of the pre-twisted drill
#
# Chapters 2 and 3 bend the drill in the plane of the load only, with the second moment
# $I_{zz}(x) = I_{zz}\cos^2(\beta x+\Phi) + I_{yy}\sin^2(\beta x+\Phi)$ of eq 2.14. But the principal axes of a
# twisted strip turn along its length, so in the fixed frame its inertia tensor has a product term,
#
# $$\mathbf I(x) = \begin{bmatrix} I_{zz}(x) & I_{zy}(x)\\ I_{zy}(x) & I_{yy}(x)\end{bmatrix},\qquad
#   I_{zy}(x) = (I_{zz}-I_{yy})\sin(\beta x+\Phi)\cos(\beta x+\Phi)\quad\text{(eqs 2.3, 2.4 with }\theta=\beta x+\Phi),$$
#
# and a load in one plane bends the drill in both. Here we keep it: the curvature vector of the drill under a
# tip load $\mathbf F$ is $\mathbf u''(x) = (L-x)\,\mathbf I(x)^{-1}\mathbf F/E$ (statics), and
# $m\,\ddot{\mathbf u} + (E\,\mathbf I(x)\,\mathbf u'')'' = 0$ (vibration, eq 3.1 with the tensor).
# Dropping $I_{zy}$ recovers chapters 2 and 3 exactly — we check that, and use it as the "single-plane model".
#
# **Frames and signs** (`drillcore.twisted`): $\mathbf u = (v, w)$ along the load ($e_1$) and across it
# ($e_2 = e_x\times e_1$); the section turns from $e_1$ towards $e_2$ for a positive pitch. With the stress
# resultants labelled by the displacement they resist, $m_a = -\int\sigma r_a\,dA$, the law is
# $\mathbf m = E\,\mathbf I\,\mathbf u''$ — symmetric, so $I_{zy}$ pairs with $w''$ in the first row and with
# $v''$ in the second, with the same sign. Positive components move *with* the load (chapter 2 prints the
# along-load deflection of a downward load as negative).
#
# **Routes.** Statics: Gauss–Legendre quadrature of the curvature (the chapter-2 nodes), `solve_bvp` on the
# vector form of the BVP of eq 2.16, and a closed form (for the coupled model $\mathbf I^{-1}$ is a trigonometric
# polynomial in $x$). Vibration: a two-plane Hermite-cubic finite-element model (4 DOF per node $v, v', w, w'$,
# the full tensor at Gauss points), a Legendre–Ritz method (spectral) and shooting on the harmonic ODE
# (the determinant of the free-end conditions, swept in frequency). All physics is in `drillcore.twisted`;
# `tests/test_twisted.py` checks every limit and route, `tests/test_twisted_compare.py` the results this notebook
# prints and draws (each a frozen object with `to_record()` and `plot*` methods).
#
# Run headless with other parameters, e.g. `papermill -k python3 notebooks/ch08_two_plane.ipynb out.ipynb
# -p model single-plane -p pitch_mm 64`. **`model`** switches which model's $K_d$ and $\omega_n$ are carried
# into the chapter-4 orbit rerun (both models are computed and recorded either way). At other parameters the
# outputs go to `build/runs/<run_name>/` and no thesis comparison is made; a new diameter or web without
# `Izz_m4`/`Iyy_m4` takes the D × b strip's inertias, the mass and the lip radius D/2 follow the drill, and K_t is
# `kt_Nm_per_rad` or, left None, `torsion.drill_torsional_stiffness` (measured at a tested diameter, the chapter-5
# fit K_t = c D^n elsewhere; printed below). A drill whose K_w = K_t/r² − K_d is not positive has no lumped
# chapter-4 model: the notebook stops with a ValueError naming the inputs.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
# The drill, in the thesis's units (section 2.3)
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
diameter_mm = 13.0  # drill diameter D (strip width; lip radius D/2 for K_w, eq 4.6)
web_mm = 2.0  # web thickness b (strip thickness)
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
density_kg_per_m3 = 7850.0  # strip density for the mass per length (the thesis does not state its mass)
kt_Nm_per_rad = None  # torsional stiffness K_t; None: measured (chapter 5) at a tested diameter, else the ch-5 fit
load_N = 1.0  # tip load for the stiffness (eq 4.43 uses 1 N)
phase_deg = 0.0  # root phase for K_d and the single-plane omega_n (eq 4.43 uses fig 2.6: Phi 0)
n_modes = 4  # two-plane modes shown
model = "two-plane"  # whose K_d, omega_n feed the chapter-4 rerun: "two-plane" or "single-plane"
# the chapter-4 orbit case (Table 4.1)
rpm = 100.0  # spindle speed N
imbalance_N = 0.2  # imbalance force, F_imbx and F_imby (the case of fig 4.6)
lam = 1.0  # amplitude modulation factor
revolutions = 6.0  # revolutions simulated

# %%
from drillcore.repro import runs

run = runs.start("ch08_two_plane", globals())  # checks every parameter above; prints where this run writes

# %%
import numpy as np

from drillcore import lumped, orbit, torsion
from drillcore import twisted as tw
from drillcore.params import MM, section_inertias
from drillcore.repro import plotting, report, thesis

plotting.use_style()
np.set_printoptions(precision=5)

drill = run.drill()
F, phase = float(load_N), np.radians(phase_deg)
n_modes = run["n_modes"]  # as checked (an integer)
m_strip = drill.mass_per_length()
kt_drill = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)  # measured, the chapter-5 fit, or given
rec = report.Record(run.stem, run=run)
thesis_label = "thesis" if run.compare else "thesis drill"  # thesis numbers beside another drill are the thesis drill's


print(drill.describe())
print(tw.describe_twist(drill))
print(f"mass per length m = {m_strip:z.5f} kg/m;  model carried into chapter 4: {model}")
print(f"Izz, Iyy: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]};  {kt_drill.note}")

# %% [markdown]
# ### Parameters and why
#
# | parameter | value | reasoning |
# |---|---|---|
# | L, P, D, b, E, Izz, Iyy | 96 mm, 56 mm, 13 mm, 2 mm, 210 GPa, 8.0e-12, 357e-12 m⁴ | the thesis drill (section 2.3) |
# | tip load F | 1 N | the thesis's load; both models are linear, so F only scales |
# | root phase Φ for K_d | 0 | eq 4.43 takes K_d from fig 2.6 (Φ = 0) |
# | mass per length m | ρ D b = 0.2041 kg/m | the thesis does not state its mass; the 13 × 2 mm steel strip (ρ = 7850 kg/m³) is the section the stiffness uses |
# | K_t | 5.6992 N m/deg = 326.54 N m/rad | measured (chapter 5, fig 5.9, eq 5.4), an input, not a result; `kt_Nm_per_rad` None takes it from `torsion.drill_torsional_stiffness` |
# | orbit case | N = 100 rpm, F = 0.2 N, λ = 1, ξ = 0.07, δ = 0.04 mm, μ = 0.25 | Table 4.1 and the first case of section 4.6.1 (figs 4.6–4.9); K_d, ω_n (hence α, k) from the model |
#
# The two-plane model has no new parameters: it is the same drill with the term eq 2.15 leaves out.

# %% [markdown]
# ## Verification at the notebook's drill
# The limits and routes `tests/test_twisted.py` checks for many drills, repeated here for this one: the three
# static routes, the switch that drops $I_{zy}$ against chapter 2 (`drillcore.static`), and the three modal
# routes with the switch against chapter 3 (`drillcore.modal`).

# %%
check = tw.verify_routes(drill, m_strip, phase, F, n_modes)
print(check)
assert check.ok, "the routes or the single-plane switch disagree (see the deviations printed above)"
rec.set_all(check)

# chapter 4's parameters of both models (section 4.5), printed below; here so that a drill whose K_w = K_t/r^2 - K_d
# is not positive (no lumped model) stops before the figures, with the inputs to change
r_lip = drill.diameter / 2.0  # the lips reach the drill's radius D/2
pair = lumped.model_pair(drill, kt_Nm_per_rad, phase, f1_single_Hz=check.f_chapter3[0], f1_two_Hz=check.f_ritz[0])

# %% [markdown]
# The thesis's own numbers come out of the single-plane switch (the thesis drill at Φ = 0…135°, figs 2.6–2.9);
# the two-plane values at the same phases are recorded beside them.

# %%
FIGS = {"fig2.6": 0, "fig2.7": 45, "fig2.8": 90, "fig2.9": 135}
tips = tw.tip_cases(drill, FIGS.values(), F)
for fid, case in zip(FIGS, tips.cases):
    label = f"{fid} single-plane switch, Phi = {case.phase_deg:3d} deg"
    rec.check(f"{fid}-single-plane", -case.single[0], 1e-4, number_id=fid, label=label, unit="m")  # skipped elsewhere
    print(case.line())
rec.set_all(tips)

# %% [markdown]
# ## Figure B8.1 — tip deflection against phase for the pitches of figures 2.18–2.24, both models
#
# Along-load tip deflection of the single-plane model (chapter 2, dashed) and the two-plane model (solid), with
# the two-plane model's cross-plane component (dotted), for Φ = 0–180° at each of the seven pitches.
#
# **Why the two-plane drill is about three times softer.** At every station the section's flexibility is
# $\mathbf I^{-1} = n n^T/I_{zz} + t t^T/I_{yy}$ ($n$ the thin direction): it bends easily along $n$ whatever the
# load's direction. The single-plane model replaces $e_1^T\mathbf I^{-1}e_1$ by $1/(e_1^T\mathbf I e_1)$, which is
# smaller (Cauchy–Schwarz) — it is the drill with every section restrained from moving across the load. Averaged
# over many half turns, $\langle 1/(e_1^T\mathbf I e_1)\rangle = 1/\sqrt{I_{zz}I_{yy}}$ while
# $\langle e_1^T\mathbf I^{-1}e_1\rangle = (1/I_{zz}+1/I_{yy})/2$, so the ratio tends to
# $(\sqrt{r}+1/\sqrt{r})/2$ with $r = I_{yy}/I_{zz}$: 3.41 for the thesis strip.

# %%
pitches_fig = {"2.18": 80, "2.19": 64, "2.20": 60, "2.21": 56, "2.22": 52, "2.23": 48, "2.24": 32}
sweep = tw.phase_sweep(drill, pitches_fig.values(), np.linspace(0.0, np.pi, 181), F)
assert sweep.matches_chapter2()
note = f"L = {drill.length / MM:z.0f} mm, F = {F:zg} N; "
note += "dashed: single-plane (ch. 2), solid: two-plane along, dotted: two-plane across"
fig, axes = plotting.figure("B8.1", note=note, nrows=4, ncols=2, figsize=(8.6, 10.4), sharex=True)
sweep.plot(axes.ravel(), pitches_fig)  # drawn in chapter 2's convention: a downward load, a negative deflection
plotting.save(fig)
print(sweep.table())
rec.set_all(sweep)

# %% [markdown]
# ## Figure B8.2 — the drill bends out of the load plane
# Deflection along the drill at Φ = `phase_deg` in both models: the single-plane drill stays in the load plane;
# the two-plane drill follows its turning weak axis, so its deflection winds out of the plane (right: the
# drill's centre line seen from the tip, the load pointing up).

# %%
bend = tw.out_of_plane(drill, phase, F)
note = f"L = {drill.length / MM:zg} mm, P = {drill.pitch / MM:zg} mm, F = {F:zg} N, Φ = {phase_deg:zg}°"
fig, (ax, ax2) = plotting.figure("B8.2", note=note, ncols=2, figsize=(8.6, 4.2), gridspec_kw={"width_ratios": [1.6, 1]})
bend.plot_along(ax)
bend.plot_end_view(ax2)
plotting.save(fig)
print(bend)
rec.set_all(bend)

# %% [markdown]
# ## Figure B8.3 — the characteristic end-deflection curve (figure 2.27) in both models
#
# Tip deflection at the characteristic phase of each length (chapter 2's `characteristic_phase`): the thesis
# reading (Φ_c = βL mod 180°, which reproduces the transition zones the thesis describes) and the physical one
# (the load fixed to the tip section, Φ_c = −βL mod 180°; see discrepancy 2.5). In the two-plane model the
# transition zones of the thesis reading remain but shrink relative to the deflection, and under the physical
# reading a shorter drill is again always stiffer.

# %%
char = tw.characteristic_curves(drill, F)
assert char.matches_chapter2()
shade_note = f"one pitch (0–{abs(drill.pitch) / MM:zg} mm) shaded" if drill.twisted else "untwisted"
shade_note = "thesis range 0–56 mm shaded" if run.compare else shade_note  # fig 2.27's: one pitch of the thesis drill
fig, ax = plotting.figure("B8.3", note=f"P = {drill.pitch / MM:z.0f} mm; {shade_note}")
char.plot(ax)
plotting.save(fig)
print(char)
rec.set_all(char)

# %% [markdown]
# ## Figure B8.4 — natural frequencies against pitch, both models
#
# The first four two-plane frequencies (independent of the root phase: turning the whole drill about its axis
# changes nothing) against the first two of the single-plane model of chapter 3, which *do* depend on Φ — the band
# shows the range of f1 over Φ = 0, 30, …, 150°, the lines Φ = `phase_deg`. Untwisted limits at the right; the many-turn limits
# are uniform beams with $I = \sqrt{I_{zz}I_{yy}}$ (single-plane) and $I = 2/(1/I_{zz}+1/I_{yy})$ (two-plane,
# each value a pair). The two-plane frequencies come in pairs split by the twist; each mode moves in both planes.

# %%
freqs = tw.frequency_sweep(drill, m_strip, phase, n_modes)
fig, ax = plotting.figure("B8.4", note=f"L = {drill.length / MM:z.0f} mm, m = {m_strip:z.4f} kg/m")
freqs.plot(ax, phase_deg)
plotting.save(fig)
print(freqs)
rec.set_all(freqs)
by_pitch = tw.pitch_frequencies(drill, m_strip, pitches_fig.values(), phase)
print(by_pitch.table())
rec.set_all(by_pitch)

# %% [markdown]
# ## Figure B8.5 — mode shapes in both planes
# The first two-plane modes (v along the reference direction, w across it, Φ = `phase_deg`) and the first two
# single-plane modes of chapter 3 (in the reference plane only). In the two-plane model every mode moves in both
# planes: the drill vibrates along its turning weak axis.

# %%
ms2 = tw.mode_shapes(drill, m_strip, n_modes, phase)
ms1 = tw.mode_shapes(drill, m_strip, 2, phase, coupling=False)
note, ncols = f"P = {drill.pitch / MM:z.0f} mm, Φ = {phase_deg:zg}°", (n_modes + 1) // 2
fig, axes = plotting.figure("B8.5", note=note, nrows=2, ncols=ncols, figsize=(8.6, 6.0), sharex=True, squeeze=False)
ms2.plot_modes(axes, ms1)
plotting.save(fig)
print(ms2.tip_table())
rec.set("mode_tip_cross_fraction", ms2.cross_fraction)

# %% [markdown]
# ## Figure B8.6 — tip receptance against forcing frequency (the sweep of figure 3.1), both models
# Tip displacement per unit harmonic tip force along the load (Φ = `phase_deg`), undamped, from the FE models;
# the two-plane response also has a cross-plane component. The single-plane peaks are chapter 3's frequencies;
# the two-plane ones are about half of them, and the load along e₁ excites all four two-plane modes, each of which
# moves at the tip along its own direction (printed above), none confined to the load plane.

# %%
H = tw.receptance(drill, m_strip, phase, check.f_chapter3[1])  # fig 3.1's 3 kHz, or well past this drill's f2
fig, ax = plotting.figure("B8.6", note=f"P = {drill.pitch / MM:z.0f} mm, Φ = {phase_deg:zg}°, m = {m_strip:z.4f} kg/m")
H.plot(ax, check.f_ritz, check.f_chapter3)
plotting.save(fig)
print(H)

# %% [markdown]
# ## Figure B8.7 — where the single-plane model holds
#
# Relative error of the single-plane tip deflection, δ₁/δ₂ − 1, (a) over pitch and root phase for this section
# and (b) against the section's anisotropy Iyy/Izz at this pitch (Φ = `phase_deg`), with the error of the first
# natural frequency beside it. The single-plane model is within 1 % only where the product term vanishes along
# the whole drill — a nearly untwisted strip loaded within about a degree of a principal axis (the narrow bands
# near Φ = 0 and 90° for P ≫ L, centred where the mean orientation of the section is principal) — or where the
# section is nearly isotropic (printed below: Iyy/Izz of about 1.3 for 1 % and 2.6 for 10 % at the thesis
# pitch); for a twist drill's strip it misses by a factor of about three.

# %%
err = tw.single_plane_error(drill, m_strip, phase, F)
note = f"L = {drill.length / MM:z.0f} mm; contours at 1 % and 10 %"
fig, (ax, ax2) = plotting.figure("B8.7", note=note, ncols=2, figsize=(9.0, 4.4))
err.plot_map(ax)
err.plot_anisotropy(ax2)
plotting.save(fig)
print(err.table(check.tip_error, check.f1_error))
rec.set_all(err)

# %% [markdown]
# ## K_d and ω_n for chapter 4, and one orbit rerun
#
# Section 4.5 takes the lateral stiffness $K_d$ = 1 N / |tip deflection at Φ = 0| from chapter 2 (eq 4.43) and
# $\omega_n$ from the first natural frequency of chapter 3 (eq 4.45), then $K_w = K_t/r^2 - K_d$ (eq 4.6),
# $\alpha = K_w/K_d$ (eq 4.26) and $k = 4K_dK_w/(\sqrt{K_d}+\sqrt{K_w})^2$ (eq 4.27). We compute them with both
# models (same drill, same mass per length, same measured $K_t$). $K_d$ is the along-load stiffness, the one the
# force does work against; the tip of the two-plane drill also moves across the load, and its 2 × 2 tip stiffness
# has principal values shown beside it — the lumped model's isotropic spring is itself an approximation there.

# %%
rec.set("chapter4_parameters", pair.to_record())
rec.set("Kt_Nm_per_rad", kt_drill.kt)
rec.set("adopted_model", model)
rec.set("adopted_Kd_N_per_m", pair.model(model).Kd)
rec.set("adopted_omega_n_rad_per_s", pair.model(model).omega_n)
Kd_ch4 = pair.single.Kd * MM
rec.check("4.43-single-plane", Kd_ch4, 1e-4, number_id="4.43", label="4.43 K_d, single-plane switch", unit="N/mm")
refs = [thesis.value(n) for n in ("4.43", "4.45")] + [thesis.value("4.44") * MM]
refs += [thesis.value("4.46"), thesis.value("4.47"), float("nan")]  # in the table's units; no lumped mass stated
print(f"K_t = {kt_drill.kt:z.3f} N m/rad, lip radius r = {r_lip / MM:z.2f} mm, m = {m_strip:z.4f} kg/m", end=" ")
print(f"(m L = {1e3 * m_strip * drill.length:z.3f} g)")
print(pair.table(refs, thesis_label))
ranges = tw.phase_ranges(drill, m_strip, check.f_ritz[0])
print(ranges)
rec.set_all(ranges)
print(
    f"the thesis's omega_n = {thesis.value('3.3a'):zg} Hz (eq 4.45) used a mass it does not state (chapter 3);", end=" "
)
print(f"Table 4.1 rounds it to {thesis.value('T4.1-wn'):zg} rad/s")

# %% [markdown]
# ### The orbit case rerun
#
# One chapter-4 case (`rpm`, `imbalance_N`, `lam`; the rest from Table 4.1) with the thesis's
# Table 4.1 parameters (α = 200, k = 129.9 N/mm, ω_n = 2000 rad/s) and with α, k, ω_n from the `model` chosen in the
# parameters cell (the other model's rerun is recorded too). `drillcore.orbit.simulate` integrates eqs 4.40/4.41;
# the hole metrics are chapter 4's.

# %%
# the Table 4.1 set is the thesis drill's: beside another drill it is labelled so, and its hole is cut by the
# thesis drill's lips (r = 6.5 mm); the two models' sets are this drill's (r = D/2)
t41 = orbit.OrbitParams()  # the Table 4.1 set: OrbitParams' defaults
table41 = dict(alpha=t41.alpha, k=t41.k, omega_n=t41.omega_n)
sets = [("thesis Table 4.1", "thesis Table 4.1" if run.compare else "thesis drill, Table 4.1", table41)]
sets += [(name, name, pair.model(name).orbit_fields()) for name in lumped.MODELS]
radius = {"thesis Table 4.1": orbit.THESIS_LIP_RADIUS, **{n: r_lip for n in lumped.MODELS}}
rerun = dict(rpm=rpm, force=imbalance_N, lam=lam)
reruns = orbit.orbit_reruns([(n, lab, orbit.OrbitParams(**rerun, **s), radius[n]) for n, lab, s in sets], revolutions)
note = f"N = {rpm:zg} rpm, F = {imbalance_N:zg} N, λ = {lam:zg}, "
note += f"{revolutions:zg} revolutions; carried model: {model}"
fig, ax = plotting.figure("B8.8", note=note, figsize=(6.4, 6.6))
reruns.plot(ax, model)
plotting.save(fig)
print(reruns.table())
rec.set_all(reruns)

# %% [markdown]
# At the default case (100 rpm, F = 0.2 N) the drill is driven far below resonance (ρ = ω/ω_n ≈ 0.005), so the
# orbit is nearly the static response F/K_d turning with the force: the two-plane drill, 3.4 times softer, swings
# 3.4 times further (0.91 δ instead of 0.27 δ — close to the wall, where the thesis's parameters keep it well
# clear). The hole the lips leave is a second-order effect of that excursion: the lips lie across the force
# (section 4.2), so a centre displacement along the force barely moves the lip corners radially; what remains is
# |c|²/2R plus the small damping lag of the drill behind the force (∝ ξρ). That is why the hole metrics also
# depend on ω_n (the thesis's α, k and our single-plane ones agree, their ω_n do not). With the two-plane
# parameters the oversize and the out-of-roundness are about eight times the single-plane ones; the hole keeps
# its three lobes.

# %% [markdown]
# ## The table of differences
#
# Every number above with both models side by side: the single-plane model's error relative to the two-plane
# model, and where it stands (within 1 %, within 10 %, or worse). "Thesis" is the thesis's printed value where it
# states one (computed with the single-plane model).

# %%
rows = [*tips.differences([-thesis.value(fid) for fid in FIGS]), check.across_difference(), *sweep.differences()]
rows += [*by_pitch.differences(), *check.frequency_differences(), *pair.differences(refs), *reruns.differences()]
table = tw.DifferenceTable.of(rows)
print(table.table(thesis_label))
rec.set_all(table)

# %% [markdown]
# ## Summary and results record

# %%
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
