"""Regime maps of the chapter-4 orbit model (beyond the thesis): every steady orbit classified, over a grid.

:func:`classify` runs one orbit of eqs 4.40/4.41 (the orbit of :func:`drillcore.orbit.simulate`, from rest at
the hole centre as every case of section 4.6, or from a given :class:`~drillcore.orbit.OrbitState`) past its
transient, in one compiled call, and reads off it what a process engineer asks:
does the drill touch the wall (``contact``), what hole does it cut (``lobes``, minimum-zone
``out_of_roundness_m``, ``centre_offset_m``; the lips of :func:`drillcore.orbit.hole_profile`), how does
it whirl (``whirl``, ``frequency_ratio``) and is the motion periodic (``period``, ``sensitive``).

:func:`sweep` does that for every point of a grid over :class:`~drillcore.orbit.OrbitParams` fields, in
chunks of many orbits per task, serially, on a local process pool or on a ``dask.distributed`` client
(identical results: each orbit is a deterministic function of its parameters and is placed by its grid
index), persisting finished chunks in a zarr store so an interrupted sweep resumes, and locates the
boundaries between neighbouring cells of different class by bisection. :class:`RegimeMap` holds one map
and draws its panels (the chapter-4 speed claims read off a map's row are reproduction bookkeeping:
:mod:`drillcore.repro.ch09_claims`).

**Symmetry used.** The force of eqs 4.18/4.19, (1 - lambda sin 3 rho tau) e^{i(rho tau + phi)}, satisfies
f(tau + T/3) = e^{2 pi i/3} f(tau) (T = 2 pi/rho, one revolution) and the hole is round, so the orbit
equation is unchanged by "advance a third of a revolution and turn back by 120 degrees". The Poincare map
used here is that reduced map, sampled every T/3 from the end t_s of the settle span:
Q_j = e^{-2 pi i j/3} (z, z')(t_s + j T/3). A repeat of Q with lag q is an orbit of period
p = q / gcd(q, 3) forcing periods (revolutions): q = 1 is the 3-fold symmetric period-1 orbit (the
three-lobed hole), q = 3 an asymmetric period-1 orbit, q = 2 period 2. Sampling every third of a
revolution lets a slow orbit (100 rpm: T = 1200 tau) be checked within the one revolution its hole needs.

Modules: :mod:`~drillcore.regimes.steady` (one orbit), :mod:`~drillcore.regimes.core` (its classification
compiled, one call per orbit), :mod:`~drillcore.regimes.sweeps` (the sweep and the
boundaries), :mod:`~drillcore.regimes.store` (grid, zarr store, dataset), :mod:`~drillcore.regimes.backends`
(serial, process pool, dask), :mod:`~drillcore.regimes.maps` (the chapter-9 maps and their panels),
:mod:`~drillcore.regimes.bands` (the classes along one speed axis).
"""

from ..orbit import OrbitParams
from .bands import SpeedEdge, SpeedRegimes, map_row, speed_row
from .classification import classify, classify_reference, perturbed_options, verdict
from .maps import (
    CONTACT_COLORS,
    PANELS,
    WHIRL_COLORS,
    RegimeMap,
    load_map,
    plot_panel,
    standard_maps,
    stiffness_base,
)
from .steady import (
    AMPLIFICATION_LIMIT,
    CONTACT_CLASSES,
    LOBES_NONE,
    LOBES_SENSITIVE,
    MAP_TOL,
    NEAR_WALL,
    PARAM_UNITS,
    PERIOD_TOL,
    PERTURBATION,
    ROUND_FACTOR,
    SENSITIVE_TOL,
    SETTLE_TOL,
    THESIS_LIP_RADIUS,
    WHIRL_CLASSES,
    ClassifyOptions,
    Regime,
    settle_span,
)
from .store import open_store
from .sweeps import DEFAULT_CHUNK, sweep

__all__ = [
    "Regime",
    "ClassifyOptions",
    "classify",
    "classify_reference",
    "sweep",
    "open_store",
    "settle_span",
    "stiffness_base",
    "standard_maps",
    "RegimeMap",
    "load_map",
    "plot_panel",
    "SpeedEdge",
    "SpeedRegimes",
    "speed_row",
    "map_row",
    "OrbitParams",
    "CONTACT_CLASSES",
    "WHIRL_CLASSES",
    "CONTACT_COLORS",
    "WHIRL_COLORS",
    "PANELS",
    "PARAM_UNITS",
    "SETTLE_TOL",
    "PERIOD_TOL",
    "SENSITIVE_TOL",
    "PERTURBATION",
    "NEAR_WALL",
    "AMPLIFICATION_LIMIT",
    "LOBES_NONE",
    "LOBES_SENSITIVE",
    "perturbed_options",
    "verdict",
    "ROUND_FACTOR",
    "MAP_TOL",
    "THESIS_LIP_RADIUS",
    "DEFAULT_CHUNK",
]
