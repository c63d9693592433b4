"""The Drill: defaults, units, and clear errors for bad input."""

import math

import numpy as np
import pytest

from drillcore import Drill
from drillcore.params import MM, require_int, rpm_to_rad_s


def test_defaults_are_the_thesis_drill():
    d = Drill()
    assert (d.diameter, d.length, d.pitch, d.web) == (13e-3, 96e-3, 56e-3, 2e-3)
    assert (d.E, d.Izz, d.Iyy) == (210e9, 8.0e-12, 357.0e-12)
    assert d.beta == pytest.approx(2 * math.pi / 56e-3, rel=1e-15, abs=0)


def test_thesis_units_round_trip():
    d = Drill.from_thesis_units(length_mm=96, pitch_mm=56, diameter_mm=13, web_mm=2, E_GPa=210)
    assert d.is_close(Drill())
    assert not d.replace(length=97 * MM).is_close(Drill())


def test_untwisted_strip():
    d = Drill(pitch=math.inf)
    assert d.beta == 0.0 and not d.twisted


@pytest.mark.parametrize(
    "field, value",
    [
        ("length", 0.0),
        ("length", -1.0),
        ("length", math.nan),
        ("length", math.inf),
        ("diameter", 0.0),
        ("web", -2e-3),
        ("E", 0.0),
        ("E", -1.0),
        ("Izz", 0.0),
        ("Iyy", -1e-12),
        ("Izz", math.nan),
        ("pitch", 0.0),
        ("pitch", math.nan),
        ("pitch", "56"),
    ],
)
def test_bad_fields_raise_naming_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        Drill(**{field: value})


def test_mass_per_length_of_the_strip():
    assert Drill().mass_per_length() == pytest.approx(7850 * 13e-3 * 2e-3, rel=1e-12, abs=0)
    with pytest.raises(ValueError, match="density"):
        Drill().mass_per_length(0.0)


def test_strip_inertias_are_the_rectangle():
    izz, iyy = Drill().strip_inertias()
    assert izz == pytest.approx(13e-3 * 2e-3**3 / 12, rel=1e-12, abs=0) and iyy == pytest.approx(
        2e-3 * 13e-3**3 / 12, rel=1e-12, abs=0
    )


def test_require_int():
    assert require_int("n", 3) == 3 and require_int("n", 4.0) == 4
    for bad in (0, 2.5, True, "3", None):
        with pytest.raises(ValueError, match="n must be an integer"):
            require_int("n", bad)


def test_rpm():
    assert rpm_to_rad_s(60.0) == pytest.approx(2 * np.pi, rel=1e-12, abs=0)
