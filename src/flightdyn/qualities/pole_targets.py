"""The Level 1 pole-target rule of the PHR feedback, written once over arrays (a point = 0-d arrays).

From the open-loop short-period and phugoid pairs of A4, the rule picks closed-loop targets
that are Level 1 in a MIL-F-8785C category (:mod:`flightdyn.qualities.handling`):

1. short-period frequency: ω_sp is kept when CAP = ω_sp²/(n/α) is inside the Level 1 band and
   ω_sp above the Level 1 minimum; otherwise the CAP is moved inside the band by ``cap_margin``
   (a factor on a log scale) and ω_sp raised to ``wn_margin`` x the Level 1 minimum where the
   category has one;
2. short-period damping: ζ_sp = ``sp_zeta``;
3. phugoid: ω_ph is kept (√(λ1 λ2) if positive, otherwise Lanchester's √2 g / V_a) and ζ_ph
   is the open-loop ζ_ph clipped to [``ph_zeta_min``, 0.9].

The targets are refused where the Level 1 band cannot be reached or ω_ph > ω_sp / 2.
:func:`flightdyn.qualities.control_design.design_phr_feedback` (one point, with a message) and
:func:`flightdyn.qualities.feedback_batch.design_phr_feedback_batch` (a batch) both call
:func:`level1_rule`.

References
----------
Seed 000 §6, session 3, Q5; SPEC decisions 10 and 11; MIL-F-8785C §3.2.1.2, §3.2.2.1.1,
§3.2.2.1.2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from flightdyn.core.constants import G0
from flightdyn.analysis.modes import sort_eigenvalues
from flightdyn.core.errors import InputError
from flightdyn.qualities.handling import MIL_F_8785C_CLASS_III, equivalent_second_order

#: Defaults of the target rule (see the module docstring).
SP_ZETA = 0.7
PH_ZETA_MIN = 0.1
PH_ZETA_MAX = 0.9
CAP_MARGIN = 1.5
WN_MARGIN = 1.1
#: Largest ω_ph / ω_sp accepted for the targets.
MAX_FREQUENCY_RATIO = 0.5


def pole_pairs(wn, zeta) -> np.ndarray:
    """The roots of s² + 2 ζ ω_n s + ω_n² over arrays, shape (..., 2), s⁻¹.

    −ζ ω_n ± i ω_n √(1 − ζ²) for ζ < 1, −ζ ω_n ± ω_n √(ζ² − 1) otherwise (no checks: see
    :func:`flightdyn.qualities.control_design.pole_pair` for one checked pair).

    Parameters
    ----------
    wn : array_like
        Natural frequency ω_n, rad/s.
    zeta : array_like
        Damping ratio ζ, broadcast with ``wn``.

    Returns
    -------
    ndarray, complex, shape (..., 2)

    Examples
    --------
    >>> np.round(pole_pairs([2.0, 1.0], [0.6, 1.25]), 12)
    array([[-1.2+1.6j, -1.2-1.6j],
           [-0.5+0.j , -2. +0.j ]])
    """
    wn, zeta = np.broadcast_arrays(np.asarray(wn, dtype=float), np.asarray(zeta, dtype=float))
    under = zeta < 1.0
    root = np.sqrt(np.abs(1.0 - zeta * zeta)) * wn
    re = -zeta * wn
    first = np.where(under, re + 1j * root, re + root + 0j)
    second = np.where(under, re - 1j * root, re - root + 0j)
    return np.stack([first, second], axis=-1)


def check_number(value, name: str) -> float:
    """``value`` as one finite float, else a clear error naming ``name``."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise InputError(f"{name} = {x} is not allowed: give a finite number")
    return x


def check_sp_zeta(cat: str, sp_zeta) -> float:
    """The short-period damping the rule targets: a Level 1 value of category ``cat``, other than 1 (a double root).

    Examples
    --------
    >>> check_sp_zeta("B", 0.7)
    0.7
    """
    band = MIL_F_8785C_CLASS_III[cat]["sp_damping"][0]
    z = check_number(sp_zeta, "sp_zeta")
    if not (band.low <= z <= band.high) or abs(z - 1.0) < 1e-9:
        raise InputError(f"sp_zeta = {z:g} is not allowed: give a Level 1 value of category {cat}, "
                         f"{band.low:g} to {band.high:g}, other than 1", code="sp_zeta_band", low=band.low, high=band.high,
                         category=cat)
    return z


