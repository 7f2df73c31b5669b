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
from flightdyn.model.aircraft import Aircraft
from flightdyn.plotting.style import COLORS, DPI, FIGSIZE
from flightdyn.turns.error_map import rule_error_map, rule_points
from flightdyn.turns.performance import turn_limits_grid
from flightdyn.turns.rules import RULES

#: Classes of |relative error| of the error map, %: within 5, within 10, beyond.
ERROR_CLASSES_PERCENT = (0.0, 5.0, 10.0, 15.0)


def _figure() -> Figure:
    """A figure of the house size on an Agg canvas (no display needed)."""
    fig = Figure(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def plot_rule_error_map(error_map=None, *, rules=None) -> Figure:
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
        ax.set_title(f"{rule.formula}  [{rule.unit}]\n{rule.condition} · {rule.section}", fontsize=8)
        ax.set_xlabel("true airspeed V (kt)")
        ax.set_ylabel("bank φ (°)")
        ax.tick_params(labelsize=8)
    if mappable is not None:
        cbar = fig.colorbar(mappable, ax=fig.axes, ticks=[2.5, 7.5, 12.5], shrink=0.6)
        cbar.ax.set_yticklabels(["≤ 5 %", "5–10 %", "> 10 %"])
        cbar.set_label("|relative error| of the rule (%)")
    fig.suptitle(f"Rules of thumb of the level turn against the exact relations (g = {ds.attrs.get('g_mps2', G0):g} m/s²)")
    return fig


def plot_turn_performance(aircraft: Aircraft | str | None = None, *, grid=None, **grid_options) -> Figure:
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
        ax_bank.plot(mach, bank, "-", color=c, label=f"h = {alt:g} m")
        ax_bank.plot(mach, np.rad2deg(row["stall_bank"].values), ":", color=c)
        ax_radius.plot(mach, radius, "-", color=c, label=f"h = {alt:g} m")
        if "model_max_bank" in row:
            model = np.rad2deg(row["model_max_bank"].values)
            ax_bank.plot(mach, np.where(limit == "load-factor", model, np.nan), "--", color=c, lw=1)
        for ax, y in ((ax_bank, bank), (ax_radius, radius)):
            thrust = limit == "thrust"
            load = limit == "load-factor"
            ax.plot(mach[thrust], y[thrust], "o", color=c, ms=4)
            ax.plot(mach[load], y[load], "s", color=c, ms=4)
            ax.plot(mach[~thrust & ~load], y[~thrust & ~load], "x", color=c, ms=5)
    ax_bank.set_xlabel("Mach number M")
    ax_bank.set_ylabel("limiting bank φ (°)")
    ax_radius.set_xlabel("Mach number M")
    ax_radius.set_ylabel("minimum turn radius (NM)")
    ax_bank.plot([], [], "ko", ms=4, label="thrust-limited (δ_th = 1)")
    ax_bank.plot([], [], "kx", ms=5, label="stall-limited (no equilibrium)")
    ax_bank.plot([], [], "k:", label="stall bank")
    n_limit = float(grid.attrs.get("load_factor_limit", float("nan")))
    if np.isfinite(n_limit):
        ax_bank.plot([], [], "ks", ms=4, label=f"limit load factor n = {n_limit:g} (CS-25.337)")
        ax_bank.plot([], [], "k--", lw=1, label="the model alone")
    ax_bank.legend(fontsize=8)
    ax_radius.legend(fontsize=8)
    for ax in (ax_bank, ax_radius):
        ax.grid(True, alpha=0.3)
    attrs = grid.attrs
    fig.suptitle(
        f"{attrs.get('aircraft', '')}: steepest coordinated level turn "
        f"(m_s = {attrs.get('static_margin', float('nan')):g}, k_m = {attrs.get('mass_coeff', float('nan')):g})"
    )
    return fig
