"""Chapter 7's bookkeeping (drillcore.repro.conclusions): records read, parameters compared with the thesis's, each
conclusion's evidence and verdict, and the scorecard, on synthetic records (no notebook run needed)."""

import dataclasses
import json

import pytest

from drillcore.repro import catalogue, conclusions, runs


def chapter2_record(**parameters):
    """A chapter-2 record with one reproduced number and the length evidence of conclusion I."""
    check = {"ours": -2.69212e-5, "thesis": -2.6921e-5, "rel_err": 8e-6, "rtol": 1e-4, "ok": True, "skipped": False}
    return {
        "notebook": "ch02_static_bending",
        "parameters": parameters,
        "checks": {"fig2.6": {**check, "number_id": "fig2.6"}},
        "values": {
            "tip_deflection_m": -2.69212e-5,
            "lateral_stiffness_N_per_m": 37145.4,
            "characteristic_monotonic": {"physical": True, "thesis": False},
            "phase_extreme_deflections_m": {"56": [-3.2699e-5, -2.0536e-5], "32": [-2.9876e-5, -2.2905e-5]},
        },
    }


def chapter5_record():
    kt = {"10.5mm_cutting": 100.0, "10.5mm_opposite": 101.0, "11mm_cutting": 200.0, "11mm_opposite": 203.0}
    kt |= {"12mm_cutting": 300.0, "12mm_opposite": 302.0, "13mm_cutting": 400.0, "13mm_opposite": 401.0}
    return {"notebook": "ch05_torsion_tests", "parameters": {}, "checks": {}, "values": {"stiffness_Nm_rad": kt}}


def chapter6_record(always=True):
    claims = {
        "step_linear": {"max_mrad": 2.0, "peak_suppression": 0.0, "peak_suppression_quasi_static": 0.0},
        "step_nonlinear": {"max_mrad": 1.5, "peak_suppression": 0.25, "peak_suppression_quasi_static": 0.2},
    }
    c = dict(rpm=100.0, force_N=1.0, lam=1.0, always_smaller=always, mean_shift_relative=0.1, diff_min_mrad=-0.3)
    values = {"section_6_4": claims, "coupling": {"6.20": c, "6.3": c}}
    return {"notebook": "ch06_torsional_vibration", "parameters": {}, "checks": {}, "values": values}


def evidence(tmp_path, *records):
    for r in records:
        (tmp_path / f"{r['notebook']}.json").write_text(json.dumps(r))
    return conclusions.Evidence.load(tmp_path)


def test_result_dirs(tmp_path):
    assert conclusions.result_dirs() == (runs.thesis_results_dir(), runs.thesis_figures_dir())
    assert conclusions.result_dirs("mine") == (
        runs.runs_dir() / "mine" / "results",
        runs.runs_dir() / "mine" / "figures",
    )
    assert conclusions.result_dirs("mine", str(tmp_path), "f") == (tmp_path, type(tmp_path)("f"))


def test_run_status(tmp_path):
    res = tmp_path / "results"
    res.mkdir()
    assert conclusions.run_status(res, "ch07_conclusions") == []
    status = {"ch02_static_bending": {"state": "failed", "error": "ValueError"}, "ch07_conclusions": {"state": "x"}}
    (tmp_path / "status.json").write_text(json.dumps(status))
    assert conclusions.run_status(res, "ch07_conclusions") == [f"  {'ch02_static_bending':<28s} failed (ValueError)"]


def test_differs_from_thesis():
    assert conclusions.differs_from_thesis(chapter2_record()) == ""
    assert conclusions.differs_from_thesis(chapter2_record(length_mm=96, run_name="x")) == ""  # 96 == 96.0
    other = conclusions.differs_from_thesis(chapter2_record(length_mm=80.0, diameter_mm=10.0))
    assert other == "length_mm 80 (thesis 96), diameter_mm 10 (thesis 13)"
    assert conclusions.differs_from_thesis(chapter2_record(length_mm=True)) == "length_mm True (thesis 96)"


def test_evidence_without_records(tmp_path):
    ev = evidence(tmp_path)
    assert ev.missing == [1, 2, 3, 4, 5, 6] and ev.other_parameters == [] and ev.record(2) is None
    assert ev.chapter_table().splitlines()[-1] == "chapters without results: 1, 2, 3, 4, 5, 6"
    for fn in conclusions.CONCLUSIONS:
        c = fn(ev)
        assert c.verdict == "" and "no results record yet" in str(c)
    card = conclusions.scorecard(ev, tmp_path)
    rec = card.to_record()
    assert rec["chapters_missing_results"] == [1, 2, 3, 4, 5, 6]
    assert rec["scorecard"]["total"]["w"] == 0 and rec["scorecard"]["total"]["pe"] == 41
    assert "incomplete: no results yet for chapter(s) 1, 2, 3, 4, 5, 6" in str(card)


def test_conclusion_i_at_the_thesis_parameters(tmp_path):
    ev = evidence(tmp_path, chapter2_record())
    r = ev.record(2)
    assert r.thesis_evidence and r.note() == "" and r.value("lateral_stiffness_N_per_m") == 37145.4
    assert ev.ours("fig2.6") == -2.69212e-5 and ev.ours("fig2.6", 1) is None and ev.ours("nonsense") is None
    c = conclusions.conclusion_i(ev)
    text = str(c)
    assert c.number == "I" and c.chapter == 2
    assert c.verdict.startswith("verdict: SUPPORTED that stiffness depends on pitch and length")
    assert "tip deflection of the thesis drill at phase 0: -2.69212e-05 m; lateral stiffness Kd = 37.1454 N/mm" in text
    assert f"{32:12.0f} {29.876:17.3f} {22.905:18.3f} {29.876 / 22.905:7.3f}" in text
    assert c.lines[0].startswith("chapter-2 numbers: 1 reproduced")


