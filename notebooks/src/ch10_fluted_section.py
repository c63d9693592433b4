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
# `-p Izz_m4 2.514328e-10 -p Iyy_m4 1.132435e-09 -p density_kg_m3 19570.1` (the last makes the chapters' mass per
# length density × D × b equal to 7850 kg/m³ × the fluted area). Pass them with the same diameter, web and pitch.
#
# Run headless with other parameters, e.g. `papermill -k python3 notebooks/ch10_fluted_section.ipynb out.ipynb
# -p web_mm 2.6 -p flute circular`; outputs then go to `build/runs/<run_name>/` and no thesis comparison is made.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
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
density_kg_m3 = 7850.0  # steel (mass per length: density x section area)
kt_Nm_per_rad = None  # K_t of the chapter-4 chain; None: measured (chapter 5) at a tested diameter, else the fit
phase_deg = 0.0  # root phase of K_d and the single-plane omega_n (eq 4.43 uses fig 2.6: 0)
# the chapter-4 orbit case of fig 4.6 (Table 4.1 for the rest)
orbit_rpm = 100.0  # spindle speed N
orbit_force_N = 0.2  # imbalance force (F_imbx and F_imby)
orbit_lambda = 1.0  # amplitude modulation factor
orbit_revs = 2.0  # revolutions simulated; the hole is the last full one

# %%
from drillcore import runs

run = runs.start("ch10_fluted_section", globals())  # checks every parameter above; prints where this run writes

# %%
import math

import numpy as np

from drillcore import fluted, orbit, plotting, report, thesis, torsion
from drillcore.params import GPA, MM, THESIS_DRILL

plotting.use_style()
rec = report.Record(run.stem, run=run)
thesis_label = "thesis" if run.compare else "thesis drill"
flutes = fluted.FLUTES if flute == "both" else (flute,)
names = ("strip", *flutes)
sd = {
    s: fluted.section_drill(s, diameter_mm, web_mm, length_mm, pitch_mm, E_GPa, point_angle_deg, density_kg_m3)
    for s in names
}
G = torsion.shear_modulus(E_GPa * GPA, nu)
helix = math.atan(math.pi * diameter_mm / abs(pitch_mm)) if math.isfinite(pitch_mm) else 0.0
strip = sd["strip"].drill
print(strip.describe())
print(f"helix angle psi = {math.degrees(helix):.2f} deg, point angle {point_angle_deg:.1f} deg, G = {G / GPA:.3f} GPa")
print(
    f"{'section':<13s} {'A [mm^2]':>9s} {'I_min [m^4]':>12s} {'I_max [m^4]':>12s} {'J [m^4]':>11s} "
    f"{'axis [deg]':>10s} {'I_min/strip':>11s} {'I_max/strip':>11s} {'J/strip':>8s} {'m [kg/m]':>9s}"
)
J_strip = torsion.rect_torsion_constant(strip.diameter, strip.web)
sections = {}
for s, v in sd.items():
    p = v.properties
    A, J, ang = (strip.area, J_strip, 0.0) if p is None else (p.area, p.J, math.degrees(p.principal_angle))
    sections[s] = {
        "area_m2": A,
        "I_min_m4": v.drill.Izz,
        "I_max_m4": v.drill.Iyy,
        "J_m4": J,
        "principal_angle_deg": ang,
        "mass_per_length_kg_m": v.mass_per_length,
    }
    print(
        f"{s:<13s} {A / MM**2:9.3f} {v.drill.Izz:12.4e} {v.drill.Iyy:12.4e} {J:11.4e} {ang:10.2f} "
        f"{v.drill.Izz / strip.Izz:11.2f} {v.drill.Iyy / strip.Iyy:11.3f} {J / J_strip:8.2f} {v.mass_per_length:9.4f}"
    )
print(
    "strip: I from section 2.3 (thesis) at 13 x 2 mm, else D b^3/12, b D^3/12; J the rectangle's series; "
    f"mesh: {sd[flutes[0]].properties.n_elements} quadratic triangles ({flutes[0]})"
)
rec.set("sections", sections)

