# %% [markdown]
# # Beyond the thesis — regime maps of the drill in its hole
#
# Chapter 4 reads hole shapes off 24 hand-picked orbits. Here every orbit of the chapter-4 model (eqs 4.40/4.41,
# Table 4.1) on a grid is run past its transient and **classified automatically** (`drillcore.regimes.classify`):
# the contact class (free / intermittent / continuous / unbounded, or *sensitive*: an orbit that touched the wall
# is classified again from a start moved by 10⁻¹² clearance and at tol/10, and when they end in another class the
# verdict depends on rounding, so none is stated), the lobe count and minimum-zone
# out-of-roundness of the hole cut over the measured revolution(s), the whirl direction (the dominant Fourier
# component of x + iy in the fixed frame against the spin) and the period (reduced Poincaré section every third of
# a revolution; the tolerance-sensitivity test of chapter 4 for non-periodic orbits). The transient is skipped by a
# stated criterion — ln(1/10⁻⁵)/ξ = 164 τ, the decay of every linear transient, then verified on the Poincaré
# section (extended when it does not repeat). Between neighbouring cells of different contact class the boundary
# is located by bisection (`boundary_steps` halvings of the cell spacing). Maps: speed × force (λ = 1), speed × λ
# (F = 1 N), speed × clearance δ and speed × friction μ (F = 1 N, λ = 1), and speed × force with the single-plane
# and the two-plane stiffness of the drill (ch08) side by side.
#
# The notebook's own maps are small (`n_rpm` × `n_other` + 1: each second axis also holds the thesis's value, so
# the chapter-4 speed sweep is a row of every map). `make maps` writes the full-resolution maps to
# `build/maps/*.zarr`; with `use_maps` the notebook uses a complete store instead (it says which, per map). Run
# headless with other sizes, e.g. `papermill -k python3 notebooks/ch09_regime_maps.ipynb out.ipynb -p n_rpm 30`.

# %% tags=["parameters"]
run_name = ""  # your run's name: outputs go to build/runs/<run_name>/ (empty: the thesis run, or automatic)
drill_file = ""  # a drill file (drills/<name>.toml): its values set the drill parameters (tools/nb.py run --drill)
n_rpm = 20  # speeds 100-25000 rpm (geometric) of the notebook's own maps
n_other = 4  # values of each map's second axis (plus the thesis's value)
boundary_steps = 2  # bisections per boundary: located to (cell spacing) / 2**boundary_steps
use_maps = True  # use the full-resolution maps of `make maps` (build/maps/) when complete
workers = 1  # process-pool workers; 1: in this process (make figures runs two notebooks at once); 0: every core
# the drill: the maps' alpha, k and omega_n follow from it (section 4.5, drillcore.lumped) at a drill not the thesis's
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P
diameter_mm = 13.0  # drill diameter D (the lip radius D/2)
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # weak principal second moment; None: 8.0e-12 (thesis) at 13 x 2 mm, else the strip's
Iyy_m4 = None  # strong principal second moment; None: 357e-12 (thesis) at 13 x 2 mm, else the strip's
section_kind = "strip"  # the section: "strip" (the thesis), "circular" or "straight-lip" (fluted, drillcore.fluted)
nu = 0.3  # Poisson's ratio
density_kg_per_m3 = 7850.0  # steel
kt_Nm_per_rad = None  # torsional stiffness K_t; None: measured (chapter 5) at a tested diameter, else the ch-5 fit

# %%
from drillcore.repro import runs

run = runs.start("ch09_regime_maps", globals())  # checks every parameter above; prints where this run writes

# %%
import time

from drillcore import regimes
from drillcore.repro import ch04_cases, ch09_claims, plotting, report

plotting.use_style()
rec = report.Record(run.stem, run=run)
drill = run.drill() if run.own_drill else None  # None: the thesis drill, Table 4.1's alpha, k, omega_n
store_dir = runs.project_root() / "build" / "maps" / (run.name if run.own_drill else "")

# %%
# NBVAL_IGNORE_OUTPUT
# (wall times; and the maps come from `make maps` when its stores are complete)
t_all = time.perf_counter()
maps = {}
for name, (grid, base, caption) in regimes.standard_maps(n_rpm, n_other, drill=drill, kt=kt_Nm_per_rad).items():
    store = store_dir / f"{name}.zarr" if use_maps else None
    maps[name] = regimes.load_map(
        name, grid, base, caption, store, workers=workers or None, boundary_steps=boundary_steps
    )
    print(maps[name].line())
print(f"all maps: {time.perf_counter() - t_all:z.1f} s")
rec.set("maps", {n: m.to_record() for n, m in maps.items()})