def test_conclusion_i_at_other_parameters_is_a_verdict_on_that_drill(tmp_path):
    ev = evidence(tmp_path, chapter2_record(diameter_mm=10.0))
    assert ev.other_parameters == [2]
    c = conclusions.conclusion_i(ev)
    assert c.lines[0].startswith("  [chapter 2: this record is at other parameters than the thesis's (diameter_mm 10")
    assert c.verdict.startswith("verdict: for this run's drill (diameter_mm 10")  # the same test, on that drill
    (tmp_path / "t").mkdir()
    thesis = conclusions.conclusion_i(evidence(tmp_path / "t", chapter2_record()))
    assert c.verdict.split("): ", 1)[1] == thesis.verdict.removeprefix("verdict: ")
    assert "the run's drill" in str(c)
    assert "at other parameters than the thesis's" in str(conclusions.scorecard(ev, tmp_path))


def test_conclusion_ii_verdict_follows_the_spindle_speed(tmp_path):
    values = {"f1_Hz": 406.43, "f2_Hz": 2428.49, "length_mm": 100.0, "mass_per_length_kg_per_m": 0.2041}
    values |= {"mass_source": "strip", "chapter4": {"length_mm": 96.0, "f1_Hz": 440.22, "omega_n_rad_per_s": 2766.0}}
    ev = evidence(tmp_path, {"notebook": "ch03_modal", "parameters": {}, "checks": {}, "values": values})
    c = conclusions.conclusion_ii(ev)
    assert c.verdict.startswith("verdict: QUALIFIED — f1 (26413 rpm) is within reach")  # 4 f2/4 < 40000 rpm
    assert c.verdict.endswith("f2 is reachable by the 4x component")
    c = conclusions.conclusion_ii(ev, spindle_rpm=30000.0)
    assert c.verdict.startswith("verdict: SUPPORTED") and c.verdict.endswith("even for the 4x component")


def test_conclusion_iii_lists_the_derived_parameters_and_hole_metrics(tmp_path):
    values = {"cases": {"a": {"lobes_last": 3, "bounded": True, "rpm": 100.0}}}
    ev = evidence(tmp_path, {"notebook": "ch04_orbit", "parameters": {}, "checks": {}, "values": values})
    c = conclusions.conclusion_iii(ev)
    assert [ln.split()[0] for ln in c.lines[1:6]] == ["4.43", "4.44", "4.45", "4.46", "4.47"]
    assert c.lines[6:] == (f"  {'cases.a.bounded':<44s} True", f"  {'cases.a.lobes_last':<44s} 3")
    assert conclusions.scalars(ev.record(4), ["lobe"]) == [("cases.a.lobes_last", 3)]
    assert conclusions.scalars(None, ["lobe"]) == []


def test_conclusion_iv_differences_of_the_two_directions(tmp_path):
    c = conclusions.conclusion_iv(evidence(tmp_path, chapter5_record()))
    assert f"{'11.0':>6s} {200.0:12.3f} {203.0:12.3f} {1.5:+13.2f}%" in c.lines
    assert c.verdict.startswith("verdict: QUALIFIED — the two directions agree within 1.50 %, always the same sign")


def test_conclusion_v(tmp_path):
    c = conclusions.conclusion_v(evidence(tmp_path, chapter6_record()))
    assert c.verdict.startswith("verdict: SUPPORTED — the nonlinear stiffness lowers the peak twist by 25.0-25.0 %")
    assert [ln.split()[0] for ln in c.lines if ln.strip().startswith("6.")] == ["6.3", "6.20"]  # numeric order
    c = conclusions.conclusion_v(evidence(tmp_path, chapter6_record(always=False)))
    assert c.verdict.startswith("verdict: QUALIFIED") and "not always below the uncoupled" in c.verdict


def test_scorecard_matches_the_catalogue(tmp_path):
    ev = evidence(tmp_path, chapter2_record())
    card = conclusions.scorecard(ev, tmp_path)
    live = {s.chapter: s for s in catalogue.scorecard(ev.results, tmp_path)}
    assert list(card.rows) == [1, 2, 3, 4, 5, 6]
    assert card.rows[2].reproduced == live[2].numbers[catalogue.REPRODUCED] == 1
    assert card.rows[2].reproducible == live[2].figures.reproducible and card.rows[2].written == 0
    total = card.to_record()["scorecard"]["total"]
    assert total["n"] == sum(r.numbers for r in card.rows.values()) == card.total.numbers == 41
    assert card.to_record()["scorecard"]["2"] == dict(zip(["w", "r", "e", "n", "ok", "ex", "nr", "op", "pe"],
                                                          dataclasses.astuple(card.rows[2])))  # fmt: skip
    lines = str(card).splitlines()
    assert lines[0].split() == ["ch", "figures", "external", "numbers", "reproduced", "explained", "not", "repr.",
                                "open", "pending"]  # fmt: skip
    assert lines[7].endswith("total") and "numbers: 1 of 41 reproduced within tolerance" in str(card)


def test_missing_numbers_tsv_id_is_a_key_error(tmp_path):
    with pytest.raises(KeyError):
        evidence(tmp_path).by_id["not-an-id"]
