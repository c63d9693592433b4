# %% [markdown]
# # Chapter 5 — Torsional stiffness of twist drills: the test data
#
# Chapter 5 of Kadam, *Static and Dynamic Analysis of Twist Drills Subjected to Cutting Loads*, reports
# torsion tests of four drills (D = 10.5, 11.0, 12.0, 13.0 mm), each twisted in the cutting direction and in the
# opposite direction on a dead-weight fixture (section 5.2). The thesis publishes **only the slope** of each
# torque–twist plot, in Nm/deg (eqs 5.1–5.4); the raw readings are not given. The 13 mm, cutting-direction value
# is the K_t of chapters 4 and 6.
#
# This notebook
# 1. converts the eight slopes to Nm/rad and recomputes the cutting/opposite differences on stated bases
#    (checked against the text's numbers);
# 2. redraws figures 5.5–5.12 as **reconstructions**: the straight torque–twist line of each reported slope over a
#    stated torque range — not the measured points, which are not published;
# 3. goes beyond the thesis: how K_t scales with the diameter (K_t ~ D^n, with its uncertainty, against the D⁴ of
#    geometrically similar sections), and what torsional stiffness the 13 × 2 mm strip idealisation of chapters 2–4
#    implies (rectangular torsion constant, with and without the stiffening of a pre-twisted strip) against the
#    measured 326.5 Nm/rad.
#
# **Not reproduced** (catalogued as external): the photographs 5.1–5.4 (the UTM test, the fixture's parts, the
# set-up, the tested drills) — nothing to compute — and figure 5.13, the UTM torque–twist plot of a 12.7 mm drill,
# for which the thesis reports neither readings nor a slope, so there is no line to reconstruct.
#
# All physics lives in `drillcore.torsion`. Run headless with other parameters, e.g.
# `papermill -k python3 notebooks/ch05_torsion_tests.ipynb out.ipynb -p torque_max_Nm 20 -p web_mm 2.5`;
# thesis comparisons apply only at the thesis's own values. **Your own drill** (`-p diameter_mm 10 -p web_mm 1.5
# ...`): the measured data and their figures stay those of the four tested drills; the notebook adds your drill's
# K_t — given (`kt_Nm_per_rad`), measured when D is a tested diameter, else the chapter-5 fit K_t = c Dⁿ at its D
# (`torsion.drill_torsional_stiffness`, the K_t chapters 4, 6 and 8 use) — and compares its strip idealisation
# with that K_t.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
# Reconstructed torque-twist lines (figures 5.5-5.12)
torque_max_Nm = 10.0  # torque range drawn: 0 .. this (the order of a 13 mm drill's cutting torque, ch. 6)
difference_base = "cutting"  # base of the cutting/opposite difference: cutting, opposite or mean
# The strip idealisation of chapters 2-4 (beyond-the-thesis comparison)
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P
diameter_mm = 13.0  # drill diameter D (the strip's width)
web_mm = 2.0  # strip thickness b
E_GPa = 210.0  # Young's modulus
kt_Nm_per_rad = None  # your drill's K_t; None: measured at a tested diameter, else the chapter-5 fit c D^n
nu = 0.3  # Poisson's ratio of tool steel (shear modulus G: E / 2(1 + nu))
confidence = 0.95  # confidence level of the K_t ~ D^n exponent

# %%
from drillcore import runs

run = runs.start("ch05_torsion_tests", globals())  # checks every parameter above; prints where this run writes

# %%
import math
import re

import matplotlib
import numpy as np

from drillcore import plotting, report, thesis, torsion
from drillcore.params import GPA, MM

plotting.use_style()

