"""Trim: closure of the force balances, statuses, front side, batching (SPEC decision 4)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import flightdyn as fd
from flightdyn.model import aerodynamics
from flightdyn.model import atmosphere
from flightdyn.model import propulsion
from flightdyn.model.aerodynamics import trim_dphr
from flightdyn.model.dynamics import forces
from flightdyn.analysis.trim import RESIDUAL_TOL

G = 9.80665


def closure(tr):
    """Force balances at the trim from forces(), independently of the solver's reduction."""
    f = forces(tr.state, tr.control, tr.configuration)
    m = tr.configuration.mass
    vertical = f.lift + f.thrust * np.sin(tr.alpha) - tr.load_factor * m * G * np.cos(tr.gamma)
    axial = f.thrust * np.cos(tr.alpha) - f.drag - m * G * np.sin(tr.gamma)
    return vertical / (m * G), axial / (m * G), f.moment


def test_level_trim_closes(aircraft):
    tr = fd.trim(aircraft, altitude=7000, mach=0.65, static_margin=0.2, mass_coeff=0.5)
    assert tr.status == "ok"
    vertical, axial, moment = closure(tr)
    assert abs(vertical) < 1e-13 and abs(axial) < 1e-13 and abs(moment) < 1e-6  # moment in N m
    assert tr.residual < RESIDUAL_TOL
    assert tr.state[4] == tr.state[3]  # theta = alpha in level flight
    # Small-alpha lift equation (session 2, Q3): C_L ~ m g / (q S) within a few per cent.
    rho = atmosphere.density(7000)
    cl_small = float(tr.mass * G / (0.5 * rho * tr.va**2 * aircraft.wing_area))
    assert tr.cl == pytest.approx(cl_small, rel=0.05)


@pytest.mark.parametrize("gamma_deg", [-3.0, 3.0, 6.0])
def test_climb_and_descent_close(gamma_deg):
    gamma = math.radians(gamma_deg)
    tr = fd.trim("A320", altitude=5000, mach=0.5, static_margin=0.2, mass_coeff=0.3, gamma=gamma)
    vertical, axial, _ = closure(tr)
    assert abs(vertical) < 1e-13 and abs(axial) < 1e-13
    assert tr.state[4] == pytest.approx(tr.alpha + gamma, abs=1e-15)
    level = fd.trim("A320", altitude=5000, mach=0.5, static_margin=0.2, mass_coeff=0.3)
    # Climbing needs more thrust by m g sin(gamma) (to first order): check the sign and size.
    extra = (tr.dth - level.dth) * float(level.configuration.max_thrust * propulsion.thrust_lapse(
        atmosphere.density(5000), 0.5))
    assert extra == pytest.approx(float(tr.mass) * G * math.sin(gamma), rel=0.03)


def test_turn_trim_lift_is_n_m_g():
    phi = math.radians(30)
    n = 1 / math.cos(phi)
    va = 0.6 * atmosphere.speed_of_sound(6000.0)
    q = G * math.tan(phi) / va * math.sin(phi)
    tr = fd.trim("A320", altitude=6000, mach=0.6, static_margin=0.2, mass_coeff=0.5, load_factor=n, pitch_rate=q)
    assert tr.status == "ok"
    vertical, axial, moment = closure(tr)
    assert abs(vertical) < 1e-13 and abs(axial) < 1e-13 and abs(moment) < 1e-6
    assert tr.state[5] == q
    level = fd.trim("A320", altitude=6000, mach=0.6, static_margin=0.2, mass_coeff=0.5)
    assert tr.alpha > level.alpha and tr.dth > level.dth


