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
# chapter-4 parameters derived from it (`orbit.derived_parameters`: K_d of chapter 2, ω_n of chapter 3, K_w of eq 4.6)
# instead of Table 4.1, and its lip radius D/2.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
rpm = 100.0  # spindle speed N of figures 6.2-6.14
revolutions = 3.0  # time span of every time plot, in spindle revolutions (the thesis does not state it)
stiffness_model = "half-sine"  # the nonlinear model of figs 6.7, 6.9, 6.12-6.21: half-sine or bilinear
kt_Nm_per_rad = None  # drill torsional stiffness; None: measured at a tested D (13 mm: eq 5.4), else the ch-5 fit c D^n
Kc_Nm_rad = 100.0  # stiffness added by the work in the cutting direction (eq 6.1, the thesis's choice)
J_kg_m2 = None  # tip inertia; None: the drill lumped at its tip (inertia_section below)
inertia_section = "strip"  # section for J: strip (D x b, as chapters 2-4) or cylinder (solid bar, upper bound)
zeta = 0.07  # torsional damping ratio (Table 4.1's lateral value, reused)
torque_Nm = None  # mean cutting torque T; None: the specific-cutting-force estimate below
feed_mm_rev = 0.2  # feed per revolution of the 13 mm drill
kc1_N_mm2 = 1350.0  # specific cutting force at a 1 mm chip thickness (ISCAR's material group 1, DIN/ISO 513 and VDI 3323: non-alloy steel < 0.25 % C)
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
density_kg_m3 = 7850.0  # steel
force_N = 0.2  # orbit imbalance force of figs 6.10-6.14
lam_orbit = 1.0  # orbit force modulation of figs 6.10-6.14
coupled_cases = [[200.0, 0.3, 1.5], [200.0, 0.2, 2.0], [200.0, 0.2, 3.0]]  # [rpm, F_N, lambda]: 6.15-17, 6.18-20, 6.21
n_out = 4001  # output samples per time plot

# %%
from drillcore import runs

run = runs.start("ch06_torsional_vibration", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import matplotlib.patches as mpatches
import numpy as np

from drillcore import orbit, plotting, report, thesis, torsion
from drillcore.params import MM, rpm_to_rad_s, section_inertias

plotting.use_style()

drill = run.drill()
at_thesis = run.compare  # thesis comparisons apply only at the thesis's parameters
own_drill = any(name in runs.DRILL_PARAMETERS for name, _, _ in run.differs)  # the drill is not the thesis's
omega = float(rpm_to_rad_s(rpm))
revs = float(revolutions)
t_end = revs * 2 * math.pi / omega
stiff = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)  # given, measured at a tested D, or the fit
kt = stiff.kt
kc = float(Kc_Nm_rad)
feed = feed_mm_rev * MM
J = torsion.tip_inertia(drill, density_kg_m3, inertia_section) if J_kg_m2 is None else float(J_kg_m2)
C = torsion.damping_coefficient(zeta, kt, J)
T_sandvik = torsion.drilling_torque(
    drill.diameter, feed, kc1_N_mm2 * 1e6, mc, math.radians(point_angle_deg), math.radians(rake_deg)
)
T_catalogue = torsion.drilling_torque_catalogue(drill.diameter, feed, catalogue_K)
T = T_sandvik if torque_Nm is None else float(torque_Nm)
R = drill.diameter / 2
wt = torsion.natural_frequency(kt, J)
J_other = torsion.tip_inertia(drill, density_kg_m3, "cylinder" if inertia_section == "strip" else "strip")
rec = report.Record(run.stem, run=run)
lam = {"A": float(lam_A), "B": float(lam_B)}
# the chapter-4 orbit of figs 6.10-6.21: Table 4.1 at the thesis drill, else derived from this drill and its K_t
if own_drill:
    der = orbit.derived_parameters(drill, density=density_kg_m3, kt=kt)
    if der.omega_n is None:
        raise RuntimeError("the orbit at this drill needs omega_n from chapter 3: " + der.omega_n_note)
    orbit_base = orbit.OrbitParams(alpha=der.alpha, k=der.k, omega_n=der.omega_n)
    orbit_src = (
        f"derived from this drill (eqs 4.6, 4.26, 4.27, ch. 3): alpha = {der.alpha:.4g}, "
        f"k = {der.k / 1e3:.4g} N/mm, omega_n = {der.omega_n:.4g} rad/s; xi, delta, mu of Table 4.1"
    )
    orbit_name = "derived"
else:
    orbit_base = orbit.OrbitParams()
    orbit_src = "xi, alpha, k, delta, mu, omega_n of chapter 4 (drillcore.orbit.OrbitParams defaults)"
    orbit_name = "Table 4.1"

