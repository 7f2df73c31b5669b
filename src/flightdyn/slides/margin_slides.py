"""The static-margin storyline's own slides: the two static margins of the seed grid compared at
the same trim point and over the grid (trim, modes, handling, feedback)."""

from __future__ import annotations

import numpy as np

from flightdyn.core.status import Status
from flightdyn.i18n import locale
from flightdyn.plotting import deck_views as views, slides as figures
from flightdyn.plotting.style import COLORS
from flightdyn.qualities.phr_limits import A320_THS_LIMITS as THS_LIMITS
from flightdyn.slides.deck import Slide
from flightdyn.slides.facts import margin_facts
from flightdyn.slides.response_slides import level_segments
from flightdyn.slides.text import deg, g, num, pct, period, say, text_slide


def _margins(F):
    return [float(v) for v in F.data("s2q5").static_margin.values]


def _trend(F, quantity):
    return {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5").trends}[("static_margin", quantity)]


def trim(F, lang):
    """The trim at the chosen point and the grid statuses for each static margin."""
    lo, hi = _margins(F)
    ds = F.data("s2q5")
    counts = {ms: {k: int((ds.status.sel(static_margin=ms) == k).sum()) for k in (Status.OK, Status.THRUST_LIMITED, Status.NO_EQUILIBRIUM)}
              for ms in (lo, hi)}
    d_dphr = np.rad2deg(F.at_point("dphr", static_margin=hi) - F.at_point("dphr", static_margin=lo))
    dth = F.at_point("dth", static_margin=hi) / F.at_point("dth", static_margin=lo) - 1
    p = F.point
    v = dict(hi=g(hi, lang), d_dphr=num(abs(d_dphr), 1, lang), dth=num(100 * dth, 0, lang),
             p_altitude=num(p['altitude'], 0, lang), p_mach=g(p['mach'], lang),
             at_point_alpha_lo=deg(F.at_point('alpha', static_margin=lo), 2, lang),
             at_point_alpha_hi=deg(F.at_point('alpha', static_margin=hi), 2, lang),
             no_equilibrium_counts_lo=counts[lo]['no-equilibrium'],
             no_equilibrium_counts_hi=counts[hi]['no-equilibrium'], p_mass_coeff=g(p['mass_coeff'], lang))
    at = ds.sel(altitude=p["altitude"], mass_coeff=p["mass_coeff"])  # the point's altitude and loading, every Mach
    lines = []
    for j, ms in enumerate((lo, hi)):
        trimmed = at.sel(static_margin=ms).where(at.status.sel(static_margin=ms) != Status.NO_EQUILIBRIUM)
        lines.append((at.mach.values, np.rad2deg(trimmed.dphr.values), f"m_s = {g(ms, lang)}", COLORS[j], "-o"))
    travel_deg = np.rad2deg(THS_LIMITS.travel_min)  # the stabiliser's nose-up stop, flagged where a trim passes it
    dphr_hi = np.rad2deg(F.at_point("dphr", static_margin=hi))
    flag = dict(travel=locale(lang).angle(travel_deg, 1), dphr_hi=locale(lang).angle(dphr_hi, 1))
    caption = (say("margin_slides.trim.caption_beyond_travel", lang, **v, **flag) if dphr_hi < travel_deg
               else say("margin_slides.trim.caption", lang, **v))
    levels = ((travel_deg, say("margin_slides.trim.travel", lang, **flag)),)
    return text_slide("content", "margin_slides.trim", lang, v, figure=lambda lang: views.curves(
        lines, lang, xlabel=say("figures.mach", lang), ylabel=say("figures.dphre_deg", lang), caption=caption,
        marks=(p["mach"],), levels=levels))


def short_period(F, lang):
    """Short-period eigenvalues over the grid for each static margin, and the mean trends."""
    w, z = _trend(F, "ω_sp"), _trend(F, "ζ_sp")
    lo, hi = _margins(F)
    v = dict(lo=g(lo, lang), hi=g(hi, lang), w=num(w, 1, lang), w_2=num(w, 2, lang), z=num(z, 2, lang))
    title = say("margin_slides.short_period.title", lang, **v)
    if abs(z - 0.5) > 0.1:
        title = title.replace(say("margin_slides.short_period.and_half_as_damped", lang),
                              say("margin_slides.short_period.damping", lang, **v))
    bullets = (say("margin_slides.short_period.bullets.0", lang, **v),
               say("margin_slides.short_period.bullets.1", lang, **v),
               say("margin_slides.short_period.bullets.2", lang))
    notes = say("margin_slides.short_period.notes", lang, **v)
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.short_period_eigenvalues(
        F.studies["s2q5"], lang, caption=say("margin_slides.short_period.caption", lang, **v)))


