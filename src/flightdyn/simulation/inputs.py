"""Checks of the arguments of :func:`flightdyn.simulation.trajectory.simulate` and ``simulate_linear``.

One clear :class:`~flightdyn.core.errors.InputError` per bad value (a trim without equilibrium,
a batch, a duration, step, deviation, gain, order, tolerance or input signal out of range), and
the output time grid.

References
----------
SPEC decisions 6, 7 (the simulation's inputs and its domain).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from flightdyn.analysis.linear import LinearModel
from flightdyn.analysis.trim import TrimResult
from flightdyn.core.status import EQUILIBRIUM_STATUSES
from flightdyn.core.checks import check_range
from flightdyn.core.errors import InputError, NoEquilibriumError
from flightdyn.model.dynamics import IDX4, IDX5

#: Longest simulated time accepted, s (one hour of flight).
DURATION_MAX = 3600.0
#: Most output samples accepted (time grid length).
SAMPLES_MAX = 2_000_000
#: Default absolute tolerance of :func:`simulate` per state is ``rtol * ATOL_SCALE``:
#: 1 m, 1 m, 1 m/s, 1e-3 rad, 1e-3 rad, 1e-3 rad/s (the size of a small deviation).
ATOL_SCALE = np.array([1.0, 1.0, 1.0, 1e-3, 1e-3, 1e-3])

#: State indices of the linear models of order 4, 5 and 6.
MODEL_INDICES = {4: IDX4, 5: IDX5, 6: tuple(range(6))}


def check_trim(trim_result) -> TrimResult:
    """``trim_result`` if it is a :class:`TrimResult` of one point with an equilibrium; else a clear error."""
    if not isinstance(trim_result, TrimResult):
        raise InputError(f"trim_result must be a TrimResult from flightdyn.analysis.trim(), got {type(trim_result).__name__}")
    if np.ndim(trim_result.status) != 0:
        raise InputError(
            f"trim_result holds a batch of shape {np.shape(trim_result.status)}: simulate one trim point at a time"
        )
    if trim_result.status not in EQUILIBRIUM_STATUSES or not np.all(np.isfinite(trim_result.state)):
        raise NoEquilibriumError(
            f"trim status is {str(trim_result.status)!r}: there is no equilibrium to start from; "
            f"simulate a trim whose status is one of {', '.join(EQUILIBRIUM_STATUSES)}"
        )
    return trim_result


def check_linear_model(linear_model) -> LinearModel:
    """``linear_model`` if it is a :class:`LinearModel` of one point with an equilibrium; else a clear error."""
    if not isinstance(linear_model, LinearModel):
        raise InputError(
            f"linear_model must be a LinearModel from flightdyn.linearize(), got {type(linear_model).__name__}"
        )
    if np.shape(linear_model.A) != (6, 6) or np.shape(linear_model.B) != (6, 2):
        raise InputError(
            f"linear_model holds a batch (A of shape {np.shape(linear_model.A)}): simulate one point at a time"
        )
    status = linear_model.status
    if (isinstance(status, str) and status not in EQUILIBRIUM_STATUSES) or not (
        np.all(np.isfinite(linear_model.A)) and np.all(np.isfinite(linear_model.B))
        and np.all(np.isfinite(linear_model.state)) and np.all(np.isfinite(linear_model.control))
    ):
        raise InputError(f"linear model status is {str(status)!r}: there is no equilibrium, so no linear model to simulate")
    return linear_model


def check_duration(duration) -> float:
    """A simulated duration in seconds: one finite number within the allowed range."""
    if np.ndim(duration) != 0:
        raise InputError(f"duration must be one number of seconds, got shape {np.shape(duration)}")
    value = float(check_range(duration, "duration (s)", low=0.0, high=DURATION_MAX, low_open=True,
                              hint=f"simulate more than 0 s and at most {DURATION_MAX:g} s"))
    return value


def check_dt(dt, duration: float, *, count: str = "samples", most: int = SAMPLES_MAX,
              what: str = "the sample step") -> float:
    """A step dt (s) in (0, duration] giving at most ``most`` ``count`` over ``duration``."""
    if np.ndim(dt) != 0:
        raise InputError(f"dt must be one number of seconds, got shape {np.shape(dt)}")
    value = float(check_range(dt, "dt (s)", low=0.0, high=duration, low_open=True,
                              hint=f"{what} must be positive and at most the duration"))
    if duration / value > most:
        raise InputError(f"dt = {value:g} s gives {duration / value:.3g} {count} over {duration:g} s; "
                         f"at most {most} are allowed: use a larger dt")
    return value


def _vector(value, name: str, size: int, what: str) -> np.ndarray:
    arr = np.asarray(value)
    if arr.dtype.kind not in "fiub" or arr.shape != (size,):
        raise InputError(f"{name} must be {size} real numbers {what}, got {describe_value(value)}")
    check_range(arr, name)
    return arr.astype(float)


def describe_value(value) -> str:
    """How a refused value is named in an error: its shape and dtype (an object: its repr)."""
    arr = np.asarray(value)
    return f"shape {arr.shape} ({arr.dtype})" if arr.dtype.kind != "O" else repr(value)


def check_deviation(initial_deviation) -> np.ndarray:
    """The initial deviation from the trim, 6 finite numbers (zeros when None)."""
    if initial_deviation is None:
        return np.zeros(6)
    return _vector(initial_deviation, "initial_deviation", 6, "[dx_G (m), dh_G (m), dV_a (m/s), dalpha, dtheta (rad), dq (rad/s)]")


def check_gain(feedback) -> np.ndarray | None:
    """The PHR state-feedback gain K, 4 finite numbers on [V_a, α, θ, q] (None: open loop)."""
    if feedback is None:
        return None
    arr = np.asarray(feedback)
    if arr.shape in ((1, 4), (4, 1)):
        arr = arr.reshape(4)
    return _vector(arr, "feedback gain K", 4, "[k_Va (rad s/m), k_alpha (1), k_theta (1), k_q (s)] on [V_a, alpha, theta, q]")


def check_order(order) -> int:
    """The linear model's order: 4, 5 or 6 states."""
    if isinstance(order, bool) or order not in MODEL_INDICES:
        raise InputError(f"order = {order!r} is not allowed: use 4 ([V_a, alpha, theta, q]), 5 (adds h_G) or 6 (full state)")
    return int(order)


