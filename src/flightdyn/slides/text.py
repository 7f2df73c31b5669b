"""The oral's words: numbers written the way each language writes them (decimal comma and a
non-breaking space before units, ``%`` and thousands in French; a decimal point in English), and
the texts of ``slides/texts.toml`` filled with them (:func:`say`, :func:`text_slide`)."""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import check_lang
from flightdyn.slides.deck import Slide
from flightdyn.studies.prose import du, fill, le, templates

__all__ = ["NBSP", "deg", "du", "g", "le", "num", "pct", "say", "sci", "share_of", "text_slide", "tr", "unit"]

#: The non-breaking space French puts before units, ``%`` and ``:``, and between thousands.
NBSP = "\u00a0"


def num(value: float, digits: int = 1, lang: str = "en") -> str:
    """``value`` with ``digits`` decimals, grouped by thousands (``12,345.6`` / ``12 345,6``).

    Examples
    --------
    >>> num(12345.67, 1, "fr") == "12\u00a0345,7"
    True
    >>> num(0.4856, 2, "en")
    '0.49'
    """
    check_lang(lang)
    value = float(value)
    if not np.isfinite(value):
        return "–"
    text = f"{value:,.{digits}f}"
    if abs(value) < 10000:
        text = text.replace(",", "")
    if text in ("-0", "-0.0", "-0.00", "-0.000"):
        text = text[1:]
    text = text.replace("-", "−")
    if lang == "fr":
        text = text.replace(",", NBSP).replace(".", ",")
    return text


def pct(fraction: float, digits: int = 0, lang: str = "en") -> str:
    """A fraction as a percentage: ``13%`` / ``13 %``."""
    return num(100.0 * fraction, digits, lang) + (NBSP + "%" if lang == "fr" else "%")


def unit(value: float, digits: int, name: str, lang: str = "en") -> str:
    """A number with its unit, separated by a non-breaking space (``98.2 s``)."""
    return f"{num(value, digits, lang)}{NBSP}{name}"


def deg(angle_rad: float, digits: int = 1, lang: str = "en") -> str:
    """An angle given in radians, written in degrees (``16.9°``)."""
    return num(np.rad2deg(angle_rad), digits, lang) + "°"


def tr(lang: str):
    """A chooser ``t(en, fr)`` for ``lang``."""
    check_lang(lang)
    return (lambda en, fr: fr) if lang == "fr" else (lambda en, fr: en)


_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def sci(value: float, digits: int = 1, lang: str = "en") -> str:
    """A small or large number as ``1.2 × 10⁻¹⁰`` (``1,2 × 10⁻¹⁰`` in French)."""
    mantissa, exponent = f"{float(value):.{digits}e}".split("e")
    return f"{num(float(mantissa), digits, lang)} × 10{str(int(exponent)).translate(_SUPERSCRIPT)}"


def g(value: float, lang: str = "en") -> str:
    """A parameter value in its shortest form (``0.2`` / ``0,2``)."""
    return f"{float(value):g}".replace(".", "," if lang == "fr" else ".").replace("-", "−")


def say(text_id: str, lang: str, /, **values) -> str:
    """Text ``text_id`` of the oral (``slides/texts.toml``) in ``lang``, filled from ``values``
    (see :func:`flightdyn.studies.prose.fill`)."""
    return fill(__package__, text_id, lang, **values)


def bullet_ids(text_id: str) -> list[str]:
    """The ids ``text_id.bullets.0``, ``.1``, … that ``slides/texts.toml`` holds, in order."""
    head = text_id + ".bullets."
    found = [key for key in templates(__package__) if key.startswith(head) and key[len(head):].isdigit()]
    return sorted(found, key=lambda key: int(key[len(head):]))


def text_slide(kind: str, text_id: str, lang: str, values: dict | None = None, /, **options):
    """The :class:`~flightdyn.slides.deck.Slide` whose title, bullets and notes are the texts
    ``text_id.title``, ``text_id.bullets.N`` and ``text_id.notes``, filled from ``values``;
    ``options`` (``figure``, ``table``) go to the slide."""
    values = values or {}
    bullets = tuple(say(key, lang, **values) for key in bullet_ids(text_id))
    return Slide(kind, say(f"{text_id}.title", lang, **values), say(f"{text_id}.notes", lang, **values), bullets, **options)


def share_of(part: int, whole: int, lang: str) -> str:
    """``part`` of ``whole`` as the slides say it: "all 12" ("les 12") or "9 of the 12" ("9 des 12")."""
    return say("text.share.all" if part == whole else "text.share.some", lang, part=part, whole=whole)
