"""The decks' views of counts, modes and comparisons: the figures of the argument slides that the report
draws as tables (issue 26: each argument slide has one figure that proves its title).

Every view takes what it draws and the words it writes, already said by the slide (labels, the
caption that states the title's numbers, the value written on each bar, in the language's locale),
so that a number on a slide, in its notes and on its figure is one value with one rounding. A view
computes nothing but the geometry; it draws on :func:`flightdyn.plotting.style.slide_figure`, one panel,
its legend off the data, its caption above the panel.
"""

from __future__ import annotations

import numpy as np

from flightdyn.plotting.slides import finish, legend_below
from flightdyn.plotting.style import COLORS, SLIDE_FONT_PT, localize_log_axis, slide_figure

#: How many characters of 18 pt the x axis of a deck's figure holds side by side (7.6 inches, spaced names).
NAMES_ACROSS_CHARS = 44

__all__ = ["bars", "envelope_map", "mode_map", "pole_pairs", "stacked_bars", "curves", "polars", "scatter_names"]


def bars(names, series: dict, lang: str, *, ylabel: str, values: dict | None = None, caption: str | None = None,
         reference: float | None = None, zoom: bool = False, colours=None):
    """Grouped vertical bars: one group per name, one bar per entry of ``series`` ({label: heights}), each bar's
    written value above it (``values``: {label: texts}), a dashed line at ``reference`` (a ratio of 1) and,
    with ``zoom``, dots on a y range around the values (small differences between large values)."""
    fig, ax = slide_figure()
    x = np.arange(len(names))
    width = 0.8 / max(1, len(series))
    top = max(np.nanmax(v) for v in series.values())
    low = min(np.nanmin(v) for v in series.values())
    for j, (label, heights) in enumerate(series.items()):
        colour, at = (colours or COLORS)[j], x + (j - (len(series) - 1) / 2) * width
        if zoom:  # a y range that does not start at 0: dots, not bars, whose lengths would mislead
            ax.plot(at, heights, "o", ms=16, color=colour, label=label)
        else:
            ax.bar(at, heights, width, color=colour, label=label)
        for xi, height, written in zip(at, heights, (values or {}).get(label, ())):
            ax.annotate(written, (xi, height), xytext=(0, 12 if zoom else 4), textcoords="offset points", ha="center",
                        va="bottom", fontsize=SLIDE_FONT_PT)
    if reference is not None:
        ax.axhline(reference, color="0.25", ls="--", lw=1.5)
    if zoom:
        span = max(top - low, 0.05 * top)
        ax.set_ylim(low - 0.6 * span, top + 0.5 * span)
    else:
        ax.set_ylim(0, 1.2 * top)
    ax.set_xticks(x, names)
    if len(names) * max(map(len, names)) > NAMES_ACROSS_CHARS:  # names that do not fit across: on two lines
        ax.set_xticks(x, [n.replace("-", "-\n", 1) if "-" in n else n for n in names])
    ax.grid(axis="x", visible=False)
    finish(fig, ax, lang, "", ylabel, legend=False, numeric_x=False, caption=caption)
    if len(series) > 1:
        legend_below(fig, ncol=len(series))
    return fig


def stacked_bars(names, segments, lang: str, *, xlabel: str, notes=(), caption: str | None = None):
    """Horizontal stacked bars, the first name on top: ``segments`` is ((label, counts, colour), …), one count
    per name; ``notes`` the text written at the end of each bar (the title's count)."""
    fig, ax = slide_figure()
    y = np.arange(len(names))[::-1]
    left = np.zeros(len(names))
    for label, counts, colour in segments:
        counts = np.asarray(counts, dtype=float)
        ax.barh(y, counts, left=left, color=colour, label=label, height=0.65)
        left = left + counts
    for yi, end, note in zip(y, left, notes):
        ax.annotate(note, (end, yi), xytext=(6, 0), textcoords="offset points", va="center", fontsize=SLIDE_FONT_PT)
    ax.set_xlim(0, (1.15 + 0.05 * max(map(len, notes), default=0)) * left.max())  # room for the notes
    # the axis itself ends at the largest bar: no tick beyond the points counted (the room is the notes')
    from matplotlib.ticker import FixedLocator, MaxNLocator

    ticks = [t for t in MaxNLocator(5, integer=True, steps=[1, 2, 5, 10]).tick_values(0, left.max()) if 0 <= t <= left.max()]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.spines["bottom"].set_bounds(0, left.max())
    ax.set_yticks(y, names)
    ax.grid(axis="y", visible=False)
    finish(fig, ax, lang, xlabel, "", legend=False, numeric_x=True, caption=caption)
    legend_below(fig)
    return fig


