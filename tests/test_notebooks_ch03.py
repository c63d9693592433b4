"""Chapter 3 notebook: papermill runs at other parameters (the recorded numbers are the model's)."""

import math

import numpy as np
import pytest

from drillcore import Drill, modal, twisted
from drillcore.params import MM
from drillcore.repro import runs

STEM = "ch03_modal"
FIGURES = {
    "figure_3.1.png",
    "figure_3.2.png",
    "figure_3.3.png",
    "figure_B3.1.png",
    "figure_B3.2.png",
    "figure_B3.3.png",
}


@pytest.mark.notebook
def test_papermill_at_the_10mm_drill(own_drill_runs):
    """Strip inertias and strip mass of the 10 x 1.5 mm section, frequencies of that drill, no comparison."""
    rec, status, _ = own_drill_runs[2][(STEM, "own10mm")]
    v = rec["values"]
    D, b = 10e-3, 1.5e-3
    d = Drill(diameter=D, length=80e-3, pitch=45e-3, web=b, Izz=D * b**3 / 12, Iyy=b * D**3 / 12)
    m = 7850.0 * D * b
    assert v["mass_per_length_kg_per_m"] == pytest.approx(m, rel=1e-12)
    f = modal.natural_frequencies(d, m, 2)
    assert [v["f1_Hz"], v["f2_Hz"]] == pytest.approx(f, rel=1e-12)
    assert v["f3_Hz"] == pytest.approx(modal.natural_frequencies(d, m, 3)[2], rel=1e-12)
    assert v["sweep_peaks_Hz"][:2] == pytest.approx(f[:2], rel=1e-4)
    assert v["f_two_plane_Hz"] == pytest.approx(twisted.natural_frequencies(d, m, n_modes=4), rel=1e-9)
    assert v["chapter4"]["length_mm"] == 80.0  # chapter 4 takes the same drill
    assert v["chapter4"]["omega_n_rad_per_s"] == pytest.approx(2 * math.pi * f[0], rel=1e-9)
    assert v["kohring_drill"]["pitch_mm"] == pytest.approx(45.0 * 19.05 / 10.0, rel=1e-12)  # scaled from this drill
    assert "80.0" in v["phase_scan"] and "80.0" in v["two_plane_by_length"]
    assert {r["length_mm"] for r in v["mass_table"]} == {80.0, 96.0, 100.0}
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
    assert set(status["figures"]) == FIGURES


@pytest.mark.notebook
def test_papermill_at_other_parameters(run_notebook):
    rec = run_notebook(
        STEM,
        length_mm=96,
        pitch_mm=64,
        phase_deg=30,
        mass_per_length_kg_per_m=0.3,
        sweep_max_Hz=4000.0,
        sweep_points=401,
    )
    d = Drill(length=96 * MM, pitch=64 * MM)
    v = rec["values"]
    f = modal.natural_frequencies(d, 0.3, 2, np.radians(30))
    assert v["mass_per_length_kg_per_m"] == 0.3
    assert v["f1_Hz"] == pytest.approx(f[0], rel=1e-12, abs=0) and v["f2_Hz"] == pytest.approx(f[1], rel=1e-12, abs=0)
    assert v["sweep_peaks_Hz"][:2] == pytest.approx(f, rel=1e-4, abs=0)
    assert v["chapter4"]["omega_n_rad_per_s"] == pytest.approx(
        2 * math.pi * f[0], rel=1e-12, abs=0
    )  # L is already 96 mm
    assert all(c["skipped"] for c in rec["checks"].values())
    assert v["f_two_plane_Hz"] == pytest.approx(twisted.natural_frequencies(d, 0.3, n_modes=4), rel=1e-12, abs=0)
    assert {p.name for p in run_notebook.figures_dir.glob("*.png")} == FIGURES


@pytest.mark.notebook
def test_papermill_untwisted_with_automatic_sweep(run_notebook):
    rec = run_notebook(STEM, pitch_mm=math.inf, density_kg_per_m3=8000.0, sweep_max_Hz=0.0, sweep_points=301)
    v = rec["values"]
    m = 8000.0 * 13e-3 * 2e-3
    exact = modal.uniform_cantilever_frequencies(0.1, 210e9 * 8e-12, m, 2)
    assert v["mass_per_length_kg_per_m"] == pytest.approx(m, rel=1e-12, abs=0)
    assert [v["f1_Hz"], v["f2_Hz"]] == pytest.approx(exact, rel=1e-7, abs=0)
    assert len(v["sweep_peaks_Hz"]) == 2 and v["sweep_peaks_Hz"] == pytest.approx(exact, rel=1e-4, abs=0)
    assert v["f2_over_f1"] == pytest.approx((1.87510407 / 4.69409113) ** -2, rel=1e-7, abs=0)


@pytest.mark.parametrize(
    "name, value, message",
    [
        ("length_mm", "abc", "length_mm must be a number, got 'abc'"),
        ("length_mm", -80, "length_mm must be > 0, got -80"),
        ("mass_per_length_kg_per_m", -0.2, "mass_per_length_kg_per_m must be >= 0, got -0.2"),
        ("sweep_points", 3, "sweep_points must be >= 11, got 3"),
        ("load_N", 0.0, "load_N must be > 0, got 0"),
        ("phase_deg", math.nan, "phase_deg must be a number, got nan"),
    ],
)
def test_bad_parameters_are_refused(name, value, message):
    """What the notebook's runs.start raises (a kernel run of a bad input is in tests/test_own_drill.py)."""
    with pytest.raises(ValueError) as e:
        runs.check_parameters(STEM, {name: value})
    assert str(e.value) == message


@pytest.mark.notebook
def test_papermill_sweep_below_f1_is_refused(notebook_error):
    assert notebook_error(STEM, sweep_max_Hz=300.0).startswith("ValueError: sweep_max_Hz must exceed f1 = 406.4 Hz")
