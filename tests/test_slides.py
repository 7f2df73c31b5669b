"""The oral's decks (issue 14), checked by opening the written PPTX with python-pptx.

Decks are built once per module (overview in French, fleet in English); LibreOffice renders the
PDF in the two slow tests only.
"""

from __future__ import annotations

import os

import functools
import io
import re
from dataclasses import dataclass

import numpy as np
import pytest

pptx = pytest.importorskip("pptx")
from pptx.enum.shapes import MSO_SHAPE_TYPE  # noqa: E402
from pptx.util import Pt  # noqa: E402

import flightdyn as fd  # noqa: E402
from flightdyn.cli import main  # noqa: E402
from flightdyn.slides import STORY_NAMES, build_deck  # noqa: E402
from flightdyn.slides.builder import write_pptx  # noqa: E402
from flightdyn.slides.deck import SLIDE_SECONDS, TALK_SECONDS, WORDS_PER_MINUTE, reading_seconds  # noqa: E402
from flightdyn.plotting.style import SLIDE_DPI as DPI, SLIDE_FONT_PT as MIN_FONT_PT, SLIDE_SIZE as FIG_SIZE  # noqa: E402
from flightdyn.slides.storylines import STORIES  # noqa: E402

CASES = [("overview", "fr"), ("fleet", "en")]
#: The decks whose figures and shapes are checked (issue 26: the static-margin and reality decks too).
FIGURE_CASES = CASES + [("static-margin", "fr"), ("reality", "en"), ("linear-vs-nonlinear", "fr")]
#: Words that must not appear in a French deck, and French words that must not appear in an English one.
ENGLISH = {"the", "and", "with", "which", "lift", "drag", "thrust", "level", "stall", "speed", "trimmed", "feedback",
           "phugoid", "period", "limited", "equilibrium", "aircraft", "damping", "backup", "session", "of"}
FRENCH = {"le", "la", "les", "des", "et", "avec", "pour", "une", "portance", "poussée", "traînée", "équilibre", "séance",
          "vitesse", "décrochage", "marge", "phugoïde", "niveau", "avion", "annexe", "amortissement"}


class _Decks(dict):
    """{(story, lang): (Deck, Presentation, path)}, each built when first asked for."""

    def __init__(self, folder):
        super().__init__()
        self.folder = folder

    def __missing__(self, case):
        story, lang = case
        deck = _deck(story, lang)
        path = write_pptx(deck, self.folder / f"A320-{story}-{lang}.pptx")
        self[case] = (deck, pptx.Presentation(str(path)), path)
        return self[case]


@pytest.fixture(scope="module")
def decks(tmp_path_factory):
    """(Deck, Presentation, path) by (story, lang), for :data:`FIGURE_CASES` (built on first use)."""
    return _Decks(tmp_path_factory.mktemp("slides"))


def _texts(slide):
    for shape in slide.shapes:
        if shape.has_text_frame:
            yield shape.text_frame
        if shape.has_table:
            for row in shape.table.rows:
                for cell in row.cells:
                    yield cell.text_frame


def _all_text(prs):
    parts = []
    for slide in prs.slides:
        parts += [frame.text for frame in _texts(slide)]
        parts.append(slide.notes_slide.notes_text_frame.text)
    return "\n".join(parts)


