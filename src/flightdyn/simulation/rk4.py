"""The batched fixed-step integrator: classical RK4 compiled by numba, one run per ``prange`` step.

Nothing of the model is written here: the right-hand side is
:func:`flightdyn.model.equations.derivative` (eq. (3)), registered with numba by
:mod:`flightdyn.model.compiled` and compiled into the loop. Each run is integrated on its own
(``parallel=True``: the runs are shared between the cores), with no allocation per step:

1. one classical fourth-order Runge–Kutta step with the controls u = u_in − K (x4 − x4e) of each
   stage (the input at t_k + h/2 and t_k + h, given per step: :func:`fly`);
2. the limits of the model's domain (V_a <= 0, α outside [−30°, 60°], h_G outside [0, 11 000] m)
   checked at the end of the step; a run that crossed one is located inside the step on the cubic
   Hermite interpolant of the step (:func:`_crossing`), frozen there and not integrated any more; a
   run whose state becomes non-finite is frozen at its last finite state;
3. the running extremes of Δα, n_z and Δδ_PHR updated and refined on the cubic through four
   successive steps (:func:`_update`, :func:`_refine`);
4. the samples stored every ``store_every`` steps.

:func:`fly_limited` is the same RK4 with a saturating actuator: the PHR deflection a seventh state,
moved by a servo whose command is clipped to the stabiliser's travel and whose speed to its rate
(:func:`flightdyn.simulation.limited.simulate_phr_limited`).

The controls and the load factor at the frozen states need the input at the exit instants, which
compiled code cannot call: :class:`Integrator` evaluates them after the loop (:func:`exit_values`).
A Python input signal is evaluated on the time grid beforehand, per step and half step, in blocks
of steps (:data:`BLOCK_VALUES` values at most) between which the loop is resumed.

Importing this module imports numba (about 0.3 s) and loads or compiles the loop (cached on disk,
keyed on this file and on the model's sources: :func:`flightdyn.model.compiled.cache_keyed_on_model`).

References
----------
Seed 000, eq. (3); SPEC decisions 6, 7, 11.
"""

from __future__ import annotations

import sys
from collections.abc import Callable

import numba
import numpy as np

from flightdyn.core.constants import ALTITUDE_FLOOR, ALTITUDE_MAX, G0
from flightdyn.core.errors import InputError
from flightdyn.model import compiled
from flightdyn.model import equations as eq
from flightdyn.model.dynamics import IDX4
from flightdyn.simulation.trajectory import AIRSPEED_MIN, ALPHA_MARGIN, ALPHA_MAX, ALPHA_MIN, ALTITUDE_MARGIN

#: The sources the compiled code of this module is cached on (this file, the equations, the constants).
SOURCES = compiled.cache_keyed_on_model(__file__)

#: Event functions g(x) = sign x_j + offset (the run ends when g crosses 0), in the order of
#: the reasons 1..4 of EXIT_REASONS (alpha and altitude have a low and a high limit).
_EVENT_STATE = np.array([2, 3, 3, 1, 1])
_EVENT_SIGN = np.array([1.0, 1.0, -1.0, 1.0, -1.0])
_EVENT_OFFSET = np.array([-AIRSPEED_MIN, -(ALPHA_MIN - ALPHA_MARGIN), ALPHA_MAX + ALPHA_MARGIN,
                          -(ALTITUDE_FLOOR - ALTITUDE_MARGIN), ALTITUDE_MAX + ALTITUDE_MARGIN])
_EVENT_CODE = np.array([1, 2, 2, 3, 3])
_NON_FINITE = 4
_ALT_LOW, _ALT_HIGH = ALTITUDE_FLOOR - ALTITUDE_MARGIN, ALTITUDE_MAX + ALTITUDE_MARGIN
_ALPHA_LOW, _ALPHA_HIGH = ALPHA_MIN - ALPHA_MARGIN, ALPHA_MAX + ALPHA_MARGIN
#: Scan points of the crossing search on [0, 1], then bisection steps.
_SCAN, _BISECTIONS = 33, 60
#: Seconds of the first compile of :func:`fly` (with :func:`start`) and of :func:`fly_limited`, announced on
#: stderr when their cache is cold: 26 s and 10.5 s on a fresh clone with the 2 cores shared (load 3.7,
#: BENCHMARKS.md, issue 23), where the grid kernel's 7.8 s took 23 s: scaled to a quiet machine, rounded up.
COMPILE_SECONDS = {"fly": 10.0, "fly_limited": 5.0}
#: Most input values (steps x runs) evaluated beforehand per block of steps.
BLOCK_VALUES = 1 << 21

