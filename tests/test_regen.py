"""drillcore.regen: the regenerative drill against its limits and between its routes.

The coefficients (Kienzle by hand), the thesis limit (no cutting force: the centred drill's multiplier is e^{-xi
tau_d}, the time domain is drillcore.orbit's), the two frames' monodromies and the exact root (convergence at second
order), the whirl read from either frame's mode, the kinematics of the lobes (hole_lobes against the envelope the
project's sector maxima cut), the compiled integrator against solve_ivp (with wall contact) and against the method of
steps of the fixed-frame linear equation, the time domain against the linear prediction (growth, whirl frequency,
lobes), the papers' statements that can be tested, results and bad input. The engine's additions (drillcore.delay:
the critical mode, characteristic_root, the validation results) are tested here too.
"""

import json
import math

import numpy as np
import pytest
from scipy.special import lambertw

from drillcore import delay, orbit, regen
from drillcore.orbit.hole import sector_maxima
from drillcore.params import MM
from drillcore.repro import report

THESIS = orbit.OrbitParams()  # Table 4.1, 100 rpm, 1 N, lambda 1


def params(rpm=3000.0, kc=10e3, **kw):
    orbit_kw = {k: kw.pop(k) for k in list(kw) if k in ("force", "lam", "mu", "xi", "delta", "phi")}
    return regen.RegenParams(THESIS.replace(rpm=rpm, **orbit_kw), cutting_stiffness=kc, **kw)


# --- the coefficients --------------------------------------------------------------------------------------------


def test_cutting_stiffness_from_kienzle_by_hand():
    """h = 0.1 sin 59 deg = 0.085717 mm, k_c = 1350 h^-0.21 = 2261.5 N/mm^2, (1 - 0.21) k_c (6.5 mm) cot 59 deg
    = 6977 N/mm; K_t/K_r = 1/(0.5 cos 59 deg) = 3.883."""
    h = 0.1 * math.sin(math.radians(59.0))
    by_hand = 0.79 * 1350.0 * h**-0.21 * 6.5 / math.tan(math.radians(59.0))  # N/mm
    assert regen.LIP_CUTTING_STIFFNESS * MM == pytest.approx(by_hand, rel=1e-12)
    assert 6970.0 < by_hand < 6985.0
    assert regen.CROSS_COUPLING == pytest.approx(1.0 / (0.5 * math.cos(math.radians(59.0))), rel=1e-12)
    p = regen.RegenParams()
    assert p.kappa_t == pytest.approx(regen.LIP_CUTTING_STIFFNESS / 129.9e3)
    assert p.cutting == complex(p.kappa_t / regen.CROSS_COUPLING, p.kappa_t)
    assert p.tau_d == pytest.approx(math.pi / p.rho) and p.tau_per_rev == pytest.approx(2.0 * p.tau_d)
    q = p.replace(rpm=1000.0, process_damping=500.0, flank_friction=0.25)
    assert q.orbit.rpm == 1000.0 and q.orbit.k == p.orbit.k and q.process_damping == 500.0
    assert q.rubbing == pytest.approx(500.0 / (129.9e3 * 6.5e-3 * q.rho) * (1 + 0.25j))
    assert regen.RegenParams(cross_coupling=math.inf).kappa_r == 0.0


# --- the thesis limit ------------------------------------------------------------------------------------------


def test_without_the_lips_the_centred_drill_decays_as_the_free_drill():
    """k_c = 0: the roots are -xi +- i sqrt(a - xi^2), so rho_s = e^{-xi tau_d} (both frames), and the drill's-frame
    frequency sqrt(a - xi^2) + rho (the free drill's backward whirl seen from the turning drill)."""
    p = params(kc=0.0)
    exact = math.exp(-p.orbit.xi * p.tau_d)
    for frame in regen.FRAMES:
        s = regen.stability(p, steps=60, frame=frame)
        assert s.spectral_radius == pytest.approx(exact, rel=1e-9), frame
    s = regen.stability(p, steps=60, refine=True)
    assert s.rotating_frequency / p.orbit.omega_n == pytest.approx(
        math.sqrt(p.orbit.a - p.orbit.xi**2) + p.rho, rel=1e-9
    )


