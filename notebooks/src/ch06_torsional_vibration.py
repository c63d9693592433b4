# %% [markdown]
# # Chapter 6 — Nonlinear torsional vibration and bending–torsion coupling of twist drills
#
# Reproduces the figures of chapter 6 of Kadam, *Static and Dynamic Analysis of Twist Drills Subjected to Cutting
# Loads*, from its equations, and measures the chapter's claims.
#
# **Model.** The drill is a torsional spring K_s(t) with its inertia J lumped at the tip, driven by a fluctuating
# cutting torque (eq 6.6):
#
# $$J\ddot\theta + C_d\dot\theta + K_s(t)\,\theta = T\,(1-\lambda\sin\omega t).$$
#
# K_s is K_t on the first half of each spindle revolution and rises on the second, when the drill's vibration is
# in the cutting direction and the work adds stiffness K_c: a step (bilinear, section 6.2.1, eqs 6.2–6.3) or a half
# sine (section 6.2.2, eqs 6.4–6.5). The coupled model (section 6.5, eqs 6.8–6.14) adds the twist θ_c = S/R that the
# lateral displacement S of the drill tip induces (eqs 6.9–6.10), taken from the orbit model of chapter 4 made
# dimensional (X = x δ, t = τ/ω_n): $J\ddot\theta + C_d\dot\theta + K_s(t)(\theta+\theta_c) = T(1-\lambda\sin\omega t)$.
#
# **Readings** (each stated beside its figure and logged in `discrepancies/ch06.md`): the "θ" of the stiffness
# intervals 0 < θ ≤ π, π < θ ≤ 2π is the spindle phase ωt, not the twist; eq 6.5's K_t + K_c sin ωt *lowers* the
# stiffness on π < ωt ≤ 2π (sin < 0) where the text says it rises, so we use K_t + K_c |sin ωt|; eq 6.13 repeats the
# K_c term on θ_c where the first should act on θ, so we integrate K_s(θ + θ_c). J, C_d, T and the torque types A and
# B are not given by the thesis: they are derived or chosen in the parameter table below.
#
# **Numerics** (`drillcore.torsion`). The torsional natural frequency √(K_t/J) is thousands of times the spindle
# frequency (the ratio is printed in the parameter table): the equation is stiff and lightly damped. It is
# integrated by a fourth-order Magnus exponential integrator (error ~2e-11 of θ for piecewise-constant K_s and
# ~2e-8 for the half sine at one step per 1/ω_t; the forcing is interpolated linearly over each step, so it is not
# exact), checked against scipy's Radau, the closed-form solution for piecewise-constant stiffness, and the
# quasi-static limit T(1 − λ sin ωt)/K_s(t) (tests/test_torsion.py). Extremes of θ are resolved through the
# ringing (dense re-integration after every switch, `torsion.response_extremes`), not read off the plotted samples.
# The orbit is `drillcore.orbit.simulate` (chapter 4), not re-implemented here.
#
# Run headless with other parameters, e.g.
# `papermill -k python3 notebooks/ch06_torsional_vibration.ipynb out.ipynb -p rpm 300 -p stiffness_model bilinear -p torque_Nm 15`;
# comparisons with the thesis apply only at the thesis's own values. **Your own drill** (`-p diameter_mm 10 -p web_mm 1.5
# -p pitch_mm 45 -p length_mm 80`): K_t is `kt_Nm_per_rad` if given, else measured at a tested diameter, else the
# chapter-5 fit K_t = c Dⁿ at its D (printed); J follows its section; the orbits of figs 6.10–6.21 use the
# chapter-4 parameters derived from it (`lumped.lumped_parameters`: K_d of chapter 2, ω_n of chapter 3, K_w of eq 4.6)
# instead of Table 4.1, and its lip radius D/2.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
rpm = 100.0  # spindle speed N of figures 6.2-6.14
revolutions = 3.0  # time span of every time plot, in spindle revolutions (the thesis does not state it)
stiffness_model = "half-sine"  # the nonlinear model of figs 6.7, 6.9, 6.12-6.21: half-sine or bilinear
kt_Nm_per_rad = None  # drill torsional stiffness; None: measured at a tested D (13 mm: eq 5.4), else the ch-5 fit c D^n
kc_Nm_per_rad = 100.0  # stiffness added by the work in the cutting direction (eq 6.1, the thesis's choice)
J_kg_m2 = None  # tip inertia; None: the drill lumped at its tip (inertia_section below)
inertia_section = "strip"  # section for J: strip (D x b, as chapters 2-4) or cylinder (solid bar, upper bound)
zeta = 0.07  # torsional damping ratio (Table 4.1's lateral value, reused)
torque_Nm = None  # mean cutting torque T; None: the specific-cutting-force estimate below
feed_mm_per_rev = 0.2  # feed per revolution of the 13 mm drill
kc1_N_per_mm2 = 1350.0  # specific cutting force at a 1 mm chip thickness (ISCAR's material group 1, DIN/ISO 513 and VDI 3323: non-alloy steel < 0.25 % C)
mc = 0.21  # its chip-thickness exponent (same ISCAR table)
point_angle_deg = 118.0  # drill point angle
rake_deg = 0.0  # effective rake angle for the (1 - gamma/100) correction
catalogue_K = 2.22  # material constant of the catalogue formula (low-carbon steel S20C), cross-check
lam_A = 0.5  # torque type A: higher fluctuation, T (1 - 0.5 sin wt)
lam_B = 0.2  # torque type B: lower fluctuation
diameter_mm = 13.0  # drill diameter D (lip radius R: D/2)
web_mm = 2.0  # web thickness b
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P (K_d and omega_n of the orbit at another drill)
E_GPa = 210.0  # Young's modulus (ditto)
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
density_kg_per_m3 = 7850.0  # steel
imbalance_N = 0.2  # orbit imbalance force of figs 6.10-6.14
lam = 1.0  # orbit force modulation of figs 6.10-6.14
coupled_cases = [[200.0, 0.3, 1.5], [200.0, 0.2, 2.0], [200.0, 0.2, 3.0]]  # [rpm, F_N, lambda]: 6.15-17, 6.18-20, 6.21
n_out = 4001  # output samples per time plot

