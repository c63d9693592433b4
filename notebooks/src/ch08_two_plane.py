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
# `tests/test_twisted.py` checks every limit and route.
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
# The drill, in the thesis's units (section 2.3)
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
diameter_mm = 13.0  # drill diameter D (strip width; lip radius D/2 for K_w, eq 4.6)
web_mm = 2.0  # web thickness b (strip thickness)
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
density_kg_m3 = 7850.0  # strip density for the mass per length (the thesis does not state its mass)
kt_Nm_per_rad = None  # torsional stiffness K_t; None: measured (chapter 5) at a tested diameter, else the ch-5 fit
force_N = 1.0  # tip load for the stiffness (eq 4.43 uses 1 N)
phase_deg = 0.0  # root phase for K_d and the single-plane omega_n (eq 4.43 uses fig 2.6: Phi 0)
n_modes = 4  # two-plane modes shown
model = "two-plane"  # whose K_d, omega_n feed the chapter-4 rerun: "two-plane" or "single-plane"
# the chapter-4 orbit case (Table 4.1)
orbit_rpm = 100.0  # spindle speed N
orbit_force_N = 0.2  # imbalance force, F_imbx and F_imby (the case of fig 4.6)
orbit_lambda = 1.0  # amplitude modulation factor
orbit_revs = 6.0  # revolutions simulated

# %%
from drillcore import runs

run = runs.start("ch08_two_plane", globals())  # checks every parameter above; prints where this run writes

# %%
import math
import warnings

import numpy as np

from drillcore import Drill, modal, orbit, plotting, report, static, thesis, torsion
from drillcore import twisted as tw
from drillcore.params import MM, section_inertias, to_deg

plotting.use_style()
np.set_printoptions(precision=5)

drill = run.drill()
F = float(force_N)
phase = np.radians(phase_deg)
n_modes = run["n_modes"]  # as checked (an integer)
m_strip = drill.mass_per_length(density_kg_m3)
kt_drill = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)  # measured, the chapter-5 fit, or given
rec = report.Record(run.stem, run=run)
inertia_source = section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]
thesis_label = "thesis" if run.compare else "thesis drill"  # thesis numbers beside another drill are the thesis drill's


def pct(x):
    return f"{100 * x:+.2f} %"


def agreement(rel):
    """Where the single-plane model stands: within 1 %, within 10 %, or worse."""
    a = abs(rel)
    return "within 1 %" if a <= 0.01 else ("within 10 %" if a <= 0.10 else "worse than 10 %")


print(drill.describe())
print(
    f"beta = {drill.beta:.4f} rad/m, beta L = {drill.beta * drill.length:.4f} rad "
    f"({drill.beta * drill.length / math.pi:.3f} half turns); Iyy/Izz = {drill.Iyy / drill.Izz:.3f}"
)
print(f"mass per length m = {m_strip:.5f} kg/m;  model carried into chapter 4: {model}")
print(f"Izz, Iyy: {inertia_source};  {kt_drill.note}")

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
u_q = tw.tip_displacement(drill, phase, F)
u_b = tw.tip_displacement(drill, phase, F, method="bvp")
u_c = tw.tip_displacement(drill, phase, F, method="closed")
u_1 = tw.tip_displacement(drill, phase, F, coupling=False)
ch2 = static.tip_deflection(drill, phase, F)
print(f"two-plane tip displacement (along, across) [m]: quadrature {report.fmt(u_q[0], 8)}, {report.fmt(u_q[1], 8)}")
print(
    f"  solve_bvp differs by {np.abs(u_b - u_q).max() / abs(u_q[0]):.1e}, closed form by "
    f"{np.abs(u_c - u_q).max() / abs(u_q[0]):.1e} (relative)"
)
print(
    f"single-plane switch {report.fmt(u_1[0], 8)} m, chapter 2 {report.fmt(ch2, 8)} m: "
    f"difference {abs(u_1[0] + ch2) / abs(ch2):.1e}, across {u_1[1]:.1e}"
)
assert np.abs(u_b - u_q).max() <= 1e-8 * abs(u_q[0]) and np.abs(u_c - u_q).max() <= 1e-10 * abs(u_q[0])
assert abs(u_1[0] + ch2) <= 1e-12 * abs(ch2) and u_1[1] == 0.0
rec.set("tip_two_plane_m", u_q)
rec.set("tip_single_plane_m", u_1)

f_fe = tw.natural_frequencies(drill, m_strip, n_modes)
f_rz = tw.natural_frequencies(drill, m_strip, n_modes, method="ritz")
f_sh = tw.natural_frequencies(drill, m_strip, 2, method="shooting")
f1_fe = tw.natural_frequencies(drill, m_strip, 2, phase, coupling=False)
f1_ch3 = modal.natural_frequencies(drill, m_strip, 2, phase)
print(f"two-plane frequencies [Hz]  FE:    {'  '.join(f'{f:10.4f}' for f in f_fe)}")
print(f"                            Ritz:  {'  '.join(f'{f:10.4f}' for f in f_rz)}")
print(f"                            shoot: {'  '.join(f'{f:10.4f}' for f in f_sh)}")
print(
    f"single-plane switch [Hz]: {f1_fe[0]:.4f}, {f1_fe[1]:.4f};  chapter 3 (drillcore.modal): "
    f"{f1_ch3[0]:.4f}, {f1_ch3[1]:.4f}"
)
print(
    f"FE vs Ritz {np.abs(f_fe / f_rz - 1).max():.1e}, shooting vs Ritz {np.abs(f_sh / f_rz[:2] - 1).max():.1e}, "
    f"switch vs chapter 3 {np.abs(f1_fe / f1_ch3 - 1).max():.1e}"
)
assert np.abs(f_fe / f_rz - 1).max() < 2e-5 and np.abs(f_sh / f_rz[:2] - 1).max() < 1e-8
assert np.abs(f1_fe / f1_ch3 - 1).max() < 1e-5
rec.set("frequencies_two_plane_Hz", f_rz)
rec.set("frequencies_two_plane_fe_Hz", f_fe)
rec.set("frequencies_single_plane_Hz", f1_ch3)

