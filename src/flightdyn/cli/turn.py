"""The ``flightdyn turn`` command: level turns in the units pilots use, tables, aircraft limits.

Forms (exactly one):

- any two of ``--speed --bank --radius --rate --half-turn`` (and ``--g``): the full turn, with the
  rules of thumb beside the exact values;
- ``--table radius|rate|half-turn``: the seed's tables (``--g 9.81`` gives them cell for cell);
- ``--speed S --standard-rates``: rate ½, 1 and 2 turns and the holding-pattern bank;
- ``--aircraft NAME --altitude H --mach M``: the steepest level turn the aircraft model can hold;
- ``--error-map FILE``: the chart of where each rule of thumb stays within 5 % and 10 %.
"""

from __future__ import annotations

import csv
import io
import sys

import numpy as np

from flightdyn.core.constants import FOOT, G0, KNOT, NAUTICAL_MILE
from flightdyn.core.errors import FlightdynError, InputError
from flightdyn.core.files import check_output_file
from flightdyn.plotting.style import save_figure
from flightdyn.core.units import (
    parse_altitude,
    parse_angle,
    parse_duration,
    parse_float,
    parse_length,
    parse_mach,
    parse_rate,
    parse_speed,
    parse_values,
)
from flightdyn.cli._common import add_command, fmt, print_json, table, typed
from flightdyn.conditions import condition_kwargs, parse_mass_coeff, parse_static_margin, true_airspeed
from flightdyn.model.registry import get_aircraft, list_aircraft
from flightdyn.turns.performance import turn_limits
from flightdyn.turns.relations import SEED_G, check_gravity, level_turn_aviation
from flightdyn.turns.rules import RULES, rules_for_turn
from flightdyn.turns.standard_rates import HOLDING_MAX_BANK, holding_turn, standard_rate_turns
from flightdyn.turns.tables import SEED_BANKS_DEG, SEED_SPEEDS_KT, gravity_changes, turn_table

_EPILOG = """examples:
  flightdyn turn --speed 180kt --bank 27deg
  flightdyn turn --speed 180kt --rate 180 --json          (rate in deg/min unless a unit is given)
  flightdyn turn --bank 25 --radius 2NM                   (radius in NM unless a unit is given)
  flightdyn turn --speed 250kt --half-turn 60s
  flightdyn turn --speed M0.7 --altitude FL330 --bank 25  (a Mach number needs an altitude)
  flightdyn turn --table radius --g 9.81                  (the seed's table, cell for cell)
  flightdyn turn --table half-turn --csv
  flightdyn turn --speed 180kt --standard-rates --holding-max-bank 30
  flightdyn turn --aircraft A320 --altitude 10000 --mach 0.7 --mass-coeff 0.5 --static-margin 0.2
  flightdyn turn --aircraft all --altitude FL330 --mach 0.78 --json
  flightdyn turn --aircraft A320 --chart a320_turns.png
  flightdyn turn --error-map rules.png

units: speed 180kt, 92.6m/s, M0.7 (bare numbers are kt); angles in degrees unless a unit is given;
radius 0.9NM, 1700m, 5600ft (bare: NM); rate 180deg/min, 3deg/s (bare: deg/min); time 60s, 1min
(bare: s); altitude 8000, 8000m, 26000ft, FL260.
The turn relations take g = 9.80665 m/s² unless --g is given (the seed's tables used 9.81)."""

#: Most rows (or columns) of a printed turn table.
MAX_TABLE_AXIS = 1000

_QUANTITY_FLAGS = (("speed", "--speed"), ("bank", "--bank"), ("radius", "--radius"), ("rate", "--rate"),
                   ("half_turn", "--half-turn"))