def modes(F, lang):
    """Both modes at the chosen point for each static margin (session 3 studies at that point)."""
    mf = margin_facts(F.aircraft, F.keep)
    lo, hi = sorted(mf)
    sp = {ms: mf[ms]["s3q2"].numbers for ms in (lo, hi)}
    ph = {ms: mf[ms]["s3q1"].numbers for ms in (lo, hi)}
    sig = {ms: sp[ms]["sp_wn"] * sp[ms]["sp_zeta"] for ms in (lo, hi)}
    v = dict(sp_zeta_sp_lo=num(sp[lo]['sp_zeta'], 2, lang), sp_zeta_sp_hi=num(sp[hi]['sp_zeta'], 2, lang),
             lo=g(lo, lang), sp_wn_sp_lo=num(sp[lo]['sp_wn'], 2, lang), hi=g(hi, lang),
             sp_wn_sp_hi=num(sp[hi]['sp_wn'], 2, lang), period_sim_s_ph_lo=period(ph[lo]['period_sim_s'], lang),
             period_sim_s_ph_hi=period(ph[hi]['period_sim_s'], lang),
             ph_change=pct(ph[hi]["period_sim_s"] / ph[lo]["period_sim_s"] - 1, 0, lang),
             lanchester=period(ph[lo]["lanchester_s"], lang), sig_lo=num(sig[lo], 2, lang),
             sig_hi=num(sig[hi], 2, lang))
    runs = [mf[ms]["s3q2"].data.sel(model="non-linear") for ms in (lo, hi)]
    labels = tuple(say("margin_slides.modes.run", lang, m_s=g(ms, lang), zeta=num(sp[ms]["sp_zeta"], 2, lang)) for ms in (lo, hi))
    return text_slide("content", "margin_slides.modes", lang, v, figure=lambda lang: figures.response(
        runs, lang, variable="alpha", labels=labels, caption=say("margin_slides.modes.caption", lang, **v)))


def handling(F, lang):
    """MIL-F-8785C levels over the grid on the 5-state model (SPEC 14), split by static margin."""
    from flightdyn.analysis.grid import trim_grid
    from flightdyn.qualities.robustness import grid_levels, level_counts

    cat = F.numbers("s3q5a").category
    ds = trim_grid(F.aircraft, include_matrices=True).squeeze("aircraft")
    lv = grid_levels(ds, model="a5", category=cat, aircraft=F.aircraft)
    axis = ds.status.dims.index("static_margin")
    lo, hi = _margins(F)
    ok = ds.status.values == Status.OK
    at = {ms: list(ds.static_margin.values).index(ms) for ms in (lo, hi)}
    mask = {ms: ok & (np.indices(ok.shape)[axis] == at[ms]) for ms in (lo, hi)}
    counts = {ms: level_counts(lv, mask[ms]) for ms in (lo, hi)}
    c = {ms: {1: counts[ms]["level_1"], 2: counts[ms]["level_2"], 3: counts[ms]["level_3"], 4: counts[ms]["worse"]} for ms in (lo, hi)}
    n_ok = {ms: int(mask[ms].sum()) for ms in (lo, hi)}
    miss = {(name, ms): n_ok[ms] - level_counts(lv, mask[ms], name)["level_1"]
            for name in ("sp_damping", "sp_frequency", "phugoid") for ms in (lo, hi)}
    v = dict(c_lo=c[lo][1], n_ok_lo=n_ok[lo], lo=g(lo, lang), c_hi=c[hi][1], n_ok_hi=n_ok[hi], hi=g(hi, lang),
             cat=cat, miss_sp_damping_lo=miss[('sp_damping', lo)], miss_sp_damping_hi=miss[('sp_damping', hi)],
             miss_phugoid_lo=miss[('phugoid', lo)], miss_phugoid_hi=miss[('phugoid', hi)],
             miss_sp_frequency_lo=miss[('sp_frequency', lo)], miss_sp_frequency_hi=miss[('sp_frequency', hi)])
    names = [f"m_s = {g(ms, lang)}" for ms in (lo, hi)]
    return text_slide("content", "margin_slides.handling", lang, v, figure=lambda lang: views.stacked_bars(
        names, level_segments([counts[ms] for ms in (lo, hi)], lang), lang, xlabel=say("figures.trimmed_points", lang),
        notes=[say("figures.part_of", lang, part=c[ms][1], whole=n_ok[ms]) for ms in (lo, hi)],
        caption=say("margin_slides.handling.caption", lang, cat=cat)))


def feedback(F, lang):
    """The PHR feedback at the chosen point for each static margin."""
    mf = margin_facts(F.aircraft, F.keep)
    lo, hi = sorted(mf)
    n = {ms: mf[ms]["s3q5b"].numbers for ms in (lo, hi)}
    ratio = n[hi]["K"][3] / n[lo]["K"][3]
    v = dict(hi=g(hi, lang), ratio=num(ratio, 1, lang), levels_before_n_lo=n[lo]['levels_before'],
             K_n_lo=num(n[lo]['K'][3], 3, lang), levels_before_n_hi=n[hi]['levels_before'],
             sp_zeta_s3q2_mf=num(mf[hi]['s3q2'].numbers['sp_zeta'], 2, lang), K_n_hi=num(n[hi]['K'][3], 3, lang),
             levels_after_n_hi=n[hi]['levels_after'])
    label = say("margin_slides.feedback.k_q_s", lang)
    gains = [abs(n[ms]["K"][3]) for ms in (lo, hi)]  # the gains' sizes: both negative (more nose-down PHR for a nose-up q)
    names = [say("margin_slides.feedback.bar", lang, m_s=g(ms, lang), before=n[ms]["levels_before"], after=n[ms]["levels_after"])
             for ms in (lo, hi)]
    return text_slide("content", "margin_slides.feedback", lang, v, figure=lambda lang: views.bars(
        names, {label: gains}, lang, ylabel=label, values={label: [num(x, 3, lang) for x in gains]},
        caption=say("margin_slides.feedback.caption", lang, lo=g(lo, lang), **v)))
