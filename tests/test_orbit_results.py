"""drillcore.orbit's typed results: the dataclasses, their records and their plot methods."""

import dataclasses
import math
import warnings

import matplotlib.pyplot as plt
import numpy as np
import pytest

from drillcore import modal, orbit
from drillcore.orbit import OrbitParams, simulate
from drillcore.params import Drill

R13 = orbit.THESIS_LIP_RADIUS


@pytest.fixture(scope="module")
def res100():
    return simulate(OrbitParams(rpm=100.0, force=1.0, lam=1.0), 2400.0, n_out=2)


@pytest.fixture(scope="module")
def whirl():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", orbit.UnboundedOrbitWarning)
        return simulate(OrbitParams(rpm=9000.0, force=1.0, lam=1.0), 600.0, n_out=2)


def test_defaults_are_the_chapter_4_base_case():
    """OrbitParams' force is the notebook's 1 N (the speed sweep of 4.6.6), in both constructors."""
    assert OrbitParams().force == 1.0 == OrbitParams.from_thesis_units().force
    assert OrbitParams.from_thesis_units() == OrbitParams()
    assert R13 == Drill().diameter / 2 == 6.5e-3


def test_omega_n_is_modal_first_frequency():
    d = orbit.derived_parameters()
    drill = Drill()
    assert d.omega_n == modal.first_natural_frequency_rad_s(drill, drill.mass_per_length(), 0.0)
    assert d.omega_n_source == "chapter 3's eigenproblem, m = 0.2041 kg/m"
    rec = d.to_record()
    assert rec["omega_n_rad_per_s"] == d.omega_n and rec["Kd_N_per_m"] == d.Kd and rec["model"] == "single-plane"


def test_model_frequencies_result():
    p = OrbitParams()
    mf = orbit.model_frequencies(p)
    assert dataclasses.is_dataclass(mf) and isinstance(mf.resonance_rpm, tuple)
    with pytest.raises(dataclasses.FrozenInstanceError):
        mf.free_tau = 1.0
    r = mf.to_record()
    assert r["free_Hz"] == mf.free_Hz == pytest.approx(mf.free_rad_s / (2 * math.pi), rel=1e-15)
    assert r["resonance_rpm"] == dict(zip(("rho", "4rho", "2rho"), mf.resonance_rpm))
    assert mf.resonance_rpm[1] == pytest.approx(mf.resonance_rpm[0] / 4, rel=1e-15)
    assert mf.table().splitlines()[1].split()[0] == "rho"


def test_orbit_result_is_frozen_and_keeps_its_pieces(res100):
    with pytest.raises(dataclasses.FrozenInstanceError):
        res100.bounded = False
    assert res100.tau.size == 2 and res100.tau_end == 2400.0
    assert all(isinstance(s, orbit.FreeFlight) for s in res100.free_flights)
    # the window contact fraction: the whole span is the default contact fraction
    assert res100.contact_fraction(0.0, res100.tau_stop) == pytest.approx(res100.contact_fraction(), abs=1e-12)
    assert 0.0 <= res100.contact_fraction(1200.0, 2400.0) <= 1.0


def test_region_model_particular_solution_is_the_free_steady_state():
    p = OrbitParams()
    z, _ = orbit.RegionModel(p).particular(np.array([0.0, 1.0]))
    assert np.allclose(z, orbit.free_steady_state(p, [0.0, 1.0]), rtol=0, atol=0)


def test_hole_metrics_result(res100):
    prof = orbit.hole_profile(res100, *orbit.revolutions(res100)[-1], radius=R13)
    m = orbit.hole_metrics(prof)
    assert isinstance(m, orbit.HoleMetrics) and m.lobes == 3 and m.a3 == m.harmonics[3]
    rec = m.to_record()
    assert set(rec) == {
        "mean_deviation",
        "lobes",
        "lobe_amplitude",
        "harmonics",
        "ron_lsc",
        "centre",
        "offset",
        "polygonality",
        "ron_mz",
        "centre_mz",
    }
    bare = orbit.hole_metrics(prof, minimum_zone_fit=False)
    assert bare.ron_mz is None and "ron_mz" not in bare.to_record()
    assert m == orbit.hole_metrics(prof)  # comparable (tests/test_explore.py compares two)


