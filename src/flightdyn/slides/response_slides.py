"""Slides on the modes, the responses, the handling qualities and the feedback (session 3)."""

from __future__ import annotations

import numpy as np

from flightdyn.core.palette import level_colours
from flightdyn.core.status import Status
from flightdyn.i18n import locale
from flightdyn.plotting import deck_views as views, slides as figures
from flightdyn.slides.deck import Slide
from flightdyn.slides.text import g, num, pct, period, say, share_of, text_slide, unit


def _labels(lang, *names):
    words = {"non-linear": say("response_slides.labels.non_linear", lang), "linear A4": say("response_slides.labels.linear_a4", lang),
             "linear A5": say("response_slides.labels.linear_a5_h", lang)}
    return tuple(words.get(n, n) for n in names)


def modes_table(F, lang):
    """The two modes of A4 at the chosen point (session 2 Q5 dataset)."""
    sp_wn, sp_z, sp_T = F.at_point("sp_wn"), F.at_point("sp_zeta"), F.at_point("sp_period")
    ph_wn, ph_z, ph_T = F.at_point("ph_wn"), F.at_point("ph_zeta"), F.at_point("ph_period")
    p = F.point
    h = num(p["altitude"], 0, lang)
    unstable = F.numbers("s2q5").unstable_points
    v = dict(sp_T=period(sp_T, lang, "s"), ph_T=period(ph_T, lang, "s"), h=h, p_mach=g(p['mach'], lang),
             p_static_margin=g(p['static_margin'], lang), sp_wn=num(sp_wn, 2, lang), sp_z=num(sp_z, 2, lang),
             sp_T_2=period(sp_T, lang), ph_T_2=period(ph_T, lang), ph_z=num(ph_z, 3, lang),
             ph_T_sp_T=num(ph_T / sp_T, 0, lang), p_mass_coeff=g(p['mass_coeff'], lang))
    title = say("response_slides.modes_table.title", lang, **v)
    bullets = (say("response_slides.modes_table.bullets.0", lang, **v),
               say("response_slides.modes_table.bullets.1", lang, **v),
               say("response_slides.modes_table.unstable_one" if unstable < 2 else "response_slides.modes_table.unstable_many", lang,
                   unstable=unstable))
    notes = say("response_slides.modes_table.notes", lang, **v)
    ds = F.data("s2q5")
    ok = ds.status.values == Status.OK
    zeta, wn = [ds[f"{m}_zeta"].values[ok] for m in ("sp", "ph")], [ds[f"{m}_wn"].values[ok] for m in ("sp", "ph")]
    marks = (say("response_slides.modes_table.mark", lang, mode=say("response_slides.modes_table.short_period", lang), period=v["sp_T"]),
             say("response_slides.modes_table.mark", lang, mode=say("response_slides.modes_table.phugoid", lang), period=v["ph_T"]))
    labels = (say("response_slides.modes_table.grid_sp", lang, points=int(ok.sum())),
              say("response_slides.modes_table.grid_ph", lang, points=int(ok.sum())))
    return Slide("content", title, notes, bullets, figure=lambda lang: views.mode_map(
        zeta, wn, ((sp_z, sp_wn), (ph_z, ph_wn)), lang, labels=labels, notes=marks,
        xlabel=say("figures.zeta", lang), ylabel=say("figures.omega_n", lang)))


def short_period(F, lang):
    """Session 3 Q2: the 10 s wind-shear response, linear against non-linear."""
    s = F.studies["s3q2"]
    n = s.numbers
    e = n["error_a4"]
    v = dict(e_alpha=pct(e['alpha'], 1, lang), n_sp_wn=num(n['sp_wn'], 2, lang),
             n_sp_zeta=num(n['sp_zeta'], 2, lang), n_sp_t_half=num(n['sp_t_half'], 1, lang),
             e_q=pct(e['q'], 1, lang), n_sp_t_half_2=unit(n['sp_t_half'], 1, 's', lang))
    runs = [s.data.sel(model=m) for m in ("non-linear", "linear A4")]
    return text_slide("content", "response_slides.short_period", lang, v, figure=lambda lang: figures.response(
        runs, lang, variable="alpha", labels=_labels(lang, "non-linear", "linear A4"),
        caption=say("response_slides.short_period.caption", lang, **v)))


def phugoid(F, lang):
    """Session 3 Q1: the phugoid period three ways (summary.json's ``phugoid``)."""
    s = F.studies["s3q1"]
    p = F.summary["phugoid"]
    a4, a5, sim = p["period_a4_s"], p["period_a5_s"], p["period_sim_s"]
    v = dict(sim=period(sim, lang, "s"), a4_sim=pct(a4 / sim - 1, 0, lang), a4=period(a4, lang),
             sim_2=period(sim, lang), a5=period(a5, lang), V_a_error_a4_s=pct(s.numbers.error_a4['V_a'], 0, lang),
             V_a_error_a5_s=pct(s.numbers.error_a5['V_a'], 1, lang), a4_2=period(a4, lang, "s"),
             a5_2=period(a5, lang, "s"))
    runs = [s.data.sel(model=m) for m in ("non-linear", "linear A4", "linear A5")]
    return text_slide("content", "response_slides.phugoid", lang, v, figure=lambda lang: figures.response(
        runs, lang, variable="V_a", labels=_labels(lang, "non-linear", "linear A4", "linear A5"),
        caption=say("response_slides.phugoid.caption", lang, **v)))