rows = [
    (
        "K_t",
        f"{kt:.3f} Nm/rad",
        ("measured: 13 mm drill, cutting direction, 5.6992 Nm/deg x 180/pi (eq 5.4)" if at_thesis else stiff.note),
    ),
    ("K_c", f"{kc:.3f} Nm/rad", "the thesis's choice (eq 6.1)" if Kc_Nm_rad == 100.0 else "parameter"),
    (
        "J",
        f"{J:.4e} kg m^2",
        (
            f"{inertia_section} section, rho = {density_kg_m3:g} kg/m^3, lumped at the tip: "
            f"rho I_p L / 3 (Rayleigh, static twist shape); the {'cylinder' if inertia_section == 'strip' else 'strip'} "
            f"would give {J_other:.3e}"
        )
        if J_kg_m2 is None
        else "parameter",
    ),
    ("zeta", f"{zeta:.3f}", "Table 4.1's damping ratio (lateral), reused for torsion" if zeta == 0.07 else "parameter"),
    ("C_d", f"{C:.4e} N m s/rad", "2 zeta sqrt(K_t J)"),
    ("omega_t", f"{wt:.1f} rad/s = {wt / 2 / math.pi:.1f} Hz", f"sqrt(K_t/J): {wt / omega:.0f} x the spindle speed"),
    (
        "T",
        f"{T:.3f} N m",
        (
            f"M_c = k_c f D^2/8, k_c = k_c1 h_m^-mc (1 - gamma/100), h_m = (f/2) sin(point/2) "
            f"(Sandvik Coromant's formula); f = {feed_mm_rev:g} mm/rev, k_c1 = {kc1_N_mm2:g} N/mm^2, m_c = {mc:g} "
            f"(ISCAR's material group 1 per DIN/ISO 513 and VDI 3323, non-alloy steel < 0.25 % C), point {point_angle_deg:g} deg, "
            f"gamma = {rake_deg:g} deg"
        )
        if torque_Nm is None
        else "parameter",
    ),
    (
        "T (cross-check)",
        f"{T_catalogue:.3f} N m",
        f"catalogue formula K D^2 (0.630 + 16.84 f) 1e-2, K = {catalogue_K:g} "
        "(Tungaloy, S20C): includes the chisel edge; an upper estimate",
    ),
    ("lambda, type A", f"{lam['A']:.2f}", f"higher fluctuation: torque {1 - lam['A']:.2f} T .. {1 + lam['A']:.2f} T"),
    ("lambda, type B", f"{lam['B']:.2f}", f"lower fluctuation: torque {1 - lam['B']:.2f} T .. {1 + lam['B']:.2f} T"),
    (
        "N, omega",
        f"{rpm:g} rpm = {omega:.4f} rad/s",
        ("the thesis's speed for figs 6.2-6.14" if at_thesis else "the speed of figs 6.2-6.14 (parameter rpm)"),
    ),
    ("R", f"{R / MM:.2f} mm", "lip radius D/2 in theta_c = S/R (eqs 6.9-6.10)"),
    ("orbit", orbit_name, orbit_src),
]
print(f"{'parameter':<16s} {'value':<32s} source / reasoning")
for name, value, src in rows:
    print(f"{name:<16s} {value:<32s} {src}")
rec.set(
    "derived",
    {
        "Kt_Nm_rad": kt,
        "Kc_Nm_rad": kc,
        "J_kg_m2": J,
        "J_other_section_kg_m2": J_other,
        "C_Nms_rad": C,
        "omega_t_rad_s": wt,
        "omega_rad_s": omega,
        "omega_t_over_omega": wt / omega,
        "torque_Nm": T,
        "torque_sandvik_Nm": T_sandvik,
        "torque_catalogue_Nm": T_catalogue,
        "t_end_s": t_end,
    },
)
if own_drill:
    print(
        f"this run's drill: {drill.describe()}; section inertias: {section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]}"
    )
    rec.set(
        "drill",
        {
            "kt_source": stiff.source,
            "kt_note": stiff.note,
            "orbit": orbit_name,
            "orbit_alpha": orbit_base.alpha,
            "orbit_k_N_per_m": orbit_base.k,
            "orbit_omega_n_rad_s": orbit_base.omega_n,
            "lip_radius_m": R,
        },
    )
rec.check("5.4a", kt, 5e-6, ref=thesis.value("5.4a", 1), label="K_snc = K_t (eqs 6.1, 6.2)", unit="Nm/rad", digits=6)
rec.check(
    "6.1", kc, 1e-12, label="K_c: an input taken from eq 6.1 (recorded, not a reproduction)", unit="Nm/rad", digits=6
)
rec.check("6.3", kt + kc, 5e-6, label="K_sc = K_t + K_c (eq 6.3)", unit="Nm/rad", digits=6)


def mrad(x):
    return 1e3 * np.asarray(x)


# %% [markdown]
# ## Figure 6.1 — Schematic of Drill Torsional Stiffness in Cutting Direction
# Redrawn from the model: the drill's torsional spring K_t between the spindle and the tip inertia J, and the
# work's K_c in parallel, engaged only while the drill twists in the cutting direction (second half of each
# revolution): K_s = K_t, or K_t + K_c.


