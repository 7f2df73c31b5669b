"""Slides on the aircraft model and its trim (sessions 1 and 2), one function per finding.

Every function takes the :class:`~flightdyn.slides.facts.Facts` of an aircraft and a language
and returns a :class:`~flightdyn.slides.deck.Slide` whose numbers are read from the studies.
"""

from __future__ import annotations

import numpy as np

from flightdyn.core.status import Status
from flightdyn.i18n import locale
from flightdyn.plotting import deck_views as views, slides as figures
from flightdyn.plotting.style import COLORS
from flightdyn.slides.text import deg, g, lift_to_drag, num, pct, say, sci, text_slide


def stall(F, lang):
    """Session 1 Q2: the lift curve and its stall."""
    s = F.studies["s1q2"]
    n = s.numbers
    a = locale(lang).angle(n["stall_alpha_deg"], 1)
    clmax = max(n["cl_max"].values())
    lin = locale(lang).angle(n["linear_lift_alpha_deg"], 1)
    v = dict(a=a, n_cl_alpha_per_rad=num(n['cl_alpha_per_rad'], 2, lang), name=F.aircraft.name,
             clmax=num(clmax, 2, lang), lin=lin, tol=pct(n["linear_tolerance"], 0, lang))
    return text_slide("content", "model_slides.stall", lang, v, figure=lambda lang: figures.lift(
        s, lang, linear_label=say("model_slides.stall.linear", lang, **v)))


def pitch(F, lang):
    """Session 1 Q3: C_m(α) and the static margin."""
    s = F.studies["s1q3"]
    slopes = s.numbers.cm_alpha_per_rad
    stable, strong = slopes["0.2"], slopes["1"]
    v = dict(stable=num(stable, 2, lang), strong=num(strong, 2, lang), cm0_s=num(s.numbers.cm0, 2, lang))
    return text_slide("content", "model_slides.pitch", lang, v, figure=lambda lang: figures.pitch_moment(s, lang))


def polar(F, lang):
    """Session 1 Q6: the trimmed polar and the maximum lift-to-drag ratio."""
    s = F.studies["s1q6"]
    (lo, hi) = F.summary["max_lift_to_drag"][:2]
    drop = hi["value"] / lo["value"] - 1.0
    spread = s.numbers.drag_spread_at_equal_lift
    v = dict(lo=lift_to_drag(lo['value'], lang), lo_static_margin=g(lo['static_margin'], lang),
             hi=lift_to_drag(hi['value'], lang), hi_static_margin=g(hi['static_margin'], lang),
             lo_alpha_rad=deg(lo['alpha_rad'], 1, lang), drop=pct(drop, 0, lang), spread=pct(spread, 0, lang))
    return text_slide("content", "model_slides.polar", lang, v, figure=lambda lang: figures.polar(s, lang))


