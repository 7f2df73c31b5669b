"""A language is one file (issue 24, item 2): a pseudo-locale proves it.

The test writes a third catalogue, ``xx.toml``: every message of the English one wrapped in ⟦ ⟧
(plural forms too), English number rules. Dropped in a folder named by ``FLIGHTDYN_CATALOGUES``, it
is a language of the product: the report's page, findings, tables and figures, the slides' texts and
the explorer come out in it. Every visible string must then be made of wrapped texts, numbers,
symbols, units and names; a word left outside the markers is a text that does not come from the
catalogue.
"""

from __future__ import annotations

import html as html_lib
import json
import re
import tomllib
from html.parser import HTMLParser
from pathlib import Path

import pytest

import flightdyn as fd
from flightdyn.i18n import languages
from flightdyn.i18n.catalogue import CATALOGUES_ENV

ENGLISH = Path(__file__).resolve().parents[1] / "src" / "flightdyn" / "i18n" / "en.toml"
OPEN, CLOSE = "⟦", "⟧"
PSEUDO = "xx"
#: Words that are the same in every language: units, names of things, acronyms are written as they are.
NEUTRAL = {"deg", "rad", "min", "kt", "kts", "ft", "NM", "km", "kg", "kN", "Hz", "CAS", "TAS", "ok", "png", "svg",
           "csv", "nc", "json", "PNG", "SVG", "CSV", "Plotly", "OpenAP", "JSBSim", "Airbus", "Boeing", "Lanchester",
           "flightdyn", "ISA", "MIL", "Class", "III", "max", "atan", "api"}
#: A path, a dotted name or a ratio glued to letters (``openap/data/aircraft/a320.yml``, ``limits.MMO``,
#: ``(L/D)max``): an identifier or a symbol, not a word.
_IDENTIFIER = re.compile(r"\S*\w[./]\w\S*")


def _wrap(value):
    if isinstance(value, dict):
        return {key: _wrap(v) for key, v in value.items()}
    return f"{OPEN}{value}{CLOSE}"


def _toml_string(value: str) -> str:
    return json.dumps(value, ensure_ascii=False)  # a JSON string is a TOML basic string


def _flat(table: dict, prefix: str = ""):
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, dict) and not set(value) <= {"one", "other"}:
            yield from _flat(value, path)
        else:
            yield path, value


def write_pseudo_catalogue(folder: Path) -> Path:
    """``folder/xx.toml``: the English catalogue, every message wrapped; its [locale] as English's."""
    english = tomllib.loads(ENGLISH.read_text(encoding="utf-8"))
    rules = english.pop("locale")
    lines = []  # the messages by their dotted ids, at the top level; the [locale] table last
    for text_id, value in _flat(english):
        wrapped = _wrap(value)
        if isinstance(wrapped, dict):
            forms = ", ".join(f"{k} = {_toml_string(v)}" for k, v in wrapped.items())
            lines.append(f"{_toml_string(text_id)} = {{ {forms} }}")
        else:
            lines.append(f"{_toml_string(text_id)} = {_toml_string(wrapped)}")
    lines += ["", "[locale]"] + [f"{k} = {_toml_string(v)}" for k, v in rules.items()]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{PSEUDO}.toml").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return folder


_WRAPPED = re.compile(f"{OPEN}[^{OPEN}{CLOSE}]*{CLOSE}")
_TOKEN = re.compile(r"[^\s()\[\]{}<>,;:=+−\-–—/|·×≤≥≈→·.!?'\"«»%°]+")


def outside_the_catalogue(value: str) -> list[str]:
    """The words of ``value`` that are outside every ⟦ ⟧ and are neither numbers, symbols (``C_L``,
    ``δ_PHR``, ``A4``, ``k_Va`` drawn as ``kVa``), acronyms, units nor names."""
    rest = value
    while True:  # innermost first: a message may hold another one
        shorter = _WRAPPED.sub(" ", rest)
        if shorter == rest:
            break
        rest = shorter
    words = []
    for token in _TOKEN.findall(_IDENTIFIER.sub(" ", rest)):
        if (len(token) < 3 or token in NEUTRAL or any(c.isdigit() or c == "_" for c in token)
                or not token.isascii() or any(c.isupper() for c in token[1:])):  # a symbol, an acronym, a name
            continue
        words.append(token)
    return words


