"""Simulation: trim held, linear against non-linear, exact discretisation, feedback, phugoid, events.

Every expected value is obtained independently of the code under test: the trim itself, the
second-order scaling of the linearisation error, scipy's matrix exponential and the closed
form of a step response, the left eigenvectors of the closed loop, the eigenvalues of A5 and
Lanchester's formula, the kinematic identity of eq. (3) for the load factor.
"""

from __future__ import annotations

import dataclasses
import math

import control
import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import cumulative_trapezoid

import flightdyn as fd
from conftest import AIRCRAFT_NAMES
from flightdyn.model.dynamics import IDX4, STATE_NAMES, state_derivative
from flightdyn.core.errors import InputError
from flightdyn.simulation.trajectory import (
    ALPHA_MAX,
    ALPHA_MIN,
    VARIABLES,
    SimulationResult,
    simulate,
    simulate_linear,
    wind_shear,
    wind_shear_deviation,
)
from flightdyn.simulation.period import PeriodEstimate, oscillation_period

G = 9.80665
SESSION3 = dict(altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
STATES4 = ("V_a", "alpha", "theta", "q")


@pytest.fixture(scope="module")
def tr():
    return fd.trim("A320", **SESSION3)


@pytest.fixture(scope="module")
def lin(tr):
    return fd.linearize(tr)


@pytest.fixture(scope="module")
def shear240(tr):
    return wind_shear(tr, duration=240.0, dt=0.05)


def phugoid_period(a):
    """2π / |Im λ| of the complex pair of ``a`` with the smaller frequency."""
    ev = np.linalg.eigvals(a)
    pairs = ev[ev.imag > 1e-12]
    return 2 * math.pi / pairs[np.argmin(np.abs(pairs))].imag


# ------------------------------------------------------------------------------------------
# The non-linear model


@pytest.mark.parametrize("point", [(8000, 0.7, 0.2, 0.5), (3000, 0.4, 1.0, 1.0)], ids=["8000m-M0.7", "3000m-M0.4"])
def test_trim_held_for_100_s(aircraft, point):
    h, mach, ms, km = point
    trim = fd.trim(aircraft, altitude=h, mach=mach, static_margin=ms, mass_coeff=km)
    assert trim.status == "ok"
    res = simulate(trim, duration=100.0, dt=0.5)
    assert res.success and res.event is None
    x = res.states
    t = res.time
    assert t[-1] == 100.0
    for i in (1, 2, 3, 4):  # h_G, V_a, alpha, theta: relative to their trim values
        np.testing.assert_allclose(x[:, i], trim.state[i], rtol=1e-6, atol=0, err_msg=STATE_NAMES[i])
    # q_e = 0: what the integrator adds over 100 s is round-off (1.1e-9 rad/s at most over the six aircraft with
    # numpy 2.4 and scipy 1.17, below 1.3e-10 with earlier ones); a trim off by 1e-6 rad in α gives 1.7e-6 rad/s.
    assert np.abs(x[:, 5]).max() < 1e-8
    np.testing.assert_allclose(x[:, 0], trim.va * t, rtol=1e-6, atol=1e-9)  # level: x_G = V_a t
    np.testing.assert_allclose(res["dphr"], trim.dphr, rtol=0, atol=0)
    np.testing.assert_allclose(res["n_z"], 1.0, rtol=0, atol=1e-6)


def test_load_factor_obeys_the_kinematics_of_eq_3(shear240, tr):
    """n_z = (L + F sin α)/(m g) equals cos γ + V_a (q − α̇)/g, with α̇ from eq. (3)."""
    x = shear240.states
    u = shear240.controls
    alphadot = state_derivative(x, u, tr.configuration)[:, 3]
    expected = np.cos(x[:, 4] - x[:, 3]) + x[:, 2] * (x[:, 5] - alphadot) / G
    np.testing.assert_allclose(shear240["n_z"], expected, rtol=1e-12, atol=1e-12)
    assert shear240["n_z"].max() > 1.01  # the gust does load the aircraft


def test_dataset_layout_units_and_dense_output(shear240, tmp_path):
    ds = shear240.data
    assert tuple(ds.data_vars) == VARIABLES
    assert ds["time"].attrs["units"] == "s" and ds.sizes["time"] == 4801
    for name in VARIABLES:
        assert ds[name].dims == ("time",)
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"]
    assert ds["alpha"].attrs["units"] == "rad" and ds["V_a"].attrs["units"] == "m/s"
    np.testing.assert_allclose(ds["gamma"], ds["theta"] - ds["alpha"], rtol=0, atol=0)
    # the dense solution agrees with the samples (solver layout (6, n_t))
    np.testing.assert_allclose(shear240.solution(shear240.time[::100]).T, shear240.states[::100], rtol=1e-12)
    with pytest.raises(dataclasses.FrozenInstanceError):
        shear240.success = False
    path = tmp_path / "shear.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    assert path.stat().st_size > 0


def test_controls_equal_to_the_trim_and_zero_gain_change_nothing(tr):
    dx0 = wind_shear_deviation(tr)
    base = simulate(tr, duration=20.0, dt=0.5, initial_deviation=dx0)
    held = simulate(tr, duration=20.0, dt=0.5, initial_deviation=dx0, input=lambda t: np.array(tr.control))
    zero = simulate(tr, duration=20.0, dt=0.5, initial_deviation=dx0, feedback=np.zeros(4))
    np.testing.assert_array_equal(base.states, held.states)
    np.testing.assert_array_equal(base.states, zero.states)


# ------------------------------------------------------------------------------------------
# Linear against non-linear


def _errors(trim, w_h, duration, order):
    nl = simulate(trim, duration=duration, dt=0.5, initial_deviation=wind_shear_deviation(trim, w_h=w_h), rtol=1e-12)
    li = wind_shear(trim, w_h=w_h, duration=duration, dt=0.5, linear=True, order=order)
    dn, dl = nl.deviations(), li.deviations()
    names = (*STATE_NAMES, "gamma", "n_z")
    return ({v: float(np.abs(dn[v] - dl[v]).max()) for v in names}, {v: float(np.abs(dl[v]).max()) for v in names})


def test_full_linear_model_agrees_with_non_linear_to_first_order(aircraft):
    """The error of the 6-state linear model is second order: halving W_h divides it by 4."""
    trim = fd.trim(aircraft, **SESSION3)
    err_big, size_big = _errors(trim, 0.2, 120.0, 6)
    err_small, size_small = _errors(trim, 0.1, 120.0, 6)
    for v in err_big:
        assert size_big[v] / size_small[v] == pytest.approx(2.0, rel=1e-3), v  # the response is linear
        assert err_small[v] < 2e-3 * size_small[v], v  # first-order agreement
        assert err_big[v] / err_small[v] == pytest.approx(4.0, rel=0.05), v  # second-order error


# ------------------------------------------------------------------------------------------
# Exact discretisation of the linear model


@pytest.mark.parametrize("order", [4, 5, 6])
def test_discretisation_is_the_matrix_exponential(lin, tr, order):
    idx = {4: IDX4, 5: (1, 2, 3, 4, 5), 6: tuple(range(6))}[order]
    dx0 = np.array([3.0, 5.0, 1.5, 0.01, -0.02, 0.003])
    res = simulate_linear(lin, duration=30.03, dt=0.1, initial_deviation=dx0, order=order)
    assert res.time[-1] == pytest.approx(30.03, abs=1e-12) and res.time.size == 302  # last, shorter step
    a = lin.A[np.ix_(idx, idx)]
    dev = res.deviations()
    got = np.stack([dev[STATE_NAMES[i]].values for i in idx], axis=-1)
    for k in (1, 7, 150, 300, 301):
        expected = scipy.linalg.expm(a * res.time[k]) @ dx0[list(idx)]
        np.testing.assert_allclose(got[k], expected, rtol=1e-10, atol=1e-13 * np.abs(dx0[list(idx)]).max())


def test_orders_5_and_6_coincide(lin):
    """x_G enters nothing (column 0 of A is zero), so the 5- and 6-state models are one."""
    dx0 = np.array([0.0, 20.0, 1.0, 0.005, 0.0, 0.0])
    r5 = simulate_linear(lin, duration=100.0, dt=0.5, initial_deviation=dx0, order=5)
    r6 = simulate_linear(lin, duration=100.0, dt=0.5, initial_deviation=dx0, order=6)
    np.testing.assert_allclose(r5.states, r6.states, rtol=1e-13)


def test_step_input_matches_the_closed_form(lin, tr):
    """Δx(t) = e^{A4 t} Δx0 + A4⁻¹ (e^{A4 t} − I) B4 Δu for a constant Δu; callable = array."""
    du = np.array([1e-3, 0.02])
    dx0 = wind_shear_deviation(tr)
    res = simulate_linear(lin, duration=60.0, dt=0.25, initial_deviation=dx0, input_deviation=lambda t: du)
    rows = simulate_linear(lin, duration=60.0, dt=0.25, initial_deviation=dx0,
                           input_deviation=np.tile(du, (res.time.size, 1)))
    np.testing.assert_array_equal(res.states, rows.states)
    a4, b4 = lin.A4, lin.B4
    dev = res.deviations()
    got = np.stack([dev[v].values for v in STATES4], axis=-1)
    for k in (4, 40, 240):
        e = scipy.linalg.expm(a4 * res.time[k])
        expected = e @ dx0[list(IDX4)] + np.linalg.solve(a4, (e - np.eye(4)) @ b4 @ du)
        np.testing.assert_allclose(got[k], expected, rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(res.controls, np.tile(tr.control + du, (res.time.size, 1)), rtol=1e-15)


def test_linear_h_and_x_follow_the_linearised_kinematics(lin, tr):
    """Order 4 does not feed h_G back but reports Δh_G = ∫ V_ae (Δθ − Δα) dt and Δx_G = ∫ ΔV_a dt (level trim)."""
    res = simulate_linear(lin, duration=50.0, dt=0.01, initial_deviation=wind_shear_deviation(tr))
    dev = res.deviations()
    h_int = cumulative_trapezoid(tr.va * (dev["theta"].values - dev["alpha"].values), res.time, initial=0.0)
    x_int = cumulative_trapezoid(dev["V_a"].values, res.time, initial=0.0)
    np.testing.assert_allclose(dev["h_G"].values, h_int, rtol=0, atol=1e-4 * np.abs(h_int).max())
    np.testing.assert_allclose(dev["x_G"].values, x_int, rtol=0, atol=1e-4 * np.abs(x_int).max())


# ------------------------------------------------------------------------------------------
# State feedback on the PHR (SPEC decision 11)


@pytest.fixture(scope="module")
def placed(lin):
    poles = np.array([-1.2 + 1.0j, -1.2 - 1.0j, -0.06 + 0.05j, -0.06 - 0.05j])
    k = np.asarray(control.place(lin.A4, lin.B4[:, :1], poles)).ravel()
    return poles, k


def test_closed_loop_linear_response_decays_with_the_placed_eigenvalues(lin, tr, placed):
    poles, k = placed
    a_cl = lin.A4 - lin.B4[:, :1] @ k[None, :]
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(a_cl)), np.sort_complex(poles), rtol=1e-8)
    res = wind_shear(tr, duration=120.0, dt=0.1, linear=True, feedback=k)
    dev = res.deviations()
    dx4 = np.stack([dev[v].values for v in STATES4], axis=-1)
    # Each left eigenvector w of the closed loop projects the response onto one mode: w·x(t) = e^{λt} w·x(0).
    lam, w = scipy.linalg.eig(a_cl, left=True, right=False)
    for i in range(4):
        proj = dx4 @ w[:, i].conj()
        np.testing.assert_allclose(proj, proj[0] * np.exp(lam[i] * res.time), rtol=1e-8, atol=1e-12 * abs(proj[0]))
    np.testing.assert_allclose(dev["dphr"].values, -dx4 @ k, rtol=0, atol=1e-15)