# %%
from drillcore.repro import runs

run = runs.start("ch06_torsional_vibration", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import coupling, torsion
from drillcore.params import MM, rpm_to_rad_s, section_inertias
from drillcore.repro import plotting, report, thesis

plotting.use_style()

drill = run.drill()
own_drill = run.own_drill  # a drill parameter differs from the thesis's
omega = float(rpm_to_rad_s(rpm))
revs = float(revolutions)
t_end = revs * 2 * math.pi / omega
cutting = torsion.CuttingConditions(  # the inputs of the two torque formulas, SI
    feed=feed_mm_per_rev * MM,
    kc1=kc1_N_per_mm2 * 1e6,
    mc=mc,
    point_angle=math.radians(point_angle_deg),
    rake=math.radians(rake_deg),
    catalogue_K=catalogue_K,
)
setup = coupling.DrillTorsion(  # J, C_d and T derived in the open where not given
    drill,
    torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad),  # given, measured at a tested D, or the fit
    kc=float(kc_Nm_per_rad),
    J_given=J_kg_m2,
    inertia_section=inertia_section,
    zeta=zeta,
    torque_given=torque_Nm,
    cutting=cutting,
    omega=omega,
)
torque_lam = {"A": float(lam_A), "B": float(lam_B)}
params = setup.params(torque_lam["A"], stiffness_model)  # eq 6.6: torque type A, the nonlinear stiffness
kt, kc, T, R = params.kt, params.kc, params.mean_torque, drill.diameter / 2
# the chapter-4 orbit of figs 6.10-6.21: Table 4.1 at the thesis drill, else derived from this drill and its K_t
orbit_choice = coupling.chapter4_orbit(drill, kt, derived=own_drill)

# %%
print(setup.table(torque_lam, orbit_choice))  # every parameter, its value, and where it comes from
rec = report.Record(run.stem, run=run)
rec.set("derived", setup.to_record(t_end))
if own_drill:
    print(f"this run's drill: {drill.describe()}; sections: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]}")
    rec.set("drill", setup.drill_record(orbit_choice))
rec.check("5.4a", kt, 5e-6, ref=thesis.value("5.4a", 1), label="K_snc = K_t (eqs 6.1, 6.2)", unit="Nm/rad", digits=6)
rec.check(
    "6.1", kc, 1e-12, label="K_c: an input taken from eq 6.1 (recorded, not a reproduction)", unit="Nm/rad", digits=6
)
rec.check("6.3", kt + kc, 5e-6, label="K_sc = K_t + K_c (eq 6.3)", unit="Nm/rad", digits=6)

