"""drillcore.standards: the DIN 338 table, its row boundaries, the derived geometry, the Drill and bad input."""

import json
import math

import pytest

from drillcore.params import MM, THESIS_DRILL, Drill, section_inertias
from drillcore.standards import (
    DIN338_RANGE_MM,
    DIN338_TABLE_MM,
    STANDARDS,
    THESIS_WEB_FRACTION,
    Din338Row,
    StandardDrill,
    din338_row,
    standard_drill,
)


# --- the table ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "d_mm, over, up_to, flute, overall",
    [
        (10.0, 9.5, 10.6, 87, 133),  # the brief's two example rows
        (12.5, 11.8, 13.2, 101, 151),
        (13.0, 11.8, 13.2, 101, 151),
        (3.0, 2.65, 3.0, 33, 61),
    ],
)
def test_example_rows(d_mm, over, up_to, flute, overall):
    r = din338_row(d_mm)
    assert (r.over_mm, r.up_to_mm, r.flute_length_mm, r.overall_length_mm) == (over, up_to, flute, overall)
    s = standard_drill(d_mm)
    assert s.flute_length == pytest.approx(flute * MM, rel=1e-15)
    assert s.overall_length == pytest.approx(overall * MM, rel=1e-15)


@pytest.mark.parametrize(
    "d_mm, flute",
    [
        (10.6, 87),  # "up to and including": the upper limit belongs to the row it closes
        (10.61, 94),
        (9.5, 81),  # a 9.5 mm jobber is listed 125/81 (the 8.5-9.5 row), not 133/87
        (9.51, 87),
        (8.5, 75),  # 8.5 mm listed 117/75 (Dormer A002, Irwin)
        (13.2, 101),
        (13.21, 108),
        (2.13, 27),  # first sourced row starts over 2.12
        (20.0, 140),  # last row, up to and including 20
    ],
)
def test_row_boundaries(d_mm, flute):
    assert din338_row(d_mm).flute_length_mm == flute


def test_the_table_is_contiguous_and_monotonic():
    rows = DIN338_TABLE_MM
    assert DIN338_RANGE_MM == (rows[0].over_mm, rows[-1].up_to_mm) == (2.12, 20.0)
    for a, b in zip(rows, rows[1:]):
        assert a.up_to_mm == b.over_mm  # no gap, no overlap
        assert a.flute_length_mm < b.flute_length_mm
        assert a.overall_length_mm < b.overall_length_mm
    for r in rows:
        assert r.over_mm < r.up_to_mm and 0 < r.flute_length_mm < r.overall_length_mm


def test_every_diameter_in_range_has_exactly_one_row():
    for d in [2.12 + 0.01 * k for k in range(1, 1789)]:
        assert sum(r.contains(d) for r in DIN338_TABLE_MM) == 1, d


def test_rows_checked_against_listings():
    """The rows a manufacturer's listing confirms say so; the 3 mm row rests on the transcription alone."""
    assert din338_row(10.0).listings and din338_row(12.0).listings and din338_row(3.2).listings
    assert din338_row(3.0).listings == ()


def test_a_bad_row_is_refused():
    with pytest.raises(ValueError, match="over_mm < up_to_mm"):
        Din338Row(10.6, 9.5, 87, 133)
    with pytest.raises(ValueError, match="flute_length_mm < overall_length_mm"):
        Din338Row(9.5, 10.6, 133, 87)


# --- the derived geometry ------------------------------------------------------------------------------------
@pytest.mark.parametrize("d_mm", [3.0, 10.0, 13.0, 19.5])
def test_pitch_is_pi_d_over_tan_helix(d_mm):
    s = standard_drill(d_mm)
    assert s.helix_angle == pytest.approx(math.radians(30.0), rel=1e-15)
    assert s.pitch == pytest.approx(math.pi * d_mm * MM / math.tan(math.radians(30.0)), rel=1e-14)
    s25 = standard_drill(d_mm, helix_deg=25.0)
    assert s25.pitch == pytest.approx(math.pi * d_mm * MM / math.tan(math.radians(25.0)), rel=1e-14)


