"""Chapter 3: natural frequencies, mode shapes and the harmonic response of the twisted drill."""

import math

import numpy as np
import pytest
from conftest import chapter_ids

from drillcore import Drill, modal, static
from drillcore.params import MM

STEM = "ch03_modal"
D100 = Drill(length=100 * MM)  # the drill of figs 3.2, 3.3
M_STEEL = D100.mass_per_length()  # the 13 x 2 mm steel strip, 0.2041 kg/m
BETA_L = (1.87510407, 4.69409113, 7.85475744)


# --- analytic limits -----------------------------------------------------------------------------
def test_characteristic_roots_are_the_textbook_values():
    assert modal.cantilever_beta_L(3) == pytest.approx(BETA_L, rel=2e-9, abs=0)
    bl = modal.cantilever_beta_L(6)
    assert np.all(np.abs(1 + np.cos(bl) * np.cosh(bl)) < 1e-9 * np.cosh(bl))
    assert bl[5] == pytest.approx((2 * 6 - 1) * math.pi / 2, rel=1e-7, abs=0)


@pytest.mark.parametrize("phase", [0.0, math.pi / 2])
def test_untwisted_strip_is_the_uniform_cantilever(phase):
    strip = D100.replace(pitch=math.inf)
    I = strip.Izz if phase == 0.0 else strip.Iyy
    exact = np.array(BETA_L) ** 2 / (2 * math.pi * strip.length**2) * math.sqrt(strip.E * I / M_STEEL)
    ours = modal.natural_frequencies(strip, M_STEEL, 3, phase=phase)
    assert np.max(np.abs(ours / exact - 1)) < 1e-5
    # and the default mesh is far better than that
    assert np.max(np.abs(ours / exact - 1)) < 1e-7
    assert modal.uniform_cantilever_frequencies(strip.length, strip.E * I, M_STEEL, 3) == pytest.approx(
        exact, rel=1e-8, abs=0
    )


def test_untwisted_mode_shapes_are_the_analytic_ones():
    strip = D100.replace(pitch=math.inf)
    md = modal.mode_shapes(strip, M_STEEL, 3, n=301)
    x, shapes = md.x, md.shapes
    for k, bl in enumerate(modal.cantilever_beta_L(3)):
        assert np.max(np.abs(shapes[k] - modal.uniform_cantilever_shape(bl, x / strip.length))) < 1e-6


@pytest.mark.parametrize("pitch_mm", [20.0, 56.0, -56.0, 300.0, math.inf])
def test_square_section_is_independent_of_pitch(pitch_mm):
    sq = D100.replace(Izz=100e-12, Iyy=100e-12, pitch=pitch_mm * MM)
    exact = modal.uniform_cantilever_frequencies(sq.length, sq.E * 100e-12, M_STEEL, 3)
    f = modal.natural_frequencies(sq, M_STEEL, 3, phase=0.7, n_elements=120)
    assert f == pytest.approx(exact, rel=1e-7, abs=0)
    same_mesh_untwisted = modal.natural_frequencies(sq.replace(pitch=math.inf), M_STEEL, 3, n_elements=120)
    assert f == pytest.approx(same_mesh_untwisted, rel=1e-12, abs=0)


# --- properties of the twisted drill ---------------------------------------------------------------
def test_twisted_frequencies_lie_between_the_two_strips():
    f = modal.natural_frequencies(D100, M_STEEL, 2)
    weak = modal.natural_frequencies(D100.replace(pitch=math.inf), M_STEEL, 2, phase=0.0)
    stiff = modal.natural_frequencies(D100.replace(pitch=math.inf), M_STEEL, 2, phase=math.pi / 2)
    assert np.all(weak < f) and np.all(f < stiff)


def test_scaling_laws():
    f = modal.natural_frequencies(D100, M_STEEL, 3, phase=0.4)
    # omega ~ sqrt(E / m)
    assert modal.natural_frequencies(D100.replace(E=4 * D100.E), M_STEEL, 3, phase=0.4) == pytest.approx(
        2 * f, rel=1e-10, abs=0
    )
    assert modal.natural_frequencies(D100, 4 * M_STEEL, 3, phase=0.4) == pytest.approx(f / 2, rel=1e-10, abs=0)
    # geometric similarity of I(x / L): L and P scaled by k -> f / k^2
    k = 1.7
    big = D100.replace(length=k * D100.length, pitch=k * D100.pitch)
    assert modal.natural_frequencies(big, M_STEEL, 3, phase=0.4) == pytest.approx(f / k**2, rel=1e-9, abs=0)


