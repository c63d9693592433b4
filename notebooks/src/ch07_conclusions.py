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
# The cells that read other notebooks' results are tagged `nbval-ignore-output`: their numbers are checked
# where they are computed (each chapter's own notebook, nbval and tests), and `tests/test_catalogue.py` checks
# the scorecard against the catalogue; comparing them again here would tie this notebook's stored output to
# every other notebook's last digit.
#
# **Your run.** With `run_name` set (`-p run_name mydrill`) the notebook reads the records your chapter runs of that
# name wrote, `build/runs/<run_name>/results/` (and counts the figures in `build/runs/<run_name>/figures/`), and
# writes its own record there. A conclusion of the thesis is evaluated only on evidence computed at the thesis's
# parameters: a record at other parameters (another drill, another load) has its numbers shown, but no verdict —
# whether a conclusion holds for your drill is yours to judge from them.

# %% tags=["parameters"]
run_name = ""  # your run's name: read build/runs/<run_name>/results/ and write there (empty: the thesis run)
results_path = ""  # folder of the results records (empty: the thesis run's build/results, or your run's)
figures_path = ""  # folder of the figures (empty: the thesis run's figures/, or your run's)

# %%
from drillcore import runs

run = runs.start("ch07_conclusions", globals())  # checks every parameter above; prints where this run writes

# %%
import json
import math
from pathlib import Path

import numpy as np

from drillcore import catalogue, report

if results_path:
    resdir = Path(results_path)
elif run_name:
    resdir = runs.runs_dir() / run_name / "results"
else:
    resdir = runs.thesis_results_dir()
if figures_path:
    figdir = Path(figures_path)
elif run_name:
    figdir = runs.runs_dir() / run_name / "figures"
else:
    figdir = runs.thesis_figures_dir()
rec = report.Record(run.stem, run=run)
THESIS_CHAPTERS = range(1, 7)
if run_name and not results_path:
    print(f"reading the records of your run '{run_name}': {resdir}")
    status_file = resdir.parent / "status.json"
    status = json.loads(status_file.read_text(encoding="utf-8")) if status_file.is_file() else {}
    for stem_, st in sorted(status.items()):
        if stem_ != run.stem:
            print(f"  {stem_:<28s} {st.get('state', '?')}" + (f" ({st['error']})" if st.get("error") else ""))
elif results_path:
    print(f"reading the records in {resdir}")

# %% tags=["nbval-ignore-output"]
results = catalogue.load_results(resdir)
rows = catalogue.number_rows(results)
by_id = {r.id: r for r in rows}
stems = {ch: catalogue.chapter_notebook(ch) for ch in THESIS_CHAPTERS}
print(f"{'chapter':<8s} {'notebook':<28s} results record")
missing = []
for ch, stem in stems.items():
    state = "present" if stem in results else ("missing (notebook not run)" if stem else "missing (no notebook yet)")
    if stem not in results:
        missing.append(ch)
    print(f"{ch:<8d} {stem or '-':<28s} {state}")
print("chapters without results:", ", ".join(map(str, missing)) if missing else "none")


def differs_from_thesis(rec_):
    """'diameter_mm 10 (thesis 13), ...' for a record made at other parameters than the thesis's; '' at the thesis's."""
    spec = runs.SPECS.get(rec_.get("notebook"), ())
    given = rec_.get("parameters", {})
    out = []
    for p in spec:
        if p.name == "run_name" or p.neutral or p.name not in given:
            continue
        v = given[p.name]
        same = (
            (v == p.default)
            if not isinstance(p.default, float)
            else (isinstance(v, (int, float)) and not isinstance(v, bool) and float(v) == p.default)
        )
        if not same:

            def show(x):
                return f"{x:g}" if isinstance(x, (int, float)) and not isinstance(x, bool) else repr(x)

            out.append(f"{p.name} {show(v)} (thesis {show(p.default)})")
    return ", ".join(out)


