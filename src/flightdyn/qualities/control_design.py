"""State feedback on the trimmable horizontal stabiliser (PHR) alone (SPEC decision 11; seed session 3, Q5).

The law is δ_PHR = δ_PHRe − K (x4 − x4e), x4 = [V_a, α, θ, q], K of shape (4,), δ_th held at
trim; the closed loop is ẋ4 = (A4 − b K) x4 with b = B4[:, :1], the δ_PHR column. K comes from
pole placement: Ackermann's formula batched (:func:`flightdyn.qualities.feedback_batch.design_feedback`,
the one design of the package, of which this module's single point and grid are views), or scipy's
``place_poles`` (what ``control.place`` calls) to cross-check, on (A4, b).

Target poles (:func:`level1_targets`). Unless the caller gives them, they are chosen from the
open-loop modes of A4 in the chosen MIL-F-8785C category (:mod:`flightdyn.qualities.handling`):

1. short-period frequency: ω_sp is kept when it already meets the Level 1 frequency criterion
   (CAP = ω_sp²/(n/α) inside the Level 1 band and ω_sp above the Level 1 minimum). Otherwise the
   CAP is moved inside the Level 1 band with a margin: to ``cap_margin`` x the lower bound if
   below it, to the upper bound / ``cap_margin`` if above (default 1.5, a factor on a log
   scale), and ω_sp is raised to ``wn_margin`` x the Level 1 minimum (default 1.1) where the
   category has one. n/α is the open-loop q̄ S C_Lα / (m g): the feedback does not change it;
2. short-period damping: ζ_sp = ``sp_zeta`` (default 0.7, inside the Level 1 band of every
   category);
3. phugoid: ω_ph is kept (for a pair of real roots, √(λ1 λ2) if positive, otherwise Lanchester's
   √2 g / V_a); ζ_ph = the open-loop ζ_ph clipped to [``ph_zeta_min``, 0.9] (default minimum 0.1,
   2.5 times the Level 1 value 0.04; the upper clip keeps the pair complex).

The rule refuses (``DesignError``) when the Level 1 band cannot be reached (ω_sp minimum above
the CAP band at this n/α) or when the phugoid target is not at least twice slower than the short
period (the modes would lose their identity). The caller may override the rule with four explicit
poles or with (ω_n, ζ) pairs per mode (``targets=``).

References
----------
Seed 000 §6, session 3, Q5; SPEC decisions 10 and 11; MIL-F-8785C §3.2.1.2, §3.2.2.1.1,
§3.2.2.1.2.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from flightdyn.core.status import Status
from flightdyn.model.dynamics import IDX4
from flightdyn.core.errors import FlightdynError, InputError, NoEquilibriumError
from flightdyn.qualities.handling import (
    DEFAULT_CATEGORY,
    MIL_F_8785C_CLASS_III,
    HandlingLevels,
    levels_from_eigenvalues,
    check_category,
    equivalent_second_order,
    grid_n_per_alpha,
    handling_from_grid,
    n_per_alpha_from_trim,
)
from flightdyn.analysis.linear import LinearModel, linearize
from flightdyn.analysis.modes import modes_from_eigenvalues, sort_eigenvalues
from flightdyn.analysis.trim import TrimResult
from flightdyn.core.status import EQUILIBRIUM_STATUSES
from flightdyn.qualities.feedback_batch import check_method, design_feedback
from flightdyn.qualities.pole_targets import (
    CAP_MARGIN,
    MAX_FREQUENCY_RATIO,
    PH_ZETA_MIN,
    SP_ZETA,
    WN_MARGIN,
    check_number,
    check_rule_options,
    level1_rule,
    pole_pairs,
)

#: Names of the gains, in the order of x4 = [V_a, α, θ, q] (SPEC summary key ``feedback.K``).
GAIN_NAMES = ("k_Va", "k_alpha", "k_theta", "k_q")
#: Units of the gains: rad of δ_PHR per unit of each state.
GAIN_UNITS = ("rad s m-1", "rad rad-1", "rad rad-1", "rad s rad-1")


class DesignError(FlightdynError):
    """The feedback cannot be designed (uncontrollable pair, no reachable Level 1 target, bad placement)."""

    code = "design"


@dataclass(frozen=True)
class TargetPoles:
    """Target closed-loop poles and the (ω_n, ζ) they stand for.

    Attributes
    ----------
    poles : ndarray, complex, shape (4,)
        Sorted by modulus then imaginary part (phugoid pair first), s⁻¹.
    sp_wn, sp_zeta : float
        Short-period target ω_n (rad/s) and ζ (NaN when given as poles and not a pair).
    ph_wn, ph_zeta : float
        Phugoid target ω_n (rad/s) and ζ.
    source : str
        ``"rule"``, ``"pairs"`` (caller's (ω_n, ζ), possibly completed by the rule) or ``"poles"``.
    reason : str
        One line per mode saying what the rule did, with its numbers.
    """

    poles: np.ndarray
    sp_wn: float
    sp_zeta: float
    ph_wn: float
    ph_zeta: float
    source: str
    reason: str


def pole_pair(wn: float, zeta: float) -> np.ndarray:
    """The two roots of s² + 2 ζ ω_n s + ω_n², s⁻¹.

    Parameters
    ----------
    wn : float
        Natural frequency ω_n, rad/s (> 0).
    zeta : float
        Damping ratio ζ (>= 0, not 1: a double root cannot be placed with one input).

    Returns
    -------
    ndarray, complex, shape (2,)
        −ζ ω_n ± i ω_n √(1 − ζ²) for ζ < 1, −ζ ω_n ± ω_n √(ζ² − 1) for ζ > 1.

    Examples
    --------
    >>> np.round(pole_pair(2.0, 0.6), 12)
    array([-1.2+1.6j, -1.2-1.6j])
    """
    wn, zeta = _positive(wn, "target wn (rad/s)"), check_number(zeta, "target zeta")
    if zeta < 0:
        raise InputError(f"target zeta = {zeta:g} is not allowed: give zeta >= 0")
    if abs(zeta - 1.0) < 1e-9:
        raise InputError(f"target zeta = {zeta:g} gives a double root: use zeta != 1 (single-input placement)")
    return pole_pairs(wn, zeta)


def _positive(value, name: str) -> float:
    x = check_number(value, name)
    if x <= 0:
        raise InputError(f"{name} = {x:g} is not allowed: it must be > 0")
    return x


def _parse_targets(targets):
    """None → (None, {}); four poles → (poles, {}); mapping → (None, {mode: (wn, zeta)})."""
    if targets is None:
        return None, {}
    if isinstance(targets, Mapping):
        unknown = set(targets) - {"short_period", "phugoid"}
        if unknown:
            raise InputError(f"targets has keys {sorted(unknown)}: use 'short_period' and/or 'phugoid' -> (wn, zeta)")
        pairs = {}
        for key, value in targets.items():
            try:
                wn, zeta = value
            except (TypeError, ValueError):
                raise InputError(f"targets[{key!r}] = {value!r}: give a pair (wn rad/s, zeta)") from None
            pairs[key] = (_positive(wn, f"targets[{key!r}] wn (rad/s)"), check_number(zeta, f"targets[{key!r}] zeta"))
        return None, pairs
    arr = np.asarray(targets)
    if arr.dtype.kind not in "fciub" or arr.shape != (4,):
        raise InputError(f"targets has shape {np.shape(targets)}: give 4 poles, or a mapping of (wn, zeta) pairs")
    poles = arr.astype(complex)
    if not np.isfinite(poles).all():
        raise InputError("targets contains NaN or inf: give 4 finite poles")
    scale = max(1.0, float(np.abs(poles).max()))
    if not np.allclose(np.sort_complex(poles), np.sort_complex(poles.conj()), rtol=0.0, atol=1e-9 * scale):
        raise InputError(f"targets {poles.tolist()} are not closed under conjugation: a real K needs conjugate pairs")
    gaps = np.where(np.eye(4, dtype=bool), np.inf, np.abs(poles[:, None] - poles[None, :]))
    if gaps.min() <= 1e-9 * scale:
        raise InputError(f"targets {poles.tolist()} has a repeated pole: single-input placement needs 4 distinct poles")
    return sort_eigenvalues(np.where(np.abs(poles.imag) <= 1e-9 * scale, poles.real + 0j, poles)), {}


def _sp_text(rule, n_alpha: float, cat: str, sp_zeta: float, wn_margin: float) -> str:
    """What the rule did to the short period of one point, or DesignError when it has no Level 1 target."""
    band = MIL_F_8785C_CLASS_III[cat]["sp_frequency"][0]
    wn, c, target, c_new = (float(x) for x in (rule.sp_wn_open, rule.cap_open, rule.sp_wn, rule.cap))
    wn_text = f" and omega_sp >= {band.wn_min:g} rad/s" if band.wn_min > 0 else ""
    if rule.sp_kept:
        return f"short period: omega_n {wn:.4g} rad/s kept (CAP {c:.3g} in the Level 1 band " \
               f"{band.cap_low:g}-{band.cap_high:g}{wn_text}); zeta -> {sp_zeta:g}"
    if not rule.sp_reachable:
        raise DesignError(f"no Level 1 short-period frequency at n/alpha = {n_alpha:.4g} g/rad in category {cat}: "
                          f"omega_sp >= {band.wn_min * wn_margin:g} rad/s gives CAP {c_new:.3g} > {band.cap_high:g}",
                          code="design_no_sp_band", n_alpha=float(n_alpha), category=cat,
                          wn_min=float(band.wn_min * wn_margin), cap=float(c_new), cap_high=float(band.cap_high))
    return f"short period: omega_n {wn:.4g} -> {target:.4g} rad/s (CAP {c:.3g} -> {c_new:.3g}, Level 1 band " \
           f"{band.cap_low:g}-{band.cap_high:g}{wn_text}); zeta -> {sp_zeta:g}"


def _check_ratio(ph_wn: float, sp_wn: float) -> None:
    """DesignError when the phugoid target is not at least twice slower than the short-period one."""
    if ph_wn > MAX_FREQUENCY_RATIO * sp_wn:
        raise DesignError(f"phugoid target omega_n {ph_wn:.4g} rad/s is not below {MAX_FREQUENCY_RATIO:g} x the "
                          f"short-period target {sp_wn:.4g} rad/s: give targets= explicitly",
                          code="design_ph_too_fast", ph_wn=float(ph_wn), sp_wn=float(sp_wn), ratio=float(MAX_FREQUENCY_RATIO))


def _targets(eig_ol, n_alpha: float, va: float, cat: str, targets, opts) -> TargetPoles:
    sp_zeta, ph_zeta_min, cap_margin, wn_margin = opts
    poles, pairs = _parse_targets(targets)
    if poles is not None:
        md = modes_from_eigenvalues(poles)
        sp_wn, sp_z, _ = equivalent_second_order(md.short_period.pair)
        ph_wn, ph_z, _ = equivalent_second_order(md.phugoid.pair)
        return TargetPoles(poles=poles, sp_wn=float(sp_wn), sp_zeta=float(sp_z), ph_wn=float(ph_wn),
                           ph_zeta=float(ph_z), source="poles", reason="target poles given by the caller")
    md = modes_from_eigenvalues(eig_ol)
    rule = level1_rule(md.short_period.pair, md.phugoid.pair, n_alpha=n_alpha, va=va, category=cat,
                       sp_zeta=sp_zeta, ph_zeta_min=ph_zeta_min, cap_margin=cap_margin, wn_margin=wn_margin)
    lines = []
    if "short_period" in pairs:
        sp_wn, sp_z = pairs["short_period"]
        lines.append(f"short period: (omega_n, zeta) = ({sp_wn:g} rad/s, {sp_z:g}) given by the caller")
    else:
        sp_wn, sp_z = float(rule.sp_wn), sp_zeta
        lines.append(_sp_text(rule, n_alpha, cat, sp_zeta, wn_margin))
    if "phugoid" in pairs:
        ph_wn, ph_z = pairs["phugoid"]
        lines.append(f"phugoid: (omega_n, zeta) = ({ph_wn:g} rad/s, {ph_z:g}) given by the caller")
    else:
        ph_wn, ph_z = float(rule.ph_wn), float(rule.ph_zeta)
        source = (f"omega_n {ph_wn:.4g} rad/s kept" if rule.ph_kept else
                  f"omega_n {ph_wn:.4g} rad/s from Lanchester sqrt(2) g / V_a (open-loop pair divergent)")
        lines.append(f"phugoid: {source}; zeta {float(rule.ph_zeta_open):.3g} -> {ph_z:.3g}")
    _check_ratio(ph_wn, sp_wn)
    poles = sort_eigenvalues(np.concatenate([pole_pair(ph_wn, ph_z), pole_pair(sp_wn, sp_z)]))
    return TargetPoles(poles=poles, sp_wn=float(sp_wn), sp_zeta=float(sp_z), ph_wn=float(ph_wn), ph_zeta=float(ph_z),
                       source="pairs" if pairs else "rule", reason="; ".join(lines))


def _resolve(system, n_alpha):
    """(A4, b, x4e, δ_PHRe, V_a, n/α) of one point from a TrimResult or a LinearModel."""
    if not isinstance(system, (TrimResult, LinearModel)):
        raise InputError(f"expected a TrimResult or a LinearModel, got {type(system).__name__}")
    shape = np.shape(system.status) if isinstance(system, TrimResult) else np.shape(system.A4)[:-2]
    if shape:
        raise InputError(f"the design needs a single point, got a batch of shape {shape}: index it or use "
                         "design_grid_feedback")
    if isinstance(system, TrimResult):
        if system.status not in EQUILIBRIUM_STATUSES:
            raise NoEquilibriumError(f"trim status is {str(system.status)!r}: there is no equilibrium to stabilise")
        lin = linearize(system)
        na = n_per_alpha_from_trim(system) if n_alpha is None else n_alpha
    else:
        if n_alpha is None:
            raise InputError("n_alpha is required with a LinearModel: give n_alpha= (g/rad) or pass the TrimResult")
        lin, na = system, n_alpha
    a4 = np.asarray(lin.A4, dtype=float)
    if not (np.isfinite(a4).all() and np.isfinite(lin.B4).all()):
        raise NoEquilibriumError("A4 or B4 contains NaN (no equilibrium): nothing to design")
    state = np.asarray(lin.state, dtype=float)
    return (a4, np.asarray(lin.B4, dtype=float)[:, :1], state[list(IDX4)], float(np.asarray(lin.control)[0]),
            float(state[2]), _positive(na, "n_alpha (g/rad)"))


@dataclass(frozen=True)
class FeedbackDesign:
    """A PHR state feedback δ_PHR = δ_PHRe − K (x4 − x4e) at one trim, with its proof on A4: the one-point
    view of :func:`~flightdyn.qualities.feedback_batch.design_feedback`, with the targets' reasons.

    Attributes
    ----------
    K : ndarray, shape (4,)
        Gains [k_Va (rad s/m), k_α (rad/rad), k_θ (rad/rad), k_q (rad s/rad)], real.
    targets : TargetPoles
        The target poles and how they were chosen.
    closed_loop_eigenvalues : ndarray, complex, shape (4,)
        Eigenvalues of A4 − B4[:, :1] K, sorted as the targets.
    open_loop_eigenvalues : ndarray, complex, shape (4,)
        Eigenvalues of A4, same order.
    closed_loop_matrix : ndarray, shape (4, 4)
        A4 − B4[:, :1] K.
    levels_before, levels_after : HandlingLevels
        Open- and closed-loop levels in ``category`` (same n/α).
    category : str
    n_alpha : float
        n/α, g per rad.
    placement_error : float
        max |closed-loop eigenvalue − target|, s⁻¹.
    method : str
        ``"acker"`` or ``"place"``.
    state_trim : ndarray, shape (4,)
        x4e = [V_a, α, θ, q] at the trim (SI).
    dphr_trim : float
        δ_PHRe, rad.
    """

    K: np.ndarray
    targets: TargetPoles
    closed_loop_eigenvalues: np.ndarray
    open_loop_eigenvalues: np.ndarray
    closed_loop_matrix: np.ndarray
    levels_before: HandlingLevels
    levels_after: HandlingLevels
    category: str
    n_alpha: float
    placement_error: float
    method: str
    state_trim: np.ndarray
    dphr_trim: float

    @property
    def target_poles(self) -> np.ndarray:
        """The target poles, s⁻¹ (shape (4,))."""
        return self.targets.poles

    @property
    def level1(self) -> bool:
        """True when the closed loop is Level 1 on every criterion."""
        return bool(self.levels_after.overall == 1)

    def dphr(self, x4):
        """The commanded δ_PHR (rad) at states ``x4`` (..., 4): δ_PHRe − K (x4 − x4e).

        Parameters
        ----------
        x4 : array_like, shape (..., 4)
            [V_a (m/s), α (rad), θ (rad), q (rad/s)].

        Returns
        -------
        float or ndarray
            Shape ``x4.shape[:-1]``; not clipped (SPEC decision 6).
        """
        x = np.asarray(x4, dtype=float)
        if x.shape[-1:] != (4,):
            raise InputError(f"x4 has shape {x.shape}: it must be (..., 4) = [V_a, alpha, theta, q]")
        out = self.dphr_trim - (x - self.state_trim) @ self.K
        return out.item() if np.ndim(out) == 0 else out


def level1_targets(system, *, category: str = DEFAULT_CATEGORY, n_alpha=None, sp_zeta: float = SP_ZETA,
                   ph_zeta_min: float = PH_ZETA_MIN, cap_margin: float = CAP_MARGIN,
                   wn_margin: float = WN_MARGIN) -> TargetPoles:
    """Level 1 target poles picked from the open-loop modes of A4 by the rule of the module docstring.

    Parameters
    ----------
    system : TrimResult or LinearModel
        One point; with a LinearModel, ``n_alpha`` is required.
    category : {"A", "B", "C"}, optional
        MIL-F-8785C flight-phase category; default B.
    n_alpha : float, optional
        n/α, g per rad (default: from the trim).
    sp_zeta : float, optional
        Short-period target damping (default 0.7; must be Level 1 in ``category``).
    ph_zeta_min : float, optional
        Lowest phugoid target damping (default 0.1; 0.04–0.9).
    cap_margin : float, optional
        Factor (>= 1) by which a moved CAP lies inside the Level 1 band (default 1.5).
    wn_margin : float, optional
        Factor (>= 1) above the Level 1 ω_sp minimum of categories A and C (default 1.1).

    Returns
    -------
    TargetPoles

    Raises
    ------
    InputError
        For bad options or input.
    DesignError
        When no Level 1 target exists by the rule.

    References
    ----------
    Seed 000 §6, session 3, Q5; SPEC decisions 10, 11; MIL-F-8785C §3.2.1.2, §3.2.2.1.1, §3.2.2.1.2.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> t = level1_targets(tr, category="A")
    >>> round(t.sp_wn, 3), t.sp_zeta, round(t.ph_zeta, 2)
    (2.582, 0.7, 0.1)
    """
    cat = check_category(category)
    opts = check_rule_options(cat, sp_zeta, ph_zeta_min, cap_margin, wn_margin)
    a4, _, _, _, va, na = _resolve(system, n_alpha)
    return _targets(np.linalg.eigvals(a4), na, va, cat, None, opts)


def design_phr_feedback(system, *, category: str = DEFAULT_CATEGORY, targets=None, n_alpha=None,
                        sp_zeta: float = SP_ZETA, ph_zeta_min: float = PH_ZETA_MIN, cap_margin: float = CAP_MARGIN,
                        wn_margin: float = WN_MARGIN, method: str = "acker") -> FeedbackDesign:
    """Design K for δ_PHR = δ_PHRe − K (x4 − x4e) by pole placement on (A4, B4[:, :1]).

    Parameters
    ----------
    system, category, n_alpha
        The point, its flight-phase category and n/α, as for :func:`level1_targets`.
    targets : array_like of 4 complex, or mapping, optional
        Explicit target poles (s⁻¹, conjugate pairs, distinct), or
        ``{"short_period": (wn, zeta), "phugoid": (wn, zeta)}`` (rad/s, 1; a missing mode is
        chosen by the rule). Default: :func:`level1_targets`.
    sp_zeta, ph_zeta_min, cap_margin, wn_margin : float, optional
        Options of the target rule, see :func:`level1_targets`.
    method : {"acker", "place"}, optional
        Ackermann's formula (default, :func:`~flightdyn.qualities.feedback_batch.acker_batch`) or scipy's
        ``place_poles`` (YT, what ``control.place`` calls): the same gains to 1e-12 on the seed's points.

    Returns
    -------
    FeedbackDesign

    Raises
    ------
    InputError
        For bad input or options.
    DesignError
        When (A4, b) is not controllable, no Level 1 target exists, or placement misses.

    References
    ----------
    Seed 000 §6, session 3, Q5; SPEC decision 11.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> d = design_phr_feedback(tr)
    >>> d.level1, bool(d.placement_error < 1e-8), d.K.shape
    (True, True, (4,))
    >>> round(d.dphr(d.state_trim) - d.dphr_trim, 12)
    0.0
    """
    cat = check_category(category)
    opts = check_rule_options(cat, sp_zeta, ph_zeta_min, cap_margin, wn_margin)
    check_method(method)
    a4, b, x4e, dphr_e, va, na = _resolve(system, n_alpha)
    tgt = _targets(sort_eigenvalues(np.linalg.eigvals(a4)), na, va, cat, targets, opts)
    d = design_feedback(a4, b[:, 0], n_alpha=na, va=va, category=cat, options=opts, poles=tgt.poles, method=method)
    if not d.designed:
        raise DesignError(str(d.reason))
    return FeedbackDesign(K=d.K, targets=tgt, closed_loop_eigenvalues=d.closed_loop_eigenvalues,
                          open_loop_eigenvalues=d.open_loop_eigenvalues, closed_loop_matrix=a4 - b @ d.K[None, :],
                          levels_before=d.levels_before, levels_after=d.levels_after, category=cat, n_alpha=na,
                          placement_error=float(d.placement_error), method=method, state_trim=x4e, dphr_trim=dphr_e)


@dataclass(frozen=True)
class GridFeedback:
    """PHR feedback designed at every point of a trim grid that needs one.

    Arrays have the grid shape ``shape`` (dims ``dims``), with a trailing axis of 4 where noted.

    Attributes
    ----------
    category : str
    dims : tuple of str
        Dims of the grid (those of ``ds["status"]``).
    coords : dict
        Coordinate values of ``dims``.
    candidate : ndarray of bool
        Status in the selected statuses and overall level > 1 open loop: a design was attempted.
    designed : ndarray of bool
        A design succeeded.
    K : ndarray, shape (..., 4)
        Gains (NaN where not designed).
    target_poles, closed_loop_eigenvalues : ndarray, complex, shape (..., 4)
        NaN where not designed.
    levels_before : HandlingLevels
        Open-loop levels (level 0: no equilibrium).
    levels_after : HandlingLevels
        Closed-loop levels where designed, open-loop levels elsewhere.
    failures : tuple of (tuple of int, str)
        Grid index and message of each candidate whose design failed.
    statuses : tuple of str
        Trim statuses that were candidates.
    """

    category: str
    dims: tuple[str, ...]
    coords: dict
    candidate: np.ndarray
    designed: np.ndarray
    K: np.ndarray
    target_poles: np.ndarray
    closed_loop_eigenvalues: np.ndarray
    levels_before: HandlingLevels
    levels_after: HandlingLevels
    failures: tuple
    statuses: tuple[str, ...]

    @property
    def n_candidates(self) -> int:
        """Number of points that failed Level 1 open loop (designs attempted)."""
        return int(self.candidate.sum())

    @property
    def n_designed(self) -> int:
        """Number of successful designs."""
        return int(self.designed.sum())

    @property
    def all_level1(self) -> bool:
        """True when every candidate was designed and is Level 1 closed loop."""
        after = np.asarray(self.levels_after.overall)
        return bool(self.n_designed == self.n_candidates and np.all(after[self.candidate] == 1))

    def to_dataset(self):
        """The result as an ``xarray.Dataset`` on the grid's dims (complex split into real/imag).

        Returns
        -------
        xarray.Dataset
            Variables ``candidate``, ``designed``, ``K`` (dim ``gain``), ``target_poles_real/imag``,
            ``closed_loop_eigenvalues_real/imag`` (dim ``eig``), ``level_before``, ``level_after``.
        """
        import xarray as xr

        d = self.dims
        data = {
            "candidate": (d, self.candidate),
            "designed": (d, self.designed),
            "K": (d + ("gain",), self.K),
            "level_before": (d, np.asarray(self.levels_before.overall)),
            "level_after": (d, np.asarray(self.levels_after.overall)),
        }
        for name in ("target_poles", "closed_loop_eigenvalues"):
            value = getattr(self, name)
            data[f"{name}_real"] = (d + ("eig",), value.real)
            data[f"{name}_imag"] = (d + ("eig",), value.imag)
        ds = xr.Dataset(data, coords={**self.coords, "gain": list(GAIN_NAMES), "eig": np.arange(4)})
        ds["K"].attrs.update(long_name="PHR feedback gains, dphr = dphr_e - K (x4 - x4e)",
                             units=", ".join(GAIN_UNITS))
        for name in ("level_before", "level_after"):
            ds[name].attrs.update(long_name=f"overall handling level ({name.split('_')[1]} feedback), "
                                            f"MIL-F-8785C category {self.category}",
                                  flag_meanings="0 not assessed, 1-3 level, 4 worse than level 3")
        ds.attrs.update(category=self.category, source="flightdyn.qualities.control_design.design_grid_feedback")
        return ds


def design_grid_feedback(ds, *, category: str = DEFAULT_CATEGORY, aircraft=None, statuses=(Status.OK,),
                         sp_zeta: float = SP_ZETA, ph_zeta_min: float = PH_ZETA_MIN, cap_margin: float = CAP_MARGIN,
                         wn_margin: float = WN_MARGIN, method: str = "acker") -> GridFeedback:
    """Design the PHR feedback at every grid point whose status is ``ok`` and that fails Level 1.

    The levels and the designs are batched over the grid (:func:`~flightdyn.qualities.feedback_batch.design_feedback`).

    Parameters
    ----------
    ds : xarray.Dataset
        From ``flightdyn.trim_grid(..., include_matrices=True)`` (needs ``A`` and ``B``).
    category : {"A", "B", "C"}, optional
        MIL-F-8785C flight-phase category; default B.
    aircraft : Aircraft or sequence of Aircraft
        The dataset's aircraft, for n/α (:func:`flightdyn.qualities.handling.grid_n_per_alpha`).
    statuses : sequence of str, optional
        Trim statuses whose points are candidates (default ``(Status.OK,)``, the seed's question).
    sp_zeta, ph_zeta_min, cap_margin, wn_margin : float, optional
        Options of the target rule, see :func:`level1_targets`.
    method : {"acker", "place"}, optional
        Placement routine, as for :func:`design_phr_feedback`.

    Returns
    -------
    GridFeedback
        A failed design is recorded in ``failures`` instead of raising.

    Raises
    ------
    InputError
        For a dataset without matrices or bad options.

    References
    ----------
    Seed 000 §6, session 3, Q5 ("pour les points de trim proposés … réaliser un retour d'état");
    SPEC decisions 10, 11.

    Examples
    --------
    >>> import flightdyn as fd
    >>> a320 = fd.get_aircraft("A320")
    >>> g = design_grid_feedback(fd.trim_grid(a320, include_matrices=True), aircraft=a320)
    >>> g.n_candidates == g.n_designed, g.all_level1
    (True, True)
    """
    cat = check_category(category)
    opts = check_rule_options(cat, sp_zeta, ph_zeta_min, cap_margin, wn_margin)
    check_method(method)
    if "A" not in ds.variables or "B" not in ds.variables:
        raise InputError("the dataset has no A, B: call flightdyn.trim_grid(..., include_matrices=True)")
    stats = (statuses,) if isinstance(statuses, str) else tuple(statuses)
    if not stats or any(s not in EQUILIBRIUM_STATUSES for s in stats):
        raise InputError(f"statuses = {statuses!r} is not allowed: choose among {list(EQUILIBRIUM_STATUSES)}")
    dims = tuple(ds["status"].dims)
    shape = ds["status"].shape
    before = handling_from_grid(ds, category=cat, aircraft=aircraft)
    na = grid_n_per_alpha(ds, aircraft=aircraft)
    a_full = np.asarray(ds["A"].transpose(*dims, "row", "col").values, dtype=float)
    b_full = np.asarray(ds["B"].transpose(*dims, "row", "input").values, dtype=float)
    idx = list(IDX4)
    a4 = a_full[..., idx, :][..., :, idx]
    b1 = b_full[..., idx, :1]
    va = np.broadcast_to(np.asarray(ds["va"].broadcast_like(ds["status"]).transpose(*dims).values, dtype=float), shape)
    eig_all = np.asarray(ds["eigenvalues"].transpose(*dims, "eig").values, dtype=complex)
    candidate = np.isin(np.asarray(ds["status"].values), stats) & (np.asarray(before.overall).reshape(shape) > 1)
    designed = np.zeros(shape, dtype=bool)
    gains = np.full(shape + (4,), np.nan)
    poles = np.full(shape + (4,), np.nan + 0j)
    eig_cl = np.full(shape + (4,), np.nan + 0j)
    where = np.nonzero(candidate)
    d = design_feedback(a4[where], b1[where][:, :, 0], n_alpha=na[where], va=va[where], category=cat, options=opts,
                        method=method)
    designed[where] = d.designed
    gains[where] = d.K
    poles[where] = np.where(d.designed[:, None], d.target_poles, np.nan)
    eig_cl[where] = d.closed_loop_eigenvalues
    failures = [(tuple(int(i) for i in index), str(why))
                for index, why, done in zip(zip(*where), d.reason, d.designed) if not done]
    eig_after = np.where(designed[..., None], eig_cl, eig_all)
    assessed = np.isin(np.asarray(ds["status"].values), EQUILIBRIUM_STATUSES)
    after = levels_from_eigenvalues(eig_after, na, cat, assessed=assessed)
    coords = {d: ds[d].values for d in dims if d in ds.coords}
    return GridFeedback(category=cat, dims=dims, coords=coords, candidate=candidate, designed=designed, K=gains,
                        target_poles=poles, closed_loop_eigenvalues=eig_cl, levels_before=before, levels_after=after,
                        failures=tuple(failures), statuses=stats)
