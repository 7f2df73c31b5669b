"""Parsing of quantities typed by a person (SPEC decision 13)."""

import math
import subprocess
import sys

import numpy as np
import pytest

from flightdyn.core import units
from flightdyn.core.errors import InputError
from flightdyn.core.units import parse_altitude, parse_angle, parse_length, parse_mach, parse_rate, parse_speed


@pytest.mark.parametrize(
    "text, metres",
    [("8000", 8000.0), ("8000m", 8000.0), ("26000ft", 26000 * 0.3048), ("FL260", 26000 * 0.3048),
     ("fl 100", 10000 * 0.3048), ("8 km", 8000.0), (3000, 3000.0)],
)
def test_altitude(text, metres):
    assert parse_altitude(text) == pytest.approx(metres, rel=1e-12)


def test_speed_forms():
    assert parse_speed("M0.7").kind == "mach" and parse_speed("M0.7").value == 0.7
    assert parse_speed("180kt").value == pytest.approx(180 * 1852 / 3600, rel=1e-12)
    assert parse_speed("92.6m/s").value == pytest.approx(92.6)
    assert parse_speed("180").value == pytest.approx(180 * 1852 / 3600, rel=1e-12)  # bare = kt


def test_angles_default_to_degrees():
    assert parse_angle("27") == pytest.approx(math.radians(27))
    assert parse_angle("27deg") == pytest.approx(math.radians(27))
    assert parse_angle("0.5rad") == pytest.approx(0.5)


def test_length_and_rate():
    assert parse_length("0.9NM") == pytest.approx(0.9 * 1852)
    assert parse_length("1") == pytest.approx(1852.0)
    assert parse_rate("180deg/min") == pytest.approx(math.pi / 60)
    assert parse_rate("3deg/s") == pytest.approx(math.radians(3))


@pytest.mark.parametrize("bad", ["10x", "", "ft", "12kg", "nan", "inf m"])
def test_malformed_altitude(bad):
    with pytest.raises(InputError, match="altitude"):
        parse_altitude(bad)


@pytest.mark.parametrize("bad", ["M", "Mx", "abc", "nan"])
def test_malformed_mach(bad):
    with pytest.raises(InputError, match="Mach"):
        parse_mach(bad)


def test_wrong_dimension_named():
    with pytest.raises(InputError, match="not of speed"):
        parse_speed("100 m")


@pytest.mark.parametrize("bad", ["1/0", "2Ý·", "1e999m", "3 m ** m", "(2m"])
def test_parser_exceptions_become_input_errors(bad):
    with pytest.raises(InputError):
        parse_altitude(bad)


@pytest.mark.parametrize("default_unit, target", sorted(units._BARE_CONVERSIONS))
def test_bare_numbers_without_pint_are_pints(default_unit, target):
    """A bare number skips pint (issue 23, item 4): the value is the one pint gives, to the bit."""
    ureg = units._registry()
    rng = np.random.default_rng(23)
    for value in [0.0, -0.0, 1.0, 27.0, 8000.0, 1e300, *rng.uniform(-1e4, 1e4, 500), *rng.uniform(-1, 1, 500)]:
        expected = float(ureg.Quantity(float(value), default_unit).to(target).magnitude)
        assert units._BARE_CONVERSIONS[default_unit, target](float(value)) == expected


@pytest.mark.parametrize("unit, target", sorted(units._COMMON_FACTORS))
def test_common_units_without_pint_are_pints(unit, target):
    """"180kt", "26000ft", "3deg/s" skip pint: the value is the one pint gives for that text, to the bit."""
    ureg = units._registry()
    rng = np.random.default_rng(24)
    for value in [0.0, 1.0, 27.0, 180.0, 26000.0, 0.5, *rng.uniform(0, 1e4, 200).round(3), *rng.uniform(-1, 1, 50)]:
        text = f"{float(value)!r}{unit}"
        expected = float(ureg.Quantity(text).to(target).magnitude)
        assert units._common_unit(text, target) == expected, text


def test_a_unit_outside_the_table_still_goes_to_pint():
    assert units._common_unit("3 yd", "m") is None and units._common_unit("180kt", "m") is None
    assert parse_length("1 yd", default_unit="m") == pytest.approx(0.9144, rel=1e-15)


def test_a_bare_altitude_does_not_import_pint():
    code = ("import sys; from flightdyn.core.units import parse_altitude, parse_speed, parse_angle; parse_altitude('8000'); "
            "parse_altitude('26000ft'); parse_speed('180kt'); parse_speed('180'); parse_angle('27deg'); "
            "print('pint' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