InputSignal = Callable[[float], np.ndarray]

_jit = numba.njit(cache=True, error_model="numpy")
#: The helpers of the step loop, inlined into it (no call, no reference counting per step).
_inline = numba.njit(cache=True, error_model="numpy", inline="always")


def input_values(signal: InputSignal, t: float, n_runs: int) -> np.ndarray:
    """The controls' deviations ``signal(t)`` for every run, shape (n_runs, 2), checked finite."""
    try:
        value = np.asarray(signal(t), dtype=float)
        return np.broadcast_to(value, (n_runs, 2))
    except (TypeError, ValueError) as exc:
        raise InputError(f"input(t = {t:g} s) must return [dphr (rad), dth (1)] of shape (2,) or ({n_runs}, 2): "
                         f"{exc}") from None


# --- one run --------------------------------------------------------------------------------------

@_inline
def _rhs(p, x, dphr, dth, out):
    """ẋ = f(x, u) of eq. (3) into ``out`` (6,)."""
    f = eq.derivative(x[1], x[2], x[3], x[4], x[5], dphr, dth, p, 0.0)
    for j in range(6):
        out[j] = f[j]


@_inline
def _rhs_nz(p, x, dphr, dth, out):
    """:func:`_rhs`, and returns n_z = (L + F sin α)/(m g) from α̇ of the same call."""
    _rhs(p, x, dphr, dth, out)
    return _nz(x, out)


@_inline
def _nz(x, f):
    """n_z = (L + F sin α)/(m g) at x from f(x): α̇ = q − (L + F sin α)/(m V_a) + g cos γ / V_a, ẋ_G = V_a cos γ (3)."""
    return (x[5] - f[3]) * x[2] / G0 + f[0] / x[2]


@_inline
def _f(p, x, dphr, dth):
    """f(x, u) of eq. (3) on a 6-tuple state, as a 6-tuple."""
    return eq.derivative(x[1], x[2], x[3], x[4], x[5], dphr, dth, p, 0.0)


@_inline
def _axpy(x, a, k):
    """x + a k on 6-tuples."""
    return (x[0] + a * k[0], x[1] + a * k[1], x[2] + a * k[2], x[3] + a * k[3], x[4] + a * k[4], x[5] + a * k[5])


@_inline
def _dphr_t(u0, g, x, e, has_gain):
    """:func:`_dphr` on 6-tuple states (g, e the 4-tuples of gains and trim)."""
    if not has_gain:
        return u0
    return u0 - (((g[0] * (x[2] - e[0]) + g[1] * (x[3] - e[1])) + g[2] * (x[4] - e[2])) + g[3] * (x[5] - e[3]))


@_inline
def _dphr(u0, gains, x, x4e, has_gain):
    """δ_PHR = u_1 − K (x4 − x4e), x4 = [V_a, α, θ, q] (SPEC decision 11)."""
    if not has_gain:
        return u0
    s = 0.0
    for j in range(4):
        s += gains[j] * (x[2 + j] - x4e[j])
    return u0 - s


@_inline
def _violated(x):
    """The first limit (reason code 1–4 of EXIT_REASONS) violated at x (6,); 0 if none."""
    if not np.isfinite(x[1] + x[2] + x[3] + x[4] + x[5]):
        return _NON_FINITE
    if x[2] <= AIRSPEED_MIN:
        return 1
    if x[3] < _ALPHA_LOW or x[3] > _ALPHA_HIGH:
        return 2
    if x[1] < _ALT_LOW or x[1] > _ALT_HIGH:
        return 3
    return 0


@_inline
def _hermite(xa, da, xb, db, tau, smooth):
    """Cubic Hermite interpolant of one component on a step at fraction ``tau`` (linear if not ``smooth``)."""
    if not smooth:
        return (1 - tau) * xa + tau * xb
    t2 = tau * tau
    t3 = t2 * tau
    return (2 * t3 - 3 * t2 + 1) * xa + (t3 - 2 * t2 + tau) * da + (-2 * t3 + 3 * t2) * xb + (t3 - t2) * db