# chapter 4's parameters of both models (section 4.5), printed below; here so that a drill whose K_w = K_t/r^2 - K_d
# is not positive (no lumped model) stops before the figures, with the inputs to change
Kt = kt_drill.kt
r_lip = drill.diameter / 2.0  # the lips reach the drill's radius D/2
derived = {}
for name, coupling in (("single-plane", False), ("two-plane", True)):
    derived[name] = tw.lumped_parameters(
        Kt, tw.lateral_stiffness(drill, phase, coupling), f_rz[0] if coupling else f1_ch3[0], r_lip, name
    )

# %% [markdown]
# The thesis's own numbers come out of the single-plane switch (the thesis drill at Φ = 0…135°, figs 2.6–2.9);
# the two-plane values at the same phases are recorded beside them.

# %%
tip_cases = {}
for fid, ph_deg in (("fig2.6", 0), ("fig2.7", 45), ("fig2.8", 90), ("fig2.9", 135)):
    one = tw.tip_displacement(drill, np.radians(ph_deg), F, coupling=False)
    two = tw.tip_displacement(drill, np.radians(ph_deg), F)
    tip_cases[ph_deg] = (one, two)
    rec.check(
        f"{fid}-single-plane",
        -one[0],
        1e-4,
        number_id=fid,
        label=f"{fid} single-plane switch, Phi = {ph_deg:3d} deg",
        unit="m",
    )  # skipped at other parameters
    print(
        f"      two-plane: along {report.fmt(two[0])} m, across {report.fmt(two[1])} m "
        f"(single-plane / two-plane = {one[0] / two[0]:.4f})"
    )
rec.set("tip_cases_deg_single_two_m", {str(k): {"single": v[0], "two": v[1]} for k, v in tip_cases.items()})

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
phase_grid = np.linspace(0.0, np.pi, 181)
fig, axes = plotting.figure(
    "B8.1",
    note=f"L = {drill.length / MM:.0f} mm, F = {F:g} N; "
    "dashed: single-plane (ch. 2), solid: two-plane along, dotted: two-plane across",
    nrows=4,
    ncols=2,
    figsize=(8.6, 10.4),
    sharex=True,
)
axes = axes.ravel()
per_pitch = {}
r_aniso = drill.Iyy / drill.Izz
limit_ratio = 0.5 * (math.sqrt(r_aniso) + 1 / math.sqrt(r_aniso))
for ax, (number, p_mm) in zip(axes, pitches_fig.items()):
    d = drill.replace(pitch=p_mm * MM)
    one = tw.tip_displacement_vs_phase(d, phase_grid, F, coupling=False)
    two = tw.tip_displacement_vs_phase(d, phase_grid, F)
    assert np.allclose(one[:, 0], -static.tip_deflection_vs_phase(d, phase_grid, F), rtol=1e-12)
    # drawn in chapter 2's convention: a downward load gives a negative deflection (README, "Conventions")
    ax.plot(to_deg(phase_grid), -one[:, 0] / MM, "--", color="tab:blue", label="single-plane (thesis)")
    ax.plot(to_deg(phase_grid), -two[:, 0] / MM, "-", color="tab:red", label="two-plane, along the load")
    ax.plot(to_deg(phase_grid), -two[:, 1] / MM, ":", color="tab:red", label="two-plane, across the load")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_title(f"P = {p_mm} mm (as fig {number})", fontsize=8.5)
    ax.set_ylabel("tip deflection y [mm]")
    ratio = two[:, 0] / one[:, 0]
    per_pitch[p_mm] = {
        "single_min_m": one[:, 0].min(),
        "single_max_m": one[:, 0].max(),
        "two_min_m": two[:, 0].min(),
        "two_max_m": two[:, 0].max(),
        "two_across_maxabs_m": np.abs(two[:, 1]).max(),
        "ratio_min": ratio.min(),
        "ratio_max": ratio.max(),
    }
ax = axes[-1]
for p_mm in pitches_fig.values():
    d = drill.replace(pitch=p_mm * MM)
    ratio = (
        tw.tip_displacement_vs_phase(d, phase_grid, F)[:, 0]
        / tw.tip_displacement_vs_phase(d, phase_grid, F, coupling=False)[:, 0]
    )
    ax.plot(to_deg(phase_grid), ratio, lw=1, label=f"P = {p_mm} mm")
ax.axhline(limit_ratio, color="k", ls="--", lw=0.8, label="many-turn limit (√r + 1/√r)/2")
ax.set_title("two-plane / single-plane, along the load", fontsize=8.5)
ax.set_ylabel("ratio [-]")
ax.legend(fontsize=6.5, ncol=2, loc="upper right")
axes[0].legend(fontsize=7, loc="best")
for a in axes[-2:]:
    a.set_xlabel("phase angle Φ [deg]")
    a.set_xticks(range(0, 181, 30))
plotting.save(fig)

print(
    f"{'P [mm]':>6s} {'single min..max [mm]':>22s} {'two-plane min..max [mm]':>25s} {'max|across| [mm]':>17s} {'ratio two/single':>17s}"
)
for p_mm, v in per_pitch.items():
    print(
        f"{p_mm:6d} {v['single_min_m'] / MM:10.6f}..{v['single_max_m'] / MM:9.6f} {v['two_min_m'] / MM:12.6f}..{v['two_max_m'] / MM:10.6f}"
        f" {v['two_across_maxabs_m'] / MM:17.6f} {v['ratio_min']:8.3f}..{v['ratio_max']:6.3f}"
    )
