"""Beyond-the-thesis notebook ch10_fluted_section: the numbers it records are the package's, and a run at another drill."""

from pathlib import Path

import pytest

from drillcore import Drill, fluted, torsion
from drillcore.repro import ch10_claims, runs

ROOT = Path(__file__).resolve().parent.parent
STEM = "ch10_fluted_section"


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="flute must be one of"):
        runs.check_parameters(STEM, {"flute": "elliptic"})
    with pytest.raises(ValueError, match="web_mm must be < diameter_mm"):
        runs.check_parameters(STEM, {"web_mm": 13.0})
    with pytest.raises(ValueError, match="test_length_mm must be > 0"):
        runs.check_parameters(STEM, {"test_length_mm": -5})


def test_thesis_run_numbers_are_the_packages(results):
    rec = results(STEM)
    v = rec["values"]
    for key, c in rec["checks"].items():  # the strip reproduces section 4.5
        assert not c["skipped"] and c["ok"], key
    for s in fluted.FLUTES:
        sd = fluted.section_drill(s)
        assert v["sections"][s]["I_min_m4"] == pytest.approx(sd.drill.Izz, rel=1e-9)
        assert v["sections"][s]["I_max_m4"] == pytest.approx(sd.drill.Iyy, rel=1e-9)
        assert v["sections"][s]["J_m4"] == pytest.approx(sd.properties.J, rel=1e-9)
        assert v["run_flags"][s] == ch10_claims.section_flags(sd)
        for m in fluted.MODELS:
            ref = fluted.chapter4_parameters(sd, torsion.measured_kt(13.0), m)
            got = v["chapter4_parameters"][s][m]
            for k, key in (
                ("Kd", "Kd_N_per_m"),
                ("omega_n", "omega_n_rad_per_s"),
                ("alpha", "alpha"),
                ("k", "k_N_per_m"),
            ):
                assert got[key] == pytest.approx(getattr(ref, k), rel=1e-9), (s, m, k)
            assert got["f0"] == pytest.approx(0.2 / (ref.k * 0.04e-3), rel=1e-9)
    table = fluted.predict_torsion_tests()
    for row, ref in zip(v["kt_table"], table.rows):
        assert (row["diameter_mm"], row["flute"]) == (ref.diameter_mm, ref.flute)
        assert row["kt_small_twist"] == pytest.approx(ref.kt_predicted, rel=1e-9)
    hole = v["orbit_holes"]["circular, single-plane | F = 0.2 N"]
    assert hole["lobes"] == 3 and hole["contact_fraction"] == 0.0
    assert v["claim_counts"]["10-three-lobes-fig-4.6"] == {
        "thesis_parameters": True,
        "real_section_cases": 4,
        "n_cases": 4,
    }
    assert rec["claims"]["10-three-lobes-fig-4.6"]["holds"] and not rec["claims"]["10-Kd-within-10-percent"]["holds"]


@pytest.mark.notebook
def test_run_at_the_10_mm_drill(own_drill_runs):
    """The shared own-drill run (tests/conftest.py): both flute forms of the 10 x 1.5 mm section, its K_t from
    the chapter-5 fit, no thesis comparison, no claim verdicts."""
    rec, status, _ = own_drill_runs[2][(STEM, "own10mm")]
    v = rec["values"]
    assert rec["checks"] and all(c["skipped"] for c in rec["checks"].values())
    assert "claims" not in v and "claims" not in rec and "claim_counts" not in v
    assert set(v["sections"]) == {"strip", "circular", "straight-lip"}
    sd = fluted.section_drill("circular", Drill.from_thesis_units(80.0, 45.0, 10.0, 1.5))
    assert v["sections"]["circular"]["I_min_m4"] == pytest.approx(sd.drill.Izz, rel=1e-9)
    assert v["sections"]["strip"]["I_min_m4"] == pytest.approx(10e-3 * 1.5e-3**3 / 12, rel=1e-12)
    c4 = v["chapter4_parameters"]["circular"]["single-plane"]
    kt = torsion.drill_torsional_stiffness(10.0).kt
    assert c4["Kt_Nm_per_rad"] == pytest.approx(kt, rel=1e-12)
    assert c4["Kd_N_per_m"] == pytest.approx(fluted.chapter4_parameters(sd, kt).Kd, rel=1e-9)
    assert status["figures"] == [f"figure_B10.{i}.png" for i in range(1, 7)]
