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
# `drillcore/_orbit_kernel.py`; the Python loop is the fallback and the reference it is tested against: they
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
# `papermill -k python3 notebooks/ch04_orbit.ipynb out.ipynb -p run_name mine -p force_N 2 -p rpm 5000`
# (outputs go to `build/runs/mine/`), or one orbit in a few seconds with `-p cases single`. At the thesis drill
# α, k and ω_n are Table 4.1's unless given (or `use_derived`); at any other drill they are derived from it
# (section 4.5, with K_t measured or from the chapter-5 fit). Thesis comparisons and the claim verdicts apply
# only at the thesis's own values; an orbit that leaves the hole is reported unbounded, not an error.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
cases = "figures"  # "figures": the thesis's 102 figure cases; "single": one orbit at rpm, force_N, lam (fast)
show_inline = True  # show every figure in the notebook too (False: only write the figures, a little faster)
# Simulation parameters in the units of Table 4.1
xi = 0.07  # damping ratio
alpha = None  # stiffness ratio K_w/K_d; None: Table 4.1's 200 (rounds 207.06) at the thesis drill, else derived
k_N_mm = None  # equivalent stiffness k [N/mm]; None: Table 4.1's 129.9 at the thesis drill, else derived
omega_n_rad_s = (
    None  # time scale omega_n [rad/s]; None: Table 4.1's 2000 (rounds 2092.3) at the thesis drill, else derived
)
delta_mm = 0.04  # radial clearance
mu = 0.25  # friction coefficient at the wall
phi_rad = 0.0  # phase of the rotating force
use_derived = False  # True: alpha, k, omega_n derived from chapters 2, 3, 5 even at the thesis drill
# The sweeps of section 4.6 (their base values), and the single case
rpm = 100.0  # speed of the force, lambda and combined sweeps (4.6.1-4.6.3) and of the single case
force_N = 1.0  # imbalance force of the speed sweep (4.6.6) and of the single case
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
density_kg_m3 = 7850.0
kt_Nm_per_rad = None  # torsional stiffness K_t; None: measured (chapter 5: 5.6992 N m/deg at 13 mm), else the D^n fit

# %%
from drillcore import runs

run = runs.start("ch04_orbit", globals())  # checks every parameter above; prints where this run writes

# %%
import math
import textwrap
import warnings

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from drillcore import orbit, plotting, report, thesis, torsion
from drillcore.orbit import OrbitParams
from drillcore.params import MM, section_inertias


def done(fig):
    """After saving: leave the figure for the inline display, or close it when show_inline is off."""
    if not show_inline:
        plt.close(fig)


plotting.use_style()
matplotlib.rcParams["figure.max_open_warning"] = 0  # ~100 figures stay open for the inline display
np.set_printoptions(precision=5)

drill = run.drill()
R_lip = drill.diameter / 2.0  # the lip radius follows the drill
lip_angle = math.radians(lip_angle_deg)
rec = report.Record(run.stem, run=run)
at_thesis = run.compare  # thesis comparisons and claim verdicts apply only here
figures_mode = cases == "figures"
DRILL_NAMES = (
    "length_mm",
    "pitch_mm",
    "diameter_mm",
    "web_mm",
    "E_GPa",
    "Izz_m4",
    "Iyy_m4",
    "density_kg_m3",
    "kt_Nm_per_rad",
)
thesis_drill = not any(name in DRILL_NAMES for name, _, _ in run.differs)
if not thesis_drill:
    print(drill.describe())
    print(
        f"lip radius R = D/2 = {R_lip / MM:g} mm; inertias: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]}"
    )
for name, v, lo, hi in (
    ("rpm", rpm, thesis.value("T4.1-N", 0), thesis.value("T4.1-N", 1)),
    ("force_N", force_N, 0.0, 10.0),
    ("lam", lam, thesis.value("T4.1-lambda", 0), thesis.value("T4.1-lambda", 1)),
):
    if not lo <= v <= hi:
        warnings.warn(
            f"{name} = {v:g} is outside {lo:g}-{hi:g} (Table 4.1 / the range the model was exercised "
            "over): the orbits are computed, but the thesis says nothing about them",
            stacklevel=1,
        )

# %% [markdown]
# ## Section 4.5 — the simulation parameters, derived
#
# K_t from the measured torsion slope of chapter 5 (an input: measured data, eq 4.42; at another diameter the
# chapter-5 fit K_t = c Dⁿ, or `kt_Nm_per_rad`); K_d = 1 N / the chapter-2 tip deflection at Φ = 0 (eq 4.43);
# K_w = K_t/r² − K_d (eq 4.6, r = D/2); α and k by eqs 4.26–4.27; ω_n = 2π f₁ of the chapter-3 eigenproblem for
# the D × b steel strip. Table 4.1 then *rounds* α and ω_n.

# %%
kts = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)
given = {"alpha": alpha, "k_N_mm": k_N_mm, "omega_n_rad_s": omega_n_rad_s}
try:
    der = orbit.derived_parameters(drill, density=density_kg_m3, kt=kts.kt)
except ValueError as e:
    if any(v is None for v in given.values()):
        raise
    der = None
    print(f"not derived ({e}); alpha, k_N_mm and omega_n_rad_s are given")
if der is not None:
    rec.set("derived", der.as_dict())
    if thesis_drill:
        print(f"{'quantity':<34s} {'derived':>14s} {'section 4.5':>14s} {'Table 4.1':>11s}")
        rows = [
            ("K_t [N m/rad] (eq 4.42)", der.Kt, thesis.value("4.42", 1), None),
            ("K_d [N/mm] (eq 4.43)", der.Kd / 1e3, thesis.value("4.43"), None),
            ("K_w [N/mm] (eq 4.6, 4.44)", der.Kw / 1e3, thesis.value("4.44") / 1e3, None),
            ("alpha = K_w/K_d (eq 4.26, 4.46)", der.alpha, thesis.value("4.46"), thesis.value("T4.1-alpha")),
            ("k [N/mm] (eq 4.27, 4.47)", der.k / 1e3, thesis.value("4.47"), thesis.value("T4.1-k")),
            (
                "omega_n [rad/s] (ch. 3, 4.45)",
                der.omega_n if der.omega_n else float("nan"),
                thesis.value("4.45"),
                thesis.value("T4.1-wn"),
            ),
        ]
        for name, ours, sec, tab in rows:
            print(f"{name:<34s} {ours:14.6g} {sec:14.6g} {('' if tab is None else f'{tab:11.6g}'):>11s}")
    else:
        print(kts.note)
        print(f"{'quantity (this drill)':<34s} {'derived':>14s}   (section 4.5 and Table 4.1 are the thesis drill's)")
        for name, ours in (
            ("K_t [N m/rad] (eq 4.42)", der.Kt),
            ("K_d [N/mm] (eq 4.43)", der.Kd / 1e3),
            ("K_w [N/mm] (eq 4.6)", der.Kw / 1e3),
            ("alpha = K_w/K_d (eq 4.26)", der.alpha),
            ("k [N/mm] (eq 4.27)", der.k / 1e3),
            ("omega_n [rad/s] (ch. 3)", der.omega_n if der.omega_n else float("nan")),
        ):
            print(f"{name:<34s} {ours:14.6g}")
    if der.omega_n is None:
        print("omega_n not derived:", der.omega_n_note)
    if thesis_drill:
        print(
            f"Table 4.1 rounds alpha {der.alpha:.3f} -> 200 ({(200 / der.alpha - 1) * 100:+.2f} %), "
            f"and omega_n 2092.3 -> 2000 ({(2000 / 2092.3007 - 1) * 100:+.2f} %)"
        )
    rec.check("4.42", der.Kt, 1e-4, number_id="4.42", ref=thesis.value("4.42", 1), label="4.42  K_t [N m/rad]")
    rec.check("4.43", der.Kd / 1e3, 1e-4, label="4.43  K_d [N/mm]")
    rec.check("4.44", der.Kw, 1e-4, label="4.44  K_w [N/m]")
    rec.check("4.46", der.alpha, 1e-4, label="4.46  alpha")
    rec.check("4.47", der.k / 1e3, 1e-4, label="4.47  k [N/mm]")
    if der.omega_n is not None:
        rec.check("4.45", der.omega_n, 1e-3, label="4.45  omega_n [rad/s] (chapter 3)")
    # Table 4.1: the rounded values against the derived ones (rounding, not recomputation)
    rec.check("T4.1-alpha", der.alpha, 0.05, label="T4.1  alpha (table rounds)")
    rec.check("T4.1-k", der.k / 1e3, 1e-3, label="T4.1  k [N/mm]")
    if der.omega_n is not None:
        rec.check("T4.1-wn", der.omega_n, 0.05, label="T4.1  omega_n [rad/s] (table rounds)")