print(f"many-turn limit of the ratio, (sqrt(r) + 1/sqrt(r))/2 with r = Iyy/Izz: {limit_ratio:.4f}")
rec.set("phase_sweep_by_pitch_mm", {str(p): v for p, v in per_pitch.items()})
rec.set("many_turn_ratio_limit", limit_ratio)

# %% [markdown]
# ## Figure B8.2 — the drill bends out of the load plane
# Deflection along the drill at Φ = `phase_deg` in both models: the single-plane drill stays in the load plane;
# the two-plane drill follows its turning weak axis, so its deflection winds out of the plane (right: the
# drill's centre line seen from the tip, the load pointing up).

# %%
c2 = tw.deflection_curve(drill, phase, F, n=241)
c1 = tw.deflection_curve(drill, phase, F, n=241, coupling=False)
cb = tw.deflection_curve(drill, phase, F, n=25, method="bvp")
fig, (ax, ax2) = plotting.figure(
    "B8.2",
    note=f"L = {drill.length / MM:g} mm, P = {drill.pitch / MM:g} mm, F = {F:g} N, Φ = {phase_deg:g}°",
    ncols=2,
    figsize=(8.6, 4.2),
    gridspec_kw={"width_ratios": [1.6, 1]},
)
ax.plot(c1.x / MM, c1.v / MM, "--", color="tab:blue", label="single-plane v (ch. 2)")
ax.plot(c2.x / MM, c2.v / MM, color="tab:red", label="two-plane v (along the load)")
ax.plot(c2.x / MM, c2.w / MM, ":", color="tab:red", label="two-plane w (across)")
ax.plot(cb.x / MM, cb.v / MM, "o", mfc="none", ms=4, color="k", label="two-plane, solve_bvp")
ax.plot(cb.x / MM, cb.w / MM, "o", mfc="none", ms=4, color="k")
ax.set_xlabel("distance from the fixed end x [mm]")
ax.set_ylabel("deflection [mm]")
ax.legend(fontsize=7.5, loc="upper left")
ax2.plot(c2.w / MM, c2.v / MM, color="tab:red", label="two-plane")
ax2.plot(np.zeros_like(c1.v), c1.v / MM, "--", color="tab:blue", label="single-plane")
ax2.plot(c2.w[-1] / MM, c2.v[-1] / MM, "o", color="tab:red")
vmax = c2.v.max() / MM
ax2.annotate(
    "F",
    xy=(-0.3 * vmax, 0.45 * vmax),
    xytext=(-0.3 * vmax, 0.1 * vmax),
    color="tab:green",
    ha="center",
    arrowprops=dict(arrowstyle="-|>", color="tab:green"),
)
ax2.set_aspect("equal", adjustable="datalim")
ax2.set_xlabel("w, across the load [mm]")
ax2.set_ylabel("v, along the load [mm]")
ax2.legend(fontsize=7.5, loc="lower right")
plotting.save(fig)
print(
    f"tip: two-plane v = {report.fmt(c2.tip[0])} m, w = {report.fmt(c2.tip[1])} m "
    f"(tip moves {to_deg(math.atan2(c2.tip[1], c2.tip[0])):.2f} deg off the load line); single-plane v = {report.fmt(c1.tip[0])} m"
)
rec.set("tip_direction_off_load_deg", to_deg(math.atan2(c2.tip[1], c2.tip[0])))

# %% [markdown]
# ## Figure B8.3 — the characteristic end-deflection curve (figure 2.27) in both models
#
# Tip deflection at the characteristic phase of each length (chapter 2's `characteristic_phase`): the thesis
# reading (Φ_c = βL mod 180°, which reproduces the transition zones the thesis describes) and the physical one
# (the load fixed to the tip section, Φ_c = −βL mod 180°; see discrepancy 2.5). In the two-plane model the
# transition zones of the thesis reading remain but shrink relative to the deflection, and under the physical
# reading a shorter drill is again always stiffer.

# %%
if drill.twisted:
    Ls = np.linspace(0.2 * MM, 1.15 * abs(drill.pitch), 500)
else:
    Ls = np.linspace(1 * MM, drill.length, 200)
char = {}
for dfn in ("thesis", "physical"):
    for coupling, name in ((False, "single"), (True, "two")):
        char[(dfn, name)] = tw.characteristic_tip_displacement(drill, Ls, dfn, F, coupling)
assert np.allclose(
    char[("thesis", "single")][:, 0], -static.characteristic_tip_deflection(drill, Ls, "thesis", F), rtol=1e-12
)
shade_note = (
    "thesis range 0–56 mm shaded"
    if run.compare  # fig 2.27's range: one pitch of the thesis drill
    else f"one pitch (0–{abs(drill.pitch) / MM:g} mm) shaded"
    if drill.twisted
    else "untwisted"
)
fig, ax = plotting.figure("B8.3", note=f"P = {drill.pitch / MM:.0f} mm; {shade_note}")
style = {
    ("thesis", "single"): ("--", "tab:blue"),
    ("thesis", "two"): ("-", "tab:red"),
    ("physical", "single"): ("--", "tab:cyan"),
    ("physical", "two"): ("-", "tab:orange"),
}
for key, u in char.items():
    ls, col = style[key]
    ax.semilogy(Ls / MM, np.abs(u[:, 0]) / MM, ls, color=col, label=f"{key[1]}-plane, {key[0]} reading")