def register(subparsers) -> None:
    """Add the ``turn`` sub-command to ``subparsers``."""
    p = add_command(
        subparsers, "turn", epilog=_EPILOG,
        help="coordinated level turn: radius, rate, bank; rules of thumb; the seed's tables; aircraft limits",
        description="Coordinated level turn at constant speed and altitude (seed 001): give any two of "
        "speed, bank, radius, rate and half-turn time and get the others, with the pilots' rules of thumb "
        "beside the exact values; or print the seed's tables; or the rate 1/2, 1, 2 turns at a speed; or "
        "the steepest turn an aircraft of the model can hold.",
    )
    q = p.add_argument_group("turn quantities (give any two)")
    q.add_argument("--speed", type=typed(parse_speed, "speed"), metavar="V",
                   help="true airspeed: 180kt, 92.6m/s (bare number: kt), or M0.7 with --altitude")
    q.add_argument("--bank", type=typed(parse_angle, "angle"), metavar="PHI", help="bank angle, 0 < bank < 90 deg (27deg, 27)")
    q.add_argument("--radius", type=typed(parse_length, "length"), metavar="R", help="turn radius (0.9NM, 1700m; bare: NM)")
    q.add_argument("--rate", type=typed(parse_rate, "rate"), metavar="OMEGA",
                   help="rate of turn (180deg/min, 3deg/s; bare: deg/min)")
    q.add_argument("--half-turn", type=typed(parse_duration, "duration"), metavar="T",
                   help="time for a 180 deg turn (60s, 1min; bare: s)")
    p.add_argument("--g", type=typed(lambda t: parse_float(t, "gravity g"), "number"), metavar="G",
                   help="gravity in m/s² for the turn relations and tables (default 9.80665; the seed used 9.81)")
    t = p.add_argument_group("the seed's tables")
    t.add_argument("--table", choices=("radius", "rate", "half-turn"),
                   help="print one of the seed's three tables of exact values")
    t.add_argument("--speeds", nargs="+", metavar="V", help="table rows, TAS: values or START:STOP:STEP (default 120 ... 280 kt every 20)")
    t.add_argument("--banks", nargs="+", metavar="PHI", help="table columns, bank: values or START:STOP:STEP (default 10 15 20 25 27 30 deg)")
    t.add_argument("--csv", action="store_true", help="print the table as CSV")
    s = p.add_argument_group("pilot questions")
    s.add_argument("--standard-rates", action="store_true",
                   help="with --speed only: rate 1/2, 1 and 2 turns and the holding-pattern bank")
    s.add_argument("--holding-max-bank", type=typed(parse_angle, "angle"), metavar="PHI",
                   help="bank limit of the holding turn (default 25 deg; 30 is the other usual value)")
    s.add_argument("--error-map", metavar="FILE",
                   help="write the rules-of-thumb error map (V 100-300 kt x bank 5-45 deg) to FILE (.png, .svg, .pdf)")
    a = p.add_argument_group("aircraft limits (the trimmed aircraft model in a coordinated level turn)")
    a.add_argument("--aircraft", metavar="NAME",
                   help="A320, B737-800, A319, A321, B737-700, B737-300 (any case, dash optional), a .toml file, or all")
    a.add_argument("--altitude", type=typed(parse_altitude, "altitude"), metavar="H",
                   help="altitude: 8000, 8000m, 26000ft or FL260 (also converts a Mach --speed to TAS)")
    a.add_argument("--mach", type=typed(parse_mach, "mach"), metavar="M", help="Mach number, 0 < M < 1 (0.7 or M0.7)")
    a.add_argument("--mass-coeff", type=typed(parse_mass_coeff, "number"), default=0.5,
                   metavar="KM", help="mass coefficient k_m in [0.1, 1] (eq. 8), default 0.5")
    a.add_argument("--static-margin", type=typed(parse_static_margin, "number"), default=0.2,
                   metavar="MS", help="static margin m_s (eq. 78), default 0.2")
    a.add_argument("--chart", metavar="FILE",
                   help="write the turn-performance chart (limiting bank and radius vs Mach at 3000, 6000, 10000 m)")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=cmd_turn)


# --------------------------------------------------------------------------------------------


def _given(args) -> list[str]:
    return [flag for name, flag in _QUANTITY_FLAGS if getattr(args, name) is not None]