def test_web_point_angle_and_their_parameters():
    s = standard_drill(10.0)
    assert s.web_fraction == pytest.approx(2.0 / 13.0, rel=1e-15) == THESIS_WEB_FRACTION
    assert s.web == pytest.approx(10.0 * MM * 2.0 / 13.0, rel=1e-14)
    assert s.point_angle == pytest.approx(math.radians(118.0), rel=1e-15)
    t = standard_drill(10.0, web_fraction=0.18, point_angle_deg=135.0)
    assert t.web == pytest.approx(1.8 * MM, rel=1e-14)
    assert t.point_angle == pytest.approx(math.radians(135.0), rel=1e-15)
    assert any("given (web_fraction)" in a for a in t.assumptions)
    assert any("given (point_angle_deg)" in a for a in t.assumptions)


def test_values_at_3_10_13_mm():
    """The numbers the report quotes (SI)."""
    expected = {  # D: (flute, overall, pitch, web) [mm]
        3.0: (33, 61, 16.3242, 0.461538),
        10.0: (87, 133, 54.4140, 1.538462),
        13.0: (101, 151, 70.7382, 2.0),
    }
    for d, (flute, overall, pitch, web) in expected.items():
        s = standard_drill(d)
        got = (s.flute_length / MM, s.overall_length / MM, s.pitch / MM, s.web / MM)
        assert got == pytest.approx((flute, overall, pitch, web), rel=1e-5)
        print(s)


def test_assumptions_say_where_each_number_came_from():
    text = "\n".join(standard_drill(10.0).assumptions)
    assert "flute length 87 mm: DIN 338 table, 9.5 < D <= 10.6 mm" in text
    assert "overall length 133 mm: DIN 338 table, 9.5 < D <= 10.6 mm" in text
    assert "Dormer A002 10.0 mm" in text  # the listing that confirms the row
    assert "web 0.154 D = 1.538 mm at the point: the thesis drill's 2 mm / 13 mm (section 2.3)" in text
    assert "0.10-0.20 D" in text
    assert "helix 30 deg: type N default, within the type-N range 25-31 deg" in text
    assert "point angle 118 deg: type N" in text
    assert "3 mm" in "\n".join(standard_drill(3.0).assumptions) and "outside the type-N range 22-28" in "\n".join(
        standard_drill(3.0).assumptions
    )
    assert "no manufacturer's listing checked" in "\n".join(standard_drill(3.0).assumptions)


def test_standard_names_are_case_and_space_insensitive():
    ref = standard_drill(10.0)
    for name in ("DIN 338", "din338", "  Din  338 ", "ISO 235", "iso235", "ISO 235-1"):
        s = standard_drill(10.0, name)
        assert s.standard == "DIN 338" and s.to_record() == ref.to_record()
    assert STANDARDS == ("DIN 338", "ISO 235")


# --- the Drill ---------------------------------------------------------------------------------------------
def test_the_drill_it_builds():
    s = standard_drill(10.0)
    d = s.to_drill()
    assert isinstance(d, Drill)
    assert (d.diameter, d.length, d.pitch, d.web) == pytest.approx((10 * MM, 87 * MM, s.pitch, s.web), rel=1e-14)
    assert d.E == THESIS_DRILL.E
    Izz, Iyy, where = section_inertias(10.0, s.web / MM)
    assert (d.Izz, d.Iyy) == pytest.approx((Izz, Iyy), rel=1e-14)
    assert (d.Izz, d.Iyy) == pytest.approx(d.strip_inertias(), rel=1e-12)  # not the thesis drill's values
    assert "strip" in where and any(where in a for a in s.assumptions)
    assert d.is_close(Drill.from_thesis_units(87.0, s.pitch / MM, 10.0, s.web / MM))


