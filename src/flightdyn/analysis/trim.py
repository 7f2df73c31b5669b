"""Trim: equilibrium of eq. (3) at a flight condition, for single points and whole grids.

The three unknowns are α, δ_PHR and δ_th. Two of the equations are solved in closed form
(SPEC decision 4, seed session 1 Q4):

- q̇ = 0  ⇔  C_m = 0, linear in δ_PHR: δ_PHRe(α) (eq. (75));
- V̇ = 0  ⇔  F cos α = D + m g sin γ: F(α) = (D + m g sin γ) / cos α, then δ_th = F / F_max (24);

which leaves one scalar equation in α, the lift balance of α̇ = 0:

    H(α) = L(α) + F(α) sin α = n m g cos γ.

H is the *trimmed lift*; the stall term (59) makes it, and the trimmed lift coefficient C_Le,
peak. With δ_PHRe linear in α, H is an explicit function of α whose first two derivatives are
written in closed form (:class:`_Balance`). The front side ends at the peak of C_Le (closed form)
or at the first peak of H if that comes first (a coarse scan of dH/dα and a bracketed Newton
iteration on dH/dα = 0); the solver reports ``no-equilibrium`` where H at the end of the front
side is below the lift required. Otherwise it solves H(α) = n m g cos γ on the front side by a bracketed Newton
iteration, all points at once. Nothing is looped over points in Python. The returned values are
then evaluated with the model functions themselves, and the residual of eq. (3) is checked.

For a load factor n ≠ 1 with a pitch rate q (a coordinated turn, SPEC decision 12), the same
three balances are solved with L, D and M evaluated at that q; the state is then a quasi-steady
turn condition, not an equilibrium of the purely longitudinal eq. (3).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np

from flightdyn.core import display
from flightdyn.core.checks import check_range
from flightdyn.model.aerodynamics import drag_coefficient, lift_coefficient, trim_dphr
from flightdyn.model.aircraft import Aircraft, Configuration, configure
from flightdyn.model.registry import get_aircraft
from flightdyn.model.atmosphere import _density, _speed_of_sound, check_altitude
from flightdyn.core.constants import ALPHA0, C_D0, C_LTQ, C_M0, C_STALL, DEPSILON_DALPHA, G0, N_STALL
from flightdyn.model.dynamics import state_derivative
from flightdyn.core.errors import InputError
from flightdyn.model.propulsion import thrust_lapse

# ``idle-limited`` (δ_th < 0 needed, only possible in a descent) and ``not-converged`` (never seen
# on the seed's envelope) extend SPEC decision 4's statuses.
from flightdyn.core.status import EQUILIBRIUM_STATUSES, STATUSES, Status  # noqa: E402, F401  (re-exported)

#: Search interval for α on the front side, rad.
ALPHA_SEARCH_LOW = ALPHA0 - np.deg2rad(10.0)
ALPHA_SEARCH_HIGH = np.deg2rad(40.0)
#: Step of the coarse scan of dE/dα that brackets the first peak of the trimmed lift, rad.
ALPHA_SCAN_STEP = np.deg2rad(2.0)
#: Convergence of the bracketed Newton iterations on α, relative (a step of 1e-14 rad moves the
#: residual of α̇ by ~1e-14 s⁻¹, far below RESIDUAL_TOL).
NEWTON_XTOL = 1e-14
#: Residual below which a point is an equilibrium (SPEC decision 4), SI units.
RESIDUAL_TOL = 1e-9


@dataclass(frozen=True, repr=False)
class TrimResult(display.Displayed):
    """Trim of one point or a batch of points (arrays of a common shape).

    Attributes
    ----------
    status : str or ndarray of str
        One of :data:`STATUSES` per point (SPEC decision 4).
    alpha, dphr, dth : float or ndarray
        α_e (rad), δ_PHRe (rad), δ_th,e (1); NaN where there is no equilibrium.
    va, mach, altitude, gamma, load_factor, pitch_rate : float or ndarray
        The flight condition: V_a (m/s), Mach, h (m), γ (rad), n, q (rad/s).
    state : ndarray, shape (..., 6)
        x_e = [0, h, V_a, α_e, θ_e = α_e + γ, q].
    control : ndarray, shape (..., 2)
        u_e = [δ_PHRe, δ_th,e].
    residual : float or ndarray
        max |r| over the trim equations (components 3, 4, 6 of f for level flight), SI.
    cl : float or ndarray
        Trimmed lift coefficient C_Le.
    max_trimmed_lift_ratio : float or ndarray
        Trimmed lift H = L + F sin α at the end of the front side over the lift required: below 1
        means no equilibrium.
    alpha_max : float or ndarray
        α at the end of the front side (the peak of C_Le, or of H if earlier), rad.
    configuration : Configuration
    aircraft : Aircraft or None
    """

    status: object
    alpha: object
    dphr: object
    dth: object
    va: object
    mach: object
    altitude: object
    gamma: object
    load_factor: object
    pitch_rate: object
    state: np.ndarray
    control: np.ndarray
    residual: object
    cl: object
    max_trimmed_lift_ratio: object
    alpha_max: object
    configuration: Configuration
    aircraft: Aircraft | None = None

    @property
    def success(self):
        """True where an equilibrium exists (status ok, thrust-limited or idle-limited)."""
        return np.isin(self.status, EQUILIBRIUM_STATUSES) if np.ndim(self.status) else self.status in EQUILIBRIUM_STATUSES

    @property
    def mass(self):
        """Aircraft mass m, kg (eq. (8))."""
        return _scalar(self.configuration.mass)


def _scalar(value):
    arr = np.asarray(value)
    if arr.ndim == 0:
        return arr.item()
    return arr


def _trimmed_balance(alpha, cfg, rho, va, gamma, load_factor, pitch_rate):
    """Lift excess H(α) − n m g cos γ (N) and the matching δ_PHRe, F, C_L at α."""
    dphr = trim_dphr(alpha, pitch_rate, va, cfg)
    qbar_s = 0.5 * rho * va * va * cfg.wing_area
    cl = lift_coefficient(alpha, dphr, pitch_rate, va, cfg)
    drag = qbar_s * drag_coefficient(alpha, dphr, pitch_rate, va, cfg)
    weight = cfg.mass * G0
    force = (drag + weight * np.sin(gamma)) / np.cos(alpha)
    excess = qbar_s * cl + force * np.sin(alpha) - load_factor * weight * np.cos(gamma)
    return excess, dphr, force, cl


class _Balance(NamedTuple):
    """The lift excess as an explicit function of α (per point), eqs. (59), (71)–(75) expanded.

    With δ_PHR = δ_PHRe(α) = d0 + d1 α (C_m = 0, linear in α), C_L = c0 + c1 α − k |α − α0|^N,
    C_D = e0 + e1 α + e2 α² (C_Lw and C_Lt are linear in α), and

        E(α) = q̄S (c0 + c1 α − k |α − α0|^N) + (q̄S C_D(α) + W sin γ) tan α − n W cos γ,

    which is :func:`_trimmed_balance`'s excess, term for term, with E' and E'' in closed form.
    """

    qs: np.ndarray
    c0: np.ndarray
    c1: np.ndarray
    e0: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    w_sin: np.ndarray
    required: np.ndarray


_STALL_K = C_STALL * (180.0 / np.pi) ** N_STALL


def _balance(cfg, rho, va, gamma, load_factor, pitch_rate) -> _Balance:
    qs = 0.5 * rho * va * va * cfg.wing_area
    weight = cfg.mass * G0
    q_arm = pitch_rate * cfg.tail_arm / va
    d1 = -cfg.cm_alpha / cfg.cm_dphr
    d0 = -(C_M0 - cfg.cm_alpha * ALPHA0 + cfg.cm_q * q_arm) / cfg.cm_dphr
    c0 = cfg.cl0 + cfg.cl_dphr * d0 + cfg.cl_q * pitch_rate / va
    c1 = cfg.cl_alpha + cfg.cl_dphr * d1
    w1, w0 = cfg.cl_w_alpha, -cfg.cl_w_alpha * ALPHA0
    u1 = cfg.cl_t_alpha * (1.0 - DEPSILON_DALPHA + d1)
    u0 = cfg.cl_t_alpha * (DEPSILON_DALPHA * ALPHA0 + d0 + C_LTQ * q_arm)
    p, pt, r = 1.0 / (np.pi * cfg.aspect_ratio), 1.0 / (np.pi * cfg.tail_aspect_ratio), cfg.area_ratio
    e0 = C_D0 + p * w0 * w0 + r * pt * u0 * u0 + r * p * u0 * w0
    e1 = 2.0 * p * w0 * w1 + 2.0 * r * pt * u0 * u1 + r * p * (u0 * w1 + u1 * w0)
    e2 = p * w1 * w1 + r * pt * u1 * u1 + r * p * u1 * w1
    return _Balance(qs, c0, c1, e0, e1, e2, weight * np.sin(gamma), load_factor * weight * np.cos(gamma))


def _balance_terms(alpha, b: _Balance, order: int):
    """E(α) and, up to ``order``, E'(α) and E''(α) of :class:`_Balance`."""
    x = alpha - ALPHA0
    ax = np.abs(x)
    t = np.tan(alpha)
    cd = b.e0 + (b.e1 + b.e2 * alpha) * alpha
    drag_term = b.qs * cd + b.w_sin
    value = b.qs * (b.c0 + b.c1 * alpha - _STALL_K * ax**N_STALL) + drag_term * t - b.required
    if order == 0:
        return value
    sec2 = 1.0 + t * t
    dcd = b.e1 + 2.0 * b.e2 * alpha
    first = b.qs * (b.c1 - _STALL_K * N_STALL * ax ** (N_STALL - 1.0) * np.sign(x) + dcd * t) + drag_term * sec2
    if order == 1:
        return value, first
    second = (-b.qs * _STALL_K * N_STALL * (N_STALL - 1.0) * ax ** (N_STALL - 2.0) + 2.0 * b.qs * b.e2 * t
              + 2.0 * b.qs * dcd * sec2 + 2.0 * drag_term * sec2 * t)
    return value, first, second