def check_ph_zeta_min(cat: str, ph_zeta_min) -> float:
    """The lowest phugoid damping the rule keeps: from the Level 1 bound of category ``cat`` to :data:`PH_ZETA_MAX`.

    Examples
    --------
    >>> check_ph_zeta_min("B", 0.5)
    0.5
    """
    zp = check_number(ph_zeta_min, "ph_zeta_min")
    lim = MIL_F_8785C_CLASS_III[cat]["phugoid"][0].zeta_min
    if not (lim <= zp <= PH_ZETA_MAX):
        raise InputError(f"ph_zeta_min = {zp:g} is not allowed: give {lim:g} to {PH_ZETA_MAX:g} (Level 1 phugoid)",
                         code="ph_zeta_min_band", low=lim, high=PH_ZETA_MAX)
    return zp


def check_rule_options(cat: str, sp_zeta, ph_zeta_min, cap_margin, wn_margin) -> tuple[float, float, float, float]:
    """The options of :func:`level1_rule` as floats, checked against the Level 1 bands of ``cat``.

    Parameters
    ----------
    cat : {"A", "B", "C"}
        Checked category.
    sp_zeta, ph_zeta_min, cap_margin, wn_margin : float
        See :func:`level1_rule`.

    Returns
    -------
    tuple of float

    Raises
    ------
    InputError
        For a value outside its range.

    Examples
    --------
    >>> check_rule_options("B", 0.7, 0.1, 1.5, 1.1)
    (0.7, 0.1, 1.5, 1.1)
    """
    z, zp = check_sp_zeta(cat, sp_zeta), check_ph_zeta_min(cat, ph_zeta_min)
    m = check_number(cap_margin, "cap_margin")
    if not m >= 1.0:
        raise InputError(f"cap_margin = {m:g} is not allowed: give a factor >= 1")
    w = check_number(wn_margin, "wn_margin")
    if not w >= 1.0:
        raise InputError(f"wn_margin = {w:g} is not allowed: give a factor >= 1")
    return z, zp, m, w


@dataclass(frozen=True)
class RuleTargets:
    """What :func:`level1_rule` did at every point (arrays of the batch shape; 0-d for one point).

    Attributes
    ----------
    sp_wn_open, cap_open : ndarray
        Open-loop ω_sp (rad/s) and CAP (rad s⁻² g⁻¹).
    sp_kept : ndarray of bool
        ω_sp already met the Level 1 frequency criterion and was kept.
    sp_wn, cap : ndarray
        Target ω_sp (rad/s) and its CAP.
    sp_reachable : ndarray of bool
        The target CAP is inside the Level 1 band (False: no Level 1 short period).
    ph_kept : ndarray of bool
        The open-loop phugoid pair has λ1 λ2 > 0 and its ω_ph was kept (else Lanchester's).
    ph_wn, ph_zeta_open, ph_zeta : ndarray
        Target ω_ph (rad/s), open-loop ζ_ph (−inf for a divergent pair), target ζ_ph.
    ratio_ok : ndarray of bool
        ω_ph <= ``MAX_FREQUENCY_RATIO`` ω_sp.
    poles : ndarray, complex, shape (..., 4)
        The four targets, sorted by :func:`sort_eigenvalues`, s⁻¹.
    """

    sp_wn_open: np.ndarray
    cap_open: np.ndarray
    sp_kept: np.ndarray
    sp_wn: np.ndarray
    cap: np.ndarray
    sp_reachable: np.ndarray
    ph_kept: np.ndarray
    ph_wn: np.ndarray
    ph_zeta_open: np.ndarray
    ph_zeta: np.ndarray
    ratio_ok: np.ndarray
    poles: np.ndarray

    def __getitem__(self, index) -> "RuleTargets":
        """The targets of the points ``index`` of the batch (``poles`` keeps its last axis)."""
        return RuleTargets(**{f.name: np.asarray(getattr(self, f.name))[index] for f in fields(self)})

    @property
    def valid(self) -> np.ndarray:
        """True where the rule gives Level 1 targets (reachable and frequency ratio met)."""
        return self.sp_reachable & self.ratio_ok