def test_the_13_mm_drill_has_the_thesis_section():
    """2/13 of 13 mm is the thesis's 2 mm web, so from_thesis_units gives its stated inertias; L and P are
    DIN 338's 101 mm and the 30-degree helix's 70.7 mm, not the thesis drill's 96 and 56 mm."""
    d = standard_drill(13.0).to_drill()
    assert (d.Izz, d.Iyy) == (THESIS_DRILL.Izz, THESIS_DRILL.Iyy)
    assert d.web == pytest.approx(THESIS_DRILL.web, rel=1e-12)
    assert d.length == pytest.approx(101 * MM) and d.pitch == pytest.approx(70.7382 * MM, rel=1e-5)


# --- the result --------------------------------------------------------------------------------------------
def test_record_is_json_and_si():
    s = standard_drill(10.0)
    rec = json.loads(json.dumps(s.to_record()))
    assert rec["diameter"] == pytest.approx(0.010) and rec["flute_length"] == pytest.approx(0.087)
    assert rec["overall_length"] == pytest.approx(0.133) and rec["pitch"] == pytest.approx(s.pitch)
    assert rec["row"]["over_mm"] == 9.5 and rec["row"]["up_to_mm"] == 10.6
    assert rec["assumptions"] == list(s.assumptions) and rec["standard"] == "DIN 338"


def test_describe_and_str():
    s = standard_drill(10.0)
    line = s.describe()
    assert "\n" not in line and "D = 10 mm" in line and "flute 87 mm" in line and "P = 54.41 mm" in line
    assert str(s).splitlines()[0] == line and len(str(s).splitlines()) == 1 + len(s.assumptions)


def test_the_result_is_frozen_and_validated():
    s = standard_drill(10.0)
    with pytest.raises(AttributeError):
        s.diameter = 1.0
    with pytest.raises(ValueError, match="flute_length must be < overall_length"):
        StandardDrill(**{**vars(s), "flute_length": 0.2})
    with pytest.raises(ValueError, match="web_fraction"):
        StandardDrill(**{**vars(s), "web_fraction": 1.5})


# --- bad input ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("d", [2.12, 2.0, 0.5, 20.01, 25.0, -10.0, 0.0])
def test_out_of_range_diameter(d):
    with pytest.raises(ValueError, match=r"diameter_mm must satisfy 2\.12 < diameter_mm <= 20 .*got") as e:
        standard_drill(d)
    assert repr(d) in str(e.value)


@pytest.mark.parametrize("d", ["ten", "10", None, math.nan, math.inf, [10.0]])
def test_non_numeric_diameter(d):
    with pytest.raises(ValueError, match=r"diameter_mm must be a real number with 2\.12 < diameter_mm <= 20") as e:
        standard_drill(d)
    assert repr(d) in str(e.value)


@pytest.mark.parametrize("name", ["DIN 340", "ISO 494", "jobber", "", None, 338])
def test_unknown_standard(name):
    with pytest.raises(ValueError, match=r"standard must be one of \('DIN 338', 'ISO 235'\)") as e:
        standard_drill(10.0, name)
    assert repr(name) in str(e.value)


@pytest.mark.parametrize(
    "kwargs, pattern",
    [
        ({"helix_deg": 0.0}, r"helix_deg must satisfy 0 < helix_deg < 90 \(deg\), got 0\.0"),
        ({"helix_deg": 90.0}, r"helix_deg must satisfy 0 < helix_deg < 90"),
        ({"helix_deg": "30"}, r"helix_deg must satisfy 0 < helix_deg < 90 \(deg\), got '30'"),
        ({"web_fraction": 0.0}, r"web_fraction must satisfy 0 < web_fraction < 1, got 0\.0"),
        ({"web_fraction": 1.0}, r"web_fraction must satisfy 0 < web_fraction < 1"),
        ({"point_angle_deg": 180.0}, r"point_angle_deg must satisfy 0 < point_angle_deg < 180"),
        ({"point_angle_deg": math.nan}, r"point_angle_deg must satisfy"),
    ],
)
def test_bad_keywords(kwargs, pattern):
    with pytest.raises(ValueError, match=pattern):
        standard_drill(10.0, **kwargs)


def test_keywords_are_keyword_only():
    with pytest.raises(TypeError):
        standard_drill(10.0, "DIN 338", 30.0)
