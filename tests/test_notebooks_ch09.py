"""Beyond-the-thesis notebook ch09_regime_maps: its parameters, bad input, and the chapter-4 claims it reads off
the maps (agreeing with single runs). The library itself is tested in tests/test_regimes.py."""

from pathlib import Path

import pytest

from drillcore import regimes
from drillcore.repro import runs

ROOT = Path(__file__).resolve().parent.parent
STEM = "ch09_regime_maps"


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="n_rpm must be an integer, got 'abc'"):
        runs.check_parameters(STEM, {"n_rpm": "abc"})
    with pytest.raises(ValueError, match="n_other must be >= 2, got 1"):
        runs.check_parameters(STEM, {"n_other": 1})


@pytest.mark.notebook
def test_bad_input_stops_the_notebook(notebook_error):
    assert notebook_error(STEM, boundary_steps=0) == "ValueError: boundary_steps must be >= 1, got 0"


def test_chapter4_claims_agree_on_the_map_and_in_single_runs(results):
    rec = results(STEM)
    v = rec["values"]
    for claim, c in v["speed_claims"].items():
        assert c["map"] and c["single_runs"], claim
    assert set(rec["claims"]) == {"9-three-lobes-100-1000", "9-unbounded-window-7000-9000", "9-no-contact-above-18000"}
    assert all(c["holds"] for c in rec["claims"].values())
    lo, hi = v["unbounded_window_rpm"]
    assert 5000 < lo < 8000 < hi < 12000
    assert v["single_runs"]["9000.0"] == {"contact": "unbounded", "lobes": -1, "whirl": "backward"}
    for name, m in v["maps"].items():
        assert m["classes"]["failed"] == 0, name
        assert sum(m["classes"].values()) == m["shape"][0] * m["shape"][1], name
    assert set(v["maps"]) == set(regimes.standard_maps(3, 2))