# alpha, k, omega_n of the simulations: given; else Table 4.1 at the thesis drill; else derived from the drill
derive = use_derived or not thesis_drill
table41 = {
    "alpha": thesis.value("T4.1-alpha"),
    "k_N_mm": thesis.value("T4.1-k"),
    "omega_n_rad_s": thesis.value("T4.1-wn"),
}
sim, source = {}, {}
for name, v in given.items():
    if v is not None:
        sim[name], source[name] = v, "given"
    elif derive:
        if name == "omega_n_rad_s" and der.omega_n is None:
            raise RuntimeError("omega_n_rad_s must be given (or chapter 3 available) to derive it: " + der.omega_n_note)
        sim[name] = {"alpha": der.alpha, "k_N_mm": der.k / 1e3, "omega_n_rad_s": der.omega_n}[name]
        source[name] = "derived"
    else:
        sim[name], source[name] = table41[name], "Table 4.1"
if len(set(source.values())) == 1:
    src_word = next(iter(source.values()))
else:
    src_word = ", ".join(f"{n} {w}" for n, w in source.items())
where = (
    "Table 4.1 at the thesis drill"
    if thesis_drill and not use_derived
    else "derived from the thesis drill (use_derived)"
    if thesis_drill
    else "derived from this drill (chapters 2, 3 and K_t above)"
)
print(
    "alpha, k, omega_n: "
    + {
        "Table 4.1": "Table 4.1 (the thesis drill)",
        "given": "as given",
        "derived": where.replace("Table 4.1 at the thesis drill", "derived"),
    }.get(src_word, f"{src_word}; the others {where}")
)
base = OrbitParams.from_thesis_units(
    rpm=rpm,
    force_N=force_N,
    lam=lam,
    delta_mm=delta_mm,
    mu=mu,
    xi=xi,
    alpha=sim["alpha"],
    k_N_mm=sim["k_N_mm"],
    omega_n=sim["omega_n_rad_s"],
    phi=phi_rad,
)
print(
    f"simulated with alpha = {base.alpha:.4f}, k = {base.k / 1e3:.4f} N/mm, omega_n = {base.omega_n:.4f} rad/s "
    f"({src_word}); a = K_d/k = {base.a:.6f}, b = K_w/k = {base.b:.4f}"
)

# %% [markdown]
# **F/(kδ) and ω (Table 4.1).** The table's non-dimensional force range 0.035–0.8956 for F = 0.2–3.0 N is
# recomputed from its own k and δ; ω = 2πN/60 for N = 100–25000 rpm.

# %%
fn = [base.replace(force=F).f0 for F in (0.2, 3.0)]
w = [base.replace(rpm=N).omega for N in (100.0, 25000.0)]
print(f"F/(k delta) for 0.2 N and 3.0 N: {fn[0]:.4f}, {fn[1]:.4f}  (Table 4.1: 0.035 - 0.8956)")
print(f"omega for 100 and 25000 rpm: {w[0]:.3f}, {w[1]:.1f} rad/s  (Table 4.1: 10.5 - 2620.0)")
rec.set("F_over_k_delta", fn)
rec.check(
    "T4.1-Fn-lo", fn[0], 0.02, number_id="T4.1-Fn", ref=thesis.value("T4.1-Fn", 0), label="T4.1  F/(k delta) at 0.2 N"
)
rec.check(
    "T4.1-Fn-hi", fn[1], 0.02, number_id="T4.1-Fn", ref=thesis.value("T4.1-Fn", 1), label="T4.1  F/(k delta) at 3.0 N"
)
rec.check(
    "T4.1-w-lo", w[0], 0.01, number_id="T4.1-w", ref=thesis.value("T4.1-w", 0), label="T4.1  omega at 100 rpm [rad/s]"
)
rec.check(
    "T4.1-w-hi", w[1], 0.01, number_id="T4.1-w", ref=thesis.value("T4.1-w", 1), label="T4.1  omega at 25000 rpm [rad/s]"
)
# the remaining rows of Table 4.1 are the inputs this notebook runs with
for nid, ours in (("T4.1-xi", base.xi), ("T4.1-delta", base.delta / MM), ("T4.1-mu", base.mu), ("T4.1-phi", base.phi)):
    rec.check(nid, ours, 1e-12, label=f"T4.1  input {nid[5:]}")
for nid, vals in (("T4.1-F", (0.2, 3.0)), ("T4.1-N", (100.0, 25000.0)), ("T4.1-lambda", (0.2, 5.0))):
    for i, ours in enumerate(vals):
        rec.check(f"{nid}-{i}", ours, 1e-12, number_id=nid, ref=thesis.value(nid, i), label=f"T4.1  range of {nid[5:]}")

# %% [markdown]
# ## The model's own consistency: which natural frequency does the simulated drill have?
#
# Eq 4.34 divides by Mω_n², eq 4.36 by k. With k ≠ K_d the free drill of eqs 4.40/4.41 does not oscillate at
# ω_n but at √(K_d/k)·ω_n; in contact at √((K_d+K_w)/k)·ω_n. The forcing (1 − λ sin 3θ)e^{iθ} has components
# at ρ, 4ρ and −2ρ, so resonances sit where ρ, 4ρ or 2ρ meets √(K_d/k).

# %%
mf = orbit.model_frequencies(base)
rec.set("model_frequencies", mf)
print(
    f"free drill: sqrt(K_d/k) = {mf['free_tau']:.5f} in tau  ->  {mf['free_rad_s']:.1f} rad/s = {mf['free_Hz']:.1f} Hz "
    + (
        f"(omega_n came from 333 Hz; ratio {mf['free_Hz'] / 333.0:.3f})"
        if thesis_drill
        else f"(omega_n / 2 pi = {base.omega_n / (2 * math.pi):.1f} Hz; ratio {mf['free_tau']:.3f})"
    )
)
print(f"in contact: sqrt((K_d+K_w)/k) = {mf['contact_tau']:.4f} in tau -> {mf['contact_rad_s']:.0f} rad/s")
print(f"{'component':>10s} {'resonance as simulated [rpm]':>30s} {'if M omega_n^2 = K_d [rpm]':>28s}")
for c in ("rho", "4rho", "2rho"):
    print(f"{c:>10s} {mf['resonance_rpm'][c]:30.0f} {mf['intended_resonance_rpm'][c]:28.0f}")
