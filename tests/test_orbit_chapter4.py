"""The chapter-4 reproduction helpers (drillcore.repro.ch04_cases, ch04_claims, ch04_figures) on small
synthetic inputs: the claims as Claim objects, the run cache and its convergence check, the tables, the
parameter choices and the figures."""

import math
import warnings

import matplotlib.pyplot as plt
import numpy as np
import pytest

from drillcore import orbit
from drillcore.orbit import OrbitParams
from drillcore.params import Drill
from drillcore.repro import ch04_cases as ch4
from drillcore.repro import ch04_claims, runs, thesis
from drillcore.repro import ch04_figures as ch4f
from drillcore.repro.report import Claim

R13 = orbit.THESIS_LIP_RADIUS


# --- the claims --------------------------------------------------------------------------------------
def _row(rpm=100.0, **kw):
    base = {
        "rpm": rpm,
        "lobes_last": 3,
        "a3_um": 1.0,
        "ron_lsc_um": 1.0,
        "polygonality": 0.1,
        "lobes_steady": [3],
        "ron_spread_steady": 0.0,
        "offset_max_steady_um": 0.0,
        "offset_max_um": 0.0,
        "lobes_over_revs": [3],
        "ron_spread": 0.0,
        "offset_first_um": 0.0,
    }
    return {**base, **kw}


def _speed_rows(**by_rpm):
    return [_row(N, **by_rpm.get(str(int(N)), {})) for N in sorted(ch4.SPEEDS)]


def _claims(rows_f=None, rows_lam=None, rows_comb=None, rows_n=None):
    rows_f = rows_f or [_row(a3_um=a) for a in (1, 2, 3, 4, 5, 6)]
    rows_lam = rows_lam or [_row(a3_um=a) for a in (1, 2, 3, 4, 5)]
    rows_comb = rows_comb or [_row(ron_lsc_um=r) for r in (1, 2, 3)]
    rows_n = rows_n or _speed_rows()
    return {c.key: c for c in ch04_claims.claims(rows_f, rows_lam, rows_comb, rows_n)}


def test_claims_are_claim_objects_with_evidence():
    c = _claims()
    assert list(c) == [
        "4.6.4-lobes-grow-with-force",
        "4.6.4-lobes-grow-with-lambda",
        "4.6.4-unevenness-grows-with-force",
        "4.6.6.1-three-lobes-low-speed",
        "4.6.6.2-polygonal-mid-speed",
        "4.6.6.3-shape-changes-10000-14000",
        "4.6.6.3-shape-changes-18000-25000",
        "4.6.6.3-centre-wanders-steady",
        "4.6.6.3-centre-wanders-start-up",
    ]
    for key, claim in c.items():
        assert isinstance(claim, Claim) and key.startswith(claim.section + "-")
    f = c["4.6.4-lobes-grow-with-force"]
    assert f.holds and f.evidence.endswith("1.0000, 2.0000, 3.0000, 4.0000, 5.0000, 6.0000")
    assert f.line().startswith("   agrees  4.6.4 three lobes more prominent as F grows: ")
    assert c["4.6.6.1-three-lobes-low-speed"].holds  # every row three-lobed
    # flat polygonality, no change with depth, no wandering: those claims do not hold
    for key in ("4.6.6.2-polygonal-mid-speed", "4.6.6.3-shape-changes-10000-14000", "4.6.6.3-centre-wanders-steady"):
        assert not c[key].holds, key


def test_claims_follow_their_criteria():
    # a3 not increasing with F, a four-lobed force case
    rows_f = [_row(a3_um=a) for a in (1, 2, 3, 3, 5, 6)]
    assert not _claims(rows_f=rows_f)["4.6.4-lobes-grow-with-force"].holds
    rows_f = [_row(a3_um=a, lobes_last=4 if a == 2 else 3) for a in (1, 2, 3, 4, 5, 6)]
    assert not _claims(rows_f=rows_f)["4.6.4-lobes-grow-with-force"].holds
    assert not _claims(rows_comb=[_row(ron_lsc_um=r) for r in (3, 2, 1)])["4.6.4-unevenness-grows-with-force"].holds
    # sharper at 3000 and 6000 rpm than anywhere at <= 1000 rpm
    rows_n = _speed_rows(**{"3000": {"polygonality": 0.5}, "6000": {"polygonality": 0.4}})
    assert _claims(rows_n=rows_n)["4.6.6.2-polygonal-mid-speed"].holds
    # the shape changes with depth: several lobe counts at 10000 rpm, a spread at 14000 rpm
    rows_n = _speed_rows(**{"10000": {"lobes_steady": [2, 3]}, "14000": {"ron_spread_steady": 0.06}})
    assert _claims(rows_n=rows_n)["4.6.6.3-shape-changes-10000-14000"].holds
    # the centre wanders above 0.1 um at all of 18000-25000 rpm, or not
    wander = {str(N): {"offset_max_um": 0.2, "offset_max_steady_um": 0.2} for N in (18000, 20000, 25000)}
    c = _claims(rows_n=_speed_rows(**wander))
    assert c["4.6.6.3-centre-wanders-steady"].holds and c["4.6.6.3-centre-wanders-start-up"].holds
    wander["20000"] = {"offset_max_um": 0.05}
    assert not _claims(rows_n=_speed_rows(**wander))["4.6.6.3-centre-wanders-start-up"].holds


