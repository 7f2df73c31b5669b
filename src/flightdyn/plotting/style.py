"""One figure style for every study: 16:9, large fonts, readable when projected."""

from __future__ import annotations

FIGSIZE = (12.8, 7.2)  # inches: 1920 x 1080 px at 150 dpi
DPI = 150
COLORS = ("#1f4e79", "#c0392b", "#27ae60", "#8e44ad", "#e67e22", "#16a085", "#7f8c8d", "#2c3e50")
#: Colour of the hatches drawn over the category maps (visible on light and dark fills).
HATCH_COLOR = "#777777"
RC = {
    "font.size": 15,
    "axes.titlesize": 17,
    "axes.labelsize": 15,
    "legend.fontsize": 13,
    "xtick.labelsize": 13,
    "ytick.labelsize": 13,
    "lines.linewidth": 2.2,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "svg.hashsalt": "flightdyn",
    "axes.prop_cycle": None,
}


#: The warning matplotlib gives for a character its fonts lack (the character is drawn as a box).
MISSING_GLYPH = r"Glyph \d+ .*missing from (current )?font"


def literal(text) -> str:
    """``text`` (from a file: an aircraft's full name) drawn as it is: every ``$`` escaped, no mathtext.

    Examples
    --------
    >>> literal("a $x^{ $ b")
    'a \\\\$x^{ \\\\$ b'
    """
    return str(text).replace("$", r"\$")


def quiet_glyphs() -> None:
    """Never show matplotlib's missing-glyph warnings (a name in a script the fonts lack is drawn as boxes)."""
    import warnings

    warnings.filterwarnings("ignore", message=MISSING_GLYPH, category=UserWarning)


_STYLED = []


