"""Every visible string of the report, French and English, figures included, is in its language
(SPEC decision 16; issue 13, item 19): no English word in the French report, no French word in the
English one, and French typography (decimal comma, no "1e+04")."""

from __future__ import annotations

import html as html_lib
import re

import pytest

from flightdyn.model.registry import get_aircraft
from flightdyn.report import SECTIONS, _summary_html, summarise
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
    """The heading, finding and table of ``study`` (its figure's texts: tests/test_figures_text.py)."""
    yield study.heading(lang)
    yield study.finding(lang)
    yield re.sub(r"<[^>]+>", " ", html_lib.unescape(table_html(study.table, lang)))


def _bad_words(strings, forbidden):
    found = {}
    for value in strings:
        for word in WORD.findall(value):
            if "_" in word or any(c.isdigit() for c in word):
                continue
            if word.lower() in forbidden and not (word.isupper() and len(word) > 1):
                found.setdefault(word.lower(), value[:160])
    return found


def language_problems(strings, lang) -> list[str]:
    """Words of the other language in ``strings`` and, in French, a decimal point or an e-notation."""
    bad = _bad_words(strings, ENGLISH if lang == "fr" else FRENCH)
    problems = [f"{w!r} in: {ctx}" for w, ctx in sorted(bad.items())]
    if lang == "fr":
        text = "\n".join(strings)
        point = re.search(r".{0,40}\d\.\d.{0,40}", re.sub(r"§\s?\d+(\.\d+)+|https?://\S+|\$[^$]*\$", "", text))
        if point:
            problems.append(f"decimal point in: {point.group(0)}")
        if "e+0" in text or "e-0" in text:
            problems.append("e-notation in the French text")
    return problems


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["fr", "en"])
def test_report_is_in_one_language(a320_report_studies, lang):
    """Headings, findings, tables, the summary and the section titles (the figures: test_figures_text.py)."""
    strings = []
    for study in a320_report_studies:
        strings += list(_visible_strings(study, lang))
    ac = get_aircraft("A320")
    strings += [_summary_html(summarise(ac, {s.key: s.numbers for s in a320_report_studies}), lang)]
    strings += [fr if lang == "fr" else en for _, en, fr, _ in SECTIONS]
    problems = language_problems(strings, lang)
    assert not problems, "\n".join(problems)


def test_word_check_catches_both_languages():
    assert _bad_words(["the closed loop"], ENGLISH) == {w: "the closed loop" for w in ("the", "closed", "loop")}
    assert _bad_words(["la boucle fermée"], FRENCH) == {"la": "la boucle fermée", "boucle": "la boucle fermée"}
    assert _bad_words(["CAP, PHR"], ENGLISH) == {}
