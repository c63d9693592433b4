"""The schematics: drill geometry, the drawing-is-the-model check, and the drawings themselves."""

import math

import matplotlib.pyplot as plt
import pytest

from drillcore import Drill, schematics
from drillcore.params import MM

D = Drill()


def test_drill_geometry_record():
    g = schematics.drill_geometry(D, "stated")
    r = g.to_record()
    assert r["beta_rad_per_m"] == D.beta
    assert r["twist_over_length_deg"] == pytest.approx(360 * 96 / 56, rel=1e-12)
    assert r["helix_angle_deg"] == pytest.approx(math.degrees(math.atan(math.pi * 13 / 56)), rel=1e-12)
    assert r["helix_angle_deg_for_chapter2_pitches"]["56"] == pytest.approx(r["helix_angle_deg"], rel=1e-12)
    assert (r["strip_Izz_m4"], r["strip_Iyy_m4"]) == D.strip_inertias()
    assert "a 30 deg helix" in g.table()
    assert schematics.drill_geometry(D.replace(pitch=math.inf), "x").helix == 0.0


def test_outline_check_is_round_off():
    c = schematics.outline_check(D, math.radians(30), 61)
    assert c.passed and c.moment_error < 1e-12 and c.angle_error < 1e-12
    assert set(c.to_record()) == {"drawing_moment_error", "drawing_angle_error_rad"}
    assert str(c).startswith("61 stations")


@pytest.mark.parametrize("x, step", [(5.0, 5.0), (3.85, 5.0), (0.013, 0.01), (1.6, 2.0), (7.9, 10.0)])
def test_nice_step(x, step):
    assert schematics.nice_step(x) == pytest.approx(step, rel=1e-12)


def test_drawings_run_on_given_axes():
    fig = plt.figure()
    ax3 = fig.add_subplot(1, 3, 1, projection="3d")
    schematics.draw_twisted_body(ax3, D, 0.5, 21)
    assert len(ax3.collections) == 1 and ax3.get_xlim() == pytest.approx((-0.03 * 96, 1.03 * 96))
    ax = fig.add_subplot(1, 3, 2)
    schematics.draw_root_section(ax, D, 0.5)
    assert ax.get_legend() is not None
    ax = fig.add_subplot(1, 3, 3)
    schematics.draw_section(ax, D, 0.5, show_load=True, title="t")
    schematics.draw_tip_section(ax, D)
    assert ax.get_xlim() == pytest.approx((-0.75 * D.diameter / MM, 0.75 * D.diameter / MM))
    plt.close(fig)