def test_every_storyline_is_registered_with_eleven_to_fifteen_slides():
    assert set(STORIES) <= set(STORY_NAMES) and "overview" in STORIES
    for name, story in STORIES.items():
        n_argument = len(story.argument)
        assert sum(count for _, count in story.parts) == n_argument, name
        assert 11 <= 2 + n_argument + 1 + 3 <= 15, name


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(c))
def test_slide_count_and_kinds(decks, case):
    deck, prs, _ = decks[case]
    kinds = [s.kind for s in deck.slides]
    assert len(prs.slides) == len(deck.slides) == 2 + len(STORIES[case[0]].argument) + 1 + 3
    assert kinds[:2] == ["title", "plan"] and kinds[-4:] == ["conclusion", "backup", "backup", "backup"]


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(c))
def test_sixteen_by_nine(decks, case):
    prs = decks[case][1]
    assert prs.slide_width * 9 == pytest.approx(prs.slide_height * 16, rel=1e-3)


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(c))
def test_titles_and_notes(decks, case):
    deck, prs, _ = decks[case]
    for spec, slide in zip(deck.slides, prs.slides):
        first = next(s for s in slide.shapes if s.has_text_frame)
        assert first.text_frame.text == spec.title and len(spec.title.split()) >= 5  # a sentence, not "Figure 3"
        assert slide.has_notes_slide and slide.notes_slide.notes_text_frame.text.strip() == spec.notes.strip() != ""


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(c))
def test_pictures_are_real_images_at_their_drawn_size(decks, case):
    from matplotlib.image import imread

    deck, prs, _ = decks[case]
    pictures = 0
    for spec, slide in zip(deck.slides, prs.slides):
        pics = [s for s in slide.shapes if s.shape_type == MSO_SHAPE_TYPE.PICTURE]
        assert len(pics) == (spec.figure is not None)
        for pic in pics:
            assert pic.image.content_type == "image/png" and pic.image.blob[:8] == b"\x89PNG\r\n\x1a\n"
            pixels = imread(io.BytesIO(pic.image.blob))
            assert pixels.shape[:2] == (round(FIG_SIZE[1] * DPI), round(FIG_SIZE[0] * DPI))
            assert pic.width == pytest.approx(pptx.util.Inches(FIG_SIZE[0]), rel=1e-4)  # 1 pt drawn = 1 pt shown
            assert np.ptp(pixels[..., :3]) > 0.5  # not blank
            pictures += 1
    assert pictures >= 2


@pytest.mark.parametrize("case", FIGURE_CASES, ids=lambda c: "-".join(c))
def test_fonts_at_least_18_pt_on_slides_and_in_figures(decks, case):
    import itertools

    deck, prs, _ = decks[case]
    for slide in prs.slides:
        for frame in _texts(slide):
            for para in frame.paragraphs:
                for run in para.runs:
                    assert run.font.size is not None and run.font.size >= Pt(18), run.text
    for spec, drawn in zip(deck.slides, _drawn(*case)):
        if drawn is None:
            continue
        assert drawn.sizes and min(drawn.sizes) >= MIN_FONT_PT, spec.title
        assert drawn.size_in == pytest.approx(FIG_SIZE)
        # issue 26, item 2: no text leaves the figure or overlaps another, no legend lies on a plotted point
        assert not drawn.problems, drawn.problems
        assert drawn.under_legends == 0, spec.title
    # ... and no shape of a slide overlaps another (title, bullets, picture or table, footer)
    for number, slide in enumerate(prs.slides):
        boxes = [(s.left, s.top, s.left + s.width, s.top + s.height) for s in slide.shapes]
        for a, b in itertools.combinations(boxes, 2):
            assert min(a[2], b[2]) <= max(a[0], b[0]) or min(a[3], b[3]) <= max(a[1], b[1]), (case, number)


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(c))
def test_no_shape_leaves_the_slide_or_overlaps_another(decks, case):
    deck, prs, _ = decks[case]
    W, H = prs.slide_width, prs.slide_height
    for k, slide in enumerate(prs.slides):
        boxes = [(s.left, s.top, s.left + s.width, s.top + s.height) for s in slide.shapes]
        for x0, y0, x1, y1 in boxes:
            assert 0 <= x0 < x1 <= W and 0 <= y0 < y1 <= H, k
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                a, b = boxes[i], boxes[j]
                assert a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1], (k, i, j)


def _lines(text, width_in, size_pt, em):
    """Lines of ``text`` wrapped greedily in a box ``width_in`` wide (0.1 in insets), at ``em`` x size per glyph."""
    import textwrap

    per_line = int((width_in - 0.2) * 72 / (em * size_pt))
    return len(textwrap.wrap(text, per_line)) or 1


