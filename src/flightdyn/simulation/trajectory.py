"""Time responses of the longitudinal model: non-linear (``solve_ivp``) and linear (exact ZOH).

Session 2 Q4 (a trim held for 100 s), session 3 Q1–Q3 (wind shear, non-linear against linear)
and Q5 (the closed loop of the PHR state feedback); SPEC decisions 7, 8 and 11.

- :func:`simulate` integrates the non-linear eq. (3) with :func:`scipy.integrate.solve_ivp`
  from a trim plus any initial deviation, with any input signal u(t) and/or the state feedback
  δ_PHR = δ_PHRe − K (x4 − x4e). It stops, without raising, when the state leaves the model's
  domain (V_a <= 0, α outside [−30°, 60°], h_G outside the ISA troposphere [0, 11 000] m) and
  the result says which limit was reached and when.
- :func:`simulate_linear` propagates the deviations from the trim through A4, B4 (order 4),
  the 5-state model with the altitude (order 5) or the full A, B (order 6), discretised exactly
  with a zero-order hold on the input (matrix exponential of the augmented matrix).
- :func:`wind_shear_deviation` and :func:`wind_shear`: the session-3 initial condition
  α(0) = α_e + atan(W_h / V_ae) (SPEC decision 7) and the response to it.
- :func:`flightdyn.simulation.period.oscillation_period` measures the damped period on a
  response; the argument checks are in :mod:`flightdyn.simulation.inputs`.

Both simulators return a :class:`SimulationResult` whose ``data`` is an ``xarray.Dataset`` on
the dimension ``time`` (s) with the same variables, in absolute values and SI units:
x_G, h_G, V_a, alpha, theta, q, dphr, dth, gamma, n_z.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import xarray as xr
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from flightdyn.core.checks import check_range
from flightdyn.core.constants import ALTITUDE_FLOOR, ALTITUDE_MAX, G0
from flightdyn.model.dynamics import IDX4, INPUT_NAMES, INPUT_UNITS, STATE_NAMES, STATE_UNITS, forces
from flightdyn.core.errors import InputError
from flightdyn.analysis.linear import LinearModel, linearize
from flightdyn.analysis.trim import TrimResult
from flightdyn.simulation.inputs import (
    SAMPLES_MAX,
    check_deviation,
    check_dt,
    check_duration,
    check_gain,
    check_linear_model,
    check_order,
    check_tolerances,
    check_trim,
    describe_value,
    MODEL_INDICES,
    signal_value,
    time_grid,
)

#: Output samples when neither ``dt`` nor ``t_eval`` is given: ``duration / DEFAULT_STEPS``.
DEFAULT_STEPS = 2000
#: Domain of the model, checked by the terminal events of :func:`simulate`.
AIRSPEED_MIN = 0.0
ALPHA_MIN = float(np.deg2rad(-30.0))
ALPHA_MAX = float(np.deg2rad(60.0))
#: How far outside its range a state must go before the run stops: trims at exactly 0 m or
#: 11 000 m (allowed by the atmosphere model) can then be simulated, m and rad.
ALTITUDE_MARGIN = 1e-3
ALPHA_MARGIN = 1e-9
#: The methods of :func:`scipy.integrate.solve_ivp` (an ``OdeSolver`` subclass is accepted too).
SOLVER_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


LONG_NAMES = {
    "x_G": "horizontal position of the centre of mass",
    "h_G": "pressure altitude",
    "V_a": "true airspeed",
    "alpha": "angle of attack",
    "theta": "pitch attitude",
    "q": "pitch rate",
    "dphr": "trimmable horizontal stabiliser (PHR) deflection",
    "dth": "throttle setting",
    "gamma": "flight-path angle theta - alpha",
    "n_z": "load factor (L + F sin alpha) / (m g)",
}
UNITS = dict(zip(STATE_NAMES, STATE_UNITS)) | dict(zip(INPUT_NAMES, INPUT_UNITS)) | {"gamma": "rad", "n_z": "1"}
#: Variables of every simulation dataset, in this order.
VARIABLES = (*STATE_NAMES, *INPUT_NAMES, "gamma", "n_z")

InputSignal = Callable[[float], np.ndarray]


@dataclass(frozen=True)
class SimulationResult:
    """A simulated time response, non-linear or linear, in absolute values.

    Attributes
    ----------
    data : xarray.Dataset
        Dimension ``time`` (s); variables x_G, h_G (m), V_a (m/s), alpha, theta (rad),
        q (rad/s), dphr (rad), dth (1), gamma (rad), n_z (1), each with ``units`` and
        ``long_name``. When an event stopped the run, the last sample is the state at the event.
    success : bool
        True when the whole requested duration was simulated; False when an event stopped it
        (see ``event``) or the solver failed (see ``message``).
    message : str
        What happened, in one line.
    event : str or None
        ``"airspeed"`` (V_a <= 0), ``"alpha"`` (α outside [−30°, 60°]) or ``"altitude"``
        (h_G outside [0, 11 000] m) when an event stopped the run, else None.
    event_time : float
        Time of that event, s (NaN when none).
    solution : scipy.integrate.OdeSolution or None
        Dense output of ``solve_ivp``: ``solution(t)`` is the state, shape (6,) or (6, n_t)
        (solver layout). None for linear simulations or ``dense_output=False``.
    trim_state : ndarray, shape (6,)
        x_e of the trim the run started from (x_G = 0).
    trim_control : ndarray, shape (2,)
        u_e.
    model : str
        ``"non-linear"``, ``"linear-4"``, ``"linear-5"`` or ``"linear-6"``.
    """

    data: xr.Dataset
    success: bool
    message: str
    event: str | None
    event_time: float
    solution: object
    trim_state: np.ndarray
    trim_control: np.ndarray
    model: str

    def __getitem__(self, name: str) -> xr.DataArray:
        """The variable ``name`` of :attr:`data` (``result["V_a"]``)."""
        return self.data[name]

    @property
    def time(self) -> np.ndarray:
        """Sample times, s, shape (n_t,)."""
        return self.data["time"].values

    @property
    def states(self) -> np.ndarray:
        """The six states at the samples, shape (n_t, 6)."""
        return np.stack([self.data[name].values for name in STATE_NAMES], axis=-1)

    @property
    def controls(self) -> np.ndarray:
        """[δ_PHR, δ_th] at the samples, shape (n_t, 2)."""
        return np.stack([self.data[name].values for name in INPUT_NAMES], axis=-1)

    def reference(self) -> np.ndarray:
        """The trim trajectory x_e(t) at the samples, shape (n_t, 6).

        Equal to the trim state except x_G(t) = V_ae cos γ_e t and h_G(t) = h_e + V_ae sin γ_e t.
        """
        return _reference(self.trim_state, self.time)

    def deviations(self) -> xr.Dataset:
        """The same dataset with the trim trajectory subtracted: x − x_e(t), u − u_e, γ − γ_e, n_z − n_ze.

        The linear and non-linear results of the same trim are compared on these.
        """
        ref = self.reference()
        gamma_e = self.trim_state[4] - self.trim_state[3]
        trim_values = {name: ref[:, i] for i, name in enumerate(STATE_NAMES)}
        trim_values |= {name: self.trim_control[i] for i, name in enumerate(INPUT_NAMES)}
        trim_values |= {"gamma": gamma_e, "n_z": np.cos(gamma_e)}
        out = self.data.copy()
        for name, value in trim_values.items():
            out[name] = self.data[name] - value
            out[name].attrs = dict(self.data[name].attrs, long_name=f"deviation of the {LONG_NAMES[name]} from the trim")
        out.attrs = dict(self.data.attrs, content="deviations from the trim")
        return out


# --------------------------------------------------------------------------------------------
# Helpers shared by both simulators


def _reference(trim_state: np.ndarray, times: np.ndarray) -> np.ndarray:
    """x_e(t): the trim state with x_G and h_G moving along the trim flight path."""
    gamma = trim_state[4] - trim_state[3]
    ref = np.broadcast_to(trim_state, (len(times), 6)).copy()
    ref[:, 0] += trim_state[2] * np.cos(gamma) * times
    ref[:, 1] += trim_state[2] * np.sin(gamma) * times
    return ref


def _dataset(times, states, controls, n_z, attrs) -> xr.Dataset:
    values = dict(zip(STATE_NAMES, states.T)) | dict(zip(INPUT_NAMES, controls.T))
    values |= {"gamma": states[:, 4] - states[:, 3], "n_z": n_z}
    data_vars = {
        name: ("time", np.asarray(values[name], dtype=float), {"units": UNITS[name], "long_name": LONG_NAMES[name]})
        for name in VARIABLES
    }
    coords = {"time": ("time", np.asarray(times, dtype=float), {"units": "s", "long_name": "time"})}
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)


def _trim_attrs(trim_state, trim_control, status, aircraft_name: str) -> dict:
    return {
        "aircraft": aircraft_name,
        "trim_status": str(status),
        "trim_altitude_m": float(trim_state[1]),
        "trim_va_mps": float(trim_state[2]),
        "trim_alpha_rad": float(trim_state[3]),
        "trim_dphr_rad": float(trim_control[0]),
        "trim_dth": float(trim_control[1]),
    }


# --------------------------------------------------------------------------------------------
# Non-linear simulation


def _events():
    def airspeed(t, y):
        return y[2] - AIRSPEED_MIN

    def alpha_low(t, y):
        return y[3] - (ALPHA_MIN - ALPHA_MARGIN)

    def alpha_high(t, y):
        return ALPHA_MAX + ALPHA_MARGIN - y[3]

    def altitude_low(t, y):
        return y[1] - (ALTITUDE_FLOOR - ALTITUDE_MARGIN)

    def altitude_high(t, y):
        return ALTITUDE_MAX + ALTITUDE_MARGIN - y[1]

    events = [airspeed, alpha_low, alpha_high, altitude_low, altitude_high]
    for event in events:
        event.terminal = True
        event.direction = -1
    return events


_EVENT_NAMES = ("airspeed", "alpha", "alpha", "altitude", "altitude")


def _event_message(index: int, t: float, y: np.ndarray) -> str:
    if index == 0:
        what = f"airspeed V_a fell to {round(float(y[2]), 3) + 0.0:.3f} m/s (the model needs V_a > 0)"
    elif index in (1, 2):
        what = (f"angle of attack alpha reached {np.rad2deg(y[3]):.2f} deg, outside the model's range "
                f"[{np.rad2deg(ALPHA_MIN):g}, {np.rad2deg(ALPHA_MAX):g}] deg")
    else:
        what = (f"altitude h_G reached {round(float(y[1]), 1) + 0.0:.1f} m, outside the ISA troposphere model "
                f"[{ALTITUDE_FLOOR:g}, {ALTITUDE_MAX:g}] m")
    return f"stopped at t = {t:.6g} s: {what}"


def _check_start(x0: np.ndarray) -> None:
    check_range(x0[2], "initial airspeed V_a (m/s)", low=AIRSPEED_MIN, low_open=True,
                hint="the trim airspeed plus initial_deviation[2] must be positive")
    check_range(np.rad2deg(x0[3]), "initial angle of attack alpha (deg)", low=np.rad2deg(ALPHA_MIN),
                high=np.rad2deg(ALPHA_MAX), hint="the model's range; reduce initial_deviation[3]")
    check_range(x0[1], "initial altitude h_G (m)", low=ALTITUDE_FLOOR, high=ALTITUDE_MAX,
                hint="the ISA troposphere model, eqs. (18)-(23); reduce initial_deviation[1]")


def simulate(
    trim_result: TrimResult,
    *,
    duration: float,
    dt: float | None = None,
    t_eval=None,
    initial_deviation=None,
    input: InputSignal | None = None,  # noqa: A002 - the name of the library's contract
    feedback=None,
    rtol: float = 1e-9,
    atol=None,
    method: str = "DOP853",
    dense_output: bool = True,
) -> SimulationResult:
    """Simulate the non-linear model, eq. (3), from a trim with ``scipy.integrate.solve_ivp``.

    The run starts at x(0) = x_e + ``initial_deviation``. The input is u(t) = ``input(t)``
    (absolute), or the trim controls u_e when ``input`` is None. With a ``feedback`` gain K the
    PHR follows the state feedback of SPEC decision 11 on top of that input:
    δ_PHR(t) = u_1(t) − K (x4(t) − x4e), x4 = [V_a, α, θ, q]; δ_th(t) = u_2(t).
    The run stops, without raising, when V_a <= 0, α leaves [−30°, 60°] or h_G leaves
    [0, 11 000] m (the domain of the model); ``event``, ``event_time`` and ``message`` say so.

    Parameters
    ----------
    trim_result : TrimResult
        One trim point from :func:`flightdyn.analysis.trim` with an equilibrium (status ``ok``,
        ``thrust-limited`` or ``idle-limited``).
    duration : float
        Simulated time, s, in (0, 3600].
    dt : float, optional
        Output sample step, s. Default ``duration / 2000``. Does not limit the solver's steps.
    t_eval : array_like, shape (n_t,), optional
        Output times instead of ``dt``: increasing, in [0, duration].
    initial_deviation : array_like, shape (6,), optional
        x(0) − x_e: [Δx_G (m), Δh_G (m), ΔV_a (m/s), Δα (rad), Δθ (rad), Δq (rad/s)]. Default 0.
    input : callable, optional
        ``input(t) -> [δ_PHR (rad), δ_th (1)]``, shape (2,), the absolute controls at time t (s).
        Default: held at the trim values u_e. Neither clipped nor limited (SPEC decision 6).
    feedback : array_like, shape (4,), optional
        Gain K = [k_Va (rad s/m), k_α (1), k_θ (1), k_q (s)] of the PHR state feedback.
    rtol : float, optional
        Relative tolerance of the solver. Default 1e-9.
    atol : float or array_like, shape (6,), optional
        Absolute tolerance per state. Default ``rtol * [1 m, 1 m, 1 m/s, 1e-3 rad, 1e-3 rad,
        1e-3 rad/s]``.
    method : str, optional
        Any ``solve_ivp`` method. Default ``"DOP853"`` (explicit, 8th order: the model is not stiff).
    dense_output : bool, optional
        Keep the solver's continuous solution in ``solution``. Default True.

    Returns
    -------
    SimulationResult
        Absolute values at the output times (plus the event time when an event stopped the run).

    Raises
    ------
    InputError
        For a trim without an equilibrium, a duration outside (0, 3600] s, arrays of the wrong
        shape, non-finite values, an initial state outside the model's domain, or an ``input``
        that does not return two finite numbers.

    See Also
    --------
    simulate_linear : the same response from the linear model.
    wind_shear : the session-3 initial condition.

    References
    ----------
    Seed 000, eq. (3) and §5 Q4 (a trim held for 100 s), §6 Q1–Q3, Q5; SPEC decisions 7, 11.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> res = simulate(tr, duration=100.0, dt=1.0)
    >>> res.success, res.data.sizes["time"]
    (True, 101)
    >>> bool(abs(res["V_a"][-1] - tr.va) < 1e-6)
    True
    """
    tr = check_trim(trim_result)
    duration = check_duration(duration)
    if dt is not None and t_eval is not None:
        raise InputError("give dt or t_eval, not both")
    if t_eval is None:
        times = time_grid(duration, check_dt(duration / DEFAULT_STEPS if dt is None else dt, duration))
    else:
        times = np.asarray(check_range(t_eval, "t_eval (s)", low=0.0, high=duration,
                                       hint="output times must lie in [0, duration]"), dtype=float)
        if times.ndim != 1 or times.size == 0 or np.any(np.diff(times) <= 0):
            raise InputError(f"t_eval must be a non-empty increasing 1-d array of times, got {describe_value(t_eval)}")
        if times.size > SAMPLES_MAX:
            raise InputError(f"t_eval has {times.size} samples; at most {SAMPLES_MAX} are allowed")
    rtol, atol = check_tolerances(rtol, atol)
    deviation = check_deviation(initial_deviation)
    gain = check_gain(feedback)
    if isinstance(method, str) and method not in SOLVER_METHODS:
        raise InputError(f"method = {method!r} is not a solve_ivp method: use one of {', '.join(SOLVER_METHODS)}")
    if input is not None and not callable(input):
        raise InputError(f"input must be a function t -> [dphr (rad), dth (1)] or None, got {describe_value(input)}")

    cfg = tr.configuration
    x_e = np.asarray(tr.state, dtype=float)
    u_e = np.asarray(tr.control, dtype=float)
    idx4 = np.array(IDX4)
    x4_e = x_e[idx4]
    x0 = x_e + deviation
    _check_start(x0)
    what = "[dphr (rad), dth (1)]"
    if input is not None:
        signal_value(input, 0.0, "input", what)

    def control_at(t, y):
        u = u_e.copy() if input is None else signal_value(input, t, "input", what)
        if gain is not None:
            u[0] -= gain @ (y[idx4] - x4_e)
        return u

    from flightdyn.model.compiled import announce_compile
    from flightdyn.simulation.pointwise import COMPILE_SECONDS, coefficient_row, derivative_at  # numba: on use

    row = coefficient_row(cfg)
    announce_compile(derivative_at, "the model for the solver", COMPILE_SECONDS)

    def rhs(t, y):  # solve_ivp layout: y shape (6,); eq. (3) compiled (about 50 times the array model's speed)
        u = control_at(t, y)
        return derivative_at(row, y, u[0], u[1])

    sol = solve_ivp(rhs, (0.0, duration), x0, method=method, t_eval=times, dense_output=dense_output,
                    events=_events(), rtol=rtol, atol=atol)

    t_out = np.asarray(sol.t)
    states = np.asarray(sol.y).T  # (n_t, 6): our layout from here on
    event, event_time = None, float("nan")
    if sol.status == 1:
        index = next(i for i, te in enumerate(sol.t_events) if len(te))
        event, event_time = _EVENT_NAMES[index], float(sol.t_events[index][0])
        y_event = np.asarray(sol.y_events[index][0])
        message = _event_message(index, event_time, y_event)
        if t_out.size == 0 or t_out[-1] < event_time:
            t_out = np.append(t_out, event_time)
            states = np.vstack([states.reshape(-1, 6), y_event])
    elif sol.status == 0:
        message = f"simulated {duration:g} s ({sol.nfev} evaluations of f)"
    else:
        reached = float(sol.t[-1]) if len(sol.t) else 0.0
        message = f"the solver failed after t = {reached:.6g} s: {sol.message}"
        if dense_output and sol.sol is not None:
            message += " (the dense solution covers the part simulated)"

    controls = np.array([control_at(t, y) for t, y in zip(t_out, states)]).reshape(-1, 2)
    states = states.reshape(-1, 6)
    f = forces(states, controls, cfg)
    n_z = (f.lift + f.thrust * np.sin(states[:, 3])) / (np.asarray(cfg.mass) * G0)
    name = tr.aircraft.name if tr.aircraft is not None else ""
    attrs = _trim_attrs(x_e, u_e, tr.status, name) | {
        "model": "non-linear, eq. (3)",
        "method": str(method),
        "rtol": rtol,
        "input": "held at trim" if input is None else "input(t)",
        "feedback_gain": "none" if gain is None else gain,
        "event": event or "none",
        "message": message,
    }
    return SimulationResult(
        data=_dataset(t_out, states, controls, np.broadcast_to(n_z, t_out.shape), attrs),
        success=bool(sol.status == 0),
        message=message,
        event=event,
        event_time=event_time,
        solution=sol.sol if dense_output else None,
        trim_state=x_e.copy(),
        trim_control=u_e.copy(),
        model="non-linear",
    )


# --------------------------------------------------------------------------------------------
# Linear simulation


def _zoh(a: np.ndarray, b: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation: Φ = e^{A h}, Γ = ∫_0^h e^{A s} ds B."""
    n, m = b.shape
    aug = np.zeros((n + m, n + m))
    aug[:n, :n] = a
    aug[:n, n:] = b
    e = expm(aug * h)
    return e[:n, :n], e[:n, n:]


