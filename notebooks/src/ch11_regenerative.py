# %% [markdown]
# # Beyond the thesis — lobed holes as an output: the regenerative drill
#
# In chapter 4 the lobe count is an input. The force is Basile's rotating imbalance modulated three times per
# revolution, (1 − λ sin 3ρτ) e^{iρτ} (eqs 4.18/4.19): at λ = 0 every hole is round, at λ > 0 it has three lobes
# (chapters 7 and 10 of the discrepancy log). The drilling literature explains lobed holes without assuming the
# count: each lip cuts the surface the other lip left half a revolution earlier, so the lateral force depends on the
# drill's position now and half a revolution ago, and that delay can make the centred drill unstable.
#
# **The model** (`drillcore.regen`, its docstring has the derivation). The thesis's drill, eqs 4.40/4.41, exactly
# (ξ, α, k, δ, μ, ω_n of Table 4.1 — at a drill of your own α, k, ω_n of its lumped model, section 4.5 — and the wall
# law H(r−1) b(1+iμ)(1−1/r)z), plus the force of the two lips.
# Lip 1 along e^{iθ}, θ = ρτ + φ + 90° (section 4.2), lip 2 opposite; a lateral displacement changes lip 1's radial
# engagement by h = Re[(z(τ) − z(τ − τ_d)) e^{−iθ}], τ_d = π/ρ, lip 2's by −h, and each lip's force is
# −(K_r + iK_t) h e_lip. Summed over the two lips (both push alike):
#
#   g = −K [D + conj(D) e^{2iθ}],  D = z(τ) − z(τ − τ_d),  K = (K_r + iK_t)/k
#
# — an isotropic regenerative term plus one turning at 2ρ (a coefficient periodic with τ_d). The flank's rubbing
# (Fujii et al. 1986, Part 2) enters the same way with the lip's radial velocity: −G [z' + conj(z') e^{2iθ}].
# In the drill's frame w = z e^{−iθ} = u + iv both are constant: −2K(u + u(τ−τ_d)) − 2G(u' − ρv).
#
# | coefficient | value (default) | source | parameter |
# |---|---|---|---|
# | k_c = K_t, a lip's tangential force per unit radial engagement | (1 − m_c) k_c1 (h/1 mm)^−m_c (D/2) cot κ, h = (f/2) sin κ: 6977 N/mm | Kienzle with chapter 6's k_c1 = 1350 N/mm², m_c = 0.21 (ISCAR), f = 0.2 mm/rev; lip length (D/2)/sin κ, cone projection cos κ | `cutting_stiffness_N_per_mm` (None: this) |
# | K_t/K_r | 1/(r_n cos κ) = 3.88 with r_n = 0.5 | our assumption (no source we could read gives r_n) | `r_n` |
# | flank rubbing C_pd, μ_f | 0 | Fujii Part 2, Bayly 2002 name it; no value available | `process_damping_N`, `mu_f` |
#
# **What the papers say** (their abstracts: the only text we could read; no number of theirs is used): Fujii, Marui &
# Ema 1986, Part 1 (J. Eng. Ind. 108: 157–162, asmedigitalcollection.asme.org): an elliptical, self-excited whirl
# with a phase lag to the revolution, its energy from "the regenerative effect at the major cutting edge, while the
# chisel edge acts to dampen the vibration"; Part 2 (108: 163–168, scilit.com): regenerative chatter of the major edge
# and the flank's friction, a frequency "considerably lower than the natural frequency of the system", and "the odd
# number polygon is produced by the regenerative effect"; Bayly, Lamar & Calvert 2002 (J. Manuf. Sci. Eng. 124:
# 275–285, asmedigitalcollection.asme.org): vibrations "at frequencies near multiples of the rotation frequency, even
# when these are much lower than the system's first natural frequency", a quasi-static model whose unstable modes are
# "retrograde 'whirling' modes"; Roukema & Altintas 2007, Part I (Int. J. Mach. Tools Manuf. 47: 1455–1473, a
# scribd.com copy of its first page): whirling from lateral deflections, the hole wall formed under an imposed whirl.
#
# Run headless with other parameters, e.g. `papermill -k python3 notebooks/ch11_regenerative.ipynb out.ipynb
# -p n_speeds 40 -p n_kc 30 -p n_boundary 60` (a finer chart and boundary: about 15 s); outputs then go to
# `build/runs/<run_name>/`.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
# the drill: alpha, k and omega_n follow from it (section 4.5, drillcore.lumped) at a drill not the thesis's
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P
diameter_mm = 13.0  # drill diameter D (lip radius D/2, lip length)
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
nu = 0.3  # Poisson's ratio
density_kg_per_m3 = 7850.0  # steel
kt_Nm_per_rad = None  # torsional stiffness K_t; None: measured (chapter 5) at a tested diameter, else the ch-5 fit
point_angle_deg = 118.0  # point angle 2 kappa
rpm = 3000.0  # spindle speed of the detailed time-domain case (B11.4)
imbalance_N = 0.2  # imbalance force (eqs 4.18/4.19; fig 4.6)
lam = 1.0  # the thesis model's force modulation (the regenerative runs use 0)
delta_mm = 0.04  # radial clearance (Table 4.1)
mu = 0.25  # friction coefficient at the wall (Table 4.1)
xi = 0.07  # damping ratio (Table 4.1)
alpha = None  # stiffness ratio K_w / K_d; None: Table 4.1's 200 at the thesis drill, else derived from the drill
k_N_per_mm = None  # equivalent stiffness k; None: Table 4.1's 129.9 at the thesis drill, else derived
omega_n_rad_per_s = None  # time scale; None: Table 4.1's 2000 at the thesis drill, else derived
feed_mm_per_rev = 0.2  # feed per revolution (chapter 6)
kc1_N_per_mm2 = 1350.0  # specific cutting force of Kienzle at a 1 mm chip (chapter 6)
mc = 0.21  # Kienzle's exponent (chapter 6)
cutting_stiffness_N_per_mm = None  # a lip's cutting stiffness k_c; None: from the four lines above and D
r_n = 0.5  # edge-normal over tangential specific force (assumed), giving K_t over K_r
process_damping_N = 0.0  # the flank's rubbing force per unit slope of a lip's path
mu_f = 0.0  # the flank's tangential over radial rubbing force
min_rpm = 500.0  # speed range of the chart and the boundary
max_rpm = 25000.0
n_speeds = 12  # speeds of the chart (geometric)
n_boundary = 24  # speeds of the boundary (geometric)
kc_min_N_per_mm = 1.0  # cutting-stiffness range of the chart
kc_max_N_per_mm = 1000.0
n_kc = 8  # cutting stiffnesses of the chart (geometric)
kc_factor = 1.5  # the time-domain runs' k_c over the critical one at each speed
sim_revs = 20  # revolutions of each time-domain run