def _pyplot():
    """pyplot with the house style (:data:`RC`) set, once: a chart drawn inside an ``rc_context`` (a deck's
    :data:`SLIDE_RC`) keeps that context's sizes."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from cycler import cycler

    if not _STYLED:
        rc = dict(RC)
        rc["axes.prop_cycle"] = cycler(color=COLORS)
        plt.rcParams.update(rc)
        _STYLED.append(True)
    return plt


#: Where a legend may go inside its axes, in the order tried by :func:`legend_off_data`.
LEGEND_PLACES = ("upper left", "upper right", "lower left", "lower right", "center left", "center right",
                 "upper center", "lower center")


def drawn(fig):
    """The renderer of ``fig`` after laying it out on an Agg canvas (given one if it has none).

    Every artist is placed and measured as a drawing places it, without the rasterising (the
    figure's own drawing, when it is saved, rasterises it once).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    if not hasattr(fig.canvas, "get_renderer"):
        FigureCanvasAgg(fig)
    fig.draw_without_rendering()
    return fig.canvas.get_renderer()


def points_under(ax, box) -> int:
    """How many drawn data points of ``ax`` lie inside ``box`` (display coordinates): its scatters' offsets, its
    markers, and its lines sampled every :data:`LINE_STEP_PX` along each segment (a legend on a curve between
    two vertices covers data too)."""
    import numpy as np

    count = 0
    for line in ax.get_lines():
        xy = np.asarray(line.get_xydata(), dtype=float).reshape(-1, 2)
        pts = line.get_transform().transform(xy)
        if line.get_linestyle() not in ("None", "", " ", "none") and len(pts) > 1:
            pts = _sampled(pts)
        count += _inside(pts, box)
    for c in ax.collections:
        count += _inside(ax.transData.transform(np.asarray(c.get_offsets(), dtype=float).reshape(-1, 2)), box)
    return count


#: The spacing of the samples taken along a plotted line by :func:`points_under` (display pixels).
LINE_STEP_PX = 4.0


def _sampled(pts):
    """Points every :data:`LINE_STEP_PX` along the polyline ``pts`` (display coordinates; gaps at NaN kept)."""
    import numpy as np

    a, b = pts[:-1], pts[1:]
    finite = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    a, b = a[finite], b[finite]
    n = (np.hypot(*(b - a).T) // LINE_STEP_PX).astype(int) + 1  # samples of each segment, its end included
    segment = np.repeat(np.arange(len(n)), n)
    step = np.arange(len(segment)) - np.repeat(np.cumsum(n) - n, n) + 1  # 1..n within each segment
    t = (step / n[segment])[:, None]
    return np.concatenate([pts[:1], a[segment] + (b - a)[segment] * t])


def _inside(pts, box) -> int:
    import numpy as np

    pts = pts[np.isfinite(pts).all(axis=1)]
    return int(((pts[:, 0] > box.x0) & (pts[:, 0] < box.x1) & (pts[:, 1] > box.y0) & (pts[:, 1] < box.y1)).sum())


#: The longest legend label that still lets a legend under the figure take two columns.
LEGEND_COLUMN_CHARS = 26


def legend_off_data(ax, handles=None, labels=None, **legend_kw):
    """The legend of ``ax`` (its ``handles`` and ``labels``, by default those of its artists) where it covers no
    data point: the first of :data:`LEGEND_PLACES` that is free, else outside the data — under the figure (one
    panel; one column if a label is long) or right of its panel (issue 26: no legend on the data)."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    renderer = drawn(ax.figure)  # drawn once: a legend's box is then measured without drawing the figure again
    for place in LEGEND_PLACES:
        legend = ax.legend(handles, labels, loc=place, **legend_kw)
        if points_under(ax, legend.get_window_extent(renderer)) == 0:
            return legend
    legend.remove()
    if len(ax.figure.axes) > 1:
        return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0), **legend_kw)
    ncol = 2 if max(map(len, labels)) <= LEGEND_COLUMN_CHARS else 1
    return ax.figure.legend(handles, labels, loc="outside lower center", ncol=ncol, frameon=False, **legend_kw)


def place_legends(fig):
    """Every legend of ``fig`` that covers a plotted point moved where it covers none (:func:`legend_off_data`),
    with its entries, size and columns: the last step of every study's figure."""
    renderer = None
    for ax in fig.axes:
        legend = ax.get_legend()
        if legend is None or not legend.get_visible():
            continue
        renderer = renderer or drawn(fig)
        if points_under(ax, legend.get_window_extent(renderer)) == 0:
            continue
        texts = legend.get_texts()
        kw = dict(fontsize=texts[0].get_fontsize() if texts else None, ncols=legend._ncols)
        legend_off_data(ax, list(legend.legend_handles), [t.get_text() for t in texts], **kw)
        renderer = None  # the figure changed: measure the next panel on a new drawing
    return fig


def loading_title(static_margin, mass_coeff, lang: str) -> str:
    """A loading as a panel names it: ``m_s = 0.2, k_m = 0.1``, in French ``m_s = 0,2 ; k_m = 0,1`` (numbers and
    the list separator by the language's locale: a decimal comma would read as one)."""
    from flightdyn.i18n import locale

    loc = locale(lang)
    return loc.punctuate(loc.join([f"m_s = {loc.shortest(static_margin)}", f"k_m = {loc.shortest(mass_coeff)}"]))


def label_axes(ax, xlabel: str, ylabel: str, title: str | None = None, *, legend: bool = True, **legend_kw) -> None:
    """Name the axes of ``ax``, give it ``title`` (if any) and draw its legend (with ``legend_kw``)."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title is not None:
        ax.set_title(title)
    if legend:
        ax.legend(**legend_kw)


def new_figure(nrows: int = 1, ncols: int = 1, *, size=FIGSIZE, dpi: float = DPI):
    """A 16:9 figure in the house style (no axes yet unless asked for by the plotter): the one figure factory,
    the report's size by default, a slide's with ``size=SLIDE_SIZE`` (:func:`slide_figure`)."""
    _pyplot()
    from matplotlib.figure import Figure

    return Figure(figsize=size, dpi=dpi, layout="constrained")


#: A deck's figure (in): the size of its picture on a 13.33 x 7.5 inch (16:9) slide, so that a font of
#: 18 pt in the figure is 18 pt on the slide at full screen.
SLIDE_SIZE = (7.6, 5.45)
#: Raster resolution of a deck's pictures (dots per inch).
SLIDE_DPI = 200
#: The smallest font of a deck's figure (pt).
SLIDE_FONT_PT = 18.0
#: The decks' style: the house style at slide size, one panel, thick lines.
SLIDE_RC = {"font.size": SLIDE_FONT_PT, "axes.labelsize": SLIDE_FONT_PT, "axes.titlesize": SLIDE_FONT_PT,
            "xtick.labelsize": SLIDE_FONT_PT, "ytick.labelsize": SLIDE_FONT_PT, "legend.fontsize": SLIDE_FONT_PT,
            "lines.linewidth": 3.0, "lines.markersize": 9, "axes.grid": True, "grid.alpha": 0.35,
            "axes.spines.top": False, "axes.spines.right": False, "legend.framealpha": 0.85,
            "font.family": "DejaVu Sans", "svg.hashsalt": "flightdyn", "axes.formatter.use_locale": False}


def slide_figure():
    """A deck's figure: :data:`SLIDE_SIZE` with one axes, in the decks' style (:data:`SLIDE_RC`)."""
    from matplotlib import rc_context

    _pyplot()  # the house style first (set once: not inside the decks' context, which would undo it)
    with rc_context(SLIDE_RC):
        fig = new_figure(size=SLIDE_SIZE, dpi=SLIDE_DPI)
        ax = fig.add_subplot()
    return fig, ax


def axes(fig, nrows: int = 1, ncols: int = 1, ax=None, **kwargs):
    """Axes for a plotter: the given ``ax`` if any (single panel), else a grid on ``fig``."""
    _pyplot()
    if ax is not None:
        return ax if nrows * ncols == 1 else _grid_in(ax, nrows, ncols)
    grid = fig.subplots(nrows, ncols, squeeze=False, **kwargs)
    return grid[0, 0] if nrows * ncols == 1 else grid


def _grid_in(ax, nrows, ncols):
    fig = ax.figure
    spec = ax.get_subplotspec().subgridspec(nrows, ncols)
    ax.remove()
    import numpy as np

    return np.array([[fig.add_subplot(spec[i, j]) for j in range(ncols)] for i in range(nrows)])


def save(fig, stem, *, formats=("png", "svg")) -> list:
    """Save ``fig`` as ``stem.png`` (150 dpi) and ``stem.svg``; deterministic metadata.

    The layout engine (constrained layout) runs once, for the first format; the others are written
    with that layout frozen, then the engine is put back. The PNG is the one laid out alone (the
    same pixels as before); the SVG takes the PNG's layout (text positions within a few points of
    its own). Issue 23, item 3: the second run of the engine was about a quarter of the SVG's cost
    (``benchmarks/figure_save.py``).
    """
    from pathlib import Path

    import warnings

    stem = Path(stem)
    paths = []
    engine = fig.get_layout_engine()
    with warnings.catch_warnings():
        quiet_glyphs()
        try:
            for fmt in formats:
                path = stem.with_suffix(f".{fmt}")
                metadata = {"Date": None} if fmt == "svg" else {"Software": None}
                fig.savefig(path, dpi=DPI, format=fmt, metadata=metadata)
                paths.append(path)
                if engine is not None:
                    fig.set_layout_engine("none")  # keep the positions just computed
        finally:
            if engine is not None:
                fig.set_layout_engine(engine)
    return paths


#: Metadata that would make two runs differ (dates, the software's name), removed from every figure file.
REPRODUCIBLE_METADATA = {"svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None},
                         "png": {"Software": None}}


def save_figure(fig, path, **savefig_kwargs):
    """Save ``fig`` to ``path`` whole or not at all (format from the suffix), byte-reproducible.

    Written through :func:`flightdyn.core.files.atomic_output`; no creation date or software stamp
    (:data:`REPRODUCIBLE_METADATA`), SVG ids salted with a constant, no missing-glyph warning:
    the same figure gives the same bytes on every run.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or Path
        ``.png``, ``.svg`` or ``.pdf``.
    **savefig_kwargs
        Passed to ``fig.savefig`` (e.g. ``dpi``).

    Returns
    -------
    Path
        ``path``.

    Examples
    --------
    >>> import tempfile, os, matplotlib.figure
    >>> out = save_figure(matplotlib.figure.Figure(), os.path.join(tempfile.mkdtemp(), "f.svg"))
    >>> out.stat().st_size > 0
    True
    """
    import warnings
    from pathlib import Path

    from matplotlib import rc_context

    from flightdyn.core.files import atomic_output

    target = Path(path)
    fmt = target.suffix.lstrip(".").lower()
    savefig_kwargs.setdefault("metadata", REPRODUCIBLE_METADATA.get(fmt))
    with atomic_output(target) as tmp, rc_context({"svg.hashsalt": "flightdyn"}), warnings.catch_warnings():
        quiet_glyphs()
        fig.savefig(tmp, format=fmt, **savefig_kwargs)
    return target


def locale_formatter(inner, lang: str):
    """Matplotlib's own tick formatter ``inner`` (its choice of ticks, decimals and offset kept), its
    labels and offset written by the language's :class:`~flightdyn.i18n.Locale` (``0,5``,
    ``−1,5 × 10⁻⁵``, ``10 000``); a label that is not a number (a category) translated."""
    from matplotlib.ticker import Formatter

    from flightdyn.i18n import locale, translate

    loc = locale(lang)
    said = {}  # label -> as the language writes it: an axis asks for the same labels at every drawing

    class LocaleFormatter(Formatter):
        def __call__(self, x, pos=None):
            label = inner(x, pos)
            if label not in said:
                said[label] = translate(loc.numeral(label), lang)
            return said[label]

        def set_axis(self, axis):
            super().set_axis(axis)
            inner.set_axis(axis)

        def set_locs(self, locs):
            inner.set_locs(locs)

        def get_offset(self):
            return loc.numeral(inner.get_offset())

    return LocaleFormatter()


def localize(fig, lang: str):
    """A figure's tick labels and offsets, drawn, written by the language's :class:`~flightdyn.i18n.Locale`
    (:func:`locale_formatter`, linear axes). Every other text of a figure is written in ``lang`` by its
    chart (its words from the catalogue, its numbers by the locale): nothing is rewritten after drawing."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if getattr(axis.get_major_formatter(), "localized", False):
                continue
            if axis.get_scale() == "linear":
                formatter = locale_formatter(axis.get_major_formatter(), lang)
            elif axis.get_scale() == "log":  # decades as numbers of the locale (0,01 ; 1 ; 100), not mathtext powers
                localize_log_axis(axis, lang)
                continue
            else:
                continue
            formatter.localized = True
            axis.set_major_formatter(formatter)
    return fig


