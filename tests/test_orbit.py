"""Chapter 4: the orbit model (eqs 4.40/4.41), its integrator and the hole metrics."""

import math
import warnings

import numpy as np
import pytest

from drillcore import orbit
from drillcore.orbit import OrbitParams, UnboundedOrbitWarning, simulate, simulate_reference
from drillcore.params import Drill

R13 = orbit.THESIS_LIP_RADIUS  # the lip radius D/2 of the thesis's 13 mm drill [m]


# --- parameters -----------------------------------------------------------------------------
def test_defaults_are_table_4_1():
    p = OrbitParams()
    assert (p.xi, p.alpha, p.k, p.delta, p.lam, p.mu, p.omega_n, p.rpm, p.force, p.phi) == (
        0.07,
        200.0,
        129.9e3,
        40e-6,
        1.0,
        0.25,
        2000.0,
        100.0,
        1.0,
        0.0,
    )
    # eqs 4.37/4.38 are K_d/k and K_w/k written with alpha
    Kd = 1.0
    Kw = p.alpha * Kd
    k = 4.0 * Kd * Kw / (math.sqrt(Kd) + math.sqrt(Kw)) ** 2  # eq 4.27, written out
    assert p.a == pytest.approx(Kd / k, rel=1e-14)
    assert p.b == pytest.approx(Kw / k, rel=1e-14)
    assert p.rho == pytest.approx(2 * math.pi * 100 / 60 / 2000, rel=1e-14)


@pytest.mark.parametrize(
    "field,value",
    [
        ("xi", 0.0),
        ("xi", -1),
        ("alpha", 0),
        ("k", -5),
        ("delta", 0),
        ("lam", -0.1),
        ("mu", -1),
        ("omega_n", 0),
        ("rpm", 0),
        ("force", -1),
        ("phi", float("nan")),
        ("xi", 0.6),
        ("k", "stiff"),
        ("rpm", True),
        ("force", False),
        ("lam", np.True_),
    ],
)
def test_bad_parameters_name_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        OrbitParams(**{field: value})


def test_bad_simulate_arguments():
    p = OrbitParams()
    with pytest.raises(ValueError, match="tau_end"):
        simulate(p, -1.0)
    with pytest.raises(ValueError, match="n_out"):
        simulate(p, 10.0, n_out=1)
    with pytest.raises(ValueError, match="params"):
        simulate({"rpm": 100}, 10.0)
    with pytest.raises(ValueError, match="tol"):
        simulate(p, 10.0, tol=0.1)
    with pytest.raises(ValueError, match="tol"):
        simulate(p, 10.0, tol=1e-20)
    # the default output grid is capped (1e6 rpm over tau = 1e6 would be 6e9 points)
    with pytest.raises(ValueError, match="n_out"):
        simulate(p.replace(rpm=1e6), 1e6)


def test_thesis_units_constructor():
    p = OrbitParams.from_thesis_units(rpm=14000, imbalance_N=1.0, delta_mm=0.04, k_N_per_mm=129.9)
    assert p.k == pytest.approx(129.9e3) and p.delta == pytest.approx(40e-6) and p.rpm == 14000
    with pytest.raises(ValueError, match="k_N_per_mm"):
        OrbitParams.from_thesis_units(k_N_per_mm=0)
    # the old keyword names work for one release, with a DeprecationWarning
    with pytest.warns(DeprecationWarning, match="is now called") as seen:
        old = OrbitParams.from_thesis_units(rpm=14000, force_N=1.0, k_N_mm=129.9)
    assert old == p and len(seen) == 2
    with pytest.raises(TypeError, match="forse_N"):
        OrbitParams.from_thesis_units(forse_N=1.0)


# --- derived parameters (section 4.5) ------------------------------------------------------------
def test_derived_parameters_follow_section_4_5():
    d = orbit.derived_parameters(Drill())
    assert d.Kt == pytest.approx(5.6992 * 180 / math.pi, rel=1e-15)
    # Kd from chapter 2's tip deflection at Phi = 0 (thesis: 1 / 0.026921 mm = 37.1457 N/mm)
    assert d.Kd == pytest.approx(37.1457e3, rel=2e-4)
    assert d.Kw == pytest.approx(d.Kt / R13**2 - d.Kd, rel=1e-14)
    assert d.Kw == pytest.approx(7691.3513e3, rel=5e-4)
    assert d.alpha == pytest.approx(207.059, rel=5e-4)
    assert d.k == pytest.approx(129.9006e3, rel=5e-4)