@_jit
def _crossing(xa, da, xb, db, smooth):
    """First fraction τ in (0, 1] of the step where an event function reaches 0, and its reason.

    ``da``, ``db`` are h times the derivatives at the ends. Bisection on the cubic Hermite
    interpolant of each event function (linear in x; the chord where ``smooth`` is False),
    after a scan for the first sign change.
    """
    best, why = np.inf, 0
    for e in range(_EVENT_CODE.size):
        j, sign, offset, code = _EVENT_STATE[e], _EVENT_SIGN[e], _EVENT_OFFSET[e], _EVENT_CODE[e]
        end = sign * xb[j] + offset
        if not ((end <= 0) if code == 1 else (end < 0)):
            continue
        first = _SCAN - 1
        for k in range(1, _SCAN):
            if sign * _hermite(xa[j], da[j], xb[j], db[j], k / (_SCAN - 1.0), smooth) + offset <= 0:
                first = k
                break
        lo, hi = (first - 1) / (_SCAN - 1.0), first / (_SCAN - 1.0)
        for _ in range(_BISECTIONS):
            mid = 0.5 * (lo + hi)
            if sign * _hermite(xa[j], da[j], xb[j], db[j], mid, smooth) + offset <= 0:
                hi = mid
            else:
                lo = mid
        if hi < best:
            best, why = hi, code
    return (best if np.isfinite(best) else 1.0), why


@_inline
def _refine(fm, f0, f1, f2, lo, hi, check, high, low):
    """Fold in the extremes, for τ in [lo, hi], of the cubic p(τ) through (−1, fm), (0, f0), (1, f1), (2, f2)."""
    if check and not np.isfinite(fm + f0 + f1 + f2):
        return high, low
    b = -fm / 3.0 - f0 / 2.0 + f1 - f2 / 6.0
    c = 0.5 * (fm + f1) - f0
    d = (f2 - fm) / 6.0 + 0.5 * (f0 - f1)
    disc = c * c - 3.0 * b * d  # roots of p'(τ) = b + 2 c τ + 3 d τ²
    if not disc >= 0:
        return high, low
    root = np.sqrt(disc)
    qq = -(c + (root if c >= 0 else -root))
    for k in range(2):
        tau = qq / (3.0 * d) if k == 0 else b / qq
        if np.isfinite(tau) and lo <= tau <= hi:
            value = f0 + tau * (b + tau * (c + tau * d))
            high = max(high, value)
            low = min(low, value)
    return high, low


@_inline
def _update(hist, count, values, high, low, m):
    """Add the samples ``values`` (m,) to the running extremes; ``hist`` (m, 4) the last four; returns the count."""
    count += 1
    for j in range(m):
        v = values[j]
        if v > high[j]:
            high[j] = v
        if v < low[j]:
            low[j] = v
        if count <= 4:
            hist[j, count - 1] = v
        else:
            hist[j, 0], hist[j, 1], hist[j, 2], hist[j, 3] = hist[j, 1], hist[j, 2], hist[j, 3], v
        if count >= 4:
            fm, f0, f1, f2 = hist[j, 0], hist[j, 1], hist[j, 2], hist[j, 3]
            if count == 4:
                high[j], low[j] = _refine(fm, f0, f1, f2, -1.0, 0.0, True, high[j], low[j])
            d1, d2, d3 = f0 - fm, f1 - f0, f2 - f1
            turning = d1 * d2 <= 0 or d2 * d3 <= 0
            margin = abs(d1) + abs(d2) + abs(d3)
            near = max(f0, f1) + margin >= high[j] or min(f0, f1) - margin <= low[j]
            if turning and near:
                high[j], low[j] = _refine(fm, f0, f1, f2, 0.0, 1.0, False, high[j], low[j])
    return count


@_inline
def _signals(x, nz, dphr, alpha_e, dphr_e, out):
    out[0] = x[3] - alpha_e
    out[1] = nz
    out[2] = dphr - dphr_e


@_inline
def _store(samples, i, s, x, dphr, dth, nz):
    for j in range(6):
        samples[j, i, s] = x[j]
    samples[6, i, s] = dphr
    samples[7, i, s] = dth
    samples[8, i, s] = nz