ax.axvspan(0, abs(drill.pitch) / MM if drill.twisted else 0, color="0.9", zorder=0)
ax.set_xlabel("drill length L [mm]")
ax.set_ylabel("|end deflection| at Φ_c [mm]")
ax.legend(fontsize=7, loc="lower right")
plotting.save(fig)

zones = {}
for key, u in char.items():
    xmx, ymx, xmn, ymn = static.local_extrema(Ls, np.abs(u[:, 0]))
    zones[f"{key[1]}_{key[0]}"] = {
        "unfavourable_mm": (xmx / MM).tolist(),
        "favourable_mm": (xmn / MM).tolist(),
        "depth": [(ya - yb) / ya for ya, yb in zip(ymx, ymn)],
        "monotonic": bool(np.all(np.diff(np.abs(u[:, 0])) > 0)),
    }
    print(
        f"{key[1]:>6s}-plane, {key[0]:<8s}: local max at L = {', '.join(f'{v:6.2f}' for v in xmx / MM) or '-':<16s} mm, "
        f"local min at {', '.join(f'{v:6.2f}' for v in xmn / MM) or '-':<16s} mm, "
        f"dip {', '.join(f'{100 * z:5.1f} %' for z in zones[f'{key[1]}_{key[0]}']['depth']) or '-':<16s}"
        f" monotonic: {zones[f'{key[1]}_{key[0]}']['monotonic']}"
    )
rec.set("characteristic_zones", zones)

# %% [markdown]
# ## Figure B8.4 — natural frequencies against pitch, both models
#
# The first four two-plane frequencies (independent of the root phase: turning the whole drill about its axis
# changes nothing) against the first two of the single-plane model of chapter 3, which *do* depend on Φ — the band
# shows the range of f1 over Φ = 0, 30, …, 150°, the lines Φ = `phase_deg`. Untwisted limits at the right; the many-turn limits
# are uniform beams with $I = \sqrt{I_{zz}I_{yy}}$ (single-plane) and $I = 2/(1/I_{zz}+1/I_{yy})$ (two-plane,
# each value a pair). The two-plane frequencies come in pairs split by the twist; each mode moves in both planes.

# %%
pitch_sweep_mm = np.geomspace(20.0, 2000.0, 25)
phase_band = np.radians(np.arange(0, 180, 30))
f_two = np.array([tw.natural_frequencies(drill.replace(pitch=p * MM), m_strip, n_modes) for p in pitch_sweep_mm])
f_one = np.array(
    [tw.natural_frequencies(drill.replace(pitch=p * MM), m_strip, 2, phase, coupling=False) for p in pitch_sweep_mm]
)
band_mm = pitch_sweep_mm[::2]
f_one_band = np.array(
    [
        [tw.natural_frequencies(drill.replace(pitch=p * MM), m_strip, 1, ph, coupling=False)[0] for ph in phase_band]
        for p in band_mm
    ]
)
bl = tw.uniform_cantilever_roots(3)


def uniform_f(I, n):
    return bl[:n] ** 2 * np.sqrt(drill.E * I / (m_strip * drill.length**4)) / (2 * np.pi)


f_geo = uniform_f(math.sqrt(drill.Izz * drill.Iyy), 2)
f_harm = uniform_f(2.0 / (1 / drill.Izz + 1 / drill.Iyy), 2)
fig, ax = plotting.figure("B8.4", note=f"L = {drill.length / MM:.0f} mm, m = {m_strip:.4f} kg/m")
for i in range(n_modes):
    ax.loglog(pitch_sweep_mm, f_two[:, i], "-", color="tab:red", lw=1.3, label="two-plane" if i == 0 else None)
ax.fill_between(
    band_mm,
    f_one_band.min(axis=1),
    f_one_band.max(axis=1),
    color="tab:blue",
    alpha=0.2,
    label="single-plane f1, range over Φ",
)
for i in range(2):
    ax.loglog(
        pitch_sweep_mm,
        f_one[:, i],
        "--",
        color="tab:blue",
        label=f"single-plane, Φ = {phase_deg:g}°" if i == 0 else None,
    )
for f in f_geo:
    ax.axhline(f, color="tab:blue", lw=0.6, ls=":")
for f in f_harm:
    ax.axhline(f, color="tab:red", lw=0.6, ls=":")
for f in np.sort(np.r_[uniform_f(drill.Izz, 3), uniform_f(drill.Iyy, 2)]):
    ax.plot(pitch_sweep_mm[-1] * 1.12, f, "<", color="0.3", ms=5)
ax.axvline(drill.pitch / MM if drill.twisted else pitch_sweep_mm[-1], color="0.7", lw=0.8)
ax.set_xlabel("pitch P [mm]")
ax.set_ylabel("natural frequency [Hz]")
ax.set_xlim(pitch_sweep_mm[0], pitch_sweep_mm[-1] * 1.25)
ax.legend(fontsize=7.5, loc="upper left")
plotting.save(fig)
print(
    f"many-turn limits: single-plane {f_geo[0]:.2f}, {f_geo[1]:.2f} Hz; two-plane {f_harm[0]:.2f}, {f_harm[1]:.2f} Hz (pairs)"
)
print(f"untwisted strip: weak {uniform_f(drill.Izz, 1)[0]:.2f} Hz, strong {uniform_f(drill.Iyy, 1)[0]:.2f} Hz")
rec.set(
    "frequency_sweep",
    {
        "pitch_mm": pitch_sweep_mm,
        "two_plane_Hz": f_two,
        "single_plane_Hz": f_one,
        "band_pitch_mm": band_mm,
        "single_plane_f1_band_Hz": [f_one_band.min(axis=1), f_one_band.max(axis=1)],
    },
)
rec.set("many_turn_limits_Hz", {"single_plane": f_geo, "two_plane": f_harm})
f_by_pitch = {}
for p_mm in pitches_fig.values():
    d = drill.replace(pitch=p_mm * MM)
    f_by_pitch[p_mm] = {
        "two": tw.natural_frequencies(d, m_strip, 2),
        "single": tw.natural_frequencies(d, m_strip, 2, phase, coupling=False),
    }
