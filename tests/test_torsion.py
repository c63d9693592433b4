"""drillcore.torsion: chapter-5 data and fits, the strip's torsion constant, chapter-6 models and integrators."""

import dataclasses
import math

import numpy as np
import pytest

from drillcore import Drill, coupling, orbit, torsion
from drillcore.params import MM, STEEL_DENSITY, rpm_to_rad_s
from drillcore.repro import thesis
from drillcore.torsion.integrators import hermite_extreme

# --- chapter 5 -------------------------------------------------------------------------------


def test_test_table_is_the_thesis_data():
    ids = {t.number_id for t in torsion.TORSION_TESTS}
    assert ids == {f"5.{i}{s}" for i in range(1, 5) for s in "ab"}
    for t in torsion.TORSION_TESTS:
        assert t.slope_Nm_per_deg == thesis.value(t.number_id, 0)
        assert t.direction == ("cutting" if t.number_id.endswith("a") else "opposite")


def test_conversion_to_nm_per_rad():
    assert torsion.slope_to_stiffness(1.0) == pytest.approx(57.29577951308232, rel=1e-15, abs=0)
    assert torsion.slope_to_stiffness(np.pi / 180.0) == pytest.approx(1.0, rel=1e-15, abs=0)
    # every printed Nm/rad value is the slope x 180/pi to its six printed figures, except 5.1b
    for t in torsion.TORSION_TESTS:
        ref = thesis.value(t.number_id, 1)
        err = abs(t.stiffness - ref) / ref
        if t.number_id == "5.1b":
            assert 5e-6 < err < 2e-5  # printed 162.372; 2.8339 x 180/pi = 162.3705
        else:
            assert err < 3e-6, t.number_id
    # eq 4.42 quotes 326.529 for the slope that gives 326.540 (eq 5.4)
    k = torsion.measured_kt(13.0, "cutting")
    assert k == pytest.approx(thesis.value("5.4a", 1), rel=1e-6, abs=0)
    assert abs(k - thesis.value("4.42", 1)) / k > 3e-5


def test_drill_torsional_stiffness_given_measured_or_fitted():
    """K_t of a drill (chapters 4, 5, 6, 8): given as it is; measured at a tested diameter; else the chapter-5
    power law of the four measured drills at D, said to be an extrapolation outside 10.5-13 mm."""
    given = torsion.drill_torsional_stiffness(10.0, 250.0)
    assert (given.kt, given.source) == (250.0, "given") and "given" in given.note
    m = torsion.drill_torsional_stiffness(13.0)
    assert m.source == "measured" and m.kt == torsion.measured_kt(13.0, "cutting") and "eq 5.4" in m.note
    assert torsion.drill_torsional_stiffness(12.0, direction="opposite").kt == torsion.measured_kt(12.0, "opposite")
    rows = [t for t in torsion.TORSION_TESTS if t.direction == "cutting"]
    fit = torsion.power_law_fit([t.diameter_mm for t in rows], [t.stiffness for t in rows])
    for D, where in ((10.0, "an extrapolation beyond"), (11.5, "within")):
        f = torsion.drill_torsional_stiffness(D)
        assert f.source == "fit" and f.kt == pytest.approx(float(fit.predict(D)), rel=1e-14, abs=0)
        assert where in f.note and f"D = {D:g} mm" in f.note
    # the fit passes between the measured neighbours
    assert torsion.measured_kt(11.0) < torsion.drill_torsional_stiffness(11.5).kt < torsion.measured_kt(12.0)
    with pytest.raises(ValueError, match="kt_Nm_per_rad"):
        torsion.drill_torsional_stiffness(10.0, 0.0)


def test_direction_differences_on_their_bases():
    kc = np.array([torsion.measured_kt(d, "cutting") for d in (10.5, 11.0, 12.0, 13.0)])
    ko = np.array([torsion.measured_kt(d, "opposite") for d in (10.5, 11.0, 12.0, 13.0)])
    cut = torsion.direction_difference(kc, ko, "cutting")
    # the cutting-direction base reproduces the first three stated values to two decimals
    assert np.round(cut[:3], 2).tolist() == [2.76, 0.61, 0.67]
    # the 13 mm drill: -2.02 .. -2.06 % on every base, never the stated -2.14 %
    for base in torsion.DIFFERENCE_BASES:
        d13 = torsion.direction_difference(kc[3], ko[3], base)
        assert -2.07 < d13 < -2.01
    assert torsion.direction_difference(2.0, 3.0, "opposite") == pytest.approx(100.0 / 3.0, rel=1e-12, abs=0)
    assert torsion.direction_difference(2.0, 3.0, "mean") == pytest.approx(40.0, rel=1e-12, abs=0)
    with pytest.raises(ValueError, match="base must be one of"):
        torsion.direction_difference(1.0, 1.0, "median")
    with pytest.raises(ValueError, match="tested drills"):
        torsion.measured_kt(14.0)
    with pytest.raises(ValueError, match="direction"):
        torsion.measured_kt(13.0, "clockwise")


