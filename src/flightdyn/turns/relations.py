"""Coordinated level turns: the exact relations (seed 001 §1).

A turn at constant speed and altitude, coordinated and without wind (SPEC decision 12, seed 001
§1) links four quantities, any two of which fix the other two:

    tan φ = V² / (R g) = ω V / g,    V = R ω,    n = 1 / cos φ,    T180 = π / ω.

Everything inside is SI (m/s, rad, m, rad/s, s); :func:`level_turn_aviation` takes aviation units
(kt, °, NM, °/min, s) at the edge. ``g`` is a parameter everywhere: the default is standard
gravity :data:`~flightdyn.core.constants.G0` (SPEC decision 1); the seed computed its tables and
rules with :data:`SEED_G` = 9.81 m/s². The pilots' rules of thumb are in
:mod:`flightdyn.turns.rules`, their error map in :mod:`flightdyn.turns.error_map`, the seed's
tables in :mod:`flightdyn.turns.tables`, rate-one and holding turns in
:mod:`flightdyn.turns.standard_rates`.

Seed 001 writes the bank angle θ; this module calls it φ (``bank``), as the SPEC does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.core import display
from flightdyn.core.constants import FOOT, G0, KNOT, NAUTICAL_MILE
from flightdyn.core.errors import InputError

#: Gravity used by seed 001 for its tables and rules, m/s² (§2: "la constante g (9,81 m/s²)").
SEED_G = 9.81
#: One degree per minute in rad/s.
DEG_PER_MIN = np.pi / 180.0 / 60.0
#: Rate one (standard rate): 3 °/s = 180 °/min, a half turn in one minute, rad/s (§2.1 b).
RATE_ONE = np.pi / 60.0
#: Bank of the seed's "27° turn" rules, rad (§2.2 b).
BANK_27 = np.deg2rad(27.0)


def _as_float_array(value, name: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}") from None
    return arr


def check_open_range(value, name: str, unit: str, *, scale: float = 1.0, low: float = 0.0,
                     high: float = np.inf) -> np.ndarray:
    """``value`` as a float array, checked finite and inside the open interval (low, high).

    Parameters
    ----------
    value : float or array_like
        The value, in its own unit.
    name : str
        Its name in the message.
    unit : str
        The unit shown in the message ("" for none).
    scale : float, optional
        Unit of ``value`` per shown unit (π/180 for a value in rad shown in deg).
    low, high : float, optional
        The open bounds, in the shown unit.

    Returns
    -------
    ndarray
        ``value`` as floats, unchanged.

    Raises
    ------
    InputError
        Naming the first value outside, in the shown unit, and the allowed range.

    Examples
    --------
    >>> float(check_open_range(0.5, "bank angle", "deg", scale=np.pi / 180, high=90.0))
    0.5
    """
    arr = _as_float_array(value, name)
    shown = arr / scale
    bad = ~np.isfinite(shown) | (shown <= low) | (shown >= high)
    if np.any(bad):
        first = float(shown[bad].flat[0])
        hi = "inf" if not np.isfinite(high) else f"{high:g}"
        u = f" {unit}" if unit else ""
        raise InputError(f"{name} = {first:.6g}{u} is outside the allowed range ({low:g}, {hi}){u}")
    return arr


# --------------------------------------------------------------------------------------------
# Exact relations (item 1)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, repr=False)
class LevelTurn(display.Displayed):
    """A coordinated level turn, every quantity in SI (arrays of one shape, 0-d for one turn).

    Attributes
    ----------
    speed : ndarray
        True airspeed V_a, m/s.
    bank : ndarray
        Bank angle φ, rad, in (0, π/2).
    radius : ndarray
        Turn radius R, m.
    rate : ndarray
        Rate of turn ω, rad/s.
    half_turn_time : ndarray
        Time for a 180° turn T180 = π/ω, s.
    load_factor : ndarray
        n = 1/cos φ (lift over weight, in g).
    g : float
        Gravity used, m/s².
    """

    speed: np.ndarray
    bank: np.ndarray
    radius: np.ndarray
    rate: np.ndarray
    half_turn_time: np.ndarray
    load_factor: np.ndarray
    g: float

    @property
    def full_turn_time(self) -> np.ndarray:
        """Time for a 360° turn 2π/ω, s."""
        return 2.0 * self.half_turn_time

    @property
    def diameter(self) -> np.ndarray:
        """Diameter of the half turn 2R, m (the width of a holding pattern's turn)."""
        return 2.0 * self.radius

    def record(self) -> dict:
        """The turn in the units pilots read, keyed as in the ``flightdyn turn --json`` contract.

        Returns
        -------
        dict
            ``speed_kt``, ``speed_mps``, ``bank_deg``, ``radius_nm``, ``radius_m``,
            ``rate_deg_per_min``, ``rate_rad_per_s``, ``half_turn_s``, ``load_factor`` (the
            contract), plus ``radius_ft``, ``rate_deg_per_s``, ``full_turn_s``, ``g_mps2``: plain
            Python numbers for one turn, nested lists for arrays of turns (JSON-ready).

        Examples
        --------
        >>> rec = level_turn_aviation(speed_kt=180, bank_deg=27).record()
        >>> round(rec["radius_nm"], 3), round(rec["half_turn_s"], 1)
        (0.927, 58.2)
        """
        va, bank, radius, rate = self.speed, self.bank, self.radius, self.rate
        values = {
            "speed_kt": va / KNOT,
            "speed_mps": va,
            "bank_deg": np.rad2deg(bank),
            "radius_nm": radius / NAUTICAL_MILE,
            "radius_m": radius,
            "rate_deg_per_min": rate / DEG_PER_MIN,
            "rate_rad_per_s": rate,
            "half_turn_s": self.half_turn_time,
            "load_factor": self.load_factor,
            "radius_ft": radius / FOOT,
            "rate_deg_per_s": np.rad2deg(rate),
            "full_turn_s": self.full_turn_time,
        }
        return {k: np.asarray(v).tolist() for k, v in values.items()} | {"g_mps2": float(self.g)}

    def _table(self) -> display.Table:
        return display.level_turn_table(self)


_QUANTITIES = ("speed", "bank", "radius", "rate", "half_turn_time")

#: Open range of each quantity of a level turn: the relations hold beyond, but no aircraft turns
#: there, and the bounds keep every derived value finite. name: (low, high in SI, label, SI unit
#: shown, SI per shown unit, aviation unit, SI per aviation unit).
TURN_BOUNDS: dict[str, tuple[float, float, str, str, float, str, float]] = {
    "speed": (0.5 * KNOT, 1000.0 * KNOT, "speed", "m/s", 1.0, "kt", KNOT),
    "bank": (0.0, np.pi / 2, "bank angle", "deg", np.pi / 180.0, "deg", np.pi / 180.0),
    "radius": (0.1, 1.0e5 * NAUTICAL_MILE, "turn radius", "m", 1.0, "NM", NAUTICAL_MILE),
    "rate": (0.0, 100.0, "rate of turn", "rad/s", 1.0, "°/min", DEG_PER_MIN),
    "half_turn_time": (0.0, 1.0e8, "half-turn time", "s", 1.0, "s", 1.0),
}
#: Gravity accepted by the turn relations, m/s² (open at 0).
G_MAX = 100.0


def check_gravity(g) -> float:
    """The gravity of the turn relations (m/s²), checked in (0, :data:`G_MAX`).

    Examples
    --------
    >>> check_gravity(9.80665)
    9.80665
    """
    return float(check_open_range(g, "gravity g", "m/s²", high=G_MAX))


def check_turn_quantity(value, name: str, *, aviation: bool = False) -> np.ndarray:
    """A given quantity ``name`` of :data:`TURN_BOUNDS`, checked in (0, bound) and returned in SI; ``aviation``:
    ``value`` in the aviation unit (kt, deg, NM, °/min, s).

    Examples
    --------
    >>> round(float(check_turn_quantity(27.0, "bank", aviation=True)), 4)
    0.4712
    """
    low, high, label, unit, scale, av_unit, av_scale = TURN_BOUNDS[name]
    if aviation:
        return check_open_range(value, label, av_unit, low=low / av_scale, high=high / av_scale) * av_scale
    return check_open_range(value, label, unit, scale=scale, low=low / scale, high=high / scale)


def _check_derived(values: dict, given: list[str]) -> None:
    """Refuse a turn whose derived quantities leave :data:`TURN_BOUNDS` (underflow, overflow)."""
    skip = set(given)
    if skip & {"rate", "half_turn_time"}:
        skip |= {"rate", "half_turn_time"}  # the same quantity: T180 = π / ω
    for name, value in values.items():
        if name in skip:
            continue
        low, high, label, unit, scale, _, _ = TURN_BOUNDS[name]
        shown = np.asarray(value, dtype=float) / scale
        bad = ~np.isfinite(shown) | (shown <= low / scale) | (shown >= high / scale)
        if np.any(bad):
            words = " and ".join(TURN_BOUNDS[g][2] for g in given)
            raise InputError(f"the given {words} give a {label} of {float(shown[bad].flat[0]):.4g} {unit}, outside "
                             f"the range ({low / scale:.6g}, {high / scale:.6g}) {unit} of a level turn: "
                             "change the given values")


def level_turn(*, speed=None, bank=None, radius=None, rate=None, half_turn_time=None, g=G0) -> LevelTurn:
    """Complete a coordinated level turn from any two of its quantities (SI).

    Parameters
    ----------
    speed : float or array_like, optional
        True airspeed V_a, m/s (> 0).
    bank : float or array_like, optional
        Bank angle φ, rad, in (0, π/2).
    radius : float or array_like, optional
        Turn radius R, m (> 0).
    rate : float or array_like, optional
        Rate of turn ω, rad/s (> 0).
    half_turn_time : float or array_like, optional
        Time for a 180° turn T180, s (> 0). It is the rate in other words (T180 = π/ω): give
        at most one of ``rate`` and ``half_turn_time``.
    g : float, optional
        Gravity, m/s² (> 0). Default :data:`~flightdyn.core.constants.G0`; the seed used 9.81.

    Returns
    -------
    LevelTurn
        All quantities as arrays of the common shape of the two given (0-d for one turn).

    Raises
    ------
    InputError
        If not exactly two independent quantities are given (a single one does not fix the turn,
        three over-determine it), or a value is outside its range.

    References
    ----------
    Seed 001 §1, the boxed equations: tan θ = R ω²/g = V²/(R g) = ω V/g and V = R ω;
    SPEC decision 12.

    Examples
    --------
    >>> t = level_turn(speed=100.0, bank=np.pi / 4, g=10.0)
    >>> round(float(t.radius), 6), round(float(t.rate), 6), round(float(t.load_factor), 6)
    (1000.0, 0.1, 1.414214)
    >>> round(float(level_turn(radius=1000.0, rate=0.1, g=10.0).speed), 6)
    100.0
    """
    values = dict(speed=speed, bank=bank, radius=radius, rate=rate, half_turn_time=half_turn_time)
    given = [k for k in _QUANTITIES if values[k] is not None]
    allowed = "speed, bank, radius, rate, half_turn_time"
    if rate is not None and half_turn_time is not None:
        raise InputError(
            "rate and half_turn_time are the same quantity (T180 = pi / omega): "
            "give one of them and one of speed, bank, radius"
        )
    if len(given) < 2:
        got = f"only {given[0]}" if given else "none"
        raise InputError(f"a level turn needs exactly two of {allowed}; got {got}: add one more")
    if len(given) > 2:
        raise InputError(
            f"a level turn needs exactly two of {allowed}; got {len(given)} ({', '.join(given)}), "
            "which over-determines it: give only two"
        )
    g = check_gravity(g)
    va = phi = r = w = None
    if speed is not None:
        va = check_turn_quantity(speed, "speed")
    if bank is not None:
        phi = check_turn_quantity(bank, "bank")
    if radius is not None:
        r = check_turn_quantity(radius, "radius")
    if rate is not None:
        w = check_turn_quantity(rate, "rate")
    if half_turn_time is not None:
        w = np.pi / check_turn_quantity(half_turn_time, "half_turn_time")

    with np.errstate(all="ignore"):  # out-of-range results are refused below, by name
        if va is not None and phi is not None:
            tan_phi = np.tan(phi)
            w = g * tan_phi / va
            r = va / w
        elif va is not None and r is not None:
            tan_phi = va * va / (r * g)
            w = va / r
        elif va is not None and w is not None:
            tan_phi = w * va / g
            r = va / w
        elif phi is not None and r is not None:
            tan_phi = np.tan(phi)
            va = np.sqrt(r * g * tan_phi)
            w = va / r
        elif phi is not None and w is not None:
            tan_phi = np.tan(phi)
            va = g * tan_phi / w
            r = va / w
        else:  # radius and rate
            tan_phi = r * w * w / g
            va = r * w
        if phi is None:
            phi = np.arctan(tan_phi)
        half = np.pi / w
    _check_derived(dict(speed=va, bank=phi, radius=r, rate=w, half_turn_time=half), given)
    va, phi, r, w = (np.array(x) for x in np.broadcast_arrays(va, phi, r, w))
    return LevelTurn(speed=va, bank=phi, radius=r, rate=w, half_turn_time=np.pi / w, load_factor=1.0 / np.cos(phi), g=g)


def level_turn_aviation(
    *, speed_kt=None, bank_deg=None, radius_nm=None, rate_deg_per_min=None, half_turn_s=None, g=G0
) -> LevelTurn:
    """:func:`level_turn` with its inputs in aviation units (kt, °, NM, °/min, s).

    Parameters
    ----------
    speed_kt : float or array_like, optional
        True airspeed, kt.
    bank_deg : float or array_like, optional
        Bank angle, deg, in (0, 90).
    radius_nm : float or array_like, optional
        Turn radius, NM (1852 m).
    rate_deg_per_min : float or array_like, optional
        Rate of turn, °/min.
    half_turn_s : float or array_like, optional
        Time for a 180° turn, s.
    g : float, optional
        Gravity, m/s². Default :data:`~flightdyn.core.constants.G0`.

    Returns
    -------
    LevelTurn
        In SI; :meth:`LevelTurn.record` gives it back in aviation units.

    Raises
    ------
    InputError
        As :func:`level_turn`, with the bad value named in the unit it was given in.

    References
    ----------
    Seed 001 §1 (equations) and §2 (aviation units: 1 NM = 1852 m, 1 kt = 1 NM/h).

    Examples
    --------
    >>> t = level_turn_aviation(speed_kt=180, rate_deg_per_min=180, g=9.81)
    >>> round(float(np.rad2deg(t.bank)), 2), round(float(t.radius) / 1852, 3)
    (26.3, 0.955)
    """
    kw = {}
    for name, value in (("speed", speed_kt), ("bank", bank_deg), ("radius", radius_nm), ("rate", rate_deg_per_min),
                        ("half_turn_time", half_turn_s)):
        if value is not None:
            kw[name] = check_turn_quantity(value, name, aviation=True)
    return level_turn(g=g, **kw)