def simulate_linear(
    linear_model: LinearModel,
    *,
    duration: float,
    dt: float,
    initial_deviation=None,
    input_deviation=None,
    feedback=None,
    order: Literal[4, 5, 6] = 4,
) -> SimulationResult:
    """Simulate the linear model about a trim: exact discretisation with a zero-order hold.

    The deviations Δx = x − x_e(t), Δu = u − u_e follow dΔx/dt = A Δx + B Δu with, for
    ``order`` 4, A4 and B4 on [V_a, α, θ, q] (session 3), for ``order`` 5 the model that keeps
    the altitude and its density gradient (SPEC decision 8), for ``order`` 6 the full A, B.
    The states outside the model are not fed back: x_G (and h_G for order 4) are the
    integrals of their linearised kinematic rows of A (ẋ_G = V_a cos γ, ḣ_G = V_a sin γ), which
    is exact to first order. With a ``feedback`` gain K, Δδ_PHR = Δu_1 − K Δx4 (continuous, so
    the closed loop A4 − B4[:, :1] K is discretised exactly). The input deviation Δu is held
    constant over each step [t_k, t_k+1) at its value at t_k. Samples are at t_k = k dt, and at
    ``duration`` when it is not a multiple of ``dt``.

    Parameters
    ----------
    linear_model : LinearModel
        One point from :func:`flightdyn.linearize`.
    duration : float
        Simulated time, s, in (0, 3600].
    dt : float
        Sample and hold step, s, in (0, duration].
    initial_deviation : array_like, shape (6,), optional
        Δx(0) = [Δx_G (m), Δh_G (m), ΔV_a (m/s), Δα (rad), Δθ (rad), Δq (rad/s)]. Default 0.
    input_deviation : callable or array_like, optional
        Δu = [Δδ_PHR (rad), Δδ_th (1)]: a function ``t -> (2,)`` or an array of shape (n_t, 2),
        one row per sample time. Default 0 (controls held at trim).
    feedback : array_like, shape (4,), optional
        Gain K on [V_a, α, θ, q] of the PHR state feedback (SPEC decision 11).
    order : {4, 5, 6}, optional
        Which linear model: 4 (A4, B4; default, the seed's), 5 (adds h_G) or 6 (A, B).

    Returns
    -------
    SimulationResult
        The same variables as :func:`simulate`, in absolute values x_e(t) + Δx. n_z is the
        linearised load factor cos γ_e − sin γ_e Δγ + V_ae Δγ̇ / g. ``solution`` is None.

    Raises
    ------
    InputError
        For a model without an equilibrium or a batch, bad duration, dt, order, shapes or
        non-finite values.

    References
    ----------
    Seed 000, §5 Q5 and §6 Q1–Q3, Q5; SPEC decisions 8 and 11.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> res = simulate_linear(fd.linearize(tr), duration=240.0, dt=0.5,
    ...                       initial_deviation=wind_shear_deviation(tr))
    >>> res.model, res.data.sizes["time"]
    ('linear-4', 481)
    >>> bool(abs(res["alpha"][0] - tr.alpha - np.arctan(2.0 / tr.va)) < 1e-15)
    True
    """
    lin = check_linear_model(linear_model)
    duration = check_duration(duration)
    if dt is None:
        raise InputError("dt (s) is required: the sample and hold step of the discretisation")
    dt = check_dt(dt, duration)
    order = check_order(order)
    deviation = check_deviation(initial_deviation)
    gain = check_gain(feedback)
    times = time_grid(duration, dt)
    n_t = times.size

    if input_deviation is None:
        du = np.zeros((n_t, 2))
    elif callable(input_deviation):
        du = np.array([signal_value(input_deviation, t, "input_deviation", "[ddphr (rad), ddth (1)]")
                       for t in times])
    else:
        du = np.asarray(input_deviation)
        if du.dtype.kind not in "fiub" or du.shape != (n_t, 2):
            raise InputError(f"input_deviation must be a function t -> (2,) or an array of shape "
                             f"({n_t}, 2) (one row per sample), got {describe_value(input_deviation)}")
        du = np.asarray(check_range(du, "input_deviation"), dtype=float)

    a = np.array(lin.A, dtype=float)
    b = np.array(lin.B, dtype=float)
    outside = [j for j in range(6) if j not in MODEL_INDICES[order]]
    a[:, outside] = 0.0  # not fed back; their rows stay (kinematics)
    k_full = np.zeros((1, 6))
    if gain is not None:
        k_full[0, list(IDX4)] = gain
    a_cl = a - b[:, :1] @ k_full

    steps = np.diff(times)
    phi, gam = _zoh(a_cl, b, dt)
    dx = np.empty((n_t, 6))
    dx[0] = deviation
    for k, h in enumerate(steps):
        if abs(h - dt) > 1e-12 * dt:  # the last, shorter step
            phi_h, gam_h = _zoh(a_cl, b, h)
            dx[k + 1] = phi_h @ dx[k] + gam_h @ du[k]
        else:
            dx[k + 1] = phi @ dx[k] + gam @ du[k]

    x_e = np.asarray(lin.state, dtype=float)
    u_e = np.asarray(lin.control, dtype=float)
    du_applied = du - dx @ k_full.T @ np.array([[1.0, 0.0]])
    dxdot = dx @ a.T + du_applied @ b.T
    gamma_e = x_e[4] - x_e[3]
    dgamma = dx[:, 4] - dx[:, 3]
    dgammadot = dxdot[:, 4] - dxdot[:, 3]
    n_z = np.cos(gamma_e) - np.sin(gamma_e) * dgamma + x_e[2] * dgammadot / G0

    attrs = _trim_attrs(x_e, u_e, lin.status, "") | {
        "model": f"linear, order {order} ({', '.join(STATE_NAMES[i] for i in MODEL_INDICES[order])}), "
                 "exact zero-order-hold discretisation",
        "dt": dt,
        "input": "held at trim" if input_deviation is None else "trim + input_deviation",
        "feedback_gain": "none" if gain is None else gain,
        "event": "none",
        "message": f"simulated {duration:g} s with the order-{order} linear model",
    }
    return SimulationResult(
        data=_dataset(times, _reference(x_e, times) + dx, u_e + du_applied, n_z, attrs),
        success=True,
        message=attrs["message"],
        event=None,
        event_time=float("nan"),
        solution=None,
        trim_state=x_e.copy(),
        trim_control=u_e.copy(),
        model=f"linear-{order}",
    )