def record(ch):
    """The results record of chapter ``ch``'s notebook, or None (and say so). A record made at other parameters
    than the thesis's is returned too, and said to be so: its ``thesis_evidence`` is then False."""
    stem = stems.get(ch) or catalogue.chapter_notebook(ch)
    if stem in results:
        r = results[stem]
        other = differs_from_thesis(r)
        r["thesis_evidence"] = not other
        if other:
            print(
                f"  [chapter {ch}: this record is at other parameters than the thesis's ({other}): its numbers are "
                "shown, but the thesis's conclusion is not evaluated on them]"
            )
        return r
    print(f"  [chapter {ch}: no results record yet — its notebook has not run; evidence below is incomplete]")
    return None


def thesis_evidence(rec_):
    """True when ``rec_`` was computed at the thesis's parameters (a verdict on the thesis's conclusion applies)."""
    return rec_ is not None and rec_.get("thesis_evidence", True)


def not_evaluated(ch):
    print(f"verdict: not evaluated — the chapter-{ch} evidence is not at the thesis's parameters")


def value(rec_, key):
    """A value from a results record, or None."""
    return None if rec_ is None else rec_.get("values", {}).get(key)


def ours(number_id, index=0):
    """Our value of numbers.tsv entry ``number_id`` (the index-th check made against it), or None."""
    r = by_id.get(number_id)
    made = [c for c in (r.checks if r else []) if not c.skipped]
    return made[index].ours if len(made) > index else None


def status_line(ids):
    """One line: how many of these numbers.tsv entries are reproduced, and the others' status."""
    sts = [by_id[i].status for i in ids if i in by_id]
    counts = {s: sts.count(s) for s in catalogue.STATUSES if sts.count(s)}
    return ", ".join(f"{n} {s}" for s, n in counts.items()) or "none"


def scalars(rec_, words, limit=24):
    """(key path, value) of the record's scalar values, nested dicts flattened ('hole.F_0.2.lobes'), whose path
    contains one of ``words``; at most ``limit``, in sorted order."""
    if rec_ is None:
        return []
    out = []

    def walk(prefix, v):
        if isinstance(v, dict):
            for k in sorted(v, key=str):
                walk(f"{prefix}.{k}" if prefix else str(k), v[k])
        elif isinstance(v, (int, float, bool)) and any(w in prefix.lower() for w in words):
            out.append((prefix, v))

    walk("", rec_.get("values", {}))
    return out[:limit]


def show(items, unit_of=lambda k: ""):
    for k, v in items:
        txt = str(v) if isinstance(v, bool) else f"{v:.6g}"
        print(f"  {k:<44s} {txt}")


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
r2 = record(2)
print("chapter-2 numbers:", status_line([i for i in by_id if by_id[i].chapter == 2]))
tip, kd = value(r2, "tip_deflection_m"), value(r2, "lateral_stiffness_N_per_m")
if tip is not None:
    who = "the thesis drill" if thesis_evidence(r2) else "the run's drill"
    print(f"tip deflection of {who} at phase 0: {tip:.5e} m; lateral stiffness Kd = {kd / 1e3:.4f} N/mm")
ext = value(r2, "phase_extreme_deflections_m")
if isinstance(ext, dict) and ext:
    print(f"\n{'pitch P [mm]':>12s} {'largest |d| [um]':>17s} {'smallest |d| [um]':>18s} {'ratio':>7s}")
    big, small = [], []
    for p in sorted(ext, key=float):
        a, b = sorted(abs(v) for v in ext[p])[::-1]
        big.append(a)
        small.append(b)
        print(f"{float(p):12.0f} {a * 1e6:17.3f} {b * 1e6:18.3f} {a / b:7.3f}")
    print(
        f"over the pitches the largest deflection ranges {min(big) * 1e6:.3f}-{max(big) * 1e6:.3f} um and the "
        f"smallest {min(small) * 1e6:.3f}-{max(small) * 1e6:.3f} um: the pitch changes the stiffness by "
        f"{(max(big) / min(big) - 1) * 100:.1f} % (compliant orientation) and {(max(small) / min(small) - 1) * 100:.1f} % (stiff one)"
    )