@pytest.mark.parametrize("lang", ["fr", "en"])
@pytest.mark.parametrize("story", sorted(STORIES))
def test_titles_and_bullets_fit_their_boxes(story, lang):
    """DejaVu Sans averages about 0.55 em per glyph (0.6 em bold): titles keep to two lines, bullets to their box."""
    from flightdyn.slides import builder as b

    width_all = b.SLIDE_SIZE_IN[0] - 2 * b.MARGIN_IN
    for s in _deck(story, lang).slides:
        if s.kind == "title":
            continue
        size = b.title_size(s.title)
        assert _lines(s.title, width_all, size, 0.6) <= 2 and 2 * 1.2 * size <= b.TITLE_HEIGHT_IN * 72 - 14, s.title
        visual = s.figure is not None or s.table is not None
        width, size = (b.LEFT_WIDTH_IN, b.BODY_PT) if visual else (width_all, b.WIDE_BODY_PT)
        height = sum(_lines("• " + x, width, size, 0.55) * 1.2 * size + 10 for x in s.bullets)
        assert height <= (b.SLIDE_SIZE_IN[1] - b.BODY_TOP_IN - 0.3) * 72 - 14, s.title


@functools.lru_cache(maxsize=None)
def _deck(story, lang):
    """The A320's deck of ``story`` in ``lang``, built once per worker (the tests that read a deck are one xdist
    group, so that each deck is built and each of its figures drawn once)."""
    return build_deck(fd.get_aircraft("A320"), story=story, lang=lang)


@dataclass(frozen=True)
class DrawnFigure:
    """What a slide's figure shows, drawn once: every text (``texts``), those a reader sees (``visible``) and their
    sizes (pt), the figure's size (in), its overlaps and overflows (:func:`test_figures_text.figure_problems`) and
    the plotted points under its legends."""

    texts: tuple
    visible: tuple
    sizes: tuple
    size_in: tuple
    problems: tuple
    under_legends: int


@functools.lru_cache(maxsize=None)
def _drawn(story, lang) -> tuple:
    """For each slide of :func:`_deck` ``(story, lang)``: None, or its :class:`DrawnFigure`."""
    from matplotlib.text import Text

    from flightdyn.plotting.style import points_under
    from test_figures_text import _texts, figure_problems

    out = []
    for spec in _deck(story, lang).slides:
        if spec.figure is None:
            out.append(None)
            continue
        fig = spec.figure(lang)
        shown = _texts(fig)  # draws it
        renderer = fig.canvas.get_renderer()
        out.append(DrawnFigure(
            texts=tuple(t.get_text() for t in fig.findobj(Text)),
            visible=tuple(t.get_text() for t in fig.findobj(Text) if t.get_visible()),
            sizes=tuple(a.get_fontsize() for a, _ in shown),
            size_in=tuple(fig.get_size_inches()),
            problems=tuple(figure_problems(fig, spec.title, shown)),
            under_legends=sum(points_under(ax, ax.get_legend().get_window_extent(renderer))
                              for ax in fig.axes if ax.get_legend() is not None)))
        fig.clear()
    return tuple(out)


def _deck_text(story, lang):
    """Titles, bullets, tables, notes and the texts drawn in the figures."""
    parts = []
    for s, drawn in zip(_deck(story, lang).slides, _drawn(story, lang)):
        parts += [s.title, s.notes, *s.bullets]
        if s.table is not None:
            parts += list(s.table.header) + [c for row in s.table.rows for c in row]
        if drawn is not None:
            parts += list(drawn.texts)
    return "\n".join(parts)


@pytest.mark.parametrize("lang", ["fr", "en"])
@pytest.mark.parametrize("story", sorted(STORIES))
def test_language_is_pure(story, lang):
    # Words, not the parts of symbols such as C_Le or α_stall.
    words = set(re.findall(r"(?<!\w)[^\W\d_]+(?!\w)", _deck_text(story, lang).lower()))
    forbidden = ENGLISH if lang == "fr" else FRENCH
    assert not words & forbidden, sorted(words & forbidden)


