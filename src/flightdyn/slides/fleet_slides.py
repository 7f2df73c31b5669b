"""The fleet storyline: the six aircraft of the seed's table on the same axes.

Every function takes the list of the six aircraft's Facts (the team's aircraft first) and a
language; the numbers are the studies' numbers of each aircraft.
"""

from __future__ import annotations

import numpy as np

from flightdyn.plotting import slides as figures
from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import g, num, pct, say, text_slide, unit, share_of
from flightdyn.core.status import Status


def _names(fleet):
    return [f.aircraft.name for f in fleet]


def _extremes(fleet, value):
    """(name, value) of the lowest and of the highest ``value(F)``."""
    values = [value(f) for f in fleet]
    lo, hi = int(np.argmin(values)), int(np.argmax(values))
    return (fleet[lo].aircraft.name, values[lo]), (fleet[hi].aircraft.name, values[hi])


def span(values, lang):
    """A range of fractions as text in ``lang``: "12% to 14%" ("de 12 % à 14 %"), or "13.1% each" when they agree."""
    lo, hi = pct(min(values), 1, lang), pct(max(values), 1, lang)
    return say("fleet_slides.span.each" if lo == hi else "fleet_slides.span.range", lang, lo=lo, hi=hi)


def thrust(fleet, lang):
    """Session 1 Q1 across the fleet: maximum thrust at 3000 m and 10000 m, M 0.4."""
    at = lambda f, h: f.numbers("s1q1")["max_thrust_n"][h]["M0.40"] / 1e3  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: at(f, "3000m"))
    ratio = fleet[0].numbers("s1q1")["altitude_ratio"]
    v = dict(hi_n=hi_n, hi_v=unit(hi_v, 0, 'kN', lang), lo_n=lo_n, lo_v=unit(lo_v, 0, 'kN', lang),
             hi_v_2=num(hi_v, 0, lang), lo_v_2=num(lo_v, 0, lang), ratio=num(ratio, 2, lang))
    series = {"3000 m": [at(f, "3000m") for f in fleet], "10000 m": [at(f, "10000m") for f in fleet]}
    return text_slide("content", "fleet_slides.thrust", lang, v, figure=lambda lang: figures.bars(_names(fleet), series, lang, ylabel=say("fleet_slides.thrust.f_max_kn_m_0_4", lang)))


def stall(fleet, lang):
    """Session 1 Q2 across the fleet: lift slope, stall angle and maximum lift."""
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: f.numbers("s1q2")["stall_alpha_deg"])
    (slo_n, slo_v), (shi_n, shi_v) = _extremes(fleet, lambda f: f.numbers("s1q2")["cl_alpha_per_rad"])
    v = dict(hi_v_lo_v=num(hi_v - lo_v, 1, lang), slo_v=num(slo_v, 2, lang), slo_n=slo_n, shi_v=num(shi_v, 2, lang),
             shi_n=shi_n, lo_v=num(lo_v, 1, lang), lo_n=lo_n, hi_v=num(hi_v, 1, lang), hi_n=hi_n)
    rows = tuple((f.aircraft.name, num(f.numbers("s1q2")["cl_alpha_per_rad"], 2, lang),
                  num(f.numbers("s1q2")["stall_alpha_deg"], 1, lang) + "°") for f in fleet)
    table = Table((say("words.aircraft", lang), "C_Lα (1/rad)", "α_stall"), rows)
    return text_slide("content", "fleet_slides.stall", lang, v, table=table)


def lift_to_drag(fleet, lang):
    """Session 1 Q6 across the fleet: maximum L/D at both static margins (summary.json)."""
    ld = lambda f, i: f.summary["max_lift_to_drag"][i]["value"]  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: ld(f, 0))
    losses = [ld(f, 1) / ld(f, 0) - 1 for f in fleet]
    m0, m1 = (fleet[0].summary["max_lift_to_drag"][i]["static_margin"] for i in (0, 1))
    v = dict(hi_n=hi_n, hi_v=num(hi_v, 1, lang), losses=pct(-max(losses), 0, lang),
             losses_2=pct(-min(losses), 0, lang), m1=g(m1, lang), m0=g(m0, lang), hi_v_2=num(hi_v, 2, lang),
             lo_n=lo_n, lo_v=num(lo_v, 2, lang), lo_v_2=num(lo_v, 1, lang))
    series = {f"m_s = {g(m0, lang)}": [ld(f, 0) for f in fleet], f"m_s = {g(m1, lang)}": [ld(f, 1) for f in fleet]}
    return text_slide("content", "fleet_slides.lift_to_drag", lang, v, figure=lambda lang: figures.bars(_names(fleet), series, lang, ylabel=say("fleet_slides.lift_to_drag.maximum_l_d", lang)))


