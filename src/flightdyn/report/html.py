"""HTML page of a report: one section per session, one block per question."""

from __future__ import annotations

import html

import numpy as np
import pandas as pd

from flightdyn.i18n import column, has_message, locale, text, translate

CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#1b1b1b;line-height:1.45}
h1{color:#1f4e79}h2{border-bottom:2px solid #1f4e79;padding-bottom:.2em;margin-top:2em}h3{color:#1f4e79}
figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}
table{border-collapse:collapse;font-size:.9em;margin:.5em 0}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:right}
th{background:#eef3f8}.finding{background:#f6f8fa;border-left:4px solid #1f4e79;padding:.6em 1em}
nav a{margin-right:1em}.files{font-size:.85em;color:#555}
"""


def _cell(value, lang: str):
    """A table cell or header as the reader sees it: a number with 4 significant digits, by the
    locale; a data identifier (``ph_period_a4_s``, ``level_1``) by its words in the catalogue
    (:func:`~flightdyn.i18n.column`); another text translated (French)."""
    if isinstance(value, (float, np.floating)):
        return locale(lang).significant(value)
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        return locale(lang).format(value, "d")
    if isinstance(value, str) and has_message(f"columns.{value}", lang):
        return column(value, lang)
    if isinstance(value, str):
        return locale(lang).punctuate(locale(lang).numerals_in(translate(value, lang)))
    return value


def table_html(table, lang: str = "en") -> str:
    """A pandas table as HTML: numbers with 4 significant digits, written by the language's locale
    (``10 000``, never ``1e+04``); headers of data identifiers in words, French text cells translated."""
    if table is None:
        return ""
    if isinstance(table, (list, tuple)):
        return "".join(table_html(t, lang) for t in table)
    if not isinstance(table, pd.DataFrame):
        table = pd.DataFrame(table)
    shown = table.copy()
    shown.columns = [_cell(str(c), lang) for c in shown.columns]
    if not isinstance(shown.index, pd.RangeIndex):
        shown.index = [_cell(str(i), lang) for i in shown.index]
    shown = shown.astype(object).map(lambda v: _cell(v, lang))
    if table.index.name:
        shown.index.name = _cell(str(table.index.name), lang)
    return shown.to_html(index=not isinstance(table.index, pd.RangeIndex), border=0, na_rep="-")


def block(study, figure_stem: str | None, data_file: str | None, lang: str, formats=("png",)) -> str:
    """One question: heading, figure (if any), finding, table, links to the files (the figure in ``formats``)."""
    links = [f'<a href="{figure_stem}.{fmt}">{fmt.upper()}</a>' for fmt in formats] if figure_stem else []
    if data_file:
        links.append(f'<a href="{data_file}">{text("data", lang)}</a>')
    figure = (f'<figure><img src="{figure_stem}.png" alt="{html.escape(study.heading(lang))}"></figure>'
              if figure_stem else "")
    files = f'<p class="files">{" · ".join(links)}</p>' if links else ""
    return (
        f'<section id="{study.key}"><h3>{html.escape(study.key.upper())} — {html.escape(study.heading(lang))}</h3>'
        f'{figure}<p class="finding">{html.escape(study.finding(lang))}</p>{table_html(study.table, lang)}'
        f'{files}</section>'
    )


def page(title: str, sections: list[tuple[str, str, list[str]]], summary_html: str, lang: str) -> str:
    """The whole page. ``sections`` is [(anchor, heading, [block html, ...]), ...]."""
    nav = " ".join(f'<a href="#{a}">{html.escape(h)}</a>' for a, h, _ in sections)
    body = "".join(f'<h2 id="{a}">{html.escape(h)}</h2>' + "".join(blocks) for a, h, blocks in sections)
    return (f'<!DOCTYPE html><html lang="{lang}"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{CSS}</style></head><body><h1>{html.escape(title)}</h1><nav>{nav}</nav>{summary_html}{body}"
            "</body></html>\n")
