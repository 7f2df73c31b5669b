"""The charts of the report's validity section (the model against OpenAP, JSBSim and the textbook),
each a function of its study's result.

As in :mod:`flightdyn.plotting.session1`: a chart reads ``study.data``, ``study.numbers``,
``study.subject`` (here the aircraft's short name) and the catalogue, computes nothing, and has the
signature of a study's plotter, ``(study, fig, lang, ax=None)``.
"""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import locale, message, text
from flightdyn.plotting.style import axes, label_axes


def real_limits_chart(study, fig, lang: str, ax=None):
    """v1: the model's trim statuses over altitude x Mach, the real envelope's speed boundary, and the seed
    grid's points inside (o) and outside (X) it (``numbers.map``)."""
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    from flightdyn.core.palette import status_colours
    from flightdyn.core.status import Status
    from flightdyn.envelope import STATUS_CODES

    m = study.numbers.map
    a = axes(fig)
    cmap = ListedColormap(status_colours())
    codes, alt = m["status_code"], m["altitude_m"]
    a.pcolormesh(m["mach"], alt, codes, cmap=cmap, norm=BoundaryNorm(np.arange(-0.5, 5.5), cmap.N), shading="nearest",
                 rasterized=True)
    a.plot(m["real_max_mach"], alt, "k-", lw=2.5, label=message("labels.real_limit_vmo_mmo", lang, vmo_kt=m["vmo_kt"],
                                                                 mmo=m["mmo"]))
    hh, mm, inside = m["seed_altitude_m"], m["seed_mach"], m["seed_inside"]
    a.plot(mm[inside], hh[inside], "o", mfc="white", mec="k", ms=7, label=text("seed_grid_inside", lang))
    a.plot(mm[~inside], hh[~inside], "X", color="#e41a1c", mec="k", ms=9, label=text("seed_grid_outside_above_v_mo", lang))
    a.set_xlabel(text("mach", lang))
    a.set_ylabel(text("altitude_m", lang))
    a.set_title(message("labels.v1_title", lang, name=study.subject, ceiling_m=m["ceiling_m"]), fontsize=11)
    shown = {Status.OK: "status_ok", Status.THRUST_LIMITED: "thrust_limited", Status.NO_EQUILIBRIUM: "no_equilibrium"}
    statuses = [Patch(facecolor=cmap(code), edgecolor="0.3", label=text(shown[status], lang))
                for status, code in STATUS_CODES.items() if status in shown and (codes == code).any()]
    handles, _ = a.get_legend_handles_labels()
    a.legend(handles=statuses + handles, loc="lower left", fontsize=10)


def drag_chart(study, fig, lang: str, ax=None):
    """v2: drag in level flight against Mach, the course's model and OpenAP's clean polar, one colour per
    altitude, a band tinted with an altitude's colour where its curve leaves the real envelope, named in the
    legend (``numbers.curves``)."""
    a = axes(fig, ax=ax)
    curves = study.numbers.curves
    for k, h in enumerate(curves["altitude"]):
        c = f"C{k}"
        a.plot(curves["mach"], curves["drag_seed"][k] / 1000, "-", color=c,
               label=message("labels.seed_model_at", lang, altitude_m=h))
        a.plot(curves["mach"], curves["drag_openap"][k] / 1000, "--", color=c,
               label=message("labels.openap_clean_at", lang, altitude_m=h))
        out = ~curves["inside"][k]
        if out.any():
            a.axvspan(curves["mach"][out].min(), curves["mach"][out].max(), color=c, alpha=0.12,
                      label=message("labels.outside_envelope_at", lang, altitude_m=h))
    a.set_xlabel(text("mach", lang))
    a.set_ylabel(text("drag_in_level_flight_kn", lang))
    a.set_title(message("labels.v2_title", lang, name=study.subject, mass_t=curves["mass"] / 1000))
    a.legend()


def jsbsim_poles_chart(study, fig, lang: str, ax=None):
    """v3: the poles of the course's model and of JSBSim's, short period and phugoid side by side
    (``numbers.jsbsim_points``, ``numbers.model``)."""
    grid = axes(fig, 1, 2)
    points, model = study.numbers.jsbsim_points, study.numbers.model
    altitudes = sorted({p["altitude_m"] for p in points})
    for p in points:
        colour = f"C{altitudes.index(p['altitude_m'])}"
        entries = [(p["seed"], "s" if p["matched"] else "o",
                    text("seed", lang) + f", {locale(lang).shortest(p['altitude_m'])} m, "
                                         f"m_s {locale(lang).number(p['static_margin'], 2)}")]
        if not p["matched"]:
            entries.append((p["jsbsim"], "X", f"JSBSim {model}, {locale(lang).shortest(p['altitude_m'])} m, m_s "
                                              f"{locale(lang).number(p['jsbsim_static_margin'], 2)}"))
        for src, marker, label in entries:
            if src.get("sp_zeta") is None:
                continue
            for a, key in ((grid[0, 0], "sp"), (grid[0, 1], "ph")):
                z = src[f"{key}_zeta"]
                wn = src["sp_wn_radps"] if key == "sp" else 2 * np.pi / src["ph_period_s"] / np.sqrt(1 - z * z)
                a.plot(-z * wn, wn * np.sqrt(1 - z * z), marker, color=colour, ms=10, label=label)
    grid[0, 0].set_title(text("short_period", lang))
    grid[0, 1].set_title(text("phugoid_4_states", lang))
    for a in grid[0, :]:
        a.set_xlabel(text("real", lang))
        a.set_ylabel(text("imag", lang))
        a.legend(fontsize=9)
    fig.suptitle(message("labels.v3_title", lang, name=study.subject, model=model))


def approximations_chart(study, fig, lang: str, ax=None):
    """v4: the phugoid's period against the airspeed, exact (A4, A5) and by Lanchester's formula, plain
    and with the density gradient (``numbers.points``, ``numbers.lanchester_curve``)."""
    a = axes(fig, ax=ax)
    pts, curve = study.numbers.points, study.numbers.lanchester_curve
    a.plot(pts["va_mps"], pts["ph_period_a4_s"], "o", label=text("exact_a4", lang))
    a.plot(pts["va_mps"], pts["ph_period_a5_s"], "s", label=text("exact_a5_with_altitude", lang))
    a.plot(curve["va_mps"], curve["period_s"], "k-", label="Lanchester π√2 V/g")
    a.plot(pts["va_mps"], pts["lanchester_density_s"], "k+", ms=9, label=text("lanchester_with_the_density_gradient", lang))
    label_axes(a, text("va_mps", lang), text("phugoid_period_s", lang), message("labels.v4_title", lang, name=study.subject))
