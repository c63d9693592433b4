"""The explorer: move a slider, see the drill bend and the hole it cuts (notebooks/explore.ipynb).

Two views, each a pure "parameters -> figure" step that a test or a script can call, and an
ipywidgets front end that calls it on every slider change:

* :func:`drill_view` -- the static tip deflection (eqs 2.14-2.15, :func:`drillcore.static.tip_deflection`)
  and the deflection curve of a drill of given pitch, phase and length;
* :func:`orbit_view` -- the chapter-4 orbit in its hole (eqs 4.40/4.41, :func:`drillcore.orbit.simulate`)
  at a speed, force, modulation and clearance: trajectory, hole profile of the last revolution and its
  metrics (:func:`drillcore.orbit.hole_metrics`), and its steady-state regime
  (:func:`drillcore.regimes.classify`).

:func:`drill_explorer` and :func:`orbit_explorer` wrap them in sliders (thesis units) that redraw one
figure in place. Run headless (papermill), a notebook shows the default state only: the views draw
without ipywidgets. Each redraw is timed by ``benchmarks/bench_explore.py`` (goal: under 0.3 s).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np

from . import orbit, regimes, static
from .numerics.records import fields_record
from .orbit import OrbitParams
from .params import MM, Drill
from .repro import plotting

__all__ = [
    "DrillView",
    "OrbitView",
    "drill_view",
    "orbit_view",
    "draw_drill",
    "draw_orbit",
    "drill_explorer",
    "orbit_explorer",
    "ORBIT_SETTLE_REVOLUTIONS",
    "ORBIT_MIN_TAU",
]

#: revolutions simulated before the one whose hole is drawn (the ch04 figures use 2 revolutions at 100 rpm)
ORBIT_SETTLE_REVOLUTIONS = 2
#: at high speed a revolution is short (14000 rpm: 8.6 tau); never simulate less than this span [tau]
ORBIT_MIN_TAU = 150.0


@dataclass(frozen=True)
class DrillView:
    """What :func:`drill_view` computed: the drill, its phase [rad], tip load [N], tip deflection [m]
    (negative: downward, as chapter 2 plots it) and the deflection curve."""

    drill: Drill
    phase: float
    force: float
    tip: float
    curve: static.DeflectionCurve

    def to_record(self) -> dict:
        return fields_record(self)


def drill_view(drill: Drill, phase: float = 0.0, force: float = 1.0) -> DrillView:
    """Tip deflection and deflection curve of ``drill`` at root phase ``phase`` [rad] under ``force`` [N]."""
    tip = static.tip_deflection(drill, phase, force)
    return DrillView(drill, float(phase), float(force), tip, static.deflection_curve(drill, phase, force, n=161))


def draw_drill(view: DrillView, ax) -> None:
    """The deflection curve [mm] against x [mm] on ``ax``, with the tip deflection in the title."""
    c = view.curve
    ax.clear()
    ax.plot(c.x / MM, c.deflection / MM, color="tab:blue")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("deflection y [mm]")
    d = view.drill
    pitch = "untwisted" if not d.twisted else f"P = {d.pitch / MM:z.4g} mm"
    ax.set_title(
        f"L = {d.length / MM:z.4g} mm, {pitch}, Phi = {math.degrees(view.phase):z.4g} deg: "
        f"tip deflection {view.tip / MM * 1e3:z.4f} um"
    )


@dataclass(frozen=True)
class OrbitView:
    """What :func:`orbit_view` computed: the orbit, the hole of its last revolution (None when the
    orbit left the hole first), that hole's metrics (lengths in m) and the steady state's regime
    (:func:`drillcore.regimes.classify`: contact, lobes, whirl, period)."""

    params: OrbitParams
    result: orbit.OrbitResult
    radius: float
    profile: orbit.HoleProfile | None
    metrics: orbit.HoleMetrics | None
    regime: regimes.Regime

    def to_record(self) -> dict:
        return fields_record(self)


def orbit_view(params: OrbitParams, radius: float = orbit.THESIS_LIP_RADIUS) -> OrbitView:
    """Simulate ``params`` for :data:`ORBIT_SETTLE_REVOLUTIONS` + 1 revolutions (at least
    :data:`ORBIT_MIN_TAU`) and measure the hole cut over the last revolution by lips of ``radius`` [m]."""
    tau_end = max((ORBIT_SETTLE_REVOLUTIONS + 1) * params.tau_per_rev, ORBIT_MIN_TAU)
    with warnings.catch_warnings():  # an orbit that leaves the hole is shown as such (draw_orbit says so)
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)
        res = orbit.simulate(params, tau_end, n_out=3001, tol=1e-8)
    profile = metrics = None
    if res.bounded and res.tau_stop >= params.tau_per_rev:
        t1 = res.tau_stop
        profile = orbit.hole_profile(res, t1 - params.tau_per_rev, t1, radius=radius, n_theta=360)
        metrics = orbit.hole_metrics(profile)
    return OrbitView(params, res, float(radius), profile, metrics, regimes.classify(params, radius=radius))


def draw_orbit(view: OrbitView, axes) -> None:
    """Trajectory (in clearances, with the wall) on ``axes[0]``, hole deviation [um] on ``axes[1]``."""
    ax, axh = axes
    res, p = view.result, view.params
    ax.clear()
    ax.plot(res.x, res.y, lw=0.6, color="tab:blue")
    a = np.linspace(0.0, 2.0 * np.pi, 241)
    ax.plot(np.cos(a), np.sin(a), "--", color="0.4", lw=0.8)
    ax.set_aspect("equal")
    lim = 1.3 if res.bounded else 3.0
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel("x = X/delta")
    ax.set_ylabel("y = Y/delta")
    g = view.regime
    ax.set_title(f"{p.label()}\nregime: {g.contact}, whirl {g.whirl}, period {g.period}", fontsize=8)
    axh.clear()
    if view.profile is None:
        why = (
            f"the orbit left the hole at tau = {res.tau_stop:z.4g}"
            if not res.bounded
            else "less than one revolution simulated"
        )
        axh.text(0.5, 0.5, f"no hole profile:\n{why}", ha="center", va="center", transform=axh.transAxes)
        axh.set_axis_off()
        return
    axh.set_axis_on()
    m = view.metrics
    axh.plot(np.degrees(view.profile.theta), view.profile.deviation * 1e6, color="tab:orange")
    axh.set_xlabel("polar angle [deg]")
    axh.set_ylabel("hole radius - R [um]")
    axh.set_title(
        f"{m.lobes} lobes, out of round {m.ron_mz * 1e6:z.3f} um (min. zone), centre offset {m.offset * 1e6:z.3f} um",
        fontsize=8,
    )


def _figure(ncols: int, width: float):
    plotting.use_style()
    fig, axes = plt.subplots(1, ncols, figsize=(width, 3.6))
    return fig, axes


def _slider(widgets, description, value, lo, hi, step):
    return widgets.FloatSlider(
        value=value,
        min=lo,
        max=hi,
        step=step,
        description=description,
        continuous_update=False,
        readout_format=".4g",
        style={"description_width": "initial"},
    )


def drill_explorer(drill: Drill | None = None, phase_deg: float = 0.0, load_N: float = 1.0):
    """Sliders for pitch [mm], phase [deg] and length [mm] -> tip deflection and deflection curve.

    Returns the ipywidgets box (display it in a notebook); needs ipywidgets."""
    import ipywidgets as widgets
    from IPython.display import display

    drill = drill or Drill()
    s_pitch = _slider(widgets, "pitch P [mm]", drill.pitch / MM if drill.twisted else 56.0, 20.0, 200.0, 1.0)
    s_phase = _slider(widgets, "phase Phi [deg]", phase_deg, 0.0, 180.0, 1.0)
    s_len = _slider(widgets, "length L [mm]", drill.length / MM, 20.0, 200.0, 1.0)
    out = widgets.Output()

    def redraw(_=None):
        d = drill.replace(pitch=s_pitch.value * MM, length=s_len.value * MM)
        with out:
            out.clear_output(wait=True)
            fig, ax = _figure(1, 6.4)
            draw_drill(drill_view(d, math.radians(s_phase.value), load_N), ax)
            display(fig)
            plt.close(fig)

    for s in (s_pitch, s_phase, s_len):
        s.observe(redraw, names="value")
    redraw()
    return widgets.VBox([widgets.HBox([s_pitch, s_phase, s_len]), out])


def orbit_explorer(params: OrbitParams | None = None, radius: float = orbit.THESIS_LIP_RADIUS):
    """Sliders for speed [rpm], imbalance force [N], modulation lambda and clearance [mm] -> trajectory,
    hole profile and hole metrics of the chapter-4 model. Returns the ipywidgets box; needs ipywidgets."""
    import ipywidgets as widgets
    from IPython.display import display

    p0 = params or OrbitParams.from_thesis_units(imbalance_N=1.0)
    s_rpm = _slider(widgets, "speed [rpm]", p0.rpm, 100.0, 25000.0, 100.0)
    s_force = _slider(widgets, "force [N]", p0.force, 0.05, 10.0, 0.05)
    s_lam = _slider(widgets, "lambda", p0.lam, 0.2, 5.0, 0.1)
    s_delta = _slider(widgets, "clearance [mm]", p0.delta / MM, 0.01, 0.2, 0.005)
    out = widgets.Output()

    def redraw(_=None):
        p = p0.replace(rpm=s_rpm.value, force=s_force.value, lam=s_lam.value, delta=s_delta.value * MM)
        with out:
            out.clear_output(wait=True)
            fig, axes = _figure(2, 9.6)
            draw_orbit(orbit_view(p, radius), axes)
            display(fig)
            plt.close(fig)

    for s in (s_rpm, s_force, s_lam, s_delta):
        s.observe(redraw, names="value")
    redraw()
    return widgets.VBox([widgets.HBox([s_rpm, s_force]), widgets.HBox([s_lam, s_delta]), out])
