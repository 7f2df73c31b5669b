"""The batched fixed-step integrator: classical RK4 over all runs at once, with domain exits.

:class:`_Integrator` advances the ``(6, n_live)`` state of every live run by one classical
fourth-order Runge–Kutta step per iteration (the right-hand side of
:mod:`flightdyn.simulation.rhs`), tracks the peaks (:mod:`flightdyn.simulation.peaks`) and
stores the samples. A run that crosses a limit of the model's domain (V_a <= 0, α outside
[−30°, 60°], h_G outside [0, 11 000] m) is located inside the step on the cubic Hermite
interpolant of the step (:func:`_crossing`), frozen there and removed from the working arrays;
a run whose state becomes non-finite is frozen at its last finite state.

References
----------
Seed 000, eq. (3); SPEC decision 7.
"""

from __future__ import annotations

import sys
from collections.abc import Callable

import numpy as np

from flightdyn.core.constants import ALTITUDE_MAX, ALTITUDE_MIN
from flightdyn.core.errors import InputError
from flightdyn.model.dynamics import IDX4
from flightdyn.simulation.peaks import _Extremes
from flightdyn.simulation.rhs import _Coefficients, _derivative
from flightdyn.simulation.trajectory import AIRSPEED_MIN, ALPHA_MARGIN, ALPHA_MAX, ALPHA_MIN, ALTITUDE_MARGIN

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


def _input_values(signal: InputSignal, t: float, n_runs: int) -> np.ndarray:
    try:
        value = np.asarray(signal(t), dtype=float)
        return np.broadcast_to(value, (n_runs, 2))
    except (TypeError, ValueError) as exc:
        raise InputError(f"input(t = {t:g} s) must return [dphr (rad), dth (1)] of shape (2,) or ({n_runs}, 2): "
                         f"{exc}") from None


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