def test_bar_charts_name_the_aircraft_in_french():
    from flightdyn import list_aircraft

    deck = _deck("fleet", "fr")
    fig = next(s for s in deck.slides if s.figure is not None).figure("fr")
    fig.canvas.draw()
    labels = [t.get_text().replace("-\n", "-") for t in fig.axes[0].get_xticklabels()]  # a long name on two lines
    assert labels[0] == "A320" and sorted(labels) == sorted(ac.name for ac in list_aircraft())


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(c))
def test_written_file_has_the_decks_text(decks, case):
    deck, prs, _ = decks[case]
    text = _all_text(prs)
    assert all(s.title in text and s.notes.strip() in text for s in deck.slides)


@pytest.mark.parametrize("lang", ["fr", "en"])
@pytest.mark.parametrize("story", sorted(STORIES))
def test_timing_of_the_notes(story, lang):
    deck = _deck(story, lang)
    for s in deck.main:
        assert SLIDE_SECONDS[0] <= reading_seconds(s.notes) <= SLIDE_SECONDS[1], (s.title, reading_seconds(s.notes))
    assert TALK_SECONDS[0] <= deck.talk_seconds <= TALK_SECONDS[1]
    words = sum(len(s.notes.split()) for s in deck.main)
    assert deck.talk_seconds == pytest.approx(words / WORDS_PER_MINUTE * 60)
    for s in deck.slides:
        if s.backup:
            notes = s.notes.replace("\u00a0", " ")  # French sets a no-break space before « : »
            assert notes.count("Q:") + notes.count("Q :") in (2, 3)


def test_numbers_come_from_the_summary(decks):
    """The headline numbers of summary.json appear, as written by the deck's language."""
    from flightdyn.slides.facts import facts
    from flightdyn.slides.text import num

    deck = decks[("overview", "fr")][0]
    summary = facts(fd.get_aircraft("A320")).summary
    text = "\n".join(s.title + " " + s.notes for s in deck.slides)
    assert num(summary["phugoid"]["period_sim_s"], 1, "fr") in text
    assert num(summary["max_lift_to_drag"][0]["value"], 1, "fr") in text
    assert f"{summary['trim_counts']['no-equilibrium']} n'ont aucun équilibre" in text


def test_slide_xml_is_identical_run_to_run(decks, tmp_path):
    deck, _, path = decks[("overview", "fr")]
    again = write_pptx(build_deck(fd.get_aircraft("A320"), story="overview", lang="fr"), tmp_path / "again.pptx")
    assert again.read_bytes() == path.read_bytes()


def test_fd_slides_is_callable_and_cli_refuses_bad_input(tmp_path, capsys):
    assert callable(fd.slides)
    assert main(["slides", "--story", "nonsense", "--out", str(tmp_path)]) == 2
    assert "nonsense" in capsys.readouterr().err
    assert main(["slides", "--aircraft", "A999", "--out", str(tmp_path)]) == 2
    (tmp_path / "afile").write_text("x")
    assert main(["slides", "--out", str(tmp_path / "afile"), "--no-pdf"]) == 2  # refused before any work
    assert "afile" in capsys.readouterr().err
    with pytest.raises(fd.InputError, match="storyline"):
        fd.slides(fd.get_aircraft("A320"), story="nonsense", out_dir=tmp_path, pdf=False)


