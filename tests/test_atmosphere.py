"""ISA troposphere, eqs. (18)-(23), against hand values and the standard atmosphere tables."""

import math

import numpy as np
import pytest

from flightdyn.model import atmosphere as atm
from flightdyn.core.errors import InputError

# ICAO / US Standard Atmosphere 1976, by geopotential altitude (the seed's h_G enters the ISA
# formula directly): density kg/m^3 and pressure Pa. The seed uses R_s = 287.05 instead of
# 287.053, hence a relative tolerance of 2e-4.
ISA_TABLE = [
    (0.0, 1.2250, 101325.0),
    (2000.0, 1.0066, 79495.2),
    (5000.0, 0.73612, 54019.9),
    (8000.0, 0.52517, 35599.8),
    (11000.0, 0.36392, 22632.1),
]


@pytest.mark.parametrize("h, rho, p", ISA_TABLE, ids=[f"{h:.0f}m" for h, _, _ in ISA_TABLE])
def test_against_standard_atmosphere_table(h, rho, p):
    assert atm.density(h) == pytest.approx(rho, rel=2e-4)
    assert atm.pressure(h) == pytest.approx(p, rel=2e-4)


def test_hand_values_eq_18_to_23():
    h = 8000.0
    t = 288.15 - 0.0065 * h  # (18)
    exponent = -9.80665 / (287.05 * -0.0065) - 1.0  # (21)
    assert atm.temperature(h) == pytest.approx(t, rel=1e-15)
    assert atm.density(h) == pytest.approx(1.225 * (t / 288.15) ** exponent, rel=1e-14)
    assert atm.speed_of_sound(h) == pytest.approx(math.sqrt(1.4 * 287.05 * t), rel=1e-15)
    assert atm.speed_of_sound(0.0) == pytest.approx(340.294, rel=1e-5)  # ISA a0; R_s = 287.05 here
    assert atm.temperature(11000.0) == pytest.approx(216.65, abs=1e-12)


def test_mach_tas_round_trip_and_broadcast():
    h = np.array([[0.0], [5000.0], [11000.0]])
    mach = np.array([0.4, 0.6, 0.8])
    va = atm.mach_to_tas(mach, h)
    assert va.shape == (3, 3)
    np.testing.assert_allclose(atm.tas_to_mach(va, h), np.broadcast_to(mach, (3, 3)), rtol=1e-15)
    # Independent: a = sqrt(kappa R T) at the tropopause, M = 0.8
    assert va[2, 2] == pytest.approx(0.8 * math.sqrt(1.4 * 287.05 * 216.65), rel=1e-14)


@pytest.mark.parametrize("bad", [-1.0, 11000.1, 20000.0, float("nan"), float("inf")])
def test_outside_troposphere_is_refused(bad):
    with pytest.raises(InputError, match="altitude"):
        atm.density(bad)


def test_message_says_troposphere():
    with pytest.raises(InputError, match="ISA troposphere"):
        atm.temperature([1000.0, 12000.0])