# %% [markdown]
# ## Figure 6.1 — Schematic of Drill Torsional Stiffness in Cutting Direction
# Redrawn from the model: the drill's torsional spring K_t between the spindle and the tip inertia J, and the
# work's K_c in parallel, engaged only while the drill twists in the cutting direction (second half of each
# revolution): K_s = K_t, or K_t + K_c.


# %%
fig, ax = plotting.figure("6.1", note="springs in parallel in the cutting direction", figsize=(6.4, 3.6))
torsion.plot_spring_schematic(ax, kt, kc)
plotting.save(fig)

# %% [markdown]
# ## Figure 6.2 — System Torsional Stiffness v/s Time (bilinear, section 6.2.1)
# K_s = K_t for 0 < ωt ≤ π and K_t + K_c for π < ωt ≤ 2π (mod 2π), eqs 6.2–6.3, at the parameters' speed.
#
# ## Figure 6.3 — System Torsional Stiffness v/s Time (linear + half-sine, section 6.2.2)
# K_t, then a gradual half-sinusoidal rise to K_t + K_c and back. **Reading:** eq 6.5 prints K_t + K_c sin ωt on
# π < ωt ≤ 2π, where sin ωt < 0 — that *lowers* the stiffness (dashed, "as printed"), contradicting "the gradual
# increase in stiffness can be represented by a half-sinusoidal curve". We use K_t + K_c |sin ωt| (= K_t − K_c sin ωt
# there).

# %%
tt = np.linspace(0.0, t_end, n_out)
for number, model, note in (
    ("6.2", "bilinear", "eqs 6.2-6.3"),
    ("6.3", "half-sine", "eqs 6.4-6.5 as intended: K_t + K_c |sin ωt|"),
):
    fig, ax = plotting.figure(number, note=f"N = {rpm:zg} rpm; {note}")
    torsion.plot_stiffness(ax, params.replace(model=model), tt)
    plotting.save(fig)
print(
    f"K_snc = {kt:z.3f} Nm/rad, K_sc = {kt + kc:z.3f} Nm/rad; half-sine: mean over a revolution "
    f"{kt + kc / math.pi:z.3f} Nm/rad (bilinear {kt + kc / 2:z.3f})"
)

# %% [markdown]
# ## Figures 6.4, 6.5 — Torque v/s Time, Type A and Type B (N = 100 rpm)
# T(1 − λ sin ωt) with the mean torque T of the parameter table and λ_A > λ_B (the text only says Type A fluctuates
# more than Type B; the two levels are our stated choice).

# %%
for number, typ in (("6.4", "A"), ("6.5", "B")):
    fig, ax = plotting.figure(number, note=f"T = {T:z.2f} N m, λ = {torque_lam[typ]:z.2f}, N = {rpm:zg} rpm")
    torsion.plot_torque(ax, params.replace(lam=torque_lam[typ]), tt, typ, T * (1 + max(torque_lam.values())) * 1.1)
    plotting.save(fig)

# %% [markdown]
# ## Figures 6.6–6.9 — Angular Displacement v/s Time (types A and B, linear and nonlinear stiffness)
# Eq 6.6 from the static twist under the mean torque (the thesis's "initial displacement", θ(0) = T/K_s(0⁺)). The
# dashed line is the quasi-static limit T(1 − λ sin ωt)/K_s(t); the nonlinear figures repeat the linear response
# thin for comparison.

# %%
study = torsion.response_study(
    params, torque_lam, stiffness_model, t_end, n_out
)  # eq 6.6, extremes through the ringing
for number, typ, model in zip(("6.6", "6.7", "6.8", "6.9"), "AABB", ("linear", stiffness_model) * 2):
    note = f"torque type {typ} (λ = {torque_lam[typ]:z.2f}), {model} stiffness, N = {rpm:zg} rpm"
    fig, ax = plotting.figure(number, note=note)
    study.plot_response(ax, typ, model)
    plotting.save(fig)