def _bracketed_newton(lo, hi, fun, active, *, ftol, iterations: int = 100):
    """Root of ``fun`` in [lo, hi] (fun(lo) > 0 > fun(hi) or the reverse), Newton kept in the bracket.

    ``fun(x)`` returns (value, derivative). A Newton step that leaves the bracket is replaced by
    bisection; a point has converged when its Newton step, or its bracket, is below
    :data:`NEWTON_XTOL` (relative to max(1, |x|)), or |value| <= ``ftol`` (the round-off floor of
    the function: near the peak of the trimmed lift the root cannot be located more finely).
    All points at once; returns (root, converged).
    """
    f_lo = fun(lo)[0]
    x = 0.5 * (lo + hi)
    converged = ~active
    for _ in range(iterations):
        f, df = fun(x)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = f / df
        tol = NEWTON_XTOL * np.maximum(1.0, np.abs(x))
        converged = converged | (np.abs(step) <= tol) | (np.abs(hi - lo) <= tol) | (np.abs(f) <= ftol)
        if converged.all():
            break
        same = np.sign(f) == np.sign(f_lo)
        lo = np.where(same, x, lo)
        hi = np.where(same, hi, x)
        newton = x - step
        inside = np.isfinite(newton) & (newton >= np.minimum(lo, hi)) & (newton <= np.maximum(lo, hi))
        x = np.where(converged, x, np.where(inside, newton, 0.5 * (lo + hi)))
    if not converged.all():  # the last step may have closed the bracket
        converged = converged | (np.abs(hi - lo) <= NEWTON_XTOL * np.maximum(1.0, np.abs(x)))
    return x, converged


