"""Chapter 2 notebook: the numbers it records, and a papermill run at other parameters."""

import math

import numpy as np
import pytest
from conftest import chapter_ids

from drillcore import Drill, static
from drillcore.params import MM

STEM = "ch02_static_bending"
# Thesis numbers our computation does not reproduce, each explained in REPRODUCTION.md (discrepancies/ch02.md)
KNOWN_DIFFERENCES = {"2.5-phase-max", "2.5-phase-min", "2.17-G-P32"}


def test_every_chapter2_number_is_checked_and_within_tolerance(results, thesis_checks):
    checks = thesis_checks(results(STEM), chapter_ids("2."), KNOWN_DIFFERENCES, "ch02.md")
    # tip deflections reproduce to better than 0.01 %
    for key in ("fig2.6", "fig2.7", "fig2.8", "fig2.9", "fig2.10", "fig2.12", "fig2.13"):
        assert abs(checks[key]["rel_err"]) < 1e-4


def test_recorded_tip_deflection_is_the_model(results):
    rec = results(STEM)
    assert rec["values"]["tip_deflection_m"] == pytest.approx(static.tip_deflection(Drill()), rel=1e-12, abs=0)
    assert rec["values"]["characteristic_monotonic"] == {"thesis": False, "acute": False, "physical": True}


@pytest.mark.notebook
def test_papermill_at_other_parameters(run_notebook):
    rec = run_notebook(STEM, pitch_mm=64, phase_deg=30, length_mm=120)
    d = Drill(pitch=64 * MM, length=120 * MM)
    assert rec["values"]["tip_deflection_m"] == pytest.approx(
        static.tip_deflection(d, np.radians(30)), rel=1e-12, abs=0
    )
    assert all(c["skipped"] for c in rec["checks"].values())
    written = sorted(p.name for p in run_notebook.figures_dir.glob("*.png"))
    assert len(written) == 27


@pytest.mark.notebook
def test_papermill_untwisted(run_notebook):
    rec = run_notebook(STEM, pitch_mm=math.inf)
    assert rec["values"]["tip_deflection_m"] == pytest.approx(-(0.096**3) / (3 * 210e9 * 8e-12), rel=1e-12, abs=0)


@pytest.mark.notebook
def test_papermill_at_your_drill(own_drill_runs):
    """The 10 mm drill: the inertias follow its 10 x 1.5 mm strip, not the 13 mm drill's stated values."""
    rec, status, _ = own_drill_runs[2][(STEM, "own10mm")]
    assert len(status["figures"]) == 27
    d = Drill.from_thesis_units(diameter_mm=10, pitch_mm=45, length_mm=80, web_mm=1.5)
    assert d.Izz == pytest.approx(10e-3 * 1.5e-3**3 / 12, rel=1e-14, abs=0)
    assert rec["values"]["tip_deflection_m"] == pytest.approx(static.tip_deflection(d), rel=1e-12, abs=0)
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