# %% [markdown]
# ## Drawing a map
#
# Four panels per map (`RegimeMap.plot_panels`): contact class (purple: sensitive), lobe count (−2: the perturbed
# runs cut different lobe counts; −1: no hole, the orbit is unbounded; 0: round), minimum-zone out-of-roundness
# (µm, logarithmic) and whirl direction. Black dots: the bisected contact-class boundaries (a sensitive band
# between two classes has one at each of its edges; the dataset's `boundary_lo`/`boundary_hi` hold each bracket). Crosses: the thesis's figure cases that lie on the map's plane (open circles: cases at
# another force, drawn at their own speed and λ).

# %% [markdown]
# ## Figures B9.1–B9.4 — speed against force, λ, clearance and friction

# %%
for number, name, note in (
    ("B9.1", "rpm_force", "λ = 1; x: thesis cases at λ = 1"),
    ("B9.2", "rpm_lam", "F = 1 N; o: the λ-sweep/combined cases (F = 0.2-1 N)"),
    ("B9.3", "rpm_delta", "F = 1 N, λ = 1"),
    ("B9.4", "rpm_mu", "F = 1 N, λ = 1"),
):
    fig, axs = plotting.figure(number, note=maps[name].note + note, nrows=2, ncols=2, figsize=(10, 8))
    maps[name].plot_panels(axs.ravel(), marks=ch04_cases.thesis_marks(maps[name].y))
    plotting.save(fig)

# %% [markdown]
# The free/contact boundary dips where a component of the force meets the free drill's natural frequency
# √a ω_n (`orbit.model_frequencies`; Table 4.1): ρ at 10 200 rpm, −2ρ at 5 100 rpm, 4ρ at 2 560 rpm — the three
# dips of B9.1. Between about 4 000 and 6 000 rpm the −2ρ component dominates the response, so the whirl is
# backward there even without contact (the whirl is read off the dominant component, as defined above).

# %% [markdown]
# ## The chapter-4 claims read off the map, against single runs
#
# On the map's F = 1 N, λ = 1 row, the class at a speed N is the class of the cell whose side of the bisected
# boundary N lies on ("boundary" when N lies within a boundary's final bisection bracket: the map cannot tell).
# Each claim is also checked by `classify` at the speeds themselves (single runs): `repro.ch09_claims.check_speed_claims`.

# %%
# NBVAL_IGNORE_OUTPUT
# (the numbers read off the map depend on whether `make maps` ran)
speed_claims = ch09_claims.check_speed_claims(maps["rpm_force"].dataset)
print(speed_claims.table())
rec.set_all(speed_claims)
rec.claims(speed_claims.records())

# %% [markdown]
# ## Figure B9.5 — single-plane against two-plane stiffness
#
# The same speed × force map (λ = 1) with α, k, ω_n from the drill's K_d and first natural frequency in the
# single-plane model (chapters 2, 3) and the two-plane model (ch08, about 3.4 times softer, ω_n about half).

# %%
# NBVAL_IGNORE_OUTPUT
# (as above)
fig, axs = plotting.figure(
    "B9.5", note="λ = 1; left: contact class, right: out-of-roundness", nrows=2, ncols=2, figsize=(10, 8)
)
moved = {}
for k, name in enumerate(("rpm_force_single", "rpm_force_two")):
    d, label = maps[name].dataset, name.split("_")[-1] + "-plane"
    title = f"{label}: ω_n = {float(d.omega_n):z.0f} rad/s, α = {float(d.alpha):z.0f}"
    maps[name].plot_panels(axs[k], panels=(("contact", title), ("ron", title)))
    moved[label] = maps[name].force_summary()
plotting.save(fig)
for label, m in moved.items():
    print(m.line(label))
rec.set("two_plane_vs_single_plane", {label: m.to_record() for label, m in moved.items()})

# %% [markdown]
# **How the regimes move.** The speed axis of the model is ρ = ω/ω_n: every speed-dependent feature — the
# resonances of the ρ, 4ρ and −2ρ force components, the friction-driven whirl window — sits at a fixed ρ, so
# it moves with ω_n (Table 4.1's 2000 rad/s puts the window at 7000–9000 rpm; the single-plane drill's higher
# ω_n moves it up to about 10⁴ rpm). The two-plane drill is softer (K_d about 3.4 times lower, k about a third,
# so F/(k δ) is about three times larger at the same force) and slower (ω_n about half): it reaches the wall at
# about half the force, and its unbounded region is much larger and begins at a lower speed. The printed rows
# above give the numbers of this run's maps.

# %%
rec.write()