# %%
def zigzag(x0, x1, y, n=8, amp=0.12):
    xs = np.linspace(x0, x1, 2 * n + 1)
    ys = y + amp * np.array([0] + [(-1) ** k for k in range(2 * n - 1)] + [0])
    return xs, ys


fig, ax = plotting.figure("6.1", note="springs in parallel in the cutting direction", figsize=(6.4, 3.6))
ax.add_patch(mpatches.Rectangle((-0.35, -1.3), 0.35, 2.6, hatch="///", fill=False, ec="0.3"))
ax.text(-0.18, 1.45, "spindle", ha="center")
ax.plot(*zigzag(0.0, 2.6, 0.55), color="tab:blue")
ax.text(1.3, 0.8, f"K_t = {kt:.1f} Nm/rad (drill)", ha="center", color="tab:blue")
ax.add_patch(mpatches.FancyBboxPatch((2.6, -0.6), 0.7, 1.6, boxstyle="round,pad=0.02", fc="0.85", ec="k"))
ax.text(2.95, 0.2, "J", ha="center", va="center", fontsize=12)
ax.text(2.95, -0.85, "drill tip", ha="center", fontsize=8)
ax.plot(*zigzag(3.3, 5.2, -0.35), color="tab:red")
ax.plot([5.2, 5.45], [-0.35, -0.35], color="tab:red")
ax.add_patch(mpatches.Rectangle((5.55, -1.3), 0.35, 2.6, hatch="\\\\\\", fill=False, ec="0.3"))
ax.plot([5.45, 5.45], [-0.6, -0.1], color="tab:red", lw=2)
ax.text(5.72, 1.45, "work", ha="center")
ax.text(4.25, -0.05, f"K_c = {kc:.1f} Nm/rad", ha="center", color="tab:red")
ax.text(4.2, -1.15, "engaged only in the cutting direction\n(π < ωt ≤ 2π)", ha="center", fontsize=7.5, color="tab:red")
ax.annotate("", xy=(3.5, 1.2), xytext=(2.4, 1.2), arrowprops=dict(arrowstyle="->", color="k"))
ax.text(2.95, 1.3, "θ", ha="center")
ax.set_xlim(-0.6, 6.2)
ax.set_ylim(-1.7, 1.8)
ax.set_aspect("equal")
ax.axis("off")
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
    fig, ax = plotting.figure(number, note=f"N = {rpm:g} rpm; {note}")
    ax.plot(tt, torsion.system_stiffness(tt, omega, kt, kc, model), label=f"K_s(t), {model}")
    if model == "half-sine":
        ax.plot(
            tt,
            torsion.system_stiffness(tt, omega, kt, kc, model, as_printed=True),
            "--",
            color="0.5",
            lw=1,
            label="eq 6.5 as printed: K_t + K_c sin ωt (falls)",
        )
    for k in range(1, int(2 * revs) + 1):
        ax.axvline(k * math.pi / omega, color="0.85", lw=0.8, zorder=0)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("system torsional stiffness K_s [Nm/rad]")
    ax.legend(loc="lower right", fontsize=8)
    plotting.save(fig)
print(
    f"K_snc = {kt:.3f} Nm/rad, K_sc = {kt + kc:.3f} Nm/rad; half-sine: mean over a revolution "
    f"{kt + kc / math.pi:.3f} Nm/rad (bilinear {kt + kc / 2:.3f})"
)

# %% [markdown]
# ## Figures 6.4, 6.5 — Torque v/s Time, Type A and Type B (N = 100 rpm)
# T(1 − λ sin ωt) with the mean torque T of the parameter table and λ_A > λ_B (the text only says Type A fluctuates
# more than Type B; the two levels are our stated choice).

# %%
for number, typ in (("6.4", "A"), ("6.5", "B")):
    fig, ax = plotting.figure(number, note=f"T = {T:.2f} N m, λ = {lam[typ]:.2f}, N = {rpm:g} rpm")
    ax.plot(tt, torsion.torque(tt, T, lam[typ], omega), label=f"type {typ}: T (1 − {lam[typ]:.2f} sin ωt)")
    ax.axhline(T, color="0.5", ls="--", lw=1, label="mean cutting torque T")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("torque [N m]")
    ax.set_ylim(0, T * (1 + max(lam.values())) * 1.1)
    ax.legend(loc="lower right", fontsize=8)
    plotting.save(fig)

# %% [markdown]
# ## Figures 6.6–6.9 — Angular Displacement v/s Time (types A and B, linear and nonlinear stiffness)
# Eq 6.6 from the static twist under the mean torque (the thesis's "initial displacement", θ(0) = T/K_s(0⁺)). The
# dashed line is the quasi-static limit T(1 − λ sin ωt)/K_s(t); the nonlinear figures repeat the linear response
# thin for comparison.