def trim_counts(fleet, lang):
    """Session 2 across the fleet: trim statuses on the seed grid (summary.json's trim_counts)."""
    c = lambda f, k: f.summary["trim_counts"][k]  # noqa: E731
    total = sum(fleet[0].summary["trim_counts"].values())
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: c(f, Status.OK))
    title = say("fleet_slides.trim_counts.title", lang, total=total, lo_v=lo_v, lo_n=lo_n, hi_v=hi_v, hi_n=hi_n)
    rows = tuple((f.aircraft.name, str(c(f, Status.OK)), str(c(f, Status.THRUST_LIMITED)), str(c(f, Status.NO_EQUILIBRIUM))) for f in fleet)
    table = Table((say("words.aircraft", lang), "ok", say("words.thrust_limited", lang), say("words.no_equilibrium", lang)), rows)
    (nlo_n, nlo_v), (nhi_n, nhi_v) = _extremes(fleet, lambda f: c(f, Status.NO_EQUILIBRIUM))
    (tlo_n, tlo_v), (thi_n, thi_v) = _extremes(fleet, lambda f: c(f, Status.THRUST_LIMITED))
    bullets = (say("fleet_slides.trim_counts.bullets.0", lang, nlo_v=nlo_v, nhi_v=nhi_v),
               say("fleet_slides.trim_counts.bullets.1", lang, tlo_v=tlo_v, thi_v=thi_v),
               say("fleet_slides.trim_counts.bullets.2", lang))
    notes = say("fleet_slides.trim_counts.notes", lang, total=total, lo_v=lo_v, lo_n=lo_n, hi_v=hi_v, hi_n=hi_n, tlo_v=tlo_v, tlo_n=tlo_n, thi_v=thi_v, thi_n=thi_n, nlo_v=nlo_v, nlo_n=nlo_n, nhi_v=nhi_v, nhi_n=nhi_n)
    return Slide("content", title, notes, bullets, table=table)


def short_period(fleet, lang):
    """The short period of each aircraft at its chosen point (session 2 Q5 dataset)."""
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: f.at_point("sp_wn"))
    (zlo_n, zlo_v), (zhi_n, zhi_v) = _extremes(fleet, lambda f: f.at_point("sp_zeta"))
    p = fleet[0].point
    v = dict(lo_v=num(lo_v, 2, lang), hi_v=num(hi_v, 2, lang), zlo_v=num(zlo_v, 2, lang), zhi_v=num(zhi_v, 2, lang),
             lo_n=lo_n, hi_n=hi_n, zlo_n=zlo_n, zhi_n=zhi_n, p_altitude=num(p['altitude'], 0, lang),
             p_mach=g(p['mach'], lang))
    rows = tuple((f.aircraft.name, num(f.at_point("sp_wn"), 2, lang), num(f.at_point("sp_zeta"), 2, lang),
                  num(f.at_point("sp_period"), 1, lang)) for f in fleet)
    table = Table((say("words.aircraft", lang), "ω_sp (rad/s)", "ζ_sp", say("words.period_s", lang)), rows)
    return text_slide("content", "fleet_slides.short_period", lang, v, table=table)


def phugoid(fleet, lang):
    """Session 3 Q1 across the fleet: phugoid periods from A4, A5 and the simulation (summary.json)."""
    per = lambda f, k: f.summary["phugoid"][k]  # noqa: E731
    over = [per(f, "period_a4_s") / per(f, "period_sim_s") - 1 for f in fleet]
    rows = tuple((f.aircraft.name, num(per(f, "period_a4_s"), 1, lang), num(per(f, "period_a5_s"), 1, lang),
                  num(per(f, "period_sim_s"), 1, lang)) for f in fleet)
    a5 = [abs(per(f, "period_a5_s") / per(f, "period_sim_s") - 1) for f in fleet]
    v = dict(a5=pct(max(a5), 1, lang), span=span(over, lang))
    table = Table((say("words.aircraft", lang), "A4 (s)", "A5 (s)", say("fleet_slides.phugoid.simulation_s", lang)), rows)
    return text_slide("content", "fleet_slides.phugoid", lang, v, table=table)