def problems_in(strings, where: str) -> list[str]:
    out = []
    for value in strings:
        if not value or not value.strip():
            continue
        found = outside_the_catalogue(value)
        if found:
            out.append(f"{where}: {found} in {value[:140]!r}")
    return out


@pytest.fixture(scope="module")
def pseudo(tmp_path_factory):
    folder = write_pseudo_catalogue(tmp_path_factory.mktemp("catalogues"))
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv(CATALOGUES_ENV, str(folder))
        assert languages() == ("en", "fr", PSEUDO)
        yield PSEUDO


def test_the_check_finds_a_word_outside_the_markers():
    assert outside_the_catalogue(f"{OPEN}Trim at {OPEN}3000 m{CLOSE}{CLOSE} 12.5 kN, C_Lmax A320 δ_PHR") == []
    assert outside_the_catalogue(f"{OPEN}Trim{CLOSE} at 3000 m") == []  # "at" is short: a word of 3+ letters counts
    assert outside_the_catalogue(f"{OPEN}Trim{CLOSE} with the stall") == ["with", "the", "stall"]
    assert outside_the_catalogue("phugoid period (s)") == ["phugoid", "period"]


class _Visible(HTMLParser):
    """The text nodes and the ``alt``/``title`` attributes of an HTML page, outside <style>."""

    def __init__(self):
        super().__init__()
        self.found, self._skip = [], 0

    def handle_starttag(self, tag, attrs):
        self._skip += tag in ("style", "script")
        self.found += [v for k, v in attrs if k in ("alt", "title", "aria-label", "placeholder") and v]

    def handle_endtag(self, tag):
        self._skip -= tag in ("style", "script")

    def handle_data(self, data):
        if not self._skip and data.strip():
            self.found.append(data)


def _figure_texts(fig) -> list[str]:
    from matplotlib.text import Text

    fig.canvas.draw()  # the tick labels are made when drawn
    return [t.get_text() for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]


@pytest.fixture(scope="module")
def report_studies(pseudo, a320_report_sections):
    """Every section's studies: the session's (computed before the pseudo-locale existed, perhaps:
    a study's texts are written when read) and the validity section's."""
    from flightdyn.report import _builders

    builders = _builders()
    missing = [section for section in builders if section not in a320_report_sections]
    return {**a320_report_sections, **{section: builders[section](fd.get_aircraft("A320")) for section in missing}}


@pytest.mark.slow
def test_every_visible_string_of_the_report_comes_from_the_catalogue(pseudo, report_studies):
    """The page (title, sections, summary, each block's heading, finding, table and links) and every figure."""
    import matplotlib.pyplot as plt

    from flightdyn.report import SECTIONS, _summary_html, summarise
    from flightdyn.report import html as page_html
    from flightdyn.i18n import message

    ac = fd.get_aircraft("A320")
    studies = [s for name in SECTIONS for s in report_studies[name]]
    sections = [(name, message(f"report.sections.{name}", pseudo),
                 [page_html.block(s, f"figures/{s.key}" if s.plotter else None, f"data/{s.key}.csv", pseudo)
                  for s in report_studies[name]]) for name in SECTIONS]
    summary = _summary_html(summarise(ac, {s.key: s.numbers for s in studies}), pseudo)
    parser = _Visible()
    parser.feed(page_html.page(message("report.title", pseudo, name=ac.full_name), sections, summary, pseudo))
    problems = problems_in([html_lib.unescape(s) for s in parser.found], "page")
    figures = 0
    for study in studies:
        if study.plotter is None:
            continue
        fig = study.plot(lang=pseudo)
        problems += problems_in(_figure_texts(fig), f"figure {study.key}")
        plt.close(fig)
        figures += 1
    assert len(parser.found) > 300 and figures > 25
    assert not problems, f"{len(problems)} strings not from the catalogue:\n" + "\n".join(problems[:40])