def test_closed_loop_non_linear_response_returns_to_the_trim(tr, placed):
    """The same law on the non-linear model: α, θ, q return to the trim; the 5-state linear
    closed loop (the A4 design leaves the slow altitude mode) predicts it to first order."""
    _, k = placed
    nl = wind_shear(tr, duration=240.0, dt=0.5, feedback=k)
    l5 = wind_shear(tr, duration=240.0, dt=0.5, linear=True, order=5, feedback=k)
    assert nl.success
    dn, dl = nl.deviations(), l5.deviations()
    for v in ("alpha", "theta", "q"):  # what is left is the slow altitude mode, λ ≈ -5e-4 1/s
        assert np.abs(dn[v][-40:]).max() < 1e-2 * np.abs(dn[v]).max(), v
    for v in (*STATES4, "h_G", "dphr"):
        assert np.abs(dn[v] - dl[v]).max() < 0.03 * np.abs(dl[v]).max(), v
    np.testing.assert_allclose(nl["dphr"], tr.dphr - dn[list(STATES4)].to_array().values.T @ k, rtol=0, atol=1e-15)


# ------------------------------------------------------------------------------------------
# The phugoid period (session 3, Q1; SPEC decision 8)


def test_phugoid_period_measured_on_the_non_linear_wind_shear(shear240, lin, tr):
    measured = oscillation_period(shear240.time, shear240["V_a"].values)
    assert measured.reason == "" and measured.crossings.size >= 3
    period_a5 = phugoid_period(lin.A5)
    period_a4 = phugoid_period(lin.A4)
    lanchester = math.pi * math.sqrt(2.0) * tr.va / G
    assert measured.period == pytest.approx(period_a5, rel=0.02)
    assert measured.period == pytest.approx(lanchester, rel=0.15)
    assert 0.05 < period_a4 / measured.period - 1.0 < 0.20  # A4 drops the density gradient
    # the same measurement on the linear responses gives back each model's eigenvalue
    for order, expected in ((4, period_a4), (5, period_a5)):
        res = wind_shear(tr, duration=240.0, dt=0.05, linear=True, order=order)
        assert oscillation_period(res.time, res["V_a"].values).period == pytest.approx(expected, rel=1e-3)