def test_a_case_that_left_the_hole_fails_its_claims():
    """A row without hole metrics (the orbit left before one revolution) reads as NaN: the claim does not hold."""
    rows_f = [_row(a3_um=a) for a in (1, 2, 3, 4, 5)] + [{"rpm": 100.0, "note": "left"}]
    assert not _claims(rows_f=rows_f)["4.6.4-lobes-grow-with-force"].holds
    rows_n = _speed_rows()
    rows_n[-1] = {"rpm": 25000.0, "note": "less than one revolution"}
    assert "25000 rpm: less than one revolution" in ch04_claims.high_speed_text(rows_n)


# --- parameters ---------------------------------------------------------------------------------------
def test_simulation_values_sources():
    given = {"alpha": None, "k_N_per_mm": None, "omega_n_rad_per_s": None}
    der = orbit.derived_parameters()
    sim, source, said, word = ch4.simulation_values(given, der, False, True)
    assert sim == {"alpha": 200.0, "k_N_per_mm": 129.9, "omega_n_rad_per_s": 2000.0} and word == "Table 4.1"
    assert said == "alpha, k, omega_n: Table 4.1 (the thesis drill)"
    sim, source, said, word = ch4.simulation_values(given, der, True, True)
    assert sim["alpha"] == der.alpha and sim["k_N_per_mm"] == der.k / 1e3 and word == "derived"
    assert said == "alpha, k, omega_n: derived from the thesis drill (use_derived)"
    sim, source, said, word = ch4.simulation_values({**given, "alpha": 150.0}, der, False, True)
    assert source == {"alpha": "given", "k_N_per_mm": "Table 4.1", "omega_n_rad_per_s": "Table 4.1"}
    assert said.endswith("; the others Table 4.1 at the thesis drill")