def _front_side(b: _Balance, shape):
    """End of the front side and the front-side root of E = 0, all points at once.

    The front side (SPEC decision 4) ends at the peak of the trimmed lift coefficient
    C_Le(α) = c0 + c1 α − k |α − α0|^N, α_CL = α0 + (c1 / (k N))^(1/(N−1)), or at the first peak
    of the trimmed lift H = L + F sin α if that comes first (E' = 0, found by a coarse scan and a
    bracketed Newton iteration); below it E increases, so the root is unique.
    """
    grid = np.arange(ALPHA0, ALPHA_SEARCH_HIGH + 0.5 * ALPHA_SCAN_STEP, ALPHA_SCAN_STEP)
    slopes = _balance_terms(grid.reshape((-1,) + (1,) * len(shape)), b, 1)[1]
    falling = slopes < 0
    has = falling.any(axis=0)
    k = np.where(has, falling.argmax(axis=0), len(grid) - 1)
    lo, hi = grid[np.maximum(k - 1, 0)], grid[k]
    degenerate = has & (k == 0)  # the trimmed lift does not rise at all from α0
    # Round-off floors: E' and E are sums of terms of size q̄S C_Lα and of the lift required.
    floor = 1e-13 * b.qs * np.abs(b.c1)
    peak, peak_ok = _bracketed_newton(lo, hi, lambda a: _balance_terms(a, b, 2)[1:], has & ~degenerate, ftol=floor)
    peak = np.where(has & ~degenerate, peak, np.where(degenerate, ALPHA0, ALPHA_SEARCH_HIGH))
    alpha_cl = np.where(b.c1 > 0, ALPHA0 + (np.maximum(b.c1, 0.0) / (_STALL_K * N_STALL)) ** (1.0 / (N_STALL - 1.0)), ALPHA0)
    limit = np.minimum(peak, alpha_cl)
    low = np.full(shape, ALPHA_SEARCH_LOW)
    exists = (_balance_terms(limit, b, 0) >= 0) & (_balance_terms(low, b, 0) < 0)
    root, root_ok = _bracketed_newton(low, limit, lambda a: _balance_terms(a, b, 1), exists,
                                      ftol=1e-13 * np.abs(b.required))
    return limit, root, exists, root_ok & (peak_ok | ~has)


