"""C_L, C_D, C_m (eqs. 59-80) and thrust (24) against values computed by hand in the test."""

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.model import aerodynamics as aero
from flightdyn.model.aircraft import configure
from flightdyn.model.propulsion import thrust, thrust_lapse

CLW = math.pi * 9.39 / (1 + math.sqrt(1 + (9.39 / 2) ** 2))
CLT = math.pi * 5.0 / (1 + math.sqrt(1 + 2.5**2))
RATIO = 31 / 122.44
LT = 0.5 * 37.57
VT = LT * 31 / (4.19 * 122.44)
A0 = math.radians(-2)


@pytest.fixture
def cfg():
    return configure(fd.get_aircraft("A320"), static_margin=0.2, mass_coeff=0.5)


def test_lift_by_hand(cfg):
    a, d, q, v = math.radians(5), math.radians(-3), 0.02, 200.0
    stall = 2e-6 * (180 / math.pi) ** 4.2 * abs(a - A0) ** 4.2
    cl0 = -(CLW - CLT * RATIO * 0.25) * A0
    expected = cl0 + (CLW + RATIO * CLT * 0.75) * a + RATIO * CLT * d + LT * RATIO * CLT * 1.3 * q / v - stall
    assert aero.lift_coefficient(a, d, q, v, cfg) == pytest.approx(expected, rel=1e-14)
    # eq. (69): without stall, C_L = C_Lw + (S_t/S) C_Lt
    at = a - 0.25 * (a - A0) + d + 1.3 * q * LT / v
    assert expected + stall == pytest.approx(CLW * (a - A0) + RATIO * CLT * at, rel=1e-13)


def test_stall_below_zero_lift_alpha_uses_absolute_value(cfg):
    a = A0 - math.radians(4)
    assert aero.stall_term(a) == pytest.approx(2e-6 * (180 / math.pi) ** 4.2 * math.radians(4) ** 4.2, rel=1e-13)


def test_drag_by_hand(cfg):
    a, d, q, v = math.radians(4), math.radians(-6), 0.0, 210.0
    clw = CLW * (a - A0)
    at = a - 0.25 * (a - A0) + d
    clt = CLT * at
    expected = 0.025 + clw**2 / (math.pi * 9.39) + RATIO * clt**2 / (math.pi * 5) + RATIO * clt * clw / (math.pi * 9.39)
    assert aero.drag_coefficient(a, d, q, v, cfg) == pytest.approx(expected, rel=1e-14)


def test_pitch_moment_by_hand(cfg):
    a, d, q, v = math.radians(4), math.radians(-6), 0.01, 210.0
    expected = -0.59 - 0.2 * CLW * (a - A0) - VT * CLT * d - VT * CLT * 1.3 * q * LT / v
    assert aero.pitch_moment_coefficient(a, d, q, v, cfg) == pytest.approx(expected, rel=1e-14)
    assert aero.pitch_moment_coefficient(a, d, q, v, cfg, delta_el=0.1) == pytest.approx(expected - 0.12, rel=1e-13)


def test_trim_dphr_zeroes_moment(cfg):
    alpha = np.linspace(-0.1, 0.3, 7)
    d = aero.trim_dphr(alpha, 0.0, 200.0, cfg)
    np.testing.assert_allclose(aero.pitch_moment_coefficient(alpha, d, 0.0, 200.0, cfg), 0.0, atol=1e-15)


def test_stall_term_complex_step_derivative(cfg):
    """(x^2)^(N/2) keeps the derivative of |x|^N under a complex step, on both sides of alpha_0."""
    for a in (0.2, A0 - 0.1):
        h = 1e-30
        d = aero.stall_term(a + 1j * h).imag / h
        exact = 2e-6 * (180 / math.pi) ** 4.2 * 4.2 * abs(a - A0) ** 3.2 * math.copysign(1, a - A0)
        assert d == pytest.approx(exact, rel=1e-13)


def test_thrust_by_hand():
    rho, mach = 0.52517, 0.7
    expected = 222410 * (rho / 1.225) ** 0.6 * (0.568 + 0.25 * (1.2 - 0.7) ** 3) * 0.8
    assert thrust(rho, mach, 0.8, 222410.0) == pytest.approx(expected, rel=1e-14)
    assert thrust_lapse(1.225, 0.0) == pytest.approx(1.0, abs=1e-15)  # static sea-level thrust is F0


def test_broadcast_over_configuration():
    ac = fd.get_aircraft("A320")
    cfg = configure(ac, static_margin=np.array([[0.2], [1.0]]), mass_coeff=np.array([0.1, 0.5, 1.0]))
    alpha = np.full((2, 3), 0.05)
    assert aero.pitch_moment_coefficient(alpha, 0.0, 0.0, 200.0, cfg).shape == (2, 3)
