"""The reality storyline's slides: the course model against the real aircraft's limits (OpenAP,
CS-25), OpenAP's drag and thrust, JSBSim's modes and the textbook approximations — the numbers of
the report's section "How real is the model?" (:mod:`flightdyn.studies.validity`)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from flightdyn.core.errors import InputError
from flightdyn.core.status import Status
from flightdyn.envelope import STATUS_CODES
from flightdyn.i18n import text, translate
from flightdyn.plotting import deck_views as views
from flightdyn.plotting.style import COLORS
from flightdyn.slides.deck import Slide
from flightdyn.slides.text import g, lift_to_drag, num, pct, period, say, text_slide


def check_references(aircraft) -> None:
    """Refuse, before any work, an aircraft whose file gives none of what the storyline compares with.

    Raises
    ------
    InputError
        Naming what is missing (real limits, an OpenAP type, a JSBSim model) and where to add it.
    """
    from flightdyn.validation import missing_references

    missing = missing_references(aircraft)
    if missing:
        what = {"limits": "real limits", "limits_partial": "all of its real limits", "openap": "an OpenAP type",
                "jsbsim": "a JSBSim model"}
        raise InputError(f"the reality storyline sets {aircraft.name} against its real limits, OpenAP and JSBSim, and "
                         f"its file gives no {' nor '.join(what[m] for m in missing)}: add them (flightdyn aircraft "
                         "--template shows the fields) or choose another storyline")


@lru_cache(maxsize=8)
def validity(aircraft) -> dict:
    """The validity studies of the report, by key (``v1`` … ``v4``); each is required."""
    from flightdyn.studies.validity import validity_studies

    check_references(aircraft)
    found = {s.key: s for s in validity_studies(aircraft)}
    if not {"v1", "v2", "v3", "v4"} <= set(found):
        raise InputError(f"the reality storyline needs every comparison of the report's validity section, and "
                         f"{aircraft.name} has no trimmed point for some of them (or JSBSim could not run here): "
                         "choose another storyline")
    return found


def _v(F, key):
    return validity(F.aircraft)[key].numbers


def limits(F, lang):
    """v1: the real limits, and the grid points beyond them."""
    n = _v(F, "v1")
    lim, grid = n["limits"], n["grid"]
    reasons = ", ".join(f"{v} {translate(k, lang)}" for k, v in grid["by_reason"].items()) or say("reality_slides.limits.none", lang)
    title = say("reality_slides.limits.title", lang, grid_outside=grid['outside'], grid_points=grid['points'], name=F.aircraft.name)
    bullets = (say("reality_slides.limits.bullets.0", lang, reasons=reasons),
               say("reality_slides.limits.bullets.1", lang),
               say("reality_slides.limits.bullets.2", lang))
    notes = say("reality_slides.limits.notes", lang, full_name=F.aircraft.full_name, lim_mmo=num(lim['mmo'], 2, lang), lim_vmo_kt=num(lim['vmo_kt'], 0, lang), lim_ceiling_m=num(lim['ceiling_m'], 0, lang), lim_load_factor_limit=num(lim['load_factor_limit'], 1, lang), grid_outside=grid['outside'], grid_points=grid['points'], reasons=reasons)
    m = n["map"]
    labels = dict(limit=say("reality_slides.limits.limit", lang),
                  inside=say("reality_slides.limits.inside", lang, count=grid["points"] - grid["outside"]),
                  outside=say("reality_slides.limits.outside", lang, count=grid["outside"]),
                  statuses={STATUS_CODES[Status.OK]: say("figures.status.ok", lang),
                            STATUS_CODES[Status.THRUST_LIMITED]: say("words.thrust_limited", lang),
                            STATUS_CODES[Status.NO_EQUILIBRIUM]: say("words.no_equilibrium", lang)})
    return Slide("content", title, notes, bullets, figure=lambda lang: views.envelope_map(
        m, lang, labels=labels, xlabel=text("mach", lang), ylabel=text("altitude_m", lang),
        caption=say("reality_slides.limits.caption", lang, outside=grid["outside"], points=grid["points"],
                    shown=int((~np.asarray(m["seed_inside"])).sum()), loadings=grid["points"] // np.size(m["seed_inside"]))))


def drag(F, lang):
    """v2: the model's drag and thrust against OpenAP at the same trims."""
    n = _v(F, "v2")
    d, th, thc = n["ratios"]["drag_ratio"], n["ratios"]["thrust_ratio_cruise"], n["ratios"]["thrust_ratio_climb"]
    engine = n["engine"]
    v = dict(d_median=num(d['median'], 2, lang), th_median=num(th['median'], 2, lang), d=num(d['min'], 2, lang),
             d_2=num(d['max'], 2, lang), thc_median=num(thc['median'], 2, lang), engine=engine["name"],
             f0_ratio=num(engine["static_thrust_ratio"], 2, lang))
    c = n["curves"]
    lines, bands = [], []
    for k, h in enumerate(c["altitude"]):
        altitude = num(h, 0, lang)
        lines += [(c["mach"], np.asarray(c["drag_seed"][k]) / 1000, say("reality_slides.drag.course_at", lang, altitude=altitude), COLORS[k], "-"),
                  (c["mach"], np.asarray(c["drag_openap"][k]) / 1000, say("reality_slides.drag.openap_at", lang, altitude=altitude), COLORS[k], "--")]
        out = ~np.asarray(c["inside"][k])
        if out.any():
            bands.append((np.asarray(c["mach"])[out].min(), np.asarray(c["mach"])[out].max(), COLORS[k]))
    return text_slide("content", "reality_slides.drag", lang, v, figure=lambda lang: views.curves(
        lines, lang, xlabel=text("mach", lang), ylabel=text("drag_in_level_flight_kn", lang), bands=bands,
        caption=say("reality_slides.drag.caption", lang, **v)))