print(f"{'P [mm]':>6s} {'two-plane f1, f2 [Hz]':>24s} {'single-plane f1, f2 [Hz]':>26s} {'f1 single/two':>14s}")
for p_mm, v in f_by_pitch.items():
    print(
        f"{p_mm:6d} {v['two'][0]:11.3f} {v['two'][1]:11.3f} {v['single'][0]:12.3f} {v['single'][1]:12.3f}"
        f" {v['single'][0] / v['two'][0]:14.4f}"
    )
rec.set("frequencies_by_pitch_Hz", {str(p): v for p, v in f_by_pitch.items()})

# %% [markdown]
# ## Figure B8.5 — mode shapes in both planes
# The first two-plane modes (v along the reference direction, w across it, Φ = `phase_deg`) and the first two
# single-plane modes of chapter 3 (in the reference plane only). In the two-plane model every mode moves in both
# planes: the drill vibrates along its turning weak axis.

# %%
ms2 = tw.mode_shapes(drill, m_strip, n_modes, phase)
ms1 = tw.mode_shapes(drill, m_strip, 2, phase, coupling=False)
fig, axes = plotting.figure(
    "B8.5",
    note=f"P = {drill.pitch / MM:.0f} mm, Φ = {phase_deg:g}°",
    nrows=2,
    ncols=(n_modes + 1) // 2,
    figsize=(8.6, 6.0),
    sharex=True,
    squeeze=False,
)
for i, ax in enumerate(axes.ravel()[:n_modes]):
    ax.plot(ms2.x / MM, ms2.v[i], color="tab:red", label="two-plane v")
    ax.plot(ms2.x / MM, ms2.w[i], ":", color="tab:red", label="two-plane w")
    if i < 2:
        ax.plot(
            ms1.x / MM,
            ms1.v[i],
            "--",
            color="tab:blue",
            label=f"single-plane mode {i + 1} ({ms1.frequencies[i]:.1f} Hz)",
        )
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_title(
        f"two-plane mode {i + 1}: {ms2.frequencies[i]:.2f} Hz, tip across share {ms2.cross_fraction[i]:.2f}", fontsize=8
    )
    ax.legend(fontsize=6.5, loc="best")  # placed where it hides the least of the curves
for ax in axes[:, 0]:
    ax.set_ylabel("displacement / |tip| [-]")
for ax in axes[-1]:
    ax.set_xlabel("x [mm]")
plotting.save(fig)
for i in range(n_modes):
    print(
        f"mode {i + 1}: {ms2.frequencies[i]:10.4f} Hz, tip (v, w) = ({ms2.v[i, -1]:+.4f}, {ms2.w[i, -1]:+.4f}), "
        f"tip direction {to_deg(math.atan2(ms2.w[i, -1], ms2.v[i, -1])):+8.2f} deg"
    )
rec.set("mode_tip_cross_fraction", ms2.cross_fraction)

# %% [markdown]
# ## Figure B8.6 — tip receptance against forcing frequency (the sweep of figure 3.1), both models
# Tip displacement per unit harmonic tip force along the load (Φ = `phase_deg`), undamped, from the FE models;
# the two-plane response also has a cross-plane component. The single-plane peaks are chapter 3's frequencies;
# the two-plane ones are about half of them, and the load along e₁ excites all four two-plane modes, each of which
# moves at the tip along its own direction (printed above), none confined to the load plane.

# %%
f_top = 3000.0 if f1_ch3[1] < 0.9 * 3000.0 else 1.25 * f1_ch3[1]  # fig 3.1's 3 kHz, or well past this drill's f2
f_grid = np.linspace(5.0, f_top, 600)
H2 = tw.tip_receptance(drill, m_strip, f_grid, phase)
H1 = tw.tip_receptance(drill, m_strip, f_grid, phase, coupling=False)
fig, ax = plotting.figure("B8.6", note=f"P = {drill.pitch / MM:.0f} mm, Φ = {phase_deg:g}°, m = {m_strip:.4f} kg/m")
ax.semilogy(f_grid, np.abs(H1[:, 0]) / MM, "--", color="tab:blue", label="single-plane, along")
ax.semilogy(f_grid, np.abs(H2[:, 0]) / MM, color="tab:red", label="two-plane, along")
ax.semilogy(f_grid, np.abs(H2[:, 1]) / MM, ":", color="tab:red", label="two-plane, across")
for f in f_rz[f_rz < f_grid[-1]]:
    ax.axvline(f, color="tab:red", lw=0.5, alpha=0.5)
for f in f1_ch3[f1_ch3 < f_grid[-1]]:
    ax.axvline(f, color="tab:blue", lw=0.5, alpha=0.5)
ax.set_xlabel("forcing frequency [Hz]")
ax.set_ylabel("|tip displacement| per N [mm/N]")
ax.legend(fontsize=7.5)
plotting.save(fig)
print(
    f"static limits [m/N]: two-plane {report.fmt(H2[0, 0])}, single-plane {report.fmt(H1[0, 0])} (at {f_grid[0]:.0f} Hz)"
)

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
pitch_map_mm = np.geomspace(20.0, 1e5, 60)
phase_map = np.linspace(0.0, np.pi, 181)
err_map = np.empty((pitch_map_mm.size, phase_map.size))
for i, p in enumerate(pitch_map_mm):
    d = drill.replace(pitch=p * MM)
    err_map[i] = (
        tw.tip_displacement_vs_phase(d, phase_map, F, coupling=False)[:, 0]
        / tw.tip_displacement_vs_phase(d, phase_map, F)[:, 0]
        - 1.0
    )