drill = run.drill()
rec = report.Record(run.stem, run=run)
torque_max = float(torque_max_Nm)
# your drill's K_t (given, measured at a tested diameter, or the chapter-5 fit at its D); at the thesis's
# parameters the measured 13 mm, cutting direction (eq 5.4)
own = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)
own_drill = any(name in runs.DRILL_PARAMETERS for name, _, _ in run.differs)  # the drill is not the thesis's
print(drill.describe())
print(f"G = E / 2(1 + nu) = {torsion.shear_modulus(drill.E, nu) / GPA:.2f} GPa (nu = {nu:.2f})")
print(f"this run's drill: {own.note}")


def stated(number_id):
    """The numbers the thesis states in a numbers.tsv remark (e.g. 'difference stated +2.76 %')."""
    return [float(v) for v in re.findall(r"[-+]?\d*\.?\d+", thesis.numbers()[number_id]["remark"])]


# %% [markdown]
# ## Section 5.2 — the eight measured stiffnesses (eqs 5.1–5.4)
# K_t = slope × 180/π. The slopes are the measured data (the inputs); the Nm/rad values are checked against the
# thesis's, which it prints to six figures. Eq 4.42 quotes the same 13 mm slope as 326.529 Nm/rad where eq 5.4 has
# 326.540: the conversion gives 326.540, so 4.42 is a slip (logged).

# %%
print(f"{'D [mm]':>6s} {'direction':>9s} {'slope [Nm/deg]':>15s} {'K_t [Nm/rad]':>13s}  eq")
for t in torsion.TORSION_TESTS:
    print(f"{t.diameter_mm:6.1f} {t.direction:>9s} {t.slope_Nm_per_deg:15.4f} {t.stiffness:13.4f}  {t.equation}")
rec.set("stiffness_Nm_rad", {f"{t.diameter_mm:g}mm_{t.direction}": t.stiffness for t in torsion.TORSION_TESTS})
for t in torsion.TORSION_TESTS:
    assert t.slope_Nm_per_deg == thesis.value(t.number_id, 0)  # the table is the thesis's data
    rec.check(
        t.number_id,
        t.stiffness,
        5e-6,
        ref=thesis.value(t.number_id, 1),
        number_id=t.number_id,
        label=f"{t.number_id}  K_t, {t.diameter_mm:g} mm, {t.direction}",
        unit="Nm/rad",
        digits=6,
    )
kt13 = torsion.measured_kt(13.0, "cutting")
_ = rec.check(
    "4.42",
    kt13,
    5e-6,
    ref=thesis.value("4.42", 1),
    number_id="4.42",
    label="4.42  K_t of ch. 4 (same slope 5.6992)",
    unit="Nm/rad",
    digits=6,
)

# %% [markdown]
# ### The cutting/opposite differences
# The text gives +2.76, +0.61, +0.67 and −2.14 % for the four drills, and sums up "+2.67 % to −2.14 %". We compute
# (K_opposite − K_cutting)/K_base on three bases. The cutting-direction base reproduces the first three to the
# two decimals printed; for the 13 mm drill every base gives −2.02 to −2.06 %, not −2.14 %, and the summary's
# +2.67 % is the 10.5 mm drill's +2.76 % with two digits transposed (the nearest computed value, 2.68 % on the
# opposite-direction base, still rounds differently). Tolerance of each check: half a unit of the last printed
# digit.

# %%
diams = sorted({t.diameter_mm for t in torsion.TORSION_TESTS})
kc = np.array([torsion.measured_kt(d, "cutting") for d in diams])
ko = np.array([torsion.measured_kt(d, "opposite") for d in diams])
diffs = {b: torsion.direction_difference(kc, ko, b) for b in torsion.DIFFERENCE_BASES}
print(f"{'D [mm]':>6s} " + " ".join(f"{'base ' + b:>14s}" for b in torsion.DIFFERENCE_BASES) + "   thesis")
for i, d in enumerate(diams):
    nid = torsion.measured_test(d, "opposite").number_id
    print(
        f"{d:6.1f} "
        + " ".join(f"{diffs[b][i]:+13.3f}%" for b in torsion.DIFFERENCE_BASES)
        + f"   {stated(nid)[0]:+.2f}%"
    )