def _refuse(args, flags: list[str], mode: str) -> None:
    """Refuse flags that mean nothing in ``mode``."""
    for flag in flags:
        dest = flag.lstrip("-").replace("-", "_")
        value = getattr(args, dest)
        if value not in (None, False):
            raise InputError(f"{flag} does not apply to {mode}; see 'flightdyn turn --help'")


def cmd_turn(args) -> int:
    """``flightdyn turn``: dispatch on the form used."""
    if args.json and args.csv:
        raise InputError("--json and --csv are exclusive: choose one output format")
    if args.csv and args.table is None:
        raise InputError("--csv applies to --table only")
    for flag, path in (("--error-map", args.error_map), ("--chart", args.chart)):
        if path is not None:
            check_output_file(path, suffixes=(".png", ".svg", ".pdf"), what=flag)
    if args.g is not None:
        check_gravity(args.g)  # before any work (the turn relations check it again)
    if args.table is not None:
        _refuse(args, [f for _, f in _QUANTITY_FLAGS] + ["--aircraft", "--standard-rates", "--error-map", "--chart",
                                                         "--altitude", "--mach", "--holding-max-bank"], "--table")
        return _cmd_table(args)
    _refuse(args, ["--speeds", "--banks"], "this form (they set the axes of --table)")
    if args.aircraft is not None or args.chart is not None:
        _refuse(args, ["--bank", "--radius", "--rate", "--half-turn", "--standard-rates", "--error-map", "--g",
                       "--holding-max-bank"],
                "--aircraft (the aircraft model flies at standard gravity; give --speed or --mach and --altitude)")
        return _cmd_aircraft(args)
    _refuse(args, ["--mach"], "the turn relations (use --speed M0.7 --altitude H, or --aircraft)")
    if args.error_map is not None:
        _refuse(args, [f for _, f in _QUANTITY_FLAGS] + ["--standard-rates", "--altitude", "--holding-max-bank"],
                "--error-map")
        return _cmd_error_map(args)
    if args.standard_rates:
        extra = [f for f in _given(args) if f != "--speed"]
        if args.speed is None or extra:
            raise InputError("--standard-rates takes --speed only (e.g. --speed 180kt --standard-rates)"
                             + (f"; remove {', '.join(extra)}" if extra else ""))
        return _cmd_standard_rates(args)
    _refuse(args, ["--holding-max-bank"], "the turn relations (it goes with --standard-rates)")
    return _cmd_relation(args)


def _g(args) -> float:
    return G0 if args.g is None else float(args.g)


def _tas(speed, altitude, *, what: str = "--speed", altitude_allowed: bool = True) -> float:
    """True airspeed (m/s) of a parsed speed (:func:`flightdyn.conditions.true_airspeed`)."""
    return true_airspeed(speed, altitude, what=what, altitude_name="--altitude" if altitude_allowed else None)


# --- any two quantities -----------------------------------------------------------------------


def _cmd_relation(args) -> int:
    given = _given(args)
    if args.rate is not None and args.half_turn is not None:
        raise InputError("--rate and --half-turn are the same quantity (T180 = 180° / rate): give one of them "
                         "and one of --speed, --bank, --radius")
    if len(given) != 2:
        got = ", ".join(given) if given else "none"
        raise InputError(
            f"a level turn needs exactly two of --speed, --bank, --radius, --rate, --half-turn; got {got}"
            + (" (over-determined)" if len(given) > 2 else "")
            + "; or use --table, --standard-rates, --aircraft or --error-map (see 'flightdyn turn --help')"
        )
    if args.altitude is not None and not (args.speed is not None and args.speed.kind == "mach"):
        raise InputError("--altitude applies to a Mach --speed (M0.7) or to --aircraft; remove it")
    kw = {}
    if args.speed is not None:
        kw["speed_kt"] = _tas(args.speed, args.altitude) / KNOT
    if args.bank is not None:
        kw["bank_deg"] = float(np.rad2deg(args.bank))
    if args.radius is not None:
        kw["radius_nm"] = args.radius / NAUTICAL_MILE
    if args.rate is not None:
        kw["rate_deg_per_min"] = float(np.rad2deg(args.rate) * 60.0)
    if args.half_turn is not None:
        kw["half_turn_s"] = args.half_turn
    turn = level_turn_aviation(g=_g(args), **kw)
    rules = rules_for_turn(turn)
    record = turn.record()
    record["given"] = [flag.lstrip("-").replace("-", "_") for flag in given]
    record["rules_of_thumb"] = [
        {"rule": r.rule, "label": r.label, "unit": r.unit, "value": r.value, "exact": r.exact,
         "relative_error": r.relative_error}
        for r in rules
    ]
    if args.json:
        print_json(record)
        return 0
    print("\n".join(_turn_lines(record, given)))
    print()
    print("Rules of thumb (seed 001 §2) beside the exact values:")
    print(_rules_table(rules))
    return 0