print(
    f"sustained contact, deep-contact limit (r >> 1): backward-whirl growth rate mu b / (2 sqrt(a+b)) - xi = {mf['whirl_growth_tau']:+.4f} per tau"
)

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
    f"{s[3] + 0.0:+.5f} (-mu b (r-1) = {-base.mu * base.b * 0.01:+.5f}); clockwise, against the sliding"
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
cases = {}
conv = {}


def key(p):
    return (p.rpm, p.force, p.lam)


CONV_TARGET = 1e-6  # issue 4: x, y change by less than this when the tolerance is made 10x tighter


def simulate_case(p):
    """Simulate one case (cached), with the convergence check.

    ``conv[key]`` = (largest change of x, y at tol/10 over the compared span, the tau up to which the change
    stays below CONV_TARGET (None: the whole compared span), the end of the compared span).
    """
    if key(p) in cases:
        return cases[key(p)]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", orbit.UnboundedOrbitWarning)
        res = orbit.simulate(p, tau_end, n_out=2, tol=tol)
        if check_convergence:
            fine = orbit.simulate(p, tau_end, n_out=2, tol=tol / 10)
            t = np.linspace(0.0, min(res.tau_stop, fine.tau_stop), int(tau_end / 0.05) + 1)
            if not res.bounded:  # compare where the orbit is still within 10 clearances
                z, _ = res.evaluate(t)
                t = t[: max(2, int(np.argmax(np.abs(z) > 10.0)))]
            za, _ = res.evaluate(t)
            zb, _ = fine.evaluate(t)
            dev = np.maximum(np.abs(za.real - zb.real), np.abs(za.imag - zb.imag))
            bad = np.flatnonzero(dev >= CONV_TARGET)
            conv[key(p)] = (float(dev.max()), float(t[bad[0]]) if bad.size else None, float(t[-1]))
    for wmsg in caught:
        print("warning:", wmsg.message)
    cases[key(p)] = res
    return res


def conv_word(c):
    """Pass/fail of one case against CONV_TARGET (a bound, not the rounding-level value)."""
    if c is None:
        return "-"
    worst, horizon, _ = c
    if horizon is None:
        return "< 1e-8" if worst < 1e-8 else "< 1e-6"
    return f"sensitive (chaotic) after tau = {math.floor(horizon):.0f}"


sweep_F = [(F, "4.%d" % n0) for F, n0 in zip((0.2, 0.5, 1.0, 1.5, 2.0, 3.0), (6, 10, 14, 18, 22, 26))]
sweep_lam = [(L, "4.%d" % n0) for L, n0 in zip((1.0, 2.0, 3.0, 4.0, 5.0), (30, 34, 38, 42, 46))]
sweep_comb = (0.4, 0.7, 1.0)
speeds = (100.0, 300.0, 500.0, 1000.0, 3000.0, 6000.0, 10000.0, 14000.0, 18000.0, 20000.0, 25000.0, 1200.0)
P_F = {F: base.replace(rpm=rpm, lam=lam, force=F) for F, _ in sweep_F}
P_lam = {L: base.replace(rpm=rpm, force=0.2, lam=L) for L, _ in sweep_lam}
P_comb = {F: base.replace(rpm=rpm, force=F, lam=3.0) for F in sweep_comb}
P_N = {N: base.replace(rpm=N, force=force_N, lam=lam) for N in speeds}
P_whirl = base.replace(rpm=9000.0, force=1.0, lam=1.0)
all_params = list(P_F.values()) + list(P_lam.values()) + list(P_comb.values()) + list(P_N.values()) + [P_whirl]
if not figures_mode:
    all_params = [base]  # cases = "single": the one orbit below
print(f"{'case':<38s} {'contact':>8s} {'switches':>9s} {'bounded':>8s}  change of x, y at tol/10")
for p in all_params:
    res = simulate_case(p)
    print(
        f"{p.label():<38s} {res.contact_fraction():8.3f} {res.events.size:9d} {str(res.bounded):>8s}  "
        f"{conv_word(conv.get(key(p)))}"
    )
if check_convergence:
    conv_rows = {
        p.label(): {
            "max_dxdy": conv[key(p)][0],
            "horizon_tau": conv[key(p)][1],
            "compared_to_tau": conv[key(p)][2],
            "n_steps": cases[key(p)].n_steps,
        }
        for p in all_params
    }
    rec.set("convergence", conv_rows)
    worst = max(c[0] for c in conv.values())
    rec.set("convergence_max_dxdy", worst)
    sensitive = [lab for lab, c in conv_rows.items() if c["horizon_tau"] is not None]
    print(f"every case within {CONV_TARGET:.0e} of the tol/10 run over its whole span: {not sensitive}")
    for lab in sensitive:
        print(
            f"  {lab}: sensitive (chaotic) after tau = {math.floor(conv_rows[lab]['horizon_tau']):.0f}; "
            "later parts of its figures show one orbit of a sensitive system, not a converged one"
        )

# %% [markdown]
# **Second route.** The 100 rpm and 14000 rpm cases against `solve_ivp` (DOP853, rtol 1e-11) on eqs 4.40/4.41
# as printed, restarted at each located switch, over the first 600 τ.

# %%
for p in (P_N[100.0], P_N[14000.0]) if figures_mode else (base,):
    t_end2 = min(600.0, cases[key(p)].tau_stop)
    t = np.linspace(0.0, t_end2, 6001)
    z, _ = cases[key(p)].evaluate(t)
    ref = orbit.simulate_reference(p, t_end2, t, rtol=1e-11, atol=1e-12)
    n = min(z.size, ref["x"].size)
    r_ok = np.abs(z[:n]) < 10.0  # where an unbounded orbit is still within 10 clearances
    d = max(np.abs(z[:n].real - ref["x"][:n])[r_ok].max(), np.abs(z[:n].imag - ref["y"][:n])[r_ok].max())
    print(
        f"{p.label():<38s} max |dx|, |dy| against solve_ivp: {'< 1e-8' if d < 1e-8 else '< 1e-6' if d < 1e-6 else 'ABOVE 1e-6'}"
    )
    rec.set(f"second_route_{int(p.rpm)}rpm", d)

# %% [markdown]
# ## Plotting helpers
# One helper per figure kind (plotting only; the physics is in `drillcore.orbit`). Trajectories are in
# clearances (x = X/δ) with the wall r = 1 drawn; loci in mm, magnified radial deviation.

# %%
N_PLOT = 24001  # points per trajectory/locus over the span (step 0.1 in tau at tau_end = 2400)


def wrap(note):
    return textwrap.fill(note, 72)


def span_note(p, res, t0=0.0, t1=None):
    t1 = res.tau_stop if t1 is None else t1
    revs = (t1 - t0) / p.tau_per_rev
    txt = f"{p.label()};  tau = {t0:g}-{t1:g} ({revs:.3g} rev)"
    if not res.bounded:
        txt += f";  UNBOUNDED: r > 50 at tau = {res.tau_stop:.1f}"
    return txt


def nice(x):
    """Largest 1, 2, 5 x 10^n not above x (at least 1)."""
    if x <= 1:
        return 1.0
    e = 10 ** math.floor(math.log10(x))
    return max(m * e for m in (1, 2, 5) if m * e <= x)


def lw_for(p, t0, t1):
    """Thinner lines when many revolutions overlap."""
    return 0.5 if (t1 - t0) / p.tau_per_rev < 30 else 0.15


def grid(res, t0=0.0, t1=None, n=N_PLOT):
    return np.linspace(t0, res.tau_stop if t1 is None else t1, n)


