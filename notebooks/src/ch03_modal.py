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
# `papermill -k python3 notebooks/ch03_modal.ipynb out.ipynb -p length_mm 96 -p phase_deg 30 -p mass_per_length_kg_m 0.3`;
# comparisons with the thesis apply only at the thesis's parameters and say so when skipped. With `run_name`
# (or any parameter changed) the outputs go to `build/runs/<run_name>/`; a new diameter or web without
# `Izz_m4`/`Iyy_m4` takes the inertias of the D × b strip, and the mass follows the same strip.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
# The drill, in the thesis's units (section 2.3; figs 3.2, 3.3 state L = 100 mm)
length_mm = 100.0  # fluted length L (chapter 4 uses 96 mm)
pitch_mm = 56.0  # flute pitch P; float("inf") for an untwisted strip, negative for a left-hand twist
phase_deg = 0.0  # phase angle Phi: section orientation at the fixed end
diameter_mm = 13.0  # drill diameter D
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
# The mass per unit length (not stated in the thesis)
density_kg_m3 = 7850.0  # steel; the strip has m: density x D x b
mass_per_length_kg_m = 0.0  # m [kg/m]; 0 means the D x b strip at density_kg_m3
# The forcing-frequency sweep of fig 3.1
force_N = 1.0  # tip force amplitude (the response is linear in it)
sweep_max_Hz = 3000.0  # upper end of the sweep; 0 means automatic (1.25 x the eigen route's f2)
sweep_points = 1201  # forcing frequencies from 0 to sweep_max_Hz

# %%
from drillcore import runs

