"""The damped period of an oscillation measured on a sampled time response (zero crossings).

Used to compare the period of the non-linear response (after a wind shear) with the phugoid of
the linear model.

References
----------
Seed 000 §6, session 3, Q1–Q2 (the phugoid period of the response).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.core.checks import check_range
from flightdyn.core.errors import InputError


@dataclass(frozen=True)
class PeriodEstimate:
    """A damped period measured on a time response by :func:`oscillation_period`.

    Attributes
    ----------
    period : float
        Damped period, s; NaN when it cannot be measured (see ``reason``).
    crossings : ndarray, shape (n,)
        Times of the zero crossings used, s (alternating directions).
    reason : str
        Empty when ``period`` is a number; otherwise why not.
    """

    period: float
    crossings: np.ndarray
    reason: str = ""

    def __float__(self) -> float:
        return float(self.period)


def oscillation_period(time, signal, *, t_start: float = 0.0, derivative: int = 1) -> PeriodEstimate:
    """Damped period of the oscillation in a sampled response, from its zero crossings.

    Method: the signal is differentiated ``derivative`` times (second-order finite differences,
    :func:`numpy.gradient`), which removes a constant offset and attenuates a slow drift such
    as the real altitude mode (each derivative multiplies it by its small rate) while leaving
    a damped sinusoid e^{σt} cos(ω_d t + φ) a damped sinusoid of the same ω_d. The zero
    crossings of the result after ``t_start`` are located by linear interpolation between
    samples; every crossing is one half-period after the previous one of the opposite
    direction, so the period is the mean spacing of successive *same-direction* crossings,
    (c_{k+2} − c_k) averaged over k, which also cancels a residual offset to first order.
    For a pure damped sinusoid it is exact up to the interpolation error, O((ω dt)²).

    Parameters
    ----------
    time : array_like, shape (n_t,)
        Increasing sample times, s.
    signal : array_like, shape (n_t,)
        The response (any unit).
    t_start : float, optional
        Ignore crossings before this time, s (e.g. a few short-period time constants). Default 0.
    derivative : {0, 1, 2}, optional
        Number of differentiations before the crossings are found. Default 1 (the extrema
        of the signal).

    Returns
    -------
    PeriodEstimate
        ``period`` (s) and the crossing times; ``period`` is NaN with a ``reason`` when
        fewer than 3 crossings (2 in the same direction) are found.

    Examples
    --------
    >>> t = np.linspace(0.0, 240.0, 4801)
    >>> est = oscillation_period(t, 3.0 + np.exp(-0.004 * t) * np.cos(2 * np.pi * t / 100.0))
    >>> round(est.period, 3)
    100.0
    >>> bool(np.isnan(oscillation_period(t, t).period))
    True
    """
    t = np.asarray(time, dtype=float)
    y = np.asarray(signal, dtype=float)
    if t.ndim != 1 or y.shape != t.shape or t.size < 3:
        raise InputError(f"time and signal must be 1-d arrays of the same length >= 3, got shapes {t.shape} and {y.shape}")
    check_range(t, "time (s)")
    check_range(y, "signal")
    if np.any(np.diff(t) <= 0):
        raise InputError("time must be strictly increasing")
    if derivative not in (0, 1, 2) or isinstance(derivative, bool):
        raise InputError(f"derivative = {derivative!r} is not allowed: use 0, 1 or 2")
    check_range(t_start, "t_start (s)")
    # Values below rounding noise of the signal (and of its differences) count as zero.
    noise = 1e-10 * np.max(np.abs(y)) / (t[-1] - t[0]) ** derivative
    for _ in range(derivative):
        y = np.gradient(y, t, edge_order=2)
    sign = np.sign(y)
    sign[np.abs(y) <= noise] = 0.0
    if not sign.any():
        return PeriodEstimate(float("nan"), np.empty(0), "the signal is constant: no oscillation")
    nonzero = np.flatnonzero(sign)
    i, j = nonzero[:-1], nonzero[1:]
    change = sign[i] != sign[j]
    i, j = i[change], j[change]
    # Linear interpolation between the last sample of one sign and the first of the other.
    crossings = t[i] + (t[j] - t[i]) * y[i] / (y[i] - y[j])
    crossings = crossings[crossings >= t_start]
    if crossings.size < 3:
        return PeriodEstimate(float("nan"), crossings,
                              f"only {crossings.size} zero crossing(s) after t = {t_start:g} s: "
                              "need 3 (two in the same direction) to measure a period; simulate longer")
    period = float(np.mean(crossings[2:] - crossings[:-2]))
    return PeriodEstimate(period, crossings)
