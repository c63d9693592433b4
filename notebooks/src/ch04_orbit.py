# %% [markdown]
# # Chapter 4 — Orbital dynamics of the drill in an oversize hole (lobed holes, wandering)
#
# Reproduces the computed figures of chapter 4 of Kadam, *Static and Dynamic Analysis of Twist Drills
# Subjected to Cutting Loads* (4.6–4.57, 4.62–4.96 with the τ windows 4.85.1–4.85.8 and 4.96, and 4.98),
# redraws the schematics 4.1–4.5.2 from the model, derives the simulation parameters of section 4.5 from
# chapters 2, 3 and 5, and turns each orbit into hole-quality numbers that test the text's claims.
#
# **Model** (section 4.4, eqs 4.40/4.41). With x = X/δ, τ = ω_n t, ρ = ω/ω_n and z = x + iy,
#
# $$\ddot z + 2\xi\dot z + a z + H(r-1)\, b\,(1+i\mu)\Big(1-\frac1r\Big) z = \frac{F}{k\delta}\,[1-\lambda\sin 3\rho\tau]\,e^{i(\rho\tau+\phi)},
# \qquad a=\frac{(1+\sqrt\alpha)^2}{4\alpha},\ b=\frac{(1+\sqrt\alpha)^2}{4}$$
#
# (eqs 4.37/4.38, Basile's modulated rotating force eqs 4.18/4.19, Heaviside contact eq 4.9). The friction
# sign is that of eq 4.41 (see "Friction sign" below). The drill starts at rest at the hole centre.
#
# **Integration** (`drillcore.orbit.simulate`): free flight (r < 1) is a linear oscillator driven by three
# rotating harmonics and is propagated *exactly* in closed form; the instant it reaches the wall is a root of
# that closed form. In contact an 8th-order embedded Runge–Kutta pair (DOP853's coefficients) integrates the
# smooth contact law and its continuous extension locates the exit. No step straddles r = 1, where the
# stiffness jumps by 1 + α ≈ 200 (the contact loop runs compiled with numba, a dependency,
# `drillcore/orbit/kernel.py`; the Python loop is the fallback and the reference it is tested against: they
# agree to rounding). An independent route (`simulate_reference`: `solve_ivp` on eqs 4.40/4.41 as printed, restarted at each located switch) and convergence under a 10× tighter tolerance are shown below.
#
# **Spans.** The thesis gives τ windows only for 4.85.x and 4.96. We use one span for every sweep,
# τ = 0 … `tau_end` = 2400 (two revolutions at 100 rpm, 280 at 14000 rpm); the windows are cut from the same runs.
#
# **Lip locus.** The outer corner of each lip is the centre displacement δ·z carried on the lip radius
# R = D/2 turned with the drill. Section 4.2 puts the imbalance direction R *perpendicular* to the lips, so the
# lips are at ±90° from the force (`lip_angle_deg = 90`). Since R/δ = 162.5 the locus at true scale is a circle:
# we plot R + M·(radial deviation) with the magnification M written on each figure (`true_scale = True` for M = 1).
# The hole is the envelope of both lips, per revolution.
#
# Run headless with other parameters, e.g.
# `papermill -k python3 notebooks/ch04_orbit.ipynb out.ipynb -p run_name mine -p imbalance_N 2 -p rpm 5000`
# (outputs go to `build/runs/mine/`), or one orbit in a few seconds with `-p cases single`. At the thesis drill
# α, k and ω_n are Table 4.1's unless given (or `use_derived`); at any other drill they are derived from it
# (section 4.5, with K_t measured or from the chapter-5 fit). Thesis comparisons and the claim verdicts apply
# only at the thesis's own values; an orbit that leaves the hole is reported unbounded, not an error.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
cases = "figures"  # "figures": the thesis's 102 figure cases; "single": one orbit at rpm, imbalance_N, lam (fast)
show_inline = True  # show every figure in the notebook too (False: only write the figures, a little faster)
# Simulation parameters in the units of Table 4.1
xi = 0.07  # damping ratio
alpha = None  # stiffness ratio K_w/K_d; None: Table 4.1's 200 (rounds 207.06) at the thesis drill, else derived
k_N_per_mm = None  # equivalent stiffness k [N/mm]; None: Table 4.1's 129.9 at the thesis drill, else derived
omega_n_rad_per_s = (
    None  # time scale omega_n [rad/s]; None: Table 4.1's 2000 (rounds 2092.3) at the thesis drill, else derived
)
delta_mm = 0.04  # radial clearance
mu = 0.25  # friction coefficient at the wall
phi_rad = 0.0  # phase of the rotating force
use_derived = False  # True: alpha, k, omega_n derived from chapters 2, 3, 5 even at the thesis drill
# The sweeps of section 4.6 (their base values), and the single case
rpm = 100.0  # speed of the force, lambda and combined sweeps (4.6.1-4.6.3) and of the single case
imbalance_N = 1.0  # imbalance force of the speed sweep (4.6.6) and of the single case
lam = 1.0  # lambda of the force and speed sweeps and of the single case
tau_end = 2400.0  # one span for every sweep, in tau (omega_n t)
tol = 1e-11  # local error tolerance of the contact steps (free flight is exact)
check_convergence = True  # re-run every case at tol/10 and report the change in x, y
# Lip locus and hole
lip_angle_deg = 90.0  # lips relative to the imbalance direction R (section 4.2: perpendicular)
true_scale = False  # lip loci at true scale instead of magnified radial deviation
# The drill (chapter 2/3/5 inputs of the derived parameters; the lip radius is diameter_mm / 2)
length_mm = 96.0
pitch_mm = 56.0
diameter_mm = 13.0
web_mm = 2.0
E_GPa = 210.0
Izz_m4 = None  # None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
density_kg_per_m3 = 7850.0
kt_Nm_per_rad = None  # torsional stiffness K_t; None: measured (chapter 5: 5.6992 N m/deg at 13 mm), else the D^n fit