def test_derived_parameters_kt_routes():
    """K_t: given in N m/rad (kt), from the slope in N m/deg, or from the drill's diameter (torsion module);
    at the 13 mm drill all three are eq 4.42's value."""
    from drillcore import torsion

    ref = orbit.derived_parameters(Drill())
    for d in (orbit.derived_parameters(Drill(), 5.6992), orbit.derived_parameters(Drill(), kt=5.6992 * 180 / math.pi)):
        assert (d.Kt, d.Kd, d.Kw, d.alpha, d.k, d.omega_n) == pytest.approx(
            (ref.Kt, ref.Kd, ref.Kw, ref.alpha, ref.k, ref.omega_n), rel=1e-15
        )
    small = Drill.from_thesis_units(diameter_mm=10.0, pitch_mm=45.0, length_mm=80.0, web_mm=1.5)
    d10 = orbit.derived_parameters(small)
    assert d10.Kt == torsion.drill_torsional_stiffness(10.0).kt
    assert d10.Kw == pytest.approx(d10.Kt / 5e-3**2 - d10.Kd, rel=1e-14)
    assert orbit.derived_parameters(small, kt=200.0).Kt == 200.0
    with pytest.raises(ValueError, match="not both"):
        orbit.derived_parameters(Drill(), 5.6992, kt=300.0)
    with pytest.raises(ValueError, match="kt"):
        orbit.derived_parameters(Drill(), kt=-1.0)
    # a torsional stiffness too small for eq 4.6 (K_t / r^2 < K_d): no work stiffness, and the error says what to do
    with pytest.raises(ValueError, match="K_w = K_t/r\\^2 - K_d = .* <= 0 .*give kt_Nm_per_rad > K_d r\\^2"):
        orbit.derived_parameters(Drill(), kt=1.0)


def test_lip_radius_is_required_and_follows_the_drill():
    """No silent 6.5 mm: the lip radius is given, or D/2 of the drill given."""
    res = simulate(OrbitParams(force=0.2, lam=0.0, rpm=6000.0), 200.0, n_out=11)
    small = Drill.from_thesis_units(diameter_mm=10.0, web_mm=1.5)
    loc = orbit.lip_locus(res, drill=small)
    assert loc.radius == 5e-3 and np.allclose(np.hypot(loc.x, loc.y), 5e-3, rtol=1e-2)
    assert orbit.hole_profile(res, 0.0, drill=small).radius == 5e-3
    assert orbit.lip_radius(4e-3) == 4e-3
    for f in (lambda: orbit.lip_locus(res), lambda: orbit.hole_profile(res, 0.0), lambda: orbit.hole_history(res)):
        with pytest.raises(ValueError, match="radius=D/2"):
            f()
    with pytest.raises(ValueError, match="contradicts"):
        orbit.lip_locus(res, radius=R13, drill=small)


def test_unbounded_orbit_errors_name_the_window():
    """An orbit that leaves the hole ends at tau_stop; asking for later times names the parameter and says why."""
    p = OrbitParams(rpm=9000.0, force=1.0, lam=1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnboundedOrbitWarning)
        res = simulate(p, 2400.0, n_out=2)
    assert not res.bounded and res.tau_stop < 2400.0
    with pytest.raises(
        ValueError, match=r"tau0, tau1 must satisfy .* got tau0 = 0, tau1 = 2400 .*unbounded.*stopped at tau"
    ):
        orbit.orbit_shape(res, 0.0, 2400.0)
    with pytest.raises(ValueError, match=r"tau must lie in \[0, tau_stop = .*unbounded"):
        res.evaluate([0.0, 2400.0])
    assert orbit.orbit_shape(res, 0.0, 0.5 * res.tau_stop).mean_radius > 0


def test_model_frequency_is_not_omega_n():
    """Eq 4.36 scales by k, not M omega_n^2: the free drill oscillates at sqrt(K_d/k), not 1."""
    p = OrbitParams()
    mf = orbit.model_frequencies(p)
    assert mf.free_tau == pytest.approx((1 + math.sqrt(200)) / (2 * math.sqrt(200)), rel=1e-14)
    # start at rest at the centre with zero force stays there
    res = simulate(p.replace(force=0.0), 200.0, n_out=20001)
    assert np.max(np.abs(res.x)) == 0.0
    # the simulated free vibration: below the wall (F = 0.2 N, lambda = 0) the orbit is the steady rotating
    # circle plus the start-up transient, which rings at sqrt(a - xi^2) in tau
    q = p.replace(force=0.2, lam=0.0, rpm=100.0)
    t = np.linspace(0, 100, 100001)
    res = simulate(q, 100.0, n_out=t.size)
    assert res.events.size == 0
    transient = (res.x + 1j * res.y) - orbit.free_steady_state(q, res.tau)
    crossings = t[1:][np.diff(np.sign(transient.real)) != 0]
    period = 2 * np.mean(np.diff(crossings))
    assert 2 * math.pi / period == pytest.approx(math.sqrt(p.a - p.xi**2), rel=1e-3)
    assert 2 * math.pi / period != pytest.approx(1.0, rel=0.1)  # not omega_n