def test_no_equilibrium_where_lift_exceeds_max_trimmed_lift():
    """A320, 10 000 m, M 0.4, k_m = 1: C_L needed ~ 2 by hand, far above the trimmed C_Lmax."""
    tr = fd.trim("A320", altitude=10000, mach=0.4, static_margin=0.2, mass_coeff=1.0)
    assert tr.status == "no-equilibrium"
    assert math.isnan(tr.alpha) and math.isnan(tr.dth) and math.isnan(tr.residual)
    assert tr.max_trimmed_lift_ratio < 1
    # Independent: dense scan of the trimmed lift coefficient (with C_m = 0) over alpha.
    cfg = tr.configuration
    alpha = np.radians(np.linspace(-5, 30, 20001))
    va = tr.va
    dphr = trim_dphr(alpha, 0.0, va, cfg)
    cl_trim = aerodynamics.lift_coefficient(alpha, dphr, 0.0, va, cfg)
    rho = atmosphere.density(10000)
    cl_needed = float(cfg.mass) * G / (0.5 * rho * va**2 * 122.44)
    assert cl_needed == pytest.approx(1.985, abs=0.01)  # hand value
    assert cl_trim.max() < 0.8 * cl_needed  # thrust's lift F sin(alpha) cannot close a 20% gap


def test_thrust_limited_keeps_numbers():
    tr = fd.trim("A320", altitude=3000, mach=0.8, static_margin=0.2, mass_coeff=1.0)
    assert tr.status == "thrust-limited" and tr.dth > 1
    assert tr.residual < RESIDUAL_TOL


def test_front_side_solution():
    tr = fd.trim("A320", altitude=10000, mach=0.5, static_margin=0.2, mass_coeff=1.0)
    assert tr.status == "ok"
    assert tr.alpha < tr.alpha_max
    # The trimmed lift is increasing at the solution (front side): a slightly larger alpha lifts more.
    cfg, va = tr.configuration, tr.va
    cl = [aerodynamics.lift_coefficient(a, trim_dphr(a, 0.0, va, cfg), 0.0, va, cfg) for a in (tr.alpha, tr.alpha + 1e-4)]
    assert cl[1] > cl[0]


def test_descent_needing_negative_throttle_is_flagged():
    tr = fd.trim("A320", altitude=5000, mach=0.7, static_margin=0.2, mass_coeff=0.1, gamma=math.radians(-12))
    assert tr.status == "idle-limited" and tr.dth < 0


@pytest.mark.parametrize(
    "kwargs, match",
    [({"mach": 0.0}, "Mach"), ({"mach": 1.0}, "Mach"), ({"mach": float("nan")}, "Mach"),
     ({"mach": 0.5, "altitude": 12000}, "altitude"), ({"mach": 0.5, "mass_coeff": 0.0}, "k_m"),
     ({"mach": 0.5, "static_margin": float("inf")}, "static margin"), ({}, "exactly one"),
     ({"mach": 0.5, "va": 100.0}, "exactly one"), ({"va": -5.0}, "airspeed"), ({"mach": 0.5, "load_factor": 0}, "load factor")],
)
def test_bad_input(kwargs, match):
    base = {"altitude": 5000, "static_margin": 0.2, "mass_coeff": 0.5}
    base.update(kwargs)
    with pytest.raises(fd.InputError, match=match):
        fd.trim("A320", **base)


def test_tas_and_mach_agree():
    a = fd.trim("A319", altitude=4000, mach=0.5, static_margin=1.0, mass_coeff=0.1)
    b = fd.trim("A319", altitude=4000, va=a.va, static_margin=1.0, mass_coeff=0.1)
    assert b.alpha == pytest.approx(a.alpha, abs=1e-14)


conditions = st.tuples(
    st.sampled_from(["A320", "B737-800", "A319", "A321", "B737-700", "B737-300"]),
    st.floats(0, 11000), st.floats(0.3, 0.85), st.floats(-0.1, 1.2), st.floats(0.1, 1.0),
)


