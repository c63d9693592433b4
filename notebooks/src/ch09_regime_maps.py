# %% [markdown]
# # Beyond the thesis — regime maps of the drill in its hole
#
# Chapter 4 reads hole shapes off 24 hand-picked orbits. Here every orbit of the chapter-4 model (eqs 4.40/4.41,
# Table 4.1) on a grid is run past its transient and **classified automatically** (`drillcore.regimes.classify`):
# the contact class (free / intermittent / continuous / unbounded), the lobe count and minimum-zone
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
n_rpm = 20  # speeds 100-25000 rpm (geometric) of the notebook's own maps
n_other = 4  # values of each map's second axis (plus the thesis's value)
boundary_steps = 2  # bisections per boundary: located to (cell spacing) / 2**boundary_steps
use_maps = True  # use the full-resolution maps of `make maps` (build/maps/) when complete
workers = 1  # process-pool workers; 1: in this process (make figures runs two notebooks at once); 0: every core

# %%
from drillcore import runs

run = runs.start("ch09_regime_maps", globals())  # checks every parameter above; prints where this run writes

# %%
import time

import matplotlib.colors as mcolors
import matplotlib.pyplot as plt
import numpy as np

from drillcore import plotting, regimes, report
from drillcore.orbit import OrbitParams

plotting.use_style()
rec = report.Record(run.stem, run=run)
maps = regimes.standard_maps(n_rpm, n_other)
store_dir = runs.project_root() / "build" / "maps"

# %%
# NBVAL_IGNORE_OUTPUT
# (wall times; and the maps come from `make maps` when its stores are complete)
ds, source = {}, {}
t_all = time.perf_counter()
for name, (grid, base, caption) in maps.items():
    t0 = time.perf_counter()
    try:
        if not use_maps:
            raise ValueError("use_maps = False")
        ds[name], source[name] = regimes.open_store(store_dir / f"{name}.zarr"), "make maps"
    except ValueError:
        ds[name] = regimes.sweep(grid, base, progress=False, workers=workers or None, boundary_steps=boundary_steps)
        source[name] = "computed here"
    shape = " x ".join(str(ds[name].sizes[d]) for d in ds[name].contact.dims)
    print(
        f"{name:<17s} {shape:>8s} orbits, {ds[name].sizes['boundary']:4d} boundary points, {source[name]:<13s} "
        f"{time.perf_counter() - t0:6.1f} s   {caption}"
    )
print(f"all maps: {time.perf_counter() - t_all:.1f} s")
rec.set(
    "maps",
    {
        n: {
            "shape": list(ds[n].contact.shape),
            "source": source[n],
            "n_boundary": ds[n].sizes["boundary"],
            "classes": {c: int((ds[n].contact == c).sum()) for c in regimes.CONTACT_CLASSES},
        }
        for n in ds
    },
)

# %% [markdown]
# ## Drawing a map
#
# Four panels per map: contact class, lobe count (−1: no hole, the orbit is unbounded; 0: round), minimum-zone
# out-of-roundness (µm, logarithmic) and whirl direction. Black dots: the bisected contact-class boundaries.
# Crosses: the thesis's figure cases that lie on the map's plane (open circles: cases at another force, drawn at
# their own speed and λ).

# %%
CONTACT_COLORS = ["#cfe8cf", "#f6d37a", "#e07b39", "#7a1f1f", "#888888"]
WHIRL_COLORS = ["#4c78a8", "#e45756", "#dddddd", "#888888"]