# %%
responses = {}
for typ in ("A", "B"):
    for model in ("linear", stiffness_model):
        responses[typ, model] = torsion.simulate(t_end, T, lam[typ], omega, kt, kc, J, C, model, n_out=n_out)


def response_figure(number, typ, model, note=""):
    r = responses[typ, model]
    fig, ax = plotting.figure(
        number,
        note=f"torque type {typ} (λ = {lam[typ]:.2f}), {model} stiffness, N = {rpm:g} rpm"
        + (f"; {note}" if note else ""),
    )
    if model != "linear":
        ax.plot(
            r.t, mrad(responses[typ, "linear"].theta), color="0.7", lw=0.9, label="linear stiffness (for comparison)"
        )
    ax.plot(r.t, mrad(r.theta), color="tab:blue", label="θ(t), eq 6.6")
    ax.plot(r.t, mrad(r.quasi_static), "--", color="tab:orange", lw=1, label="quasi-static T(1 − λ sin ωt)/K_s(t)")
    ax.axhline(mrad(T / kt), color="0.5", ls=":", lw=1, label="static twist T/K_t")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("angular displacement θ [mrad]")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * (hi - lo))
    ax.legend(loc="upper center", fontsize=7.5, ncol=2)
    plotting.save(fig)


response_figure("6.6", "A", "linear")
response_figure("6.7", "A", stiffness_model)
response_figure("6.8", "B", "linear")
response_figure("6.9", "B", stiffness_model)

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
decay = 1.0 / (zeta * wt) if zeta > 0 else t_end
claims = {}
ext = {
    key: torsion.response_extremes(t_end, T, lam[key[0]], omega, kt, kc, J, C, key[1], n_out=n_out) for key in responses
}
print(
    f"{'type':>4s} {'model':>9s} {'max θ [mrad]':>13s} {'min θ [mrad]':>13s} {'mean θ [mrad]':>14s} "
    f"{'peak cut':>9s} {'expected':>9s} {'max |θ-θqs|/θ':>14s} {'θ̇-reading qs':>14s}"
)
for typ in ("A", "B"):
    for model in ("linear", stiffness_model):
        r, e = responses[typ, model], ext[typ, model]
        late = r.t > min(20 * decay, 0.1 * t_end)
        if model == "bilinear":
            late &= np.mod(r.t, math.pi / omega) > min(20 * decay, 0.05 * t_end)
        dev = float(np.max(np.abs(r.theta - r.quasi_static)[late]) / np.max(np.abs(r.quasi_static)))
        cut = 1.0 - e.max / ext[typ, "linear"].max
        expected = torsion.quasi_static_peak_suppression(lam[typ], kt, kc, model)
        rate = torsion.quasi_static_peak_suppression(lam[typ], kt, kc, model, engage="rate")
        print(
            f"{typ:>4s} {model:>9s} {1e3 * e.max:13.5f} {1e3 * e.min:13.5f} {1e3 * r.theta.mean():14.5f} "
            f"{100 * cut:8.2f}% {100 * expected:8.2f}% {dev:14.2e} {100 * rate:13.2f}%"
        )
        claims[f"{typ}_{model}"] = {
            "max_mrad": 1e3 * e.max,
            "min_mrad": 1e3 * e.min,
            "mean_mrad": 1e3 * float(r.theta.mean()),
            "peak_suppression": cut,
            "peak_suppression_quasi_static": expected,
            "peak_suppression_quasi_static_rate_reading": rate,
            "quasi_static_deviation": dev,
        }
rec.set("section_6_4", claims)
lag = float(np.angle(kt - J * omega**2 + 1j * C * omega))
print(
    f"phase lag of the linear response: {math.degrees(lag):.3e} deg = {lag / omega:.3e} s "
    f"(2 zeta omega/omega_t = {2 * zeta * omega / wt:.3e} rad): invisible on a {t_end:.2f} s plot"
)
rec.set("phase_lag_rad", lag)
rec.set("phase_lag_s", lag / omega)
if stiffness_model == "bilinear":
    print("bilinear: the peak is the overshoot of the ringing after a switch, not the quasi-static peak at 3π/2")

# %% [markdown]
# ## Figure B6.1 — beyond the thesis: the bilinear stiffness rings at every switch
# The thesis simulates only the half-sine model. With the bilinear step (section 6.2.1) the quasi-static twist jumps
# by T(1 − λ sin ωt)(1/K_t − 1/(K_t + K_c)) at every half revolution, and the drill rings at its torsional natural
# frequency, decaying as exp(−ζω_t t). Left: the type-A response over the span, with every switch resolved (dense
# re-integration after each switch; the output grid alone aliases the ~0.1 ms ringing); right: the first switch at
# ωt = π.

