"""The level-turn section of the report (seed 001): the seed's tables, the rules of thumb, the
aircraft's turn limits. The numbers come from :mod:`flightdyn.turns` (relations, rules, error map,
tables, performance); each question's chart is a function of its result in :mod:`flightdyn.plotting.turns`."""

from __future__ import annotations

import numpy as np
import pandas as pd

from flightdyn.core.constants import NAUTICAL_MILE
from flightdyn.studies.prose import counted, listed, texts, translated, words
from flightdyn.model.aircraft import require_aircraft
from flightdyn.plotting.turns import (rate_one_chart, rule_error_chart, seed_tables_chart, turn_limits_chart,
                                      worked_examples_chart)
from flightdyn.studies.base import Study
from flightdyn.studies.results import RateOneNumbers, RuleErrorNumbers, SeedTablesNumbers, TurnLimitsNumbers, WorkedExamplesNumbers
from flightdyn.turns.error_map import rule_error_map, rule_error_summary
from flightdyn.turns.performance import turn_limits, turn_limits_grid
from flightdyn.turns.relations import SEED_G
from flightdyn.turns.rules import RULES, Condition, apply_rule
from flightdyn.turns.tables import TABLE_KINDS, gravity_changes, turn_table

#: The condition quoted in the turn-limits finding (issue 4: A320 at 10 000 m, M 0.7).
LIMIT_POINT = {"altitude": 10000.0, "mach": 0.7, "static_margin": 0.2, "mass_coeff": 0.5}


def seed_tables() -> Study:
    """The seed's three tables recomputed with g = 9.81, and the cells that change with 9.80665."""
    tables = {kind: turn_table(kind, g=SEED_G) for kind in TABLE_KINDS}
    changes = gravity_changes()
    frames = []
    for kind, t in tables.items():
        frame = pd.DataFrame(t.values, index=pd.Index(t.speeds_kt, name="speed_kt"),
                             columns=[f"{b:g}°" for b in t.banks_deg])
        frame.insert(0, "table", f"{kind} ({t.unit})")
        frames.append(frame.reset_index())
    data = pd.concat(frames, ignore_index=True)
    kinds = {"radius": texts("turns.kind.radius"), "rate": texts("turns.kind.rate"), "half-turn": texts("turns.kind.half_turn")}
    cells = listed("turns.seed_tables.cell", [{"kind": kinds.get(c.table, c.table), "speed": c.speed_kt, "bank": c.bank_deg,
                                              "printed": c.reference_value, "value": c.value} for c in changes],
                   sep=words("semicolon"), empty="turns.seed_tables.no_cell")
    finding = texts("turns.seed_tables.finding", changes=counted("turns.changed_cases", len(changes)), cells=cells)

    table = pd.DataFrame([c._asdict() for c in changes]) if changes else None
    numbers = {"changed_cells": len(changes),
               "tables": {kind: {"unit": t.unit, "decimals": t.decimals} for kind, t in tables.items()}}
    return Study("t1", words("the_seed_s_turn_tables"), data, SeedTablesNumbers(**numbers), finding, seed_tables_chart, table)


def rules_of_thumb() -> Study:
    """Where each pilot's rule of thumb stays within 5 % and 10 % over 100–300 kt x 5–45°."""
    ds = rule_error_map()
    summary = rule_error_summary(ds)

    def formula(summary):
        rule = RULES[summary.rule] if hasattr(summary, "rule") else None
        if rule is None:
            return summary.label
        return rule.formula if rule.condition is Condition.GENERAL else f"{rule.formula} ({rule.condition})"

    frame = pd.DataFrame([{"rule": formula(s), "within 5 %": s.within_5_percent, "within 10 %": s.within_10_percent,
                           "max |error| where meant": s.max_abs_error_intended, "max |error|": s.max_abs_error}
                          for s in summary])
    # the widest valid first, the most accurate of those (several rules hold within 5 % everywhere)
    best = frame.sort_values(["within 5 %", "max |error|"], ascending=[False, True], kind="stable").iloc[0]
    worst = frame.sort_values("max |error| where meant", ascending=False).iloc[0]  # each rule where the seed means it
    bank27 = [s for s in summary if RULES[s.rule].condition is Condition.BANK_27]
    finding = texts("turns.rules_of_thumb.finding", frame=len(frame), best_rule=translated(best['rule']),
                    best_within_5=100 * best['within 5 %'], worst_rule=translated(worst["rule"]),
                    worst_intended=100 * worst["max |error| where meant"],
                    worst_wide=("" if round(100 * worst["max |error| where meant"]) == round(100 * worst["max |error|"]) else
                                texts("turns.rules_of_thumb.wide", worst_max_error=100 * worst["max |error|"])),
                    bank27_intended=100 * max(s.max_abs_error_intended for s in bank27),
                    bank27_wide=100 * max(s.max_abs_error for s in bank27))

    return Study("t2", words("rules_of_thumb_and_their_error"),
                 ds, RuleErrorNumbers(rules=frame.to_dict("records")), finding, rule_error_chart, _in_percent(frame))