# --- the no-contact oscillator against its analytic steady state ---------------------------------
def test_no_contact_matches_analytic_rotating_force_steady_state():
    """lambda = 0, small force: the orbit settles on a circle of radius f0 / |a - rho^2 + 2 i xi rho|."""
    p = OrbitParams(force=0.2, lam=0.0, rpm=6000.0)
    res = simulate(p, 400.0, n_out=4001)
    assert res.events.size == 0 and res.bounded
    rho, a, xi = p.rho, p.a, p.xi
    amp = p.f0 / math.hypot(a - rho**2, 2 * xi * rho)
    lag = math.atan2(2 * xi * rho, a - rho**2)
    late = res.tau > 350.0  # transient e^{-xi tau} < 3e-11 of its start
    t = res.tau[late]
    assert np.max(np.abs(res.x[late] - amp * np.cos(rho * t - lag))) < 1e-10
    assert np.max(np.abs(res.y[late] - amp * np.sin(rho * t - lag))) < 1e-10


def test_no_contact_modulated_force_matches_reference_integrator():
    p = OrbitParams(force=0.2, lam=5.0)  # peak 1.2 N < K_d delta: never touches the wall
    res = simulate(p, 600.0, n_out=601)
    ref = simulate_reference(p, 600.0, res.tau, rtol=1e-12, atol=1e-13)
    assert res.events.size == 0
    assert np.max(np.abs(res.x - ref.x)) < 1e-9
    assert np.max(np.abs(res.y - ref.y)) < 1e-9


# --- contact: two routes and convergence -----------------------------------------------------------
@pytest.mark.parametrize(
    "rpm,force,lam,tau_end", [(100, 1.0, 1.0, 1200.0), (14000, 1.0, 1.0, 100.0), (3000, 1.0, 1.0, 300.0)]
)
def test_contact_matches_event_located_solve_ivp(rpm, force, lam, tau_end):
    p = OrbitParams(rpm=rpm, force=force, lam=lam)
    res = simulate(p, tau_end, n_out=2001)
    ref = simulate_reference(p, tau_end, res.tau, rtol=1e-12, atol=1e-13)
    assert res.events.size > 2  # it does hit the wall
    assert np.max(np.abs(res.x - ref.x)) < 1e-6
    assert np.max(np.abs(res.y - ref.y)) < 1e-6


def test_switches_are_on_the_wall_and_alternate():
    p = OrbitParams(rpm=100, force=1.0)
    res = simulate(p, 1200.0)
    z, v = res.evaluate(res.events)
    assert np.max(np.abs(np.abs(z) - 1.0)) < 1e-12
    rdot = (np.conj(z) * v).real
    assert np.all(rdot[0::2] >= -1e-9) and np.all(rdot[1::2] <= 1e-9)  # in, out, in, out...
    # between a switch pair the drill is outside r = 1, between pairs inside
    mid_in = 0.5 * (res.events[0::2][:-1] + res.events[1::2][: len(res.events[0::2]) - 1])
    assert np.all(np.abs(res.evaluate(mid_in)[0]) >= 1.0 - 1e-12)


@pytest.mark.parametrize("rpm,force,lam", [(100, 3.0, 1.0), (100, 1.0, 3.0), (300, 1.0, 1.0), (14000, 1.0, 1.0)])
def test_convergence_under_tightening_tolerance(rpm, force, lam):
    """Over the chapter's span tau = 0..2400 the default tolerance is within 1e-6 of one 100x tighter."""
    p = OrbitParams(rpm=rpm, force=force, lam=lam)
    t = np.linspace(0, 2400, 24001)
    a = simulate(p, 2400.0)
    b = simulate(p, 2400.0, tol=a.tol / 100)
    za, _ = a.evaluate(t)
    zb, _ = b.evaluate(t)
    assert max(np.abs(za.real - zb.real).max(), np.abs(za.imag - zb.imag).max()) < 1e-6


