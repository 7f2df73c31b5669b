"""Every visible string of the report, French and English, figures included, is in its language
(SPEC decision 16; issue 13, item 19): no English word in the French report, no French word in the
English one, and French typography (decimal comma, no "1e+04")."""

from __future__ import annotations

import html as html_lib
import re

import pytest

from flightdyn.i18n import message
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
    text = "\n".join(strings)
    if lang == "fr":
        point = re.search(r".{0,40}\d\.\d.{0,40}", re.sub(IDENTIFIERS, "", text))
        if point:
            problems.append(f"decimal point in: {point.group(0)}")
    for name, pattern in NEVER.items():
        found = re.search(pattern, text)
        if found:
            problems.append(f"{name}: {text[max(0, found.start() - 40):found.end() + 40]}")
    return problems


#: What a decimal point may stand in, in French: section numbers, URLs, TeX, regulations (CS-25.337),
#: versions (2.6.2).
IDENTIFIERS = r"§\s?\d+(\.\d+)+|https?://\S+|\$[^$]*\$|\b[A-Z]{2,}-\d+(?:\.\d+)+|\b\d+\.\d+\.\d+\b"
#: What no visible text holds, in either language (issue 24).
NEVER = {"e-notation": r"\d[eE][-+−]?\d",
         "a data identifier shown as words": r"(?<![\w/.])[a-z]{2,}(?:_[a-z0-9]+)+(?![\w/.(])",
         "a plural written (s)": r"\w\(s\)",
         "a decimal comma inside a regulation (CS-25,337)": r"\b[A-Z]{2,}-\d+,\d",
         "a decimal comma inside a version (2,6.2)": r"\b\d+,\d+\.\d+\b"}


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["fr", "en"])
def test_report_is_in_one_language(a320_report_studies, lang):
    """Headings, findings, tables, the summary and the section titles (the figures: test_figures_text.py)."""
    strings = []
    for study in a320_report_studies:
        strings += list(_visible_strings(study, lang))
    ac = get_aircraft("A320")
    strings += [_summary_html(summarise(ac, {s.key: s.numbers for s in a320_report_studies}), lang)]
    strings += [message(f"report.sections.{name}", lang) for name in SECTIONS]
    problems = language_problems(strings, lang)
    assert not problems, "\n".join(problems)


def test_number_checks_catch_what_issue_24_found():
    """The checks above fail on the French defects issue 24 lists, and pass identifiers."""
    assert language_problems(["limite CS-25.337, OpenAP 2.6.2, voir §3.2.1, m_s, k_m, ω_sp, C_Lq"], "fr") == []
    for bad in ("CS-25,337", "OpenAP 2,6.2", "1,45e-05", "1e−15", "ζ = 0.185", "ph_period_a4_s", "4 case(s)"):
        assert language_problems([f"la marge {bad}"], "fr"), bad
    assert language_problems(["ratio 1.2e-05"], "en")


def test_word_check_catches_both_languages():
    assert _bad_words(["the closed loop"], ENGLISH) == {w: "the closed loop" for w in ("the", "closed", "loop")}
    assert _bad_words(["la boucle fermée"], FRENCH) == {"la": "la boucle fermée", "boucle": "la boucle fermée"}
    assert _bad_words(["CAP, PHR"], ENGLISH) == {}
