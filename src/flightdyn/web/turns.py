"""The turn route of the explorer: ``/api/turn`` (``flightdyn turn --json``) and the seed's tables."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from flightdyn.conditions import true_airspeed
from flightdyn.core.constants import G0, KNOT, NAUTICAL_MILE
from flightdyn.core.errors import InputError
from flightdyn.core.jsonable import finite_or_none
from flightdyn.core.units import parse_altitude, parse_angle, parse_duration, parse_length, parse_rate, parse_speed
from flightdyn.turns.relations import SEED_G, check_gravity, check_turn_quantity, level_turn_aviation
from flightdyn.turns.rules import RULES, rules_for_turn
from flightdyn.turns.tables import SEED_BANKS_DEG, SEED_SPEEDS_KT, gravity_changes, turn_table
from flightdyn.web.conditions import TABLE_MAX_AXIS, TURN, matrix_record
from flightdyn.web.parsing import Params
from flightdyn.web.parsing import choice_parser as _choice
from flightdyn.web.parsing import float_parser as _float


_TURN_QUANTITIES = ("speed", "bank", "radius", "rate", "half_turn")
#: Each given quantity of the API: its keyword of :func:`~flightdyn.turns.relations.level_turn_aviation` and its
#: name in :data:`~flightdyn.turns.relations.TURN_BOUNDS`.
_CHECKED = {"speed": ("speed_kt", "speed"), "bank": ("bank_deg", "bank"), "radius": ("radius_nm", "radius"),
            "rate": ("rate_deg_per_min", "rate"), "half_turn": ("half_turn_s", "half_turn_time")}
#: The API's name of a quantity the library names otherwise (its parameter ``half_turn``).
_WEB_QUANTITY = {"half_turn_time": "half_turn"}


def _tas(speed, altitude, what: str = "speed") -> float:
    return true_airspeed(speed, altitude, what=what, altitude_name="altitude")


def api_turn(raw: Mapping) -> dict:
    """``flightdyn turn --json``: any two of speed, bank, radius, rate, half_turn; or ``table=``."""
    p = Params(raw, TURN, "/api/turn")
    g = p.get("g", _float("gravity g"))
    g = G0 if g is None else p.checked("g", check_gravity, g)
    table = p.get("table", _choice("table", ("radius", "rate", "half-turn")))
    if table is not None:
        _refuse(p, [*_TURN_QUANTITIES, "altitude"], "table")
        return _turn_table(p, table, g)
    _refuse(p, ["speeds", "banks"], "the turn relations (they set the axes of table)")
    given = [name for name in _TURN_QUANTITIES if p.given(name)]
    if p.given("rate") and p.given("half_turn"):
        raise InputError("rate and half_turn are the same quantity (T180 = 180° / rate): give one of them "
                         "and one of speed, bank, radius")
    if len(given) != 2:
        got = ", ".join(given) if given else "none"
        raise InputError(f"a level turn needs exactly two of speed, bank, radius, rate, half_turn; got {got}"
                         + (" (over-determined)" if len(given) > 2 else "") + "; or use table=radius|rate|half-turn")
    altitude = p.get("altitude", parse_altitude)
    speed = p.get("speed", parse_speed)
    if altitude is not None and not (speed is not None and speed.kind == "mach"):
        raise InputError("altitude applies to a Mach speed (M0.7); remove it")
    kw = {}
    if speed is not None:
        kw["speed_kt"] = _tas(speed, altitude) / KNOT
    if p.given("bank"):
        kw["bank_deg"] = float(np.rad2deg(p.get("bank", parse_angle)))
    if p.given("radius"):
        kw["radius_nm"] = p.get("radius", parse_length) / NAUTICAL_MILE
    if p.given("rate"):
        kw["rate_deg_per_min"] = float(np.rad2deg(p.get("rate", parse_rate)) * 60.0)
    if p.given("half_turn"):
        kw["half_turn_s"] = p.get("half_turn", parse_duration)
    for name, (key, quantity) in _CHECKED.items():  # each given value checked alone: its error names its box
        if key in kw:
            p.checked(name, check_turn_quantity, kw[key], quantity, aviation=True)
    turn = level_turn_aviation(g=g, **kw)
    record = turn.record()
    record["given"] = given
    rules = []
    for r in rules_for_turn(turn):
        rule = RULES.get(r.rule)
        rules.append({"rule": r.rule, "label": r.label, "unit": r.unit, "value": finite_or_none(r.value), "exact": finite_or_none(r.exact),
                      "relative_error": finite_or_none(r.relative_error), "formula": rule.formula if rule else r.label,
                      "case": str(rule.condition) if rule else "general",
                      "quantity": _WEB_QUANTITY.get(rule.quantity, rule.quantity) if rule else None})
    record["rules_of_thumb"] = rules
    return record


def _refuse(p: Params, names, mode: str) -> None:
    for name in names:
        if p.given(name):
            raise InputError(f"{name} does not apply to {mode}")


def _turn_table(p: Params, kind: str, g: float) -> dict:
    speeds = SEED_SPEEDS_KT
    banks = SEED_BANKS_DEG
    # each axis is counted from its ranges before any list is made (items(most=...))
    if p.given("speeds"):
        speeds = [v / KNOT for v in p.items("speeds", lambda t: _tas(parse_speed(t), None, "speeds value"), "speeds",
                                            most=TABLE_MAX_AXIS)]
    if p.given("banks"):
        banks = [float(np.rad2deg(b)) for b in p.items("banks", parse_angle, "banks", most=TABLE_MAX_AXIS)]
    tab = turn_table(kind, g=g, speeds_kt=speeds, banks_deg=banks)
    values = tab.values.astype(int) if tab.decimals == 0 else np.round(tab.values, tab.decimals)
    seed_axes = tuple(tab.speeds_kt) == SEED_SPEEDS_KT and tuple(tab.banks_deg) == SEED_BANKS_DEG
    changes = [c for c in gravity_changes(g=g) if c.table == kind] if seed_axes and g != SEED_G else []
    return {"table": tab.quantity, "unit": tab.unit, "decimals": tab.decimals, "g_mps2": tab.g,
            "speeds_kt": list(tab.speeds_kt), "banks_deg": list(tab.banks_deg), "values": values.tolist(),
            "exact": matrix_record(tab.exact),
            "differs_from_seed": [{"speed_kt": c.speed_kt, "bank_deg": c.bank_deg, "seed_value": c.reference_value,
                                   "value": c.value} for c in changes]}