def handling(F, lang):
    """Session 3 Q5: MIL-F-8785C levels on the grid, on the 5-state model (the verdict, SPEC 14) and on A4."""
    n = F.numbers("s3q5a")
    ok, cat = n["ok_points"], n["category"]
    crit = n["criteria_counts"]
    a4, a5 = crit["a4"]["overall"], crit["a5"]["overall"]
    title = say("response_slides.handling.title", lang, a5_level_1=a5['level_1'], ok=ok)
    miss = lambda k: ok - crit["a5"][k]["level_1"]  # noqa: E731
    bullets = (say("response_slides.handling.bullets.0", lang, cat=cat),
               say("response_slides.handling.bullets.1", lang, miss_phugoid=miss('phugoid')),
               say("response_slides.handling.bullets.2", lang, miss_sp_damping=miss('sp_damping')),
               say("response_slides.handling.bullets.3", lang, miss_sp_frequency=miss('sp_frequency')))
    notes = say("response_slides.handling.notes", lang, cat=cat, a5_level_1=a5['level_1'], ok=ok, a4_level_1=a4['level_1'], miss_phugoid=miss('phugoid'), miss_sp_damping=miss('sp_damping'), miss_sp_frequency=miss('sp_frequency'), n_fail_level1=n['fail_level1'])
    criteria = ("overall", "phugoid", "sp_damping", "sp_frequency")
    names = [say("figures.criterion.overall", lang), say("figures.criterion.phugoid", lang),
             say("figures.criterion.sp_damping", lang), say("figures.criterion.sp_frequency", lang)]
    counts = [crit["a5"][k] for k in criteria]
    return Slide("content", title, notes, bullets, figure=lambda lang: views.stacked_bars(
        names, level_segments(counts, lang), lang, xlabel=say("figures.trimmed_points", lang),
        notes=[say("figures.part_of", lang, part=c["level_1"], whole=ok) for c in counts],
        caption=say("response_slides.handling.caption", lang, cat=cat)))


def level_segments(counts, lang) -> tuple:
    """The four handling levels as stacked-bar segments ((label, counts, colour), …), one ``counts`` dict
    (``level_1`` … ``worse``) per bar, in the level colours."""
    colours = level_colours()
    labels = {"level_1": say("words.level_1", lang), "level_2": say("words.level_2", lang),
              "level_3": say("figures.level_3", lang), "worse": say("figures.worse", lang)}
    return tuple((label, [c[key] for c in counts], colours[i + 1]) for i, (key, label) in enumerate(labels.items()))


def feedback(F, lang):
    """Session 3 Q5: the PHR state feedback at the chosen trim, proven on the non-linear model."""
    s = F.studies["s3q5b"]
    n, n5a = s.numbers, F.numbers("s3q5a")
    k = F.summary["feedback"]["K"]
    fixed = min(n5a["brought_to_level1"].values())  # Level 1 on both models
    loc = locale(lang)
    gains = loc.join(loc.number(x, 3) if abs(x) > 1e-3 else loc.sci(x, 2) for x in k)
    v = dict(share=share_of(fixed, n5a["fail_level1"], lang), gains=gains, decay_closed=pct(n['decay_closed']['theta'], 2, lang),
             decay_open=pct(n['decay_open']['theta'], 0, lang),
             dphr_peak_deg=num(np.rad2deg(n['dphr_peak_rad']), 2, lang), fixed=fixed,
             n5a_fail_level1=n5a['fail_level1'],
             rate_share=share_of(n5a["stabiliser_rate"]["rate_saturated"], n5a["stabiliser_rate"]["flown"], lang),
             altitude_mode_minutes=num(-1 / n['altitude_mode_eigenvalue'].real / 60, 0, lang),
             trim=say("text.trim_point", lang, altitude=num(F.point["altitude"], 0, lang), mach=g(F.point["mach"], lang)))
    ok, before = n5a["ok_points"], n5a["criteria_counts"]["a5"]["overall"]["level_1"]
    names = (say("response_slides.feedback.labels.0", lang), say("response_slides.feedback.labels.1", lang))
    level_1 = (before, before + fixed)
    colours = level_colours()  # Level 1 and, for the others, the colour of Level 3
    segments = ((say("words.level_1", lang), level_1, colours[1]),
                (say("figures.not_level_1", lang), [ok - x for x in level_1], colours[3]))
    return text_slide("content", "response_slides.feedback", lang, v, figure=lambda lang: views.stacked_bars(
        names, segments, lang, xlabel=say("figures.trimmed_points", lang),
        notes=[say("figures.part_of", lang, part=x, whole=ok) for x in level_1],
        caption=say("response_slides.feedback.caption", lang, **v)))