def _turn_lines(rec: dict, given: list[str]) -> list[str]:
    mark = {flag: "  (given)" for flag in given}
    return [
        f"Coordinated level turn, g = {rec['g_mps2']:g} m/s²",
        f"  true airspeed     {rec['speed_kt']:.1f} kt  ({rec['speed_mps']:.2f} m/s){mark.get('--speed', '')}",
        f"  bank              {rec['bank_deg']:.2f}°{mark.get('--bank', '')}",
        f"  load factor       {rec['load_factor']:.3f} g",
        f"  radius            {rec['radius_nm']:.3f} NM  ({rec['radius_m']:.0f} m, {rec['radius_ft']:.0f} ft)"
        f"{mark.get('--radius', '')}",
        f"  rate              {rec['rate_deg_per_min']:.1f}°/min  ({rec['rate_deg_per_s']:.2f}°/s, "
        f"{rec['rate_rad_per_s']:.5f} rad/s){mark.get('--rate', '')}",
        f"  half turn (180°)  {rec['half_turn_s']:.1f} s{mark.get('--half-turn', '')}",
        f"  full turn (360°)  {rec['full_turn_s']:.1f} s",
    ]


def _rules_table(rules) -> str:
    rows = []
    for r in rules:
        rule = RULES.get(r.rule)
        formula = rule.formula if rule is not None else r.label
        where = str(rule.condition) if rule is not None else "general"
        rows.append([formula, where, f"{r.value:.4g} {r.unit}", f"{r.exact:.4g} {r.unit}", f"{100 * r.relative_error:+.1f} %"])
    return table(["rule", "case", "rule gives", "exact", "error"], rows)


# --- tables -----------------------------------------------------------------------------------


