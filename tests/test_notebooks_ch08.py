"""Beyond-the-thesis notebook (two-plane model): the numbers it records, and papermill runs at other parameters."""

import math
from pathlib import Path

import numpy as np
import pytest

from drillcore import Drill, modal, torsion
from drillcore import twisted as tw
from drillcore.params import MM
from drillcore.repro import runs

ROOT = Path(__file__).resolve().parent.parent
STEM = "ch08_two_plane"
M_STRIP = Drill().mass_per_length()


def test_thesis_numbers_come_out_of_the_single_plane_switch(results):
    rec = results(STEM)
    checks = rec["checks"]
    assert {
        "fig2.6-single-plane",
        "fig2.7-single-plane",
        "fig2.8-single-plane",
        "fig2.9-single-plane",
        "4.43-single-plane",
    } <= set(checks)
    for key, c in checks.items():
        assert not c["skipped"] and c["ok"], f"{key}: ours {c['ours']} vs thesis {c['thesis']}"


def test_recorded_numbers_are_the_models(results):
    v = results(STEM)["values"]
    d = Drill()
    assert np.allclose(v["tip_two_plane_m"], tw.tip_displacement(d), rtol=1e-12)
    assert np.allclose(v["tip_single_plane_m"], tw.tip_displacement(d, coupling=False), rtol=1e-12)
    assert np.allclose(v["frequencies_two_plane_Hz"], tw.natural_frequencies(d, M_STRIP, 4, method="ritz"), rtol=1e-9)
    assert np.allclose(v["frequencies_single_plane_Hz"], modal.natural_frequencies(d, M_STRIP, 2), rtol=1e-9)
    p4 = v["chapter4_parameters"]
    assert p4["two-plane"]["Kd_N_per_m"] == pytest.approx(tw.lateral_stiffness(d), rel=1e-12)
    assert p4["single-plane"]["Kd_N_per_m"] == pytest.approx(tw.lateral_stiffness(d, coupling=False), rel=1e-12)
    assert v["adopted_model"] == "two-plane"
    assert v["adopted_Kd_N_per_m"] == p4["two-plane"]["Kd_N_per_m"]
    # the physics the notebook reports: the single-plane drill is ~3.4 x too stiff and ~2 x too high in f1
    for p, s in v["phase_sweep_by_pitch_mm"].items():
        assert 2.5 < s["ratio_min"] < s["ratio_max"] < 4.6, p
    r = d.Iyy / d.Izz
    assert v["many_turn_ratio_limit"] == pytest.approx(0.5 * (math.sqrt(r) + 1 / math.sqrt(r)), rel=1e-12)
    for p, f in v["frequencies_by_pitch_Hz"].items():
        assert 1.8 < f["single"][0] / f["two"][0] < 2.1, p
    # under the physical reading of the characteristic phase both models are monotonic in L
    z = v["characteristic_zones"]
    assert z["single_physical"]["monotonic"] and z["two_physical"]["monotonic"]
    assert not z["single_thesis"]["monotonic"]


def test_recorded_table_of_differences_is_consistent(results):
    """Each row's error and agreement word follow from its two numbers (drillcore.twisted.Difference), the counts
    from the rows, and the many-turn limits are the uniform beams of drillcore.twisted.uniform_frequencies."""
    v = results(STEM)["values"]
    rows = v["differences"]
    for r in rows:
        d = tw.Difference(r["quantity"], r["single_plane"], r["two_plane"], r["thesis"], r["unit"])
        assert d.rel_err == pytest.approx(r["rel_err"], rel=1e-12) and d.agreement == r["agreement"], r["quantity"]
    assert v["difference_counts"] == tw.DifferenceTable.of([tuple(r[k] for k in ("quantity", "single_plane",
                                                             "two_plane")) for r in rows]).counts  # fmt: skip
    d = Drill()
    geo = tw.uniform_frequencies(d, M_STRIP, math.sqrt(d.Izz * d.Iyy), 2)
    assert v["many_turn_limits_Hz"]["single_plane"] == pytest.approx(geo, rel=1e-12)


def test_orbit_rerun_recorded(results):
    v = results(STEM)["values"]
    orb = v["orbit"]
    assert set(orb) == {"thesis Table 4.1", "single-plane", "two-plane"}
    p = v["chapter4_parameters"]["two-plane"]
    assert orb["two-plane"]["params"]["alpha"] == pytest.approx(p["alpha"], rel=1e-12)
    assert orb["two-plane"]["params"]["omega_n"] == pytest.approx(p["omega_n_rad_per_s"], rel=1e-12)
    for case in orb.values():
        assert np.isfinite(case["metrics"]["max_r"])