@pytest.mark.slow
def test_pdf_same_pages_and_identical_twice(tmp_path, capsys, monkeypatch):
    from flightdyn.slides.pdf import page_count, soffice

    if soffice() is None:
        if os.environ.get("CI"):
            pytest.fail("LibreOffice is not installed and CI is set: .ci/run installs Debian's libreoffice-impress")
        pytest.skip("LibreOffice (Debian: libreoffice-impress) not installed")
    assert main(["slides", "--aircraft", "A320", "--out", str(tmp_path / "a")]) == 0
    out = capsys.readouterr()
    assert "A320-overview.pptx" in out.out and "min" in out.err
    first = tmp_path / "a" / "A320-overview.pdf"
    n_slides = len(pptx.Presentation(str(tmp_path / "a" / "A320-overview.pptx")).slides)
    assert page_count(first) == n_slides
    # again, with a second deck in the same command: one LibreOffice, started before the decks are
    # written, renders both; the second command only hands them to it (issue 23, item 5)
    from flightdyn.slides import pdf

    started = []
    popen = pdf.subprocess.Popen

    def counted(cmd, **kwargs):
        started.append(cmd)
        return popen(cmd, **kwargs)

    monkeypatch.setattr(pdf.subprocess, "Popen", counted)
    assert main(["slides", "--story", "overview", "static-margin", "overview", "--out", str(tmp_path / "b")]) == 0
    assert len(started) == 2 and "--nodefault" in started[0] and not any(str(a).endswith(".pptx") for a in started[0])
    assert sum(str(a).endswith(".pptx") for a in started[1]) == 2 and started[1][1] == started[0][1]  # its profile
    assert (tmp_path / "b" / "A320-overview.pdf").read_bytes() == first.read_bytes()
    margin = tmp_path / "b" / "A320-static-margin"
    assert page_count(margin.with_suffix(".pdf")) == len(pptx.Presentation(str(margin.with_suffix(".pptx"))).slides)
    assert sorted(p.name for p in (tmp_path / "b").iterdir()) == ["A320-overview.pdf", "A320-overview.pptx",
                                                                 "A320-static-margin.pdf", "A320-static-margin.pptx"]


@pytest.mark.slow
def test_office_started_ahead_listens_on_the_pipe_it_is_named_by_and_leaves_nothing():
    """The LibreOffice started before the decks are written listens on the pipe :func:`office_pipe` names
    (the name the cleanup removes, however LibreOffice ends), and is gone with its folder after."""
    from flightdyn.slides.pdf import _group_alive, office_pipe, soffice, started_office

    if soffice() is None:
        pytest.skip("LibreOffice (Debian: libreoffice-impress) not installed")
    with started_office() as office:
        office.wait_ready(60)
        pipe = office_pipe(office.profile)
        assert pipe.is_socket(), sorted(p.name for p in pipe.parent.glob("OSL_PIPE_*"))
        folder, pid = office.folder, office.primary.pid
    assert not pipe.exists() and not folder.exists()
    assert not _group_alive(pid)  # (its helpers may stay zombies until init reaps them)


def test_web_download_of_the_deck():
    from fastapi.testclient import TestClient

    from flightdyn.web import create_app

    with TestClient(create_app(heavy_workers=0)) as client:
        r = client.get("/api/slides", params={"aircraft": "a320", "story": "overview", "lang": "fr", "format": "pptx"})
        assert r.status_code == 200, r.text
        assert 'filename="A320-overview.pptx"' in r.headers["content-disposition"]
        prs = pptx.Presentation(io.BytesIO(r.content))
        assert len(prs.slides) == len(build_deck(fd.get_aircraft("A320"), story="overview", lang="fr").slides)
        bad = client.get("/api/slides", params={"story": "nonsense"})
        assert bad.status_code == 422 and "nonsense" in bad.json()["error"]
        assert client.get("/api/slides", params={"colour": "red"}).status_code == 422  # as every route's unknown parameter


#: A number as a title or a figure writes it: not part of a name (A320, B737-300, A4), thousands grouped by a space.
_NUMBER = re.compile(r"(?<![\w.,\-])[−-]?\d+(?:[\u202f\u00a0]\d{3})*(?:[.,]\d+)?(?![\w])")


def _numbers(text: str) -> set[str]:
    return {re.sub(r"[\u202f\u00a0]", "", n).replace("-", "−") for n in _NUMBER.findall(text)}


