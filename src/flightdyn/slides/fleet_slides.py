"""The fleet storyline: the six aircraft of the seed's table on the same axes.

Every function takes the list of the six aircraft's Facts (the team's aircraft first) and a
language; the numbers are the studies' numbers of each aircraft.
"""

from __future__ import annotations

import numpy as np

from flightdyn.core.palette import status_colours
from flightdyn.core.status import Status
from flightdyn.envelope import STATUS_CODES
from flightdyn.plotting import deck_views as views
from flightdyn.slides.deck import Slide
from flightdyn.slides.response_slides import level_segments
from flightdyn.slides.text import g, lift_to_drag as ld_written, num, pct, say, share_of, text_slide, unit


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
    at = lambda f, h: f.numbers("s1q1").max_thrust_n[h]["M0.40"] / 1e3  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: at(f, "3000m"))
    ratio = fleet[0].numbers("s1q1")["altitude_ratio"]
    v = dict(altitude=unit(3000, 0, "m", lang), hi_n=hi_n, hi_v=unit(hi_v, 0, 'kN', lang), lo_n=lo_n, lo_v=unit(lo_v, 0, 'kN', lang),
             hi_v_2=num(hi_v, 0, lang), lo_v_2=num(lo_v, 0, lang), ratio=num(ratio, 2, lang))
    low, high = (say("fleet_slides.thrust.at", lang, altitude=unit(h, 0, "m", lang)) for h in (3000, 10000))
    series = {low: [at(f, "3000m") for f in fleet], high: [at(f, "10000m") for f in fleet]}
    values = {low: [num(x, 0, lang) for x in series[low]]}
    return text_slide("content", "fleet_slides.thrust", lang, v, figure=lambda lang: views.bars(
        _names(fleet), series, lang, ylabel=say("fleet_slides.thrust.f_max_kn_m_0_4", lang), values=values))


def stall(fleet, lang):
    """Session 1 Q2 across the fleet: lift slope, stall angle and maximum lift."""
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: f.numbers("s1q2").stall_alpha_deg)
    (slo_n, slo_v), (shi_n, shi_v) = _extremes(fleet, lambda f: f.numbers("s1q2").cl_alpha_per_rad)
    v = dict(hi_v_lo_v=num(hi_v - lo_v, 1, lang), slo_v=num(slo_v, 2, lang), slo_n=slo_n, shi_v=num(shi_v, 2, lang),
             shi_n=shi_n, lo_v=num(lo_v, 1, lang), lo_n=lo_n, hi_v=num(hi_v, 1, lang), hi_n=hi_n)
    stall = [f.numbers("s1q2").stall_alpha_deg for f in fleet]
    slope = [f.numbers("s1q2").cl_alpha_per_rad for f in fleet]
    return text_slide("content", "fleet_slides.stall", lang, v, figure=lambda lang: views.scatter_names(
        slope, stall, _names(fleet), lang, xlabel=say("fleet_slides.stall.slope", lang),
        ylabel=say("fleet_slides.stall.stall_angle", lang), caption=say("fleet_slides.stall.caption", lang, **v)))


def lift_to_drag(fleet, lang):
    """Session 1 Q6 across the fleet: maximum L/D at both static margins (summary.json)."""
    ld = lambda f, i: f.summary["max_lift_to_drag"][i]["value"]  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: ld(f, 0))
    losses = [ld(f, 1) / ld(f, 0) - 1 for f in fleet]
    m0, m1 = (fleet[0].summary["max_lift_to_drag"][i]["static_margin"] for i in (0, 1))
    v = dict(hi_n=hi_n, hi_v=ld_written(hi_v, lang), losses=pct(-max(losses), 0, lang),
             losses_2=pct(-min(losses), 0, lang), m1=g(m1, lang), m0=g(m0, lang), lo_n=lo_n, lo_v=ld_written(lo_v, lang))
    first, second = f"m_s = {g(m0, lang)}", f"m_s = {g(m1, lang)}"
    series = {first: [ld(f, 0) for f in fleet], second: [ld(f, 1) for f in fleet]}
    return text_slide("content", "fleet_slides.lift_to_drag", lang, v, figure=lambda lang: views.bars(
        _names(fleet), series, lang, ylabel=say("fleet_slides.lift_to_drag.maximum_l_d", lang),
        values={first: [ld_written(x, lang) for x in series[first]]}, caption=say("fleet_slides.lift_to_drag.caption", lang, **v)))