@pytest.mark.notebook
def test_papermill_single_plane_switch_and_other_pitch(run_notebook):
    rec = run_notebook(STEM, model="single-plane", pitch_mm=64.0)
    v = rec["values"]
    d = Drill(pitch=64 * MM)
    assert v["adopted_model"] == "single-plane"
    assert v["adopted_Kd_N_per_m"] == pytest.approx(tw.lateral_stiffness(d, coupling=False), rel=1e-12)
    assert v["adopted_omega_n_rad_per_s"] == pytest.approx(
        2 * math.pi * modal.natural_frequencies(d, M_STRIP, 1)[0], rel=1e-9
    )
    assert all(c["skipped"] for c in rec["checks"].values())
    written = sorted(p.name for p in run_notebook.figures_dir.glob("*.png"))
    assert written == [f"figure_B8.{i}.png" for i in range(1, 9)]


@pytest.mark.notebook
def test_papermill_isotropic_section_makes_the_models_agree(run_notebook):
    """Izz = Iyy: no product term, so the two models must give the same numbers."""
    rec = run_notebook(STEM, Izz_m4=50e-12, Iyy_m4=50e-12)
    v = rec["values"]
    assert np.allclose(v["tip_two_plane_m"], v["tip_single_plane_m"], rtol=1e-12, atol=1e-18)
    p4 = v["chapter4_parameters"]
    assert p4["two-plane"]["Kd_N_per_m"] == pytest.approx(p4["single-plane"]["Kd_N_per_m"], rel=1e-12)
    assert p4["two-plane"]["omega_n_rad_per_s"] == pytest.approx(p4["single-plane"]["omega_n_rad_per_s"], rel=1e-6)


def test_bad_model_switch_and_zero_force_are_refused():
    """F = 0 gave K_d = F / delta = nan in the record; now the parameter check refuses it (tests/test_own_drill.py
    runs that bad input in a kernel)."""
    with pytest.raises(ValueError, match="^model must be one of 'two-plane', 'single-plane', got 'three-plane'$"):
        runs.check_parameters(STEM, {"model": "three-plane"})
    with pytest.raises(ValueError, match="^load_N must be > 0, got 0$"):
        runs.check_parameters(STEM, {"load_N": 0})


@pytest.mark.notebook
def test_torsional_stiffness_too_small_for_a_work_stiffness(notebook_error):
    """K_w = K_t/r^2 - K_d <= 0: no lumped chapter-4 model; the error names the inputs and the least K_t."""
    msg = notebook_error(STEM, kt_Nm_per_rad=0.5)
    assert msg.startswith("ValueError: K_w = K_t/r^2 - K_d = ") and "(single-plane model)" in msg
    assert "kt_Nm_per_rad > K_d r^2 = " in msg and "diameter_mm" in msg


@pytest.mark.notebook
def test_papermill_at_the_10mm_drill(own_drill_runs):
    """Strip inertias, strip mass, lip radius D/2 and the chapter-5 fit K_t of the 10 mm drill; no comparison."""
    rec, status, _ = own_drill_runs[2][(STEM, "own10mm")]
    v = rec["values"]
    D, b = 10e-3, 1.5e-3
    d = Drill(diameter=D, length=80e-3, pitch=45e-3, web=b, Izz=D * b**3 / 12, Iyy=b * D**3 / 12)
    m = 7850.0 * D * b
    assert v["tip_two_plane_m"] == pytest.approx(tw.tip_displacement(d), rel=1e-9)
    assert v["frequencies_two_plane_Hz"] == pytest.approx(tw.natural_frequencies(d, m, 4, method="ritz"), rel=1e-9)
    assert v["frequencies_single_plane_Hz"] == pytest.approx(modal.natural_frequencies(d, m, 2), rel=1e-9)
    kt = torsion.drill_torsional_stiffness(10.0)
    assert kt.source == "fit" and v["Kt_Nm_per_rad"] == pytest.approx(kt.kt, rel=1e-12)
    for name, coupling in (("single-plane", False), ("two-plane", True)):
        p = v["chapter4_parameters"][name]
        Kd = tw.lateral_stiffness(d, coupling=coupling)
        assert p["Kd_N_per_m"] == pytest.approx(Kd, rel=1e-9)
        assert p["Kw_N_per_m"] == pytest.approx(kt.kt / 5e-3**2 - Kd, rel=1e-9)  # lip radius D/2 = 5 mm
        assert v["orbit"][name]["params"]["alpha"] == pytest.approx(p["alpha"], rel=1e-12)
    assert v["orbit"]["thesis Table 4.1"]["params"]["alpha"] == 200.0
    for case in v["orbit"].values():
        assert np.isfinite(case["metrics"]["max_r"]) and case["metrics"]["bounded"]
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
    assert status["figures"] == [f"figure_B8.{i}.png" for i in range(1, 9)]