@_jit
def _fly_run(i, s0, s1, h, final, P, X, K1, X4E, alpha_e, dphr_e, UE, GAINS, has_gain, uh, uend, has_signal, m,
             HIST, COUNT, HIGH, LOW, LIVE, EXIT_TIME, EXIT_REASON, FROZEN, SAMPLES, SAMPLE_STEPS, sample_pos,
             LAST_SAMPLE):
    """Steps s0 … s1 − 1 of run ``i`` (its rows of X, K1 = f(X), HIST, COUNT, HIGH, LOW updated in place).

    The loop keeps the state and the stages in tuples (registers) and works on private copies of the
    run's rows (no reference counting of the shared arrays per step: the threads would contend for it).
    """
    work = np.empty((7, 6))
    xa, fa, xb, fb, da, db, values = work[0], work[1], work[2], work[3], work[4], work[5], work[6]
    p = P[i].copy()
    hist = HIST[i].copy()
    high = HIGH[i].copy()
    low = LOW[i].copy()
    x = (X[i, 0], X[i, 1], X[i, 2], X[i, 3], X[i, 4], X[i, 5])
    k1 = (K1[i, 0], K1[i, 1], K1[i, 2], K1[i, 3], K1[i, 4], K1[i, 5])
    g = (GAINS[i, 0], GAINS[i, 1], GAINS[i, 2], GAINS[i, 3])
    e = (X4E[i, 0], X4E[i, 1], X4E[i, 2], X4E[i, 3])
    u_0, u_1 = UE[i, 0], UE[i, 1]
    hh, h6 = 0.5 * h, h / 6.0
    sp = sample_pos
    ns = SAMPLE_STEPS.size
    n_done = COUNT[i]
    alive = True
    for step in range(s0, s1):
        t = step * h
        if has_signal:
            uh0, uh1, ue0, ue1 = uh[step - s0, i, 0], uh[step - s0, i, 1], uend[step - s0, i, 0], uend[step - s0, i, 1]
        else:
            uh0, uh1, ue0, ue1 = u_0, u_1, u_0, u_1
        xs = _axpy(x, hh, k1)
        k2 = _f(p, xs, _dphr_t(uh0, g, xs, e, has_gain), uh1)
        xs = _axpy(x, hh, k2)
        k3 = _f(p, xs, _dphr_t(uh0, g, xs, e, has_gain), uh1)
        xs = _axpy(x, h, k3)
        k4 = _f(p, xs, _dphr_t(ue0, g, xs, e, has_gain), ue1)
        x_new = (x[0] + h6 * (((k2[0] + k3[0]) * 2.0 + k1[0]) + k4[0]),
                 x[1] + h6 * (((k2[1] + k3[1]) * 2.0 + k1[1]) + k4[1]),
                 x[2] + h6 * (((k2[2] + k3[2]) * 2.0 + k1[2]) + k4[2]),
                 x[3] + h6 * (((k2[3] + k3[3]) * 2.0 + k1[3]) + k4[3]),
                 x[4] + h6 * (((k2[4] + k3[4]) * 2.0 + k1[4]) + k4[4]),
                 x[5] + h6 * (((k2[5] + k3[5]) * 2.0 + k1[5]) + k4[5]))
        dphr = _dphr_t(ue0, g, x_new, e, has_gain)
        k1_new = _f(p, x_new, dphr, ue1)
        reason = _violated(x_new)
        if reason:
            for j in range(6):
                xa[j], fa[j], xb[j], fb[j] = x[j], k1[j], x_new[j], k1_new[j]
            _exit(i, t, h, reason, xa, fa, xb, fb, da, db, FROZEN, EXIT_TIME, EXIT_REASON)
            LIVE[i] = False
            alive = False
            break
        nz = _nz(x_new, k1_new)
        values[0], values[1], values[2] = x_new[3] - alpha_e, nz, dphr - dphr_e
        n_done = _update(hist, n_done, values, high, low, m)
        x, k1 = x_new, k1_new
        if sp < ns and SAMPLE_STEPS[sp] == step + 1:
            for j in range(6):
                SAMPLES[j, i, sp] = x[j]
            SAMPLES[6, i, sp], SAMPLES[7, i, sp], SAMPLES[8, i, sp] = dphr, ue1, nz
            LAST_SAMPLE[i] = sp
            sp += 1
    if alive and final and n_done >= 4:
        for j in range(m):
            high[j], low[j] = _refine(hist[j, 0], hist[j, 1], hist[j, 2], hist[j, 3], 1.0, 2.0, True, high[j], low[j])
    COUNT[i] = n_done
    for j in range(6):
        X[i, j], K1[i, j] = x[j], k1[j]
    for j in range(3):
        HIGH[i, j], LOW[i, j] = high[j], low[j]
        for k in range(4):
            HIST[i, j, k] = hist[j, k]