@pytest.mark.parametrize("story, lang", [(s, "fr") for s in sorted(STORIES)] + [("reality", "en")])
def test_each_argument_slide_has_a_figure_that_writes_its_titles_numbers(story, lang):
    """Issue 26, items 1 and 5: an argument slide shows one figure, no table, and every number its title states is
    written on that figure (caption, legend, labels, values on the bars) with the same rounding — read from the data
    the figure draws, not from a second computation."""
    deck = _deck(story, lang)
    argument = [(s, d) for s, d in zip(deck.slides, _drawn(story, lang)) if s.kind == "content"]
    assert len(argument) == 9
    for s, figure in argument:
        assert s.figure is not None and s.table is None, s.title
        drawn = _numbers("\n".join(figure.visible))
        missing = _numbers(s.title) - drawn
        assert not missing, (s.title, sorted(missing))


def test_title_numbers_are_found_as_written():
    """The number reader of the test above: grouped thousands, decimal commas, minus signs; names are not numbers."""
    assert _numbers("À 10\u202f000 m, M 0,7 : 57° (A321) et −1,5 ; B737-300, A4, 737 de JSBSim") == {
        "10000", "0,7", "57", "−1,5", "737"}


@pytest.mark.parametrize("lang", ["fr", "en"])
@pytest.mark.parametrize("story", sorted(STORIES))
def test_plan_lists_every_argument_title_and_no_title_repeats(story, lang):
    """Issue 26, item 6: read in sequence on the plan slide, the argument's titles tell the thesis; each part
    holds its own slides' titles, every title of the deck is said once, and the plan's two columns fit."""
    from flightdyn.slides import builder as b

    deck = _deck(story, lang)
    plan = next(s for s in deck.slides if s.kind == "plan")
    argument = [s.title for s in deck.slides if s.kind == "content"]
    assert [t for _, titles in plan.outline for t in titles] == argument
    assert [part for part, _ in plan.outline] == list(plan.bullets) and len(set(plan.bullets)) == len(plan.bullets)
    titles = [s.title for s in deck.slides]
    assert len(set(titles)) == len(titles), sorted(t for t in titles if titles.count(t) > 1)
    height_pt = (b.SLIDE_SIZE_IN[1] - b.BODY_TOP_IN - 0.3) * 72
    width_in = (b.SLIDE_SIZE_IN[0] - 2 * b.MARGIN_IN - b.OUTLINE_GAP_IN) / 2
    for column in b.outline_columns(plan.outline):  # 1.2 lines a line, and the space before each part
        lines = sum(1 + sum(_lines("– " + t, width_in, b.OUTLINE_PT, 0.55) for t in titles) for _, titles in column)
        assert lines * 1.2 * b.OUTLINE_PT + len(column) * 0.6 * b.OUTLINE_PT <= height_pt, (story, lang, lines)


@pytest.mark.parametrize("case", FIGURE_CASES, ids=lambda c: "-".join(c))
def test_no_word_is_cut_inside_a_table_cell(decks, case):
    """Issue 26, item 2: a table's column is at least as wide as its longest word at the table's size (DejaVu Sans,
    about 0.6 em a glyph in bold headers), so that no cell breaks a word (« nivea|u 1 »)."""
    from pptx.util import Emu

    from flightdyn.slides.builder import TABLE_PT

    _, prs, _ = decks[case]
    for number, slide in enumerate(prs.slides):
        for shape in slide.shapes:
            if not shape.has_table:
                continue
            for c, column in enumerate(shape.table.columns):
                usable_pt = Emu(column.width).pt - 14.4  # the cell's insets, 0.1 in each side
                for row in shape.table.rows:
                    for word in row.cells[c].text.split():
                        assert len(word) * 0.6 * TABLE_PT <= usable_pt, (case, number, word)