def test_without_the_lips_the_time_domain_is_the_thesis_model():
    """k_c = 0 integrates eqs 4.40/4.41 as drillcore.orbit does (its closed-form free flight, its contact kernel):
    the fig 4.6 orbit (100 rpm, 0.2 N: no contact) and the 1 N case (intermittent contact) agree to 1e-7."""
    for force in (0.2, 1.0):
        p = params(rpm=100.0, kc=0.0, force=force)
        tau = np.linspace(0.0, 300.0, 3001)
        ours = regen.simulate(p, 300.0, tol=1e-12)
        thesis = orbit.simulate(p.orbit, 300.0, tol=1e-12)
        assert np.abs(ours.evaluate(tau)[0] - thesis.evaluate(tau)[0]).max() < 1e-7, force
        assert ours.events.size == thesis.events.size
        if thesis.events.size:
            assert np.abs(ours.events - thesis.events).max() < 1e-7


# --- two frames, the exact root, convergence -----------------------------------------------------------------


@pytest.mark.parametrize("rpm, kc", [(1000.0, 15e3), (3000.0, 40e3), (10000.0, 8e3)])
def test_both_frames_converge_to_the_exact_root_at_second_order(rpm, kc):
    """The periodic fixed-frame monodromy and the constant drill's-frame one: spectral radius against
    e^{Re lambda tau_d} (lambda by Newton on the characteristic function) at 40, 80, 160 steps a delay (tau_d = 60,
    20, 6 at these speeds), observed orders 1.98-2.08 (measured), errors at 160 steps 7.5e-6 to 2.9e-3; the
    multipliers of the two frames are each other's negatives."""
    p = params(rpm, kc)
    for frame in regen.FRAMES:
        c = regen.convergence(p, (40, 80, 160), frame)
        assert np.all(np.abs(c.orders - 2.0) < 0.1), (frame, c.errors)
        assert c.errors[-1] < 4e-3
    rot = regen.stability(p, 160).monodromy.dominant
    fix = regen.stability(p, 160, "fixed").monodromy.dominant
    assert min(abs(fix + rot), abs(fix + rot.conjugate())) < 1e-2 * abs(rot)


def test_the_exact_root_solves_the_characteristic_equation():
    p = params(3000.0, 20e3)
    lam = regen.exact_exponent(p)
    s = regen.linear_system(p)
    assert delay.characteristic_residual(s.A, s.B, s.delay, lam) < 1e-12
    assert regen.stability(p, refine=True).spectral_radius == pytest.approx(math.exp(lam.real * p.tau_d), rel=1e-12)


@pytest.mark.parametrize("rpm, kc", [(1000.0, 15e3), (3000.0, 40e3), (10000.0, 100e3)])
def test_whirl_read_from_either_frame(rpm, kc):
    """The drill's-frame mode (U, V) gives the fixed-frame components at rho +- omega_r as (U +- i V)/2; the fixed
    frame's mode history, projected on the frequencies its multiplier allows, gives the same: the signed whirl
    frequency within 1e-3 and the forward share within 0.05 at 120 steps."""
    p = params(rpm, kc)
    rot, fix = regen.stability(p, 120), regen.stability(p, 120, "fixed")
    assert fix.whirl_frequency == pytest.approx(rot.whirl_frequency, rel=1e-3)
    assert fix.forward == pytest.approx(rot.forward, abs=0.05)
    assert rot.whirl == "backward" and rot.lip_lobes == pytest.approx(
        abs(rot.whirl_frequency / rot.spindle_frequency - 1.0)
    )


# --- the kinematics of the lobes -------------------------------------------------------------------------------