def handling(fleet, lang):
    """Session 3 Q5 across the fleet: Level counts on the grid in category B."""
    cat = fleet[0].numbers("s3q5a")["category"]
    names = {1: "level_1", 2: "level_2", 3: "level_3", 4: "worse"}
    lv = lambda f, k: f.numbers("s3q5a")["criteria_counts"]["a5"]["overall"][names[k]]  # noqa: E731
    share = lambda f: lv(f, 1) / f.numbers("s3q5a")["ok_points"]  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, share)
    v = dict(lo_v=pct(lo_v, 0, lang), lo_n=lo_n, hi_v=pct(hi_v, 0, lang), hi_n=hi_n, cat=cat)
    rows = tuple((f.aircraft.name, str(f.numbers("s3q5a")["ok_points"]), str(lv(f, 1)), str(lv(f, 2)), str(lv(f, 3) + lv(f, 4)))
                 for f in fleet)
    table = Table((say("words.aircraft", lang), "ok", say("words.level_1", lang), say("words.level_2", lang), say("words.level_3", lang)), rows)
    return text_slide("content", "fleet_slides.handling", lang, v, table=table)


def feedback(fleet, lang):
    """Session 3 Q5 across the fleet: the PHR feedback on the failing points."""
    fails = [f.numbers("s3q5a")["fail_level1"] for f in fleet]
    fixed = [min(f.numbers("s3q5a")["brought_to_level1"].values()) for f in fleet]
    rows = tuple((f.aircraft.name, str(a), str(b), num(f.summary["feedback"]["K"][3], 3, lang)) for f, a, b in zip(fleet, fails, fixed))
    v = dict(fixed=sum(fixed), fails=sum(fails), share=share_of(sum(fixed), sum(fails), lang))
    table = Table((say("words.aircraft", lang), say("fleet_slides.feedback.not_level_1", lang), say("fleet_slides.feedback.fixed", lang),
                   say("fleet_slides.feedback.k_q_at_the_chosen_point_s", lang)), rows)
    return text_slide("content", "fleet_slides.feedback", lang, v, table=table)


def turns(fleet, lang):
    """The turn limits of each aircraft at 10000 m, M 0.7 (turn study)."""
    bank = lambda f: np.rad2deg(f.numbers("t3")["max_bank_rad"])  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, bank)
    p = fleet[0].numbers("t3")["point"]
    word = {"thrust": say("fleet_slides.turns.thrust", lang), "stall": say("fleet_slides.turns.stall", lang), "load-factor": say("fleet_slides.turns.load_factor_2_5_g", lang),
            "search-limit": say("fleet_slides.turns.search_range", lang), Status.NOT_CONVERGED: say("words.not_converged", lang)}
    rows = tuple((f.aircraft.name, num(bank(f), 1, lang) + "°", num(f.numbers("t3")["max_load_factor"], 2, lang),
                  num(f.numbers("t3")["min_radius_m"] / 1852.0, 2, lang), word.get(f.numbers("t3")["limited_by"], f.numbers("t3")["limited_by"]))
                 for f in fleet)
    table = Table((say("words.aircraft", lang), say("fleet_slides.turns.bank", lang), "n", say("fleet_slides.turns.radius_nm", lang), say("words.limit", lang)), rows)
    nmax = max(f.numbers("t3")["max_load_factor"] for f in fleet)
    structure = say("fleet_slides.turns.below" if nmax < 2.5 else "fleet_slides.turns.above", lang, nmax=num(nmax, 2, lang))
    v = dict(p_altitude=num(p['altitude'], 0, lang), p_mach=g(p['mach'], lang), lo_v=num(lo_v, 0, lang), lo_n=lo_n,
             hi_v=num(hi_v, 0, lang), hi_n=hi_n, p_mass_coeff=g(p['mass_coeff'], lang),
             p_static_margin=g(p['static_margin'], lang), limits=", ".join(sorted({r[-1] for r in rows})),
             n_thrust=sum(f.numbers("t3")["limited_by"] == "thrust" for f in fleet), structure=structure)
    return text_slide("content", "fleet_slides.turns", lang, v, table=table)
