"""drillcore.lumped, chapter 4's lumped drill (section 4.5): the one chain from a Drill to K_d, K_w, alpha, k,
omega_n, checked against the thesis's own numbers (eqs 4.42-4.47), the limits of eq 4.27, a second route for each
model's K_d and f_1, and the orbit it feeds."""

import json
import math

import numpy as np
import pytest

from drillcore import Drill, lumped, modal, orbit, static
from drillcore import twisted as tw
from drillcore.lumped import LumpedParameters
from drillcore.repro import thesis

D = Drill()
R = D.diameter / 2


def test_thesis_drill_single_plane_is_section_4_5():
    """The thesis's chain (chapters 2, 3, 5) gives eqs 4.42-4.47 to their printed digits."""
    p = lumped.lumped_parameters(D)
    assert p.model == "single-plane"
    assert p.Kt == pytest.approx(thesis.value("4.42", 1), rel=1e-4)  # 5.6992 x 180/pi; the thesis prints 326.529
    assert p.Kd / 1e3 == pytest.approx(thesis.value("4.43"), rel=1e-4)
    assert p.Kw == pytest.approx(thesis.value("4.44"), rel=1e-4)
    assert p.alpha == pytest.approx(thesis.value("4.46"), rel=1e-4)
    assert p.k / 1e3 == pytest.approx(thesis.value("4.47"), rel=1e-4)
    assert "measured" in p.kt_source and "chapter 2" in p.kd_source and "m = 0.2041 kg/m" in p.omega_n_source


def test_equivalent_stiffness_limits():
    """eq 4.27: two equal springs give their own stiffness; a rigid wall (K_w -> inf) gives 4 K_d; symmetric."""
    assert lumped.equivalent_stiffness(5e4, 5e4) == pytest.approx(5e4, rel=1e-15)
    assert lumped.equivalent_stiffness(3e4, 3e4 * 1e12) == pytest.approx(4 * 3e4, rel=1e-5)
    assert lumped.equivalent_stiffness(2e4, 7e6) == lumped.equivalent_stiffness(7e6, 2e4)
    assert lumped.stiffness_ratio(6e6, 3e4) == 200.0
    with pytest.raises(ValueError, match="Kw must satisfy"):
        lumped.equivalent_stiffness(1.0, 0.0)


def test_work_stiffness_is_eq_4_6_and_refuses_a_non_positive_one():
    # K_t = 326.54 N m/rad over r = 6.5 mm: 326.54 / 42.25e-6 = 7 728 757.4 N/m, less K_d
    assert lumped.work_stiffness(326.54, 37145.0, 6.5e-3) == pytest.approx(7728757.396 - 37145.0, rel=1e-9)
    with pytest.raises(
        ValueError, match=r"K_w = K_t/r\^2 - K_d = .* <= 0 \(two-plane model\).*kt_Nm_per_rad > K_d r\^2"
    ):
        lumped.work_stiffness(0.5 * 37145.0 * R**2, 37145.0, R, "two-plane")
    with pytest.raises(ValueError, match=r"<= 0 \(single-plane model\)"):
        lumped.lumped_parameters(D, kt=1.0)


def test_each_models_stiffness_and_frequency_by_a_second_route():
    """K_d: the single-plane one is chapter 2's closed-form tip deflection, the two-plane one the two-plane FE
    (drillcore.twisted) along the load; f_1: chapter 3's exact-flexibility FE, the two-plane Ritz route against the
    two-plane finite elements."""
    one, two = lumped.lumped_parameters(D), lumped.lumped_parameters(D, model="two-plane")
    assert one.Kd == pytest.approx(1.0 / abs(static.tip_deflection(D, 0.0, 1.0, method="bvp")), rel=1e-6)
    assert one.Kd == pytest.approx(tw.lateral_stiffness(D, coupling=False), rel=1e-6)
    assert two.Kd == pytest.approx(1.0 / abs(tw.tip_displacement(D, 0.0, 1.0, method="closed")[0]), rel=1e-6)
    m = D.mass_per_length()
    assert one.f1_Hz == pytest.approx(tw.natural_frequencies(D, m, 1, coupling=False)[0], rel=1e-5)
    fe = [tw.natural_frequencies(D, m, 1, method="fe", n_elements=n)[0] / two.f1_Hz - 1 for n in (160, 320)]
    assert abs(fe[1]) < 2e-7 and abs(fe[1]) < abs(fe[0]) / 8  # the FE converges to the (spectral) Ritz value
    assert 3.0 < one.Kd / two.Kd < 4.0 and one.omega_n > two.omega_n  # the softer, slower two-plane drill
    assert two.mass == pytest.approx(two.Kd / two.omega_n**2, rel=1e-15)