# %%
from drillcore.repro import runs

run = runs.start("ch04_orbit", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import matplotlib
import numpy as np

from drillcore import orbit, torsion
from drillcore.orbit import OrbitParams
from drillcore.params import MM, section_inertias
from drillcore.repro import ch04_cases as ch4
from drillcore.repro import ch04_claims, plotting, report
from drillcore.repro import ch04_figures as ch4f

plotting.use_style()
matplotlib.rcParams["figure.max_open_warning"] = 0  # ~100 figures stay open for the inline display
np.set_printoptions(precision=5)

drill = run.drill()
R_lip = drill.diameter / 2.0  # the lip radius follows the drill
lip_angle = math.radians(lip_angle_deg)
rec = report.Record(run.stem, run=run)
figures_mode = cases == "figures"
thesis_drill = ch4.is_thesis_drill(run)
if not thesis_drill:
    print(drill.describe())
    print(
        f"lip radius R = D/2 = {R_lip / MM:zg} mm; inertias: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]}"
    )
ch4.warn_outside_table(rpm, imbalance_N, lam)

# %% [markdown]
# ## Section 4.5 — the simulation parameters, derived
#
# K_t from the measured torsion slope of chapter 5 (an input: measured data, eq 4.42; at another diameter the
# chapter-5 fit K_t = c Dⁿ, or `kt_Nm_per_rad`); K_d = 1 N / the chapter-2 tip deflection at Φ = 0 (eq 4.43);
# K_w = K_t/r² − K_d (eq 4.6, r = D/2); α and k by eqs 4.26–4.27; ω_n = 2π f₁ of the chapter-3 eigenproblem for
# the D × b steel strip. Table 4.1 then *rounds* α and ω_n.

# %%
kts = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)
given = {"alpha": alpha, "k_N_per_mm": k_N_per_mm, "omega_n_rad_per_s": omega_n_rad_per_s}
try:
    der = orbit.derived_parameters(drill, kt=kt_Nm_per_rad)  # K_t as kts (its note kept); m from the material
except ValueError as e:
    if any(v is None for v in given.values()):
        raise
    der = None
    print(f"not derived ({e}); alpha, k_N_per_mm and omega_n_rad_per_s are given")
if der is not None:
    rec.set("derived", der.to_record())
    print(ch4.derived_table(der, thesis_drill, kts.note))
    ch4.check_derived(rec, der)