rec.set("difference_percent", {b: dict(zip([f"{d:g}mm" for d in diams], v.tolist())) for b, v in diffs.items()})
ours = diffs[difference_base]
for i, d in enumerate(diams):
    nid = torsion.measured_test(d, "opposite").number_id
    ref = stated(nid)[0]
    rec.check(
        f"{nid}-difference",
        ours[i],
        0.005 / abs(ref),
        ref=ref,
        number_id=nid,
        label=f"difference {d:g} mm [%], {difference_base} base",
        unit="%",
        applies=difference_base == "cutting",
        digits=4,
    )
summary = stated("5.4b")[1:]
rec.check(
    "5.4b-summary-high",
    ours.max(),
    0.005 / abs(summary[0]),
    ref=summary[0],
    number_id="5.4b",
    label="summary range, upper end [%]",
    unit="%",
    applies=difference_base == "cutting",
    digits=4,
)
rec.check(
    "5.4b-summary-low",
    ours.min(),
    0.005 / abs(summary[1]),
    ref=summary[1],
    number_id="5.4b",
    label="summary range, lower end [%]",
    unit="%",
    applies=difference_base == "cutting",
    digits=4,
)
spread = max(np.max(np.abs(v)) for v in diffs.values())
print(f"largest |difference| on any base: {spread:.2f} % — the symmetry conclusion of section 5.2 holds")

# %% [markdown]
# ## Figures 5.5–5.12 — Plot of Torque v/s Twist Angle (reconstructions)
# Each figure is the straight line T = slope × θ of the reported slope over 0–`torque_max_Nm` Nm (stated range;
# the thesis does not give the range it loaded the drills over). Twist in degrees, as the slopes are given. The
# other direction's line of the same drill is drawn thin for comparison. **These are reconstructions from the
# slopes, not the measured readings**, and each figure says so.

# %%
fig_numbers = {
    (10.5, "cutting"): "5.5",
    (10.5, "opposite"): "5.6",
    (11.0, "cutting"): "5.7",
    (11.0, "opposite"): "5.8",
    (12.0, "cutting"): "5.9",
    (12.0, "opposite"): "5.10",
    (13.0, "cutting"): "5.11",
    (13.0, "opposite"): "5.12",
}
T_line = np.linspace(0.0, torque_max, 51)
for (d, direction), number in fig_numbers.items():
    t = torsion.measured_test(d, direction)
    other = torsion.measured_test(d, "opposite" if direction == "cutting" else "cutting")
    fig, ax = plotting.figure(number, note="RECONSTRUCTION from the reported slope (raw readings not published)")
    ax.plot(
        T_line / t.slope_Nm_per_deg,
        T_line,
        color="tab:blue",
        label=f"{direction} direction: {t.slope_Nm_per_deg:.4f} Nm/deg = {t.stiffness:.3f} Nm/rad",
    )
    ax.plot(
        T_line / other.slope_Nm_per_deg,
        T_line,
        color="0.6",
        lw=0.8,
        ls="--",
        label=f"{other.direction} direction (for comparison): {other.slope_Nm_per_deg:.4f} Nm/deg",
    )
    ax.set_xlabel("twist angle θ [deg]")
    ax.set_ylabel("torque T [Nm]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.text(
        0.98,
        0.04,
        f"D = {d:.1f} mm, eq {t.equation}\nline over 0–{torque_max:g} Nm (stated range)",
        transform=ax.transAxes,
        ha="right",
        va="bottom",
        fontsize=8,
        color="0.3",
    )
    ax.legend(loc="upper left", fontsize=7.5)
    plotting.save(fig)
print(
    f"at {torque_max:g} Nm the 13 mm drill twists {torque_max / torsion.measured_test(13.0).slope_Nm_per_deg:.3f} deg "
    f"(cutting direction)"
)