def test_output_grid_and_dense_evaluation_agree():
    p = OrbitParams(rpm=1000, force=1.0)
    res = simulate(p, 300.0, n_out=3001)
    assert res.tau[0] == 0.0 and res.tau[-1] == 300.0 and res.tau.size == 3001
    z, v = res.evaluate(res.tau)
    assert np.array_equal(z.real, res.x) and np.array_equal(v.imag, res.vy)
    assert res.x[0] == 0.0 and res.y[0] == 0.0  # starts at rest at the centre


# --- unbounded orbits are results -------------------------------------------------------------------
def test_friction_whirl_is_reported_not_crashed():
    p = OrbitParams(rpm=9000, force=1.0, lam=1.0)
    with pytest.warns(UnboundedOrbitWarning, match="9000 rpm"):
        res = simulate(p, 300.0, n_out=3001)
    assert not res.bounded and res.tau_stop < 300.0
    assert res.tau[-1] <= res.tau_stop and np.all(np.isfinite(res.x))
    assert res.r[-1] > 10.0
    # the growing mode is a backward (clockwise) whirl: angle decreases at the end
    ang = np.unwrap(np.arctan2(res.y, res.x))
    assert ang[-1] < ang[-20]
    # the analytic growth rate of the contact whirl (deep-contact limit, r >> 1) is positive
    assert orbit.model_frequencies(p).whirl_growth_tau > 0
    assert orbit.unbounded_cause(res) == "friction-driven whirl"


def test_huge_force_is_unbounded_but_not_called_a_whirl():
    """F = 1e4 N drives the drill through the wall within one contact period: no whirl is claimed."""
    with pytest.warns(UnboundedOrbitWarning, match=r"at tau = 0\.28; unbounded, integration"):
        res = simulate(OrbitParams(force=1e4), 5.0, n_out=2)
    assert not res.bounded and orbit.unbounded_cause(res) == "unbounded"
    assert orbit.unbounded_cause(simulate(OrbitParams(), 5.0, n_out=2)) is None


def test_bounded_case_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = simulate(OrbitParams(rpm=100, force=1.0), 1200.0, n_out=101)
    assert res.bounded and res.tau_stop == 1200.0


def test_friction_sign_of_eq_4_41():
    """In contact the wall force on the drill has a -theta (clockwise) component: friction opposes
    the counter-clockwise sliding of the drill surface over the wall."""
    p = OrbitParams()
    f = orbit.rhs_4_40(p, "contact")
    # drill at rest pressed to (1.01, 0): no forcing at tau = 0 in y, wall friction in -y
    s = f(0.0, [1.01, 0.0, 0.0, 0.0])
    assert s[3] < 0.0
    assert s[3] == pytest.approx(-p.mu * p.b * 0.01, rel=1e-12)


# --- lip locus and hole metrics ---------------------------------------------------------------------
def test_hole_metrics_of_a_synthetic_profile():
    th = (np.arange(720) + 0.5) * 2 * np.pi / 720
    d = 2e-6 + 1e-6 * np.cos(3 * th + 0.3) + 0.2e-6 * np.cos(7 * th) + 5e-6 * np.cos(th) - 3e-6 * np.sin(th)
    m = orbit.hole_metrics(orbit.HoleProfile(th, d, 0.0, 1.0, R13))
    assert m.lobes == 3
    assert m.lobe_amplitude == pytest.approx(1e-6, rel=1e-9)
    assert m.harmonics[7] == pytest.approx(0.2e-6, rel=1e-9)
    assert m.centre == pytest.approx((5e-6, -3e-6), rel=1e-9)
    assert m.mean_deviation == pytest.approx(2e-6, rel=1e-9)
    resid = 1e-6 * np.cos(3 * th + 0.3) + 0.2e-6 * np.cos(7 * th)
    assert m.ron_lsc == pytest.approx(np.ptp(resid), rel=1e-9)
    assert m.ron_mz <= m.ron_lsc + 1e-15
    # minimum zone against a brute-force search over the centre (limacon model)
    cx, cy = np.meshgrid(np.linspace(4.5e-6, 5.5e-6, 201), np.linspace(-3.5e-6, -2.5e-6, 201))
    spread = np.ptp(d[None, None, :] - cx[..., None] * np.cos(th) - cy[..., None] * np.sin(th), axis=-1)
    assert m.ron_mz <= spread.min() * (1 + 1e-9)
    assert m.ron_mz == pytest.approx(spread.min(), rel=5e-3)  # grid step 5e-9: ptp within 7e-9
    assert m.polygonality == pytest.approx(0.04 / 1.04, rel=1e-6)