# %% [markdown]
# ### Every chapter on the fluted section
# The flags below run any chapter notebook on the section of this notebook's drill (the section does not depend
# on the length, so they also apply to chapter 3's 100 mm drill). Without them a chapter uses the strip.

# %%
geo = (
    ""
    if (diameter_mm, web_mm, pitch_mm) == (13.0, 2.0, 56.0)
    else f"-p diameter_mm {diameter_mm:g} -p web_mm {web_mm:g} -p pitch_mm {pitch_mm:g} "
)
for s in flutes:
    print(f"{s:<13s} papermill -k python3 notebooks/<chapter>.ipynb out.ipynb {geo}{sd[s].run_flags()}")
rec.set("run_flags", {s: geo + sd[s].run_flags() for s in flutes})

# %% [markdown]
# ## B10.1 — the sections
# Drawn from the model with their principal axes (solid: I_min, the thesis's ZZ; dashed: I_max) and the lips
# (blue), beside the strip the thesis computes with.

# %%
fig, axs = plotting.figure(
    "B10.1",
    note=f"D = {diameter_mm:g} mm, b = {web_mm:g} mm, psi = {math.degrees(helix):.1f} deg",
    ncols=len(names),
    figsize=(3.6 * len(names), 4.5),
)
R, w = diameter_mm / 2, web_mm / 2
for ax, s in zip(np.atleast_1d(axs), names):
    if s == "strip":
        ax.fill([-R, R, R, -R], [-w, -w, w, w], color="0.75", ec="k", lw=0.8)
        ax.plot([-1.1 * R, 1.1 * R], [0, 0], "-", color="C3", lw=1)
        ax.plot([0, 0], [-1.1 * R, 1.1 * R], "--", color="C3", lw=1)
        ax.plot(
            R * np.cos(np.linspace(0, 2 * np.pi, 181)),
            R * np.sin(np.linspace(0, 2 * np.pi, 181)),
            ":",
            color="0.4",
            lw=0.8,
        )
        ax.set_aspect("equal")
        ax.set_xlabel("x along the lips [mm]")
    else:
        sd[s].properties.plot(ax=ax)
    v = sections[s]
    ax.set_title(f"{s}: I_min {v['I_min_m4']:.3g}, I_max {v['I_max_m4']:.3g},\nJ {v['J_m4']:.3g} m^4", fontsize=8)
    ax.set_xlim(-1.25 * R, 1.25 * R)
    ax.set_ylim(-1.25 * R, 1.25 * R)
plotting.save(fig)

# %% [markdown]
# ## B10.2 — properties against web / D
# Area, principal second moments and torsion constant of both flute forms and of the strip, for the drill's
# diameter, helix and point angle (the web of real drills is 0.12–0.2 D and thickens towards the shank).

# %%
ratios = sorted({0.08, 0.12, 0.16, 0.2, 0.3, 0.4, round(web_mm / diameter_mm, 6)})
# a mesh twice as coarse as the default for the sweep: J within about 1e-3 of the converged value, 3x faster
sweep = fluted.web_sweep(diameter_mm * MM, ratios, flutes, math.radians(point_angle_deg), helix, mesh_size=0.08)
fig, axs = plotting.figure("B10.2", note=f"D = {diameter_mm:g} mm", ncols=4, figsize=(13.0, 3.6))
for ax, (key, lab, sc) in zip(
    axs,
    (("area", "A [mm^2]", MM**-2), ("I_min", "I_min [m^4]", 1.0), ("I_max", "I_max [m^4]", 1.0), ("J", "J [m^4]", 1.0)),
):
    for s, st in (("strip", "k--"), ("circular", "C0-o"), ("straight-lip", "C1-s")):
        if s in sweep:
            ax.semilogy(sweep["web_ratio"], sweep[s][key] * sc, st, ms=3, label=s)
    ax.axvline(web_mm / diameter_mm, color="0.5", lw=0.7, ls=":")
    ax.set_xlabel("web / D")
    ax.set_ylabel(lab)