def test_power_law_fit_recovers_a_known_exponent_and_brackets_noise():
    D = np.array([10.5, 11.0, 12.0, 13.0]) * MM
    f = torsion.power_law_fit(D, 7.0 * D**3.5)
    assert f.exponent == pytest.approx(3.5, abs=1e-12)
    assert f.prefactor == pytest.approx(7.0, rel=1e-9, abs=0)
    assert f.exponent_se < 1e-10
    rng = np.random.default_rng(1)
    noisy = 7.0 * D**3.5 * np.exp(0.05 * rng.standard_normal(D.size))
    g = torsion.power_law_fit(D, noisy)
    assert g.ci[0] < g.exponent < g.ci[1] and g.dof == 2
    assert g.predict(D).shape == D.shape
    for bad in (dict(D=D[:2], K=D[:2]), dict(D=D, K=-D), dict(D=np.full(4, 1.0), K=D)):
        with pytest.raises(ValueError):
            torsion.power_law_fit(bad["D"], bad["K"])


def test_measured_exponent_is_below_four_but_uncertain():
    D = np.array([t.diameter for t in torsion.TORSION_TESTS])
    K = np.array([t.stiffness for t in torsion.TORSION_TESTS])
    f = torsion.power_law_fit(D, K)
    assert 2.5 < f.exponent < 3.5
    Dd = D[::2]
    Kd = 0.5 * (K[::2] + K[1::2])
    g = torsion.power_law_fit(Dd, Kd)
    assert g.ci[0] < 4.0 < g.ci[1]  # four drills cannot exclude D^4 ...
    assert f.ci[1] < 4.0  # ... unless the directions are (wrongly) counted as replicates


def test_per_drill_interval_uses_student_t_with_two_dof():
    """se and the 95 % interval of the per-drill exponent, by hand: n +- t(0.975, 2) se, t(0.975, 2) = 4.3027."""
    D = np.array([10.5, 11.0, 12.0, 13.0]) * MM
    K = np.array(
        [0.5 * (torsion.measured_kt(d, "cutting") + torsion.measured_kt(d, "opposite")) for d in (10.5, 11, 12, 13)]
    )
    g = torsion.power_law_fit(D, K)
    x, y = np.log(D), np.log(K)
    n = np.polyfit(x, y, 1)[0]
    res = y - np.polyval(np.polyfit(x, y, 1), x)
    se = math.sqrt(np.sum(res**2) / 2 / np.sum((x - x.mean()) ** 2))
    assert g.exponent == pytest.approx(n, rel=1e-12, abs=0)
    assert g.exponent_se == pytest.approx(se, rel=1e-12, abs=0)
    assert g.exponent_se == pytest.approx(0.56648, abs=5e-6)
    q = (g.ci[1] - g.ci[0]) / (2 * g.exponent_se)
    assert q == pytest.approx(4.3027, abs=5e-5)  # Student t, not the normal 1.96
    assert g.ci[0] == pytest.approx(0.5336, abs=5e-5) and g.ci[1] == pytest.approx(5.4084, abs=5e-5)
    assert g.dof == 2


def test_rectangular_torsion_constant_limits_and_second_route():
    a = 1.0
    assert torsion.rect_torsion_constant(a, a) == pytest.approx(0.140577 * a**4, rel=1e-5, abs=0)  # square
    assert torsion.rect_torsion_constant(a, 1e-3) == pytest.approx(a * 1e-9 / 3 * (1 - 0.630 * 1e-3), rel=1e-6, abs=0)
    assert torsion.rect_torsion_constant(2.0, 1.0) == torsion.rect_torsion_constant(1.0, 2.0)
    for ratio in (1.0, 1.5, 2.0, 4.0, 6.5, 10.0, 50.0):
        s = torsion.rect_torsion_constant(ratio, 1.0)
        r = torsion.rect_torsion_constant_roark(ratio, 1.0)
        assert r == pytest.approx(s, rel=2e-3, abs=0)
    # converged: more terms change nothing
    assert torsion.rect_torsion_constant(13.0, 2.0, 2000) == pytest.approx(
        torsion.rect_torsion_constant(13.0, 2.0), rel=1e-12, abs=0
    )
    with pytest.raises(ValueError):
        torsion.rect_torsion_constant(0.0, 1.0)