# alpha, k, omega_n of the simulations: given; else Table 4.1 at the thesis drill; else derived from the drill
sim, source, said, src_word = ch4.simulation_values(given, der, use_derived or not thesis_drill, thesis_drill)
print(said)
base = OrbitParams.from_thesis_units(
    rpm=rpm,
    imbalance_N=imbalance_N,
    lam=lam,
    delta_mm=delta_mm,
    mu=mu,
    xi=xi,
    alpha=sim["alpha"],
    k_N_per_mm=sim["k_N_per_mm"],
    omega_n_rad_per_s=sim["omega_n_rad_per_s"],
    phi=phi_rad,
)
print(
    f"simulated with alpha = {base.alpha:z.4f}, k = {base.k / 1e3:z.4f} N/mm, omega_n = {base.omega_n:z.4f} rad/s "
    f"({src_word}); a = K_d/k = {base.a:z.6f}, b = K_w/k = {base.b:z.4f}"
)

# %% [markdown]
# **F/(kδ) and ω (Table 4.1).** The table's non-dimensional force range 0.035–0.8956 for F = 0.2–3.0 N is
# recomputed from its own k and δ; ω = 2πN/60 for N = 100–25000 rpm.

# %%
print(ch4.check_table_4_1(rec, base))  # records F_over_k_delta and checks every row of Table 4.1

# %% [markdown]
# ## The model's own consistency: which natural frequency does the simulated drill have?
#
# Eq 4.34 divides by Mω_n², eq 4.36 by k. With k ≠ K_d the free drill of eqs 4.40/4.41 does not oscillate at
# ω_n but at √(K_d/k)·ω_n; in contact at √((K_d+K_w)/k)·ω_n. The forcing (1 − λ sin 3θ)e^{iθ} has components
# at ρ, 4ρ and −2ρ, so resonances sit where ρ, 4ρ or 2ρ meets √(K_d/k).

# %%
rec.set("model_frequencies", orbit.model_frequencies(base).to_record())
print(ch4.frequencies_text(base, thesis_drill))

# %% [markdown]
# ## Friction sign
#
# Eq 4.41 has +μx in the y equation; eq 6.8 has −μx. The drill turns counter-clockwise, so at the contact
# point its surface slides over the wall in +θ; friction on the drill opposes that, i.e. points in −θ =
# (sin θ, −cos θ). The wall force on the drill is then −K_w(r−δ)[(cos θ, sin θ) + μ(−sin θ, cos θ)], whose
# y-component −K_w(r−δ)(sin θ + μ cos θ) is what eq 4.41 writes (+μx on the left-hand side). Eq 6.8's sign
# would make friction push the drill forward, along the sliding. We use eq 4.41.

# %%
f_contact = orbit.rhs_4_40(base, "contact")
s = f_contact(0.0, [1.01, 0.0, 0.0, 0.0])
print(
    f"drill pressed 0.01 clearance into the wall at theta = 0, at rest: wall friction accel. y'' = "
    f"{s[3] + 0.0:+z.5f} (-mu b (r-1) = {-base.mu * base.b * 0.01:+z.5f}); clockwise, against the sliding"
)

# %% [markdown]
# ## The simulations
#
# Every case of section 4.6 over τ = 0 … `tau_end`, with (with `check_convergence`) the change in x, y on a grid
# of step 0.05 when the tolerance is made 10× tighter, printed as a bound (< 1e-8, < 1e-6); the values and step
# counts are in the results record. A case whose change reaches 1e-6 is reported as "sensitive (chaotic) after
# τ = …" (the τ where it first does) rather than stopping the notebook: some parameter sets the notebook accepts
# (e.g. 1200 rpm, F = 3 N, λ = 3) are chaotic, and no tolerance makes a long span of them converge. At the
# thesis's own values every case is converged to 1e-6 over its whole figure span (checked in
# `tests/test_notebooks_ch04.py` and, at 100× tighter tolerance, `tests/test_orbit.py`).

# %%
cs = ch4.thesis_cases(base, rpm, imbalance_N, lam)  # the sweeps of section 4.6 (and the 9000 rpm whirl)
runner = ch4.CaseRunner(tau_end, tol, check_convergence, R_lip, lip_angle)  # each orbit once
all_params = cs.all() if figures_mode else [base]  # cases = "single": the one orbit below
print(runner.run_all(all_params))
if check_convergence:
    conv_rows = runner.convergence_record(all_params)
    rec.set("convergence", conv_rows)
    rec.set("convergence_max_dxdy", max(c.max_dxdy for c in runner.conv.values()))
    print(runner.convergence_text(conv_rows))

# %% [markdown]
# **Second route.** The 100 rpm and 14000 rpm cases against `solve_ivp` (DOP853, rtol 1e-11) on eqs 4.40/4.41
# as printed, restarted at each located switch, over the first 600 τ.