def level1_rule(sp_pair, ph_pair, *, n_alpha, va, category: str, sp_zeta: float, ph_zeta_min: float,
                cap_margin: float, wn_margin: float) -> RuleTargets:
    """Level 1 targets from the open-loop pairs by the rule of the module docstring, over arrays.

    Parameters
    ----------
    sp_pair, ph_pair : array_like, complex, shape (..., 2)
        Open-loop short-period and phugoid eigenvalues, s⁻¹ (finite).
    n_alpha : array_like
        n/α, g per rad (> 0), shape (...).
    va : array_like
        True airspeed V_a, m/s (for Lanchester's phugoid), shape (...).
    category : {"A", "B", "C"}
        Checked category.
    sp_zeta, ph_zeta_min, cap_margin, wn_margin : float
        Checked options (:func:`check_rule_options`).

    Returns
    -------
    RuleTargets

    References
    ----------
    Seed 000 §6, session 3, Q5; SPEC decisions 10, 11; MIL-F-8785C §3.2.1.2, §3.2.2.1.1, §3.2.2.1.2.

    Examples
    --------
    >>> r = level1_rule([-0.87 + 1.36j, -0.87 - 1.36j], [-0.004 + 0.055j, -0.004 - 0.055j], n_alpha=15.9,
    ...                 va=230.0, category="B", sp_zeta=0.7, ph_zeta_min=0.1, cap_margin=1.5, wn_margin=1.1)
    >>> bool(r.sp_kept), round(float(r.sp_wn), 4), round(float(r.ph_zeta), 2), bool(r.valid)
    (True, 1.6145, 0.1, True)
    """
    band = MIL_F_8785C_CLASS_III[category]["sp_frequency"][0]
    n_alpha = np.asarray(n_alpha, dtype=float)
    va = np.asarray(va, dtype=float)
    # Short period.
    wn0 = equivalent_second_order(sp_pair)[0]
    cap0 = wn0 * wn0 / n_alpha
    kept = (band.cap_low <= cap0) & (cap0 <= band.cap_high) & (wn0 >= band.wn_min)
    cap_moved = np.minimum(np.maximum(cap0, band.cap_low * cap_margin), band.cap_high / cap_margin)
    moved = np.maximum(np.sqrt(cap_moved * n_alpha), band.wn_min * wn_margin if band.wn_min > 0 else 0.0)
    sp = np.where(kept, wn0, moved)
    cap_new = sp * sp / n_alpha
    reachable = kept | ((band.cap_low <= cap_new) & (cap_new <= band.cap_high))
    # Phugoid.
    pair = np.asarray(ph_pair, dtype=complex)
    product = (pair[..., 0] * pair[..., 1]).real
    pos = product > 0
    safe_pair = np.where(pos[..., None], pair, np.array([-1.0 + 1.0j, -1.0 - 1.0j]))
    zeta0 = np.where(pos, equivalent_second_order(safe_pair)[1], -np.inf)
    ph = np.where(pos, np.sqrt(np.where(pos, product, 1.0)), np.sqrt(2.0) * G0 / va)
    phz = np.minimum(np.maximum(zeta0, ph_zeta_min), PH_ZETA_MAX)
    poles = sort_eigenvalues(np.concatenate([pole_pairs(ph, phz), pole_pairs(sp, sp_zeta)], axis=-1))
    return RuleTargets(sp_wn_open=wn0, cap_open=cap0, sp_kept=kept, sp_wn=sp, cap=cap_new, sp_reachable=reachable,
                       ph_kept=pos, ph_wn=ph, ph_zeta_open=zeta0, ph_zeta=phz,
                       ratio_ok=~(ph > MAX_FREQUENCY_RATIO * sp), poles=poles)