def test_the_drill_carries_its_mass_and_kt_is_given_or_measured():
    heavy = D.replace(density=2 * D.material.density)
    a, b = lumped.lumped_parameters(D), lumped.lumped_parameters(heavy)
    assert b.omega_n == pytest.approx(a.omega_n / math.sqrt(2), rel=1e-12) and b.Kd == a.Kd
    given = lumped.lumped_parameters(D, kt=400.0, f1_Hz=300.0)
    assert given.Kt == 400.0 and given.omega_n == 2 * math.pi * 300.0 and given.omega_n_source == "given f_1"
    with pytest.raises(ValueError, match="model must be one of"):
        lumped.lumped_parameters(D, model="three-plane")
    with pytest.raises(ValueError, match="drill must be a drillcore.Drill"):
        lumped.lumped_parameters("13 mm")


def test_record_and_orbit():
    p = lumped.lumped_parameters(D, model="two-plane")
    rec = p.to_record()
    json.dumps(rec)
    assert rec["Kd_N_per_m"] == p.Kd and rec["omega_n_rad_per_s"] == p.omega_n and rec["f1_Hz"] == p.f1_Hz
    o = orbit.OrbitParams.from_lumped(p, rpm=500.0)
    assert (o.alpha, o.k, o.omega_n, o.rpm) == (p.alpha, p.k, p.omega_n, 500.0) and o.xi == orbit.OrbitParams().xi
    assert p.f0(0.2, 40e-6) == pytest.approx(0.2 / (p.k * 40e-6), rel=1e-15)
    assert len(p.table().splitlines()) == 4
    with pytest.raises(ValueError, match="lumped must be a drillcore.lumped.LumpedParameters"):
        orbit.OrbitParams.from_lumped({"alpha": 200.0})


def test_derived_parameters_is_the_single_plane_chain():
    d, p = orbit.derived_parameters(), lumped.lumped_parameters(D)
    assert (d.Kt, d.Kd, d.Kw, d.alpha, d.k, d.omega_n) == (p.Kt, p.Kd, p.Kw, p.alpha, p.k, p.omega_n)
    assert d.omega_n == modal.first_natural_frequency_rad_s(D, D.mass_per_length(), 0.0)


def test_model_pair():
    pair = lumped.model_pair(D, 326.54)
    assert pair.single == lumped.lumped_parameters(D, 326.54) and pair.two == lumped.lumped_parameters(
        D, 326.54, "two-plane"
    )
    assert pair.model("two-plane") is pair.two and pair.model("single-plane") is pair.single
    with pytest.raises(ValueError, match="model must be one of"):
        pair.model("three-plane")
    rec = pair.to_record()
    json.dumps(rec, default=lambda a: np.asarray(a).tolist())
    assert set(rec["two-plane"]) == set(rec["single-plane"]) | {
        "Kd_magnitude_N_per_m",
        "tip_principal_stiffness_N_per_m",
    }
    Kp = pair.tip_principal_stiffness
    assert Kp[0] < pair.Kd_magnitude <= pair.two.Kd < Kp[1]
    table = pair.table([37.1457, 2092.3, 7691.35, 207.06, 129.9, float("nan")])
    assert table.splitlines()[1].startswith("K_d [N/mm]") and "principal" in table.splitlines()[-1]
    rows = pair.differences([1, 2, 3, 4, 5])
    assert [r[0] for r in rows] == ["K_d", "omega_n", "K_w", "alpha = K_w/K_d", "k"]
    assert [r[4] for r in rows] == ["N/mm", "rad/s", "N/mm", "", "N/mm"]
    f = lumped.model_pair(D, 326.54, f1_single_Hz=440.0, f1_two_Hz=220.0)
    assert (f.single.f1_Hz, f.two.f1_Hz) == pytest.approx((440.0, 220.0), rel=1e-15)


def test_lumped_parameters_is_frozen():
    p = LumpedParameters("single-plane", 1.0, 2.0, 3.0, 1.5, 2.4, 100.0, 0.005)
    with pytest.raises(AttributeError):
        p.Kd = 3.0