d96, d112 = ours("fig2.6"), ours("fig2.12")
if d96 is not None and d112 is not None:
    print(
        f"\nlength: phase 0, L = 96 mm: {d96:.5e} m; L = 112 mm: {d112:.5e} m; ratio {d112 / d96:.4f} "
        f"(an untwisted beam scales as L^3: {(112 / 96) ** 3:.4f})"
    )
mono = value(r2, "characteristic_monotonic")
if isinstance(mono, dict):
    print(
        "end deflection at the characteristic phase strictly increasing with length:",
        ", ".join(f"{k} reading: {'yes' if v else 'no'}" for k, v in sorted(mono.items())),
    )
    if not thesis_evidence(r2):
        not_evaluated(2)
    elif mono.get("physical") and not mono.get("thesis"):
        print(
            "verdict: SUPPORTED that stiffness depends on pitch and length; QUALIFIED on length: with the load fixed to "
            "the lips (physical reading) a shorter drill is always stiffer — the 'critical lengths' of section 2.6 "
            "come from the thesis's reading of the characteristic phase (discrepancies/ch02.md)"
        )
elif r2 is not None:
    print(
        "verdict: SUPPORTED on pitch; the length evidence is not recorded"
        if thesis_evidence(r2)
        else "verdict: not evaluated — the chapter-2 evidence is not at the thesis's parameters"
    )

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
r3 = record(3)
print("chapter-3 numbers:", status_line(["3.3a", "3.3b"]))
f1, f2 = value(r3, "f1_Hz"), value(r3, "f2_Hz")
if f1 is not None and f2 is not None:
    L3, m3 = value(r3, "length_mm"), value(r3, "mass_per_length_kg_m")
    print(
        f"ours (L = {L3:.0f} mm, m = {m3:.4f} kg/m, {value(r3, 'mass_source')}): f1 = {f1:.2f} Hz, "
        f"f2 = {f2:.2f} Hz, f2/f1 = {f2 / f1:.4f}"
    )
    c4 = value(r3, "chapter4") or {}
    if c4:
        print(
            f"the chapter-4 drill (L = {c4['length_mm']:.0f} mm): f1 = {c4['f1_Hz']:.2f} Hz, "
            f"omega_n = {c4['omega_n_rad_s']:.2f} rad/s"
        )
    f1_run = c4.get("f1_Hz", f1)
    print(
        f"f1 as a spindle speed: {60 * f1_run:.0f} rpm for a once-per-revolution force. The lobed force of chapter 4, "
        f"(1 - lambda sin 3wt) e^(iwt) (eqs 4.18, 4.19), also has components at +4w and -2w, which meet f1 at "
        f"{60 * f1_run / 4:.0f} rpm and {60 * f1_run / 2:.0f} rpm"
    )
    print(f"f2 as a spindle speed: {60 * f2:.0f} rpm (4x component: {60 * f2 / 4:.0f} rpm)")
    spindle = 40000.0  # rpm, upper end of common high-speed machining spindles (our assumption)
    if not thesis_evidence(r3):
        not_evaluated(3)
    else:
        print(
            f"verdict: {'SUPPORTED' if 60 * f1_run < spindle < 60 * f2 / 4 else 'QUALIFIED'} — f1 ({60 * f1_run:.0f} rpm) "
            f"{'is' if 60 * f1_run < spindle else 'is not'} within reach of a high-speed spindle (up to ~{spindle:.0f} rpm) "
            f"and its 4x resonance ({60 * f1_run / 4:.0f} rpm) is an ordinary drilling speed; f2 "
            f"{'is out of reach even for the 4x component' if 60 * f2 / 4 > spindle else 'is reachable by the 4x component'}"
        )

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
r4 = record(4)
print("chapter-4 numbers:", status_line([i for i in by_id if by_id[i].chapter == 4]))
for nid in ("4.43", "4.44", "4.45", "4.46", "4.47"):
    r = by_id[nid]
    v = ours(nid)
    print(f"  {nid:<6s} {r.quantity:<58s} ours {'-' if v is None else f'{v:.6g}':>12s}  {r.status}")