# %% [markdown]
# ### The claims of section 6.4, measured
# * "Peaks … are suppressed": the largest twist with the nonlinear stiffness against the linear one. Quasi-statically
#   the peak is max over s ∈ [0, 1] of T(1 + λs)/(K_t + K_c s): at s = 1 (3π/2) when λK_t > K_c, giving
#   1 − K_t/(K_t + K_c); at s = 0 when λK_t < K_c, where the peak becomes the mean twist T/K_t. The troughs (first
#   half cycle, K_s = K_t) are untouched. (`torsion.quasi_static_peak_suppression`.) The maxima and minima are those
#   of the response resolved through its ringing (`torsion.response_extremes`), not of the plotted samples.
# * Which reading of "the direction of drill torsional vibration coincides with the cutting direction" carries the
#   claim: read as the sign of θ̇, K_c would act on π/2 < ωt < 3π/2, and quasi-statically the peak at 3π/2 (where
#   θ̇ = 0) would not be suppressed at all — computed in the last columns below. The claim needs the phase reading.
# * "Small amount of phase lag … is result of the viscous damping": the lag of the linear response is
#   arg(K_t − Jω² + iC_dω), computed and compared with the printed scale of the figures.
# * The quasi-static limit: after the start, θ(t) must follow T(1 − λ sin ωt)/K_s(t) to about 2ζω/ω_t.

# %%
print(study.table())
rec.set_all(study)  # section_6_4, phase_lag_rad, phase_lag_s

# %% [markdown]
# ## Figure B6.1 — beyond the thesis: the bilinear stiffness rings at every switch
# The thesis simulates only the half-sine model. With the bilinear step (section 6.2.1) the quasi-static twist jumps
# by T(1 − λ sin ωt)(1/K_t − 1/(K_t + K_c)) at every half revolution, and the drill rings at its torsional natural
# frequency, decaying as exp(−ζω_t t). Left: the type-A response over the span, with every switch resolved (dense
# re-integration after each switch; the output grid alone aliases the ~0.1 ms ringing); right: the first switch at
# ωt = π.

# %%
ring = torsion.ringing_study(params, t_end, study.decay, n_out)
fig, (a1, a2) = plotting.figure("B6.1", note=ring.note(), ncols=2, figsize=(8.4, 4.0))
ring.plot((a1, a2))
plotting.save(fig)
print(ring.table())

# %% [markdown]
# ## The coupled model (section 6.5): the orbit of chapter 4 and θ_c = S/R
# Each case runs the chapter-4 orbit (`drillcore.orbit.simulate`, Table 4.1 parameters — at another drill the
# parameters derived from it, see the parameter table — drill at rest at the hole centre), takes θ_c(t) = δ √(x² + y²)/R on t = τ/ω_n, and integrates eq 6.11 (eq 6.13 as intended) with torque
# type A and the nonlinear stiffness, beside the same run without θ_c. The captions' λ is the orbit's force
# modulation; the torque is type A throughout (the text names no other type for figs 6.14–6.21) — a reading, logged.
# Since the coupling is one-way, the orbits are those of chapter 4.

# %%
cases = {"6.14": (rpm, imbalance_N, lam)}
for number, case in zip(("6.17", "6.20", "6.21"), coupled_cases):
    cases[number] = tuple(float(v) for v in case)
coupled = {}
for number, (n_rpm, F, lo) in cases.items():
    p = orbit_choice.params.replace(rpm=n_rpm, force=F, lam=lo)
    coupled[number] = coupling.simulate_coupled(params, p, revs * 60.0 / n_rpm, radius=R, n_out=n_out, warn=False)
    if not coupled[number].bounded:
        print(
            f"fig {number}: the orbit at N = {n_rpm:zg} rpm, F = {F:zg} N, λ = {lo:zg} is unbounded (friction-driven "
            f"whirl, chapter 4): no coupled torsional response; its lip-locus and θ figures are skipped "
            f"(change coupled_cases / imbalance_N, lam)"
        )


def coupled_figure(number, cr, kind):
    """Figure ``number`` of kind trajectory, locus, uncoupled, coupled or overlap; skipped if the orbit is unbounded."""
    if kind != "trajectory" and not cr.bounded:
        print(f"figure {number} skipped: unbounded orbit")
        return
    fig, ax = plotting.figure(number, note=cr.figure_note(kind), **coupling.COUPLED_LAYOUT[kind])
    cr.plot(ax, kind)
    plotting.save(fig)