def test_strip_torsional_stiffness_and_pretwist():
    d = Drill()
    G = torsion.shear_modulus(d.E, 0.3)
    assert torsion.strip_torsional_stiffness(d) == pytest.approx(
        G * torsion.rect_torsion_constant(d.diameter, d.web) / d.length, rel=1e-12, abs=0
    )
    # an untwisted strip gains nothing; the small-twist term of a thin strip is E beta^2 b D^5 / 180
    assert torsion.pretwist_stiffening(d.replace(pitch=math.inf), "small-twist") == 0.0
    thin = d.replace(web=1e-5)
    assert torsion.pretwist_stiffening(thin, "small-twist") == pytest.approx(
        d.E * d.beta**2 * thin.web * d.diameter**5 / 180.0, rel=1e-6, abs=0
    )
    # the helical-fibre estimate tends to the small-twist one as the pitch grows, and lies below it
    for P in (56e-3, 0.5, 5.0):
        dd = d.replace(pitch=P)
        small = torsion.pretwist_stiffening(dd, "small-twist")
        hel = torsion.pretwist_stiffening(dd, "helical-fibre")
        assert hel < small
    long_pitch = d.replace(pitch=5.0)
    assert torsion.pretwist_stiffening(long_pitch, "helical-fibre") == pytest.approx(
        torsion.pretwist_stiffening(long_pitch, "small-twist"), rel=1e-4, abs=0
    )
    # the strip is far too flexible in torsion: an order of magnitude below the measurement
    kt = torsion.measured_kt()
    assert torsion.strip_torsional_stiffness(d) < 0.1 * kt
    assert (
        torsion.strip_torsional_stiffness(d, pretwist="small-twist") < 0.5 * kt < kt < torsion.solid_shaft_stiffness(d)
    )
    b = torsion.equivalent_strip_thickness(kt, d)
    assert torsion.shear_modulus(d.E) * torsion.rect_torsion_constant(d.diameter, b) / d.length == pytest.approx(
        kt, rel=1e-10, abs=0
    )
    with pytest.raises(ValueError, match="model must be one of"):
        torsion.pretwist_stiffening(d, "exact")
    with pytest.raises(ValueError, match="nu"):
        torsion.shear_modulus(210e9, 0.5)


# --- chapter 6: parameters ---------------------------------------------------------------------


def test_tip_inertia_and_damping():
    d = Drill()
    rho = STEEL_DENSITY
    strip = rho * d.diameter * d.web * (d.diameter**2 + d.web**2) / 12 * d.length / 3
    assert torsion.tip_inertia(d) == pytest.approx(strip, rel=1e-14, abs=0)
    assert torsion.tip_inertia(d, section="cylinder") == pytest.approx(
        rho * math.pi * d.diameter**4 / 32 * d.length / 3, rel=1e-12, abs=0
    )
    J = torsion.tip_inertia(d)
    kt = torsion.measured_kt()
    C = torsion.damping_coefficient(0.07, kt, J)
    assert C / (2 * math.sqrt(kt * J)) == pytest.approx(0.07, rel=1e-12, abs=0)
    # the torsional natural frequency is thousands of times the spindle speed at 100 rpm
    assert torsion.natural_frequency(kt, J) / float(rpm_to_rad_s(100)) > 5000
    with pytest.raises(ValueError, match="section must be one of"):
        torsion.tip_inertia(d, section="hollow")
    with pytest.raises(ValueError, match="zeta"):
        torsion.damping_coefficient(-0.1, kt, J)


