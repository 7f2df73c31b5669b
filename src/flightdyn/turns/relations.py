"""Coordinated level turns: exact relations, the pilots' rules of thumb, the seed's tables.

A turn at constant speed and altitude, coordinated and without wind (SPEC decision 12, seed 001
§1) links four quantities, any two of which fix the other two:

    tan φ = V² / (R g) = ω V / g,    V = R ω,    n = 1 / cos φ,    T180 = π / ω.

Everything inside is SI (m/s, rad, m, rad/s, s). The rules of thumb of seed 001 §2 are stated in
aviation units (kt, °, NM, °/min, s), so their functions take and return those units, each with
its exact value and its relative error. ``g`` is a parameter everywhere: the default is standard
gravity :data:`~flightdyn.core.constants.G0` (SPEC decision 1); the seed computed its three tables with
:data:`SEED_G` = 9.81 m/s², with which :func:`turn_table` reproduces them cell for cell.

Seed 001 writes the bank angle θ; this module calls it φ (``bank``), as the SPEC does.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Literal, NamedTuple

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
#: Default bank limit of a holding turn, rad (the lesser of rate one and 25°; 30° is the variant).
HOLDING_MAX_BANK = np.deg2rad(25.0)
#: Axes of the seed's three tables: true airspeed (kt) and bank (°) (last page of seed 001).
SEED_SPEEDS_KT = (120.0, 140.0, 160.0, 180.0, 200.0, 220.0, 240.0, 260.0, 280.0)
SEED_BANKS_DEG = (10.0, 15.0, 20.0, 25.0, 27.0, 30.0)
#: Range of the rules-of-thumb error map (issue 4, item 2).
ERROR_MAP_SPEEDS_KT = (100.0, 300.0)
ERROR_MAP_BANKS_DEG = (5.0, 45.0)

TableKind = Literal["radius", "rate", "half-turn"]
#: The seed's three tables: quantity → (unit, decimals of the seed's printing).
TABLE_KINDS: dict[str, tuple[str, int]] = {"radius": ("NM", 1), "rate": ("°/min", 0), "half-turn": ("s", 0)}


def _scalar(value):
    """A 0-d array as a Python float, anything else as an ndarray."""
    arr = np.asarray(value)
    return arr.item() if arr.ndim == 0 else arr


def _as_float_array(value, name: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}") from None
    return arr


def _check(value, name: str, unit: str, *, scale: float = 1.0, low: float = 0.0, high: float = np.inf) -> np.ndarray:
    """``value`` as a float array, checked finite and inside the open interval (low, high).

    ``scale`` converts the display unit to the unit of ``value`` (e.g. π/180 for a value in rad
    shown in deg); ``low`` and ``high`` are in the display unit.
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
    """A coordinated level turn, every quantity in SI (scalars, or arrays of one shape).

    Attributes
    ----------
    speed : float or ndarray
        True airspeed V, m/s.
    bank : float or ndarray
        Bank angle φ, rad, in (0, π/2).
    radius : float or ndarray
        Turn radius R, m.
    rate : float or ndarray
        Rate of turn ω, rad/s.
    half_turn_time : float or ndarray
        Time for a 180° turn T180 = π/ω, s.
    load_factor : float or ndarray
        n = 1/cos φ (lift over weight, in g).
    g : float
        Gravity used, m/s².
    """

    speed: object
    bank: object
    radius: object
    rate: object
    half_turn_time: object
    load_factor: object
    g: float

    @property
    def full_turn_time(self):
        """Time for a 360° turn 2π/ω, s."""
        return _scalar(2.0 * np.asarray(self.half_turn_time))

    @property
    def diameter(self):
        """Diameter of the half turn 2R, m (the width of a holding pattern's turn)."""
        return _scalar(2.0 * np.asarray(self.radius))

    def record(self) -> dict:
        """The turn in the units pilots read, keyed as in the ``flightdyn turn --json`` contract.

        Returns
        -------
        dict
            ``speed_kt``, ``speed_mps``, ``bank_deg``, ``radius_nm``, ``radius_m``,
            ``rate_deg_per_min``, ``rate_rad_per_s``, ``half_turn_s``, ``load_factor`` (the
            contract), plus ``radius_ft``, ``rate_deg_per_s``, ``full_turn_s``, ``g_mps2``.

        Examples
        --------
        >>> rec = level_turn_aviation(speed_kt=180, bank_deg=27).record()
        >>> round(rec["radius_nm"], 3), round(rec["half_turn_s"], 1)
        (0.927, 58.2)
        """
        speed, bank, radius, rate = (np.asarray(x) for x in (self.speed, self.bank, self.radius, self.rate))
        return {
            "speed_kt": _scalar(speed / KNOT),
            "speed_mps": _scalar(speed),
            "bank_deg": _scalar(np.rad2deg(bank)),
            "radius_nm": _scalar(radius / NAUTICAL_MILE),
            "radius_m": _scalar(radius),
            "rate_deg_per_min": _scalar(rate / DEG_PER_MIN),
            "rate_rad_per_s": _scalar(rate),
            "half_turn_s": _scalar(self.half_turn_time),
            "load_factor": _scalar(self.load_factor),
            "radius_ft": _scalar(radius / FOOT),
            "rate_deg_per_s": _scalar(np.rad2deg(rate)),
            "full_turn_s": self.full_turn_time,
            "g_mps2": float(self.g),
        }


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


