"""Every visible string of the report, French and English, figures included, is in its language
(SPEC decision 16; issue 13, item 19): no English word in the French report, no French word in the
English one, and French typography (decimal comma, no "1e+04")."""

from __future__ import annotations

import html as html_lib
import re

import pytest

from flightdyn.model.registry import get_aircraft
from flightdyn.report import SECTIONS, _builders, _summary_html, summarise
from flightdyn.report.html import table_html

#: Words that only English has (in this product's vocabulary).
ENGLISH = {"the", "and", "with", "of", "level", "loop", "closed", "open", "damping", "thrust", "needed", "available",
           "short", "period", "bank", "speed", "radius", "stall", "error", "rule", "frequency", "category", "worse",
           "feedback", "within", "from", "than", "which", "where", "rate", "true", "airspeed", "lift", "drag", "time",
           "limited", "equilibrium", "none", "schedule", "single", "seed", "half", "turn", "mass", "margin", "general",
           "attack", "pitch", "loading", "nodes", "interpolated"}
#: Words that only French has.
FRENCH = {"le", "la", "les", "des", "du", "avec", "pour", "stabilité", "instable", "niveau", "boucle", "poussée",
          "phugoïde", "séance", "et", "sur", "dans", "une", "est", "vitesse", "portance", "traînée", "équilibre",
          "décrochage", "inclinaison", "rayon", "marge", "masse", "unique", "incidence", "règle", "modèle"}
WORD = re.compile(r"\w+")  # symbols such as C_Le, m_s, A4 are whole tokens and are skipped


def _visible_strings(study, lang):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Text

    yield study.heading(lang)
    yield study.finding(lang)
    yield re.sub(r"<[^>]+>", " ", html_lib.unescape(table_html(study.table, lang)))
    fig = study.plot(lang=lang)
    FigureCanvasAgg(fig).draw()
    for artist in fig.findobj(Text):
        if artist.get_visible() and artist.get_text().strip():
            yield artist.get_text()


@pytest.fixture(scope="module")
def studies():
    out = []
    for section in ("session1", "session2", "session3", "turn", "envelope"):
        out += list(_builders()[section](get_aircraft("A320")))
    return out


def _bad_words(strings, forbidden):
    found = {}
    for value in strings:
        for word in WORD.findall(value):
            if "_" in word or any(c.isdigit() for c in word):
                continue
            if word.lower() in forbidden and not (word.isupper() and len(word) > 1):
                found.setdefault(word.lower(), value[:160])
    return found


@pytest.mark.slow
@pytest.mark.parametrize("lang,forbidden", [("fr", ENGLISH), ("en", FRENCH)], ids=["fr", "en"])
def test_report_is_in_one_language(studies, lang, forbidden):
    strings = []
    for study in studies:
        strings += list(_visible_strings(study, lang))
    ac = get_aircraft("A320")
    strings += [_summary_html(summarise(ac, {s.key: s.numbers for s in studies}), lang)]
    strings += [fr if lang == "fr" else en for _, en, fr, _ in SECTIONS]
    bad = _bad_words(strings, forbidden)
    assert not bad, "\n".join(f"{w!r} in: {ctx}" for w, ctx in sorted(bad.items()))
    if lang == "fr":
        text = "\n".join(strings)
        assert not re.search(r"\d\.\d", re.sub(r"§\s?\d+(\.\d+)+|https?://\S+|\$[^$]*\$", "", text)), \
            re.search(r".{40}\d\.\d.{40}", text)
        assert "e+0" not in text and "e-0" not in text


def test_word_check_catches_both_languages():
    assert _bad_words(["the closed loop"], ENGLISH) == {w: "the closed loop" for w in ("the", "closed", "loop")}
    assert _bad_words(["la boucle fermée"], FRENCH) == {"la": "la boucle fermée", "boucle": "la boucle fermée"}
    assert _bad_words(["CAP, PHR"], ENGLISH) == {}