def test_phase_period_and_handedness():
    f = modal.natural_frequencies(D100, M_STEEL, 2, phase=0.3)
    assert modal.natural_frequencies(D100, M_STEEL, 2, phase=0.3 + math.pi) == pytest.approx(f, rel=1e-10, abs=0)
    left = D100.replace(pitch=-D100.pitch)  # mirror image: I(x) is the same with -phase
    assert modal.natural_frequencies(left, M_STEEL, 2, phase=-0.3) == pytest.approx(f, rel=1e-10, abs=0)
    # but the phase matters: 0 and 90 degrees differ by more than 3 %
    f90 = modal.natural_frequencies(D100, M_STEEL, 2, phase=math.pi / 2)
    assert abs(f90[0] / modal.natural_frequencies(D100, M_STEEL, 2)[0] - 1) > 0.03


def test_mesh_convergence_and_the_two_stiffness_forms():
    fine = modal.natural_frequencies(D100, M_STEEL, 3, n_elements=640)
    default = modal.natural_frequencies(D100, M_STEEL, 2)
    assert default == pytest.approx(fine[:2], rel=1e-6, abs=0)
    coarse = modal.natural_frequencies(D100, M_STEEL, 2, n_elements=20)
    assert coarse == pytest.approx(fine[:2], rel=1e-4, abs=0)  # 1e-4 already at 20 elements
    # the textbook cubic stiffness converges to the same frequencies, much more slowly
    cubic = modal.natural_frequencies(D100, M_STEEL, 3, n_elements=320, stiffness="cubic")
    assert cubic == pytest.approx(fine, rel=1e-5, abs=0)
    cubic_coarse = modal.natural_frequencies(D100, M_STEEL, 2, n_elements=20, stiffness="cubic")
    assert np.all(np.abs(cubic_coarse / fine[:2] - 1) > 1e-2)
    # errors halve by ~16 under refinement (fourth order) for the uniform beam
    strip = D100.replace(pitch=math.inf)
    exact = modal.uniform_cantilever_frequencies(strip.length, strip.E * strip.Izz, M_STEEL, 3)
    e1 = modal.natural_frequencies(strip, M_STEEL, 3, n_elements=10)[2] / exact[2] - 1
    e2 = modal.natural_frequencies(strip, M_STEEL, 3, n_elements=20)[2] / exact[2] - 1
    assert 12 < e1 / e2 < 20


def test_mode_shapes_are_mass_orthogonal_and_normalised():
    md = modal.mode_shapes(D100, M_STEEL, 3, n=2001)
    x, s = md.x, md.shapes
    assert (
        np.allclose(np.max(np.abs(s), axis=1), 1.0, rtol=1e-12, atol=0)
        and np.all(s[:, -1] > 0)
        and np.all(s[:, 0] == 0)
    )
    inner = np.trapezoid(s[:, None, :] * s[None, :, :], x, axis=2)
    off = inner / np.sqrt(np.outer(np.diag(inner), np.diag(inner)))
    assert np.max(np.abs(off - np.eye(3))) < 1e-5
    # mode k has k - 1 interior nodes
    for k in range(3):
        assert np.count_nonzero(np.diff(np.sign(s[k, 5:])) != 0) == k


def test_first_mode_resembles_the_static_deflection():
    """Section 3.3.2: 'the first mode shape is found to be similar to static compliance'."""
    md = modal.mode_shapes(D100, M_STEEL, 1, n=201)
    s = md.shapes
    c = static.deflection_curve(D100, 0.0, 1.0, n=201)
    st = c.deflection / c.deflection[-1]
    assert 1e-3 < np.max(np.abs(s[0] - st)) < 0.05


def test_stepped_beam_of_equal_segments_is_uniform():
    EI, m = 3.0, 0.2
    segs = [modal.Segment(0.03, m, EI=EI), modal.Segment(0.07, m, EI=EI)]
    md = modal.cantilever_modes(segs, 3)
    exact = modal.uniform_cantilever_frequencies(0.1, EI, m, 3)
    assert md.frequencies_Hz == pytest.approx(exact, rel=1e-7, abs=0)
    one = modal.cantilever_modes([modal.Segment(0.1, m, EI=EI)], 3, n_elements=md.n_elements)
    assert md.frequencies_Hz == pytest.approx(one.frequencies_Hz, rel=1e-11, abs=0)  # the same mesh
    assert md.x[-1] == pytest.approx(0.1, rel=1e-12, abs=0)