@settings(max_examples=60, deadline=None)
@given(st.lists(conditions, min_size=1, max_size=6))
def test_batched_equals_point_by_point(points):
    name = points[0][0]
    h, m, ms, km = (np.array([p[i] for p in points]) for i in range(1, 5))
    batch = fd.trim(name, altitude=h, mach=m, static_margin=ms, mass_coeff=km)
    for i in range(len(points)):
        one = fd.trim(name, altitude=h[i], mach=m[i], static_margin=ms[i], mass_coeff=km[i])
        assert batch.status[i] == one.status
        np.testing.assert_allclose(batch.control[i], one.control, rtol=1e-12, atol=1e-14)


@settings(max_examples=150, deadline=None)
@given(conditions)
def test_status_invariants(point):
    name, h, m, ms, km = point
    tr = fd.trim(name, altitude=h, mach=m, static_margin=ms, mass_coeff=km)
    if tr.status == "ok":
        assert 0 <= tr.dth <= 1 and tr.residual < RESIDUAL_TOL
    elif tr.status == "thrust-limited":
        assert tr.dth > 1 and tr.residual < RESIDUAL_TOL
    else:
        assert tr.status == "no-equilibrium"
        assert tr.max_trimmed_lift_ratio < 1 and math.isnan(tr.alpha)


@settings(max_examples=80, deadline=None)
@given(conditions)
def test_status_stable_under_tiny_perturbation(point):
    name, h, m, ms, km = point
    tr = fd.trim(name, altitude=h, mach=m, static_margin=ms, mass_coeff=km)
    near_boundary = abs(tr.max_trimmed_lift_ratio - 1) < 1e-6 or (tr.success and abs(tr.dth - 1) < 1e-6)
    if near_boundary:
        return
    for dh in (-1e-6, 1e-6):
        other = fd.trim(name, altitude=min(max(h + dh, 0.0), 11000.0), mach=m * (1 + 1e-9), static_margin=ms, mass_coeff=km)
        assert other.status == tr.status


@settings(max_examples=60, deadline=None)
@given(conditions, st.floats(-0.25, 0.6), st.floats(1.0, 3.0), st.floats(-0.05, 0.05), st.floats(-0.2, 0.2))
def test_trimmed_excess_and_its_slope_match_the_forces(point, alpha, n, q, gamma):
    """E(α) of the solver is L + F sin α − n m g cos γ of the model's forces, and its complex-step
    slope and curvature match 4th-order central differences of E."""
    from flightdyn.analysis.trim import _excess, _excess_slope, _slope_curvature
    from flightdyn.model import equations as eq
    from flightdyn.model.dynamics import forces

    name, h, m, ms, km = point
    cfg = fd.configure(fd.get_aircraft(name), static_margin=ms, mass_coeff=km)
    rho = atmosphere.density(h)
    va = m * atmosphere.speed_of_sound(h)
    args = (rho, va, gamma, n, q, eq.params(cfg))
    value, dphr, force, _ = eq.trimmed_excess(alpha, *args)
    x = np.array([0.0, h, va, alpha, alpha + gamma, q])
    f = forces(x, np.array([dphr, force / (cfg.max_thrust * fd.model.propulsion.thrust_lapse(rho, m))]), cfg)
    weight = float(cfg.mass) * 9.80665
    scale = n * weight
    assert f.thrust == pytest.approx(force, rel=1e-12)
    assert value == pytest.approx(f.lift + f.thrust * np.sin(alpha) - n * weight * np.cos(gamma), abs=1e-9 * scale)
    d = 1e-4
    e = lambda a: _excess(a, args)
    fd1 = (-e(alpha + 2 * d) + 8 * e(alpha + d) - 8 * e(alpha - d) + e(alpha - 2 * d)) / (12 * d)
    slope = _excess_slope(alpha, args)[1]
    assert slope == pytest.approx(fd1, rel=1e-7, abs=1e-7 * scale)
    s1 = lambda a: _excess_slope(a, args)[1]
    fd2 = (-s1(alpha + 2 * d) + 8 * s1(alpha + d) - 8 * s1(alpha - d) + s1(alpha - 2 * d)) / (12 * d)
    assert _slope_curvature(alpha, args)[1] == pytest.approx(fd2, rel=1e-6, abs=1e-6 * scale)