def trim_residual(state, control, cfg: Configuration, *, load_factor=1.0):
    """Residual of the trim equations, components (3, 4, 6) of f, shape (..., 3), SI.

    For level or climbing flight (n = 1, q = 0) this is exactly [V̇_a, α̇, q̇] of eq. (3).
    For a turn trim with load factor n and pitch rate q, component 4 is the lift balance
    α̇ − q + (n − 1) g cos γ / V_a, zero when L + F sin α = n m g cos γ.
    """
    f = state_derivative(state, control, cfg)
    va, alpha, theta, q = state[..., 2], state[..., 3], state[..., 4], state[..., 5]
    lift_balance = f[..., 3] - q + (load_factor - 1.0) * G0 * np.cos(theta - alpha) / va
    return np.stack([f[..., 2], lift_balance, f[..., 5]], axis=-1)


def solve_trim(cfg: Configuration, altitude, va, *, gamma=0.0, load_factor=1.0, pitch_rate=0.0):
    """Trim all points of a broadcast batch at once (no input checks: see :func:`trim`).

    Parameters
    ----------
    cfg : Configuration
        Coefficients; its fields broadcast with the flight condition.
    altitude, va : array_like
        h (m) and V_a (m/s).
    gamma, load_factor, pitch_rate : array_like
        γ (rad), n, q (rad/s).

    Returns
    -------
    dict
        Arrays of the common shape: ``status``, ``alpha``, ``dphr``, ``dth``, ``residual``,
        ``cl``, ``state``, ``control``, ``max_trimmed_lift_ratio``, ``alpha_max``.
    """
    shape = np.broadcast_shapes(
        np.shape(altitude), np.shape(va), np.shape(gamma), np.shape(load_factor), np.shape(pitch_rate), cfg.shape
    )
    h = np.broadcast_to(np.asarray(altitude, dtype=float), shape)
    va = np.broadcast_to(np.asarray(va, dtype=float), shape)
    gamma = np.broadcast_to(np.asarray(gamma, dtype=float), shape)
    n = np.broadcast_to(np.asarray(load_factor, dtype=float), shape)
    q = np.broadcast_to(np.asarray(pitch_rate, dtype=float), shape)
    cfg = cfg.reshape(shape)
    rho = _density(h)
    mach = va / _speed_of_sound(h)
    args = (cfg, rho, va, gamma, n, q)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        balance = _balance(*args)
        alpha_peak, alpha, exists, converged = _front_side(balance, shape)
        required = balance.required
        excess_peak = _balance_terms(alpha_peak, balance, 0)
    alpha = np.where(exists, alpha, np.nan)

    with np.errstate(invalid="ignore"):  # NaN where there is no equilibrium
        _, dphr, force, cl = _trimmed_balance(alpha, *args)
        dth = force / (cfg.max_thrust * thrust_lapse(rho, mach))
        theta = alpha + gamma
        state = np.stack([np.zeros(shape), h, va, alpha, theta, q], axis=-1)
        control = np.stack([dphr, dth], axis=-1)
        residual = np.abs(trim_residual(state, control, cfg, load_factor=n)).max(axis=-1)

    status = np.full(shape, "no-equilibrium", dtype=object)
    ok_numbers = exists & converged & (residual < RESIDUAL_TOL)
    status[exists & ~ok_numbers] = "not-converged"
    status[ok_numbers] = "ok"
    status[ok_numbers & (dth > 1.0)] = "thrust-limited"
    status[ok_numbers & (dth < 0.0)] = "idle-limited"
    blank = ~ok_numbers
    nan = np.where(blank, np.nan, 1.0)
    return {
        "status": status.astype(str),
        "alpha": alpha * nan,
        "dphr": dphr * nan,
        "dth": dth * nan,
        "residual": residual * nan,
        "cl": cl * nan,
        "state": state * nan[..., None],
        "control": control * nan[..., None],
        "max_trimmed_lift_ratio": (excess_peak + required) / required,
        "alpha_max": alpha_peak,
        "va": va,
        "mach": mach,
        "altitude": h,
        "gamma": gamma,
        "load_factor": n,
        "pitch_rate": q,
        "configuration": cfg,
    }


