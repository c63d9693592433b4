"""drillcore.explore: the views the explorer draws, and its sliders redrawing."""

import math

import matplotlib.pyplot as plt
import pytest

from drillcore import Drill, explore, static
from drillcore.orbit import OrbitParams
from drillcore.params import MM


def test_drill_view_is_the_static_model():
    d = Drill(pitch=64 * MM, length=120 * MM)
    v = explore.drill_view(d, math.radians(30), 2.0)
    # the quadrature the view uses, against scipy's BVP solver of eq 2.16 (a second route)
    assert v.tip == pytest.approx(static.tip_deflection(d, math.radians(30), 2.0, method="bvp"), rel=1e-6)
    assert v.tip < 0  # a downward load, as the thesis prints it
    assert v.curve.deflection[-1] == pytest.approx(v.tip, rel=1e-9, abs=0)
    fig, ax = plt.subplots()
    explore.draw_drill(v, ax)
    assert "tip deflection" in ax.get_title() and len(ax.lines) == 2
    plt.close(fig)


def test_orbit_view_measures_the_last_revolution():
    p = OrbitParams.from_thesis_units(rpm=100, imbalance_N=1.0)
    v = explore.orbit_view(p, radius=6.5e-3)
    assert v.result.bounded and v.profile is not None
    t1 = (explore.ORBIT_SETTLE_REVOLUTIONS + 1) * p.tau_per_rev
    assert (v.profile.tau0, v.profile.tau1) == pytest.approx((t1 - p.tau_per_rev, t1), rel=1e-12)
    assert v.metrics.lobes == 3  # chapter 4: three-lobed holes at 100 rpm (the thesis's figs 4.62-4.65)
    # the compiled classification and the Python hole profile of the same orbit agree on the hole
    assert v.regime.contact == "intermittent" and v.regime.lobes == v.metrics.lobes
    assert v.regime.out_of_roundness_m == pytest.approx(v.metrics.ron_mz, rel=1e-3)
    fig, axes = plt.subplots(1, 2)
    explore.draw_orbit(v, axes)
    assert "3 lobes" in axes[1].get_title()
    plt.close(fig)


def test_an_orbit_that_leaves_the_hole_is_drawn_as_such():
    v = explore.orbit_view(OrbitParams.from_thesis_units(rpm=8000, imbalance_N=1.0), radius=6.5e-3)
    assert not v.result.bounded and v.profile is None and v.metrics is None
    fig, axes = plt.subplots(1, 2)
    explore.draw_orbit(v, axes)
    assert "left the hole" in axes[1].texts[0].get_text()
    plt.close(fig)


def test_sliders_redraw(monkeypatch):
    """A slider change recomputes the view at the slider's value (outside a kernel the Output widget
    captures nothing, so the calls are recorded instead)."""
    seen = []
    real_orbit, real_drill = explore.orbit_view, explore.drill_view
    monkeypatch.setattr(explore, "orbit_view", lambda p, r: seen.append(p) or real_orbit(p, r))
    monkeypatch.setattr(explore, "drill_view", lambda d, ph, f: seen.append((d, ph)) or real_drill(d, ph, f))
    box = explore.orbit_explorer(OrbitParams.from_thesis_units(imbalance_N=1.0))
    sliders = [w for row in box.children[:2] for w in row.children]
    assert [s.description for s in sliders] == ["speed [rpm]", "force [N]", "lambda", "clearance [mm]"]
    sliders[0].value = 1000.0
    sliders[3].value = 0.05
    assert [(p.rpm, p.delta) for p in seen] == [(100.0, 40e-6), (1000.0, 40e-6), (1000.0, pytest.approx(50e-6))]
    seen.clear()
    pitch, phase, length = explore.drill_explorer(Drill()).children[0].children
    phase.value = 45.0
    length.value = 120.0
    assert [(d.length, ph) for d, ph in seen] == [
        (0.096, 0.0),
        (0.096, math.radians(45)),
        (pytest.approx(0.12), math.radians(45)),
    ]
