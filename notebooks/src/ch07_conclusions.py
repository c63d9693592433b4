# %% [markdown]
# # Chapter 7 — Conclusions, beside the evidence we computed
#
# Section 7.1 of Kadam, *Static and Dynamic Analysis of Twist Drills Subjected to Cutting Loads*, draws five
# conclusions (I–V). This notebook puts each one beside the numbers our chapter notebooks computed — read from
# their results records `build/results/<notebook>.json`, never typed in — and says where the evidence supports
# the conclusion and where it qualifies it. It ends with the reproduction scorecard: thesis figures written per
# chapter against the catalogue's count of reproducible figures, and numbers.tsv entries reproduced within
# their tolerance.
#
# `make figures` runs the notebooks in sorted order, so this one runs after chapters 1–6 (the beyond-the-thesis
# notebook ch08 runs after it and is not part of the thesis scorecard; its figures are in the gallery). If a
# chapter's results record is missing (its notebook has not run, or has not landed yet) the notebook says so
# and carries on.
#
# The bookkeeping (reading the records, comparing their parameters with the thesis's, each conclusion's evidence
# and verdict, the scorecard) is `drillcore.repro.conclusions`, unit-tested in `tests/test_conclusions.py`.
#
# The cells that read other notebooks' results are tagged `nbval-ignore-output`: their numbers are checked
# where they are computed (each chapter's own notebook, nbval and tests), and `tests/test_catalogue.py` checks
# the scorecard against the catalogue; comparing them again here would tie this notebook's stored output to
# every other notebook's last digit.
#
# **Your run.** With `run_name` set (`-p run_name mydrill`) the notebook reads the records your chapter runs of that
# name wrote, `build/runs/<run_name>/results/` (and counts the figures in `build/runs/<run_name>/figures/`), and
# writes its own record there. At the thesis's parameters a verdict is on the thesis's conclusion; on a record at
# other parameters (another drill, another load) the same test is made on that evidence and the verdict says so
# ("verdict: for this run's drill (diameter_mm 10 ...)"): whether the conclusion holds for your drill. Conclusion IV
# is about the four drills measured in chapter 5, whatever the run.

# %% tags=["parameters"]
run_name = ""  # your run's name: read build/runs/<run_name>/results/ and write there (empty: the thesis run)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
results_path = ""  # folder of the results records (empty: the thesis run's build/results, or your run's)
figures_path = ""  # folder of the figures (empty: the thesis run's figures/, or your run's)

# %%
from drillcore.repro import runs

run = runs.start("ch07_conclusions", globals())  # checks every parameter above; prints where this run writes

# %%
from drillcore.repro import conclusions, report

resdir, figdir = conclusions.result_dirs(run_name, results_path, figures_path)
rec = report.Record(run.stem, run=run)
if run_name and not results_path:
    print(f"reading the records of your run '{run_name}': {resdir}")
    for line in conclusions.run_status(resdir, run.stem):
        print(line)
elif results_path:
    print(f"reading the records in {resdir}")

# %% tags=["nbval-ignore-output"]
evidence = conclusions.Evidence.load(resdir)
print(evidence.chapter_table())

# %% [markdown]
# ## Conclusion I — static bending: stiffness depends on pitch and length
# > *Continuous static bending model was developed and static behavior analyzed to understand the influence of
# > fluted geometry on drill lateral stiffness. [...] Web thickness, length of fluted body of drill and rate of
# > twisting (helix angle or pitch) are crucial elements of design of the twist drill. Stiffness of the drill for
# > given drill cross-section depends on both pitch and length of drill.* (section 7.1, I)
#
# Evidence from chapter 2: the tip deflections reproduced, the spread of the end deflection over the phase for each
# pitch of figs 2.18–2.24, and the length dependence (figs 2.6 vs 2.12, and the characteristic curve of fig 2.27).

# %% tags=["nbval-ignore-output"]
print(conclusions.conclusion_i(evidence))

# %% [markdown]
# ## Conclusion II — natural frequencies and mode shapes
# > *Continuous model based on Euler-Bernoulli beam theory was developed and analyzed to locate first two natural
# > frequencies and respective mode shapes. Although the first natural frequency of the drill is quite higher as
# > compared to the spindle speed in common practice, [...] those seemingly higher speeds are reachable; whereas
# > the second natural frequency is too high to reach.* (section 7.1, II)
#
# Evidence from chapter 3: our f1 and f2 (with the mass per length the chapter chose), the first natural frequency
# as a spindle speed, and the thesis's 333 / 1950 Hz.

# %% tags=["nbval-ignore-output"]
print(conclusions.conclusion_ii(evidence))

# %% [markdown]
# ## Conclusion III — orbits in the clearance hole: lobed holes, wandering
# > *Discrete model for drill rotating in clearance hole is an approach closer to actual drilling process. [...]
# > Modulated forcing excitation is responsible for the lobed holes and rough surface finish; whereas speed in
# > combination with modulated forcing excitation is mainly responsible for straightness error caused by
# > wandering of drill center line and hole size variations along the length.* (section 7.1, III)
#
# Evidence from chapter 4: the derived parameters against sections 4.5.1–4.5.5 and Table 4.1, and the hole
# metrics of the sweeps (dominant lobe count, out-of-roundness, centre wander).

# %% tags=["nbval-ignore-output"]
print(conclusions.conclusion_iii(evidence))

# %% [markdown]
# ## Conclusion IV — torsional stiffness is the same in both directions
# > *Experimental investigation carried out for torsional stiffness of drill revealed that the twisted nature of
# > drill does not have any impact on the drill's torsional stiffness in clockwise and anticlockwise directions and
# > those are equal.* (section 7.1, IV)
#
# Evidence from chapter 5: the eight measured stiffnesses converted to Nm/rad, and the cutting / opposite
# differences recomputed from our converted values.

# %% tags=["nbval-ignore-output"]
print(conclusions.conclusion_iv(evidence))

# %% [markdown]
# ## Conclusion V — nonlinear torsional stiffness and bending-torsion coupling reduce the twist
# > *Discrete torsional vibration model is presented to represent the effect of the time dependent non-linearity of
# > torsional stiffness and bending-torsional coupling [...] Overall angular displacements are smaller because of
# > intermittent increase in torsional stiffness due to cutting resistance and reverse twisting of drill tip due to
# > the interaction of drill with work-piece.* (section 7.1, V)
#
# Evidence from chapter 6: the peak angular displacement with linear and nonlinear stiffness, and coupled against
# uncoupled — including whether the coupled displacement is smaller at every instant.

# %% tags=["nbval-ignore-output"]
print(conclusions.conclusion_v(evidence))

# %% [markdown]
# ## The reproduction scorecard
# Per thesis chapter: thesis figures written by its notebook against the catalogue's count of reproducible figures
# (computed, schematic redrawn from the model, reconstructed), the external figures catalogued with their reason,
# and the numbers.tsv entries by status. The full list is in REPRODUCTION.md; every figure is in
# `figures/index.html`.

# %% tags=["nbval-ignore-output"]
score = conclusions.scorecard(evidence, figdir)
print(score)
rec.set_all(score)
rec.set("conclusions", {c.number: c.verdict for c in (f(evidence) for f in conclusions.CONCLUSIONS)})

# %% [markdown]
# ## Results record

# %%
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
