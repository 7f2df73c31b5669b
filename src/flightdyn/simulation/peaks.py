"""Per-run peak tracking of the batched integrator: running extremes refined between the steps.

Every step updates the per-run extremes of the tracked signals (Δα, n_z, Δδ_PHR); an extreme
between two steps is refined on the cubic through four successive steps (error O((ω h)⁴) like
the integrator, instead of O((ω h)²) for the raw samples), so that the summaries are exact to
the integrator's accuracy even when no trajectory is stored.

References
----------
Seed 000 §6 (session 3: peak excursions after the wind shear).
"""

from __future__ import annotations

import numpy as np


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


