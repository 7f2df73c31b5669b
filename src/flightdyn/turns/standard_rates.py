"""What a pilot asks of a level turn: the rate ½, 1 and 2 turns at a speed, with the 15 % bank rule,
and the bank of a holding-pattern turn (seed 001 §2.1 b, §2.2 b).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from flightdyn.core.constants import G0, KNOT
from flightdyn.turns.relations import RATE_ONE, LevelTurn, check_open_range, level_turn, level_turn_aviation
from flightdyn.turns.rules import RuleResult

#: Default bank limit of a holding turn, rad (the lesser of rate one and 25°; 30° is the variant).
HOLDING_MAX_BANK = np.deg2rad(25.0)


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
    >>> round(float(r.value), 1), round(float(r.exact), 2)
    (9.0, 9.36)
    """
    k = float(check_open_range(rate_multiple, "rate multiple (of rate one)", ""))
    turn = level_turn_aviation(speed_kt=speed_kt, rate_deg_per_min=180.0 * k, g=g)
    value = 0.15 * k * np.asarray(speed_kt, dtype=float)
    exact = np.rad2deg(np.asarray(turn.bank))
    value, exact = (np.array(x) for x in np.broadcast_arrays(value, exact))
    label = f"{_rate_name(k)} bank ≈ {15.0 * k:g} % of TAS"
    return RuleResult("rate_one_bank_15_percent", label, "°", value, exact, (value - exact) / exact)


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
    >>> s.name, round(float(np.rad2deg(s.turn.bank)), 1), round(float(s.rule.value), 1)
    ('rate 1', 26.3, 27.0)
    """
    k = float(check_open_range(rate_multiple, "rate multiple (of rate one)", ""))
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
    bank : ndarray
        Bank flown, rad: the lesser of the rate-one bank and ``max_bank``.
    limited_by : ndarray of str
        "rate one" where the rate-one bank is the lesser, "bank limit" elsewhere.
    rate_one_bank : ndarray
        Bank of a rate-one turn at that TAS, rad.
    max_bank : float
        The bank limit, rad (25° by default, 30° in the variant).
    turn : LevelTurn
        The turn flown at ``bank``.
    """

    bank: np.ndarray
    limited_by: np.ndarray
    rate_one_bank: np.ndarray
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
    >>> str(h.limited_by), round(float(np.rad2deg(h.bank)), 1), round(float(h.turn.radius) / 1852, 2)
    ('bank limit', 25.0, 1.01)
    >>> h30 = holding_turn(180 * 1852 / 3600, max_bank=np.deg2rad(30))
    >>> str(h30.limited_by), round(float(np.rad2deg(h30.bank)), 1)
    ('rate one', 26.3)
    """
    limit = float(check_open_range(max_bank, "holding bank limit", "deg", scale=np.pi / 180.0, high=90.0))
    rate_one = level_turn(speed=speed, rate=RATE_ONE, g=g)
    phi1 = np.asarray(rate_one.bank)
    bank = np.minimum(phi1, limit)
    limited = np.where(phi1 <= limit, "rate one", "bank limit")
    turn = level_turn(speed=rate_one.speed, bank=bank, g=g)
    return HoldingTurn(bank, limited, rate_one.bank, limit, turn)
