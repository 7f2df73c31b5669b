"""The PHR feedback flown on the non-linear model with the stabiliser's travel and rate limits.

SPEC decision 6 keeps the PHR unlimited everywhere else in flightdyn (the seed gives no limits).
This module is the check the seed does not ask for: the same law δ_PHR = δ_PHRe − K (x4 − x4e)
(SPEC decision 11), its command clipped to the stabiliser's travel, moved by a first-order servo
whose speed is clipped to the stabiliser's rate:

    δ_c = clip(δ_PHRe − K (x4 − x4e), δ_min, δ_max)
    dδ/dt = clip((δ_c − δ) / τ, −ṙ, +ṙ)

The servo time constant τ = 0.05 s is ten times faster than the fastest short period of the seed
grid, so that, unsaturated, the loop is the ideal law to within a few per cent of phase. A point
saturates in travel when δ_c was clipped at least once, in rate when the servo speed was.

Limits used (:data:`A320_THS_LIMITS`): the A320's trimmable horizontal stabiliser, 13.5° nose up
to 4° nose down, 0.3°/s in the clean configuration (A318/A319/A320/A321 FCOM, DSC-27-10 and
DSC-27-20, as quoted on Aviation Stack Exchange, question 112385). The seed's convention:
a negative δ_PHR is nose up, so the travel is [−13.5°, +4°].

The integration is a fixed-step classical RK4 over all runs at once, state (n_runs, 7) =
[x_G, h_G, V_a, α, θ, q, δ_PHR]; a run that leaves the model's domain (V_a <= 0, α outside
[−30°, 60°], h_G outside [0, 11 000] m) or becomes non-finite is frozen and flagged.

References
----------
Seed 000 eq. (3), §6 Q5; SPEC decisions 6, 7, 11.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.core.constants import ALTITUDE_MAX, ALTITUDE_MIN
from flightdyn.model.dynamics import IDX4, state_derivative
from flightdyn.core.errors import InputError


@dataclass(frozen=True)
class PhrLimits:
    """Travel (rad), rate (rad/s) and servo time constant (s) of the stabiliser, with their source."""

    travel_min: float
    travel_max: float
    rate_max: float
    servo_time_constant: float
    source: str

    def describe(self, lang: str = "en") -> str:
        """One line: the limits in degrees and their source."""
        lo, hi, r = np.rad2deg(self.travel_min), np.rad2deg(self.travel_max), np.rad2deg(self.rate_max)
        tau = self.servo_time_constant
        if lang == "fr":
            travel = f"débattement [{lo:.1f}° ; {hi:+.1f}°]" if np.isfinite(lo) else "débattement non limité"
            return f"{travel}, vitesse {r:.1f}°/s, servo τ = {tau:g} s ({self.source})"
        travel = f"travel [{lo:.1f}°, {hi:+.1f}°]" if np.isfinite(lo) else "travel not limited"
        return f"{travel}, rate {r:.1f}°/s, servo τ = {tau:g} s ({self.source})"


#: The A320 THS: 13.5° nose up (−) to 4° nose down (+), 0.3°/s clean (FCOM DSC-27-10, DSC-27-20).
A320_THS_LIMITS = PhrLimits(travel_min=float(np.deg2rad(-13.5)), travel_max=float(np.deg2rad(4.0)),
                            rate_max=float(np.deg2rad(0.3)), servo_time_constant=0.05,
                            source="A320 FCOM DSC-27-10/27-20 via aviation.stackexchange.com q. 112385")
#: The same rate limit with the travel lifted: for trims whose δ_PHRe is already outside the THS travel.
A320_THS_RATE_ONLY = PhrLimits(travel_min=-np.inf, travel_max=np.inf, rate_max=A320_THS_LIMITS.rate_max,
                               servo_time_constant=A320_THS_LIMITS.servo_time_constant,
                               source=A320_THS_LIMITS.source + ", travel lifted")

_ALPHA_RANGE = (np.deg2rad(-30.0), np.deg2rad(60.0))


@dataclass(frozen=True)
class LimitedRuns:
    """Runs of :func:`simulate_phr_limited`; arrays have the leading shape (n_runs,).

    Attributes
    ----------
    time : ndarray, shape (n_t,)
        Stored times, s.
    states : ndarray, shape (n_t, n_runs, 6)
        x = [x_G, h_G, V_a, α, θ, q] (SI).
    dphr : ndarray, shape (n_t, n_runs)
        Actual PHR deflection, rad.
    trim_outside_travel : ndarray of bool
        δ_PHRe itself is outside the travel: the run is not flown (states NaN).
    travel_saturated, rate_saturated : ndarray of bool
        The command was clipped / the servo speed was, at least once.
    time_at_rate_limit : ndarray
        Time spent with the servo speed at its limit, s.
    left_domain : ndarray of bool
    final_ratio : ndarray
        max over V_a, α, θ of |x(t_end) − x_e| / max_t |x(t) − x_e|: how much of the response is left.
    limits : PhrLimits
    """

    time: np.ndarray
    states: np.ndarray
    dphr: np.ndarray
    trim_outside_travel: np.ndarray
    travel_saturated: np.ndarray
    rate_saturated: np.ndarray
    time_at_rate_limit: np.ndarray
    left_domain: np.ndarray
    final_ratio: np.ndarray
    limits: PhrLimits

    @property
    def saturated(self) -> np.ndarray:
        """Travel or rate limit reached (or the trim itself outside the travel)."""
        return self.trim_outside_travel | self.travel_saturated | self.rate_saturated


def _outside(x: np.ndarray) -> np.ndarray:
    return (~np.isfinite(x).all(axis=-1) | (x[:, 2] <= 0) | (x[:, 3] < _ALPHA_RANGE[0]) | (x[:, 3] > _ALPHA_RANGE[1])
            | (x[:, 1] < ALTITUDE_MIN) | (x[:, 1] > ALTITUDE_MAX))


def simulate_phr_limited(trim_result, *, feedback, initial_deviation, duration: float = 240.0, dt: float = 0.025,
                         limits: PhrLimits = A320_THS_LIMITS, store_every: int = 4) -> LimitedRuns:
    """Fly the PHR feedback with travel and rate limits on the non-linear model, many runs at once.

    Parameters
    ----------
    trim_result : TrimResult
        One point or a 1-d batch (n_runs,) with an equilibrium.
    feedback : array_like, shape (4,) or (n_runs, 4)
        K = [k_Va (rad s/m), k_α, k_θ, k_q (rad s)]; zeros: open loop (the PHR held at trim).
    initial_deviation : array_like, shape (6,) or (n_runs, 6)
        x(0) − x_e (SI), e.g. :func:`flightdyn.simulation.trajectory.wind_shear_deviation`.
    duration : float, optional
        s, in (0, 3600]. Default 240.
    dt : float, optional
        RK4 step, s, at most τ/2. Default 0.025.
    limits : PhrLimits, optional
        Default :data:`A320_THS_LIMITS`.
    store_every : int, optional
        Steps between stored samples. Default 4 (0.1 s).

    Returns
    -------
    LimitedRuns

    Raises
    ------
    InputError
        For a bad duration, step or shape.

    References
    ----------
    Seed 000 eq. (3), §6 Q5; SPEC decisions 6, 7, 11.

    Examples
    --------
    >>> import flightdyn as fd
    >>> from flightdyn.simulation.trajectory import wind_shear_deviation
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)
    >>> run = simulate_phr_limited(tr, feedback=[0.0] * 4, initial_deviation=wind_shear_deviation(tr), duration=1.0)
    >>> bool(run.rate_saturated[0]), bool(run.travel_saturated[0]), bool(run.trim_outside_travel[0])
    (False, False, False)
    """
    if not (0.0 < float(duration) <= 3600.0):
        raise InputError(f"duration = {duration!r} s is not allowed: give a value in (0, 3600]")
    if not (0.0 < float(dt) <= limits.servo_time_constant / 2):
        raise InputError(f"dt = {dt!r} s is not allowed: give a step in (0, {limits.servo_time_constant / 2:g}] s")
    x_e = np.asarray(trim_result.state, dtype=float).reshape(-1, 6)
    n = x_e.shape[0]
    u_e = np.asarray(trim_result.control, dtype=float).reshape(n, 2)
    cfg = trim_result.configuration.reshape((n,)) if n > 1 else trim_result.configuration
    k = np.broadcast_to(np.asarray(feedback, dtype=float), (n, 4))
    dev = np.broadcast_to(np.asarray(initial_deviation, dtype=float), (n, 6))
    if not (np.isfinite(k).all() and np.isfinite(dev).all() and np.isfinite(x_e).all()):
        raise InputError("feedback, initial_deviation and the trims must be finite (no point without equilibrium)")
    idx = np.array(IDX4)
    lo, hi, rate, tau = limits.travel_min, limits.travel_max, limits.rate_max, limits.servo_time_constant
    outside_trim = (u_e[:, 0] < lo) | (u_e[:, 0] > hi)

    def command(y):
        return np.clip(u_e[:, 0] - np.einsum("ij,ij->i", k, y[:, idx] - x_e[:, idx]), lo, hi)

    def rhs(y):
        x, d = y[:, :6], y[:, 6]
        u = np.stack([d, u_e[:, 1]], axis=-1)
        speed = np.clip((command(y) - d) / tau, -rate, rate)
        return np.concatenate([state_derivative(x, u, cfg).reshape(n, 6), speed[:, None]], axis=-1)

    y = np.concatenate([x_e + dev, u_e[:, :1]], axis=-1)
    y[outside_trim] = np.nan
    live = ~outside_trim
    n_steps = int(np.ceil(duration / dt - 1e-9))
    h = duration / n_steps
    travel = np.zeros(n, dtype=bool)
    rate_sat = np.zeros(n, dtype=bool)
    rate_time = np.zeros(n)
    left = np.zeros(n, dtype=bool)
    times, stored = [0.0], [y.copy()]
    with np.errstate(invalid="ignore", over="ignore"):
        for step in range(1, n_steps + 1):
            raw = u_e[:, 0] - np.einsum("ij,ij->i", k, y[:, idx] - x_e[:, idx])
            travel |= live & ((raw < lo) | (raw > hi))
            at_rate = live & (np.abs(command(y) - y[:, 6]) / tau > rate * (1 + 1e-9))
            rate_sat |= at_rate
            rate_time += np.where(at_rate, h, 0.0)
            k1 = rhs(y)
            k2 = rhs(y + 0.5 * h * k1)
            k3 = rhs(y + 0.5 * h * k2)
            k4 = rhs(y + h * k3)
            new = y + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            out = live & _outside(new[:, :6])
            left |= out
            live &= ~out
            y = np.where(live[:, None], new, y)
            if step % store_every == 0 or step == n_steps:
                times.append(step * h)
                stored.append(y.copy())
    traj = np.stack(stored)
    dev_t = traj[:, :, 2:5] - x_e[None, :, 2:5]
    ratio = np.full(n, np.nan)
    flown = ~(outside_trim | left)
    if flown.any():
        d = np.abs(dev_t[:, flown])
        ratio[flown] = np.max(d[-1] / np.maximum(d.max(axis=0), 1e-300), axis=-1)
    return LimitedRuns(time=np.asarray(times), states=traj[:, :, :6], dphr=traj[:, :, 6],
                       trim_outside_travel=outside_trim, travel_saturated=travel, rate_saturated=rate_sat,
                       time_at_rate_limit=rate_time, left_domain=left, final_ratio=ratio, limits=limits)