def test_hole_lobes_is_the_envelope_of_the_two_lips():
    """Lip 1 cuts u = cos(n psi + phase) over one revolution, lip 2 -u half a revolution later; the hole, their
    envelope by the project's sector maxima, has the dominant harmonic hole_lobes(n) for n = 1.3 ... 9.9 and any
    phase (odd m within 0.744 of n, else twice the nearest even number)."""
    psi = np.linspace(0.0, 2.0 * math.pi, 20001)
    seen = set()
    for n in np.arange(1.3, 10.0, 0.1):
        if abs(abs(n - (2.0 * math.floor(n / 2.0) + 1.0)) - regen.linear.ODD_BAND) < 0.03:
            continue  # the band's edge itself
        for phase in (0.0, 1.0, 2.5):
            u = np.cos(n * psi + phase)
            d = sector_maxima(np.stack([psi, psi + math.pi]), np.stack([u, -u]), 720)
            amp = np.abs(np.fft.rfft(d))
            want = regen.hole_lobes(n)
            got = int(np.argmax(amp[2:180]) + 2) if want > 1 else 1
            assert got == want, (n, phase, got, want)
            seen.add(want)
    assert {1, 3, 4, 5, 7, 8, 9, 12, 16} <= seen


# --- the time integration ---------------------------------------------------------------------------------------


def test_compiled_integrator_against_solve_ivp_with_wall_contact():
    """3000 rpm, k_c = 10 N/mm (unstable), F = 1 N: the drill reaches the wall and leaves it several times in
    200 tau; the compiled DOP853 (tol 1e-10) and solve_ivp's method of steps (1e-11) agree to 1e-6 clearance
    (measured 1.7e-8), switch at the same instants."""
    p = params(3000.0, 10e3, force=1.0, lam=0.0)
    res = regen.simulate(p, 200.0)
    tau, z = regen.simulate_reference(p, 200.0)
    assert res.events.size >= 4 and res.bounded
    assert np.abs(res.evaluate(tau)[0] - z).max() < 1e-6


def test_no_wall_run_is_the_fixed_frame_delay_equation():
    """Without the wall and the imbalance the time domain is the linear equation drillcore.delay analyses: the
    method of steps on its fixed-frame form (periodic coefficients) agrees with the compiled run to 1e-7."""
    p = params(10000.0, 30e3, force=0.0)
    z0 = 0.01 + 0.005j
    res = regen.simulate(p, 3.0 * p.tau_d, z0=z0, wall=False, tol=1e-12)
    traj = delay.method_of_steps(regen.linear_system(p, "fixed"), [z0.real, z0.imag, 0.0, 0.0], 3.0 * p.tau_d, 32)
    z = traj.x[:, 0] + 1j * traj.x[:, 1]
    assert np.abs(res.evaluate(traj.t)[0] - z).max() < 1e-7 * np.abs(z).max()


def test_time_domain_against_the_linear_prediction():
    """Just past the boundary (1.5 x the critical k_c) at three speeds: the orbit's growth per revolution within 2 %
    of 2 ln rho_s, its whirl's signed frequency within 1e-3, the hole of its last revolution with the predicted
    lobes."""
    checks = regen.linear_checks(params(force=0.0), [1000.0, 3000.0, 6000.0])
    for c in checks:
        assert c.growth_per_rev == pytest.approx(c.linear.growth_per_rev, rel=0.02)
        assert c.whirl_frequency == pytest.approx(c.linear.whirl_frequency, rel=1e-3)
        assert c.hole_lobes == c.linear.hole_lobes
        assert c.whirl_frequency < 0.0


# --- the papers' statements and the mechanisms ----------------------------------------------------------------