@_jit
def _exit(i, t, h, reason, x, k1, x_new, k1_new, da, db, FROZEN, EXIT_TIME, EXIT_REASON):
    """Run ``i`` left the domain during [t, t + h] (``reason`` at its end): locate, freeze and record it."""
    finite = np.isfinite(x_new[0]) and reason != _NON_FINITE
    smooth = finite
    for j in range(6):
        smooth = smooth and np.isfinite(k1[j]) and np.isfinite(k1_new[j])
    for j in range(6):  # h times the derivatives at the ends
        da[j], db[j] = h * k1[j], h * k1_new[j]
    if finite:
        tau, why = _crossing(x, da, x_new, db, smooth)
        for j in range(6):
            FROZEN[i, j] = _hermite(x[j], da[j], x_new[j], db[j], tau, smooth)
    else:
        tau, why = 0.0, _NON_FINITE
        for j in range(6):
            FROZEN[i, j] = x[j]
    EXIT_TIME[i] = t + tau * h
    EXIT_REASON[i] = why


@numba.njit(cache=True, parallel=True, error_model="numpy")
def fly(s0, s1, h, final, P, X, K1, X4E, ALPHA_E, DPHR_E, UE, GAINS, has_gain, UH, UEND, has_signal, m,
        HIST, COUNT, HIGH, LOW, LIVE, EXIT_TIME, EXIT_REASON, FROZEN, SAMPLES, SAMPLE_STEPS, sample_pos, LAST_SAMPLE):
    """Steps s0 … s1 − 1 of every live run, the runs shared between the threads (``prange``).

    Per run i: P[i] the coefficients (:data:`flightdyn.model.equations.PARAMS`), X[i], K1[i] the
    state and f(X[i]), X4E[i] the trim's [V_a, α, θ, q], UE[i] the held controls, GAINS[i] the PHR
    feedback gains; UH, UEND (s1 − s0, n, 2) the inputs at t_k + h/2 and t_k + h when
    ``has_signal``. The extremes (HIST, COUNT, HIGH, LOW), the exits (LIVE, EXIT_TIME,
    EXIT_REASON, FROZEN[:, :6]) and the samples (SAMPLES at the steps SAMPLE_STEPS from index
    ``sample_pos`` on, LAST_SAMPLE) are updated in place; ``final``: refine the last interval.
    """
    for i in numba.prange(X.shape[0]):
        if LIVE[i]:
            _fly_run(i, s0, s1, h, final, P, X, K1, X4E, ALPHA_E[i], DPHR_E[i], UE, GAINS, has_gain, UH, UEND,
                     has_signal, m, HIST, COUNT, HIGH, LOW, LIVE, EXIT_TIME, EXIT_REASON, FROZEN, SAMPLES,
                     SAMPLE_STEPS, sample_pos, LAST_SAMPLE)


@_jit
def start(P, X, K1, X4E, ALPHA_E, DPHR_E, U0, GAINS, has_gain, m, HIST, COUNT, HIGH, LOW, LIVE, EXIT_TIME,
          EXIT_REASON, FROZEN, SAMPLES, store, LAST_SAMPLE):
    """t = 0: f(x0), the first extremes, the runs that start outside the domain, the first sample."""
    values = np.empty(3)
    for i in range(X.shape[0]):
        x = X[i]
        dphr = _dphr(U0[i, 0], GAINS[i], x, X4E[i], has_gain)
        nz = _rhs_nz(P[i], x, dphr, U0[i, 1], K1[i])
        _signals(x, nz, dphr, ALPHA_E[i], DPHR_E[i], values)
        for j in range(m):
            HIST[i, j, 0] = values[j]
            HIGH[i, j] = values[j]
            LOW[i, j] = values[j]
        COUNT[i] = 1
        reason = _violated(x)
        if reason:
            LIVE[i] = False
            EXIT_TIME[i] = 0.0
            EXIT_REASON[i] = reason
            for j in range(6):
                FROZEN[i, j] = x[j]
        elif store:
            _store(SAMPLES, i, 0, x, dphr, U0[i, 1], nz)
            LAST_SAMPLE[i] = 0