#: Lowest Mach number accepted (≈ 17 m/s at sea level, far below any stall): below it the
#: equations divide by a speed that is nearly zero.
MACH_MIN = 0.05


def check_flight_condition(altitude, mach=None, va=None):
    """Validate (h, Mach or V_a) and return (h, V_a, Mach) as float arrays."""
    h = np.asarray(check_altitude(altitude), dtype=float)
    if (mach is None) == (va is None):
        raise InputError("give exactly one of mach (0 < M < 1) or va (true airspeed, m/s)")
    if mach is not None:
        m = np.asarray(check_range(mach, "Mach number", low=MACH_MIN, high=1.0, high_open=True,
                                   hint=f"the model is subsonic and airborne: {MACH_MIN:g} <= M < 1"), dtype=float)
        v = m * _speed_of_sound(h)
    else:
        v = np.asarray(check_range(va, "true airspeed V_a (m/s)", low=0.0, low_open=True), dtype=float)
        m = v / _speed_of_sound(h)
        check_range(m, "Mach number", low=MACH_MIN, high=1.0, high_open=True,
                    hint=f"the true airspeed gives a Mach number outside {MACH_MIN:g} <= M < 1 (subsonic, airborne)")
    return h, v, m


#: Largest |γ| a steady climb or descent may have, deg (the one limit for the library, CLI and web).
GAMMA_LIMIT_DEG = 45.0