def content_fill(pdf_path, *, dpi: float = 40.0) -> list[float]:
    """Per page, the share of the content area (below the title, inside the margins) that its content uses: the
    bounding box of the ink left of the picture (the bullets) plus that of the ink right of it (the figure)."""
    import pypdfium2

    from flightdyn.slides import builder as b

    shares = []
    for page in pypdfium2.PdfDocument(str(pdf_path)):
        ink = np.asarray(page.render(scale=dpi / 72).to_pil().convert("L")) < 235
        px = ink.shape[1] / b.SLIDE_SIZE_IN[0]
        top, bottom = int(b.BODY_TOP_IN * px), int((b.SLIDE_SIZE_IN[1] - 0.2) * px)
        left, cut, right = (int(x * px) for x in (b.MARGIN_IN, b.VISUAL_LEFT_IN, b.SLIDE_SIZE_IN[0] - b.MARGIN_IN))
        used = 0
        for block in (ink[top:bottom, left:cut], ink[top:bottom, cut:right]):
            rows, cols = np.flatnonzero(block.any(axis=1)), np.flatnonzero(block.any(axis=0))
            if rows.size:
                used += (rows[-1] - rows[0] + 1) * (cols[-1] - cols[0] + 1)
        shares.append(used / ((bottom - top) * (right - left)))
    return shares


@pytest.mark.slow
def test_argument_slides_use_at_least_60_percent_of_their_content_area(tmp_path):
    """Issue 26, item 2, on the rendered decks of the jury's reading (overview in French, reality in English):
    no argument slide is a half-empty page."""
    from flightdyn.slides.pdf import soffice

    if soffice() is None:
        if os.environ.get("CI"):
            pytest.fail("LibreOffice is not installed and CI is set: .ci/run installs Debian's libreoffice-impress")
        pytest.skip("LibreOffice (Debian: libreoffice-impress) not installed")
    for story, lang in (("overview", "fr"), ("reality", "en")):
        assert main(["slides", "--story", story, "--lang", lang, "--out", str(tmp_path)]) == 0
        kinds = [s.kind for s in _deck(story, lang).slides]
        fills = content_fill(tmp_path / f"A320-{story}.pdf")
        assert len(fills) == len(kinds)
        low = [(n + 1, round(f, 2)) for n, (kind, f) in enumerate(zip(kinds, fills)) if kind == "content" and f < 0.6]
        assert not low, (story, lang, low)


def _roundings_of(value: float, text: str) -> set[str]:
    """The numbers of ``text`` that are ``value`` rounded to some number of decimals (as written)."""
    found = set()
    for token in _numbers(text):
        number = float(token.replace("−", "-").replace(",", "."))
        decimals = len(token.split(",")[-1]) if "," in token else len(token.split(".")[-1]) if "." in token else 0
        if abs(number - value) <= 0.5 * 10.0 ** -decimals + 1e-12 and abs(value) >= 10.0 ** -decimals:
            found.add(token)
    return found


def test_one_number_one_value_in_the_deck_its_figures_and_the_report(a320_report_studies):
    """Issue 26, item 5: the phugoid periods and the maximum lift-to-drag ratios are written at one rounding (the
    locale's :data:`~flightdyn.i18n.locales.QUANTITY_DECIMALS`) in the French overview deck — titles, bullets,
    notes, figures — and in the report's findings, in both languages."""
    from flightdyn.i18n import locale

    deck = _deck("overview", "fr")
    parts = []
    for s, drawn in zip(deck.slides, _drawn("overview", "fr")):
        parts += [s.title, s.notes, *s.bullets]
        if drawn is not None:
            parts += list(drawn.visible)
    texts = {"fr": "\n".join(parts)}
    for lang in ("en", "fr"):
        texts[lang] = texts.get(lang, "") + "\n" + "\n".join(s.finding(lang) for s in a320_report_studies)
    summary = fd.get_aircraft("A320")
    from flightdyn.slides.facts import facts

    summary = facts(fd.get_aircraft("A320")).summary
    quantities = [("period_s", summary["phugoid"][k]) for k in ("period_a4_s", "period_a5_s", "period_sim_s")]
    quantities += [("lift_to_drag", best["value"]) for best in summary["max_lift_to_drag"]]
    for lang, text in texts.items():
        for name, value in quantities:
            rule = locale(lang).quantity(name, value)
            written = _roundings_of(value, text)
            assert rule in written and written <= {rule}, (lang, name, value, sorted(written))