def test_drilling_torque_against_the_power_route():
    # Sandvik's catalogue units: P_c = f v_c D k_c / 240e3 [kW], M_c = P_c 30e3 / (pi n) [N m]
    D_mm, f_mm, n = 13.0, 0.2, 500.0
    kc1, mc, kappa = 1350.0, 0.21, math.radians(59.0)
    kc = kc1 * (f_mm / 2 * math.sin(kappa)) ** (-mc)
    vc = math.pi * D_mm * n / 1000.0
    Pc = f_mm * vc * D_mm * kc / 240e3
    M = Pc * 30e3 / (math.pi * n)
    assert torsion.drilling_torque(D_mm * MM, f_mm * MM, kc1 * 1e6, mc) == pytest.approx(M, rel=1e-12, abs=0)
    # a positive rake lowers it by (1 - gamma/100)
    assert torsion.drilling_torque(D_mm * MM, f_mm * MM, kc1 * 1e6, mc, rake=math.radians(20)) == pytest.approx(
        0.8 * M, rel=1e-12, abs=0
    )
    # the catalogue formula agrees with the same catalogue's power formula to 2 %
    K = 2.22
    Mcat = torsion.drilling_torque_catalogue(D_mm * MM, f_mm * MM, K)
    Pcat = K * D_mm**2 * n * (0.647 + 17.29 * f_mm) * 1e-6  # kW
    assert Mcat == pytest.approx(9549.3 * Pcat / n, rel=0.02, abs=0)
    # and both routes give a 13 mm drill in steel a torque of order 10 N m
    assert 5 < M < 20 and 5 < Mcat < 20
    with pytest.raises(ValueError, match="point_angle"):
        torsion.drilling_torque(0.013, 2e-4, 1.35e9, 0.21, point_angle=math.pi)
    with pytest.raises(ValueError, match="feed"):
        torsion.drilling_torque(0.013, 0.0, 1.35e9, 0.21)


# --- chapter 6: stiffness models ---------------------------------------------------------------

W = float(rpm_to_rad_s(100.0))
KT, KC = 326.54, 100.0


def _t(phase):
    return np.asarray(phase) / W


def test_system_stiffness_models():
    ph = np.array([0.25, 0.5, 0.75, 1.25, 1.5, 1.75]) * np.pi
    lin = torsion.system_stiffness(_t(ph), W, KT, KC, "linear")
    bil = torsion.system_stiffness(_t(ph), W, KT, KC, "bilinear")
    hs = torsion.system_stiffness(_t(ph), W, KT, KC, "half-sine")
    lit = torsion.system_stiffness(_t(ph), W, KT, KC, "half-sine", as_printed=True)
    assert np.all(lin == KT)
    assert bil.tolist() == [KT] * 3 + [KT + KC] * 3
    assert hs[:3].tolist() == [KT] * 3
    assert hs[3:] == pytest.approx(KT + KC * np.abs(np.sin(ph[3:])), rel=1e-12, abs=0)
    assert hs[4] == pytest.approx(KT + KC, rel=1e-12, abs=0)  # the peak, at 3 pi / 2
    assert np.all(lit[3:] < KT)  # eq 6.5 as printed lowers the stiffness
    # the half-sine model is continuous at the switches, the bilinear one jumps
    for k in (1, 2, 3):
        a, b = torsion.system_stiffness(_t([k * np.pi - 1e-7, k * np.pi + 1e-7]), W, KT, KC, "half-sine")
        assert abs(a - b) < 1e-3
    assert torsion.system_stiffness(_t(np.pi), W, KT, KC, "bilinear") == KT  # 0 < wt <= pi
    assert torsion.system_stiffness(0.0, W, KT, KC, "bilinear") == KT + KC  # wt = 0 is 2 pi
    assert torsion.system_stiffness(np.zeros((2, 3)), W, KT, KC, "half-sine").shape == (2, 3)


def test_system_stiffness_rejects_bad_input():
    with pytest.raises(ValueError) as e:
        torsion.system_stiffness(0.1, W, KT, KC, "quadratic")
    for name in torsion.MODELS:
        assert name in str(e.value)
    with pytest.raises(ValueError, match="kt"):
        torsion.system_stiffness(0.1, W, -1.0, KC, "linear")
    with pytest.raises(ValueError, match="omega"):
        torsion.system_stiffness(0.1, 0.0, KT, KC, "linear")
    with pytest.raises(ValueError, match="t must be finite"):
        torsion.system_stiffness([0.1, np.nan], W, KT, KC, "linear")


# --- chapter 6: the response -----------------------------------------------------------------

J = torsion.tip_inertia()
C = torsion.damping_coefficient(0.07, KT, J)
T = 9.5
T_END = 3 * 2 * np.pi / W
RADAU = torsion.Solver("radau", rtol=1e-11, steps_per_rev=2000)


def P(lam=0.5, model="half-sine", **kw):
    """Eq 6.6 at 100 rpm, T = 9.5 N m, zeta = 0.07 (C_d = C)."""
    return torsion.TorsionParams(KT, KC, J, 0.07, T, lam, W, model).replace(**kw)