def test_onset_is_a_backward_whirl_near_the_free_drill_frequency():
    """Bayly, Lamar and Calvert 2002: the unstable modes are retrograde whirls. At the stability boundary, at every
    speed 300-20000 rpm, the mode that goes unstable whirls backward, at 0.85-1.18 times the free drill's frequency
    sqrt(a) omega_n (measured; its lobes per lip n = omega_r / Omega fall with the speed)."""
    rpms = np.geomspace(300.0, 20000.0, 7)
    b = regen.stability_boundary(params(), rpms, np.geomspace(1e3, 1e5, 5))
    assert np.isfinite(b.critical).all()
    assert np.all(b.whirl_frequency < 0.0)
    free = math.sqrt(THESIS.a) * THESIS.omega_n
    assert np.all(np.abs(-b.whirl_frequency / free - 1.0) < 0.2), b.whirl_frequency / free
    assert np.all(np.diff(b.lip_lobes) < 0.0)
    assert np.all((b.critical > 3e3) & (b.critical < 3e4))  # 3-30 N/mm, below the drill's own K_d = 37 N/mm


def test_flank_rubbing_lowers_the_whirl_frequency_and_raises_the_boundary():
    """Fujii, Marui and Ema 1986, Part 2: the whirl frequency is decreased by the flank's friction. With the flank's
    rubbing (C_pd = 500 N, mu_f = 0.25) the onset whirl is slower than without at 1000, 3000 and 6000 rpm, and the
    critical cutting stiffness higher (process damping stabilises)."""
    rpms, grid = [1000.0, 3000.0, 6000.0], np.geomspace(1e3, 1e5, 5)
    bare = regen.stability_boundary(params(), rpms, grid)
    rub = regen.stability_boundary(params(process_damping=500.0, flank_friction=0.25), rpms, grid)
    assert np.all(np.abs(rub.whirl_frequency) < np.abs(bare.whirl_frequency))
    assert np.all(rub.critical > bare.critical)


def test_regenerative_holes_beside_the_thesis_model():
    """At 1000, 3000 and 6000 rpm, F = 0.2 N: the thesis model cuts three lobes with lambda = 1 and a round hole
    with lambda = 0; the regenerative model (lambda = 0) cuts the lobes its linear mode predicts (24, 5 and 3: the
    odd number within 0.744 of n = omega_r/Omega, or twice the even one) before it reaches the wall (after 3.6, 5.3,
    6.0 revolutions); its whirl over that revolution is the linear mode's within 5 % (measured 0.1 %, 0.02 %, 4.5 %:
    one revolution resolves the frequency to about Omega)."""
    cmp = regen.compare_mechanisms(params(force=0.2, lam=1.0), [1000.0, 3000.0, 6000.0], revolutions=20)
    lobes = [(r.thesis.lobes, r.thesis_round.ron_lsc < 1e-9, r.linear.hole_lobes, r.regen.lobes) for r in cmp.rows]
    assert lobes == [(3, True, 24, 24), (3, True, 5, 5), (3, True, 3, 3)]
    for r in cmp.rows:
        assert r.first_contact is not None and r.first_contact > 3.0
        assert r.whirl_frequency == pytest.approx(r.linear.whirl_frequency, rel=0.05)
    assert "round (RON < 1 nm)" in cmp.table()


# --- the engine's additions (drillcore.delay) -------------------------------------------------------------------


def test_characteristic_root_is_lambert_w_for_hayes():
    a, b = 0.5, -1.2
    guess = delay.monodromy([[a]], [[b]], 1.0, steps=20).exponent
    lam = delay.characteristic_root([[a]], [[b]], 1.0, guess)
    assert abs(lam - (a + lambertw(b * math.exp(-a), 0))) < 1e-13
    with pytest.raises(ValueError, match="A and B must be constant"):
        delay.characteristic_root(lambda t: [[a]], [[b]], 1.0, guess)