ratios = np.geomspace(1.0 + 1e-4, 200.0, 30)
Iref = math.sqrt(drill.Izz * drill.Iyy)
err_static_r, err_f1_r = [], []
for r in ratios:
    d = drill.replace(Izz=Iref / math.sqrt(r), Iyy=Iref * math.sqrt(r))
    err_static_r.append(tw.tip_displacement(d, phase, F, coupling=False)[0] / tw.tip_displacement(d, phase, F)[0] - 1)
    err_f1_r.append(
        tw.natural_frequencies(d, m_strip, 1, phase, coupling=False)[0]
        / tw.natural_frequencies(d, m_strip, 1, phase)[0]
        - 1
    )
err_static_r, err_f1_r = np.array(err_static_r), np.array(err_f1_r)
fig, (ax, ax2) = plotting.figure(
    "B8.7", note=f"L = {drill.length / MM:.0f} mm; contours at 1 % and 10 %", ncols=2, figsize=(9.0, 4.4)
)
cs = ax.contourf(
    to_deg(phase_map),
    pitch_map_mm,
    np.log10(np.abs(err_map) + 1e-16),
    levels=np.linspace(-3, 0, 13),
    cmap="viridis",
    extend="both",
)
ax.contour(to_deg(phase_map), pitch_map_mm, np.abs(err_map), levels=[0.01, 0.1], colors=["w", "k"], linewidths=1.0)
ax.set_yscale("log")
ax.axhline(drill.length / MM, color="tab:orange", lw=0.8, ls="--")
ax.text(3, drill.length / MM * 1.15, "P = L", color="tab:orange", fontsize=7.5)
ax.set_xlabel("root phase Φ [deg]")
ax.set_ylabel("pitch P [mm]")
ax.set_xticks(range(0, 181, 30))
fig.colorbar(cs, ax=ax, label="log10 |δ_single / δ_two − 1|")
ax2.loglog(ratios - 1, np.abs(err_static_r), color="tab:red", label="tip deflection δ₁/δ₂ − 1")
ax2.loglog(ratios - 1, np.abs(err_f1_r), "--", color="tab:blue", label="first frequency f₁/f₂ − 1")
for lev in (0.01, 0.1):
    ax2.axhline(lev, color="0.5", lw=0.7, ls=":")
ax2.axvline(drill.Iyy / drill.Izz - 1, color="0.7", lw=0.8)
ax2.set_xlabel("anisotropy Iyy/Izz − 1 (√(Izz Iyy) fixed)")
ax2.set_ylabel("|relative error of the single-plane model|")
ax2.legend(fontsize=7.5)
plotting.save(fig)


def first_crossing(x, y, level):
    """First x where |y| reaches level (linear interpolation in log-log), else nan."""
    a = np.abs(y)
    i = np.nonzero(a >= level)[0]
    if i.size == 0 or i[0] == 0:
        return float("nan")
    j = i[0]
    t = (math.log(level) - math.log(a[j - 1])) / (math.log(a[j]) - math.log(a[j - 1]))
    return float(math.exp(math.log(x[j - 1]) + t * (math.log(x[j]) - math.log(x[j - 1]))))


holds = {
    f"{q}_{int(lev * 100)}pct": first_crossing(ratios - 1, e, lev) + 1
    for q, e in (("static", err_static_r), ("f1", err_f1_r))
    for lev in (0.01, 0.1)
}
frac = {f"{int(lev * 100)}pct": float(np.mean(np.abs(err_map[pitch_map_mm >= 1000.0]) <= lev)) for lev in (0.01, 0.1)}
print("single-plane model within tolerance up to an anisotropy Iyy/Izz of (at this pitch and phase):")
for k, v in holds.items():
    print(f"  {k:<14s} {v:9.4f}")
print(
    f"error at this drill (Iyy/Izz = {r_aniso:.3f}): tip deflection {pct(u_1[0] / u_q[0] - 1)}, "
    f"f1 {pct(f1_ch3[0] / f_rz[0] - 1)}"
)
print(
    f"share of root phases within 1 % / 10 % for P >= 1 m (nearly untwisted): {frac['1pct']:.3f} / {frac['10pct']:.3f}"
)
print(
    f"over the map's twisted part (P <= 2 L) the single-plane error lies in "
    f"{pct(err_map[pitch_map_mm <= 2 * drill.length / MM].min())} .. {pct(err_map[pitch_map_mm <= 2 * drill.length / MM].max())}"
)
rec.set("single_plane_holds_to_anisotropy", holds)
rec.set("untwisted_phase_share_within", frac)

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
Kp = np.linalg.eigvalsh(np.linalg.inv(tw.compliance_matrix(drill, phase)))
derived["two-plane"]["Kd_magnitude_N_per_m"] = tw.lateral_stiffness(drill, phase, True, "magnitude")
derived["two-plane"]["tip_principal_stiffness_N_per_m"] = Kp
rec.set("chapter4_parameters", derived)
rec.set("Kt_Nm_per_rad", Kt)
adopted = derived[model]
rec.set("adopted_model", model)
rec.set("adopted_Kd_N_per_m", adopted["Kd_N_per_m"])
rec.set("adopted_omega_n_rad_s", adopted["omega_n_rad_s"])