# %%
for p in (cs.speed[100.0], cs.speed[14000.0]) if figures_mode else (base,):
    d = ch4.second_route(runner[p], 600.0)
    word = "< 1e-8" if d < 1e-8 else "< 1e-6" if d < 1e-6 else "ABOVE 1e-6"
    print(f"{p.label():<38s} max |dx|, |dy| against solve_ivp: {word}")
    rec.set(f"second_route_{int(p.rpm)}rpm", d)

# %% [markdown]
# ## Plotting helpers
# One helper per figure kind (`drillcore.repro.ch04_figures`, around the results' own `plot_trajectory` and
# `plot_lip_locus`; the physics is in `drillcore.orbit`). Trajectories are in clearances (x = X/δ) with the wall
# r = 1 drawn; loci in mm, magnified radial deviation.

# %%
opts = ch4f.FigureOptions(radius=R_lip, lip_angle=lip_angle, true_scale=true_scale, show_inline=show_inline)

# %% [markdown]
# ## Hole metrics
# Per revolution: the hole profile r(θ) (largest radius either lip reaches at each of 720 angles), its
# dominant lobe count (FFT, n ≥ 2), the 3-lobe amplitude, out-of-roundness about the least-squares circle
# (and the minimum zone for the last revolution), the least-squares centre offset, and the share of the
# harmonic power above n = 5 ("polygonality", sharp corners). Tables give the last revolution and the spread
# over the revolutions after the first (shape changing with depth). (`CaseRunner.summary` and `.table` in
# `drillcore.repro.ch04_cases`.)

# %% [markdown]
# ## One orbit (`cases = "single"`)
# The orbit at the parameters cell's `rpm`, `imbalance_N`, `lam` (and every other parameter above): its trajectory,
# the lip locus, the hole profile of its last revolution and the hole metrics, in a few seconds. The plots are
# shown here, not written as thesis figures; the numbers go to the record under `single`. (Nothing happens here
# when `cases = "figures"`, the thesis's sweeps below.)

# %%
if not figures_mode:
    s1, line = runner.single_record(base, source, lip_angle_deg)
    rec.set("single", s1)
    print(line)
    runner.table("hole metrics, the single case", [base])
    ch4f.single_case_figure(runner[base], opts)

# %% [markdown]
# ## Figures 4.1–4.5.2 — schematics redrawn from the model
#
# Drawn with the model's own quantities (clearance exaggerated): the bilinear wall of eqs 4.7–4.12, the lumped
# mass with the rotating imbalance direction R, the lips and the displacement-induced twist ψ = S/r of eq 4.1,
# and the free body of eqs 4.13–4.17 with friction in −θ.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    print(ch4f.schematics(base, drill, show_inline))

# %% [markdown]
# ## Figures 4.6–4.29 — effect of the imbalance force (N = 100 rpm, λ = 1, F = 0.2 … 3.0 N)
# τ = 0 … 2400 (two revolutions). Below K_dδ/(1+λ) = 0.74 N the drill never touches the wall.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    for F, first in ch4.SWEEP_F:
        ch4f.case_figures(runner[cs.force[F]], first, opts)
    rows_F = runner.table(
        "hole metrics, force sweep (last revolution; spread over revolutions 2..)", list(cs.force.values())
    )

# %% [markdown]
# ## Figures 4.30–4.49 — effect of the amplitude modulation factor (N = 100 rpm, F = 0.2 N, λ = 1 … 5)
# At 0.2 N the peak force (1 + λ)F ≤ 1.2 N stays below K_dδ = 1.49 N: none of these orbits reaches the wall,
# so they are the exact closed-form solution of the linear oscillator.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    for L, first in ch4.SWEEP_LAM:
        ch4f.case_figures(runner[cs.lam[L]], first, opts)
    rows_lam = runner.table("hole metrics, lambda sweep", list(cs.lam.values()))

# %% [markdown]
# ## Figures 4.50–4.57 — combined effect (N = 100 rpm, λ = 3, F = 0.4, 0.7, 1.0 N)

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    ch4f.case_figures(runner[cs.comb[0.4]], "4.50", opts)
    ch4f.case_figures(runner[cs.comb[0.7]], "4.54", opts, kinds=("traj", "locus"))
    ch4f.case_figures(runner[cs.comb[1.0]], "4.56", opts, kinds=("traj", "locus"))
    rows_comb = runner.table("hole metrics, combined lambda = 3", list(cs.comb.values()))