@_jit
def exit_values(P, FROZEN, rows, DPHR, DTH):
    """n_z at the frozen states FROZEN[rows, :6] with the controls (DPHR, DTH) there, into FROZEN[rows, 6:9]."""
    out = np.empty(6)
    for k in range(rows.size):
        i = rows[k]
        x = FROZEN[i]
        FROZEN[i, 6], FROZEN[i, 7] = DPHR[k], DTH[k]
        FROZEN[i, 8] = _rhs_nz(P[i], x[:6], DPHR[k], DTH[k], out)


# --- the saturating actuator: the PHR's (or the elevator's) travel and rate limits -----------------

@_inline
def _f_surface(p, x, d, u0, u1, elevator):
    """f(x, u) with the actuated surface at ``d``: δ_PHR = d (δ_el = 0, the seed's case), or, with
    ``elevator``, δ_el = d and δ_PHR held at its trim u0 (the C_mel δ_el term of eq. (75))."""
    if elevator:
        return eq.derivative(x[1], x[2], x[3], x[4], x[5], u0, u1, p, d)
    return _f(p, x, d, u1)


@_inline
def _clip(v, lo, hi):
    """v clipped to [lo, hi]; NaN stays NaN (as ``np.clip``)."""
    if v < lo:
        return lo
    if v > hi:
        return hi
    return v


@_inline
def _servo(x, d, u0, g, e, lo, hi, rate, tau):
    """dδ/dt = clip((clip(δ_PHRe − K (x4 − x4e), lo, hi) − δ) / τ, −ṙ, ṙ) of the servo at (x, δ)."""
    return _clip((_clip(_dphr_t(u0, g, x, e, True), lo, hi) - d) / tau, -rate, rate)


@_jit
def _fly_limited_run(i, n_steps, h, store_every, P, X, UE, X4E, GAINS, lo, hi, rate, tau, elevator, TRAVEL, RATE,
                     RATE_TIME, LEFT, STATES, DPHR):
    """Run ``i`` of :func:`fly_limited`: the state (x, δ) in registers, the samples and flags into its rows."""
    p = P[i].copy()
    x = (X[i, 0], X[i, 1], X[i, 2], X[i, 3], X[i, 4], X[i, 5])
    g = (GAINS[i, 0], GAINS[i, 1], GAINS[i, 2], GAINS[i, 3])
    e = (X4E[i, 0], X4E[i, 1], X4E[i, 2], X4E[i, 3])
    u_trim, u1 = UE[i, 0], UE[i, 1]
    u0 = 0.0 if elevator else u_trim  # the surface's trim: δ_el = 0, or δ_PHRe
    d = u0
    hh, h6 = 0.5 * h, h / 6.0
    travel, at_rate, rate_time = False, False, 0.0
    for j in range(6):
        STATES[0, i, j] = x[j]
    DPHR[0, i] = d
    sample = 1
    for step in range(1, n_steps + 1):
        raw = _dphr_t(u0, g, x, e, True)
        if raw < lo or raw > hi:
            travel = True
        if abs(_clip(raw, lo, hi) - d) / tau > rate * (1 + 1e-9):
            at_rate = True
            rate_time += h
        k1, s1 = _f_surface(p, x, d, u_trim, u1, elevator), _servo(x, d, u0, g, e, lo, hi, rate, tau)
        xs, ds = _axpy(x, hh, k1), d + hh * s1
        k2, s2 = _f_surface(p, xs, ds, u_trim, u1, elevator), _servo(xs, ds, u0, g, e, lo, hi, rate, tau)
        xs, ds = _axpy(x, hh, k2), d + hh * s2
        k3, s3 = _f_surface(p, xs, ds, u_trim, u1, elevator), _servo(xs, ds, u0, g, e, lo, hi, rate, tau)
        xs, ds = _axpy(x, h, k3), d + h * s3
        k4, s4 = _f_surface(p, xs, ds, u_trim, u1, elevator), _servo(xs, ds, u0, g, e, lo, hi, rate, tau)
        x_new = (x[0] + h6 * (((k1[0] + 2.0 * k2[0]) + 2.0 * k3[0]) + k4[0]),
                 x[1] + h6 * (((k1[1] + 2.0 * k2[1]) + 2.0 * k3[1]) + k4[1]),
                 x[2] + h6 * (((k1[2] + 2.0 * k2[2]) + 2.0 * k3[2]) + k4[2]),
                 x[3] + h6 * (((k1[3] + 2.0 * k2[3]) + 2.0 * k3[3]) + k4[3]),
                 x[4] + h6 * (((k1[4] + 2.0 * k2[4]) + 2.0 * k3[4]) + k4[4]),
                 x[5] + h6 * (((k1[5] + 2.0 * k2[5]) + 2.0 * k3[5]) + k4[5]))
        d_new = d + h6 * (((s1 + 2.0 * s2) + 2.0 * s3) + s4)
        if _violated(x_new) or not np.isfinite(x_new[0] + d_new):
            LEFT[i] = True
            break
        x, d = x_new, d_new
        if step % store_every == 0 or step == n_steps:
            for j in range(6):
                STATES[sample, i, j] = x[j]
            DPHR[sample, i] = d
            sample += 1
    for s in range(sample, STATES.shape[0]):  # frozen at the last state inside the domain
        for j in range(6):
            STATES[s, i, j] = x[j]
        DPHR[s, i] = d
    TRAVEL[i], RATE[i], RATE_TIME[i] = travel, at_rate, rate_time