rec.check(
    "4.43-single-plane",
    derived["single-plane"]["Kd_N_per_m"] * MM,
    1e-4,
    number_id="4.43",
    label="4.43 K_d, single-plane switch",
    unit="N/mm",
)
rows = [
    ("K_d [N/mm]", "Kd_N_per_m", 1 / (1 / MM), thesis.value("4.43")),
    ("omega_n [rad/s]", "omega_n_rad_s", 1.0, thesis.value("4.45")),
    ("K_w [N/mm]", "Kw_N_per_m", MM, thesis.value("4.44") * MM),
    ("alpha = K_w/K_d", "alpha", 1.0, thesis.value("4.46")),
    ("k [N/mm]", "k_N_per_m", MM, thesis.value("4.47")),
    ("lumped mass K_d/omega_n^2 [g]", "lumped_mass_kg", 1e3, float("nan")),
]
print(
    f"K_t = {Kt:.3f} N m/rad, lip radius r = {r_lip / MM:.2f} mm, m = {m_strip:.4f} kg/m (m L = {1e3 * m_strip * drill.length:.3f} g)"
)
print(
    f"{'quantity':<30s} {thesis_label + ' (sec. 4.5)':>18s} {'single-plane':>14s} {'two-plane':>12s} {'two/single':>11s}"
)
for label, key, scale, ref in rows:
    a, b = derived["single-plane"][key] * scale, derived["two-plane"][key] * scale
    print(f"{label:<30s} {ref:18.4f} {a:14.4f} {b:12.4f} {b / a:11.4f}")
print(
    f"two-plane tip stiffness: along-load {derived['two-plane']['Kd_N_per_m'] * MM:.4f}, |F|/|u| "
    f"{derived['two-plane']['Kd_magnitude_N_per_m'] * MM:.4f}, principal {Kp[0] * MM:.4f} / {Kp[1] * MM:.4f} N/mm"
)
ph_fine = np.linspace(0.0, np.pi, 72, endpoint=False)
Kd_one_range = 1.0 / tw.tip_displacement_vs_phase(drill, ph_fine, 1.0, coupling=False)[:, 0]
Kd_two_range = 1.0 / tw.tip_displacement_vs_phase(drill, ph_fine, 1.0)[:, 0]
f1_one_range = np.array([tw.natural_frequencies(drill, m_strip, 1, p, coupling=False)[0] for p in ph_fine[::2]])
print(
    f"over the root phase (2.5 deg steps): single-plane K_d {Kd_one_range.min() * MM:.4f}..{Kd_one_range.max() * MM:.4f} N/mm, "
    f"two-plane {Kd_two_range.min() * MM:.4f}..{Kd_two_range.max() * MM:.4f} N/mm; single-plane f1 "
    f"{f1_one_range.min():.2f}..{f1_one_range.max():.2f} Hz (5 deg steps), two-plane f1 {f_rz[0]:.2f} Hz at every phase"
)
rec.set(
    "Kd_range_over_phase_N_per_m",
    {"single-plane": [Kd_one_range.min(), Kd_one_range.max()], "two-plane": [Kd_two_range.min(), Kd_two_range.max()]},
)
rec.set("single_plane_f1_range_over_phase_Hz", [f1_one_range.min(), f1_one_range.max()])
print(
    "the thesis's omega_n = 333 Hz (eq 4.45) used a mass it does not state (chapter 3); Table 4.1 rounds it to 2000 rad/s"
)

# %% [markdown]
# ### The orbit case rerun
#
# One chapter-4 case (`orbit_rpm`, `orbit_force_N`, `orbit_lambda`; the rest from Table 4.1) with the thesis's
# Table 4.1 parameters (α = 200, k = 129.9 N/mm, ω_n = 2000 rad/s) and with α, k, ω_n from the `model` chosen in the
# parameters cell (the other model's rerun is recorded too). `drillcore.orbit.simulate` integrates eqs 4.40/4.41;
# the hole metrics are chapter 4's.

# %%
orbit_sets = {"thesis Table 4.1": dict(alpha=200.0, k=129.9e3, omega_n=2000.0)}
for name in ("single-plane", "two-plane"):
    orbit_sets[name] = dict(
        alpha=derived[name]["alpha"], k=derived[name]["k_N_per_m"], omega_n=derived[name]["omega_n_rad_s"]
    )
# the Table 4.1 set is the thesis drill's: beside another drill it is labelled so, and its hole is cut by the
# thesis drill's lips (r = 6.5 mm); the two models' sets are this drill's (r = D/2)
shown = (
    {n: n for n in orbit_sets}
    if run.compare
    else {**{n: n for n in orbit_sets}, "thesis Table 4.1": "thesis drill, Table 4.1"}
)
lip_radius = {n: r_lip for n in orbit_sets}
lip_radius["thesis Table 4.1"] = Drill.from_thesis_units().diameter / 2.0  # the thesis drill, as its parameters give it
orbits = {}
for name, s in orbit_sets.items():
    p = orbit.OrbitParams(rpm=orbit_rpm, force=orbit_force_N, lam=orbit_lambda, **s)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)  # reported below, not hidden
        res = orbit.simulate(p, orbit_revs * p.tau_per_rev)
    orbits[name] = (p, res)
fig, ax = plotting.figure(
    "B8.8",
    note=f"N = {orbit_rpm:g} rpm, F = {orbit_force_N:g} N, λ = {orbit_lambda:g}, "
    f"{orbit_revs:g} revolutions; carried model: {model}",
    figsize=(6.4, 6.6),
)
styles = {"thesis Table 4.1": ("0.35", "-"), "single-plane": ("tab:blue", "--"), "two-plane": ("tab:red", "-")}
for name, (p, res) in orbits.items():
    col, ls = styles[name]
    lw = 1.6 if name == model else 0.9
    ax.plot(
        res.x * p.delta / MM * 1e3,
        res.y * p.delta / MM * 1e3,
        ls,
        color=col,
        lw=lw,
        label=f"{shown[name]}: α = {p.alpha:.1f}, k = {p.k * MM:.2f} N/mm, ω_n = {p.omega_n:.0f} rad/s",
    )
