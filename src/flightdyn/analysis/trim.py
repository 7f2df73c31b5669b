"""Trim: equilibrium of eq. (3) at a flight condition, for single points and whole grids.

The three unknowns are α, δ_PHR and δ_th. Two of the equations are solved in closed form
(SPEC decision 4, seed session 1 Q4):

- q̇ = 0  ⇔  C_m = 0, linear in δ_PHR: δ_PHRe(α) (eq. (75));
- V̇ = 0  ⇔  F cos α = D + m g sin γ: F(α) = (D + m g sin γ) / cos α, then δ_th = F / F_max (24);

which leaves one scalar equation in α, the lift balance of α̇ = 0:

    H(α) = L(α) + F(α) sin α = n m g cos γ.

H is the *trimmed lift* and E(α) = H(α) − n m g cos γ the *lift excess* the solver drives to
zero; the stall term (59) makes H, and the trimmed lift coefficient C_Le,
peak. With δ_PHRe linear in α, H is an explicit function of α
(:func:`flightdyn.model.equations.trimmed_excess`, the model equations themselves); its slope
comes from a complex step of that function. The front side ends at the peak of C_Le (closed form)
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


import numpy as np

from flightdyn.core import display
from flightdyn.core.checks import check_range
from flightdyn.model import equations as eq
from flightdyn.model.aircraft import Aircraft, Configuration, configure
from flightdyn.model.registry import get_aircraft
from flightdyn.model.atmosphere import check_altitude
from flightdyn.core.constants import ALPHA0, G0
from flightdyn.core.errors import InputError

# ``idle-limited`` (δ_th < 0 needed, only possible in a descent) and ``not-converged`` (never seen
# on the seed's envelope) extend SPEC decision 4's statuses.
from flightdyn.core.status import EQUILIBRIUM_STATUSES, Status  # noqa: E402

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
    """Trim of one point or a batch of points: every field an array of the batch shape, 0-d for one point.

    Attributes
    ----------
    status : ndarray of str
        One of :data:`STATUSES` per point (SPEC decision 4).
    alpha, dphr, dth : ndarray
        α_e (rad), δ_PHRe (rad), δ_th,e (1); NaN where there is no equilibrium.
    va, mach, altitude, gamma, load_factor, pitch_rate : ndarray
        The flight condition: V_a (m/s), Mach, h (m), γ (rad), n, q (rad/s).
    state : ndarray, shape (..., 6)
        x_e = [0, h, V_a, α_e, θ_e = α_e + γ, q].
    control : ndarray, shape (..., 2)
        u_e = [δ_PHRe, δ_th,e].
    residual : ndarray
        max |r| over the trim equations (components 3, 4, 6 of f for level flight), SI.
    cl : ndarray
        Trimmed lift coefficient C_Le.
    max_trimmed_lift_ratio : ndarray
        Trimmed lift H = L + F sin α at the end of the front side over the lift required: below 1
        means no equilibrium.
    alpha_max : ndarray
        α at the end of the front side (the peak of C_Le, or of H if earlier), rad.
    configuration : Configuration
    aircraft : Aircraft or None
    """

    status: np.ndarray
    alpha: np.ndarray
    dphr: np.ndarray
    dth: np.ndarray
    va: np.ndarray
    mach: np.ndarray
    altitude: np.ndarray
    gamma: np.ndarray
    load_factor: np.ndarray
    pitch_rate: np.ndarray
    state: np.ndarray
    control: np.ndarray
    residual: np.ndarray
    cl: np.ndarray
    max_trimmed_lift_ratio: np.ndarray
    alpha_max: np.ndarray
    configuration: Configuration
    aircraft: Aircraft | None = None

    @property
    def success(self):
        """True where an equilibrium exists (status ok, thrust-limited or idle-limited)."""
        return np.isin(self.status, EQUILIBRIUM_STATUSES)

    @property
    def mass(self):
        """Aircraft mass m, kg (eq. (8))."""
        return np.asarray(self.configuration.mass)

    def _table(self) -> display.Table:
        return display.trim_table(self)


#: Complex step h of the derivatives of the trimmed lift excess (dE/dα = Im E(α + i h) / h).
COMPLEX_STEP = 1e-30
#: Step of the central difference of dE/dα that gives d²E/dα² to the peak search, rad.
CURVATURE_STEP = 1e-6


def _excess(alpha, args):
    """E(α) of :func:`flightdyn.model.equations.trimmed_excess`, N."""
    return eq.trimmed_excess(alpha, *args)[0]


def _excess_slope(alpha, args):
    """(E, dE/dα) at α by one complex-step evaluation of the model."""
    z = eq.trimmed_excess(alpha + 1j * COMPLEX_STEP, *args)[0]
    return z.real, z.imag / COMPLEX_STEP


def _slope_curvature(alpha, args):
    """(dE/dα, d²E/dα²): the slope by complex step, its derivative by a central difference of it."""
    slope = _excess_slope(alpha, args)[1]
    up = _excess_slope(alpha + CURVATURE_STEP, args)[1]
    down = _excess_slope(alpha - CURVATURE_STEP, args)[1]
    return slope, (up - down) / (2.0 * CURVATURE_STEP)


def trimmed_lift_slope(args):
    """c1 = d(C_L at δ_PHRe(α))/dα without the stall term: the slope at α0, where the stall term is flat."""
    rho, va, gamma, n, q, p = args
    z = eq.trimmed_excess(ALPHA0 + 1j * COMPLEX_STEP + 0.0 * va, *args)[3]
    return z.imag / COMPLEX_STEP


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


def _front_side(args, shape):
    """End of the front side and the front-side root of E = 0, all points at once.

    The front side (SPEC decision 4) ends at the peak of the trimmed lift coefficient
    C_Le(α) (:func:`~flightdyn.model.equations.lift_peak_alpha`), or at the first peak of the
    trimmed lift H = L + F sin α if that comes first (E' = 0, found by a coarse scan and a
    bracketed Newton iteration); below it E increases, so the root is unique. E and its
    derivatives come from the model equations (:func:`~flightdyn.model.equations.trimmed_excess`).
    """
    rho, va, gamma, n, q, p = args
    grid = np.arange(ALPHA0, ALPHA_SEARCH_HIGH + 0.5 * ALPHA_SCAN_STEP, ALPHA_SCAN_STEP)
    slopes = _excess_slope(grid.reshape((-1,) + (1,) * len(shape)), args)[1]
    falling = slopes < 0
    has = falling.any(axis=0)
    k = np.where(has, falling.argmax(axis=0), len(grid) - 1)
    lo, hi = grid[np.maximum(k - 1, 0)], grid[k]
    degenerate = has & (k == 0)  # the trimmed lift does not rise at all from α0
    c1 = trimmed_lift_slope(args)
    qs = 0.5 * rho * va * va * p[eq.WING_AREA]
    required = n * p[eq.MASS] * G0 * np.cos(gamma)
    # Round-off floors: E' and E are sums of terms of size q̄S C_Lα and of the lift required.
    floor = 1e-13 * qs * np.abs(c1)
    peak, peak_ok = _bracketed_newton(lo, hi, lambda a: _slope_curvature(a, args), has & ~degenerate, ftol=floor)
    peak = np.where(has & ~degenerate, peak, np.where(degenerate, ALPHA0, ALPHA_SEARCH_HIGH))
    limit = np.minimum(peak, eq.lift_peak_alpha(c1))
    low = np.full(shape, ALPHA_SEARCH_LOW)
    exists = (_excess(limit, args) >= 0) & (_excess(low, args) < 0)
    root, root_ok = _bracketed_newton(low, limit, lambda a: _excess_slope(a, args), exists,
                                      ftol=1e-13 * np.abs(required))
    return limit, root, exists, root_ok & (peak_ok | ~has), required


def trim_residual(state, control, cfg: Configuration, *, load_factor=1.0):
    """Residual of the trim equations, components (3, 4, 6) of f, shape (..., 3), SI.

    For level or climbing flight (n = 1, q = 0) this is exactly [V̇_a, α̇, q̇] of eq. (3).
    For a turn trim with load factor n and pitch rate q, component 4 is the lift balance
    α̇ − q + (n − 1) g cos γ / V_a, zero when L + F sin α = n m g cos γ
    (:func:`flightdyn.model.equations.trim_residual`).
    """
    x, u = np.asarray(state), np.asarray(control)
    r = eq.trim_residual(x[..., 1], x[..., 2], x[..., 3], x[..., 4], x[..., 5], u[..., 0], u[..., 1], load_factor,
                         eq.params(cfg))
    shape = np.broadcast_shapes(*(np.shape(v) for v in r))
    return np.stack([np.broadcast_to(v, shape) for v in r], axis=-1)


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
    rho = eq.density(h)
    mach = va / eq.speed_of_sound(h)
    args = (rho, va, gamma, n, q, eq.params(cfg))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        alpha_peak, alpha, exists, converged, required = _front_side(args, shape)
        excess_peak = _excess(alpha_peak, args)
    alpha = np.where(exists, alpha, np.nan)

    with np.errstate(invalid="ignore"):  # NaN where there is no equilibrium
        _, dphr, force, cl = eq.trimmed_excess(alpha, *args)
        dth = eq.trim_throttle(force, rho, mach, eq.params(cfg))
        theta = alpha + gamma
        state = np.stack([np.zeros(shape), h, va, alpha, theta, q], axis=-1)
        control = np.stack([dphr, dth], axis=-1)
        residual = np.abs(trim_residual(state, control, cfg, load_factor=n)).max(axis=-1)

    status = np.full(shape, Status.NO_EQUILIBRIUM.value, dtype=object)
    ok_numbers = exists & converged & (residual < RESIDUAL_TOL)
    status[exists & ~ok_numbers] = Status.NOT_CONVERGED.value
    status[ok_numbers] = Status.OK.value
    status[ok_numbers & (dth > 1.0)] = Status.THRUST_LIMITED.value
    status[ok_numbers & (dth < 0.0)] = Status.IDLE_LIMITED.value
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
        v = m * eq.speed_of_sound(h)
    else:
        v = np.asarray(check_range(va, "true airspeed V_a (m/s)", low=0.0, low_open=True), dtype=float)
        m = v / eq.speed_of_sound(h)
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
        Arrays of the broadcast shape (0-d for a single point).

    References
    ----------
    Seed 000, eqs. (3), (24), (59), (71), (75); SPEC decision 4.

    Examples
    --------
    >>> tr = trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> str(tr.status), bool(tr.residual < 1e-9)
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
    fields = {k: (out[k] if k == "configuration" else np.asarray(out[k])) for k in out}
    return TrimResult(aircraft=aircraft, **fields)
