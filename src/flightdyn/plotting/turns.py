"""Charts of the level turn: where each rule of thumb holds (:mod:`flightdyn.turns.error_map`) and
the steepest turn of an aircraft (:mod:`flightdyn.turns.performance`), in the house style
(:mod:`flightdyn.plotting.style`: its 16:9 size, its line colours; the error classes in the
colour-blind-safe colours of :mod:`flightdyn.core.palette`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure

from flightdyn.core.constants import G0, NAUTICAL_MILE
from flightdyn.core.errors import InputError
from flightdyn.core.palette import LEVEL_COLOURS, NEUTRAL_GREY
from flightdyn.i18n import locale, message, text, translate
from flightdyn.model.aircraft import Aircraft
from flightdyn.plotting.style import COLORS
from flightdyn.turns.error_map import rule_error_map, rule_points
from flightdyn.turns.performance import turn_limits_grid
from flightdyn.turns.rules import RULES

#: Classes of |relative error| of the error map, %: within 5, within 10, beyond.
ERROR_CLASSES_PERCENT = (0.0, 5.0, 10.0, 15.0)


def _figure() -> Figure:
    """A figure of the house size on an Agg canvas (no display needed)."""
    from flightdyn.plotting.style import new_figure

    fig = new_figure()
    FigureCanvasAgg(fig)
    return fig


def plot_rule_error_map(error_map=None, *, rules=None, lang: str = "en") -> Figure:
    """Chart of where each rule of thumb stays within 5 % and 10 % over TAS x bank.

    One panel per rule, TAS (kt) across, bank (°) up: blue within 5 %, yellow within 10 %,
    vermillion beyond (colour-blind safe, :mod:`flightdyn.core.palette`). Rate-one rules are drawn
    along the rate-one bank curve, 27° rules along φ = 27°, on the grey of "no value".

    Parameters
    ----------
    error_map : xarray.Dataset, optional
        From :func:`~flightdyn.turns.error_map.rule_error_map`; computed with its defaults if omitted.
    rules : sequence of str, optional
        Keys of :data:`~flightdyn.turns.rules.RULES` to draw (default all).
    lang : str
        Language of the texts (the catalogue's), numbers by its :class:`~flightdyn.i18n.Locale`.

    Returns
    -------
    matplotlib.figure.Figure
        Drawn on an Agg canvas (no display needed).

    Raises
    ------
    InputError
        For a key that is not a rule.

    References
    ----------
    Seed 001 §2; issue 4, item 2.

    Examples
    --------
    >>> fig = plot_rule_error_map(rules=["radius_from_bank_84", "half_turn_27_deg_third"])
    >>> len(fig.axes) >= 2
    True
    """
    keys = list(RULES) if rules is None else list(rules)
    unknown = [k for k in keys if k not in RULES]
    if unknown:
        raise InputError(f"unknown rule(s) {', '.join(unknown)}; known rules: {', '.join(RULES)}")
    ds = rule_error_map() if error_map is None else error_map
    ncols = min(5, len(keys))
    nrows = -(-len(keys) // ncols)
    fig = _figure()
    cmap = ListedColormap([LEVEL_COLOURS[1], LEVEL_COLOURS[2], LEVEL_COLOURS[3]])
    norm = BoundaryNorm(ERROR_CLASSES_PERCENT, cmap.N)
    va_kt = ds["speed_kt"].values
    bank_deg = ds["bank_deg"].values
    mappable = None
    for i, key in enumerate(keys):
        ax = fig.add_subplot(nrows, ncols, i + 1)
        rule = RULES[key]
        err_pct = np.minimum(100.0 * np.abs(ds[key].values), 14.99)  # > 10 % is one colour
        if ds[key].ndim == 2:
            mappable = ax.pcolormesh(va_kt, bank_deg, err_pct.T, cmap=cmap, norm=norm, shading="auto", rasterized=True)
            ax.contour(va_kt, bank_deg, err_pct.T, levels=[5.0, 10.0], colors="k", linewidths=0.6)
        else:
            ax.set_facecolor(NEUTRAL_GREY)
            mappable = ax.scatter(*rule_points(ds, key), c=err_pct, cmap=cmap, norm=norm, s=12)
        ax.set_xlim(va_kt.min(), va_kt.max())
        ax.set_ylim(bank_deg.min(), bank_deg.max())
        ax.set_title(f"{locale(lang).numerals_in(rule.formula)}  [{rule.unit}]\n{translate(str(rule.condition), lang)} · "
                     f"{rule.section}", fontsize=8)
        ax.set_xlabel(message("phrases.true_airspeed_v_kt", lang), fontsize=9)  # 20 small panels: labels at 9 pt
        ax.set_ylabel(message("phrases.bank", lang), fontsize=9)
        ax.tick_params(labelsize=8)
    loc = locale(lang)
    if mappable is not None:
        cbar = fig.colorbar(mappable, ax=fig.axes, ticks=[2.5, 7.5, 12.5], shrink=0.6)
        cbar.ax.set_yticklabels([f"≤ {loc.percent(0.05)}", f"{loc.number(5, 0)}–{loc.percent(0.10)}",
                                 f"> {loc.percent(0.10)}"])
        cbar.set_label(message("phrases.relative_error_of_the_rule", lang))
    fig.suptitle(f"{message('phrases.rules_of_thumb_of_the_level_turn_against', lang)} "
                 f"(g = {loc.shortest(ds.attrs.get('g_mps2', G0))} m/s²)")
    return fig


def plot_turn_performance(aircraft: Aircraft | str | None = None, *, grid=None, lang: str = "en",
                          **grid_options) -> Figure:
    """Turn-performance chart: limiting bank and minimum radius against Mach, one line per altitude.

    Solid lines: the limiting bank (and its radius); a filled circle where the thrust limits, a
    cross where the stall does, a square where the limit load factor does (the dashed line is what
    the model alone would allow there). Dotted lines: the stall bank.

    Parameters
    ----------
    aircraft : Aircraft or str, optional
        The aircraft, if ``grid`` is not given.
    grid : xarray.Dataset, optional
        From :func:`~flightdyn.turns.performance.turn_limits_grid`; computed from ``aircraft`` and
        ``grid_options`` if omitted.
    **grid_options
        ``altitudes``, ``machs``, ``static_margin``, ``mass_coeff``, ``bank_tolerance`` for
        :func:`~flightdyn.turns.performance.turn_limits_grid`.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels, drawn on an Agg canvas.

    Raises
    ------
    InputError
        If neither ``aircraft`` nor ``grid`` is given.

    References
    ----------
    Issue 4, item 5; SPEC decision 12.

    Examples
    --------
    >>> fig = plot_turn_performance(get_aircraft("A320"), altitudes=[10000.0], machs=[0.6, 0.7])
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['limiting bank φ (°)', 'minimum turn radius (NM)']
    """
    if grid is None:
        if aircraft is None:
            raise InputError("give an aircraft (e.g. 'A320') or a grid from turn_limits_grid")
        grid = turn_limits_grid(aircraft, **grid_options)
    fig = _figure()
    ax_bank = fig.add_subplot(1, 2, 1)
    ax_radius = fig.add_subplot(1, 2, 2)
    mach = grid["mach"].values
    for i, alt in enumerate(grid["altitude"].values):
        c = COLORS[i % len(COLORS)]
        row = grid.sel(altitude=alt)
        bank = np.rad2deg(row["max_bank"].values)
        radius = row["min_radius"].values / NAUTICAL_MILE
        limit = row["limited_by"].values.astype(str)
        ax_bank.plot(mach, bank, "-", color=c, label=f"h = {locale(lang).shortest(alt)} m")
        ax_bank.plot(mach, np.rad2deg(row["stall_bank"].values), ":", color=c)
        ax_radius.plot(mach, radius, "-", color=c, label=f"h = {locale(lang).shortest(alt)} m")
        if "model_max_bank" in row:
            model = np.rad2deg(row["model_max_bank"].values)
            ax_bank.plot(mach, np.where(limit == "load-factor", model, np.nan), "--", color=c, lw=1)
        for ax, y in ((ax_bank, bank), (ax_radius, radius)):
            thrust = limit == "thrust"
            load = limit == "load-factor"
            ax.plot(mach[thrust], y[thrust], "o", color=c, ms=4)
            ax.plot(mach[load], y[load], "s", color=c, ms=4)
            ax.plot(mach[~thrust & ~load], y[~thrust & ~load], "x", color=c, ms=5)
    def say(phrase):
        return message(f"phrases.{phrase}", lang)

    ax_bank.set_xlabel(say("mach_number_m"))
    ax_bank.set_ylabel(say("limiting_bank"))
    ax_radius.set_xlabel(say("mach_number_m"))
    ax_radius.set_ylabel(say("minimum_turn_radius_nm"))
    ax_bank.plot([], [], "ko", ms=4, label=say("thrust_limited_th_1"))
    ax_bank.plot([], [], "kx", ms=5, label=say("stall_limited_no_equilibrium"))
    ax_bank.plot([], [], "k:", label=say("stall_bank"))
    n_limit = float(grid.attrs.get("load_factor_limit", float("nan")))
    if np.isfinite(n_limit):
        ax_bank.plot([], [], "ks", ms=4, label=f"{say('limit_load_factor')} n = {locale(lang).shortest(n_limit)} (CS-25.337)")
        ax_bank.plot([], [], "k--", lw=1, label=say("the_model_alone"))
    ax_bank.legend(fontsize=8)
    ax_radius.legend(fontsize=8)
    for ax in (ax_bank, ax_radius):
        ax.grid(True, alpha=0.3)
    attrs = grid.attrs
    loc = locale(lang)
    fig.suptitle(loc.punctuate(
        f"{attrs.get('aircraft', '')}: {say('steepest_coordinated_level_turn')} "
        f"(m_s = {loc.shortest(attrs.get('static_margin', float('nan')))}, "
        f"k_m = {loc.shortest(attrs.get('mass_coeff', float('nan')))})"))
    return fig


# ---------------------------------------------------------------------------- the report's turn questions
# Each draws one study of :mod:`flightdyn.studies.turns` from its result alone (``study.data``,
# ``study.numbers``, ``study.heading``): the signature of a study's plotter, ``(study, fig, lang, ax)``.

def seed_tables_chart(study, fig, lang: str, ax=None):
    """t1: the seed's three tables (radius, rate, half turn) recomputed with g = 9.81, each cell written.

    ``study.data``: one row per table and speed (``table``, ``speed_kt``, one column per bank ``10°``…);
    ``study.numbers.tables``: each table's unit and printed decimals, in the order drawn.
    """
    from flightdyn.plotting.style import axes

    grid = axes(fig, 1, 3, ax=ax)
    titles = {"radius": "radius_nm", "rate": "rate_deg_min", "half-turn": "half_turn_s"}
    frame = study.data
    banks = [c for c in frame.columns if c.endswith("°")]
    for k, (kind, table) in enumerate(study.numbers.tables.items()):
        rows = frame[frame["table"] == f"{kind} ({table['unit']})"]
        values = rows[banks].to_numpy(dtype=float)
        a = grid[0, k]
        a.imshow(values, aspect="auto", cmap="Blues", origin="upper")
        for i in range(values.shape[0]):
            for j in range(values.shape[1]):
                v = values[i, j]
                a.text(j, i, locale(lang).number(v, table["decimals"]), ha="center", va="center", fontsize=10,
                       color="white" if v > np.median(values) * 1.3 else "black")
        a.set_xticks(range(len(banks)), [b[:-1] for b in banks])
        a.set_yticks(range(len(rows)), [locale(lang).shortest(v) for v in rows["speed_kt"]])
        a.set_xlabel(text("bank_deg", lang))
        a.set_title(text(titles[kind], lang))
        a.grid(False)
    grid[0, 0].set_ylabel(text("true_airspeed_kt", lang))
    fig.suptitle(f"{study.heading(lang)} (g = {locale(lang).number(G0, 2)} m/s²)")


def rule_error_chart(study, fig, lang: str, ax=None):
    """t2: :func:`plot_rule_error_map` of ``study.data``, the axis names once for the whole grid (at slide
    size they would collide panel by panel)."""
    chart = plot_rule_error_map(study.data, lang=lang)
    xlabel = ylabel = ""
    for a in chart.axes:
        if a.get_subplotspec() is None:
            continue
        xlabel, ylabel = a.get_xlabel() or xlabel, a.get_ylabel() or ylabel
        a.set_xlabel("")
        a.set_ylabel("")
        a.tick_params(labelsize=8)
    chart.supxlabel(xlabel, fontsize=13)
    chart.supylabel(ylabel, fontsize=13)
    return chart


def turn_limits_chart(study, fig, lang: str, ax=None):
    """t3: :func:`plot_turn_performance` of the aircraft's turn-limits grid (``study.data``)."""
    return plot_turn_performance(grid=study.data, lang=lang)


def rate_one_chart(study, fig, lang: str, ax=None):
    """t4: bank and radius at rate one against the speed: exact, the rule of thumb and the seed's table
    (``study.data``: ``speed_kt``, ``bank_*_deg``, ``radius_*_nm``)."""
    from flightdyn.plotting.style import axes

    grid = axes(fig, 1, 2, ax=ax)
    d = study.data
    v = d["speed_kt"].to_numpy(dtype=float)
    for a, quantity, label in ((grid[0, 0], "bank_{}_deg", text("bank_deg", lang)),
                               (grid[0, 1], "radius_{}_nm", text("radius_r_nm", lang))):
        a.plot(v, d[quantity.format("exact")].to_numpy(dtype=float), "-", label=text("exact", lang))
        a.plot(v, d[quantity.format("rule")].to_numpy(dtype=float), "--", label=text("rule_of_thumb", lang))
        a.plot(v, d[quantity.format("seed")], "o", label=text("seed_s_table", lang))
        a.set_xlabel(text("true_airspeed_kt", lang))
        a.set_ylabel(label)
        a.legend(loc="upper left")
    fig.suptitle(f"{study.heading(lang)} (g = {locale(lang).number(G0, 2)} m/s²)")


def worked_examples_chart(study, fig, lang: str, ax=None):
    """t5: the seed's value and the rule of thumb against the exact one, in % of it, per worked example
    (``study.data``: ``example``, ``seed``, ``rule``, ``exact``)."""
    from flightdyn.plotting.style import axes

    a = axes(fig, ax=ax)
    frame = study.data
    y = np.arange(len(frame))

    def relative(column):
        return 100 * (frame[column] / frame["exact"] - 1)

    a.barh(y - 0.2, relative("seed"), height=0.4, label=text("seed_s_value", lang))
    a.barh(y + 0.2, relative("rule"), height=0.4, label=text("rule_of_thumb", lang))
    a.axvline(0, color="0.3", lw=1)
    labels = [locale(lang).punctuate(e.replace("rate one", text("rate_one", lang)).replace("bank", text("bank", lang))
                                     .replace("radius", text("radius", lang)).replace("half turn", text("half_turn", lang)))
              for e in frame["example"]]
    a.set_yticks(y, labels)
    a.invert_yaxis()
    a.set_xlabel(text("difference_from_the_exact_value", lang))
    fig.legend(*a.get_legend_handles_labels(), loc="outside lower center", ncol=2)
    fig.suptitle(study.heading(lang))