def panel(ax, d, y, var, yscale, yfac, title):
    x, yy = d.rpm.values, d[y].values * yfac
    if var in ("contact", "whirl"):
        classes = regimes.CONTACT_CLASSES if var == "contact" else regimes.WHIRL_CLASSES
        cols = CONTACT_COLORS if var == "contact" else WHIRL_COLORS
        code = np.vectorize(classes.index)(d[var].values)
        m = ax.pcolormesh(
            x, yy, code.T, shading="nearest", cmap=mcolors.ListedColormap(cols), vmin=-0.5, vmax=len(classes) - 0.5
        )
        used = sorted(set(code.ravel()))
        ax.legend(
            handles=[plt.Rectangle((0, 0), 1, 1, color=cols[i]) for i in used],
            labels=[classes[i] for i in used],
            fontsize=6,
            loc="upper left",
        )
    elif var == "lobes":
        m = ax.pcolormesh(x, yy, d.lobes.values.T, shading="nearest", cmap="tab10", vmin=-1.5, vmax=8.5)
        plt.colorbar(m, ax=ax, ticks=range(-1, 9))
    else:
        ron = d.out_of_roundness_m.values.T * 1e6
        m = ax.pcolormesh(
            x,
            yy,
            np.where(ron > 0, ron, np.nan),
            shading="nearest",
            cmap="viridis",
            norm=mcolors.LogNorm(vmin=1e-3, vmax=100.0),
        )
        plt.colorbar(m, ax=ax, label="µm")
    b = d.boundary_field.values == "contact"
    ax.plot(d["boundary_rpm"].values[b], d[f"boundary_{y}"].values[b] * yfac, ".", color="k", ms=2)
    ax.set_xscale("log")
    ax.set_yscale(yscale)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("spindle speed N [rpm]")


# %%
def draw(number, name, y, ylabel, yscale="linear", yfac=1.0, on=(), off=(), note=""):
    d = ds[name]
    fig, axs = plotting.figure(
        number,
        note=f"{d.contact.shape[0]} x {d.contact.shape[1]} orbits ({source[name]}); " + note,
        nrows=2,
        ncols=2,
        figsize=(10, 8),
    )
    for ax, var, t in zip(
        axs.ravel(),
        ("contact", "lobes", "ron", "whirl"),
        ("contact class", "lobes of the hole", "out-of-roundness (minimum zone)", "whirl"),
    ):
        panel(ax, d, y, var, yscale, yfac, t)
        ax.set_ylabel(ylabel)
        if on:
            ax.plot(*np.array(on).T, "x", color="crimson", ms=6, mew=1.5)
        if off:
            ax.plot(*np.array(off).T, "o", mfc="none", color="crimson", ms=5)
    plotting.save(fig)


# %% [markdown]
# ## Figures B9.1–B9.4 — speed against force, λ, clearance and friction

# %%
cases = regimes.THESIS_CASES
draw(
    "B9.1",
    "rpm_force",
    "force",
    "imbalance force F [N]",
    "log",
    on=[(N, F) for N, F, L in cases if L == 1.0],
    note="λ = 1; x: thesis cases at λ = 1",
)
draw(
    "B9.2",
    "rpm_lam",
    "lam",
    "modulation λ",
    on=[(N, L) for N, F, L in cases if F == 1.0],
    off=[(N, L) for N, F, L in cases if F != 1.0],
    note="F = 1 N; o: the λ-sweep/combined cases (F = 0.2-1 N)",
)
draw(
    "B9.3",
    "rpm_delta",
    "delta",
    "radial clearance δ [µm]",
    "log",
    1e6,
    on=[(N, 40.0) for N, F, L in cases if (F, L) == (1.0, 1.0)],
    note="F = 1 N, λ = 1",
)
draw(
    "B9.4",
    "rpm_mu",
    "mu",
    "friction μ",
    on=[(N, 0.25) for N, F, L in cases if (F, L) == (1.0, 1.0)],
    note="F = 1 N, λ = 1",
)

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
# Each claim is also checked by `classify` at the speeds themselves (single runs).


# %%
def row_classes(d, **at):
    """The map's row nearest ``at`` (e.g. force=1.0) and the rpm of the contact-class boundaries along it."""
    r = d.sel(**at, method="nearest")
    b = (d.boundary_axis.values == "rpm") & (d.boundary_field.values == "contact")
    for k in at:
        b &= d[f"boundary_{k}"].values == float(r[k])
    order = np.argsort(d.boundary_rpm.values[b])
    return r, d.boundary_rpm.values[b][order], d.boundary_width.values[b][order]


def read(r, bounds, widths, N):
    """The map's class at speed N on row r: 'boundary' within the final bisection bracket of a boundary."""
    if np.any(np.abs(bounds - N) <= widths / 2):
        return "boundary"
    i = int(np.clip(np.searchsorted(r.rpm.values, N) - 1, 0, r.rpm.size - 2))
    inside = bounds[(bounds > r.rpm.values[i]) & (bounds < r.rpm.values[i + 1])]
    return str(r.contact.values[i if not inside.size or N < inside[0] else i + 1])