def trajectory(number, p, t0=0.0, t1=None, threed=False, note=None):
    res = cases[key(p)]
    t = grid(res, t0, t1)
    z, _ = res.evaluate(t)
    if threed:
        fig, ax = plotting.figure(
            number, note=wrap(note or span_note(p, res, t0, t1)), projection="3d", figsize=(6.0, 5.4)
        )
        ax.plot(z.real, z.imag, t, lw=lw_for(p, t[0], t[-1]))
        a = np.linspace(0, 2 * np.pi, 121)
        for tt in (t[0], t[-1]):
            ax.plot(np.cos(a), np.sin(a), np.full_like(a, tt), color="0.5", lw=0.6, ls="--")
        ax.set_zlabel("tau")
    else:
        fig, ax = plotting.figure(number, note=wrap(note or span_note(p, res, t0, t1)), figsize=(6.4, 6.2))
        ax.plot(z.real, z.imag, lw=lw_for(p, t[0], t[-1]))
        a = np.linspace(0, 2 * np.pi, 361)
        ax.plot(np.cos(a), np.sin(a), color="0.4", lw=0.8, ls="--", label="wall r = 1 (clearance)")
        ax.set_aspect("equal")
        ax.legend(loc="upper right")
        if not res.bounded:
            lim = 3.0
            ax.set_xlim(-lim, lim)
            ax.set_ylim(-lim, lim)
            ax.text(
                0.02,
                0.02,
                f"orbit unbounded: {orbit.unbounded_cause(res)}\n(r > 50 at tau = {res.tau_stop:.1f})",
                transform=ax.transAxes,
                color="tab:red",
            )
    ax.set_xlabel("x = X/delta")
    ax.set_ylabel("y = Y/delta")
    plotting.save(fig)
    done(fig)
    return res


def window_missing(number, p, t0, t1):
    """The figure of a tau window the orbit never reached (it left the hole before t0): the wall and a note."""
    res = cases[key(p)]
    fig, ax = plotting.figure(
        number, note=wrap(f"{p.label()};  tau = {t0:g}-{t1:g}: no orbit in this window"), figsize=(6.4, 6.2)
    )
    a = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(a), np.sin(a), color="0.4", lw=0.8, ls="--", label="wall r = 1 (clearance)")
    ax.set_aspect("equal")
    ax.legend(loc="upper right")
    ax.text(
        0.5,
        0.5,
        f"orbit unbounded: {orbit.unbounded_cause(res)}\n(r > 50 at tau = {res.tau_stop:.1f}, before tau = {t0:g})",
        transform=ax.transAxes,
        ha="center",
        va="center",
        color="tab:red",
    )
    ax.set_xlabel("x = X/delta")
    ax.set_ylabel("y = Y/delta")
    plotting.save(fig)
    done(fig)


def locus(number, p, threed=False, note=None):
    res = cases[key(p)]
    t = grid(res)
    loc = orbit.lip_locus(res, t, radius=R_lip, lip_angle=lip_angle)
    dev = loc.deviation
    M = 1.0 if true_scale else nice(0.25 * R_lip / max(np.abs(dev).max(), 1e-30))
    rr = R_lip + M * dev
    X, Y = rr * np.cos(loc.angle) / MM, rr * np.sin(loc.angle) / MM
    label = "true scale" if M == 1.0 else f"radial deviation magnified x{M:g}"
    if threed:
        fig, ax = plotting.figure(number, note=wrap(note or span_note(p, res)), projection="3d", figsize=(6.0, 5.4))
        for kk in (0, 1):
            ax.plot(X[kk], Y[kk], t, lw=lw_for(p, t[0], t[-1]), color=("tab:blue", "tab:orange")[kk])
        ax.set_zlabel("tau")
        ax.text2D(0.02, 0.95, label, transform=ax.transAxes)
    else:
        fig, ax = plotting.figure(number, note=wrap(note or span_note(p, res)), figsize=(6.4, 6.2))
        for kk in (0, 1):
            ax.plot(
                X[kk], Y[kk], lw=lw_for(p, t[0], t[-1]), color=("tab:blue", "tab:orange")[kk], label=f"lip {kk + 1}"
            )
        a = np.linspace(0, 2 * np.pi, 361)
        ax.plot(R_lip / MM * np.cos(a), R_lip / MM * np.sin(a), color="0.3", lw=0.7, ls="--", label="R = D/2")
        ax.set_aspect("equal")
        ax.text(0.02, 0.02, f"{label}\nlips at {lip_angle_deg:g} deg from the force", transform=ax.transAxes)
        for line in ax.legend(loc="upper right").get_lines():
            line.set_linewidth(max(line.get_linewidth(), 1.5))  # swatches visible even when the loci are hairlines
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Y [mm]")
    plotting.save(fig)
    done(fig)
    return M


def four(p, first, kinds=("traj", "traj3d", "locus", "locus3d")):
    """The figures of one case, numbered from ``first`` (a thesis number 4.n)."""
    n0 = int(first.split(".")[1])
    for i, kind in enumerate(kinds):
        number = f"4.{n0 + i}"
        if kind == "traj":
            trajectory(number, p)
        elif kind == "traj3d":
            trajectory(number, p, threed=True)
        elif kind == "locus":
            locus(number, p)
        else:
            locus(number, p, threed=True)


# %% [markdown]
# ## Hole metrics
# Per revolution: the hole profile r(θ) (largest radius either lip reaches at each of 720 angles), its
# dominant lobe count (FFT, n ≥ 2), the 3-lobe amplitude, out-of-roundness about the least-squares circle
# (and the minimum zone for the last revolution), the least-squares centre offset, and the share of the
# harmonic power above n = 5 ("polygonality", sharp corners). Tables give the last revolution and the spread
# over the revolutions after the first (shape changing with depth).

# %%
metrics = {}


def hole(p, max_revs=60):
    if key(p) not in metrics:
        res = cases[key(p)]
        if not orbit.revolutions(res):
            metrics[key(p)] = None
        else:
            metrics[key(p)] = orbit.hole_history(res, radius=R_lip, lip_angle=lip_angle, max_revolutions=max_revs)
    return metrics[key(p)]