show(scalars(r4, ["lobe", "round", "wander", "offset", "bounded"], limit=40))

# %% [markdown]
# ## Conclusion IV — torsional stiffness is the same in both directions
# > *Experimental investigation carried out for torsional stiffness of drill revealed that the twisted nature of
# > drill does not have any impact on the drill's torsional stiffness in clockwise and anticlockwise directions and
# > those are equal.* (section 7.1, IV)
#
# Evidence from chapter 5: the eight measured stiffnesses converted to Nm/rad, and the cutting / opposite
# differences recomputed from our converted values.

# %% tags=["nbval-ignore-output"]
r5 = record(5)
print("chapter-5 numbers:", status_line([i for i in by_id if by_id[i].chapter == 5]))
diffs = []
kt = value(r5, "stiffness_Nm_rad") or {}
print(f"{'drill':>6s} {'Kt cutting':>12s} {'Kt opposite':>12s} {'(opp-cut)/cut':>14s}   [Nm/rad]")
for n, D in ((1, "10.5"), (2, "11.0"), (3, "12.0"), (4, "13.0")):
    key = f"{float(D):g}mm"
    a = kt.get(f"{key}_cutting", ours(f"5.{n}a"))
    b = kt.get(f"{key}_opposite", ours(f"5.{n}b"))
    if a is None or b is None:
        print(f"{D:>6s} {'-':>12s} {'-':>12s} {'-':>14s}")
        continue
    diffs.append((b - a) / a)
    print(f"{D:>6s} {a:12.3f} {b:12.3f} {100 * diffs[-1]:+13.2f}%")
if diffs:
    print(
        f"differences {100 * min(diffs):+.2f} % to {100 * max(diffs):+.2f} %, mean {100 * np.mean(diffs):+.2f} %, "
        f"spread (std) {100 * np.std(diffs, ddof=1) if len(diffs) > 1 else math.nan:.2f} %"
    )
    same_sign = all(d > 0 for d in diffs) or all(d < 0 for d in diffs)
    if r5 is not None and not thesis_evidence(r5):
        print(
            "(the eight stiffnesses are the measured data of the four tested drills, the same in every run: the "
            "verdict is about those drills, not about the drill of this run)"
        )
    print(
        f"verdict: QUALIFIED — the two directions agree within {100 * max(abs(d) for d in diffs):.2f} %"
        f"{', always the same sign' if same_sign else ', with no consistent sign'}; 'equal' is the reading within "
        "this scatter (one test per direction, no repeatability reported), not a measured equality"
    )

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
r6 = record(6)
print("chapter-6 numbers:", status_line([i for i in by_id if by_id[i].chapter == 6]))
claims = value(r6, "section_6_4") or {}
if claims:
    print(f"{'torque':>6s} {'stiffness':>10s} {'max theta [mrad]':>17s} {'peak reduction':>15s} {'quasi-static':>13s}")
    for k in sorted(claims):
        c = claims[k]
        typ, model = k.split("_", 1)
        print(
            f"{typ:>6s} {model:>10s} {c['max_mrad']:17.3f} {100 * c['peak_suppression']:14.2f}% "
            f"{100 * c['peak_suppression_quasi_static']:12.2f}%"
        )
coupling = value(r6, "coupling") or {}
if coupling:
    print(
        f"\n{'figure':>6s} {'N [rpm]':>8s} {'F [N]':>6s} {'lambda':>6s} {'coupled < uncoupled at every instant':>37s} "
        f"{'mean shift':>11s} {'largest shift [mrad]':>21s}"
    )
    for fig_ in sorted(coupling, key=lambda n: [int(t) for t in n.split(".")]):
        c = coupling[fig_]
        print(
            f"{fig_:>6s} {c['rpm']:8.0f} {c['force_N']:6.2f} {c['lam_orbit']:6.1f} {str(c['always_smaller']):>37s} "
            f"{100 * c['mean_shift_relative']:10.2f}% {-c['diff_min_mrad']:21.3f}"
        )
if (claims or coupling) and not thesis_evidence(r6):
    not_evaluated(6)
