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
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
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
from drillcore.repro import runs

run = runs.start("ch05_torsion_tests", globals())  # checks every parameter above; prints where this run writes

# %%
import re

from drillcore import torsion
from drillcore.params import GPA, MM
from drillcore.repro import plotting, report, thesis

plotting.use_style()

drill = run.drill()
rec = report.Record(run.stem, run=run)
# your drill's K_t (given, measured at a tested diameter, or the chapter-5 fit at its D); at the thesis's
# parameters the measured 13 mm, cutting direction (eq 5.4)
own = torsion.drill_torsional_stiffness(diameter_mm, kt_Nm_per_rad)
own_drill = run.own_drill  # a drill parameter differs from the thesis's
print(drill.describe())
print(f"G = E / 2(1 + nu) = {drill.G / GPA:z.2f} GPa (nu = {drill.material.nu:z.2f})")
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
print(torsion.tests_table())
rec.set("stiffness_Nm_rad", {f"{t.diameter_mm:zg}mm_{t.direction}": t.stiffness for t in torsion.TORSION_TESTS})
k_rad = {"unit": "Nm/rad", "digits": 6}
for t in torsion.TORSION_TESTS:
    assert t.slope_Nm_per_deg == thesis.value(t.number_id, 0)  # the table is the thesis's data
    label = f"{t.number_id}  K_t, {t.diameter_mm:zg} mm, {t.direction}"
    rec.check(
        t.number_id, t.stiffness, 5e-6, ref=thesis.value(t.number_id, 1), number_id=t.number_id, label=label, **k_rad
    )
kt13, label = torsion.measured_kt(13.0, "cutting"), "4.42  K_t of ch. 4 (same slope 5.6992)"
_ = rec.check("4.42", kt13, 5e-6, ref=thesis.value("4.42", 1), number_id="4.42", label=label, **k_rad)

# %% [markdown]
# ### The cutting/opposite differences
# The text gives +2.76, +0.61, +0.67 and −2.14 % for the four drills, and sums up "+2.67 % to −2.14 %". We compute
# (K_opposite − K_cutting)/K_base on three bases. The cutting-direction base reproduces the first three to the
# two decimals printed; for the 13 mm drill every base gives −2.02 to −2.06 %, not −2.14 %, and the summary's
# +2.67 % is the 10.5 mm drill's +2.76 % with two digits transposed (the nearest computed value, 2.68 % on the
# opposite-direction base, still rounds differently). Tolerance of each check: half a unit of the last printed
# digit.

# %%
diffs = torsion.direction_differences()
nids = diffs.number_ids()  # each drill's opposite-direction test, where the thesis states the difference
print(diffs.table([stated(nid)[0] for nid in nids]))
rec.set("difference_percent", diffs.to_record())
ours = diffs.percent(difference_base)
pct = {"unit": "%", "applies": difference_base == "cutting", "digits": 4}
for d, nid, value in zip(diffs.diameters_mm, nids, ours):
    ref, label = stated(nid)[0], f"difference {d:zg} mm [%], {difference_base} base"
    rec.check(f"{nid}-difference", value, 0.005 / abs(ref), ref=ref, number_id=nid, label=label, **pct)
for end, value, ref in zip(("upper", "lower"), (ours.max(), ours.min()), stated("5.4b")[1:]):
    key, label = f"5.4b-summary-{'high' if end == 'upper' else 'low'}", f"summary range, {end} end [%]"
    rec.check(key, value, 0.005 / abs(ref), ref=ref, number_id="5.4b", label=label, **pct)
print(f"largest |difference| on any base: {diffs.largest:z.2f} % — the symmetry conclusion of section 5.2 holds")

# %% [markdown]
# ## Figures 5.5–5.12 — Plot of Torque v/s Twist Angle (reconstructions)
# Each figure is the straight line T = slope × θ of the reported slope over 0–`torque_max_Nm` Nm (stated range;
# the thesis does not give the range it loaded the drills over). Twist in degrees, as the slopes are given. The
# other direction's line of the same drill is drawn thin for comparison. **These are reconstructions from the
# slopes, not the measured readings**, and each figure says so.

# %%
for t in torsion.TORSION_TESTS:
    fig, ax = plotting.figure(t.figure, note="RECONSTRUCTION from the reported slope (raw readings not published)")
    t.plot_torque_twist(ax, float(torque_max_Nm))
    plotting.save(fig)
twist13 = torque_max_Nm / torsion.measured_test(13.0).slope_Nm_per_deg
print(f"at {torque_max_Nm:zg} Nm the 13 mm drill twists {twist13:z.3f} deg (cutting direction)")

# %% [markdown]
# ## Figure B5.1 — beyond the thesis: how K_t scales with the diameter
# Fit K_t = c Dⁿ by least squares in log–log. Two ways to count the data: all eight tests (n − 2 = 6 degrees of
# freedom), and one value per drill (the mean of its two directions, 2 degrees of freedom). The second is the honest
# uncertainty of the *diameter* effect: the two directions of one drill share its geometry, so they are not
# independent replicates of it. Geometrically similar sections of equal length would give n = 4 (K = G J/L,
# J ∝ D⁴). The tested lengths of the four drills are not stated; jobber drills' flute length grows with D, which
# pulls the expected exponent below 4 (K ∝ D⁴/L(D)).

# %%
law = torsion.diameter_law(confidence)
print(law.table())
rec.set_all(law)  # fit_all, fit_per_drill
if own_drill:  # your drill beside the measured four (the figure below stays the measured drills)
    pred, band, inside = law.prediction(drill.diameter)
    print(
        f"your drill, D = {diameter_mm:zg} mm: the per-drill fit predicts K_t = {pred:z.2f} Nm/rad (exponent at the ends "
        f"of its {100 * confidence:z.0f} % interval: {band[0]:z.2f}-{band[1]:z.2f} Nm/rad), "
        f"{'within' if inside else 'an EXTRAPOLATION beyond'} the tested "
        f"{law.diameters.min() / MM:zg}-{law.diameters.max() / MM:zg} mm"
    )
    print(f"the K_t this run (and chapters 4, 6, 8) uses for it: {own.note}")
    fit = {"fit_per_drill_Nm_per_rad": pred, "fit_per_drill_band_Nm_per_rad": band}
    rec.set("drill_kt", {"diameter_mm": diameter_mm, **own.to_record(), **fit})
fig, ax = plotting.figure("B5.1", note=law.note())
law.plot(ax)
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
strip = torsion.strip_comparison(drill, own)  # beside this drill's K_t: measured (eq 5.4 here), fitted or given
assert abs(strip.J_roark - strip.J_series) <= 2e-3 * strip.J_series  # two routes to the torsion constant
print(strip.table())
rec.set_all(strip)  # strip_stiffness_Nm_rad, equivalent_strip_thickness_mm, ...
fig, ax = plotting.figure("B5.2", note=strip.note())
strip.plot(ax)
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
