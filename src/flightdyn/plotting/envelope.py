"""The chart of the flight-envelope maps of :func:`flightdyn.envelope.envelope_maps`.

Four maps over altitude x Mach: trim status, short-period and phugoid levels, limiting bank,
in the house style of :mod:`flightdyn.plotting.style` and the palette of
:mod:`flightdyn.core.palette`, in English or French.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from flightdyn.core.palette import LEVEL_HATCHES, STATUS_HATCHES, level_colours, status_colours
from flightdyn.core.status import DEFAULT_CATEGORY
from flightdyn.envelope import STATUS_CODES
from flightdyn.i18n import message, text, translate
from flightdyn.plotting.style import HATCH_COLOR, axes, hatch_categories, literal, loading_title, new_figure


def plot_envelope(ds: xr.Dataset, *, lang: str = "en", fig=None, name: str | None = None):
    """Four maps: trim status, short-period and phugoid levels, limiting bank (16:9 figure).

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`flightdyn.envelope.envelope_maps`.
    lang : {"en", "fr"}, optional
        Language of the labels.
    fig : matplotlib.figure.Figure, optional
        Draw on this figure (default: a new one).
    name : str, optional
        The aircraft named in the title (default: the maps' ``aircraft`` attribute, its short name).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from flightdyn.envelope import envelope_maps
    >>> ds = envelope_maps(get_aircraft("A320"), altitude=[3000.0, 10000.0], mach=[0.4, 0.8], turn=False)
    >>> len(plot_envelope(ds).axes)
    4
    """
    # matplotlib is imported only when a chart is drawn (start-up time of the CLI).
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    fig = fig if fig is not None else new_figure()
    grid = axes(fig, 2, 2, sharex=True, sharey=True)
    x, y = ds.mach.values, ds.altitude.values
    status_cmap = ListedColormap(status_colours())
    status_norm = BoundaryNorm(np.arange(-0.5, 5.5), status_cmap.N)
    a = grid[0, 0]
    a.pcolormesh(x, y, ds.status_code.values, cmap=status_cmap, norm=status_norm, shading="nearest", rasterized=True)
    hatch_categories(a, x, y, ds.status_code.values, {STATUS_CODES[k]: h for k, h in STATUS_HATCHES.items()})
    a.set_title(text("trim_status", lang))
    present = sorted(set(np.unique(ds.status_code.values)))
    names = {v: k for k, v in STATUS_CODES.items()}
    status_handles = [Patch(facecolor=status_cmap(int(c)), edgecolor=HATCH_COLOR, hatch=STATUS_HATCHES[names[int(c)]],
                            label=translate(names[int(c)], lang)) for c in present]
    level_handles = {}  # the levels of both level maps, each once: one legend under the figure, off the maps
    level_cmap = ListedColormap(level_colours())
    level_norm = BoundaryNorm(np.arange(-0.5, 5.5), level_cmap.N)
    for a, variable, title in ((grid[0, 1], "level_sp_damping", text("short_period_damping_level", lang)),
                               (grid[1, 0], "level_phugoid", text("phugoid_level", lang))):
        a.pcolormesh(x, y, ds[variable].values, cmap=level_cmap, norm=level_norm, shading="nearest", rasterized=True)
        hatch_categories(a, x, y, ds[variable].values, LEVEL_HATCHES)
        a.set_title(message("labels.title_category", lang, title=title, category=ds.attrs.get("category", DEFAULT_CATEGORY)))
        for c in sorted(set(np.unique(ds[variable].values)) - set(level_handles)):
            level_handles[c] = Patch(facecolor=level_cmap(int(c)), edgecolor=HATCH_COLOR, hatch=LEVEL_HATCHES[int(c)],
                                     label=text("not_assessed", lang) if c == 0 else message("labels.level_n", lang, level=int(c))
                                     if c < 4 else text("worse_than_3", lang))
    a = grid[1, 1]
    if "max_bank" in ds:
        mesh = a.pcolormesh(x, y, np.rad2deg(ds.max_bank.values), cmap="viridis", shading="nearest", rasterized=True)
        fig.colorbar(mesh, ax=a, label=text("limiting_bank_deg", lang))
        a.set_title(text("steepest_level_turn", lang))
    if "real_max_mach" in ds:
        lines = [a.plot(ds.real_max_mach.values, y, "k-", lw=2)[0] for a in grid.ravel()]
        lines[0].set_label(text("real_limit_v_mo_m_mo", lang))
        status_handles = status_handles + [lines[0]]
    # the maps fill their panels: every legend goes under the figure, the statuses left, the levels right
    fig.legend(handles=status_handles, fontsize=10, loc="outside lower left", ncol=2, frameon=False)
    fig.legend(handles=[level_handles[c] for c in sorted(level_handles)], fontsize=10, loc="outside lower right",
               ncol=2, frameon=False)
    for a in grid[1, :]:
        a.set_xlabel(text("mach", lang))
    for a in grid[:, 0]:
        a.set_ylabel(text("altitude_m", lang))
    fig.suptitle(f"{literal(ds.attrs.get('aircraft', '') if name is None else name)} — "
                 f"{loading_title(ds.attrs.get('static_margin'), ds.attrs.get('mass_coeff'), lang)}")
    return fig


__all__ = ["plot_envelope"]


def envelope_chart(study, fig, lang: str, ax=None):
    """e1: :func:`plot_envelope` of the study's maps (``study.data``), the signature of a study's plotter."""
    plot_envelope(study.data, lang=lang, fig=fig, name=study.subject)
