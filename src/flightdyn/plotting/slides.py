"""The decks' figures, drawn from the studies' results at the size they take on the slide.

A quantity the report draws in one panel is drawn by the report's own chart (:mod:`flightdyn.plotting.session1`
…) at slide size; the others here are the decks' own views (one loading of a grid, one state of a response,
one bar per aircraft).

Each figure comes from :func:`flightdyn.plotting.style.slide_figure`: 7.6 x 5.45 inches, the size of its
picture on a 13.33 x 7.5 inch (16:9) slide, so a font of 18 pt in the figure is 18 pt on the slide at
full screen. One panel per figure, few curves, short legends: the slide's title says what to see.
"""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import message, locale, text
from flightdyn.plotting.style import COLORS
from flightdyn.plotting.style import SLIDE_DPI, SLIDE_FONT_PT, slide_figure

__all__ = ["finish", "legend_below", "lift", "phasors", "pitch_moment", "png_bytes", "polar", "response", "short_period_eigenvalues",
           "thrust_needed", "trim_dphr", "trimmed_lift"]


#: The longest line of a figure's caption (characters of 18 pt across the slide's 7.6 inch picture).
CAPTION_CHARS = 52


def finish(fig, ax, lang: str, xlabel: str, ylabel: str, legend: bool = True, loc: str = "best", numeric_x: bool = True,
           caption: str | None = None):
    """Name the axes at 18 pt, write the tick labels by the locale, place the legend off the data and write
    ``caption`` above the panel, from the figure's left edge: the numbers the slide's title states, as the figure
    shows them (issue 26)."""
    if caption:
        import textwrap

        fig.suptitle(textwrap.fill(caption, CAPTION_CHARS), x=0.01, ha="left", fontsize=SLIDE_FONT_PT)
    ax.set_xlabel(xlabel, fontsize=SLIDE_FONT_PT)
    ax.set_ylabel(ylabel, fontsize=SLIDE_FONT_PT)
    ax.tick_params(labelsize=SLIDE_FONT_PT)
    from flightdyn.plotting.style import legend_off_data, locale_formatter

    for axis in (ax.xaxis, ax.yaxis) if numeric_x else (ax.yaxis,):  # tick labels written by the locale
        if axis.get_scale() == "linear":
            axis.set_major_formatter(locale_formatter(axis.get_major_formatter(), lang))
    if legend:  # where it covers no data point, ``loc`` first (issue 26, item 2)
        legend_off_data(ax, fontsize=SLIDE_FONT_PT) if loc == "best" else _legend_at(ax, loc)
    return fig


def legend_below(fig, *, handles=None, ncol: int | None = None):
    """The figure's legend under its panel, centred on the figure (outside the data: bars, maps, many entries), in
    ``ncol`` columns, by default two unless a label is too long for half the figure's width."""
    from flightdyn.plotting.style import LEGEND_COLUMN_CHARS

    ax = fig.axes[0]
    handles = handles if handles is not None else ax.get_legend_handles_labels()[0]
    if ncol is None:
        ncol = 2 if max(len(h.get_label()) for h in handles) <= LEGEND_COLUMN_CHARS else 1
    return fig.legend(handles=handles, loc="outside lower center", ncol=ncol, fontsize=SLIDE_FONT_PT, frameon=False)


def _legend_at(ax, loc: str):
    """The legend at ``loc`` if it covers no data point there, else wherever it covers none."""
    from flightdyn.plotting.style import drawn, legend_off_data, points_under

    legend = ax.legend(fontsize=SLIDE_FONT_PT, loc=loc)
    if points_under(ax, legend.get_window_extent(drawn(ax.figure))):
        legend = legend_off_data(ax, fontsize=SLIDE_FONT_PT)
    return legend


def png_bytes(fig) -> bytes:
    """The figure as PNG (deterministic: no software or date metadata)."""
    import io
    import warnings

    from flightdyn.plotting.style import quiet_glyphs

    buf = io.BytesIO()
    with warnings.catch_warnings():
        quiet_glyphs()  # no missing-glyph warning reaches the user (issue 22, item 13)
        fig.savefig(buf, format="png", dpi=SLIDE_DPI, metadata={"Software": None})
    return buf.getvalue()