axs[0].legend(fontsize=7)
plotting.save(fig)
print(f"{'web/D':>6s} " + " ".join(f"{s + ' J':>16s}" for s in ("strip", *flutes)))
for i, q in enumerate(sweep["web_ratio"]):
    print(f"{q:6.3f} " + " ".join(f"{sweep[s]['J'][i]:16.4e}" for s in ("strip", *flutes)))
rec.set("web_sweep", {k: (v if k == "web_ratio" else {n: a for n, a in v.items()}) for k, v in sweep.items()})

# %% [markdown]
# ## The measured torsional stiffness, predicted (section 5.2)
# K_t = (G J + pre-twist gain) / L_test for the four tested drills, with the web ratio, helix angle and point angle
# of this notebook's drill (none fitted to the measurement). The thesis does not give the twisted length; we take
# the DIN 338 flute length of each diameter (`test_length_mm` None). The pre-twist gain brackets the prediction:
# the small-twist formula E β²(I₄ − I_p²/A) (upper) and its helical-fibre weighting (lower); "none" is G J / L.

# %%
tables = {
    m: fluted.predict_torsion_tests(
        flutes, web_mm / diameter_mm, test_length_mm, helix, math.radians(point_angle_deg), E_GPa, nu, m
    )
    for m in fluted.PRETWIST_MODELS
}
main, lo, sv = tables["small-twist"], tables["helical-fibre"], tables["none"]
print(
    f"{'D [mm]':>6s} {'flute':<13s} {'L [mm]':>6s} {'J [m^4]':>11s} {'GJ/L':>8s} {'helical':>8s} {'small-tw':>8s} "
    f"{'measured':>8s} {'ratio':>6s} {'bracket':>13s} {'L match':>8s}"
)
kt_rows = []
for r, r_lo, r_sv in zip(main.rows, lo.rows, sv.rows):
    print(
        f"{r.diameter_mm:6.1f} {r.flute:<13s} {r.test_length_mm:6.1f} {r.J:11.4e} {r_sv.kt_predicted:8.2f} "
        f"{r_lo.kt_predicted:8.2f} {r.kt_predicted:8.2f} {r.kt_measured:8.2f} {r.ratio:6.3f} "
        f"{r_lo.ratio:6.3f}-{r.ratio:5.3f} {r.matching_length_mm:8.1f}"
    )
    kt_rows.append(
        {
            "diameter_mm": r.diameter_mm,
            "flute": r.flute,
            "test_length_mm": r.test_length_mm,
            "J_m4": r.J,
            "kt_none": r_sv.kt_predicted,
            "kt_helical": r_lo.kt_predicted,
            "kt_small_twist": r.kt_predicted,
            "kt_measured": r.kt_measured,
            "ratio": r.ratio,
            "ratio_helical": r_lo.ratio,
        }
    )
fit = torsion.power_law_fit(
    [r.diameter_mm for r in main.for_flute(flutes[0])], [r.kt_measured for r in main.for_flute(flutes[0])]
)
print(
    f"D-scaling K_t ~ D^n: measured n = {fit.exponent:.3f}; predicted "
    + ", ".join(f"{s} n = {main.exponent(s):.3f}" for s in flutes)
    + " (uniform section at fixed web/D: 4 - 1 = 3 with L ~ D)"
)
L13 = fluted.DIN338_FLUTE_LENGTH_MM[13.0] if test_length_mm is None else test_length_mm
k_strip = torsion.strip_torsional_stiffness(THESIS_DRILL.replace(length=L13 * MM), nu, "small-twist")
print(
    f"the 13 x 2 mm strip at L = {L13:.0f} mm: (G J + small-twist gain)/L = {k_strip:.2f} N m/rad, "
    f"{k_strip / torsion.measured_kt(13.0):.3f} of the measured {torsion.measured_kt(13.0):.2f}"
)
rec.set("kt_table", kt_rows)
rec.set("kt_exponents", {"measured": fit.exponent, **{s: main.exponent(s) for s in flutes}})
rec.set("kt_strip_13mm", k_strip)