# %%
eb = (
    ext["A", "bilinear"]
    if stiffness_model == "bilinear"
    else torsion.response_extremes(t_end, T, lam["A"], omega, kt, kc, J, C, "bilinear", n_out=n_out)
)
t_sw = math.pi / omega
span = 8 * decay
zoom = torsion.simulate(
    t_sw + span, T, lam["A"], omega, kt, kc, J, C, "bilinear", n_out=int(400 * (t_sw + span) / span) + 1
)
f_hi = torsion.natural_frequency(kt + kc, J) / 2 / math.pi
fig, (a1, a2) = plotting.figure(
    "B6.1",
    note=f"type A, N = {rpm:g} rpm; ringing at {wt / 2 / math.pi / 1e3:.2f} kHz (K_t) and "
    f"{f_hi / 1e3:.2f} kHz (K_t + K_c), decay time 2J/C_d = {1e3 * decay:.2f} ms",
    ncols=2,
    figsize=(8.4, 4.0),
)
a1.plot(eb.t, mrad(eb.theta), lw=0.6, label="θ(t), bilinear (switches resolved)")
a1.plot(
    eb.t,
    mrad(torsion.quasi_static(eb.t, T, lam["A"], omega, kt, kc, "bilinear")),
    "--",
    color="tab:orange",
    lw=0.9,
    label="quasi-static",
)
n_sw = int(math.floor(t_end * omega / math.pi + 1e-9))
a1.plot([], [], " ", label=f"{n_sw} switches; max {mrad(eb.max):.2f}, min {mrad(eb.min):.2f} mrad")
a1.set_xlabel("time t [s]")
a1.set_ylabel("θ [mrad]")
a1.legend(loc="lower right", fontsize=7.5)
w = zoom.t > t_sw - 0.15 * span
a2.plot(1e3 * (zoom.t[w] - t_sw), mrad(zoom.theta[w]), lw=0.9)
a2.plot(1e3 * (zoom.t[w] - t_sw), mrad(zoom.quasi_static[w]), "--", color="tab:orange", lw=0.9)
a2.set_xlabel("time after the switch at ωt = π [ms]")
a2.set_ylabel("θ [mrad]")
plotting.save(fig)
jump = T * (1 - lam["A"] * math.sin(math.pi)) * (1 / kt - 1 / (kt + kc))
zx = torsion.response_extremes(
    t_sw + span, T, lam["A"], omega, kt, kc, J, C, "bilinear", n_out=zoom.t.size, t_from=t_sw
)
print(
    f"quasi-static jump at the switch {mrad(jump):.4f} mrad; overshoot below the new level "
    f"{mrad(zoom.quasi_static[-1] - zx.min):.4f} mrad; over the span, with every switch "
    f"resolved: max {mrad(eb.max):.4f} mrad at t = {eb.t_max:.4f} s, min {mrad(eb.min):.4f} mrad at t = {eb.t_min:.4f} s"
)

# %% [markdown]
# ## The coupled model (section 6.5): the orbit of chapter 4 and θ_c = S/R
# Each case runs the chapter-4 orbit (`drillcore.orbit.simulate`, Table 4.1 parameters — at another drill the
# parameters derived from it, see the parameter table — drill at rest at the hole centre), takes θ_c(t) = δ √(x² + y²)/R on t = τ/ω_n, and integrates eq 6.11 (eq 6.13 as intended) with torque
# type A and the nonlinear stiffness, beside the same run without θ_c. The captions' λ is the orbit's force
# modulation; the torque is type A throughout (the text names no other type for figs 6.14–6.21) — a reading, logged.
# Since the coupling is one-way, the orbits are those of chapter 4.

# %%
cases = {"6.14": (rpm, force_N, lam_orbit)}
for number, case in zip(("6.17", "6.20", "6.21"), coupled_cases):
    cases[number] = tuple(float(v) for v in case)
coupled = {}
for number, (n_rpm, F, lo) in cases.items():
    p = orbit_base.replace(rpm=n_rpm, force=F, lam=lo)
    te = revs * 60.0 / n_rpm
    coupled[number] = (
        p,
        torsion.simulate_coupled(p, te, T, lam["A"], kt, kc, J, C, stiffness_model, radius=R, n_out=n_out, warn=False),
    )
    if not coupled[number][1].bounded:
        print(
            f"fig {number}: the orbit at N = {n_rpm:g} rpm, F = {F:g} N, λ = {lo:g} is unbounded (friction-driven "
            f"whirl, chapter 4): no coupled torsional response; its lip-locus and θ figures are skipped "
            f"(change coupled_cases / force_N, lam_orbit)"
        )


def bounded_only(fn):
    def wrapped(number, *args, **kw):
        cr = next(a for a in args if isinstance(a, torsion.CoupledResult))
        if not cr.bounded:
            print(f"figure {number} skipped: unbounded orbit")
            return
        fn(number, *args, **kw)

    return wrapped