# %%
from drillcore.repro import runs

run = runs.start("ch11_regenerative", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import delay, lumped, orbit, regen
from drillcore.params import MM
from drillcore.repro import plotting, report

plotting.use_style()
rec = report.Record(run.stem, run=run)
derived, source = dict(alpha=200.0, k_N_per_mm=129.9, omega_n_rad_per_s=2000.0), "Table 4.1"
if run.own_drill:  # section 4.5 for your drill, the one chain (drillcore.lumped), as chapters 4 and 9 do
    lp = lumped.lumped_parameters(run.drill(), kt_Nm_per_rad)
    derived, source = dict(alpha=lp.alpha, k_N_per_mm=lp.k * MM, omega_n_rad_per_s=lp.omega_n), "your drill (4.5)"
    rec.set("lumped", lp.to_record())
given = dict(alpha=alpha, k_N_per_mm=k_N_per_mm, omega_n_rad_per_s=omega_n_rad_per_s)
sim = {n: derived[n] if v is None else v for n, v in given.items()}
drill = orbit.OrbitParams.from_thesis_units(rpm, imbalance_N, lam, delta_mm, mu, xi, **sim)
print(", ".join(f"{n} = {v:z.5g}" for n, v in sim.items()), f"({source} where not given)")
D, kappa = diameter_mm * MM, math.radians(point_angle_deg) / 2.0
kc_est = regen.lip_cutting_stiffness(D, feed_mm_per_rev * MM, kc1_N_per_mm2 * 1e6, mc, 2.0 * kappa)
kc = kc_est if cutting_stiffness_N_per_mm is None else cutting_stiffness_N_per_mm / MM
base = regen.RegenParams(
    drill,
    kc,
    regen.cross_coupling_ratio(2.0 * kappa, r_n),
    process_damping_N,
    mu_f,
    D / 2.0,
)
print(
    f"k_c = {kc * MM:z.1f} N/mm ({'Kienzle' if cutting_stiffness_N_per_mm is None else 'given'}), "
    f"K_t/K_r = {base.cross_coupling:z.3f}: kappa_t = k_c/k = {base.kappa_t:z.2f}, kappa_r = {base.kappa_r:z.2f}"
)
print(
    f"the drill itself: K_d = a k = {drill.a * drill.k * MM:z.2f} N/mm, so k_c / K_d = {kc / (drill.a * drill.k):z.0f}"
)
print(
    f"lips stay in the cut for lateral motions up to (f/2) tan kappa = {feed_mm_per_rev / 2 * math.tan(kappa) / delta_mm:z.1f} clearances"
)
rec.set("params", base.to_record())

# %% [markdown]
# ## The engine's checks (`drillcore.delay`)
# The semi-discretization (first order, Insperger & Stépán 2004) against exact results: the Hayes equation's
# spectral radius (Lambert W) and the limiting width of 1-DOF turning at a lobe minimum (Tlusty's 2kζ(1+ζ)/K_f),
# and the regenerative drill's own spectral radius, in both frames, against its exact characteristic root (Newton on
# the quasi-polynomial of the drill's-frame equation, `delay.characteristic_root`). Second order in the step count.

# %%
checks = [delay.hayes_check(), delay.turning_check()]
case = base.replace(rpm=rpm, cutting_stiffness=10e3)  # 10 N/mm, just past the boundary at the detailed speed
checks += [regen.convergence(case, (20, 40, 80, 160, 320), frame) for frame in regen.FRAMES]
for c in checks:
    print(c.table(), "\n")
rec.set("engine_checks", [c.to_record() for c in checks])

# %% [markdown]
# ## B11.1 — the stability chart
# The centred drill (r < 1, no wall force, no imbalance: the linear, homogeneous part of the model) over speed ×
# cutting stiffness; in each unstable cell the hole its critical mode cuts (colour: odd lobe counts; grey: twice an
# even one, or more than 15). The kinematics: lip 1 sees Re(z e^{−iθ}) = u, so a whirl e^{iωt} cuts n = |ω/Ω − 1|
# waves per revolution — (n − 1)Ω backward or (n + 1)Ω forward; lip 2 cuts the same pattern shifted by π(1 − n),
# identical for odd n, opposite for even n, and over one revolution the two close into the nearest odd number m
# when |n − m| < 0.744, else twice the nearest even one (`regen.hole_lobes`, tested against the envelope).

# %%
grid_rpm = np.geomspace(min_rpm, max_rpm, n_speeds)
chart = regen.stability_chart(base, grid_rpm, np.geomspace(kc_min_N_per_mm, kc_max_N_per_mm, n_kc) / MM, 4)
bound = regen.stability_boundary(base, np.geomspace(min_rpm, max_rpm, n_boundary), regen.studies.KC_GRID, 4)
rec.set("chart", chart.to_record())
rec.set("boundary", bound.to_record())
fig, ax = plotting.figure("B11.1", note=f"Table 4.1 drill, K_t/K_r = {base.cross_coupling:z.2f}", figsize=(8.5, 5.2))
chart.plot(ax, marks={"k_c": kc} if kc <= chart.cutting_stiffness[-1] else None)
if kc > chart.cutting_stiffness[-1]:
    ax.annotate(f"k_c = {kc * MM:z.0f} N/mm: above the chart", (0.02, 0.97), xycoords="axes fraction", va="top")
ax.plot(bound.rpm, bound.critical * MM, "k.", ms=4, label="boundary (Brent)")
ax.legend(loc="lower right", fontsize="small")
plotting.save(fig)
print(f"{'rpm':>8s} {'critical k_c [N/mm]':>20s} {'whirl/Omega':>12s} {'n per lip':>10s} {'hole lobes':>11s}")
for i in range(0, n_boundary, max(1, n_boundary // 8)):
    r = bound.rpm[i]
    print(
        f"{r:z8.0f} {bound.critical[i] * MM:z20.2f} {bound.whirl_frequency[i] / (r * math.pi / 30):+z12.3f} {bound.lip_lobes[i]:z10.3f} {bound.hole_lobes[i]:z11.0f}"
    )

# %% [markdown]
# **At the lips' estimated stiffness** the centred drill is far inside the unstable region at every speed of the
# chart: the critical k_c (4.8–16 N/mm) is a fraction of the drill's own K_d = 37 N/mm, the estimate 6977 N/mm. Its
# critical mode there is the drill's in-cut chatter, at about √(a + 2κ_r) ω_n in the drill's frame (1.7 kHz: the lips
# add 2κ_r to the stiffness along them), growing by many e-folds per revolution — a real drill is held by what this
# model lacks (the chisel edge, the margins, the flank's process damping), so the lips' stiffness stays uncertain:

# %%
est = [
    regen.stability(base.replace(rpm=r), regen.default_steps(base.replace(rpm=r), 4), refine=True)
    for r in (1000.0, 3000.0, 10000.0)
]
for s in est:
    print(
        f"{s.params.orbit.rpm:z6.0f} rpm: growth e^{s.growth_per_rev:z.1f} per revolution, whirl {s.whirl_frequency / s.spindle_frequency:+z.2f} Omega ({s.whirl}), n = {s.lip_lobes:z.2f} per lip"
    )
rec.set("at_estimated_kc", [s.to_record() for s in est])

# %% [markdown]
# ## B11.2 — the whirl frequency at the onset, against the kinematics
# The mode that goes unstable at the boundary whirls **backward** at every speed (Bayly et al.: "retrograde
# whirling modes"), at about the free drill's own frequency √a ω_n (170 Hz; eq 4.37, discrepancy 4.4), so its lobes
# per lip n = ω_r/Ω fall with the speed: it lies on the (n − 1)Ω lines only where n is an integer. The lips do not lock
# the frequency to the rotation in this model: the whirl is the drill's, the delay only selects which speeds grow.
# Between the lines the onset frequency climbs with the speed, and it drops where n per lip passes an odd number
# (there the two lips cut the same pattern, the chip thickness u + u(τ − τ_d) vanishes and the regeneration is weakest).
# (Bayly et al. find frequencies near multiples of the rotation frequency, from a quasi-static model in which the
# cutting and rubbing forces, not the drill's inertia, set the dynamics; with the thesis's K_d and ω_n and no rubbing
# the onset here is the drill's own mode.)

# %%
free_Hz = math.sqrt(drill.a) * drill.omega_n / (2.0 * math.pi)
fig, ax = plotting.figure("B11.2", note=f"onset mode at the boundary; free drill {free_Hz:z.0f} Hz", figsize=(8.5, 5.0))
bound.plot_whirl(ax, free_Hz=free_Hz)
plotting.save(fig)
ok = np.isfinite(bound.critical)
back = np.mean(bound.whirl_frequency[ok] < 0.0)
ratio = -bound.whirl_frequency[ok] / (2.0 * math.pi * free_Hz)
print(f"backward at {back:z.0%} of the {ok.sum()} speeds; |f| / free frequency {ratio.min():z.2f}-{ratio.max():z.2f}")
rec.set("onset_backward_share", float(back))

# %% [markdown]
# ## The time domain against the linear prediction
# `regen.simulate`: compiled DOP853 steps of the delay equation, the delayed position from the continuous extension
# of the earlier steps (tested against `solve_ivp`'s method of steps and against drillcore.orbit at k_c = 0). Here the
# linear equation (no wall, no imbalance) from a 10⁻⁶ offset, at `kc_factor` × the critical k_c of each speed:
# growth per revolution (2 ln ρ_s), the whirl's signed frequency (largest component of z over the second half) and the
# lobes of the hole of the last revolution.

# %%
lin = regen.linear_checks(base, [1000.0, 3000.0, 6000.0, 10000.0], kc_factor, 16)
print(
    f"{'rpm':>6s} {'k_c N/mm':>9s} | {'growth/rev: pred':>17s} {'sim':>7s} | {'whirl/Om: pred':>15s} {'sim':>8s} | lobes pred  cut"
)
for c in lin:
    L, W = c.linear, c.linear.spindle_frequency
    print(
        f"{L.params.orbit.rpm:z6.0f} {L.params.cutting_stiffness * MM:z9.2f} | {L.growth_per_rev:z17.4f} {c.growth_per_rev:z7.4f} | "
        f"{L.whirl_frequency / W:+z15.4f} {c.whirl_frequency / W:+z8.4f} | {L.hole_lobes:10d} {c.hole_lobes:4d}"
    )
rec.set("linear_checks", [c.to_record() for c in lin])

# %% [markdown]
# ## B11.3 — the two mechanisms' holes at the same speeds
# At five of chapter 4's speeds, the same drill and force (F = `imbalance_N`, from rest at the centre): the thesis model
# (λ = `lam`, and λ = 0) and the regenerative model (λ = 0: no lobe count assumed, k_c = `kc_factor` × the critical
# one). The regenerative hole is the last full revolution before the drill first reaches the wall — the hole the
# growing whirl cuts while the model is the linear one above; after that the wall's friction drives the thesis's own
# backward whirl (discrepancy 4.3/4.5), and "stays" says whether the orbit is still in the hole after `sim_revs`.
# The whirl column is the spectrum's peak over that one revolution (a resolution of about one spindle order: it
# reads −1.00 at 10000 rpm where the linear prediction, 1.5 × past the boundary, is −1.07).

# %%
cmp = regen.compare_mechanisms(base, [300.0, 1000.0, 3000.0, 6000.0, 10000.0], kc_factor, sim_revs)
print(cmp.table())
rec.set("mechanisms", cmp.to_record())
fig, axs = plotting.figure(
    "B11.3",
    note=f"F = {imbalance_N:zg} N; red: regenerative (lambda 0), blue: thesis (lambda {lam:zg})",
    ncols=5,
    figsize=(14.0, 3.9),
    projection="polar",
)
M = cmp.plot_holes(axs)
print(f"deviation magnified x{M:z.3g} (1 = the nominal circle)")
plotting.save(fig)

# %% [markdown]
# ## B11.4 — one regenerative run in detail
# At `rpm`: the orbit growing from the start transient to the wall, the largest |z| per half revolution against the
# linear prediction's slope, and the spectrum of z over the revolution before contact with the predicted whirl
# (ρ ± ω_r: the backward component dominates) and the kinematic (n ± 1)Ω.

# %%
crit = regen.stability_boundary(base.replace(lam=0.0), [rpm], regen.studies.KC_GRID, 4).critical[0]
one = base.replace(rpm=rpm, lam=0.0, cutting_stiffness=kc_factor * crit)
pred = regen.stability(one, refine=True)
res = regen.simulate(one, sim_revs * one.tau_per_rev)
fig, axs = plotting.figure(
    "B11.4",
    note=f"{rpm:zg} rpm, k_c = {one.cutting_stiffness * MM:z.2f} N/mm, F = {imbalance_N:zg} N, lambda 0",
    ncols=3,
    figsize=(14.0, 4.4),
)
end = res.first_contact or res.tau_stop
res.plot_trajectory(axs[0], 0.0, end)
res.plot_growth(axs[1], pred.growth_per_rev)
n = pred.lip_lobes
res.plot_spectrum(
    axs[2],
    marks={
        "predicted whirl": pred.whirl_frequency / pred.spindle_frequency,
        f"-(n - 1), n = {n:z.2f}": -(n - 1.0),
        "n + 1": n + 1.0,
    },
)
plotting.save(fig)
print(f"first contact at revolution {res.first_contact / one.tau_per_rev:z.2f}" if res.first_contact else "no contact")
rec.set("detailed", {"prediction": pred.to_record(), "run": res.to_record()})

# %% [markdown]
# ## Sensitivity: the flank's rubbing (Fujii Part 2)
# With the flank's rubbing (C_pd per lip, against the slope of the lip's path; μ_f its friction) the boundary rises
# (process damping stabilises) and the onset whirl slows — the direction Fujii et al. report ("decreased by the
# frictional force"); the count of lobes per lip falls with it. Neither coefficient is known for this drill.

# %%
speeds = [1000.0, 3000.0, 10000.0]
print(f"{'C_pd [N]':>9s} {'mu_f':>5s} | " + " | ".join(f"{r:z6.0f} rpm: k_c,crit  n/lip" for r in speeds))
sens = {}
for cpd, muf in ((0.0, 0.0), (500.0, 0.0), (500.0, 0.25), (2000.0, 0.25)):
    b = regen.stability_boundary(
        base.replace(process_damping=cpd, flank_friction=muf), speeds, regen.studies.KC_GRID, 4
    )
    print(
        f"{cpd:z9.0f} {muf:z5.2f} | "
        + " | ".join(f"{c * MM:z18.1f} {n:z6.2f}" for c, n in zip(b.critical, b.lip_lobes))
    )
    sens[f"{cpd:zg} N, mu_f {muf:zg}"] = b.to_record()
rec.set("rubbing_sensitivity", sens)

# %% [markdown]
# ## B11.5 — where the two mechanisms agree
# The lobe count against the speed: the thesis model's is its force's modulation order at every speed (3 with λ > 0,
# round at λ = 0); the regenerative model's follows the free drill's frequency over the spindle's, n ≈ √a ω_n/Ω + 1
# per lip, odd (or doubled) in the hole. They agree only where that gives three. Fujii et al. report odd polygons;
# here the hole is odd where n per lip lies within 0.744 of an odd number and twice an even number elsewhere.

# %%
fig, ax = plotting.figure(
    "B11.5", note=f"F = {imbalance_N:zg} N; regenerative at {kc_factor:zg} x the critical k_c", figsize=(8.5, 5.0)
)
cmp.plot_lobes(ax, bound)
plotting.save(fig)
i3 = np.flatnonzero(ok & (bound.hole_lobes == 3))  # the band's edges lie between neighbouring boundary speeds
three, R = bound.rpm[i3], [f"{x:z.0f}" for x in bound.rpm]
lo = f"({R[i3[0] - 1]}..{R[i3[0]]})" if i3.size and i3[0] > 0 else f"(<= {R[0]})"
hi = f"({R[i3[-1]]}..{R[i3[-1] + 1]})" if i3.size and i3[-1] < len(R) - 1 else f"(>= {R[-1]})"
span = f"{lo}-{hi} rpm" if i3.size else "no speed of the boundary"
gaps = "" if not i3.size or np.all(np.diff(i3) == 1) else " (not at every speed between)"
print(
    f"the regenerative model predicts a three-lobed hole at {span}{gaps}: {i3.size} of the {ok.sum()} boundary speeds"
)
rec.set("three_lobe_speeds", three.tolist())
odd = np.mean(bound.hole_lobes[ok] % 2 == 1)  # Fujii et al. Part 2: "the odd number polygon"
print(f"odd lobe counts at {odd:z.0%} of the boundary speeds (the others twice an even n per lip)")
rec.set("odd_share", float(odd))

# %% [markdown]
# ## Chapter 4's three lobes, re-read (discrepancy 4.11)
# The thesis: "force imbalance and amplitude modulation factor are major contributors in the formation of three
# lobed holes" (4.6.6.1) and "modulated forcing excitation is responsible for the lobed holes" (7.1 III), with three
# lobes at 100–1000 rpm (4.6.6.1). In its model that is an input: λ = 0 cuts a round hole. The regenerative model
# cuts lobed holes with λ = 0; its count is set by the speed (the free drill's whirl over the spindle's frequency).

# %%
low = [r for r in cmp.rows if r.rpm <= 1000.0]
lobed = [r for r in cmp.rows if r.regen.lobes >= 2]
round0 = sum(r.thesis_round is not None and r.thesis_round.ron_lsc < regen.studies.ROUND for r in cmp.rows)
rec.claims(
    [
        report.Claim(
            "11-lobes-need-the-modulation",
            "4.6.6.1, 7.1 III",
            "modulated forcing excitation is responsible for the lobed holes",
            f"thesis model: round (RON < 1 nm) at lambda 0 at {round0} of {len(cmp.rows)} speeds; regenerative model "
            "(lambda 0): lobed at " + ", ".join(f"{r.rpm:z.0f} rpm ({r.regen.lobes})" for r in lobed),
            not lobed,
        ),
        report.Claim(
            "11-three-lobes-100-1000",
            "4.6.6.1",
            "three-lobed holes at 100-1000 rpm",
            "thesis model (lambda "
            + f"{lam:zg}): "
            + ", ".join(f"{r.rpm:z.0f} rpm {r.thesis.lobes}" for r in low if r.thesis)
            + "; regenerative model (lambda 0): "
            + ", ".join(f"{r.rpm:z.0f} rpm {r.regen.lobes} cut, {r.linear.hole_lobes} predicted" for r in low)
            + f"; it predicts three lobes only at {span}",
            all(r.regen.lobes == 3 for r in low),
        ),
    ]
)

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