def trim_counts(fleet, lang):
    """Session 2 across the fleet: trim statuses on the seed grid (summary.json's trim_counts)."""
    c = lambda f, k: f.summary["trim_counts"][k]  # noqa: E731
    total = sum(fleet[0].summary["trim_counts"].values())
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: c(f, Status.OK))
    title = say("fleet_slides.trim_counts.title", lang, total=total, lo_v=lo_v, lo_n=lo_n, hi_v=hi_v, hi_n=hi_n)
    (nlo_n, nlo_v), (nhi_n, nhi_v) = _extremes(fleet, lambda f: c(f, Status.NO_EQUILIBRIUM))
    (tlo_n, tlo_v), (thi_n, thi_v) = _extremes(fleet, lambda f: c(f, Status.THRUST_LIMITED))
    bullets = (say("fleet_slides.trim_counts.bullets.0", lang, nlo_v=nlo_v, nhi_v=nhi_v),
               say("fleet_slides.trim_counts.bullets.1", lang, tlo_v=tlo_v, thi_v=thi_v),
               say("fleet_slides.trim_counts.bullets.2", lang))
    notes = say("fleet_slides.trim_counts.notes", lang, total=total, lo_v=lo_v, lo_n=lo_n, hi_v=hi_v, hi_n=hi_n, tlo_v=tlo_v, tlo_n=tlo_n, thi_v=thi_v, thi_n=thi_n, nlo_v=nlo_v, nlo_n=nlo_n, nhi_v=nhi_v, nhi_n=nhi_n)
    segments = status_segments([{k: c(f, k) for k in STATUS_WORDS} for f in fleet], lang)
    return Slide("content", title, notes, bullets, figure=lambda lang: views.stacked_bars(
        _names(fleet), segments, lang, xlabel=say("figures.grid_points", lang, total=total),
        notes=[str(c(f, Status.OK)) for f in fleet]))


#: The trim statuses a deck counts, with the words of their legend.
STATUS_WORDS = {Status.OK: "figures.status.ok", Status.THRUST_LIMITED: "words.thrust_limited",
                Status.NO_EQUILIBRIUM: "words.no_equilibrium"}


def status_segments(counts, lang) -> tuple:
    """The trim statuses as stacked-bar segments ((label, counts, colour), …), one ``counts`` dict ({status:
    count}) per bar, in the status colours."""
    colours = status_colours()
    return tuple((say(word, lang), [c[status] for c in counts], colours[STATUS_CODES[status]])
                 for status, word in STATUS_WORDS.items())


def short_period(fleet, lang):
    """The short period of each aircraft at its chosen point (session 2 Q5 dataset)."""
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: f.at_point("sp_wn"))
    (zlo_n, zlo_v), (zhi_n, zhi_v) = _extremes(fleet, lambda f: f.at_point("sp_zeta"))
    p = fleet[0].point
    v = dict(lo_v=num(lo_v, 2, lang), hi_v=num(hi_v, 2, lang), zlo_v=num(zlo_v, 2, lang), zhi_v=num(zhi_v, 2, lang),
             lo_n=lo_n, hi_n=hi_n, zlo_n=zlo_n, zhi_n=zhi_n, p_altitude=num(p['altitude'], 0, lang),
             p_mach=g(p['mach'], lang))
    wn, zeta = [f.at_point("sp_wn") for f in fleet], [f.at_point("sp_zeta") for f in fleet]
    return text_slide("content", "fleet_slides.short_period", lang, v, figure=lambda lang: views.scatter_names(
        wn, zeta, _names(fleet), lang, xlabel=say("figures.omega_sp", lang), ylabel=say("figures.zeta_sp", lang),
        caption=say("fleet_slides.short_period.caption", lang, **v)))


def phugoid(fleet, lang):
    """Session 3 Q1 across the fleet: phugoid periods from A4, A5 and the simulation (summary.json)."""
    per = lambda f, k: f.summary["phugoid"][k]  # noqa: E731
    over = [per(f, "period_a4_s") / per(f, "period_sim_s") - 1 for f in fleet]
    a5 = [abs(per(f, "period_a5_s") / per(f, "period_sim_s") - 1) for f in fleet]
    v = dict(a5=pct(max(a5), 1, lang), span=span(over, lang))
    series = {say("fleet_slides.phugoid.a4", lang): [per(f, "period_a4_s") for f in fleet],
              say("fleet_slides.phugoid.a5", lang): [per(f, "period_a5_s") for f in fleet],
              say("fleet_slides.phugoid.sim", lang): [per(f, "period_sim_s") for f in fleet]}
    return text_slide("content", "fleet_slides.phugoid", lang, v, figure=lambda lang: views.bars(
        _names(fleet), series, lang, ylabel=say("fleet_slides.phugoid.period_s", lang),
        caption=say("fleet_slides.phugoid.caption", lang, **v)))