def check_gamma(gamma) -> np.ndarray:
    """Check a flight-path angle γ (rad, any shape) against ``|γ| <= GAMMA_LIMIT_DEG``.

    Parameters
    ----------
    gamma : float or array_like
        Flight-path angle, rad.

    Returns
    -------
    ndarray
        ``gamma`` as a float array.

    Raises
    ------
    InputError
        Naming the value in degrees and the allowed range.

    Examples
    --------
    >>> float(check_gamma(0.05))
    0.05
    """
    rad = check_range(gamma, "flight-path angle gamma (rad)")
    check_range(np.rad2deg(np.real(rad)), "flight-path angle gamma (deg)", low=-GAMMA_LIMIT_DEG, high=GAMMA_LIMIT_DEG,
                hint=f"a steady climb or descent has |gamma| <= {GAMMA_LIMIT_DEG:g} deg")
    return np.asarray(rad, dtype=float)


def trim(
    aircraft: Aircraft | str,
    *,
    altitude,
    mach=None,
    va=None,
    static_margin,
    mass_coeff,
    gamma=0.0,
    load_factor=1.0,
    pitch_rate=0.0,
    tail_volume_scale=1.0,
) -> TrimResult:
    """Trim ``aircraft`` at a flight condition: α_e, δ_PHRe, δ_th,e and a status.

    Parameters
    ----------
    aircraft : Aircraft or str
        An aircraft or any name :func:`~flightdyn.get_aircraft` accepts.
    altitude : float or array_like
        Pressure altitude h_G, m (0–11 000).
    mach, va : float or array_like
        Exactly one: Mach number (0 < M < 1) or true airspeed V_a (m/s).
    static_margin : float or array_like
        m_s, eq. (78).
    mass_coeff : float or array_like
        k_m in [0.1, 1], eq. (8).
    gamma : float or array_like, optional
        Flight-path angle γ, rad (0: level flight; > 0 climb). |γ| < 45°.
    load_factor : float or array_like, optional
        n = lift / weight (1: straight flight; 1/cos φ in a coordinated turn). 0 < n <= 10.
    pitch_rate : float or array_like, optional
        Body pitch rate q held during the trim, rad/s (ω sin φ in a turn).
    tail_volume_scale : float, optional
        Multiplies V_t in C_mδ, C_mq (session 1, Q4). Default 1.

    Returns
    -------
    TrimResult
        Scalars for a single point, arrays of the broadcast shape otherwise.

    References
    ----------
    Seed 000, eqs. (3), (24), (59), (71), (75); SPEC decision 4.

    Examples
    --------
    >>> tr = trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> tr.status, tr.residual < 1e-9
    ('ok', True)
    """
    ac = get_aircraft(aircraft)
    h, v, _ = check_flight_condition(altitude, mach, va)
    gamma = check_gamma(gamma)
    n = check_range(load_factor, "load factor n", low=0.0, high=10.0, low_open=True)
    q = check_range(pitch_rate, "pitch rate q (rad/s)", low=-1.0, high=1.0)
    cfg = configure(ac, static_margin=static_margin, mass_coeff=mass_coeff, tail_volume_scale=tail_volume_scale)
    out = solve_trim(cfg, h, v, gamma=gamma, load_factor=n, pitch_rate=q)
    return result_from_solution(out, aircraft=ac)


def result_from_solution(out: dict, *, aircraft: Aircraft | None = None) -> TrimResult:
    """Wrap the arrays of :func:`solve_trim` in a :class:`TrimResult` (scalars for 0-d)."""
    fields = {k: (out[k] if k in ("state", "control", "configuration") else _scalar(out[k])) for k in out}
    return TrimResult(aircraft=aircraft, **fields)