def test_stepped_beam_agrees_between_the_two_stiffness_forms():
    segs = [modal.Segment(0.02, 0.9, EI=40.0), modal.Segment(0.05, 0.3, EI=3.0), modal.Segment(0.03, 0.1, EI=0.5)]
    flex = modal.cantilever_modes(segs, 3, n_elements=200).frequencies_Hz
    cubic = modal.cantilever_modes(segs, 3, n_elements=200, stiffness="cubic").frequencies_Hz
    assert flex == pytest.approx(cubic, rel=2e-8, abs=0)  # both exact for uniform pieces: rounding only
    # stiffer or lighter anywhere -> higher frequencies
    stiffer = [segs[0], modal.Segment(0.05, 0.3, EI=4.0), segs[2]]
    assert np.all(modal.cantilever_modes(stiffer, 3).frequencies_Hz > flex)


def test_stepped_beam_with_unequal_masses_against_a_transfer_matrix_solve():
    """Reference: an independent transfer-matrix solve of the exact uniform-segment field equations."""
    segs = [modal.Segment(0.02, 0.9, EI=40.0), modal.Segment(0.05, 0.3, EI=3.0), modal.Segment(0.03, 0.1, EI=0.5)]
    ref = np.array([391.61879535, 1486.40206115, 3604.08535888])
    f = modal.cantilever_modes(segs, 3, n_elements=200).frequencies_Hz
    assert f == pytest.approx(ref, rel=1e-8, abs=0)
    # the per-segment mass matters: all the mass of the first segment moves f1 by far more than that
    heavy = [segs[0], modal.Segment(0.05, 0.9, EI=3.0), modal.Segment(0.03, 0.9, EI=0.5)]
    assert np.all(modal.cantilever_modes(heavy, 3, n_elements=200).frequencies_Hz < 0.9 * f)


def test_micro_drill_on_its_shank_is_converged_and_softer():
    micro = modal.scaled_drill(Drill(), 0.3 * MM, 5.5 * MM)
    shank = modal.Segment(3 * MM, 7850 * math.pi * (1 * MM) ** 2 / 4, EI=micro.E * math.pi * (1 * MM) ** 4 / 64)
    segs = [shank, modal.Segment(micro.length, micro.mass_per_length(), drill=micro)]
    flex = modal.cantilever_modes(segs, 2).frequencies_Hz
    assert flex == pytest.approx(modal.cantilever_modes(segs, 2, n_elements=640).frequencies_Hz, rel=2e-6, abs=0)
    # a flexible shank makes it softer than the flutes clamped directly
    assert np.all(flex < modal.natural_frequencies(micro, micro.mass_per_length(), 2))


def test_scaled_drill_keeps_the_shape_of_the_section():
    d = modal.scaled_drill(Drill(), 26 * MM, 200 * MM)
    assert d.pitch == pytest.approx(112 * MM, rel=1e-12, abs=0) and d.web == pytest.approx(4 * MM, rel=1e-12, abs=0)
    assert d.Izz == pytest.approx(16 * 8e-12, rel=1e-12, abs=0)
    assert d.Iyy / d.Izz == pytest.approx(357 / 8, rel=1e-12, abs=0)


def test_mass_for_frequency_inverts_the_frequency():
    m = modal.mass_for_frequency(D100, 333.0, phase=0.2)
    assert modal.natural_frequencies(D100, m, 1, phase=0.2)[0] == pytest.approx(333.0, rel=1e-12, abs=0)
    assert modal.first_natural_frequency_rad_s(D100, m, 0.2) == pytest.approx(2 * math.pi * 333.0, rel=1e-12, abs=0)


# --- the harmonic response (the thesis's route) ----------------------------------------------------
@pytest.mark.parametrize("phase", [0.0, 0.8, 2.0])
def test_static_limit_of_the_response_is_chapter_2(phase):
    y0 = modal.harmonic_tip_response(D100, M_STEEL, [0.0], phase, force=2.5)[0]
    assert y0 == pytest.approx(static.tip_deflection(D100, phase, 2.5), rel=1e-9, abs=0)