def test_parameters_hold_eq_6_6_and_validate():
    p = P()
    assert p.C == pytest.approx(C, rel=1e-15, abs=0) and p.natural_frequency == math.sqrt(KT / J)
    assert p.decay_time == pytest.approx(1 / (0.07 * math.sqrt(KT / J)), rel=1e-15, abs=0)
    assert p.static_twist == T / KT
    t = np.linspace(0, T_END, 7)
    assert np.array_equal(p.stiffness(t), torsion.system_stiffness(t, W, KT, KC, "half-sine"))
    assert np.array_equal(p.torque(t), torsion.torque(t, T, 0.5, W))
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.kt = 1.0
    # the defaults are the thesis case of chapter 6: eq 5.4, eq 6.1, the strip's J, zeta 0.07, type A, 100 rpm
    d = torsion.TorsionParams()
    assert (d.kt, d.kc, d.zeta, d.lam, d.model) == (torsion.measured_kt(13.0), 100.0, 0.07, 0.5, "half-sine")
    assert d.J == torsion.tip_inertia() and d.omega == W
    assert d.mean_torque == torsion.CuttingConditions().torque(13e-3)
    assert d.to_record()["C"] == d.C
    for change, msg in (
        ({"model": "cubic"}, "model must be one of"),
        ({"kt": 0.0}, "kt"),
        ({"J": -1.0}, "J"),
        ({"lam": -0.1}, "lam"),
        ({"zeta": -0.1}, "zeta"),
        ({"omega": 0.0}, "omega"),
        ({"mean_torque": float("nan")}, "mean_torque"),
    ):
        with pytest.raises(ValueError, match=msg):
            P(**change)


@pytest.mark.parametrize("model", ["linear", "bilinear"])
@pytest.mark.parametrize("theta0", ["static", "rest"])
def test_magnus_matches_the_closed_form(model, theta0):
    ex = torsion.simulate_exact(P(0.5, model), T_END, theta0=theta0)
    mg = torsion.simulate(P(0.5, model), T_END, theta0=theta0)
    assert np.max(np.abs(mg.theta - ex.theta)) < 1e-9 * np.max(np.abs(ex.theta))
    assert np.max(np.abs(mg.dtheta - ex.dtheta)) < 1e-7 * np.max(np.abs(ex.dtheta))
    assert mg.segments == ex.segments and mg.theta0 == ex.theta0 == ex.theta[0]
    assert ex.method == "exact" and ex.solver is None and mg.solver == torsion.Solver()


def test_closed_form_is_the_harmonic_steady_state():
    """The linear model after the transient is T/K - T lambda |H| sin(wt - phi) exactly."""
    ex = torsion.simulate_exact(P(0.5, "linear"), T_END, theta0="rest")
    H = 1.0 / (KT - J * W**2 + 1j * C * W)
    steady = T / KT + np.imag(-T * 0.5 * H * np.exp(1j * W * ex.t))
    late = ex.t > 0.01
    assert np.max(np.abs(ex.theta - steady)[late]) < 1e-12 * T / KT


def test_half_sine_magnus_radau_and_convergence():
    ref = torsion.simulate(P(), T_END, solver=RADAU)
    errs = []
    for sf in (2.0, 1.0, 0.5):
        r = torsion.simulate(P(), T_END, solver=torsion.Solver(step_factor=sf))
        errs.append(np.max(np.abs(r.theta - ref.theta)) / np.max(np.abs(ref.theta)))
    assert errs[1] < 1e-7
    assert errs[0] / errs[1] > 12 and errs[1] / errs[2] > 12  # fourth order in the step (16 ideal; 16-18 observed)


def test_magnus_steps_are_capped_per_revolution():
    """omega_t = omega / 2: the step must not be set by the torsional frequency alone (else it spans half a
    revolution and the result depends on the output spacing)."""
    p = P(kc=300.0, J=KT / (0.5 * W) ** 2)
    for n in (2, 7, 13):
        mg = torsion.simulate(p, 1.7, n_out=n)
        ref = torsion.simulate(p, 1.7, n_out=n, solver=torsion.Solver("radau", rtol=1e-11))
        assert np.max(np.abs(mg.theta - ref.theta)) < 1e-6 * np.max(np.abs(ref.theta)), n
        assert mg.nsteps >= 1.7 * W / (2 * np.pi) * torsion.MIN_STEPS_PER_REV