def summary(p):
    h = hole(p)
    res = cases[key(p)]
    out = {
        "rpm": p.rpm,
        "force_N": p.force,
        "lam": p.lam,
        "bounded": res.bounded,
        "contact_fraction": res.contact_fraction(),
        "switches": int(res.events.size),
    }
    if not res.bounded:
        out["tau_stop"] = res.tau_stop  # where the orbit left the hole (r > 50) and integration stopped
    if h is None:
        out["note"] = "less than one revolution before the orbit left 50 clearances"
        return out
    L = h["last"]
    later = slice(1, None) if h["lobes"].size > 1 else slice(None)
    n = h["lobes"].size
    steady = slice(n // 2, None)  # the second half of the span: after the start-up transient
    out.update(
        {
            "revolutions": int(h["lobes"].size),
            "lobes_last": L["lobes"],
            "a3_um": L["harmonics"][3] / 1e-6,
            "lobe_amp_um": L["lobe_amplitude"] / 1e-6,
            "ron_lsc_um": L["ron_lsc"] / 1e-6,
            "ron_mz_um": L["ron_mz"] / 1e-6,
            "offset_um": L["offset"] / 1e-6,
            "polygonality": L["polygonality"],
            "lobes_over_revs": sorted({int(v) for v in h["lobes"][later]}),
            "ron_spread": float(np.std(h["ron_lsc"][later]) / max(np.mean(h["ron_lsc"][later]), 1e-30)),
            "offset_max_um": float(h["offset"][later].max() / 1e-6),
            "offset_first_um": float(h["offset"][0] / 1e-6),
            "lobes_steady": sorted({int(v) for v in h["lobes"][steady]}),
            "ron_spread_steady": float(np.std(h["ron_lsc"][steady]) / max(np.mean(h["ron_lsc"][steady]), 1e-30)),
            "offset_max_steady_um": float(h["offset"][steady].max() / 1e-6),
            "harmonics_um": [a / 1e-6 for a in L["harmonics"][:8]],
        }
    )
    return out


def table(title, plist):
    print(title)
    print(
        f"{'case':<38s} {'lobes':>5s} {'A3 um':>8s} {'RON lsc':>8s} {'RON mz':>8s} {'off um':>7s} {'poly':>5s} "
        f"{'lobes/rev':>10s} {'RON spread':>10s} {'max off':>8s}"
    )
    rows = []
    for p in plist:
        s = summary(p)
        rows.append(s)
        if "lobes_last" not in s:
            print(f"{p.label():<38s}  {s['note']}")
            continue
        lr = ",".join(str(v) for v in s["lobes_over_revs"])
        print(
            f"{p.label():<38s} {s['lobes_last']:5d} {s['a3_um']:8.4f} {s['ron_lsc_um']:8.4f} {s['ron_mz_um']:8.4f} "
            f"{s['offset_um']:7.3f} {s['polygonality']:5.3f} {lr:>10s} {s['ron_spread']:10.3f} {s['offset_max_um']:8.3f}"
        )
    return rows


# %% [markdown]
# ## One orbit (`cases = "single"`)
# The orbit at the parameters cell's `rpm`, `force_N`, `lam` (and every other parameter above): its trajectory,
# the lip locus, the hole profile of its last revolution and the hole metrics, in a few seconds. The plots are
# shown here, not written as thesis figures; the numbers go to the record under `single`. (Nothing happens here
# when `cases = "figures"`, the thesis's sweeps below.)

# %%
if not figures_mode:
    res1 = cases[key(base)]
    s1 = summary(base)
    s1.update(
        {
            "alpha": base.alpha,
            "k_N_mm": base.k / 1e3,
            "omega_n_rad_s": base.omega_n,
            "source": source,
            "lip_radius_mm": R_lip / MM,
            "lip_angle_deg": lip_angle_deg,
            "tau_end": tau_end,
            "tau_stop": res1.tau_stop,
            "F_over_k_delta": base.f0,
        }
    )
    rec.set("single", s1)
    print(
        f"{base.label()}: bounded = {res1.bounded}"
        + ("" if res1.bounded else f" (unbounded: {orbit.unbounded_cause(res1)}, stopped at tau = {res1.tau_stop:.2f})")
        + f", in contact {res1.contact_fraction():.3f} of tau = 0-{res1.tau_stop:g} "
        f"({res1.tau_stop / base.tau_per_rev:.3g} revolutions), {res1.events.size} switches"
    )
    table("hole metrics, the single case", [base])
    t = grid(res1)
    z, _ = res1.evaluate(t)
    fig, axs = plt.subplots(1, 3, figsize=(15.0, 5.0))
    fig.suptitle(wrap(f"one orbit: {span_note(base, res1)}"))
    ax = axs[0]
    ax.plot(z.real, z.imag, lw=lw_for(base, t[0], t[-1]))
    a = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(a), np.sin(a), color="0.4", lw=0.8, ls="--", label="wall r = 1")
    if not res1.bounded:
        ax.set_xlim(-3, 3)
        ax.set_ylim(-3, 3)
        ax.text(0.02, 0.02, f"unbounded: r > 50 at tau = {res1.tau_stop:.1f}", transform=ax.transAxes, color="tab:red")
    ax.set_aspect("equal")
    ax.set_xlabel("x = X/delta")
    ax.set_ylabel("y = Y/delta")
    ax.set_title("trajectory of the drill centre")
    ax.legend(loc="upper right")
    loc = orbit.lip_locus(res1, t, radius=R_lip, lip_angle=lip_angle)
    M = 1.0 if true_scale else nice(0.25 * R_lip / max(np.abs(loc.deviation).max(), 1e-30))
    rr = R_lip + M * loc.deviation
    ax = axs[1]
    for kk in (0, 1):
        ax.plot(
            rr[kk] * np.cos(loc.angle[kk]) / MM,
            rr[kk] * np.sin(loc.angle[kk]) / MM,
            lw=lw_for(base, t[0], t[-1]),
            label=f"lip {kk + 1}",
        )
    ax.plot(R_lip / MM * np.cos(a), R_lip / MM * np.sin(a), color="0.3", lw=0.7, ls="--", label="R = D/2")
    ax.set_aspect("equal")
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Y [mm]")
    ax.set_title("lip locus, " + ("true scale" if M == 1.0 else f"radial deviation x{M:g}"))
    ax.legend(loc="upper right")
    ax = axs[2]
    revs1 = orbit.revolutions(res1)
    if revs1:
        prof = orbit.hole_profile(res1, *revs1[-1], radius=R_lip, lip_angle=lip_angle)
        ax.plot(np.degrees(prof.theta), prof.deviation / 1e-6)
        ax.set_title(f"hole profile, revolution {len(revs1)} (tau = {revs1[-1][0]:.4g}-{revs1[-1][1]:.4g})")
    else:
        ax.text(
            0.5,
            0.5,
            "less than one revolution before the orbit left the hole",
            ha="center",
            transform=ax.transAxes,
            color="tab:red",
        )
        ax.set_title("hole profile")
    ax.set_xlabel("polar angle [deg]")
    ax.set_ylabel("radius - D/2 [um]")
    fig.tight_layout()
    done(fig)