def _in_percent(frame: pd.DataFrame) -> pd.DataFrame:
    """The rules' table as the report shows it: each share and error in percent, its header saying so."""
    return pd.DataFrame({"rule": frame["rule"], "share within 5 % (%)": 100 * frame["within 5 %"],
                         "share within 10 % (%)": 100 * frame["within 10 %"],
                         "max |error| where meant (%)": 100 * frame["max |error| where meant"],
                         "max |error| (%)": 100 * frame["max |error|"]}).round(1)


def turn_limits_study(aircraft) -> Study:
    """The aircraft's steepest coordinated level turn vs Mach at several altitudes (k_m 0.5, m_s 0.2)."""
    ac = require_aircraft(aircraft)
    grid = turn_limits_grid(ac, static_margin=LIMIT_POINT["static_margin"], mass_coeff=LIMIT_POINT["mass_coeff"])
    lim = turn_limits(ac, **LIMIT_POINT)
    limited_by = str(lim.limited_by)
    numbers = {"point": LIMIT_POINT, "max_bank_rad": float(lim.max_bank), "limited_by": limited_by,
               "stall_bank_rad": float(lim.stall_bank), "min_radius_m": float(lim.min_radius),
               "max_rate_radps": float(lim.max_rate), "max_load_factor": float(lim.max_load_factor)}
    p = LIMIT_POINT
    what = {"thrust": texts("turns.turn_limits_study.thrust"), "stall": texts("turns.turn_limits_study.stall"),
            "load-factor": texts("turns.turn_limits_study.load_factor", limit=lim.load_factor_limit,
                                 model_bank=np.rad2deg(lim.model_max_bank))}.get(limited_by, limited_by)
    capped = int(np.sum(grid.limited_by.values == "load-factor"))
    numbers["load_factor_limited_points"] = capped
    where = dict(p_altitude=p['altitude'], p_mach=p['mach'], p_mass_coeff=p['mass_coeff'],
                 p_static_margin=p['static_margin'], name_ac=ac.name, size_limited_by_grid=grid.limited_by.size)
    if not np.isfinite(lim.max_bank):  # no equilibrium at the point: no number to quote
        turning = int(np.isfinite(grid.max_bank.values).sum())
        finding = texts("turns.turn_limits_study.no_equilibrium", turning=turning, **where)
    else:
        n_limit = float(lim.load_factor_limit)
        source = ac.limits.source.get("load_factor_limit", "") if ac.limits is not None else ""
        chart = (texts("turns.turn_limits_study.chart", capped=capped, size_limited_by_grid=grid.limited_by.size,
                       n_source="CS-25.337" if "CS-25" in source else (source[:60] or "CS-25.337"),
                       **dict(n_limit=n_limit, n_bank_deg=float(np.rad2deg(np.arccos(1.0 / n_limit)))))
                 if np.isfinite(n_limit) else texts("turns.turn_limits_study.chart_no_limit"))
        finding = texts("turns.turn_limits_study.finding", max_bank_lim=np.rad2deg(lim.max_bank),
                        max_load_factor=lim.max_load_factor, what=what, min_radius_nm=lim.min_radius / NAUTICAL_MILE,
                        max_rate_lim=np.rad2deg(lim.max_rate), stall_bank_lim=np.rad2deg(lim.stall_bank), chart=chart,
                        **where)
    table = pd.DataFrame({
        "altitude (m)": np.repeat(grid.altitude.values, grid.mach.size),
        "Mach": np.tile(grid.mach.values, grid.altitude.size),
        "max bank (deg)": np.rad2deg(grid.max_bank.values).ravel(),
        "min radius (NM)": (grid.min_radius.values / NAUTICAL_MILE).ravel(),
        "limited by": grid.limited_by.values.ravel(),
    }).iloc[::4]

    return Study("t3", words("the_aircraft_s_turn_limits"),
                 grid, TurnLimitsNumbers(**numbers), finding, turn_limits_chart, table.round(3))


#: The seed's approximate table for ω = 180°/min (rate one), §2.1 b: speed (kt) → (bank °, radius NM).
SEED_RATE_ONE_TABLE = {100: (15, 0.5), 120: (18, 0.6), 140: (21, 0.7), 160: (24, 0.8), 180: (27, 0.9), 200: (30, 1.0),
                       220: (33, 1.1), 240: (36, 1.2)}
