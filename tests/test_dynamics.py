"""State equations eq. (3): hand evaluation and batching."""

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.model.aerodynamics import drag_coefficient, lift_coefficient, pitch_moment_coefficient
from flightdyn.model.aircraft import configure
from flightdyn.model.dynamics import forces, state_derivative


def test_state_derivative_by_hand():
    cfg = configure(fd.get_aircraft("B737-800"), static_margin=0.3, mass_coeff=0.4)
    x = np.array([100.0, 6000.0, 190.0, 0.05, 0.08, 0.01])
    u = np.array([-0.1, 0.6])
    h, v, a, th, q = 6000.0, 190.0, 0.05, 0.08, 0.01
    t = 288.15 - 0.0065 * h
    rho = 1.225 * (t / 288.15) ** (-9.80665 / (287.05 * -0.0065) - 1)
    mach = v / math.sqrt(1.4 * 287.05 * t)
    qs = 0.5 * rho * v**2 * 124.6
    lift = qs * float(lift_coefficient(a, -0.1, q, v, cfg))
    drag = qs * float(drag_coefficient(a, -0.1, q, v, cfg))
    moment = qs * 4.17 * float(pitch_moment_coefficient(a, -0.1, q, v, cfg))
    f = 213514 * (rho / 1.225) ** 0.6 * (0.568 + 0.25 * (1.2 - mach) ** 3) * 0.6
    m = 0.6 * 41413 + 0.4 * 70534
    iyy = 0.5 * m * 38.02**2 / 12
    g, gam = 9.80665, th - a
    expected = [
        v * math.cos(gam), v * math.sin(gam), (f * math.cos(a) - drag) / m - g * math.sin(gam),
        q - (lift + f * math.sin(a)) / (m * v) + g / v * math.cos(gam), q, moment / iyy,
    ]
    np.testing.assert_allclose(state_derivative(x, u, cfg), expected, rtol=1e-13, atol=1e-15)
    fr = forces(x, u, cfg)
    assert float(fr.thrust) == pytest.approx(f, rel=1e-13)


def test_batched_equals_looped():
    rng = np.random.default_rng(1)
    cfg = configure(fd.get_aircraft("A321"), static_margin=0.2, mass_coeff=0.7)
    x = np.column_stack([np.zeros(12), rng.uniform(0, 11000, 12), rng.uniform(120, 260, 12),
                         rng.uniform(-0.05, 0.2, 12), rng.uniform(-0.05, 0.2, 12), rng.uniform(-0.05, 0.05, 12)])
    u = np.column_stack([rng.uniform(-0.3, 0.1, 12), rng.uniform(0, 1, 12)])
    batched = state_derivative(x.reshape(3, 4, 6), u.reshape(3, 4, 2), cfg)
    assert batched.shape == (3, 4, 6)
    looped = np.array([state_derivative(x[i], u[i], cfg) for i in range(12)])
    np.testing.assert_allclose(batched.reshape(12, 6), looped, rtol=1e-14, atol=1e-15)  # SIMD rounding only


def test_the_glossary_names_every_state_and_control_with_its_unit():
    from flightdyn.model.dynamics import GLOSSARY, INPUT_NAMES, INPUT_UNITS, STATE_NAMES, STATE_UNITS

    for name, unit in zip(STATE_NAMES + INPUT_NAMES, STATE_UNITS + INPUT_UNITS):
        assert GLOSSARY[name][1] == unit, name
    assert list(GLOSSARY)[:8] == list(STATE_NAMES + INPUT_NAMES)