# --------------------------------------------------------------------------------------------
# Wind shear (session 3, SPEC decision 7)


def wind_shear_deviation(trim_result, *, w_h: float = 2.0) -> np.ndarray:
    """Initial deviation of the session-3 wind shear: Δα = atan(W_h / V_ae), all others 0.

    Parameters
    ----------
    trim_result : TrimResult or LinearModel
        The trim (anything with a ``state`` of shape (..., 6)); batches give batches.
    w_h : float, optional
        Vertical speed W_h of the gust W_h δ(t), m/s; > 0 (upward) raises α. Default 2.

    Returns
    -------
    ndarray, shape (..., 6)
        [0, 0, 0, atan(W_h / V_ae), 0, 0] (rad in the α slot).

    References
    ----------
    Seed 000, §6 (session 3); SPEC decision 7.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> dx0 = wind_shear_deviation(tr)
    >>> bool(dx0[3] == np.arctan(2.0 / tr.va)), float(np.abs(dx0[[0, 1, 2, 4, 5]]).max())
    (True, 0.0)
    """
    state = getattr(trim_result, "state", None)
    if state is None or np.shape(state)[-1:] != (6,):
        raise InputError(f"trim_result must be a TrimResult or LinearModel, got {type(trim_result).__name__}")
    if np.ndim(w_h) != 0:
        raise InputError(f"w_h must be one number of m/s, got shape {np.shape(w_h)}")
    w_h = float(check_range(w_h, "wind-shear vertical speed W_h (m/s)"))
    state = np.asarray(state, dtype=float)
    out = np.zeros_like(state)
    out[..., 3] = np.arctan(w_h / state[..., 2])
    return out


