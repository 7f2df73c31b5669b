"""The charts of session 1 (seed 000 §6, the aircraft model), each a function of its study's result.

A chart reads ``study.data`` (the curves), ``study.numbers`` (the points it marks), ``study.subject``
(the aircraft's full name) and ``study.heading(lang)``; it computes nothing. Its signature is the one
of a study's plotter, ``(study, fig, lang, ax=None)``: it draws into ``fig``, or into ``ax`` alone.
"""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import locale, text
from flightdyn.plotting.style import axes, label_axes, literal


def _title(study, lang: str, extra: str = "") -> str:
    return f"{literal(study.subject)} — {study.heading(lang)}{extra}"


def max_thrust_chart(study, fig, lang: str, ax=None):
    """Q1: F_max against the Mach number, one line per altitude (``data.max_thrust``, N)."""
    a = axes(fig, ax=ax)
    data = study.data
    for alt in data.altitude.values:
        a.plot(data.mach, data.max_thrust.sel(altitude=alt) / 1e3, label=f"h = {locale(lang).number(alt, 0)} m")
    label_axes(a, text("mach", lang), text("max_thrust_kn", lang), _title(study, lang))


def lift_chart(study, fig, lang: str, ax=None):
    """Q2: C_L(α) for each PHR deflection (``data.cl``), the stall marked (``numbers``)."""
    a = axes(fig, ax=ax)
    data, numbers = study.data, study.numbers
    stall_deg = numbers.stall_alpha_deg
    alpha_deg = np.rad2deg(data.alpha.values)
    for i, dphr_deg in enumerate(np.rad2deg(data.dphr.values)):
        a.plot(alpha_deg, data.cl.values[i], label=f"δ_PHR = {locale(lang).shortest(dphr_deg)}°")
        a.plot(stall_deg, numbers.cl_max[f"{dphr_deg:g}deg"], "o", color=a.lines[-1].get_color())
    a.axvline(stall_deg, ls="--", color="0.4", lw=1.2, label=f"{text('stall', lang)} α = {locale(lang).angle(stall_deg)}")
    label_axes(a, text("alpha_deg", lang), text("cl", lang), _title(study, lang))


def pitch_moment_chart(study, fig, lang: str, ax=None):
    """Q3: C_m(α) at δ_PHR = 0, one line per static margin (``data.cm``)."""
    a = axes(fig, ax=ax)
    data = study.data
    for i, m in enumerate(data.static_margin.values):
        a.plot(np.rad2deg(data.alpha.values), data.cm.values[i], label=f"m_s = {locale(lang).shortest(m)}")
    a.axhline(0.0, color="0.3", lw=1)
    label_axes(a, text("alpha_deg", lang), text("cm", lang), _title(study, lang, " (δ_PHR = 0)"))


def trim_dphr_chart(study, fig, lang: str, ax=None):
    """Q4: δ_PHRe(α_e), one panel per tail volume, one line per static margin (``data.dphr``)."""
    data = study.data
    vt = data.tail_volume_scale.values
    grid = axes(fig, 1, len(vt), ax=ax, sharey=True) if ax is None else axes(fig, 1, len(vt), ax=ax)
    grid = np.asarray(grid, dtype=object).reshape(1, -1)  # one tail volume: one panel, still grid[0, 0]
    alpha_deg = np.rad2deg(data.alpha.values)
    for k, v in enumerate(vt):
        a = grid[0, k]
        for j, m in enumerate(data.static_margin.values):
            a.plot(alpha_deg, np.rad2deg(data.dphr.values[k, j]), label=f"m_s = {locale(lang).shortest(m)}")
        a.set_title(f"{text('tail_volume', lang)} {locale(lang).shortest(v)} V_t")
        a.set_xlabel(text("alpha_e_deg", lang))
    grid[0, 0].set_ylabel(text("dphre_deg", lang))
    grid[0, 0].legend()
    fig.suptitle(_title(study, lang))


def trimmed_lift_chart(study, fig, lang: str, ax=None):
    """Q5: C_Le(α_e), one line per static margin (``data.cle``), its maximum marked (``numbers``)."""
    a = axes(fig, ax=ax)
    data, numbers = study.data, study.numbers
    for i, m in enumerate(data.static_margin.values):
        a.plot(np.rad2deg(data.alpha.values), data.cle.values[i], label=f"m_s = {locale(lang).shortest(m)}")
        a.plot(numbers.alpha_cle_max_deg[f"{m:g}"], numbers.cle_max[f"{m:g}"], "o", color=a.lines[-1].get_color())
    label_axes(a, text("alpha_e_deg", lang), text("cle", lang), _title(study, lang))


def trimmed_polar_chart(study, fig, lang: str, ax=None):
    """Q6: the trimmed polar C_Le(C_De), one per static margin (``data``), the tangent from the origin
    at the maximum lift-to-drag ratio (``numbers``)."""
    a = axes(fig, ax=ax)
    data, numbers = study.data, study.numbers
    for i, best in enumerate(numbers.max_lift_to_drag):
        m, v, alpha = best["static_margin"], best["value"], best["alpha_rad"]
        a.plot(data.cde.values[i], data.cle.values[i], label=f"m_s = {locale(lang).shortest(m)}")
        c = numbers.cl_at_max_ld[f"{m:g}"]
        a.plot([0, c / v * 1.6], [0, 1.6 * c], ls=":", color=a.lines[-1].get_color(), lw=1.3)
        a.plot(c / v, c, "o", color=a.lines[-1].get_color(),
               label=f"{text('max_ld', lang)} {locale(lang).quantity('lift_to_drag', v)} (α_e = {locale(lang).angle(np.rad2deg(alpha))})")
    a.set_xlim(0, None)
    label_axes(a, text("cde", lang), text("cle", lang), _title(study, lang))


def pitch_rate_chart(study, fig, lang: str, ax=None):
    """Q7: the pitch rate q(t) of the wind-shear response (``data.q``, rad/s), 30 s marked."""
    a = axes(fig, ax=ax)
    a.plot(study.data.time, np.rad2deg(study.data["q"].values))
    a.axvline(30.0, color="0.4", ls="--", lw=1.2)
    label_axes(a, text("time_s", lang), text("q_degps", lang), _title(study, lang), legend=False)