@pytest.mark.slow
def test_every_visible_string_of_the_slides_comes_from_the_catalogue(pseudo):
    """Titles, bullets, tables and notes of every storyline (the fleet one compared with one other aircraft),
    and the texts of every figure of the main deck."""
    pytest.importorskip("pptx")
    import matplotlib.pyplot as plt

    from flightdyn.slides import STORY_NAMES, build_deck

    ac = fd.get_aircraft("A320")
    problems, strings, figures = [], 0, 0
    for story in STORY_NAMES:
        fleet = (ac, fd.get_aircraft("A321")) if story == "fleet" else None
        deck = build_deck(ac, story=story, lang=pseudo, fleet=fleet)
        for i, slide in enumerate(deck.slides):
            texts = [slide.title, slide.notes, *slide.bullets]
            if slide.table is not None:
                texts += [*slide.table.header, *(cell for row in slide.table.rows for cell in row)]
            strings += len(texts)
            problems += problems_in(texts, f"{story} slide {i}")
            if story in ("overview", "reality") and slide.figure is not None:
                fig = slide.figure(pseudo)
                problems += problems_in(_figure_texts(fig), f"{story} slide {i} figure")
                plt.close(fig)
                figures += 1
    assert strings > 300 and figures > 8
    assert not problems, f"{len(problems)} strings not from the catalogue:\n" + "\n".join(problems[:40])


@pytest.mark.slow
def test_every_visible_string_of_the_explorer_comes_from_the_catalogue(pseudo):
    """The page after its scripts ran, in the pseudo-language, on each of its four tabs: every text node and
    every title, placeholder and label a person reads; then the message of a value the server refuses."""
    from test_web_browser import CHROMIUM, CHROMIUM_FLAGS, TIMEOUT_MS, _unavailable, serving

    if not CHROMIUM.exists():
        _unavailable(f"{CHROMIUM} is missing (apt-get install chromium)")
    playwright = pytest.importorskip("playwright.sync_api")
    with serving() as base:
        with playwright.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)
            page = browser.new_page(viewport={"width": 1440, "height": 1000})
            page.goto(f"{base}/?lang={pseudo}", timeout=TIMEOUT_MS)
            page.wait_for_selector(f'html[lang="{pseudo}"]', state="attached", timeout=TIMEOUT_MS)
            page.wait_for_selector('body[data-ready="1"][data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
            problems, seen = [], 0
            for tab in page.query_selector_all("[role=tab]"):
                tab.click()
                page.wait_for_timeout(300)
                page.wait_for_selector('body[data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
                texts = page.evaluate("""() => {
                    // the text of the block that holds each visible text node: a message may hold <sub>, <code>…
                    const inline = new Set(['SUB', 'SUP', 'CODE', 'B', 'I', 'EM', 'STRONG', 'SMALL', 'ABBR', 'KBD', 'VAR', 'A']);
                    const blocks = new Set(), out = [];
                    const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
                    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
                      let el = n.parentElement;
                      if (!el || el.closest('script, style') !== null || !el.getClientRects().length || !n.data.trim()) continue;
                      while (inline.has(el.tagName) && el.parentElement) el = el.parentElement;
                      // a chart's label on several lines (Plotly's tspans) is one text: its <text>
                      while (el.tagName === 'tspan' && el.parentElement && el.parentElement.closest('text')) el = el.parentElement.closest('text');
                      blocks.add(el);
                    }
                    for (const el of blocks) out.push(el.textContent);
                    for (const el of document.querySelectorAll('[title], [placeholder], [aria-label]'))
                      for (const a of ['title', 'placeholder', 'aria-label']) if (el.getAttribute(a)) out.push(el.getAttribute(a));
                    out.push(document.title);
                    return out;
                }""")
                seen += len(texts)
                problems += problems_in(texts, f"tab {tab.inner_text()!r}")
            # a value the server refuses: its failure is said from the catalogue too (code and params)
            page.query_selector("[data-tab=analysis]").click()
            page.fill("#altitude-text", "FL999")
            page.press("#altitude-text", "Enter")
            page.wait_for_selector("#altitude-text.bad", state="attached", timeout=TIMEOUT_MS)
            page.wait_for_selector('body[data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
            refused = page.inner_text("#trim-note")
            assert "FL999" in refused and OPEN in refused, refused
            problems += problems_in([refused], "a refused altitude")
            browser.close()
    assert seen > 200
    assert not problems, f"{len(problems)} strings not from the catalogue:\n" + "\n".join(sorted(set(problems))[:60])