def test_the_critical_mode_is_exposed():
    """The mode's head is an eigenvector's state part (A v + B v e^{-lambda tau} = lambda v for a constant system, to
    the discretisation's error) and its history turns at +frequency."""
    A, B = [[0.0, 1.0], [-4.0, -0.1]], [[0.0, 0.0], [0.05, 0.0]]
    m = delay.monodromy(A, B, 2.0 * math.pi, steps=200)
    lam = delay.characteristic_root(A, B, 2.0 * math.pi, m.exponent)
    v = m.head / m.head[0]
    assert v[1] == pytest.approx(lam, rel=1e-3)  # x' = lambda x
    t, y = m.mode_history()
    slope = np.polyfit(t, np.unwrap(np.angle(y[:, 0])), 1)[0]
    assert slope == pytest.approx(m.frequency, rel=1e-3) and m.delayed == (0,)


def test_validation_results_print_their_errors():
    h, t = delay.hayes_check(), delay.turning_check()
    assert np.all(np.abs(h.orders - 2.0) < 0.05) and h.errors[-1] < 1e-5
    assert np.all(np.abs(t.orders - 2.0) < 0.1) and t.errors[-1] < 5e-3
    assert "order" in h.table() and json.dumps(t.to_record())


# --- results and bad input ---------------------------------------------------------------------------------------


def test_results_are_records_and_draw():
    import matplotlib.pyplot as plt

    p = params(6000.0, 15e3, force=0.2, lam=0.0)
    res = regen.simulate(p, 12 * p.tau_per_rev)
    chart = regen.stability_chart(params(), [1000.0, 5000.0], [3e3, 3e4])
    bound = regen.stability_boundary(params(), [1000.0, 5000.0], [3e3, 3e4])
    lin = regen.stability(p)
    rec = report.Record("test_regen")  # the notebooks store records through it (numpy arrays as lists)
    for i, r in enumerate((res, chart, bound, lin, res.whirl_spectrum(p.tau_per_rev), p)):
        rec.set(str(i), r.to_record())
    json.dumps(rec.data)
    fig, axs = plt.subplots(1, 4)
    assert res.plot(axs[0]) is axs[0] and chart.plot(axs[1]) is axs[1]
    assert bound.plot(axs[2]) is axs[2] and bound.plot_whirl(axs[3], free_Hz=170.0) is axs[3]
    assert res.plot().figure is not fig and chart.plot().figure is not fig
    assert 0.0 < res.contact_fraction() < 1.0 and res.first_contact is not None


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: regen.RegenParams(cutting_stiffness=-1.0), "cutting_stiffness must be >= 0"),
        (lambda: regen.RegenParams(cross_coupling=0.0), "cross_coupling must satisfy 0 < value <= inf"),
        (lambda: regen.RegenParams(process_damping=True), "process_damping must be a real number, not a bool"),
        (lambda: regen.RegenParams(orbit=None), "orbit must be an OrbitParams"),
        (lambda: regen.lip_cutting_stiffness(13e-3, mc=1.0), "mc must be below 1"),
        (lambda: regen.lip_cutting_stiffness(13e-3, point_angle=4.0), "point_angle must be below pi"),
        (lambda: regen.stability(params(), frame="drill"), "frame must be one of"),
        (lambda: regen.stability(params(), frame="fixed", refine=True), "refine needs frame='rotating'"),
        (lambda: regen.stability(params(), steps=1), "steps must be an integer >= 2"),
        (lambda: regen.simulate(params(), 0.0), "tau_end must be > tau_start"),
        (lambda: regen.simulate(params(), 10.0, history="x"), "history must be a finite complex number"),
        (lambda: regen.stability_chart(params(), [1000.0, 500.0], [1e3]), "rpms must be strictly increasing"),
        (lambda: regen.stability_chart(params(), [1000.0], [-1.0]), "cutting_stiffnesses must be a non-empty"),
        (lambda: regen.linear_checks(params(), [3000.0], kc_factor=0.0), "kc_factor must satisfy 0 < value"),
        (lambda: regen.simulate(params(), 10.0).growth_per_rev(0.0), "must span at least 3 half revolutions"),
    ],
)
def test_bad_input_names_the_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()