# %% [markdown]
# ## Figures 4.62–4.96 — effect of the forcing frequency (F = 1 N, λ = 1, N = 100 … 25000 rpm)
#
# Figure 4.75's caption repeats 4.76's ("on time scale"); the text (section 4.6.6.2) treats 4.75 as the 2-D
# locus at 3000 rpm, which is what we draw. Figure 4.90's caption says 18000 rpm but it opens the 25000 rpm set
# (4.90–4.93); we draw 25000 rpm. The τ windows 4.85.1–4.85.8 (14000 rpm) and 4.96 (20000 rpm) are cut from the
# same runs; each window's orbit shape (outer envelope about its centroid: circular, elliptical, three-lobed)
# is printed beside the caption's word.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    firsts = {100.0: "4.62", 300.0: "4.65", 500.0: "4.68", 1000.0: "4.71", 3000.0: "4.74", 6000.0: "4.77"}
    for N, first in {**firsts, 10000.0: "4.80", 14000.0: "4.83"}.items():
        ch4f.case_figures(runner[cs.speed[N]], first, opts, kinds=("traj", "locus", "locus3d"))
    ch4f.case_figures(runner[cs.speed[18000.0]], "4.86", opts)
    ch4f.case_figures(runner[cs.speed[25000.0]], "4.90", opts)
    ch4f.case_figures(runner[cs.speed[20000.0]], "4.94", opts, kinds=("traj", "locus"))
    res_1200 = runner[cs.speed[1200.0]]
    caption_note = "  (caption: 'experimental'; this is the predicted orbit)"
    ch4f.trajectory_figure("4.98", res_1200, opts, note=res_1200.span_note() + caption_note)

    # the tau windows 4.85.1-4.85.8 at 14000 rpm and 4.96 at 20000 rpm, cut from the same runs
    window_orbit = {n: runner[cs.speed[20000.0 if n == "4.96" else 14000.0]] for n in ch4.WINDOWS}
    rec.set("windows", ch4f.window_figures(ch4.WINDOWS, window_orbit.get, opts))
    rows_N = runner.table("hole metrics, speed sweep", cs.by_speed())

# %% [markdown]
# ## An unbounded orbit (beyond the thesis): N = 9000 rpm, F = 1 N, λ = 1
# Between the 2ρ and ρ resonances the drill stays on the wall and wall friction (a circulatory force) drives a
# backward whirl that grows without bound; `simulate` stops at r = 50 and reports it.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    res_w = runner[cs.whirl]
    ch4f.trajectory_figure("B4.1", res_w, opts)
    r_stop = abs(res_w.evaluate([res_w.tau_stop])[0][0])
    print(f"{cs.whirl.label()}: bounded = {res_w.bounded}, stopped at tau = {res_w.tau_stop:z.2f} (r = {r_stop:z.1f})")
    scan = ch4.bounded_scan(base.replace(force=imbalance_N, lam=lam), np.arange(1000.0, 25001.0, 1000.0))
    print("bounded over tau = 0..600 by speed (F, lambda of the speed sweep):")
    print("  unbounded at " + (", ".join(f"{N:z.0f}" for N, b in scan if not b) or "none") + " rpm")
    rec.set("bounded_scan_rpm", scan)

# %% [markdown]
# ## The text's claims, tested
#
# Verdicts computed from the tables above (criteria stated in each line); disagreements are logged in
# `discrepancies/ch04.md`. The model is not tuned to agree.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    rec.claims(ch04_claims.claims(rows_F, rows_lam, rows_comb, rows_N))  # printed; recorded at the thesis's values
    print(ch04_claims.high_speed_text(rows_N))
    rec.set(
        "cases",
        {
            "force_sweep": rows_F,
            "lambda_sweep": rows_lam,
            "combined": rows_comb,
            "speed_sweep": rows_N,
            "whirl_9000": runner.summary(cs.whirl),
        },
    )

# %% [markdown]
# ### The other reading of the lip direction
# Section 4.2 puts the lips perpendicular to the imbalance direction R (our default). If instead the lips lay
# along R (lip_angle = 0), the quasi-static centre displacement would add directly to the lip radius. The same
# orbits, read that way:

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    alt_cases = list(cs.force.values()) + [cs.lam[5.0], cs.speed[3000.0], cs.speed[6000.0], cs.speed[14000.0]]
    rec.set("lips_along_force", ch4.lips_along_force(runner, alt_cases))

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
