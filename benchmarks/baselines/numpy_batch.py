"""Baseline of ``benchmarks/batch_simulation.py``: the numpy ``simulate_batch`` integrator before issue 12.

The fused numpy right-hand side (``simulation/rhs.py``), the numpy peak tracking
(``simulation/peaks.py``) and the vectorised RK4 loop (``simulation/rk4.py``) of commit 16156fd,
kept verbatim here as the measuring baseline only (the library no longer uses them: its integrator
is compiled on :func:`flightdyn.model.equations.derivative`). Not part of the product.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, fields

import numpy as np

from flightdyn.core.constants import (
    ALPHA0, ALTITUDE_MAX, ALTITUDE_MIN, C_D0, C_LTQ, C_M0, C_STALL, DEPSILON_DALPHA, G0, KAPPA, N_STALL, R_S, RHO0,
    T0, T_H, THRUST_DENSITY_EXPONENT,
)
from flightdyn.model.aircraft import Configuration
from flightdyn.model.atmosphere import DENSITY_EXPONENT
from flightdyn.model.dynamics import IDX4
from flightdyn.simulation.rk4 import input_values  # the input checks are the library's
from flightdyn.simulation.trajectory import AIRSPEED_MIN, ALPHA_MARGIN, ALPHA_MAX, ALPHA_MIN, ALTITUDE_MARGIN


# --- simulation/rhs.py

#: C_stall (180/π)^N of eq. (59).
_STALL_FACTOR = C_STALL * (180.0 / np.pi) ** N_STALL
_HALF_N_STALL = N_STALL / 2.0
_LAPSE_EXPONENT = THRUST_DENSITY_EXPONENT * DENSITY_EXPONENT
_ALTITUDE_SLOPE = T_H / T0
_SOUND = KAPPA * R_S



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


# --- simulation/peaks.py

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


# --- simulation/rk4.py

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


class Integrator:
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
        value = input_values(self.signal, t, self.n)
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
                u_in[:, k] = input_values(self.signal, float(tk), self.n)[r]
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