# %% [markdown]
# ## Figures 4.1–4.5.2 — schematics redrawn from the model
#
# Drawn with the model's own quantities (clearance exaggerated): the bilinear wall of eqs 4.7–4.12, the lumped
# mass with the rotating imbalance direction R, the lips and the displacement-induced twist ψ = S/r of eq 4.1,
# and the free body of eqs 4.13–4.17 with friction in −θ.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    D = drill.diameter / MM
    dd = 0.12 * D  # clearance drawn exaggerated

    fig, (ax, ax2) = plotting.figure(
        "4.1",
        note=wrap("clearance drawn exaggerated; right: radial force law (eqs 4.7-4.12)"),
        ncols=2,
        figsize=(9.0, 4.4),
    )
    a = np.linspace(0, 2 * np.pi, 361)
    ax.fill(np.cos(a) * (D / 2 + dd) * 1.25, np.sin(a) * (D / 2 + dd) * 1.25, color="0.85")
    ax.fill(np.cos(a) * (D / 2 + dd), np.sin(a) * (D / 2 + dd), color="white")
    ax.plot(np.cos(a) * D / 2 + 0.5 * dd, np.sin(a) * D / 2, color="tab:blue", lw=1.5)
    ax.annotate("", xy=(D / 2 + dd, 0), xytext=(D / 2 + 0.5 * dd, 0), arrowprops=dict(arrowstyle="<->"))
    ax.text(D / 2 + 0.8 * dd, 0.6, "δ", ha="center")
    ax.text(0, 0, "drill", ha="center", color="tab:blue")
    ax.text(0, -(D / 2 + dd) * 1.12, "work-piece (hole wall)", ha="center")
    ax.set_aspect("equal")
    ax.axis("off")
    rr = np.linspace(0, 2.0, 401)
    Fr = base.k * base.delta * (base.a * rr + base.b * np.maximum(rr - 1, 0))  # K_d X + K_w (X - delta) H
    ax2.plot(rr, Fr, color="tab:red")
    ax2.axvline(1.0, color="0.5", ls="--")
    ax2.set_xlabel("radial displacement r = |X|/delta")
    ax2.set_ylabel("restoring force [N]")
    ax2.text(
        0.15,
        Fr[-1] * 0.5,
        f"K_d = {base.a * base.k / 1e3:.1f} N/mm\nK_d + K_w = {(base.a + base.b) * base.k / 1e3:.0f} N/mm",
    )
    plotting.save(fig)
    done(fig)

    fig, ax = plotting.figure(
        "4.2", note=wrap("lumped mass at the tip, springs K_d, R rotates with the drill at omega"), figsize=(5.4, 5.2)
    )
    th = math.radians(35.0)
    ax.plot(np.cos(a) * (D / 2 + dd), np.sin(a) * (D / 2 + dd), color="0.4", ls="--")
    cx, cy = 0.4 * dd, 0.25 * dd
    ax.add_patch(matplotlib.patches.Circle((cx, cy), 0.9, color="tab:blue"))
    for ang in (0, np.pi / 2, np.pi, 3 * np.pi / 2):
        xs = np.linspace(0, 1, 60)
        zig = 0.25 * np.sign(np.sin(xs * 12 * np.pi)) * (xs > 0.15) * (xs < 0.85)
        L0 = D / 2 + dd - 0.9
        px = cx + np.cos(ang) * (0.9 + xs * (L0 - 0.4)) - np.sin(ang) * zig
        py = cy + np.sin(ang) * (0.9 + xs * (L0 - 0.4)) + np.cos(ang) * zig
        ax.plot(px, py, color="0.2", lw=0.9)
    ax.annotate(
        "",
        xy=(cx + 5 * np.cos(th), cy + 5 * np.sin(th)),
        xytext=(cx, cy),
        arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.8),
    )
    ax.text(cx + 5.4 * np.cos(th), cy + 5.4 * np.sin(th), "R, F", color="tab:red")
    ax.annotate("", xy=(D / 2 + dd + 1, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.annotate("", xy=(0, D / 2 + dd + 1), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax.text(D / 2 + dd + 1.2, 0, "X")
    ax.text(0, D / 2 + dd + 1.3, "Y")
    arc = np.linspace(0, th, 30)
    ax.plot(2.2 * np.cos(arc) + cx, 2.2 * np.sin(arc) + cy, color="tab:red", lw=0.8)
    ax.text(cx + 2.5, cy + 0.7, "ωt + φ", color="tab:red", fontsize=8)
    ax.text(-D / 2, -D / 2 - dd, "K_d", fontsize=9)
    ax.set_aspect("equal")
    ax.axis("off")
    plotting.save(fig)
    done(fig)

    fig, ax = plotting.figure(
        "4.3", note=wrap("two lips E1-C and E2-C along a diameter; rotation counter-clockwise"), figsize=(5.2, 5.0)
    )
    ax.plot(np.cos(a) * D / 2, np.sin(a) * D / 2, color="0.3")
    ax.plot([-D / 2, D / 2], [0, 0], color="tab:blue", lw=3)
    ax.plot([0], [0], "ko")
    for x0, lab in ((-D / 2, "E1"), (D / 2, "E2")):
        ax.text(x0 * 1.1, 0.4, lab, ha="center")
    ax.text(0.2, -0.8, "C")
    ax.annotate(
        "",
        xy=(D / 2 * np.cos(1.0), D / 2 * np.sin(1.0)),
        xytext=(D / 2 * np.cos(0.6), D / 2 * np.sin(0.6)),
        arrowprops=dict(arrowstyle="-|>", connectionstyle="arc3,rad=0.2", color="tab:green"),
    )
    ax.text(D / 2 * 0.9 * np.cos(0.8) + 0.6, D / 2 * np.sin(0.8), "ω", color="tab:green")
    ax.annotate("", xy=(0, 4), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red"))
    ax.text(0.3, 3.6, "R (normal to the lips)", color="tab:red", fontsize=8)
    ax.set_aspect("equal")
    ax.axis("off")
    plotting.save(fig)
    done(fig)

    S_draw = 0.8  # displacement S drawn exaggerated [mm]
    psi = S_draw / (D / 2)  # eq 4.1: S = r psi
    fig, ax = plotting.figure(
        "4.4", note=wrap("lip line turned by psi = S/r about E1 (eq 4.1); S drawn exaggerated"), figsize=(5.4, 4.6)
    )
    ax.plot([-D / 2, D / 2], [0, 0], color="0.6", lw=2, ls="--", label="undisplaced")
    E1 = np.array([-D / 2, 0.0])
    E2 = E1 + D * np.array([np.cos(psi), -np.sin(psi)])
    ax.plot([E1[0], E2[0]], [E1[1], E2[1]], color="tab:blue", lw=3, label="displaced")
    Cn = 0.5 * (E1 + E2)
    ax.annotate("", xy=Cn, xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red"))
    ax.text(0.3, -0.5 * S_draw, "S", color="tab:red")
    ax.text(E1[0] - 0.3, 0.3, "E1 (hinge)")
    ax.text(E2[0] - 0.4, E2[1] - 0.6, "E2 cuts")
    ax.text(-2.5, -0.45, "ψ", fontsize=11)
    ax.set_aspect("equal")
    ax.set_ylim(-2.5, 1.5)
    ax.legend(loc="upper right")
    ax.axis("off")
    plotting.save(fig)
    done(fig)

    fig, ax = plotting.figure(
        "4.5.1",
        note=wrap("tangential cutting forces on the lips (torque) and the imbalance F along R"),
        figsize=(5.2, 5.0),
    )
    ax.plot(np.cos(a) * D / 2, np.sin(a) * D / 2, color="0.3")
    ax.plot([-D / 2, D / 2], [0, 0], color="tab:blue", lw=3)
    for x0, sgn in ((0.6 * D / 2, 1), (-0.6 * D / 2, -1)):
        ax.annotate("", xy=(x0, -sgn * 2.5), xytext=(x0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:purple"))
    ax.text(0.6 * D / 2 + 0.3, -2.3, "F_c", color="tab:purple")
    ax.text(-0.6 * D / 2 + 0.3, 2.3, "F_c", color="tab:purple")
    ax.annotate("", xy=(0, 3.6), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.8))
    ax.text(0.3, 3.2, "F (imbalance, along R)", color="tab:red", fontsize=8)
    ax.annotate(
        "",
        xy=(D / 2 * np.cos(2.2), D / 2 * np.sin(2.2)),
        xytext=(D / 2 * np.cos(1.8), D / 2 * np.sin(1.8)),
        arrowprops=dict(arrowstyle="-|>", connectionstyle="arc3,rad=0.2", color="tab:green"),
    )
    ax.text(-3.2, 6.4, "ω, torque T", color="tab:green")
    ax.set_aspect("equal")
    ax.axis("off")
    plotting.save(fig)
    done(fig)

    # free body at a displaced position r = 1.5 delta (drawn), forces from eqs 4.13-4.17 (model values)
    r_fb, th_fb = 1.5, math.radians(30.0)
    Frn = base.b * base.k * base.delta * (r_fb - 1.0)  # K_w (r - delta) [N]
    Ff = base.mu * Frn
    Fx = -Frn * math.cos(th_fb) + Ff * math.sin(th_fb)
    Fy = -Frn * math.sin(th_fb) - Ff * math.cos(th_fb)
    fig, ax = plotting.figure(
        "4.5.2",
        note=wrap(
            f"r = {r_fb:g} delta at theta = 30 deg: F_r = K_w(r - delta) = {Frn:.1f} N, "
            f"F_f = mu F_r = {Ff:.1f} N (in -theta)"
        ),
        figsize=(5.6, 5.2),
    )
    ax.plot(np.cos(a) * (D / 2 + dd), np.sin(a) * (D / 2 + dd), color="0.4", ls="--")
    c0 = np.array([math.cos(th_fb), math.sin(th_fb)]) * (dd * r_fb)
    ax.plot(c0[0] + np.cos(a) * D / 2, c0[1] + np.sin(a) * D / 2, color="tab:blue")
    P = c0 + np.array([math.cos(th_fb), math.sin(th_fb)]) * D / 2
    sc = 4.0 / Frn
    ax.annotate(
        "",
        xy=P - sc * Frn * np.array([math.cos(th_fb), math.sin(th_fb)]),
        xytext=P,
        arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.6),
    )
    ax.annotate(
        "",
        xy=P + sc * Ff * np.array([math.sin(th_fb), -math.cos(th_fb)]),
        xytext=P,
        arrowprops=dict(arrowstyle="-|>", color="tab:orange", lw=1.6),
    )
    ax.text(*(P - sc * Frn * np.array([math.cos(th_fb), math.sin(th_fb)]) + [-1.2, 0.3]), "F_r", color="tab:red")
    ax.text(*(P + sc * Ff * np.array([math.sin(th_fb), -math.cos(th_fb)]) + [0.2, -0.4]), "F_f", color="tab:orange")
    ax.annotate(
        "",
        xy=(c0[0] + 2.2 * math.cos(2.0), c0[1] + 2.2 * math.sin(2.0)),
        xytext=(c0[0] + 2.2 * math.cos(1.4), c0[1] + 2.2 * math.sin(1.4)),
        arrowprops=dict(arrowstyle="-|>", connectionstyle="arc3,rad=0.3", color="tab:green"),
    )
    ax.text(c0[0] - 0.5, c0[1] + 2.6, "ω", color="tab:green")
    ax.text(-D / 2, -D / 2 - 1.5, f"F_x = {Fx:+.2f} N, F_y = {Fy:+.2f} N (eqs 4.13/4.14)", fontsize=8)
    ax.set_aspect("equal")
    ax.axis("off")
    plotting.save(fig)
    done(fig)
    print(
        f"free body at r = {r_fb} delta, theta = 30 deg: F_r = {Frn:.3f} N, F_f = {Ff:.3f} N, "
        f"F_x = {Fx:+.3f} N, F_y = {Fy:+.3f} N"
    )

# %% [markdown]
# ## Figures 4.6–4.29 — effect of the imbalance force (N = 100 rpm, λ = 1, F = 0.2 … 3.0 N)
# τ = 0 … 2400 (two revolutions). Below K_dδ/(1+λ) = 0.74 N the drill never touches the wall.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    for F, first in sweep_F:
        four(P_F[F], first)
    rows_F = table("hole metrics, force sweep (last revolution; spread over revolutions 2..)", list(P_F.values()))

# %% [markdown]
# ## Figures 4.30–4.49 — effect of the amplitude modulation factor (N = 100 rpm, F = 0.2 N, λ = 1 … 5)
# At 0.2 N the peak force (1 + λ)F ≤ 1.2 N stays below K_dδ = 1.49 N: none of these orbits reaches the wall,
# so they are the exact closed-form solution of the linear oscillator.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    for L, first in sweep_lam:
        four(P_lam[L], first)
    rows_lam = table("hole metrics, lambda sweep", list(P_lam.values()))

# %% [markdown]
# ## Figures 4.50–4.57 — combined effect (N = 100 rpm, λ = 3, F = 0.4, 0.7, 1.0 N)

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    four(P_comb[0.4], "4.50")
    four(P_comb[0.7], "4.54", kinds=("traj", "locus"))
    four(P_comb[1.0], "4.56", kinds=("traj", "locus"))
    rows_comb = table("hole metrics, combined lambda = 3", list(P_comb.values()))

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
    four(P_N[100.0], "4.62", kinds=("traj", "locus", "locus3d"))
    four(P_N[300.0], "4.65", kinds=("traj", "locus", "locus3d"))
    four(P_N[500.0], "4.68", kinds=("traj", "locus", "locus3d"))
    four(P_N[1000.0], "4.71", kinds=("traj", "locus", "locus3d"))
    four(P_N[3000.0], "4.74", kinds=("traj", "locus", "locus3d"))
    four(P_N[6000.0], "4.77", kinds=("traj", "locus", "locus3d"))
    four(P_N[10000.0], "4.80", kinds=("traj", "locus", "locus3d"))
    four(P_N[14000.0], "4.83", kinds=("traj", "locus", "locus3d"))
    four(P_N[18000.0], "4.86")
    four(P_N[25000.0], "4.90")
    four(P_N[20000.0], "4.94", kinds=("traj", "locus"))
    trajectory(
        "4.98",
        P_N[1200.0],
        note=span_note(P_N[1200.0], cases[key(P_N[1200.0])])
        + "  (caption: 'experimental'; this is the predicted orbit)",
    )

    windows = {
        "4.85.1": (10, 20, "circular"),
        "4.85.2": (40, 50, "circular"),
        "4.85.3": (20, 30, "three-lobed"),
        "4.85.4": (70, 80, "three-lobed"),
        "4.85.5": (30, 40, "elliptical"),
        "4.85.6": (50, 60, "elliptical"),
        "4.85.7": (60, 70, "elliptical"),
        "4.85.8": (80, 90, "elliptical"),
    }
    shape_rows = {}
    print(
        f"{'figure':<8s} {'window':>8s} {'caption':>12s} {'ours':>12s} {'H2/H0':>6s} {'H3/H0':>6s} {'mean r':>7s} {'centroid':>16s}"
    )
    for number, (t0, t1, word) in list(windows.items()) + [("4.96", (50, 60, "three-lobed"))]:
        p = P_N[14000.0] if number != "4.96" else P_N[20000.0]
        res = cases[key(p)]
        t1_ok = min(t1, res.tau_stop)  # an unbounded orbit ends at tau_stop: draw what exists
        if t1_ok <= t0:
            shape_rows[number] = {
                "window": [t0, t1],
                "caption": word,
                "shape": None,
                "tau_stop": res.tau_stop,
                "note": "the orbit left the hole before this window",
            }
            window_missing(number, p, t0, t1)
            print(
                f"{number:<8s} {t0:3d}-{t1:<4d} {word:>12s} {'-':>12s}  unbounded: the orbit left the hole at "
                f"tau = {res.tau_stop:.2f}, before this window"
            )
            continue
        shp = orbit.orbit_shape(res, t0, t1_ok)
        shape_rows[number] = {"window": [t0, t1], "caption": word, **shp}
        cut = "" if t1_ok == t1 else f" (window cut at tau = {t1_ok:.2f}: the orbit left the hole)"
        if cut:
            shape_rows[number]["tau_stop"] = res.tau_stop
        trajectory(number, p, t0, t1_ok, note=span_note(p, res, t0, t1_ok) + f"; our shape: {shp['shape']}{cut}")
        print(
            f"{number:<8s} {t0:3d}-{t1:<4d} {word:>12s} {shp['shape']:>12s} {shp['harmonics'][1]:6.3f} {shp['harmonics'][2]:6.3f} "
            f"{shp['mean_radius']:7.3f}  ({shp['centroid'][0]:+.3f}, {shp['centroid'][1]:+.3f}){cut}"
        )
    rec.set("windows", shape_rows)
    rows_N = table("hole metrics, speed sweep", [P_N[N] for N in sorted(speeds)])

# %% [markdown]
# ## An unbounded orbit (beyond the thesis): N = 9000 rpm, F = 1 N, λ = 1
# Between the 2ρ and ρ resonances the drill stays on the wall and wall friction (a circulatory force) drives a
# backward whirl that grows without bound; `simulate` stops at r = 50 and reports it.

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    res_w = cases[key(P_whirl)]
    trajectory("B4.1", P_whirl)
    print(
        f"{P_whirl.label()}: bounded = {res_w.bounded}, stopped at tau = {res_w.tau_stop:.2f} "
        f"(r = {abs(res_w.evaluate([res_w.tau_stop])[0][0]):.1f})"
    )
    scan = []
    for N in np.arange(1000.0, 25001.0, 1000.0):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)
            r_ = orbit.simulate(base.replace(rpm=float(N), force=force_N, lam=lam), 600.0, n_out=2, tol=1e-9)
        scan.append((float(N), bool(r_.bounded)))
    print("bounded over tau = 0..600 by speed (F, lambda of the speed sweep):")
    print("  unbounded at " + (", ".join(f"{N:.0f}" for N, b in scan if not b) or "none") + " rpm")
    rec.set("bounded_scan_rpm", scan)

# %% [markdown]
# ## The text's claims, tested
#
# Verdicts computed from the tables above (criteria stated in each line); disagreements are logged in
# `discrepancies/ch04.md`. The model is not tuned to agree.

# %%
if figures_mode:  # cases = "single": the one orbit above instead

    def inc(v):
        return all(b > a for a, b in zip(v, v[1:]))

    def g(r, name, default=float("nan")):
        """A hole metric of a case, NaN (or ``default``) when the orbit left before one revolution."""
        return r.get(name, default)

    claims = {}
    a3F = [g(r, "a3_um") for r in rows_F]
    a3L = [g(r, "a3_um") for r in rows_lam]
    claims["4.6.4 three lobes more prominent as F grows"] = bool(
        all(g(r, "lobes_last") == 3 for r in rows_F) and inc(a3F)
    )
    claims["4.6.4 three lobes more prominent as lambda grows"] = bool(
        all(g(r, "lobes_last") == 3 for r in rows_lam) and inc(a3L)
    )
    ronC = [g(r, "ron_lsc_um") for r in rows_comb]
    claims["4.6.4 unevenness grows with F at lambda = 3"] = bool(inc(ronC))
    low = [r for r in rows_N if r["rpm"] <= 1200]
    claims["4.6.6.1 three-lobed holes at 100-1000 rpm"] = bool(all(g(r, "lobes_last") == 3 for r in low))
    mid = {r["rpm"]: r for r in rows_N}
    poly_low = max(g(mid[N], "polygonality") for N in (100.0, 300.0, 500.0, 1000.0))
    claims["4.6.6.2 polygonal (sharper) at 3000-6000 rpm than at <= 1000 rpm"] = bool(
        min(g(mid[3000.0], "polygonality"), g(mid[6000.0], "polygonality")) > poly_low
    )
    hi_speeds = (14000.0, 18000.0, 20000.0, 25000.0)
    for lo_, hi_, Ns in (("10000", "14000", (10000.0, 14000.0)), ("18000", "25000", (18000.0, 20000.0, 25000.0))):
        claims[f"4.6.6.3 shape changes with depth at {lo_}-{hi_} rpm (second half of the span)"] = bool(
            all(len(g(mid[N], "lobes_steady", [])) > 1 or g(mid[N], "ron_spread_steady") > 0.05 for N in Ns)
        )
    claims["4.6.6.3 centre wanders at 18000-25000 rpm (offset > 0.1 um, second half of the span)"] = bool(
        all(g(mid[N], "offset_max_steady_um") > 0.1 for N in (18000.0, 20000.0, 25000.0))
    )
    claims["4.6.6.3 centre wanders at 18000-25000 rpm (offset > 0.1 um, start-up included)"] = bool(
        all(g(mid[N], "offset_max_um") > 0.1 for N in (18000.0, 20000.0, 25000.0))
    )
    print(f"3-lobe amplitude [um] vs F {[0.2, 0.5, 1.0, 1.5, 2.0, 3.0]}: " + ", ".join(f"{v:.4f}" for v in a3F))
    print("3-lobe amplitude [um] vs lambda 1..5: " + ", ".join(f"{v:.4f}" for v in a3L))
    print("RON [um] vs F at lambda = 3 (0.4, 0.7, 1.0 N): " + ", ".join(f"{v:.4f}" for v in ronC))
    print(
        f"polygonality at 100/300/500/1000 rpm: max {poly_low:.3f}; 3000: {g(mid[3000.0], 'polygonality'):.3f}, "
        f"6000: {g(mid[6000.0], 'polygonality'):.3f}"
    )
    for N in (10000.0,) + hi_speeds:
        if "lobes_last" not in mid[N]:
            print(f"{N:7.0f} rpm: {mid[N]['note']}")
            continue
        print(
            f"{N:7.0f} rpm: lobes over revs 2.. {mid[N]['lobes_over_revs']} (second half {mid[N]['lobes_steady']}), "
            f"RON spread {mid[N]['ron_spread']:.3f} ({mid[N]['ron_spread_steady']:.3f}); centre offset rev 1 "
            f"{mid[N]['offset_first_um']:.3f} um, max over revs 2.. {mid[N]['offset_max_um']:.4f} um "
            f"(second half {mid[N]['offset_max_steady_um']:.4f} um)"
        )
    if at_thesis:
        for c, v in claims.items():
            print(f"{'agrees' if v else 'DISAGREES':>9s}  {c}")
        rec.set("claims", claims)
    else:
        print("claim verdicts (4.6.x): evaluated only at the thesis's parameters (" + run.differs_text() + ")")
    rec.set(
        "cases",
        {
            "force_sweep": rows_F,
            "lambda_sweep": rows_lam,
            "combined": rows_comb,
            "speed_sweep": rows_N,
            "whirl_9000": summary(P_whirl),
        },
    )

# %% [markdown]
# ### The other reading of the lip direction
# Section 4.2 puts the lips perpendicular to the imbalance direction R (our default). If instead the lips lay
# along R (lip_angle = 0), the quasi-static centre displacement would add directly to the lip radius. The same
# orbits, read that way:

# %%
if figures_mode:  # cases = "single": the one orbit above instead
    alt = {}
    print(f"{'case':<38s} {'lobes':>5s} {'A3 um':>8s} {'RON lsc':>8s} {'poly':>6s}   (lips along R)")
    for p in list(P_F.values()) + [P_lam[5.0], P_N[3000.0], P_N[6000.0], P_N[14000.0]]:
        if not orbit.revolutions(cases[key(p)]):
            print(f"{p.label():<38s} less than one revolution before the orbit left 50 clearances")
            continue
        h0 = orbit.hole_history(cases[key(p)], radius=R_lip, lip_angle=0.0, max_revolutions=20)["last"]
        alt[p.label()] = {
            "lobes": h0["lobes"],
            "a3_um": h0["harmonics"][3] / 1e-6,
            "ron_lsc_um": h0["ron_lsc"] / 1e-6,
            "polygonality": h0["polygonality"],
        }
        print(
            f"{p.label():<38s} {h0['lobes']:5d} {h0['harmonics'][3] / 1e-6:8.4f} {h0['ron_lsc'] / 1e-6:8.4f} "
            f"{h0['polygonality']:6.3f}"
        )
    rec.set("lips_along_force", alt)

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
