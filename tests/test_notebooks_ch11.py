"""Beyond-the-thesis notebook ch11_regenerative: its parameters, bad input named, the numbers it records are the
package's, and a run at other parameters. The library itself is tested in tests/test_regen.py and
tests/test_delay*.py."""

import math
from pathlib import Path

import numpy as np
import pytest

from drillcore import Drill, lumped, orbit, regen
from drillcore.params import MM
from drillcore.repro import runs

ROOT = Path(__file__).resolve().parent.parent
STEM = "ch11_regenerative"


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="kc_factor must be > 1, got 1"):
        runs.check_parameters(STEM, {"kc_factor": 1})
    with pytest.raises(ValueError, match="r_n must be > 0, got 0"):
        runs.check_parameters(STEM, {"r_n": 0})
    with pytest.raises(ValueError, match="sim_revs must be >= 4, got 2"):
        runs.check_parameters(STEM, {"sim_revs": 2})
    with pytest.raises(ValueError, match="cutting_stiffness_N_per_mm must be a number"):
        runs.check_parameters(STEM, {"cutting_stiffness_N_per_mm": "stiff"})
    with pytest.raises(ValueError, match=r"kc_min_N_per_mm must be < kc_max_N_per_mm \(1000\), got 2000"):
        runs.check_parameters(STEM, {"kc_min_N_per_mm": 2000})
    with pytest.raises(ValueError, match="unknown parameter flank_friction"):
        runs.check_parameters(STEM, {"flank_friction": 0.1})


@pytest.mark.notebook
def test_bad_input_stops_the_notebook(notebook_error):
    err = notebook_error(STEM, min_rpm=30000.0)
    assert err == "ValueError: min_rpm must be < max_rpm (25000), got 30000"
    assert not (notebook_error.tmp_path / "runs").exists()


def _base(rec) -> regen.RegenParams:
    """The RegenParams of a record's "params" entry (orbit_* are the OrbitParams fields)."""
    p = rec["values"]["params"]
    drill = orbit.OrbitParams(**{k[6:]: v for k, v in p.items() if k.startswith("orbit_")})
    own = ("cutting_stiffness", "cross_coupling", "process_damping", "flank_friction", "lip_radius", "lip_angle")
    return regen.RegenParams(drill, **{k: p[k] for k in own})


def test_thesis_run_numbers_are_the_packages(results):
    rec = results(STEM)
    v = rec["values"]
    base = _base(rec)
    assert base.cutting_stiffness == pytest.approx(regen.LIP_CUTTING_STIFFNESS, rel=1e-12)
    assert base.cross_coupling == pytest.approx(regen.CROSS_COUPLING, rel=1e-12)
    # the engine's checks converge at second order to their exact values
    for c in v["engine_checks"]:
        e = np.asarray(c["errors"])
        assert e[-1] < 1e-3 * (1 if "turning" not in c["name"] else 5), c["name"]
        assert np.all(np.abs(np.log2(e[:-1] / e[1:]) - 2.0) < 0.1), c["name"]
    # the boundary: Brent's k_c at each speed, recomputed
    b = v["boundary"]
    i = [0, len(b["rpm"]) // 2, len(b["rpm"]) - 1]
    ref = regen.stability_boundary(base, np.asarray(b["rpm"])[i], regen.studies.KC_GRID, 4)
    assert np.asarray(b["critical"])[i] == pytest.approx(ref.critical, rel=1e-6)
    assert np.asarray(b["hole_lobes"])[i].tolist() == ref.hole_lobes.tolist()
    assert v["onset_backward_share"] == 1.0
    # the time domain against the linear prediction
    for c in v["linear_checks"]:
        L = c["linear"]
        assert c["growth_per_rev"] == pytest.approx(L["growth_per_rev"], rel=0.02)
        assert c["whirl_frequency"] == pytest.approx(L["whirl_frequency"], rel=1e-3)
        assert c["hole_lobes"] == L["hole_lobes"]
    # the two mechanisms: the thesis model round at lambda 0, three lobes at lambda 1; the regenerative one lobed
    for r in v["mechanisms"]["rows"]:
        assert r["thesis"]["lobes"] == 3 and r["thesis_lambda0"]["ron_lsc"] < regen.studies.ROUND
        assert r["regen"]["lobes"] == r["linear"]["hole_lobes"], r["rpm"]
    assert set(rec["claims"]) == {"11-lobes-need-the-modulation", "11-three-lobes-100-1000"}
    assert not any(c["holds"] for c in rec["claims"].values())
    three = v["three_lobe_speeds"]
    assert three and 4000.0 < min(three) <= max(three) < 8000.0


@pytest.mark.notebook
def test_run_at_other_parameters(run_notebook):
    """A coarse run at 6000 rpm with a given cutting stiffness and the flank's rubbing: its own folder, no thesis
    claims, and its numbers are the package's at those parameters."""
    rec = run_notebook(
        STEM,
        rpm=6000.0,
        cutting_stiffness_N_per_mm=20.0,
        process_damping_N=200.0,
        mu_f=0.1,
        n_speeds=3,
        n_kc=3,
        n_boundary=4,
        sim_revs=12,
    )
    v = rec["values"]
    assert rec["run_name"] == "test" and "claims" not in rec
    assert sorted(p.name for p in run_notebook.figures_dir.iterdir()) == [f"figure_B11.{i}.png" for i in range(1, 6)]
    base = _base(rec)
    assert base.cutting_stiffness == pytest.approx(20.0 / MM, rel=1e-12)
    assert (base.process_damping, base.flank_friction) == (200.0, 0.1)
    assert np.asarray(v["chart"]["spectral_radius"]).shape == (3, 3)
    d = v["detailed"]["prediction"]
    crit = regen.stability_boundary(base.replace(lam=0.0), [6000.0], regen.studies.KC_GRID, 4).critical[0]
    assert d["rpm"] == 6000.0 and d["cutting_stiffness"] == pytest.approx(1.5 * crit, rel=1e-9)
    assert math.isfinite(d["growth_per_rev"]) and d["growth_per_rev"] > 0.0


@pytest.mark.notebook
def test_run_at_the_10_mm_drill(own_drill_runs):
    """The shared own-drill run (tests/conftest.py): alpha, k and omega_n from the 10 mm drill's lumped model
    (section 4.5, drillcore.lumped), the lips at its radius, no thesis claims."""
    rec, status, _ = own_drill_runs[2][(STEM, "own10mm")]
    p = rec["values"]["params"]
    lp = lumped.lumped_parameters(Drill.from_thesis_units(80.0, 45.0, 10.0, 1.5))
    for key, ref in lp.to_record().items():
        got = rec["values"]["lumped"][key]
        assert got == (pytest.approx(ref, rel=1e-12) if isinstance(ref, float) else ref), key
    for key, ref in (("alpha", lp.alpha), ("k", lp.k), ("omega_n", lp.omega_n)):
        assert p[f"orbit_{key}"] == pytest.approx(ref, rel=1e-9), key
    assert p["lip_radius"] == pytest.approx(5e-3, rel=1e-12)
    assert p["cutting_stiffness"] == pytest.approx(regen.lip_cutting_stiffness(10e-3), rel=1e-12)
    assert "claims" not in rec