#: The seed's worked examples at 27° of bank, §2.2 b: speed (kt) → (radius NM, half turn s) as printed.
SEED_27_DEG_EXAMPLES = {200: (1.2, 65.0), 220: (1.4, 70.0), 250: (1.8, 80.0)}


def rate_one_table() -> Study:
    """The seed's rate-one table (100–240 kt): its values, the rules' values and the exact ones (g = 9.81)."""
    v = np.array(sorted(SEED_RATE_ONE_TABLE), dtype=float)
    bank = apply_rule("rate_one_bank_15_percent", v, g=SEED_G)
    radius = apply_rule("rate_one_radius_5_per_mille", v, g=SEED_G)
    frame = pd.DataFrame({"speed_kt": v, "bank_seed_deg": [SEED_RATE_ONE_TABLE[int(x)][0] for x in v],
                          "bank_rule_deg": bank.value, "bank_exact_deg": bank.exact,
                          "radius_seed_nm": [SEED_RATE_ONE_TABLE[int(x)][1] for x in v],
                          "radius_rule_nm": radius.value, "radius_exact_nm": radius.exact})
    eb, er = np.abs(bank.relative_error), np.abs(radius.relative_error)
    numbers = {"bank_max_error": float(eb.max()), "radius_max_error": float(er.max()),
               "exact_bank_deg": dict(zip(v.tolist(), np.asarray(bank.exact, dtype=float).tolist()))}
    finding = texts("turns.rate_one_table.finding", eb=100 * eb.max(), v_argmax_eb=v[int(np.argmax(eb))],
                    er=100 * er.max(), asarray_exact_v=float(np.asarray(bank.exact)[v == 180][0]),
                    asarray_exact_v_2=float(np.asarray(radius.exact)[v == 180][0]))

    return Study("t4", words("rate_one_180_min_100240_kt_the_seed"),
                 frame, RateOneNumbers(**numbers), finding, rate_one_chart, frame.round(3))


def worked_examples() -> Study:
    """The seed's worked examples (180 kt at rate one; 200, 220, 250 kt at 27°) recomputed exactly (g = 9.81)."""
    rows = []
    b = apply_rule("rate_one_bank_15_percent", 180.0, g=SEED_G)
    r = apply_rule("rate_one_radius_5_per_mille", 180.0, g=SEED_G)
    rows.append({"example": "180 kt, rate one: bank (deg)", "seed": 27.0, "rule": float(b.value), "exact": float(b.exact)})
    rows.append({"example": "180 kt, rate one: radius (NM)", "seed": 0.9, "rule": float(r.value), "exact": float(r.exact)})
    for v, (r_seed, t_seed) in SEED_27_DEG_EXAMPLES.items():
        rr = apply_rule("radius_27_deg_mental", float(v), g=SEED_G)
        tt = apply_rule("half_turn_27_deg_third", float(v), g=SEED_G)
        rows.append({"example": f"{v} kt, 27°: radius (NM)", "seed": r_seed, "rule": float(rr.value), "exact": float(rr.exact)})
        rows.append({"example": f"{v} kt, 27°: half turn (s)", "seed": t_seed, "rule": float(tt.value), "exact": float(tt.exact)})
    frame = pd.DataFrame(rows)
    frame["seed_minus_exact"] = frame["seed"] - frame["exact"]
    worst = frame.iloc[int(np.argmax(np.abs(frame["seed_minus_exact"] / frame["exact"])))]
    numbers = {"examples": frame.to_dict("records")}
    worst_example = translated(worst["example"])
    finding = texts("turns.worked_examples.finding", max_error_pct=100 * float(np.max(np.abs(frame['seed_minus_exact'] / frame['exact']))),
                    worst_example=worst_example, worst_seed=worst['seed'], worst_exact=worst['exact'])
    table = frame.copy()

    return Study("t5", words("the_seed_s_worked_examples_against"),
                 frame, WorkedExamplesNumbers(**numbers), finding, worked_examples_chart, table.round(3))


def common_turn_studies() -> list[Study]:
    """The studies of the turn section that do not depend on the aircraft: seed tables, rules of thumb,
    the rate-one table, the worked examples (a fleet's report computes and draws them once)."""
    return [seed_tables(), rules_of_thumb(), rate_one_table(), worked_examples()]


def aircraft_turn_studies(aircraft) -> list[Study]:
    """The studies of the turn section that depend on the aircraft: its turn limits."""
    return [turn_limits_study(aircraft)]


def turn_studies(aircraft) -> list[Study]:
    """The turn section: :func:`common_turn_studies`, then :func:`aircraft_turn_studies`."""
    return common_turn_studies() + aircraft_turn_studies(aircraft)