# %%
# NBVAL_IGNORE_OUTPUT
# (the numbers read off the map depend on whether `make maps` ran)
row, bounds, widths = row_classes(ds["rpm_force"], force=1.0)
unb = row.rpm.values[row.contact.values == "unbounded"]
window = [float(bounds[bounds < unb.min()].max()), float(bounds[bounds > unb.max()].min())] if unb.size else None
single = {
    N: regimes.classify(OrbitParams(rpm=N, force=1.0, lam=1.0))
    for N in (100.0, 300.0, 500.0, 1000.0, 6000.0, 7000.0, 8000.0, 9000.0, 10000.0, 18000.0, 20000.0, 25000.0)
}
low = row.sel(rpm=slice(100.0, 1000.0))
claims = {
    "three-lobed holes at 100-1000 rpm": (
        bool(np.all(low.lobes.values == 3)),
        all(single[N].lobes == 3 for N in (100.0, 300.0, 500.0, 1000.0)),
    ),
    "unbounded window near 7000-9000 rpm": (
        window is not None and window[0] < 8000.0 < window[1],
        all(single[N].contact == "unbounded" for N in (7000.0, 8000.0, 9000.0)),
    ),
    "no contact at >= 18000 rpm": (
        bool(np.all(row.sel(rpm=slice(18000.0, None)).contact.values == "free")),
        all(single[N].contact == "free" for N in (18000.0, 20000.0, 25000.0)),
    ),
}
print(
    f"F = 1 N, lambda = 1 row: unbounded between {window[0]:.0f} and {window[1]:.0f} rpm (brackets "
    + ", ".join(f"{b:.0f} +- {w / 2:.0f}" for b, w in zip(bounds, widths))
    + " rpm)"
    if window
    else "no unbounded cell"
)
print(f"{'speed [rpm]':>11s} {'map':>13s} {'single run':>13s} {'lobes':>6s} {'whirl':>9s}")
for N, r in single.items():
    print(f"{N:11.0f} {read(row, bounds, widths, N):>13s} {r.contact:>13s} {r.lobes:6d} {r.whirl:>9s}")
for claim, (on_map, runs_) in claims.items():
    print(f"{claim:<38s} map: {on_map!s:<5} single runs: {runs_!s:<5} -> {'agree' if on_map == runs_ else 'DISAGREE'}")
rec.set("claims", {k: {"map": v[0], "single_runs": v[1]} for k, v in claims.items()})
rec.set("unbounded_window_rpm", window)
rec.set("single_runs", {str(N): {"contact": r.contact, "lobes": r.lobes, "whirl": r.whirl} for N, r in single.items()})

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
    d = ds[name]
    label = name.split("_")[-1] + "-plane"
    for ax, var in zip(axs[k], ("contact", "ron")):
        panel(ax, d, "force", var, "log", 1.0, f"{label}: ω_n = {float(d.omega_n):.0f} rad/s, α = {float(d.alpha):.0f}")
        ax.set_ylabel("imbalance force F [N]")
    r, _, _ = row_classes(d, force=1.0)
    u = r.rpm.values[r.contact.values == "unbounded"]
    touch = d.contact.values != "free"
    moved[label] = {
        "unbounded_rpm_at_1N": [float(u.min()), float(u.max())] if u.size else None,
        "least_contact_force_at_100rpm_N": float(d.force.values[touch[0]].min()) if touch[0].any() else None,
        "share": {c: float((d.contact == c).mean()) for c in regimes.CONTACT_CLASSES},
    }
plotting.save(fig)
for label, m in moved.items():
    print(
        f"{label:<13s} unbounded cells at 1 N: {m['unbounded_rpm_at_1N']} rpm; least force touching the wall at "
        f"100 rpm: {m['least_contact_force_at_100rpm_N']} N; shares "
        + ", ".join(f"{c} {v:.0%}" for c, v in m["share"].items() if v)
    )
rec.set("two_plane_vs_single_plane", moved)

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
