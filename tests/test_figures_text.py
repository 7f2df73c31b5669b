"""Every figure of the report, rendered: no two text boxes overlap, no text leaves the figure, and no
axis shows an offset or scientific notation (integrator noise drawn as data, issue 13 item 9)."""

from __future__ import annotations

import itertools
import re

import pytest




def _texts(fig):
    """(label, bbox in display pixels) of every visible, non-empty text of a drawn figure."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Text

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    tick_labels, drawn = set(), []
    for ax in fig.axes:
        for axis in ax._axis_map.values():
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                tick_labels.update((id(tick.label1), id(tick.label2)))
            for tick in axis._update_ticks():  # the ticks inside the view: the ones matplotlib draws
                drawn += [t for t in (tick.label1, tick.label2) if t.get_visible()]
    out = []
    for artist in [t for t in fig.findobj(Text) if id(t) not in tick_labels] + drawn:
        if not artist.get_visible() or not artist.get_text().strip():
            continue
        out.append((artist, artist.get_window_extent(renderer)))
    return out


def _same_group(a, b):
    """Texts that may touch by design: the ticks of one axis, the entries of one legend."""
    return a.axes is not None and a.axes is b.axes and getattr(a, "_is_tick", False) and getattr(b, "_is_tick", False)


def figure_problems(fig, name, texts=None):
    """Every overlap, overflow and offset/scientific axis of ``fig`` as readable lines (``texts``: its
    :func:`_texts`, if already drawn)."""
    problems = []
    width, height = fig.bbox.width, fig.bbox.height
    texts = _texts(fig) if texts is None else texts
    for artist, box in texts:
        if box.x0 < -1 or box.y0 < -1 or box.x1 > width + 1 or box.y1 > height + 1:
            problems.append(f"{name}: text {artist.get_text()!r} leaves the figure")
    for (a, ba), (b, bb) in itertools.combinations(texts, 2):
        inter_w = min(ba.x1, bb.x1) - max(ba.x0, bb.x0)
        inter_h = min(ba.y1, bb.y1) - max(ba.y0, bb.y0)
        if inter_w > 1 and inter_h > 1:
            problems.append(f"{name}: {a.get_text()!r} overlaps {b.get_text()!r}")
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_offset_text().get_text().strip():
                problems.append(f"{name}: axis {axis.get_label_text()!r} uses an offset/multiplier "
                                f"{axis.get_offset_text().get_text()!r}")
            if axis.get_scale() == "linear":
                for tick in axis.get_ticklabels():
                    label = tick.get_text().replace("−", "-")
                    if re.fullmatch(r"-?\d+([.,]\d+)?e[+-]?\d+", label) or "×10" in label or "times10" in label:
                        problems.append(f"{name}: tick {label!r} in scientific notation")
                lo, hi = sorted(axis.get_view_interval())
                if hi - lo < 1e-6 * max(abs(lo), abs(hi), 1e-300):
                    problems.append(f"{name}: axis {axis.get_label_text()!r} spans {hi - lo:.3g} around {lo:g}: noise as data")
    return problems


#: A full name a user's file may hold: mathtext, an unbalanced dollar, an emoji (issue 13, item 13).
HOSTILE_FULL_NAME = "a $x^{ $ b 😀 $\\frac{}{}$"


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["en", "fr"])
def test_every_figure_is_readable(a320_report_studies, lang):
    """Each figure drawn once: its geometry, and its texts in one language (SPEC decision 16).

    The French pass names the aircraft by a hostile full name, as a user's file may: every figure that
    names its aircraft shows it literally (no mathtext), with no parse error and no missing-glyph
    warning. A chart reads the name from ``study.subject`` only, which each builder fills with the
    aircraft's full name (checked first)."""
    import dataclasses
    import warnings

    import flightdyn as fd
    from test_report_language import language_problems

    named = [study for study in a320_report_studies if study.subject]
    assert {study.subject for study in named} == {fd.get_aircraft("A320").full_name} and len(named) > 15
    problems = []
    for study in a320_report_studies:
        hostile = lang == "fr" and bool(study.subject)
        if hostile:
            study = dataclasses.replace(study, subject=HOSTILE_FULL_NAME)
        with warnings.catch_warnings():
            warnings.simplefilter("error", UserWarning)  # a parse error or a missing-glyph warning fails
            fig = study.plot(lang=lang)
            drawn = _texts(fig)
        if hostile:
            shown = [a for a, _ in drawn if HOSTILE_FULL_NAME in a._preprocess_math(a.get_text())[0]]
            if not shown or any(a._preprocess_math(a.get_text())[1] for a in shown):
                problems.append(f"{study.key} ({lang}): the full name is not shown literally")
        problems += figure_problems(fig, f"{study.key} ({lang})", drawn)
        problems += [f"{study.key} ({lang}): {p}" for p in language_problems([a.get_text() for a, _ in drawn], lang)]
        problems += legend_problems(fig, f"{study.key} ({lang})", fig.canvas.get_renderer())  # as _texts drew it
        fig.clear()
    assert not problems, "\n".join(problems[:60])


def legend_problems(fig, name, renderer=None) -> list[str]:
    """Each legend of ``fig`` that covers a plotted point (issue 26, item 2: checked on every report figure);
    ``renderer``: that of a drawing of ``fig`` as it is now (by default it is drawn again)."""
    from flightdyn.plotting.style import drawn, points_under

    renderer, problems = renderer or drawn(fig), []
    for ax in fig.axes:
        legend = ax.get_legend()
        if legend is not None and legend.get_visible():
            covered = points_under(ax, legend.get_window_extent(renderer))
            if covered:
                problems.append(f"{name}: the legend of {ax.get_title()!r} covers {covered} plotted points")
    return problems


def test_legend_checker_sees_a_curve_under_a_legend_and_none_once_moved():
    from flightdyn.plotting.style import new_figure, place_legends

    fig = new_figure()
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], label="a long enough label for a box")  # two vertices, the legend over the segment
    ax.legend(loc="center")
    assert legend_problems(fig, "t")
    place_legends(fig)
    assert not legend_problems(fig, "t")


def test_checker_finds_overlap_overflow_and_offset():
    """The checker itself: a figure made to fail on each count."""
    from flightdyn.plotting.style import new_figure

    fig = new_figure()
    ax = fig.add_subplot()
    ax.plot([0, 1], [8000.0, 8000.0 + 1e-9])
    ax.text(0.5, 0.5, "first label", transform=ax.transAxes)
    ax.text(0.5, 0.5, "second label", transform=ax.transAxes)
    ax.text(1.5, 0.5, "outside", transform=ax.transAxes)
    found = "\n".join(figure_problems(fig, "test"))
    assert "overlaps" in found and "leaves the figure" in found and "noise as data" in found
