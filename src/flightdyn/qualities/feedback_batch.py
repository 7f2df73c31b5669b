"""The PHR feedback of many trims at once: batched Ackermann and the Level 1 rule over arrays.

:func:`acker_batch` is Ackermann's formula batched over (..., n, n) matrices;
:func:`design_phr_feedback_batch` applies the Level 1 target rule of
:mod:`flightdyn.qualities.pole_targets` to thousands of trims at once (same targets, same gains as
:func:`flightdyn.qualities.control_design.design_phr_feedback` to 1e-8).

References
----------
Seed 000 §6, session 3, Q5; SPEC decisions 10, 11; MIL-F-8785C §3.2.1.2, §3.2.2.1.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from flightdyn.analysis.linear import jacobians
from flightdyn.analysis.modes import modes_from_eigenvalues
from flightdyn.analysis.trim import TrimResult
from flightdyn.core.status import EQUILIBRIUM_STATUSES
from flightdyn.core.errors import InputError
from flightdyn.core.status import DEFAULT_CATEGORY
from flightdyn.model.aircraft import Configuration
from flightdyn.model.dynamics import IDX4
from flightdyn.qualities.control_design import PLACEMENT_TOL
from flightdyn.qualities.handling import check_category, n_per_alpha
from flightdyn.qualities.pole_targets import (
    CAP_MARGIN,
    PH_ZETA_MIN,
    SP_ZETA,
    WN_MARGIN,
    check_rule_options,
    level1_rule,
    sort_eigenvalues,
)


def flat_configuration(cfg: Configuration, shape: tuple[int, ...]) -> Configuration:
    """``cfg`` broadcast to ``shape`` and flattened to 1-d."""
    return Configuration(**{f.name: np.broadcast_to(getattr(cfg, f.name), shape).reshape(-1) for f in fields(cfg)})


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
    sp_zeta, ph_zeta_min, cap_margin, wn_margin = check_rule_options(cat, sp_zeta, ph_zeta_min, cap_margin, wn_margin)
    shape = np.shape(trim_result.status)
    n = int(np.prod(shape, dtype=int))
    state = np.asarray(trim_result.state, dtype=float).reshape(n, 6)
    control = np.asarray(trim_result.control, dtype=float).reshape(n, 2)
    cfg = flat_configuration(trim_result.configuration, shape)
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
        ol = sort_eigenvalues(np.linalg.eigvals(a4[g]))
        md = modes_from_eigenvalues(ol)
        rule = level1_rule(md.short_period.pair, md.phugoid.pair, n_alpha=n_alpha, va=va, category=cat,
                           sp_zeta=sp_zeta, ph_zeta_min=ph_zeta_min, cap_margin=cap_margin, wn_margin=wn_margin)
        sp, ph, phz, target = rule.sp_wn, rule.ph_wn, rule.ph_zeta, rule.poles
        sp_fail, ratio_fail = ~rule.sp_reachable, ~rule.ratio_ok
        k = acker_batch(a4[g], b1[g], target)
        closed = sort_eigenvalues(np.linalg.eigvals(a4[g] - b1[g][:, :, None] * np.nan_to_num(k)[:, None, :]))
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




__all__ = ["BatchFeedbackDesign", "acker_batch", "design_phr_feedback_batch"]