# %% [markdown]
# ## B10.3 — predicted against measured K_t
# Left: the four drills, measured (black) and predicted (bars: the pre-twist bracket; dot: G J/L alone). Right: the
# ratio predicted/measured against the assumed test length (K_t ∝ 1/L); the black ticks mark the DIN 338 lengths.

# %%
fig, axs = plotting.figure(
    "B10.3",
    note=f"web/D = {web_mm / diameter_mm:.4f}, psi = {math.degrees(helix):.1f} deg",
    ncols=2,
    figsize=(11.0, 4.2),
)
Ls = np.linspace(60.0, 150.0, 91)
for j, s in enumerate(flutes):
    rows = [(r, q, z) for r, q, z in zip(main.rows, lo.rows, sv.rows) if r.flute == s]
    Ds = np.array([r.diameter_mm for r, _, _ in rows]) + (j - 0.5) * 0.12
    axs[0].vlines(
        Ds,
        [q.kt_predicted for _, q, _ in rows],
        [r.kt_predicted for r, _, _ in rows],
        color=f"C{j}",
        lw=4,
        label=f"{s}: pre-twist bracket",
    )
    axs[0].plot(Ds, [z.kt_predicted for _, _, z in rows], "o", color=f"C{j}", mfc="none", label=f"{s}: G J / L")
    for r, _, _ in rows:
        axs[1].plot(
            Ls,
            [r.at_length(L) / r.kt_measured for L in Ls],
            color=f"C{j}",
            lw=0.9,
            label=s if r.diameter_mm == 13.0 else None,
        )
        axs[1].plot(r.test_length_mm, r.ratio, "|", color="k", ms=8)
axs[0].plot(
    [r.diameter_mm for r in main.for_flute(flutes[0])],
    [r.kt_measured for r in main.for_flute(flutes[0])],
    "ks",
    label="measured (section 5.2)",
)
axs[0].set_xlabel("D [mm]")
axs[0].set_ylabel("K_t [N m/rad]")
axs[0].legend(fontsize=7, loc="upper left")
axs[1].axhline(1.0, color="0.4", lw=0.7)
axs[1].set_xlabel("test length L [mm]")
axs[1].set_ylabel("predicted / measured (small-twist)")
axs[1].legend(fontsize=7)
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
c4 = {
    s: {m: fluted.chapter4_parameters(sd[s], kts.kt, m, math.radians(phase_deg)) for m in fluted.MODELS} for s in names
}
for s in names:
    for m in fluted.MODELS:
        c4[s][m]["f0"] = orbit_force_N / (c4[s][m]["k_N_per_m"] * delta)
sp = c4["strip"]["single-plane"]
rec.check("4.43", sp["Kd_N_per_m"] / 1e3, 1e-4, label="4.43  strip K_d [N/mm] (single-plane)")
rec.check("4.44", sp["Kw_N_per_m"], 1e-4, label="4.44  strip K_w [N/m]")
rec.check("4.46", sp["alpha"], 1e-4, label="4.46  strip alpha")
rec.check("4.47", sp["k_N_per_m"] / 1e3, 1e-4, label="4.47  strip k [N/mm]")
qty = (
    ("K_d [N/mm]", "Kd_N_per_m", 1e-3, "4.43"),
    ("omega_n [rad/s]", "omega_n_rad_s", 1.0, "4.45"),
    ("K_w [N/mm]", "Kw_N_per_m", 1e-3, "4.44"),
    ("alpha", "alpha", 1.0, "4.46"),
    ("k [N/mm]", "k_N_per_m", 1e-3, "4.47"),
    (f"F/(k delta), F = {orbit_force_N:g} N", "f0", 1.0, None),
)
cols = [(s, m) for s in names for m in fluted.MODELS]
print(f"{'quantity':<24s} {thesis_label + ' (id)':>19s} " + " ".join(f"{s[:8] + ' ' + m[:3]:>13s}" for s, m in cols))
for lab, key, sc, nid in qty:
    ref = f"{thesis.value(nid) * (1e-3 if nid == '4.44' else 1.0):10.4f} ({nid})" if nid else f"{'-':>19s}"
    print(f"{lab:<24s} {ref:>19s} " + " ".join(f"{c4[s][m][key] * sc:13.4f}" for s, m in cols))