@numba.njit(cache=True, parallel=True, error_model="numpy")
def fly_limited(n_steps, h, store_every, P, X, UE, X4E, GAINS, lo, hi, rate, tau, elevator, LIVE, TRAVEL, RATE,
                RATE_TIME, LEFT, STATES, DPHR):
    """Steps 1 … ``n_steps`` of every run with the PHR moved by a saturating servo, the runs shared between the threads.

    The state of run i is (x, δ): x = X[i] (6,) at t = 0, δ the actual PHR deflection starting at
    UE[i, 0] = δ_PHRe, moved by dδ/dt = clip((δ_c − δ)/τ, −``rate``, ``rate``) toward the command
    δ_c = clip(δ_PHRe − GAINS[i] (x4 − X4E[i]), ``lo``, ``hi``), each RK4 stage; δ_th = UE[i, 1] is held.
    With ``elevator``, δ is the elevator instead, from 0 toward clip(−GAINS[i] (x4 − X4E[i]), ``lo``, ``hi``),
    and δ_PHR is held at UE[i, 0].
    Per run and step, before the step: TRAVEL[i] when the command was clipped, RATE[i] and RATE_TIME[i]
    (+= h) when the servo speed is at its limit. A run whose new state leaves the domain (as
    :func:`_violated`) or is not finite is frozen at its last state inside (LEFT[i]). STATES
    (n_t, n, 6) and DPHR (n_t, n) receive t = 0 and every ``store_every``-th step and the last one;
    runs not LIVE are not flown (their rows are left as given).
    """
    for i in numba.prange(X.shape[0]):
        if LIVE[i]:
            _fly_limited_run(i, n_steps, h, store_every, P, X, UE, X4E, GAINS, lo, hi, rate, tau, elevator, TRAVEL,
                             RATE, RATE_TIME, LEFT, STATES, DPHR)


# --- the batch --------------------------------------------------------------------------------------