def test_lip_locus_geometry():
    p = OrbitParams(force=0.0)
    res = simulate(p, 100.0, n_out=11)
    loc = orbit.lip_locus(res, radius=R13)
    assert np.all(loc.deviation == 0.0)
    assert np.allclose(np.hypot(loc.x, loc.y), R13, rtol=1e-15, atol=0)
    # lips opposite each other, at 90 degrees from the force direction rho tau + phi
    assert np.allclose(loc.x[0], -loc.x[1], rtol=0, atol=1e-15 * R13)
    assert np.allclose(loc.y[0], -loc.y[1], rtol=0, atol=1e-15 * R13)
    ang = np.angle((loc.x[0] + 1j * loc.y[0]) * np.exp(-1j * (p.rho * res.tau + p.phi)))
    assert np.allclose(ang, np.pi / 2, rtol=0, atol=1e-12)


def test_circular_orbit_cuts_a_round_hole_of_the_expected_size():
    """lambda = 0: the centre circles at A = f0/|a - rho^2 + 2 i xi rho|, lagging the force by psi; a lip at
    90 deg from the force then reaches R + delta A sin(psi) (+ (delta A)^2 / 2R), the same at every angle."""
    p = OrbitParams(force=0.2, lam=0.0, rpm=6000.0)
    res = simulate(p, 600.0, n_out=2)
    prof = orbit.hole_profile(res, 600.0 - p.tau_per_rev, 600.0, drill=Drill())
    m = orbit.hole_metrics(prof)
    A = p.f0 / math.hypot(p.a - p.rho**2, 2 * p.xi * p.rho) * p.delta
    psi = math.atan2(2 * p.xi * p.rho, p.a - p.rho**2)
    R = R13
    expected = math.hypot(R + A * math.sin(psi), A * math.cos(psi)) - R
    assert m.mean_deviation == pytest.approx(expected, rel=1e-6)
    assert m.ron_lsc < 1e-6 * expected and m.offset < 1e-6 * expected
    # lips along the force (lip_angle = 0): R + A cos(psi)-ish
    m0 = orbit.hole_metrics(orbit.hole_profile(res, 600.0 - p.tau_per_rev, 600.0, radius=R, lip_angle=0.0))
    assert m0.mean_deviation == pytest.approx(math.hypot(R + A * math.cos(psi), A * math.sin(psi)) - R, rel=1e-6)


def test_modulated_force_cuts_three_lobes_and_history_per_revolution():
    p = OrbitParams(rpm=100.0, force=1.0, lam=1.0)
    res = simulate(p, 2400.0, n_out=2)
    h = orbit.hole_history(res, radius=R13)
    assert h.lobes.size == 2 and np.all(h.lobes == 3)
    assert h.last.ron_mz <= h.last.ron_lsc + 1e-15
    # a 3-fold symmetric hole is centred on the spindle axis
    assert h.last.offset < 1e-3 * h.last.ron_lsc
    with pytest.raises(ValueError, match="tau0"):
        orbit.hole_profile(res, 2000.0, 3000.0, radius=R13)


def test_window_shape_classifier():
    p = OrbitParams(force=0.2, lam=0.0, rpm=6000.0)
    res = simulate(p, 600.0, n_out=2)
    assert orbit.orbit_shape(res, 500.0, 500.0 + p.tau_per_rev).shape == "circular"


# --- the optional compiled kernel -----------------------------------------------------------------
@pytest.mark.skipif(not orbit.compiled_available(), reason="numba is not installed (the kernel is optional)")
@pytest.mark.parametrize("rpm,force,lam", [(100, 1.0, 1.0), (14000, 1.0, 1.0), (9000, 1.0, 1.0)])
def test_compiled_kernel_agrees_with_python_loop(rpm, force, lam):
    p = OrbitParams(rpm=rpm, force=force, lam=lam)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnboundedOrbitWarning)
        a = simulate(p, 600.0, n_out=6001, compiled=False)
        b = simulate(p, 600.0, n_out=6001, compiled=True)
    assert a.bounded == b.bounded and a.events.size == b.events.size
    n = min(a.tau.size, b.tau.size)
    assert np.max(np.abs(a.x[:n] - b.x[:n])) < 1e-8 and np.max(np.abs(a.y[:n] - b.y[:n])) < 1e-8