def _label(name: str, lang: str) -> str:
    return text(name, lang)


def _report_chart(chart, study, lang: str, loc: str, *, positive_y: bool = False, xlabel=None, ylabel=None, caption=None):
    """The report's ``chart`` of ``study`` drawn at slide size in the decks' style: one figure per quantity
    for the report and the slides, the title left to the slide (it states what to see); ``xlabel``, ``ylabel``:
    the symbol alone where the report's words would not fit the slide's 18 pt along the axis."""
    from matplotlib import rc_context

    from flightdyn.plotting.style import SLIDE_RC

    fig, ax = slide_figure()
    with rc_context(SLIDE_RC):  # lines, markers and texts take the decks' sizes as they are drawn
        chart(study, fig, lang, ax)
    ax.set_title("")
    if positive_y:  # the slide shows the branch it speaks of, with room above it for the legend
        top = 1.65 * ax.get_ylim()[1]
        ax.set_ylim(-0.06 * top, top)  # a little below 0: the two axes' zero labels do not meet in the corner
    if fig.get_suptitle():
        fig.suptitle("")
    return finish(fig, ax, lang, xlabel or ax.get_xlabel(), ylabel or ax.get_ylabel(), loc=loc, caption=caption)


def lift(study, lang: str, caption: str | None = None, linear_label: str | None = None):
    """C_L(α) for the two PHR deflections of session 1 Q2, stall marked (the report's chart), and the end of the
    range where it is linear (``numbers.linear_lift_alpha_deg``, labelled ``linear_label``)."""
    from matplotlib import rc_context

    from flightdyn.plotting.session1 import lift_chart
    from flightdyn.plotting.style import SLIDE_RC

    def chart(study, fig, lang, ax):
        lift_chart(study, fig, lang, ax)
        if linear_label:
            with rc_context(SLIDE_RC):
                ax.axvline(study.numbers.linear_lift_alpha_deg, color=COLORS[2], ls=":", lw=3, label=linear_label)

    return _report_chart(chart, study, lang, "upper left", caption=caption, ylabel="C_L (−)")


def pitch_moment(study, lang: str, caption: str | None = None):
    """C_m(α) at δ_PHR = 0 for the static margins of session 1 Q3 (the report's chart)."""
    from flightdyn.plotting.session1 import pitch_moment_chart

    return _report_chart(pitch_moment_chart, study, lang, "lower left", ylabel="C_m (−)", caption=caption)


def trim_dphr(study, lang: str):
    """δ_PHRe(α_e) at the nominal tail volume for the static margins of session 1 Q4 (the report's chart,
    its nominal panel)."""
    import dataclasses

    from flightdyn.plotting.session1 import trim_dphr_chart

    nominal = dataclasses.replace(study, data=study.data.sel(tail_volume_scale=[1.0]))
    return _report_chart(trim_dphr_chart, nominal, lang, "lower left", ylabel="δ_PHRe (deg)")


def trimmed_lift(study, lang: str, caption: str | None = None):
    """C_Le(α_e) for the static margins of session 1 Q5, maxima marked (the report's chart)."""
    from flightdyn.plotting.session1 import trimmed_lift_chart

    return _report_chart(trimmed_lift_chart, study, lang, "upper left", ylabel="C_Le (−)", caption=caption)


def polar(study, lang: str, caption: str | None = None):
    """Trimmed polars of session 1 Q6 with the maximum-L/D tangents (the report's chart)."""
    from flightdyn.plotting.session1 import trimmed_polar_chart

    return _report_chart(trimmed_polar_chart, study, lang, "upper right", positive_y=True, xlabel="C_De (−)",
                         ylabel="C_Le (−)", caption=caption)