# %% [markdown]
# ## Figure B5.1 — beyond the thesis: how K_t scales with the diameter
# Fit K_t = c Dⁿ by least squares in log–log. Two ways to count the data: all eight tests (n − 2 = 6 degrees of
# freedom), and one value per drill (the mean of its two directions, 2 degrees of freedom). The second is the honest
# uncertainty of the *diameter* effect: the two directions of one drill share its geometry, so they are not
# independent replicates of it. Geometrically similar sections of equal length would give n = 4 (K = G J/L,
# J ∝ D⁴). The tested lengths of the four drills are not stated; jobber drills' flute length grows with D, which
# pulls the expected exponent below 4 (K ∝ D⁴/L(D)).

# %%
D_all = np.array([t.diameter for t in torsion.TORSION_TESTS])
K_all = np.array([t.stiffness for t in torsion.TORSION_TESTS])
D_drill = np.array(diams) * MM
K_drill = 0.5 * (kc + ko)
fit8 = torsion.power_law_fit(D_all, K_all, confidence)
fit4 = torsion.power_law_fit(D_drill, K_drill, confidence)
for name, f in (("all eight tests", fit8), ("per drill (mean of directions)", fit4)):
    print(
        f"{name:<31s} n = {f.exponent:.3f} ± {f.exponent_se:.3f} (se), {100 * confidence:.0f} % interval "
        f"[{f.ci[0]:.2f}, {f.ci[1]:.2f}], dof {f.dof}, (n - 4)/se = {f.t_statistic(4.0):+.2f}, "
        f"log-residual sd {f.residual_std:.3f}"
    )
    key = "all" if f is fit8 else "per_drill"
    rec.set(
        f"fit_{key}",
        {
            "exponent": f.exponent,
            "se": f.exponent_se,
            "ci": list(f.ci),
            "dof": f.dof,
            "prefactor": f.prefactor,
            "t_vs_4": f.t_statistic(4.0),
        },
    )
print(
    "D^4 inside the per-drill interval:",
    fit4.ci[0] <= 4.0 <= fit4.ci[1],
    "| inside the eight-test interval:",
    fit8.ci[0] <= 4.0 <= fit8.ci[1],
)
gm, Km = math.exp(np.mean(np.log(D_drill))), math.exp(np.mean(np.log(K_drill)))
if own_drill:
    # your drill beside the measured four (the figure below stays the measured drills)
    D_own = drill.diameter
    pred = float(fit4.predict(D_own))
    band = sorted(Km * (D_own / gm) ** n for n in fit4.ci)
    inside = D_drill.min() <= D_own <= D_drill.max()
    print(
        f"your drill, D = {diameter_mm:g} mm: the per-drill fit predicts K_t = {pred:.2f} Nm/rad (exponent at the ends "
        f"of its {100 * confidence:.0f} % interval: {band[0]:.2f}-{band[1]:.2f} Nm/rad), "
        f"{'within' if inside else 'an EXTRAPOLATION beyond'} the tested {D_drill.min() / MM:g}-{D_drill.max() / MM:g} mm"
    )
    print(f"the K_t this run (and chapters 4, 6, 8) uses for it: {own.note}")
    rec.set(
        "drill_kt",
        {
            "diameter_mm": diameter_mm,
            "kt_Nm_per_rad": own.kt,
            "source": own.source,
            "note": own.note,
            "fit_per_drill_Nm_per_rad": pred,
            "fit_per_drill_band_Nm_per_rad": band,
        },
    )

