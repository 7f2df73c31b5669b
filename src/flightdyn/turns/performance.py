"""Turn limits of an aircraft: the steepest coordinated level turn the model can hold.

In a coordinated level turn at bank φ and true airspeed V (SPEC decision 12, seed 001 §1),

    n = 1 / cos φ,    ω = g tan φ / V,    q = ω sin φ,

and the core trim (:func:`flightdyn.analysis.trim.trim` with ``load_factor=n, pitch_rate=q``) says whether
the aircraft can hold it: ``ok``, ``thrust-limited`` (δ_th > 1 needed) or ``no-equilibrium``
(the lift needed exceeds the maximum trimmed lift: the stall). As φ grows, n and the induced drag
grow, so δ_th rises and the lift margin falls. This module finds, for whole arrays of flight
conditions at once, the largest bank before each limit by bisection on φ — every point of the
batch bisected together, one trim call per iteration for both limits — and the matching minimum
radius and maximum rate. The aircraft model uses standard gravity (SPEC decision 1), and so do
the turn relations here. The chart of these limits is
:func:`flightdyn.plotting.turns.plot_turn_performance`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.analysis.trim import check_flight_condition, trim
from flightdyn.core import display
from flightdyn.core.constants import G0, KNOT, NAUTICAL_MILE
from flightdyn.core.status import Status
from flightdyn.core.errors import InputError
from flightdyn.model.aircraft import Aircraft
from flightdyn.model.limits import limits_known, real_limits
from flightdyn.model.aircraft import require_aircraft

#: Upper bound of the bank search set by the trim's accepted inputs: n <= 10 and |q| <= 1 rad/s.
LOAD_FACTOR_SEARCH_MAX = 10.0
PITCH_RATE_SEARCH_MAX = 1.0
#: Bisection tolerance on the bank, rad (about 6e-6 deg).
BANK_TOLERANCE = 1e-7
#: What can end a turn: δ_th > 1, no equilibrium, the top of the search, a trim that failed, and
#: the real aircraft's limit load factor (CS-25.337, :mod:`flightdyn.model.limits`).
LIMITS = ("thrust", "stall", "search-limit", "not-converged", "load-factor")
#: Default axes of the turn-performance chart: altitudes (m) and Mach numbers.
CHART_ALTITUDES = (3000.0, 6000.0, 10000.0)
CHART_MACHS = tuple(np.round(np.arange(0.30, 0.8501, 0.025), 3))


def turn_condition(bank, speed, *, g=G0):
    """Load factor and body pitch rate of a coordinated level turn.

    Parameters
    ----------
    bank : float or array_like
        Bank angle φ, rad.
    speed : float or array_like
        True airspeed V_a, m/s.
    g : float, optional
        Gravity, m/s² (the aircraft model's standard gravity by default).

    Returns
    -------
    load_factor : ndarray
        n = 1/cos φ.
    pitch_rate : ndarray
        q = ω sin φ = g tan φ sin φ / V, rad/s.

    References
    ----------
    Seed 001 §1; SPEC decision 12.

    Examples
    --------
    >>> n, q = turn_condition(np.pi / 3, 100.0, g=10.0)
    >>> round(float(n), 6), round(float(q), 6)
    (2.0, 0.15)
    """
    phi = np.asarray(bank, dtype=float)
    va = np.asarray(speed, dtype=float)
    return 1.0 / np.cos(phi), g * np.tan(phi) * np.sin(phi) / va


def _search_top(va):
    """Largest bank the trim accepts at true airspeed ``va`` (m/s): n <= 10 and q <= 1 rad/s (slightly inside)."""
    phi_n = np.arccos(1.0 / LOAD_FACTOR_SEARCH_MAX)
    qv = PITCH_RATE_SEARCH_MAX * np.asarray(va, dtype=float)
    cos_q = (-qv + np.sqrt(qv * qv + 4.0 * G0 * G0)) / (2.0 * G0)  # g sin²φ = q V cos φ
    return np.minimum(phi_n, np.arccos(cos_q)) * (1.0 - 1e-9)


@dataclass(frozen=True, repr=False)
class TurnLimits(display.Displayed):
    """The steepest coordinated level turns of an aircraft (arrays of one shape, 0-d for one point).

    Attributes
    ----------
    aircraft : Aircraft
        The aircraft.
    altitude, mach, speed : ndarray
        Flight condition: h (m), Mach, true airspeed V (m/s).
    static_margin, mass_coeff : ndarray
        m_s and k_m.
    level_status : ndarray of str
        Trim status in straight level flight (φ = 0).
    stall_bank : ndarray
        Largest bank with an equilibrium, rad: just above it the status is ``no-equilibrium``.
        NaN where level flight has no equilibrium, or where the search top is reached first.
    thrust_bank : ndarray
        Largest bank with δ_th <= 1, rad: just above it the status is ``thrust-limited``. NaN
        where δ_th stays <= 1 up to the stall (or the search top), or exceeds 1 in level flight.
    max_bank : ndarray
        The limiting bank, rad: the largest bank with status ``ok`` and a load factor within the
        aircraft's limit (``load_factor_limit``). NaN where level flight is not ``ok``.
    limited_by : ndarray of str
        One of :data:`LIMITS`: ``"thrust"``, ``"stall"``, ``"search-limit"`` (n = 10 or
        q = 1 rad/s reached, the trim's input range), ``"not-converged"`` or ``"load-factor"``
        (the model would allow more, the aircraft's limit load factor does not).
    min_radius : ndarray
        Radius at ``max_bank``, m.
    max_rate : ndarray
        Rate of turn at ``max_bank``, rad/s.
    max_load_factor : ndarray
        n = 1/cos(max_bank).
    alpha, dphr, dth : ndarray
        Trim at ``max_bank``: α (rad), δ_PHR (rad), δ_th (1).
    bank_tolerance : float
        Width of the final bisection brackets, rad.
    model_max_bank : ndarray
        What the seed's model alone allows, rad: the largest bank with status ``ok``.
    model_limited_by : ndarray of str
        What limits ``model_max_bank`` (:data:`LIMITS` without ``"load-factor"``).
    load_factor_limit : float
        The limit load factor applied (CS-25.337: 2.5), or NaN if none.
    """

    aircraft: Aircraft
    altitude: np.ndarray
    mach: np.ndarray
    speed: np.ndarray
    static_margin: np.ndarray
    mass_coeff: np.ndarray
    level_status: np.ndarray
    stall_bank: np.ndarray
    thrust_bank: np.ndarray
    max_bank: np.ndarray
    limited_by: np.ndarray
    min_radius: np.ndarray
    max_rate: np.ndarray
    max_load_factor: np.ndarray
    alpha: np.ndarray
    dphr: np.ndarray
    dth: np.ndarray
    bank_tolerance: float
    model_max_bank: np.ndarray | None = None
    model_limited_by: np.ndarray | None = None
    load_factor_limit: float = float("nan")

    def record(self) -> dict:
        """The limits in the units pilots read, for JSON output (one point or arrays).

        Returns
        -------
        dict
            ``aircraft``, ``altitude_m``, ``mach``, ``va_mps``, ``speed_kt``, ``static_margin``,
            ``mass_coeff``, ``level_status``, ``max_bank_deg``, ``limited_by``,
            ``stall_bank_deg``, ``thrust_bank_deg``, ``min_radius_m``, ``min_radius_nm``,
            ``max_rate_deg_per_s``, ``max_rate_deg_per_min``, ``max_load_factor``,
            ``alpha_deg``, ``dphr_deg``, ``dth``, ``model_max_bank_deg``, ``model_limited_by``,
            ``load_factor_limit`` (NaN where undefined): plain Python values for one point, nested
            lists for arrays (JSON-ready).

        Examples
        --------
        >>> rec = turn_limits(get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5).record()
        >>> rec["limited_by"], round(rec["max_bank_deg"], 1)
        ('thrust', 58.3)
        """
        deg = np.rad2deg
        values = {
            "altitude_m": self.altitude,
            "mach": self.mach,
            "va_mps": self.speed,
            "speed_kt": self.speed / KNOT,
            "static_margin": self.static_margin,
            "mass_coeff": self.mass_coeff,
            "level_status": self.level_status,
            "max_bank_deg": deg(self.max_bank),
            "limited_by": self.limited_by,
            "stall_bank_deg": deg(self.stall_bank),
            "thrust_bank_deg": deg(self.thrust_bank),
            "min_radius_m": self.min_radius,
            "min_radius_nm": self.min_radius / NAUTICAL_MILE,
            "max_rate_deg_per_s": deg(self.max_rate),
            "max_rate_deg_per_min": deg(self.max_rate) * 60.0,
            "max_load_factor": self.max_load_factor,
            "alpha_deg": deg(self.alpha),
            "dphr_deg": deg(self.dphr),
            "dth": self.dth,
            "model_max_bank_deg": deg(self.model_max_bank),
            "model_limited_by": self.model_limited_by,
        }
        return ({"aircraft": self.aircraft.name} | {k: np.asarray(v).tolist() for k, v in values.items()}
                | {"load_factor_limit": self.load_factor_limit})

    def _table(self) -> display.Table:
        return display.turn_limits_table(self)


def turn_limits(
    aircraft: Aircraft | str, *, altitude, mach=None, va=None, static_margin, mass_coeff,
    bank_tolerance: float = BANK_TOLERANCE, load_factor_limit="aircraft",
) -> TurnLimits:
    """Largest bank of a coordinated level turn before the stall, δ_th = 1 and the limit load factor.

    Parameters
    ----------
    aircraft, altitude, mach, va, static_margin, mass_coeff
        The flight condition and configuration, as for :func:`~flightdyn.trim` (the speed is held
        in the turn); all broadcast together.
    bank_tolerance : float, optional
        Bisection tolerance on φ, rad (default :data:`BANK_TOLERANCE`).
    load_factor_limit : "aircraft", float or None, optional
        The real aircraft's limit load factor: ``"aircraft"`` (default) takes CS-25.337's 2.5
        (:func:`flightdyn.model.limits.real_limits`; none for an aircraft without known limits), a
        number > 1 sets it, None keeps the model's limits only.

    Returns
    -------
    TurnLimits
        Arrays of the broadcast shape of the flight condition and configuration. Where the model
        allows a bank beyond arccos(1/n_limit) (66.42° at 2.5 g), ``max_bank`` is that bank and
        ``limited_by`` is ``"load-factor"``; ``model_max_bank`` keeps what the model allows.

    Raises
    ------
    InputError
        For a flight condition or configuration the trim refuses, or a non-positive tolerance.

    Notes
    -----
    Both limits are bisected together on whole arrays: the stall on "status is not
    ``no-equilibrium``", the thrust on "status is ``ok``" (an equilibrium with δ_th <= 1). The
    first bracket is [0, φ_top] with φ_top the largest bank the trim accepts (n <= 10,
    q <= 1 rad/s). What stops the thrust bisection — the status just above its bracket — names
    the limit. ``max_bank`` is the lower end of the final bracket, so the trim there is ``ok``.

    References
    ----------
    Seed 001 §1 (n = 1/cos φ, tan φ = ω V/g); seed 000 eqs. (3), (24), (59); SPEC decisions 4,
    12 and 15; CS-25.337.

    Examples
    --------
    >>> lim = turn_limits(get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> str(lim.limited_by), round(float(np.rad2deg(lim.max_bank)), 1), round(float(np.rad2deg(lim.stall_bank)), 1)
    ('thrust', 58.3, 66.9)
    >>> low = turn_limits(get_aircraft("A320"), altitude=0, mach=0.54, static_margin=0.2, mass_coeff=0.5)
    >>> str(low.limited_by), round(float(np.rad2deg(low.max_bank)), 2), round(float(np.rad2deg(low.model_max_bank)), 1)
    ('load-factor', 66.42, 75.4)
    """
    ac = require_aircraft(aircraft)
    n_limit = _load_factor_limit(ac, load_factor_limit)
    h, va, m = check_flight_condition(altitude, mach, va)
    tol = float(bank_tolerance)
    if not np.isfinite(tol) or tol <= 0.0 or tol > 0.01:
        raise InputError(f"bank tolerance = {tol:g} rad is outside the allowed range (0, 0.01] rad")
    # One trim validates the configuration and gives the level-flight status.
    level = trim(ac, altitude=h, va=va, static_margin=static_margin, mass_coeff=mass_coeff)
    shape = np.shape(level.status)
    ms = np.broadcast_to(np.asarray(static_margin, dtype=float), shape)
    km = np.broadcast_to(np.asarray(mass_coeff, dtype=float), shape)
    h, va, m = (np.broadcast_to(x, shape) for x in (h, va, m))
    level_status = np.asarray(level.status)

    def statuses(phi):
        n, q = turn_condition(phi, va)
        tr = trim(ac, altitude=h, va=va, static_margin=ms, mass_coeff=km, load_factor=n, pitch_rate=q)
        return np.asarray(tr.status), tr

    top = _search_top(va)
    status_top, _ = statuses(top)
    low = np.zeros((2,) + shape)  # [stall, thrust] brackets
    high = np.stack([top, top])
    status_high_thrust = status_top.copy()
    iterations = int(np.ceil(np.log2(max(float(np.max(top)), tol) / tol)))
    for _ in range(iterations):
        mid = 0.5 * (low + high)
        status_mid, _ = statuses(mid)
        exists = status_mid[0] != Status.NO_EQUILIBRIUM
        within_thrust = np.isin(status_mid[1], (Status.OK, Status.IDLE_LIMITED))
        low[0] = np.where(exists, mid[0], low[0])
        high[0] = np.where(exists, high[0], mid[0])
        low[1] = np.where(within_thrust, mid[1], low[1])
        high[1] = np.where(within_thrust, high[1], mid[1])
        status_high_thrust = np.where(within_thrust, status_high_thrust, status_mid[1])

    level_exists = level_status != Status.NO_EQUILIBRIUM
    level_ok = np.isin(level_status, (Status.OK, Status.IDLE_LIMITED))
    top_exists = status_top != Status.NO_EQUILIBRIUM
    stall_bank = np.where(level_exists & ~top_exists, low[0], np.nan)
    thrust_reached = level_ok & (status_high_thrust == Status.THRUST_LIMITED)
    thrust_bank = np.where(thrust_reached, low[1], np.nan)
    max_bank = np.where(level_ok, low[1], np.nan)

    limited_by = np.full(shape, "not-converged", dtype=object)
    limited_by[status_high_thrust == Status.THRUST_LIMITED] = "thrust"
    limited_by[status_high_thrust == Status.NO_EQUILIBRIUM] = "stall"
    limited_by[np.isin(status_high_thrust, (Status.OK, Status.IDLE_LIMITED))] = "search-limit"
    limited_by[level_status == Status.THRUST_LIMITED] = "thrust"
    limited_by[level_status == Status.NO_EQUILIBRIUM] = "stall"
    limited_by[level_status == "not-converged"] = "not-converged"
    limited_by = limited_by.astype(str)

    model_max_bank, model_limited_by = max_bank, limited_by
    if np.isfinite(n_limit):
        n_bank = np.arccos(1.0 / n_limit)
        capped = level_ok & (max_bank > n_bank)
        max_bank = np.where(capped, n_bank, max_bank)
        limited_by = np.where(capped, "load-factor", limited_by)

    _, at_limit = statuses(np.where(level_ok, max_bank, 0.0))
    mask = np.where(level_ok, 1.0, np.nan)
    tan_phi = np.tan(max_bank)
    return TurnLimits(
        aircraft=ac,
        altitude=np.array(h),
        mach=np.array(m),
        speed=np.array(va),
        static_margin=np.array(ms),
        mass_coeff=np.array(km),
        level_status=level_status,
        stall_bank=stall_bank,
        thrust_bank=thrust_bank,
        max_bank=max_bank,
        limited_by=np.asarray(limited_by),
        min_radius=va * va / (G0 * tan_phi),
        max_rate=G0 * tan_phi / va,
        max_load_factor=1.0 / np.cos(max_bank),
        alpha=np.asarray(at_limit.alpha) * mask,
        dphr=np.asarray(at_limit.dphr) * mask,
        dth=np.asarray(at_limit.dth) * mask,
        bank_tolerance=tol,
        model_max_bank=model_max_bank,
        model_limited_by=np.asarray(model_limited_by),
        load_factor_limit=n_limit,
    )


def _load_factor_limit(ac: Aircraft, choice) -> float:
    """The limit load factor to apply: the aircraft's (CS-25.337), a number > 1, or NaN (None)."""
    if choice is None:
        return float("nan")
    if isinstance(choice, str):
        if choice != "aircraft":
            raise InputError(f"load_factor_limit = {choice!r}: give 'aircraft', a number > 1, or None")
        return real_limits(ac).load_factor_limit if limits_known(ac) else float("nan")
    value = float(choice)
    if not np.isfinite(value) or value <= 1.0 or value > LOAD_FACTOR_SEARCH_MAX:
        raise InputError(f"load_factor_limit = {value:g} is outside the allowed range (1, {LOAD_FACTOR_SEARCH_MAX:g}]")
    return value


def turn_limits_grid(
    aircraft: Aircraft | str,
    *,
    altitudes=CHART_ALTITUDES,
    machs=CHART_MACHS,
    static_margin=0.2,
    mass_coeff=0.5,
    bank_tolerance: float = BANK_TOLERANCE,
):
    """Turn limits over a grid of altitude x Mach, as an xarray Dataset (SI).

    Parameters
    ----------
    aircraft : Aircraft
        An aircraft (from :func:`~flightdyn.get_aircraft`).
    altitudes : array_like, shape (n_alt,), optional
        Altitudes, m (default 3000, 6000, 10 000).
    machs : array_like, shape (n_mach,), optional
        Mach numbers (default 0.30–0.85 every 0.025).
    static_margin : float, optional
        m_s (default 0.2).
    mass_coeff : float, optional
        k_m (default 0.5).
    bank_tolerance : float, optional
        Bisection tolerance on φ, rad.

    Returns
    -------
    xarray.Dataset
        Dims ``("altitude", "mach")``; variables ``max_bank``, ``stall_bank``, ``thrust_bank``
        (rad), ``min_radius`` (m), ``max_rate`` (rad/s), ``max_load_factor``, ``dth``,
        ``speed`` (m/s), ``limited_by`` and ``level_status`` (strings), ``model_max_bank`` (rad)
        and ``model_limited_by`` (the model alone, without the limit load factor), each with ``units``.

    References
    ----------
    Seed 001 §1; SPEC decision 12; issue 4, item 5.

    Examples
    --------
    >>> ds = turn_limits_grid(get_aircraft("A320"), altitudes=[10000.0], machs=[0.7])
    >>> str(ds["limited_by"].item())
    'thrust'
    """
    import xarray as xr  # lazy: `flightdyn turn --aircraft` at one point does not need it (start-up time)

    alt = np.asarray(altitudes, dtype=float)
    mach = np.asarray(machs, dtype=float)
    if alt.ndim != 1 or mach.ndim != 1 or alt.size == 0 or mach.size == 0:
        raise InputError("altitudes and machs must be non-empty one-dimensional axes")
    lim = turn_limits(aircraft, altitude=alt[:, None], mach=mach[None, :], static_margin=static_margin,
                      mass_coeff=mass_coeff, bank_tolerance=bank_tolerance)
    dims = ("altitude", "mach")
    shape = (alt.size, mach.size)

    def var(x, units, long_name):
        return xr.DataArray(np.broadcast_to(np.asarray(x), shape), dims=dims,
                            attrs={"units": units, "long_name": long_name})

    ds = xr.Dataset(
        {
            "max_bank": var(lim.max_bank, "rad", "limiting bank angle"),
            "stall_bank": var(lim.stall_bank, "rad", "largest bank with an equilibrium"),
            "thrust_bank": var(lim.thrust_bank, "rad", "largest bank with throttle <= 1"),
            "min_radius": var(lim.min_radius, "m", "turn radius at the limiting bank"),
            "max_rate": var(lim.max_rate, "rad/s", "rate of turn at the limiting bank"),
            "max_load_factor": var(lim.max_load_factor, "1", "load factor at the limiting bank"),
            "dth": var(lim.dth, "1", "throttle at the limiting bank"),
            "speed": var(lim.speed, "m/s", "true airspeed"),
            "limited_by": var(lim.limited_by, "", "what limits the bank"),
            "model_max_bank": var(lim.model_max_bank, "rad", "limiting bank of the seed's model alone"),
            "model_limited_by": var(lim.model_limited_by, "", "what limits the model's bank"),
            "level_status": var(lim.level_status, "", "trim status in straight level flight"),
        },
        coords={"altitude": ("altitude", alt, {"units": "m"}), "mach": ("mach", mach, {"units": "1"})},
        attrs={"aircraft": lim.aircraft.name, "static_margin": float(static_margin),
               "mass_coeff": float(mass_coeff), "g_mps2": G0, "load_factor_limit": lim.load_factor_limit},
    )
    return ds