def _cmd_table(args) -> int:
    speeds = SEED_SPEEDS_KT
    banks = SEED_BANKS_DEG
    if args.speeds:
        speeds = parse_values(args.speeds, lambda t: _tas(parse_speed(t), None, what="--speeds value",
                                                          altitude_allowed=False) / KNOT,
                              "--speeds", unit="kt", max_count=MAX_TABLE_AXIS)
    if args.banks:
        banks = parse_values(args.banks, lambda t: float(np.rad2deg(parse_angle(t))), "--banks", unit="deg",
                             max_count=MAX_TABLE_AXIS)
    g = _g(args)
    tab = turn_table(args.table, g=g, speeds_kt=speeds, banks_deg=banks)
    values = tab.values.astype(int) if tab.decimals == 0 else np.round(tab.values, tab.decimals)
    seed_axes = tuple(tab.speeds_kt) == SEED_SPEEDS_KT and tuple(tab.banks_deg) == SEED_BANKS_DEG
    changes = [c for c in gravity_changes(g=g) if c.table == args.table] if seed_axes and g != SEED_G else []
    if args.json:
        print_json({
            "table": tab.quantity, "unit": tab.unit, "decimals": tab.decimals, "g_mps2": tab.g,
            "speeds_kt": tab.speeds_kt, "banks_deg": tab.banks_deg, "values": values, "exact": tab.exact,
            "differs_from_seed": [{"speed_kt": c.speed_kt, "bank_deg": c.bank_deg, "seed_value": c.reference_value,
                                   "value": c.value} for c in changes],
        })
        return 0
    if args.csv:
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(["speed_kt/bank_deg"] + [f"{b:g}" for b in tab.banks_deg])
        for v, row in zip(tab.speeds_kt, values):
            writer.writerow([f"{v:g}"] + [f"{x:.{tab.decimals}f}" for x in row])
        sys.stdout.write(buf.getvalue())
        return 0
    titles = {"radius": "Turn radius R", "rate": "Rate of turn ω", "half-turn": "Time for a half turn (180°)"}
    print(f"{titles[tab.quantity]}, in {tab.unit}, against TAS (rows) and bank (columns); g = {tab.g:g} m/s²")
    rows = [[f"{v:g} kt"] + [f"{x:.{tab.decimals}f}" for x in row] for v, row in zip(tab.speeds_kt, values)]
    print(table(["V \\ φ"] + [f"{b:g}°" for b in tab.banks_deg], rows))
    if seed_axes and g == SEED_G:
        print("\nWith g = 9.81 m/s², as in seed 001: the seed's table, cell for cell.")
    elif changes:
        print(f"\nCells that differ from the seed's table (computed with g = {SEED_G:g} m/s²):")
        for c in changes:
            print(f"  {c.speed_kt:g} kt, {c.bank_deg:g}°: seed {c.reference_value:.{tab.decimals}f}, "
                  f"here {c.value:.{tab.decimals}f} (exact {c.reference_exact:.4f} -> {c.exact:.4f})")
    elif seed_axes:
        print(f"\nEvery cell equals the seed's table (computed with g = {SEED_G:g} m/s²).")
    return 0


# --- pilot questions --------------------------------------------------------------------------


def _cmd_standard_rates(args) -> int:
    g = _g(args)
    v = _tas(args.speed, args.altitude)
    if args.altitude is not None and args.speed.kind != "mach":
        raise InputError("--altitude applies to a Mach --speed (M0.7); remove it")
    turns = standard_rate_turns(v, g=g)
    max_bank = HOLDING_MAX_BANK if args.holding_max_bank is None else args.holding_max_bank
    hold = holding_turn(v, max_bank=max_bank, g=g)
    doc = {
        "speed_kt": v / KNOT,
        "speed_mps": v,
        "g_mps2": g,
        "standard_rates": [
            {"name": s.name, "rate_multiple": s.rate_multiple, **s.turn.record(),
             "rule_bank_deg": s.rule.value, "rule_label": s.rule.label, "rule_relative_error": s.rule.relative_error}
            for s in turns
        ],
        "holding": {"max_bank_deg": float(np.rad2deg(hold.max_bank)), "rate_one_bank_deg": float(np.rad2deg(hold.rate_one_bank)),
                    "limited_by": hold.limited_by, **hold.turn.record()},
    }
    if args.json:
        print_json(doc)
        return 0
    print(f"Standard-rate turns at {v / KNOT:.1f} kt TAS ({v:.2f} m/s), g = {g:g} m/s²")
    rows = []
    for s in turns:
        r = s.turn.record()
        rows.append([s.name, f"{r['rate_deg_per_s']:.1f}", f"{r['rate_deg_per_min']:.0f}", f"{r['bank_deg']:.1f}",
                     f"{s.rule.value:.1f}", f"{100 * s.rule.relative_error:+.1f} %", f"{r['load_factor']:.3f}",
                     f"{r['radius_nm']:.2f}", f"{r['radius_ft']:.0f}", f"{r['half_turn_s']:.0f}", f"{r['full_turn_s']:.0f}"])
    print(table(["turn", "°/s", "°/min", "bank °", "15 % rule °", "rule error", "n (g)", "R (NM)", "R (ft)",
                 "180° (s)", "360° (s)"], rows))
    h = doc["holding"]
    why = "rate one" if hold.limited_by == "rate one" else f"the {h['max_bank_deg']:g}° limit"
    print(f"\nHolding-pattern turn (the lesser of the rate-one bank, {h['rate_one_bank_deg']:.1f}°, and "
          f"{h['max_bank_deg']:g}°): bank {h['bank_deg']:.1f}° set by {why}; radius {h['radius_nm']:.2f} NM "
          f"({h['radius_ft']:.0f} ft), rate {h['rate_deg_per_s']:.2f}°/s, 180° in {h['half_turn_s']:.0f} s, "
          f"360° in {h['full_turn_s']:.0f} s, n = {h['load_factor']:.3f} g")
    return 0