def test_closed_form_covers_the_last_sample_when_a_switch_rounds_onto_t_end():
    """t_end = 1.8 s is 6 pi / omega up to rounding: the last segment must still end at t_end."""
    ex = torsion.simulate_exact(P(0.5, "bilinear"), 1.8, n_out=1_800_001)
    coarse = torsion.simulate_exact(P(0.5, "bilinear"), 1.8, n_out=4001)
    assert np.all(np.isfinite(ex.theta))
    assert np.max(np.abs(ex.theta[::450] - coarse.theta)) < 1e-12 * np.max(coarse.theta)


@pytest.mark.parametrize("lam", [0.2, 0.5])
def test_extremes_resolve_the_ringing_against_the_closed_form(lam):
    """Sampled extremes of the bilinear response alias the ~0.1 ms ringing; response_extremes must not."""
    te = 1.1 * 2 * np.pi / W  # both switches of a revolution and the start of the next
    e = torsion.response_extremes(P(lam, "bilinear"), te)
    ex = torsion.simulate_exact(P(lam, "bilinear"), te, n_out=2_000_001)  # 0.35 us spacing
    kmax, kmin = int(np.argmax(ex.theta)), int(np.argmin(ex.theta))
    ref_max = hermite_extreme(ex.t, ex.theta, ex.dtheta, kmax, +1)[1]
    ref_min = hermite_extreme(ex.t, ex.theta, ex.dtheta, kmin, -1)[1]
    assert abs(e.max - ref_max) < 5e-9 and abs(e.min - ref_min) < 5e-9
    coarse = torsion.simulate(P(lam, "bilinear"), te)
    assert e.max - coarse.theta.max() > 1e-4  # the output grid alone misses the overshoot
    # the overshoot after the switch back to K_t at 2 pi: about the jump above the quasi-static T/K_t
    assert T / KT < e.max < T / KT + T * (1 / KT - 1 / (KT + KC))
    # smooth responses: the dense refinement changes the sampled extremes by at most the kink's small ringing
    hs = torsion.response_extremes(P(lam), te)
    hs0 = torsion.simulate(P(lam), te)
    assert 0 <= hs.max - hs0.theta.max() < 2e-6 and 0 <= hs0.theta.min() - hs.min < 2e-6
    assert e.to_record()["max_rad"] == e.max
    with pytest.raises(ValueError, match="t_from"):
        torsion.response_extremes(P(lam, "bilinear"), te, t_from=2 * te)


def test_quasi_static_peak_suppression_readings():
    # phase reading (eqs 6.2-6.5): closed form, equal for both nonlinear models, and the brute-force phase maximum
    for lam in (0.2, 0.5, 1.0):
        s = np.linspace(0, 1, 200001)
        brute = 1 - np.max((1 + lam * s) * KT / ((1 + lam) * (KT + KC * s)))
        for model in ("bilinear", "half-sine"):
            assert torsion.quasi_static_peak_suppression(P(lam, model)) == pytest.approx(brute, rel=0, abs=1e-9)
    assert torsion.quasi_static_peak_suppression(P(0.5)) == pytest.approx(1 - KT / (KT + KC), rel=1e-12, abs=0)
    assert torsion.quasi_static_peak_suppression(P(0.2)) == pytest.approx(1 - 1 / 1.2, rel=1e-12, abs=0)
    assert torsion.quasi_static_peak_suppression(P(0.5, "linear")) == 0.0
    # the theta-dot reading engages K_c on pi/2 < wt < 3 pi/2: the peak at 3 pi/2 is not suppressed at all
    for model in ("bilinear", "half-sine"):
        for lam in (0.2, 0.5):
            assert abs(torsion.quasi_static_peak_suppression(P(lam, model), engage="rate")) < 1e-9
    with pytest.raises(ValueError, match="engage"):
        torsion.quasi_static_peak_suppression(P(0.5), engage="velocity")