def test_hole_history_and_orbit_shape_results(res100):
    h = orbit.hole_history(res100, radius=R13)
    assert h.n_revolutions == 2 and h.centre.shape == (2, 2) and h.last.ron_mz is not None
    assert h.to_record()["last"] == h.last.to_record()
    s = orbit.orbit_shape(res100, 1200.0, 2400.0)
    assert isinstance(s, orbit.OrbitShape) and len(s.harmonics) == 4
    assert s.to_record()["shape"] == s.shape and s.to_record()["centroid"] == list(s.centroid)


def test_reference_orbit_result():
    p = OrbitParams(force=0.2, lam=5.0)
    t = np.linspace(0.0, 50.0, 11)
    ref = orbit.simulate_reference(p, 50.0, t)
    assert isinstance(ref, orbit.ReferenceOrbit) and ref.bounded and ref.x.size == 11
    assert set(ref.to_record()) == {"tau", "x", "y", "vx", "vy", "nfev", "n_steps", "bounded"}


def test_plot_trajectory_draws_the_orbit_and_the_wall(res100, whirl):
    fig, ax = plt.subplots()
    t = res100.plot_trajectory(ax, 0.0, 600.0, n=601)
    assert t[0] == 0.0 and t[-1] == 600.0
    orbit_line, wall = ax.get_lines()
    z, _ = res100.evaluate(t)
    assert np.array_equal(orbit_line.get_xdata(), z.real) and orbit_line.get_linewidth() == 0.5
    assert np.allclose(np.hypot(wall.get_xdata(), wall.get_ydata()), 1.0)
    assert ax.get_xlabel() == "x = X/delta" and ax.get_legend() is not None
    fig2, ax2 = plt.subplots()
    whirl.plot_trajectory(ax2, n=101)
    assert ax2.get_xlim() == (-3.0, 3.0) and "friction-driven whirl" in ax2.texts[0].get_text()
    fig3 = plt.figure()
    ax3 = fig3.add_subplot(projection="3d")
    res100.plot_trajectory(ax3, n=101, threed=True)
    assert len(ax3.get_lines()) == 3 and ax3.get_zlabel() == "tau"
    plt.close("all")


def test_plot_lip_locus_magnifies_the_deviation(res100):
    fig, ax = plt.subplots()
    M = res100.plot_lip_locus(ax, radius=R13, lip_angle=orbit.LIP_ANGLE, n=2001)
    lip1, lip2, nominal = ax.get_lines()
    loc = orbit.lip_locus(res100, np.linspace(0.0, res100.tau_stop, 2001), radius=R13)
    r = np.hypot(lip1.get_xdata(), lip1.get_ydata()) * 1e-3
    assert np.allclose(r, R13 + M * loc.deviation[0], rtol=1e-12)
    assert M == orbit.results.nice_magnification(0.25 * R13 / np.abs(loc.deviation).max())
    assert "lips at 90 deg from the force" in ax.texts[0].get_text()
    fig2, ax2 = plt.subplots()
    assert res100.plot_lip_locus(ax2, radius=R13, lip_angle=0.0, true_scale=True, n=11) == 1.0
    plt.close("all")


def test_hole_profile_plot(res100):
    prof = orbit.hole_profile(res100, *orbit.revolutions(res100)[-1], radius=R13)
    fig, ax = plt.subplots()
    prof.plot(ax, "last revolution")
    (line,) = ax.get_lines()
    assert np.allclose(line.get_ydata(), prof.deviation * 1e6) and ax.get_title() == "last revolution"
    assert orbit.HoleProfile.plot_hole_profile is orbit.HoleProfile.plot
    plt.close(fig)


def test_nice_magnification_and_line_width():
    nice = orbit.results.nice_magnification
    assert [nice(x) for x in (0.5, 1.0, 3.0, 7.0, 19.0, 230.0)] == [1.0, 1.0, 2.0, 5.0, 10.0, 200.0]
    p = OrbitParams()
    assert orbit.results.line_width(p, 0.0, 10 * p.tau_per_rev) == 0.5
    assert orbit.results.line_width(p, 0.0, 40 * p.tau_per_rev) == 0.15