def _check_bounded(value, name: str, *, aviation: bool = False) -> np.ndarray:
    """A given quantity of :data:`TURN_BOUNDS`, checked in (0, bound) and returned in SI."""
    low, high, label, unit, scale, av_unit, av_scale = TURN_BOUNDS[name]
    if aviation:
        return _check(value, label, av_unit, low=low / av_scale, high=high / av_scale) * av_scale
    return _check(value, label, unit, scale=scale, low=low / scale, high=high / scale)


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
        True airspeed V, m/s (> 0).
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
        All quantities, broadcast to the common shape of the two given.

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
    >>> round(t.radius, 6), round(t.rate, 6), round(t.load_factor, 6)
    (1000.0, 0.1, 1.414214)
    >>> round(level_turn(radius=1000.0, rate=0.1, g=10.0).speed, 6)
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
    g = float(_check(g, "gravity g", "m/s²", high=G_MAX))
    v = phi = r = w = None
    if speed is not None:
        v = _check_bounded(speed, "speed")
    if bank is not None:
        phi = _check_bounded(bank, "bank")
    if radius is not None:
        r = _check_bounded(radius, "radius")
    if rate is not None:
        w = _check_bounded(rate, "rate")
    if half_turn_time is not None:
        w = np.pi / _check_bounded(half_turn_time, "half_turn_time")

    with np.errstate(all="ignore"):  # out-of-range results are refused below, by name
        if v is not None and phi is not None:
            tan_phi = np.tan(phi)
            w = g * tan_phi / v
            r = v / w
        elif v is not None and r is not None:
            tan_phi = v * v / (r * g)
            w = v / r
        elif v is not None and w is not None:
            tan_phi = w * v / g
            r = v / w
        elif phi is not None and r is not None:
            tan_phi = np.tan(phi)
            v = np.sqrt(r * g * tan_phi)
            w = v / r
        elif phi is not None and w is not None:
            tan_phi = np.tan(phi)
            v = g * tan_phi / w
            r = v / w
        else:  # radius and rate
            tan_phi = r * w * w / g
            v = r * w
        if phi is None:
            phi = np.arctan(tan_phi)
        half = np.pi / w
    _check_derived(dict(speed=v, bank=phi, radius=r, rate=w, half_turn_time=half), given)
    v, phi, r, w = np.broadcast_arrays(v, phi, r, w)
    return LevelTurn(
        speed=_scalar(v),
        bank=_scalar(phi),
        radius=_scalar(r),
        rate=_scalar(w),
        half_turn_time=_scalar(np.pi / w),
        load_factor=_scalar(1.0 / np.cos(phi)),
        g=g,
    )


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
    >>> round(float(np.rad2deg(t.bank)), 2), round(t.radius / 1852, 3)
    (26.3, 0.955)
    """
    kw = {}
    for name, value in (("speed", speed_kt), ("bank", bank_deg), ("radius", radius_nm), ("rate", rate_deg_per_min),
                        ("half_turn_time", half_turn_s)):
        if value is not None:
            kw[name] = _check_bounded(value, name, aviation=True)
    return level_turn(g=g, **kw)


# --------------------------------------------------------------------------------------------
# Rules of thumb (item 2)
# --------------------------------------------------------------------------------------------


class RuleResult(NamedTuple):
    """A rule of thumb applied: its value, the exact value and the relative error.

    Attributes
    ----------
    rule : str
        Key of the rule in :data:`RULES`.
    label : str
        The rule as a pilot says it.
    unit : str
        Unit of ``value`` and ``exact`` ("°", "NM", "°/min", "s" or "min").
    value : float or ndarray
        What the rule gives.
    exact : float or ndarray
        The exact value from :func:`level_turn` with the same inputs.
    relative_error : float or ndarray
        (value − exact) / exact: positive when the rule overestimates.
    """

    rule: str
    label: str
    unit: str
    value: object
    exact: object
    relative_error: object


@dataclass(frozen=True)
class Rule:
    """A rule of thumb of seed 001 §2, described for tables and the error map.

    Attributes
    ----------
    key : str
        Identifier, also the name of the public function that applies it.
    label : str
        The rule in words, as a pilot says it.
    formula : str
        The formula in aviation units (V in kt, φ in °, ω in °/min).
    quantity : {"bank", "radius", "rate", "half_turn"}
        What the rule estimates.
    unit : str
        Unit of the estimate.
    inputs : tuple of str
        ``("speed",)`` for the rate-one and 27° rules, else ``("speed", "rate")`` or
        ``("speed", "bank")``.
    condition : str
        ``"rate one"``, ``"27° bank"`` or ``""`` (general).
    section : str
        Section of seed 001.
    approx : callable
        The rule itself: ``approx(V_kt)`` or ``approx(V_kt, second)``, in the rule's units.
    """

    key: str
    label: str
    formula: str
    quantity: str
    unit: str
    inputs: tuple[str, ...]
    condition: str
    section: str
    approx: Callable


def _exact_value(quantity: str, unit: str, turn: LevelTurn):
    if quantity == "bank":
        return np.rad2deg(np.asarray(turn.bank))
    if quantity == "radius":
        return np.asarray(turn.radius) / NAUTICAL_MILE
    if quantity == "rate":
        return np.asarray(turn.rate) / DEG_PER_MIN
    scale = 60.0 if unit == "min" else 1.0
    return np.asarray(turn.half_turn_time) / scale


def _rule_turn(rule: Rule, speed_kt, second, g) -> LevelTurn:
    if rule.condition == "rate one":
        return level_turn_aviation(speed_kt=speed_kt, rate_deg_per_min=180.0, g=g)
    if rule.condition == "27° bank":
        return level_turn_aviation(speed_kt=speed_kt, bank_deg=27.0, g=g)
    if rule.inputs[1] == "rate":
        return level_turn_aviation(speed_kt=speed_kt, rate_deg_per_min=second, g=g)
    return level_turn_aviation(speed_kt=speed_kt, bank_deg=second, g=g)


def apply_rule(key: str, speed_kt, second=None, *, g=G0) -> RuleResult:
    """Apply the rule of thumb ``key`` of :data:`RULES` and compare it with the exact value.

    Parameters
    ----------
    key : str
        A key of :data:`RULES`.
    speed_kt : float or array_like
        True airspeed, kt.
    second : float or array_like, optional
        The rule's second input: rate of turn (°/min) or bank (°) as ``RULES[key].inputs``
        says; none for the rate-one and 27° rules.
    g : float, optional
        Gravity of the exact value, m/s². Default :data:`~flightdyn.core.constants.G0`.

    Returns
    -------
    RuleResult

    Raises
    ------
    InputError
        For an unknown key, a missing or superfluous second input, or a value out of range.

    References
    ----------
    Seed 001 §2.

    Examples
    --------
    >>> r = apply_rule("radius_from_bank_84", 200, 20)
    >>> round(r.value, 3), round(r.exact, 3), round(r.relative_error, 3)
    (1.68, 1.601, 0.049)
    """
    if key not in RULES:
        raise InputError(f"unknown rule of thumb {key!r}; known rules: {', '.join(RULES)}")
    rule = RULES[key]
    if len(rule.inputs) == 1 and second is not None:
        raise InputError(f"rule {key!r} ({rule.condition}) takes only the speed (kt)")
    if len(rule.inputs) == 2 and second is None:
        unit = "°/min" if rule.inputs[1] == "rate" else "°"
        raise InputError(f"rule {key!r} needs the speed (kt) and the {rule.inputs[1]} ({unit})")
    turn = _rule_turn(rule, speed_kt, second, g)
    v = np.asarray(speed_kt, dtype=float)
    value = rule.approx(v) if second is None else rule.approx(v, np.asarray(second, dtype=float))
    exact = _exact_value(rule.quantity, rule.unit, turn)
    value, exact = np.broadcast_arrays(value, exact)
    return RuleResult(
        rule=key,
        label=rule.label,
        unit=rule.unit,
        value=_scalar(value),
        exact=_scalar(exact),
        relative_error=_scalar((value - exact) / exact),
    )


_RULE_LIST = (
    Rule("rate_one_bank_15_percent", "rate-one bank ≈ 15 % of TAS (10 % plus half of it)", "φ ≈ 0.15 V",
         "bank", "°", ("speed",), "rate one", "§2.1 b", lambda v: 0.15 * v),
    Rule("rate_one_bank_0157", "rate-one bank ≈ 0.157 × TAS", "φ ≈ 0.157 V",
         "bank", "°", ("speed",), "rate one", "§2.1 b", lambda v: 0.157 * v),
    Rule("rate_one_radius_5_per_mille", "rate-one radius ≈ 5 ‰ of TAS (1 % halved)", "R ≈ 0.005 V",
         "radius", "NM", ("speed",), "rate one", "§2.1 b", lambda v: 0.005 * v),
    Rule("rate_one_radius_0053", "rate-one radius ≈ 0.0053 × TAS", "R ≈ 0.0053 V",
         "radius", "NM", ("speed",), "rate one", "§2.1 b", lambda v: 0.0053 * v),
    Rule("bank_from_rate_1140", "bank ≈ rate × TAS / 1140", "φ ≈ ω V / 1140",
         "bank", "°", ("speed", "rate"), "", "§2.1 a", lambda v, w: w * v / 1140.0),
    Rule("bank_from_rate_1000", "bank ≈ rate × TAS / 1000", "φ ≈ ω V / 1000",
         "bank", "°", ("speed", "rate"), "", "§2.1 a", lambda v, w: w * v / 1000.0),
    Rule("radius_from_rate_0955", "radius ≈ 0.955 × TAS / rate", "R ≈ 0.955 V / ω",
         "radius", "NM", ("speed", "rate"), "", "§2.1 a", lambda v, w: 0.955 * v / w),
    Rule("radius_from_rate_simple", "radius ≈ TAS / rate", "R ≈ V / ω",
         "radius", "NM", ("speed", "rate"), "", "§2.1 a", lambda v, w: v / w),
    Rule("radius_from_bank_84", "radius ≈ 8.4 × (TAS/100)² / bank", "R ≈ 8.4 (V/100)² / φ",
         "radius", "NM", ("speed", "bank"), "", "§2.2 a", lambda v, p: 8.4 * (v / 100.0) ** 2 / p),
    Rule("radius_from_bank_10", "radius ≈ 10 × (TAS/100)² / bank", "R ≈ 10 (V/100)² / φ",
         "radius", "NM", ("speed", "bank"), "", "§2.2 a", lambda v, p: 10.0 * (v / 100.0) ** 2 / p),
    Rule("rate_from_bank_114", "rate ≈ 11.4 × bank / (TAS/100)", "ω ≈ 11.4 φ / (V/100)",
         "rate", "°/min", ("speed", "bank"), "", "§2.2 a", lambda v, p: 11.4 * p / (v / 100.0)),
    Rule("rate_from_bank_10", "rate ≈ 10 × bank / (TAS/100)", "ω ≈ 10 φ / (V/100)",
         "rate", "°/min", ("speed", "bank"), "", "§2.2 a", lambda v, p: 10.0 * p / (v / 100.0)),
    Rule("half_turn_from_bank_0157_min", "half turn (min) ≈ 0.157 × TAS / bank", "T180 ≈ 0.157 V / φ (min)",
         "half_turn", "min", ("speed", "bank"), "", "§2.2 a", lambda v, p: 0.157 * v / p),
    Rule("half_turn_from_bank_944", "half turn (s) ≈ 9.44 × TAS / bank", "T180 ≈ 9.44 V / φ",
         "half_turn", "s", ("speed", "bank"), "", "§2.2 a", lambda v, p: 9.44 * v / p),
    Rule("half_turn_from_bank_10", "half turn (s) ≈ 10 × TAS / bank", "T180 ≈ 10 V / φ",
         "half_turn", "s", ("speed", "bank"), "", "§2.2 a", lambda v, p: 10.0 * v / p),
    Rule("radius_27_deg_squared", "27° bank: radius ≈ (TAS/180)²", "R ≈ (V/180)²",
         "radius", "NM", ("speed",), "27° bank", "§2.2 b", lambda v: (v / 180.0) ** 2),
    Rule("radius_27_deg_mental", "27° bank: radius ≈ TAS/100 + TAS/1000 − 1", "R ≈ V/100 + V/1000 − 1",
         "radius", "NM", ("speed",), "27° bank", "§2.2 b", lambda v: v / 100.0 + v / 1000.0 - 1.0),
    Rule("half_turn_27_deg_035", "27° bank: half turn ≈ 0.35 × TAS", "T180 ≈ 0.35 V",
         "half_turn", "s", ("speed",), "27° bank", "§2.2 b", lambda v: 0.35 * v),
    Rule("half_turn_27_deg_third", "27° bank: half turn ≈ a third of TAS", "T180 ≈ V / 3",
         "half_turn", "s", ("speed",), "27° bank", "§2.2 b", lambda v: v / 3.0),
)
#: Every rule of thumb of seed 001 §2, by key (the key is also the function's name).
RULES: dict[str, Rule] = {rule.key: rule for rule in _RULE_LIST}


def rate_one_bank_15_percent(speed_kt, *, g=G0) -> RuleResult:
    """Bank for a rate-one turn (180 °/min) ≈ 15 % of the TAS in kt (10 % plus half of it).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Bank in degrees.

    References
    ----------
    Seed 001 §2.1 b and its "Nota" (mental arithmetic: 18° + 9° = 27° at 180 kt).

    Examples
    --------
    >>> r = rate_one_bank_15_percent(180)
    >>> round(r.value, 1), round(r.exact, 1)
    (27.0, 26.3)
    """
    return apply_rule("rate_one_bank_15_percent", speed_kt, g=g)


def rate_one_bank_0157(speed_kt, *, g=G0) -> RuleResult:
    """Bank for a rate-one turn ≈ 0.157 × TAS (kt), the finer form of the 15 % rule.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Bank in degrees.

    References
    ----------
    Seed 001 §2.1 b.

    Examples
    --------
    >>> round(rate_one_bank_0157(100).relative_error, 3)
    0.022
    """
    return apply_rule("rate_one_bank_0157", speed_kt, g=g)


def rate_one_radius_5_per_mille(speed_kt, *, g=G0) -> RuleResult:
    """Radius of a rate-one turn ≈ 5 ‰ of the TAS: R (NM) ≈ 0.005 V (kt) (1 % of V, halved).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s² (the rate-one radius V/ω does not depend on it).

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.1 b and its "Nota" (0.9 NM at 180 kt).

    Examples
    --------
    >>> r = rate_one_radius_5_per_mille(180)
    >>> round(r.value, 2), round(r.exact, 3)
    (0.9, 0.955)
    """
    return apply_rule("rate_one_radius_5_per_mille", speed_kt, g=g)


def rate_one_radius_0053(speed_kt, *, g=G0) -> RuleResult:
    """Radius of a rate-one turn ≈ 0.0053 × TAS (NM for kt), the finer form of the 5 ‰ rule.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.1 b.

    Examples
    --------
    >>> round(rate_one_radius_0053(200).relative_error, 5)
    -0.00097
    """
    return apply_rule("rate_one_radius_0053", speed_kt, g=g)


def bank_from_rate_1140(speed_kt, rate_deg_per_min, *, g=G0) -> RuleResult:
    """Bank for a given TAS and rate of turn ≈ ω (°/min) × V (kt) / 1140 (small-angle form).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    rate_deg_per_min : float or array_like
        Rate of turn, °/min.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Bank in degrees.

    References
    ----------
    Seed 001 §2.1 a.

    Examples
    --------
    >>> r = bank_from_rate_1140(120, 90)
    >>> round(r.value, 2), round(r.exact, 2)
    (9.47, 9.36)
    """
    return apply_rule("bank_from_rate_1140", speed_kt, rate_deg_per_min, g=g)


def bank_from_rate_1000(speed_kt, rate_deg_per_min, *, g=G0) -> RuleResult:
    """Bank for a given TAS and rate ≈ ω (°/min) × V (kt) / 1000, the very simplified form.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    rate_deg_per_min : float or array_like
        Rate of turn, °/min.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Bank in degrees.

    References
    ----------
    Seed 001 §2.1 a ("très simplifié").

    Examples
    --------
    >>> round(bank_from_rate_1000(120, 90).value, 2)
    10.8
    """
    return apply_rule("bank_from_rate_1000", speed_kt, rate_deg_per_min, g=g)


def radius_from_rate_0955(speed_kt, rate_deg_per_min, *, g=G0) -> RuleResult:
    """Radius for a given TAS and rate ≈ 0.955 V (kt) / ω (°/min) NM (V = R ω in pilot units).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    rate_deg_per_min : float or array_like
        Rate of turn, °/min.
    g : float, optional
        Gravity of the exact value, m/s² (V = R ω does not depend on it).

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.1 a.

    Examples
    --------
    >>> abs(radius_from_rate_0955(180, 180).relative_error) < 1e-4
    True
    """
    return apply_rule("radius_from_rate_0955", speed_kt, rate_deg_per_min, g=g)


def radius_from_rate_simple(speed_kt, rate_deg_per_min, *, g=G0) -> RuleResult:
    """Radius for a given TAS and rate ≈ V (kt) / ω (°/min) NM, the very simplified form.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    rate_deg_per_min : float or array_like
        Rate of turn, °/min.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.1 a ("très simplifié").

    Examples
    --------
    >>> round(radius_from_rate_simple(180, 180).relative_error, 4)
    0.0472
    """
    return apply_rule("radius_from_rate_simple", speed_kt, rate_deg_per_min, g=g)


def radius_from_bank_84(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Radius for a given TAS and bank ≈ 8.4 (V/100)² / φ NM (V in kt, φ in °).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.2 a.

    Examples
    --------
    >>> round(radius_from_bank_84(200, 20).value, 2)
    1.68
    """
    return apply_rule("radius_from_bank_84", speed_kt, bank_deg, g=g)