def test_oscillation_period_of_known_signals():
    t = np.linspace(0.0, 300.0, 6001)
    period = 87.0
    y = 5.0 + 0.3 * np.exp(-t / 700.0) + np.exp(-0.01 * t) * np.sin(2 * math.pi * t / period + 0.4)
    # each derivative divides the drift by its time constant relative to the oscillation
    assert oscillation_period(t, y, derivative=1).period == pytest.approx(period, rel=1e-3)
    assert oscillation_period(t, y, derivative=2).period == pytest.approx(period, rel=1e-4)
    pure = np.exp(-0.01 * t) * np.sin(2 * math.pi * t / period + 0.4)
    assert oscillation_period(t, pure, derivative=0).period == pytest.approx(period, rel=1e-5)
    few = oscillation_period(t[:1000], y[:1000])
    assert math.isnan(few.period) and "crossing" in few.reason and math.isnan(float(few))
    flat = oscillation_period(t, np.full_like(t, 2.0))
    assert isinstance(flat, PeriodEstimate) and math.isnan(flat.period) and flat.reason
    with pytest.raises(InputError):
        oscillation_period(t, y[:-1])


# ------------------------------------------------------------------------------------------
# Wind shear (SPEC decision 7)


def test_wind_shear_deviation(tr):
    dx0 = wind_shear_deviation(tr, w_h=2.0)
    expected = np.zeros(6)
    expected[3] = math.atan(2.0 / tr.va)
    np.testing.assert_array_equal(dx0, expected)
    np.testing.assert_array_equal(wind_shear_deviation(tr, w_h=-2.0), -expected)
    np.testing.assert_array_equal(wind_shear_deviation(fd.linearize(tr)), expected)
    batch = fd.trim("A320", altitude=[3000.0, 8000.0], mach=0.7, static_margin=0.2, mass_coeff=0.5)
    assert wind_shear_deviation(batch).shape == (2, 6)
    res = wind_shear(tr, duration=1.0, dt=0.5)
    np.testing.assert_allclose(res.states[0], tr.state + expected, rtol=0, atol=0)
    np.testing.assert_array_equal(res.controls[0], tr.control)