@pytest.mark.parametrize("model", torsion.MODELS)
def test_quasi_static_limit_after_the_transient(model):
    """omega_t / omega ~ 5600: theta follows T (1 - lambda sin wt) / K_s(t) once the start-up ringing has died.

    Tolerance: the leading correction is the damping lag, 2 zeta omega / omega_t ~ 2.5e-5 of theta; we
    require 1e-4. For the bilinear model the stiffness jump rings anew at each half revolution (a free
    vibration of amplitude T/K_t - T/(K_t + K_c) decaying as exp(-zeta omega_t t)); the check there
    excludes 5 ms after each switch.
    """
    r = torsion.simulate(P(0.5, model), T_END, theta0="rest", n_out=20001)
    decay = 1.0 / (0.07 * r.natural_frequency)  # e-folding time of the ringing, 0.24 ms
    keep = r.t > 20 * decay
    away = keep & (np.mod(r.t, np.pi / W) > 20 * decay)  # and 5 ms clear of every switch or kink of K_s
    scale = np.max(np.abs(r.quasi_static))
    dev = np.max(np.abs(r.theta - r.quasi_static)[away if model == "bilinear" else keep]) / scale
    assert dev < 1e-4
    assert r.quasi_static_deviation(20 * decay, 20 * decay if model == "bilinear" else None) == dev
    dev_away = np.max(np.abs(r.theta - r.quasi_static)[away]) / scale
    assert 1e-6 < dev_away < 3e-5  # the damping lag is there, and is small
    if model != "bilinear":
        # the first-order correction -(J qs'' + C qs')/K_s accounts for it
        q1 = torsion.quasi_static(P(0.5, model), r.t, first_order=True)
        assert np.max(np.abs(r.theta - q1)[away]) / scale < 1e-3 * dev_away
    # at the very start, from rest, it is not quasi-static: the drill overshoots to about twice the static twist
    start = torsion.simulate(P(0.5, model), 2e-3, theta0="rest", n_out=2001)
    assert np.max(start.theta) > 1.5 * T / KT


def test_quasi_static_fails_when_the_drill_is_slow():
    """The check can fail: with J so large that omega_t is near the spindle speed, theta is far from T/K."""
    r = torsion.simulate(P(0.5, "linear", J=KT / (3 * W) ** 2), T_END)
    late = r.t > T_END / 3
    assert np.max(np.abs(r.theta - r.quasi_static)[late]) > 0.05 * T / KT


def test_nonlinear_stiffness_suppresses_the_peaks_by_the_stiffness_ratio():
    lin = torsion.simulate(P(0.5, "linear"), T_END)
    hs = torsion.simulate(P(0.5), T_END)
    # lambda K_t > K_c: the peak stays at 3 pi / 2, divided by (K_t + K_c)/K_t
    assert np.max(hs.theta) / np.max(lin.theta) == pytest.approx(KT / (KT + KC), rel=1e-4, abs=0)
    assert 1 - np.max(hs.theta) / np.max(lin.theta) == pytest.approx(
        torsion.quasi_static_peak_suppression(P(0.5)), rel=1e-3, abs=0
    )
    # the first half cycle (K_s = K_t) is untouched: same minima
    assert np.min(hs.theta) == pytest.approx(np.min(lin.theta), rel=1e-4, abs=0)
    # lambda K_t < K_c: T (1 + lambda s)/(K_t + K_c s) falls with s, the peak is the mean twist T/K_t
    hs_b = torsion.simulate(P(0.2), T_END)
    assert np.max(hs_b.theta) == pytest.approx(T / KT, rel=1e-4, abs=0)


def test_coupling_with_a_slow_theta_c_shifts_theta_down_by_theta_c():
    thc = lambda t: 2e-3 * (1.0 + 0.5 * np.sin(3 * W * t)) ** 2  # noqa: E731  slow, positive
    unc = torsion.simulate(P(), T_END)
    cpl = torsion.simulate(P(), T_END, coupling=thc)
    late = cpl.t > 0.01
    diff = cpl.theta - unc.theta
    assert np.all(diff[late] < 0)
    assert np.max(np.abs(diff + thc(cpl.t))[late]) < 1e-4 * 2e-3 * 2.25
    assert np.max(np.abs(cpl.theta - cpl.quasi_static)[late]) < 1e-4 * np.max(np.abs(cpl.quasi_static))
    # arrays are interpolated the same way
    ts = np.linspace(0, T_END, 20001)
    cpl2 = torsion.simulate(P(), T_END, coupling=(ts, thc(ts)))
    assert np.max(np.abs(cpl2.theta - cpl.theta)) < 1e-9