def mode_map(zeta, wn, chosen, lang: str, *, labels, notes, xlabel: str, ylabel: str, caption: str | None = None):
    """Damping ratio against natural frequency (log) of two modes over a grid (``zeta``, ``wn``: one array per
    mode), the chosen point's modes marked and named (``chosen``: ((ζ, ω_n), …), ``notes``: their periods)."""
    fig, ax = slide_figure()
    for j, (z, w, label) in enumerate(zip(zeta, wn, labels)):
        keep = np.isfinite(z) & np.isfinite(w)
        ax.plot(z[keep], w[keep], "o", ms=7, color=COLORS[j], alpha=0.35, label=label)
    for j, ((z, w), note) in enumerate(zip(chosen, notes)):
        ax.plot([z], [w], "*", ms=22, color=COLORS[j], mec="k")
        ax.annotate(note, (z, w), xytext=(14, -6), textcoords="offset points", fontsize=SLIDE_FONT_PT, va="top",
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.6", alpha=0.9))
    ax.set_yscale("log")  # its ticks written by the locale (0,01 ; 0,1 ; 1 ; 10), not in mathtext powers
    localize_log_axis(ax.yaxis, lang)
    ax.axvline(0.0, color="0.3", lw=1.2)
    ax.set_xlim(min(-0.05, ax.get_xlim()[0]), ax.get_xlim()[1] * 1.5)
    finish(fig, ax, lang, xlabel, ylabel, legend=False, caption=caption)
    legend_below(fig)
    return fig


def pole_pairs(points, lang: str, *, labels, xlabel: str, ylabel: str, caption: str | None = None):
    """Damping ratio against natural frequency of one mode, two sources per point (``points``: ((name,
    (ζ, ω_n) of the first source, (ζ, ω_n) of the second), …)), an arrow from the first to the second, each pair
    named; ``labels``: the two sources' names (filled and open markers)."""
    from matplotlib.lines import Line2D

    fig, ax = slide_figure()
    for j, (name, first, second) in enumerate(points):
        ax.plot([first[0]], [first[1]], "o", ms=14, color=COLORS[j])
        ax.plot([second[0]], [second[1]], "s", ms=14, color=COLORS[j], mfc="white", mew=3)
        ax.annotate("", second, xytext=first, arrowprops=dict(arrowstyle="->", color=COLORS[j], lw=2))
        ax.annotate(name, first, xytext=(12, 8), textcoords="offset points", color=COLORS[j], fontsize=SLIDE_FONT_PT)
    ax.set_xlim(0, 1.6 * ax.get_xlim()[1])
    top = 1.3 * ax.get_ylim()[1]
    ax.set_ylim(-0.06 * top, top)  # a little below 0: the two axes' zero labels do not meet in the corner
    handles = [Line2D([], [], ls="", marker="o", ms=14, color="0.3", label=labels[0]),
               Line2D([], [], ls="", marker="s", ms=14, color="0.3", mfc="white", mew=3, label=labels[1])]
    finish(fig, ax, lang, xlabel, ylabel, legend=False, caption=caption)
    legend_below(fig, handles=handles)
    return fig


def curves(lines, lang: str, *, xlabel: str, ylabel: str, caption: str | None = None, bands=(), marks=(), levels=()):
    """Line curves: ``lines`` is ((x, y, label, colour, style), …); ``bands`` ((x0, x1, colour), …) tint the
    x ranges named in the slide's notes (e.g. beyond V_MO); ``marks``: x values drawn as a dotted line (the
    slide's flight point); ``levels``: ((y, label), …) drawn as dashed limits (a stabiliser's stop)."""
    fig, ax = slide_figure()
    for y, label in levels:
        ax.axhline(y, color="#D55E00", ls="--", lw=2.5, label=label)
    for x0, x1, colour in bands:
        ax.axvspan(x0, x1, color=colour, alpha=0.1)
    for x in marks:
        ax.axvline(x, color="0.35", ls=":", lw=2)
    for x, y, label, colour, style in lines:
        ax.plot(x, y, style, color=colour, label=label)
    return finish(fig, ax, lang, xlabel, ylabel, caption=caption)


def polars(parabolas, lang: str, *, xlabel: str, ylabel: str, caption: str | None = None):
    """Parabolic polars C_D = C_D0 + k C_L² and their tangents from the origin (maximum L/D):
    ``parabolas`` is ((C_D0, k, label), …)."""
    fig, ax = slide_figure()
    cl = np.linspace(0.0, 1.2, 121)
    for j, (cd0, k, label) in enumerate(parabolas):
        ax.plot(cd0 + k * cl**2, cl, color=COLORS[j], label=label)
        cl_best = np.sqrt(cd0 / k)
        ax.plot([0.0, 2 * cd0 * 1.4], [0.0, cl_best * 1.4], ":", color=COLORS[j], lw=2)
        ax.plot([2 * cd0], [cl_best], "o", color=COLORS[j], ms=11)
    ax.set_xlim(0, None)
    ax.set_ylim(-0.08, 1.5)  # a little below 0: the two axes' zero labels do not meet in the corner
    return finish(fig, ax, lang, xlabel, ylabel, caption=caption)


def scatter_names(x, y, names, lang: str, *, xlabel: str, ylabel: str, caption: str | None = None):
    """One point per aircraft, named beside it (two quantities of the fleet against each other)."""
    fig, ax = slide_figure()
    for j, (xi, yi) in enumerate(zip(x, y)):
        ax.plot([xi], [yi], "o", ms=14, color=COLORS[j % len(COLORS)])
    dx, dy = np.ptp(x) or 0.1 * max(x), np.ptp(y) or 0.1 * max(y)
    ax.set_xlim(min(x) - 0.3 * dx, max(x) + 0.45 * dx)
    ax.set_ylim(min(y) - 0.25 * dy, max(y) + 0.3 * dy)
    finish(fig, ax, lang, xlabel, ylabel, legend=False, caption=caption)
    _name_points(ax, x, y, names)
    return fig


#: Where a point's name may go, in the order tried (offset points: right above, right below, left above, left below).
NAME_OFFSETS = ((10, 6), (10, -26), (-10, 6), (-10, -26))


def _name_points(ax, x, y, names) -> None:
    """Each point's name beside it, on the first side where it overlaps no name already written."""
    from flightdyn.plotting.style import drawn

    renderer, placed = drawn(ax.figure), []
    for xi, yi, name in zip(x, y, names):
        for dx, dy in NAME_OFFSETS:
            label = ax.annotate(name, (xi, yi), xytext=(dx, dy), textcoords="offset points", fontsize=SLIDE_FONT_PT,
                                ha="left" if dx > 0 else "right")
            box = label.get_window_extent(renderer)
            if not any(box.overlaps(other) for other in placed):
                break
            label.remove()
        else:
            label = ax.annotate(name, (xi, yi), xytext=NAME_OFFSETS[0], textcoords="offset points", fontsize=SLIDE_FONT_PT)
        placed.append(label.get_window_extent(renderer))


def envelope_map(m: dict, lang: str, *, labels: dict, xlabel: str, ylabel: str, caption: str | None = None):
    """The trim statuses over altitude x Mach, the real envelope's speed boundary and the seed grid's points
    inside (o) and outside (X) it (the validity study's ``numbers.map``); ``labels``: the legend's words by
    ``"limit"``, ``"inside"``, ``"outside"`` and status code."""
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    from flightdyn.core.palette import status_colours

    fig, ax = slide_figure()
    cmap = ListedColormap(status_colours())
    codes, alt = np.asarray(m["status_code"]), np.asarray(m["altitude_m"])
    ax.pcolormesh(m["mach"], alt, codes, cmap=cmap, norm=BoundaryNorm(np.arange(-0.5, 5.5), cmap.N), shading="nearest",
                  rasterized=True)
    ax.plot(m["real_max_mach"], alt, "k-", lw=3.5)
    hh, mm, inside = (np.asarray(m[k]) for k in ("seed_altitude_m", "seed_mach", "seed_inside"))
    ax.plot(mm[inside], hh[inside], "o", mfc="white", mec="k", ms=9)
    ax.plot(mm[~inside], hh[~inside], "X", color="#e41a1c", mec="k", ms=13)
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color="k", lw=3.5, label=labels["limit"]),
               Line2D([], [], ls="", marker="o", mfc="white", mec="k", ms=9, label=labels["inside"]),
               Line2D([], [], ls="", marker="X", color="#e41a1c", mec="k", ms=13, label=labels["outside"])]
    handles += [Patch(facecolor=cmap(code), edgecolor="0.3", label=label) for code, label in labels["statuses"].items()
                if (codes == code).any()]
    finish(fig, ax, lang, xlabel, ylabel, legend=False, caption=caption)
    legend_below(fig, handles=handles)
    return fig