# ------------------------------------------------------------------------------------------
# Events: the run stops, says why and when, never raises


def _step(trim, delta):
    return lambda t: np.asarray(trim.control) + np.array([delta, 0.0])


@pytest.mark.parametrize("delta, bound", [(-0.3, ALPHA_MAX), (0.5, ALPHA_MIN)], ids=["nose-up", "nose-down"])
def test_event_alpha_leaves_the_range(tr, delta, bound):
    res = simulate(tr, duration=60.0, dt=0.1, input=_step(tr, delta))
    assert not res.success and res.event == "alpha"
    assert 0.0 < res.event_time < 5.0 and res.time[-1] == res.event_time
    assert res["alpha"].values[-1] == pytest.approx(bound, abs=1e-8)
    assert "alpha" in res.message and f"{res.event_time:.6g} s" in res.message and "\n" not in res.message
    assert np.all(res["alpha"].values[:-1] < ALPHA_MAX) and np.all(res["alpha"].values[:-1] > ALPHA_MIN)


def test_event_ground_in_a_dive_and_ceiling_in_a_climb():
    low = fd.trim("A320", altitude=300, mach=0.4, static_margin=0.2, mass_coeff=0.5)
    dive = simulate(low, duration=60.0, dt=0.1, initial_deviation=[0, 0, 0, 0, math.radians(-30), 0])
    # below sea level the ISA formulas still hold: the run stops at the floor of SPEC decision 18, -500 m
    assert not dive.success and dive.event == "altitude" and "-500.0 m" in dive.message
    assert dive["h_G"].values[-1] == pytest.approx(-500.0, abs=1e-2) and dive.solution(dive.event_time)[1] < -500.0
    high = fd.trim("A320", altitude=10900, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    climb = simulate(high, duration=60.0, dt=0.1, initial_deviation=[0, 0, 0, 0, math.radians(10), 0])
    assert climb.event == "altitude" and "11000.0 m" in climb.message
    assert climb["h_G"].values[-1] == pytest.approx(11000.0, abs=1e-2)


@pytest.mark.parametrize("altitude", [0.0, 11000.0])
def test_trims_on_the_edges_of_the_atmosphere_model_can_be_held(altitude):
    trim = fd.trim("A320", altitude=altitude, mach=0.6, static_margin=0.2, mass_coeff=0.5)
    res = simulate(trim, duration=20.0, dt=1.0)
    assert res.success and res.event is None and res.time[-1] == 20.0


# ------------------------------------------------------------------------------------------
# Bad input: InputError with a one-line message naming the value


def _bad_cases(tr, lin):
    no_eq = fd.trim("A320", altitude=10000, mach=0.4, static_margin=0.2, mass_coeff=1.0)
    assert no_eq.status == "no-equilibrium"
    batch = fd.trim("A320", altitude=[3000.0, 8000.0], mach=0.7, static_margin=0.2, mass_coeff=0.5)
    return {
        "negative duration": (lambda: simulate(tr, duration=-1.0), "duration"),
        "zero duration": (lambda: simulate(tr, duration=0.0), "duration"),
        "too long": (lambda: simulate(tr, duration=1e5), "3600"),
        "NaN duration": (lambda: simulate(tr, duration=float("nan")), "duration"),
        "no equilibrium": (lambda: simulate(no_eq, duration=10.0), "no-equilibrium"),
        "batch trim": (lambda: simulate(batch, duration=10.0), "batch"),
        "not a trim": (lambda: simulate(lin, duration=10.0), "TrimResult"),
        "deviation shape": (lambda: simulate(tr, duration=10.0, initial_deviation=[0.0, 0.01]), "initial_deviation"),
        "deviation NaN": (lambda: simulate(tr, duration=10.0, initial_deviation=[0, 0, 0, np.nan, 0, 0]), "initial_deviation"),
        "start alpha": (lambda: simulate(tr, duration=10.0, initial_deviation=[0, 0, 0, 1.2, 0, 0]), "angle of attack"),
        "start altitude": (lambda: simulate(tr, duration=10.0, initial_deviation=[0, 4000, 0, 0, 0, 0]), "altitude"),
        "start airspeed": (lambda: simulate(tr, duration=10.0, initial_deviation=[0, 0, -300, 0, 0, 0]), "airspeed"),
        "gain shape": (lambda: simulate(tr, duration=10.0, feedback=[1.0, 2.0]), "feedback"),
        "input shape": (lambda: simulate(tr, duration=10.0, input=lambda t: np.zeros(3)), "input"),
        "input not callable": (lambda: simulate(tr, duration=10.0, input=[0.0, 0.5]), "input"),
        "dt and t_eval": (lambda: simulate(tr, duration=10.0, dt=1.0, t_eval=[0.0, 1.0]), "dt"),
        "negative dt": (lambda: simulate(tr, duration=10.0, dt=-1.0), "dt"),
        "t_eval beyond": (lambda: simulate(tr, duration=10.0, t_eval=[0.0, 20.0]), "t_eval"),
        "t_eval order": (lambda: simulate(tr, duration=10.0, t_eval=[2.0, 1.0]), "t_eval"),
        "rtol": (lambda: simulate(tr, duration=10.0, rtol=0.5), "rtol"),
        "method": (lambda: simulate(tr, duration=10.0, method="Euler"), "method"),
        "linear no equilibrium": (lambda: simulate_linear(fd.linearize(no_eq), duration=10.0, dt=0.1), "no-equilibrium"),
        "linear not a model": (lambda: simulate_linear(tr, duration=10.0, dt=0.1), "LinearModel"),
        "linear order": (lambda: simulate_linear(lin, duration=10.0, dt=0.1, order=3), "order"),
        "linear dt": (lambda: simulate_linear(lin, duration=10.0, dt=0.0), "dt"),
        "linear dt too small": (lambda: simulate_linear(lin, duration=3600.0, dt=1e-6), "dt"),
        "linear rows": (lambda: simulate_linear(lin, duration=1.0, dt=0.1, input_deviation=np.zeros((5, 2))), "input_deviation"),
        "wind NaN": (lambda: wind_shear(tr, w_h=float("nan")), "W_h"),
    }


def test_bad_input_raises_input_error(tr, lin):
    for label, (call, word) in _bad_cases(tr, lin).items():
        with pytest.raises(InputError) as info:
            call()
        text = str(info.value)
        assert word in text and "\n" not in text, (label, text)


def test_unknown_keywords_and_positional_options_are_rejected(tr, lin):
    with pytest.raises(TypeError):
        simulate(tr, duration=10.0, tolerance=1e-6)
    with pytest.raises(TypeError):
        simulate(tr, 10.0)
    with pytest.raises(TypeError):
        simulate_linear(lin, 10.0, 0.1)
    with pytest.raises(TypeError):
        wind_shear_deviation(tr, 2.0)


def test_result_is_a_named_result(shear240):
    assert isinstance(shear240, SimulationResult) and shear240.model == "non-linear"
    assert shear240.success and shear240.event is None and math.isnan(shear240.event_time)
    assert shear240.trim_state.shape == (6,) and shear240.trim_control.shape == (2,)


def test_airspeed_event_function_and_message():
    """V_a <= 0 is unreachable in practice (α leaves its range first, as g cos γ / V_a grows):
    the event function and its message are checked directly."""
    from flightdyn.simulation.trajectory import _EVENT_NAMES, _event_message, _events

    airspeed = _events()[0]
    assert _EVENT_NAMES[0] == "airspeed" and airspeed.terminal and airspeed.direction == -1
    assert airspeed(0.0, np.array([0, 8000, 1.0, 0, 0, 0])) > 0 > airspeed(0.0, np.array([0, 8000, -1.0, 0, 0, 0]))
    text = _event_message(0, 12.5, np.array([0, 8000, -1e-12, 0, 0, 0]))
    assert text == "stopped at t = 12.5 s: airspeed V_a fell to 0.000 m/s (the model needs V_a > 0)"


@pytest.mark.parametrize("name", AIRCRAFT_NAMES)
def test_compiled_right_hand_side_equals_the_array_model(name):
    """The right-hand side the adaptive solver calls (eq. (3) compiled) is the array model's, state by state."""
    from flightdyn.simulation.pointwise import coefficient_row, derivative_at

    tr = fd.trim(name, altitude=6000, mach=0.6, static_margin=0.1, mass_coeff=0.7)
    rng = np.random.default_rng(3)
    scale = np.array([100.0, 500.0, 30.0, 0.1, 0.1, 0.05])
    states = np.asarray(tr.state) + scale * rng.uniform(-1, 1, size=(20, 6))
    controls = np.asarray(tr.control) + np.array([0.05, 0.2]) * rng.uniform(-1, 1, size=(20, 2))
    row = coefficient_row(tr.configuration)
    compiled = np.array([derivative_at(row, x, u[0], u[1]) for x, u in zip(states, controls)])
    np.testing.assert_allclose(compiled, state_derivative(states, controls, tr.configuration), rtol=1e-12, atol=1e-14)