def _cmd_error_map(args) -> int:
    from flightdyn.plotting.turns import plot_rule_error_map  # lazy: matplotlib only for this form
    from flightdyn.turns.error_map import rule_error_map, rule_error_summary  # lazy: xarray only for this form

    ds = rule_error_map(g=_g(args))
    _save(plot_rule_error_map(ds), args.error_map)
    summary = rule_error_summary(ds)
    if args.json:
        print_json({"file": args.error_map, "g_mps2": _g(args), "rules": [s._asdict() for s in summary]})
        return 0
    print(f"wrote {args.error_map}")
    rows = [[s.rule, f"{100 * s.within_5_percent:.0f} %", f"{100 * s.within_10_percent:.0f} %",
             f"{100 * s.max_abs_error_intended:.1f} %" + _meant(s.intended_speed_kt), f"{100 * s.max_abs_error:.1f} %",
             _span(s.bank_range_5_percent_deg, "°")] for s in summary]
    print(table(["rule", "points within 5 %", "within 10 %", "max |error| where meant", "max |error|, whole map",
                 "bank within 5 %"], rows))
    return 0


def _meant(speeds_kt) -> str:
    """`` (≥ 180 kt)`` for a rule meant for some speeds only, else nothing."""
    lo, hi = speeds_kt
    return "" if lo <= 0 and not np.isfinite(hi) else f" (≥ {lo:g} kt)" if not np.isfinite(hi) else f" ({lo:g}–{hi:g} kt)"


def _span(pair, unit: str) -> str:
    lo, hi = pair
    return "-" if not np.isfinite(lo) else f"{lo:.1f}–{hi:.1f}{unit}"


def _save(fig, path: str) -> None:
    try:
        save_figure(fig, path, dpi=120)
    except ValueError as exc:
        raise InputError(f"cannot write the figure to {path!r}: {exc}") from None
    except OSError as exc:  # checked before the work: a failure now (a full disk) is not the input's fault
        raise FlightdynError(f"cannot write the figure to {path!r}: {exc.strerror or exc}") from None


# --- aircraft limits --------------------------------------------------------------------------


