"""The deck as an editable PowerPoint file (python-pptx): real text boxes, tables and pictures.

Layout on a 16:9 slide of 13.33 x 7.5 in: the title (a sentence) across the top; below it the
bullets on the left and the figure or table on the right, or the bullets across the slide.
The file is deterministic: fixed document dates and fixed dates inside the zip.
"""

from __future__ import annotations

import datetime as dt
import io
import zipfile
from pathlib import Path

from flightdyn.slides.deck import Deck, Slide
from flightdyn.plotting.slides import png_bytes
from flightdyn.plotting.style import SLIDE_SIZE as FIG_SIZE

SLIDE_SIZE_IN = (13.333, 7.5)
MARGIN_IN = 0.5
TITLE_TOP_IN, TITLE_HEIGHT_IN = 0.3, 1.25
BODY_TOP_IN = 1.7
LEFT_WIDTH_IN = 4.6
VISUAL_LEFT_IN = SLIDE_SIZE_IN[0] - MARGIN_IN + 0.12 - FIG_SIZE[0]
TITLE_PT, LONG_TITLE_PT, COVER_TITLE_PT, BODY_PT, WIDE_BODY_PT, TABLE_PT = 28, 24, 36, 20, 24, 18
#: Titles longer than this (characters) are set in LONG_TITLE_PT so that they keep to two lines.
LONG_TITLE_CHARS = 95
TABLE_ROW_IN = 0.5
DARK = (0x1F, 0x4E, 0x79)
GREY = (0x59, 0x59, 0x59)
#: The footer that names a slide's speakers: under the picture (which ends at BODY_TOP_IN + 5.45 in), at the
#: smallest size of the deck.
FOOTER_TOP_IN, FOOTER_PT = 7.16, 18
#: The plan slide: two columns of the parts and their slides' titles, at the decks' smallest size; the characters
#: of a column's line (DejaVu Sans, about 0.55 em a glyph).
OUTLINE_PT, OUTLINE_GAP_IN = 18, 0.4
OUTLINE_CHARS = int((SLIDE_SIZE_IN[0] - 2 * MARGIN_IN - OUTLINE_GAP_IN) / 2 * 72 / (0.55 * OUTLINE_PT))
FIXED_DATE = dt.datetime(2000, 1, 1, 0, 0, 0)
LANG_TAGS = {"fr": "fr-FR", "en": "en-GB"}


def _rgb(color):
    from pptx.dml.color import RGBColor

    return RGBColor(*color)


def _style_run(run, size_pt: float, lang: str, *, bold: bool = False, color=None) -> None:
    from pptx.util import Pt

    run.font.size = Pt(size_pt)
    run.font.bold = bold
    if color is not None:
        run.font.color.rgb = _rgb(color)
    run.font._rPr.set("lang", LANG_TAGS[lang])


def _text_box(slide, left, top, width, height, paragraphs, size_pt, lang, *, bold=False, color=None,
              bullets=False, align=None):
    from pptx.enum.text import MSO_AUTO_SIZE
    from pptx.util import Inches, Pt

    box = slide.shapes.add_textbox(Inches(left), Inches(top), Inches(width), Inches(height))
    frame = box.text_frame
    frame.word_wrap = True
    frame.auto_size = MSO_AUTO_SIZE.NONE
    for i, line in enumerate(paragraphs):
        para = frame.paragraphs[0] if i == 0 else frame.add_paragraph()
        if align is not None:
            para.alignment = align
        if bullets:
            para.space_after = Pt(10)
        run = para.add_run()
        run.text = ("• " if bullets else "") + line
        _style_run(run, size_pt, lang, bold=bold, color=color)
    return box


def _table(slide, table, left, top, width, lang):
    from pptx.util import Inches

    rows, cols = len(table.rows) + 1, len(table.header)
    frame = slide.shapes.add_table(rows, cols, Inches(left), Inches(top), Inches(width), Inches(TABLE_ROW_IN * rows))
    # Column widths in proportion to their longest cell (or longest header word: words do not break).
    weights = [max([len(w) for w in table.header[c].split()] + [len(r[c]) for r in table.rows]) + 2 for c in range(cols)]
    total = Inches(width)
    for c in range(cols):
        frame.table.columns[c].width = int(total * weights[c] / sum(weights))
    for r, cells in enumerate((table.header,) + table.rows):
        for c, value in enumerate(cells):
            cell = frame.table.cell(r, c)
            cell.text_frame.word_wrap = True
            para = cell.text_frame.paragraphs[0]
            run = para.add_run()
            run.text = value
            _style_run(run, TABLE_PT, lang, bold=r == 0)
    return frame


def title_size(title: str) -> int:
    """Font size (pt) of a slide title: :data:`TITLE_PT`, or :data:`LONG_TITLE_PT` for a long one."""
    return TITLE_PT if len(title) <= LONG_TITLE_CHARS else LONG_TITLE_PT