print(
    f"Table 4.1 (thesis): alpha {thesis.value('T4.1-alpha'):g}, k {thesis.value('T4.1-k'):g} N/mm, omega_n "
    f"{thesis.value('T4.1-wn'):g} rad/s, F/(k delta) {thesis.value('T4.1-Fn', 0):g}-{thesis.value('T4.1-Fn', 1):g} (T4.1-Fn)"
)
rec.set("chapter4_parameters", c4)

# %% [markdown]
# ## B10.4 — the corrected parameters relative to the thesis drill's strip
# Each section's K_d, ω_n, α, k and F/(kδ) over the strip's single-plane value (the thesis's chain, section 4.5).

# %%
fig, ax = plotting.figure("B10.4", note=f"K_t = {kts.kt:.1f} N m/rad ({kts.source})", figsize=(8.0, 4.0))
keys = [q for q in qty if q[1] != "Kw_N_per_m"]
x = np.arange(len(keys))
for i, (s, m) in enumerate(cols):
    ax.bar(
        x + (i - (len(cols) - 1) / 2) * 0.8 / len(cols),
        [c4[s][m][k] / sp[k] for _, k, _, _ in keys],
        0.8 / len(cols),
        label=f"{s}, {m}",
        color=f"C{names.index(s)}",
        alpha=1.0 if m == "single-plane" else 0.5,
    )
ax.set_yscale("log")
ax.axhline(1.0, color="k", lw=0.7)
ax.set_xticks(x, [k[0].split(" [")[0].split(",")[0] for k in keys])
ax.set_ylabel("value / strip single-plane (thesis chain)")
ax.legend(fontsize=7, ncol=2)
plotting.save(fig)

# %% [markdown]
# ## B10.5 — the orbit of fig 4.6 and its hole, on the real section
# `drillcore.orbit.simulate` (eqs 4.40/4.41; ξ, δ, μ of Table 4.1) at `orbit_rpm`, `orbit_force_N`, `orbit_lambda`
# with α, k, ω_n of each section and model, beside the thesis's Table 4.1 set; the hole is the last full
# revolution cut by lips of radius D/2 across the force (section 4.2). The largest force of the thesis's force
# sweep (3 N, figs 4.26–4.29) is tabulated too: does the drill still reach the wall?

# %%
sets = {
    "Table 4.1": (
        thesis.value("T4.1-alpha"),
        thesis.value("T4.1-k") * 1e3,
        thesis.value("T4.1-wn"),
        THESIS_DRILL.diameter / 2,
    )
}
sets.update(
    {
        f"{s}, {m}": (c4[s][m]["alpha"], c4[s][m]["k_N_per_m"], c4[s][m]["omega_n_rad_s"], sd[s].drill.diameter / 2)
        for s, m in cols
    }
)
F_max = thesis.value("T4.1-F", 1)
orbits, holes = {}, {}
print(
    f"{'parameters':<26s} {'F [N]':>5s} {'F/(k d)':>8s} {'max r/d':>8s} {'contact':>7s} {'lobes':>5s} "
    f"{'oversize [nm]':>13s} {'RON mz [nm]':>11s} {'lobe amp [nm]':>13s}"
)
for name, (a, k, wn, r_lip) in sets.items():
    for F in (orbit_force_N, F_max):
        p, res, m = fluted.orbit_hole(a, k, wn, r_lip, orbit_rpm, F, orbit_lambda, orbit_revs)
        holes[f"{name} | F = {F:g} N"] = m
        if F == orbit_force_N:
            orbits[name] = (p, res)

        def nm(v):
            return f"{1e9 * v:13.4f}" if v is not None else f"{'-':>13s}"

        print(
            f"{(name if run.compare or name != 'Table 4.1' else 'thesis drill, T4.1'):<26s} {F:5.2f} {m['f0']:8.5f} "
            f"{m['max_r']:8.4f} {m['contact_fraction']:7.4f} {str(m['lobes']):>5s} {nm(m['oversize_m'])} "
            f"{nm(m['ron_mz_m'])[2:]} {nm(m['lobe_amplitude_m'])}"
        )
