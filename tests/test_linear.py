"""Jacobians: closed-form entries by hand, a high-order difference, batching, state space."""

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.model import atmosphere
from flightdyn.core.constants import C_LTQ
from flightdyn.model.dynamics import state_derivative
from flightdyn.model.propulsion import thrust_lapse

G = 9.80665


def five_point_jacobian(x, u, cfg):
    """Fourth-order central differences (steps sized per variable): an independent reference."""
    z0 = np.concatenate([x, u])
    steps = np.array([1.0, 0.5, 1e-2, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4])
    cols = []
    for j, h in enumerate(steps):
        def f(k):
            z = z0.copy()
            z[j] += k * h
            return state_derivative(z[:6], z[6:], cfg)
        cols.append((-f(2) + 8 * f(1) - 8 * f(-1) + f(-2)) / (12 * h))
    jac = np.column_stack(cols)
    return jac[:, :6], jac[:, 6:]


def test_closed_form_entries(aircraft):
    tr = fd.trim(aircraft, altitude=6000, mach=0.6, static_margin=0.2, mass_coeff=0.5)
    lin = fd.linearize(tr)
    cfg = tr.configuration
    a, b = lin.A, lin.B
    v, alpha = tr.va, tr.alpha
    rho = atmosphere.density(6000.0)
    qs = 0.5 * rho * v**2 * aircraft.wing_area
    m, iyy, c = float(cfg.mass), float(cfg.inertia), aircraft.mean_chord
    fmax = aircraft.max_thrust * thrust_lapse(rho, tr.mach)
    hand = {
        (0, 2): 1.0, (1, 3): -v, (1, 4): v, (2, 4): -G, (4, 5): 1.0,
        (5, 3): qs * c * float(cfg.cm_alpha) / iyy,
        (5, 5): qs * c * float(cfg.cm_q) * float(cfg.tail_arm) / (v * iyy),
        (3, 5): 1 - qs * float(cfg.cl_q) / (m * v**2),
    }
    for (i, j), value in hand.items():
        assert a[i, j] == pytest.approx(value, rel=1e-13), (i, j)
    assert b[5, 0] == pytest.approx(qs * c * float(cfg.cm_dphr) / iyy, rel=1e-13)
    assert b[2, 1] == pytest.approx(fmax * math.cos(alpha) / m, rel=1e-13)
    assert b[3, 1] == pytest.approx(-fmax * math.sin(alpha) / (m * v), rel=1e-13)
    assert b[3, 0] == pytest.approx(-qs * float(cfg.cl_dphr) / (m * v), rel=1e-13)
    # dC_D/d(delta_PHR) of eq. (73), by hand
    clw = float(cfg.cl_w_alpha) * (alpha - math.radians(-2))
    at = alpha - 0.25 * (alpha - math.radians(-2)) + tr.dphr
    clt_a, ratio = float(cfg.cl_t_alpha), aircraft.tail_area / aircraft.wing_area
    dcd = ratio * (2 * clt_a * at * clt_a / (math.pi * aircraft.tail_aspect_ratio) + clt_a * clw / (math.pi * aircraft.aspect_ratio))
    assert b[2, 0] == pytest.approx(-qs * dcd / m, rel=1e-12)
    assert np.all(a[:, 0] == 0) and C_LTQ == 1.3  # x_G enters nothing


def test_against_fourth_order_difference(aircraft):
    tr = fd.trim(aircraft, altitude=9000, mach=0.75, static_margin=1.0, mass_coeff=0.2)
    lin = fd.linearize(tr)
    a_fd, b_fd = five_point_jacobian(tr.state, tr.control, tr.configuration)
    # Relative to each row's largest entry of [A | B]: the difference's own round-off sets the floor.
    scale = np.abs(np.hstack([lin.A, lin.B])).max(axis=1, keepdims=True)
    assert np.all(np.abs(lin.A - a_fd) <= 1e-8 * scale)
    assert np.all(np.abs(lin.B - b_fd) <= 1e-8 * scale)


def test_course_step_is_not_exact():
    """The course helper's 0.1-step central difference is off by ~1e-4 relative: why we do not use it."""
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    lin = fd.linearize(tr)
    x = tr.state.copy()
    dx = np.zeros(6)
    dx[3] = 0.1
    crude = (state_derivative(x + dx, tr.control, tr.configuration) - state_derivative(x - dx, tr.control, tr.configuration)) / 0.2
    assert abs(crude[5] / lin.A[5, 3] - 1) < 1e-12  # q-dot is linear in alpha
    assert abs(crude[3] / lin.A[3, 3] - 1) > 1e-4  # alpha-dot is not: the stall term bends it


def test_batched_jacobians_equal_single(seed_grid):
    tr = fd.trim("A321", altitude=np.array([3000.0, 7000.0]), mach=np.array([0.5, 0.7]), static_margin=0.2, mass_coeff=0.5)
    lin = fd.linearize(tr)
    assert lin.A.shape == (2, 6, 6) and lin.B4.shape == (2, 4, 2)
    for i, (h, m) in enumerate([(3000.0, 0.5), (7000.0, 0.7)]):
        one = fd.linearize(fd.trim("A321", altitude=h, mach=m, static_margin=0.2, mass_coeff=0.5))
        np.testing.assert_allclose(lin.A[i], one.A, rtol=1e-13, atol=1e-16)


def test_sub_models_and_statespace():
    lin = fd.linearize(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    np.testing.assert_array_equal(lin.A4, lin.A[2:, 2:])
    np.testing.assert_array_equal(lin.A5, lin.A[1:, 1:])
    sys = lin.to_statespace()
    assert sys.nstates == 4 and list(sys.input_labels) == ["dphr", "dth"]
    assert list(sys.state_labels) == ["V_a", "alpha", "theta", "q"]
    np.testing.assert_array_equal(sys.A, lin.A4)
    with pytest.raises(fd.InputError):
        lin.to_statespace(order=3)


def test_a4_matrix_equals_full_jacobian_block():
    from flightdyn.analysis.linear import a4_matrix

    tr = fd.trim("A320", altitude=np.array([3000.0, 9000.0]), mach=np.array([0.5, 0.8]), static_margin=0.2,
                 mass_coeff=0.5, gamma=0.05)
    full = fd.linearize(tr).A4
    np.testing.assert_allclose(a4_matrix(tr.state, tr.control, tr.configuration), full, rtol=1e-14, atol=1e-18)