def test_shooting_and_solve_bvp_on_eq_3_9_agree():
    f = [150.0, 1200.0, 2300.0]
    a = modal.harmonic_tip_response(D100, M_STEEL, f, 0.5)
    b = modal.harmonic_tip_response(D100, M_STEEL, f, 0.5, method="bvp")
    assert b == pytest.approx(a, rel=1e-6, abs=0)
    x, ya = modal.harmonic_response(D100, M_STEEL, 900.0, 0.5, n=51)
    _, yb = modal.harmonic_response(D100, M_STEEL, 900.0, 0.5, n=51, method="bvp")
    assert np.max(np.abs(yb - ya)) < 1e-6 * np.max(np.abs(ya))


def test_sweep_peaks_are_the_eigenfrequencies():
    eig = modal.natural_frequencies(D100, M_STEEL, 3)
    sw = modal.harmonic_sweep(D100, M_STEEL, 7000.0, n=281)
    assert sw.peaks_Hz.size == 3  # every peak below 7 kHz, nothing else
    assert sw.peaks_Hz == pytest.approx(eig, rel=1e-4, abs=0)
    assert sw.peaks_Hz == pytest.approx(eig, rel=1e-7, abs=0)  # in fact to ~1e-9
    assert np.all(np.abs(sw.peaks_grid_Hz - eig) <= sw.freq_Hz[1] - sw.freq_Hz[0])
    # the response really is a pole there: |Y| grows as 1 / detuning
    f1 = sw.peaks_Hz[0]
    y = np.abs(modal.harmonic_tip_response(D100, M_STEEL, [f1 * (1 - 1e-4), f1 * (1 - 1e-6)]))
    assert y[1] / y[0] == pytest.approx(100.0, rel=1e-2, abs=0)


def test_response_at_resonance_is_the_mode_shape():
    md = modal.modes(D100, M_STEEL, 2, n=101)
    for k in range(2):
        x, s = modal.resonance_mode_shape(D100, M_STEEL, md.frequencies_Hz[k], n=101)
        assert np.max(np.abs(s - md.shapes[k])) < 3e-5  # Hermite interpolation between FE nodes
        x, y = modal.harmonic_response(D100, M_STEEL, md.frequencies_Hz[k] * (1 + 1e-7), n=101)
        y = y / y[np.argmax(np.abs(y))] * np.sign(y[-1] / y[np.argmax(np.abs(y))])
        assert np.max(np.abs(y - md.shapes[k])) < 1e-4


def test_refine_peak_needs_a_bracket():
    with pytest.raises(ValueError, match="bracket"):
        modal.refine_peak(D100, M_STEEL, 500.0, 600.0)


def test_printed_eq_3_9_forms():
    """Discrepancy 3.4: eq 3.9 with the inertia as printed (literal, or with its own derivatives)."""
    for L_mm, lit, cons in ((100.0, 231.2607, 1276.345), (96.0, 312.9532, 1385.354)):
        d = D100.replace(length=L_mm * MM)
        literal = modal.printed_eq39_resonances(d, M_STEEL, 6000.0)
        assert literal.size == 1 and literal[0] == pytest.approx(lit, rel=1e-6, abs=0)  # one resonance, no second
        consistent = modal.printed_eq39_resonances(d, M_STEEL, 6000.0, form="consistent")
        assert consistent.size == 1 and consistent[0] == pytest.approx(cons, rel=1e-6, abs=0)
        # the consistent printed inertia lies above the vertical strip (I >= Iyy): stiffer than Iyy everywhere
        up = modal.uniform_cantilever_frequencies(d.length, d.E * d.Iyy, M_STEEL, 1)[0]
        assert consistent[0] > up


def test_the_eigen_route_is_capped():
    with pytest.raises(ValueError, match="n_elements"):
        modal.natural_frequencies(D100, M_STEEL, n_elements=modal.MAX_ELEMENTS + 1)
    with pytest.raises(ValueError, match="n_modes"):
        modal.natural_frequencies(D100, M_STEEL, n_modes=modal.MAX_MODES + 1)
    assert modal.natural_frequencies(D100, M_STEEL, n_modes=modal.MAX_MODES).size == modal.MAX_MODES