class Integrator:
    """State of one batched RK4 integration (private: :func:`simulate_batch` is the interface)."""

    def __init__(self, cfg, state_e, control_e, gains, signal, h, n):
        self.ptab = np.ascontiguousarray(np.stack([np.broadcast_to(np.asarray(v, dtype=float), (n,))
                                                   for v in eq.params(cfg)], axis=-1))
        self.x4e = np.ascontiguousarray(state_e[:, list(IDX4)], dtype=float)  # (n, 4)
        self.alpha_e = np.ascontiguousarray(state_e[:, 3], dtype=float)
        self.dphr_e = np.ascontiguousarray(control_e[:, 0], dtype=float)
        self.u_e = np.ascontiguousarray(control_e, dtype=float)  # (n, 2)
        self.has_gain = gains is not None
        self.gains = np.ascontiguousarray(np.zeros((n, 4)) if gains is None else gains, dtype=float)
        self.signal = signal
        self.h = h
        self.n = n

    def _inputs(self, s0, s1):
        """The inputs at t_k + h/2 and t_k + h for the steps s0 … s1 − 1, (s1 − s0, n, 2) each."""
        half = np.empty((s1 - s0, self.n, 2))
        end = np.empty((s1 - s0, self.n, 2))
        for k, step in enumerate(range(s0, s1)):
            t = step * self.h
            half[k] = input_values(self.signal, t + 0.5 * self.h, self.n)
            end[k] = input_values(self.signal, t + self.h, self.n)
        return half, end

    def fly(self, x0, u_in0, n_steps, sample_steps, progress):
        n, h = self.n, self.h
        track_dphr = self.has_gain or self.signal is not None
        m = 3 if track_dphr else 2
        x = np.ascontiguousarray(x0, dtype=float).copy()
        k1 = np.empty((n, 6))
        hist = np.full((n, 3, 4), np.nan)
        count = np.zeros(n, dtype=np.int64)
        high, low = np.full((n, 3), np.nan), np.full((n, 3), np.nan)
        live = np.ones(n, dtype=np.bool_)
        exit_time = np.full(n, np.nan)
        exit_reason = np.zeros(n, dtype=np.int8)
        frozen = np.full((n, 9), np.nan)
        last_sample = np.full(n, -1, dtype=np.int64)
        sample_steps = np.ascontiguousarray(sample_steps, dtype=np.int64)
        samples = np.full((9, n, sample_steps.size), np.nan)
        common = (self.ptab, x, k1, self.x4e, self.alpha_e, self.dphr_e)
        compiled.announce_compile(fly, "the batched RK4", COMPILE_SECONDS["fly"])
        start(*common, np.ascontiguousarray(u_in0, dtype=float), self.gains, self.has_gain, m, hist, count, high, low,
              live, exit_time, exit_reason, frozen, samples, bool(sample_steps.size and sample_steps[0] == 0),
              last_sample)

        if self.signal is None:
            block = n_steps
            no_input = np.empty((1, 1, 2))
        else:
            block = max(1, min(n_steps, BLOCK_VALUES // max(n, 1)))
        bar = None
        if progress:
            from tqdm import tqdm  # lazy: only with a progress bar

            bar = tqdm(total=n_steps, unit="step", file=sys.stderr, leave=False, mininterval=0.5,
                       desc=f"RK4, {n} runs")
            block = max(1, min(block, n_steps // 200))
        with np.errstate(all="ignore"):
            for s0 in range(0, n_steps, block):
                if not live.any():
                    break
                s1 = min(n_steps, s0 + block)
                uh, uend = (no_input, no_input) if self.signal is None else self._inputs(s0, s1)
                pos = int(np.searchsorted(sample_steps, s0, side="right"))
                fly(s0, s1, h, s1 == n_steps, *common, self.u_e, self.gains, self.has_gain, uh, uend,
                    self.signal is not None, m, hist, count, high, low, live, exit_time, exit_reason, frozen, samples,
                    sample_steps, pos, last_sample)
                if bar is not None:
                    bar.update(s1 - s0)
        if bar is not None:
            bar.close()
        self._exits(frozen, exit_time, exit_reason, high, low, m)
        return {
            "exit_time": exit_time, "exit_reason": exit_reason, "frozen": frozen, "last_sample": last_sample,
            "high": np.ascontiguousarray(high.T), "low": np.ascontiguousarray(low.T),
            "samples": samples if sample_steps.size else None, "times": sample_steps * h,
        }

    def _exits(self, frozen, exit_time, exit_reason, high, low, m):
        """Controls and load factor at the frozen states (inputs at the exit instants), folded into the extremes."""
        rows = np.flatnonzero(exit_reason > 0)
        if rows.size == 0:
            return
        if self.signal is None:
            u_in = self.u_e[rows]
        else:
            u_in = np.array([input_values(self.signal, float(exit_time[r]), self.n)[r] for r in rows])
        dphr = u_in[:, 0].copy()
        if self.has_gain:
            dphr -= np.einsum("ij,ij->i", self.gains[rows], frozen[rows][:, list(IDX4)] - self.x4e[rows])
        with np.errstate(all="ignore"):
            exit_values(self.ptab, frozen, rows, np.ascontiguousarray(dphr), np.ascontiguousarray(u_in[:, 1]))
        values = np.column_stack([frozen[rows, 3] - self.alpha_e[rows], frozen[rows, 8], dphr - self.dphr_e[rows]])
        high[rows, :m] = np.fmax(high[rows, :m], values[:, :m])
        low[rows, :m] = np.fmin(low[rows, :m], values[:, :m])