th = np.linspace(0, 2 * np.pi, 361)
delta_um = orbit_sets and orbits["thesis Table 4.1"][0].delta / MM * 1e3
ax.plot(delta_um * np.cos(th), delta_um * np.sin(th), color="k", lw=0.8, ls=":", label="clearance δ")
ax.set_aspect("equal")
ax.set_xlabel("X [µm]")
ax.set_ylabel("Y [µm]")
ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1)
plotting.save(fig)

orbit_record = {}
print(
    f"{'parameters':<18s} {'F/(k delta)':>11s} {'max r/delta':>12s} {'contact':>8s} {'bounded':>8s} "
    f"{'oversize [um]':>13s} {'RON mz [um]':>12s} {'lobes':>6s} {'lobe amp [um]':>14s} {'offset [um]':>12s}"
)
for name, (p, res) in orbits.items():
    last = orbit.revolutions(res)[-1]  # the last full revolution: the hole left behind
    hm = orbit.hole_metrics(orbit.hole_profile(res, *last, radius=lip_radius[name]))
    metrics = {
        "max_r": float(res.r.max()),
        "contact_fraction": res.contact_fraction(),
        "bounded": res.bounded,
        "oversize_m": hm["mean_deviation"],
        "ron_mz_m": hm["ron_mz"],
        "lobes": hm["lobes"],
        "lobe_amplitude_m": hm["lobe_amplitude"],
        "offset_m": hm["offset"],
    }
    orbit_record[name] = {
        "params": {"alpha": p.alpha, "k": p.k, "omega_n": p.omega_n, "rho": p.rho, "f0": p.f0},
        "metrics": metrics,
    }
    print(
        f"{shown[name]:<18s} {p.f0:11.5f} {metrics['max_r']:12.5f} {metrics['contact_fraction']:8.4f} {str(res.bounded):>8s} "
        f"{1e6 * hm['mean_deviation']:13.4f} {1e6 * hm['ron_mz']:12.4f} {hm['lobes']:6d} "
        f"{1e6 * hm['lobe_amplitude']:14.4f} {1e6 * hm['offset']:12.4f}"
    )
rec.set("orbit", orbit_record)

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
table = []


def row(label, one, two, ref=None, unit=""):
    rel = (one - two) / abs(two) if two != 0 else (0.0 if one == 0 else math.inf)
    table.append(
        {
            "quantity": label,
            "single_plane": one,
            "two_plane": two,
            "thesis": ref,
            "unit": unit,
            "rel_err": rel,
            "agreement": agreement(rel),
        }
    )


for ph_deg, (one, two) in tip_cases.items():
    row(
        f"tip deflection along the load, Phi = {ph_deg} deg",
        one[0],
        two[0],
        -thesis.value({0: "fig2.6", 45: "fig2.7", 90: "fig2.8", 135: "fig2.9"}[ph_deg]),
        "m",
    )
row("tip deflection across the load, Phi = 0", u_1[1], u_q[1], None, "m")
for p_mm, v in per_pitch.items():
    row(f"largest tip deflection over Phi, P = {p_mm} mm", v["single_max_m"], v["two_max_m"], None, "m")
for p_mm, v in f_by_pitch.items():
    row(f"first natural frequency, P = {p_mm} mm", v["single"][0], v["two"][0], None, "Hz")
row("second natural frequency (second sweep peak)", f1_ch3[1], f_rz[1], None, "Hz")
row("second bending family: single f2 vs two-plane f3", f1_ch3[1], f_rz[2], None, "Hz")
for label, key, scale, ref in rows[:5]:
    row(
        label.split(" [")[0],
        derived["single-plane"][key] * scale,
        derived["two-plane"][key] * scale,
        ref,
        label.split("[")[1].rstrip("]") if "[" in label else "",
    )
for key, label, unit in (
    ("max_r", "orbit: largest excursion r/delta", ""),
    ("oversize_m", "hole: mean oversize (radius)", "m"),
    ("ron_mz_m", "hole: out-of-roundness (minimum zone)", "m"),
    ("lobe_amplitude_m", "hole: amplitude of the dominant lobes", "m"),
):
    row(
        label,
        orbit_record["single-plane"]["metrics"][key],
        orbit_record["two-plane"]["metrics"][key],
        orbit_record["thesis Table 4.1"]["metrics"][key],
        unit,
    )
print(
    f"{'quantity':<46s} {thesis_label:>12s} {'single-plane':>13s} {'two-plane':>12s} {'unit':>6s} {'error':>9s}  where"
)
for t in table:
    ref = f"{t['thesis']:12.5g}" if t["thesis"] is not None else f"{'-':>12s}"
    err = pct(t["rel_err"]) if math.isfinite(t["rel_err"]) else "   -inf %"
    print(
        f"{t['quantity']:<46s} {ref} {t['single_plane']:13.5g} {t['two_plane']:12.5g} {t['unit']:>6s} {err:>9s}  {t['agreement']}"
    )
counts = {c: sum(t["agreement"] == c for t in table) for c in ("within 1 %", "within 10 %", "worse than 10 %")}
print("single-plane model:", ", ".join(f"{n} {c}" for c, n in counts.items()), f"(of {len(table)})")
rec.set("differences", table)
rec.set("difference_counts", counts)

# %% [markdown]
# ## Summary and results record

# %%
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