# --- bad input --------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: modal.natural_frequencies(D100, 0.0), "mass_per_length"),
        (lambda: modal.natural_frequencies(D100, -1.0), "mass_per_length"),
        (lambda: modal.natural_frequencies(D100, float("nan")), "mass_per_length"),
        (lambda: modal.natural_frequencies(D100, M_STEEL, n_modes=0), "n_modes"),
        (lambda: modal.natural_frequencies(D100, M_STEEL, n_modes=2.5), "n_modes"),
        (lambda: modal.natural_frequencies(D100, M_STEEL, phase=float("inf")), "phase"),
        (lambda: modal.natural_frequencies(D100, M_STEEL, n_elements=0), "n_elements"),
        (lambda: modal.natural_frequencies(D100, M_STEEL, stiffness="exact"), "stiffness"),
        (lambda: modal.natural_frequencies("drill", M_STEEL), "drill"),
        (lambda: modal.mode_shapes(D100, M_STEEL, n=1), "n"),
        (lambda: modal.harmonic_tip_response(D100, M_STEEL, [-5.0]), "freq_Hz"),
        (lambda: modal.harmonic_tip_response(D100, M_STEEL, [100.0], method="ode"), "method"),
        (lambda: modal.harmonic_sweep(D100, M_STEEL, 0.0), "f_max_Hz"),
        (lambda: modal.harmonic_sweep(D100, M_STEEL, 100.0, f_min_Hz=200.0), "f_max_Hz"),
        (lambda: modal.mass_for_frequency(D100, 0.0), "f1_Hz"),
        (lambda: modal.Segment(0.1, 0.2), "EI"),
        (lambda: modal.Segment(0.1, 0.2, EI=1.0, drill=D100), "EI"),
        (lambda: modal.Segment(-0.1, 0.2, EI=1.0), "length"),
        (lambda: modal.printed_eq39_resonances(D100, M_STEEL, 1000.0, form="eq3.2"), "form"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


# --- the chapter-3 results record (needs `make figures`) ---------------------------------------------
# Thesis numbers our computation does not reproduce, each explained in discrepancies/ch03.md
KNOWN_DIFFERENCES = {"3.3a", "3.3b", "f2_over_f1"}


def test_every_chapter3_number_is_checked(results, thesis_checks):
    thesis_checks(results(STEM), chapter_ids("3."), KNOWN_DIFFERENCES, "ch03.md")


def test_recorded_frequencies_are_the_model(results):
    v = results(STEM)["values"]
    m = v["mass_per_length_kg_per_m"]
    assert m == pytest.approx(D100.mass_per_length(), rel=1e-12, abs=0)
    f = modal.natural_frequencies(D100, m, 2)
    assert v["f1_Hz"] == pytest.approx(f[0], rel=1e-12, abs=0) and v["f2_Hz"] == pytest.approx(f[1], rel=1e-12, abs=0)
    assert v["omega_n_rad_per_s"] == pytest.approx(2 * math.pi * f[0], rel=1e-12, abs=0)
    assert v["sweep_peaks_Hz"][:2] == pytest.approx(f, rel=1e-4, abs=0)
    # the coupled two-plane model beside the single-plane one (discrepancy 3.7)
    from drillcore import twisted

    assert v["f_two_plane_Hz"] == pytest.approx(twisted.natural_frequencies(D100, m, n_modes=4), rel=1e-12, abs=0)
    assert v["f_two_plane_Hz"][0] < 0.55 * v["f1_Hz"]
    ch4 = v["chapter4"]
    assert ch4["length_mm"] == 96.0
    assert ch4["omega_n_rad_per_s"] == pytest.approx(modal.first_natural_frequency_rad_s(Drill(), m), rel=1e-12, abs=0)
    # the mass table: (a) the strip, (b) the mass that gives 333 Hz, at L = 96 and 100 mm
    rows = {(r["mass"], r["length_mm"]): r for r in v["mass_table"]}
    assert set(rows) == {("strip", 96.0), ("strip", 100.0), ("f1=333Hz", 96.0), ("f1=333Hz", 100.0)}
    for L in (96.0, 100.0):
        assert rows[("f1=333Hz", L)]["f1_Hz"] == pytest.approx(333.0, rel=1e-9, abs=0)
        assert rows[("f1=333Hz", L)]["f2_over_f1"] == pytest.approx(rows[("strip", L)]["f2_over_f1"], rel=1e-9, abs=0)


# --- result objects and the chapter-3 studies ----------------------------------------------------
def test_mode_shapes_is_a_modes_result():
    md = modal.mode_shapes(D100, M_STEEL, 2, n=51)
    assert isinstance(md, modal.Modes) and md.shapes.shape == (2, md.x.size)
    assert md.n_modes == 2 and md.to_record()["f_Hz"] == pytest.approx(modal.natural_frequencies(D100, M_STEEL, 2))

    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    md.plot_shapes(ax)
    (line,) = md.plot_shape(ax, 1, x_offset=1 * MM, fmt=":")
    assert len(ax.get_lines()) == 3 and line.get_xdata()[0] == pytest.approx(1.0)
    assert ax.get_lines()[0].get_label().startswith("mode 1: f = ")
    modal.plot_weak_axis_lines(ax, D100, 0.0)
    assert len(ax.get_lines()) == 3 + 4  # the weak axis faces the load at x = 0, P/2, P, 3P/2
    plt.close(fig)


def test_strip_mass_and_lengths():
    m, src = modal.strip_mass(D100, 7850.0)
    assert m == D100.mass_per_length(7850.0) and src.startswith("strip: 7850 kg/m^3 x 13.00 mm x 2.00 mm")
    assert modal.strip_mass(D100, 7850.0, 0.3) == (0.3, "given (mass_per_length_kg_per_m)")
    assert modal.thesis_lengths_mm(D100) == [96.0, 100.0]
    assert modal.thesis_lengths_mm(D100.replace(length=80 * MM)) == [80.0, 96.0, 100.0]


def test_uniform_node_of_mode_two():
    assert modal.uniform_cantilever_node(2) == pytest.approx(0.7834, abs=1e-4)  # Blevins: x/L = 0.783


def test_uniform_and_square_checks_pass():
    u = modal.uniform_check(D100, M_STEEL)
    assert u.passed and set(u.to_record()) == {"Izz", "Iyy"}
    assert u.to_record()["Izz"]["max_rel_err"] < 1e-5 and "textbook" in u.table()
    sq = modal.square_section_check(D100, M_STEEL, pitches_mm=(56.0, math.inf))
    assert sq.max_rel_err < 1e-6 and len(sq.f_Hz) == 2


def test_mesh_convergence_marks_the_default_mesh():
    c = modal.mesh_convergence(D100, M_STEEL, meshes=(10, 40), reference=160)
    assert c.default_elements in c.n_elements and c.default_converged
    assert [r["n_elements"] for r in c.to_record()] == sorted({10, 40, c.default_elements})
    assert "*" in c.table()


def test_resonance_study_agrees_with_the_eigen_route():
    r = modal.resonance_study(D100, M_STEEL, 3000.0, 301, 0.0, 1.0, 333.0)
    assert r.peak_errors.max() < 1e-4 and r.bvp_diff < 1e-6
    assert r.target_Hz[0] == pytest.approx(333.0, rel=1e-9)
    assert r.to_record()["sweep_peaks_Hz"] is r.sweep.peaks_Hz
    with pytest.raises(ValueError, match="^sweep_max_Hz must exceed f1 = 406.4 Hz"):
        modal.resonance_study(D100, M_STEEL, 300.0, 101, 0.0, 1.0, 333.0)


def test_mode_comparison_and_mass_table():
    f = modal.natural_frequencies(D100, M_STEEL, 2)
    mc = modal.mode_comparison(D100, M_STEEL, 0.0, f)
    assert max(mc.shape_diffs) < 1e-4 and 0.0 < mc.static_diff < 0.1
    assert 0.6 * 100 < mc.node_mm < 0.85 * 100
    rows = modal.mass_table(D100, 7850.0, 0.0, 333.0)
    assert [(r.mass, r.length_mm) for r in rows] == [
        ("strip", 96.0),
        ("f1=333Hz", 96.0),
        ("strip", 100.0),
        ("f1=333Hz", 100.0),
    ]
    assert rows[1].f1_Hz == pytest.approx(333.0, rel=1e-9)
    assert set(rows[0].to_record()) == {"mass", "length_mm", "m_kg_m", "f1_Hz", "f2_Hz", "f2_over_f1"}
    assert "uniform cantilever" in modal.mass_table_text(rows, 7850.0, (333.0, 1950.0))