def polar(F, lang):
    """v2: maximum L/D and the fitted polar against OpenAP's."""
    n = _v(F, "v2")
    ld, p = n["ld_max"], n["polar"]
    v = dict(ld_seed=lift_to_drag(ld['seed'], lang), ld_openap=lift_to_drag(ld['openap'], lang),
             p_seed_cd0_openap_cd0=num(p['seed_cd0'] / p['openap_cd0'], 1, lang), p_seed_k=num(p['seed_k'], 4, lang),
             p_openap_k=num(p['openap_k'], 4, lang), p_seed_cd0=num(p['seed_cd0'], 4, lang),
             p_openap_cd0=num(p['openap_cd0'], 4, lang), ld_cl_seed=num(ld['cl_seed'], 2, lang),
             ld_cl_openap=num(ld['cl_openap'], 2, lang), p_seed_k_2=num(p['seed_k'], 3, lang),
             p_openap_k_2=num(p['openap_k'], 3, lang))
    parabolas = ((p["seed_cd0"], p["seed_k"], say("reality_slides.polar.course", lang, ld=v["ld_seed"])),
                 (p["openap_cd0"], p["openap_k"], say("reality_slides.polar.openap", lang, ld=v["ld_openap"])))
    return text_slide("content", "reality_slides.polar", lang, v, figure=lambda lang: views.polars(
        parabolas, lang, xlabel=say("reality_slides.polar.cd", lang), ylabel=say("reality_slides.polar.cl", lang),
        caption=say("reality_slides.polar.caption", lang, **v)))


def _jsbsim_points(F):
    n = _v(F, "v3")
    return n["points"]


def mechanism_reference(F):
    """The JSBSim comparison the model's mechanisms are drawn from when the aircraft's own JSBSim file has no
    airliner's static margin (``validate``'s ``jsbsim_reference``: JSBSim's 737), else None."""
    reference = _v(F, "v3").get("reference")
    return reference if reference and len(reference["points"]) >= 2 else None


def _short_period_reference(F, lang, reference):
    """v3 when the aircraft's JSBSim file flies at a margin no airliner has: the short period checked on the
    reference (JSBSim's 737 at an airliner's margin), the aircraft's own file as a check only."""
    r0, r1 = reference["points"][0], reference["points"][1]
    own = _jsbsim_points(F)[1]
    model = validity(F.aircraft)["v3"].numbers["model"]
    v = dict(ref_model=reference["model"], ref_name=reference["aircraft"], name=F.aircraft.name, model=model,
             ref_m_s=num(r1["static_margin"], 2, lang), ref_seed=num(r0["seed"]["sp_wn_radps"], 2, lang),
             ref_matched=num(r1["seed"]["sp_wn_radps"], 2, lang), ref_js=num(r1["jsbsim"]["sp_wn_radps"], 2, lang),
             ref_zeta_seed=num(r1["seed"]["sp_zeta"], 2, lang), ref_zeta_js=num(r1["jsbsim"]["sp_zeta"], 2, lang),
             altitude_m=num(r0["altitude_m"], 0, lang), mach=g(r0["mach"], lang),
             own_m_s=num(own["m_s"], 2, lang), own_seed=num(own["sp_wn_seed_radps"], 2, lang),
             own_js=num(own["sp_wn_jsbsim_radps"], 2, lang))
    pair = lambda src: (src["sp_zeta"], src["sp_wn_radps"])  # noqa: E731
    points = [(f"{reference['model']}, m_s {num(r['static_margin'], 2, lang)}", pair(r["seed"]), pair(r["jsbsim"])) for r in (r0, r1)]
    points.append((f"{model}, m_s {num(own['m_s'], 2, lang)}", (own["sp_zeta_seed"], own["sp_wn_seed_radps"]),
                   (own["sp_zeta_jsbsim"], own["sp_wn_jsbsim_radps"])))
    return text_slide("content", "reality_slides.short_period_reference", lang, v, figure=lambda lang: _poles(
        points, lang, say("reality_slides.short_period_reference.caption", lang, **v)))