def localize_log_axis(axis, lang: str) -> None:
    """A log axis's major ticks written by the locale in their shortest form (``0,001``, ``10``, ``1000``), its
    minor ticks unlabelled."""
    from matplotlib.ticker import FuncFormatter, NullFormatter

    from flightdyn.i18n import locale

    formatter = FuncFormatter(lambda value, _: locale(lang).shortest(value))
    formatter.localized = True
    axis.set_major_formatter(formatter)
    axis.set_minor_formatter(NullFormatter())


def hatch_categories(ax, x, y, codes, hatches) -> None:
    """Hatch each category of a map drawn with ``pcolormesh(x, y, codes, shading="nearest")``.

    ``hatches`` maps a category code to a matplotlib hatch pattern (``""`` for none), e.g.
    :data:`flightdyn.core.palette.LEVEL_HATCHES`; the regions then stay named in a grey print and
    for a colour-blind reader. Each category is one patch, the union of its cells: drawn hatched once
    (a hatched polygon a cell took 1.6 s a map to draw when a category covered the whole grid).
    """
    import numpy as np
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path

    codes = np.asarray(codes)
    xe, ye = _cell_edges(x), _cell_edges(y)
    for code, hatch in hatches.items():
        rows, cols = np.nonzero(codes == code)
        if not hatch or rows.size == 0:
            continue
        x0, x1, y0, y1 = xe[cols], xe[cols + 1], ye[rows], ye[rows + 1]
        cells = np.stack([np.stack([x0, y0], -1), np.stack([x1, y0], -1), np.stack([x1, y1], -1),
                          np.stack([x0, y1], -1)], axis=1)
        ax.add_patch(PathPatch(Path.make_compound_path_from_polys(cells), facecolor="none", edgecolor=HATCH_COLOR,
                               linewidth=0, hatch=hatch))


def _cell_edges(centres):
    """The edges of the cells centred on ``centres`` as ``shading="nearest"`` draws them: midway between two
    centres, half a step beyond the first and the last (half a unit for a single centre)."""
    import numpy as np

    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = (c[1:] + c[:-1]) / 2
    return np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])
