"""Many non-linear trajectories at once: one vectorised fixed-step integrator of eq. (3).

:func:`simulate_batch` flies ``n_runs`` trajectories of the non-linear model in lock step with
the classical fourth-order Runge–Kutta method: the state of every run is one row of an
``(n_runs, 6)`` array and each of the four stages of a step is one numpy evaluation over all
runs. The runs may differ in everything: trim (aircraft, flight condition, m_s, k_m),
configuration flown, initial deviation, input signal and PHR feedback gain. There is no Python
loop over the runs, only over the time steps.

Integrator
----------
Classical RK4 with a fixed step h (every run sees the same time grid). The evaluation of
f(x, u) is a fused form of :func:`flightdyn.model.dynamics.state_derivative` — the same equations
(3), (4), (5), (18)–(24), (59)–(80) with δ_el = 0 (SPEC decision 5), the per-run coefficients
combined once before the loop, sin/cos from the half-angle tangent, the density and the
thrust lapse from one logarithm — which is about twice as fast and agrees with it to rounding
(tested to 1e-12 relative). Working arrays are stored component-major, ``(6, n_live)``,
inside the loop only (each state a contiguous row); inputs and outputs are ``(n_runs, 6)``.

The step, unless given, is ``h = STEP_RULE / max |λ|`` over the runs, λ the eigenvalues of the
(closed-loop) A4 at the trims, rounded down to 1/n s (n = 10, 16, 20, 25, 32, 40 …)
and at most 0.1 s. With ``STEP_RULE = 0.08`` the error against ``solve_ivp(rtol=1e-10)`` is
below 1e-6 of the response (max |x − x_ref| over max |x_ref − x_e| per state) on the wind
shear of the six aircraft, open and closed loop (``tests/test_batch_simulate.py``). The
global error of RK4 scales as h⁴: halving h divides it by 16. A fast input signal needs a
step given explicitly.

Domain of the model
-------------------
As :func:`flightdyn.simulation.trajectory.simulate`: V_a <= 0, α outside [−30°, 60°] (± 1e-9 rad) or h_G
outside [0, 11 000] m (± 1 mm) end a run. After each step the runs that crossed a limit are
located inside the step on the cubic Hermite interpolant of the step (states and derivatives
at both ends; fourth-order accurate like the integrator), frozen at that instant, flagged with
the time and the limit reached, and removed from the working arrays: they cost nothing more and
cannot disturb the others. A run whose state becomes non-finite is frozen at its last finite
state (``"non-finite"``). A run that starts outside the domain is flagged at t = 0.

Peak statistics
---------------
Every step, not only the stored samples, updates the per-run extremes of Δα = α − α_e, of the
load factor n_z = (L + F sin α)/(m g) and of Δδ_PHR = δ_PHR − δ_PHRe (input plus feedback).
An extreme between two steps is refined on the cubic through four successive steps (error
O((ω h)⁴) like the integrator, instead of O((ω h)²) for the raw samples). So the summaries are exact to
the integrator's accuracy even when only every k-th step, or no trajectory at all, is stored;
memory is then O(n_runs).

:func:`acker_batch` is Ackermann's formula batched over (..., n, n) matrices and
:func:`design_phr_feedback_batch` applies the Level 1 target rule of
:mod:`flightdyn.qualities.control_design` to thousands of trims at once (same targets, same gains as
:func:`flightdyn.qualities.control_design.design_phr_feedback` to 1e-8).

References
----------
Seed 000, eq. (3) and §6 (session 3: wind shear, PHR feedback); SPEC decisions 5, 7, 11.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass, fields

import numpy as np
import xarray as xr

from flightdyn.core.checks import check_range
from flightdyn.model.aircraft import Configuration
from flightdyn.model.atmosphere import DENSITY_EXPONENT
from flightdyn.core.constants import (
    ALPHA0,
    ALTITUDE_MAX,
    ALTITUDE_MIN,
    C_D0,
    C_LTQ,
    C_M0,
    C_STALL,
    DEPSILON_DALPHA,
    G0,
    KAPPA,
    N_STALL,
    R_S,
    RHO0,
    T0,
    T_H,
    THRUST_DENSITY_EXPONENT,
)
from flightdyn.qualities.control_design import (
    CAP_MARGIN,
    GAIN_NAMES,
    GAIN_UNITS,
    MAX_FREQUENCY_RATIO,
    PH_ZETA_MAX,
    PH_ZETA_MIN,
    PLACEMENT_TOL,
    SP_ZETA,
    WN_MARGIN,
    _check_options,
)
from flightdyn.model.dynamics import IDX4
from flightdyn.core.errors import InputError
from flightdyn.qualities.handling import (
    DEFAULT_CATEGORY,
    MIL_F_8785C_CLASS_III,
    check_category,
    equivalent_second_order,
    n_per_alpha,
)
from flightdyn.analysis.linear import jacobians
from flightdyn.analysis.modes import eigenvalues as _eigenvalues_4x4
from flightdyn.analysis.modes import modes_from_eigenvalues
from flightdyn.simulation.trajectory import (
    AIRSPEED_MIN,
    ALPHA_MARGIN,
    ALPHA_MAX,
    ALPHA_MIN,
    ALTITUDE_MARGIN,
    LONG_NAMES,
    UNITS,
    VARIABLES,
    _check_duration,
)
from flightdyn.analysis.trim import EQUILIBRIUM_STATUSES, TrimResult

#: Step rule of the automatic step: h = STEP_RULE / max |λ| (see the module docstring).
STEP_RULE = 0.08
#: Largest automatic step, s.
STEP_MAX = 0.1
#: Automatic steps are 1/n s with n one of these (so that whole seconds fall on the grid).
STEPS_PER_SECOND = (10, 16, 20, 25, 32, 40, 50, 64, 80, 100, 125, 128, 160, 200, 250, 256, 320, 400, 500, 640, 800,
                    1000, 1250, 1280, 1600, 2000, 2500, 3200, 4000, 5000, 6400, 8000, 10000)
#: Most integration steps accepted in one call.
STEPS_MAX = 10_000_000
#: Most runs accepted in one call.
RUNS_MAX = 10_000_000
#: Largest memory the stored trajectories may take, bytes (raise store_every or drop trajectories).
TRAJECTORY_BYTES_MAX = 2 * 1024**3
#: Why a run ended early; ``exit_reason`` holds one of these strings.
EXIT_REASONS = ("none", "airspeed", "alpha", "altitude", "non-finite")
#: Per-run summary variables of the result, with their units.
SUMMARY_UNITS = {
    "peak_alpha_excursion": "rad",
    "peak_load_factor": "1",
    "min_load_factor": "1",
    "peak_dphr_excursion": "rad",
    "left_domain": "1",
    "exit_time": "s",
    "exit_reason": "1",
}
SUMMARY_LONG_NAMES = {
    "peak_alpha_excursion": "peak |alpha - alpha_e| over the run",
    "peak_load_factor": "largest load factor n_z = (L + F sin alpha) / (m g) over the run",
    "min_load_factor": "smallest load factor n_z = (L + F sin alpha) / (m g) over the run",
    "peak_dphr_excursion": "peak |dphr - dphr_e| over the run (input and feedback)",
    "left_domain": "the run left the domain of the model and was frozen",
    "exit_time": "time at which the run left the domain (NaN: never)",
    "exit_reason": "limit reached: none, airspeed (V_a <= 0), alpha (outside [-30, 60] deg), "
                   "altitude (outside [0, 11000] m), non-finite",
}

#: C_stall (180/π)^N of eq. (59).
_STALL_FACTOR = C_STALL * (180.0 / np.pi) ** N_STALL
_HALF_N_STALL = N_STALL / 2.0
_LAPSE_EXPONENT = THRUST_DENSITY_EXPONENT * DENSITY_EXPONENT
_ALTITUDE_SLOPE = T_H / T0
_SOUND = KAPPA * R_S
#: Event functions g(x) = sign x_j + offset (the run ends when g crosses 0), in the order of
#: the reasons 1..4 of EXIT_REASONS (alpha and altitude have a low and a high limit).
_EVENTS = (
    (2, 1.0, -AIRSPEED_MIN, 1),
    (3, 1.0, -(ALPHA_MIN - ALPHA_MARGIN), 2),
    (3, -1.0, ALPHA_MAX + ALPHA_MARGIN, 2),
    (1, 1.0, -(ALTITUDE_MIN - ALTITUDE_MARGIN), 3),
    (1, -1.0, ALTITUDE_MAX + ALTITUDE_MARGIN, 3),
)
_NON_FINITE = 4

InputSignal = Callable[[float], np.ndarray]


# --------------------------------------------------------------------------------------------
# Selecting and joining trims


def _trim_shape(tr: TrimResult) -> tuple[int, ...]:
    return np.shape(tr.status)


def _field_arrays(tr: TrimResult) -> dict:
    shape = _trim_shape(tr)
    out = {}
    for f in fields(tr):
        value = getattr(tr, f.name)
        if f.name in ("configuration", "aircraft"):
            continue
        arr = np.asarray(value)
        tail = (arr.shape[-1],) if f.name in ("state", "control") else ()
        out[f.name] = np.broadcast_to(arr, shape + tail)
    return out


def _flat_configuration(cfg: Configuration, shape: tuple[int, ...]) -> Configuration:
    """``cfg`` broadcast to ``shape`` and flattened to 1-d."""
    return Configuration(**{f.name: np.broadcast_to(getattr(cfg, f.name), shape).reshape(-1) for f in fields(cfg)})


def select_trims(trim_result: TrimResult, index) -> TrimResult:
    """The trims ``trim_result[index]`` of a batch (a boolean mask or integer indices).

    Parameters
    ----------
    trim_result : TrimResult
        A batch from :func:`flightdyn.analysis.trim`.
    index : int, array_like of bool or int, or slice
        Which points to keep, on the batch's leading axes.

    Returns
    -------
    TrimResult
        The same fields, indexed: a single point (scalars) for an integer index.

    Examples
    --------
    >>> import numpy as np, flightdyn as fd
    >>> tr = fd.trim("A320", altitude=11000, mach=[0.3, 0.7], static_margin=0.2, mass_coeff=1.0)
    >>> tr.status.tolist(), select_trims(tr, tr.success).status.tolist()
    (['no-equilibrium', 'ok'], ['ok'])
    """
    if not isinstance(trim_result, TrimResult):
        raise InputError(f"trim_result must be a TrimResult from flightdyn.analysis.trim(), got {type(trim_result).__name__}")
    if not _trim_shape(trim_result):
        raise InputError("trim_result is a single point: there is nothing to select")
    if not isinstance(index, slice):
        index = np.asarray(index)
        if index.dtype.kind not in "biu":
            raise InputError(f"index must be a boolean mask or integer indices, got {index.dtype}")
    values = {}
    for name, arr in _field_arrays(trim_result).items():
        value = np.array(arr[index])
        values[name] = value.item() if value.ndim == 0 else value
    cfg = trim_result.configuration.reshape(_trim_shape(trim_result))[index]
    return TrimResult(configuration=cfg, aircraft=trim_result.aircraft, **values)


def concat_trims(*trim_results: TrimResult) -> TrimResult:
    """Join trims (single points or batches, any aircraft) into one flat batch.

    Parameters
    ----------
    *trim_results : TrimResult
        Each is flattened; their order is kept.

    Returns
    -------
    TrimResult
        Shape (sum of the sizes,); ``aircraft`` is the common aircraft or None.

    Examples
    --------
    >>> import flightdyn as fd
    >>> a = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> b = fd.trim("B737-800", altitude=3000, mach=[0.4, 0.5], static_margin=0.2, mass_coeff=0.5)
    >>> tr = concat_trims(a, b)
    >>> tr.state.shape, tr.aircraft is None
    ((3, 6), True)
    """
    if not trim_results or not all(isinstance(t, TrimResult) for t in trim_results):
        raise InputError("concat_trims() takes one or more TrimResult")
    values: dict[str, list] = {}
    cfgs = []
    for t in trim_results:
        shape = _trim_shape(t)
        size = int(np.prod(shape, dtype=int))
        for name, arr in _field_arrays(t).items():
            values.setdefault(name, []).append(arr.reshape((size,) + arr.shape[len(shape):]))
        cfgs.append(_flat_configuration(t.configuration, shape))
    joined = {name: np.concatenate(parts, axis=0) for name, parts in values.items()}
    cfg = Configuration(**{f.name: np.concatenate([np.asarray(getattr(c, f.name)).reshape(-1) for c in cfgs])
                           for f in fields(Configuration)})
    names = {getattr(t.aircraft, "name", None) for t in trim_results}
    aircraft = trim_results[0].aircraft if len(names) == 1 else None
    return TrimResult(configuration=cfg, aircraft=aircraft, **joined)


# --------------------------------------------------------------------------------------------
# The fused right-hand side


def _compact(value, n: int) -> np.ndarray:
    """A field as a 0-d array when it is the same for every run, else a contiguous (n,) array."""
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,))
    first = arr[0] if n else 0.0
    if n == 0 or np.all(arr == first):
        return np.asarray(first, dtype=float)
    return np.ascontiguousarray(arr)


@dataclass(frozen=True)
class _Coefficients:
    """Per-run constants of eq. (3), combined once (0-d arrays when common to every run)."""

    rho0_half_area: np.ndarray  # ρ0 S / 2, kg/m
    inv_mass: np.ndarray  # 1 / m, 1/kg
    chord_per_inertia: np.ndarray  # c̄ / I_yy, m / (kg m²)
    cl0: np.ndarray
    cl_alpha: np.ndarray
    cl_dphr: np.ndarray
    cl_q: np.ndarray  # m
    cl_w_alpha: np.ndarray
    cl_t_alpha: np.ndarray
    tail_rate_arm: np.ndarray  # C_Ltq l_t, m
    area_ratio: np.ndarray
    induced_wing: np.ndarray  # 1 / (π λ)
    induced_tail: np.ndarray  # (S_t / S) / (π λ_t)
    cm_alpha: np.ndarray
    cm_dphr: np.ndarray
    cm_q_arm: np.ndarray  # C_mq l_t, m
    max_thrust: np.ndarray  # N

    @classmethod
    def from_configuration(cls, cfg: Configuration, n: int) -> "_Coefficients":
        ratio = np.asarray(cfg.tail_area, dtype=float) / np.asarray(cfg.wing_area, dtype=float)
        values = {
            "rho0_half_area": 0.5 * RHO0 * np.asarray(cfg.wing_area, dtype=float),
            "inv_mass": 1.0 / np.asarray(cfg.mass, dtype=float),
            "chord_per_inertia": np.asarray(cfg.mean_chord, dtype=float) / np.asarray(cfg.inertia, dtype=float),
            "cl0": cfg.cl0, "cl_alpha": cfg.cl_alpha, "cl_dphr": cfg.cl_dphr, "cl_q": cfg.cl_q,
            "cl_w_alpha": cfg.cl_w_alpha, "cl_t_alpha": cfg.cl_t_alpha,
            "tail_rate_arm": C_LTQ * np.asarray(cfg.tail_arm, dtype=float),
            "area_ratio": ratio,
            "induced_wing": 1.0 / (np.pi * np.asarray(cfg.aspect_ratio, dtype=float)),
            "induced_tail": ratio / (np.pi * np.asarray(cfg.tail_aspect_ratio, dtype=float)),
            "cm_alpha": cfg.cm_alpha, "cm_dphr": cfg.cm_dphr,
            "cm_q_arm": np.asarray(cfg.cm_q, dtype=float) * np.asarray(cfg.tail_arm, dtype=float),
            "max_thrust": cfg.max_thrust,
        }
        return cls(**{name: _compact(value, n) for name, value in values.items()})

    def take(self, keep: np.ndarray) -> "_Coefficients":
        """The coefficients of the runs ``keep`` (boolean mask or indices)."""
        return _Coefficients(**{f.name: (v if v.ndim == 0 else v[keep])
                                for f in fields(self) for v in (getattr(self, f.name),)})


def _derivative(c: _Coefficients, x: np.ndarray, dphr: np.ndarray, dth: np.ndarray, out: np.ndarray) -> np.ndarray:
    """ẋ = f(x, u) of eq. (3) written into ``out`` (6, n); returns n_z = (L + F sin α)/(m g), (n,).

    ``x`` is component-major (6, n). Same equations as :func:`flightdyn.model.dynamics.state_derivative`.
    """
    h, va, alpha, theta, q = x[1], x[2], x[3], x[4], x[5]
    log_ratio = np.log1p(_ALTITUDE_SLOPE * h)  # ln(T/T0), eqs. (18), (21)
    qbar_s = c.rho0_half_area * np.exp(DENSITY_EXPONENT * log_ratio) * (va * va)  # ½ ρ V² S
    mach = va / np.sqrt(_SOUND * (T0 + T_H * h))  # eq. (23)
    inv_v = 1.0 / va
    q_v = q * inv_v
    a0 = alpha - ALPHA0
    stall = _STALL_FACTOR * np.exp(_HALF_N_STALL * np.log(a0 * a0))  # eq. (59): ((α − α0)²)^(N/2)
    cl = c.cl0 + c.cl_alpha * alpha + c.cl_dphr * dphr + c.cl_q * q_v - stall  # eq. (59)
    cl_w = c.cl_w_alpha * a0  # eq. (69)
    cl_t = c.cl_t_alpha * (alpha - DEPSILON_DALPHA * a0 + dphr + c.tail_rate_arm * q_v)  # eqs. (70), (74)
    cd = C_D0 + cl_w * (cl_w + c.area_ratio * cl_t) * c.induced_wing + cl_t * cl_t * c.induced_tail  # (71)-(74)
    cm = C_M0 + c.cm_alpha * a0 + c.cm_dphr * dphr + c.cm_q_arm * q_v  # eq. (75), δ_el = 0
    m3 = 1.2 - mach
    thrust = (c.max_thrust * np.exp(_LAPSE_EXPONENT * log_ratio)) * ((0.568 + 0.25 * (m3 * m3 * m3)) * dth)  # (24)
    # sin and cos from t = tan(x/2): exact identities, cheaper than np.sin + np.cos.
    t_a = np.tan(0.5 * alpha)
    t_g = np.tan(0.5 * (theta - alpha))  # γ = θ − α, eq. (2)
    t_a2, t_g2 = t_a * t_a, t_g * t_g
    s_a = 1.0 / (1.0 + t_a2)
    s_g = 1.0 / (1.0 + t_g2)
    cos_a, sin_a = (1.0 - t_a2) * s_a, (2.0 * t_a) * s_a
    cos_g, sin_g = (1.0 - t_g2) * s_g, (2.0 * t_g) * s_g
    normal = (qbar_s * cl + thrust * sin_a) * c.inv_mass  # (L + F sin α) / m
    np.multiply(va, cos_g, out=out[0])
    np.multiply(va, sin_g, out=out[1])
    out[2] = (thrust * cos_a - qbar_s * cd) * c.inv_mass - G0 * sin_g
    out[3] = (G0 * cos_g - normal) * inv_v + q
    out[4] = q
    np.multiply(qbar_s * cm, c.chord_per_inertia, out=out[5])
    return normal / G0


# --------------------------------------------------------------------------------------------
# Peak tracking


class _Extremes:
    """Running max and min of per-run signals (m, n) sampled every step, refined between the steps.

    Between t_k and t_k+1 the signal is the cubic through the four samples at t_k−1 … t_k+2
    (error O(h⁴), like the integrator); its extremes inside the interval are candidates. The
    cubic is only solved where an extreme can be inside the interval and can beat the running
    value: a discrete turning point at t_k or t_k+1, within the last three sample changes of the
    running extreme. The first interval [t_0, t_1] and (by :meth:`finish`) the last one are
    refined with the first and last cubics.
    """

    __slots__ = ("hist", "high", "low", "count")

    def __init__(self, first: np.ndarray):
        self.hist = [first]
        self.high = first.copy()
        self.low = first.copy()
        self.count = 1

    def update(self, new: np.ndarray) -> None:
        np.maximum(self.high, new, out=self.high)
        np.minimum(self.low, new, out=self.low)
        hist = self.hist
        hist.append(new)
        self.count += 1
        if len(hist) > 4:
            del hist[0]
        if len(hist) == 4:
            fm, f0, f1, f2 = hist
            if self.count == 4:
                self._refine(fm, f0, f1, f2, -1.0, 0.0, None)
            d1, d2, d3 = f0 - fm, f1 - f0, f2 - f1
            turning = (d1 * d2 <= 0) | (d2 * d3 <= 0)
            margin = np.abs(d1) + np.abs(d2) + np.abs(d3)
            near = (np.maximum(f0, f1) + margin >= self.high) | (np.minimum(f0, f1) - margin <= self.low)
            self._refine(fm, f0, f1, f2, 0.0, 1.0, turning & near)

    def finish(self) -> None:
        """Refine the last interval [t_n−1, t_n] (at the end of the run)."""
        if len(self.hist) == 4:
            self._refine(*self.hist, 1.0, 2.0, None)

    def _refine(self, fm, f0, f1, f2, lo, hi, mask) -> None:
        """Fold in the extremes, for τ in [lo, hi], of the cubic p(τ) through (−1, fm), (0, f0), (1, f1), (2, f2)."""
        if mask is None:
            idx = np.nonzero(np.isfinite(fm + f0 + f1 + f2))
        else:
            idx = np.nonzero(mask)
        if idx[0].size == 0:
            return
        fm, f0, f1, f2 = fm[idx], f0[idx], f1[idx], f2[idx]
        b = -fm / 3.0 - f0 / 2.0 + f1 - f2 / 6.0
        c = 0.5 * (fm + f1) - f0
        d = (f2 - fm) / 6.0 + 0.5 * (f0 - f1)
        disc = c * c - 3.0 * b * d  # roots of p'(τ) = b + 2 c τ + 3 d τ²
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.sqrt(np.where(disc >= 0, disc, np.nan))
            qq = -(c + np.where(c >= 0, root, -root))
            taus = (qq / (3.0 * d), b / qq)
        high, low = self.high[idx], self.low[idx]
        for tau in taus:
            inside = np.isfinite(tau) & (tau >= lo) & (tau <= hi)
            t = np.where(inside, tau, 0.0)
            value = f0 + t * (b + t * (c + t * d))
            high = np.where(inside, np.maximum(high, value), high)
            low = np.where(inside, np.minimum(low, value), low)
        self.high[idx], self.low[idx] = high, low

    def include(self, columns, values: np.ndarray) -> None:
        """Fold raw values (m, k) into the columns ``columns`` (a run's exit state)."""
        self.high[:, columns] = np.fmax(self.high[:, columns], values)
        self.low[:, columns] = np.fmin(self.low[:, columns], values)

    def take(self, keep: np.ndarray) -> None:
        self.hist = [h[:, keep] for h in self.hist]
        self.high = self.high[:, keep]
        self.low = self.low[:, keep]


# --------------------------------------------------------------------------------------------
# Checks at the boundary


def _check_trims(trim_result) -> TrimResult:
    if not isinstance(trim_result, TrimResult):
        raise InputError(f"trim_result must be a TrimResult from flightdyn.analysis.trim(), got {type(trim_result).__name__}")
    if len(_trim_shape(trim_result)) > 1:
        raise InputError(f"trim_result has shape {_trim_shape(trim_result)}: give one point or a 1-d batch of runs "
                         "(flatten a grid with concat_trims(tr))")
    status = np.atleast_1d(np.asarray(trim_result.status))
    state = np.asarray(trim_result.state, dtype=float).reshape(-1, 6)
    bad = ~np.isin(status, EQUILIBRIUM_STATUSES) | ~np.isfinite(state).all(axis=-1)
    if bad.any():
        first = int(np.flatnonzero(bad)[0])
        raise InputError(f"trim status is {str(status[first])!r} for {int(bad.sum())} of {status.size} runs "
                         f"(first: run {first}): there is no equilibrium to start from; fly only the trims "
                         f"with status {', '.join(EQUILIBRIUM_STATUSES)}, e.g. select_trims(tr, tr.success)")
    return trim_result


def _rows(value, name: str, width: int, what: str, *, allow_none: bool = True) -> np.ndarray | None:
    if value is None and allow_none:
        return None
    arr = np.asarray(value)
    if arr.dtype.kind not in "fiub" or arr.ndim not in (1, 2) or arr.shape[-1] != width:
        raise InputError(f"{name} must be {width} numbers {what} or an array of shape (n_runs, {width}), "
                         f"got shape {arr.shape} ({arr.dtype})")
    check_range(arr, name)
    return np.atleast_2d(arr.astype(float))


def _n_runs(*leading: int | None) -> int:
    sizes = {n for n in leading if n is not None and n != 1}
    if len(sizes) > 1:
        raise InputError(f"the numbers of runs do not agree: {sorted(sizes)} (trims, initial_deviation, feedback, "
                         "configuration and input must have 1 or n_runs rows)")
    n = sizes.pop() if sizes else 1
    if n > RUNS_MAX:
        raise InputError(f"{n} runs requested; at most {RUNS_MAX} are allowed in one call: split the batch")
    return n


def _check_step(dt, duration: float) -> float:
    if np.ndim(dt) != 0:
        raise InputError(f"dt must be one number of seconds, got shape {np.shape(dt)}")
    value = float(check_range(dt, "dt (s)", low=0.0, high=duration, low_open=True,
                              hint="the integration step must be positive and at most the duration"))
    if duration / value > STEPS_MAX:
        raise InputError(f"dt = {value:g} s gives {duration / value:.3g} steps over {duration:g} s; at most "
                         f"{STEPS_MAX} are allowed: use a larger dt")
    return value


def _input_values(signal: InputSignal, t: float, n_runs: int) -> np.ndarray:
    try:
        value = np.asarray(signal(t), dtype=float)
        return np.broadcast_to(value, (n_runs, 2))
    except (TypeError, ValueError) as exc:
        raise InputError(f"input(t = {t:g} s) must return [dphr (rad), dth (1)] of shape (2,) or ({n_runs}, 2): "
                         f"{exc}") from None


# --------------------------------------------------------------------------------------------
# Step size


def choose_step(trim_result: TrimResult, *, feedback=None, configuration: Configuration | None = None) -> float:
    """The automatic integration step of :func:`simulate_batch` for these runs, s.

    h = ``STEP_RULE`` / max |λ| over the runs, λ the eigenvalues of A4 (of A4 − B4[:, :1] K with
    a feedback gain) at each trim, rounded down to 1/n s with n in :data:`STEPS_PER_SECOND`,
    at most :data:`STEP_MAX`.

    Parameters
    ----------
    trim_result : TrimResult
        One point or a 1-d batch (points with an equilibrium).
    feedback : array_like, shape (4,) or (n_runs, 4), optional
        PHR feedback gains K on [V_a, α, θ, q].
    configuration : Configuration, optional
        The configuration flown, when it is not the trim's.

    Returns
    -------
    float
        The step, s.

    Examples
    --------
    >>> import flightdyn as fd
    >>> choose_step(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    0.04
    """
    tr = _check_trims(trim_result)
    state = np.asarray(tr.state, dtype=float).reshape(-1, 6)
    control = np.asarray(tr.control, dtype=float).reshape(-1, 2)
    cfg = tr.configuration if configuration is None else configuration
    n = _n_runs(state.shape[0], None if feedback is None else np.atleast_2d(feedback).shape[0], _cfg_runs(cfg))
    cfg = cfg.reshape(np.broadcast_shapes(cfg.shape, (n,)))
    state = np.broadcast_to(state, (n, 6))
    control = np.broadcast_to(control, (n, 2))
    return _auto_step(state, control, cfg, _rows(feedback, "feedback", 4, "[k_Va, k_alpha, k_theta, k_q]"))


def _cfg_runs(cfg: Configuration) -> int | None:
    if not isinstance(cfg, Configuration):
        raise InputError(f"configuration must be a flightdyn Configuration, got {type(cfg).__name__}")
    shape = cfg.shape
    if len(shape) > 1:
        raise InputError(f"configuration has shape {shape}: give one configuration or one per run (1-d)")
    return shape[0] if shape else None


def _auto_step(state: np.ndarray, control: np.ndarray, cfg: Configuration, gains: np.ndarray | None) -> float:
    a, b = jacobians(state, control, cfg)
    idx = list(IDX4)
    a4 = a[..., idx, :][..., :, idx]
    if gains is not None:
        a4 = a4 - b[..., idx, :1] * np.broadcast_to(gains, (state.shape[0], 4))[:, None, :]
    lam = np.abs(_eigenvalues_4x4(a4))
    fastest = float(np.nanmax(lam)) if np.isfinite(lam).any() else 0.0
    limit = STEP_MAX if fastest <= 0 else min(STEP_MAX, STEP_RULE / fastest)
    for n in STEPS_PER_SECOND:
        if 1.0 / n <= limit * (1.0 + 1e-12):
            return 1.0 / n
    return limit


# --------------------------------------------------------------------------------------------
# The batched simulation


@dataclass(frozen=True)
class BatchSimulationResult:
    """Many trajectories of the non-linear model flown together by :func:`simulate_batch`.

    Attributes
    ----------
    data : xarray.Dataset
        Dimensions ``run`` and ``time`` (s). Trajectories (when stored), each (run, time), in
        absolute SI values: x_G, h_G (m), V_a (m/s), alpha, theta (rad), q (rad/s), dphr (rad),
        dth (1), gamma (rad), n_z (1); after its ``exit_time`` a run holds its exit state.
        Per-run summaries (run,): peak_alpha_excursion (rad), peak_load_factor,
        min_load_factor (1), peak_dphr_excursion (rad), left_domain (bool), exit_time (s, NaN
        when the run stayed inside), exit_reason (str, one of :data:`EXIT_REASONS`); the trims
        (trim_status, trim_altitude, trim_va, trim_alpha, trim_dphr, trim_dth, static_margin,
        mass_coeff, mass) and the gains ``feedback_gain`` (run, gain). Every variable has
        ``units`` and ``long_name``.
    dt : float
        Integration step, s.
    n_steps : int
        Number of steps (``duration = n_steps * dt``).
    store_every : int
        Steps between stored samples (0 when no trajectory was stored).
    method : str
        ``"rk4"`` (classical fourth-order Runge–Kutta, fixed step).
    """

    data: xr.Dataset
    dt: float
    n_steps: int
    store_every: int
    method: str = "rk4"

    def __getitem__(self, name: str) -> xr.DataArray:
        """The variable ``name`` of :attr:`data`."""
        return self.data[name]

    @property
    def n_runs(self) -> int:
        """Number of runs."""
        return int(self.data.sizes["run"])

    @property
    def left_domain(self) -> np.ndarray:
        """True for the runs that left the model's domain, shape (n_runs,)."""
        return self.data["left_domain"].values

    @property
    def success(self) -> bool:
        """True when every run stayed inside the domain for the whole duration."""
        return not bool(self.left_domain.any())

    @property
    def message(self) -> str:
        """One line: how many runs, how long, how many left the domain and why."""
        reasons = self.data["exit_reason"].values
        counts = {r: int(np.sum(reasons == r)) for r in EXIT_REASONS[1:] if np.any(reasons == r)}
        text = ", ".join(f"{n} {r}" for r, n in counts.items()) or "none"
        return (f"{self.n_runs} runs of {self.n_steps * self.dt:g} s (RK4, dt = {self.dt:g} s); "
                f"left the domain: {text}")

    def summary(self) -> xr.Dataset:
        """The per-run variables only (no time dimension)."""
        return self.data[[name for name, v in self.data.data_vars.items() if "time" not in v.dims]]

    def masked(self) -> xr.Dataset:
        """The trajectories with NaN after each run's exit time (where the model has no answer)."""
        names = [name for name, v in self.data.data_vars.items() if "time" in v.dims]
        exit_time = self.data["exit_time"].fillna(np.inf)
        out = self.data.copy()
        for name in names:
            out[name] = self.data[name].where(self.data["time"] <= exit_time)
        return out


def simulate_batch(
    trim_result: TrimResult,
    *,
    duration: float,
    dt: float | None = None,
    initial_deviation=None,
    input: InputSignal | None = None,  # noqa: A002 - the name used by flightdyn.simulation.trajectory
    feedback=None,
    configuration: Configuration | None = None,
    store_every: int = 1,
    trajectories: bool = True,
    progress: bool = False,
) -> BatchSimulationResult:
    """Fly many trajectories of the non-linear model, eq. (3), at once (vectorised fixed-step RK4).

    Run i starts at x(0) = x_e,i + ``initial_deviation[i]`` and flies the configuration
    ``configuration[i]`` (default: the one it was trimmed in) with the controls
    u(t) = ``input(t)[i]`` (absolute; default: held at the trim u_e,i) and, with a gain K_i, the
    PHR state feedback δ_PHR = u_1 − K_i (x4 − x4e,i), x4 = [V_a, α, θ, q] (SPEC decision 11).
    Runs that leave the domain of the model are frozen at that instant and flagged (module
    docstring); the others go on undisturbed.

    Parameters
    ----------
    trim_result : TrimResult
        One point or a 1-d batch of n_runs points, each with an equilibrium (select them with
        :func:`select_trims`; join several aircraft with :func:`concat_trims`).
    duration : float
        Simulated time, s, in (0, 3600].
    dt : float, optional
        Integration step, s; rounded down so that it divides ``duration``. Default
        :func:`choose_step` (about 1e-6 relative accuracy on the wind shear).
    initial_deviation : array_like, shape (6,) or (n_runs, 6), optional
        x(0) − x_e: [Δx_G (m), Δh_G (m), ΔV_a (m/s), Δα (rad), Δθ (rad), Δq (rad/s)]. Default 0.
    input : callable, optional
        ``input(t) -> [δ_PHR (rad), δ_th (1)]`` of shape (2,) or (n_runs, 2): the absolute
        controls at time t (s), called at t_k, t_k + dt/2 and t_k + dt. Default: the trims' u_e.
        Never clipped (SPEC decision 6).
    feedback : array_like, shape (4,) or (n_runs, 4), optional
        Gains K = [k_Va (rad s/m), k_α, k_θ (rad/rad), k_q (rad s/rad)]; a row of zeros is the
        open loop. Default: no feedback.
    configuration : Configuration, optional
        The configuration flown, one or one per run (default: each trim's own). Flying another
        configuration than the trim's (a mass or centre-of-gravity error) starts off-equilibrium.
    store_every : int, optional
        Store the trajectories every this many steps (and at the end). Default 1 (every step).
    trajectories : bool, optional
        False stores only the per-run summaries (memory O(n_runs)). Default True.
    progress : bool, optional
        Show a progress bar (tqdm, on stderr). Default False.

    Returns
    -------
    BatchSimulationResult

    Raises
    ------
    InputError
        For trims without an equilibrium, a bad duration, step, shape or value, numbers of runs
        that disagree, an ``input`` of the wrong shape or with non-finite values at t = 0, or
        trajectories that would need more than :data:`TRAJECTORY_BYTES_MAX` bytes.

    See Also
    --------
    flightdyn.simulation.trajectory.simulate : one trajectory with ``solve_ivp`` (the reference).

    References
    ----------
    Seed 000, eq. (3), §6 Q1–Q2, Q5; SPEC decisions 6, 7, 11.

    Examples
    --------
    >>> import numpy as np, flightdyn as fd
    >>> from flightdyn.simulation.trajectory import wind_shear_deviation
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=[0.2, 0.4], mass_coeff=0.5)
    >>> res = simulate_batch(tr, duration=60.0, initial_deviation=wind_shear_deviation(tr), store_every=32)
    >>> res.data["alpha"].shape, res.dt, res.success
    ((2, 61), 0.03125, True)
    >>> np.round(np.rad2deg(res["peak_alpha_excursion"].values), 4)
    array([0.5314, 0.5314])
    """
    tr = _check_trims(trim_result)
    duration = _check_duration(duration)
    if isinstance(store_every, bool) or not isinstance(store_every, (int, np.integer)) or store_every < 1:
        raise InputError(f"store_every = {store_every!r} is not allowed: give a whole number of steps >= 1")
    if not isinstance(trajectories, (bool, np.bool_)):
        raise InputError(f"trajectories must be True or False, got {trajectories!r}")
    if input is not None and not callable(input):
        raise InputError(f"input must be a function t -> [dphr (rad), dth (1)] or None, got {type(input).__name__}")
    deviation = _rows(initial_deviation, "initial_deviation", 6,
                      "[dx_G (m), dh_G (m), dV_a (m/s), dalpha (rad), dtheta (rad), dq (rad/s)]")
    gains = _rows(feedback, "feedback", 4, "[k_Va, k_alpha, k_theta, k_q]")
    cfg = tr.configuration if configuration is None else configuration
    state_e = np.asarray(tr.state, dtype=float).reshape(-1, 6)
    control_e = np.asarray(tr.control, dtype=float).reshape(-1, 2)
    n = _n_runs(state_e.shape[0], None if deviation is None else deviation.shape[0],
                None if gains is None else gains.shape[0], _cfg_runs(cfg))
    state_e = np.broadcast_to(state_e, (n, 6))
    control_e = np.broadcast_to(control_e, (n, 2))
    cfg = cfg.reshape(np.broadcast_shapes(cfg.shape, (n,)))
    x0 = state_e + (0.0 if deviation is None else deviation)
    if gains is not None:
        gains = np.broadcast_to(gains, (n, 4))
    u_in0 = control_e if input is None else _input_values(input, 0.0, n)
    if not np.all(np.isfinite(u_in0)):
        raise InputError("input(t = 0 s) returned NaN or inf: give finite controls [dphr (rad), dth (1)]")

    h = _auto_step(state_e, control_e, cfg, gains) if dt is None else _check_step(dt, duration)
    n_steps = max(1, int(np.ceil(duration / h * (1.0 - 1e-12))))
    h = duration / n_steps
    sample_steps = np.arange(0, n_steps + 1, store_every) if trajectories else np.empty(0, dtype=int)
    if trajectories and sample_steps[-1] != n_steps:
        sample_steps = np.append(sample_steps, n_steps)
    n_samples = sample_steps.size
    stored = ("x_G", "h_G", "V_a", "alpha", "theta", "q", "dphr", "dth", "n_z")
    need = n * n_samples * (len(stored) + 1) * 8
    if need > TRAJECTORY_BYTES_MAX:
        raise InputError(f"storing {n} runs x {n_samples} samples x {len(stored) + 1} variables needs "
                         f"{need / 1e9:.2f} GB, more than {TRAJECTORY_BYTES_MAX / 1e9:.2f} GB: use store_every >= "
                         f"{int(np.ceil(store_every * need / TRAJECTORY_BYTES_MAX))} or trajectories=False")

    run = _Integrator(cfg, state_e, control_e, gains, input, h, n)
    out = run.fly(x0, u_in0, n_steps, sample_steps, progress)
    return _result(tr, cfg, state_e, control_e, gains, out, h, n_steps, store_every if trajectories else 0,
                   sample_steps, input is not None)


class _Integrator:
    """State of one batched RK4 integration (private: :func:`simulate_batch` is the interface)."""

    def __init__(self, cfg, state_e, control_e, gains, signal, h, n):
        self.coeffs = _Coefficients.from_configuration(cfg, n)
        self.x4e = np.ascontiguousarray(state_e[:, list(IDX4)].T)  # (4, n)
        self.alpha_e = np.ascontiguousarray(state_e[:, 3])
        self.dphr_e = np.ascontiguousarray(control_e[:, 0])
        self.u_e = np.ascontiguousarray(control_e.T)  # (2, n)
        self.gains = None if gains is None else np.ascontiguousarray(gains.T)  # (4, n)
        self.signal = signal
        self.h = h
        self.n = n

    # controls at component-major states xs (6, n_live) for the live runs
    def controls(self, u_in, xs):
        if self.gains is None:
            return u_in[0], u_in[1]
        dphr = u_in[0] - np.einsum("ij,ij->j", self.gains, xs[2:6] - self.x4e)
        return dphr, u_in[1]

    def inputs(self, t, live):
        if self.signal is None:
            return self.u_e
        value = _input_values(self.signal, t, self.n)
        return np.ascontiguousarray((value if live is None else value[live]).T)

    def _take(self, keep):
        self.coeffs = self.coeffs.take(keep)
        self.x4e = self.x4e[:, keep]
        self.alpha_e = self.alpha_e[keep]
        self.dphr_e = self.dphr_e[keep]
        self.u_e = self.u_e[:, keep]
        if self.gains is not None:
            self.gains = self.gains[:, keep]

    def fly(self, x0, u_in0, n_steps, sample_steps, progress):
        n, h = self.n, self.h
        nan = np.full(n, np.nan)
        out = {
            "exit_time": nan.copy(), "exit_reason": np.zeros(n, dtype=np.int8),
            "frozen": np.full((n, 9), np.nan), "last_sample": np.full(n, -1, dtype=np.int64),
            "high": np.full((3, n), np.nan), "low": np.full((3, n), np.nan),
            "samples": np.full((9, n, sample_steps.size), np.nan) if sample_steps.size else None,
            "times": sample_steps * h,
        }
        x = np.ascontiguousarray(x0.T)  # (6, n)
        live = None  # all runs; else the indices of the live runs
        k1 = np.empty_like(x)
        dphr, dth = self.controls(np.ascontiguousarray(u_in0.T), x)
        with np.errstate(all="ignore"):
            nz = _derivative(self.coeffs, x, dphr, dth, k1)
        track_dphr = self.gains is not None or self.signal is not None
        tracks = _Extremes(self.signals(x, nz, dphr, track_dphr))

        # Runs that start outside the domain end at t = 0.
        reason0 = _violated(x)
        if reason0.any():
            keep = reason0 == 0
            idx = np.flatnonzero(~keep)
            out["exit_time"][idx] = 0.0
            out["exit_reason"][idx] = reason0[idx]
            out["frozen"][idx] = np.column_stack([x[:, idx].T, dphr[idx], dth[idx], nz[idx]])
            self._retire(out, tracks, idx, live=None)
            live = np.flatnonzero(keep)
            x, k1 = x[:, keep], k1[:, keep]
            self._take(keep)
            tracks.take(keep)
        sample_index = 0
        if sample_steps.size and sample_steps[0] == 0:
            self._store(out, 0, live, x, dphr if live is None else dphr[live], dth if live is None else dth[live],
                        nz if live is None else nz[live])
            sample_index = 1

        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n_steps, unit="step", file=sys.stderr, leave=False, mininterval=0.5,
                       desc=f"RK4, {n} runs")
        chunk = max(1, n_steps // 200)
        k2, k3, k4, xs = np.empty_like(x), np.empty_like(x), np.empty_like(x), np.empty_like(x)
        with np.errstate(all="ignore"):
            for step in range(n_steps):
                if x.shape[1] == 0:
                    break
                t = step * h
                u_half = self.inputs(t + 0.5 * h, live)
                u_end = self.inputs(t + h, live)
                np.multiply(k1, 0.5 * h, out=xs)
                xs += x
                _derivative(self.coeffs, xs, *self.controls(u_half, xs), k2)
                np.multiply(k2, 0.5 * h, out=xs)
                xs += x
                _derivative(self.coeffs, xs, *self.controls(u_half, xs), k3)
                np.multiply(k3, h, out=xs)
                xs += x
                _derivative(self.coeffs, xs, *self.controls(u_end, xs), k4)
                k2 += k3
                k2 *= 2.0
                k2 += k1
                k2 += k4
                x_new = x + (h / 6.0) * k2
                dphr, dth = self.controls(u_end, x_new)
                k1_new = np.empty_like(x)
                nz = _derivative(self.coeffs, x_new, dphr, dth, k1_new)

                reason = _violated(x_new)
                if reason.any():
                    keep = reason == 0
                    idx = np.flatnonzero(~keep)
                    self._exit(out, tracks, idx, live, t, x[:, idx], k1[:, idx], x_new[:, idx], k1_new[:, idx])
                    live = np.flatnonzero(keep) if live is None else live[keep]
                    x_new, k1_new, dphr, dth, nz = x_new[:, keep], k1_new[:, keep], dphr[keep], dth[keep], nz[keep]
                    self._take(keep)
                    tracks.take(keep)
                    k2, k3, k4, xs = np.empty_like(x_new), np.empty_like(x_new), np.empty_like(x_new), \
                        np.empty_like(x_new)
                tracks.update(self.signals(x_new, nz, dphr, track_dphr))
                x, k1 = x_new, k1_new
                if sample_index < sample_steps.size and sample_steps[sample_index] == step + 1:
                    self._store(out, sample_index, live, x, dphr, dth, nz)
                    sample_index += 1
                if bar is not None and (step + 1) % chunk == 0:
                    bar.update(chunk)
        if bar is not None:
            bar.close()
        if x.shape[1]:
            rest = np.arange(n) if live is None else live
            tracks.finish()
            m = tracks.high.shape[0]
            out["high"][:m, rest], out["low"][:m, rest] = tracks.high, tracks.low
        return out

    def _store(self, out, s, live, x, dphr, dth, nz):
        samples = out["samples"]
        rows = slice(None) if live is None else live
        for j in range(6):
            samples[j, rows, s] = x[j]
        samples[6, rows, s] = dphr
        samples[7, rows, s] = dth
        samples[8, rows, s] = nz
        out["last_sample"][rows] = s

    def signals(self, x, nz, dphr, track_dphr):
        """The tracked signals (m, n_live): Δα, n_z and, with feedback or input, Δδ_PHR."""
        rows = [x[3] - self.alpha_e, nz]
        if track_dphr:
            rows.append(dphr - self.dphr_e)
        return np.stack(rows)

    def _retire(self, out, tracks, idx, live):
        """Move the extremes of the runs ``idx`` (positions among the live runs) to ``out``."""
        runs = idx if live is None else live[idx]
        m = tracks.high.shape[0]
        out["high"][:m, runs], out["low"][:m, runs] = tracks.high[:, idx], tracks.low[:, idx]

    def _exit(self, out, tracks, idx, live, t, xa, fa, xb, fb):
        """Locate, freeze and record the runs ``idx`` (positions among the live runs) that left during [t, t + h]."""
        h = self.h
        finite = np.isfinite(xb).all(axis=0)
        smooth = finite & np.isfinite(fa).all(axis=0) & np.isfinite(fb).all(axis=0)
        tau, why = _crossing(xa, fa * h, xb, fb * h, finite, smooth)
        why = np.where(finite, why, _NON_FINITE)
        tau = np.where(finite, tau, 0.0)
        with np.errstate(all="ignore"):
            frozen = np.where(finite, _hermite(xa, fa * h, xb, fb * h, tau, smooth), xa)
        runs = idx if live is None else live[idx]
        # Controls and load factor at the frozen states (inputs at the exit instants).
        sub = self.coeffs.take(idx)
        if self.signal is None:
            u_in = self.u_e[:, idx]
        else:
            u_in = np.empty((2, idx.size))
            for k, (tk, r) in enumerate(zip(t + tau * h, runs)):
                u_in[:, k] = _input_values(self.signal, float(tk), self.n)[r]
        if self.gains is None:
            dphr, dth = u_in[0], u_in[1]
        else:
            dphr = u_in[0] - np.einsum("ij,ij->j", self.gains[:, idx], frozen[2:6] - self.x4e[:, idx])
            dth = u_in[1]
        nz = _derivative(sub, frozen, dphr, dth, np.empty_like(frozen))
        out["exit_time"][runs] = t + tau * h
        out["exit_reason"][runs] = why
        out["frozen"][runs] = np.column_stack([frozen.T, dphr, dth, nz])
        values = np.stack([frozen[3] - self.alpha_e[idx], nz, dphr - self.dphr_e[idx]])[:tracks.high.shape[0]]
        tracks.include(idx, values)
        self._retire(out, tracks, idx, live)


def _violated(x: np.ndarray) -> np.ndarray:
    """The first limit (reason code 1–4 of EXIT_REASONS) violated by each run of x (6, n); 0 if none."""
    h, va, alpha = x[1], x[2], x[3]
    reason = np.zeros(x.shape[1], dtype=np.int8)
    bad_alt = (h < ALTITUDE_MIN - ALTITUDE_MARGIN) | (h > ALTITUDE_MAX + ALTITUDE_MARGIN)
    bad_alpha = (alpha < ALPHA_MIN - ALPHA_MARGIN) | (alpha > ALPHA_MAX + ALPHA_MARGIN)
    bad_va = va <= AIRSPEED_MIN
    finite = np.isfinite(x[1:].sum(axis=0))
    if bad_alt.any() or bad_alpha.any() or bad_va.any() or not finite.all():
        reason[bad_alt] = 3
        reason[bad_alpha] = 2
        reason[bad_va] = 1
        reason[~finite] = _NON_FINITE
    return reason


def _hermite(xa, da, xb, db, tau, smooth):
    """Cubic Hermite interpolant on a step at fraction ``tau`` (linear where not ``smooth``)."""
    t2, t3 = tau * tau, tau * tau * tau
    h00, h10, h01, h11 = 2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + tau, -2 * t3 + 3 * t2, t3 - t2
    cubic = h00 * xa + h10 * da + h01 * xb + h11 * db
    linear = (1 - tau) * xa + tau * xb
    return np.where(smooth, cubic, linear)


def _crossing(xa, da, xb, db, finite, smooth):
    """First fraction τ in (0, 1] of the step where an event function reaches 0, and its reason.

    ``da``, ``db`` are h times the derivatives at the ends. Bisection on the cubic Hermite
    interpolant of each event function (linear in x; the chord where ``smooth`` is False),
    after a scan for the first sign change.
    """
    n = xa.shape[1]
    best = np.full(n, np.inf)
    why = np.zeros(n, dtype=np.int8)
    grid = np.linspace(0.0, 1.0, 33)
    for j, sign, offset, code in _EVENTS:
        def g(tau, j=j, sign=sign, offset=offset):
            return sign * _hermite(xa[j], da[j], xb[j], db[j], tau, smooth) + offset

        end = sign * xb[j] + offset
        hit = (end <= 0) if code == 1 else (end < 0)
        hit &= finite
        if not hit.any():
            continue
        values = g(grid[:, None] * np.ones(n))  # (33, n)
        below = values <= 0
        below[0] = False
        first = np.where(below.any(axis=0), below.argmax(axis=0), grid.size - 1)
        lo, hi = grid[np.maximum(first - 1, 0)], grid[first]
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            neg = g(mid) <= 0
            hi = np.where(neg, mid, hi)
            lo = np.where(neg, lo, mid)
        tau = np.where(hit, hi, np.inf)
        better = tau < best
        best = np.where(better, tau, best)
        why = np.where(better, code, why)
    return np.where(np.isfinite(best), best, 1.0), why


def _result(tr, cfg, state_e, control_e, gains, out, h, n_steps, store_every, sample_steps, has_input):
    n = state_e.shape[0]
    exit_reason = out["exit_reason"]
    left = exit_reason > 0
    high, low = out["high"], out["low"]
    if not has_input and gains is None:
        high[2], low[2] = 0.0, 0.0
    data_vars = {}
    coords = {"run": ("run", np.arange(n), {"long_name": "run index"}),
              "gain": ("gain", list(GAIN_NAMES), {"long_name": "PHR feedback gain on [V_a, alpha, theta, q]"})}
    samples = out["samples"]
    if samples is not None:
        coords["time"] = ("time", out["times"], {"units": "s", "long_name": "time"})
        frozen = out["frozen"]
        after = np.arange(sample_steps.size)[None, :] > out["last_sample"][:, None]
        rows = np.flatnonzero(left)
        names = ("x_G", "h_G", "V_a", "alpha", "theta", "q", "dphr", "dth", "n_z")
        for j, name in enumerate(names):
            values = samples[j]
            if rows.size:
                values[rows] = np.where(after[rows], frozen[rows, j][:, None], values[rows])
            data_vars[name] = values
        data_vars["gamma"] = data_vars["theta"] - data_vars["alpha"]
        data_vars = {name: (("run", "time"), data_vars[name], {"units": UNITS[name], "long_name": LONG_NAMES[name]})
                     for name in VARIABLES}
    summary = {
        "peak_alpha_excursion": np.fmax(np.abs(high[0]), np.abs(low[0])),
        "peak_load_factor": high[1],
        "min_load_factor": low[1],
        "peak_dphr_excursion": np.fmax(np.abs(high[2]), np.abs(low[2])),
        "left_domain": left,
        "exit_time": out["exit_time"],
        "exit_reason": np.array(EXIT_REASONS, dtype=object)[exit_reason].astype(str),
    }
    for name, value in summary.items():
        data_vars[name] = ("run", value, {"units": SUMMARY_UNITS[name], "long_name": SUMMARY_LONG_NAMES[name]})
    status = np.broadcast_to(np.atleast_1d(np.asarray(tr.status)), (n,))
    per_run = {
        "trim_status": (status.astype(str), "1", "trim status"),
        "trim_altitude": (state_e[:, 1], "m", "trim altitude h_G"),
        "trim_va": (state_e[:, 2], "m/s", "trim true airspeed V_a"),
        "trim_alpha": (state_e[:, 3], "rad", "trim angle of attack alpha_e"),
        "trim_dphr": (control_e[:, 0], "rad", "trim PHR deflection dphr_e"),
        "trim_dth": (control_e[:, 1], "1", "trim throttle dth_e"),
        "static_margin": (np.broadcast_to(cfg.static_margin, (n,)), "1", "static margin m_s flown, eq. (78)"),
        "mass_coeff": (np.broadcast_to(cfg.mass_coeff, (n,)), "1", "mass coefficient k_m flown, eq. (8)"),
        "mass": (np.broadcast_to(cfg.mass, (n,)), "kg", "mass m flown, eq. (8)"),
    }
    for name, (value, unit, long_name) in per_run.items():
        data_vars[name] = ("run", np.array(value), {"units": unit, "long_name": long_name})
    k = np.zeros((n, 4)) if gains is None else np.array(gains)
    data_vars["feedback_gain"] = (("run", "gain"), k, {"units": ", ".join(GAIN_UNITS),
                                                        "long_name": "PHR feedback gains K, dphr = u1 - K (x4 - x4e)"})
    name = getattr(tr.aircraft, "name", "") or ""
    attrs = {
        "aircraft": name,
        "model": "non-linear, eq. (3)",
        "method": "classical Runge-Kutta 4, fixed step, vectorised over the runs",
        "dt": h,
        "n_steps": n_steps,
        "duration": n_steps * h,
        "store_every": store_every,
        "input": "input(t)" if has_input else "held at trim",
        "feedback": "none" if gains is None else "PHR state feedback",
        "runs_left_domain": int(left.sum()),
    }
    return BatchSimulationResult(data=xr.Dataset(data_vars, coords=coords, attrs=attrs), dt=h, n_steps=n_steps,
                                 store_every=store_every)


# --------------------------------------------------------------------------------------------
# Batched pole placement


def acker_batch(a, b, poles) -> np.ndarray:
    """Single-input pole placement by Ackermann's formula, batched: K with eig(A − b K) = poles.

    K = e_nᵀ C⁻¹ φ(A), C = [b, A b, …, A^(n−1) b] the controllability matrix and φ the
    polynomial whose roots are ``poles``, evaluated by Horner's scheme; one batched
    :func:`numpy.linalg.solve` for all points.

    Parameters
    ----------
    a : array_like, shape (..., n, n)
        State matrices.
    b : array_like, shape (..., n) or (..., n, 1)
        Input columns.
    poles : array_like, complex, shape (..., n)
        Target poles, closed under conjugation.

    Returns
    -------
    ndarray, shape (..., n)
        Real gains; NaN rows where (A, b) is not controllable (C singular).

    Raises
    ------
    InputError
        For shapes that do not match or poles that are not closed under conjugation.

    Examples
    --------
    >>> a = np.array([[0.0, 1.0], [2.0, -1.0]]); b = np.array([0.0, 1.0])
    >>> k = acker_batch(a, b, [-1 + 1j, -1 - 1j])
    >>> k, np.sort_complex(np.linalg.eigvals(a - np.outer(b, k)))
    (array([4., 1.]), array([-1.-1.j, -1.+1.j]))
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    p = np.asarray(poles, dtype=complex)
    if a.ndim < 2 or a.shape[-1] != a.shape[-2]:
        raise InputError(f"a must have shape (..., n, n), got {a.shape}")
    size = a.shape[-1]
    if b.shape[-2:] == (size, 1):
        b = b[..., 0]
    if b.shape[-1:] != (size,) or p.shape[-1:] != (size,):
        raise InputError(f"b must have shape (..., {size}) or (..., {size}, 1) and poles (..., {size}); "
                         f"got {b.shape} and {p.shape}")
    batch = np.broadcast_shapes(a.shape[:-2], b.shape[:-1], p.shape[:-1])
    a = np.broadcast_to(a, batch + (size, size))
    b = np.broadcast_to(b, batch + (size,))
    p = np.broadcast_to(p, batch + (size,))
    # Characteristic polynomial of the targets: s^n + c_1 s^(n-1) + ... + c_n.
    coeff = np.zeros(batch + (size + 1,), dtype=complex)
    coeff[..., 0] = 1.0
    for i in range(size):
        coeff[..., 1:] = coeff[..., 1:] - p[..., i, None] * coeff[..., :-1]
    scale = np.maximum(1.0, np.abs(coeff).max(axis=-1))
    if np.any(np.abs(coeff.imag) > 1e-9 * scale[..., None]):
        raise InputError("poles are not closed under conjugation: a real gain needs conjugate pairs")
    c = coeff.real
    cols = [b]
    for _ in range(size - 1):
        cols.append(np.einsum("...ij,...j->...i", a, cols[-1]))
    ctrb = np.stack(cols, axis=-1)
    eye = np.eye(size)
    phi = np.broadcast_to(eye, a.shape).copy()
    for k in range(1, size + 1):
        phi = a @ phi + c[..., k, None, None] * eye
    det = np.linalg.det(ctrb)
    singular = ~np.isfinite(det) | (det == 0) | ~np.isfinite(ctrb).all(axis=(-2, -1))
    safe = np.where(singular[..., None, None], eye, ctrb)
    e_n = np.zeros(batch + (size, 1))
    e_n[..., -1, 0] = 1.0
    y = np.linalg.solve(np.swapaxes(safe, -1, -2), e_n)[..., 0]  # yᵀ = e_nᵀ C⁻¹
    k = np.einsum("...i,...ij->...j", y, phi)
    return np.where(singular[..., None], np.nan, k)


def _sorted_eigs(e: np.ndarray) -> np.ndarray:
    order = np.lexsort((e.imag, np.abs(e)), axis=-1)
    return np.take_along_axis(e, order, axis=-1)


@dataclass(frozen=True)
class BatchFeedbackDesign:
    """PHR feedback designed at every point of a batch by :func:`design_phr_feedback_batch`.

    Attributes
    ----------
    K : ndarray, shape (..., 4)
        Gains [k_Va (rad s/m), k_α, k_θ (rad/rad), k_q (rad s/rad)]; NaN where not designed.
    designed : ndarray of bool, shape (...)
        The design succeeded (targets reachable, placement within tolerance).
    target_poles, closed_loop_eigenvalues, open_loop_eigenvalues : ndarray, complex, shape (..., 4)
        Sorted by modulus then imaginary part (phugoid first), s⁻¹; NaN where not available.
    sp_wn, ph_wn, ph_zeta : ndarray, shape (...)
        Target ω_sp (rad/s), ω_ph (rad/s), ζ_ph; ζ_sp is ``sp_zeta``.
    sp_zeta : float
    placement_error : ndarray, shape (...)
        max |closed-loop eigenvalue − target|, s⁻¹.
    reason : ndarray of str, shape (...)
        Empty where designed, else why not.
    category : str
    """

    K: np.ndarray
    designed: np.ndarray
    target_poles: np.ndarray
    closed_loop_eigenvalues: np.ndarray
    open_loop_eigenvalues: np.ndarray
    sp_wn: np.ndarray
    sp_zeta: float
    ph_wn: np.ndarray
    ph_zeta: np.ndarray
    placement_error: np.ndarray
    reason: np.ndarray
    category: str

    @property
    def n_designed(self) -> int:
        """Number of successful designs."""
        return int(np.sum(self.designed))


def _pole_pairs(wn, zeta):
    """Roots of s² + 2ζω s + ω² (..., 2), complex for ζ < 1, real for ζ > 1."""
    wn = np.asarray(wn, dtype=float)
    zeta = np.broadcast_to(np.asarray(zeta, dtype=float), wn.shape)
    under = zeta < 1.0
    root = np.sqrt(np.abs(1.0 - zeta * zeta)) * wn
    re = -zeta * wn
    first = np.where(under, re + 1j * root, re + root + 0j)
    second = np.where(under, re - 1j * root, re - root + 0j)
    return np.stack([first, second], axis=-1)


def design_phr_feedback_batch(trim_result: TrimResult, *, category: str = DEFAULT_CATEGORY, sp_zeta: float = SP_ZETA,
                              ph_zeta_min: float = PH_ZETA_MIN, cap_margin: float = CAP_MARGIN,
                              wn_margin: float = WN_MARGIN) -> BatchFeedbackDesign:
    """The PHR feedback of :func:`flightdyn.qualities.control_design.design_phr_feedback` at every trim of a batch.

    The same Level 1 target rule (:mod:`flightdyn.qualities.control_design`: ω_sp kept when Level 1, else
    the CAP moved inside the band by ``cap_margin``; ζ_sp = ``sp_zeta``; ω_ph kept and ζ_ph
    clipped to [``ph_zeta_min``, 0.9]; ω_ph <= ω_sp / 2), evaluated with numpy over the batch,
    and the gains by :func:`acker_batch` on (A4, B4[:, :1]); each placement is checked on
    eig(A4 − b K). A point fails, with its ``reason``, instead of raising.

    Parameters
    ----------
    trim_result : TrimResult
        A batch (any shape) or one point; points without an equilibrium are not designed.
    category : {"A", "B", "C"}, optional
        MIL-F-8785C flight-phase category; default B.
    sp_zeta, ph_zeta_min, cap_margin, wn_margin : float, optional
        Options of the target rule, see :func:`flightdyn.qualities.control_design.level1_targets`.

    Returns
    -------
    BatchFeedbackDesign
        Arrays of the batch shape.

    Raises
    ------
    InputError
        For bad options or input.

    References
    ----------
    Seed 000 §6, session 3, Q5; SPEC decisions 10, 11; MIL-F-8785C §3.2.1.2, §3.2.2.1.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=[0.2, 0.4], mass_coeff=0.5)
    >>> d = design_phr_feedback_batch(tr)
    >>> d.designed.tolist(), d.K.shape
    ([True, True], (2, 4))
    """
    if not isinstance(trim_result, TrimResult):
        raise InputError(f"trim_result must be a TrimResult from flightdyn.analysis.trim(), got {type(trim_result).__name__}")
    cat = check_category(category)
    sp_zeta, ph_zeta_min, cap_margin, wn_margin = _check_options(cat, sp_zeta, ph_zeta_min, cap_margin, wn_margin)
    shape = _trim_shape(trim_result)
    n = int(np.prod(shape, dtype=int))
    state = np.asarray(trim_result.state, dtype=float).reshape(n, 6)
    control = np.asarray(trim_result.control, dtype=float).reshape(n, 2)
    cfg = _flat_configuration(trim_result.configuration, shape)
    status = np.atleast_1d(np.asarray(trim_result.status)).reshape(n)
    with np.errstate(all="ignore"):
        a, bmat = jacobians(state, control, cfg)
    idx = list(IDX4)
    a4 = a[:, idx, :][:, :, idx]
    b1 = bmat[:, idx, 0]
    good = np.isin(status, EQUILIBRIUM_STATUSES) & np.isfinite(a4).all(axis=(-2, -1)) & np.isfinite(b1).all(axis=-1)
    reason = np.where(good, "", "no equilibrium").astype(object)
    nan4 = np.full((n, 4), np.nan + 0j)
    eig_ol, poles, eig_cl = nan4.copy(), nan4.copy(), nan4.copy()
    gains = np.full((n, 4), np.nan)
    sp_wn, ph_wn, ph_zeta, err = (np.full(n, np.nan) for _ in range(4))
    if good.any():
        g = np.flatnonzero(good)
        va = state[g, 2]
        n_alpha = np.atleast_1d(n_per_alpha(va=va, altitude=state[g, 1], wing_area=cfg.wing_area[g],
                                            mass=cfg.mass[g], cl_alpha=cfg.cl_alpha[g]))
        ol = _sorted_eigs(np.linalg.eigvals(a4[g]))
        md = modes_from_eigenvalues(ol)
        # Short period (control_design._rule_sp).
        band = MIL_F_8785C_CLASS_III[cat]["sp_frequency"][0]
        wn0 = equivalent_second_order(md.short_period.pair)[0]
        cap0 = wn0 * wn0 / n_alpha
        keep = (band.cap_low <= cap0) & (cap0 <= band.cap_high) & (wn0 >= band.wn_min)
        cap_t = np.minimum(np.maximum(cap0, band.cap_low * cap_margin), band.cap_high / cap_margin)
        moved = np.maximum(np.sqrt(cap_t * n_alpha), band.wn_min * wn_margin if band.wn_min > 0 else 0.0)
        cap_new = moved * moved / n_alpha
        sp_fail = ~keep & ~((band.cap_low <= cap_new) & (cap_new <= band.cap_high))
        sp = np.where(keep, wn0, moved)
        # Phugoid (control_design._rule_ph).
        pair = md.phugoid.pair
        product = (pair[:, 0] * pair[:, 1]).real
        pos = product > 0
        safe_pair = np.where(pos[:, None], pair, np.array([-1.0 + 1.0j, -1.0 - 1.0j]))
        zeta0 = np.where(pos, equivalent_second_order(safe_pair)[1], -np.inf)
        ph = np.where(pos, np.sqrt(np.where(pos, product, 1.0)), np.sqrt(2.0) * G0 / va)
        phz = np.minimum(np.maximum(zeta0, ph_zeta_min), PH_ZETA_MAX)
        ratio_fail = ph > MAX_FREQUENCY_RATIO * sp
        target = _sorted_eigs(np.concatenate([_pole_pairs(ph, phz), _pole_pairs(sp, sp_zeta)], axis=-1))
        k = acker_batch(a4[g], b1[g], target)
        closed = _sorted_eigs(np.linalg.eigvals(a4[g] - b1[g][:, :, None] * np.nan_to_num(k)[:, None, :]))
        miss = np.abs(closed - target).max(axis=-1)
        place_fail = ~np.isfinite(k).all(axis=-1) | ~(miss <= PLACEMENT_TOL * np.maximum(1.0, np.abs(target).max(-1)))
        why = np.where(sp_fail, f"no Level 1 short-period frequency in category {cat}",
                       np.where(ratio_fail, "phugoid target not below half the short-period target",
                                np.where(place_fail, "placement failed ((A4, b) not controllable or ill-conditioned)",
                                         "")))
        ok = why == ""
        reason[g] = why
        eig_ol[g], poles[g], eig_cl[g] = ol, target, np.where(ok[:, None], closed, np.nan)
        gains[g] = np.where(ok[:, None], k, np.nan)
        sp_wn[g], ph_wn[g], ph_zeta[g], err[g] = sp, ph, phz, miss
    designed = reason == ""

    def back(arr, tail=()):
        return arr.reshape(shape + tail)

    return BatchFeedbackDesign(K=back(gains, (4,)), designed=back(designed), target_poles=back(poles, (4,)),
                               closed_loop_eigenvalues=back(eig_cl, (4,)), open_loop_eigenvalues=back(eig_ol, (4,)),
                               sp_wn=back(sp_wn), sp_zeta=float(sp_zeta), ph_wn=back(ph_wn), ph_zeta=back(ph_zeta),
                               placement_error=back(err), reason=back(reason.astype(str)), category=cat)


__all__ = [
    "BatchFeedbackDesign",
    "BatchSimulationResult",
    "EXIT_REASONS",
    "STEP_RULE",
    "acker_batch",
    "choose_step",
    "concat_trims",
    "design_phr_feedback_batch",
    "select_trims",
    "simulate_batch",
]