def short_period(F, lang):
    """v3: the short period against JSBSim at the seed's margin and at JSBSim's own margin (at the reference's,
    :func:`mechanism_reference`, when the aircraft's own JSBSim file flies at a margin no airliner has)."""
    reference = mechanism_reference(F)
    if reference is not None:
        return _short_period_reference(F, lang, reference)
    pts = _jsbsim_points(F)
    p0, p1 = pts[0], pts[1]
    model = validity(F.aircraft)["v3"].numbers["model"]
    v = dict(p1_m_s=g(round(p1['m_s'], 2), lang), p1_sp_wn_seed=num(p1['sp_wn_seed_radps'], 2, lang),
             p1_sp_wn_JSBSim=num(p1['sp_wn_jsbsim_radps'], 2, lang), model=model,
             p0_altitude_m=num(p0['altitude_m'], 0, lang), p0_mach=g(p0['mach'], lang), p0_m_s=g(p0['m_s'], lang),
             p0_sp_wn_seed=num(p0['sp_wn_seed_radps'], 2, lang), p0_sp_wn_JSBSim=num(p0['sp_wn_jsbsim_radps'], 2, lang),
             p1_m_s_2=num(p1['m_s'], 2, lang), p1_sp_zeta_seed=num(p1['sp_zeta_seed'], 2, lang),
             p1_sp_zeta_JSBSim=num(p1['sp_zeta_jsbsim'], 2, lang), p0_mass_kg=num(p0['mass_kg'] / 1000, 1, lang))
    points = [(f"m_s {num(p['m_s'], 2, lang)}", (p["sp_zeta_seed"], p["sp_wn_seed_radps"]), (p["sp_zeta_jsbsim"], p["sp_wn_jsbsim_radps"]))
              for p in (p0, p1)]
    return text_slide("content", "reality_slides.short_period", lang, v, figure=lambda lang: _poles(
        points, lang, say("reality_slides.short_period.caption", lang, **v)))


def _poles(points, lang, caption):
    """The short period of the course model (filled) and of JSBSim (open) at each compared point."""
    return views.pole_pairs(points, lang, labels=(say("words.course_model", lang), "JSBSim"),
                            xlabel=say("figures.zeta_sp", lang), ylabel=say("figures.omega_sp", lang), caption=caption)


def phugoid(F, lang):
    """v3: the phugoid periods of both models, with and without altitude, and JSBSim's pulse fit."""
    p0 = _jsbsim_points(F)[0]
    a4, a5, j4, j5, fit = (p0[k] for k in ("ph_period_seed_a4_s", "ph_period_seed_a5_s", "ph_period_jsbsim_a4_s", "ph_period_jsbsim_a5_s", "ph_period_pulse_s"))
    v = dict(j4=period(j4, lang), j5=period(j5, lang), a4=period(a4, lang), a5=period(a5, lang),
             j4_2=period(j4, lang), j5_2=period(j5, lang), fit=period(fit, lang), j5_j4=pct(j5 / j4 - 1, 0, lang),
             a5_a4=pct(a5 / a4 - 1, 0, lang), a5_j5=pct(a5 / j5 - 1, 0, lang), a5_2=period(a5, lang),
             j5_fit=pct(abs(j5 / fit - 1), 1, lang))
    names = (say("reality_slides.phugoid.4_states", lang), say("reality_slides.phugoid.5_states_with_h", lang),
             say("reality_slides.phugoid.non_linear_pulse_fit", lang))
    course, jsbsim = say("words.course_model", lang), "JSBSim"
    series = {course: [a4, a5, np.nan], jsbsim: [j4, j5, fit]}
    values = {course: [period(a4, lang), period(a5, lang)], jsbsim: [period(x, lang) for x in (j4, j5, fit)]}
    return text_slide("content", "reality_slides.phugoid", lang, v, figure=lambda lang: views.bars(
        names, series, lang, ylabel=say("reality_slides.phugoid.phugoid_period_s", lang), values=values))


def lanchester(F, lang):
    """v4: Lanchester's phugoid and the two-state short period against the exact linear models."""
    r = _v(F, "v4")["summary_ratios"]
    l4, l5, lz = r["lanchester_vs_a4"], r["lanchester_vs_a5"], r["lanchester_zeta_vs_a4"]
    sw, sz = r["sp_wn_2state"], r["sp_zeta_2state"]
    err_w = max(abs(sw["min"] - 1), abs(sw["max"] - 1))
    err_z = max(abs(sz["min"] - 1), abs(sz["max"] - 1))
    v = dict(l5_median=num(l5['median'], 2, lang), err_w=pct(err_w, 2, lang), l4_median=num(l4['median'], 2, lang),
             lz_median=num(lz['median'], 2, lang), err_z=pct(err_z, 2, lang))
    pts, curve = _v(F, "v4")["points"], _v(F, "v4")["lanchester_curve"]
    lines = ((pts["va_mps"], pts["ph_period_a4_s"], text("exact_a4", lang), COLORS[0], "o"),
             (pts["va_mps"], pts["ph_period_a5_s"], text("exact_a5_with_altitude", lang), COLORS[1], "s"),
             (curve["va_mps"], curve["period_s"], "Lanchester π√2 V/g", "k", "-"))
    return text_slide("content", "reality_slides.lanchester", lang, v, figure=lambda lang: views.curves(
        lines, lang, xlabel=text("va_mps", lang), ylabel=text("phugoid_period_s", lang),
        caption=say("reality_slides.lanchester.caption", lang, **v)))