def thrust_needed(study, lang: str, point: dict):
    """Thrust needed and available vs Mach (session 2 Q1) at the point's m_s and k_m."""
    fig, ax = slide_figure()
    d = study.data.sel(static_margin=point["static_margin"], mass_coeff=point["mass_coeff"])
    for j, alt in enumerate(d.altitude.values):
        sel = d.sel(altitude=alt)
        h = locale(lang).unit(alt, 0, "m")
        ax.plot(sel.mach, sel.thrust_needed / 1e3, color=COLORS[j], label=message("labels.needed_at", lang, altitude=h))
        ax.plot(sel.mach, sel.max_thrust / 1e3, "--", color=COLORS[j], lw=2.2, label=message("labels.maximum_at", lang, altitude=h))
    return finish(fig, ax, lang, _label("mach", lang), _label("thrust_kn", lang), loc="upper left")


def short_period_eigenvalues(study, lang: str, caption: str | None = None):
    """Short-period eigenvalues of A4 on the seed grid (session 2 Q5), one colour per static margin."""
    fig, ax = slide_figure()
    d = study.data
    for j, ms in enumerate(d.static_margin.values):
        lam = d.sp_eigenvalue.sel(static_margin=ms).values.ravel()
        lam = lam[np.isfinite(lam)]
        lam = np.concatenate([lam, np.conj(lam)])
        ax.plot(lam.real, lam.imag, "o", ms=8, color=COLORS[j], alpha=0.8,
                label=f"m_s = {locale(lang).shortest(ms)}")
    ax.axvline(0.0, color="0.3", lw=1.2)
    top = 1.12 * max(abs(v) for v in ax.get_ylim())  # symmetric, a margin above the lowest tick: the corner stays clear
    ax.set_ylim(-top, top)
    return finish(fig, ax, lang, _label("real", lang), _label("imag", lang), loc="center left", caption=caption)


def response(runs, lang: str, *, variable: str, labels: tuple[str, ...], deviation: bool = False, caption=None):
    """Time responses ``runs`` (xarray Datasets with ``time``) of one state, degrees for angles."""
    fig, ax = slide_figure()
    scale = 1.0 if variable == "V_a" else 180.0 / np.pi
    for j, (run, label) in enumerate(zip(runs, labels)):
        ax.plot(run.time, run[variable].values * scale, ("-", "--", ":")[j % 3], color=COLORS[j], label=label)
    name = {"V_a": "va_mps", "alpha": "alpha_deg", "theta": "theta_deg", "q": "q_degps"}[variable]
    ylabel = ("Δ " if deviation else "") + _label(name, lang)
    return finish(fig, ax, lang, _label("time_s", lang), ylabel, loc="upper right", caption=caption)




def phasors(study, lang: str, caption: str | None = None):
    """The phasors of the phugoid and the short period of A4 (session 3 Q4, the report's panels) side by side at
    slide size, each titled by its mode, one legend of the states under both (the same colours); the periods go in
    ``caption``."""
    from matplotlib import rc_context

    from flightdyn.plotting.session3 import PHASOR_STATES, phasor_panel
    from flightdyn.plotting.style import SLIDE_RC, SLIDE_SIZE, locale_formatter, new_figure

    shapes = study.numbers.shapes
    with rc_context(SLIDE_RC):
        fig = new_figure(size=SLIDE_SIZE, dpi=SLIDE_DPI)
        panels = fig.subplots(1, 2)
        for k, (ax, mode) in enumerate(zip(panels, ("phugoid", "short_period"))):
            phasor_panel(ax, shapes[mode]["states"], lang, arrow_lw=4.0, values=False)
            ax.set_title(text(mode, lang), fontsize=SLIDE_FONT_PT)
            ax.set_xticks([-1.0, 0.0, 1.0])
            ax.set_yticks([-1.0, 0.0, 1.0])
            for axis in (ax.xaxis, ax.yaxis):
                axis.set_major_formatter(locale_formatter(axis.get_major_formatter(), lang))
            ax.tick_params(labelsize=SLIDE_FONT_PT)
            ax.set_xlabel(_label("phasor_re", lang), fontsize=SLIDE_FONT_PT)
            ax.set_ylabel(_label("phasor_im", lang) if k == 0 else "", fontsize=SLIDE_FONT_PT)
        legend_below(fig, ncol=len(PHASOR_STATES))
    if caption:
        import textwrap

        fig.suptitle(textwrap.fill(caption, CAPTION_CHARS), x=0.01, ha="left", fontsize=SLIDE_FONT_PT)
    return fig