def trim_grid(F, lang):
    """Session 2 Q1 and Q5: the statuses of the 160 trims and the thrust needed."""
    c = F.summary["trim_counts"]
    total = sum(c.values())
    q1 = F.numbers("s1q1")
    p = F.point
    v = dict(c_ok=c['ok'], total=total, c_no_equilibrium=c['no-equilibrium'], c_thrust_limited=c['thrust-limited'],
             q1_altitude_ratio=num(q1['altitude_ratio'], 2, lang), p_static_margin=g(p['static_margin'], lang),
             p_mass_coeff=g(p['mass_coeff'], lang))
    from flightdyn.slides.fleet_slides import STATUS_WORDS, status_segments

    ds = F.data("s2q5")
    loadings = [(ms, km) for ms in ds.static_margin.values for km in ds.mass_coeff.values]
    counts = [{k: int((ds.status.sel(static_margin=ms, mass_coeff=km) == k).sum()) for k in STATUS_WORDS} for ms, km in loadings]
    names = [say("model_slides.trim_grid.loading", lang, m_s=g(ms, lang), k_m=g(km, lang)) for ms, km in loadings]
    return text_slide("content", "model_slides.trim_grid", lang, v, figure=lambda lang: views.stacked_bars(
        names, status_segments(counts, lang), lang, xlabel=say("figures.grid_points", lang, total=total // len(loadings)),
        notes=[str(c[Status.OK]) for c in counts], caption=say("model_slides.trim_grid.caption", lang, **v)))


def dphr(F, lang):
    """Session 1 Q4: the trim deflection and its slope in α_e."""
    s = F.studies["s1q4"]
    sl = s.numbers.slope["Vt x1"]
    v = dict(sl_ms_0_2=num(sl['ms 0.2'], 2, lang), sl_ms_1=num(sl['ms 1'], 2, lang),
             dphr0_vt05=deg(np.deg2rad(s.numbers.dphr_at_alpha0_deg['Vt x0.5']), 1, lang),
             dphr0_vt1=deg(np.deg2rad(s.numbers.dphr_at_alpha0_deg['Vt x1']), 1, lang))
    return text_slide("content", "model_slides.dphr", lang, v, figure=lambda lang: figures.trim_dphr(s, lang))


def trimmed_lift(F, lang):
    """Session 1 Q5: the trimmed lift and its maximum."""
    s = F.studies["s1q5"]
    n = s.numbers
    lo, hi = n["cle_max"]["0.2"], n["cle_max"]["1"]
    v = dict(lo=num(lo, 2, lang), hi=num(hi, 2, lang), slope_02=num(n['slope_per_rad']['0.2'], 2, lang),
             slope_1=num(n['slope_per_rad']['1'], 2, lang), hi_lo=pct(hi / lo - 1, 0, lang),
             alpha_max_02=num(n['alpha_cle_max_deg']['0.2'], 1, lang),
             alpha_max_1=num(n['alpha_cle_max_deg']['1'], 1, lang))
    return text_slide("content", "model_slides.trimmed_lift", lang, v, figure=lambda lang: figures.trimmed_lift(
        s, lang, caption=say("model_slides.trimmed_lift.caption", lang, lo=v["lo"], hi=v["hi"], lo_m=g(0.2, lang), hi_m=g(1.0, lang))))


def small_alpha(F, lang):
    """Session 2 Q3: the graphical (small-α) method against the numerical trim."""
    s = F.studies["s2q3"]
    c, err = s.numbers.chosen, s.numbers.max_errors
    v = dict(err_alpha=num(np.rad2deg(err['alpha']), 2, lang), c_cl_small=num(c['cl_small'], 4, lang),
             c_cl_trim=num(c['cl_trim'], 4, lang), c_alpha_small=deg(c['alpha_small'], 2, lang),
             c_alpha_trim=deg(c['alpha_trim'], 2, lang), c_dth_small=num(c['dth_small'], 3, lang),
             c_dth_trim=num(c['dth_trim'], 3, lang), err_dth_rel=pct(err['dth_rel'], 1, lang),
             err_dphr=num(np.rad2deg(err['dphr']), 2, lang), solved=s.numbers.solved_points, ok=s.numbers.ok_points)
    d = s.data
    alpha_deg = np.rad2deg(d.alpha_trim.values)
    lines = ((alpha_deg, np.rad2deg(d.alpha_small.values - d.alpha_trim.values), say("model_slides.small_alpha.error_alpha", lang),
              COLORS[0], "o"),
             (alpha_deg, np.rad2deg(d.dphr_small.values - d.dphr_trim.values), say("model_slides.small_alpha.error_dphr", lang),
              COLORS[1], "s"))
    return text_slide("content", "model_slides.small_alpha", lang, v, figure=lambda lang: views.curves(
        lines, lang, xlabel=say("figures.alpha_e_deg", lang), ylabel=say("model_slides.small_alpha.error_deg", lang),
        caption=say("model_slides.small_alpha.caption", lang, **v)))


def trim_drift(F, lang):
    """Session 2 Q4: the non-linear model released at the trim stays there."""
    s = F.studies["s2q4"]
    d = s.numbers.drift
    v = dict(d_h_G=sci(d['h_G'], 1, lang), distance_m_s=num(s.numbers.distance_m / 1000, 1, lang),
             d_V_a=sci(d['V_a'], 1, lang))
    run = s.data
    lines = ((run.time.values, 1e9 * (run.h_G.values - run.h_G.values[0]), say("model_slides.trim_drift.altitude", lang), COLORS[0], "-"),)
    return text_slide("content", "model_slides.trim_drift", lang, v, figure=lambda lang: views.curves(
        lines, lang, xlabel=say("figures.time_s", lang), ylabel=say("model_slides.trim_drift.dh_nm", lang),
        caption=say("model_slides.trim_drift.caption", lang, **v)))