def _add_slide(prs, spec: Slide, lang: str) -> None:
    from pptx.enum.text import PP_ALIGN
    from pptx.util import Inches

    slide = prs.slides.add_slide(prs.slide_layouts[6])  # blank layout
    width_all = SLIDE_SIZE_IN[0] - 2 * MARGIN_IN
    if spec.kind == "title":
        _text_box(slide, MARGIN_IN, 1.6, width_all, 2.4, [spec.title], COVER_TITLE_PT, lang, bold=True, color=DARK,
                  align=PP_ALIGN.CENTER)
        _text_box(slide, MARGIN_IN, 4.3, width_all, 2.4, list(spec.bullets), WIDE_BODY_PT, lang, align=PP_ALIGN.CENTER)
    else:
        _text_box(slide, MARGIN_IN, TITLE_TOP_IN, width_all, TITLE_HEIGHT_IN, [spec.title], title_size(spec.title), lang,
                  bold=True, color=DARK)
        body_height = SLIDE_SIZE_IN[1] - BODY_TOP_IN - 0.3
        visual = spec.figure is not None or spec.table is not None
        if spec.outline:
            _outline(slide, spec.outline, body_height, lang)
        elif spec.bullets:
            width = LEFT_WIDTH_IN if visual else width_all
            _text_box(slide, MARGIN_IN, BODY_TOP_IN, width, body_height, list(spec.bullets),
                      BODY_PT if visual else WIDE_BODY_PT, lang, bullets=True)
        left = VISUAL_LEFT_IN if spec.bullets else (SLIDE_SIZE_IN[0] - FIG_SIZE[0]) / 2
        if spec.figure is not None:
            fig = spec.figure(lang)
            slide.shapes.add_picture(io.BytesIO(png_bytes(fig)), Inches(left), Inches(BODY_TOP_IN),
                                     Inches(FIG_SIZE[0]), Inches(FIG_SIZE[1]))
            fig.clear()
        elif spec.table is not None:
            _table(slide, spec.table, left, BODY_TOP_IN, FIG_SIZE[0], lang)
    if spec.speakers:  # the talk is shared: who speaks, in a footer under the body (issue 26, item 4)
        from flightdyn.slides.text import say

        footer = say("speakers.footer", lang, names=" → ".join(spec.speakers))
        _text_box(slide, MARGIN_IN, FOOTER_TOP_IN, SLIDE_SIZE_IN[0] - 2 * MARGIN_IN, SLIDE_SIZE_IN[1] - FOOTER_TOP_IN,
                  [footer], FOOTER_PT, lang, color=GREY)
    slide.notes_slide.notes_text_frame.text = spec.notes


def outline_columns(outline) -> tuple[tuple, tuple]:
    """The plan's parts in two columns, cut where the two hold about as many lines (a part stays whole)."""
    weight = [1 + sum(-(-len(t) // OUTLINE_CHARS) for t in titles) for _, titles in outline]
    cut = min(range(1, len(outline) + 1), key=lambda k: abs(sum(weight[:k]) - sum(weight[k:])))
    return tuple(outline[:cut]), tuple(outline[cut:])


def _outline(slide, outline, height, lang) -> None:
    """The plan slide: each part in bold, its slides' titles under it, in two columns at :data:`OUTLINE_PT`."""
    from pptx.util import Pt

    width = (SLIDE_SIZE_IN[0] - 2 * MARGIN_IN - OUTLINE_GAP_IN) / 2
    for k, parts in enumerate(outline_columns(outline)):
        box = _text_box(slide, MARGIN_IN + k * (width + OUTLINE_GAP_IN), BODY_TOP_IN, width, height, [], OUTLINE_PT, lang)
        frame, first = box.text_frame, True
        for part, titles in parts:
            for text, bold in [(part, True)] + [("– " + t, False) for t in titles]:
                para = frame.paragraphs[0] if first else frame.add_paragraph()
                first = False
                para.space_before = Pt(OUTLINE_PT * 0.6 if bold and para is not frame.paragraphs[0] else 2)
                run = para.add_run()
                run.text = text
                _style_run(run, OUTLINE_PT, lang, bold=bold, color=DARK if bold else None)


def presentation(deck: Deck):
    """The python-pptx ``Presentation`` of ``deck``."""
    from pptx import Presentation
    from pptx.util import Inches

    prs = Presentation()
    prs.slide_width, prs.slide_height = Inches(SLIDE_SIZE_IN[0]), Inches(SLIDE_SIZE_IN[1])
    for spec in deck.slides:
        _add_slide(prs, spec, deck.lang)
    props = prs.core_properties
    props.title = deck.slides[0].title
    props.author = props.last_modified_by = "flightdyn"
    props.created = props.modified = FIXED_DATE
    props.revision = 1
    props.language = LANG_TAGS[deck.lang]
    return prs


def _fixed_zip(blob: bytes) -> bytes:
    """The same zip with every entry dated :data:`FIXED_DATE` (bit-identical files run to run)."""
    src = zipfile.ZipFile(io.BytesIO(blob))
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            fixed = zipfile.ZipInfo(info.filename, date_time=FIXED_DATE.timetuple()[:6])
            fixed.compress_type = zipfile.ZIP_DEFLATED
            fixed.external_attr = 0o644 << 16
            dst.writestr(fixed, src.read(info.filename))
    return out.getvalue()


def write_pptx(deck: Deck, path) -> Path:
    """Write ``deck`` to ``path`` (.pptx); returns the path."""
    path = Path(path)
    buf = io.BytesIO()
    presentation(deck).save(buf)
    path.write_bytes(_fixed_zip(buf.getvalue()))
    return path