def test_simulate_rejects_bad_input():
    cases = [
        ({"n_out": 1}, "n_out"),
        ({"theta0": "moving"}, "theta0"),
        ({"coupling": ([0, 1], [0, 1])}, "coupling"),
        ({"t_end": 0.0}, "t_end"),
    ]
    for change, msg in cases:
        with pytest.raises(ValueError, match=msg):
            torsion.simulate(P(), **{"t_end": T_END, **change})
    with pytest.raises(ValueError, match="method must be one of"):
        torsion.Solver("euler")
    with pytest.raises(ValueError, match="step_factor"):
        torsion.Solver(step_factor=20.0)
    with pytest.raises(ValueError, match="steps_per_rev"):
        torsion.Solver("radau", steps_per_rev=2)
    with pytest.raises(ValueError, match="piecewise-constant"):
        torsion.simulate_exact(P(), T_END)


# --- chapter 6: the coupled model with the chapter-4 orbit ----------------------------------------


def test_coupled_model_with_the_orbit():
    p = orbit.OrbitParams(rpm=100.0, force=0.2, lam=1.0)
    t_end = 0.6
    cr = coupling.simulate_coupled(P(), p, t_end)
    assert cr.bounded
    assert cr.inputs.params == P() and cr.inputs.t_end == t_end and cr.inputs.radius == 6.5e-3
    assert cr.inputs.orbit_params is p and cr.inputs.to_record()["rpm"] == 100.0
    # theta_c = S / R from the dimensional orbit
    t_c, th_c = coupling.coupling_twist(cr.orbit, p, Drill().diameter / 2)
    assert np.allclose(t_c, cr.orbit.tau / p.omega_n, rtol=1e-14, atol=0)
    assert np.allclose(th_c, p.delta * np.hypot(cr.orbit.x, cr.orbit.y) / 6.5e-3, rtol=1e-14, atol=0)
    # the interpolated theta_c the integrator saw matches the orbit's own evaluation
    z, _ = cr.orbit.evaluate(cr.coupled.t * p.omega_n)
    assert np.max(np.abs(cr.coupled.theta_c - p.delta * np.abs(z) / 6.5e-3)) < 1e-5 * np.max(th_c)
    late = cr.coupled.t > 0.02
    diff = cr.coupled.theta - cr.uncoupled.theta
    assert np.max(np.abs(diff + cr.coupled.theta_c)[late]) < 1e-3 * np.max(th_c)  # smaller by theta_c ...
    # ... but not strictly: resolved at 1 us near the centre passages, the inertial term (J thc'' + C thc')/K_s
    # exceeds theta_c there (reviewer: +9.6e-10 rad at t = 49.0 ms, theta_c = 9.9e-9 rad)
    cd = coupling.coupling_difference(cr, t_from=0.02)
    assert cd.bound < 1e-3 * np.max(th_c)
    assert 5e-10 < cd.excursion < 2e-9 and not cd.always_smaller
    assert cd.t_excursion == pytest.approx(0.0490, rel=0, abs=5e-4)
    assert cd.theta_c_at_excursion < 2e-8 and cd.n_positive > 5
    assert cd.bound >= np.max(np.abs(diff + cr.coupled.theta_c)[late])  # the dense bound covers the samples
    # the directly integrated difference (T = 0, by linearity) is coupled - uncoupled
    d = torsion.simulate(
        cr.inputs.params.replace(mean_torque=0.0, lam=0.0),
        t_end,
        coupling=coupling.coupling_callable(cr.orbit, p),
        n_out=cr.coupled.t.size,
    )
    assert np.max(np.abs(d.theta - diff)) < 1e-12 * np.max(cr.uncoupled.theta)
    # no wall contact at F = 0.2 N: the orbit stays inside the clearance
    assert cr.max_r < 1.0
    # the summary of sections 6.6-6.7 carries the same dense measurement
    s = cr.summary(t_from=0.02)
    assert s.difference == cd and not s.always_smaller and "not strictly" in s.verdict
    assert s.to_record()["bound_rad"] == cd.bound and s.to_record()["max_r"] == cr.max_r


def test_unbounded_orbit_gives_no_coupled_response_and_one_warning():
    p = orbit.OrbitParams(rpm=2000.0, force=3.0, lam=5.0)
    with pytest.warns(RuntimeWarning) as rec:
        cr = coupling.simulate_coupled(P(), p, 0.09)
    assert len(rec) == 1 and "unbounded" in str(rec[0].message)
    assert not cr.bounded and cr.coupled is None and cr.uncoupled is not None
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cr2 = coupling.simulate_coupled(P(), p, 0.09, warn=False)
    assert not cr2.bounded
    with pytest.raises(ValueError, match="unbounded"):
        coupling.coupling_difference(cr2)
    assert cr2.summary().to_record() == {"rpm": 2000.0, "force_N": 3.0, "lam": 5.0, "bounded": False}