def test_warn_outside_table_and_thesis_drill():
    with pytest.warns(UserWarning, match="rpm = 30000 is outside 100-25000"):
        ch4.warn_outside_table(30000.0, 1.0, 1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ch4.warn_outside_table(100.0, 1.0, 1.0)

    def run(*differs):
        return runs.Run("ch04_orbit", {}, "x", differs)

    assert ch4.is_thesis_drill(run(("imbalance_N", 2.0, 1.0)))
    assert not ch4.is_thesis_drill(run(("diameter_mm", 10.0, 13.0)))
    assert not ch4.is_thesis_drill(run(("density_kg_per_m3", 8000.0, 7850.0)))


def test_derived_table_and_frequencies_text():
    der = orbit.derived_parameters()
    text = ch4.derived_table(der, True)
    assert text.splitlines()[0].split() == ["quantity", "derived", "section", "4.5", "Table", "4.1"]
    assert f"{thesis.value('4.47'):14.6g}" in text and "Table 4.1 rounds alpha" in text
    assert ch4.derived_table(der, False, "K_t note").splitlines()[0] == "K_t note"
    f = ch4.frequencies_text(OrbitParams(), True)
    assert "(omega_n came from 333 Hz; ratio" in f and "backward-whirl growth rate" in f


def test_thesis_cases():
    cs = ch4.thesis_cases(OrbitParams(), 100.0, 1.0, 1.0)
    assert [p.force for p in cs.force.values()] == [0.2, 0.5, 1.0, 1.5, 2.0, 3.0]
    assert all(p.force == 0.2 for p in cs.lam.values()) and all(p.lam == 3.0 for p in cs.comb.values())
    assert len(cs.all()) == 27 and len({(p.rpm, p.force, p.lam) for p in cs.all()}) == 25
    assert [p.rpm for p in cs.by_speed()] == sorted(ch4.SPEEDS)
    assert cs.whirl.rpm == 9000.0


# --- the run cache ---------------------------------------------------------------------------------------
def test_convergence_word():
    assert ch4.Convergence(1e-9, None, 2400.0).word() == "< 1e-8"
    assert ch4.Convergence(1e-7, None, 2400.0).word() == "< 1e-6"
    assert ch4.Convergence(1e-3, 1234.7, 2400.0).word() == "sensitive (chaotic) after tau = 1234"


def test_case_runner_caches_checks_and_summarises(capsys):
    runner = ch4.CaseRunner(600.0, 1e-9, True, R13, orbit.LIP_ANGLE)
    p = OrbitParams(rpm=300.0)
    res = runner.run(p)
    assert runner[p.replace()] is res  # cached by (rpm, force, lambda)
    c = runner.conv[(300.0, 1.0, 1.0)]
    assert c.horizon_tau is None and c.max_dxdy < 1e-6 and c.compared_to_tau == 600.0
    assert "< 1e-" in runner.run_all([p]).splitlines()[1]
    rec = runner.convergence_record([p])
    assert rec[p.label()]["n_steps"] == res.n_steps
    assert runner.convergence_text(rec).endswith("whole span: True")
    s = runner.summary(p)
    h = runner.hole(p)
    assert s["revolutions"] == h.n_revolutions and s["lobes_last"] == h.last.lobes
    assert s["ron_mz_um"] == h.last.ron_mz / 1e-6 and s["lobes_over_revs"]
    rows = runner.table("t", [p])
    assert rows == [s] and "t\n" in capsys.readouterr().out
    single, line = runner.single_record(p, {"alpha": "Table 4.1"}, 90.0)
    assert single["lip_radius_mm"] == 6.5 and line.startswith(p.label() + ": bounded = True")


def test_case_runner_reports_an_orbit_that_leaves_the_hole(capsys):
    runner = ch4.CaseRunner(600.0, 1e-9, True, R13, orbit.LIP_ANGLE)
    p = OrbitParams(rpm=9000.0, force=1.0)
    res = runner.run(p)
    assert "warning: unbounded orbit" in capsys.readouterr().out
    assert not res.bounded and runner.conv[(9000.0, 1.0, 1.0)].compared_to_tau < res.tau_stop
    s = runner.summary(p)
    assert s["tau_stop"] == res.tau_stop and s["bounded"] is False


def test_second_route_and_bounded_scan():
    res = orbit.simulate(OrbitParams(rpm=1000.0), 100.0, n_out=2)
    assert ch4.second_route(res, 100.0) < 1e-6
    scan = ch4.bounded_scan(OrbitParams(), (1000.0, 9000.0), tau_end=300.0)
    assert scan == [(1000.0, True), (9000.0, False)]


# --- the figures -------------------------------------------------------------------------------------------
@pytest.fixture
def figdir(tmp_path, monkeypatch):
    monkeypatch.setenv("DRILLCORE_FIGURE_LOG", "")
    monkeypatch.setenv("DRILLCORE_FIGURES", str(tmp_path))
    yield tmp_path
    plt.close("all")


def test_case_and_window_figures_are_written(figdir):
    opts = ch4f.FigureOptions(radius=R13, lip_angle=orbit.LIP_ANGLE, show_inline=False)
    res = orbit.simulate(OrbitParams(rpm=14000.0), 100.0, n_out=2)
    ch4f.case_figures(res, "4.83", opts, kinds=("traj", "locus", "locus3d"))
    assert sorted(p.name for p in figdir.glob("*.png")) == ["figure_4.83.png", "figure_4.84.png", "figure_4.85.png"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)
        gone = orbit.simulate(OrbitParams(rpm=14000.0, force=30.0), 100.0, n_out=2)
    windows = {"4.85.1": (10, 20, "circular"), "4.85.8": (80, 90, "elliptical")}
    rows = ch4f.window_figures(windows, {"4.85.1": res, "4.85.8": gone}.get, opts)
    assert rows["4.85.1"]["shape"] in ("circular", "elliptical", "three-lobed") and rows["4.85.1"]["window"] == [10, 20]
    assert rows["4.85.8"]["shape"] is None and rows["4.85.8"]["tau_stop"] == gone.tau_stop
    assert (figdir / "figure_4.85.8.png").is_file()
    assert not plt.get_fignums()  # show_inline off: every figure closed once written


def test_schematics_are_written(figdir):
    text = ch4f.schematics(OrbitParams(), Drill(), False)
    assert sorted(p.name for p in figdir.glob("*.png")) == [f"figure_{n}.png" for n in ch4f.SCHEMATICS]
    p = OrbitParams()
    Frn = p.b * p.k * p.delta * 0.5
    assert f"F_r = {Frn:.3f} N" in text and f"F_f = {p.mu * Frn:.3f} N" in text
    assert math.isclose(Frn, 0.5 * p.b * 129.9e3 * 40e-6)


def test_single_case_figure_is_not_written(figdir):
    opts = ch4f.FigureOptions(radius=R13, lip_angle=orbit.LIP_ANGLE)
    fig = ch4f.single_case_figure(orbit.simulate(OrbitParams(rpm=3000.0), 100.0, n_out=2), opts)
    assert len(fig.axes) == 3 and fig.axes[2].get_title().startswith("hole profile, revolution")
    assert not list(figdir.glob("*.png"))
    assert np.isfinite(fig.axes[2].get_lines()[0].get_ydata()).all()