run = runs.start("ch03_modal", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import modal, plotting, report, static, thesis, twisted
from drillcore.params import MM, section_inertias, to_deg

plotting.use_style()
np.set_printoptions(precision=5)

drill = run.drill()
phase = np.radians(phase_deg)
F = float(force_N)
density = float(density_kg_m3)
if mass_per_length_kg_m == 0.0:
    m = drill.mass_per_length(density)
    mass_source = f"strip: {density:.0f} kg/m^3 x {diameter_mm:.2f} mm x {web_mm:.2f} mm"
else:
    m = float(mass_per_length_kg_m)
    mass_source = "given (mass_per_length_kg_m)"
n_sweep = run["sweep_points"]  # as checked (an integer)
at_thesis = run.compare  # thesis comparisons apply only at the thesis's parameters
thesis_label = "thesis" if at_thesis else "thesis drill"  # thesis numbers beside another drill are the thesis drill's
rec = report.Record(run.stem, run=run)
inertia_source = section_inertias(diameter_mm, web_mm, Izz_m4, Iyy_m4)[2]


def err(e, floor=1e-10):
    """A relative error at fixed precision; values below ``floor`` print as a bound (stable under nbval)."""
    return f"{e:+9.1e}" if abs(e) >= floor else f"{'<' + format(floor, '.0e'):>9s}"


def weak_axis_lines(ax, d, phi):
    """Thin vertical lines at the weak-axis stations beta x + Phi = k pi (where the modes kink)."""
    if d.twisted:
        n = int(math.ceil((abs(d.beta) * d.length + abs(phi)) / math.pi)) + 1
        xk = (np.arange(-n, n + 1) * math.pi - phi) / d.beta
        for x in np.sort(xk[(xk >= 0.0) & (xk <= d.length)]):
            ax.axvline(x / MM, color="0.85", lw=0.8, zorder=0)


print(drill.describe())
print(f"beta = 2 pi / P = {drill.beta:.4f} rad/m;  Phi = {phase_deg:.1f} deg;  m = {m:.6f} kg/m ({mass_source})")
print(f"Izz, Iyy: {inertia_source}")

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
strip = drill.replace(pitch=math.inf)
BETA_L_TEXTBOOK = (1.87510407, 4.69409113, 7.85475744)
bl = modal.cantilever_beta_L(3)
uniform = {}
print(
    f"{'mode':>4s} {'beta_n L (root)':>16s} {'textbook':>11s} {'I':>5s} {'f exact [Hz]':>13s} {'f FE [Hz]':>13s} {'rel err':>9s}"
)
for Iname, ph, I in (("Izz", 0.0, drill.Izz), ("Iyy", np.pi / 2, drill.Iyy)):
    exact = modal.uniform_cantilever_frequencies(drill.length, drill.E * I, m, 3)
    fe = modal.natural_frequencies(strip, m, 3, phase=ph)
    for k in range(3):
        e = fe[k] / exact[k] - 1
        assert abs(e) < 1e-5 and abs(bl[k] / BETA_L_TEXTBOOK[k] - 1) < 1e-8
        print(
            f"{k + 1:4d} {bl[k]:16.8f} {BETA_L_TEXTBOOK[k]:11.8f} {Iname:>5s} {exact[k]:13.4f} {fe[k]:13.4f} {err(e)}"
        )
    uniform[Iname] = {"exact_Hz": exact, "fe_Hz": fe, "max_rel_err": float(np.max(np.abs(fe / exact - 1)))}
_ = rec.set("uniform_cantilever", uniform)

# %% [markdown]
# **Square section.** With Izz = Iyy the section has no preferred axis, so twist cannot matter: the frequencies
# must be the uniform cantilever's for every pitch (and every phase).

# %%
I_sq = 0.5 * (drill.Izz + drill.Iyy)
exact_sq = modal.uniform_cantilever_frequencies(drill.length, drill.E * I_sq, m, 3)
print(f"square section I = {I_sq:.4e} m^4: exact f = {exact_sq.round(4)} Hz")
sq_err = 0.0
for p_mm in (20.0, 56.0, 112.0, math.inf):
    f_sq = modal.natural_frequencies(drill.replace(Izz=I_sq, Iyy=I_sq, pitch=p_mm * MM), m, 3, phase=0.3)
    sq_err = max(sq_err, float(np.max(np.abs(f_sq / exact_sq - 1))))
    print(f"  P = {p_mm:6.1f} mm: f = {f_sq.round(4)} Hz")
assert sq_err < 1e-6
print(f"largest relative difference from the uniform cantilever: {err(sq_err)}")
_ = rec.set("square_section_max_rel_err", sq_err)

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
ref = modal.natural_frequencies(drill, m, 3, phase, n_elements=320)
default_ne = modal.modes(drill, m, 2, phase, n=2).n_elements
conv = []
print(f"reference (320 flexibility elements): f1 = {ref[0]:.4f} Hz, f2 = {ref[1]:.4f} Hz, f3 = {ref[2]:.4f} Hz")
print(f"{'elements':>9s} | {'flexibility element: f1, f2, f3 rel diff':^32s} | {'textbook cubic element':^32s}")
for ne in sorted({10, 20, 40, 80, 160, default_ne}):
    fx = modal.natural_frequencies(drill, m, 3, phase, n_elements=ne)
    fc = modal.natural_frequencies(drill, m, 3, phase, n_elements=ne, stiffness="cubic")
    ex, ec = fx / ref - 1, fc / ref - 1
    conv.append({"n_elements": ne, "flexibility_Hz": fx, "cubic_Hz": fc})
    mark = "*" if ne == default_ne else " "
    print(f"{ne:8d}{mark} | {err(ex[0])} {err(ex[1])} {err(ex[2])}  | {err(ec[0])} {err(ec[1])} {err(ec[2])}")
rec.set("convergence", conv)
f_def = modal.natural_frequencies(drill, m, 2, phase)
assert np.all(np.abs(f_def / ref[:2] - 1) < 1e-6)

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
eig = modal.natural_frequencies(drill, m, 2, phase)  # f1, f2 as the public API gives them
f_top = sweep_max_Hz if sweep_max_Hz > 0 else 1.25 * eig[1]
sw = modal.harmonic_sweep(drill, m, f_top, n=n_sweep, phase=phase, force=F)
if sw.peaks_Hz.size == 0:
    raise ValueError(
        f"sweep_max_Hz must exceed f1 = {eig[0]:.1f} Hz (the sweep to {f_top:.1f} Hz has no peak), "
        f"or be 0 for the automatic range"
    )
m333 = modal.mass_for_frequency(drill, thesis.value("3.3a"), phase)
f333 = modal.natural_frequencies(drill, m333, 2, phase)
sw333 = modal.harmonic_sweep(drill, m333, f_top, n=n_sweep, phase=phase, force=F)
f_bvp = (np.arange(1, 5) + 0.37) * f_top / 5  # four frequencies, none on a grid point
y_bvp = modal.harmonic_tip_response(drill, m, f_bvp, phase, F, method="bvp")
y_sh = modal.harmonic_tip_response(drill, m, f_bvp, phase, F)
bvp_diff = float(np.max(np.abs(y_bvp / y_sh - 1)))
assert bvp_diff < 1e-6
y_static = static.tip_deflection(drill, phase, F)
assert abs(sw.tip[0] / y_static - 1) < 1e-8  # the sweep starts at 0 Hz: chapter 2's static deflection

fig, ax = plotting.figure(
    "3.1",
    note=f"L = {drill.length / MM:.0f} mm, P = {drill.pitch / MM:.0f} mm, "
    f"Φ = {phase_deg:.0f}°, F = {F:.0f} N; m = {m:.4f} kg/m (ours)",
)
ax.semilogy(sw.freq_Hz, sw.amplitude / MM, color="tab:blue", label=f"m = {m:.4f} kg/m (D × b strip)")
ax.semilogy(
    sw333.freq_Hz, sw333.amplitude / MM, "--", color="tab:orange", lw=1.1, label=f"m = {m333:.4f} kg/m (f1 = 333 Hz)"
)
ax.semilogy(f_bvp, np.abs(y_bvp) / MM, "o", mfc="none", color="k", ms=6, label="solve_bvp on eq 3.9")
for k, fk in enumerate(eig[:2]):
    ax.axvline(fk, color="tab:blue", lw=0.9, alpha=0.6)
    ax.text(fk, 1.02, f" f{k + 1} = {fk:.1f} Hz", transform=ax.get_xaxis_transform(), fontsize=7.5, color="tab:blue")
for fk, y_txt, txt, ha in (
    (thesis.value("3.3a"), 0.86, f" {thesis_label} {{:.0f}} Hz", "left"),
    (thesis.value("3.3b"), 0.93, f"{thesis_label} {{:.0f}} Hz ", "right"),
):
    ax.axvline(fk, color="0.4", ls=":", lw=1.2)
    ax.text(fk, y_txt, txt.format(fk), transform=ax.get_xaxis_transform(), fontsize=7.5, color="0.3", ha=ha)
ax.axvline(f333[1], color="tab:orange", ls="--", lw=0.8, alpha=0.7)
ax.text(
    f333[1],
    0.93,
    f" f2 = {f333[1]:.1f} Hz (dashed)",
    transform=ax.get_xaxis_transform(),
    fontsize=7.5,
    color="tab:orange",
)
ax.plot([], [], ":", color="0.4", label=f"{thesis_label}: 333, 1950 Hz")
ax.set_xlim(0, f_top)
ax.set_ylim(bottom=1e-3 * abs(y_static) / MM)  # the antiresonance dips are as deep as the grid lets them be
ax.set_xlabel("forcing frequency [Hz]")
ax.set_ylabel(f"tip displacement amplitude |Y(L)| [mm] for F = {F:.0f} N")
ax.legend(loc="lower left", fontsize=7.5)
plotting.save(fig)

print(f"static limit: |Y(L)| at 0 Hz = {report.fmt(abs(sw.tip[0]))} m (chapter 2: {report.fmt(abs(y_static))} m)")
print(f"solve_bvp on eq 3.9 vs shooting at {f_bvp.size} frequencies: largest relative difference {err(bvp_diff, 1e-6)}")
print(f"sweep: {n_sweep} frequencies, step {sw.freq_Hz[1] - sw.freq_Hz[0]:.3f} Hz")
print(f"{'peak':>4s} {'grid max [Hz]':>14s} {'refined [Hz]':>14s} {'eigen [Hz]':>14s} {'refined/eigen - 1':>18s}")
agree = []
eig_all = modal.natural_frequencies(drill, m, max(3, sw.peaks_Hz.size), phase)
for k, (fg, fr) in enumerate(zip(sw.peaks_grid_Hz, sw.peaks_Hz)):
    e = fr / eig_all[k] - 1
    agree.append(abs(e))
    print(f"{k + 1:4d} {fg:14.3f} {fr:14.6f} {eig_all[k]:14.6f} {err(e, 1e-7):>18s}")
assert len(agree) >= 2 or sweep_max_Hz > 0, "the automatic sweep must reach f2"
if len(agree) < 2:
    print(f"NOTE: the sweep (to {f_top:.0f} Hz) does not reach f2 = {eig[1]:.1f} Hz; raise sweep_max_Hz")
assert max(agree) < 1e-4
rec.set("sweep_peaks_Hz", sw.peaks_Hz)
rec.set("sweep_peaks_grid_Hz", sw.peaks_grid_Hz)
rec.set("sweep_vs_eigen_max_rel_diff", max(agree))
_ = rec.set("sweep_bvp_vs_shooting_max_rel_diff", bvp_diff)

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
two_plane = {}
print(f"{'L [mm]':>7s} {'single-plane f1, f2 [Hz]':>26s} {'coupled f1..f4 [Hz]':>40s} {'coupled f1 / single f1':>23s}")
for L_mm in sorted({96.0, 100.0, round(drill.length / MM, 6)}):
    dL = drill.replace(length=L_mm * MM)
    f_sp = modal.natural_frequencies(dL, m, 2, phase)
    f_tp = twisted.natural_frequencies(dL, m, n_modes=4, phase=phase)
    two_plane[str(L_mm)] = {"single_plane_Hz": f_sp, "two_plane_Hz": f_tp}
    print(
        f"{L_mm:7.1f} {f_sp[0]:12.2f} {f_sp[1]:12.2f}   {'  '.join(f'{v:8.2f}' for v in f_tp)}   {f_tp[0] / f_sp[0]:21.4f}"
    )
f_two_plane = twisted.natural_frequencies(drill, m, n_modes=4, phase=phase)
rec.set("f_two_plane_Hz", f_two_plane)
_ = rec.set("two_plane_by_length", two_plane)

# %% [markdown]
# ### The natural frequencies against the thesis's
# f1 and f2 of the parameters' drill and m (eigen route), f2/f1 (independent of m and E), and f2 with the m that
# puts f1 at 333 Hz.

# %%
f1, f2, f3 = eig[0], eig[1], eig_all[2]
rec.set("f1_Hz", f1)
rec.set("f2_Hz", f2)
rec.set("f3_Hz", f3)
rec.set("f2_over_f1", f2 / f1)
rec.set("mass_per_length_kg_m", m)
rec.set("mass_source", mass_source)
rec.set("length_mm", drill.length / MM)
rec.set("omega_n_rad_s", 2 * math.pi * f1)
print(
    f"f1 = {f1:.4f} Hz, f2 = {f2:.4f} Hz, f3 = {f3:.4f} Hz; f2/f1 = {f2 / f1:.5f}; "
    f"omega_n = 2 pi f1 = {2 * math.pi * f1:.4f} rad/s"
)
ratio_thesis = thesis.value("3.3b") / thesis.value("3.3a")
rec.check("3.3a", f1, 0.01, label="3.3a first natural frequency", unit="Hz")  # skipped at other parameters
rec.check("3.3b", f2, 0.01, label="3.3b second natural frequency", unit="Hz")
rec.check("f2_over_f1", f2 / f1, 0.01, ref=ratio_thesis, number_id="3.3b", label="f2/f1 (mass-free)")
# f2 with m set for f1 = 333 Hz is (f2/f1) x 333 Hz: the same comparison as f2/f1, recorded but not checked twice
_ = rec.set("f2_Hz_m333", f333[1])

# %% [markdown]
# ## The missing mass
# The thesis never states m, and uses L = 100 mm for the mode shapes but 96 mm in chapter 4. f1, f2 and f2/f1 for
# (a) the D × b strip (13 × 2 mm for the thesis drill) at the parameters' density (`drill.mass_per_length()`),
# (b) the m that makes f1 = 333 Hz, each at L = 96 and 100 mm and the parameters' L (the parameters' Φ, section and
# E). m/ρ is the section area that m implies.

# %%
rows = []
print(
    f"{'mass':>9s} {'L [mm]':>7s} {'m [kg/m]':>9s} {'m/rho [mm^2]':>13s} {'f1 [Hz]':>9s} {'f2 [Hz]':>9s} {'f2/f1':>7s}"
)
for L_mm in sorted({96.0, 100.0, round(drill.length / MM, 6)}):
    dL = drill.replace(length=L_mm * MM)
    for label, mL in (
        ("strip", dL.mass_per_length(density)),
        ("f1=333Hz", modal.mass_for_frequency(dL, thesis.value("3.3a"), phase)),
    ):
        fL = modal.natural_frequencies(dL, mL, 2, phase)
        rows.append(
            {
                "mass": label,
                "length_mm": L_mm,
                "m_kg_m": mL,
                "f1_Hz": fL[0],
                "f2_Hz": fL[1],
                "f2_over_f1": fL[1] / fL[0],
            }
        )
        print(
            f"{label:>9s} {L_mm:7.1f} {mL:9.5f} {mL / density / MM**2:13.3f} {fL[0]:9.2f} {fL[1]:9.2f} {fL[1] / fL[0]:7.4f}"
        )
print(
    f"{thesis_label:>9s} {'':7s} {'(not stated)':>23s} {thesis.value('3.3a'):9.2f} {thesis.value('3.3b'):9.2f} {ratio_thesis:7.4f}"
)
rec.set("mass_table", rows)
print(f"the notebook uses m = {m:.5f} kg/m ({mass_source})")

# %% [markdown]
# f2/f1 does not depend on m (or E), so no choice of mass reproduces both thesis frequencies at once; figure B3.3
# shows how the frequencies and f2/f1 move with the root phase Φ.

# %%
f2_333 = [r["f2_Hz"] for r in rows if r["mass"] == "f1=333Hz"]
ratios = [r["f2_over_f1"] for r in rows if r["mass"] == "strip"]
if at_thesis:  # the thesis's own drill: set beside its numbers
    print(
        f"with f1 at 333 Hz, f2 = {min(f2_333):.1f}-{max(f2_333):.1f} Hz at L = 96-100 mm, "
        f"{100 * (min(f2_333) / thesis.value('3.3b') - 1):+.1f} to {100 * (max(f2_333) / thesis.value('3.3b') - 1):+.1f} % "
        f"from the thesis's {thesis.value('3.3b'):.0f} Hz"
    )
    print(
        f"f2/f1 = {min(ratios):.4f}-{max(ratios):.4f} against the thesis's {ratio_thesis:.4f} "
        f"(uniform cantilever: {(bl[1] / bl[0]) ** 2:.4f})"
    )
else:
    print(
        f"f2/f1 = {min(ratios):.4f}-{max(ratios):.4f} for this section at L = "
        f"{', '.join(format(r['length_mm'], 'g') for r in rows if r['mass'] == 'strip')} mm "
        f"(uniform cantilever: {(bl[1] / bl[0]) ** 2:.4f}; the thesis drill's 1950/333 = {ratio_thesis:.4f})"
    )

# %% [markdown]
# ## Figure 3.2 — First Mode Shape for fluted drill (D = 13.0 mm, L = 100.0 mm)
# Line: the eigen route; circles: the continuous equation (eq 3.9) solved at the refined first peak (the
# clamp-satisfying solution with M(L) = V(L) = 0). Dashed: the static deflection under a tip load (chapter 2),
# which section 3.3.2 says the first mode resembles; dotted: the untwisted strip's mode (I = Izz). Shapes are
# normalised to max |y| = 1 (at the tip). Thin vertical lines: the weak-axis stations βx + Φ = kπ, where I_zz is
# smallest and the modes kink.

# %%
md = modal.modes(drill, m, 2, phase, n=201)
shape_diff = []


def mode_figure(number, k, extra=None):
    fig, ax = plotting.figure(
        number,
        note=f"ours: L = {drill.length / MM:.0f} mm, P = {drill.pitch / MM:.0f} mm, "
        f"Φ = {phase_deg:.0f}°, f{k + 1} = {md.frequencies_Hz[k]:.1f} Hz",
    )
    xs, ys = modal.resonance_mode_shape(
        drill, m, sw.peaks_Hz[k] if k < sw.peaks_Hz.size else md.frequencies_Hz[k], phase, n=201
    )
    shape_diff.append(float(np.max(np.abs(ys - md.shapes[k]))))
    ax.plot(md.x / MM, md.shapes[k], color="tab:blue", label=f"mode {k + 1}: eigen route (FE)")
    ax.plot(xs[::8] / MM, ys[::8], "o", mfc="none", color="tab:orange", ms=5, label="eq 3.9 at the refined peak")
    ax.plot(
        md.x / MM,
        modal.uniform_cantilever_shape(bl[k], md.x / drill.length),
        ":",
        color="0.4",
        lw=1.1,
        label=f"untwisted strip, mode {k + 1}",
    )
    if extra is not None:
        extra(ax)
    weak_axis_lines(ax, drill, phase)
    ax.axhline(0, color="0.6", lw=0.7)
    ax.set_xlabel("distance from the fixed end x [mm]")
    ax.set_ylabel("normalised deflection (max |y| = 1)")
    ax.legend(loc="upper left", fontsize=7.5)
    plotting.save(fig)


c = static.deflection_curve(drill, phase, F, n=201)
static_shape = c.deflection / c.deflection[-1]
mode_figure(
    "3.2",
    0,
    lambda ax: ax.plot(c.x / MM, static_shape, "--", color="tab:green", lw=1.1, label="static deflection (tip load)"),
)
static_diff = float(np.max(np.abs(md.shapes[0] - static_shape)))
print(
    f"mode 1: eigen route vs eq 3.9 at the peak, largest difference {shape_diff[0]:.1e}; "
    f"vs the static deflection shape {static_diff:.4f}"
)
_ = rec.set("mode1_vs_static_max_diff", static_diff)

# %% [markdown]
# ## Figure 3.3 — Second Mode Shape for fluted drill (D = 13.0 mm, L = 100.0 mm)

# %%
mode_figure("3.3", 1)
node = md.x[np.nonzero(np.diff(np.sign(md.shapes[1][1:])))[0][0] + 1]
xi_u = np.linspace(0.0, 1.0, 100001)
s_u = modal.uniform_cantilever_shape(bl[1], xi_u)
i_u = np.nonzero(np.diff(np.sign(s_u[1:])))[0][0] + 1  # sign change between xi_u[i_u] and xi_u[i_u + 1]
node_u = xi_u[i_u] - s_u[i_u] * (xi_u[i_u + 1] - xi_u[i_u]) / (s_u[i_u + 1] - s_u[i_u])
print(
    f"mode 2: eigen route vs eq 3.9 at the peak, largest difference {shape_diff[1]:.1e}; "
    f"node at x = {node / MM:.1f} mm = {node / drill.length:.3f} L (uniform cantilever: {node_u:.3f} L)"
)
assert max(shape_diff) < 1e-4
rec.set("mode_shape_routes_max_diff", max(shape_diff))
_ = rec.set("mode2_node_mm", node / MM)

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
proto = drill  # the parameters' section; scaled_drill scales it with D and sets the length
micro = modal.scaled_drill(proto, 0.3 * MM, 5.5 * MM)
Ds, Ls = 1.0 * MM, 3.0 * MM
shank = modal.Segment(Ls, density * math.pi * Ds**2 / 4, EI=micro.E * math.pi * Ds**4 / 64)
flutes = modal.Segment(micro.length, micro.mass_per_length(density), drill=micro, phase=phase)
mm_ = modal.cantilever_modes([shank, flutes], 2, n=301)
mm_check = modal.cantilever_modes([shank, flutes], 2, n_elements=2 * mm_.n_elements, n=2).frequencies_Hz
assert np.all(np.abs(mm_.frequencies_Hz / mm_check - 1) < 1e-5)
rigid = modal.modes(micro, micro.mass_per_length(density), 2, phase, n=301)

fig, axes = plotting.figure(
    "B3.1",
    note=f"ours, not Huang's: P = {micro.pitch / MM:.2f} mm, scaled strip section, round steel shank",
    ncols=2,
    figsize=(8.6, 4.0),
)
for k, ax in enumerate(axes):
    ax.axvspan(0, Ls / MM, color="0.9", zorder=0)
    ax.text(Ls / 2 / MM, 0.93, "shank", ha="center", fontsize=7.5, transform=ax.get_xaxis_transform())
    ax.plot(
        mm_.x / MM,
        mm_.shapes[k],
        color="tab:blue",
        label=f"on its shank: f{k + 1} = {mm_.frequencies_Hz[k] / 1e3:.2f} kHz",
    )
    ax.plot(
        (Ls + rigid.x) / MM,
        rigid.shapes[k],
        "--",
        color="tab:orange",
        lw=1.1,
        label=f"flutes clamped at the shank end: {rigid.frequencies_Hz[k] / 1e3:.2f} kHz",
    )
    ax.axhline(0, color="0.6", lw=0.7)
    ax.set_title(f"({'ab'[k]}) mode {k + 1}", fontsize=9)
    ax.set_xlabel("distance from the clamp x [mm]")
    ax.legend(loc="upper left", fontsize=7)
axes[0].set_ylabel("normalised deflection")
plotting.save(fig)
j = np.searchsorted(mm_.x, Ls)
print(
    f"micro-drill on its shank: f1 = {mm_.frequencies_Hz[0]:.1f} Hz, f2 = {mm_.frequencies_Hz[1]:.1f} Hz "
    f"(steel); deflection at the shank end {abs(mm_.shapes[0][j]):.1e} of the tip: the bending is in the flutes"
)
_ = rec.set(
    "micro_drill",
    {
        "f_Hz": mm_.frequencies_Hz,
        "f_rigid_shank_Hz": rigid.frequencies_Hz,
        "pitch_mm": micro.pitch / MM,
        "shank_end_over_tip_mode1": float(abs(mm_.shapes[0][j])),
    },
)

# %%
kohring = modal.scaled_drill(proto, 19.05 * MM, 305.0 * MM)
mk = modal.modes(kohring, kohring.mass_per_length(density), 3, phase, n=301)
fig, ax = plotting.figure(
    "B3.2", note=f"ours, not Kohring's: P = {kohring.pitch / MM:.1f} mm, scaled strip section, clamped at the shank"
)
for k, style in enumerate(("-", "--", ":")):
    ax.plot(mk.x / MM, mk.shapes[k], style, label=f"mode {k + 1}: f = {mk.frequencies_Hz[k]:.1f} Hz")
weak_axis_lines(ax, kohring, phase)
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
phis = np.radians(np.arange(-90.0, 90.1, 1.0))  # one period, 1-deg grid (resolves the dip near Phi = 0)
fig, (axf, axr) = plotting.figure(
    "B3.3", note=f"P = {drill.pitch / MM:.0f} mm, m = {m:.4f} kg/m", ncols=2, figsize=(8.6, 4.0)
)
phase_scan = {}
scan_colours = {96.0: "tab:red", 100.0: "tab:blue"}
for L_mm in sorted({96.0, 100.0, round(drill.length / MM, 6)}):  # the thesis's lengths and the parameters' L
    col = scan_colours.get(L_mm, "tab:green")
    dL = drill.replace(length=L_mm * MM)
    fp = np.array([modal.natural_frequencies(dL, m, 2, p) for p in phis])
    phase_scan[str(L_mm)] = {"phase_deg": to_deg(phis), "f1_Hz": fp[:, 0], "f2_Hz": fp[:, 1]}
    axf.plot(to_deg(phis), fp[:, 0], color=col, label=f"f1, L = {L_mm:.0f} mm")
    axf.plot(to_deg(phis), fp[:, 1] / 6, "--", color=col, label=f"f2 / 6, L = {L_mm:.0f} mm")
    axr.plot(to_deg(phis), fp[:, 1] / fp[:, 0], color=col, label=f"L = {L_mm:.0f} mm")
    rat = fp[:, 1] / fp[:, 0]
    print(
        f"L = {L_mm:5.1f} mm: f1 from {fp[:, 0].min():.1f} to {fp[:, 0].max():.1f} Hz; f2/f1 from {rat.min():.4f} "
        f"(at Phi = {to_deg(phis[np.argmin(rat)]):.0f} deg, 1-deg grid) to {rat.max():.4f}"
    )
axr.axhline(ratio_thesis, color="0.4", ls=":", label=f"{thesis_label} 1950/333")
for ax in (axf, axr):
    ax.set_xlabel("root phase angle Φ [deg]")
    ax.set_xticks(range(-90, 91, 30))
    ax.legend(fontsize=7)
axf.set_ylabel("frequency [Hz]")
axr.set_ylabel("f2 / f1")
plotting.save(fig)
_ = rec.set("phase_scan", phase_scan)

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
m96 = d96.mass_per_length(density) if mass_per_length_kg_m == 0.0 else m
w96 = modal.first_natural_frequency_rad_s(d96, m96, phase)
rec.set(
    "chapter4",
    {
        "length_mm": L4_mm,
        "mass_per_length_kg_m": m96,
        "phase_deg": phase_deg,
        "f1_Hz": w96 / (2 * math.pi),
        "omega_n_rad_s": w96,
    },
)
print(
    f"L = {L4_mm:g} mm, m = {m96:.5f} kg/m: f1 = {w96 / (2 * math.pi):.4f} Hz, omega_n = {w96:.4f} rad/s "
    f"({thesis_label}, section 4.5.4: {thesis.value('4.45'):.4f} rad/s)"
)

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