# %% [markdown]
# ## Figures 6.10–6.14 — N = 100 rpm, F = 0.2 N, λ = 1
# 6.10: the drill-centre trajectory (x, y) of chapter 4, from rest at the centre; 6.11: the locus of the outermost
# points of both lips (`drillcore.orbit.lip_locus`), after the start-up transient (14 decay times 1/(ξω_n), t > 0.1 s). The lips are normal to
# the imbalance force (section 4.2), so the centre's displacement barely moves them radially: since R/δ = 162.5 (thesis drill) the
# locus is drawn as the radial deviation from the nominal circle, magnified by the factor on the figure. 6.12/6.13: θ without and with the coupling; 6.14: both
# overlapped, with their difference against −θ_c below.

# %%
for number, kind in (("6.10", "trajectory"), ("6.11", "locus"), ("6.12", "uncoupled"), ("6.13", "coupled")):
    coupled_figure(number, coupled["6.14"], kind)
coupled_figure("6.14", coupled["6.14"], "overlap")

# %% [markdown]
# ## Figures 6.15–6.17 — N = 200 rpm, F = 0.3 N, λ = 1.5

# %%
for number, kind in (("6.15", "trajectory"), ("6.16", "locus"), ("6.17", "overlap")):
    coupled_figure(number, coupled["6.17"], kind)

# %% [markdown]
# ## Figures 6.18–6.20 — N = 200 rpm, F = 0.2 N, λ = 2; figure 6.21 — λ = 3

# %%
for number, kind in (("6.18", "trajectory"), ("6.19", "locus"), ("6.20", "overlap")):
    coupled_figure(number, coupled["6.20"], kind)
coupled_figure("6.21", coupled["6.21"], "overlap")

# %% [markdown]
# ### The claims of sections 6.6–6.7, measured
# "The angular displacements for coupled case are always smaller than that for uncoupled case", the plot "shifted
# downward by small amount". Subtracting eq 6.6 from eq 6.11, the difference Δθ = θ_coupled − θ_uncoupled obeys
# J Δθ̈ + C_d Δθ̇ + K_s Δθ = −K_s θ_c whatever the torque, so quasi-statically Δθ = −θ_c = −S/R ≤ 0: the claim holds
# *by construction* (θ_c ≥ 0 enters with the sign of the mean torque's twist) — to within the inertial term
# Δθ + θ_c ≈ (J θ̈_c + C_d θ̇_c)/K_s. That term is largest where the orbit passes near the hole centre (the modulated
# force vanishes for λ ≥ 1): there θ_c is smallest and most sharply curved, and it can exceed θ_c, so Δθ briefly
# turns *positive*. Sampled plots cannot show this; `coupling.coupling_difference` integrates Δθ directly (exact
# θ_c from the orbit) at the integrator's step and at 1 µs around every centre passage. We measure after the first
# lateral transient (t > 20 ms): the bound on |Δθ + θ_c|, the largest Δθ and where, and the mean shift relative to
# the mean twist.


# %%
summaries = {number: cr.summary(t_from=0.02) for number, cr in coupled.items()}
print(coupling.coupling_table(summaries))
rec.set("coupling", {number: s.to_record() for number, s in summaries.items()})

# %% [markdown]
# ## Figure 6.22 — Schematic of Bending-Torsion Coupling
# Redrawn from the model's geometry (the displacement exaggerated): the tip section of radius R displaced by S from
# the hole centre at the instant of the largest S in the 100 rpm case; the drill turns counter-clockwise (ω); the
# static twist under the mean torque lags the rotation; the induced twist θ_c = S/R points with ω and reduces it.

# %%
sketch = coupling.coupling_sketch(coupled["6.14"])  # the largest S of the 100 rpm case
fig, ax = plotting.figure("6.22", note=sketch.note(), figsize=(6.4, 6.0))
sketch.plot(ax)
plotting.save(fig)

# %% [markdown]
# ## Summary and results record

# %%
A, B = (study.claim(typ, stiffness_model) for typ in ("A", "B"))
print(
    f"nonlinear stiffness lowers the peak twist by {100 * A.peak_suppression:z.2f} % (type A) and "
    f"{100 * B.peak_suppression:z.2f} % (type B); troughs unchanged"
)
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