def handling(fleet, lang):
    """Session 3 Q5 across the fleet: Level counts on the grid in category B."""
    cat = fleet[0].numbers("s3q5a")["category"]
    names = {1: "level_1", 2: "level_2", 3: "level_3", 4: "worse"}
    lv = lambda f, k: f.numbers("s3q5a").criteria_counts["a5"]["overall"][names[k]]  # noqa: E731
    share = lambda f: lv(f, 1) / f.numbers("s3q5a").ok_points  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, share)
    v = dict(lo_v=pct(lo_v, 0, lang), lo_n=lo_n, hi_v=pct(hi_v, 0, lang), hi_n=hi_n, cat=cat)
    counts = [f.numbers("s3q5a").criteria_counts["a5"]["overall"] for f in fleet]
    return text_slide("content", "fleet_slides.handling", lang, v, figure=lambda lang: views.stacked_bars(
        _names(fleet), level_segments(counts, lang), lang, xlabel=say("figures.trimmed_points", lang),
        notes=[pct(share(f), 0, lang) for f in fleet], caption=say("fleet_slides.handling.caption", lang, cat=cat)))


def feedback(fleet, lang):
    """Session 3 Q5 across the fleet: the PHR feedback on the failing points."""
    fails = [f.numbers("s3q5a").fail_level1 for f in fleet]
    fixed = [min(f.numbers("s3q5a").brought_to_level1.values()) for f in fleet]
    v = dict(fixed=sum(fixed), fails=sum(fails), share=share_of(sum(fixed), sum(fails), lang))
    failing, brought = say("fleet_slides.feedback.not_level_1", lang), say("fleet_slides.feedback.fixed", lang)
    series = {failing: fails, brought: fixed}
    return text_slide("content", "fleet_slides.feedback", lang, v, figure=lambda lang: views.bars(
        _names(fleet), series, lang, ylabel=say("figures.trimmed_points", lang),
        values={brought: [str(x) for x in fixed]}, caption=say("fleet_slides.feedback.caption", lang, **v)))


def turns(fleet, lang):
    """The turn limits of each aircraft at 10000 m, M 0.7 (turn study)."""
    bank = lambda f: np.rad2deg(f.numbers("t3").max_bank_rad)  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, bank)
    p = fleet[0].numbers("t3")["point"]
    word = {"thrust": say("fleet_slides.turns.thrust", lang), "stall": say("fleet_slides.turns.stall", lang), "load-factor": say("fleet_slides.turns.load_factor_2_5_g", lang),
            "search-limit": say("fleet_slides.turns.search_range", lang), Status.NOT_CONVERGED: say("words.not_converged", lang)}
    limits = [word.get(f.numbers("t3").limited_by, f.numbers("t3").limited_by) for f in fleet]
    nmax = max(f.numbers("t3").max_load_factor for f in fleet)
    structure = say("fleet_slides.turns.below" if nmax < 2.5 else "fleet_slides.turns.above", lang, nmax=num(nmax, 2, lang))
    v = dict(p_altitude=num(p['altitude'], 0, lang), p_mach=g(p['mach'], lang), lo_v=num(lo_v, 0, lang), lo_n=lo_n,
             hi_v=num(hi_v, 0, lang), hi_n=hi_n, p_mass_coeff=g(p['mass_coeff'], lang),
             p_static_margin=g(p['static_margin'], lang), limits=", ".join(sorted(set(limits))),
             n_thrust=sum(f.numbers("t3").limited_by == "thrust" for f in fleet), structure=structure)
    banks = [bank(f) for f in fleet]
    label = say("fleet_slides.turns.bank_deg", lang)
    return text_slide("content", "fleet_slides.turns", lang, v, figure=lambda lang: views.bars(
        _names(fleet), {label: banks}, lang, ylabel=label, values={label: [num(x, 0, lang) + "°" for x in banks]}, zoom=True,
        caption=say("fleet_slides.turns.caption", lang, **v)))