def check_tolerances(rtol, atol) -> tuple[float, np.ndarray]:
    """solve_ivp's relative tolerance (one number in [1e-14, 1e-2]) and absolute ones (one or six)."""
    if np.ndim(rtol) != 0:
        raise InputError(f"rtol must be one number, got shape {np.shape(rtol)}")
    rtol = float(check_range(rtol, "rtol", low=1e-14, high=1e-2, hint="relative tolerance of solve_ivp"))
    if atol is None:
        return rtol, rtol * ATOL_SCALE
    atol = np.asarray(check_range(atol, "atol", low=0.0, low_open=True), dtype=float)
    if atol.shape not in ((), (6,)):
        raise InputError(f"atol must be one number or 6 (one per state), got shape {atol.shape}")
    return rtol, np.broadcast_to(atol, (6,)).copy()


def signal_value(signal: Callable, t: float, name: str, what: str) -> np.ndarray:
    """``signal(t)`` checked: two finite numbers (the controls' deviations), else a clear error."""
    value = np.asarray(signal(t))
    if value.dtype.kind not in "fiub" or value.shape != (2,) or not np.all(np.isfinite(value)):
        raise InputError(f"{name}(t = {t:g} s) must return 2 finite numbers {what}, got {describe_value(value)}: {value!r}")
    return value.astype(float)


def time_grid(duration: float, dt: float) -> np.ndarray:
    """The output times 0, dt, 2 dt, … and ``duration`` itself as the last one."""
    n = int(np.floor(duration / dt * (1.0 + 1e-12)))
    times = np.arange(n + 1) * dt
    if duration - times[-1] > 1e-9 * dt:
        times = np.append(times, duration)
    else:
        times[-1] = min(times[-1], duration)
    return times