rec.set("orbit_holes", holes)

# %%
fig, axs = plotting.figure(
    "B10.5",
    note=f"N = {orbit_rpm:g} rpm, F = {orbit_force_N:g} N, lambda = {orbit_lambda:g}",
    ncols=2,
    figsize=(11.5, 5.0),
)
for name, (p, res) in orbits.items():
    col = "0.3" if name == "Table 4.1" else f"C{names.index(name.split(',')[0])}"
    ls = "-" if name == "Table 4.1" or "single" in name else "--"
    shown = name if run.compare or name != "Table 4.1" else "thesis drill, Table 4.1"
    axs[0].plot(res.x * p.delta / MM * 1e3, res.y * p.delta / MM * 1e3, ls, color=col, lw=0.9, label=shown)
    if orbit.revolutions(res):
        prof = orbit.hole_profile(res, *orbit.revolutions(res)[-1], radius=sets[name][3])
        axs[1].plot(np.degrees(prof.theta), prof.deviation * 1e9, ls, color=col, lw=0.9, label=shown)
axs[0].set_aspect("equal")
axs[0].set_xlabel("X [um]")
axs[0].set_ylabel("Y [um]")
axs[0].legend(fontsize=7)
axs[1].set_yscale("symlog", linthresh=0.1)
axs[1].set_xlabel("polar angle [deg]")
axs[1].set_ylabel("hole radius - D/2 [nm] (last revolution)")
plotting.save(fig)

# %% [markdown]
# ## Regime boundaries along the speed axis (`drillcore.regimes`)
# The speed claims of section 4.6.6 rest on where the drill leaves the hole and where it stops touching the
# wall. `fluted.speed_regimes` classifies each parameter set above at 16 speeds from 100 to 25000 rpm (F = 1 N,
# λ = 1: the speed sweep of figs 4.62–4.96) and bisects every change of contact class five times
# (`regimes.sweep`): the friction-driven unbounded window and the last speed with wall contact, each to the
# resolution printed. The full maps over speed × force, λ, clearance and friction are chapter 9's.

# %%
speeds = np.geomspace(100.0, 25000.0, 16)
regime_sets = {
    name: fluted.speed_regimes(
        orbit.OrbitParams(alpha=a, k=k, omega_n=wn, force=1.0), speeds, boundary_steps=5, radius=r_lip
    )
    for name, (a, k, wn, r_lip) in sets.items()
}
print(f"{'parameters':<26s} {'unbounded window(s) [rpm]':>30s} {'last contact [rpm]':>19s} {'resolution':>11s}")
for name, g in regime_sets.items():
    win = ", ".join(f"{lo_:.0f}-{hi_:.0f}" for lo_, hi_ in g.unbounded) or "none"
    shown = name if run.compare or name != "Table 4.1" else "thesis drill, T4.1"
    last = "never" if math.isnan(g.last_contact_rpm) else f"{g.last_contact_rpm:.0f}"
    print(f"{shown:<26s} {win:>30s} {last:>19s} {g.resolution_rpm:11.0f}")
rec.set(
    "speed_regimes",
    {
        n: {"unbounded_rpm": [list(w) for w in g.unbounded], "last_contact_rpm": g.last_contact_rpm}
        for n, g in regime_sets.items()
    },
)

# %% [markdown]
# ## Which thesis claims survive
# Each claim with the thesis's parameters (Table 4.1, the strip) and on the real section (every flute form and
# model above), the speed claims read off the regime boundaries just computed.