def trajectory_figure(number, p, cr):
    fig, ax = plotting.figure(
        number,
        note=f"N = {p.rpm:g} rpm, F = {p.force:g} N, λ = {p.lam:g}; "
        f"τ = 0–{cr.orbit.tau[-1]:.0f} ({revs:g} revolutions)",
        figsize=(6.4, 6.0),
    )
    ax.plot(cr.orbit.x, cr.orbit.y, lw=0.7)
    c = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(c), np.sin(c), color="0.6", ls="--", lw=0.8, label="clearance r = 1 (δ)")
    ax.plot(0, 0, "k+")
    ax.set_aspect("equal")
    lim = max(1.1, 1.05 * np.max(np.hypot(cr.orbit.x, cr.orbit.y)))
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel("x = X/δ")
    ax.set_ylabel("y = Y/δ")
    ax.legend(loc="upper right", fontsize=7.5)
    plotting.save(fig)


@bounded_only
def locus_figure(number, p, cr):
    """As in chapter 4: the lips' radial deviation from the nominal circle R = D/2, magnified (R/delta = 162.5 at the
    thesis drill)."""
    tau_cut = 14.0 / p.xi  # 14 decay times of the start-up transient
    loc = orbit.lip_locus(cr.orbit, cr.orbit.tau[cr.orbit.tau > tau_cut], radius=R)
    mag = 0.25 * R / np.max(np.abs(loc.deviation))
    fig, ax = plotting.figure(
        number,
        note=f"N = {p.rpm:g} rpm, F = {p.force:g} N, λ = {p.lam:g}; t > {tau_cut / p.omega_n:.2f} s;\n"
        f"radial deviation magnified x{mag:.0f} (max {1e6 * np.max(np.abs(loc.deviation)):.3f} µm)",
        figsize=(6.4, 6.2),
    )
    c = np.linspace(0, 2 * np.pi, 361)
    ax.plot(
        R / MM * np.cos(c), R / MM * np.sin(c), color="0.6", ls="--", lw=0.8, label=f"nominal circle R = {R / MM:g} mm"
    )
    for k, col in ((0, "tab:blue"), (1, "tab:orange")):
        rr = (R + mag * loc.deviation[k]) / MM
        ax.plot(rr * np.cos(loc.angle[k]), rr * np.sin(loc.angle[k]), lw=0.6, color=col, label=f"lip {k + 1}")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm] (deviation magnified)")
    ax.set_ylabel("y [mm] (deviation magnified)")
    ax.legend(loc="upper right", fontsize=7.5)
    plotting.save(fig)


@bounded_only
def theta_figure(number, cr, which, note):
    r = cr.coupled if which == "coupled" else cr.uncoupled
    fig, ax = plotting.figure(number, note=note)
    ax.plot(r.t, mrad(r.theta), color="tab:red" if which == "coupled" else "tab:blue", label=f"θ(t), {which}")
    ax.axhline(mrad(T / kt), color="0.5", ls=":", lw=1, label="static twist T/K_t")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("angular displacement θ [mrad]")
    ax.legend(loc="lower right", fontsize=7.5)
    plotting.save(fig)


@bounded_only
def overlap_figure(number, p, cr):
    fig, (a1, a2) = plotting.figure(
        number,
        note=f"N = {p.rpm:g} rpm, F = {p.force:g} N, λ = {p.lam:g}; torque type A, {stiffness_model} stiffness",
        nrows=2,
        sharex=True,
        figsize=(6.4, 5.6),
        gridspec_kw={"height_ratios": [2, 1]},
    )
    u, c = cr.uncoupled, cr.coupled
    a1.plot(u.t, mrad(u.theta), color="tab:blue", lw=1.1, label="uncoupled (eq 6.6)")
    a1.plot(c.t, mrad(c.theta), color="tab:red", lw=1.1, label="coupled (eq 6.11)")
    a1.set_ylabel("θ [mrad]")
    a1.legend(loc="lower right", fontsize=7.5)
    a2.plot(c.t, mrad(c.theta - u.theta), color="k", lw=1, label="θ_coupled − θ_uncoupled")
    a2.plot(c.t, -mrad(c.theta_c), "--", color="tab:orange", lw=1, label="−θ_c = −S/R")
    a2.axhline(0, color="0.6", lw=0.8)
    a2.set_xlabel("time t [s]")
    a2.set_ylabel("difference [mrad]")
    a2.legend(loc="lower right", fontsize=7.5)
    plotting.save(fig)


# %% [markdown]
# ## Figures 6.10–6.14 — N = 100 rpm, F = 0.2 N, λ = 1
# 6.10: the drill-centre trajectory (x, y) of chapter 4, from rest at the centre; 6.11: the locus of the outermost
# points of both lips (`drillcore.orbit.lip_locus`), after the start-up transient (14 decay times 1/(ξω_n), t > 0.1 s). The lips are normal to
# the imbalance force (section 4.2), so the centre's displacement barely moves them radially: since R/δ = 162.5 (thesis drill) the
# locus is drawn as the radial deviation from the nominal circle, magnified by the factor on the figure. 6.12/6.13: θ without and with the coupling; 6.14: both
# overlapped, with their difference against −θ_c below.