def _cmd_aircraft(args) -> int:
    name = args.aircraft
    if name is None:
        raise InputError("--chart needs --aircraft NAME (e.g. --aircraft A320 --chart turns.png)")
    fleet = list_aircraft() if name.strip().lower() == "all" else [get_aircraft(name)]
    point = args.altitude is not None or args.mach is not None or args.speed is not None
    if args.chart is not None:
        if len(fleet) != 1:
            raise InputError("--chart draws one aircraft: give --aircraft NAME, not all")
        from flightdyn.plotting.turns import plot_turn_performance  # lazy: matplotlib only for --chart

        _save(plot_turn_performance(fleet[0], static_margin=args.static_margin, mass_coeff=args.mass_coeff), args.chart)
        if not point:
            print(f"wrote {args.chart}", file=sys.stderr if args.json else sys.stdout)
            if args.json:
                print_json({"file": args.chart})
            return 0
    if args.altitude is None:
        raise InputError("--aircraft needs --altitude (8000, 26000ft, FL260) and --mach (0.7) or --speed (250kt)")
    if (args.mach is None) == (args.speed is None):
        raise InputError("--aircraft needs exactly one of --mach (0.7) or --speed (250kt, M0.7)")
    kw = condition_kwargs(altitude=args.altitude, static_margin=args.static_margin, mass_coeff=args.mass_coeff,
                          mach=args.mach, speed=args.speed)
    records = [turn_limits(ac, **kw).record() for ac in fleet]
    if args.json:
        print_json(records[0] if len(records) == 1 else {"points": records})
        return 0
    if len(records) == 1:
        print("\n".join(_limit_lines(records[0])))
        return 0
    rows = [[r["aircraft"], r["level_status"], fmt(r["max_bank_deg"], 4), r["limited_by"], fmt(r["stall_bank_deg"], 4),
             fmt(r["thrust_bank_deg"], 4), fmt(r["max_load_factor"], 4), fmt(r["min_radius_nm"], 4),
             fmt(r["max_rate_deg_per_s"], 3)] for r in records]
    r0 = records[0]
    print(f"Steepest coordinated level turn at h = {r0['altitude_m']:g} m, M {r0['mach']:.3f} "
          f"({r0['speed_kt']:.1f} kt TAS), m_s = {r0['static_margin']:g}, k_m = {r0['mass_coeff']:g}")
    print(table(["aircraft", "level flight", "max bank °", "limited by", "stall bank °", "thrust bank °", "n (g)",
                 "min R (NM)", "max rate °/s"], rows))
    return 0


def _limit_lines(r: dict) -> list[str]:
    head = (f"{r['aircraft']} in a coordinated level turn at h = {r['altitude_m']:g} m ({r['altitude_m'] / FOOT:.0f} ft), "
            f"M {r['mach']:.3f} ({r['speed_kt']:.1f} kt TAS), m_s = {r['static_margin']:g}, k_m = {r['mass_coeff']:g}")
    if not np.isfinite(r["max_bank_deg"]):
        why = {"thrust": "needs more than full thrust (δ_th > 1)", "stall": "has no equilibrium (stall)"}.get(
            r["limited_by"], "could not be trimmed")
        return [head, f"  straight level flight {why}: no level turn is possible here (trim status {r['level_status']})"]
    what = {"thrust": "thrust (δ_th reaches 1)", "stall": "stall (no equilibrium beyond)",
            "search-limit": "the search bound (n = 10 or q = 1 rad/s)", "not-converged": "a trim that did not converge",
            "load-factor": f"load factor (n = {r.get('load_factor_limit', 2.5):g}, CS-25.337; the model alone allows "
                           f"{r.get('model_max_bank_deg', float('nan')):.2f}°, limited by {r.get('model_limited_by')})"}
    stall = (f"{r['stall_bank_deg']:.2f}°  (no equilibrium above; δ_th > 1 there)" if np.isfinite(r["stall_bank_deg"])
             else "-  (not reached)")
    thrust = (f"{r['thrust_bank_deg']:.2f}°  (δ_th > 1 above)" if np.isfinite(r["thrust_bank_deg"])
              else "-  (δ_th stays <= 1 up to the stall)")
    if np.isfinite(r["stall_bank_deg"]) and r["limited_by"] == "stall":
        stall = f"{r['stall_bank_deg']:.2f}°  (no equilibrium above)"
    return [
        head,
        f"  maximum bank       {r['max_bank_deg']:.2f}°, limited by {what.get(r['limited_by'], r['limited_by'])}",
        f"  stall bank         {stall}",
        f"  thrust bank        {thrust}",
        f"  load factor        {r['max_load_factor']:.3f} g",
        f"  minimum radius     {r['min_radius_nm']:.3f} NM  ({r['min_radius_m']:.0f} m)",
        f"  maximum rate       {r['max_rate_deg_per_s']:.2f}°/s  ({r['max_rate_deg_per_min']:.1f}°/min)",
        f"  trim at the limit  α = {r['alpha_deg']:.2f}°, δ_PHR = {r['dphr_deg']:.2f}°, δ_th = {r['dth']:.4f}",
        f"  level flight       {r['level_status']}",
    ]
