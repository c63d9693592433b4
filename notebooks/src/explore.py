# %% [markdown]
# # Explorer — move a slider, see the drill bend and the hole it cuts
#
# Two live views of the models behind the chapters, with sliders in the thesis's units:
#
# * **the drill** (chapter 2): pitch, root phase and length of the twisted strip → its tip deflection and
#   deflection curve under a tip load (eqs 2.14–2.15, `drillcore.static`);
# * **the orbit** (chapter 4): speed, imbalance force, modulation λ and clearance → the drill centre's
#   trajectory in the hole, the hole profile of the last revolution and its metrics (eqs 4.40/4.41,
#   `drillcore.orbit`), after two revolutions of start-up.
#
# Open it in JupyterLab (`make lab`) to move the sliders; each change recomputes and redraws (timed by
# `make bench`, `benchmarks/bench_explore.py`). Run headless (papermill, nbval) it shows the default state
# below each explorer. The parameters cell sets the starting values; the explorer writes no files.

# %% tags=["parameters"]
# The drill (chapter 2 view), thesis units
length_mm = 96.0  # fluted length L
pitch_mm = 56.0  # flute pitch P
diameter_mm = 13.0  # drill diameter D (lip radius D/2 in the orbit view)
web_mm = 2.0  # web thickness b
E_GPa = 210.0  # Young's modulus
Izz_m4 = None  # None: 8.0e-12 (thesis) at 13 x 2 mm, else the D x b strip's
Iyy_m4 = None  # None: 357e-12 (thesis) at 13 x 2 mm, else the D x b strip's
phase_deg = 0.0  # root phase Phi
load_N = 1.0  # tip load
# The orbit (chapter 4 view), Table 4.1 otherwise
rpm = 100.0  # spindle speed
imbalance_N = 1.0  # imbalance force
lam = 1.0  # force modulation lambda
delta_mm = 0.04  # radial clearance

# %%
from drillcore.repro import runs

p = runs.parameters("explore", globals())  # checks every parameter above (the explorer writes nothing)

# %%
import math

import matplotlib.pyplot as plt

from drillcore import Drill, explore
from drillcore.orbit import OrbitParams
from drillcore.repro import report

drill = Drill.from_thesis_units(
    **{k: p[k] for k in ("length_mm", "pitch_mm", "diameter_mm", "web_mm", "E_GPa", "Izz_m4", "Iyy_m4")}
)
orbit_params = OrbitParams.from_thesis_units(rpm=rpm, imbalance_N=imbalance_N, lam=lam, delta_mm=delta_mm)
print(drill.describe())
print(orbit_params.label())

# %% [markdown]
# ## The drill: tip deflection and deflection curve

# %%
view = explore.drill_view(drill, math.radians(phase_deg), load_N)
print(f"tip deflection {report.fmt(view.tip, 6)} m (negative: downward, as chapter 2 plots it)")
fig, ax = plt.subplots(figsize=(6.4, 3.6))
explore.draw_drill(view, ax)
fig.tight_layout()

# %% tags=["nbval-ignore-output"]
explore.drill_explorer(drill, phase_deg, load_N)

# %% [markdown]
# ## The orbit in its hole: trajectory, hole profile, metrics

# %%
oview = explore.orbit_view(orbit_params, radius=drill.diameter / 2.0)
m = oview.metrics
print(
    f"bounded: {oview.result.bounded}; last-revolution hole: {m.lobes} lobes, out of round "
    f"{m.ron_mz * 1e6:z.4f} um (minimum zone), centre offset {m.offset * 1e6:z.4f} um"
)
g = oview.regime
print(
    f"steady-state regime (drillcore.regimes): contact {g.contact}, {g.lobes} lobes, whirl {g.whirl}, "
    f"period {g.period}, frequency ratio {g.frequency_ratio:z.4f}"
)
fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.6))
explore.draw_orbit(oview, axes)
fig.tight_layout()

# %% tags=["nbval-ignore-output"]
explore.orbit_explorer(orbit_params, radius=drill.diameter / 2.0)