elif claims and coupling:
    cuts = [c["peak_suppression"] for k, c in claims.items() if not k.endswith("_linear")]
    always = all(c["always_smaller"] for c in coupling.values())
    print(
        f"verdict: {'SUPPORTED' if always and min(cuts) > 0 else 'QUALIFIED'} — the nonlinear stiffness lowers the peak "
        f"twist by {100 * min(cuts):.1f}-{100 * max(cuts):.1f} % and the coupled twist is "
        f"{'below the uncoupled at every instant' if always else 'not always below the uncoupled'}; both follow from the "
        "quasi-static balance T(1 - lambda sin wt)/K_s(t) with theta_c = S/R >= 0, so they hold by construction "
        "(discrepancies/ch06.md)"
    )

# %% [markdown]
# ## The reproduction scorecard
# Per thesis chapter: thesis figures written by its notebook against the catalogue's count of reproducible figures
# (computed, schematic redrawn from the model, reconstructed), the external figures catalogued with their reason,
# and the numbers.tsv entries by status. The full list is in REPRODUCTION.md; every figure is in
# `figures/index.html`.

# %% tags=["nbval-ignore-output"]
score = [s for s in catalogue.scorecard(results, figdir) if s.chapter in THESIS_CHAPTERS]
head = (
    f"{'ch':>2s} {'figures':>9s} {'external':>8s} {'numbers':>7s} {'reproduced':>10s} {'explained':>9s} "
    f"{'not repr.':>9s} {'open':>5s} {'pending':>7s}"
)
print(head)
tot = dict(w=0, r=0, e=0, n=0, ok=0, ex=0, nr=0, op=0, pe=0)
card = {}
for s in score:
    f, c = s.figures, s.numbers
    op = c[catalogue.DIFFERS_UNEXPLAINED] + c[catalogue.NOT_CHECKED] + c[catalogue.NOT_COMPARED]
    row = dict(
        w=f.written,
        r=f.reproducible,
        e=f.external,
        n=s.n_numbers,
        ok=c[catalogue.REPRODUCED],
        ex=c[catalogue.DIFFERS_EXPLAINED],
        nr=c[catalogue.NOT_REPRODUCIBLE],
        op=op,
        pe=c[catalogue.PENDING],
    )
    for k in tot:
        tot[k] += row[k]
    card[str(s.chapter)] = row
    print(
        f"{s.chapter:2d} {f'{f.written}/{f.reproducible}':>9s} {f.external:8d} {s.n_numbers:7d} {row['ok']:10d} "
        f"{row['ex']:9d} {row['nr']:9d} {op:5d} {row['pe']:7d}"
    )
frac = f"{tot['w']}/{tot['r']}"
print(
    f"{'':2s} {frac:>9s} {tot['e']:8d} {tot['n']:7d} {tot['ok']:10d} {tot['ex']:9d} "
    f"{tot['nr']:9d} {tot['op']:5d} {tot['pe']:7d}  total"
)
print(
    f"\nfigures: {tot['w']} of {tot['r']} reproducible thesis figures written ({100 * tot['w'] / tot['r']:.1f} %), "
    f"{tot['e']} external catalogued with the reason"
)
print(
    f"numbers: {tot['ok']} of {tot['n']} reproduced within tolerance, {tot['ex']} differ with the reason logged, "
    f"{tot['nr']} not reproducible (reason logged), {tot['op']} open, {tot['pe']} pending"
)
if missing:
    print("incomplete: no results yet for chapter(s)", ", ".join(map(str, missing)))
other = [ch for ch in THESIS_CHAPTERS if stems.get(ch) in results and differs_from_thesis(results[stems[ch]])]
if other:
    print(
        "at other parameters than the thesis's (their checks skipped, their numbers 'not compared', their figures "
        "your drill's): chapter(s)",
        ", ".join(map(str, other)),
    )
card["total"] = tot
rec.set("scorecard", card)
rec.set("chapters_missing_results", missing)

# %% [markdown]
# ## Results record

# %%
rec.write()

# %%
# NBVAL_IGNORE_OUTPUT
print(report.versions())