fig, ax = plotting.figure(
    "B5.1",
    note=f"n = {fit4.exponent:.2f}, {100 * confidence:.0f} % interval [{fit4.ci[0]:.2f}, {fit4.ci[1]:.2f}] (per drill)",
)
Dg = np.linspace(10.0, 13.5, 100) * MM
ax.loglog(D_drill / MM, kc, "v", color="tab:blue", label="cutting direction (measured slope)")
ax.loglog(D_drill / MM, ko, "^", color="tab:orange", label="opposite direction")
ax.loglog(Dg / MM, fit4.predict(Dg), color="k", label=f"fit K = c Dⁿ, n = {fit4.exponent:.2f}")
for i, lim in enumerate(fit4.ci):
    ax.loglog(
        Dg / MM,
        Km * (Dg / gm) ** lim,
        ":",
        color="0.5",
        lw=0.8,
        label=f"exponent at the ends of its {100 * confidence:.0f} % interval" if i == 0 else None,
    )
ax.loglog(Dg / MM, Km * (Dg / gm) ** 4, "--", color="tab:red", label="D⁴ (similar sections, equal length)")
ax.set_xlabel("drill diameter D [mm]")
ax.set_ylabel("torsional stiffness K_t [Nm/rad]")
for axis, ticks in ((ax.xaxis, [10.5, 11, 12, 13]), (ax.yaxis, [100, 150, 200, 250, 300, 400])):
    axis.set_major_locator(matplotlib.ticker.FixedLocator(ticks))
    axis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
ax.legend(loc="upper left", fontsize=7.5)
plotting.save(fig)

# %% [markdown]
# ## Figure B5.2 — beyond the thesis: the torsional stiffness the strip idealisation implies
# Chapters 2–4 model the drill as a 13 × 2 mm strip twisted with pitch P. Its Saint-Venant torsional stiffness is
# G J/L with the rectangular torsion constant J (exact series; Roark's formula as a second route). A pre-twisted
# strip is stiffer in torsion: twisting it stretches the helical outer fibres (Rosen 1983, Krenk 1983), adding
# E β² (I₄ − I_p²/A) to G J when the end is free to shorten, as on the test fixture. That term is leading order in
# β r, and β R = 0.73 at the rim of this drill, so the "helical-fibre" variant (fibre strains and stresses taken
# along the helix, weights cos⁴ψ) indicates how much it may overstate — our own uncited heuristic, not a published
# result. A solid round bar of the drill's diameter bounds from above. **Assumption:** the twisted span of the test
# is the fluted length L = `length_mm` (96 mm); the thesis does not state the span between the fixture's grips, and
# every stiffness here scales as 1/L. At another drill (the parameters cell) the strip is that drill's, and the
# reference is its K_t as `torsion.drill_torsional_stiffness` gives it (printed above: given, measured at a tested
# diameter, or the chapter-5 fit), not the 13 mm measurement.

# %%
G = torsion.shear_modulus(drill.E, nu)
J_series = torsion.rect_torsion_constant(drill.diameter, drill.web)
J_roark = torsion.rect_torsion_constant_roark(drill.diameter, drill.web)
print(
    f"torsion constant of the {drill.diameter / MM:g} x {drill.web / MM:g} mm rectangle: series {J_series:.5e} m^4, "
    f"Roark {J_roark:.5e} m^4 (relative difference {abs(J_roark - J_series) / J_series:.1e}); "
    f"thin-strip D b^3/3 = {drill.diameter * drill.web**3 / 3:.5e} m^4"
)
assert abs(J_roark - J_series) <= 2e-3 * J_series
k_models = {
    "strip, Saint-Venant G J/L": torsion.strip_torsional_stiffness(drill, nu, "none"),
    "strip + pre-twist (helical fibre)": torsion.strip_torsional_stiffness(drill, nu, "helical-fibre"),
    "strip + pre-twist (small twist)": torsion.strip_torsional_stiffness(drill, nu, "small-twist"),
    "solid round bar, D": torsion.solid_shaft_stiffness(drill, nu),
}
# the reference K_t: the measured one at the thesis drill (eq 5.4), else this drill's (given / measured / fit)
kt_ref = own.kt
if own.source == "measured":
    what, ref_row, ref_bar = (
        "measured",
        (f"measured, {diameter_mm:g} mm, cutting (eq {torsion.measured_test(diameter_mm).equation})"),
        f"measured (eq {torsion.measured_test(diameter_mm).equation})",
    )