def wind_shear(
    trim_result: TrimResult,
    *,
    w_h: float = 2.0,
    duration: float = 240.0,
    dt: float = 0.05,
    linear: bool = False,
    order: Literal[4, 5, 6] = 4,
    feedback=None,
) -> SimulationResult:
    """Response to the session-3 wind shear (SPEC decision 7), non-linear or linear.

    Starts from α(0) = α_e + atan(W_h / V_ae), every other state at trim, controls held at
    trim (open loop) unless a ``feedback`` gain K closes the PHR loop (SPEC decision 11).

    Parameters
    ----------
    trim_result : TrimResult
        One trim point with an equilibrium.
    w_h : float, optional
        Vertical gust speed W_h, m/s. Default 2.
    duration : float, optional
        s. Default 240 (session 3, Q1; 10 for Q2).
    dt : float, optional
        Output step (non-linear) or sample and hold step (linear), s. Default 0.05.
    linear : bool, optional
        False (default): :func:`simulate`; True: :func:`simulate_linear` on
        ``linearize(trim_result)``.
    order : {4, 5, 6}, optional
        The linear model's order (only used when ``linear``). Default 4 (A4, B4).
    feedback : array_like, shape (4,), optional
        Gain K on [V_a, α, θ, q]: δ_PHR = δ_PHRe − K (x4 − x4e).

    Returns
    -------
    SimulationResult

    References
    ----------
    Seed 000, §6 Q1, Q2, Q5; SPEC decisions 7, 8, 11.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> nl = wind_shear(tr, duration=10.0, dt=0.1)
    >>> li = wind_shear(tr, duration=10.0, dt=0.1, linear=True)
    >>> bool(np.abs(nl["alpha"] - li["alpha"]).max() < 1e-4)
    True
    """
    order = check_order(order)
    deviation = wind_shear_deviation(check_trim(trim_result), w_h=w_h)
    if linear:
        return simulate_linear(linearize(trim_result), duration=duration, dt=dt, initial_deviation=deviation,
                               feedback=feedback, order=order)
    return simulate(trim_result, duration=duration, dt=dt, initial_deviation=deviation, feedback=feedback)