# %%
p, cr = coupled["6.14"]
trajectory_figure("6.10", p, cr)
locus_figure("6.11", p, cr)
theta_figure("6.12", cr, "uncoupled", f"torque type A, {stiffness_model} stiffness, no coupling, N = {p.rpm:g} rpm")
theta_figure("6.13", cr, "coupled", f"torque type A, {stiffness_model} stiffness, with coupling, N = {p.rpm:g} rpm")
overlap_figure("6.14", p, cr)

# %% [markdown]
# ## Figures 6.15–6.17 — N = 200 rpm, F = 0.3 N, λ = 1.5

# %%
p, cr = coupled["6.17"]
trajectory_figure("6.15", p, cr)
locus_figure("6.16", p, cr)
overlap_figure("6.17", p, cr)

# %% [markdown]
# ## Figures 6.18–6.20 — N = 200 rpm, F = 0.2 N, λ = 2; figure 6.21 — λ = 3

# %%
p, cr = coupled["6.20"]
trajectory_figure("6.18", p, cr)
locus_figure("6.19", p, cr)
overlap_figure("6.20", p, cr)
p, cr = coupled["6.21"]
overlap_figure("6.21", p, cr)

# %% [markdown]
# ### The claims of sections 6.6–6.7, measured
# "The angular displacements for coupled case are always smaller than that for uncoupled case", the plot "shifted
# downward by small amount". Subtracting eq 6.6 from eq 6.11, the difference Δθ = θ_coupled − θ_uncoupled obeys
# J Δθ̈ + C_d Δθ̇ + K_s Δθ = −K_s θ_c whatever the torque, so quasi-statically Δθ = −θ_c = −S/R ≤ 0: the claim holds
# *by construction* (θ_c ≥ 0 enters with the sign of the mean torque's twist) — to within the inertial term
# Δθ + θ_c ≈ (J θ̈_c + C_d θ̇_c)/K_s. That term is largest where the orbit passes near the hole centre (the modulated
# force vanishes for λ ≥ 1): there θ_c is smallest and most sharply curved, and it can exceed θ_c, so Δθ briefly
# turns *positive*. Sampled plots cannot show this; `torsion.coupling_difference` integrates Δθ directly (exact
# θ_c from the orbit) at the integrator's step and at 1 µs around every centre passage. We measure after the first
# lateral transient (t > 20 ms): the bound on |Δθ + θ_c|, the largest Δθ and where, and the mean shift relative to
# the mean twist.


# %%
def up2(x):
    """x rounded up to two significant figures (printed bounds)."""
    if x == 0:
        return 0.0
    e = math.floor(math.log10(abs(x))) - 1
    return math.copysign(math.ceil(abs(x) / 10**e) * 10**e, x)


print(
    f"{'fig':>5s} {'N':>5s} {'F [N]':>6s} {'λ':>4s} {'max r':>6s} {'max θc [mrad]':>14s} {'Δθ min [mrad]':>14s} "
    f"{'|Δθ+θc| ≤ [rad]':>16s} {'max Δθ [rad]':>13s} {'at t [ms]':>10s} {'θc there [rad]':>15s} {'mean shift':>11s}"
)
coupling = {}
for number, (p, cr) in coupled.items():
    if not cr.bounded:
        coupling[number] = {"rpm": p.rpm, "force_N": p.force, "lam_orbit": p.lam, "bounded": False}
        print(f"{number:>5s} {p.rpm:5.0f} {p.force:6.2f} {p.lam:4.1f}  unbounded orbit: no coupled response")
        continue
    c, u = cr.coupled, cr.uncoupled
    late = c.t > 0.02
    d = (c.theta - u.theta)[late]
    cd = torsion.coupling_difference(cr, t_from=0.02)
    smaller = cd.excursion < 0
    verdict = f"smaller by θ_c to within |Δθ + θ_c| ≤ {up2(cd.bound):.1e} rad" + (
        "; at every instant (dense check)"
        if smaller
        else f"; not strictly at centre passages (+{up2(cd.excursion):.1e} rad)"
    )
    entry = {
        "rpm": p.rpm,
        "force_N": p.force,
        "lam_orbit": p.lam,
        "bounded": True,
        "max_r": float(np.max(np.hypot(cr.orbit.x, cr.orbit.y))),
        "max_theta_c_mrad": 1e3 * float(np.max(c.theta_c)),
        "diff_min_mrad": 1e3 * float(d.min()),
        "bound_rad": cd.bound,
        "excursion_rad": cd.excursion,
        "t_excursion_s": cd.t_excursion,
        "theta_c_at_excursion_rad": cd.theta_c_at_excursion,
        "n_positive_dense": cd.n_positive,
        "always_smaller": bool(smaller),
        "verdict": verdict,
        "mean_shift_relative": float(-d.mean() / u.theta[late].mean()),
    }
    coupling[number] = entry
    print(
        f"{number:>5s} {p.rpm:5.0f} {p.force:6.2f} {p.lam:4.1f} {entry['max_r']:6.3f} {entry['max_theta_c_mrad']:14.5f} "
        f"{entry['diff_min_mrad']:14.5f} {up2(cd.bound):16.1e} {cd.excursion:+13.1e} {1e3 * cd.t_excursion:10.2f} "
        f"{cd.theta_c_at_excursion:15.1e} {100 * entry['mean_shift_relative']:10.2f}%"
    )