elif own.source == "fit":
    what, ref_row, ref_bar = (
        "fitted",
        f"chapter-5 fit c D^n at {diameter_mm:g} mm",
        f"chapter-5 fit at D = {diameter_mm:g} mm",
    )
else:
    what, ref_row, ref_bar = "given", "given (kt_Nm_per_rad)", "given K_t"
b_eq = torsion.equivalent_strip_thickness(kt_ref, drill, nu)
print(f"{'model':<36s} {'K_t [Nm/rad]':>13s} {'/ ' + what:>11s}")
for name, k in k_models.items():
    print(f"{name:<36s} {k:13.3f} {k / kt_ref:11.4f}")
print(f"{ref_row:<36s} {kt_ref:13.3f} {1.0:11.4f}")
print(
    f"a straight D-wide strip needs b = {b_eq / MM:.3f} mm (not {drill.web / MM:g} mm) to match the {what} K_t; "
    f"the {what} K_t is {kt_ref / k_models['solid round bar, D']:.3f} of the solid bar's"
)
k_sv = k_models["strip, Saint-Venant G J/L"]
k_pt = max(k_models["strip + pre-twist (helical fibre)"], k_models["strip + pre-twist (small twist)"])
print(
    f"the strip's Saint-Venant stiffness is 1/{kt_ref / k_sv:.1f} of the {what} one; with the pre-twist stiffening "
    f"at most {k_pt / kt_ref:.2f} of it; the {what} K_t is a straight strip {b_eq / MM:.2f} mm thick, or "
    f"{100 * kt_ref / k_models['solid round bar, D']:.1f} % of a solid round bar"
)
rec.set("strip_stiffness_Nm_rad", k_models)
rec.set("equivalent_strip_thickness_mm", b_eq / MM)
rec.set(
    "measured_over_solid_bar", kt_ref / k_models["solid round bar, D"]
)  # the reference K_t (drill_kt at your drill)

fig, ax = plotting.figure(
    "B5.2",
    note=f"strip {drill.diameter / MM:g} x {drill.web / MM:g} mm, L = {drill.length / MM:g} mm, "
    f"P = {drill.pitch / MM:g} mm, G = {G / GPA:.1f} GPa",
)
names = list(k_models) + [ref_bar]
vals = list(k_models.values()) + [kt_ref]
colors = ["tab:blue", "tab:cyan", "tab:purple", "0.6", "tab:red"]
ax.barh(range(len(vals)), vals, color=colors)
for i, v in enumerate(vals):
    ax.text(v * 1.08, i, f"{v:.1f}", va="center", fontsize=8)
ax.set_xscale("log")
ax.set_yticks(range(len(vals)))
ax.set_yticklabels(names, fontsize=8)
ax.set_xlabel("torsional stiffness [Nm/rad]")
ax.set_xlim(10, 10000)
plotting.save(fig)

# %% [markdown]
# **What this says about the strip model.** The strip that chapters 2–4 use for bending is far too flexible
# in torsion: its Saint-Venant stiffness is a small fraction of the measured one, and even with the pre-twist
# stiffening it stays well below it (the ratios, the equivalent strip thickness and the fraction of a solid bar are
# printed above, at the parameters of this run). The real section's lands and thick flute walls carry the torque.
# (At another drill the comparison is with that drill's K_t, whose source is printed: a fitted K_t is a
# prediction from four drills, not a measurement.) The strip is a
# bending idealisation (its I_zz, I_yy are what chapter 2 needs); it must not be used for torsion, which is
# presumably why the thesis takes K_t from the test (eq 4.42) rather than from the model. Note also that the
# work stiffness of eq 4.6, K_w = K_t/r² − K_d, therefore mixes a measured torsional stiffness with a modelled
# lateral one.

# %% [markdown]
# ## Summary and results record

# %%
rec.summary()
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