def radius_from_bank_10(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Radius for a given TAS and bank ≈ 10 (V/100)² / φ NM, the very simplified form.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.2 a ("très simplifié").

    Examples
    --------
    >>> round(radius_from_bank_10(200, 20).value, 2)
    2.0
    """
    return apply_rule("radius_from_bank_10", speed_kt, bank_deg, g=g)


def rate_from_bank_114(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Rate of turn for a given TAS and bank ≈ 11.4 φ / (V/100) °/min.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Rate in °/min.

    References
    ----------
    Seed 001 §2.2 a.

    Examples
    --------
    >>> round(rate_from_bank_114(200, 20).value, 1)
    114.0
    """
    return apply_rule("rate_from_bank_114", speed_kt, bank_deg, g=g)


def rate_from_bank_10(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Rate of turn for a given TAS and bank ≈ 10 φ / (V/100) °/min, the very simplified form.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Rate in °/min.

    References
    ----------
    Seed 001 §2.2 a ("très simplifié").

    Examples
    --------
    >>> round(rate_from_bank_10(200, 20).value, 1)
    100.0
    """
    return apply_rule("rate_from_bank_10", speed_kt, bank_deg, g=g)


def half_turn_from_bank_0157_min(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Time for a half turn ≈ 0.157 V / φ minutes (V in kt, φ in °).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Time in minutes.

    References
    ----------
    Seed 001 §2.2 a (T180 = 180°/ω).

    Examples
    --------
    >>> round(half_turn_from_bank_0157_min(200, 20).value, 3)
    1.57
    """
    return apply_rule("half_turn_from_bank_0157_min", speed_kt, bank_deg, g=g)


def half_turn_from_bank_944(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Time for a half turn ≈ 9.44 V / φ seconds (V in kt, φ in °).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Time in seconds.

    References
    ----------
    Seed 001 §2.2 a.

    Examples
    --------
    >>> round(half_turn_from_bank_944(200, 20).value, 1)
    94.4
    """
    return apply_rule("half_turn_from_bank_944", speed_kt, bank_deg, g=g)


def half_turn_from_bank_10(speed_kt, bank_deg, *, g=G0) -> RuleResult:
    """Time for a half turn ≈ 10 V / φ seconds, the very simplified form.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    bank_deg : float or array_like
        Bank angle, deg.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Time in seconds.

    References
    ----------
    Seed 001 §2.2 a ("très simplifié").

    Examples
    --------
    >>> round(half_turn_from_bank_10(200, 20).value, 1)
    100.0
    """
    return apply_rule("half_turn_from_bank_10", speed_kt, bank_deg, g=g)


def radius_27_deg_squared(speed_kt, *, g=G0) -> RuleResult:
    """Radius of a 27° bank turn ≈ (V/180)² NM (V in kt).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.2 b.

    Examples
    --------
    >>> round(radius_27_deg_squared(180).value, 2), round(radius_27_deg_squared(180).exact, 3)
    (1.0, 0.927)
    """
    return apply_rule("radius_27_deg_squared", speed_kt, g=g)


def radius_27_deg_mental(speed_kt, *, g=G0) -> RuleResult:
    """Radius of a 27° bank turn ≈ V/100 + V/1000 − 1 NM (V in kt), the holding-pattern rule.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Radius in NM.

    References
    ----------
    Seed 001 §2.2 b and the summary page (200, 220, 250 kt → 1.2, 1.4, 1.8 NM).

    Examples
    --------
    >>> [round(float(x), 2) for x in radius_27_deg_mental([200, 220, 250]).value]
    [1.2, 1.42, 1.75]
    """
    return apply_rule("radius_27_deg_mental", speed_kt, g=g)


def half_turn_27_deg_035(speed_kt, *, g=G0) -> RuleResult:
    """Time for a half turn at 27° of bank ≈ 0.35 V seconds (V in kt).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Time in seconds.

    References
    ----------
    Seed 001 §2.2 b.

    Examples
    --------
    >>> round(half_turn_27_deg_035(200).value, 1)
    70.0
    """
    return apply_rule("half_turn_27_deg_035", speed_kt, g=g)


def half_turn_27_deg_third(speed_kt, *, g=G0) -> RuleResult:
    """Time for a half turn at 27° of bank ≈ a third of V seconds (V in kt).

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Time in seconds.

    References
    ----------
    Seed 001 §2.2 b and the summary page.

    Examples
    --------
    >>> r = half_turn_27_deg_third(240)
    >>> round(r.value, 1), round(r.exact, 1)
    (80.0, 77.6)
    """
    return apply_rule("half_turn_27_deg_third", speed_kt, g=g)


def rules_for_turn(turn: LevelTurn, *, bank_tolerance_deg: float = 0.5, rate_tolerance_deg_per_min: float = 1.0):
    """The rules of thumb that apply to ``turn``, each beside the exact value.

    The general rules (given V and ω, given V and φ) always apply; the 27° rules when the bank
    is within ``bank_tolerance_deg`` of 27°, the rate-one rules when the rate is within
    ``rate_tolerance_deg_per_min`` of 180 °/min. For those special rules, ``exact`` is the exact
    value at exactly 27° or 180 °/min.

    Parameters
    ----------
    turn : LevelTurn
        A single turn (scalar quantities).
    bank_tolerance_deg : float, optional
        Window around 27° for the 27° rules, deg.
    rate_tolerance_deg_per_min : float, optional
        Window around 180 °/min for the rate-one rules, °/min.

    Returns
    -------
    tuple of RuleResult
        In the order of :data:`RULES`.

    References
    ----------
    Seed 001 §2.

    Examples
    --------
    >>> rules = rules_for_turn(level_turn_aviation(speed_kt=180, bank_deg=27))
    >>> [r.rule for r in rules if r.rule.startswith("radius_27")]
    ['radius_27_deg_squared', 'radius_27_deg_mental']
    """
    if np.ndim(turn.speed):
        raise InputError("rules_for_turn takes a single turn (scalar quantities), not an array of turns")
    speed_kt = turn.speed / KNOT
    bank_deg = float(np.rad2deg(turn.bank))
    rate_dpm = turn.rate / DEG_PER_MIN
    out = []
    for key, rule in RULES.items():
        if rule.condition == "27° bank":
            if abs(bank_deg - 27.0) <= bank_tolerance_deg:
                out.append(apply_rule(key, speed_kt, g=turn.g))
        elif rule.condition == "rate one":
            if abs(rate_dpm - 180.0) <= rate_tolerance_deg_per_min:
                out.append(apply_rule(key, speed_kt, g=turn.g))
        elif rule.inputs[1] == "rate":
            out.append(apply_rule(key, speed_kt, rate_dpm, g=turn.g))
        else:
            out.append(apply_rule(key, speed_kt, bank_deg, g=turn.g))
    return tuple(out)


# --------------------------------------------------------------------------------------------
# Error map of the rules (item 2)
# --------------------------------------------------------------------------------------------


def rule_error_map(*, speeds_kt=None, banks_deg=None, g=G0):
    """Relative error of every rule of thumb over a grid of TAS and bank.

    The general rules are evaluated on every (V, φ) of the grid (the rules "given V and ω" are
    fed the exact ω of the turn at (V, φ)). The rate-one rules only depend on V and live on the
    curve φ = rate-one bank(V); the 27° rules live on the line φ = 27°: their errors have the
    ``speed_kt`` dimension only.

    Parameters
    ----------
    speeds_kt : array_like, shape (n_speed,), optional
        TAS axis, kt. Default 100–300 kt every 2 kt.
    banks_deg : array_like, shape (n_bank,), optional
        Bank axis, deg. Default 5–45° every 0.25°.
    g : float, optional
        Gravity of the exact values, m/s².

    Returns
    -------
    xarray.Dataset
        One data variable per key of :data:`RULES`, the relative error (value − exact)/exact,
        dims ``("speed_kt", "bank_deg")`` or ``("speed_kt",)``, with the rule's label, formula,
        unit, condition and seed section as attributes; coordinate ``rate_one_bank_deg``
        (speed_kt) gives the bank of a rate-one turn.

    References
    ----------
    Seed 001 §2; issue 4, item 2.

    Examples
    --------
    >>> ds = rule_error_map()
    >>> ds["radius_from_bank_84"].dims, ds["radius_27_deg_mental"].dims
    (('speed_kt', 'bank_deg'), ('speed_kt',))
    >>> round(float(ds["radius_27_deg_mental"].sel(speed_kt=200)), 3)
    0.049
    """
    import xarray as xr

    lo, hi = ERROR_MAP_SPEEDS_KT
    v = np.arange(lo, hi + 1.0, 2.0) if speeds_kt is None else np.asarray(speeds_kt, dtype=float)
    lo, hi = ERROR_MAP_BANKS_DEG
    p = np.arange(lo, hi + 0.125, 0.25) if banks_deg is None else np.asarray(banks_deg, dtype=float)
    if v.ndim != 1 or p.ndim != 1:
        raise InputError("speeds_kt and banks_deg must be one-dimensional axes")
    grid = level_turn_aviation(speed_kt=v[:, None], bank_deg=p[None, :], g=g)
    rate_dpm = np.asarray(grid.rate) / DEG_PER_MIN
    rate_one = level_turn_aviation(speed_kt=v, rate_deg_per_min=180.0, g=g)
    data = {}
    for key, rule in RULES.items():
        attrs = {"label": rule.label, "formula": rule.formula, "unit": rule.unit,
                 "condition": rule.condition, "section": f"seed 001 {rule.section}",
                 "long_name": f"relative error of {rule.label}"}
        if len(rule.inputs) == 1:
            result = apply_rule(key, v, g=g)
            data[key] = xr.DataArray(np.asarray(result.relative_error), dims=("speed_kt",), attrs=attrs)
        else:
            second = rate_dpm if rule.inputs[1] == "rate" else p[None, :]
            result = apply_rule(key, v[:, None], second, g=g)
            err = np.broadcast_to(np.asarray(result.relative_error), (v.size, p.size))
            data[key] = xr.DataArray(err, dims=("speed_kt", "bank_deg"), attrs=attrs)
    coords = {
        "speed_kt": ("speed_kt", v, {"units": "kt", "long_name": "true airspeed"}),
        "bank_deg": ("bank_deg", p, {"units": "deg", "long_name": "bank angle"}),
        "rate_one_bank_deg": ("speed_kt", np.rad2deg(np.asarray(rate_one.bank)), {"units": "deg"}),
    }
    return xr.Dataset(data, coords=coords, attrs={"g_mps2": float(g), "source": "seed 001 §2"})


class RuleErrorSummary(NamedTuple):
    """Where a rule of thumb is good, over the points of an error map.

    Attributes
    ----------
    rule : str
        Key of the rule.
    label : str
        The rule in words.
    within_5_percent, within_10_percent : float
        Fraction of the rule's points with |relative error| <= 5 % and <= 10 %.
    max_abs_error : float
        Largest |relative error| on the map.
    speed_range_5_percent_kt : tuple of float
        (min, max) TAS of the points within 5 %, kt; (nan, nan) if none.
    bank_range_5_percent_deg : tuple of float
        (min, max) bank of the points within 5 %, deg (on the rate-one curve or at 27° for the
        rules of those cases); (nan, nan) if none.
    """

    rule: str
    label: str
    within_5_percent: float
    within_10_percent: float
    max_abs_error: float
    speed_range_5_percent_kt: tuple
    bank_range_5_percent_deg: tuple


def rule_error_summary(error_map=None) -> tuple[RuleErrorSummary, ...]:
    """Summarise :func:`rule_error_map`: how much of the map each rule keeps within 5 % and 10 %.

    Parameters
    ----------
    error_map : xarray.Dataset, optional
        From :func:`rule_error_map`; computed with its defaults if omitted.

    Returns
    -------
    tuple of RuleErrorSummary
        In the order of :data:`RULES`.

    References
    ----------
    Seed 001 §2; issue 4, item 2.

    Examples
    --------
    >>> s = {r.rule: r for r in rule_error_summary()}
    >>> s["radius_from_rate_0955"].within_5_percent
    1.0
    """
    ds = rule_error_map() if error_map is None else error_map
    out = []
    for key, rule in RULES.items():
        err = np.abs(ds[key].values)
        if err.ndim == 2:
            speeds, banks = np.meshgrid(ds["speed_kt"].values, ds["bank_deg"].values, indexing="ij")
        else:
            speeds = ds["speed_kt"].values
            banks = ds["rate_one_bank_deg"].values if rule.condition == "rate one" else np.full(err.shape, 27.0)
        good = err <= 0.05

        def span(x):
            return (float(x[good].min()), float(x[good].max())) if good.any() else (np.nan, np.nan)

        out.append(RuleErrorSummary(key, rule.label, float(good.mean()), float((err <= 0.10).mean()),
                                    float(err.max()), span(speeds), span(banks)))
    return tuple(out)


def plot_rule_error_map(error_map=None, *, rules=None):
    """Chart of where each rule of thumb stays within 5 % and 10 % over TAS x bank.

    One panel per rule, TAS (kt) across, bank (°) up: blue within 5 %, yellow within 10 %,
    vermillion beyond (colour-blind safe, :mod:`flightdyn.core.palette`). Rate-one rules are drawn
    along the rate-one bank curve, 27° rules along φ = 27°.

    Parameters
    ----------
    error_map : xarray.Dataset, optional
        From :func:`rule_error_map`; computed with its defaults if omitted.
    rules : sequence of str, optional
        Keys of :data:`RULES` to draw (default all).

    Returns
    -------
    matplotlib.figure.Figure
        Drawn on an Agg canvas (no display needed).

    References
    ----------
    Seed 001 §2; issue 4, item 2.

    Examples
    --------
    >>> fig = plot_rule_error_map(rules=["radius_from_bank_84", "half_turn_27_deg_third"])
    >>> len(fig.axes) >= 2
    True
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.figure import Figure

    ds = rule_error_map() if error_map is None else error_map
    keys = list(RULES) if rules is None else list(rules)
    unknown = [k for k in keys if k not in RULES]
    if unknown:
        raise InputError(f"unknown rule(s) {', '.join(unknown)}; known rules: {', '.join(RULES)}")
    ncols = min(5, len(keys))
    nrows = -(-len(keys) // ncols)
    fig = Figure(figsize=(3.6 * ncols, 3.1 * nrows + 0.6), layout="constrained")
    FigureCanvasAgg(fig)
    from flightdyn.core.palette import LEVEL_COLOURS

    cmap = ListedColormap([LEVEL_COLOURS[1], LEVEL_COLOURS[2], LEVEL_COLOURS[3]])
    norm = BoundaryNorm([0.0, 5.0, 10.0, 15.0], cmap.N)
    v = ds["speed_kt"].values
    p = ds["bank_deg"].values
    mappable = None
    for i, key in enumerate(keys):
        ax = fig.add_subplot(nrows, ncols, i + 1)
        rule = RULES[key]
        err_pct = np.minimum(100.0 * np.abs(ds[key].values), 14.99)  # > 10 % is one colour
        if ds[key].ndim == 2:
            mappable = ax.pcolormesh(v, p, err_pct.T, cmap=cmap, norm=norm, shading="auto", rasterized=True)
            ax.contour(v, p, err_pct.T, levels=[5.0, 10.0], colors="k", linewidths=0.6)
        else:
            curve = ds["rate_one_bank_deg"].values if rule.condition == "rate one" else np.full(v.shape, 27.0)
            ax.set_facecolor("#f0f0f0")
            mappable = ax.scatter(v, curve, c=err_pct, cmap=cmap, norm=norm, s=12)
        ax.set_xlim(v.min(), v.max())
        ax.set_ylim(p.min(), p.max())
        ax.set_title(f"{rule.formula}  [{rule.unit}]\n{rule.condition or 'general'} · {rule.section}", fontsize=8)
        ax.set_xlabel("true airspeed V (kt)")
        ax.set_ylabel("bank φ (°)")
    if mappable is not None:
        cbar = fig.colorbar(mappable, ax=fig.axes, ticks=[2.5, 7.5, 12.5], shrink=0.6)
        cbar.ax.set_yticklabels(["≤ 5 %", "5–10 %", "> 10 %"])
        cbar.set_label("|relative error| of the rule (%)")
    fig.suptitle(f"Rules of thumb of the level turn against the exact relations (g = {ds.attrs.get('g_mps2', G0):g} m/s²)")
    return fig


# --------------------------------------------------------------------------------------------
# The seed's three tables (item 3)
# --------------------------------------------------------------------------------------------


def _round_half_up(x, decimals: int):
    scale = 10.0 ** decimals
    return np.floor(np.asarray(x) * scale + 0.5) / scale


@dataclass(frozen=True)
class TurnTable:
    """One of the seed's tables of exact values: a quantity over TAS (rows) x bank (columns).

    Attributes
    ----------
    quantity : {"radius", "rate", "half-turn"}
        Turn radius, rate of turn, or time for a 180° turn.
    unit : str
        "NM", "°/min" or "s".
    decimals : int
        Decimals the seed prints (1 for the radius, 0 otherwise).
    speeds_kt : ndarray, shape (n_speed,)
        TAS of the rows, kt.
    banks_deg : ndarray, shape (n_bank,)
        Bank of the columns, deg.
    values : ndarray, shape (n_speed, n_bank)
        The exact values rounded half-up at the seed's precision.
    exact : ndarray, shape (n_speed, n_bank)
        The exact values.
    g : float
        Gravity used, m/s².
    """

    quantity: str
    unit: str
    decimals: int
    speeds_kt: np.ndarray
    banks_deg: np.ndarray
    values: np.ndarray
    exact: np.ndarray
    g: float


def turn_table(kind: TableKind, *, g=G0, speeds_kt=SEED_SPEEDS_KT, banks_deg=SEED_BANKS_DEG) -> TurnTable:
    """One of the seed's three tables of exact values, at the seed's precision.

    Parameters
    ----------
    kind : {"radius", "rate", "half-turn"}
        Radius (NM, 0.1), rate of turn (°/min, 1) or time for 180° (s, 1).
    g : float, optional
        Gravity, m/s². Default :data:`~flightdyn.core.constants.G0`; with :data:`SEED_G` = 9.81 the
        default axes give the seed's table cell for cell.
    speeds_kt : array_like, shape (n_speed,), optional
        TAS of the rows, kt (default the seed's 120–280 kt every 20 kt).
    banks_deg : array_like, shape (n_bank,), optional
        Bank of the columns, deg (default the seed's 10, 15, 20, 25, 27, 30°).

    Returns
    -------
    TurnTable

    Raises
    ------
    InputError
        For an unknown ``kind`` or a value outside its range.

    References
    ----------
    Seed 001, last page ("Valeurs théoriques"): tables of R (Nm), ω (°/mn), T180 (s).

    Examples
    --------
    >>> t = turn_table("radius", g=9.81)
    >>> t.values[0].tolist()
    [1.2, 0.8, 0.6, 0.4, 0.4, 0.4]
    >>> turn_table("half-turn", g=9.81).values[3, 4]
    np.float64(58.0)
    """
    if kind not in TABLE_KINDS:
        raise InputError(f"table = {kind!r} is not a table of the seed; choose one of {', '.join(TABLE_KINDS)}")
    unit, decimals = TABLE_KINDS[kind]
    v = np.asarray(speeds_kt, dtype=float)
    p = np.asarray(banks_deg, dtype=float)
    if v.ndim != 1 or p.ndim != 1 or v.size == 0 or p.size == 0:
        raise InputError("speeds_kt and banks_deg must be non-empty one-dimensional axes")
    turn = level_turn_aviation(speed_kt=v[:, None], bank_deg=p[None, :], g=g)
    if kind == "radius":
        exact = np.asarray(turn.radius) / NAUTICAL_MILE
    elif kind == "rate":
        exact = np.asarray(turn.rate) / DEG_PER_MIN
    else:
        exact = np.asarray(turn.half_turn_time)
    return TurnTable(kind, unit, decimals, v, p, _round_half_up(exact, decimals), exact, float(g))


def radius_table(*, g=G0) -> TurnTable:
    """The seed's table of turn radius, NM to 0.1, V = 120–280 kt x φ = 10–30°.

    Parameters
    ----------
    g : float, optional
        Gravity, m/s² (9.81 reproduces the seed).

    Returns
    -------
    TurnTable

    References
    ----------
    Seed 001, last page, "Rayon R du virage, en Nm".

    Examples
    --------
    >>> radius_table(g=9.81).values[-1].tolist()
    [6.5, 4.3, 3.1, 2.4, 2.2, 2.0]
    """
    return turn_table("radius", g=g)


def rate_table(*, g=G0) -> TurnTable:
    """The seed's table of rate of turn, °/min to 1, V = 120–280 kt x φ = 10–30°.

    Parameters
    ----------
    g : float, optional
        Gravity, m/s² (9.81 reproduces the seed).

    Returns
    -------
    TurnTable

    References
    ----------
    Seed 001, last page, "Vitesse ω du virage, en degrés par minute".

    Examples
    --------
    >>> rate_table(g=9.81).values[0].astype(int).tolist()
    [96, 146, 199, 255, 278, 315]
    """
    return turn_table("rate", g=g)


def half_turn_table(*, g=G0) -> TurnTable:
    """The seed's table of time for a half turn (180°), s to 1, V = 120–280 kt x φ = 10–30°.

    Parameters
    ----------
    g : float, optional
        Gravity, m/s² (9.81 reproduces the seed).

    Returns
    -------
    TurnTable

    References
    ----------
    Seed 001, last page, "Durée d'un demi-tour (180°), en secondes".

    Examples
    --------
    >>> half_turn_table(g=9.81).values[0].astype(int).tolist()
    [112, 74, 54, 42, 39, 34]
    """
    return turn_table("half-turn", g=g)


class CellChange(NamedTuple):
    """A cell of a seed table whose printed value changes with the gravity.

    Attributes
    ----------
    table : str
        "radius", "rate" or "half-turn".
    speed_kt, bank_deg : float
        Row and column.
    reference_value, value : float
        The printed value with the reference gravity (the seed's) and with the new one.
    reference_exact, exact : float
        The unrounded values.
    """

    table: str
    speed_kt: float
    bank_deg: float
    reference_value: float
    value: float
    reference_exact: float
    exact: float


def gravity_changes(*, g=G0, reference_g=SEED_G) -> tuple[CellChange, ...]:
    """Cells of the seed's three tables whose printed value differs between two gravities.

    Parameters
    ----------
    g : float, optional
        The new gravity, m/s² (default standard gravity 9.80665).
    reference_g : float, optional
        The gravity of the reference tables, m/s² (default the seed's 9.81).

    Returns
    -------
    tuple of CellChange
        Table by table, row by row.

    References
    ----------
    Seed 001 §2 (g = 9.81 m/s²) and last page; SPEC decision 1.

    Examples
    --------
    >>> [(c.table, c.speed_kt, c.bank_deg, c.reference_value, c.value) for c in gravity_changes()][:2]
    [('rate', 160.0, 30.0, 237.0, 236.0), ('half-turn', 160.0, 10.0, 149.0, 150.0)]
    """
    out = []
    for kind in TABLE_KINDS:
        ref = turn_table(kind, g=reference_g)
        new = turn_table(kind, g=g)
        for i, j in np.argwhere(ref.values != new.values):
            out.append(CellChange(kind, float(ref.speeds_kt[i]), float(ref.banks_deg[j]), float(ref.values[i, j]),
                                  float(new.values[i, j]), float(ref.exact[i, j]), float(new.exact[i, j])))
    return tuple(out)


# --------------------------------------------------------------------------------------------
# What a pilot asks (item 4)
# --------------------------------------------------------------------------------------------


class StandardRateTurn(NamedTuple):
    """A standard-rate turn at a TAS, with the 15 % rule beside the exact bank.

    Attributes
    ----------
    name : str
        "rate 1/2", "rate 1", "rate 2" (or "rate k" for another multiple).
    rate_multiple : float
        Multiple of rate one (3 °/s).
    turn : LevelTurn
        The exact turn (bank, load factor, radius, rate, half and full turn times).
    rule : RuleResult
        Bank ≈ 15 % of TAS x rate multiple, deg, against the exact bank.
    """

    name: str
    rate_multiple: float
    turn: LevelTurn
    rule: RuleResult


def _rate_name(multiple: float) -> str:
    return {0.5: "rate 1/2", 1.0: "rate 1", 2.0: "rate 2"}.get(float(multiple), f"rate {multiple:g}")


def standard_rate_bank_15_percent(speed_kt, *, rate_multiple=1.0, g=G0) -> RuleResult:
    """Bank for a standard-rate turn ≈ 15 % of TAS x the rate multiple (7.5 % for rate ½, 30 % for rate 2).

    The seed gives the rate-one case (φ ≈ 0.15 V); the small-angle relation φ ≈ ω V/g it comes
    from scales it in proportion to the rate.

    Parameters
    ----------
    speed_kt : float or array_like
        True airspeed, kt.
    rate_multiple : float, optional
        Multiple of rate one (3 °/s = 180 °/min), > 0.
    g : float, optional
        Gravity of the exact value, m/s².

    Returns
    -------
    RuleResult
        Bank in degrees; ``rule`` is ``"rate_one_bank_15_percent"`` scaled.

    References
    ----------
    Seed 001 §2.1 a–b.

    Examples
    --------
    >>> r = standard_rate_bank_15_percent(120, rate_multiple=0.5)
    >>> round(r.value, 1), round(r.exact, 2)
    (9.0, 9.36)
    """
    k = float(_check(rate_multiple, "rate multiple (of rate one)", ""))
    turn = level_turn_aviation(speed_kt=speed_kt, rate_deg_per_min=180.0 * k, g=g)
    value = 0.15 * k * np.asarray(speed_kt, dtype=float)
    exact = np.rad2deg(np.asarray(turn.bank))
    value, exact = np.broadcast_arrays(value, exact)
    label = f"{_rate_name(k)} bank ≈ {15.0 * k:g} % of TAS"
    return RuleResult("rate_one_bank_15_percent", label, "°", _scalar(value), _scalar(exact),
                      _scalar((value - exact) / exact))


def standard_rate_turn(speed, *, rate_multiple=1.0, g=G0) -> StandardRateTurn:
    """The turn at a multiple of rate one (3 °/s) for a true airspeed.

    Parameters
    ----------
    speed : float or array_like
        True airspeed V, m/s.
    rate_multiple : float, optional
        0.5 (rate ½, 1.5 °/s), 1 (rate one, 3 °/s, a half turn in 1 min) or 2 (6 °/s); > 0.
    g : float, optional
        Gravity, m/s².

    Returns
    -------
    StandardRateTurn

    References
    ----------
    Seed 001 §2.1 b (180 °/min, the holding-pattern turn).

    Examples
    --------
    >>> s = standard_rate_turn(180 * 1852 / 3600, g=9.81)
    >>> s.name, round(float(np.rad2deg(s.turn.bank)), 1), round(s.rule.value, 1)
    ('rate 1', 26.3, 27.0)
    """
    k = float(_check(rate_multiple, "rate multiple (of rate one)", ""))
    turn = level_turn(speed=speed, rate=k * RATE_ONE, g=g)
    rule = standard_rate_bank_15_percent(np.asarray(turn.speed) / KNOT, rate_multiple=k, g=g)
    return StandardRateTurn(_rate_name(k), k, turn, rule)


def standard_rate_turns(speed, *, multiples=(0.5, 1.0, 2.0), g=G0) -> tuple[StandardRateTurn, ...]:
    """Rate ½, rate one and rate two turns at a true airspeed.

    Parameters
    ----------
    speed : float or array_like
        True airspeed V, m/s.
    multiples : sequence of float, optional
        Multiples of rate one (default ½, 1, 2).
    g : float, optional
        Gravity, m/s².

    Returns
    -------
    tuple of StandardRateTurn

    References
    ----------
    Seed 001 §2.1.

    Examples
    --------
    >>> [s.name for s in standard_rate_turns(100.0)]
    ['rate 1/2', 'rate 1', 'rate 2']
    """
    return tuple(standard_rate_turn(speed, rate_multiple=k, g=g) for k in multiples)


class HoldingTurn(NamedTuple):
    """The turn flown in a holding pattern: rate one, or less if that needs too much bank.

    Attributes
    ----------
    bank : float or ndarray
        Bank flown, rad: the lesser of the rate-one bank and ``max_bank``.
    limited_by : str or ndarray of str
        "rate one" where the rate-one bank is the lesser, "bank limit" elsewhere.
    rate_one_bank : float or ndarray
        Bank of a rate-one turn at that TAS, rad.
    max_bank : float
        The bank limit, rad (25° by default, 30° in the variant).
    turn : LevelTurn
        The turn flown at ``bank``.
    """

    bank: object
    limited_by: object
    rate_one_bank: object
    max_bank: float
    turn: LevelTurn


def holding_turn(speed, *, max_bank=HOLDING_MAX_BANK, g=G0) -> HoldingTurn:
    """Bank of a holding-pattern turn: the lesser of the rate-one bank and ``max_bank``.

    Parameters
    ----------
    speed : float or array_like
        True airspeed V, m/s.
    max_bank : float, optional
        Bank limit, rad, in (0, π/2): 25° by default (:data:`HOLDING_MAX_BANK`); pass
        ``np.deg2rad(30)`` for the 30° variant.
    g : float, optional
        Gravity, m/s².

    Returns
    -------
    HoldingTurn

    References
    ----------
    Seed 001 §2.1 b and §2.2 b (holding patterns, 27° above 180 kt in the seed's practice).

    Examples
    --------
    >>> h = holding_turn(180 * 1852 / 3600)
    >>> h.limited_by, round(float(np.rad2deg(h.bank)), 1), round(h.turn.radius / 1852, 2)
    ('bank limit', 25.0, 1.01)
    >>> h30 = holding_turn(180 * 1852 / 3600, max_bank=np.deg2rad(30))
    >>> h30.limited_by, round(float(np.rad2deg(h30.bank)), 1)
    ('rate one', 26.3)
    """
    limit = float(_check(max_bank, "holding bank limit", "deg", scale=np.pi / 180.0, high=90.0))
    rate_one = level_turn(speed=speed, rate=RATE_ONE, g=g)
    phi1 = np.asarray(rate_one.bank)
    bank = np.minimum(phi1, limit)
    limited = np.where(phi1 <= limit, "rate one", "bank limit")
    turn = level_turn(speed=rate_one.speed, bank=bank, g=g)
    return HoldingTurn(_scalar(bank), limited.item() if limited.ndim == 0 else limited, rate_one.bank, limit, turn)