# %%
real = [f"{s}, {m}" for s, m in cols if s != "strip"]
at = {F: {n: holes[f"{n} | F = {F:g} N"] for n in sets} for F in (orbit_force_N, F_max)}
amp = [at[orbit_force_N][n]["lobe_amplitude_m"] / at[orbit_force_N]["Table 4.1"]["lobe_amplitude_m"] for n in real]
ratios_kt = [r.ratio for r in main.rows] + [r.ratio for r in lo.rows]
kt_strip_all = [
    torsion.strip_torsional_stiffness(THESIS_DRILL.replace(length=L13 * MM), nu, m) / torsion.measured_kt(13.0)
    for m in fluted.PRETWIST_MODELS
]
claims = {  # claim: (holds with Table 4.1 / the strip, real-section cases where it holds)
    "three-lobed hole at the fig 4.6 case (sections 4.6.1, 4.6.4)": (
        at[orbit_force_N]["Table 4.1"]["lobes"] == 3,
        sum(at[orbit_force_N][n]["lobes"] == 3 for n in real),
    ),
    f"the drill reaches the wall at F = {F_max:g} N (end of the figs 4.6-4.29 sweep)": (
        at[F_max]["Table 4.1"]["contact_fraction"] > 0,
        sum(at[F_max][n]["contact_fraction"] > 0 for n in real),
    ),
    "an unbounded (whirl) window near 7000-9000 rpm at F = 1 N (our chapter 4, section 4.6.6)": (
        any(lo_ < 9000 and hi_ > 7000 for lo_, hi_ in regime_sets["Table 4.1"].unbounded),
        sum(any(lo_ < 9000 and hi_ > 7000 for lo_, hi_ in regime_sets[n].unbounded) for n in real),
    ),
    "no wall contact at 18000 rpm and above (section 4.6.6.3)": (
        not regime_sets["Table 4.1"].last_contact_rpm >= 18000,
        sum(not regime_sets[n].last_contact_rpm >= 18000 for n in real),
    ),
    "K_d = 37.1 N/mm within 10 % (eq 4.43)": (
        True,
        sum(abs(c4[s][m]["Kd_N_per_m"] / 37145.7 - 1) < 0.1 for s, m in cols if s != "strip"),
    ),
    "alpha = 200 within 10 % (Table 4.1)": (
        True,
        sum(abs(c4[s][m]["alpha"] / 200.0 - 1) < 0.1 for s, m in cols if s != "strip"),
    ),
    "(implied) the bending section explains the measured K_t (0.5-2)": (
        min(kt_strip_all) > 0.5 and max(kt_strip_all) < 2,
        sum(0.5 < x < 2.0 for x in ratios_kt),
    ),
}
print(f"lobe amplitude of the fig 4.6 hole on the real section / Table 4.1's: {min(amp):.4f}-{max(amp):.4f}")
print(
    f"predicted / measured K_t, four drills, both flutes, pre-twist bracket: {min(ratios_kt):.3f}-{max(ratios_kt):.3f}; "
    f"the 13 mm strip: {min(kt_strip_all):.3f} (G J/L) to {max(kt_strip_all):.3f} (small-twist)"
)
if run.compare:
    print(f"{'claim':<88s} {'Table 4.1 / strip':>17s} {'real section':>13s}")
    for c, (t, r) in claims.items():
        n = len(real) if "K_t" not in c else len(ratios_kt)
        print(f"{c:<88s} {str(t):>17s} {f'{r} of {n}':>13s}")
    rec.set("claims", {c: {"thesis_parameters": t, "real_section_cases": int(r)} for c, (t, r) in claims.items()})
else:
    print("claim verdicts: evaluated only at the thesis's parameters (" + run.differs_text() + ")")
rec.set("lobe_amplitude_ratio", [min(amp), max(amp)])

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
# * **Not redone here:** the regime boundaries (no regime-map module in drillcore yet).

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
