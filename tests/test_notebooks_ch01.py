"""Chapter-1 notebook: its parameters, a bad input, and a run at another drill (papermill, as your run)."""

import math

import pytest

from drillcore.repro import runs

STEM = "ch01_introduction"


def test_bad_pitch_is_named_as_typed():
    with pytest.raises(ValueError, match="^pitch_mm must be a number, got 'abc'$"):
        runs.check_parameters(STEM, {"pitch_mm": "abc"})


@pytest.mark.notebook
def test_ch01_at_the_10mm_drill(own_drill_runs):
    rec, status, _ = own_drill_runs[2][(STEM, "own10mm")]
    v = rec["values"]
    D, b, P, L = 10e-3, 1.5e-3, 45.0, 80.0
    assert v["beta_rad_per_m"] == pytest.approx(2 * math.pi / (P * 1e-3), rel=1e-12)
    assert v["helix_angle_deg"] == pytest.approx(math.degrees(math.atan(math.pi * 10.0 / P)), rel=1e-12)
    assert v["twist_over_length_deg"] == pytest.approx(360.0 * L / P, rel=1e-12)
    assert v["strip_Izz_m4"] == pytest.approx(D * b**3 / 12, rel=1e-12)
    assert v["strip_Iyy_m4"] == pytest.approx(b * D**3 / 12, rel=1e-12)
    assert v["helix_angle_deg_for_chapter2_pitches"]["56"] == pytest.approx(
        math.degrees(math.atan(math.pi * 10.0 / 56.0)), rel=1e-12
    )
    assert v["drawing_moment_error"] < 1e-12
    assert all(c["skipped"] for c in rec["checks"].values())  # ch01 makes no thesis comparison at all
    assert rec["run_name"] == "own10mm" and status["figures"] == ["figure_1.2.png"]