rec.set("coupling", coupling)
for number, e in coupling.items():
    if e["bounded"]:
        print(f"fig {number}: {e['verdict']}")

# %% [markdown]
# ## Figure 6.22 — Schematic of Bending-Torsion Coupling
# Redrawn from the model's geometry (the displacement exaggerated): the tip section of radius R displaced by S from
# the hole centre at the instant of the largest S in the 100 rpm case; the drill turns counter-clockwise (ω); the
# static twist under the mean torque lags the rotation; the induced twist θ_c = S/R points with ω and reduces it.

# %%
p, cr = coupled["6.14"]
k = int(np.argmax(np.hypot(cr.orbit.x, cr.orbit.y)))
S_dir = math.atan2(cr.orbit.y[k], cr.orbit.x[k])
S_true = p.delta * math.hypot(cr.orbit.x[k], cr.orbit.y[k])
mag = 0.25 * R / S_true
fig, ax = plotting.figure(
    "6.22",
    note=f"S = {S_true * 1e6:.2f} µm drawn x{mag:.0f}; θ_c = S/R = {1e3 * S_true / R:.3f} mrad",
    figsize=(6.4, 6.0),
)
cx, cy = mag * S_true * math.cos(S_dir) / MM, mag * S_true * math.sin(S_dir) / MM
Rm = R / MM
c = np.linspace(0, 2 * np.pi, 361)
ax.plot(Rm * np.cos(c), Rm * np.sin(c), color="0.6", ls="--", lw=0.8, label="nominal hole")
ax.plot(cx + Rm * np.cos(c), cy + Rm * np.sin(c), color="tab:blue", lw=1.2, label="drill tip section, displaced")
lip = S_dir + 0.5 * math.pi
ax.plot(
    [cx - Rm * math.cos(lip), cx + Rm * math.cos(lip)],
    [cy - Rm * math.sin(lip), cy + Rm * math.sin(lip)],
    color="tab:blue",
    lw=2.5,
    label="cutting lips",
)
ax.annotate("", xy=(cx, cy), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="k"))
ax.text(0.5 * cx, 0.5 * cy + 0.4, "S", fontsize=11)
for r_arc, a0, a1, col, lab in (
    (1.15 * Rm, 0.2, 1.0, "tab:green", "ω (rotation)"),
    (0.75 * Rm, 1.0, 0.5, "tab:purple", "static twist (mean torque)"),
    (0.55 * Rm, 0.4, 0.9, "tab:red", "θ_c = S/R (with ω)"),
):
    arc = np.linspace(a0, a1, 40) * math.pi
    ax.plot(cx + r_arc * np.cos(arc), cy + r_arc * np.sin(arc), color=col, lw=1.5, label=lab)
    ax.annotate(
        "",
        xy=(cx + r_arc * math.cos(arc[-1]), cy + r_arc * math.sin(arc[-1])),
        xytext=(cx + r_arc * math.cos(arc[-3]), cy + r_arc * math.sin(arc[-3])),
        arrowprops=dict(arrowstyle="-|>", color=col),
    )
ax.set_aspect("equal")
ax.set_xlim(-1.6 * Rm, 1.6 * Rm)
ax.set_ylim(-1.6 * Rm, 1.6 * Rm)
ax.set_xlabel("[mm]")
ax.set_ylabel("[mm]")
ax.legend(loc="lower left", fontsize=7)
plotting.save(fig)

# %% [markdown]
# ## Summary and results record

# %%
A = claims[f"A_{stiffness_model}"]
B = claims[f"B_{stiffness_model}"]
print(
    f"nonlinear stiffness lowers the peak twist by {100 * A['peak_suppression']:.2f} % (type A) and "
    f"{100 * B['peak_suppression']:.2f} % (type B); troughs unchanged"
)
print(
    "coupled twist after 20 ms: smaller than uncoupled by θ_c to within "
    f"{up2(max(v['bound_rad'] for v in coupling.values() if v['bounded'])):.1e} rad; strictly smaller at every "
    f"instant in {sum(v['always_smaller'] for v in coupling.values() if v['bounded'])} of "
    f"{sum(v['bounded'] for v in coupling.values())} cases; mean shift "
    + ", ".join(f"{100 * v['mean_shift_relative']:.2f} % (fig {k})" for k, v in coupling.items() if v["bounded"])
)
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
